/* band_int.h -- what the two ways of building a line band share (film/band.c
 * round a curve star-shaped about a centre, film/bandcurve.c round any
 * curve): the band finished from its centre line. */
#ifndef WETAD_FILM_BAND_INT_H
#define WETAD_FILM_BAND_INT_H

#include <stddef.h>

#include "film/band.h"

/* b emptied, its kind and centre set, and the options and the line's
 * point count (npts `what`) checked: 0, or -1 with err */
int band_init(band *b, int kind, double cx, double cy, const band_opts *o, size_t npts, const char *what, char *err,
               size_t len);
/* b->kind, b->line and b->np set (the centre line, counter-clockwise round
 * the dry side: its normals (ty, -tx) point into the wet side): the
 * normals, the layers (each side's widths within 0.6 of the line's
 * smallest radius of curvature bending towards it and of win_lim, wout_lim),
 * the nodes and the triangles.  0, or -1 with err and b freed. */
int band_finish(band *b, double phi0, double r_max, double win_lim, double wout_lim, const band_opts *o, char *err,
                size_t len);

/* the smallest radius of curvature of b's centre line where it bends
 * towards its dry side (*in) and away from it (*out), from the circles
 * through neighbouring points (at a mirror plane the neighbour's image) */
void band_curvature(const band *b, double phi0, double *in, double *out);

#endif
