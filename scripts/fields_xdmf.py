#!/usr/bin/python3
"""fields_xdmf.py RUN_DIR -- write the hemisphere's displacement fields of a
run (RUN_DIR/fields/u_tTTTT.txt, getdp NodeTables kept by the staggered
cross-check) as one XDMF + HDF5 time series for ParaView, through meshio:
RUN_DIR/fields.xdmf (+ fields.h5).  Run with /usr/bin/python3."""
import glob
import os
import re
import sys

import meshio
import numpy as np

import xdmf_out


def read_node_table(path, npts):
    vals = np.loadtxt(path, skiprows=1)
    u = np.zeros((npts, 3))
    tags = vals[:, 0].astype(int) - 1
    u[tags, :] = vals[:, 1:4]
    return u


def main(run_dir):
    files = sorted(os.path.abspath(f) for f in glob.glob(os.path.join(run_dir, "fields", "u_t*.txt")))
    if not files:
        print("fields_xdmf: no fields in %s/fields" % run_dir)
        return 0
    mesh = meshio.read(os.path.join(run_dir, "mesh.msh"))
    tri = [c for c in mesh.cells if c.type == "triangle"]
    points = mesh.points.copy()
    with xdmf_out.writing(run_dir) as tmp:
        with meshio.xdmf.TimeSeriesWriter(tmp + ".xdmf") as w:
            w.write_points_cells(points, tri)
            for f in files:
                t = float(re.search(r"u_t([0-9.]+)\.txt$", f).group(1))
                w.write_data(t, point_data={"u": read_node_table(f, len(points))})
    print("fields: %s/fields.xdmf (%d times)" % (run_dir, len(files)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
