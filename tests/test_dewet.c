/* test_dewet.c -- the coupled axisymmetric dewetting model (dewet.c) on the
 * thesis Fig 2.9 geometry (tests/dewet_*.case: the fig2_9 parameters with a
 * 2 um FE mesh, which only carries the hemisphere's smooth correction).
 *
 *  squeeze     S_Pi = 0, no defect: h(0, t) ~ t^beta with beta = -0.5 +- 0.05
 *      over 1.5 s < t < 15 s (a decade), and the pressure approaches Hertz:
 *      its peak at t = 20 s is within 5% of P0 = 2 a E* / (pi R_L) for the
 *      contact radius a = radius of the minimum film thickness.
 *  viscosity   doubling eta doubles the dewetting onset t_d and the time
 *      t_cs at which the contact line reaches r_cs, each to within 2%
 *      (thesis 2.5.1: the viscosity only rescales time).
 *  d3_viscosity  the same on the 3-D film engine (model dewetting_3d,
 *      tests/d3_eta.case and d3_2eta.case: dewet_tcs's lens on a coarse 45
 *      degree sector, to a mean contact-line radius of 4 um): t_d and the
 *      time from t_d to 4 um double to within 2% each; and t_d meets model
 *      A's (dewet_tcs, the same physics on the line of nodes) to 2% (a
 *      coarse mesh: 1 um triangles at the apex, 4 um at the rim); the
 *      first dry spot is within w_d / 4 of the apex in both runs (the
 *      defect's, not one the coarse rim seeds).
 *  d3_band  the line-following mesh (tests/d3_band.case): at least 3
 *      remeshes, each keeping the volume to 1e-12, the balance over the
 *      run (backward Euler) to 1e-10, the line circular to 2% at 4 um.
 *  d3_cm    the co-moving band (tests/d3_cm.case): d3_band's conservation
 *      and circularity with the band's nodes moving with the line, its
 *      t(4 um) - t_d within 1% of d3_band's, the band shifted and the line
 *      within the middle of its moved core.
 *  d3_off   the same round a spot off the axis (tests/d3_off.case, the
 *      defect at (40 um, 0)): nucleation at the defect, the conservation
 *      as d3_band's, the line across phi = 0 on both sides, the spot grown
 *      further outward than inward; its azimuthal apex phi_cl (series) with
 *      r_d phi_cl within 30% of its mean radius, no other dry spot.
 *  d3_edge  a spot at the edge of the contact spot (tests/d3_edge.case and
 *      d3_edge_2eta.case, the bands round the line as a curve): eta doubled
 *      doubles t_d and the time to s_a = 2.5 um to 2%, d3_band's
 *      conservation, no other spot, longer along the perimeter than across.
 *  edge_fits  Fig 2.13's power-law fits (scripts/fig2_13.py --selftest) on
 *      exact power laws and a 0.65 -> 1 crossover.
 *  interrupt  SIGTERM during the film solve (a cluster's preemption, Ctrl-C),
 *      twice: tests/dewet_tcs43.case (fixed nodes), checkpoints every 0.3 s
 *      of wall, signalled once a checkpoint is half-way between t_d and the
 *      end (after regrids), and once more exactly at the 15th state where a
 *      regrid is due (WETAD_STOP_AT_REGRID, film/driver.c: a signal there
 *      used to lose the regrid); and tests/dewet_l1.case (co-moving nodes),
 *      checkpoints every 0.02 s, signalled once r_cl >= 11.5 um, where the
 *      line moves with its nodes (asserted: the kept run.h5's stretch is a
 *      moving one).  Each run exits with status 75 (EX_TEMPFAIL), keeps
 *      run.h5 (status "interrupted", no summary.json) whose series equals
 *      the uninterrupted run's first steps to 1e-12, and --resume gives the
 *      uninterrupted run's whole series and every number of its summary to
 *      1e-12 (the same computation: the checkpoint keeps BDF2's history with
 *      its transient variables, the grid's windows, the co-moving stretch's
 *      node paths and the counters; measured 0); a plain rerun between the
 *      two exits 2 and leaves the unfinished run.h5 as it was.
 *  onset       the dry spot appears at the defect (r_cl <= w_d when first
 *      seen) and grows monotonically (no decrease larger than 5 nm between
 *      steps) up to r_cs.
 *  grid        halving the film spacing at the contact line (0.1 -> 0.05 um)
 *      changes t_cs - t_d by less than 3% (a static grid traps the front:
 *      ../shared/DESIGN.md).
 *  grid43      the same with (n, m) = (4, 3), whose cohesive zone at the
 *      contact line is ~18 nm (~80 nm for (3, 2)): from dr_cl = 0.025 to
 *      0.0125 um the time from t_d to r_cl = 30 um and v_cl at r0 = 25 um
 *      change by less than 3% each (tests/dewet_tcs43*.case; at 0.05 um,
 *      fig2_10's (4, 3) runs 12% slower than at 0.025 um).
 *  scaling     the reduced fig2_11 sweep: five of its cases (scripts/sweep.py
 *      case fig2_11 NAME: Y = 0.7, 1.365, 2.73 MPa at |S| = 2.5 mN/m and
 *      |S| = 1.25, 2.5, 5 mN/m at Y = 1.365 MPa; the fig2_9 film until r_cl =
 *      28 um).  Power-law fits of v_cl(r0 = 25 um) over the three points of
 *      each series: exponents within +-0.1 of -1/2 (Y) and +3/2 (|S|), Eq.
 *      2.27 (thesis -0.505, 1.508); <h>_crit against (w_d |S| / Y)^(1/2),
 *      w_d = 5 um, is linear with R^2 >= 0.98 (thesis Fig 2.11(b)).  These
 *      runs use the plain binary (WETAD_BIN) when make test gives it: the
 *      model's code is sanitized by the four runs above.
 *  chain       the receding line over a rough substrate (dewet_contact_line)
 *      on synthetic films: a dry run from the axis ends at the line (exact
 *      crossing of h = 1.5 h*, to 1e-12 m); a dry spot starting within
 *      `join` of it joins it and leaves one wet island (entrapped liquid);
 *      one starting farther away does not; join = 0 is the flat rule.
 *  patgrid     the film grid over a rough pattern (dewet_grid) on a
 *      synthetic film dry up to a line at 40 um inside a lambda = 6 um, 4
 *      period pattern from 30 um (fig3_12's A*_l6): with [roughness] dr =
 *      0.15 um the window [line - W, line + W] keeps dr_cl = 0.05 um exactly
 *      (1e-12 relative), the pattern away from it and from the margin over
 *      which the spacing grows (dr_pat - dr_cl) / (growth - 1) has dr_pat
 *      exactly, on the lattice k dr_pat (regrids share those nodes);
 *      neighbouring spacings differ by at most the factor 2 (growth 1.15,
 *      and a window's edge snapped to its lattice within half a spacing);
 *      dr = dr_cl gives the grid of dr = 0 node for node; the pattern holds
 *      fewer nodes by at least 2x (the dense LU's cost goes as their cube).
 *  motion  the co-moving lines' motion alone (comove.h): line tracking by
 *      id and speed, patterns translating rigidly by their lines' shifts
 *      (2 and -4 um/s), linear ramps between intervals to 1e-12 m, a wet
 *      ramp due for a rebuild at comove_strain and not before, a step too
 *      long for the lines' speeds capped (no ramp loses more than a fifth),
 *      a pattern without room fixed (see the test's comment).
 *  viscosity, onset and grid run tests/dewet_tcs*.case: a reduced fig2_9
 *  (R_L = 1 mm, a = 120 um, 100 nm defect) whose contact line reaches r_cs
 *  within a test's budget.  Every run is started before the tests read
 *  them, two at a time (prefetch: which binary runs which).
 */
#include <check.h>
#include <hdf5.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sys/stat.h>

#include "analytic/analytic.h"
#include "base/case.h"
#include "base/num.h"
#include "check_main.h"
#include "models/dewetting/comove.h"
#include "models/dewetting/dewet.h"
#include "solid/elastic.h"
#include "base/h5out.h"
#include "base/util.h"
#include "tools/proc.h"
#include "run_spawn.h"

extern char **environ;

static const char *out_dir(void) {
  const char *o = getenv("WETAD_TEST_OUT");
  return (o && *o) ? o : "build/test-out";
}

/* run a case into WETAD_TEST_OUT/<name> (once per test session: make test
 * empties WETAD_TEST_OUT first); returns the summary */
