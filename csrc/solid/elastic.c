/* elastic.c -- the hemisphere's elastic surface operator (see elastic.h).
 *
 * getdp pro/hemisphere_axi.pro -msh mesh.msh -solve Operator_axi
 *   -setnumber Y .. -setnumber nu .. -setnumber FE_Order .. -setnumber R_L ..
 *   -setnumber N_OpNodes N -setstring OpNodesFile opnodes.txt -setstring ResDir DIR/
 */
#define _GNU_SOURCE
#include "solid/elastic.h"

#include <errno.h>
#include <hdf5.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/num.h"
#include "base/h5out.h"
#include "tools/getdp.h"
#include "tools/mesh.h"
#include "base/util.h"
#include "tools/proc.h"


const elastic_body elastic_lens = {"hemisphere", "material", "Y", "nu", 1.0};
const elastic_body elastic_substrate = {"substrate", "substrate", "Y_sub", "nu_sub", -1.0};

/* the body's mesh file: p->msh for the lens, p->dir/<name>.msh otherwise */
static void body_msh(const run_paths *p, const elastic_body *b, char *out, size_t len) {
  if (b == &elastic_lens)
    snprintf(out, len, "%s", p->msh);
  else
    util_path(out, len, "%s/%s.msh", p->dir, b->name);
}

/* a per-body work directory: p->dir/<what> for the lens, p->dir/<what>_<name> */
static void body_dir(const run_paths *p, const elastic_body *b, const char *what, char *out,
                     size_t len) {
  if (b == &elastic_lens)
    util_path(out, len, "%s/%s", p->dir, what);
  else
    util_path(out, len, "%s/%s_%s", p->dir, what, b->name);
}

int elastic_mesh(const elastic_setup *s, const run_paths *p, char *err, size_t len) {
  if (util_mkdirs(p->dir)) {
    snprintf(err, len, "cannot create %s: %s", p->dir, strerror(errno));
    return -1;
  }
  char geo[4096], msh[4096];
  snprintf(geo, sizeof geo, "%s/geo/%s_axi.geo", util_root(), s->body->name);
  body_msh(p, s->body, msh, sizeof msh);
  return mesh_generate(geo, msh, 2, s->gmsh, s->n_gmsh, NULL, 0, err, len);
}

void elastic_setup_free(elastic_setup *s) {
  free(s->gmsh);
  free(s->getdp);
  memset(s, 0, sizeof *s);
}

void elastic_op_free(elastic_op *op) {
  free(op->tag);
  free(op->r);
  free(op->z);
  free(op->Gz);
  free(op->Gr);
  memset(op, 0, sizeof *op);
}

/* Cache key: mesh bytes, nu, element order, the .pro sources (the body's
 * pro/<body>_axi.pro and every file it includes). */
static int op_key(const elastic_setup *st, const run_paths *p, unsigned long long *key, char *err,
                  size_t len) {
  const elastic_body *b = st->body;
  size_t n;
  char msh[4096];
  body_msh(p, b, msh, sizeof msh);
  char *m = util_read_file(msh, &n);
  if (!m) {
    snprintf(err, len, "%s: cannot read the mesh: %s", msh, strerror(errno));
    return -1;
  }
  unsigned long long h = util_hash(0, m, n);
  free(m);
  char buf[128];
  int w = snprintf(buf, sizeof buf, "nu=%.17g order=%d", st->nu, st->fe_order);
  h = util_hash(h, buf, (size_t)w);
  char path[4096];
  util_path(path, sizeof path, "%s/pro/%s_axi.pro", util_root(), b->name);
  if (util_hash_source(&h, path, err, len)) return -1;
  *key = h;
  return 0;
}

/* Read one NodeTable block into out[3 i] for operator node i; -1 if
 * malformed or a node is missing.  Scratch: by_tag (3 (maxtag+1)), seen. */
static int read_op_table(FILE *f, const elastic_op *op, size_t maxtag, double *by_tag,
                         unsigned char *seen, double *out) {
  memset(seen, 0, maxtag + 1);
  if (mesh_read_node_table(f, maxtag, by_tag, seen)) return -1;
  for (size_t i = 0; i < op->n; i++) {
    if (!seen[op->tag[i]]) return -1;
    memcpy(&out[3 * i], &by_tag[3 * op->tag[i]], 3 * sizeof(double));
  }
  return 0;
}

