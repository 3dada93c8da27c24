/* hmat.c -- hierarchical matrix by cluster tree and ACA (see hmat.h). */
#include "solid/hmat.h"

#include "base/util.h"

#include <math.h>
#include <petscsys.h>
#include <petscblaslapack.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  size_t off, cnt;    /* the range of the tree ordering */
  double cx, cy, rad; /* enclosing disc, grown by the nodes' support */
  long kid[2];        /* children, -1 at a leaf */
} hcluster;

typedef struct {
  size_t r0, nr, c0, nc; /* ranges of the tree ordering */
  size_t k;              /* rank; (size_t)-1 = dense */
  double *a;             /* dense nr x nc row-major, or U (nr x k) then V (nc x k), column-major */
} hblock;

struct hmat {
  size_t n;
  size_t *perm; /* tree position -> caller's node */
  hcluster *cl;
  size_t ncl, capcl;
  hblock *bl;
  size_t nbl, capbl;
  double *qt, *ut; /* work: q and u in tree order */
  /* build */
  const double *xy, *ext;
  hmat_fill_fn fill;
  void *ctx;
  hmat_opts o;
  int fail;
  char *err;
  size_t len;
  /* the part kept for a later build (hmat_build_part): the nf fixed nodes
   * first in the tree order (cluster 1 their root), their positions and
   * support radii in that order (3 nf), and the blocks between them,
   * bl[ffb0 .. ffb1) */
  size_t nf, ffb0, ffb1, reused;
  double *fsig;
  /* the product's order (hmat_apply): the blocks by row range, ord[rb[k] ..
   * rb[k + 1]) those whose rows lie in range k of the tree order (the
   * clusters at depth RANGE_DEPTH), then ord[rb[nrg] .. nbl) those spanning
   * ranges; rbytes[k] the stored numbers of range k's blocks */
  size_t *ord, *rb, nrg;
  double *rbytes;
};

#define RANGE_DEPTH 5

#define DENSE ((size_t)-1)

static const double *g_xy; /* qsort's key (the build is not reentrant across threads) */
static int g_axis;
/* by the split axis, ties by the other: a set of nodes is ordered the same
 * whatever the caller's numbering (the fixed part of hmat_build_part) */
static int cmp_axis(const void *a, const void *b) {
  const double *p = g_xy + 2 * *(const size_t *)a, *q = g_xy + 2 * *(const size_t *)b;
  double x = p[g_axis], y = q[g_axis];
  if (x != y) return (x > y) - (x < y);
  x = p[1 - g_axis], y = q[1 - g_axis];
  return (x > y) - (x < y);
}

/* the enclosing disc of the tree range [off, off + cnt), grown by the
 * nodes' support; the bounding box's sides to w, h */
static hcluster disc(const hmat *H, size_t off, size_t cnt, double *w, double *h) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, e = 0;
  for (size_t p = off; p < off + cnt; p++) {
    const double *x = H->xy + 2 * H->perm[p];
    x0 = fmin(x0, x[0]), x1 = fmax(x1, x[0]), y0 = fmin(y0, x[1]), y1 = fmax(y1, x[1]);
    if (H->ext) e = fmax(e, H->ext[H->perm[p]]);
  }
  *w = x1 - x0, *h = y1 - y0;
  return (hcluster){.off = off, .cnt = cnt, .cx = 0.5 * (x0 + x1), .cy = 0.5 * (y0 + y1),
                    .rad = 0.5 * hypot(x1 - x0, y1 - y0) + e, .kid = {-1, -1}};
}

static long new_cluster(hmat *H) {
  if (H->ncl == H->capcl) {
    size_t cap = H->capcl ? 2 * H->capcl : 64;
    hcluster *c = realloc(H->cl, cap * sizeof *c);
    if (!c) return H->fail = 1, -1;
    H->cl = c, H->capcl = cap;
  }
  return (long)H->ncl++;
}

