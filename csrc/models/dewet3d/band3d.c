/* band3d.c -- model dewetting_3d's line-following mesh ([film_mesh]
 * line_band = on; README, "The line-following mesh"): its case keys, when a
 * new band is due, the remesh (band, gmsh, the conservative transfer, the
 * operator), and its part of run.h5 for --resume.  The band itself is
 * film/band.h. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/h5out.h"
#include "base/util.h"
#include "film/contour.h"
#include "film/remap.h"
#include "models/dewet3d/dewet3d_int.h"

/* [film_mesh] line_band and its spacings, derived from the cohesive zone l
 * unless set: across the line cl_resolution l (l/2), the core 25 l to
 * either side (the axisymmetric co-moving window), along the line 25 l
 * but no more than band_angle of the dry spot's radius */
int d3_read_band(const case_t *c, d3_params *pr, char *err, size_t len) {
  pr->line_band = !strcmp(case_str(c, "film_mesh", "line_band"), "on");
  if (!pr->line_band) return 0;
  pr->band_fv = !strcmp(case_str(c, "film_mesh", "band_transfer"), "fv");
  pr->band_comove = !strcmp(case_str(c, "film_mesh", "band_comove"), "on");
  pr->band_curve = !strcmp(case_str(c, "film_mesh", "band_line"), "curve");
  /* band_line = curve with band_comove, curve on the axis, comove with couette:
   * refused when the case is read (keys.c dewet3d_validate) */
  double l = pr->l_cz;
  band_opts *b = &pr->bo;
  b->delta = case_num(c, "film_mesh", "band_delta");
  if (!(b->delta > 0)) b->delta = case_num(c, "film_mesh", "cl_resolution") * l;
  b->w_out = case_num(c, "film_mesh", "band_core");
  if (!(b->w_out > 0)) b->w_out = 25 * l;
  b->w_in = b->w_out;
  b->dt = case_num(c, "film_mesh", "band_dt");
  if (!(b->dt > 0)) b->dt = 25 * l;
  b->grow = case_num(c, "film_mesh", "band_grow");
  /* the co-moving band's room: its layers beyond the core reach CM_BLEND_CORES
   * core half-widths (at the spacing along the line once grown to it), within
   * the remeshed region r < r_split, which stays the fixed band's (the same
   * mesh beyond it, so that a co-moving run resumes from a fixed one) */
  b->blend = pr->band_comove ? CM_BLEND_CORES * b->w_out : 0;
  pr->band_angle = case_num(c, "film_mesh", "band_angle") * M_PI / 180;
  pr->band_start = case_num(c, "film_mesh", "band_start");
  /* the remeshed region: where the line runs (to r_stop) with its band's
   * outer half (the core and ~5 spacings along the line of growth, that
   * spacing at most band_angle of r_stop) and a
   * margin, at least r_line; beyond it the mesh stays the same, so that a
   * remesh moves no liquid there nor at the P = 0 arc */
  double r_end = pr->r_stop > 0 ? pr->r_stop : pr->ms.r_fine; /* the spot's radius about its centre */
  /* a spot off the axis need not be centred on its defect (tests/
   * d3_off.case's reached 1.3 times its mean radius outward, and at
   * band_angle 5 its band left r_split; a crescent along the perimeter):
   * twice as far */
  if (pr->r_d > 0) r_end *= 2;
  double reach = pr->r_d + r_end + 1.5 * (b->w_out + 5 * fmin(b->dt, pr->band_angle * r_end));
  pr->ms.r_split = fmax(pr->r_d + pr->ms.r_fine, reach); /* (the nucleation mesh about the defect inside it) */
  if (pr->ms.r_split >= 0.9 * pr->ms.R_out) {
    snprintf(err, len, "%s: [film_mesh] line_band: the line's band would reach r = %.4g um, beyond 0.9 R_out", c->path,
             pr->ms.r_split * 1e6);
    return -1;
  }
  if (!(pr->band_start > 0)) pr->band_start = 2 * pr->ms.lc_fine;
  if (!(b->delta > 0) || !isfinite(b->delta) || b->dt < b->delta) {
    snprintf(err, len, "%s: [film_mesh] the line band's spacing across the line (%g m) must be positive and no "
             "coarser than along it (%g m)", c->path, b->delta, b->dt);
    return -1;
  }
  if (isfinite(l) && b->delta > l) {
    const case_value *v = case_get(c, "film_mesh", "band_delta");
    fprintf(stderr, "wetad: warning: %s:%d: [film_mesh] band_delta = %.4g nm is coarser than the contact line's "
            "cohesive zone l = %.3g nm: the line speed is not converged\n", c->path, v->line, b->delta * 1e9, l * 1e9);
  }
  if (pr->r_d != 0 && pr->phi0 >= 2 * M_PI - 1e-9) {
    snprintf(err, len, "%s: [film_mesh] line_band = on with the defect off the axis (r_d = %g um) needs a sector "
             "(phi0 < 360): the spot's band runs from the mirror plane phi = 0 back to it", c->path, pr->r_d * 1e6);
    return -1;
  }
  return 0;
}

