/* util.h -- the small utilities every layer needs: paths, whole files
 * written atomically, hashes, the source root, tool and git versions,
 * wall-clock time, and spawning a program to capture its first line. */
#ifndef WETAD_UTIL_H
#define WETAD_UTIL_H

#include <spawn.h>
#include <stddef.h>

/* posix_spawnp argv with the file actions fa and wait; the exit status,
 * or -1 if it could not start or died from a signal (message in err). */
int util_spawn_wait(char *const argv[], posix_spawn_file_actions_t *fa, char *err, size_t errlen);
/* Run and capture the first line of stdout (for --version queries). */
int util_capture(const char *const argv[], char *out, size_t len);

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
/* Chain into *h the bytes of the gmsh/getdp source `path` and, depth
 * first, of every file it names in an `Include "file"` line (relative to
 * its own folder, as gmsh and getdp resolve them), so that a cache keyed by
 * a .geo or .pro changes when a file it includes does.  0, or -1 with err. */
int util_hash_source(unsigned long long *h, const char *path, char *err, size_t len);
/* Path of the toolkit's source tree (for pro/, geo/, git revision). */
const char *util_root(void);
/* Versions: gmsh, getdp, toolkit git revision ("unknown" on failure). */
const char *util_gmsh_version(void);
const char *util_getdp_version(void);
const char *util_git_revision(void);
/* the revision the running binary was built from (git describe at its
 * link, -dirty if the tree had changes then: the code that ran), set by
 * the wetad command; "unknown" in a program that did not set it (the
 * tests' in-process runs).  util_git_revision is the tree's at run time. */
const char *util_build_revision(void);
void util_set_build_revision(const char *rev);
/* Seconds since an arbitrary origin (monotonic). */
double util_now(void);

/* the threads a process may use for its dense kernels (OpenBLAS, the ring
 * kernel): $WETAD_THREADS if set and > 0, else 1 (the dense systems of a few
 * hundred unknowns; make's case rule sets it to the cores when make runs
 * without -j) */
int util_threads(void);
/* the threads OpenBLAS may use: $WETAD_BLAS_THREADS if set and > 0, else
 * dflt (the axisymmetric film's dense LU: util_threads(); the 3-D film's
 * sparse LU: 1, film/mfnk.c) */
int util_blas_threads(int dflt);
/* fn on each of the nj jobs (job k at (char *)jobs + k * size), job 0 on
 * this thread and the others on threads of their own (plain threads that
 * end with the call; a job whose thread does not start runs here after the
 * joins) */
void util_parallel(size_t nj, void *(*fn)(void *), void *jobs, size_t size);
/* SIGTERM and SIGINT ask a long run to stop at its next accepted step
 * (a checkpoint, then --resume; a second signal ends the process at once):
 * util_stop_on_signals() installs the handlers, util_stop_requested() is
 * the signal's number once one arrived, else 0. */
void util_stop_on_signals(void);
int util_stop_requested(void);

#endif
