/* filmts.c -- PETSc TS driver for the film DAE (see filmts.h). */
#include "film/filmts.h"

#include <petscts.h>
#include <petscblaslapack.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  const film_mesh *fm;
  const filmts_factors *sc; /* Schur factors, or NULL (the 2n x 2n solve) */
  const filmts_motion *mv;  /* moving nodes, or NULL */
  double t_geo;             /* the time fm, sc are at (moving nodes) */
  int geo_err;
  Vec cv;                   /* moving nodes: c_i = abar_i / a_i (Schur solve) */
  const film_phys *ph;
  const filmts_opts *o;
  filmts_cb cb;
  void *ctx;
  size_t N;           /* unknowns: 2n */
  double *J;          /* dense Jacobian scratch, row-major (no Schur) */
  int stop, cb_err, too_small;
  /* Schur complement solve (sc set): the row-major blocks B and S of
   * film_jacobian_blocks, seen by PETSc as the column-major matrices B^T and
   * S^T (Bm, Sm: no copies), the LU factor of S^T, K and Gz */
  double *B, *S, *dpi;
  Mat Bm, Sm, Sf, Km, Gzm;
  Vec w1, w2, dpiv;   /* n-vector scratch, Pi' */
  Vec in1, in2, out1, out2; /* array-less n-vectors: views of the halves of a 2n-vector */
  int lu_failed;
  double *last;       /* last accepted state */
  double t_last;
  double *prev, t_prev; /* the accepted state before last (log predictor) */
  int nacc;             /* accepted states so far */
  /* moving nodes: the faces' sweep rates are the time integrator's own
   * derivative of their enclosed areas A_e (the discrete geometric
   * conservation law): under BDF the transient variable C = (x, A - A0)
   * (TSBDF differentiates A with the volumes' coefficients), under backward
   * Euler the difference from the last accepted state's A */
  double t_tv;          /* the time the transient variable is taken at */
  double *A0, *A_last, *sweep; /* ne each */
  TS ts;
  char msg[512];
} ts_ctx;

static PetscErrorCode dense_fill(Mat M, const double *a, size_t n);

/* moving nodes: the film at time t (its matrices refreshed for the Schur solve) */
static PetscErrorCode geometry_at(ts_ctx *c, double t) {
  PetscFunctionBeginUser;
  if (!c->mv || t == c->t_geo) PetscFunctionReturn(0);
  const film_mesh *fm = c->fm;
  const filmts_factors *sc = c->sc;
  if (c->mv->geometry(c->mv->ctx, t, &fm, &sc) || fm->g.n != c->fm->g.n || (!sc) != (!c->sc)) {
    c->geo_err = 1;
    snprintf(c->msg, sizeof c->msg, "the moving film's geometry at t = %.9g s could not be built", t);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "geometry");
  }
  c->fm = fm, c->sc = sc, c->t_geo = t;
  if (c->sc) {
    size_t n = fm->g.n;
    PetscCall(dense_fill(c->Km, c->sc->K, n));
    PetscCall(dense_fill(c->Gzm, fm->op->Gz, n));
    PetscScalar *cv;
    PetscCall(VecGetArray(c->cv, &cv));
    for (size_t i = 0; i < n; i++) cv[i] = fm->ale.abar[i] / fm->g.a[i];
    PetscCall(VecRestoreArray(c->cv, &cv));
  }
  PetscFunctionReturn(0);
}

/* the faces' enclosed areas at the film's current positions, less A0 */
static void enclosed(const ts_ctx *c, double *A) {
  film_face_enclosed(c->fm, A);
  for (size_t e = 0; e < c->fm->g.ne; e++) A[e] -= c->A0[e];
}

static PetscErrorCode tvar(TS ts, Vec X, Vec C, void *vctx) {
  ts_ctx *c = vctx;
  const PetscScalar *x;
  PetscScalar *y;
  size_t n = c->fm->g.n;
  PetscFunctionBeginUser;
  (void)ts;
  PetscCall(geometry_at(c, c->t_tv));
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArray(C, &y));
  memcpy(y, x, n * sizeof *y);
  memset(y + n, 0, n * sizeof *y);
  enclosed(c, y + n);
  PetscCall(VecRestoreArray(C, &y));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscFunctionReturn(0);
}

