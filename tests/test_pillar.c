/* test_pillar.c -- the pillar unit cell (model pillar_cell: geo/pillar_cell.geo,
 * pro/pillar_cell.pro on pro/lib/Elasticity.pro (lib/Punch_contact_3d.pro), csrc/pillar.c; thesis
 * section 4.3.2).
 *
 *  sneddon  a rigid frictionless flat punch (r_p = 3.5 um) on a thick layer
 *      (tests/pillar_sneddon.case: d_p = H = 200 r_p, so the periodic cell
 *      is an isolated punch, nu = 0.499, P2): F = 2 r_p E* delta,
 *      E* = Y / (1 - nu^2), within 2%.
 *  contact  the penalty contact of Eq. 4.5 at the largest load of fig4_10
 *      (tests/pillar_contact.case: d_p = 17 um, h_p = 1 um, C_f = 1e19
 *      Pa m^-3/2, indentation 3 delta1): every load step converged; the
 *      largest overlap with the base plane is below 1% of h_p; the contact
 *      area never shrinks as F_p grows (to 1e-3 of the cell area, the
 *      resolution of its linear interpolation); and Newton converges at
 *      least superlinearly in its last iterations: in every load step with
 *      contact and at least four iterations, the last ratio of successive
 *      increments |dx|/|x| is below 0.1 and smaller than the one before,
 *      unless the last increment is already at the round-off floor
 *      (< 1e-10: relative increments of ~1e-11 are double-precision noise
 *      with the penalty's conditioning, where ratios stop falling; CI saw
 *      3.97e-7, 1.05e-9, 8.8e-12) (the history of the last step is printed).
 *  mesh     delta + Delta z at beta (free model, d_p = 17 um) changes by
 *      less than 1% between two refinements: the element sizes at the
 *      pillar edge and on the surface halved twice from the fig4_9 mesh
 *      (tests/pillar_mesh1.case -> pillar_mesh2.case -> pillar_mesh3.case).
 *      The asserted pair is mesh2 -> mesh3 (-0.28%); mesh1 -> mesh2, the
 *      fig4_9 mesh against its refinement, is printed (-0.73 .. -0.85%
 *      between runs: gmsh's 3-D mesher HXT is not deterministic).
 */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <jansson.h>

#include "base/case.h"
#include "check_main.h"
#include "run_case.h"
#include "solid/elastic.h"
#include "models/pillar/pillar.h"
#include "tools/proc.h"

static json_t *run_case(const char *name) { return run_case_with(name, model_pillar_run); }

START_TEST(sneddon) {
  json_t *js = run_case("pillar_sneddon");
  const double Y = 1.365e6, nu = 0.499, r_p = 3.5e-6, Es = Y / (1 - nu * nu);
  double F = jnum(js, "F_p_N"), d = jnum(js, "delta_m"), Fx = 2 * r_p * Es * d;
  printf("sneddon: flat punch r_p = 3.5 um, nu = 0.499, P2: F = %.6e N at delta = %.6e m, 2 r_p E* delta = "
         "%.6e N (%+.2f%%, tolerance 2%%)\n", F, d, Fx, 100 * (F / Fx - 1));
  ck_assert(fabs(F / Fx - 1) <= 0.02);
  json_decref(js);
}
END_TEST

