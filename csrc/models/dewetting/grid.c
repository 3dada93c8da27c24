/* grid.c -- the film grid policy of model dewetting_axi (see grid.h).
 *
 * The cohesive zone of a moving contact line is tens of nm or less
 * (README: l ~ (pi/8) E* |S| / Pi_max^2), the contact spot hundreds of
 * um: the film grid is coarse (dr) except in windows of spacing dr_cl round
 * every contact line, a nucleation watch where the wet film is thin (its own
 * spacing dr_watch) and a rough pattern (its own spacing dr_pat); the fine
 * nodes sit on one lattice off + k s so that a rebuilt grid keeps them
 * (off = 0, or the co-moving nodes' own offset: moving.c). */
#include "models/dewetting/grid.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Anchors of fine windows: every crossing of h = 1.5 h* (a contact line),
 * every wet node thinner than `thin` h* (a film about to dewet) and, with
 * jump > 0, every node of a film thinner than 100 h* whose neighbour
 * differs from it by more than `jump` of the thinner one (a steep pinch the
 * coarse grid does not resolve: the rim of a soft contact). */
static size_t anchors(const double *hv, double scale, const double *g, size_t ng, double hs,
                      double thin, double jump, double *a, int *watch, size_t max) {
  size_t k = 0;
  double hc = HCL * hs;
  for (size_t i = 0; i < ng && k < max; i++) {
#define h(j) (scale * hv[j])
    if (h(i) >= hc && h(i) < thin * hs) watch[k] = 1, a[k++] = g[i];
    else if (jump > 0 && i + 1 < ng && h(i) < 100 * hs && h(i) >= hc &&
             fabs(h(i + 1) - h(i)) > jump * fmin(h(i), h(i + 1)) && k < max)
      watch[k] = 1, a[k++] = g[i];
    if (i + 1 < ng && (h(i) - hc) * (h(i + 1) - hc) < 0 && k < max)
      watch[k] = 0, a[k++] = g[i] + (hc - h(i)) / (h(i + 1) - h(i)) * (g[i + 1] - g[i]);
  }
#undef h
  return k;
}

/* Windows [a - W, a + W] round the anchors a[i] whose class watch[i] is
 * `want` (want < 0: all), merged, into lo/hi (MAXWIN at most); with
 * `special` & WIN_DEFECT, also the defect's [0, W] (until the dry spot
 * exists), with `special` & WIN_PATTERN a rough pattern [plo, phi]. */
enum { WIN_DEFECT = 1, WIN_PATTERN = 2 };
/* the rough pattern's window [r_start - W, its end + W] within [0, R_out] */
static void pattern_span(const dewet_gridpol *d, double R_out, double *lo, double *hi) {
  *lo = fmax(0, d->o.rs - d->o.W), *hi = fmin(R_out, d->o.rs + d->o.rper * d->o.rlam + d->o.W);
}
static size_t merge_windows(const dewet_gridpol *d, const double *a, const int *watch, size_t na, int want,
                            int special, double R_out, double *lo, double *hi) {
  size_t nw = 0;
  double plo, phi;
  pattern_span(d, R_out, &plo, &phi);
  if (!((special & WIN_PATTERN) && d->o.rA > 0)) plo = INFINITY;
  if ((special & WIN_DEFECT) && !d->dry) lo[nw] = 0, hi[nw++] = d->o.W;
  for (size_t i = 0; i <= na; i++) {
    double l, u;
    if (i < na && want >= 0 && watch[i] != want) continue;
    if (i < na && a[i] - d->o.W < plo) { /* anchors come sorted by r */
      l = fmax(0, a[i] - d->o.W), u = fmin(R_out, a[i] + d->o.W);
    } else if (isfinite(plo)) { /* the pattern's turn */
      l = plo, u = phi, plo = INFINITY, i--;
    } else if (i < na) {
      l = fmax(0, a[i] - d->o.W), u = fmin(R_out, a[i] + d->o.W);
    } else {
      break;
    }
    if (nw && l <= hi[nw - 1]) {
      hi[nw - 1] = fmax(hi[nw - 1], u);
    } else if (nw < MAXWIN) {
      lo[nw] = l, hi[nw++] = u;
    } else {
      hi[nw - 1] = fmax(hi[nw - 1], u);
    }
  }
  return nw;
}

/* Adds the windows [lo[j], hi[j]] of spacing s to the grid windows out[0..*nt)
 * (all finer than s), less every one of them widened by the margin over
 * which the spacing grows from its own to s; pieces shorter than 2 s go. */
