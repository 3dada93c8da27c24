/* surfop.h -- an elastic surface operator on the nodes of a film, behind one
 * interface: the film layer asks for products, never for a matrix.
 *
 *   u = Gz q    normal displacement at the n nodes per nodal load q [m/Pa]
 *   v = Gv q    displacement along each of the ne film edges (the tangential
 *               surface motion that drags the liquid, thesis Eq. 2.18)
 *
 * An operator may also expose its dense forms (Gz n x n, Gv ne x n,
 * row-major); the dense Newton solve and the Schur complement need them.
 * The axisymmetric operators are dense (surfop_dense); a 3-D film with 10^5
 * nodes needs a matrix-free one (FFT or hierarchical), which sets apply and
 * apply_t and leaves Gz, Gv NULL. */
#ifndef WETAD_SURFOP_H
#define WETAD_SURFOP_H

#include <stddef.h>

typedef struct surfop surfop;
struct surfop {
  size_t n;    /* nodes */
  size_t ne;   /* tangential rows (film edges); 0 = no tangential part */
  /* u[0..n-1] = Gz q */
  void (*apply)(const surfop *op, const double *q, double *u);
  /* v[0..ne-1] = Gv q; NULL when ne = 0 */
  void (*apply_t)(const surfop *op, const double *q, double *v);
  /* the dense forms, or NULL */
  double *Gz, *Gv;
  /* a matrix-free operator's near field as CSR (n x n: near_ia n + 1,
   * near_ja, near_va), the entries of Gz between neighbouring nodes: the
   * sparse part of a preconditioner; NULL without.  Owned (surfop_free). */
  size_t *near_ia, *near_ja;
  double *near_va;
  /* an operator that inverts itself (the spectral one, solid/specop.h):
   * q = Gz^-1 u, and the near field of Gz^-1 as CSR (inv_ia n + 1, inv_ja,
   * inv_va; its rows keep the whole inverse's row sums), for the matrix-free
   * solve's displacement-Schur preconditioner (film/mfnk.h); NULL without.
   * Owned (surfop_free). */
  void (*solve)(const surfop *op, const double *u, double *q);
  size_t *inv_ia, *inv_ja;
  double *inv_va;
  /* the aggregated operator Gc[I m + J] = sum_{i in I, j in J} Gz_ij over
   * the aggregates agg[i] in 0..m-1 (a coarse level for a preconditioner),
   * or NULL */
  void (*aggregate)(const surfop *op, const size_t *agg, size_t m, double *Gc);
  /* frees ctx and the dense forms (NULL: nothing to free but op) */
  void (*destroy)(surfop *op);
  void *ctx;
};

/* A dense operator owning copies of Gz (n x n) and Gv (ne x n, NULL = no
 * tangential part).  Products sum over j in order, sum_j G_ij q_j.  NULL on
 * out of memory. */
surfop *surfop_dense(size_t n, size_t ne, const double *Gz, const double *Gv);
/* Destroys op (NULL is fine). */
void surfop_free(surfop *op);

#endif
