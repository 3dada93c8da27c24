/* case.c -- case-file parser on libinih (see case.h for the format). */
#include "base/case.h"

#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  case_t *c;
  FILE *fp;
  int line;            /* line number of the line inih is processing */
  int line_indented;   /* that line starts with white space */
  int prev_line;       /* line of the previous key */
  char prev_key[128];  /* section.key of the previous key */
  char *err;
  size_t errlen;
  int failed;
} parse_ctx;

static void set_err(parse_ctx *p, const char *fmt, ...) {
  if (p->failed) return; /* keep the first error */
  p->failed = 1;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(p->err, p->errlen, fmt, ap);
  va_end(ap);
}

static char *xstrdup(const char *s) {
  char *d = malloc(strlen(s) + 1);
  if (d) strcpy(d, s);
  return d;
}

size_t case_edit_distance(const char *a, const char *b) {
  size_t la = strlen(a), lb = strlen(b);
  if (la > 63 || lb > 63) return (size_t)-1;
  size_t d[64][64];
  for (size_t i = 0; i <= la; i++) d[i][0] = i;
  for (size_t j = 0; j <= lb; j++) d[0][j] = j;
  for (size_t i = 1; i <= la; i++)
    for (size_t j = 1; j <= lb; j++) {
      size_t cost = tolower((unsigned char)a[i - 1]) == tolower((unsigned char)b[j - 1]) ? 0 : 1;
      size_t best = d[i - 1][j] + 1;
      if (d[i][j - 1] + 1 < best) best = d[i][j - 1] + 1;
      if (d[i - 1][j - 1] + cost < best) best = d[i - 1][j - 1] + cost;
      d[i][j] = best;
    }
  return d[la][lb];
}

/* "|a|b|c|" style membership of name in a '|'-separated list. */
static int in_list(const char *list, const char *name) {
  size_t n = strlen(name);
  for (const char *s = list; s && *s;) {
    const char *e = strchr(s, '|');
    size_t len = e ? (size_t)(e - s) : strlen(s);
    if (len == n && strncmp(s, name, n) == 0) return 1;
    if (!e) break;
    s = e + 1;
  }
  return 0;
}

static int section_known(const char *section) {
  for (size_t i = 0; i < case_schema_len; i++)
    if (strcmp(case_schema[i].section, section) == 0) return 1;
  return 0;
}

static long key_index(const char *section, const char *key) {
  for (size_t i = 0; i < case_schema_len; i++)
    if (strcmp(case_schema[i].section, section) == 0 && strcmp(case_schema[i].key, key) == 0)
      return (long)i;
  return -1;
}

int case_uses(const case_t *c, const char *section) {
  if (strcmp(section, "case") == 0) return 1;
  return c->model && in_list(c->model->sections, section);
}

