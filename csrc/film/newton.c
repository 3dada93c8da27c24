/* newton.c -- the film's Newton linear solve: the exact J x shell and the
 * Schur-complement preconditioner, refreshed at every Jacobian or kept
 * while GMRES converges fast (see newton.h). */
#include "film/newton.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

PetscErrorCode film_dense_fill(Mat M, const double *a, size_t n) {
  PetscScalar *m;
  PetscFunctionBeginUser;
  PetscCall(MatDenseGetArray(M, &m));
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) m[j * n + i] = a[i * n + j];
  PetscCall(MatDenseRestoreArray(M, &m));
  PetscCall(MatAssemblyBegin(M, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(M, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

/* Point the array-less views at the halves of X (in) and Y (out). */
static PetscErrorCode halves_begin(film_newton *nt, Vec X, Vec Y, const PetscScalar **x, PetscScalar **y) {
  PetscFunctionBeginUser;
  PetscCall(VecGetArrayRead(X, x));
  PetscCall(VecGetArray(Y, y));
  PetscCall(VecPlaceArray(nt->in1, *x));
  PetscCall(VecPlaceArray(nt->in2, *x + nt->n));
  PetscCall(VecPlaceArray(nt->out1, *y));
  PetscCall(VecPlaceArray(nt->out2, *y + nt->n));
  PetscFunctionReturn(0);
}

static PetscErrorCode halves_end(film_newton *nt, Vec X, Vec Y, const PetscScalar **x, PetscScalar **y) {
  PetscFunctionBeginUser;
  PetscCall(VecResetArray(nt->in1));
  PetscCall(VecResetArray(nt->in2));
  PetscCall(VecResetArray(nt->out1));
  PetscCall(VecResetArray(nt->out2));
  PetscCall(VecRestoreArray(Y, y));
  PetscCall(VecRestoreArrayRead(X, x));
  PetscFunctionReturn(0);
}

/* y = J x, J = [A B; C D] of the current state: C = diag(c) - Gz diag(Pi' c),
 * D = -Gz P_ref / h* (c = abar / a on moving nodes, 1 on fixed ones) */
static PetscErrorCode mult(Mat J, Vec X, Vec Y) {
  film_newton *nt;
  const PetscScalar *x;
  PetscScalar *y;
  PetscFunctionBeginUser;
  PetscCall(MatShellGetContext(J, &nt));
  PetscCall(halves_begin(nt, X, Y, &x, &y));
  Vec x1 = nt->in1, x2 = nt->in2, y1 = nt->out1, y2 = nt->out2;
  PetscCall(MatMultTranspose(nt->Am, x1, y1));         /* A x1 (Am holds A^T) */
  PetscCall(MatMultTransposeAdd(nt->Bm, x2, y1, y1));  /* + B x2 */
  PetscCall(VecPointwiseMult(nt->w1, nt->dpiv, x1));
  PetscCall(VecAXPY(nt->w1, nt->ph->P_ref / nt->ph->hstar, x2));
  PetscCall(MatMult(nt->Gzm, nt->w1, y2));             /* Gz (Pi' c x1 + P_ref / h* x2) */
  PetscCall(VecPointwiseMult(nt->w2, nt->cv, x1));
  PetscCall(VecAYPX(y2, -1.0, nt->w2));                /* c x1 - ... */
  PetscCall(halves_end(nt, X, Y, &x, &y));
  PetscFunctionReturn(0);
}

/* The Schur solve of the Jacobian at the last refresh: with D^-1 = -(h* / P_ref) K,
 *   S y1 = r1 + (h* / P_ref) B K r2,   y2 = -(h* / P_ref) K (r2 - C y1). */
static PetscErrorCode pc_apply(PC pc, Vec R, Vec Y) {
  film_newton *nt;
  const PetscScalar *r;
  PetscScalar *y;
  PetscFunctionBeginUser;
  PetscCall(PCShellGetContext(pc, &nt));
  if (nt->lu_failed) { /* a singular S (or Gz) fails this Newton step, as PCLU would */
    PetscCall(PCSetFailedReason(pc, PC_FACTOR_NUMERIC_ZEROPIVOT));
    PetscCall(VecSet(Y, 0.0));
    PetscFunctionReturn(0);
  }
  double c0 = nt->ph->hstar / nt->ph->P_ref;
  PetscCall(halves_begin(nt, R, Y, &r, &y));
  Vec r1 = nt->in1, r2 = nt->in2, y1 = nt->out1, y2 = nt->out2;
  PetscCall(MatMult(nt->Kp, r2, nt->w1));             /* K r2 */
  PetscCall(MatMultTranspose(nt->Bp, nt->w1, nt->w2)); /* B K r2 */
  PetscCall(VecAYPX(nt->w2, c0, r1));                 /* r1 + c0 B K r2 */
  PetscCall(MatSolveTranspose(nt->Sf, nt->w2, y1));   /* the factor is of S^T */
  PetscCall(VecPointwiseMult(nt->w1, nt->dpip, y1));  /* C y1 = c y1 - Gz (Pi' c y1) */
  PetscCall(MatMult(nt->Gzp, nt->w1, nt->w2));
  PetscCall(VecPointwiseMult(nt->w1, nt->cvp, y1));
  PetscCall(VecAXPY(nt->w2, -1.0, nt->w1));           /* -C y1 */
  PetscCall(VecAXPY(nt->w2, 1.0, r2));                /* r2 - C y1 */
  PetscCall(MatMult(nt->Kp, nt->w2, y2));
  PetscCall(VecScale(y2, -c0));
  PetscCall(halves_end(nt, R, Y, &r, &y));
  PetscFunctionReturn(0);
}

/* moving nodes: the load-Schur solve (newton.h), z = S_z^-1 (r1 - M diag(1/c) r2),
 * y1 = (r2 + Gz z) / c, y2 = (h* / P_ref)(z - Pi' c y1) */
static PetscErrorCode pc_apply_z(PC pc, Vec R, Vec Y) {
  film_newton *nt;
  const PetscScalar *r;
  PetscScalar *y, *z, *gz;
  PetscFunctionBeginUser;
  PetscCall(PCShellGetContext(pc, &nt));
  if (nt->lu_failed) {
    PetscCall(PCSetFailedReason(pc, PC_FACTOR_NUMERIC_ZEROPIVOT));
    PetscCall(VecSet(Y, 0.0));
    PetscFunctionReturn(0);
  }
  size_t n = nt->n;
  double c0 = nt->ph->hstar / nt->ph->P_ref;
  const film_sparse *sp = &nt->sj; /* its pattern; M's values are the refresh's */
  PetscCall(VecGetArrayRead(R, &r));
  const PetscScalar *r1 = r, *r2 = r + n;
  for (size_t i = 0; i < n; i++) nt->t1[i] = r2[i] * nt->cinv[i];
  PetscCall(VecGetArray(nt->w2, &z));
  for (size_t i = 0; i < n; i++) {
    double s = r1[i];
    for (size_t p = sp->ia[i]; p < sp->ia[i + 1]; p++) s -= nt->Mv[p] * nt->t1[sp->ja[p]];
    z[i] = s;
  }
  PetscCall(VecRestoreArray(nt->w2, &z));
  PetscCall(MatSolveTranspose(nt->Sf, nt->w2, nt->w1)); /* z (the factor is of S_z^T) */
  PetscCall(MatMult(nt->Gzp, nt->w1, nt->w2));          /* Gz z */
  PetscCall(VecGetArrayRead(nt->w1, (const PetscScalar **)&z));
  PetscCall(VecGetArrayRead(nt->w2, (const PetscScalar **)&gz));
  PetscCall(VecGetArray(Y, &y));
  for (size_t i = 0; i < n; i++) {
    y[i] = (r2[i] + gz[i]) * nt->cinv[i];
    y[n + i] = c0 * (z[i] - nt->dpz[i] * y[i]);
  }
  PetscCall(VecRestoreArray(Y, &y));
  PetscCall(VecRestoreArrayRead(nt->w2, (const PetscScalar **)&gz));
  PetscCall(VecRestoreArrayRead(nt->w1, (const PetscScalar **)&z));
  PetscCall(VecRestoreArrayRead(R, &r));
  PetscFunctionReturn(0);
}

/* moving nodes: S_z and M of the current J's stencil, and the copies of
 * 1/c and Pi' c the solve uses (row-major S_z: PETSc sees S_z^T) */
static PetscErrorCode zschur_build(film_newton *nt, const film_mesh *fm) {
  size_t n = nt->n;
  double c0 = nt->ph->hstar / nt->ph->P_ref;
  const film_sparse *sp = &nt->sj;
  PetscFunctionBeginUser;
  const double *Gz = fm->op->Gz;
  for (size_t i = 0; i < n; i++) nt->cinv[i] = 1 / sp->c[i], nt->dpz[i] = sp->dpi[i];
  for (size_t i = 0; i < n; i++) {
    double *Si = &nt->S[i * n];
    memset(Si, 0, n * sizeof *Si);
    for (size_t p = sp->ia[i]; p < sp->ia[i + 1]; p++) {
      size_t j = sp->ja[p];
      double m = sp->A[p] - c0 * sp->B[p] * sp->dpi[j], f = m * nt->cinv[j];
      const double *Gj = &Gz[j * n];
      nt->Mv[p] = m;
      for (size_t k = 0; k < n; k++) Si[k] += f * Gj[k];
      Si[j] += c0 * sp->B[p];
    }
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode dense(size_t n, double *a, Mat *M) {
  PetscFunctionBeginUser;
  PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, (PetscInt)n, (PetscInt)n, a, M));
  PetscFunctionReturn(0);
}

PetscErrorCode film_newton_setup(film_newton *nt, const film_mesh *fm, const filmts_factors *sc,
                                 const film_phys *ph, int moving, int keep_its, double rtol, Mat *J) {
  size_t n = fm->g.n;
  PetscFunctionBeginUser;
  memset(nt, 0, sizeof *nt);
  nt->n = n, nt->ph = ph, nt->moving = moving, nt->keep_its = keep_its > 0 ? keep_its : 0;
  nt->rtol = rtol > 0 ? rtol : 1e-4;
  nt->sc = moving ? NULL : sc;
  PetscCheck(!moving || (fm->op && fm->op->Gz), PETSC_COMM_SELF, PETSC_ERR_SUP,
             "the Schur solve on moving nodes needs the operator's dense Gz");
  if (moving) {
    PetscCheck(film_sparse_init(fm, &nt->sj) == 0, PETSC_COMM_SELF, PETSC_ERR_MEM, "film stencil");
    nt->Mv = malloc(nt->sj.nnz * sizeof *nt->Mv);
    nt->cinv = malloc(3 * n * sizeof *nt->cinv);
    PetscCheck(nt->Mv && nt->cinv, PETSC_COMM_SELF, PETSC_ERR_MEM, "film load-Schur preconditioner");
    nt->dpz = nt->cinv + n, nt->t1 = nt->cinv + 2 * n;
  } else {
    nt->A = malloc(n * n * sizeof *nt->A);
    nt->B = malloc(n * n * sizeof *nt->B);
    PetscCheck(nt->A && nt->B, PETSC_COMM_SELF, PETSC_ERR_MEM, "film Jacobian blocks");
    memset(nt->A, 0, n * n * sizeof *nt->A);
    memset(nt->B, 0, n * n * sizeof *nt->B);
    PetscCall(dense(n, nt->A, &nt->Am));
    PetscCall(dense(n, nt->B, &nt->Bm));
  }
  nt->S = malloc(n * n * sizeof *nt->S);
  PetscCheck(nt->S, PETSC_COMM_SELF, PETSC_ERR_MEM, "film Schur complement");
  memset(nt->S, 0, n * n * sizeof *nt->S);
  PetscCall(dense(n, nt->S, &nt->Sm));
  PetscCall(dense(n, NULL, &nt->Gzp));
  MatFactorInfo info;
  PetscCall(MatFactorInfoInitialize(&info));
  PetscCall(MatGetFactor(nt->Sm, MATSOLVERPETSC, MAT_FACTOR_LU, &nt->Sf));
  PetscCall(MatLUFactorSymbolic(nt->Sf, nt->Sm, NULL, NULL, &info));
  PetscCall(VecCreateSeq(PETSC_COMM_SELF, (PetscInt)n, &nt->w1));
  PetscCall(VecDuplicate(nt->w1, &nt->w2));
  if (!moving) { /* the blocks' products and the Schur solve by K (mult, pc_apply) */
    nt->dpi = malloc(n * sizeof *nt->dpi);
    PetscCheck(nt->dpi, PETSC_COMM_SELF, PETSC_ERR_MEM, "film Jacobian blocks");
    PetscCall(dense(n, NULL, &nt->Gzm));
    PetscCall(dense(n, NULL, &nt->Kp));
    PetscCall(dense(n, NULL, &nt->Bp));
    Vec *dup[] = {&nt->dpiv, &nt->dpip, &nt->cv, &nt->cvp};
    for (size_t i = 0; i < sizeof dup / sizeof *dup; i++) PetscCall(VecDuplicate(nt->w1, dup[i]));
    Vec *views[] = {&nt->in1, &nt->in2, &nt->out1, &nt->out2};
    for (size_t i = 0; i < 4; i++) PetscCall(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, (PetscInt)n, NULL, views[i]));
    if (sc) PetscCall(film_dense_fill(nt->Kp, sc->K, n));
  }
  PetscCall(film_newton_geometry(nt, fm));
  /* moving nodes: J x from J's stencil, its Couette term through the
   * operator's tangential part and the elastic rows through Gz */
  PetscCall(MatCreateShell(PETSC_COMM_SELF, (PetscInt)(2 * n), (PetscInt)(2 * n), (PetscInt)(2 * n),
                           (PetscInt)(2 * n), moving ? (void *)&nt->jv : (void *)nt, J));
  PetscCall(MatShellSetOperation(*J, MATOP_MULT, moving ? (void (*)(void))film_jv_mult : (void (*)(void))mult));
  PetscFunctionReturn(0);
}

PetscErrorCode film_newton_geometry(film_newton *nt, const film_mesh *fm) {
  PetscScalar *c;
  PetscFunctionBeginUser;
  nt->fm = fm, nt->jv = (film_jv){fm, nt->ph, &nt->sj};
  if (nt->moving) PetscFunctionReturn(0); /* J reads the film's operator itself */
  PetscCall(film_dense_fill(nt->Gzm, fm->op->Gz, nt->n));
  PetscCall(VecGetArray(nt->cv, &c));
  for (size_t i = 0; i < nt->n; i++) c[i] = fm->ale.abar ? fm->ale.abar[i] / fm->g.a[i] : 1.0;
  PetscCall(VecRestoreArray(nt->cv, &c));
  PetscFunctionReturn(0);
}

/* the KSP for kept factors refreshed past `keep` iterations (0: at every
 * Jacobian, PREONLY on fixed nodes) */
static PetscErrorCode ksp_config(film_newton *nt, KSP ksp, int keep) {
  PetscFunctionBeginUser;
  if (keep > 0 || nt->moving) { /* right preconditioning: GMRES's residual is J's */
    int its = keep > 0 ? 4 * keep : 60;
    PetscCall(KSPSetType(ksp, KSPGMRES));
    PetscCall(KSPSetPCSide(ksp, PC_RIGHT));
    PetscCall(KSPGMRESSetRestart(ksp, its));
    PetscCall(KSPSetTolerances(ksp, keep > 0 ? nt->rtol : 1e-9, 0.0, PETSC_DEFAULT, its));
  } else
    PetscCall(KSPSetType(ksp, KSPPREONLY));
  nt->ksp_keep = keep;
  PetscFunctionReturn(0);
}

/* the preconditioner is due: none yet, none kept, or the last solve was slow or failed */
static PetscErrorCode pc_due(const film_newton *nt, KSP ksp, int *due) {
  PetscFunctionBeginUser;
  *due = !nt->have_pc || nt->keep_its == 0 || nt->exact > 0;
  if (!*due && ksp) {
    PetscInt its;
    KSPConvergedReason r;
    PetscCall(KSPGetIterationNumber(ksp, &its));
    PetscCall(KSPGetConvergedReason(ksp, &r));
    *due = r < 0 || its > nt->keep_its;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode film_newton_jacobian(film_newton *nt, const film_mesh *fm, KSP ksp, double t, const double *x,
                                    const double *xd, double shift) {
  size_t n = nt->n;
  int due;
  PetscFunctionBeginUser;
  int keep = nt->exact > 0 ? 0 : nt->keep_its; /* exact steps after a failure on kept factors */
  if (ksp && keep != nt->ksp_keep) PetscCall(ksp_config(nt, ksp, keep));
  PetscCall(pc_due(nt, ksp, &due));
  if (nt->moving) { /* moving nodes: J's stencil, and the load-Schur factor when due (fm may be a
                  * copy holding this step's sweep rates: J's products use nt->fm, the geometry's) */
    int rc = film_jacobian_stencil(fm, nt->ph, t, x, xd, shift, &nt->sj);
    PetscCheck(rc >= 0, PETSC_COMM_SELF, PETSC_ERR_MEM, "film stencil Jacobian");
    if (rc > 0 || !due) PetscFunctionReturn(0); /* rc > 0: outside the domain, SNES fails the step */
    PetscCall(zschur_build(nt, fm));
    PetscScalar *sm;
    PetscCall(MatDenseGetArray(nt->Sm, &sm));
    PetscCall(MatDenseRestoreArray(nt->Sm, &sm));
    MatFactorInfo info;
    PetscCall(MatFactorInfoInitialize(&info));
    nt->lu_failed = MatLUFactorNumeric(nt->Sf, nt->Sm, &info) != 0;
    PetscCall(film_dense_fill(nt->Gzp, fm->op->Gz, n));
    nt->have_pc = !nt->lu_failed;
    PetscFunctionReturn(0);
  }
  due = due && nt->sc;
  film_jacobian_blocks(fm, nt->ph, t, x, xd, shift, nt->A, nt->B, due ? nt->S : NULL, due ? nt->sc->K : NULL,
                       due ? nt->sc->GvK : NULL, nt->dpi);
  PetscScalar *m; /* new values in place: get/restore marks the matrices changed */
  Mat changed[] = {nt->Am, nt->Bm, nt->Sm};
  for (size_t i = 0; i < (due ? 3u : 2u); i++) {
    PetscCall(MatDenseGetArray(changed[i], &m));
    PetscCall(MatDenseRestoreArray(changed[i], &m));
  }
  PetscScalar *d;
  PetscCall(VecGetArray(nt->dpiv, &d));
  for (size_t i = 0; i < n; i++) d[i] = nt->dpi[i];
  PetscCall(VecRestoreArray(nt->dpiv, &d));
  if (!due) PetscFunctionReturn(0);
  MatFactorInfo info;
  PetscCall(MatFactorInfoInitialize(&info));
  nt->lu_failed = MatLUFactorNumeric(nt->Sf, nt->Sm, &info) != 0;
  PetscCall(MatCopy(nt->Bm, nt->Bp, SAME_NONZERO_PATTERN));
  PetscCall(MatCopy(nt->Gzm, nt->Gzp, SAME_NONZERO_PATTERN));
  PetscCall(VecCopy(nt->dpiv, nt->dpip));
  PetscCall(VecCopy(nt->cv, nt->cvp));
  nt->have_pc = !nt->lu_failed;
  PetscFunctionReturn(0);
}

PetscErrorCode film_newton_ksp(film_newton *nt, KSP ksp) {
  PC pc;
  PetscFunctionBeginUser;
  PetscCall(ksp_config(nt, ksp, nt->keep_its));
  PetscCall(KSPGetPC(ksp, &pc));
  PetscCall(PCSetType(pc, PCSHELL));
  PetscCall(PCShellSetContext(pc, nt));
  PetscCall(PCShellSetApply(pc, nt->moving ? pc_apply_z : pc_apply));
  PetscCall(PCShellSetName(pc, nt->moving ? "film load-Schur complement (n x n dense LU, no Couette term)"
                                      : "film Schur complement (n x n dense LU)"));
  PetscFunctionReturn(0);
}

void film_newton_destroy(film_newton *nt) {
  Mat *mats[] = {&nt->Am, &nt->Bm, &nt->Sm, &nt->Sf, &nt->Gzm, &nt->Gzp, &nt->Kp, &nt->Bp};
  for (size_t i = 0; i < sizeof mats / sizeof *mats; i++)
    if (*mats[i]) MatDestroy(mats[i]);
  Vec *vecs[] = {&nt->w1, &nt->w2, &nt->dpiv, &nt->dpip, &nt->cv, &nt->cvp, &nt->in1, &nt->in2, &nt->out1, &nt->out2};
  for (size_t i = 0; i < sizeof vecs / sizeof *vecs; i++)
    if (*vecs[i]) VecDestroy(vecs[i]);
  if (nt->moving) film_sparse_free(&nt->sj);
  free(nt->Mv), free(nt->cinv);
  free(nt->A), free(nt->B), free(nt->S), free(nt->dpi);
  memset(nt, 0, sizeof *nt);
}

/* (newton.h)
 *
 * The round-off floor (every solve): a line search that fails once ||F||
 * has fallen below NEWTON_FLOOR_REL of the solve's first ||F|| and below
 * NEWTON_FLOOR_ATOL snes_atol has met the residual's round-off, not a bad
 * direction, and the solve has converged.  With the (5, 4) isotherm of
 * Fig 2.12 (h* = 10 nm, cases/fig2_12_model_a.case) the co-moving lattice
 * at l/2 = 3 nm had ||F|| 32 -> 1.0e-6 in one iteration and then no
 * decrease the line search could find (the floor ~1e-6 lies above
 * snes_atol = 1e-7: 2673 rows whose flux terms h^3 dP / (12 eta dr^2 h*)
 * are ~1e8 in the scaled units), and every retry down to dt_min did the
 * same.  A failed line search above the floor fails the solve, as before.
 *
 * The update rule: that floor is a fraction of the residual's largest
 * terms, not of the solve's first ||F||, which a good initial guess makes
 * small.  On the (5, 4) isotherm's nucleation patch of a small lens (36 nm
 * triangles within 2 um of the defect, 10028 nodes; tests/d3_edge.case with
 * Fig 2.12's isotherm, the defect at the neck, w_d = 4 um) during the
 * approach (h ~ 3.4 um there, t = 0.135 s), Newton went 338 -> 9.9e-4 ->
 * 4.7e-4 and then stalled, the floor 1.4e-6 of that first ||F|| and 5e3
 * snes_atol: every retry failed the same way down to dt_min.  So a stalled
 * or failed line search also converges once ||F|| is below NEWTON_UPD_FN of
 * the first and the last accepted update changed no h by more than
 * NEWTON_UPD_TOL of the time integrator's own absolute tolerance atol_h
 * (Newton contracts, so what is left is smaller than that update): there
 * the accepted updates were 3e-6..2e-11 of h*, and the run went on.  A
 * stall whose last update was larger still fails (test_film
 * `newton_floor`: a root behind a noise floor is accepted within 1e-3
 * tol_h, measured 8.8e-8 of h* against the bound 5e-6; a stall 0.1 from
 * the root is refused).
 *
 * The stall (the matrix-free 3-D solve): two iterations in a row each
 * reducing ||F|| by less than 10% fail the solve at once (the step is then
 * retried at a quarter of dt, as after any Newton failure).  A stalled
 * Newton there sits at a local minimum of ||F|| (the line search cannot
 * decrease it: axi3d at r_cl = 13.4 um, ||F|| 28.8 -> 22.1 -> 16.0 -> 13.2
 * -> 13.015 -> 13.015 -> failure at iteration 9, or 30 iterations before
 * DIVERGED_MAX_IT), and each iteration costs a GMRES solve of ~27 H-matrix
 * products.
 *
 * The increment test (the matrix-free solve, [solver] newton_inc > 0; off
 * by default): the test of implicit integrators such as SUNDIALS' (Newton
 * solved to a fraction of the local-error tolerance, not of ||F||).  After
 * two full steps in a row (lambda = 1) whose largest h changes dkp, dk
 * contract, rho = dk / dkp < NEWTON_INC_RHO, what the next steps would
 * still change is about dk rho / (1 - rho); below newton_inc atol_h / h*
 * the solve has converged.  Damped steps do not count (their updates are
 * small because lambda is).  On the (5, 4) edge probe's first band
 * (tests/d3_edge54.case, 11.5k nodes, from one checkpoint with MUMPS)
 * newton_inc = 1e-2 took 70 Newton iterations for its first 7 steps
 * against 82 (-15%; the same steps and dt), but the volume is then kept only to
 * the residual Newton leaves: tests/d3_band.case's balance 1.2e-10 against
 * 9e-14 (test_dewet asserts 1e-10), hence off by default.  test_film
 * `newton_increment`. */
#define NEWTON_FLOOR_REL 1e-6
#define NEWTON_FLOOR_ATOL 1e3
#define NEWTON_UPD_FN 1e-3
#define NEWTON_UPD_TOL 1e-3
#define NEWTON_INC_RHO 0.5
PetscErrorCode film_snes_newton(SNES snes, film_snes_test *st, double rtol, double stol, int max_it) {
  PetscFunctionBeginUser;
  PetscCall(SNESSetType(snes, SNESNEWTONLS));
  PetscCall(SNESSetTolerances(snes, st->atol, rtol, stol, max_it, 10000));
  PetscCall(SNESSetConvergenceTest(snes, film_snes_converged, st, NULL));
  /* a failed line search goes on to the convergence test, which fails the
   * solve unless ||F|| has met its round-off floor or the update rule */
  PetscCall(SNESSetMaxNonlinearStepFailures(snes, 1000000));
  SNESLineSearch ls;
  PetscCall(SNESGetLineSearch(snes, &ls));
  PetscCall(SNESLineSearchSetType(ls, SNESLINESEARCHBT));
  PetscFunctionReturn(0);
}

void film_snes_test_free(film_snes_test *c) {
  free(c->xk);
  c->xk = NULL;
}
PetscErrorCode film_snes_converged(SNES snes, PetscInt it, PetscReal xn, PetscReal sn, PetscReal fn,
                                   SNESConvergedReason *reason, void *vctx) {
  film_snes_test *c = vctx;
  PetscFunctionBeginUser;
  PetscCall(SNESConvergedDefault(snes, it, xn, sn, fn, reason, NULL));
  if (it == 0) c->fn[0] = c->fn[1] = INFINITY, c->fn0 = fn;
  SNESLineSearch ls;
  SNESLineSearchReason lr = SNES_LINESEARCH_SUCCEEDED;
  if (it > 0) {
    PetscCall(SNESGetLineSearch(snes, &ls));
    PetscCall(SNESLineSearchGetReason(ls, &lr));
  }
  PetscReal lam = 0;
  if (it > 0) PetscCall(SNESLineSearchGetLambda(ls, &lam));
  if (it == 0) c->full = 0, c->dkp = NAN;
  if (c->n && c->tol_h > 0 && lr == SNES_LINESEARCH_SUCCEEDED) { /* the update rule's record */
    if (!c->xk) PetscCheck((c->xk = malloc(c->n * sizeof *c->xk)), PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory");
    Vec X;
    const PetscScalar *x;
    PetscCall(SNESGetSolution(snes, &X));
    PetscCall(VecGetArrayRead(X, &x));
    double d = 0;
    for (size_t i = 0; i < c->n && it > 0; i++) d = fmax(d, fabs(x[i] - c->xk[i]));
    memcpy(c->xk, x, c->n * sizeof *x);
    PetscCall(VecRestoreArrayRead(X, &x));
    c->dkp = c->dk, c->dk = it > 0 ? d : NAN;
    c->full = it > 0 && lam == 1 ? c->full + 1 : 0;
  }
  int upd = it >= 2 && fn <= NEWTON_UPD_FN * c->fn0 && c->dk <= NEWTON_UPD_TOL * c->tol_h; /* dk NAN: no */
  if (*reason == SNES_CONVERGED_ITERATING && lr != SNES_LINESEARCH_SUCCEEDED) {
    int floor = fn <= NEWTON_FLOOR_REL * c->fn0 && fn <= NEWTON_FLOOR_ATOL * c->atol;
    *reason = floor || upd ? SNES_CONVERGED_FNORM_RELATIVE : SNES_DIVERGED_LINE_SEARCH;
  }
  if (c->stall && *reason == SNES_CONVERGED_ITERATING && it >= 2 && fn > 0.9 * c->fn[1] && c->fn[1] > 0.9 * c->fn[0]) {
    *reason = upd ? SNES_CONVERGED_FNORM_RELATIVE : SNES_DIVERGED_LINE_SEARCH;
  }
  if (c->inc > 0 && *reason == SNES_CONVERGED_ITERATING && c->full >= 2 && c->dkp > 0) { /* the increment test */
    double rho = c->dk / c->dkp;
    if (rho < NEWTON_INC_RHO && c->dk * rho / (1 - rho) <= c->inc * c->tol_h) *reason = SNES_CONVERGED_SNORM_RELATIVE;
  }
  c->fn[0] = c->fn[1], c->fn[1] = fn;
  PetscFunctionReturn(0);
}
