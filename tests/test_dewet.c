/* test_dewet.c -- the coupled axisymmetric dewetting model (dewet.c) on the
 * thesis Fig 2.9 geometry (tests/dewet_*.case: the fig2_9 parameters with a
 * 2 um FE mesh, which only carries the hemisphere's smooth correction).
 *
 *  squeeze     S_Pi = 0, no defect: h(0, t) ~ t^beta with beta = -0.5 +- 0.05
 *      over 1.5 s < t < 15 s (a decade), and the pressure approaches Hertz:
 *      its peak at t = 20 s is within 5% of P0 = 2 a E* / (pi R_L) for the
 *      contact radius a = radius of the minimum film thickness.
 *  viscosity   doubling eta doubles the dewetting onset t_d to within 2%
 *      (thesis 2.5.1: the viscosity only rescales time).
 *  onset       the dry spot appears at the defect (r_cl <= w_d when first
 *      seen) and grows monotonically (no decrease larger than 5 nm between
 *      steps) up to r_cl = 15 um.
 *  grid        halving the film spacing at the contact line (0.1 -> 0.05 um)
 *      changes the contact line's travel time t(r_cl = 15 um) - t_d by less
 *      than 3% (a static grid traps the front: ../shared/DESIGN.md).
 */
#include <check.h>
#include <hdf5.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analytic.h"
#include "case.h"
#include "check_main.h"
#include "dewet.h"
#include "elastic.h"
#include "h5out.h"
#include "proc.h"

static const char *out_dir(void) {
  const char *o = getenv("WETAD_TEST_OUT");
  return (o && *o) ? o : "build/test-out";
}

/* run a case into WETAD_TEST_OUT/<name> (once per test session: make test
 * empties WETAD_TEST_OUT first); returns the summary */
static json_t *run_case(const char *name, case_t **cp, elastic_paths *p) {
  char path[512], dir[1024], err[4096];
  snprintf(path, sizeof path, "tests/%s.case", name);
  case_t *c = case_load(path, err, sizeof err);
  ck_assert_msg(c, "%s", err);
  snprintf(dir, sizeof dir, "%s/%s", out_dir(), name);
  elastic_paths_init(p, c, dir);
  util_path(p->cache, sizeof p->cache, "%s/cache", out_dir());
  char sp[1200];
  snprintf(sp, sizeof sp, "%s/summary.json", dir);
  if (access(sp, R_OK) != 0)
    ck_assert_msg(model_dewetting_run(c, p, 0, err, sizeof err) == 0, "%s: %s", name, err);
  json_error_t je;
  json_t *s = json_load_file(sp, 0, &je);
  ck_assert_msg(s, "%s: %s", sp, je.text);
  *cp = c;
  return s;
}

static double jget(json_t *s, const char *k) {
  json_t *v = json_object_get(s, k);
  return json_is_number(v) ? json_number_value(v) : NAN;
}

typedef struct {
  size_t ns, n;
  double *t, *h0, *rcl, *r, *H, *P;
} run_data;

static void read_run_h5(const elastic_paths *p, run_data *d) {
  char path[4200];
  util_path(path, sizeof path, "%s/run.h5", p->dir);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  ck_assert_msg(f >= 0, "cannot open %s", path);
  int rank;
  size_t dims[2];
  ck_assert(h5in_dataset(f, "series/t", &rank, dims, &d->t) == 0);
  d->ns = dims[0];
  ck_assert(h5in_dataset(f, "series/h_axis", &rank, dims, &d->h0) == 0);
  ck_assert(h5in_dataset(f, "series/r_cl", &rank, dims, &d->rcl) == 0);
  ck_assert(h5in_dataset(f, "r", &rank, dims, &d->r) == 0);
  d->n = dims[0];
  ck_assert(h5in_dataset(f, "h", &rank, dims, &d->H) == 0 && dims[0] == d->ns && dims[1] == d->n);
  ck_assert(h5in_dataset(f, "P", &rank, dims, &d->P) == 0);
  H5Fclose(f);
}

static void free_run(run_data *d) {
  free(d->t), free(d->h0), free(d->rcl), free(d->r), free(d->H), free(d->P);
}

