/* hertz.c -- model hertz_axi: the elastic surface operator of the hemisphere
 * under the Hertz pressure p = P0 (1 - r^2/a^2)^(1/2), P0 = 2 a E* / (pi R_L).
 * Inside the contact the surface must become flat:
 *   u_z(r) - u_z(0) = -r^2 / (2 R_L)   for r < a,
 * and the load must carry F = 2 pi P0 a^2 / 3.
 *
 * Run: wetad run cases/hertz.case   (make hertz)
 * Out: results/hertz/hertz.h5 (r, q, u_z, u_r, Hertz shape), summary.json.
 */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analytic/analytic.h"
#include "base/h5out.h"
#include "base/summary.h"
#include "models/hertz/hertz.h"
#include "solid/elastic.h"
#include "solid/keys.h"
#include "base/util.h"
#include "tools/proc.h"

/* the case's values, read once */
typedef struct {
  double R, a, Y, nu; /* lens radius, contact radius [m], lens material [Pa, -] */
  elastic_setup lens;
} hertz_params;

static int hertz_params_read(const case_t *c, hertz_params *hp, char *err, size_t len) {
  hp->R = case_num(c, "geometry", "R_L");
  hp->a = case_num(c, "hertz", "a");
  hp->Y = case_num(c, "material", "Y");
  hp->nu = case_num(c, "material", "nu");
  return solid_setup_read(c, &elastic_lens, &hp->lens, err, len);
}

static int hertz_run(const case_t *c, const run_paths *p, const hertz_params *hp, char *err, size_t len);

int model_hertz_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len) {
  if (model_no_resume(c, resume, err, len)) return -1;
  hertz_params hp;
  if (hertz_params_read(c, &hp, err, len)) return -1;
  int rc = hertz_run(c, p, &hp, err, len);
  elastic_setup_free(&hp.lens);
  return rc;
}

static int hertz_run(const case_t *c, const run_paths *p, const hertz_params *hp, char *err, size_t len) {
  double t0 = util_now();
  if (elastic_mesh(&hp->lens, p, err, len)) return -1;
  double t_mesh = util_now() - t0;
  elastic_op op;
  int hit;
  t0 = util_now();
  if (elastic_operator(&hp->lens, p, &op, &hit, err, len)) return -1;
  double t_op = util_now() - t0;
  fprintf(stderr, "wetad: operator %zu x %zu nodes (%s, %.2f s)\n", op.n, op.n,
          hit ? "cache hit" : "built with getdp", t_op);

  double R = hp->R, a = hp->a;
  double Es = hertz_estar(hp->Y, hp->nu);
  double P0 = hertz_p0(a, R, Es);
  size_t n = op.n;
  double *q = malloc(n * sizeof *q), *uz = malloc(n * sizeof *uz), *ur = malloc(n * sizeof *ur);
  double *shape = malloc(n * sizeof *shape);
  int rc = -1;
  if (!q || !uz || !ur || !shape) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  for (size_t i = 0; i < n; i++) q[i] = hertz_pressure(op.r[i], a, P0);
  elastic_op_apply(&op, q, uz, ur);
  double dev = 0;
  for (size_t i = 0; i < n; i++) {
    shape[i] = uz[0] - op.r[i] * op.r[i] / (2 * R);
    if (op.r[i] < a && fabs(uz[i] - shape[i]) > dev) dev = fabs(uz[i] - shape[i]);
  }
  double F = elastic_load_force(&op, q), FH = hertz_force(a, P0);
  double shape_rel = dev / (a * a / (2 * R));

  char path[4096];
  util_path(path, sizeof path, "%s/hertz.h5", p->dir);
  h5out h;
  if (h5out_open(&h, path)) {
    snprintf(err, len, "cannot create %s", path);
    goto done;
  }
  size_t d[2] = {n, 0};
  int w = h5out_provenance(h.file, c);
  w |= h5out_dataset(h.file, "r", 1, d, op.r);
  w |= h5out_dataset(h.file, "q", 1, d, q);
  w |= h5out_dataset(h.file, "u_z", 1, d, uz);
  w |= h5out_dataset(h.file, "u_r", 1, d, ur);
  w |= h5out_dataset(h.file, "u_z_hertz", 1, d, shape);
  w |= h5out_attr_double(h.file, "P0", P0);
  w |= h5out_attr_double(h.file, "force_N", F);
  w |= h5out_attr_double(h.file, "force_hertz_N", FH);
  w |= h5out_attr_double(h.file, "shape_dev_rel", shape_rel);
  if (w || h5out_commit(&h)) {
    h5out_abort(&h);
    snprintf(err, len, "cannot write %s", path);
    goto done;
  }
  json_t *js = json_pack("{s:s, s:i, s:f, s:f, s:f, s:f, s:f, s:f, s:b, s:f, s:f}",
                         "case", c->name, "operator_nodes", (int)n, "P0_Pa", P0, "force_N", F,
                         "force_hertz_N", FH, "force_rel_err", F / FH - 1, "shape_dev_rel",
                         shape_rel, "u_z_apex_m", uz[0], "operator_cache_hit", hit, "mesh_s",
                         t_mesh, "operator_s", t_op);
  if (summary_write(js, p->dir)) {
    snprintf(err, len, "cannot write %s/summary.json", p->dir);
    goto done;
  }
  printf("hertz: P0 = %.6g Pa, force %.6g N (Hertz %.6g N, %+.3f%%), shape deviation %.3f%% of "
         "a^2/2R\n", P0, F, FH, 100 * (F / FH - 1), 100 * shape_rel);
  printf("results: %s/hertz.h5, %s/summary.json\n", p->dir, p->dir);
  rc = 0;
done:
  free(q);
  free(uz);
  free(ur);
  free(shape);
  elastic_op_free(&op);
  return rc;
}
