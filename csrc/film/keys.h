/* keys.h -- the case keys of the film layer (keys.c) and their reader. */
#ifndef WETAD_FILM_KEYS_H
#define WETAD_FILM_KEYS_H

#include "base/case.h"
#include "film/filmts.h"

extern const case_keys film_keys, film_axi_grid_keys, film_motion_keys, film_output_keys, film_solver_keys;

/* The film's physics ([film] eta, [disjoining], [kinematics]; P_ref the
 * pressure scale, E* of the lens) and its solver ([solver], t_end from
 * [kinematics]) from the case, SI. */
void film_case_read(const case_t *c, double P_ref, film_phys *ph, filmts_opts *o);

#endif
