/* keys.c -- the case keys of the film layer: [film] (viscosity, film edge,
 * the grid keys the axisymmetric grid policy reads), [disjoining] (Eqs
 * 2.9-2.10), [kinematics] (Eq. 2.16), [defect] (Eq. 2.13), [output] and
 * [solver] (the time stepper and Newton, filmts.h); and film_case_read,
 * the one reader of the film's physics and solver keys for every film
 * model. */
#include <stdio.h>
#include <string.h>

#include "base/case_keys.h"
#include "film/keys.h"

/* the film and its disjoining pressure */
static const case_key film_keys_k[] = {
    NUM("film", "eta", DIM_VISCOSITY, NULL, 0, INF, LO, "liquid viscosity eta (Eq. 2.8)"),
    NUM("film", "R_out", DIM_LENGTH, "350 um", 0, INF, LO, "outer edge of the film, P_f = 0 there (Eq. 2.19)"),
    STR("film", "elastic", "on", "on|off|halfspace", "elastic hemisphere (off: rigid sphere, for tests; halfspace: the Boussinesq half-space alone, without the finite hemisphere's FE correction and without the tangential (Couette) part: to compare the 3-D film engine's half-space with)"),
    NUM("disjoining", "S", DIM_TENSION, NULL, 0, INF, 0, "amplitude |S_Pi| of the disjoining pressure (Eq. 2.10)"),
    NUM("disjoining", "h_star", DIM_LENGTH, NULL, 0, INF, LO, "length scale h* of the disjoining pressure (Eq. 2.9)"),
    INT("disjoining", "n", NULL, 2, 100, 0, "repulsive exponent n of Eq. 2.9 (n > m)"),
    INT("disjoining", "m", NULL, 2, 100, 0, "attractive exponent m of Eq. 2.9 (m >= 2)"),
};
const case_keys film_keys = CASE_KEYS(film_keys_k);

/* the lens's tangential drag (the models with a tangential operator: dewetting_axi, dewetting_3d) */
static const case_key film_couette_keys_k[] = {
    STR("film", "couette", "on", "on|off", "the Couette term of Eq. 2.12, the lens surface's tangential motion dragging the liquid (off: left out; fig2_9 to r_cl = 30 um: t_d and t(30 um) - t_d change by 1e-6 and 1e-4 without it, README; in 3-D it saves two of the operator's three H-matrices; elastic = halfspace has none)"),
};
const case_keys film_couette_keys = CASE_KEYS(film_couette_keys_k);

/* the axisymmetric film's grid (models/dewetting/grid.c reads them; the
 * 3-D film has its own mesh keys and refuses these) */
static const case_key film_axi_grid_keys_k[] = {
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
};
const case_keys film_axi_grid_keys = CASE_KEYS(film_axi_grid_keys_k);

/* the approach (Eq. 2.16) and the defect (Eq. 2.13) */
static const case_key film_motion_keys_k[] = {
    STR("kinematics", "mode", "fhs", "fhs|linear", "substrate motion: Eq. 2.16 (fhs) or constant speed (linear)"),
    NUM("kinematics", "b0", DIM_LENGTH, "0 um", -INF, INF, 0, "gap at the apex at t = 0, b0 of Eq. 2.16 (see README)"),
    NUM("kinematics", "b1", DIM_LENGTH, "0 um", -INF, INF, 0, "final gap at the apex (negative: indentation), b1 of Eq. 2.16"),
    NUM("kinematics", "t_c", DIM_TIME, "0.3 s", 0, INF, LO, "approach time constant t_c (Eq. 2.16)"),
    NUM("kinematics", "h0", DIM_LENGTH, "1 um", 0, INF, LO, "linear mode: gap at t = 0"),
    NUM("kinematics", "V", DIM_VELOCITY, "0 um/s", 0, INF, 0, "linear mode: approach speed"),
    NUM("kinematics", "t_end", DIM_TIME, NULL, 0, INF, LO, "end of the simulated time"),
    NUM("defect", "dh", DIM_LENGTH, "0 nm", 0, INF, 0, "defect height Delta h_d (Eq. 2.13)"),
    NUM("defect", "w_d", DIM_LENGTH, "10 um", 0, INF, LO, "defect width w_d (Eq. 2.13): z_d vanishes at |r - r_d| = w_d, half height at w_d/2"),
    NUM("defect", "r_d", DIM_LENGTH, "0 um", 0, INF, 0, "defect position r_d (Eq. 2.13): in the axisymmetric models a ring of radius r_d, in dewetting_3d the point (r_d, 0) on the mirror plane phi = 0"),
};
const case_keys film_motion_keys = CASE_KEYS(film_motion_keys_k);

/* what the run records and when it stops */
static const case_key film_output_keys_k[] = {
    NUM("output", "r0", DIM_LENGTH, "25 um", 0, INF, LO, "radius r0 at which v_cl is reported (thesis 2.5.1)"),
    STR("output", "stop", "rcs", "rcs|t_end|td|r_stop|pattern|spots", "end the run when r_cl reaches r_cs, at t_end, at the dewetting onset, when r_cl reaches r_stop, (roughness) at r_start + 3 lambda, or (3-D) when spots_stop dry spots besides the defect's have formed"),
    NUM("output", "profile_dt", DIM_TIME, "0 s", 0, INF, 0, "store the full-resolution film profile every profile_dt of simulated time (0 = never; with [roughness]: once r_cl > r_start - lambda)"),
    NUM("output", "r_stop", DIM_LENGTH, "50 um", 0, INF, LO, "stop = r_stop: contact-line radius that ends the run"),
    INT("output", "spots_stop", "2", 1, 100000, 0, "stop = spots (3-D models): the number of dry spots besides the defect's, at once, that ends the run (or t_end first)"),
    NUM("output", "checkpoint_s", DIM_TIME, "10 s", 0, INF, LO, "wall time between checkpoints of run.h5"),
    STR("output", "reference", "-", NULL, "3-D models: the results directory of the axisymmetric run (model A, its run.h5 and summary.json) that the summary compares with, relative to the working directory (- = none)"),
    INT("output", "getdp_checks", "3", 0, 100, 0, "output times at which getdp re-solves the full elastic field"),
};
const case_keys film_output_keys = CASE_KEYS(film_output_keys_k);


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