/* ---- the line band ------------------------------------------------------- */

/* the dry spot's line about its centre (the apex over [0, phi0], or the
 * defect (r_d, 0) over [0, pi]) along BAND_RAYS rays (the innermost
 * crossing of h = 1.5 h*): 0, or -1 if a ray misses it */
static int line_rays(const d3_params *pr, const film_contour *fc, double *rho) {
  return film_contour_rays_from(fc, pr->r_d, 0, pr->psi1, BAND_RAYS, 1, rho) == BAND_RAYS ? 0 : -1;
}

/* the band's half-widths for a line whose smallest radius is rmin: the
 * core inward no wider than half of it (its layers meet at the apex) */
static band_opts band_for(const d3_params *pr, double rmin) {
  band_opts o = pr->bo;
  o.w_in = fmin(o.w_in, 0.5 * rmin);
  o.dt = fmin(o.dt, pr->band_angle * rmin);
  if (o.dt < o.delta) o.dt = o.delta;
  return o;
}

/* band_line = curve: the defect's spot's line in the film h on the mesh
 * (xy, tri): of the level set's curves the smallest (by area) that holds
 * the point just off the mirror plane at the defect, else the one nearest
 * the defect; its points into *pts (malloc'd), *npts, its kind for
 * band_build_curve (1: from phi = 0 back to it, 0: on to phi0 = pi, 2:
 * closed), and (req not NULL) its equivalent radius 2 A / L (its area with
 * the chord to the mirror plane over its length: a circle's radius, a half
 * disc's on the plane, a crescent's full width).  0; -1 with err (no
 * curve, or one ending on the outer arc) */
static int defect_curve(const d3_params *pr, size_t n, const double *xy, size_t nt, const size_t *tri,
                        const double *h, double **pts, size_t *npts, int *kind, double *req, char *err, size_t len) {
  film_curves c;
  if (film_contour_curves(n, xy, nt, tri, h, HCL * pr->ph.hstar, &c)) {
    snprintf(err, len, "out of memory (the contact line's curves)");
    return -1;
  }
  size_t best = (size_t)-1, near = (size_t)-1;
  double abest = INFINITY, dnear = INFINITY, py = 1e-3 * pr->w_d;
  for (size_t k = 0; k < c.n; k++) {
    double a = film_curve_area(&c, k);
    if (a > 0 && a < abest && film_curve_holds(&c, k, pr->r_d, py)) abest = a, best = k;
    for (size_t i = c.start[k]; i < c.start[k + 1]; i++) {
      double dd = hypot(c.xy[2 * i] - pr->r_d, c.xy[2 * i + 1]);
      if (dd < dnear) dnear = dd, near = k;
    }
  }
  size_t k = best != (size_t)-1 ? best : near;
  if (k == (size_t)-1) {
    film_curves_free(&c);
    snprintf(err, len, "no contact line");
    return -1;
  }
  size_t a = c.start[k], m = c.start[k + 1] - a;
  if (c.closed[k])
    *kind = 2;
  else {
    const double *e0 = c.xy + 2 * a, *e1 = c.xy + 2 * (a + m - 1);
    int on0 = fabs(e0[1]) <= 1e-9 * fabs(e0[0]) + 1e-15 && e0[0] > 0, on1 = fabs(e1[1]) <= 1e-9 * fabs(e1[0]) + 1e-15;
    if (!on0 || !on1) {
      snprintf(err, len, "the defect's spot's line ends off the mirror plane phi = 0 (at (%.4g, %.4g) and (%.4g, "
               "%.4g) um: the outer arc, or a plane the band cannot meet)", e0[0] * 1e6, e0[1] * 1e6, e1[0] * 1e6,
               e1[1] * 1e6);
      film_curves_free(&c);
      return -1;
    }
    *kind = e1[0] > 0 ? 1 : 0;
  }
  *pts = malloc(2 * m * sizeof **pts);
  if (!*pts) {
    film_curves_free(&c);
    snprintf(err, len, "out of memory");
    return -1;
  }
  memcpy(*pts, c.xy + 2 * a, 2 * m * sizeof **pts);
  *npts = m;
  if (req) {
    double L = film_curve_length(&c, k);
    *req = L > 0 ? 2 * fabs(film_curve_area(&c, k)) / L : 0;
  }
  film_curves_free(&c);
  return 0;
}

