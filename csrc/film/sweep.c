/* sweep.c -- the faces' sweep rates of a film on moving nodes (see
 * sweep.h). */
#include "film/sweep.h"

#include <stdlib.h>
#include <string.h>

/* the graph Laplacian with the potential pinned at node 0, and its factors */
static PetscErrorCode laplacian(film_sweeps *s, const film_graph *g) {
  PetscFunctionBeginUser;
  size_t n = g->n, ne = g->ne;
  PetscInt *nnz = calloc(n, sizeof *nnz);
  PetscCheck(nnz, PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory (sweep rates)");
  for (size_t i = 0; i < n; i++) nnz[i] = 1;
  for (size_t e = 0; e < ne; e++) nnz[g->e[2 * e]]++, nnz[g->e[2 * e + 1]]++;
  PetscCall(MatCreateSeqAIJ(PETSC_COMM_SELF, (PetscInt)n, (PetscInt)n, 0, nnz, &s->L));
  free(nnz);
  PetscScalar one = 1, m1 = -1;
  PetscInt z = 0;
  PetscCall(MatSetValues(s->L, 1, &z, 1, &z, &one, ADD_VALUES)); /* row and column 0: the identity */
  for (size_t e = 0; e < ne; e++) {
    PetscInt a = (PetscInt)g->e[2 * e], b = (PetscInt)g->e[2 * e + 1];
    if (a) PetscCall(MatSetValues(s->L, 1, &a, 1, &a, &one, ADD_VALUES));
    if (b) PetscCall(MatSetValues(s->L, 1, &b, 1, &b, &one, ADD_VALUES));
    if (a && b) {
      PetscCall(MatSetValues(s->L, 1, &a, 1, &b, &m1, ADD_VALUES));
      PetscCall(MatSetValues(s->L, 1, &b, 1, &a, &m1, ADD_VALUES));
    }
  }
  PetscCall(MatAssemblyBegin(s->L, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(s->L, MAT_FINAL_ASSEMBLY));
  PetscCall(MatCreateVecs(s->L, &s->phi, &s->b));
  PetscCall(KSPCreate(PETSC_COMM_SELF, &s->ksp));
  PetscCall(KSPSetOperators(s->ksp, s->L, s->L));
  PetscCall(KSPSetType(s->ksp, KSPPREONLY));
  PC pc;
  PetscCall(KSPGetPC(s->ksp, &pc));
  PetscCall(PCSetType(pc, PCCHOLESKY));
  PetscCall(PCFactorSetMatOrderingType(pc, MATORDERINGND));
  PetscCall(KSPSetUp(s->ksp));
  PetscFunctionReturn(0);
}

int film_sweeps_start(film_sweeps *s, const film_mesh *fm, const char **why) {
  film_sweeps_free(s);
  const film_graph *g = &fm->g;
  size_t n = g->n, ne = g->ne;
  s->tri = g->tri != NULL, s->n = n, s->ne = ne, s->nA = s->tri ? n : ne;
  s->A0 = calloc(2 * s->nA + ne + (s->tri ? 3 * n + ne : 0) + 1, sizeof *s->A0);
  if (!s->A0) {
    *why = "out of memory";
    return -1;
  }
  s->A_last = s->A0 + s->nA, s->rate = s->A_last + s->nA;
  if (!s->tri) {
    if (film_face_enclosed(fm, s->A0)) {
      *why = "moving nodes need a chain of faces (an axisymmetric film) or triangles (film_mesh_tri)";
      return -1;
    }
    return 0;
  }
  s->xy_last = s->rate + ne, s->adot = s->xy_last + 2 * n, s->S = s->adot + n;
  memcpy(s->A0, g->a, n * sizeof *s->A0);
  memcpy(s->xy_last, g->x, 2 * n * sizeof *s->xy_last);
  if (laplacian(s, g)) {
    *why = "PETSc failed to factor the film graph's Laplacian";
    return -1;
  }
  return 0;
}

void film_sweeps_areas(const film_sweeps *s, const film_mesh *fm, double *A) {
  if (s->tri)
    memcpy(A, fm->g.a, s->nA * sizeof *A);
  else
    film_face_enclosed(fm, A);
  for (size_t e = 0; e < s->nA; e++) A[e] -= s->A0[e];
}

void film_sweeps_accept(film_sweeps *s, const film_mesh *fm) {
  film_sweeps_areas(s, fm, s->A_last);
  if (s->tri) memcpy(s->xy_last, fm->g.x, 2 * s->n * sizeof *s->xy_last);
}

PetscErrorCode film_sweeps_rates(film_sweeps *s, const film_mesh *fm, double t, double t_last, const double *dAdt) {
  PetscFunctionBeginUser;
  const film_graph *g = &fm->g;
  size_t n = s->n, ne = s->ne, nA = s->nA;
  PetscCheck(g->n == n && g->ne == ne, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ, "the moving film's graph changed "
             "(%zu, %zu nodes and edges; %zu, %zu at its start)", g->n, g->ne, n, ne);
  double *dA = s->tri ? s->adot : s->rate, dt = t - t_last;
  if (dAdt) {
    memcpy(dA, dAdt, nA * sizeof *dA);
  } else {
    film_sweeps_areas(s, fm, dA);
    for (size_t e = 0; e < nA; e++) dA[e] = dt > 0 ? (dA[e] - s->A_last[e]) / dt : 0;
  }
  if (!s->tri) PetscFunctionReturn(0);
  if (dt > 0) {
    film_face_swept(fm, s->xy_last, s->S);
    for (size_t e = 0; e < ne; e++) s->rate[e] = s->S[e] / dt;
  } else {
    memset(s->rate, 0, ne * sizeof *s->rate);
  }
  PetscScalar *b;
  PetscCall(VecGetArray(s->b, &b));
  for (size_t i = 0; i < n; i++) b[i] = -s->adot[i]; /* L phi = div(S / dt) - dA/dt */
  for (size_t e = 0; e < ne; e++) b[g->e[2 * e]] += s->rate[e], b[g->e[2 * e + 1]] -= s->rate[e];
  b[0] = 0;
  PetscCall(VecRestoreArray(s->b, &b));
  PetscCall(KSPSolve(s->ksp, s->b, s->phi));
  const PetscScalar *p;
  PetscCall(VecGetArrayRead(s->phi, &p));
  for (size_t e = 0; e < ne; e++) s->rate[e] += p[g->e[2 * e + 1]] - p[g->e[2 * e]];
  PetscCall(VecRestoreArrayRead(s->phi, &p));
  PetscFunctionReturn(0);
}

void film_sweeps_free(film_sweeps *s) {
  if (s->ksp) KSPDestroy(&s->ksp);
  if (s->L) MatDestroy(&s->L);
  if (s->b) VecDestroy(&s->b);
  if (s->phi) VecDestroy(&s->phi);
  free(s->A0);
  memset(s, 0, sizeof *s);
}
