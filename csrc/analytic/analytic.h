/* analytic.h -- closed-form models the thesis compares against.
 * Hertz contact of a sphere of radius R on a rigid flat (thesis ref. 73):
 *   E* = Y / (1 - nu^2),  P0 = 2 a E* / (pi R),  p(r) = P0 sqrt(1 - r^2/a^2),
 *   F = 2 pi P0 a^2 / 3,  surface inside the contact: u_z(r) - u_z(0) = -r^2/(2R).
 */
#ifndef WETAD_ANALYTIC_H
#define WETAD_ANALYTIC_H

double hertz_estar(double Y, double nu);                 /* E* [Pa] */
double hertz_p0(double a, double R, double Estar);       /* peak pressure [Pa] */
double hertz_pressure(double r, double a, double P0);    /* p(r) [Pa], 0 for r >= a */
double hertz_force(double a, double P0);                 /* total force [N] */

/* ---- dewetting at a soft contact (thesis ch. 2); S = |S| > 0 ---- */
/* Eq. 2.1: r_cl(t) = (S t / eta)^(3/4) (S / Y)^(1/2) h^(-1/4) (prefactor 1) [m] */
double eq2_1_rcl(double S, double eta, double Y, double h, double t);
/* Eq. 2.2's integral I(x; kappa) = int_0^x xi^(1/3) / (1 + kappa xi^2 (1 - xi^2)^(-1/2)) dxi,
 * x = r_cl / r_cs in [0, 1]; t / tau = I.  kappa = 0: I = (3/4) x^(4/3), Eq. 2.1. */
double eq2_2_integral(double x, double kappa);
/* Eq. 2.2 inverted: x = r_cl / r_cs at t / tau = s (bisection); 1 if s >= I(1) */
double eq2_2_x(double s, double kappa);
/* The largest attraction of Eq. 2.9, |Pi|_max = C (u^m - u^n) at
 * u = h* / h = (m/n)^(1/(n-m)), C of Eq. 2.10 [Pa]; 0 if S = 0 or n <= m. */
double disjoining_pi_max(double S, double hstar, int n, int m);
/* The contact line's cohesive zone, the Maugis-Dugdale length
 * l = (pi/8) E* |S| / Pi_max^2 [m] (E* the contact's effective modulus,
 * 1/E* = sum of the bodies' 1/E*); INFINITY without disjoining pressure. */
double cohesive_length(double Estar, double S, double hstar, int n, int m);
/* Eq. 2.3: kappa = h r_cs Y / (pi R_L S) */
double eq2_3_kappa(double h, double r_cs, double R_L, double Y, double S);
/* Eq. 2.21: v_cl(r_cs) = alpha^(1/beta) beta r_cs^(1 - 1/beta) for r_cl = alpha t^beta */
double eq2_21_vcl(double alpha, double beta, double r_cs);
/* Eq. 2.22: v_cl(t) = (3/4) (S^5 / (Y^2 eta^3 h t))^(1/4) */
double eq2_22_vcl(double S, double Y, double eta, double h, double t);
/* Eq. 2.23: t0 = eta (Y^2 h r0^4 / S^5)^(1/3), the time at which Eq. 2.1 gives r0 */
double eq2_23_t0(double S, double Y, double eta, double h, double r0);
/* Eq. 2.24: v_cl(r0) = 3 / (4 eta) (S^5 / (Y^2 h r0))^(1/3) */
double eq2_24_vcl_r0(double S, double Y, double eta, double h, double r0);
/* Eq. 2.25: R_crit = h^2 Y / S */
double eq2_25_rcrit(double h, double Y, double S);
/* Eq. 2.26: h_crit = E sqrt(w_d S / Y) */
double eq2_26_hcrit(double E, double w_d, double S, double Y);
/* Eq. 2.27 (scaling, prefactor 1): v_cl(r0) ~ S^(3/2) / (eta Y^(1/2) r0^(1/3) w_d^(1/6)) */
double eq2_27_vcl_r0(double S, double Y, double eta, double r0, double w_d);

