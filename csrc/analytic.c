/* analytic.c -- see analytic.h. */
#include "analytic.h"

#include <math.h>

double hertz_estar(double Y, double nu) { return Y / (1.0 - nu * nu); }
double hertz_p0(double a, double R, double Estar) { return 2.0 * a * Estar / (M_PI * R); }
double hertz_pressure(double r, double a, double P0) {
  return r < a ? P0 * sqrt(1.0 - (r / a) * (r / a)) : 0.0;
}
double hertz_force(double a, double P0) { return 2.0 * M_PI * P0 * a * a / 3.0; }
