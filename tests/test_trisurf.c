/* test_trisurf.c -- the 3-D film's half-space surface operator on a
 * triangle mesh (solid/trisurf.h) and its hierarchical-matrix storage
 * (solid/hmat.h), issue 19's operator checks.
 *
 *  tri_kernel   one triangle's exact hat potentials int_T lambda_k / |x - y|
 *      against an independent polar quadrature about x (the 1/rho cancels
 *      the area element, the radial integral of a linear load is exact, the
 *      angle by composite 8-point Gauss on 200 panels per edge): at the
 *      vertices, on an edge, inside, just outside and at 4 diameters,
 *      relative error <= 1e-10 (measured 8e-14); at 11, 20 and 60 diameters,
 *      where the far-field 7-point rule takes over (beyond 10 diameters),
 *      <= 1e-7 (measured 1.4e-9; its error falls as (diam / d)^6).
 *  tri_hmat     the compressed operator on a 90 degree sector of ~5k nodes
 *      with its mirror images equals the direct sum over every triangle
 *      (every 20th row) to 1e-6 of max |u| (the ACA tolerance is 1e-9;
 *      measured 8e-11), and stores less than half the dense matrix
 *      (measured 0.36 at 5280 nodes; the fraction falls as N grows).
 *  tri_hertz    the Hertz pressure p = P0 (1 - r^2 / a^2)^1/2,
 *      P0 = 2 a E* / (pi R) (a = 250 um, R = 1.7 mm, Y = 1.365 MPa,
 *      nu = 0.49) on the 90 degree sector's P1 hats, with the images:
 *      u(0) - u(r) = r^2 / 2R inside the contact (a flat contact against the
 *      paraboloid) within 1% of a^2 / 2R at lc = a/20 and a/40, the error
 *      falling under refinement.
 *  tri_disc     a uniform pressure p on the disc r < a (the 90 degree sector
 *      of radius a, with its images; P1 represents it exactly, the arc is a
 *      polygon): the centre and the edge (every node on the arc) deflect by
 *      Boussinesq's 2 p a / E* and 4 p a / (pi E*) (Johnson Eq. 3.42) within
 *      0.5% at lc = a/20 and a/40.
 *  tri_contour  contact lines on triangles (film/contour.h): the level set
 *      of the P1 interpolant of f = |x| - R0 (R0 = 100 um) on the 90 degree
 *      sector at 12 um is one curve from mirror to mirror (every segment end
 *      shared by two segments but the two on the mirror planes, every ray
 *      crossing it once), its mean radius R0 within 0.2% (the P1
 *      interpolation of |x|: ~lc^2 / (8 R0)) and its anisotropy
 *      (max - min) / mean below 0.5%; an ellipse of half-axes 120 and
 *      80 um gives r(phi) within 0.5% on 91 rays and the anisotropy
 *      (a - b) / mean within 2% of its exact value.
 *  tri_spots    dry spots (film/contour.h film_dry_label): f the smallest of
 *      |x - c_k| - R_k over four discs on the 90 degree sector at 4 um, one
 *      on the mirror plane phi = 0 (centre (150, 0) um, R = 30 um), two that
 *      overlap (one spot) and one apart: 3 spots, every node below the
 *      level labelled with its disc's spot; the phi = 0 spot's largest
 *      azimuth equals the tangent's asin(R / c) within 5e-3 (the P1
 *      interpolant's level set lies within lc^2 / (8 R) ~ 0.07 um of the
 *      circle); a level below min f leaves no spot.
 *  tri_wedge    the 90 degree sector with its mirror images against the whole
 *      disc of its triangles reflected (no images), under a load symmetric
 *      about both mirror planes: equal to 1e-12 of max |u| by the direct
 *      sums, and to 1e-8 through both H-matrices (eps 1e-10); and the
 *      sector's H-matrix aggregated over groups of 20 nodes (hmat_aggregate,
 *      the coarse level of the matrix-free solve's preconditioner) equals
 *      the aggregated direct rows to 1e-8 of its largest entry.
 *  tri_axicorr  the finite hemisphere's correction on the 3-D film
 *      (solid/filmop.h surfop_axicorr, its azimuthal mode 0) on the 90
 *      degree sector at 12 um, with a synthetic smooth correction C on FE
 *      radii at 2 um, C_il = K(r_i, r_l) F_l (F_l the FE hat's force under
 *      unit pressure: a compliance per nodal pressure, smooth in its
 *      forces, as the hemisphere's is): (a) K = c(r_i) answers c(r) times
 *      the load's whole-disc force (2 pi / phi0) sum_j A_j q_j at every node
 *      to 1e-12 (the transfer conserves force); (b) an axisymmetric load
 *      q(r) through a smooth K gives at every node the axisymmetric
 *      filmop_build's correction of the same load on a 1 um radial grid,
 *      within 1e-3 of its largest value at 12 and 6 um triangles, falling
 *      at second order (ratio > 3; measured 9.0e-4, 2.1e-4: the P1 load on
 *      the triangles against the radial hats); (c) the loads go to the FE
 *      hats by overlap (int phi_j phi_l dA), so a uniform pressure through
 *      C = 1e-5 I is a uniform FE pressure, to 5e-3 (measured 1.1e-3; the
 *      point transfer by the nodes' radii that it replaced left a comb,
 *      off by 33 times the pressure at 12 um triangles on 2 um FE radii).
 *  tri_tangent_kernel  one triangle's exact tangential hat integrals
 *      int_T lambda_k (y - x) / |y - x|^2 dA (both components) against an
 *      independent Duffy quadrature about x (each edge's triangle (x, A, B)
 *      mapped from the unit square by y = x + u (A - x + v (B - A)), which
 *      cancels the 1/rho; 8-point Gauss in u, composite 8-point Gauss on 200
 *      panels in v) at the tri_kernel points: <= 1e-10 of the hat's |I|
 *      near (vertices, edge, inside, outside, 4 diameters), <= 1e-7 where
 *      the far-field rule takes over (11, 20, 60 diameters).
 *  tri_tangent_disc  a uniform pressure p on the disc r < a (the 90 degree
 *      sector with its images): the surface's in-plane displacement is
 *      Boussinesq's -(1 - 2 nu)(1 + nu) p r / (2 Y) (Johnson Eq. 3.30a) at
 *      every film edge (the mean of its nodes' vectors along it) within
 *      0.5% of its value at r = a, at lc = a/20 and a/40.
 *  tri_tangent_wedge  as tri_wedge for the tangential part: the sector's
 *      node vectors with its images (the images' vectors turned back)
 *      against the reflected whole disc by direct sums, 1e-12 of the largest;
 *      the edge values through the sector's and the disc's H-matrices
 *      (eps 1e-10) against the direct sums' edge values, 1e-8.
 *  axi_transfer  filmop_build's load transfer from the film to the FE
 *      hats (by overlap, int phi_l phi_b r dr / int phi_l r dr) keeps the
 *      force on film grids that slide over the FE grid: on 3 um grids
 *      shifted by 0 to 2.6 um against FE radii at 2 um, a force-proportional
 *      C_il = c(r_i) F_l answers c(r) times the load's force at every node
 *      to 1e-12 (measured 1.2e-14).  (Its purpose, a load field that stays
 *      smooth on the FE hats whatever the shift, is measured on fig2_9's
 *      co-moving nodes: README.)
 */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/num.h"
#include "check_main.h"
#include "film/contour.h"
#include "film/film.h"
#include "solid/filmop.h"
#include "solid/halfspace.h"
#include "solid/hmat.h"
#include "solid/trisurf.h"
#include "tools/mesh.h"

static const double Y = 1.365e6, NU = 0.49;

static const char *out_dir(void) {
  const char *o = getenv("WETAD_TEST_OUT");
  return (o && *o) ? o : "build/test-out";
}

typedef struct {
  size_t n, nt, *tri;
  double *xy;
  unsigned char *outer;
} tmesh;

static void sector(double phi0, double R_out, double lc, tmesh *m) {
  char msh[1200], err[4096];
  snprintf(msh, sizeof msh, "%s/trisurf_%g_%g_%g.msh", out_dir(), phi0, R_out, lc);
  mesh_sector s = {.phi0 = phi0, .R_out = R_out, .r_fine = R_out, .lc_fine = lc, .lc_far = lc};
  ck_assert_msg(mesh_film_sector(&s, msh, &m->n, &m->xy, &m->nt, &m->tri, &m->outer, err, sizeof err) == 0, "%s",
                err);
}

