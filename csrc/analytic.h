/* analytic.h -- closed-form models the thesis compares against.
 * Hertz contact of a sphere of radius R on a rigid flat (thesis ref. 73):
 *   E* = Y / (1 - nu^2),  P0 = 2 a E* / (pi R),  p(r) = P0 sqrt(1 - r^2/a^2),
 *   F = 2 pi P0 a^2 / 3,  surface inside the contact: u_z(r) - u_z(0) = -r^2/(2R).
 */
#ifndef WETAD_ANALYTIC_H
#define WETAD_ANALYTIC_H

double hertz_estar(double Y, double nu);                 /* E* [Pa] */
double hertz_p0(double a, double R, double Estar);       /* peak pressure [Pa] */
double hertz_pressure(double r, double a, double P0);    /* p(r) [Pa], 0 for r >= a */
double hertz_force(double a, double P0);                 /* total force [N] */

#endif
