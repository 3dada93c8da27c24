/* filmts.c -- PETSc TS driver for the film DAE (see filmts.h). */
#include "film/filmts.h"
#include "film/mfnk.h"
#include "film/sweep.h"
#include "film/newton.h"

#include <petscts.h>
#include <petsc/private/tsimpl.h> /* ts->data, ts->steps: the BDF history (below) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* TSBDF's history.  PETSc has no call that gets or sets it (TSTrajectory
 * restores states, not BDF's history), so the checkpoint reads it from, and
 * the resume writes it into, TSBDF's own data: the layout below is PETSc
 * 3.18's TS_BDF (src/ts/impls/bdf/bdf.c).  It is checked at run time before
 * any use (the order, the history vectors' class and size, an empty history
 * after TSSetUp); a PETSc of another version, or a check that fails, gives
 * the restart, with a warning. */
#if PETSC_VERSION_MAJOR == 3 && PETSC_VERSION_MINOR == 18
#define FILMTS_BDF_DATA 1
#define FILMTS_EXACT_STEPS 10 /* exact Newton steps after a failure on kept factors (poststage) */
typedef struct {
  PetscInt k, n;
  PetscReal time[6 + 2];
  Vec work[6 + 2];
  Vec tvwork[6 + 2];
  PetscReal shift;
  Vec vec_dot, vec_wrk, vec_lte;
  PetscBool transientvar;
  PetscInt order;
  TSStepStatus status;
} bdf_data;
#else
typedef struct { /* never filled: bdf_of gives NULL */
  PetscInt k, n;
  PetscReal time[8];
  Vec work[8], tvwork[8];
  PetscBool transientvar;
} bdf_data;
#endif

#ifdef FILMTS_BDF_DATA
/* v is a PETSc vector of N entries */
static int vec_of(Vec v, size_t N) {
  PetscInt sz;
  return v && ((PetscObject)v)->classid == VEC_CLASSID && !VecGetSize(v, &sz) && (size_t)sz == N;
}
#endif

/* TSBDF's data of ts when it is a BDF2 whose first three history vectors
 * (and, with a transient variable, the last two of its) are vectors of N,
 * else NULL */
static bdf_data *bdf_of(TS ts, size_t N) {
#ifdef FILMTS_BDF_DATA
  PetscBool is;
  if (PetscObjectTypeCompare((PetscObject)ts, TSBDF, &is) || !is || !ts->data)
    return NULL;
  bdf_data *b = ts->data;
  if (b->order != 2 || (b->transientvar != PETSC_TRUE && b->transientvar != PETSC_FALSE) || b->k < 0 || b->k > 2 ||
      b->n < 0 || b->n > 7)
    return NULL;
  for (int i = 0; i < 3; i++)
    if (!vec_of(b->work[i], N) || (i && b->transientvar && !vec_of(b->tvwork[i], N))) return NULL;
  return b;
#else
  (void)ts, (void)N;
  return NULL;
#endif
}

void filmts_history_free(filmts_history *h) {
  free(h->x), free(h->tv), free(h->A0);
  *h = (filmts_history){0};
}

typedef struct {
  const film_mesh *fm;
  int schur;                /* the Schur-complement solve (newton.h), else the 2n x 2n one */
  film_newton nt;
  int mf;                   /* the matrix-free Newton-Krylov solve (mfnk.h): an operator without a dense form */
  film_mf mfs;
  filmts_stats *stats, stats0; /* the caller's counts (o->stats, may be NULL) and theirs before this run */
  Mat P;                    /* its preconditioner matrix */
  const filmts_motion *mv;  /* moving nodes, or NULL */
  double t_geo;             /* the time fm is at (moving nodes) */
  int geo_err;
  const film_phys *ph;
  const filmts_opts *o;
  filmts_cb cb;
  void *ctx;
  size_t N;           /* unknowns: 2n */
  double *J;          /* dense Jacobian, row-major (no Schur) */
  int stop, cb_err, too_small;
  double *last;       /* last accepted state */
  double t_last;
  double *prev, t_prev; /* the accepted state before last (log predictor) */
  int nacc;             /* accepted states so far */
  /* moving nodes: the faces' sweep rates, the integrator's own
   * derivative of the areas (sweep.h), its transient variable taken at t_tv */
  double t_tv;
  film_sweeps sw;
  film_snes_test st;    /* Newton's convergence test's state (newton.h) */
  TS ts;
  char msg[512];
} ts_ctx;

