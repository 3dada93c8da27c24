/* test_electro.c -- the electrostatics template pro/lib/Electrostatics.pro
 * and the Maxwell-stress force of csrc/electro.c (thesis Eqs 5.1, 5.6-5.8)
 * against analytic solutions.
 *
 *  plate    parallel-plate capacitor (tests/getdp/plate.geo: 1 x 1 mm,
 *      d = 100 um, eps_r = 3, V = 100 V, 3-D, P1): the Maxwell-stress force
 *      on the top electrode equals eps0 eps_r A V^2 / (2 d^2) within 0.5%,
 *      and the field energy equals C V^2 / 2 within 0.5%.
 *  sphere   conducting sphere (a = 1 mm) at V = 1 kV above a grounded plane
 *      (tests/getdp/sphere_axi.geo, axisymmetric, P2), gaps s = a/2 and
 *      a/5: the Maxwell-stress force equals the image-series force
 *      (V^2/2) dC/dd (csrc/analytic.c) within 2%, and the field energy
 *      equals C V^2 / 2 within 1% (a check of the solve itself).
 *  surface  the surface conductivity of Eq. 5.4: a sphere (radius a, bulk
 *      conductivity sigma_i, surface conductivity sigma_s) in a uniform
 *      field in a medium of conductivity sigma_o (tests/getdp/
 *      sphere_field_axi.geo, axisymmetric, P2, electrodes 20 a away).
 *      Outside, V = E0 cos(t) (r - K a^3 / r^2) with the Maxwell - O'Konski
 *      K = (s_eff - sigma_o) / (s_eff + 2 sigma_o), s_eff = sigma_i +
 *      2 sigma_s / a.  K is measured from the potential on the axis at 1.5 a
 *      and 3 a (independent of E0) and must match within 0.005 (1% of the
 *      -0.49 .. +0.50 swing between the runs), without (sigma_s = 0) and
 *      with a surface conductivity that turns the sphere from an insulator
 *      into a conductor (2 sigma_s / a = 4 sigma_o).
 *  routes   the Table 5.1 geometry (geo/electrode.geo, pro/electroadhesion.pro,
 *      tests/electro_routes.case: a coarse mesh with P2), electrostatic,
 *      2 kV: the Maxwell-stress force on the lens and the independent energy
 *      route dW/d(delta) (two solves on meshes whose gap layer is stretched)
 *      agree within 2%.
 *  nonlinear  the same mesh, P1, field-dependent air conductivity (Eq. 5.5,
 *      E_c = 3 MV/m, s_L = 1 um/V, V0 = 2 kV; tests/electro_picard*.case):
 *      the Newton iteration meets its tolerance (1e-4) before its iteration
 *      limit, and the force changes by less than 1% when the tolerance is
 *      tightened tenfold.
 */
#include <check.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <jansson.h>

#include "analytic/analytic.h"
#include "base/case.h"
#include "check_main.h"
#include "run_case.h"
#include "solid/elastic.h"
#include "models/electro/electro.h"
#include "models/electro/electro.h"
#include "base/util.h"
#include "tools/mesh.h"
#include "tools/proc.h"

#define EPS0 8.8541878128e-12

/* mesh GEO, solve PRO in OUT/NAME; force on the body (tag 12) and energy */
static void run(const char *name, const char *geo, const char *pro, int dim, const tool_param *gp,
                size_t ngp, const tool_param *sp, size_t nsp, double epsr, double F[3], double *W) {
  char dir[1024], msh[1100], g[1100], p[1100], err[4096];
  snprintf(dir, sizeof dir, "%s/%s", out_dir(), name);
  ck_assert(util_mkdirs(dir) == 0);
  char *abs = realpath(dir, NULL);
  ck_assert(abs);
  snprintf(msh, sizeof msh, "%s/mesh.msh", abs);
  snprintf(g, sizeof g, "%s/tests/getdp/%s", util_root(), geo);
  snprintf(p, sizeof p, "%s/tests/getdp/%s", util_root(), pro);
  ck_assert_msg(mesh_generate(g, msh, dim, gp, ngp, NULL, 0, err, sizeof err) == 0, "%s", err);
  ck_assert_msg(electro_solve(p, msh, abs, sp, nsp, NULL, 0, err, sizeof err) == 0, "%s", err);
  char tab[1200];
  snprintf(tab, sizeof tab, "%s/E_skin.txt", abs);
  const char *body = "Body";
  electro_force_in in = {.msh = msh, .body = &body, .n_body = 1, .e_table = tab,
                         .epsr = epsr, .axi = dim == 2};
  size_t nskin;
  ck_assert_msg(electro_force(&in, F, &nskin, err, sizeof err) == 0, "%s", err);
  ck_assert_msg(electro_energy(abs, W, err, sizeof err) == 0, "%s", err);
  if (dim == 2) *W *= 2 * M_PI; /* getdp's axisymmetric integrals are per radian */
  free(abs);
}

