/* case_schema.c -- every key a case file may hold, and the models.
 *
 * Symbols and equation numbers are those of the thesis (M. Chudak, Dynamics
 * of wet adhesion at soft interfaces, TU Eindhoven 2020).  Defaults are the
 * toolkit's; a key without default is required when its section is used.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "case.h"

#define INF HUGE_VAL
#define NUM(sec, key, dim, def, lo, hi, fl, help) {sec, key, CASE_NUM, &dim, def, lo, hi, fl, NULL, help}
#define INT(sec, key, def, lo, hi, fl, help) {sec, key, CASE_INT, &DIM_NONE, def, lo, hi, fl, NULL, help}
#define STR(sec, key, def, choices, help) {sec, key, CASE_STR, &DIM_NONE, def, 0, 0, 0, choices, help}

enum { G = CASE_TO_GMSH, D = CASE_TO_GETDP, LO = CASE_LO_OPEN, HI = CASE_HI_OPEN };

const case_key case_schema[] = {
    STR("case", "model", NULL, "hertz_axi|dewetting_axi|electroadhesion|pillar_cell", "model run by `wetad run`"),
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
    NUM("film", "R_out", DIM_LENGTH, "350 um", 0, INF, LO, "outer edge of the film, P_f = 0 there (Eq. 2.19)"),
    STR("film", "elastic", "on", "on|off", "elastic hemisphere (off: rigid sphere, for tests)"),
    NUM("film", "dr", DIM_LENGTH, "1 um", 0, INF, LO, "film grid spacing away from the contact line"),
    NUM("film", "dr_cl", DIM_LENGTH, "0.1 um", 0, INF, LO, "film grid spacing in the window at the contact line"),
    NUM("film", "cl_window", DIM_LENGTH, "3 um", 0, INF, LO, "half-width of the fine window around every contact line"),
    NUM("film", "thin_window", DIM_NONE, "10", 1.5, INF, LO, "a wet film thinner than this many h* gets a fine window of cl_window too, where a dry spot may nucleate (fig2_10's (4,3) and (5,4) runs: 3, so that their fine contact-line grid does not cover the whole ~45 nm contact film)"),
    NUM("film", "dr_watch", DIM_LENGTH, "0 um", 0, INF, 0, "film spacing in the nucleation-watch windows (thin_window, pinch_window) away from the contact lines, the spacing growing from dr_cl over a margin round each contact-line window (0 = dr_cl; soft_dewetting: 0.1 um with dr_cl = 4 nm)"),
    NUM("film", "pinch_window", DIM_NONE, "0", 0, INF, 0, "also refine (window of cl_window) where a film thinner than 100 h* changes by more than this fraction between neighbouring nodes (0 = off; soft_dewetting: 0.3)"),
    NUM("film", "grid_growth", DIM_NONE, "1.15", 1, 3, LO, "spacing growth per node out of the window"),

    NUM("disjoining", "S", DIM_TENSION, NULL, 0, INF, 0, "amplitude |S_Pi| of the disjoining pressure (Eq. 2.10)"),
    NUM("disjoining", "h_star", DIM_LENGTH, NULL, 0, INF, LO, "length scale h* of the disjoining pressure (Eq. 2.9)"),
    INT("disjoining", "n", NULL, 2, 100, 0, "repulsive exponent n of Eq. 2.9 (n > m)"),
    INT("disjoining", "m", NULL, 2, 100, 0, "attractive exponent m of Eq. 2.9 (m >= 2)"),

    STR("kinematics", "mode", "fhs", "fhs|linear", "substrate motion: Eq. 2.16 (fhs) or constant speed (linear)"),
    NUM("kinematics", "b0", DIM_LENGTH, "0 um", -INF, INF, 0, "gap at the apex at t = 0, b0 of Eq. 2.16 (see README)"),
    NUM("kinematics", "b1", DIM_LENGTH, "0 um", -INF, INF, 0, "final gap at the apex (negative: indentation), b1 of Eq. 2.16"),
    NUM("kinematics", "t_c", DIM_TIME, "0.3 s", 0, INF, LO, "approach time constant t_c (Eq. 2.16)"),
    NUM("kinematics", "h0", DIM_LENGTH, "1 um", 0, INF, LO, "linear mode: gap at t = 0"),
    NUM("kinematics", "V", DIM_VELOCITY, "0 um/s", 0, INF, 0, "linear mode: approach speed"),
    NUM("kinematics", "t_end", DIM_TIME, NULL, 0, INF, LO, "end of the simulated time"),

    NUM("defect", "dh", DIM_LENGTH, "0 nm", 0, INF, 0, "defect height Delta h_d (Eq. 2.13)"),
    NUM("defect", "w_d", DIM_LENGTH, "10 um", 0, INF, LO, "defect width w_d (Eq. 2.13): z_d vanishes at |r - r_d| = w_d, half height at w_d/2"),
    NUM("defect", "r_d", DIM_LENGTH, "0 um", 0, INF, 0, "defect position r_d (Eq. 2.13)"),

    STR("substrate", "model", "rigid", "rigid|elastic", "substrate under the film: rigid flat, or an elastomer layer on a rigid support (thesis Fig 2.14)"),
    NUM("substrate", "Y_sub", DIM_PRESSURE, "0 Pa", 0, INF, D, "elastic substrate: Young's modulus of the layer (required when model = elastic)"),
    NUM("substrate", "nu_sub", DIM_NONE, "0.49", -1, 0.5, D | LO | HI, "elastic substrate: Poisson's ratio of the layer"),
    NUM("substrate", "H_sub", DIM_LENGTH, "250 um", 0, INF, G | LO, "elastic substrate: layer thickness (the experiments' flat layer: 200-300 um, thesis 2.3)"),
    NUM("substrate", "R_sub", DIM_LENGTH, "4 mm", 0, INF, G | LO, "elastic substrate: layer radius (side free)"),

    NUM("roughness", "A", DIM_LENGTH, "0 nm", 0, INF, 0, "amplitude A of the sinusoidal substrate profile (thesis 3.6.1; 0 = flat)"),
    NUM("roughness", "lambda", DIM_LENGTH, "3 um", 0, INF, LO, "wavelength lambda of the profile"),
    NUM("roughness", "r_start", DIM_LENGTH, "30 um", 0, INF, 0, "radius where the pattern starts (r0 of thesis 3.6.1)"),
    INT("roughness", "periods", "4", 1, 1000, 0, "number of wavelengths of the pattern: z = A sin(2 pi (r - r_start) / lambda)"),
    NUM("roughness", "dr", DIM_LENGTH, "0 um", 0, INF, 0, "film spacing over the pattern [r_start - cl_window, its end + cl_window] away from the contact-line and watch windows, the spacing growing from theirs over a margin (0 = dr_cl all along; fig3_12: lambda / 40, at least dr_cl)"),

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
    INT("solver", "lag_jacobian", "2", 1, 10, 0, "Newton: rebuild the Jacobian every k-th iteration (1 = every one)"),

    NUM("output", "r0", DIM_LENGTH, "25 um", 0, INF, LO, "radius r0 at which v_cl is reported (thesis 2.5.1)"),
    STR("output", "stop", "rcs", "rcs|t_end|td|r_stop|pattern", "end the run when r_cl reaches r_cs, at t_end, at the dewetting onset, when r_cl reaches r_stop, or (roughness) r_start + 3 lambda"),
    NUM("output", "profile_dt", DIM_TIME, "0 s", 0, INF, 0, "store the full-resolution film profile every profile_dt of simulated time (0 = never; with [roughness]: once r_cl > r_start - lambda)"),
    NUM("output", "r_stop", DIM_LENGTH, "50 um", 0, INF, LO, "stop = r_stop: contact-line radius that ends the run"),
    NUM("output", "checkpoint_s", DIM_TIME, "10 s", 0, INF, LO, "wall time between checkpoints of run.h5"),
    INT("output", "getdp_checks", "3", 0, 100, 0, "output times at which getdp re-solves the full elastic field"),

    /* electroadhesion (thesis ch. 5, Table 5.1 defaults) */
    NUM("domain", "x_m", DIM_LENGTH, "20 mm", 0, INF, G | LO, "quarter domain width (thesis 5.4.6)"),
    NUM("domain", "y_m", DIM_LENGTH, "20 mm", 0, INF, G | LO, "quarter domain length"),
    NUM("domain", "z_m", DIM_LENGTH, "40 mm", 0, INF, G | LO, "domain height (ceramic bottom to top)"),
    NUM("layers", "h_c", DIM_LENGTH, "3 mm", 0, INF, G | LO, "ceramic substrate thickness h_c"),
    NUM("layers", "h_e", DIM_LENGTH, "55 um", 0, INF, G | LO, "elastomer thickness h_e"),
    NUM("layers", "h_p", DIM_LENGTH, "7 um", 0, INF, G | LO, "pillar height h_p (effective-medium layer)"),
    NUM("layers", "r_p", DIM_LENGTH, "3.5 um", 0, INF, LO, "pillar radius r_p (filling ratio phi)"),
    NUM("layers", "d_p", DIM_LENGTH, "14 um", 0, INF, LO, "pillar spacing d_p (hexagonal: phi = pi sqrt(3)/6 (2 r_p/d_p)^2)"),
    NUM("lens", "R_L", DIM_LENGTH, "15.5 mm", 0, INF, G | LO, "lens radius of curvature R_L"),
    NUM("lens", "a_L", DIM_LENGTH, "8 mm", 0, INF, G | LO, "lens radius a_L (diameter 2 a_L)"),
    NUM("lens", "h_L", DIM_LENGTH, "4 mm", 0, INF, G | LO, "lens thickness h_L"),
    NUM("lens", "delta", DIM_LENGTH, "1 um", 0, INF, G | LO, "gap delta between the lens apex and the pillar tops"),
    INT("electrodes", "n_el", "16", 2, 1000, G, "number of stripe electrodes n (even; n/2 in the quarter)"),
    NUM("electrodes", "a_el", DIM_LENGTH, "110 um", 0, INF, G | LO, "electrode half-width a"),
    NUM("electrodes", "b_el", DIM_LENGTH, "190 um", 0, INF, G | LO, "electrode half-period b"),
    NUM("electrodes", "V0", DIM_VOLTAGE, "2 kV", 0, INF, D, "applied voltage V0: stripes at +V0/2 and -V0/2 (neighbours differ by V0)"),
    NUM("permittivity", "eps_c", DIM_NONE, "10", 0, INF, D | LO, "ceramic relative permittivity"),
    NUM("permittivity", "eps_e", DIM_NONE, "2.5", 0, INF, D | LO, "elastomer relative permittivity"),
    NUM("permittivity", "eps_L", DIM_NONE, "5", 0, INF, D | LO, "lens relative permittivity"),
    NUM("permittivity", "eps_air", DIM_NONE, "1", 0, INF, D | LO, "air relative permittivity"),
    STR("conduction", "model", "electrostatic", "electrostatic|conduction|field", "Eq. 5.1 insulators; Eq. 5.3 constant conductivities (+ Eq. 5.4 surface); Eq. 5.5 field-dependent air"),
    NUM("conduction", "sig_c", DIM_CONDUCTIVITY, "100 fS/m", 0, INF, D | LO, "ceramic conductivity"),
    NUM("conduction", "sig_e", DIM_CONDUCTIVITY, "25 fS/m", 0, INF, D | LO, "elastomer conductivity"),
    NUM("conduction", "sig_L", DIM_CONDUCTIVITY, "1 pS/m", 0, INF, D | LO, "lens bulk conductivity"),
    NUM("conduction", "sig_air", DIM_CONDUCTIVITY, "4 fS/m", 0, INF, D | LO, "air conductivity at zero field sigma_0"),
    NUM("conduction", "sig_s", DIM_CONDUCTANCE, "0 S", 0, INF, D, "lens surface conductivity sigma_s (Eq. 5.4; 0 = off)"),
    NUM("conduction", "E_c", DIM_EFIELD, "3 MV/m", 0, INF, D, "Eq. 5.5 threshold field E_c"),
    NUM("conduction", "s_L", DIM_INV_EFIELD, "1 um/V", 0, INF, D, "Eq. 5.5 slope s_L"),
    NUM("conduction", "E_0", DIM_EFIELD, "0.1 MV/m", 0, INF, D | LO, "Eq. 5.5 transition width E_0"),
    NUM("conduction", "tol", DIM_NONE, "1e-5", 0, 1, LO, "field model: Newton tolerance on the relative increment"),
    NUM("conduction", "relax", DIM_NONE, "1", 0, 1, LO, "field model: Newton relaxation (1 = full steps)"),
    NUM("emesh", "lc_edge", DIM_LENGTH, "3 um", 0, INF, G | LO, "element size at the electrode edges"),
    NUM("emesh", "lc_gap", DIM_LENGTH, "4 um", 0, INF, G | LO, "element size on the lens at its apex"),
    NUM("emesh", "lc_far", DIM_LENGTH, "2.5 mm", 0, INF, G | LO, "largest element size"),
    NUM("emesh", "grow", DIM_NONE, "0.3", 0, 10, G | LO, "element size growth per unit distance"),
    INT("emesh", "FE_Order", "1", 1, 2, D, "finite element order of the potential (1 or 2)"),
    INT("emesh", "n_sample", "400", 10, 100000, G, "sampling points per electrode edge of gmsh's distance field (its cost)"),
    INT("eoutput", "energy_check", "1", 0, 1, 0, "electrostatic model: also the force dW/d(delta) from two solves on morphed meshes"),
    NUM("eoutput", "d_delta", DIM_LENGTH, "0.2 um", 0, INF, LO, "gap change of the energy route"),
    INT("eoutput", "fields", "0", 0, 1, 0, "write the whole fields (potential, field, eps_r, sigma) for ParaView (scripts/electro_xdmf.py)"),
    NUM("cell", "d_p", DIM_LENGTH, "17 um", 0, INF, G | LO, "pillar array period d_p (square array)"),
    NUM("cell", "r_p", DIM_LENGTH, "3.5 um", 0, INF, G | LO, "pillar radius r_p"),
    NUM("cell", "h_p", DIM_LENGTH, "1 um", 0, INF, D | LO, "pillar height h_p (the base plane lies h_p above the pillar tops)"),
    NUM("cell", "H", DIM_LENGTH, NULL, 0, INF, G | LO, "elastomer layer thickness H (H >> d_p; rigid support below)"),
    STR("load", "model", "free", "free|contact", "1: traction-free surface between the pillars; 2: frictionless penalty contact with the base plane (Eq. 4.5)"),
    NUM("load", "p_av", DIM_PRESSURE, "20 kPa", 0, INF, LO, "free model (linear): the average pressure p_av = F_p / d_p^2 the results are scaled to"),
    NUM("load", "delta", DIM_LENGTH, "1 um", 0, INF, LO, "contact model: final punch indentation delta"),
    NUM("load", "delta_over_delta1", DIM_NONE, "0", 0, INF, 0, "contact model: if > 0, the final indentation in units of delta1, the indentation of first contact at beta (from a free solve first); overrides delta"),
    INT("load", "steps", "20", 1, 100000, 0, "contact model: load steps from 0 to delta"),
    NUM("contact", "C_f", DIM_PENALTY, "1e17 Pa/m^1.5", 0, INF, D | LO, "contact stiffness C_f of Eq. 4.5"),
    NUM("contact", "tol", DIM_NONE, "1e-9", 0, 1, LO, "Newton tolerance on |dx| / |x| per load step"),
    INT("contact", "max_newton", "30", 1, 1000, 0, "Newton iterations per load step before it is retried with half the increment"),
    INT("contact", "max_cut", "10", 0, 50, 0, "halvings of a load step before the run stops"),
    NUM("pmesh", "lc_edge", DIM_LENGTH, "0.1 um", 0, INF, G | LO, "element size at the pillar-top edge r = r_p"),
    NUM("pmesh", "lc_surf", DIM_LENGTH, "0.5 um", 0, INF, G | LO, "largest element size on the surface z = 0"),
    NUM("pmesh", "lc_far", DIM_LENGTH, "20 um", 0, INF, G | LO, "largest element size"),
    NUM("pmesh", "grow", DIM_NONE, "0.3", 0, 10, G | LO, "element size growth per unit distance"),
    INT("pmesh", "n_sample", "200", 10, 100000, G, "sampling points of the edge for gmsh's distance field"),
    INT("pmesh", "FE_Order", "2", 1, 2, D, "finite element order of the displacement (1 or 2; 2 for nu near 0.5)"),
    INT("poutput", "fields", "0", 0, 1, 0, "write the displacement and contact pressure of every step for ParaView"),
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
  const case_value *ro = case_get(c, "film", "R_out"), *rf = case_get(c, "mesh", "r_fine");
  if (ro->num > rf->num) {
    const case_value *at = ro->line ? ro : rf;
    snprintf(err, len, "%s:%d: [%s] %s: the film edge R_out = %g must lie in the finely meshed "
             "region r_fine = %g (SI)", c->path, at->line, at->key->section, at->key->key,
             ro->num, rf->num);
    return -1;
  }
  if (!(n->num > m->num)) {
    snprintf(err, len, "%s:%d: [disjoining] n: nonphysical value: Eq. 2.9 needs n > m, got n = %g, m = %g",
             c->path, n->line, n->num, m->num);
    return -1;
  }
  const case_value *sm = case_get(c, "substrate", "model"), *ys = case_get(c, "substrate", "Y_sub");
  if (!strcmp(sm->str, "elastic")) {
    if (!(ys->num > 0)) {
      snprintf(err, len, "%s:%d: [substrate] Y_sub: %s (model = elastic needs the layer's Young's modulus)",
               c->path, ys->line ? ys->line : sm->line, ys->line ? "nonphysical value: must be > 0" : "missing required key");
      return -1;
    }
    if (check_less(c, "film", "R_out", "substrate", "R_sub", err, len)) return -1;
    if (check_less(c, "mesh", "lc_fine", "substrate", "H_sub", err, len)) return -1;
  }
  const case_value *dw = case_get(c, "film", "dr_watch"), *dcl = case_get(c, "film", "dr_cl");
  if (dw->num > 0 && dw->num < dcl->num) {
    snprintf(err, len, "%s:%d: [film] dr_watch: the nucleation watch's spacing %g must not be finer than "
             "dr_cl = %g (0 = dr_cl) (SI)", c->path, dw->line, dw->num, dcl->num);
    return -1;
  }
  const case_value *A = case_get(c, "roughness", "A");
  if (A->num > 0) {
    const case_value *rs = case_get(c, "roughness", "r_start"), *la = case_get(c, "roughness", "lambda");
    double end = rs->num + case_num(c, "roughness", "periods") * la->num;
    if (!(end < ro->num)) {
      snprintf(err, len, "%s:%d: [roughness] r_start: the pattern r_start + periods lambda = %g must end inside "
               "the film R_out = %g (SI)", c->path, rs->line ? rs->line : A->line, end, ro->num);
      return -1;
    }
    const case_value *dc = case_get(c, "film", "dr_cl"), *dp = case_get(c, "roughness", "dr");
    if (dp->num > 0 && dp->num < dc->num) {
      snprintf(err, len, "%s:%d: [roughness] dr: the pattern's spacing %g must not be finer than dr_cl = %g "
               "(0 = dr_cl) (SI)", c->path, dp->line, dp->num, dc->num);
      return -1;
    }
    double sp = dp->num > 0 ? dp->num : dc->num;
    if (!(10 * sp <= la->num)) {
      snprintf(err, len, "%s:%d: [roughness] %s: the film grid over the pattern (%s = %g) must resolve "
               "the wavelength lambda = %g with at least 10 nodes (SI)", c->path,
               dp->num > 0 ? dp->line : la->line ? la->line : A->line, dp->num > 0 ? "dr" : "lambda",
               dp->num > 0 ? "[roughness] dr" : "dr_cl", sp, la->num);
      return -1;
    }
  }
  return 0;
}

