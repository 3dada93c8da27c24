/* band.h -- the fine band of a 3-D film mesh that follows a contact line
 * (issue 19): layers of nodes offset from the line along its normal, fine
 * across the line (the cohesive zone l needs a spacing of ~l/2 there) and
 * coarse along it, so that a line hundreds of um long costs thousands of
 * nodes instead of millions.
 *
 * The line is given as a curve star-shaped about a centre c (the defect's
 * position: the apex for model A's dry spot, a point of the mirror plane
 * phi = 0 for a spot nucleated on it, or an interior point): its radius
 * rho(psi) about c along rays psi.  A curve round the apex of a sector
 * runs from one mirror plane to the other (psi in [0, phi0]), one about a
 * point of the mirror plane phi = 0 from that plane back to it (psi in
 * [0, pi]), one about an interior point is closed.  The curve is resampled
 * at the tangential spacing dt, its normal n points away from c (the wet
 * side of a dry spot), and layer k holds the nodes p_j + s_k n_j with the
 * offsets
 *
 *   s = -w_in ... -delta, 0, delta, ... w_out   (the core, uniform delta)
 *
 * then growing by the ratio `grow` on both sides until the spacing reaches
 * dt (where the band meets the isotropic triangles of the rest of the
 * mesh).  On a mirror plane the end node's normal is turned into the
 * plane, so that the end rung of nodes lies on it (a level set meets a
 * mirror plane at right angles).  Each quadrilateral of two neighbouring
 * rungs is split along its Delaunay diagonal: on a circle the quads are
 * isosceles trapezoids, cyclic, and the diagonal's cotangent weight is
 * exactly zero, every other one positive.
 *
 * The rest of the film is gmsh's (geo/film_sector.geo with the band's
 * boundary as fixed curves: band_write_geo), and band_glue replaces gmsh's
 * triangles inside the band by the band's own. */
#ifndef WETAD_FILM_BAND_H
#define WETAD_FILM_BAND_H

#include <stddef.h>
#include <stdio.h>

#include "tools/mesh.h"

typedef struct {
  double delta;   /* the core's spacing across the line [m] */
  double w_in;    /* the core's half-widths towards c and away from it [m] */
  double w_out;
  double dt;      /* the spacing along the line [m] */
  double grow;    /* the layers' growth ratio beyond the core (> 1) */
  double blend;   /* the layers beyond the core reach at least this far on each side, at the spacing dt once
                   * grown to it, where the centre and r_max allow (0: they stop at dt; a co-moving band's
                   * room to move) [m] */
  double lam;     /* the shortest wavelength of the line's shape kept (at least 8 dt; the
                   * line's rho(psi) is low-pass filtered: its cosine or Fourier series) [m] */
} band_opts;

typedef struct {
  int kind;          /* 0: from mirror 0 to mirror 1 round the apex; 1: from mirror 0 back to it; 2: closed */
  double cx, cy;     /* the centre */
  size_t np, nl;     /* rungs (along the line) and layers (across it) */
  size_t kline;      /* the layer of the line itself (s = 0) */
  double w_in, w_out; /* the core's half-widths as built (narrower than asked where the line
                       * is curved more tightly than 1/0.8 of them allow) */
  double *s;         /* nl offsets */
  double *line;      /* 2 np: the centre line */
  double *nrm;       /* 2 np: its normals */
  double *xy;        /* 2 np nl: node j * nl + k */
  size_t nt;         /* triangles */
  size_t *tri;       /* 3 nt, band node numbers */
} band;

/* The band round the curve rho(psi_i) (nray rays from c: psi_i = psi0 + i
 * (psi1 - psi0) / (nray - 1) for kinds 0 and 1 (both ends on the mirror
 * planes), psi_i = 2 pi i / nray for kind 2), in the sector of angle phi0
 * [rad].  Fails with a reason (the core wider than the curve allows, a
 * layer folding over, a node outside the sector or beyond r_max); a core
 * wider than the line's curvature allows is narrowed (b->w_in, w_out). */
int band_build(int kind, double cx, double cy, const double *rho, size_t nray, double psi0, double psi1,
               double phi0, double r_max, const band_opts *o, band *b, char *err, size_t len);
void band_free(band *b);

