/* analysis.h -- what model thread measures on its film, on plain arrays
 * (the grid of film/mesh2d.c film_mesh_grid: nx x ny nodes, index i ny + j,
 * periodic in y, mirror plane x = 0): the wet patches and their shapes, the
 * thread's wet width and cross-section along its axis, and the selected
 * wavelength from the cross-section's modes over time. */
#ifndef WETAD_THREAD_ANALYSIS_H
#define WETAD_THREAD_ANALYSIS_H

#include <stddef.h>

typedef struct {
  size_t nx, ny;
  double dx, Lx, Ly;     /* spacing across, box across, period along [m] */
  const double *a;       /* control areas (n) */
  const double *xy;      /* node coordinates (2 n) */
} thread_grid;

typedef struct {
  int ndrop;             /* droplets over the whole thread (mirror images counted) */
  int spanning;          /* a wet patch spans the period: the thread is not broken */
  double wet;            /* wet area of the whole thread [m^2] */
  double asp_max, asp_mean; /* droplets' footprint aspect ratios sqrt(I_max / I_min) */
} thread_drops;

/* The wet patches h > hc (four-neighbour, periodic in y): one that spans
 * the period is a thread; the others are droplets, counted over the whole
 * thread (a patch on the axis is one droplet with its mirror image, any
 * other has an image across the axis), each with the aspect ratio
 * sqrt(I_max / I_min) of its footprint's second moments (1 for a disc);
 * patches under THREAD_MIN_CELLS cells are not droplets.  Scratch: lab (n
 * ints), stack (n), uy (n). */
#define THREAD_MIN_CELLS 4
thread_drops thread_droplets(const thread_grid *g, const double *h, double hc, int *lab, size_t *stack, double *uy);

/* the wet width W(y_j) of every row (ny), both sides of the axis: twice
 * the first crossing of h = hc from the axis, linear between nodes (0
 * where the axis is dry): continuous in the film, so that perturbations far
 * below the spacing are seen */
void thread_width(const thread_grid *g, const double *h, double hc, double *W);
/* the liquid's cross-section S(y_j) of every row (ny), both sides of the
 * axis: the integral of h - h0 across [-Lx, Lx] [m^2] (h0 the dry film):
 * smooth where the edge's position hops from node to node */
void thread_section(const thread_grid *g, const double *h, double h0, double *S);
/* the amplitude of mode m of W (ny rows) relative to its mean */
double thread_width_amp(const double *W, size_t ny, size_t m);
/* the modes tracked: 1 .. min(ny / 2, THREAD_MODES_MAX) */
#define THREAD_MODES_MAX 64
size_t thread_modes_max(size_t ny);
/* the largest mode of W and its relative amplitude */
void thread_width_mode(const double *W, size_t ny, int *mode, double *amp);

/* The selected wavelength from a run's steps i < ns (times t, the largest
 * mode's amplitude amp, spanning, a profile W[i] of ny rows along the
 * thread: the model gives its cross-section S, whose modes grow smoothly,
 * not the wet width, whose edge hops from node to node): the peak of the
 * spectrum at t_hi, the first time a mode reaches THREAD_NONLINEAR_AMP,
 * refined by the vertex of the parabola through ln a of the peak and its
 * neighbours.  The modes start from equal amplitudes (the case's
 * perturbation), so this is the mode that grew most; where the thread's
 * cross-section relaxes slowly first (the wider threads: their modes decay
 * for seconds, then grow), it is the mode selected at the onset of the
 * nonlinear stage, not that of a fixed growth rate.  sigma: the growth
 * rate there, fitted over the last THREAD_EFOLDS e-folds of the peak's
 * amplitude before t_hi (peak and neighbours, at the vertex).  lambda [m]
 * and sigma [1/s], NAN when no mode reached the nonlinear amplitude. */
#define THREAD_NONLINEAR_AMP 0.1
#define THREAD_EFOLDS 2.0
void thread_selected(const double *t, const double *amp, const unsigned char *span, const double *const *W, size_t ns,
                    size_t ny, double Ly, double *lambda, double *sigma);

#endif
