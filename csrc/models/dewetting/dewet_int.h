/* dewet_int.h -- the inside of model dewetting_axi, shared by its files:
 * the parameters read once from the case (params.c), the events of a run
 * (t_d, r_cs, t_cs), the run's state (dewet.c), the extraction and the
 * summary (extract.c).  Not for other models. */
#ifndef WETAD_DEWET_INT_H
#define WETAD_DEWET_INT_H

#include <stddef.h>

#include <hdf5.h>

#include "base/case.h"
#include "base/paths.h"
#include "film/film.h"
#include "film/filmts.h"
#include "film/driver.h"
#include "film/recorder.h"
#include "models/dewetting/dewet.h"
#include "models/dewetting/comove.h"
#include "models/dewetting/grid.h"
#include "solid/elastic.h"
#include "solid/filmop.h"

/* the series columns of run.h5 */
enum { S_T, S_DT, S_ITS, S_H0, S_HMIN, S_RCL, S_F, S_PMAX, S_NCOL };
/* the fields on the output radii */
enum { F_H, F_P, F_USUB, F_NFIELD };

/* every number of a dewetting case, SI, read once (params.c) */
typedef struct {
  double R, Y, nu, Estar;    /* lens radius [m], Young's modulus [Pa], Poisson [-], E* of the lens [Pa] */
  double w_d, dh, r_d;       /* defect of Eq. 2.13: width, height, position [m] */
  double r_def;              /* the defect zone r <= r_d + w_d where the dry spot nucleates [m] */
  double R_out;              /* film edge asked for [m] (the run puts it on an FE node) */
  double l_cz;               /* the contact line's cohesive zone (pi/8) E* |S| / Pi_max^2 [m] */
  int elastic;               /* elastic lens (0: rigid sphere, tests) */
  int halfspace;             /* the lens as the half-space alone: no FE correction, no tangential part */
  int couette;               /* the tangential drag ([film] couette) */
  int schur;                 /* Schur-complement Newton solve */
  int comoving;              /* [film] motion = comoving */
  double comove_strain;      /* its rebuild strain */
  int sub;                   /* elastic substrate layer */
  double Y_sub, nu_sub, H_sub; /* its material [Pa, -] and thickness [m] */
  double r0;                 /* radius at which v_cl is reported [m] */
  int stop_rcs, stop_td;     /* end at t_cs, at t_d */
  double r_stop;             /* end when r_cl >= r_stop [m] (0: never) */
  double prof_dt;            /* full-resolution profiles every prof_dt [s] (0: none) */
  double checkpoint_s;       /* wall time between checkpoints [s] */
  int getdp_checks;          /* getdp re-solves at this many output times */
  double join;               /* roughness: a dry run starting within this of the line joins it [m] */
  film_phys ph;              /* the film's physics */
  filmts_opts o;             /* the time stepper */
  dewet_grid_opts grid;      /* the grid policy (R_out set by the run) */
  elastic_setup lens, substrate; /* the solids' values (substrate when sub) */
} dewet_params;

int dewet_params_read(const case_t *c, dewet_params *pr, char *err, size_t len);

void dewet_params_free(dewet_params *pr);

/* the events of a run: NAN until found */
typedef struct {
  double t_d;   /* dewetting onset: the dry spot appears [s] */
  double r_cs;  /* the contact spot radius at t_d (rim of the dimple) [m] */
  double t_cs;  /* the contact line reaches r_cs [s] */
} dewet_events;

/* Update ev with step i of the recorder (t and r_cl of its row; h before
 * it, on the output radii, gives r_cs): the one event detection, for the
 * steps as they come and for a resumed run.  Returns 1 when t_cs was found
 * at this step, else 0. */
int dewet_events_step(dewet_events *ev, const recorder *rec, size_t i, double w_d);
/* radius of the minimum film thickness outside rmin (the rim of the dimple,
 * the contact spot radius), refined by a parabola */
double dewet_rim_radius(const double *h, const double *r, size_t n, double rmin);

/* the state of a run (dewet.c; the moving nodes: moving.c) */
typedef struct {
  const case_t *c;
  const run_paths *p;
  const dewet_params *pr;
  recorder rec;         /* series, fields h, P (u_substrate) on the output radii, frames, state */
  dewet_gridpol gp;     /* the film grid policy and its current windows */
  dewet_events ev;
  film_mesh fm;         /* the film on its current grid */
  filmts_factors sc;    /* the Schur solve's factors for it ([solver] linear = schur) */
  double *g;            /* current film grid radii [m] */
  size_t ng;
  double *x;            /* current state (2 ng) */
  double *q;            /* scratch: the load on the grid [Pa] */
  double *h;            /* scratch: the film thickness of the last recorded step on the grid [m] */
  const filmop *fop;    /* operator builder of the lens */
  const filmop *fsub;   /* of the elastic substrate (NULL: rigid) */
  double *Gsub;         /* the substrate's ng x ng G_z on the current grid (u_sub output) */
  double *prev_g, *prev_x; /* the state the next grid starts from (NULL: the initial film) */
  size_t prev_ng;
  int resume_grid;      /* the first grid is the stored one (resume) */
  int resume_windows;   /* ... with the stored grid policy's windows (resume_gp) */
  dewet_gridpol resume_gp;
  int regrids0, restarts0; /* regrids and restarts before a resume */
  double vol_jump;      /* largest relative volume change at a regrid */
  int islands, islands_max; /* wet islands left behind the line: now, most at once (entrapment) */
  double prof_next;     /* next full-resolution profile [s] */
  const film_drive_result *drive; /* restarts and regrids so far */
  int tty, steps;
  double last_print;
  /* [film] motion = comoving (moving.c) */
  dewet_comove cm;      /* this stretch's node motion (cm.on = 0: fixed nodes) */
  comove_lines lines;   /* the contact lines from step to step (motion = comoving) */
  int cm_win[COMOVE_MAXLINES]; /* the fine window (gp.fine) of each pattern of cm */
  filmts_motion motion; /* its hooks for the solver */
  double *abar;         /* the reference areas of the stretch */
  double *rf, *Uf, t_acc; /* the last accepted state's face radii and tangential displacement */
  double *xg;           /* the state as h / h*, p on the current positions (moving nodes) */
  /* the volume balance of each stretch (backward Euler runs): V(start) -
   * V(now) - the outflow since, over V(start); its largest magnitude */
  film_balance bal; /* the volume balance (backward Euler) */
  int moving_steps;     /* accepted steps on moving nodes */
  int cm_resume;        /* --resume: cm, lines and abar are the stored stretch's (dewet_moving_read) */
  const double *resume_x; /* --resume on moving nodes: the solver's unknowns (the integrator's history) */
} dewet;

