/* thread.c -- model thread: the breakup of a liquid thread entrapped
 * between a soft solid and a rigid flat (thesis 6.1, Fig 6.2) on the 3-D
 * film engine.
 *
 *   film:   Eqs 2.8-2.10 on a uniform grid of the contact plane, periodic
 *           along the thread (y, period Ly), mirror planes at its axis
 *           x = 0 and at x = Lx (film/mesh2d.c film_mesh_grid)
 *   solid:  a half-space (or a layer of thickness H on a rigid base) by its
 *           Fourier symbol (solid/specop.h), pressed onto the flat under
 *           the mean contact pressure p_inf: the gap is set so that the
 *           mean load is p_inf, and volume conservation keeps it so
 *   start:  a straight thread of half-width w and height h_t (default the
 *           tunnel crack's Griffith opening sqrt(8 |S| w / (pi E*)),
 *           ../shared/MODELS-3D.md G.1) in the dry film h_inf (Pi(h_inf) =
 *           p_inf), its edges perturbed by modes of random phase; the
 *           pressure consistent with it (Gz^-1 by the symbol)
 *   solve:  the matrix-free Newton-Krylov solve (film/mfnk.c) under the
 *           film driver (restarts, checkpoints, --resume)
 *
 * Run: wetad run cases/<case>.case [--resume]          (make fig6_2)
 * Out: results/<case>/run.h5 (series; h and P on the axis x = 0; frames of
 *      the whole film x, y, h, P every profile_dt and at the end; /mesh/xy,
 *      /mesh/tri with attributes grid_nx, grid_ny, mirror_x_max_m,
 *      period_y_m), summary.json (breakup time, droplets, wavelength, the
 *      droplets' aspect ratios). */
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
#include "base/summary.h"
#include "base/util.h"
#include "film/driver.h"
#include "film/keys.h"
#include "film/recorder.h"
#include "models/thread/analysis.h"
#include "models/thread/thread.h"
#include "solid/specop.h"

#define HCL 1.5     /* wet where h > 1.5 h* (the contact line of thesis 2.5.1) */

enum { S_T, S_DT, S_ITS, S_HMIN, S_HMAX, S_NDROP, S_SPAN, S_WET, S_ASPMAX, S_ASPMEAN, S_VOL, S_LOAD, S_PMAX, S_MODE,
       S_MAMP, S_SAMP, S_NCOL };
static const char *series_names[S_NCOL] = {"t",          "dt",         "newton",      "h_min",     "h_max",
                                           "n_droplets", "spanning",   "wet_area",    "aspect_max", "aspect_mean",
                                           "volume",     "mean_load",  "P_max",       "width_mode", "width_mode_amp", "section_mode_amp"};
static const char *field_names[4] = {"h", "P", "width", "section"};

typedef struct {
  double Y, nu, Estar, H, w, h_t, p_inf, Lx, Ly, dx, eps, l_cz, prof_dt, checkpoint_s, round_aspect, h_inf;
  int modes, seed, stop_round;
  size_t nx, ny;
  film_phys ph;
  filmts_opts o;
} th_params;

/* ---- the case ------------------------------------------------------------ */

