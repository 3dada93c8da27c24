/* test_case.c -- case files: unit conversion to SI, schema defaults, and
 * rejection of malformed files with file:line, key and reason.
 *
 * Checks (tolerance): parsed values equal the SI value to 1e-15 relative
 * (unit factors are exact decimal scalings); every file in tests/bad/ is
 * rejected by case_load with the expected message and line, and by the
 * command `wetad check` (sanitizer build) with exit status 2 and the same
 * message on stderr, without crashing.  Built with ASan + UBSan.
 */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "app/registry.h"
#include "base/case.h"
#include "base/util.h"
#include "tools/proc.h"
#include "base/units.h"

#define REL_EQ(a, b) ck_assert_msg(fabs((a) - (b)) <= 1e-15 * fabs(b), "%.17g != %.17g", (a), (b))

START_TEST(units_convert) {
  struct { const char *u; double f; const unit_dim *d; } t[] = {
      {"um", 1e-6, &DIM_LENGTH},     {"nm", 1e-9, &DIM_LENGTH},
      {"mN/m", 1e-3, &DIM_TENSION},  {"Pa s", 1.0, &DIM_VISCOSITY},
      {"Pa  s", 1.0, &DIM_VISCOSITY}, {"mPa.s", 1e-3, &DIM_VISCOSITY},
      {"kV", 1e3, &DIM_VOLTAGE},     {"pS/m", 1e-12, &DIM_CONDUCTIVITY},
      {"fS/m", 1e-15, &DIM_CONDUCTIVITY}, {"S", 1.0, &DIM_CONDUCTANCE},
      {"MV/m", 1e6, &DIM_EFIELD},    {"um/V", 1e-6, &DIM_INV_EFIELD},
      {"Pa/m^1.5", 1.0, &DIM_PENALTY}, {"ms", 1e-3, &DIM_TIME},
      {"MPa", 1e6, &DIM_PRESSURE},   {"kPa", 1e3, &DIM_PRESSURE},
  };
  for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
    double f;
    unit_dim d;
    ck_assert_msg(unit_lookup(t[i].u, &f, &d) == 0, "unit %s unknown", t[i].u);
    REL_EQ(f, t[i].f);
    ck_assert(unit_dim_equal(d, *t[i].d));
  }
  double f;
  unit_dim d;
  ck_assert_int_eq(unit_lookup("furlong", &f, &d), -1);
}
END_TEST

START_TEST(good_dewetting) {
  char err[1024];
  case_t *c = case_load("tests/good_dewetting.case", err, sizeof err);
  ck_assert_msg(c != NULL, "%s", err);
  REL_EQ(case_num(c, "geometry", "R_L"), 1.7e-3);
  REL_EQ(case_num(c, "material", "Y"), 1.365e6);
  REL_EQ(case_num(c, "film", "eta"), 0.2646);
  REL_EQ(case_num(c, "disjoining", "S"), 2.5e-3);
  REL_EQ(case_num(c, "disjoining", "h_star"), 5e-9);
  REL_EQ(case_num(c, "kinematics", "b1"), -36.76e-6);
  ck_assert_int_eq(case_int(c, "disjoining", "n"), 3);
  ck_assert_int_eq(case_int(c, "mesh", "FE_Order"), 2);       /* default */
  REL_EQ(case_num(c, "mesh", "lc_fine"), 1e-6);                /* default "1 um" */
  ck_assert_int_eq(case_get(c, "mesh", "lc_fine")->line, 0);
  ck_assert_int_eq(case_get(c, "material", "Y")->line, 7);
  ck_assert_str_eq(c->name, "good_dewetting");
  /* -setnumber pairs reach gmsh for geometry/mesh keys only */
  size_t n;
  tool_param *tp = case_params(c, CASE_TO_GMSH, NULL, 0, &n);
  ck_assert(tp != NULL);
  int saw_RL = 0, saw_Y = 0;
  for (size_t i = 0; i < n; i++) {
    if (!strcmp(tp[i].name, "R_L")) saw_RL = (tp[i].value == 1.7e-3);
    if (!strcmp(tp[i].name, "Y")) saw_Y = 1;
  }
  ck_assert(saw_RL && !saw_Y);
  free(tp);
  case_free(c);
}
END_TEST