static json_t *run_case(const char *name, case_t **cp, run_paths *p) {
  char path[512], dir[1024], err[4096];
  snprintf(path, sizeof path, "tests/%s.case", name);
  case_t *c = case_load(path, err, sizeof err);
  ck_assert_msg(c, "%s", err);
  snprintf(dir, sizeof dir, "%s/%s", out_dir(), name);
  run_paths_init(p, c, dir);
  util_path(p->cache, sizeof p->cache, "%s/cache", out_dir());
  char sp[1200];
  snprintf(sp, sizeof sp, "%s/summary.json", dir);
  if (access(sp, R_OK) != 0)
    ck_assert_msg(model_of(c)->run(c, p, 0, err, sizeof err) == 0, "%s: %s", name, err);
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

/* the run's run.h5, opened read-only (the test fails if it cannot be) */
static hid_t open_run_h5(const run_paths *p) {
  char path[4200];
  util_path(path, sizeof path, "%s/run.h5", p->dir);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  ck_assert_msg(f >= 0, "cannot open %s", path);
  return f;
}

/* series column `name` of the open run.h5 into *v: its length into *ns
 * (set = 1), or checked against *ns (set = 0) */
static void read_series(hid_t f, const char *name, double **v, size_t *ns, int set) {
  char path[256];
  int rank;
  size_t dims[2];
  snprintf(path, sizeof path, "series/%s", name);
  ck_assert_msg(h5in_dataset(f, path, &rank, dims, v) == 0, "no %s in run.h5", path);
  if (set) *ns = dims[0];
  ck_assert_msg(dims[0] == *ns, "%s: %zu rows against %zu", path, dims[0], *ns);
}

static void read_run_h5(const run_paths *p, run_data *d) {
  hid_t f = open_run_h5(p);
  int rank;
  size_t dims[2];
  read_series(f, "t", &d->t, &d->ns, 1);
  read_series(f, "h_axis", &d->h0, &d->ns, 0);
  read_series(f, "r_cl", &d->rcl, &d->ns, 0);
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
  run_paths p;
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
  run_paths p1, p2;
  json_t *s1 = run_case("dewet_tcs", &c1, &p1), *s2 = run_case("dewet_tcs_2eta", &c2, &p2);
  double t1 = jget(s1, "t_d_s"), t2 = jget(s2, "t_d_s");
  double u1 = jget(s1, "t_cs_s"), u2 = jget(s2, "t_cs_s");
  printf("viscosity: t_d = %.5g s (eta), %.5g s (2 eta), ratio %.4f; t_cs = %.5g s, %.5g s, ratio "
         "%.4f (want 2 within 2%%)\n", t1, t2, t2 / t1, u1, u2, u2 / u1);
  ck_assert_msg(isfinite(t1) && isfinite(t2), "no dewetting onset");
  ck_assert_msg(isfinite(u1) && isfinite(u2) && u1 > t1, "the contact line did not reach r_cs");
  ck_assert_msg(fabs(t2 / t1 / 2 - 1) <= 0.02, "t_d ratio %.4f", t2 / t1);
  ck_assert_msg(fabs(u2 / u1 / 2 - 1) <= 0.02, "t_cs ratio %.4f", u2 / u1);
  json_decref(s1), json_decref(s2);
  case_free(c1), case_free(c2);
}
END_TEST

START_TEST(d3_viscosity) {
  case_t *c1, *c2, *ca;
  run_paths p1, p2, pa;
  json_t *s1 = run_case("d3_eta", &c1, &p1), *s2 = run_case("d3_2eta", &c2, &p2);
  json_t *sa = run_case("dewet_tcs", &ca, &pa);
  double t1 = jget(s1, "t_d_s"), t2 = jget(s2, "t_d_s"), ta = jget(sa, "t_d_s");
  double u1 = jget(s1, "t_rstop_minus_td_s"), u2 = jget(s2, "t_rstop_minus_td_s");
  printf("d3_viscosity: 3-D film (%g nodes, 45 degree sector): t_d = %.5g s (eta), %.5g s (2 eta), ratio %.4f; "
         "t(4 um) - t_d = %.5g s, %.5g s, ratio %.4f (want 2 within 2%%); model A's t_d %.5g s (3-D %+.2f%%, "
         "tolerance 2%%)\n", jget(s1, "film_nodes_max"), t1, t2, t2 / t1, u1, u2, u2 / u1, ta, 100 * (t1 / ta - 1));
  ck_assert_msg(isfinite(t1) && isfinite(t2) && isfinite(u1) && isfinite(u2) && u1 > 0,
                "no dewetting onset, or the line did not reach 4 um");
  ck_assert_msg(fabs(t2 / t1 / 2 - 1) <= 0.02, "t_d ratio %.4f", t2 / t1);
  ck_assert_msg(fabs(u2 / u1 / 2 - 1) <= 0.02, "t(4 um) - t_d ratio %.4f", u2 / u1);
  ck_assert_msg(fabs(t1 / ta - 1) <= 0.02, "3-D t_d %.4g s against model A's %.4g s", t1, ta);
  /* the first dry spot is the defect's (on the axis, w_d = 10 um): within
   * w_d / 4 of the apex, in both runs */
  double w_d = case_num(c1, "defect", "w_d"), o1 = jget(s1, "onset_r_m"), o2 = jget(s2, "onset_r_m");
  printf("d3_viscosity: the first dry spot at r = %.3g um and %.3g um (tolerance w_d / 4 = %.3g um)\n", o1 * 1e6,
         o2 * 1e6, w_d / 4 * 1e6);
  ck_assert_msg(o1 <= w_d / 4 && o2 <= w_d / 4, "the first dry spot at r = %g, %g m, not at the defect", o1, o2);
  json_decref(s1), json_decref(s2), json_decref(sa);
  case_free(c1), case_free(c2), case_free(ca);
}
END_TEST

/* A dry spot at the edge of the contact spot (tests/d3_edge.case: the
 * defect at the Hertz radius 120 um of a small lens, the bands round the
 * line as a curve; d3_edge_2eta.case: eta, t_c and t_end doubled), ~0.2 s
 * past the onset (issue 20's tests on a cheap case):
 *  - eta doubled doubles every time: t_d and the time from t_d until the
 *    spot's half-length along the perimeter s_a = r_d phi_cl reaches
 *    2.5 um, each to 2%;
 *  - the bands followed a spot that nucleated off its defect (at the
 *    thinnest film) and is not star-shaped about it: at least 3 remeshes,
 *    each transfer keeping the volume to 1e-12, the run's balance to 1e-10
 *    (backward Euler), no dry spot besides it;
 *  - the thesis's anisotropy (L493, "the effect of dewetting speed being
 *    higher along the perimeter"): at the end the spot's half-length along
 *    the perimeter exceeds its half-width across it, (r_out - r_in) / 2 on
 *    phi = 0. */
static void edge_series(const run_paths *p, double **t, double **phi, double **rin, double **rout, size_t *ns) {
  hid_t f = open_run_h5(p);
  read_series(f, "t", t, ns, 1);
  read_series(f, "phi_cl", phi, ns, 0);
  read_series(f, "r_cl_in", rin, ns, 0);
  read_series(f, "r_cl_out", rout, ns, 0);
  H5Fclose(f);
}

START_TEST(d3_edge) {
  const char *nm[2] = {"d3_edge", "d3_edge_2eta"};
  case_t *c[2];
  run_paths p[2];
  json_t *s[2];
  double td[2], T[2], sa_end = NAN, half_w = NAN;
  const double S = 2.5e-6;
  for (int k = 0; k < 2; k++) {
    s[k] = run_case(nm[k], &c[k], &p[k]);
    double *t, *phi, *rin, *rout;
    size_t ns;
    edge_series(&p[k], &t, &phi, &rin, &rout, &ns);
    double r_d = case_num(c[k], "defect", "r_d");
    for (size_t i = 0; i < ns; i++) phi[i] = isnan(phi[i]) ? 0 : r_d * phi[i]; /* s_a (0 before the onset) */
    td[k] = jget(s[k], "t_d_s");
    T[k] = num_first_crossing(t, phi, ns, 1, S) - td[k];
    if (k == 0) sa_end = phi[ns - 1], half_w = (rout[ns - 1] - rin[ns - 1]) / 2;
    double nr = jget(s[k], "remeshes"), dv = jget(s[k], "remesh_volume_change_max");
    double bal = jget(s[k], "volume_balance_max"), sp = jget(s[k], "spots_besides_defect");
    double off = fabs(jget(s[k], "onset_r_m") - r_d);
    printf("d3_edge: %s: onset %.3g um outward of the defect, %g remeshes round the curve (each transfer %.2e, "
           "tolerance 1e-12), balance %.2e (tolerance 1e-10), %g other spots (want 0)\n", nm[k], off * 1e6, nr, dv,
           bal, sp);
    ck_assert_msg(nr >= 3, "%s: %g remeshes", nm[k], nr);
    ck_assert_msg(dv <= 1e-12 && bal <= 1e-10, "%s: transfer %.3e, balance %.3e", nm[k], dv, bal);
    ck_assert_msg(sp == 0, "%s: %g dry spots besides the defect's", nm[k], sp);
    free(t), free(phi), free(rin), free(rout);
  }
  printf("d3_edge: t_d = %.5g s, %.5g s (ratio %.4f); t(s_a = 2.5 um) - t_d = %.5g s, %.5g s (ratio %.4f; want 2 "
         "within 2%%); at the end s_a = %.3g um along the perimeter against a half-width %.3g um across it (want "
         "larger)\n", td[0], td[1], td[1] / td[0], T[0], T[1], T[1] / T[0], sa_end * 1e6, half_w * 1e6);
  ck_assert_msg(isfinite(T[0]) && isfinite(T[1]) && T[0] > 0, "s_a did not reach 2.5 um");
  ck_assert_msg(fabs(td[1] / td[0] / 2 - 1) <= 0.02, "t_d ratio %.4f", td[1] / td[0]);
  ck_assert_msg(fabs(T[1] / T[0] / 2 - 1) <= 0.02, "t(s_a = 2.5 um) - t_d ratio %.4f", T[1] / T[0]);
  ck_assert_msg(sa_end > half_w, "s_a %.3g um, half-width %.3g um", sa_end * 1e6, half_w * 1e6);
  for (int k = 0; k < 2; k++) json_decref(s[k]), case_free(c[k]);
}
END_TEST

/* The line-following mesh (tests/d3_band.case: d3_eta with [film_mesh]
 * line_band = on, backward Euler, to a mean line of 4 um): the line is
 * remeshed round at least 3 times; each transfer keeps the film's volume to
 * 1e-12 (the cell transfer, and the mesh beyond r_line the same at every
 * remesh so that the P = 0 arc's cells stay put); over the run the volume
 * changes by the outflow to 1e-10 (backward Euler: exact per step); and the
 * line stays circular, (max - min) / mean of r_cl(phi) at 4 um below 2%
 * (the fixed 1 um mesh gives 0.14 at 1-2 um). */
START_TEST(d3_band) {
  case_t *c;
  run_paths p;
  json_t *s = run_case("d3_band", &c, &p);
  double nr = jget(s, "remeshes"), dv = jget(s, "remesh_volume_change_max"), bal = jget(s, "volume_balance_max");
  double an = jget(s, "r_cl_anisotropy_rstop");
  printf("d3_band: %g remeshes (%g nodes at most); each transfer changed the volume by at most %.2e (tolerance "
         "1e-12); volume balance over the run %.2e (tolerance 1e-10); anisotropy of the line at 4 um %.2e "
         "(tolerance 0.02); t(4 um) - t_d = %.4g s, %g steps, wall %.1f s (remeshing %.1f s)\n", nr,
         jget(s, "film_nodes_max"), dv, bal, an, jget(s, "t_rstop_minus_td_s"), jget(s, "steps"), jget(s, "wall_s"),
         jget(s, "wall_remesh_s"));
  ck_assert_msg(nr >= 3, "only %g remeshes", nr);
  ck_assert(dv <= 1e-12);
  ck_assert(bal <= 1e-10);
  ck_assert(an <= 0.02);
  json_decref(s);
  case_free(c);
}
END_TEST

/* The co-moving band (tests/d3_cm.case: d3_band with [film_mesh]
 * band_comove = on, backward Euler, to a mean line of 4 um): between
 * remeshes the band's nodes move with the line.  Over the run the volume
 * changes by the outflow to 1e-10 (the moving nodes' sweep rates are the
 * solver's: exact per step, through the remeshes); the line is the fixed
 * band's, t(4 um) - t_d within 1% of d3_band's (measured -0.66%: both are
 * the same discretisation, their step sequences differ); it stays circular
 * (anisotropy at 4 um below 2%, as d3_band's); and the band did move: its
 * rungs were shifted by at least two core spacings (40 nm each) while the
 * line stayed within the middle 0.6 of the moved core (the remesh rule's
 * bound, checked at every accepted step). */
START_TEST(d3_cm) {
  case_t *c, *cf;
  run_paths p, pf;
  json_t *s = run_case("d3_cm", &c, &p), *sf = run_case("d3_band", &cf, &pf);
  double bal = jget(s, "volume_balance_max"), an = jget(s, "r_cl_anisotropy_rstop");
  double u = jget(s, "t_rstop_minus_td_s"), uf = jget(sf, "t_rstop_minus_td_s");
  double sh = jget(s, "comove_shift_max_m"), lag = jget(s, "comove_lag_max"), dl = jget(s, "band_delta_m");
  printf("d3_cm: t(4 um) - t_d = %.5g s co-moving, %.5g s on the fixed band (%+.3f%%, tolerance 1%%); volume balance "
         "%.2e (tolerance 1e-10); anisotropy %.2e (tolerance 0.02); rungs shifted up to %.3g um (at least 2 spacings, "
         "%.3g um); the line's lag at most %.3f of the core's half-width (at most 0.6); %g steps against %g, %g "
         "geometries (%.1f s), %g remeshes, wall %.1f s against %.1f s\n", u, uf, 100 * (u / uf - 1), bal, an,
         sh * 1e6, 2 * dl * 1e6, lag, jget(s, "steps"), jget(sf, "steps"), jget(s, "comove_geometries"),
         jget(s, "wall_comove_geometry_s"), jget(s, "remeshes"), jget(s, "wall_s"), jget(sf, "wall_s"));
  ck_assert_msg(fabs(u / uf - 1) <= 0.01, "t(4 um) - t_d %.5g s against the fixed band's %.5g s", u, uf);
  ck_assert(bal <= 1e-10);
  ck_assert(an <= 0.02);
  ck_assert_msg(sh >= 2 * dl, "the band moved by %.3g m only", sh);
  ck_assert_msg(lag <= 0.6, "the line lagged %.3f core half-widths behind the moved band", lag);
  json_decref(s), json_decref(sf);
  case_free(c), case_free(cf);
}
END_TEST

/* The line-following mesh round a dry spot off the axis (tests/d3_off.case:
 * d3_band with the defect at the point (r_d, 0) = (40 um, 0) of the mirror
 * plane, backward Euler, to a mean radius of 3 um about the defect): the
 * first dry spot is the defect's (within w_d / 4 of (r_d, 0)); the band
 * (from the mirror plane round the defect back to it) is rebuilt at least 3
 * times, each transfer keeping the volume to 1e-12; the volume balance over
 * the run is 1e-10 (backward Euler: exact per step); at the end the line
 * crosses the mirror plane on both sides of the defect, and the spot has
 * grown further outward than inward (thesis Fig 2.4, L379: the line is
 * accelerated by the contact spot's radially increasing pressure gradient;
 * measured 4.0 against 2.0 um at a mean radius of 3 um: the film thins
 * towards the rim) */
START_TEST(d3_off) {
  case_t *c;
  run_paths p;
  json_t *s = run_case("d3_off", &c, &p);
  double nr = jget(s, "remeshes"), dv = jget(s, "remesh_volume_change_max"), bal = jget(s, "volume_balance_max");
  double r_d = case_num(c, "defect", "r_d"), w_d = case_num(c, "defect", "w_d");
  double orr = jget(s, "onset_r_m"), oph = jget(s, "onset_phi_deg") * M_PI / 180;
  double od = hypot(orr * cos(oph) - r_d, orr * sin(oph));
  double rin = jget(s, "r_cl_in_end_m"), rout = jget(s, "r_cl_out_end_m");
  printf("d3_off: the first dry spot %.3g um from the defect at (%.3g um, 0) (tolerance w_d / 4 = %.3g um); %g "
         "remeshes (%g nodes at most, %g fallbacks to the first-order transfer); each transfer changed the volume "
         "by at most %.2e (tolerance 1e-12); volume balance over the run %.2e (tolerance 1e-10); at a mean radius "
         "of 3 um the line crosses phi = 0 %.3g um inward and %.3g um outward of the defect; %g steps, wall %.1f s\n",
         od * 1e6, r_d * 1e6, w_d / 4 * 1e6, nr, jget(s, "film_nodes_max"), jget(s, "remesh_transfer_fallbacks"), dv,
         bal, (r_d - rin) * 1e6, (rout - r_d) * 1e6, jget(s, "steps"), jget(s, "wall_s"));
  ck_assert_msg(od <= w_d / 4, "the first dry spot %g m from the defect", od);
  ck_assert_msg(nr >= 3, "only %g remeshes", nr);
  ck_assert(dv <= 1e-12);
  ck_assert(bal <= 1e-10);
  ck_assert_msg(isfinite(rin) && isfinite(rout) && rin < r_d && rout > r_d, "the line does not cross phi = 0 on "
                "both sides of the defect (%g, %g m)", rin, rout);
  ck_assert_msg(rout - r_d > r_d - rin, "the spot grew further inward (%g m) than outward (%g m)", r_d - rin,
                rout - r_d);
  /* the azimuthal apex (series phi_cl, from the dry nodes' labels) against
   * the rays' mean radius: a round spot of radius rho about (r_d, 0) reaches
   * phi = asin(rho / r_d), so r_d phi_cl ~ rho; the spot is not round (its
   * line 2 um inward, 4 um outward of the defect), hence +-30% */
  double phi = jget(s, "phi_cl_end_rad"), rho = jget(s, "r_cl_end_m"), spots = jget(s, "spots_besides_defect");
  printf("d3_off: the spot's azimuthal apex phi_cl = %.4g rad, r_d phi_cl = %.3g um against its mean radius %.3g um "
         "(ratio %.3f, tolerance 0.7..1.3); %g dry spots besides the defect's at any step (0 expected)\n", phi,
         r_d * phi * 1e6, rho * 1e6, r_d * phi / rho, spots);
  ck_assert(isfinite(phi) && r_d * phi / rho >= 0.7 && r_d * phi / rho <= 1.3);
  ck_assert(spots == 0);
  json_decref(s);
  case_free(c);
}
END_TEST

/* Fig 2.13's extraction (scripts/fig2_13.py --selftest): its fits with a
 * free t0 recover exact power laws s = A (t - t0)^zeta (zeta 0.65, 0.62, 1)
 * to 1e-6 in zeta and t0, the late and local exponents too, and on s =
 * a (t - t0)^0.65 + c (t - t0) the late exponent equals the exact local
 * exponent's mean over the window to 0.02 (the script states both) */
START_TEST(edge_fits) {
  char log[1100], err[1024];
  snprintf(log, sizeof log, "%s/fig2_13_selftest.log", out_dir());
  proc_argv a = {0};
  int rc = proc_argv_add(&a, "/usr/bin/python3") || proc_argv_add(&a, "scripts/fig2_13.py") ||
           proc_argv_add(&a, "--selftest") || proc_run(&a, log, err, sizeof err);
  proc_argv_free(&a);
  FILE *f = fopen(log, "r");
  char line[512];
  while (f && fgets(line, sizeof line, f)) fputs(line, stdout);
  if (f) fclose(f);
  ck_assert_msg(rc == 0, "scripts/fig2_13.py --selftest failed (%s; %s)", err, log);
}
END_TEST

/* spawn the plain (or sanitized) binary on case cs into dir; its pid */
/* Case `name` (tests/<name>.case) with checkpoints every `ckpt` s of wall,
 * SIGTERM once a checkpoint's series `col` reaches `at` (NAN: half-way in
 * time between t_d and the end of the uninterrupted run), then --resume:
 * the kept series and the resumed run against the uninterrupted one (the
 * prefetched run of the same case).  *moving: the kept run was on a moving
 * stretch (run.h5 /comove on). */
static void interrupt_case(const char *name, const char *ckpt, const char *col, double at, int regrid_k,
                           int *moving) {
  case_t *c0;
  run_paths p0, p1;
  json_t *s0 = run_case(name, &c0, &p0);
  char cs[1200], dir[1200], log[1300], h5[1300], sp[1300], err[1024], worst[256], src[256], series[64];
  snprintf(cs, sizeof cs, "%s/%s_int.case", out_dir(), name);
  snprintf(dir, sizeof dir, "%s/%s_int", out_dir(), name);
  snprintf(log, sizeof log, "%s.log", dir);
  snprintf(h5, sizeof h5, "%s/run.h5", dir);
  snprintf(sp, sizeof sp, "%s/summary.json", dir);
  snprintf(src, sizeof src, "tests/%s.case", name);
  snprintf(series, sizeof series, "series/%s", col);
  size_t n;
  char *text = util_read_file(src, &n);
  ck_assert(text);
  size_t m = strlen(text) + 64;
  char *t2 = malloc(m);
  ck_assert(t2);
  snprintf(t2, m, "%s\ncheckpoint_s = %s\n", text, ckpt); /* the file ends in [output] */
  ck_assert(util_write_file(cs, t2, strlen(t2)) == 0);
  free(text), free(t2);
  util_mkdirs(dir);
  unlink(h5), unlink(sp), unlink(log);
  run_data d0, di, d1;
  read_run_h5(&p0, &d0);
  /* by default half-way between t_d and the end, after regrids of the fine
   * windows: the checkpoint has them and the integrator's history to keep */
  double t_sig = isnan(at) ? 0.5 * (jget(s0, "t_d_s") + d0.t[d0.ns - 1]) : at;
  char kbuf[32];
  snprintf(kbuf, sizeof kbuf, "%d", regrid_k);
  if (regrid_k > 0) setenv("WETAD_STOP_AT_REGRID", kbuf, 1); /* the run signals itself (film/driver.c) */
  pid_t pid = spawn_run(cs, dir, log, 0);
  unsetenv("WETAD_STOP_AT_REGRID");
  for (int k = 0; regrid_k <= 0 && k < 30000 && !(last_value(h5, series) >= t_sig); k++) usleep(5000);
  ck_assert(regrid_k > 0 || kill(pid, SIGTERM) == 0);
  int st;
  ck_assert(waitpid(pid, &st, 0) == pid);
  int ec = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  char status[64] = "";
  double on = 0;
  hid_t f = H5Fopen(h5, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f >= 0) {
    h5in_attr_string(f, "status", status, sizeof status);
    if (H5Lexists(f, "comove", H5P_DEFAULT) > 0) {
      hid_t g = H5Gopen2(f, "comove", H5P_DEFAULT);
      h5in_attr_double(g, "on", &on);
      H5Gclose(g);
    }
    H5Fclose(f);
  }
  *moving = on > 0;
  int had_summary = access(sp, R_OK) == 0;
  p1 = p0;
  snprintf(p1.dir, sizeof p1.dir, "%s", dir);
  read_run_h5(&p1, &di); /* what the interrupted run kept */
  double dev = 0;
  for (size_t i = 0; i < di.ns && i < d0.ns; i++)
    dev = fmax(dev, fmax(fabs(di.t[i] / d0.t[i] - 1), fabs(di.h0[i] / d0.h0[i] - 1)));
  if (di.ns > d0.ns) dev = INFINITY;
  /* a plain rerun does not overwrite the unfinished run: exit 2, run.h5 untouched */
  struct stat h0, h1;
  ck_assert(stat(h5, &h0) == 0);
  pid = spawn_run(cs, dir, log, 0);
  ck_assert(waitpid(pid, &st, 0) == pid);
  int ec_plain = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  ck_assert(stat(h5, &h1) == 0);
  ck_assert_msg(ec_plain == 2 && h1.st_size == h0.st_size && h1.st_mtime == h0.st_mtime,
                "%s: a plain rerun over the interrupted run exited %d and %s run.h5 (see %s)", name, ec_plain,
                h1.st_mtime == h0.st_mtime ? "kept" : "rewrote", log);
  pid = spawn_run(cs, dir, log, 1);
  ck_assert(waitpid(pid, &st, 0) == pid);
  int ec2 = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  json_error_t je;
  json_t *s1 = json_load_file(sp, 0, &je);
  snprintf(err, sizeof err, "%s", s1 ? "" : je.text);
  ck_assert_msg(ec == 75 && !strcmp(status, "interrupted") && !had_summary, "%s: the interrupted run did not "
                "keep a resumable run.h5 (exit %d, status '%s'; see %s)", name, ec, status, log);
  ck_assert_msg(ec2 == 0 && s1, "%s: --resume failed (exit %d, %s; see %s)", name, ec2, err, log);
  read_run_h5(&p1, &d1);
  double sdev = d1.ns == d0.ns ? 0 : INFINITY; /* the whole series of the resumed run */
  for (size_t i = 0; i < d1.ns && i < d0.ns; i++)
    sdev = fmax(sdev, fmax(fabs(d1.t[i] / d0.t[i] - 1), fabs(d1.h0[i] / d0.h0[i] - 1)));
  double sm = summary_diff(s0, s1, worst, sizeof worst);
  char when[128];
  if (regrid_k > 0)
    snprintf(when, sizeof when, "at the %d-th state where a regrid was due", regrid_k);
  else
    snprintf(when, sizeof when, "once %s >= %.4g", col, t_sig);
  printf("interrupt: %s, SIGTERM %s (a checkpoint at t = %.4g s; t_d %.4g s, end %.4g s; %s), "
         "checkpoints every %s: exit %d, run.h5 status '%s', summary %s, its %zu steps equal the uninterrupted "
         "run's to %.1e (tolerance 1e-12); --resume exit %d: %zu steps against %zu, series equal to %.1e, every "
         "summary number to %.1e (worst %s) (tolerance 1e-12 each: the same computation, the integrator's "
         "history kept)\n", name, when, di.t[di.ns - 1], jget(s0, "t_d_s"), d0.t[d0.ns - 1],
         *moving ? "on moving nodes" : "fixed nodes", ckpt, ec, status, had_summary ? "written (wrong)" : "none",
         di.ns, dev, ec2, d1.ns, d0.ns, sdev, sm, worst);
  ck_assert_msg(di.ns > 1 && dev <= 1e-12, "the checkpoint is not the run so far (%zu steps, %.3e)", di.ns, dev);
  ck_assert_msg(di.t[di.ns - 1] > jget(s0, "t_d_s"), "the signal came before t_d (%g s)", di.t[di.ns - 1]);
  ck_assert_msg(sdev <= 1e-12, "the resumed run's series is not the uninterrupted one's (%.3e)", sdev);
  ck_assert_msg(sm <= 1e-12, "the resumed run's summary differs (%s)", worst);
  free_run(&d0), free_run(&di), free_run(&d1);
  json_decref(s0), json_decref(s1);
  case_free(c0);
}

START_TEST(interrupt) {
  int moving;
  interrupt_case("dewet_tcs43", "0.3 s", "t", NAN, 0, &moving); /* fixed nodes */
  /* exactly where a regrid of the fine windows is due (the 15th, t ~ 5.6 s):
   * the checkpoint keeps that and the resume regrids first (without it the
   * resumed run took 1910 steps instead of 1924) */
  interrupt_case("dewet_tcs43", "0.3 s", "t", NAN, 15, &moving);
  /* co-moving nodes: the line moves with its nodes beyond 5 cl_window = 10 um */
  interrupt_case("dewet_l1", "0.02 s", "r_cl", 11.5e-6, 0, &moving);
  ck_assert_msg(moving, "dewet_l1 was not stopped on a moving stretch");
}
END_TEST

START_TEST(onset) {
  case_t *c;
  run_paths p;
  json_t *s = run_case("dewet_tcs", &c, &p);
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
         "(tolerance 5 nm)\n", first * 1e6, w_d * 1e6, worst * 1e9);
  ck_assert_msg(!isnan(first) && first <= w_d, "dry spot started at %g m, not at the defect", first);
  ck_assert_msg(worst <= 5e-9, "r_cl decreased by %.3g nm", worst * 1e9);
  double rcs = jget(s, "r_cs_m");
  printf("onset: r_cs = %.4g um, last r_cl = %.4g um\n", rcs * 1e6, last * 1e6);
  ck_assert_msg(last >= 0.999 * rcs, "the dry spot stopped at %.4g um < r_cs = %.4g um", last * 1e6,
                rcs * 1e6);
  free_run(&d);
  json_decref(s);
  case_free(c);
}
END_TEST

