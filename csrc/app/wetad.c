/* wetad.c -- the wetadhesion command.
 *
 *   wetad check CASE          parse and validate a case file, print its SI values
 *   wetad mesh CASE           mesh the geometry of the case (gmsh)
 *   wetad operator CASE       elastic surface operator (getdp, cached)
 *   wetad run CASE            run the case's model
 *   wetad bench CASE          wall times: mesh, operator build, cache hit
 *   wetad models              list the models
 *   wetad bench-surface [LC_UM...]  the 3-D film's H-matrix operator and
 *                             matrix-free solve at mesh spacings LC_UM [um]
 *                             (default 8 4 2); meshes under -o DIR
 *                             (default build/bench-surface)
 * Options: -o DIR  output directory (default results/<case name>)
 *          --resume  (run) continue from the last step stored in DIR/run.h5
 *          --continue  (run) --resume if DIR/run.h5 holds an unfinished run
 *                    (status running or interrupted), else a fresh run (the
 *                    Makefile's; the Slurm runner's rule)
 *          --fresh   (run) start afresh over an unfinished run.h5; without
 *                    --resume, --continue or --fresh an unfinished run is
 *                    not overwritten (exit status 2)
 *
 * Exit status: 0 success, 1 a tool or solver failed, 2 bad input.
 */
#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/bench3d.h"
#include "app/registry.h"
#include "base/case.h"
#include "base/h5out.h"
#include "base/util.h"
#include "film/interferogram.h"
#include "solid/elastic.h"
#include "solid/keys.h"

static void usage(FILE *f) {
  fprintf(f,
          "usage: wetad check|mesh|operator|run|bench CASE [-o DIR] [--resume|--continue|--fresh]\n"
          "       wetad interferogram CASE [-o DIR]   synthetic interferograms of the run ([optics])\n"
          "       wetad models\n"
          "       wetad bench-surface [LC_UM ...] [-o DIR]\n"
          "exit status: 0 ok, 1 tool or solver failure, 2 bad input, 75 stopped by a signal (resumable)\n");
}

static int provenance(hid_t file, void *ctx) { return h5out_provenance(file, ctx); }

/* the status of DIR/run.h5 into st ("" when there is none or it cannot be
 * read; running, a checkpoint, and interrupted are an unfinished run), and
 * *same: whether it was run from the case text `text` */
static void run_status(const char *dir, const char *text, char *st, size_t len, int *same) {
  char h5[4200];
  st[0] = 0, *same = 0;
  snprintf(h5, sizeof h5, "%s/run.h5", dir);
  if (access(h5, R_OK) != 0) return;
  H5E_auto2_t fn;
  void *cd;
  H5Eget_auto2(H5E_DEFAULT, &fn, &cd);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = H5Fopen(h5, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f >= 0) {
    if (h5in_attr_string(f, "status", st, len)) st[0] = 0;
    size_t n = strlen(text ? text : "") + 2;
    char *t = malloc(n);
    *same = t && !h5in_attr_string(f, "case_text", t, n) && !strcmp(t, text ? text : "");
    free(t);
    H5Fclose(f);
  }
  H5Eset_auto2(H5E_DEFAULT, fn, cd);
}

/* wetad run: the model on c into p->dir, unless an unfinished run.h5 is
 * there and neither --resume, --continue (the same case text) nor --fresh
 * says what to do with it; the exit status */
static int run_command(const case_t *c, run_paths *p, int resume, int cont, int fresh, char *err, size_t len) {
  const wetad_model *m = model_of(c);
  char st[64];
  int same;
  run_status(p->dir, c->text, st, sizeof st, &same);
  int unfinished = !strcmp(st, "running") || !strcmp(st, "interrupted");
  if (resume + cont + fresh > 1) {
    snprintf(err, len, "--resume, --continue and --fresh exclude one another");
    return 2;
  }
  if (unfinished && ((!resume && !cont && !fresh) || (cont && !same))) {
    /* hours of a 3-D run are not overwritten by a plain rerun, nor
     * continued under a case that has changed since */
    snprintf(err, len, "%.3000s/run.h5 holds an unfinished run (status %s)%s: continue it with --resume, or start "
             "afresh with --fresh", p->dir, st, same ? "" : " of another version of the case file");
    return 2;
  }
  if (cont && unfinished) {
    resume = 1;
    fprintf(stderr, "wetad: %s/run.h5 holds an unfinished run (status %s): continuing it\n", p->dir, st);
  }
  util_stop_on_signals(); /* SIGTERM, Ctrl-C: a film run stops after a checkpoint (film/driver.h) */
  int mr = m->run(c, p, resume, err, len);
  return mr ? (mr == MODEL_INTERRUPTED ? WETAD_EXIT_INTERRUPTED : 1) : 0;
}

static int print_case(const case_t *c) {
  printf("case %s (model %s: %s)\n", c->name, c->model->name, c->model->what);
  for (size_t i = 0; i < c->nval; i++) {
    const case_value *v = &c->val[i];
    if (!case_uses(c, v->key->section)) continue;
    if (v->key->kind == CASE_STR)
      printf("  [%s] %-12s = %-24s %s\n", v->key->section, v->key->key, v->str, v->line ? "" : "(default)");
    else
      printf("  [%s] %-12s = %-24.10g %s\n", v->key->section, v->key->key, v->num,
             v->line ? "" : "(default)");
  }
  return 0;
}

/* Benchmark (prints times, asserts nothing): mesh, operator build into a
 * fresh cache, cache hit. */
