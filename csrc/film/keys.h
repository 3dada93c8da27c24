/* keys.h -- the case keys of the film layer (keys.c) and their reader. */
#ifndef WETAD_FILM_KEYS_H
#define WETAD_FILM_KEYS_H

#include "base/case.h"
#include "film/filmts.h"

extern const case_keys film_keys, film_couette_keys, film_axi_grid_keys, film_motion_keys, film_output_keys, film_solver_keys,
    film_mf_keys;

/* The film's physics ([film] eta, [disjoining], [kinematics]; P_ref the
 * pressure scale, E* of the lens) and its solver ([solver], t_end from
 * [kinematics]) from the case, SI. */
void film_case_read(const case_t *c, double P_ref, film_phys *ph, filmts_opts *o);
/* film_mf_keys ([solver] near_lu, newton_inc) into o, for a model that has them */
void film_mf_case_read(const case_t *c, filmts_opts *o);

/* For validators: Eq. 2.9's exponents, n > m; 0, or -1 with file, line and
 * key in err. */
int film_check_exponents(const case_t *c, char *err, size_t len);
/* For validators of a film under the lens: its edge [film] R_out inside the
 * lens's finely meshed region [mesh] r_fine; 0, or -1 with file, line and
 * key in err. */
int film_check_edge(const case_t *c, char *err, size_t len);

#endif
