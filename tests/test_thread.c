/* test_thread.c -- the thread breakup of thesis 6.1 (model thread): its
 * spectral surface operator (solid/specop.h), its measurements
 * (models/thread/analysis.h) and a whole short run.
 *
 *  spec_symbol  the layer's symbol G(k) (a layer bonded to a rigid base):
 *      at kH = 40 the half-space's 2 / (E* k) to 1e-12, at kH = 1e-4 the
 *      uniaxial-strain compliance H (1 + nu)(1 - 2 nu) / (E (1 - nu)) to
 *      1e-3; the grid's discrete symbol (the Q1 hat's aliases) approaches
 *      the half-space's at second order: Gd / G - 1 = -(k dx)^2 / 12 within
 *      10% of that at 32 and 64 nodes a wavelength along x and along a
 *      diagonal.
 *  spec_apply   on a 24 x 40 grid: a cosine mode of the box is an
 *      eigenvector, G q = Gd q to 1e-12 of max |u|; Gz^-1 (specop_solve)
 *      undoes Gz to 1e-10; the near field of Gz equals Gz's own columns
 *      (unit loads, mirror images folded in) to 1e-12, also on the mirror
 *      planes; the preconditioner's stencil of Gz^-1, fitted to the inverse
 *      symbol, is within a factor 4 of it on every mode of the box (the
 *      truncated kernel is ~ k^2 at long waves, where the inverse is ~ |k|).
 *  spec_hertz   the Hertz pressure p = p0 (1 - r^2 / a^2)^1/2 on the
 *      half-space (a = 2 um centred on the mirror plane of a 20 x 40 um box,
 *      a / 25 spacing): u(0) - u(r) = pi p0 r^2 / (4 a E*) inside the
 *      contact (the paraboloid that Hertz's pressure flattens) within 1% of
 *      its value at r = a.
 *  ana_drops    the droplet analysis on synthetic films: a disc on the axis
 *      is one droplet of aspect 1 (within 2%), an ellipse on the axis of
 *      half-axes 2:1 has aspect 2 (within 3%), an off-axis disc counts twice
 *      (its mirror image), a disc across the periodic end y = Ly is one
 *      round droplet, a strip along the thread spans the period and is no
 *      droplet; the wet width of a straight thread of half-width w is 2w
 *      to 1e-12 (the linear crossing of a linear edge is exact).
 *  ana_rates    the selected wavelength from synthetic mode amplitudes
 *      a_m(t) = a0 exp(sigma_m t), sigma_m a parabola in m with its vertex
 *      between modes 4 and 5 (sigma_m = 5 - 0.8 (m - 4.37)^2 s^-1: ln a_m
 *      is then a parabola in m at every time, with the same vertex): the
 *      wavelength Ly / 4.37 and the rate 5 s^-1 recovered to 1e-9.
 *  thread_run   tests/thread_small.case (the fig6_2 base case in a 1.5 x
 *      10 um box, 2500 nodes) runs until its droplets are round: the thread
 *      breaks, into at least 2 droplets, each footprint's aspect ratio at
 *      most 1.1; the liquid volume is conserved to 1e-10 and the mean load
 *      stays the contact pressure to 1e-9 (load control by the spectral
 *      operator's gauge); the selected wavelength lies between W and Ly (a
 *      mode of the box that is neither the grid's nor the box's largest).
 *  thread_resume the same case run by the wetad command with checkpoints
 *      every 0.05 s of wall, stopped by SIGTERM once its series reaches
 *      t = 0.5 s (before the breakup), then --resume: exit 75, then 0, and
 *      every number of the resumed run's summary equal to the
 *      uninterrupted run's (wall times excepted) to 1e-12 (the integrator's
 *      history, the breakup's record and the counters are kept), and its
 *      wall_s at least the interrupted run's (the wall summed over runs).
 */
#include <check.h>
#include <math.h>
#include <signal.h>
#include <sys/wait.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_main.h"
#include "models/thread/analysis.h"
#include "models/thread/thread.h"
#include "run_case.h"
#include "run_spawn.h"
#include "solid/specop.h"

