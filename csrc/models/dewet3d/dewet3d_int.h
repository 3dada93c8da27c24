/* dewet3d_int.h -- model dewetting_3d's state, shared by dewet3d.c (the
 * run) and band3d.c (the line-following mesh); private to the model. */
#ifndef WETAD_DEWET3D_INT_H
#define WETAD_DEWET3D_INT_H

#include <hdf5.h>
#include <stddef.h>

#include "base/case.h"
#include "base/paths.h"
#include "film/band.h"
#include "film/contour.h"
#include "film/driver.h"
#include "film/film.h"
#include "film/filmts.h"
#include "film/recorder.h"
#include "solid/elastic.h"
#include "solid/filmop.h"
#include "solid/hmat.h"
#include "tools/mesh.h"

#define HCL 1.5       /* the contact line is where h = 1.5 h* (thesis 2.5.1) */
#define BAND_RAYS 181 /* rays from the apex that read the line a band follows */
#define CM_BLEND_CORES 4 /* a co-moving band's layers beyond its core: at least this many core half-widths */
#define SPOT_STEPS 5    /* a dry spot counts once it has lasted this many accepted steps (dewet3d.c spots_max) */
#define RAY_HIST 32    /* accepted states whose line the co-moving band's speeds are read from */
#define BAND_NUC_L 6    /* with the band: lc_line's default in units of the cohesive zone l */
#define BAND_NUC_MAX 13 /* ... and the coarsest measured to hand the line over (12.5 l; dewet3d.c) */

typedef struct {
  double R, Y, nu, Estar, dh, w_d, r_d, l_cz, r_stop, prof_dt, checkpoint_s;
  int halfspace, stop_td, couette;
  int spots_stop;       /* stop = spots: the run ends at this many dry spots besides the defect's (0: not) */
  double phi0;          /* [rad] */
  double psi1;          /* the rays about the dry spot's centre, the defect (r_d, 0), span [0, psi1]:
                         * phi0 about the apex, pi off the axis */
  mesh_sector ms;
  film_phys ph;
  filmts_opts o;
  char reference[1024]; /* model A's results directory, or "" */
  elastic_setup lens;
  int line_band;        /* the mesh follows the line ([film_mesh] line_band) */
  int band_fv;          /* ... and its remeshes move the film by the second-order transfer (band_transfer) */
  int band_comove;      /* ... and its nodes move with the line between remeshes (band_comove; comove3d.c) */
  int band_curve;       /* ... and its bands are built round the defect's spot's line as a curve
                         * (band_line = curve: film_contour_curves, band_build_curve), not along rays about it */
  band_opts bo;         /* its band (w_in the core's largest inward half-width) */
  double band_start;    /* the dry spot's smallest radius at which the band starts [m] */
  double band_angle;    /* the largest angle between rungs about the centre [rad] */
} d3_params;

typedef struct {
  const case_t *c;
  const run_paths *p;
  d3_params *pr;
  size_t n, nt, *tri, *out;  /* nodes, triangles, the output nodes on phi = 0 */
  double *xy, *gx;            /* node coordinates (2 per node), their x (the recorder's grid) */
  unsigned char *outer;
  film_mesh fm;
  double *x, *h, *q;
  recorder rec;
  film_drive_result *drive;
  filmts_stats fs;
  hmat_stats hs;
  double t_d, t_first, prof_next, last_print, wall0, t_mesh, t_op;
  double onset_x, onset_y; /* where h first reached 1.5 h* (the node of h_min at t_d) [m] */
  int steps, tty, resumed, restarts0;
  const filmop *fop;          /* the FE correction (NULL: the half-space alone) */
  size_t nmir;                /* mirror-plane nodes of the current mesh (d->out, by x) */
  int spots_held;             /* accepted steps in a row with [output] spots_stop dry spots besides the defect's */
  band bd;                    /* the line band of the current mesh (bd.np = 0: none) */
  double band_lo, band_hi;    /* the line's offsets from the band's centre line at the last step [m] */
  double core_in, core_out;   /* the current band's core half-widths [m] */
  double band_rho[BAND_RAYS]; /* the line the current band was built round (--resume rebuilds it) */
  double *band_pts;           /* ... or (band_npts > 0: band_line = curve) that line as a curve, band_npts points */
  size_t band_npts;
  int band_kind;              /* the curve's kind (band_build_curve) */
  band_opts band_o;
  int remeshes;
  size_t n_max;               /* the most film nodes of any mesh */
  double t_remesh;            /* wall time in remeshing (mesh, transfer, operator) [s] */
  film_balance bal;           /* the volume balance (backward Euler), across remeshes (the transfer keeps the volume) */
  double vol_jump;            /* the largest relative volume change of a remesh's transfer */
  double theta_min;           /* the smallest blend of the second-order transfer's limiter (1: none) */
  int fv_fallbacks;           /* remeshes from a band that fell back to the first-order transfer */
  surfop *hop;                /* the half-space operator inside fm.op (fm.op's, or fm.op itself) */
  surfop *op_prev;            /* the last mesh's operator until the next one has taken its fixed part */
  size_t reused_blocks;       /* H-matrix blocks taken from the last mesh's, over the run */
  /* the triangles of each mesh that frames were recorded on, from frame first[k] on */
  size_t nfm, *fm_first, *fm_nt, **fm_tri;
  int fm_new;                 /* the current mesh has no entry yet */
  /* the co-moving band (comove3d.c): rung j's line is shifted by
   * cm_d[j] + (t - cm_t0) cm_rate[j] over the current step */
  int comove;                 /* the current stretch's band nodes move */
  size_t *bnode;              /* np nl: the film node of band node j * nl + k (the current band's) */
  double *cm_d, *cm_rate, cm_t0;
  double *cm_L;               /* np: the line's offset along each rung (the built band's frame) at the last
                               * accepted state (NAN: not found on that rung) */
  double *cm_abar;            /* n: the moving nodes' reference areas (film.h film_ale) */
  double *cm_xy;              /* 2 np nl: the band's moved nodes */
  double cm_tgeo;             /* the time of the nodes' current positions [s] */
  filmts_motion mv;
  /* the line's rays about the spot's centre (BAND_RAYS each) at the last
   * RAY_HIST accepted states with a band, newest at ray_head: its speeds */
  double ray_t[RAY_HIST], *ray_rho;
  int ray_n, ray_head;
  long cm_builds;             /* geometries built for the moving band */
  double cm_shift_max;        /* the largest shift of a rung's line at an accepted state [m] */
  double cm_lag_max;          /* the largest lag of the line behind a rung's moved line there, over the core's half-width */
  double t_geo;               /* wall time in them [s] */
} d3;

