/* keys.c -- the case keys of model hertz_axi ([hertz]) and its checks. */
#include <stdio.h>
#include <string.h>

#include "base/case_keys.h"
#include "models/hertz/hertz.h"
#include "solid/keys.h"

/* the Hertz load */
static const case_key hertz_keys_k[] = {
    NUM("hertz", "a", DIM_LENGTH, NULL, 0, INF, LO, "Hertz contact radius a"),
};
const case_keys hertz_keys = CASE_KEYS(hertz_keys_k);

int hertz_validate(const case_t *c, char *err, size_t len) {
  if (solid_validate_mesh(c, err, len)) return -1;
  if (case_check_less(c, "hertz", "a", "mesh", "r_fine", err, len)) return -1;
  return 0;
}

static const case_keys *const hertz_tables[] = {&solid_lens_keys, &solid_material_keys, &solid_mesh_keys,
                                                &hertz_keys, NULL};
const wetad_model model_hertz_axi = {
    {"hertz_axi", "geometry|material|mesh|hertz", "elastic surface operator of the hemisphere, checked against Hertz",
     hertz_validate, hertz_tables},
    model_hertz_run};
