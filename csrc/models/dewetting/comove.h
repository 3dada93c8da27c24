/* comove.h -- the co-moving contact line of model dewetting_axi ([film]
 * motion = comoving): the film's nodes near the contact line move with it,
 * so that the front does not cross nodes and the time step is limited by
 * how fast the front's speed and shape change, not by node passages.
 *
 * Over one stretch (between grid rebuilds) the nodes move as
 *   r_i(t) = xi_i + delta(t) phi(xi_i),
 * xi the grid built round the line at the stretch's start (c0), phi = 1 on
 * the pattern [c0 - W_in, c0 + W] (the fine window and, outside, its
 * grading: it translates rigidly), falling linearly to 0 at the axis and at
 * R_out, or at the nearest fixed window on either side (a nucleation watch
 * stays in the lab frame): the dry spot inside is stretched, the wet film
 * outside squeezed.  delta(t) is linear over each step, its rate chosen
 * before the step: the line's speed from the last two recorded steps plus
 * a quarter of the pattern's lag per step (at most half the speed).  The
 * film equations carry the motion exactly (film.h, film_ale); the operator,
 * gap shape and topography are those of the nodes' positions at every
 * residual time.  The grid is rebuilt when the dry ramp has doubled its
 * spacing, the wet one has changed it by more than [film] comove_strain,
 * or the line leaves the middle half of the pattern. */
#ifndef WETAD_DEWET_COMOVE_H
#define WETAD_DEWET_COMOVE_H

#include <stddef.h>

typedef struct {
  int on;                 /* this stretch moves */
  size_t n;
  double *xi, *phi;       /* reference radii, motion shape */
  double c0, W, W_in;     /* pattern centre at the start, half-widths outside and inside [m] */
  double lo, hi;          /* the ramps end here (phi = 0) [m] */
  double L_in, L_out;     /* ramp lengths [m] */
  double delta_n, w, t_n; /* shift at t_n, its rate over the step from t_n [m, m/s, s] */
} dewet_comove;

/* Start a stretch on the grid g (n nodes) with the line at rcl, the
 * pattern's half-widths W_in (inside, at most half the way to lo) and W,
 * the ramps ending at lo < rcl < hi; m->on = 0 when the line has no room to
 * move.  0, or -1 on out of memory. */
int comove_start(dewet_comove *m, const double *g, size_t n, double rcl, double W_in, double W, double lo,
                 double hi, double t0);
void comove_free(dewet_comove *m);
/* shift delta(t) within the current step */
double comove_delta(const dewet_comove *m, double t);
/* positions r (n) at t within the current step, node velocities w (may be NULL) */
void comove_positions(const dewet_comove *m, double t, double *r, double *w);
/* before the step from the accepted time t of size dt, the line at rcl
 * moving at v: the step's rate */
void comove_prestep(dewet_comove *m, double t, double dt, double rcl, double v);
/* a rebuild is due (strain: [film] comove_strain) */
int comove_regrid_due(const dewet_comove *m, double t, double rcl, double strain);

#endif
