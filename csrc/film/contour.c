/* contour.c -- level sets of P1 fields on triangles (see contour.h). */
#include "film/contour.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/num.h"

/* the crossing of edge (a, b), computed from the edge alone and in the same
 * order for both triangles that share it */
static void crossing(const double *xy, const double *f, size_t a, size_t b, double level, double *p) {
  if (a > b) {
    size_t t = a;
    a = b, b = t;
  }
  double s = (level - f[a]) / (f[b] - f[a]);
  p[0] = xy[2 * a] + s * (xy[2 * b] - xy[2 * a]);
  p[1] = xy[2 * a + 1] + s * (xy[2 * b + 1] - xy[2 * a + 1]);
}

/* the level set's segment in triangle v (its two edge crossings into p[4])
 * if the triangle's vertices lie on both sides of the level: 1, else 0;
 * above[3] (may be NULL) which vertices are at or above it; edge[4] (may
 * be NULL) the crossed edges' nodes, each pair lower node first */
static int tri_segment(const double *xy, const double *f, const size_t *v, double level, int *above, double *p,
                       size_t *edge) {
  int ab[3], na = 0, m = 0;
  for (int k = 0; k < 3; k++) na += ab[k] = f[v[k]] >= level;
  if (above) memcpy(above, ab, sizeof ab);
  if (na == 0 || na == 3) return 0;
  for (int k = 0; k < 3; k++) {
    int k1 = (k + 1) % 3;
    if (ab[k] == ab[k1]) continue;
    if (edge) edge[2 * m] = v[k] < v[k1] ? v[k] : v[k1], edge[2 * m + 1] = v[k] < v[k1] ? v[k1] : v[k];
    crossing(xy, f, v[k], v[k1], level, p + 2 * m++);
  }
  return 1;
}

int film_contour_build(size_t n, const double *xy, size_t nt, const size_t *tri, const double *f, double level,
                       film_contour *c) {
  (void)n;
  memset(c, 0, sizeof *c);
  size_t cap = 64;
  c->xy = malloc(4 * cap * sizeof *c->xy);
  if (!c->xy) return -1;
  for (size_t t = 0; t < nt; t++) {
    double p[4];
    if (!tri_segment(xy, f, tri + 3 * t, level, NULL, p, NULL)) continue;
    if (c->n == cap) {
      double *g = realloc(c->xy, 8 * cap * sizeof *g);
      if (!g) {
        film_contour_free(c);
        return -1;
      }
      c->xy = g, cap *= 2;
    }
    memcpy(c->xy + 4 * c->n++, p, sizeof p);
  }
  return 0;
}

void film_contour_free(film_contour *c) {
  free(c->xy);
  memset(c, 0, sizeof *c);
}

size_t film_contour_ray_from(const film_contour *c, double cx, double cy, double phi, double *r_min, double *r_max) {
  double ex = cos(phi), ey = sin(phi);
  size_t hits = 0, cap = 0;
  double *rs = NULL, lo = INFINITY;
  *r_max = 0;
  for (size_t k = 0; k < c->n; k++) {
    const double *s = c->xy + 4 * k;
    double s0 = s[0] - cx, s1 = s[1] - cy;
    /* s0 + u (s1 - s0) = r e: r = (s0 x d) / (e x d), u = (s0 x e) / (e x d) */
    double dx = s[2] - s[0], dy = s[3] - s[1];
    double den = ex * dy - ey * dx;
    if (den == 0) continue;
    double u = (s0 * ey - s1 * ex) / den;
    double r = (s0 * dy - s1 * dx) / den;
    if (!(u >= -1e-12 && u <= 1 + 1e-12 && r >= 0)) continue;
    int seen = 0; /* an end point shared by two segments is one crossing */
    for (size_t j = 0; j < hits && !seen; j++) seen = fabs(rs[j] - r) <= 1e-9 * fmax(r, rs[j]);
    if (seen) continue;
    if (hits == cap) {
      double *g = realloc(rs, (cap = cap ? 2 * cap : 8) * sizeof *g);
      if (!g) break;
      rs = g;
    }
    rs[hits++] = r;
    *r_max = fmax(*r_max, r), lo = fmin(lo, r);
  }
  free(rs);
  if (r_min) *r_min = hits ? lo : 0;
  return hits;
}

size_t film_contour_ray(const film_contour *c, double phi, double *r_min, double *r_max) {
  return film_contour_ray_from(c, 0, 0, phi, r_min, r_max);
}

size_t film_contour_rays_from(const film_contour *c, double cx, double cy, double psi1, size_t nphi, int inner,
                              double *r) {
  size_t got = 0;
  for (size_t k = 0; k < nphi; k++) {
    double phi = nphi > 1 ? psi1 * (double)k / (double)(nphi - 1) : 0, rin, rout;
    r[k] = NAN;
    if (!film_contour_ray_from(c, cx, cy, phi, &rin, &rout)) continue;
    r[k] = inner ? rin : rout, got++;
  }
  return got;
}

