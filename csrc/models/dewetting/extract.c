/* extract.c -- what a dewetting run measured: the events t_d, r_cs, t_cs
 * (one detection, for the steps as they come and for a resumed run), the
 * contact line of the dry spot, the numbers of thesis 2.5.1 and Figs
 * 2.9-2.11 (film-thinning and r_cl exponents, peak pressure, v_cl(r0),
 * <h>_crit, Eqs 2.1-2.3), and summary.json. */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analytic/analytic.h"
#include "base/h5out.h"
#include "base/num.h"
#include "base/summary.h"
#include "models/dewetting/dewet_int.h"

/* The contact line of the dry spot nucleated at the defect: of the dry
 * regions (runs of nodes with h < 1.5 h*) that start inside the defect
 * (r <= r_def), the outer edge of the outermost one.  A dry spot that
 * leaves a droplet on the axis becomes a ring: its outer edge is still the
 * line (thesis ch. 3).  Dry regions nucleated elsewhere (the rim of the
 * contact spot) are not this line.  NAN while nothing is dry inside r_def.
 * Over a rough substrate (join > 0) a dry run that starts within `join` of
 * the line is the line advancing by a secondary dry spot (thesis 3.6.1): it
 * joins, and the wet gaps between joined runs are liquid left behind
 * (*islands counts them; may be NULL). */
double dewet_contact_line(const double *h, const double *r, size_t n, double hs, double r_def, double join,
                          int *islands) {
  double hc = HCL * hs, edge = NAN;
  int isl = 0;
  for (size_t i = 0; i < n; i++) {
    if (!(h[i] < hc) || (i > 0 && h[i - 1] < hc)) continue; /* not the start of a dry run */
    double start = i == 0 ? 0 : r[i - 1] + (hc - h[i - 1]) / (h[i] - h[i - 1]) * (r[i] - r[i - 1]);
    int chained = !isnan(edge) && start - edge <= join && r[i] > r_def;
    if (r[i] > r_def && !chained) break;
    if (chained) isl++;
    size_t j = i;
    while (j < n && h[j] < hc) j++;
    edge = j == n ? r[n - 1] : r[j - 1] + (hc - h[j - 1]) / (h[j] - h[j - 1]) * (r[j] - r[j - 1]);
    i = j;
  }
  if (islands) *islands = isl;
  return edge;
}

double dewet_rim_radius(const double *h, const double *r, size_t n, double rmin) {
  size_t k = 0;
  double best = INFINITY;
  for (size_t i = 1; i + 1 < n; i++)
    if (r[i] > rmin && h[i] < best) best = h[i], k = i;
  if (k == 0) return NAN;
  double x0 = r[k - 1], x1 = r[k], x2 = r[k + 1], y0 = h[k - 1], y1 = h[k], y2 = h[k + 1];
  double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
  double A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
  double B = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
  return A > 0 ? -B / (2 * A) : x1;
}

int dewet_events_step(dewet_events *ev, const recorder *rec, size_t i, double w_d) {
  const double *row = rec_row(rec, i);
  double t = row[S_T], rcl = row[S_RCL];
  /* dewetting onset and the contact spot radius at that moment: the rim of
   * the step before */
  if (isnan(ev->t_d) && !isnan(rcl)) {
    ev->t_d = t;
    ev->r_cs = dewet_rim_radius(rec_field(rec, F_H, i ? i - 1 : 0), rec->r_out, rec->nout, w_d);
  }
  if (!isnan(ev->r_cs) && isnan(ev->t_cs) && rcl >= ev->r_cs) {
    ev->t_cs = t;
    return 1;
  }
  return 0;
}

#define SER(i, k) S[(i) * S_NCOL + (k)]

/* at the onset (the last step before the dry spot): the peak pressure
 * outside the defect against Hertz at r_cs, and <h>_crit = 2 / r_cs^2
 * int_0^r_cs h r dr */
static void extract_onset(const dewet_params *pr, const recorder *rec, const dewet_events *ev,
                          dewet_summary *s) {
  size_t ns = rec_steps(rec), n = rec->nout;
  const double *S = rec->series.v, *r = rec->r_out;
  size_t id = 0;
  for (size_t i = 0; i < ns; i++)
    if (SER(i, S_T) < ev->t_d) id = i;
  const double *h = rec_field(rec, F_H, id), *P = rec_field(rec, F_P, id);
  /* peak pressure outside the defect (the defect carries its own spike) */
  double P0 = hertz_p0(ev->r_cs, pr->R, pr->Estar), Pm = 0;
  for (size_t i = 0; i < n; i++)
    if (r[i] >= pr->w_d) Pm = fmax(Pm, P[i]);
  s->p_ratio = Pm / P0;
  double I = 0;
  for (size_t i = 1; i < n && r[i - 1] < ev->r_cs; i++) {
    double r1 = r[i - 1], r2 = fmin(r[i], ev->r_cs);
    double h2 = num_interp(h, r, n, r2);
    I += 0.5 * (h[i - 1] * r1 + h2 * r2) * (r2 - r1);
  }
  s->h_crit = 2 * I / (ev->r_cs * ev->r_cs);
}

