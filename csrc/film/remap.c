/* remap.c -- the conservative transfer between triangle meshes (see remap.h). */
#include "film/remap.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/num.h"
#include "film/filmts.h"

#include <petscksp.h>

#define PMAX 16 /* a triangle clipped by a quadrilateral has at most 7 vertices */

/* the polygon p (np points) clipped to the left of the directed line a -> b */
static int clip(const double (*p)[2], int np, const double *a, const double *b, double (*out)[2]) {
  int no = 0;
  double ex = b[0] - a[0], ey = b[1] - a[1];
  for (int i = 0; i < np; i++) {
    const double *P = p[i], *Q = p[(i + 1) % np];
    double sp = ex * (P[1] - a[1]) - ey * (P[0] - a[0]), sq = ex * (Q[1] - a[1]) - ey * (Q[0] - a[0]);
    if (sp >= 0 && no < PMAX) out[no][0] = P[0], out[no][1] = P[1], no++;
    if ((sp >= 0) != (sq >= 0) && no < PMAX) {
      double t = sp / (sp - sq);
      out[no][0] = P[0] + t * (Q[0] - P[0]), out[no][1] = P[1] + t * (Q[1] - P[1]), no++;
    }
  }
  return no;
}

/* area and centroid of a polygon (counter-clockwise) */
static double poly_area(const double (*p)[2], int np, double *cx, double *cy) {
  double a = 0, sx = 0, sy = 0;
  for (int i = 0; i < np; i++) {
    const double *P = p[i], *Q = p[(i + 1) % np];
    double c = P[0] * Q[1] - Q[0] * P[1];
    a += c, sx += (P[0] + Q[0]) * c, sy += (P[1] + Q[1]) * c;
  }
  if (fabs(a) > 0) *cx = sx / (3 * a), *cy = sy / (3 * a);
  return 0.5 * a;
}

/* the triangle's vertices counter-clockwise */
static void ccw(const double *xy, const size_t *t, const double *P[3]) {
  const double *A = &xy[2 * t[0]], *B = &xy[2 * t[1]], *C = &xy[2 * t[2]];
  double a2 = num_area2(A, B, C);
  P[0] = A, P[1] = a2 > 0 ? B : C, P[2] = a2 > 0 ? C : B;
}

/* the bounding box (x0, x1, y0, y1) of triangle t */
static void tri_box(const double *xy, const size_t *t, double box[4]) {
  box[0] = box[2] = INFINITY, box[1] = box[3] = -INFINITY;
  for (int k = 0; k < 3; k++) {
    const double *p = &xy[2 * t[k]];
    box[0] = fmin(box[0], p[0]), box[1] = fmax(box[1], p[0]), box[2] = fmin(box[2], p[1]), box[3] = fmax(box[3], p[1]);
  }
}

/* the old triangles in the buckets of a uniform grid over their bounding box */
typedef struct {
  double x0, y0, x1, y1, hx, hy;
  size_t nx, ny, *b0, *bl; /* bucket b holds bl[b0[b] .. b0[b + 1]) */
} bgrid;

static size_t bx(const bgrid *g, double x) { return (size_t)fmin((double)g->nx - 1, fmax(0, floor((x - g->x0) / g->hx))); }
static size_t by(const bgrid *g, double y) { return (size_t)fmin((double)g->ny - 1, fmax(0, floor((y - g->y0) / g->hy))); }

