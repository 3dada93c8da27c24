/* trisurf.h -- the half-space (Boussinesq) normal surface operator of the
 * 3-D film: the displacement at the nodes of a triangle mesh of the contact
 * plane under a pressure piecewise linear on its triangles (P1 hats),
 *
 *   u_i = sum_j G_ij p_j,  G_ij = 1 / (pi E*) sum_g int_{g T_j} phi_j(g^-1 y) / |x_i - y| dA,
 *
 * collocated at the nodes, E* = Y / (1 - nu^2) (a rigid counter-surface),
 * g over the dihedral images of the sector 0 <= phi <= pi / m (its mirror
 * planes, Eq. 2.11; m = 0: the whole plane).  Each triangle's integral is
 * exact and in closed form for any observation point, the singular one at
 * its own vertices included: around x the triangle is a signed sum of the
 * three triangles (x, A, B) over its edges, in polar coordinates about x
 * the 1/rho cancels the area element, and for a linear load
 * int f / rho dA = c int_0^1 (f(x) + f(y(t))) / (2 rho(t)) dt along the edge
 * y(t) = A + t (B - A), c = (A - x) x (B - A), whose two integrals
 * int dt / rho and int t dt / rho are logarithms.  So the operator is
 * accurate at any spacing, however graded (the contact line's 10 nm beside
 * microns elsewhere), as the axisymmetric one is.
 *
 * The tangential part (the Couette term of Eq. 2.12): the surface's
 * in-plane displacement under the same loads (Boussinesq; Johnson, Contact
 * Mechanics, Eq. 3.19a, a point load P gives -(1 - 2 nu)(1 + nu) P / (2 pi
 * Y rho) towards it), u_t(x) = (1 - 2 nu)(1 + nu) / (2 pi Y) sum_j p_j
 * sum_g int phi_j(g^-1 y) (y - x) / |y - x|^2 dA, its x and y components at
 * the nodes, each exact per triangle in closed form as the normal one
 * (hat_tangent), the images' vectors turned back by their maps.  The
 * lens's alone, as in model A (a rigid counter-surface).
 *
 * Stored as hierarchical matrices (solid/hmat.h): O(N log N) memory and
 * product; the dense form is never built. */
#ifndef WETAD_TRISURF_H
#define WETAD_TRISURF_H

#include <stddef.h>

#include "solid/hmat.h"
#include "solid/surfop.h"

typedef struct trisurf trisurf;

/* The kernel of n nodes at xy (2 per node) and the nt triangles tri (3 node
 * indices each); NULL with a reason on bad input or out of memory. */
trisurf *trisurf_new(size_t n, const double *xy, size_t nt, const size_t *tri, int m, double Y, double nu,
                     char *err, size_t len);
void trisurf_free(trisurf *k);
/* what trisurf_fill and trisurf_row give: 0 the normal G (the default),
 * 1 and 2 the x and y components of the tangential displacement per nodal
 * pressure */
void trisurf_set_component(trisurf *k, int comp);
/* the entries G_ij (an hmat_fill_fn; ctx is the trisurf) */
void trisurf_fill(void *ctx, const size_t *rows, size_t nr, const size_t *cols, size_t nc, double *out);
/* row i of G (n values) by the direct sum over every triangle: the
 * reference that the compressed operator is checked against */
void trisurf_row(const trisurf *k, size_t i, double *row);
/* each node's support radius (the farthest vertex of its triangles) */
const double *trisurf_ext(const trisurf *k);

/* The operator u = G q as a matrix-free surfop, G compressed by hmat_build
 * with the sector's images; o NULL: defaults.  With ne > 0 edges e (2 node
 * indices each, the film's: film.h) it has a tangential part, v = Gv q the
 * in-plane displacement along each edge from L to R at its middle (the mean
 * of its nodes' vectors; two more H-matrices); ne = 0: none.  Stats of the
 * compression (all matrices' storage) to *st (may be NULL). */
surfop *surfop_trisurf(size_t n, const double *xy, size_t nt, const size_t *tri, int m, double Y, double nu,
                       size_t ne, const size_t *e, const hmat_opts *o, hmat_stats *st, char *err, size_t len);
/* The same keeping a part of an earlier operator prev (one of these, made
 * with the same m, Y, nu, options and tangential part): the matrices'
 * blocks between the nodes flagged fixed are moved from prev's when those
 * nodes have the same positions and support radii there, which the caller
 * promises means the same hats (their triangles unchanged: the mesh beyond
 * a remeshed region); hmat_build_part.  prev is consumed: only surfop_free
 * it afterwards (NULL: build all). */
surfop *surfop_trisurf_part(size_t n, const double *xy, size_t nt, const size_t *tri, int m, double Y, double nu,
                            size_t ne, const size_t *e, const hmat_opts *o, const unsigned char *fixed, surfop *prev,
                            hmat_stats *st, char *err, size_t len);

#endif
