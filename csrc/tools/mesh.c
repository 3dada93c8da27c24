/* mesh.c -- see mesh.h. */
#include "tools/mesh.h"

#include <gmshc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/util.h"
#include "tools/proc.h"

int mesh_generate(const char *geo, const char *msh, int dim, const tool_param *p, size_t np,
                  char *const *extra, int n_extra, char *err, size_t len) {
  proc_argv a = {0};
  int rc = -1;
  char log[4096];
  snprintf(log, sizeof log, "%s.log", msh);
  if (proc_argv_add(&a, "gmsh") || proc_argv_add(&a, geo) || proc_argv_addf(&a, "-%d", dim) ||
      proc_argv_add(&a, "-format") || proc_argv_add(&a, "msh22") || proc_argv_add(&a, "-o") ||
      proc_argv_add(&a, msh) || proc_argv_params(&a, p, np)) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  for (int i = 0; i < n_extra; i++)
    if (proc_argv_add(&a, extra[i])) {
      snprintf(err, len, "out of memory");
      goto done;
    }
  char e2[1024];
  if (proc_run(&a, log, e2, sizeof e2)) {
    snprintf(err, len, "meshing %s failed: %s", geo, e2);
    goto done;
  }
  rc = 0;
done:
  proc_argv_free(&a);
  return rc;
}

static int gmsh_ready;

static const double *sort_x;
static int cmp_idx(const void *a, const void *b) {
  double xa = sort_x[3 * *(const size_t *)a], xb = sort_x[3 * *(const size_t *)b];
  return (xa > xb) - (xa < xb);
}

int mesh_cached(const tool_param *p, size_t np, const char *name, int dim, const char *cache,
                const char *what, char *msh, size_t mlen, int *hit, char *err, size_t len) {
  char geo[4096];
  util_path(geo, sizeof geo, "%s/geo/%s.geo", util_root(), name);
  unsigned long long h = 0;
  if (util_hash_source(&h, geo, err, len)) return -1;
  proc_argv args = {0};
  int bad = proc_argv_params(&args, p, np);
  for (int i = 0; i < args.n; i++) h = util_hash(h, args.v[i], strlen(args.v[i]) + 1);
  proc_argv_free(&args);
  if (bad || util_mkdirs(cache)) {
    snprintf(err, len, "cannot prepare the mesh cache %s", cache);
    return -1;
  }
  snprintf(msh, mlen, "%s/%s-%016llx.msh", cache, name, h);
  struct stat st;
  *hit = stat(msh, &st) == 0;
  if (*hit) return 0;
  char tmp[4400];
  snprintf(tmp, sizeof tmp, "%s.tmp%ld", msh, (long)getpid());
  fprintf(stderr, "wetad: meshing %s\n", what);
  if (mesh_generate(geo, tmp, dim, p, np, NULL, 0, err, len)) return -1;
  if (rename(tmp, msh)) {
    snprintf(err, len, "cannot move %s into place", tmp);
    return -1;
  }
  return 0;
}

int mesh_open(const char *msh, char *err, size_t len) {
  int ierr = 0;
  if (!gmsh_ready) {
    char *argv[] = {"wetad", NULL};
    gmshInitialize(1, argv, 0, &ierr);
    if (ierr) {
      snprintf(err, len, "cannot initialise the gmsh API");
      return -1;
    }
    gmshOptionSetNumber("General.Terminal", 0, &ierr);
    gmsh_ready = 1;
  }
  gmshClear(&ierr);
  gmshOpen(msh, &ierr);
  if (ierr) {
    snprintf(err, len, "%s: gmsh cannot read the mesh", msh);
    return -1;
  }
  return 0;
}

int mesh_physical(const char *msh, int dim, const char *name, int *tag, char *err, size_t len) {
  int *dt = NULL, ierr = 0, found = 0;
  size_t ndt = 0, have = 0;
  char names[512] = "";
  gmshModelGetPhysicalGroups(&dt, &ndt, dim, &ierr);
  for (size_t i = 0; !ierr && !found && i + 1 < ndt; i += 2) {
    char *pn = NULL;
    gmshModelGetPhysicalName(dt[i], dt[i + 1], &pn, &ierr);
    if (!ierr && pn && strcmp(pn, name) == 0) *tag = dt[i + 1], found = 1;
    if (!ierr && pn && have + strlen(pn) + 3 < sizeof names)
      have += (size_t)snprintf(names + have, sizeof names - have, "%s\"%s\"", have ? ", " : "", pn);
    gmshFree(pn);
  }
  gmshFree(dt);
  if (!found)
    snprintf(err, len, "%s: no physical group of dimension %d named \"%s\" (it has: %s)", msh, dim, name,
             have ? names : "no named groups");
  return found ? 0 : -1;
}

