#!/usr/bin/python3
"""plot_dewet3d.py RUN_DIR [PNG] -- post-processing of a dewetting_3d run
(csrc/models/dewet3d): from RUN_DIR/run.h5

  RUN_DIR/film.xdmf (+ film.h5)   the frames on the film's triangles for
      ParaView: h, P, Pi (Eq. 2.9) and the lens's surface displacement u;
  RUN_DIR/contact_lines.h5        the contact line h = 1.5 h* of every frame
      (/NNNNN/segments: k x 4, x0 y0 x1 y1 [m], attribute t);
  PNG (default RUN_DIR/axi3d.png) the film h(x, y) at four frames (the
      sector mirrored into the whole disc, log colour scale, the contact
      line drawn), near the defect (the apex, or (r_d, 0)) and over the
      whole film, and the mean
      contact-line radius against time with its min / max over phi and
      model A's r_cl(t) when [output] reference names its run.

Run with /usr/bin/python3 (Debian's matplotlib, h5py, meshio)."""
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import xdmf_out  # noqa: E402

HCL = 1.5


def param(f, key):
    v = f["parameters"].attrs[key]
    return v.decode() if isinstance(v, bytes) else float(v)


def frames(f):
    out = []
    for name in sorted(f["profiles"].keys()):
        g = f["profiles"][name]
        out.append((float(g.attrs["t"]), {k: g[k][()] for k in g.keys()}))
    return out


def mirrored(x, y, phi0):
    """the sector's nodes reflected into the whole disc: lists of (x, y)"""
    k = int(round(360 / phi0))
    out = []
    for j in range(k):
        a = np.deg2rad(phi0) * j
        if j % 2 == 0:  # rotation by j phi0
            xr, yr = x * np.cos(a) - y * np.sin(a), x * np.sin(a) + y * np.cos(a)
        else:  # reflection across the ray at (j + 1) phi0 / 2: phi -> (j + 1) phi0 - phi
            b = np.deg2rad(phi0) * (j + 1)
            xr, yr = x * np.cos(b) + y * np.sin(b), x * np.sin(b) - y * np.cos(b)
        out.append((xr, yr))
    return out


