/* mfnk.h -- the film's matrix-free Newton-Krylov solve (private to film/,
 * used by filmts.c), for a surface operator without a dense form (the 3-D
 * film's H-matrix, solid/trisurf.h): J v by film_jacobian_apply (the
 * sparse mass rows and one operator product) as a PETSc shell, GMRES, and
 * as its preconditioner the LU of the sparse matrix
 *
 *   P = [A, B; diag(c) - N diag(dpi), -N P_ref / h*],
 *
 * N the operator's near field (surfop near_ia/ja/va: the entries between
 * neighbouring nodes).  Once a contact forms the pressure is set by the
 * elastic rows over the whole contact and the near field alone is a poor
 * preconditioner (GMRES 4-7 -> 33-37 iterations, README); so, when the
 * operator can aggregate itself (surfop aggregate) and the caller asks for
 * it (filmts_opts mf_coarse), a coarse level follows each near-field solve: the nodes grouped into aggregates of two
 * graph rings, the Galerkin coarse Jacobian with the piecewise-constant
 * prolongation Q, J_c = Q^T J Q (its elastic rows from Gc = Q^T Gz Q, built
 * once per mesh from the H-matrix's blocks, times each aggregate's
 * area-weighted Pi'), dense LU, and
 *   y1 = P^-1 r,  y2 = y1 + Q J_c^-1 Q^T (r - J y1),  y = y2 + P^-1 (r - J y2).
 * Measured (README): in the contact regime 11-27 GMRES iterations instead
 * of 33-37, but each costs two products and two sparse solves: not faster
 * yet, so not the default.
 * The LU of P: SuperLU (partial pivoting) when the film has P = 0 rows,
 * else MUMPS.  PETSc options with the prefix near_ change it
 * (PETSC_OPTIONS="-near_pc_factor_mat_solver_type superlu").
 * An operator that inverts itself (surfop solve and the near field of
 * Gz^-1, the spectral operator of solid/specop.h) on a film without P = 0
 * rows gets instead the displacement-Schur preconditioner: with the load
 * w = dpi dg + kp dp (kp = P_ref / h*) and v = Gz w the Newton system is
 * exactly
 *   (L + K Gz^-1) v = r1 - L r2,   L = (A - B diag(dpi) / kp) diag(1 / c),  K = B / kp,
 *   dg = (r2 + v) / c,  dp = (Gz^-1 v - dpi dg) / kp,
 * and the preconditioner is one BoomerAMG V-cycle (hypre; ILU(0) where
 * PETSc lacks hypre) of L + K N_inv (n x n, N_inv the near field of
 * Gz^-1, whose kernel falls off as r^-3, not r^-1 as Gz's), Gz^-1 itself
 * by FFT.  Measured on the thread's film of 25398 nodes (model thread, 19
 * steps): ILU(0) 9 s and 5.4 GMRES iterations a solve, against 97 s and 25
 * with the LU of the 2n x 2n near-field matrix (MUMPS); the LU of
 * L + K N_inv (MUMPS) 18 s and 4.9.  Over a whole run (105 steps, the
 * droplets forming) ILU(0) degrades to ~72 iterations a solve (350 s);
 * BoomerAMG keeps 16.3 (195 s), the exact LU of L + K N_inv 20.5 (282 s).
 * Fixed nodes.  With the operator's tangential part, J x carries the
 * Couette term (film_jacobian_apply through its tangential product) and the
 * preconditioners leave it out (its coupling is dense; ~2% at nu = 0.49),
 * as the co-moving load-Schur preconditioner does (film/newton.h). */
#ifndef WETAD_FILM_MFNK_H
#define WETAD_FILM_MFNK_H

#include <petscksp.h>

#include "film/film.h"
#include "film/filmts.h" /* filmts_near_lu */

/* J v of a film's stencil Jacobian (film_jacobian_apply) as a PETSc shell
 * product: the shell's context is a film_jv, which its owner keeps current
 * (the matrix-free solve below, and newton.h's on moving nodes) */
typedef struct {
  const film_mesh *fm;
  const film_phys *ph;
  const film_sparse *J;
} film_jv;
PetscErrorCode film_jv_mult(Mat J, Vec X, Vec Y);

typedef struct {
  const film_mesh *fm;
  const film_phys *ph;
  film_sparse sp;
  film_jv jv; /* J's shell context: fm, ph, &sp */
  Mat J, P;
  double rtol;
  long ksp_its, ksp_solves;
  /* keep the near-field factors across Newton iterations and steps until
   * a solve takes more than keep_its iterations or the time step's shift
   * has changed by more than 2x (0: refactor at every Jacobian); J itself
   * is always the current one */
  int keep_its, factored;
  int repattern; /* moving nodes: P's pattern to be taken afresh at the next factorisation */
  long cur_its, refactors;
  double f_shift;
  /* the coarse level (when the operator can aggregate itself): m
   * aggregates of the graph, agg[i] node i's, Gc = P^T Gz P (m x m), the
   * coarse Jacobian's LU (2m x 2m, column-major, pivots) */
  size_t m, *agg;
  double *Gc, *Jc, *aw, *work;
  int *piv, have_coarse;
  PC near;             /* the LU of P, applied inside the two-level PCSHELL */
  int vschur;          /* the displacement-Schur preconditioner (an operator that inverts itself) */
  Vec vt, vv;          /* its n-vectors */
  double *vw;          /* its scratch (n) */
  Vec tv, dv;          /* its scratch */
} film_mf;

/* the shell J and the preconditioner matrix P (preallocated) for fm; with
 * coarse (and an operator that aggregates) the two-level preconditioner;
 * lu the near-field LU (filmts.h) */
PetscErrorCode film_mf_setup(film_mf *mf, const film_mesh *fm, const film_phys *ph, double rtol, int coarse,
                             filmts_near_lu lu, Mat *J, Mat *P);
/* Moving nodes: the film at its new positions (the same graph, its
 * operator rebuilt there); P's pattern follows the operator's near field
 * and is factored afresh at the next Jacobian.  The near-field
 * preconditioner only. */
PetscErrorCode film_mf_geometry(film_mf *mf, const film_mesh *fm);
/* the Jacobian at (t, x, xdot, shift): the sparse blocks, and P's values
 * and factors (unless kept, keep_its); fm is the solve's film or, on moving
 * nodes, a copy of it with the step's sweep rates (filmts.c film_at: the
 * film's own ale.sweep is not the solver's, and a Jacobian without the
 * faces' motion made Newton converge linearly, ~10x an iteration, on the
 * co-moving band) */
PetscErrorCode film_mf_jacobian(film_mf *mf, const film_mesh *fm, double t, const double *x, const double *xd,
                                double shift);
/* GMRES with the LU of P */
PetscErrorCode film_mf_ksp(film_mf *mf, KSP ksp);
void film_mf_destroy(film_mf *mf);

#endif
