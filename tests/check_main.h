/* check_main.h -- the shared main() of the physics test programs: one Check
 * suite, tests run in process (they share results in WETAD_TEST_OUT), and
 * WETAD_TEST_ONLY=name runs one test. */
#ifndef WETAD_CHECK_MAIN_H
#define WETAD_CHECK_MAIN_H

#include <check.h>
#include <stdlib.h>
#include <string.h>

#include "app/registry.h"

typedef struct {
  const char *name;
  const TTest *test;
} named_test;

static int check_main(const char *suite, double timeout, const named_test *t, size_t n) {
  if (wetad_registry_init()) return EXIT_FAILURE; /* the case schema, before any case_load */
  Suite *s = suite_create(suite);
  TCase *tc = tcase_create(suite);
  tcase_set_timeout(tc, timeout);
  const char *only = getenv("WETAD_TEST_ONLY");
  for (size_t i = 0; i < n; i++)
    if (!only || !strcmp(only, t[i].name)) _tcase_add_test(tc, t[i].test, 0, 0, 0, 1);
  suite_add_tcase(s, tc);
  SRunner *sr = srunner_create(s);
  srunner_set_fork_status(sr, CK_NOFORK);
  srunner_run_all(sr, CK_NORMAL);
  int failed = srunner_ntests_failed(sr);
  srunner_free(sr);
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

#endif
