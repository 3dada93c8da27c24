/* test_film.c -- the film module (csrc/film.c) and its PETSc time
 * integration (csrc/filmts.c), without getdp.
 *
 *  jacobian     dF/dx + shift dF/dxdot of the coupled film (disjoining
 *      pressure (3,2), dense normal and tangential operators) equals a
 *      central finite-difference Jacobian: for every column,
 *      ||J_col - Jfd_col||_inf <= 1e-6 ||J_col||_inf.
 *  jacobian_mf  the matrix-free Jacobian action J v (film_jacobian_apply:
 *      the sparse mass rows, one product of the 3-D film's H-matrix
 *      operator) on the 45 degree sector's 1365 triangle nodes, h random in
 *      3..203 nm, equals central differences of the residual along four
 *      random directions to 1e-6 of ||J v||_inf (measured 1.2e-10).
 *  reynolds     rigid sphere (R_L = 1.7 mm) approaching a rigid flat at
 *      constant speed V, elasticity off, for h0/R_L = 1e-3 and 1e-4:
 *      (a) with the paraboloid gap s = r^2/2R_L of lubrication theory the
 *      force at gap h0 equals 6 pi eta R_L^2 V / h0 within 1%;
 *      (b) with the exact sphere s = R_L - (R_L^2 - r^2)^1/2 (the thesis
 *      geometry, Eq. 2.15) it equals the lubrication integral of that gap on
 *      the same finite domain, F = 6 pi eta V int_0^Rout r^3 / h^3 dr, within
 *      0.5% (the sphere's tail lowers F by ~2% at h0/R_L = 1e-3: the
 *      paraboloid formula is the h0/R_L -> 0 limit).
 *  tri_squeeze  the film on a triangle mesh of the contact plane (the 3-D
 *      engine's graph, csrc/film/mesh2d.c, on geo/film_sector.geo): a rigid
 *      paraboloid s = r^2/2R (R = 1.7 mm) approaching a rigid flat at V,
 *      P = 0 at R_out = 400 um, on sectors of 45 and 90 degrees with mirror
 *      planes (no flux imposed: nothing to impose): at h0 = 1e-3 R the force equals (phi0 / 2 pi) 6 pi eta V
 *      int_0^Rout r^3/h^3 dr, the lubrication integral of the same finite
 *      domain, within 0.5% (P1-equivalent finite volumes at 4 um within
 *      150 um of the apex, the pressure's width being sqrt(2 R h0) = 76 um);
 *      every cotangent weight is positive (a Delaunay mesh); and the liquid
 *      volume changes by the outflow through the arc to 1e-10 relative
 *      (backward Euler).  On the 45 degree sector to R_out = 1.6 mm (the
 *      cut-off tail 4 R h0 / R_out^2 = 0.45%) the force is Reynolds's
 *      6 pi eta R^2 V / h0 (the sector's share) within 1% (measured -0.73%;
 *      every run on the sparse matrix-free path, the solid a zero operator).
 *  tri_ehl      the 3-D film against model A's without a contact line: a
 *      soft paraboloid (Y = 1.365 MPa, nu = 0.49) squeezing the film (S = 0)
 *      until the rigid gap is 0.5 um, when the pressure has dented the lens
 *      by ~1 um: on the 45 degree sector's triangles with the exact P1
 *      operator of solid/trisurf.h and its eight images (dense at 1365
 *      nodes, the dense Schur solve), the apex film thickness and the lens's
 *      force equal the axisymmetric film's with its exact operator within
 *      0.3% (measured -0.07%, -0.15%: what is left is the film's own 4 um
 *      finite volumes; the lumped compliance of solid/halfspace.c, first
 *      order, gave -0.12%, -0.09%); and the same P1 operator as an H-matrix with
 *      the matrix-free Newton-Krylov solve (GMRES, the LU of the sparse part
 *      and the near field as preconditioner) gives the dense P1 run's h(0)
 *      and F to 1e-6 (measured 3e-11, 4e-13; 4.6 GMRES iterations a solve),
 *      also with the two-level preconditioner (a coarse level of two-ring
 *      aggregates).
 *  tri_images   the lumped compliance's mirror images: on the 90 degree
 *      sector against the whole disc of its nodes reflected (a node on a
 *      mirror line once, with both halves of its area), an axisymmetric
 *      load gives the same displacement to 1e-12 of its largest (the
 *      summation order differs).
 *  schur        the Schur complement S = A - B D^-1 C of the Newton system
 *      (film_jacobian_blocks) equals its dense product to 1e-9 per row.
 *  volume       with elasticity (a smooth synthetic compliance) and
 *      disjoining pressure, backward Euler: the liquid volume changes by
 *      the time-integrated outflow through the edge to 1e-8 relative over
 *      the run (the finite-volume scheme is conservative), with the dense
 *      and with the Schur Newton solve; their final h agree to 1e-7.
 *  remap        the conservative transfer between triangle meshes
 *      (film/remap.h) of a film with a smooth part and a front (a 2 um tanh
 *      step at r = 50 um) on the 90 degree sector of 100 um at 4 um: (a) to
 *      the same mesh with its interior nodes moved (up to 0.3 of their
 *      shortest edge; the same boundary) the volume sum A_k f_k is kept to
 *      1e-12 with no area uncovered; (b) a smooth field to another gmsh
 *      mesh at 3/4 the spacing and back equals itself at the nodes within 1%
 *      of its largest value at 4 um and at 2 um, the error falling at second
 *      order (ratio > 2.5, measured 3.2; the cell mean of a P1 field is O(h^2 f'') off its
 *      nodal value); (c) to the 3 um mesh, whose polygonal arc differs, the
 *      volume changes by less than the uncovered area times the field's
 *      largest value.
 *  newton_floor  Newton's convergence test behind a round-off floor
 *      (film_snes_converged's update rule): a root behind a residual noise
 *      floor that the line search cannot pass is accepted, within 1e-3 of
 *      the integrator's atol_h / h* of the root; a stall 20 atol_h / h* from
 *      the root is refused (at the test).
 *  newton_increment  the matrix-free solve's increment test ([solver]
 *      newton_inc): Newton stops within newton_inc atol_h of the root when
 *      its full steps contract fast enough, not otherwise (at the test).
 */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_main.h"
#include "base/num.h"
#include "film/film.h"
#include "film/filmts.h"
#include "film/newton.h"
#include "film/band.h"
#include "film/remap.h"
#include "base/util.h"
#include "solid/halfspace.h"
#include "solid/surfop.h"
#include "solid/trisurf.h"
#include "tools/mesh.h"

static void tri_film(double phi0, double R, film_mesh *fm, size_t *nneg, size_t **tri_out, size_t *nt_out);

/* graded radii: r_0 = 0, dr0, growth g, up to rmax */
static size_t graded(double dr0, double g, double rmax, double **r) {
  size_t cap = 16, n = 1;
  *r = malloc(cap * sizeof **r);
  (*r)[0] = 0;
  double dr = dr0;
  while ((*r)[n - 1] < rmax) {
    if (n == cap) *r = realloc(*r, (cap *= 2) * sizeof **r);
    (*r)[n] = fmin((*r)[n - 1] + dr, rmax);
    n++;
    dr *= g;
  }
  return n;
}

static void sphere_gap(const double *r, size_t n, double R, double *s) {
  for (size_t i = 0; i < n; i++) s[i] = R - sqrt(R * R - r[i] * r[i]);
}

/* smooth synthetic compliances [m/Pa] */
static void synthetic_ops(const double *r, size_t n, double *Gz, double *Gr) {
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) {
      double d = fabs(r[i] - r[j]) / 50e-6;
      double aj = (j ? r[j] - r[j - 1] : r[1]) * fmax(r[j], 1e-6) / 1e-3;
      Gz[i * n + j] = 1e-11 * exp(-d) * aj;
      Gr[i * n + j] = 2e-12 * (r[i] - r[j]) / 50e-6 * exp(-d) * aj;
    }
}

typedef int (*res_fn)(const film_mesh *, const film_phys *, double, const double *, const double *,
                      double *);
typedef void (*jac_fn)(const film_mesh *, const film_phys *, double, const double *, const double *,
                       double, double *);

/* worst column of || J - J_fd || / || J || by central differences */
static double fd_worst(const film_mesh *fm, const film_phys *ph, double t, double *x, double *xd,
                       size_t N, double shift, res_fn res, jac_fn jac, size_t *worst_col) {
  double *J = malloc(N * N * sizeof *J), *Fp = malloc(N * sizeof *Fp), *Fm = malloc(N * sizeof *Fm);
  jac(fm, ph, t, x, xd, shift, J);
  double worst = 0;
  for (size_t k = 0; k < N; k++) {
    double eps = 1e-6 * fmax(fabs(x[k]), 1e-3);
    double xk = x[k], dk = xd[k];
    x[k] = xk + eps, xd[k] = dk + shift * eps;
    ck_assert(res(fm, ph, t, x, xd, Fp) == 0);
    x[k] = xk - eps, xd[k] = dk - shift * eps;
    ck_assert(res(fm, ph, t, x, xd, Fm) == 0);
    x[k] = xk, xd[k] = dk;
    double dmax = 0, cmax = 0;
    for (size_t i = 0; i < N; i++) {
      double fd = (Fp[i] - Fm[i]) / (2 * eps);
      dmax = fmax(dmax, fabs(fd - J[i * N + k]));
      cmax = fmax(cmax, fabs(J[i * N + k]));
    }
    if (dmax / cmax > worst) worst = dmax / cmax, *worst_col = k;
  }
  free(J), free(Fp), free(Fm);
  return worst;
}

/* the film of the Jacobian tests: random h in 3..203 nm, synthetic operators */
static size_t jac_setup(film_mesh *fm, film_phys *ph, double **x, double **xd) {
  double *r;
  size_t n = graded(2e-6, 1.15, 300e-6, &r);
  double *s = malloc(n * sizeof *s), *zd = calloc(n, sizeof *zd);
  double *Gz = malloc(n * n * sizeof *Gz), *Gr = malloc(n * n * sizeof *Gr);
  sphere_gap(r, n, 1.7e-3, s);
  for (size_t i = 0; i < n; i++) zd[i] = 50e-9 * film_fhs(1 - 2 * r[i] / 10e-6);
  synthetic_ops(r, n, Gz, Gr);
  ck_assert(film_mesh_axi(fm, n, r, Gz, Gr, s, zd) == 0);
  *ph = (film_phys){.eta = 0.2646, .S = 2.5e-3, .hstar = 5e-9, .n = 3, .m = 2,
                    .gap_mode = GAP_FHS, .b0 = 36.76e-6, .b1 = -36.76e-6, .t_c = 0.3, .P_ref = 1e5};
  film_phys_init(ph);
  size_t N = 2 * n;
  *x = malloc(N * sizeof **x), *xd = malloc(N * sizeof **xd);
  srand(7);
  for (size_t i = 0; i < n; i++) {
    double h = 3e-9 + 200e-9 * (double)rand() / RAND_MAX; /* across the range where Pi matters */
    (*x)[i] = h / ph->hstar;
    (*x)[n + i] = 0.5 * (double)rand() / RAND_MAX;
    (*xd)[i] = 10 * ((double)rand() / RAND_MAX - 0.5);
    (*xd)[n + i] = 0.1 * ((double)rand() / RAND_MAX - 0.5);
  }
  free(s), free(zd), free(Gz), free(Gr), free(r);
  return n;
}

/* moving nodes (ALE) at time t: reference areas off the current ones by up
 * to 20%, faces sweeping at up to 10 um/s, a previous tangential
 * displacement for the Couette backward difference */
static void make_moving(film_mesh *fm, double t) {
  ck_assert(film_ale_init(fm) == 0);
  for (size_t i = 0; i < fm->g.n; i++) fm->ale.abar[i] *= 1 + 0.2 * sin(1.3 * (double)i);
  for (size_t e = 0; e < fm->g.ne; e++) {
    fm->ale.sweep[e] = 1e-5 * sin(0.7 * (double)e) * fm->g.lf[e];
    fm->ale.u_prev[e] = 1e-9 * cos(0.9 * (double)e);
  }
  fm->ale.t_prev = t - 0.01;
}

/* The exact Jacobian against central differences of the residual, on fixed
 * and on moving nodes. */
static void jacobian_check(int moving) {
  film_mesh fm;
  film_phys ph;
  double *x, *xd, t = 0.2;
  size_t n = jac_setup(&fm, &ph, &x, &xd), N = 2 * n, col = 0;
  if (moving) make_moving(&fm, t);
  double worst = fd_worst(&fm, &ph, t, x, xd, N, 37.0, film_residual, film_jacobian, &col);
  printf("jacobian%s: %zu x %zu, worst column %zu: ||J - Jfd|| / ||J|| = %.2e (tolerance 1e-6)\n",
         moving ? " (moving nodes)" : "", N, N, col, worst);
  ck_assert_msg(worst <= 1e-6, "Jacobian column %zu off by %.3e", col, worst);
  free(x), free(xd);
  film_mesh_free(&fm);
}

/* The matrix-free Jacobian action (film_jacobian_apply: the sparse mass rows
 * and one H-matrix product; with the operator's tangential part also the
 * Couette term through two more) on the 45 degree sector's triangles with
 * the P1 operator against central differences of the residual along random
 * directions, h random in 3..203 nm where Pi matters */
static void jacobian_mf_check(int tangential) {
  const double Y = 1.365e6, nu = 0.49, shift = 37.0, t = 0.2;
  film_mesh fm;
  size_t neg, *tri, nt;
  tri_film(45, 1.7e-3, &fm, &neg, &tri, &nt);
  size_t n = fm.g.n, N = 2 * n;
  char err[512];
  fm.op = surfop_trisurf(n, fm.g.x, nt, tri, 4, Y, nu, tangential ? fm.g.ne : 0, tangential ? fm.g.e : NULL, NULL,
                         NULL, err, sizeof err);
  ck_assert_msg(fm.op && (fm.op->apply_t != NULL) == tangential, "%s", err);
  free(tri);
  film_phys ph = {.eta = 0.2646, .S = 2.5e-3, .hstar = 5e-9, .n = 3, .m = 2,
                  .gap_mode = GAP_FHS, .b0 = 36.76e-6, .b1 = -36.76e-6, .t_c = 0.3, .P_ref = 1e5};
  film_phys_init(&ph);
  double *x = malloc(N * sizeof *x), *xd = malloc(N * sizeof *xd), *v = malloc(N * sizeof *v);
  double *xp = malloc(N * sizeof *xp), *xdp = malloc(N * sizeof *xdp), *Fp = malloc(N * sizeof *Fp);
  double *Fm = malloc(N * sizeof *Fm), *Jv = malloc(N * sizeof *Jv);
  ck_assert(x && xd && v && xp && xdp && Fp && Fm && Jv);
  srand(11);
  for (size_t i = 0; i < n; i++) {
    x[i] = (3e-9 + 200e-9 * (double)rand() / RAND_MAX) / ph.hstar;
    x[n + i] = 0.5 * (double)rand() / RAND_MAX;
    xd[i] = 10 * ((double)rand() / RAND_MAX - 0.5);
    xd[n + i] = 0.1 * ((double)rand() / RAND_MAX - 0.5);
  }
  film_sparse sp;
  ck_assert(film_sparse_init(&fm, &sp) == 0);
  /* the stencil alone refuses a tangential part; the stencil Jacobian carries it */
  ck_assert(film_jacobian_sparse(&fm, &ph, t, x, xd, shift, &sp) == (tangential ? -1 : 0));
  ck_assert(film_jacobian_stencil(&fm, &ph, t, x, xd, shift, &sp) == 0);
  ck_assert(sp.couette == tangential);
  double worst = 0, couette_share = 0;
  for (int dir = 0; dir < 4; dir++) {
    for (size_t i = 0; i < N; i++) /* dir 0: h only, 1: p only, 2, 3: both */
      v[i] = (dir == 1 && i < n) || (dir == 0 && i >= n) ? 0 : (double)rand() / RAND_MAX - 0.5;
    for (size_t i = 0; i < n; i++) v[i] *= 0.05 * x[i]; /* a few % of each h */
    ck_assert(film_jacobian_apply(&fm, &ph, &sp, v, Jv) == 0);
    if (tangential) { /* the Couette term's share of J v, which the check must see */
      sp.couette = 0;
      ck_assert(film_jacobian_apply(&fm, &ph, &sp, v, Fp) == 0);
      sp.couette = 1;
      double dc = 0, jm = 0;
      for (size_t i = 0; i < N; i++) dc = fmax(dc, fabs(Jv[i] - Fp[i])), jm = fmax(jm, fabs(Jv[i]));
      couette_share = fmax(couette_share, dc / jm);
    }
    const double eps = 1e-4;
    for (int sgn = -1; sgn <= 1; sgn += 2) {
      for (size_t i = 0; i < N; i++) xp[i] = x[i] + sgn * eps * v[i], xdp[i] = xd[i] + sgn * shift * eps * v[i];
      ck_assert(film_residual(&fm, &ph, t, xp, xdp, sgn > 0 ? Fp : Fm) == 0);
    }
    double dmax = 0, jmax = 0;
    for (size_t i = 0; i < N; i++) {
      double fd = (Fp[i] - Fm[i]) / (2 * eps);
      dmax = fmax(dmax, fabs(fd - Jv[i])), jmax = fmax(jmax, fabs(Jv[i]));
    }
    worst = fmax(worst, dmax / jmax);
  }
  printf("jacobian_mf: %zu nodes on triangles, H-matrix operator%s: ||J v - FD|| / ||J v|| = %.2e over 4 "
         "random directions (tolerance 1e-6)", n, tangential ? " with its tangential (Couette) part" : "", worst);
  if (tangential) printf("; the Couette term is %.2e of J v (must be > 1e-4: the check sees it)", couette_share);
  printf("\n");
  ck_assert(worst <= 1e-6);
  ck_assert(!tangential || couette_share > 1e-4);
  film_sparse_free(&sp);
  free(x), free(xd), free(v), free(xp), free(xdp), free(Fp), free(Fm), free(Jv);
  film_mesh_free(&fm);
}

