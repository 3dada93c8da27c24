/* film.c -- Reynolds + disjoining-pressure film on a node/edge graph,
 * coupled to an elastic surface operator (see film.h for the equations). */
#include "film/film.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/num.h"

void film_phys_init(film_phys *ph) {
  ph->C = (ph->S > 0 && ph->n > ph->m)
              ? ph->S * (ph->n - 1) * (ph->m - 1) / (ph->hstar * (ph->n - ph->m))
              : 0.0;
}

double film_fhs(double x) {
  if (x < -1) return 0;
  if (x > 1) return 1;
  double x2 = x * x;
  return 0.5 + x * (15.0 / 16.0 - x2 * (5.0 / 8.0 - x2 * 3.0 / 16.0));
}

double film_gap(const film_phys *ph, double t) {
  if (ph->gap_mode == GAP_LINEAR) return ph->h0 - ph->V * t;
  return ph->b0 + (ph->b1 - ph->b0) * film_fhs(2 * t / ph->t_c - 1);
}

void film_pi(const film_phys *ph, double h, double *pi, double *dpi, double *d2pi) {
  if (ph->C == 0) {
    *pi = *dpi = *d2pi = 0;
    return;
  }
  double u = ph->hstar / h, un = pow(u, ph->n), um = pow(u, ph->m);
  int n = ph->n, m = ph->m;
  *pi = ph->C * (un - um);
  *dpi = ph->C * (-n * un + m * um) / h;
  *d2pi = ph->C * (n * (n + 1) * un - m * (m + 1) * um) / (h * h);
}

/* the radius of face e of an axisymmetric film: mid-edge */
static double face_r(const film_mesh *fm, size_t e) {
  return 0.5 * (fm->g.x[2 * fm->g.e[2 * e]] + fm->g.x[2 * fm->g.e[2 * e + 1]]);
}

/* h_i from the state: h* x_i, times abar_i / a_i on moving nodes */
static double node_h(const film_mesh *fm, const double *x, size_t i, double hstar) {
  double h = hstar * x[i];
  if (fm->ale.abar) h *= fm->ale.abar[i] / fm->g.a[i];
  return h;
}

void film_thickness(const film_mesh *fm, const double *x, double hstar, double *h) {
  for (size_t i = 0; i < fm->g.n; i++) h[i] = node_h(fm, x, i, hstar);
}

int film_ale_init(film_mesh *fm) {
  size_t n = fm->g.n, ne = fm->g.ne;
  free(fm->ale.abar), free(fm->ale.sweep), free(fm->ale.u_prev);
  fm->ale.abar = malloc(n * sizeof *fm->ale.abar);
  fm->ale.sweep = calloc(ne, sizeof *fm->ale.sweep);
  int tang = fm->op && fm->op->apply_t;
  fm->ale.u_prev = tang ? calloc(ne, sizeof *fm->ale.u_prev) : NULL;
  if (!fm->ale.abar || !fm->ale.sweep || (tang && !fm->ale.u_prev)) {
    free(fm->ale.abar), free(fm->ale.sweep), free(fm->ale.u_prev);
    memset(&fm->ale, 0, sizeof fm->ale);
    return -1;
  }
  memcpy(fm->ale.abar, fm->g.a, n * sizeof *fm->ale.abar);
  fm->ale.t_prev = NAN;
  return 0;
}

int film_face_enclosed(const film_mesh *fm, double *A) {
  for (size_t e = 0; e < fm->g.ne; e++) {
    if (fm->g.e[2 * e] != e || fm->g.e[2 * e + 1] != e + 1) return -1;
    double r = face_r(fm, e);
    A[e] = 0.5 * r * r;
  }
  return 0;
}

void film_face_radii(const film_mesh *fm, double *rf) {
  for (size_t e = 0; e < fm->g.ne; e++) rf[e] = face_r(fm, e);
}