size_t film_contour_rays(const film_contour *c, double phi0, size_t nphi, int inner, double *r) {
  return film_contour_rays_from(c, 0, 0, phi0, nphi, inner, r);
}

int film_contour_ring_from(const film_contour *c, double cx, double cy, double psi1, size_t nphi, int inner,
                           film_ring *out) {
  double *r = malloc((nphi ? nphi : 1) * sizeof *r), lo = INFINITY, hi = 0, sum = 0;
  if (!r) return -1;
  size_t got = film_contour_rays_from(c, cx, cy, psi1, nphi, inner, r);
  for (size_t k = 0; k < nphi; k++)
    if (!isnan(r[k])) lo = fmin(lo, r[k]), hi = fmax(hi, r[k]), sum += r[k];
  free(r);
  *out = (film_ring){.mean = NAN, .lo = NAN, .hi = NAN, .aniso = NAN, .missed = nphi - got};
  if (!got) return -1;
  out->mean = sum / (double)got, out->lo = lo, out->hi = hi, out->aniso = (hi - lo) / out->mean;
  return 0;
}

int film_contour_ring(const film_contour *c, double phi0, size_t nphi, int inner, film_ring *out) {
  return film_contour_ring_from(c, 0, 0, phi0, nphi, inner, out);
}

/* union-find root with path halving */
static size_t uf_root(size_t *up, size_t i) {
  while (up[i] != i) up[i] = up[up[i]], i = up[i];
  return i;
}

size_t film_dry_label(size_t n, size_t nt, const size_t *tri, const double *f, double level, size_t *label) {
  size_t *up = malloc((n ? n : 1) * sizeof *up);
  if (!up) return FILM_WET;
  for (size_t i = 0; i < n; i++) up[i] = i;
  for (size_t t = 0; t < nt; t++)
    for (int k = 0; k < 3; k++) {
      size_t a = tri[3 * t + k], b = tri[3 * t + (k + 1) % 3];
      if (!(f[a] < level && f[b] < level)) continue;
      a = uf_root(up, a), b = uf_root(up, b);
      if (a != b) up[a > b ? a : b] = a < b ? a : b; /* the lower node is the root */
    }
  size_t count = 0;
  for (size_t i = 0; i < n; i++) { /* a root is its component's lowest node: seen before its members */
    if (!(f[i] < level)) {
      label[i] = FILM_WET;
      continue;
    }
    size_t r = uf_root(up, i);
    label[i] = r == i ? count++ : label[r];
  }
  free(up);
  return count;
}

double film_spot_phi_max(const double *xy, size_t nt, const size_t *tri, const double *f, double level,
                         const size_t *label, size_t which) {
  double best = NAN;
  for (size_t t = 0; t < nt; t++) {
    const size_t *v = tri + 3 * t;
    int above[3], mine = 0;
    double p[4];
    if (!tri_segment(xy, f, v, level, above, p, NULL)) continue;
    for (int k = 0; k < 3; k++) mine |= !above[k] && label[v[k]] == which;
    for (int k = 0; mine && k < 2; k++) {
      double phi = atan2(p[2 * k + 1], p[2 * k]);
      if (isnan(best) || phi > best) best = phi;
    }
  }
  return best;
}

/* ---- the level set as curves ------------------------------------------- */

typedef struct {
  size_t a, b, seg; /* a crossed edge (a < b) where segment seg starts */
} edge_start;

static int edge_cmp(const void *x, const void *y) {
  const edge_start *p = x, *q = y;
  return p->a != q->a ? (p->a < q->a ? -1 : 1) : p->b != q->b ? (p->b < q->b ? -1 : 1) : 0;
}

/* the segment starting at edge (a, b), or (size_t)-1 */
static size_t starting_at(const edge_start *es, size_t ns, size_t a, size_t b) {
  edge_start key = {a, b, 0};
  const edge_start *hit = bsearch(&key, es, ns, sizeof *es, edge_cmp);
  return hit ? hit->seg : (size_t)-1;
}

