/* interferogram.c -- see interferogram.h. */
#include "film/interferogram.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/h5out.h"
#include "base/util.h"

/* ---- the 3-D film: h on a sector's triangles, mirrored ------------------- */

typedef struct {
  size_t n, nt;
  const double *xy;               /* n x 2 */
  const unsigned long long *tri;  /* nt x 3 */
  const double *h;                /* n: the frame's film */
  double phi0;                    /* the sector [rad] (2 pi: none) */
  double box_x, box_y;            /* a periodic box instead (model thread): mirror plane x = 0, the box's
                                   * edge box_x, period box_y [m]; 0: a sector */
  double x0, y0, cs;              /* the bucket grid: origin, cell size */
  size_t gx, gy;
  size_t *start, *list;           /* CSR: the triangles overlapping each cell */
  size_t far;                     /* the node farthest from the axis */
} tri_film;

static void tri_free(tri_film *f) {
  free(f->start), free(f->list);
  f->start = f->list = NULL;
}

static int tri_setup(tri_film *f) {
  double x1 = -INFINITY, y1 = -INFINITY, rmax = -1, amax = 0;
  f->x0 = f->y0 = INFINITY;
  for (size_t i = 0; i < f->n; i++) {
    double x = f->xy[2 * i], y = f->xy[2 * i + 1], r = hypot(x, y);
    f->x0 = fmin(f->x0, x), f->y0 = fmin(f->y0, y), x1 = fmax(x1, x), y1 = fmax(y1, y);
    if (r > rmax) rmax = r, f->far = i;
    if (r > 1e-3 * rmax) amax = fmax(amax, atan2(y, x) < 0 ? atan2(y, x) + 2 * M_PI : atan2(y, x));
  }
  /* the sector: the nodes reach phi0 (a full disc reaches 2 pi) */
  const double sectors[] = {M_PI / 4, M_PI / 2, M_PI};
  f->phi0 = 2 * M_PI;
  for (int k = 0; k < 3 && !(f->box_x > 0); k++)
    if (amax <= sectors[k] * (1 + 1e-6)) {
      f->phi0 = sectors[k];
      break;
    }
  size_t side = (size_t)ceil(sqrt((double)f->nt)) + 1;
  f->cs = fmax(x1 - f->x0, y1 - f->y0) / (double)side * (1 + 1e-9);
  f->gx = (size_t)((x1 - f->x0) / f->cs) + 1, f->gy = (size_t)((y1 - f->y0) / f->cs) + 1;
  size_t nc = f->gx * f->gy;
  f->start = calloc(nc + 1, sizeof *f->start);
  if (!f->start) return -1;
  for (int pass = 0; pass < 2; pass++) {
    for (size_t t = 0; t < f->nt; t++) {
      double lx = INFINITY, ly = INFINITY, hx = -INFINITY, hy = -INFINITY;
      for (int v = 0; v < 3; v++) {
        const double *p = f->xy + 2 * f->tri[3 * t + v];
        lx = fmin(lx, p[0]), ly = fmin(ly, p[1]), hx = fmax(hx, p[0]), hy = fmax(hy, p[1]);
      }
      size_t i0 = (size_t)((lx - f->x0) / f->cs), i1 = (size_t)((hx - f->x0) / f->cs);
      size_t j0 = (size_t)((ly - f->y0) / f->cs), j1 = (size_t)((hy - f->y0) / f->cs);
      for (size_t j = j0; j <= j1 && j < f->gy; j++)
        for (size_t i = i0; i <= i1 && i < f->gx; i++) {
          if (pass == 0) f->start[j * f->gx + i + 1]++;
          else f->list[f->start[j * f->gx + i]++] = t;
        }
    }
    if (pass == 0) {
      for (size_t c = 0; c < nc; c++) f->start[c + 1] += f->start[c];
      f->list = malloc((f->start[nc] ? f->start[nc] : 1) * sizeof *f->list);
      if (!f->list) return -1;
    } else { /* the fill advanced every start by its count: shift back */
      for (size_t c = nc; c > 0; c--) f->start[c] = f->start[c - 1];
      f->start[0] = 0;
    }
  }
  return 0;
}

