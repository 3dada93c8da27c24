/* dewet.c -- model dewetting_axi: axisymmetric soft-EHL dewetting of a thin
 * liquid film between the elastic hemisphere and a rigid substrate with a
 * defect on the axis (thesis 2.2.2-2.2.7, 2.5.1, Figs 2.9-2.11).
 *
 *   film:        Reynolds + disjoining pressure (Eqs 2.9, 2.10, 2.18; film/)
 *   solid:       the hemisphere's surface operator from getdp (solid/)
 *   kinematics:  gap(t) = b0 + (b1 - b0) f_hs(2t/t_c - 1) at the apex,
 *                defect z_d of Eq. 2.13 on the substrate
 *   time:        PETSc TS, BDF2 with adaptive steps, Newton on the coupled
 *                film + elasticity system (film/filmts.c), run by the film
 *                driver (film/driver.c: regrids, restarts, checkpoints)
 *
 * Optional sections:
 *   [substrate] model = elastic: a soft substrate, an elastomer layer on a
 *                rigid support (geo/substrate_axi.geo, pro/substrate_axi.pro):
 *                its own getdp operator; the film sees G_lens + G_substrate
 *                (gap and Couette terms), the support moves as the gap(t)
 *                above (thesis Eq. 2.29, Fig 2.14);
 *   [roughness]  the sinusoidal substrate profile of thesis 3.6.1 on top of
 *                the defect, with its own film spacing over the pattern;
 *                a dry spot nucleated within one wavelength ahead of the
 *                line joins it, the wet gaps left between are entrapped
 *                liquid (summary: v_avg, entrapped).
 *
 * Run: wetad run cases/fig2_9.case [--resume]     (make fig2_9)
 * Out: results/<case>/run.h5 (film/recorder.h: time series, h(r), P(r) on
 *      the FE arc nodes, every parameter), summary.json, and the getdp
 *      cross-check of the surface displacement at a few output times.
 *
 * The model's files: params.c (the case, read once), grid.c (the film grid
 * policy), extract.c (events, contact line, the numbers, summary.json),
 * this file (the run: operators, the film on each grid, the step hook,
 * run.h5, the getdp check).
 */
#define _GNU_SOURCE
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/h5out.h"
#include "base/num.h"
#include "base/util.h"
#include "film/driver.h"
#include "models/dewetting/dewet_int.h"
#include "solid/elastic.h"
#include "solid/halfspace.h"

#define FIXED_STEPS 100 /* fixed steps after a failure at dt_min (film/driver.h) */
#define MAX_RESTARTS 3

static const char *series_names[S_NCOL] = {"t", "dt", "newton", "h_axis", "h_min", "r_cl", "force", "P_max"};
static const char *field_names[F_NFIELD] = {"h", "P", "u_substrate"};


/* ---- the film on one grid ------------------------------------------------- */

/* substrate topography: the defect of Eq. 2.13 and the sinusoidal pattern
 * of thesis 3.6.1 */
static double topography(const dewet_params *pr, double r) {
  const dewet_grid_opts *g = &pr->grid;
  double z = pr->dh * film_fhs(1 - 2 * fabs(r - pr->r_d) / pr->w_d);
  if (g->rA > 0 && r >= g->rs && r <= g->rs + g->rper * g->rlam)
    z += g->rA * sin(2 * M_PI * (r - g->rs) / g->rlam);
  return z;
}

/* the operators on the grid d->g: the lens's (+ the substrate's) G_z, G_r,
 * then the film mesh with its gap shape and topography */