START_TEST(jacobian_mf) {
  jacobian_mf_check(0);
  jacobian_mf_check(1);
}
END_TEST

START_TEST(jacobian) { jacobian_check(0); }
END_TEST
START_TEST(jacobian_moving) { jacobian_check(1); }
END_TEST

/* The Schur complement of the Newton system: S from film_jacobian_blocks
 * (built in O(n ne) from K = Gz^-1 and Gv K) equals A - B D^-1 C formed
 * densely from the blocks, D^-1 C = -(h* / P_ref)(K - diag Pi'), to 1e-9 of
 * each row's largest term; and the blocks are the full Jacobian's. */
static void schur_check(int moving) {
  film_mesh fm;
  film_phys ph;
  double *x, *xd;
  size_t n = jac_setup(&fm, &ph, &x, &xd), N = 2 * n;
  if (moving) make_moving(&fm, 0.2);
  char err[256];
  filmts_factors sc = {0};
  ck_assert_msg(filmts_schur(&fm, &sc, err, sizeof err) == 0, "%s", err);
  double t = 0.2, shift = 37.0, c0 = ph.hstar / ph.P_ref;
  double *A = malloc(n * n * sizeof *A), *B = malloc(n * n * sizeof *B), *S = malloc(n * n * sizeof *S);
  double *dpi = malloc(n * sizeof *dpi), *J = malloc(N * N * sizeof *J);
  film_jacobian_blocks(&fm, &ph, t, x, xd, shift, A, B, S, sc.K, sc.GvK, dpi);
  film_jacobian(&fm, &ph, t, x, xd, shift, J);
  double blk = 0, worst = 0;
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++)
      blk = fmax(blk, fmax(fabs(J[i * N + j] - A[i * n + j]), fabs(J[i * N + n + j] - B[i * n + j])));
  for (size_t i = 0; i < n; i++) {
    double big = 0, dev = 0;
    for (size_t j = 0; j < n; j++) {
      double sum = A[i * n + j], mag = fabs(sum);
      for (size_t k = 0; k < n; k++) {
        /* moving nodes: D^-1 C = -(h* / P_ref)(K - diag Pi') diag(c), dpi = Pi' c */
        double cj = moving ? fm.ale.abar[j] / fm.g.a[j] : 1.0;
        double term = c0 * B[i * n + k] * (sc.K[k * n + j] * cj - (k == j ? dpi[k] : 0));
        sum += term, mag = fmax(mag, fabs(term));
      }
      big = fmax(big, mag);
      dev = fmax(dev, fabs(sum - S[i * n + j]));
    }
    worst = fmax(worst, dev / big);
  }
  printf("schur%s: %zu nodes, blocks vs full Jacobian %.2e (exact), S vs A - B D^-1 C %.2e of the "
         "largest term (tolerance 1e-9)\n", moving ? " (moving nodes)" : "", n, blk, worst);
  ck_assert_msg(blk == 0, "blocks differ from the full Jacobian by %.3e", blk);
  ck_assert_msg(worst <= 1e-9, "Schur complement off by %.3e", worst);
  free(A), free(B), free(S), free(dpi), free(J), free(x), free(xd);
  filmts_factors_free(&sc);
  film_mesh_free(&fm);
}

START_TEST(schur_complement) { schur_check(0); }
END_TEST
START_TEST(schur_moving) { schur_check(1); }
END_TEST

/* lubrication force of gap h0 + s(r) on [0, Rout] (parabolic or sphere) */
static double lubrication_integral(double R, double h0, double Rout, int sphere) {
  /* F / (6 pi eta V) = int_0^Rout r^3 / h^3 dr, Simpson on a fine grid */
  size_t m = 400000;
  double sum = 0, dr = Rout / (double)m;
  for (size_t k = 0; k <= m; k++) {
    double r = k * dr, s = sphere ? R - sqrt(R * R - r * r) : r * r / (2 * R), h = h0 + s;
    double f = r * r * r / (h * h * h);
    sum += f * ((k == 0 || k == m) ? 1 : (k % 2 ? 4 : 2));
  }
  return sum * dr / 3;
}

static double reynolds_force(double h0_over_R, int sphere, double *F_exact) {
  const double R = 1.7e-3, eta = 0.2646, V = 1e-6, h0 = h0_over_R * R, Rout = 1.6e-3;
  double *r;
  size_t n = graded(fmin(0.5e-6, 0.1 * sqrt(2 * R * h0)), 1.01, Rout, &r);
  double *s = malloc(n * sizeof *s), *zd = calloc(n, sizeof *zd);
  if (sphere)
    sphere_gap(r, n, R, s);
  else
    for (size_t i = 0; i < n; i++) s[i] = r[i] * r[i] / (2 * R);
  film_mesh fm;
  ck_assert(film_mesh_axi(&fm, n, r, NULL, NULL, s, zd) == 0);
  film_phys ph = {.eta = eta, .S = 0, .hstar = 1e-9, .n = 3, .m = 2, .gap_mode = GAP_LINEAR,
                  .h0 = 2 * h0, .V = V, .P_ref = 1e3};
  film_phys_init(&ph);
  double *x = malloc(2 * n * sizeof *x);
  ck_assert(film_initial(&fm, &ph, 0, x) == 0);
  double tend = h0 / V; /* gap(tend) = h0 */
  filmts_opts o = {.t0 = 0, .t_end = tend, .dt0 = tend * 1e-3, .dt_min = 1e-12, .dt_max = tend,
                   .rtol = 1e-6, .atol_h = 1e-12, .snes_rtol = 1e-10, .snes_atol = 1e-12,
                   .scheme = FILMTS_BDF2};
  char err[1024];
  double t;
  ck_assert_msg(filmts_run(&fm, NULL, &ph, &o, x, &t, NULL, NULL, err, sizeof err) == 0, "%s", err);
  ck_assert_msg(fabs(t - tend) <= 1e-9 * tend, "ended at %g, not %g", t, tend);
  double F = 0;
  for (size_t j = 0; j < n; j++) F += ph.P_ref * x[n + j] * num_axi_hat_force(r, n, j);
  *F_exact = 6 * M_PI * eta * V * lubrication_integral(R, h0, Rout, sphere);
  free(x), free(s), free(zd), free(r);
  film_mesh_free(&fm);
  return F;
}

START_TEST(reynolds) {
  const double R = 1.7e-3, eta = 0.2646, V = 1e-6;
  double hr[2] = {1e-3, 1e-4};
  for (int k = 0; k < 2; k++) {
    double FR = 6 * M_PI * eta * R * R * V / (hr[k] * R), Fe, Fes;
    double Fp = reynolds_force(hr[k], 0, &Fe);
    double Fs = reynolds_force(hr[k], 1, &Fes);
    printf("reynolds h0/R = %.0e: paraboloid F = %.6g N vs 6 pi eta R^2 V/h0 = %.6g N (%+.3f%%, "
           "tolerance 1%%); sphere F = %.6g N vs its lubrication integral %.6g N (%+.3f%%, "
           "tolerance 0.5%%)\n", hr[k], Fp, FR, 100 * (Fp / FR - 1), Fs, Fes, 100 * (Fs / Fes - 1));
    ck_assert(fabs(Fp / FR - 1) <= 0.01);
    ck_assert(fabs(Fs / Fes - 1) <= 0.005);
  }
}
END_TEST

/* the volume a backward-Euler step from (t_prev, prev) to (t, x) let out:
 * dt times the outflow at xdot = (x - prev) / dt, the rate the residual used */
static double be_outflow(const film_mesh *fm, const film_phys *ph, double t, const double *x, const double *prev,
                         double t_prev) {
  size_t N = 2 * fm->g.n;
  double h = t - t_prev, *xd = malloc(N * sizeof *xd);
  ck_assert(xd);
  for (size_t i = 0; i < N; i++) xd[i] = (x[i] - prev[i]) / h;
  double V = h * film_outflow(fm, ph, t, x, xd);
  free(xd);
  return V;
}

typedef struct {
  const film_mesh *fm;
  const film_phys *ph;
  double *prev, t_prev, V0, outflow;
  int steps;
} vol_ctx;

static int vol_cb(void *vctx, int step, double t, double dt, int its, const double *x, int *stop) {
  vol_ctx *c = vctx;
  size_t N = 2 * c->fm->g.n;
  if (step == 0) {
    c->V0 = film_volume(c->fm, c->ph, x);
  } else {
    c->outflow += be_outflow(c->fm, c->ph, t, x, c->prev, c->t_prev);
  }
  memcpy(c->prev, x, N * sizeof *x);
  c->t_prev = t;
  c->steps++;
  if (getenv("WETAD_TEST_VERBOSE")) fprintf(stderr, "volume: step %d t %.4g dt %.3g newton %d\n", step, t, dt, its);
  return 0;
}


/* the film on the triangles of a sector of phi0 degrees of
 * geo/film_sector.geo (R_out = 400 um, 4 um within 150 um of the apex), the
 * paraboloid gap s = r^2 / 2R, P = 0 on the arc; rigid; *nneg: negative weights */
static void tri_film_rout(double phi0, double Rout, double R, film_mesh *fm, size_t *nneg, size_t **tri_out,
                          size_t *nt_out) {
  char msh[1200], err[4096];
  const char *o = getenv("WETAD_TEST_OUT");
  snprintf(msh, sizeof msh, "%s/film_sector_%g_%g.msh", o && *o ? o : "build/test-out", phi0, Rout);
  mesh_sector ms = {.phi0 = phi0, .R_out = Rout, .r_fine = 150e-6, .lc_fine = 4e-6, .lc_far = Rout / 20};
  size_t n, nt, *tri;
  double *xy;
  unsigned char *dir;
  ck_assert_msg(mesh_film_sector(&ms, msh, &n, &xy, &nt, &tri, &dir, err, sizeof err) == 0, "%s", err);
  double *sg = malloc(n * sizeof *sg), *zd = calloc(n, sizeof *zd);
  ck_assert(sg && zd);
  for (size_t i = 0; i < n; i++) sg[i] = (xy[2 * i] * xy[2 * i] + xy[2 * i + 1] * xy[2 * i + 1]) / (2 * R);
  ck_assert(film_mesh_tri(fm, n, xy, nt, tri, dir, sg, zd, nneg) == 0);
  free(xy), free(sg), free(zd), free(dir);
  if (tri_out)
    *tri_out = tri, *nt_out = nt;
  else
    free(tri);
}

static void tri_film(double phi0, double R, film_mesh *fm, size_t *nneg, size_t **tri_out, size_t *nt_out) {
  tri_film_rout(phi0, 400e-6, R, fm, nneg, tri_out, nt_out);
}

/* a rigid solid as a matrix-free operator (u = 0, no dense form): the film
 * solver then takes the sparse matrix-free Newton-Krylov path, whose
 * preconditioner is then the exact Jacobian (one GMRES iteration) */
static void zero_apply(const surfop *op, const double *q, double *u) {
  (void)q;
  memset(u, 0, op->n * sizeof *u);
}
static surfop *rigid_mf(size_t n) {
  surfop *op = calloc(1, sizeof *op);
  ck_assert(op);
  op->n = n, op->apply = zero_apply;
  return op;
}

/* the rigid squeeze film on a sector of phi0 degrees: force, the analytic
 * force of the sector, volume imbalance, nodes, negative weights */
static void tri_squeeze_run(double phi0, double Rout, double *F, double *Fx, double *bal, size_t *nn,
                            size_t *nneg) {
  const double R = 1.7e-3, eta = 0.2646, V = 1e-6, h0 = 1e-3 * R;
  char err[4096];
  film_mesh fm;
  tri_film_rout(phi0, Rout, R, &fm, nneg, NULL, NULL);
  size_t n = fm.g.n;
  fm.op = rigid_mf(n); /* the sparse (matrix-free) Newton solve: a dense one is 4 n^2 (2653 nodes: 39 s) */
  film_phys ph = {.eta = eta, .S = 0, .hstar = 1e-9, .n = 3, .m = 2, .gap_mode = GAP_LINEAR,
                  .h0 = 2 * h0, .V = V, .P_ref = 1e3};
  film_phys_init(&ph);
  double *x = malloc(2 * n * sizeof *x);
  ck_assert(film_initial(&fm, &ph, 0, x) == 0);
  double tend = h0 / V; /* gap(tend) = h0; the rigid gap is linear in t, so backward Euler's rate is exact */
  vol_ctx c = {.fm = &fm, .ph = &ph, .prev = malloc(2 * n * sizeof(double))};
  filmts_opts op = {.t0 = 0, .t_end = tend, .dt0 = tend / 4, .dt_min = 1e-12, .dt_max = tend, .rtol = 1e-6,
                    .atol_h = 1e-12, .snes_rtol = 1e-12, .snes_atol = 1e-14, .fixed_steps = 4,
                    .scheme = FILMTS_BEULER};
  double t;
  ck_assert_msg(filmts_run(&fm, NULL, &ph, &op, x, &t, vol_cb, &c, err, sizeof err) == 0, "%s", err);
  ck_assert_msg(fabs(t - tend) <= 1e-9 * tend, "ended at %g, not %g", t, tend);
  *F = 0;
  for (size_t j = 0; j < n; j++) *F += ph.P_ref * x[n + j] * fm.g.a[j];
  *Fx = phi0 / 360 * 6 * M_PI * eta * V * lubrication_integral(R, h0, Rout, 0);
  *bal = (c.V0 - film_volume(&fm, &ph, x) - c.outflow) / c.V0;
  *nn = n;
  free(x), free(c.prev);
  film_mesh_free(&fm);
}

/* h at the apex and the whole lens's force at the end of a soft squeeze
 * (S = 0): on the 45 degree sector's triangles with the exact P1 operator,
 * dense with the Schur solve (tri = 2) or the H-matrix with the matrix-free
 * solve (tri = 3), or on the axisymmetric line of nodes with its exact
 * operator (tri = 0) */
static filmts_stats ehl_stats; /* the last ehl_run's linear solves (matrix-free) */
static surfop *ehl_H;          /* the 45 degree sector's H-matrix, built once for the runs that use it */

