/* comove3d.c -- model dewetting_3d's co-moving band ([film_mesh]
 * band_comove = on; README, "The co-moving band").  On the fixed band a
 * step is a node passage: the line crosses a layer of ~l/2 a step (axi3d:
 * 0.46 cohesive zones of travel a step, Newton failing from r_cl ~ 13 um).
 * Here, between remeshes, every rung's line is shifted along its normal
 * (film/band.h band_move: the core rigid, the layers beyond it stretched or
 * squeezed, the seam with gmsh's triangles fixed) so that at the end of
 * each step it sits where the line is predicted to be: the line's offset
 * along the rung at the last accepted state plus its speed there (from the
 * rays of the last accepted states, rung_speed) times dt.  The nodes follow their chords over
 * the step (filmts.h filmts_motion); the solver's sweep rates keep the
 * volume and a uniform film exactly (film/sweep.h).  At every new geometry
 * the film, its gap and defect and the operator are those of the nodes'
 * positions: the H-matrix keeps its blocks between the nodes off the band
 * (their hats unchanged; solid/trisurf.h surfop_trisurf_part).  A new band
 * is due when a rung has moved 0.3 of the blend its shift squeezes (the
 * layers between the core and the band's edge, compressed there to 0.7 of
 * their spacing; the blends reach 4 core half-widths, band_opts.blend) or
 * 0.6 of the one it stretches (to 1.6), when two neighbouring rungs' shifts
 * differ by more than one core spacing (the shear), or when the line has
 * left the middle of the moved core (0.6 of its half-width). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util.h"
#include "models/dewet3d/dewet3d_int.h"

#define CM_SQUEEZE 0.3 /* a new band once a rung moved this fraction of the blend it squeezes */
#define CM_STRETCH 0.6 /* ... or of the one it stretches */
#define CM_SHEAR 1.0   /* ... or two neighbouring rungs' shifts differ by this many core spacings */
#define CM_CORE 0.6    /* ... or the line left this fraction of the moved core's half-width */
#define CM_REACH 0.5   /* a step's predicted travel at most this fraction of the core's half-width */

/* rung j's shift at time t on the current step's path */
static double shift_at(const d3 *d, size_t j, double t) { return d->cm_d[j] + (t - d->cm_t0) * d->cm_rate[j]; }

double d3_comove_shift(const d3 *d, size_t j) { return shift_at(d, j, d->cm_tgeo); }

/* the blends: the layers between the core and the band's edge, inward and outward */
static void blends(const band *b, double *in, double *out) {
  *in = -b->w_in - b->s[0], *out = b->s[b->nl - 1] - b->w_out;
}

/* the nodes at t: the band moved, the film and operator rebuilt on it */
static int geometry(void *ctx, double t, const film_mesh **fm) {
  d3 *d = ctx;
  *fm = &d->fm;
  if (t == d->cm_tgeo) return 0;
  const band *b = &d->bd;
  size_t np = b->np, nb = np * b->nl;
  double w0 = util_now(), *dj = malloc(np * sizeof *dj);
  char err[1024];
  if (!dj) return -1;
  for (size_t j = 0; j < np; j++) dj[j] = shift_at(d, j, t);
  int bad = band_move(b, dj, d->cm_xy);
  free(dj);
  if (bad) {
    fprintf(stderr, "%swetad: t = %.9g s: the co-moving band cannot shift its lines that far (a layer would fold)\n",
            d->tty ? "\r\033[K" : "", t);
    return -1;
  }
  for (size_t k = 0; k < nb; k++) {
    size_t i = d->bnode[k];
    d->xy[2 * i] = d->cm_xy[2 * k], d->xy[2 * i + 1] = d->cm_xy[2 * k + 1];
  }
  d->op_prev = d->fm.op; /* its blocks off the band are the new one's (d3_film) */
  d->fm.op = NULL;
  film_mesh_free(&d->fm);
  if (d3_film(d, err, sizeof err) || film_ale_init(&d->fm)) {
    fprintf(stderr, "%swetad: t = %.9g s: the co-moving band's film: %s\n", d->tty ? "\r\033[K" : "", t, err);
    return -1;
  }
  memcpy(d->fm.ale.abar, d->cm_abar, d->n * sizeof *d->cm_abar);
  d->cm_tgeo = t, d->cm_builds++;
  d->t_geo += util_now() - w0;
  return 0;
}

