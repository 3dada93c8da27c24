/* electro_model.c -- model electroadhesion (thesis ch. 5): the glass lens
 * above interdigitated electrodes (geo/electrode.geo, pro/electroadhesion.pro),
 * one voltage, one material model.
 *
 *   1. mesh the quarter domain (cached in results/cache by the geometry and
 *      mesh parameters: meshing takes minutes, a sweep over V0 or a
 *      material reuses it);
 *   2. getdp solves for V (electrostatic, conduction, or field-dependent
 *      conduction by Newton iterations);
 *   3. the Maxwell-stress force on the lens (csrc/electro.c, eggshell form
 *      over the air elements touching the lens), x 4 for the whole lens;
 *   4. electrostatic model with [eoutput] energy_check: the independent
 *      route F_z = dW/d(delta) at fixed potentials, from two solves on meshes
 *      whose air layer between the pillar tops and the lens apex height is
 *      stretched by +-d_delta (everything above moves rigidly; the
 *      discretisation elsewhere is unchanged).  Moving only the lens nodes
 *      instead reproduces the eggshell force to 7 digits (it is the same
 *      discrete shape derivative), so it would not be independent.
 *
 * Out: results/<case>/electro.h5 (parameters, forces), summary.json, and the
 * getdp outputs in results/<case>/solve*.
 */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "models/electro/electro.h"
#include "base/h5out.h"
#include "base/summary.h"
#include "tools/mesh.h"
#include "models/model.h"
#include "base/util.h"
#include "tools/proc.h"

static int model_code(const char *m) { return !strcmp(m, "electrostatic") ? 0 : !strcmp(m, "conduction") ? 1 : 2; }

/* every number of an electroadhesion case, SI, read once at the model's boundary */
typedef struct {
  const char *mname;         /* [conduction] model */
  int model;                 /* 0 electrostatic, 1 conduction, 2 field-dependent (Eq. 5.5) */
  double tol, relax;         /* [conduction] Newton tolerance and relaxation */
  double eps_air;            /* [permittivity] eps_air: the medium of the Maxwell stress */
  double phi;                /* pillar filling ratio from [layers] r_p, d_p (thesis 5.4.6) */
  double V0;                 /* [electrodes] V0 [V] */
  int fields, energy_check;  /* [eoutput] */
  double d_delta;            /* [eoutput] the energy route's gap change [m] */
  double z_lo, z_hi;         /* the air layer the energy route stretches: pillar tops, lens apex [m] */
  tool_param *getdp;         /* the case's getdp parameters (malloc'd) */
  size_t n_getdp;
} electro_params;

static int electro_params_read(const case_t *c, electro_params *ep, char *err, size_t len) {
  memset(ep, 0, sizeof *ep);
  ep->mname = case_str(c, "conduction", "model");
  ep->model = model_code(ep->mname);
  ep->tol = case_num(c, "conduction", "tol"), ep->relax = case_num(c, "conduction", "relax");
  ep->eps_air = case_num(c, "permittivity", "eps_air");
  double rp = case_num(c, "layers", "r_p"), dp = case_num(c, "layers", "d_p");
  ep->phi = M_PI * sqrt(3.0) / 6 * (2 * rp / dp) * (2 * rp / dp); /* thesis 5.4.6 */
  ep->V0 = case_num(c, "electrodes", "V0");
  ep->fields = case_int(c, "eoutput", "fields");
  ep->energy_check = case_int(c, "eoutput", "energy_check");
  ep->d_delta = case_num(c, "eoutput", "d_delta");
  ep->z_lo = case_num(c, "layers", "h_e") + case_num(c, "layers", "h_p");
  ep->z_hi = ep->z_lo + case_num(c, "lens", "delta");
  ep->getdp = case_params(c, CASE_TO_GETDP, NULL, 0, &ep->n_getdp);
  if (!ep->getdp) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  return 0;
}

/* one getdp solve of the case's model on msh into dir; the force on the
 * whole lens and the field energy of the quarter */
