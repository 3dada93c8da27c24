/* proc.c -- see proc.h. */
#define _GNU_SOURCE
#include "tools/proc.h"

#include "base/util.h"

#include <errno.h>
#include <fcntl.h>
#include <spawn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

int proc_argv_add(proc_argv *a, const char *s) {
  char **nv = realloc(a->v, (size_t)(a->n + 2) * sizeof *nv);
  if (!nv) return -1;
  a->v = nv;
  a->v[a->n] = strdup(s);
  if (!a->v[a->n]) return -1;
  a->v[++a->n] = NULL;
  return 0;
}

int proc_argv_addf(proc_argv *a, const char *fmt, ...) {
  char buf[4096];
  va_list ap;
  va_start(ap, fmt);
  int w = vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (w < 0 || (size_t)w >= sizeof buf) return -1;
  return proc_argv_add(a, buf);
}

int proc_argv_params(proc_argv *a, const tool_param *p, size_t np) {
  for (size_t i = 0; i < np; i++)
    if (proc_argv_add(a, "-setnumber") || proc_argv_add(a, p[i].name) || proc_argv_addf(a, "%.17g", p[i].value))
      return -1;
  return 0;
}

void proc_argv_free(proc_argv *a) {
  for (int i = 0; i < a->n; i++) free(a->v[i]);
  free(a->v);
  a->v = NULL;
  a->n = 0;
}

int proc_run(const proc_argv *a, const char *logpath, char *err, size_t errlen) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, logpath, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  int rc = util_spawn_wait(a->v, &fa, err, errlen);
  posix_spawn_file_actions_destroy(&fa);
  if (rc < 0) return -1;
  FILE *f = fopen(logpath, "r");
  char line[1024], first[1024] = "";
  if (f) {
    while (fgets(line, sizeof line, f)) {
      if (strncmp(line, "Error", 5) == 0 ||
          (strncmp(line, "Warning", 7) == 0 && strstr(line, "open file"))) {
        snprintf(first, sizeof first, "%s", line);
        first[strcspn(first, "\n")] = '\0';
        break;
      }
    }
    fclose(f);
  }
  if (rc != 0) {
    snprintf(err, errlen, "%s exited with status %d%s%s (log: %s)", a->v[0], rc,
             first[0] ? ": " : "", first, logpath);
    return rc;
  }
  if (first[0]) {
    snprintf(err, errlen, "%s reported: %s (log: %s)", a->v[0], first, logpath);
    return 1;
  }
  return 0;
}

