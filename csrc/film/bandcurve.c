/* bandcurve.c -- the line band round any curve (see band.h
 * band_build_curve): a dry spot's line that is not star-shaped about its
 * defect (an edge spot's crescent along the perimeter, issue 20; droplets,
 * lines meeting round pillars). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "film/band.h"
#include "film/band_int.h"

/* the periodic polygon the curve stands for: a closed curve itself, an open
 * one (both ends on the plane y = 0) with its mirror image, reversed, so
 * that the closed polygon is symmetric under y -> -y; its points into *q
 * (m of them, no repeated end) */
static int unfold(const double *p, size_t n, int closed, double **q, size_t *m) {
  *m = closed ? n : 2 * n - 2;
  *q = malloc(2 * *m * sizeof **q);
  if (!*q) return -1;
  memcpy(*q, p, 2 * n * sizeof *p);
  if (!closed)
    for (size_t i = 1; i + 1 < n; i++) { /* n - 2 .. 1, mirrored */
      size_t k = n + i - 1, src = n - 1 - i;
      (*q)[2 * k] = p[2 * src], (*q)[2 * k + 1] = -p[2 * src + 1];
    }
  return 0;
}

/* the closed polygon q (m points) resampled uniformly in arc length (M
 * points, the first at q's first point) and low-pass filtered: its Fourier
 * series in arc length up to the modes of wavelength lam (a contour read off
 * a mesh is polygonal at its triangles' size; the band only has to follow
 * the line).  Into out (2 M); the polygon's length to *L. */
static int lowpass(const double *q, size_t m, size_t M, double lam, double *out, double *L) {
  double *cum = malloc((m + 1) * sizeof *cum), *u = malloc(2 * M * sizeof *u);
  if (!cum || !u) return free(cum), free(u), -1;
  cum[0] = 0;
  for (size_t i = 0; i < m; i++) {
    size_t j = (i + 1) % m;
    cum[i + 1] = cum[i] + hypot(q[2 * j] - q[2 * i], q[2 * j + 1] - q[2 * i + 1]);
  }
  *L = cum[m];
  size_t a = 0;
  for (size_t k = 0; k < M; k++) {
    double s = *L * (double)k / (double)M;
    while (a + 1 < m && cum[a + 1] <= s) a++;
    size_t b = (a + 1) % m;
    double f = cum[a + 1] > cum[a] ? (s - cum[a]) / (cum[a + 1] - cum[a]) : 0;
    u[2 * k] = q[2 * a] + f * (q[2 * b] - q[2 * a]), u[2 * k + 1] = q[2 * a + 1] + f * (q[2 * b + 1] - q[2 * a + 1]);
  }
  /* the modes of wavelength >= lam, and the fundamental always: a line
   * shorter than lam (a young spot, its equivalent radius below lam / 2 pi)
   * would otherwise be its centroid alone, a point round which no band can
   * be built (a (5, 4) spot on the small lens at its first band, 2A/L = 73
   * nm, L = 0.46 um against lam = 0.75 um: the layers folded over) */
  size_t K = (size_t)floor(*L / lam);
  if (K < 1) K = 1;
  if (K > M / 4) K = M / 4;
  memset(out, 0, 2 * M * sizeof *out);
  for (size_t kk = 0; kk <= K; kk++) {
    double cx = 0, sx = 0, cy = 0, sy = 0;
    for (size_t k = 0; k < M; k++) {
      double arg = 2 * M_PI * (double)kk * (double)k / (double)M, c = cos(arg), s = sin(arg);
      cx += c * u[2 * k], sx += s * u[2 * k], cy += c * u[2 * k + 1], sy += s * u[2 * k + 1];
    }
    double w = kk == 0 || 2 * kk == M ? 1.0 / (double)M : 2.0 / (double)M;
    for (size_t k = 0; k < M; k++) {
      double arg = 2 * M_PI * (double)kk * (double)k / (double)M, c = cos(arg), s = sin(arg);
      out[2 * k] += w * (cx * c + sx * s), out[2 * k + 1] += w * (cy * c + sy * s);
    }
  }
  free(cum), free(u);
  return 0;
}

/* the distance from p along the unit direction d to the polyline's nearest
 * segment that does not hold p's own neighbourhood (segments within `skip`
 * of index j); INFINITY if none */
static double ray_hit(const double *line, size_t np, int closed, size_t j, const double *d, size_t skip) {
  const double *p = line + 2 * j;
  double best = INFINITY;
  size_t ns = closed ? np : np - 1;
  for (size_t i = 0; i < ns; i++) {
    size_t i1 = (i + 1) % np;
    size_t dj = i > j ? i - j : j - i;
    if (closed && dj > np / 2) dj = np - dj;
    if (dj <= skip || (i1 == j)) continue;
    const double *a = line + 2 * i, *b = line + 2 * i1;
    double ex = b[0] - a[0], ey = b[1] - a[1], den = d[0] * ey - d[1] * ex;
    if (den == 0) continue;
    double wx = a[0] - p[0], wy = a[1] - p[1];
    double t = (wx * ey - wy * ex) / den, s = (wx * d[1] - wy * d[0]) / den;
    if (t > 0 && s >= 0 && s <= 1) best = fmin(best, t);
  }
  return best;
}

