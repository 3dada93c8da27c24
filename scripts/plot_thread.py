#!/usr/bin/python3
"""plot_thread.py -- the thread breakup of a model-thread run (thesis Fig 6.2):
h(x, y) maps at the run's stages (the film mirrored across the thread's axis,
the contact line h = 1.5 h* drawn), and the width's dominant mode and the
droplet count against time.

    plot_thread.py RESULTS_DIR OUT.png

Stages: the start, the ripple (a third and two thirds of the way to the
breakup), the last frame before the breakup, the first after it, and the
end (the droplets rounded up).  Also RESULTS_DIR/film.xdmf: every frame's h
and P on the grid's triangles, for ParaView (+ film.h5).
"""
import json
import os
import sys

import h5py
import matplotlib
import meshio
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import xdmf_out  # noqa: E402


def frames(f):
    g = f["profiles"]
    out = []
    for k in sorted(g.keys()):
        out.append((float(g[k].attrs["t"]), k))
    return out


def field(f, key, nx, ny):
    h = np.asarray(f["profiles"][key]["h"]).reshape(nx, ny)
    return np.concatenate([h[:0:-1], h])  # mirrored across x = 0: rows -Lx .. Lx


def stages(ts, t_break):
    """indices of the frames to show"""
    n = len(ts)
    if not np.isfinite(t_break):
        return sorted(set(int(round(q * (n - 1))) for q in (0, 0.2, 0.4, 0.6, 0.8, 1.0)))
    before = [i for i, t in enumerate(ts) if t < t_break]
    after = [i for i, t in enumerate(ts) if t >= t_break]
    last = before[-1] if before else 0
    pick = [0, int(round(last / 3)), int(round(2 * last / 3)), last]
    if after:
        pick += [after[0], after[len(after) // 2], n - 1]
    return sorted(set(pick))


def write_xdmf(d, f, fr):
    """film.xdmf (+ film.h5): h and P of every frame on the grid's triangles (scripts/xdmf_out.py)"""
    xy, tri = f["mesh/xy"][()], f["mesh/tri"][()].astype(np.int64)
    pts = np.column_stack([xy, np.zeros(len(xy))])
    with xdmf_out.writing(d, "film") as tmp:
        with meshio.xdmf.TimeSeriesWriter(tmp + ".xdmf") as w:
            w.write_points_cells(pts, [("triangle", tri)])
            for t, k in fr:
                w.write_data(t, point_data={a: f["profiles"][k][a][()] for a in ("h", "P")})


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    d, out = argv[1], argv[2]
    s = json.load(open(os.path.join(d, "summary.json")))
    with h5py.File(os.path.join(d, "run.h5"), "r") as f:
        m = f["mesh"]
        nx, ny = int(m.attrs["grid_nx"]), int(m.attrs["grid_ny"])
        Lx, Ly = float(m.attrs["mirror_x_max_m"]), float(m.attrs["period_y_m"])
        hc = 1.5 * float(f.attrs["h_star_m"])  # the contact line
        fr = frames(f)
        write_xdmf(d, f, fr)
        ts = [t for t, _ in fr]
        tb = s.get("breakup_time_s")
        tb = float(tb) if tb is not None else float("nan")
        pick = stages(ts, tb)
        maps = [(ts[i], field(f, fr[i][1], nx, ny)) for i in pick]
        ser = {k: np.asarray(f["series"][k]) for k in ("t", "n_droplets", "section_mode_amp", "spanning")}
    x = np.linspace(-Lx, Lx, 2 * nx - 1) * 1e6
    y = np.arange(ny) * Ly / ny * 1e6
    vmax = max(float(h.max()) for _, h in maps) * 1e9
    fig = plt.figure(figsize=(9, 1.0 + 1.05 * len(maps) + 2.6))
    gs = fig.add_gridspec(len(maps) + 1, 1, height_ratios=[1] * len(maps) + [2.4], hspace=0.35,
                          left=0.1, right=0.8, top=0.97, bottom=0.07)
    for k, (t, h) in enumerate(maps):
        ax = fig.add_subplot(gs[k])
        im = ax.pcolormesh(y, x, h * 1e9, shading="auto", cmap="viridis", vmin=0, vmax=vmax)
        ax.contour(y, x, h, levels=[hc], colors="w", linewidths=0.6)
        ax.set_aspect("equal")
        ax.set_ylabel("x [um]")
        ax.text(1.02, 0.5, "(%s) t = %.3g s" % ("abcdefgh"[k], t), transform=ax.transAxes, va="center", fontsize=8)
        if k < len(maps) - 1:
            ax.set_xticklabels([])
    ax.set_xlabel("y along the thread [um]")
    fig.colorbar(im, cax=fig.add_axes([0.93, 0.45, 0.015, 0.45]), label="h [nm]")
    ax = fig.add_subplot(gs[-1])
    ax.plot(ser["t"], ser["section_mode_amp"], "C0", label="largest mode of the cross-section")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("relative amplitude")
    ax.set_yscale("log")
    if np.isfinite(tb):
        ax.axvline(tb, color="k", ls=":", lw=0.8)
    ax2 = ax.twinx()
    ax2.plot(ser["t"], ser["n_droplets"], "C1", label="droplets")
    ax2.set_ylabel("droplets", color="C1")
    lam = s.get("wavelength_m")
    ax.set_title("thread width %.3g um: breakup at %s s, selected wavelength %s um, %s droplets, end aspect %s" % (
        s["thread_width_m"] * 1e6, fmt(s.get("breakup_time_s")), fmt(lam, 1e6), fmt(s.get("n_droplets")),
        fmt(s.get("aspect_ratio_max_end"))), fontsize=8)
    fig.savefig(out + ".tmp.png", dpi=110, bbox_inches="tight")
    os.rename(out + ".tmp.png", out)
    print("plot_thread: %s" % out)
    return 0


def fmt(v, scale=1.0):
    return "-" if v is None else "%.3g" % (float(v) * scale)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
