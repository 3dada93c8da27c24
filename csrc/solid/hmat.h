/* hmat.h -- a hierarchical matrix (H-matrix) for an asymptotically smooth
 * kernel between the nodes of a 2-D point set: the 3-D film's elastic
 * surface operator without dense N x N storage (issue 19; a dense matrix
 * of 10^5 nodes is 80 GB).
 *
 * The nodes are ordered by a cluster tree (bisection of the bounding box
 * along its longer side at the median node, down to `leaf` nodes).  A
 * block of rows tau and columns sigma is admissible when the clusters are
 * far apart compared with their size,
 *
 *   max(diam tau, diam sigma) <= eta dist(tau, g sigma) for every image g,
 *
 * with the clusters' enclosing discs grown by each node's support radius
 * (a load spread over a node's triangles reaches that far), and g running
 * over the dihedral images of a sector pi/m (m = 0: no images) so that a
 * kernel summed over mirror images is smooth on every admissible block.
 * Admissible blocks are compressed by adaptive cross approximation with
 * partial pivoting (ACA; M. Bebendorf, Numer. Math. 86 (2000) 565) to the
 * relative Frobenius accuracy eps, then recompressed by QR and SVD
 * (LAPACK); the other blocks are stored dense.  Building takes
 * O(N k log N) kernel entries, memory and a product O(N k log N), k the
 * blocks' rank (~10 at eps = 1e-8 for 1/r).  There is no H-matrix library
 * in Debian (nor HTOOL in its PETSc); this is the textbook construction
 * (W. Hackbusch, Hierarchical Matrices, Springer 2015, ch. 5-7). */
#ifndef WETAD_HMAT_H
#define WETAD_HMAT_H

#include <stddef.h>

/* out[a * nc + b] = kernel(rows[a], cols[b]) (row-major nr x nc; node
 * indices of the caller's numbering) */
typedef void (*hmat_fill_fn)(void *ctx, const size_t *rows, size_t nr, const size_t *cols, size_t nc,
                             double *out);

typedef struct {
  double eta;  /* admissibility (default 5: at axi3d's size with the band, 365 MB against 1.5's 515 MB, the product 25 ms against 38, as accurate: README) */
  double eps;  /* relative accuracy of each compressed block (default 1e-9) */
  size_t leaf; /* cluster size at which the tree stops (default 32) */
  int m;       /* images of the sector pi / m for admissibility (0: none) */
} hmat_opts;

typedef struct {
  size_t n, dense_blocks, lowrank_blocks, max_rank, dense_entries, lowrank_entries;
  double mean_rank;   /* over the low-rank blocks */
  size_t bytes;       /* the stored numbers */
  double compression; /* bytes / (8 n^2) */
  size_t reused_blocks; /* moved from an old matrix (hmat_build_part) */
} hmat_stats;

typedef struct hmat hmat;

/* The H-matrix of the kernel between the n nodes at xy (2 per node) with
 * support radii ext (NULL: points); o NULL: defaults.  NULL with a reason
 * in err on bad input or out of memory. */
hmat *hmat_build(size_t n, const double *xy, const double *ext, hmat_fill_fn fill, void *ctx,
                 const hmat_opts *o, char *err, size_t len);
/* The same with a part kept from one build to the next: the nodes flagged
 * fixed (nonzero) are clustered apart from the rest, and the blocks between
 * them are moved from old (an earlier hmat_build_part with the same
 * options) when its fixed nodes have the same positions and support radii,
 * bit for bit (the kernel between them must not have changed: the caller's
 * promise); computed otherwise.  old (may be NULL) is consumed either way:
 * only hmat_free it.  fixed NULL: hmat_build.  A remeshed film keeps the
 * mesh beyond its line's region, and with it most of the operator. */
hmat *hmat_build_part(size_t n, const double *xy, const double *ext, hmat_fill_fn fill, void *ctx,
                      const hmat_opts *o, const unsigned char *fixed, hmat *old, char *err, size_t len);
void hmat_free(hmat *H);
/* u = H q (the caller's numbering; u must not alias q; not reentrant: H
 * holds the work arrays) */
void hmat_apply(const hmat *H, const double *q, double *u);
void hmat_get_stats(const hmat *H, hmat_stats *s);
/* The dense (near-field) blocks' entries as a CSR matrix in the caller's
 * numbering (rows sorted, columns unsorted): the sparse part of a
 * preconditioner.  ia (n + 1), ja, va are malloc'd; 0 or -1. */
int hmat_near_csr(const hmat *H, size_t **ia, size_t **ja, double **va);

/* The aggregated matrix Gc[I * m + J] = sum over i in aggregate I, j in J
 * of H_ij (agg[i] in 0..m-1, the caller's numbering; Gc m x m row-major,
 * zeroed first): the Galerkin coarse operator P^T H P of the piecewise-
 * constant prolongation, from the stored blocks in O(storage). */
void hmat_aggregate(const hmat *H, const size_t *agg, size_t m, double *Gc);

#endif
