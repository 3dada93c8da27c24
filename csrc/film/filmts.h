/* filmts.h -- implicit adaptive time integration of a film (film.h) with
 * PETSc TS (BDF2 or backward Euler, TSAdapt step control), SNES Newton with
 * a backtracking line search, and dense LU (LAPACK through PETSc) for the
 * coupled film + elasticity Jacobian, directly (2n x 2n) or through its
 * Schur complement on the film rows (n x n, filmts_schur).  A Newton failure or an h <= 0 trial
 * state makes TS retry the step with a smaller dt. */
#ifndef WETAD_FILMTS_H
#define WETAD_FILMTS_H

#include <stddef.h>

#include "film/film.h"

typedef enum { FILMTS_BDF2 = 0, FILMTS_BEULER = 1 } filmts_scheme;

/* the matrix-free solve's Krylov iterations, linear solves and
 * preconditioner factorizations */
typedef struct {
  long krylov_its, linear_solves, pc_factors;
} filmts_stats;

/* Krylov iterations per linear solve (0 before the first) */
static inline double filmts_gmres_per_solve(const filmts_stats *s) {
  return (double)s->krylov_its / (double)(s->linear_solves ? s->linear_solves : 1);
}

/* The integrator's own state after an accepted step, kept with a
 * checkpoint so that a resumed run continues as the uninterrupted one would
 * have, step for step (the same steps, the same Newton iterates): BDF2's two
 * history states and their times (TSBDF's, which after a restart include
 * its half step, not only accepted states), the step the adaptor chose
 * next, the TS's step count (which ends a stretch of fixed steps) and the
 * predictor's count.  Without it a resumed BDF2 starts afresh (a backward
 * Euler half step), and the resumed run differs from the uninterrupted one
 * by the integrator's global error (measured 3e-4 to 8e-3 relative in t_d
 * on tests/dewet_l1.case).  For BDF2; on moving nodes with the transient
 * variables of the history and the run's reference areas (the nodes' paths
 * are the model's to keep). */
typedef struct {
  int valid;              /* holds the state of the run's last accepted step */
  size_t N;               /* unknowns */
  long steps;             /* steps of this TS since it started */
  int k, nh;              /* TSBDF's order in use and its history count */
  int nacc;               /* accepted states of this TS, its first included (the predictor uses two) */
  int fixed_steps;        /* the TS's fixed-step count (filmts_opts.fixed_steps; 0 adaptive) */
  double t[3];            /* times of x: the accepted state, then TSBDF's two history states */
  double dt_next;         /* the step the adaptor chose next [s] */
  /* the run loop's part (film/driver.h): the model asked for a new grid at
   * this state (a stop signal came first: the resume regrids before it
   * steps), and the step to go on with after a regrid's fixed steps (0: none) */
  int regrid_due;
  double after_fixed_dt;
  double *x;              /* 3 N: those states (owned by whoever keeps the history) */
  /* moving nodes: the transient variables C = (x, A - A0) of the two history
   * states and the run's A0 (its faces' enclosed areas at its start) */
  size_t ne;              /* faces (0: fixed nodes) */
  double *tv;             /* 2 N */
  double *A0;             /* ne */
} filmts_history;

/* free the history's states (the struct is left invalid) */
void filmts_history_free(filmts_history *h);

/* the matrix-free solve's near-field LU: AUTO = SuperLU where the film has
 * P = 0 rows, MUMPS elsewhere (mfnk.h) */
typedef enum { FILMTS_LU_AUTO, FILMTS_LU_MUMPS, FILMTS_LU_SUPERLU } filmts_near_lu;

typedef struct {
  double t0, t_end;       /* time span [s] */
  double dt0;             /* first step [s] */
  double dt_min, dt_max;  /* step limits [s] */
  double rtol;            /* relative local error tolerance on h [-] */
  double atol_h;          /* absolute local error tolerance on h [m] */
  double snes_rtol;       /* Newton relative residual decrease [-] */
  double snes_atol;       /* Newton absolute residual [-] */
  double snes_stol;       /* Newton converged when the update is below this fraction of the state (0: 1e-14) */
  int max_steps;          /* 0 = unlimited */
  int fixed_steps;        /* > 0: this many steps of the fixed size dt0 (no error control), then return */
  double newton_keep;     /* a Newton step keeps at least this fraction of every h (0 = off) */
  int lag_jacobian;       /* rebuild the Jacobian every k-th Newton iteration (1 = Newton) */
  int pc_keep_its;        /* Schur solve: 0 = the exact Newton step (the factors refreshed at every
                           * Jacobian); k > 0 = GMRES with the exact J, the factors kept across
                           * iterations and steps until a solve takes more than k iterations
                           * (film/newton.h); matrix-free: the near-field LU kept the same way
                           * (and refactored when the step's shift changes by 2x; film/mfnk.h) */
  double krylov_rtol;     /* that GMRES's relative residual decrease (0: 1e-4; matrix-free: 1e-6) */
  filmts_scheme scheme;
  filmts_stats *stats;    /* the matrix-free linear solves are added to it, at every accepted step (may be NULL) */
  int mf_coarse;          /* matrix-free solve: add the coarse level to the near-field preconditioner (mfnk.h) */
  filmts_near_lu near_lu; /* matrix-free solve: the near-field LU (mfnk.h) */
  double newton_inc;      /* matrix-free solve: Newton's increment test, a fraction of atol_h (0 = off; newton.h) */
  filmts_history *hist;   /* NULL, or kept current at every accepted step (invalid at a TS's first state) */
  const filmts_history *resume; /* NULL, or the history this run continues from (valid, BDF2, fixed nodes,
                                 * x and t0 its accepted state): the TS goes on as the one that wrote it;
                                 * a history that does not fit gives a restart, with a warning */
} filmts_opts;

