/* case.h -- case files: every parameter of one experiment, in SI.
 *
 * A case file is INI (parsed by libinih), in sections, one value a line:
 *
 *     [material]
 *     Y  = 1.365 MPa    # Young's modulus of the hemisphere
 *     nu = 0.49         # Poisson's ratio
 *
 * `#` starts a comment anywhere on a line.  The schema (case_schema.c) knows
 * every key: its section, dimension, default, allowed range and whether it
 * is passed to gmsh / getdp with -setnumber.  The model named in [case]
 * decides which sections the file may (and must) contain.  Every error names
 * the file, the line, the key and the reason.
 */
#ifndef WETAD_CASE_H
#define WETAD_CASE_H

#include <stddef.h>

#include "base/units.h"

typedef enum { CASE_NUM, CASE_INT, CASE_STR } case_kind;

enum {
  CASE_LO_OPEN = 1u << 0,   /* value must be > lo (else >= lo) */
  CASE_HI_OPEN = 1u << 1,   /* value must be < hi (else <= hi) */
  CASE_TO_GMSH = 1u << 2,   /* passed to gmsh as -setnumber KEY value */
  CASE_TO_GETDP = 1u << 3,  /* passed to getdp as -setnumber KEY value */
};

typedef struct {
  const char *section;   /* INI section */
  const char *key;       /* key, also the gmsh/getdp constant name */
  case_kind kind;
  const unit_dim *dim;   /* dimension (CASE_NUM, CASE_INT: DIM_NONE) */
  const char *def;       /* default, as case text ("1 um"); NULL = required */
  double lo, hi;         /* allowed range, SI */
  unsigned flags;
  const char *choices;   /* CASE_STR: allowed values "a|b|c", NULL = any */
  const char *help;      /* what it is, with its thesis symbol */
} case_key;

struct case_t;

/* A table of keys, owned by the layer that reads them (solid/keys.c,
 * film/keys.c, models/<model>/keys.c). */
typedef struct {
  const case_key *keys;
  size_t n;
} case_keys;
#define CASE_KEYS(arr) {arr, sizeof arr / sizeof arr[0]}

typedef struct case_model {
  const char *name;          /* value of [case] model */
  const char *sections;      /* sections it uses, "geometry|material|..." */
  const char *what;          /* one line: what `wetad run` does */
  /* cross-key checks; returns 0 or writes a message and returns -1 */
  int (*validate)(const struct case_t *c, char *err, size_t len);
  const case_keys *const *keys; /* the key tables it reads, NULL-terminated */
} case_model;

typedef struct {
  const case_key *key;
  double num;  /* SI value (CASE_NUM, CASE_INT) */
  char *str;   /* CASE_STR value (owned) */
  char *text;  /* value as written in the file, comment stripped (owned) */
  int line;    /* line in the file, 0 = default */
} case_value;

typedef struct case_t {
  char *path;              /* file as given */
  char *name;              /* basename without .case */
  char *text;              /* whole file contents */
  const case_model *model;
  size_t nval;
  case_value *val;         /* one per schema key, schema order */
} case_t;

/* Schema (case_schema.c): the [case] keys, then the key tables of the
 * models (each table once, in model order); set once by case_schema_init
 * from the model registry (app/registry.c) before any case_load. */
extern const case_key *case_schema;
extern size_t case_schema_len;
extern const case_model *const *case_models;
extern size_t case_models_len;
/* 0, or -1 (out of memory, too many tables); later calls do nothing. */
int case_schema_init(const case_model *const *models, size_t n);

/* Parse and validate a case file.  NULL on error with the message in err
 * ("file:line: [section] key: reason"). */
case_t *case_load(const char *path, char *err, size_t errlen);
void case_free(case_t *c);

/* Accessors; a key that is not in the schema is a programming error (abort). */
double case_num(const case_t *c, const char *section, const char *key);
int case_int(const case_t *c, const char *section, const char *key);
const char *case_str(const case_t *c, const char *section, const char *key);
const case_value *case_get(const case_t *c, const char *section, const char *key);
/* True if the model uses the section of this key. */
int case_uses(const case_t *c, const char *section);

/* A named number for gmsh or getdp: -setnumber NAME VALUE. */
typedef struct {
  const char *name;
  double value;
} tool_param;

/* pre[0..npre-1], then every key with flag (CASE_TO_GMSH or CASE_TO_GETDP)
 * in the sections the model uses, as tool_params (malloc'd, *n of them; the
 * names are the schema's).  NULL on out of memory. */
tool_param *case_params(const case_t *c, unsigned flag, const tool_param *pre, size_t npre, size_t *n);

/* a[0..na-1] then b[0..nb-1] (malloc'd, *n of them); NULL on out of memory. */
tool_param *tool_params_join(const tool_param *a, size_t na, const tool_param *b, size_t nb, size_t *n);

/* Cross-key check for validators: (s1, k1) < (s2, k2), else -1 with
 * "file:line: [section] key: ..." in err (the line of the first key set). */
int case_check_less(const case_t *c, const char *s1, const char *k1, const char *s2,
                    const char *k2, char *err, size_t len);

/* For validators: a key of a shared section that the case's model has no
 * use for, set in the case: -1 with "file:line: [section] key: not used by
 * model <name> (why)" in err; 0 when it is not set.  case_refuse_all: the
 * first of keys[0..n-1] that is set. */
int case_refuse(const case_t *c, const char *section, const char *key, const char *why, char *err, size_t len);
int case_refuse_all(const case_t *c, const char *section, const char *const *keys, size_t n, const char *why,
                    char *err, size_t len);

/* Edit distance, for "did you mean" suggestions. */
size_t case_edit_distance(const char *a, const char *b);

#endif
