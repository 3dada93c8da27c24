/* thread.h -- model thread (see thread.c). */
#ifndef WETAD_THREAD_H
#define WETAD_THREAD_H

#include "models/model.h"

extern const wetad_model model_thread;

/* The thread's film, its spectral operator, the run, the droplets;
 * resume = continue from the last state stored in DIR/run.h5. */
int model_thread_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len);

#endif
