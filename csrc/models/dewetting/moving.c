/* moving.c -- model dewetting_axi on co-moving nodes: the plumbing between
 * the motion policy (comove.h), the film's ALE form (film.h, film_ale) and
 * the solver's motion hooks (filmts.h, filmts_motion). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "models/dewetting/dewet_int.h"

void dewet_moving_free(dewet *d) {
  comove_free(&d->cm);
  free(d->abar), free(d->rf), free(d->Uf), free(d->xg), free(d->bal_x);
  d->abar = d->rf = d->Uf = d->xg = d->bal_x = NULL;
}

int dewet_balance_step(dewet *d, int step, double t, const double *x) {
  if (d->pr->o.scheme != FILMTS_BEULER) return 0;
  size_t N = 2 * d->ng;
  const film_phys *ph = &d->pr->ph;
  if (step == 0) {
    free(d->bal_x);
    d->bal_x = malloc(N * sizeof *d->bal_x);
    if (!d->bal_x) return -1;
    d->bal_V0 = film_volume(&d->fm, ph, x), d->bal_out = 0;
  } else if (d->bal_x && t > d->bal_t) {
    double dt = t - d->bal_t, *xd = malloc(N * sizeof *xd);
    if (!xd) return -1;
    for (size_t i = 0; i < N; i++) xd[i] = (x[i] - d->bal_x[i]) / dt;
    d->bal_out += dt * film_outflow(&d->fm, ph, t, x, xd);
    free(xd);
    double V = film_volume(&d->fm, ph, x), b = (d->bal_V0 - V - d->bal_out) / d->bal_V0;
    if (fabs(b) > d->bal_max) d->bal_max = fabs(b);
  }
  if (d->bal_x) memcpy(d->bal_x, x, N * sizeof *x);
  d->bal_t = t;
  return 0;
}

/* the faces' radii and tangential displacement of the accepted state x */
static void faces(dewet *d, double t, const double *x) {
  if (!d->fm.op || !d->fm.op->apply_t) return;
  film_load(&d->fm, &d->pr->ph, x, d->q);
  film_face_radii(&d->fm, d->rf);
  d->fm.op->apply_t(d->fm.op, d->q, d->Uf);
  d->t_acc = t;
}

/* the film at t: positions, operators, gap shape and topography there, the
 * reference areas and the last accepted state's tangential displacement
 * at the faces' positions (the sweep rates and the Schur factors are the
 * solver's: filmts.h) */
static int geometry(void *ctx, double t, const film_mesh **fm) {
  dewet *d = ctx;
  size_t ng = d->ng;
  char err[1024];
  comove_positions(&d->cm, t, d->g, NULL);
  int rc = dewet_build_film(d, 0, err, sizeof err) || film_ale_init(&d->fm);
  if (rc) fprintf(stderr, "wetad: co-moving film at t = %.9g s: %s\n", t, err);
  if (!rc) {
    memcpy(d->fm.ale.abar, d->abar, ng * sizeof *d->abar);
    film_ale_prev_axi(&d->fm, d->rf, d->Uf, ng - 1, d->t_acc);
    *fm = &d->fm;
  }
  return rc;
}

/* the line at the last recorded step and its speed over the last K
 * recorded steps (a resolved line moves smoothly; under-resolved, it
 * jitters on the node spacing and the nodes follow its mean motion) */
#define SPEED_STEPS 3
static void line_speed(const dewet *d, double *rcl, double *v) {
  size_t k = rec_steps(&d->rec), k0 = k > SPEED_STEPS ? k - 1 - SPEED_STEPS : 0;
  *rcl = k ? rec_row(&d->rec, k - 1)[S_RCL] : NAN;
  *v = NAN;
  if (k >= 2) {
    const double *a = rec_row(&d->rec, k0), *b = rec_row(&d->rec, k - 1);
    if (b[S_T] > a[S_T] && isfinite(a[S_RCL])) *v = (b[S_RCL] - a[S_RCL]) / (b[S_T] - a[S_T]);
  }
}

static int prestep(void *ctx, double t, double dt, const double *x) {
  dewet *d = ctx;
  (void)x;
  double rcl, v;
  line_speed(d, &rcl, &v);
  comove_prestep(&d->cm, t, dt, rcl, v);
  return 0;
}