/* the film and operator on the current mesh (d->xy, tri, outer), with the
 * state arrays; d3_film: the film and operator alone, on the current node
 * positions (the co-moving band's geometry) */
int d3_finish(d3 *d, char *err, size_t len);
int d3_film(d3 *d, char *err, size_t len);

/* comove3d.c: the co-moving band.  d3_comove_start: a stretch on the
 * current band begins at t with the state d->x (h / h*): the nodes set
 * moving (d->comove; nothing without band_comove or a band), *mv its motion
 * (NULL: fixed).  d3_comove_accept: an accepted state (its h in d->h): the
 * line's offsets along the rungs (its speeds come from the rays,
 * d3_rays_push).  d3_comove_due: a new band is due (a rung moved 0.3 of
 * the blend it squeezes or 0.6 of the one it stretches, neighbouring rungs
 * sheared by more than a core spacing, or the line left the middle of the
 * moved core). */
int d3_comove_start(d3 *d, double t, const filmts_motion **mv, char *err, size_t len);
void d3_comove_accept(d3 *d);
/* rung j's shift at the nodes' current positions [m] */
double d3_comove_shift(const d3 *d, size_t j);
int d3_comove_due(const d3 *d);
void d3_comove_free(d3 *d);
/* the line's rays rho (BAND_RAYS, over [0, psi1] about the spot's centre) at t, kept for its speeds */
void d3_rays_push(d3 *d, double t, const double *rho);

/* band3d.c: the line band's case keys (after the rest of d3_params) */
int d3_read_band(const case_t *c, d3_params *pr, char *err, size_t len);
/* a new band is due after this accepted step (fc: its contact line,
 * rlo: the line's smallest radius, NAN without one) */
int d3_remesh_due(d3 *d, const film_contour *fc, double rlo, double t);
/* band_line = curve, once a step: the defect's spot's line as a curve;
 * its two ends on the mirror plane phi = 0 (an open curve) to *r_in,
 * *r_out (left as they are without one); whether a new mesh is due (the
 * first band once the curve's equivalent radius 2 A / L reaches
 * band_start, then whenever the line, filtered as a band is built round
 * it, has left the middle of the core) */
int d3_curve_due(d3 *d, double *r_in, double *r_out);
/* the mesh rebuilt round the line of the accepted state x at t */
int d3_remesh(d3 *d, double t, const double *x, char *err, size_t len);
/* run.h5's /band, and --resume from it */
int d3_write_band(const d3 *d, hid_t file);
int d3_resume_band(d3 *d, hid_t f, char *err, size_t len);
/* the current mesh's triangles noted for the next frame (before it is
 * recorded); run.h5's /frame_meshes (NNNNN/tri, attribute first_frame: the
 * frames from there on are on it, up to the next) and their release */
int d3_note_frame_mesh(d3 *d);
int d3_write_frame_meshes(const d3 *d, hid_t file);
void d3_free_frame_meshes(d3 *d);

#endif