void film_ale_prev_axi(film_mesh *fm, const double *rf, const double *Uf, size_t nf, double t_prev) {
  fm->ale.t_prev = t_prev;
  if (!fm->ale.u_prev) return;
  size_t ne = fm->g.ne;
  if (nf != ne) { /* other faces: the lab-frame value at the current positions */
    for (size_t e = 0; e < ne; e++) fm->ale.u_prev[e] = num_interp(Uf, rf, nf, face_r(fm, e));
    return;
  }
  /* the same faces: U_prev + (r_e - rf_e) dU_prev/dr, so that the backward
   * difference is the face-following one minus w dU/dr (see film.h) */
  for (size_t e = 0; e < ne; e++) {
    size_t a = e ? e - 1 : e, b = e + 1 < ne ? e + 1 : e;
    double slope = rf[b] > rf[a] ? (Uf[b] - Uf[a]) / (rf[b] - rf[a]) : 0;
    fm->ale.u_prev[e] = Uf[e] + (face_r(fm, e) - rf[e]) * slope;
  }
}

void film_load(const film_mesh *fm, const film_phys *ph, const double *x, double *q) {
  for (size_t i = 0; i < fm->g.n; i++) {
    double pi, d1, d2;
    film_pi(ph, node_h(fm, x, i, ph->hstar), &pi, &d1, &d2);
    q[i] = ph->P_ref * x[fm->g.n + i] + pi;
  }
}

/* Per-node values shared by residual and Jacobian; c_i = dh_i / d(h* x_i)
 * (1 on fixed nodes, abar_i / a_i on moving ones), A the areas the mass
 * rows are scaled by (a, or abar on moving nodes). */
typedef struct {
  double *h, *pi, *dpi, *d2pi, *q, *qdot, *u, *v, *c; /* u: scratch for Gz q */
  const double *A;
} work;

static int work_fill(const film_mesh *fm, const film_phys *ph, double t, const double *x,
                     const double *xdot, work *w) {
  size_t n = fm->g.n;
  const double *abar = fm->ale.abar;
  double *buf = malloc((8 * n + fm->g.ne) * sizeof *buf);
  if (!buf) return -1;
  w->h = buf;
  w->pi = buf + n;
  w->dpi = buf + 2 * n;
  w->d2pi = buf + 3 * n;
  w->q = buf + 4 * n;
  w->qdot = buf + 5 * n;
  w->u = buf + 6 * n;
  w->c = buf + 7 * n;
  w->v = buf + 8 * n;
  w->A = abar ? abar : fm->g.a;
  for (size_t i = 0; i < n; i++) {
    w->c[i] = abar ? abar[i] / fm->g.a[i] : 1.0;
    w->h[i] = node_h(fm, x, i, ph->hstar);
    if (!(w->h[i] > 0)) {
      free(buf);
      return 1;
    }
    film_pi(ph, w->h[i], &w->pi[i], &w->dpi[i], &w->d2pi[i]);
    w->q[i] = ph->P_ref * x[n + i] + w->pi[i];
    w->qdot[i] = xdot && !abar ? ph->P_ref * xdot[n + i] + w->dpi[i] * ph->hstar * xdot[i] : 0;
  }
  int tang = fm->op && fm->op->apply_t;
  if (tang && abar && xdot && t > fm->ale.t_prev) { /* backward difference at the moving faces */
    fm->op->apply_t(fm->op, w->q, w->v);
    double rt = 1 / (t - fm->ale.t_prev);
    for (size_t e = 0; e < fm->g.ne; e++) w->v[e] = (w->v[e] - fm->ale.u_prev[e]) * rt;
  } else if (tang && !abar && xdot) {
    fm->op->apply_t(fm->op, w->qdot, w->v);
  } else {
    memset(w->v, 0, fm->g.ne * sizeof *w->v);
  }
  return 0;
}

/* Face values of edge (L, R): thickness hf (Couette term) and the mean of
 * h^3 (Poiseuille mobility).  Both film forms and their Jacobians use it;
 * d hf / d h_L = 1/2, d h3 / d h_L = 3 h_L^2 / 2. */
