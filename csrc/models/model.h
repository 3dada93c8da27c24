/* model.h -- what a model is to the `wetad` command: its case schema
 * (name, sections, key tables, cross-key checks; base/case.h) and its run.
 *
 * A model lives in its own folder csrc/models/<model>/: it reads its case
 * once, at its own boundary, into typed structs with SI values, and hands
 * the lower layers (solid/, film/, tools/) values, never the case.  It
 * defines one `const wetad_model model_<name>` and app/registry.c lists
 * it: that line is all the registration there is.
 *
 * May include: base/, analytic/, tools/, solid/, film/ and its own folder;
 * never another model's folder or app/. */
#ifndef WETAD_MODEL_H
#define WETAD_MODEL_H

#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#include "base/case.h"
#include "base/paths.h"
#include "tools/mesh.h"

/* Run the case: mesh, operators, solve, extraction; results in p->dir.
 * resume = continue from the last checkpoint in p->dir (models without
 * one refuse it).  0, or -1 with the reason in err, or MODEL_INTERRUPTED
 * when a stop signal ended the run after a checkpoint (resumable; the
 * command's exit status is then WETAD_EXIT_INTERRUPTED). */
#define MODEL_INTERRUPTED 2
#define WETAD_EXIT_INTERRUPTED 75 /* EX_TEMPFAIL: try again (--resume) */
typedef int (*model_run_fn)(const case_t *c, const run_paths *p, int resume, char *err, size_t len);

typedef struct wetad_model {
  case_model schema;  /* first: the case's c->model points here */
  model_run_fn run;
} wetad_model;

/* The model of a loaded case (c->model is the schema of a wetad_model). */
static inline const wetad_model *model_of(const case_t *c) { return (const wetad_model *)c->model; }

/* the mesh of geo/NAME.geo with the case's gmsh keys, from the mesh cache
 * (tools/mesh.h: mesh_cached) */
static inline int model_mesh_cached(const case_t *c, const char *name, int dim, const char *cache, const char *what,
                                    char *msh, size_t mlen, int *hit, char *err, size_t len) {
  size_t np;
  tool_param *tp = case_params(c, CASE_TO_GMSH, NULL, 0, &np);
  int rc = tp ? mesh_cached(tp, np, name, dim, cache, what, msh, mlen, hit, err, len) : -1;
  if (!tp) snprintf(err, len, "out of memory");
  free(tp);
  return rc;
}

/* for models without --resume: 0, or -1 with the reason */
static inline int model_no_resume(const case_t *c, int resume, char *err, size_t len) {
  if (!resume) return 0;
  snprintf(err, len, "%s: model %s has no --resume (its runs are short)", c->path, c->model->name);
  return -1;
}

#endif
