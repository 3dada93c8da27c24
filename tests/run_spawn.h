/* run_spawn.h -- shared by the tests that run the wetad command as a child
 * and stop it (test_dewet.c, test_thread.c): the run spawned, the last value
 * of a series of its run.h5 while it is being written, and the worst
 * difference between two summaries. */
#ifndef WETAD_RUN_SPAWN_H
#define WETAD_RUN_SPAWN_H

#include <check.h>
#include <fcntl.h>
#include <errno.h>
#include <hdf5.h>
#include <jansson.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/h5out.h"

extern char **environ;

/* wetad run CS -o DIR [--resume] (WETAD_BIN, else WETAD_BIN_SAN), output
 * appended to LOG */
__attribute__((unused)) static pid_t spawn_run(const char *cs, const char *dir, const char *log, int resume) {
  const char *bin = getenv("WETAD_BIN");
  if (!bin || !*bin) bin = getenv("WETAD_BIN_SAN");
  ck_assert_msg(bin && *bin, "WETAD_BIN or WETAD_BIN_SAN needed");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log, O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  char *argv[] = {(char *)bin, "run", (char *)cs, "-o", (char *)dir, resume ? "--resume" : NULL, NULL};
  pid_t pid = 0;
  int rc = posix_spawn(&pid, bin, &fa, NULL, argv, environ);
  if (rc == ETXTBSY || rc == EAGAIN) { /* a transient refusal (seen once in a full suite): once more */
    sleep(1);
    rc = posix_spawn(&pid, bin, &fa, NULL, argv, environ);
  }
  ck_assert_msg(rc == 0, "posix_spawn %s: %s", bin, strerror(rc));
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

/* the last recorded value of a series of a run.h5 being written (NAN while there is none) */
__attribute__((unused)) static double last_value(const char *h5, const char *col) {
  double t = NAN, *v = NULL;
  int rank;
  size_t dims[2];
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = access(h5, R_OK) == 0 ? H5Fopen(h5, H5F_ACC_RDONLY, H5P_DEFAULT) : -1;
  if (f >= 0 && h5in_dataset(f, col, &rank, dims, &v) == 0 && dims[0] > 0) t = v[dims[0] - 1];
  free(v);
  if (f >= 0) H5Fclose(f);
  return t;
}

/* summary b's number k, NAN when missing */
static double spawn_jget(json_t *s, const char *k) {
  json_t *v = json_object_get(s, k);
  return json_is_number(v) ? json_number_value(v) : NAN;
}

/* the worst relative difference between the numbers of summaries a and b
 * (the wall times and the memory excepted; INFINITY when b lacks one) */
__attribute__((unused)) static double summary_diff(json_t *a, json_t *b, char *worst, size_t len) {
  const char *k;
  json_t *v;
  double dmax = 0;
  snprintf(worst, len, "none");
  json_object_foreach(a, k, v) {
    if (!json_is_number(v) || strstr(k, "wall") || strstr(k, "rss")) continue;
    double x = json_number_value(v), y = spawn_jget(b, k);
    double d = x == y ? 0 : isnan(x) && isnan(y) ? 0 : fabs(y - x) / fmax(fabs(x), 1e-300);
    if (!(d <= dmax)) dmax = isnan(d) ? INFINITY : d, snprintf(worst, len, "%s: %.17g against %.17g", k, y, x);
  }
  return dmax;
}


#endif
