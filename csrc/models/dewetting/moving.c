/* moving.c -- model dewetting_axi on co-moving nodes: the plumbing between
 * the motion policy (comove.h), the film's ALE form (film.h, film_ale) and
 * the solver's motion hooks (filmts.h, filmts_motion). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/h5out.h"
#include "models/dewetting/dewet_int.h"

void dewet_moving_free(dewet *d) {
  comove_free(&d->cm);
  free(d->abar), free(d->rf), free(d->Uf), free(d->xg);
  film_balance_free(&d->bal);
  d->abar = d->rf = d->Uf = d->xg = NULL;
}

int dewet_balance_step(dewet *d, int step, double t, const double *x) {
  if (d->pr->o.scheme != FILMTS_BEULER) return 0;
  return film_balance_step(&d->bal, &d->fm, &d->pr->ph, step == 0, t, x); /* each stretch from its start */
}

/* the faces' radii and tangential displacement of the accepted state x */
static void faces(dewet *d, double t, const double *x) {
  if (!d->fm.op || !d->fm.op->apply_t) return;
  film_load(&d->fm, &d->pr->ph, x, d->q);
  film_face_radii(&d->fm, d->rf);
  d->fm.op->apply_t(d->fm.op, d->q, d->Uf);
  d->t_acc = t;
}

/* the film at t: positions, operators, gap shape and topography there, the
 * reference areas and the last accepted state's tangential displacement
 * at the faces' positions (the sweep rates and the Schur factors are the
 * solver's: filmts.h) */
static int geometry(void *ctx, double t, const film_mesh **fm) {
  dewet *d = ctx;
  size_t ng = d->ng;
  char err[1024];
  comove_positions(&d->cm, t, d->g, NULL);
  int rc = dewet_build_film(d, 0, err, sizeof err) || film_ale_init(&d->fm);
  if (rc) fprintf(stderr, "wetad: co-moving film at t = %.9g s: %s\n", t, err);
  if (!rc) {
    memcpy(d->fm.ale.abar, d->abar, ng * sizeof *d->abar);
    film_ale_prev_axi(&d->fm, d->rf, d->Uf, ng - 1, d->t_acc);
    *fm = &d->fm;
  }
  return rc;
}

static int prestep(void *ctx, double t, double dt, const double *x) {
  dewet *d = ctx;
  (void)x;
  comove_prestep(&d->cm, &d->lines, t, dt);
  return 0;
}

void dewet_lines_update(dewet *d, double t) {
  if (d->pr->comoving)
    comove_lines_update(&d->lines, t, d->h, d->g, d->ng, HCL * d->pr->ph.hstar, d->pr->grid.W);
}

/* the fine window k holds one contact line (and maybe the thin film next to
 * it); the line's tracker id, or -1 */
static int lone_line(const dewet *d, size_t k, double *c) {
  double wl = d->gp.fine[2 * k], wh = d->gp.fine[2 * k + 1];
  int id = -1, count = 0;
  for (size_t j = 0; j < d->lines.n; j++)
    if (d->lines.l[j].r[0] >= wl && d->lines.l[j].r[0] <= wh) id = d->lines.l[j].id, *c = d->lines.l[j].r[0], count++;
  return count == 1 ? id : -1;
}

/* the stretch a resumed run continues (dewet_moving_read): its node paths,
 * reference areas and the solver's state x (ALE volumes) as it left them */
static int moving_resumed(dewet *d, double t, const filmts_motion **mv, char *err, size_t len) {
  size_t ng = d->ng;
  d->cm_resume = 0;
  if (!d->cm.on) return 0;
  free(d->rf), free(d->Uf), free(d->xg);
  d->rf = malloc(ng * sizeof *d->rf);
  d->Uf = calloc(ng, sizeof *d->Uf);
  d->xg = malloc(2 * ng * sizeof *d->xg);
  if (!d->rf || !d->Uf || !d->xg || film_ale_init(&d->fm)) {
    snprintf(err, len, "out of memory (co-moving film of %zu nodes)", ng);
    return -1;
  }
  memcpy(d->fm.ale.abar, d->abar, ng * sizeof *d->abar);
  if (d->resume_x) memcpy(d->x, d->resume_x, 2 * ng * sizeof *d->x); /* the solver's own unknowns */
  d->resume_x = NULL;
  film_face_radii(&d->fm, d->rf);
  faces(d, t, d->x);
  film_ale_prev_axi(&d->fm, d->rf, d->Uf, ng - 1, t);
  d->motion = (filmts_motion){.ctx = d, .prestep = prestep, .geometry = geometry};
  *mv = &d->motion;
  return 0;
}

