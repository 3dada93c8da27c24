/* band.c -- the fine band of a 3-D film mesh round a contact line (see
 * band.h). */
#define _DEFAULT_SOURCE /* realpath */
#include "film/band.h"
#include "film/band_int.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/num.h"
#include "film/film.h"
#include "tools/mesh.h"

void band_free(band *b) {
  free(b->s), free(b->line), free(b->nrm), free(b->xy), free(b->tri);
  memset(b, 0, sizeof *b);
}

/* one side's growth beyond its core (half-width w0): offsets (at most
 * 500) whose spacing grows by o->grow from delta up to dt, then stays at dt
 * until the growth is o->blend long (that part within bmax), within wmax;
 * their count */
static size_t growth(const band_opts *o, double w0, double wmax, double bmax, double *off) {
  size_t g = 0;
  double d = o->delta, w = w0;
  while ((d < o->dt || (w - w0 < o->blend && w + d < bmax)) && g < 500) {
    d = fmin(d * o->grow, o->dt);
    if (w + d >= wmax) break;
    w += d, off[g++] = w;
  }
  return g;
}

/* the offsets: the core (uniform delta over [-w_in, w_out]) and the growth
 * beyond it to the spacing dt, the inner side no wider than win_max */
static int layers(const band_opts *o, double win_max, double wout_max, double bout_max, band *b, char *err,
                  size_t len) {
  /* a core wider than the curvature allows is narrowed to 0.8 of it (the
   * line is then followed by more frequent remeshes) */
  double wi = fmin(o->w_in, 0.8 * win_max), wo = fmin(o->w_out, 0.8 * wout_max);
  size_t ni = (size_t)floor(wi / o->delta + 1e-9), no = (size_t)floor(wo / o->delta + 1e-9);
  if (ni < 1 || no < 1) {
    snprintf(err, len, "the line is curved too tightly for its band (radius of curvature %.3g um inward, %.3g um "
             "outward, spacing across it %.3g nm)", win_max / 0.6 * 1e6, wout_max / 0.6 * 1e6, o->delta * 1e9);
    return -1;
  }
  b->w_in = (double)ni * o->delta, b->w_out = (double)no * o->delta;
  double in[500], out[500];
  size_t gi = growth(o, b->w_in, win_max, win_max, in), go = growth(o, b->w_out, wout_max, bout_max, out);
  b->nl = gi + ni + 1 + no + go;
  b->s = malloc(b->nl * sizeof *b->s);
  if (!b->s) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  size_t k = 0;
  for (size_t i = gi; i-- > 0;) b->s[k++] = -in[i];
  for (size_t i = ni; i > 0; i--) b->s[k++] = -(double)i * o->delta;
  b->kline = k;
  b->s[k++] = 0;
  for (size_t i = 1; i <= no; i++) b->s[k++] = (double)i * o->delta;
  for (size_t i = 0; i < go; i++) b->s[k++] = out[i];
  return 0;
}

/* rho(psi) low-pass filtered: its cosine series in psi (kinds 0 and 1: a
 * curve even about both mirror planes, so meeting them at right angles;
 * the trapezoidal rule on the uniform rays makes the modes orthogonal:
 * DCT-I) or its Fourier series (kind 2) up to K modes, K from the
 * shortest wavelength lam along the line that is kept.  The band only has to follow the line, and a contour read off a
 * coarse mesh is polygonal at its triangles' size. */
static void smooth(int kind, const double *rho, size_t nray, double psi0, double psi1, double lam, double *out) {
  double mean = 0;
  for (size_t i = 0; i < nray; i++) mean += rho[i] / (double)nray;
  double span = kind == 2 ? 2 * M_PI : psi1 - psi0, Lline = span * mean;
  size_t K = (size_t)floor(Lline / lam * (kind == 2 ? 1 : 2));
  if (K > nray / 4) K = nray / 4;
  if (K > 48) K = 48;
  for (size_t i = 0; i < nray; i++) out[i] = 0;
  size_t N = kind == 2 ? nray : nray - 1;
  for (size_t k = 0; k <= K; k++)
    for (int sn = 0; sn < (kind == 2 && k > 0 ? 2 : 1); sn++) {
      double a = 0, nrm = 0;
      for (size_t i = 0; i < nray; i++) {
        double w = (kind != 2 && (i == 0 || i == nray - 1)) ? 0.5 : 1;
        double arg = (double)k * (double)i * (kind == 2 ? 2 * M_PI : M_PI) / (double)N;
        double f = sn ? sin(arg) : cos(arg);
        a += w * f * rho[i], nrm += w * f * f;
      }
      a /= nrm;
      for (size_t i = 0; i < nray; i++) {
        double arg = (double)k * (double)i * (kind == 2 ? 2 * M_PI : M_PI) / (double)N;
        out[i] += a * (sn ? sin(arg) : cos(arg));
      }
    }
}