static const double Y = 1.365e6, NU = 0.49;

static double estar(void) { return Y / (1 - NU * NU); }

START_TEST(spec_symbol) {
  double Es = estar(), H = 1e-3;
  double k = 40 / H, g = specop_symbol(k, Es, NU, H), hs = 2 / (Es * k);
  double k0 = 1e-4 / H, g0 = specop_symbol(k0, Es, NU, H), ua = H * (1 + NU) * (1 - 2 * NU) / (Es * (1 - NU * NU) * (1 - NU));
  printf("spec_symbol: layer at kH = 40: %.2e of 2/(E* k) (tolerance 1e-12); at kH = 1e-4: %.2e of the uniaxial "
         "compliance (tolerance 1e-3)\n", fabs(g / hs - 1), fabs(g0 / ua - 1));
  ck_assert(fabs(g / hs - 1) <= 1e-12);
  ck_assert(fabs(g0 / ua - 1) <= 1e-3);
  char err[512];
  for (int per = 32; per <= 64; per *= 2) {
    size_t nx = (size_t)per + 1, ny = (size_t)per; /* the box holds one wavelength along x (2 Lx) and y */
    double dx = 1e-7;
    surfop *op = surfop_spectral(nx, ny, dx, dx, Es, NU, 0, err, sizeof err);
    ck_assert_msg(op, "%s", err);
    double Lx = (double)(nx - 1) * dx, Ly = (double)ny * dx;
    /* along x: p = 2 (kx = 2 pi / (2 Lx / 2)); along the diagonal: p = 2, q = 1 with Ly = Lx */
    size_t modes[2][2] = {{2, 0}, {2, 1}};
    for (int d = 0; d < 2; d++) {
      double kx = M_PI * (double)modes[d][0] / Lx, ky = 2 * M_PI * (double)modes[d][1] / Ly, kk = hypot(kx, ky);
      double Gd = specop_discrete(op, modes[d][0], modes[d][1]), G = 2 / (Es * kk);
      double expect = -(kx * kx * dx * dx + ky * ky * dx * dx) / 12, got = Gd / G - 1;
      printf("spec_symbol: %d nodes a wavelength %s: Gd / G - 1 = %.4e, -(k dx)^2 / 12 = %.4e (tolerance 10%%)\n",
             (int)lround(2 * M_PI / (kk * dx)), d ? "diagonally" : "along x", got, expect);
      ck_assert(fabs(got / expect - 1) <= 0.1);
    }
    surfop_free(op);
  }
}
END_TEST

