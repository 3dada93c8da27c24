/* interfero.h -- synthetic reflection-interference images of a thin liquid
 * film, as the thesis's microscope sees it (thesis 2.3, L366-368: an
 * incoherent 450 nm LED, a 20x / NA 0.45 objective, a CCD; the film viewed
 * through the substrate from beneath).
 *
 * Optics (README, "Synthetic interferograms", and ../shared/MODELS-3D.md G.3):
 *  - The film (index n_l, thickness h) lies between the substrate (n_sub, on
 *    the light's side) and the lens (n_lens).  Its reflectance is the thin
 *    film's Airy sum, r = (r1 + r2 e^{i phi}) / (1 + r1 r2 e^{i phi}), with
 *    the normal-incidence Fresnel amplitudes r1 = (n_sub - n_l)/(n_sub + n_l),
 *    r2 = (n_l - n_lens)/(n_l + n_lens) and phi = 4 pi n_l h cos(theta_l) /
 *    lambda; I = |r|^2 + I_bg.  With n_sub = n_lens (silicone on both
 *    sides) h = 0 is exactly dark, and to first order in the small r's
 *    I = 4 r1^2 sin^2(phi / 2): fringes of period lambda / (2 n_l cos theta_l).
 *  - The illumination fills the objective's pupil uniformly: the pupil
 *    coordinate rho = sin(theta_0) / NA is uniform over the unit disc, so
 *    u = rho^2 is uniform on [0, 1] and cos(theta_l) = sqrt(1 - NA^2 u /
 *    n_l^2) (Gauss-Legendre in u).
 *  - The LED's spectrum is Gaussian in wavenumber k = 1 / lambda, centre
 *    1 / lambda0, standard deviation sigma_k = FWHM_lambda / (2 sqrt(2 ln 2)
 *    lambda0^2) (Gauss-Hermite in k).
 *  - The fringe term then averages to closed forms that the tests check the
 *    quadrature against: over the spectrum, <cos phi> = cos(phi0) exp(-(4 pi
 *    n_l h c sigma_k)^2 / 2); over the cone, <cos(a c)> = (2 / b) [c sin(a c)
 *    / a + cos(a c) / a^2] from c_min to 1, a = 4 pi n_l h / lambda, b =
 *    NA^2 / n_l^2, c_min = sqrt(1 - b).
 *  - The image: I evaluated on a grid `supersample` times finer than the
 *    camera's projected pixel, blurred with the objective's PSF (the Airy
 *    disc (2 J1(v) / v)^2, v = 2 pi NA r / lambda0, normalised to unit sum
 *    on that grid, by FFT on the image mirrored about its edges, so that the
 *    mean intensity is conserved), then averaged over each pixel.
 * Limits: scalar, normal-incidence Fresnel amplitudes (the angle enters the
 * phase only; at NA 0.45 the amplitudes change by < 2%); no polarisation;
 * the surfaces are taken parallel (the local slope of h, at most ~1e-3
 * here, is ignored); other interfaces only as a flat background I_bg. */
#ifndef WETAD_INTERFERO_H
#define WETAD_INTERFERO_H

#include <stddef.h>

#include "base/case.h"

typedef struct {
  double n_l, n_sub, n_lens; /* refractive indices: liquid, substrate (light's side), lens */
  double lambda0;            /* LED centre wavelength [m] */
  double fwhm;               /* LED bandwidth, full width at half maximum in wavelength [m] (0: one wavelength) */
  double NA;                 /* objective's numerical aperture (0: normal incidence only) */
  double pixel;              /* camera pixel projected into the sample [m] */
  int supersample;           /* fine grid points per pixel and direction */
  double background;         /* incoherent background intensity I_bg [-] */
  int n_cone, n_spec;        /* quadrature points over the cone and the spectrum */
} interfero_opts;

/* the movie: image size, time between frames, the kymograph's line */
typedef struct {
  size_t npx;          /* image width and height [pixels] */
  double frame_dt;     /* [s] */
  double kymo_dt;      /* the kymograph's time resolution [s] */
  double kymo_angle;   /* the kymograph's line from the centre [rad from +x] */
} interfero_movie;

/* [optics] case keys and their reading */
extern const case_keys interfero_keys;
void interfero_read(const case_t *c, interfero_opts *o, interfero_movie *mv);

/* the quadrature of o: weights and values of cos(theta_l) and k = 1 / lambda
 * (n_cone * n_spec nodes; arrays of that size); the count */
size_t interfero_nodes(const interfero_opts *o, double *w, double *cos_l, double *k);
/* <cos phi> over the quadrature at thickness h (the fringe term) */
double interfero_mean_cos(const interfero_opts *o, double h);
/* the averaged reflectance I(h) + I_bg at thickness h */
double interfero_intensity(const interfero_opts *o, double h);

/* a table of I(h) on [0, h_max] at spacing dh (n = h_max / dh + 1 values),
 * then evaluated by linear interpolation (h > h_max: the last value) */
typedef struct {
  double dh;
  size_t n;
  double *val;
} interfero_table;
int interfero_table_build(interfero_table *t, const interfero_opts *o, double h_max, double dh);
double interfero_table_eval(const interfero_table *t, double h);
void interfero_table_free(interfero_table *t);

/* Blur the nx x ny image f (row-major, spacing dx) with the Airy PSF of o in
 * place (mirror-extended FFT; the mean is conserved to round-off).  0, or
 * -1 out of memory. */
int interfero_blur(const interfero_opts *o, double *f, size_t nx, size_t ny, double dx);
/* The camera image (npx x npx pixels of o->pixel, row-major, y up the
 * rows, the image centre at x = y = 0, between the middle pixels) of the
 * film h(x, y) [m] (hfun(ctx, x, y)): its intensity from the table t on the
 * supersampled grid, blurred, pixel-averaged.  0, or -1 out of memory. */
int interfero_image(const interfero_opts *o, const interfero_table *t, double (*hfun)(void *ctx, double x, double y),
                    void *ctx, size_t npx, double *out);
/* The same on an nx x ny strip of pixels whose pixel (i, j) is centred at
 * x = (i + i0) pixel, y = (j - (ny - 1) / 2) pixel in a frame rotated by
 * `angle` from the film's (the kymograph's line: i0 = 0 puts pixel 0 on the
 * centre).  The blur mirrors the strip about its edges: within the PSF's
 * reach of its long edges the strip is not the full image (keep ny well
 * above 2 x 8 x 0.61 lambda / NA / pixel; the rows in the middle are). */
int interfero_image_strip(const interfero_opts *o, const interfero_table *t,
                          double (*hfun)(void *ctx, double x, double y), void *ctx, size_t nx, size_t ny, double i0,
                          double angle, double *out);
/* an axisymmetric film h(r) (n points, r ascending from 0; linear in
 * between, the last value beyond), and its h(x, y) for interfero_image
 * (ctx: an interfero_radial) */
typedef struct {
  const double *r, *h;
  size_t n;
} interfero_radial;
double interfero_radial_h(void *ctx, double x, double y);
/* the image of such a film */
int interfero_image_radial(const interfero_opts *o, const interfero_table *t, const double *r, const double *h,
                           size_t n, size_t npx, double *out);

/* Average ss x ss blocks of the (ss nx) x (ss ny) image f into the nx x ny
 * image out. */
void interfero_bin(const double *f, size_t nx, size_t ny, int ss, double *out);

#endif