static int validate_electro(const case_t *c, char *err, size_t len) {
  const case_value *n = case_get(c, "electrodes", "n_el");
  if ((long)n->num % 2) {
    snprintf(err, len, "%s:%d: [electrodes] n_el: nonphysical value: the quarter domain holds n/2 "
             "stripes, n must be even (got %g)", c->path, n->line, n->num);
    return -1;
  }
  if (check_less(c, "electrodes", "a_el", "electrodes", "b_el", err, len)) return -1;
  if (check_less(c, "lens", "a_L", "lens", "R_L", err, len)) return -1;
  if (check_less(c, "layers", "r_p", "layers", "d_p", err, len)) return -1;
  return 0;
}

static int validate_pillar(const case_t *c, char *err, size_t len) {
  const case_value *r = case_get(c, "cell", "r_p"), *d = case_get(c, "cell", "d_p");
  if (!(2 * r->num < d->num)) {
    const case_value *at = r->line ? r : d;
    snprintf(err, len, "%s:%d: [cell] %s: nonphysical value: neighbouring pillars overlap (2 r_p = %g "
             "must be smaller than d_p = %g)", c->path, at->line, at->key->key, 2 * r->num, d->num);
    return -1;
  }
  if (check_less(c, "pmesh", "lc_edge", "cell", "r_p", err, len)) return -1;
  return 0;
}

const case_model case_models[] = {
    {"hertz_axi", "geometry|material|mesh|hertz",
     "elastic surface operator of the hemisphere, checked against Hertz", validate_hertz},
    {"dewetting_axi", "geometry|material|mesh|film|disjoining|kinematics|defect|substrate|roughness|solver|output",
     "axisymmetric soft-EHL dewetting (thesis 2.2.7)", validate_dewetting},
    {"electroadhesion", "domain|layers|lens|electrodes|permittivity|conduction|emesh|eoutput",
     "lens above interdigitated electrodes, Maxwell-stress force (thesis ch. 5)", validate_electro},
    {"pillar_cell", "material|cell|load|contact|pmesh|poutput",
     "one eighth of a pillar-array unit cell pressed into a soft layer (thesis 4.3.2)", validate_pillar},
};
const size_t case_models_len = sizeof case_models / sizeof case_models[0];
