/* film.h -- the thin liquid film between an elastic solid and a rigid
 * substrate: Reynolds equation with disjoining pressure, coupled to the
 * solid through its elastic surface operator (thesis Eqs 2.8-2.16, 2.18).
 *
 *   dh/dt + div( h v_e / 2 - h^3 / (12 eta) grad P ) = 0          (2.8, 2.18)
 *   h = gap(t) + s(r) - z_d(r) + sum_j Gz_ij q_j,  q = P + Pi(h)    (2.12, 2.15, 2.16)
 *   Pi(h) = C [ (h* / h)^n - (h* / h)^m ],  C = |S| (n-1)(m-1) / (h* (n-m))   (2.9, 2.10)
 *   v_e = d/dt (tangential surface displacement) = Gv dq/dt,  v_s = 0
 *
 * The film lives on a graph of nodes and edges (vertex-centred finite
 * volumes), so the same code serves the axisymmetric line of nodes
 * (film_mesh_axi) and a 2-D surface mesh: node i has control volume a_i,
 * edge e joins nodes (L, R) with transmissibility w_e = face length / edge
 * length and face length l_e; Gv has one row per edge (displacement along
 * the edge per nodal load).  Nodes flagged dirichlet have P = 0 (the outer
 * edge of the film, Eq. 2.19's P_f = 0 outside the contact).
 *
 * Unknowns (2n): g_i = h_i / h* and p_i = P_i / P_ref (linear in h, so the
 * liquid volume is conserved exactly by any linear multistep integrator).
 * Residuals, implicit DAE form F(t, x, xdot) = 0:
 *   F_h,i = gdot_i + (net volume outflux of node i) / (a_i h*)   [1/s]  (mass)
 *   F_p,i = (h_i - gap - s_i + zd_i - (Gz q)_i) / h*             [-]    (elastic gap)
 *   (dirichlet nodes: F_h,i = p_i).  h <= 0 is outside the domain.
 * In the axisymmetric case areas and face lengths are per radian.
 */
#ifndef WETAD_FILM_H
#define WETAD_FILM_H

#include <stddef.h>

#include "solid/surfop.h"

/* Where the film lives: the node/edge graph of the vertex-centred finite
 * volumes. */
typedef struct {
  size_t n;              /* nodes */
  double *a;             /* control-volume area [m^2] (axisymmetric: int r dr) */
  double *x;             /* node coordinates, 2 per node [m] (axisymmetric: r, 0) */
  size_t ne;             /* edges */
  size_t *e;             /* 2 ne node indices (L, R) */
  double *w;             /* face length / edge length [-] */
  double *lf;            /* face length [m] */
  unsigned char *dirichlet; /* 1: P = 0 at this node */
  /* a film from triangles (film_mesh_tri; else 0 and NULL): the triangles
   * and the edge of each side j (nodes tri[3 t + j], tri[3 t + (j + 1) % 3]),
   * the median dual's faces on moving nodes (film_face_swept) */
  size_t nt;
  size_t *tri, *tri_e;   /* 3 nt each */
} film_graph;

/* What the gap is made of besides the approach and the deformation, at the
 * nodes. */
typedef struct {
  double *s;             /* undeformed gap shape without the approach [m] */
  double *zd;            /* substrate topography (defect) [m] */
} film_topo;

/* Moving nodes (ALE: the co-moving contact line).  The graph, topography
 * and operator are those of the nodes' positions at the time the residual
 * is evaluated (the caller updates them).  The mass unknown of node i is
 * then its liquid volume over a fixed reference area,
 *   x_i = a_i(t) h_i / (abar_i h*),
 * linear in the state, so that any linear multistep integrator conserves
 * the volume sum abar_i x_i h* exactly; face e (edge L -> R) moves along its
 * edge and sweeps area at the rate sweep_e [m^2/s] (axisymmetric: per
 * radian; l_e w_e in the limit, the solver's discrete rate in a run:
 * filmts.h), taking the volume h_e sweep_e from R's control volume into
 * L's.  The solid's tangential surface velocity of the Couette term is the
 * backward difference (Gv q - u_prev) / (t - t_prev) of the displacement
 * along the edges at the faces' current positions, u_prev being that of the
 * last accepted state (t_prev) there: a node-following derivative G q-dot
 * would miss the motion of the load pattern under the solid (first order in
 * time; the term carries (1 - 2 nu) and is small for these elastomers). */
