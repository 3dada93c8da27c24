/* filmop.c -- see filmop.h. */
#include "solid/filmop.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/num.h"
#include "solid/halfspace.h"

int filmop_init(filmop *f, const double *r_fe, size_t n_fe, const double *Gz_fe,
                const double *Gr_fe, size_t m, double Y, double nu) {
  memset(f, 0, sizeof *f);
  if (m < 2 || m > n_fe) return -1;
  f->m = m, f->Y = Y, f->nu = nu;
  f->rf = malloc(m * sizeof *f->rf);
  f->Cz = malloc(m * m * sizeof *f->Cz);
  f->Cr = malloc(m * m * sizeof *f->Cr);
  if (!f->rf || !f->Cz || !f->Cr) {
    filmop_free(f);
    return -1;
  }
  memcpy(f->rf, r_fe, m * sizeof *r_fe);
  halfspace_axi_compliance(f->rf, m, Y, nu, f->Cz, f->Cr);
  for (size_t i = 0; i < m; i++)
    for (size_t j = 0; j < m; j++) {
      f->Cz[i * m + j] = Gz_fe[i * n_fe + j] - f->Cz[i * m + j];
      f->Cr[i * m + j] = Gr_fe[i * n_fe + j] - f->Cr[i * m + j];
    }
  return 0;
}

void filmop_free(filmop *f) {
  free(f->rf);
  free(f->Cz);
  free(f->Cr);
  memset(f, 0, sizeof *f);
}

/* FE element k with rf[k] <= x <= rf[k+1] and the weight of rf[k+1] */
static size_t locate(const double *rf, size_t m, double x, double *w) {
  size_t lo = 0, hi = m - 1;
  if (x <= rf[0]) {
    *w = 0;
    return 0;
  }
  if (x >= rf[m - 1]) {
    *w = 1;
    return m - 2;
  }
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (rf[mid] <= x) lo = mid; else hi = mid;
  }
  *w = (x - rf[lo]) / (rf[lo + 1] - rf[lo]);
  return lo;
}

/* The film's load on the FE hats, consistently: film hat b's force goes to
 * FE hat l in proportion to their overlap, W_lb = int phi_l phi_b r dr /
 * int phi_l r dr (a uniform film pressure is a uniform FE pressure, and
 * the force is kept: what lies beyond the FE arc goes to its last hat).
 * Point weights by position instead (b's whole force on the two FE nodes
 * round rho_b) leave FE hats between film nodes unloaded, a comb whose
 * phase changes as film nodes slide over the FE grid: on co-moving nodes
 * that made P behind the line rough by a few kPa.  CSR by film node
 * (*ia: n + 1, *il, *wv); 0 or -1 (memory). */
static int transfer(const filmop *f, const double *rho, size_t n, size_t **ia, size_t **il, double **wv) {
  size_t m = f->m, cap = 4 * (n + m) + 8, nnz = 0;
  const double *rf = f->rf;
  double *M = calloc(cap, sizeof *M); /* per (b, l) pair, accumulated in a small per-b window */
  size_t *col = malloc(cap * sizeof *col), *ptr = calloc(n + 1, sizeof *ptr);
  if (!M || !col || !ptr) {
    free(M), free(col), free(ptr);
    return -1;
  }
  static const double gx[2] = {0.2113248654051871, 0.7886751345948129}; /* 2-point Gauss on [0, 1] */
  for (size_t b = 0; b < n; b++) {
    ptr[b] = nnz;
    double lo = b > 0 ? rho[b - 1] : rho[0], hi = b + 1 < n ? rho[b + 1] : rho[n - 1];
    /* the FE hats that can overlap [lo, hi] */
    size_t l0 = 0, l1 = m - 1;
    while (l0 + 1 < m && rf[l0 + 1] <= lo) l0++;
    while (l1 > 0 && rf[l1 - 1] >= hi) l1--;
    if (nnz + (l1 - l0 + 1) > cap) {
      size_t nc = 2 * cap + (l1 - l0 + 1);
      double *M2 = realloc(M, nc * sizeof *M);
      if (M2) M = M2;
      size_t *c2 = M2 ? realloc(col, nc * sizeof *col) : NULL;
      if (!M2 || !c2) {
        free(M), free(col), free(ptr);
        return -1;
      }
      col = c2;
      memset(M + cap, 0, (nc - cap) * sizeof *M);
      cap = nc;
    }
    for (size_t l = l0; l <= l1; l++) col[nnz + (l - l0)] = l, M[nnz + (l - l0)] = 0;
    /* the film hat's two elements, cut at the FE nodes */
    for (int side = 0; side < 2; side++) {
      double a = side ? rho[b] : lo, c = side ? hi : rho[b];
      if (!(c > a)) continue;
      double x0 = a;
      while (x0 < c) {
        size_t e = l0; /* the FE element holding x0 (or the last one) */
        while (e + 1 < m && rf[e + 1] <= x0) e++;
        double x1 = e + 1 < m ? fmin(c, rf[e + 1]) : c;
        if (!(x1 > x0)) x1 = c;
        for (int q = 0; q < 2; q++) {
          double x = x0 + gx[q] * (x1 - x0), wq = 0.5 * (x1 - x0) * x;
          double pb = side ? (c - x) / (c - a) : (x - a) / (c - a); /* phi_b */
          if (e + 1 < m && x <= rf[m - 1]) {
            double u = (x - rf[e]) / (rf[e + 1] - rf[e]);
            M[nnz + (e - l0)] += wq * pb * (1 - u);
            if (e + 1 <= l1) M[nnz + (e + 1 - l0)] += wq * pb * u;
          } else { /* beyond the FE arc: the last hat */
            M[nnz + (l1 - l0)] += wq * pb;
          }
        }
        x0 = x1;
      }
    }
    for (size_t l = l0; l <= l1; l++) M[nnz + (l - l0)] *= 2 * M_PI / num_axi_hat_force(rf, m, l);
    nnz += l1 - l0 + 1;
  }
  ptr[n] = nnz;
  *ia = ptr, *il = col, *wv = M;
  return 0;
}