int dewet_build_film(dewet *d, int factors, char *err, size_t len) {
  size_t ng = d->ng;
  int elastic = d->pr->elastic;
  double *s = malloc(ng * sizeof *s), *zd = malloc(ng * sizeof *zd);
  double *Gz = elastic ? malloc(ng * ng * sizeof *Gz) : NULL;
  double *Gr = elastic ? malloc(ng * ng * sizeof *Gr) : NULL;
  double *Grs = d->fsub ? malloc(ng * ng * sizeof *Grs) : NULL;
  free(d->Gsub);
  d->Gsub = d->fsub ? malloc(ng * ng * sizeof *d->Gsub) : NULL;
  int rc = -1;
  if (!ng || !s || !zd || (elastic && (!Gz || !Gr)) || (d->fsub && (!d->Gsub || !Grs)) ||
      (elastic && !d->pr->halfspace && filmop_build(d->fop, d->g, ng, Gz, Gr)) ||
      (d->fsub && filmop_build(d->fsub, d->g, ng, d->Gsub, Grs))) {
    snprintf(err, len, "out of memory (film grid of %zu nodes)", ng);
    goto done;
  }
  if (elastic && d->pr->halfspace) { /* the 3-D engine's operator so far: README, "Toward the 3-D film engine" */
    halfspace_axi_compliance(d->g, ng, d->pr->Y, d->pr->nu, Gz, NULL);
    free(Gr);
    Gr = NULL;
  }
  if (d->fsub) /* both solids open the gap; both surfaces drag the liquid (Eq. 2.18) */
    for (size_t i = 0; i < ng * ng; i++) Gz[i] += d->Gsub[i], Gr[i] += Grs[i];
  if (!d->pr->couette) /* [film] couette = off: no tangential drag */
    free(Gr), Gr = NULL;
  double R = d->pr->R;
  for (size_t i = 0; i < ng; i++) {
    s[i] = R - sqrt(R * R - d->g[i] * d->g[i]);
    zd[i] = topography(d->pr, d->g[i]);
  }
  film_mesh_free(&d->fm);
  if (film_mesh_axi(&d->fm, ng, d->g, Gz, Gr, s, zd)) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  char ferr[1024];
  if (factors && d->fm.op && d->pr->schur && filmts_schur(&d->fm, &d->sc, ferr, sizeof ferr)) {
    snprintf(err, len, "%s: %s", d->c->path, ferr);
    goto done;
  }
  rc = 0;
done:
  free(s), free(zd), free(Gz), free(Gr), free(Grs);
  return rc;
}

/* the state on the new grid: interpolated from the previous one (the
 * relative volume change recorded), or the initial film */
static int move_state(dewet *d, char *err, size_t len) {
  size_t ng = d->ng;
  if (!d->prev_x) {
    if (film_initial(&d->fm, &d->pr->ph, 0, d->x) == 0) return 0;
    snprintf(err, len, "%s: no consistent initial film (gap b0 must leave h > 0 everywhere)", d->c->path);
    return -1;
  }
  double V0 = 0, V1;
  if (d->prev_ng == ng && !memcmp(d->prev_g, d->g, ng * sizeof *d->g)) { /* the same grid (a resume) */
    memcpy(d->x, d->prev_x, 2 * ng * sizeof *d->x);
    return 0;
  }
  for (size_t i = 0; i < ng; i++) {
    d->x[i] = num_interp(d->prev_x, d->prev_g, d->prev_ng, d->g[i]);
    d->x[ng + i] = num_interp(d->prev_x + d->prev_ng, d->prev_g, d->prev_ng, d->g[i]);
  }
  film_mesh old;
  if (film_mesh_axi(&old, d->prev_ng, d->prev_g, NULL, NULL, d->prev_x, d->prev_x) == 0) {
    V0 = film_volume(&old, &d->pr->ph, d->prev_x);
    film_mesh_free(&old);
  }
  V1 = film_volume(&d->fm, &d->pr->ph, d->x);
  if (V0 > 0) d->vol_jump = fmax(d->vol_jump, fabs(V1 / V0 - 1));
  return 0;
}

/* driver hook: the film for the next stretch */
static int hook_grid(void *ctx, double t, film_mesh **fm, const filmts_factors **sc, const filmts_motion **mv,
                     double **x, char *err, size_t len) {
  dewet *d = ctx;
  const dewet_grid_opts *go = &d->pr->grid;
  free(d->g);
  d->g = NULL;
  if (d->resume_grid) { /* resume on the stored grid itself: nothing to interpolate */
    d->resume_grid = 0;
    d->ng = d->prev_ng;
    d->g = malloc(d->prev_ng * sizeof *d->g);
    if (d->g) memcpy(d->g, d->prev_g, d->prev_ng * sizeof *d->g);
    if (d->resume_windows) { /* the windows of the grid that was stored: the same regrids as if not stopped */
      d->gp.nfine = d->resume_gp.nfine, d->gp.ngw = d->resume_gp.ngw;
      memcpy(d->gp.fine, d->resume_gp.fine, sizeof d->gp.fine);
      memcpy(d->gp.gw, d->resume_gp.gw, sizeof d->gp.gw);
    } else {
      dewet_set_windows(&d->gp, d->prev_x, d->prev_g, d->prev_ng, go->R_out);
    }
  } else {
    d->ng = dewet_make_grid(go->R_out, go->dr, go->dr_cl, go->growth, d->gp.gw, d->gp.ngw, &d->g);
  }
  free(d->x), free(d->q), free(d->h);
  d->x = malloc(2 * (d->ng ? d->ng : 1) * sizeof *d->x);
  d->q = malloc((d->ng ? d->ng : 1) * sizeof *d->q);
  d->h = malloc((d->ng ? d->ng : 1) * sizeof *d->h);
  if (!d->g || !d->x || !d->q || !d->h) {
    snprintf(err, len, "out of memory (film grid of %zu nodes)", d->ng);
    return -1;
  }
  if (dewet_build_film(d, 1, err, len) || move_state(d, err, len)) return -1;
  if (dewet_moving_start(d, t, mv, err, len)) return -1;
  *fm = &d->fm;
  *sc = d->sc.K ? &d->sc : NULL;
  *x = d->x;
  return 0;
}