/* a view of op that the film may own and free without freeing op */
static void fwd_apply(const surfop *v, const double *q, double *u) {
  const surfop *op = v->ctx;
  op->apply(op, q, u);
}
static void fwd_aggregate(const surfop *v, const size_t *agg, size_t m, double *Gc) {
  const surfop *op = v->ctx;
  op->aggregate(op, agg, m, Gc);
}
static void fwd_destroy(surfop *v) { v->near_ia = NULL, v->near_ja = NULL, v->near_va = NULL; }
static surfop *borrowed(surfop *op) {
  surfop *v = calloc(1, sizeof *v);
  ck_assert(v);
  *v = (surfop){.n = op->n, .apply = fwd_apply, .aggregate = op->aggregate ? fwd_aggregate : NULL,
                .near_ia = op->near_ia, .near_ja = op->near_ja, .near_va = op->near_va, .destroy = fwd_destroy,
                .ctx = op};
  return v;
}
static int ehl_coarse;         /* the matrix-free run with the two-level preconditioner */
static void ehl_run(int tri, double *h_apex, double *F, size_t *nn) {
  const double R = 1.7e-3, Y = 1.365e6, nu = 0.49, Rout = 400e-6;
  film_mesh fm;
  size_t n, neg = 0;
  double *r = NULL;
  if (tri) {
    size_t *tri3, nt3;
    tri_film(45, R, &fm, &neg, &tri3, &nt3);
    n = fm.g.n;
    char e3[512];
    if (!ehl_H) ehl_H = surfop_trisurf(n, fm.g.x, nt3, tri3, 4, Y, nu, 0, NULL, NULL, NULL, e3, sizeof e3);
    ck_assert_msg(ehl_H, "%s", e3);
    if (tri == 3) { /* the H-matrix: the matrix-free Newton-Krylov solve */
      fm.op = borrowed(ehl_H);
      free(tri3);
      goto ready;
    }
    /* the exact P1 operator, dense here (1365 nodes): the H-matrix's columns
     * (equal to the direct rows to ~1e-11, test_trisurf tri_hmat) */
    double *Gz = malloc(n * n * sizeof *Gz), *ej = calloc(n, sizeof *ej), *col = malloc(n * sizeof *col);
    ck_assert(Gz && ej && col);
    for (size_t j = 0; j < n; j++) {
      ej[j] = 1;
      ehl_H->apply(ehl_H, ej, col);
      ej[j] = 0;
      for (size_t i = 0; i < n; i++) Gz[i * n + j] = col[i];
    }
    free(ej), free(col);
    free(tri3);
    fm.op = surfop_dense(n, fm.g.ne, Gz, NULL);
    ck_assert(fm.op);
    free(Gz);
  } else {
    n = graded(1e-6, 1.01, Rout, &r);
    double *sg = malloc(n * sizeof *sg), *zd = calloc(n, sizeof *zd), *Gz = malloc(n * n * sizeof *Gz);
    for (size_t i = 0; i < n; i++) sg[i] = r[i] * r[i] / (2 * R);
    halfspace_axi_compliance(r, n, Y, nu, Gz, NULL);
    ck_assert(film_mesh_axi(&fm, n, r, Gz, NULL, sg, zd) == 0);
    free(sg), free(zd), free(Gz);
  }
ready:;
  char err[1024];
  filmts_factors sc = {0};
  if (tri != 3) ck_assert_msg(filmts_schur(&fm, &sc, err, sizeof err) == 0, "%s", err);
  /* the rigid gap closes from 3 um at 30 um/s to 0.5 um: the pressure (~40 kPa)
   * dents the lens by about the film's own thickness */
  film_phys ph = {.eta = 0.2646, .S = 0, .hstar = 1e-9, .n = 3, .m = 2, .gap_mode = GAP_LINEAR,
                  .h0 = 3e-6, .V = 30e-6, .P_ref = 1e4};
  film_phys_init(&ph);
  double *x = malloc(2 * n * sizeof *x), t, tend = 2.5e-6 / 30e-6;
  ck_assert(film_initial(&fm, &ph, 0, x) == 0);
  ehl_stats = (filmts_stats){0}; /* filmts_run adds this run's solves to it */
  filmts_opts o = {.t0 = 0, .t_end = tend, .dt0 = tend * 1e-3, .dt_min = 1e-12, .dt_max = tend / 20,
                   .rtol = 1e-4, .atol_h = 1e-12, .snes_rtol = 1e-10, .snes_atol = 1e-12, .scheme = FILMTS_BDF2,
                   .stats = &ehl_stats, .mf_coarse = ehl_coarse};
  ck_assert_msg(filmts_run(&fm, tri == 3 ? NULL : &sc, &ph, &o, x, &t, NULL, NULL, err, sizeof err) == 0, "%s", err);
  size_t i0 = 0;
  for (size_t i = 0; i < n; i++)
    if (hypot(fm.g.x[2 * i], fm.g.x[2 * i + 1]) < hypot(fm.g.x[2 * i0], fm.g.x[2 * i0 + 1])) i0 = i;
  *h_apex = ph.hstar * x[i0];
  *F = 0;
  for (size_t j = 0; j < n; j++) *F += ph.P_ref * x[n + j] * (tri ? 8 * fm.g.a[j] : num_axi_hat_force(r, n, j));
  *nn = n;
  free(x), free(r);
  filmts_factors_free(&sc);
  film_mesh_free(&fm);
}

/* the lumped compliance's mirror images: on the 90 degree sector (m = 2)
 * against the whole disc of the sector's nodes reflected (m = 0, a node on
 * a mirror line once, with both halves of its area), an axisymmetric load:
 * the displacement at the sector's nodes, relative to its largest */
static double tri_images_err(size_t *nn, size_t *nfull) {
  film_mesh fm;
  size_t neg;
  tri_film(90, 1.7e-3, &fm, &neg, NULL, NULL);
  size_t n = fm.g.n, nf = 0;
  double *xf = malloc(8 * n * sizeof *xf), *af = malloc(4 * n * sizeof *af);
  ck_assert(xf && af);
  for (size_t i = 0; i < n; i++) {
    double x = fm.g.x[2 * i], y = fm.g.x[2 * i + 1];
    double tol = 1e-9 * sqrt(fm.g.a[i]);
    int onx = fabs(y) <= tol, ony = fabs(x) <= tol; /* on the mirror y = 0, on x = 0 */
    double area = fm.g.a[i] * (onx ? 2 : 1) * (ony ? 2 : 1);
    for (int sx = 1; sx >= -1; sx -= 2)
      for (int sy = 1; sy >= -1; sy -= 2) {
        if ((sx < 0 && ony) || (sy < 0 && onx)) continue; /* the image is the node itself */
        xf[2 * nf] = sx * x, xf[2 * nf + 1] = sy * y, af[nf++] = area;
      }
  }
  double *Gs = malloc(n * n * sizeof *Gs), *Gf = malloc(nf * nf * sizeof *Gf);
  double *qs = malloc(n * sizeof *qs), *qf = malloc(nf * sizeof *qf), *us = calloc(n, sizeof *us);
  ck_assert(Gs && Gf && qs && qf && us);
  halfspace_tri_compliance(fm.g.x, fm.g.a, n, 2, 1.365e6, 0.49, Gs);
  halfspace_tri_compliance(xf, af, nf, 0, 1.365e6, 0.49, Gf);
  for (size_t i = 0; i < n; i++) qs[i] = exp(-pow(hypot(fm.g.x[2 * i], fm.g.x[2 * i + 1]) / 60e-6, 2));
  for (size_t i = 0; i < nf; i++) qf[i] = exp(-pow(hypot(xf[2 * i], xf[2 * i + 1]) / 60e-6, 2));
  double emax = 0, umax = 0;
  for (size_t i = 0; i < n; i++) {
    for (size_t j = 0; j < n; j++) us[i] += Gs[i * n + j] * qs[j];
    size_t k = 0; /* the full disc's copy of node i */
    while (k < nf && (xf[2 * k] != fm.g.x[2 * i] || xf[2 * k + 1] != fm.g.x[2 * i + 1])) k++;
    ck_assert(k < nf);
    double uf = 0;
    for (size_t j = 0; j < nf; j++) uf += Gf[k * nf + j] * qf[j];
    emax = fmax(emax, fabs(us[i] - uf)), umax = fmax(umax, fabs(uf));
  }
  *nn = n, *nfull = nf;
  free(xf), free(af), free(Gs), free(Gf), free(qs), free(qf), free(us);
  film_mesh_free(&fm);
  return emax / umax;
}

START_TEST(tri_images) {
  size_t n, nf;
  double e = tri_images_err(&n, &nf);
  printf("tri_images: the lumped compliance on the 90 degree sector (%zu nodes, its mirror images) against the "
         "whole disc of the reflected nodes (%zu): %.2e of max |u| (tolerance 1e-12)\n", n, nf, e);
  ck_assert(e <= 1e-12);
}
END_TEST

START_TEST(tri_ehl) {
  double ha, Fa;
  size_t na;
  ehl_run(0, &ha, &Fa, &na);
  double hp, Fp;
  size_t np;
  ehl_run(2, &hp, &Fp, &np);
  printf("tri_ehl: soft squeeze to a rigid gap of 0.5 um: the axisymmetric film (%zu nodes) h(0) = %.6e m, "
         "F = %.6e N; the 45 degree sector (%zu nodes) with the exact P1 operator (solid/trisurf.h) h(0) %+.3f%%, "
         "F %+.3f%% (tolerance 0.3%%)\n", na, ha, Fa, np, 100 * (hp / ha - 1), 100 * (Fp / Fa - 1));
  ck_assert(fabs(hp / ha - 1) <= 0.003);
  ck_assert(fabs(Fp / Fa - 1) <= 0.003);
  double hm, Fm;
  size_t nm;
  ehl_run(3, &hm, &Fm, &nm);
  printf("tri_ehl: the same P1 operator as an H-matrix, matrix-free Newton-Krylov: h(0) %.2e, F %.2e from the "
         "dense P1 run (tolerance 1e-6); %ld GMRES iterations in %ld linear solves (%.1f per solve)\n",
         fabs(hm / hp - 1), fabs(Fm / Fp - 1), ehl_stats.krylov_its, ehl_stats.linear_solves,
         (double)ehl_stats.krylov_its / (double)(ehl_stats.linear_solves ? ehl_stats.linear_solves : 1));
  ck_assert(fabs(hm / hp - 1) <= 1e-6);
  ck_assert(fabs(Fm / Fp - 1) <= 1e-6);
  ehl_coarse = 1;
  ehl_run(3, &hm, &Fm, &nm);
  ehl_coarse = 0;
  printf("tri_ehl: with the two-level preconditioner (near field + coarse level): h(0) %.2e, F %.2e from the dense "
         "P1 run (tolerance 1e-6); %.1f GMRES iterations a solve\n", fabs(hm / hp - 1), fabs(Fm / Fp - 1),
         (double)ehl_stats.krylov_its / (double)(ehl_stats.linear_solves ? ehl_stats.linear_solves : 1));
  ck_assert(fabs(hm / hp - 1) <= 1e-6);
  ck_assert(fabs(Fm / Fp - 1) <= 1e-6);
  surfop_free(ehl_H);
  ehl_H = NULL;
}
END_TEST

START_TEST(tri_squeeze) {
  const double phis[] = {45, 90}; /* the whole disc is the dense solve's limit (4 n^2 doubles a matrix) */
  for (size_t k = 0; k < 2; k++) {
    double F, Fx, bal;
    size_t n, neg;
    tri_squeeze_run(phis[k], 400e-6, &F, &Fx, &bal, &n, &neg);
    printf("tri_squeeze phi0 = %g deg (%zu nodes, %zu negative weights): F = %.6e N, (phi0/2pi) 6 pi eta V "
           "int r^3/h^3 = %.6e N (%+.3f%%, tolerance 0.5%%); volume imbalance %.2e (tolerance 1e-10)\n",
           phis[k], n, neg, F, Fx, 100 * (F / Fx - 1), bal);
    ck_assert_uint_eq(neg, 0);
    ck_assert(fabs(F / Fx - 1) <= 0.005);
    ck_assert(fabs(bal) <= 1e-10);
  }
  /* Reynolds's force of the infinite film, 6 pi eta R^2 V / h0: the film to
   * R_out = 1.6 mm, where the cut-off tail is 4 R h0 / R_out^2 = 0.45% */
  double F, Fx, bal;
  size_t n, neg;
  tri_squeeze_run(45, 1.6e-3, &F, &Fx, &bal, &n, &neg);
  const double R = 1.7e-3, h0 = 1e-3 * R, Fr = 45.0 / 360 * 6 * M_PI * 0.2646 * R * R * 1e-6 / h0;
  printf("tri_squeeze phi0 = 45 deg to R_out = 1.6 mm (%zu nodes): F = %.6e N, (phi0/2pi) 6 pi eta R^2 V / h0 = "
         "%.6e N (%+.3f%%, tolerance 1%%)\n", n, F, Fr, 100 * (F / Fr - 1));
  ck_assert(fabs(F / Fr - 1) <= 0.01);
}
END_TEST

/* one run with the dense 2n x 2n Newton solve (mode 0), the Schur
 * complement (1) or the Schur complement kept as GMRES's preconditioner
 * (2: pc_keep_its 10); the final state goes to *xout (2n, caller frees) */
static const char *const SOLVE_NAME[] = {"dense", "Schur", "kept Schur + GMRES"};
static size_t volume_run(int mode, double **xout) {
  int schur = mode > 0;
  double *r;
  size_t n = graded(2e-6, 1.05, 400e-6, &r);
  double *s = malloc(n * sizeof *s), *zd = calloc(n, sizeof *zd);
  double *Gz = malloc(n * n * sizeof *Gz), *Gr = malloc(n * n * sizeof *Gr);
  sphere_gap(r, n, 1.7e-3, s);
  synthetic_ops(r, n, Gz, Gr);
  film_mesh fm;
  ck_assert(film_mesh_axi(&fm, n, r, Gz, Gr, s, zd) == 0);
  char err[1024];
  filmts_factors sc = {0};
  if (schur) ck_assert_msg(filmts_schur(&fm, &sc, err, sizeof err) == 0, "%s", err);
  film_phys ph = {.eta = 0.2646, .S = 2.5e-3, .hstar = 5e-9, .n = 3, .m = 2, .gap_mode = GAP_FHS,
                  .b0 = 2e-6, .b1 = 0.3e-6, .t_c = 0.3, .P_ref = 1e5};
  film_phys_init(&ph);
  double *x = malloc(2 * n * sizeof *x);
  ck_assert(film_initial(&fm, &ph, 0, x) == 0);
  vol_ctx c = {.fm = &fm, .ph = &ph, .prev = malloc(2 * n * sizeof(double))};
  filmts_opts o = {.t0 = 0, .t_end = 1.0, .dt0 = 1e-3, .dt_min = 1e-9, .dt_max = 0.02,
                   .rtol = 1e-4, .atol_h = 1e-10, .snes_rtol = 1e-12, .snes_atol = 1e-14,
                   .scheme = FILMTS_BEULER, .pc_keep_its = mode == 2 ? 10 : 0};
  double t;
  ck_assert_msg(filmts_run(&fm, schur ? &sc : NULL, &ph, &o, x, &t, vol_cb, &c, err, sizeof err) == 0, "%s", err);
  double V1 = film_volume(&fm, &ph, x);
  double bal = (c.V0 - V1 - c.outflow) / c.V0;
  printf("volume (%s solve): %d steps, V0 = %.6e, V1 = %.6e m^3/rad, outflow %.6e, imbalance %.2e of V0 "
         "(tolerance 1e-8)\n", SOLVE_NAME[mode], c.steps, c.V0, V1, c.outflow, bal);
  ck_assert(V1 < 0.99 * c.V0); /* liquid was squeezed out */
  ck_assert_msg(fabs(bal) <= 1e-8, "volume imbalance %.3e", bal);
  free(c.prev), free(s), free(zd), free(Gz), free(Gr), free(r);
  filmts_factors_free(&sc);
  film_mesh_free(&fm);
  *xout = x;
  return n;
}

/* All Newton solves conserve volume, and they converge to the same
 * states: the final film thickness agrees to 1e-7 relative (Newton's
 * tolerance is 1e-12; GMRES with a kept preconditioner stops at 1e-4 per
 * iteration, which costs Newton iterations, not accuracy). */
START_TEST(volume) {
  double *xd, *xs, *xk;
  size_t n = volume_run(0, &xd);
  ck_assert(volume_run(1, &xs) == n);
  ck_assert(volume_run(2, &xk) == n);
  double dev = 0, dk = 0;
  for (size_t i = 0; i < n; i++) dev = fmax(dev, fabs(xs[i] / xd[i] - 1)), dk = fmax(dk, fabs(xk[i] / xd[i] - 1));
  printf("volume: final h of the Schur and the dense solve differ by %.2e relative, kept Schur + GMRES and "
         "dense by %.2e (tolerance 1e-7)\n", dev, dk);
  ck_assert_msg(dev <= 1e-7, "Schur and dense runs differ by %.3e", dev);
  ck_assert_msg(dk <= 1e-7, "kept Schur + GMRES and dense runs differ by %.3e", dk);
  free(xd), free(xs), free(xk);
}
END_TEST

/* ---- moving nodes: conservation and consistency --------------------- */

/* The nodes of the volume run swing out and back once: r_i(t) = xi_i +
 * A sin(2 pi t / T) phi(xi_i), phi = sin^2(pi xi / 300 um) inside 300 um
 * (the axis and the edge stay), A = 20 um (|A phi'| <= 0.21: the order of
 * the nodes holds), T = t_end = 1 s. */
typedef struct {
  size_t n;
  double *xi, *phi, *abar;      /* reference radii, motion shape, reference areas */
  int schur;
  film_mesh fm;                 /* the film at t_geo */
  filmts_factors sc;
  double *rf, *Uf, t_acc;       /* the last accepted state's face radii and tangential displacement */
  int flat;                     /* a flat rigid gap (the GCL test) instead of the elastic sphere */
  double P_max;                 /* the largest |P| of the accepted states [Pa] */
  const film_phys *ph;
  double *prev, t_prev, V0, outflow;
  int steps;
  double p_dev, dt_first;       /* squeeze between flat walls: the largest departure of P from the parallel-disc profile [Pa]; the first step's dt */
} mv_ctx;

static const double MV_A = 20e-6, MV_T = 1.0;