/* Convert "value [unit]" text for key k into v (SI). Returns 0 or -1 with msg. */
static int convert_value(const case_key *k, const char *text, case_value *v, char *msg,
                         size_t len) {
  if (k->kind == CASE_STR) {
    if (!*text) {
      snprintf(msg, len, "empty value");
      return -1;
    }
    if (k->choices && !in_list(k->choices, text)) {
      snprintf(msg, len, "'%s' is not one of %s", text, k->choices);
      return -1;
    }
    free(v->str);
    v->str = xstrdup(text);
    return v->str ? 0 : -1;
  }
  char *end;
  errno = 0;
  double x = strtod(text, &end);
  if (end == text || errno == ERANGE || !isfinite(x)) {
    snprintf(msg, len, "cannot read a number from '%s'", text);
    return -1;
  }
  int glued = *end && !isspace((unsigned char)*end);
  while (isspace((unsigned char)*end)) end++;
  double factor = 1.0;
  unit_dim dim = DIM_NONE;
  char nb[64], lb[256];
  if (*end) {
    if (unit_lookup(end, &factor, &dim)) {
      if (glued) {
        snprintf(msg, len, "cannot read a number from '%s'", text);
        return -1;
      }
      snprintf(msg, len, "unknown unit '%s' (a %s: %s)", end, unit_dim_name(*k->dim, nb, sizeof nb),
               unit_dim_equal(*k->dim, DIM_NONE) ? "no unit" : unit_list_for(*k->dim, lb, sizeof lb));
      return -1;
    }
    if (!unit_dim_equal(dim, *k->dim)) {
      char nb2[64];
      snprintf(msg, len, "unit '%s' is a %s, but %s is a %s (%s)", end,
               unit_dim_name(dim, nb2, sizeof nb2), k->key, unit_dim_name(*k->dim, nb, sizeof nb),
               unit_dim_equal(*k->dim, DIM_NONE) ? "no unit" : unit_list_for(*k->dim, lb, sizeof lb));
      return -1;
    }
  } else if (!unit_dim_equal(*k->dim, DIM_NONE)) {
    snprintf(msg, len, "missing unit (a %s: %s)", unit_dim_name(*k->dim, nb, sizeof nb),
             unit_list_for(*k->dim, lb, sizeof lb));
    return -1;
  }
  x *= factor;
  if (k->kind == CASE_INT && (x != floor(x) || fabs(x) > 1e9)) {
    snprintf(msg, len, "must be an integer, got '%s'", text);
    return -1;
  }
  int lo_bad = (k->flags & CASE_LO_OPEN) ? !(x > k->lo) : !(x >= k->lo);
  int hi_bad = (k->flags & CASE_HI_OPEN) ? !(x < k->hi) : !(x <= k->hi);
  if (lo_bad || hi_bad) {
    char range[96];
    const char *lb_s = (k->flags & CASE_LO_OPEN) ? "(" : "[";
    const char *hb_s = (k->flags & CASE_HI_OPEN) ? ")" : "]";
    if (isinf(k->hi))
      snprintf(range, sizeof range, "%s %g", (k->flags & CASE_LO_OPEN) ? ">" : ">=", k->lo);
    else if (isinf(k->lo))
      snprintf(range, sizeof range, "%s %g", (k->flags & CASE_HI_OPEN) ? "<" : "<=", k->hi);
    else
      snprintf(range, sizeof range, "in %s%g, %g%s", lb_s, k->lo, k->hi, hb_s);
    snprintf(msg, len, "nonphysical value %s = %g (SI): %s must be %s", k->key, x, k->help, range);
    return -1;
  }
  v->num = x;
  return 0;
}

static void strip(char *s) {
  char *hash = strchr(s, '#');
  if (hash) *hash = '\0';
  size_t n = strlen(s);
  while (n && isspace((unsigned char)s[n - 1])) s[--n] = '\0';
  size_t k = 0;
  while (isspace((unsigned char)s[k])) k++;
  if (k) memmove(s, s + k, strlen(s + k) + 1);
}

/* Closest known key (any section) to name, for the message. */
static const case_key *suggest(const char *section, const char *name) {
  const case_key *best = NULL;
  size_t bd = (size_t)-1;
  for (size_t i = 0; i < case_schema_len; i++) {
    size_t d = case_edit_distance(name, case_schema[i].key);
    if (strcmp(case_schema[i].section, section) != 0) d += 1; /* prefer same section */
    if (d < bd) {
      bd = d;
      best = &case_schema[i];
    }
  }
  size_t lim = strlen(name) / 2 + 2;
  return bd <= lim ? best : NULL;
}

