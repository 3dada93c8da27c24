#define _GNU_SOURCE /* qsort_r */
/* pillar.c -- model pillar_cell (thesis section 4.3.2, Figs 4.9-4.10): one
 * eighth of a unit cell of a rigid square micropillar array pressed into a
 * soft elastic layer (geo/pillar_cell.geo, pro/pillar_cell.pro on
 * pro/lib/Elasticity.pro through lib/Punch_contact_3d.pro).
 *
 *   1. mesh the eighth cell (cached in results/cache by the geometry);
 *   2. getdp: the pillar top pushes u_z = -delta (frictionless), the support
 *      z = -H is fixed, the mirror planes carry u . n = 0.  Model `free`
 *      (linear): one solve at delta = 1 um, scaled to the case's p_av.
 *      Model `contact`: delta from 0 to [load] delta in [load] steps, the
 *      base plane h_p above the pillar tops with the penalty pressure of
 *      Eq. 4.5, Newton per step, a step that fails is retried with half
 *      the increment;
 *   3. per converged step, in C: the punch force (the weak reaction: the
 *      stress row s_z of the elements touching the footprint against grad
 *      of the footprint's hat functions, csrc/skin.c), F_p = 8 x that,
 *      p_av = F_p / d_p^2; the protrusion depth delta + Delta z at alpha
 *      (d_p/2, 0) and beta (d_p/2, d_p/2); the overlap w = u_z - (h_p -
 *      delta) with the base plane; the extension s_cl of the contact region
 *      from beta along the diagonal (towards the pillar) and along the axis
 *      line x = d_p/2 (towards alpha); the contact area of the whole cell.
 *      F1 (contact first at beta) comes from the last step before contact,
 *      scaled linearly (exact: the problem is linear until then); F2 (the
 *      contact regions of neighbouring cells merge at alpha) is
 *      interpolated linearly between the steps around it.
 *
 * Out: results/<case>/pillar.h5 (parameters, one row per step),
 * summary.json, and the getdp outputs in results/<case>/solve/.
 */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gmshc.h>

#include "tools/getdp.h"
#include "base/h5out.h"
#include "base/summary.h"
#include "tools/mesh.h"
#include "models/pillar/pillar.h"
#include "base/util.h"
#include "tools/proc.h"
#include "tools/skin.h"

/* the physical groups of geo/pillar_cell.geo the C layer reads (by name) */
static const char *const FOOT = "Foot", *const FREE = "Free";

/* every number of a pillar-cell case, SI, read once at the model's boundary */
typedef struct {
  double d_p, r_p, h_p, H;   /* [cell] pitch, pillar radius and height, layer thickness [m] */
  int contact;               /* [load] model = contact (2) or free (1) */
  int steps;                 /* load steps (1 without contact) */
  double delta;              /* [load] delta: the indentation [m] */
  double ratio;              /* [load] delta_over_delta1 (0: delta as given) */
  double p_av;               /* [load] p_av: the mean pressure F1, F2 are scaled to [Pa] */
  double tol, C_f;           /* [contact] Newton tolerance, penalty stiffness [Pa m^-3/2] */
  int max_newton, max_cut;   /* [contact] Newton iterations and halvings per step */
  tool_param *getdp;         /* the case's getdp parameters (malloc'd) */
  size_t n_getdp;
} pillar_params;

static int pillar_params_read(const case_t *c, pillar_params *pp, char *err, size_t len) {
  memset(pp, 0, sizeof *pp);
  pp->d_p = case_num(c, "cell", "d_p"), pp->r_p = case_num(c, "cell", "r_p"), pp->h_p = case_num(c, "cell", "h_p");
  pp->H = case_num(c, "cell", "H");
  pp->contact = !strcmp(case_str(c, "load", "model"), "contact");
  pp->steps = pp->contact ? case_int(c, "load", "steps") : 1;
  pp->delta = case_num(c, "load", "delta");
  pp->ratio = case_num(c, "load", "delta_over_delta1");
  pp->p_av = case_num(c, "load", "p_av");
  pp->tol = case_num(c, "contact", "tol"), pp->C_f = case_num(c, "contact", "C_f");
  pp->max_newton = case_int(c, "contact", "max_newton"), pp->max_cut = case_int(c, "contact", "max_cut");
  pp->getdp = case_params(c, CASE_TO_GETDP, NULL, 0, &pp->n_getdp);
  if (!pp->getdp) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  return 0;
}

