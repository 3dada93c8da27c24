/* test_formulations.c -- every formulation opens and runs alone (issue 23):
 * the run lines written in the headers of geo/, pro/, pro/lib/ and
 * tests/getdp/ files are executed as written, with their DefineConstant
 * defaults and no file from the C layer, in a scratch copy of geo/ and pro/
 * (getdp writes next to the .pro it runs), and a number of each model's
 * default problem is checked against an analytic value or the C layer's
 * result for the same problem.
 *
 * A run block is a header comment line "// Run...:" followed by lines
 * "//   gmsh ..." or "//   getdp ..." (indented by at least two spaces; a
 * trailing backslash continues a line); its commands run from the scratch
 * directory, so paths are those of the repository root.
 *
 *  hemisphere  pro/hemisphere_axi.pro alone: the hemisphere under the Hertz
 *      pressure of a = 250 um (make hertz's mesh): the apex displacement
 *      equals make hertz's u_z_apex_m (the C layer: cases/hertz.case) within
 *      1e-3 (the FE solves differ only in how the load enters, continuous
 *      here, piecewise linear on the 1 um operator nodes there: measured
 *      1.6e-5; issue 23 asks 1%), and the applied force 2 pi int q n_z r ds
 *      equals Hertz's 4 E* a^3 / (3 R) within 1e-3 (measured 1.2e-5).
 *  substrate   pro/substrate_axi.pro alone: the layer (H = 250 um, Y = 100
 *      kPa) under fig2_9's Hertz pressure: u_z at r = 0 equals the C
 *      layer's substrate operator (tests/formulation_substrate.case, the same
 *      layer and mesh) applied to the same pressure within 1e-3 (measured
 *      8e-6: the load's representation, as above).
 *  pillar      pro/pillar_cell.pro alone: the punch pushed 1 um into the
 *      cell (model 1, linear): the stiffness from the strain energy,
 *      8 (2 W / Delta) / Delta for the whole pillar, equals the C layer's
 *      F_p / delta (tests/formulation_pillar.case; its force is the skin
 *      integral of the stress round the punch, an independent route)
 *      within 1% (the routes differ by 0.15% on this mesh, P2).
 *  electro     pro/electroadhesion.pro alone: 2 kV, electrostatic, P1 on the
 *      .geo's coarse default mesh: the field energy equals the C layer's run
 *      of the same problem (tests/formulation_electro.case) within 1% (two
 *      meshes of the same sizes: gmsh's 3-D mesher HXT is not
 *      deterministic).
 *  fixtures    every .geo of tests/getdp meshes alone with its defaults and
 *      every .pro there solves alone on it; the parallel-plate
 *      capacitor's field energy equals C V^2 / 2 = eps0 eps_r A V^2 / (2 d)
 *      within 1e-6 (its defaults: 1 x 1 mm, d = 100 um, eps_r = 3, 1000 V;
 *      the slab's uniform field is exact in P1: measured 8e-13).
 *  run_lines   every file with a run block in geo/, pro/, pro/lib/,
 *      tests/getdp/ other than the four models above runs it; each model's
 *      .geo and .pro have one (so the tests above cannot pass by running
 *      nothing).
 *  gui_pair    scripts/gui_pair.sh's ONELAB pair of the hemisphere, run by
 *      gmsh as the GUI's Run does (gmsh MODEL.pro -run: gmsh meshes the .geo
 *      of the same name, getdp solves): the apex displacement equals the
 *      make hertz's within 1e-3 (as the hemisphere test; a mesh of its own:
 *      measured 1.9e-5).
 */
#include <check.h>
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <jansson.h>

#include "analytic/analytic.h"
#include "base/case.h"
#include "base/util.h"
#include "check_main.h"
#include "models/electro/electro.h"
#include "models/hertz/hertz.h"
#include "models/pillar/pillar.h"
#include "run_case.h"
#include "solid/elastic.h"
#include "solid/keys.h"
#include "tools/proc.h"

#define EPS0 8.8541878128e-12
#define MAX_CMDS 16

/* ---- run blocks ---- */

typedef struct {
  char *cmd[MAX_CMDS];
  int n;
} run_block;

static void block_free(run_block *b) {
  for (int i = 0; i < b->n; i++) free(b->cmd[i]);
  b->n = 0;
}

/* the text after "//" and the indentation, or NULL if the line is not an
 * indented comment line */
static const char *indented(const char *line) {
  if (strncmp(line, "//", 2)) return NULL;
  const char *s = line + 2;
  int sp = 0;
  while (*s == ' ') s++, sp++;
  return sp >= 2 && *s && *s != '\n' ? s : NULL;
}