int d3_curve_due(d3 *d, double *r_in, double *r_out) {
  const d3_params *pr = d->pr;
  double *cp, *ln, rq;
  size_t ncp, nln;
  int kind;
  char e[512];
  if (defect_curve(pr, d->n, d->xy, d->nt, d->tri, d->h, &cp, &ncp, &kind, &rq, e, sizeof e))
    return d->bd.np != 0; /* (no line: none to start a band round; with a band the remesh says why) */
  if (kind == 1) *r_in = fmin(cp[0], cp[2 * ncp - 2]), *r_out = fmax(cp[0], cp[2 * ncp - 2]);
  if (!d->bd.np) { /* the first band once the spot's equivalent radius reaches band_start (on the nucleation
                    * mesh a spot at the edge need not hold its defect, nor be star-shaped) */
    free(cp);
    return rq >= pr->band_start;
  }
  /* all of it inside the middle of the core, as the band would be built
   * round it: filtered at the band's lam (wiggles shorter than 4 core
   * widths stay inside the core) */
  int bad = band_curve_line(kind, cp, ncp, d->band_o.dt, fmax(d->band_o.lam, 8 * d->band_o.dt), &ln, &nln);
  free(cp);
  if (bad) return 1;
  band_offset(&d->bd, ln, nln, &d->band_lo, &d->band_hi);
  free(ln);
  return d->band_hi > 0.6 * d->core_out || d->band_lo < -0.6 * d->core_in;
}

/* a new mesh is due: the first band once the dry spot's smallest radius
 * reaches band_start, then whenever the line has left the middle of its
 * band's core (0.6 of the core's half-width to either side) */
int d3_remesh_due(d3 *d, const film_contour *fc, double rlo, double t) {
  const d3_params *pr = d->pr;
  if (!pr->line_band || isnan(rlo)) return 0;
  double rho[BAND_RAYS], pts[2 * BAND_RAYS];
  int miss = line_rays(pr, fc, rho);
  if (!miss && d->bd.np) d3_rays_push(d, t, rho); /* (the co-moving band's speeds) */
  /* (the first band also waits for every ray to meet the line: a young
   * spot off the axis, on the nucleation mesh, need not be star-shaped
   * about the defect) */
  if (!d->bd.np) return rlo >= pr->band_start && !miss;
  if (d->comove) return d3_comove_due(d); /* (the line measured along the moving rungs) */
  if (miss) return 0;
  for (size_t k = 0; k < BAND_RAYS; k++) {
    double ps = pr->psi1 * (double)k / (BAND_RAYS - 1);
    pts[2 * k] = pr->r_d + rho[k] * cos(ps), pts[2 * k + 1] = rho[k] * sin(ps);
  }
  band_offset(&d->bd, pts, BAND_RAYS, &d->band_lo, &d->band_hi);
  return d->band_hi > 0.6 * d->core_out || d->band_lo < -0.6 * d->core_in;
}

/* the mesh with the band round the line rho (BAND_RAYS rays over [0, phi0])
 * with the options o: the band into *nb, the joined mesh into the arrays */
static int band_remesh(const d3 *d, const double *rho, const double *cp, size_t ncp, int kind, const band_opts *o,
                       band *nb, size_t *n1, double **xy1, size_t *nt1, size_t **tri1, unsigned char **outer1,
                       size_t **map, char *err, size_t len) {
  const d3_params *pr = d->pr;
  /* the band stays inside the remeshed region r < r_split ([film_mesh] r_line) */
  double r_max = pr->ms.r_split > 0 ? 0.98 * pr->ms.r_split : 0.9 * pr->ms.R_out;
  if (cp ? band_build_curve(kind, cp, ncp, pr->phi0, r_max, o, nb, err, len)
         : band_build(pr->r_d > 0, pr->r_d, 0, rho, BAND_RAYS, 0, pr->psi1, pr->phi0, r_max, o, nb, err, len)) {
    size_t l = strlen(err);
    if (pr->ms.r_split > 0)
      snprintf(err + l, len - l, " (the band must stay within r = %.4g um: r_stop and the band's width)",
               pr->ms.r_split * 1e6);
    return -1;
  }
  mesh_sector ms = pr->ms; /* (its r_split: the mesh beyond the line's region is the same at every remesh) */
  char msh[4200];
  util_path(msh, sizeof msh, "%s/film.msh", d->p->dir);
  if (band_mesh(nb, &ms, msh, n1, xy1, nt1, tri1, outer1, map, err, len)) {
    band_free(nb);
    return -1;
  }
  return 0;
}

