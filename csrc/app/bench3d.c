/* bench3d.c -- `wetad bench-surface`: how the 3-D film's elastic operator
 * (solid/trisurf.h, an H-matrix) and its matrix-free Newton-Krylov solve
 * (film/mfnk.h) scale with the mesh.  Prints times, asserts nothing.
 *
 * For each spacing lc: the 45 degree sector of R_out = 400 um at lc within
 * 150 um of the apex (20 um at the arc); the operator's build time, memory,
 * compression and ranks; one product; its error against the direct sum on
 * 10 rows; and 8 BDF2 steps of a soft squeeze film (Y = 1.365 MPa,
 * nu = 0.49, the rigid gap closing at 30 um/s from 3 um) with the
 * matrix-free solve: wall per step, GMRES iterations per linear solve.
 *
 * (The coupled 3-D run is model dewetting_3d: `make bench` runs
 * cases/axi3d.case to its dewetting onset.) */
#include "app/bench3d.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "base/util.h"
#include "film/film.h"
#include "film/contour.h"
#include "film/filmts.h"
#include "solid/trisurf.h"
#include "tools/mesh.h"

static int one(double lc, const char *dir, char *err, size_t len) {
  const double Y = 1.365e6, nu = 0.49, R = 1.7e-3;
  char msh[1200];
  util_path(msh, sizeof msh, "%s/sector_%g.msh", dir, lc);
  mesh_sector ms = {.phi0 = 45, .R_out = 400e-6, .r_fine = 150e-6, .lc_fine = lc, .lc_far = 20e-6};
  size_t n, nt, *tri;
  double *xy;
  unsigned char *outer;
  if (mesh_film_sector(&ms, msh, &n, &xy, &nt, &tri, &outer, err, len)) return -1;
  int rc = -1;
  double *s = malloc(n * sizeof *s), *zd = calloc(n, sizeof *zd), *q = malloc(n * sizeof *q);
  double *u = malloc(n * sizeof *u), *row = malloc(n * sizeof *row), *x = malloc(2 * n * sizeof *x);
  film_mesh fm = {0};
  trisurf *K = NULL;
  if (!s || !zd || !q || !u || !row || !x) {
    snprintf(err, len, "out of memory (%zu nodes)", n);
    goto done;
  }
  for (size_t i = 0; i < n; i++) {
    s[i] = (xy[2 * i] * xy[2 * i] + xy[2 * i + 1] * xy[2 * i + 1]) / (2 * R);
    q[i] = 1e4 * exp(-2 * s[i] / 1e-6);
  }
  if (film_mesh_tri(&fm, n, xy, nt, tri, outer, s, zd, NULL)) {
    snprintf(err, len, "the film mesh of %s", msh);
    goto done;
  }
  hmat_stats st;
  double t0 = util_now();
  fm.op = surfop_trisurf(n, xy, nt, tri, 4, Y, nu, 0, NULL, NULL, &st, err, len);
  double t_build = util_now() - t0;
  if (!fm.op) goto done;
  t0 = util_now();
  for (int k = 0; k < 5; k++) fm.op->apply(fm.op, q, u);
  double t_apply = (util_now() - t0) / 5;
  K = trisurf_new(n, xy, nt, tri, 4, Y, nu, err, len);
  if (!K) goto done;
  double emax = 0, umax = 0;
  for (size_t i = 0; i < n; i++) umax = fmax(umax, fabs(u[i]));
  for (size_t k = 0; k < 10; k++) {
    size_t i = k * (n / 10);
    trisurf_row(K, i, row);
    double a = 0;
    for (size_t j = 0; j < n; j++) a += row[j] * q[j];
    emax = fmax(emax, fabs(a - u[i]));
  }
  film_phys ph = {.eta = 0.2646, .S = 0, .hstar = 1e-9, .n = 3, .m = 2, .gap_mode = GAP_LINEAR,
                  .h0 = 3e-6, .V = 30e-6, .P_ref = 1e4};
  film_phys_init(&ph);
  if (film_initial(&fm, &ph, 0, x)) {
    snprintf(err, len, "no initial film");
    goto done;
  }
  filmts_stats fs = {0};
  double dt = 2.5e-6 / 30e-6 / 20, t;
  filmts_opts o = {.t0 = 0, .t_end = 8 * dt, .dt0 = dt, .dt_min = 1e-12, .dt_max = dt, .rtol = 1e-4,
                   .atol_h = 1e-12, .snes_rtol = 1e-10, .snes_atol = 1e-12, .fixed_steps = 8,
                   .scheme = FILMTS_BDF2, .stats = &fs};
  t0 = util_now();
  if (filmts_run(&fm, NULL, &ph, &o, x, &t, NULL, NULL, err, len)) goto done;
  double t_steps = util_now() - t0;
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  printf("  %6zu nodes (lc %4.1f um): H-matrix build %7.2f s, %7.1f MB (%.3f of dense), rank mean %4.1f max %2zu; "
         "product %.4f s (error %.1e of max |u|); matrix-free BDF2 %.3f s/step, %.1f GMRES its/solve; peak RSS "
         "%.0f MB\n", n, lc * 1e6, t_build, st.bytes / 1e6, st.compression, st.mean_rank, st.max_rank, t_apply,
         emax / umax, t_steps / 8, filmts_gmres_per_solve(&fs),
         ru.ru_maxrss / 1024.0);
  fflush(stdout);
  rc = 0;
done:
  trisurf_free(K);
  film_mesh_free(&fm);
  free(xy), free(tri), free(outer), free(s), free(zd), free(q), free(u), free(row), free(x);
  return rc;
}

int bench_surface(const double *lc, size_t nlc, const char *dir, char *err, size_t len) {
  if (util_mkdirs(dir)) {
    snprintf(err, len, "cannot create %s", dir);
    return -1;
  }
  printf("3-D film operator and matrix-free solve (45 degree sector, R_out = 400 um):\n");
  for (size_t k = 0; k < nlc; k++)
    if (one(lc[k], dir, err, len)) return -1;
  return 0;
}

int bench3d_command(int argc, char **argv) {
  const char *cmd = argv[1];
  char err[2048];
  if (strcmp(cmd, "bench-surface")) return -1;
  double lc[16] = {8e-6, 4e-6, 2e-6};
  size_t nlc = 0;
  const char *dir = "build/bench-surface";
  for (int i = 2; i < argc; i++) {
    char *end;
    if (!strcmp(argv[i], "-o") && i + 1 < argc) {
      dir = argv[++i];
      continue;
    }
    double v = strtod(argv[i], &end);
    if (*end || !(v > 0) || nlc == 16) {
      fprintf(stderr, "wetad: bench-surface: '%s' is not a mesh spacing in um (at most 16)\n", argv[i]);
      return 2;
    }
    lc[nlc++] = v * 1e-6;
  }
  if (bench_surface(lc, nlc ? nlc : 3, dir, err, sizeof err)) {
    fprintf(stderr, "wetad: %s\n", err);
    return 1;
  }
  return 0;
}
