/* schur.c -- PETSc's lifetime and the film's Schur factors K = Gz^-1 and
 * Gv K (see filmts.h): dense LU by PETSc (LAPACK), the product by BLAS. */
#include "film/filmts.h"

#include "base/util.h"

#include <petscmat.h>
#include <petscblaslapack.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int petsc_ready;

/* OpenBLAS, when it is the BLAS behind PETSc: its threads cost more than they
 * save on these dense systems of a few hundred unknowns (measured: a
 * 166-node film ran 5x faster on one thread). */
extern void openblas_set_num_threads(int) __attribute__((weak));

static void petsc_done(void) {
  if (petsc_ready) PetscFinalize();
}

void filmts_blas_threads(int n) {
  if (openblas_set_num_threads) openblas_set_num_threads(n > 0 ? n : 1);
}

int filmts_init(void) {
  if (petsc_ready) return 0;
  int argc = 1;
  char *args[] = {"wetad", NULL}, **argv = args;
  filmts_blas_threads(util_blas_threads(util_threads()));
  if (PetscInitialize(&argc, &argv, NULL, NULL)) return -1;
  PetscPushErrorHandler(PetscReturnErrorHandler, NULL); /* errors come back as codes */
  petsc_ready = 1;
  atexit(petsc_done);
  return 0;
}

void filmts_factors_free(filmts_factors *sc) {
  free(sc->K), free(sc->GvK);
  memset(sc, 0, sizeof *sc);
}

int filmts_schur(const film_mesh *fm, filmts_factors *sc, char *err, size_t len) {
  size_t n = fm->g.n, ne = fm->g.ne;
  Mat A = NULL, Id = NULL, Kinv = NULL;
  int rc = -1;
  filmts_factors_free(sc);
  if (!fm->op) {
    snprintf(err, len, "Schur solve: no elastic operator (a rigid film has no D block)");
    return -1;
  }
  if (!fm->op->Gz) {
    snprintf(err, len, "Schur solve: the surface operator has no dense form");
    return -1;
  }
  const double *Gz = fm->op->Gz, *Gv = fm->op->Gv;
  if (filmts_init()) {
    snprintf(err, len, "PETSc initialisation failed");
    return -1;
  }
  sc->n = n, sc->ne = Gv ? ne : 0;
  sc->K = malloc(n * n * sizeof *sc->K);
  sc->GvK = Gv ? malloc(ne * n * sizeof *sc->GvK) : NULL;
  if (!sc->K || (Gv && !sc->GvK)) {
    snprintf(err, len, "out of memory (%zu x %zu operator inverse)", n, n);
    goto done;
  }
  /* K = Gz^-1 by PETSc's dense LU (LAPACK getrf/getrs) */
  PetscScalar *a;
  if (MatCreateSeqDense(PETSC_COMM_SELF, (PetscInt)n, (PetscInt)n, NULL, &A) ||
      MatCreateSeqDense(PETSC_COMM_SELF, (PetscInt)n, (PetscInt)n, NULL, &Id) ||
      MatCreateSeqDense(PETSC_COMM_SELF, (PetscInt)n, (PetscInt)n, NULL, &Kinv) ||
      MatDenseGetArray(A, &a)) {
    snprintf(err, len, "Schur solve: PETSc dense matrices");
    goto done;
  }
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) a[j * n + i] = Gz[i * n + j];
  MatDenseRestoreArray(A, &a);
  PetscScalar *id;
  MatDenseGetArray(Id, &id);
  for (size_t i = 0; i < n; i++) id[i * n + i] = 1.0;
  MatDenseRestoreArray(Id, &id);
  MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY);
  MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY);
  MatAssemblyBegin(Id, MAT_FINAL_ASSEMBLY);
  MatAssemblyEnd(Id, MAT_FINAL_ASSEMBLY);
  if (MatLUFactor(A, NULL, NULL, NULL) || MatMatSolve(A, Id, Kinv)) {
    snprintf(err, len, "Schur solve: the elastic operator Gz (%zu x %zu) is singular", n, n);
    goto done;
  }
  MatDenseGetArray(Kinv, &a);
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) sc->K[i * n + j] = a[j * n + i];
  MatDenseRestoreArray(Kinv, &a);
  if (Gv) { /* Gv K (row-major ne x n) by BLAS: column-major, (Gv K)^T = K^T Gv^T */
    PetscBLASInt bn = (PetscBLASInt)n, bne = (PetscBLASInt)ne;
    PetscScalar one = 1, zero = 0;
    BLASgemm_("N", "N", &bn, &bne, &bn, &one, sc->K, &bn, Gv, &bn, &zero, sc->GvK, &bn);
  }
  rc = 0;
done:
  if (A) MatDestroy(&A);
  if (Id) MatDestroy(&Id);
  if (Kinv) MatDestroy(&Kinv);
  if (rc) filmts_factors_free(sc);
  return rc;
}