static int bgrid_build(bgrid *g, size_t n0, const double *xy0, size_t nt0, const size_t *tri0) {
  double asum = 0;
  g->x0 = g->y0 = INFINITY, g->x1 = g->y1 = -INFINITY;
  for (size_t i = 0; i < n0; i++)
    g->x0 = fmin(g->x0, xy0[2 * i]), g->x1 = fmax(g->x1, xy0[2 * i]), g->y0 = fmin(g->y0, xy0[2 * i + 1]),
    g->y1 = fmax(g->y1, xy0[2 * i + 1]);
  for (size_t t = 0; t < nt0; t++) {
    const double *P[3];
    ccw(xy0, &tri0[3 * t], P);
    asum += 0.5 * num_area2(P[0], P[1], P[2]);
  }
  double h = 2 * sqrt(asum / (double)nt0); /* about two triangles a bucket */
  g->nx = (size_t)fmin(4096, floor((g->x1 - g->x0) / h) + 1), g->ny = (size_t)fmin(4096, floor((g->y1 - g->y0) / h) + 1);
  g->hx = (g->x1 - g->x0) / (double)g->nx + 1e-300, g->hy = (g->y1 - g->y0) / (double)g->ny + 1e-300;
  size_t nb = g->nx * g->ny, *fill = NULL;
  g->b0 = calloc(nb + 1, sizeof *g->b0), g->bl = NULL;
  if (!g->b0) return -1;
  for (int pass = 0; pass < 2; pass++) {
    for (size_t t = 0; t < nt0; t++) {
      double box[4];
      tri_box(xy0, &tri0[3 * t], box);
      for (size_t i = bx(g, box[0]); i <= bx(g, box[1]); i++)
        for (size_t j = by(g, box[2]); j <= by(g, box[3]); j++) {
          if (pass == 0)
            g->b0[i * g->ny + j + 1]++;
          else
            g->bl[fill[i * g->ny + j]++] = t;
        }
    }
    if (pass == 0) {
      for (size_t b = 0; b < nb; b++) g->b0[b + 1] += g->b0[b];
      g->bl = malloc((g->b0[nb] ? g->b0[nb] : 1) * sizeof *g->bl), fill = malloc(nb * sizeof *fill);
      if (!g->bl || !fill) {
        free(fill);
        return -1;
      }
      memcpy(fill, g->b0, nb * sizeof *fill);
    }
  }
  free(fill);
  return 0;
}

/* corner k's median-dual cell of the counter-clockwise triangle P: P_k,
 * mid(k, k+1), the centroid, mid(k-1, k) */
static void corner_quad(const double *const P[3], int k, double c4[4][2]) {
  const double *A = P[k], *B = P[(k + 1) % 3], *C = P[(k + 2) % 3];
  double g[2] = {(P[0][0] + P[1][0] + P[2][0]) / 3, (P[0][1] + P[1][1] + P[2][1]) / 3};
  double q[4][2] = {{A[0], A[1]}, {0.5 * (A[0] + B[0]), 0.5 * (A[1] + B[1])}, {g[0], g[1]},
                    {0.5 * (A[0] + C[0]), 0.5 * (A[1] + C[1])}};
  memcpy(c4, q, sizeof q);
}

/* the polygon poly (np points) clipped to the convex quadrilateral c4 */
static int clip_quad(double (*poly)[2], int np, double c4[4][2]) {
  double tmp[PMAX][2];
  for (int e = 0; e < 4 && np > 0; e++) {
    np = clip((const double(*)[2])poly, np, c4[e], c4[(e + 1) % 4], tmp);
    memcpy(poly, tmp, (size_t)np * sizeof *poly);
  }
  return np;
}

/* the new triangle P (counter-clockwise, nodes vi): its three corner cells
 * clipped against the old triangle Q, the integrals of the old field and
 * the covered areas added to mass and cov.  cells = 0: the old field is its
 * P1 interpolant; 1: constant on the old median-dual cells (each new corner
 * cell clipped again against Q's three corner cells) */
static void corner_cells(const double *const P[3], const size_t vi[3], const double *const Q[3], const double *fq,
                         int cells, double *mass, double *cov) {
  double aq = 0.5 * num_area2(Q[0], Q[1], Q[2]);
  if (!(aq > 0)) return;
  for (int k = 0; k < 3; k++) {
    double c4[4][2], poly[PMAX][2];
    corner_quad(P, k, c4);
    int np = 3;
    for (int q = 0; q < 3; q++) poly[q][0] = Q[q][0], poly[q][1] = Q[q][1];
    np = clip_quad(poly, np, c4);
    if (np < 3) continue;
    double cx = 0, cy = 0, ap = poly_area((const double(*)[2])poly, np, &cx, &cy);
    if (!(ap > 0)) continue;
    if (!cells) {
      double c[2] = {cx, cy}, l0 = num_area2(Q[1], Q[2], c) / (2 * aq), l1 = num_area2(Q[2], Q[0], c) / (2 * aq);
      mass[vi[k]] += ap * (l0 * fq[0] + l1 * fq[1] + (1 - l0 - l1) * fq[2]), cov[vi[k]] += ap;
      continue;
    }
    for (int j = 0; j < 3; j++) {
      double q4[4][2], sub[PMAX][2];
      corner_quad(Q, j, q4);
      memcpy(sub, poly, (size_t)np * sizeof *poly);
      int ns = clip_quad(sub, np, q4);
      if (ns < 3) continue;
      double sx, sy, as = poly_area((const double(*)[2])sub, ns, &sx, &sy);
      if (as > 0) mass[vi[k]] += as * fq[j], cov[vi[k]] += as;
    }
  }
}

