/* dewet.c -- model dewetting_axi: axisymmetric soft-EHL dewetting of a thin
 * liquid film between the elastic hemisphere and a rigid substrate with a
 * defect on the axis (thesis 2.2.2-2.2.7, 2.5.1, Figs 2.9-2.11).
 *
 *   film:        Reynolds + disjoining pressure (Eqs 2.9, 2.10, 2.18)
 *   solid:       the hemisphere's surface operator from getdp (elastic.c)
 *   kinematics:  gap(t) = b0 + (b1 - b0) f_hs(2t/t_c - 1) at the apex,
 *                defect z_d of Eq. 2.13 on the substrate
 *   time:        PETSc TS, BDF2 with adaptive steps, Newton on the coupled
 *                film + elasticity system (filmts.c)
 *
 * Optional sections:
 *   [substrate] model = elastic: a soft substrate, an elastomer layer on a
 *                rigid support (geo/substrate_axi.geo, pro/substrate_axi.pro):
 *                its own getdp operator; the film sees G_lens + G_substrate
 *                (gap and Couette terms), the support moves as the gap(t)
 *                above (thesis Eq. 2.29, Fig 2.14);
 *   [roughness]  the sinusoidal substrate profile of thesis 3.6.1 on top of
 *                the defect, with a fine film grid over the whole pattern;
 *                a dry spot nucleated within one wavelength ahead of the
 *                line joins it, the wet gaps left between are entrapped
 *                liquid (summary: v_avg, entrapped).
 *
 * Run: wetad run cases/fig2_9.case [--resume]     (make fig2_9)
 * Out: results/<case>/run.h5 (time series of h(r), P(r), r_cl, F and every
 *      parameter), summary.json, and the getdp cross-check of the surface
 *      displacement at a few output times.
 *
 * The film nodes are the contact arc's mesh nodes with r <= R_out (the last
 * one has P = 0): the film sees exactly the FE operator, so getdp's full
 * solve with the converged load reproduces the film's surface displacement
 * to solver precision (written as getdp_mismatch).
 */
#define _GNU_SOURCE
#include <hdf5.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analytic/analytic.h"
#include "models/dewetting/dewet.h"
#include "solid/elastic.h"
#include "base/num.h"
#include "film/film.h"
#include "solid/filmop.h"
#include "film/filmts.h"
#include "base/h5out.h"
#include "base/util.h"
#include "tools/proc.h"

#define FIXED_STEPS 100 /* fixed steps after a failure at dt_min (see the restart loop) */
#define HCL 1.5 /* contact line at h = 1.5 h* (thesis 2.5.1) */
#define MAXWIN 64

typedef struct {
  double lo, hi, s; /* a film grid window [lo, hi] [m] with node spacing s [m] */
} gwin;

/* growable arrays of doubles */
typedef struct {
  double *v;
  size_t n, cap;
} dvec;

static int dvec_push(dvec *d, const double *x, size_t k) {
  if (d->n + k > d->cap) {
    size_t cap = d->cap ? d->cap : 1024;
    while (cap < d->n + k) cap *= 2;
    double *nv = realloc(d->v, cap * sizeof *nv);
    if (!nv) return -1;
    d->v = nv;
    d->cap = cap;
  }
  memcpy(d->v + d->n, x, k * sizeof *x);
  d->n += k;
  return 0;
}

enum { S_T, S_DT, S_ITS, S_H0, S_HMIN, S_RCL, S_F, S_PMAX, S_NCOL };
static const char *series_names[S_NCOL] = {"t", "dt", "newton", "h_axis", "h_min",
                                           "r_cl", "force", "P_max"};

typedef struct {
  const case_t *c;
  const run_paths *p;
  film_mesh fm;       /* the film on its current grid */
  film_phys ph;
  filmts_opts o;
  double *r;          /* output radii: the FE arc nodes with r <= R_out [m] */
  size_t n;
  double *g;          /* current film grid radii [m] */
  size_t ng;
  double W;           /* half-width of a fine window around a contact line [m]; 0 = none */
  double fine[2 * MAXWIN]; /* fine windows [lo, hi] of the current grid, sorted */
  size_t nfine;
  gwin gw[MAXWIN];    /* the same as grid windows, each with its spacing */
  size_t ngw;
  double dr_cl, dr_watch, growth; /* [film] dr_cl, dr_watch, grid_growth */
  double dr_pat;      /* [roughness] dr: film spacing over the pattern away from the windows */
  int regrid;         /* set by the step callback: a contact line neared a window's edge */
  int regrids;
  int restarts;       /* time integrator restarts after a failure at dt_min */
  int stopped;        /* the step callback ended the run (t_cs, r_stop, t_d; not a regrid) */
  double vol_jump;    /* largest relative volume change at a regrid */
  dvec snaps;         /* full-resolution snapshots for the getdp checks: t, ng, r, h, P */
  size_t nsnap;
  double *last_x;     /* full-resolution state of the last step (2 ng) */
  const filmop *fop;  /* operator builder of the lens, for the getdp checks */
  const filmop *fsub; /* of the elastic substrate (NULL: rigid) */
  double *Gsub;       /* the substrate's ng x ng G_z on the current grid (u_sub output) */
  dvec U;             /* substrate surface displacement (into it) at the output radii, n per step */
  double rA, rlam, rs; /* roughness: z = rA sin(2 pi (r - rs) / rlam) on [rs, rs + rper rlam] */
  int rper;
  double join;        /* a dry run starting within this distance of the line joins it (roughness) */
  double thin;        /* [film] thin_window: a wet film thinner than thin h* gets a window (nucleation watch) */
  double jump;        /* [film] pinch_window: relative jump between nodes that anchors a window (0: off) */
  int islands;        /* wet islands left behind the line in the last state (entrapment) */
  int islands_max;    /* most seen at once */
  double prof_dt, prof_next; /* full-resolution profiles every prof_dt */
  dvec prof;          /* t, ng, r, h per profile */
  size_t nprof;
  double R, Estar, w_d, r0;
  double r_def;       /* the defect zone r <= r_d + w_d, where the dry spot nucleates */
  int stop_rcs, stop_td; /* end at t_cs, at t_d */
  double r_stop;      /* end when r_cl >= r_stop (0: never) */
  dvec series;        /* S_NCOL per accepted step */
  dvec H, P;          /* n per accepted step */
  double t_d, r_cs, t_cs; /* NAN until found */
  double wall0, last_ckpt, last_print;
  int tty, steps;
  double *q;          /* scratch */
} dewet;

/* contact line: first crossing of h = HCL h* from the axis; NAN if dry spot absent */
/* The contact line of the dry spot nucleated at the defect: of the dry
 * regions (runs of nodes with h < 1.5 h*) that start inside the defect
 * (r <= r_def), the outer edge of the outermost one.  A dry spot that
 * leaves a droplet on the axis becomes a ring: its outer edge is still the
 * line (thesis ch. 3).  Dry regions nucleated elsewhere (the rim of the
 * contact spot) are not this line.  NAN while nothing is dry inside r_def. */
/* Over a rough substrate (join > 0) a dry run that starts within `join` of
 * the line is the line advancing by a secondary dry spot (thesis 3.6.1): it
 * joins, and the wet gaps between joined runs are liquid left behind
 * (*islands counts them; may be NULL). */
