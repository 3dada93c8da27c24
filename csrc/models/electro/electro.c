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
  if (skin_mesh_open(&m, in->msh, in->body_tags, in->n_body_tags, in->axi, err, len)) return -1;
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

static int add_params(proc_argv *a, const electro_param *p, size_t np) {
  for (size_t i = 0; i < np; i++)
    if (proc_argv_add(a, "-setnumber") || proc_argv_add(a, p[i].name) ||
        proc_argv_addf(a, "%.17g", p[i].value))
      return -1;
  return 0;
}

int electro_mesh(const char *geo, int dim, const char *msh, const electro_param *p, size_t np,
                 char *err, size_t len) {
  proc_argv a = {0};
  int rc = -1;
  if (add_params(&a, p, np))
    snprintf(err, len, "out of memory");
  else
    rc = mesh_generate(NULL, geo, msh, dim, a.v, a.n, err, len);
  proc_argv_free(&a);
  return rc;
}

int electro_solve(const char *pro, const char *msh, const char *resdir, const electro_param *p,
                  size_t np, char *const *extra, int n_extra, char *err, size_t len) {
  return getdp_solve(pro, msh, "Electrostatics_V", resdir, p, np, extra, n_extra, err, len);
}

int getdp_solve(const char *pro, const char *msh, const char *resolution, const char *resdir,
                const electro_param *p, size_t np, char *const *extra, int n_extra, char *err, size_t len) {
  proc_argv a = {0};
  char log[4200], e2[2048];
  int rc = -1;
  char *abs = util_mkdirs(resdir) ? NULL : realpath(resdir, NULL);
  if (!abs) {
    snprintf(err, len, "cannot create %s", resdir);
    return -1;
  }
  resdir = abs; /* getdp resolves relative output paths from the .pro file's directory */
  snprintf(log, sizeof log, "%s/getdp.log", resdir);
  if (proc_argv_add(&a, "getdp") || proc_argv_add(&a, pro) || proc_argv_add(&a, "-msh") ||
      proc_argv_add(&a, msh) || proc_argv_add(&a, "-solve") ||
      proc_argv_add(&a, resolution) || proc_argv_add(&a, "-setstring") ||
      proc_argv_add(&a, "ResDir") || proc_argv_addf(&a, "%s/", resdir) ||
      /* getdp's .pre and .res go to the run's directory, not beside the .pro
       * (runs in parallel on one .pro would overwrite each other's) */
      proc_argv_add(&a, "-name") || proc_argv_addf(&a, "%s/getdp", resdir) || add_params(&a, p, np)) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  for (int i = 0; i < n_extra; i++)
    if (proc_argv_add(&a, extra[i])) {
      snprintf(err, len, "out of memory");
      goto done;
    }
  if (proc_run(&a, log, e2, sizeof e2)) {
    snprintf(err, len, "getdp on %s failed: %s", pro, e2);
    goto done;
  }
  rc = 0;
done:
  proc_argv_free(&a);
  free(abs);
  return rc;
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

int electro_morph(const char *in, const char *out, double z_lo, double z_hi, double dz, char *err,
                  size_t len) {
  size_t n = 0;
  char *src = util_read_file(in, &n);
  if (!src) {
    snprintf(err, len, "cannot read %s", in);
    return -1;
  }
  char *nodes = strstr(src, "$Nodes\n"), *end = nodes ? strstr(nodes, "$EndNodes") : NULL;
  if (!nodes || !end) {
    snprintf(err, len, "%s: no $Nodes section (msh 2.2 expected)", in);
    free(src);
    return -1;
  }
  size_t cap = n + (size_t)(end - nodes) + 1024, m = 0;
  char *dst = malloc(cap);
  if (!dst) {
    free(src);
    snprintf(err, len, "out of memory");
    return -1;
  }
  char *p = nodes + strlen("$Nodes\n");
  memcpy(dst, src, (size_t)(p - src));
  m = (size_t)(p - src);
  char *q;
  long count = strtol(p, &q, 10);
  m += (size_t)snprintf(dst + m, cap - m, "%ld\n", count);
  p = q;
  for (long k = 0; k < count; k++) {
    long tag = strtol(p, &q, 10);
    double x = strtod(q, &q), y = strtod(q, &q), z = strtod(q, &q);
    if (q == p) {
      snprintf(err, len, "%s: node %ld of %ld unreadable", in, k + 1, count);
      free(src), free(dst);
      return -1;
    }
    p = q;
    double t = (z - z_lo) / (z_hi - z_lo);
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    if (cap - m < 128) {
      snprintf(err, len, "%s: node section larger than expected", in);
      free(src), free(dst);
      return -1;
    }
    m += (size_t)snprintf(dst + m, cap - m, "%ld %.17g %.17g %.17g\n", tag, x, y, z + dz * t);
  }
  while (*p == '\n' || *p == ' ' || *p == '\r') p++;
  size_t rest = n - (size_t)(p - src);
  if (cap - m < rest + 1) {
    char *d2 = realloc(dst, m + rest + 1);
    if (!d2) {
      free(src), free(dst);
      snprintf(err, len, "out of memory");
      return -1;
    }
    dst = d2;
  }
  memcpy(dst + m, p, rest);
  m += rest;
  int rc = util_write_file(out, dst, m);
  if (rc) snprintf(err, len, "cannot write %s", out);
  free(src), free(dst);
  return rc;
}

int electro_picard(const char *resdir, int *converged, int *its, double *inc, char *err, size_t len) {
  char path[4200];
  snprintf(path, sizeof path, "%s/getdp.log", resdir);
  FILE *f = fopen(path, "r");
  char *line = NULL;
  size_t cap = 0;
  int found = 0;
  *converged = 0, *its = 0, *inc = NAN;
  while (f && getline(&line, &cap, f) >= 0) {
    const char *p = strstr(line, "IterativeLoop ");
    if (!p) continue;
    /* "IterativeLoop converged (8 iterations, residual 5.049e-05)", "(1 iteration, ...",
     * "IterativeLoop did NOT converge (100 iterations, residual ...)" */
    int conv = !strncmp(p, "IterativeLoop converged (", 25);
    if (!conv && strncmp(p, "IterativeLoop did NOT converge (", 31)) continue;
    const char *q = strchr(p, '('), *r = strstr(p, "residual ");
    if (!q || !r) continue;
    found = 1, *converged = conv;
    *its = (int)strtol(q + 1, NULL, 10);
    *inc = strtod(r + 9, NULL);
  }
  if (f) fclose(f);
  free(line);
  if (!found) snprintf(err, len, "%s: no IterativeLoop report", path);
  return found ? 0 : -1;
}