/* a mesh of n nodes and nt triangles tri (`which`: old or new) fit to map from or to */
static int check_mesh(const char *which, size_t n, size_t nt, const size_t *tri, char *err, size_t len) {
  if (n < 3 || nt < 1) {
    snprintf(err, len, "remap: empty %s mesh (%zu nodes, %zu triangles)", which, n, nt);
    return -1;
  }
  for (size_t k = 0; k < 3 * nt; k++)
    if (tri[k] >= n) {
      snprintf(err, len, "remap: %s triangle %zu has a node out of range", which, k / 3);
      return -1;
    }
  return 0;
}

static int remap(int cells, size_t n0, const double *xy0, size_t nt0, const size_t *tri0, const double *f0, size_t n1,
                 const double *xy1, size_t nt1, const size_t *tri1, double *f1, double *uncovered, char *err,
                 size_t len) {
  if (check_mesh("old", n0, nt0, tri0, err, len) || check_mesh("new", n1, nt1, tri1, err, len)) return -1;
  bgrid G = {0};
  unsigned *stamp = calloc(nt0, sizeof *stamp), st = 0;
  double *mass = calloc(n1, sizeof *mass), *cov = calloc(n1, sizeof *cov), *area = calloc(n1, sizeof *area);
  int rc = -1;
  if (!stamp || !mass || !cov || !area || bgrid_build(&G, n0, xy0, nt0, tri0)) {
    snprintf(err, len, "remap: out of memory (%zu -> %zu nodes)", n0, n1);
    goto done;
  }
  for (size_t t = 0; t < nt1; t++) {
    const double *P[3];
    ccw(xy1, &tri1[3 * t], P);
    size_t vi[3]; /* the node of each P */
    for (int k = 0; k < 3; k++) vi[k] = (size_t)(P[k] - xy1) / 2;
    double at = 0.5 * num_area2(P[0], P[1], P[2]);
    if (!(at > 0)) {
      snprintf(err, len, "remap: new triangle %zu is degenerate", t);
      goto done;
    }
    for (int k = 0; k < 3; k++) area[vi[k]] += at / 3;
    double box[4];
    tri_box(xy1, &tri1[3 * t], box);
    if (box[1] < G.x0 || box[0] > G.x1 || box[3] < G.y0 || box[2] > G.y1) continue;
    if (++st == 0) memset(stamp, 0, nt0 * sizeof *stamp), st = 1;
    for (size_t i = bx(&G, box[0]); i <= bx(&G, box[1]); i++)
      for (size_t j = by(&G, box[2]); j <= by(&G, box[3]); j++)
        for (size_t p = G.b0[i * G.ny + j]; p < G.b0[i * G.ny + j + 1]; p++) {
          size_t u = G.bl[p];
          if (stamp[u] == st) continue;
          stamp[u] = st;
          const double *Q[3];
          ccw(xy0, &tri0[3 * u], Q);
          double fq[3];
          for (int k = 0; k < 3; k++) fq[k] = f0[(size_t)(Q[k] - xy0) / 2];
          corner_cells(P, vi, Q, fq, cells, mass, cov);
        }
  }
  double unc = 0;
  for (size_t k = 0; k < n1; k++) {
    if (!(area[k] > 0)) { /* a node of no triangle: nothing to carry */
      f1[k] = 0;
      continue;
    }
    if (!(cov[k] > 1e-12 * area[k])) {
      snprintf(err, len, "remap: new node %zu at (%g, %g) lies outside the old mesh", k, xy1[2 * k], xy1[2 * k + 1]);
      goto done;
    }
    f1[k] = mass[k] / cov[k];
    unc += fmax(0, area[k] - cov[k]);
  }
  if (uncovered) *uncovered = unc;
  rc = 0;
done:
  free(G.b0), free(G.bl), free(stamp), free(mass), free(cov), free(area);
  return rc;
}

