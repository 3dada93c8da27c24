/* filmop.c -- see filmop.h. */
#include "solid/filmop.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/num.h"
#include "solid/halfspace.h"

int filmop_init(filmop *f, const double *r_fe, size_t n_fe, const double *Gz_fe,
                const double *Gr_fe, size_t m, double Y, double nu) {
  memset(f, 0, sizeof *f);
  if (m < 2 || m > n_fe) return -1;
  f->m = m, f->Y = Y, f->nu = nu;
  f->rf = malloc(m * sizeof *f->rf);
  f->Cz = malloc(m * m * sizeof *f->Cz);
  f->Cr = malloc(m * m * sizeof *f->Cr);
  if (!f->rf || !f->Cz || !f->Cr) {
    filmop_free(f);
    return -1;
  }
  memcpy(f->rf, r_fe, m * sizeof *r_fe);
  halfspace_axi_compliance(f->rf, m, Y, nu, f->Cz, f->Cr);
  for (size_t i = 0; i < m; i++)
    for (size_t j = 0; j < m; j++) {
      f->Cz[i * m + j] = Gz_fe[i * n_fe + j] - f->Cz[i * m + j];
      f->Cr[i * m + j] = Gr_fe[i * n_fe + j] - f->Cr[i * m + j];
    }
  return 0;
}

void filmop_free(filmop *f) {
  free(f->rf);
  free(f->Cz);
  free(f->Cr);
  memset(f, 0, sizeof *f);
}

/* FE element k with rf[k] <= x <= rf[k+1] and the weight of rf[k+1] */
static size_t locate(const double *rf, size_t m, double x, double *w) {
  size_t lo = 0, hi = m - 1;
  if (x <= rf[0]) {
    *w = 0;
    return 0;
  }
  if (x >= rf[m - 1]) {
    *w = 1;
    return m - 2;
  }
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (rf[mid] <= x) lo = mid; else hi = mid;
  }
  *w = (x - rf[lo]) / (rf[lo + 1] - rf[lo]);
  return lo;
}

int filmop_build(const filmop *f, const double *rho, size_t n, double *Gz, double *Gr) {
  size_t m = f->m;
  halfspace_axi_compliance(rho, n, f->Y, f->nu, Gz, Gr);
  /* T = C W (m x n): film hat b -> FE hats l with weights phi_l(rho_b) F_b / F_l */
  double *Tz = calloc(m * n, sizeof *Tz), *Tr = calloc(m * n, sizeof *Tr);
  size_t *k = malloc(n * sizeof *k);
  double *w = malloc(n * sizeof *w);
  if (!Tz || !Tr || !k || !w) {
    free(Tz), free(Tr), free(k), free(w);
    return -1;
  }
  for (size_t b = 0; b < n; b++) {
    k[b] = locate(f->rf, m, rho[b], &w[b]);
    double Fb = num_axi_hat_force(rho, n, b);
    double wl[2] = {(1 - w[b]) * Fb / num_axi_hat_force(f->rf, m, k[b]),
                    w[b] * Fb / num_axi_hat_force(f->rf, m, k[b] + 1)};
    for (size_t i = 0; i < m; i++)
      for (int s = 0; s < 2; s++) {
        size_t l = k[b] + (size_t)s;
        Tz[i * n + b] += f->Cz[i * m + l] * wl[s];
        Tr[i * n + b] += f->Cr[i * m + l] * wl[s];
      }
  }
  /* G += I T: row a interpolates rows k[a], k[a]+1 of T */
  for (size_t a = 0; a < n; a++) {
    const double *t0 = &Tz[k[a] * n], *t1 = &Tz[(k[a] + 1) * n];
    const double *s0 = &Tr[k[a] * n], *s1 = &Tr[(k[a] + 1) * n];
    for (size_t b = 0; b < n; b++) {
      Gz[a * n + b] += (1 - w[a]) * t0[b] + w[a] * t1[b];
      if (Gr) Gr[a * n + b] += (1 - w[a]) * s0[b] + w[a] * s1[b];
    }
  }
  free(Tz), free(Tr), free(k), free(w);
  return 0;
}