/* the current mesh replaced by the arrays (the band nb its line band); the
 * film and operator rebuilt on it */
static int adopt_mesh(d3 *d, band *nb, const band_opts *o, const double *rho, double *cp, size_t ncp, int kind,
                      size_t n1, double *xy1, size_t nt1, size_t *tri1, unsigned char *outer1, size_t *map, char *err,
                      size_t len) {
  d->op_prev = d->fm.op; /* freed once the new operator has taken its fixed part (d3_finish) */
  d->fm.op = NULL;
  film_mesh_free(&d->fm);
  free(d->xy), free(d->tri), free(d->outer), free(d->x), free(d->h), free(d->q), free(d->out), free(d->gx);
  d->x = d->h = d->q = d->gx = NULL, d->out = NULL;
  band_free(&d->bd);
  d3_comove_free(d);
  free(d->bnode);
  d->bnode = map;
  d->bd = *nb;
  d->band_o = *o;
  memcpy(d->band_rho, rho, sizeof d->band_rho);
  free(d->band_pts); /* (the curve, if the band was built round one: taken) */
  d->band_pts = cp, d->band_npts = cp ? ncp : 0, d->band_kind = kind;
  d->core_in = nb->w_in, d->core_out = nb->w_out;
  d->n = n1, d->xy = xy1, d->nt = nt1, d->tri = tri1, d->outer = outer1;
  return d3_finish(d, err, len);
}

/* the film x1 (h / h*, P) on the new mesh: its line along the rays moved by
 * more than delta from rho, the old one's (or missing on a ray)? */
static int fv_moved_line(const d3_params *pr, size_t n1, const double *xy1, size_t nt1, const size_t *tri1,
                         const double *x1, const double *rho, double delta) {
  double *h = malloc((n1 ? n1 : 1) * sizeof *h), r1[BAND_RAYS];
  film_contour fc;
  if (!h) return 1;
  for (size_t i = 0; i < n1; i++) h[i] = pr->ph.hstar * x1[i];
  int bad = film_contour_build(n1, xy1, nt1, tri1, h, HCL * pr->ph.hstar, &fc) != 0;
  free(h);
  if (bad) return 1;
  bad = line_rays(pr, &fc, r1) != 0;
  film_contour_free(&fc);
  for (size_t k = 0; k < BAND_RAYS && !bad; k++) bad = !(fabs(r1[k] - rho[k]) <= delta);
  return bad;
}

/* band_line = curve: the film x1 on the new mesh: its line moved by more
 * than delta across the new band nb from the old one's cp? (compared by
 * their offsets' range from nb's centre line) */
static int fv_moved_curve(const d3_params *pr, const band *nb, size_t n1, const double *xy1, size_t nt1,
                          const size_t *tri1, const double *x1, const double *cp, size_t ncp, double delta) {
  double *h = malloc((n1 ? n1 : 1) * sizeof *h), *c1 = NULL, lo0, hi0, lo1, hi1;
  size_t nc1;
  int kind;
  char e[512];
  if (!h) return 1;
  for (size_t i = 0; i < n1; i++) h[i] = pr->ph.hstar * x1[i];
  int bad = defect_curve(pr, n1, xy1, nt1, tri1, h, &c1, &nc1, &kind, NULL, e, sizeof e) != 0;
  free(h);
  if (bad) return 1;
  band_offset(nb, cp, ncp, &lo0, &hi0), band_offset(nb, c1, nc1, &lo1, &hi1);
  free(c1);
  return !(fabs(lo1 - lo0) <= delta && fabs(hi1 - hi0) <= delta);
}

/* the new mesh round the line of the last accepted state: the band, gmsh's
 * mesh of the rest, the film moved onto it conservatively (film/remap.h:
 * h's volume kept to round-off; P, the algebraic unknown, by the same
 * transfer, a first guess that the driver's fixed steps after a regrid
 * relax), the operator rebuilt */