typedef struct {
  double *abar;          /* n reference areas; NULL: the nodes are fixed and x_i = h_i / h* */
  double *sweep;         /* ne face sweep rates [m^2/s] */
  double *u_prev;        /* ne (when the operator has a tangential part) [m] */
  double t_prev;         /* [s] */
} film_ale;

/* A film: its graph, its topography and the elastic surface operator on its
 * nodes (NULL = rigid; tangential rows, when present, per edge), and the
 * motion of its nodes.  The solver's factors are not here: they belong to
 * the solver (filmts.h). */
typedef struct {
  film_graph g;
  film_topo topo;
  surfop *op;            /* owned: film_mesh_free frees it */
  film_ale ale;          /* owned; ale.abar NULL: fixed nodes */
} film_mesh;

/* Axisymmetric moving nodes: u_prev at the faces' current positions from
 * the tangential displacement Uf[0..nf-1] of the last accepted state
 * (time t_prev) at its own face radii rf[0..nf-1] (increasing): for the same
 * faces (nf = ne) U_prev + (r_e - rf_e) dU_prev/dr, so that the backward
 * difference is the face-following one less w dU/dr (exact for a load
 * pattern travelling with the nodes, whatever the step), else the lab-frame
 * value interpolated linearly; with moving nodes and a tangential part only. */
void film_ale_prev_axi(film_mesh *fm, const double *rf, const double *Uf, size_t nf, double t_prev);
/* The area (per radian) that each face of an axisymmetric film encloses,
 * r_e^2 / 2 (ne): its time derivative is the face's sweep rate.  0, or -1
 * when the faces are not the chain of an axisymmetric film. */
int film_face_enclosed(const film_mesh *fm, double *A);
/* A triangle film's faces (film_mesh_tri) swept from the nodes at xy0 (2
 * per node) to their current positions: S[e] is the area face e's
 * median-dual segments (mid-edge to centroid, in one or two triangles)
 * sweep, positive when edge e's first node's control volume gains it.  As
 * the control volume of node i is a third of each of its triangles, sum over
 * its faces of +-S equals a_i(now) - a_i(xy0) exactly (the polygon identity)
 * whatever the paths, for every node whose boundary sides stay on their
 * lines (a mirror plane, a fixed arc).  0, or -1 when fm has no triangles. */
int film_face_swept(const film_mesh *fm, const double *xy0, double *S);
/* The faces' radii (ne) of an axisymmetric film: mid-edge. */
void film_face_radii(const film_mesh *fm, double *rf);

/* h_i = h* x_i (fixed nodes) or h* x_i abar_i / a_i (moving) [m] */
void film_thickness(const film_mesh *fm, const double *x, double hstar, double *h);
/* Set the nodes moving with reference areas abar = the current areas (x is
 * then h / h* at this instant) and zero sweep; u_prev allocated when the
 * operator has a tangential part.  0, or -1 on out of memory. */
int film_ale_init(film_mesh *fm);

typedef enum { GAP_FHS = 0, GAP_LINEAR = 1 } film_gap_mode;

typedef struct {
  double eta;            /* viscosity [Pa s] */
  double S;              /* |S_Pi| [N/m]; 0 switches the disjoining pressure off */
  double hstar;          /* h* [m] */
  int n, m;              /* exponents of Eq. 2.9 */
  double C;              /* prefactor of Eq. 2.10 [Pa] (derived) */
  film_gap_mode gap_mode;
  double b0, b1, t_c;    /* GAP_FHS: gap(t) = b0 + (b1 - b0) f_hs(2t/t_c - 1) [m, m, s] */
  double h0, V;          /* GAP_LINEAR: gap(t) = h0 - V t [m, m/s] */
  double P_ref;          /* pressure scale of the unknowns p [Pa] */
} film_phys;

