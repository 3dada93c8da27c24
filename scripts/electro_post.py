#!/usr/bin/python3
"""electro_post.py RUN_DIR -- the pictures and ParaView fields of one
electroadhesion run (wetad run on a model = electroadhesion case):

  RUN_DIR/lens_stress.png   log10 |S_z| on the lens's lower surface, thesis
                            Fig 5.5 (the quarter of the model mirrored to the
                            whole lens; the electrodes drawn in white).  S_z is
                            the Maxwell traction T n of each lens facet from
                            the field on the air side (electro.h5,
                            lens_traction); the force itself is the eggshell
                            integral (summary.json F_es_N), not this map's sum.
  RUN_DIR/fields.xdmf (+ .h5)  with [eoutput] fields = 1: the potential V at
                            the nodes, E, eps_r and (conduction models) sigma
                            per tetrahedron (getdp tables of
                            pro/lib/Electrostatics.pro, PostOperation
                            Ele_Fields), through meshio.  P2 runs: V at the
                            vertices, E at the element barycentre.

Run with /usr/bin/python3."""
import json
import math
import os
import sys

import h5py
import numpy as np

import xdmf_out


def read_table(path, ncomp):
    """getdp NodeTable / ElementTable with Depth 0: count, then tag + values"""
    a = np.loadtxt(path, skiprows=1, ndmin=2)
    return a[:, 0].astype(np.int64), a[:, 1:1 + ncomp]


def tet_tags(msh):
    """the tags of the first-order tetrahedra (type 4) of a msh 2.2 file, in file order"""
    out = []
    with open(msh) as f:
        for line in f:
            if line.startswith("$Elements"):
                break
        n = int(f.readline())
        for _ in range(n):
            w = f.readline().split(None, 2)
            if w[1] == "4":
                out.append(int(w[0]))
    return np.array(out, dtype=np.int64)


def write_fields(run_dir, summary):
    import meshio
    sdir = summary["fields_dir"]
    mesh = meshio.read(summary["mesh_file"], file_format="gmsh")
    tet = [i for i, c in enumerate(mesh.cells) if c.type == "tetra"]
    if not tet:
        raise SystemExit("electro_post: no tetrahedra in %s" % summary["mesh_file"])
    # element tags of the tetrahedra in file order (meshio keeps that order
    # within its blocks but does not return the tags)
    ttags = tet_tags(summary["mesh_file"])
    if len(ttags) != sum(len(mesh.cells[i].data) for i in tet):
        raise SystemExit("electro_post: %s: tetrahedra do not match meshio's" % summary["mesh_file"])
    tags, o = {}, 0
    for i in tet:
        tags[i] = ttags[o:o + len(mesh.cells[i].data)]
        o += len(mesh.cells[i].data)
    ntag, V = read_table(os.path.join(sdir, "V_nodes.txt"), 1)
    # meshio numbers the points in file order; the msh 2.2 node tags of gmsh are 1..n
    Vp = np.full(len(mesh.points), np.nan)
    Vp[ntag - 1] = V[:, 0]
    cells, cell_data = [], {}
    quantities = [("E", "E_cells.txt", 3), ("eps_r", "epsr_cells.txt", 1), ("sigma", "sigma_cells.txt", 1)]
    per_tag = {}
    for name, fn, nc in quantities:
        path = os.path.join(sdir, fn)
        if os.path.exists(path):
            t, val = read_table(path, nc)
            per_tag[name] = (t, val)
    for i in tet:
        cells.append(mesh.cells[i])
    for name, (t, val) in per_tag.items():
        lut = np.full(max(int(t.max()), int(ttags.max())) + 1, -1)
        lut[t] = np.arange(len(t))
        blocks = []
        for i in tet:
            rows = lut[tags[i]]
            b = np.full((len(rows), val.shape[1]), np.nan)
            ok = rows >= 0
            b[ok] = val[rows[ok]]
            blocks.append(b if val.shape[1] > 1 else b[:, 0])
        cell_data[name] = blocks
    if "E" in cell_data:
        cell_data["E_norm"] = [np.linalg.norm(b, axis=1) for b in cell_data["E"]]
    out = meshio.Mesh(mesh.points, cells, point_data={"V": Vp}, cell_data=cell_data)
    with xdmf_out.writing(run_dir) as tmp:
        meshio.write(tmp + ".xdmf", out)
    print("fields: %s/fields.xdmf (%d points, %d tetrahedra; V, %s)" %
          (run_dir, len(mesh.points), sum(len(c.data) for c in cells), ", ".join(cell_data)))


def plot_map(run_dir):
    h5 = os.path.join(run_dir, "electro.h5")
    with h5py.File(h5, "r") as f:
        if "lens_traction" not in f:
            print("electro_post: no lens_traction in %s" % h5)
            return
        d = f["lens_traction"][:]
        par = {k: f["parameters"].attrs[k] for k in f["parameters"].attrs}
    num = lambda k: float(np.asarray(par[k]).ravel()[0])
    R, aL = num("lens.R_L"), num("lens.a_L")
    n, a, b = int(num("electrodes.n_el")), num("electrodes.a_el"), num("electrodes.b_el")
    x, y, z, Sz = d[:, 0], d[:, 1], d[:, 2], d[:, 6]
    z0 = z.min()
    r = np.hypot(x, y)
    # the lower (spherical) surface: z - z0 = R - sqrt(R^2 - r^2), r < a_L
    cap = (r < aL * 0.999) & (z - z0 < R - np.sqrt(np.maximum(R * R - r * r, 0)) + 0.02 * aL)
    x, y, Sz = x[cap], y[cap], Sz[cap]
    # mirror the quarter (symmetric in y; |E| symmetric about x = 0)
    X = np.concatenate([x, -x, x, -x])
    Y = np.concatenate([y, y, -y, -y])
    L = np.log10(np.maximum(np.abs(np.concatenate([Sz] * 4)), 1e-3))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.tri as mtri
    fig, ax = plt.subplots(figsize=(6.4, 5.4))
    tc = ax.tricontourf(mtri.Triangulation(X * 1e3, Y * 1e3), L, levels=40, cmap="inferno")
    fig.colorbar(tc, ax=ax, label="log10 |S_z| [Pa]")
    w = b * (n - 1) + a  # stripes from y = -w to w, centres at x = +-(2k - 1) b
    for k in range(1, n // 2 + 1):
        for s in (-1, 1):
            xc = s * (2 * k - 1) * b
            ax.plot(np.array([xc - a, xc + a, xc + a, xc - a, xc - a]) * 1e3,
                    np.array([-w, -w, w, w, -w]) * 1e3, "w-", lw=0.4, alpha=0.7)
    ax.set_aspect("equal")
    ax.set_xlim(-aL * 1e3, aL * 1e3)
    ax.set_ylim(-aL * 1e3, aL * 1e3)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title("Maxwell stress |S_z| on the lens (cf. thesis Fig 5.5)")
    fig.tight_layout()
    png = os.path.join(run_dir, "lens_stress.png")
    fig.savefig(png + ".tmp.png", dpi=120)
    os.rename(png + ".tmp.png", png)
    print("map: %s (%d facets of the lower surface, |S_z| up to %.3g Pa)" % (png, cap.sum(), np.abs(Sz).max()))


def main(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    plot_map(run_dir)
    if summary.get("fields_dir"):
        write_fields(run_dir, summary)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