/* ---- droplets in the contact spot (thesis ch. 3); L_ec = S / Y ---- */
double eq3_1_hd_half(double L_ec, double a_d);            /* sqrt(6 L_ec a_d / pi) */
double eq3_2_hd_full(double L_ec, double a_d);            /* 2 sqrt(3 L_ec a_d / pi) */
double eq3_5_Ud(double a_d, double h_d, double P_f);      /* pi a_d^2 h_d P_f / 3 [J] */
/* Eq. 3.8: v_d = 24 S a_d Omega / (pi mu Y), Omega = dP_f/dr [Pa/m] */
double eq3_8_vd(double S, double a_d, double mu, double Y, double Omega);
/* Eq. 3.9: dt = pi mu Y / (12 S Omega) */
double eq3_9_dt(double mu, double Y, double S, double Omega);
/* Eq. 3.10: P_H(r) = P0 sqrt(1 - r^2/r_cs^2), P0 = 2 r_cs Y / (pi R_L) (the thesis's Y) */
double eq3_10_PH(double r, double r_cs, double R_L, double Y);
/* Eq. 3.11: dt_H = pi^2 R_L mu / (24 S) sqrt((2 - b) b) / (1 - b), b = a_d / r_cs */
double eq3_11_dtH(double R_L, double mu, double S, double b);
/* Eq. 3.12: the small-b form, pi^2 R_L mu / (24 S) sqrt(2 b) */
double eq3_12_dtH(double R_L, double mu, double S, double b);
/* Eq. 3.13: P_JKR = P_H + P1 (1 - r^2/r_cs^2)^(-1/2), P1 = -sqrt(4 S Y / (pi r_cs)) */
double eq3_13_PJKR(double r, double r_cs, double R_L, double Y, double S);
/* Eq. 3.14: dt_JKR = dt_H [1 + (R_L / r_cs) sqrt(pi S / (r_cs Y)) / ((2 - b) b)]^-1 */
double eq3_14_dtJKR(double R_L, double mu, double S, double Y, double r_cs, double b);
/* Eq. 3.15, the b -> 0 limit of Eq. 3.14, as derived from it:
 *   dt = (mu / 6) sqrt(Y / S) (pi a_d)^(3/2) / (sqrt(2) S).
 * The thesis prints (mu/6) sqrt(Y/|S|) (pi a_d / |S|)^(3/2), which is not a
 * time (dimensions m^(5/2) N^(-3/2) Pa s) and is not the limit of Eq. 3.14;
 * eq3_15_dt_printed() evaluates the printed form for comparison. */
double eq3_15_dt(double mu, double Y, double S, double a_d);
double eq3_15_dt_printed(double mu, double Y, double S, double a_d);
/* Eq. 3.16: S~ = pi Y h_d^2 / (6 a_d) (inverse of Eq. 3.1) */
double eq3_16_S(double Y, double h_d, double a_d);

/* ---- pillars (thesis ch. 4) ---- */
/* Eq. 4.6 (scaling, prefactor c): delta ~ c d_p^2 / Y (per unit pressure scale) */
double eq4_6_delta(double c, double d_p, double Y);

/* ---- electrostatics (thesis ch. 5 test problems) ---- */
/* Parallel plates of area A at distance d, potential difference V:
 * F = eps A V^2 / (2 d^2) [N] (attractive). */
double es_plate_force(double eps, double A, double V, double d);
/* Conducting sphere of radius a, centre at height d > a above a grounded
 * plane, by images (Smythe): cosh(alpha) = d / a,
 *   C = 4 pi eps a sinh(alpha) sum_{n>=1} 1 / sinh(n alpha)      [F]
 * and the force on the sphere at potential V, F_z = (V^2 / 2) dC/dd < 0
 * (towards the plane) [N]. */
double es_sphere_plane_capacitance(double eps, double a, double d);
double es_sphere_plane_force(double eps, double a, double d, double V);

#endif
