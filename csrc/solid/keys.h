/* keys.h -- the case keys the solid layer's bodies are described by (keys.c). */
#ifndef WETAD_SOLID_KEYS_H
#define WETAD_SOLID_KEYS_H

#include <stddef.h>

#include "base/case.h"

extern const case_keys solid_lens_keys, solid_material_keys, solid_mesh_keys;
/* [mesh] lc_fine < r_fine < R_L, lc_fine < lc_far: 0, or -1 with err. */
int solid_validate_mesh(const case_t *c, char *err, size_t len);

#endif
