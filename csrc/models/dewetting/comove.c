/* comove.c -- the co-moving contact line of model dewetting_axi (see
 * comove.h): which nodes move with the line, how fast, and when the grid
 * has to be rebuilt. */
#include "models/dewetting/comove.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void comove_free(dewet_comove *m) {
  free(m->xi), free(m->phi);
  memset(m, 0, sizeof *m);
}

/* phi: 0 at lo (the axis or a fixed window inside), rising linearly to 1
 * at c0 - W_in, 1 over the pattern [c0 - W_in, c0 + W], falling linearly to
 * 0 at hi (R_out or a fixed window outside) */
static double shape(const dewet_comove *m, double xi) {
  double a = m->c0 - m->W_in, b = m->c0 + m->W;
  if (xi <= m->lo || xi >= m->hi) return 0;
  if (xi < a) return (xi - m->lo) / (a - m->lo);
  if (xi <= b) return 1;
  return (m->hi - xi) / (m->hi - b);
}

int comove_start(dewet_comove *m, const double *g, size_t n, double rcl, double W_in, double W, double lo,
                 double hi, double t0) {
  free(m->xi), free(m->phi);
  m->xi = m->phi = NULL;
  m->on = 0;
  /* the pattern needs room on both sides: ramps of at least its own
   * half-widths */
  W_in = fmin(W_in, 0.5 * (rcl - lo));
  if (!(rcl > lo) || !(W_in > 0) || rcl + 2 * W >= hi) return 0;
  m->xi = malloc(n * sizeof *m->xi);
  m->phi = malloc(n * sizeof *m->phi);
  if (!m->xi || !m->phi) return -1;
  m->n = n;
  m->c0 = rcl;
  m->W = W;
  m->W_in = W_in;
  m->lo = lo, m->hi = hi;
  m->L_in = m->c0 - m->W_in - lo;
  m->L_out = hi - (m->c0 + W);
  memcpy(m->xi, g, n * sizeof *g);
  for (size_t i = 0; i < n; i++) m->phi[i] = shape(m, g[i]);
  m->delta_n = 0, m->w = 0, m->t_n = t0;
  m->on = 1;
  return 0;
}

double comove_delta(const dewet_comove *m, double t) { return m->delta_n + m->w * (t - m->t_n); }

void comove_positions(const dewet_comove *m, double t, double *r, double *w) {
  double d = comove_delta(m, t);
  for (size_t i = 0; i < m->n; i++) {
    r[i] = m->xi[i] + d * m->phi[i];
    if (w) w[i] = m->w * m->phi[i];
  }
}

void comove_prestep(dewet_comove *m, double t, double dt, double rcl, double v) {
  /* the line's mean speed v, and a correction that takes a third of the
   * pattern's lag off per step (at most half the speed): the nodes move
   * smoothly, the line may wander within the pattern */
  double d = comove_delta(m, t), lag = isfinite(rcl) ? rcl - (m->c0 + d) : 0;
  double corr = dt > 0 ? 0.3 * lag / dt : 0;
  if (!isfinite(v)) v = 0;
  if (fabs(corr) > 0.5 * fabs(v)) corr = copysign(0.5 * fabs(v), corr);
  m->delta_n = d;
  m->t_n = t;
  m->w = v + corr;
}

int comove_regrid_due(const dewet_comove *m, double t, double rcl, double strain) {
  if (!m->on) return 0;
  double d = comove_delta(m, t);
  /* outward (d > 0) the dry ramp inside is stretched, the wet one outside
   * squeezed; inward the other way.  The stretched dry film is uniform
   * (h ~ h*): it may double its spacing; the squeezed side loses `strain`,
   * the stretched wet side gains `strain`.  And the line must stay in the
   * middle half of the pattern. */
  double s_in = d / m->L_in, s_out = -d / m->L_out;
  if (s_in > 1 || s_in < -strain || fabs(s_out) > strain) return 1;
  return isfinite(rcl) && fabs(rcl - (m->c0 + d)) > 0.5 * fmin(m->W, m->W_in);
}