int filmop_build(const filmop *f, const double *rho, size_t n, double *Gz, double *Gr) {
  size_t m = f->m;
  halfspace_axi_compliance(rho, n, f->Y, f->nu, Gz, Gr);
  /* T = C W (m x n): film hat b -> FE hats l with the overlap weights */
  double *Tz = calloc(m * n, sizeof *Tz), *Tr = calloc(m * n, sizeof *Tr);
  size_t *k = malloc(n * sizeof *k), *ia = NULL, *il = NULL;
  double *w = malloc(n * sizeof *w), *wv = NULL;
  if (!Tz || !Tr || !k || !w || transfer(f, rho, n, &ia, &il, &wv)) {
    free(Tz), free(Tr), free(k), free(w);
    return -1;
  }
  for (size_t b = 0; b < n; b++) k[b] = locate(f->rf, m, rho[b], &w[b]);
  for (size_t i = 0; i < m; i++) {
    const double *cz = &f->Cz[i * m], *cr = &f->Cr[i * m];
    double *tz = &Tz[i * n], *tr = &Tr[i * n];
    for (size_t b = 0; b < n; b++) {
      double sz = 0, sr = 0;
      for (size_t p = ia[b]; p < ia[b + 1]; p++) sz += cz[il[p]] * wv[p], sr += cr[il[p]] * wv[p];
      tz[b] = sz, tr[b] = sr;
    }
  }
  /* G += I T: row a interpolates rows k[a], k[a]+1 of T */
  for (size_t a = 0; a < n; a++) {
    const double *t0 = &Tz[k[a] * n], *t1 = &Tz[(k[a] + 1) * n];
    const double *s0 = &Tr[k[a] * n], *s1 = &Tr[(k[a] + 1) * n];
    for (size_t b = 0; b < n; b++) {
      Gz[a * n + b] += (1 - w[a]) * t0[b] + w[a] * t1[b];
      if (Gr) Gr[a * n + b] += (1 - w[a]) * s0[b] + w[a] * s1[b];
    }
  }
  free(Tz), free(Tr), free(k), free(w), free(ia), free(il), free(wv);
  return 0;
}

/* ---- the mode-0 correction on a triangle mesh ----------------------------- */

typedef struct {
  surfop *base;
  const filmop *f;
  size_t *k;        /* FE element of each node */
  double *w;        /* weight of its right FE node */
  size_t *l0, *ia;  /* node j's FE hats l0[j] .. and its weights W[ia[j] .. ia[j + 1]) */
  double *W;        /* the pressure transfer: FE pressure l += W q_j */
  double *qf, *uf;  /* scratch: FE pressures, FE displacements (m) */
} axicorr;

static void ac_apply(const surfop *op, const double *q, double *u) {
  const axicorr *c = op->ctx;
  size_t m = c->f->m, n = op->n;
  c->base->apply(c->base, q, u);
  memset(c->qf, 0, m * sizeof *c->qf);
  for (size_t j = 0; j < n; j++)
    for (size_t p = c->ia[j]; p < c->ia[j + 1]; p++) c->qf[c->l0[j] + (p - c->ia[j])] += c->W[p] * q[j];
  num_matvec(c->f->Cz, m, m, c->qf, c->uf);
  for (size_t i = 0; i < n; i++) u[i] += (1 - c->w[i]) * c->uf[c->k[i]] + c->w[i] * c->uf[c->k[i] + 1];
}