static void edge_h(const double *h, size_t L, size_t R, double *hf, double *h3) {
  *hf = 0.5 * (h[L] + h[R]);
  *h3 = 0.5 * (h[L] * h[L] * h[L] + h[R] * h[R] * h[R]);
}

/* Volume flux along edge e from L to R [m^3/s] (per radian if axisymmetric). */
static double edge_flux(const film_mesh *fm, const film_phys *ph, const work *w, const double *x,
                        size_t e) {
  size_t L = fm->g.e[2 * e], R = fm->g.e[2 * e + 1], n = fm->g.n;
  double hf, h3;
  edge_h(w->h, L, R, &hf, &h3);
  double dP = ph->P_ref * (x[n + R] - x[n + L]);
  double Q = fm->g.lf[e] * hf * w->v[e] * 0.5 - fm->g.w[e] * h3 * dP / (12 * ph->eta);
  if (fm->ale.abar) Q -= hf * fm->ale.sweep[e]; /* relative to the moving face */
  return Q;
}

int film_residual(const film_mesh *fm, const film_phys *ph, double t, const double *x,
                  const double *xdot, double *F) {
  size_t n = fm->g.n;
  work w;
  int rc = work_fill(fm, ph, t, x, xdot, &w);
  if (rc) return rc;
  double gap = film_gap(ph, t);
  /* mass */
  for (size_t i = 0; i < n; i++) F[i] = fm->g.dirichlet[i] ? x[n + i] : xdot[i];
  for (size_t e = 0; e < fm->g.ne; e++) {
    size_t L = fm->g.e[2 * e], R = fm->g.e[2 * e + 1];
    double Q = edge_flux(fm, ph, &w, x, e);
    if (!fm->g.dirichlet[L]) F[L] += Q / (w.A[L] * ph->hstar);
    if (!fm->g.dirichlet[R]) F[R] -= Q / (w.A[R] * ph->hstar);
  }
  /* elastic gap */
  if (fm->op)
    fm->op->apply(fm->op, w.q, w.u);
  else
    memset(w.u, 0, n * sizeof *w.u);
  for (size_t i = 0; i < n; i++) F[n + i] = (w.h[i] - gap - fm->topo.s[i] + fm->topo.zd[i] - w.u[i]) / ph->hstar;
  free(w.h);
  return 0;
}

/* edge e's flux derivatives d = (dQ/dg_L, dQ/dg_R (the local part), dQ/dp_L,
 * dQ/dp_R) and dQ/dv_e (*coup, the Couette coupling); hsk_k = h* c_k */
static void edge_jac(const film_mesh *fm, const film_phys *ph, const work *w, const double *x,
                     const double *hsk, size_t e, double d[4], double *coup) {
  size_t L = fm->g.e[2 * e], R = fm->g.e[2 * e + 1], n = fm->g.n;
  double hf, h3, Pr = ph->P_ref;
  edge_h(w->h, L, R, &hf, &h3);
  double dP = Pr * (x[n + R] - x[n + L]);
  double c = fm->g.w[e] / (12 * ph->eta);
  d[0] = fm->g.lf[e] * 0.5 * w->v[e] * 0.5 * hsk[L] - c * 1.5 * w->h[L] * w->h[L] * hsk[L] * dP;
  d[1] = fm->g.lf[e] * 0.5 * w->v[e] * 0.5 * hsk[R] - c * 1.5 * w->h[R] * w->h[R] * hsk[R] * dP;
  if (fm->ale.abar) d[0] -= 0.5 * hsk[L] * fm->ale.sweep[e], d[1] -= 0.5 * hsk[R] * fm->ale.sweep[e];
  d[2] = c * h3 * Pr, d[3] = -c * h3 * Pr;
  *coup = fm->g.lf[e] * hf * 0.5;
}

