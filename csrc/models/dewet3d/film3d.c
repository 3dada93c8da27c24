/* film3d.c -- model dewetting_3d's film on the current nodes: the gap
 * shape and defect at the nodes' positions, the operator (half-space
 * H-matrix + the FE correction) with the blocks that did not change taken
 * from the last one, the mirror-plane output nodes.  Used at every remesh
 * (band3d.c) and at every geometry of the co-moving band (comove3d.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util.h"
#include "models/dewet3d/dewet3d_int.h"
#include "solid/filmop.h"
#include "solid/trisurf.h"

/* the nodes on the mirror plane phi = 0 (d->out), by radius */
static size_t mirror_nodes(d3 *d) {
  size_t k = 0;
  for (size_t i = 0; i < d->n; i++)
    if (fabs(d->xy[2 * i + 1]) <= 1e-9 * d->pr->ms.R_out && d->xy[2 * i] >= 0) d->out[k++] = i;
  for (size_t a = 1; a < k; a++) /* insertion sort by x: a few hundred nodes */
    for (size_t b = a; b > 0 && d->xy[2 * d->out[b - 1]] > d->xy[2 * d->out[b]]; b--) {
      size_t tmp = d->out[b];
      d->out[b] = d->out[b - 1], d->out[b - 1] = tmp;
    }
  return k;
}

/* the film on the current nodes (d->xy, tri, outer): its gap shape and
 * defect, the operator (the blocks between nodes that keep their hats taken
 * from the last operator), the mirror-plane nodes; d->gx */
int d3_film(d3 *d, char *err, size_t len) {
  d3_params *pr = d->pr;
  const filmop *fop = d->fop;
  size_t n = d->n;
  double *s = malloc(n * sizeof *s), *zd = malloc(n * sizeof *zd), t0;
  int rc = -1;
  if (!s || !zd) {
    snprintf(err, len, "out of memory (%zu film nodes)", n);
    goto done;
  }
  for (size_t i = 0; i < n; i++) {
    double r = hypot(d->xy[2 * i], d->xy[2 * i + 1]);
    d->gx[i] = d->xy[2 * i];
    s[i] = pr->R - sqrt(pr->R * pr->R - r * r);
    /* Eq. 2.13 with r and r_d points of the plane, r_d = (r_d, 0) on the mirror plane phi = 0 */
    zd[i] = pr->dh * film_fhs(1 - 2 * hypot(d->xy[2 * i] - pr->r_d, d->xy[2 * i + 1]) / pr->w_d);
  }
  if (film_mesh_tri(&d->fm, n, d->xy, d->nt, d->tri, d->outer, s, zd, NULL)) {
    snprintf(err, len, "the film mesh (%zu nodes) has a degenerate triangle", n);
    goto done;
  }
  t0 = util_now();
  int mirrors = (int)lround(180 / pr->ms.phi0); /* images of the sector pi / m (trisurf.h); 360 deg: none */
  /* the tangential part (the Couette term) with the hemisphere, as model A's; the
   * half-space alone has none (elastic = halfspace, model A's too) */
  size_t ne = fop && pr->couette ? d->fm.g.ne : 0;
  /* the nodes that keep their hats: beyond r_split at a remesh
   * (geo/film_sector.geo meshes that part first, the same each time), all
   * but the band's as the co-moving band moves (comove3d.c) */
  unsigned char *fixed = NULL;
  if (d->comove && (fixed = malloc(n))) {
    memset(fixed, 1, n);
    for (size_t k = 0; k < d->bd.np * d->bd.nl; k++) fixed[d->bnode[k]] = 0;
  } else if (pr->line_band && pr->ms.r_split > 0 && (fixed = malloc(n))) {
    for (size_t i = 0; i < n; i++) fixed[i] = hypot(d->xy[2 * i], d->xy[2 * i + 1]) > pr->ms.r_split * (1 + 1e-9);
  }
  surfop *op = surfop_trisurf_part(n, d->xy, d->nt, d->tri, pr->ms.phi0 >= 360 ? 0 : mirrors, pr->Y, pr->nu, ne,
                                   ne ? d->fm.g.e : NULL, NULL, fixed, d->op_prev ? d->hop : NULL, &d->hs, err, len);
  free(fixed);
  surfop_free(d->op_prev);
  d->op_prev = NULL;
  if (!op) goto done;
  d->hop = op;
  d->reused_blocks += d->hs.reused_blocks;
  if (fop) {
    surfop *w = surfop_axicorr(op, fop, n, d->xy, d->nt, d->tri, pr->phi0);
    if (!w) {
      surfop_free(op);
      snprintf(err, len, "out of memory (the FE correction)");
      goto done;
    }
    op = w;
  }
  d->fm.op = op;
  d->t_op += util_now() - t0;
  d->nmir = mirror_nodes(d);
  rc = 0;
done:
  free(s), free(zd);
  return rc;
}

/* the film and operator on the current mesh (d->xy, tri, outer), and the
 * state arrays (x not filled) */
int d3_finish(d3 *d, char *err, size_t len) {
  size_t n = d->n;
  if (n > d->n_max) d->n_max = n;
  d->x = malloc(2 * n * sizeof *d->x), d->h = malloc(n * sizeof *d->h), d->q = malloc(n * sizeof *d->q);
  d->out = malloc(n * sizeof *d->out), d->gx = malloc(n * sizeof *d->gx);
  if (!d->x || !d->h || !d->q || !d->out || !d->gx) {
    snprintf(err, len, "out of memory (%zu film nodes)", n);
    return -1;
  }
  if (d3_film(d, err, len)) return -1;
  d->fm_new = 1;
  return 0;
}

