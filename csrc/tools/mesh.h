/* mesh.h -- gmsh meshes: generation from a geo/ script with the case's
 * parameters (-setnumber), and node lists of physical groups (gmsh C API). */
#ifndef WETAD_MESH_H
#define WETAD_MESH_H

#include <stddef.h>
#include <stdio.h>

#include "base/case.h"

typedef struct {
  size_t n;
  size_t *tag;    /* gmsh node tags */
  double *x;      /* 3 n coordinates [m] */
} mesh_nodes;

/* gmsh GEO -DIM -format msh22 -o MSH with the parameters p[0..np-1]
 * (-setnumber; a case's: case_params(c, CASE_TO_GMSH, ...)) and then the
 * arguments extra[0..n_extra-1] (may be NULL).  Log in MSH.log. */
int mesh_generate(const char *geo, const char *msh, int dim, const tool_param *p, size_t np,
                  char *const *extra, int n_extra, char *err, size_t len);

/* The mesh of geo/NAME.geo with the parameters p[0..np-1], cached in
 * CACHE/NAME-<hash>.msh keyed by the geo text (with the files it
 * includes: util_hash_source) and those arguments (written
 * to a temporary file and renamed: runs in parallel may share the cache).
 * The path in msh, *hit = 1 if it was there; `what` is shown while meshing.
 * 0, or -1 with err. */
int mesh_cached(const tool_param *p, size_t np, const char *name, int dim, const char *cache,
                const char *what, char *msh, size_t mlen, int *hit, char *err, size_t len);

/* Load msh into the gmsh API's model (initialising the API once); the
 * gmsh C API then answers about it.  0, or -1 with the reason in err. */
int mesh_open(const char *msh, char *err, size_t len);

/* The tag of the physical group of dimension dim named `name` in the model
 * mesh_open loaded (the .geo names its groups, `Physical Curve("Sur_Film",
 * SUR_FILM)`, and the tag numbers live only in pro/<model>_data.pro).
 * 0, or -1 with err naming the mesh, the group and the names it has. */
int mesh_physical(const char *msh, int dim, const char *name, int *tag, char *err, size_t len);

/* Nodes of the physical group of dimension dim named `name`, sorted by
 * increasing x[0] (the radius r in axisymmetric meshes). */
int mesh_group_nodes(const char *msh, int dim, const char *name, mesh_nodes *out, char *err, size_t len);
void mesh_nodes_free(mesh_nodes *m);

/* The 3-node triangles of the physical surface `name` (a film mesh): its
 * nodes numbered 0..nodes->n-1 (gmsh tags in nodes->tag, coordinates in
 * nodes->x, 3 per node) and tri[3 k .. 3 k + 2] the nodes of triangle k
 * (*nt of them; *tri malloc'd).  0, or -1 with err. */
int mesh_group_triangles(const char *msh, const char *name, mesh_nodes *nodes, size_t **tri, size_t *nt,
                         char *err, size_t len);

/* The film mesh of the 3-D models: geo/film_sector.geo meshed to msh with
 * the sector phi0 [deg] of radius R_out, size lc_fine within r_fine of the
 * apex (or of (fine_x, 0)) growing to lc_far at R_out (and lc_rim in the rim band); its "Film" triangles with 2-D node
 * coordinates (*xy, 2 per node), the triangles (*tri, 3 node indices
 * each) and *outer (1 on the arc "Outer", where P_f = 0).  The caller
 * frees *xy, *tri, *outer.  0, or -1 with a reason. */
typedef struct {
  double phi0, R_out, r_fine, lc_fine, lc_far;
  double r_rim, w_rim, lc_rim; /* a band of lc_rim within w_rim of r = r_rim (r_rim 0: none) */
  const char *band_file;       /* a line band's boundary (film/band.h band_write_geo; NULL: none) */
  double lc_band;              /* the size at that band's boundary */
  double r_split;              /* > 0: the mesh beyond this radius kept the same whatever the band (a sector) */
  double fine_x;               /* the lc_fine region's centre (fine_x, 0) (0: the apex) */
} mesh_sector;
int mesh_film_sector(const mesh_sector *s, const char *msh, size_t *n, double **xy, size_t *nt, size_t **tri,
                     unsigned char **outer, char *err, size_t len);

/* Read one getdp `Format NodeTable` block of a vector field from f: the
 * count, then "tag v1 v2 v3" lines.  Values go to by_tag[3 * tag] for tags
 * <= maxtag (others are skipped) and seen[tag] is set.  0, or -1 if the
 * block is malformed. */
int mesh_read_node_table(FILE *f, size_t maxtag, double *by_tag, unsigned char *seen);

#endif