START_TEST(spec_apply) {
  size_t nx = 24, ny = 40, n = nx * ny;
  double dx = 1e-7, dy = 1.3e-7, Es = estar();
  char err[512];
  surfop *op = surfop_spectral(nx, ny, dx, dy, Es, NU, 0, err, sizeof err);
  ck_assert_msg(op, "%s", err);
  double *q = malloc(n * sizeof *q), *u = malloc(n * sizeof *u), *w = malloc(n * sizeof *w);
  ck_assert(q && u && w);
  double Lx = (double)(nx - 1) * dx, Ly = (double)ny * dy;
  size_t P = 5, Q = 3;
  for (size_t i = 0; i < nx; i++)
    for (size_t j = 0; j < ny; j++)
      q[i * ny + j] = cos(M_PI * (double)(P * i) * dx / Lx) * cos(2 * M_PI * (double)(Q * j) * dy / Ly + 0.3);
  op->apply(op, q, u);
  double Gd = specop_discrete(op, P, Q), e = 0, um = 0;
  for (size_t k = 0; k < n; k++) e = fmax(e, fabs(u[k] - Gd * q[k])), um = fmax(um, fabs(u[k]));
  printf("spec_apply: cosine mode (%zu, %zu): |G q - Gd q| = %.2e of max |u| (tolerance 1e-12)\n", P, Q, e / um);
  ck_assert(e <= 1e-12 * um);
  /* a random load: solve undoes apply */
  unsigned short xs[3] = {1, 2, 3};
  for (size_t k = 0; k < n; k++) q[k] = erand48(xs) - 0.5;
  op->apply(op, q, u);
  specop_solve(op, u, w);
  double es = 0, qm = 0;
  for (size_t k = 0; k < n; k++) es = fmax(es, fabs(w[k] - q[k])), qm = fmax(qm, fabs(q[k]));
  printf("spec_apply: Gz^-1 Gz q = q to %.2e (tolerance 1e-10)\n", es / qm);
  ck_assert(es <= 1e-10 * qm);
  /* the near fields against the operators' own columns, at nodes on and off the mirror planes */
  size_t nodes[3] = {0 * ny + 3, 1 * ny + 0, 11 * ny + 39};
  double en = 0;
  for (int c = 0; c < 3; c++) {
    size_t l = nodes[c];
    memset(q, 0, n * sizeof *q);
    q[l] = 1;
    op->apply(op, q, u);
    double gmax = 0;
    for (size_t k = 0; k < n; k++) gmax = fmax(gmax, fabs(u[k]));
    for (size_t r = 0; r < n; r++) { /* row r's entry in column l */
      for (size_t p = op->near_ia[r]; p < op->near_ia[r + 1]; p++)
        if (op->near_ja[p] == l) en = fmax(en, fabs(op->near_va[p] - u[r]) / gmax);
    }
  }
  /* the fitted stencil of Gz^-1 (specop.c inverse_stencil) is diagonal on the box's cosine modes too: its
   * symbol against the exact inverse's, 1 / Gd, over every mode */
  double rmin = INFINITY, rmax = 0;
  for (size_t p = 0; p < nx; p++)
    for (size_t qq = 0; qq <= ny / 2; qq++) {
      if (!p && !qq) continue;
      for (size_t i = 0; i < nx; i++)
        for (size_t j = 0; j < ny; j++)
          q[i * ny + j] = cos(M_PI * (double)(p * i) * dx / Lx) * cos(2 * M_PI * (double)(qq * j) * dy / Ly);
      size_t r = 3 * ny + 7; /* a node where the mode is not small */
      double Nq = 0;
      for (size_t k = op->inv_ia[r]; k < op->inv_ia[r + 1]; k++) Nq += op->inv_va[k] * q[op->inv_ja[k]];
      if (fabs(q[r]) < 0.2) continue;
      double ratio = Nq / q[r] * specop_discrete(op, p, qq);
      rmin = fmin(rmin, ratio), rmax = fmax(rmax, ratio);
    }
  printf("spec_apply: near field of Gz against its columns %.2e (tolerance 1e-12); the fitted stencil of Gz^-1 over the exact inverse symbol %.3f .. %.3f on every mode "
         "(tolerance: within a factor 4)\n", en, rmin, rmax);
  ck_assert(en <= 1e-12);
  ck_assert(rmin >= 0.25 && rmax <= 4);
  free(q), free(u), free(w);
  surfop_free(op);
}
END_TEST

START_TEST(spec_hertz) {
  double a = 2e-6, dx = a / 25, Es = estar(), p0 = 1e5;
  size_t nx = (size_t)lround(20e-6 / dx) + 1, ny = (size_t)lround(40e-6 / dx), n = nx * ny;
  char err[512];
  surfop *op = surfop_spectral(nx, ny, dx, dx, Es, NU, 0, err, sizeof err);
  ck_assert_msg(op, "%s", err);
  double *q = calloc(n, sizeof *q), *u = malloc(n * sizeof *u), yc = (double)(ny / 2) * dx;
  ck_assert(q && u);
  for (size_t i = 0; i < nx; i++)
    for (size_t j = 0; j < ny; j++) {
      double r = hypot((double)i * dx, (double)j * dx - yc);
      q[i * ny + j] = r < a ? p0 * sqrt(1 - r * r / (a * a)) : 0;
    }
  op->apply(op, q, u);
  double u0 = u[ny / 2], ref = M_PI * p0 * a / (4 * Es), e = 0;
  for (size_t i = 0; i < nx; i++)
    for (size_t j = 0; j < ny; j++) {
      double r = hypot((double)i * dx, (double)j * dx - yc);
      if (r < a) e = fmax(e, fabs(u0 - u[i * ny + j] - ref * r * r / (a * a)) / ref);
    }
  printf("spec_hertz: Hertz pressure on the half-space (%zu x %zu nodes, a/25): |u(0) - u(r) - pi p0 r^2 / (4 a E*)| "
         "inside the contact %.2e of its value at a (tolerance 1e-2)\n", nx, ny, e);
  ck_assert(e <= 1e-2);
  free(q), free(u);
  surfop_free(op);
}
END_TEST