/* a full-resolution snapshot (g, h, P) of the state x on the current grid,
 * for the getdp checks */
static int snapshot(dewet *d, double t, const double *x) {
  size_t ng = d->ng;
  double *h = malloc(ng * sizeof *h), *P = malloc(ng * sizeof *P);
  int rc = -1;
  if (h && P) {
    for (size_t i = 0; i < ng; i++) h[i] = d->pr->ph.hstar * x[i], P[i] = d->pr->ph.P_ref * x[ng + i];
    const double *hp[2] = {h, P};
    rc = rec_frame(&d->rec.snap, t, d->g, ng, hp);
  }
  free(h), free(P);
  return rc;
}

/* driver hook: before a regrid, from the last accepted state */
static int hook_regrid(void *ctx, double t, const double *xa, char *err, size_t len) {
  dewet *d = ctx;
  size_t ng = d->ng;
  const double *x = dewet_state_phys(d, xa); /* h / h*, p on the current positions */
  free(d->prev_g), free(d->prev_x);
  d->prev_g = malloc(ng * sizeof *d->prev_g);
  d->prev_x = malloc(2 * ng * sizeof *d->prev_x);
  if (!d->prev_g || !d->prev_x || snapshot(d, t, x)) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  memcpy(d->prev_g, d->g, ng * sizeof *d->prev_g);
  memcpy(d->prev_x, x, 2 * ng * sizeof *d->prev_x);
  d->prev_ng = ng;
  dewet_set_windows(&d->gp, x, d->g, ng, d->pr->grid.R_out);
  dewet_moving_lattice(d);
  return 0;
}

/* ---- the step hook ---------------------------------------------------- */

static void progress(dewet *d, double t, double dt, int its, double hmin, double rcl, int force) {
  double now = util_now();
  if (!force && now - d->last_print < (d->tty ? 0.2 : 5.0)) return;
  d->last_print = now;
  char rc[32];
  if (isnan(rcl))
    snprintf(rc, sizeof rc, "-");
  else
    snprintf(rc, sizeof rc, "%.2f um", rcl * 1e6);
  fprintf(stderr, "%st = %9.4f s  dt = %8.2e s  step %6d  newton %2d  h_min = %8.3f nm  r_cl = %s%s",
          d->tty ? "\r" : "", t, dt, d->steps, its, hmin * 1e9, rc, d->tty ? "\033[K" : "\n");
  fflush(stderr);
}

/* record one accepted step (the solver's state xa, as h / h*, p: x): the
 * series row, h, P (and the substrate's surface) on the output radii, a
 * profile when due; *rcl its contact line, d->h its film on the grid */
