/* halfspace.h -- surface compliance of an elastic half-space under an
 * axisymmetric normal pressure (Boussinesq; K. L. Johnson, Contact
 * Mechanics, 1985, Eqs 3.8 and 3.96):
 *
 *   u_z(r) = 4 / (pi E*) int_0^inf p(s) s / (r + s) K(k) ds,  k = 2 (r s)^1/2 / (r + s)
 *   u_r(r) = -(1 - 2 nu)(1 + nu) / (Y r) int_0^r p(s) s ds
 *
 * u_z > 0 into the solid for a compressive p, u_r > 0 away from the axis.
 * For a pressure piecewise linear in r over nodes r_0 < ... < r_{n-1} the
 * compliance matrices (u at node i per unit nodal pressure at node j) are
 * integrated per element; the logarithmic singularity of K at s = r is
 * split off and integrated in closed form, so the operator is accurate on
 * any grid, however fine: this is what lets the film mesh follow the
 * contact line at 50 nm while the finite elements stay at microns.
 * K(k) = P(m1) + Q(m1) ln(1/m1), m1 = 1 - k^2 (Abramowitz & Stegun
 * 17.3.34, |error| <= 2e-8).
 */
#ifndef WETAD_HALFSPACE_H
#define WETAD_HALFSPACE_H

#include <stddef.h>

/* Gz, Gr: n x n row-major [m/Pa] (Gr may be NULL). */
void halfspace_axi_compliance(const double *r, size_t n, double Y, double nu, double *Gz,
                              double *Gr);

/* The half-space's normal compliance between the nodes of a film mesh in
 * the contact plane (xy: 2 per node) with control areas a: Gz (n x n,
 * row-major, [m/Pa]) is u_z at node i per unit pressure on node j's
 * area, lumped: a_j / (pi E* d) for every image of node j at distance d,
 * and, for the images that coincide with node i (i itself, and its mirror
 * images when it lies on a mirror plane), the centre displacement of a
 * uniformly loaded disc of their summed area A, 2 (A / pi)^1/2 / E*.  The
 * images are those of the sector 0 <= phi <= pi / m with mirror planes at
 * its edges (the dihedral group of order 2 m; m = 0: the whole plane, no
 * image).  First order in the mesh spacing against a smooth load; a
 * reference to validate the 3-D film engine against the axisymmetric
 * operator, not the engine's operator (dense n x n). */
void halfspace_tri_compliance(const double *xy, const double *a, size_t n, int m, double Y, double nu,
                              double *Gz);

/* Complete elliptic integral of the first kind K(k), modulus k in [0, 1). */
double halfspace_ellk(double k);

#endif