static long build_tree(hmat *H, size_t off, size_t cnt) {
  long id = new_cluster(H);
  if (id < 0) return -1;
  double w, h;
  hcluster c = disc(H, off, cnt, &w, &h);
  if (cnt > H->o.leaf) {
    g_xy = H->xy, g_axis = (h > w);
    qsort(H->perm + off, cnt, sizeof *H->perm, cmp_axis);
    size_t half = cnt / 2;
    c.kid[0] = build_tree(H, off, half);
    c.kid[1] = build_tree(H, off + half, cnt - half);
  }
  H->cl[id] = c;
  return id;
}

/* the smallest distance between the discs of a and of the images of b */
static double image_dist(const hmat *H, const hcluster *a, const hcluster *b) {
  int m = H->o.m, ng = m > 0 ? 2 * m : 1;
  double rb = hypot(b->cx, b->cy), tb = atan2(b->cy, b->cx), d = INFINITY;
  for (int g = 0; g < ng; g++) {
    double t = m > 0 ? (g < m ? tb + 2 * M_PI * g / m : -tb + 2 * M_PI * (g - m) / m) : tb;
    double bx = m > 0 ? rb * cos(t) : b->cx, by = m > 0 ? rb * sin(t) : b->cy;
    d = fmin(d, hypot(a->cx - bx, a->cy - by));
  }
  return d - a->rad - b->rad;
}

static hblock *new_block(hmat *H, const hcluster *a, const hcluster *b) {
  if (H->nbl == H->capbl) {
    size_t cap = H->capbl ? 2 * H->capbl : 256;
    hblock *x = realloc(H->bl, cap * sizeof *x);
    if (!x) return H->fail = 1, NULL;
    H->bl = x, H->capbl = cap;
  }
  hblock *B = &H->bl[H->nbl++];
  *B = (hblock){.r0 = a->off, .nr = a->cnt, .c0 = b->off, .nc = b->cnt, .k = DENSE};
  return B;
}

static int fill_dense(hmat *H, hblock *B) {
  B->k = DENSE;
  free(B->a);
  B->a = malloc(B->nr * B->nc * sizeof *B->a);
  if (!B->a) return H->fail = 1, -1;
  H->fill(H->ctx, H->perm + B->r0, B->nr, H->perm + B->c0, B->nc, B->a);
  return 0;
}

/* QR of the m x k column-major A in place; R (k x k, upper, column-major)
 * to R; A becomes Q.  0 or -1 */
static int qr(double *A, size_t m, size_t k, double *R, double *work, size_t lwork) {
  PetscBLASInt bm = (PetscBLASInt)m, bk = (PetscBLASInt)k, lw = (PetscBLASInt)lwork, info = 0;
  double *tau = work;
  LAPACKgeqrf_(&bm, &bk, A, &bm, tau, work + k, &lw, &info);
  if (info) return -1;
  for (size_t j = 0; j < k; j++)
    for (size_t i = 0; i < k; i++) R[j * k + i] = i <= j ? A[j * m + i] : 0;
  LAPACKorgqr_(&bm, &bk, &bk, A, &bm, tau, work + k, &lw, &info);
  return info ? -1 : 0;
}

/* U V^T (nr x k, nc x k) to the smallest rank whose discarded singular
 * values are below eps of the Frobenius norm */
