/* params.c -- a dewetting case read once into dewet_params (SI): the only
 * place of the model that looks keys up in the case. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analytic/analytic.h"
#include "models/dewetting/dewet_int.h"
#include "film/keys.h"
#include "solid/keys.h"

/* The contact line's spacing and window from its cohesive zone l (E* of
 * both bodies when the substrate is elastic): dr_cl = cl_resolution l
 * (l/2), cl_window = 25 l unless the case sets them; a set spacing coarser
 * than l is warned about (README, "Resolution"). */
#define WINDOW_PER_L 25.0
static void line_resolution(const case_t *c, dewet_params *pr) {
  dewet_grid_opts *g = &pr->grid;
  double Es = pr->Estar;
  if (pr->sub) Es = 1 / (1 / Es + 1 / hertz_estar(pr->Y_sub, pr->nu_sub));
  const film_phys *ph = &pr->ph; /* read_solver's */
  pr->l_cz = cohesive_length(Es, ph->S, ph->hstar, ph->n, ph->m);
  g->dr_cl = case_num(c, "film", "dr_cl");
  double W = case_num(c, "film", "cl_window");
  double per_l = case_num(c, "film", "cl_resolution");
  if (!(g->dr_cl > 0)) g->dr_cl = isfinite(pr->l_cz) ? per_l * pr->l_cz : g->dr;
  if (!(W > 0)) W = isfinite(pr->l_cz) ? WINDOW_PER_L * pr->l_cz : 0;
  g->W = g->dr_cl < g->dr ? W : 0;
  if (isfinite(pr->l_cz) && g->dr_cl > pr->l_cz) {
    const case_value *v = case_get(c, "film", "dr_cl");
    fprintf(stderr, "wetad: warning: %s:%d: [film] dr_cl = %.4g um is coarser than the contact line's cohesive "
            "zone l = %.3g nm (E* %.4g MPa, |S| %.3g mN/m, Pi_max %.4g MPa): the line speed is not converged "
            "(the default, l/2 = %.3g nm, is)\n", c->path, v->line, g->dr_cl * 1e6, pr->l_cz * 1e9, Es / 1e6,
            ph->S * 1e3, disjoining_pi_max(ph->S, ph->hstar, ph->n, ph->m) / 1e6, 0.5 * pr->l_cz * 1e9);
  }
}

static void read_grid(const case_t *c, dewet_params *pr) {
  dewet_grid_opts *g = &pr->grid;
  g->dr = case_num(c, "film", "dr");
  g->growth = case_num(c, "film", "grid_growth");
  line_resolution(c, pr);
  g->dr_watch = case_num(c, "film", "dr_watch"); /* 0 = dr_cl (dewet_gridpol_init) */
  g->thin = case_num(c, "film", "thin_window");
  g->jump = case_num(c, "film", "pinch_window");
  g->hstar = case_num(c, "disjoining", "h_star");
  if (case_get(c, "roughness", "A")->line > 0) { /* a rough (or flat reference) run */
    g->rA = case_num(c, "roughness", "A");
    g->rlam = case_num(c, "roughness", "lambda");
    g->rs = case_num(c, "roughness", "r_start");
    g->rper = case_int(c, "roughness", "periods");
    g->dr_pat = case_num(c, "roughness", "dr");
    pr->join = g->rA > 0 ? g->rlam : 0;
  }
}

static void read_solver(const case_t *c, dewet_params *pr) {
  film_case_read(c, pr->Estar, &pr->ph, &pr->o);
  pr->schur = !strcmp(case_str(c, "solver", "linear"), "schur");
}

int dewet_params_read(const case_t *c, dewet_params *pr, char *err, size_t len) {
  memset(pr, 0, sizeof *pr);
  pr->R = case_num(c, "geometry", "R_L");
  pr->Y = case_num(c, "material", "Y");
  pr->nu = case_num(c, "material", "nu");
  pr->Estar = hertz_estar(pr->Y, pr->nu);
  pr->w_d = case_num(c, "defect", "w_d");
  pr->dh = case_num(c, "defect", "dh");
  pr->r_d = case_num(c, "defect", "r_d");
  pr->r_def = pr->dh > 0 ? pr->r_d + pr->w_d : INFINITY;
  pr->r0 = case_num(c, "output", "r0");
  const char *stop = case_str(c, "output", "stop");
  pr->stop_rcs = !strcmp(stop, "rcs");
  pr->stop_td = !strcmp(stop, "td");
  pr->r_stop = !strcmp(stop, "r_stop") ? case_num(c, "output", "r_stop") : 0;
  pr->prof_dt = case_num(c, "output", "profile_dt");
  pr->checkpoint_s = case_num(c, "output", "checkpoint_s");
  pr->getdp_checks = case_int(c, "output", "getdp_checks");
  pr->R_out = case_num(c, "film", "R_out");
  pr->elastic = strcmp(case_str(c, "film", "elastic"), "off") != 0;
  pr->halfspace = !strcmp(case_str(c, "film", "elastic"), "halfspace");
  pr->couette = !strcmp(case_str(c, "film", "couette"), "on");
  pr->comoving = !strcmp(case_str(c, "film", "motion"), "comoving");
  pr->comove_strain = case_num(c, "film", "comove_strain");
  pr->sub = !strcmp(case_str(c, "substrate", "model"), "elastic");
  pr->Y_sub = case_num(c, "substrate", "Y_sub");
  pr->nu_sub = case_num(c, "substrate", "nu_sub");
  pr->H_sub = case_num(c, "substrate", "H_sub");
  read_solver(c, pr);
  read_grid(c, pr); /* after the materials and the disjoining pressure: the line's resolution follows them */
  if (!strcmp(stop, "pattern")) {
    if (!(pr->grid.rlam > 0)) {
      snprintf(err, len, "%s: [output] stop = pattern needs a [roughness] section", c->path);
      return -1;
    }
    pr->r_stop = pr->grid.rs + 3 * pr->grid.rlam;
  }
  if (pr->sub && !pr->elastic) {
    snprintf(err, len, "%s: [substrate] model = elastic needs [film] elastic = on", c->path);
    return -1;
  }
  if (solid_setup_read(c, &elastic_lens, &pr->lens, err, len) ||
      (pr->sub && solid_setup_read(c, &elastic_substrate, &pr->substrate, err, len))) {
    dewet_params_free(pr);
    return -1;
  }
  return 0;
}

void dewet_params_free(dewet_params *pr) {
  elastic_setup_free(&pr->lens);
  elastic_setup_free(&pr->substrate);
}
