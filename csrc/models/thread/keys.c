/* keys.c -- the case keys of model thread: [thread] (the thread, its box,
 * the solid under it, the grid), and the checks that refuse the shared
 * keys the thread has no use for, with file, line and key. */
#include <stdio.h>
#include <string.h>

#include "base/case_keys.h"
#include "film/keys.h"
#include "models/thread/thread.h"
#include "solid/keys.h"
#include "tools/interfero.h"

static const case_key thread_keys_k[] = {
    NUM("thread", "half_width", DIM_LENGTH, NULL, 0, INF, LO, "half-width w of the initial thread (its axis is the mirror plane x = 0)"),
    NUM("thread", "height", DIM_LENGTH, "0 nm", 0, INF, 0, "height h_t of the initial thread's elliptical cross-section (0 = the tunnel crack's Griffith opening sqrt(8 |S| w / (pi E*)), ../shared/MODELS-3D.md G.1)"),
    NUM("thread", "pressure", DIM_PRESSURE, "100 kPa", 0, INF, LO, "mean contact pressure p_inf that presses the solid onto the flat (load control: the gap is set from it)"),
    NUM("thread", "layer", DIM_LENGTH, "0 mm", 0, INF, 0, "thickness H of the elastic layer on a rigid base (0 = a half-space)"),
    NUM("thread", "Lx", DIM_LENGTH, "0 um", 0, INF, 0, "the box across the thread, from its axis to the next mirror plane (0 = 4 w)"),
    NUM("thread", "Ly", DIM_LENGTH, "0 um", 0, INF, 0, "the period along the thread (0 = 40 w)"),
    NUM("thread", "spacing", DIM_LENGTH, "0 nm", 0, INF, 0, "grid spacing (0 = cl_resolution l, l the cohesive zone (pi/8) E* |S| / Pi_max^2; coarser than l/2 gets a warning that names l)"),
    NUM("thread", "cl_resolution", DIM_NONE, "0.5", 0, 10, LO, "spacing = 0: the grid spacing in units of the cohesive zone l (at 1 the w = 0.5 um thread's wavelength is 14% shorter and its breakup 27% earlier than at l/2, which l/4 moves by -1.6% and -3.5%: README, \"Thread breakup\")"),
    NUM("thread", "perturbation", DIM_NONE, "0.02", 0, 0.5, 0, "rms relative perturbation of the thread's edges (modes of random phase)"),
    INT("thread", "modes", "0", 0, 100000, 0, "perturbed modes m = 1 .. modes of the period (0 = Ly / w: wavelengths down to w)"),
    INT("thread", "seed", "1", 0, 2147483647, 0, "seed of the perturbation's phases (erand48)"),
    STR("thread", "stop", "round", "round|t_end", "end the run at t_end, or (round) once the thread has broken and every droplet's footprint has an aspect ratio <= round_aspect"),
    NUM("thread", "round_aspect", DIM_NONE, "1.1", 1, INF, 0, "stop = round: the aspect ratio sqrt(I_max / I_min) of the footprints' second moments that counts as round"),
};
const case_keys thread_keys = CASE_KEYS(thread_keys_k);

static int thread_validate(const case_t *c, char *err, size_t len) {
  static const char *const kin[] = {"mode", "b0", "b1", "t_c", "h0", "V"}, *const def[] = {"dh", "w_d", "r_d"},
                           *const out[] = {"r0", "stop", "r_stop", "reference", "getdp_checks"};
  if (case_refuse_all(c, "kinematics", kin, sizeof kin / sizeof kin[0],
                      "the solid is pressed by [thread] pressure; only t_end is read", err, len) ||
      case_refuse_all(c, "defect", def, sizeof def / sizeof def[0], "the thread is perturbed by [thread] perturbation",
                      err, len) ||
      case_refuse_all(c, "output", out, sizeof out / sizeof out[0], "the thread's stop is [thread] stop", err, len) ||
      case_refuse(c, "film", "R_out", "the film fills a periodic box ([thread] Lx, Ly)", err, len) ||
      case_refuse(c, "film", "elastic", "the solid is [thread] layer", err, len) ||
      case_refuse(c, "solver", "linear", "the thread's solve is matrix-free Newton-Krylov", err, len) ||
      film_check_exponents(c, err, len))
    return -1;
  const case_value *w = case_get(c, "thread", "half_width"), *Lx = case_get(c, "thread", "Lx");
  if (Lx->num > 0 && w->num >= Lx->num) {
    snprintf(err, len, "%s:%d: [thread] half_width: %g um must be smaller than the box across the thread, Lx = %g um",
             c->path, w->line, w->num * 1e6, Lx->num * 1e6);
    return -1;
  }
  const case_value *S = case_get(c, "disjoining", "S");
  if (!(S->num > 0)) {
    snprintf(err, len, "%s:%d: [disjoining] S: the thread needs |S| > 0 (its dry film and its contact lines)",
             c->path, S->line);
    return -1;
  }
  return 0;
}

static const case_keys *const thread_tables[] = {&solid_material_keys, &film_keys,        &film_motion_keys,
                                                 &film_solver_keys,    &film_mf_keys,     &film_output_keys, &thread_keys,
                                                 &interfero_keys,      NULL};
const wetad_model model_thread = {
    {"thread", "material|film|disjoining|kinematics|defect|solver|output|thread|optics",
     "breakup of a liquid thread between a soft solid and a rigid flat (thesis 6.1, Fig 6.2)", thread_validate,
     thread_tables},
    model_thread_run};
