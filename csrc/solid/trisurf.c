/* trisurf.c -- the P1 half-space operator on a triangle mesh (see trisurf.h). */
#include "solid/trisurf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct trisurf {
  size_t n, nt;
  double *xy;     /* 2 n */
  size_t *tri;    /* 3 nt, counter-clockwise */
  size_t *adj0;   /* n + 1: node j's triangles are adj[adj0[j] .. adj0[j + 1]) */
  size_t *adj;    /* triangle * 3 + local vertex */
  double *ext;    /* n */
  double *tdiam;  /* nt: each triangle's longest edge */
  double *qp;     /* 35 nt: each triangle's far-field rule (hat_potential) */
  int m, ng;      /* sector pi / m, 2 m images (1 without) */
  int comp;       /* what trisurf_fill gives: 0 normal, 1 / 2 the tangential x / y component */
  double c;       /* 1 / (pi E*) */
  double ct;      /* (1 - 2 nu)(1 + nu) / (2 pi Y): the tangential response */
  long *colpos;   /* n: a block's column of each node, -1 (fill's scratch) */
  size_t *tlist;  /* nt: the triangles a block's columns touch */
  unsigned *tstamp, stamp;
};

/* ln(s + rho) without cancellation for s < 0: (s + rho)(rho - s) = d^2 */
/* the 7-point degree-5 rule of D. A. Dunavant (IJNME 21 (1985) 1129):
 * barycentric points and weights (summing to 1) */
static const double DUN_W[3] = {0.225, 0.132394152788506, 0.125939180544827};
static const double DUN_A[3] = {1.0 / 3, 0.059715871789770, 0.797426985353087};
static const double DUN_B[3] = {1.0 / 3, 0.470142064105115, 0.101286507323456};

/* int_T lambda_k(y) / |x - y| dA for the three hats (barycentric
 * coordinates) of the triangle P[0..2] (counter-clockwise, diameter diam):
 * exact; at a distance from the centroid over FAR diameters the degree-5
 * rule (qp: its points and the hats' weights, 5 per point), whose relative
 * error there is below ~(1 / FAR)^6 (test_trisurf tri_kernel measures it
 * against the exact form: 1.4e-9 at 11 diameters) */
#define FAR 10.0

/* is x beyond FAR diameters from the triangle's centroid (the far rule's domain) */
static int far_from(const double *x, const double *const P[3], double diam) {
  double gx = (P[0][0] + P[1][0] + P[2][0]) / 3 - x[0], gy = (P[0][1] + P[1][1] + P[2][1]) / 3 - x[1];
  return gx * gx + gy * gy > FAR * FAR * diam * diam;
}

/* What both exact kernels integrate with, about x: the triangle P as the
 * signed sum of the triangles (x, A, B) on its edges (A = P[e], B = P[e+1]),
 * each with c = (A - x) x (B - A) (twice its signed area), the edge's
 * length l, x's distance d from the edge's line and its foot's position s0
 * (s1 = s0 + l) along it, and |A - x|, |B - x|; no area: skip.  lam: the
 * hats' linear extensions at x. */
typedef struct {
  double Lx, Ly, l, l2, ax, ay, c, d, s0, s1, r0, r1;
  int skip;
} tri_edge;

