/* test_analytic.c -- the analytic models of csrc/analytic.h: closed forms,
 * limits and internal consistency (each check states its tolerance).
 *
 *  eq2_2_limit   kappa = 0: I(x) = (3/4) x^(4/3) (Eq. 2.2 reduces to the
 *      t^(3/4) law of Eq. 2.1) to 1e-6 relative for 0.01 <= x <= 1; the
 *      inversion eq2_2_x returns x to 1e-9.
 *  eq2_2_vs_2_1  section 2.2.1: "the solution of Eq. (2.2) is very well
 *      approximated by Eq. (2.1) up to approximately a third of the contact
 *      spot radius": with the same tau, r_cl from Eq. 2.2 is within 5% of
 *      Eq. 2.1's for r_cl <= r_cs / 3 at kappa = 1 (and departs by more
 *      than 5% at kappa = 10, so the check can fail); I(1; kappa) decreases
 *      with kappa.
 *  eq2_22_24     Eq. 2.22 is the time derivative of Eq. 2.1 (central
 *      difference, 1e-6); Eq. 2.1 at t0 of Eq. 2.23 gives r0 (1e-12); Eq. 2.22
 *      at t0 equals Eq. 2.24 (1e-12); Eq. 2.21 with beta = 3/4 is the
 *      derivative of alpha t^beta at r_cs (1e-6).
 *  eq2_26_27     Eq. 2.24 with h = h_crit of Eq. 2.26 scales as Eq. 2.27:
 *      exponents of S (3/2), Y (-1/2), w_d (-1/6) by log differences, 1e-9.
 *  droplets      Eq. 3.16 inverts Eq. 3.1 (1e-12); Eq. 3.12 is the small-b
 *      form of Eq. 3.11 (1e-3 at b = 1e-6); Eq. 3.9 with the Hertz
 *      gradient of Eq. 3.10 at r_cs - a_d gives Eq. 3.11 (1e-9); Eq. 3.14
 *      tends to Eq. 3.15 as b -> 0 (1e-3 at b = 1e-8), and the form printed
 *      in the thesis does not (reported); Eq. 3.13's pressure integrates to
 *      the JKR force 4 P0 pi r_cs^2 / 6 + 2 pi r_cs^2 P1 (1e-6).
 */
#include <check.h>
#include <math.h>
#include <stdio.h>

#include "analytic/analytic.h"
#include "check_main.h"

START_TEST(eq2_2_limit) {
  double worst = 0, winv = 0;
  for (double x = 0.01; x <= 1.0 + 1e-12; x *= 1.2) {
    double I = eq2_2_integral(x, 0), e = 0.75 * pow(x, 4.0 / 3.0);
    worst = fmax(worst, fabs(I / e - 1));
    winv = fmax(winv, fabs(eq2_2_x(I, 0) - x));
  }
  printf("eq2_2_limit: kappa = 0 vs (3/4) x^(4/3): %.2e (tolerance 1e-6); inversion %.2e "
         "(tolerance 1e-9)\n", worst, winv);
  ck_assert(worst <= 1e-6);
  ck_assert(winv <= 1e-9);
}
END_TEST

/* largest |r_2.2 / r_2.1 - 1| for r_2.2 <= 1/3 (r in units of r_cs, same tau) */
static double dev_third(double kappa) {
  double worst = 0;
  for (double x = 0.01; x <= 1.0 / 3.0; x += 0.01) {
    double s = eq2_2_integral(x, kappa);           /* t / tau at which Eq. 2.2 gives x */
    double x21 = pow(s / 0.75, 0.75);               /* Eq. 2.1 at the same t / tau */
    worst = fmax(worst, fabs(x / x21 - 1));
  }
  return worst;
}

START_TEST(eq2_2_vs_2_1) {
  double d1 = dev_third(1), d10 = dev_third(10);
  printf("eq2_2_vs_2_1: r_cl <= r_cs/3: Eq. 2.2 vs Eq. 2.1 differ by %.2f%% at kappa = 1 "
         "(tolerance 5%%), %.2f%% at kappa = 10 (must exceed 5%%)\n", 100 * d1, 100 * d10);
  ck_assert(d1 <= 0.05);
  ck_assert(d10 > 0.05);
  ck_assert(eq2_2_integral(1, 0) > eq2_2_integral(1, 1) && eq2_2_integral(1, 1) > eq2_2_integral(1, 10));
}
END_TEST

START_TEST(eq2_22_24) {
  const double S = 2.5e-3, Y = 1.365e6, eta = 0.2646, h = 100e-9, r0 = 25e-6;
  double t = 3.0, e = 1e-4 * t;
  double fd = (eq2_1_rcl(S, eta, Y, h, t + e) - eq2_1_rcl(S, eta, Y, h, t - e)) / (2 * e);
  double v = eq2_22_vcl(S, Y, eta, h, t);
  double t0 = eq2_23_t0(S, Y, eta, h, r0);
  double r_t0 = eq2_1_rcl(S, eta, Y, h, t0);
  double v24 = eq2_24_vcl_r0(S, Y, eta, h, r0), v22 = eq2_22_vcl(S, Y, eta, h, t0);
  double alpha = 7.9e-6, rcs = 250e-6, beta = 0.75;
  double tcs = pow(rcs / alpha, 1 / beta), v21 = eq2_21_vcl(alpha, beta, rcs);
  double v21fd = alpha * beta * pow(tcs, beta - 1);
  printf("eq2_22_24: d/dt Eq. 2.1 vs Eq. 2.22 %.2e (1e-6); Eq. 2.1(t0) vs r0 %.2e (1e-12); "
         "Eq. 2.22(t0) vs Eq. 2.24 %.2e (1e-12); Eq. 2.21 %.2e (1e-6)\n", fabs(fd / v - 1),
         fabs(r_t0 / r0 - 1), fabs(v22 / v24 - 1), fabs(v21 / v21fd - 1));
  ck_assert(fabs(fd / v - 1) <= 1e-6);
  ck_assert(fabs(r_t0 / r0 - 1) <= 1e-12);
  ck_assert(fabs(v22 / v24 - 1) <= 1e-12);
  ck_assert(fabs(v21 / v21fd - 1) <= 1e-6);
}
END_TEST