START_TEST(plate) {
  const double L = 1e-3, d = 100e-6, epsr = 3, V = 100;
  tool_param sp[] = {{"epsr_d", epsr}, {"V_p", V}};
  double F[3], W;
  run("electro_plate", "plate.geo", "plate.pro", 3, NULL, 0, sp, 2, epsr, F, &W);
  double Fx = -es_plate_force(EPS0 * epsr, L * L, V, d); /* the top plate is pulled down */
  double Wx = 0.5 * EPS0 * epsr * L * L / d * V * V;
  printf("plate: F_z = %.6e N, eps A V^2/(2 d^2) = %.6e N (%+.2e, tolerance 0.5%%); "
         "W = %.6e J vs C V^2/2 = %.6e J (%+.2e, tolerance 0.5%%)\n",
         F[2], Fx, F[2] / Fx - 1, W, Wx, W / Wx - 1);
  ck_assert(fabs(F[2] / Fx - 1) <= 0.005);
  ck_assert(fabs(W / Wx - 1) <= 0.005);
}
END_TEST

START_TEST(sphere) {
  const double a = 1e-3, V = 1e3;
  const double gaps[2] = {0.5, 0.2}; /* s / a */
  for (int k = 0; k < 2; k++) {
    char name[64];
    snprintf(name, sizeof name, "electro_sphere_%d", k);
    /* geometry in mm: gap mesh size 1/100 of the gap */
    tool_param gp[] = {{"a", 1}, {"s", gaps[k]}, {"lc_gap", gaps[k] / 100}};
    tool_param sp[] = {{"Flag_Axi", 1}, {"FE_Order", 2}, {"V_p", V}};
    double F[3], W;
    run(name, "sphere_axi.geo", "sphere_axi.pro", 2, gp, 3, sp, 3, 1.0, F, &W);
    double dctr = a * (1 + gaps[k]);
    double Fx = es_sphere_plane_force(EPS0, a, dctr, V);
    double Wx = 0.5 * es_sphere_plane_capacitance(EPS0, a, dctr) * V * V;
    printf("sphere s/a = %.1f: F_z = %.6e N, images (V^2/2) dC/dd = %.6e N (%+.2e, tolerance 2%%); "
           "W = %.6e J vs C V^2/2 = %.6e J (%+.2e, tolerance 1%%)\n",
           gaps[k], F[2], Fx, F[2] / Fx - 1, W, Wx, W / Wx - 1);
    ck_assert(Fx < 0);
    ck_assert(fabs(F[2] / Fx - 1) <= 0.02);
    ck_assert(fabs(W / Wx - 1) <= 0.01);
  }
}
END_TEST

/* the dipole coefficient K of the field outside a sphere of radius a, from
 * the potential differences D(rho) = V(rho, 0) - V(rho, pi) on the axis:
 * D = 2 E0 (rho - K a^3 / rho^2) */
static double dipole_k(const char *probe, double a, double r1, double r2) {
  FILE *f = fopen(probe, "r");
  ck_assert_msg(f, "no %s", probe);
  double v[4];
  for (int i = 0; i < 4; i++) {
    /* Format Table: element type, element, x y z, three zeros, value */
    double c[8];
    ck_assert_msg(fscanf(f, "%lf %lf %lf %lf %lf %lf %lf %lf %lf", &c[0], &c[1], &c[2], &c[3], &c[4], &c[5],
                         &c[6], &c[7], &v[i]) == 9, "%s: line %d", probe, i + 1);
  }
  fclose(f);
  double R = (v[2] - v[3]) / (v[0] - v[1]);
  return (r2 - R * r1) / (a * a * a * (1 / (r2 * r2) - R / (r1 * r1)));
}

