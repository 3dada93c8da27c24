/* specop.h -- the elastic normal surface operator of a uniform film grid
 * that is periodic along y and mirrored across x = 0 and x = Lx, applied
 * through its Fourier symbol (FFTW): O(N log N) time, O(N) memory.  The
 * 3-D film engine's operator for films that fill a periodic box (the
 * thread breakup of thesis 6.1, Fig 6.2), where a lens's edge plays no
 * part.
 *
 * The grid: nx x ny nodes at (i dx, j dy), index i ny + j; Lx = (nx - 1) dx
 * (nodes on both mirror planes), Ly = ny dy (period).  The nodal loads
 * q_ij are the values of their bilinear (Q1) interpolant; its even
 * extension across the mirror planes is periodic with 2 Lx x Ly, and the
 * displacement at the nodes is the exact response of the solid to that
 * interpolant:
 *
 *   u(k) = Gd(k) q(k),
 *   Gd(k) = sum_{a, b} G(|k + 2 pi (a / dx, b / dy)|) S(kx + 2 pi a / dx, dx) S(ky + 2 pi b / dy, dy),
 *   S(kappa, d) = [sin(kappa d / 2) / (kappa d / 2)]^2   (the hat's transform; the aliases of the grid)
 *
 * summed over |a|, |b| <= SPECOP_ALIAS (the tail, O(SPECOP_ALIAS^-2) of
 * the first alias, is the documented accuracy: test_trisurf), with G the
 * solid's continuous symbol:
 *
 *   half-space (H = 0):  G(k) = 2 / (E* k),     E* = E / (1 - nu^2)
 *   layer of thickness H bonded to a rigid base, kappa = 3 - 4 nu, t = k H:
 *     G(k) = 2 / (E* k) [kappa sinh 2t - 2t] / [kappa cosh 2t + 2 t^2 + (1 + kappa^2) / 2]
 *
 * The k = 0 entry is a gauge: on a closed periodic film (no flux leaves)
 * the mean thickness is constant, so the mean load (h - gap) / Gd(0) stays
 * what the initial state and the gap make it (the model sets the gap from
 * the contact pressure it wants: load control).  Gd(0) is taken as the
 * symbol at the smallest nonzero wavenumber of the grid (the half-space's
 * own is infinite), which keeps the Jacobian's k = 0 mode as stiff as the
 * softest mode beside it.
 *
 * The near field (the entries of Gz between nodes at most SPECOP_NEAR
 * apart in i and j, the mirror images folded in) is the CSR of surfop.h,
 * for the matrix-free solve's preconditioner (film/mfnk.h). */
#ifndef WETAD_SPECOP_H
#define WETAD_SPECOP_H

#include <stddef.h>

#include "solid/surfop.h"

#define SPECOP_ALIAS 40
#define SPECOP_NEAR 2

/* the continuous symbol G(k) [m/Pa] of a half-space (H = 0) or of a layer
 * of thickness H on a rigid base, plane-strain modulus Estar, Poisson nu;
 * k > 0 */
double specop_symbol(double k, double Estar, double nu, double H);

/* The operator of the nx x ny grid (nx >= 2, ny >= 2 SPECOP_NEAR + 1);
 * NULL with the reason in err. */
surfop *surfop_spectral(size_t nx, size_t ny, double dx, double dy, double Estar, double nu, double H, char *err,
                        size_t len);
/* its discrete symbol Gd at the grid's wavenumber (p, q): kx = pi p / Lx
 * (0 <= p <= nx - 1), ky = 2 pi q / Ly (0 <= q <= ny / 2) [m/Pa] */
double specop_discrete(const surfop *op, size_t p, size_t q);
/* u = Gz^-1 h: the loads that give the displacement h (the k = 0 entry
 * by the gauge) */
void specop_solve(const surfop *op, const double *u, double *q);

#endif
