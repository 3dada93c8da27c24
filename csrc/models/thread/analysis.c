/* analysis.c -- see analysis.h. */
#include "models/thread/analysis.h"

#include <math.h>
#include <stdlib.h>

thread_drops thread_droplets(const thread_grid *g, const double *h, double hc, int *lab, size_t *stack, double *uy) {
  size_t nx = g->nx, ny = g->ny, n = nx * ny;
  double dy = g->Ly / (double)ny;
  thread_drops r = {0, 0, 0, 0, 0};
  for (size_t i = 0; i < n; i++) lab[i] = h[i] > hc ? -1 : 0;
  int nlab = 0;
  for (size_t s = 0; s < n; s++) {
    if (lab[s] != -1) continue;
    nlab++;
    size_t top = 0;
    stack[top++] = s, lab[s] = nlab, uy[s] = g->xy[2 * s + 1];
    double A = 0, Sx = 0, Sy = 0, Sxx = 0, Syy = 0, Sxy = 0, ylo = INFINITY, yhi = -INFINITY;
    int axis = 0, span = 0;
    size_t cells = 0;
    while (top) { /* y unwrapped along the walk: a patch met again one period on wraps round */
      size_t k = stack[--top], i = k / ny, j = k % ny;
      double a = g->a[k], x = g->xy[2 * k], y = uy[k];
      A += a, Sx += a * x, Sy += a * y, Sxx += a * x * x, Syy += a * y * y, Sxy += a * x * y, cells++;
      ylo = fmin(ylo, y), yhi = fmax(yhi, y), axis |= i == 0;
      size_t nb[4] = {i > 0 ? k - ny : k, i + 1 < nx ? k + ny : k, i * ny + (j + 1) % ny, i * ny + (j + ny - 1) % ny};
      double yn[4] = {y, y, y + dy, y - dy};
      for (int q = 0; q < 4; q++) {
        size_t m = nb[q];
        if (lab[m] == -1) lab[m] = nlab, uy[m] = yn[q], stack[top++] = m;
        else if (lab[m] == nlab && fabs(uy[m] - yn[q]) > 0.5 * g->Ly) span = 1;
      }
    }
    span |= yhi - ylo >= g->Ly - 1.5 * dy;
    r.wet += 2 * A; /* with its mirror image */
    if (span) {
      r.spanning = 1;
      continue;
    }
    if (cells < THREAD_MIN_CELLS) continue;
    double my = Sy / A, Iyy = Syy / A - my * my, Ixx, Ixy;
    if (axis) { /* with its mirror image: centred on x = 0, symmetric */
      Ixx = Sxx / A, Ixy = 0;
    } else {
      double mx = Sx / A;
      Ixx = Sxx / A - mx * mx, Ixy = Sxy / A - mx * my;
    }
    double tr = 0.5 * (Ixx + Iyy), det = sqrt(fmax(0.25 * (Ixx - Iyy) * (Ixx - Iyy) + Ixy * Ixy, 0));
    double asp = sqrt((tr + det) / fmax(tr - det, 1e-300));
    int count = axis ? 1 : 2;
    r.ndrop += count, r.asp_max = fmax(r.asp_max, asp), r.asp_mean += count * asp;
  }
  if (r.ndrop) r.asp_mean /= r.ndrop;
  return r;
}

void thread_width(const thread_grid *g, const double *h, double hc, double *W) {
  size_t nx = g->nx, ny = g->ny;
  for (size_t j = 0; j < ny; j++) {
    const double *c = h + j; /* the row: c[i ny] */
    double w = 0;
    if (c[0] > hc) {
      size_t i = 1;
      while (i < nx && c[i * ny] > hc) i++;
      w = 2 * (i < nx ? ((double)(i - 1) + (c[(i - 1) * ny] - hc) / (c[(i - 1) * ny] - c[i * ny])) * g->dx : g->Lx);
    }
    W[j] = w;
  }
}

void thread_section(const thread_grid *g, const double *h, double h0, double *S) {
  size_t nx = g->nx, ny = g->ny;
  double dy = g->Ly / (double)ny;
  for (size_t j = 0; j < ny; j++) {
    double v = 0;
    for (size_t i = 0; i < nx; i++) v += g->a[i * ny + j] * (h[i * ny + j] - h0);
    S[j] = 2 * v / dy;
  }
}

double thread_width_amp(const double *W, size_t ny, size_t m) {
  double re = 0, im = 0, mean = 0;
  for (size_t j = 0; j < ny; j++) {
    double ph = 2 * M_PI * (double)(m * j % ny) / (double)ny;
    re += W[j] * cos(ph), im += W[j] * sin(ph), mean += W[j];
  }
  return mean > 0 ? 2 * hypot(re, im) / mean : 0;
}

