/* comove.c -- the co-moving contact lines of model dewetting_axi (see
 * comove.h): which nodes move with which line, how fast, and when the grid
 * has to be rebuilt. */
#include "models/dewetting/comove.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- the lines from step to step ---------------------------------------- */

void comove_lines_update(comove_lines *L, double t, const double *h, const double *r, size_t n, double hc,
                         double reach) {
  double c[COMOVE_MAXLINES];
  size_t nc = 0;
  for (size_t i = 0; i + 1 < n && nc < COMOVE_MAXLINES; i++)
    if ((h[i] - hc) * (h[i + 1] - hc) < 0) c[nc++] = r[i] + (hc - h[i]) / (h[i + 1] - h[i]) * (r[i + 1] - r[i]);
  comove_lines old = *L;
  int used[COMOVE_MAXLINES] = {0};
  L->n = nc;
  for (size_t k = 0; k < nc; k++) {
    comove_line *l = &L->l[k];
    size_t best = old.n;
    double dist = reach;
    for (size_t j = 0; j < old.n; j++) { /* the nearest line of the last step where it would be now, not taken yet */
      double v = comove_line_speed(&old.l[j]), step = isfinite(v) ? v * (t - old.l[j].t[0]) : 0;
      double e = fabs(old.l[j].r[0] + step - c[k]);
      if (!used[j] && old.l[j].nh && e < dist + fabs(step)) dist = e - fabs(step), best = j;
    }
    if (best < old.n) {
      used[best] = 1;
      *l = old.l[best];
      if (l->t[0] == t) l->r[0] = c[k]; /* the same step again (after a rebuild) */
      else {
        memmove(l->r + 1, l->r, (COMOVE_HIST - 1) * sizeof *l->r);
        memmove(l->t + 1, l->t, (COMOVE_HIST - 1) * sizeof *l->t);
        l->r[0] = c[k], l->t[0] = t;
        if (l->nh < COMOVE_HIST) l->nh++;
      }
    } else {
      memset(l, 0, sizeof *l);
      l->id = L->next_id++;
      l->r[0] = c[k], l->t[0] = t, l->nh = 1;
    }
  }
}

const comove_line *comove_line_find(const comove_lines *L, int id) {
  for (size_t k = 0; k < L->n; k++)
    if (L->l[k].id == id) return &L->l[k];
  return NULL;
}

double comove_line_speed(const comove_line *l) {
  if (l->nh < 2) return NAN;
  int k = l->nh - 1; /* a resolved line moves smoothly; under-resolved, it jitters on the spacing */
  return l->t[0] > l->t[k] ? (l->r[0] - l->r[k]) / (l->t[0] - l->t[k]) : NAN;
}

/* ---- the motion -------------------------------------------------------- */

void comove_free(dewet_comove *m) {
  free(m->xi), free(m->seg), free(m->wt);
  memset(m, 0, sizeof *m);
}

double comove_delta(const dewet_comove *m, size_t k, double t) { return m->p[k].delta_n + m->p[k].w * (t - m->t_n); }

static double knot_shift(const dewet_comove *m, size_t j, double t) {
  return m->ks[j] < 0 ? 0 : comove_delta(m, (size_t)m->ks[j], t);
}
static double knot_rate(const dewet_comove *m, size_t j) { return m->ks[j] < 0 ? 0 : m->p[m->ks[j]].w; }

static void knot(dewet_comove *m, double x, int s) { m->kx[m->nk] = x, m->ks[m->nk++] = s; }

int comove_start(dewet_comove *m, const double *g, size_t n, const int *line, const double *c, const double *a,
                 const double *b, size_t np, const double *flo, const double *fhi, size_t nf, double r_end,
                 double t0) {
  comove_free(m);
  if (np > COMOVE_MAXLINES) np = COMOVE_MAXLINES;
  if (nf > 64) nf = 64;
  /* a pattern moves if the gaps to its neighbours are at least its own
   * half-widths on that side; the others are fixed */
  int keep[COMOVE_MAXLINES];
  for (size_t k = 0; k < np; k++) keep[k] = 1;
  for (int changed = 1; changed;) {
    changed = 0;
    for (size_t k = 0; k < np; k++) {
      if (!keep[k]) continue;
      double lo = 0, hi = r_end; /* the nearest interval edges on either side */
      for (size_t j = 0; j < nf; j++) {
        if (fhi[j] <= a[k]) lo = fmax(lo, fhi[j]);
        if (flo[j] >= b[k]) hi = fmin(hi, flo[j]);
      }
      for (size_t j = 0; j < np; j++)
        if (j != k) { /* a fixed neighbour extends to its pattern; a moving one shares the gap */
          double sh = keep[j] ? 0.5 : 1;
          if (b[j] <= a[k]) lo = fmax(lo, a[k] - sh * (a[k] - b[j]));
          if (a[j] >= b[k]) hi = fmin(hi, b[k] + sh * (a[j] - b[k]));
        }
      if (a[k] - lo < c[k] - a[k] || hi - b[k] < b[k] - c[k]) keep[k] = 0, changed = 1;
    }
  }
  /* the knots, sorted: the axis, every interval's two ends, r_end */
  knot(m, 0, -1);
  size_t j = 0;
  for (size_t k = 0; k <= np; k++) {
    double next = k < np ? a[k] : INFINITY;
    for (; j < nf && flo[j] < next; j++) knot(m, flo[j], -1), knot(m, fhi[j], -1);
    if (k == np) break;
    if (keep[k]) {
      m->p[m->np] = (comove_pattern){.line = line[k], .c0 = c[k], .a = a[k], .b = b[k]};
      knot(m, a[k], (int)m->np), knot(m, b[k], (int)m->np);
      m->np++;
    } else {
      knot(m, a[k], -1), knot(m, b[k], -1);
    }
  }
  knot(m, r_end, -1);
  if (!m->np) return 0;
  m->xi = malloc(n * sizeof *m->xi);
  m->seg = malloc(n * sizeof *m->seg);
  m->wt = malloc(n * sizeof *m->wt);
  if (!m->xi || !m->seg || !m->wt) return -1;
  m->n = n;
  memcpy(m->xi, g, n * sizeof *g);
  size_t s = 0;
  for (size_t i = 0; i < n; i++) {
    while (s + 2 < m->nk && g[i] >= m->kx[s + 1]) s++;
    int moves = g[i] > m->kx[0] && g[i] < m->kx[m->nk - 1];
    m->seg[i] = moves ? (int)s : -1;
    double L = m->kx[s + 1] - m->kx[s];
    m->wt[i] = moves && L > 0 ? fmin(1, fmax(0, (g[i] - m->kx[s]) / L)) : 0;
  }
  m->t_n = t0;
  m->on = 1;
  return 0;
}