START_TEST(squeeze) {
  case_t *c;
  elastic_paths p;
  json_t *s = run_case("dewet_noS", &c, &p);
  run_data d;
  read_run_h5(&p, &d);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  size_t k = 0;
  for (size_t i = 0; i < d.ns; i++) {
    if (d.t[i] < 1.5 || d.t[i] > 15) continue;
    double x = log(d.t[i]), y = log(d.h0[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y, k++;
  }
  ck_assert_uint_ge(k, 5);
  double beta = (k * sxy - sx * sy) / (k * sxx - sx * sx);
  /* Hertz at the last step */
  const double *h = d.H + (d.ns - 1) * d.n, *P = d.P + (d.ns - 1) * d.n;
  size_t im = 1;
  for (size_t i = 1; i + 1 < d.n; i++)
    if (h[i] < h[im]) im = i;
  double a = d.r[im], Pm = 0;
  for (size_t i = 0; i < d.n; i++) Pm = fmax(Pm, P[i]);
  double P0 = hertz_p0(a, case_num(c, "geometry", "R_L"),
                       hertz_estar(case_num(c, "material", "Y"), case_num(c, "material", "nu")));
  printf("squeeze: h(0,t) ~ t^%.4f over 1.5-15 s (want -0.5 +- 0.05, %zu points); at t = %.3g s "
         "peak P = %.4g Pa, Hertz P0 = %.4g Pa for a = %.4g um (%+.2f%%, tolerance 5%%)\n",
         beta, k, d.t[d.ns - 1], Pm, P0, a * 1e6, 100 * (Pm / P0 - 1));
  ck_assert_msg(fabs(beta + 0.5) <= 0.05, "thinning exponent %.4f", beta);
  ck_assert_msg(fabs(Pm / P0 - 1) <= 0.05, "peak pressure %.4g vs P0 %.4g", Pm, P0);
  free_run(&d);
  json_decref(s);
  case_free(c);
}
END_TEST

START_TEST(viscosity) {
  case_t *c1, *c2;
  elastic_paths p1, p2;
  json_t *s1 = run_case("dewet_td", &c1, &p1), *s2 = run_case("dewet_td_2eta", &c2, &p2);
  double t1 = jget(s1, "t_d_s"), t2 = jget(s2, "t_d_s");
  printf("viscosity: t_d = %.5g s (eta), %.5g s (2 eta), ratio %.4f (want 2 within 2%%)\n", t1, t2,
         t2 / t1);
  ck_assert_msg(isfinite(t1) && isfinite(t2), "no dewetting onset");
  ck_assert_msg(fabs(t2 / t1 / 2 - 1) <= 0.02, "t_d ratio %.4f", t2 / t1);
  json_decref(s1), json_decref(s2);
  case_free(c1), case_free(c2);
}
END_TEST

START_TEST(onset) {
  case_t *c;
  elastic_paths p;
  json_t *s = run_case("dewet_start", &c, &p);
  run_data d;
  read_run_h5(&p, &d);
  double w_d = case_num(c, "defect", "w_d"), first = NAN, worst = 0, last = NAN;
  for (size_t i = 0; i < d.ns; i++) {
    if (isnan(d.rcl[i])) {
      ck_assert_msg(isnan(first), "the dry spot disappeared at t = %g s", d.t[i]);
      continue;
    }
    if (isnan(first)) first = d.rcl[i];
    if (!isnan(last)) worst = fmax(worst, last - d.rcl[i]);
    last = d.rcl[i];
  }
  printf("onset: first dry spot r_cl = %.3g um (defect w_d = %.3g um), largest decrease %.3g nm "
         "(tolerance 5 nm), reached %.3g um\n", first * 1e6, w_d * 1e6, worst * 1e9, last * 1e6);
  ck_assert_msg(!isnan(first) && first <= w_d, "dry spot started at %g m, not at the defect", first);
  ck_assert_msg(worst <= 5e-9, "r_cl decreased by %.3g nm", worst * 1e9);
  ck_assert(last >= 15e-6);
  free_run(&d);
  json_decref(s);
  case_free(c);
}
END_TEST

/* t(r_cl = r) - t_d by interpolation in the series */
static double travel_time(const run_data *d, double r) {
  double td = NAN;
  for (size_t i = 0; i < d->ns; i++) {
    if (isnan(d->rcl[i])) continue;
    if (isnan(td)) td = d->t[i];
    if (d->rcl[i] >= r && i > 0 && !isnan(d->rcl[i - 1]))
      return d->t[i - 1] + (r - d->rcl[i - 1]) / (d->rcl[i] - d->rcl[i - 1]) * (d->t[i] - d->t[i - 1]) - td;
  }
  return NAN;
}

START_TEST(grid) {
  case_t *c1, *c2;
  elastic_paths p1, p2;
  json_t *s1 = run_case("dewet_start", &c1, &p1), *s2 = run_case("dewet_start_fine", &c2, &p2);
  run_data d1, d2;
  read_run_h5(&p1, &d1);
  read_run_h5(&p2, &d2);
  double T1 = travel_time(&d1, 15e-6), T2 = travel_time(&d2, 15e-6);
  printf("grid: t(r_cl = 15 um) - t_d = %.5g s (dr_cl 0.1 um), %.5g s (0.05 um): %+.2f%% "
         "(tolerance 3%%)\n", T1, T2, 100 * (T2 / T1 - 1));
  ck_assert_msg(isfinite(T1) && isfinite(T2), "contact line did not reach 15 um");
  ck_assert_msg(fabs(T2 / T1 - 1) <= 0.03, "travel time changed by %.3g%%", 100 * (T2 / T1 - 1));
  free_run(&d1), free_run(&d2);
  json_decref(s1), json_decref(s2);
  case_free(c1), case_free(c2);
}
END_TEST

int main(void) {
  const named_test tests[] = {
      {"squeeze", squeeze},
      {"viscosity", viscosity},
      {"onset", onset},
      {"grid", grid}};
  return check_main("dewet", 900, tests, sizeof tests / sizeof tests[0]);
}
