/* driver.h -- the run loop of a film model around filmts_run: stretches of
 * time integration on one film grid, a rebuilt grid when the model asks
 * for one (its contact lines neared the edge of their fine windows),
 * restarts of the integrator after a failure at dt_min, and checkpoints
 * every so many seconds of wall time.  The model supplies the grid, the
 * recording and the stop rules through hooks; the loop is the same for the
 * axisymmetric and the 3-D film.
 *
 * Restarts (measured on model A): where the rim of a (4, 3) contact
 * ruptures (h 18 -> 5 nm in ~3 ms) BDF2's error estimate stayed at ~3
 * tolerances from dt = 1e-3 s down to 1e-10 s (Newton converging in 4-5
 * iterations at every dt) and the run stopped; fixed steps of 1e-4 s went
 * through with 3 Newton iterations each.  So a TS that fails even at dt_min
 * is restarted from its last accepted state with `fixed_steps` steps of a
 * tenth of the last accepted dt and no error control, then adaptive again;
 * a run that still cannot go on after `max_restarts` restarts stops.
 *
 * SIGTERM or SIGINT (base/util.h util_stop_requested, e.g. a cluster's
 * preemption or Ctrl-C) stops the run at the next accepted step, after a
 * checkpoint: res->interrupted, and the model keeps run.h5 for --resume. */
#ifndef WETAD_DRIVER_H
#define WETAD_DRIVER_H

#include <stddef.h>

#include "film/film.h"
#include "film/filmts.h"

typedef enum { FILM_GO = 0, FILM_STOP = 1, FILM_REGRID = 2 } film_action;

typedef struct {
  void *ctx;
  /* the film for the next stretch, consistent at t: *fm, the solver's
   * factors *sc for it (filmts_schur; NULL: the 2n x 2n solve), the motion
   * of its nodes *mv (NULL: fixed) and *x (2 n) stay the model's (it frees
   * them); called first at the start */
  int (*grid)(void *ctx, double t, film_mesh **fm, const filmts_factors **sc, const filmts_motion **mv,
              double **x, char *err, size_t len);
  /* an accepted step (step 0: the stretch's first state, already recorded
   * unless it is the run's very first); set *act */
  int (*step)(void *ctx, int step, double t, double dt, int its, const double *x, film_action *act);
  /* the grid is about to be rebuilt from this last accepted state */
  int (*regrid)(void *ctx, double t, const double *x, char *err, size_t len);
  /* write a checkpoint (NULL: none) */
  int (*checkpoint)(void *ctx);
} film_hooks;

typedef struct {
  double checkpoint_s;   /* wall time between checkpoints [s] */
  int max_restarts;      /* integrator restarts before the run stops */
  int fixed_steps;       /* steps without error control after a restart */
  double last_dt;        /* last accepted step before this run [s] (resume), NAN: a fresh start */
  int tty;               /* progress lines go to a terminal (messages start on a new line) */
  /* > 0: after a regrid, this many steps of regrid_dt_factor times the
   * last dt without error control, then adaptive again at the last dt.
   * A state moved onto a new mesh by a conservative transfer (which smears
   * a front by a cell) is not consistent with its algebraic (elastic)
   * rows: BDF2's error estimate then rejects every step down to dt_min,
   * and a tiny step fails too (h pinned by the mass rows, the whole
   * mismatch lands on P through the first-kind elastic rows); a few steps
   * at a tenth of dt relax it (measured on the 3-D line band); 0: none */
  int regrid_fixed_steps;
  double regrid_dt_factor;
} film_drive_opts;

typedef struct {
  double t;              /* time of the last accepted state [s] */
  int failed;            /* the integrator could not go on (reason in the err of film_drive) */
  int interrupted;       /* stopped by a signal (util_stop_requested) after a checkpoint: resumable */
  int restarts, regrids;
} film_drive_result;

/* Run from o->t0 (consistent state from the grid hook) to o->t_end or a
 * stop.  Returns 0 when the loop ended (res->failed says whether the
 * integrator gave up, with the reason in err), -1 when a hook failed
 * (reason in err). */
int film_drive(const film_phys *ph, filmts_opts *o, const film_drive_opts *dopt, const film_hooks *h,
               film_drive_result *res, char *err, size_t len);

/* The message of a run a signal stopped (res->interrupted): the signal, the
 * time, where the checkpoint is (dir/run.h5) and how to go on. */
void film_drive_interrupted(const film_drive_result *res, const char *case_path, const char *dir, char *err,
                            size_t len);
/* The message of a run whose integrator gave up (res->failed, the reason
 * ferr of film_drive): the reason, the time, where everything so far is
 * (dir/run.h5) and how to go on. */
void film_drive_failed(const film_drive_result *res, const char *ferr, const char *case_path, const char *dir,
                       char *err, size_t len);

#endif
