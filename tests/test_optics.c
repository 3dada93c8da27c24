/* test_optics.c -- the synthetic interferograms (tools/interfero.h; issue 21).
 *
 *  wedge     a wedge film h = alpha (x - x0), one wavelength, NA 0, no blur:
 *      the spacing of the dark fringes along x equals lambda / (2 n_l alpha)
 *      within 1% (alpha = 5e-3, 10 fringes over the 371 um image; the
 *      minima located to sub-pixel by a parabola through three pixels).
 *  contrast  the fringe term's quadrature against its closed forms (to
 *      1e-9): over the spectrum cos(phi0) exp(-(4 pi n h sigma_k)^2 / 2),
 *      over the cone (2/b)[c sin(a c)/a + cos(a c)/a^2] from sqrt(1-b) to
 *      1; and the fringe visibility (I_max - I_min)/(I_max + I_min) over
 *      one fringe at h = 1.5 um falls strictly with the bandwidth (0, 10,
 *      20, 40 nm) and with the NA (0, 0.2, 0.45, 0.8), each within 0.01 of
 *      the visibility of the two-beam formula I ~ 1 - <cos phi> with the
 *      closed forms (the Airy sum differs from two beams by ~2 r^2).
 *  dark      h = 0 is dark: I(0) = 0 to 1e-30 with silicone on both sides,
 *      and with unequal indices I(0) is the lens-substrate interface's
 *      reflectance ((n_sub - n_lens)/(n_sub + n_lens))^2 to 1e-12
 *      relative (the film has vanished); the first bright fringe is at
 *      h = lambda / (4 n_l) to 0.1%.
 *  radial    the image of an axisymmetric film (a dry spot in a 100 nm film,
 *      blurred with the NA 0.45 PSF) is symmetric under x <-> y, x -> -x
 *      and y -> -y to 1e-12 of its maximum.
 *  strip     the kymograph's strip (interfero_image_strip: a strip along
 *      the line, starting a PSF's reach before the centre, its middle row)
 *      equals the full image's row through the centre, pixel for pixel,
 *      to 1e-12 of the maximum, away from the image's far edge (201 x 201
 *      pixels, the radial film of `radial`).
 *  psf       the blur conserves the mean intensity of a random image to
 *      1e-12 relative, keeps a uniform image uniform to 1e-12, and a point's
 *      image has its first dark ring at the Airy radius 0.61 lambda / NA
 *      within one grid spacing.
 */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check_main.h"
#include "tools/interfero.h"

static interfero_opts base_opts(void) {
  return (interfero_opts){.n_l = 1.298, .n_sub = 1.41, .n_lens = 1.41, .lambda0 = 450e-9, .fwhm = 20e-9,
                          .NA = 0.45, .pixel = 0.37e-6, .supersample = 2, .background = 0, .n_cone = 8,
                          .n_spec = 16};
}

typedef struct {
  double alpha, x0;
} wedge_film;

static double wedge_h(void *ctx, double x, double y) {
  const wedge_film *w = ctx;
  (void)y;
  return w->alpha * (x - w->x0);
}

START_TEST(wedge) {
  interfero_opts o = base_opts();
  o.fwhm = 0, o.NA = 0, o.supersample = 1;
  const size_t npx = 1004;
  double half = 0.5 * (double)npx * o.pixel;
  wedge_film w = {5e-3, -half - o.pixel};
  interfero_table t;
  ck_assert(interfero_table_build(&t, &o, w.alpha * 2.2 * half, 0.01e-9) == 0);
  double *img = malloc(npx * npx * sizeof *img);
  ck_assert(img && interfero_image(&o, &t, wedge_h, &w, npx, img) == 0);
  const double *row = img + (npx / 2) * npx;
  double first = NAN, last = NAN;
  int count = 0;
  for (size_t i = 1; i + 1 < npx; i++)
    if (row[i] < row[i - 1] && row[i] <= row[i + 1]) { /* a dark fringe: parabola through three pixels */
      double d = row[i - 1] - 2 * row[i] + row[i + 1], s = d > 0 ? 0.5 * (row[i - 1] - row[i + 1]) / d : 0;
      double x = ((double)i + s - 0.5 * (double)(npx - 1)) * o.pixel;
      if (!count) first = x;
      last = x, count++;
    }
  double spacing = (last - first) / (count - 1), expect = o.lambda0 / (2 * o.n_l * w.alpha);
  printf("wedge: alpha = %g, %d dark fringes, spacing %.4f um against lambda / (2 n alpha) = %.4f um (%+.3f%%, "
         "tolerance 1%%)\n", w.alpha, count, spacing * 1e6, expect * 1e6, 100 * (spacing / expect - 1));
  ck_assert(count >= 5);
  ck_assert(fabs(spacing / expect - 1) <= 0.01);
  free(img);
  interfero_table_free(&t);
}
END_TEST