/* the curve rho(psi) as points, resampled uniformly in arc length at about
 * dt (np points; closed: no repeated end) */
static int resample(const band *b, const double *rho, size_t nray, double psi0, double psi1, double dt,
                    double **pts, size_t *np) {
  int closed = b->kind == 2;
  size_t m = closed ? nray + 1 : nray;
  double *p = malloc(2 * m * sizeof *p), *L = malloc(m * sizeof *L);
  if (!p || !L) return free(p), free(L), -1;
  for (size_t i = 0; i < m; i++) {
    size_t r = i % nray;
    double psi = closed ? 2 * M_PI * (double)r / (double)nray : psi0 + (psi1 - psi0) * (double)i / (double)(nray - 1);
    p[2 * i] = b->cx + rho[r] * cos(psi), p[2 * i + 1] = b->cy + rho[r] * sin(psi);
    L[i] = i ? L[i - 1] + hypot(p[2 * i] - p[2 * i - 2], p[2 * i + 1] - p[2 * i - 1]) : 0;
  }
  size_t nseg = (size_t)ceil(L[m - 1] / dt);
  if (nseg < 8) nseg = 8;
  *np = closed ? nseg : nseg + 1;
  double *q = malloc(2 * *np * sizeof *q);
  if (!q) return free(p), free(L), -1;
  size_t a = 0;
  for (size_t j = 0; j < *np; j++) {
    double sj = L[m - 1] * (double)j / (double)nseg;
    while (a + 2 < m && L[a + 1] < sj) a++;
    double f = (L[a + 1] > L[a]) ? (sj - L[a]) / (L[a + 1] - L[a]) : 0;
    q[2 * j] = p[2 * a] + f * (p[2 * a + 2] - p[2 * a]);
    q[2 * j + 1] = p[2 * a + 1] + f * (p[2 * a + 3] - p[2 * a + 1]);
  }
  free(p), free(L);
  *pts = q;
  return 0;
}

/* the mirror plane's direction (phi = a) */
static void mirror_dir(double a, double *d) {
  d[0] = cos(a), d[1] = sin(a);
  for (int i = 0; i < 2; i++)
    if (fabs(d[i]) < 1e-15) d[i] = 0;
}

/* the normals away from c, the end ones turned into their mirror planes
 * (and the end points put on them) */
static void normals(band *b, double phi0) {
  size_t np = b->np;
  int closed = b->kind == 2;
  for (size_t j = 0; j < np; j++) {
    size_t jm = closed ? (j + np - 1) % np : (j ? j - 1 : 0), jp = closed ? (j + 1) % np : (j + 1 < np ? j + 1 : j);
    double tx = b->line[2 * jp] - b->line[2 * jm], ty = b->line[2 * jp + 1] - b->line[2 * jm + 1];
    double t = hypot(tx, ty);
    b->nrm[2 * j] = ty / t, b->nrm[2 * j + 1] = -tx / t;
  }
  if (closed) return;
  for (int e = 0; e < 2; e++) {
    size_t j = e ? np - 1 : 0;
    double d[2];
    mirror_dir(b->kind == 0 && e ? phi0 : 0, d);
    double *p = b->line + 2 * j, *n = b->nrm + 2 * j, a = p[0] * d[0] + p[1] * d[1];
    p[0] = a * d[0], p[1] = a * d[1];
    double sg = n[0] * d[0] + n[1] * d[1] >= 0 ? 1 : -1;
    n[0] = sg * d[0], n[1] = sg * d[1];
  }
}

/* the smallest radius of curvature of the centre line where it bends
 * towards c (*in) and away from it (*out), from the circles through
 * neighbouring points (at a mirror plane the neighbour's image) */
