/* fftop.h -- the half-space (Boussinesq) normal surface operator on a
 * uniform 2-D grid, applied by FFT in O(N log N) time and O(N) memory: the
 * first piece of the 3-D film engine's elastic operator (a dense N x N
 * matrix of a 10^5-node film would take 80 GB).
 *
 * The grid has nx x ny cells of size dx x dy, cell (i, j) centred at
 * ((i + 1/2) dx, (j + 1/2) dy) from the grid's corner, carrying a uniform
 * pressure p_ij.  The normal displacement at the cell centres is the exact
 * discrete convolution
 *
 *   u_kl = sum_ij K(x_k - x_i, y_l - y_j) p_ij,
 *   K(x, y) = 1 / (pi E*) int_cell dA / |(x, y) - (xi, eta)|    (Love 1929)
 *
 * E* = E / (1 - nu^2) (a rigid counter-surface), the double integral in
 * closed form.  The convolution is linear, not periodic: the grid is
 * padded to twice its size and the kernel wrapped (the DC-FFT of Liu, Wang
 * and Liu, Wear 243 (2000) 101, the method of FFT-based contact and EHL
 * codes), so the result equals the direct sum to round-off.
 *
 * Symmetry planes: with mirror_x the field is even about x = 0 (the grid's
 * left edge), with mirror_y about y = 0 (its bottom edge): the loads of
 * the mirror images are included, as the mirror planes of the 3-D models
 * imply (Eq. 2.11: no normal flux, and the solid's images).  FFTs by
 * FFTW. */
#ifndef WETAD_FFTOP_H
#define WETAD_FFTOP_H

#include <stddef.h>

typedef struct fftop fftop;

/* The operator of an nx x ny grid of dx x dy cells of a half-space of
 * plane-strain modulus Estar [Pa]; NULL on bad sizes or out of memory. */
fftop *fftop_new(size_t nx, size_t ny, double dx, double dy, double Estar, int mirror_x, int mirror_y);
void fftop_free(fftop *op);
/* u = K p on the grid (row-major, index i * ny + j; u may alias p) */
void fftop_apply(fftop *op, const double *p, double *u);
/* the kernel K(x, y) of one dx x dy cell [m/Pa], for direct sums */
double fftop_cell_kernel(double x, double y, double dx, double dy, double Estar);

#endif