static int recompress(hmat *H, hblock *B) {
  size_t nr = B->nr, nc = B->nc, k = B->k;
  if (k < 2) return 0;
  double *U = B->a, *V = B->a + nr * k;
  size_t lwork = 64 * (nr + nc + k) + 5 * k;
  double *Ru = malloc(k * k * sizeof *Ru), *Rv = malloc(k * k * sizeof *Rv), *M = malloc(k * k * sizeof *M);
  double *S = malloc(k * sizeof *S), *W = malloc(k * k * sizeof *W), *Zt = malloc(k * k * sizeof *Zt);
  double *work = malloc((lwork + k) * sizeof *work);
  int rc = -1;
  if (!Ru || !Rv || !M || !S || !W || !Zt || !work) goto done;
  if (qr(U, nr, k, Ru, work, lwork) || qr(V, nc, k, Rv, work, lwork)) goto done;
  /* M = Ru Rv^T (column-major) */
  for (size_t j = 0; j < k; j++)
    for (size_t i = 0; i < k; i++) {
      double s = 0;
      for (size_t l = 0; l < k; l++) s += Ru[l * k + i] * Rv[l * k + j];
      M[j * k + i] = s;
    }
  PetscBLASInt bk = (PetscBLASInt)k, lw = (PetscBLASInt)lwork, info = 0;
  LAPACKgesvd_("A", "A", &bk, &bk, M, &bk, S, W, &bk, Zt, &bk, work, &lw, &info);
  if (info) goto done;
  double tot = 0, tail = 0;
  for (size_t i = 0; i < k; i++) tot += S[i] * S[i];
  size_t r = k;
  while (r > 1 && tail + S[r - 1] * S[r - 1] <= H->o.eps * H->o.eps * tot) tail += S[r - 1] * S[r - 1], r--;
  /* U' = Q_U W_r S_r, V' = Q_V Z_r */
  double *a = malloc((nr + nc) * r * sizeof *a);
  if (!a) goto done;
  for (size_t l = 0; l < r; l++) {
    for (size_t i = 0; i < nr; i++) {
      double s = 0;
      for (size_t p = 0; p < k; p++) s += U[p * nr + i] * W[l * k + p];
      a[l * nr + i] = s * S[l];
    }
    for (size_t i = 0; i < nc; i++) {
      double s = 0;
      for (size_t p = 0; p < k; p++) s += V[p * nc + i] * Zt[p * k + l]; /* Z(p, l) = VT(l, p) */
      a[nr * r + l * nc + i] = s;
    }
  }
  free(B->a);
  B->a = a, B->k = r;
  rc = 0;
done:
  free(Ru), free(Rv), free(M), free(S), free(W), free(Zt), free(work);
  return rc;
}

/* ACA with partial pivoting; falls back to dense when the rank would pass
 * half the block's smaller side */
static int aca(hmat *H, hblock *B) {
  size_t nr = B->nr, nc = B->nc, kmax = (nr < nc ? nr : nc) / 2;
  /* a block that a rank-12 factorization would not beat is stored dense
   * directly (ACA would compute most of it and then fall back) */
  if (kmax < 1 || nr * nc <= 12 * (nr + nc)) return fill_dense(H, B);
  const size_t *R = H->perm + B->r0, *C = H->perm + B->c0;
  double *U = malloc(nr * kmax * sizeof *U), *V = malloc(nc * kmax * sizeof *V);
  double *row = malloc(nc * sizeof *row), *col = malloc(nr * sizeof *col);
  unsigned char *used = calloc(nr, 1);
  if (!U || !V || !row || !col || !used) {
    free(U), free(V), free(row), free(col), free(used);
    return H->fail = 1, -1;
  }
  size_t k = 0, ri = 0, tries = 0;
  double norm2 = 0;
  int conv = 0;
  while (k < kmax) {
    used[ri] = 1;
    H->fill(H->ctx, &R[ri], 1, C, nc, row);
    for (size_t l = 0; l < k; l++) {
      double u = U[l * nr + ri];
      if (u != 0)
        for (size_t j = 0; j < nc; j++) row[j] -= u * V[l * nc + j];
    }
    size_t J = 0;
    for (size_t j = 1; j < nc; j++)
      if (fabs(row[j]) > fabs(row[J])) J = j;
    if (!(fabs(row[J]) > 0)) { /* an exhausted row: try another */
      size_t nxt = nr;
      for (size_t i = 0; i < nr; i++)
        if (!used[i]) {
          nxt = i;
          break;
        }
      if (nxt == nr || ++tries > 3) {
        conv = 1;
        break;
      }
      ri = nxt;
      continue;
    }
    double piv = row[J];
    double *v = V + k * nc, *u = U + k * nr;
    for (size_t j = 0; j < nc; j++) v[j] = row[j] / piv;
    H->fill(H->ctx, R, nr, &C[J], 1, col);
    for (size_t l = 0; l < k; l++) {
      double vl = V[l * nc + J];
      if (vl != 0)
        for (size_t i = 0; i < nr; i++) col[i] -= vl * U[l * nr + i];
    }
    memcpy(u, col, nr * sizeof *u);
    double uu = 0, vv = 0;
    for (size_t i = 0; i < nr; i++) uu += u[i] * u[i];
    for (size_t j = 0; j < nc; j++) vv += v[j] * v[j];
    double cross = 0;
    for (size_t l = 0; l < k; l++) {
      double a = 0, b = 0;
      for (size_t i = 0; i < nr; i++) a += u[i] * U[l * nr + i];
      for (size_t j = 0; j < nc; j++) b += v[j] * V[l * nc + j];
      cross += a * b;
    }
    norm2 += uu * vv + 2 * cross;
    k++;
    if (uu * vv <= H->o.eps * H->o.eps * norm2) {
      conv = 1;
      break;
    }
    size_t nxt = nr;
    double best = -1;
    for (size_t i = 0; i < nr; i++)
      if (!used[i] && fabs(u[i]) > best) best = fabs(u[i]), nxt = i;
    if (nxt == nr) {
      conv = 1;
      break;
    }
    ri = nxt;
  }
  free(row), free(col), free(used);
  if (!conv || k == 0) {
    free(U), free(V);
    return fill_dense(H, B);
  }
  free(B->a);
  B->a = malloc((nr + nc) * k * sizeof *B->a);
  if (!B->a) {
    free(U), free(V);
    return H->fail = 1, -1;
  }
  memcpy(B->a, U, nr * k * sizeof *U);
  memcpy(B->a + nr * k, V, nc * k * sizeof *V);
  B->k = k;
  free(U), free(V);
  return recompress(H, B);
}

