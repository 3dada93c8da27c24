/* summary.c -- see summary.h. */
#include "base/summary.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/util.h"

json_t *summary_new(const case_t *c, const char *status) {
  json_t *j = json_object();
  json_object_set_new(j, "case", json_string(c->name));
  if (status) json_object_set_new(j, "status", json_string(status));
  return j;
}

void summary_num(json_t *j, const char *key, double v) {
  json_object_set_new(j, key, isfinite(v) ? json_real(v) : json_null());
}

int summary_write(json_t *j, const char *dir) {
  if (!j) return -1;
  json_object_set_new(j, "git_revision", json_string(util_git_revision()));
  json_object_set_new(j, "build_revision", json_string(util_build_revision())); /* the code that ran (util.h) */
  char *txt = json_dumps(j, JSON_INDENT(2) | JSON_REAL_PRECISION(10));
  json_decref(j);
  char path[4200];
  int rc = (!txt || util_path(path, sizeof path, "%s/summary.json", dir) ||
            util_write_file(path, txt, strlen(txt))) ? -1 : 0;
  free(txt);
  return rc;
}