/* the co-moving state (the tracked lines; on a moving stretch its node
 * paths and reference areas) as /comove of run.h5, and read back for
 * --resume (then dewet_moving_start continues that stretch).  0 or -1. */
int dewet_moving_write(const dewet *d, hid_t file);
int dewet_moving_read(dewet *d, hid_t file);

/* the operators, gap shape and topography on the grid d->g: d->fm (dewet.c) */
int dewet_build_film(dewet *d, int factors, char *err, size_t len);
/* The co-moving contact lines (moving.c).  At a new stretch (d->fm and d->x
 * on the grid d->g at t): with [film] motion = comoving, the nodes round
 * every line that has a window of its own and room to move move with it;
 * *mv the motion (NULL: fixed nodes). */
int dewet_moving_start(dewet *d, double t, const filmts_motion **mv, char *err, size_t len);
/* after a recorded step (d->h on d->g at t): the lines' tracker */
void dewet_lines_update(dewet *d, double t);
/* on moving nodes after dewet_lines_update: a rebuild is due (comove.h, and
 * the fixed-node rule with the moving windows where they are now) */
int dewet_moving_regrid_due(dewet *d, double t);
/* after an accepted step on moving nodes: the faces' displacement */
void dewet_moving_accept(dewet *d, double t, const double *x);
/* at a regrid on co-moving nodes: the line's fine window keeps the moving
 * nodes' lattice offset, so that the new grid interpolates nothing there */
void dewet_moving_lattice(dewet *d);
/* x as h / h*, p on the current positions (x itself on fixed nodes) */
const double *dewet_state_phys(dewet *d, const double *x);
void dewet_moving_free(dewet *d);
/* The volume balance after an accepted state x at t (step 0: a stretch
 * starts): with backward Euler the film's volume changes by exactly the
 * outflow the residual carries, sum dt Q(x_n, (x_n - x_n-1)/dt), moving
 * nodes or not (the rebuilds between stretches interpolate and are
 * accounted for apart: regrid_volume_change_max).  0, or -1 on out of memory. */
int dewet_balance_step(dewet *d, int step, double t, const double *x);

/* the extracted numbers (extract.c) */
typedef struct {
  double t_d, t_cs, r_cs, h_exp, h_exp_r2, rcl_exp, rcl_exp_r2, p_ratio, v_cl, h_crit;
  double eq21_A;            /* r_cl = A (t - t_d)^(3/4) */
  double eq22_kappa, eq22_tau, eq22_rms;
  double F_end, h_axis_end;
  double rms_dev22;         /* RMS of r_cl/r_cs - Eq. 2.2 (kappa of Eq. 2.3), 0.1 < r_cl/r_cs < 0.9 */
  double kappa23;           /* that kappa */
  double v_avg;             /* roughness: 2 lambda / time from r_start + lambda to r_start + 3 lambda */
  size_t steps;
} dewet_summary;

void dewet_extract(const dewet_params *pr, const recorder *rec, const dewet_events *ev, dewet_summary *s);
/* The group /eq2_2 of run.h5: Eq. 2.2 evaluated on x = r_cl/r_cs in [0, 1]
 * (EQ22_POINTS points) for the run's own kappa of Eq. 2.3,
 * (t - t_d)/(t_cs - t_d) = I(x)/I(1), and for the fitted kappa, tau,
 * t = t_d + tau I(x) [s]: the curves the plots draw, so that no script
 * re-implements the integral.  Nothing when t_cs was not reached.  0 or -1. */
#define EQ22_POINTS 201
int dewet_write_eq2_2(hid_t file, const dewet_summary *s);

/* what summary.json records besides the extracted numbers */
typedef struct {
  const char *status;
  double wall, t_mesh, t_op, t_film, t_post, mismatch;
  int islands, islands_max;
  double balance;           /* dewet_balance_step's largest imbalance (NAN: not backward Euler) */
  int moving_steps, regrids;
} dewet_run_info;
int dewet_write_summary(const case_t *c, const run_paths *p, const dewet_params *pr, size_t n_out,
                        const dewet_summary *s, const dewet_run_info *ri);

#endif
