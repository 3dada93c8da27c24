/* grid.h -- the film grid policy of model dewetting_axi: fine windows round
 * the contact lines, the nucleation watch and a rough pattern, each with
 * its spacing, on a coarse grid; and when to rebuild it (grid.c). */
#ifndef WETAD_DEWET_GRID_H
#define WETAD_DEWET_GRID_H

#include <stddef.h>

#include "models/dewetting/dewet.h"

#define MAXWIN 64

typedef struct {
  double lo, hi, s; /* a film grid window [lo, hi] [m] with node spacing s [m] */
  double off;       /* its nodes sit at off + k s [m] (0: the global lattice) */
} gwin;

/* the policy's state: its options and the windows of the current grid */
typedef struct {
  dewet_grid_opts o;       /* spacings, window sizes, pattern (SI); o.dr_watch > 0 */
  int dry;                 /* the dry spot exists (the defect's window is gone) */
  double fine[2 * MAXWIN]; /* windows [lo, hi] a contact line or watch anchor must stay inside */
  size_t nfine;
  gwin gw[MAXWIN];         /* the same as grid windows, each with its spacing */
  size_t ngw;
} dewet_gridpol;

void dewet_gridpol_init(dewet_gridpol *d, const dewet_grid_opts *o);
/* Windows for the film state x (x[i] = h_i / h* on g[0..ng-1]; NULL: only
 * the defect's [0, W] until the dry spot exists). */
void dewet_set_windows(dewet_gridpol *d, const double *x, const double *g, size_t ng, double R_out);
/* A regrid is due when an anchor of the film h (on g) is less than W/2 from
 * the edge of its window (or outside every window). */
int dewet_regrid_due(const dewet_gridpol *d, const double *g, size_t ng, const double *h);
/* The grid on [0, R_out] for the windows gw (*out malloc'd); the node count, 0 on failure. */
size_t dewet_make_grid(double R_out, double dr, double dr_cl, double growth, const gwin *gw, size_t ngw,
                       double **out);

#endif