static int mv_geometry_build(mv_ctx *m, double t) {
  size_t n = m->n;
  double *r = malloc(n * sizeof *r), *s = malloc(n * sizeof *s), *zd = calloc(n, sizeof *zd);
  double *Gz = malloc(n * n * sizeof *Gz), *Gr = malloc(n * n * sizeof *Gr), *w = malloc(n * sizeof *w);
  double om = 2 * M_PI / MV_T;
  for (size_t i = 0; i < n; i++) {
    r[i] = m->xi[i] + MV_A * sin(om * t) * m->phi[i];
    w[i] = MV_A * om * cos(om * t) * m->phi[i];
  }
  if (m->flat)
    memset(s, 0, n * sizeof *s);
  else
    sphere_gap(r, n, 1.7e-3, s), synthetic_ops(r, n, Gz, Gr);
  film_mesh_free(&m->fm);
  int rc = film_mesh_axi(&m->fm, n, r, m->flat ? NULL : Gz, m->flat ? NULL : Gr, s, zd) || film_ale_init(&m->fm);
  if (!rc) {
    memcpy(m->fm.ale.abar, m->abar, n * sizeof *m->abar);
    for (size_t e = 0; e < m->fm.g.ne; e++) m->fm.ale.sweep[e] = m->fm.g.lf[e] * 0.5 * (w[e] + w[e + 1]);
    if (m->rf) film_ale_prev_axi(&m->fm, m->rf, m->Uf, n - 1, m->t_acc);
    char err[256];
    /* on moving nodes the solver builds its own factors; these only select the Schur solve */
    if (m->schur && !m->sc.K) rc = filmts_schur(&m->fm, &m->sc, err, sizeof err);
  }
  free(r), free(s), free(zd), free(Gz), free(Gr), free(w);
  return rc;
}

static int mv_geometry(void *ctx, double t, const film_mesh **fm) {
  mv_ctx *m = ctx;
  if (mv_geometry_build(m, t)) return -1;
  *fm = &m->fm;
  return 0;
}

/* after an accepted step (geometry at t): the backward-Euler outflow, and
 * the faces' tangential displacement for the next step's Couette term */
static int mv_cb(void *ctx, int step, double t, double dt, int its, const double *x, int *stop) {
  mv_ctx *m = ctx;
  size_t n = m->n, N = 2 * n;
  if (step == 0) {
    m->V0 = film_volume(&m->fm, m->ph, x);
  } else {
    m->outflow += be_outflow(&m->fm, m->ph, t, x, m->prev, m->t_prev);
  }
  for (size_t i = 0; i < n; i++) m->P_max = fmax(m->P_max, fabs(m->ph->P_ref * x[n + i]));
  double *q = malloc(n * sizeof *q);
  film_load(&m->fm, m->ph, x, q);
  film_face_radii(&m->fm, m->rf);
  if (m->fm.op) m->fm.op->apply_t(m->fm.op, q, m->Uf);
  m->t_acc = t;
  free(q);
  memcpy(m->prev, x, N * sizeof *x);
  m->t_prev = t;
  if (step == 1) m->dt_first = dt;
  if (m->flat && step > 0 && t < 0.9 * m->ph->t_c) {
    /* uniform h between flat walls closing: P = 3 eta (-h') (R^2 - r^2) / h^3; the largest departure from
     * that profile (its mean amplitude over r < 0.9 R) [Pa] */
    double R = m->fm.g.x[2 * (n - 1)], mean = 0, dev = 0;
    size_t k = 0;
    for (; k < n && m->fm.g.x[2 * k] <= 0.9 * R; k++) mean += x[n + k] / (R * R - m->fm.g.x[2 * k] * m->fm.g.x[2 * k]);
    mean /= (double)k;
    for (size_t i = 0; i < k; i++) {
      double r = m->fm.g.x[2 * i];
      dev = fmax(dev, fabs(x[n + i] - mean * (R * R - r * r)));
    }
    m->p_dev = fmax(m->p_dev, m->ph->P_ref * dev);
  }
  m->steps++;
  return 0;
}

/* the volume run's film on moving nodes; the final h / h* (nodes back at
 * xi) to *hout */
/* The swinging nodes of the moving-node runs (m->schur, m->flat set): the
 * reference grid, its motion shape, the film at t = 0 with its reference
 * areas, and the consistent initial state (returned, 2n) of ph */
static double *mv_setup(mv_ctx *m, film_phys *ph) {
  size_t n = graded(2e-6, 1.05, 400e-6, &m->xi);
  m->n = n;
  m->phi = malloc(n * sizeof *m->phi);
  m->abar = malloc(n * sizeof *m->abar);
  m->rf = NULL;
  m->Uf = calloc(n, sizeof *m->Uf);
  m->prev = malloc(2 * n * sizeof *m->prev);
  for (size_t i = 0; i < n; i++) m->phi[i] = m->xi[i] < 300e-6 ? pow(sin(M_PI * m->xi[i] / 300e-6), 2) : 0;
  film_phys_init(ph);
  m->ph = ph;
  ck_assert(mv_geometry_build(m, 0) == 0);
  memcpy(m->abar, m->fm.g.a, n * sizeof *m->abar);
  memcpy(m->fm.ale.abar, m->abar, n * sizeof *m->abar);
  m->rf = malloc(n * sizeof *m->rf);
  double *x = malloc(2 * n * sizeof *x);
  ck_assert(film_initial(&m->fm, ph, 0, x) == 0);
  return x;
}

static void volume_moving_run(int mode, double **hout, size_t *nout, double *bal) {
  int schur = mode > 0;
  mv_ctx m = {.schur = schur};
  film_phys ph = {.eta = 0.2646, .S = 2.5e-3, .hstar = 5e-9, .n = 3, .m = 2, .gap_mode = GAP_FHS,
                  .b0 = 2e-6, .b1 = 0.3e-6, .t_c = 0.3, .P_ref = 1e5};
  double *x = mv_setup(&m, &ph);
  size_t n = m.n;
  filmts_motion mv = {.ctx = &m, .prestep = NULL, .geometry = mv_geometry};
  filmts_opts o = {.t0 = 0, .t_end = MV_T, .dt0 = 1e-3, .dt_min = 1e-9, .dt_max = 0.02,
                   .rtol = 1e-4, .atol_h = 1e-10, .snes_rtol = 1e-12, .snes_atol = 1e-14,
                   .scheme = FILMTS_BEULER, .pc_keep_its = mode == 2 ? 10 : 0};
  double t;
  char err[1024];
  ck_assert_msg(filmts_run_moving(&m.fm, schur ? &m.sc : NULL, &mv, &ph, &o, x, &t, mv_cb, &m, err, sizeof err) == 0,
                "%s", err);
  double V1 = film_volume(&m.fm, &ph, x);
  *bal = (m.V0 - V1 - m.outflow) / m.V0;
  printf("volume on moving nodes (%s solve): %d steps, V0 = %.6e, V1 = %.6e m^3/rad, outflow %.6e, imbalance "
         "%.2e of V0 (tolerance 1e-10)\n", SOLVE_NAME[mode], m.steps, m.V0, V1, m.outflow, *bal);
  *hout = malloc(n * sizeof **hout);
  film_thickness(&m.fm, x, 1.0, *hout);
  *nout = n;
  free(x), free(m.xi), free(m.phi), free(m.abar), free(m.rf), free(m.Uf), free(m.prev);
  filmts_factors_free(&m.sc);
  film_mesh_free(&m.fm);
}

/* Moving nodes conserve the liquid: the volume changes by the outflow to
 * 1e-10 of itself over a run in which every node inside 300 um swings 20 um
 * out and back; the nodes carry the same film as fixed ones: back at their
 * start the final h agrees with the fixed-node run's to 1e-6 (measured
 * 2e-9: the film under this squeeze is smooth on the node spacing, so the
 * paths hardly matter; a wrong sweep or area term shows at 1e-3 and more);
 * the Schur and the dense solve agree. */
START_TEST(volume_moving) {
  double *hm, *hd, *hf, *hk, bal_s, bal_d, bal_k;
  size_t n, nd, nk;
  volume_moving_run(1, &hm, &n, &bal_s);
  volume_moving_run(0, &hd, &nd, &bal_d);
  volume_moving_run(2, &hk, &nk, &bal_k);
  ck_assert(nd == n && nk == n);
  size_t nf = volume_run(1, &hf);
  ck_assert(nf == n);
  double dev = 0, dsd = 0, dkd = 0;
  for (size_t i = 0; i < n; i++)
    dev = fmax(dev, fabs(hm[i] / hf[i] - 1)), dsd = fmax(dsd, fabs(hm[i] / hd[i] - 1)), dkd = fmax(dkd, fabs(hk[i] / hd[i] - 1));
  printf("volume on moving nodes: final h against the fixed-node run %.2e relative (tolerance 1e-6), Schur "
         "against dense %.2e, kept Schur + GMRES against dense %.2e (tolerance 1e-7)\n", dev, dsd, dkd);
  ck_assert_msg(fabs(bal_s) <= 1e-10 && fabs(bal_d) <= 1e-10 && fabs(bal_k) <= 1e-10, "volume imbalance %.3e / %.3e / %.3e",
                bal_s, bal_d, bal_k);
  ck_assert_msg(dev <= 1e-6, "moving and fixed nodes differ by %.3e", dev);
  ck_assert_msg(dsd <= 1e-7, "Schur and dense differ by %.3e", dsd);
  ck_assert_msg(dkd <= 1e-7, "kept Schur + GMRES and dense differ by %.3e", dkd);
  free(hm), free(hd), free(hf), free(hk);
}
END_TEST

/* The discrete geometric conservation law: a uniform film between flat
 * rigid walls at rest stays at rest however its nodes move.  The nodes of
 * the moving-volume run swing out and back (their speed changes at every
 * step) under BDF2 with the solver's sweep rates; any fake source of
 * liquid from the moving cells needs a pressure to drive it off, so |P|
 * must stay at the Newton tolerance: <= 1e-7 of the squeeze pressure
 * 12 eta A w R^2 / h0^2 that the same node speed would cause if it were the
 * walls' (measured 6e-10).  With the exact rates r_f dr_f/dt instead, BDF2
 * differentiates a cell's area as if it moved at (3 w_n+1 - w_n) / 2 and
 * its start-up half step differently again: P was 9 times that scale, and
 * the dry film behind a co-moving contact line gained liquid. */
START_TEST(gcl) {
  mv_ctx m = {.schur = 0, .flat = 1};
  const double h0 = 1e-6;
  film_phys ph = {.eta = 0.2646, .S = 0, .hstar = 1e-9, .n = 3, .m = 2, .gap_mode = GAP_LINEAR, .h0 = h0,
                  .V = 0, .P_ref = 1e5};
  double *x = mv_setup(&m, &ph);
  filmts_motion mv = {.ctx = &m, .prestep = NULL, .geometry = mv_geometry};
  filmts_opts o = {.t0 = 0, .t_end = MV_T, .dt0 = 1e-3, .dt_min = 1e-9, .dt_max = 0.02, .rtol = 1e-4,
                   .atol_h = 1e-12, .snes_rtol = 1e-12, .snes_atol = 1e-14, .scheme = FILMTS_BDF2};
  double t;
  char err[1024];
  ck_assert_msg(filmts_run_moving(&m.fm, NULL, &mv, &ph, &o, x, &t, mv_cb, &m, err, sizeof err) == 0, "%s", err);
  double scale = 12 * ph.eta * MV_A * (2 * M_PI / MV_T) * 300e-6 * 300e-6 / (h0 * h0);
  printf("gcl: %d BDF2 steps on swinging nodes, uniform film at rest: max |P| = %.2e Pa = %.2e of the squeeze "
         "scale %.3g Pa (tolerance 1e-7)\n", m.steps, m.P_max, m.P_max / scale, scale);
  ck_assert(m.steps > 20);
  ck_assert_msg(m.P_max <= 1e-7 * scale, "P %.3e Pa", m.P_max);
  free(x), free(m.xi), free(m.phi), free(m.abar), free(m.rf), free(m.Uf), free(m.prev);
  film_mesh_free(&m.fm);
}
END_TEST

/* The same law across the start of a run whose first step is retried: a
 * uniform film squeezed between flat rigid walls (the gap closing from 2
 * to 1 um over t_c = 0.3 s) on the swinging nodes, BDF2 with a first step
 * of 0.05 s that the error control rejects twice.  h is the gap everywhere
 * and the pressure that of the squeeze between parallel discs,
 * P = 3 eta (-dh/dt) (R^2 - r^2) / h^3: P must keep that profile to 1e-4 of
 * the run's max |P| at every accepted state up to 0.9 t_c (measured
 * 1.6e-5).  TSBDF starts every run with a half step and takes the accepted
 * state's transient variable again at each retry; taken at the failed
 * attempt's stage time instead (before the poststage hook), the retried
 * first step's sweep rates differed from the cells' area change: 0.16. */
START_TEST(gcl_restart) {
  mv_ctx m = {.schur = 0, .flat = 1};
  film_phys ph = {.eta = 0.2646, .S = 0, .hstar = 1e-9, .n = 3, .m = 2, .gap_mode = GAP_FHS, .b0 = 2e-6,
                  .b1 = 1e-6, .t_c = 0.3, .P_ref = 1e5};
  double *x = mv_setup(&m, &ph);
  filmts_motion mv = {.ctx = &m, .prestep = NULL, .geometry = mv_geometry};
  filmts_opts o = {.t0 = 0, .t_end = 0.5, .dt0 = 0.05, .dt_min = 1e-9, .dt_max = 0.05, .rtol = 1e-6,
                   .atol_h = 1e-15, .snes_rtol = 1e-12, .snes_atol = 1e-14, .scheme = FILMTS_BDF2};
  double t;
  char err[1024];
  ck_assert_msg(filmts_run_moving(&m.fm, NULL, &mv, &ph, &o, x, &t, mv_cb, &m, err, sizeof err) == 0, "%s", err);
  printf("gcl_restart: %d BDF2 steps on swinging nodes, first step %.3g s after rejections of 0.05 s: P departs "
         "from the parallel-disc profile by %.2e of max |P| = %.3g Pa (tolerance 1e-4)\n", m.steps, m.dt_first,
         m.p_dev / m.P_max, m.P_max);
  ck_assert_msg(m.dt_first < 0.5 * o.dt0, "the first step was not retried (dt %.3g)", m.dt_first);
  ck_assert_msg(m.p_dev <= 1e-4 * m.P_max, "squeeze pressure off the parallel-disc profile by %.3e of max |P|",
                m.p_dev / m.P_max);
  free(x), free(m.xi), free(m.phi), free(m.abar), free(m.rf), free(m.Uf), free(m.prev);
  film_mesh_free(&m.fm);
}
END_TEST

/* ---- moving nodes on a triangle film (the 3-D engine's co-moving band) --- */

static const double M2_L = 200e-6, M2_A = 8e-6, M2_T = 1.0; /* the channel of gcl_2d, volume_moving_2d */

/* A triangle film whose nodes follow the path pos(t) from their reference
 * positions x0 (moving = 0: they stay), each on the chord of its path over
 * the current step (the caller's paths, as a moving band's); rebuilt at
 * every geometry the solver asks for: rigid with the flat gap and a
 * Gaussian bump of dz at (cz, cz) (1/e radius 0.2 M2_L) fixed in the lab frame, or (elastic) the
 * 1.7 mm sphere's gap and the lens's P1 half-space operator as an H-matrix
 * (matrix-free Newton-Krylov) at the nodes' positions.  After every
 * accepted step: the backward-Euler outflow (the step's sweep rates the
 * swept areas over it, the solver's to round-off) and max |P|. */
typedef struct tm_ctx tm_ctx;
struct tm_ctx {
  size_t n, nt, *tri;
  double *x0, *abar;
  unsigned char *dir;
  int moving, elastic;
  double dz, cz, T;   /* the bump, its centre; the period of the swing */
  void (*pos)(const tm_ctx *m, double t, double *xy);
  double t0, t1;      /* the step whose chords the nodes follow */
  film_mesh fm;
  const film_phys *ph;
  double *prev, *xy_prev, t_prev, V0, outflow, P_max;
  int steps, builds;
};

static int tm_build(tm_ctx *m, double t) {
  size_t n = m->n;
  double *xy = malloc(2 * n * sizeof *xy), *s = calloc(n, sizeof *s), *zd = calloc(n, sizeof *zd);
  if (t <= m->t0 || m->t1 <= m->t0) {
    m->pos(m, t, xy);
  } else { /* on the chord of this step's path */
    double *a = malloc(2 * n * sizeof *a), *b = malloc(2 * n * sizeof *b), u = (t - m->t0) / (m->t1 - m->t0);
    m->pos(m, m->t0, a), m->pos(m, m->t1, b);
    for (size_t k = 0; k < 2 * n; k++) xy[k] = a[k] + u * (b[k] - a[k]);
    free(a), free(b);
  }
  for (size_t i = 0; i < n; i++) {
    double x = xy[2 * i], y = xy[2 * i + 1], dx = x - m->cz, dy = y - m->cz;
    if (m->elastic) s[i] = (x * x + y * y) / (2 * 1.7e-3);
    zd[i] = m->dz * exp(-(dx * dx + dy * dy) / (0.2 * M2_L * 0.2 * M2_L));
  }
  film_mesh_free(&m->fm);
  char e3[512];
  int rc = film_mesh_tri(&m->fm, n, xy, m->nt, m->tri, m->dir, s, zd, NULL) || film_ale_init(&m->fm);
  if (!rc && m->elastic) {
    m->fm.op = surfop_trisurf(n, xy, m->nt, m->tri, 4, 1.365e6, 0.49, 0, NULL, NULL, NULL, e3, sizeof e3);
    rc = !m->fm.op;
  }
  if (!rc && m->abar) memcpy(m->fm.ale.abar, m->abar, n * sizeof *m->abar);
  m->builds += !rc;
  free(xy), free(s), free(zd);
  return rc;
}

