/* dewet.h -- model dewetting_axi (see dewet.c). */
#ifndef WETAD_DEWET_H
#define WETAD_DEWET_H

#include <stddef.h>

#include "base/case.h"
#include "models/model.h"

#define HCL 1.5 /* the contact line is where h = 1.5 h* (thesis 2.5.1) */

extern const case_keys dewet_keys;
int dewet_validate(const case_t *c, char *err, size_t len);
extern const wetad_model model_dewetting_axi;

/* Mesh, operator, coupled film run, extraction; resume = continue from the
 * last step stored in DIR/run.h5. */
int model_dewetting_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len);

/* The receding contact line of the dry spot nucleated in the defect zone
 * r <= r_def on the film h(r) (n nodes): the outer edge (h = 1.5 h*) of the
 * outermost dry region that starts there; a dry region that starts within
 * `join` of that edge joins it (a secondary dry spot over a rough substrate),
 * and *islands (may be NULL) counts the wet gaps so left behind (entrapped
 * liquid).  NAN while nothing inside r_def is dry. */
double dewet_contact_line(const double *h, const double *r, size_t n, double hstar, double r_def,
                          double join, int *islands);

/* The film grid the model puts on [0, R_out] for the film h(r) (n nodes):
 * what a regrid makes of it (fine windows round its contact lines and
 * nucleation watch, a rough pattern at its own spacing; see set_windows).
 * The keys are the case's, in SI; dr_watch, dr_pat 0 = dr_cl; rA = 0: no
 * pattern.  The dry spot is taken to exist (no defect window).  Returns
 * the node count and *out (malloc'd), 0 on failure. */
typedef struct {
  double R_out, dr, dr_cl, dr_watch, growth, W, hstar, thin, jump;
  double rA, rlam, rs, dr_pat;
  int rper;
} dewet_grid_opts;
size_t dewet_grid(const dewet_grid_opts *o, const double *h, const double *r, size_t n, double **out);

#endif
