/* test_elastic.c -- the axisymmetric elasticity formulation and the
 * hemisphere's elastic surface operator against analytic solutions.
 *
 *  patch_P1, patch_P2  uniaxial tension of a hollow cylinder (tests/getdp/):
 *      u_z = sigma z / Y, u_r = -nu sigma r / Y at every boundary node,
 *      max error / max |u| <= 1e-10 (the solution is linear: exact in FE).
 *  hertz   the operator (tests/good_hertz.case: a = 250 um, R_L = 1.7 mm,
 *      Y = 1.365 MPa, nu = 0.49, P2) applied to p = P0 (1 - r^2/a^2)^1/2,
 *      P0 = 2 a E* / (pi R_L): |u_z(r) - u_z(0) + r^2/2R_L| <= 1% of
 *      a^2/(2 R_L) for r < a, and the load carries 2 pi P0 a^2 / 3 to 0.5%.
 *  superposition   operator x smooth load == one direct getdp solve with
 *      that load, to 1e-8 relative (max norm), at Y = 0.1 MPa from the cache
 *      built at Y = 1.365 MPa (checks the exact 1/Y scaling and the cache);
 *      getdp's integral of the applied load equals the exact one to 1e-10.
 *  substrate   the soft substrate's operator (an elastomer layer on a rigid
 *      support, tests/substrate_thick.case: H_sub = 16 a, Y_sub = 1 MPa) under
 *      the Hertz pressure of a = 250 um: inside the contact the surface sinks
 *      (G_z q > 0, into the layer) with the half-space's shape
 *      u(0) - u(r) = pi P0 r^2 / (4 a E1*), E1* = Y/(1 - nu^2), to 2% of
 *      u(0) - u(a) (the finite layer adds a nearly rigid offset), the load
 *      integral arrives to 1e-10, and the operator times the load equals a
 *      direct getdp solve to 1e-8.
 *  fft_direct   the FFT half-space operator on a uniform grid (solid/fftop.h)
 *      equals the direct sum of Love's cell kernel over the loads and their
 *      mirror images to 1e-12 of max |u| (13 x 9 cells of 1.3 x 0.7 um, all
 *      four mirror combinations): the convolution is linear, not periodic.
 *  fft_hertz   the same operator under the Hertz pressure of a = 250 um on
 *      the quadrant x, y > 0 with both mirror planes: inside the contact
 *      u(r) = pi P0 (2 a^2 - r^2) / (4 a E*) (Johnson, Contact Mechanics
 *      Eq. 3.41a) to 1e-3 of u(0) at dx = a/40 and 4e-4 at a/80 (measured
 *      6.0e-4, 2.3e-4: cell-centre sampling of a load with a square-root
 *      edge, the error falls as dx^1.5; the test asks for at least a factor
 *      2 per halving), and the quadrant with mirrors equals the full grid to
 *      1e-12.
 *  fft_disc    the same operator on the quadrant under a uniform pressure on
 *      the disc r < a (each cell loaded by its area fraction inside): the
 *      centre and the edge deflections equal Boussinesq's 2 p a / E* and
 *      4 p a / (pi E*) (Johnson Eq. 3.42; the centre at the first cell's
 *      radius, the edge interpolated along the first row) within 0.5% at
 *      a/40 and a/80 (measured 4.2e-5 / 1.4e-4 and 1.0e-5 / 4.8e-5), and
 *      the largest deviation from the closed-form profile (elliptic
 *      integrals by the AGM) over the grid falls under refinement (1.4e-3
 *      -> 7.4e-4 of 2 p a / E*: the staircase edge).
 *  axi_quadrature  the axisymmetric half-space compliance (solid/halfspace.h,
 *      P1 hats on a film grid: 2 um spacing, a 2 um window at 40 nm and
 *      15% grading between, as a co-moving film at fig2_9's cohesive zone)
 *      against an independent quadrature of the same integrals: the ring
 *      kernel by the AGM (to round-off), 20-point Gauss-Legendre on every
 *      element, cut geometrically toward a logarithmic singularity (the
 *      collocation radius on or near the element), the last 1e-9 r next to
 *      it by the kernel's leading logarithm.  Of each row's largest entry:
 *      hats more than one element from r_i to 3e-8 (the elliptic
 *      integral's polynomial fit is good to 2e-8 of K; the far field's 2-,
 *      4- and 8-point rules to < 1e-9 of an element's part; measured
 *      7.6e-9), hats on or next to r_i to 2e-6 (measured 8.1e-7: the
 *      singular elements' 20-point rule on (phi B - phi_c B_c) ln|r - s|,
 *      whose remainder is ~(s - c) ln|s - c| at the end c).  And G, G_r
 *      computed on two threads ($WETAD_THREADS = 2, the rows in parallel)
 *      equal one thread's bit for bit.
 */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analytic/analytic.h"
#include "app/registry.h"
#include "base/case.h"
#include "solid/elastic.h"
#include "solid/fftop.h"
#include "solid/halfspace.h"
#include "solid/keys.h"
#include "tools/mesh.h"
#include "base/util.h"
#include "tools/proc.h"