static int record_step(dewet *d, double t, double dt, int its, const double *xa, const double *x, double *rcl,
                       double *hmin) {
  size_t n = d->rec.nout, ng = d->ng;
  const double *r = d->rec.r_out;
  double *h = d->h, *P = malloc(ng * sizeof *P);
  double *ho = malloc(n * sizeof *ho), *Po = malloc(n * sizeof *Po);
  double *us = d->Gsub ? malloc(ng * sizeof *us) : NULL, *uo = d->Gsub ? malloc(n * sizeof *uo) : NULL;
  int rc = -1;
  if (!P || !ho || !Po || (d->Gsub && (!us || !uo))) goto done;
  double Pmax = -INFINITY;
  *hmin = INFINITY;
  for (size_t i = 0; i < ng; i++) {
    h[i] = d->pr->ph.hstar * x[i];
    P[i] = d->pr->ph.P_ref * x[ng + i];
    *hmin = fmin(*hmin, h[i]);
    Pmax = fmax(Pmax, P[i]);
  }
  for (size_t i = 0; i < n; i++) {
    ho[i] = num_interp(h, d->g, ng, r[i]);
    Po[i] = num_interp(P, d->g, ng, r[i]);
  }
  film_load(&d->fm, &d->pr->ph, xa, d->q);
  *rcl = dewet_contact_line(h, d->g, ng, d->pr->ph.hstar, d->pr->r_def, d->pr->join, &d->islands);
  if (d->islands > d->islands_max) d->islands_max = d->islands;
  double F = 0;
  for (size_t j = 0; j < ng; j++) F += d->q[j] * num_axi_hat_force(d->g, ng, j);
  double row[S_NCOL] = {t, dt, its, h[0], *hmin, *rcl, F, Pmax};
  if (d->Gsub) { /* the substrate's surface: u = G_sub q, into the layer */
    num_matvec(d->Gsub, ng, ng, d->q, us);
    for (size_t i = 0; i < n; i++) uo[i] = num_interp(us, d->g, ng, r[i]);
  }
  const double *fields[F_NFIELD] = {ho, Po, uo};
  rc = rec_push(&d->rec, row, fields);
  /* full-resolution profiles (over a rough pattern: once the line is a
   * wavelength from it) */
  const dewet_grid_opts *go = &d->pr->grid;
  if (d->pr->prof_dt > 0 && t >= d->prof_next && (!(go->rlam > 0) || *rcl >= go->rs - go->rlam)) {
    const double *hp[1] = {h};
    rc = rc || rec_frame(&d->rec.prof, t, d->g, ng, hp);
    while (d->prof_next <= t) d->prof_next += d->pr->prof_dt;
  }
done:
  free(P), free(ho), free(Po), free(us), free(uo);
  return rc;
}

/* the run's stop ([output] stop) is reached: r_cs, the onset, r_stop (rcl
 * the line of the last step; the events found so far) */
static int stop_reached(const dewet *d, double rcl) {
  const dewet_params *pr = d->pr;
  return (pr->stop_rcs && !isnan(d->ev.t_cs)) || (pr->stop_td && !isnan(d->ev.t_d)) ||
         (pr->r_stop > 0 && rcl >= pr->r_stop);
}

static int hook_step(void *ctx, int step, double t, double dt, int its, const double *xa, film_action *act) {
  dewet *d = ctx;
  const dewet_params *pr = d->pr;
  const double *x = dewet_state_phys(d, xa); /* h / h*, p on the current positions */
  if (rec_set_state(&d->rec, d->g, d->ng, x) || dewet_balance_step(d, step, t, xa)) return -1;
  if (step == 0 && rec_steps(&d->rec) > 0) return 0; /* resumed or regridded: already stored */
  double rcl, hmin;
  if (record_step(d, t, dt, its, xa, x, &rcl, &hmin)) return -1;
  dewet_moving_accept(d, t, xa);
  dewet_lines_update(d, t);
  if (step > 0) d->steps++, d->moving_steps += d->cm.on;
  dewet_events_step(&d->ev, &d->rec, rec_steps(&d->rec) - 1, pr->w_d);
  int stop = stop_reached(d, rcl);
  d->gp.dry = !isnan(d->ev.t_d);
  *act = stop ? FILM_STOP : FILM_GO;
  /* the fine windows follow the contact lines */
  if (!stop && (d->cm.on ? dewet_moving_regrid_due(d, t) : dewet_regrid_due(&d->gp, d->g, d->ng, d->h)))
    *act = FILM_REGRID;
  progress(d, t, dt, its, hmin, rcl, 0);
  return 0;
}

/* ---- run.h5 ---------------------------------------------------------------- */

typedef struct {
  const dewet *d;
  const char *status, *message;
  const dewet_summary *sm; /* the final numbers (NULL at checkpoints) */
} run_attrs;

