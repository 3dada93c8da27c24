/* comove.h -- the co-moving contact lines of model dewetting_axi ([film]
 * motion = comoving): the film's nodes near every contact line move with
 * it, so that fronts do not cross nodes and the time step is limited by how
 * fast the fronts' speeds and shapes change, not by node passages.
 *
 * Over one stretch (between grid rebuilds) the nodes move as
 *   r_i(t) = xi_i + D(xi_i, t),
 * xi the grid built at the stretch's start.  Each line k has a pattern
 * [a_k, b_k] round it (its fine window and, on the wet side, the margin
 * over which the spacing grows to dr) that translates rigidly by
 * delta_k(t); fixed intervals (a nucleation watch, a window holding several
 * lines, the axis, the outflow node at R_out) do not move; between two
 * neighbouring intervals D is linear, so a dry spot between two lines is
 * stretched or squeezed as they move, and so is the wet film.  delta_k is
 * linear over each step, its rate chosen before the step: line k's speed
 * over its last recorded steps plus a third of the pattern's lag per step
 * (at most half the speed).  The film equations carry the motion exactly
 * (film.h, film_ale); the operator, gap shape and topography are those of
 * the nodes' positions at every residual time.  The grid is rebuilt when a
 * dry ramp has doubled its spacing or lost [film] comove_strain of it, a
 * wet ramp has changed it by more than comove_strain, or a line leaves the
 * middle half of its pattern.
 *
 * The lines are tracked from step to step (comove_lines): every crossing of
 * h = 1.5 h* is matched to the nearest line of the last step, so that a
 * line keeps its speed across grid rebuilds and a line born in a fixed
 * stretch has one when it starts to move. */
#ifndef WETAD_DEWET_COMOVE_H
#define WETAD_DEWET_COMOVE_H

#include <stddef.h>

#define COMOVE_MAXLINES 16
#define COMOVE_HIST 4      /* recorded (t, r) per line: the speed over the last 3 steps */

typedef struct {
  int id;                                /* stable from step to step */
  double r[COMOVE_HIST], t[COMOVE_HIST]; /* the most recent first */
  int nh;
} comove_line;

typedef struct {
  comove_line l[COMOVE_MAXLINES];        /* sorted by r */
  size_t n;
  int next_id;
} comove_lines;

/* the lines of the film h (n nodes at r) at time t, crossing h = hc,
 * matched to those of the last call: the nearest to where a line's last
 * speed puts it, within `reach` plus that displacement (farther: a new
 * line) */
void comove_lines_update(comove_lines *L, double t, const double *h, const double *r, size_t n, double hc,
                         double reach);
/* the film h (n nodes at r, sorted) is dry at x: below hc at the last node
 * not beyond x */
int comove_dry_at(const double *h, const double *r, size_t n, double x, double hc);
/* a line's speed over its history (NAN with fewer than two entries) */
double comove_line_speed(const comove_line *l);
/* the line of that id, or NULL (gone) */
const comove_line *comove_line_find(const comove_lines *L, int id);

typedef struct {
  int line;               /* its line's id in the tracker */
  double c0, a, b;        /* the line and the rigid pattern at the start [m] */
  double delta_n, w;      /* shift at t_n and its rate over the step from t_n [m, m/s] */
} comove_pattern;

typedef struct {
  int on;                 /* this stretch moves */
  size_t n;
  double *xi;             /* reference radii */
  int *seg;               /* node i lies on knot segment seg[i] (-1: does not move) */
  double *wt;             /* and its weight towards the segment's right knot */
  comove_pattern p[COMOVE_MAXLINES];
  size_t np;
  /* the displacement's knots: kx sorted, ks the pattern (-1: fixed) */
  double kx[4 * COMOVE_MAXLINES + 132];
  int ks[4 * COMOVE_MAXLINES + 132];
  size_t nk;
  double t_n;
} dewet_comove;

/* A stretch on the grid g (n nodes): the patterns [a[k], b[k]] of the
 * tracked lines of ids line[k] at c[k] (np, sorted, disjoint), the fixed intervals
 * [flo[j], fhi[j]] (nf, sorted, disjoint from the patterns), nothing moving
 * below 0 or above r_end.  m->on = 0 when no pattern has room (ramps at
 * least as long as the pattern's own half-width on either side).  0, or -1
 * on out of memory. */
int comove_start(dewet_comove *m, const double *g, size_t n, const int *line, const double *c, const double *a,
                 const double *b, size_t np, const double *flo, const double *fhi, size_t nf, double r_end,
                 double t0);
void comove_free(dewet_comove *m);
/* pattern k's shift at t within the current step */
double comove_delta(const dewet_comove *m, size_t k, double t);
/* positions r (n) at t within the current step, node velocities w (may be NULL) */
void comove_positions(const dewet_comove *m, double t, double *r, double *w);
/* before the step from the accepted time t of size dt: the step's rates */
void comove_prestep(dewet_comove *m, const comove_lines *L, double t, double dt);
/* a rebuild is due (strain: [film] comove_strain; h on the current
 * positions r, hc the line's thickness) */
int comove_regrid_due(const dewet_comove *m, const comove_lines *L, double t, const double *h, const double *r,
                      double hc, double strain);

#endif
