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

#endif