static int write_attrs(hid_t file, void *ctx) {
  const run_attrs *a = ctx;
  const dewet *d = a->d;
  int rc = h5out_provenance(file, d->c);
  rc |= h5out_attr_string(file, "status", a->status);
  rc |= h5out_attr_string(file, "message", a->message ? a->message : "");
  rc |= h5out_attr_double(file, "E_star_Pa", d->pr->Estar);
  rc |= h5out_attr_double(file, "disjoining_C_Pa", d->pr->ph.C);
  rc |= h5out_attr_double(file, "regrids", d->drive ? d->drive->regrids : 0);
  rc |= h5out_attr_double(file, "integrator_restarts", d->drive ? d->drive->restarts : 0);
  rc |= h5out_attr_double(file, "regrid_volume_change_max", d->vol_jump);
  if (a->sm) rc |= dewet_write_eq2_2(file, a->sm);
  /* what --resume needs to go on as if not stopped: the grid policy's
   * windows (a regrid is due when a line nears their edges), the next
   * profile time, the most islands at once */
  rc |= h5out_attr_double(file, "islands_max", d->islands_max);
  rc |= h5out_attr_double(file, "profile_next_s", d->prof_next);
  rc |= h5out_attr_double(file, "moving_steps", d->moving_steps);
  double w[4 * MAXWIN];
  size_t dn[2] = {d->gp.nfine, 2}, dw[2] = {d->gp.ngw, 4};
  for (size_t i = 0; i < d->gp.ngw; i++)
    w[4 * i] = d->gp.gw[i].lo, w[4 * i + 1] = d->gp.gw[i].hi, w[4 * i + 2] = d->gp.gw[i].s, w[4 * i + 3] = d->gp.gw[i].off;
  if (dn[0]) rc |= h5out_dataset(file, "grid_fine_windows", 2, dn, d->gp.fine);
  if (dw[0]) rc |= h5out_dataset(file, "grid_windows", 2, dw, w);
  if (d->pr->comoving) rc |= dewet_moving_write(d, file); /* the tracked lines, the stretch's node paths */
  return rc;
}

/* the model's own state that write_attrs kept (--resume): 0, or -1 when a
 * run.h5 of an older wetad lacks it (the resume then derives the windows
 * from the stored state, and differs from an uninterrupted run) */
static int read_model_state(dewet *d, const char *path, dewet_gridpol *gp) {
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return -1;
  double im, pn, ms, rg, rs, vj;
  int rc = h5in_attr_double(f, "islands_max", &im) || h5in_attr_double(f, "profile_next_s", &pn) ||
           h5in_attr_double(f, "moving_steps", &ms) || h5in_attr_double(f, "regrids", &rg) ||
           h5in_attr_double(f, "integrator_restarts", &rs) || h5in_attr_double(f, "regrid_volume_change_max", &vj);
  double *fw = NULL, *w = NULL;
  size_t dn[2] = {0, 0}, dw[2] = {0, 0};
  int rank;
  if (!rc && H5Lexists(f, "grid_fine_windows", H5P_DEFAULT) > 0)
    rc = h5in_dataset(f, "grid_fine_windows", &rank, dn, &fw) || dn[0] > MAXWIN || dn[1] != 2;
  if (!rc && H5Lexists(f, "grid_windows", H5P_DEFAULT) > 0)
    rc = h5in_dataset(f, "grid_windows", &rank, dw, &w) || dw[0] > MAXWIN || dw[1] != 4;
  if (!rc) {
    d->islands_max = (int)im, d->prof_next = pn, d->moving_steps = (int)ms, d->vol_jump = vj;
    d->regrids0 = (int)rg, d->restarts0 = (int)rs;
    gp->nfine = dn[0], gp->ngw = dw[0];
    if (dn[0]) memcpy(gp->fine, fw, 2 * dn[0] * sizeof *fw);
    for (size_t i = 0; i < dw[0]; i++) gp->gw[i] = (gwin){w[4 * i], w[4 * i + 1], w[4 * i + 2], w[4 * i + 3]};
  }
  /* co-moving runs: the lines and the stretch (without them the resume is not exact) */
  if (!rc && d->pr->comoving) rc = dewet_moving_read(d, f);
  free(fw), free(w);
  H5Fclose(f);
  return rc ? -1 : 0;
}

static int write_run(const dewet *d, const char *status, const char *message, const dewet_summary *sm) {
  char path[4200];
  util_path(path, sizeof path, "%s/run.h5", d->p->dir);
  run_attrs a = {d, status, message, sm};
  return rec_write(&d->rec, path, write_attrs, &a);
}

static int hook_checkpoint(void *ctx) { return write_run(ctx, "running", NULL, NULL); }

/* --resume: the stored series, the events found before the stop, the last
 * full state to go on from */
