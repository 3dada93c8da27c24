/* newton.h -- the film's Newton linear solve (private to film/, used by
 * filmts.c): the Jacobian J = [A B; C D] of film_jacobian_blocks applied
 * exactly as a PETSc shell, and the Schur-complement solve of J as the
 * preconditioner,
 *   S y1 = r1 + (h* / P_ref) B K r2,   y2 = -(h* / P_ref) K (r2 - C y1),
 * S = A - B D^-1 C, K = Gz^-1 (filmts.h, filmts_factors).
 *
 * Refreshed at every Jacobian (keep_its = 0) the preconditioner is J's own
 * inverse and the Krylov method is PREONLY: the exact Newton step.  With
 * keep_its > 0 it is kept across Newton iterations and time steps, GMRES
 * (right-preconditioned, so its residual is J's) solves with the exact J
 * of the current state, and the factor (S's LU; on moving nodes S_z's,
 * below) is rebuilt only when the last solve took more than keep_its
 * iterations or failed.  The film's Jacobian
 * changes slowly where nothing crosses the nodes (co-moving nodes, the
 * quasi-steady film away from the line), so most steps then cost O(n^2)
 * instead of O(n^3).  Newton converges to the same tolerances either way.
 *
 * On moving nodes K = Gz^-1 and Gv K would change with the positions at
 * every step (4.7 n^3 a step).  There the preconditioner eliminates the
 * load increment instead, z = Pi' c y1 + (P_ref / h*) y2, which needs no
 * inverse of Gz: the elastic rows give y1 = (r2 + Gz z) / c, and the mass
 * rows' stencil part (film_jacobian_stencil: J less the Couette term's
 * dense coupling) leaves
 *   S_z z = r1 - M diag(1/c) r2,  S_z = M diag(1/c) Gz + (h* / P_ref) B_s,
 *   M = A_s - (h* / P_ref) B_s diag(Pi' c),   y2 = (h* / P_ref)(z - Pi' c y1),
 * built in O(n^2) from the stencil and factored by one n x n LU.  It omits
 * the Couette term (~2% at nu = 0.49), so GMRES (right-preconditioned)
 * solves with the exact J: to 1e-9 when keep_its = 0 (the Newton step as
 * exact as PREONLY's), to rtol with keep_its > 0. */
#ifndef WETAD_FILM_NEWTON_H
#define WETAD_FILM_NEWTON_H

#include <petscksp.h>
#include <petscsnes.h>

#include "film/filmts.h"
#include "film/mfnk.h"

typedef struct {
  size_t n;
  const film_phys *ph;
  int moving;           /* nodes move: J by its stencil, the load-Schur solve (below) */
  int keep_its;         /* 0: refresh at every Jacobian (PREONLY); > 0: GMRES, refresh past this many iterations */
  double rtol;          /* GMRES's relative residual decrease */
  int exact;            /* > 0 (keep_its > 0): Newton failed on kept factors, so the next `exact` accepted
                         * steps take exact steps, as keep_its = 0 (filmts.c poststage) */
  int ksp_keep;         /* the keep_its the KSP is configured for (keep_its, or 0 while exact) */
  /* the current Jacobian: row-major A and B (seen by PETSc as A^T, B^T),
   * Gz, Pi' c and c = abar / a (moving nodes; 1 on fixed ones) */
  double *A, *B, *dpi;
  Mat Am, Bm, Gzm;
  Vec dpiv, cv;
  /* the preconditioner: the Schur solve of the Jacobian at its last refresh */
  const filmts_factors *sc; /* fixed nodes: the caller's K, Gv K */
  double *S;
  Mat Sm, Sf, Kp, Bp, Gzp;
  Vec dpip, cvp;
  int have_pc, lu_failed;
  /* moving nodes: J as its stencil plus the Couette term through the
   * operator (no dense blocks, nor the fixed nodes' views and copies
   * above), and the load-Schur preconditioner (no K; see above) */
  const film_mesh *fm; /* the current geometry's film (its operator) */
  film_sparse sj;      /* the current J's stencil part and Couette coefficients */
  film_jv jv;          /* J's shell context (fm, ph, &sj) */
  double *Mv;          /* nnz: M on the stencil, at the last refresh */
  double *cinv, *dpz;  /* n: 1 / c and Pi' c at the last refresh */
  double *t1;          /* n: scratch */
  Vec w1, w2, in1, in2, out1, out2; /* scratch; array-less views of the halves of a 2n-vector */
} film_newton;

/* n x n blocks for fm (sc: the Schur factors on fixed nodes; moving nodes
 * need none), the shell J (2n x 2n) to hand to SNES.  0 or PETSc's
 * error. */
PetscErrorCode film_newton_setup(film_newton *nt, const film_mesh *fm, const filmts_factors *sc,
                                 const film_phys *ph, int moving, int keep_its, double rtol, Mat *J);
/* the operator part of the current Jacobian after the geometry changed */
PetscErrorCode film_newton_geometry(film_newton *nt, const film_mesh *fm);
/* the Jacobian at (t, x, xdot, shift) of fm; the preconditioner too when it
 * is due (ksp: the last solve's iterations and reason) */
PetscErrorCode film_newton_jacobian(film_newton *nt, const film_mesh *fm, KSP ksp, double t, const double *x,
                                    const double *xd, double shift);
/* the linear solve of the SNES's KSP: PREONLY or GMRES, the Schur PCSHELL */
PetscErrorCode film_newton_ksp(film_newton *nt, KSP ksp);
void film_newton_destroy(film_newton *nt);
/* row-major n x n array into a SeqDense (column-major) matrix */
PetscErrorCode film_dense_fill(Mat M, const double *a, size_t n);

/* Newton's convergence test (SNESSetConvergenceTest, with the nonlinear
 * step failures unbounded so that a failed line search reaches it):
 * PETSc's default, then a failed line search converges if ||F|| has met
 * its round-off floor (below 1e-6 of the solve's first ||F|| and 1e3
 * atol, or after an accepted update that changed no h by more than 1e-3 of
 * the time integrator's atol_h) and fails the solve otherwise; with `stall` (the matrix-free
 * solve) two iterations in a row each reducing ||F|| by less than 10% fail
 * it unless the update rule holds; with `inc` the increment test below.
 * The reasons and the measurements are at the function. */
typedef struct {
  int stall;     /* the stall rule on */
  double atol;   /* snes_atol */
  double fn[2];  /* the last two ||F|| */
  double fn0;    /* the solve's first ||F|| */
  /* the update rule: the film's n h/h* rows and the time integrator's
   * absolute tolerance on them (atol_h / h*); xk the iterate the last call
   * saw, dk the largest |change| of an h row over the last accepted update
   * (NAN before one) */
  size_t n;
  double tol_h;
  double *xk, dk;
  /* the increment test (inc > 0): Newton has also converged after two
   * full steps in a row (dkp, dk; full counts them) that contract, rho =
   * dk / dkp < 0.5, once the error they leave, dk rho / (1 - rho), is
   * below inc tol_h */
  double inc, dkp;
  int full;
} film_snes_test;
/* the SNES as every film solve has it: Newton with the backtracking line
 * search, tolerances st->atol, rtol, stol and max_it iterations, the test
 * above on st, failed line searches passed on to it */
PetscErrorCode film_snes_newton(SNES snes, film_snes_test *st, double rtol, double stol, int max_it);
void film_snes_test_free(film_snes_test *c);
PetscErrorCode film_snes_converged(SNES snes, PetscInt it, PetscReal xn, PetscReal sn, PetscReal fn,
                                   SNESConvergedReason *reason, void *ctx);

#endif