def main(run_dir, png):
    with h5py.File(os.path.join(run_dir, "run.h5"), "r") as f:
        xy = f["mesh/xy"][()]
        tri = f["mesh/tri"][()].astype(np.int64)
        hstar, n, m = param(f, "disjoining.h_star"), param(f, "disjoining.n"), param(f, "disjoining.m")
        phi0 = param(f, "film_mesh.phi0")
        r_d = param(f, "defect.r_d") if "defect.r_d" in f["parameters"].attrs else 0.0
        C = float(f.attrs["disjoining_C_Pa"])
        fr = frames(f)
        # a remeshed run ([film_mesh] line_band = on): each frame is on the
        # mesh of /frame_meshes whose first_frame is the last at or before it
        # (its nodes are the frame's own x, y); without it (an older run.h5)
        # only the frames on the last mesh, /mesh, can be drawn
        tris = [tri] * len(fr)
        if "frame_meshes" in f:
            fm = sorted((int(g.attrs["first_frame"]), g["tri"][()].astype(np.int64).reshape(-1, 3))
                        for g in f["frame_meshes"].values())
            for k in range(len(fr)):
                tris[k] = [t for first, t in fm if first <= k][-1]
        else:
            keep = [k for k, (t, a) in enumerate(fr) if len(a["h"]) == len(xy)]
            if len(keep) < len(fr):
                print("%s: %d of %d frames are on earlier meshes and this run.h5 has no /frame_meshes: not drawn"
                      % (run_dir, len(fr) - len(keep), len(fr)))
            fr, tris = [fr[k] for k in keep], [tri] * len(keep)
        fr = [(t, dict(a, xy=np.column_stack([a["x"], a["y"]]), tri=T)) for (t, a), T in zip(fr, tris)]
        ser = {k: f["series"][k][()] for k in f["series"].keys()}
        case_text = f.attrs["case_text"]
    ref = None
    for line in (case_text.decode() if isinstance(case_text, bytes) else case_text).splitlines():
        s = line.split("#")[0].strip()
        if s.startswith("reference") and "=" in s:
            ref = s.split("=", 1)[1].strip()
    # the XDMF time series: film.xdmf on the last mesh; the frames on each
    # earlier mesh (a remeshed run) in film_meshes/NNN.xdmf
    last = [k for k, (t, a) in enumerate(fr) if len(a["h"]) == len(xy) and np.array_equal(a["tri"], tri)]
    segs, cur = [], None
    for k, (t, a) in enumerate(fr):
        if k in last:
            continue
        if cur is None or a["tri"] is not fr[cur[-1]][1]["tri"]:
            cur = []
            segs.append(cur)
        cur.append(k)

    def series(d, name, ks, pts, cells):
        with xdmf_out.writing(d, name) as tmp:
            with meshio.xdmf.TimeSeriesWriter(tmp + ".xdmf") as w:
                w.write_points_cells(pts, [("triangle", cells)])
                for k in ks:
                    t, a = fr[k]
                    u = hstar / a["h"]
                    w.write_data(t, point_data={"h": a["h"], "P": a["P"], "Pi": C * (u ** n - u ** m), "u": a["u"]})

    series(run_dir, "film", last, np.column_stack([xy, np.zeros(len(xy))]), tri)
    if segs:
        d = os.path.join(run_dir, "film_meshes")
        os.makedirs(d, exist_ok=True)
        for j, ks in enumerate(segs):
            a = fr[ks[0]][1]
            series(d, "%03d" % j, ks, np.column_stack([a["xy"], np.zeros(len(a["xy"]))]), a["tri"])
    # the contact lines
    tmp = os.path.join(run_dir, "contact_lines.h5.tmp")
    with h5py.File(tmp, "w") as g:
        for k, (t, a) in enumerate(fr):
            segs_k = []
            if a["h"].min() < HCL * hstar < a["h"].max():
                T = mtri.Triangulation(a["xy"][:, 0], a["xy"][:, 1], a["tri"])
                cs = plt.tricontour(T, a["h"], levels=[HCL * hstar])
                for p in cs.allsegs[0]:
                    segs_k.extend(np.hstack([p[:-1], p[1:]]).tolist())
                plt.close("all")
            d = g.create_dataset("%05d/segments" % k, data=np.array(segs_k).reshape(-1, 4))
            d.attrs["t"] = t
    os.replace(tmp, os.path.join(run_dir, "contact_lines.h5"))
    # the figure
    pick = sorted(set(np.linspace(0, len(fr) - 1, min(4, len(fr))).round().astype(int)))
    fig, ax = plt.subplots(3, len(pick), figsize=(3.6 * len(pick), 10.5), squeeze=False)
    r_zoom = 60e-6
    valid = ser["r_cl"][np.isfinite(ser["r_cl"])]
    if valid.size:
        r_zoom = max(r_zoom, 1.5 * valid.max())
    for c, k in enumerate(pick):
        t, a = fr[k]
        lh = np.log10(a["h"] * 1e9)
        for row, R in ((0, float(np.hypot(xy[:, 0], xy[:, 1]).max())), (1, r_zoom)):
            cx = r_d * 1e6 if row == 1 else 0.0  # the zoom round the defect (the apex, or (r_d, 0))
            A = ax[row][c]
            for xr, yr in mirrored(a["xy"][:, 0], a["xy"][:, 1], phi0):
                Tm = mtri.Triangulation(xr * 1e6, yr * 1e6, a["tri"])
                im = A.tripcolor(Tm, lh, shading="gouraud", cmap="viridis", vmin=np.log10(hstar * 1e9),
                                 vmax=np.log10(max(a["h"].max(), 2 * hstar) * 1e9))
                if a["h"].min() < HCL * hstar:
                    A.tricontour(Tm, a["h"], levels=[HCL * hstar], colors="w", linewidths=0.8)
            A.set_xlim(cx - R * 1e6, cx + R * 1e6), A.set_ylim(-R * 1e6, R * 1e6), A.set_aspect("equal")
            A.set_title("t = %.3f s%s" % (t, "" if row == 0 else " (apex)" if r_d == 0 else " (the defect)"),
                        fontsize=9)
            A.set_xlabel("x [um]", fontsize=8)
        fig.colorbar(im, ax=ax[1][c], shrink=0.7, label="log10 h [nm]")
    gs = ax[2][0].get_gridspec()
    for A in ax[2]:
        A.remove()
    A = fig.add_subplot(gs[2, :])
    A.plot(ser["t"], ser["r_cl"] * 1e6, "k-", label="3-D: mean r_cl over phi")
    A.fill_between(ser["t"], ser["r_cl_min"] * 1e6, ser["r_cl_max"] * 1e6, color="0.7", label="min .. max over phi")
    if ref and os.path.exists(os.path.join(ref, "run.h5")):
        with h5py.File(os.path.join(ref, "run.h5"), "r") as g:
            A.plot(g["series/t"][()], g["series/r_cl"][()] * 1e6, "r--", label="model A (%s)" % ref)
    A.set_xlabel("t [s]"), A.set_ylabel("r_cl [um]"), A.legend(fontsize=8)
    if valid.size:
        t_ok = ser["t"][np.isfinite(ser["r_cl"])]
        A.set_xlim(t_ok.min() - 0.5, ser["t"].max() + 0.5)
    fig.suptitle("%s: film thickness h(x, y) (the %g degree sector mirrored), contact line h = 1.5 h* (white)"
                 % (os.path.basename(run_dir.rstrip("/")), phi0), fontsize=10)
    fig.tight_layout()
    fig.savefig(png + ".tmp.png", dpi=110)
    os.replace(png + ".tmp.png", png)
    s = json.load(open(os.path.join(run_dir, "summary.json")))
    print("%s: %d frames -> %s/film.xdmf (%d frames; %d earlier meshes in film_meshes/), contact_lines.h5, %s "
          "(t_d = %s s)" % (run_dir, len(fr), run_dir, len(last), len(segs), png,
                                                                          s.get("t_d_s")))
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    sys.exit(main(d, sys.argv[2] if len(sys.argv) > 2 else os.path.join(d, "axi3d.png")))