/* ---- scaling: the reduced fig2_11 sweep ---- */
static const char *scale_names[] = {"base", "Y_0p7", "Y_2p73", "S_1p25", "S_5"};
#define NSCALE (sizeof scale_names / sizeof scale_names[0])

static void scale_paths(const char *name, char *cs, size_t lc, char *dir, size_t ld) {
  snprintf(cs, lc, "%s/sweeps/fig2_11/cases/%s.case", out_dir(), name);
  snprintf(dir, ld, "%s/sweeps/fig2_11/%s", out_dir(), name);
}

/* the case file from scripts/sweep.py, as `make fig2_11` writes it; 0 ok */
static int scale_case(const char *name) {
  char sw[1100], log[1100], err[1024];
  snprintf(sw, sizeof sw, "%s/sweeps", out_dir());
  snprintf(log, sizeof log, "%s/sweeps/case_%s.log", out_dir(), name);
  if (util_mkdirs(sw)) return -1;
  setenv("SWEEP_OUT", sw, 1);
  proc_argv a = {0};
  int rc = proc_argv_add(&a, "/usr/bin/python3") || proc_argv_add(&a, "scripts/sweep.py") ||
           proc_argv_add(&a, "case") || proc_argv_add(&a, "fig2_11") || proc_argv_add(&a, name) ||
           proc_run(&a, log, err, sizeof err);
  proc_argv_free(&a);
  return rc;
}

