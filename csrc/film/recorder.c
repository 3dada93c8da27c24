/* recorder.c -- see recorder.h. */
#include "film/recorder.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/h5out.h"
#include "base/util.h"

int rec_init(recorder *r, size_t ncol, const char *const *cols, size_t nout, const double *r_out,
             size_t nfield, const char *const *fields) {
  memset(r, 0, sizeof *r);
  if (nfield > REC_MAXF) return -1;
  r->ncol = ncol, r->cols = cols, r->nout = nout, r->nfield = nfield;
  for (size_t f = 0; f < nfield; f++) r->fields[f] = fields[f];
  r->r_out = malloc((nout ? nout : 1) * sizeof *r->r_out);
  if (!r->r_out) return -1;
  if (nout) memcpy(r->r_out, r_out, nout * sizeof *r_out);
  return 0;
}

void rec_free(recorder *r) {
  dvec_free(&r->series);
  for (size_t f = 0; f < REC_MAXF; f++) dvec_free(&r->field[f]);
  dvec_free(&r->prof.v);
  dvec_free(&r->snap.v);
  free(r->r_out);
  free(r->g);
  free(r->x);
  r->r_out = r->g = r->x = NULL;
  filmts_history_free(&r->hist);
}

size_t rec_steps(const recorder *r) { return r->series.n / r->ncol; }

const double *rec_row(const recorder *r, size_t i) { return r->series.v + i * r->ncol; }

double rec_last(const recorder *r, size_t col) {
  size_t ns = rec_steps(r);
  return ns ? r->series.v[(ns - 1) * r->ncol + col] : NAN;
}

const double *rec_field(const recorder *r, size_t f, size_t i) { return r->field[f].v + i * r->nout; }

int rec_push(recorder *r, const double *row, const double *const *fields) {
  int rc = dvec_push(&r->series, row, r->ncol);
  for (size_t f = 0; f < r->nfield && !rc; f++) rc = dvec_push(&r->field[f], fields[f], r->nout);
  return rc;
}

int rec_set_state(recorder *r, const double *g, size_t ng, const double *x) {
  double *ng_ = realloc(r->g, ng * sizeof *ng_);
  if (!ng_) return -1;
  r->g = ng_;
  double *nx = realloc(r->x, 2 * ng * sizeof *nx);
  if (!nx) return -1;
  r->x = nx;
  memcpy(r->g, g, ng * sizeof *g);
  memcpy(r->x, x, 2 * ng * sizeof *x);
  r->ng = ng;
  return 0;
}

int rec_frame(rec_frames *f, double t, const double *g, size_t n, const double *const *arrays) {
  double hdr[2] = {t, (double)n};
  int rc = dvec_push(&f->v, hdr, 2) || dvec_push(&f->v, g, n);
  for (int k = 1; k < f->k && !rc; k++) rc = dvec_push(&f->v, arrays[k - 1], n);
  if (!rc) f->count++;
  return rc;
}

void rec_frames_get(const rec_frames *f, size_t i, rec_frame_view *out) {
  size_t off = 0;
  for (size_t k = 0; k < i; k++) off += 2 + (size_t)f->k * (size_t)f->v.v[off + 1];
  out->t = f->v.v[off];
  out->n = (size_t)f->v.v[off + 1];
  for (int k = 0; k < f->k; k++) out->a[k] = f->v.v + off + 2 + (size_t)k * out->n;
}

/* the integrator's history (filmts_history) as /state/integrator */
static const char *const hist_attr[] = {"steps", "k", "nh", "nacc", "fixed_steps", "t0", "t1", "t2", "dt_next"};
#define NHIST_ATTR (sizeof hist_attr / sizeof *hist_attr)

