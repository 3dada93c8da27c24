/* dewet3d.c -- model dewetting_3d: the soft-EHL dewetting of model A on the
 * 3-D film engine (issue 19): the film on a triangle mesh of the contact
 * plane (a sector 0 <= phi <= phi0 with mirror planes), coupled to the lens
 * through the half-space operator on its P1 hats (solid/trisurf.h, an
 * H-matrix) plus the finite hemisphere's FE correction (its azimuthal mode
 * 0, solid/filmop.h surfop_axicorr), solved matrix-free (film/mfnk.c)
 * under the film driver (restarts, checkpoints, --resume).
 *
 *   film:        Eqs 2.8-2.10 on the triangles (film/mesh2d.c)
 *   solid:       half-space P1 operator with its tangential part (the
 *                Couette term) + the mode-0 FE correction ([film] elastic
 *                = on) or the normal half-space alone (halfspace)
 *   kinematics:  Eq. 2.16, the defect of Eq. 2.13 at the point (r_d, 0)
 *                of the mirror plane phi = 0 (on the axis: fig2_9's)
 *
 * Run: wetad run cases/axi3d.case [--resume]        (make axi3d)
 * Out: results/<case>/run.h5 (series t, dt, newton, h_apex, h_min, r_cl
 *      (mean, min, max over phi), force, P_max; h and P on the nodes of the
 *      mirror plane phi = 0; frames of the whole film (x, y, h, P) every
 *      profile_dt and at the end: x, y, h, P and the lens's surface
 *      displacement u; /mesh/xy, /mesh/tri), summary.json; then
 *      scripts/plot_dewet3d.py: film.xdmf (+ .h5: h, P, Pi, u and the
 *      contact line per frame, for ParaView) and the h(x, y) maps.
 *
 * The line-following mesh ([film_mesh] line_band = on) is band3d.c; a
 * defect off the axis sits at (r_d, 0) on the mirror plane phi = 0, and the
 * band then follows the spot about it.
 *
 * Not yet (README, "The 3-D film engine"): the FE correction's higher
 * azimuthal modes, a band whose nodes move with the line between remeshes,
 * the getdp cross-check. */
#define _GNU_SOURCE
#include <hdf5.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "analytic/analytic.h"
#include "base/h5out.h"
#include "base/num.h"
#include "base/summary.h"
#include "base/util.h"
#include "film/band.h"
#include "film/contour.h"
#include "film/driver.h"
#include "film/keys.h"
#include "film/recorder.h"
#include "film/remap.h"
#include "models/dewet3d/dewet3d.h"
#include "models/dewet3d/dewet3d_int.h"
#include "solid/elastic.h"
#include "solid/filmop.h"
#include "solid/keys.h"
#include "solid/trisurf.h"

#define NRAYS 91

enum { S_T, S_DT, S_ITS, S_HAPEX, S_HMIN, S_RCL, S_RMIN, S_RMAX, S_FORCE, S_PMAX, S_RIN, S_ROUT, S_PHICL, S_SPOTS,
       S_NCOL };
/* r_cl: the dry spot's mean radius about its centre (the defect: the apex,
 * or (r_d, 0)) over NRAYS rays, r_cl_min/max its extremes; r_cl_in/out
 * (a defect off the axis) where its line crosses the mirror plane phi = 0
 * towards the apex and away from it, as distances from the apex; phi_cl
 * (a defect off the axis) the largest azimuth of the defect's spot's line
 * [rad] (thesis Fig 2.13's azimuthal apex, s_a = r_cs phi_cl); spots the
 * dry spots (h < 1.5 h*) besides the defect's in the sector (film_dry_label;
 * a spot off the mirror planes stands for its images too) */
static const char *series_names[S_NCOL] = {"t",     "dt",       "newton",   "h_apex", "h_min",   "r_cl",
                                           "r_cl_min", "r_cl_max", "force", "P_max",  "r_cl_in", "r_cl_out",
                                           "phi_cl", "spots"};
static const char *field_names[2] = {"h", "P"};


/* ---- the case ------------------------------------------------------------ */

