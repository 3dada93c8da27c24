/* fftop.c -- the half-space normal operator on a uniform grid by FFT
 * (see fftop.h). */
#include "solid/fftop.h"

#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct fftop {
  size_t nx, ny;      /* the caller's cells */
  int mx, my;         /* mirror planes x = 0, y = 0 */
  size_t NX, NY;      /* the full field (with the images) */
  size_t MX, MY;      /* padded: 2 NX x 2 NY */
  double *buf;        /* MX x MY real */
  fftw_complex *Kh;   /* the kernel's transform, scaled by 1 / (MX MY) */
  fftw_complex *w;    /* MX x (MY / 2 + 1) */
  fftw_plan fwd, bwd;
};

/* ln(Y + R), R = |(X, Y)|, without cancellation for Y < 0 ((Y + R)(R - Y) = X^2) */
static double log_y_plus_r(double X, double Y, double R) { return Y >= 0 ? log(Y + R) : log(X * X / (R - Y)); }

/* an antiderivative of 1/R in X and Y: G = X ln(Y + R) + Y ln(X + R)
 * (d^2 G / dX dY = 1/R; the terms vanish with their prefactor) */
static double G(double X, double Y) {
  double R = hypot(X, Y), g = 0;
  if (X != 0) g += X * log_y_plus_r(X, Y, R);
  if (Y != 0) g += Y * log_y_plus_r(Y, X, R);
  return g;
}

double fftop_cell_kernel(double x, double y, double dx, double dy, double Estar) {
  double a = 0.5 * dx, b = 0.5 * dy;
  double I = G(x + a, y + b) - G(x + a, y - b) - G(x - a, y + b) + G(x - a, y - b);
  return I / (M_PI * Estar);
}

fftop *fftop_new(size_t nx, size_t ny, double dx, double dy, double Estar, int mirror_x, int mirror_y) {
  if (!nx || !ny || !(dx > 0) || !(dy > 0) || !(Estar > 0)) return NULL;
  fftop *op = calloc(1, sizeof *op);
  if (!op) return NULL;
  op->nx = nx, op->ny = ny, op->mx = mirror_x != 0, op->my = mirror_y != 0;
  op->NX = nx * (1 + (size_t)op->mx), op->NY = ny * (1 + (size_t)op->my);
  op->MX = 2 * op->NX, op->MY = 2 * op->NY;
  size_t MX = op->MX, MY = op->MY, MYc = MY / 2 + 1;
  op->buf = fftw_malloc(MX * MY * sizeof *op->buf);
  op->Kh = fftw_malloc(MX * MYc * sizeof *op->Kh);
  op->w = fftw_malloc(MX * MYc * sizeof *op->w);
  if (!op->buf || !op->Kh || !op->w) {
    fftop_free(op);
    return NULL;
  }
  op->fwd = fftw_plan_dft_r2c_2d((int)MX, (int)MY, op->buf, op->w, FFTW_ESTIMATE);
  op->bwd = fftw_plan_dft_c2r_2d((int)MX, (int)MY, op->w, op->buf, FFTW_ESTIMATE);
  if (!op->fwd || !op->bwd) {
    fftop_free(op);
    return NULL;
  }
  /* the kernel at the offsets (k dx, l dy), |k| < NX, |l| < NY, wrapped
   * (index k mod MX); the offset +-NX never occurs and stays 0 */
  memset(op->buf, 0, MX * MY * sizeof *op->buf);
  long NXl = (long)op->NX, NYl = (long)op->NY;
  for (long k = 1 - NXl; k < NXl; k++)
    for (long l = 1 - NYl; l < NYl; l++) {
      size_t I = (size_t)(k < 0 ? k + (long)MX : k), J = (size_t)(l < 0 ? l + (long)MY : l);
      op->buf[I * MY + J] = fftop_cell_kernel((double)k * dx, (double)l * dy, dx, dy, Estar);
    }
  fftw_execute(op->fwd);
  double s = 1.0 / ((double)MX * (double)MY);
  for (size_t i = 0; i < MX * MYc; i++) op->Kh[i][0] = s * op->w[i][0], op->Kh[i][1] = s * op->w[i][1];
  return op;
}

void fftop_free(fftop *op) {
  if (!op) return;
  if (op->fwd) fftw_destroy_plan(op->fwd);
  if (op->bwd) fftw_destroy_plan(op->bwd);
  fftw_free(op->buf), fftw_free(op->Kh), fftw_free(op->w);
  free(op);
}

/* the full field's row of the caller's cell i (mirror: the images first) */
static size_t full_x(const fftop *op, size_t i) { return op->mx ? op->nx + i : i; }
static size_t full_y(const fftop *op, size_t j) { return op->my ? op->ny + j : j; }

void fftop_apply(fftop *op, const double *p, double *u) {
  size_t nx = op->nx, ny = op->ny, MY = op->MY, MYc = MY / 2 + 1;
  memset(op->buf, 0, op->MX * MY * sizeof *op->buf);
  for (size_t i = 0; i < nx; i++)
    for (size_t j = 0; j < ny; j++) {
      double v = p[i * ny + j];
      size_t I = full_x(op, i), J = full_y(op, j);
      size_t Im = nx - 1 - i, Jm = ny - 1 - j; /* the images' cells */
      op->buf[I * MY + J] = v;
      if (op->mx) op->buf[Im * MY + J] = v;
      if (op->my) op->buf[I * MY + Jm] = v;
      if (op->mx && op->my) op->buf[Im * MY + Jm] = v;
    }
  fftw_execute(op->fwd);
  for (size_t i = 0; i < op->MX * MYc; i++) {
    double re = op->w[i][0] * op->Kh[i][0] - op->w[i][1] * op->Kh[i][1];
    double im = op->w[i][0] * op->Kh[i][1] + op->w[i][1] * op->Kh[i][0];
    op->w[i][0] = re, op->w[i][1] = im;
  }
  fftw_execute(op->bwd);
  for (size_t i = 0; i < nx; i++)
    for (size_t j = 0; j < ny; j++) u[i * ny + j] = op->buf[full_x(op, i) * MY + full_y(op, j)];
}