int dewet_moving_start(dewet *d, double t, const filmts_motion **mv, char *err, size_t len) {
  const dewet_grid_opts *go = &d->pr->grid;
  size_t ng = d->ng;
  double hs = d->pr->ph.hstar, hc = HCL * hs;
  *mv = NULL;
  if (d->cm_resume) return moving_resumed(d, t, mv, err, len);
  comove_free(&d->cm);
  /* once the dry spot exists, and not over a rough pattern's islands */
  if (!d->pr->comoving || !d->gp.dry || d->islands > 0) return 0;
  for (size_t i = 0; i < ng; i++) d->h[i] = hs * d->x[i]; /* x is h / h* on the new grid */
  dewet_lines_update(d, t);
  /* every window holding one line moves with it: the window and, on its
   * wet side, the margin over which the spacing grows to dr; the other
   * windows (a watch, several lines) stay put with their margins.  A line
   * within 5 cl_window of the axis does not move: the dry ramp would be
   * rebuilt every fraction of a micron, each rebuild interpolating the film
   * (it moved t(15 um) - t_d by +-1%).  The outer ramp ends a node before
   * R_out (the outflow face stays put). */
  double margin = (go->dr - go->dr_cl) / (go->growth - 1), r_end = d->g[ng - 2];
  int id[COMOVE_MAXLINES];
  double c[COMOVE_MAXLINES], a[COMOVE_MAXLINES], b[COMOVE_MAXLINES], flo[MAXWIN], fhi[MAXWIN];
  size_t np = 0, nf = 0;
  for (size_t k = 0; k < d->gp.nfine; k++) {
    double wl = d->gp.fine[2 * k], wh = d->gp.fine[2 * k + 1], ck = NAN;
    int lid = lone_line(d, k, &ck);
    if (lid >= 0 && ck >= 5 * go->W && np < COMOVE_MAXLINES) {
      int dry_in = comove_dry_at(d->h, d->g, ng, ck - 0.5 * go->W, hc);
      id[np] = lid, c[np] = ck;
      a[np] = dry_in ? wl : fmax(0, wl - margin);
      b[np] = dry_in ? fmin(r_end, wh + margin) : wh;
      d->cm_win[np++] = (int)k;
    } else if (nf < MAXWIN) {
      flo[nf] = fmax(0, wl - margin), fhi[nf++] = fmin(r_end, wh + margin);
    }
  }
  if (!np || comove_start(&d->cm, d->g, ng, id, c, a, b, np, flo, fhi, nf, r_end, t)) {
    if (np) goto oom;
    return 0;
  }
  if (!d->cm.on) return 0;
  /* the patterns kept (comove_start fixes those without room): their windows */
  for (size_t k = 0, j = 0; k < d->cm.np; k++) {
    while (j < np && id[j] != d->cm.p[k].line) j++;
    d->cm_win[k] = j < np ? d->cm_win[j] : -1;
  }
  free(d->abar), free(d->rf), free(d->Uf), free(d->xg);
  d->abar = malloc(ng * sizeof *d->abar);
  d->rf = malloc(ng * sizeof *d->rf);
  d->Uf = calloc(ng, sizeof *d->Uf);
  d->xg = malloc(2 * ng * sizeof *d->xg);
  if (!d->abar || !d->rf || !d->Uf || !d->xg || film_ale_init(&d->fm)) goto oom;
  memcpy(d->abar, d->fm.g.a, ng * sizeof *d->abar);
  film_face_radii(&d->fm, d->rf);
  d->t_acc = t;
  faces(d, t, d->x); /* x is h / h* here: the reference areas are the current ones */
  film_ale_prev_axi(&d->fm, d->rf, d->Uf, ng - 1, t);
  d->motion = (filmts_motion){.ctx = d, .prestep = prestep, .geometry = geometry};
  *mv = &d->motion;
  return 0;
oom:
  snprintf(err, len, "out of memory (co-moving film of %zu nodes)", ng);
  return -1;
}

