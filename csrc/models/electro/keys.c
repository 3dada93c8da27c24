/* keys.c -- the case keys of model electroadhesion (thesis ch. 5, Table 5.1
 * defaults) and its checks. */
#include <stdio.h>
#include <string.h>

#include "base/case_keys.h"
#include "models/electro/electro.h"

/* electroadhesion */
static const case_key electro_keys_k[] = {
    NUM("domain", "x_m", DIM_LENGTH, "20 mm", 0, INF, G | LO, "quarter domain width (thesis 5.4.6)"),
    NUM("domain", "y_m", DIM_LENGTH, "20 mm", 0, INF, G | LO, "quarter domain length"),
    NUM("domain", "z_m", DIM_LENGTH, "40 mm", 0, INF, G | LO, "domain height (ceramic bottom to top)"),
    NUM("layers", "h_c", DIM_LENGTH, "3 mm", 0, INF, G | LO, "ceramic substrate thickness h_c"),
    NUM("layers", "h_e", DIM_LENGTH, "55 um", 0, INF, G | LO, "elastomer thickness h_e"),
    NUM("layers", "h_p", DIM_LENGTH, "7 um", 0, INF, G | LO, "pillar height h_p (effective-medium layer)"),
    NUM("layers", "r_p", DIM_LENGTH, "3.5 um", 0, INF, LO, "pillar radius r_p (filling ratio phi)"),
    NUM("layers", "d_p", DIM_LENGTH, "14 um", 0, INF, LO, "pillar spacing d_p (hexagonal: phi = pi sqrt(3)/6 (2 r_p/d_p)^2)"),
    NUM("lens", "R_L", DIM_LENGTH, "15.5 mm", 0, INF, G | LO, "lens radius of curvature R_L"),
    NUM("lens", "a_L", DIM_LENGTH, "8 mm", 0, INF, G | LO, "lens radius a_L (diameter 2 a_L)"),
    NUM("lens", "h_L", DIM_LENGTH, "4 mm", 0, INF, G | LO, "lens thickness h_L"),
    NUM("lens", "delta", DIM_LENGTH, "1 um", 0, INF, G | LO, "gap delta between the lens apex and the pillar tops"),
    INT("electrodes", "n_el", "16", 2, 1000, G, "number of stripe electrodes n (even; n/2 in the quarter)"),
    NUM("electrodes", "a_el", DIM_LENGTH, "110 um", 0, INF, G | LO, "electrode half-width a"),
    NUM("electrodes", "b_el", DIM_LENGTH, "190 um", 0, INF, G | LO, "electrode half-period b"),
    NUM("electrodes", "V0", DIM_VOLTAGE, "2 kV", 0, INF, D, "applied voltage V0: stripes at +V0/2 and -V0/2 (neighbours differ by V0)"),
    NUM("permittivity", "eps_c", DIM_NONE, "10", 0, INF, D | LO, "ceramic relative permittivity"),
    NUM("permittivity", "eps_e", DIM_NONE, "2.5", 0, INF, D | LO, "elastomer relative permittivity"),
    NUM("permittivity", "eps_L", DIM_NONE, "5", 0, INF, D | LO, "lens relative permittivity"),
    NUM("permittivity", "eps_air", DIM_NONE, "1", 0, INF, D | LO, "air relative permittivity"),
    STR("conduction", "model", "electrostatic", "electrostatic|conduction|field", "Eq. 5.1 insulators; Eq. 5.3 constant conductivities (+ Eq. 5.4 surface); Eq. 5.5 field-dependent air"),
    NUM("conduction", "sig_c", DIM_CONDUCTIVITY, "100 fS/m", 0, INF, D | LO, "ceramic conductivity"),
    NUM("conduction", "sig_e", DIM_CONDUCTIVITY, "25 fS/m", 0, INF, D | LO, "elastomer conductivity"),
    NUM("conduction", "sig_L", DIM_CONDUCTIVITY, "1 pS/m", 0, INF, D | LO, "lens bulk conductivity"),
    NUM("conduction", "sig_air", DIM_CONDUCTIVITY, "4 fS/m", 0, INF, D | LO, "air conductivity at zero field sigma_0"),
    NUM("conduction", "sig_s", DIM_CONDUCTANCE, "0 S", 0, INF, D, "lens surface conductivity sigma_s (Eq. 5.4; 0 = off)"),
    NUM("conduction", "E_c", DIM_EFIELD, "3 MV/m", 0, INF, D, "Eq. 5.5 threshold field E_c"),
    NUM("conduction", "s_L", DIM_INV_EFIELD, "1 um/V", 0, INF, D, "Eq. 5.5 slope s_L"),
    NUM("conduction", "E_0", DIM_EFIELD, "0.1 MV/m", 0, INF, D | LO, "Eq. 5.5 transition width E_0"),
    NUM("conduction", "tol", DIM_NONE, "1e-5", 0, 1, LO, "field model: Newton tolerance on the relative increment"),
    NUM("conduction", "relax", DIM_NONE, "1", 0, 1, LO, "field model: Newton relaxation (1 = full steps)"),
    NUM("emesh", "lc_edge", DIM_LENGTH, "3 um", 0, INF, G | LO, "element size at the electrode edges"),
    NUM("emesh", "lc_gap", DIM_LENGTH, "4 um", 0, INF, G | LO, "element size on the lens at its apex"),
    NUM("emesh", "lc_far", DIM_LENGTH, "2.5 mm", 0, INF, G | LO, "largest element size"),
    NUM("emesh", "grow", DIM_NONE, "0.3", 0, 10, G | LO, "element size growth per unit distance"),
    INT("emesh", "FE_Order", "1", 1, 2, D, "finite element order of the potential (1 or 2)"),
    INT("emesh", "n_sample", "400", 10, 100000, G, "sampling points per electrode edge of gmsh's distance field (its cost)"),
    INT("eoutput", "energy_check", "1", 0, 1, 0, "electrostatic model: also the force dW/d(delta) from two solves on morphed meshes"),
    NUM("eoutput", "d_delta", DIM_LENGTH, "0.2 um", 0, INF, LO, "gap change of the energy route"),
    INT("eoutput", "fields", "0", 0, 1, 0, "write the whole fields (potential, field, eps_r, sigma) for ParaView (scripts/electro_xdmf.py)"),
};
const case_keys electro_keys = CASE_KEYS(electro_keys_k);

int electro_validate(const case_t *c, char *err, size_t len) {
  const case_value *n = case_get(c, "electrodes", "n_el");
  if ((long)n->num % 2) {
    snprintf(err, len, "%s:%d: [electrodes] n_el: nonphysical value: the quarter domain holds n/2 "
             "stripes, n must be even (got %g)", c->path, n->line, n->num);
    return -1;
  }
  if (case_check_less(c, "electrodes", "a_el", "electrodes", "b_el", err, len)) return -1;
  if (case_check_less(c, "lens", "a_L", "lens", "R_L", err, len)) return -1;
  if (case_check_less(c, "layers", "r_p", "layers", "d_p", err, len)) return -1;
  return 0;
}

static const case_keys *const electro_tables[] = {&electro_keys, NULL};
const wetad_model model_electroadhesion = {
    {"electroadhesion", "domain|layers|lens|electrodes|permittivity|conduction|emesh|eoutput",
     "lens above interdigitated electrodes, Maxwell-stress force (thesis ch. 5)", electro_validate, electro_tables},
    model_electro_run};