static void ac_apply_t(const surfop *op, const double *q, double *v) {
  const axicorr *c = op->ctx;
  c->base->apply_t(c->base, q, v);
}

static void ac_aggregate(const surfop *op, const size_t *agg, size_t m, double *Gc) {
  const axicorr *c = op->ctx;
  c->base->aggregate(c->base, agg, m, Gc);
}

static void ac_destroy(surfop *op) {
  axicorr *c = op->ctx;
  if (!c) return;
  surfop_free(c->base);
  free(c->k), free(c->w), free(c->l0), free(c->ia), free(c->W), free(c->qf), free(c->uf);
  free(c);
}

/* The P1 hats' loads on the FE hats by overlap, as filmop_build's transfer
 * on the axisymmetric film: W_lj = (2 pi / phi0) int phi_j(x) phi_l(|x|) dA
 * / F_l (F_l the FE hat's force under unit pressure), so that a uniform
 * film pressure is a uniform FE pressure and the whole disc's force is
 * kept (sum_l W_lj F_l = (2 pi / phi0) int phi_j dA: the FE hats are a
 * partition of unity and the rule integrates phi_j exactly; beyond the
 * FE arc the last hat).  A point transfer by the nodes' radii (the lumped
 * P1 forces on the two FE nodes round each node, as here before) leaves FE
 * hats between the nodes' radii unloaded wherever the triangles are larger
 * than the FE spacing: a comb of loads, which on moving nodes moves.  Each
 * triangle in s^2 sub-triangles, s = ceil(4 diam / h) (h the FE spacing at
 * its centroid's radius), the 3-point degree-2 rule on each. */
/* the quadrature of triangle t (see ac_transfer): each point's radius and
 * barycentric coordinates (3 each) into r, lam (at most 3 SUBMAX^2); its
 * point count, and the weight of each in *wq */