void dewet_moving_lattice(dewet *d) {
  if (!d->cm.on) return;
  double s = d->pr->grid.dr_cl;
  for (size_t k = 0; k < d->cm.np; k++) {
    const comove_line *l = comove_line_find(&d->lines, d->cm.p[k].line);
    if (!l) continue;
    double rcl = l->r[0];
    /* the co-moving nodes round the line: a translated piece of the lattice */
    size_t i = 0;
    for (size_t j = 1; j < d->ng; j++)
      if (fabs(d->g[j] - rcl) < fabs(d->g[i] - rcl)) i = j;
    double off = d->g[i] - s * floor(d->g[i] / s);
    for (size_t w = 0; w < d->gp.ngw; w++)
      if (d->gp.gw[w].s == s && d->gp.gw[w].lo <= rcl && rcl <= d->gp.gw[w].hi) d->gp.gw[w].off = off;
  }
}

int dewet_moving_regrid_due(dewet *d, double t) {
  if (!d->cm.on) return 0;
  double hc = HCL * d->pr->ph.hstar;
  if (comove_regrid_due(&d->cm, &d->lines, t, d->h, d->g, hc, d->pr->comove_strain)) return 1;
  /* and, as on fixed nodes, an anchor (a line, a thin film) near the edge
   * of its window or outside every window: the moving windows where their
   * patterns are now */
  dewet_gridpol gp = d->gp;
  for (size_t k = 0; k < d->cm.np; k++) {
    int w = d->cm_win[k];
    if (w < 0) continue;
    double dl = comove_delta(&d->cm, k, t);
    gp.fine[2 * w] += dl, gp.fine[2 * w + 1] += dl;
  }
  return dewet_regrid_due(&gp, d->g, d->ng, d->h);
}

void dewet_moving_accept(dewet *d, double t, const double *x) {
  if (d->cm.on) faces(d, t, x);
}

const double *dewet_state_phys(dewet *d, const double *x) {
  if (!d->cm.on || !d->fm.ale.abar) return x;
  size_t ng = d->ng;
  film_thickness(&d->fm, x, 1.0, d->xg);
  memcpy(d->xg + ng, x + ng, ng * sizeof *x);
  return d->xg;
}

/* ---- the co-moving state in run.h5 (--resume) ----------------------------- */

#define LCOLS (2 + 2 * COMOVE_HIST) /* a tracked line: id, nh, r[], t[] */