void band_curvature(const band *b, double phi0, double *in, double *out) {
  *in = *out = INFINITY;
  size_t np = b->np;
  for (size_t j = 0; j < np; j++) {
    double P[2], Q[2];
    const double *M = b->line + 2 * j;
    if (b->kind == 2 || (j > 0 && j + 1 < np)) {
      memcpy(P, b->line + 2 * ((j + np - 1) % np), sizeof P);
      memcpy(Q, b->line + 2 * ((j + 1) % np), sizeof Q);
    } else { /* reflect the one neighbour in the end's mirror plane */
      const double *N = b->line + 2 * (j ? j - 1 : 1);
      double d[2];
      mirror_dir(b->kind == 0 && j ? phi0 : 0, d);
      double a = N[0] * d[0] + N[1] * d[1];
      double R[2] = {2 * a * d[0] - N[0], 2 * a * d[1] - N[1]};
      memcpy(P, j ? N : R, sizeof P), memcpy(Q, j ? R : N, sizeof Q);
    }
    double A2 = num_area2(P, M, Q), a = hypot(M[0] - P[0], M[1] - P[1]), c = hypot(Q[0] - M[0], Q[1] - M[1]),
           e = hypot(Q[0] - P[0], Q[1] - P[1]);
    if (fabs(A2) < 1e-300) continue;
    double R = a * c * e / (2 * fabs(A2));
    /* counter-clockwise about c: a left turn (A2 > 0) bends towards c */
    if (A2 > 0) *in = fmin(*in, R);
    else *out = fmin(*out, R);
  }
}

/* the angle at b of the triangle (a, b, c) */
static double angle(const double *a, const double *b, const double *c) {
  double ux = a[0] - b[0], uy = a[1] - b[1], vx = c[0] - b[0], vy = c[1] - b[1];
  return atan2(fabs(ux * vy - uy * vx), ux * vx + uy * vy);
}

/* the quads split along their Delaunay diagonals, counter-clockwise */
static int triangulate(band *b, char *err, size_t len) {
  size_t np = b->np, nl = b->nl, nq = b->kind == 2 ? np : np - 1;
  b->nt = 2 * nq * (nl - 1);
  b->tri = malloc(3 * b->nt * sizeof *b->tri);
  if (!b->tri) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  size_t t = 0;
  for (size_t j = 0; j < nq; j++)
    for (size_t k = 0; k + 1 < nl; k++) {
      size_t j1 = (j + 1) % np, v[4] = {j * nl + k, j1 * nl + k, j1 * nl + k + 1, j * nl + k + 1};
      const double *P[4];
      for (int i = 0; i < 4; i++) P[i] = b->xy + 2 * v[i];
      /* the layers fold over where a quad's orientation flips (clockwise:
       * j runs counter-clockwise about c, k away from it) */
      if (!(num_area2(P[0], P[1], P[2]) < 0 && num_area2(P[0], P[2], P[3]) < 0 && num_area2(P[0], P[1], P[3]) < 0 &&
            num_area2(P[1], P[2], P[3]) < 0)) {
        snprintf(err, len, "the band's layers fold over at rung %zu, layer %zu (offset %.3g um): the line is "
                 "curved more tightly than the band is wide", j, k, b->s[k] * 1e6);
        return -1;
      }
      int ac = angle(P[0], P[1], P[2]) + angle(P[0], P[3], P[2]) <= M_PI;
      size_t *o = b->tri + 3 * t;
      if (ac) {
        o[0] = v[0], o[1] = v[2], o[2] = v[1], o[3] = v[0], o[4] = v[3], o[5] = v[2];
      } else {
        o[0] = v[0], o[1] = v[3], o[2] = v[1], o[3] = v[1], o[4] = v[3], o[5] = v[2];
      }
      t += 2;
    }
  return 0;
}

/* the band round its centre line (b->kind, line, np set): normals, the
 * core's and growth's widths within 0.6 of the line's radii of curvature
 * and of win_lim, wout_lim on each side, the nodes, the triangles; on
 * failure b is freed */
int band_finish(band *b, double phi0, double r_max, double win_lim, double wout_lim, const band_opts *o, char *err,
                size_t len) {
  b->nrm = malloc(2 * b->np * sizeof *b->nrm);
  if (!b->nrm) goto oom;
  normals(b, phi0);
  double rc_in, rc_out;
  band_curvature(b, phi0, &rc_in, &rc_out);
  /* a blend (o->blend) outward no farther than 0.95 of the way to r_max */
  double room = INFINITY;
  for (size_t j = 0; j < b->np; j++) room = fmin(room, r_max - hypot(b->line[2 * j], b->line[2 * j + 1]));
  if (layers(o, 0.6 * fmin(win_lim, rc_in), 0.6 * fmin(wout_lim, rc_out), 0.95 * room, b, err, len)) goto fail;
  size_t np = b->np, nl = b->nl;
  int kind = b->kind;
  b->xy = malloc(2 * np * nl * sizeof *b->xy);
  if (!b->xy) goto oom;
  for (size_t j = 0; j < np; j++)
    for (size_t k = 0; k < nl; k++) {
      double *x = b->xy + 2 * (j * nl + k);
      x[0] = b->line[2 * j] + b->s[k] * b->nrm[2 * j];
      x[1] = b->line[2 * j + 1] + b->s[k] * b->nrm[2 * j + 1];
      double r = hypot(x[0], x[1]), ph = atan2(x[1], x[0]);
      int on_mirror = kind < 2 && (j == 0 || j == np - 1);
      if (r > r_max || (!on_mirror && phi0 < 2 * M_PI - 1e-12 && r > 0 && (ph < -1e-12 || ph > phi0 + 1e-12))) {
        snprintf(err, len, "the band leaves the film at rung %zu, layer %zu (r = %.4g um, phi = %.4g deg)", j, k,
                 r * 1e6, ph * 180 / M_PI);
        goto fail;
      }
    }
  if (triangulate(b, err, len)) goto fail;
  return 0;
oom:
  snprintf(err, len, "out of memory");
fail:
  band_free(b);
  return -1;
}

