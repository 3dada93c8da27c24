/* halfspace.c -- see halfspace.h. */
#include "solid/halfspace.h"

#include <math.h>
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

/* int_a^b phi(s) s/(r+s) K ds with phi linear, phi(a) = fa, phi(b) = fb,
 * and r not inside (a, b) (the caller splits there). */
static double piece(double r, double a, double b, double fa, double fb) {
  double L = b - a;
  if (L <= 0) return 0;
  double dist = r < a ? a - r : (r > b ? r - b : 0);
  int near = dist < L; /* the log is (nearly) singular at an end */
  double c = r <= a ? a : b, Bc = 0, fc = r <= a ? fa : fb, Ac;
  if (near) kernel_parts(r, c, &Ac, &Bc);
  double gc = fc * Bc; /* phi B at the end nearest to r */
  double sum = 0;
  for (int k = 0; k < 20; k++) {
    double u = k < 10 ? -GX[9 - k] : GX[k - 10], wq = k < 10 ? GW[9 - k] : GW[k - 10];
    double s = a + 0.5 * (u + 1) * L, phi = fa + (fb - fa) * (s - a) / L, A, B;
    kernel_parts(r, s, &A, &B);
    double lg = log(fabs(r - s));
    sum += wq * (phi * A - (phi * B - (near ? gc : 0)) * lg);
  }
  sum *= 0.5 * L;
  if (near) sum -= gc * (Flog(b - r) - Flog(a - r));
  return sum;
}

/* int over the support of hat j of phi_j(s) s/(r+s) K ds */
static double hat_integral(const double *rn, size_t n, size_t j, double r) {
  double I = 0;
  for (int side = 0; side < 2; side++) {
    size_t lo = side ? j : j - 1, hi = side ? j + 1 : j;
    if ((side == 0 && j == 0) || (side == 1 && j + 1 >= n)) continue;
    double a = rn[lo], b = rn[hi], fa = side ? 1 : 0, fb = side ? 0 : 1;
    if (r > a && r < b) { /* split at the singularity */
      double fr = fa + (fb - fa) * (r - a) / (b - a);
      I += piece(r, a, r, fa, fr) + piece(r, r, b, fr, fb);
    } else {
      I += piece(r, a, b, fa, fb);
    }
  }
  return I;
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

void halfspace_axi_compliance(const double *r, size_t n, double Y, double nu, double *Gz,
                              double *Gr) {
  double Estar = Y / (1 - nu * nu), cz = 4 / (M_PI * Estar);
  double cr = -(1 - 2 * nu) * (1 + nu) / Y;
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) {
      Gz[i * n + j] = cz * hat_integral(r, n, j, r[i]);
      if (Gr) Gr[i * n + j] = r[i] > 0 ? cr * hat_moment(r, n, j, r[i]) / r[i] : 0;
    }
}