static double tri_h(void *ctx, double x, double y) {
  const tri_film *f = ctx;
  double r = hypot(x, y);
  if (f->box_x > 0) { /* fold into the box: mirrored across x = 0, periodic in y; beyond box_x its edge
                        * continues (the box's images across x = box_x are the model's, not the picture's) */
    x = fmin(fabs(x), f->box_x);
    y = fmod(y, f->box_y);
    if (y < 0) y += f->box_y;
  } else if (f->phi0 < 2 * M_PI && r > 0) { /* fold into the sector across its mirror planes */
    double ph = fmod(atan2(y, x) + 4 * M_PI, 2 * f->phi0);
    if (ph > f->phi0) ph = 2 * f->phi0 - ph;
    x = r * cos(ph), y = r * sin(ph);
  }
  long i = (long)floor((x - f->x0) / f->cs), j = (long)floor((y - f->y0) / f->cs);
  if (i < 0 || j < 0 || (size_t)i >= f->gx || (size_t)j >= f->gy) return f->h[f->far];
  size_t c = (size_t)j * f->gx + (size_t)i, best = f->far;
  double dbest = INFINITY;
  for (size_t k = f->start[c]; k < f->start[c + 1]; k++) {
    const unsigned long long *v = f->tri + 3 * f->list[k];
    const double *a = f->xy + 2 * v[0], *b = f->xy + 2 * v[1], *d = f->xy + 2 * v[2];
    double det = (b[0] - a[0]) * (d[1] - a[1]) - (d[0] - a[0]) * (b[1] - a[1]);
    double l1 = ((x - a[0]) * (d[1] - a[1]) - (d[0] - a[0]) * (y - a[1])) / det;
    double l2 = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / det, l0 = 1 - l1 - l2;
    const double eps = -1e-10;
    if (l0 >= eps && l1 >= eps && l2 >= eps) return l0 * f->h[v[0]] + l1 * f->h[v[1]] + l2 * f->h[v[2]];
    for (int q = 0; q < 3; q++) {
      const double *p = f->xy + 2 * v[q];
      double dd = hypot(p[0] - x, p[1] - y);
      if (dd < dbest) dbest = dd, best = v[q];
    }
  }
  return f->h[best];
}

/* ---- the run's film, frame by frame ------------------------------------- */

typedef struct {
  int three_d, profiles;
  size_t nprof;
  double *pt;            /* profile times */
  size_t ns, nout;       /* output nodes: steps, nodes */
  double *st, *r, *H;    /* their times, radii, h (ns x nout) */
  tri_film tf;
  double *xy;
  unsigned long long *tri;
  hid_t file;
} film_src;

static void src_free(film_src *s) {
  free(s->pt), free(s->st), free(s->r), free(s->H), free(s->xy), free(s->tri);
  tri_free(&s->tf);
  if (s->file >= 0) H5Fclose(s->file);
}

static int src_open(film_src *s, const char *path, char *err, size_t len) {
  memset(s, 0, sizeof *s);
  s->file = -1;
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  s->file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (s->file < 0) {
    snprintf(err, len, "cannot open %s (run the case first)", path);
    return -1;
  }
  int rank;
  size_t d[2];
  s->three_d = H5Lexists(s->file, "mesh", H5P_DEFAULT) > 0;
  if (H5Lexists(s->file, "profiles", H5P_DEFAULT) > 0) {
    hid_t g = H5Gopen2(s->file, "profiles", H5P_DEFAULT);
    for (;; s->nprof++) {
      char nm[32];
      snprintf(nm, sizeof nm, "%05zu", s->nprof);
      if (H5Lexists(g, nm, H5P_DEFAULT) <= 0) break;
      double *np = realloc(s->pt, (s->nprof + 1) * sizeof *np);
      hid_t one = H5Gopen2(g, nm, H5P_DEFAULT);
      int bad = !np || one < 0 || h5in_attr_double(one, "t", &np[s->nprof]);
      if (np) s->pt = np;
      if (one >= 0) H5Gclose(one);
      if (bad) break;
    }
    H5Gclose(g);
    s->profiles = s->nprof > 0;
  }
  if (s->three_d) {
    size_t nt;
    if (!s->profiles || h5in_dataset(s->file, "mesh/xy", &rank, d, &s->xy) ||
        h5in_dataset_u64(s->file, "mesh/tri", &nt, &s->tri)) {
      snprintf(err, len, "%s: a 3-D run without profiles or mesh (set [output] profile_dt)", path);
      return -1;
    }
    s->tf = (tri_film){.n = d[0], .nt = nt / 3, .xy = s->xy, .tri = s->tri};
    hid_t m = H5Gopen2(s->file, "mesh", H5P_DEFAULT);
    if (m >= 0 && H5Aexists(m, "mirror_x_max_m") > 0 &&
        (h5in_attr_double(m, "mirror_x_max_m", &s->tf.box_x) || h5in_attr_double(m, "period_y_m", &s->tf.box_y)))
      s->tf.box_x = 0;
    if (m >= 0) H5Gclose(m);
    if (tri_setup(&s->tf)) {
      snprintf(err, len, "out of memory");
      return -1;
    }
    return 0;
  }
  if (s->profiles) return 0;
  if (h5in_dataset(s->file, "series/t", &rank, d, &s->st) || (s->ns = d[0]) == 0 ||
      h5in_dataset(s->file, "r", &rank, d, &s->r) || (s->nout = d[0]) < 2 ||
      h5in_dataset(s->file, "h", &rank, d, &s->H) || d[0] != s->ns || d[1] != s->nout) {
    snprintf(err, len, "%s holds no film to show (no profiles, no h on output nodes)", path);
    return -1;
  }
  return 0;
}

