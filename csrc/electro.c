/* electro.c -- see electro.h. */
#include "electro.h"

#include <gmshc.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h"
#include "proc.h"

#define EPS0 8.8541878128e-12

/* Quadrature in barycentric coordinates: 3-D degree 2 (4 points), 2-D
 * degree 4 (Dunavant, 6 points); weights sum to 1. */
static const double TET_A = 0.5854101966249685, TET_B = 0.1381966011250105;
static const double TRI_P[6][3] = {
    {0.108103018168070, 0.445948490915965, 0.445948490915965},
    {0.445948490915965, 0.108103018168070, 0.445948490915965},
    {0.445948490915965, 0.445948490915965, 0.108103018168070},
    {0.816847572980459, 0.091576213509771, 0.091576213509771},
    {0.091576213509771, 0.816847572980459, 0.091576213509771},
    {0.091576213509771, 0.091576213509771, 0.816847572980459}};
static const double TRI_W[6] = {0.223381589678011, 0.223381589678011, 0.223381589678011,
                                0.109951743655322, 0.109951743655322, 0.109951743655322};

/* Gradients of the P1 hat functions of a tetrahedron (3-D) or triangle
 * (2-D, x-y plane) with vertex coordinates X (3 per vertex); the measure
 * (volume or area) in *meas.  -1 if degenerate. */