int film_contour_curves(size_t n, const double *xy, size_t nt, const size_t *tri, const double *f, double level,
                        film_curves *c) {
  (void)n;
  memset(c, 0, sizeof *c);
  size_t ns = 0, cap = 64;
  double *p = malloc(4 * cap * sizeof *p);
  size_t *e = malloc(4 * cap * sizeof *e);
  int rc = -1;
  if (!p || !e) goto out;
  /* the segments, each oriented so that its triangle's nodes below the
   * level lie on its left: the level set of a continuous field is then
   * oriented alike in every triangle, and each crossed edge inside the mesh
   * ends one segment and starts the next */
  for (size_t t = 0; t < nt; t++) {
    const size_t *v = tri + 3 * t;
    int above[3];
    double q[4];
    size_t ek[4];
    if (!tri_segment(xy, f, v, level, above, q, ek)) continue;
    double cx = 0, cy = 0;
    int nb = 0;
    for (int k = 0; k < 3; k++)
      if (!above[k]) cx += xy[2 * v[k]], cy += xy[2 * v[k] + 1], nb++;
    cx /= nb, cy /= nb;
    if ((q[2] - q[0]) * (cy - q[1]) - (q[3] - q[1]) * (cx - q[0]) < 0) { /* below on the right: reverse */
      double tq[2] = {q[0], q[1]};
      size_t te[2] = {ek[0], ek[1]};
      q[0] = q[2], q[1] = q[3], q[2] = tq[0], q[3] = tq[1];
      ek[0] = ek[2], ek[1] = ek[3], ek[2] = te[0], ek[3] = te[1];
    }
    if (ns == cap) {
      double *g = realloc(p, 8 * cap * sizeof *g);
      if (g) p = g;
      size_t *h = g ? realloc(e, 8 * cap * sizeof *h) : NULL;
      if (!h) goto out;
      e = h, cap *= 2;
    }
    memcpy(p + 4 * ns, q, sizeof q), memcpy(e + 4 * ns, ek, sizeof ek), ns++;
  }
  edge_start *es = malloc((ns ? ns : 1) * sizeof *es);
  unsigned char *used = calloc(ns ? ns : 1, 1), *is_next = calloc(ns ? ns : 1, 1);
  c->start = malloc((ns + 1) * sizeof *c->start);
  c->xy = malloc(2 * (2 * ns + 1) * sizeof *c->xy); /* at most one point more than segments per curve */
  c->closed = malloc((ns ? ns : 1) * sizeof *c->closed);
  if (!es || !used || !is_next || !c->start || !c->xy || !c->closed) {
    free(es), free(used), free(is_next);
    goto out;
  }
  for (size_t k = 0; k < ns; k++) es[k] = (edge_start){e[4 * k], e[4 * k + 1], k};
  qsort(es, ns, sizeof *es, edge_cmp);
  for (size_t k = 0; k < ns; k++) { /* a segment that some segment leads into */
    size_t nx = starting_at(es, ns, e[4 * k + 2], e[4 * k + 3]);
    if (nx != (size_t)-1) is_next[nx] = 1;
  }
  /* open curves first (from a segment nothing leads into: its start on the
   * mesh's boundary), then the closed ones */
  size_t np = 0;
  for (int pass = 0; pass < 2; pass++)
    for (size_t k0 = 0; k0 < ns; k0++) {
      if (used[k0] || (pass == 0 && is_next[k0])) continue;
      c->start[c->n] = np;
      c->xy[2 * np] = p[4 * k0], c->xy[2 * np + 1] = p[4 * k0 + 1], np++;
      size_t k = k0;
      while (k != (size_t)-1 && !used[k]) {
        used[k] = 1;
        c->xy[2 * np] = p[4 * k + 2], c->xy[2 * np + 1] = p[4 * k + 3], np++;
        k = starting_at(es, ns, e[4 * k + 2], e[4 * k + 3]);
      }
      c->closed[c->n] = k == k0;
      if (c->closed[c->n]) np--; /* the first point is not repeated */
      c->n++;
    }
  c->start[c->n] = np;
  free(es), free(used), free(is_next);
  rc = 0;
out:
  free(p), free(e);
  if (rc) film_curves_free(c);
  return rc;
}

void film_curves_free(film_curves *c) {
  free(c->start), free(c->xy), free(c->closed);
  memset(c, 0, sizeof *c);
}

double film_curve_length(const film_curves *c, size_t k) {
  size_t a = c->start[k], b = c->start[k + 1];
  double len = 0;
  for (size_t i = a; i + 1 < b; i++)
    len += hypot(c->xy[2 * i + 2] - c->xy[2 * i], c->xy[2 * i + 3] - c->xy[2 * i + 1]);
  if (c->closed[k] && b > a)
    len += hypot(c->xy[2 * a] - c->xy[2 * (b - 1)], c->xy[2 * a + 1] - c->xy[2 * (b - 1) + 1]);
  return len;
}

double film_curve_area(const film_curves *c, size_t k) {
  size_t a = c->start[k], b = c->start[k + 1];
  double s = 0;
  for (size_t i = a; i < b; i++) { /* the polygon closed by its chord (b - 1 -> a) */
    size_t j = i + 1 < b ? i + 1 : a;
    s += c->xy[2 * i] * c->xy[2 * j + 1] - c->xy[2 * j] * c->xy[2 * i + 1];
  }
  return s / 2;
}

int film_curve_holds(const film_curves *c, size_t k, double x, double y) {
  size_t a = c->start[k], b = c->start[k + 1];
  int in = 0;
  for (size_t i = a; i < b; i++) in ^= num_ray_crosses(c->xy + 2 * i, c->xy + 2 * (i + 1 < b ? i + 1 : a), x, y);
  return in;
}