START_TEST(surface) {
  const double a = 1e-3, so = 1, si = 0.01, r1 = 1.5e-3, r2 = 3e-3;
  char dir[1024], msh[PATH_MAX + 16], g[1100], p[1100], probe[PATH_MAX + 16], err[4096];
  snprintf(dir, sizeof dir, "%s/electro_surface", out_dir());
  ck_assert(util_mkdirs(dir) == 0);
  char abs[PATH_MAX];
  ck_assert(realpath(dir, abs));
  snprintf(msh, sizeof msh, "%s/mesh.msh", abs);
  snprintf(g, sizeof g, "%s/tests/getdp/sphere_field_axi.geo", util_root());
  snprintf(p, sizeof p, "%s/tests/getdp/sphere_field_axi.pro", util_root());
  snprintf(probe, sizeof probe, "%s/probe.txt", abs);
  ck_assert_msg(mesh_generate(g, msh, 2, NULL, 0, NULL, 0, err, sizeof err) == 0, "%s", err);
  const double ss[2] = {0, 2e-3}; /* 2 sigma_s / a = 0 and 4 sigma_o */
  double K[2];
  for (int k = 0; k < 2; k++) {
    tool_param sp[] = {{"Flag_Axi", 1}, {"FE_Order", 2}, {"Model_Ele", 1}, {"V_p", 1},
                          {"sig_o", so}, {"sig_i", si}, {"sig_s", ss[k]}, {"rho1", r1}, {"rho2", r2}};
    char *extra[] = {"-pos", "Probe"};
    ck_assert_msg(electro_solve(p, msh, abs, sp, sizeof sp / sizeof sp[0], extra, 2, err, sizeof err) == 0,
                  "%s", err);
    K[k] = dipole_k(probe, a, r1, r2);
    double se = si + 2 * ss[k] / a, Kx = (se - so) / (se + 2 * so);
    printf("surface: sphere in a uniform field, sigma_i/sigma_o = %g, 2 sigma_s/(a sigma_o) = %g: dipole K = "
           "%.5f, Maxwell-O'Konski %.5f (%+.1e, tolerance 0.005)\n", si / so, 2 * ss[k] / (a * so), K[k], Kx,
           K[k] - Kx);
    ck_assert(fabs(K[k] - Kx) <= 0.005);
  }
  ck_assert(K[0] < 0 && K[1] > 0); /* the surface layer makes the insulator a conductor */
}
END_TEST

static json_t *run_case(const char *name) { return run_case_with(name, model_electro_run); }

START_TEST(routes) {
  json_t *js = run_case("electro_routes");
  double F = jnum(js, "F_es_N"), Fe = jnum(js, "F_energy_N");
  printf("routes: Table 5.1 geometry (coarse mesh, P2), 2 kV: Maxwell stress %.6e N, energy route "
         "dW/d(delta) %.6e N (%+.2f%%, tolerance 2%%)\n", F, Fe, 100 * (F / Fe - 1));
  ck_assert(F < 0 && Fe < 0); /* attraction */
  ck_assert(fabs(F / Fe - 1) <= 0.02);
  json_decref(js);
}
END_TEST

START_TEST(nonlinear) {
  json_t *js[2] = {run_case("electro_picard"), run_case("electro_picard_tight")};
  const double tol[2] = {1e-4, 1e-5};
  double F[2];
  for (int k = 0; k < 2; k++) {
    F[k] = jnum(js[k], "F_es_N");
    double its = jnum(js[k], "newton_iterations"), inc = jnum(js[k], "newton_last_increment");
    printf("nonlinear tol %.0e: Newton converged in %.0f iterations, last relative increment %.3e, F_es = "
           "%.6e N (whole lens)\n", tol[k], its, inc, F[k]);
    ck_assert(inc < tol[k] && its < 100); /* the model fails the run if getdp did not converge */
    json_decref(js[k]);
  }
  printf("nonlinear: tightening the tolerance tenfold changes F_es by %+.3e (tolerance 1%%)\n",
         F[1] / F[0] - 1);
  ck_assert(fabs(F[1] / F[0] - 1) < 0.01);
}
END_TEST

int main(void) {
  const named_test tests[] = {{"plate", plate}, {"sphere", sphere}, {"surface", surface}, {"routes", routes}, {"nonlinear", nonlinear}};
  return check_main("electro", 600, tests, sizeof tests / sizeof tests[0]);
}