/* the run block of a file's header (none: n = 0) */
static run_block read_block(const char *path) {
  run_block b = {.n = 0};
  FILE *f = fopen(path, "r");
  ck_assert_msg(f, "cannot open %s", path);
  char line[1024], cur[4096] = "";
  int in = 0;
  while (fgets(line, sizeof line, f)) {
    if (!in) {
      size_t l = strlen(line);
      while (l && (line[l - 1] == '\n' || line[l - 1] == ' ')) line[--l] = 0;
      const char *s = line;
      if (strncmp(s, "//", 2)) continue;
      s += 2;
      while (*s == ' ') s++;
      in = !strncmp(s, "Run", 3) && l && line[l - 1] == ':';
      continue;
    }
    const char *t = indented(line);
    if (!t) break;
    char part[1024];
    snprintf(part, sizeof part, "%s", t);
    size_t l = strlen(part);
    while (l && (part[l - 1] == '\n' || part[l - 1] == ' ')) part[--l] = 0;
    int cont = l && part[l - 1] == '\\';
    if (cont) part[--l] = 0;
    strncat(cur, part, sizeof cur - strlen(cur) - 2);
    if (cont) {
      strcat(cur, " ");
      continue;
    }
    ck_assert_msg(b.n < MAX_CMDS, "%s: too many run lines", path);
    ck_assert_msg(!strncmp(cur, "gmsh ", 5) || !strncmp(cur, "getdp ", 6),
                  "%s: a run line runs gmsh or getdp, not '%s'", path, cur);
    ck_assert_msg(!strpbrk(cur, "\"'$`|;&<>*"), "%s: a run line is plain words (no shell): '%s'", path, cur);
    b.cmd[b.n++] = strdup(cur);
    cur[0] = 0;
  }
  fclose(f);
  return b;
}

/* a fresh scratch copy of geo/ and pro/ (tests/getdp too) in OUT/formulations/NAME */
static void scratch(const char *name, char *dir, size_t len) {
  char err[4096], log[1200];
  snprintf(dir, len, "%s/formulations/%s", out_dir(), name);
  ck_assert(util_mkdirs(dir) == 0);
  char *abs = realpath(dir, NULL);
  ck_assert(abs);
  snprintf(dir, len, "%s", abs);
  free(abs);
  snprintf(log, sizeof log, "%s.copy.log", dir);
  proc_argv a = {0};
  ck_assert(!proc_argv_add(&a, "rm") && !proc_argv_add(&a, "-rf") && !proc_argv_addf(&a, "%s/geo", dir) &&
            !proc_argv_addf(&a, "%s/pro", dir) && !proc_argv_addf(&a, "%s/tests", dir));
  ck_assert_msg(proc_run(&a, log, err, sizeof err) == 0, "%s", err);
  proc_argv_free(&a);
  ck_assert(util_mkdirs(dir) == 0);
  char tests[1200];
  snprintf(tests, sizeof tests, "%s/tests", dir);
  ck_assert(util_mkdirs(tests) == 0);
  const char *src[][2] = {{"geo", ""}, {"pro", ""}, {"tests/getdp", "/tests"}};
  for (size_t i = 0; i < 3; i++) {
    proc_argv c = {0};
    ck_assert(!proc_argv_add(&c, "cp") && !proc_argv_add(&c, "-r") &&
              !proc_argv_addf(&c, "%s/%s", util_root(), src[i][0]) && !proc_argv_addf(&c, "%s%s", dir, src[i][1]));
    ck_assert_msg(proc_run(&c, log, err, sizeof err) == 0, "%s", err);
    proc_argv_free(&c);
  }
}

/* run one command line (words) from dir; its log in dir/NAME_k.log */
static void run_line(const char *dir, const char *cmd, const char *tag, int k) {
  char err[4096], log[1400], buf[4096];
  snprintf(log, sizeof log, "%s/%s_%d.log", dir, tag, k);
  snprintf(buf, sizeof buf, "%s", cmd);
  proc_argv a = {0};
  for (char *w = strtok(buf, " "); w; w = strtok(NULL, " ")) ck_assert(!proc_argv_add(&a, w));
  char cwd[4096];
  ck_assert(getcwd(cwd, sizeof cwd));
  ck_assert(chdir(dir) == 0);
  int rc = proc_run(&a, log, err, sizeof err);
  ck_assert(chdir(cwd) == 0);
  proc_argv_free(&a);
  printf("  $ %s  (rc %d)\n", cmd, rc);
  ck_assert_msg(rc == 0, "'%s' failed: %s (log %s)", cmd, err, log);
}

