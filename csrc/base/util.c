/* util.c -- see util.h. */
#define _GNU_SOURCE
#include "base/util.h"

#include <errno.h>
#include <pthread.h>
#include <fcntl.h>
#include <spawn.h>
#include <stdarg.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

int util_spawn_wait(char *const argv[], posix_spawn_file_actions_t *fa, char *err, size_t errlen) {
  pid_t pid;
  /* The child gets stdin/stdout/stderr only: an inherited descriptor (an
   * open HDF5 file, say) would share its lock with getdp's MPI helpers,
   * which can outlive the child. */
  posix_spawn_file_actions_addclosefrom_np(fa, 3);
  int rc = posix_spawnp(&pid, argv[0], fa, NULL, argv, environ);
  if (rc) {
    snprintf(err, errlen, "cannot start %s: %s (is it installed? try `make deps`)", argv[0],
             strerror(rc));
    return -1;
  }
  int st;
  while (waitpid(pid, &st, 0) < 0)
    if (errno != EINTR) {
      snprintf(err, errlen, "waitpid %s: %s", argv[0], strerror(errno));
      return -1;
    }
  if (WIFSIGNALED(st)) {
    snprintf(err, errlen, "%s died from signal %d", argv[0], WTERMSIG(st));
    return -1;
  }
  return WEXITSTATUS(st);
}

int util_capture(const char *const argv[], char *out, size_t len) {
  char tmpl[] = "/tmp/wetad-capture-XXXXXX";
  int fd = mkstemp(tmpl);
  if (fd < 0) return -1;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, fd, 1);
  posix_spawn_file_actions_adddup2(&fa, fd, 2);
  char err[256];
  int rc = util_spawn_wait((char *const *)argv, &fa, err, sizeof err);
  posix_spawn_file_actions_destroy(&fa);
  close(fd);
  FILE *f = fopen(tmpl, "r");
  out[0] = '\0';
  if (f) {
    if (!fgets(out, (int)len, f)) out[0] = '\0';
    fclose(f);
  }
  unlink(tmpl);
  out[strcspn(out, "\r\n")] = '\0';
  return rc;
}

int util_path(char *out, size_t len, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int w = vsnprintf(out, len, fmt, ap);
  va_end(ap);
  return (w < 0 || (size_t)w >= len) ? -1 : 0;
}

int util_mkdirs(const char *path) {
  char buf[4096];
  if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf) return -1;
  for (char *p = buf + 1; *p; p++) {
    if (*p != '/') continue;
    *p = '\0';
    if (mkdir(buf, 0755) && errno != EEXIST) return -1;
    *p = '/';
  }
  if (mkdir(buf, 0755) && errno != EEXIST) return -1;
  return 0;
}

int util_write_file(const char *path, const char *data, size_t len) {
  char tmp[4096];
  snprintf(tmp, sizeof tmp, "%s.tmp.%d", path, (int)getpid());
  FILE *f = fopen(tmp, "wb");
  if (!f) return -1;
  int ok = fwrite(data, 1, len, f) == len;
  ok = (fclose(f) == 0) && ok;
  if (!ok || rename(tmp, path)) {
    unlink(tmp);
    return -1;
  }
  return 0;
}

char *util_read_file(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 1 << 16, n = 0, got;
  char *buf = malloc(cap);
  while (buf && (got = fread(buf + n, 1, cap - n - 1, f)) > 0) {
    n += got;
    if (n + 1 == cap) {
      char *nb = realloc(buf, cap *= 2);
      if (!nb) free(buf);
      buf = nb;
    }
  }
  fclose(f);
  if (!buf) return NULL;
  buf[n] = '\0';
  if (len) *len = n;
  return buf;
}

