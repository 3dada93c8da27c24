/* units.c -- the unit table of case files (see units.h). */
#include "base/units.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

#define D(m, kg, s, A) {{(signed char)(2 * (m)), (signed char)(2 * (kg)), (signed char)(2 * (s)), (signed char)(2 * (A))}}

const unit_dim DIM_NONE = D(0, 0, 0, 0);
const unit_dim DIM_LENGTH = D(1, 0, 0, 0);
const unit_dim DIM_TIME = D(0, 0, 1, 0);
const unit_dim DIM_PRESSURE = D(-1, 1, -2, 0);
const unit_dim DIM_TENSION = D(0, 1, -2, 0);
const unit_dim DIM_VISCOSITY = D(-1, 1, -1, 0);
const unit_dim DIM_VOLTAGE = D(2, 1, -3, -1);
const unit_dim DIM_CONDUCTIVITY = D(-3, -1, 3, 2);
const unit_dim DIM_CONDUCTANCE = D(-2, -1, 3, 2);
const unit_dim DIM_FORCE = D(1, 1, -2, 0);
const unit_dim DIM_VELOCITY = D(1, 0, -1, 0);
const unit_dim DIM_EFIELD = D(1, 1, -3, -1);
const unit_dim DIM_INV_EFIELD = D(-1, -1, 3, 1);
const unit_dim DIM_PENALTY = {{-5, 2, -4, 0}}; /* Pa m^-3/2 */
const unit_dim DIM_PERMITTIVITY = D(-3, -1, 4, 2);

typedef struct {
  const char *symbol;
  double factor;
  const unit_dim *dim;
} unit_entry;

static const unit_entry units[] = {
    {"1", 1.0, &DIM_NONE}, {"-", 1.0, &DIM_NONE}, {"deg", 0.017453292519943295, &DIM_NONE},
    {"rad", 1.0, &DIM_NONE}, {"%", 0.01, &DIM_NONE},
    {"m", 1.0, &DIM_LENGTH}, {"cm", 1e-2, &DIM_LENGTH}, {"mm", 1e-3, &DIM_LENGTH},
    {"um", 1e-6, &DIM_LENGTH}, {"\xc2\xb5m", 1e-6, &DIM_LENGTH}, {"nm", 1e-9, &DIM_LENGTH},
    {"s", 1.0, &DIM_TIME}, {"ms", 1e-3, &DIM_TIME}, {"us", 1e-6, &DIM_TIME}, {"min", 60.0, &DIM_TIME},
    {"Pa", 1.0, &DIM_PRESSURE}, {"kPa", 1e3, &DIM_PRESSURE}, {"MPa", 1e6, &DIM_PRESSURE},
    {"GPa", 1e9, &DIM_PRESSURE},
    {"N/m", 1.0, &DIM_TENSION}, {"mN/m", 1e-3, &DIM_TENSION}, {"J/m^2", 1.0, &DIM_TENSION},
    {"mJ/m^2", 1e-3, &DIM_TENSION},
    {"Pa s", 1.0, &DIM_VISCOSITY}, {"Pa.s", 1.0, &DIM_VISCOSITY}, {"Pa*s", 1.0, &DIM_VISCOSITY},
    {"mPa s", 1e-3, &DIM_VISCOSITY}, {"mPa.s", 1e-3, &DIM_VISCOSITY}, {"mPa*s", 1e-3, &DIM_VISCOSITY},
    {"V", 1.0, &DIM_VOLTAGE}, {"mV", 1e-3, &DIM_VOLTAGE}, {"kV", 1e3, &DIM_VOLTAGE},
    {"S/m", 1.0, &DIM_CONDUCTIVITY}, {"mS/m", 1e-3, &DIM_CONDUCTIVITY},
    {"uS/m", 1e-6, &DIM_CONDUCTIVITY}, {"nS/m", 1e-9, &DIM_CONDUCTIVITY},
    {"pS/m", 1e-12, &DIM_CONDUCTIVITY}, {"fS/m", 1e-15, &DIM_CONDUCTIVITY},
    {"S", 1.0, &DIM_CONDUCTANCE}, {"nS", 1e-9, &DIM_CONDUCTANCE}, {"pS", 1e-12, &DIM_CONDUCTANCE},
    {"fS", 1e-15, &DIM_CONDUCTANCE},
    {"N", 1.0, &DIM_FORCE}, {"mN", 1e-3, &DIM_FORCE}, {"uN", 1e-6, &DIM_FORCE},
    {"nN", 1e-9, &DIM_FORCE},
    {"m/s", 1.0, &DIM_VELOCITY}, {"mm/s", 1e-3, &DIM_VELOCITY}, {"um/s", 1e-6, &DIM_VELOCITY},
    {"nm/s", 1e-9, &DIM_VELOCITY},
    {"V/m", 1.0, &DIM_EFIELD}, {"kV/m", 1e3, &DIM_EFIELD}, {"MV/m", 1e6, &DIM_EFIELD},
    {"V/um", 1e6, &DIM_EFIELD},
    {"m/V", 1.0, &DIM_INV_EFIELD}, {"um/V", 1e-6, &DIM_INV_EFIELD},
    {"Pa/m^1.5", 1.0, &DIM_PENALTY}, {"Pa m^-1.5", 1.0, &DIM_PENALTY},
    {"F/m", 1.0, &DIM_PERMITTIVITY},
};

