/* keys.c -- the case keys of model pillar_cell (thesis 4.3.2) and its checks. */
#include <stdio.h>
#include <string.h>

#include "base/case_keys.h"
#include "models/pillar/pillar.h"
#include "solid/keys.h"

/* the pillar unit cell */
static const case_key pillar_keys_k[] = {
    NUM("cell", "d_p", DIM_LENGTH, "17 um", 0, INF, G | LO, "pillar array period d_p (square array)"),
    NUM("cell", "r_p", DIM_LENGTH, "3.5 um", 0, INF, G | LO, "pillar radius r_p"),
    NUM("cell", "h_p", DIM_LENGTH, "1 um", 0, INF, D | LO, "pillar height h_p (the base plane lies h_p above the pillar tops)"),
    NUM("cell", "H", DIM_LENGTH, NULL, 0, INF, G | LO, "elastomer layer thickness H (H >> d_p; rigid support below)"),
    STR("load", "model", "free", "free|contact", "1: traction-free surface between the pillars; 2: frictionless penalty contact with the base plane (Eq. 4.5)"),
    NUM("load", "p_av", DIM_PRESSURE, "20 kPa", 0, INF, LO, "free model (linear): the average pressure p_av = F_p / d_p^2 the results are scaled to"),
    NUM("load", "delta", DIM_LENGTH, "1 um", 0, INF, LO, "contact model: final punch indentation delta"),
    NUM("load", "delta_over_delta1", DIM_NONE, "0", 0, INF, 0, "contact model: if > 0, the final indentation in units of delta1, the indentation of first contact at beta (from a free solve first); overrides delta"),
    INT("load", "steps", "20", 1, 100000, 0, "contact model: load steps from 0 to delta"),
    NUM("contact", "C_f", DIM_PENALTY, "1e17 Pa/m^1.5", 0, INF, D | LO, "contact stiffness C_f of Eq. 4.5"),
    NUM("contact", "tol", DIM_NONE, "1e-9", 0, 1, LO, "Newton tolerance on |dx| / |x| per load step"),
    INT("contact", "max_newton", "30", 1, 1000, 0, "Newton iterations per load step before it is retried with half the increment"),
    INT("contact", "max_cut", "10", 0, 50, 0, "halvings of a load step before the run stops"),
    NUM("pmesh", "lc_edge", DIM_LENGTH, "0.1 um", 0, INF, G | LO, "element size at the pillar-top edge r = r_p"),
    NUM("pmesh", "lc_surf", DIM_LENGTH, "0.5 um", 0, INF, G | LO, "largest element size on the surface z = 0"),
    NUM("pmesh", "lc_far", DIM_LENGTH, "20 um", 0, INF, G | LO, "largest element size"),
    NUM("pmesh", "grow", DIM_NONE, "0.3", 0, 10, G | LO, "element size growth per unit distance"),
    INT("pmesh", "n_sample", "200", 10, 100000, G, "sampling points of the edge for gmsh's distance field"),
    INT("pmesh", "FE_Order", "2", 1, 2, D, "finite element order of the displacement (1 or 2; 2 for nu near 0.5)"),
    INT("poutput", "fields", "0", 0, 1, 0, "write the displacement and contact pressure of every step for ParaView"),
};
const case_keys pillar_keys = CASE_KEYS(pillar_keys_k);

int pillar_validate(const case_t *c, char *err, size_t len) {
  const case_value *r = case_get(c, "cell", "r_p"), *d = case_get(c, "cell", "d_p");
  if (!(2 * r->num < d->num)) {
    const case_value *at = r->line ? r : d;
    snprintf(err, len, "%s:%d: [cell] %s: nonphysical value: neighbouring pillars overlap (2 r_p = %g "
             "must be smaller than d_p = %g)", c->path, at->line, at->key->key, 2 * r->num, d->num);
    return -1;
  }
  if (case_check_less(c, "pmesh", "lc_edge", "cell", "r_p", err, len)) return -1;
  return 0;
}

static const case_keys *const pillar_tables[] = {&solid_material_keys, &pillar_keys, NULL};
const wetad_model model_pillar_cell = {
    {"pillar_cell", "material|cell|load|contact|pmesh|poutput",
     "one eighth of a pillar-array unit cell pressed into a soft layer (thesis 4.3.2)", pillar_validate, pillar_tables},
    model_pillar_run};
