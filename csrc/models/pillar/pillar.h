/* pillar.h -- model pillar_cell: one eighth of a pillar-array unit cell
 * pressed into a soft layer (thesis 4.3.2; pillar.c, keys in keys.c). */
#ifndef WETAD_PILLAR_H
#define WETAD_PILLAR_H

#include "models/model.h"

extern const case_keys pillar_keys;
int pillar_validate(const case_t *c, char *err, size_t len);
/* writes DIR/pillar.h5 and DIR/summary.json */
int model_pillar_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len);
extern const wetad_model model_pillar_cell;

#endif