static void build_blocks(hmat *H, long a, long b);

/* the blocks between the fixed nodes (clusters a = b = 1): moved from the
 * previous build when its fixed nodes are these, computed otherwise */
static void fixed_blocks(hmat *H, hmat *old) {
  H->ffb0 = H->nbl;
  size_t nf = H->nf;
  int same = old && old->nf == nf && old->fsig && old->ffb1 > old->ffb0;
  for (size_t p = 0; same && p < 3 * nf; p++)
    if (old->fsig[p] != H->fsig[p]) same = 0;
  if (!same) {
    build_blocks(H, 1, 1);
  } else {
    for (size_t b = old->ffb0; b < old->ffb1 && !H->fail; b++) {
      hblock *B = new_block(H, &H->cl[1], &H->cl[1]);
      if (!B) break;
      *B = old->bl[b];
      old->bl[b].a = NULL; /* now H's */
    }
    old->ffb1 = old->ffb0; /* old is consumed: only hmat_free it */
    H->reused = H->nbl - H->ffb0;
  }
  H->ffb1 = H->nbl;
}

static void build_blocks(hmat *H, long a, long b) {
  if (H->fail) return;
  const hcluster *A = &H->cl[a], *Bc = &H->cl[b];
  double d = image_dist(H, A, Bc), diam = 2 * fmax(A->rad, Bc->rad);
  if (d > 0 && diam <= H->o.eta * d) {
    hblock *B = new_block(H, A, Bc);
    if (B) aca(H, B);
    return;
  }
  int la = A->kid[0] < 0, lb = Bc->kid[0] < 0;
  if (la && lb) {
    hblock *B = new_block(H, A, Bc);
    if (B) fill_dense(H, B);
    return;
  }
  long ka[2] = {a, -1}, kb[2] = {b, -1};
  if (!la) ka[0] = A->kid[0], ka[1] = A->kid[1];
  if (!lb) kb[0] = Bc->kid[0], kb[1] = Bc->kid[1];
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++)
      if (ka[i] >= 0 && kb[j] >= 0) build_blocks(H, ka[i], kb[j]);
}

/* the root split by the flag (the fixed nodes first, cluster 1, then the
 * rest) instead of by geometry; the fixed nodes' signature for a later
 * build */
