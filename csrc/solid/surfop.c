/* surfop.c -- the dense surface operator (see surfop.h). */
#include "solid/surfop.h"

#include <petscsys.h>
#include <petscblaslapack.h>

#include <stdlib.h>
#include <string.h>

/* u = G q, G row-major rows x n: column-major it is G^T (n x rows), so BLAS
 * dgemv of its transpose (the scalar loop it replaces, unvectorised, was a
 * third of a co-moving fig2_9 run's time) */
static void dense_rows(const double *G, size_t rows, size_t n, const double *q, double *u) {
  if (!rows) return;
  if (!n) {
    memset(u, 0, rows * sizeof *u);
    return;
  }
  PetscBLASInt m = (PetscBLASInt)n, r = (PetscBLASInt)rows, one = 1;
  PetscScalar a = 1, b = 0;
  BLASgemv_("T", &m, &r, &a, G, &m, q, &one, &b, u, &one);
}

static void dense_apply(const surfop *op, const double *q, double *u) { dense_rows(op->Gz, op->n, op->n, q, u); }

static void dense_apply_t(const surfop *op, const double *q, double *v) {
  dense_rows(op->Gv, op->ne, op->n, q, v);
}

static void dense_destroy(surfop *op) {
  free(op->Gz);
  free(op->Gv);
}

surfop *surfop_dense(size_t n, size_t ne, const double *Gz, const double *Gv) {
  surfop *op = calloc(1, sizeof *op);
  if (!op) return NULL;
  op->n = n;
  op->ne = Gv ? ne : 0;
  op->apply = dense_apply;
  op->apply_t = Gv ? dense_apply_t : NULL;
  op->destroy = dense_destroy;
  op->Gz = malloc(n * n * sizeof *op->Gz);
  if (Gv) op->Gv = malloc(ne * n * sizeof *op->Gv);
  if (!op->Gz || (Gv && !op->Gv)) {
    surfop_free(op);
    return NULL;
  }
  memcpy(op->Gz, Gz, n * n * sizeof *Gz);
  if (Gv) memcpy(op->Gv, Gv, ne * n * sizeof *Gv);
  return op;
}

void surfop_free(surfop *op) {
  if (!op) return;
  if (op->destroy) op->destroy(op);
  free(op->near_ia), free(op->near_ja), free(op->near_va);
  free(op->inv_ia), free(op->inv_ja), free(op->inv_va);
  free(op);
}