static int read_params(const case_t *c, d3_params *pr, char *err, size_t len) {
  memset(pr, 0, sizeof *pr);
  pr->R = case_num(c, "geometry", "R_L");
  pr->Y = case_num(c, "material", "Y");
  pr->nu = case_num(c, "material", "nu");
  pr->Estar = hertz_estar(pr->Y, pr->nu);
  pr->dh = case_num(c, "defect", "dh");
  pr->w_d = case_num(c, "defect", "w_d");
  pr->r_d = case_num(c, "defect", "r_d");
  pr->halfspace = !strcmp(case_str(c, "film", "elastic"), "halfspace");
  pr->couette = !strcmp(case_str(c, "film", "couette"), "on");
  film_case_read(c, pr->Estar, &pr->ph, &pr->o);
  film_mf_case_read(c, &pr->o);
  const char *stop = case_str(c, "output", "stop"); /* unset (rcs, model A's default): at t_end */
  pr->stop_td = !strcmp(stop, "td");
  pr->r_stop = !strcmp(stop, "r_stop") ? case_num(c, "output", "r_stop") : 0;
  pr->spots_stop = !strcmp(stop, "spots") ? case_int(c, "output", "spots_stop") : 0;
  pr->prof_dt = case_num(c, "output", "profile_dt");
  pr->checkpoint_s = case_num(c, "output", "checkpoint_s");
  const char *ref = case_str(c, "output", "reference");
  snprintf(pr->reference, sizeof pr->reference, "%s", strcmp(ref, "-") ? ref : "");
  /* the mesh: the line's size from its cohesive zone unless set */
  mesh_sector *ms = &pr->ms;
  ms->phi0 = case_num(c, "film_mesh", "phi0");
  pr->phi0 = ms->phi0 * M_PI / 180;
  pr->psi1 = pr->r_d > 0 ? M_PI : pr->phi0; /* the rays about the spot's centre: over the half plane y >= 0 */
  ms->fine_x = pr->r_d;                     /* the nucleation mesh round the defect */
  ms->R_out = case_num(c, "film", "R_out");
  pr->l_cz = cohesive_length(pr->Estar, pr->ph.S, pr->ph.hstar, pr->ph.n, pr->ph.m);
  /* with the line band the band's spacing carries the line (band3d.c warns
   * about it), lc_line only the dry spot's nucleation and the line until the
   * band starts at 2 lc_line: by default BAND_NUC_L l within the larger of
   * 100 l and w_d / 2 (the defect's top, where the spot nucleates).  The
   * band's first transfer takes the line as wide as lc_line onto spacings
   * of ~l/2, and the film must relax to the cohesive zone's profile: from
   * 6.2 l (axi3d) and 12.5 l (tests/d3_band.case) it did in a few steps;
   * from 42 l (an off-figure case, l = 23.5 nm, lc_line = 1 um) Newton
   * failed down to dt_min at the first remesh.  Without the band lc_line
   * is the line's own spacing, cl_resolution l. */
  int band_on = !strcmp(case_str(c, "film_mesh", "line_band"), "on");
  ms->lc_fine = case_num(c, "film_mesh", "lc_line");
  if (!(ms->lc_fine > 0))
    ms->lc_fine = (band_on ? BAND_NUC_L : case_num(c, "film_mesh", "cl_resolution")) * pr->l_cz;
  const case_value *vl = case_get(c, "film_mesh", "lc_line");
  if (isfinite(pr->l_cz) && !band_on && ms->lc_fine > pr->l_cz)
    fprintf(stderr, "wetad: warning: %s:%d: [film_mesh] lc_line = %.4g um is coarser than the contact line's "
            "cohesive zone l = %.3g nm (E* %.4g MPa, |S| %.3g mN/m): the line speed is not converged\n", c->path,
            vl->line, ms->lc_fine * 1e6, pr->l_cz * 1e9, pr->Estar / 1e6, pr->ph.S * 1e3);
  if (isfinite(pr->l_cz) && band_on && ms->lc_fine > BAND_NUC_MAX * pr->l_cz)
    fprintf(stderr, "wetad: warning: %s:%d: [film_mesh] lc_line = %.4g um is %.0f times the cohesive zone l = %.3g "
            "nm: the line band's first transfer from a nucleation mesh coarser than %g l may not converge (42 l "
            "did not; the default is %g l)\n", c->path, vl->line, ms->lc_fine * 1e6, ms->lc_fine / pr->l_cz,
            pr->l_cz * 1e9, (double)BAND_NUC_MAX, (double)BAND_NUC_L);
  ms->r_fine = case_num(c, "film_mesh", "r_line");
  if (!(ms->r_fine > 0))
    ms->r_fine = band_on ? fmax(100 * pr->l_cz, pr->w_d / 2) : pr->r_stop > 0 ? 1.2 * pr->r_stop : 15e-6;
  ms->lc_far = case_num(c, "film_mesh", "lc_far");
  double b1 = pr->ph.b1;
  ms->r_rim = case_num(c, "film_mesh", "r_rim");
  if (!(ms->r_rim > 0) && b1 < 0) ms->r_rim = sqrt(pr->R * -b1); /* the Hertz radius of the final indentation */
  ms->w_rim = case_num(c, "film_mesh", "w_rim");
  if (!(ms->w_rim > 0)) ms->w_rim = ms->r_rim / 10;
  ms->lc_rim = case_num(c, "film_mesh", "lc_rim");
  if (!(ms->lc_rim > 0)) ms->lc_rim = ms->r_rim / 125;
  if (ms->r_rim + ms->w_rim >= ms->R_out) ms->r_rim = 0; /* no band outside the film */
  if (!(ms->lc_fine > 0) || !(ms->lc_fine < ms->lc_far)) {
    snprintf(err, len, "%s: [film_mesh] lc_line = %g m must be positive and finer than lc_far = %g m", c->path,
             ms->lc_fine, ms->lc_far);
    return -1;
  }
  if (d3_read_band(c, pr, err, len)) return -1;
  return solid_setup_read(c, &elastic_lens, &pr->lens, err, len);
}

/* ---- the run's state ------------------------------------------------------ */


/* the case's mesh (no band) and the film on it */
static int build(d3 *d, char *err, size_t len) {
  char msh[4200];
  util_path(msh, sizeof msh, "%s/film.msh", d->p->dir);
  double t0 = util_now();
  if (mesh_film_sector(&d->pr->ms, msh, &d->n, &d->xy, &d->nt, &d->tri, &d->outer, err, len)) return -1;
  d->t_mesh += util_now() - t0;
  return d3_finish(d, err, len);
}