static int split_fixed(hmat *H, const unsigned char *fixed) {
  size_t n = H->n, nf = 0;
  for (size_t i = 0; i < n; i++) nf += fixed[i] != 0;
  if (nf == 0 || nf == n) return build_tree(H, 0, n) < 0 ? -1 : 0;
  size_t a = 0, b = nf;
  for (size_t i = 0; i < n; i++) H->perm[fixed[i] ? a++ : b++] = i;
  double w, h;
  if (new_cluster(H) != 0) return -1;
  H->cl[0] = disc(H, 0, n, &w, &h);
  long k0 = build_tree(H, 0, nf), k1 = build_tree(H, nf, n - nf);
  if (k0 != 1 || k1 < 0) return -1;
  H->cl[0].kid[0] = k0, H->cl[0].kid[1] = k1;
  H->nf = nf;
  H->fsig = malloc(3 * nf * sizeof *H->fsig);
  if (!H->fsig) return -1;
  for (size_t p = 0; p < nf; p++) {
    size_t i = H->perm[p];
    H->fsig[3 * p] = H->xy[2 * i], H->fsig[3 * p + 1] = H->xy[2 * i + 1], H->fsig[3 * p + 2] = H->ext ? H->ext[i] : 0;
  }
  return 0;
}

/* the clusters at depth d (or leaves above it) in tree order: their offsets
 * to off[*k], *k counting */
static void ranges_at(const hmat *H, long c, int d, size_t *off, size_t *k) {
  const hcluster *C = &H->cl[c];
  if (d == 0 || C->kid[0] < 0) {
    off[(*k)++] = C->off;
    return;
  }
  ranges_at(H, C->kid[0], d - 1, off, k);
  ranges_at(H, C->kid[1], d - 1, off, k);
}

/* the product's order (struct hmat: ord, rb, rbytes): it does not depend on
 * the threads that share the ranges, so neither does the product */
static int product_order(hmat *H) {
  size_t cap = (size_t)1 << RANGE_DEPTH, *off = malloc((cap + 1) * sizeof *off), k = 0;
  H->ord = malloc((H->nbl ? H->nbl : 1) * sizeof *H->ord);
  H->rb = malloc((cap + 2) * sizeof *H->rb);
  H->rbytes = calloc(cap + 1, sizeof *H->rbytes);
  size_t *rg = malloc((H->nbl ? H->nbl : 1) * sizeof *rg);
  if (!off || !H->ord || !H->rb || !H->rbytes || !rg) return free(off), free(rg), -1;
  ranges_at(H, 0, RANGE_DEPTH, off, &k);
  off[k] = H->n;
  H->nrg = k;
  size_t *cnt = calloc(k + 2, sizeof *cnt);
  if (!cnt) return free(off), free(rg), -1;
  for (size_t b = 0; b < H->nbl; b++) {
    const hblock *B = &H->bl[b];
    size_t lo = 0, hi = k; /* the range holding row r0: off[lo] <= r0 < off[lo + 1] */
    while (hi - lo > 1) {
      size_t mid = (lo + hi) / 2;
      if (off[mid] <= B->r0) lo = mid;
      else hi = mid;
    }
    rg[b] = B->r0 + B->nr <= off[lo + 1] ? lo : k; /* k: spans ranges */
    cnt[rg[b] + 1]++;
    if (rg[b] < k) H->rbytes[rg[b]] += B->k == DENSE ? (double)(B->nr * B->nc) : (double)((B->nr + B->nc) * B->k);
  }
  for (size_t r = 0; r <= k; r++) cnt[r + 1] += cnt[r];
  memcpy(H->rb, cnt, (k + 2) * sizeof *cnt);
  for (size_t b = 0; b < H->nbl; b++) H->ord[cnt[rg[b]]++] = b; /* stable: build order within a range */
  free(cnt), free(off), free(rg);
  return 0;
}

hmat *hmat_build(size_t n, const double *xy, const double *ext, hmat_fill_fn fill, void *ctx,
                 const hmat_opts *o, char *err, size_t len) {
  return hmat_build_part(n, xy, ext, fill, ctx, o, NULL, NULL, err, len);
}