static void carve_windows(const double *lo, const double *hi, size_t nw, double s, double growth,
                          gwin *out, size_t *nt, size_t cap) {
  size_t n0 = *nt;
  for (size_t j = 0; j < nw; j++) {
    double l = lo[j];
    for (size_t i = 0; i <= n0 && l < hi[j]; i++) {
      double m = i < n0 ? (s - out[i].s) / (growth - 1) : 0;
      double cut_lo = i < n0 ? out[i].lo - m : INFINITY, cut_hi = i < n0 ? out[i].hi + m : INFINITY;
      if (cut_hi <= l) continue;
      double u = fmin(hi[j], cut_lo);
      if (u - l >= 2 * s && *nt < cap) out[(*nt)++] = (gwin){l, u, s, 0};
      l = fmax(l, cut_hi);
    }
  }
  for (size_t i = 1; i < *nt; i++) /* sort by lo (a few dozen at most) */
    for (size_t k = i; k > 0 && out[k].lo < out[k - 1].lo; k--) {
      gwin t = out[k];
      out[k] = out[k - 1], out[k - 1] = t;
    }
}

/* Fine windows [a - W, a + W] around the anchors of the film state x
 * (x[i] = h_i / h*, NULL: none), merged; the defect gets [0, W] until the
 * dry spot exists.  d->fine holds the windows a contact line or a watch
 * anchor must stay inside (the regrid test); the grid windows d->gw give
 * them their spacing: dr_cl round the contact lines; with dr_watch > dr_cl,
 * dr_watch in the nucleation watch (thin and pinch anchors); a rough
 * pattern [r_start - W, its end + W] at [roughness] dr (0: dr_cl, and then
 * it is a fine window all along).  A window keeps its spacing; a coarser
 * one loses where it meets it plus the margin over which the spacing grows
 * from the finer to the coarser (finest first: dr_cl, then the coarser of
 * the watch and the pattern). */
void dewet_set_windows(dewet_gridpol *d, const double *x, const double *g, size_t ng, double R_out) {
  double a[4096];
  int watch[4096];
  size_t na = x ? anchors(x, d->o.hstar, g, ng, d->o.hstar, d->o.thin, d->o.jump, a, watch, 4096) : 0;
  int pat = d->o.rA > 0 && d->o.dr_pat > d->o.dr_cl; /* the pattern has its own spacing */
  int sp = WIN_DEFECT | (pat ? 0 : WIN_PATTERN);
  double lo[MAXWIN + 1], hi[MAXWIN + 1];
  size_t nw = merge_windows(d, a, watch, na, -1, sp, R_out, lo, hi);
  d->nfine = nw;
  for (size_t i = 0; i < nw; i++) d->fine[2 * i] = lo[i], d->fine[2 * i + 1] = hi[i];
  d->ngw = 0;
  if (!(d->o.dr_watch > d->o.dr_cl) && !pat) {
    for (size_t i = 0; i < nw; i++) d->gw[d->ngw++] = (gwin){lo[i], hi[i], d->o.dr_cl, 0};
    return;
  }
  gwin tmp[3 * MAXWIN + 3];
  size_t nt = 0, cap = sizeof tmp / sizeof tmp[0];
  int wt = d->o.dr_watch > d->o.dr_cl; /* the watch has its own spacing */
  double clo[MAXWIN + 1], chi[MAXWIN + 1], wlo[MAXWIN + 1], whi[MAXWIN + 1];
  size_t nc = merge_windows(d, a, watch, na, wt ? 0 : -1, sp, R_out, clo, chi);
  carve_windows(clo, chi, nc, d->o.dr_cl, d->o.growth, tmp, &nt, cap);
  size_t nwt = wt ? merge_windows(d, a, watch, na, 1, 0, R_out, wlo, whi) : 0;
  double plo, phi;
  pattern_span(d, R_out, &plo, &phi);
  if (pat && d->o.dr_pat <= d->o.dr_watch) carve_windows(&plo, &phi, 1, d->o.dr_pat, d->o.growth, tmp, &nt, cap);
  if (nwt) carve_windows(wlo, whi, nwt, d->o.dr_watch, d->o.growth, tmp, &nt, cap);
  if (pat && d->o.dr_pat > d->o.dr_watch) carve_windows(&plo, &phi, 1, d->o.dr_pat, d->o.growth, tmp, &nt, cap);
  for (size_t i = 0; i < nt && d->ngw < MAXWIN; i++) d->gw[d->ngw++] = tmp[i];
}

