/* remap.h -- a film field from one triangle mesh of the contact plane to
 * another, conserving its integral: the transfer a 3-D film needs when it
 * is remeshed round a moving contact line (issue 19).
 *
 * The film's volume on a triangle mesh is sum_i A_i h_i over the
 * median-dual cells (film/mesh2d.c), which is exactly int h_P1 dA of the P1
 * interpolant (each corner of a triangle is a third of it).  So the
 * conservative transfer gives new node k the mean of the old P1 field over
 * its new dual cell,
 *
 *   f1_k = int_{D1_k} f0_P1 dA / |D1_k|,
 *
 * each new triangle's three corner cells (vertex, edge midpoints, centroid:
 * convex quadrilaterals) clipped against the old triangles that overlap
 * them (Sutherland-Hodgman; a linear field's integral over a polygon is its
 * value at the centroid times the area).  Where the two meshes cover the
 * same domain, sum_k |D1_k| f1_k = sum_i |D0_i| f0_i to round-off; where
 * part of a new cell lies outside the old mesh (a polygonal arc meshed
 * differently) the mean is over the covered part and the uncovered area is
 * reported.  Second-order accurate for a smooth field (the cell mean of a
 * P1 field differs from its nodal value by O(h^2 f'')); like any
 * conservative remap of cell means it smears a front by about a cell. */
#ifndef WETAD_FILM_REMAP_H
#define WETAD_FILM_REMAP_H

#include <stddef.h>

/* f1 (n1) from f0 (n0) on the old mesh (xy0: 2 per node, tri0: 3 node
 * indices per triangle, either orientation) to the new one; *uncovered
 * (may be NULL): the new dual area that no old triangle covers.  0, or -1
 * with a reason (bad input, out of memory, a new node whose cell no old
 * triangle touches). */
int film_remap(size_t n0, const double *xy0, size_t nt0, const size_t *tri0, const double *f0, size_t n1,
               const double *xy1, size_t nt1, const size_t *tri1, double *f1, double *uncovered, char *err,
               size_t len);

/* The same with the old field constant on its median-dual cells (the film's
 * own finite-volume picture): new node k takes the mean over its dual cell
 * of the old nodes' values weighted by the overlaps |D1_k ∩ D0_i|.  Also
 * exactly conservative, first-order accurate, and the identity wherever
 * the new mesh's cells are the old ones: a remesh round a moving line
 * leaves the film away from it untouched (the P1 transfer above moves
 * volume between cells even there, O(h^2 f''), and so between the P = 0
 * nodes of the arc and the film: 1.4% of the volume per remesh, measured
 * on tests/d3_band.case). */
int film_remap_cells(size_t n0, const double *xy0, size_t nt0, const size_t *tri0, const double *f0, size_t n1,
                     const double *xy1, size_t nt1, const size_t *tri1, double *f1, double *uncovered, char *err,
                     size_t len);

/* The second-order finite-volume transfer of the film's cell means f0 (the
 * film's own picture: h_i is the mean over the dual cell D0_i): first the
 * nodal field u whose P1 interpolant has exactly those cell means (M u =
 * |D0| f0, M_ij = int_{D0_i} phi_j dA, the dual cells' P1 mass: symmetric,
 * diagonally dominant, CG to round-off), then the new cells' means of that
 * interpolant (film_remap).  Exactly conservative (int u_P1 dA =
 * sum_i |D0_i| f0_i), the identity for every new cell that is an old cell
 * with the same triangles round it (its mean is then f0 by construction),
 * and second-order accurate for a front: where film_remap_cells smears a
 * front by a fraction of a cell at every transfer, this one moves it by
 * O(h^2 f'') (tests/test_film.c, remap_fv).  Unlimited, the reconstruction
 * over- and undershoots at a front a cell or two wide; floor_frac > 0 (a
 * positive field: the film's h) blends the result with film_remap_cells'
 * by the largest theta in [0, 1] that keeps every new cell at or above
 * floor_frac of the first-order mean (a global blend conserves too);
 * *theta (may be NULL): the blend used, 1 when nothing was limited. */
int film_remap_fv(size_t n0, const double *xy0, size_t nt0, const size_t *tri0, const double *f0, size_t n1,
                  const double *xy1, size_t nt1, const size_t *tri1, double floor_frac, double *f1, double *theta,
                  double *uncovered, char *err, size_t len);

#endif