int film_remap(size_t n0, const double *xy0, size_t nt0, const size_t *tri0, const double *f0, size_t n1,
               const double *xy1, size_t nt1, const size_t *tri1, double *f1, double *uncovered, char *err,
               size_t len) {
  return remap(0, n0, xy0, nt0, tri0, f0, n1, xy1, nt1, tri1, f1, uncovered, err, len);
}

int film_remap_cells(size_t n0, const double *xy0, size_t nt0, const size_t *tri0, const double *f0, size_t n1,
                     const double *xy1, size_t nt1, const size_t *tri1, double *f1, double *uncovered, char *err,
                     size_t len) {
  return remap(1, n0, xy0, nt0, tri0, f0, n1, xy1, nt1, tri1, f1, uncovered, err, len);
}

/* ---- the second-order finite-volume transfer ----------------------------- */

/* M u = |D| f on the mesh (n, xy, nt, tri): M the P1 mass of the median-dual
 * cells, M_ij = int_{D_i} phi_j dA (each corner cell of a triangle T, of area
 * T/3, holds 11/18 of its own vertex's hat mean and 7/36 of each other's);
 * symmetric, positive definite and diagonally dominant (11/18 against 7/18 a
 * row): CG with Jacobi, to round-off in the Jacobi-scaled residual (each
 * cell's mean: the cells range over 1e4 in area, so the plain residual would
 * leave the smallest, the line's, to a fraction of theirs), its 2-norm to
 * 1e-14 / sqrt(n) so that every cell's is at round-off.  u: the nodal values whose P1
 * interpolant has the cell means f. */