static const struct {
  const unit_dim *dim;
  const char *name;
} dim_names[] = {
    {&DIM_NONE, "dimensionless"}, {&DIM_LENGTH, "length"}, {&DIM_TIME, "time"},
    {&DIM_PRESSURE, "pressure"}, {&DIM_TENSION, "surface tension"},
    {&DIM_VISCOSITY, "viscosity"}, {&DIM_VOLTAGE, "voltage"},
    {&DIM_CONDUCTIVITY, "conductivity"}, {&DIM_CONDUCTANCE, "conductance"},
    {&DIM_FORCE, "force"}, {&DIM_VELOCITY, "velocity"}, {&DIM_EFIELD, "electric field"},
    {&DIM_INV_EFIELD, "inverse electric field"}, {&DIM_PENALTY, "penalty stiffness"},
    {&DIM_PERMITTIVITY, "permittivity"},
};

int unit_dim_equal(unit_dim a, unit_dim b) { return memcmp(a.e2, b.e2, sizeof a.e2) == 0; }

const char *unit_dim_name(unit_dim d, char *buf, size_t len) {
  for (size_t i = 0; i < sizeof dim_names / sizeof dim_names[0]; i++)
    if (unit_dim_equal(d, *dim_names[i].dim)) return dim_names[i].name;
  snprintf(buf, len, "m^%g kg^%g s^%g A^%g", d.e2[0] / 2.0, d.e2[1] / 2.0, d.e2[2] / 2.0,
           d.e2[3] / 2.0);
  return buf;
}

/* Copy s without whitespace into out (at most len-1 chars); -1 if too long. */
static int squeeze(const char *s, char *out, size_t len) {
  size_t k = 0;
  for (; *s; s++) {
    if (isspace((unsigned char)*s)) continue;
    if (k + 1 >= len) return -1;
    out[k++] = *s;
  }
  out[k] = '\0';
  return 0;
}

int unit_lookup(const char *symbol, double *factor, unit_dim *dim) {
  char key[64];
  if (squeeze(symbol, key, sizeof key)) return -1;
  for (size_t i = 0; i < sizeof units / sizeof units[0]; i++) {
    char ref[64];
    if (squeeze(units[i].symbol, ref, sizeof ref) == 0 && strcmp(key, ref) == 0) {
      *factor = units[i].factor;
      *dim = *units[i].dim;
      return 0;
    }
  }
  return -1;
}

const char *unit_list_for(unit_dim d, char *buf, size_t len) {
  size_t k = 0;
  buf[0] = '\0';
  for (size_t i = 0; i < sizeof units / sizeof units[0]; i++) {
    if (!unit_dim_equal(d, *units[i].dim)) continue;
    int w = snprintf(buf + k, len - k, "%s%s", k ? ", " : "", units[i].symbol);
    if (w < 0 || (size_t)w >= len - k) break;
    k += (size_t)w;
  }
  return buf;
}
