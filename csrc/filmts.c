/* filmts.c -- PETSc TS driver for the film DAE (see filmts.h). */
#include "filmts.h"

#include <petscts.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  const film_mesh *fm;
  const film_phys *ph;
  const filmts_opts *o;
  filmts_cb cb;
  void *ctx;
  size_t N;           /* unknowns: n (reduced form) or 2n */
  double *J;          /* dense Jacobian scratch, row-major */
  double *x2;         /* full state (g, p) for the callback (reduced form) */
  int stop, cb_err, too_small;
  double *last;       /* last accepted state */
  double t_last;
  char msg[512];
} ts_ctx;

static PetscErrorCode ifunction(TS ts, PetscReal t, Vec X, Vec Xdot, Vec F, void *vctx) {
  ts_ctx *c = vctx;
  const PetscScalar *x, *xd;
  PetscScalar *f;
  PetscFunctionBeginUser;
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
  int dom = c->fm->K ? film_residual_red(c->fm, c->ph, t, x, xd, f)
                     : film_residual(c->fm, c->ph, t, x, xd, f);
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

static PetscErrorCode ijacobian(TS ts, PetscReal t, Vec X, Vec Xdot, PetscReal shift, Mat A,
                                Mat B, void *vctx) {
  ts_ctx *c = vctx;
  const PetscScalar *x, *xd;
  size_t N = c->N;
  PetscFunctionBeginUser;
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArrayRead(Xdot, &xd));
  for (size_t i = 0; i < c->fm->n; i++)
    if (!(x[i] > 0)) { /* outside the domain: leave the matrix, SNES will fail the step */
      PetscCall(VecRestoreArrayRead(Xdot, &xd));
      PetscCall(VecRestoreArrayRead(X, &x));
      PetscFunctionReturn(0);
    }
  if (c->fm->K)
    film_jacobian_red(c->fm, c->ph, t, x, xd, shift, c->J);
  else
    film_jacobian(c->fm, c->ph, t, x, xd, shift, c->J);
  PetscCall(VecRestoreArrayRead(Xdot, &xd));
  PetscCall(VecRestoreArrayRead(X, &x));
  /* MATSEQDENSE stores column-major */
  PetscScalar *a;
  PetscCall(MatDenseGetArray(B, &a));
  for (size_t i = 0; i < N; i++)
    for (size_t j = 0; j < N; j++) a[j * N + i] = c->J[i * N + j];
  PetscCall(MatDenseRestoreArray(B, &a));
  PetscCall(MatAssemblyBegin(B, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(B, MAT_FINAL_ASSEMBLY));
  if (A != B) {
    PetscCall(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  }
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
  for (size_t i = 0; i < c->fm->n; i++) /* X_new = X - Y */
    if (y[i] > (1 - keep) * x[i]) alpha = fmin(alpha, (1 - keep) * x[i] / y[i]);
  if (alpha < 1) {
    for (size_t i = 0; i < c->N; i++) y[i] *= alpha;
    *changed = PETSC_TRUE;
  }
  PetscCall(VecRestoreArray(Y, &y));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscFunctionReturn(0);
}

/* The same rule for the predictor: TSBDF extrapolates the last states to the
 * new time, and near a moving contact line the extrapolated h can cross zero
 * (the whole step is then lost as a domain error before Newton starts).
 * Every h of the initial guess is kept at or above newton_keep times its
 * last accepted value; the converged solution does not depend on it. */
static PetscErrorCode initial_guess(SNES snes, Vec X, void *vctx) {
  ts_ctx *c = vctx;
  PetscScalar *x;
  PetscFunctionBeginUser;
  (void)snes;
  const double keep = c->o->newton_keep;
  if (!(keep > 0)) PetscFunctionReturn(0);
  PetscCall(VecGetArray(X, &x));
  for (size_t i = 0; i < c->fm->n; i++) x[i] = fmax(x[i], keep * c->last[i]);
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
  PetscCall(VecGetArrayRead(X, &x));
  if (c->fm->K)
    film_expand_red(c->fm, c->ph, t, x, c->last);
  else
    memcpy(c->last, x, 2 * c->fm->n * sizeof *x);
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

static ts_ctx *poststep_ctx; /* TSPostStep has no context argument */

static PetscErrorCode poststep(TS ts) {
  PetscInt step;
  PetscFunctionBeginUser;
  PetscCall(TSGetStepNumber(ts, &step));
  PetscCall(call_back(ts, poststep_ctx, step));
  PetscFunctionReturn(0);
}

static int petsc_ready;

/* OpenBLAS, when it is the BLAS behind PETSc: its threads cost more than they
 * save on these dense systems of a few hundred unknowns (measured: a
 * 166-node film ran 5x faster on one thread). */
extern void openblas_set_num_threads(int) __attribute__((weak));

static void petsc_done(void) {
  if (petsc_ready) PetscFinalize();
}

int filmts_init(void) {
  if (petsc_ready) return 0;
  int argc = 1;
  char *args[] = {"wetad", NULL}, **argv = args;
  if (openblas_set_num_threads) {
    const char *e = getenv("WETAD_BLAS_THREADS");
    openblas_set_num_threads(e && atoi(e) > 0 ? atoi(e) : 1);
  }
  if (PetscInitialize(&argc, &argv, NULL, NULL)) return -1;
  PetscPushErrorHandler(PetscReturnErrorHandler, NULL); /* errors come back as codes */
  petsc_ready = 1;
  atexit(petsc_done);
  return 0;
}

int filmts_reduce(film_mesh *fm, char *err, size_t len) {
  size_t n = fm->n, ne = fm->ne;
  Mat A = NULL, Id = NULL, Kinv = NULL;
  int rc = -1;
  if (!fm->Gz) {
    snprintf(err, len, "reduced form: no elastic operator (a rigid film has P as its unknown)");
    return -1;
  }
  if (filmts_init()) {
    snprintf(err, len, "PETSc initialisation failed");
    return -1;
  }
  free(fm->K), free(fm->GvK), free(fm->GvK1);
  fm->K = malloc(n * n * sizeof *fm->K);
  fm->GvK = fm->Gv ? malloc(ne * n * sizeof *fm->GvK) : NULL;
  fm->GvK1 = fm->Gv ? calloc(ne, sizeof *fm->GvK1) : NULL;
  if (!fm->K || (fm->Gv && (!fm->GvK || !fm->GvK1))) {
    snprintf(err, len, "out of memory (%zu x %zu operator inverse)", n, n);
    goto done;
  }
  /* K = Gz^-1 by PETSc's dense LU (LAPACK getrf/getrs) */
  PetscScalar *a;
  if (MatCreateSeqDense(PETSC_COMM_SELF, (PetscInt)n, (PetscInt)n, NULL, &A) ||
      MatCreateSeqDense(PETSC_COMM_SELF, (PetscInt)n, (PetscInt)n, NULL, &Id) ||
      MatCreateSeqDense(PETSC_COMM_SELF, (PetscInt)n, (PetscInt)n, NULL, &Kinv) ||
      MatDenseGetArray(A, &a)) {
    snprintf(err, len, "reduced form: PETSc dense matrices");
    goto done;
  }
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) a[j * n + i] = fm->Gz[i * n + j];
  MatDenseRestoreArray(A, &a);
  for (size_t i = 0; i < n; i++) MatSetValue(Id, (PetscInt)i, (PetscInt)i, 1.0, INSERT_VALUES);
  MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY);
  MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY);
  MatAssemblyBegin(Id, MAT_FINAL_ASSEMBLY);
  MatAssemblyEnd(Id, MAT_FINAL_ASSEMBLY);
  if (MatLUFactor(A, NULL, NULL, NULL) || MatMatSolve(A, Id, Kinv)) {
    snprintf(err, len, "reduced form: the elastic operator Gz (%zu x %zu) is singular", n, n);
    goto done;
  }
  MatDenseGetArray(Kinv, &a);
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) fm->K[i * n + j] = a[j * n + i];
  MatDenseRestoreArray(Kinv, &a);
  for (size_t e = 0; fm->Gv && e < ne; e++) {
    const double *gv = &fm->Gv[e * n];
    double *out = &fm->GvK[e * n];
    for (size_t j = 0; j < n; j++) out[j] = 0;
    for (size_t k = 0; k < n; k++) {
      if (gv[k] == 0) continue;
      const double *kk = &fm->K[k * n];
      for (size_t j = 0; j < n; j++) out[j] += gv[k] * kk[j];
    }
    for (size_t j = 0; j < n; j++) fm->GvK1[e] += out[j];
  }
  rc = 0;