static int reconstruct(size_t n, const double *xy, size_t nt, const size_t *tri, const double *f, double *u, char *err,
                       size_t len) {
  if (filmts_init()) {
    snprintf(err, len, "remap: PETSc would not start");
    return -1;
  }
  PetscInt *nnz = calloc(n, sizeof *nnz);
  double *rhs = calloc(n, sizeof *rhs);
  Mat M = NULL;
  Vec b = NULL, x = NULL;
  KSP ksp = NULL;
  int rc = -1;
  if (!nnz || !rhs) {
    snprintf(err, len, "remap: out of memory (%zu nodes)", n);
    goto done;
  }
  for (size_t t = 0; t < nt; t++)
    for (int k = 0; k < 3; k++) nnz[tri[3 * t + k]] += 2;
  for (size_t i = 0; i < n; i++) nnz[i] = nnz[i] + 1 < (PetscInt)n ? nnz[i] + 1 : (PetscInt)n; /* 1: no triangle */
  if (MatCreateSeqAIJ(PETSC_COMM_SELF, (PetscInt)n, (PetscInt)n, 0, nnz, &M)) goto petsc;
  for (size_t t = 0; t < nt; t++) {
    const size_t *v = &tri[3 * t];
    double a3 = 0.5 * fabs(num_area2(&xy[2 * v[0]], &xy[2 * v[1]], &xy[2 * v[2]])) / 3;
    PetscInt idx[3] = {(PetscInt)v[0], (PetscInt)v[1], (PetscInt)v[2]};
    PetscScalar m[9];
    for (int i = 0; i < 3; i++) {
      rhs[v[i]] += a3 * f[v[i]];
      for (int j = 0; j < 3; j++) m[3 * i + j] = a3 * (i == j ? 11.0 / 18 : 7.0 / 36);
    }
    if (MatSetValues(M, 3, idx, 3, idx, m, ADD_VALUES)) goto petsc;
  }
  for (size_t i = 0; i < n; i++) /* a node of no triangle: u = f there */
    if (nnz[i] == 1) {
      PetscInt ii = (PetscInt)i;
      PetscScalar one = 1;
      if (MatSetValues(M, 1, &ii, 1, &ii, &one, ADD_VALUES)) goto petsc;
    }
  if (MatAssemblyBegin(M, MAT_FINAL_ASSEMBLY) || MatAssemblyEnd(M, MAT_FINAL_ASSEMBLY)) goto petsc;
  if (VecCreateSeqWithArray(PETSC_COMM_SELF, 1, (PetscInt)n, rhs, &b) ||
      VecCreateSeqWithArray(PETSC_COMM_SELF, 1, (PetscInt)n, u, &x))
    goto petsc;
  for (size_t i = 0; i < n; i++) u[i] = f[i]; /* the first guess: the cell means themselves */
  PC pc;
  if (KSPCreate(PETSC_COMM_SELF, &ksp) || KSPSetOperators(ksp, M, M) || KSPSetType(ksp, KSPCG) ||
      KSPGetPC(ksp, &pc) || PCSetType(pc, PCJACOBI) || KSPSetInitialGuessNonzero(ksp, PETSC_TRUE) ||
      KSPSetTolerances(ksp, 1e-14 / sqrt((double)n), 0, PETSC_DEFAULT, 1000) || KSPSetNormType(ksp, KSP_NORM_PRECONDITIONED) ||
      KSPSolve(ksp, b, x))
    goto petsc;
  KSPConvergedReason why;
  KSPGetConvergedReason(ksp, &why);
  if (why < 0) { /* CG stalls only at round-off here: accept every cell's mean to 1e-12 of the largest */
    Vec r;
    PetscReal rn, bn;
    Vec d;
    VecDuplicate(b, &r), VecDuplicate(b, &d);
    MatMult(M, x, r);
    VecAXPY(r, -1, b);
    MatGetDiagonal(M, d);
    VecPointwiseDivide(r, r, d);
    VecNorm(r, NORM_INFINITY, &rn);
    VecPointwiseDivide(d, b, d);
    VecNorm(d, NORM_INFINITY, &bn);
    VecDestroy(&r), VecDestroy(&d);
    if (!(rn <= 1e-12 * bn)) {
      snprintf(err, len, "remap: the reconstruction's CG did not converge (reason %d, residual %.2e of the load)",
               (int)why, (double)(rn / bn));
      goto done;
    }
  }
  rc = 0;
  goto done;
petsc:
  snprintf(err, len, "remap: a PETSc call failed (the reconstruction of %zu nodes)", n);
done:
  KSPDestroy(&ksp), VecDestroy(&b), VecDestroy(&x), MatDestroy(&M);
  free(nnz), free(rhs);
  return rc;
}

int film_remap_fv(size_t n0, const double *xy0, size_t nt0, const size_t *tri0, const double *f0, size_t n1,
                  const double *xy1, size_t nt1, const size_t *tri1, double floor_frac, double *f1, double *theta,
                  double *uncovered, char *err, size_t len) {
  double *u = malloc((n0 ? n0 : 1) * sizeof *u), *lo = floor_frac > 0 ? malloc((n1 ? n1 : 1) * sizeof *lo) : NULL;
  int rc = -1;
  if (!u || (floor_frac > 0 && !lo)) {
    snprintf(err, len, "remap: out of memory (%zu -> %zu nodes)", n0, n1);
    goto done;
  }
  if (check_mesh("old", n0, nt0, tri0, err, len) || reconstruct(n0, xy0, nt0, tri0, f0, u, err, len) ||
      remap(0, n0, xy0, nt0, tri0, u, n1, xy1, nt1, tri1, f1, uncovered, err, len))
    goto done;
  double th = 1;
  if (floor_frac > 0) { /* the limiter: no new cell below floor_frac of its first-order mean */
    if (remap(1, n0, xy0, nt0, tri0, f0, n1, xy1, nt1, tri1, lo, NULL, err, len)) goto done;
    for (size_t k = 0; k < n1; k++) {
      double m = floor_frac * lo[k];
      if (f1[k] < m && lo[k] > m) th = fmin(th, (lo[k] - m) / (lo[k] - f1[k]));
    }
    if (th < 1)
      for (size_t k = 0; k < n1; k++) f1[k] = lo[k] + th * (f1[k] - lo[k]);
  }
  if (theta) *theta = th;
  rc = 0;
done:
  free(u), free(lo);
  return rc;
}
