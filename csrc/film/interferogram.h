/* interferogram.h -- a film run seen through the microscope: the synthetic
 * interferograms (tools/interfero.h) of the film a run recorded in run.h5,
 * as a movie and a kymograph (issue 21).
 *
 * Sources, by what the run wrote (recorder.h):
 *  - a 3-D run (/mesh): its profiles /profiles/NNNNN/{x, y, h} on the
 *    triangle mesh, mirrored across the sector's symmetry planes into the
 *    full field (the sector angle read off the nodes: 45, 90, 180 or 360
 *    degrees), h interpolated linearly on the triangles;
 *  - an axisymmetric run with full-resolution profiles (profile_dt > 0):
 *    those, revolved;
 *  - otherwise the film on the output nodes (/r, /h: every step), revolved
 *    and interpolated linearly in time at the frame times.
 * Frames are taken every frame_dt of simulated time from the first recorded
 * time (profiles: the first profile at or after each frame time), and the
 * last state.  Outside a 3-D film mesh the image shows the film at the
 * mesh's nearest node.
 *
 * DIR/interferogram.h5: /t (frames), /frames (frames x npx x npx, uint16,
 * I = value / 65535 * scale, row 0 at the bottom), /kymograph (rows x nk:
 * every kymo_dt, the image along the kymograph line from the centre, one
 * pixel apart: the middle row of a strip imaged along the line, wide
 * enough for the whole PSF), /kymo_t (rows), /kymo_d (nk, distance from
 * the centre [m]); attributes pixel_m,
 * scale, the optics, the source; and whatever attrs(file, ctx) adds
 * (provenance). */
#ifndef WETAD_INTERFEROGRAM_H
#define WETAD_INTERFEROGRAM_H

#include <hdf5.h>
#include <stddef.h>

#include "tools/interfero.h"

int film_interferogram(const interfero_opts *o, const interfero_movie *mv, const char *dir, int tty,
                       int (*attrs)(hid_t file, void *ctx), void *ctx, char *err, size_t len);

#endif