void film_jacobian_blocks(const film_mesh *fm, const film_phys *ph, double t, const double *x,
                          const double *xdot, double shift, double *A, double *B, double *S,
                          const double *K, const double *GvK, double *dpi) {
  size_t n = fm->g.n;
  if (A) memset(A, 0, n * n * sizeof *A);
  memset(B, 0, n * n * sizeof *B);
  if (S) memset(S, 0, n * n * sizeof *S);
  work w;
  if (work_fill(fm, ph, t, x, xdot, &w)) return; /* caller checked the domain */
  double hs = ph->hstar, Pr = ph->P_ref, c0 = hs / Pr;
  const double *Gv = fm->op ? fm->op->Gv : NULL;
  const int ale = fm->ale.abar != NULL;
  /* the Couette term's dq: q-dot (fixed nodes, shift) or the backward
   * difference (moving nodes, 1 / (t - t_prev)) */
  const double kq = ale ? (t > fm->ale.t_prev ? 1 / (t - fm->ale.t_prev) : 0) : shift;
  /* dq/dg_k = Pi'(h_k) h* c_k,  dqdot/dgdot_k = Pi'(h_k) h*,  dqdot/dg_k = Pi'' h*^2 gdot_k */
  double *dqdot_dg = malloc(2 * n * sizeof *dqdot_dg), *hsk = dqdot_dg ? dqdot_dg + n : NULL;
  if (!dqdot_dg) {
    free(w.h);
    return;
  }
  for (size_t k = 0; k < n; k++) {
    dqdot_dg[k] = ale ? 0 : w.d2pi[k] * hs * hs * (xdot ? xdot[k] : 0);
    hsk[k] = hs * w.c[k];
    if (dpi) dpi[k] = w.dpi[k] * w.c[k];
  }
  const double *cc = w.c;
  /* S = A - B D^-1 C with C = I - Gz diag(Pi'), D = -Gz Pr/h*, so
   * D^-1 C = -(h* / Pr)(K - diag(Pi')): a row b of B adds (h* / Pr) b (K - diag Pi') */
#define S_ADD_KROW(row, coef, j)                                              \
  do {                                                                        \
    double cf_ = c0 * (coef);                                                 \
    const double *kj_ = &K[(j) * n];                                          \
    double *Sr_ = &S[(row) * n];                                              \
    for (size_t k_ = 0; k_ < n; k_++) Sr_[k_] += cf_ * kj_[k_] * cc[k_];      \
    Sr_[j] -= cf_ * w.dpi[j] * cc[j];                                         \
  } while (0)
  for (size_t i = 0; i < n; i++) {
    if (fm->g.dirichlet[i]) {
      B[i * n + i] = 1;
      if (S) S_ADD_KROW(i, 1.0, i);
    } else {
      if (A) A[i * n + i] = shift;
      if (S) S[i * n + i] = shift;
    }
  }
  for (size_t e = 0; e < fm->g.ne; e++) {
    size_t L = fm->g.e[2 * e], R = fm->g.e[2 * e + 1];
    double d[4], coup;
    edge_jac(fm, ph, &w, x, hsk, e, d, &coup);
    double dQ_dgL = d[0], dQ_dgR = d[1], dQ_dpL = d[2], dQ_dpR = d[3];
    for (int side = 0; side < 2; side++) {
      size_t row = side ? R : L;
      if (fm->g.dirichlet[row]) continue;
      double sgn = (side ? -1.0 : 1.0) / (w.A[row] * hs);
      double *Ay = A ? &A[row * n] : NULL, *By = &B[row * n], *Sy = S ? &S[row * n] : NULL;
      if (A) {
        Ay[L] += sgn * dQ_dgL;
        Ay[R] += sgn * dQ_dgR;
      }
      By[L] += sgn * dQ_dpL;
      By[R] += sgn * dQ_dpR;
      if (S) {
        Sy[L] += sgn * dQ_dgL;
        Sy[R] += sgn * dQ_dgR;
        S_ADD_KROW(row, sgn * dQ_dpL, L);
        S_ADD_KROW(row, sgn * dQ_dpR, R);
      }
      if (Gv && xdot) {
        const double *g = &Gv[e * n];
        double cs = sgn * coup;
        double bs = cs * kq * Pr;
        for (size_t k = 0; k < n; k++) By[k] += bs * g[k];
        for (size_t k = 0; A && k < n; k++) Ay[k] += cs * g[k] * (kq * w.dpi[k] * hsk[k] + dqdot_dg[k]);
        if (S) { /* A part + (h* / Pr) (B part)(K - diag Pi') diag(c), with Gv K precomputed */
          const double *gk = &GvK[e * n];
          for (size_t k = 0; k < n; k++) Sy[k] += cs * (g[k] * dqdot_dg[k] + hs * kq * gk[k] * cc[k]);
        }
      }
    }
  }
#undef S_ADD_KROW
  free(dqdot_dg);
  free(w.h);
}