/* The film at t with the sweep rates of this step (moving nodes; xd the
 * solver's time derivative, whose second half is dA/dt under BDF) */
static const film_mesh *film_at(ts_ctx *c, double t, const double *xd, film_mesh *buf) {
  if (!c->mv) return c->fm;
  size_t n = c->fm->g.n, ne = c->fm->g.ne;
  if (c->o->scheme == FILMTS_BDF2) { /* the transient variable's derivative */
    memcpy(c->sweep, xd + n, ne * sizeof *c->sweep);
  } else {
    enclosed(c, c->sweep);
    double r = t > c->t_last ? 1 / (t - c->t_last) : 0;
    for (size_t e = 0; e < ne; e++) c->sweep[e] = (c->sweep[e] - c->A_last[e]) * r;
  }
  *buf = *c->fm;
  buf->ale.sweep = c->sweep;
  return buf;
}

static PetscErrorCode ifunction(TS ts, PetscReal t, Vec X, Vec Xdot, Vec F, void *vctx) {
  ts_ctx *c = vctx;
  const PetscScalar *x, *xd;
  PetscScalar *f;
  PetscFunctionBeginUser;
  PetscCall(geometry_at(c, t));
  PetscReal dt;
  PetscCall(TSGetTimeStep(ts, &dt));
  if (dt < c->o->dt_min) {
    c->too_small = 1;
    snprintf(c->msg, sizeof c->msg, "no step from t = %.6g s was accepted down to dt = %.3g s "
             "< dt_min = %.3g s (Newton failures or local-error rejections)", c->t_last, (double)dt,
             c->o->dt_min);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED, "dt below dt_min");
  }
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArrayRead(Xdot, &xd));
  PetscCall(VecGetArray(F, &f));
  film_mesh fmv;
  int dom = film_residual(film_at(c, t, xd, &fmv), c->ph, t, x, xd, f);
  PetscCall(VecRestoreArray(F, &f));
  PetscCall(VecRestoreArrayRead(Xdot, &xd));
  PetscCall(VecRestoreArrayRead(X, &x));
  if (dom) {
    SNES snes;
    PetscCall(TSGetSNES(ts, &snes));
    PetscCall(SNESSetFunctionDomainError(snes));
  }
  PetscFunctionReturn(0);
}

