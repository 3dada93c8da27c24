/* analytic.c -- see analytic.h. */
#include "analytic/analytic.h"

#include <math.h>
#include <stddef.h>

double hertz_estar(double Y, double nu) { return Y / (1.0 - nu * nu); }
double hertz_p0(double a, double R, double Estar) { return 2.0 * a * Estar / (M_PI * R); }
double hertz_pressure(double r, double a, double P0) {
  return r < a ? P0 * sqrt(1.0 - (r / a) * (r / a)) : 0.0;
}
double hertz_force(double a, double P0) { return 2.0 * M_PI * P0 * a * a / 3.0; }

double eq2_1_rcl(double S, double eta, double Y, double h, double t) {
  return pow(S * t / eta, 0.75) * sqrt(S / Y) * pow(h, -0.25);
}

/* xi = u^3 removes the xi^(1/3) singularity of the integrand's slope at 0:
 * I = int_0^(x^(1/3)) 3 u^3 / (1 + kappa u^6 (1 - u^6)^(-1/2)) du, Simpson
 * on 2000 intervals (the (1 - u^6)^(-1/2) end at x = 1 makes the integrand
 * vanish like sqrt(1 - u), integrable and bounded). */
double eq2_2_integral(double x, double kappa) {
  if (!(x > 0)) return 0;
  if (x > 1) x = 1;
  size_t m = 2000;
  double U = cbrt(x), du = U / (double)m, s = 0;
  for (size_t k = 0; k <= m; k++) {
    double u = k * du, u3 = u * u * u, u6 = u3 * u3, rt = sqrt(fmax(1 - u6, 0));
    double f = rt > 0 ? 3 * u3 * rt / (rt + kappa * u6) : 0;
    s += f * ((k == 0 || k == m) ? 1 : (k % 2 ? 4 : 2));
  }
  return s * du / 3;
}

