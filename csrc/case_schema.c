/* case_schema.c -- every key a case file may hold, and the models.
 *
 * Symbols and equation numbers are those of the thesis (M. Chudak, Dynamics
 * of wet adhesion at soft interfaces, TU Eindhoven 2020).  Defaults are the
 * toolkit's; a key without default is required when its section is used.
 */
#include <math.h>
#include <stdio.h>

#include "case.h"

#define INF HUGE_VAL
#define NUM(sec, key, dim, def, lo, hi, fl, help) {sec, key, CASE_NUM, &dim, def, lo, hi, fl, NULL, help}
#define INT(sec, key, def, lo, hi, fl, help) {sec, key, CASE_INT, &DIM_NONE, def, lo, hi, fl, NULL, help}
#define STR(sec, key, def, choices, help) {sec, key, CASE_STR, &DIM_NONE, def, 0, 0, 0, choices, help}

enum { G = CASE_TO_GMSH, D = CASE_TO_GETDP, LO = CASE_LO_OPEN, HI = CASE_HI_OPEN };

const case_key case_schema[] = {
    STR("case", "model", NULL, "hertz_axi|dewetting_axi", "model run by `wetad run`"),
    STR("case", "description", "-", NULL, "one line: what the case is"),
    STR("case", "figure", "-", NULL, "thesis figure or equation it reproduces"),

    NUM("geometry", "R_L", DIM_LENGTH, NULL, 0, INF, G | D | LO, "lens (hemisphere) radius R_L"),

    NUM("material", "Y", DIM_PRESSURE, NULL, 0, INF, D | LO, "Young's modulus Y of the hemisphere"),
    NUM("material", "nu", DIM_NONE, NULL, -1, 0.5, D | LO | HI, "Poisson's ratio nu of the hemisphere"),

    NUM("mesh", "r_fine", DIM_LENGTH, "400 um", 0, INF, G | LO, "radius of the finely meshed contact region"),
    NUM("mesh", "lc_fine", DIM_LENGTH, "1 um", 0, INF, G | LO, "element size on the arc for r < r_fine"),
    NUM("mesh", "growth", DIM_NONE, "0.15", 0, 10, G | LO, "element size growth per unit distance"),
    NUM("mesh", "lc_far", DIM_LENGTH, "150 um", 0, INF, G | LO, "largest element size"),
    INT("mesh", "FE_Order", "2", 1, 2, D, "finite element order of the elasticity (1 or 2)"),

    NUM("hertz", "a", DIM_LENGTH, NULL, 0, INF, LO, "Hertz contact radius a"),

    NUM("film", "eta", DIM_VISCOSITY, NULL, 0, INF, LO, "liquid viscosity eta (Eq. 2.8)"),

    NUM("disjoining", "S", DIM_TENSION, NULL, 0, INF, 0, "amplitude |S_Pi| of the disjoining pressure (Eq. 2.10)"),
    NUM("disjoining", "h_star", DIM_LENGTH, NULL, 0, INF, LO, "length scale h* of the disjoining pressure (Eq. 2.9)"),
    INT("disjoining", "n", NULL, 2, 100, 0, "repulsive exponent n of Eq. 2.9 (n > m)"),
    INT("disjoining", "m", NULL, 2, 100, 0, "attractive exponent m of Eq. 2.9 (m >= 2)"),

    NUM("kinematics", "b0", DIM_LENGTH, NULL, -INF, INF, 0, "initial gap at the apex b0 (Eq. 2.16)"),
    NUM("kinematics", "b1", DIM_LENGTH, NULL, -INF, INF, 0, "final substrate position b1 (Eq. 2.16)"),
    NUM("kinematics", "t_c", DIM_TIME, NULL, 0, INF, LO, "approach time constant t_c (Eq. 2.16)"),
    NUM("kinematics", "t_end", DIM_TIME, NULL, 0, INF, LO, "end of the simulated time"),

    NUM("defect", "dh", DIM_LENGTH, "0 nm", 0, INF, 0, "defect height Delta h_d (Eq. 2.13)"),
    NUM("defect", "w_d", DIM_LENGTH, "10 um", 0, INF, LO, "defect width w_d (Eq. 2.13)"),
    NUM("defect", "r_d", DIM_LENGTH, "0 um", 0, INF, 0, "defect position r_d (Eq. 2.13)"),
};
const size_t case_schema_len = sizeof case_schema / sizeof case_schema[0];

static int check_less(const case_t *c, const char *s1, const char *k1, const char *s2,
                      const char *k2, char *err, size_t len) {
  const case_value *a = case_get(c, s1, k1), *b = case_get(c, s2, k2);
  if (a->num < b->num) return 0;
  const case_value *at = a->line ? a : b;
  snprintf(err, len, "%s:%d: [%s] %s: %s = %g must be smaller than %s = %g (SI)", c->path,
           at->line, at->key->section, at->key->key, k1, a->num, k2, b->num);
  return -1;
}

static int validate_mesh(const case_t *c, char *err, size_t len) {
  if (check_less(c, "mesh", "lc_fine", "mesh", "r_fine", err, len)) return -1;
  if (check_less(c, "mesh", "lc_fine", "mesh", "lc_far", err, len)) return -1;
  if (check_less(c, "mesh", "r_fine", "geometry", "R_L", err, len)) return -1;
  return 0;
}

static int validate_hertz(const case_t *c, char *err, size_t len) {
  if (validate_mesh(c, err, len)) return -1;
  if (check_less(c, "hertz", "a", "mesh", "r_fine", err, len)) return -1;
  return 0;
}

static int validate_dewetting(const case_t *c, char *err, size_t len) {
  if (validate_mesh(c, err, len)) return -1;
  const case_value *n = case_get(c, "disjoining", "n"), *m = case_get(c, "disjoining", "m");
  if (!(n->num > m->num)) {
    snprintf(err, len, "%s:%d: [disjoining] n: nonphysical value: Eq. 2.9 needs n > m, got n = %g, m = %g",
             c->path, n->line, n->num, m->num);
    return -1;
  }
  return 0;
}

const case_model case_models[] = {
    {"hertz_axi", "geometry|material|mesh|hertz",
     "elastic surface operator of the hemisphere, checked against Hertz", validate_hertz},
    {"dewetting_axi", "geometry|material|mesh|film|disjoining|kinematics|defect",
     "axisymmetric soft-EHL dewetting (thesis 2.2.7)", validate_dewetting},
};
const size_t case_models_len = sizeof case_models / sizeof case_models[0];
