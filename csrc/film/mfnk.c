/* mfnk.c -- matrix-free Newton-Krylov for the film (see mfnk.h). */
#include "film/mfnk.h"

#include <stdlib.h>
#include <string.h>

static PetscErrorCode mult(Mat J, Vec v, Vec y) {
  film_mf *mf;
  const PetscScalar *a;
  PetscScalar *b;
  PetscFunctionBeginUser;
  PetscCall(MatShellGetContext(J, &mf));
  PetscCall(VecGetArrayRead(v, &a));
  PetscCall(VecGetArray(y, &b));
  int rc = film_jacobian_apply(mf->fm, mf->ph, &mf->sp, a, b);
  PetscCall(VecRestoreArray(y, &b));
  PetscCall(VecRestoreArrayRead(v, &a));
  PetscCheck(!rc, PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory in the Jacobian product");
  PetscFunctionReturn(0);
}

PetscErrorCode film_mf_setup(film_mf *mf, const film_mesh *fm, const film_phys *ph, double rtol, Mat *J,
                             Mat *P) {
  PetscFunctionBeginUser;
  memset(mf, 0, sizeof *mf);
  mf->fm = fm, mf->ph = ph, mf->rtol = rtol > 0 ? rtol : 1e-6;
  size_t n = fm->g.n, N = 2 * n;
  PetscCheck(!film_sparse_init(fm, &mf->sp), PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory (sparse Jacobian)");
  PetscCall(MatCreateShell(PETSC_COMM_SELF, (PetscInt)N, (PetscInt)N, (PetscInt)N, (PetscInt)N, mf, J));
  PetscCall(MatShellSetOperation(*J, MATOP_MULT, (void (*)(void))mult));
  PetscInt *nnz = malloc(N * sizeof *nnz);
  PetscCheck(nnz, PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory");
  const surfop *op = fm->op;
  for (size_t i = 0; i < n; i++) {
    nnz[i] = (PetscInt)(2 * (mf->sp.ia[i + 1] - mf->sp.ia[i]));
    nnz[n + i] = 1 + (op && op->near_ia ? (PetscInt)(2 * (op->near_ia[i + 1] - op->near_ia[i])) : 0);
  }
  PetscCall(MatCreateSeqAIJ(PETSC_COMM_SELF, (PetscInt)N, (PetscInt)N, 0, nnz, P));
  free(nnz);
  mf->J = *J, mf->P = *P;
  PetscFunctionReturn(0);
}

PetscErrorCode film_mf_jacobian(film_mf *mf, double t, const double *x, const double *xd, double shift) {
  PetscFunctionBeginUser;
  const film_mesh *fm = mf->fm;
  size_t n = fm->g.n;
  int rc = film_jacobian_sparse(fm, mf->ph, t, x, xd, shift, &mf->sp);
  PetscCheck(rc >= 0, PETSC_COMM_SELF, PETSC_ERR_SUP, "the matrix-free solve has no tangential (Couette) part");
  if (rc) PetscFunctionReturn(0); /* outside the domain: SNES fails the step on the residual */
  const film_sparse *s = &mf->sp;
  Mat P = mf->P;
  PetscCall(MatZeroEntries(P));
  for (size_t i = 0; i < n; i++) {
    PetscInt row = (PetscInt)i;
    for (size_t p = s->ia[i]; p < s->ia[i + 1]; p++) {
      PetscInt cg = (PetscInt)s->ja[p], cp = (PetscInt)(n + s->ja[p]);
      PetscCall(MatSetValues(P, 1, &row, 1, &cg, &s->A[p], ADD_VALUES));
      PetscCall(MatSetValues(P, 1, &row, 1, &cp, &s->B[p], ADD_VALUES));
    }
    PetscInt er = (PetscInt)(n + i), ci = (PetscInt)i;
    PetscCall(MatSetValues(P, 1, &er, 1, &ci, &s->c[i], ADD_VALUES));
    const surfop *op = fm->op;
    if (!op || !op->near_ia) continue;
    double kp = mf->ph->P_ref / mf->ph->hstar;
    for (size_t p = op->near_ia[i]; p < op->near_ia[i + 1]; p++) {
      size_t k = op->near_ja[p];
      PetscInt cg = (PetscInt)k, cp = (PetscInt)(n + k);
      double vg = -op->near_va[p] * s->dpi[k], vp = -op->near_va[p] * kp;
      PetscCall(MatSetValues(P, 1, &er, 1, &cg, &vg, ADD_VALUES));
      PetscCall(MatSetValues(P, 1, &er, 1, &cp, &vp, ADD_VALUES));
    }
  }
  PetscCall(MatAssemblyBegin(P, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(P, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

static PetscErrorCode count_its(KSP ksp, PetscInt it, PetscReal rnorm, void *ctx) {
  film_mf *mf = ctx;
  (void)ksp, (void)rnorm;
  if (it == 0) mf->ksp_solves++;
  else mf->ksp_its++;
  return 0;
}

PetscErrorCode film_mf_ksp(film_mf *mf, KSP ksp) {
  PC pc;
  PetscFunctionBeginUser;
  PetscCall(KSPSetType(ksp, KSPGMRES));
  PetscCall(KSPGMRESSetRestart(ksp, 100));
  PetscCall(KSPSetPCSide(ksp, PC_RIGHT)); /* the residual GMRES minimises is J's own */
  PetscCall(KSPSetTolerances(ksp, mf->rtol, 1e-50, PETSC_DEFAULT, 400));
  PetscCall(KSPMonitorSet(ksp, count_its, mf, NULL));
  PetscCall(KSPGetPC(ksp, &pc));
  PetscCall(PCSetType(pc, PCLU));
  /* partial pivoting: a P = 0 row has no diagonal in its own block */
  PetscCall(PCFactorSetMatSolverType(pc, MATSOLVERSUPERLU));
  PetscFunctionReturn(0);
}

void film_mf_destroy(film_mf *mf) {
  film_sparse_free(&mf->sp);
  if (mf->J) MatDestroy(&mf->J);
  if (mf->P) MatDestroy(&mf->P);
  memset(mf, 0, sizeof *mf);
}