static void near_geometry(const double *x, const double *const P[3], double lam[3], tri_edge E[3]) {
  double area2 = (P[1][0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[1][1] - P[0][1]) * (P[2][0] - P[0][0]);
  double rv[3]; /* |P_k - x| */
  for (int k = 0; k < 3; k++) {
    const double *B = P[(k + 1) % 3], *C = P[(k + 2) % 3];
    lam[k] = ((B[0] - x[0]) * (C[1] - x[1]) - (B[1] - x[1]) * (C[0] - x[0])) / area2;
    double dx = P[k][0] - x[0], dy = P[k][1] - x[1];
    rv[k] = sqrt(dx * dx + dy * dy);
  }
  for (int a = 0; a < 3; a++) {
    int b = (a + 1) % 3;
    const double *A = P[a], *B = P[b];
    tri_edge *e = &E[a];
    e->Lx = B[0] - A[0], e->Ly = B[1] - A[1], e->l2 = e->Lx * e->Lx + e->Ly * e->Ly, e->l = sqrt(e->l2);
    e->ax = A[0] - x[0], e->ay = A[1] - x[1];
    e->c = e->ax * e->Ly - e->ay * e->Lx;
    e->d = fabs(e->c) / e->l;
    e->skip = e->d <= 1e-13 * e->l;
    e->s0 = (e->ax * e->Lx + e->ay * e->Ly) / e->l, e->s1 = e->s0 + e->l, e->r0 = rv[a], e->r1 = rv[b];
  }
}

/* int_T lambda_k(y) / |x - y| dA for the three hats (barycentric
 * coordinates) of the triangle P[0..2] (counter-clockwise, diameter diam):
 * exact (near_geometry: in polar coordinates about x the 1/rho cancels the
 * area element, and int_(x,A,B) f / rho dA = c int_0^1 (f(x) + f(y(t))) /
 * (2 rho(t)) dt along the edge, two logarithms); at a distance from the
 * centroid over FAR diameters the degree-5 rule (qp: its points and the
 * hats' weights, 5 per point), whose relative error there is below
 * ~(1 / FAR)^6 (test_trisurf tri_kernel measures it against the exact form:
 * 1.4e-9 at 11 diameters) */
static void hat_potential(const double *x, const double *const P[3], double diam, const double *qp, double out[3]) {
  out[0] = out[1] = out[2] = 0;
  if (far_from(x, P, diam)) {
    for (int q = 0; q < 7; q++, qp += 5) { /* x, y, and the three hats' weights */
      double yx = qp[0] - x[0], yy = qp[1] - x[1], w = 1 / sqrt(yx * yx + yy * yy);
      out[0] += w * qp[2], out[1] += w * qp[3], out[2] += w * qp[4];
    }
    return;
  }
  double lam[3];
  tri_edge E[3];
  near_geometry(x, P, lam, E);
  for (int a = 0; a < 3; a++) {
    const tri_edge *e = &E[a];
    if (e->skip) continue;
    int b = (a + 1) % 3;
    double l = e->l, s0 = e->s0, s1 = e->s1, r0 = e->r0, r1 = e->r1, d2 = e->d * e->d;
    /* ln((s1 + rho1) / (s0 + rho0)), each factor without cancellation ((s + rho)(rho - s) = d^2) */
    double f1 = s1 >= 0 ? s1 + r1 : d2 / (r1 - s1), f0 = s0 >= 0 ? s0 + r0 : d2 / (r0 - s0);
    double J0 = log(f1 / f0) / l;                  /* int_0^1 dt / rho */
    double J1 = ((r1 - r0) - s0 * l * J0) / e->l2; /* int_0^1 t dt / rho */
    for (int k = 0; k < 3; k++) {
      double fa = k == a, fb = k == b;
      out[k] += 0.5 * e->c * ((lam[k] + fa) * J0 + (fb - fa) * J1);
    }
  }
}

/* int_T lambda_k(y) (y - x) / |y - x|^2 dA for the three hats (out[2k],
 * out[2k + 1]: x and y): the kernel of the tangential surface displacement.
 * Exact as hat_potential (near_geometry), and in polar coordinates about x
 * int_(x,A,B) f(y) (y - x) / rho^2 dA = c int_0^1 (y(t) - x) (f(x) + f(y(t)))
 * / (2 rho(t)^2) dt along y(t) = A + t (B - A) (the ray's integral of a
 * linear f is its mean times the ray's length, and dtheta = c / rho^2 dt),
 * which needs M_k = int_0^1 t^k / rho^2 dt: rho^2 = (l t + s0)^2 + d^2, so
 * M0 = atan2(l d, d^2 + s0 s1) / (l d), M1 = (ln(r1 / r0) - s0 l M0) / l^2
 * and l^2 M2 + 2 s0 l M1 + r0^2 M0 = 1.  Beyond FAR diameters the same
 * degree-5 rule as hat_potential. */
static void hat_tangent(const double *x, const double *const P[3], double diam, const double *qp, double out[6]) {
  for (int k = 0; k < 6; k++) out[k] = 0;
  if (far_from(x, P, diam)) {
    for (int q = 0; q < 7; q++, qp += 5) {
      double yx = qp[0] - x[0], yy = qp[1] - x[1], w = 1 / (yx * yx + yy * yy);
      for (int k = 0; k < 3; k++) out[2 * k] += w * yx * qp[2 + k], out[2 * k + 1] += w * yy * qp[2 + k];
    }
    return;
  }
  double lam[3];
  tri_edge E[3];
  near_geometry(x, P, lam, E);
  for (int a = 0; a < 3; a++) {
    const tri_edge *e = &E[a];
    if (e->skip) continue;
    int b = (a + 1) % 3;
    double l = e->l, l2 = e->l2, d = e->d, s0 = e->s0;
    double M0 = atan2(l * d, d * d + s0 * e->s1) / (l * d);
    double M1 = (log(e->r1 / e->r0) - s0 * l * M0) / l2;
    double M2 = (1 - 2 * s0 * l * M1 - e->r0 * e->r0 * M0) / l2;
    for (int k = 0; k < 3; k++) {
      double g0 = lam[k] + (k == a), g1 = (double)(k == b) - (double)(k == a);
      out[2 * k] += 0.5 * e->c * (e->ax * g0 * M0 + (e->ax * g1 + e->Lx * g0) * M1 + e->Lx * g1 * M2);
      out[2 * k + 1] += 0.5 * e->c * (e->ay * g0 * M0 + (e->ay * g1 + e->Ly * g0) * M1 + e->Ly * g1 * M2);
    }
  }
}

/* the images g x of x (ng points) and, for the tangential kernel, the
 * inverse maps g^-1 (4 per image, row-major; NULL: not wanted): a load on
 * the image g T seen from x is the load on T seen from g^-1 x, its vector
 * turned back by g (g's rotations by 2 pi g / m, and the reflections
 * y -> -y followed by them, which are their own inverses) */
static void images(const trisurf *K, const double *x, double *ix, double *M) {
  if (K->m == 0) {
    ix[0] = x[0], ix[1] = x[1];
    if (M) M[0] = 1, M[1] = 0, M[2] = 0, M[3] = 1;
    return;
  }
  double r = hypot(x[0], x[1]), t = atan2(x[1], x[0]);
  for (int g = 0; g < K->ng; g++) {
    double th = 2 * M_PI * (g < K->m ? g : g - K->m) / K->m, tg = g < K->m ? t + th : -t + th;
    ix[2 * g] = r * cos(tg), ix[2 * g + 1] = r * sin(tg);
    if (!M) continue;
    double cs = cos(th), sn = sin(th), *Mg = M + 4 * g;
    if (g < K->m) /* g = R(th), g^-1 = R(-th) */
      Mg[0] = cs, Mg[1] = sn, Mg[2] = -sn, Mg[3] = cs;
    else /* g = R(th) F = g^-1 */
      Mg[0] = cs, Mg[1] = sn, Mg[2] = sn, Mg[3] = -cs;
  }
}

/* the hats' responses of triangle P at x over every image: K->comp 0 the
 * normal potentials (o[k]), else the tangential vectors (o[2k], o[2k+1]) */
static void hat_images(const trisurf *K, const double *ix, const double *M, const double *const P[3], size_t t,
                       double o[6]) {
  for (int k = 0; k < 6; k++) o[k] = 0;
  for (int g = 0; g < K->ng; g++) {
    double og[6];
    if (K->comp == 0) {
      hat_potential(ix + 2 * g, P, K->tdiam[t], K->qp + 35 * t, og);
      o[0] += og[0], o[1] += og[1], o[2] += og[2];
      continue;
    }
    hat_tangent(ix + 2 * g, P, K->tdiam[t], K->qp + 35 * t, og);
    const double *Mg = M + 4 * g;
    for (int k = 0; k < 3; k++) {
      double vx = og[2 * k], vy = og[2 * k + 1];
      o[2 * k] += Mg[0] * vx + Mg[1] * vy, o[2 * k + 1] += Mg[2] * vx + Mg[3] * vy;
    }
  }
}

/* hat k's entry of o (hat_images) for K->comp, with its constant */
static double hat_entry(const trisurf *K, const double o[6], int k) {
  return K->comp == 0 ? K->c * o[k] : K->ct * o[2 * k + K->comp - 1];
}

/* every triangle that touches one of the block's columns is integrated
 * once per row and image, and gives its three hats to the columns that
 * are theirs (fill is sequential: K's scratch) */
void trisurf_fill(void *ctx, const size_t *rows, size_t nr, const size_t *cols, size_t nc, double *out) {
  trisurf *K = ctx;
  double ix[128], M[256];
  size_t nl = 0;
  if (++K->stamp == 0) memset(K->tstamp, 0, K->nt * sizeof *K->tstamp), K->stamp = 1;
  for (size_t b = 0; b < nc; b++) {
    size_t j = cols[b];
    K->colpos[j] = (long)b;
    for (size_t p = K->adj0[j]; p < K->adj0[j + 1]; p++) {
      size_t t = K->adj[p] / 3;
      if (K->tstamp[t] != K->stamp) K->tstamp[t] = K->stamp, K->tlist[nl++] = t;
    }
  }
  memset(out, 0, nr * nc * sizeof *out);
  for (size_t a = 0; a < nr; a++) {
    images(K, K->xy + 2 * rows[a], ix, K->comp ? M : NULL);
    double *o_row = out + a * nc;
    for (size_t l = 0; l < nl; l++) {
      const size_t *v = K->tri + 3 * K->tlist[l];
      const double *P[3] = {K->xy + 2 * v[0], K->xy + 2 * v[1], K->xy + 2 * v[2]};
      double o[6];
      hat_images(K, ix, M, P, K->tlist[l], o);
      for (int k = 0; k < 3; k++) {
        long pb = K->colpos[v[k]];
        if (pb >= 0) o_row[pb] += hat_entry(K, o, k);
      }
    }
  }
  for (size_t b = 0; b < nc; b++) K->colpos[cols[b]] = -1;
}

void trisurf_row(const trisurf *K, size_t i, double *row) {
  double ix[128], M[256];
  images(K, K->xy + 2 * i, ix, K->comp ? M : NULL);
  memset(row, 0, K->n * sizeof *row);
  for (size_t t = 0; t < K->nt; t++) {
    const size_t *v = K->tri + 3 * t;
    const double *P[3] = {K->xy + 2 * v[0], K->xy + 2 * v[1], K->xy + 2 * v[2]};
    double o[6];
    hat_images(K, ix, M, P, t, o);
    for (int k = 0; k < 3; k++) row[v[k]] += hat_entry(K, o, k);
  }
}

void trisurf_set_component(trisurf *K, int comp) { K->comp = comp >= 0 && comp <= 2 ? comp : 0; }

const double *trisurf_ext(const trisurf *K) { return K->ext; }

trisurf *trisurf_new(size_t n, const double *xy, size_t nt, const size_t *tri, int m, double Y, double nu,
                     char *err, size_t len) {
  if (n < 3 || nt < 1 || !(Y > 0) || !(nu > -1 && nu < 0.5) || m < 0 || m > 32) {
    snprintf(err, len, "trisurf: bad input (%zu nodes, %zu triangles, Y = %g, nu = %g, m = %d)", n, nt, Y, nu, m);
    return NULL;
  }
  trisurf *K = calloc(1, sizeof *K);
  if (!K) goto oom;
  K->n = n, K->nt = nt, K->m = m, K->ng = m > 0 ? 2 * m : 1;
  K->c = (1 - nu * nu) / (M_PI * Y);
  K->ct = (1 - 2 * nu) * (1 + nu) / (2 * M_PI * Y);
  K->xy = malloc(2 * n * sizeof *K->xy);
  K->tri = malloc(3 * nt * sizeof *K->tri);
  K->adj0 = calloc(n + 1, sizeof *K->adj0);
  K->adj = malloc(3 * nt * sizeof *K->adj);
  K->ext = calloc(n, sizeof *K->ext);
  K->colpos = malloc(n * sizeof *K->colpos);
  K->tdiam = calloc(nt, sizeof *K->tdiam);
  K->qp = malloc(35 * nt * sizeof *K->qp);
  K->tlist = malloc(nt * sizeof *K->tlist);
  K->tstamp = calloc(nt, sizeof *K->tstamp);
  if (!K->xy || !K->tri || !K->adj0 || !K->adj || !K->ext || !K->colpos || !K->tdiam || !K->qp || !K->tlist || !K->tstamp) goto oom;
  for (size_t j = 0; j < n; j++) K->colpos[j] = -1;
  memcpy(K->xy, xy, 2 * n * sizeof *xy);
  for (size_t t = 0; t < nt; t++) {
    const size_t *v = tri + 3 * t;
    if (v[0] >= n || v[1] >= n || v[2] >= n) {
      snprintf(err, len, "trisurf: triangle %zu has a node index out of range", t);
      trisurf_free(K);
      return NULL;
    }
    const double *p0 = xy + 2 * v[0], *p1 = xy + 2 * v[1], *p2 = xy + 2 * v[2];
    double a2 = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]);
    if (!(fabs(a2) > 0)) {
      snprintf(err, len, "trisurf: triangle %zu is degenerate", t);
      trisurf_free(K);
      return NULL;
    }
    size_t *w = K->tri + 3 * t;
    w[0] = v[0], w[1] = a2 > 0 ? v[1] : v[2], w[2] = a2 > 0 ? v[2] : v[1];
    for (int q = 0; q < 7; q++) {
      int cls = q == 0 ? 0 : (q + 2) / 3, rot = q == 0 ? 0 : (q - 1) % 3;
      double l[3] = {DUN_B[cls], DUN_B[cls], DUN_B[cls]}, *o = K->qp + 35 * t + 5 * q;
      l[rot] = DUN_A[cls];
      o[0] = o[1] = 0;
      for (int k = 0; k < 3; k++) {
        o[0] += l[k] * xy[2 * w[k]], o[1] += l[k] * xy[2 * w[k] + 1];
        o[2 + k] = DUN_W[cls] * 0.5 * fabs(a2) * l[k];
      }
    }
    for (int k = 0; k < 3; k++) {
      K->adj0[w[k] + 1]++;
      for (int q = 0; q < 3; q++) {
        const double *a = xy + 2 * w[k], *b = xy + 2 * w[q];
        K->ext[w[k]] = fmax(K->ext[w[k]], hypot(a[0] - b[0], a[1] - b[1]));
        K->tdiam[t] = fmax(K->tdiam[t], hypot(a[0] - b[0], a[1] - b[1]));
      }
    }
  }
  for (size_t j = 0; j < n; j++) K->adj0[j + 1] += K->adj0[j];
  size_t *pos = malloc(n * sizeof *pos);
  if (!pos) goto oom;
  memcpy(pos, K->adj0, n * sizeof *pos);
  for (size_t t = 0; t < nt; t++)
    for (int k = 0; k < 3; k++) K->adj[pos[K->tri[3 * t + k]]++] = 3 * t + (size_t)k;
  free(pos);
  return K;