int mesh_group_nodes(const char *msh, int dim, const char *name, mesh_nodes *out, char *err, size_t len) {
  int ierr = 0, tag;
  memset(out, 0, sizeof *out);
  if (mesh_open(msh, err, len) || mesh_physical(msh, dim, name, &tag, err, len)) return -1;
  size_t *tags = NULL, nt = 0, nc = 0;
  double *coord = NULL;
  gmshModelMeshGetNodesForPhysicalGroup(dim, tag, &tags, &nt, &coord, &nc, &ierr);
  if (ierr || nt == 0 || nc != 3 * nt) {
    snprintf(err, len, "%s: no nodes in physical group \"%s\" (dim %d, tag %d)", msh, name, dim, tag);
    gmshFree(tags);
    gmshFree(coord);
    return -1;
  }
  size_t *idx = malloc(nt * sizeof *idx);
  out->tag = malloc(nt * sizeof *out->tag);
  out->x = malloc(3 * nt * sizeof *out->x);
  if (!idx || !out->tag || !out->x) {
    snprintf(err, len, "out of memory");
    free(idx);
    mesh_nodes_free(out);
    gmshFree(tags);
    gmshFree(coord);
    return -1;
  }
  for (size_t i = 0; i < nt; i++) idx[i] = i;
  sort_x = coord;
  qsort(idx, nt, sizeof *idx, cmp_idx);
  for (size_t i = 0; i < nt; i++) {
    out->tag[i] = tags[idx[i]];
    memcpy(&out->x[3 * i], &coord[3 * idx[i]], 3 * sizeof(double));
  }
  out->n = nt;
  free(idx);
  gmshFree(tags);
  gmshFree(coord);
  return 0;
}

int mesh_group_triangles(const char *msh, const char *name, mesh_nodes *nodes, size_t **tri, size_t *nt,
                         char *err, size_t len) {
  int ierr = 0, tag, *ent = NULL;
  size_t nent = 0, *tags = NULL, ntags = 0, nc = 0, maxtag = 0, *idx = NULL;
  double *coord = NULL;
  memset(nodes, 0, sizeof *nodes);
  *tri = NULL, *nt = 0;
  if (mesh_open(msh, err, len) || mesh_physical(msh, 2, name, &tag, err, len)) return -1;
  gmshModelMeshGetNodesForPhysicalGroup(2, tag, &tags, &ntags, &coord, &nc, &ierr);
  gmshModelGetEntitiesForPhysicalGroup(2, tag, &ent, &nent, &ierr);
  int rc = -1;
  if (ierr || !ntags || nc != 3 * ntags || !nent) {
    snprintf(err, len, "%s: no nodes or surfaces in physical group \"%s\"", msh, name);
    goto done;
  }
  for (size_t i = 0; i < ntags; i++) maxtag = tags[i] > maxtag ? tags[i] : maxtag;
  idx = malloc((maxtag + 1) * sizeof *idx);
  nodes->tag = malloc(ntags * sizeof *nodes->tag);
  nodes->x = malloc(3 * ntags * sizeof *nodes->x);
  if (!idx || !nodes->tag || !nodes->x) {
    snprintf(err, len, "out of memory (%zu film nodes)", ntags);
    goto done;
  }
  for (size_t i = 0; i <= maxtag; i++) idx[i] = (size_t)-1;
  for (size_t i = 0; i < ntags; i++) idx[tags[i]] = i, nodes->tag[i] = tags[i];
  memcpy(nodes->x, coord, 3 * ntags * sizeof *coord);
  nodes->n = ntags;
  for (size_t k = 0; k < nent; k++) {
    size_t *et = NULL, net = 0, *en = NULL, nen = 0;
    gmshModelMeshGetElementsByType(2, &et, &net, &en, &nen, ent[k], 0, 1, &ierr); /* type 2: 3-node triangle */
    size_t *grown = ierr ? NULL : realloc(*tri, (3 * *nt + nen) * sizeof **tri);
    int bad = !grown;
    for (size_t j = 0; !bad && j < nen; j++) {
      bad = en[j] > maxtag || idx[en[j]] == (size_t)-1;
      if (!bad) grown[3 * *nt + j] = idx[en[j]];
    }
    gmshFree(et);
    gmshFree(en);
    if (grown) *tri = grown;
    if (bad) {
      snprintf(err, len, "%s: the triangles of \"%s\" (surface %d) cannot be read", msh, name, ent[k]);
      goto done;
    }
    *nt += nen / 3;
  }
  if (!*nt) {
    snprintf(err, len, "%s: physical group \"%s\" has no 3-node triangles", msh, name);
    goto done;
  }
  rc = 0;
done:
  if (rc) {
    mesh_nodes_free(nodes);
    free(*tri);
    *tri = NULL, *nt = 0;
  }
  free(idx);
  gmshFree(tags);
  gmshFree(coord);
  gmshFree(ent);
  return rc;
}

