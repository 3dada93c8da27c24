/* elastic.h -- the elastic surface operator of an axisymmetric body: the
 * hemisphere (elastic_lens) or a soft substrate layer (elastic_substrate).
 * The text below is written for the hemisphere; the layer is the same with
 * its top z = 0 as the loaded surface and its base on the support.
 *
 * Thesis Eqs 2.4-2.7 and 2.17 (linear, quasi-static, isotropic elasticity),
 * base z = 0 clamped, traction-free except for the film load on the arc.
 * A normal pressure q(r) on the contact arc (positive = compressive, the load
 * P_f + Pi of Eq. 2.12), piecewise linear in r over the operator nodes
 * r_1 < ... < r_N (the arc's mesh nodes), gives the surface displacement
 *
 *     u_z(r_i) = sum_j Gz[i][j] q_j,     u_r(r_i) = sum_j Gr[i][j] q_j .
 *
 * Column j is one getdp solve with a unit load in the hat function of node
 * j; all N columns come from one getdp run that reuses the factorisation
 * (pro/hemisphere_axi.pro, resolution Operator_axi).  At fixed nu the
 * operator scales exactly as 1/Y: it is cached (results/cache/) as Y*G,
 * keyed by the mesh file, nu, the element order and the .pro sources.
 */
#ifndef WETAD_ELASTIC_H
#define WETAD_ELASTIC_H

#include <stddef.h>

#include "base/case.h" /* tool_param */
#include "base/paths.h"

/* An axisymmetric elastic body under the film: its gmsh script, its getdp
 * formulation (bound to lib/Elasticity.pro through lib/Surface_load_axi.pro;
 * the film surface is the physical group named "Sur_Film"), the case keys of its
 * material, and the direction of its film surface.  G_z is stored so that
 * u > 0 goes into the solid: up for the lens (u_z), down for the substrate
 * (-u_z); a compressive load then opens the gap on both sides by G_z q. */
typedef struct {
  const char *name;          /* "hemisphere", "substrate": file and directory names */
  const char *sec, *kY, *knu;/* case section and keys of Y and nu (read by solid_setup_read) */
  double into;               /* +1: u_z > 0 is into the solid (lens); -1 (substrate) */
} elastic_body;
extern const elastic_body elastic_lens, elastic_substrate;

/* What the layer needs to mesh a body and build or apply its operator, as
 * values: the model fills it once at its boundary (solid_setup_read in
 * solid/keys.h reads it from a case) and the functions below never see the
 * case.  The parameter arrays are the -setnumber of the body's .geo and
 * .pro, in order (the cache keys hash them). */
typedef struct {
  const elastic_body *body;
  double Y, nu;              /* [Pa], [-] */
  int fe_order;              /* 1 or 2 */
  tool_param *gmsh;          /* geo/<body>_axi.geo parameters (malloc'd) */
  size_t n_gmsh;
  tool_param *getdp;         /* pro/<body>_axi.pro parameters (malloc'd) */
  size_t n_getdp;
} elastic_setup;
void elastic_setup_free(elastic_setup *s);

typedef struct {
  const elastic_body *body;  /* which solid */
  size_t n;                  /* number of operator nodes */
  size_t *tag;               /* gmsh node tags */
  double *r, *z;             /* node coordinates [m], r increasing */
  double *Gz, *Gr;           /* n x n row-major [m/Pa]: u at node i per unit q_j */
  double Y;                  /* Young's modulus the operator is scaled to [Pa] */
  double nu;                 /* Poisson's ratio [-] */
  int fe_order;              /* finite element order */
  unsigned long long key;    /* cache key */
} elastic_op;

/* The paths of a run: base/paths.h. */

/* Mesh the body (geo/<name>_axi.geo) into its mesh file: p->msh for the
 * lens, p->dir/<name>.msh otherwise. */
int elastic_mesh(const elastic_setup *s, const run_paths *p, char *err, size_t len);

/* Operator for the body's mesh and material: from the cache when present
 * (*hit = 1), else built with getdp and cached.  The mesh must exist
 * (elastic_mesh). */
int elastic_operator(const elastic_setup *s, const run_paths *p, elastic_op *op, int *hit, char *err,
                     size_t len);
void elastic_op_free(elastic_op *op);

/* u = G q (uz, ur may be NULL). */
void elastic_op_apply(const elastic_op *op, const double *q, double *uz, double *ur);

/* Axial force 2 pi int q r dr of a load piecewise linear in r over the
 * operator nodes (exact for that interpolant) [N]. */
double elastic_load_force(const elastic_op *op, const double *q);

/* One direct getdp solve (resolution Elasticity_axi) with the load q
 * piecewise linear in r over the table rl[0..nl-1] (the operator nodes, or
 * any finer grid): surface displacement at the operator nodes and getdp's
 * own integral of the applied axial force [N] (a check that the load
 * arrived).  The body is s->body (op must be its operator).  Files in p->dir/direct/ (the lens) or
 * p->dir/direct_<body>/; with a tag, the displacement field of
 * the whole solid is also kept as p->dir/fields/u_TAG.txt (NodeTable). */
int elastic_solve_direct(const elastic_setup *s, const run_paths *p, const elastic_op *op,
                         const double *rl, const double *q, size_t nl, const char *tag,
                         double *uz, double *ur, double *fz, char *err, size_t len);

#endif