/* The line's first arrival at M radii R_k uniform on [lo, hi]: T_k by
 * linear interpolation between the recorded steps around it (after t_d).
 * The fits below use these points, not the steps: a solver's steps are
 * not a sampling (a fixed lattice takes about one per node passage, co-moving
 * nodes as few as the front's changes allow), and a least-squares fit over
 * steps weighted the curve by them (the 5-50 um exponent of fig2_9 at the
 * derived spacing read 0.862 on the fixed lattice and 0.797 on co-moving
 * nodes for r_cl(t) that agree to 0.5%, 0.862 and 0.860 resampled).  The
 * count of R_k reached; every T_k > t_d. */
#define LINE_M 400
static size_t line_resample(const recorder *rec, const dewet_events *ev, double lo, double hi, double *R,
                            double *T) {
  size_t ns = rec_steps(rec), k = 0;
  const double *S = rec->series.v;
  double tp = NAN, rp = NAN;
  if (!(hi > lo)) return 0;
  for (size_t i = 0; i < ns && k < LINE_M; i++) {
    double t = SER(i, S_T), rc = SER(i, S_RCL);
    if (isnan(rc) || !(t > ev->t_d)) continue;
    for (; k < LINE_M; k++) {
      double Rk = lo + (hi - lo) * (double)k / (LINE_M - 1);
      if (rc < Rk) break;
      R[k] = Rk;
      T[k] = isnan(rp) || rc == rp || rp >= Rk ? t : tp + (t - tp) * (Rk - rp) / (rc - rp);
    }
    if (isnan(rp) || rc > rp) tp = t, rp = rc;
  }
  return k;
}

/* r_cl exponent for 5 um < r_cl < 50 um, Eq. 2.1's prefactor (exponent
 * 3/4, 2 um < r_cl < r_cs/3), v_cl at r_cl = r0 (slope over r0 +- 10%),
 * each on the resampled line */
static void extract_line(const dewet_params *pr, const recorder *rec, const dewet_events *ev,
                         dewet_summary *s) {
  double R[LINE_M], T[LINE_M], x[LINE_M], y[LINE_M], a, b;
  size_t k = line_resample(rec, ev, 5e-6, 50e-6, R, T);
  for (size_t i = 0; i < k; i++) x[i] = log(T[i] - ev->t_d), y[i] = log(R[i]);
  if (k >= 3 && num_linfit(x, y, k, &a, &b, &s->rcl_exp_r2) == 0) s->rcl_exp = b;
  double sa = 0;
  k = line_resample(rec, ev, 2e-6, ev->r_cs / 3, R, T);
  for (size_t i = 0; i < k; i++) sa += log(R[i]) - 0.75 * log(T[i] - ev->t_d);
  if (k) s->eq21_A = exp(sa / k);
  k = line_resample(rec, ev, 0.9 * pr->r0, 1.1 * pr->r0, R, T);
  if (k >= 3 && num_linfit(T, R, k, &a, &b, NULL) == 0) s->v_cl = b;
}

/* Fig 2.10: r_cl/r_cs against Eq. 2.2 in the time of the run itself,
 * (t - t_d)/(t_cs - t_d) = I(x; kappa)/I(1; kappa), kappa of Eq. 2.3 with
 * h = <h>_crit: no fitted parameter; RMS over 0.1 < r_cl/r_cs < 0.9.
 * Then Eq. 2.2 fitted: t - t_d = tau I(r_cl/r_cs; kappa), kappa by a log
 * grid, tau by least squares. */