/* the run blocks of the files (relative to the root), deduplicated, run in order */
static void run_files(const char *dir, const char *const *files, size_t nf, const char *tag) {
  char *done[4 * MAX_CMDS];
  int nd = 0;
  for (size_t i = 0; i < nf; i++) {
    char path[1400];
    snprintf(path, sizeof path, "%s/%s", util_root(), files[i]);
    run_block b = read_block(path);
    ck_assert_msg(b.n > 0, "%s has no run block (// Run...: and indented gmsh/getdp lines)", files[i]);
    for (int k = 0; k < b.n; k++) {
      int seen = 0;
      for (int j = 0; j < nd; j++) seen |= !strcmp(done[j], b.cmd[k]);
      if (seen) continue;
      run_line(dir, b.cmd[k], tag, nd);
      ck_assert(nd < 4 * MAX_CMDS);
      done[nd++] = strdup(b.cmd[k]);
    }
    block_free(&b);
  }
  for (int j = 0; j < nd; j++) free(done[j]);
}

/* ---- reading getdp's outputs ---- */

/* the last number of the first line of FILE, and the k-th from the end (k = 0: last) */
static double last_number(const char *path, int k) {
  FILE *f = fopen(path, "r");
  ck_assert_msg(f, "no output %s", path);
  char line[4096];
  ck_assert_msg(fgets(line, sizeof line, f), "%s is empty", path);
  fclose(f);
  double v[64];
  int n = 0;
  char *e, *s = line;
  for (double x = strtod(s, &e); e != s && n < 64; x = strtod(s, &e)) v[n++] = x, s = e;
  ck_assert_msg(n > k, "%s: fewer than %d numbers", path, k + 1);
  return v[n - 1 - k];
}

/* ---- the models ---- */

/* a model's default problem alone: the run blocks of geo/GEO.geo and
 * pro/PRO.pro in the fresh scratch copy OUT/formulations/NAME (into dir);
 * the k-th number from the end of the first line of its output pro/OUT */
static double run_model(const char *name, const char *geo, const char *pro, const char *out, int k, char *dir,
                        size_t len) {
  char g[256], q[256], p[1600];
  snprintf(g, sizeof g, "geo/%s.geo", geo);
  snprintf(q, sizeof q, "pro/%s.pro", pro);
  scratch(name, dir, len);
  const char *files[] = {g, q};
  run_files(dir, files, 2, "run");
  snprintf(p, sizeof p, "%s/pro/%s", dir, out);
  return last_number(p, k);
}

START_TEST(hemisphere) {
  char dir[1200], p[1400];
  double uz = run_model("hemisphere", "hemisphere_axi", "hemisphere_axi", "u_centre.txt", 1, dir,
                        sizeof dir); /* (u_r, u_z, 0) */
  snprintf(p, sizeof p, "%s/pro/fz_load.txt", dir);
  double F = 2 * M_PI * fabs(last_number(p, 0));
  const double R = 1.7e-3, a = 250e-6, Es = hertz_estar(1.365e6, 0.49), FH = hertz_force(a, hertz_p0(a, R, Es));
  json_t *js = run_case_path("cases/hertz.case", "formulation_hertz", model_hertz_run);
  double uc = jnum(js, "u_z_apex_m");
  printf("hemisphere: alone u_z(apex) = %.6e m, make hertz %.6e m (%+.2e, tolerance 1e-3); force %.6e N, "
         "Hertz 4 E* a^3 / 3R = %.6e N (%+.2e, tolerance 1e-3)\n", uz, uc, uz / uc - 1, F, FH, F / FH - 1);
  ck_assert(fabs(uz / uc - 1) <= 1e-3);
  ck_assert(fabs(F / FH - 1) <= 1e-3);
  json_decref(js);
}
END_TEST