static int tm_prestep(void *ctx, double t, double dt, const double *x) {
  tm_ctx *m = ctx;
  (void)x;
  m->t0 = t, m->t1 = t + dt;
  return 0;
}

static int tm_geometry(void *ctx, double t, const film_mesh **fm) {
  tm_ctx *m = ctx;
  if (tm_build(m, t)) return -1;
  *fm = &m->fm;
  return 0;
}

static int tm_cb(void *ctx, int step, double t, double dt, int its, const double *x, int *stop) {
  tm_ctx *m = ctx;
  size_t n = m->n, N = 2 * n;
  (void)dt, (void)its, (void)stop;
  if (step == 0) {
    m->V0 = film_volume(&m->fm, m->ph, x);
  } else {
    ck_assert(film_face_swept(&m->fm, m->xy_prev, m->fm.ale.sweep) == 0);
    for (size_t e = 0; e < m->fm.g.ne; e++) m->fm.ale.sweep[e] /= t - m->t_prev;
    m->outflow += be_outflow(&m->fm, m->ph, t, x, m->prev, m->t_prev);
  }
  for (size_t i = 0; i < n; i++) m->P_max = fmax(m->P_max, fabs(m->ph->P_ref * x[n + i]));
  memcpy(m->prev, x, N * sizeof *x);
  memcpy(m->xy_prev, m->fm.g.x, 2 * n * sizeof *m->xy_prev);
  m->t_prev = t, m->steps++;
  return 0;
}

/* the run of m (its mesh, path and kind set) under o from a consistent
 * state of ph at t = 0, to o->t_end; the final state (2n) returned */
static double *tm_run(tm_ctx *m, film_phys *ph, const filmts_opts *o) {
  size_t n = m->n;
  m->prev = malloc(2 * n * sizeof *m->prev), m->xy_prev = malloc(2 * n * sizeof *m->xy_prev);
  film_phys_init(ph);
  m->ph = ph;
  ck_assert(tm_build(m, 0) == 0);
  m->abar = malloc(n * sizeof *m->abar);
  memcpy(m->abar, m->fm.g.a, n * sizeof *m->abar);
  memcpy(m->fm.ale.abar, m->abar, n * sizeof *m->abar);
  double *x = malloc(2 * n * sizeof *x), tend;
  ck_assert(film_initial(&m->fm, ph, 0, x) == 0);
  filmts_motion mv = {.ctx = m, .prestep = tm_prestep, .geometry = tm_geometry};
  char err[1024];
  ck_assert_msg(filmts_run_moving(&m->fm, NULL, m->moving ? &mv : NULL, ph, o, x, &tend, tm_cb, m, err, sizeof err) == 0,
                "%s", err);
  ck_assert(fabs(tend - o->t_end) < 1e-9 * o->t_end);
  return x;
}

static void tm_free(tm_ctx *m) {
  free(m->x0), free(m->tri), free(m->dir), free(m->prev), free(m->xy_prev), free(m->abar);
  film_mesh_free(&m->fm);
}

/* A channel of L x L (21 x 21 nodes, right triangles with alternating
 * diagonals), mirror planes at x = 0, y = 0 and y = L, P = 0 at x = L; the
 * interior nodes swing out and back, X = X0 + A sin^2(pi t / T) d(X0) with
 * d = (sin(pi x / L) sin(pi y / L), sin(2 pi x / L) sin(pi y / L)) (every
 * boundary node stays; |A grad d| <= 0.25: no triangle inverts), each node
 * on the chord of its path over each step (the caller's paths, as a moving
 * band's); the substrate's topography zd (a Gaussian bump of dz at the
 * channel's middle, fixed in the lab frame) at the nodes' positions. */
enum { M2_N = 21 };

static void m2_pos(const tm_ctx *m, double t, double *xy) {
  double s = m->moving ? M2_A * pow(sin(M_PI * t / m->T), 2) : 0;
  for (size_t i = 0; i < m->n; i++) {
    double x = m->x0[2 * i] / M2_L, y = m->x0[2 * i + 1] / M2_L;
    xy[2 * i] = m->x0[2 * i] + s * sin(M_PI * x) * sin(M_PI * y);
    xy[2 * i + 1] = m->x0[2 * i + 1] + s * sin(2 * M_PI * x) * sin(M_PI * y);
  }
}

/* one run of the channel (moving or fixed nodes, scheme, bump dz, gap
 * closing at V); the final state (2n) returned, the context's counts in *m */
static double *m2_run(tm_ctx *m, film_phys *ph, int moving, filmts_scheme scheme, double dz) {
  size_t k = M2_N, n = k * k, nt = 2 * (k - 1) * (k - 1);
  memset(m, 0, sizeof *m);
  m->n = n, m->nt = nt, m->moving = moving, m->dz = dz, m->cz = 0.5 * M2_L, m->T = M2_T, m->pos = m2_pos;
  m->x0 = malloc(2 * n * sizeof *m->x0), m->tri = malloc(3 * nt * sizeof *m->tri), m->dir = calloc(n, 1);
  for (size_t i = 0; i < k; i++)
    for (size_t j = 0; j < k; j++) {
      size_t v = i * k + j;
      m->x0[2 * v] = M2_L * (double)i / (double)(k - 1), m->x0[2 * v + 1] = M2_L * (double)j / (double)(k - 1);
      m->dir[v] = i == k - 1;
    }
  size_t t = 0;
  for (size_t i = 0; i + 1 < k; i++)
    for (size_t j = 0; j + 1 < k; j++) {
      size_t a = i * k + j, b = a + k, c = b + 1, d = a + 1;
      if ((i + j) % 2) {
        size_t q[6] = {a, b, c, a, c, d};
        memcpy(m->tri + 3 * t, q, sizeof q);
      } else {
        size_t q[6] = {a, b, d, b, c, d};
        memcpy(m->tri + 3 * t, q, sizeof q);
      }
      t += 2;
    }
  filmts_opts o = {.t0 = 0, .t_end = M2_T, .dt0 = 1e-3, .dt_min = 1e-9, .dt_max = 0.02, .rtol = 1e-4,
                   .atol_h = 1e-12, .snes_rtol = 1e-12, .snes_atol = 1e-14, .scheme = scheme};
  return tm_run(m, ph, &o);
}

/* The discrete geometric conservation law on a triangle film: a uniform
 * film between flat rigid walls at rest stays at rest however its nodes
 * move, under BDF2 (the sweep rates' potential correction, film/sweep.h) and
 * backward Euler (the median dual's swept areas alone).  A fake source of
 * liquid needs a pressure to drive it off through the open side, so max |P|
 * must stay at the Newton tolerance: <= 1e-7 of the squeeze pressure
 * 12 eta A w L^2 / h0^2 that the nodes' speed would cause if it were a
 * wall's (w = pi / T).  Measured 4e-9 (BDF2) and 3e-10 (backward Euler);
 * the faces' geometric rates alone, without the correction, give BDF2 158
 * times the scale (backward Euler the same 3e-10), no sweep at all 2500
 * times. */
START_TEST(gcl_2d) {
  const filmts_scheme sch[2] = {FILMTS_BDF2, FILMTS_BEULER};
  const char *name[2] = {"BDF2", "backward Euler"};
  for (int k = 0; k < 2; k++) {
    tm_ctx m;
    film_phys ph = {.eta = 0.2646, .S = 0, .hstar = 1e-9, .n = 3, .m = 2, .gap_mode = GAP_LINEAR, .h0 = 1e-6,
                    .V = 0, .P_ref = 1e5};
    double *x = m2_run(&m, &ph, 1, sch[k], 0);
    double scale = 12 * ph.eta * M2_A * (M_PI / M2_T) * M2_L * M2_L / (ph.h0 * ph.h0);
    printf("gcl_2d: %d %s steps on swinging nodes of a triangle film, uniform film at rest: max |P| = %.2e Pa "
           "= %.2e of the squeeze scale %.3g Pa (tolerance 1e-7)\n", m.steps, name[k], m.P_max, m.P_max / scale,
           scale);
    ck_assert(m.steps > 20);
    ck_assert_msg(m.P_max <= 1e-7 * scale, "P %.3e Pa", m.P_max);
    free(x);
    tm_free(&m);
  }
}
END_TEST

/* Moving nodes of a triangle film conserve the liquid: walls closing at
 * V = 0.2 um/s over the bump (the film from 1 um, 0.3 um at the bump, to
 * 0.8 and 0.1 um),
 * backward Euler (exact per step): the volume changes by the outflow
 * through the open side to 1e-10 of itself; back at their start (at rest)
 * the nodes carry the fixed nodes' film: P agrees with the fixed-node run's
 * to 2e-3 of its maximum (the lab frame's squeeze is quasi-static; the
 * moving run's last steps still sweep at O(dt) speed over the bump, the
 * advection's discretization error: measured 6.2e-4, and 1.1e-2 with the
 * sweep term left out). */
START_TEST(volume_moving_2d) {
  tm_ctx m, f;
  film_phys ph = {.eta = 0.2646, .S = 0, .hstar = 1e-9, .n = 3, .m = 2, .gap_mode = GAP_LINEAR, .h0 = 1e-6,
                  .V = 0.2e-6, .P_ref = 1e5};
  double *x = m2_run(&m, &ph, 1, FILMTS_BEULER, 0.7e-6);
  double V1 = film_volume(&m.fm, &ph, x), bal = (m.V0 - V1 - m.outflow) / m.V0;
  double *y = m2_run(&f, &ph, 0, FILMTS_BEULER, 0.7e-6);
  size_t n = m.n;
  double dev = 0, pm = 0;
  for (size_t i = 0; i < n; i++) dev = fmax(dev, fabs(x[n + i] - y[n + i])), pm = fmax(pm, fabs(y[n + i]));
  printf("volume_moving_2d: %d backward-Euler steps on swinging nodes: V0 = %.6e m^3, V1 = %.6e, outflow %.6e, "
         "imbalance %.2e (tolerance 1e-10); back at the start P against the fixed nodes' (%d steps) %.2e of max "
         "|P| = %.3g Pa (tolerance 2e-3)\n", m.steps, m.V0, V1, m.outflow, bal, f.steps, dev / pm, ph.P_ref * pm);
  ck_assert(V1 < 0.95 * m.V0);
  ck_assert_msg(fabs(bal) <= 1e-10, "volume imbalance %.3e", bal);
  ck_assert_msg(dev <= 2e-3 * pm, "P differs by %.3e of its maximum", dev / pm);
  free(x), free(y);
  tm_free(&m), tm_free(&f);
}
END_TEST

/* The soft squeeze of tri_ehl (walls closing from 3 to 0.5 um at 30 um/s,
 * the lens's P1 half-space operator as an H-matrix, matrix-free
 * Newton-Krylov), backward Euler, on a 45 degree sector of 200 um (16 um
 * triangles, 8 um within 100 um) whose nodes swing radially out and back,
 * r -> r + A sin^2(pi t / T) sin^2(pi r / 150 um) inside 150 um (A = 4 um:
 * the mirror planes' nodes stay on them, the arc stays), on each step's
 * chords; the operator is rebuilt at every geometry the solver asks for
 * (the nodes' positions at the residual's time). */
static void me_pos(const tm_ctx *m, double t, double *xy) {
  double s = m->moving ? 4e-6 * pow(sin(M_PI * t / m->T), 2) : 0;
  for (size_t i = 0; i < m->n; i++) {
    double x = m->x0[2 * i], y = m->x0[2 * i + 1], r = hypot(x, y);
    double f = r < 150e-6 && r > 0 ? 1 + s * pow(sin(M_PI * r / 150e-6), 2) / r : 1;
    xy[2 * i] = x * f, xy[2 * i + 1] = y * f;
  }
}

/* one run (moving or fixed nodes): h at the apex node, the force, the balance */
static void me_run(int moving, double *h0, double *F, double *bal, int *steps, int *builds) {
  tm_ctx m = {.moving = moving, .elastic = 1, .pos = me_pos};
  char msh[1200], err[4096];
  const char *od = getenv("WETAD_TEST_OUT");
  snprintf(msh, sizeof msh, "%s/film_sector_ehl_moving.msh", od && *od ? od : "build/test-out");
  mesh_sector ms = {.phi0 = 45, .R_out = 200e-6, .r_fine = 100e-6, .lc_fine = 8e-6, .lc_far = 16e-6};
  ck_assert_msg(mesh_film_sector(&ms, msh, &m.n, &m.x0, &m.nt, &m.tri, &m.dir, err, sizeof err) == 0, "%s", err);
  size_t n = m.n;
  film_phys ph = {.eta = 0.2646, .S = 0, .hstar = 1e-9, .n = 3, .m = 2, .gap_mode = GAP_LINEAR,
                  .h0 = 3e-6, .V = 30e-6, .P_ref = 1e4};
  double tend = 2.5e-6 / 30e-6;
  m.T = tend;
  filmts_opts o = {.t0 = 0, .t_end = tend, .dt0 = tend * 1e-3, .dt_min = 1e-12, .dt_max = tend / 20,
                   .rtol = 1e-4, .atol_h = 1e-12, .snes_rtol = 1e-10, .snes_atol = 1e-12, .scheme = FILMTS_BEULER};
  double *x = tm_run(&m, &ph, &o);
  size_t i0 = 0;
  for (size_t i = 0; i < n; i++)
    if (hypot(m.fm.g.x[2 * i], m.fm.g.x[2 * i + 1]) < hypot(m.fm.g.x[2 * i0], m.fm.g.x[2 * i0 + 1])) i0 = i;
  double *h = malloc(n * sizeof *h);
  film_thickness(&m.fm, x, ph.hstar, h);
  *h0 = h[i0];
  *F = 0;
  for (size_t j = 0; j < n; j++) *F += ph.P_ref * x[n + j] * 8 * m.fm.g.a[j];
  *bal = (m.V0 - film_volume(&m.fm, &ph, x) - m.outflow) / m.V0;
  *steps = m.steps, *builds = m.builds;
  free(h), free(x);
  tm_free(&m);
}

/* The matrix-free solve on moving nodes (the operator rebuilt at every
 * geometry, the near field's pattern with it): the volume changes by the
 * outflow to 1e-10 (backward Euler: exact per step), and back at their
 * start (at rest) the nodes carry the fixed nodes' film: h at the apex and
 * the force agree with the fixed-node run's to 2e-3.  The difference is
 * the two runs' backward-Euler error on their own steps: measured 5.9e-4 /
 * 7.0e-4 at rtol 1e-4 (71 and 45 steps), and on twice finer triangles 4.8e-4
 * / 6.5e-4 at rtol 1e-4, 2.5e-4 / 2.2e-4 at 1e-5. */
START_TEST(ehl_moving_mf) {
  double hm, Fm, bm, hf, Ff, bf;
  int sm, sf, km, kf;
  me_run(1, &hm, &Fm, &bm, &sm, &km);
  me_run(0, &hf, &Ff, &bf, &sf, &kf);
  printf("ehl_moving_mf: the soft squeeze on swinging nodes, matrix-free (%d steps, %d operator builds): volume "
         "imbalance %.2e (tolerance 1e-10); at the end h(0) %+.2e, F %+.2e against the fixed nodes' (%d steps; "
         "tolerance 2e-3)\n", sm, km, bm, hm / hf - 1, Fm / Ff - 1, sf);
  ck_assert_msg(fabs(bm) <= 1e-10, "volume imbalance %.3e", bm);
  ck_assert(fabs(bf) <= 1e-10);
  ck_assert(fabs(hm / hf - 1) <= 2e-3);
  ck_assert(fabs(Fm / Ff - 1) <= 2e-3);
}
END_TEST

/* the sector's gmsh mesh at lc (radius R) */
static void remap_mesh(double R, double lc, size_t *n, double **xy, size_t *nt, size_t **tri, unsigned char **outer) {
  char msh[1200], err[4096];
  const char *o = getenv("WETAD_TEST_OUT");
  snprintf(msh, sizeof msh, "%s/remap_%g_%g.msh", o && *o ? o : "build/test-out", R, lc);
  mesh_sector ms = {.phi0 = 90, .R_out = R, .r_fine = R, .lc_fine = lc, .lc_far = lc};
  ck_assert_msg(mesh_film_sector(&ms, msh, n, xy, nt, tri, outer, err, sizeof err) == 0, "%s", err);
}

