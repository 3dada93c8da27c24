/* case_schema.c -- the schema: the [case] keys, and the whole key table
 * assembled from the registered models (case_schema_init).
 *
 * Symbols and equation numbers are those of the thesis (M. Chudak, Dynamics
 * of wet adhesion at soft interfaces, TU Eindhoven 2020).  Defaults are the
 * toolkit's; a key without default is required when its section is used.
 * Every layer owns the keys it reads (solid/keys.c, film/keys.c,
 * models/<model>/keys.c); a model lists the tables it reads, and the schema
 * is their union, each table once, in registration order.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/case_keys.h"

static char model_choices[1024];
static const case_key case_k[] = {
    STR("case", "model", NULL, model_choices, "model run by `wetad run`"),
    STR("case", "description", "-", NULL, "one line: what the case is"),
    STR("case", "figure", "-", NULL, "thesis figure or equation it reproduces"),
};

const case_key *case_schema;
size_t case_schema_len;
const case_model *const *case_models;
size_t case_models_len;

int case_check_less(const case_t *c, const char *s1, const char *k1, const char *s2,
                      const char *k2, char *err, size_t len) {
  const case_value *a = case_get(c, s1, k1), *b = case_get(c, s2, k2);
  if (a->num < b->num) return 0;
  const case_value *at = a->line ? a : b;
  snprintf(err, len, "%s:%d: [%s] %s: %s = %g must be smaller than %s = %g (SI)", c->path,
           at->line, at->key->section, at->key->key, k1, a->num, k2, b->num);
  return -1;
}

int case_refuse(const case_t *c, const char *section, const char *key, const char *why, char *err, size_t len) {
  const case_value *v = case_get(c, section, key);
  if (!v || v->line <= 0) return 0;
  snprintf(err, len, "%s:%d: [%s] %s: not used by model %s (%s)", c->path, v->line, section, key, c->model->name,
           why);
  return -1;
}

int case_refuse_all(const case_t *c, const char *section, const char *const *keys, size_t n, const char *why,
                    char *err, size_t len) {
  for (size_t k = 0; k < n; k++)
    if (case_refuse(c, section, keys[k], why, err, len)) return -1;
  return 0;
}

int case_schema_init(const case_model *const *models, size_t n) {
  static case_key *all;
  static const case_keys *seen[64];
  if (case_schema) return 0;
  size_t ns = 0, total = sizeof case_k / sizeof case_k[0];
  model_choices[0] = 0;
  for (size_t i = 0; i < n; i++) {
    size_t l = strlen(model_choices);
    snprintf(model_choices + l, sizeof model_choices - l, "%s%s", i ? "|" : "", models[i]->name);
    for (const case_keys *const *t = models[i]->keys; t && *t; t++) {
      size_t k = 0;
      while (k < ns && seen[k] != *t) k++;
      if (k < ns) continue;
      if (ns == sizeof seen / sizeof seen[0]) return -1;
      seen[ns++] = *t;
      total += (*t)->n;
    }
  }
  all = malloc(total * sizeof *all);
  if (!all) return -1;
  size_t m = sizeof case_k / sizeof case_k[0];
  memcpy(all, case_k, sizeof case_k);
  for (size_t k = 0; k < ns; k++) {
    memcpy(all + m, seen[k]->keys, seen[k]->n * sizeof *all);
    m += seen[k]->n;
  }
  case_schema = all;
  case_schema_len = total;
  case_models = models;
  case_models_len = n;
  return 0;
}