int d3_remesh(d3 *d, double t, const double *x, char *err, size_t len) {
  const d3_params *pr = d->pr;
  double t0 = util_now(), rho[BAND_RAYS], rmin = INFINITY, *cp = NULL, req = 0;
  size_t ncp = 0;
  int kind = 0;
  char e2[1024];
  if (pr->band_curve) { /* the line as a curve */
    if (defect_curve(pr, d->n, d->xy, d->nt, d->tri, d->h, &cp, &ncp, &kind, &req, e2, sizeof e2)) {
      snprintf(err, len, "t = %g s: the line band's curve: %.900s", t, e2);
      return -1;
    }
    for (size_t k = 0; k < BAND_RAYS; k++) rho[k] = NAN;
    /* the spacing along the line within band_angle of the filtered line's
     * smallest radius of curvature (a circle's: its radius, as along rays) */
    double lam0 = fmax(8 * (d->bd.np ? d->bd.s[d->bd.nl - 1] - d->bd.s[d->bd.nl - 2] : pr->ms.lc_fine),
                       4 * (pr->bo.w_in + pr->bo.w_out));
    rmin = band_curve_radius(kind, cp, ncp, pr->phi0, fmin(pr->bo.dt, lam0 / 8), lam0);
    if (!(rmin > 0)) rmin = req;
  } else {
    film_contour fc;
    if (film_contour_build(d->n, d->xy, d->nt, d->tri, d->h, HCL * pr->ph.hstar, &fc)) {
      snprintf(err, len, "t = %g s: out of memory (the contact line)", t);
      return -1;
    }
    int miss = line_rays(pr, &fc, rho);
    film_contour_free(&fc);
    if (miss) {
      snprintf(err, len, "t = %g s: a ray from the spot's centre misses the contact line: no band to build (a spot "
               "not star-shaped about its defect: [film_mesh] band_line = curve)", t);
      return -1;
    }
    for (size_t k = 0; k < BAND_RAYS; k++) rmin = fmin(rmin, rho[k]);
  }
  band_opts o = band_for(pr, rmin);
  /* the line's shape is as good as the mesh it was read from: the case's
   * triangles at first (their imprint filtered out), then the band's */
  o.lam = fmax(8 * (d->bd.np ? d->bd.s[d->bd.nl - 1] - d->bd.s[d->bd.nl - 2] : pr->ms.lc_fine),
               4 * (o.w_in + o.w_out)); /* and wiggles shorter than 4 core widths stay inside the core */
  band nb;
  size_t n1, nt1, *tri1, *map1;
  double *xy1, V0 = film_volume(&d->fm, &pr->ph, x);
  unsigned char *outer1;
  if (band_remesh(d, rho, cp, ncp, kind, &o, &nb, &n1, &xy1, &nt1, &tri1, &outer1, &map1, e2, sizeof e2)) {
    snprintf(err, len, "t = %g s: the line band's mesh: %.900s", t, e2);
    free(cp);
    return -1;
  }
  double *x1 = malloc(2 * n1 * sizeof *x1), theta = 1, *xh = NULL;
  int bad = !x1, fv = pr->band_fv && d->bd.np;
  if (d->comove && !bad) { /* the moving nodes' state is a volume over their reference areas: h / h* */
    bad = !(xh = malloc(2 * d->n * sizeof *xh));
    if (!bad) film_thickness(&d->fm, x, 1, xh), memcpy(xh + d->n, x + d->n, d->n * sizeof *xh), x = xh;
  }
  /* second order from a band (the line resolved across it), h no lower than
   * half its first-order mean (limited), P as it comes; first order from the
   * nucleation mesh, where the line lies within a cell or two and the
   * reconstruction would ring (and from a band, if the second-order
   * transfer moved the line: fv_moved_line) */
  if (!bad && fv) {
    bad = film_remap_fv(d->n, d->xy, d->nt, d->tri, x, n1, xy1, nt1, tri1, 0.5, x1, &theta, NULL, e2, sizeof e2) ||
          film_remap_fv(d->n, d->xy, d->nt, d->tri, x + d->n, n1, xy1, nt1, tri1, 0, x1 + n1, NULL, NULL, e2,
                        sizeof e2);
    if (!bad && (cp ? fv_moved_curve(pr, &nb, n1, xy1, nt1, tri1, x1, cp, ncp, o.delta)
                    : fv_moved_line(pr, n1, xy1, nt1, tri1, x1, rho, o.delta)))
      fv = 0, d->fv_fallbacks++;
  }
  if (!bad && !fv)
    bad = film_remap_cells(d->n, d->xy, d->nt, d->tri, x, n1, xy1, nt1, tri1, x1, NULL, e2, sizeof e2) ||
          film_remap_cells(d->n, d->xy, d->nt, d->tri, x + d->n, n1, xy1, nt1, tri1, x1 + n1, NULL, e2, sizeof e2);
  if (fv && theta < d->theta_min) d->theta_min = theta;
  if (bad) {
    snprintf(err, len, "t = %g s: the transfer to the new mesh: %s", t, x1 ? e2 : "out of memory");
    free(x1), free(xh), free(xy1), free(tri1), free(outer1), free(map1), band_free(&nb), free(cp);
    return -1;
  }
  free(xh);
  d->t_mesh += util_now() - t0;
  if (adopt_mesh(d, &nb, &o, rho, cp, ncp, kind, n1, xy1, nt1, tri1, outer1, map1, err, len)) {
    free(x1);
    return -1;
  }
  memcpy(d->x, x1, 2 * n1 * sizeof *x1);
  free(x1);
  for (size_t i = 0; i < n1; i++) d->h[i] = pr->ph.hstar * d->x[i];
  double dv = fabs(film_volume(&d->fm, &pr->ph, d->x) / V0 - 1);
  if (dv > d->vol_jump) d->vol_jump = dv;
  d->remeshes++;
  d->t_remesh += util_now() - t0;
  if (d->tty) fputc('\n', stderr);
  char lim[96] = "";
  if (fv && theta < 1) snprintf(lim, sizeof lim, ", the second-order transfer limited (theta %.3f)", theta);
  if (pr->band_fv && !fv && d->remeshes > 1)
    snprintf(lim, sizeof lim, ", the first-order transfer (the second-order one moved the line)");
  fprintf(stderr, "wetad: t = %.6g s: line band %zu x %zu (across %.3g nm in a core of %.3g/%.3g um, along %.3g um), "
          "%zu nodes, remeshed in %.1f s%s\n", t, d->bd.np, d->bd.nl, o.delta * 1e9, d->bd.w_in * 1e6, d->bd.w_out * 1e6,
          o.dt * 1e6, n1, util_now() - t0, lim);
  return 0;
}