static json_t *scale_run(const char *name) {
  char cs[1200], dir[1200], sp[1300], err[4096];
  scale_paths(name, cs, sizeof cs, dir, sizeof dir);
  snprintf(sp, sizeof sp, "%s/summary.json", dir);
  if (access(sp, R_OK) != 0) { /* not prefetched: run it here */
    ck_assert_msg(scale_case(name) == 0, "scripts/sweep.py case fig2_11 %s failed", name);
    case_t *c = case_load(cs, err, sizeof err);
    ck_assert_msg(c, "%s", err);
    run_paths p;
    run_paths_init(&p, c, dir);
    util_path(p.cache, sizeof p.cache, "%s/cache", out_dir());
    ck_assert_msg(model_dewetting_run(c, &p, 0, err, sizeof err) == 0, "%s: %s", name, err);
    case_free(c);
  }
  json_error_t je;
  json_t *s = json_load_file(sp, 0, &je);
  ck_assert_msg(s, "%s: %s", sp, je.text);
  return s;
}

/* y = a + b x: slope b and R^2 */
static double fit_line(const double *x, const double *y, size_t n, double *r2) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (size_t i = 0; i < n; i++) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i], syy += y[i] * y[i];
  double b = (n * sxy - sx * sy) / (n * sxx - sx * sx), a = (sy - b * sx) / n, se = 0;
  for (size_t i = 0; i < n; i++) se += (y[i] - a - b * x[i]) * (y[i] - a - b * x[i]);
  if (r2) *r2 = 1 - se / (syy - sy * sy / n);
  return b;
}