/* the weak reaction of the footprint: out_z += s_z . grad w dV */
static void reaction_kernel(const double *s, int nc, const double x[3], const double gw[3], double dv,
                            int axi, void *ctx, double out[3]) {
  out[2] += (s[0] * gw[0] + s[1] * gw[1] + s[2] * gw[2]) * dv;
}

/* the area of the triangle (a, b, c) where the linear interpolant of w > 0 */
static double wet_fraction(const double w[3]) {
  int np = (w[0] > 0) + (w[1] > 0) + (w[2] > 0);
  if (np == 0) return 0;
  if (np == 3) return 1;
  /* the vertex alone on its side */
  int k = 0;
  for (int i = 0; i < 3; i++)
    if ((np == 1) == (w[i] > 0)) k = i;
  double a = w[k], b = w[(k + 1) % 3], c = w[(k + 2) % 3];
  double f = a * a / ((a - b) * (a - c));
  return np == 1 ? f : 1 - f;
}

typedef struct {
  size_t n;
  size_t *node;   /* node tags along the line, by distance s from beta */
  double *s;
} line_nodes;

static int cmp_s(const void *a, const void *b, void *ctx) {
  const double *s = ctx;
  size_t i = *(const size_t *)a, j = *(const size_t *)b;
  return s[i] < s[j] ? -1 : s[i] > s[j];
}

/* surface nodes (seen) on the line beta + s t, 0 <= s <= smax, sorted by s */
static int line_collect(const skin_mesh *m, const unsigned char *seen, const double beta[3], const double t[3],
                        double smax, double tol, line_nodes *L) {
  L->n = 0;
  L->node = malloc((m->maxtag + 1) * sizeof *L->node);
  double *s = malloc((m->maxtag + 1) * sizeof *s);
  size_t *idx = malloc((m->maxtag + 1) * sizeof *idx);
  L->s = malloc((m->maxtag + 1) * sizeof *L->s);
  if (!L->node || !s || !idx || !L->s) {
    free(s), free(idx);
    return -1;
  }
  size_t n = 0;
  for (size_t g = 0; g <= m->maxtag; g++) {
    if (!seen[g]) continue;
    const double *x = &m->X[3 * g];
    double d[3] = {x[0] - beta[0], x[1] - beta[1], x[2] - beta[2]};
    double sp = d[0] * t[0] + d[1] * t[1] + d[2] * t[2];
    double off2 = 0;
    for (int k = 0; k < 3; k++) off2 += (d[k] - sp * t[k]) * (d[k] - sp * t[k]);
    if (sp < -tol || sp > smax + tol || off2 > tol * tol) continue;
    idx[n] = g;
    s[g] = sp;
    n++;
  }
  qsort_r(idx, n, sizeof *idx, cmp_s, s);
  for (size_t i = 0; i < n; i++) L->node[i] = idx[i], L->s[i] = s[idx[i]];
  L->n = n;
  free(s), free(idx);
  return 0;
}

/* the extent from beta of the region w > 0 along the line (w per node tag) */
static double line_extent(const line_nodes *L, const double *w, double smax) {
  if (L->n == 0 || w[L->node[0]] <= 0) return 0;
  for (size_t i = 1; i < L->n; i++) {
    double a = w[L->node[i - 1]], b = w[L->node[i]];
    if (b <= 0) return L->s[i - 1] + (L->s[i] - L->s[i - 1]) * a / (a - b);
  }
  return smax;
}

