/* units.h -- physical units of case-file values, converted to SI.
 *
 * A dimension is a vector of exponents of (m, kg, s, A), stored doubled so
 * that half-integer exponents (the penalty constant C_f of thesis Eq. 4.5,
 * Pa m^-3/2) are exact.  Every value in the toolkit is SI once parsed.
 */
#ifndef WETAD_UNITS_H
#define WETAD_UNITS_H

#include <stddef.h>

typedef struct {
  signed char e2[4]; /* 2 x exponents of m, kg, s, A */
} unit_dim;

/* Named dimensions used by the case schema. */
extern const unit_dim DIM_NONE, DIM_LENGTH, DIM_TIME, DIM_PRESSURE,
    DIM_TENSION, DIM_VISCOSITY, DIM_VOLTAGE, DIM_CONDUCTIVITY,
    DIM_CONDUCTANCE, DIM_FORCE, DIM_VELOCITY, DIM_EFIELD, DIM_INV_EFIELD,
    DIM_PENALTY, DIM_PERMITTIVITY;

int unit_dim_equal(unit_dim a, unit_dim b);

/* Human name of a dimension ("length", "pressure", ...), or its exponents. */
const char *unit_dim_name(unit_dim d, char *buf, size_t len);

/* Look up a unit symbol (whitespace-insensitive: "Pa s" == "Pa  s").
 * Returns 0 and sets *factor (to SI) and *dim; -1 if the unit is unknown. */
int unit_lookup(const char *symbol, double *factor, unit_dim *dim);

/* Comma-separated list of the known units of dimension d (for messages). */
const char *unit_list_for(unit_dim d, char *buf, size_t len);

#endif