/* a synthetic film on an nx x ny grid: h = hi inside the shape, lo outside */
typedef struct {
  size_t nx, ny;
  double dx, dy, *a, *xy, *h;
  int *lab;
  size_t *stack;
  double *uy;
  thread_grid g;
} synth;

static void synth_init(synth *s, size_t nx, size_t ny, double dx) {
  size_t n = nx * ny;
  *s = (synth){nx, ny, dx, dx, malloc(n * sizeof(double)), malloc(2 * n * sizeof(double)), malloc(n * sizeof(double)),
               malloc(n * sizeof(int)), malloc(n * sizeof(size_t)), malloc(n * sizeof(double)), {0}};
  ck_assert(s->a && s->xy && s->h && s->lab && s->stack && s->uy);
  for (size_t i = 0; i < nx; i++)
    for (size_t j = 0; j < ny; j++) {
      size_t k = i * ny + j;
      s->a[k] = (i == 0 || i + 1 == nx ? 0.5 : 1) * dx * dx, s->xy[2 * k] = (double)i * dx, s->xy[2 * k + 1] = (double)j * dx;
    }
  s->g = (thread_grid){nx, ny, dx, (double)(nx - 1) * dx, (double)ny * dx, s->a, s->xy};
}

static void synth_free(synth *s) { free(s->a), free(s->xy), free(s->h), free(s->lab), free(s->stack), free(s->uy); }

/* an ellipse of half-axes (ax across, ay along) centred at (x0, y0), periodic in y */
static thread_drops ellipse(synth *s, double x0, double y0, double ax, double ay) {
  double Ly = s->g.Ly;
  for (size_t k = 0; k < s->nx * s->ny; k++) {
    double x = s->xy[2 * k], y = s->xy[2 * k + 1], dy = fmod(y - y0 + 1.5 * Ly, Ly) - 0.5 * Ly;
    double z = (x - x0) * (x - x0) / (ax * ax) + dy * dy / (ay * ay);
    s->h[k] = z < 1 ? 50e-9 : 5e-9;
  }
  return thread_droplets(&s->g, s->h, 7.5e-9, s->lab, s->stack, s->uy);
}

