/* driver.c -- see driver.h. */
#include "film/driver.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>

#include "base/util.h"

typedef struct {
  const film_hooks *h;
  const film_drive_opts *o;
  double last_dt;        /* dt of the last recorded step */
  double last_ckpt;      /* wall clock of the last checkpoint */
  film_action act;       /* a stop or regrid asked for in this stretch (FILM_GO: none) */
  double after_fixed_dt; /* the step to go on with after a regrid's fixed steps (0: none) */
  int interrupted;       /* a stop signal arrived (util_stop_requested) */
  int regrid_first;      /* resumed where a regrid was due: the first state regrids */
  filmts_history *hist;  /* the integrator's history, which checkpoints keep (NULL: none) */
} drive_ctx;

/* For the tests of --resume: with WETAD_STOP_AT_REGRID=k in the
 * environment the process sends itself SIGTERM at the k-th state where the
 * model asks for a new grid, which is where a signal's timing decides
 * whether the resume is exact (tests/test_dewet.c interrupt). */
static void stop_at_regrid(void) {
  static int k = -1, seen;
  if (k < 0) {
    const char *e = getenv("WETAD_STOP_AT_REGRID");
    k = e ? atoi(e) : 0;
  }
  if (k > 0 && ++seen == k) raise(SIGTERM);
}

static int on_step(void *vctx, int step, double t, double dt, int its, const double *x, int *stop) {
  drive_ctx *d = vctx;
  film_action act = FILM_GO;
  /* step 0 of a stretch is recorded only as the run's very first state */
  if (step > 0 || isnan(d->last_dt)) d->last_dt = dt;
  int rc = d->h->step(d->h->ctx, step, t, dt, its, x, &act);
  if (step == 0 && d->regrid_first) d->regrid_first = 0, act = FILM_REGRID; /* as the stopped run would have */
  else if (act == FILM_REGRID) stop_at_regrid();
  /* a checkpoint at a state where the model asked for a new grid keeps
   * that: the resume regrids first, as the run would have without the stop
   * (measured on tests/dewet_tcs43.case stopped at t = 5.89758 s, where a
   * window regrid was due: 1910 steps instead of 1924 without it) */
  if (d->hist) d->hist->regrid_due = act == FILM_REGRID, d->hist->after_fixed_dt = d->after_fixed_dt;
  /* a stop or regrid asked for holds for the rest of the stretch: the step 0
   * of an integrator restarted after a failure must not clear it */
  if (rc == 0 && util_stop_requested()) d->interrupted = 1, act = FILM_STOP; /* checkpoint, then stop */
  if (act != FILM_GO) d->act = act;
  *stop = act != FILM_GO;
  if (d->h->checkpoint && (d->interrupted || util_now() - d->last_ckpt > d->o->checkpoint_s)) {
    d->last_ckpt = util_now();
    if (d->h->checkpoint(d->h->ctx)) rc = -1;
  }
  return rc;
}

/* one stretch on one grid: the integrator, restarted after failures */
static int stretch(const film_phys *ph, filmts_opts *o, drive_ctx *d, film_mesh *fm, const filmts_factors *sc,
                   const filmts_motion *mv, double *x, film_drive_result *res, char *ferr, size_t len) {
  int frun = 0;
  for (int tries = 0;;) {
    frun = o->t_end > o->t0 ? filmts_run_moving(fm, sc, mv, ph, o, x, &res->t, on_step, d, ferr, len) : 0;
    o->resume = NULL; /* a resumed history serves the first run only */
    if (!frun && o->fixed_steps > 0 && d->act == FILM_GO && res->t < o->t_end) {
      o->fixed_steps = 0; /* through the hard part: adaptive again */
      o->t0 = res->t;
      o->dt0 = d->after_fixed_dt > 0 ? d->after_fixed_dt : d->last_dt; /* after a regrid's fixed steps: the step before them */
      d->after_fixed_dt = 0;
      continue;
    }
    o->fixed_steps = 0;
    if (!frun || tries++ == d->o->max_restarts || isnan(d->last_dt)) break;
    fprintf(stderr, "%swetad: %s; restarting the time integrator at t = %.6g s with %d fixed steps\n",
            d->o->tty ? "\n" : "", ferr, res->t, d->o->fixed_steps);
    o->t0 = res->t;
    o->dt0 = fmax(0.1 * d->last_dt, o->dt_min * 10);
    o->fixed_steps = d->o->fixed_steps;
    res->restarts++;
  }
  return frun;
}

int film_drive(const film_phys *ph, filmts_opts *o, const film_drive_opts *dopt, const film_hooks *h,
               film_drive_result *res, char *err, size_t len) {
  const filmts_history *rh = o->resume;
  drive_ctx d = {.h = h, .o = dopt, .last_dt = dopt->last_dt, .last_ckpt = util_now(), .hist = o->hist,
                 .regrid_first = rh && rh->regrid_due, .after_fixed_dt = rh ? rh->after_fixed_dt : 0};
  res->t = o->t0;
  res->failed = 0;
  while (1) {
    film_mesh *fm = NULL;
    const filmts_factors *sc = NULL;
    const filmts_motion *mv = NULL;
    double *x = NULL;
    if (h->grid(h->ctx, res->t, &fm, &sc, &mv, &x, err, len)) return -1;
    d.act = FILM_GO;
    res->failed = stretch(ph, o, &d, fm, sc, mv, x, res, err, len) != 0;
    res->interrupted = d.interrupted;
    if (res->failed || d.interrupted || d.act != FILM_REGRID) break;
    if (h->regrid(h->ctx, res->t, x, err, len)) return -1;
    o->t0 = res->t;
    o->dt0 = d.last_dt;
    if (dopt->regrid_fixed_steps > 0) {
      o->fixed_steps = dopt->regrid_fixed_steps, o->dt0 = fmax(dopt->regrid_dt_factor * d.last_dt, 10 * o->dt_min);
      d.after_fixed_dt = d.last_dt;
    }
    res->regrids++;
  }
  return 0;
}

void film_drive_interrupted(const film_drive_result *res, const char *case_path, const char *dir, char *err,
                            size_t len) {
  snprintf(err, len, "%s: stopped by signal %d at t = %.6g s; everything up to there is in %s/run.h5, continue "
           "with `wetad run %s --resume`", case_path, util_stop_requested(), res->t, dir, case_path);
}

void film_drive_failed(const film_drive_result *res, const char *ferr, const char *case_path, const char *dir,
                       char *err, size_t len) {
  snprintf(err, len, "%s: %s; everything up to t = %.6g s is in %s/run.h5, continue with `wetad run %s --resume`",
           case_path, ferr, res->t, dir, case_path);
}