/* run.h5's /band: the line the current band was built round and its
 * options (nothing without a band) */
int d3_write_band(const d3 *d, hid_t file) {
  int rc = 0;
  hid_t g;
  if (d->bd.np) { /* the line band of the current mesh: --resume builds the same mesh again */
    g = H5Gcreate2(file, "band", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) return -1;
    size_t dims[2] = {BAND_RAYS, 1};
    const band_opts *o = &d->band_o;
    rc |= h5out_dataset(g, "rho", 1, dims, d->band_rho);
    rc |= h5out_attr_double(g, "delta", o->delta) | h5out_attr_double(g, "w_in", o->w_in);
    rc |= h5out_attr_double(g, "w_out", o->w_out) | h5out_attr_double(g, "dt", o->dt);
    rc |= h5out_attr_double(g, "grow", o->grow) | h5out_attr_double(g, "lam", o->lam);
    rc |= h5out_attr_double(g, "blend", o->blend);
    if (d->band_npts) { /* built round the line as a curve (band_line = curve) */
      size_t dc[2] = {d->band_npts, 2};
      rc |= h5out_dataset(g, "curve", 2, dc, d->band_pts) | h5out_attr_double(g, "curve_kind", d->band_kind);
    }
    if (d->comove) { /* the co-moving band: its shifts and reference areas */
      size_t np = d->bd.np, dn[2] = {d->n, 1};
      double *sh = malloc(np * sizeof *sh);
      rc |= !sh;
      for (size_t j = 0; sh && j < np; j++) sh[j] = d3_comove_shift(d, j);
      size_t dp[2] = {np, 1};
      if (sh) rc |= h5out_dataset(g, "shift", 1, dp, sh);
      rc |= h5out_dataset(g, "abar", 1, dn, d->cm_abar);
      free(sh);
    }
    if (d->ray_n) { /* the line's last rays, oldest first (the co-moving band's speeds) */
      size_t dr[2] = {(size_t)d->ray_n, BAND_RAYS}, dtm[2] = {(size_t)d->ray_n, 1};
      double *rt = malloc((size_t)d->ray_n * (BAND_RAYS + 1) * sizeof *rt);
      rc |= !rt;
      for (int m = 0; rt && m < d->ray_n; m++) {
        int a = (d->ray_head - (d->ray_n - 1 - m) + RAY_HIST) % RAY_HIST;
        rt[m] = d->ray_t[a];
        memcpy(rt + d->ray_n + (size_t)m * BAND_RAYS, d->ray_rho + (size_t)a * BAND_RAYS, BAND_RAYS * sizeof *rt);
      }
      if (rt) rc |= h5out_dataset(g, "ray_t", 1, dtm, rt) | h5out_dataset(g, "ray_rho", 2, dr, rt + d->ray_n);
      free(rt);
    }
    H5Gclose(g);
  }
  return rc;
}