oom:
  snprintf(err, len, "trisurf: out of memory (%zu nodes)", n);
  trisurf_free(K);
  return NULL;
}

void trisurf_free(trisurf *K) {
  if (!K) return;
  free(K->xy), free(K->tri), free(K->adj0), free(K->adj), free(K->ext), free(K->colpos), free(K->tdiam), free(K->qp), free(K->tlist), free(K->tstamp);
  free(K);
}

/* the operator's context: the normal H-matrix and, with a tangential part,
 * the H-matrices of the displacement's x and y components at the nodes,
 * read at the film's edges as the mean of their two nodes along the edge */
typedef struct {
  hmat *Hz, *Hx, *Hy;
  size_t ne, *e;    /* the edges (L, R) */
  double *tau;      /* 2 ne: half the unit vector from L to R */
  double *ux, *uy;  /* n: scratch */
} tsop;

static void hm_apply(const surfop *op, const double *q, double *u) {
  const tsop *c = op->ctx;
  hmat_apply(c->Hz, q, u);
}
static void hm_apply_t(const surfop *op, const double *q, double *v) {
  const tsop *c = op->ctx;
  hmat_apply(c->Hx, q, c->ux);
  hmat_apply(c->Hy, q, c->uy);
  for (size_t e = 0; e < c->ne; e++) {
    size_t L = c->e[2 * e], R = c->e[2 * e + 1];
    v[e] = (c->ux[L] + c->ux[R]) * c->tau[2 * e] + (c->uy[L] + c->uy[R]) * c->tau[2 * e + 1];
  }
}
static void hm_destroy(surfop *op) {
  tsop *c = op->ctx;
  if (!c) return;
  hmat_free(c->Hz), hmat_free(c->Hx), hmat_free(c->Hy);
  free(c->e), free(c->tau), free(c->ux), free(c->uy), free(c);
}
static void hm_aggregate(const surfop *op, const size_t *agg, size_t m, double *Gc) {
  const tsop *c = op->ctx;
  hmat_aggregate(c->Hz, agg, m, Gc);
}