void film_jacobian(const film_mesh *fm, const film_phys *ph, double t, const double *x,
                   const double *xdot, double shift, double *J) {
  size_t n = fm->g.n, N = 2 * n;
  double *A = malloc(2 * n * n * sizeof *A), *B = A ? A + n * n : NULL;
  double *dpi = malloc(n * sizeof *dpi);
  memset(J, 0, N * N * sizeof *J);
  if (!A || !dpi) {
    free(A), free(dpi);
    return;
  }
  film_jacobian_blocks(fm, ph, t, x, xdot, shift, A, B, NULL, NULL, NULL, dpi);
  for (size_t i = 0; i < n; i++) {
    memcpy(&J[i * N], &A[i * n], n * sizeof *J);
    memcpy(&J[i * N + n], &B[i * n], n * sizeof *J);
  }
  /* elastic gap rows: C = diag(c) - Gz diag(Pi' c), D = -Gz Pr/h* (dpi holds Pi' c) */
  const double *abar = fm->ale.abar;
  for (size_t i = 0; i < n; i++) {
    double *Jp = &J[(n + i) * N];
    Jp[i] += abar ? abar[i] / fm->g.a[i] : 1.0;
    if (!fm->op) continue;
    const double *g = &fm->op->Gz[i * n];
    for (size_t k = 0; k < n; k++) {
      Jp[k] -= g[k] * dpi[k];
      Jp[n + k] -= g[k] * ph->P_ref / ph->hstar;
    }
  }
  free(A), free(dpi);
}

int film_sparse_init(const film_mesh *fm, film_sparse *J) {
  size_t n = fm->g.n, ne = fm->g.ne;
  memset(J, 0, sizeof *J);
  J->n = n, J->nnz = n + 2 * ne;
  J->ia = calloc(n + 1, sizeof *J->ia);
  J->ja = malloc(J->nnz * sizeof *J->ja);
  J->diag = malloc(n * sizeof *J->diag);
  J->epos = malloc(4 * (ne ? ne : 1) * sizeof *J->epos);
  J->A = calloc(J->nnz, sizeof *J->A);
  J->B = calloc(J->nnz, sizeof *J->B);
  J->dpi = calloc(2 * n, sizeof *J->dpi);
  J->work = calloc(3 * n + ne, sizeof *J->work);
  J->cpl = calloc(2 * ne + n, sizeof *J->cpl);
  J->dqd = J->cpl ? J->cpl + 2 * ne : NULL;
  size_t *pos = malloc(n * sizeof *pos);
  if (!J->ia || !J->ja || !J->diag || !J->epos || !J->A || !J->B || !J->dpi || !J->work || !J->cpl || !pos) {
    free(pos);
    film_sparse_free(J);
    return -1;
  }
  J->c = J->dpi + n;
  for (size_t i = 0; i < n; i++) J->ia[i + 1] = 1;
  for (size_t e = 0; e < ne; e++) J->ia[fm->g.e[2 * e] + 1]++, J->ia[fm->g.e[2 * e + 1] + 1]++;
  for (size_t i = 0; i < n; i++) J->ia[i + 1] += J->ia[i];
  for (size_t i = 0; i < n; i++) {
    J->diag[i] = J->ia[i], J->ja[J->ia[i]] = i;
    pos[i] = J->ia[i] + 1;
  }
  for (size_t e = 0; e < ne; e++) {
    size_t L = fm->g.e[2 * e], R = fm->g.e[2 * e + 1];
    J->epos[4 * e] = J->diag[L], J->epos[4 * e + 3] = J->diag[R];
    J->ja[pos[L]] = R, J->epos[4 * e + 1] = pos[L]++;
    J->ja[pos[R]] = L, J->epos[4 * e + 2] = pos[R]++;
  }
  free(pos);
  return 0;
}