/* the closed forms of <cos phi> at h: over the spectrum (NA 0) or over the
 * cone (one wavelength) */
static double closed_cos(const interfero_opts *o, double h) {
  if (o->NA == 0) {
    double sk = o->fwhm / (2 * sqrt(2 * log(2.0)) * o->lambda0 * o->lambda0);
    return cos(4 * M_PI * o->n_l * h / o->lambda0) * exp(-0.5 * pow(4 * M_PI * o->n_l * h * sk, 2));
  }
  double a = 4 * M_PI * o->n_l * h / o->lambda0, b = o->NA * o->NA / (o->n_l * o->n_l), c0 = sqrt(1 - b);
  double F1 = sin(a) / a + cos(a) / (a * a), F0 = c0 * sin(a * c0) / a + cos(a * c0) / (a * a);
  return 2 / b * (F1 - F0);
}

/* the two-beam intensity I ~ 1 - <cos phi> with the closed forms */
static double two_beam(const interfero_opts *o, double h) { return 1 - closed_cos(o, h); }

/* (I_max - I_min) / (I_max + I_min) of I(o, h) over one fringe centred at h */
static double visibility(const interfero_opts *o, double h, double (*I)(const interfero_opts *, double)) {
  double per = o->lambda0 / (2 * o->n_l), lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i <= 400; i++) {
    double v = I(o, h - per / 2 + per * i / 400.0);
    lo = fmin(lo, v), hi = fmax(hi, v);
  }
  return (hi - lo) / (hi + lo);
}

/* the visibility at h over a series of bandwidths (NA 0) or of NAs (one
 * wavelength), printed against the two-beam formula's; asserts that it
 * falls strictly; returns the largest |V - V_formula| */
static double visibility_series(const interfero_opts *o, double h, const double *vals, int nv, int of_na) {
  double prev = INFINITY, dev = 0;
  for (int i = 0; i < nv; i++) {
    interfero_opts v = *o;
    if (of_na)
      v.fwhm = 0, v.NA = vals[i];
    else
      v.NA = 0, v.fwhm = vals[i];
    double V = visibility(&v, h, interfero_intensity), E = visibility(&v, h, two_beam);
    printf(" %.4f (%.4f)", V, E);
    ck_assert_msg(V < prev, "the visibility did not fall with the %s", of_na ? "NA" : "bandwidth");
    dev = fmax(dev, fabs(V - E)), prev = V;
  }
  return dev;
}

START_TEST(contrast) {
  interfero_opts o = base_opts();
  double worst_s = 0, worst_c = 0;
  for (int i = 1; i <= 4; i++) {
    double h = 0.5e-6 * i;
    interfero_opts s = o; /* the spectrum alone */
    s.NA = 0;
    worst_s = fmax(worst_s, fabs(interfero_mean_cos(&s, h) - closed_cos(&s, h)));
    interfero_opts cn = o; /* the cone alone */
    cn.fwhm = 0;
    worst_c = fmax(worst_c, fabs(interfero_mean_cos(&cn, h) - closed_cos(&cn, h)));
  }
  printf("contrast: the fringe term's quadrature against the closed forms at h = 0.5-2 um: spectrum %.2e, cone "
         "%.2e (tolerance 1e-9)\n", worst_s, worst_c);
  ck_assert(worst_s <= 1e-9 && worst_c <= 1e-9);
  const double h = 1.5e-6, bw[] = {0, 10e-9, 20e-9, 40e-9}, na[] = {0, 0.2, 0.45, 0.8};
  printf("contrast: visibility at h = 1.5 um (NA 0) against the two-beam formula's, bandwidth 0/10/20/40 nm:");
  double dev = visibility_series(&o, h, bw, 4, 0);
  printf("; one wavelength, NA 0/0.2/0.45/0.8:");
  dev = fmax(dev, visibility_series(&o, h, na, 4, 1));
  printf("; largest |V - V_formula| %.4f (tolerance 0.01: the Airy sum's terms beyond the two beams, ~2 r^2 = "
         "0.3%%)\n", dev);
  ck_assert(dev <= 0.01);
}
END_TEST