void comove_positions(const dewet_comove *m, double t, double *r, double *w) {
  for (size_t i = 0; i < m->n; i++) {
    int s = m->seg[i];
    double d = 0, v = 0;
    if (s >= 0) {
      double u = m->wt[i];
      d = (1 - u) * knot_shift(m, (size_t)s, t) + u * knot_shift(m, (size_t)s + 1, t);
      v = (1 - u) * knot_rate(m, (size_t)s) + u * knot_rate(m, (size_t)s + 1);
    }
    r[i] = m->xi[i] + d;
    if (w) w[i] = v;
  }
}

void comove_prestep(dewet_comove *m, const comove_lines *L, double t, double dt) {
  for (size_t k = 0; k < m->np; k++) {
    comove_pattern *p = &m->p[k];
    /* the line's mean speed v, and a correction that takes a third of the
     * pattern's lag off per step (at most half the speed): the nodes move
     * smoothly, the line may wander within the pattern */
    const comove_line *l = comove_line_find(L, p->line);
    double d = comove_delta(m, k, t), v = l ? comove_line_speed(l) : NAN;
    double lag = l ? l->r[0] - (p->c0 + d) : 0, corr = dt > 0 ? 0.3 * lag / dt : 0;
    if (!isfinite(v)) v = 0;
    if (fabs(corr) > 0.5 * fabs(v)) corr = copysign(0.5 * fabs(v), corr);
    p->delta_n = d;
    p->w = v + corr;
  }
  m->t_n = t;
  /* no ramp may lose more than a fifth of its length in one step (each
   * neighbour moving at most a tenth of it): a line whose tracked position
   * jumped (a dry spot opening or healing next to it) must not drive the
   * nodes across each other before the strain rule rebuilds the grid */
  for (size_t j = 0; j + 1 < m->nk && dt > 0; j++) {
    if (m->ks[j] < 0 || m->ks[j] != m->ks[j + 1]) continue; /* the knots (a_k, b_k) of pattern k */
    comove_pattern *p = &m->p[m->ks[j]];
    double len = INFINITY;
    if (j > 0) len = fmin(len, m->kx[j] + knot_shift(m, j, t) - m->kx[j - 1] - knot_shift(m, j - 1, t));
    if (j + 2 < m->nk) len = fmin(len, m->kx[j + 2] + knot_shift(m, j + 2, t) - m->kx[j + 1] - knot_shift(m, j + 1, t));
    double cap = 0.1 * fmax(len, 0) / dt;
    if (fabs(p->w) > cap) p->w = copysign(cap, p->w);
  }
}

int comove_dry_at(const double *h, const double *r, size_t n, double x, double hc) {
  size_t i = 0;
  while (i + 1 < n && r[i + 1] < x) i++;
  return h[i] < hc;
}

int comove_regrid_due(const dewet_comove *m, const comove_lines *L, double t, const double *h, const double *r,
                      double hc, double strain) {
  if (!m->on) return 0;
  /* every ramp between two knots of different shifts: a dry one (h ~ h*,
   * uniform) may double its spacing, or lose `strain`; a wet one may
   * change it by `strain` either way */
  for (size_t j = 0; j + 1 < m->nk; j++) {
    double L0 = m->kx[j + 1] - m->kx[j];
    if (!(L0 > 0) || m->ks[j] == m->ks[j + 1]) continue;
    double s = (knot_shift(m, j + 1, t) - knot_shift(m, j, t)) / L0;
    double mid = 0.5 * (m->kx[j] + m->kx[j + 1]) + 0.5 * (knot_shift(m, j, t) + knot_shift(m, j + 1, t));
    if (comove_dry_at(h, r, m->n, mid, hc) ? (s > 1 || s < -strain) : fabs(s) > strain) return 1;
  }
  /* and every line must stay in the middle half of its pattern */
  for (size_t k = 0; k < m->np; k++) {
    const comove_pattern *p = &m->p[k];
    const comove_line *l = comove_line_find(L, p->line);
    if (!l) return 1; /* the line is gone (lines met) */
    double lag = l->r[0] - (p->c0 + comove_delta(m, k, t));
    if (fabs(lag) > 0.5 * fmin(p->c0 - p->a, p->b - p->c0)) return 1;
  }
  return 0;
}