START_TEST(substrate) {
  char dir[1200], p[1400], err[4096];
  /* the top sinks: u_z < 0 */
  double uz = -run_model("substrate", "substrate_axi", "substrate_axi", "u_centre.txt", 1, dir, sizeof dir);
  snprintf(p, sizeof p, "%s/tests/formulation_substrate.case", util_root());
  case_t *c = case_load(p, err, sizeof err);
  ck_assert_msg(c, "%s", err);
  run_paths rp;
  char out[1200];
  snprintf(out, sizeof out, "%s/formulation_substrate", out_dir());
  run_paths_init(&rp, c, out);
  util_path(rp.cache, sizeof rp.cache, "%s/cache", out_dir());
  elastic_setup ss;
  ck_assert_msg(solid_setup_read(c, &elastic_substrate, &ss, err, sizeof err) == 0, "%s", err);
  elastic_op op;
  int hit;
  ck_assert_msg(elastic_mesh(&ss, &rp, err, sizeof err) == 0, "%s", err);
  ck_assert_msg(elastic_operator(&ss, &rp, &op, &hit, err, sizeof err) == 0, "%s", err);
  const double a = 250e-6, P0 = hertz_p0(a, 1.7e-3, hertz_estar(1.365e6, 0.49));
  double *q = malloc(op.n * sizeof *q), *u = malloc(op.n * sizeof *u);
  ck_assert(q && u);
  for (size_t i = 0; i < op.n; i++) q[i] = hertz_pressure(op.r[i], a, P0);
  elastic_op_apply(&op, q, u, NULL);
  ck_assert(op.r[0] == 0);
  printf("substrate: alone u_z(0) = %.6e m, the C layer's operator %.6e m (%+.2e, tolerance 1e-3)\n", uz, u[0],
         uz / u[0] - 1);
  ck_assert(fabs(uz / u[0] - 1) <= 1e-3);
  free(q), free(u);
  elastic_op_free(&op);
  elastic_setup_free(&ss);
  case_free(c);
}
END_TEST

START_TEST(pillar) {
  char dir[1200];
  const double Delta = 1e-6; /* pillar_cell.pro's default */
  double W = run_model("pillar", "pillar_cell", "pillar_cell", "energy.txt", 0, dir, sizeof dir);
  double kW = 8 * 2 * W / (Delta * Delta);
  json_t *js = run_case_path("tests/formulation_pillar.case", "formulation_pillar", model_pillar_run);
  double kC = jnum(js, "F_p_N") / jnum(js, "delta_m");
  printf("pillar: alone 8 (2 W / Delta) / Delta = %.6e N/m (W = %.6e J of the cell), the C layer's F_p / delta "
         "= %.6e N/m (%+.2e, tolerance 1%%)\n", kW, W, kC, kW / kC - 1);
  ck_assert(fabs(kW / kC - 1) <= 0.01);
  json_decref(js);
}
END_TEST

START_TEST(electro) {
  char dir[1200];
  double W = run_model("electro", "electrode", "electroadhesion", "energy.txt", 0, dir, sizeof dir);
  json_t *js = run_case_path("tests/formulation_electro.case", "formulation_electro", model_electro_run);
  double WC = jnum(js, "energy_quarter_J");
  printf("electro: alone W = %.6e J (quarter domain), the C layer's %.6e J (%+.2e, tolerance 1%%); its force "
         "F_es = %.4g N\n", W, WC, W / WC - 1, jnum(js, "F_es_N"));
  ck_assert(fabs(W / WC - 1) <= 0.01);
  json_decref(js);
}
END_TEST

/* ---- the test fixtures and every other run block ---- */

static int has_suffix(const char *s, const char *x) {
  size_t a = strlen(s), b = strlen(x);
  return a >= b && !strcmp(s + a - b, x);
}

START_TEST(fixtures) {
  char dir[1200], gd[1400];
  scratch("fixtures", dir, sizeof dir);
  snprintf(gd, sizeof gd, "%s/tests/getdp", util_root());
  DIR *d = opendir(gd);
  ck_assert(d);
  struct dirent *e;
  int n = 0;
  double W = NAN;
  while ((e = readdir(d))) {
    if (!has_suffix(e->d_name, ".geo")) continue;
    char base[256], cmd[1400];
    snprintf(base, sizeof base, "%.*s", (int)(strlen(e->d_name) - 4), e->d_name);
    int axi = has_suffix(base, "_axi");
    snprintf(cmd, sizeof cmd, "gmsh tests/getdp/%s.geo -%d -format msh22 -o %s.msh", base, axi ? 2 : 3, base);
    run_line(dir, cmd, base, 0);
    snprintf(cmd, sizeof cmd, "getdp tests/getdp/%s.pro -msh %s.msh -solve %s", base, base,
             strstr(base, "cylinder") ? "Elasticity_axi" : "Electrostatics_V");
    run_line(dir, cmd, base, 1);
    if (!strcmp(base, "plate")) {
      char p[1400];
      snprintf(p, sizeof p, "%s/tests/getdp/energy.txt", dir);
      W = last_number(p, 0);
    }
    n++;
  }
  closedir(d);
  const double L = 1e-3, gap = 100e-6, epsr = 3, V = 1000;
  double Wx = 0.5 * EPS0 * epsr * L * L / gap * V * V;
  printf("fixtures: %d tests/getdp models alone; plate W = %.6e J, C V^2/2 = %.6e J (%+.2e, tolerance 1e-6)\n", n,
         W, Wx, W / Wx - 1);
  ck_assert_int_ge(n, 4);
  ck_assert(fabs(W / Wx - 1) <= 1e-6);
}
END_TEST