static size_t nearest_node(const skin_mesh *m, const unsigned char *seen, const double p[3]) {
  size_t best = 0;
  double bd = INFINITY;
  for (size_t g = 0; g <= m->maxtag; g++) {
    if (!seen[g]) continue;
    const double *x = &m->X[3 * g];
    double d = (x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]) + (x[2] - p[2]) * (x[2] - p[2]);
    if (d < bd) bd = d, best = g;
  }
  return best;
}

/* the triangles of physical surface tag: 3 node tags each (malloc'ed) */
static int group_triangles(const char *msh, const char *name, size_t **tri, size_t *ntri, char *err, size_t len) {
  int *ent = NULL, ierr = 0, tag;
  size_t nent = 0;
  *tri = NULL, *ntri = 0;
  if (mesh_physical(msh, 2, name, &tag, err, len)) return -1;
  gmshModelGetEntitiesForPhysicalGroup(2, tag, &ent, &nent, &ierr);
  if (ierr) return -1;
  size_t cap = 0;
  for (size_t e = 0; e < nent; e++) {
    int *types = NULL;
    size_t nt = 0, **etags = NULL, *netags = NULL, nnetags = 0, **ntags = NULL, *nntags = NULL, nnntags = 0;
    gmshModelMeshGetElements(&types, &nt, &etags, &netags, &nnetags, &ntags, &nntags, &nnntags, 2, ent[e], &ierr);
    for (size_t k = 0; k < nt && !ierr; k++) {
      if (types[k] != 2) continue; /* first-order triangles */
      size_t add = nntags[k] / 3;
      if (*ntri + add > cap) {
        cap = 2 * (*ntri + add);
        size_t *t = realloc(*tri, 3 * cap * sizeof *t);
        if (!t) ierr = 1;
        else *tri = t;
      }
      if (!ierr) memcpy(&(*tri)[3 * *ntri], ntags[k], 3 * add * sizeof(size_t)), *ntri += add;
    }
    for (size_t k = 0; k < nnetags; k++) gmshFree(etags[k]);
    for (size_t k = 0; k < nnntags; k++) gmshFree(ntags[k]);
    gmshFree(types), gmshFree(etags), gmshFree(netags), gmshFree(ntags), gmshFree(nntags);
  }
  gmshFree(ent);
  return ierr ? -1 : 0;
}

/* getdp on the cell: punch indentation Delta in `steps` steps, with or
 * without contact, into dir */
static int pillar_getdp(const pillar_params *pp, const char *msh, const char *dir, double Delta, int contact,
                        int steps, double load_start, double growth, char *err, size_t len) {
  char pro[4096];
  util_path(pro, sizeof pro, "%s/pro/pillar_cell.pro", util_root());
  tool_param gp[] = {{"Delta", Delta},
                        {"Flag_Contact", contact},
                        {"Gap", pp->h_p},
                        {"N_Steps", steps},
                        {"Tol_NL", pp->tol},
                        {"Max_NL", pp->max_newton},
                        {"Max_Cut", pp->max_cut},
                        {"L_Ref", pp->r_p},
                        {"Load_Start", load_start},
                        {"Load_Growth", growth}};
  fprintf(stderr, "wetad: pillar cell, %s model, delta %.4g um, %d load step%s (getdp)\n",
          contact ? "contact" : "free", Delta * 1e6, steps, steps > 1 ? "s" : "");
  /* getdp preallocates 100 nonzeros per row by default: P2 elasticity has
   * ~250, and the insertions then dominate (9 s instead of 0.6 s at 15k DOFs) */
  char *prealloc[] = {"-petsc_prealloc", "400"};
  size_t np;
  tool_param *tp = tool_params_join(gp, sizeof gp / sizeof gp[0], pp->getdp, pp->n_getdp, &np);
  if (!tp) snprintf(err, len, "out of memory");
  int rc = tp ? getdp_solve(pro, msh, "Elasticity_3d", dir, tp, np, prealloc, 2, err, len) : -1;
  free(tp);
  return rc;
}