/* file, expected line (0 = none), expected message part */
static const struct { const char *file; int line; const char *msg; } bad[] = {
    {"unknown_key", 6, "[material] Yy: unknown key (did you mean [material] Y"},
    {"duplicate_key", 11, "[material] nu: duplicate key (first set on line 7)"},
    {"missing_required", 0, "[material] Y: missing required key"},
    {"bad_number", 6, "[material] Y: cannot read a number from '1.3x5 MPa'"},
    {"unknown_unit", 4, "[geometry] R_L: unknown unit 'furlong'"},
    {"wrong_dimension", 4, "unit 'MPa' is a pressure, but R_L is a length"},
    {"missing_unit", 4, "[geometry] R_L: missing unit"},
    {"negative_Y", 6, "[material] Y: nonphysical value Y"},
    {"nu_half", 7, "[material] nu: nonphysical value nu = 0.5"},
    {"unknown_section", 6, "unknown section [materail] (did you mean [material]?)"},
    {"syntax_error", 7, "syntax error"},
    {"unknown_model", 2, "'hertz_3d' is not one of"},
    {"unused_section", 11, "section [film] is not used by model 'hertz_axi'"},
    {"continuation", 8, "multi-line values are not allowed"},
    {"empty", 0, "[case] model: missing required key"},
    {"hertz_a_too_large", 9, "[hertz] a: a = 0.001 must be smaller than r_fine"},
    {"n_le_m", 13, "Eq. 2.9 needs n > m, got n = 2, m = 3"},
    {"eta_zero", 9, "[film] eta: nonphysical value eta = 0"},
    {"h_star_zero", 12, "[disjoining] h_star: nonphysical value"},
    {"n_not_integer", 13, "[disjoining] n: must be an integer"},
    {"long_line", 3, "line longer than"},
    {"electro_n_odd", 4, "[electrodes] n_el: nonphysical value: the quarter domain holds n/2"},
    {"rough_dr_fine", 27, "[roughness] dr: the pattern's spacing 2e-08 must not be finer than dr_cl = 5e-08"},
    {"rough_dr_coarse", 27, "[roughness] dr: the film grid over the pattern ([roughness] dr = 5e-07) must resolve the wavelength lambda = 3e-06 with at least 10 nodes"},
    {"halfspace_soft_substrate", 11, "[film] elastic: halfspace is the lens alone on a rigid substrate"},
    {"electro_a_ge_b", 4, "[electrodes] a_el: a_el = 0.0002 must be smaller than b_el"},
    {"d3_axi_grid_key", 11, "[film] dr_cl: not used by model dewetting_3d (the axisymmetric film grid"},
    {"d3_phi0", 12, "[film_mesh] phi0: 60 is not one of 45, 90, 180, 360"},
    {"thread_wide", 16, "[thread] half_width: 2 um must be smaller than the box across the thread, Lx = 1.5 um"},
    {"thread_kinematics", 15, "[kinematics] b0: not used by model thread"},
    {"d3_curve_comove", 14, "[film_mesh] band_line = curve needs band_comove = off"},
    {"d3_curve_axis", 14, "[film_mesh] band_line = curve needs the defect off the axis (r_d > 0)"},
    {"d3_comove_couette", 14, "[film_mesh] band_comove = on needs [film] couette = off"},
    {"axi_stop_spots", 21, "[output] stop: spots is the 3-D models'"},
};

START_TEST(bad_in_process) {
  char path[256], err[2048], want[2300];
  snprintf(path, sizeof path, "tests/bad/%s.case", bad[_i].file);
  case_t *c = case_load(path, err, sizeof err);
  ck_assert_msg(c == NULL, "%s was accepted", path);
  if (bad[_i].line)
    snprintf(want, sizeof want, "%s:%d: ", path, bad[_i].line);
  else
    snprintf(want, sizeof want, "%s: ", path);
  ck_assert_msg(strncmp(err, want, strlen(want)) == 0, "%s: message '%s' does not start with '%s'",
                path, err, want);
  ck_assert_msg(strstr(err, bad[_i].msg) != NULL, "%s: message '%s' lacks '%s'", path, err,
                bad[_i].msg);
}
END_TEST

START_TEST(bad_command) {
  const char *bin = getenv("WETAD_BIN_SAN");
  ck_assert_msg(bin && *bin, "WETAD_BIN_SAN not set (run through make test)");
  char path[256], log[512], err[512];
  snprintf(path, sizeof path, "tests/bad/%s.case", bad[_i].file);
  const char *out = getenv("WETAD_TEST_OUT");
  snprintf(log, sizeof log, "%s/bad-%s.log", out ? out : "/tmp", bad[_i].file);
  proc_argv a = {0};
  ck_assert(!proc_argv_add(&a, bin) && !proc_argv_add(&a, "check") && !proc_argv_add(&a, path));
  int rc = proc_run(&a, log, err, sizeof err);
  proc_argv_free(&a);
  ck_assert_msg(rc == 2, "%s: exit status %d, want 2 (%s)", path, rc, err);
  char *text = util_read_file(log, NULL);
  ck_assert(text != NULL);
  ck_assert_msg(strstr(text, bad[_i].msg) != NULL, "%s: stderr '%s' lacks '%s'", path, text,
                bad[_i].msg);
  ck_assert_msg(strstr(text, "runtime error") == NULL && strstr(text, "AddressSanitizer") == NULL,
                "%s: sanitizer report: %s", path, text);
  free(text);
}
END_TEST

int main(void) {
  if (wetad_registry_init()) return EXIT_FAILURE; /* the case schema */
  Suite *s = suite_create("case");
  TCase *tc = tcase_create("parser");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, units_convert);
  tcase_add_test(tc, good_dewetting);
  int nbad = (int)(sizeof bad / sizeof bad[0]);
  tcase_add_loop_test(tc, bad_in_process, 0, nbad);
  tcase_add_loop_test(tc, bad_command, 0, nbad);
  suite_add_tcase(s, tc);
  SRunner *sr = srunner_create(s);
  srunner_run_all(sr, CK_NORMAL);
  int failed = srunner_ntests_failed(sr);
  srunner_free(sr);
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