/* f (on the nodes) at the recorder's output radii along the mirror plane
 * phi = 0, linear between the current mesh's nodes there (the first mesh's
 * nodes are the output radii: their values exactly) */
static void mirror_sample(const d3 *d, const double *f, size_t fstride, double fscale, double *out) {
  size_t a = 0, m = d->nmir;
  for (size_t k = 0; k < d->rec.nout; k++) {
    double r = d->rec.r_out[k];
    while (a + 2 < m && d->xy[2 * d->out[a + 1]] <= r) a++;
    size_t i = d->out[a], j = d->out[a + 1 < m ? a + 1 : a];
    double ri = d->xy[2 * i], rj = d->xy[2 * j], w = rj > ri ? (r - ri) / (rj - ri) : 0;
    w = fmin(fmax(w, 0), 1);
    double v = w == 0 ? f[i * fstride] : (1 - w) * f[i * fstride] + w * f[j * fstride];
    out[k] = fscale * v;
  }
}

/* the inner contact line (the dry spot round the apex): mean, min, max of
 * r_cl(phi) over NRAYS rays, NAN while the apex is wet (the anisotropy is
 * (max - min) / mean) */
static void contact_line(const d3 *d, const film_contour *fc, double *mean, double *lo, double *hi, double *rin,
                         double *rout) {
  const d3_params *pr = d->pr;
  film_ring ring;
  *mean = *lo = *hi = *rin = *rout = NAN;
  if (fc && !film_contour_ring_from(fc, pr->r_d, 0, pr->psi1, NRAYS, 1, &ring))
    *mean = ring.mean, *lo = ring.lo, *hi = ring.hi;
  double a, b;
  if (fc && pr->r_d > 0 && film_contour_ray_from(fc, pr->r_d, 0, M_PI, &a, &b)) *rin = pr->r_d - a;
  if (fc && pr->r_d > 0 && film_contour_ray_from(fc, pr->r_d, 0, 0, &a, &b)) *rout = pr->r_d + a;
}

/* the dry spots: the defect's (the one holding the dry node nearest the
 * defect's centre, within w_d of it) and the others (their number to
 * *others, 0 without a dry node); *phi_cl the defect's spot's largest
 * azimuth (a defect off the axis; NAN on the axis or without its spot);
 * -1 on out of memory */
static int dry_spots(const d3 *d, double *phi_cl, double *others) {
  const d3_params *pr = d->pr;
  double level = HCL * pr->ph.hstar;
  *phi_cl = NAN, *others = 0;
  size_t *label = malloc((d->n ? d->n : 1) * sizeof *label);
  if (!label) return -1;
  size_t count = film_dry_label(d->n, d->nt, d->tri, d->h, level, label), mine = FILM_WET;
  if (count == FILM_WET) return free(label), -1;
  double best = INFINITY;
  for (size_t i = 0; i < d->n; i++) {
    double dist = hypot(d->xy[2 * i] - pr->r_d, d->xy[2 * i + 1]);
    if (label[i] != FILM_WET && dist <= pr->w_d && dist < best) best = dist, mine = label[i];
  }
  *others = (double)(count - (mine != FILM_WET));
  if (mine != FILM_WET && pr->r_d > 0) *phi_cl = film_spot_phi_max(d->xy, d->nt, d->tri, d->h, level, label, mine);
  free(label);
  return 0;
}

/* the level set h = 1.5 h* of the current film into fc, once a dry spot
 * has formed at the apex (any time with the defect off the axis): 1, 0
 * (none yet), -1 (out of memory) */
static int line_contour(const d3 *d, film_contour *fc) {
  double apex = INFINITY;
  for (size_t i = 0; i < d->n; i++)
    if (hypot(d->xy[2 * i], d->xy[2 * i + 1]) < d->pr->w_d / 4 && d->pr->r_d == 0) apex = fmin(apex, d->h[i]);
  if (!(apex < HCL * d->pr->ph.hstar) && d->pr->r_d == 0) return 0;
  return film_contour_build(d->n, d->xy, d->nt, d->tri, d->h, HCL * d->pr->ph.hstar, fc) ? -1 : 1;
}

/* ---- the driver's hooks ------------------------------------------------- */

static int hook_grid(void *ctx, double t, film_mesh **fm, const filmts_factors **sc, const filmts_motion **mv,
                     double **x, char *err, size_t len) {
  d3 *d = ctx;
  if (!d->resumed && t == d->pr->o.t0 && film_initial(&d->fm, &d->pr->ph, t, d->x)) {
    snprintf(err, len, "%s: no consistent initial film (gap b0 must leave h > 0 everywhere)", d->c->path);
    return -1;
  }
  *fm = &d->fm, *sc = NULL, *x = d->x;
  return d3_comove_start(d, t, mv, err, len); /* (the co-moving band's motion, or NULL) */
}

static int hook_regrid(void *ctx, double t, const double *x, char *err, size_t len) {
  return d3_remesh(ctx, t, x, err, len);
}