/* u_z + delta at beta of the first block of a u_out table (free model, delta = 1 um) */
static int beta_protrusion(const char *msh, const char *utab, double d_p, double *prot, char *err, size_t len) {
  skin_mesh m;
  int rc = -1;
  if (skin_mesh_open(&m, msh, &FOOT, 1, 0, err, len)) return -1;
  double *u = calloc(3 * (m.maxtag + 1), sizeof *u);
  unsigned char *seen = calloc(m.maxtag + 1, 1);
  FILE *f = fopen(utab, "r");
  if (u && seen && f && mesh_read_node_table(f, m.maxtag, u, seen) == 0) {
    const double beta[3] = {d_p / 2, d_p / 2, 0};
    *prot = u[3 * nearest_node(&m, seen, beta) + 2] + 1e-6;
    rc = 0;
  } else {
    snprintf(err, len, "cannot read %s", utab);
  }
  if (f) fclose(f);
  free(u), free(seen);
  skin_mesh_free(&m);
  return rc;
}

typedef struct {
  double load, delta, F_p, p_av, prot_alpha, prot_beta, w_alpha, w_beta, w_max, s_diag, s_axis, area;
  double its, inc;
} step_row;
#define STEP_COLS 14

/* the load protocol (contact with [load] delta_over_delta1: a free solve
 * first gives delta1, the indentation of first contact at beta) */
static int load_plan(const pillar_params *pp, const char *msh, const run_paths *p, double *Delta_, double *delta1_,
                     double *load_start_, double *growth_, char *err, size_t len) {
  const int contact = pp->contact, steps = pp->steps;
  const double d_p = pp->d_p, h_p = pp->h_p;
  double Delta = contact ? pp->delta : 1e-6, delta1 = NAN, load_start = 0, growth = 1;
  if (contact && pp->ratio > 0) {
    char fdir[4400], up[4500];
    util_path(fdir, sizeof fdir, "%s/solve_free", p->dir);
    if (pillar_getdp(pp, msh, fdir, 1e-6, 0, 1, 0, 1, err, len)) return -1;
    util_path(up, sizeof up, "%s/u_out.txt", fdir);
    double prot;
    if (beta_protrusion(msh, up, d_p, &prot, err, len)) return -1;
    delta1 = h_p * 1e-6 / prot;
    double ratio = pp->ratio;
    Delta = ratio * delta1;
    if (ratio > 1) {
      /* one linear step to 0.99 delta1, then `steps` steps growing
       * geometrically from 0.004 delta1: F1 and F2 (contact at alpha) lie
       * close above delta1 for sparse arrays */
      load_start = 0.99 / ratio;
      double e = 0.004 / ratio, lo = 1, hi = 4;
      if (e * steps < 1 - load_start) {
        for (int it = 0; it < 200; it++) {
          double g = 0.5 * (lo + hi);
          if (e * (pow(g, steps) - 1) / (g - 1) < 1 - load_start) lo = g; else hi = g;
        }
        growth = 0.5 * (lo + hi);
      }
    }
  }
  *Delta_ = Delta, *delta1_ = delta1, *load_start_ = load_start, *growth_ = growth;
  return 0;
}

/* getdp's status and the converged load steps */
static int read_steps(const char *dir, int steps, double Delta, step_row **rows_, size_t *nrows_, int *converged_,
                      double *load_reached_, char *err, size_t len) {
  char path[4400];
  int converged = 0;
  double load_reached = 0;
  size_t nrows = 0;
  step_row *rows = NULL;
  util_path(path, sizeof path, "%s/status.txt", dir);
  FILE *f = fopen(path, "r");
  int ok = f && fscanf(f, "converged %d load %lf", &converged, &load_reached) == 2;
  if (f) fclose(f);
  if (!ok) {
    snprintf(err, len, "%s: no status from getdp (see %s/getdp.log)", path, dir);
    { free(rows); return -1; }
  }
  util_path(path, sizeof path, "%s/steps.txt", dir);
  f = fopen(path, "r");
  rows = calloc((size_t)(steps + 1) * 64 + 1, sizeof *rows);
  if (!f || !rows) {
    if (f) fclose(f);
    snprintf(err, len, "cannot read %s", path);
    { free(rows); return -1; }
  }
  {
    double st, ld, it, inc;
    while (nrows < (size_t)(steps + 1) * 64 && fscanf(f, "%lf %lf %lf %lf", &st, &ld, &it, &inc) == 4) {
      rows[nrows].load = ld, rows[nrows].its = it, rows[nrows].inc = inc;
      rows[nrows].delta = Delta * ld;
      nrows++;
    }
    fclose(f);
  }
  if (nrows == 0) {
    snprintf(err, len, "getdp converged no load step (see %s/getdp.log)", dir);
    { free(rows); return -1; }
  }

  *rows_ = rows, *nrows_ = nrows, *converged_ = converged, *load_reached_ = load_reached;
  return 0;
}