static int solve_force(const electro_params *ep, const char *msh, const char *dir, int model, double *F,
                       double *W, size_t *nskin, double **tr, size_t *ntr, int fields, char *err, size_t len) {
  char pro[4096], tab[4400];
  util_path(pro, sizeof pro, "%s/pro/electroadhesion.pro", util_root());
  tool_param pre[] = {{"Model_Ele", model}, {"phi", ep->phi}, {"Tol_NL", ep->tol}, {"Relax_NL", ep->relax}};
  size_t np;
  tool_param *tp = tool_params_join(pre, 4, ep->getdp, ep->n_getdp, &np);
  char *pos[] = {"-pos", "Ele_Fields"}; /* the whole fields too (scripts/electro_xdmf.py) */
  if (!tp) snprintf(err, len, "out of memory");
  int rc = tp ? electro_solve(pro, msh, dir, tp, np, pos, fields ? 2 : 0, err, len) : -1;
  free(tp);
  if (rc) return -1;
  snprintf(tab, sizeof tab, "%s/E_skin.txt", dir);
  const char *body = "Lens_Sur";
  electro_force_in in = {.msh = msh, .body = &body, .n_body = 1, .e_table = tab,
                         .epsr = ep->eps_air, .axi = 0, .traction = tr,
                         .n_traction = ntr};
  double Fq[3];
  if (electro_force(&in, Fq, nskin, err, len)) return -1;
  *F = 4 * Fq[2]; /* quarter domain: symmetric in y, antisymmetric in V about x = 0 */
  return electro_energy(dir, W, err, len);
}

static int electro_run(const case_t *c, const run_paths *p, const electro_params *ep, char *err, size_t len);

int model_electro_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len) {
  if (model_no_resume(c, resume, err, len)) return -1;
  electro_params ep;
  if (electro_params_read(c, &ep, err, len)) return -1;
  int rc = electro_run(c, p, &ep, err, len);
  free(ep.getdp);
  return rc;
}