static const char *out_dir(void) {
  const char *o = getenv("WETAD_TEST_OUT");
  return (o && *o) ? o : "build/test-out";
}

static void patch(int order) {
  char dir[1024], msh[1100], log[1100], err[2048], res[1100];
  snprintf(dir, sizeof dir, "%s/patch_P%d", out_dir(), order);
  ck_assert(util_mkdirs(dir) == 0);
  snprintf(msh, sizeof msh, "%s/cyl.msh", dir);
  snprintf(log, sizeof log, "%s/gmsh.log", dir);
  proc_argv a = {0};
  proc_argv_add(&a, "gmsh");
  proc_argv_addf(&a, "%s/tests/getdp/cylinder_axi.geo", util_root());
  proc_argv_add(&a, "-2");
  proc_argv_add(&a, "-format");
  proc_argv_add(&a, "msh22");
  proc_argv_add(&a, "-o");
  proc_argv_add(&a, msh);
  ck_assert_msg(proc_run(&a, log, err, sizeof err) == 0, "%s", err);
  proc_argv_free(&a);

  char *abs = realpath(dir, NULL);
  ck_assert(abs);
  const double Y = 1.365e6, nu = 0.49, sigma = 1e3;
  snprintf(log, sizeof log, "%s/getdp.log", dir);
  proc_argv_add(&a, "getdp");
  proc_argv_addf(&a, "%s/tests/getdp/cylinder_axi.pro", util_root());
  proc_argv_add(&a, "-msh");
  proc_argv_add(&a, msh);
  proc_argv_add(&a, "-name");
  proc_argv_addf(&a, "%s/cyl", abs);
  proc_argv_add(&a, "-solve");
  proc_argv_add(&a, "Elasticity_axi");
  proc_argv_add(&a, "-setnumber");
  proc_argv_add(&a, "FE_Order");
  proc_argv_addf(&a, "%d", order);
  proc_argv_add(&a, "-setnumber");
  proc_argv_add(&a, "Y");
  proc_argv_addf(&a, "%.17g", Y);
  proc_argv_add(&a, "-setnumber");
  proc_argv_add(&a, "nu");
  proc_argv_addf(&a, "%.17g", nu);
  proc_argv_add(&a, "-setnumber");
  proc_argv_add(&a, "sigma");
  proc_argv_addf(&a, "%.17g", sigma);
  proc_argv_add(&a, "-setstring");
  proc_argv_add(&a, "ResDir");
  proc_argv_addf(&a, "%s/", abs);
  ck_assert_msg(proc_run(&a, log, err, sizeof err) == 0, "%s", err);
  proc_argv_free(&a);

  /* boundary nodes (top, bottom, sides) and their coordinates */
  size_t maxtag = 0, total = 0;
  mesh_nodes g[3];
  const char *groups[3] = {"Top", "Bottom", "Sides"};
  for (int k = 0; k < 3; k++) {
    ck_assert_msg(mesh_group_nodes(msh, 1, groups[k], &g[k], err, sizeof err) == 0, "%s", err);
    for (size_t i = 0; i < g[k].n; i++)
      if (g[k].tag[i] > maxtag) maxtag = g[k].tag[i];
    total += g[k].n;
  }
  double *u = calloc(3 * (maxtag + 1), sizeof *u);
  unsigned char *seen = calloc(maxtag + 1, 1);
  snprintf(res, sizeof res, "%s/u_surf.txt", dir);
  FILE *f = fopen(res, "r");
  ck_assert_msg(f && mesh_read_node_table(f, maxtag, u, seen) == 0, "cannot read %s", res);
  fclose(f);
  double emax = 0, umax = 0;
  for (int k = 0; k < 3; k++)
    for (size_t i = 0; i < g[k].n; i++) {
      size_t t = g[k].tag[i];
      ck_assert_msg(seen[t], "node %zu missing from %s", t, res);
      double r = g[k].x[3 * i], z = g[k].x[3 * i + 1];
      double ur = -nu * sigma * r / Y, uz = sigma * z / Y;
      emax = fmax(emax, fmax(fabs(u[3 * t] - ur), fabs(u[3 * t + 1] - uz)));
      umax = fmax(umax, fmax(fabs(ur), fabs(uz)));
    }
  printf("patch P%d: %zu boundary nodes, max error / max |u| = %.3e (tolerance 1e-10)\n", order,
         total, emax / umax);
  ck_assert_msg(emax <= 1e-10 * umax, "patch test P%d: error %.3e of max |u|", order, emax / umax);
  for (int k = 0; k < 3; k++) mesh_nodes_free(&g[k]);
  free(u);
  free(seen);
  free(abs);
}

START_TEST(patch_P1) { patch(1); }
END_TEST
START_TEST(patch_P2) { patch(2); }
END_TEST

static case_t *load(const char *path) {
  char err[2048];
  case_t *c = case_load(path, err, sizeof err);
  ck_assert_msg(c, "%s", err);
  return c;
}