void film_sparse_free(film_sparse *J) {
  free(J->ia), free(J->ja), free(J->diag), free(J->epos), free(J->A), free(J->B), free(J->dpi), free(J->work);
  free(J->cpl);
  memset(J, 0, sizeof *J);
}

int film_jacobian_sparse(const film_mesh *fm, const film_phys *ph, double t, const double *x,
                         const double *xdot, double shift, film_sparse *J) {
  if (fm->op && (fm->op->Gv || fm->op->apply_t)) return -1; /* the Couette term is dense */
  return film_jacobian_stencil(fm, ph, t, x, xdot, shift, J);
}

int film_jacobian_stencil(const film_mesh *fm, const film_phys *ph, double t, const double *x,
                          const double *xdot, double shift, film_sparse *J) {
  size_t n = fm->g.n;
  work w;
  int rc = work_fill(fm, ph, t, x, xdot, &w);
  if (rc) return rc;
  double *hsk = malloc(n * sizeof *hsk);
  if (!hsk) {
    free(w.h);
    return -1;
  }
  memset(J->A, 0, J->nnz * sizeof *J->A);
  memset(J->B, 0, J->nnz * sizeof *J->B);
  const int ale = fm->ale.abar != NULL;
  J->couette = fm->op && fm->op->apply_t && xdot;
  J->kq = ale ? (t > fm->ale.t_prev ? 1 / (t - fm->ale.t_prev) : 0) : shift; /* as film_jacobian_blocks */
  for (size_t k = 0; k < n; k++) {
    hsk[k] = ph->hstar * w.c[k];
    J->dpi[k] = w.dpi[k] * w.c[k];
    J->c[k] = w.c[k];
    J->dqd[k] = ale || !xdot ? 0 : w.d2pi[k] * ph->hstar * ph->hstar * xdot[k];
    if (fm->g.dirichlet[k])
      J->B[J->diag[k]] = 1;
    else
      J->A[J->diag[k]] = shift;
  }
  for (size_t e = 0; e < fm->g.ne; e++) {
    size_t L = fm->g.e[2 * e], R = fm->g.e[2 * e + 1];
    double d[4], coup;
    edge_jac(fm, ph, &w, x, hsk, e, d, &coup);
    for (int side = 0; side < 2; side++) {
      size_t row = side ? R : L;
      if (fm->g.dirichlet[row]) continue;
      double sgn = (side ? -1.0 : 1.0) / (w.A[row] * ph->hstar);
      size_t pL = J->epos[4 * e + 2 * side], pR = J->epos[4 * e + 2 * side + 1];
      J->A[pL] += sgn * d[0], J->A[pR] += sgn * d[1];
      J->B[pL] += sgn * d[2], J->B[pR] += sgn * d[3];
    }
    for (int side = 0; side < 2; side++) {
      size_t row = side ? R : L;
      J->cpl[2 * e + side] = fm->g.dirichlet[row] ? 0 : (side ? -coup : coup) / (w.A[row] * ph->hstar);
    }
  }
  free(hsk);
  free(w.h);
  return 0;
}