static void progress(d3 *d, double t, double dt, int its, double hmin, double rcl, int force) {
  double now = util_now();
  if (!force && now - d->last_print < (d->tty ? 0.2 : 5.0)) return;
  d->last_print = now;
  char rc[32] = "-";
  if (!isnan(rcl)) snprintf(rc, sizeof rc, "%.2f um", rcl * 1e6);
  double gm = filmts_gmres_per_solve(&d->fs);
  fprintf(stderr, "%st = %9.4f s  dt = %8.2e s  step %6d  newton %2d  gmres %5.1f  h_min = %8.3f nm  r_cl = %s%s",
          d->tty ? "\r" : "", t, dt, d->steps, its, gm, hmin * 1e9, rc, d->tty ? "\033[K" : "\n");
  fflush(stderr);
}

/* a frame of the whole film: x, y, h, P and the lens's surface
 * displacement u = G q (one operator product) */
static int frame(d3 *d, double t) {
  size_t n = d->n;
  double *y = malloc(n * sizeof *y), *P = malloc(n * sizeof *P), *u = malloc(n * sizeof *u);
  int rc = -1;
  if (y && P && u) {
    for (size_t i = 0; i < n; i++) y[i] = d->xy[2 * i + 1], P[i] = d->pr->ph.P_ref * d->x[n + i];
    film_load(&d->fm, &d->pr->ph, d->x, d->q);
    d->fm.op->apply(d->fm.op, d->q, u);
    const double *a[4] = {y, d->h, P, u};
    rc = d3_note_frame_mesh(d) || rec_frame(&d->rec.prof, t, d->gx, n, a) ? -1 : 0;
  }
  free(y), free(P), free(u);
  return rc;
}

/* the run's stop ([output] stop) is reached: the onset, r_stop or
 * spots_stop dry spots besides the defect's over SPOT_STEPS steps in a row
 * (rcl the mean line of the last step, held the steps in a row that had
 * spots_stop of them) */
static int stop_reached(const d3 *d, double rcl, int held) {
  return (d->pr->stop_td && !isnan(d->t_d)) || (d->pr->r_stop > 0 && rcl >= d->pr->r_stop) ||
         (d->pr->spots_stop > 0 && held >= SPOT_STEPS);
}

static int hook_step(void *ctx, int step, double t, double dt, int its, const double *x, film_action *act) {
  d3 *d = ctx;
  const d3_params *pr = d->pr;
  size_t n = d->n;
  if (x != d->x) memcpy(d->x, x, 2 * n * sizeof *x);
  if (rec_set_state(&d->rec, d->gx, n, x)) return -1; /* the grid: the nodes' x (the mesh is the case's) */
  /* the balance from the run's first state (resumed: run.h5's), on through remeshes */
  if (pr->o.scheme == FILMTS_BEULER && film_balance_step(&d->bal, &d->fm, &pr->ph, step == 0 && !d->bal.x && !d->resumed, t, x))
    return -1;
  film_thickness(&d->fm, x, pr->ph.hstar, d->h); /* (moving nodes: x is a volume over the reference areas) */
  d3_comove_accept(d);
  if (step == 0 && rec_steps(&d->rec) > 0) return 0;   /* resumed: already stored */
  double hmin = INFINITY, Pmax = -INFINITY, F = 0, h_apex = NAN, r_apex = INFINITY;
  size_t imin = 0;
  for (size_t i = 0; i < n; i++) {
    if (d->h[i] < hmin) hmin = d->h[i], imin = i;
    Pmax = fmax(Pmax, pr->ph.P_ref * x[n + i]);
    double r = hypot(d->xy[2 * i], d->xy[2 * i + 1]);
    if (r < r_apex) r_apex = r, h_apex = d->h[i];
  }
  film_load(&d->fm, &pr->ph, x, d->q);
  for (size_t i = 0; i < n; i++) F += d->fm.g.a[i] * d->q[i];
  F *= 2 * M_PI / pr->phi0; /* the whole lens */
  double rcl, rlo, rhi, rin, rout;
  film_contour fc;
  int have_fc = line_contour(d, &fc);
  if (have_fc < 0) return -1;
  contact_line(d, have_fc ? &fc : NULL, &rcl, &rlo, &rhi, &rin, &rout);
  /* the line has left its band's core; band_line = curve: the line's
   * crossings of phi = 0 are its curve's ends (a spot at the edge need not
   * hold its defect, where the rays start).  Without a node below the level
   * and without a band there is no curve and nothing due: the curves are
   * not traced over the whole mesh at every step before the onset */
  int curve = pr->line_band && pr->band_curve, dry = hmin < HCL * pr->ph.hstar;
  int due = curve ? (dry || d->bd.np) && d3_curve_due(d, &rin, &rout) : have_fc && d3_remesh_due(d, &fc, rlo, t);
  if (have_fc) film_contour_free(&fc);
  double phi_cl, spots;
  if (dry_spots(d, &phi_cl, &spots)) return -1;
  double row[S_NCOL] = {t, dt, its, h_apex, hmin, rcl, rlo, rhi, F, Pmax, rin, rout, phi_cl, spots};
  size_t no = d->rec.nout;
  double *ho = malloc((no ? no : 1) * sizeof *ho), *Po = malloc((no ? no : 1) * sizeof *Po);
  if (!ho || !Po) return free(ho), free(Po), -1;
  mirror_sample(d, d->h, 1, 1, ho), mirror_sample(d, x + n, 1, pr->ph.P_ref, Po);
  const double *fields[2] = {ho, Po};
  int rc = rec_push(&d->rec, row, fields);
  free(ho), free(Po);
  if (rc) return -1;
  if (step > 0) d->steps++;
  if (isnan(d->t_d) && hmin <= HCL * pr->ph.hstar) { /* the dewetting onset */
    d->t_d = t, d->onset_x = d->xy[2 * imin], d->onset_y = d->xy[2 * imin + 1];
    /* from the defect, the point (r_d, 0) of Eq. 2.13 */
    double dist = hypot(d->onset_x - pr->r_d, d->onset_y);
    if (dist > pr->w_d)
      fprintf(stderr, "%swetad: warning: %s: t = %.6g s: the first dry spot is at r = %.4g um, phi = %.3g deg, "
              "%.4g um from the defect (w_d = %.4g um): t_d is its time, not the defect's (a film the mesh there "
              "resolves too coarsely can dewet first: [film_mesh] lc_rim, README)\n", d->tty ? "\r\033[K" : "",
              d->c->path, t, hypot(d->onset_x, d->onset_y) * 1e6,
              atan2(d->onset_y, d->onset_x) * 180 / M_PI, dist * 1e6, pr->w_d * 1e6);
  }
  d->spots_held = pr->spots_stop > 0 && spots >= pr->spots_stop ? d->spots_held + 1 : 0;
  int stop = stop_reached(d, rcl, d->spots_held);
  if (pr->prof_dt > 0 && t >= d->prof_next) {
    if (frame(d, t)) return -1;
    while (d->prof_next <= t) d->prof_next += pr->prof_dt;
  }
  *act = stop ? FILM_STOP : due ? FILM_REGRID : FILM_GO;
  progress(d, t, dt, its, hmin, rcl, 0);
  return 0;
}

