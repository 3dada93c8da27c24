/* sweep.h -- the faces' sweep rates of a film on moving nodes (private to
 * film/, used by filmts.c): rates whose divergence is the time
 * integrator's own derivative of the areas, so that the discrete geometric
 * conservation law holds under any linear multistep method (film.h,
 * film_ale).  The integrator differentiates the areas A as the second half
 * of its transient variable C = (x, A - A0) (TSBDF; backward Euler: the
 * difference from the last accepted state).
 *
 * An axisymmetric chain: A are the areas its faces enclose (r_e^2 / 2, nA
 * = ne), and their derivatives are the rates.
 *
 * A triangle film (film_mesh_tri): its faces enclose nothing, so A are the
 * control volumes' areas (nA = n), and the rates are the faces' geometric
 * ones over the step so far, S_e / dt (film_face_swept from the last
 * accepted positions), plus the gradient of a potential on the graph,
 *   rate_e = S_e / dt + (phi_R - phi_L),
 *   sum over the edges at i of (phi_j - phi_i) = dA_i/dt - div(S / dt)_i.
 * The graph Laplacian (unit weights, the potential pinned to 0 at node 0)
 * is factored once per mesh: its connectivity does not change as the nodes
 * move.  The correction is what BDF2's variable-step derivative of the
 * areas differs from the geometric rate by (second order in the step;
 * under backward Euler round-off, the polygon identity). */
#ifndef WETAD_FILM_SWEEP_H
#define WETAD_FILM_SWEEP_H

#include <petscksp.h>

#include "film/film.h"

typedef struct {
  int tri;                 /* a triangle film (else a chain) */
  size_t n, ne, nA;
  double *A0, *A_last;     /* nA: the run's reference and the last accepted state's A - A0 */
  double *rate;            /* ne: the faces' sweep rates at the last film_sweeps_rates */
  double *xy_last, *adot;  /* 2 n, n: the accepted positions, dA/dt (a triangle film) */
  double *S;               /* ne: the geometric swept areas (a triangle film) */
  Mat L;
  KSP ksp;
  Vec b, phi;
} film_sweeps;

/* For fm's film at the run's start: A0 its areas (a chain's enclosed
 * ones, a triangle film's control volumes) and, on triangles, the
 * Laplacian's factors.  0, or -1 with the reason in *why (a film that is
 * neither, out of memory, PETSc failed). */
int film_sweeps_start(film_sweeps *s, const film_mesh *fm, const char **why);
/* A - A0 at fm's current positions (nA) */
void film_sweeps_areas(const film_sweeps *s, const film_mesh *fm, double *A);
/* the state at fm's positions accepted: A_last, xy_last */
void film_sweeps_accept(film_sweeps *s, const film_mesh *fm);
/* s->rate at fm's current positions at time t, the last accepted state at
 * t_last: dAdt the integrator's derivative of A (nA), or NULL for the
 * backward difference from the accepted state */
PetscErrorCode film_sweeps_rates(film_sweeps *s, const film_mesh *fm, double t, double t_last, const double *dAdt);
void film_sweeps_free(film_sweeps *s);

#endif