int film_jacobian_apply(const film_mesh *fm, const film_phys *ph, const film_sparse *J, const double *v,
                        double *Jv) {
  size_t n = J->n;
  double *q = J->work, *u = J->work + n;
  for (size_t i = 0; i < n; i++) {
    double s = 0;
    for (size_t p = J->ia[i]; p < J->ia[i + 1]; p++) s += J->A[p] * v[J->ja[p]] + J->B[p] * v[n + J->ja[p]];
    Jv[i] = s;
    q[i] = J->dpi[i] * v[i] + ph->P_ref / ph->hstar * v[n + i];
  }
  if (J->couette) { /* the Couette term through the operator's tangential part (film_jacobian_stencil) */
    double *w = J->work + 2 * n, *ue = J->work + 3 * n, kP = J->kq * ph->P_ref, kh = J->kq * ph->hstar;
    for (size_t k = 0; k < n; k++) w[k] = kP * v[n + k] + (kh * J->dpi[k] + J->dqd[k]) * v[k];
    fm->op->apply_t(fm->op, w, ue);
    for (size_t e = 0; e < fm->g.ne; e++) {
      Jv[fm->g.e[2 * e]] += J->cpl[2 * e] * ue[e];
      Jv[fm->g.e[2 * e + 1]] += J->cpl[2 * e + 1] * ue[e];
    }
  }
  if (fm->op)
    fm->op->apply(fm->op, q, u);
  else
    memset(u, 0, n * sizeof *u);
  for (size_t i = 0; i < n; i++) Jv[n + i] = J->c[i] * v[i] - u[i];
  return 0;
}

double film_volume(const film_mesh *fm, const film_phys *ph, const double *x) {
  const double *A = fm->ale.abar ? fm->ale.abar : fm->g.a;
  double V = 0;
  for (size_t i = 0; i < fm->g.n; i++)
    if (!fm->g.dirichlet[i]) V += A[i] * ph->hstar * x[i];
  return V;
}

double film_outflow(const film_mesh *fm, const film_phys *ph, double t, const double *x, const double *xdot) {
  work w;
  if (work_fill(fm, ph, t, x, xdot, &w)) return NAN;
  double Q = 0;
  for (size_t e = 0; e < fm->g.ne; e++) {
    size_t L = fm->g.e[2 * e], R = fm->g.e[2 * e + 1];
    if (fm->g.dirichlet[L] == fm->g.dirichlet[R]) continue;
    double f = edge_flux(fm, ph, &w, x, e);
    Q += fm->g.dirichlet[R] ? f : -f;
  }
  free(w.h);
  return Q;
}

int film_initial(const film_mesh *fm, const film_phys *ph, double t, double *x) {
  size_t n = fm->g.n;
  double gap = film_gap(ph, t);
  double *q = calloc(n, sizeof *q), *u = malloc(n * sizeof *u);
  const double *abar = fm->ale.abar;
  int ok = q && u;
  for (size_t i = 0; ok && i < n; i++) { /* h / h* first, the unknown at the end */
    x[n + i] = 0;
    x[i] = (gap + fm->topo.s[i] - fm->topo.zd[i]) / ph->hstar;
    ok = x[i] > 0;
  }
  if (!ok) {
    free(q), free(u);
    return -1;
  }
  /* fixed point h = gap + s - zd + Gz Pi(h): converges while |Gz Pi'| << 1 */
  ok = fm->op == NULL || ph->C == 0;
  for (int it = 0; !ok && it < 200; it++) {
    for (size_t i = 0; i < n; i++) {
      double pi, d1, d2;
      film_pi(ph, ph->hstar * x[i], &pi, &d1, &d2);
      q[i] = pi;
    }
    double dmax = 0;
    fm->op->apply(fm->op, q, u);
    for (size_t i = 0; i < n; i++) {
      double g = (gap + fm->topo.s[i] - fm->topo.zd[i] + u[i]) / ph->hstar;
      if (!(g > 0)) {
        free(q), free(u);
        return -1;
      }
      dmax = fmax(dmax, fabs(g - x[i]) / g);
      x[i] = g;
    }
    ok = dmax < 1e-14;
  }
  for (size_t i = 0; ok && abar && i < n; i++) x[i] *= fm->g.a[i] / abar[i];
  free(q), free(u);
  return ok ? 0 : -1;
}


