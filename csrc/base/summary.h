/* summary.h -- summary.json of a run: the extracted numbers of a case, one
 * JSON object, written atomically to DIR/summary.json with the case name,
 * its status and the toolkit's git revision (jansson; the one summary
 * writer of every model). */
#ifndef WETAD_SUMMARY_H
#define WETAD_SUMMARY_H

#include <jansson.h>

#include "base/case.h"

/* {"case": name, "status": status} (status NULL: no status key) */
json_t *summary_new(const case_t *c, const char *status);
/* key = v, or null when v is not finite */
void summary_num(json_t *j, const char *key, double v);
/* adds "git_revision", writes DIR/summary.json (2-space indent, 10 digits)
 * and frees j.  0 or -1. */
int summary_write(json_t *j, const char *dir);

#endif