static int bench(const case_t *c, const elastic_setup *lens, run_paths *p, char *err, size_t len) {
  char cache[4096];
  util_path(cache, sizeof cache, "%s/bench-cache", p->dir);
  util_path(p->cache, sizeof p->cache, "%s", cache);
  double t0 = util_now();
  if (elastic_mesh(lens, p, err, len)) return 1;
  double t_mesh = util_now() - t0;
  char cpath[4200];
  elastic_op op;
  int hit;
  t0 = util_now();
  if (elastic_operator(lens, p, &op, &hit, err, len)) return 1;
  double t_build = util_now() - t0;
  size_t n = op.n;
  util_path(cpath, sizeof cpath, "%s/operator-%016llx.h5", cache, op.key);
  elastic_op_free(&op);
  if (hit) {
    snprintf(err, len, "bench: the fresh operator cache was not empty");
    return 1;
  }
  t0 = util_now();
  if (elastic_operator(lens, p, &op, &hit, err, len)) return 1;
  double t_hit = util_now() - t0;
  elastic_op_free(&op);
  remove(cpath);
  printf("bench %s (%zu operator nodes, FE order %d)\n", c->name, n, lens->fe_order);
  printf("  mesh (gmsh)              %8.3f s\n", t_mesh);
  printf("  operator build (getdp)   %8.3f s   %.4f s per column\n", t_build, t_build / (double)n);
  printf("  operator cache hit       %8.3f s   build/hit = %.0f\n", t_hit, t_build / t_hit);
  return hit ? 0 : 1;
}

#ifndef WETAD_BUILD_REV
#define WETAD_BUILD_REV "unknown"
#endif

int main(int argc, char **argv) {
  util_set_build_revision(WETAD_BUILD_REV); /* the Makefile's link rule: git describe then */
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  const char *cmd = argv[1];
  if (!strcmp(cmd, "-h") || !strcmp(cmd, "--help") || !strcmp(cmd, "help")) {
    usage(stdout);
    return 0;
  }
  if (!strcmp(cmd, "models")) {
    for (size_t i = 0; i < wetad_models_len; i++)
      printf("%-16s %s (sections: %s)\n", wetad_models[i]->schema.name, wetad_models[i]->schema.what,
             wetad_models[i]->schema.sections);
    return 0;
  }
  int brc = bench3d_command(argc, argv);
  if (brc >= 0) return brc;
  const char *path = NULL, *outdir = NULL;
  int resume = 0, cont = 0, fresh = 0;
  for (int i = 2; i < argc; i++) {
    if (!strcmp(argv[i], "-o") && i + 1 < argc)
      outdir = argv[++i];
    else if (!strcmp(argv[i], "--resume"))
      resume = 1;
    else if (!strcmp(argv[i], "--continue"))
      cont = 1;
    else if (!strcmp(argv[i], "--fresh"))
      fresh = 1;
    else if (argv[i][0] == '-') {
      fprintf(stderr, "wetad: unknown option '%s'\n", argv[i]);
      usage(stderr);
      return 2;
    } else if (!path)
      path = argv[i];
    else {
      fprintf(stderr, "wetad: more than one case file ('%s', '%s')\n", path, argv[i]);
      return 2;
    }
  }
  if (!path) {
    usage(stderr);
    return 2;
  }
  char err[4096];
  if (wetad_registry_init()) {
    fprintf(stderr, "wetad: out of memory (model registry)\n");
    return 1;
  }
  case_t *c = case_load(path, err, sizeof err);
  if (!c) {
    fprintf(stderr, "wetad: %s\n", err);
    return 2;
  }
  int rc = 0;
  run_paths p;
  run_paths_init(&p, c, outdir);
  /* the lens's values, for the commands that mesh it and build its operator */
  elastic_setup lens = {0};
  int need_lens = !strcmp(cmd, "mesh") || !strcmp(cmd, "operator") || !strcmp(cmd, "bench");
  if (need_lens && solid_setup_read(c, &elastic_lens, &lens, err, sizeof err)) {
    fprintf(stderr, "wetad: %s\n", err);
    case_free(c);
    return 1;
  }
  if (!strcmp(cmd, "check")) {
    print_case(c);
  } else if (!strcmp(cmd, "mesh")) {
    if (elastic_mesh(&lens, &p, err, sizeof err)) rc = 1;
    else printf("mesh: %s\n", p.msh);
  } else if (!strcmp(cmd, "operator")) {
    elastic_op op;
    int hit;
    double t0 = util_now();
    if (elastic_mesh(&lens, &p, err, sizeof err) || elastic_operator(&lens, &p, &op, &hit, err, sizeof err))
      rc = 1;
    else {
      printf("operator: %zu nodes, %s, %.2f s\n", op.n, hit ? "cache hit" : "built", util_now() - t0);
      elastic_op_free(&op);
    }
  } else if (!strcmp(cmd, "interferogram")) {
    if (!case_uses(c, "optics")) {
      snprintf(err, sizeof err, "%s: model %s has no film to image ([optics])", c->path, c->model->name);
      rc = 2;
    } else {
      interfero_opts o;
      interfero_movie mv;
      interfero_read(c, &o, &mv);
      if (film_interferogram(&o, &mv, p.dir, isatty(2), provenance, (void *)c, err, sizeof err)) rc = 1;
    }
  } else if (!strcmp(cmd, "bench")) {
    rc = bench(c, &lens, &p, err, sizeof err);
  } else if (!strcmp(cmd, "run")) {
    rc = run_command(c, &p, resume, cont, fresh, err, sizeof err);
  } else {
    fprintf(stderr, "wetad: unknown command '%s'\n", cmd);
    usage(stderr);
    rc = 2;
  }
  if (rc) fprintf(stderr, "wetad: %s\n", err);
  elastic_setup_free(&lens);
  case_free(c);
  return rc;
}