/* A regrid is due when an anchor is less than W/2 from the edge of its
 * window (or outside every window). */
int dewet_regrid_due(const dewet_gridpol *d, const double *g, size_t ng, const double *h) {
  if (d->o.W <= 0) return 0;
  double a[4096], m = 0.5 * d->o.W;
  int watch[4096];
  size_t na = anchors(h, 1.0, g, ng, d->o.hstar, d->o.thin, d->o.jump, a, watch, 4096);
  for (size_t i = 0; i < na; i++) {
    int ok = 0;
    for (size_t w = 0; w < d->nfine && !ok; w++) {
      double lo = d->fine[2 * w], hi = d->fine[2 * w + 1];
      ok = (lo == 0 ? a[i] >= 0 : a[i] >= lo + m) && a[i] <= hi - m;
    }
    if (!ok) return 1;
  }
  return 0;
}

/* Film grid on [0, R_out]: inside each window w its spacing s_w, on the
 * global lattice k s_w (so that successive grids share their nodes there
 * and a regrid interpolates nothing near a contact line), growing by the
 * factor `growth` per node to dr away from them. */
size_t dewet_make_grid(double R_out, double dr, double dr_cl, double growth, const gwin *gw,
                        size_t ngw, double **out) {
  size_t cap = 1024, n = 0;
  double *r = malloc(cap * sizeof *r);
  if (!r) return 0;
#define PUSH(v)                                                       \
  do {                                                                \
    if (n == cap) {                                                   \
      double *nr_ = realloc(r, (cap *= 2) * sizeof *nr_);             \
      if (!nr_) {                                                     \
        free(r);                                                      \
        return 0;                                                     \
      }                                                               \
      r = nr_;                                                        \
    }                                                                 \
    r[n++] = (v);                                                     \
  } while (0)
  if (dr_cl >= dr) ngw = 0;
  double x = 0;
  PUSH(0.0);
  for (size_t w = 0; w <= ngw; w++) {
    /* graded stretch from x up to the next window (or R_out) */
    double s = w < ngw ? gw[w].s : ngw ? gw[ngw - 1].s : dr_cl;
    double off = w < ngw ? gw[w].off : 0;
    double lo = w < ngw ? off + floor((gw[w].lo - off) / s) * s : R_out;
    double hi = w < ngw ? fmin(off + ceil((gw[w].hi - off) / s) * s, R_out) : R_out;
    if (lo < 0) lo += s;
    double prev_hi = x, s_prev = w ? gw[w - 1].s : dr;
    while (x < lo) {
      double h = dr;
      if (w > 0) h = fmin(h, s_prev + (growth - 1) * fmax(x - prev_hi, 0));
      if (w < ngw) h = fmin(h, s + (growth - 1) * fmax(lo - x, 0));
      if (x + h > lo - 0.5 * fmin(h, s)) {
        x = lo;
      } else {
        x += h;
      }
      PUSH(x);
    }
    if (w == ngw) break;
    long k0 = (long)llround((fmax(lo, x) - off) / s) + 1; /* snapped windows may touch */
    for (long k = k0; off + k * s <= hi * (1 + 1e-14); k++) {
      x = off + k * s;
      PUSH(x);
    }
    x = r[n - 1];
  }
  if (r[n - 1] < R_out) PUSH(R_out);
#undef PUSH
  for (size_t i = 1; i < n; i++)
    if (!(r[i] > r[i - 1])) { /* a grid must be strictly increasing */
      free(r);
      return 0;
    }
  *out = r;
  return n;
}

size_t dewet_grid(const dewet_grid_opts *o, const double *h, const double *r, size_t n, double **out) {
  dewet_gridpol d;
  double *x = malloc((n ? n : 1) * sizeof *x);
  size_t ng = 0;
  dewet_gridpol_init(&d, o);
  d.dry = 1; /* the dry spot exists */
  if (x) {
    for (size_t i = 0; i < n; i++) x[i] = h[i] / o->hstar;
    dewet_set_windows(&d, x, r, n, o->R_out);
    ng = dewet_make_grid(o->R_out, o->dr, o->dr_cl, o->growth, d.gw, d.ngw, out);
  }
  free(x);
  return ng;
}

void dewet_gridpol_init(dewet_gridpol *d, const dewet_grid_opts *o) {
  memset(d, 0, sizeof *d);
  d->o = *o;
  if (!(d->o.dr_watch > 0)) d->o.dr_watch = o->dr_cl;
}