static double src_t_end(const film_src *s) { return s->profiles ? s->pt[s->nprof - 1] : s->st[s->ns - 1]; }
static double src_t_start(const film_src *s) { return s->profiles ? s->pt[0] : s->st[0]; }

/* profile k's array `name` (malloc'd) and its length */
static double *prof_array(const film_src *s, size_t k, const char *name, size_t *n) {
  char path[64];
  snprintf(path, sizeof path, "profiles/%05zu/%s", k, name);
  int rank;
  size_t d[2];
  double *a = NULL;
  if (h5in_dataset(s->file, path, &rank, d, &a)) return NULL;
  *n = d[0];
  return a;
}

/* the film at time t, ready to image (tri_h on the mesh, or
 * interfero_radial_h on rad): the time it shows in *shown; src_film_done
 * frees what it holds */
typedef struct {
  double *h, *r;
  size_t n;
  interfero_radial rad;
  double (*fn)(void *ctx, double x, double y);
  void *ctx;
} film_at_t;

/* f's own r and h as an axisymmetric film */
static void film_at_radial(film_at_t *f) {
  f->rad = (interfero_radial){f->r, f->h, f->n};
  f->fn = interfero_radial_h, f->ctx = &f->rad;
}

static void src_film_done(film_at_t *f) {
  free(f->h), free(f->r);
  f->h = f->r = NULL;
}

static int src_film(film_src *s, double t, film_at_t *f, double *shown) {
  *f = (film_at_t){0};
  if (s->profiles) {
    size_t k = 0;
    while (k + 1 < s->nprof && s->pt[k] < t) k++;
    *shown = s->pt[k];
    size_t n2 = 0;
    f->h = prof_array(s, k, "h", &f->n);
    if (!f->h) return -1;
    if (s->three_d) {
      if (f->n != s->tf.n) return src_film_done(f), -1;
      s->tf.h = f->h;
      f->fn = tri_h, f->ctx = &s->tf;
      return 0;
    }
    f->r = prof_array(s, k, "r", &n2);
    if (!f->r || n2 != f->n || f->n < 2) return src_film_done(f), -1;
    film_at_radial(f);
    return 0;
  }
  size_t i = 0; /* the output nodes, linear in time */
  while (i + 1 < s->ns && s->st[i + 1] <= t) i++;
  double a = i + 1 < s->ns && s->st[i + 1] > s->st[i] ? (t - s->st[i]) / (s->st[i + 1] - s->st[i]) : 0;
  a = fmin(fmax(a, 0), 1);
  f->n = s->nout;
  f->h = malloc(s->nout * sizeof *f->h), f->r = malloc(s->nout * sizeof *f->r);
  if (!f->h || !f->r) return src_film_done(f), -1;
  memcpy(f->r, s->r, s->nout * sizeof *f->r);
  for (size_t j = 0; j < s->nout; j++)
    f->h[j] = (1 - a) * s->H[i * s->nout + j] + (i + 1 < s->ns ? a * s->H[(i + 1) * s->nout + j] : 0);
  *shown = t;
  film_at_radial(f);
  return 0;
}

