/* num.h -- small numerical pieces shared by the layers: a growable array
 * of doubles, linear interpolation on a grid, a least-squares line, the
 * dense matrix-vector product, and the exact force of an axisymmetric
 * piecewise-linear load.  (Linear algebra of any size goes through PETSc or
 * LAPACK; these are the few-line kernels that every layer writes alike.) */
#ifndef WETAD_NUM_H
#define WETAD_NUM_H

#include <math.h>
#include <stddef.h>

/* growable array of doubles (zero-initialise; free v) */
typedef struct {
  double *v;
  size_t n, cap;
} dvec;
/* append x[0..k-1]; 0 or -1 (out of memory, d unchanged) */
int dvec_push(dvec *d, const double *x, size_t k);
void dvec_free(dvec *d);

/* y at x of the piecewise-linear y(r) on r[0] < ... < r[n-1], constant
 * beyond the ends */
double num_interp(const double *y, const double *r, size_t n, double x);

/* least-squares y = a + b x over n points; r2 (may be NULL) the coefficient
 * of determination.  0, or -1 if n < 2 or the x are all equal. */
int num_linfit(const double *x, const double *y, size_t n, double *a, double *b, double *r2);

/* y_i = sum_j A[i n + j] x_j for i < m (A row-major m x n), each row summed
 * in increasing j from 0 (the one dense operator product of the toolkit) */
void num_matvec(const double *A, size_t m, size_t n, const double *x, double *y);
/* one row of it: sum_j a[j] x[j], increasing j */
double num_dot(const double *a, const double *x, size_t n);

/* 2 pi int hat_j(r) r dr for the hat function of node j on the radii
 * r[0..n-1]: the axial force of a unit load at node j of a load piecewise
 * linear in r [m^2] */
double num_axi_hat_force(const double *r, size_t n, size_t j);

/* The first time a sampled series r (n values `stride` apart, as its
 * times t) reaches x: linear between the samples where it crosses, the
 * sample itself where r appears there (NAN before, e.g. a contact line not
 * yet born) or already starts at or above x; NAN if never. */
double num_first_crossing(const double *t, const double *r, size_t n, size_t stride, double x);

/* twice the signed area of the plane triangle (a, b, c): > 0 counter-clockwise */
static inline double num_area2(const double *a, const double *b, const double *c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}
/* does the ray from (x, y) towards +x cross segment (p, q) (one end strictly
 * above y, the other not): the even-odd test's step for a point in a polygon */
static inline int num_ray_crosses(const double *p, const double *q, double x, double y) {
  if ((p[1] > y) == (q[1] > y)) return 0;
  return x < p[0] + (y - p[1]) * (q[0] - p[0]) / (q[1] - p[1]);
}
/* cot of the angle at p of the plane triangle (p, u, v) */
static inline double num_cot(const double *p, const double *u, const double *v) {
  double ux = u[0] - p[0], uy = u[1] - p[1], vx = v[0] - p[0], vy = v[1] - p[1];
  return (ux * vx + uy * vy) / fabs(ux * vy - uy * vx);
}

#endif