hmat *hmat_build_part(size_t n, const double *xy, const double *ext, hmat_fill_fn fill, void *ctx,
                      const hmat_opts *o, const unsigned char *fixed, hmat *old, char *err, size_t len) {
  if (!n || !xy || !fill) {
    snprintf(err, len, "hmat: no nodes or no kernel");
    return NULL;
  }
  hmat *H = calloc(1, sizeof *H);
  if (!H) goto oom;
  H->n = n, H->xy = xy, H->ext = ext, H->fill = fill, H->ctx = ctx;
  H->o = (hmat_opts){.eta = 5, .eps = 1e-9, .leaf = 32, .m = 0};
  if (o) {
    if (o->eta > 0) H->o.eta = o->eta;
    if (o->eps > 0) H->o.eps = o->eps;
    if (o->leaf > 0) H->o.leaf = o->leaf;
    H->o.m = o->m;
  }
  if (H->o.m < 0 || H->o.m > 32) {
    snprintf(err, len, "hmat: sector images m = %d out of range 0..32", H->o.m);
    free(H);
    return NULL;
  }
  H->perm = malloc(n * sizeof *H->perm);
  H->qt = malloc(n * sizeof *H->qt), H->ut = malloc(n * sizeof *H->ut);
  if (!H->perm || !H->qt || !H->ut) goto oom;
  for (size_t i = 0; i < n; i++) H->perm[i] = i;
  int tree = fixed ? split_fixed(H, fixed) : (build_tree(H, 0, n) < 0 ? -1 : 0);
  if (tree) H->fail = 1;
  /* an old matrix is usable only with the same options */
  if (old && (old->o.eta != H->o.eta || old->o.eps != H->o.eps || old->o.leaf != H->o.leaf || old->o.m != H->o.m))
    old = NULL;
  if (!H->fail && H->nf) {
    /* the root's four pairs, the fixed pair first */
    fixed_blocks(H, old);
    build_blocks(H, 1, H->cl[0].kid[1]);
    build_blocks(H, H->cl[0].kid[1], 1);
    build_blocks(H, H->cl[0].kid[1], H->cl[0].kid[1]);
  } else if (!H->fail) {
    build_blocks(H, 0, 0);
  }
  if (H->fail || product_order(H)) goto oom;
  H->xy = H->ext = NULL, H->fill = NULL, H->ctx = NULL;
  return H;
oom:
  snprintf(err, len, "hmat: out of memory (%zu nodes)", n);
  hmat_free(H);
  return NULL;
}

void hmat_free(hmat *H) {
  if (!H) return;
  for (size_t b = 0; b < H->nbl; b++) free(H->bl[b].a);
  free(H->bl), free(H->cl), free(H->perm), free(H->qt), free(H->ut), free(H->fsig);
  free(H->ord), free(H->rb), free(H->rbytes);
  free(H);
}

/* ut += the blocks ord[b0 .. b1) times qt, each by BLAS (row-major blocks
 * are column-major transposes): the scalar loops this replaces did not
 * vectorise (strict floating-point order) and were ~45% of a 3-D step on a
 * line band */
static void apply_blocks(const hmat *H, size_t b0, size_t b1) {
  double tmp[512];
  PetscBLASInt one = 1;
  PetscScalar a1 = 1, b0s = 0;
  for (size_t o = b0; o < b1; o++) {
    const hblock *B = &H->bl[H->ord[o]];
    const double *x = H->qt + B->c0;
    double *y = H->ut + B->r0;
    PetscBLASInt nr = (PetscBLASInt)B->nr, nc = (PetscBLASInt)B->nc;
    if (B->k == DENSE) {
      BLASgemv_("T", &nc, &nr, &a1, B->a, &nc, x, &one, &a1, y, &one);
    } else {
      const double *U = B->a, *V = B->a + B->nr * B->k;
      for (size_t l0 = 0; l0 < B->k; l0 += 512) {
        PetscBLASInt kk = (PetscBLASInt)(B->k - l0 < 512 ? B->k - l0 : 512);
        BLASgemv_("T", &nc, &kk, &a1, V + l0 * B->nc, &nc, x, &one, &b0s, tmp, &one);
        BLASgemv_("N", &nr, &kk, &a1, U + l0 * B->nr, &nr, tmp, &one, &a1, y, &one);
      }
    }
  }
}