/* f (on mesh a) to mesh c and back: the largest change at a's nodes, and
 * f's largest value in *fmax_ */
static double remap_round_trip(size_t nc, const double *xc, size_t ntc, const size_t *tc, size_t na,
                               const double *xa, size_t nta, const size_t *ta, const double *f, double *fmax_) {
  double *fc = malloc(nc * sizeof *fc), *fb = malloc(na * sizeof *fb), e = 0;
  char err[512];
  ck_assert(fc && fb);
  ck_assert_msg(film_remap(na, xa, nta, ta, f, nc, xc, ntc, tc, fc, NULL, err, sizeof err) == 0, "%s", err);
  ck_assert_msg(film_remap(nc, xc, ntc, tc, fc, na, xa, nta, ta, fb, NULL, err, sizeof err) == 0, "%s", err);
  *fmax_ = 0;
  for (size_t i = 0; i < na; i++) *fmax_ = fmax(*fmax_, f[i]), e = fmax(e, fabs(fb[i] - f[i]));
  free(fc), free(fb);
  return e / *fmax_;
}

/* sum of the dual areas times f (a third of each triangle to its corners) */
static double remap_volume(size_t nt, const double *xy, const size_t *tri, const double *f) {
  double v = 0;
  for (size_t t = 0; t < nt; t++) {
    const double *A = &xy[2 * tri[3 * t]], *B = &xy[2 * tri[3 * t + 1]], *C = &xy[2 * tri[3 * t + 2]];
    double a = 0.5 * fabs((B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]));
    for (int k = 0; k < 3; k++) v += a / 3 * f[tri[3 * t + k]];
  }
  return v;
}

static double remap_field(const double *x, int front) {
  double r = hypot(x[0], x[1]);
  return 50e-9 + 1e-6 * exp(-r * r / (40e-6 * 40e-6)) + (front ? 20e-9 * tanh((r - 50e-6) / 2e-6) : 0);
}

START_TEST(remap) {
  const double R = 100e-6;
  size_t na, nta, *ta, nc, ntc, *tc;
  double *xa, *xc;
  unsigned char *oa, *oc;
  remap_mesh(R, 4e-6, &na, &xa, &nta, &ta, &oa);
  remap_mesh(R, 3e-6, &nc, &xc, &ntc, &tc, &oc);
  /* (a) the same mesh, interior nodes moved: the shortest edge at each node */
  double *emin = malloc(na * sizeof *emin), *xb = malloc(2 * na * sizeof *xb);
  ck_assert(emin && xb);
  for (size_t i = 0; i < na; i++) emin[i] = INFINITY;
  for (size_t t = 0; t < nta; t++)
    for (int k = 0; k < 3; k++) {
      size_t a = ta[3 * t + k], b = ta[3 * t + (k + 1) % 3];
      double l = hypot(xa[2 * a] - xa[2 * b], xa[2 * a + 1] - xa[2 * b + 1]);
      emin[a] = fmin(emin[a], l), emin[b] = fmin(emin[b], l);
    }
  srand(5);
  memcpy(xb, xa, 2 * na * sizeof *xb);
  for (size_t i = 0; i < na; i++) {
    double x = xa[2 * i], y = xa[2 * i + 1];
    if (oa[i] || fabs(x) <= 1e-12 || fabs(y) <= 1e-12 || hypot(x, y) >= R * (1 - 1e-9)) continue;
    double ang = 2 * M_PI * rand() / RAND_MAX, d = 0.3 * emin[i] * rand() / RAND_MAX;
    xb[2 * i] += d * cos(ang), xb[2 * i + 1] += d * sin(ang);
  }
  for (size_t t = 0; t < nta; t++) { /* every triangle keeps its orientation */
    const size_t *v = &ta[3 * t];
    double sa = (xa[2 * v[1]] - xa[2 * v[0]]) * (xa[2 * v[2] + 1] - xa[2 * v[0] + 1]) -
                (xa[2 * v[1] + 1] - xa[2 * v[0] + 1]) * (xa[2 * v[2]] - xa[2 * v[0]]);
    double sb = (xb[2 * v[1]] - xb[2 * v[0]]) * (xb[2 * v[2] + 1] - xb[2 * v[0] + 1]) -
                (xb[2 * v[1] + 1] - xb[2 * v[0] + 1]) * (xb[2 * v[2]] - xb[2 * v[0]]);
    ck_assert(sa * sb > 0);
  }
  double *fa = malloc(na * sizeof *fa), *fb = malloc(na * sizeof *fb), *fc = malloc(nc * sizeof *fc);
  ck_assert(fa && fb && fc);
  for (size_t i = 0; i < na; i++) fa[i] = remap_field(&xa[2 * i], 1);
  char err[512];
  double unc_b, unc_c, area = 0;
  double *one = malloc(na * sizeof *one);
  ck_assert(one);
  for (size_t i = 0; i < na; i++) one[i] = 1;
  area = remap_volume(nta, xa, ta, one);
  ck_assert_msg(film_remap(na, xa, nta, ta, fa, na, xb, nta, ta, fb, &unc_b, err, sizeof err) == 0, "%s", err);
  double va = remap_volume(nta, xa, ta, fa), vb = remap_volume(nta, xb, ta, fb), ea = fabs(vb / va - 1);
  /* (b) a smooth field there and back through the 3 um mesh, and the same at half the spacings */
  for (size_t i = 0; i < na; i++) fa[i] = remap_field(&xa[2 * i], 0);
  ck_assert_msg(film_remap(na, xa, nta, ta, fa, nc, xc, ntc, tc, fc, &unc_c, err, sizeof err) == 0, "%s", err);
  double fmax_ = 0, e1 = remap_round_trip(nc, xc, ntc, tc, na, xa, nta, ta, fa, &fmax_);
  double e2;
  {
    size_t n2, nt2, *t2, n3, nt3, *t3;
    double *x2, *x3, f2max = 0;
    unsigned char *o2, *o3;
    remap_mesh(R, 2e-6, &n2, &x2, &nt2, &t2, &o2);
    remap_mesh(R, 1.5e-6, &n3, &x3, &nt3, &t3, &o3);
    double *f2 = malloc(n2 * sizeof *f2);
    ck_assert(f2);
    for (size_t i = 0; i < n2; i++) f2[i] = remap_field(&x2[2 * i], 0);
    e2 = remap_round_trip(n3, x3, nt3, t3, n2, x2, nt2, t2, f2, &f2max);
    free(f2), free(x2), free(t2), free(o2), free(x3), free(t3), free(o3);
  }
  /* (c) the volume through the differently polygonised arc */
  double vsa = remap_volume(nta, xa, ta, fa), vc = remap_volume(ntc, xc, tc, fc);
  printf("remap: %zu -> %zu nodes (interior moved): volume kept to %.2e (tolerance 1e-12), uncovered %.2e of the "
         "area; smooth field to a 3/4-spacing mesh and back: %.2e of its largest at 4 um, %.2e at 2 um (tolerance "
         "1e-2, ratio %.1f > 2.5); through the other arc the volume changes by %.2e, the uncovered area %.2e of the "
         "whole times the largest value %.2e\n", na, na, ea, unc_b / area, e1, e2, e1 / e2, fabs(vc - vsa) / vsa,
         unc_c / area, unc_c * fmax_ / vsa);
  ck_assert(ea <= 1e-12);
  ck_assert(unc_b <= 1e-12 * area);
  ck_assert(e1 <= 1e-2 && e2 <= 1e-2 && e1 > 2.5 * e2);
  ck_assert(fabs(vc - vsa) <= unc_c * fmax_ + 1e-12 * vsa);
  free(emin), free(xb), free(fa), free(fb), free(fc), free(one);
  free(xa), free(ta), free(oa), free(xc), free(tc), free(oc);
}
END_TEST

/* A mesh with a line band (film/band.h): a band round a circle from mirror
 * to mirror (kind 0), round a half circle about a point of the mirror plane
 * (kind 1) and round a closed circle in the whole disc (kind 2), glued into
 * gmsh's mesh of the rest.  Checks, each exact up to round-off on a valid
 * conforming mesh: every cotangent weight >= 0 to round-off (1e-12 of the
 * largest: the glue and the Delaunay diagonals, whose weight on a circle is
 * exactly zero), the triangles' areas sum to gmsh's own mesh's
 * (no gap, no overlap; 1e-12), the discrete Laplacian of a linear field
 * vanishes at every interior node (1e-9 of its terms), the band's line
 * layer lies on the circle (chords at the tangential spacing: within
 * dt^2 / (8 rho)), and a field remapped from gmsh's own mesh keeps its
 * volume (1e-12). */
/* the distance from p to the polyline q (n points, closed or not) */
static double polyline_dist(const double *p, const double *q, size_t n, int closed) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < n + (closed ? 1 : 0); i++) {
    const double *a = q + 2 * i, *c = q + 2 * ((i + 1) % n);
    double ex = c[0] - a[0], ey = c[1] - a[1], L2 = ex * ex + ey * ey;
    double u = L2 > 0 ? ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / L2 : 0;
    u = u < 0 ? 0 : u > 1 ? 1 : u;
    best = fmin(best, hypot(p[0] - a[0] - u * ex, p[1] - a[1] - u * ey));
  }
  return best;
}

/* a band's line: round a circle (curve NULL: band_build from the radius
 * rho0 about (cx, cy)) or round the curve's points (band_build_curve, the
 * exact line being the curve itself, sampled finely, its deviation
 * tolerance tol) */
typedef struct {
  int kind;
  double phi0, cx, cy, rho0;
  const double *curve;
  size_t ncurve;
  double tol;
  const char *tag;
} band_spec;

static void band_case_spec(const band_spec *sp) {
  int kind = sp->kind;
  double phi0 = sp->phi0, cx = sp->cx, cy = sp->cy, rho0 = sp->rho0;
  const char *tag = sp->tag;
  char msh[1200], err[4096];
  const char *od = getenv("WETAD_TEST_OUT");
  double R = 100e-6;
  mesh_sector ms = {.phi0 = phi0, .R_out = R, .r_fine = R, .lc_fine = 4e-6, .lc_far = 8e-6};
  size_t nray = 181;
  double rho[181], psi1 = kind == 0 ? phi0 * M_PI / 180 : M_PI;
  for (size_t i = 0; i < nray; i++) rho[i] = rho0;
  band_opts bo = {.delta = 0.05e-6, .w_in = 0.5e-6, .w_out = 0.5e-6, .dt = 0.5e-6, .grow = 1.25};
  band b;
  if (sp->curve)
    ck_assert_msg(band_build_curve(kind, sp->curve, sp->ncurve, phi0 * M_PI / 180, 0.95 * R, &bo, &b, err,
                                   sizeof err) == 0, "%s: %s", tag, err);
  else
    ck_assert_msg(band_build(kind, cx, cy, rho, nray, 0, psi1, phi0 * M_PI / 180, 0.95 * R, &bo, &b, err,
                             sizeof err) == 0, "%s", err);
  snprintf(msh, sizeof msh, "%s/band_%s.msh", od && *od ? od : "build/test-out", tag);
  size_t n, nt, *tri, n0, nt0, *tri0;
  double *xy, *xy0;
  unsigned char *outer, *outer0;
  ck_assert_msg(band_mesh(&b, &ms, msh, &n, &xy, &nt, &tri, &outer, NULL, err, sizeof err) == 0, "%s", err);
  snprintf(msh, sizeof msh, "%s/band_%s_plain.msh", od && *od ? od : "build/test-out", tag);
  ck_assert_msg(mesh_film_sector(&ms, msh, &n0, &xy0, &nt0, &tri0, &outer0, err, sizeof err) == 0, "%s", err);
  /* (a) the weights */
  double *z = calloc(n, sizeof *z);
  film_mesh fm;
  size_t neg;
  ck_assert(z && film_mesh_tri(&fm, n, xy, nt, tri, outer, z, z, &neg) == 0);
  /* the Delaunay diagonal of a cyclic trapezoid has weight zero: count
   * only weights negative beyond round-off (1e-12 of the largest) */
  double wmax = 0;
  for (size_t e = 0; e < fm.g.ne; e++) wmax = fmax(wmax, fabs(fm.g.w[e]));
  neg = 0;
  for (size_t e = 0; e < fm.g.ne; e++) neg += fm.g.w[e] < -1e-12 * wmax;
  /* (b) the area */
  double *one = malloc((n > n0 ? n : n0) * sizeof *one);
  ck_assert(one);
  for (size_t i = 0; i < (n > n0 ? n : n0); i++) one[i] = 1;
  double A = remap_volume(nt, xy, tri, one), A0 = remap_volume(nt0, xy0, tri0, one);
  free(one);
  /* (c) the Laplacian of f = 3 x - 2 y at the interior nodes */
  double *lap = calloc(n, sizeof *lap), *mag = calloc(n, sizeof *mag), lmax = 0;
  ck_assert(lap && mag);
  for (size_t e = 0; e < fm.g.ne; e++) {
    size_t a = fm.g.e[2 * e], c = fm.g.e[2 * e + 1];
    double df = 3 * (xy[2 * c] - xy[2 * a]) - 2 * (xy[2 * c + 1] - xy[2 * a + 1]);
    lap[a] += fm.g.w[e] * df, lap[c] -= fm.g.w[e] * df;
    mag[a] += fabs(fm.g.w[e] * df), mag[c] += fabs(fm.g.w[e] * df);
  }
  /* interior: off the mirror planes and the arc */
  for (size_t i = 0; i < n; i++) {
    double r = hypot(xy[2 * i], xy[2 * i + 1]), ph = atan2(xy[2 * i + 1], xy[2 * i]);
    int bnd = outer[i] || r < 1e-12 ||
              (phi0 < 360 && (fabs(xy[2 * i + 1]) < 1e-12 * R || fabs(ph - phi0 * M_PI / 180) < 1e-9));
    if (!bnd && mag[i] > 0) lmax = fmax(lmax, fabs(lap[i]) / mag[i]);
  }
  /* (d) the line layer on the circle (the curve) */
  double dev = 0;
  for (size_t j = 0; j < b.np; j++) {
    const double *p = b.xy + 2 * (j * b.nl + b.kline);
    dev = fmax(dev, sp->curve ? polyline_dist(p, sp->curve, sp->ncurve, kind == 2)
                              : fabs(hypot(p[0] - cx, p[1] - cy) - rho0));
  }
  double chord = sp->curve ? sp->tol : bo.dt * bo.dt / (8 * rho0);
  /* (e) a field from gmsh's own mesh to the banded one */
  double *f0 = malloc(n0 * sizeof *f0), *f1 = malloc(n * sizeof *f1), unc;
  ck_assert(f0 && f1);
  for (size_t i = 0; i < n0; i++) f0[i] = 1 + 0.5 * sin(xy0[2 * i] / 13e-6) * cos(xy0[2 * i + 1] / 7e-6);
  ck_assert_msg(film_remap(n0, xy0, nt0, tri0, f0, n, xy, nt, tri, f1, &unc, err, sizeof err) == 0, "%s", err);
  double v0 = remap_volume(nt0, xy0, tri0, f0), v1 = remap_volume(nt, xy, tri, f1);
  printf("band %s: %zu band nodes (%zu rungs x %zu layers), %zu nodes in all (%zu without the band); negative "
         "weights %zu; area %.2e of gmsh's; Laplacian of a linear field %.2e; line layer off its line by %.2e um "
         "(tolerance %.2e um); remapped volume %.2e (uncovered %.2e)\n", tag, b.np * b.nl, b.np, b.nl, n, n0, neg,
         fabs(A / A0 - 1), lmax, dev * 1e6, chord * 1e6, fabs(v1 / v0 - 1), unc / A0);
  ck_assert(neg == 0);
  ck_assert(fabs(A / A0 - 1) <= 1e-12);
  ck_assert(lmax <= 1e-9);
  ck_assert(dev <= chord * 1.01 + 1e-15);
  ck_assert(fabs(v1 / v0 - 1) <= 1e-12);
  film_mesh_free(&fm);
  band_free(&b);
  free(z), free(lap), free(mag), free(f0), free(f1);
  free(xy), free(tri), free(outer), free(xy0), free(tri0), free(outer0);
}

static void band_case(int kind, double phi0, double cx, double cy, double rho0, const char *tag) {
  band_spec sp = {.kind = kind, .phi0 = phi0, .cx = cx, .cy = cy, .rho0 = rho0, .tag = tag};
  band_case_spec(&sp);
}

/* band_build_curve: (a) the circles of band_case given as points (every
 * 20 nm, counter-clockwise round the dry disc), the line layer within the
 * chords dt^2 / (8 rho) of the circle (a circle is its own low-pass: one
 * Fourier mode); (b) a crescent that no centre sees star-shaped, the dry
 * band rc - w < r < rc + w about the apex from the mirror plane phi = 0 to
 * phi = 60 deg closed by a half disc of radius w (rc = 60 um, w = 6 um, on
 * the 90 degree sector), the line layer within the chords plus the
 * low-pass's smoothing of the curvature's jumps, (lam / 2 pi)^2 / w (lam =
 * 8 dt the shortest wavelength kept), of the crescent; each band glued
 * into gmsh's mesh with band_case's checks (weights, area, Laplacian,
 * remapped volume). */
