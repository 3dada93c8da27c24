/* recorder.h -- what a film run keeps: a time series (named columns, one
 * row per accepted step), fields on fixed output nodes (one row of each per
 * step), frames at full resolution (profiles for run.h5, snapshots for
 * cross-checks: a time, a grid and k arrays on it), and the full state of
 * the last step for --resume.  Written to run.h5 atomically (base/h5out.h);
 * read back for --resume.
 *
 * run.h5 layout: /r (output nodes), /series/<column>, /<field> (steps x
 * nodes), /profiles/NNNNN/{r, <array>...} with attribute t, the same for
 * /snapshots (arrays a0, a1, ... unless named), /state/{r, x},
 * /state/integrator/x (3 x 2 ng) with the history's numbers as attributes;
 * the model adds its own attributes (provenance, status, ...) through the
 * `attrs` hook of rec_write.  Model-independent: the 3-D film engine writes
 * the same layout with its own columns and fields.
 */
#ifndef WETAD_RECORDER_H
#define WETAD_RECORDER_H

#include <hdf5.h>
#include <stddef.h>

#include "base/num.h"
#include "film/filmts.h"

#define REC_MAXF 5 /* fields per step, arrays per frame */

/* this run's start, its film solve's start and end (util_now; 0: not
 * yet), and the wall and film wall of the runs before a --resume */
typedef struct {
  double start, film_start, film_end, before, film_before;
} rec_clock;

/* frames: t, n, then k arrays of n (the first is the grid) */
typedef struct {
  int k;                       /* arrays per frame, the grid included */
  const char *names[REC_MAXF]; /* their dataset names (profiles) */
  dvec v;
  size_t count;
} rec_frames;

typedef struct {
  size_t ncol;               /* series columns */
  const char *const *cols;   /* their names */
  dvec series;               /* ncol per accepted step */
  size_t nout;               /* output nodes */
  double *r_out;             /* their coordinates (owned) */
  size_t nfield;             /* fields recorded on them */
  const char *fields[REC_MAXF];
  dvec field[REC_MAXF];      /* nout per step each */
  rec_frames prof;           /* profiles (written to run.h5) */
  rec_frames snap;           /* snapshots (kept in memory) */
  size_t ng;                 /* full state of the last step: grid */
  double *g;                 /* ng coordinates */
  double *x;                 /* 2 ng unknowns */
  filmts_history hist;       /* the integrator's history at that step (filmts.h; written when valid) */
  rec_clock clock;           /* the wall clock over the run and its resumes */
} recorder;

/* The wall time of a run summed over its --resumes: rec_write stores it as
 * run.h5's attributes wall_s and wall_film_s, rec_read takes them back
 * (0 from a run.h5 without them).  The model sets start (util_now at its
 * own start, after rec_init) and brackets its film solve by
 * rec_film_begin / rec_film_end. */
double rec_wall(const recorder *r);      /* the runs before + this one so far [s] */
double rec_wall_film(const recorder *r); /* the same for the film solves [s] */
void rec_film_begin(recorder *r);
void rec_film_end(recorder *r);

/* cols and field names are borrowed (static strings); r_out is copied. */
int rec_init(recorder *r, size_t ncol, const char *const *cols, size_t nout, const double *r_out,
             size_t nfield, const char *const *fields);
void rec_free(recorder *r);
size_t rec_steps(const recorder *r);                       /* rows of the series */
const double *rec_row(const recorder *r, size_t i);        /* row i (ncol values) */
double rec_last(const recorder *r, size_t col);            /* last row's column (NAN if none) */
/* the field row of step i */
const double *rec_field(const recorder *r, size_t f, size_t i);
/* append a step: the row (ncol) and one array of nout per field (every
 * field is recorded at every step) */
int rec_push(recorder *r, const double *row, const double *const *fields);
/* the full state of the last step (copied) */
int rec_set_state(recorder *r, const double *g, size_t ng, const double *x);
/* a frame: time t, grid g (n), then f->k - 1 arrays of n; 0 or -1 */
int rec_frame(rec_frames *f, double t, const double *g, size_t n, const double *const *arrays);
/* frame i: its time, size and arrays (the grid first); frames are walked in order */
typedef struct {
  double t;
  size_t n;
  const double *a[REC_MAXF];
} rec_frame_view;
void rec_frames_get(const rec_frames *f, size_t i, rec_frame_view *out);

/* Write path atomically; attrs(file, ctx) adds the model's attributes
 * (may be NULL).  0 or -1. */
int rec_write(const recorder *r, const char *path, int (*attrs)(hid_t file, void *ctx), void *ctx);
/* Read back the series, the fields, the profiles and snapshots (their k and
 * names set as when written) and the last state with the integrator's
 * history of a run.h5 written by rec_write on the same output nodes (to
 * r_tol); -1 with err. */
int rec_read(recorder *r, const char *path, double r_tol, char *err, size_t len);

/* After rec_read, a resume from the last step (o->t0 its time): the
 * integrator goes on from the stored history (o->resume, dt0, fixed_steps;
 * returns 1), or, without one that fits, restarts there (returns 0).
 * o->hist is set to the recorder's history, kept current from then on. */
int rec_resume_opts(recorder *r, filmts_opts *o);

/* A fixed-node film run's resume from path: rec_read (output nodes to
 * tol), the stored state's grid against g (n coordinates, to tol: the same
 * case's mesh), x (2 n) from it, and from its last step (series columns
 * ct, cdt) o->t0, o->dt0 (at least 10 dt_min) and *last_dt.  0, or -1 with
 * err. */
int rec_resume_fixed(recorder *r, const char *path, const double *g, size_t n, double tol, size_t ct, size_t cdt,
                     double *x, filmts_opts *o, double *last_dt, char *err, size_t len);

/* /mesh of a 3-D film's run.h5: xy (n x 2) and tri (nt x 3 unsigned 64-bit
 * integers, XDMF's topology); the open group (the caller may add
 * attributes, and closes it), or -1 */
hid_t rec_write_mesh(hid_t file, size_t n, const double *xy, size_t nt, const size_t *tri);
/* The matrix-free solver's counts so far, the integrator's restarts and the
 * next profile time as attributes of run.h5's root, for --resume to go on
 * counting (krylov_its, linear_solves, pc_factorizations,
 * integrator_restarts, profile_next_s).  rec_read_counters: 0 when all
 * five are there (an older run.h5 lacks them: the caller counts from the
 * resume), -1 otherwise. */
int rec_write_counters(hid_t file, const filmts_stats *fs, int restarts, double profile_next);
int rec_read_counters(hid_t file, filmts_stats *fs, int *restarts, double *profile_next);

#endif