/* --resume of a run whose mesh follows the line: its last band from
 * run.h5, the same mesh built again (gmsh is deterministic), the counters;
 * 0 also when the run had no band yet */
static int read_frame_meshes(d3 *d, hid_t f);

int d3_resume_band(d3 *d, hid_t f, char *err, size_t len) {
  double v;
  if (read_frame_meshes(d, f)) {
    snprintf(err, len, "the stored frames' meshes in run.h5 (/frame_meshes) are incomplete");
    return -1;
  }
  if (!h5in_attr_double(f, "remeshes", &v)) d->remeshes = (int)v;
  if (!h5in_attr_double(f, "remesh_volume_change_max", &v)) d->vol_jump = v;
  if (!h5in_attr_double(f, "remesh_transfer_theta_min", &v)) d->theta_min = v;
  if (!h5in_attr_double(f, "remesh_transfer_fallbacks", &v)) d->fv_fallbacks = (int)v;
  if (!h5in_attr_double(f, "wall_remesh_s", &v)) d->t_remesh = v;
  if (!h5in_attr_double(f, "film_nodes_max", &v)) d->n_max = (size_t)v;
  if (!h5in_attr_double(f, "volume_balance_V0", &v)) d->bal.V0 = v;
  if (!h5in_attr_double(f, "volume_balance_out", &v)) d->bal.out = v;
  if (!h5in_attr_double(f, "volume_balance_max", &v)) d->bal.max = v;
  if (H5Lexists(f, "band", H5P_DEFAULT) <= 0) return 0;
  hid_t g = H5Gopen2(f, "band", H5P_DEFAULT);
  int rk, bad = g < 0, moving = !bad && H5Lexists(g, "shift", H5P_DEFAULT) > 0;
  size_t dims[2], ds[2] = {0, 0}, da[2] = {0, 0}, dl[2] = {0, 0};
  double *rho = NULL, *sh = NULL, *abar = NULL, *rt = NULL, *rr = NULL, *cp = NULL, ck = 0;
  size_t dcv[2] = {0, 0};
  band_opts o = {0};
  if (!bad)
    bad = h5in_dataset(g, "rho", &rk, dims, &rho) || dims[0] != BAND_RAYS || h5in_attr_double(g, "delta", &o.delta) ||
          h5in_attr_double(g, "w_in", &o.w_in) || h5in_attr_double(g, "w_out", &o.w_out) ||
          h5in_attr_double(g, "dt", &o.dt) || h5in_attr_double(g, "grow", &o.grow) ||
          h5in_attr_double(g, "lam", &o.lam);
  if (!bad && h5in_attr_double(g, "blend", &o.blend)) o.blend = 0; /* (an older run.h5: none) */
  if (!bad && H5Lexists(g, "curve", H5P_DEFAULT) > 0) /* built round the line as a curve */
    bad = h5in_dataset(g, "curve", &rk, dcv, &cp) || rk != 2 || dcv[1] != 2 || h5in_attr_double(g, "curve_kind", &ck);
  if (!bad && moving)
    bad = h5in_dataset(g, "shift", &rk, ds, &sh) || h5in_dataset(g, "abar", &rk, da, &abar);
  if (!bad && H5Lexists(g, "ray_t", H5P_DEFAULT) > 0) {
    bad = h5in_dataset(g, "ray_t", &rk, dl, &rt) || h5in_dataset(g, "ray_rho", &rk, dims, &rr) ||
          dims[0] != dl[0] || dims[1] != BAND_RAYS;
    for (size_t m = 0; !bad && m < dl[0]; m++) d3_rays_push(d, rt[m], rr + m * BAND_RAYS);
  }
  free(rt), free(rr);
  if (g >= 0) H5Gclose(g);
  band nb;
  size_t n1, nt1, *tri1, *map1 = NULL;
  double *xy1, *mv = NULL;
  unsigned char *outer1;
  int built = !bad;
  if (built && band_remesh(d, rho, cp, dcv[0], (int)ck, &o, &nb, &n1, &xy1, &nt1, &tri1, &outer1, &map1, err, len)) {
    free(rho), free(sh), free(abar), free(cp);
    return -1;
  }
  /* a co-moving band: its nodes where the stored run had them */
  if (!bad && moving) bad = ds[0] != nb.np || da[0] != n1 || !(mv = malloc(2 * nb.np * nb.nl * sizeof *mv)) ||
                            band_move(&nb, sh, mv);
  for (size_t k = 0; !bad && moving && k < nb.np * nb.nl; k++)
    xy1[2 * map1[k]] = mv[2 * k], xy1[2 * map1[k] + 1] = mv[2 * k + 1];
  free(mv);
  if (bad) {
    free(rho), free(sh), free(abar), free(cp);
    if (built) free(xy1), free(tri1), free(outer1), free(map1), band_free(&nb);
    snprintf(err, len, "the stored line band in run.h5 is incomplete or does not fit its mesh");
    return -1;
  }
  int rc = adopt_mesh(d, &nb, &o, rho, cp, dcv[0], (int)ck, n1, xy1, nt1, tri1, outer1, map1, err, len);
  free(rho);
  if (!rc && moving) d->cm_d = sh, d->cm_abar = abar; /* (d3_comove_start) */
  else free(sh), free(abar);
  return rc;
}