/* the H-matrix's dense-block entries between nodes closer than
 * NEAR (ext_i + ext_k): each node's first ring of neighbours and a little
 * more, the near field a preconditioner keeps */
#define NEAR 1.0
static int near_field(const hmat *H, const trisurf *K, surfop *op) {
  size_t *ia, *ja;
  double *va;
  if (hmat_near_csr(H, &ia, &ja, &va)) return -1;
  size_t n = K->n, out = 0;
  for (size_t i = 0; i < n; i++) {
    size_t p0 = ia[i], p1 = ia[i + 1];
    ia[i] = out;
    for (size_t p = p0; p < p1; p++) {
      size_t k = ja[p];
      double d = hypot(K->xy[2 * i] - K->xy[2 * k], K->xy[2 * i + 1] - K->xy[2 * k + 1]);
      if (d <= NEAR * (K->ext[i] + K->ext[k])) ja[out] = k, va[out++] = va[p];
    }
  }
  ia[n] = out;
  op->near_ia = ia, op->near_ja = ja, op->near_va = va;
  return 0;
}

surfop *surfop_trisurf(size_t n, const double *xy, size_t nt, const size_t *tri, int m, double Y, double nu,
                       size_t ne, const size_t *e, const hmat_opts *o, hmat_stats *st, char *err, size_t len) {
  return surfop_trisurf_part(n, xy, nt, tri, m, Y, nu, ne, e, o, NULL, NULL, st, err, len);
}