int band_init(band *b, int kind, double cx, double cy, const band_opts *o, size_t npts, const char *what, char *err,
               size_t len) {
  memset(b, 0, sizeof *b);
  b->kind = kind, b->cx = cx, b->cy = cy;
  if (!(o->delta > 0 && o->dt >= o->delta && o->grow > 1 && o->w_in >= 0 && o->w_out >= 0) || npts < 3 ||
      kind < 0 || kind > 2) {
    snprintf(err, len, "bad band parameters (delta %g, dt %g, grow %g, %zu %s)", o->delta, o->dt, o->grow, npts, what);
    return -1;
  }
  return 0;
}

int band_build(int kind, double cx, double cy, const double *rho, size_t nray, double psi0, double psi1,
               double phi0, double r_max, const band_opts *o, band *b, char *err, size_t len) {
  if (band_init(b, kind, cx, cy, o, nray, "rays", err, len)) return -1;
  double rmin = INFINITY;
  for (size_t i = 0; i < nray; i++) rmin = fmin(rmin, rho[i]);
  if (!(rmin > 0)) {
    snprintf(err, len, "the line's radius about its centre is not positive");
    return -1;
  }
  double *rs = malloc(nray * sizeof *rs);
  if (!rs) goto oom;
  smooth(kind, rho, nray, psi0, psi1, fmax(o->lam, 8 * o->dt), rs);
  rmin = INFINITY;
  for (size_t i = 0; i < nray; i++) rmin = fmin(rmin, rs[i]);
  int bad = resample(b, rs, nray, psi0, psi1, o->dt, &b->line, &b->np);
  free(rs);
  if (bad) goto oom;
  /* the inner side no wider than 0.6 of the smallest radius about c either */
  return band_finish(b, phi0, r_max, rmin, INFINITY, o, err, len);
oom:
  snprintf(err, len, "out of memory");
  band_free(b);
  return -1;
}

int band_on_boundary(const band *b, size_t j, size_t k) {
  return k == 0 || k + 1 == b->nl || (b->kind < 2 && (j == 0 || j + 1 == b->np));
}

/* the blend weight of offset s: 1 in the core, linear to 0 at the outer layers */
static double move_weight(const band *b, double s) {
  double lo = b->s[0], hi = b->s[b->nl - 1];
  if (s < -b->w_in) return s <= lo ? 0 : (s - lo) / (-b->w_in - lo);
  if (s > b->w_out) return s >= hi ? 0 : (hi - s) / (hi - b->w_out);
  return 1;
}

int band_move(const band *b, const double *d, double *xy) {
  size_t nl = b->nl;
  for (size_t j = 0; j < b->np; j++) {
    const double *nv = b->nrm + 2 * j;
    double prev = 0;
    for (size_t k = 0; k < nl; k++) {
      double u = k == 0 || k + 1 == nl ? 0 : move_weight(b, b->s[k]) * d[j], s = b->s[k] + u;
      if (k && s - prev < 0.1 * (b->s[k] - b->s[k - 1])) return -1;
      prev = s;
      const double *q0 = b->xy + 2 * (j * nl + k); /* (the seam and u = 0 bit for bit) */
      double *q = xy + 2 * (j * nl + k);
      q[0] = q0[0] + u * nv[0], q[1] = q0[1] + u * nv[1];
    }
  }
  return 0;
}

