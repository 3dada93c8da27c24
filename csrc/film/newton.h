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
 * of the current state, and the factors (S's LU and, on moving nodes, K
 * and Gv K of the nodes' current positions) are rebuilt only when the last
 * solve took more than keep_its iterations or failed.  The film's Jacobian
 * changes slowly where nothing crosses the nodes (co-moving nodes, the
 * quasi-steady film away from the line), so most steps then cost O(n^2)
 * instead of O(n^3).  Newton converges to the same tolerances either way. */
#ifndef WETAD_FILM_NEWTON_H
#define WETAD_FILM_NEWTON_H

#include <petscksp.h>

#include "film/filmts.h"

typedef struct {
  size_t n;
  const film_phys *ph;
  int moving;           /* nodes move: the factors follow the geometry (own) */
  int keep_its;         /* 0: refresh at every Jacobian (PREONLY); > 0: GMRES, refresh past this many iterations */
  double rtol;          /* GMRES's relative residual decrease */
  /* the current Jacobian: row-major A and B (seen by PETSc as A^T, B^T),
   * Gz, Pi' c and c = abar / a (moving nodes; 1 on fixed ones) */
  double *A, *B, *dpi;
  Mat Am, Bm, Gzm;
  Vec dpiv, cv;
  /* the preconditioner: the Schur solve of the Jacobian at its last refresh */
  const filmts_factors *sc; /* fixed nodes: the caller's; moving: &own */
  filmts_factors own;
  int own_stale;        /* moving: the geometry changed since own was built */
  double *S;
  Mat Sm, Sf, Kp, Bp, Gzp;
  Vec dpip, cvp;
  int have_pc, lu_failed;
  Vec w1, w2, in1, in2, out1, out2; /* scratch; array-less views of the halves of a 2n-vector */
} film_newton;

/* n x n blocks for fm (sc: the Schur factors on fixed nodes; moving nodes
 * build their own), the shell J (2n x 2n) to hand to SNES.  0 or PETSc's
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

#endif