START_TEST(scaling) {
  json_t *s[NSCALE];
  for (size_t k = 0; k < NSCALE; k++) s[k] = scale_run(scale_names[k]);
  /* Y series: Y_0p7, base, Y_2p73 at S = 2.5 mN/m; S series: S_1p25, base, S_5 at Y = 1.365 MPa */
  const double Y[3] = {0.7e6, 1.365e6, 2.73e6}, S[3] = {1.25e-3, 2.5e-3, 5e-3};
  const size_t iy[3] = {1, 0, 2}, is[3] = {3, 0, 4};
  double lx[3], ly[3], lsx[3], lsy[3];
  for (int k = 0; k < 3; k++) {
    double vy = jget(s[iy[k]], "v_cl_r0_m_per_s"), vs = jget(s[is[k]], "v_cl_r0_m_per_s");
    ck_assert_msg(vy > 0 && vs > 0, "no v_cl at r0 (the contact line did not pass 25 um)");
    lx[k] = log(Y[k]), ly[k] = log(vy), lsx[k] = log(S[k]), lsy[k] = log(vs);
  }
  double eY = fit_line(lx, ly, 3, NULL), eS = fit_line(lsx, lsy, 3, NULL);
  /* <h>_crit against x = (w_d |S| / Y)^(1/2), w_d = 5 um (the defect's half-width) */
  const double Yk[NSCALE] = {1.365e6, 0.7e6, 2.73e6, 1.365e6, 1.365e6};
  const double Sk[NSCALE] = {2.5e-3, 2.5e-3, 2.5e-3, 1.25e-3, 5e-3};
  double x[NSCALE], h[NSCALE], r2;
  for (size_t k = 0; k < NSCALE; k++) {
    x[k] = sqrt(5e-6 * Sk[k] / Yk[k]);
    h[k] = jget(s[k], "h_crit_avg_m");
    ck_assert_msg(h[k] > 0, "%s: no <h>_crit", scale_names[k]);
  }
  double E = fit_line(x, h, NSCALE, &r2);
  printf("scaling: v_cl(r0) ~ Y^%.4f (want -0.5 +- 0.1, thesis -0.505), ~ |S|^%.4f (want 1.5 +- 0.1, "
         "thesis 1.508); <h>_crit = %.3f x + c, R^2 = %.5f (want >= 0.98; thesis slope 18.9)\n", eY, eS,
         E, r2);
  ck_assert_msg(fabs(eY + 0.5) <= 0.1, "Y exponent %.4f", eY);
  ck_assert_msg(fabs(eS - 1.5) <= 0.1, "|S| exponent %.4f", eS);
  ck_assert_msg(r2 >= 0.98, "<h>_crit not linear in (w_d S / Y)^1/2: R^2 = %.5f", r2);
  for (size_t k = 0; k < NSCALE; k++) json_decref(s[k]);
}
END_TEST

START_TEST(chain) {
  /* nodes every 0.1 um; h* = 5 nm, dry = 5 nm, wet = 100 nm */
  enum { N = 401 };
  double r[N], h[N], hs = 5e-9;
  for (size_t i = 0; i < N; i++) r[i] = 0.1e-6 * (double)i;
  /* dry 0-10 um, wet 10-12 um, dry 12-15 um, wet beyond 15 um */
  for (size_t i = 0; i < N; i++) h[i] = (i < 100 || (i >= 120 && i < 150)) ? hs : 100e-9;
  int isl = -1;
  /* the line from the axis alone: the crossing between 9.9 and 10.0 um */
  double want = 9.9e-6 + (1.5 * hs - hs) / (100e-9 - hs) * 0.1e-6;
  double l0 = dewet_contact_line(h, r, N, hs, 5e-6, 0, &isl);
  printf("chain: flat rule %.6f um (want %.6f), islands %d\n", l0 * 1e6, want * 1e6, isl);
  ck_assert_msg(fabs(l0 - want) < 1e-12 && isl == 0, "flat rule: %g m, %d islands", l0, isl);
  /* join = 3 um: the dry spot 2 um ahead joins, one island left behind */
  double want2 = 14.9e-6 + (1.5 * hs - hs) / (100e-9 - hs) * 0.1e-6;
  double l1 = dewet_contact_line(h, r, N, hs, 5e-6, 3e-6, &isl);
  printf("chain: join 3 um %.6f um (want %.6f), islands %d (want 1)\n", l1 * 1e6, want2 * 1e6, isl);
  ck_assert_msg(fabs(l1 - want2) < 1e-12 && isl == 1, "join: %g m, %d islands", l1, isl);
  /* join = 1 um: the spot 2 um ahead stays separate */
  double l2 = dewet_contact_line(h, r, N, hs, 5e-6, 1e-6, &isl);
  ck_assert_msg(fabs(l2 - want) < 1e-12 && isl == 0, "short join: %g m, %d islands", l2, isl);
  /* nothing dry in the defect zone: no line, whatever is dry farther out */
  for (size_t i = 0; i < 60; i++) h[i] = 100e-9;
  ck_assert(isnan(dewet_contact_line(h, r, N, hs, 5e-6, 3e-6, &isl)));
}
END_TEST