static void extract_eq22(const dewet_params *pr, const recorder *rec, const dewet_events *ev,
                         dewet_summary *s) {
  size_t ns = rec_steps(rec);
  const double *S = rec->series.v;
  double R[LINE_M], T[LINE_M];
  if (!isnan(ev->t_cs) && pr->ph.S > 0) {
    s->kappa23 = eq2_3_kappa(s->h_crit, ev->r_cs, pr->R, pr->Y, pr->ph.S);
    double I1 = eq2_2_integral(1, s->kappa23), se = 0;
    size_t m = line_resample(rec, ev, 0.1 * ev->r_cs, 0.9 * ev->r_cs, R, T);
    for (size_t i = 0; i < m; i++) {
      double e = R[i] / ev->r_cs - eq2_2_x(I1 * (T[i] - ev->t_d) / (ev->t_cs - ev->t_d), s->kappa23);
      se += e * e;
    }
    if (m) s->rms_dev22 = sqrt(se / m);
  }
  size_t nf = 0;
  for (size_t i = 0; i < ns && !nf; i++) /* the fit from the first recorded line on */
    if (!isnan(SER(i, S_RCL)) && SER(i, S_T) > ev->t_d)
      nf = line_resample(rec, ev, SER(i, S_RCL), 0.9 * ev->r_cs, R, T);
  double best = INFINITY;
  for (int kk = 0; kk <= 120; kk++) {
    double kap = pow(10, -3 + 6.0 * kk / 120);
    double num = 0, den = 0;
    for (size_t i = 0; i < nf; i++) {
      double I2 = eq2_2_integral(R[i] / ev->r_cs, kap);
      num += I2 * (T[i] - ev->t_d), den += I2 * I2;
    }
    if (den == 0) break;
    double tau = num / den, se = 0;
    for (size_t i = 0; i < nf; i++) {
      double e = (T[i] - ev->t_d) - tau * eq2_2_integral(R[i] / ev->r_cs, kap);
      se += e * e;
    }
    if (nf && se < best) {
      best = se;
      s->eq22_kappa = kap, s->eq22_tau = tau, s->eq22_rms = sqrt(se / nf);
    }
  }
}

