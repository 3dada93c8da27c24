/* paths.c -- see paths.h. */
#include "base/paths.h"

#include <stdio.h>
#include <stdlib.h>

#include "base/util.h"

void run_paths_init(run_paths *p, const case_t *c, const char *outdir) {
  if (outdir)
    snprintf(p->dir, sizeof p->dir, "%s", outdir);
  else
    snprintf(p->dir, sizeof p->dir, "results/%s", c->name);
  const char *cache = getenv("WETAD_CACHE");
  snprintf(p->cache, sizeof p->cache, "%s", (cache && *cache) ? cache : "results/cache");
  util_path(p->msh, sizeof p->msh, "%s/mesh.msh", p->dir);
}