size_t thread_modes_max(size_t ny) { return ny / 2 < THREAD_MODES_MAX ? ny / 2 : THREAD_MODES_MAX; }

void thread_width_mode(const double *W, size_t ny, int *mode, double *amp) {
  *mode = 0, *amp = 0;
  for (size_t m = 1; m <= thread_modes_max(ny); m++) {
    double a = thread_width_amp(W, ny, m);
    if (a > *amp) *amp = a, *mode = (int)m;
  }
}

void thread_fastest(const double *t, const double *amp, const unsigned char *span, const double *const *W, size_t ns,
                    size_t ny, double Ly, double *lambda, double *sigma) {
  size_t M = thread_modes_max(ny), ihi = ns;
  *lambda = *sigma = NAN;
  for (size_t i = 0; i < ns && ihi == ns; i++)
    if (amp[i] >= THREAD_NONLINEAR_AMP && span[i]) ihi = i;
  if (ihi == ns || ihi < 4) return;
  size_t ilo = 0; /* the end of the initial transient: the largest mode's smallest amplitude before t_hi */
  for (size_t i = 1; i < ihi; i++)
    if (amp[i] < amp[ilo]) ilo = i;
  if (ihi - ilo < 3) ilo = ihi >= 3 ? ihi - 3 : 0;
  double tlo = t[ilo], amax = 0;
  double *sg = malloc((M + 2) * sizeof *sg);
  if (!sg) return;
  for (size_t m = 1; m <= M; m++) amax = fmax(amax, thread_width_amp(W[ihi], ny, m));
  size_t best = 0;
  for (size_t m = 1; m <= M; m++) {
    sg[m] = -INFINITY;
    if (thread_width_amp(W[ihi], ny, m) < THREAD_BAND * amax) continue;
    double St = 0, Sa = 0, Stt = 0, Sta = 0, cnt = 0;
    for (size_t i = 0; i <= ihi; i++) {
      if (t[i] < tlo) continue;
      double a = thread_width_amp(W[i], ny, m);
      if (!(a > 0)) continue;
      double la = log(a);
      St += t[i], Sa += la, Stt += t[i] * t[i], Sta += t[i] * la, cnt++;
    }
    double den = cnt * Stt - St * St;
    if (cnt >= 3 && den > 0) sg[m] = (cnt * Sta - St * Sa) / den;
    if (isfinite(sg[m]) && (!best || sg[m] > sg[best])) best = m;
  }
  /* the parabola sigma = c0 + c1 m + c2 m^2 by least squares through the
   * (up to) THREAD_FIT_MODES fastest modes of the band: its vertex */
  size_t use[THREAD_FIT_MODES], nu = 0;
  for (size_t k = 0; k < THREAD_FIT_MODES; k++) { /* the fastest, then the next, ... */
    size_t pick = 0;
    for (size_t m = 1; m <= M; m++) {
      int taken = 0;
      for (size_t q = 0; q < nu; q++) taken |= use[q] == m;
      if (!taken && isfinite(sg[m]) && (!pick || sg[m] > sg[pick])) pick = m;
    }
    if (pick) use[nu++] = pick;
  }
  if (best) *lambda = Ly / (double)best, *sigma = sg[best];
  if (nu >= 3) {
    double S[5] = {0}, T[3] = {0}, lo = INFINITY, hi = 0; /* sums of m^0..4 and of sigma m^0..2 */
    for (size_t q = 0; q < nu; q++) {
      double x = (double)use[q], p = 1;
      for (int e = 0; e < 5; e++) S[e] += p, p *= x;
      T[0] += sg[use[q]], T[1] += sg[use[q]] * x, T[2] += sg[use[q]] * x * x;
      lo = fmin(lo, x), hi = fmax(hi, x);
    }
    /* the 3 x 3 normal equations by Cramer's rule */
    double a[3][3] = {{S[0], S[1], S[2]}, {S[1], S[2], S[3]}, {S[2], S[3], S[4]}}, c[3];
    double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                 a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    for (int k = 0; k < 3 && det != 0; k++) {
      double b[3][3];
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) b[i][j] = j == k ? T[i] : a[i][j];
      c[k] = (b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) - b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0]) +
              b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0])) / det;
    }
    double mv = det != 0 && c[2] < 0 ? -c[1] / (2 * c[2]) : NAN;
    if (mv >= lo && mv <= hi) *lambda = Ly / mv, *sigma = c[0] + c[1] * mv + c[2] * mv * mv;
  }
  free(sg);
}
