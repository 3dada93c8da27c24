/* specop.c -- see specop.h. */
#include "solid/specop.h"

#include <fftw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* LAPACK */
void dgels_(const char *trans, const int *m, const int *n, const int *nrhs, double *a, const int *lda, double *b,
            const int *ldb, double *work, const int *lwork, int *info);

typedef struct {
  size_t nx, ny, mx, nq; /* grid, extended x (2 (nx - 1)), r2c columns (ny / 2 + 1) */
  double dx, dy;
  double *sym;           /* mx x nq: Gd / (mx ny) (the inverse FFT's scale folded in) */
  double *ext;           /* mx x ny */
  fftw_complex *spec;    /* mx x nq */
  fftw_plan fwd, bwd;
} spec_ctx;

double specop_symbol(double k, double Estar, double nu, double H) {
  double g = 2 / (Estar * k);
  if (!(H > 0)) return g;
  double t = k * H;
  if (t > 20) return g; /* the layer's factor is 1 to round-off */
  double ka = 3 - 4 * nu;
  return g * (ka * sinh(2 * t) - 2 * t) / (ka * cosh(2 * t) + 2 * t * t + (1 + ka * ka) / 2);
}

/* the hat's transform, sinc^2 (kappa d / 2) */
static double hat(double kappa, double d) {
  double z = kappa * d / 2;
  if (fabs(z) < 1e-8) return 1;
  double s = sin(z) / z;
  return s * s;
}

/* Gd(kx, ky) with its aliases; 0 at k = 0 (the caller's gauge) */
static double discrete(double kx, double ky, double dx, double dy, double Estar, double nu, double H) {
  double sum = 0;
  int M = SPECOP_ALIAS;
  for (int a = -M; a <= M; a++) {
    double kxa = kx + 2 * M_PI * a / dx, sx = hat(kxa, dx);
    if (sx == 0 || (a != 0 && kx == 0)) continue; /* the hat's zeros at the aliases of kx = 0 */
    for (int b = -M; b <= M; b++) {
      if (b != 0 && ky == 0) continue;
      double kyb = ky + 2 * M_PI * b / dy, k = hypot(kxa, kyb);
      if (k == 0) continue;
      sum += specop_symbol(k, Estar, nu, H) * sx * hat(kyb, dy);
    }
  }
  return sum;
}

static void spec_apply_raw(const spec_ctx *s, const double *q, double *u, int inverse) {
  size_t nx = s->nx, ny = s->ny, mx = s->mx;
  for (size_t i = 0; i < nx; i++) memcpy(s->ext + i * ny, q + i * ny, ny * sizeof *q);
  for (size_t i = 1; i + 1 < nx; i++) memcpy(s->ext + (mx - i) * ny, q + i * ny, ny * sizeof *q);
  fftw_execute(s->fwd);
  double norm = 1.0 / ((double)mx * (double)ny);
  for (size_t k = 0; k < mx * s->nq; k++) {
    double f = inverse ? norm * norm / s->sym[k] : s->sym[k];
    s->spec[k][0] *= f, s->spec[k][1] *= f;
  }
  fftw_execute(s->bwd);
  memcpy(u, s->ext, nx * ny * sizeof *u);
}

static void spec_apply(const surfop *op, const double *q, double *u) { spec_apply_raw(op->ctx, q, u, 0); }

void specop_solve(const surfop *op, const double *u, double *q) { spec_apply_raw(op->ctx, u, q, 1); }

double specop_discrete(const surfop *op, size_t p, size_t q) {
  const spec_ctx *s = op->ctx;
  return s->sym[p * s->nq + q] * (double)s->mx * (double)s->ny;
}

static void spec_destroy(surfop *op) {
  spec_ctx *s = op->ctx;
  if (!s) return;
  if (s->fwd) fftw_destroy_plan(s->fwd);
  if (s->bwd) fftw_destroy_plan(s->bwd);
  fftw_free(s->ext), fftw_free(s->spec);
  free(s->sym), free(s);
  op->ctx = NULL;
}

/* the near field: row r (the response node), the columns of the loads
 * within SPECOP_NEAR in i and j (periodic in j), each with its mirror
 * image folded in; K the response of the extended periodic grid to a unit
 * nodal load at its origin (mx x ny); with keep_sum the diagonal takes the
 * rest of the row's sum over the whole extended grid (Ksum), so that the
 * truncated operator keeps the k = 0 value */