int band_contains(const band *b, double x, double y) {
  size_t np = b->np, nl = b->nl;
  int in = 0;
#define NODE(j, k) (b->xy + 2 * ((j) * nl + (k)))
  if (b->kind == 2) {
    for (size_t j = 0; j < np; j++) {
      size_t j1 = (j + 1) % np;
      in ^= num_ray_crosses(NODE(j, 0), NODE(j1, 0), x, y);
      in ^= num_ray_crosses(NODE(j, nl - 1), NODE(j1, nl - 1), x, y);
    }
    return in;
  }
  for (size_t j = 0; j + 1 < np; j++) {
    in ^= num_ray_crosses(NODE(j, 0), NODE(j + 1, 0), x, y);
    in ^= num_ray_crosses(NODE(j, nl - 1), NODE(j + 1, nl - 1), x, y);
  }
  for (size_t k = 0; k + 1 < nl; k++) {
    in ^= num_ray_crosses(NODE(0, k), NODE(0, k + 1), x, y);
    in ^= num_ray_crosses(NODE(np - 1, k), NODE(np - 1, k + 1), x, y);
  }
#undef NODE
  return in;
}

void band_offset(const band *b, const double *xy, size_t n, double *lo, double *hi) {
  *lo = INFINITY, *hi = -INFINITY;
  for (size_t i = 0; i < n; i++) {
    size_t jb = 0;
    double db = INFINITY;
    for (size_t j = 0; j < b->np; j++) {
      double d = hypot(xy[2 * i] - b->line[2 * j], xy[2 * i + 1] - b->line[2 * j + 1]);
      if (d < db) db = d, jb = j;
    }
    double off = (xy[2 * i] - b->line[2 * jb]) * b->nrm[2 * jb] + (xy[2 * i + 1] - b->line[2 * jb + 1]) * b->nrm[2 * jb + 1];
    *lo = fmin(*lo, off), *hi = fmax(*hi, off);
  }
}

/* ---- the geometry for gmsh ---------------------------------------------- */

#define PT(j, k) (1000 + (j) * b->nl + (k))

/* a point's tag in the geo: a number, or the geo's variable for the
 * mirror chains' far ends (M0_END, M1_START: the film's edge, or the
 * split circle r_split of geo/film_sector.geo) */
#define M0_END ((size_t)-2)
#define M1_START ((size_t)-3)
static const char *tagname(size_t t, char *buf) {
  if (t == M0_END) return "m0_end";
  if (t == M1_START) return "m1_start";
  snprintf(buf, 32, "%zu", t);
  return buf;
}

/* rung j's segments from layer k0 to k1 as fixed curves of mirror chain m;
 * the next free curve tag */
static size_t rung(FILE *f, const band *b, int m, size_t j, size_t k0, size_t k1, size_t L) {
  size_t steps = k1 > k0 ? k1 - k0 : k0 - k1;
  for (size_t i = 0; i < steps; i++, L++) {
    size_t k = k1 > k0 ? k0 + i : k0 - i, kn = k1 > k0 ? k + 1 : k - 1;
    fprintf(f, "Line(%zu) = {%zu, %zu}; mirror%d[] += %zu; fixed[] += %zu;\n", L, PT(j, k), PT(j, kn), m, L, L);
  }
  return L;
}

int band_write_geo(const band *b, double phi0, const char *path, char *err, size_t len) {
  char tmp[4200];
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  FILE *f = fopen(tmp, "w");
  if (!f) {
    snprintf(err, len, "cannot write %s", tmp);
    return -1;
  }
  size_t np = b->np, nl = b->nl, L = 1000;
  fprintf(f, "// the line band's boundary (generated by wetad: film/band.c); included by geo/film_sector.geo\n");
  for (size_t j = 0; j < np; j++)
    for (size_t k = 0; k < nl; k++)
      if (band_on_boundary(b, j, k))
        fprintf(f, "Point(%zu) = {%.17g, %.17g, 0};\n", PT(j, k), b->xy[2 * (j * nl + k)], b->xy[2 * (j * nl + k) + 1]);
  /* the rows (embedded, fixed) */
  fprintf(f, "embed[] = {};\nfixed[] = {};\n");
  size_t nseg = b->kind == 2 ? np : np - 1;
  for (size_t r = 0; r < 2; r++) {
    size_t k = r ? nl - 1 : 0;
    for (size_t j = 0; j < nseg; j++) {
      fprintf(f, "Line(%zu) = {%zu, %zu}; embed[] += %zu; fixed[] += %zu;\n", L, PT(j, k), PT((j + 1) % np, k), L,
              L);
      L++;
    }
  }
  fprintf(f, "mirror0[] = {};\nmirror1[] = {};\n");
  /* a rung as fixed segments of mirror chain m, from layer k0 to k1 */
#define RUNG(m, j, k0, k1) L = rung(f, b, m, j, k0, k1, L)
#define FREE(m, a, c)                                                                   \
  do {                                                                                  \
    fprintf(f, "Line(%zu) = {%s, %s}; mirror%d[] += %zu;\n", L, tagname(a, ta), tagname(c, tc), m, L); \
    L++;                                                                                \
  } while (0)
  char ta[32], tc[32];
  if (b->kind == 0) { /* mirror 0: apex, rung 0 outward, the far point; mirror 1: back */
    FREE(0, 1, PT(0, 0));
    RUNG(0, 0, 0, nl - 1);
    FREE(0, PT(0, nl - 1), M0_END);
    FREE(1, M1_START, PT(np - 1, nl - 1));
    RUNG(1, np - 1, nl - 1, 0);
    FREE(1, PT(np - 1, 0), 1);
  } else if (b->kind == 1) { /* both rungs on mirror 0: the far one (psi = pi) first from the apex */
    FREE(0, 1, PT(np - 1, nl - 1));
    RUNG(0, np - 1, nl - 1, 0);
    FREE(0, PT(np - 1, 0), PT(0, 0));
    RUNG(0, 0, 0, nl - 1);
    FREE(0, PT(0, nl - 1), M0_END);
    FREE(1, M1_START, 1);
  } else if (phi0 < 2 * M_PI - 1e-12) {
    FREE(0, 1, M0_END);
    FREE(1, M1_START, 1);
  }
#undef RUNG
#undef FREE
  int bad = ferror(f);
  if (fclose(f) || bad || rename(tmp, path)) {
    snprintf(err, len, "cannot write %s", path);
    return -1;
  }
  return 0;
}

