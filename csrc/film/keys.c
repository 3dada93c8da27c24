/* keys.c -- the case keys of the film layer: [film] (viscosity, film edge,
 * the grid keys the axisymmetric grid policy reads), [disjoining] (Eqs
 * 2.9-2.10) and [solver] (the time stepper and Newton, filmts.h). */
#include <stdio.h>
#include <string.h>

#include "base/case_keys.h"
#include "film/keys.h"

/* the film and its disjoining pressure */
static const case_key film_keys_k[] = {
    NUM("film", "eta", DIM_VISCOSITY, NULL, 0, INF, LO, "liquid viscosity eta (Eq. 2.8)"),
    NUM("film", "R_out", DIM_LENGTH, "350 um", 0, INF, LO, "outer edge of the film, P_f = 0 there (Eq. 2.19)"),
    STR("film", "elastic", "on", "on|off|halfspace", "elastic hemisphere (off: rigid sphere, for tests; halfspace: the Boussinesq half-space alone, without the finite hemisphere's FE correction and without the tangential (Couette) part: the operator the 3-D film engine has so far, to compare it with)"),
    NUM("film", "dr", DIM_LENGTH, "1 um", 0, INF, LO, "film grid spacing away from the contact line"),
    NUM("film", "dr_cl", DIM_LENGTH, "0 um", 0, INF, 0, "film grid spacing in the window at the contact line (0 = l/2, l the cohesive zone (pi/8) E* |S| / Pi_max^2 of the case: README, \"Resolution\"; a spacing coarser than l gets a warning)"),
    NUM("film", "cl_window", DIM_LENGTH, "0 um", 0, INF, 0, "half-width of the fine window around every contact line (0 = 25 l)"),
    NUM("film", "cl_resolution", DIM_NONE, "0.5", 0, 10, LO, "the derived contact-line spacing in units of the cohesive zone l (dr_cl = 0 takes dr_cl = cl_resolution l; halving it is the grid check)"),
    NUM("film", "thin_window", DIM_NONE, "10", 1.5, INF, LO, "a wet film thinner than this many h* gets a fine window of cl_window too, where a dry spot may nucleate (fig2_10's (4,3) and (5,4) runs: 3, so that their fine contact-line grid does not cover the whole ~45 nm contact film)"),
    NUM("film", "dr_watch", DIM_LENGTH, "0 um", 0, INF, 0, "film spacing in the nucleation-watch windows (thin_window, pinch_window) away from the contact lines, the spacing growing from dr_cl over a margin round each contact-line window (0 = dr_cl; soft_dewetting: 0.1 um with dr_cl = 4 nm)"),
    NUM("film", "pinch_window", DIM_NONE, "0", 0, INF, 0, "also refine (window of cl_window) where a film thinner than 100 h* changes by more than this fraction between neighbouring nodes (0 = off; soft_dewetting: 0.3)"),
    NUM("film", "grid_growth", DIM_NONE, "1.15", 1, 3, LO, "spacing growth per node out of the window"),
    STR("film", "motion", "fixed", "fixed|comoving", "film nodes fixed in the lab frame, or moving with the contact line (the front does not cross nodes; README, \"The co-moving contact line\")"),
    NUM("film", "comove_strain", DIM_NONE, "0.3", 0.01, 0.9, 0, "co-moving nodes: rebuild the grid when the stretched dry spot or the squeezed wet film has changed its spacing by this fraction"),
    NUM("disjoining", "S", DIM_TENSION, NULL, 0, INF, 0, "amplitude |S_Pi| of the disjoining pressure (Eq. 2.10)"),
    NUM("disjoining", "h_star", DIM_LENGTH, NULL, 0, INF, LO, "length scale h* of the disjoining pressure (Eq. 2.9)"),
    INT("disjoining", "n", NULL, 2, 100, 0, "repulsive exponent n of Eq. 2.9 (n > m)"),
    INT("disjoining", "m", NULL, 2, 100, 0, "attractive exponent m of Eq. 2.9 (m >= 2)"),
};
const case_keys film_keys = CASE_KEYS(film_keys_k);

/* time stepping and Newton */
static const case_key film_solver_keys_k[] = {
    STR("solver", "scheme", "bdf2", "bdf2|beuler", "time integrator (PETSc TSBDF order 2, or TSBEULER)"),
    NUM("solver", "rtol", DIM_NONE, "1e-3", 0, 1, LO, "relative local error tolerance on h"),
    NUM("solver", "atol_h", DIM_LENGTH, "0.01 nm", 0, INF, LO, "absolute local error tolerance on h"),
    NUM("solver", "dt0", DIM_TIME, "1e-4 s", 0, INF, LO, "first time step"),
    NUM("solver", "dt_min", DIM_TIME, "1e-9 s", 0, INF, LO, "smallest time step before giving up"),
    NUM("solver", "dt_max", DIM_TIME, "0.5 s", 0, INF, LO, "largest time step"),
    NUM("solver", "snes_rtol", DIM_NONE, "1e-9", 0, 1, LO, "Newton: relative residual decrease"),
    NUM("solver", "snes_atol", DIM_NONE, "1e-7", 0, INF, LO, "Newton: absolute residual (scaled units: mass rows in 1/s = dh/dt / h*, gap rows in h*; 1e-7 is an error of h* 1e-7 = 5e-16 m in a gap and of 5e-16 m/s in dh/dt, and lies above the round-off floor of the rough-substrate runs, ~5e-8)"),
    NUM("solver", "snes_stol", DIM_NONE, "1e-14", 0, 1, LO, "Newton: also converged when the update is below this fraction of the state"),
    INT("solver", "max_steps", "0", 0, 1e9, 0, "step limit (0 = none)"),
    NUM("solver", "newton_keep", DIM_NONE, "0.5", 0, 0.99, 0, "Newton: a step keeps at least this fraction of every film thickness (0 = undamped)"),
    STR("solver", "linear", "schur", "schur|dense", "Newton systems: Schur complement on the film rows (one n x n LU, K = Gz^-1 once per grid) or the 2n x 2n dense LU; same unknowns, residual and iterates"),
    INT("solver", "lag_jacobian", "2", 1, 10, 0, "Newton: rebuild the Jacobian every k-th iteration (1 = every one; with pc_keep_its > 0 every one)"),
    INT("solver", "pc_keep_its", "0", 0, 50, 0, "Schur solve: 0 = the exact Newton step (S and, on moving nodes, K = Gz^-1 refactored at every Jacobian); k > 0 = GMRES with the exact J of every iterate, the factors kept across iterations and steps until a solve takes more than k iterations (O(n^2) instead of O(n^3) per Newton iteration where the Jacobian changes slowly)"),
    NUM("solver", "krylov_rtol", DIM_NONE, "1e-4", 0, 1, LO, "with pc_keep_its > 0: GMRES's relative residual decrease per Newton iteration (inexact Newton; Newton's own tolerances decide convergence)"),
};
const case_keys film_solver_keys = CASE_KEYS(film_solver_keys_k);