#define SUBMAX 64
static size_t tri_points(const filmop *f, const double *xy, const size_t *v, double phi0, double *r, double *lam,
                         double *wq) {
  static const double QA = 2.0 / 3, QB = 1.0 / 6; /* the 3-point rule's barycentric points */
  size_t m = f->m;
  const double *P[3] = {&xy[2 * v[0]], &xy[2 * v[1]], &xy[2 * v[2]]};
  double area = 0.5 * fabs((P[1][0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[1][1] - P[0][1]) * (P[2][0] - P[0][0]));
  double diam = 0, gx = 0, gy = 0, w;
  for (int a = 0; a < 3; a++) {
    diam = fmax(diam, hypot(P[a][0] - P[(a + 1) % 3][0], P[a][1] - P[(a + 1) % 3][1]));
    gx += P[a][0] / 3, gy += P[a][1] / 3;
  }
  size_t e = locate(f->rf, m, hypot(gx, gy), &w);
  int s = (int)fmin(SUBMAX, fmax(1, ceil(4 * diam / (f->rf[e + 1] - f->rf[e]))));
  *wq = (2 * M_PI / phi0) * area / ((double)s * s) / 3;
  size_t np = 0;
  for (int i = 0; i < s; i++)
    for (int k = 0; k + i < s; k++)
      for (int up = 0; up < 2; up++) { /* the sub-triangles (i, k), upright and, inside, upside down */
        if (up && i + k + 1 >= s) continue;
        double b0[3][2] = {{i, k}, {i + 1, k}, {i, k + 1}}, b1[3][2] = {{i + 1, k}, {i + 1, k + 1}, {i, k + 1}};
        double (*b)[2] = up ? b1 : b0;
        for (int q = 0; q < 3; q++, np++) {
          double l1 = 0, l2 = 0;
          for (int a = 0; a < 3; a++) {
            double wa = a == q ? QA : QB;
            l1 += wa * b[a][0] / s, l2 += wa * b[a][1] / s;
          }
          double *L = &lam[3 * np];
          L[0] = 1 - l1 - l2, L[1] = l1, L[2] = l2;
          r[np] = hypot(L[0] * P[0][0] + L[1] * P[1][0] + L[2] * P[2][0], L[0] * P[0][1] + L[1] * P[1][1] + L[2] * P[2][1]);
        }
      }
  return np;
}

/* The P1 hats' loads on the FE hats by overlap, as filmop_build's transfer
 * on the axisymmetric film: W_lj = (2 pi / phi0) int phi_j(x) phi_l(|x|) dA
 * / F_l (F_l the FE hat's force under unit pressure), so that a uniform
 * film pressure is a uniform FE pressure and the whole disc's force is
 * kept (sum_l W_lj F_l = (2 pi / phi0) int phi_j dA: the FE hats are a
 * partition of unity and the rule integrates phi_j exactly; beyond the
 * FE arc the last hat).  A point transfer by the nodes' radii (the lumped
 * P1 forces on the two FE nodes round each node, as here before) leaves FE
 * hats between the nodes' radii unloaded wherever the triangles are larger
 * than the FE spacing: a comb of loads, which on moving nodes moves.  Each
 * triangle in s^2 sub-triangles, s = ceil(4 diam / h) (h the FE spacing at
 * its centroid's radius, s <= 64), the 3-point degree-2 rule on each. */
static int ac_transfer(axicorr *c, size_t n, const double *xy, size_t nt, const size_t *tri, double phi0) {
  const filmop *f = c->f;
  size_t m = f->m;
  size_t *l1 = malloc(n * sizeof *l1);
  double *r = malloc(3 * SUBMAX * SUBMAX * sizeof *r), *lam = malloc(9 * SUBMAX * SUBMAX * sizeof *lam), wq, u;
  c->l0 = malloc(n * sizeof *c->l0), c->ia = malloc((n + 1) * sizeof *c->ia);
  if (!l1 || !r || !lam || !c->l0 || !c->ia) {
    free(l1), free(r), free(lam);
    return -1;
  }
  for (size_t j = 0; j < n; j++) c->l0[j] = m, l1[j] = 0;
  for (size_t t = 0; t < nt; t++) { /* the FE hats each node's quadrature points reach */
    size_t np = tri_points(f, xy, &tri[3 * t], phi0, r, lam, &wq);
    for (size_t p = 0; p < np; p++) {
      size_t e = locate(f->rf, m, r[p], &u);
      for (int a = 0; a < 3; a++) {
        size_t j = tri[3 * t + a];
        if (e < c->l0[j]) c->l0[j] = e;
        if (e + 1 > l1[j]) l1[j] = e + 1;
      }
    }
  }
  c->ia[0] = 0;
  for (size_t j = 0; j < n; j++) {
    if (c->l0[j] > l1[j]) c->l0[j] = l1[j] = 0; /* a node of no triangle */
    c->ia[j + 1] = c->ia[j] + (l1[j] - c->l0[j] + 1);
  }
  free(l1);
  c->W = calloc(c->ia[n], sizeof *c->W);
  if (!c->W) {
    free(r), free(lam);
    return -1;
  }
  for (size_t t = 0; t < nt; t++) {
    const size_t *v = &tri[3 * t];
    size_t np = tri_points(f, xy, v, phi0, r, lam, &wq);
    for (size_t p = 0; p < np; p++) {
      size_t el = locate(f->rf, m, r[p], &u); /* beyond the arc: the last hat (u = 1) */
      for (int a = 0; a < 3; a++) {
        double g = wq * lam[3 * p + a], *Wj = c->W + c->ia[v[a]] - c->l0[v[a]];
        Wj[el] += (1 - u) * g, Wj[el + 1] += u * g;
      }
    }
  }
  free(r), free(lam);
  for (size_t j = 0; j < n; j++)
    for (size_t p = c->ia[j]; p < c->ia[j + 1]; p++) c->W[p] /= num_axi_hat_force(f->rf, m, c->l0[j] + (p - c->ia[j]));
  return 0;
}

surfop *surfop_axicorr(surfop *base, const filmop *f, size_t n, const double *xy, size_t nt, const size_t *tri,
                       double phi0) {
  size_t m = f->m;
  surfop *op = calloc(1, sizeof *op);
  axicorr *c = calloc(1, sizeof *c);
  if (c) {
    c->k = malloc(n * sizeof *c->k), c->w = malloc(n * sizeof *c->w);
    c->qf = malloc(m * sizeof *c->qf), c->uf = malloc(m * sizeof *c->uf);
    c->f = f;
  }
  if (!op || !c || !c->k || !c->w || !c->qf || !c->uf || ac_transfer(c, n, xy, nt, tri, phi0)) {
    if (c) free(c->k), free(c->w), free(c->l0), free(c->ia), free(c->W), free(c->qf), free(c->uf);
    free(c), free(op);
    return NULL;
  }
  for (size_t j = 0; j < n; j++) c->k[j] = locate(f->rf, m, hypot(xy[2 * j], xy[2 * j + 1]), &c->w[j]);
  c->base = base;
  *op = (surfop){.n = n, .ne = base->ne, .apply = ac_apply, .apply_t = base->apply_t ? ac_apply_t : NULL, .near_ia = base->near_ia,
                 .near_ja = base->near_ja, .near_va = base->near_va,
                 .aggregate = base->aggregate ? ac_aggregate : NULL, .destroy = ac_destroy, .ctx = c};
  base->near_ia = NULL, base->near_ja = NULL, base->near_va = NULL; /* now op's */
  return op;
}