/* the spacings of g[0..n) whose both nodes lie in [lo, hi] all equal s (relative 1e-12) */
static int spacing_is(const double *g, size_t n, double lo, double hi, double s, size_t *count) {
  size_t k = 0;
  for (size_t i = 0; i + 1 < n; i++)
    if (g[i] >= lo && g[i + 1] <= hi) {
      k++;
      if (fabs(g[i + 1] - g[i] - s) > 1e-12 * s) {
        printf("patgrid: spacing %.6g um at %.6g um, want %.6g um\n", (g[i + 1] - g[i]) * 1e6, g[i] * 1e6, s * 1e6);
        return 0;
      }
    }
  *count = k;
  return k > 0;
}

START_TEST(patgrid) {
  enum { N = 35001 };
  double *r = malloc(N * sizeof *r), *h = malloc(N * sizeof *h), line = 40e-6, hs = 5e-9, dp = 0.15e-6;
  ck_assert(r && h);
  for (size_t i = 0; i < N; i++) r[i] = 0.01e-6 * (double)i, h[i] = r[i] < line ? hs : 100e-9;
  dewet_grid_opts o = {.R_out = 350e-6, .dr = 2e-6, .dr_cl = 0.05e-6, .growth = 1.15, .W = 3e-6,
                       .hstar = hs, .thin = 10, .rA = 50e-9, .rlam = 6e-6, .rs = 30e-6, .rper = 4,
                       .dr_pat = dp};
  double *g1 = NULL, *g0 = NULL, *ge = NULL;
  size_t n1 = dewet_grid(&o, h, r, N, &g1);
  o.dr_pat = 0;
  size_t n0 = dewet_grid(&o, h, r, N, &g0);
  o.dr_pat = o.dr_cl;
  size_t ne = dewet_grid(&o, h, r, N, &ge);
  ck_assert(n1 && n0 && ne);
  /* the line: crossing of 1.5 h* between the nodes round 40 um */
  double a = line - 0.01e-6 + 0.5 * hs / (100e-9 - hs) * 0.01e-6, m = (dp - o.dr_cl) / (o.growth - 1);
  double plo = o.rs - o.W, phi = o.rs + o.rper * o.rlam + o.W;
  size_t kc, kl, kr, kp0, kp1 = 0;
  ck_assert_msg(spacing_is(g1, n1, a - o.W, a + o.W, o.dr_cl, &kc), "contact-line window not at dr_cl");
  ck_assert_msg(spacing_is(g1, n1, plo + dp, a - o.W - m - dp, dp, &kl), "pattern (inner) not at dr");
  ck_assert_msg(spacing_is(g1, n1, a + o.W + m + dp, phi - dp, dp, &kr), "pattern (outer) not at dr");
  for (size_t i = 0; i < n1; i++)
    if ((g1[i] > plo + dp && g1[i] < a - o.W - m - dp) || (g1[i] > a + o.W + m + dp && g1[i] < phi - dp))
      ck_assert_msg(fabs(g1[i] / dp - round(g1[i] / dp)) < 1e-9, "node %.9g um off the dr lattice", g1[i] * 1e6);
  double worst = 1;
  for (size_t i = 1; i + 1 < n1; i++) {
    double q = (g1[i + 1] - g1[i]) / (g1[i] - g1[i - 1]);
    worst = fmax(worst, fmax(q, 1 / q));
  }
  ck_assert_msg(spacing_is(g0, n0, plo, phi, o.dr_cl, &kp0), "dr = 0: the pattern not at dr_cl all along");
  for (size_t i = 0; i < n1; i++) kp1 += g1[i] >= plo && g1[i] <= phi;
  printf("patgrid: %zu nodes (dr = 0: %zu); pattern %zu nodes (dr = 0: %zu); window %zu, pattern at dr %zu + %zu "
         "spacings; worst neighbour ratio %.3f\n", n1, n0, kp1, kp0 + 1, kc, kl, kr, worst);
  ck_assert_msg(worst <= 2, "neighbouring spacings differ by %.3f", worst);
  ck_assert_msg(2 * kp1 <= kp0 + 1, "the pattern holds %zu nodes, not half of %zu", kp1, kp0 + 1);
  ck_assert_msg(ne == n0, "dr = dr_cl: %zu nodes, dr = 0: %zu", ne, n0);
  for (size_t i = 0; i < ne; i++) ck_assert(ge[i] == g0[i]);
  free(g0), free(g1), free(ge), free(r), free(h);
}
END_TEST

START_TEST(grid) {
  case_t *c1, *c2;
  run_paths p1, p2;
  json_t *s1 = run_case("dewet_tcs", &c1, &p1), *s2 = run_case("dewet_tcs_fine", &c2, &p2);
  double T1 = jget(s1, "t_cs_s") - jget(s1, "t_d_s"), T2 = jget(s2, "t_cs_s") - jget(s2, "t_d_s");
  printf("grid: t_cs - t_d = %.5g s (dr_cl 0.1 um), %.5g s (0.05 um): %+.2f%% (tolerance 3%%)\n",
         T1, T2, 100 * (T2 / T1 - 1));
  ck_assert_msg(isfinite(T1) && isfinite(T2) && T1 > 0, "the contact line did not reach r_cs");
  ck_assert_msg(fabs(T2 / T1 - 1) <= 0.03, "t_cs - t_d changed by %.3g%%", 100 * (T2 / T1 - 1));
  json_decref(s1), json_decref(s2);
  case_free(c1), case_free(c2);
}
END_TEST

START_TEST(grid43) {
  case_t *c1, *c2;
  run_paths p1, p2;
  json_t *s1 = run_case("dewet_tcs43", &c1, &p1), *s2 = run_case("dewet_tcs43_fine", &c2, &p2);
  run_data d1, d2;
  read_run_h5(&p1, &d1);
  read_run_h5(&p2, &d2);
  double r_stop = case_num(c1, "output", "r_stop");
  double T1 = num_first_crossing(d1.t, d1.rcl, d1.ns, 1, r_stop) - jget(s1, "t_d_s");
  double T2 = num_first_crossing(d2.t, d2.rcl, d2.ns, 1, r_stop) - jget(s2, "t_d_s");
  double v1 = jget(s1, "v_cl_r0_m_per_s"), v2 = jget(s2, "v_cl_r0_m_per_s");
  printf("grid43: (4, 3), t(r_cl = %.3g um) - t_d = %.5g s (dr_cl 0.025 um), %.5g s (0.0125 um): %+.2f%%; "
         "v_cl(r0) %.5g / %.5g um/s: %+.2f%% (tolerance 3%% each)\n", r_stop * 1e6, T1, T2,
         100 * (T2 / T1 - 1), v1 * 1e6, v2 * 1e6, 100 * (v2 / v1 - 1));
  ck_assert_msg(isfinite(T1) && isfinite(T2) && T1 > 0, "the contact line did not reach r_stop");
  ck_assert_msg(fabs(T2 / T1 - 1) <= 0.03, "t(r_stop) - t_d changed by %.3g%%", 100 * (T2 / T1 - 1));
  ck_assert_msg(isfinite(v1) && isfinite(v2) && fabs(v2 / v1 - 1) <= 0.03, "v_cl(r0) changed by %.3g%%",
                100 * (v2 / v1 - 1));
  free_run(&d1), free_run(&d2);
  json_decref(s1), json_decref(s2);
  case_free(c1), case_free(c2);
}
END_TEST

/* The contact line's default resolution follows its cohesive zone l =
 * (pi/8) E* |S| / Pi_max^2 (README, "Resolution"): dewet_l1 (l = 80 nm) and
 * dewet_l4 (4 x |S|: l = 20 nm), on co-moving nodes, get spacings l/2 that
 * differ by 4x (to 2e-9: l is a closed form, summary.json keeps 10
 * digits) and both are converged:
 * halving the spacing changes the time from t_d to r_cl = 15 um by less
 * than 1%. */