static void tmesh_free(tmesh *m) { free(m->xy), free(m->tri), free(m->outer); }

/* 8-point Gauss-Legendre on [-1, 1] */
static const double GLX[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
static const double GLW[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

/* int_T lambda_k(y) / |x - y| dA by polar quadrature about x: the signed
 * sum over the edges (A, B) of int dtheta int_0^rho_e f(x + rho e) drho,
 * f linear, the radial integral exact, the angle by composite Gauss */
static double polar_ref(const double *x, const double P[3][2], int k) {
  const double *B = P[(k + 1) % 3], *C = P[(k + 2) % 3];
  double a2 = (P[1][0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[1][1] - P[0][1]) * (P[2][0] - P[0][0]);
  double fx = ((B[0] - x[0]) * (C[1] - x[1]) - (B[1] - x[1]) * (C[0] - x[0])) / a2;
  double gx = (B[1] - C[1]) / a2, gy = (C[0] - B[0]) / a2; /* grad lambda_k */
  double sum = 0;
  for (int e = 0; e < 3; e++) {
    const double *A = P[e], *Bv = P[(e + 1) % 3];
    double ax = A[0] - x[0], ay = A[1] - x[1], bx = Bv[0] - x[0], by = Bv[1] - x[1];
    if (hypot(ax, ay) < 1e-14 || hypot(bx, by) < 1e-14) continue; /* x at a vertex of the edge: no area */
    double Lx = Bv[0] - A[0], Ly = Bv[1] - A[1], c = ax * Ly - ay * Lx;
    if (fabs(c) < 1e-14 * (Lx * Lx + Ly * Ly)) continue;
    double t0 = atan2(ay, ax), dt = atan2(ax * by - ay * bx, ax * bx + ay * by); /* signed sweep */
    const int panels = 200;
    for (int p = 0; p < panels; p++) {
      double lo = t0 + dt * p / panels, hw = 0.5 * dt / panels, mid = lo + hw;
      for (int q = 0; q < 8; q++) {
        double th = mid + (q < 4 ? -GLX[3 - q] : GLX[q - 4]) * hw, w = GLW[q < 4 ? 3 - q : q - 4] * hw;
        double ex = cos(th), ey = sin(th), rho = c / (ex * Ly - ey * Lx);
        sum += w * (fx * rho + (gx * ex + gy * ey) * rho * rho / 2);
      }
    }
  }
  return sum;
}


static double smooth_load(const double *x) {
  double r = hypot(x[0], x[1]);
  return 1e4 * exp(-r * r / (80e-6 * 80e-6)) * (1 + 0.3 * cos(2 * atan2(x[1], x[0]))) + 2e3;
}

START_TEST(tri_hmat) {
  tmesh m;
  sector(90, 300e-6, 4e-6, &m);
  char err[1024];
  hmat_stats st;
  surfop *op = surfop_trisurf(m.n, m.xy, m.nt, m.tri, 2, Y, NU, 0, NULL, NULL, &st, err, sizeof err);
  ck_assert_msg(op, "%s", err);
  trisurf *K = trisurf_new(m.n, m.xy, m.nt, m.tri, 2, Y, NU, err, sizeof err);
  ck_assert_msg(K, "%s", err);
  double *q = malloc(m.n * sizeof *q), *u = malloc(m.n * sizeof *u), *row = malloc(m.n * sizeof *row);
  ck_assert(q && u && row);
  for (size_t i = 0; i < m.n; i++) q[i] = smooth_load(m.xy + 2 * i);
  op->apply(op, q, u);
  double umax = 0, emax = 0;
  for (size_t i = 0; i < m.n; i++) umax = fmax(umax, fabs(u[i]));
  size_t rows = 0;
  for (size_t i = 0; i < m.n; i += 20, rows++) {
    trisurf_row(K, i, row);
    double s = 0;
    for (size_t j = 0; j < m.n; j++) s += row[j] * q[j];
    emax = fmax(emax, fabs(s - u[i]));
  }
  printf("tri_hmat: %zu nodes, 90 degree sector with images: H-matrix against the direct sum on %zu rows %.2e of "
         "max |u| (tolerance 1e-6); %zu dense and %zu low-rank blocks, rank mean %.1f max %zu, %.1f MB = %.3f of "
         "dense (tolerance < 0.5)\n", m.n, rows, emax / umax, st.dense_blocks, st.lowrank_blocks, st.mean_rank,
         st.max_rank, st.bytes / 1e6, st.compression);
  ck_assert(m.n >= 4000);
  ck_assert(emax <= 1e-6 * umax);
  ck_assert(st.compression < 0.5);
  /* the product shared among threads (WETAD_THREADS) sums each row in the
   * same order: the same digits, bit for bit */
  double *u2 = malloc(m.n * sizeof *u2);
  ck_assert(u2);
  setenv("WETAD_THREADS", "2", 1);
  op->apply(op, q, u2);
  unsetenv("WETAD_THREADS");
  size_t differ = 0;
  for (size_t i = 0; i < m.n; i++) differ += u2[i] != u[i];
  printf("tri_hmat: the product on 2 threads differs from 1 thread's at %zu of %zu nodes (tolerance 0, bit for bit)\n",
         differ, m.n);
  ck_assert_uint_eq(differ, 0);
  free(u2);
  free(q), free(u), free(row);
  trisurf_free(K);
  surfop_free(op);
  tmesh_free(&m);
}
END_TEST

/* Hertz on the sector's hats at spacing a / div: the largest
 * |u(0) - u(r) - r^2 / 2R| inside the contact over a^2 / 2R */
static double hertz_err(double div, size_t *nn) {
  const double a = 250e-6, R = 1.7e-3, Es = Y / (1 - NU * NU), P0 = 2 * a * Es / (M_PI * R);
  tmesh m;
  sector(90, 1.1 * a, a / div, &m);
  char err[1024];
  surfop *op = surfop_trisurf(m.n, m.xy, m.nt, m.tri, 2, Y, NU, 0, NULL, NULL, NULL, err, sizeof err);
  ck_assert_msg(op, "%s", err);
  double *q = malloc(m.n * sizeof *q), *u = malloc(m.n * sizeof *u);
  ck_assert(q && u);
  size_t i0 = 0;
  for (size_t i = 0; i < m.n; i++) {
    double r = hypot(m.xy[2 * i], m.xy[2 * i + 1]);
    q[i] = r < a ? P0 * sqrt(1 - r * r / (a * a)) : 0;
    if (r < hypot(m.xy[2 * i0], m.xy[2 * i0 + 1])) i0 = i;
  }
  ck_assert(hypot(m.xy[2 * i0], m.xy[2 * i0 + 1]) < 1e-12);
  op->apply(op, q, u);
  double e = 0;
  for (size_t i = 0; i < m.n; i++) {
    double r = hypot(m.xy[2 * i], m.xy[2 * i + 1]);
    if (r < a) e = fmax(e, fabs(u[i0] - u[i] - r * r / (2 * R)));
  }
  *nn = m.n;
  free(q), free(u);
  surfop_free(op);
  tmesh_free(&m);
  return e / (a * a / (2 * R));
}

START_TEST(tri_hertz) {
  size_t n20, n40;
  double e20 = hertz_err(20, &n20), e40 = hertz_err(40, &n40);
  printf("tri_hertz: Hertz pressure on the 90 degree sector's hats: |u(0) - u(r) - r^2/2R| inside the contact "
         "%.2e of a^2/2R at a/20 (%zu nodes), %.2e at a/40 (%zu nodes) (tolerance 1e-2, falling)\n", e20, n20, e40,
         n40);
  ck_assert(e20 <= 1e-2 && e40 <= 1e-2);
  ck_assert(e40 < e20);
}
END_TEST

/* the uniform disc: centre and worst edge deflection, relative */
static void disc_err(double div, double *ec, double *ee, size_t *nn) {
  const double a = 250e-6, p = 1e4, Es = Y / (1 - NU * NU);
  tmesh m;
  sector(90, a, a / div, &m);
  char err[1024];
  surfop *op = surfop_trisurf(m.n, m.xy, m.nt, m.tri, 2, Y, NU, 0, NULL, NULL, NULL, err, sizeof err);
  ck_assert_msg(op, "%s", err);
  double *q = malloc(m.n * sizeof *q), *u = malloc(m.n * sizeof *u);
  ck_assert(q && u);
  for (size_t i = 0; i < m.n; i++) q[i] = p;
  op->apply(op, q, u);
  *ec = *ee = 0;
  size_t edge = 0;
  for (size_t i = 0; i < m.n; i++) {
    double r = hypot(m.xy[2 * i], m.xy[2 * i + 1]);
    if (r < 1e-12) *ec = fabs(u[i] / (2 * p * a / Es) - 1);
    if (m.outer[i]) *ee = fmax(*ee, fabs(u[i] / (4 * p * a / (M_PI * Es)) - 1)), edge++;
  }
  ck_assert(edge > 10);
  *nn = m.n;
  free(q), free(u);
  surfop_free(op);
  tmesh_free(&m);
}

START_TEST(tri_disc) {
  double c20, e20, c40, e40;
  size_t n20, n40;
  disc_err(20, &c20, &e20, &n20);
  disc_err(40, &c40, &e40, &n40);
  printf("tri_disc: uniform pressure on a disc (90 degree sector with images): centre %.2e, edge %.2e of "
         "Boussinesq's 2 p a / E* and 4 p a / (pi E*) at a/20 (%zu nodes), %.2e, %.2e at a/40 (%zu nodes) "
         "(tolerance 0.5%%)\n", c20, e20, n20, c40, e40, n40);
  ck_assert(c20 <= 5e-3 && e20 <= 5e-3 && c40 <= 5e-3 && e40 <= 5e-3);
}
END_TEST

/* segment end points that no other segment shares */
static size_t open_ends(const film_contour *c) {
  size_t ends = 0;
  for (size_t k = 0; k < 2 * c->n; k++) {
    const double *p = c->xy + 2 * k;
    size_t same = 0;
    for (size_t j = 0; j < 2 * c->n; j++)
      same += j != k && fabs(c->xy[2 * j] - p[0]) <= 1e-15 && fabs(c->xy[2 * j + 1] - p[1]) <= 1e-15;
    ends += same == 0;
  }
  return ends;
}

/* the smallest of |x - c_k| - R_k over the discs (x_k, y_k, R_k) */
static double discs_f(const double *p, const double (*d)[3], int nd) {
  double f = INFINITY;
  for (int k = 0; k < nd; k++) f = fmin(f, hypot(p[0] - d[k][0], p[1] - d[k][1]) - d[k][2]);
  return f;
}

START_TEST(tri_spots) {
  tmesh m;
  sector(90, 300e-6, 4e-6, &m);
  const double d[4][3] = {{150e-6, 0, 30e-6},      /* on the mirror plane phi = 0 */
                          {60e-6, 150e-6, 20e-6},  /* these two overlap: one spot */
                          {90e-6, 150e-6, 20e-6},
                          {200e-6, 150e-6, 15e-6}};
  const int spot_of[4] = {0, 1, 1, 2}; /* which of the 3 expected spots each disc is */
  double *f = malloc(m.n * sizeof *f);
  size_t *label = malloc(m.n * sizeof *label);
  ck_assert(f && label);
  for (size_t i = 0; i < m.n; i++) f[i] = discs_f(m.xy + 2 * i, d, 4);
  size_t count = film_dry_label(m.n, m.nt, m.tri, f, 0, label);
  /* every dry node carries the label of the first dry node of its disc's spot */
  size_t first[3] = {FILM_WET, FILM_WET, FILM_WET}, wrong = 0;
  for (size_t i = 0; i < m.n; i++) {
    if (!(f[i] < 0)) {
      wrong += label[i] != FILM_WET;
      continue;
    }
    int k = 0;
    while (k < 4 && !(hypot(m.xy[2 * i] - d[k][0], m.xy[2 * i + 1] - d[k][1]) < d[k][2])) k++;
    ck_assert(k < 4);
    size_t *fs = first + spot_of[k];
    if (*fs == FILM_WET) *fs = label[i];
    wrong += label[i] != *fs;
  }
  double phi = film_spot_phi_max(m.xy, m.nt, m.tri, f, 0, label, first[0]);
  double exact = asin(d[0][2] / d[0][0]);
  printf("tri_spots: 4 discs (two overlapping) on the 90 degree sector at 4 um: %zu spots (3 expected), %zu nodes "
         "labelled wrongly; the phi = 0 spot's largest azimuth %.6f rad against asin(R / c) = %.6f (%+.2e, "
         "tolerance 5e-3)\n", count, wrong, phi, exact, phi / exact - 1);
  ck_assert_uint_eq(count, 3);
  ck_assert_uint_eq(wrong, 0);
  ck_assert(first[0] != first[1] && first[1] != first[2] && first[0] != first[2]);
  ck_assert(fabs(phi / exact - 1) <= 5e-3);
  ck_assert_uint_eq(film_dry_label(m.n, m.nt, m.tri, f, -1, label), 0); /* a level of -1 m, below every f: all wet */
  ck_assert(isnan(film_spot_phi_max(m.xy, m.nt, m.tri, f, -1, label, 0)));
  free(f), free(label);
  tmesh_free(&m);
}
END_TEST

START_TEST(tri_contour) {
  tmesh m;
  sector(90, 300e-6, 12e-6, &m);
  double *f = malloc(m.n * sizeof *f);
  ck_assert(f);
  const double R0 = 100e-6, a = 120e-6, b = 80e-6;
  for (size_t i = 0; i < m.n; i++) f[i] = hypot(m.xy[2 * i], m.xy[2 * i + 1]) - R0;
  film_contour c;
  ck_assert(film_contour_build(m.n, m.xy, m.nt, m.tri, f, 0, &c) == 0);
  film_ring ring;
  size_t ends = open_ends(&c), multi = 0;
  ck_assert(film_contour_ring(&c, M_PI / 2, 91, 0, &ring) == 0);
  double mean = ring.mean, aniso = ring.aniso;
  size_t missed = ring.missed;
  for (size_t k = 0; k < 91; k++) {
    double r;
    multi += film_contour_ray(&c, M_PI / 2 * (double)k / 90, NULL, &r) != 1;
  }
  printf("tri_contour: circle R0 = 100 um on 12 um triangles: %zu segments, %zu open ends (2 expected), %zu rays "
         "missed, %zu rays not crossing once; mean radius %+.2e of R0 (tolerance 2e-3), anisotropy %.2e "
         "(tolerance 5e-3)\n", c.n, ends, missed, multi, mean / R0 - 1, aniso);
  ck_assert_uint_eq(ends, 2);
  ck_assert_uint_eq(missed, 0);
  ck_assert_uint_eq(multi, 0);
  ck_assert(fabs(mean / R0 - 1) <= 2e-3);
  ck_assert(aniso <= 5e-3);
  film_contour_free(&c);
  for (size_t i = 0; i < m.n; i++) f[i] = hypot(m.xy[2 * i] / a, m.xy[2 * i + 1] / b) - 1;
  ck_assert(film_contour_build(m.n, m.xy, m.nt, m.tri, f, 0, &c) == 0);
  double worst = 0, rsum = 0, rmin = INFINITY, rmax = 0;
  for (size_t k = 0; k < 91; k++) {
    double phi = M_PI / 2 * (double)k / 90, r, re = 1 / hypot(cos(phi) / a, sin(phi) / b);
    ck_assert(film_contour_ray(&c, phi, NULL, &r) == 1);
    worst = fmax(worst, fabs(r / re - 1));
    rsum += re, rmin = fmin(rmin, re), rmax = fmax(rmax, re);
  }
  double aniso_exact = (rmax - rmin) / (rsum / 91);
  ck_assert(film_contour_ring(&c, M_PI / 2, 91, 0, &ring) == 0);
  aniso = ring.aniso;
  printf("tri_contour: ellipse 120 x 80 um: r(phi) within %.2e on 91 rays (tolerance 5e-3), anisotropy %.4f against "
         "%.4f (tolerance 2%%)\n", worst, aniso, aniso_exact);
  ck_assert(worst <= 5e-3);
  ck_assert(fabs(aniso / aniso_exact - 1) <= 0.02);
  film_contour_free(&c);
  free(f);
  tmesh_free(&m);
}
END_TEST

/* the sector's triangles reflected about x = 0 and y = 0 into the whole
 * disc; map[4 i + g] is node i's image under reflection g */
static void reflect_quadrant(const tmesh *s, tmesh *f, size_t *map) {
  f->xy = malloc(8 * s->n * sizeof *f->xy);
  f->tri = malloc(12 * s->nt * sizeof *f->tri);
  f->outer = NULL;
  ck_assert(f->xy && f->tri);
  size_t nf = 0;
  for (size_t i = 0; i < s->n; i++) {
    double x = s->xy[2 * i], y = s->xy[2 * i + 1], tol = 1e-12; /* [m]: gmsh's R cos(pi/2) is ~1e-20 */
    int onx = fabs(x) <= tol, ony = fabs(y) <= tol; /* on the mirror x = 0, y = 0 */
    for (int g = 0; g < 4; g++) {
      int sx = g & 1 ? -1 : 1, sy = g & 2 ? -1 : 1;
      int same = (sx < 0 && onx) || (sy < 0 && ony);
      if (same) { /* the image is an image already made */
        int g0 = g & ~((onx ? 1 : 0) | (ony ? 2 : 0));
        map[4 * i + g] = map[4 * i + g0];
        continue;
      }
      f->xy[2 * nf] = sx * x, f->xy[2 * nf + 1] = sy * y;
      map[4 * i + g] = nf++;
    }
  }
  f->n = nf;
  f->nt = 4 * s->nt;
  for (int g = 0; g < 4; g++)
    for (size_t t = 0; t < s->nt; t++)
      for (int k = 0; k < 3; k++) f->tri[3 * (g * s->nt + t) + k] = map[4 * s->tri[3 * t + k] + g];
}

/* the 90 degree sector at 12 um (radius 300 um) and its reflected whole
 * disc; the node map of reflect_quadrant */
static size_t *wedge_meshes(tmesh *s, tmesh *f) {
  sector(90, 300e-6, 12e-6, s);
  size_t *map = malloc(4 * s->n * sizeof *map);
  ck_assert(map);
  reflect_quadrant(s, f, map);
  return map;
}

START_TEST(tri_wedge) {
  tmesh s, f;
  size_t *map = wedge_meshes(&s, &f);
  char err[1024];
  trisurf *Ks = trisurf_new(s.n, s.xy, s.nt, s.tri, 2, Y, NU, err, sizeof err);
  trisurf *Kf = trisurf_new(f.n, f.xy, f.nt, f.tri, 0, Y, NU, err, sizeof err);
  ck_assert_msg(Ks && Kf, "%s", err);
  hmat_opts ho = {.eps = 1e-10};
  surfop *Os = surfop_trisurf(s.n, s.xy, s.nt, s.tri, 2, Y, NU, 0, NULL, &ho, NULL, err, sizeof err);
  surfop *Of = surfop_trisurf(f.n, f.xy, f.nt, f.tri, 0, Y, NU, 0, NULL, &ho, NULL, err, sizeof err);
  ck_assert_msg(Os && Of, "%s", err);
  double *qs = malloc(s.n * sizeof *qs), *qf = malloc(f.n * sizeof *qf), *us = malloc(s.n * sizeof *us);
  double *uf = malloc(f.n * sizeof *uf), *rs = malloc(s.n * sizeof *rs), *rf = malloc(f.n * sizeof *rf);
  ck_assert(qs && qf && us && uf && rs && rf);
  for (size_t i = 0; i < s.n; i++) qs[i] = smooth_load(s.xy + 2 * i);
  for (size_t i = 0; i < f.n; i++) qf[i] = smooth_load(f.xy + 2 * i);
  Os->apply(Os, qs, us);
  Of->apply(Of, qf, uf);
  double umax = 0, e_direct = 0, e_hmat = 0;
  for (size_t i = 0; i < f.n; i++) umax = fmax(umax, fabs(uf[i]));
  for (size_t i = 0; i < s.n; i++) {
    size_t k = map[4 * i];
    e_hmat = fmax(e_hmat, fabs(us[i] - uf[k]));
    if (i % 10) continue;
    trisurf_row(Ks, i, rs);
    trisurf_row(Kf, k, rf);
    double a = 0, b = 0;
    for (size_t j = 0; j < s.n; j++) a += rs[j] * qs[j];
    for (size_t j = 0; j < f.n; j++) b += rf[j] * qf[j];
    e_direct = fmax(e_direct, fabs(a - b));
  }
  size_t m = (s.n + 19) / 20, *agg = malloc(s.n * sizeof *agg);
  double *Gc = malloc(m * m * sizeof *Gc), *Gd = calloc(m * m, sizeof *Gd);
  ck_assert(agg && Gc && Gd && Os->aggregate);
  for (size_t i = 0; i < s.n; i++) agg[i] = (i * 7919) % s.n / 20; /* scattered groups */
  Os->aggregate(Os, agg, m, Gc);
  for (size_t i = 0; i < s.n; i++) {
    trisurf_row(Ks, i, rs);
    for (size_t j = 0; j < s.n; j++) Gd[agg[i] * m + agg[j]] += rs[j];
  }
  double gmax = 0, eagg = 0;
  for (size_t k = 0; k < m * m; k++) gmax = fmax(gmax, fabs(Gd[k])), eagg = fmax(eagg, fabs(Gc[k] - Gd[k]));
  printf("tri_wedge: 90 degree sector (%zu nodes, images) against the reflected whole disc (%zu nodes): direct "
         "sums %.2e of max |u| (tolerance 1e-12), H-matrices %.2e (tolerance 1e-8); aggregated over %zu groups "
         "%.2e of the largest entry (tolerance 1e-8)\n", s.n, f.n, e_direct / umax, e_hmat / umax, m, eagg / gmax);
  ck_assert(eagg <= 1e-8 * gmax);
  free(agg), free(Gc), free(Gd);
  ck_assert(e_direct <= 1e-12 * umax);
  ck_assert(e_hmat <= 1e-8 * umax);
  free(qs), free(qf), free(us), free(uf), free(rs), free(rf), free(map);
  trisurf_free(Ks), trisurf_free(Kf);
  surfop_free(Os), surfop_free(Of);
  tmesh_free(&s), tmesh_free(&f);
}
END_TEST

/* int_T lambda_k (y - x) / |y - x|^2 dA, component comp (0 x, 1 y), by
 * Duffy quadrature of each edge's triangle (x, A, B), signed by c */
static double duffy_ref(const double *x, const double P[3][2], int k, int comp) {
  const double *B = P[(k + 1) % 3], *C = P[(k + 2) % 3];
  double a2 = (P[1][0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[1][1] - P[0][1]) * (P[2][0] - P[0][0]);
  double sum = 0;
  for (int e = 0; e < 3; e++) {
    const double *A = P[e], *Bv = P[(e + 1) % 3];
    double ax = A[0] - x[0], ay = A[1] - x[1], Lx = Bv[0] - A[0], Ly = Bv[1] - A[1], c = ax * Ly - ay * Lx;
    if (fabs(c) < 1e-14 * (Lx * Lx + Ly * Ly)) continue; /* no area */
    const int panels = 200;
    for (int p = 0; p < panels; p++)
      for (int qv = 0; qv < 8; qv++) {
        double v = (p + 0.5 + 0.5 * (qv < 4 ? -GLX[3 - qv] : GLX[qv - 4])) / panels;
        double wv = 0.5 * GLW[qv < 4 ? 3 - qv : qv - 4] / panels;
        double dx = ax + v * Lx, dy = ay + v * Ly, r2 = dx * dx + dy * dy, comp_v = comp ? dy : dx;
        for (int qu = 0; qu < 8; qu++) {
          double u = 0.5 + 0.5 * (qu < 4 ? -GLX[3 - qu] : GLX[qu - 4]), wu = 0.5 * GLW[qu < 4 ? 3 - qu : qu - 4];
          double yx = x[0] + u * dx, yy = x[1] + u * dy;
          double lam = ((B[0] - yx) * (C[1] - yy) - (B[1] - yy) * (C[0] - yx)) / a2;
          sum += wu * wv * lam * comp_v / r2 * c;
        }
      }
  }
  return sum;
}

/* one triangle's exact hat integrals (trisurf_row) against the quadrature
 * references at vertices, on an edge, inside, just outside and at 4
 * diameters (worst_near) and at 11, 20 and 60 diameters, where the
 * far-field rule takes over (worst_far): the normal potentials against
 * polar_ref, relative; tangential: both components against duffy_ref,
 * relative to the hat's |I| */
static void kernel_errors(int tangential, double *worst_near, double *worst_far) {
  const double P[3][2] = {{0, 0}, {1.0, 0.2}, {0.3, 1.1}};
  const double diam = hypot(0.7, 0.9);
  double cx = (P[0][0] + P[1][0] + P[2][0]) / 3, cy = (P[0][1] + P[1][1] + P[2][1]) / 3;
  double obs[][2] = {{0, 0},     {1.0, 0.2},   {0.3, 1.1},  {0.5, 0.1},   {0.4, 0.4}, {0.05, 0.5},
                     {-0.2, 0.3}, {1.1, 0.2},  {cx + 4 * diam, cy}, {cx + 11 * diam, cy + 2 * diam}, {cx + 20 * diam, cy - 3 * diam},
                     {cx - 60 * diam, cy + 10 * diam}};
  const size_t nobs = sizeof obs / sizeof obs[0];
  *worst_near = *worst_far = 0;
  for (size_t o = 0; o < nobs; o++) {
    double xy[8] = {P[0][0], P[0][1], P[1][0], P[1][1], P[2][0], P[2][1], obs[o][0], obs[o][1]};
    size_t tri[3] = {0, 1, 2};
    char err[256];
    int at_vertex = o < 3;
    /* normal: E* = 1 (Y = 1, nu = 0), G = I / pi; tangential: Y = 1 / (2 pi), nu = 0, whose constant
     * (1 - 2 nu)(1 + nu) / (2 pi Y) is 1 */
    trisurf *K = trisurf_new(at_vertex ? 3 : 4, xy, 1, tri, 0, tangential ? 1 / (2 * M_PI) : 1.0, 0.0, err, sizeof err);
    ck_assert_msg(K, "%s", err);
    double row[2][4];
    for (int c = 0; c < (tangential ? 2 : 1); c++) {
      trisurf_set_component(K, tangential ? c + 1 : 0);
      trisurf_row(K, at_vertex ? o : 3, row[c]);
    }
    double dist = hypot(obs[o][0] - cx, obs[o][1] - cy) / diam;
    for (int k = 0; k < 3; k++) {
      double e;
      if (tangential) {
        double rx = duffy_ref(obs[o], P, k, 0), ry = duffy_ref(obs[o], P, k, 1);
        e = hypot(row[0][k] - rx, row[1][k] - ry) / hypot(rx, ry);
      } else
        e = fabs(row[0][k] * M_PI / polar_ref(obs[o], P, k) - 1);
      if (dist > 10)
        *worst_far = fmax(*worst_far, e);
      else
        *worst_near = fmax(*worst_near, e);
    }
    trisurf_free(K);
  }
}

START_TEST(tri_kernel) {
  double worst_near, worst_far;
  kernel_errors(0, &worst_near, &worst_far);
  printf("tri_kernel: exact hat potentials against polar quadrature: worst %.2e (tolerance 1e-10; vertices, edge, "
         "inside, outside, 4 diameters), far-field rule worst %.2e (tolerance 1e-7; 11, 20 and 60 diameters)\n",
         worst_near, worst_far);
  ck_assert(worst_near <= 1e-10);
  ck_assert(worst_far <= 1e-7);
}
END_TEST

START_TEST(tri_tangent_kernel) {
  double worst_near, worst_far;
  kernel_errors(1, &worst_near, &worst_far);
  printf("tri_tangent_kernel: exact tangential hat integrals against Duffy quadrature: worst %.2e of |I| "
         "(tolerance 1e-10; vertices, edge, inside, outside, 4 diameters), far-field rule worst %.2e (tolerance "
         "1e-7; 11, 20 and 60 diameters)\n", worst_near, worst_far);
  ck_assert(worst_near <= 1e-10);
  ck_assert(worst_far <= 1e-7);
}
END_TEST

/* the film edges of a triangle mesh (film_mesh_tri's graph) */
static void mesh_edges(const tmesh *m, film_mesh *fm) {
  double *z = calloc(m->n, sizeof *z);
  ck_assert(z);
  ck_assert(film_mesh_tri(fm, m->n, m->xy, m->nt, m->tri, NULL, z, z, NULL) == 0);
  free(z);
}

/* edge e's value of a nodal vector field U (2 per node): the mean of its
 * nodes' vectors along the edge from L to R (what apply_t gives) */
static double edge_value(const double *xy, const size_t *e, const double *U) {
  size_t L = e[0], R = e[1];
  double dx = xy[2 * R] - xy[2 * L], dy = xy[2 * R + 1] - xy[2 * L + 1], l = hypot(dx, dy);
  return 0.5 * ((U[2 * L] + U[2 * R]) * dx + (U[2 * L + 1] + U[2 * R + 1]) * dy) / l;
}

static double tangent_disc_err(double div, size_t *nn) {
  const double a = 250e-6, p = 1e4, C = (1 - 2 * NU) * (1 + NU) * p / (2 * Y);
  tmesh m;
  sector(90, a, a / div, &m);
  film_mesh fm;
  mesh_edges(&m, &fm);
  char err[1024];
  surfop *op = surfop_trisurf(m.n, m.xy, m.nt, m.tri, 2, Y, NU, fm.g.ne, fm.g.e, NULL, NULL, err, sizeof err);
  ck_assert_msg(op && op->apply_t && op->ne == fm.g.ne, "%s", err);
  double *q = malloc(m.n * sizeof *q), *v = malloc(fm.g.ne * sizeof *v), *U = malloc(2 * m.n * sizeof *U);
  ck_assert(q && v && U);
  for (size_t i = 0; i < m.n; i++) q[i] = p, U[2 * i] = -C * m.xy[2 * i], U[2 * i + 1] = -C * m.xy[2 * i + 1];
  op->apply_t(op, q, v);
  double e = 0;
  for (size_t k = 0; k < fm.g.ne; k++) e = fmax(e, fabs(v[k] - edge_value(m.xy, fm.g.e + 2 * k, U)));
  *nn = m.n;
  free(q), free(v), free(U);
  surfop_free(op);
  film_mesh_free(&fm);
  tmesh_free(&m);
  return e / (C * a);
}

START_TEST(tri_tangent_disc) {
  size_t n20, n40;
  double e20 = tangent_disc_err(20, &n20), e40 = tangent_disc_err(40, &n40);
  printf("tri_tangent_disc: uniform pressure on a disc (90 degree sector with images): in-plane displacement "
         "along every edge against -(1 - 2 nu)(1 + nu) p r / (2 Y): %.2e of its value at r = a at a/20 (%zu "
         "nodes), %.2e at a/40 (%zu nodes) (tolerance 0.5%%)\n", e20, n20, e40, n40);
  ck_assert(e20 <= 5e-3 && e40 <= 5e-3);
}
END_TEST

START_TEST(tri_tangent_wedge) {
  tmesh s, f;
  size_t *map = wedge_meshes(&s, &f);
  film_mesh fs, ff;
  mesh_edges(&s, &fs);
  mesh_edges(&f, &ff);
  char err[1024];
  trisurf *Ks = trisurf_new(s.n, s.xy, s.nt, s.tri, 2, Y, NU, err, sizeof err);
  trisurf *Kf = trisurf_new(f.n, f.xy, f.nt, f.tri, 0, Y, NU, err, sizeof err);
  ck_assert_msg(Ks && Kf, "%s", err);
  hmat_opts ho = {.eps = 1e-10};
  surfop *Os = surfop_trisurf(s.n, s.xy, s.nt, s.tri, 2, Y, NU, fs.g.ne, fs.g.e, &ho, NULL, err, sizeof err);
  surfop *Of = surfop_trisurf(f.n, f.xy, f.nt, f.tri, 0, Y, NU, ff.g.ne, ff.g.e, &ho, NULL, err, sizeof err);
  ck_assert_msg(Os && Of, "%s", err);
  double *qs = malloc(s.n * sizeof *qs), *qf = malloc(f.n * sizeof *qf), *rs = malloc(s.n * sizeof *rs);
  double *rf = malloc(f.n * sizeof *rf), *Us = malloc(2 * s.n * sizeof *Us), *Uf = malloc(2 * f.n * sizeof *Uf);
  double *vs = malloc(fs.g.ne * sizeof *vs), *vf = malloc(ff.g.ne * sizeof *vf);
  ck_assert(qs && qf && rs && rf && Us && Uf && vs && vf);
  for (size_t i = 0; i < s.n; i++) qs[i] = smooth_load(s.xy + 2 * i);
  for (size_t i = 0; i < f.n; i++) qf[i] = smooth_load(f.xy + 2 * i);
  /* every node's vector by direct sums, on the sector (images) and on the disc */
  for (int c = 0; c < 2; c++) {
    trisurf_set_component(Ks, c + 1), trisurf_set_component(Kf, c + 1);
    for (size_t i = 0; i < s.n; i++) {
      trisurf_row(Ks, i, rs);
      double a = 0;
      for (size_t j = 0; j < s.n; j++) a += rs[j] * qs[j];
      Us[2 * i + c] = a;
    }
    for (size_t i = 0; i < f.n; i++) {
      trisurf_row(Kf, i, rf);
      double b = 0;
      for (size_t j = 0; j < f.n; j++) b += rf[j] * qf[j];
      Uf[2 * i + c] = b;
    }
  }
  double umax = 0, e_direct = 0, e_hs = 0, e_hf = 0;
  for (size_t i = 0; i < f.n; i++) umax = fmax(umax, hypot(Uf[2 * i], Uf[2 * i + 1]));
  for (size_t i = 0; i < s.n; i++) {
    size_t k = map[4 * i];
    e_direct = fmax(e_direct, hypot(Us[2 * i] - Uf[2 * k], Us[2 * i + 1] - Uf[2 * k + 1]));
  }
  Os->apply_t(Os, qs, vs);
  Of->apply_t(Of, qf, vf);
  for (size_t k = 0; k < fs.g.ne; k++) e_hs = fmax(e_hs, fabs(vs[k] - edge_value(s.xy, fs.g.e + 2 * k, Us)));
  for (size_t k = 0; k < ff.g.ne; k++) e_hf = fmax(e_hf, fabs(vf[k] - edge_value(f.xy, ff.g.e + 2 * k, Uf)));
  printf("tri_tangent_wedge: in-plane displacement, 90 degree sector (%zu nodes, images) against the reflected "
         "whole disc (%zu nodes) by direct sums %.2e of the largest (tolerance 1e-12); edge values through the "
         "H-matrices against the direct sums: sector %.2e, disc %.2e (tolerance 1e-8)\n", s.n, f.n,
         e_direct / umax, e_hs / umax, e_hf / umax);
  ck_assert(umax > 0);
  ck_assert(e_direct <= 1e-12 * umax);
  ck_assert(e_hs <= 1e-8 * umax && e_hf <= 1e-8 * umax);
  free(qs), free(qf), free(rs), free(rf), free(Us), free(Uf), free(vs), free(vf), free(map);
  trisurf_free(Ks), trisurf_free(Kf);
  surfop_free(Os), surfop_free(Of);
  film_mesh_free(&fs), film_mesh_free(&ff);
  tmesh_free(&s), tmesh_free(&f);
}
END_TEST

static void zero_apply(const surfop *op, const double *q, double *u) { memset(u, 0, op->n * sizeof *u); }

/* a synthetic correction on FE radii rf (m): smooth = 0: c(r_i) F_l, else a
 * smooth kernel; the operator from filmop_init's difference */
static void synthetic_filmop(filmop *f, size_t m, double dr, int smooth) {
  double *rf = malloc(m * sizeof *rf), *G = malloc(m * m * sizeof *G), *H = malloc(m * m * sizeof *H);
  ck_assert(rf && G && H);
  for (size_t i = 0; i < m; i++) rf[i] = dr * (double)i;
  halfspace_axi_compliance(rf, m, Y, NU, H, NULL);
  for (size_t i = 0; i < m; i++)
    for (size_t l = 0; l < m; l++) {
      double ri = rf[i] / 300e-6, rl = rf[l] / 300e-6;
      double C = 1e-5 * num_axi_hat_force(rf, m, l) *
                 (smooth ? (1 + 0.3 * ri * ri) * exp(-(ri - rl) * (ri - rl)) * (1 + rl) : 1 - 0.4 * ri * ri);
      G[i * m + l] = H[i * m + l] + C;
    }
  ck_assert(filmop_init(f, rf, m, G, G, m, Y, NU) == 0);
  free(rf), free(G), free(H);
}

static double radial_load(double r) { return 1e3 * exp(-r * r / (100e-6 * 100e-6)); }

/* the mode-0 correction of an axisymmetric load on the sector's nodes
 * against filmop_build's on a 1 um radial grid (the same smooth synthetic C),
 * relative to the largest */
static double axicorr_radial_err(const tmesh *s) {
  size_t n = s->n, m = 151;
  filmop f;
  synthetic_filmop(&f, m, 2e-6, 1);
  surfop *zb = malloc(sizeof *zb);
  ck_assert(zb);
  *zb = (surfop){.n = n, .apply = zero_apply};
  surfop *op = surfop_axicorr(zb, &f, n, s->xy, s->nt, s->tri, M_PI / 2);
  ck_assert(op);
  double *q = malloc(n * sizeof *q), *u = malloc(n * sizeof *u);
  ck_assert(q && u);
  for (size_t i = 0; i < n; i++) q[i] = radial_load(hypot(s->xy[2 * i], s->xy[2 * i + 1]));
  op->apply(op, q, u);
  size_t ng = 301;
  double *g = malloc(ng * sizeof *g), *Gz = malloc(ng * ng * sizeof *Gz), *Hz = malloc(ng * ng * sizeof *Hz);
  double *qg = malloc(ng * sizeof *qg), *ug = calloc(ng, sizeof *ug);
  ck_assert(g && Gz && Hz && qg && ug);
  for (size_t i = 0; i < ng; i++) g[i] = 1e-6 * (double)i, qg[i] = radial_load(g[i]);
  ck_assert(filmop_build(&f, g, ng, Gz, NULL) == 0);
  halfspace_axi_compliance(g, ng, Y, NU, Hz, NULL);
  for (size_t i = 0; i < ng; i++)
    for (size_t j = 0; j < ng; j++) ug[i] += (Gz[i * ng + j] - Hz[i * ng + j]) * qg[j];
  double eb = 0, ubmax = 0;
  for (size_t i = 0; i < ng; i++) ubmax = fmax(ubmax, fabs(ug[i]));
  for (size_t i = 0; i < n; i++)
    eb = fmax(eb, fabs(u[i] - num_interp(ug, g, ng, hypot(s->xy[2 * i], s->xy[2 * i + 1]))));
  surfop_free(op);
  filmop_free(&f);
  free(q), free(u), free(g), free(Gz), free(Hz), free(qg), free(ug);
  return eb / ubmax;
}

START_TEST(tri_axicorr) {
  tmesh s;
  sector(90, 300e-6, 12e-6, &s);
  size_t n = s.n, m = 151;
  surfop zero = {.n = n, .apply = zero_apply};
  double *q = malloc(n * sizeof *q), *u = malloc(n * sizeof *u), *a = calloc(n, sizeof *a);
  ck_assert(q && u && a);
  for (size_t i = 0; i < n; i++) q[i] = radial_load(hypot(s.xy[2 * i], s.xy[2 * i + 1])) * (1 + 0.5 * s.xy[2 * i] / 300e-6);
  for (size_t t = 0; t < s.nt; t++) {
    const double *A = &s.xy[2 * s.tri[3 * t]], *B = &s.xy[2 * s.tri[3 * t + 1]], *C = &s.xy[2 * s.tri[3 * t + 2]];
    double ar = 0.5 * fabs((B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]));
    for (int v = 0; v < 3; v++) a[s.tri[3 * t + v]] += ar / 3;
  }
  /* (a) C_il = c(r_i) F_l: u_i = I(c)(r_i) * whole-disc force */
  filmop f;
  synthetic_filmop(&f, m, 2e-6, 0);
  surfop *zb = malloc(sizeof *zb);
  ck_assert(zb);
  *zb = zero;
  surfop *op = surfop_axicorr(zb, &f, n, s.xy, s.nt, s.tri, M_PI / 2);
  ck_assert(op);
  op->apply(op, q, u);
  double F = 0, ea = 0, umax = 0;
  for (size_t j = 0; j < n; j++) F += 4 * a[j] * q[j];
  for (size_t i = 0; i < n; i++) {
    double r = hypot(s.xy[2 * i], s.xy[2 * i + 1]), w;
    size_t k = (size_t)fmin(floor(r / 2e-6), (double)(m - 2));
    w = r / 2e-6 - (double)k;
    double ri0 = f.rf[k] / 300e-6, ri1 = f.rf[k + 1] / 300e-6;
    double c = (1 - w) * 1e-5 * (1 - 0.4 * ri0 * ri0) + w * 1e-5 * (1 - 0.4 * ri1 * ri1);
    ea = fmax(ea, fabs(u[i] - c * F)), umax = fmax(umax, fabs(c * F));
  }
  surfop_free(op);
  filmop_free(&f);
  /* (b) an axisymmetric load through a smooth C against filmop_build on a
   * radial grid, at 12 and 6 um triangles */
  double eb12 = axicorr_radial_err(&s), eb6;
  {
    tmesh s6;
    sector(90, 300e-6, 6e-6, &s6);
    eb6 = axicorr_radial_err(&s6);
    tmesh_free(&s6);
  }
  /* (c) a uniform pressure through C = 1e-5 I (u_i = 1e-5 x the FE pressure
   * read at r_i): the FE pressure is uniform, against the point transfer's
   * comb (each node's lumped force on the two FE nodes round its radius) */
  double ec = 0, ec_point = 0;
  {
    double *rf = malloc(m * sizeof *rf), *G = malloc(m * m * sizeof *G), *qp = calloc(m, sizeof *qp);
    ck_assert(rf && G && qp);
    for (size_t l = 0; l < m; l++) rf[l] = 2e-6 * (double)l;
    halfspace_axi_compliance(rf, m, Y, NU, G, NULL);
    for (size_t l = 0; l < m; l++) G[l * m + l] += 1e-5;
    ck_assert(filmop_init(&f, rf, m, G, G, m, Y, NU) == 0);
    zb = malloc(sizeof *zb);
    ck_assert(zb);
    *zb = zero;
    op = surfop_axicorr(zb, &f, n, s.xy, s.nt, s.tri, M_PI / 2);
    ck_assert(op);
    for (size_t i = 0; i < n; i++) q[i] = 1;
    op->apply(op, q, u);
    for (size_t j = 0; j < n; j++) { /* the point transfer, for contrast */
      double r = hypot(s.xy[2 * j], s.xy[2 * j + 1]), w;
      size_t e = (size_t)fmin(floor(r / 2e-6), (double)(m - 2));
      w = r / 2e-6 - (double)e;
      qp[e] += (1 - w) * 4 * a[j], qp[e + 1] += w * 4 * a[j];
    }
    for (size_t i = 0; i < n; i++) {
      double r = hypot(s.xy[2 * i], s.xy[2 * i + 1]), w;
      if (r > 296e-6) continue; /* the arc's last hats are partly outside the polygon */
      size_t e = (size_t)fmin(floor(r / 2e-6), (double)(m - 2));
      w = r / 2e-6 - (double)e;
      ec = fmax(ec, fabs(u[i] / 1e-5 - 1));
      double qpi = (1 - w) * qp[e] / num_axi_hat_force(rf, m, e) + w * qp[e + 1] / num_axi_hat_force(rf, m, e + 1);
      ec_point = fmax(ec_point, fabs(qpi - 1));
    }
    surfop_free(op);
    filmop_free(&f);
    free(rf), free(G), free(qp);
  }
  printf("tri_axicorr: the FE correction's mode 0 on the 90 degree sector (%zu nodes, FE radii at 2 um): "
         "force-proportional C %.2e of max |u| (tolerance 1e-12); axisymmetric load against the radial filmop "
         "%.2e of max |u| at 12 um triangles, %.2e at 6 um (tolerance 1e-3, falling at second order: ratio %.1f > 3); "
         "a uniform pressure's FE pressure uniform to %.2e (tolerance 5e-3; the point transfer's comb: %.2e)\n",
         n, ea / umax, eb12, eb6, eb12 / eb6, ec, ec_point);
  ck_assert(ea <= 1e-12 * umax);
  ck_assert(eb12 <= 1e-3 && eb6 <= 1e-3 && eb12 > 3 * eb6);
  ck_assert(ec <= 5e-3);
  free(q), free(u), free(a);
  tmesh_free(&s);
}
END_TEST


/* filmop_build's correction alone (G - half-space) on a film grid of spacing
 * dr shifted by s, loaded by radial_load: into u (n), the grid into g */
static size_t shifted_correction(const filmop *f, double dr, double s, double rmax, double **g, double **u) {
  size_t n = 0;
  *g = malloc(400 * sizeof **g), *u = malloc(400 * sizeof **u);
  ck_assert(*g && *u);
  (*g)[n++] = 0;
  for (double r = s > 0 ? s : dr; r < rmax && n < 400; r += dr) (*g)[n++] = r;
  double *G = malloc(n * n * sizeof *G), *H = malloc(n * n * sizeof *H);
  ck_assert(G && H);
  ck_assert(filmop_build(f, *g, n, G, NULL) == 0);
  halfspace_axi_compliance(*g, n, Y, NU, H, NULL);
  for (size_t i = 0; i < n; i++) {
    double v = 0;
    for (size_t j = 0; j < n; j++) v += (G[i * n + j] - H[i * n + j]) * radial_load((*g)[j]);
    (*u)[i] = v;
  }
  free(G), free(H);
  return n;
}

START_TEST(axi_transfer) {
  filmop f;
  /* C_il = c(r_i) F_l answers c(r) x the load's force whatever the shift */
  synthetic_filmop(&f, 151, 2e-6, 0);
  double ef = 0;
  for (int k = 0; k <= 4; k++) {
    double *g, *u;
    size_t n = shifted_correction(&f, 3e-6, 0.65e-6 * k, 280e-6, &g, &u);
    double F = 0;
    for (size_t j = 0; j < n; j++) F += num_axi_hat_force(g, n, j) * radial_load(g[j]);
    for (size_t i = 0; i < n; i++) {
      size_t l = (size_t)fmin(floor(g[i] / 2e-6), 149.0);
      double w = g[i] / 2e-6 - (double)l, r0 = f.rf[l] / 300e-6, r1 = f.rf[l + 1] / 300e-6;
      double c = (1 - w) * 1e-5 * (1 - 0.4 * r0 * r0) + w * 1e-5 * (1 - 0.4 * r1 * r1); /* c read by interpolation */
      ef = fmax(ef, fabs(u[i] - c * F) / fabs(c * F));
    }
    free(g), free(u);
  }
  filmop_free(&f);
  printf("axi_transfer: film grids at 3 um shifted by 0 .. 2.6 um over FE radii at 2 um, force-proportional C: "
         "%.2e (tolerance 1e-12)\n", ef);
  ck_assert_msg(ef <= 1e-12, "the transfer loses force: %.3e", ef);
}
END_TEST

/* film_contour_curves on the 90 degree sector at 4 um: the discs of
 * tri_spots (one on the mirror plane phi = 0, two overlapping, one alone)
 * and a dry annulus.  The curves: how many, open or closed, every segment
 * in one of them, the open one's ends on the plane; each oriented with the
 * dry side on its left (anticlockwise round a dry spot, clockwise round the
 * annulus's wet hole).  Against the exact circles: the areas, the
 * overlapping pair's the union's 2 pi R^2 less their lens, and the round
 * curves' lengths, tolerance (h / R)^2 / 4 for h = 4 um triangles: the P1
 * interpolant of the cone f = |x - c| - R errs by up to ~h^2 / (2 R) in
 * the radius, i.e. (h / R)^2 in the area, here 1.8% at R = 15 um, 0.44% at
 * 30 um; for the pair's length, whose level set cuts its two corners
 * within a triangle of each, 2 h. */
START_TEST(tri_curves) {
  tmesh m;
  sector(90, 300e-6, 4e-6, &m);
  const double d[4][3] = {{150e-6, 0, 30e-6}, {60e-6, 150e-6, 20e-6}, {90e-6, 150e-6, 20e-6},
                          {200e-6, 150e-6, 15e-6}};
  double *f = malloc(m.n * sizeof *f);
  ck_assert(f);
  for (size_t i = 0; i < m.n; i++) f[i] = discs_f(m.xy + 2 * i, d, 4);
  film_curves c;
  film_contour fc;
  ck_assert(film_contour_curves(m.n, m.xy, m.nt, m.tri, f, 0, &c) == 0);
  ck_assert(film_contour_build(m.n, m.xy, m.nt, m.tri, f, 0, &fc) == 0);
  size_t segs = 0;
  for (size_t k = 0; k < c.n; k++) segs += c.start[k + 1] - c.start[k] - !c.closed[k];
  ck_assert_uint_eq(c.n, 3);
  ck_assert_uint_eq(segs, fc.n); /* every segment in one curve, once */
  ck_assert(!c.closed[0] && c.closed[1] && c.closed[2]);
  /* the open curve: the half disc on the plane, its ends on y = 0 */
  const double *e0 = c.xy + 2 * c.start[0], *e1 = c.xy + 2 * (c.start[1] - 1);
  ck_assert(fabs(e0[1]) <= 1e-15 && fabs(e1[1]) <= 1e-15);
  ck_assert(fabs(fabs(e0[0] - e1[0]) - 2 * d[0][2]) <= 4e-6);
  const double R2 = 20e-6, dd = 30e-6;
  double lens = 2 * R2 * R2 * acos(dd / (2 * R2)) - dd / 2 * sqrt(4 * R2 * R2 - dd * dd);
  double uni = 2 * M_PI * R2 * R2 - lens, uni_len = 2 * (2 * M_PI - 2 * acos(dd / (2 * R2))) * R2;
  /* which closed curve is which: the one with the larger area is the pair */
  size_t kp = film_curve_area(&c, 1) > film_curve_area(&c, 2) ? 1 : 2, ks = 3 - kp;
  double exact_a[3] = {M_PI * 900e-12 / 2, uni, M_PI * 225e-12};
  double exact_l[3] = {M_PI * 30e-6, uni_len, 2 * M_PI * 15e-6};
  size_t which[3] = {0, kp, ks};
  double worst_a = 0, worst_l = 0, pair_dl = 0, radius[3] = {d[0][2], d[1][2], d[3][2]}, h = 4e-6;
  for (int j = 0; j < 3; j++) {
    double a = film_curve_area(&c, which[j]), l = film_curve_length(&c, which[j]);
    printf("tri_curves: curve %d (%s, %zu points): area %+.2e, length %+.2e of the exact\n", j,
           c.closed[which[j]] ? "closed" : "open", c.start[which[j] + 1] - c.start[which[j]], a / exact_a[j] - 1,
           l / exact_l[j] - 1);
    double tol = 0.25 * (h / radius[j]) * (h / radius[j]);
    worst_a = fmax(worst_a, fabs(a / exact_a[j] - 1) / tol);
    if (j == 1)
      pair_dl = l - exact_l[j];
    else
      worst_l = fmax(worst_l, fabs(l / exact_l[j] - 1) / tol);
  }
  film_curves_free(&c);
  film_contour_free(&fc);
  /* a dry annulus 60 .. 90 um about (120, 120) um: two closed curves, the
   * outer anticlockwise (+pi 90^2), the inner clockwise (-pi 60^2) */
  for (size_t i = 0; i < m.n; i++)
    f[i] = fabs(hypot(m.xy[2 * i] - 120e-6, m.xy[2 * i + 1] - 120e-6) - 75e-6) - 15e-6;
  ck_assert(film_contour_curves(m.n, m.xy, m.nt, m.tri, f, 0, &c) == 0);
  ck_assert_uint_eq(c.n, 2);
  ck_assert(c.closed[0] && c.closed[1]);
  double a0 = film_curve_area(&c, 0), a1 = film_curve_area(&c, 1);
  double ao = fmax(a0, a1), ai = fmin(a0, a1);
  printf("tri_curves: annulus: outer area %+.2e, inner %+.2e of +pi 90^2 and -pi 60^2 (tolerance (h / R)^2 / 4: "
         "4.9e-4, 1.1e-3); worst "
         "disc area error %.2f of its tolerance, round curve length %.2f of its; the pair's length %+.2f um "
         "(tolerance 8 um)\n",
         ao / (M_PI * 8100e-12) - 1, ai / (-M_PI * 3600e-12) - 1, worst_a, worst_l, pair_dl * 1e6);
  ck_assert(fabs(ao / (M_PI * 8100e-12) - 1) <= 0.25 * (h / 90e-6) * (h / 90e-6) &&
            fabs(ai / (-M_PI * 3600e-12) - 1) <= 0.25 * (h / 60e-6) * (h / 60e-6));
  ck_assert(worst_a <= 1 && worst_l <= 1 && fabs(pair_dl) <= 2 * h);
  film_curves_free(&c);
  free(f);
  tmesh_free(&m);
}
END_TEST

/* geo/film_sector.geo with the split at r_split (the mesh beyond it kept
 * whatever the band) for 45, 90 and 180 degrees, the fine region off the
 * axis as fig2_4's: the triangles tile the sector (their area against the
 * inscribed polygon's of the arc's nodes, tolerance 1e-9: the arc's nodes
 * are what the mesh has), every triangle lies wholly inside or outside
 * r_split (the split arc is an edge chain), and the outer flags sit on
 * the arc.  A 180 degree split once lost its inner arcs from the outer
 * surface's loop (gmsh's range -31 : -30 : -1 is empty) and failed. */
START_TEST(tri_split) {
  const double phis[3] = {45, 90, 180}, R = 350e-6, rs = 135e-6;
  for (int k = 0; k < 3; k++) {
    char msh[1200], err[4096];
    snprintf(msh, sizeof msh, "%s/trisurf_split_%g.msh", out_dir(), phis[k]);
    mesh_sector s = {.phi0 = phis[k], .R_out = R, .r_fine = 6e-6, .lc_fine = 1e-6, .lc_far = 12e-6,
                     .r_split = rs, .fine_x = 91e-6};
    tmesh m;
    ck_assert_msg(mesh_film_sector(&s, msh, &m.n, &m.xy, &m.nt, &m.tri, &m.outer, err, sizeof err) == 0,
                  "phi0 = %g: %s", phis[k], err);
    double area = 0;
    size_t straddle = 0, off_arc = 0, n_outer = 0;
    for (size_t t = 0; t < m.nt; t++) {
      const double *a = m.xy + 2 * m.tri[3 * t], *b = m.xy + 2 * m.tri[3 * t + 1], *c = m.xy + 2 * m.tri[3 * t + 2];
      area += 0.5 * fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
      int in = 0, out = 0;
      for (int v = 0; v < 3; v++) {
        double r = hypot(m.xy[2 * m.tri[3 * t + v]], m.xy[2 * m.tri[3 * t + v] + 1]);
        in += r < rs * (1 - 1e-9), out += r > rs * (1 + 1e-9);
      }
      straddle += in && out;
    }
    /* the inscribed polygon of the outer nodes: the sector's area less the
     * circular segments cut off between neighbouring arc nodes */
    double *ang = malloc(m.n * sizeof *ang);
    ck_assert(ang);
    for (size_t i = 0; i < m.n; i++)
      if (m.outer[i]) {
        double r = hypot(m.xy[2 * i], m.xy[2 * i + 1]);
        off_arc += fabs(r / R - 1) > 1e-9;
        double a = atan2(m.xy[2 * i + 1], m.xy[2 * i]);
        ang[n_outer++] = a < -1e-9 ? a + 2 * M_PI : fmax(a, 0);
      }
    for (size_t i = 1; i < n_outer; i++) /* insertion sort: a few hundred */
      for (size_t j = i; j > 0 && ang[j - 1] > ang[j]; j--) {
        double tmp = ang[j];
        ang[j] = ang[j - 1], ang[j - 1] = tmp;
      }
    double poly = 0;
    for (size_t i = 1; i < n_outer; i++) poly += 0.5 * R * R * sin(ang[i] - ang[i - 1]);
    double span = ang[n_outer - 1] - ang[0];
    printf("tri_split: phi0 = %g, r_split = 135 um: %zu nodes, %zu triangles, area %+.2e of the arc nodes' "
           "polygon (tolerance 1e-9), span of the arc %.9f of phi0, %zu triangles across r_split, %zu outer "
           "nodes off the arc\n", phis[k], m.n, m.nt, area / poly - 1, span / (phis[k] * M_PI / 180), straddle, off_arc);
    ck_assert(fabs(area / poly - 1) <= 1e-9);
    ck_assert(fabs(span / (phis[k] * M_PI / 180) - 1) <= 1e-9);
    ck_assert_uint_eq(straddle, 0);
    ck_assert_uint_eq(off_arc, 0);
    free(ang);
    tmesh_free(&m);
  }
}
END_TEST

int main(void) {
  named_test t[] = {{"tri_kernel", tri_kernel}, {"tri_hmat", tri_hmat}, {"tri_hertz", tri_hertz},
                    {"tri_disc", tri_disc},
                    {"tri_contour", tri_contour},
                    {"tri_spots", tri_spots}, {"tri_split", tri_split}, {"tri_curves", tri_curves},
                    {"tri_wedge", tri_wedge}, {"tri_tangent_kernel", tri_tangent_kernel},
                    {"tri_tangent_disc", tri_tangent_disc}, {"tri_tangent_wedge", tri_tangent_wedge},
                    {"tri_axicorr", tri_axicorr}, {"axi_transfer", axi_transfer}};
  return check_main("trisurf", 600, t, sizeof t / sizeof t[0]);
}
