/* interfero.c -- see interfero.h. */
#include "tools/interfero.h"

#include <complex.h>
#include <fftw3.h> /* after complex.h: fftw_complex is double complex */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/case_keys.h"

static const case_key interfero_keys_k[] = {
    NUM("optics", "n_liquid", DIM_NONE, "1.298", 1, 3, 0, "refractive index of the liquid (PFPE, thesis L364)"),
    NUM("optics", "n_substrate", DIM_NONE, "1.41", 1, 3, 0, "refractive index of the substrate on the light's side (a silicone layer: not in the thesis, an assumption)"),
    NUM("optics", "n_lens", DIM_NONE, "1.41", 1, 3, 0, "refractive index of the lens (silicone elastomer: not in the thesis, an assumption)"),
    NUM("optics", "wavelength", DIM_LENGTH, "450 nm", 0, INF, LO, "LED centre wavelength (thesis L366)"),
    NUM("optics", "bandwidth", DIM_LENGTH, "20 nm", 0, INF, 0, "LED bandwidth, FWHM in wavelength (not in the thesis: a typical blue LED's; 0 = one wavelength)"),
    NUM("optics", "NA", DIM_NONE, "0.45", 0, 1, 0, "numerical aperture of the objective (Olympus LUCPlanFL N 20x/0.45, thesis L367; 0 = normal incidence)"),
    NUM("optics", "pixel", DIM_LENGTH, "0.37 um", 0, INF, LO, "camera pixel projected into the sample (7.4 um / 20x: the camera's data sheet, an assumption)"),
    INT("optics", "supersample", "2", 1, 8, 0, "intensity samples per pixel and direction before the blur and the pixel average"),
    INT("optics", "image_px", "1004", 16, 8192, 0, "image width and height in pixels (the camera's 1004 x 1004)"),
    NUM("optics", "background", DIM_NONE, "0", 0, 1, 0, "incoherent background intensity from other interfaces (fraction of the incident light)"),
    NUM("optics", "frame_dt", DIM_TIME, "1 s", 0, INF, LO, "time between frames of the movie"),
    NUM("optics", "kymo_angle", DIM_NONE, "0", -360, 360, 0, "direction of the kymograph line from the image centre [degrees from +x]"),
    NUM("optics", "kymo_dt", DIM_TIME, "0.1 s", 0, INF, LO, "time between the kymograph's rows (each a strip of the image along its line)"),
};
const case_keys interfero_keys = CASE_KEYS(interfero_keys_k);

void interfero_read(const case_t *c, interfero_opts *o, interfero_movie *mv) {
  *mv = (interfero_movie){.npx = (size_t)case_int(c, "optics", "image_px"),
                          .frame_dt = case_num(c, "optics", "frame_dt"),
                          .kymo_dt = case_num(c, "optics", "kymo_dt"),
                          .kymo_angle = case_num(c, "optics", "kymo_angle") * M_PI / 180};
  *o = (interfero_opts){.n_l = case_num(c, "optics", "n_liquid"),
                        .n_sub = case_num(c, "optics", "n_substrate"),
                        .n_lens = case_num(c, "optics", "n_lens"),
                        .lambda0 = case_num(c, "optics", "wavelength"),
                        .fwhm = case_num(c, "optics", "bandwidth"),
                        .NA = case_num(c, "optics", "NA"),
                        .pixel = case_num(c, "optics", "pixel"),
                        .supersample = case_int(c, "optics", "supersample"),
                        .background = case_num(c, "optics", "background"),
                        .n_cone = 8,
                        .n_spec = 16};
}

/* LAPACK: the eigenvalues and eigenvectors of a symmetric tridiagonal matrix */
extern void dstev_(const char *jobz, const int *n, double *d, double *e, double *z, const int *ldz, double *work,
                   int *info);

/* Golub-Welsch: the n-point Gauss rule of the Jacobi matrix (diagonal 0,
 * off-diagonal off[k], k = 1..n-1) whose weight has unit mass: nodes x,
 * weights w */
static int gauss_rule(int n, double (*off)(int), double *x, double *w) {
  double *e = malloc((size_t)(n > 1 ? n - 1 : 1) * sizeof *e), *z = malloc((size_t)n * (size_t)n * sizeof *z);
  double *work = malloc((size_t)(2 * n > 2 ? 2 * n - 2 : 1) * sizeof *work);
  int info = -1;
  if (e && z && work) {
    for (int k = 0; k < n; k++) x[k] = 0;
    for (int k = 1; k < n; k++) e[k - 1] = off(k);
    dstev_("V", &n, x, e, z, &n, work, &info);
    for (int k = 0; k < n && !info; k++) w[k] = z[(size_t)k * (size_t)n] * z[(size_t)k * (size_t)n];
  }
  free(e), free(z), free(work);
  return info ? -1 : 0;
}
static double legendre_off(int k) { return k / sqrt(4.0 * k * k - 1); }
static double hermite_off(int k) { return sqrt((double)k); }