START_TEST(resolution) {
  const char *nm[4] = {"dewet_l1", "dewet_l1_half", "dewet_l4", "dewet_l4_half"};
  case_t *c[4];
  run_paths p[4];
  json_t *s[4];
  double T[4], dr[4], l[4];
  for (int k = 0; k < 4; k++) {
    s[k] = run_case(nm[k], &c[k], &p[k]);
    run_data d;
    read_run_h5(&p[k], &d);
    T[k] = num_first_crossing(d.t, d.rcl, d.ns, 1, 15e-6) - jget(s[k], "t_d_s");
    dr[k] = jget(s[k], "dr_cl_m"), l[k] = jget(s[k], "cohesive_zone_m");
    free_run(&d);
  }
  double ratio = dr[0] / dr[2];
  printf("resolution: l = %.4g / %.4g nm, dr_cl = %.4g / %.4g nm (ratio %.12g, tolerance 2e-9); t(15 um) - t_d "
         "= %.5g s at l/2, %.5g s at l/4 (%+.3f%%); with 4 x |S| %.5g / %.5g s (%+.3f%%) (tolerance 1%%)\n",
         l[0] * 1e9, l[2] * 1e9, dr[0] * 1e9, dr[2] * 1e9, ratio, T[0], T[1], 100 * (T[1] / T[0] - 1), T[2], T[3],
         100 * (T[3] / T[2] - 1));
  ck_assert_msg(fabs(l[0] / l[2] / 4 - 1) <= 2e-9 && fabs(ratio / 4 - 1) <= 2e-9, "spacings %g, %g: not 4x", dr[0],
                dr[2]);
  ck_assert_msg(fabs(dr[0] / l[0] / 0.5 - 1) <= 2e-9 && fabs(dr[1] / l[1] / 0.25 - 1) <= 2e-9, "dr_cl is not l/2, l/4");
  for (int k = 0; k < 4; k += 2) {
    ck_assert_msg(isfinite(T[k]) && isfinite(T[k + 1]) && T[k] > 0, "%s: the line did not reach 15 um", nm[k]);
    ck_assert_msg(fabs(T[k + 1] / T[k] - 1) < 0.01, "%s: halving dr_cl changed t(15 um) - t_d by %.3g%%", nm[k],
                  100 * (T[k + 1] / T[k] - 1));
  }
  for (int k = 0; k < 4; k++) json_decref(s[k]), case_free(c[k]);
}
END_TEST

/* The co-moving grid (1 um windows: test time): the nodes follow the line (comoving steps in every
 * run), halving the spacing at the line changes t_cs - t_d by less than 1%
 * (dewet_cm, dewet_cm_half); over a backward-Euler run on moving nodes
 * the film's volume changes by the outflow the residual carries to 1e-10
 * of itself within every stretch (dewet_cm_bal). */
START_TEST(comoving) {
  case_t *c1, *c2, *c3;
  run_paths p1, p2, p3;
  json_t *s1 = run_case("dewet_cm", &c1, &p1), *s2 = run_case("dewet_cm_half", &c2, &p2);
  json_t *s3 = run_case("dewet_cm_bal", &c3, &p3);
  double T1 = jget(s1, "t_cs_s") - jget(s1, "t_d_s"), T2 = jget(s2, "t_cs_s") - jget(s2, "t_d_s");
  double bal = jget(s3, "volume_balance_max");
  double m1 = jget(s1, "comoving_steps"), m2 = jget(s2, "comoving_steps"), m3 = jget(s3, "comoving_steps");
  printf("comoving: t_cs - t_d = %.5g s at l/2 (%g steps, %g on moving nodes), %.5g s at l/4 (%g, %g): %+.3f%% "
         "(tolerance 1%%); volume balance on moving nodes %.2e (tolerance 1e-10, %g moving steps)\n", T1,
         jget(s1, "steps"), m1, T2, jget(s2, "steps"), m2, 100 * (T2 / T1 - 1), bal, m3);
  ck_assert_msg(m1 > 0 && m2 > 0 && m3 > 0, "the nodes did not move");
  ck_assert_msg(isfinite(T1) && isfinite(T2) && T1 > 0, "the contact line did not reach r_cs");
  ck_assert_msg(fabs(T2 / T1 - 1) < 0.01, "halving dr_cl changed t_cs - t_d by %.3g%%", 100 * (T2 / T1 - 1));
  ck_assert_msg(isfinite(bal) && bal <= 1e-10, "volume imbalance %.3e", bal);
  json_decref(s1), json_decref(s2), json_decref(s3);
  case_free(c1), case_free(c2), case_free(c3);
}
END_TEST

/* the prefetched runs that test `only` reads (WETAD_TEST_ONLY) */
static int prefetch_wanted(const char *only, const char *name) {
  static const char *const want[][5] = {
      {"squeeze", "dewet_noS"},
      {"grid43", "dewet_tcs43", "dewet_tcs43_fine"},
      {"comoving", "dewet_cm", "dewet_cm_bal", "dewet_cm_half"},
      {"resolution", "dewet_l1", "dewet_l1_half", "dewet_l4", "dewet_l4_half"},
      {"interrupt", "dewet_tcs43", "dewet_l1"},
      {"d3_viscosity", "dewet_tcs", "d3_eta", "d3_2eta"},
      {"d3_band", "d3_band"},
      {"d3_off", "d3_off"},
      {"d3_edge", "d3_edge", "d3_edge_2eta"},
      {"d3_cm", "d3_cm", "d3_band"},
      {"edge_fits", NULL},
      {"scaling", NULL}};
  for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
    if (!strcmp(only, want[i][0])) {
      for (int k = 1; k < 5 && want[i][k]; k++)
        if (!strcmp(name, want[i][k])) return 1;
      return 0;
    }
  /* every other test: the fig2_9-like runs */
  return !strcmp(name, "dewet_tcs") || !strcmp(name, "dewet_tcs_fine") || !strcmp(name, "dewet_tcs_2eta");
}

/* Start the runs the tests read, two at a time, the next one as soon as
 * either finishes (run_case and scale_run then find their summaries): the
 * fixed-lattice dewet_tcs and dewet_noS runs and the co-moving balance run
 * with the sanitized binary (the film solve, regrids, restarts and moving
 * nodes under ASan/UBSan), the same code at other parameters (dewet_tcs's
 * fine-grid and doubled-eta twins, the two (4, 3) runs, the other co-moving
 * and resolution runs, the five scaling runs) with the plain one
 * (WETAD_BIN; the sanitized one without it): under ASan the twins took 520
 * of the suite's ~1000 s.  Without WETAD_BIN_SAN the tests run them in
 * process, one after another. */