/* h < h* with Pi(h) = p (p > 0), by bisection */
static double dry_film(const film_phys *ph, double p) {
  double lo = 0.2 * ph->hstar, hi = ph->hstar;
  for (int it = 0; it < 200; it++) {
    double mid = 0.5 * (lo + hi), pi, d1, d2;
    film_pi(ph, mid, &pi, &d1, &d2);
    if (pi > p) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

static int read_params(const case_t *c, th_params *pr, char *err, size_t len) {
  memset(pr, 0, sizeof *pr);
  pr->Y = case_num(c, "material", "Y");
  pr->nu = case_num(c, "material", "nu");
  pr->Estar = hertz_estar(pr->Y, pr->nu);
  film_case_read(c, pr->Estar, &pr->ph, &pr->o);
  film_mf_case_read(c, &pr->o);
  pr->H = case_num(c, "thread", "layer");
  pr->w = case_num(c, "thread", "half_width");
  pr->p_inf = case_num(c, "thread", "pressure");
  pr->eps = case_num(c, "thread", "perturbation");
  pr->modes = case_int(c, "thread", "modes");
  pr->seed = case_int(c, "thread", "seed");
  pr->round_aspect = case_num(c, "thread", "round_aspect");
  pr->stop_round = !strcmp(case_str(c, "thread", "stop"), "round");
  pr->prof_dt = case_num(c, "output", "profile_dt");
  pr->checkpoint_s = case_num(c, "output", "checkpoint_s");
  pr->h_t = case_num(c, "thread", "height");
  if (!(pr->h_t > 0)) pr->h_t = sqrt(8 * pr->ph.S * pr->w / (M_PI * pr->Estar)); /* MODELS-3D.md G.1 */
  pr->Lx = case_num(c, "thread", "Lx");
  if (!(pr->Lx > 0)) pr->Lx = 4 * pr->w;
  pr->Ly = case_num(c, "thread", "Ly");
  if (!(pr->Ly > 0)) pr->Ly = 40 * pr->w;
  pr->l_cz = cohesive_length(pr->Estar, pr->ph.S, pr->ph.hstar, pr->ph.n, pr->ph.m);
  pr->dx = case_num(c, "thread", "spacing");
  const case_value *sv = case_get(c, "thread", "spacing");
  if (!(pr->dx > 0)) pr->dx = case_num(c, "thread", "cl_resolution") * pr->l_cz;
  if (!(pr->dx > 0) || !isfinite(pr->dx)) {
    snprintf(err, len, "%s: [thread] spacing: none set and no cohesive zone to derive it from (|S| = 0?)", c->path);
    return -1;
  }
  if (isfinite(pr->l_cz) && pr->dx > 0.5 * pr->l_cz * (1 + 1e-9))
    fprintf(stderr, "wetad: warning: %s:%d: [thread] the grid spacing %.4g nm is coarser than l/2 = %.3g nm, l the "
            "contact line's cohesive zone (E* %.4g MPa, |S| %.3g mN/m): not converged (fig6_2's w = 0.5 um thread: "
            "at l its wavelength came out 14%% shorter and its breakup 27%% earlier than at l/2; l/4 moves them by "
            "-1.6%% and -3.5%%, README)\n", c->path,
            sv->line > 0 ? sv->line : case_get(c, "thread", "cl_resolution")->line, pr->dx * 1e9, 0.5 * pr->l_cz * 1e9,
            pr->Estar / 1e6, pr->ph.S * 1e3);
  pr->nx = (size_t)ceil(pr->Lx / pr->dx - 1e-9) + 1;
  pr->ny = (size_t)ceil(pr->Ly / pr->dx - 1e-9);
  pr->dx = pr->Lx / (double)(pr->nx - 1); /* the spacing that fits the box, at most the asked one */
  if (pr->ny < 8 || pr->nx < 3) {
    snprintf(err, len, "%s: [thread] the box %g x %g um holds too few nodes (%zu x %zu) at spacing %g nm", c->path,
             pr->Lx * 1e6, pr->Ly * 1e6, pr->nx, pr->ny, pr->dx * 1e9);
    return -1;
  }
  /* the film's own kinematics: a fixed gap (set at the start from p_inf) */
  pr->ph.gap_mode = GAP_LINEAR, pr->ph.V = 0;
  pr->h_inf = dry_film(&pr->ph, pr->p_inf);
  if (pr->h_t <= 2 * HCL * pr->ph.hstar) {
    snprintf(err, len, "%s: [thread] the thread's height %g nm is not above 2 x 1.5 h* = %g nm: no liquid thread",
             c->path, pr->h_t * 1e9, 3 * pr->ph.hstar * 1e9);
    return -1;
  }
  return 0;
}

/* ---- the run's state ------------------------------------------------------ */

typedef struct {
  const case_t *c;
  const run_paths *p;
  th_params *pr;
  size_t n, nt, *tri;
  double *xy, *gx;
  film_mesh fm;
  double *x, *h, *q;
  recorder rec;
  film_drive_result *drive;
  filmts_stats fs;
  /* the droplet analysis' scratch */
  int *lab;
  size_t *stack;
  double *uy, *W, *Sec;
  double t_break, mode_break, amp_break, t_round, vol0, prof_next, last_print, wall0, t_op;
  int steps, tty, resumed, restarts0, ndrop_break;
} th;

/* the grid's right triangles (for the contour, the interferogram and
 * ParaView; the periodic strip between y = (ny - 1) dy and Ly is left out) */
static int triangles(th *d) {
  size_t nx = d->pr->nx, ny = d->pr->ny;
  d->nt = 2 * (nx - 1) * (ny - 1);
  d->tri = malloc(3 * d->nt * sizeof *d->tri);
  if (!d->tri) return -1;
  size_t t = 0;
  for (size_t i = 0; i + 1 < nx; i++)
    for (size_t j = 0; j + 1 < ny; j++) {
      size_t a = i * ny + j, b = a + ny, c = b + 1, e = a + 1;
      d->tri[t++] = a, d->tri[t++] = b, d->tri[t++] = c;
      d->tri[t++] = a, d->tri[t++] = c, d->tri[t++] = e;
    }
  return 0;
}

/* the initial thread: h on the nodes (the film's x), its edges at
 * w (1 + eps sum_m cos(2 pi m y / Ly + phase_m) / sqrt(modes / 2)) */
static void initial_thread(const th_params *pr, const double *xy, size_t n, double *h) {
  int M = pr->modes > 0 ? pr->modes : (int)floor(pr->Ly / pr->w);
  double *ph = malloc((size_t)(M > 0 ? M : 1) * sizeof *ph);
  unsigned short xs[3] = {0x330e, (unsigned short)pr->seed, (unsigned short)(pr->seed >> 16)};
  for (int m = 0; ph && m < M; m++) ph[m] = 2 * M_PI * erand48(xs);
  for (size_t i = 0; i < n; i++) {
    double x = xy[2 * i], y = xy[2 * i + 1], pert = 0;
    for (int m = 0; ph && m < M; m++) pert += cos(2 * M_PI * (m + 1) * y / pr->Ly + ph[m]);
    double we = pr->w * (1 + pr->eps * pert / sqrt(0.5 * M)), z = x / we;
    h[i] = pr->h_inf + (z < 1 ? (pr->h_t - pr->h_inf) * sqrt(1 - z * z) : 0);
  }
  free(ph);
}

static int build(th *d, char *err, size_t len) {
  th_params *pr = d->pr;
  size_t nx = pr->nx, ny = pr->ny, n = nx * ny;
  d->n = n;
  d->xy = malloc(2 * n * sizeof *d->xy), d->gx = malloc(n * sizeof *d->gx);
  d->x = malloc(2 * n * sizeof *d->x), d->h = malloc(n * sizeof *d->h), d->q = malloc(n * sizeof *d->q);
  d->lab = malloc(n * sizeof *d->lab);
  d->stack = malloc(n * sizeof *d->stack), d->uy = malloc(n * sizeof *d->uy), d->W = malloc(ny * sizeof *d->W);
  d->Sec = malloc(ny * sizeof *d->Sec);
  double *zero = calloc(n, sizeof *zero);
  int rc = -1;
  if (!d->xy || !d->gx || !d->x || !d->h || !d->q || !d->lab || !d->stack || !d->uy || !d->W || !d->Sec || !zero ||
      triangles(d)) {
    snprintf(err, len, "out of memory (%zu film nodes)", n);
    goto done;
  }
  if (film_mesh_grid(&d->fm, nx, ny, pr->dx, pr->Ly / (double)ny, zero, zero)) {
    snprintf(err, len, "the film grid of %zu x %zu nodes", nx, ny);
    goto done;
  }
  memcpy(d->xy, d->fm.g.x, 2 * n * sizeof *d->xy);
  for (size_t i = 0; i < n; i++) d->gx[i] = d->xy[2 * i];
  double t0 = util_now();
  d->fm.op = surfop_spectral(nx, ny, pr->dx, pr->Ly / (double)ny, pr->Estar, pr->nu, pr->H, err, len);
  d->t_op = util_now() - t0;
  if (!d->fm.op) goto done;
  rc = 0;
done:
  free(zero);
  return rc;
}

/* the consistent start: h from the thread, the gap so that the mean load
 * is p_inf, P = Gz^-1 (h - gap) - Pi(h) */
static void start_state(th *d) {
  const th_params *pr = d->pr;
  size_t n = d->n;
  initial_thread(pr, d->xy, n, d->h);
  double V = 0, A = 0;
  for (size_t i = 0; i < n; i++) V += d->fm.g.a[i] * d->h[i], A += d->fm.g.a[i];
  d->pr->ph.h0 = V / A - specop_discrete(d->fm.op, 0, 0) * pr->p_inf; /* mean(h) - gap = Gd(0) mean(q) */
  for (size_t i = 0; i < n; i++) d->q[i] = d->h[i] - pr->ph.h0;
  specop_solve(d->fm.op, d->q, d->q);
  for (size_t i = 0; i < n; i++) {
    double pi, d1, d2;
    film_pi(&pr->ph, d->h[i], &pi, &d1, &d2);
    d->x[i] = d->h[i] / pr->ph.hstar, d->x[n + i] = (d->q[i] - pi) / pr->ph.P_ref;
  }
}

static thread_grid grid_of(const th *d) {
  return (thread_grid){d->pr->nx, d->pr->ny, d->pr->dx, d->pr->Lx, d->pr->Ly, d->fm.g.a, d->xy};
}

/* the selected wavelength of the run so far (analysis.h) */
static void selected(const th *d, double *lambda, double *sigma) {
  const recorder *r = &d->rec;
  size_t ns = rec_steps(r);
  double *t = malloc((ns ? ns : 1) * sizeof *t), *amp = malloc((ns ? ns : 1) * sizeof *amp);
  unsigned char *span = malloc(ns ? ns : 1);
  const double **W = malloc((ns ? ns : 1) * sizeof *W);
  *lambda = *sigma = NAN;
  if (t && amp && span && W) {
    for (size_t i = 0; i < ns; i++) {
      const double *row = rec_row(r, i);
      t[i] = row[S_T], amp[i] = row[S_SAMP], span[i] = row[S_SPAN] != 0, W[i] = rec_field(r, 3, i);
    }
    thread_selected(t, amp, span, W, ns, d->pr->ny, d->pr->Ly, lambda, sigma);
  }
  free(t), free(amp), free(span), free(W);
}

/* ---- the driver's hooks ------------------------------------------------- */

static int hook_grid(void *ctx, double t, film_mesh **fm, const filmts_factors **sc, const filmts_motion **mv,
                     double **x, char *err, size_t len) {
  th *d = ctx;
  (void)t, (void)err, (void)len;
  *fm = &d->fm, *sc = NULL, *mv = NULL, *x = d->x;
  return 0;
}

static int hook_regrid(void *ctx, double t, const double *x, char *err, size_t len) {
  (void)ctx, (void)x;
  snprintf(err, len, "the thread's grid does not regrid (t = %g s)", t);
  return -1;
}

static void progress(th *d, double t, double dt, int its, const thread_drops *dr, int force) {
  double now = util_now();
  if (!force && now - d->last_print < (d->tty ? 0.2 : 5.0)) return;
  d->last_print = now;
  double gm = filmts_gmres_per_solve(&d->fs);
  fprintf(stderr, "%st = %9.4f s  dt = %8.2e s  step %6d  newton %2d  gmres %5.1f  %s  droplets %3d  aspect %5.2f%s",
          d->tty ? "\r" : "", t, dt, d->steps, its, gm, dr->spanning ? "thread" : "broken", dr->ndrop,
          dr->asp_max, d->tty ? "\033[K" : "\n");
  fflush(stderr);
}

static int frame(th *d, double t) {
  size_t n = d->n;
  double *y = malloc(n * sizeof *y), *P = malloc(n * sizeof *P);
  int rc = -1;
  if (y && P) {
    for (size_t i = 0; i < n; i++) y[i] = d->xy[2 * i + 1], P[i] = d->pr->ph.P_ref * d->x[n + i];
    const double *a[3] = {y, d->h, P};
    rc = rec_frame(&d->rec.prof, t, d->gx, n, a);
  }
  free(y), free(P);
  return rc;
}

/* the run's stop: t_end (the driver's), or with stop = round once the
 * thread has broken and every droplet's footprint is round */
static int stop_reached(const th *d, const double *row) {
  return d->pr->stop_round && !row[S_SPAN] && row[S_NDROP] > 0 && row[S_ASPMAX] <= d->pr->round_aspect;
}

static int hook_step(void *ctx, int step, double t, double dt, int its, const double *x, film_action *act) {
  th *d = ctx;
  const th_params *pr = d->pr;
  size_t n = d->n;
  if (x != d->x) memcpy(d->x, x, 2 * n * sizeof *x);
  if (rec_set_state(&d->rec, d->gx, n, x)) return -1;
  if (step == 0 && rec_steps(&d->rec) > 0) return 0; /* resumed: already stored */
  double hmin = INFINITY, hmax = 0, Pmax = -INFINITY, V = 0, A = 0, Q = 0;
  film_load(&d->fm, &pr->ph, x, d->q);
  for (size_t i = 0; i < n; i++) {
    d->h[i] = pr->ph.hstar * x[i];
    hmin = fmin(hmin, d->h[i]), hmax = fmax(hmax, d->h[i]), Pmax = fmax(Pmax, pr->ph.P_ref * x[n + i]);
    V += d->fm.g.a[i] * d->h[i], A += d->fm.g.a[i], Q += d->fm.g.a[i] * d->q[i];
  }
  thread_grid tg = grid_of(d);
  thread_drops dr = thread_droplets(&tg, d->h, HCL * pr->ph.hstar, d->lab, d->stack, d->uy);
  thread_width(&tg, d->h, HCL * pr->ph.hstar, d->W);
  int mode;
  double amp;
  thread_width_mode(d->W, pr->ny, &mode, &amp);
  thread_section(&tg, d->h, pr->h_inf, d->Sec);
  int smode;
  double samp;
  thread_width_mode(d->Sec, pr->ny, &smode, &samp);
  double row[S_NCOL] = {t,      dt, its,   hmin, hmax, dr.ndrop, dr.spanning, dr.wet, dr.asp_max, dr.asp_mean,
                        V, Q / A, Pmax, mode, amp, samp};
  size_t ny = pr->ny;
  double *Po = malloc(ny * sizeof *Po);
  if (!Po) return -1;
  for (size_t j = 0; j < ny; j++) Po[j] = pr->ph.P_ref * x[n + j];
  const double *fields[4] = {d->h, Po, d->W, d->Sec}; /* the axis: nodes 0 .. ny - 1; W, the section along it */
  int rc = rec_push(&d->rec, row, fields);
  free(Po);
  if (rc) return -1;
  if (step > 0) d->steps++;
  if (isnan(d->t_break) && !dr.spanning && dr.ndrop > 0) { /* the breakup: the mode of the last spanning step */
    d->t_break = t, d->ndrop_break = dr.ndrop;
    size_t k = rec_steps(&d->rec);
    const double *prev = k >= 2 ? rec_row(&d->rec, k - 2) : row;
    d->mode_break = prev[S_MODE], d->amp_break = prev[S_MAMP];
  }
  int stop = stop_reached(d, row);
  if (stop && isnan(d->t_round)) d->t_round = t;
  if (pr->prof_dt > 0 && t >= d->prof_next) {
    if (frame(d, t)) return -1;
    while (d->prof_next <= t) d->prof_next += pr->prof_dt;
  }
  *act = stop ? FILM_STOP : FILM_GO;
  progress(d, t, dt, its, &dr, 0);
  return 0;
}

/* ---- run.h5 ------------------------------------------------------------------ */

typedef struct {
  const th *d;
  const char *status, *message;
} run_attrs;

static int write_attrs(hid_t file, void *ctx) {
  const run_attrs *a = ctx;
  const th *d = a->d;
  const th_params *pr = d->pr;
  int rc = h5out_provenance(file, d->c);
  rc |= h5out_attr_string(file, "status", a->status);
  rc |= h5out_attr_string(file, "message", a->message ? a->message : "");
  rc |= h5out_attr_double(file, "E_star_Pa", pr->Estar);
  rc |= h5out_attr_double(file, "disjoining_C_Pa", pr->ph.C);
  rc |= h5out_attr_double(file, "cohesive_zone_m", pr->l_cz);
  rc |= h5out_attr_double(file, "gap_m", pr->ph.h0);
  rc |= h5out_attr_double(file, "h_inf_m", pr->h_inf);
  rc |= h5out_attr_double(file, "h_star_m", pr->ph.hstar);
  rc |= h5out_attr_double(file, "thread_height_m", pr->h_t);
  rc |= rec_write_counters(file, &d->fs, d->drive ? d->drive->restarts : 0, d->prof_next);
  rc |= h5out_attr_double(file, "volume0_m3", d->vol0);
  rc |= h5out_attr_double(file, "t_break_s", d->t_break);
  rc |= h5out_attr_double(file, "mode_break", d->mode_break);
  rc |= h5out_attr_double(file, "mode_amp_break", d->amp_break);
  rc |= h5out_attr_double(file, "ndrop_break", d->ndrop_break);
  rc |= h5out_attr_double(file, "t_round_s", d->t_round);
  hid_t g = rec_write_mesh(file, d->n, d->xy, d->nt, d->tri);
  if (g < 0) return -1;
  rc |= h5out_attr_double(g, "grid_nx", (double)pr->nx);
  rc |= h5out_attr_double(g, "grid_ny", (double)pr->ny);
  rc |= h5out_attr_double(g, "mirror_x_max_m", pr->Lx); /* the interferogram folds the plane into the box */
  rc |= h5out_attr_double(g, "period_y_m", pr->Ly);
  H5Gclose(g);
  return rc;
}

static int write_run(const th *d, const char *status, const char *message) {
  char path[4200];
  util_path(path, sizeof path, "%s/run.h5", d->p->dir);
  run_attrs a = {d, status, message};
  return rec_write(&d->rec, path, write_attrs, &a);
}

static int hook_checkpoint(void *ctx) { return write_run(ctx, "running", NULL); }

/* summary.json; *lam, *sigma: the selected wavelength and its growth rate (for the closing line) */
static int write_summary(const th *d, const char *status, double *lam, double *sigma) {
  const th_params *pr = d->pr;
  json_t *j = summary_new(d->c, status);
  if (!j) return -1;
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  double W = 2 * pr->w;
  selected(d, lam, sigma);
  double ndrop = rec_last(&d->rec, S_NDROP), V1 = rec_last(&d->rec, S_VOL), broken = !isnan(d->t_break);
  summary_num(j, "thread_width_m", W);
  summary_num(j, "thread_height_m", pr->h_t);
  summary_num(j, "breakup_time_s", d->t_break);
  summary_num(j, "n_droplets", broken ? ndrop : 0);
  summary_num(j, "n_droplets_at_breakup", broken ? d->ndrop_break : 0);
  summary_num(j, "wavelength_m", *lam);
  summary_num(j, "wavelength_over_width", *lam / W);
  summary_num(j, "growth_rate_max_per_s", *sigma);
  summary_num(j, "wavelength_at_breakup_m", d->mode_break > 0 ? pr->Ly / d->mode_break : NAN);
  summary_num(j, "width_mode_at_breakup", d->mode_break);
  summary_num(j, "width_mode_amplitude_at_breakup", d->amp_break);
  summary_num(j, "drop_spacing_m", ndrop > 0 && broken ? pr->Ly / ndrop : NAN);
  summary_num(j, "aspect_ratio_max_end", broken ? rec_last(&d->rec, S_ASPMAX) : NAN);
  summary_num(j, "aspect_ratio_mean_end", broken ? rec_last(&d->rec, S_ASPMEAN) : NAN);
  summary_num(j, "mean_load_change_rel", rec_last(&d->rec, S_LOAD) / rec_row(&d->rec, 0)[S_LOAD] - 1);
  summary_num(j, "round_time_s", d->t_round);
  summary_num(j, "volume_change_rel", (V1 - d->vol0) / d->vol0);
  summary_num(j, "elastocapillary_length_m", pr->ph.S / pr->Estar);
  summary_num(j, "width_over_elastocapillary", W / (pr->ph.S / pr->Estar));
  summary_num(j, "cohesive_zone_m", pr->l_cz);
  summary_num(j, "grid_spacing_m", pr->dx);
  summary_num(j, "box_Lx_m", pr->Lx);
  summary_num(j, "box_Ly_m", pr->Ly);
  summary_num(j, "contact_pressure_Pa", pr->p_inf);
  summary_num(j, "h_inf_m", pr->h_inf);
  summary_num(j, "t_end_s", rec_last(&d->rec, S_T));
  summary_num(j, "film_nodes", (double)d->n);
  summary_num(j, "steps", d->steps);
  summary_num(j, "gmres_per_solve", filmts_gmres_per_solve(&d->fs));
  summary_num(j, "wall_operator_s", d->t_op);
  summary_num(j, "wall_film_s", rec_wall_film(&d->rec)); /* over every run of a resumed case */
  summary_num(j, "wall_s", rec_wall(&d->rec));
  summary_num(j, "peak_rss_bytes", (double)ru.ru_maxrss * 1024.0);
  json_object_set_new(j, "solid", json_string(pr->H > 0 ? "layer on a rigid base" : "half-space"));
  return summary_write(j, d->p->dir);
}

/* ---- the run ---------------------------------------------------------- */

static int resume_run(th *d, filmts_opts *o, double *last_dt, char *err, size_t len) {
  char path[4200];
  util_path(path, sizeof path, "%s/run.h5", d->p->dir);
  if (rec_resume_fixed(&d->rec, path, d->gx, d->n, 1e-12 * d->pr->Lx, S_T, S_DT, d->x, o, last_dt, err, len))
    return -1;
  for (size_t i = 0; i < d->n; i++) d->h[i] = d->pr->ph.hstar * d->x[i];
  size_t ns = rec_steps(&d->rec);
  d->steps = (int)ns - 1;
  d->resumed = 1;
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  double v[5];
  const char *names[5] = {"volume0_m3", "t_break_s", "mode_break", "mode_amp_break", "gap_m"};
  int ok = f >= 0 && !rec_read_counters(f, &d->fs, &d->restarts0, &d->prof_next);
  for (int k = 0; ok && k < 5; k++) ok = !h5in_attr_double(f, names[k], &v[k]);
  double nb = 0, tr = NAN;
  ok = ok && !h5in_attr_double(f, "ndrop_break", &nb) && !h5in_attr_double(f, "t_round_s", &tr);
  if (f >= 0) H5Fclose(f);
  if (!ok) {
    snprintf(err, len, "%s: not a checkpoint of model thread (attributes missing)", path);
    return -1;
  }
  d->vol0 = v[0], d->t_break = v[1], d->mode_break = v[2];
  d->amp_break = v[3], d->pr->ph.h0 = v[4], d->ndrop_break = (int)nb, d->t_round = tr;
  if (stop_reached(d, rec_row(&d->rec, ns - 1))) o->t_end = o->t0;
  int exact = rec_resume_opts(&d->rec, o);
  fprintf(stderr, "wetad: resuming at t = %.6g s (step %d; %s)\n", o->t0, d->steps,
          exact ? "the integrator's history kept: as if not stopped" : "no integrator history: BDF2 restarts");
  return 0;
}

int model_thread_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len) {
  th_params pr;
  if (read_params(c, &pr, err, len)) return -1;
  th d = {.c = c, .p = p, .pr = &pr, .t_break = NAN, .t_round = NAN, .mode_break = NAN, .amp_break = NAN, .wall0 = util_now(), .tty = isatty(2)};
  int rc = -1;
  if (util_mkdirs(p->dir)) {
    snprintf(err, len, "cannot create %s", p->dir);
    goto done;
  }
  if (build(&d, err, len)) goto done;
  double *yo = malloc(pr.ny * sizeof *yo);
  if (!yo) goto oom;
  for (size_t j = 0; j < pr.ny; j++) yo[j] = d.xy[2 * j + 1];
  if (rec_init(&d.rec, S_NCOL, series_names, pr.ny, yo, 4, field_names)) {
    free(yo);
    goto oom;
  }
  free(yo);
  d.rec.clock.start = d.wall0;
  d.rec.prof.k = 4, d.rec.prof.names[0] = "x", d.rec.prof.names[1] = "y", d.rec.prof.names[2] = "h";
  d.rec.prof.names[3] = "P";
  filmts_opts o = pr.o;

  o.stats = &d.fs;
  o.hist = &d.rec.hist;
  film_drive_opts dopt = {pr.checkpoint_s, 3, 100, NAN, d.tty, 0, 0};
  if (resume) {
    if (resume_run(&d, &o, &dopt.last_dt, err, len)) goto done;
  } else {
    start_state(&d);
    d.vol0 = 0;
    for (size_t i = 0; i < d.n; i++) d.vol0 += d.fm.g.a[i] * d.h[i];
  }
  fprintf(stderr, "wetad: thread of width %.3g um, height %.3g nm in a %.3g x %.3g um box: %zu x %zu nodes at %.3g nm "
          "(cohesive zone %.3g nm), h_inf %.3g nm, spectral operator in %.2f s\n", 2 * pr.w * 1e6, pr.h_t * 1e9,
          pr.Lx * 1e6, pr.Ly * 1e6, pr.nx, pr.ny, pr.dx * 1e9, pr.l_cz * 1e9, pr.h_inf * 1e9, d.t_op);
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
    thread_drops dr = {(int)last[S_NDROP], (int)last[S_SPAN], last[S_WET], last[S_ASPMAX], last[S_ASPMEAN]};
    progress(&d, last[S_T], last[S_DT], (int)last[S_ITS], &dr, 1);
    if (d.tty) fputc('\n', stderr);
  }
  if (res.interrupted) {
    if (write_run(&d, "interrupted", "stopped by a signal")) {
      snprintf(err, len, "cannot write %s/run.h5", p->dir);
      goto done;
    }
    film_drive_interrupted(&res, c->path, p->dir, err, len);
    rc = MODEL_INTERRUPTED;
    goto done;
  }
  const char *status = res.failed ? "failed" : "done";
  double lam, sigma;
  if (frame(&d, res.t) || write_run(&d, status, res.failed ? ferr : NULL) ||
      write_summary(&d, status, &lam, &sigma)) {
    snprintf(err, len, "cannot write the results in %s", p->dir);
    goto done;
  }
  if (res.failed) {
    film_drive_failed(&res, ferr, c->path, p->dir, err, len);
    goto done;
  }
  printf("thread: width %.3g um, selected wavelength %.3g um (growing at %.3g s^-1), breakup at t = %.4g s, %g droplets "
         "at t_end %.4g s, %d steps, %zu nodes, wall %.1f s\n", 2 * pr.w * 1e6, lam * 1e6, sigma, d.t_break,
         rec_last(&d.rec, S_NDROP), res.t, d.steps, d.n, rec_wall(&d.rec));
  printf("results: %s/run.h5, %s/summary.json\n", p->dir, p->dir);
  rc = 0;
  goto done;
oom:
  snprintf(err, len, "out of memory");
done:
  rec_free(&d.rec);
  film_mesh_free(&d.fm);
  free(d.xy), free(d.gx), free(d.tri), free(d.x), free(d.h), free(d.q);
  free(d.lab), free(d.stack), free(d.uy), free(d.W), free(d.Sec);
  return rc;
}
