/* halfspace.c -- see halfspace.h. */
#include "solid/halfspace.h"

#include "base/util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double KA[5] = {1.38629436112, 0.09666344259, 0.03590092383, 0.03742563713,
                             0.01451196212};
static const double KB[5] = {0.5, 0.12498593597, 0.06880248576, 0.03328355346, 0.00441787012};

static double poly(const double *c, double x) {
  return c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * c[4])));
}

double halfspace_ellk(double k) {
  double m1 = 1 - k * k;
  return poly(KA, m1) + poly(KB, m1) * log(1 / m1);
}

/* 20-point Gauss-Legendre on [-1, 1] */
static const double GX[10] = {0.0765265211334973, 0.2277858511416451, 0.3737060887154195,
                              0.5108670019508271, 0.6360536807265150, 0.7463319064601508,
                              0.8391169718222188, 0.9122344282513259, 0.9639719272779138,
                              0.9931285991850949};
static const double GW[10] = {0.1527533871307258, 0.1491729864726037, 0.1420961093183820,
                              0.1316886384491766, 0.1181945319615184, 0.1019301198172404,
                              0.0832767415767048, 0.0626720483341091, 0.0406014298003869,
                              0.0176140071391521};

/* 8- and 4-point Gauss-Legendre (the positive nodes) for elements far from
 * the field point: the integrand is analytic on a Bernstein ellipse of
 * parameter rho = x0 + (x0^2 - 1)^1/2, x0 = 1 + 2 dist / L, and an m-point
 * rule errs by ~rho^-2m: below 1e-15 at dist >= 2 L with 8 points, below
 * 1e-12 at dist >= 8 L with 4 (the kernel itself is good to 2e-8) */
