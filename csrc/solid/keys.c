/* keys.c -- the case keys of the elastic hemisphere ([geometry], [material],
 * [mesh]: geo/hemisphere_axi.geo, pro/hemisphere_axi.pro), read by every
 * model that puts the lens (or its material) on a film or a load. */
#include <stdio.h>
#include <string.h>

#include "base/case_keys.h"
#include "solid/keys.h"

/* the lens: geometry */
static const case_key solid_lens_keys_k[] = {
    NUM("geometry", "R_L", DIM_LENGTH, NULL, 0, INF, G | D | LO, "lens (hemisphere) radius R_L"),
};
const case_keys solid_lens_keys = CASE_KEYS(solid_lens_keys_k);

/* the lens material (also the pillar cell's layer) */
static const case_key solid_material_keys_k[] = {
    NUM("material", "Y", DIM_PRESSURE, NULL, 0, INF, D | LO, "Young's modulus Y of the hemisphere"),
    NUM("material", "nu", DIM_NONE, NULL, -1, 0.5, D | LO | HI, "Poisson's ratio nu of the hemisphere"),
};
const case_keys solid_material_keys = CASE_KEYS(solid_material_keys_k);

/* its axisymmetric mesh and element order */
static const case_key solid_mesh_keys_k[] = {
    NUM("mesh", "r_fine", DIM_LENGTH, "400 um", 0, INF, G | LO, "radius of the finely meshed contact region"),
    NUM("mesh", "lc_fine", DIM_LENGTH, "1 um", 0, INF, G | LO, "element size on the arc for r < r_fine"),
    NUM("mesh", "growth", DIM_NONE, "0.15", 0, 10, G | LO, "element size growth per unit distance"),
    NUM("mesh", "lc_far", DIM_LENGTH, "150 um", 0, INF, G | LO, "largest element size"),
    INT("mesh", "FE_Order", "2", 1, 2, D, "finite element order of the elasticity (1 or 2)"),
};
const case_keys solid_mesh_keys = CASE_KEYS(solid_mesh_keys_k);

int solid_validate_mesh(const case_t *c, char *err, size_t len) {
  if (case_check_less(c, "mesh", "lc_fine", "mesh", "r_fine", err, len)) return -1;
  if (case_check_less(c, "mesh", "lc_fine", "mesh", "lc_far", err, len)) return -1;
  if (case_check_less(c, "mesh", "r_fine", "geometry", "R_L", err, len)) return -1;
  return 0;
}

int solid_setup_read(const case_t *c, const elastic_body *b, elastic_setup *s, char *err, size_t len) {
  memset(s, 0, sizeof *s);
  s->body = b;
  s->Y = case_num(c, b->sec, b->kY);
  s->nu = case_num(c, b->sec, b->knu);
  s->fe_order = case_int(c, "mesh", "FE_Order");
  s->gmsh = case_params(c, CASE_TO_GMSH, NULL, 0, &s->n_gmsh);
  s->getdp = case_params(c, CASE_TO_GETDP, NULL, 0, &s->n_getdp);
  if (!s->gmsh || !s->getdp) {
    elastic_setup_free(s);
    snprintf(err, len, "out of memory");
    return -1;
  }
  return 0;
}
