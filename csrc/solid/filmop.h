/* filmop.h -- the elastic surface operator on an arbitrary film grid.
 *
 * The finite-element operator of the hemisphere (elastic.c) lives on the
 * arc's mesh nodes; the film needs it on its own grid, which can be much
 * finer where the contact line is.  The hemisphere's operator is split as
 *
 *   G = G_hs + C,   C = G_FE - G_hs on the FE nodes,
 *
 * where G_hs is the half-space (Boussinesq) operator (halfspace.c), exact at
 * every scale, and C is the smooth difference between the finite hemisphere
 * with a clamped base and the half-space (~7.5% stiffer, mostly a rigid
 * offset).  On film radii rho: G_film = G_hs(rho) + I C W, with I the linear
 * interpolation from FE nodes to rho and W the force-conserving transfer of
 * film hat loads to FE hat loads.  On the FE nodes themselves G_film = G_FE
 * exactly.
 */
#ifndef WETAD_FILMOP_H
#define WETAD_FILMOP_H

#include <stddef.h>

#include "solid/surfop.h"

typedef struct {
  size_t m;          /* FE nodes used (r <= R_out) */
  double *rf;        /* their radii */
  double *Cz, *Cr;   /* m x m corrections [m/Pa] */
  double Y, nu;
} filmop;

/* From the FE operator (n_fe nodes, row-major n_fe x n_fe) restricted to
 * its first m nodes. */
int filmop_init(filmop *f, const double *r_fe, size_t n_fe, const double *Gz_fe,
                const double *Gr_fe, size_t m, double Y, double nu);
void filmop_free(filmop *f);
/* Operators on film radii rho[0..n-1] (within the FE range). */
int filmop_build(const filmop *f, const double *rho, size_t n, double *Gz, double *Gr);

/* The 3-D film's operator with the finite hemisphere's correction: u =
 * base q + I C W q, where W takes the azimuthal mean of the nodal loads
 * (lumped P1 areas A_j, the sector of angle phi0 [rad] standing for the
 * whole disc: the FE hat l gets the force (2 pi / phi0) sum_j A_j
 * phi_l(r_j) q_j, as a pressure over its own hat) and I interpolates C's
 * response back to each node's radius.  That is the axisymmetric (mode 0)
 * part of C: exact for an axisymmetric load, and for any other load it
 * leaves out C's higher azimuthal modes (C is smooth: the clamped base and
 * the hemisphere's curvature, hundreds of um away; README, "The 3-D film
 * engine").  The near field, the coarse-level aggregation and the
 * tangential rows are base's (the correction is low rank and left to the
 * Krylov iteration).  Takes over base (freed with the result); NULL on out
 * of memory (base then still the caller's). */
surfop *surfop_axicorr(surfop *base, const filmop *f, size_t n, const double *xy, size_t nt, const size_t *tri,
                       double phi0);

#endif