int dewet_moving_write(const dewet *d, hid_t file) {
  const comove_lines *L = &d->lines;
  double lv[COMOVE_MAXLINES * LCOLS];
  for (size_t k = 0; k < L->n; k++) {
    double *row = lv + k * LCOLS;
    row[0] = L->l[k].id, row[1] = L->l[k].nh;
    for (int q = 0; q < COMOVE_HIST; q++) row[2 + q] = L->l[k].r[q], row[2 + COMOVE_HIST + q] = L->l[k].t[q];
  }
  hid_t g = H5Gcreate2(file, "comove", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  size_t dl[2] = {L->n, LCOLS};
  int rc = h5out_attr_double(g, "next_id", L->next_id) || h5out_attr_double(g, "on", d->cm.on) ||
           (L->n && h5out_dataset(g, "lines", 2, dl, lv));
  const dewet_comove *m = &d->cm;
  if (!rc && m->on) { /* this stretch's node paths */
    size_t n = m->n, dn[2] = {n, 0}, dp[2] = {m->np, 7}, dk[2] = {m->nk, 0};
    double *sg = malloc(n * sizeof *sg), pv[COMOVE_MAXLINES * 7], ks[4 * COMOVE_MAXLINES + 132];
    for (size_t i = 0; sg && i < n; i++) sg[i] = m->seg[i];
    for (size_t k = 0; k < m->np; k++) {
      const comove_pattern *p = &m->p[k];
      double row[7] = {p->line, p->c0, p->a, p->b, p->delta_n, p->w, d->cm_win[k]};
      memcpy(pv + 7 * k, row, sizeof row);
    }
    for (size_t k = 0; k < m->nk; k++) ks[k] = m->ks[k];
    rc = !sg || h5out_attr_double(g, "t_n", m->t_n) || h5out_dataset(g, "xi", 1, dn, m->xi) ||
         h5out_dataset(g, "seg", 1, dn, sg) || h5out_dataset(g, "wt", 1, dn, m->wt) ||
         h5out_dataset(g, "patterns", 2, dp, pv) || h5out_dataset(g, "kx", 1, dk, m->kx) ||
         h5out_dataset(g, "ks", 1, dk, ks) || h5out_dataset(g, "abar", 1, dn, d->abar);
    free(sg);
  }
  H5Gclose(g);
  return rc ? -1 : 0;
}

/* (the stored grid: d->prev_ng nodes) */
int dewet_moving_read(dewet *d, hid_t file) {
  if (H5Lexists(file, "comove", H5P_DEFAULT) <= 0) return -1;
  hid_t g = H5Gopen2(file, "comove", H5P_DEFAULT);
  if (g < 0) return -1;
  double nid, on, *lv = NULL, *xi = NULL, *sg = NULL, *wt = NULL, *pv = NULL, *kx = NULL, *ks = NULL, *ab = NULL;
  int rank, rc = h5in_attr_double(g, "next_id", &nid) || h5in_attr_double(g, "on", &on);
  size_t dl[2] = {0, 0}, dn[2], dp[2], dk[2], dk2[2], da[2];
  if (!rc && H5Lexists(g, "lines", H5P_DEFAULT) > 0)
    rc = h5in_dataset(g, "lines", &rank, dl, &lv) || dl[0] > COMOVE_MAXLINES || dl[1] != LCOLS;
  comove_lines L = {.n = dl[0], .next_id = (int)nid};
  for (size_t k = 0; !rc && k < L.n; k++) {
    const double *row = lv + k * LCOLS;
    L.l[k].id = (int)row[0], L.l[k].nh = (int)row[1];
    for (int q = 0; q < COMOVE_HIST; q++) L.l[k].r[q] = row[2 + q], L.l[k].t[q] = row[2 + COMOVE_HIST + q];
  }
  dewet_comove m = {0};
  double t_n = 0;
  if (!rc && on > 0)
    rc = h5in_attr_double(g, "t_n", &t_n) || h5in_dataset(g, "xi", &rank, dn, &xi) ||
         h5in_dataset(g, "seg", &rank, dn, &sg) || h5in_dataset(g, "wt", &rank, dn, &wt) ||
         h5in_dataset(g, "patterns", &rank, dp, &pv) || h5in_dataset(g, "kx", &rank, dk, &kx) ||
         h5in_dataset(g, "ks", &rank, dk2, &ks) || h5in_dataset(g, "abar", &rank, da, &ab) || dn[0] != d->prev_ng ||
         da[0] != d->prev_ng || dp[0] > COMOVE_MAXLINES || dp[1] != 7 || dk[0] > sizeof m.kx / sizeof *m.kx ||
         dk2[0] != dk[0];
  if (!rc && on > 0) {
    m.on = 1, m.n = dn[0], m.np = dp[0], m.nk = dk[0], m.t_n = t_n;
    m.xi = xi, m.wt = wt, m.seg = malloc(m.n * sizeof *m.seg);
    xi = wt = NULL;
    rc = !m.seg;
    for (size_t i = 0; !rc && i < m.n; i++) m.seg[i] = (int)sg[i];
    for (size_t k = 0; k < m.np; k++) {
      const double *row = pv + 7 * k;
      m.p[k] = (comove_pattern){(int)row[0], row[1], row[2], row[3], row[4], row[5]};
      d->cm_win[k] = (int)row[6];
    }
    for (size_t k = 0; k < m.nk; k++) m.kx[k] = kx[k], m.ks[k] = (int)ks[k];
  }
  if (!rc) {
    d->lines = L;
    comove_free(&d->cm);
    d->cm = m;
    if (m.on) {
      free(d->abar);
      d->abar = ab;
      ab = NULL;
    }
    d->cm_resume = 1;
  } else {
    comove_free(&m);
  }
  free(lv), free(xi), free(sg), free(wt), free(pv), free(kx), free(ks), free(ab);
  H5Gclose(g);
  return rc ? -1 : 0;
}