/* the times t0, t0 + dt, ... and t1 itself (count; *ts malloc'd) */
static size_t times(double t0, double t1, double dt, double **ts) {
  size_t n = (size_t)floor((t1 - t0) / dt + 1e-9) + 1;
  if (t0 + (double)(n - 1) * dt < t1 - 1e-9 * fmax(1, fabs(t1))) n++;
  *ts = malloc(n * sizeof **ts);
  for (size_t k = 0; *ts && k < n; k++) (*ts)[k] = k + 1 == n ? t1 : t0 + (double)k * dt;
  return n;
}

/* the thickest film of the run, for the table's extent */
static double src_h_max(const film_src *s) {
  double m = 0;
  if (!s->profiles) {
    for (size_t q = 0; q < s->ns * s->nout; q++) m = fmax(m, s->H[q]);
    return m;
  }
  for (size_t k = 0; k < s->nprof; k++) {
    size_t n;
    double *h = prof_array(s, k, "h", &n);
    for (size_t j = 0; h && j < n; j++) m = fmax(m, h[j]);
    free(h);
  }
  return m;
}

int film_interferogram(const interfero_opts *o, const interfero_movie *mv, const char *dir, int tty,
                       int (*attrs)(hid_t file, void *ctx), void *ctx, char *err, size_t len) {
  char path[4200], out[4200];
  util_path(path, sizeof path, "%s/run.h5", dir);
  util_path(out, sizeof out, "%s/interferogram.h5", dir);
  film_src s;
  interfero_table tb = {0};
  double *img = NULL, *kym = NULL, *kd = NULL, *ts = NULL, *kt = NULL, *kts = NULL, *strip = NULL, *ft = NULL;
  unsigned short *u16 = NULL;
  int rc = -1;
  hid_t ds = -1;
  h5out h = {.file = -1};
  if (src_open(&s, path, err, len)) goto done;
  /* beyond a few coherence lengths the fringes are gone: the table stops there */
  double sk = o->fwhm / (2 * sqrt(2 * log(2.0)) * o->lambda0 * o->lambda0); /* the spectrum's sigma in 1/lambda */
  double hm = src_h_max(&s), coh = sk > 0 ? sqrt(80.0) / (4 * M_PI * o->n_l * sk) : INFINITY; /* envelope e^-40 */
  double per = o->lambda0 / (2 * o->n_l);
  if (interfero_table_build(&tb, o, fmax(fmin(hm, coh), per), per / 2000)) goto oom;
  double t0 = src_t_start(&s), t1 = src_t_end(&s);
  size_t nf = times(t0, t1, mv->frame_dt, &ft), nkt = times(t0, t1, mv->kymo_dt, &kt);
  size_t npx = mv->npx, nk = npx / 2;
  /* the kymograph's strip: wide enough that its middle row sees the whole PSF */
  size_t reach = o->NA > 0 ? (size_t)ceil(8 * 0.61 * o->lambda0 / o->NA / o->pixel) + 4 : 0;
  size_t sy = 2 * reach + 1, sx = nk + reach; /* and it starts `reach` before the centre: no mirror there */
  double scale = 0;
  for (size_t i = 0; i < tb.n; i++) scale = fmax(scale, tb.val[i]);
  scale *= 1.05;
  img = malloc(npx * npx * sizeof *img), kym = malloc(nkt * nk * sizeof *kym), kd = malloc(nk * sizeof *kd);
  ts = malloc(nf * sizeof *ts), u16 = malloc(npx * npx * sizeof *u16), strip = malloc(sy * sx * sizeof *strip);
  kts = malloc(nkt * sizeof *kts);
  if (!ft || !kt || !img || !kym || !kd || !ts || !u16 || !strip || !kts) goto oom;
  if (h5out_open(&h, out)) {
    snprintf(err, len, "cannot write %s", out);
    goto done;
  }
  ds = h5out_stack_u16(h.file, "frames", nf, npx, npx);
  if (ds < 0) goto h5err;
  for (size_t k = 0; k < nk; k++) kd[k] = (double)k * o->pixel;
  double wall0 = util_now();
  for (size_t f = 0; f < nf; f++) {
    film_at_t fa;
    if (src_film(&s, ft[f], &fa, &ts[f]) || interfero_image(o, &tb, fa.fn, fa.ctx, npx, img)) {
      src_film_done(&fa);
      snprintf(err, len, "%s: the film at t = %g s cannot be imaged (out of memory or a profile unreadable)", path,
               ft[f]);
      goto done;
    }
    src_film_done(&fa);
    for (size_t q = 0; q < npx * npx; q++) u16[q] = (unsigned short)lround(fmin(img[q] / scale, 1.0) * 65535);
    if (h5out_stack_write(ds, f, npx, npx, u16)) goto h5err;
    if (tty || f + 1 == nf || f % 20 == 0)
      fprintf(stderr, "%sinterferogram: frame %zu / %zu, t = %.4g s, %.1f s%s", tty ? "\r" : "", f + 1, nf,
              ts[f], util_now() - wall0, tty ? "\033[K" : "\n");
  }
  for (size_t f = 0; f < nkt; f++) { /* the kymograph: a strip along the line, its middle row */
    film_at_t fa;
    if (src_film(&s, kt[f], &fa, &kts[f]) ||
        interfero_image_strip(o, &tb, fa.fn, fa.ctx, sx, sy, -(double)reach, mv->kymo_angle, strip)) {
      src_film_done(&fa);
      snprintf(err, len, "%s: the film at t = %g s cannot be imaged", path, kt[f]);
      goto done;
    }
    src_film_done(&fa);
    memcpy(kym + f * nk, strip + (sy / 2) * sx + reach, nk * sizeof *kym);
    if (tty && (f % 10 == 0 || f + 1 == nkt))
      fprintf(stderr, "\rinterferogram: kymograph row %zu / %zu, t = %.4g s\033[K", f + 1, nkt, kts[f]);
  }
  if (tty) fputc('\n', stderr);
  size_t d1[2] = {nf, 0}, d2[2] = {nkt, nk}, dk[2] = {nk, 0}, dkt[2] = {nkt, 0};
  int w = h5out_dataset(h.file, "t", 1, d1, ts) || h5out_dataset(h.file, "kymograph", 2, d2, kym) ||
          h5out_dataset(h.file, "kymo_t", 1, dkt, kts) ||
          h5out_dataset(h.file, "kymo_d", 1, dk, kd) || h5out_attr_double(h.file, "pixel_m", o->pixel) ||
          h5out_attr_double(h.file, "scale", scale) || h5out_attr_double(h.file, "n_liquid", o->n_l) ||
          h5out_attr_double(h.file, "n_substrate", o->n_sub) || h5out_attr_double(h.file, "n_lens", o->n_lens) ||
          h5out_attr_double(h.file, "wavelength_m", o->lambda0) || h5out_attr_double(h.file, "bandwidth_m", o->fwhm) ||
          h5out_attr_double(h.file, "NA", o->NA) || h5out_attr_double(h.file, "kymo_angle_rad", mv->kymo_angle) ||
          h5out_attr_string(h.file, "source", s.tf.box_x > 0 ? "3-D profiles of a periodic box, mirrored and repeated" :
                            s.three_d ? "3-D profiles, mirrored" : s.profiles ?
                            "axisymmetric profiles, revolved" : "axisymmetric output nodes, revolved") ||
          (attrs && attrs(h.file, ctx));
  if (w) goto h5err;
  H5Dclose(ds);
  ds = -1;
  if (h5out_commit(&h)) {
    h.file = -1;
    snprintf(err, len, "cannot write %s", out);
    goto done;
  }
  h.file = -1;
  fprintf(stderr, "interferogram: %zu frames of %zu x %zu pixels (%.3g um), %s\n", nf, npx, npx, o->pixel * 1e6, out);
  rc = 0;
  goto done;
oom:
  snprintf(err, len, "out of memory");
  goto done;
h5err:
  snprintf(err, len, "cannot write %s", out);
done:
  if (ds >= 0) H5Dclose(ds);
  if (h.file >= 0) h5out_abort(&h);
  src_free(&s);
  interfero_table_free(&tb);
  free(img), free(kym), free(kd), free(ts), free(u16), free(kt), free(kts), free(strip), free(ft);
  return rc;
}
