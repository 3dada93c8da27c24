/* recorder.c -- see recorder.h. */
#include "film/recorder.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/h5out.h"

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

static int write_profiles(const recorder *r, hid_t file) {
  if (!r->prof.count) return 0;
  hid_t pg = H5Gcreate2(file, "profiles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  int rc = pg < 0;
  for (size_t k = 0; pg >= 0 && k < r->prof.count && !rc; k++) {
    rec_frame_view fv;
    rec_frames_get(&r->prof, k, &fv);
    char name[32];
    snprintf(name, sizeof name, "%05zu", k);
    hid_t one = H5Gcreate2(pg, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    size_t dk[2] = {fv.n, 0};
    rc |= one < 0;
    if (one >= 0) {
      rc |= h5out_attr_double(one, "t", fv.t);
      for (int a = 0; a < r->prof.k; a++) rc |= h5out_dataset(one, r->prof.names[a], 1, dk, fv.a[a]);
      H5Gclose(one);
    }
  }
  if (pg >= 0) H5Gclose(pg);
  return rc;
}

int rec_write(const recorder *r, const char *path, int (*attrs)(hid_t file, void *ctx), void *ctx) {
  h5out h;
  if (h5out_open(&h, path)) return -1;
  int rc = attrs ? attrs(h.file, ctx) : 0;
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
  rc |= write_profiles(r, h.file);
  if (r->x && r->g) { /* full-resolution state of the last step, for --resume */
    hid_t st = H5Gcreate2(h.file, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    size_t dg[2] = {r->ng, 0}, dx[2] = {2 * r->ng, 0};
    rc |= st < 0;
    if (st >= 0) {
      rc |= h5out_dataset(st, "r", 1, dg, r->g);
      rc |= h5out_dataset(st, "x", 1, dx, r->x);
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
  hid_t st = rc ? -1 : H5Lexists(f, "state", H5P_DEFAULT) > 0 ? H5Gopen2(f, "state", H5P_DEFAULT) : -1;
  if (!rc) {
    int rank;
    size_t dg[2], dx[2];
    double *g = NULL, *x = NULL;
    if (st >= 0 && h5in_dataset(st, "r", &rank, dg, &g) == 0 && h5in_dataset(st, "x", &rank, dx, &x) == 0 &&
        dx[0] == 2 * dg[0]) {
      free(r->g), free(r->x);
      r->g = g, r->x = x, r->ng = dg[0];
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