START_TEST(contact) {
  json_t *js = run_case("pillar_contact");
  ck_assert_msg(json_is_true(json_object_get(js, "converged")), "a load step did not converge");
  double wmax = jnum(js, "max_overlap_over_h_p"), d_p = jnum(js, "d_p_m");
  json_t *t = json_object_get(js, "steps_table");
  json_t *F = json_object_get(t, "F_p_N"), *A = json_object_get(t, "contact_area_m2");
  size_t n = json_array_size(F);
  ck_assert(n > 2 && json_array_size(A) == n);
  printf("contact: d_p = 17 um, C_f = 1e19 Pa m^-3/2, %zu load steps to F_p = %.4e N: largest overlap %.3e of "
         "h_p (tolerance 1e-2); F1 = %.4e N, F2 = %.4e N\n", n, json_number_value(json_array_get(F, n - 1)), wmax,
         jnum(js, "F1_N"), jnum(js, "F2_N"));
  ck_assert(wmax < 0.01);
  int contact_steps = 0;
  for (size_t k = 1; k < n; k++) {
    double f0 = json_number_value(json_array_get(F, k - 1)), f1 = json_number_value(json_array_get(F, k));
    double a0 = json_number_value(json_array_get(A, k - 1)), a1 = json_number_value(json_array_get(A, k));
    ck_assert_msg(f1 > f0, "F_p does not grow at step %zu", k + 1);
    ck_assert_msg(a1 >= a0 - 1e-3 * d_p * d_p, "the contact area shrinks at step %zu: %.4e -> %.4e m^2", k + 1, a0, a1);
    contact_steps += a1 > 0;
  }
  ck_assert(contact_steps > 0);
  /* Newton: the history of each step (load, iteration, |dx|/|x|) */
  json_t *h = json_object_get(js, "newton_history");
  size_t nh = json_array_size(h), checked = 0;
  for (size_t i = 0; i < nh;) {
    double load = json_number_value(json_array_get(json_array_get(h, i), 0));
    size_t j = i;
    while (j < nh && json_number_value(json_array_get(json_array_get(h, j), 0)) == load) j++;
    size_t m = j - i; /* iterations of this attempt */
    if (m >= 4) {
      double e[4];
      for (int q = 0; q < 4; q++) e[q] = json_number_value(json_array_get(json_array_get(h, j - 4 + q), 2));
      double r1 = e[2] / e[1], r2 = e[3] / e[2];
      if (e[3] < 1e-9) { /* converged attempts only (a failed one is retried) */
        ck_assert_msg(r2 < 0.1 && (r2 < r1 || e[3] < 1e-10), "load %g: increments %.3e %.3e %.3e: not superlinear",
                      load, e[1], e[2], e[3]);
        checked++;
      }
    }
    if (j == nh) {
      printf("contact: Newton history of the last step (load %g):", load);
      for (size_t q = i; q < j; q++) printf(" %.2e", json_number_value(json_array_get(json_array_get(h, q), 2)));
      printf("\n");
    }
    i = j;
  }
  printf("contact: %zu load steps with >= 4 Newton iterations checked superlinear (last ratio of the increments "
         "< 0.1 and falling, or the last increment at the round-off floor < 1e-10)\n", checked);
  ck_assert(checked > 0);
  json_decref(js);
}
END_TEST

START_TEST(mesh) {
  json_t *a = run_case("pillar_mesh1"), *b = run_case("pillar_mesh2"), *c = run_case("pillar_mesh3");
  double pa = jnum(a, "protrusion_beta_m"), pb = jnum(b, "protrusion_beta_m"), pc = jnum(c, "protrusion_beta_m");
  double qb = jnum(b, "protrusion_alpha_m"), qc = jnum(c, "protrusion_alpha_m");
  printf("mesh: delta + Delta z at beta %.6e m (fig4_9 mesh) -> %.6e m (sizes halved, %+.3f%%) -> %.6e m "
         "(halved again): %+.3f%% (tolerance 1%%); at alpha %+.3f%%\n", pa, pb, 100 * (pa / pb - 1), pc,
         100 * (pb / pc - 1), 100 * (qb / qc - 1));
  ck_assert(fabs(pb / pc - 1) < 0.01);
  json_decref(a);
  json_decref(b);
  json_decref(c);
}
END_TEST

int main(void) {
  const named_test tests[] = {{"sneddon", sneddon}, {"contact", contact}, {"mesh", mesh}};
  return check_main("pillar", 1200, tests, sizeof tests / sizeof tests[0]);
}