static int handler(void *user, const char *section, const char *name, const char *value) {
  parse_ctx *p = user;
  case_t *c = p->c;
  if (p->failed) return 1;
  if (!*section) {
    set_err(p, "%s:%d: key '%s' is outside any [section]", c->path, p->line, name);
    return 0;
  }
  if (!section_known(section)) {
    const char *best = NULL;
    size_t bd = (size_t)-1;
    for (size_t i = 0; i < case_schema_len; i++) {
      size_t d = case_edit_distance(section, case_schema[i].section);
      if (d < bd) bd = d, best = case_schema[i].section;
    }
    if (best && bd <= strlen(section) / 2 + 1)
      set_err(p, "%s:%d: unknown section [%s] (did you mean [%s]?)", c->path, p->line, section, best);
    else
      set_err(p, "%s:%d: unknown section [%s]", c->path, p->line, section);
    return 0;
  }
  char full[128];
  snprintf(full, sizeof full, "%s.%s", section, name);
  if (p->line_indented && p->prev_line == p->line - 1 && strcmp(full, p->prev_key) == 0) {
    set_err(p, "%s:%d: [%s] %s: indented line continues the value of the line above; "
               "multi-line values are not allowed (remove the indentation)",
            c->path, p->line, section, name);
    return 0;
  }
  long idx = key_index(section, name);
  if (idx < 0) {
    const case_key *s = suggest(section, name);
    if (s)
      set_err(p, "%s:%d: [%s] %s: unknown key (did you mean [%s] %s, %s?)", c->path, p->line,
              section, name, s->section, s->key, s->help);
    else
      set_err(p, "%s:%d: [%s] %s: unknown key", c->path, p->line, section, name);
    return 0;
  }
  case_value *v = &c->val[idx];
  if (v->line > 0) {
    set_err(p, "%s:%d: [%s] %s: duplicate key (first set on line %d)", c->path, p->line, section,
            name, v->line);
    return 0;
  }
  char buf[512];
  snprintf(buf, sizeof buf, "%s", value);
  strip(buf);
  char msg[512];
  if (convert_value(v->key, buf, v, msg, sizeof msg)) {
    set_err(p, "%s:%d: [%s] %s: %s", c->path, p->line, section, name, msg);
    return 0;
  }
  free(v->text);
  v->text = xstrdup(buf);
  v->line = p->line;
  snprintf(p->prev_key, sizeof p->prev_key, "%s", full);
  p->prev_line = p->line;
  return 1;
}

/* inih reader that counts lines (so errors after parsing know their line). */
static char *line_reader(char *str, int num, void *stream) {
  parse_ctx *p = stream;
  char *r = fgets(str, num, p->fp);
  if (r) {
    size_t n = strlen(r);
    if (n == (size_t)num - 1 && r[n - 1] != '\n' && !feof(p->fp)) {
      set_err(p, "%s:%d: line longer than %d characters", p->c->path, p->line + 1, num - 2);
      int ch;
      while ((ch = fgetc(p->fp)) != EOF && ch != '\n') {
      }
    }
    p->line++;
    p->line_indented = (r[0] == ' ' || r[0] == '\t') && strspn(r, " \t\r\n") != n;
  }
  return r;
}

static char *read_all(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap);
  size_t got;
  while (buf && (got = fread(buf + n, 1, cap - n - 1, f)) > 0) {
    n += got;
    if (cap - n - 1 == 0) {
      char *nb = realloc(buf, cap *= 2);
      if (!nb) {
        free(buf);
        buf = NULL;
      } else
        buf = nb;
    }
  }
  fclose(f);
  if (buf) buf[n] = '\0';
  return buf;
}

