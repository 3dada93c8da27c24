/* keys.c -- the case keys of model dewetting_axi: [substrate] (Fig 2.14's
 * layer), [roughness] (thesis 3.6.1); and the cross-key checks of a
 * dewetting case.  [kinematics], [defect] and [output] are the film
 * layer's (film/keys.c), shared with the 3-D model. */
#include <stdio.h>
#include <string.h>

#include "base/case_keys.h"
#include "models/dewetting/dewet.h"
#include "film/keys.h"
#include "tools/interfero.h"
#include "solid/keys.h"

/* the substrate, its roughness */
static const case_key dewet_keys_k[] = {
    STR("substrate", "model", "rigid", "rigid|elastic", "substrate under the film: rigid flat, or an elastomer layer on a rigid support (thesis Fig 2.14)"),
    NUM("substrate", "Y_sub", DIM_PRESSURE, "0 Pa", 0, INF, D, "elastic substrate: Young's modulus of the layer (required when model = elastic)"),
    NUM("substrate", "nu_sub", DIM_NONE, "0.49", -1, 0.5, D | LO | HI, "elastic substrate: Poisson's ratio of the layer"),
    NUM("substrate", "H_sub", DIM_LENGTH, "250 um", 0, INF, G | LO, "elastic substrate: layer thickness (the experiments' flat layer: 200-300 um, thesis 2.3)"),
    NUM("substrate", "R_sub", DIM_LENGTH, "4 mm", 0, INF, G | LO, "elastic substrate: layer radius (side free)"),
    NUM("roughness", "A", DIM_LENGTH, "0 nm", 0, INF, 0, "amplitude A of the sinusoidal substrate profile (thesis 3.6.1; 0 = flat)"),
    NUM("roughness", "lambda", DIM_LENGTH, "3 um", 0, INF, LO, "wavelength lambda of the profile"),
    NUM("roughness", "r_start", DIM_LENGTH, "30 um", 0, INF, 0, "radius where the pattern starts (r0 of thesis 3.6.1)"),
    INT("roughness", "periods", "4", 1, 1000, 0, "number of wavelengths of the pattern: z = A sin(2 pi (r - r_start) / lambda)"),
    NUM("roughness", "dr", DIM_LENGTH, "0 um", 0, INF, 0, "film spacing over the pattern [r_start - cl_window, its end + cl_window] away from the contact-line and watch windows, the spacing growing from theirs over a margin (0 = dr_cl all along; fig3_12: lambda / 40, at least dr_cl)"),
};
const case_keys dewet_keys = CASE_KEYS(dewet_keys_k);


int dewet_validate(const case_t *c, char *err, size_t len) {
  if (solid_validate_mesh(c, err, len)) return -1;
  if (film_check_edge(c, err, len) || film_check_exponents(c, err, len)) return -1;
  const case_value *sm = case_get(c, "substrate", "model"), *ys = case_get(c, "substrate", "Y_sub");
  const case_value *fe = case_get(c, "film", "elastic");
  if (!strcmp(sm->str, "elastic") && !strcmp(fe->str, "halfspace")) {
    snprintf(err, len, "%s:%d: [film] elastic: halfspace is the lens alone on a rigid substrate (the substrate "
             "is elastic here)", c->path, fe->line);
    return -1;
  }
  if (!strcmp(sm->str, "elastic")) {
    if (!(ys->num > 0)) {
      snprintf(err, len, "%s:%d: [substrate] Y_sub: %s (model = elastic needs the layer's Young's modulus)",
               c->path, ys->line ? ys->line : sm->line, ys->line ? "nonphysical value: must be > 0" : "missing required key");
      return -1;
    }
    if (case_check_less(c, "film", "R_out", "substrate", "R_sub", err, len)) return -1;
    if (case_check_less(c, "mesh", "lc_fine", "substrate", "H_sub", err, len)) return -1;
  }
  const case_value *st = case_get(c, "output", "stop");
  if (!strcmp(st->str, "spots")) {
    snprintf(err, len, "%s:%d: [output] stop: spots is the 3-D models' (an axisymmetric film has no separate "
             "dry spots to count)", c->path, st->line);
    return -1;
  }
  const case_value *dw = case_get(c, "film", "dr_watch"), *dcl = case_get(c, "film", "dr_cl");
  if (dw->num > 0 && dw->num < dcl->num) {
    snprintf(err, len, "%s:%d: [film] dr_watch: the nucleation watch's spacing %g must not be finer than "
             "dr_cl = %g (0 = dr_cl) (SI)", c->path, dw->line, dw->num, dcl->num);
    return -1;
  }
  const case_value *A = case_get(c, "roughness", "A"), *ro = case_get(c, "film", "R_out");
  if (A->num > 0) {
    const case_value *rs = case_get(c, "roughness", "r_start"), *la = case_get(c, "roughness", "lambda");
    double end = rs->num + case_num(c, "roughness", "periods") * la->num;
    if (!(end < ro->num)) {
      snprintf(err, len, "%s:%d: [roughness] r_start: the pattern r_start + periods lambda = %g must end inside "
               "the film R_out = %g (SI)", c->path, rs->line ? rs->line : A->line, end, ro->num);
      return -1;
    }
    const case_value *dc = case_get(c, "film", "dr_cl"), *dp = case_get(c, "roughness", "dr");
    if (dp->num > 0 && dp->num < dc->num) {
      snprintf(err, len, "%s:%d: [roughness] dr: the pattern's spacing %g must not be finer than dr_cl = %g "
               "(0 = dr_cl) (SI)", c->path, dp->line, dp->num, dc->num);
      return -1;
    }
    double sp = dp->num > 0 ? dp->num : dc->num;
    if (!(10 * sp <= la->num)) {
      snprintf(err, len, "%s:%d: [roughness] %s: the film grid over the pattern (%s = %g) must resolve "
               "the wavelength lambda = %g with at least 10 nodes (SI)", c->path,
               dp->num > 0 ? dp->line : la->line ? la->line : A->line, dp->num > 0 ? "dr" : "lambda",
               dp->num > 0 ? "[roughness] dr" : "dr_cl", sp, la->num);
      return -1;
    }
  }
  return 0;
}

static const case_keys *const dewet_tables[] = {&solid_lens_keys,  &solid_material_keys, &solid_mesh_keys,
                                                &film_keys,        &film_couette_keys,   &film_axi_grid_keys,  &film_motion_keys,
                                                &dewet_keys,       &film_solver_keys,    &film_output_keys, &interfero_keys, NULL};
const wetad_model model_dewetting_axi = {
    {"dewetting_axi", "geometry|material|mesh|film|disjoining|kinematics|defect|substrate|roughness|solver|output|optics",
     "axisymmetric soft-EHL dewetting (thesis 2.2.7)", dewet_validate, dewet_tables},
    model_dewetting_run};
