/* surfop.c -- the dense surface operator (see surfop.h). */
#include "solid/surfop.h"

#include <stdlib.h>
#include <string.h>

static void dense_rows(const double *G, size_t rows, size_t n, const double *q, double *u) {
  for (size_t i = 0; i < rows; i++) {
    const double *g = &G[i * n];
    double s = 0;
    for (size_t j = 0; j < n; j++) s += g[j] * q[j];
    u[i] = s;
  }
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