static int electro_run(const case_t *c, const run_paths *p, const electro_params *ep, char *err, size_t len) {
  double t0 = util_now();
  char msh[4300], dir[4300], path[4300];
  int hit, rc = -1;
  double *tr = NULL;
  size_t ntr = 0;
  json_t *js = NULL;
  if (model_mesh_cached(c, "electrode", 3, p->cache, "the electrode domain (gmsh, minutes)", msh, sizeof msh, &hit,
                  err, len))
    return -1;
  double t_mesh = util_now() - t0;
  const double phi = ep->phi;
  const char *mname = ep->mname;
  const int model = ep->model;
  double F, W, Fe = NAN, t_solve, t_energy = 0;
  size_t nskin;
  t0 = util_now();
  util_path(dir, sizeof dir, "%s/solve", p->dir);
  const int fields = ep->fields;
  if (solve_force(ep, msh, dir, model, &F, &W, &nskin, &tr, &ntr, fields, err, len)) goto done;
  t_solve = util_now() - t0;
  int nl_its = 0, nl_conv = 0;
  double nl_res = NAN;
  if (model == 2) {
    if (getdp_iterations(dir, &nl_conv, &nl_its, &nl_res, err, len)) goto done;
    if (!nl_conv) {
      snprintf(err, len, "%s: the Newton iterations of Eq. 5.5 did not converge to [conduction] "
               "tol = %g in %d iterations (last relative increment %.3g, see %s/getdp.log); "
               "lower [conduction] relax", c->path, ep->tol, nl_its,
               nl_res, dir);
      goto done;
    }
  }
  if (model == 0 && ep->energy_check) {
    t0 = util_now();
    double dd = ep->d_delta, Wpm[2], z_lo = ep->z_lo, z_hi = ep->z_hi;
    for (int s = 0; s < 2; s++) {
      char mm[4400], dd_dir[4400];
      double Fs;
      size_t ns;
      util_path(mm, sizeof mm, "%s/morph%c.msh", p->dir, s ? 'm' : 'p');
      util_path(dd_dir, sizeof dd_dir, "%s/solve_morph%c", p->dir, s ? 'm' : 'p');
      if (util_mkdirs(p->dir) || mesh_morph_z(msh, mm, z_lo, z_hi, s ? -dd : dd, err, len) ||
          solve_force(ep, mm, dd_dir, 0, &Fs, &Wpm[s], &ns, NULL, NULL, 0, err, len))
        goto done;
      unlink(mm);
    }
    Fe = 4 * (Wpm[0] - Wpm[1]) / (2 * dd);
    t_energy = util_now() - t0;
  }
  util_path(path, sizeof path, "%s/electro.h5", p->dir);
  h5out h;
  if (h5out_open(&h, path)) {
    snprintf(err, len, "cannot create %s", path);
    goto done;
  }
  int w = h5out_provenance(h.file, c);
  w |= h5out_attr_double(h.file, "F_es_N", F);
  w |= h5out_attr_double(h.file, "F_energy_N", Fe);
  w |= h5out_attr_double(h.file, "energy_quarter_J", W);
  w |= h5out_attr_double(h.file, "phi", phi);
  w |= h5out_attr_string(h.file, "model", mname);
  w |= h5out_attr_string(h.file, "mesh", msh);
  if (ntr) {
    /* the Maxwell traction on the lens facets of the quarter (Fig 5.5) */
    size_t dims[2] = {ntr, 7};
    w |= h5out_dataset(h.file, "lens_traction", 2, dims, tr);
    w |= h5out_attr_string(h.file, "lens_traction_columns",
                           "x y z [m], area [m^2], t_x t_y t_z [Pa] (t = T n, n out of the lens)");
  }
  if (w || h5out_commit(&h)) {
    h5out_abort(&h);
    snprintf(err, len, "cannot write %s", path);
    goto done;
  }
  js = json_pack("{s:s, s:s, s:f, s:f, s:f, s:i, s:f, s:b, s:f, s:f, s:f}", "case",
                         c->name, "model", mname, "V0_V", ep->V0,
                         "F_es_N", F, "phi", phi, "skin_elements", (int)nskin, "energy_quarter_J",
                         W, "mesh_cache_hit", hit, "wall_mesh_s", t_mesh, "wall_solve_s", t_solve,
                         "wall_energy_route_s", t_energy);
  if (js && !isnan(Fe)) {
    json_object_set_new(js, "F_energy_N", json_real(Fe));
    json_object_set_new(js, "routes_rel_diff", json_real(F / Fe - 1));
  }
  if (js && model == 2) {
    json_object_set_new(js, "newton_iterations", json_integer(nl_its));
    json_object_set_new(js, "newton_last_increment", json_real(nl_res));
  }
  if (js) json_object_set_new(js, "mesh_file", json_string(msh));
  if (js && ntr) { /* the map's own sum: the plain surface integral (biased for P1) */
    double Fm = 0;
    for (size_t i = 0; i < ntr; i++) Fm += tr[7 * i + 3] * tr[7 * i + 6];
    json_object_set_new(js, "F_traction_map_N", json_real(4 * Fm));
    json_object_set_new(js, "traction_facets", json_integer((json_int_t)ntr));
  }
  if (js && fields) json_object_set_new(js, "fields_dir", json_string(dir));
  int wr = summary_write(js, p->dir); /* frees js */
  js = NULL;
  if (wr) {
    snprintf(err, len, "cannot write %s/summary.json", p->dir);
    goto done;
  }
  printf("electroadhesion (%s, V0 = %g V): F_es = %.6g N on the whole lens (Maxwell stress, %zu skin "
         "elements)", mname, ep->V0, F, nskin);
  if (!isnan(Fe)) printf("; energy route %.6g N (%+.2f%%)", Fe, 100 * (F / Fe - 1));
  printf("\nresults: %s/electro.h5, %s/summary.json\n", p->dir, p->dir);
  rc = 0;
done:
  free(tr);
  json_decref(js);
  return rc;
}