void d3_rays_push(d3 *d, double t, const double *rho) {
  if (!d->ray_rho && !(d->ray_rho = malloc(RAY_HIST * BAND_RAYS * sizeof *d->ray_rho))) return;
  if (d->ray_n && t <= d->ray_t[d->ray_head]) return; /* (a stretch's first state is accepted twice) */
  d->ray_head = (d->ray_head + 1) % RAY_HIST;
  d->ray_t[d->ray_head] = t;
  memcpy(d->ray_rho + (size_t)d->ray_head * BAND_RAYS, rho, BAND_RAYS * sizeof *rho);
  if (d->ray_n < RAY_HIST) d->ray_n++;
}

/* the line's radius at angle psi about the centre in the ray state a */
static double ray_at(const d3 *d, int a, double psi) {
  double f = psi / d->pr->psi1 * (BAND_RAYS - 1);
  f = fmax(0, fmin(BAND_RAYS - 1, f));
  size_t k = (size_t)f;
  if (k >= BAND_RAYS - 1) k = BAND_RAYS - 2;
  const double *r = d->ray_rho + (size_t)a * BAND_RAYS;
  return r[k] + (f - (double)k) * (r[k + 1] - r[k]);
}

/* rung j's line speed along its normal: the ray radius's change at its
 * angle from the newest state back to the last one the line had moved at
 * least two of the core's spacings from (or the oldest kept): a baseline
 * that the line's relaxation after a remesh, and the tiny steps of a
 * restart, do not turn into noise; 0 without two states */
static double rung_speed(const d3 *d, size_t j) {
  const band *b = &d->bd;
  if (d->ray_n < 2) return 0;
  double px = b->line[2 * j] - b->cx, py = b->line[2 * j + 1] - b->cy, psi = atan2(py, px);
  if (psi < 0 && d->pr->psi1 > M_PI - 1e-9) psi += 2 * M_PI;
  int h = d->ray_head, a = h;
  double r1 = ray_at(d, h, psi), r0 = r1, t0 = d->ray_t[h];
  for (int m = 1; m < d->ray_n; m++) {
    a = (h - m + RAY_HIST) % RAY_HIST;
    r0 = ray_at(d, a, psi), t0 = d->ray_t[a];
    if (fabs(r1 - r0) >= 2 * b->s[b->kline + 1]) break;
  }
  if (!(d->ray_t[h] > t0)) return 0;
  double c = (cos(psi) * b->nrm[2 * j] + sin(psi) * b->nrm[2 * j + 1]);
  return (r1 - r0) / (d->ray_t[h] - t0) * c;
}

/* the paths over the step from t of size dt: each rung's line moves at the
 * line's speed v there, plus its lag behind the line (the rung's crossing
 * less its shift) over the time the line takes to cross the core's
 * half-width (so never faster than 2 |v|; a lag with a line at rest stays) */
static int prestep(void *ctx, double t, double dt, const double *x) {
  d3 *d = ctx;
  const band *b = &d->bd;
  (void)x;
  double reach = CM_REACH * fmin(b->w_in, b->w_out), in, out;
  blends(b, &in, &out);
  for (size_t j = 0; j < b->np; j++) {
    double d0 = shift_at(d, j, t), v = rung_speed(d, j), L = d->cm_L[j], lag = isfinite(L) ? L - d0 : 0;
    double rate = v + lag * fabs(v) / (lag > 0 ? b->w_out : b->w_in);
    double e = d0 + fmax(-reach, fmin(reach, rate * dt));
    e = fmax(-0.8 * in, fmin(0.8 * out, e)); /* 0.8 of the blend it squeezes: band_move refuses at 0.9 */
    d->cm_d[j] = d0, d->cm_rate[j] = (e - d0) / dt;
  }
  d->cm_t0 = t;
  return 0;
}

/* the line's offset (h = 1.5 h*, dry to wet outward) along rung j from the
 * band's built line, at the nodes' current positions: the crossing nearest
 * the rung's moved line; NAN if there is none */
static double rung_line(const d3 *d, size_t j) {
  const band *b = &d->bd;
  size_t nl = b->nl;
  const double *p = b->line + 2 * j, *nv = b->nrm + 2 * j;
  double hc = HCL * d->pr->ph.hstar, best = NAN, d0 = d3_comove_shift(d, j), op = 0, hp = 0;
  for (size_t k = 0; k < nl; k++) {
    size_t i = d->bnode[j * nl + k];
    double o = (d->xy[2 * i] - p[0]) * nv[0] + (d->xy[2 * i + 1] - p[1]) * nv[1], h = d->h[i];
    if (k && hp < hc && h >= hc) {
      double L = op + (hc - hp) / (h - hp) * (o - op);
      if (!isfinite(best) || fabs(L - d0) < fabs(best - d0)) best = L;
    }
    op = o, hp = h;
  }
  return best;
}

