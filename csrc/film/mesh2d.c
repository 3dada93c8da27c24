/* mesh2d.c -- the film on a triangle mesh of the contact plane (the 3-D
 * models, issue 19): the node/edge graph of film.h from triangles.
 *
 * Vertex-centred finite volumes on the median dual: node i's control
 * volume is a third of every triangle it belongs to (the lumped P1 mass,
 * so that sum_i a_i q_i integrates the P1 interpolant of q exactly); edge
 * e's transmissibility is the cotangent weight w_e = (cot a + cot b) / 2 of
 * the angles a, b opposite it in its (one or two) triangles, the P1 finite
 * element Laplacian, which equals Voronoi face length / edge length on a
 * Delaunay mesh; the face length is l_e = w_e |e|.  A boundary without
 * Dirichlet nodes is a mirror plane: no flux crosses it (Eq. 2.11). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/num.h"
#include "film/film.h"

static int cmp_edge(const void *x, const void *y) {
  const film_side *p = x, *q = y;
  if (p->a != q->a) return p->a < q->a ? -1 : 1;
  if (p->b != q->b) return p->b < q->b ? -1 : 1;
  return 0;
}

film_side *film_tri_sides(size_t nt, const size_t *tri) {
  film_side *k = malloc((nt ? 3 * nt : 1) * sizeof *k);
  if (!k) return NULL;
  for (size_t t = 0; t < nt; t++)
    for (size_t j = 0; j < 3; j++) {
      size_t i0 = tri[3 * t + j], i1 = tri[3 * t + (j + 1) % 3];
      k[3 * t + j] = (film_side){i0 < i1 ? i0 : i1, i0 < i1 ? i1 : i0, 3 * t + j};
    }
  qsort(k, 3 * nt, sizeof *k, cmp_edge);
  return k;
}

int film_mesh_tri(film_mesh *fm, size_t n, const double *xy, size_t nt, const size_t *tri,
                  const unsigned char *dirichlet, const double *s, const double *zd, size_t *n_negative) {
  memset(fm, 0, sizeof *fm);
  if (n < 3 || nt < 1) return -1;
  film_graph *g = &fm->g;
  film_side *k = NULL;
  double *cw = malloc(3 * nt * sizeof *cw);
  g->n = n;
  g->a = calloc(n, sizeof *g->a);
  g->x = malloc(2 * n * sizeof *g->x);
  g->dirichlet = calloc(n, 1);
  fm->topo.s = malloc(n * sizeof *fm->topo.s);
  fm->topo.zd = malloc(n * sizeof *fm->topo.zd);
  int rc = -1;
  if (!cw || !g->a || !g->x || !g->dirichlet || !fm->topo.s || !fm->topo.zd) goto done;
  memcpy(g->x, xy, 2 * n * sizeof *xy);
  memcpy(fm->topo.s, s, n * sizeof *s);
  memcpy(fm->topo.zd, zd, n * sizeof *zd);
  if (dirichlet) memcpy(g->dirichlet, dirichlet, n);
  for (size_t t = 0; t < nt; t++) {
    const size_t *v = tri + 3 * t;
    const double *p0 = xy + 2 * v[0], *p1 = xy + 2 * v[1], *p2 = xy + 2 * v[2];
    double A = 0.5 * fabs((p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]));
    if (!(A > 0) || v[0] >= n || v[1] >= n || v[2] >= n) goto done; /* degenerate or out of range */
    for (int j = 0; j < 3; j++) {
      size_t i0 = v[j], i1 = v[(j + 1) % 3], i2 = v[(j + 2) % 3]; /* edge (i0, i1), opposite i2 */
      g->a[i0] += A / 3;
      cw[3 * t + j] = 0.5 * num_cot(xy + 2 * i2, xy + 2 * i0, xy + 2 * i1);
    }
  }
  if (!(k = film_tri_sides(nt, tri))) goto done;
  size_t ne = 0;
  for (size_t i = 0; i < 3 * nt; i++) ne += !i || cmp_edge(&k[i], &k[i - 1]);
  g->ne = ne;
  g->e = malloc(2 * ne * sizeof *g->e);
  g->w = calloc(ne, sizeof *g->w);
  g->lf = malloc(ne * sizeof *g->lf);
  g->nt = nt;
  g->tri = malloc(3 * nt * sizeof *g->tri);
  g->tri_e = malloc(3 * nt * sizeof *g->tri_e);
  if (!g->e || !g->w || !g->lf || !g->tri || !g->tri_e) goto done;
  memcpy(g->tri, tri, 3 * nt * sizeof *tri);
  size_t e = (size_t)-1, neg = 0;
  for (size_t i = 0; i < 3 * nt; i++) {
    if (!i || cmp_edge(&k[i], &k[i - 1])) e++, g->e[2 * e] = k[i].a, g->e[2 * e + 1] = k[i].b;
    g->w[e] += cw[k[i].k];
    g->tri_e[k[i].k] = e;
  }
  for (e = 0; e < ne; e++) {
    const double *pa = xy + 2 * g->e[2 * e], *pb = xy + 2 * g->e[2 * e + 1];
    g->lf[e] = g->w[e] * hypot(pb[0] - pa[0], pb[1] - pa[1]);
    neg += g->w[e] < 0;
  }
  if (n_negative) *n_negative = neg;
  rc = 0;