/* per step: the punch force (skin reaction), the surface and its overlap
 * with the base plane (protrusions, contact-line extents, contact area) */
static int post_steps(const char *msh, const char *dir, double d_p, double r_p, double h_p, int contact,
                      step_row *rows, size_t nrows, size_t *nskin_, char *err, size_t len) {
  char path[4400];
  int rc = -1;
  skin_mesh m = {0};
  FILE *fs = NULL, *fu = NULL;
  size_t *tri = NULL, ntri = 0;
  double *u = NULL, *w = NULL;
  unsigned char *seen = NULL;
  line_nodes Ld = {0}, La = {0};
  if (skin_mesh_open(&m, msh, &FOOT, 1, 0, err, len)) goto done;
  if (group_triangles(msh, FREE, &tri, &ntri, err, len)) goto done;
  if (ntri == 0) {
    snprintf(err, len, "%s: no triangles on the free surface (physical group \"%s\")", msh, FREE);
    goto done;
  }
  u = calloc(3 * (m.maxtag + 1), sizeof *u);
  w = calloc(m.maxtag + 1, sizeof *w);
  seen = calloc(m.maxtag + 1, 1);
  util_path(path, sizeof path, "%s/S_skin.txt", dir);
  fs = fopen(path, "r");
  char upath[4400];
  util_path(upath, sizeof upath, "%s/u_out.txt", dir);
  fu = fopen(upath, "r");
  if (!u || !w || !seen || !fs || !fu) {
    snprintf(err, len, "cannot read the step outputs in %s", dir);
    goto done;
  }
  const double alpha[3] = {d_p / 2, 0, 0}, beta[3] = {d_p / 2, d_p / 2, 0};
  const double tdiag[3] = {-M_SQRT1_2, -M_SQRT1_2, 0}, taxis[3] = {0, -1, 0};
  const double sdiag_max = M_SQRT2 * d_p / 2 - r_p, saxis_max = d_p / 2;
  size_t ia = 0, ib = 0, nskin = 0;
  *nskin_ = 0;
  for (size_t k = 0; k < nrows; k++) {
    step_row *r = &rows[k];
    double R[3];
    if (skin_integrate(&m, fs, path, 3, reaction_kernel, NULL, NULL, R, &nskin, err, len)) goto done;
    r->F_p = -8 * R[2]; /* the punch pushes down on the elastomer */
    r->p_av = r->F_p / (d_p * d_p);
    if (mesh_read_node_table(fu, m.maxtag, u, seen)) {
      snprintf(err, len, "%s: block %zu malformed", upath, k + 1);
      goto done;
    }
    if (k == 0) {
      ia = nearest_node(&m, seen, alpha), ib = nearest_node(&m, seen, beta);
      double tol = 1e-3 * r_p;
      if (line_collect(&m, seen, beta, tdiag, sdiag_max, tol, &Ld) ||
          line_collect(&m, seen, beta, taxis, saxis_max, tol, &La)) {
        snprintf(err, len, "out of memory");
        goto done;
      }
    }
    double plane = h_p - r->delta; /* the base plane, above the undeformed surface */
    r->w_max = -INFINITY;
    for (size_t g = 0; g <= m.maxtag; g++)
      if (seen[g]) {
        w[g] = u[3 * g + 2] - plane;
        if (w[g] > r->w_max) r->w_max = w[g];
      }
    r->prot_alpha = u[3 * ia + 2] + r->delta, r->prot_beta = u[3 * ib + 2] + r->delta;
    r->w_alpha = w[ia], r->w_beta = w[ib];
    r->s_diag = line_extent(&Ld, w, sdiag_max), r->s_axis = line_extent(&La, w, saxis_max);
    double A = 0;
    for (size_t t = 0; t < ntri; t++) {
      const size_t *v = &tri[3 * t];
      const double *x0 = &m.X[3 * v[0]], *x1 = &m.X[3 * v[1]], *x2 = &m.X[3 * v[2]];
      double area = 0.5 * fabs((x1[0] - x0[0]) * (x2[1] - x0[1]) - (x2[0] - x0[0]) * (x1[1] - x0[1]));
      double wv[3] = {w[v[0]], w[v[1]], w[v[2]]};
      A += area * wet_fraction(wv);
    }
    r->area = 8 * A;
    if (contact)
      printf("\rstep %zu/%zu  delta %.4g um  F_p %.4g uN  Newton %g  contact: s_diag %.3g um, s_axis %.3g um",
             k + 1, nrows, r->delta * 1e6, r->F_p * 1e6, r->its, r->s_diag * 1e6, r->s_axis * 1e6);
  }
  if (contact) printf("\n");

  *nskin_ = nskin;
  rc = 0;
done:
  if (fs) fclose(fs);
  if (fu) fclose(fu);
  skin_mesh_free(&m);
  free(u), free(w), free(seen), free(tri);
  free(Ld.node), free(Ld.s), free(La.node), free(La.s);
  return rc;
}

