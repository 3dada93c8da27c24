/* skin.c -- see skin.h. */
#include "tools/skin.h"

#include <gmshc.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tools/mesh.h"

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

int skin_mesh_open(skin_mesh *m, const char *msh, const char *const *body, size_t n_body, int axi,
                   char *err, size_t len) {
  int ierr = 0, rc = -1;
  size_t *ntag = NULL, nn = 0, nc = 0, np = 0;
  double *coord = NULL, *par = NULL;
  memset(m, 0, sizeof *m);
  m->axi = axi;
  if (mesh_open(msh, err, len)) return -1;
  gmshModelMeshGetNodes(&ntag, &nn, &coord, &nc, &par, &np, -1, -1, 0, 0, &ierr);
  if (ierr || nn == 0) {
    snprintf(err, len, "%s: no nodes", msh);
    goto done;
  }
  for (size_t i = 0; i < nn; i++) m->maxtag = ntag[i] > m->maxtag ? ntag[i] : m->maxtag;
  m->X = malloc(3 * (m->maxtag + 1) * sizeof *m->X);
  m->onbody = calloc(m->maxtag + 1, 1);
  if (!m->X || !m->onbody) {
    snprintf(err, len, "out of memory (%zu nodes)", m->maxtag);
    goto done;
  }
  for (size_t i = 0; i < nn; i++) memcpy(&m->X[3 * ntag[i]], &coord[3 * i], 3 * sizeof *m->X);
  for (size_t b = 0; b < n_body; b++) {
    size_t *bt = NULL, nb = 0, nbc = 0;
    double *bc = NULL;
    int tag;
    if (mesh_physical(msh, axi ? 1 : 2, body[b], &tag, err, len)) goto done;
    gmshModelMeshGetNodesForPhysicalGroup(axi ? 1 : 2, tag, &bt, &nb, &bc, &nbc, &ierr);
    if (ierr || nb == 0) {
      snprintf(err, len, "%s: no nodes in the body's physical group \"%s\"", msh, body[b]);
      gmshFree(bt), gmshFree(bc);
      goto done;
    }
    for (size_t i = 0; i < nb; i++) m->onbody[bt[i]] = 1;
    gmshFree(bt), gmshFree(bc);
  }
  rc = 0;
done:
  gmshFree(ntag), gmshFree(coord), gmshFree(par);
  if (rc) skin_mesh_free(m);
  return rc;
}

void skin_mesh_free(skin_mesh *m) {
  free(m->X), free(m->onbody);
  m->X = NULL, m->onbody = NULL;
}

/* the kernel over one element, values given at its vertices */
static void skin_element(const double *X, int nv, const double *V, int nc, const double *gw, double meas,
                         int axi, skin_kernel k, void *ctx, double out[3]) {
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
    double v[16] = {0}, x[3] = {0, 0, 0};
    for (int i = 0; i < nv; i++) {
      for (int c = 0; c < nc; c++) v[c] += lam[i] * V[nc * i + c];
      for (int c = 0; c < 3; c++) x[c] += lam[i] * X[3 * i + c];
    }
    k(v, nc, x, gw, wq * meas * (axi ? 2 * M_PI * x[0] : 1), axi, ctx, out);
  }
}

int skin_integrate(const skin_mesh *m, FILE *f, const char *fname, int nc, skin_kernel k,
                   skin_facet fc, void *ctx, double out[3], size_t *n_skin, char *err, size_t len) {
  int rc = -1, ierr = 0;
  double *vals = NULL;
  char *line = NULL;
  size_t cap = 0;
  out[0] = out[1] = out[2] = 0;
  *n_skin = 0;
  if (nc < 1 || nc > 16) {
    snprintf(err, len, "skin_integrate: %d components (1..16)", nc);
    return -1;
  }
  long count = -1;
  if (getline(&line, &cap, f) < 0 || sscanf(line, "%ld", &count) != 1 || count < 0) {
    snprintf(err, len, "%s: no element count at the start of a block", fname);
    goto done;
  }
  vals = malloc(64 * sizeof *vals);
  if (!vals) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  int want = m->axi ? 3 : 4; /* first-order triangles (axi) or tetrahedra */
  for (long e = 0; e < count; e++) {
    if (getline(&line, &cap, f) < 0) {
      snprintf(err, len, "%s: %ld elements announced, %ld found", fname, count, e);
      goto done;
    }
    char *p = line, *q;
    size_t etag = strtoul(p, &q, 10);
    int nv = 0;
    if (q == p) {
      snprintf(err, len, "%s: element %ld of the block: no element tag", fname, e + 1);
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
    if (ierr || (int)ne != want || nv != nc * want) {
      snprintf(err, len, "%s: element %zu is not a first-order %s of the mesh with %d "
               "components per vertex (%zu nodes, %d values)", fname, etag,
               m->axi ? "triangle" : "tetrahedron", nc, ne, nv);
      gmshFree(en);
      goto done;
    }
    double Xe[12], g[4][3], meas, gw[3] = {0, 0, 0};
    int face[4], nface = 0, opp = -1, bad = 0;
    for (int i = 0; i < want; i++) {
      if (en[i] > m->maxtag) {
        bad = 1;
        break;
      }
      memcpy(&Xe[3 * i], &m->X[3 * en[i]], 3 * sizeof(double));
      if (m->onbody[en[i]])
        face[nface++] = i;
      else
        opp = i;
    }
    gmshFree(en);
    if (bad) {
      snprintf(err, len, "element %zu has a node that is not in the mesh", etag);
      goto done;
    }
    if (nface == 0) continue;
    if (hat_gradients(Xe, want, g, &meas)) {
      snprintf(err, len, "element %zu is degenerate", etag);
      goto done;
    }
    for (int i = 0; i < nface; i++)
      for (int c = 0; c < 3; c++) gw[c] += g[face[i]][c];
    if (fc && !m->axi && nface == 3 && fc(Xe, vals, nc, face, opp, ctx)) {
      snprintf(err, len, "out of memory (surface facets)");
      goto done;
    }
    skin_element(Xe, want, vals, nc, gw, meas, m->axi, k, ctx, out);
    (*n_skin)++;
  }
  if (*n_skin == 0) {
    snprintf(err, len, "%s: no skin element touches the body", fname);
    goto done;
  }
  rc = 0;
done:
  free(line), free(vals);
  return rc;
}