/* ---- the joined mesh ----------------------------------------------------- */

static const double *g_xy;
static int cmp_x(const void *a, const void *b) {
  double xa = g_xy[2 * *(const size_t *)a], xb = g_xy[2 * *(const size_t *)b];
  return (xa > xb) - (xa < xb);
}

/* a boundary edge (one triangle) whose opposite angle is obtuse has a
 * negative cotangent weight (gmsh's frontal mesher leaves a few where a
 * mirror plane's free segment meets the band's corner): split that
 * triangle at the foot of its obtuse vertex on the edge, two right
 * triangles whose boundary edges face acute angles.  Returns the splits,
 * or -1 on out of memory. */
static long split_obtuse_boundary(size_t *n, double **xy, size_t *nt, size_t **tri, unsigned char **outer) {
  size_t m = 3 * *nt;
  film_side *e = film_tri_sides(*nt, *tri);
  if (!e) return -1;
  long splits = 0;
  for (size_t i = 0; i < m; i++) {
    int single = !(i + 1 < m && e[i + 1].a == e[i].a && e[i + 1].b == e[i].b) &&
                 !(i > 0 && e[i - 1].a == e[i].a && e[i - 1].b == e[i].b);
    if (!single) continue;
    size_t t = e[i].k / 3, *v = *tri + 3 * t, c = v[0] + v[1] + v[2] - e[i].a - e[i].b;
    const double *A = *xy + 2 * e[i].a, *B = *xy + 2 * e[i].b, *C = *xy + 2 * c;
    double ux = A[0] - C[0], uy = A[1] - C[1], wx = B[0] - C[0], wy = B[1] - C[1];
    if (ux * wx + uy * wy >= -1e-12 * (ux * ux + uy * uy + wx * wx + wy * wy)) continue; /* not obtuse at C */
    double dx = B[0] - A[0], dy = B[1] - A[1], f = ((C[0] - A[0]) * dx + (C[1] - A[1]) * dy) / (dx * dx + dy * dy);
    double *x2 = realloc(*xy, 2 * (*n + 1) * sizeof *x2);
    if (!x2) return free(e), -1;
    *xy = x2;
    unsigned char *o2 = realloc(*outer, *n + 1);
    if (!o2) return free(e), -1;
    *outer = o2;
    size_t *t2 = realloc(*tri, 3 * (*nt + 1) * sizeof *t2);
    if (!t2) return free(e), -1;
    *tri = t2;
    size_t F = (*n)++, ea = e[i].a, eb = e[i].b;
    (*xy)[2 * F] = (*xy)[2 * ea] + f * dx, (*xy)[2 * F + 1] = (*xy)[2 * ea + 1] + f * dy;
    (*outer)[F] = (*outer)[ea] && (*outer)[eb];
    /* triangle t keeps its orientation: replace b by F in it, and add (F, b, c) in the same sense */
    v = *tri + 3 * t;
    size_t w[3] = {v[0], v[1], v[2]}, nw[3];
    for (int k = 0; k < 3; k++) {
      v[k] = w[k] == eb ? F : w[k];
      nw[k] = w[k] == ea ? F : w[k];
    }
    memcpy(*tri + 3 * (*nt)++, nw, sizeof nw);
    splits++;
  }
  free(e);
  return splits;
}