size_t interfero_nodes(const interfero_opts *o, double *w, double *cos_l, double *k) {
  int nc = o->NA > 0 ? o->n_cone : 1, ns = o->fwhm > 0 ? o->n_spec : 1;
  double xc[64], wc[64], xs[64], ws[64];
  if (nc > 64 || ns > 64) return 0;
  if (nc > 1) {
    if (gauss_rule(nc, legendre_off, xc, wc)) return 0;
    for (int i = 0; i < nc; i++) xc[i] = 0.5 * (xc[i] + 1); /* u on [0, 1]; the weights have unit sum */
  } else {
    xc[0] = 0, wc[0] = 1;
  }
  if (ns > 1) {
    if (gauss_rule(ns, hermite_off, xs, ws)) return 0;
  } else {
    xs[0] = 0, ws[0] = 1;
  }
  double k0 = 1 / o->lambda0, sk = o->fwhm / (2 * sqrt(2 * log(2.0)) * o->lambda0 * o->lambda0);
  double b = o->NA * o->NA / (o->n_l * o->n_l);
  size_t m = 0;
  for (int i = 0; i < nc; i++)
    for (int j = 0; j < ns; j++, m++) {
      w[m] = wc[i] * ws[j];
      cos_l[m] = sqrt(1 - b * xc[i]);
      k[m] = k0 + sk * xs[j];
    }
  return m;
}

double interfero_mean_cos(const interfero_opts *o, double h) {
  double w[4096], c[4096], k[4096], s = 0;
  size_t m = interfero_nodes(o, w, c, k);
  for (size_t q = 0; q < m; q++) s += w[q] * cos(4 * M_PI * o->n_l * h * c[q] * k[q]);
  return m ? s : NAN;
}

double interfero_intensity(const interfero_opts *o, double h) {
  double w[4096], c[4096], k[4096], s = 0;
  size_t m = interfero_nodes(o, w, c, k);
  double r1 = (o->n_sub - o->n_l) / (o->n_sub + o->n_l), r2 = (o->n_l - o->n_lens) / (o->n_l + o->n_lens);
  for (size_t q = 0; q < m; q++) {
    double complex e = cexp(_Complex_I * 4 * M_PI * o->n_l * h * c[q] * k[q]);
    double complex r = (r1 + r2 * e) / (1 + r1 * r2 * e);
    s += w[q] * creal(r * conj(r));
  }
  return m ? s + o->background : NAN;
}

int interfero_table_build(interfero_table *t, const interfero_opts *o, double h_max, double dh) {
  t->dh = dh;
  t->n = (size_t)(h_max / dh) + 2;
  t->val = malloc(t->n * sizeof *t->val);
  if (!t->val) return -1;
  for (size_t i = 0; i < t->n; i++) t->val[i] = interfero_intensity(o, dh * (double)i);
  return 0;
}

double interfero_table_eval(const interfero_table *t, double h) {
  if (!(h > 0)) return t->val[0];
  double s = h / t->dh;
  if (s >= (double)(t->n - 1)) return t->val[t->n - 1];
  size_t i = (size_t)s;
  double a = s - (double)i;
  return (1 - a) * t->val[i] + a * t->val[i + 1];
}

void interfero_table_free(interfero_table *t) {
  free(t->val);
  t->val = NULL;
}

/* the Airy disc at radius r, (2 J1(v) / v)^2 */
static double airy(double v) { return v < 1e-8 ? 1.0 : pow(2 * j1(v) / v, 2); }