void film_phys_init(film_phys *ph);          /* derive C */
double film_fhs(double x);                   /* smooth Heaviside, Eq. 2.14 */
double film_gap(const film_phys *ph, double t);
/* Pi(h), dPi/dh, d2Pi/dh2 */
void film_pi(const film_phys *ph, double h, double *pi, double *dpi, double *d2pi);

/* Residual F(t, x, xdot) (2n); x, xdot, F as in the header comment.
 * Returns 0, or 1 if some h <= 0 (F is then not computed). */
int film_residual(const film_mesh *fm, const film_phys *ph, double t, const double *x,
                   const double *xdot, double *F);
/* Dense Jacobian J = dF/dx + shift dF/dxdot, row-major 2n x 2n (needs the
 * operator's dense forms). */
void film_jacobian(const film_mesh *fm, const film_phys *ph, double t, const double *x,
                   const double *xdot, double shift, double *J);

/* The Jacobian's blocks J = [A B; C D] of the mass rows (n x n each,
 * row-major): A = d(mass)/dg, B = d(mass)/dp; the elastic rows are
 * C = I - Gz diag(Pi'), D = -Gz P_ref/h*.  If S is not NULL, also the Schur
 * complement S = A - B D^-1 C, built in O(n ne) from K = Gz^-1 (n x n) and
 * GvK = Gv K (ne x n; NULL without a tangential part), the solver's
 * factors.  A may be NULL (not built); dpi (n, may be NULL) receives Pi'(h).
 * The tangential terms use the operator's dense Gv. */
void film_jacobian_blocks(const film_mesh *fm, const film_phys *ph, double t, const double *x,
                          const double *xdot, double shift, double *A, double *B, double *S,
                          const double *K, const double *GvK, double *dpi);

/* The Jacobian without dense blocks, for a matrix-free operator (the 3-D
 * film): the mass rows' A and B on the graph's stencil (CSR: each node,
 * then its edge neighbours), and what the elastic rows need, c (dh/d(h* x)
 * per node) and dpi = Pi'(h) c; the elastic rows are then
 * C = diag(c) - Gz diag(dpi), D = -Gz P_ref / h*, applied through the
 * operator.  No tangential (Couette) part: film_jacobian_sparse returns -1
 * when the operator has one. */
typedef struct {
  size_t n, nnz;
  size_t *ia, *ja;  /* CSR pattern */
  size_t *diag;     /* n: position of (i, i) */
  size_t *epos;     /* 4 ne: positions of (L, L), (L, R), (R, L), (R, R) of edge (L, R) */
  double *A, *B;    /* nnz values */
  double *dpi, *c;  /* n each */
  double *work;     /* 3 n + ne: film_jacobian_apply's scratch (so a product allocates nothing) */
  /* film_jacobian_stencil: the Couette term's part of J, which is dense
   * through the operator's tangential part Gv (ne x n, face displacement
   * per load): row L of the mass rows gains cpl[2e] (Gv v)_e and row R
   * cpl[2e + 1] (Gv v)_e, v = kq P_ref y2 + (kq h* dpi + dqd) y1 (couette 0:
   * none) */
  int couette;
  double kq;
  double *cpl, *dqd; /* 2 ne, n */
} film_sparse;
int film_sparse_init(const film_mesh *fm, film_sparse *J);
void film_sparse_free(film_sparse *J);
/* J at (t, x, xdot, shift) into J's values: 0, 1 if some h <= 0, -1 with a
 * tangential part */
int film_jacobian_sparse(const film_mesh *fm, const film_phys *ph, double t, const double *x,
                         const double *xdot, double shift, film_sparse *J);
/* the same stencil part whatever the operator: with a tangential part it is
 * J less the Couette term's dense coupling (a preconditioner's Jacobian) */
int film_jacobian_stencil(const film_mesh *fm, const film_phys *ph, double t, const double *x,
                          const double *xdot, double shift, film_sparse *J);
/* Jv = J v (2n), one operator product, and a tangential one for the Couette
 * term when J has it (J's scratch: not reentrant): 0 */
int film_jacobian_apply(const film_mesh *fm, const film_phys *ph, const film_sparse *J, const double *v,
                        double *Jv);

/* Liquid volume sum a_i h_i over non-dirichlet nodes [m^3] (axisymmetric:
 * per radian); with moving nodes, sum abar_i h* x_i (the same). */