/* the body's values from the case, as a model reads them */
static elastic_setup setup(const case_t *c, const elastic_body *b) {
  elastic_setup s;
  char err[256];
  ck_assert_msg(solid_setup_read(c, b, &s, err, sizeof err) == 0, "%s", err);
  return s;
}

static void get_operator(case_t *c, run_paths *p, elastic_op *op, int *hit) {
  char dir[1024], err[4096];
  elastic_setup s = setup(c, &elastic_lens);
  snprintf(dir, sizeof dir, "%s/%s", out_dir(), c->name);
  run_paths_init(p, c, dir);
  util_path(p->cache, sizeof p->cache, "%s/cache", out_dir());
  ck_assert_msg(elastic_mesh(&s, p, err, sizeof err) == 0, "%s", err);
  ck_assert_msg(elastic_operator(&s, p, op, hit, err, sizeof err) == 0, "%s", err);
  elastic_setup_free(&s);
}

START_TEST(hertz) {
  case_t *c = load("tests/good_hertz.case");
  run_paths p;
  elastic_op op;
  int hit;
  get_operator(c, &p, &op, &hit);
  double R = case_num(c, "geometry", "R_L"), a = case_num(c, "hertz", "a");
  double P0 = hertz_p0(a, R, hertz_estar(case_num(c, "material", "Y"), case_num(c, "material", "nu")));
  double *q = malloc(op.n * sizeof *q), *uz = malloc(op.n * sizeof *uz);
  for (size_t i = 0; i < op.n; i++) q[i] = hertz_pressure(op.r[i], a, P0);
  elastic_op_apply(&op, q, uz, NULL);
  double dev = 0;
  size_t inside = 0;
  for (size_t i = 0; i < op.n; i++)
    if (op.r[i] < a) {
      dev = fmax(dev, fabs(uz[i] - uz[0] + op.r[i] * op.r[i] / (2 * R)));
      inside++;
    }
  double scale = a * a / (2 * R);
  double F = elastic_load_force(&op, q), FH = hertz_force(a, P0);
  printf("hertz: %zu nodes inside a, shape deviation %.4f%% of a^2/2R (tolerance 1%%), force "
         "%.6g N vs %.6g N (%+.4f%%, tolerance 0.5%%), apex u_z = %.4g um\n",
         inside, 100 * dev / scale, F, FH, 100 * (F / FH - 1), 1e6 * uz[0]);
  ck_assert_uint_gt(inside, 100);
  ck_assert_msg(dev <= 0.01 * scale, "shape deviation %.3g%%", 100 * dev / scale);
  ck_assert_msg(fabs(F / FH - 1) <= 0.005, "force off by %.3g%%", 100 * (F / FH - 1));
  /* the surface must move up (into the solid) under a compressive load */
  ck_assert(uz[0] > 0);
  free(q);
  free(uz);
  elastic_op_free(&op);
  case_free(c);
}
END_TEST

START_TEST(superposition) {
  /* build (or reuse) at Y = 1.365 MPa, then the same mesh at Y = 0.1 MPa */
  case_t *c1 = load("tests/good_hertz.case");
  run_paths p1;
  elastic_op op1;
  int hit1;
  get_operator(c1, &p1, &op1, &hit1);
  case_t *c = load("tests/hertz_softY.case");
  run_paths p;
  elastic_op op;
  int hit;
  get_operator(c, &p, &op, &hit);
  ck_assert_msg(hit, "operator for Y = 0.1 MPa was rebuilt instead of scaled from the cache");
  ck_assert_uint_eq(op.n, op1.n);
  size_t n = op.n;
  double *q = malloc(n * sizeof *q), *uz = malloc(n * sizeof *uz), *ur = malloc(n * sizeof *ur);
  double *dz = malloc(n * sizeof *dz), *dr = malloc(n * sizeof *dr);
  for (size_t i = 0; i < n; i++) {
    double r = op.r[i];
    q[i] = 2e4 * exp(-pow(r / 150e-6, 2)) * (1 + 0.5 * sin(r / 40e-6));
  }
  elastic_op_apply(&op, q, uz, ur);
  char err[4096];
  double fz;
  elastic_setup sl = setup(c, &elastic_lens);
  ck_assert_msg(elastic_solve_direct(&sl, &p, &op, op.r, q, op.n, NULL, dz, dr, &fz, err, sizeof err) == 0, "%s", err);
  elastic_setup_free(&sl);
  double emax = 0, umax = 0;
  for (size_t i = 0; i < n; i++) {
    emax = fmax(emax, fmax(fabs(uz[i] - dz[i]), fabs(ur[i] - dr[i])));
    umax = fmax(umax, fmax(fabs(dz[i]), fabs(dr[i])));
  }
  double F = elastic_load_force(&op, q);
  printf("superposition: max |Gq - u_direct| / max |u| = %.3e (tolerance 1e-8); load %.10g N, "
         "getdp %.10g N (rel %.2e, tolerance 1e-10)\n", emax / umax, F, fz, fabs(fz / F - 1));
  ck_assert_msg(emax <= 1e-8 * umax, "superposition error %.3e", emax / umax);
  ck_assert_msg(fabs(fz / F - 1) <= 1e-10, "load integral %.10g vs %.10g", fz, F);
  /* 1/Y scaling: the two operators differ by exactly Y1/Y */
  double Y1 = case_num(c1, "material", "Y"), Y = case_num(c, "material", "Y");
  double smax = 0;
  for (size_t k = 0; k < n * n; k++)
    smax = fmax(smax, fabs(op.Gz[k] * Y - op1.Gz[k] * Y1) / (fabs(op1.Gz[k] * Y1) + 1e-300));
  ck_assert_msg(smax <= 1e-12, "Y scaling not exact: %.3e", smax);
  free(q);
  free(uz);
  free(ur);
  free(dz);
  free(dr);
  elastic_op_free(&op);
  elastic_op_free(&op1);
  case_free(c);
  case_free(c1);
}
END_TEST

