/* run_case.h -- shared by the tests that run a whole case through a model
 * (test_electro.c, test_pillar.c): outputs under $WETAD_TEST_OUT, meshes
 * cached in $WETAD_TEST_OUT/cache, the summary read back. */
#ifndef WETAD_RUN_CASE_H
#define WETAD_RUN_CASE_H

#include <check.h>
#include <stdio.h>
#include <stdlib.h>

#include <jansson.h>

#include "base/case.h"
#include "models/model.h"
#include "base/util.h"
#include "tools/proc.h"

static const char *out_dir(void) {
  const char *o = getenv("WETAD_TEST_OUT");
  return (o && *o) ? o : "build/test-out";
}

/* run the case file REL (relative to the root) through the model into
 * OUT/NAME; its summary.json */
static json_t *run_case_path(const char *rel, const char *name, model_run_fn run) {
  char path[1200], out[1024], err[4096], cache[1100];
  snprintf(path, sizeof path, "%s/%s", util_root(), rel);
  snprintf(out, sizeof out, "%s/%s", out_dir(), name);
  snprintf(cache, sizeof cache, "%s/cache", out_dir());
  setenv("WETAD_CACHE", cache, 1);
  case_t *c = case_load(path, err, sizeof err);
  ck_assert_msg(c, "%s", err);
  run_paths p;
  run_paths_init(&p, c, out);
  ck_assert_msg(run(c, &p, 0, err, sizeof err) == 0, "%s", err);
  case_free(c);
  snprintf(path, sizeof path, "%s/summary.json", out);
  json_error_t je;
  json_t *js = json_load_file(path, 0, &je);
  ck_assert_msg(js, "%s: %s", path, je.text);
  return js;
}

/* run tests/NAME.case through the model; its summary.json */
__attribute__((unused)) static json_t *run_case_with(const char *name, model_run_fn run) {
  char rel[1100];
  snprintf(rel, sizeof rel, "tests/%s.case", name);
  return run_case_path(rel, name, run);
}

/* a number of the summary; a missing key fails the test */
static double jnum(json_t *js, const char *key) {
  json_t *v = json_object_get(js, key);
  ck_assert_msg(v && json_is_number(v), "summary has no number '%s'", key);
  return json_number_value(v);
}

#endif
