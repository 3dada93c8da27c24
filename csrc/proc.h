/* proc.h -- running gmsh and getdp (argv vectors, never a shell), checking
 * their logs (both tools can print "Error" and still exit 0), and the small
 * file utilities every command needs. */
#ifndef WETAD_PROC_H
#define WETAD_PROC_H

#include <stddef.h>

/* Growable argv (NULL-terminated). */
typedef struct {
  char **v;
  int n;
} proc_argv;

int proc_argv_add(proc_argv *a, const char *s);
int proc_argv_addf(proc_argv *a, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void proc_argv_free(proc_argv *a);

/* Run argv[0] (PATH lookup) with stdout+stderr to logpath (truncated) and
 * stdin from /dev/null.  Returns the exit status, or -1 if it could not start
 * or died from a signal (message in err).  Afterwards the log is scanned:
 * a line starting "Error" or a warning that a file could not be opened makes
 * the call fail even when the tool exited 0 (it then returns 1). */
int proc_run(const proc_argv *a, const char *logpath, char *err, size_t errlen);

/* Run and capture the first line of stdout (for --version queries). */
int proc_capture(const char *const argv[], char *out, size_t len);

/* snprintf into a path buffer; -1 if it did not fit. */
int util_path(char *out, size_t len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* mkdir -p. 0 or -1. */
int util_mkdirs(const char *path);
/* Write a whole file atomically: path.tmp.PID then rename. */
int util_write_file(const char *path, const char *data, size_t len);
/* Read a whole file (malloc'd, NUL-terminated); NULL on error. */
char *util_read_file(const char *path, size_t *len);
/* 64-bit FNV-1a hash over bytes, chained from h (start with 0). */
unsigned long long util_hash(unsigned long long h, const void *data, size_t len);
/* Path of the toolkit's source tree (for pro/, geo/, git revision). */
const char *util_root(void);
/* Versions: gmsh, getdp, toolkit git revision ("unknown" on failure). */
const char *util_gmsh_version(void);
const char *util_getdp_version(void);
const char *util_git_revision(void);
/* Seconds since an arbitrary origin (monotonic). */
double util_now(void);

#endif
