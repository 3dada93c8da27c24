/* keys.h -- the case keys the solid layer's bodies are described by (keys.c). */
#ifndef WETAD_SOLID_KEYS_H
#define WETAD_SOLID_KEYS_H

#include <stddef.h>

#include "base/case.h"
#include "solid/elastic.h"

extern const case_keys solid_lens_keys, solid_material_keys, solid_mesh_keys;
/* [mesh] lc_fine < r_fine < R_L, lc_fine < lc_far: 0, or -1 with err. */
int solid_validate_mesh(const case_t *c, char *err, size_t len);

/* The values of body b from the case (its material keys, [mesh] FE_Order,
 * the case's gmsh and getdp parameters), read once at a model's boundary.
 * 0, or -1 (out of memory) with err. */
int solid_setup_read(const case_t *c, const elastic_body *b, elastic_setup *s, char *err, size_t len);

#endif
