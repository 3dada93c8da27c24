/* dewet.h -- model dewetting_axi (see dewet.c). */
#ifndef WETAD_DEWET_H
#define WETAD_DEWET_H

#include <stddef.h>

#include "case.h"
#include "elastic.h"

/* Mesh, operator, coupled film run, extraction; resume = continue from the
 * last step stored in DIR/run.h5. */
int model_dewetting_run(const case_t *c, const elastic_paths *p, int resume, char *err, size_t len);

#endif