START_TEST(substrate) {
  case_t *c = load("tests/substrate_thick.case");
  run_paths p;
  elastic_op op;
  int hit;
  char dir[1024], err[4096];
  snprintf(dir, sizeof dir, "%s/%s", out_dir(), c->name);
  run_paths_init(&p, c, dir);
  util_path(p.cache, sizeof p.cache, "%s/cache", out_dir());
  elastic_setup ss = setup(c, &elastic_substrate);
  ck_assert_msg(elastic_mesh(&ss, &p, err, sizeof err) == 0, "%s", err);
  ck_assert_msg(elastic_operator(&ss, &p, &op, &hit, err, sizeof err) == 0, "%s", err);
  double Y = case_num(c, "substrate", "Y_sub"), nu = case_num(c, "substrate", "nu_sub");
  double a = 250e-6, E1 = Y / (1 - nu * nu), P0 = 1e4;
  size_t n = op.n;
  double *q = malloc(n * sizeof *q), *uz = malloc(n * sizeof *uz), *dz = malloc(n * sizeof *dz);
  for (size_t i = 0; i < n; i++) q[i] = hertz_pressure(op.r[i], a, P0);
  elastic_op_apply(&op, q, uz, NULL);
  double ua = 0, dev = 0;
  for (size_t i = 0; i < n; i++)
    if (op.r[i] <= a) ua = uz[i];
  double span = M_PI * P0 * a / (4 * E1); /* u(0) - u(a) of the half-space */
  size_t inside = 0;
  for (size_t i = 0; i < n; i++)
    if (op.r[i] < a) {
      double want = M_PI * P0 * op.r[i] * op.r[i] / (4 * a * E1);
      dev = fmax(dev, fabs(uz[0] - uz[i] - want));
      inside++;
    }
  double fz;
  ck_assert_msg(elastic_solve_direct(&ss, &p, &op, op.r, q, n, NULL, dz, NULL, &fz, err, sizeof err) == 0, "%s", err);
  elastic_setup_free(&ss);
  double emax = 0, umax = 0;
  for (size_t i = 0; i < n; i++) emax = fmax(emax, fabs(uz[i] - dz[i])), umax = fmax(umax, fabs(dz[i]));
  double F = elastic_load_force(&op, q);
  printf("substrate: %zu nodes inside a, u(0) = %.4g um (half-space %.4g um), shape deviation %.3f%% of "
         "u(0) - u(a) (tolerance 2%%); u(a) = %.4g um; |Gq - u_direct| / |u| = %.2e (tolerance 1e-8); "
         "load %.8g N, getdp %.8g N\n", inside, uz[0] * 1e6, 2 * span * 1e6, 100 * dev / span, ua * 1e6,
         emax / umax, F, fz);
  ck_assert_uint_gt(inside, 100);
  ck_assert_msg(uz[0] > 0, "the substrate must sink under a compressive load (G_z q > 0)");
  ck_assert_msg(dev <= 0.02 * span, "shape deviation %.3g%%", 100 * dev / span);
  ck_assert_msg(emax <= 1e-8 * umax, "superposition error %.3e", emax / umax);
  ck_assert_msg(fabs(fz / F - 1) <= 1e-10, "load integral %.10g vs %.10g", fz, F);
  free(q), free(uz), free(dz);
  elastic_op_free(&op);
  case_free(c);
}
END_TEST

/* A run does not depend on the operator cache's state: the operator just
 * built (a miss, in a fresh cache) and the same one read back (a hit) are
 * equal bit for bit. */
