/* contour.h -- contact lines on a triangle mesh (the 3-D film): the level
 * set f = level of the P1 interpolant of nodal values f (h = 1.5 h*, the
 * thesis's contact-line criterion) by marching triangles, and the line's
 * radius along rays from the apex, for r_cl(phi), its mean and its
 * anisotropy.
 *
 * A triangle whose vertices are on both sides of the level (a vertex at the
 * level counts as above) holds one straight segment between the two edge
 * crossings, linearly interpolated: the exact level set of the P1 field.
 * Segments of neighbouring triangles share their end points (the crossing
 * of the shared edge is computed from that edge alone), so the segments
 * form closed or boundary-to-boundary curves. */
#ifndef WETAD_FILM_CONTOUR_H
#define WETAD_FILM_CONTOUR_H

#include <stddef.h>

typedef struct {
  size_t n;   /* segments */
  double *xy; /* 4 per segment: x0, y0, x1, y1 [m] */
} film_contour;

/* the level set's segments into c (c->xy malloc'd; film_contour_free):
 * 0, or -1 on out of memory */
int film_contour_build(size_t n, const double *xy, size_t nt, const size_t *tri, const double *f, double level,
                       film_contour *c);
void film_contour_free(film_contour *c);
/* the crossings of the ray from the origin at angle phi with the contour
 * (an end point that two segments share once): the smallest and the
 * largest radius (*r_min, may be NULL; *r_max) and how many there are; 0
 * crossings leave both at 0 */
size_t film_contour_ray(const film_contour *c, double phi, double *r_min, double *r_max);
/* the outermost (inner = 0) or innermost (inner = 1: the line of a dry spot
 * round the origin, before any rim further out) radius along nphi rays
 * uniform over [0, phi0] (ends included) to r[k], NAN where a ray misses
 * the contour; how many rays hit */
size_t film_contour_rays(const film_contour *c, double phi0, size_t nphi, int inner, double *r);

typedef struct {
  double mean, lo, hi, aniso; /* over the rays that hit; aniso = (hi - lo) / mean */
  size_t missed;              /* rays that miss, left out */
} film_ring;
/* film_contour_rays' radii summed up; -1 if every ray misses */
int film_contour_ring(const film_contour *c, double phi0, size_t nphi, int inner, film_ring *out);

/* The same about the centre (cx, cy) instead of the origin, the rays over
 * [0, psi1] (a dry spot about a point of the mirror plane phi = 0: psi1 =
 * pi, the rays over the half plane y >= 0) */
size_t film_contour_ray_from(const film_contour *c, double cx, double cy, double phi, double *r_min, double *r_max);
size_t film_contour_rays_from(const film_contour *c, double cx, double cy, double psi1, size_t nphi, int inner,
                              double *r);
int film_contour_ring_from(const film_contour *c, double cx, double cy, double psi1, size_t nphi, int inner,
                           film_ring *out);

/* Dry spots: the connected components of the nodes below the level (f <
 * level; a node at the level counts as above, as for the contour), two such
 * nodes joined when they share a triangle edge.  label[i] (n of them) gets
 * the component 0 .. count - 1 of a node below the level, FILM_WET for the
 * others; returns count, or FILM_WET on out of memory.  Components are
 * numbered in the order of their lowest node.  On a sector a spot on a
 * mirror plane is one spot (its image is itself); a spot off the planes
 * stands for its images too, which are not counted. */
#define FILM_WET ((size_t)-1)
size_t film_dry_label(size_t n, size_t nt, const size_t *tri, const double *f, double level, size_t *label);
/* the largest azimuth atan2(y, x) on spot `which`'s line: over the edge
 * crossings (the contour's points) of the triangles that hold a node of the
 * spot and a node at or above the level; NAN if there are none (a spot with
 * no line, or no such spot) */
double film_spot_phi_max(const double *xy, size_t nt, const size_t *tri, const double *f, double level,
                         const size_t *label, size_t which);

/* The level set as curves: the segments chained through the edges they
 * cross, each oriented with the region below the level (f < level: dry) on
 * its left, so that a dry spot's line runs anticlockwise and a wet island's
 * inside a dry region clockwise.  Curve k is the points xy[2 start[k] ..
 * 2 start[k + 1] - 1]; closed[k] = 1 for a closed curve (its first point
 * not repeated), 0 for one whose two ends lie on the mesh's boundary (a
 * mirror plane, the outer arc).  Open curves come first. */
typedef struct {
  size_t n;               /* curves */
  size_t *start;          /* n + 1 offsets into the points */
  double *xy;             /* 2 per point [m] */
  unsigned char *closed;  /* n */
} film_curves;
/* 0, or -1 on out of memory (c then empty; film_curves_free either way) */
int film_contour_curves(size_t n, const double *xy, size_t nt, const size_t *tri, const double *f, double level,
                        film_curves *c);
void film_curves_free(film_curves *c);
/* curve k's length (a closed one's closing segment included) */
double film_curve_length(const film_curves *c, size_t k);
/* the signed area of curve k's polygon, closed by the chord from its last
 * point to its first (an open curve on a mirror plane: the area it cuts
 * off with the plane); > 0 round a dry region */
double film_curve_area(const film_curves *c, size_t k);
/* is (x, y) inside curve k's polygon (closed by its chord), even-odd */
int film_curve_holds(const film_curves *c, size_t k, double x, double y);

#endif
