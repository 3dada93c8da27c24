/* bench3d.h -- `wetad bench-surface`: the 3-D film's operator and its
 * matrix-free solve at several mesh spacings (times, memory; asserts
 * nothing).  Meshes go to dir. */
#ifndef WETAD_BENCH3D_H
#define WETAD_BENCH3D_H

#include <stddef.h>

int bench_surface(const double *lc, size_t nlc, const char *dir, char *err, size_t len);
/* `wetad bench-surface ...` (argv as main's): the exit status, or -1 when
 * argv[1] is not bench-surface */
int bench3d_command(int argc, char **argv);

#endif