static void prefetch(void) {
  const char *san = getenv("WETAD_BIN_SAN"), *plain = getenv("WETAD_BIN"), *only = getenv("WETAD_TEST_ONLY");
  if (!san || !*san || access(san, X_OK) != 0) return;
  if (only && (!strcmp(only, "chain") || !strcmp(only, "patgrid") || !strcmp(only, "motion"))) return; /* no runs */
  if (!plain || !*plain || access(plain, X_OK) != 0) plain = san;
  /* the longest first, so that the two slots end together */
  const char *names[] = {"dewet_tcs", "dewet_cm_bal", "dewet_noS", "d3_cm", "d3_edge_2eta", "d3_edge", "d3_band", "d3_off", "dewet_tcs_fine", "dewet_tcs_2eta",
                         "dewet_cm_half", "d3_2eta", "d3_eta", "dewet_tcs43", "dewet_tcs43_fine", "dewet_cm",
                         "dewet_l1", "dewet_l1_half", "dewet_l4", "dewet_l4_half"};
  const size_t nd = sizeof names / sizeof names[0], nsan = 3, nj = nd + NSCALE;
  char cache[1024];
  snprintf(cache, sizeof cache, "%s/cache", out_dir());
  setenv("WETAD_CACHE", cache, 1);
  int running = 0;
  for (size_t k = 0; k < nj; k++) {
    char cs[1200], dir[1200], sp[1300], log[1300];
    const char *bin = san;
    if (k < nd) {
      if (only && !prefetch_wanted(only, names[k])) continue;
      if (k >= nsan) bin = plain;
      snprintf(cs, sizeof cs, "tests/%s.case", names[k]);
      snprintf(dir, sizeof dir, "%s/%s", out_dir(), names[k]);
      snprintf(log, sizeof log, "%s/%s.log", out_dir(), names[k]);
    } else {
      const char *nm = scale_names[k - nd];
      if (only && strcmp(only, "scaling")) continue;
      scale_paths(nm, cs, sizeof cs, dir, sizeof dir);
      snprintf(log, sizeof log, "%s/sweeps/fig2_11_%s.log", out_dir(), nm);
      if (scale_case(nm)) continue; /* scale_run reports it */
      bin = plain;
    }
    snprintf(sp, sizeof sp, "%s/summary.json", dir);
    if (access(sp, R_OK) == 0) continue;
    if (running == 2) { /* a free slot: whichever run ends first */
      int st;
      if (waitpid(-1, &st, 0) > 0) running--;
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    char *argv[] = {(char *)bin, "run", cs, "-o", dir, NULL};
    printf("prefetch: %s run %s -o %s (log %s)\n", bin, cs, dir, log);
    fflush(stdout);
    pid_t pid;
    if (posix_spawn(&pid, bin, &fa, NULL, argv, environ) == 0) running++;
    posix_spawn_file_actions_destroy(&fa);
  }
  for (int st; running > 0 && waitpid(-1, &st, 0) > 0;) running--;
}

/* The co-moving lines' motion (comove.h), alone: two lines with patterns
 * [20, 30] and [60, 70] um on a uniform grid, a fixed watch [80, 90], the
 * outflow node at 99 um.  The tracker (reach 3 um) keeps the lines' ids as
 * they move (2 and -4 um/s) and gives a new id to a line born far away; after 1 s the
 * patterns have translated rigidly by their lines' speeds (to 1e-12), the
 * ramps between them, to the axis and to the watch interpolate linearly,
 * the watch and the outflow node stay, the nodes keep their order; the
 * squeezed wet ramp between the lines is due for a rebuild once it has
 * lost comove_strain = 0.3 of its spacing, and not before; a pattern whose
 * ramp would be shorter than its half-width does not move. */
START_TEST(motion) {
  size_t n = 1001;
  double g[1001], h[1001], r[1001], w[1001];
  for (size_t i = 0; i < n; i++) g[i] = 1e-7 * (double)i;
  comove_lines L = {0};
  /* dry (h*) up to c1 and beyond c2, wet (10 h*) between, each line a
   * linear ramp 1 um wide (the crossings exact under the interpolation) */
  double hs = 1e-9, hc = 1.5 * hs;
  for (int k = 0; k < 3; k++) {
    double t = 0.5 * k, c1 = 25e-6 + 2e-6 * t, c2 = 65e-6 - 4e-6 * t;
    for (size_t i = 0; i < n; i++) {
      double u = fmin((g[i] - c1) / 1e-6 + 0.5, (c2 - g[i]) / 1e-6 + 0.5);
      h[i] = hs * (1 + 9 * fmin(1, fmax(0, u)));
    }
    comove_lines_update(&L, t, h, g, n, hc, 3e-6);
  }
  ck_assert_int_eq((int)L.n, 2);
  int id0 = L.l[0].id, id1 = L.l[1].id;
  ck_assert_msg(id0 == 0 && id1 == 1, "line ids %d %d (want 0 1)", id0, id1);
  double v0 = comove_line_speed(&L.l[0]), v1 = comove_line_speed(&L.l[1]);
  printf("motion: tracked speeds %.6g, %.6g um/s (want 2, -4 to 1e-9)\n", v0 * 1e6, v1 * 1e6);
  ck_assert(fabs(v0 - 2e-6) < 2e-15 && fabs(v1 + 4e-6) < 4e-15);
  /* the stretch at t = 1 s, lines at 27 and 61 um */
  int ids[2] = {id0, id1};
  double c[2] = {L.l[0].r[0], L.l[1].r[0]}, a[2] = {c[0] - 5e-6, c[1] - 5e-6}, b[2] = {c[0] + 5e-6, c[1] + 5e-6};
  double flo[1] = {80e-6}, fhi[1] = {90e-6};
  dewet_comove m = {0};
  ck_assert(comove_start(&m, g, n, ids, c, a, b, 2, flo, fhi, 1, 99e-6, 1.0) == 0);
  ck_assert_int_eq(m.on, 1);
  ck_assert_int_eq((int)m.np, 2);
  comove_prestep(&m, &L, 1.0, 0.25);
  comove_positions(&m, 1.25, r, w);
  double d0 = comove_delta(&m, 0, 1.25), d1 = comove_delta(&m, 1, 1.25), err = 0;
  int ordered = 1;
  for (size_t i = 0; i < n; i++) {
    double x = g[i], want;
    if (x <= a[0]) want = d0 * x / a[0];
    else if (x <= b[0]) want = d0;
    else if (x <= a[1]) want = d0 + (d1 - d0) * (x - b[0]) / (a[1] - b[0]);
    else if (x <= b[1]) want = d1;
    else if (x <= flo[0]) want = d1 * (flo[0] - x) / (flo[0] - b[1]);
    else want = 0;
    err = fmax(err, fabs(r[i] - x - want));
    if (i && !(r[i] > r[i - 1])) ordered = 0;
  }
  printf("motion: shifts %.4g, %.4g um after 0.25 s (want 0.5, -1: the lines are at their patterns' centres); node "
         "displacements off the piecewise-linear field by %.2e m (tolerance 1e-12), order kept %d\n",
         d0 * 1e6, d1 * 1e6, err, ordered);
  ck_assert(fabs(d0 - 0.5e-6) < 1e-15 && fabs(d1 + 1e-6) < 1e-15);
  ck_assert(err < 1e-12 && ordered);
  ck_assert(r[n - 1] == g[n - 1] && fabs(r[850] - g[850]) == 0);
  /* the wet ramp [b0, a1] = [32, 56] um loses 6 um per s of its 24 um: 0.25 at 2 s, 0.3 at 2.2 s */
  comove_positions(&m, 2.0, r, NULL);
  d0 = comove_delta(&m, 0, 2.0), d1 = comove_delta(&m, 1, 2.0);
  for (size_t i = 0; i < n; i++) h[i] = (r[i] < c[0] + d0 || r[i] > c[1] + d1) ? hs : 10 * hs;
  comove_lines_update(&L, 2.0, h, r, n, hc, 3e-6);
  int due2 = comove_regrid_due(&m, &L, 2.0, h, r, hc, 0.3), due3 = comove_regrid_due(&m, &L, 2.3, h, r, hc, 0.3);
  printf("motion: rebuild due at 2 s %d (want 0), at 2.3 s %d (want 1: the wet ramp lost 0.325 of its spacing)\n",
         due2, due3);
  ck_assert(!due2 && due3);
  /* a step far too long for the lines' speeds (10 s: 20 and 40 um against
   * the 24 um wet ramp between them): each pattern moves at most a tenth of
   * its shorter ramp, so the ramp keeps 0.8 of its length and the nodes
   * their order */
  comove_prestep(&m, &L, 2.0, 10.0);
  comove_positions(&m, 12.0, r, NULL);
  double ramp0 = a[1] - b[0], ramp1 = (a[1] + comove_delta(&m, 1, 12.0)) - (b[0] + comove_delta(&m, 0, 12.0));
  int ord = 1;
  for (size_t i = 1; i < n; i++) ord = ord && r[i] > r[i - 1];
  printf("motion: a 10 s step keeps %.3f of the wet ramp (want >= 0.8 of what it had at 2 s: %.3f), order %d\n",
         ramp1 / ramp0, (ramp0 - 6e-6) / ramp0, ord);
  ck_assert(ord && ramp1 >= 0.8 * (ramp0 - 6e-6) - 1e-12);
  comove_free(&m);
  /* no room: a pattern [1, 9] round a line at 5 um has a 1 um ramp to the axis */
  double c3[1] = {5e-6}, a3[1] = {1e-6}, b3[1] = {9e-6};
  ck_assert(comove_start(&m, g, n, ids, c3, a3, b3, 1, NULL, NULL, 0, 99e-6, 0.0) == 0);
  ck_assert_int_eq(m.on, 0);
  comove_free(&m);
  /* a line born far away gets a new id */
  /* at 2.5 s the lines where their speeds put them (30, 55 um), a new one at 95 um */
  for (size_t i = 0; i < n; i++) h[i] = (g[i] < 30e-6 || (g[i] > 55e-6 && g[i] < 95e-6)) ? hs : 10 * hs;
  comove_lines_update(&L, 2.5, h, g, n, hc, 3e-6);
  ck_assert_int_eq((int)L.n, 3);
  printf("motion: ids after the move %d %d, the new line at 95 um %d (want 0 1 2)\n", L.l[0].id, L.l[1].id, L.l[2].id);
  ck_assert(L.l[0].id == id0 && L.l[1].id == id1 && L.l[2].id == 2);
}
END_TEST

int main(void) {
  const named_test tests[] = {
      {"squeeze", squeeze},
      {"viscosity", viscosity},
      {"d3_viscosity", d3_viscosity},
      {"d3_band", d3_band},
      {"d3_cm", d3_cm},
      {"d3_off", d3_off},
      {"d3_edge", d3_edge},
      {"edge_fits", edge_fits},
      {"interrupt", interrupt},
      {"onset", onset},
      {"grid", grid},
      {"grid43", grid43},
      {"resolution", resolution},
      {"comoving", comoving},
      {"scaling", scaling},
      {"chain", chain}, {"patgrid", patgrid}, {"motion", motion}};
  prefetch();
  return check_main("dewet", 900, tests, sizeof tests / sizeof tests[0]);
}