START_TEST(cache_state) {
  case_t *c = load("tests/good_hertz.case");
  char dir[1024], cache[1100], err[4096];
  snprintf(dir, sizeof dir, "%s/cache_state", out_dir());
  snprintf(cache, sizeof cache, "%s/fresh-cache", dir);
  elastic_setup s = setup(c, &elastic_lens);
  run_paths p;
  run_paths_init(&p, c, dir);
  util_path(p.cache, sizeof p.cache, "%s", cache);
  elastic_op miss, hit;
  int h1 = 1, h2 = 0;
  ck_assert_msg(elastic_mesh(&s, &p, err, sizeof err) == 0, "%s", err);
  char cmd[1300];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", cache);
  ck_assert(system(cmd) == 0);
  ck_assert_msg(elastic_operator(&s, &p, &miss, &h1, err, sizeof err) == 0, "%s", err);
  ck_assert_msg(elastic_operator(&s, &p, &hit, &h2, err, sizeof err) == 0, "%s", err);
  size_t nn = miss.n * miss.n, dz = 0, dr = 0;
  ck_assert(!h1 && h2 && hit.n == miss.n);
  for (size_t i = 0; i < nn; i++) dz += miss.Gz[i] != hit.Gz[i], dr += miss.Gr[i] != hit.Gr[i];
  printf("cache_state: %zu x %zu operator, built vs read back: %zu / %zu entries differ (G_z / G_r; tolerance 0)\n",
         miss.n, miss.n, dz, dr);
  ck_assert_msg(dz == 0 && dr == 0, "a cache miss and a hit give different operators");
  elastic_op_free(&miss), elastic_op_free(&hit);
  elastic_setup_free(&s);
  case_free(c);
}
END_TEST

/* ---- the FFT half-space operator (solid/fftop.h) --------------------- */

START_TEST(fft_direct) {
  size_t nx = 13, ny = 9;
  double dx = 1.3e-6, dy = 0.7e-6, Es = 1.8e6;
  double *p = malloc(nx * ny * sizeof *p), *u = malloc(nx * ny * sizeof *u);
  unsigned long seed = 12345;
  for (size_t i = 0; i < nx * ny; i++) {
    seed = seed * 6364136223846793005UL + 1442695040888963407UL;
    p[i] = 1e3 * ((double)(seed >> 11) / 9007199254740992.0 - 0.3);
  }
  for (int m = 0; m < 4; m++) {
    int mx = m & 1, my = m >> 1;
    fftop *op = fftop_new(nx, ny, dx, dy, Es, mx, my);
    ck_assert(op);
    fftop_apply(op, p, u);
    double err = 0, umax = 0;
    for (size_t k = 0; k < nx; k++)
      for (size_t l = 0; l < ny; l++) {
        double xk = (k + 0.5) * dx, yl = (l + 0.5) * dy, sum = 0;
        for (size_t i = 0; i < nx; i++)
          for (size_t j = 0; j < ny; j++)
            for (int sx = 0; sx <= mx; sx++)
              for (int sy = 0; sy <= my; sy++) {
                double xi = (sx ? -1 : 1) * (i + 0.5) * dx, yj = (sy ? -1 : 1) * (j + 0.5) * dy;
                sum += fftop_cell_kernel(xk - xi, yl - yj, dx, dy, Es) * p[i * ny + j];
              }
        err = fmax(err, fabs(u[k * ny + l] - sum));
        umax = fmax(umax, fabs(sum));
      }
    printf("fft_direct (mirror x %d, y %d): FFT against the direct sum %.2e of max |u| (tolerance 1e-12)\n", mx, my,
           err / umax);
    ck_assert_msg(err <= 1e-12 * umax, "FFT operator differs from the direct sum by %.3e of max |u|", err / umax);
    fftop_free(op);
  }
  free(p), free(u);
}
END_TEST

/* the Hertz displacement error inside the contact (of u(0)) on the quadrant
 * with mirrors at dx = a / per_a; *dfull: quadrant against the full grid */
static double fft_hertz_err(int per_a, double *dfull) {
  double Y = 1.365e6, nu = 0.49, R = 1.7e-3, a = 250e-6;
  double Es = hertz_estar(Y, nu), P0 = hertz_p0(a, R, Es), dx = a / per_a;
  size_t n = (size_t)(1.25 * per_a), N = 2 * n;
  double *p = malloc(n * n * sizeof *p), *u = malloc(n * n * sizeof *u);
  double *pf = malloc(N * N * sizeof *pf), *uf = malloc(N * N * sizeof *uf);
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) p[i * n + j] = hertz_pressure(hypot((i + 0.5) * dx, (j + 0.5) * dx), a, P0);
  for (size_t i = 0; i < N; i++) /* the full grid, centred on the axis */
    for (size_t j = 0; j < N; j++)
      pf[i * N + j] = hertz_pressure(hypot((i + 0.5) * dx - n * dx, (j + 0.5) * dx - n * dx), a, P0);
  fftop *op = fftop_new(n, n, dx, dx, Es, 1, 1), *of = fftop_new(N, N, dx, dx, Es, 0, 0);
  ck_assert(op && of);
  fftop_apply(op, p, u);
  fftop_apply(of, pf, uf);
  double u0 = M_PI * P0 * a / (2 * Es), err = 0, df = 0;
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) {
      double r = hypot((i + 0.5) * dx, (j + 0.5) * dx);
      if (r < a) err = fmax(err, fabs(u[i * n + j] - M_PI * P0 * (2 * a * a - r * r) / (4 * a * Es)));
      df = fmax(df, fabs(u[i * n + j] - uf[(n + i) * N + n + j]));
    }
  *dfull = df / u0;
  fftop_free(op), fftop_free(of);
  free(p), free(u), free(pf), free(uf);
  return err / u0;
}