static const double GX8[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
static const double GW8[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
static const double GX4[2] = {0.3399810435848563, 0.8611363115940526};
static const double GW4[2] = {0.6521451548625461, 0.3478548451374538};

/* pieces of the kernel s/(r+s) K(k) = A(s) - B(s) ln|r - s| with
 * A = s/(r+s) [P(m1) + 2 Q(m1) ln(r+s)], B = 2 s/(r+s) Q(m1) */
static void kernel_parts(double r, double s, double *A, double *B) {
  double sum = r + s;
  if (sum <= 0) {
    *A = *B = 0;
    return;
  }
  double q = (r - s) / sum, m1 = q * q, w = s / sum;
  double Q = poly(KB, m1);
  *A = w * (poly(KA, m1) + 2 * Q * log(sum));
  *B = 2 * w * Q;
}

/* F(x) = x ln|x| - x, an antiderivative of ln|x| */
static double Flog(double x) { return x == 0 ? 0 : x * log(fabs(x)) - x; }

/* int_a^b phi(s) s/(r+s) K ds for two linear phi on an element next to r
 * (closer than its length, or split at r when r is inside it), both hats
 * from one set of kernel evaluations: phi1 = (fa1 -> fb1), phi2 = (fa2 ->
 * fb2), r not inside (a, b); phi B at the end nearest r is subtracted from
 * the log singularity and integrated in closed form, the rest by 20-point
 * Gauss-Legendre (the elements away from r: batch below) */
static void piece2(double r, double a, double b, double fa1, double fb1, double fa2, double fb2, double *I1,
                   double *I2) {
  double L = b - a;
  *I1 = *I2 = 0;
  if (L <= 0) return;
  double c = r <= a ? a : b, Bc, Ac;
  double fc1 = r <= a ? fa1 : fb1, fc2 = r <= a ? fa2 : fb2;
  kernel_parts(r, c, &Ac, &Bc);
  double gc1 = fc1 * Bc, gc2 = fc2 * Bc;
  double sum1 = 0, sum2 = 0;
  for (int k = 0; k < 20; k++) {
    double u = k < 10 ? -GX[9 - k] : GX[k - 10], wq = k < 10 ? GW[9 - k] : GW[k - 10];
    double s = a + 0.5 * (u + 1) * L, A, B, w = (s - a) / L;
    double phi1 = fa1 + (fb1 - fa1) * w, phi2 = fa2 + (fb2 - fa2) * w;
    kernel_parts(r, s, &A, &B);
    double lg = log(fabs(r - s));
    sum1 += wq * (phi1 * A - (phi1 * B - gc1) * lg);
    sum2 += wq * (phi2 * A - (phi2 * B - gc2) * lg);
  }
  sum1 *= 0.5 * L, sum2 *= 0.5 * L;
  double F = Flog(b - r) - Flog(a - r);
  *I1 = sum1 - gc1 * F, *I2 = sum2 - gc2 * F;
}

/* glibc's vector logarithm (libmvec: the loops below call it four or two
 * values at a time; built with -fopenmp-simd -fno-math-errno, Makefile) */
#pragma omp declare simd notinbranch
extern double log(double);

/* m whole elements (a, L) away from r (dist >= L: no singularity subtracted),
 * the Gauss rule of `half` positive nodes X, weights W on each: both hats'
 * halves into fall, rise (accumulated there point by point, the elements
 * side by side in vector lanes) */
__attribute__((target_clones("avx2", "default"))) static void batch(double r, const double *a, const double *L,
                                                                    size_t m, const double *X, const double *W,
                                                                    int half, double *fall, double *rise) {
  memset(fall, 0, m * sizeof *fall);
  memset(rise, 0, m * sizeof *rise);
  for (int j = 0; j < 2 * half; j++) {
    double u = j < half ? -X[half - 1 - j] : X[j - half], wq = j < half ? W[half - 1 - j] : W[j - half];
    double w = 0.5 * (u + 1);
#pragma omp simd
    for (size_t k = 0; k < m; k++) {
      double s = a[k] + w * L[k], sm = r + s, q = (r - s) / sm, m1 = q * q;
      double kv = 0.5 * L[k] * wq * (s / sm) * (poly(KA, m1) - poly(KB, m1) * log(m1));
      fall[k] += kv * (1 - w), rise[k] += kv * w;
    }
  }
}

/* the rules by distance in element lengths: >= 64 L two points (error
 * ~rho^-4 < 3e-10 of the element's part; the kernel itself is good to
 * 2e-8), >= 8 L four, >= 2 L eight, >= L twenty (rho^-2m below 1e-12) */
static const double GX2[1] = {0.5773502691896258}, GW2[1] = {1.0};
enum { NCLASS = 4 };

/* row i of the compliance: element by element, each element's two hat
 * halves from one set of kernel evaluations; an element away from r
 * (dist >= L) in its class's vector pass, one near r (or split at r when
 * r is inside it) by piece2 (wk: 5 NCLASS n scratch; NULL: the passes one
 * element at a time) */
static void compliance_row(const double *rn, size_t n, double r, double *row, double *wk) {
  static const double *CX[NCLASS] = {GX2, GX4, GX8, GX}, *CW[NCLASS] = {GW2, GW4, GW8, GW};
  static const int CH[NCLASS] = {1, 2, 4, 10};
  size_t m[NCLASS] = {0};
  memset(row, 0, n * sizeof *row);
  for (size_t e = 0; e + 1 < n; e++) {
    double a = rn[e], b = rn[e + 1], L = b - a, fall, rise;
    double dist = r < a ? a - r : (r > b ? r - b : 0);
    if (L > 0 && dist >= L) {
      int c = dist >= 64 * L ? 0 : dist >= 8 * L ? 1 : dist >= 2 * L ? 2 : 3;
      if (wk) {
        double *w = wk + (size_t)c * 5 * n;
        w[m[c]] = a, w[n + m[c]] = L, w[2 * n + m[c]] = (double)e, m[c]++;
      } else {
        batch(r, &a, &L, 1, CX[c], CW[c], CH[c], &fall, &rise);
        row[e] += fall, row[e + 1] += rise;
      }
      continue;
    }
    if (r > a && r < b) {
      double fr = (b - r) / (b - a), f1, r1, f2, r2;
      piece2(r, a, r, 1, fr, 0, 1 - fr, &f1, &r1);
      piece2(r, r, b, fr, 0, 1 - fr, 1, &f2, &r2);
      fall = f1 + f2, rise = r1 + r2;
    } else {
      piece2(r, a, b, 1, 0, 0, 1, &fall, &rise);
    }
    row[e] += fall;
    row[e + 1] += rise;
  }
  for (int c = 0; wk && c < NCLASS; c++) {
    double *w = wk + (size_t)c * 5 * n;
    batch(r, w, w + n, m[c], CX[c], CW[c], CH[c], w + 3 * n, w + 4 * n);
    for (size_t k = 0; k < m[c]; k++) {
      size_t e = (size_t)w[2 * n + k];
      row[e] += w[3 * n + k], row[e + 1] += w[4 * n + k];
    }
  }
}

/* int_0^r phi_j(s) s ds for the hat of node j (exact) */
static double hat_moment(const double *rn, size_t n, size_t j, double r) {
  double I = 0;
  for (int side = 0; side < 2; side++) {
    if ((side == 0 && j == 0) || (side == 1 && j + 1 >= n)) continue;
    double a = side ? rn[j] : rn[j - 1], b = side ? rn[j + 1] : rn[j];
    double hi = fmin(b, r);
    if (hi <= a) continue;
    /* phi = (s - a)/(b - a) rising, (b - s)/(b - a) falling */
    double L = b - a, s1 = a, s2 = hi;
    double m2 = (s2 * s2 - s1 * s1) / 2, m3 = (s2 * s2 * s2 - s1 * s1 * s1) / 3;
    I += side ? (b * m2 - m3) / L : (m3 - a * m2) / L;
  }
  return I;
}

/* rows k0, k0 + step, ... of halfspace_axi_compliance (one thread's share) */
typedef struct {
  const double *r, *mom;
  size_t n, k0, step;
  double cz, cr, *Gz, *Gr;
} axi_rows;

static void *axi_rows_run(void *arg) {
  const axi_rows *a = arg;
  const double *r = a->r, *mom = a->mom;
  size_t n = a->n;
  double *wk = malloc(5 * NCLASS * (n ? n : 1) * sizeof *wk); /* without: one element a pass */
  for (size_t i = a->k0; i < n; i += a->step) {
    double *row = &a->Gz[i * n];
    compliance_row(r, n, r[i], row, wk);
    for (size_t j = 0; j < n; j++) row[j] *= a->cz;
    if (!a->Gr) continue;
    /* u_r(r_i) = cr/r_i int_0^r_i q s ds: a hat below r_i counts whole (its
     * moment to its top, r[j+1] <= r_i for sorted nodes), one above not at all */
    double *gr = &a->Gr[i * n], ci = r[i] > 0 ? a->cr / r[i] : 0;
    for (size_t j = 0; j < n; j++) {
      size_t jt = j + 1 < n ? j + 1 : j;
      if (ci == 0 || (j > 0 && r[j - 1] >= r[i]))
        gr[j] = 0;
      else
        gr[j] = ci * (mom && r[jt] <= r[i] ? mom[j] : hat_moment(r, n, j, r[i]));
    }
  }
  free(wk);
  return NULL;
}

void halfspace_axi_compliance(const double *r, size_t n, double Y, double nu, double *Gz,
                              double *Gr) {
  double Estar = Y / (1 - nu * nu), cz = 4 / (M_PI * Estar);
  double cr = -(1 - 2 * nu) * (1 + nu) / Y;
  double *mom = Gr ? malloc(n * sizeof *mom) : NULL; /* each hat's whole moment (without: per pair) */
  for (size_t j = 0; mom && j < n; j++) mom[j] = hat_moment(r, n, j, r[j + 1 < n ? j + 1 : j]);
  /* the rows interleaved over the threads the process may use (util_threads;
   * plain threads that end with the call: OpenMP's spinning workers cost more
   * than they gave beside OpenBLAS's threads, measured on fig2_9). Each row
   * is computed as on one thread, so G does not depend on the count. */
  enum { TMAX = 16 };
  size_t nth = n >= 64 ? (size_t)util_threads() : 1;
  if (nth > TMAX) nth = TMAX;
  axi_rows job[TMAX];
  for (size_t k = 0; k < nth; k++)
    job[k] = (axi_rows){.r = r, .mom = mom, .n = n, .k0 = k, .step = nth, .cz = cz, .cr = cr, .Gz = Gz, .Gr = Gr};
  util_parallel(nth, axi_rows_run, job, sizeof *job);
  free(mom);
}

void halfspace_tri_compliance(const double *xy, const double *a, size_t n, int m, double Y, double nu,
                              double *Gz) {
  const double Es = Y / (1 - nu * nu), c = 1 / (M_PI * Es);
  int ng = m > 0 ? 2 * m : 1; /* rotations by 2 pi k / m and reflections across the lines at pi k / m */
  for (size_t j = 0; j < n; j++) {
    double xj = xy[2 * j], yj = xy[2 * j + 1], rj = hypot(xj, yj), tj = atan2(yj, xj);
    double ix[64], iy[64];
    for (int g = 0; g < ng && g < 64; g++) {
      double t = m > 0 ? (g < m ? tj + 2 * M_PI * g / m : -tj + 2 * M_PI * (g - m) / m) : tj;
      ix[g] = rj * cos(t), iy[g] = rj * sin(t);
    }
    for (size_t i = 0; i < n; i++) {
      double u = 0, A = 0, tol = 1e-9 * sqrt(a[i]);
      for (int g = 0; g < ng && g < 64; g++) {
        double d = hypot(xy[2 * i] - ix[g], xy[2 * i + 1] - iy[g]);
        if (i == j && d <= tol)
          A += a[j]; /* this image lies on node i: part of its own disc */
        else
          u += a[j] * c / d;
      }
      if (A > 0) u += 2 * sqrt(A / M_PI) / Es;
      Gz[i * n + j] = u;
    }
  }
}