START_TEST(ana_drops) {
  synth s;
  synth_init(&s, 120, 400, 0.05e-6); /* 6 x 20 um */
  thread_drops d1 = ellipse(&s, 0, 10e-6, 2e-6, 2e-6), d2 = ellipse(&s, 0, 10e-6, 1e-6, 2e-6);
  thread_drops d3 = ellipse(&s, 3.5e-6, 10e-6, 1.5e-6, 1.5e-6), d4 = ellipse(&s, 0, 0, 2e-6, 2e-6);
  printf("thread_drops: disc on the axis %d droplet(s), aspect %.4f; 2:1 ellipse %d, aspect %.4f; off-axis disc %d; "
         "disc across y = Ly %d, aspect %.4f\n", d1.ndrop, d1.asp_max, d2.ndrop, d2.asp_max, d3.ndrop, d4.ndrop,
         d4.asp_max);
  ck_assert(d1.ndrop == 1 && !d1.spanning && fabs(d1.asp_max - 1) <= 0.02);
  ck_assert(d2.ndrop == 1 && fabs(d2.asp_max / 2 - 1) <= 0.03);
  ck_assert(d3.ndrop == 2 && fabs(d3.asp_max - 1) <= 0.02);
  ck_assert(d4.ndrop == 1 && !d4.spanning && fabs(d4.asp_max - 1) <= 0.02);
  /* a straight thread of half-width w = 1.23 um, its edge linear between nodes */
  double w = 1.23e-6, *W = malloc(s.ny * sizeof *W);
  ck_assert(W);
  for (size_t k = 0; k < s.nx * s.ny; k++) /* h = 5 nm + 50 nm (w - x) / w for x < w: 7.5 nm at w (1 - 2.5 / 50) */
    s.h[k] = 5e-9 + (s.xy[2 * k] < w ? 50e-9 * (w - s.xy[2 * k]) / w : 0);
  thread_drops d5 = thread_droplets(&s.g, s.h, 7.5e-9, s.lab, s.stack, s.uy);
  thread_width(&s.g, s.h, 7.5e-9, W);
  double we = 0, wx = 2 * w * (1 - 2.5 / 50);
  for (size_t j = 0; j < s.ny; j++) we = fmax(we, fabs(W[j] - wx) / wx);
  printf("thread_drops: a straight thread spans %d, droplets %d; its wet width %.2e of 2 x its crossing (tolerance "
         "1e-12)\n", d5.spanning, d5.ndrop, we);
  ck_assert(d5.spanning && d5.ndrop == 0);
  ck_assert(we <= 1e-12);
  free(W);
  synth_free(&s);
}
END_TEST

START_TEST(ana_rates) {
  size_t ny = 200, ns = 60;
  double Ly = 40e-6, mstar = 4.37, kstar = 2 * M_PI * mstar / Ly, s0 = 5, b = 0.8; /* sigma_m = s0 - b (m - m*)^2 */
  double *t = malloc(ns * sizeof *t), *amp = malloc(ns * sizeof *amp), *Wd = malloc(ns * ny * sizeof *Wd);
  unsigned char *span = malloc(ns);
  const double **W = malloc(ns * sizeof *W);
  ck_assert(t && amp && Wd && span && W);
  for (size_t i = 0; i < ns; i++) {
    t[i] = 0.02 * (double)i, span[i] = 1, W[i] = Wd + i * ny;
    for (size_t j = 0; j < ny; j++) {
      double y = (double)j * Ly / (double)ny, v = 1;
      for (int m = 1; m <= 12; m++) {
        double k = 2 * M_PI * m / Ly, sg = s0 - b * (m - mstar) * (m - mstar);
        v += 1e-3 * exp(sg * t[i]) * cos(k * y + 0.7 * m);
      }
      Wd[i * ny + j] = v;
    }
    int mode;
    thread_width_mode(W[i], ny, &mode, &amp[i]);
  }
  double lam, sigma;
  thread_selected(t, amp, span, W, ns, ny, Ly, &lam, &sigma);
  printf("thread_rates: selected wavelength %.9g um against %.9g um, growth rate %.9g against %.9g s^-1\n",
         lam * 1e6, 2 * M_PI / kstar * 1e6, sigma, s0);
  ck_assert(fabs(lam * kstar / (2 * M_PI) - 1) <= 1e-9);
  ck_assert(fabs(sigma / s0 - 1) <= 1e-9);
  free(t), free(amp), free(Wd), free(span), free(W);
}
END_TEST

START_TEST(thread_run) {
  json_t *s = run_case_with("thread_small", model_thread_run);
  double tb = jnum(s, "breakup_time_s"), nd = jnum(s, "n_droplets"), asp = jnum(s, "aspect_ratio_max_end");
  double dv = jnum(s, "volume_change_rel"), dl = jnum(s, "mean_load_change_rel"), lam = jnum(s, "wavelength_m");
  double W = jnum(s, "thread_width_m"), Ly = jnum(s, "box_Ly_m");
  printf("thread_run: breakup at %.4g s into %g droplets, end aspect %.4f (tolerance 1.1), volume change %.2e "
         "(tolerance 1e-10), mean load change %.2e (tolerance 1e-9), selected wavelength %.3g um (W %.3g, "
         "Ly %.3g um)\n", tb, nd, asp, dv, dl, lam * 1e6, W * 1e6, Ly * 1e6);
  ck_assert(isfinite(tb) && tb > 0 && nd >= 2 && asp <= 1.1);
  ck_assert(fabs(dv) <= 1e-10 && fabs(dl) <= 1e-9);
  ck_assert(lam > W && lam < Ly);
  json_decref(s);
}
END_TEST