int dewet_write_eq2_2(hid_t file, const dewet_summary *s) {
  if (isnan(s->t_cs) || isnan(s->kappa23)) return 0;
  double x[EQ22_POINTS], s23[EQ22_POINTS], tfit[EQ22_POINTS];
  double I1 = eq2_2_integral(1, s->kappa23);
  for (int i = 0; i < EQ22_POINTS; i++) {
    x[i] = (double)i / (EQ22_POINTS - 1);
    s23[i] = eq2_2_integral(x[i], s->kappa23) / I1;
    tfit[i] = isnan(s->eq22_kappa) ? NAN : s->t_d + s->eq22_tau * eq2_2_integral(x[i], s->eq22_kappa);
  }
  hid_t g = H5Gcreate2(file, "eq2_2", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  size_t d[2] = {EQ22_POINTS, 0};
  int rc = h5out_dataset(g, "x", 1, d, x);
  rc |= h5out_dataset(g, "t_scaled_eq2_3", 1, d, s23);
  rc |= h5out_dataset(g, "t_fit_s", 1, d, tfit);
  rc |= h5out_attr_string(g, "what", "Eq. 2.2, t/tau = I(x; kappa) = int_0^x xi^(1/3) / (1 + kappa xi^2 "
                                     "(1 - xi^2)^(-1/2)) dxi, x = r_cl/r_cs: t_scaled_eq2_3 = (t - t_d)/(t_cs - "
                                     "t_d) = I(x)/I(1) with kappa of Eq. 2.3 (no fitted parameter); t_fit_s = "
                                     "t_d + tau I(x) with the fitted kappa, tau");
  rc |= h5out_attr_double(g, "kappa_eq2_3", s->kappa23);
  rc |= h5out_attr_double(g, "kappa_fit", s->eq22_kappa);
  rc |= h5out_attr_double(g, "tau_fit_s", s->eq22_tau);
  rc |= h5out_attr_double(g, "r_cs_m", s->r_cs);
  H5Gclose(g);
  return rc;
}

void dewet_extract(const dewet_params *pr, const recorder *rec, const dewet_events *ev, dewet_summary *s) {
  size_t ns = rec_steps(rec), n = rec->nout;
  const double *S = rec->series.v;
  const dewet_grid_opts *g = &pr->grid;
  memset(s, 0, sizeof *s);
  s->t_d = ev->t_d, s->t_cs = ev->t_cs, s->r_cs = ev->r_cs;
  s->steps = ns ? ns - 1 : 0;
  s->h_exp = s->rcl_exp = s->p_ratio = s->v_cl = s->h_crit = NAN;
  s->eq21_A = s->eq22_kappa = s->eq22_tau = s->eq22_rms = NAN;
  s->rms_dev22 = s->kappa23 = s->v_avg = NAN;
  if (g->rlam > 0 && g->rper >= 3) { /* a rough run, or its flat reference (A = 0) over the same radii */
    double t1 = num_first_crossing(S + S_T, S + S_RCL, ns, S_NCOL, g->rs + g->rlam),
           t2 = num_first_crossing(S + S_T, S + S_RCL, ns, S_NCOL, g->rs + 3 * g->rlam);
    if (t2 > t1) s->v_avg = 2 * g->rlam / (t2 - t1);
  }
  s->F_end = ns ? SER(ns - 1, S_F) : NAN;
  s->h_axis_end = ns ? SER(ns - 1, S_H0) : NAN;
  double *x = malloc((ns + 1) * sizeof *x), *y = malloc((ns + 1) * sizeof *y);
  if (!x || !y) {
    free(x);
    free(y);
    return;
  }
  /* film thinning h(r_ref, t), r_ref = 2 w_d, for 1 s < t < t_d/2 */
  double r_ref = 2 * pr->w_d, t_hi = isnan(ev->t_d) ? SER(ns - 1, S_T) : ev->t_d / 2;
  size_t k = 0;
  for (size_t i = 0; i < ns; i++) {
    double t = SER(i, S_T);
    if (t < 1.0 || t > t_hi) continue;
    x[k] = log(t);
    y[k++] = log(num_interp(rec_field(rec, F_H, i), rec->r_out, n, r_ref));
  }
  double a, b;
  if (num_linfit(x, y, k, &a, &b, &s->h_exp_r2) == 0) s->h_exp = b;
  if (!isnan(ev->t_d)) {
    extract_onset(pr, rec, ev, s);
    extract_line(pr, rec, ev, s);
    extract_eq22(pr, rec, ev, s);
  }
  free(x);
  free(y);
}
#undef SER

int dewet_write_summary(const case_t *c, const run_paths *p, const dewet_params *pr, size_t n_out,
                        const dewet_summary *s, const dewet_run_info *ri) {
  json_t *j = summary_new(c, ri->status);
  summary_num(j, "t_d_s", s->t_d);
  summary_num(j, "t_cs_s", s->t_cs);
  summary_num(j, "r_cs_m", s->r_cs);
  summary_num(j, "h_film_exponent", s->h_exp);
  summary_num(j, "h_film_exponent_r2", s->h_exp_r2);
  summary_num(j, "rcl_exponent_5_50um", s->rcl_exp);
  summary_num(j, "p_peak_over_hertz", s->p_ratio);
  summary_num(j, "v_cl_r0_m_per_s", s->v_cl);
  summary_num(j, "r0_m", pr->r0);
  summary_num(j, "h_crit_avg_m", s->h_crit);
  summary_num(j, "eq2_1_prefactor_m_per_s34", s->eq21_A);
  summary_num(j, "eq2_2_kappa", s->eq22_kappa);
  summary_num(j, "eq2_2_tau_s", s->eq22_tau);
  summary_num(j, "eq2_2_rms_s", s->eq22_rms);
  summary_num(j, "rms_dev_eq2_2", s->rms_dev22);
  summary_num(j, "eq2_3_kappa", s->kappa23);
  json_object_set_new(j, "substrate", json_string(pr->sub ? "elastic" : "rigid"));
  if (pr->sub) summary_num(j, "H_sub_m", pr->H_sub);
  if (pr->grid.rA > 0 || pr->grid.rlam > 0) {
    summary_num(j, "A_m", pr->grid.rA);
    summary_num(j, "lambda_m", pr->grid.rlam);
    summary_num(j, "v_avg_m_per_s", s->v_avg);
    json_object_set_new(j, "entrapped", json_boolean(ri->islands > 0));
    json_object_set_new(j, "islands_end", json_integer(ri->islands));
    json_object_set_new(j, "islands_max", json_integer(ri->islands_max));
  }
  summary_num(j, "force_end_N", s->F_end);
  summary_num(j, "h_axis_end_m", s->h_axis_end);
  summary_num(j, "getdp_mismatch_rel", ri->mismatch);
  /* the contact line's resolution and the film's motion (README, "Resolution") */
  summary_num(j, "cohesive_zone_m", isfinite(pr->l_cz) ? pr->l_cz : NAN);
  summary_num(j, "dr_cl_m", pr->grid.dr_cl);
  summary_num(j, "cl_window_m", pr->grid.W);
  json_object_set_new(j, "motion", json_string(pr->comoving ? "comoving" : "fixed"));
  json_object_set_new(j, "comoving_steps", json_integer(ri->moving_steps));
  json_object_set_new(j, "regrids", json_integer(ri->regrids));
  if (isfinite(ri->balance)) summary_num(j, "volume_balance_max", ri->balance);
  json_object_set_new(j, "film_nodes", json_integer((json_int_t)n_out));
  json_object_set_new(j, "steps", json_integer((json_int_t)s->steps));
  summary_num(j, "wall_s", ri->wall);
  summary_num(j, "wall_mesh_s", ri->t_mesh);
  summary_num(j, "wall_operator_s", ri->t_op);
  summary_num(j, "wall_film_s", ri->t_film);
  summary_num(j, "wall_post_s", ri->t_post);
  summary_num(j, "wall_per_step_s", s->steps ? ri->t_film / s->steps : NAN);
  return summary_write(j, p->dir);
}
