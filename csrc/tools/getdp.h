/* getdp.h -- running getdp: a solve of any resolution of any .pro into its
 * own result directory (its -setnumber arguments from tool_params through
 * proc_argv_params), the IterativeLoop report of its log, and the msh-file
 * morphing the energy routes use. */
#ifndef WETAD_GETDP_H
#define WETAD_GETDP_H

#include <stddef.h>

#include "tools/proc.h"

/* (parameters: tool_param, base/case.h; gmsh with parameters: mesh_generate, tools/mesh.h) */

/* any resolution of any .pro: getdp PRO -msh MSH -solve
 * RESOLUTION -setstring ResDir RESDIR/ -name RESDIR/getdp, the parameters
 * (-setnumber) and extra[]; log in RESDIR/getdp.log. */
int getdp_solve(const char *pro, const char *msh, const char *resolution, const char *resdir,
                const tool_param *p, size_t np, char *const *extra, int n_extra, char *err, size_t len);

/* The nonlinear (Newton) iterations of a field-dependent solve, from RESDIR/getdp.log:
 * *converged (getdp's IterativeLoop criterion met), the iteration count and
 * the last relative increment.  0, or -1 if the log has no IterativeLoop. */
int getdp_iterations(const char *resdir, int *converged, int *its, double *inc, char *err, size_t len);

/* Copy the msh 2.2 file IN to OUT with every node moved up by
 * dz * clamp((z - z_lo) / (z_hi - z_lo), 0, 1): above z_hi everything
 * translates rigidly, the layer between stretches.  For the energy route
 * to the force (F_z = dW/dz at fixed potentials) the topology, and so the
 * discretisation error away from the layer, stays the same.  0 or -1. */
int mesh_morph_z(const char *in, const char *out, double z_lo, double z_hi, double dz, char *err,
                  size_t len);

#endif
