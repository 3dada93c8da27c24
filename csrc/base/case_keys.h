/* case_keys.h -- shorthands for writing a layer's table of case keys
 * (case.h: case_key, case_keys).  Included by the files that define key
 * tables only. */
#ifndef WETAD_CASE_KEYS_H
#define WETAD_CASE_KEYS_H

#include <math.h>

#include "base/case.h"

#define INF HUGE_VAL
#define NUM(sec, key, dim, def, lo, hi, fl, help) {sec, key, CASE_NUM, &dim, def, lo, hi, fl, NULL, help}
#define INT(sec, key, def, lo, hi, fl, help) {sec, key, CASE_INT, &DIM_NONE, def, lo, hi, fl, NULL, help}
#define STR(sec, key, def, choices, help) {sec, key, CASE_STR, &DIM_NONE, def, 0, 0, 0, choices, help}

enum { G = CASE_TO_GMSH, D = CASE_TO_GETDP, LO = CASE_LO_OPEN, HI = CASE_HI_OPEN };

#endif
