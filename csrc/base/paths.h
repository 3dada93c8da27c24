/* paths.h -- where a run writes: its results directory, the shared cache
 * of meshes and operators, and the mesh file of its main body. */
#ifndef WETAD_PATHS_H
#define WETAD_PATHS_H

#include "base/case.h"

typedef struct {
  char dir[4096];            /* results/<case> (or -o DIR) */
  char cache[4096];          /* results/cache (or $WETAD_CACHE) */
  char msh[4096];            /* results/<case>/mesh.msh */
} run_paths;

void run_paths_init(run_paths *p, const case_t *c, const char *outdir);

#endif
