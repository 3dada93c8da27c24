/* mfnk.c -- matrix-free Newton-Krylov for the film (see mfnk.h). */
#include "film/mfnk.h"

#include <petscblaslapack.h>
#include <stdlib.h>
#include <string.h>

#include "base/util.h"

static PetscErrorCode vschur_prealloc(film_mf *mf, Mat *P);
static PetscErrorCode vschur_assemble(film_mf *mf);

PetscErrorCode film_jv_mult(Mat J, Vec v, Vec y) {
  film_jv *jv;
  const PetscScalar *a;
  PetscScalar *b;
  PetscFunctionBeginUser;
  PetscCall(MatShellGetContext(J, &jv));
  PetscCall(VecGetArrayRead(v, &a));
  PetscCall(VecGetArray(y, &b));
  int rc = film_jacobian_apply(jv->fm, jv->ph, jv->J, a, b);
  PetscCall(VecRestoreArray(y, &b));
  PetscCall(VecRestoreArrayRead(v, &a));
  PetscCheck(!rc, PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory in the Jacobian product");
  PetscFunctionReturn(0);
}

/* aggregates of two graph rings (greedy, in node order), the aggregated
 * operator and the areas */
static PetscErrorCode coarse_setup(film_mf *mf) {
  PetscFunctionBeginUser;
  const film_mesh *fm = mf->fm;
  const film_sparse *s = &mf->sp;
  size_t n = fm->g.n;
  mf->agg = malloc(n * sizeof *mf->agg);
  size_t *queue = malloc(n * sizeof *queue), *depth = malloc(n * sizeof *depth);
  PetscCheck(mf->agg && queue && depth, PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory (aggregates)");
  for (size_t i = 0; i < n; i++) mf->agg[i] = (size_t)-1;
  size_t m = 0;
  for (size_t i0 = 0; i0 < n; i0++) {
    if (mf->agg[i0] != (size_t)-1) continue;
    size_t head = 0, tail = 0;
    queue[tail++] = i0, depth[i0] = 0, mf->agg[i0] = m;
    while (head < tail) {
      size_t i = queue[head++];
      if (depth[i] == 2) continue;
      for (size_t p = s->ia[i]; p < s->ia[i + 1]; p++) {
        size_t j = s->ja[p];
        if (mf->agg[j] != (size_t)-1) continue;
        mf->agg[j] = m, depth[j] = depth[i] + 1, queue[tail++] = j;
      }
    }
    m++;
  }
  free(queue), free(depth);
  mf->m = m;
  mf->Gc = malloc(m * m * sizeof *mf->Gc);
  mf->Jc = malloc(4 * m * m * sizeof *mf->Jc);
  mf->aw = calloc(m, sizeof *mf->aw);
  mf->work = malloc((2 * m + 4 * n) * sizeof *mf->work);
  mf->piv = malloc(2 * m * sizeof *mf->piv);
  PetscCheck(mf->Gc && mf->Jc && mf->aw && mf->work && mf->piv, PETSC_COMM_SELF, PETSC_ERR_MEM,
             "out of memory (coarse level of %zu aggregates)", m);
  fm->op->aggregate(fm->op, mf->agg, m, mf->Gc);
  for (size_t i = 0; i < n; i++) mf->aw[mf->agg[i]] += fm->g.a[i];
  mf->have_coarse = 1;
  PetscFunctionReturn(0);
}

/* J_c = Q^T J Q (column-major 2m x 2m) and its LU */
static PetscErrorCode coarse_jacobian(film_mf *mf) {
  PetscFunctionBeginUser;
  const film_mesh *fm = mf->fm;
  const film_sparse *s = &mf->sp;
  size_t n = fm->g.n, m = mf->m, M = 2 * m;
  double *Jc = mf->Jc, *dbar = mf->work, kp = mf->ph->P_ref / mf->ph->hstar;
  memset(Jc, 0, M * M * sizeof *Jc);
  memset(dbar, 0, m * sizeof *dbar);
#define JC(r, c) Jc[(c) * M + (r)]
  for (size_t i = 0; i < n; i++) {
    size_t Ia = mf->agg[i];
    for (size_t p = s->ia[i]; p < s->ia[i + 1]; p++) {
      size_t Jg = mf->agg[s->ja[p]];
      JC(Ia, Jg) += s->A[p];
      JC(Ia, m + Jg) += s->B[p];
    }
    JC(m + Ia, Ia) += s->c[i];
    dbar[Ia] += fm->g.a[i] * s->dpi[i];
  }
  for (size_t J = 0; J < m; J++) dbar[J] /= mf->aw[J];
  for (size_t Ia = 0; Ia < m; Ia++)
    for (size_t J = 0; J < m; J++) {
      double g = mf->Gc[Ia * m + J];
      JC(m + Ia, J) -= g * dbar[J];
      JC(m + Ia, m + J) -= kp * g;
    }
#undef JC
  PetscBLASInt bM = (PetscBLASInt)M, info = 0;
  LAPACKgetrf_(&bM, &bM, Jc, &bM, mf->piv, &info);
  PetscCheck(!info, PETSC_COMM_SELF, PETSC_ERR_MAT_LU_ZRPVT, "the coarse Jacobian is singular (LAPACK %d)", (int)info);
  PetscFunctionReturn(0);
}

/* the two-level preconditioner: y1 = P^-1 r, y = y1 + Q J_c^-1 Q^T (r - J y1) */
static PetscErrorCode twolevel_apply(PC pc, Vec r, Vec y) {
  film_mf *mf;
  PetscFunctionBeginUser;
  PetscCall(PCShellGetContext(pc, &mf));
  PetscCall(PCApply(mf->near, r, y));
  if (!mf->have_coarse) PetscFunctionReturn(0);
  size_t n = mf->fm->g.n, m = mf->m, N = 2 * n;
  double *rc = mf->work, *t = mf->work + 2 * m;
  const PetscScalar *ra;
  PetscScalar *ya;
  PetscCall(VecGetArrayRead(r, &ra));
  PetscCall(VecGetArray(y, &ya));
  PetscCheck(!film_jacobian_apply(mf->fm, mf->ph, &mf->sp, ya, t), PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory");
  memset(rc, 0, 2 * m * sizeof *rc);
  for (size_t i = 0; i < N; i++) rc[(i < n ? 0 : m) + mf->agg[i % n]] += ra[i] - t[i];
  PetscBLASInt bM = (PetscBLASInt)(2 * m), one = 1, info = 0;
  LAPACKgetrs_("N", &bM, &one, mf->Jc, &bM, mf->piv, rc, &bM, &info);
  for (size_t i = 0; i < N; i++) ya[i] += rc[(i < n ? 0 : m) + mf->agg[i % n]];
  /* post-smoothing: y += P^-1 (r - J y) */
  PetscCheck(!film_jacobian_apply(mf->fm, mf->ph, &mf->sp, ya, t), PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory");
  Vec tv = mf->tv, dv = mf->dv;
  if (!tv) {
    PetscCall(VecDuplicate(y, &mf->tv));
    PetscCall(VecDuplicate(y, &mf->dv));
    tv = mf->tv, dv = mf->dv;
  }
  PetscScalar *tva;
  PetscCall(VecGetArray(tv, &tva));
  for (size_t i = 0; i < N; i++) tva[i] = ra[i] - t[i];
  PetscCall(VecRestoreArray(tv, &tva));
  PetscCall(VecRestoreArray(y, &ya));
  PetscCall(VecRestoreArrayRead(r, &ra));
  PetscCall(PCApply(mf->near, tv, dv));
  PetscCall(VecAXPY(y, 1.0, dv));
  PetscFunctionReturn(0);
}

/* P's pattern: the film's stencil rows, the elastic rows' near field */
static PetscErrorCode near_prealloc(film_mf *mf, Mat *P) {
  PetscFunctionBeginUser;
  const surfop *op = mf->fm->op;
  size_t n = mf->fm->g.n, N = 2 * n;
  PetscInt *nnz = malloc(N * sizeof *nnz);
  PetscCheck(nnz, PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory");
  for (size_t i = 0; i < n; i++) {
    nnz[i] = (PetscInt)(2 * (mf->sp.ia[i + 1] - mf->sp.ia[i]));
    nnz[n + i] = 1 + (op && op->near_ia ? (PetscInt)(2 * (op->near_ia[i + 1] - op->near_ia[i])) : 0);
  }
  PetscCall(MatCreateSeqAIJ(PETSC_COMM_SELF, (PetscInt)N, (PetscInt)N, 0, nnz, P));
  free(nnz);
  PetscFunctionReturn(0);
}

PetscErrorCode film_mf_geometry(film_mf *mf, const film_mesh *fm) {
  PetscFunctionBeginUser;
  PetscCheck(fm->g.n == mf->fm->g.n && fm->g.ne == mf->fm->g.ne && fm->op, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ,
             "the moving film's graph or operator changed");
  PetscCheck(!mf->vschur && !mf->have_coarse, PETSC_COMM_SELF, PETSC_ERR_SUP, "moving nodes: the near-field "
             "preconditioner only (no coarse level, no displacement Schur)");
  mf->fm = fm, mf->jv.fm = fm;
  /* the operator's near field has its own pattern at the new positions: a new P, factored afresh at the
   * next Jacobian (until then the old factors stay, as on fixed nodes when a Jacobian is skipped) */
  mf->factored = 0, mf->repattern = 1;
  PetscFunctionReturn(0);
}

PetscErrorCode film_mf_setup(film_mf *mf, const film_mesh *fm, const film_phys *ph, double rtol, int coarse,
                             filmts_near_lu lu, Mat *J, Mat *P) {
  PetscFunctionBeginUser;
  /* OpenBLAS on one thread unless WETAD_BLAS_THREADS says otherwise,
   * whatever WETAD_THREADS gives the operator's product: the near field's
   * sparse LU calls the BLAS on small fronts, where a second thread costs
   * more than it saves (axi3d's band at r_cl = 20.6 um, MUMPS, WETAD_THREADS
   * = 2, 240 s from one checkpoint: 18 steps against 12 with two BLAS
   * threads; README, Environment) */
  filmts_blas_threads(util_blas_threads(1));
  memset(mf, 0, sizeof *mf);
  mf->fm = fm, mf->ph = ph, mf->rtol = rtol > 0 ? rtol : 1e-6;
  size_t n = fm->g.n, N = 2 * n;
  PetscCheck(!film_sparse_init(fm, &mf->sp), PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory (sparse Jacobian)");
  mf->jv = (film_jv){fm, ph, &mf->sp};
  PetscCall(MatCreateShell(PETSC_COMM_SELF, (PetscInt)N, (PetscInt)N, (PetscInt)N, (PetscInt)N, &mf->jv, J));
  PetscCall(MatShellSetOperation(*J, MATOP_MULT, (void (*)(void))film_jv_mult));
  const surfop *op = fm->op;
  int dirichlet = 0;
  for (size_t i = 0; i < n && !dirichlet; i++) dirichlet = fm->g.dirichlet[i];
  mf->vschur = op && op->solve && op->inv_ia && !dirichlet;
  if (mf->vschur)
    PetscCall(vschur_prealloc(mf, P));
  else
    PetscCall(near_prealloc(mf, P));
  mf->J = *J, mf->P = *P;
  if (mf->vschur) *P = *J; /* the KSP's matrices have J's size: P (n x n) is the PCSHELL's own */
  PetscCall(PCCreate(PETSC_COMM_SELF, &mf->near));
  /* L + K N_inv: BoomerAMG where PETSc has hypre (Debian's has), else
   * ILU(0).  Measured on the thread's film (fig6_2_base at l/2, 25398
   * nodes, the whole run of 105 steps): BoomerAMG 16.3 GMRES iterations
   * a solve and 195 s, its MUMPS LU 20.5 and 282 s, ILU(0) ~72 late in
   * the run and 350 s; on 6474 nodes 12.2, 10.0 and 24.6 (mfnk.h) */
#ifdef PETSC_HAVE_HYPRE
  PetscCall(PCSetType(mf->near, mf->vschur ? PCHYPRE : PCLU));
#else
  PetscCall(PCSetType(mf->near, mf->vschur ? PCILU : PCLU));
#endif
  /* [solver] near_lu.  auto: SuperLU's partial pivoting where a P = 0 row
   * has no diagonal in its own block, MUMPS elsewhere (the thread's film:
   * 18 s against SuperLU's 30 s, README).  mumps: MUMPS on those rows too,
   * with 200% more workspace (ICNTL(14)) for its delayed pivots unless
   * PETSC_OPTIONS sets it (its default estimate gave GMRES
   * DIVERGED_NANORINF at the first iteration, the 3-D runs at dt_min):
   * tests/d3_band.case 33.7 s against 39.2 s, t(4 um) - t_d the same to
   * 5e-5; axi3d at r_cl = 14.5 um 2x fewer seconds a step at 2x longer
   * steps (README).  Not auto's choice there: its digits follow the BLAS
   * kernel OpenBLAS picks for the CPU (d3_band 1536 against 1537 nodes
   * with OPENBLAS_CORETYPE unset), and the CI run of the revision that made
   * it the default failed without a visible cause */
  if (!mf->vschur) {
    int mumps = lu == FILMTS_LU_MUMPS || (lu == FILMTS_LU_AUTO && !dirichlet);
    PetscCall(PCFactorSetMatSolverType(mf->near, mumps ? MATSOLVERMUMPS : MATSOLVERSUPERLU));
    PetscBool set = PETSC_FALSE;
    if (mumps && dirichlet) PetscCall(PetscOptionsHasName(NULL, NULL, "-near_mat_mumps_icntl_14", &set));
    if (mumps && dirichlet && !set) PetscCall(PetscOptionsSetValue(NULL, "-near_mat_mumps_icntl_14", "200"));
  }
  PetscCall(PCSetOptionsPrefix(mf->near, "near_")); /* PETSC_OPTIONS="-near_..." (README) */
  PetscCall(PCSetFromOptions(mf->near));
  if (coarse && op && op->aggregate) PetscCall(coarse_setup(mf));
  PetscFunctionReturn(0);
}

PetscErrorCode film_mf_jacobian(film_mf *mf, const film_mesh *fm, double t, const double *x, const double *xd,
                                double shift) {
  PetscFunctionBeginUser;
  PetscCheck(fm->g.n == mf->fm->g.n && fm->op == mf->fm->op, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
             "the Jacobian's film is not the solve's");
  size_t n = fm->g.n;
  /* J's stencil, and with a tangential part its Couette term, which J x applies through the
   * operator's tangential product (film_jacobian_apply) and the preconditioner leaves out */
  int rc = film_jacobian_stencil(fm, mf->ph, t, x, xd, shift, &mf->sp);
  PetscCheck(rc >= 0, PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory in the film's sparse Jacobian");
  if (rc) PetscFunctionReturn(0); /* outside the domain: SNES fails the step on the residual */
  if (mf->keep_its > 0 && mf->factored && mf->cur_its <= mf->keep_its && shift <= 2 * mf->f_shift &&
      shift >= 0.5 * mf->f_shift)
    PetscFunctionReturn(0); /* the kept factors still precondition the current J well */
  mf->factored = 1, mf->f_shift = shift, mf->refactors++;
  if (mf->repattern) {
    PetscCall(MatDestroy(&mf->P));
    PetscCall(near_prealloc(mf, &mf->P));
    PetscCall(PCReset(mf->near));
    mf->repattern = 0;
  }
  if (mf->vschur) {
    PetscCall(vschur_assemble(mf));
    PetscCall(PCSetOperators(mf->near, mf->P, mf->P));
    PetscCall(PCSetUp(mf->near));
    PetscFunctionReturn(0);
  }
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
  PetscCall(PCSetOperators(mf->near, P, P));
  PetscCall(PCSetUp(mf->near));
  if (mf->have_coarse) PetscCall(coarse_jacobian(mf));
  PetscFunctionReturn(0);
}

/* the displacement-Schur preconditioner (mfnk.h): y = M^-1 r */
static PetscErrorCode vschur_apply(PC pc, Vec r, Vec y) {
  film_mf *mf;
  PetscFunctionBeginUser;
  PetscCall(PCShellGetContext(pc, &mf));
  const film_mesh *fm = mf->fm;
  const film_sparse *s = &mf->sp;
  size_t n = fm->g.n;
  double kp = mf->ph->P_ref / mf->ph->hstar;
  const PetscScalar *ra;
  PetscScalar *ya, *ta;
  PetscCall(VecGetArrayRead(r, &ra));
  PetscCall(VecGetArray(mf->vt, &ta));
  for (size_t i = 0; i < n; i++) { /* t = r1 - L r2 */
    double acc = ra[i];
    for (size_t p = s->ia[i]; p < s->ia[i + 1]; p++) {
      size_t j = s->ja[p];
      acc -= (s->A[p] - s->B[p] * s->dpi[j] / kp) / s->c[j] * ra[n + j];
    }
    ta[i] = acc;
  }
  PetscCall(VecRestoreArray(mf->vt, &ta));
  PetscCall(PCApply(mf->near, mf->vt, mf->vv));
  const PetscScalar *va;
  PetscCall(VecGetArrayRead(mf->vv, &va));
  fm->op->solve(fm->op, va, mf->vw); /* w = Gz^-1 v */
  PetscCall(VecGetArray(y, &ya));
  for (size_t j = 0; j < n; j++) {
    double g = (ra[n + j] + va[j]) / s->c[j];
    ya[j] = g, ya[n + j] = (mf->vw[j] - s->dpi[j] * g) / kp;
  }
  PetscCall(VecRestoreArray(y, &ya));
  PetscCall(VecRestoreArrayRead(mf->vv, &va));
  PetscCall(VecRestoreArrayRead(r, &ra));
  PetscFunctionReturn(0);
}

/* P = L + K N_inv (mfnk.h) into mf->P */
static PetscErrorCode vschur_assemble(film_mf *mf) {
  PetscFunctionBeginUser;
  const film_sparse *s = &mf->sp;
  const surfop *op = mf->fm->op;
  size_t n = mf->fm->g.n;
  double kp = mf->ph->P_ref / mf->ph->hstar;
  Mat P = mf->P;
  PetscCall(MatZeroEntries(P));
  for (size_t i = 0; i < n; i++) {
    PetscInt row = (PetscInt)i;
    for (size_t p = s->ia[i]; p < s->ia[i + 1]; p++) {
      size_t k = s->ja[p];
      PetscInt col = (PetscInt)k;
      double v = (s->A[p] - s->B[p] * s->dpi[k] / kp) / s->c[k], b = s->B[p] / kp;
      PetscCall(MatSetValues(P, 1, &row, 1, &col, &v, ADD_VALUES));
      for (size_t q = op->inv_ia[k]; q < op->inv_ia[k + 1]; q++) {
        PetscInt cj = (PetscInt)op->inv_ja[q];
        double w = b * op->inv_va[q];
        PetscCall(MatSetValues(P, 1, &row, 1, &cj, &w, ADD_VALUES));
      }
    }
  }
  PetscCall(MatAssemblyBegin(P, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(P, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

/* the pattern of L + K N_inv: row i's columns (counted with a marker) */
static PetscErrorCode vschur_prealloc(film_mf *mf, Mat *P) {
  PetscFunctionBeginUser;
  const film_sparse *s = &mf->sp;
  const surfop *op = mf->fm->op;
  size_t n = mf->fm->g.n;
  PetscInt *nnz = malloc(n * sizeof *nnz);
  size_t *mark = malloc(n * sizeof *mark);
  PetscCheck(nnz && mark, PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory");
  for (size_t i = 0; i < n; i++) mark[i] = (size_t)-1;
  for (size_t i = 0; i < n; i++) {
    PetscInt c = 0;
    for (size_t p = s->ia[i]; p < s->ia[i + 1]; p++) {
      size_t k = s->ja[p];
      if (mark[k] != i) mark[k] = i, c++;
      for (size_t q = op->inv_ia[k]; q < op->inv_ia[k + 1]; q++)
        if (mark[op->inv_ja[q]] != i) mark[op->inv_ja[q]] = i, c++;
    }
    nnz[i] = c;
  }
  PetscCall(MatCreateSeqAIJ(PETSC_COMM_SELF, (PetscInt)n, (PetscInt)n, 0, nnz, P));
  free(nnz), free(mark);
  PetscCall(VecCreateSeq(PETSC_COMM_SELF, (PetscInt)n, &mf->vt));
  PetscCall(VecDuplicate(mf->vt, &mf->vv));
  mf->vw = malloc(n * sizeof *mf->vw);
  PetscCheck(mf->vw, PETSC_COMM_SELF, PETSC_ERR_MEM, "out of memory");
  PetscFunctionReturn(0);
}

static PetscErrorCode count_its(KSP ksp, PetscInt it, PetscReal rnorm, void *ctx) {
  film_mf *mf = ctx;
  (void)ksp, (void)rnorm;
  if (it == 0) mf->ksp_solves++, mf->cur_its = 0;
  else mf->ksp_its++, mf->cur_its++;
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
  PetscCall(PCSetType(pc, PCSHELL));
  PetscCall(PCShellSetContext(pc, mf));
  PetscCall(PCShellSetApply(pc, mf->vschur ? vschur_apply : twolevel_apply));
  PetscCall(PCShellSetName(pc, mf->vschur ? "displacement Schur: AMG (or ILU) of L + K N_inv, Gz^-1 by FFT"
                                          : "near-field LU + coarse level"));
  PetscFunctionReturn(0);
}

void film_mf_destroy(film_mf *mf) {
  film_sparse_free(&mf->sp);
  if (mf->near) PCDestroy(&mf->near);
  if (mf->tv) VecDestroy(&mf->tv);
  if (mf->vt) VecDestroy(&mf->vt);
  if (mf->vv) VecDestroy(&mf->vv);
  free(mf->vw);
  if (mf->dv) VecDestroy(&mf->dv);
  free(mf->agg), free(mf->Gc), free(mf->Jc), free(mf->aw), free(mf->work), free(mf->piv);
  if (mf->J) MatDestroy(&mf->J);
  if (mf->P) MatDestroy(&mf->P);
  memset(mf, 0, sizeof *mf);
}
