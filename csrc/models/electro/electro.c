/* electro.c -- see electro.h. */
#include "models/electro/electro.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tools/mesh.h"
#include "base/util.h"
#include "tools/proc.h"
#include "tools/skin.h"

#define EPS0 8.8541878128e-12

/* append the traction on the facet face[0..2] of a skin tetrahedron (opp: its
 * fourth vertex, in the outer medium) to *tr (7 numbers per facet) */
static int facet_traction(const double *X, const double *E, const int face[3], int opp, double eps,
                          double **tr, size_t *n, size_t *cap) {
  const double *a = &X[3 * face[0]], *b = &X[3 * face[1]], *c = &X[3 * face[2]], *o = &X[3 * opp];
  double u[3], v[3], nv[3], xc[3], e[3];
  for (int k = 0; k < 3; k++) {
    u[k] = b[k] - a[k], v[k] = c[k] - a[k];
    xc[k] = (a[k] + b[k] + c[k]) / 3;
    e[k] = (E[3 * face[0] + k] + E[3 * face[1] + k] + E[3 * face[2] + k]) / 3;
  }
  nv[0] = u[1] * v[2] - u[2] * v[1], nv[1] = u[2] * v[0] - u[0] * v[2], nv[2] = u[0] * v[1] - u[1] * v[0];
  double nn = sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
  if (nn == 0) return 0;
  double side = 0;
  for (int k = 0; k < 3; k++) side += (o[k] - xc[k]) * nv[k];
  for (int k = 0; k < 3; k++) nv[k] *= (side > 0 ? 1 : -1) / nn; /* out of the body, into the skin */
  if (*n == *cap) {
    size_t nc = *cap ? 2 * *cap : 4096;
    double *t = realloc(*tr, 7 * nc * sizeof *t);
    if (!t) return -1;
    *tr = t, *cap = nc;
  }
  double en = e[0] * nv[0] + e[1] * nv[1] + e[2] * nv[2], e2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
  double *r = &(*tr)[7 * (*n)++];
  r[0] = xc[0], r[1] = xc[1], r[2] = xc[2], r[3] = nn / 2;
  for (int k = 0; k < 3; k++) r[4 + k] = eps * (e[k] * en - 0.5 * e2 * nv[k]);
  return 0;
}

/* Maxwell stress of the skin: out_i -= T_ij gw_j dv, T = eps (E E - |E|^2 I / 2) */
static void maxwell_kernel(const double *e, int nc, const double x[3], const double gw[3], double dv,
                           int axi, void *ctx, double out[3]) {
  double eps = *(const double *)ctx, e2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
  int ncomp = axi ? 2 : 3; /* axi: (r, z) components; F_r cancels over the revolution */
  for (int i = 0; i < ncomp; i++) {
    double t = 0;
    for (int j = 0; j < ncomp; j++) t += (eps * e[i] * e[j] - (i == j ? 0.5 * eps * e2 : 0)) * gw[j];
    out[axi && i == 1 ? 2 : i] -= t * dv;
  }
}

typedef struct {
  double eps;  /* first: maxwell_kernel reads it */
  double **tr;
  size_t *ntr, cap;
} facet_ctx;

static int facet_cb(const double *X, const double *vals, int nc, const int face[3], int opp, void *ctx) {
  facet_ctx *fc = ctx;
  return facet_traction(X, vals, face, opp, fc->eps, fc->tr, fc->ntr, &fc->cap);
}

int electro_force(const electro_force_in *in, double F[3], size_t *n_skin, char *err, size_t len) {
  skin_mesh m;
  facet_ctx fc = {.eps = EPS0 * in->epsr, .tr = in->traction, .ntr = in->n_traction, .cap = 0};
  if (in->traction) *in->traction = NULL, *in->n_traction = 0;
  F[0] = F[1] = F[2] = 0;
  *n_skin = 0;
  if (skin_mesh_open(&m, in->msh, in->body, in->n_body, in->axi, err, len)) return -1;
  FILE *f = fopen(in->e_table, "r");
  int rc = -1;
  if (!f)
    snprintf(err, len, "cannot read the field table %s", in->e_table);
  else
    rc = skin_integrate(&m, f, in->e_table, 3, maxwell_kernel, in->traction ? facet_cb : NULL, &fc, F,
                        n_skin, err, len);
  if (f) fclose(f);
  skin_mesh_free(&m);
  if (rc && in->traction) free(*in->traction), *in->traction = NULL, *in->n_traction = 0;
  return rc;
}



int electro_solve(const char *pro, const char *msh, const char *resdir, const tool_param *p,
                  size_t np, char *const *extra, int n_extra, char *err, size_t len) {
  return getdp_solve(pro, msh, "Electrostatics_V", resdir, p, np, extra, n_extra, err, len);
}


int electro_energy(const char *resdir, double *W, char *err, size_t len) {
  char path[4200];
  snprintf(path, sizeof path, "%s/energy.txt", resdir);
  FILE *f = fopen(path, "r");
  double t;
  int ok = f && fscanf(f, "%lf %lf", &t, W) == 2;
  if (f) fclose(f);
  if (!ok) snprintf(err, len, "%s: no energy (\"0 W\" expected)", path);
  return ok ? 0 : -1;
}