START_TEST(dark) {
  interfero_opts o = base_opts();
  double I0 = interfero_intensity(&o, 0);
  interfero_opts u = o;
  u.n_lens = 1.52; /* glass against the silicone substrate */
  double Iu = interfero_intensity(&u, 0), Ru = pow((u.n_sub - u.n_lens) / (u.n_sub + u.n_lens), 2);
  interfero_opts m = o;
  m.fwhm = 0, m.NA = 0;
  double hb = m.lambda0 / (4 * m.n_l), best = 0, hbest = 0;
  for (int i = 0; i <= 20000; i++) {
    double hh = hb * (0.5 + i / 20000.0), I = interfero_intensity(&m, hh);
    if (I > best) best = I, hbest = hh;
  }
  printf("dark: I(0) = %.3e with silicone on both sides (tolerance 1e-30), %.12e against the lens-substrate "
         "reflectance %.12e with a glass lens (%.1e, tolerance 1e-12); first bright fringe at %.3f nm against "
         "lambda / (4 n) = %.3f nm (tolerance 0.1%%), I/I_max at h* = 10 nm: %.3f\n", I0, Iu, Ru, fabs(Iu / Ru - 1),
         hbest * 1e9, hb * 1e9, interfero_intensity(&m, 10e-9) / best);
  ck_assert(I0 <= 1e-30);
  ck_assert(fabs(Iu / Ru - 1) <= 1e-12);
  ck_assert(fabs(hbest / hb - 1) <= 1e-3);
}
END_TEST

START_TEST(radial) {
  interfero_opts o = base_opts();
  const size_t n = 2001, npx = 256;
  double r[2001], h[2001];
  for (size_t i = 0; i < n; i++) { /* a dry spot of 20 um in a film that thickens outward */
    r[i] = 60e-6 * (double)i / (double)(n - 1);
    h[i] = r[i] < 20e-6 ? 5e-9 : 5e-9 + 100e-9 * tanh((r[i] - 20e-6) / 2e-6) + 2e-3 * (r[i] - 20e-6);
  }
  interfero_table t;
  ck_assert(interfero_table_build(&t, &o, 200e-9, 0.01e-9) == 0);
  double *img = malloc(npx * npx * sizeof *img);
  ck_assert(img && interfero_image_radial(&o, &t, r, h, n, npx, img) == 0);
  double mx = 0, dev = 0;
  for (size_t q = 0; q < npx * npx; q++) mx = fmax(mx, img[q]);
  for (size_t j = 0; j < npx; j++)
    for (size_t i = 0; i < npx; i++) {
      double v = img[j * npx + i];
      dev = fmax(dev, fabs(v - img[i * npx + j]));
      dev = fmax(dev, fabs(v - img[j * npx + (npx - 1 - i)]));
      dev = fmax(dev, fabs(v - img[(npx - 1 - j) * npx + i]));
    }
  printf("radial: 256 x 256 image of an axisymmetric film, NA 0.45 blur: largest asymmetry %.2e of the maximum "
         "(tolerance 1e-12)\n", dev / mx);
  ck_assert(dev <= 1e-12 * mx);
  free(img);
  interfero_table_free(&t);
}
END_TEST