static int resume_run(dewet *d, filmts_opts *o, double *last_dt, char *err, size_t len) {
  char path[4200];
  util_path(path, sizeof path, "%s/run.h5", d->p->dir);
  if (rec_read(&d->rec, path, 1e-12 * d->pr->R, err, len)) return -1;
  size_t ns = rec_steps(&d->rec);
  d->prev_ng = d->rec.ng;
  d->prev_g = malloc(d->prev_ng * sizeof *d->prev_g);
  d->prev_x = malloc(2 * d->prev_ng * sizeof *d->prev_x);
  if (!d->prev_g || !d->prev_x) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  memcpy(d->prev_g, d->rec.g, d->prev_ng * sizeof *d->prev_g);
  memcpy(d->prev_x, d->rec.x, 2 * d->prev_ng * sizeof *d->prev_x);
  o->t0 = rec_last(&d->rec, S_T);
  *last_dt = rec_last(&d->rec, S_DT);
  o->dt0 = fmax(*last_dt, o->dt_min * 10);
  d->steps = (int)ns - 1;
  d->resume_grid = d->steps > 0;
  for (size_t i = 0; i < ns; i++) dewet_events_step(&d->ev, &d->rec, i, d->pr->w_d);
  d->gp.dry = !isnan(d->ev.t_d);
  d->resume_windows = d->resume_grid && read_model_state(d, path, &d->resume_gp) == 0;
  int exact = d->resume_windows && rec_resume_opts(&d->rec, o);
  if (!exact) o->resume = NULL, o->hist = &d->rec.hist; /* without the model's state: a restart */
  if (exact && d->cm.on) d->resume_x = d->rec.hist.x; /* on moving nodes the solver's unknowns are ALE volumes */
  fprintf(stderr, "wetad: resuming at t = %.6g s (step %d; %s)\n", o->t0, d->steps,
          exact ? "the integrator's history kept: as if not stopped" : "no integrator history: BDF2 restarts");
  if (stop_reached(d, rec_last(&d->rec, S_RCL))) o->t_end = o->t0; /* the run had reached its stop */
  return 0;
}

/* ---- post-processing ------------------------------------------------------- */

/* Staggered check: at a few full-resolution snapshots getdp solves the
 * whole hemisphere with the film's load (its (r, q) table on the film grid);
 * the largest relative difference of u_z at the FE nodes between getdp and
 * the film's operator (half-space + FE correction).  Each solve also writes
 * the displacement field for ParaView (fields/). */
static double getdp_check(const dewet *d, const filmop *fop, const elastic_op *op, int count, char *err,
                          size_t len) {
  const rec_frames *sn = &d->rec.snap;
  if (count <= 0 || sn->count == 0 || !d->fm.op) return NAN;
  double worst = 0;
  for (size_t sidx = 0, k = 0; sidx < sn->count; sidx++) {
    /* evenly spaced snapshots, always the last */
    size_t want = (size_t)((double)(k + 1) / count * (double)(sn->count - 1) + 0.5);
    if (sidx != want && sidx != sn->count - 1) continue;
    k++;
    rec_frame_view fv;
    rec_frames_get(sn, sidx, &fv);
    size_t ng = fv.n;
    const double *g = fv.a[0], *h = fv.a[1], *P = fv.a[2];
    double *q = malloc(ng * sizeof *q), *Gz = malloc(ng * ng * sizeof *Gz);
    double *uz = malloc(op->n * sizeof *uz), *uf = malloc(ng * sizeof *uf);
    if (!q || !Gz || !uz || !uf || filmop_build(fop, g, ng, Gz, NULL)) {
      free(q), free(Gz), free(uz), free(uf);
      return NAN;
    }
    for (size_t i = 0; i < ng; i++) {
      double pi, d1, d2;
      film_pi(&d->pr->ph, h[i], &pi, &d1, &d2);
      q[i] = P[i] + pi;
    }
    char tag[64];
    snprintf(tag, sizeof tag, "t%09.4f", fv.t);
    double fz;
    int rc = elastic_solve_direct(&d->pr->lens, d->p, op, g, q, ng, tag, uz, NULL, &fz, err, len);
    num_matvec(Gz, ng, ng, q, uf); /* the film operator's u_z on the film grid */
    double emax = 0, umax = 0;
    for (size_t a = 0; rc == 0 && a < op->n && op->r[a] <= g[ng - 1]; a++) {
      emax = fmax(emax, fabs(num_interp(uf, g, ng, op->r[a]) - uz[a]));
      umax = fmax(umax, fabs(uz[a]));
    }
    free(q), free(Gz), free(uz), free(uf);
    if (rc) return NAN;
    if (umax > 0) worst = fmax(worst, emax / umax);
  }
  return worst;
}