case_t *case_load(const char *path, char *err, size_t errlen) {
  case_t *c = calloc(1, sizeof *c);
  if (!c) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  c->path = xstrdup(path);
  const char *base = strrchr(path, '/');
  base = base ? base + 1 : path;
  c->name = xstrdup(base);
  char *dot = c->name ? strrchr(c->name, '.') : NULL;
  if (dot && strcmp(dot, ".case") == 0) *dot = '\0';
  if (!case_schema) {
    snprintf(err, errlen, "%s: no models registered (case_schema_init was not called)", path);
    case_free(c);
    return NULL;
  }
  c->nval = case_schema_len;
  c->val = calloc(c->nval, sizeof *c->val);
  if (!c->path || !c->name || !c->val) {
    snprintf(err, errlen, "out of memory");
    case_free(c);
    return NULL;
  }
  for (size_t i = 0; i < c->nval; i++) c->val[i].key = &case_schema[i];

  parse_ctx p = {.c = c, .err = err, .errlen = errlen};
  p.fp = fopen(path, "r");
  if (!p.fp) {
    snprintf(err, errlen, "%s: cannot open case file: %s", path, strerror(errno));
    case_free(c);
    return NULL;
  }
  int rc = ini_parse_stream(line_reader, &p, handler, &p);
  fclose(p.fp);
  if (!p.failed && rc > 0)
    set_err(&p, "%s:%d: syntax error (expected '[section]' or 'key = value unit')", path, rc);
  if (!p.failed && rc < 0) set_err(&p, "%s: cannot read case file", path);
  if (p.failed) {
    case_free(c);
    return NULL;
  }
  c->text = read_all(path);

  /* The model decides the sections. */
  const case_value *mv = case_get(c, "case", "model");
  if (!mv->str) {
    snprintf(err, errlen, "%s: [case] model: missing required key (one of:", path);
    for (size_t i = 0; i < case_models_len; i++) {
      size_t l = strlen(err);
      snprintf(err + l, errlen - l, " %s", case_models[i]->name);
    }
    size_t l = strlen(err);
    snprintf(err + l, errlen - l, ")");
    case_free(c);
    return NULL;
  }
  for (size_t i = 0; i < case_models_len; i++)
    if (strcmp(case_models[i]->name, mv->str) == 0) c->model = case_models[i];
  if (!c->model) { /* the schema's choices list should have caught it */
    snprintf(err, errlen, "%s:%d: [case] model: unknown model '%s'", path, mv->line, mv->str);
    case_free(c);
    return NULL;
  }
  for (size_t i = 0; i < c->nval; i++) {
    case_value *v = &c->val[i];
    const case_key *k = v->key;
    int used = case_uses(c, k->section);
    if (v->line > 0 && !used) {
      snprintf(err, errlen, "%s:%d: [%s] %s: section [%s] is not used by model '%s' (it uses: %s)",
               path, v->line, k->section, k->key, k->section, c->model->name, c->model->sections);
      case_free(c);
      return NULL;
    }
    if (!used || v->line > 0) continue;
    if (!k->def) {
      snprintf(err, errlen, "%s: [%s] %s: missing required key (%s)", path, k->section, k->key,
               k->help);
      case_free(c);
      return NULL;
    }
    char msg[512];
    char buf[128];
    snprintf(buf, sizeof buf, "%s", k->def);
    if (convert_value(k, buf, v, msg, sizeof msg)) {
      snprintf(err, errlen, "schema default of [%s] %s: %s", k->section, k->key, msg);
      case_free(c);
      return NULL;
    }
    v->text = xstrdup(buf);
  }
  if (c->model->validate && c->model->validate(c, err, errlen)) {
    case_free(c);
    return NULL;
  }
  return c;
}

void case_free(case_t *c) {
  if (!c) return;
  for (size_t i = 0; c->val && i < c->nval; i++) {
    free(c->val[i].str);
    free(c->val[i].text);
  }
  free(c->val);
  free(c->path);
  free(c->name);
  free(c->text);
  free(c);
}

const case_value *case_get(const case_t *c, const char *section, const char *key) {
  long i = key_index(section, key);
  if (i < 0) {
    fprintf(stderr, "wetad: internal error: no case key [%s] %s in the schema\n", section, key);
    abort();
  }
  return &c->val[i];
}

double case_num(const case_t *c, const char *section, const char *key) {
  return case_get(c, section, key)->num;
}

int case_int(const case_t *c, const char *section, const char *key) {
  return (int)case_get(c, section, key)->num;
}

const char *case_str(const case_t *c, const char *section, const char *key) {
  return case_get(c, section, key)->str;
}

tool_param *tool_params_join(const tool_param *a, size_t na, const tool_param *b, size_t nb, size_t *n) {
  tool_param *p = malloc((na + nb + 1) * sizeof *p);
  if (!p) return NULL;
  if (na) memcpy(p, a, na * sizeof *p);
  if (nb) memcpy(p + na, b, nb * sizeof *p);
  *n = na + nb;
  return p;
}

tool_param *case_params(const case_t *c, unsigned flag, const tool_param *pre, size_t npre, size_t *n) {
  tool_param *p = malloc((npre + c->nval + 1) * sizeof *p);
  if (!p) return NULL;
  size_t k = 0;
  for (; k < npre; k++) p[k] = pre[k];
  for (size_t i = 0; i < c->nval; i++) {
    const case_value *v = &c->val[i];
    if ((v->key->flags & flag) && case_uses(c, v->key->section) && v->key->kind != CASE_STR)
      p[k++] = (tool_param){v->key->key, v->num};
  }
  *n = k;
  return p;
}
