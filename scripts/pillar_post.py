#!/usr/bin/python3
"""pillar_post.py RUN_DIR -- the ParaView fields of one pillar_cell run
(wetad run on a model = pillar_cell case): RUN_DIR/fields.xdmf (+ .h5), one
time step per converged load step (time = the punch indentation delta in
um), on the cell's top surface (pillar footprint and free surface):

  u     the displacement [m] (getdp NodeTable u_out.txt of the run)
  w     the overlap with the base plane, u_z - (h_p - delta) [m]
  p_c   the contact pressure of Eq. 4.5, C_f w^(3/2) for w > 0 [Pa]
        (contact model; 0 for the free model)

Run with /usr/bin/python3."""
import json
import os
import sys

import meshio
import numpy as np

import xdmf_out


def read_blocks(path):
    """the NodeTable blocks of a file: [(tags, values)]"""
    out = []
    with open(path) as f:
        while True:
            line = f.readline()
            if not line.strip():
                break
            n = int(line)
            a = np.array([f.readline().split() for _ in range(n)], dtype=float)
            out.append((a[:, 0].astype(np.int64), a[:, 1:4]))
    return out


def main(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    mesh = meshio.read(s["mesh_file"], file_format="gmsh")
    phys = mesh.cell_data["gmsh:physical"]
    # the surface z = 0: footprint (11) and free surface (12)
    tri = np.concatenate([t[np.isin(ph, (11, 12))] for t, ph in
                          zip([np.asarray(c.data) for c in mesh.cells if c.type == "triangle"],
                              [p for c, p in zip(mesh.cells, phys) if c.type == "triangle"])])
    used = np.unique(tri)
    remap = -np.ones(len(mesh.points), dtype=np.int64)
    remap[used] = np.arange(len(used))
    pts = mesh.points[used]
    blocks = read_blocks(os.path.join(s.get("solve_dir", os.path.join(run_dir, "solve")), "u_out.txt"))
    if "steps_table" in s:
        deltas = s["steps_table"]["delta_m"]
    else:
        deltas = [s["delta_m"]]
    scale = s.get("scaled_from_delta_1um", 1.0)
    import h5py
    with h5py.File(os.path.join(run_dir, "pillar.h5"), "r") as f:  # the run's parameters
        cf = float(np.asarray(f["parameters"].attrs["contact.C_f"]).ravel()[0])
    hp = s["h_p_m"]
    with xdmf_out.writing(run_dir) as tmp:
        with meshio.xdmf.TimeSeriesWriter(tmp + ".xdmf") as w:
            w.write_points_cells(pts, [("triangle", remap[tri])])
            for k, (tags, u) in enumerate(blocks[:len(deltas)]):
                U = np.zeros((len(pts), 3))
                ok = remap[tags - 1] >= 0
                U[remap[tags[ok] - 1]] = u[ok] * (scale if "steps_table" not in s else 1.0)
                d = deltas[k]
                ov = U[:, 2] - (hp - d)
                pc = np.where(ov > 0, cf * np.maximum(ov, 0) ** 1.5, 0.0) if s["model"] == "contact" else 0 * ov
                w.write_data(d * 1e6, point_data={"u": U, "w": ov, "p_c": pc})
    print("fields: %s/fields.xdmf (%d steps, %d surface nodes)" % (run_dir, min(len(blocks), len(deltas)), len(pts)))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