/* frames from first on are on the mesh of the nt triangles tri (taken) */
static int push_frame_mesh(d3 *d, size_t first, size_t nt, size_t *tri) {
  size_t k = d->nfm, *f = realloc(d->fm_first, (k + 1) * sizeof *f);
  if (f) d->fm_first = f;
  size_t *c = f ? realloc(d->fm_nt, (k + 1) * sizeof *c) : NULL;
  if (c) d->fm_nt = c;
  size_t **t = c ? realloc(d->fm_tri, (k + 1) * sizeof *t) : NULL;
  if (!t) return free(tri), -1;
  d->fm_tri = t;
  d->fm_first[k] = first, d->fm_nt[k] = nt, d->fm_tri[k] = tri, d->nfm = k + 1;
  return 0;
}

int d3_note_frame_mesh(d3 *d) {
  if (!d->fm_new) return 0;
  size_t *t = malloc(3 * d->nt * sizeof *t);
  if (!t) return -1;
  memcpy(t, d->tri, 3 * d->nt * sizeof *t);
  d->fm_new = 0;
  return push_frame_mesh(d, d->rec.prof.count, d->nt, t);
}

int d3_write_frame_meshes(const d3 *d, hid_t file) {
  if (!d->nfm) return 0;
  hid_t g = H5Gcreate2(file, "frame_meshes", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  int rc = 0;
  for (size_t k = 0; k < d->nfm && !rc; k++) {
    char name[32];
    snprintf(name, sizeof name, "%05zu", k);
    hid_t m = H5Gcreate2(g, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    unsigned long long *t = malloc(3 * d->fm_nt[k] * sizeof *t);
    rc = m < 0 || !t;
    for (size_t i = 0; !rc && i < 3 * d->fm_nt[k]; i++) t[i] = d->fm_tri[k][i];
    if (!rc)
      rc = h5out_dataset_u64(m, "tri", 3 * d->fm_nt[k], t) || h5out_attr_double(m, "first_frame", (double)d->fm_first[k]);
    free(t);
    if (m >= 0) H5Gclose(m);
  }
  H5Gclose(g);
  return rc ? -1 : 0;
}

/* --resume: the stored frames' meshes back (none in an older run.h5) */
static int read_frame_meshes(d3 *d, hid_t f) {
  if (H5Lexists(f, "frame_meshes", H5P_DEFAULT) <= 0) return 0;
  hid_t g = H5Gopen2(f, "frame_meshes", H5P_DEFAULT);
  int rc = g < 0 ? -1 : 0;
  for (size_t k = 0; !rc; k++) {
    char name[32];
    snprintf(name, sizeof name, "%05zu", k);
    if (H5Lexists(g, name, H5P_DEFAULT) <= 0) break;
    hid_t m = H5Gopen2(g, name, H5P_DEFAULT);
    unsigned long long *t = NULL;
    size_t len = 0;
    double first = 0;
    rc = m < 0 || h5in_dataset_u64(m, "tri", &len, &t) || h5in_attr_double(m, "first_frame", &first) || len % 3;
    if (m >= 0) H5Gclose(m);
    size_t *tri = rc ? NULL : malloc((len ? len : 1) * sizeof *tri);
    for (size_t i = 0; tri && i < len; i++) tri[i] = (size_t)t[i];
    free(t);
    rc = rc || !tri || push_frame_mesh(d, (size_t)first, len / 3, tri);
  }
  if (g >= 0) H5Gclose(g);
  return rc ? -1 : 0;
}

void d3_free_frame_meshes(d3 *d) {
  for (size_t k = 0; k < d->nfm; k++) free(d->fm_tri[k]);
  free(d->fm_first), free(d->fm_nt), free(d->fm_tri);
  d->nfm = 0, d->fm_first = d->fm_nt = NULL, d->fm_tri = NULL;
}