typedef struct {
  const hmat *H;
  size_t b0, b1;
} apply_job;

static void *apply_run(void *p) {
  const apply_job *j = p;
  apply_blocks(j->H, j->b0, j->b1);
  return NULL;
}

/* The product is memory-bound (the stored blocks are read once): the row
 * ranges are shared among util_threads() threads (contiguous groups of
 * ranges of about equal storage; their rows are disjoint), the blocks
 * spanning ranges follow on this thread.  Each row sums its blocks in the
 * same order whatever the count. */
void hmat_apply(const hmat *H, const double *q, double *u) {
  size_t n = H->n;
  double *qt = H->qt, *ut = H->ut;
  for (size_t p = 0; p < n; p++) qt[p] = q[H->perm[p]];
  memset(ut, 0, n * sizeof *ut);
  enum { TMAX = 8 };
  size_t nth = (size_t)util_threads();
  if (nth > TMAX) nth = TMAX;
  if (nth > H->nrg) nth = H->nrg ? H->nrg : 1;
  if (n < 2048) nth = 1; /* a thread's start costs more than a small product */
  apply_job job[TMAX];
  double tot = 0, acc = 0;
  for (size_t r = 0; r < H->nrg; r++) tot += H->rbytes[r];
  size_t r = 0;
  for (size_t k = 0; k < nth; k++) { /* ranges [r, ...) to thread k until its share of the storage */
    size_t r0 = r;
    double goal = tot * (double)(k + 1) / (double)nth;
    while (r < H->nrg && (k == nth - 1 || acc + 0.5 * H->rbytes[r] <= goal)) acc += H->rbytes[r++];
    job[k] = (apply_job){H, H->rb[r0], H->rb[r]};
  }
  util_parallel(nth, apply_run, job, sizeof *job);
  apply_blocks(H, H->rb[H->nrg], H->nbl);
  for (size_t p = 0; p < n; p++) u[H->perm[p]] = ut[p];
}

void hmat_get_stats(const hmat *H, hmat_stats *s) {
  memset(s, 0, sizeof *s);
  s->n = H->n;
  double rk = 0;
  for (size_t b = 0; b < H->nbl; b++) {
    const hblock *B = &H->bl[b];
    if (B->k == DENSE) {
      s->dense_blocks++;
      s->dense_entries += B->nr * B->nc;
    } else {
      s->lowrank_blocks++;
      s->lowrank_entries += B->nr * B->nc;
      s->max_rank = B->k > s->max_rank ? B->k : s->max_rank;
      rk += (double)B->k;
      s->bytes += (B->nr + B->nc) * B->k * sizeof(double);
    }
  }
  s->bytes += s->dense_entries * sizeof(double) + H->n * 3 * sizeof(double) + H->nbl * sizeof(hblock) +
              H->ncl * sizeof(hcluster);
  s->mean_rank = s->lowrank_blocks ? rk / (double)s->lowrank_blocks : 0;
  s->reused_blocks = H->reused;
  s->compression = (double)s->bytes / (8.0 * (double)H->n * (double)H->n);
}

