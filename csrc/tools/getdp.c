/* getdp.c -- see getdp.h. */
#define _GNU_SOURCE
#include "tools/getdp.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util.h"
#include "tools/mesh.h"
#include "tools/proc.h"

int getdp_solve(const char *pro, const char *msh, const char *resolution, const char *resdir,
                const tool_param *p, size_t np, char *const *extra, int n_extra, char *err, size_t len) {
  proc_argv a = {0};
  char log[4200], e2[2048];
  int rc = -1;
  char *abs = util_mkdirs(resdir) ? NULL : realpath(resdir, NULL);
  if (!abs) {
    snprintf(err, len, "cannot create %s", resdir);
    return -1;
  }
  resdir = abs; /* getdp resolves relative output paths from the .pro file's directory */
  snprintf(log, sizeof log, "%s/getdp.log", resdir);
  if (proc_argv_add(&a, "getdp") || proc_argv_add(&a, pro) || proc_argv_add(&a, "-msh") ||
      proc_argv_add(&a, msh) || proc_argv_add(&a, "-solve") ||
      proc_argv_add(&a, resolution) || proc_argv_add(&a, "-setstring") ||
      proc_argv_add(&a, "ResDir") || proc_argv_addf(&a, "%s/", resdir) ||
      /* getdp's .pre and .res go to the run's directory, not beside the .pro
       * (runs in parallel on one .pro would overwrite each other's) */
      proc_argv_add(&a, "-name") || proc_argv_addf(&a, "%s/getdp", resdir) || proc_argv_params(&a, p, np)) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  for (int i = 0; i < n_extra; i++)
    if (proc_argv_add(&a, extra[i])) {
      snprintf(err, len, "out of memory");
      goto done;
    }
  if (proc_run(&a, log, e2, sizeof e2)) {
    snprintf(err, len, "getdp on %s failed: %s", pro, e2);
    goto done;
  }
  rc = 0;
done:
  proc_argv_free(&a);
  free(abs);
  return rc;
}

int mesh_morph_z(const char *in, const char *out, double z_lo, double z_hi, double dz, char *err,
                  size_t len) {
  size_t n = 0;
  char *src = util_read_file(in, &n);
  if (!src) {
    snprintf(err, len, "cannot read %s", in);
    return -1;
  }
  char *nodes = strstr(src, "$Nodes\n"), *end = nodes ? strstr(nodes, "$EndNodes") : NULL;
  if (!nodes || !end) {
    snprintf(err, len, "%s: no $Nodes section (msh 2.2 expected)", in);
    free(src);
    return -1;
  }
  size_t cap = n + (size_t)(end - nodes) + 1024, m = 0;
  char *dst = malloc(cap);
  if (!dst) {
    free(src);
    snprintf(err, len, "out of memory");
    return -1;
  }
  char *p = nodes + strlen("$Nodes\n");
  memcpy(dst, src, (size_t)(p - src));
  m = (size_t)(p - src);
  char *q;
  long count = strtol(p, &q, 10);
  m += (size_t)snprintf(dst + m, cap - m, "%ld\n", count);
  p = q;
  for (long k = 0; k < count; k++) {
    long tag = strtol(p, &q, 10);
    double x = strtod(q, &q), y = strtod(q, &q), z = strtod(q, &q);
    if (q == p) {
      snprintf(err, len, "%s: node %ld of %ld unreadable", in, k + 1, count);
      free(src), free(dst);
      return -1;
    }
    p = q;
    double t = (z - z_lo) / (z_hi - z_lo);
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    if (cap - m < 128) {
      snprintf(err, len, "%s: node section larger than expected", in);
      free(src), free(dst);
      return -1;
    }
    m += (size_t)snprintf(dst + m, cap - m, "%ld %.17g %.17g %.17g\n", tag, x, y, z + dz * t);
  }
  while (*p == '\n' || *p == ' ' || *p == '\r') p++;
  size_t rest = n - (size_t)(p - src);
  if (cap - m < rest + 1) {
    char *d2 = realloc(dst, m + rest + 1);
    if (!d2) {
      free(src), free(dst);
      snprintf(err, len, "out of memory");
      return -1;
    }
    dst = d2;
  }
  memcpy(dst + m, p, rest);
  m += rest;
  int rc = util_write_file(out, dst, m);
  if (rc) snprintf(err, len, "cannot write %s", out);
  free(src), free(dst);
  return rc;
}

int getdp_iterations(const char *resdir, int *converged, int *its, double *inc, char *err, size_t len) {
  char path[4200];
  snprintf(path, sizeof path, "%s/getdp.log", resdir);
  FILE *f = fopen(path, "r");
  char *line = NULL;
  size_t cap = 0;
  int found = 0;
  *converged = 0, *its = 0, *inc = NAN;
  while (f && getline(&line, &cap, f) >= 0) {
    const char *p = strstr(line, "IterativeLoop ");
    if (!p) continue;
    /* "IterativeLoop converged (8 iterations, residual 5.049e-05)", "(1 iteration, ...",
     * "IterativeLoop did NOT converge (100 iterations, residual ...)" */
    int conv = !strncmp(p, "IterativeLoop converged (", 25);
    if (!conv && strncmp(p, "IterativeLoop did NOT converge (", 31)) continue;
    const char *q = strchr(p, '('), *r = strstr(p, "residual ");
    if (!q || !r) continue;
    found = 1, *converged = conv;
    *its = (int)strtol(q + 1, NULL, 10);
    *inc = strtod(r + 9, NULL);
  }
  if (f) fclose(f);
  free(line);
  if (!found) snprintf(err, len, "%s: no IterativeLoop report", path);
  return found ? 0 : -1;
}