static int write_history(const filmts_history *h, hid_t st) {
  hid_t g = H5Gcreate2(st, "integrator", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  double v[NHIST_ATTR] = {(double)h->steps, h->k, h->nh, h->nacc, h->fixed_steps, h->t[0], h->t[1], h->t[2],
                          h->dt_next};
  size_t dx[2] = {3 * h->N, 0}, dt[2] = {2 * h->N, 0}, da[2] = {h->ne, 0};
  int rc = h5out_dataset(g, "x", 1, dx, h->x);
  for (size_t i = 0; i < NHIST_ATTR; i++) rc |= h5out_attr_double(g, hist_attr[i], v[i]);
  if (h->ne) /* moving nodes: the transient variables and the reference areas */
    rc |= h5out_dataset(g, "tv", 1, dt, h->tv) || h5out_dataset(g, "A0", 1, da, h->A0);
  rc |= h5out_attr_double(g, "regrid_due", h->regrid_due) || h5out_attr_double(g, "after_fixed_dt", h->after_fixed_dt);
  H5Gclose(g);
  return rc;
}

/* the history in /state of a run.h5, if there is one (else h invalid) */
static void read_history(filmts_history *h, hid_t st, size_t N) {
  filmts_history_free(h);
  if (H5Lexists(st, "integrator", H5P_DEFAULT) <= 0) return;
  hid_t g = H5Gopen2(st, "integrator", H5P_DEFAULT);
  if (g < 0) return;
  double v[NHIST_ATTR];
  int rank, rc = 0;
  size_t dx[2];
  for (size_t i = 0; i < NHIST_ATTR; i++) rc |= h5in_attr_double(g, hist_attr[i], &v[i]);
  size_t dt[2] = {0, 0}, da[2] = {0, 0};
  int moving = H5Lexists(g, "tv", H5P_DEFAULT) > 0;
  if (!rc && h5in_dataset(g, "x", &rank, dx, &h->x) == 0 && dx[0] == 3 * N &&
      (!moving || (h5in_dataset(g, "tv", &rank, dt, &h->tv) == 0 && dt[0] == 2 * N &&
                   h5in_dataset(g, "A0", &rank, da, &h->A0) == 0))) {
    h->N = N, h->steps = (long)v[0], h->k = (int)v[1], h->nh = (int)v[2], h->nacc = (int)v[3];
    h->fixed_steps = (int)v[4], h->t[0] = v[5], h->t[1] = v[6], h->t[2] = v[7], h->dt_next = v[8];
    h->ne = moving ? da[0] : 0;
    double rd = 0, af = 0; /* the run loop's part: absent from a run.h5 of an older wetad */
    if (h5in_attr_double(g, "regrid_due", &rd) || h5in_attr_double(g, "after_fixed_dt", &af)) rd = af = 0;
    h->regrid_due = rd != 0, h->after_fixed_dt = af;
    h->valid = 1;
  } else {
    filmts_history_free(h);
  }
  H5Gclose(g);
}

/* a frame array's dataset name: its own, else a0, a1, ... */
static const char *frame_name(const rec_frames *f, int a, char *buf, size_t len) {
  if (f->names[a]) return f->names[a];
  snprintf(buf, len, "a%d", a);
  return buf;
}

/* frames f as group /<group>/NNNNN/{<array>...} with attribute t */
static int write_frames(const rec_frames *f, hid_t file, const char *group) {
  if (!f->count) return 0;
  hid_t pg = H5Gcreate2(file, group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  int rc = pg < 0;
  for (size_t k = 0; pg >= 0 && k < f->count && !rc; k++) {
    rec_frame_view fv;
    rec_frames_get(f, k, &fv);
    char name[32], an[16];
    snprintf(name, sizeof name, "%05zu", k);
    hid_t one = H5Gcreate2(pg, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    size_t dk[2] = {fv.n, 0};
    rc |= one < 0;
    if (one >= 0) {
      rc |= h5out_attr_double(one, "t", fv.t);
      for (int a = 0; a < f->k; a++) rc |= h5out_dataset(one, frame_name(f, a, an, sizeof an), 1, dk, fv.a[a]);
      H5Gclose(one);
    }
  }
  if (pg >= 0) H5Gclose(pg);
  return rc;
}

/* read back the frames write_frames wrote (f->k and names as when written;
 * none is fine); 0 or -1 */
static int read_frames(rec_frames *f, hid_t file, const char *group) {
  dvec_free(&f->v);
  f->count = 0;
  if (H5Lexists(file, group, H5P_DEFAULT) <= 0) return 0;
  hid_t pg = H5Gopen2(file, group, H5P_DEFAULT);
  int rc = pg < 0;
  for (size_t k = 0; !rc; k++) {
    char name[32], an[16];
    snprintf(name, sizeof name, "%05zu", k);
    if (H5Lexists(pg, name, H5P_DEFAULT) <= 0) break;
    hid_t one = H5Gopen2(pg, name, H5P_DEFAULT);
    double t, *a[REC_MAXF] = {0};
    size_t n = 0;
    rc = one < 0 || h5in_attr_double(one, "t", &t);
    for (int i = 0; i < f->k && !rc; i++) {
      int rank;
      size_t dims[2];
      rc = h5in_dataset(one, frame_name(f, i, an, sizeof an), &rank, dims, &a[i]) || (i && dims[0] != n);
      n = dims[0];
    }
    if (!rc) rc = rec_frame(f, t, a[0], n, (const double *const *)a + 1);
    for (int i = 0; i < REC_MAXF; i++) free(a[i]);
    if (one >= 0) H5Gclose(one);
  }
  if (pg >= 0) H5Gclose(pg);
  return rc ? -1 : 0;
}

double rec_wall(const recorder *r) { return r->clock.before + (r->clock.start > 0 ? util_now() - r->clock.start : 0); }

double rec_wall_film(const recorder *r) {
  const rec_clock *c = &r->clock;
  if (!(c->film_start > 0)) return c->film_before;
  return c->film_before + (c->film_end > 0 ? c->film_end : util_now()) - c->film_start;
}

void rec_film_begin(recorder *r) { r->clock.film_start = util_now(), r->clock.film_end = 0; }

void rec_film_end(recorder *r) { r->clock.film_end = util_now(); }

int rec_write(const recorder *r, const char *path, int (*attrs)(hid_t file, void *ctx), void *ctx) {
  h5out h;
  if (h5out_open(&h, path)) return -1;
  int rc = attrs ? attrs(h.file, ctx) : 0;
  rc |= h5out_attr_double(h.file, "wall_s", rec_wall(r));
  rc |= h5out_attr_double(h.file, "wall_film_s", rec_wall_film(r));
  size_t d1[2] = {r->nout, 0};
  rc |= h5out_dataset(h.file, "r", 1, d1, r->r_out);
  size_t ns = rec_steps(r);
  hid_t g = H5Gcreate2(h.file, "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  double *col = malloc((ns ? ns : 1) * sizeof *col);
  if (g < 0 || !col) rc = -1;
  for (size_t k = 0; rc == 0 && k < r->ncol; k++) {
    for (size_t i = 0; i < ns; i++) col[i] = r->series.v[i * r->ncol + k];
    size_t dd[2] = {ns, 0};
    rc |= h5out_dataset(g, r->cols[k], 1, dd, col);
  }
  free(col);
  if (g >= 0) H5Gclose(g);
  size_t d2[2] = {ns, r->nout};
  for (size_t f = 0; f < r->nfield; f++) rc |= h5out_dataset(h.file, r->fields[f], 2, d2, r->field[f].v);
  rc |= write_frames(&r->prof, h.file, "profiles");
  rc |= write_frames(&r->snap, h.file, "snapshots"); /* the cross-checks' states, for a resumed run's checks */
  if (r->x && r->g) { /* full-resolution state of the last step, for --resume */
    hid_t st = H5Gcreate2(h.file, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    size_t dg[2] = {r->ng, 0}, dx[2] = {2 * r->ng, 0};
    rc |= st < 0;
    if (st >= 0) {
      rc |= h5out_dataset(st, "r", 1, dg, r->g);
      rc |= h5out_dataset(st, "x", 1, dx, r->x);
      if (r->hist.valid && r->hist.N == 2 * r->ng) rc |= write_history(&r->hist, st);
      H5Gclose(st);
    }
  }
  if (rc) {
    h5out_abort(&h);
    return -1;
  }
  return h5out_commit(&h);
}

/* the series and fields of run.h5 f into r */
static int read_series(recorder *r, hid_t f, const char *path, double r_tol, char *err, size_t len) {
  int rc = -1, rank;
  size_t dims[2], ns = 0;
  double *ro = NULL, *fv[REC_MAXF] = {0}, **col = calloc(r->ncol, sizeof *col);
  double *row = malloc(r->ncol * sizeof *row);
  if (!col || !row || h5in_dataset(f, "r", &rank, dims, &ro) || dims[0] != r->nout) {
    snprintf(err, len, "--resume: %s was computed on another film mesh", path);
    goto done;
  }
  for (size_t i = 0; i < r->nout; i++)
    if (fabs(ro[i] - r->r_out[i]) > r_tol) {
      snprintf(err, len, "--resume: %s was computed on another film mesh", path);
      goto done;
    }
  hid_t g = H5Gopen2(f, "series", H5P_DEFAULT);
  for (size_t k = 0; k < r->ncol; k++) {
    size_t dd[2];
    int rk;
    if (k && g >= 0 && ns && H5Lexists(g, r->cols[k], H5P_DEFAULT) <= 0) { /* a column newer than the run.h5: NAN */
      if (!(col[k] = malloc(ns * sizeof *col[k]))) {
        snprintf(err, len, "--resume: out of memory");
        H5Gclose(g);
        goto done;
      }
      for (size_t i = 0; i < ns; i++) col[k][i] = NAN;
      continue;
    }
    if (g < 0 || h5in_dataset(g, r->cols[k], &rk, dd, &col[k]) || (k && dd[0] != ns)) {
      snprintf(err, len, "--resume: %s: series/%s missing", path, r->cols[k]);
      if (g >= 0) H5Gclose(g);
      goto done;
    }
    ns = dd[0];
  }
  H5Gclose(g);
  if (ns == 0) {
    snprintf(err, len, "--resume: %s holds no step", path);
    goto done;
  }
  for (size_t k = 0; k < r->nfield; k++) /* every field is recorded at every step */
    if (H5Lexists(f, r->fields[k], H5P_DEFAULT) <= 0 ||
        h5in_dataset(f, r->fields[k], &rank, dims, &fv[k]) || dims[0] != ns || dims[1] != r->nout) {
      snprintf(err, len, "--resume: %s has no field %s of %zu steps", path, r->fields[k], ns);
      goto done;
    }
  for (size_t i = 0; i < ns; i++) {
    const double *rows[REC_MAXF];
    for (size_t k = 0; k < r->ncol; k++) row[k] = col[k][i];
    for (size_t k = 0; k < r->nfield; k++) rows[k] = fv[k] + i * r->nout;
    if (rec_push(r, row, rows)) {
      snprintf(err, len, "out of memory");
      goto done;
    }
  }
  rc = 0;
done:
  free(ro);
  free(row);
  for (size_t k = 0; k < REC_MAXF; k++) free(fv[k]);
  for (size_t k = 0; col && k < r->ncol; k++) free(col[k]);
  free(col);
  return rc;
}

int rec_read(recorder *r, const char *path, double r_tol, char *err, size_t len) {
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) {
    snprintf(err, len, "--resume: cannot open %s", path);
    return -1;
  }
  int rc = read_series(r, f, path, r_tol, err, len);
  if (!rc && (h5in_attr_double(f, "wall_s", &r->clock.before) || h5in_attr_double(f, "wall_film_s", &r->clock.film_before)))
    r->clock.before = r->clock.film_before = 0; /* an older run.h5: the wall counts from here */
  if (!rc && (read_frames(&r->prof, f, "profiles") || read_frames(&r->snap, f, "snapshots"))) {
    snprintf(err, len, "--resume: %s: its profiles or snapshots cannot be read", path);
    rc = -1;
  }
  hid_t st = rc ? -1 : H5Lexists(f, "state", H5P_DEFAULT) > 0 ? H5Gopen2(f, "state", H5P_DEFAULT) : -1;
  if (!rc) {
    int rank;
    size_t dg[2], dx[2];
    double *g = NULL, *x = NULL;
    if (st >= 0 && h5in_dataset(st, "r", &rank, dg, &g) == 0 && h5in_dataset(st, "x", &rank, dx, &x) == 0 &&
        dx[0] == 2 * dg[0]) {
      free(r->g), free(r->x);
      r->g = g, r->x = x, r->ng = dg[0];
      read_history(&r->hist, st, dx[0]);
    } else {
      free(g), free(x);
      snprintf(err, len, "--resume: %s holds no full-resolution state", path);
      rc = -1;
    }
  }
  if (st >= 0) H5Gclose(st);
  H5Fclose(f);
  return rc;
}

int rec_resume_opts(recorder *r, filmts_opts *o) {
  o->hist = &r->hist;
  if (!r->hist.valid || r->hist.t[0] != o->t0 || r->hist.N != 2 * r->ng) return 0;
  o->resume = &r->hist;
  o->dt0 = r->hist.dt_next;
  o->fixed_steps = r->hist.fixed_steps;
  return 1;
}

int rec_resume_fixed(recorder *r, const char *path, const double *g, size_t n, double tol, size_t ct, size_t cdt,
                     double *x, filmts_opts *o, double *last_dt, char *err, size_t len) {
  if (rec_read(r, path, tol, err, len)) return -1;
  if (r->ng != n) {
    snprintf(err, len, "%s: the stored state has %zu nodes, the mesh %zu (was the case changed?)", path, r->ng, n);
    return -1;
  }
  for (size_t i = 0; i < n; i++)
    if (fabs(r->g[i] - g[i]) > tol) {
      snprintf(err, len, "%s: the stored state is on another mesh (node %zu)", path, i);
      return -1;
    }
  memcpy(x, r->x, 2 * n * sizeof *x);
  o->t0 = rec_last(r, ct);
  *last_dt = rec_last(r, cdt);
  o->dt0 = fmax(*last_dt, o->dt_min * 10);
  return 0;
}

hid_t rec_write_mesh(hid_t file, size_t n, const double *xy, size_t nt, const size_t *tri) {
  hid_t g = H5Gcreate2(file, "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  size_t dims[2] = {n, 2};
  int rc = h5out_dataset(g, "xy", 2, dims, xy);
  hsize_t td[2] = {nt, 3};
  unsigned long long *t = malloc(3 * nt * sizeof *t);
  hid_t sp = H5Screate_simple(2, td, NULL);
  hid_t ds = t && sp >= 0 ? H5Dcreate2(g, "tri", H5T_STD_U64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT) : -1;
  if (ds >= 0) {
    for (size_t k = 0; k < 3 * nt; k++) t[k] = tri[k];
    rc |= H5Dwrite(ds, H5T_NATIVE_ULLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, t) < 0;
    H5Dclose(ds);
  } else {
    rc = -1;
  }
  if (sp >= 0) H5Sclose(sp);
  free(t);
  if (rc) {
    H5Gclose(g);
    return -1;
  }
  return g;
}

int rec_write_counters(hid_t file, const filmts_stats *fs, int restarts, double profile_next) {
  int rc = h5out_attr_double(file, "integrator_restarts", restarts);
  rc |= h5out_attr_double(file, "krylov_its", (double)fs->krylov_its);
  rc |= h5out_attr_double(file, "linear_solves", (double)fs->linear_solves);
  rc |= h5out_attr_double(file, "pc_factorizations", (double)fs->pc_factors);
  rc |= h5out_attr_double(file, "profile_next_s", profile_next);
  return rc ? -1 : 0;
}

int rec_read_counters(hid_t file, filmts_stats *fs, int *restarts, double *profile_next) {
  double ki, ls, pf, rs, pn;
  if (file < 0 || h5in_attr_double(file, "krylov_its", &ki) || h5in_attr_double(file, "linear_solves", &ls) ||
      h5in_attr_double(file, "pc_factorizations", &pf) || h5in_attr_double(file, "integrator_restarts", &rs) ||
      h5in_attr_double(file, "profile_next_s", &pn))
    return -1;
  *fs = (filmts_stats){(long)ki, (long)ls, (long)pf};
  *restarts = (int)rs, *profile_next = pn;
  return 0;
}