/* ---- run.h5 ------------------------------------------------------------------ */

typedef struct {
  const d3 *d;
  const char *status, *message;
} run_attrs;

static int write_attrs(hid_t file, void *ctx) {
  const run_attrs *a = ctx;
  const d3 *d = a->d;
  int rc = h5out_provenance(file, d->c);
  rc |= h5out_attr_string(file, "status", a->status);
  rc |= h5out_attr_string(file, "message", a->message ? a->message : "");
  rc |= h5out_attr_double(file, "E_star_Pa", d->pr->Estar);
  rc |= h5out_attr_double(file, "disjoining_C_Pa", d->pr->ph.C);
  rc |= h5out_attr_double(file, "cohesive_zone_m", d->pr->l_cz);
  rc |= h5out_attr_double(file, "onset_x_m", d->onset_x);
  rc |= h5out_attr_double(file, "onset_y_m", d->onset_y);
  rc |= rec_write_counters(file, &d->fs, d->drive ? d->drive->restarts : 0, d->prof_next); /* (--resume) */
  hid_t g = rec_write_mesh(file, d->n, d->xy, d->nt, d->tri);
  if (g < 0) return -1;
  H5Gclose(g);
  rc |= h5out_attr_double(file, "remeshes", d->remeshes);
  rc |= h5out_attr_double(file, "remesh_volume_change_max", d->vol_jump);
  rc |= h5out_attr_double(file, "remesh_transfer_theta_min", d->theta_min);
  rc |= h5out_attr_double(file, "remesh_transfer_fallbacks", d->fv_fallbacks);
  rc |= h5out_attr_double(file, "wall_remesh_s", d->t_remesh);
  rc |= h5out_attr_double(file, "film_nodes_max", (double)d->n_max);
  rc |= h5out_attr_double(file, "volume_balance_V0", d->bal.V0);
  rc |= h5out_attr_double(file, "volume_balance_out", d->bal.out);
  rc |= h5out_attr_double(file, "volume_balance_max", d->bal.max);
  rc |= d3_write_band(d, file);
  rc |= d3_write_frame_meshes(d, file);
  return rc;
}

static int write_run(const d3 *d, const char *status, const char *message) {
  char path[4200];
  util_path(path, sizeof path, "%s/run.h5", d->p->dir);
  run_attrs a = {d, status, message};
  return rec_write(&d->rec, path, write_attrs, &a);
}

static int hook_checkpoint(void *ctx) { return write_run(ctx, "running", NULL); }

/* ---- model A's numbers, the summary --------------------------------------- */

/* model A (the axisymmetric run of the same case) from its results
 * directory: t_d and the first time its line reaches r */
static void reference(const char *dir, double r, double *t_d, double *t_r) {
  *t_d = *t_r = NAN;
  if (!dir[0]) return;
  char path[1200];
  util_path(path, sizeof path, "%s/summary.json", dir);
  json_t *j = json_load_file(path, 0, NULL);
  json_t *v = j ? json_object_get(j, "t_d_s") : NULL;
  if (json_is_number(v)) *t_d = json_number_value(v);
  json_decref(j);
  util_path(path, sizeof path, "%s/run.h5", dir);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return;
  double *t = NULL, *rc = NULL;
  int rk;
  size_t dt[2], dr[2];
  if (!h5in_dataset(f, "series/t", &rk, dt, &t) && !h5in_dataset(f, "series/r_cl", &rk, dr, &rc))
    *t_r = num_first_crossing(t, rc, dt[0] < dr[0] ? dt[0] : dr[0], 1, r);
  free(t), free(rc);
  H5Fclose(f);
}

/* the first time the mean line reaches r in the recorded series, linear
 * between steps */
static double time_at(const recorder *rec, double r) {
  size_t n = rec_steps(rec);
  return n ? num_first_crossing(rec_row(rec, 0) + S_T, rec_row(rec, 0) + S_RCL, n, S_NCOL, r) : NAN;
}

