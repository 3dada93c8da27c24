/* keys.c -- the case keys of model dewetting_3d: [film_mesh] (the film's
 * triangle mesh of the contact plane, geo/film_sector.geo), and the checks
 * of a 3-D case: the axisymmetric grid keys and the outputs the 3-D model
 * does not have are refused with file, line and key (base/case.h
 * case_refuse). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "base/case_keys.h"
#include "film/keys.h"
#include "tools/interfero.h"
#include "models/dewet3d/dewet3d.h"
#include "solid/keys.h"

static const case_key dewet3d_mesh_keys_k[] = {
    NUM("film_mesh", "phi0", DIM_NONE, "90", 0, 360, LO, "sector angle of the film [deg]: 45, 90, 180 or 360; mirror planes (no normal flux, Eq. 2.11) at phi = 0 and phi0"),
    NUM("film_mesh", "lc_line", DIM_LENGTH, "0 um", 0, INF, 0, "triangle size where the contact line runs, r < r_line (0 = cl_resolution l, l the cohesive zone (pi/8) E* |S| / Pi_max^2, coarser than l warned; with line_band = on the nucleation mesh: 0 = 6 l, coarser than 13 l warned)"),
    NUM("film_mesh", "cl_resolution", DIM_NONE, "0.5", 0, 10, LO, "lc_line = 0: the line's triangle size in units of the cohesive zone l"),
    NUM("film_mesh", "r_line", DIM_LENGTH, "0 um", 0, INF, 0, "radius of the region at lc_line round the apex (0 = 1.2 r_stop with stop = r_stop, else 15 um; with line_band = on the larger of 100 l and w_d / 2)"),
    NUM("film_mesh", "lc_far", DIM_LENGTH, "8 um", 0, INF, LO, "triangle size at the film edge R_out"),
    NUM("film_mesh", "r_rim", DIM_LENGTH, "0 um", 0, INF, 0, "centre of the rim band, where the contact spot's edge pinches (0 = the Hertz radius sqrt(R_L |b1|) of the final indentation; with b1 >= 0 no band)"),
    NUM("film_mesh", "w_rim", DIM_LENGTH, "0 um", 0, INF, 0, "half-width of the rim band (0 = r_rim / 10)"),
    NUM("film_mesh", "lc_rim", DIM_LENGTH, "0 um", 0, INF, 0, "triangle size in the rim band (0 = r_rim / 125: 2 um for fig2_9's 250 um contact)"),
    STR("film_mesh", "line_band", "off", "on|off", "the mesh follows the contact line: a band of layers offset along the line's normal, fine across it and coarse along it, rebuilt (gmsh for the rest, the film transferred conservatively, the operator rebuilt) whenever the line leaves the middle of the band's core (README, \"The line-following mesh\")"),
    STR("film_mesh", "band_transfer", "fv", "fv|cells", "the film's transfer at a remesh: fv, second order (the P1 field with the old cells' means, averaged over the new cells: film/remap.h film_remap_fv), or cells, first order (the old cells' constant values); both conserve the volume exactly (README, \"The line-following mesh\")"),
    STR("film_mesh", "band_comove", "off", "on|off", "with line_band = on: between remeshes the band's nodes move with the line (each rung's line shifted along its normal to where the line is predicted at the step's end; the core rigid, the layers beyond it stretched or squeezed, the seam with gmsh's triangles fixed), so that the line stays at the core's middle instead of crossing its layers; remeshed when a rung has moved 0.3 of the blend it squeezes or 0.6 of the one it stretches, or neighbouring rungs differ by more than one core spacing (README, \"The co-moving band\"); needs couette = off"),
    STR("film_mesh", "band_line", "rays", "rays|curve", "with line_band = on: the line the bands are built round: rays, its radius along rays from the defect (a spot star-shaped about it), or curve, the defect's spot's line as a curve (the level set's segments chained: the smallest curve round the defect, else the nearest one; a crescent along the perimeter, issue 20), from the first band on, which starts when the curve's equivalent radius 2 A / L reaches band_start (README, \"Model B\"); curve needs band_comove = off"),
    NUM("film_mesh", "band_delta", DIM_LENGTH, "0 nm", 0, INF, 0, "the band's spacing across the line (0 = cl_resolution l; coarser than l gets a warning that names l)"),
    NUM("film_mesh", "band_core", DIM_LENGTH, "0 um", 0, INF, 0, "half-width of the band's uniform core on either side of the line (0 = 25 l, the axisymmetric co-moving window; inward no more than half the dry spot's radius)"),
    NUM("film_mesh", "band_dt", DIM_LENGTH, "0 um", 0, INF, 0, "the band's largest spacing along the line, and where its layers stop growing (0 = 25 l)"),
    NUM("film_mesh", "band_angle", DIM_NONE, "3", 0.1, 30, LO, "the band's spacing along the line is at most this angle [deg] of the dry spot's smallest radius"),
    NUM("film_mesh", "band_grow", DIM_NONE, "1.25", 1.01, 2, LO, "growth ratio of the band's layers beyond its core"),
    NUM("film_mesh", "band_start", DIM_LENGTH, "0 um", 0, INF, 0, "the dry spot's smallest radius at which the band starts (0 = 2 lc_line: the line resolved by the case's mesh)"),
};
const case_keys dewet3d_mesh_keys = CASE_KEYS(dewet3d_mesh_keys_k);

static int dewet3d_validate(const case_t *c, char *err, size_t len) {
  if (solid_validate_mesh(c, err, len)) return -1;
  static const char *const grid[] = {"dr", "dr_cl", "cl_window", "cl_resolution", "thin_window", "dr_watch",
                                     "pinch_window", "grid_growth", "motion", "comove_strain"};
  if (case_refuse_all(c, "film", grid, sizeof grid / sizeof grid[0],
                      "the axisymmetric film grid; the 3-D film's spacings are in [film_mesh]", err, len) ||
      case_refuse(c, "output", "r0", "v_cl(r0) is the axisymmetric model's", err, len) ||
      case_refuse(c, "solver", "linear", "the 3-D film's solve is matrix-free Newton-Krylov", err, len))
    return -1;
  const case_value *g = case_get(c, "output", "getdp_checks");
  if (g->line > 0 && g->num > 0) {
    snprintf(err, len, "%s:%d: [output] getdp_checks: the 3-D model has no getdp cross-check yet (set 0)", c->path,
             g->line);
    return -1;
  }
  const case_value *st = case_get(c, "output", "stop");
  if (st->line > 0 && strcmp(st->str, "r_stop") && strcmp(st->str, "td") && strcmp(st->str, "t_end") &&
      strcmp(st->str, "spots")) {
    snprintf(err, len, "%s:%d: [output] stop: '%s' is not one of r_stop|td|t_end|spots (the 3-D model's stops)", c->path,
             st->line, st->str);
    return -1;
  }
  const case_value *ph = case_get(c, "film_mesh", "phi0");
  if (ph->num != 45 && ph->num != 90 && ph->num != 180 && ph->num != 360) {
    snprintf(err, len, "%s:%d: [film_mesh] phi0: %g is not one of 45, 90, 180, 360 (a sector whose mirror images "
             "tile the plane)", c->path, ph->line, ph->num);
    return -1;
  }
  /* the line band's options that exclude one another (band3d.c reads them) */
  if (!strcmp(case_str(c, "film_mesh", "line_band"), "on")) {
    const case_value *bl = case_get(c, "film_mesh", "band_line"), *cm = case_get(c, "film_mesh", "band_comove");
    int curve = !strcmp(bl->str, "curve"), comove = !strcmp(cm->str, "on");
    if (curve && comove) {
      snprintf(err, len, "%s:%d: [film_mesh] band_line = curve needs band_comove = off (the co-moving band's rungs "
               "are read along rays)", c->path, bl->line);
      return -1;
    }
    if (curve && !(case_num(c, "defect", "r_d") > 0)) {
      snprintf(err, len, "%s:%d: [film_mesh] band_line = curve needs the defect off the axis (r_d > 0): a spot on the "
               "axis runs from mirror to mirror round the apex, which the rays follow", c->path, bl->line);
      return -1;
    }
    if (comove && !strcmp(case_str(c, "film", "couette"), "on")) {
      snprintf(err, len, "%s:%d: [film_mesh] band_comove = on needs [film] couette = off (the Couette term's "
               "displacement of the last state at moving triangle nodes, film.h u_prev, is not built)", c->path,
               cm->line);
      return -1;
    }
  }
  const case_value *el = case_get(c, "film", "elastic");
  if (!strcmp(el->str, "off")) {
    snprintf(err, len, "%s:%d: [film] elastic: off (a rigid sphere) is not available in 3-D (on or halfspace)",
             c->path, el->line);
    return -1;
  }
  return film_check_exponents(c, err, len) || film_check_edge(c, err, len) ? -1 : 0;
}

static const case_keys *const dewet3d_tables[] = {&solid_lens_keys,   &solid_material_keys, &solid_mesh_keys,
                                                  &film_keys,         &film_couette_keys,   &film_axi_grid_keys,  &dewet3d_mesh_keys,
                                                  &film_motion_keys,  &film_solver_keys,    &film_mf_keys,        &film_output_keys,
                                                  &interfero_keys,    NULL};
const wetad_model model_dewetting_3d = {
    {"dewetting_3d", "geometry|material|mesh|film|film_mesh|disjoining|kinematics|defect|solver|output|optics",
     "3-D soft-EHL dewetting on the film's triangle mesh (thesis 2.2.7, Figs 2.12-2.13)", dewet3d_validate,
     dewet3d_tables},
    model_dewetting_3d_run};
