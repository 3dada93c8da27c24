/* keys.h -- the case keys of the film layer (keys.c). */
#ifndef WETAD_FILM_KEYS_H
#define WETAD_FILM_KEYS_H

#include "base/case.h"

extern const case_keys film_keys, film_solver_keys;

#endif