/* F1 (first contact at beta) and F2 (at alpha); the free model, linear,
 * scaled to p_av */
static void pillar_forces(step_row *rows, size_t nrows, int contact, double h_p, double p_target, double *scale_,
                          double *F1_, double *F2_) {
  /* the free model is linear: scale to p_av */
  double scale = 1;
  if (!contact) {
    scale = p_target / rows[0].p_av;
    step_row *r = &rows[0];
    r->delta *= scale, r->F_p *= scale, r->p_av *= scale, r->prot_alpha *= scale, r->prot_beta *= scale;
    r->load = scale;
  }
  /* F1: last step without contact at beta, scaled to prot_beta = h_p (linear until then) */
  double F1 = NAN, F2 = NAN;
  for (size_t k = 0; k < nrows; k++)
    if (rows[k].w_beta <= 0 && rows[k].w_max <= 0 && rows[k].prot_beta > 0)
      F1 = rows[k].F_p * h_p / rows[k].prot_beta;
  if (!contact) F1 = rows[0].F_p * h_p / rows[0].prot_beta;
  for (size_t k = 1; k < nrows; k++)
    if (rows[k - 1].w_alpha <= 0 && rows[k].w_alpha > 0) {
      double a = rows[k - 1].w_alpha, b = rows[k].w_alpha;
      F2 = rows[k - 1].F_p + (rows[k].F_p - rows[k - 1].F_p) * (-a) / (b - a);
      break;
    }

  *scale_ = scale, *F1_ = F1, *F2_ = F2;
}

typedef struct {
  const pillar_params *pp;
  const char *msh, *dir;
  double t_mesh, t_solve, delta1, load_start, growth, scale, F1, F2, load_reached;
  int hit, converged;
  size_t nskin;
} pillar_out;