/* the matrix-free Newton-Krylov solve's own keys (film/mfnk.h; models dewetting_3d, thread) */
static const case_key film_mf_keys_k[] = {
    STR("solver", "near_lu", "auto", "auto|mumps|superlu", "the LU of the matrix-free solve's near-field preconditioner: auto = SuperLU where the film has P = 0 nodes (every 3-D run), MUMPS elsewhere; mumps = MUMPS there too, with 200% more workspace (ICNTL(14)) for its delayed pivots (axi3d at r_cl = 14.5 um: 2x fewer seconds a step and 2x longer steps than SuperLU, README); PETSC_OPTIONS=-near_pc_factor_mat_solver_type overrides it"),
    NUM("solver", "newton_inc", DIM_NONE, "0", 0, 1, 0, "the matrix-free solve's increment test: Newton has also converged after two full steps in a row that contract (ratio rho < 0.5) when the error they leave, dh rho / (1 - rho) with dh the last step's largest change of an h, is below this fraction of atol_h (the time integrator's own tolerance; README, Choices); 0 = off, ||F|| alone decides: the volume is then kept to round-off (d3_band's balance 9e-14; 1.2e-10 with 1e-2, whose (5, 4) edge steps took 15% fewer Newton iterations)"),
};
const case_keys film_mf_keys = CASE_KEYS(film_mf_keys_k);

void film_mf_case_read(const case_t *c, filmts_opts *o) {
  const char *s = case_str(c, "solver", "near_lu");
  o->near_lu = !strcmp(s, "mumps") ? FILMTS_LU_MUMPS : !strcmp(s, "superlu") ? FILMTS_LU_SUPERLU : FILMTS_LU_AUTO;
  o->newton_inc = case_num(c, "solver", "newton_inc");
}

void film_case_read(const case_t *c, double P_ref, film_phys *ph, filmts_opts *o) {
  *ph = (film_phys){.eta = case_num(c, "film", "eta"),
                    .S = case_num(c, "disjoining", "S"),
                    .hstar = case_num(c, "disjoining", "h_star"),
                    .n = case_int(c, "disjoining", "n"),
                    .m = case_int(c, "disjoining", "m"),
                    .gap_mode = strcmp(case_str(c, "kinematics", "mode"), "linear") ? GAP_FHS : GAP_LINEAR,
                    .b0 = case_num(c, "kinematics", "b0"),
                    .b1 = case_num(c, "kinematics", "b1"),
                    .t_c = case_num(c, "kinematics", "t_c"),
                    .h0 = case_num(c, "kinematics", "h0"),
                    .V = case_num(c, "kinematics", "V"),
                    .P_ref = P_ref};
  film_phys_init(ph);
  *o = (filmts_opts){.t0 = 0,
                     .t_end = case_num(c, "kinematics", "t_end"),
                     .dt0 = case_num(c, "solver", "dt0"),
                     .dt_min = case_num(c, "solver", "dt_min"),
                     .dt_max = case_num(c, "solver", "dt_max"),
                     .rtol = case_num(c, "solver", "rtol"),
                     .atol_h = case_num(c, "solver", "atol_h"),
                     .snes_rtol = case_num(c, "solver", "snes_rtol"),
                     .snes_atol = case_num(c, "solver", "snes_atol"),
                     .snes_stol = case_num(c, "solver", "snes_stol"),
                     .max_steps = case_int(c, "solver", "max_steps"),
                     .lag_jacobian = case_int(c, "solver", "lag_jacobian"),
                     .pc_keep_its = case_int(c, "solver", "pc_keep_its"),
                     .krylov_rtol = case_num(c, "solver", "krylov_rtol"),
                     .newton_keep = case_num(c, "solver", "newton_keep"),
                     .scheme = strcmp(case_str(c, "solver", "scheme"), "beuler") ? FILMTS_BDF2 : FILMTS_BEULER};
}

int film_check_exponents(const case_t *c, char *err, size_t len) {
  const case_value *n = case_get(c, "disjoining", "n"), *m = case_get(c, "disjoining", "m");
  if (n->num > m->num) return 0;
  snprintf(err, len, "%s:%d: [disjoining] n: nonphysical value: Eq. 2.9 needs n > m, got n = %g, m = %g", c->path,
           n->line, n->num, m->num);
  return -1;
}

int film_check_edge(const case_t *c, char *err, size_t len) {
  const case_value *ro = case_get(c, "film", "R_out"), *rf = case_get(c, "mesh", "r_fine");
  if (ro->num <= rf->num) return 0;
  const case_value *at = ro->line ? ro : rf;
  snprintf(err, len, "%s:%d: [%s] %s: the film edge R_out = %g must lie in the finely meshed region r_fine = %g (SI)",
           c->path, at->line, at->key->section, at->key->key, ro->num, rf->num);
  return -1;
}