void mesh_nodes_free(mesh_nodes *m) {
  free(m->tag);
  free(m->x);
  m->tag = NULL;
  m->x = NULL;
  m->n = 0;
}

int mesh_read_node_table(FILE *f, size_t maxtag, double *by_tag, unsigned char *seen) {
  long count;
  if (fscanf(f, "%ld", &count) != 1 || count <= 0) return -1;
  for (long k = 0; k < count; k++) {
    double t, v[3];
    if (fscanf(f, "%lf %lf %lf %lf", &t, &v[0], &v[1], &v[2]) != 4) return -1;
    if (!(t >= 0 && t <= (double)maxtag)) continue;
    size_t tag = (size_t)t;
    memcpy(&by_tag[3 * tag], v, sizeof v);
    seen[tag] = 1;
  }
  return 0;
}

int mesh_film_sector(const mesh_sector *s, const char *msh, size_t *n, double **xy, size_t *nt, size_t **tri,
                     unsigned char **outer, char *err, size_t len) {
  char geo[1200];
  *xy = NULL, *tri = NULL, *outer = NULL, *n = *nt = 0;
  util_path(geo, sizeof geo, "%s/geo/film_sector.geo", util_root());
  tool_param gp[12] = {{"R_out", s->R_out}, {"phi0", s->phi0}, {"r_fine", s->r_fine}, {"lc_fine", s->lc_fine},
                       {"lc_far", s->lc_far}};
  size_t np = 5;
  if (s->r_rim > 0) {
    gp[np++] = (tool_param){"r_rim", s->r_rim};
    gp[np++] = (tool_param){"w_rim", s->w_rim};
    gp[np++] = (tool_param){"lc_rim", s->lc_rim};
  }
  if (s->band_file) gp[np++] = (tool_param){"lc_band", s->lc_band};
  if (s->r_split > 0) gp[np++] = (tool_param){"r_split", s->r_split};
  if (s->fine_x != 0) gp[np++] = (tool_param){"fine_x", s->fine_x};
  char *extra[3] = {"-setstring", "band_file", (char *)s->band_file};
  if (mesh_generate(geo, msh, 2, gp, np, s->band_file ? extra : NULL, s->band_file ? 3 : 0, err, len)) return -1;
  mesh_nodes nd, arc;
  if (mesh_group_triangles(msh, "Film", &nd, tri, nt, err, len)) return -1;
  if (mesh_group_nodes(msh, 1, "Outer", &arc, err, len)) {
    mesh_nodes_free(&nd);
    free(*tri);
    *tri = NULL, *nt = 0;
    return -1;
  }
  size_t maxtag = 0;
  for (size_t i = 0; i < nd.n; i++) maxtag = nd.tag[i] > maxtag ? nd.tag[i] : maxtag;
  unsigned char *on = calloc(maxtag + 1, 1);
  *xy = malloc(2 * nd.n * sizeof **xy);
  *outer = calloc(nd.n, 1);
  int rc = -1;
  if (!on || !*xy || !*outer) {
    snprintf(err, len, "out of memory (%zu film nodes)", nd.n);
    goto done;
  }
  for (size_t j = 0; j < arc.n; j++)
    if (arc.tag[j] <= maxtag) on[arc.tag[j]] = 1;
  for (size_t i = 0; i < nd.n; i++) {
    (*xy)[2 * i] = nd.x[3 * i], (*xy)[2 * i + 1] = nd.x[3 * i + 1];
    (*outer)[i] = on[nd.tag[i]];
  }
  *n = nd.n;
  rc = 0;
done:
  free(on);
  mesh_nodes_free(&nd), mesh_nodes_free(&arc);
  if (rc) {
    free(*xy), free(*tri), free(*outer);
    *xy = NULL, *tri = NULL, *outer = NULL, *nt = 0;
  }
  return rc;
}