static double contact_line_ex(const double *h, const double *r, size_t n, double hs, double r_def,
                              double join, int *islands) {
  double hc = HCL * hs, edge = NAN;
  int isl = 0;
  for (size_t i = 0; i < n; i++) {
    if (!(h[i] < hc) || (i > 0 && h[i - 1] < hc)) continue; /* not the start of a dry run */
    double start = i == 0 ? 0 : r[i - 1] + (hc - h[i - 1]) / (h[i] - h[i - 1]) * (r[i] - r[i - 1]);
    int chained = !isnan(edge) && start - edge <= join && r[i] > r_def;
    if (r[i] > r_def && !chained) break;
    if (chained) isl++;
    size_t j = i;
    while (j < n && h[j] < hc) j++;
    edge = j == n ? r[n - 1] : r[j - 1] + (hc - h[j - 1]) / (h[j] - h[j - 1]) * (r[j] - r[j - 1]);
    i = j;
  }
  if (islands) *islands = isl;
  return edge;
}

double dewet_contact_line(const double *h, const double *r, size_t n, double hstar, double r_def,
                          double join, int *islands) {
  return contact_line_ex(h, r, n, hstar, r_def, join, islands);
}

/* substrate topography: the defect of Eq. 2.13 and the sinusoidal pattern
 * of thesis 3.6.1 */
static double topography(const dewet *d, double dh, double rd, double r) {
  double z = dh * film_fhs(1 - 2 * fabs(r - rd) / d->w_d);
  if (d->rA > 0 && r >= d->rs && r <= d->rs + d->rper * d->rlam)
    z += d->rA * sin(2 * M_PI * (r - d->rs) / d->rlam);
  return z;
}

/* radius of the minimum film thickness outside the defect (the rim of the
 * dimple: the contact spot radius), refined by a parabola */
static double rim_radius(const double *h, const double *r, size_t n, double rmin) {
  size_t k = 0;
  double best = INFINITY;
  for (size_t i = 1; i + 1 < n; i++)
    if (r[i] > rmin && h[i] < best) best = h[i], k = i;
  if (k == 0) return NAN;
  double x0 = r[k - 1], x1 = r[k], x2 = r[k + 1], y0 = h[k - 1], y1 = h[k], y2 = h[k + 1];
  double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
  double A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
  double B = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
  return A > 0 ? -B / (2 * A) : x1;
}

static double interp(const double *y, const double *r, size_t n, double x) {
  if (x <= r[0]) return y[0];
  for (size_t i = 1; i < n; i++)
    if (r[i] >= x) return y[i - 1] + (y[i] - y[i - 1]) * (x - r[i - 1]) / (r[i] - r[i - 1]);
  return y[n - 1];
}

