/* h5out.c -- see h5out.h. */
#define _GNU_SOURCE
#include "base/h5out.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "base/util.h"


int h5out_open(h5out *h, const char *path) {
  snprintf(h->path, sizeof h->path, "%s", path);
  snprintf(h->tmp, sizeof h->tmp, "%s.tmp.%d", path, (int)getpid());
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  h->file = H5Fcreate(h->tmp, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  return h->file < 0 ? -1 : 0;
}

int h5out_commit(h5out *h) {
  if (H5Fclose(h->file) < 0) return -1;
  h->file = -1;
  if (rename(h->tmp, h->path)) {
    unlink(h->tmp);
    return -1;
  }
  return 0;
}

void h5out_abort(h5out *h) {
  if (h->file >= 0) H5Fclose(h->file);
  h->file = -1;
  unlink(h->tmp);
}

int h5out_attr_double(hid_t loc, const char *name, double v) {
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(loc, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
  int rc = (a < 0 || H5Awrite(a, H5T_NATIVE_DOUBLE, &v) < 0) ? -1 : 0;
  if (a >= 0) H5Aclose(a);
  H5Sclose(sp);
  return rc;
}

int h5out_attr_string(hid_t loc, const char *name, const char *v) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, strlen(v) + 1);
  H5Tset_strpad(t, H5T_STR_NULLTERM);
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(loc, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
  int rc = (a < 0 || H5Awrite(a, t, v) < 0) ? -1 : 0;
  if (a >= 0) H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
  return rc;
}

int h5out_provenance(hid_t loc, const case_t *c) {
  int rc = 0;
  char buf[64];
  time_t now = time(NULL);
  strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", gmtime(&now));
  unsigned maj, min, rel;
  H5get_libversion(&maj, &min, &rel);
  char h5v[32];
  snprintf(h5v, sizeof h5v, "%u.%u.%u", maj, min, rel);
  rc |= h5out_attr_string(loc, "created", buf);
  rc |= h5out_attr_string(loc, "wetad_git_revision", util_git_revision());
  rc |= h5out_attr_string(loc, "wetad_build_revision", util_build_revision());
  rc |= h5out_attr_string(loc, "gmsh_version", util_gmsh_version());
  rc |= h5out_attr_string(loc, "getdp_version", util_getdp_version());
  rc |= h5out_attr_string(loc, "hdf5_version", h5v);
  if (!c) return rc;
  rc |= h5out_attr_string(loc, "case_name", c->name);
  rc |= h5out_attr_string(loc, "case_path", c->path);
  rc |= h5out_attr_string(loc, "case_text", c->text ? c->text : "");
  hid_t g = H5Gcreate2(loc, "parameters", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  for (size_t i = 0; i < c->nval; i++) {
    const case_value *v = &c->val[i];
    if (!case_uses(c, v->key->section)) continue;
    char name[160];
    snprintf(name, sizeof name, "%s.%s", v->key->section, v->key->key);
    if (v->key->kind == CASE_STR)
      rc |= h5out_attr_string(g, name, v->str ? v->str : "");
    else
      rc |= h5out_attr_double(g, name, v->num);
  }
  H5Gclose(g);
  return rc;
}

int h5out_dataset(hid_t loc, const char *name, int rank, const size_t dims[2], const double *data) {
  hsize_t d[2] = {dims[0], rank > 1 ? dims[1] : 1};
  hid_t sp = H5Screate_simple(rank, d, NULL);
  hid_t ds = H5Dcreate2(loc, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  int rc = (ds < 0 || H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) ? -1 : 0;
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(sp);
  return rc;
}

int h5out_dataset_u64(hid_t loc, const char *name, size_t n, const unsigned long long *data) {
  hsize_t d[1] = {n};
  hid_t sp = H5Screate_simple(1, d, NULL);
  hid_t ds = H5Dcreate2(loc, name, H5T_NATIVE_ULLONG, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  int rc = (ds < 0 || H5Dwrite(ds, H5T_NATIVE_ULLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) ? -1 : 0;
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(sp);
  return rc;
}

hid_t h5out_stack_u16(hid_t loc, const char *name, size_t nf, size_t ny, size_t nx) {
  hsize_t d[3] = {nf, ny, nx}, ch[3] = {1, ny, nx};
  hid_t sp = H5Screate_simple(3, d, NULL), pl = H5Pcreate(H5P_DATASET_CREATE);
  hid_t ds = -1;
  if (sp >= 0 && pl >= 0 && H5Pset_chunk(pl, 3, ch) >= 0 && H5Pset_deflate(pl, 6) >= 0)
    ds = H5Dcreate2(loc, name, H5T_NATIVE_USHORT, sp, H5P_DEFAULT, pl, H5P_DEFAULT);
  if (pl >= 0) H5Pclose(pl);
  if (sp >= 0) H5Sclose(sp);
  return ds;
}

int h5out_stack_write(hid_t ds, size_t k, size_t ny, size_t nx, const unsigned short *img) {
  hsize_t off[3] = {k, 0, 0}, cnt[3] = {1, ny, nx};
  hid_t fs = H5Dget_space(ds), ms = H5Screate_simple(3, cnt, NULL);
  int rc = fs < 0 || ms < 0 || H5Sselect_hyperslab(fs, H5S_SELECT_SET, off, NULL, cnt, NULL) < 0 ||
           H5Dwrite(ds, H5T_NATIVE_USHORT, ms, fs, H5P_DEFAULT, img) < 0;
  if (ms >= 0) H5Sclose(ms);
  if (fs >= 0) H5Sclose(fs);
  return rc ? -1 : 0;
}

int h5in_attr_double(hid_t loc, const char *name, double *v) {
  if (H5Aexists(loc, name) <= 0) return -1;
  hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  int rc = (a < 0 || H5Aread(a, H5T_NATIVE_DOUBLE, v) < 0) ? -1 : 0;
  if (a >= 0) H5Aclose(a);
  return rc;
}

int h5in_attr_string(hid_t loc, const char *name, char *buf, size_t len) {
  if (H5Aexists(loc, name) <= 0) return -1;
  hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  if (a < 0) return -1;
  hid_t ft = H5Aget_type(a);
  size_t sz = H5Tget_size(ft);
  int rc = -1;
  if (sz + 1 <= len) {
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, sz);
    memset(buf, 0, len);
    rc = H5Aread(a, t, buf) < 0 ? -1 : 0;
    H5Tclose(t);
  }
  H5Tclose(ft);
  H5Aclose(a);
  return rc;
}

int h5in_dataset(hid_t loc, const char *name, int *rank, size_t dims[2], double **data) {
  *data = NULL;
  if (H5Lexists(loc, name, H5P_DEFAULT) <= 0) return -1;
  hid_t ds = H5Dopen2(loc, name, H5P_DEFAULT);
  if (ds < 0) return -1;
  hid_t sp = H5Dget_space(ds);
  int r = H5Sget_simple_extent_ndims(sp);
  hsize_t d[2] = {0, 1};
  int rc = -1;
  if (r >= 1 && r <= 2 && H5Sget_simple_extent_dims(sp, d, NULL) >= 0) {
    size_t n = (size_t)d[0] * (size_t)(r > 1 ? d[1] : 1);
    *data = malloc((n ? n : 1) * sizeof **data);
    if (*data && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, *data) >= 0) {
      rc = 0;
      *rank = r;
      dims[0] = (size_t)d[0];
      dims[1] = r > 1 ? (size_t)d[1] : 1;
    } else {
      free(*data);
      *data = NULL;
    }
  }
  H5Sclose(sp);
  H5Dclose(ds);
  return rc;
}

int h5in_dataset_u64(hid_t loc, const char *name, size_t *n, unsigned long long **data) {
  *data = NULL;
  if (H5Lexists(loc, name, H5P_DEFAULT) <= 0) return -1;
  hid_t ds = H5Dopen2(loc, name, H5P_DEFAULT);
  if (ds < 0) return -1;
  hid_t sp = H5Dget_space(ds);
  hsize_t d[8] = {0};
  int rc = -1, rank = H5Sget_simple_extent_ndims(sp);
  if (rank >= 1 && rank <= 8 && H5Sget_simple_extent_dims(sp, d, NULL) >= 0) {
    size_t cnt = 1;
    for (int k = 0; k < rank; k++) cnt *= (size_t)d[k];
    *data = malloc((cnt ? cnt : 1) * sizeof **data);
    if (*data && H5Dread(ds, H5T_NATIVE_ULLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, *data) >= 0) {
      rc = 0;
      *n = cnt;
    } else {
      free(*data);
      *data = NULL;
    }
  }
  H5Sclose(sp);
  H5Dclose(ds);
  return rc;
}

int h5out_tool_params(hid_t loc, const char *name, const tool_param *p, size_t n) {
  hid_t g = H5Gcreate2(loc, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  int rc = 0;
  for (size_t i = 0; i < n; i++) rc |= h5out_attr_double(g, p[i].name, p[i].value);
  H5Gclose(g);
  return rc;
}