/* row-major n x n array into a SeqDense (column-major) matrix */
static PetscErrorCode dense_fill(Mat M, const double *a, size_t n) {
  PetscScalar *m;
  PetscFunctionBeginUser;
  PetscCall(MatDenseGetArray(M, &m));
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) m[j * n + i] = a[i * n + j];
  PetscCall(MatDenseRestoreArray(M, &m));
  PetscCall(MatAssemblyBegin(M, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(M, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

static PetscErrorCode ijacobian(TS ts, PetscReal t, Vec X, Vec Xdot, PetscReal shift, Mat A,
                                Mat B, void *vctx) {
  ts_ctx *c = vctx;
  const PetscScalar *x, *xd;
  size_t N = c->N, n = c->fm->g.n;
  PetscFunctionBeginUser;
  PetscCall(geometry_at(c, t));
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArrayRead(Xdot, &xd));
  for (size_t i = 0; i < n; i++)
    if (!(x[i] > 0)) { /* outside the domain: leave the matrix, SNES will fail the step */
      PetscCall(VecRestoreArrayRead(Xdot, &xd));
      PetscCall(VecRestoreArrayRead(X, &x));
      PetscFunctionReturn(0);
    }
  film_mesh fmv;
  const film_mesh *fm = film_at(c, t, xd, &fmv);
  if (c->sc) {
    film_jacobian_blocks(fm, c->ph, t, x, xd, shift, NULL, c->B, c->S, c->sc->K, c->sc->GvK, c->dpi);
    PetscCall(VecRestoreArrayRead(Xdot, &xd));
    PetscCall(VecRestoreArrayRead(X, &x));
    PetscScalar *m; /* new values in place: get/restore marks the matrices changed */
    PetscCall(MatDenseGetArray(c->Bm, &m));
    PetscCall(MatDenseRestoreArray(c->Bm, &m));
    PetscCall(MatDenseGetArray(c->Sm, &m));
    PetscCall(MatDenseRestoreArray(c->Sm, &m));
    PetscScalar *d;
    PetscCall(VecGetArray(c->dpiv, &d));
    for (size_t i = 0; i < n; i++) d[i] = c->dpi[i];
    PetscCall(VecRestoreArray(c->dpiv, &d));
    MatFactorInfo info;
    PetscCall(MatFactorInfoInitialize(&info));
    /* a singular S fails this Newton step (PC apply), as PCLU would */
    c->lu_failed = MatLUFactorNumeric(c->Sf, c->Sm, &info) != 0;
  } else {
    film_jacobian(fm, c->ph, t, x, xd, shift, c->J);
    PetscCall(VecRestoreArrayRead(Xdot, &xd));
    PetscCall(VecRestoreArrayRead(X, &x));
    PetscCall(dense_fill(B, c->J, N));
  }
  if (A != B) {
    PetscCall(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  }
  PetscFunctionReturn(0);
}

/* Point in1, in2 at the halves of X and out1, out2 at those of Y (halves_end
 * undoes it). */
static PetscErrorCode halves_begin(ts_ctx *c, Vec X, Vec Y, const PetscScalar **x, PetscScalar **y) {
  size_t n = c->fm->g.n;
  PetscFunctionBeginUser;
  PetscCall(VecGetArrayRead(X, x));
  PetscCall(VecGetArray(Y, y));
  PetscCall(VecPlaceArray(c->in1, *x));
  PetscCall(VecPlaceArray(c->in2, *x + n));
  PetscCall(VecPlaceArray(c->out1, *y));
  PetscCall(VecPlaceArray(c->out2, *y + n));
  PetscFunctionReturn(0);
}

static PetscErrorCode halves_end(ts_ctx *c, Vec X, Vec Y, const PetscScalar **x, PetscScalar **y) {
  PetscFunctionBeginUser;
  PetscCall(VecResetArray(c->in1));
  PetscCall(VecResetArray(c->in2));
  PetscCall(VecResetArray(c->out1));
  PetscCall(VecResetArray(c->out2));
  PetscCall(VecRestoreArray(Y, y));
  PetscCall(VecRestoreArrayRead(X, x));
  PetscFunctionReturn(0);
}

/* diag(c) v into tmp on moving nodes (c_i = abar_i / a_i), v itself on fixed ones */
static PetscErrorCode with_c(ts_ctx *c, Vec v, Vec tmp, Vec *out) {
  PetscFunctionBeginUser;
  *out = v;
  if (c->mv) {
    PetscCall(VecPointwiseMult(tmp, c->cv, v));
    *out = tmp;
  }
  PetscFunctionReturn(0);
}

/* y = J x with J = [A B; C D], C = I - Gz diag(Pi'), D = -Gz P_ref/h*
 * (the line search's slope; the Newton step itself comes from pc_schur).
 * A is not stored: A x1 = S x1 - (h* / P_ref) B (K x1 - Pi' x1). */
static PetscErrorCode mat_schur_mult(Mat J, Vec X, Vec Y) {
  ts_ctx *c;
  const PetscScalar *x;
  PetscScalar *y;
  PetscFunctionBeginUser;
  PetscCall(MatShellGetContext(J, &c));
  PetscCall(halves_begin(c, X, Y, &x, &y));
  Vec x1 = c->in1, x2 = c->in2, y1 = c->out1, y2 = c->out2;
  double c0 = c->ph->hstar / c->ph->P_ref;
  /* moving nodes: C = diag(c) - Gz diag(Pi' c), S = A + c0 B (K - Pi') diag(c); dpiv holds Pi' c */
  Vec cx;
  PetscCall(with_c(c, x1, c->w2, &cx));
  PetscCall(MatMult(c->Km, cx, c->w1));
  PetscCall(VecPointwiseMult(c->w2, c->dpiv, x1));
  PetscCall(VecAXPY(c->w1, -1.0, c->w2));                /* (K - diag Pi') x1 */
  PetscCall(VecAYPX(c->w1, -c0, x2));                    /* x2 - c0 (K - Pi') x1 */
  PetscCall(MatMultTranspose(c->Bm, c->w1, y1));         /* B (...) */
  PetscCall(MatMultTransposeAdd(c->Sm, x1, y1, y1));     /* + S x1 */
  PetscCall(VecPointwiseMult(c->w1, c->dpiv, x1));
  PetscCall(VecAXPY(c->w1, c->ph->P_ref / c->ph->hstar, x2));
  PetscCall(MatMult(c->Gzm, c->w1, y2));
  PetscCall(with_c(c, x1, c->w2, &cx));
  PetscCall(VecAYPX(y2, -1.0, cx));
  PetscCall(halves_end(c, X, Y, &x, &y));
  PetscFunctionReturn(0);
}

/* The exact Newton step by the Schur complement: J (y1, y2) = (r1, r2) with
 * D^-1 = -(h* / P_ref) K:
 *   S y1 = r1 + (h* / P_ref) B K r2,   y2 = -(h* / P_ref) K (r2 - C y1). */
static PetscErrorCode pc_schur(PC pc, Vec R, Vec Y) {
  ts_ctx *c;
  const PetscScalar *r;
  PetscScalar *y;
  PetscFunctionBeginUser;
  PetscCall(PCShellGetContext(pc, &c));
  if (c->lu_failed) {
    PetscCall(PCSetFailedReason(pc, PC_FACTOR_NUMERIC_ZEROPIVOT));
    PetscCall(VecSet(Y, 0.0));
    PetscFunctionReturn(0);
  }
  double c0 = c->ph->hstar / c->ph->P_ref;
  PetscCall(halves_begin(c, R, Y, &r, &y));
  Vec r1 = c->in1, r2 = c->in2, y1 = c->out1, y2 = c->out2;
  PetscCall(MatMult(c->Km, r2, c->w1));              /* K r2 */
  PetscCall(MatMultTranspose(c->Bm, c->w1, c->w2));  /* B K r2 */
  PetscCall(VecAYPX(c->w2, c0, r1));                 /* r1 + c0 B K r2 */
  PetscCall(MatSolveTranspose(c->Sf, c->w2, y1));    /* the factor is of S^T */
  PetscCall(VecPointwiseMult(c->w1, c->dpiv, y1));   /* C y1 = y1 - Gz (Pi' y1) (moving: c y1 - Gz (Pi' c y1)) */
  PetscCall(MatMult(c->Gzm, c->w1, c->w2));
  Vec cy;
  PetscCall(with_c(c, y1, c->w1, &cy));
  PetscCall(VecAXPY(c->w2, -1.0, cy));               /* -C y1 */
  PetscCall(VecAXPY(c->w2, 1.0, r2));                /* r2 - C y1 */
  PetscCall(MatMult(c->Km, c->w2, y2));
  PetscCall(VecScale(y2, -c0));
  PetscCall(halves_end(c, R, Y, &r, &y));
  PetscFunctionReturn(0);
}

/* Newton step damping that keeps every iterate inside the domain: the
 * update X - lambda Y may shrink any h/h* by at most the factor
 * (1 - keep) (a fraction-to-the-boundary rule).  Without it, Newton steps
 * through the stiff repulsive branch of Pi (Pi ~ h^-n near h*) overshoot
 * to h <= 0 and the whole time step is rejected as a domain error. */
static PetscErrorCode precheck(SNESLineSearch ls, Vec X, Vec Y, PetscBool *changed, void *vctx) {
  ts_ctx *c = vctx;
  const PetscScalar *x;
  PetscScalar *y;
  PetscFunctionBeginUser;
  (void)ls;
  const double keep = c->o->newton_keep;
  *changed = PETSC_FALSE;
  if (!(keep > 0)) PetscFunctionReturn(0);
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArray(Y, &y));
  double alpha = 1;
  for (size_t i = 0; i < c->fm->g.n; i++) /* X_new = X - Y */
    if (y[i] > (1 - keep) * x[i]) alpha = fmin(alpha, (1 - keep) * x[i] / y[i]);
  if (alpha < 1) {
    for (size_t i = 0; i < c->N; i++) y[i] *= alpha;
    *changed = PETSC_TRUE;
  }
  PetscCall(VecRestoreArray(Y, &y));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscFunctionReturn(0);
}

/* Newton's initial guess.  TSBDF extrapolates the last states linearly in
 * time; at a moving contact line h changes by factors within a step, and
 * the linear extrapolation can even cross zero (the whole step is then lost
 * as a domain error before Newton starts).  From the second accepted state
 * on, h is extrapolated geometrically instead, h_n (h_n / h_n-1)^(dt/dt_n),
 * and P linearly (measured on tests/dewet_tcs.case: 7.5 instead of 8.7
 * Newton iterations per step).  Then every h is kept at or above newton_keep
 * times its last accepted value.  The converged solution does not depend on
 * the guess. */
static PetscErrorCode initial_guess(SNES snes, Vec X, void *vctx) {
  ts_ctx *c = vctx;
  PetscScalar *x;
  size_t n = c->fm->g.n;
  PetscFunctionBeginUser;
  (void)snes;
  const double keep = c->o->newton_keep;
  PetscCall(VecGetArray(X, &x));
  if (c->nacc >= 2 && c->t_last > c->t_prev) {
    PetscReal dt;
    PetscCall(TSGetTimeStep(c->ts, &dt));
    double r = dt / (c->t_last - c->t_prev);
    for (size_t i = 0; i < n; i++) {
      x[i] = c->last[i] * pow(c->last[i] / c->prev[i], r);
      x[n + i] = c->last[n + i] + r * (c->last[n + i] - c->prev[n + i]);
    }
  }
  if (keep > 0)
    for (size_t i = 0; i < n; i++) x[i] = fmax(x[i], keep * c->last[i]);
  PetscCall(VecRestoreArray(X, &x));
  PetscFunctionReturn(0);
}

/* The step callback runs after every accepted step (TSPostStep, where a
 * TSSetConvergedReason ends TSSolve) and once for the initial state. */
static PetscErrorCode call_back(TS ts, ts_ctx *c, PetscInt step) {
  const PetscScalar *x;
  PetscReal dt, t;
  PetscInt its = 0;
  SNES snes;
  Vec X;
  PetscFunctionBeginUser;
  PetscCall(TSGetSolution(ts, &X));
  PetscCall(TSGetTime(ts, &t));
  PetscCall(TSGetTimeStep(ts, &dt));
  PetscCall(TSGetSNES(ts, &snes));
  if (step > 0) {
    PetscCall(SNESGetIterationNumber(snes, &its));
    PetscCall(TSGetPrevTime(ts, &dt));
    dt = t - dt; /* the step just taken */
  }
  if (c->mv) { /* the accepted state's own positions */
    PetscCall(geometry_at(c, t));
    enclosed(c, c->A_last);
  }
  PetscCall(VecGetArrayRead(X, &x));
  memcpy(c->prev, c->last, 2 * c->fm->g.n * sizeof *x);
  c->t_prev = c->t_last;
  memcpy(c->last, x, 2 * c->fm->g.n * sizeof *x);
  c->nacc++;
  PetscCall(VecRestoreArrayRead(X, &x));
  c->t_last = t;
  int stop = 0;
  if (c->cb && c->cb(c->ctx, (int)step, t, dt, (int)its, c->last, &stop)) c->cb_err = 1;
  if (stop || c->cb_err) {
    c->stop = 1;
    PetscCall(TSSetConvergedReason(ts, TS_CONVERGED_USER));
  }
  PetscFunctionReturn(0);
}

static ts_ctx *poststep_ctx; /* TSPostStep and TSPreStep have no context argument */

static PetscErrorCode prestep(TS ts) {
  ts_ctx *c = poststep_ctx;
  PetscFunctionBeginUser;
  PetscReal dt;
  PetscCall(TSGetTimeStep(ts, &dt));
  c->t_tv = c->t_last; /* TSBDF takes the accepted state's C next */
  if (c->mv && c->mv->prestep && c->mv->prestep(c->mv->ctx, c->t_last, dt, c->last)) {
    c->geo_err = 1;
    snprintf(c->msg, sizeof c->msg, "the moving film's node paths from t = %.9g s could not be set", c->t_last);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "prestep");
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode prestage(TS ts, PetscReal t) {
  PetscFunctionBeginUser;
  (void)ts;
  poststep_ctx->t_tv = t;
  PetscFunctionReturn(0);
}

static PetscErrorCode poststep(TS ts) {
  PetscInt step;
  PetscFunctionBeginUser;
  PetscCall(TSGetStepNumber(ts, &step));
  PetscCall(call_back(ts, poststep_ctx, step));
  PetscFunctionReturn(0);
}

/* the Newton matrices: with the Schur complement (c->sc) n x n blocks and
 * J itself only as a shell for J x, else the dense 2n x 2n J */
static PetscErrorCode matrices_setup(ts_ctx *cp, Mat *Jp) {
  ts_ctx *c = cp;
  const film_mesh *fm = c->fm;
  size_t n = fm->g.n, N = 2 * n;
  if (c->sc) { /* Schur complement: n x n blocks, J itself only as a shell for J x */
    c->B = c->J, c->S = c->J + n * n;
    for (size_t i = 0; i < 2 * n * n; i++) c->J[i] = 0;
    PetscInt ni = (PetscInt)n;
    PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, ni, ni, c->B, &c->Bm));
    PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, ni, ni, c->S, &c->Sm));
    PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, ni, ni, NULL, &c->Km));
    PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, ni, ni, NULL, &c->Gzm));
    PetscCall(dense_fill(c->Km, c->sc->K, n));
    PetscCall(dense_fill(c->Gzm, fm->op->Gz, n));
    MatFactorInfo info;
    PetscCall(MatFactorInfoInitialize(&info));
    PetscCall(MatGetFactor(c->Sm, MATSOLVERPETSC, MAT_FACTOR_LU, &c->Sf));
    PetscCall(MatLUFactorSymbolic(c->Sf, c->Sm, NULL, NULL, &info));
    PetscCall(VecCreateSeq(PETSC_COMM_SELF, ni, &c->w1));
    PetscCall(VecDuplicate(c->w1, &c->w2));
    PetscCall(VecDuplicate(c->w1, &c->dpiv));
    if (c->mv) PetscCall(VecDuplicate(c->w1, &c->cv)); /* filled by geometry_at at t0 */
    Vec *views[] = {&c->in1, &c->in2, &c->out1, &c->out2};
    for (size_t i = 0; i < 4; i++) PetscCall(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, ni, NULL, views[i]));
    PetscCall(MatCreateShell(PETSC_COMM_SELF, (PetscInt)N, (PetscInt)N, (PetscInt)N, (PetscInt)N, c, Jp));
    PetscCall(MatShellSetOperation(*Jp, MATOP_MULT, (void (*)(void))mat_schur_mult));
  } else
    PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, (PetscInt)N, (PetscInt)N, NULL, Jp));
  return 0;
}