/* complete elliptic integrals K(k), E(k) by the arithmetic-geometric mean
 * (to round-off; the test's reference, independent of halfspace_ellk) */
static void ellke_kc(double k, double kc, double *K, double *E) {
  double a = 1, b = kc, c = k, sum = 0.5 * c * c, pw = 0.5;
  for (int i = 0; i < 40 && fabs(c) > 1e-17; i++) {
    double an = 0.5 * (a + b);
    c = 0.5 * (a - b), b = sqrt(a * b), a = an, pw *= 2;
    sum += pw * c * c;
  }
  *K = M_PI / (2 * a);
  *E = *K * (1 - sum);
}

/* the same of k alone (k' = (1 - k^2)^1/2) */
static void ellke(double k, double *K, double *E) { ellke_kc(k, sqrt(1 - k * k), K, E); }

/* Boussinesq's uniform pressure p on the disc r < a (K. L. Johnson, Contact
 * Mechanics, Eqs 3.41-3.42): u = 4 p a E(r/a) / (pi E*) inside, 4 p r
 * [E(a/r) - (1 - a^2/r^2) K(a/r)] / (pi E*) outside (2 p a / E* at the
 * centre, 4 p a / (pi E*) at the edge) */
static double disc_u(double r, double a, double p, double Es) {
  double K, E;
  if (r == a) return 4 * p * a / (M_PI * Es); /* E(1) = 1 (the mean is degenerate there) */
  if (r < a) {
    ellke(r / a, &K, &E);
    return 4 * p * a * E / (M_PI * Es);
  }
  ellke(a / r, &K, &E);
  return 4 * p * r * (E - (1 - a * a / (r * r)) * K) / (M_PI * Es);
}

/* the fft operator on the quadrant under a uniform pressure on r < a, each
 * cell loaded by the fraction of its area inside the disc (32 x 32
 * sub-points): the largest deviation from disc_u at the cell centres, and
 * at the centre and the edge (linear interpolation along the x axis, the
 * row of cells next to it), over 2 p a / E* */
static double fft_disc_err(int per_a, double *e0, double *ea) {
  const double Es = hertz_estar(1.365e6, 0.49), a = 250e-6, p = 1e4, dx = a / per_a;
  size_t n = (size_t)(2 * per_a);
  double *q = malloc(n * n * sizeof *q), *u = malloc(n * n * sizeof *u);
  ck_assert(q && u);
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) {
      int in = 0;
      for (int s = 0; s < 32; s++)
        for (int t = 0; t < 32; t++) in += hypot((i + (s + 0.5) / 32) * dx, (j + (t + 0.5) / 32) * dx) < a;
      q[i * n + j] = p * in / 1024.0;
    }
  fftop *op = fftop_new(n, n, dx, dx, Es, 1, 1);
  ck_assert(op);
  fftop_apply(op, q, u);
  double u0 = 2 * p * a / Es, err = 0;
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) {
      double r = hypot((i + 0.5) * dx, (j + 0.5) * dx);
      err = fmax(err, fabs(u[i * n + j] - disc_u(r, a, p, Es)));
    }
  /* along the row j = 0 (y = dx/2): the centre by extrapolation to x = 0 of the
   * even field (the first cell's value less its curvature term), the edge at x
   * with hypot(x, dx/2) = a, linear between the two cells around it */
  double yc = 0.5 * dx, xa = sqrt(a * a - yc * yc), fi = xa / dx - 0.5;
  size_t i0 = (size_t)floor(fi);
  double w = fi - (double)i0, u_edge = (1 - w) * u[i0 * n] + w * u[(i0 + 1) * n];
  *e0 = fabs(u[0] / disc_u(hypot(0.5 * dx, yc), a, p, Es) - 1);
  *ea = fabs(u_edge / disc_u(a, a, p, Es) - 1);
  fftop_free(op);
  free(q), free(u);
  return err / u0;
}

START_TEST(fft_disc) {
  double c40, e40, c80, e80, m40 = fft_disc_err(40, &c40, &e40), m80 = fft_disc_err(80, &c80, &e80);
  printf("fft_disc: uniform pressure on a disc (quadrant, area-weighted cells): centre %.2e, edge %.2e of "
         "Boussinesq's 2 p a / E* and 4 p a / (pi E*) at dx = a/40, %.2e, %.2e at a/80 (tolerance 0.5%%); "
         "largest deviation over the grid %.2e, %.2e of 2 p a / E*\n", c40, e40, c80, e80, m40, m80);
  ck_assert(c40 <= 5e-3 && e40 <= 5e-3 && c80 <= 5e-3 && e80 <= 5e-3);
  ck_assert(m80 < m40);
}
END_TEST

