/* mfnk.h -- the film's matrix-free Newton-Krylov solve (private to film/,
 * used by filmts.c), for a surface operator without a dense form (the 3-D
 * film's H-matrix, solid/trisurf.h): J v by film_jacobian_apply (the
 * sparse mass rows and one operator product) as a PETSc shell, GMRES, and
 * as its preconditioner the LU of the sparse matrix
 *
 *   P = [A, B; diag(c) - N diag(dpi), -N P_ref / h*],
 *
 * N the operator's near field (surfop near_ia/ja/va: the entries between
 * neighbouring nodes).  The far field is smooth and GMRES takes it; the
 * iteration counts are reported (film_mf_stats).  Fixed nodes, no
 * tangential part. */
#ifndef WETAD_FILM_MFNK_H
#define WETAD_FILM_MFNK_H

#include <petscksp.h>

#include "film/film.h"

typedef struct {
  const film_mesh *fm;
  const film_phys *ph;
  film_sparse sp;
  Mat J, P;
  double rtol;
  long ksp_its, ksp_solves;
} film_mf;

/* the shell J and the preconditioner matrix P (preallocated) for fm */
PetscErrorCode film_mf_setup(film_mf *mf, const film_mesh *fm, const film_phys *ph, double rtol, Mat *J,
                             Mat *P);
/* the Jacobian at (t, x, xdot, shift): the sparse blocks, P's values */
PetscErrorCode film_mf_jacobian(film_mf *mf, double t, const double *x, const double *xd, double shift);
/* GMRES with the LU of P */
PetscErrorCode film_mf_ksp(film_mf *mf, KSP ksp);
void film_mf_destroy(film_mf *mf);

#endif