static void band_curves(void) {
  const double ds = 20e-9, dt = 0.5e-6, lam = 8 * dt;
  /* (a) */
  for (int c = 0; c < 2; c++) {
    double cx = c ? 30e-6 : 60e-6, cy = c ? 20e-6 : 0, rho0 = c ? 12e-6 : 15e-6;
    size_t n = (size_t)ceil((c ? 2 : 1) * M_PI * rho0 / ds) + (c ? 0 : 1);
    double *p = malloc(2 * n * sizeof *p);
    ck_assert(p);
    for (size_t i = 0; i < n; i++) {
      double a = c ? 2 * M_PI * (double)i / (double)n : M_PI * (double)i / (double)(n - 1);
      p[2 * i] = cx + rho0 * cos(a), p[2 * i + 1] = c ? cy + rho0 * sin(a) : (i + 1 < n && i ? rho0 * sin(a) : 0);
    }
    band_spec sp = {.kind = c ? 2 : 1, .phi0 = c ? 360 : 90, .curve = p, .ncurve = n,
                    .tol = 1.01 * dt * dt / (8 * rho0), .tag = c ? "curve_closed" : "curve_mirror"};
    band_case_spec(&sp);
    free(p);
  }
  /* (b) counter-clockwise round the dry crescent: out along r = rc + w, the
   * cap, back along r = rc - w */
  const double rc = 60e-6, w = 6e-6, pa = M_PI / 3;
  size_t n1 = (size_t)ceil((rc + w) * pa / ds), n2 = (size_t)ceil(M_PI * w / ds), n3 = (size_t)ceil((rc - w) * pa / ds);
  size_t n = n1 + n2 + n3 + 1, k = 0;
  double *p = malloc(2 * n * sizeof *p);
  ck_assert(p);
  for (size_t i = 0; i < n1; i++, k++) {
    double a = pa * (double)i / (double)n1;
    p[2 * k] = (rc + w) * cos(a), p[2 * k + 1] = i ? (rc + w) * sin(a) : 0;
  }
  for (size_t i = 0; i < n2; i++, k++) { /* the cap about (rc cos pa, rc sin pa), from outside round to inside */
    double a = pa + M_PI * (double)i / (double)n2;
    p[2 * k] = rc * cos(pa) + w * cos(a), p[2 * k + 1] = rc * sin(pa) + w * sin(a);
  }
  for (size_t i = 0; i <= n3; i++, k++) {
    double a = pa * (1 - (double)i / (double)n3);
    p[2 * k] = (rc - w) * cos(a), p[2 * k + 1] = i < n3 ? (rc - w) * sin(a) : 0;
  }
  ck_assert_uint_eq(k, n);
  double tol = dt * dt / (8 * w) + pow(lam / (2 * M_PI), 2) / w;
  band_spec sp = {.kind = 1, .phi0 = 90, .curve = p, .ncurve = n, .tol = tol, .tag = "crescent"};
  band_case_spec(&sp);
  free(p);
  /* (c) a young spot's line shorter than the filter's wavelength: a half
   * circle of R = 73 nm on the mirror plane (its unfolded length 0.46 um)
   * filtered at lam = 0.75 um keeps its fundamental, the circle itself
   * (without it the line was its centroid, and the band round it folded):
   * every point within 2e-3 R of the circle (the 64 samples' chords:
   * (2 pi / 64)^2 / 8 = 1.2e-3 R) */
  const double R = 73e-9, xc = 123e-6;
  const size_t nc = 33;
  double pc[2 * 33], *ln = NULL, worst = 0;
  size_t nln = 0;
  for (size_t i = 0; i < nc; i++) {
    double a = M_PI * (double)i / (double)(nc - 1);
    pc[2 * i] = xc + R * cos(a), pc[2 * i + 1] = i && i + 1 < nc ? R * sin(a) : 0;
  }
  ck_assert(band_curve_line(1, pc, nc, 12e-9, 0.75e-6, &ln, &nln) == 0 && nln >= 3);
  for (size_t j = 0; j < nln; j++) worst = fmax(worst, fabs(hypot(ln[2 * j] - xc, ln[2 * j + 1]) - R));
  printf("band young_spot: %zu points round a %.0f nm half circle, the filtered line within %.2e R of it (tolerance "
         "2e-3 R)\n", nln, R * 1e9, worst / R);
  ck_assert_msg(worst <= 2e-3 * R, "the filtered line is %.3g R off the circle", worst / R);
  free(ln);
}

/* the operator on the second mesh (normal and tangential), its blocks
 * between the nodes beyond r_split taken from the first mesh's
 * (surfop_trisurf_part), equals the one built whole: products to 1e-8 of
 * their largest value (each compressed block is accurate to 1e-9, eps, and
 * the two differ in their clusters' blocks only), with most of the blocks
 * taken; and with the fixed nodes flagged differently on the two meshes
 * none is taken and the products are the same */
static void split_operator(const size_t *n, double *const *xy, const size_t *nt, size_t *const *tri,
                           unsigned char *const *outer) {
  char err[4096];
  film_mesh fm[2];
  unsigned char *fx[2];
  for (int m = 0; m < 2; m++) {
    double *z = calloc(n[m], sizeof *z);
    fx[m] = malloc(n[m]);
    ck_assert(z && fx[m] && film_mesh_tri(&fm[m], n[m], xy[m], nt[m], tri[m], outer[m], z, z, NULL) == 0);
    for (size_t i = 0; i < n[m]; i++) fx[m][i] = hypot(xy[m][2 * i], xy[m][2 * i + 1]) > 6e-6 * (1 + 1e-9);
    free(z);
  }
  double Y = 1.365e6, nu = 0.49, *q = malloc(n[1] * sizeof *q);
  size_t ne = fm[1].g.ne;
  for (size_t i = 0; i < n[1]; i++) q[i] = exp(-pow(hypot(xy[1][2 * i], xy[1][2 * i + 1]) / 50e-6, 2));
  hmat_stats sc;
  surfop *C = surfop_trisurf(n[1], xy[1], nt[1], tri[1], 4, Y, nu, ne, fm[1].g.e, NULL, &sc, err, sizeof err);
  ck_assert_msg(C != NULL, "%s", err);
  double *u[2], *v[2];
  for (int k = 0; k < 2; k++) u[k] = malloc(n[1] * sizeof *u[k]), v[k] = malloc(ne * sizeof *v[k]);
  C->apply(C, q, u[1]), C->apply_t(C, q, v[1]);
  /* trial 1 (the normal matrix alone): the first mesh's nodes flagged fixed
   * beyond 8 um, so that its fixed set is not the second's */
  for (int trial = 0; trial < 2; trial++) {
    if (trial == 1)
      for (size_t i = 0; i < n[0]; i++) fx[0][i] = hypot(xy[0][2 * i], xy[0][2 * i + 1]) > 8e-6;
    size_t e0 = trial ? 0 : fm[0].g.ne, e1 = trial ? 0 : ne;
    hmat_stats st;
    surfop *A = surfop_trisurf_part(n[0], xy[0], nt[0], tri[0], 4, Y, nu, e0, fm[0].g.e, NULL, fx[0], NULL, NULL, err,
                                    sizeof err);
    ck_assert_msg(A != NULL, "%s", err);
    surfop *B = surfop_trisurf_part(n[1], xy[1], nt[1], tri[1], 4, Y, nu, e1, fm[1].g.e, NULL, fx[1], A, &st, err,
                                    sizeof err);
    ck_assert_msg(B != NULL, "%s", err);
    surfop_free(A);
    B->apply(B, q, u[0]);
    if (e1) B->apply_t(B, q, v[0]);
    double du = 0, mu = 0, dv = 0, mv = 0;
    for (size_t i = 0; i < n[1]; i++) du = fmax(du, fabs(u[0][i] - u[1][i])), mu = fmax(mu, fabs(u[1][i]));
    for (size_t i = 0; e1 && i < ne; i++) dv = fmax(dv, fabs(v[0][i] - v[1][i])), mv = fmax(mv, fabs(v[1][i]));
    printf("band split operator (%s): %zu blocks taken from the first mesh's (the whole build: %zu a matrix); "
           "products against the whole build's: normal %.2e, tangential %.2e of their largest (tolerance 1e-8)\n",
           trial ? "fixed sets differ" : "fixed sets equal", st.reused_blocks, sc.dense_blocks + sc.lowrank_blocks,
           du / mu, e1 ? dv / mv : 0.0);
    ck_assert(trial ? st.reused_blocks == 0 : st.reused_blocks > 0);
    ck_assert(du <= 1e-8 * mu && dv <= 1e-8 * mv);
    surfop_free(B);
  }
  for (int k = 0; k < 2; k++) free(u[k]), free(v[k]);
  surfop_free(C);
  for (int m = 0; m < 2; m++) film_mesh_free(&fm[m]), free(fx[m]);
  free(q);
}

/* r_split: two band meshes round lines 0.5 um apart keep every node beyond
 * r_split where it was (exactly), and the cell transfer between them
 * (film_remap_cells) leaves a field there as it was (1e-13) while keeping
 * the total (1e-12) */
static void band_split(void) {
  char msh[1200], err[4096];
  const char *od = getenv("WETAD_TEST_OUT");
  mesh_sector ms = {.phi0 = 45, .R_out = 200e-6, .r_fine = 6e-6, .lc_fine = 1e-6, .lc_far = 20e-6, .r_rim = 120e-6,
                    .w_rim = 12e-6, .lc_rim = 4e-6, .r_split = 6e-6};
  size_t n[2], nt[2], *tri[2];
  double *xy[2];
  unsigned char *outer[2];
  for (int m = 0; m < 2; m++) {
    double rho[181];
    for (int i = 0; i < 181; i++) rho[i] = (3 + 0.5 * m) * 1e-6;
    band_opts bo = {.delta = 40e-9, .w_in = 0.5e-6, .w_out = 0.5e-6, .dt = 0.15e-6, .grow = 1.25, .lam = 4e-6};
    band b;
    ck_assert_msg(band_build(0, 0, 0, rho, 181, 0, M_PI / 4, M_PI / 4, 5.8e-6, &bo, &b, err, sizeof err) == 0, "%s", err);
    snprintf(msh, sizeof msh, "%s/band_split%d.msh", od && *od ? od : "build/test-out", m);
    ck_assert_msg(band_mesh(&b, &ms, msh, &n[m], &xy[m], &nt[m], &tri[m], &outer[m], NULL, err, sizeof err) == 0, "%s", err);
    band_free(&b);
  }
  size_t out0 = 0, same = 0;
  for (size_t i = 0; i < n[0]; i++) {
    if (!(hypot(xy[0][2 * i], xy[0][2 * i + 1]) > 6.001e-6)) continue;
    out0++;
    for (size_t j = 0; j < n[1]; j++)
      if (xy[0][2 * i] == xy[1][2 * j] && xy[0][2 * i + 1] == xy[1][2 * j + 1]) {
        same++;
        break;
      }
  }
  double *f0 = malloc(n[0] * sizeof *f0), *f1 = malloc(n[1] * sizeof *f1), *one = malloc(n[0] * sizeof *one);
  ck_assert(f0 && f1 && one);
  for (size_t i = 0; i < n[0]; i++) f0[i] = 1 + 0.5 * sin(xy[0][2 * i] / 13e-6) * cos(xy[0][2 * i + 1] / 7e-6), one[i] = 1;
  ck_assert_msg(film_remap_cells(n[0], xy[0], nt[0], tri[0], f0, n[1], xy[1], nt[1], tri[1], f1, NULL, err, sizeof err) == 0,
                "%s", err);
  double v0 = remap_volume(nt[0], xy[0], tri[0], f0), v1 = remap_volume(nt[1], xy[1], tri[1], f1), dmax = 0;
  /* nodes beyond the split whose cells lie wholly beyond it (off the split arc's ring) */
  for (size_t i = 0; i < n[0]; i++) {
    if (!(hypot(xy[0][2 * i], xy[0][2 * i + 1]) > 8e-6)) continue;
    for (size_t j = 0; j < n[1]; j++)
      if (xy[0][2 * i] == xy[1][2 * j] && xy[0][2 * i + 1] == xy[1][2 * j + 1]) {
        dmax = fmax(dmax, fabs(f1[j] - f0[i]));
        break;
      }
  }
  printf("band split: %zu of %zu nodes beyond r_split in the same place after the line moved 0.5 um; the cell "
         "transfer keeps the total to %.2e (tolerance 1e-12) and the field beyond 8 um to %.2e (tolerance 1e-13)\n",
         same, out0, fabs(v1 / v0 - 1), dmax);
  ck_assert(out0 > 100 && same == out0);
  ck_assert(fabs(v1 / v0 - 1) <= 1e-12);
  ck_assert(dmax <= 1e-13); /* round-off of the clipped areas' sums (values ~1.5) */
  split_operator(n, xy, nt, tri, outer);
  free(f0), free(f1), free(one);
  for (int m = 0; m < 2; m++) free(xy[m]), free(tri[m]), free(outer[m]);
}

/* a band mesh round a circular line of radius rl, layers delta apart in a
 * core of 0.5 um to either side (band_split's sector) */
static void fv_mesh(double rl, double delta, int tag, size_t *n, double **xy, size_t *nt, size_t **tri) {
  char msh[1200], err[4096];
  const char *od = getenv("WETAD_TEST_OUT");
  mesh_sector ms = {.phi0 = 45, .R_out = 200e-6, .r_fine = 6e-6, .lc_fine = 1e-6, .lc_far = 20e-6, .r_rim = 120e-6,
                    .w_rim = 12e-6, .lc_rim = 4e-6, .r_split = 6e-6};
  double rho[181];
  for (int i = 0; i < 181; i++) rho[i] = rl;
  band_opts bo = {.delta = delta, .w_in = 0.5e-6, .w_out = 0.5e-6, .dt = 0.15e-6, .grow = 1.25, .lam = 4e-6};
  band b;
  unsigned char *outer;
  ck_assert_msg(band_build(0, 0, 0, rho, 181, 0, M_PI / 4, M_PI / 4, 5.8e-6, &bo, &b, err, sizeof err) == 0, "%s", err);
  snprintf(msh, sizeof msh, "%s/remap_fv%d.msh", od && *od ? od : "build/test-out", tag);
  ck_assert_msg(band_mesh(&b, &ms, msh, n, xy, nt, tri, &outer, NULL, err, sizeof err) == 0, "%s", err);
  band_free(&b);
  free(outer);
}

/* a contact line's front on the film's scale: x = h / h* from 1 (dry) to
 * 11 across w */
static double fv_front(double r, double w) { return 1 + 5 * (1 + tanh((r - 3e-6) / w)); }

/* the second-order transfer (film_remap_fv) against the first-order cell
 * transfer (film_remap_cells) on a front 2 delta wide (the contact line's
 * cohesive zone l resolved at delta = l/2), moved back and forth ten times
 * between two band meshes whose layers are offset by half a layer (the
 * worst case for a cell transfer); at delta = 40 nm and 20 nm, the front's
 * width 80 nm.  Asserted: onto the same mesh it is the identity (1e-11 of
 * the field: the clipped areas' round-off, ~1e-14 for cells 40 nm wide 3 um
 * from the origin, times the front's rise of 2.3 a cell); it keeps the volume over the twenty transfers to 1e-12 (and
 * the cell transfer too); its error after them is below a fifth of the
 * cell transfer's at delta = 40 nm; and halving delta divides it by more
 * than 4 (better than second order; the cell transfer's error falls by
 * about 2: first order) */