int hmat_near_csr(const hmat *H, size_t **ia, size_t **ja, double **va) {
  size_t n = H->n, *cnt = calloc(n + 1, sizeof *cnt);
  if (!cnt) return -1;
  for (size_t b = 0; b < H->nbl; b++) {
    const hblock *B = &H->bl[b];
    if (B->k != DENSE) continue;
    for (size_t i = 0; i < B->nr; i++) cnt[H->perm[B->r0 + i] + 1] += B->nc;
  }
  for (size_t i = 0; i < n; i++) cnt[i + 1] += cnt[i];
  size_t nnz = cnt[n], *J = malloc((nnz ? nnz : 1) * sizeof *J), *pos = malloc(n * sizeof *pos);
  double *A = malloc((nnz ? nnz : 1) * sizeof *A);
  if (!J || !A || !pos) {
    free(cnt), free(J), free(A), free(pos);
    return -1;
  }
  memcpy(pos, cnt, n * sizeof *pos);
  for (size_t b = 0; b < H->nbl; b++) {
    const hblock *B = &H->bl[b];
    if (B->k != DENSE) continue;
    for (size_t i = 0; i < B->nr; i++) {
      size_t r = H->perm[B->r0 + i];
      for (size_t j = 0; j < B->nc; j++) {
        J[pos[r]] = H->perm[B->c0 + j];
        A[pos[r]++] = B->a[i * B->nc + j];
      }
    }
  }
  free(pos);
  *ia = cnt, *ja = J, *va = A;
  return 0;
}

/* *p holds at least need elements of size sz (*cap of them now): 0, or -1 */
static int grow(void **p, size_t *cap, size_t need, size_t sz) {
  if (need <= *cap) return 0;
  void *q = realloc(*p, need * sz);
  if (!q) return -1;
  *p = q, *cap = need;
  return 0;
}

void hmat_aggregate(const hmat *H, const size_t *agg, size_t m, double *Gc) {
  memset(Gc, 0, m * m * sizeof *Gc);
  size_t cap = 0, capv = 0, capa = 0, capb = 0;
  double *ru = NULL, *rv = NULL; /* per block: the aggregates' sums of U's and V's rows */
  size_t *la = NULL, *lb = NULL, *mark = calloc(m, sizeof *mark), stamp = 0;
  long *slot = malloc(m * sizeof *slot);
  if (!mark || !slot) goto done;
  for (size_t b = 0; b < H->nbl; b++) {
    const hblock *B = &H->bl[b];
    if (B->k == DENSE) {
      for (size_t i = 0; i < B->nr; i++) {
        double *g = Gc + agg[H->perm[B->r0 + i]] * m;
        const double *a = B->a + i * B->nc;
        for (size_t j = 0; j < B->nc; j++) g[agg[H->perm[B->c0 + j]]] += a[j];
      }
      continue;
    }
    size_t k = B->k, need = (B->nr + B->nc) * k, nn = B->nr + B->nc;
    if (grow((void **)&ru, &cap, need, sizeof *ru) || grow((void **)&rv, &capv, need, sizeof *rv) ||
        grow((void **)&la, &capa, nn, sizeof *la) || grow((void **)&lb, &capb, nn, sizeof *lb))
      goto done;
    /* the aggregates the rows touch (la, na) and U summed over each: ru[a * k + l] */
    const double *U = B->a, *V = B->a + B->nr * k;
    size_t na = 0, nb = 0;
    stamp++;
    for (size_t i = 0; i < B->nr; i++) {
      size_t A = agg[H->perm[B->r0 + i]];
      if (mark[A] != stamp) mark[A] = stamp, slot[A] = (long)na, la[na++] = A, memset(ru + (na - 1) * k, 0, k * sizeof *ru);
      for (size_t l = 0; l < k; l++) ru[(size_t)slot[A] * k + l] += U[l * B->nr + i];
    }
    stamp++;
    for (size_t j = 0; j < B->nc; j++) {
      size_t A = agg[H->perm[B->c0 + j]];
      if (mark[A] != stamp) mark[A] = stamp, slot[A] = (long)nb, lb[nb++] = A, memset(rv + (nb - 1) * k, 0, k * sizeof *rv);
      for (size_t l = 0; l < k; l++) rv[(size_t)slot[A] * k + l] += V[l * B->nc + j];
    }
    for (size_t a = 0; a < na; a++)
      for (size_t c = 0; c < nb; c++) {
        double sum = 0;
        for (size_t l = 0; l < k; l++) sum += ru[a * k + l] * rv[c * k + l];
        Gc[la[a] * m + lb[c]] += sum;
      }
  }
done:
  free(ru), free(rv), free(la), free(lb), free(mark), free(slot);
}