static int hat_gradients(const double *X, int nv, double g[4][3], double *meas) {
  if (nv == 4) {
    double a[3][3];
    for (int i = 0; i < 3; i++)
      for (int k = 0; k < 3; k++) a[i][k] = X[3 * (i + 1) + k] - X[k];
    double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                 a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                 a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    if (det == 0) return -1;
    /* x - x0 = a^T lambda, so grad lambda_i = row i of a^-T = column i of
     * inv = a^-1; lambda_0 = 1 - sum */
    double inv[3][3];
    inv[0][0] = (a[1][1] * a[2][2] - a[1][2] * a[2][1]) / det;
    inv[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / det;
    inv[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / det;
    inv[1][0] = (a[1][2] * a[2][0] - a[1][0] * a[2][2]) / det;
    inv[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / det;
    inv[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / det;
    inv[2][0] = (a[1][0] * a[2][1] - a[1][1] * a[2][0]) / det;
    inv[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / det;
    inv[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / det;
    for (int k = 0; k < 3; k++) g[0][k] = 0;
    for (int i = 1; i < 4; i++)
      for (int k = 0; k < 3; k++) {
        g[i][k] = inv[k][i - 1];
        g[0][k] -= g[i][k];
      }
    *meas = fabs(det) / 6;
    return 0;
  }
  double x1 = X[3] - X[0], y1 = X[4] - X[1], x2 = X[6] - X[0], y2 = X[7] - X[1];
  double det = x1 * y2 - x2 * y1;
  if (det == 0) return -1;
  g[1][0] = y2 / det, g[1][1] = -x2 / det;
  g[2][0] = -y1 / det, g[2][1] = x1 / det;
  g[0][0] = -g[1][0] - g[2][0], g[0][1] = -g[1][1] - g[2][1];
  for (int i = 0; i < 3; i++) g[i][2] = 0;
  *meas = fabs(det) / 2;
  return 0;
}

/* F_i -= int T_ij d_j w over one element, E given at its vertices. */
static void skin_element(const double *X, int nv, const double *E, const double *gw, double meas,
                         double epsr, int axi, double F[3]) {
  int nq = nv == 4 ? 4 : 6;
  for (int q = 0; q < nq; q++) {
    double lam[4], wq;
    if (nv == 4) {
      for (int i = 0; i < 4; i++) lam[i] = q == i ? TET_A : TET_B;
      wq = 0.25;
    } else {
      for (int i = 0; i < 3; i++) lam[i] = TRI_P[q][i];
      wq = TRI_W[q];
    }
    double e[3] = {0, 0, 0}, x[3] = {0, 0, 0};
    for (int i = 0; i < nv; i++)
      for (int k = 0; k < 3; k++) {
        e[k] += lam[i] * E[3 * i + k];
        x[k] += lam[i] * X[3 * i + k];
      }
    double eps = EPS0 * epsr, e2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
    double dv = wq * meas * (axi ? 2 * M_PI * x[0] : 1);
    int ncomp = axi ? 2 : 3; /* axi: (r, z) components; F_r cancels over the revolution */
    for (int i = 0; i < ncomp; i++) {
      double t = 0;
      for (int j = 0; j < ncomp; j++) t += (eps * e[i] * e[j] - (i == j ? 0.5 * eps * e2 : 0)) * gw[j];
      F[axi && i == 1 ? 2 : i] -= t * dv;
    }
  }
}

int electro_force(const electro_force_in *in, double F[3], size_t *n_skin, char *err, size_t len) {
  int rc = -1, ierr = 0;
  size_t *ntag = NULL, nn = 0, nc = 0, np = 0, maxtag = 0;
  double *coord = NULL, *par = NULL, *X = NULL, *vals = NULL;
  unsigned char *onbody = NULL;
  FILE *f = NULL;
  char *line = NULL;
  size_t cap = 0;
  F[0] = F[1] = F[2] = 0;
  *n_skin = 0;
  if (mesh_open(in->msh, err, len)) return -1;
  gmshModelMeshGetNodes(&ntag, &nn, &coord, &nc, &par, &np, -1, -1, 0, 0, &ierr);
  if (ierr || nn == 0) {
    snprintf(err, len, "%s: no nodes", in->msh);
    goto done;
  }
  for (size_t i = 0; i < nn; i++) maxtag = ntag[i] > maxtag ? ntag[i] : maxtag;
  X = malloc(3 * (maxtag + 1) * sizeof *X);
  onbody = calloc(maxtag + 1, 1);
  if (!X || !onbody) {
    snprintf(err, len, "out of memory (%zu nodes)", maxtag);
    goto done;
  }
  for (size_t i = 0; i < nn; i++) memcpy(&X[3 * ntag[i]], &coord[3 * i], 3 * sizeof *X);
  for (size_t b = 0; b < in->n_body_tags; b++) {
    size_t *bt = NULL, nb = 0, nbc = 0;
    double *bc = NULL;
    gmshModelMeshGetNodesForPhysicalGroup(in->axi ? 1 : 2, in->body_tags[b], &bt, &nb, &bc, &nbc, &ierr);
    if (ierr || nb == 0) {
      snprintf(err, len, "%s: no nodes in the body's physical group %d", in->msh, in->body_tags[b]);
      gmshFree(bt), gmshFree(bc);
      goto done;
    }
    for (size_t i = 0; i < nb; i++) onbody[bt[i]] = 1;
    gmshFree(bt), gmshFree(bc);
  }
  f = fopen(in->e_table, "r");
  if (!f) {
    snprintf(err, len, "cannot read the field table %s", in->e_table);
    goto done;
  }
  long count = -1;
  if (getline(&line, &cap, f) < 0 || sscanf(line, "%ld", &count) != 1 || count < 0) {
    snprintf(err, len, "%s: no element count on line 1", in->e_table);
    goto done;
  }
  vals = malloc(64 * sizeof *vals);
  for (long k = 0; k < count; k++) {
    if (getline(&line, &cap, f) < 0) {
      snprintf(err, len, "%s: %ld elements announced, %ld found", in->e_table, count, k);
      goto done;
    }
    char *p = line, *q;
    size_t etag = strtoul(p, &q, 10);
    int nv = 0;
    if (q == p) {
      snprintf(err, len, "%s: line %ld: no element tag", in->e_table, k + 2);
      goto done;
    }
    for (p = q; nv < 64; p = q) {
      double v = strtod(p, &q);
      if (q == p) break;
      vals[nv++] = v;
    }
    int type = 0;
    size_t *en = NULL, ne = 0;
    gmshModelMeshGetElement(etag, &type, &en, &ne, &ierr);
    int want = in->axi ? 3 : 4; /* first-order triangles (axi) or tetrahedra */
    if (ierr || (int)ne != want || nv != 3 * want) {
      snprintf(err, len, "%s: line %ld: element %zu is not a first-order %s of the mesh with 3 "
               "field components per vertex (%zu nodes, %d values)", in->e_table, k + 2, etag,
               in->axi ? "triangle" : "tetrahedron", ne, nv);
      gmshFree(en);
      goto done;
    }
    double Xe[12], g[4][3], meas, gw[3] = {0, 0, 0};
    int touches = 0;
    for (int i = 0; i < want; i++) {
      if (en[i] > maxtag) {
        snprintf(err, len, "%s: element %zu has an unknown node %zu", in->msh, etag, en[i]);
        gmshFree(en);
        goto done;
      }
      memcpy(&Xe[3 * i], &X[3 * en[i]], 3 * sizeof(double));
    }
    if (hat_gradients(Xe, want, g, &meas)) {
      snprintf(err, len, "%s: element %zu is degenerate", in->msh, etag);
      gmshFree(en);
      goto done;
    }
    for (int i = 0; i < want; i++)
      if (onbody[en[i]]) {
        touches = 1;
        for (int c = 0; c < 3; c++) gw[c] += g[i][c];
      }
    gmshFree(en);
    if (!touches) continue;
    skin_element(Xe, want, vals, gw, meas, in->epsr, in->axi, F);
    (*n_skin)++;
  }
  if (*n_skin == 0) {
    snprintf(err, len, "%s: no skin element touches the body", in->e_table);
    goto done;
  }
  rc = 0;
done:
  if (f) fclose(f);
  free(line), free(vals), free(X), free(onbody);
  gmshFree(ntag), gmshFree(coord), gmshFree(par);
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
      proc_argv_add(&a, "Electrostatics_V") || proc_argv_add(&a, "-setstring") ||
      proc_argv_add(&a, "ResDir") || proc_argv_addf(&a, "%s/", resdir) || add_params(&a, p, np)) {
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
