/* dewet3d.h -- model dewetting_3d (see dewet3d.c). */
#ifndef WETAD_DEWET3D_H
#define WETAD_DEWET3D_H

#include "models/model.h"

extern const case_keys dewet3d_mesh_keys;
extern const wetad_model model_dewetting_3d;

/* Mesh, operators, the coupled 3-D film run, extraction; resume = continue
 * from the last state stored in DIR/run.h5. */
int model_dewetting_3d_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len);

#endif