void d3_comove_accept(d3 *d) {
  if (!d->comove) return;
  const band *b = &d->bd;
  for (size_t j = 0; j < b->np; j++) {
    double L = d->cm_L[j] = rung_line(d, j), s = d3_comove_shift(d, j);
    d->cm_shift_max = fmax(d->cm_shift_max, fabs(s));
    if (isfinite(L)) d->cm_lag_max = fmax(d->cm_lag_max, fabs(L - s) / (L > s ? b->w_out : b->w_in));
  }
}

int d3_comove_due(const d3 *d) {
  if (!d->comove) return 0;
  const band *b = &d->bd;
  /* the shifts' limits outward and inward: CM_SQUEEZE of the blend a shift
   * compresses and CM_STRETCH of the one it stretches */
  double in, out;
  blends(b, &in, &out);
  double up = fmin(CM_SQUEEZE * out, CM_STRETCH * in), dn = fmin(CM_SQUEEZE * in, CM_STRETCH * out);
  for (size_t j = 0; j < b->np; j++) {
    double s = d3_comove_shift(d, j), L = d->cm_L[j];
    if (s > up || -s > dn || !isfinite(L)) return 1;
    /* sheared quads: their Delaunay diagonal (exactly zero weight on the
     * band's trapezoids) turns negative, the scheme stops being monotone;
     * at 6 spacings between neighbours tests/d3_cm.case grew a wet finger
     * into the dry spot and rebuilt its band at every step */
    if (j + 1 < b->np && fabs(d3_comove_shift(d, j + 1) - s) > CM_SHEAR * b->s[b->kline + 1]) return 1;
    if (L - s > CM_CORE * b->w_out || s - L > CM_CORE * b->w_in) return 1;
  }
  return 0;
}

void d3_comove_free(d3 *d) {
  free(d->cm_d), free(d->cm_rate), free(d->cm_L), free(d->cm_abar), free(d->cm_xy);
  d->cm_d = d->cm_rate = d->cm_L = d->cm_abar = d->cm_xy = NULL;
  d->comove = 0;
}

int d3_comove_start(d3 *d, double t, const filmts_motion **mv, char *err, size_t len) {
  const band *b = &d->bd;
  *mv = NULL;
  /* the first band (from the nucleation mesh) stays: its transferred line
   * relaxes over its first steps (on tests/d3_band.case up to 0.54 um off
   * the line it was built round, 1.1 core half-widths) */
  if (!d->pr->band_comove || !b->np || (d->remeshes < 2 && !d->cm_d)) return 0;
  size_t np = b->np, n = d->n;
  double *rd = d->cm_d, *ra = d->cm_abar; /* a resumed band's shifts and reference areas (d3_resume_band) */
  d->cm_d = NULL, d->cm_abar = NULL;
  d3_comove_free(d);
  d->cm_d = rd ? rd : calloc(np, sizeof *d->cm_d);
  d->cm_abar = ra ? ra : malloc(n * sizeof *d->cm_abar);
  d->cm_rate = calloc(np, sizeof *d->cm_rate), d->cm_L = malloc(np * sizeof *d->cm_L);
  d->cm_xy = malloc(2 * np * b->nl * sizeof *d->cm_xy);
  if (!d->cm_d || !d->cm_abar || !d->cm_rate || !d->cm_L || !d->cm_xy || film_ale_init(&d->fm)) {
    d3_comove_free(d);
    snprintf(err, len, "out of memory (the co-moving band)");
    return -1;
  }
  if (ra) memcpy(d->fm.ale.abar, ra, n * sizeof *ra); /* x is then the resumed run's state */
  else memcpy(d->cm_abar, d->fm.ale.abar, n * sizeof *ra); /* x is h / h* now */
  d->cm_t0 = d->cm_tgeo = t;
  d->comove = 1;
  film_thickness(&d->fm, d->x, d->pr->ph.hstar, d->h);
  d3_comove_accept(d);
  d->mv = (filmts_motion){.ctx = d, .prestep = prestep, .geometry = geometry};
  *mv = &d->mv;
  return 0;
}