static double film_force(const dewet *d, const double *q) {
  double F = 0;
  for (size_t j = 0; j < d->ng; j++) F += q[j] * num_axi_hat_force(d->g, d->ng, j);
  return F;
}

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
static void pattern_span(const dewet *d, double R_out, double *lo, double *hi) {
  *lo = fmax(0, d->rs - d->W), *hi = fmin(R_out, d->rs + d->rper * d->rlam + d->W);
}
static size_t merge_windows(const dewet *d, const double *a, const int *watch, size_t na, int want,
                            int special, double R_out, double *lo, double *hi) {
  size_t nw = 0;
  double plo, phi;
  pattern_span(d, R_out, &plo, &phi);
  if (!((special & WIN_PATTERN) && d->rA > 0)) plo = INFINITY;
  if ((special & WIN_DEFECT) && isnan(d->t_d)) lo[nw] = 0, hi[nw++] = d->W;
  for (size_t i = 0; i <= na; i++) {
    double l, u;
    if (i < na && want >= 0 && watch[i] != want) continue;
    if (i < na && a[i] - d->W < plo) { /* anchors come sorted by r */
      l = fmax(0, a[i] - d->W), u = fmin(R_out, a[i] + d->W);
    } else if (isfinite(plo)) { /* the pattern's turn */
      l = plo, u = phi, plo = INFINITY, i--;
    } else if (i < na) {
      l = fmax(0, a[i] - d->W), u = fmin(R_out, a[i] + d->W);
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
      if (u - l >= 2 * s && *nt < cap) out[(*nt)++] = (gwin){l, u, s};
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
static void set_windows(dewet *d, const double *x, const double *g, size_t ng, double R_out) {
  double a[4096];
  int watch[4096];
  size_t na = x ? anchors(x, d->ph.hstar, g, ng, d->ph.hstar, d->thin, d->jump, a, watch, 4096) : 0;
  int pat = d->rA > 0 && d->dr_pat > d->dr_cl; /* the pattern has its own spacing */
  int sp = WIN_DEFECT | (pat ? 0 : WIN_PATTERN);
  double lo[MAXWIN + 1], hi[MAXWIN + 1];
  size_t nw = merge_windows(d, a, watch, na, -1, sp, R_out, lo, hi);
  d->nfine = nw;
  for (size_t i = 0; i < nw; i++) d->fine[2 * i] = lo[i], d->fine[2 * i + 1] = hi[i];
  d->ngw = 0;
  if (!(d->dr_watch > d->dr_cl) && !pat) {
    for (size_t i = 0; i < nw; i++) d->gw[d->ngw++] = (gwin){lo[i], hi[i], d->dr_cl};
    return;
  }
  gwin tmp[3 * MAXWIN + 3];
  size_t nt = 0, cap = sizeof tmp / sizeof tmp[0];
  int wt = d->dr_watch > d->dr_cl; /* the watch has its own spacing */
  double clo[MAXWIN + 1], chi[MAXWIN + 1], wlo[MAXWIN + 1], whi[MAXWIN + 1];
  size_t nc = merge_windows(d, a, watch, na, wt ? 0 : -1, sp, R_out, clo, chi);
  carve_windows(clo, chi, nc, d->dr_cl, d->growth, tmp, &nt, cap);
  size_t nwt = wt ? merge_windows(d, a, watch, na, 1, 0, R_out, wlo, whi) : 0;
  double plo, phi;
  pattern_span(d, R_out, &plo, &phi);
  if (pat && d->dr_pat <= d->dr_watch) carve_windows(&plo, &phi, 1, d->dr_pat, d->growth, tmp, &nt, cap);
  if (nwt) carve_windows(wlo, whi, nwt, d->dr_watch, d->growth, tmp, &nt, cap);
  if (pat && d->dr_pat > d->dr_watch) carve_windows(&plo, &phi, 1, d->dr_pat, d->growth, tmp, &nt, cap);
  for (size_t i = 0; i < nt && d->ngw < MAXWIN; i++) d->gw[d->ngw++] = tmp[i];
}

/* A regrid is due when an anchor is less than W/2 from the edge of its
 * window (or outside every window). */
static int regrid_due(const dewet *d, const double *h) {
  if (d->W <= 0) return 0;
  double a[4096], m = 0.5 * d->W;
  int watch[4096];
  size_t na = anchors(h, 1.0, d->g, d->ng, d->ph.hstar, d->thin, d->jump, a, watch, 4096);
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
static size_t make_grid(double R_out, double dr, double dr_cl, double growth, const gwin *gw,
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
    double lo = w < ngw ? floor(gw[w].lo / s) * s : R_out;
    double hi = w < ngw ? fmin(ceil(gw[w].hi / s) * s, R_out) : R_out;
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
    long k0 = (long)llround(fmax(lo, x) / s) + 1; /* snapped windows may touch */
    for (long k = k0; k * s <= hi * (1 + 1e-14); k++) {
      x = k * s;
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
  dewet *d = calloc(1, sizeof *d);
  double *x = malloc((n ? n : 1) * sizeof *x);
  size_t ng = 0;
  if (d && x) {
    d->ph.hstar = o->hstar, d->thin = o->thin, d->jump = o->jump, d->W = o->W;
    d->dr_cl = o->dr_cl, d->dr_watch = o->dr_watch > 0 ? o->dr_watch : o->dr_cl, d->growth = o->growth;
    d->rA = o->rA, d->rlam = o->rlam, d->rs = o->rs, d->rper = o->rper, d->dr_pat = o->dr_pat;
    d->t_d = 0; /* the dry spot exists */
    for (size_t i = 0; i < n; i++) x[i] = h[i] / o->hstar;
    set_windows(d, x, r, n, o->R_out);
    ng = make_grid(o->R_out, o->dr, o->dr_cl, o->growth, d->gw, d->ngw, out);
  }
  free(x);
  free(d);
  return ng;
}

static int snapshot(dewet *d, double t, const double *x) {
  size_t ng = d->ng;
  double hdr[2] = {t, (double)ng};
  int rc = dvec_push(&d->snaps, hdr, 2) || dvec_push(&d->snaps, d->g, ng);
  for (int k = 0; k < 2 && !rc; k++)
    for (size_t i = 0; i < ng && !rc; i++) {
      double v = k ? d->ph.P_ref * x[ng + i] : d->ph.hstar * x[i];
      rc = dvec_push(&d->snaps, &v, 1);
    }
  d->nsnap++;
  return rc;
}

/* ---- run.h5 -------------------------------------------------------------- */

static int write_run(dewet *d, const char *status, const char *message) {
  char path[4200];
  util_path(path, sizeof path, "%s/run.h5", d->p->dir);
  h5out h;
  if (h5out_open(&h, path)) return -1;
  int rc = h5out_provenance(h.file, d->c);
  rc |= h5out_attr_string(h.file, "status", status);
  rc |= h5out_attr_string(h.file, "message", message ? message : "");
  rc |= h5out_attr_double(h.file, "E_star_Pa", d->Estar);
  rc |= h5out_attr_double(h.file, "disjoining_C_Pa", d->ph.C);
  size_t d1[2] = {d->n, 0};
  rc |= h5out_dataset(h.file, "r", 1, d1, d->r);
  size_t ns = d->series.n / S_NCOL;
  hid_t g = H5Gcreate2(h.file, "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  double *col = malloc((ns ? ns : 1) * sizeof *col);
  if (g < 0 || !col) rc = -1;
  for (int k = 0; rc == 0 && k < S_NCOL; k++) {
    for (size_t i = 0; i < ns; i++) col[i] = d->series.v[i * S_NCOL + k];
    size_t dd[2] = {ns, 0};
    rc |= h5out_dataset(g, series_names[k], 1, dd, col);
  }
  free(col);
  if (g >= 0) H5Gclose(g);
  size_t d2[2] = {ns, d->n};
  rc |= h5out_dataset(h.file, "h", 2, d2, d->H.v);
  rc |= h5out_dataset(h.file, "P", 2, d2, d->P.v);
  if (d->fsub && d->U.n == ns * d->n)
    rc |= h5out_dataset(h.file, "u_substrate", 2, d2, d->U.v);
  if (d->nprof) { /* profiles/NNNNN: (r, h) at full resolution, attribute t */
    hid_t pg = H5Gcreate2(h.file, "profiles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    rc |= pg < 0;
    size_t off = 0;
    for (size_t k = 0; pg >= 0 && k < d->nprof && !rc; k++) {
      double tk = d->prof.v[off];
      size_t ngk = (size_t)d->prof.v[off + 1];
      char name[32];
      snprintf(name, sizeof name, "%05zu", k);
      hid_t one = H5Gcreate2(pg, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      size_t dk[2] = {ngk, 0};
      rc |= one < 0;
      if (one >= 0) {
        rc |= h5out_attr_double(one, "t", tk);
        rc |= h5out_dataset(one, "r", 1, dk, d->prof.v + off + 2);
        rc |= h5out_dataset(one, "h", 1, dk, d->prof.v + off + 2 + ngk);
        H5Gclose(one);
      }
      off += 2 + 2 * ngk;
    }
    if (pg >= 0) H5Gclose(pg);
  }
  rc |= h5out_attr_double(h.file, "regrids", d->regrids);
  rc |= h5out_attr_double(h.file, "integrator_restarts", d->restarts);
  rc |= h5out_attr_double(h.file, "regrid_volume_change_max", d->vol_jump);
  if (d->last_x && d->g) { /* full-resolution state of the last step, for --resume */
    hid_t st = H5Gcreate2(h.file, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    size_t dg[2] = {d->ng, 0}, dx[2] = {2 * d->ng, 0};
    rc |= st < 0;
    if (st >= 0) {
      rc |= h5out_dataset(st, "r", 1, dg, d->g);
      rc |= h5out_dataset(st, "x", 1, dx, d->last_x);
      H5Gclose(st);
    }
  }
  if (rc) {
    h5out_abort(&h);
    return -1;
  }
  return h5out_commit(&h);
}

/* Resume: read the time series back; the last row is the state to go on from. */
static int read_run(dewet *d, char *err, size_t len) {
  char path[4200];
  util_path(path, sizeof path, "%s/run.h5", d->p->dir);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) {
    snprintf(err, len, "--resume: cannot open %s", path);
    return -1;
  }
  int rc = -1, rank;
  size_t dims[2];
  double *r = NULL, *H = NULL, *P = NULL, *col[S_NCOL] = {0};
  if (h5in_dataset(f, "r", &rank, dims, &r) || dims[0] != d->n) {
    snprintf(err, len, "--resume: %s was computed on another film mesh", path);
    goto done;
  }
  for (size_t i = 0; i < d->n; i++)
    if (fabs(r[i] - d->r[i]) > 1e-12 * d->R) {
      snprintf(err, len, "--resume: %s was computed on another film mesh", path);
      goto done;
    }
  if (h5in_dataset(f, "h", &rank, dims, &H) || dims[1] != d->n ||
      h5in_dataset(f, "P", &rank, dims, &P)) {
    snprintf(err, len, "--resume: %s has no fields", path);
    goto done;
  }
  size_t ns = dims[0];
  hid_t g = H5Gopen2(f, "series", H5P_DEFAULT);
  for (int k = 0; k < S_NCOL; k++) {
    size_t dd[2];
    int rk;
    if (g < 0 || h5in_dataset(g, series_names[k], &rk, dd, &col[k]) || dd[0] != ns) {
      snprintf(err, len, "--resume: %s: series/%s missing", path, series_names[k]);
      if (g >= 0) H5Gclose(g);
      goto done;
    }
  }
  H5Gclose(g);
  if (ns == 0) {
    snprintf(err, len, "--resume: %s holds no step", path);
    goto done;
  }
  for (size_t i = 0; i < ns; i++) {
    double row[S_NCOL];
    for (int k = 0; k < S_NCOL; k++) row[k] = col[k][i];
    if (dvec_push(&d->series, row, S_NCOL) || dvec_push(&d->H, H + i * d->n, d->n) ||
        dvec_push(&d->P, P + i * d->n, d->n)) {
      snprintf(err, len, "out of memory");
      goto done;
    }
  }
  rc = 0;
done:
  free(r);
  free(H);
  free(P);
  for (int k = 0; k < S_NCOL; k++) free(col[k]);
  H5Fclose(f);
  return rc;
}

static int read_state(dewet *d, double **g, size_t *ng, double **x, char *err, size_t len) {
  char path[4200];
  util_path(path, sizeof path, "%s/run.h5", d->p->dir);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  int rank, rc = -1;
  size_t dg[2], dx[2];
  if (f < 0) {
    snprintf(err, len, "--resume: cannot open %s", path);
    return -1;
  }
  hid_t st = H5Lexists(f, "state", H5P_DEFAULT) > 0 ? H5Gopen2(f, "state", H5P_DEFAULT) : -1;
  if (st >= 0 && h5in_dataset(st, "r", &rank, dg, g) == 0 && h5in_dataset(st, "x", &rank, dx, x) == 0 &&
      dx[0] == 2 * dg[0]) {
    *ng = dg[0];
    rc = 0;
  } else {
    snprintf(err, len, "--resume: %s holds no full-resolution state", path);
  }
  if (st >= 0) H5Gclose(st);
  H5Fclose(f);
  return rc;
}

/* ---- the step callback ---------------------------------------------------- */

static void progress(dewet *d, double t, double dt, int its, double hmin, double rcl, int force) {
  double now = util_now();
  if (!force && now - d->last_print < (d->tty ? 0.2 : 5.0)) return;
  d->last_print = now;
  char rc[32];
  if (isnan(rcl))
    snprintf(rc, sizeof rc, "-");
  else
    snprintf(rc, sizeof rc, "%.2f um", rcl * 1e6);
  fprintf(stderr, "%st = %9.4f s  dt = %8.2e s  step %6d  newton %2d  h_min = %8.3f nm  r_cl = %s%s",
          d->tty ? "\r" : "", t, dt, d->steps, its, hmin * 1e9, rc, d->tty ? "\033[K" : "\n");
  fflush(stderr);
}

static int on_step(void *vctx, int step, double t, double dt, int its, const double *x, int *stop) {
  dewet *d = vctx;
  size_t n = d->n, ng = d->ng;
  double *lx = realloc(d->last_x, 2 * ng * sizeof *lx);
  if (!lx) return -1;
  d->last_x = lx;
  memcpy(lx, x, 2 * ng * sizeof *x);
  if (step == 0 && d->series.n > 0) return 0; /* resumed or regridded: already stored */
  double *h = malloc(ng * sizeof *h), *P = malloc(ng * sizeof *P);
  double *ho = malloc(n * sizeof *ho), *Po = malloc(n * sizeof *Po);
  double *us = d->Gsub ? malloc(ng * sizeof *us) : NULL, *uo = d->Gsub ? malloc(n * sizeof *uo) : NULL;
  if (!h || !P || !ho || !Po || (d->Gsub && (!us || !uo))) {
    free(h), free(P), free(ho), free(Po), free(us), free(uo);
    return -1;
  }
  double hmin = INFINITY, Pmax = -INFINITY;
  for (size_t i = 0; i < ng; i++) {
    h[i] = d->ph.hstar * x[i];
    P[i] = d->ph.P_ref * x[ng + i];
    hmin = fmin(hmin, h[i]);
    Pmax = fmax(Pmax, P[i]);
  }
  for (size_t i = 0; i < n; i++) {
    ho[i] = interp(h, d->g, ng, d->r[i]);
    Po[i] = interp(P, d->g, ng, d->r[i]);
  }
  film_load(&d->fm, &d->ph, x, d->q);
  double rcl = contact_line_ex(h, d->g, ng, d->ph.hstar, d->r_def, d->join, &d->islands);
  if (d->islands > d->islands_max) d->islands_max = d->islands;
  double row[S_NCOL] = {t, dt, its, h[0], hmin, rcl, film_force(d, d->q), Pmax};
  int rc = dvec_push(&d->series, row, S_NCOL) || dvec_push(&d->H, ho, n) || dvec_push(&d->P, Po, n);
  if (d->Gsub) { /* the substrate's surface: u = G_sub q, into the layer */
    for (size_t i = 0; i < ng; i++) {
      double u = 0;
      for (size_t j = 0; j < ng; j++) u += d->Gsub[i * ng + j] * d->q[j];
      us[i] = u;
    }
    for (size_t i = 0; i < n; i++) uo[i] = interp(us, d->g, ng, d->r[i]);
    rc = rc || dvec_push(&d->U, uo, n);
  }
  /* full-resolution profiles (over a rough pattern: once the line is a
   * wavelength from it) */
  if (d->prof_dt > 0 && t >= d->prof_next && (!(d->rlam > 0) || rcl >= d->rs - d->rlam)) {
    double hdr[2] = {t, (double)ng};
    rc = rc || dvec_push(&d->prof, hdr, 2) || dvec_push(&d->prof, d->g, ng) || dvec_push(&d->prof, h, ng);
    d->nprof++;
    while (d->prof_next <= t) d->prof_next += d->prof_dt;
  }
  if (step > 0) d->steps++;
  /* dewetting onset and the contact spot radius at that moment */
  if (isnan(d->t_d) && !isnan(rcl)) {
    d->t_d = t;
    size_t ns = d->series.n / S_NCOL;
    const double *hprev = ns > 1 ? d->H.v + (ns - 2) * n : ho;
    d->r_cs = rim_radius(hprev, d->r, n, d->w_d);
  }
  if (!isnan(d->r_cs) && isnan(d->t_cs) && rcl >= d->r_cs) {
    d->t_cs = t;
    if (d->stop_rcs) *stop = 1;
  }
  if ((d->stop_td && !isnan(d->t_d)) || (d->r_stop > 0 && rcl >= d->r_stop)) *stop = 1;
  d->stopped = *stop;
  /* the fine windows follow the contact lines */
  if (!*stop && regrid_due(d, h)) {
    d->regrid = 1;
    *stop = 1;
  }
  progress(d, t, dt, its, hmin, rcl, 0);
  if (util_now() - d->last_ckpt > case_num(d->c, "output", "checkpoint_s")) {
    d->last_ckpt = util_now();
    if (write_run(d, "running", NULL)) rc = -1;
  }
  free(h), free(P), free(ho), free(Po), free(us), free(uo);
  return rc;
}

/* ---- post-processing ------------------------------------------------------- */

/* least-squares slope and intercept of y = a + b x */
static int linfit(const double *x, const double *y, size_t n, double *a, double *b, double *r2) {
  if (n < 2) return -1;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (size_t i = 0; i < n; i++) {
    sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i], syy += y[i] * y[i];
  }
  double den = n * sxx - sx * sx;
  if (den == 0) return -1;
  *b = (n * sxy - sx * sy) / den;
  *a = (sy - *b * sx) / n;
  if (r2) {
    double st = syy - sy * sy / n, se = 0;
    for (size_t i = 0; i < n; i++) {
      double e = y[i] - *a - *b * x[i];
      se += e * e;
    }
    *r2 = st > 0 ? 1 - se / st : 1;
  }
  return 0;
}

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

/* first time r_cl reaches x (linear between steps); NAN if never */
double dewet_time_at(const double *t, const double *rcl, size_t n, size_t stride, double x) {
  for (size_t i = 1; i < n; i++) {
    double r0 = rcl[(i - 1) * stride], r1 = rcl[i * stride];
    if (!isnan(r1) && r1 >= x) {
      double t0 = t[(i - 1) * stride], t1 = t[i * stride];
      if (isnan(r0) || r0 >= r1) return t1;
      return t0 + (t1 - t0) * (x - r0) / (r1 - r0);
    }
  }
  return NAN;
}

static void extract(const dewet *d, dewet_summary *s) {
  size_t ns = d->series.n / S_NCOL, n = d->n;
  const double *S = d->series.v;
#define SER(i, k) S[(i) * S_NCOL + (k)]
  memset(s, 0, sizeof *s);
  s->t_d = d->t_d, s->t_cs = d->t_cs, s->r_cs = d->r_cs;
  s->steps = ns ? ns - 1 : 0;
  s->h_exp = s->rcl_exp = s->p_ratio = s->v_cl = s->h_crit = NAN;
  s->eq21_A = s->eq22_kappa = s->eq22_tau = s->eq22_rms = NAN;
  s->rms_dev22 = s->kappa23 = s->v_avg = NAN;
  if (d->rlam > 0 && d->rper >= 3) { /* a rough run, or its flat reference (A = 0) over the same radii */
    double t1 = dewet_time_at(S + S_T, S + S_RCL, ns, S_NCOL, d->rs + d->rlam),
           t2 = dewet_time_at(S + S_T, S + S_RCL, ns, S_NCOL, d->rs + 3 * d->rlam);
    if (t2 > t1) s->v_avg = 2 * d->rlam / (t2 - t1);
  }
  s->F_end = ns ? SER(ns - 1, S_F) : NAN;
  s->h_axis_end = ns ? SER(ns - 1, S_H0) : NAN;
  double *x = malloc((ns + 1) * sizeof *x), *y = malloc((ns + 1) * sizeof *y);
  if (!x || !y) {
    free(x);
    free(y);
    return;
  }
  /* film thinning h(r_ref, t), r_ref = 2 w_d, for 1 s < t < t_d/2 */
  double r_ref = 2 * d->w_d, t_hi = isnan(d->t_d) ? SER(ns - 1, S_T) : d->t_d / 2;
  size_t k = 0;
  for (size_t i = 0; i < ns; i++) {
    double t = SER(i, S_T);
    if (t < 1.0 || t > t_hi) continue;
    x[k] = log(t);
    y[k++] = log(interp(d->H.v + i * n, d->r, n, r_ref));
  }
  double a, b;
  if (linfit(x, y, k, &a, &b, &s->h_exp_r2) == 0) s->h_exp = b;
  if (!isnan(d->t_d)) {
    /* state at the onset: the last step before the dry spot */
    size_t id = 0;
    for (size_t i = 0; i < ns; i++)
      if (SER(i, S_T) < d->t_d) id = i;
    const double *h = d->H.v + id * n, *P = d->P.v + id * n;
    /* peak pressure outside the defect (the defect carries its own spike) */
    double P0 = hertz_p0(d->r_cs, d->R, d->Estar), Pm = 0;
    for (size_t i = 0; i < n; i++)
      if (d->r[i] >= d->w_d) Pm = fmax(Pm, P[i]);
    s->p_ratio = Pm / P0;
    /* <h>_crit = 2 / r_cs^2 int_0^r_cs h r dr */
    double I = 0;
    for (size_t i = 1; i < n && d->r[i - 1] < d->r_cs; i++) {
      double r1 = d->r[i - 1], r2 = fmin(d->r[i], d->r_cs);
      double h2 = interp(h, d->r, n, r2);
      I += 0.5 * (h[i - 1] * r1 + h2 * r2) * (r2 - r1);
    }
    s->h_crit = 2 * I / (d->r_cs * d->r_cs);
    /* r_cl exponent for 5 um < r_cl < 50 um, and Eq. 2.1's prefactor */
    k = 0;
    for (size_t i = 0; i < ns; i++) {
      double t = SER(i, S_T), rc = SER(i, S_RCL);
      if (isnan(rc) || t <= d->t_d || rc < 5e-6 || rc > 50e-6) continue;
      x[k] = log(t - d->t_d);
      y[k++] = log(rc);
    }
    if (linfit(x, y, k, &a, &b, &s->rcl_exp_r2) == 0) s->rcl_exp = b;
    /* Eq. 2.1 with its exponent 3/4: ln r = ln A + 3/4 ln(t - t_d), r_cl < r_cs/3 */
    double sa = 0;
    size_t ka = 0;
    for (size_t i = 0; i < ns; i++) {
      double t = SER(i, S_T), rc = SER(i, S_RCL);
      if (isnan(rc) || t <= d->t_d || rc > d->r_cs / 3 || rc < 2e-6) continue;
      sa += log(rc) - 0.75 * log(t - d->t_d), ka++;
    }
    if (ka) s->eq21_A = exp(sa / ka);
    /* v_cl at r_cl = r0: slope of r_cl(t) over r0 +- 10% */
    k = 0;
    for (size_t i = 0; i < ns; i++) {
      double rc = SER(i, S_RCL);
      if (isnan(rc) || fabs(rc - d->r0) > 0.1 * d->r0) continue;
      x[k] = SER(i, S_T);
      y[k++] = rc;
    }
    if (linfit(x, y, k, &a, &b, NULL) == 0) s->v_cl = b;
    /* Fig 2.10: r_cl/r_cs against Eq. 2.2 in the time of the run itself,
     * (t - t_d)/(t_cs - t_d) = I(x; kappa)/I(1; kappa), kappa of Eq. 2.3 with
     * h = <h>_crit: no fitted parameter; RMS over 0.1 < r_cl/r_cs < 0.9 */
    if (!isnan(d->t_cs) && d->ph.S > 0) {
      s->kappa23 = eq2_3_kappa(s->h_crit, d->r_cs, d->R, case_num(d->c, "material", "Y"), d->ph.S);
      double I1 = eq2_2_integral(1, s->kappa23), se = 0;
      size_t m = 0;
      for (size_t i = 0; i < ns; i++) {
        double t = SER(i, S_T), xr = SER(i, S_RCL) / d->r_cs;
        if (isnan(xr) || t <= d->t_d || xr <= 0.1 || xr >= 0.9) continue;
        double e = xr - eq2_2_x(I1 * (t - d->t_d) / (d->t_cs - d->t_d), s->kappa23);
        se += e * e, m++;
      }
      if (m) s->rms_dev22 = sqrt(se / m);
    }
    /* Eq. 2.2: t - t_d = tau I(r_cl/r_cs; kappa), kappa by a log grid, tau by least squares */
    double best = INFINITY;
    for (int kk = 0; kk <= 120; kk++) {
      double kap = pow(10, -3 + 6.0 * kk / 120);
      double num = 0, den = 0;
      for (size_t i = 0; i < ns; i++) {
        double t = SER(i, S_T), rc = SER(i, S_RCL);
        if (isnan(rc) || t <= d->t_d || rc > 0.9 * d->r_cs) continue;
        double I2 = eq2_2_integral(rc / d->r_cs, kap);
        num += I2 * (t - d->t_d), den += I2 * I2;
      }
      if (den == 0) break;
      double tau = num / den, se = 0;
      size_t m = 0;
      for (size_t i = 0; i < ns; i++) {
        double t = SER(i, S_T), rc = SER(i, S_RCL);
        if (isnan(rc) || t <= d->t_d || rc > 0.9 * d->r_cs) continue;
        double e = (t - d->t_d) - tau * eq2_2_integral(rc / d->r_cs, kap);
        se += e * e, m++;
      }
      if (m && se < best) {
        best = se;
        s->eq22_kappa = kap, s->eq22_tau = tau, s->eq22_rms = sqrt(se / m);
      }
    }
  }
#undef SER
  free(x);
  free(y);
}

static json_t *jnum(double v) { return isfinite(v) ? json_real(v) : json_null(); }

static int write_summary(const dewet *d, const dewet_summary *s, double wall, double t_mesh,
                         double t_op, double t_film, double t_post, double mismatch,
                         const char *status) {
  json_t *j = json_object();
  json_object_set_new(j, "case", json_string(d->c->name));
  json_object_set_new(j, "status", json_string(status));
  json_object_set_new(j, "t_d_s", jnum(s->t_d));
  json_object_set_new(j, "t_cs_s", jnum(s->t_cs));
  json_object_set_new(j, "r_cs_m", jnum(s->r_cs));
  json_object_set_new(j, "h_film_exponent", jnum(s->h_exp));
  json_object_set_new(j, "h_film_exponent_r2", jnum(s->h_exp_r2));
  json_object_set_new(j, "rcl_exponent_5_50um", jnum(s->rcl_exp));
  json_object_set_new(j, "p_peak_over_hertz", jnum(s->p_ratio));
  json_object_set_new(j, "v_cl_r0_m_per_s", jnum(s->v_cl));
  json_object_set_new(j, "r0_m", jnum(d->r0));
  json_object_set_new(j, "h_crit_avg_m", jnum(s->h_crit));
  json_object_set_new(j, "eq2_1_prefactor_m_per_s34", jnum(s->eq21_A));
  json_object_set_new(j, "eq2_2_kappa", jnum(s->eq22_kappa));
  json_object_set_new(j, "eq2_2_tau_s", jnum(s->eq22_tau));
  json_object_set_new(j, "eq2_2_rms_s", jnum(s->eq22_rms));
  json_object_set_new(j, "rms_dev_eq2_2", jnum(s->rms_dev22));
  json_object_set_new(j, "eq2_3_kappa", jnum(s->kappa23));
  json_object_set_new(j, "substrate", json_string(d->fsub ? "elastic" : "rigid"));
  if (d->fsub) json_object_set_new(j, "H_sub_m", jnum(case_num(d->c, "substrate", "H_sub")));
  if (d->rA > 0 || d->rlam > 0) {
    json_object_set_new(j, "A_m", jnum(d->rA));
    json_object_set_new(j, "lambda_m", jnum(d->rlam));
    json_object_set_new(j, "v_avg_m_per_s", jnum(s->v_avg));
    json_object_set_new(j, "entrapped", json_boolean(d->islands > 0));
    json_object_set_new(j, "islands_end", json_integer(d->islands));
    json_object_set_new(j, "islands_max", json_integer(d->islands_max));
  }
  json_object_set_new(j, "force_end_N", jnum(s->F_end));
  json_object_set_new(j, "h_axis_end_m", jnum(s->h_axis_end));
  json_object_set_new(j, "getdp_mismatch_rel", jnum(mismatch));
  json_object_set_new(j, "film_nodes", json_integer((json_int_t)d->n));
  json_object_set_new(j, "steps", json_integer((json_int_t)s->steps));
  json_object_set_new(j, "wall_s", jnum(wall));
  json_object_set_new(j, "wall_mesh_s", jnum(t_mesh));
  json_object_set_new(j, "wall_operator_s", jnum(t_op));
  json_object_set_new(j, "wall_film_s", jnum(t_film));
  json_object_set_new(j, "wall_post_s", jnum(t_post));
  json_object_set_new(j, "wall_per_step_s", jnum(s->steps ? t_film / s->steps : NAN));
  json_object_set_new(j, "git_revision", json_string(util_git_revision()));
  char *txt = json_dumps(j, JSON_INDENT(2) | JSON_REAL_PRECISION(10));
  json_decref(j);
  char path[4200];
  util_path(path, sizeof path, "%s/summary.json", d->p->dir);
  int rc = (!txt || util_write_file(path, txt, strlen(txt))) ? -1 : 0;
  free(txt);
  return rc;
}

/* Staggered check: at a few full-resolution snapshots getdp solves the
 * whole hemisphere with the film's load (its (r, q) table on the film grid);
 * the largest relative difference of u_z at the FE nodes between getdp and
 * the film's operator (half-space + FE correction).  Each solve also writes
 * the displacement field for ParaView (fields/). */
static double getdp_check(dewet *d, const filmop *fop, const elastic_op *op, int count, char *err,
                          size_t len) {
  if (count <= 0 || d->nsnap == 0 || !d->fm.Gz) return NAN;
  double worst = 0;
  size_t off = 0, k = 0;
  for (size_t sidx = 0; sidx < d->nsnap; sidx++) {
    double t = d->snaps.v[off];
    size_t ng = (size_t)d->snaps.v[off + 1];
    const double *g = d->snaps.v + off + 2, *h = g + ng, *P = h + ng;
    off += 2 + 3 * ng;
    /* evenly spaced snapshots, always the last */
    size_t want = (size_t)((double)(k + 1) / count * (double)(d->nsnap - 1) + 0.5);
    if (sidx != want && sidx != d->nsnap - 1) continue;
    k++;
    double *q = malloc(ng * sizeof *q), *Gz = malloc(ng * ng * sizeof *Gz);
    double *uz = malloc(op->n * sizeof *uz), *uf = malloc(ng * sizeof *uf);
    if (!q || !Gz || !uz || !uf || filmop_build(fop, g, ng, Gz, NULL)) {
      free(q), free(Gz), free(uz), free(uf);
      return NAN;
    }
    for (size_t i = 0; i < ng; i++) {
      double pi, d1, d2;
      film_pi(&d->ph, h[i], &pi, &d1, &d2);
      q[i] = P[i] + pi;
    }
    char tag[64];
    snprintf(tag, sizeof tag, "t%09.4f", t);
    double fz;
    int rc = elastic_solve_direct(d->c, d->p, op, g, q, ng, tag, uz, NULL, &fz, err, len);
    for (size_t a = 0; a < ng; a++) { /* the film operator's u_z on the film grid */
      double u = 0;
      for (size_t b = 0; b < ng; b++) u += Gz[a * ng + b] * q[b];
      uf[a] = u;
    }
    double emax = 0, umax = 0;
    for (size_t a = 0; rc == 0 && a < op->n && op->r[a] <= g[ng - 1]; a++) {
      emax = fmax(emax, fabs(interp(uf, g, ng, op->r[a]) - uz[a]));
      umax = fmax(umax, fabs(uz[a]));
    }
    free(q), free(Gz), free(uz), free(uf);
    if (rc) return NAN;
    if (umax > 0) worst = fmax(worst, emax / umax);
  }
  return worst;
}

int model_dewetting_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len) {
  double wall0 = util_now();
  dewet d = {.c = c, .p = p, .t_d = NAN, .r_cs = NAN, .t_cs = NAN};
  elastic_op op = {0}, op_sub = {0};
  int rc = -1, hit = 0;
  double *x = NULL;
  if (elastic_mesh(c, p, err, len)) return -1;
  double t_mesh = util_now() - wall0, t0 = util_now();
  if (elastic_operator(c, p, &op, &hit, err, len)) return -1;
  double t_op = util_now() - t0;
  fprintf(stderr, "wetad: operator %zu nodes (%s, %.2f s)\n", op.n, hit ? "cache hit" : "built", t_op);

  d.R = case_num(c, "geometry", "R_L");
  d.Estar = hertz_estar(case_num(c, "material", "Y"), case_num(c, "material", "nu"));
  d.w_d = case_num(c, "defect", "w_d");
  d.r0 = case_num(c, "output", "r0");
  const char *stop = case_str(c, "output", "stop");
  d.stop_rcs = !strcmp(stop, "rcs");
  d.stop_td = !strcmp(stop, "td");
  d.r_stop = !strcmp(stop, "r_stop") ? case_num(c, "output", "r_stop") : 0;
  if (case_get(c, "roughness", "A")->line > 0) { /* a rough (or flat reference) run */
    d.rA = case_num(c, "roughness", "A");
    d.rlam = case_num(c, "roughness", "lambda");
    d.rs = case_num(c, "roughness", "r_start");
    d.rper = case_int(c, "roughness", "periods");
    d.join = d.rA > 0 ? d.rlam : 0;
    d.dr_pat = case_num(c, "roughness", "dr");
  }
  if (!strcmp(stop, "pattern")) {
    if (!(d.rlam > 0)) {
      snprintf(err, len, "%s: [output] stop = pattern needs a [roughness] section", c->path);
      return -1;
    }
    d.r_stop = d.rs + 3 * d.rlam;
  }
  d.prof_dt = case_num(c, "output", "profile_dt");
  d.jump = case_num(c, "film", "pinch_window");
  d.thin = case_num(c, "film", "thin_window");
  double R_out = case_num(c, "film", "R_out");
  size_t n = 0;
  while (n < op.n && op.r[n] <= R_out * (1 + 1e-12)) n++;
  if (n < 10) {
    snprintf(err, len, "%s: only %zu arc nodes with r <= R_out = %g m", c->path, n, R_out);
    goto done;
  }
  R_out = op.r[n - 1]; /* the film edge sits on an FE node */
  d.n = n;
  d.r = malloc(n * sizeof *d.r);
  if (!d.r) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  memcpy(d.r, op.r, n * sizeof *d.r);
  int elastic = !strcmp(case_str(c, "film", "elastic"), "on");
  filmop fop, fsub = {0};
  d.fop = &fop;
  if (filmop_init(&fop, op.r, op.n, op.Gz, op.Gr, n, case_num(c, "material", "Y"),
                  case_num(c, "material", "nu"))) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  if (!strcmp(case_str(c, "substrate", "model"), "elastic")) {
    /* the soft substrate: its own mesh and getdp operator; the film sees
     * G_lens + G_substrate (both positive into their solid) */
    double t1 = util_now();
    if (elastic_body_mesh(c, p, &elastic_substrate, err, len)) goto done_fop;
    t_mesh += util_now() - t1;
    t1 = util_now();
    if (elastic_body_operator(c, p, &elastic_substrate, &op_sub, &hit, err, len)) goto done_fop;
    t_op += util_now() - t1;
    fprintf(stderr, "wetad: substrate operator %zu nodes (%s)\n", op_sub.n, hit ? "cache hit" : "built");
    size_t ms = 0;
    while (ms < op_sub.n && op_sub.r[ms] < R_out * (1 - 1e-12)) ms++;
    if (ms + 1 > op_sub.n || ms < 10) {
      snprintf(err, len, "%s: the substrate mesh does not reach the film edge R_out = %g m", c->path, R_out);
      goto done_fop;
    }
    if (filmop_init(&fsub, op_sub.r, op_sub.n, op_sub.Gz, op_sub.Gr, ms + 1,
                    case_num(c, "substrate", "Y_sub"), case_num(c, "substrate", "nu_sub"))) {
      snprintf(err, len, "out of memory");
      goto done_fop;
    }
    d.fsub = &fsub;
  }
  d.ph = (film_phys){.eta = case_num(c, "film", "eta"),
                     .S = case_num(c, "disjoining", "S"),
                     .hstar = case_num(c, "disjoining", "h_star"),
                     .n = case_int(c, "disjoining", "n"),
                     .m = case_int(c, "disjoining", "m"),
                     .gap_mode = strcmp(case_str(c, "kinematics", "mode"), "linear") ? GAP_FHS : GAP_LINEAR,
                     .b0 = case_num(c, "kinematics", "b0"),
                     .b1 = case_num(c, "kinematics", "b1"),
                     .t_c = case_num(c, "kinematics", "t_c"),
                     .h0 = case_num(c, "kinematics", "h0"),
                     .V = case_num(c, "kinematics", "V"),
                     .P_ref = d.Estar};
  film_phys_init(&d.ph);
  d.o = (filmts_opts){.t0 = 0,
                      .t_end = case_num(c, "kinematics", "t_end"),
                      .dt0 = case_num(c, "solver", "dt0"),
                      .dt_min = case_num(c, "solver", "dt_min"),
                      .dt_max = case_num(c, "solver", "dt_max"),
                      .rtol = case_num(c, "solver", "rtol"),
                      .atol_h = case_num(c, "solver", "atol_h"),
                      .snes_rtol = case_num(c, "solver", "snes_rtol"),
                      .snes_atol = case_num(c, "solver", "snes_atol"),
                      .snes_stol = case_num(c, "solver", "snes_stol"),
                      .max_steps = case_int(c, "solver", "max_steps"),
                      .lag_jacobian = case_int(c, "solver", "lag_jacobian"),
                      .newton_keep = case_num(c, "solver", "newton_keep"),
                      .scheme = strcmp(case_str(c, "solver", "scheme"), "beuler") ? FILMTS_BDF2 : FILMTS_BEULER};
  double dr = case_num(c, "film", "dr"), dr_cl = case_num(c, "film", "dr_cl");
  double growth = case_num(c, "film", "grid_growth");
  d.W = dr_cl < dr ? case_num(c, "film", "cl_window") : 0;
  d.dr_cl = dr_cl, d.growth = growth;
  d.dr_watch = case_num(c, "film", "dr_watch") > 0 ? case_num(c, "film", "dr_watch") : dr_cl;
  double dh = case_num(c, "defect", "dh"), rd = case_num(c, "defect", "r_d");
  d.r_def = dh > 0 ? rd + d.w_d : INFINITY;
  double *prev_g = NULL, *prev_x = NULL;
  size_t prev_ng = 0;
  if (resume) {
    if (read_run(&d, err, len)) goto done_fop;
    size_t ns = d.series.n / S_NCOL;
    /* the full-resolution state of the last step */
    if (read_state(&d, &prev_g, &prev_ng, &prev_x, err, len)) goto done_fop;
    d.o.t0 = d.series.v[(ns - 1) * S_NCOL + S_T];
    d.o.dt0 = fmax(d.series.v[(ns - 1) * S_NCOL + S_DT], d.o.dt_min * 10);
    d.steps = (int)ns - 1;
    for (size_t i = 0; i < ns; i++) { /* events found before the stop */
      double t = d.series.v[i * S_NCOL + S_T], rcl = d.series.v[i * S_NCOL + S_RCL];
      if (isnan(d.t_d) && !isnan(rcl)) {
        d.t_d = t;
        d.r_cs = rim_radius(d.H.v + (i ? i - 1 : 0) * n, d.r, n, d.w_d);
      }
      if (!isnan(d.r_cs) && isnan(d.t_cs) && rcl >= d.r_cs) d.t_cs = t;
    }
    fprintf(stderr, "wetad: resuming at t = %.6g s (step %d)\n", d.o.t0, d.steps);
    if (d.stop_rcs && !isnan(d.t_cs)) d.o.t_end = d.o.t0; /* already done */
  }
  d.tty = isatty(2);
  d.last_ckpt = d.last_print = util_now();
  double t_run0 = util_now(), t = d.o.t0;
  char ferr[1024] = "";
  int frun = 0;
  set_windows(&d, NULL, NULL, 0, R_out); /* the defect's window */
  /* grid loop: the film runs on a grid with fine windows at the contact
   * lines; when a line nears a window's edge the grid is rebuilt */
  while (1) {
    free(d.g);
    d.g = NULL;
    if (resume && prev_g && d.steps > 0 && d.regrids == 0 && !d.regrid) {
      /* resume on the stored grid itself: nothing to interpolate */
      d.ng = prev_ng;
      d.g = malloc(prev_ng * sizeof *d.g);
      if (d.g) memcpy(d.g, prev_g, prev_ng * sizeof *d.g);
      set_windows(&d, prev_x, prev_g, prev_ng, R_out);
    } else {
      d.ng = make_grid(R_out, dr, dr_cl, growth, d.gw, d.ngw, &d.g);
    }
    size_t ng = d.ng;
    double *s = malloc(ng * sizeof *s), *zd = malloc(ng * sizeof *zd);
    double *Gz = elastic ? malloc(ng * ng * sizeof *Gz) : NULL;
    double *Gr = elastic ? malloc(ng * ng * sizeof *Gr) : NULL;
    free(x);
    x = malloc(2 * ng * sizeof *x);
    free(d.q);
    d.q = malloc(ng * sizeof *d.q);
    free(d.Gsub);
    d.Gsub = d.fsub ? malloc(ng * ng * sizeof *d.Gsub) : NULL;
    double *Grs = d.fsub ? malloc(ng * ng * sizeof *Grs) : NULL;
    if (!ng || !s || !zd || !x || !d.q || (elastic && (!Gz || !Gr)) || (d.fsub && (!d.Gsub || !Grs)) ||
        (elastic && filmop_build(&fop, d.g, ng, Gz, Gr)) ||
        (d.fsub && filmop_build(d.fsub, d.g, ng, d.Gsub, Grs))) {
      free(s), free(zd), free(Gz), free(Gr), free(Grs);
      snprintf(err, len, "out of memory (film grid of %zu nodes)", ng);
      goto done_fop;
    }
    if (d.fsub) { /* both solids open the gap; both surfaces drag the liquid (Eq. 2.18) */
      if (!elastic) {
        free(s), free(zd), free(Grs);
        snprintf(err, len, "%s: [substrate] model = elastic needs [film] elastic = on", c->path);
        goto done_fop;
      }
      for (size_t i = 0; i < ng * ng; i++) Gz[i] += d.Gsub[i], Gr[i] += Grs[i];
    }
    free(Grs);
    for (size_t i = 0; i < ng; i++) {
      s[i] = d.R - sqrt(d.R * d.R - d.g[i] * d.g[i]);
      zd[i] = topography(&d, dh, rd, d.g[i]);
    }
    film_mesh_free(&d.fm);
    int frc = film_mesh_axi(&d.fm, ng, d.g, Gz, Gr, s, zd);
    free(s), free(zd), free(Gz), free(Gr);
    if (frc) {
      snprintf(err, len, "out of memory");
      goto done_fop;
    }
    if (d.fm.Gz && !strcmp(case_str(c, "solver", "linear"), "schur") && filmts_schur(&d.fm, ferr, sizeof ferr)) {
      snprintf(err, len, "%s: %s", c->path, ferr);
      goto done_fop;
    }
    if (prev_x) { /* move the state onto the new grid */
      double V0 = 0, V1;
      for (size_t i = 0; i < ng; i++) {
        x[i] = interp(prev_x, prev_g, prev_ng, d.g[i]);
        x[ng + i] = interp(prev_x + prev_ng, prev_g, prev_ng, d.g[i]);
      }
      film_mesh old;
      if (film_mesh_axi(&old, prev_ng, prev_g, NULL, NULL, prev_x, prev_x) == 0) {
        V0 = film_volume(&old, &d.ph, prev_x);
        film_mesh_free(&old);
      }
      V1 = film_volume(&d.fm, &d.ph, x);
      if (V0 > 0) d.vol_jump = fmax(d.vol_jump, fabs(V1 / V0 - 1));
    } else if (film_initial(&d.fm, &d.ph, 0, x)) {
      snprintf(err, len, "%s: no consistent initial film (gap b0 must leave h > 0 everywhere)", c->path);
      goto done_fop;
    }
    d.regrid = 0;
    /* A TS that fails even at dt_min is restarted from its last accepted
     * state with FIXED_STEPS steps of a tenth of the last accepted dt and
     * no error control, then adaptive again.  Measured: where the rim of a
     * (4, 3) contact ruptures (h 18 -> 5 nm in ~3 ms), BDF2's error
     * estimate stayed at ~3 tolerances from dt = 1e-3 s down to 1e-10 s
     * (Newton converging in 4-5 iterations at every dt) and the run stopped;
     * fixed steps of 1e-4 s went through with 3 Newton iterations each.
     * A run that still cannot go on after three restarts stops. */
    for (int tries = 0;;) {
      frun = d.o.t_end > d.o.t0 ? filmts_run(&d.fm, &d.ph, &d.o, x, &t, on_step, &d, ferr, sizeof ferr) : 0;
      size_t ns = d.series.n / S_NCOL;
      if (!frun && d.o.fixed_steps > 0 && !d.regrid && !d.stopped && t < d.o.t_end) {
        d.o.fixed_steps = 0; /* through the hard part: adaptive again */
        d.o.t0 = t;
        d.o.dt0 = d.series.v[(ns - 1) * S_NCOL + S_DT];
        continue;
      }
      d.o.fixed_steps = 0;
      if (!frun || tries++ == 3 || d.series.n == 0) break;
      fprintf(stderr, "%swetad: %s; restarting the time integrator at t = %.6g s with %d fixed steps\n",
              d.tty ? "\n" : "", ferr, t, FIXED_STEPS);
      d.o.t0 = t;
      d.o.dt0 = fmax(0.1 * d.series.v[(ns - 1) * S_NCOL + S_DT], d.o.dt_min * 10);
      d.o.fixed_steps = FIXED_STEPS;
      d.restarts++;
    }
    if (frun || !d.regrid) break;
    /* regrid around the contact line */
    if (snapshot(&d, t, x)) {
      snprintf(err, len, "out of memory");
      goto done_fop;
    }
    free(prev_g), free(prev_x);
    prev_g = malloc(ng * sizeof *prev_g);
    prev_x = malloc(2 * ng * sizeof *prev_x);
    if (!prev_g || !prev_x) {
      snprintf(err, len, "out of memory");
      goto done_fop;
    }
    memcpy(prev_g, d.g, ng * sizeof *prev_g);
    memcpy(prev_x, x, 2 * ng * sizeof *prev_x);
    prev_ng = ng;
    size_t ns = d.series.n / S_NCOL;
    set_windows(&d, x, d.g, ng, R_out);
    d.o.t0 = t;
    d.o.dt0 = d.series.v[(ns - 1) * S_NCOL + S_DT];
    d.regrids++;
  }
  if (snapshot(&d, t, x)) {
    snprintf(err, len, "out of memory");
    goto done_fop;
  }
  double t_film = util_now() - t_run0;
  size_t ns = d.series.n / S_NCOL;
  if (ns) {
    const double *last = d.series.v + (ns - 1) * S_NCOL;
    progress(&d, last[S_T], last[S_DT], (int)last[S_ITS], last[S_HMIN], last[S_RCL], 1);
    if (d.tty) fputc('\n', stderr);
  }
  if (write_run(&d, frun ? "failed" : "done", frun ? ferr : NULL)) {
    snprintf(err, len, "cannot write %s/run.h5", p->dir);
    goto done_fop;
  }
  double tp0 = util_now();
  char gerr[2048] = "";
  double mismatch = frun ? NAN : getdp_check(&d, &fop, &op, case_int(c, "output", "getdp_checks"), gerr, sizeof gerr);
  if (d.fsub && !frun && !gerr[0]) {
    double ms = getdp_check(&d, d.fsub, &op_sub, case_int(c, "output", "getdp_checks"), gerr, sizeof gerr);
    mismatch = isnan(ms) ? ms : fmax(mismatch, ms);
  }
  if (gerr[0]) fprintf(stderr, "wetad: getdp cross-check failed: %s\n", gerr);
  dewet_summary sm;
  extract(&d, &sm);
  double t_post = util_now() - tp0;
  if (write_summary(&d, &sm, util_now() - wall0, t_mesh, t_op, t_film, t_post, mismatch,
                    frun ? "failed" : "done")) {
    snprintf(err, len, "cannot write %s/summary.json", p->dir);
    goto done_fop;
  }
  if (frun) {
    snprintf(err, len, "%s: %s; everything up to t = %.6g s is in %s/run.h5, continue with "
             "`wetad run %s --resume`", c->path, ferr, t, p->dir, c->path);
    goto done_fop;
  }
  printf("dewetting: t_d = %.4g s, r_cs = %.4g um, t_cs = %.4g s, %zu steps, wall %.1f s "
         "(film %.1f s), getdp mismatch %.2e\n",
         sm.t_d, sm.r_cs * 1e6, sm.t_cs, sm.steps, util_now() - wall0, t_film, mismatch);
  printf("results: %s/run.h5, %s/summary.json\n", p->dir, p->dir);
  rc = 0;
done_fop:
  filmop_free(&fop);
  filmop_free(&fsub);
  free(prev_g);
  free(prev_x);
done:
  free(x);
  free(d.g);
  free(d.last_x);
  free(d.snaps.v);
  free(d.r);
  free(d.q);
  free(d.series.v);
  free(d.H.v);
  free(d.P.v);
  film_mesh_free(&d.fm);
  elastic_op_free(&op);
  elastic_op_free(&op_sub);
  free(d.Gsub);
  free(d.U.v);
  free(d.prof.v);
  return rc;
}