int film_mesh_axi(film_mesh *fm, size_t n, const double *r, const double *Gz, const double *Gr,
                  const double *s, const double *zd) {
  memset(fm, 0, sizeof *fm);
  if (n < 3) return -1;
  film_graph *g = &fm->g;
  g->n = n;
  g->ne = n - 1;
  g->a = calloc(n, sizeof *g->a);
  g->x = calloc(2 * n, sizeof *g->x);
  g->e = malloc(2 * g->ne * sizeof *g->e);
  g->w = malloc(g->ne * sizeof *g->w);
  g->lf = malloc(g->ne * sizeof *g->lf);
  g->dirichlet = calloc(n, 1);
  fm->topo.s = malloc(n * sizeof *fm->topo.s);
  fm->topo.zd = malloc(n * sizeof *fm->topo.zd);
  double *Gv = (Gz && Gr) ? malloc(g->ne * n * sizeof *Gv) : NULL;
  if (!g->a || !g->x || !g->e || !g->w || !g->lf || !fm->topo.s || !fm->topo.zd || !g->dirichlet ||
      (Gz && Gr && !Gv)) {
    free(Gv);
    film_mesh_free(fm);
    return -1;
  }
  for (size_t i = 0; i < n; i++) {
    double rl = i ? 0.5 * (r[i - 1] + r[i]) : 0.0;
    double rr = i + 1 < n ? 0.5 * (r[i] + r[i + 1]) : r[i];
    g->a[i] = 0.5 * (rr * rr - rl * rl);
    g->x[2 * i] = r[i];
    fm->topo.s[i] = s[i];
    fm->topo.zd[i] = zd[i];
  }
  g->dirichlet[n - 1] = 1;
  for (size_t e = 0; e < g->ne; e++) {
    g->e[2 * e] = e;
    g->e[2 * e + 1] = e + 1;
    g->lf[e] = 0.5 * (r[e] + r[e + 1]);
    g->w[e] = g->lf[e] / (r[e + 1] - r[e]);
  }
  for (size_t e = 0; Gv && e < g->ne; e++)
    for (size_t j = 0; j < n; j++) Gv[e * n + j] = 0.5 * (Gr[e * n + j] + Gr[(e + 1) * n + j]);
  if (Gz) {
    fm->op = surfop_dense(n, g->ne, Gz, Gv);
    free(Gv);
    if (!fm->op) {
      film_mesh_free(fm);
      return -1;
    }
  }
  return 0;
}

void film_mesh_free(film_mesh *fm) {
  film_graph *g = &fm->g;
  free(g->a);
  free(g->x);
  free(g->e);
  free(g->w);
  free(g->lf);
  free(g->dirichlet);
  free(g->tri), free(g->tri_e);
  free(fm->topo.s);
  free(fm->topo.zd);
  surfop_free(fm->op);
  free(fm->ale.abar), free(fm->ale.sweep), free(fm->ale.u_prev);
  memset(fm, 0, sizeof *fm);
}

int film_balance_step(film_balance *b, const film_mesh *fm, const film_phys *ph, int start, double t,
                      const double *x) {
  size_t N = 2 * fm->g.n;
  if (start) {
    b->V0 = film_volume(fm, ph, x), b->out = 0;
  } else if (b->x && t > b->t) {
    double dt = t - b->t, *xd = malloc(N * sizeof *xd);
    if (!xd) return -1;
    for (size_t i = 0; i < N; i++) xd[i] = (x[i] - b->x[i]) / dt;
    b->out += dt * film_outflow(fm, ph, t, x, xd);
    free(xd);
    double V = film_volume(fm, ph, x), r = (b->V0 - V - b->out) / b->V0;
    if (fabs(r) > b->max) b->max = fabs(r);
  }
  double *k = realloc(b->x, N * sizeof *k);
  if (!k) return -1;
  b->x = k;
  memcpy(b->x, x, N * sizeof *x);
  b->t = t;
  return 0;
}

void film_balance_free(film_balance *b) {
  free(b->x);
  b->x = NULL;
}