/* Lawson flips of the interior edges whose cotangent weight is negative
 * (gmsh leaves the odd one beside the band's boundary rows): a flipped
 * edge of a convex quadrilateral is its Delaunay diagonal.  Returns the
 * flips, or -1 on out of memory. */
static long flip_negative(const double *xy, size_t nt, size_t *tri) {
  long flips = 0;
  for (int pass = 0; pass < 20; pass++) {
    size_t m = 3 * nt;
    film_side *e = film_tri_sides(nt, tri);
    unsigned char *done = calloc(nt ? nt : 1, 1); /* changed in this pass: its listed sides are stale */
    if (!e || !done) return free(e), free(done), -1;
    long now = 0;
    for (size_t i = 0; i + 1 < m; i++) {
      if (e[i + 1].a != e[i].a || e[i + 1].b != e[i].b) continue;
      size_t t0 = e[i].k / 3, t1 = e[i + 1].k / 3, a = e[i].a, b = e[i].b, *v0 = tri + 3 * t0, *v1 = tri + 3 * t1;
      if (done[t0] || done[t1] || t0 == t1) continue;
      size_t c = v0[0] + v0[1] + v0[2] - a - b, d = v1[0] + v1[1] + v1[2] - a - b;
      if (c == d) continue;
      const double *A = xy + 2 * a, *B = xy + 2 * b, *C = xy + 2 * c, *D = xy + 2 * d;
      if (num_cot(C, A, B) + num_cot(D, A, B) >= -1e-12) continue;
      /* convex: c and d on either side of ab, a and b on either side of cd */
      if (num_area2(A, B, C) * num_area2(A, B, D) >= 0 || num_area2(C, D, A) * num_area2(C, D, B) >= 0) continue;
      /* keep each triangle's orientation: (c, d, x) with the sense of t0 */
      double s0 = num_area2(xy + 2 * v0[0], xy + 2 * v0[1], xy + 2 * v0[2]);
      size_t n0[3] = {c, d, a}, n1[3] = {d, c, b};
      if ((num_area2(C, D, A) > 0) != (s0 > 0)) n0[0] = d, n0[1] = c;
      if ((num_area2(D, C, B) > 0) != (s0 > 0)) n1[0] = c, n1[1] = d;
      memcpy(v0, n0, sizeof n0), memcpy(v1, n1, sizeof n1);
      done[t0] = done[t1] = 1; /* their other sides wait for the next pass */
      now++;
      i++;
    }
    free(e), free(done);
    flips += now;
    if (!now) break;
  }
  return flips;
}