int interfero_blur(const interfero_opts *o, double *f, size_t nx, size_t ny, double dx) {
  if (!(o->NA > 0)) return 0;
  size_t Mx = 2 * nx, My = 2 * ny, Mh = Mx / 2 + 1, N = Mx * My;
  double *a = fftw_malloc(N * sizeof *a), *kr = fftw_malloc(N * sizeof *kr);
  fftw_complex *A = fftw_malloc(My * Mh * sizeof *A), *K = fftw_malloc(My * Mh * sizeof *K);
  if (!a || !kr || !A || !K) {
    fftw_free(a), fftw_free(kr), fftw_free(A), fftw_free(K);
    return -1;
  }
  /* the kernel: the Airy disc out to 8 first-zero radii, each cell averaged
   * over 3 x 3 samples, wrapped onto the periodic grid, unit sum */
  double r0 = 0.61 * o->lambda0 / o->NA, R = 8 * r0, sc = 2 * M_PI * o->NA / o->lambda0, sum = 0;
  long m = (long)ceil(R / dx);
  memset(kr, 0, N * sizeof *kr);
  for (long j = -m; j <= m; j++)
    for (long i = -m; i <= m; i++) {
      double v = 0;
      for (int sj = -1; sj <= 1; sj++)
        for (int si = -1; si <= 1; si++) {
          double x = (i + si / 3.0) * dx, y = (j + sj / 3.0) * dx, r = hypot(x, y);
          if (r <= R) v += airy(sc * r) / 9;
        }
      size_t ii = (size_t)((i % (long)Mx + (long)Mx) % (long)Mx), jj = (size_t)((j % (long)My + (long)My) % (long)My);
      kr[jj * Mx + ii] += v;
      sum += v;
    }
  for (size_t q = 0; q < N; q++) kr[q] /= sum * (double)N; /* unit sum; the 1/N of the inverse transform */
  /* the image mirrored about its edges (even extension): the blurred
   * extension has the same symmetry, so the crop keeps the mean */
  for (size_t j = 0; j < My; j++) {
    size_t sj = j < ny ? j : My - 1 - j;
    for (size_t i = 0; i < Mx; i++) a[j * Mx + i] = f[sj * nx + (i < nx ? i : Mx - 1 - i)];
  }
  fftw_plan pk = fftw_plan_dft_r2c_2d((int)My, (int)Mx, kr, K, FFTW_ESTIMATE);
  fftw_plan pa = fftw_plan_dft_r2c_2d((int)My, (int)Mx, a, A, FFTW_ESTIMATE);
  fftw_plan pb = fftw_plan_dft_c2r_2d((int)My, (int)Mx, A, a, FFTW_ESTIMATE);
  fftw_execute(pk);
  fftw_execute(pa);
  for (size_t q = 0; q < My * Mh; q++) A[q] *= K[q];
  fftw_execute(pb);
  for (size_t j = 0; j < ny; j++) memcpy(f + j * nx, a + j * Mx, nx * sizeof *f);
  fftw_destroy_plan(pk), fftw_destroy_plan(pa), fftw_destroy_plan(pb);
  fftw_free(a), fftw_free(kr), fftw_free(A), fftw_free(K);
  return 0;
}

void interfero_bin(const double *f, size_t nx, size_t ny, int ss, double *out) {
  size_t fx = nx * (size_t)ss;
  double s2 = 1.0 / (ss * ss);
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++) {
      double s = 0;
      for (int b = 0; b < ss; b++)
        for (int a = 0; a < ss; a++) s += f[(j * (size_t)ss + (size_t)b) * fx + i * (size_t)ss + (size_t)a];
      out[j * nx + i] = s * s2;
    }
}

int interfero_image_strip(const interfero_opts *o, const interfero_table *t,
                          double (*hfun)(void *ctx, double x, double y), void *ctx, size_t nx, size_t ny, double i0,
                          double angle, double *out) {
  int ss = o->supersample > 0 ? o->supersample : 1;
  size_t fx = nx * (size_t)ss, fy = ny * (size_t)ss;
  double dx = o->pixel / ss, ca = cos(angle), sa = sin(angle);
  /* fine point (a, b) of pixel (i, j): the pixel centre + ((a + 1/2)/ss - 1/2) pixel */
  double ox = i0 * o->pixel - 0.5 * (double)(ss - 1) * dx, oy = -0.5 * (double)(fy - 1) * dx;
  double *f = malloc(fx * fy * sizeof *f);
  if (!f) return -1;
  for (size_t j = 0; j < fy; j++)
    for (size_t i = 0; i < fx; i++) {
      double u = ox + (double)i * dx, v = oy + (double)j * dx;
      f[j * fx + i] = interfero_table_eval(t, hfun(ctx, u * ca - v * sa, u * sa + v * ca));
    }
  int rc = interfero_blur(o, f, fx, fy, dx);
  if (!rc) interfero_bin(f, nx, ny, ss, out);
  free(f);
  return rc;
}

int interfero_image(const interfero_opts *o, const interfero_table *t, double (*hfun)(void *ctx, double x, double y),
                    void *ctx, size_t npx, double *out) {
  return interfero_image_strip(o, t, hfun, ctx, npx, npx, -0.5 * (double)(npx - 1), 0, out);
}

double interfero_radial_h(void *ctx, double x, double y) {
  const interfero_radial *p = ctx;
  double rr = hypot(x, y);
  if (!(rr < p->r[p->n - 1])) return p->h[p->n - 1];
  size_t lo = 0, hi = p->n - 1; /* bisection: r ascending */
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (p->r[mid] <= rr)
      lo = mid;
    else
      hi = mid;
  }
  double a = (rr - p->r[lo]) / (p->r[hi] - p->r[lo]);
  return (1 - a) * p->h[lo] + a * p->h[hi];
}

int interfero_image_radial(const interfero_opts *o, const interfero_table *t, const double *r, const double *h,
                           size_t n, size_t npx, double *out) {
  interfero_radial p = {r, h, n};
  return interfero_image(o, t, interfero_radial_h, &p, npx, out);
}