/* pillar.h5, summary.json and the line on stdout */
static int write_outputs(const case_t *c, const run_paths *p, const pillar_out *o, const step_row *rows,
                         size_t nrows, char *err, size_t len) {
  char path[4400];
  int rc = -1, contact = o->pp->contact;
  const char *msh = o->msh, *dir = o->dir;
  double d_p = o->pp->d_p, r_p = o->pp->r_p, h_p = o->pp->h_p, F1 = o->F1, F2 = o->F2, scale = o->scale;
  double t_solve = o->t_solve, t_mesh = o->t_mesh, delta1 = o->delta1, load_start = o->load_start;
  double growth = o->growth, load_reached = o->load_reached;
  int converged = o->converged, hit = o->hit;
  size_t nskin = o->nskin;
  json_t *js = NULL;
  FILE *f;
  /* out */
  util_path(path, sizeof path, "%s/pillar.h5", p->dir);
  h5out h;
  if (h5out_open(&h, path)) {
    snprintf(err, len, "cannot create %s", path);
    goto done;
  }
  size_t dims[2] = {nrows, STEP_COLS};
  int wr = h5out_provenance(h.file, c);
  wr |= h5out_dataset(h.file, "steps", 2, dims, (const double *)rows);
  wr |= h5out_attr_string(h.file, "steps_columns",
                          "load, delta [m], F_p [N], p_av [Pa], protrusion delta + Delta z at alpha, at beta [m], "
                          "overlap w at alpha, at beta, max [m], s_cl diagonal, axis [m], contact area of the "
                          "cell [m^2], Newton iterations, last |dx|/|x|");
  wr |= h5out_attr_double(h.file, "F1_N", F1);
  wr |= h5out_attr_double(h.file, "F2_N", F2);
  wr |= h5out_attr_string(h.file, "mesh", msh);
  if (wr || h5out_commit(&h)) {
    h5out_abort(&h);
    snprintf(err, len, "cannot write %s", path);
    goto done;
  }
  const step_row *last = &rows[nrows - 1];
  js = json_pack("{s:s, s:s, s:f, s:f, s:f, s:f, s:b, s:f, s:i, s:f, s:f, s:f, s:f, s:f, s:f}", "case",
                 c->name, "model", contact ? "contact" : "free", "d_p_m", d_p, "r_p_m", r_p, "h_p_m", h_p, "H_m",
                 o->pp->H, "converged", converged, "load_reached", load_reached, "steps",
                 (int)nrows, "delta_m", last->delta, "F_p_N", last->F_p, "p_av_Pa", last->p_av,
                 "protrusion_alpha_m", last->prot_alpha, "protrusion_beta_m", last->prot_beta, "wall_solve_s",
                 t_solve);
  if (!js) goto done;
  json_object_set_new(js, "wall_mesh_s", json_real(t_mesh));
  json_object_set_new(js, "mesh_cache_hit", json_boolean(hit));
  json_object_set_new(js, "mesh_file", json_string(msh));
  json_object_set_new(js, "skin_elements", json_integer((json_int_t)nskin));
  json_object_set_new(js, "F1_N", json_real(F1));
  json_object_set_new(js, "C_f_Pa_per_m1p5", json_real(o->pp->C_f));
  json_object_set_new(js, "solve_dir", json_string(dir));
  if (!isnan(delta1)) json_object_set_new(js, "delta1_m", json_real(delta1));
  json_object_set_new(js, "load_start", json_real(load_start));
  json_object_set_new(js, "load_growth", json_real(growth));
  if (contact) {
    json_object_set_new(js, "F2_N", isnan(F2) ? json_null() : json_real(F2));
    json_object_set_new(js, "max_overlap_m", json_real(last->w_max));
    json_object_set_new(js, "max_overlap_over_h_p", json_real(last->w_max / h_p));
    json_object_set_new(js, "s_cl_diag_m", json_real(last->s_diag));
    json_object_set_new(js, "s_cl_axis_m", json_real(last->s_axis));
    json_object_set_new(js, "contact_area_m2", json_real(last->area));
    json_t *tab = json_object();
    const char *names[] = {"load", "delta_m", "F_p_N", "p_av_Pa", "protrusion_alpha_m", "protrusion_beta_m",
                           "w_alpha_m", "w_beta_m", "w_max_m", "s_cl_diag_m", "s_cl_axis_m",
                           "contact_area_m2", "newton_iterations", "newton_last_increment"};
    for (int col = 0; col < STEP_COLS; col++) {
      json_t *arr = json_array();
      for (size_t k = 0; k < nrows; k++) json_array_append_new(arr, json_real(((const double *)&rows[k])[col]));
      json_object_set_new(tab, names[col], arr);
    }
    json_object_set_new(js, "steps_table", tab);
    /* every Newton iteration: load, iteration, |dx|/|x| */
    util_path(path, sizeof path, "%s/newton.txt", dir);
    f = fopen(path, "r");
    json_t *hist = json_array();
    double ld, it, inc;
    while (f && fscanf(f, "%lf %lf %lf", &ld, &it, &inc) == 3) json_array_append_new(hist, json_pack("[f,f,f]", ld, it, inc));
    if (f) fclose(f);
    json_object_set_new(js, "newton_history", hist);
  } else {
    json_object_set_new(js, "scaled_from_delta_1um", json_real(scale));
    json_object_set_new(js, "delta_over_F_m_per_N", json_real(last->delta / last->F_p));
  }
  wr = summary_write(js, p->dir); /* frees js */
  js = NULL;
  if (wr) {
    snprintf(err, len, "cannot write %s/summary.json", p->dir);
    goto done;
  }
  printf("pillar cell (%s, d_p = %.4g um): delta %.4g um, F_p = %.5g uN (p_av %.4g kPa), delta + Delta z: "
         "alpha %.4g um, beta %.4g um",
         contact ? "contact" : "free", d_p * 1e6, last->delta * 1e6, last->F_p * 1e6, last->p_av / 1e3,
         last->prot_alpha * 1e6, last->prot_beta * 1e6);
  if (contact) printf("; F1 %.4g uN, F2 %.4g uN, s_cl %.3g / %.3g um", F1 * 1e6, F2 * 1e6, last->s_diag * 1e6, last->s_axis * 1e6);
  printf("\nresults: %s/pillar.h5, %s/summary.json\n", p->dir, p->dir);
  if (!converged) {
    snprintf(err, len, "%s: load step %zu did not converge after %d halvings (load %.4g of 1 reached; the "
             "converged steps are kept in %s)", c->path, nrows + 1, o->pp->max_cut,
             load_reached, p->dir);
    goto done;
  }
  rc = 0;
done:
  json_decref(js);
  return rc;
}

