/* skin.h -- volume ("eggshell") integrals over the elements touching a
 * body's surface, from getdp element tables.
 *
 * With w = the sum of the P1 hat functions of the body-surface nodes (1 on
 * the surface, 0 one element layer away), a surface flux of a
 * divergence-free tensor S,  oint S n dA,  equals  - int_skin S grad w dV,
 * and the discrete reaction of a Dirichlet surface is the weak residual
 * tested with w.  Only the skin elements (those with a node on the body)
 * carry grad w.  Used for the Maxwell-stress force on the lens
 * (csrc/electro.c) and the punch force of the pillar cell (csrc/pillar.c).
 *
 * Tables: getdp `Format ElementTable` (the count, then per element its tag
 * and nc values at each of its vertices).  P1 fields are constant per
 * element, P2 fields linear: a kernel quadratic in them is integrated
 * exactly (degree-2 rule in 3-D; degree 4 in axisymmetric (r, z), where
 * dV = 2 pi r dA). */
#ifndef WETAD_SKIN_H
#define WETAD_SKIN_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
  size_t maxtag;
  double *X;              /* 3 coordinates per node tag */
  unsigned char *onbody;  /* per node tag */
  int axi;                /* 1: (r, z) triangles; 0: tetrahedra */
} skin_mesh;

/* Load msh (gmsh msh 2.2) and mark the nodes of the physical groups named
 * body[0..n_body-1] (surfaces in 3-D, lines in axi).  0, or -1 with err. */
int skin_mesh_open(skin_mesh *m, const char *msh, const char *const *body, size_t n_body, int axi,
                   char *err, size_t len);
void skin_mesh_free(skin_mesh *m);

/* The integrand at one quadrature point: v (nc values, interpolated), the
 * point x, grad w there, the weight dv (volume, 2 pi r dA in axi); adds
 * to out[3]. */
typedef void (*skin_kernel)(const double *v, int nc, const double x[3], const double gw[3], double dv,
                            int axi, void *ctx, double out[3]);
/* Optional, 3-D: called for each skin tetrahedron with a whole face on the
 * body: vertex coordinates X (3 per vertex), vertex values (nc each), the
 * face's vertices face[0..2] and the fourth vertex opp.  Nonzero aborts. */
typedef int (*skin_facet)(const double *X, const double *vals, int nc, const int face[3], int opp,
                          void *ctx);

/* Read one table block from f and add the kernel's integral over the skin
 * elements to out[3] (zeroed first); *n_skin counts them.  0, or -1 with
 * err (a table that does not match the mesh, no skin element). */
int skin_integrate(const skin_mesh *m, FILE *f, const char *fname, int nc, skin_kernel k,
                   skin_facet fc, void *ctx, double out[3], size_t *n_skin, char *err, size_t len);

#endif
