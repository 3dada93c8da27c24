/* h5out.h -- HDF5 result files: parameters, provenance, datasets.
 *
 * Every result file holds the case parameters (SI) as attributes of
 * /parameters, the case file text, and the versions of gmsh, getdp, HDF5 and
 * the toolkit's git revision as root attributes.  Files are written to
 * PATH.tmp.PID and renamed into place on h5out_commit, so a reader never
 * sees a half-written file.
 */
#ifndef WETAD_H5OUT_H
#define WETAD_H5OUT_H

#include <hdf5.h>
#include <stddef.h>

#include "base/case.h"

typedef struct {
  hid_t file;
  char path[4096];  /* final path */
  char tmp[4096];   /* temporary path while writing */
} h5out;

int h5out_open(h5out *h, const char *path);              /* create the temporary file */
int h5out_commit(h5out *h);                              /* close and rename into place */
void h5out_abort(h5out *h);                              /* close and remove the temporary */
int h5out_provenance(hid_t loc, const case_t *c);        /* parameters + versions */
int h5out_attr_double(hid_t loc, const char *name, double v);
int h5out_attr_string(hid_t loc, const char *name, const char *v);
/* Dataset of doubles, rank 1 or 2 (dims[1] ignored for rank 1). */
int h5out_dataset(hid_t loc, const char *name, int rank, const size_t dims[2], const double *data);
int h5out_dataset_u64(hid_t loc, const char *name, size_t n, const unsigned long long *data);

/* A stack of nf images of ny x nx unsigned 16-bit values (movies), chunked
 * by image and deflate-compressed: the dataset (H5Dclose it), or -1; its
 * image k written by h5out_stack_write (0 or -1). */
hid_t h5out_stack_u16(hid_t loc, const char *name, size_t nf, size_t ny, size_t nx);
int h5out_stack_write(hid_t ds, size_t k, size_t ny, size_t nx, const unsigned short *img);

/* Reading back (caches, resume, tests). */
int h5in_attr_double(hid_t loc, const char *name, double *v);
int h5in_attr_string(hid_t loc, const char *name, char *buf, size_t len);
/* Allocates *data; dims[0..rank-1] filled (rank <= 2). */
int h5in_dataset(hid_t loc, const char *name, int *rank, size_t dims[2], double **data);
/* all the values of a uint64 dataset of any rank, row-major; n their count */
int h5in_dataset_u64(hid_t loc, const char *name, size_t *n, unsigned long long **data);

/* Parameters p[0..n-1] as double attributes of a new group `name` of loc
 * (the -setnumber a file was made with).  0 or -1. */
int h5out_tool_params(hid_t loc, const char *name, const tool_param *p, size_t n);

#endif