static int pillar_run(const case_t *c, const run_paths *p, const pillar_params *pp, char *err, size_t len);

int model_pillar_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len) {
  if (model_no_resume(c, resume, err, len)) return -1;
  pillar_params pp;
  if (pillar_params_read(c, &pp, err, len)) return -1;
  int rc = pillar_run(c, p, &pp, err, len);
  free(pp.getdp);
  return rc;
}

static int pillar_run(const case_t *c, const run_paths *p, const pillar_params *pp, char *err, size_t len) {
  double t0 = util_now();
  char msh[4300], dir[4300];
  pillar_out o = {.pp = pp, .msh = msh, .dir = dir};
  step_row *rows = NULL;
  size_t nrows = 0;
  if (model_mesh_cached(c, "pillar_cell", 3, p->cache, "the pillar cell", msh, sizeof msh, &o.hit, err, len)) return -1;
  o.t_mesh = util_now() - t0;
  const int steps = pp->steps;
  t0 = util_now();
  util_path(dir, sizeof dir, "%s/solve", p->dir);
  double Delta;
  int rc = -1;
  if (load_plan(pp, msh, p, &Delta, &o.delta1, &o.load_start, &o.growth, err, len) ||
      pillar_getdp(pp, msh, dir, Delta, pp->contact, steps, o.load_start, o.growth, err, len))
    goto done;
  o.t_solve = util_now() - t0;
  if (read_steps(dir, steps, Delta, &rows, &nrows, &o.converged, &o.load_reached, err, len) ||
      post_steps(msh, dir, pp->d_p, pp->r_p, pp->h_p, pp->contact, rows, nrows, &o.nskin, err, len))
    goto done;
  pillar_forces(rows, nrows, pp->contact, pp->h_p, pp->p_av, &o.scale, &o.F1, &o.F2);
  rc = write_outputs(c, p, &o, rows, nrows, err, len);
done:
  free(rows);
  return rc;
}