static size_t op_maxtag(const elastic_op *op) {
  size_t mt = 0;
  for (size_t i = 0; i < op->n; i++)
    if (op->tag[i] > mt) mt = op->tag[i];
  return mt;
}

/* Absolute directory path with trailing slash (getdp resolves relative
 * paths against the .pro file's directory). */
static int abs_dir(const char *dir, char *out, size_t len) {
  char *r = realpath(dir, NULL);
  if (!r) return -1;
  int w = snprintf(out, len, "%s/", r);
  free(r);
  return (w < 0 || (size_t)w >= len) ? -1 : 0;
}

/* the body's work directory p->dir/<what>[_<body>]/, created, as an
 * absolute path with a trailing slash; "cannot create" in err */
static int work_dir(const run_paths *p, const elastic_body *b, const char *what, char *out, size_t olen, char *err,
                    size_t len) {
  char work[4096];
  body_dir(p, b, what, work, sizeof work);
  if (util_mkdirs(work) || abs_dir(work, out, olen)) {
    snprintf(err, len, "cannot create %s: %s", work, strerror(errno));
    return -1;
  }
  return 0;
}

/* getdp on the body's .pro and mesh: `resolution` into workdir, with the
 * run's own parameters pre[], the case's getdp keys and extra[] (verbosity,
 * file names); "<what> failed: ..." in err */
static int body_getdp(const elastic_setup *s, const run_paths *p, const char *resolution,
                      const char *workdir, const tool_param *pre, size_t npre, char *const *extra, int n_extra,
                      const char *what, char *err, size_t len) {
  char pro[4096], msh[4096], e2[2048];
  snprintf(pro, sizeof pro, "%s/pro/%s_axi.pro", util_root(), s->body->name);
  body_msh(p, s->body, msh, sizeof msh);
  size_t np;
  tool_param *tp = tool_params_join(pre, npre, s->getdp, s->n_getdp, &np);
  if (!tp) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  int rc = getdp_solve(pro, msh, resolution, workdir, tp, np, extra, n_extra, e2, sizeof e2);
  free(tp);
  if (rc) snprintf(err, len, "%s failed: %s", what, e2);
  return rc;
}

/* Operator nodes from the mesh; writes the hat table. */
static int op_nodes(const run_paths *p, elastic_op *op, const char *table, char *err,
                    size_t len) {
  mesh_nodes mn;
  char msh[4096];
  body_msh(p, op->body, msh, sizeof msh);
  if (mesh_group_nodes(msh, 1, "Sur_Film", &mn, err, len)) return -1;
  op->n = mn.n;
  op->tag = malloc(mn.n * sizeof *op->tag);
  op->r = malloc(mn.n * sizeof *op->r);
  op->z = malloc(mn.n * sizeof *op->z);
  if (!op->tag || !op->r || !op->z) {
    mesh_nodes_free(&mn);
    snprintf(err, len, "out of memory");
    return -1;
  }
  for (size_t i = 0; i < mn.n; i++) {
    op->tag[i] = mn.tag[i];
    op->r[i] = mn.x[3 * i];
    op->z[i] = mn.x[3 * i + 1];
  }
  mesh_nodes_free(&mn);
  for (size_t i = 1; i < op->n; i++)
    if (!(op->r[i] > op->r[i - 1])) {
      snprintf(err, len, "%s: film-side nodes %zu and %zu share r = %g", msh, op->tag[i - 1],
               op->tag[i], op->r[i]);
      return -1;
    }
  if (!table) return 0;
  FILE *f = fopen(table, "w");
  if (!f) {
    snprintf(err, len, "cannot write %s: %s", table, strerror(errno));
    return -1;
  }
  fprintf(f, "0 -1\n");
  for (size_t i = 0; i < op->n; i++) fprintf(f, "%zu %.17g\n", i + 1, op->r[i]);
  fprintf(f, "%zu 1000\n", op->n + 1);
  if (fclose(f)) {
    snprintf(err, len, "cannot write %s", table);
    return -1;
  }
  return 0;
}

/* Exact 2 pi int hat_j r dr for the piecewise-linear hat of node j. */
static double hat_force(const elastic_op *op, size_t j) { return num_axi_hat_force(op->r, op->n, j); }

double elastic_load_force(const elastic_op *op, const double *q) {
  double F = 0;
  for (size_t j = 0; j < op->n; j++) F += q[j] * hat_force(op, j);
  return F;
}