/* v_cl(r0) of Eq. 2.24 with h = h_crit(w_d) of Eq. 2.26 */
static double v_crit(double S, double Y, double w_d) {
  const double eta = 0.2646, r0 = 25e-6;
  return eq2_24_vcl_r0(S, Y, eta, eq2_26_hcrit(18.9, w_d, S, Y), r0);
}

START_TEST(eq2_26_27) {
  const double S = 2.5e-3, Y = 1.365e6, w = 10e-6, f = 2;
  double eS = log(v_crit(S * f, Y, w) / v_crit(S, Y, w)) / log(f);
  double eY = log(v_crit(S, Y * f, w) / v_crit(S, Y, w)) / log(f);
  double eW = log(v_crit(S, Y, w * f) / v_crit(S, Y, w)) / log(f);
  double e27 = log(eq2_27_vcl_r0(S * f, Y, 0.2646, 25e-6, w) / eq2_27_vcl_r0(S, Y, 0.2646, 25e-6, w)) / log(f);
  printf("eq2_26_27: exponents of Eq. 2.24 at h_crit: S %.6f (3/2), Y %.6f (-1/2), w_d %.6f "
         "(-1/6); Eq. 2.27's S exponent %.6f (tolerance 1e-9)\n", eS, eY, eW, e27);
  ck_assert(fabs(eS - 1.5) <= 1e-9 && fabs(eY + 0.5) <= 1e-9 && fabs(eW + 1.0 / 6.0) <= 1e-9);
  ck_assert(fabs(e27 - 1.5) <= 1e-9);
}
END_TEST

START_TEST(droplets) {
  const double S = 8e-3, Y = 1.365e6, mu = 0.2646, R = 1.7e-3, rcs = 250e-6, a_d = 10e-6;
  double L = S / Y, hd = eq3_1_hd_half(L, a_d), S16 = eq3_16_S(Y, hd, a_d);
  double b = 1e-6, r311 = eq3_12_dtH(R, mu, S, b) / eq3_11_dtH(R, mu, S, b);
  /* Eq. 3.9 with Omega = -dP_H/dr at r = r_cs - a_d */
  double bd = a_d / rcs, r = rcs - a_d, P0 = 2 * rcs * Y / (M_PI * R);
  double Om = P0 * r / (rcs * rcs) / sqrt(1 - r * r / (rcs * rcs));
  double r39 = eq3_9_dt(mu, Y, S, Om) / eq3_11_dtH(R, mu, S, bd);
  double bs = 1e-8, ad_s = bs * rcs;
  double r315 = eq3_14_dtJKR(R, mu, S, Y, rcs, bs) / eq3_15_dt(mu, Y, S, ad_s);
  double rpr = eq3_14_dtJKR(R, mu, S, Y, rcs, bs) / eq3_15_dt_printed(mu, Y, S, ad_s);
  /* JKR force: int P_JKR 2 pi r dr = 2 pi P0 rcs^2 / 3 + 2 pi rcs^2 P1 (substitute u = 1 - r^2/rcs^2) */
  size_t m = 200000;
  double F = 0, P1 = -sqrt(4 * S * Y / (M_PI * rcs));
  for (size_t k = 0; k < m; k++) { /* r dr = rcs^2 du / 2, u = v^2: the u^-1/2 edge becomes smooth */
    double v = (k + 0.5) / m, u = v * v, rr = rcs * sqrt(1 - u);
    F += eq3_13_PJKR(rr, rcs, R, Y, S) * M_PI * rcs * rcs * 2 * v / m;
  }
  double Fex = 2 * M_PI * P0 * rcs * rcs / 3 + 2 * M_PI * rcs * rcs * P1;
  printf("droplets: Eq. 3.16 o 3.1 %.2e (1e-12); Eq. 3.12/3.11 at b = 1e-6: %.6f (1e-3); Eq. 3.9 "
         "with Hertz / Eq. 3.11 %.2e (1e-9); Eq. 3.14/3.15 at b = 1e-8: %.6f (1e-3), against the "
         "thesis's printed 3.15: %.3g; JKR force %.3e (1e-6)\n", fabs(S16 / S - 1), r311,
         fabs(r39 - 1), r315, rpr, fabs(F / Fex - 1));
  ck_assert(fabs(S16 / S - 1) <= 1e-12);
  ck_assert(fabs(r311 - 1) <= 1e-3);
  ck_assert(fabs(r39 - 1) <= 1e-9);
  ck_assert(fabs(r315 - 1) <= 1e-3);
  ck_assert(fabs(F / Fex - 1) <= 1e-6);
}
END_TEST

int main(void) {
  const named_test tests[] = {{"eq2_2_limit", eq2_2_limit},
                              {"eq2_2_vs_2_1", eq2_2_vs_2_1},
                              {"eq2_22_24", eq2_22_24},
                              {"eq2_26_27", eq2_26_27},
                              {"droplets", droplets}};
  return check_main("analytic", 60, tests, sizeof tests / sizeof tests[0]);
}