START_TEST(remap_fv_test) {
  char err[1024];
  double e[2][2], vol[2][2], ident = 0, ident_c = 0;
  for (int g = 0; g < 2; g++) {
    double delta = g ? 20e-9 : 40e-9, w = 80e-9;
    size_t n[2], nt[2], *tri[2];
    double *xy[2];
    for (int m = 0; m < 2; m++) fv_mesh(3e-6 + 0.5 * m * delta, delta, 2 * g + m, &n[m], &xy[m], &nt[m], &tri[m]);
    double *f0 = malloc(n[0] * sizeof *f0), *fa = malloc(n[0] * sizeof *fa), *fb = malloc(n[1] * sizeof *fb);
    ck_assert(f0 && fa && fb);
    for (size_t i = 0; i < n[0]; i++) f0[i] = fv_front(hypot(xy[0][2 * i], xy[0][2 * i + 1]), w);
    double v0 = remap_volume(nt[0], xy[0], tri[0], f0);
    if (g == 0) {
      double th;
      ck_assert_msg(film_remap_fv(n[0], xy[0], nt[0], tri[0], f0, n[0], xy[0], nt[0], tri[0], 0.5, fa, &th, NULL, err,
                                  sizeof err) == 0, "%s", err);
      for (size_t i = 0; i < n[0]; i++) ident = fmax(ident, fabs(fa[i] - f0[i]) / 11);
      ck_assert_msg(film_remap_cells(n[0], xy[0], nt[0], tri[0], f0, n[0], xy[0], nt[0], tri[0], fa, NULL, err,
                                     sizeof err) == 0, "%s", err);
      for (size_t i = 0; i < n[0]; i++) ident_c = fmax(ident_c, fabs(fa[i] - f0[i]) / 11);
    }
    for (int k = 0; k < 2; k++) { /* 0: cells, 1: fv */
      memcpy(fa, f0, n[0] * sizeof *fa);
      for (int it = 0; it < 10; it++) {
        double th;
        if (k) {
          ck_assert_msg(film_remap_fv(n[0], xy[0], nt[0], tri[0], fa, n[1], xy[1], nt[1], tri[1], 0.5, fb, &th, NULL, err,
                                      sizeof err) == 0, "%s", err);
          ck_assert_msg(film_remap_fv(n[1], xy[1], nt[1], tri[1], fb, n[0], xy[0], nt[0], tri[0], 0.5, fa, &th, NULL, err,
                                      sizeof err) == 0, "%s", err);
        } else {
          ck_assert_msg(film_remap_cells(n[0], xy[0], nt[0], tri[0], fa, n[1], xy[1], nt[1], tri[1], fb, NULL, err,
                                         sizeof err) == 0, "%s", err);
          ck_assert_msg(film_remap_cells(n[1], xy[1], nt[1], tri[1], fb, n[0], xy[0], nt[0], tri[0], fa, NULL, err,
                                         sizeof err) == 0, "%s", err);
        }
      }
      double em = 0;
      for (size_t i = 0; i < n[0]; i++) em = fmax(em, fabs(fa[i] - f0[i]) / 11);
      e[g][k] = em;
      vol[g][k] = fabs(remap_volume(nt[0], xy[0], tri[0], fa) / v0 - 1);
    }
    free(f0), free(fa), free(fb);
    for (int m = 0; m < 2; m++) free(xy[m]), free(tri[m]);
  }
  printf("remap_fv: a front 80 nm wide, ten round trips between layers offset by half a layer: error (of the front's "
         "rise) at delta 40 nm: cells %.3e, fv %.3e (ratio %.3f, tolerance 0.2); at 20 nm: cells %.3e, fv %.3e; "
         "halving delta divides it by %.2f (cells) and %.2f (fv, tolerance > 4); volume %.1e / %.1e / %.1e / %.1e "
         "(tolerance 1e-12); onto the same mesh %.1e (tolerance 1e-11; the cell transfer's %.1e)\n",
         e[0][0], e[0][1], e[0][1] / e[0][0], e[1][0], e[1][1], e[0][0] / e[1][0], e[0][1] / e[1][1], vol[0][0],
         vol[0][1], vol[1][0], vol[1][1], ident, ident_c);
  ck_assert(ident <= 1e-11);
  for (int g = 0; g < 2; g++)
    for (int k = 0; k < 2; k++) ck_assert(vol[g][k] <= 1e-12);
  ck_assert(e[0][1] < 0.2 * e[0][0]);
  ck_assert(e[0][1] > 4 * e[1][1]);
}
END_TEST

/* The co-moving band's motion (band_move): round the apex of a 90 degree
 * sector (the band of band_case "apex", a 20 um line), every rung's line
 * moved along its normal by d_j = D (1 + 0.3 cos 2 psi_j): the first and
 * last layers (the seam with gmsh's triangles) stay bit for bit; the
 * core's nodes move by exactly d_j n_j (to 1e-12 of the line's radius);
 * no triangle of the band turns over or loses more than 90% of its area;
 * the end rungs stay on their mirror planes (to 1e-12 of the radius);
 * d = 0 is the identity; a d longer than the blend allows (6 um against
 * the ~3 um of growing layers beyond the 0.5 um core) is refused. */
static void band_move_check(void) {
  size_t nray = 181;
  double rho[181], phi0 = M_PI / 2, rho0 = 20e-6;
  for (size_t i = 0; i < nray; i++) rho[i] = rho0;
  band_opts bo = {.delta = 0.05e-6, .w_in = 0.5e-6, .w_out = 0.5e-6, .dt = 0.5e-6, .grow = 1.25};
  band b;
  char err[512];
  ck_assert_msg(band_build(0, 0, 0, rho, nray, 0, phi0, phi0, 95e-6, &bo, &b, err, sizeof err) == 0, "%s", err);
  size_t np = b.np, nl = b.nl, N = np * nl;
  double *d = malloc(np * sizeof *d), *xy = malloc(2 * N * sizeof *xy);
  ck_assert(d && xy);
  for (size_t j = 0; j < np; j++) d[j] = 0;
  ck_assert(band_move(&b, d, xy) == 0);
  ck_assert(memcmp(xy, b.xy, 2 * N * sizeof *xy) == 0);
  const double D = 0.8e-6;
  for (size_t j = 0; j < np; j++) d[j] = D * (1 + 0.3 * cos(2 * atan2(b.line[2 * j + 1], b.line[2 * j])));
  ck_assert(band_move(&b, d, xy) == 0);
  double seam = 0, core = 0, mirror = 0, amin = INFINITY;
  for (size_t j = 0; j < np; j++)
    for (size_t k = 0; k < nl; k++) {
      const double *p = xy + 2 * (j * nl + k), *q = b.xy + 2 * (j * nl + k);
      if (k == 0 || k + 1 == nl) seam = fmax(seam, fabs(p[0] - q[0]) + fabs(p[1] - q[1]));
      if (b.s[k] >= -b.w_in && b.s[k] <= b.w_out)
        core = fmax(core, hypot(p[0] - q[0] - d[j] * b.nrm[2 * j], p[1] - q[1] - d[j] * b.nrm[2 * j + 1]));
      if (j == 0) mirror = fmax(mirror, fabs(p[1]));
      if (j + 1 == np) mirror = fmax(mirror, fabs(p[0]));
    }
  for (size_t t = 0; t < b.nt; t++) {
    const size_t *v = b.tri + 3 * t;
    double a0 = 0, a1 = 0;
    for (int s2 = 0; s2 < 2; s2++) {
      const double *X = s2 ? xy : b.xy, *A = X + 2 * v[0], *B = X + 2 * v[1], *C = X + 2 * v[2];
      double ar = (B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]);
      if (s2) a1 = ar; else a0 = ar;
    }
    amin = fmin(amin, a1 / a0);
  }
  printf("band_move: %zu rungs x %zu layers, the line moved by %.2g-%.2g um: seam moved %.1e m (want 0), core off "
         "d n by %.1e of the radius (tolerance 1e-12), end rungs off their planes by %.1e of it (tolerance 1e-12), "
         "smallest triangle area ratio %.3f (want > 0.1)\n", np, nl, 0.7 * D * 1e6, 1.3 * D * 1e6, seam,
         core / rho0, mirror / rho0, amin);
  ck_assert(seam == 0);
  ck_assert(core <= 1e-12 * rho0);
  ck_assert(mirror <= 1e-12 * rho0);
  ck_assert(amin > 0.1);
  for (size_t j = 0; j < np; j++) d[j] = 6e-6;
  ck_assert_msg(band_move(&b, d, xy) == -1, "a move longer than the blend was taken");
  free(d), free(xy);
  band_free(&b);
}

START_TEST(band_mesh_test) {
  band_move_check();
  band_split();
  band_case(0, 90, 0, 0, 20e-6, "apex");
  band_case(1, 90, 60e-6, 0, 15e-6, "mirror");
  band_case(2, 360, 30e-6, 20e-6, 12e-6, "closed");
  band_curves();
}
END_TEST

/* Newton's convergence test behind a round-off floor (film_snes_converged,
 * newton.c: the update rule).  F_i(x) = a (x_i - x*_i) + nu sin(1e12 x_i)
 * on 50 unknowns, J = a I: the sine stands for round-off, a residual noise
 * of size nu that no step can reduce, at which the backtracking line
 * search fails.  The SNES is filmts.c's (film_snes_newton: NEWTONLS, BT,
 * the floor and stall rules; snes_atol 1e-7), tol_h = atol_h / h* = 5e-3.
 *  (a) a = 1e4, x0 - x* = 1e-2 (fn0 7e2), nu = 1e-3: the floor (7e-3) is
 *      above 1e-6 fn0 and above 1e3 snes_atol, so the old rule alone failed
 *      the solve; the update rule converges it, and the iterate is within
 *      1e-3 tol_h of the root (the rule's own bound; the noise leaves
 *      ~nu / a = 1e-7);
 *  (b) a = 1, x0 - x* = 1e3, nu = 0.1: the residual also stalls below
 *      1e-3 fn0, but the iterate is ~nu / a = 0.1 = 20 tol_h from the root:
 *      the rule must fail the solve (its updates at the stall are that
 *      large), so the time step is retried, as before. */
typedef struct {
  double a, nu, jfac; /* F = a (x - x*) + nu sin(1e12 x), J = jfac a */
} floor_prob;

static PetscErrorCode floor_f(SNES snes, Vec X, Vec F, void *ctx) {
  (void)snes;
  const floor_prob *p = ctx;
  const PetscScalar *x;
  PetscScalar *f;
  PetscInt n;
  PetscFunctionBeginUser;
  PetscCall(VecGetLocalSize(X, &n));
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArray(F, &f));
  for (PetscInt i = 0; i < n; i++) f[i] = p->a * (x[i] - (1 + 0.01 * i)) + p->nu * sin(1e12 * x[i]);
  PetscCall(VecRestoreArray(F, &f));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscFunctionReturn(0);
}

static PetscErrorCode floor_j(SNES snes, Vec X, Mat J, Mat P, void *ctx) {
  (void)snes, (void)X, (void)J;
  const floor_prob *p = ctx;
  PetscInt n;
  PetscFunctionBeginUser;
  PetscCall(MatGetSize(P, &n, NULL));
  for (PetscInt i = 0; i < n; i++) PetscCall(MatSetValue(P, i, i, p->jfac * p->a, INSERT_VALUES));
  PetscCall(MatAssemblyBegin(P, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(P, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

/* one solve (J = jfac a, the increment test at inc; its iterations in *its_out if not NULL): its reason, and
 * the largest |x - x*| at its end */
static SNESConvergedReason floor_solve_j(double a, double dx0, double nu, double tol_h, double jfac, double inc,
                                         double *err, int *its_out) {
  const PetscInt n = 50;
  floor_prob p = {a, nu, jfac};
  SNES snes;
  Vec X, F;
  Mat J;
  ck_assert(!SNESCreate(PETSC_COMM_SELF, &snes));
  ck_assert(!VecCreateSeq(PETSC_COMM_SELF, n, &X) && !VecDuplicate(X, &F));
  ck_assert(!MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 1, NULL, &J));
  ck_assert(!SNESSetFunction(snes, F, floor_f, &p) && !SNESSetJacobian(snes, J, J, floor_j, &p));
  film_snes_test st = {.stall = 1, .atol = 1e-7, .n = (size_t)n, .tol_h = tol_h, .dk = NAN, .inc = inc};
  ck_assert(!film_snes_newton(snes, &st, 1e-14, 1e-14, 30));
  KSP ksp;
  PC pc;
  ck_assert(!SNESGetKSP(snes, &ksp) && !KSPSetType(ksp, KSPPREONLY) && !KSPGetPC(ksp, &pc) && !PCSetType(pc, PCJACOBI));
  PetscScalar *x;
  ck_assert(!VecGetArray(X, &x));
  for (PetscInt i = 0; i < n; i++) x[i] = 1 + 0.01 * i + dx0;
  ck_assert(!VecRestoreArray(X, &x));
  ck_assert(!SNESSolve(snes, NULL, X));
  SNESConvergedReason r;
  PetscInt its;
  ck_assert(!SNESGetConvergedReason(snes, &r) && !SNESGetIterationNumber(snes, &its));
  const PetscScalar *xr;
  ck_assert(!VecGetArrayRead(X, &xr));
  *err = 0;
  for (PetscInt i = 0; i < n; i++) *err = fmax(*err, fabs(xr[i] - (1 + 0.01 * i)));
  ck_assert(!VecRestoreArrayRead(X, &xr));
  printf("newton: a = %g, J = %.4g a, x0 - x* = %g, nu = %g, inc = %g: %s after %d iterations, max |x - x*| = %.3g "
         "(tol_h %g)\n", a, jfac, dx0, nu, inc, SNESConvergedReasons[r], (int)its, *err, tol_h);
  film_snes_test_free(&st);
  SNESDestroy(&snes), VecDestroy(&X), VecDestroy(&F), MatDestroy(&J);
  if (its_out) *its_out = (int)its;
  return r;
}

static SNESConvergedReason floor_solve(double a, double dx0, double nu, double tol_h, double *err) {
  return floor_solve_j(a, dx0, nu, tol_h, 1, 0, err, NULL);
}

START_TEST(newton_floor) {
  ck_assert(filmts_init() == 0);
  const double tol_h = 0.05e-9 / 10e-9;
  double err;
  SNESConvergedReason r = floor_solve(1e4, 1e-2, 1e-3, tol_h, &err);
  ck_assert_msg(r > 0, "(a) a root behind the floor: %s", SNESConvergedReasons[r]);
  ck_assert_msg(err <= 1e-3 * tol_h, "(a) converged %.3g from the root (bound 1e-3 tol_h = %.3g)", err, 1e-3 * tol_h);
  r = floor_solve(1, 1e3, 0.1, tol_h, &err);
  ck_assert_msg(r < 0, "(b) a stall %.3g from the root (%.3g tol_h) was called converged (%s)", err, err / tol_h,
                SNESConvergedReasons[r]);
}
END_TEST

/* newton_increment: the matrix-free solve's increment test (newton.h,
 * [solver] newton_inc).  F = a (x - x*) on 50 unknowns with J = a / (1 -
 * rho0): every full Newton step leaves exactly rho0 of the error, so the
 * test's estimate of what is left after an update dk, dk rho / (1 - rho), is
 * exact.  (a) rho0 = 0.3: the test stops Newton once that error is below
 * inc tol_h (1e-2 of atol_h = 0.05 nm at h* = 10 nm), measured against the
 * root, in fewer iterations than ||F|| needs to reach snes_atol (both bounds
 * asserted); (b) rho0 = 0.6 contracts too slowly for the estimate (rho >=
 * 0.5; a = 1, so that ||F|| reaches snes_atol within 30 iterations): the
 * test must not fire, the solve ends on ||F||; (c) with the test
 * off the same solve as (a) ends on ||F||, not on the increment. */
START_TEST(newton_increment) {
  ck_assert(filmts_init() == 0);
  const double tol_h = 0.05e-9 / 10e-9, inc = 1e-2;
  double err, err_off;
  int its, its_off;
  SNESConvergedReason r = floor_solve_j(1e4, 1e-2, 0, tol_h, 1 / (1 - 0.3), inc, &err, &its);
  ck_assert_msg(r == SNES_CONVERGED_SNORM_RELATIVE, "(a) rho = 0.3: %s, not the increment test", SNESConvergedReasons[r]);
  ck_assert_msg(err <= inc * tol_h, "(a) stopped %.3g from the root (bound inc tol_h = %.3g)", err, inc * tol_h);
  r = floor_solve_j(1e4, 1e-2, 0, tol_h, 1 / (1 - 0.3), 0, &err_off, &its_off);
  ck_assert_msg(r > 0 && r != SNES_CONVERGED_SNORM_RELATIVE, "(c) the test off: %s", SNESConvergedReasons[r]);
  ck_assert_msg(its < its_off, "(a) %d iterations against %d with the test off", its, its_off);
  r = floor_solve_j(1, 1e-2, 0, tol_h, 1 / (1 - 0.6), inc, &err, &its);
  ck_assert_msg(r > 0 && r != SNES_CONVERGED_SNORM_RELATIVE, "(b) rho = 0.6: %s", SNESConvergedReasons[r]);
}
END_TEST

int main(void) {
  const named_test tests[] = {
      {"jacobian", jacobian},
      {"jacobian_moving", jacobian_moving},
      {"jacobian_mf", jacobian_mf},
      {"schur", schur_complement},
      {"schur_moving", schur_moving},
      {"reynolds", reynolds},
      {"tri_squeeze", tri_squeeze},
      {"tri_ehl", tri_ehl},
      {"tri_images", tri_images},
      {"volume", volume},
      {"volume_moving", volume_moving},
      {"remap", remap},
      {"band_mesh", band_mesh_test},
      {"remap_fv", remap_fv_test},
      {"gcl", gcl},
      {"gcl_restart", gcl_restart},
      {"gcl_2d", gcl_2d},
      {"volume_moving_2d", volume_moving_2d},
      {"ehl_moving_mf", ehl_moving_mf},
      {"newton_floor", newton_floor},
      {"newton_increment", newton_increment}};
  return check_main("film", 300, tests, sizeof tests / sizeof tests[0]);
}