int dewet_moving_start(dewet *d, double t, double rcl, const filmts_motion **mv, char *err, size_t len) {
  const dewet_grid_opts *go = &d->pr->grid;
  size_t ng = d->ng;
  *mv = NULL;
  d->cm.on = 0;
  /* one contact line, no other fine window (a watch, the defect, a rough
   * pattern stay in the lab frame: those stretches run on fixed nodes) */
  /* and a line with room inside: near the axis (r_cl < 5 cl_window) the
   * dry ramp would be rebuilt every fraction of a micron, each rebuild
   * interpolating the film: the line starts on fixed nodes */
  if (!d->pr->comoving || !isfinite(rcl) || !d->gp.dry || d->islands > 0 || rcl < 5 * go->W) return 0;
  /* the pattern: the line's window and, outside, the margin over which the
   * spacing grows to dr; the ramps end at the axis and R_out or at the
   * graded margin of the nearest fixed window (a watch stays put) */
  /* (the outer ramp ends a node before R_out: the outflow face stays put) */
  double margin = (go->dr - go->dr_cl) / (go->growth - 1), lo = 0, hi = d->g[ng - 2];
  int own = 0;
  for (size_t k = 0; k < d->gp.nfine; k++) {
    double wl = d->gp.fine[2 * k], wh = d->gp.fine[2 * k + 1];
    if (rcl >= wl && rcl <= wh) own = 1;
    else if (wh < rcl) lo = fmax(lo, wh + margin);
    else hi = fmin(hi, wl - margin);
  }
  if (!own || comove_start(&d->cm, d->g, ng, rcl, go->W, go->W + margin, lo, hi, t)) {
    if (own) goto oom;
    return 0;
  }
  if (!d->cm.on) return 0;
  free(d->abar), free(d->rf), free(d->Uf), free(d->xg);
  d->abar = malloc(ng * sizeof *d->abar);
  d->rf = malloc(ng * sizeof *d->rf);
  d->Uf = calloc(ng, sizeof *d->Uf);
  d->xg = malloc(2 * ng * sizeof *d->xg);
  if (!d->abar || !d->rf || !d->Uf || !d->xg || film_ale_init(&d->fm)) goto oom;
  memcpy(d->abar, d->fm.g.a, ng * sizeof *d->abar);
  film_face_radii(&d->fm, d->rf);
  d->t_acc = t;
  faces(d, t, d->x); /* x is h / h* here: the reference areas are the current ones */
  film_ale_prev_axi(&d->fm, d->rf, d->Uf, ng - 1, t);
  d->motion = (filmts_motion){.ctx = d, .prestep = prestep, .geometry = geometry};
  *mv = &d->motion;
  return 0;
oom:
  snprintf(err, len, "out of memory (co-moving film of %zu nodes)", ng);
  return -1;
}

void dewet_moving_lattice(dewet *d) {
  if (!d->cm.on) return;
  size_t k = rec_steps(&d->rec);
  double rcl = k ? rec_row(&d->rec, k - 1)[S_RCL] : NAN, s = d->pr->grid.dr_cl;
  if (!isfinite(rcl)) return;
  /* the co-moving nodes round the line: a translated piece of the lattice */
  size_t i = 0;
  for (size_t j = 1; j < d->ng; j++)
    if (fabs(d->g[j] - rcl) < fabs(d->g[i] - rcl)) i = j;
  double off = d->g[i] - s * floor(d->g[i] / s);
  for (size_t w = 0; w < d->gp.ngw; w++)
    if (d->gp.gw[w].s == s && d->gp.gw[w].lo <= rcl && rcl <= d->gp.gw[w].hi) d->gp.gw[w].off = off;
}

void dewet_moving_accept(dewet *d, double t, const double *x) {
  if (d->cm.on) faces(d, t, x);
}

const double *dewet_state_phys(dewet *d, const double *x) {
  if (!d->cm.on || !d->fm.ale.abar) return x;
  size_t ng = d->ng;
  film_thickness(&d->fm, x, 1.0, d->xg);
  memcpy(d->xg + ng, x + ng, ng * sizeof *x);
  return d->xg;
}