surfop *surfop_trisurf_part(size_t n, const double *xy, size_t nt, const size_t *tri, int m, double Y, double nu,
                            size_t ne, const size_t *e, const hmat_opts *o, const unsigned char *fixed, surfop *prev,
                            hmat_stats *st, char *err, size_t len) {
  tsop *pc = prev && prev->destroy == hm_destroy ? prev->ctx : NULL; /* the matrices to take the fixed part from */
  trisurf *K = trisurf_new(n, xy, nt, tri, m, Y, nu, err, len);
  if (!K) return NULL;
  hmat_opts ho = o ? *o : (hmat_opts){0};
  ho.m = m;
  surfop *op = calloc(1, sizeof *op);
  tsop *c = calloc(1, sizeof *c);
  if (!op || !c) goto oom;
  op->ctx = c, op->destroy = hm_destroy;
  c->Hz = hmat_build_part(n, K->xy, K->ext, trisurf_fill, K, &ho, fixed, pc ? pc->Hz : NULL, err, len);
  if (!c->Hz) goto fail;
  if (near_field(c->Hz, K, op)) goto oom;
  if (st) hmat_get_stats(c->Hz, st);
  if (ne > 0) {
    c->ne = ne, c->e = malloc(2 * ne * sizeof *c->e), c->tau = malloc(2 * ne * sizeof *c->tau);
    c->ux = malloc(n * sizeof *c->ux), c->uy = malloc(n * sizeof *c->uy);
    if (!c->e || !c->tau || !c->ux || !c->uy) goto oom;
    for (size_t k = 0; k < ne; k++) {
      size_t L = e[2 * k], R = e[2 * k + 1];
      if (L >= n || R >= n || L == R) {
        snprintf(err, len, "trisurf: edge %zu (%zu, %zu) is not an edge of %zu nodes", k, L, R, n);
        goto fail;
      }
      double dx = xy[2 * R] - xy[2 * L], dy = xy[2 * R + 1] - xy[2 * L + 1], l = hypot(dx, dy);
      c->e[2 * k] = L, c->e[2 * k + 1] = R, c->tau[2 * k] = 0.5 * dx / l, c->tau[2 * k + 1] = 0.5 * dy / l;
    }
    trisurf_set_component(K, 1);
    c->Hx = hmat_build_part(n, K->xy, K->ext, trisurf_fill, K, &ho, fixed, pc ? pc->Hx : NULL, err, len);
    trisurf_set_component(K, 2);
    c->Hy = c->Hx ? hmat_build_part(n, K->xy, K->ext, trisurf_fill, K, &ho, fixed, pc ? pc->Hy : NULL, err, len) : NULL;
    if (!c->Hy) goto fail;
    if (st) { /* the three matrices' storage together */
      hmat_stats sx, sy;
      hmat_get_stats(c->Hx, &sx), hmat_get_stats(c->Hy, &sy);
      st->bytes += sx.bytes + sy.bytes;
      st->reused_blocks += sx.reused_blocks + sy.reused_blocks;
      st->compression = st->bytes / (8.0 * (double)n * (double)n);
    }
    op->ne = ne, op->apply_t = hm_apply_t;
  }
  trisurf_free(K);
  op->n = n, op->apply = hm_apply, op->aggregate = hm_aggregate;
  return op;
oom:
  snprintf(err, len, "trisurf: out of memory (%zu nodes)", n);
fail:
  trisurf_free(K);
  surfop_free(op);
  if (!op) free(c);
  return NULL;
}