/* ---- the run ----------------------------------------------------------- */

/* the solids: the lens's mesh and operator (the film's output radii are its
 * arc nodes with r <= R_out), and the substrate's when it is elastic */
typedef struct {
  elastic_op op, op_sub;
  filmop fop, fsub;
  double t_mesh, t_op;
} dewet_solids;

static int setup_solids(const case_t *c, const run_paths *p, dewet_params *pr, dewet_solids *s, size_t *n,
                        char *err, size_t len) {
  int hit = 0;
  double t0 = util_now();
  if (elastic_mesh(&pr->lens, p, err, len)) return -1;
  s->t_mesh = util_now() - t0, t0 = util_now();
  if (elastic_operator(&pr->lens, p, &s->op, &hit, err, len)) return -1;
  s->t_op = util_now() - t0;
  fprintf(stderr, "wetad: operator %zu nodes (%s, %.2f s)\n", s->op.n, hit ? "cache hit" : "built", s->t_op);
  *n = 0;
  while (*n < s->op.n && s->op.r[*n] <= pr->R_out * (1 + 1e-12)) (*n)++;
  if (*n < 10) {
    snprintf(err, len, "%s: only %zu arc nodes with r <= R_out = %g m", c->path, *n, pr->R_out);
    return -1;
  }
  pr->grid.R_out = s->op.r[*n - 1]; /* the film edge sits on an FE node */
  if (filmop_init(&s->fop, s->op.r, s->op.n, s->op.Gz, s->op.Gr, *n, pr->Y, pr->nu)) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  if (!pr->sub) return 0;
  /* the soft substrate: its own mesh and getdp operator; the film sees
   * G_lens + G_substrate (both positive into their solid) */
  t0 = util_now();
  if (elastic_mesh(&pr->substrate, p, err, len)) return -1;
  s->t_mesh += util_now() - t0, t0 = util_now();
  if (elastic_operator(&pr->substrate, p, &s->op_sub, &hit, err, len)) return -1;
  s->t_op += util_now() - t0;
  fprintf(stderr, "wetad: substrate operator %zu nodes (%s)\n", s->op_sub.n, hit ? "cache hit" : "built");
  size_t ms = 0;
  while (ms < s->op_sub.n && s->op_sub.r[ms] < pr->grid.R_out * (1 - 1e-12)) ms++;
  if (ms + 1 > s->op_sub.n || ms < 10) {
    snprintf(err, len, "%s: the substrate mesh does not reach the film edge R_out = %g m", c->path,
             pr->grid.R_out);
    return -1;
  }
  if (filmop_init(&s->fsub, s->op_sub.r, s->op_sub.n, s->op_sub.Gz, s->op_sub.Gr, ms + 1, pr->Y_sub, pr->nu_sub)) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  return 0;
}

static void free_run(dewet *d, dewet_solids *s) {
  filmop_free(&s->fop);
  filmop_free(&s->fsub);
  elastic_op_free(&s->op);
  elastic_op_free(&s->op_sub);
  rec_free(&d->rec);
  film_mesh_free(&d->fm);
  filmts_factors_free(&d->sc);
  dewet_moving_free(d);
  free(d->g), free(d->x), free(d->q), free(d->h), free(d->Gsub), free(d->prev_g), free(d->prev_x);
}