START_TEST(fft_hertz) {
  double d40, d80, e40 = fft_hertz_err(40, &d40), e80 = fft_hertz_err(80, &d80);
  printf("fft_hertz: |u - pi P0 (2a^2 - r^2)/(4 a E*)| inside the contact %.3e of u(0) at dx = a/40 (tolerance "
         "1e-3), %.3e at a/80 (tolerance 4e-4), ratio %.2f (at least 2); quadrant with mirrors against the full "
         "grid %.1e, %.1e (tolerance 1e-12)\n", e40, e80, e40 / e80, d40, d80);
  ck_assert_msg(e40 <= 1e-3 && e80 <= 4e-4, "Hertz displacement off by %.3e / %.3e of u(0)", e40, e80);
  ck_assert_msg(e40 >= 2 * e80, "no convergence under refinement: %.3e -> %.3e", e40, e80);
  ck_assert_msg(d40 <= 1e-12 && d80 <= 1e-12, "mirrors differ from the full grid by %.3e / %.3e", d40, d80);
}
END_TEST

/* 20-point Gauss-Legendre on [-1, 1] (the test's own table) */
static const double QX[10] = {0.0765265211334973, 0.2277858511416451, 0.3737060887154195, 0.5108670019508271,
                              0.6360536807265150, 0.7463319064601508, 0.8391169718222188, 0.9122344282513259,
                              0.9639719272779138, 0.9931285991850949};
static const double QW[10] = {0.1527533871307258, 0.1491729864726037, 0.1420961093183820, 0.1316886384491766,
                              0.1181945319615184, 0.1019301198172404, 0.0832767415767048, 0.0626720483341091,
                              0.0406014298003869, 0.0176140071391521};

/* the ring kernel s/(r+s) K(k), k^2 = 4 r s / (r+s)^2, K by the AGM of
 * ellke_kc with k' = |r - s| / (r + s) taken without cancellation */
static double ring_kernel(double r, double s) {
  double K, E;
  ellke_kc(2 * sqrt(r * s) / (r + s), fabs(r - s) / (r + s), &K, &E);
  return s / (r + s) * K;
}

/* int_lo^hi phi(s) ring_kernel(r, s) ds, phi linear from fa at a to fb at b
 * (r not inside (lo, hi)).  Toward the end nearest r the interval is cut
 * geometrically (the far 3/4 of what remains by 20-point Gauss-Legendre,
 * ~3^-40 there) until what remains is no longer than its distance from r
 * (then Gauss on it), or, touching r, shorter than 1e-9 r: that last piece
 * by the kernel's leading term 0.5 [ln 8r - ln|r - s|] (k' -> 0), exactly */
static double gauss_piece(double r, double p, double q, double a, double b, double fa, double fb) {
  double I = 0;
  for (int k = 0; k < 20; k++) {
    double u = k < 10 ? -QX[9 - k] : QX[k - 10], w = k < 10 ? QW[9 - k] : QW[k - 10];
    double s = p + 0.5 * (u + 1) * (q - p);
    I += 0.5 * (q - p) * w * (fa + (fb - fa) * (s - a) / (b - a)) * ring_kernel(r, s);
  }
  return I;
}

static double ref_piece(double r, double lo, double hi, double a, double b, double fa, double fb) {
  if (r == 0) return gauss_piece(r, lo, hi, a, b, fa, fb); /* on the axis K = pi/2: no singularity */
  int toward_lo = fabs(r - lo) <= fabs(r - hi);
  double x0 = lo, x1 = hi, I = 0;
  for (;;) {
    double len = x1 - x0, dist = toward_lo ? fabs(x0 - r) : fabs(x1 - r);
    if (len <= dist) return I + gauss_piece(r, x0, x1, a, b, fa, fb);
    if (dist == 0 && len < 1e-9 * r) {
      double sm = 0.5 * (x0 + x1), phi = fa + (fb - fa) * (sm - a) / (b - a);
      return I + phi * 0.5 * (len * log(8 * r) - (len * log(len) - len));
    }
    if (toward_lo)
      I += gauss_piece(r, x0 + 0.25 * len, x1, a, b, fa, fb), x1 = x0 + 0.25 * len;
    else
      I += gauss_piece(r, x0, x1 - 0.25 * len, a, b, fa, fb), x0 = x1 - 0.25 * len;
  }
}