/* TS (BDF2 or backward Euler, local error on h only), SNES (Newton with a
 * backtracking line search, the damping pre-check, the initial guess) and
 * the linear solve (the Schur PCSHELL or dense LU) */
static PetscErrorCode solver_setup(ts_ctx *c, Mat J, Vec X, TS *tsp, Vec *atolp) {
  const film_mesh *fm = c->fm;
  const film_phys *ph = c->ph;
  const filmts_opts *o = c->o;
  size_t n = fm->g.n, N = 2 * n;
  PetscCall(TSCreate(PETSC_COMM_SELF, tsp));
  TS ts = *tsp;
  c->ts = ts;
  PetscCall(TSSetType(ts, o->scheme == FILMTS_BEULER ? TSBEULER : TSBDF));
  if (o->scheme == FILMTS_BDF2) PetscCall(TSBDFSetOrder(ts, 2));
  PetscCall(TSSetIFunction(ts, NULL, ifunction, c));
  PetscCall(TSSetIJacobian(ts, J, J, ijacobian, c));
  PetscCall(TSSetTime(ts, o->t0));
  PetscCall(TSSetTimeStep(ts, o->dt0));
  PetscCall(TSSetMaxTime(ts, o->t_end));
  PetscCall(TSSetExactFinalTime(ts, TS_EXACTFINALTIME_MATCHSTEP));
  if (o->max_steps > 0) PetscCall(TSSetMaxSteps(ts, o->max_steps));
  if (o->fixed_steps > 0) PetscCall(TSSetMaxSteps(ts, o->max_steps > 0 && o->max_steps < o->fixed_steps ? o->max_steps : o->fixed_steps));
  PetscCall(TSSetMaxSNESFailures(ts, -1)); /* dt_min ends a hopeless retry loop (ifunction) */
  PetscCall(TSSetMaxStepRejections(ts, -1));
  /* local error control on h only; p is algebraic and follows */
  PetscCall(VecDuplicate(X, atolp));
  PetscScalar *at;
  PetscCall(VecGetArray(*atolp, &at));
  for (size_t i = 0; i < n; i++) at[i] = o->atol_h / ph->hstar;
  for (size_t i = n; i < N; i++) at[i] = 1e30;
  PetscCall(VecRestoreArray(*atolp, &at));
  PetscCall(TSSetTolerances(ts, 0.0, *atolp, o->rtol, NULL));
  TSAdapt adapt;
  PetscCall(TSGetAdapt(ts, &adapt));
  PetscCall(TSAdaptSetType(adapt, o->fixed_steps > 0 ? TSADAPTNONE : TSADAPTBASIC));
  PetscCall(TSAdaptSetStepLimits(adapt, o->dt_min, o->dt_max));
  SNES snes;
  PetscCall(TSGetSNES(ts, &snes));
  PetscCall(SNESSetType(snes, SNESNEWTONLS));
  PetscCall(SNESSetTolerances(snes, o->snes_atol, o->snes_rtol, o->snes_stol > 0 ? o->snes_stol : 1e-14, 30, 10000));
  if (o->lag_jacobian > 1) PetscCall(SNESSetLagJacobian(snes, o->lag_jacobian));
  SNESLineSearch ls;
  PetscCall(SNESGetLineSearch(snes, &ls));
  PetscCall(SNESLineSearchSetType(ls, SNESLINESEARCHBT));
  PetscCall(SNESLineSearchSetPreCheck(ls, precheck, c));
  PetscCall(SNESSetComputeInitialGuess(snes, initial_guess, c));
  KSP ksp;
  PetscCall(SNESGetKSP(snes, &ksp));
  PetscCall(KSPSetType(ksp, KSPPREONLY));
  PC pc;
  PetscCall(KSPGetPC(ksp, &pc));
  if (c->sc) {
    PetscCall(PCSetType(pc, PCSHELL));
    PetscCall(PCShellSetContext(pc, c));
    PetscCall(PCShellSetApply(pc, pc_schur));
    PetscCall(PCShellSetName(pc, "film Schur complement (n x n dense LU)"));
  } else
    PetscCall(PCSetType(pc, PCLU));
  poststep_ctx = c;
  PetscCall(TSSetPostStep(ts, poststep));
  if (c->mv) PetscCall(TSSetPreStep(ts, prestep));
  if (c->mv && o->scheme == FILMTS_BDF2) {
    PetscCall(TSSetTransientVariable(ts, tvar, c));
    PetscCall(TSSetPreStage(ts, prestage));
  }
  PetscCall(TSSetFromOptions(ts));
  PetscCall(TSSetSolution(ts, X));
  PetscCall(TSSetUp(ts));
  return 0;
}

