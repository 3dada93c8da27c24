/* num.c -- see num.h. */
#include "base/num.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int dvec_push(dvec *d, const double *x, size_t k) {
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

void dvec_free(dvec *d) {
  free(d->v);
  memset(d, 0, sizeof *d);
}

double num_interp(const double *y, const double *r, size_t n, double x) {
  if (x <= r[0]) return y[0];
  for (size_t i = 1; i < n; i++)
    if (r[i] >= x) return y[i - 1] + (y[i] - y[i - 1]) * (x - r[i - 1]) / (r[i] - r[i - 1]);
  return y[n - 1];
}

int num_linfit(const double *x, const double *y, size_t n, double *a, double *b, double *r2) {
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

double num_dot(const double *a, const double *x, size_t n) {
  double s = 0;
  for (size_t j = 0; j < n; j++) s += a[j] * x[j];
  return s;
}

void num_matvec(const double *A, size_t m, size_t n, const double *x, double *y) {
  for (size_t i = 0; i < m; i++) y[i] = num_dot(A + i * n, x, n);
}

double num_axi_hat_force(const double *r, size_t n, size_t j) {
  double F = 0;
  if (j > 0) {
    double a = r[j - 1], b = r[j];
    F += (b - a) * (2 * b + a) / 6.0;
  }
  if (j + 1 < n) {
    double a = r[j], b = r[j + 1];
    F += (b - a) * (2 * a + b) / 6.0;
  }
  return 2 * M_PI * F;
}

double num_first_crossing(const double *t, const double *r, size_t n, size_t stride, double x) {
  if (n && r[0] >= x) return t[0];
  for (size_t i = 1; i < n; i++) {
    double a = r[(i - 1) * stride], b = r[i * stride], ta = t[(i - 1) * stride], tb = t[i * stride];
    if (b >= x && !(a >= x)) return isnan(a) ? tb : ta + (tb - ta) * (x - a) / (b - a);
  }
  return NAN;
}