int band_glue(const band *b, size_t n0, const double *xy0, size_t nt0, const size_t *tri0,
              const unsigned char *outer0, size_t *n, double **xy, size_t *nt, size_t **tri, unsigned char **outer,
              size_t **map, char *err, size_t len) {
  size_t nb = b->np * b->nl;
  size_t *keep = calloc(n0, sizeof *keep), *bmap = malloc(nb * sizeof *bmap), *ord = malloc(n0 * sizeof *ord);
  unsigned char *tin = calloc(nt0 ? nt0 : 1, 1);
  *xy = NULL, *tri = NULL, *outer = NULL;
  int rc = -1;
  if (!keep || !bmap || !ord || !tin) goto oom;
  /* gmsh's triangles outside the band, and the nodes they use */
  size_t kt = 0;
  for (size_t t = 0; t < nt0; t++) {
    const size_t *v = tri0 + 3 * t;
    double x = (xy0[2 * v[0]] + xy0[2 * v[1]] + xy0[2 * v[2]]) / 3;
    double y = (xy0[2 * v[0] + 1] + xy0[2 * v[1] + 1] + xy0[2 * v[2] + 1]) / 3;
    tin[t] = (unsigned char)band_contains(b, x, y);
    if (tin[t]) continue;
    kt++;
    for (int i = 0; i < 3; i++) keep[v[i]] = 1;
  }
  /* the band's boundary nodes are gmsh's (the geo's points): match them by
   * position among gmsh's nodes sorted by x (an end rung's inner nodes lie
   * on the mirror plane, in no kept triangle: kept for the band's) */
  for (size_t i = 0; i < n0; i++) ord[i] = i;
  g_xy = xy0;
  qsort(ord, n0, sizeof *ord, cmp_x);
  double tol = 1e-6 * b->s[b->kline + 1];
  for (size_t j = 0; j < b->np; j++)
    for (size_t k = 0; k < b->nl; k++) {
      size_t id = j * b->nl + k;
      const double *p = b->xy + 2 * id;
      bmap[id] = (size_t)-1;
      if (!band_on_boundary(b, j, k)) continue;
      size_t lo = 0, hi = n0; /* first sorted node with x >= p.x - tol */
      while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        if (xy0[2 * ord[mid]] < p[0] - tol) lo = mid + 1;
        else hi = mid;
      }
      for (size_t a = lo; a < n0 && xy0[2 * ord[a]] <= p[0] + tol; a++)
        if (fabs(xy0[2 * ord[a] + 1] - p[1]) <= tol) bmap[id] = ord[a];
      if (bmap[id] == (size_t)-1) {
        snprintf(err, len, "the band's boundary node (%zu, %zu) at (%.6g, %.6g) um is not in gmsh's mesh", j, k,
                 p[0] * 1e6, p[1] * 1e6);
        goto done;
      }
      keep[bmap[id]] = 1;
    }
  size_t next = 0;
  for (size_t i = 0; i < n0; i++) keep[i] = keep[i] ? ++next : 0; /* new number + 1 */
  size_t nn = next;
  for (size_t id = 0; id < nb; id++) bmap[id] = bmap[id] == (size_t)-1 ? nn++ : keep[bmap[id]] - 1;
  *n = nn, *nt = kt + b->nt;
  *xy = malloc(2 * nn * sizeof **xy), *tri = malloc(3 * *nt * sizeof **tri), *outer = calloc(nn, 1);
  if (!*xy || !*tri || !*outer) goto oom;
  for (size_t i = 0; i < n0; i++)
    if (keep[i]) {
      size_t a = keep[i] - 1;
      (*xy)[2 * a] = xy0[2 * i], (*xy)[2 * a + 1] = xy0[2 * i + 1], (*outer)[a] = outer0 ? outer0[i] : 0;
    }
  for (size_t id = 0; id < nb; id++)
    if (bmap[id] >= next) (*xy)[2 * bmap[id]] = b->xy[2 * id], (*xy)[2 * bmap[id] + 1] = b->xy[2 * id + 1];
  size_t t1 = 0;
  for (size_t t = 0; t < nt0; t++) {
    if (tin[t]) continue;
    for (int i = 0; i < 3; i++) (*tri)[3 * t1 + (size_t)i] = keep[tri0[3 * t + (size_t)i]] - 1;
    t1++;
  }
  for (size_t t = 0; t < b->nt; t++, t1++)
    for (int i = 0; i < 3; i++) (*tri)[3 * t1 + (size_t)i] = bmap[b->tri[3 * t + (size_t)i]];
  if (flip_negative(*xy, *nt, *tri) < 0 || split_obtuse_boundary(n, xy, nt, tri, outer) < 0) goto oom;
  if (map) *map = bmap, bmap = NULL; /* (the split adds nodes at the end: the band's keep their numbers) */
  rc = 0;
  goto done;
oom:
  snprintf(err, len, "out of memory");
done:
  if (rc) {
    free(*xy), free(*tri), free(*outer);
    *xy = NULL, *tri = NULL, *outer = NULL;
  }
  free(keep), free(bmap), free(ord), free(tin);
  return rc;
}

int band_mesh(const band *b, const mesh_sector *msv, const char *msh, size_t *n, double **xy, size_t *nt, size_t **tri,
              unsigned char **outer, size_t **map, char *err, size_t len) {
  mesh_sector ms = *msv;
  char geo[4200];
  snprintf(geo, sizeof geo, "%s.band.geo", msh);
  if (band_write_geo(b, ms.phi0 * M_PI / 180, geo, err, len)) return -1;
  /* gmsh resolves an Include relative to the including geo file: an absolute path */
  char abs[PATH_MAX];
  if (!realpath(geo, abs)) {
    snprintf(err, len, "cannot resolve %s", geo);
    return -1;
  }
  ms.band_file = abs;
  ms.lc_band = b->s[b->nl - 1] - b->s[b->nl - 2];
  size_t n0, nt0, *t0;
  double *x0;
  unsigned char *o0;
  if (mesh_film_sector(&ms, msh, &n0, &x0, &nt0, &t0, &o0, err, len)) return -1;
  int rc = band_glue(b, n0, x0, nt0, t0, o0, n, xy, nt, tri, outer, map, err, len);
  free(x0), free(t0), free(o0);
  return rc;
}