static int hash_source(unsigned long long *h, const char *path, int depth, char *err, size_t len) {
  size_t n = 0;
  char *s = util_read_file(path, &n);
  if (!s) {
    snprintf(err, len, "cannot read %s: %s", path, strerror(errno));
    return -1;
  }
  if (depth > 16) {
    snprintf(err, len, "%s: includes nested deeper than 16 (a cycle?)", path);
    free(s);
    return -1;
  }
  *h = util_hash(*h, s, n);
  const char *slash = strrchr(path, '/');
  int dlen = slash ? (int)(slash - path) : 1;
  const char *dir = slash ? path : ".";
  int rc = 0;
  for (char *q = s; rc == 0 && (q = strstr(q, "Include")) != NULL; q += 7) {
    char *line = q;
    while (line > s && line[-1] != '\n') line--;
    char *cm = strstr(line, "//");
    if (cm && cm < q) continue; /* inside a comment */
    char *a = q + 7;
    while (*a == ' ' || *a == '\t') a++;
    if (*a != '"') continue;
    char *b = strchr(a + 1, '"');
    if (!b) continue;
    char inc[4096];
    if (snprintf(inc, sizeof inc, "%.*s/%.*s", dlen, dir, (int)(b - a - 1), a + 1) >= (int)sizeof inc) {
      snprintf(err, len, "%s: include path too long", path);
      rc = -1;
    } else
      rc = hash_source(h, inc, depth + 1, err, len);
  }
  free(s);
  return rc;
}

int util_hash_source(unsigned long long *h, const char *path, char *err, size_t len) {
  return hash_source(h, path, 0, err, len);
}

unsigned long long util_hash(unsigned long long h, const void *data, size_t len) {
  const unsigned char *p = data;
  if (h == 0) h = 14695981039346656037ULL;
  for (size_t i = 0; i < len; i++) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

#ifndef WETAD_ROOT
#define WETAD_ROOT "."
#endif

const char *util_root(void) {
  const char *e = getenv("WETAD_ROOT");
  return (e && *e) ? e : WETAD_ROOT;
}

static const char *cached(char *buf, size_t len, const char *const argv[]) {
  if (!buf[0]) {
    if (util_capture(argv, buf, len) != 0 || !buf[0]) snprintf(buf, len, "unknown");
  }
  return buf;
}

const char *util_gmsh_version(void) {
  static char v[128];
  const char *argv[] = {"gmsh", "--version", NULL};
  return cached(v, sizeof v, argv);
}

const char *util_getdp_version(void) {
  static char v[128];
  const char *argv[] = {"getdp", "--version", NULL};
  return cached(v, sizeof v, argv);
}

const char *util_git_revision(void) {
  static char v[128];
  const char *argv[] = {"git", "-C", util_root(), "describe", "--always", "--dirty", "--abbrev=12", NULL};
  return cached(v, sizeof v, argv);
}

static const char *build_revision;

const char *util_build_revision(void) { return build_revision && build_revision[0] ? build_revision : "unknown"; }

void util_set_build_revision(const char *rev) { build_revision = rev; }

double util_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static volatile sig_atomic_t stop_signal;

static void on_stop_signal(int sig) {
  if (stop_signal) { /* the second one: now */
    signal(sig, SIG_DFL);
    raise(sig);
    return;
  }
  stop_signal = sig;
}

void util_stop_on_signals(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, NULL);
  sigaction(SIGINT, &sa, NULL);
}

int util_stop_requested(void) { return (int)stop_signal; }

void util_parallel(size_t nj, void *(*fn)(void *), void *jobs, size_t size) {
  enum { TMAX = 64 };
  pthread_t tid[TMAX];
  int started[TMAX] = {0};
  if (nj > TMAX) nj = TMAX;
  for (size_t k = 1; k < nj; k++) started[k] = pthread_create(&tid[k], NULL, fn, (char *)jobs + k * size) == 0;
  if (nj) fn(jobs);
  for (size_t k = 1; k < nj; k++) {
    if (started[k])
      pthread_join(tid[k], NULL);
    else
      fn((char *)jobs + k * size);
  }
}

/* a positive count from the environment variable, else dflt */
static int env_count(const char *name, int dflt) {
  const char *e = getenv(name);
  int k = e ? atoi(e) : 0;
  return k > 0 ? k : dflt;
}

int util_threads(void) { return env_count("WETAD_THREADS", 1); }

int util_blas_threads(int dflt) { return env_count("WETAD_BLAS_THREADS", dflt); }