static int near_field(size_t **ia_, size_t **ja_, double **va_, const spec_ctx *s, const double *K, int keep_sum,
                      double Ksum) {
  size_t nx = s->nx, ny = s->ny, mx = s->mx, R = SPECOP_NEAR, w = 2 * R + 1, n = nx * ny;
  size_t *ia = *ia_ = malloc((n + 1) * sizeof *ia), *ja = *ja_ = malloc(n * w * w * sizeof *ja);
  double *va = *va_ = malloc(n * w * w * sizeof *va);
  if (!ia || !ja || !va) return -1;
  size_t p = 0;
  for (size_t i = 0; i < nx; i++)
    for (size_t j = 0; j < ny; j++) {
      ia[i * ny + j] = p;
      size_t pd = p;
      double sum = 0;
      size_t i0 = i >= R ? i - R : 0, i1 = i + R < nx ? i + R : nx - 1;
      for (size_t il = i0; il <= i1; il++)
        for (size_t d = 0; d < w; d++) {
          size_t jl = (j + ny + d - R) % ny, dj = (j + ny - jl) % ny;
          /* the load at (il, jl) and its image at mx - il (none on a mirror plane) */
          double v = K[((i + mx - il) % mx) * ny + dj];
          if (il > 0 && il + 1 < nx) v += K[((i + il) % mx) * ny + dj];
          if (il == i && jl == j) pd = p;
          ja[p] = il * ny + jl, va[p] = v, sum += v, p++;
        }
      if (keep_sum) va[pd] += Ksum - sum;
    }
  ia[n] = p;
  return 0;
}

/* the response of the extended periodic grid to a unit nodal load at its
 * origin under the symbol sym (or its inverse) */
static void kernel(spec_ctx *s, double *K, int inverse) {
  size_t mx = s->mx, ny = s->ny, nq = s->nq;
  double norm = 1.0 / ((double)mx * (double)ny);
  memset(s->ext, 0, mx * ny * sizeof *s->ext);
  s->ext[0] = 1;
  fftw_execute(s->fwd);
  for (size_t k = 0; k < mx * nq; k++) {
    double f = inverse ? norm * norm / s->sym[k] : s->sym[k];
    s->spec[k][0] *= f, s->spec[k][1] *= f;
  }
  fftw_execute(s->bwd);
  memcpy(K, s->ext, mx * ny * sizeof *K);
}

/* The near-field stencil of Gz^-1 for the preconditioner, fitted: the
 * kernel c_ab at offsets |a|, |b| <= SPECOP_NEAR (even in both) whose
 * symbol N(k) = sum c_ab cos(a kx dx) cos(b ky dy) is closest to the exact
 * inverse symbol T = 1 / Gd in relative terms, sum_k ((N - T) / T)^2 over
 * the grid's modes k != 0 (least squares, LAPACK dgels).  T grows as |k|,
 * which no stencil can follow at k -> 0 (a stencil's symbol is a + b k^2
 * there): truncating the kernel instead leaves the long waves ~ b k^2, too
 * soft by (k dx)^-1, and GMRES must find every one of them; the fit keeps
 * the whole range within a factor of a few.  Into K (the extended grid,
 * mx x ny); 0, or -1 when the fit's symbol is not positive on every mode
 * (then the caller truncates). */
static int inverse_stencil(spec_ctx *s, double *K) {
  size_t R = SPECOP_NEAR, nc = (R + 1) * (R + 1), mx = s->mx, ny = s->ny, nq = s->nq, nx = s->nx;
  double Lx = (double)(nx - 1) * s->dx, Ly = (double)ny * s->dy;
  size_t m = nx * nq - 1; /* the modes p = 0 .. nx - 1 (cosines), q = 0 .. ny / 2, less k = 0 */
  double *A = malloc(m * nc * sizeof *A), *b = malloc((m > nc ? m : nc) * sizeof *b);
  int rc = -1;
  if (!A || !b) goto done;
  size_t r = 0;
  double norm = (double)mx * (double)ny;
  for (size_t p = 0; p < nx; p++)
    for (size_t q = 0; q < nq; q++) {
      if (!p && !q) continue;
      double kx = M_PI * (double)p / Lx, ky = 2 * M_PI * (double)q / Ly, T = 1 / (s->sym[p * nq + q] * norm);
      for (size_t a = 0; a <= R; a++)
        for (size_t c = 0; c <= R; c++) /* column-major m x nc, each row scaled by 1 / T */
          A[(a * (R + 1) + c) * m + r] = (a ? 2 : 1) * (c ? 2 : 1) * cos((double)a * kx * s->dx) *
                                         cos((double)c * ky * s->dy) / T;
      b[r++] = 1;
    }
  int M = (int)m, N = (int)nc, one = 1, lw = -1, info = 0;
  double wq;
  dgels_("N", &M, &N, &one, A, &M, b, &M, &wq, &lw, &info);
  lw = (int)wq;
  double *work = malloc((size_t)(lw > 1 ? lw : 1) * sizeof *work);
  if (!work) goto done;
  dgels_("N", &M, &N, &one, A, &M, b, &M, work, &lw, &info);
  free(work);
  if (info) goto done;
  for (size_t p = 0; p < nx; p++) /* positive on every mode, k = 0 too */
    for (size_t q = 0; q < nq; q++) {
      double kx = M_PI * (double)p / Lx, ky = 2 * M_PI * (double)q / Ly, N_ = 0;
      for (size_t a = 0; a <= R; a++)
        for (size_t c = 0; c <= R; c++)
          N_ += b[a * (R + 1) + c] * (a ? 2 : 1) * (c ? 2 : 1) * cos((double)a * kx * s->dx) * cos((double)c * ky * s->dy);
      if (!(N_ > 0)) goto done;
    }
  memset(K, 0, mx * ny * sizeof *K);
  for (size_t a = 0; a <= R; a++)
    for (size_t c = 0; c <= R; c++)
      for (int sa = -1; sa <= 1; sa += 2)
        for (int sc = -1; sc <= 1; sc += 2) {
          if ((sa < 0 && !a) || (sc < 0 && !c)) continue;
          size_t i = (mx + (size_t)((long)a * sa + (long)mx)) % mx, j = (ny + (size_t)((long)c * sc + (long)ny)) % ny;
          K[i * ny + j] = b[a * (R + 1) + c];
        }
  rc = 0;
done:
  free(A), free(b);
  return rc;
}