/* after the film run: run.h5, the getdp checks, the numbers, summary.json */
static int finish(dewet *d, dewet_solids *s, const film_drive_result *res, const char *ferr, char *err,
                  size_t len) {
  if (res->interrupted) { /* a checkpoint, no summary: the run is not done */
    if (write_run(d, "interrupted", "stopped by a signal", NULL)) {
      snprintf(err, len, "cannot write %s/run.h5", d->p->dir);
      return -1;
    }
    film_drive_interrupted(res, d->c->path, d->p->dir, err, len);
    return MODEL_INTERRUPTED;
  }
  const char *status = res->failed ? "failed" : "done";
  dewet_summary sm;
  dewet_extract(d->pr, &d->rec, &d->ev, &sm);
  if (write_run(d, status, res->failed ? ferr : NULL, &sm)) {
    snprintf(err, len, "cannot write %s/run.h5", d->p->dir);
    return -1;
  }
  double tp0 = util_now();
  char gerr[2048] = "";
  double mismatch = res->failed ? NAN : getdp_check(d, &s->fop, &s->op, d->pr->getdp_checks, gerr, sizeof gerr);
  if (d->fsub && !res->failed && !gerr[0]) {
    double ms = getdp_check(d, d->fsub, &s->op_sub, d->pr->getdp_checks, gerr, sizeof gerr);
    mismatch = isnan(ms) ? ms : fmax(mismatch, ms);
  }
  if (gerr[0]) fprintf(stderr, "wetad: getdp cross-check failed: %s\n", gerr);
  /* the walls over every run of a resumed case (film/recorder.h) */
  dewet_run_info ri = {status, rec_wall(&d->rec), s->t_mesh, s->t_op, rec_wall_film(&d->rec), util_now() - tp0,
                       mismatch, d->islands, d->islands_max,
                       d->pr->o.scheme == FILMTS_BEULER ? d->bal.max : NAN, d->moving_steps,
                       d->drive ? d->drive->regrids : 0};
  if (dewet_write_summary(d->c, d->p, d->pr, d->rec.nout, &sm, &ri)) {
    snprintf(err, len, "cannot write %s/summary.json", d->p->dir);
    return -1;
  }
  if (res->failed) {
    film_drive_failed(res, ferr, d->c->path, d->p->dir, err, len);
    return -1;
  }
  printf("dewetting: t_d = %.4g s, r_cs = %.4g um, t_cs = %.4g s, %zu steps, wall %.1f s "
         "(film %.1f s), getdp mismatch %.2e\n",
         sm.t_d, sm.r_cs * 1e6, sm.t_cs, sm.steps, rec_wall(&d->rec), rec_wall_film(&d->rec), mismatch);
  printf("results: %s/run.h5, %s/summary.json\n", d->p->dir, d->p->dir);
  return 0;
}

int model_dewetting_run(const case_t *c, const run_paths *p, int resume, char *err, size_t len) {
  double wall0 = util_now();
  dewet_params pr;
  if (dewet_params_read(c, &pr, err, len)) return -1;
  dewet d = {.c = c, .p = p, .pr = &pr, .ev = {NAN, NAN, NAN}};
  dewet_solids s = {0};
  size_t n = 0;
  int rc = -1;
  if (setup_solids(c, p, &pr, &s, &n, err, len)) goto done;
  d.fop = &s.fop;
  d.fsub = pr.sub ? &s.fsub : NULL;
  if (rec_init(&d.rec, S_NCOL, series_names, n, s.op.r, pr.sub ? F_NFIELD : F_NFIELD - 1, field_names)) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  d.rec.clock.start = wall0;
  d.rec.snap.k = 3; /* g, h, P */
  d.rec.prof.k = 2, d.rec.prof.names[0] = "r", d.rec.prof.names[1] = "h";
  dewet_gridpol_init(&d.gp, &pr.grid);
  filmts_opts o = pr.o;
  o.hist = &d.rec.hist; /* kept with every checkpoint */
  film_drive_opts dopt = {pr.checkpoint_s, MAX_RESTARTS, FIXED_STEPS, NAN, isatty(2), 0, 0};
  if (resume && resume_run(&d, &o, &dopt.last_dt, err, len)) goto done;
  d.tty = dopt.tty;
  d.last_print = util_now();
  rec_film_begin(&d.rec);
  char ferr[1024] = "";
  dewet_set_windows(&d.gp, NULL, NULL, 0, pr.grid.R_out); /* the defect's window */
  film_hooks h = {&d, hook_grid, hook_step, hook_regrid, hook_checkpoint};
  film_drive_result res = {.regrids = d.regrids0, .restarts = d.restarts0};
  d.drive = &res;
  if (film_drive(&pr.ph, &o, &dopt, &h, &res, ferr, sizeof ferr)) {
    snprintf(err, len, "%s", ferr);
    goto done;
  }
  /* the last state, for the getdp checks (not kept by an interrupted run:
   * its resumed run takes it at its own end) */
  if (!res.interrupted && snapshot(&d, res.t, dewet_state_phys(&d, d.x))) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  rec_film_end(&d.rec);
  if (rec_steps(&d.rec)) {
    const double *last = rec_row(&d.rec, rec_steps(&d.rec) - 1);
    progress(&d, last[S_T], last[S_DT], (int)last[S_ITS], last[S_HMIN], last[S_RCL], 1);
    if (d.tty) fputc('\n', stderr);
  }
  rc = finish(&d, &s, &res, ferr, err, len);
done:
  free_run(&d, &s);
  dewet_params_free(&pr);
  return rc;
}