START_TEST(run_lines) {
  static const char *models[] = {"geo/hemisphere_axi.geo", "pro/hemisphere_axi.pro", "geo/substrate_axi.geo",
                                 "pro/substrate_axi.pro", "geo/pillar_cell.geo", "pro/pillar_cell.pro",
                                 "geo/electrode.geo", "pro/electroadhesion.pro"};
  const char *dirs[] = {"geo", "pro", "pro/lib", "tests/getdp"};
  char dir[1200];
  scratch("run_lines", dir, sizeof dir);
  int blocks = 0, files = 0;
  for (size_t i = 0; i < 4; i++) {
    char d[1400];
    snprintf(d, sizeof d, "%s/%s", util_root(), dirs[i]);
    DIR *dd = opendir(d);
    ck_assert(dd);
    struct dirent *e;
    while ((e = readdir(dd))) {
      if (!has_suffix(e->d_name, ".geo") && !has_suffix(e->d_name, ".pro")) continue;
      char rel[1400], path[2800];
      snprintf(rel, sizeof rel, "%s/%s", dirs[i], e->d_name);
      snprintf(path, sizeof path, "%s/%s", util_root(), rel);
      run_block b = read_block(path);
      int model = 0;
      for (size_t k = 0; k < sizeof models / sizeof *models; k++) model |= !strcmp(models[k], rel);
      ck_assert_msg(!model || b.n > 0, "%s has no run block", rel);
      files++;
      if (b.n && !model) { /* the models' blocks run in their own tests above */
        const char *one[] = {rel};
        run_files(dir, one, 1, e->d_name);
      }
      blocks += b.n > 0;
      block_free(&b);
    }
    closedir(dd);
  }
  printf("run_lines: %d files, %d with a run block (the %zu model files' ran in their tests)\n", files, blocks,
         sizeof models / sizeof *models);
  ck_assert_int_ge(blocks, 8);
}
END_TEST

START_TEST(gui_pair) {
  char dir[1200], err[4096], log[1400], p[1400];
  snprintf(dir, sizeof dir, "%s/formulations/gui_hemisphere", out_dir());
  ck_assert(util_mkdirs(dir) == 0);
  snprintf(log, sizeof log, "%s/pair.log", dir);
  proc_argv a = {0};
  ck_assert(!proc_argv_addf(&a, "%s/scripts/gui_pair.sh", util_root()) && !proc_argv_add(&a, "hemisphere_axi") &&
            !proc_argv_add(&a, dir));
  ck_assert_msg(proc_run(&a, log, err, sizeof err) == 0, "%s", err);
  proc_argv_free(&a);
  snprintf(log, sizeof log, "%s/gmsh_run.log", dir);
  proc_argv g = {0};
  ck_assert(!proc_argv_add(&g, "gmsh") && !proc_argv_addf(&g, "%s/hemisphere_axi.pro", dir) &&
            !proc_argv_add(&g, "-run") && !proc_argv_add(&g, "-setstring") &&
            !proc_argv_add(&g, "Solver.Executable0") && !proc_argv_add(&g, "getdp") &&
            /* gmsh waits Solver.Timeout (5 s) for getdp to connect; on a loaded machine getdp took 5.6 s to start */
            !proc_argv_add(&g, "-setnumber") && !proc_argv_add(&g, "Solver.Timeout") && !proc_argv_add(&g, "60"));
  ck_assert_msg(proc_run(&g, log, err, sizeof err) == 0, "%s", err);
  proc_argv_free(&g);
  snprintf(p, sizeof p, "%s/u_centre.txt", dir);
  double ug = last_number(p, 1);
  json_t *js = run_case_path("cases/hertz.case", "formulation_hertz", model_hertz_run);
  double uc = jnum(js, "u_z_apex_m");
  printf("gui_pair: gmsh -run on the ONELAB pair: u_z(apex) = %.6e m, make hertz %.6e m (%+.2e, tolerance 1e-3)\n",
         ug, uc, ug / uc - 1);
  ck_assert(fabs(ug / uc - 1) <= 1e-3);
  json_decref(js);
}
END_TEST

int main(void) {
  const named_test t[] = {{"hemisphere", hemisphere}, {"substrate", substrate}, {"pillar", pillar},
                          {"electro", electro},       {"fixtures", fixtures},   {"run_lines", run_lines},
                          {"gui_pair", gui_pair}};
  return check_main("formulations", 1800, t, sizeof t / sizeof *t);
}