void elastic_op_apply(const elastic_op *op, const double *q, double *uz, double *ur) {
  size_t n = op->n;
  for (size_t i = 0; i < n; i++) {
    double sz = 0, sr = 0;
    const double *gz = &op->Gz[i * n], *gr = &op->Gr[i * n];
    for (size_t j = 0; j < n; j++) {
      sz += gz[j] * q[j];
      sr += gr[j] * q[j];
    }
    if (uz) uz[i] = sz;
    if (ur) ur[i] = sr;
  }
}

static int cache_path(const run_paths *p, unsigned long long key, char *out, size_t len) {
  int w = snprintf(out, len, "%s/operator-%016llx.h5", p->cache, key);
  return (w < 0 || (size_t)w >= len) ? -1 : 0;
}

static int cache_read(const char *path, unsigned long long key, elastic_op *op) {
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  if (access(path, R_OK)) return -1;
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return -1;
  int rc = -1, rank;
  size_t d[2], nt;
  double kd = 0, nu = 0, order = 0;
  unsigned long long *tags = NULL;
  char keys[32], want[32];
  snprintf(want, sizeof want, "%016llx", key);
  if (h5in_attr_string(f, "key", keys, sizeof keys) || strcmp(keys, want) ||
      h5in_attr_double(f, "nu", &nu) || h5in_attr_double(f, "FE_Order", &order))
    goto done;
  (void)kd;
  if (h5in_dataset_u64(f, "tag", &nt, &tags)) goto done;
  op->n = nt;
  op->tag = malloc(nt * sizeof *op->tag);
  if (!op->tag) goto done;
  for (size_t i = 0; i < nt; i++) op->tag[i] = (size_t)tags[i];
  if (h5in_dataset(f, "r", &rank, d, &op->r) || d[0] != nt) goto done;
  if (h5in_dataset(f, "z", &rank, d, &op->z) || d[0] != nt) goto done;
  if (h5in_dataset(f, "YGz", &rank, d, &op->Gz) || rank != 2 || d[0] != nt || d[1] != nt) goto done;
  if (h5in_dataset(f, "YGr", &rank, d, &op->Gr) || rank != 2 || d[0] != nt || d[1] != nt) goto done;
  op->nu = nu;
  op->fe_order = (int)order;
  op->Y = 1.0;
  op->key = key;
  rc = 0;
done:
  free(tags);
  H5Fclose(f);
  if (rc) elastic_op_free(op);
  return rc;
}

static int cache_write(const char *path, const elastic_setup *st, const elastic_op *op) {
  h5out h;
  if (h5out_open(&h, path)) return -1;
  int rc = 0;
  char keys[32];
  snprintf(keys, sizeof keys, "%016llx", op->key);
  rc |= h5out_provenance(h.file, NULL);
  rc |= h5out_attr_string(h.file, "key", keys);
  rc |= h5out_tool_params(h.file, "gmsh_parameters", st->gmsh, st->n_gmsh);
  rc |= h5out_tool_params(h.file, "getdp_parameters", st->getdp, st->n_getdp);
  rc |= h5out_attr_string(h.file, "what",
                          op->body == &elastic_lens
                              ? "elastic surface operator of the hemisphere times Y: u_z(r_i) = "
                                "YGz[i][j] q_j / Y for a load piecewise linear in r (u_z > 0 into the lens)"
                              : "elastic surface operator of the substrate layer times Y_sub: -u_z(r_i) = "
                                "YGz[i][j] q_j / Y_sub for a load piecewise linear in r (> 0 into the layer)");
  rc |= h5out_attr_double(h.file, "nu", op->nu);
  rc |= h5out_attr_double(h.file, "FE_Order", op->fe_order);
  unsigned long long *tags = malloc(op->n * sizeof *tags);
  if (!tags) rc = -1;
  for (size_t i = 0; tags && i < op->n; i++) tags[i] = op->tag[i];
  size_t d1[2] = {op->n, 0}, d2[2] = {op->n, op->n};
  if (tags) rc |= h5out_dataset_u64(h.file, "tag", op->n, tags);
  free(tags);
  rc |= h5out_dataset(h.file, "r", 1, d1, op->r);
  rc |= h5out_dataset(h.file, "z", 1, d1, op->z);
  /* op is in its stored form, scaled to Y = 1 Pa (to_stored) */
  rc |= h5out_dataset(h.file, "YGz", 2, d2, op->Gz);
  rc |= h5out_dataset(h.file, "YGr", 2, d2, op->Gr);
  if (rc) {
    h5out_abort(&h);
    return -1;
  }
  return h5out_commit(&h);
}

