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

/* the vertex of the parabola through (m - 1, a), (m, b), (m + 1, c): its
 * offset from m (0 when it is not a maximum) */
static double vertex(double a, double b, double c) {
  double den = a - 2 * b + c;
  return den < 0 ? 0.5 * (a - c) / den : 0;
}

void thread_selected(const double *t, const double *amp, const unsigned char *span, const double *const *W, size_t ns,
                    size_t ny, double Ly, double *lambda, double *sigma) {
  size_t M = thread_modes_max(ny), ihi = ns;
  *lambda = *sigma = NAN;
  for (size_t i = 0; i < ns && ihi == ns; i++)
    if (amp[i] >= THREAD_NONLINEAR_AMP && span[i]) ihi = i;
  if (ihi == ns || ihi < 3) return;
  /* the selected mode: the spectrum's peak at t_hi, refined in ln a */
  size_t best = 1;
  for (size_t m = 2; m <= M; m++)
    if (thread_width_amp(W[ihi], ny, m) > thread_width_amp(W[ihi], ny, best)) best = m;
  double la[3] = {NAN, NAN, NAN}, off = 0;
  if (best > 1 && best < M) {
    for (int k = 0; k < 3; k++) la[k] = log(thread_width_amp(W[ihi], ny, best - 1 + (size_t)k));
    off = vertex(la[0], la[1], la[2]);
  }
  *lambda = Ly / ((double)best + off);
  /* the growth rates of the peak and its neighbours over the last
   * THREAD_EFOLDS e-folds of the peak's amplitude before t_hi, at the vertex */
  double a_hi = thread_width_amp(W[ihi], ny, best), a_lo = a_hi * exp(-THREAD_EFOLDS);
  size_t ilo = ihi;
  while (ilo > 0 && thread_width_amp(W[ilo - 1], ny, best) > a_lo) ilo--;
  if (ilo > 0) ilo--;
  if (ihi - ilo < 2) return;
  double sg[3] = {NAN, NAN, NAN};
  for (int k = 0; k < 3; k++) {
    size_t m = best - 1 + (size_t)k;
    if (m < 1 || m > M) continue;
    double St = 0, Sa = 0, Stt = 0, Sta = 0, cnt = 0;
    for (size_t i = ilo; i <= ihi; i++) {
      double a = thread_width_amp(W[i], ny, m);
      if (!(a > 0)) continue;
      St += t[i], Sa += log(a), Stt += t[i] * t[i], Sta += t[i] * log(a), cnt++;
    }
    double den = cnt * Stt - St * St;
    if (cnt >= 3 && den > 0) sg[k] = (cnt * Sta - St * Sa) / den;
  }
  *sigma = isfinite(sg[0]) && isfinite(sg[2]) ? sg[1] + 0.5 * off * (sg[2] - sg[0]) + 0.5 * off * off * (sg[0] - 2 * sg[1] + sg[2])
                                              : sg[1];
}