/* moving nodes: the film at time t (its matrices refreshed for the Schur solve) */
static PetscErrorCode geometry_at(ts_ctx *c, double t) {
  PetscFunctionBeginUser;
  if (!c->mv || t == c->t_geo) PetscFunctionReturn(0);
  const film_mesh *fm = c->fm;
  if (c->mv->geometry(c->mv->ctx, t, &fm) || fm->g.n != c->fm->g.n || (c->schur && !fm->op)) {
    c->geo_err = 1;
    snprintf(c->msg, sizeof c->msg, "the moving film's geometry at t = %.9g s could not be built", t);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "geometry");
  }
  c->fm = fm, c->t_geo = t;
  if (c->schur) PetscCall(film_newton_geometry(&c->nt, fm));
  if (c->mf) PetscCall(film_mf_geometry(&c->mfs, fm));
  PetscFunctionReturn(0);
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
  film_sweeps_areas(&c->sw, c->fm, y + n);
  PetscCall(VecRestoreArray(C, &y));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscFunctionReturn(0);
}

/* The film at t with the sweep rates of this step (moving nodes; xd the
 * solver's time derivative, whose second half is dA/dt under BDF); NULL
 * when a triangle film's rates fail (a PETSc error) */
static const film_mesh *film_at(ts_ctx *c, double t, const double *xd, film_mesh *buf) {
  if (!c->mv) return c->fm;
  const double *dAdt = c->o->scheme == FILMTS_BDF2 ? xd + c->fm->g.n : NULL;
  if (film_sweeps_rates(&c->sw, c->fm, t, c->t_last, dAdt)) return NULL;
  *buf = *c->fm;
  buf->ale.sweep = c->sw.rate;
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
  const film_mesh *fm = film_at(c, t, xd, &fmv);
  PetscCheck(fm, PETSC_COMM_SELF, PETSC_ERR_LIB, "the faces' sweep rates");
  int dom = film_residual(fm, c->ph, t, x, xd, f);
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
  PetscCheck(fm, PETSC_COMM_SELF, PETSC_ERR_LIB, "the faces' sweep rates");
  if (c->mf) {
    PetscErrorCode e = film_mf_jacobian(&c->mfs, fm, t, x, xd, shift);
    PetscCall(VecRestoreArrayRead(Xdot, &xd));
    PetscCall(VecRestoreArrayRead(X, &x));
    PetscCall(e);
  } else if (c->schur) {
    SNES snes;
    KSP ksp;
    PetscCall(TSGetSNES(ts, &snes));
    PetscCall(SNESGetKSP(snes, &ksp));
    PetscErrorCode e = film_newton_jacobian(&c->nt, fm, ksp, t, x, xd, shift);
    PetscCall(VecRestoreArrayRead(Xdot, &xd));
    PetscCall(VecRestoreArrayRead(X, &x));
    PetscCall(e);
  } else {
    film_jacobian(fm, c->ph, t, x, xd, shift, c->J);
    PetscCall(VecRestoreArrayRead(Xdot, &xd));
    PetscCall(VecRestoreArrayRead(X, &x));
    PetscCall(film_dense_fill(B, c->J, N));
  }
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

/* the history after an accepted step (X its state) into c->o->hist */
static int history_get(ts_ctx *c, TS ts, Vec X) {
  filmts_history *h = c->o->hist;
  size_t N = c->N;
  bdf_data *b = c->o->scheme != FILMTS_BDF2 ? NULL : bdf_of(ts, N);
  size_t ne = c->mv ? c->sw.nA : 0;
  if (!b || b->k < 1 || (c->mv != NULL) != (b->transientvar == PETSC_TRUE)) return -1;
  if (h->N != N || h->ne != ne || !h->x) {
    free(h->x), free(h->tv), free(h->A0);
    h->x = malloc(3 * N * sizeof *h->x);
    h->tv = ne ? malloc(2 * N * sizeof *h->tv) : NULL;
    h->A0 = ne ? malloc(ne * sizeof *h->A0) : NULL;
    h->N = N, h->ne = ne;
    if (!h->x || (ne && (!h->tv || !h->A0))) return -1;
  }
  Vec v[5] = {X, b->work[1], b->work[2], ne ? b->tvwork[1] : NULL, ne ? b->tvwork[2] : NULL};
  for (int i = 0; i < (ne ? 5 : 3); i++) {
    const PetscScalar *a;
    if (VecGetArrayRead(v[i], &a)) return -1;
    memcpy(i < 3 ? h->x + (size_t)i * N : h->tv + (size_t)(i - 3) * N, a, N * sizeof *a);
    if (VecRestoreArrayRead(v[i], &a)) return -1;
  }
  if (ne) memcpy(h->A0, c->sw.A0, ne * sizeof *h->A0);
  PetscInt steps;
  PetscReal dt;
  if (TSGetStepNumber(ts, &steps) || TSGetTimeStep(ts, &dt)) return -1;
  h->steps = steps, h->dt_next = dt, h->k = (int)b->k, h->nh = (int)b->n, h->nacc = c->nacc;
  h->fixed_steps = c->o->fixed_steps;
  h->t[0] = c->t_last, h->t[1] = b->time[1], h->t[2] = b->time[2];
  h->valid = 1;
  return 0;
}

/* The resume: TSBDF (set up, empty) goes on from the history h, as the TS
 * that wrote it would have: its two history states and times, order and
 * count, the step count and the next step; after the first state's
 * callback the predictor's last two states (history_resumed).  0, or -1
 * when h does not fit this run (nothing changed). */
static int history_set(ts_ctx *c, TS ts, const filmts_history *h, const double *x) {
  size_t N = c->N;
  bdf_data *b = c->o->scheme != FILMTS_BDF2 ? NULL : bdf_of(ts, N);
  size_t ne = c->mv ? c->sw.nA : 0;
  if (!b || b->k != 0 || b->n != 0 || !h->valid || h->N != N || !h->x || h->k < 1 || h->k > 2 || h->nh < 1 ||
      h->t[0] != c->o->t0 || memcmp(h->x, x, N * sizeof *x) || !(h->dt_next > 0) ||
      (c->mv != NULL) != (b->transientvar == PETSC_TRUE) || h->ne != ne || (ne && (!h->tv || !h->A0)))
    return -1;
  for (int i = 1; i < 3; i++) {
    PetscScalar *a;
    if (VecGetArray(b->work[i], &a)) return -1;
    memcpy(a, h->x + (size_t)i * N, N * sizeof *a);
    if (VecRestoreArray(b->work[i], &a)) return -1;
    b->time[i] = h->t[i];
    if (ne) { /* the transient variables, as the run that wrote them had them */
      if (VecGetArray(b->tvwork[i], &a)) return -1;
      memcpy(a, h->tv + (size_t)(i - 1) * N, N * sizeof *a);
      if (VecRestoreArray(b->tvwork[i], &a)) return -1;
    }
  }
  if (ne) memcpy(c->sw.A0, h->A0, ne * sizeof *c->sw.A0); /* that run's reference: C = (x, A - A0) */
  b->k = h->k, b->n = h->nh;
  if (TSSetStepNumber(ts, h->steps) || TSSetTimeStep(ts, h->dt_next)) return -1;
  ts->steprestart = PETSC_FALSE; /* TSSolve restarts only a TS at step 0 */
  return 0;
}

static void history_resumed(ts_ctx *c, const filmts_history *h) {
  memcpy(c->prev, h->x + c->N, c->N * sizeof *c->prev);
  c->t_prev = h->t[1];
  c->nacc = h->nacc;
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
    film_sweeps_accept(&c->sw, c->fm);
  }
  PetscCall(VecGetArrayRead(X, &x));
  memcpy(c->prev, c->last, 2 * c->fm->g.n * sizeof *x);
  c->t_prev = c->t_last;
  memcpy(c->last, x, 2 * c->fm->g.n * sizeof *x);
  c->nacc++;
  PetscCall(VecRestoreArrayRead(X, &x));
  c->t_last = t;
  if (step > 0 && c->o->hist && history_get(c, ts, X)) c->o->hist->valid = 0;
  int stop = 0;
  if (c->mf && c->stats) /* the counts so far, added to the caller's (a run of several stretches) */
    c->stats->krylov_its = c->stats0.krylov_its + c->mfs.ksp_its,
    c->stats->linear_solves = c->stats0.linear_solves + c->mfs.ksp_solves,
    c->stats->pc_factors = c->stats0.pc_factors + c->mfs.refactors;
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

/* After a stage: unless it was a restart's half step that converged (whose
 * state TSBDF takes the transient variable of next, at the stage's time),
 * the next transient variable TSBDF asks for is the accepted state's: a
 * restart's retry begins by taking it again (TSBDF_Restart), and with a
 * stale time there every retried first step of a stretch broke the
 * geometric conservation law (measured: the local error estimate of the
 * retried first step after a co-moving regrid rose to 157 tolerances).
 * On fixed nodes with kept factors: a Newton failure's exact retries
 * (below). */
static PetscErrorCode poststage(TS ts, PetscReal st, PetscInt i, Vec *Y) {
  ts_ctx *c = poststep_ctx;
  PetscReal t, dt;
  SNES snes;
  SNESConvergedReason r;
  PetscFunctionBeginUser;
  (void)i, (void)Y;
  PetscCall(TSGetTime(ts, &t));
  PetscCall(TSGetTimeStep(ts, &dt));
  PetscCall(TSGetSNES(ts, &snes));
  PetscCall(SNESGetConvergedReason(snes, &r));
  if (c->mv && c->o->scheme == FILMTS_BDF2 && (st > t + 0.75 * dt || r < 0)) c->t_tv = c->t_last;
  /* Newton failed on kept factors (pc_keep_its > 0): the retry and the
   * next FILMTS_EXACT_STEPS accepted steps take exact Newton steps (the
   * Schur LU refreshed at every Jacobian, PREONLY), as pc_keep_its = 0.
   * GMRES's recursive residual drifts from the true one where J's entries
   * are large and cancel (the thick film of the approach, ||J|| ~ 1e18):
   * cases/fig2_12_model_a.case with pc_keep_its = 5 at t = 1.75e-4 s had a
   * recursive residual of 1e-5 of ||F|| and a true one of 200 ||F||, and
   * failed down to dt_min at every retry, fresh factors or kept */
  if (r < 0 && c->schur && c->nt.keep_its > 0) c->nt.exact = FILMTS_EXACT_STEPS; /* pc_due: refresh */
  PetscFunctionReturn(0);
}

static PetscErrorCode poststep(TS ts) {
  PetscInt step;
  PetscFunctionBeginUser;
  if (poststep_ctx->schur && poststep_ctx->nt.exact > 0) poststep_ctx->nt.exact--; /* an accepted step */
  PetscCall(TSGetStepNumber(ts, &step));
  PetscCall(call_back(ts, poststep_ctx, step));
  PetscFunctionReturn(0);
}

/* the Newton matrices: with the Schur complement the n x n blocks and J
 * itself as a shell for J x (newton.h), else the dense 2n x 2n J */
static PetscErrorCode matrices_setup(ts_ctx *c, const filmts_factors *sc, Mat *Jp) {
  PetscFunctionBeginUser;
  if (c->mf) {
    PetscCall(film_mf_setup(&c->mfs, c->fm, c->ph, c->o->krylov_rtol, c->o->mf_coarse, c->o->near_lu, Jp, &c->P));
    c->mfs.keep_its = c->o->pc_keep_its;
  } else if (c->schur)
    PetscCall(film_newton_setup(&c->nt, c->fm, sc, c->ph, c->mv != NULL, c->o->pc_keep_its, c->o->krylov_rtol, Jp));
  else
    PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, (PetscInt)c->N, (PetscInt)c->N, NULL, Jp));
  PetscFunctionReturn(0);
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
  PetscCall(TSSetIJacobian(ts, J, c->mf ? c->P : J, ijacobian, c));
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
  /* 30 Newton iterations; 100 in the fixed steps after a regrid or a
   * restart, where the first solve projects a transferred state onto the
   * film's equations: a (5, 4) spot's first band at 1.52 nm layers (l/4)
   * began at ||F|| = 1.1e8 whatever dt, and the one solve that the stall
   * rule let run fell steadily to 60 at iteration 30 (2e3 at 29), where
   * DIVERGED_MAX_IT failed it and the retries went down to dt_min */
  c->st = (film_snes_test){.stall = c->mf, .atol = o->snes_atol, .n = n, .tol_h = o->atol_h / ph->hstar, .dk = NAN,
                          .inc = c->mf ? o->newton_inc : 0};
  PetscCall(film_snes_newton(snes, &c->st, o->snes_rtol, o->snes_stol > 0 ? o->snes_stol : 1e-14,
                             o->fixed_steps > 0 ? 100 : 30));
  /* a kept preconditioner: every Newton iteration has its exact J (O(n^2)) */
  int keep = c->schur && o->pc_keep_its > 0;
  if (o->lag_jacobian > 1 && !keep) PetscCall(SNESSetLagJacobian(snes, o->lag_jacobian));
  if (keep) PetscCall(SNESSetMaxLinearSolveFailures(snes, 3)); /* the next Jacobian refreshes the factors */
  SNESLineSearch ls;
  PetscCall(SNESGetLineSearch(snes, &ls));
  PetscCall(SNESLineSearchSetPreCheck(ls, precheck, c));
  PetscCall(SNESSetComputeInitialGuess(snes, initial_guess, c));
  KSP ksp;
  PetscCall(SNESGetKSP(snes, &ksp));
  if (c->mf)
    PetscCall(film_mf_ksp(&c->mfs, ksp));
  else if (c->schur)
    PetscCall(film_newton_ksp(&c->nt, ksp));
  else {
    PC pc;
    PetscCall(KSPSetType(ksp, KSPPREONLY));
    PetscCall(KSPGetPC(ksp, &pc));
    PetscCall(PCSetType(pc, PCLU));
  }
  poststep_ctx = c;
  PetscCall(TSSetPostStep(ts, poststep));
  if (c->mv) PetscCall(TSSetPreStep(ts, prestep));
  if (c->mv && o->scheme == FILMTS_BDF2) {
    PetscCall(TSSetTransientVariable(ts, tvar, c));
    PetscCall(TSSetPreStage(ts, prestage));
  }
  if ((c->mv && o->scheme == FILMTS_BDF2) || (c->schur && o->pc_keep_its > 0))
    PetscCall(TSSetPostStage(ts, poststage));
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
  int mf = fm->op && !fm->op->Gz;
  if (mf && (sc || (mv && o->mf_coarse))) {
    snprintf(err, len, "the matrix-free Newton-Krylov solve (an operator without a dense form) has no Schur "
                       "factors, nor on moving nodes a coarse level");
    return -1;
  }
  if (sc && (sc->n != n || !sc->K)) {
    snprintf(err, len, "the Schur factors are not those of this film (%zu nodes, film %zu)", sc->n, n);
    return -1;
  }
  int rc = -1;
  ts_ctx c = {.fm = fm, .schur = sc != NULL, .mf = mf, .mv = mv, .t_geo = NAN, .ph = ph, .o = o, .cb = cb, .ctx = ctx, .N = N,
              .stats = o->stats, .stats0 = o->stats ? *o->stats : (filmts_stats){0}};
  c.J = sc || mf ? NULL : malloc(N * N * sizeof *c.J);
  c.last = malloc(2 * n * sizeof *c.last);
  if (c.last) memcpy(c.last, x, 2 * n * sizeof *x);
  c.t_last = o->t0;
  c.prev = malloc(2 * n * sizeof *c.prev);
  TS ts = NULL;
  Vec X = NULL, atol = NULL;
  Mat J = NULL;
  if ((!sc && !mf && !c.J) || !c.last || !c.prev) {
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
  CHK(matrices_setup(&c, sc, &J));
  if (mv && geometry_at(&c, o->t0)) { /* the film may be at a failed trial time of the last run */
    snprintf(err, len, "%s", c.msg);
    goto done;
  }
  const char *why;
  if (mv && film_sweeps_start(&c.sw, c.fm, &why)) {
    snprintf(err, len, "%s", why);
    goto done;
  }
  c.t_tv = o->t0;
  CHK(solver_setup(&c, J, X, &ts, &atol));
  int resumed = 0;
  if (o->resume) {
    resumed = history_set(&c, ts, o->resume, x) == 0;
    if (!resumed)
      fprintf(stderr, "\nwetad: warning: the integrator's history at t = %.9g s does not fit this run (%s); "
                      "BDF2 restarts there, and the run differs from an uninterrupted one by the "
                      "integrator's error\n", o->t0,
              o->scheme != FILMTS_BDF2 ? "not BDF2" : "another state, size or PETSc");
  }
  if (o->hist && !(resumed && o->hist == o->resume)) o->hist->valid = 0; /* a new TS: no history yet */
  CHK(call_back(ts, &c, 0));
  if (resumed) history_resumed(&c, o->resume);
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
  if (c.mf) {
    if (o->stats)
      o->stats->krylov_its = c.stats0.krylov_its + c.mfs.ksp_its,
      o->stats->linear_solves = c.stats0.linear_solves + c.mfs.ksp_solves,
      o->stats->pc_factors = c.stats0.pc_factors + c.mfs.refactors;
    film_mf_destroy(&c.mfs); /* J and P are its */
    J = NULL;
  }
  if (J) MatDestroy(&J);
  if (c.schur) film_newton_destroy(&c.nt);
  film_snes_test_free(&c.st);
  free(c.J);
  free(c.last);
  free(c.prev);
  film_sweeps_free(&c.sw);
  return rc;
}