/* the operator scaled to Y = 1 Pa, the form the cache stores */
static void to_stored(elastic_op *op) {
  for (size_t i = 0; i < op->n * op->n; i++) op->Gz[i] *= op->Y, op->Gr[i] *= op->Y;
  op->Y = 1.0;
}

static void op_scale(elastic_op *op, double Y) {
  double s = op->Y / Y;
  for (size_t i = 0; i < op->n * op->n; i++) {
    op->Gz[i] *= s;
    op->Gr[i] *= s;
  }
  op->Y = Y;
}

static int op_build(const elastic_setup *st, const run_paths *p, elastic_op *op, char *err,
                    size_t len) {
  char workabs[4096], table[4096], cols[4096], fz[4096], log[4096];
  if (work_dir(p, op->body, "operator", workabs, sizeof workabs, err, len)) return -1;
  util_path(table, sizeof table, "%sopnodes.txt", workabs);
  util_path(cols, sizeof cols, "%sop_cols.txt", workabs);
  util_path(fz, sizeof fz, "%sop_fz.txt", workabs);
  util_path(log, sizeof log, "%sgetdp.log", workabs);
  if (op_nodes(p, op, table, err, len)) return -1;
  unlink(cols);
  unlink(fz);
  int rc = -1;
  FILE *fc = NULL, *ff = NULL;
  double *col = NULL, *by_tag = NULL;
  unsigned char *seen = NULL;
  tool_param pre[] = {{"Load_Mode", 0}, {"N_OpNodes", (double)op->n}};
  char *extra[] = {"-v", "3", "-setstring", "OpNodesFile", table};
  if (body_getdp(st, p, "Operator_axi", workabs, pre, 2, extra, 5, "operator build", err, len))
    goto done;
  size_t n = op->n, maxtag = op_maxtag(op);
  op->Gz = malloc(n * n * sizeof *op->Gz);
  op->Gr = malloc(n * n * sizeof *op->Gr);
  col = malloc(3 * n * sizeof *col);
  by_tag = malloc(3 * (maxtag + 1) * sizeof *by_tag);
  seen = malloc(maxtag + 1);
  if (!op->Gz || !op->Gr || !col || !by_tag || !seen) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  fc = fopen(cols, "r");
  ff = fopen(fz, "r");
  if (!fc || !ff) {
    snprintf(err, len, "getdp wrote no operator columns (%s)", log);
    goto done;
  }
  for (size_t j = 0; j < n; j++) {
    double t, fzj;
    if (read_op_table(fc, op, maxtag, by_tag, seen, col)) {
      snprintf(err, len, "%s: column %zu of %zu is missing, malformed or lacks a node", cols,
               j + 1, n);
      goto done;
    }
    if (fscanf(ff, "%lf %lf", &t, &fzj) != 2) {
      snprintf(err, len, "%s: load check %zu of %zu missing", fz, j + 1, n);
      goto done;
    }
    /* getdp integrates qn n_z r ds per radian: -F_z / (2 pi) on the lens's
     * lower arc (n_z < 0), +F_z / (2 pi) on the substrate's top */
    double want = hat_force(op, j), got = -op->body->into * 2 * M_PI * fzj;
    if (!(fabs(got - want) <= 1e-8 * want)) {
      snprintf(err, len, "operator column %zu: getdp applied a load of %.6g N, expected %.6g N "
                         "(hat load of node %zu did not arrive)", j + 1, got, want, op->tag[j]);
      goto done;
    }
    for (size_t i = 0; i < n; i++) {
      op->Gr[i * n + j] = col[3 * i];
      op->Gz[i * n + j] = op->body->into * col[3 * i + 1];
    }
  }
  op->Y = st->Y;
  op->nu = st->nu;
  op->fe_order = st->fe_order;
  rc = 0;
done:
  if (fc) fclose(fc);
  if (ff) fclose(ff);
  free(col);
  free(by_tag);
  free(seen);
  return rc;
}

