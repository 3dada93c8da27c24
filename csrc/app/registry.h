/* registry.h -- the models the `wetad` command knows (registry.c). */
#ifndef WETAD_REGISTRY_H
#define WETAD_REGISTRY_H

#include <stddef.h>

#include "models/model.h"

extern const wetad_model *const wetad_models[];
extern const size_t wetad_models_len;

/* Build the case schema from the registry (case_schema_init); call once
 * before case_load.  0 or -1. */
int wetad_registry_init(void);

#endif