/* Called after every accepted step (and once at t0 with step 0).  Set *stop
 * to end the run early.  Return nonzero to abort with an error. */
typedef int (*filmts_cb)(void *ctx, int step, double t, double dt, int newton_its,
                         const double *x, int *stop);

/* The solver's factors for the Schur-complement Newton solve (film.h): K =
 * Gz^-1 (n x n) and Gv K (ne x n, NULL without a tangential part), built
 * once per grid by filmts_schur and owned by whoever keeps the grid. */
typedef struct {
  size_t n, ne;
  double *K, *GvK;
} filmts_factors;

/* Integrate from x (2 n, consistent at opts->t0) to t_end or a stop.  With
 * sc (filmts_schur of this fm) each Newton system is solved with one n x n
 * LU instead of a 2n x 2n one; the unknowns and the residual stay the full
 * (g, p) form.  Both solves need the operator's dense forms; an operator
 * without them (the 3-D film's H-matrix) gets the matrix-free
 * Newton-Krylov solve (film/mfnk.h: J v through the operator, GMRES, the
 * LU of the sparse part and the operator's near field as preconditioner;
 * sc NULL; on moving nodes without the coarse level, P's pattern taken
 * afresh from the operator the geometry callback rebuilt).  x and *t hold
 * the last accepted state on return, also after a failure (0 ok, -1 failure
 * with the reason in err). */
int filmts_run(const film_mesh *fm, const filmts_factors *sc, const film_phys *ph, const filmts_opts *opts,
               double *x, double *t, filmts_cb cb, void *ctx, char *err, size_t len);

/* Moving nodes (film.h, film_ale): the caller moves the film's nodes along
 * paths it chooses step by step.  prestep runs before every step of size dt
 * from the last accepted state (t, x) and fixes the nodes' paths over the
 * step (a retry with a smaller dt keeps them);
 * geometry(t) makes *fm (graph, topography, operator, reference areas,
 * u_prev) those of the nodes at time t within the step (the Schur factors
 * of moving nodes are the solver's own, built from fm when it needs them) (the solver calls it whenever the residual's time
 * changes, and keeps no copy of the previous geometry).  The node count
 * stays fixed.  The faces' sweep rates are the solver's, not fm's: the time
 * integrator's own derivative of the area each face encloses
 * (film_face_enclosed), so that a film of uniform thickness stays uniform
 * on moving nodes to round-off (the discrete geometric conservation law;
 * an exact rate r_f dr_f/dt would break it as soon as the node speed
 * changes between BDF2 steps, and pumped liquid into the dry film). */
typedef struct {
  void *ctx;
  int (*prestep)(void *ctx, double t, double dt, const double *x);
  int (*geometry)(void *ctx, double t, const film_mesh **fm);
} filmts_motion;

/* filmts_run on moving nodes (mv NULL: filmts_run).  fm is the film at
 * opts->t0; sc only selects the Schur solve (non-NULL) on moving nodes. */
int filmts_run_moving(const film_mesh *fm, const filmts_factors *sc, const filmts_motion *mv,
                      const film_phys *ph, const filmts_opts *opts, double *x, double *t, filmts_cb cb,
                      void *ctx, char *err, size_t len);

/* The Schur factors of fm's dense operator by PETSc's dense LU (into sc,
 * freed first).  0, or -1 with the reason in err. */
int filmts_schur(const film_mesh *fm, filmts_factors *sc, char *err, size_t len);
void filmts_factors_free(filmts_factors *sc);

/* PETSc lifetime (idempotent; finalised at exit); OpenBLAS's threads set
 * to util_blas_threads(util_threads()). */
int filmts_init(void);
/* OpenBLAS's threads (when it is the BLAS behind PETSc; otherwise nothing) */
void filmts_blas_threads(int n);

#endif
