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
#include "film/recorder.h"
#include "models/dewetting/dewet.h"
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
  int elastic;               /* elastic lens (0: rigid sphere, tests) */
  int schur;                 /* Schur-complement Newton solve */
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
} dewet_run_info;
int dewet_write_summary(const case_t *c, const run_paths *p, const dewet_params *pr, size_t n_out,
                        const dewet_summary *s, const dewet_run_info *ri);

#endif