double eq2_2_x(double s, double kappa) {
  if (!(s > 0)) return 0;
  if (s >= eq2_2_integral(1, kappa)) return 1;
  double lo = 0, hi = 1;
  for (int it = 0; it < 60; it++) {
    double mid = 0.5 * (lo + hi);
    if (eq2_2_integral(mid, kappa) < s) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

double disjoining_pi_max(double S, double hstar, int n, int m) {
  if (!(S > 0) || n <= m) return 0;
  double C = S * (n - 1) * (m - 1) / (hstar * (n - m));
  double u = pow((double)m / n, 1.0 / (n - m));
  return C * (pow(u, m) - pow(u, n));
}

double cohesive_length(double Estar, double S, double hstar, int n, int m) {
  double pm = disjoining_pi_max(S, hstar, n, m);
  return pm > 0 ? M_PI / 8 * Estar * S / (pm * pm) : INFINITY;
}

double eq2_3_kappa(double h, double r_cs, double R_L, double Y, double S) {
  return h * r_cs * Y / (M_PI * R_L * S);
}
double eq2_21_vcl(double alpha, double beta, double r_cs) {
  return pow(alpha, 1 / beta) * beta * pow(r_cs, 1 - 1 / beta);
}
double eq2_22_vcl(double S, double Y, double eta, double h, double t) {
  return 0.75 * pow(pow(S, 5) / (Y * Y * eta * eta * eta * h * t), 0.25);
}
double eq2_23_t0(double S, double Y, double eta, double h, double r0) {
  return eta * cbrt(Y * Y * h * pow(r0, 4) / pow(S, 5));
}
double eq2_24_vcl_r0(double S, double Y, double eta, double h, double r0) {
  return 3 / (4 * eta) * cbrt(pow(S, 5) / (Y * Y * h * r0));
}
double eq2_25_rcrit(double h, double Y, double S) { return h * h * Y / S; }
double eq2_26_hcrit(double E, double w_d, double S, double Y) { return E * sqrt(w_d * S / Y); }
double eq2_27_vcl_r0(double S, double Y, double eta, double r0, double w_d) {
  return pow(S, 1.5) / (eta * sqrt(Y) * cbrt(r0) * pow(w_d, 1.0 / 6.0));
}

double eq3_1_hd_half(double L_ec, double a_d) { return sqrt(6 / M_PI * L_ec * a_d); }
double eq3_2_hd_full(double L_ec, double a_d) { return 2 * sqrt(3 / M_PI * L_ec * a_d); }
double eq3_5_Ud(double a_d, double h_d, double P_f) { return M_PI / 3 * a_d * a_d * h_d * P_f; }
double eq3_8_vd(double S, double a_d, double mu, double Y, double Omega) {
  return 24 * S * a_d * Omega / (M_PI * mu * Y);
}
double eq3_9_dt(double mu, double Y, double S, double Omega) {
  return M_PI * mu * Y / (12 * S * Omega);
}
double eq3_10_PH(double r, double r_cs, double R_L, double Y) {
  double P0 = 2 * r_cs * Y / (M_PI * R_L), x = r / r_cs;
  return x < 1 ? P0 * sqrt(1 - x * x) : 0;
}
double eq3_11_dtH(double R_L, double mu, double S, double b) {
  return M_PI * M_PI * R_L * mu / (24 * S) * sqrt((2 - b) * b) / (1 - b);
}
double eq3_12_dtH(double R_L, double mu, double S, double b) {
  return M_PI * M_PI * R_L * mu / (24 * S) * sqrt(2 * b);
}
double eq3_13_PJKR(double r, double r_cs, double R_L, double Y, double S) {
  double x = r / r_cs;
  if (!(x < 1)) return 0;
  return eq3_10_PH(r, r_cs, R_L, Y) - sqrt(4 * S * Y / (M_PI * r_cs)) / sqrt(1 - x * x);
}
double eq3_14_dtJKR(double R_L, double mu, double S, double Y, double r_cs, double b) {
  double X = R_L / r_cs * sqrt(M_PI * S / (r_cs * Y));
  return eq3_11_dtH(R_L, mu, S, b) / (1 + X / ((2 - b) * b));
}
double eq3_15_dt(double mu, double Y, double S, double a_d) {
  return mu / 6 * sqrt(Y / S) * pow(M_PI * a_d, 1.5) / (sqrt(2.0) * S);
}
double eq3_15_dt_printed(double mu, double Y, double S, double a_d) {
  return mu / 6 * sqrt(Y / S) * pow(M_PI * a_d / S, 1.5);
}
double eq3_16_S(double Y, double h_d, double a_d) { return M_PI * Y * h_d * h_d / (6 * a_d); }

double eq4_6_delta(double c, double d_p, double Y) { return c * d_p * d_p / Y; }

/* ---- electrostatics ---- */
double es_plate_force(double eps, double A, double V, double d) { return eps * A * V * V / (2 * d * d); }

/* sums S1 = sum 1/sinh(n a), S2 = sum n cosh(n a)/sinh^2(n a), to round-off */
static void sphere_sums(double al, double *S1, double *S2) {
  *S1 = *S2 = 0;
  for (int n = 1; n < 10000000; n++) {
    double sh = sinh(n * al), t1 = 1 / sh, t2 = n * cosh(n * al) / (sh * sh);
    *S1 += t1, *S2 += t2;
    if (t1 < 1e-17 * *S1 && t2 < 1e-17 * *S2) break;
  }
}

double es_sphere_plane_capacitance(double eps, double a, double d) {
  double al = acosh(d / a), S1, S2;
  sphere_sums(al, &S1, &S2);
  return 4 * M_PI * eps * a * sinh(al) * S1;
}

double es_sphere_plane_force(double eps, double a, double d, double V) {
  double al = acosh(d / a), S1, S2;
  sphere_sums(al, &S1, &S2);
  double dC_dal = 4 * M_PI * eps * a * (cosh(al) * S1 - sinh(al) * S2);
  return 0.5 * V * V * dC_dal / (a * sinh(al));
}
