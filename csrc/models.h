/* models.h -- what `wetad run CASE` does for each [case] model. */
#ifndef WETAD_MODELS_H
#define WETAD_MODELS_H

#include "case.h"
#include "elastic.h"

/* hertz_axi: operator of the hemisphere applied to the Hertz pressure;
 * writes DIR/hertz.h5 and DIR/summary.json. */
int model_hertz_run(const case_t *c, const elastic_paths *p, char *err, size_t len);

/* electroadhesion: the lens above interdigitated electrodes (thesis ch. 5);
 * writes DIR/electro.h5 and DIR/summary.json. */
int model_electro_run(const case_t *c, const elastic_paths *p, char *err, size_t len);

/* pillar_cell: one eighth of a pillar-array unit cell (thesis 4.3.2);
 * writes DIR/pillar.h5 and DIR/summary.json. */
int model_pillar_run(const case_t *c, const elastic_paths *p, char *err, size_t len);

#endif