int band_curve_line(int kind, const double *pts, size_t npts, double dt, double lam, double **line, size_t *np) {
  int closed = kind == 2;
  double *q = NULL, *sm = NULL, L;
  size_t m;
  *line = NULL, *np = 0;
  if (npts < 3 || !(dt > 0) || unfold(pts, npts, closed, &q, &m)) return -1;
  double Lq = 0;
  for (size_t i = 0; i < m; i++) Lq += hypot(q[2 * ((i + 1) % m)] - q[2 * i], q[2 * ((i + 1) % m) + 1] - q[2 * i + 1]);
  /* the resampling at a quarter of dt (even, so that the open curve's far
   * end is a sample) */
  size_t M = 2 * (size_t)ceil(Lq / (dt / 4) / 2);
  if (M < 64) M = 64;
  sm = malloc(2 * M * sizeof *sm);
  if (!sm || lowpass(q, m, M, lam, sm, &L)) return free(q), free(sm), -1;
  free(q);
  /* the open curve's half: samples 0 .. M/2 (the unfolded polygon's first
   * point is the curve's first end; its far end is at half the length, the
   * two halves being mirror images) */
  size_t half = closed ? M : M / 2 + 1;
  double Lc = closed ? L : L / 2;
  size_t nseg = (size_t)ceil(Lc / dt);
  if (nseg < 8) nseg = 8;
  *np = closed ? nseg : nseg + 1;
  *line = malloc(2 * *np * sizeof **line);
  if (!*line) return free(sm), *np = 0, -1;
  for (size_t j = 0; j < *np; j++) {
    double x = (double)j / (double)nseg * (double)(closed ? M : M / 2);
    size_t a = (size_t)floor(x);
    if (a >= half - 1 && !closed) a = half - 2;
    double f = x - (double)a;
    size_t a1 = (a + 1) % M;
    (*line)[2 * j] = sm[2 * a] + f * (sm[2 * a1] - sm[2 * a]);
    (*line)[2 * j + 1] = sm[2 * a + 1] + f * (sm[2 * a1 + 1] - sm[2 * a + 1]);
  }
  free(sm);
  return 0;
}

double band_curve_radius(int kind, const double *pts, size_t npts, double phi0, double dt, double lam) {
  band b = {.kind = kind};
  if (band_curve_line(kind, pts, npts, dt, lam, &b.line, &b.np)) return NAN;
  double in, out;
  band_curvature(&b, phi0, &in, &out);
  free(b.line);
  return fmin(in, out);
}

int band_build_curve(int kind, const double *pts, size_t npts, double phi0, double r_max, const band_opts *o,
                     band *b, char *err, size_t len) {
  if (band_init(b, kind, NAN, NAN, o, npts, "points", err, len)) return -1;
  if (kind == 0 && fabs(phi0 - M_PI) > 1e-12) {
    snprintf(err, len, "a band round a curve from one mirror plane to the other needs phi0 = 180 deg (both planes on "
             "y = 0), not %g deg", phi0 * 180 / M_PI);
    return -1;
  }
  int closed = kind == 2;
  if (!closed && (fabs(pts[1]) > 1e-9 * fabs(pts[0]) + 1e-15 ||
                  fabs(pts[2 * npts - 1]) > 1e-9 * fabs(pts[2 * npts - 2]) + 1e-15)) {
    snprintf(err, len, "an open curve's ends must lie on the mirror plane y = 0 (they are at y = %g, %g m)", pts[1],
             pts[2 * npts - 1]);
    return -1;
  }
  if (band_curve_line(kind, pts, npts, o->dt, fmax(o->lam, 8 * o->dt), &b->line, &b->np)) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  /* the room on each side: half the distance along the normal to the
   * line's other parts (a crescent's two sides across its dry region, two
   * lines across a wet neck), the line's own neighbourhood (within 2 core
   * half-widths of arc) left out */
  double win = INFINITY, wout = INFINITY, ds = hypot(b->line[2] - b->line[0], b->line[3] - b->line[1]);
  size_t skip = (size_t)ceil(2 * fmax(o->w_in, o->w_out) / ds) + 1;
  for (size_t j = 0; j < b->np; j++) {
    size_t jm = closed ? (j + b->np - 1) % b->np : (j ? j - 1 : 0), jp = closed ? (j + 1) % b->np : (j + 1 < b->np ? j + 1 : j);
    double tx = b->line[2 * jp] - b->line[2 * jm], ty = b->line[2 * jp + 1] - b->line[2 * jm + 1], t = hypot(tx, ty);
    double nw[2] = {ty / t, -tx / t}, nd[2] = {-ty / t, tx / t}; /* into the wet side, into the dry side */
    win = fmin(win, ray_hit(b->line, b->np, closed, j, nd, skip) / 2);
    wout = fmin(wout, ray_hit(b->line, b->np, closed, j, nw, skip) / 2);
  }
  return band_finish(b, phi0, r_max, win, wout, o, err, len);
}