START_TEST(axi_quadrature) {
  /* the grid: 2 um to 350 um, a 40 nm window on [100, 102] um, 15% grading */
  size_t cap = 2000, n = 0;
  double *g = malloc(cap * sizeof *g);
  ck_assert(g);
  double r = 0, lo = 100e-6, hi = 102e-6, fine = 40e-9, dr = 2e-6;
  while (r < 350e-6 && n < cap) {
    g[n++] = r;
    double d = r < lo ? lo - r : (r > hi ? r - hi : 0);
    r += fmin(dr, fine + 0.15 * d); /* the spacing grows by ~15% a node out of the window */
  }
  double Y = 1.365e6, nu = 0.49, Es = Y / (1 - nu * nu), cz = 4 / (M_PI * Es);
  double *G = malloc(n * n * sizeof *G), *G2 = malloc(n * n * sizeof *G2), *R1 = malloc(n * n * sizeof *R1);
  double *R2 = malloc(n * n * sizeof *R2);
  ck_assert(G && G2 && R1 && R2);
  /* the rows run on $WETAD_THREADS threads (util_threads): each row as on one
   * thread, so G and G_r do not depend on the count, bit for bit */
  setenv("WETAD_THREADS", "1", 1);
  halfspace_axi_compliance(g, n, Y, nu, G, R1);
  setenv("WETAD_THREADS", "2", 1);
  halfspace_axi_compliance(g, n, Y, nu, G2, R2);
  unsetenv("WETAD_THREADS");
  ck_assert_msg(memcmp(G, G2, n * n * sizeof *G) == 0 && memcmp(R1, R2, n * n * sizeof *R1) == 0,
                "the ring kernel on two threads differs from one thread's");
  free(G2), free(R1), free(R2);
  double worst = 0, far_err[3] = {0, 0, 0};
  size_t wi = 0, wj = 0;
  double *ref = malloc(n * sizeof *ref);
  ck_assert(ref);
  for (size_t i = 0; i < n; i++) {
    memset(ref, 0, n * sizeof *ref);
    double ri = g[i];
    for (size_t e = 0; e + 1 < n; e++) {
      double a = g[e], b = g[e + 1];
      if (ri > a && ri < b) { /* split at the collocation radius */
        ref[e] += ref_piece(ri, a, ri, a, b, 1, 0) + ref_piece(ri, ri, b, a, b, 1, 0);
        ref[e + 1] += ref_piece(ri, a, ri, a, b, 0, 1) + ref_piece(ri, ri, b, a, b, 0, 1);
      } else {
        ref[e] += ref_piece(ri, a, b, a, b, 1, 0);
        ref[e + 1] += ref_piece(ri, a, b, a, b, 0, 1);
      }
    }
    double rmax = 0, emax = 0;
    size_t ej = 0;
    for (size_t j = 0; j < n; j++) rmax = fmax(rmax, fabs(cz * ref[j]));
    for (size_t j = 0; j < n; j++) {
      double e = fabs(G[i * n + j] - cz * ref[j]);
      /* the hat's support [g_j-1, g_j+1] against its distance from r_i, in its own longest element */
      double sl = g[j > 0 ? j - 1 : 0], sh = g[j + 1 < n ? j + 1 : j], Lh = fmax(g[j] - sl, sh - g[j]);
      double dh = ri < sl ? sl - ri : (ri > sh ? ri - sh : 0);
      int band = dh < Lh ? 0 : dh < 32 * Lh ? 1 : 2;
      far_err[band] = fmax(far_err[band], e / rmax);
      if (e > emax) emax = e, ej = j;
    }
    if (emax / rmax > worst) worst = emax / rmax, wi = i, wj = ej;
  }
  printf("axi_quadrature: the half-space ring compliance on a graded %zu-node grid (40 nm to 2 um) against the "
         "AGM kernel by subdivided Gauss quadrature, of each row's largest entry: worst %.2e (r = %.4g um, hat "
         "at %.4g um); by the hat's distance from r: within one element %.2e (tolerance 2e-6), 1-32 elements "
         "%.2e, beyond %.2e (tolerance 3e-8); on 2 threads bit for bit the same\n", n, worst, g[wi] * 1e6,
         g[wj] * 1e6, far_err[0], far_err[1], far_err[2]);
  ck_assert_msg(far_err[0] <= 2e-6, "near-field compliance off by %.3e of the row's largest", far_err[0]);
  ck_assert_msg(far_err[1] <= 3e-8 && far_err[2] <= 3e-8, "compliance off by %.3e / %.3e of the row's largest",
                far_err[1], far_err[2]);
  free(g), free(G), free(ref);
}
END_TEST

int main(void) {
  if (wetad_registry_init()) return EXIT_FAILURE; /* the case schema */
  Suite *s = suite_create("elastic");
  TCase *tp = tcase_create("patch");
  tcase_set_timeout(tp, 120);
  tcase_add_test(tp, patch_P1);
  tcase_add_test(tp, patch_P2);
  tcase_add_test(tp, fft_direct);
  tcase_add_test(tp, fft_hertz);
  tcase_add_test(tp, fft_disc);
  tcase_add_test(tp, axi_quadrature);
  suite_add_tcase(s, tp);
  TCase *to = tcase_create("operator");
  tcase_set_timeout(to, 600);
  tcase_add_test(to, hertz);
  tcase_add_test(to, superposition);
  tcase_add_test(to, substrate);
  tcase_add_test(to, cache_state);
  suite_add_tcase(s, to);
  SRunner *sr = srunner_create(s);
  srunner_set_fork_status(sr, CK_NOFORK); /* the operator cache is shared between tests */
  srunner_run_all(sr, CK_NORMAL);
  int failed = srunner_ntests_failed(sr);
  srunner_free(sr);
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