/* (max - min) / mean of r_cl(phi) at the first step whose mean reaches r */
static double aniso_at(const recorder *rec, double r) {
  for (size_t i = 0; i < rec_steps(rec); i++) {
    const double *a = rec_row(rec, i);
    if (a[S_RCL] >= r) return (a[S_RMAX] - a[S_RMIN]) / a[S_RCL];
  }
  return NAN;
}

/* the most dry spots besides the defect's that the series holds at once
 * over SPOT_STEPS accepted steps in a row (a run.h5 older than the column:
 * NAN there, left out), and the first of those steps with one (NAN:
 * never).  A spot counts once it has lasted: the first-order transfer onto
 * a new band can leave a dry node beside the line for a step or two
 * (tests/d3_off.case at the edge: one, for two steps). */
static double spots_max(const recorder *rec, double *t_first) {
  double m = 0;
  size_t ns = rec_steps(rec);
  *t_first = NAN;
  for (size_t i = 0; i + SPOT_STEPS <= ns; i++) {
    double lo = INFINITY;
    for (size_t k = i; k < i + SPOT_STEPS; k++) {
      double v = rec_row(rec, k)[S_SPOTS];
      lo = fmin(lo, isnan(v) ? 0 : v);
    }
    if (lo > m) m = lo;
    if (lo >= 1 && isnan(*t_first)) *t_first = rec_row(rec, i)[S_T];
  }
  return m;
}

static int write_summary(const d3 *d, const char *status) {
  const d3_params *pr = d->pr;
  json_t *j = summary_new(d->c, status);
  if (!j) return -1;
  double r30 = 30e-6, t30 = time_at(&d->rec, r30), ma_td, ma_t30; /* the comparison radius */
  reference(pr->reference, r30, &ma_td, &ma_t30);
  double tst = pr->r_stop > 0 ? time_at(&d->rec, pr->r_stop) : NAN, ma_tst = NAN, dummy;
  if (pr->r_stop > 0) reference(pr->reference, pr->r_stop, &dummy, &ma_tst);
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  summary_num(j, "t_d_s", d->t_d);
  summary_num(j, "onset_r_m", hypot(d->onset_x, d->onset_y));
  summary_num(j, "onset_phi_deg", atan2(d->onset_y, d->onset_x) * 180 / M_PI);
  summary_num(j, "t_r30_minus_td_s", t30 - d->t_d);
  summary_num(j, "r_cl_anisotropy_30um", aniso_at(&d->rec, r30));
  summary_num(j, "model_a_t_d_s", ma_td);
  summary_num(j, "model_a_t_r30_minus_td_s", ma_t30 - ma_td);
  summary_num(j, "t_d_vs_model_a", d->t_d / ma_td - 1);
  summary_num(j, "t_r30_minus_td_vs_model_a", (t30 - d->t_d) / (ma_t30 - ma_td) - 1);
  summary_num(j, "r_stop_m", pr->r_stop > 0 ? pr->r_stop : NAN);
  summary_num(j, "t_rstop_minus_td_s", tst - d->t_d);
  summary_num(j, "r_cl_anisotropy_rstop", pr->r_stop > 0 ? aniso_at(&d->rec, pr->r_stop) : NAN);
  summary_num(j, "model_a_t_rstop_minus_td_s", ma_tst - ma_td);
  summary_num(j, "t_end_s", rec_last(&d->rec, S_T));
  summary_num(j, "r_cl_end_m", rec_last(&d->rec, S_RCL));
  summary_num(j, "r_cl_in_end_m", rec_last(&d->rec, S_RIN));   /* a spot off the axis: its line on phi = 0, */
  summary_num(j, "r_cl_out_end_m", rec_last(&d->rec, S_ROUT)); /* towards the apex and away from it */
  summary_num(j, "phi_cl_end_rad", rec_last(&d->rec, S_PHICL)); /* the defect's spot's azimuthal apex */
  double t_spot;
  summary_num(j, "spots_besides_defect", spots_max(&d->rec, &t_spot)); /* the most at once over the run */
  summary_num(j, "t_first_other_spot_s", t_spot);                      /* the first spot not the defect's */
  summary_num(j, "film_nodes_max", (double)d->n_max);
  summary_num(j, "film_nodes_end", (double)d->n);
  summary_num(j, "remeshes", d->remeshes);
  summary_num(j, "remesh_volume_change_max", d->remeshes ? d->vol_jump : NAN);
  json_object_set_new(j, "remesh_transfer", json_string(pr->line_band ? (pr->band_fv ? "fv" : "cells") : "none"));
  summary_num(j, "remesh_transfer_theta_min", d->remeshes > 1 && pr->band_fv ? d->theta_min : NAN);
  summary_num(j, "remesh_transfer_fallbacks", d->remeshes > 1 && pr->band_fv ? d->fv_fallbacks : NAN);
  summary_num(j, "volume_balance_max", pr->o.scheme == FILMTS_BEULER ? d->bal.max : NAN);
  summary_num(j, "wall_remesh_s", d->t_remesh);
  summary_num(j, "hmat_reused_blocks", (double)d->reused_blocks);
  json_object_set_new(j, "band_comove", json_boolean(pr->line_band && pr->band_comove));
  summary_num(j, "comove_geometries", (double)d->cm_builds);
  summary_num(j, "wall_comove_geometry_s", d->t_geo);
  summary_num(j, "comove_shift_max_m", pr->band_comove ? d->cm_shift_max : NAN);
  summary_num(j, "comove_lag_max", pr->band_comove ? d->cm_lag_max : NAN); /* over the core's half-width */
  summary_num(j, "band_delta_m", pr->line_band ? pr->bo.delta : NAN);
  summary_num(j, "band_core_m", pr->line_band ? pr->bo.w_out : NAN);
  summary_num(j, "band_dt_m", pr->line_band ? pr->bo.dt : NAN);
  summary_num(j, "film_triangles", (double)d->nt);
  summary_num(j, "steps", d->steps);
  summary_num(j, "pc_factorizations", (double)d->fs.pc_factors);
  summary_num(j, "gmres_per_solve", filmts_gmres_per_solve(&d->fs));
  summary_num(j, "hmat_bytes", (double)d->hs.bytes);
  summary_num(j, "hmat_compression", d->hs.compression);
  summary_num(j, "cohesive_zone_m", pr->l_cz);
  summary_num(j, "lc_line_m", pr->ms.lc_fine);
  summary_num(j, "r_line_m", pr->ms.r_fine);
  summary_num(j, "phi0_deg", pr->ms.phi0);
  summary_num(j, "wall_mesh_s", d->t_mesh);
  summary_num(j, "wall_operator_s", d->t_op);
  summary_num(j, "wall_film_s", rec_wall_film(&d->rec)); /* over every run of a resumed case */
  summary_num(j, "wall_s", rec_wall(&d->rec));
  summary_num(j, "peak_rss_bytes", (double)ru.ru_maxrss * 1024.0);
  json_object_set_new(j, "elastic", json_string(pr->halfspace ? "halfspace" : pr->couette ? "halfspace (normal and tangential) + FE correction (mode 0)" : "halfspace (normal; couette = off) + FE correction (mode 0)"));
  return summary_write(j, d->p->dir);
}