surfop *surfop_spectral(size_t nx, size_t ny, double dx, double dy, double Estar, double nu, double H, char *err,
                        size_t len) {
  if (nx < 2 || ny < 2 * SPECOP_NEAR + 1 || !(dx > 0) || !(dy > 0) || !(Estar > 0)) {
    snprintf(err, len, "the spectral operator needs nx >= 2, ny >= %d and positive spacings and modulus (got %zu x %zu)",
             2 * SPECOP_NEAR + 1, nx, ny);
    return NULL;
  }
  surfop *op = calloc(1, sizeof *op);
  spec_ctx *s = calloc(1, sizeof *s);
  double *K = NULL;
  if (!op || !s) goto oom;
  op->ctx = s, op->destroy = spec_destroy, op->n = nx * ny, op->apply = spec_apply;
  s->nx = nx, s->ny = ny, s->mx = 2 * (nx - 1), s->nq = ny / 2 + 1, s->dx = dx, s->dy = dy;
  size_t mx = s->mx, nq = s->nq;
  s->sym = malloc(mx * nq * sizeof *s->sym);
  s->ext = fftw_malloc(mx * ny * sizeof *s->ext);
  s->spec = fftw_malloc(mx * nq * sizeof *s->spec);
  K = malloc(mx * ny * sizeof *K);
  if (!s->sym || !s->ext || !s->spec || !K) goto oom;
  s->fwd = fftw_plan_dft_r2c_2d((int)mx, (int)ny, s->ext, s->spec, FFTW_ESTIMATE);
  s->bwd = fftw_plan_dft_c2r_2d((int)mx, (int)ny, s->spec, s->ext, FFTW_ESTIMATE);
  if (!s->fwd || !s->bwd) goto oom;
  double Lx = (double)(nx - 1) * dx, Ly = (double)ny * dy, g0 = INFINITY;
  for (size_t p = 0; p <= mx / 2; p++)
    for (size_t q = 0; q < nq; q++) {
      double g = p || q ? discrete(M_PI * (double)p / Lx, 2 * M_PI * (double)q / Ly, dx, dy, Estar, nu, H) : 0;
      s->sym[p * nq + q] = g;
      if (p + q == 1) g0 = fmin(g0, g);
      if (p > 0 && p < mx - p) s->sym[(mx - p) * nq + q] = g; /* even in kx */
    }
  s->sym[0] = g0; /* the gauge (specop.h) */
  double norm = 1.0 / ((double)mx * (double)ny);
  for (size_t k = 0; k < mx * nq; k++) s->sym[k] *= norm;
  /* the near fields of Gz and of its inverse (whose kernel falls off as
   * r^-3 against Gz's r^-1: its truncation is the better preconditioner) */
  kernel(s, K, 0);
  if (near_field(&op->near_ia, &op->near_ja, &op->near_va, s, K, 0, 0)) goto oom;
  if (inverse_stencil(s, K)) { /* the fit failed or is not positive: the truncated inverse, its row sums kept */
    kernel(s, K, 1);
    double Ksum = 0;
    for (size_t k = 0; k < mx * ny; k++) Ksum += K[k];
    if (near_field(&op->inv_ia, &op->inv_ja, &op->inv_va, s, K, 1, Ksum)) goto oom;
  } else if (near_field(&op->inv_ia, &op->inv_ja, &op->inv_va, s, K, 0, 0)) {
    goto oom;
  }
  op->solve = specop_solve;
  free(K);
  return op;
oom:
  free(K);
  surfop_free(op);
  snprintf(err, len, "out of memory (the spectral operator of %zu x %zu nodes)", nx, ny);
  return NULL;
}