START_TEST(strip) {
  interfero_opts o = base_opts();
  const size_t n = 2001, npx = 201, half = (npx - 1) / 2;
  double r[2001], h[2001];
  for (size_t i = 0; i < n; i++) {
    r[i] = 60e-6 * (double)i / (double)(n - 1);
    h[i] = r[i] < 10e-6 ? 5e-9 : 5e-9 + 100e-9 * tanh((r[i] - 10e-6) / 2e-6) + 2e-3 * (r[i] - 10e-6);
  }
  interfero_table t;
  ck_assert(interfero_table_build(&t, &o, 200e-9, 0.01e-9) == 0);
  size_t reach = (size_t)ceil(8 * 0.61 * o.lambda0 / o.NA / o.pixel) + 4, sy = 2 * reach + 1, sx = half + 1 + reach;
  double *img = malloc(npx * npx * sizeof *img), *st = malloc(sx * sy * sizeof *st);
  ck_assert(img && st && interfero_image_radial(&o, &t, r, h, n, npx, img) == 0);
  ck_assert(interfero_image_strip(&o, &t, interfero_radial_h, &(interfero_radial){r, h, n}, sx, sy, -(double)reach, 0, st) == 0);
  double mx = 0, dev = 0;
  for (size_t q = 0; q < npx * npx; q++) mx = fmax(mx, img[q]);
  for (size_t k = 0; k + reach <= half; k++)
    dev = fmax(dev, fabs(st[(sy / 2) * sx + reach + k] - img[half * npx + half + k]));
  printf("strip: the kymograph strip's middle row against the image's row through the centre, %zu pixels: "
         "%.2e of the maximum (tolerance 1e-12)\n", half + 1 - reach, dev / mx);
  ck_assert(dev <= 1e-12 * mx);
  free(img), free(st);
  interfero_table_free(&t);
}
END_TEST

START_TEST(psf) {
  interfero_opts o = base_opts();
  const size_t nx = 300, ny = 220;
  double dx = 0.05e-6, *f = malloc(nx * ny * sizeof *f), *g = malloc(nx * ny * sizeof *g);
  ck_assert(f && g);
  srand(7);
  double m0 = 0, m1 = 0;
  for (size_t q = 0; q < nx * ny; q++) f[q] = g[q] = rand() / (double)RAND_MAX, m0 += f[q];
  ck_assert(interfero_blur(&o, f, nx, ny, dx) == 0);
  for (size_t q = 0; q < nx * ny; q++) m1 += f[q];
  for (size_t q = 0; q < nx * ny; q++) g[q] = 0.7;
  ck_assert(interfero_blur(&o, g, nx, ny, dx) == 0);
  double un = 0;
  for (size_t q = 0; q < nx * ny; q++) un = fmax(un, fabs(g[q] / 0.7 - 1));
  for (size_t q = 0; q < nx * ny; q++) g[q] = 0;
  size_t ci = nx / 2, cj = ny / 2;
  g[cj * nx + ci] = 1;
  ck_assert(interfero_blur(&o, g, nx, ny, dx) == 0);
  double rz = NAN;
  for (size_t i = ci + 1; i + 1 < nx; i++)
    if (g[cj * nx + i] < g[cj * nx + i - 1] && g[cj * nx + i] <= g[cj * nx + i + 1]) {
      rz = (double)(i - ci) * dx;
      break;
    }
  double ra = 0.61 * o.lambda0 / o.NA;
  printf("psf: mean of a random image %.3e relative change (tolerance 1e-12), uniform image %.2e (1e-12); a "
         "point's first dark ring at %.3f um against 0.61 lambda / NA = %.3f um (tolerance one spacing, %.2f um)\n",
         fabs(m1 / m0 - 1), un, rz * 1e6, ra * 1e6, dx * 1e6);
  ck_assert(fabs(m1 / m0 - 1) <= 1e-12);
  ck_assert(un <= 1e-12);
  ck_assert(fabs(rz - ra) <= dx);
  free(f), free(g);
}
END_TEST

int main(void) {
  const named_test tests[] = {
      {"wedge", wedge}, {"contrast", contrast}, {"dark", dark}, {"radial", radial}, {"strip", strip}, {"psf", psf}};
  return check_main("optics", 120, tests, sizeof tests / sizeof tests[0]);
}