/* ---- the run ---------------------------------------------------------- */

static int resume_run(d3 *d, filmts_opts *o, double *last_dt, char *err, size_t len) {
  char path[4200];
  util_path(path, sizeof path, "%s/run.h5", d->p->dir);
  hid_t fb = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (fb >= 0) {
    int brc = d3_resume_band(d, fb, err, len);
    H5Fclose(fb);
    if (brc) return -1;
  }
  if (rec_resume_fixed(&d->rec, path, d->gx, d->n, 1e-12 * d->pr->R, S_T, S_DT, d->x, o, last_dt, err, len))
    return -1;
  for (size_t i = 0; i < d->n; i++) d->h[i] = d->pr->ph.hstar * d->x[i];
  size_t ns = rec_steps(&d->rec);
  d->steps = (int)ns - 1;
  d->resumed = 1;
  for (size_t i = 0; i < ns && isnan(d->t_d); i++)
    if (rec_row(&d->rec, i)[S_HMIN] <= HCL * d->pr->ph.hstar) d->t_d = rec_row(&d->rec, i)[S_T];
  d->prof_next = o->t0 + d->pr->prof_dt;
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  /* the counts as if not stopped (an older run.h5 lacks them: counted from here) */
  filmts_stats fs;
  int rs;
  double pn;
  if (!rec_read_counters(f, &fs, &rs, &pn)) d->fs = fs, d->restarts0 = rs, d->prof_next = pn;
  double ox, oy; /* the onset's position (an older run.h5 lacks it: NAN) */
  if (f >= 0 && !h5in_attr_double(f, "onset_x_m", &ox) && !h5in_attr_double(f, "onset_y_m", &oy))
    d->onset_x = ox, d->onset_y = oy;
  if (f >= 0) H5Fclose(f);
  for (size_t i = ns; i-- > 0 && d->pr->spots_stop > 0 && rec_row(&d->rec, i)[S_SPOTS] >= d->pr->spots_stop;)
    d->spots_held++;
  if (stop_reached(d, rec_last(&d->rec, S_RCL), d->spots_held)) o->t_end = o->t0; /* the run had reached its stop */
  int exact = rec_resume_opts(&d->rec, o);
  fprintf(stderr, "wetad: resuming at t = %.6g s (step %d; %s)\n", o->t0, d->steps,
          exact ? "the integrator's history kept: as if not stopped" : "no integrator history: BDF2 restarts");
  return 0;
}

/* the FE correction (elastic = on): the lens's axisymmetric operator less
 * the half-space, on its arc nodes within R_out; the film's edge moved onto
 * the last of them, as model A's */
static int fe_correction(d3 *d, elastic_op *op, filmop *fop, char *err, size_t len) {
  d3_params *pr = d->pr;
  int hit = 0;
  double t0 = util_now();
  if (elastic_mesh(&pr->lens, d->p, err, len)) return -1;
  d->t_mesh += util_now() - t0, t0 = util_now();
  if (elastic_operator(&pr->lens, d->p, op, &hit, err, len)) return -1;
  d->t_op += util_now() - t0;
  size_t m = 0;
  while (m < op->n && op->r[m] <= pr->ms.R_out * (1 + 1e-12)) m++;
  if (m < 10) {
    snprintf(err, len, "%s: only %zu arc nodes with r <= R_out = %g m", d->c->path, m, pr->ms.R_out);
    return -1;
  }
  pr->ms.R_out = op->r[m - 1];
  if (filmop_init(fop, op->r, op->n, op->Gz, op->Gr, m, pr->Y, pr->nu)) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  fprintf(stderr, "wetad: FE correction from the lens operator (%zu arc nodes, %s)\n", m, hit ? "cache hit" : "built");
  return 0;
}