int elastic_operator(const elastic_setup *st, const run_paths *p, elastic_op *op, int *hit, char *err,
                     size_t len) {
  const elastic_body *b = st->body;
  memset(op, 0, sizeof *op);
  op->body = b;
  *hit = 0;
  unsigned long long key;
  if (op_key(st, p, &key, err, len)) return -1;
  char cpath[4096];
  if (cache_path(p, key, cpath, sizeof cpath)) {
    snprintf(err, len, "cache path too long");
    return -1;
  }
  if (cache_read(cpath, key, op) == 0) {
    *hit = 1;
    op->body = b;
    op_scale(op, st->Y);
    return 0;
  }
  op->body = b; /* a failed cache read cleared op */
  if (op_build(st, p, op, err, len)) {
    elastic_op_free(op);
    return -1;
  }
  op->key = key;
  /* stored as Y G and scaled back by 1/Y, as a cache hit reads it: a run
   * does not depend on the cache's state (a fresh G and (Y G)/Y differ in
   * the last bit: 2308 vs 2340 steps on tests/dewet_tcs.case) */
  to_stored(op);
  if (util_mkdirs(p->cache) || cache_write(cpath, st, op)) {
    snprintf(err, len, "cannot write the operator cache %s", cpath);
    elastic_op_free(op);
    return -1;
  }
  op_scale(op, st->Y);
  return 0;
}

int elastic_solve_direct(const elastic_setup *s, const run_paths *p, const elastic_op *op,
                         const double *rl, const double *q, size_t nl, const char *tag,
                         double *uz, double *ur, double *fz, char *err, size_t len) {
  char workabs[4096], load[4096], usurf[4096], fzp[4096], log[4096];
  if (op->body != s->body) {
    snprintf(err, len, "direct elastic solve: the operator is the %s's, the setup the %s's", op->body->name,
             s->body->name);
    return -1;
  }
  if (work_dir(p, op->body, "direct", workabs, sizeof workabs, err, len)) return -1;
  util_path(load, sizeof load, "%sload.txt", workabs);
  util_path(usurf, sizeof usurf, "%su_surf.txt", workabs);
  util_path(fzp, sizeof fzp, "%sfz_load.txt", workabs);
  util_path(log, sizeof log, "%sgetdp.log", workabs);
  FILE *f = fopen(load, "w");
  if (!f) {
    snprintf(err, len, "cannot write %s: %s", load, strerror(errno));
    return -1;
  }
  for (size_t i = 0; i < nl; i++) fprintf(f, "%.17g %.17g\n", rl[i], q[i]);
  if (fclose(f)) {
    snprintf(err, len, "cannot write %s", load);
    return -1;
  }
  unlink(usurf);
  unlink(fzp);
  int rc = -1;
  double *u = NULL, *by_tag = NULL;
  unsigned char *seen = NULL;
  FILE *fu = NULL;
  tool_param pre[] = {{"Load_Mode", 1}};
  char *extra[] = {"-v", "3", "-setstring", "LoadFile", load};
  if (body_getdp(s, p, "Elasticity_axi", workabs, pre, 1, extra, 5, "direct elastic solve", err, len))
    goto done;
  size_t maxtag = op_maxtag(op);
  u = malloc(3 * op->n * sizeof *u);
  by_tag = malloc(3 * (maxtag + 1) * sizeof *by_tag);
  seen = malloc(maxtag + 1);
  if (!u || !by_tag || !seen) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  fu = fopen(usurf, "r");
  if (!fu || read_op_table(fu, op, maxtag, by_tag, seen, u)) {
    snprintf(err, len, "%s: missing or malformed surface displacement", usurf);
    goto done;
  }
  for (size_t i = 0; i < op->n; i++) {
    if (ur) ur[i] = u[3 * i];
    if (uz) uz[i] = op->body->into * u[3 * i + 1];
  }
  FILE *ff = fopen(fzp, "r");
  double t, v;
  int ok = ff && fscanf(ff, "%lf %lf", &t, &v) == 2;
  if (ff) fclose(ff);
  if (!ok) {
    snprintf(err, len, "%s: missing load integral", fzp);
    goto done;
  }
  if (fz) *fz = -op->body->into * 2 * M_PI * v;
  if (tag) { /* keep the whole field */
    char fdir[4096], src[4200], dst[4200];
    util_path(fdir, sizeof fdir, "%s/fields", p->dir);
    util_path(src, sizeof src, "%su_vol.txt", workabs);
    util_path(dst, sizeof dst, "%s/u_%s%s%s.txt", fdir, op->body == &elastic_lens ? "" : op->body->name,
              op->body == &elastic_lens ? "" : "_", tag);
    if (util_mkdirs(fdir) || rename(src, dst)) {
      snprintf(err, len, "cannot keep the displacement field %s", dst);
      goto done;
    }
  }
  rc = 0;
done:
  if (fu) fclose(fu);
  free(u);
  free(by_tag);
  free(seen);
  return rc;
}
