/* electro.h -- electric forces from getdp's fields (thesis Eqs 5.6-5.8).
 *
 * The Maxwell stress T_ij = D_i E_j - 1/2 delta_ij D.E (Eq. 5.6) integrated
 * over a body's surface, F_i = oint T_ij n_j dA (Eqs 5.7-5.8, n out of the
 * body, T on the outer side), is evaluated in its volume ("eggshell") form:
 * with w = sum of the P1 hat functions of the body-surface nodes (1 on the
 * surface, 0 one element layer away),
 *
 *     F_i = - int_skin T_ij d_j w dV,
 *
 * which equals the surface integral when div T = 0 in the skin (no space
 * charge).  Only the skin elements (those touching the surface) carry
 * grad w.  A plain surface integral of P1 fields is biased by the
 * element-constant field next to the surface (15-20% on the lens of thesis
 * ch. 5, ../shared/TOOLCHAIN-NOTES.md); the eggshell form is not.
 *
 * Fields: getdp `Format ElementTable` of E on the skin elements (first the
 * count, then per element its tag and E at each of its vertices), as written
 * by pro/lib/Electrostatics.pro.  P1 fields are constant per element, P2
 * fields linear: both are integrated exactly (degree-2 rule in 3-D, degree-4
 * in axisymmetric (r, z), where dV = 2 pi r dA). */
#ifndef WETAD_ELECTRO_H
#define WETAD_ELECTRO_H

#include <stddef.h>

#include "models/model.h"
#include "tools/getdp.h"

extern const case_keys electro_keys;
int electro_validate(const case_t *c, char *err, size_t len);
/* writes DIR/electro.h5 and DIR/summary.json */
int model_electro_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len);
extern const wetad_model model_electroadhesion;

typedef struct {
  const char *msh;        /* the mesh getdp solved on (gmsh msh 2.2) */
  const char *const *body;  /* names of the physical surfaces (3-D) or lines (axi) bounding the body */
  size_t n_body;
  const char *e_table;    /* ElementTable of E on the skin elements */
  double epsr;            /* relative permittivity of the skin (outside the body) */
  int axi;                /* 1: (r, z) mesh, axisymmetric about r = 0 */
  /* optional (3-D): the Maxwell traction t_i = T_ij n_j on the body's
   * surface facets, 7 numbers per facet (centroid x y z, area, t_x t_y
   * t_z; n out of the body, T from the field on the outer side at the
   * facet); malloc'ed, the caller frees.  For maps (thesis Fig 5.5): its
   * sum is the plain surface integral, biased by P1's element-constant
   * field, so the force is the eggshell integral, not this. */
  double **traction;
  size_t *n_traction;
} electro_force_in;

/* Force on the body [N] (axi: the whole revolution; 3-D: the domain modelled,
 * e.g. a quarter), and the number of skin elements used.  0, or -1 with the
 * reason in err (a field table that does not match the mesh, no skin). */
int electro_force(const electro_force_in *in, double F[3], size_t *n_skin, char *err, size_t len);



/* getdp_solve (tools/getdp.h) with resolution Electrostatics_V: getdp PRO -msh MSH -solve Electrostatics_V with the parameters (and the
 * ready-made arguments extra[0..n_extra-1], may be NULL), the results in
 * directory RESDIR (created; ElementTable E_skin.txt, energy.txt),
 * log in RESDIR/getdp.log. */
int electro_solve(const char *pro, const char *msh, const char *resdir, const tool_param *p,
                  size_t np, char *const *extra, int n_extra, char *err, size_t len);
/* The field energy getdp wrote to RESDIR/energy.txt [J] (axi: per radian). */
int electro_energy(const char *resdir, double *W, char *err, size_t len);

#endif