#define CHK(call)                                                         \
  do {                                                                    \
    if (call) {                                                           \
      snprintf(err, len, "PETSc call failed: %s", #call);                 \
      goto done;                                                          \
    }                                                                     \
  } while (0)

int filmts_run(const film_mesh *fm, const filmts_factors *sc, const film_phys *ph, const filmts_opts *o,
               double *x, double *t, filmts_cb cb, void *ctx, char *err, size_t len) {
  return filmts_run_moving(fm, sc, NULL, ph, o, x, t, cb, ctx, err, len);
}

int filmts_run_moving(const film_mesh *fm, const filmts_factors *sc, const filmts_motion *mv,
                      const film_phys *ph, const filmts_opts *o, double *x, double *t, filmts_cb cb,
                      void *ctx, char *err, size_t len) {
  size_t n = fm->g.n, N = 2 * n;
  if (mv && !fm->ale.abar) {
    snprintf(err, len, "moving nodes without reference areas (film_ale_init)");
    return -1;
  }
  if (fm->op && !fm->op->Gz) {
    snprintf(err, len, "the Newton solve needs the surface operator's dense form (a matrix-free operator "
                       "needs a matrix-free solve)");
    return -1;
  }
  if (sc && (sc->n != n || !sc->K)) {
    snprintf(err, len, "the Schur factors are not those of this film (%zu nodes, film %zu)", sc->n, n);
    return -1;
  }
  int rc = -1;
  ts_ctx c = {.fm = fm, .sc = sc, .mv = mv, .t_geo = NAN, .ph = ph, .o = o, .cb = cb, .ctx = ctx, .N = N};
  c.J = sc ? malloc(2 * n * n * sizeof *c.J) : malloc(N * N * sizeof *c.J);
  c.dpi = malloc(n * sizeof *c.dpi);
  c.last = malloc(2 * n * sizeof *c.last);
  if (c.last) memcpy(c.last, x, 2 * n * sizeof *x);
  c.t_last = o->t0;
  c.prev = malloc(2 * n * sizeof *c.prev);
  size_t ne = fm->g.ne;
  if (mv) {
    c.A0 = calloc(3 * (ne ? ne : 1), sizeof *c.A0);
    c.A_last = c.A0 ? c.A0 + ne : NULL;
    c.sweep = c.A0 ? c.A0 + 2 * ne : NULL;
  }
  TS ts = NULL;
  Vec X = NULL, atol = NULL;
  Mat J = NULL;
  if (!c.J || !c.last || !c.prev || !c.dpi || (mv && !c.A0)) {
    snprintf(err, len, "out of memory (%zu x %zu Jacobian)", N, N);
    goto done;
  }
  if (filmts_init()) {
    snprintf(err, len, "PETSc initialisation failed");
    goto done;
  }
  CHK(VecCreateSeq(PETSC_COMM_SELF, (PetscInt)N, &X));
  PetscScalar *xa;
  CHK(VecGetArray(X, &xa));
  memcpy(xa, x, N * sizeof *x);
  CHK(VecRestoreArray(X, &xa));
  CHK(matrices_setup(&c, &J));
  if (mv && geometry_at(&c, o->t0)) { /* the film may be at a failed trial time of the last run */
    snprintf(err, len, "%s", c.msg);
    goto done;
  }
  if (mv && film_face_enclosed(c.fm, c.A0)) {
    snprintf(err, len, "moving nodes need a chain of faces (an axisymmetric film)");
    goto done;
  }
  c.t_tv = o->t0;
  CHK(solver_setup(&c, J, X, &ts, &atol));
  CHK(call_back(ts, &c, 0));
  PetscErrorCode perr = c.stop ? 0 : TSSolve(ts, X);
  TSConvergedReason reason;
  TSGetConvergedReason(ts, &reason);
  memcpy(x, c.last, 2 * n * sizeof *x);
  *t = c.t_last;
  if (perr && (c.too_small || c.geo_err)) {
    snprintf(err, len, "%s", c.msg);
    goto done;
  }
  if (perr) {
    snprintf(err, len, "time integration failed at t = %.6g s (PETSc error %d)", c.t_last, (int)perr);
    goto done;
  }
  if (c.cb_err) {
    snprintf(err, len, "stopped at t = %.6g s by the step callback", c.t_last);
    goto done;
  }
  if (reason < 0) {
    PetscReal dt;
    TSGetTimeStep(ts, &dt);
    snprintf(err, len, "time integration diverged at t = %.6g s (TS reason %s, dt = %.3g s): "
                       "Newton did not converge even at the smallest step",
             c.t_last, TSConvergedReasons[reason], dt);
    goto done;
  }
  rc = 0;
done:
  if (ts) TSDestroy(&ts);
  if (X) VecDestroy(&X);
  if (atol) VecDestroy(&atol);
  if (J) MatDestroy(&J);
  Mat *mats[] = {&c.Bm, &c.Sm, &c.Sf, &c.Km, &c.Gzm};
  for (size_t i = 0; i < sizeof mats / sizeof *mats; i++)
    if (*mats[i]) MatDestroy(mats[i]);
  Vec *vecs[] = {&c.w1, &c.w2, &c.dpiv, &c.cv, &c.in1, &c.in2, &c.out1, &c.out2};
  for (size_t i = 0; i < sizeof vecs / sizeof *vecs; i++)
    if (*vecs[i]) VecDestroy(vecs[i]);
  free(c.J);
  free(c.dpi);
  free(c.last);
  free(c.prev);
  free(c.A0);
  return rc;
}