/* The band round any curve: pts (npts points) as film_contour_curves gives
 * a line, counter-clockwise round the dry side; kind 2 a closed curve (no
 * repeated end), kind 1 an open one from the mirror plane phi = 0 back to
 * it, kind 0 one from phi = 0 to phi0 (only phi0 = pi: both planes on y =
 * 0).  The curve is resampled uniformly in arc length and low-pass filtered
 * in it (its Fourier series, an open curve's with its mirror image: so it
 * meets the plane at right angles), at the tangential spacing dt; each
 * side's core and growth reach at most 0.6 of the line's radius of
 * curvature bending towards it and 0.3 of the distance along the normal to
 * the line's other parts (a crescent's two sides across its dry region).
 * b->cx, cy are NAN (no centre).  Fails as band_build. */
int band_build_curve(int kind, const double *pts, size_t npts, double phi0, double r_max, const band_opts *o,
                     band *b, char *err, size_t len);
/* the centre line band_build_curve builds round (kind, pts as there): the
 * curve low-pass filtered at the wavelength lam and resampled at about dt,
 * into *line (malloc'd, 2 per point), *np.  0 or -1 (out of memory) */
int band_curve_line(int kind, const double *pts, size_t npts, double dt, double lam, double **line, size_t *np);
/* that line's smallest radius of curvature, bending either way (NAN: out
 * of memory) */
double band_curve_radius(int kind, const double *pts, size_t npts, double phi0, double dt, double lam);

/* is band node (j, k) on the band's boundary (its first or last layer, or
 * an end rung on a mirror plane) */
int band_on_boundary(const band *b, size_t j, size_t k);
/* is the point inside the band (its boundary polygon, even-odd) */
int band_contains(const band *b, double x, double y);
/* the smallest and largest signed offset of the points (xy, n of them)
 * from the band's centre line along the normal of its nearest node (away
 * from c positive): the line's drift since the band was built */
void band_offset(const band *b, const double *xy, size_t n, double *lo, double *hi);

/* The band's nodes with rung j's line moved by d[j] along its normal (np
 * values; the co-moving band's motion between rebuilds): node (j, k) at
 * line_j + (s_k + f(s_k) d_j) n_j, f = 1 in the core (-w_in <= s <= w_out)
 * and falling linearly in s to 0 at the first and last layers, which stay
 * where they are (the seam with gmsh's triangles); an end rung on a mirror
 * plane moves along it (its normal lies in the plane).  Into xy (2 np nl,
 * node j * nl + k).  0; -1 (xy unspecified) when a layer's spacing would
 * fall below a tenth of its own (the blend too short for d). */
int band_move(const band *b, const double *d, double *xy);

/* The band's boundary for geo/film_sector.geo (`band_file`): its nodes as
 * points, its boundary rows as curves embedded in the film (2 nodes each,
 * so that gmsh adds none), the mirror planes as chains that pass through
 * the end rungs (arrays mirror0[], mirror1[], embed[], fixed[]); narc the
 * geo's arc count.  0 or -1. */
int band_write_geo(const band *b, double phi0, const char *path, char *err, size_t len);

/* The film mesh: gmsh's (n0 nodes at xy0, nt0 triangles tri0, outer0 the
 * arc flags) less its triangles inside the band, joined with the band's
 * nodes and triangles (boundary nodes matched to gmsh's by position).  The
 * result is malloc'd (*xy 2 per node, *tri, *outer; *map, unless map is
 * NULL: the film node of band node j * nl + k, np nl of them).  0 or -1. */
int band_glue(const band *b, size_t n0, const double *xy0, size_t nt0, const size_t *tri0,
              const unsigned char *outer0, size_t *n, double **xy, size_t *nt, size_t **tri, unsigned char **outer,
              size_t **map, char *err, size_t len);

/* The whole film mesh with the band: its boundary written next to msh
 * (msh.band.geo), geo/film_sector.geo meshed with it at ms (ms's band
 * fields set here; lc_band the band's largest spacing), and band_glue
 * (map as there).  0 or -1. */
int band_mesh(const band *b, const mesh_sector *ms, const char *msh, size_t *n, double **xy, size_t *nt, size_t **tri,
              unsigned char **outer, size_t **map, char *err, size_t len);

#endif
