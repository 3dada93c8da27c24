/* proc.h -- running gmsh and getdp (argv vectors, never a shell) and
 * checking their logs (both tools can print "Error" and still exit 0). */
#ifndef WETAD_PROC_H
#define WETAD_PROC_H

#include <stddef.h>

#include "base/case.h"

/* Growable argv (NULL-terminated). */
typedef struct {
  char **v;
  int n;
} proc_argv;

int proc_argv_add(proc_argv *a, const char *s);
int proc_argv_addf(proc_argv *a, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void proc_argv_free(proc_argv *a);
/* append "-setnumber NAME VALUE" (%.17g) for each of p[0..np-1]: the one
 * place where parameters become gmsh/getdp arguments; 0 or -1 */
int proc_argv_params(proc_argv *a, const tool_param *p, size_t np);

/* Run argv[0] (PATH lookup) with stdout+stderr to logpath (truncated) and
 * stdin from /dev/null.  Returns the exit status, or -1 if it could not start
 * or died from a signal (message in err).  Afterwards the log is scanned:
 * a line starting "Error" or a warning that a file could not be opened makes
 * the call fail even when the tool exited 0 (it then returns 1). */
int proc_run(const proc_argv *a, const char *logpath, char *err, size_t errlen);

#endif
