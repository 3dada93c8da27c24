/* hertz.h -- model hertz_axi: the hemisphere's surface operator under the
 * Hertz pressure (hertz.c; keys and checks in keys.c). */
#ifndef WETAD_HERTZ_H
#define WETAD_HERTZ_H

#include "models/model.h"

extern const case_keys hertz_keys;
int hertz_validate(const case_t *c, char *err, size_t len);
int model_hertz_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len);
extern const wetad_model model_hertz_axi;

#endif