done:
  free(k), free(cw);
  if (rc) film_mesh_free(fm);
  return rc;
}

int film_mesh_grid(film_mesh *fm, size_t nx, size_t ny, double dx, double dy, const double *s, const double *zd) {
  memset(fm, 0, sizeof *fm);
  if (nx < 2 || ny < 3 || !(dx > 0) || !(dy > 0)) return -1;
  film_graph *g = &fm->g;
  size_t n = nx * ny, ne = (nx - 1) * ny + nx * ny;
  g->n = n, g->ne = ne;
  g->a = malloc(n * sizeof *g->a), g->x = malloc(2 * n * sizeof *g->x), g->dirichlet = calloc(n, 1);
  g->e = malloc(2 * ne * sizeof *g->e), g->w = malloc(ne * sizeof *g->w), g->lf = malloc(ne * sizeof *g->lf);
  fm->topo.s = malloc(n * sizeof *fm->topo.s), fm->topo.zd = malloc(n * sizeof *fm->topo.zd);
  if (!g->a || !g->x || !g->dirichlet || !g->e || !g->w || !g->lf || !fm->topo.s || !fm->topo.zd) {
    film_mesh_free(fm);
    return -1;
  }
  memcpy(fm->topo.s, s, n * sizeof *s);
  memcpy(fm->topo.zd, zd, n * sizeof *zd);
  size_t e = 0;
  for (size_t i = 0; i < nx; i++) {
    double half = i == 0 || i + 1 == nx ? 0.5 : 1; /* the mirror planes cut their nodes' cells in half */
    for (size_t j = 0; j < ny; j++) {
      size_t k = i * ny + j;
      g->a[k] = half * dx * dy, g->x[2 * k] = (double)i * dx, g->x[2 * k + 1] = (double)j * dy;
      if (i + 1 < nx) g->e[2 * e] = k, g->e[2 * e + 1] = k + ny, g->lf[e] = dy, g->w[e] = dy / dx, e++;
      g->e[2 * e] = k, g->e[2 * e + 1] = i * ny + (j + 1) % ny; /* periodic in y */
      g->lf[e] = half * dx, g->w[e] = half * dx / dy, e++;
    }
  }
  return 0;
}

/* twice the signed area of the quadrilateral p0 p1 p2 p3 (shoelace) */
static double quad2(const double *p0, const double *p1, const double *p2, const double *p3) {
  const double *p[4] = {p0, p1, p2, p3};
  double s = 0;
  for (int k = 0; k < 4; k++) s += p[k][0] * p[(k + 1) % 4][1] - p[(k + 1) % 4][0] * p[k][1];
  return s;
}

/* Node v_j's median-dual part of a counter-clockwise triangle is the
 * quadrilateral v_j, m (mid-side j), c (centroid), m' (mid-side j - 1); its
 * area change is the sum over its sides a -> b of the quadrilateral
 * (a, a_new, b_new, b) (the polygon identity), and the segment m -> c is the
 * face of side j's edge, which v_{j+1}'s part has reversed; the sides on
 * the triangle's own edges belong to v_j's control volume on both sides of
 * an interior edge. */
int film_face_swept(const film_mesh *fm, const double *xy0, double *S) {
  const film_graph *g = &fm->g;
  if (!g->tri || !g->tri_e) return -1;
  memset(S, 0, g->ne * sizeof *S);
  for (size_t t = 0; t < g->nt; t++) {
    const size_t *v = g->tri + 3 * t;
    double c0[2] = {0, 0}, c1[2] = {0, 0};
    for (int j = 0; j < 3; j++)
      for (int d = 0; d < 2; d++) c0[d] += xy0[2 * v[j] + d] / 3, c1[d] += g->x[2 * v[j] + d] / 3;
    const double *a = xy0 + 2 * v[0], *b = xy0 + 2 * v[1], *q = xy0 + 2 * v[2];
    double orient = (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]) > 0 ? 1 : -1;
    for (int j = 0; j < 3; j++) {
      size_t i0 = v[j], i1 = v[(j + 1) % 3], e = g->tri_e[3 * t + j];
      double m0[2], m1[2];
      for (int d = 0; d < 2; d++)
        m0[d] = 0.5 * (xy0[2 * i0 + d] + xy0[2 * i1 + d]), m1[d] = 0.5 * (g->x[2 * i0 + d] + g->x[2 * i1 + d]);
      double gain = 0.5 * orient * quad2(m0, m1, c1, c0); /* v_j's */
      S[e] += g->e[2 * e] == i0 ? gain : -gain;
    }
  }
  return 0;
}