int model_dewetting_3d_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len) {
  d3_params pr;
  if (read_params(c, &pr, err, len)) return -1;
  d3 d = {.c = c, .p = p, .pr = &pr, .theta_min = 1, .t_d = NAN, .onset_x = NAN, .onset_y = NAN, .wall0 = util_now(),
          .tty = isatty(2)};
  elastic_op eop = {0};
  filmop fop = {0};
  int rc = -1;
  if (util_mkdirs(p->dir)) {
    snprintf(err, len, "cannot create %s", p->dir);
    goto done;
  }
  if (!pr.halfspace && fe_correction(&d, &eop, &fop, err, len)) goto done;
  d.fop = pr.halfspace ? NULL : &fop;
  if (build(&d, err, len)) goto done;
  fprintf(stderr, "wetad: film mesh %zu nodes, %zu triangles (line %.3g um within %.3g um, cohesive zone %.3g nm); "
          "H-matrix %.1f MB (%.3f of dense) in %.1f s\n", d.n, d.nt, pr.ms.lc_fine * 1e6, pr.ms.r_fine * 1e6,
          pr.l_cz * 1e9, d.hs.bytes / 1e6, d.hs.compression, d.t_op);
  double *ro = malloc(d.n * sizeof *ro);
  size_t nout = d.nmir;
  for (size_t k = 0; ro && k < nout; k++) ro[k] = d.xy[2 * d.out[k]];
  if (!ro || rec_init(&d.rec, S_NCOL, series_names, nout, ro, 2, field_names)) {
    free(ro);
    snprintf(err, len, "out of memory");
    goto done;
  }
  free(ro);
  d.rec.clock.start = d.wall0;
  d.rec.prof.k = 5, d.rec.prof.names[0] = "x", d.rec.prof.names[1] = "y", d.rec.prof.names[2] = "h";
  d.rec.prof.names[3] = "P", d.rec.prof.names[4] = "u";
  filmts_opts o = pr.o;
  o.stats = &d.fs;
  o.hist = &d.rec.hist; /* kept with every checkpoint */
  film_drive_opts dopt = {pr.checkpoint_s, 3, 100, NAN, d.tty, 3, 0.1};
  if (resume && resume_run(&d, &o, &dopt.last_dt, err, len)) goto done;
  d.last_print = util_now();
  film_hooks h = {&d, hook_grid, hook_step, hook_regrid, hook_checkpoint};
  film_drive_result res = {.restarts = d.restarts0};
  d.drive = &res;
  char ferr[1024] = "";
  rec_film_begin(&d.rec);
  if (film_drive(&pr.ph, &o, &dopt, &h, &res, ferr, sizeof ferr)) {
    snprintf(err, len, "%s", ferr);
    goto done;
  }
  rec_film_end(&d.rec);
  if (rec_steps(&d.rec)) {
    const double *last = rec_row(&d.rec, rec_steps(&d.rec) - 1);
    progress(&d, last[S_T], last[S_DT], (int)last[S_ITS], last[S_HMIN], last[S_RCL], 1);
    if (d.tty) fputc('\n', stderr);
  }
  if (res.interrupted) { /* a checkpoint, no summary: the run is not done */
    if (write_run(&d, "interrupted", "stopped by a signal")) {
      snprintf(err, len, "cannot write %s/run.h5", p->dir);
      goto done;
    }
    film_drive_interrupted(&res, c->path, p->dir, err, len);
    rc = MODEL_INTERRUPTED;
    goto done;
  }
  const char *status = res.failed ? "failed" : "done";
  if (frame(&d, res.t) || write_run(&d, status, res.failed ? ferr : NULL) || write_summary(&d, status)) {
    snprintf(err, len, "cannot write the results in %s", p->dir);
    goto done;
  }
  if (res.failed) {
    film_drive_failed(&res, ferr, c->path, p->dir, err, len);
    goto done;
  }
  printf("dewetting 3-D: t_d = %.4g s, r_cl = %.4g um at t = %.4g s, %d steps, %zu nodes, wall %.1f s (film %.1f s)\n",
         d.t_d, rec_last(&d.rec, S_RCL) * 1e6, res.t, d.steps, d.n, rec_wall(&d.rec), rec_wall_film(&d.rec));
  printf("results: %s/run.h5, %s/summary.json\n", p->dir, p->dir);
  rc = 0;
done:
  rec_free(&d.rec);
  film_mesh_free(&d.fm);
  surfop_free(d.op_prev);
  d3_free_frame_meshes(&d);
  filmop_free(&fop);
  elastic_op_free(&eop);
  elastic_setup_free(&pr.lens);
  free(d.xy), free(d.gx), free(d.tri), free(d.outer), free(d.x), free(d.h), free(d.q), free(d.out);
  band_free(&d.bd);
  d3_comove_free(&d);
  free(d.bnode), free(d.ray_rho), free(d.band_pts);
  film_balance_free(&d.bal);
  return rc;
}