double film_volume(const film_mesh *fm, const film_phys *ph, const double *x);
/* Volume flux leaving through edges into dirichlet nodes [m^3/s] (with
 * moving nodes, relative to the moving faces). */
double film_outflow(const film_mesh *fm, const film_phys *ph, double t, const double *x, const double *xdot);
/* (the force of an axisymmetric load: num_axi_hat_force, base/num.h) */
/* The volume balance of a run, V0 - V - sum of the discrete outflow,
 * over V0, at its accepted states: with backward Euler the outflow
 * dt F(x_{k+1}, (x_{k+1} - x_k) / dt) (film_outflow) is exactly what the
 * mass rows remove, so the balance is round-off (BDF2 has no such
 * identity).  film_balance_step at each accepted state x (2 n of fm):
 * start = 1 begins it there (V0 its volume); otherwise a state later than
 * the last adds its step's outflow and the worst imbalance is kept; the
 * state is kept for the next (its mesh may change between steps when the
 * transfer keeps the volume, the new mesh's first state at the same time
 * only replacing it).  0, or -1 on out of memory. */
typedef struct {
  double *x;
  double t, V0, out, max;
} film_balance;
int film_balance_step(film_balance *b, const film_mesh *fm, const film_phys *ph, int start, double t,
                      const double *x);
void film_balance_free(film_balance *b);
/* Load q = P + Pi(h) at every node [Pa]. */
void film_load(const film_mesh *fm, const film_phys *ph, const double *x, double *q);

/* Consistent initial state at time t with P = 0 (solves the elastic gap
 * equation for h by Newton).  0, or -1 if it did not converge. */
int film_initial(const film_mesh *fm, const film_phys *ph, double t, double *x);

/* Axisymmetric film from radii r[0] = 0 < ... < r[n-1] (last node
 * dirichlet): the graph, the topography s, zd and a dense surface operator
 * from Gz, Gr (n x n, rows/columns in the same order; Gz NULL = rigid, Gr
 * NULL = no tangential part; Gv = Gr averaged onto the edges).  Copies
 * everything. */
int film_mesh_axi(film_mesh *fm, size_t n, const double *r, const double *Gz, const double *Gr,
                  const double *s, const double *zd);
/* A film on the triangles tri[3 k .. 3 k + 2] (k < nt) of n nodes at xy (2
 * per node) in the contact plane (mesh2d.c): median-dual control volumes,
 * cotangent transmissibilities, P = 0 at the nodes flagged in dirichlet (may
 * be NULL), the gap shape s and topography zd at the nodes; rigid (no
 * operator).  *n_negative (may be NULL) counts edges with a negative weight
 * (a non-Delaunay mesh: the scheme then loses its maximum principle).  0, or
 * -1 on a degenerate triangle, a node index out of range or out of memory. */
int film_mesh_tri(film_mesh *fm, size_t n, const double *xy, size_t nt, const size_t *tri,
                  const unsigned char *dirichlet, const double *s, const double *zd, size_t *n_negative);
/* The 3 nt sides of the triangles tri, side j of triangle t (nodes tri[3 t
 * + j], tri[3 t + (j + 1) % 3]) as (a < b, k = 3 t + j), sorted by (a, b):
 * the two sides of an interior edge are neighbours (mesh2d.c).  malloc'd,
 * NULL on out of memory. */
typedef struct {
  size_t a, b, k;
} film_side;
film_side *film_tri_sides(size_t nt, const size_t *tri);
/* A film on the uniform grid of nx x ny nodes at (i dx, j dy), index
 * i ny + j (mesh2d.c): periodic in y with period ny dy, mirror planes (no
 * flux) at x = 0 and x = (nx - 1) dx, whose nodes have half cells; the
 * five-point finite volumes (the cotangent weights of the grid's right
 * triangles); no dirichlet node; s, zd at the nodes; rigid (no operator).
 * 0, or -1 on bad sizes or out of memory. */
int film_mesh_grid(film_mesh *fm, size_t nx, size_t ny, double dx, double dy, const double *s, const double *zd);
void film_mesh_free(film_mesh *fm);

#endif