/* thread_small stopped by SIGTERM mid-way (its series at t >= 0.5 s, before the breakup at ~0.83 s), then
 * --resume: exit status 75, and every number of the resumed run's summary equal to the uninterrupted one's */
START_TEST(thread_resume) {
  json_t *s0 = run_case_with("thread_small", model_thread_run); /* in process, as thread_run */
  char cs[1200], dir[1200], log[1300], h5[1300], sp[1300], worst[256];
  snprintf(cs, sizeof cs, "%s/thread_small_int.case", out_dir());
  snprintf(dir, sizeof dir, "%s/thread_small_int", out_dir());
  snprintf(log, sizeof log, "%s.log", dir);
  snprintf(h5, sizeof h5, "%s/run.h5", dir);
  snprintf(sp, sizeof sp, "%s/summary.json", dir);
  size_t n;
  char *text = util_read_file("tests/thread_small.case", &n);
  ck_assert(text);
  size_t m = strlen(text) + 64;
  char *t2 = malloc(m);
  ck_assert(t2);
  snprintf(t2, m, "%s\ncheckpoint_s = 0.05 s\n", text); /* the file ends in [output] */
  ck_assert(util_write_file(cs, t2, strlen(t2)) == 0);
  free(text), free(t2);
  util_mkdirs(dir);
  unlink(h5), unlink(sp), unlink(log);
  pid_t pid = spawn_run(cs, dir, log, 0);
  double t_sig = 0.5;
  for (int k = 0; k < 60000 && !(last_value(h5, "series/t") >= t_sig); k++) usleep(5000);
  ck_assert(kill(pid, SIGTERM) == 0);
  int st;
  ck_assert(waitpid(pid, &st, 0) == pid);
  int ec = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  double t_kept = last_value(h5, "series/t"), wall_int = NAN;
  hid_t f = H5Fopen(h5, H5F_ACC_RDONLY, H5P_DEFAULT);
  ck_assert(f >= 0 && h5in_attr_double(f, "wall_s", &wall_int) == 0);
  H5Fclose(f);
  pid = spawn_run(cs, dir, log, 1);
  ck_assert(waitpid(pid, &st, 0) == pid);
  int ec2 = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  json_error_t je;
  json_t *s1 = json_load_file(sp, 0, &je);
  ck_assert_msg(s1, "%s: %s", sp, je.text);
  double d = summary_diff(s0, s1, worst, sizeof worst);
  printf("thread_resume: stopped at t = %.4g s (exit %d, want 75), resumed (exit %d): the summary's numbers differ "
         "by %.2e at most (%s; tolerance 1e-12)\n", t_kept, ec, ec2, d, worst);
  ck_assert(ec == 75 && ec2 == 0);
  ck_assert(t_kept < jnum(s0, "breakup_time_s"));
  ck_assert(d <= 1e-12);
  /* the wall time is summed over the runs (film/recorder.h rec_clock):
   * the resumed summary's is at least the interrupted run's */
  double wall_end = jnum(s1, "wall_s");
  printf("thread_resume: wall %.3g s when stopped, %.3g s over both runs (want >= the first)\n", wall_int, wall_end);
  ck_assert(wall_int > 0 && wall_end >= wall_int);
  json_decref(s0), json_decref(s1);
}
END_TEST

int main(void) {
  named_test t[] = {{"spec_symbol", spec_symbol}, {"spec_apply", spec_apply}, {"spec_hertz", spec_hertz},
                    {"ana_drops", ana_drops}, {"ana_rates", ana_rates}, {"thread_run", thread_run},
                    {"thread_resume", thread_resume}};
  return check_main("thread", 600, t, sizeof t / sizeof t[0]);
}