done:
  if (A) MatDestroy(&A);
  if (Id) MatDestroy(&Id);
  if (Kinv) MatDestroy(&Kinv);
  if (rc) {
    free(fm->K), free(fm->GvK), free(fm->GvK1);
    fm->K = fm->GvK = fm->GvK1 = NULL;
  }
  return rc;
}

#define CHK(call)                                                         \
  do {                                                                    \
    if (call) {                                                           \
      snprintf(err, len, "PETSc call failed: %s", #call);                 \
      goto done;                                                          \
    }                                                                     \
  } while (0)

int filmts_run(const film_mesh *fm, const film_phys *ph, const filmts_opts *o, double *x,
               double *t, filmts_cb cb, void *ctx, char *err, size_t len) {
  size_t n = fm->n, N = fm->K ? n : 2 * n;
  int rc = -1;
  ts_ctx c = {.fm = fm, .ph = ph, .o = o, .cb = cb, .ctx = ctx, .N = N};
  c.J = malloc(N * N * sizeof *c.J);
  c.last = malloc(2 * n * sizeof *c.last);
  if (c.last) memcpy(c.last, x, 2 * n * sizeof *x);
  c.t_last = o->t0;
  TS ts = NULL;
  Vec X = NULL, atol = NULL;
  Mat J = NULL;
  if (!c.J || !c.last) {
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
  CHK(MatCreateSeqDense(PETSC_COMM_SELF, (PetscInt)N, (PetscInt)N, NULL, &J));
  CHK(TSCreate(PETSC_COMM_SELF, &ts));
  CHK(TSSetType(ts, o->scheme == FILMTS_BEULER ? TSBEULER : TSBDF));
  if (o->scheme == FILMTS_BDF2) CHK(TSBDFSetOrder(ts, 2));
  CHK(TSSetIFunction(ts, NULL, ifunction, &c));
  CHK(TSSetIJacobian(ts, J, J, ijacobian, &c));
  CHK(TSSetTime(ts, o->t0));
  CHK(TSSetTimeStep(ts, o->dt0));
  CHK(TSSetMaxTime(ts, o->t_end));
  CHK(TSSetExactFinalTime(ts, TS_EXACTFINALTIME_MATCHSTEP));
  if (o->max_steps > 0) CHK(TSSetMaxSteps(ts, o->max_steps));
  CHK(TSSetMaxSNESFailures(ts, -1)); /* dt_min ends a hopeless retry loop (ifunction) */
  CHK(TSSetMaxStepRejections(ts, -1));
  /* local error control on h only; p is algebraic and follows */
  CHK(VecDuplicate(X, &atol));
  PetscScalar *at;
  CHK(VecGetArray(atol, &at));
  for (size_t i = 0; i < n; i++) at[i] = o->atol_h / ph->hstar;
  for (size_t i = n; i < N; i++) at[i] = 1e30;
  CHK(VecRestoreArray(atol, &at));
  CHK(TSSetTolerances(ts, 0.0, atol, o->rtol, NULL));
  TSAdapt adapt;
  CHK(TSGetAdapt(ts, &adapt));
  CHK(TSAdaptSetType(adapt, TSADAPTBASIC));
  CHK(TSAdaptSetStepLimits(adapt, o->dt_min, o->dt_max));
  SNES snes;
  CHK(TSGetSNES(ts, &snes));
  CHK(SNESSetType(snes, SNESNEWTONLS));
  CHK(SNESSetTolerances(snes, o->snes_atol, o->snes_rtol, o->snes_stol > 0 ? o->snes_stol : 1e-14, 30, 10000));
  if (o->lag_jacobian > 1) CHK(SNESSetLagJacobian(snes, o->lag_jacobian));
  SNESLineSearch ls;
  CHK(SNESGetLineSearch(snes, &ls));
  CHK(SNESLineSearchSetType(ls, SNESLINESEARCHBT));
  CHK(SNESLineSearchSetPreCheck(ls, precheck, &c));
  CHK(SNESSetComputeInitialGuess(snes, initial_guess, &c));
  KSP ksp;
  CHK(SNESGetKSP(snes, &ksp));
  CHK(KSPSetType(ksp, KSPPREONLY));
  PC pc;
  CHK(KSPGetPC(ksp, &pc));
  CHK(PCSetType(pc, PCLU));
  poststep_ctx = &c;
  CHK(TSSetPostStep(ts, poststep));
  CHK(TSSetFromOptions(ts));
  CHK(TSSetSolution(ts, X));
  CHK(TSSetUp(ts));
  CHK(call_back(ts, &c, 0));
  PetscErrorCode perr = c.stop ? 0 : TSSolve(ts, X);
  TSConvergedReason reason;
  TSGetConvergedReason(ts, &reason);
  memcpy(x, c.last, 2 * n * sizeof *x);
  *t = c.t_last;
  if (perr && c.too_small) {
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
  free(c.J);
  free(c.last);
  return rc;
}
