#!/usr/bin/python3
"""fig2_13.py RUN_DIR [PNG [SUMMARY]] -- thesis Fig 2.13 from a dewetting_3d run whose
defect sits on the perimeter of the contact spot (cases/fig2_12.case): the
azimuthal and radial contact-line displacements, their power-law fits, the
local exponents, the rim heights and the outward volume.

From RUN_DIR/run.h5 (series t, phi_cl, r_cl_in, spots; the fields h along
phi = 0 at every step; the frames; parameters r_d, w_d, h*) it writes
RUN_DIR/fig2_13.json (the numbers below, the readings, the points used, and
the run's own wall_s, film_nodes_max, peak_rss_bytes, steps, status and
revisions from RUN_DIR/summary.json), the same to SUMMARY if given (make
fig2_13: results/fig2_13/summary.json), and PNG (default
RUN_DIR/fig2_13.png).

Readings (MODELS-3D.md B.8; the case file and README say the same):
  - r_cs, the contact spot's radius, is the defect's radius r_d: the defect
    is placed on the perimeter;
  - s_a = r_cs phi_cl (phi_cl the largest azimuth of the defect's spot's
    line, film_spot_phi_max), s_r = r_cs - r_cl_in (the line's inner
    crossing of phi = 0);
  - the points with s < w_d / 2 (inside the defect's top, the thesis's
    purple line) are left out of every fit;
  - the early fits (zeta_azimuthal, zeta_radial: the thesis's Fig 2.13) are
    s = A (t - t0)^zeta with A, t0 and zeta free over the first half of the
    fitted span (the thesis stopped its run early; it fitted what it had);
  - the late exponent (zeta_azimuthal_late, zeta_radial_late) is the local
    one over the last 30% of the run's fitted span: zeta free, t0 that of
    the early fit, A free;
  - the local exponents d ln s / d ln (t - t0) (t0 the early fit's) by
    central differences on points thinned to 2% steps in ln (t - t0);
  - v_azimuthal_over_radial: ds_a/dt over ds_r/dt, straight-line fits over
    the last 10% of the span;
  - the rim height inward: max h along phi = 0 on the wet side of r_cl_in
    within r_cs / 4 of it (every step); at the azimuthal apex: max h on the
    arc r = r_cs over the azimuths past phi_cl within r_cs / 4 of arc
    length (the frames); apex_rim_height_change its relative change over
    the last 30% of the span (thesis: essentially constant);
  - rim_bulge_near_perimeter: on the last frame, the rim crest (max h
    along each of 91 rays from the defect, from the line to r_cs / 4 past
    it) has a local maximum at a ray whose line point lies within 0.2 s_r
    of the circle r = r_cs, above the crest at the apex ray by 2%
    (Fig 2.12's blue triangles);
  - outward_volume_fraction: between the last frame before the onset and
    the last frame, the volume gained outside r = r_cs over the volume
    lost inside it (the whole sector; the squeeze's own drainage over that
    time is in both).

Run with /usr/bin/python3 (Debian's numpy, scipy, matplotlib, h5py).
`fig2_13.py --selftest` checks the fits on exact power laws."""
import json
import os
import sys

import numpy as np
from scipy.optimize import curve_fit

EARLY, LATE, VEL = 0.5, 0.3, 0.1


def power(t, A, t0, z):
    return A * np.clip(t - t0, 1e-300, None) ** z


def fit_power(t, s, t0=None):
    """s = A (t - t0)^zeta; t0 free unless given (then t0 < t[0]).  The fit
    runs on tau = (t - t[0]) / span and s / s[-1] (scipy's trust region is
    badly scaled in metres and seconds).  (A, t0, zeta, rms in s) or None"""
    t, s = np.asarray(t, float), np.asarray(s, float)
    if len(t) < (3 if t0 is not None else 4) or not s[-1] > 0:
        return None
    span, sc = t[-1] - t[0], s[-1]
    tau, sig = (t - t[0]) / span, s / sc
    opts = dict(maxfev=20000, x_scale="jac", ftol=1e-14, xtol=1e-14, gtol=1e-14)
    best = None
    if t0 is None:
        for g in (-1e-3, -0.05, -0.3, -1.0):  # the starting offset, a little before the first point and further
            z0 = np.polyfit(np.log(tau - g), np.log(sig), 1)[0]
            try:
                p, _ = curve_fit(power, tau, sig, p0=[1 / (1 - g) ** z0, g, z0],
                                 bounds=([0, -np.inf, 0.01], [np.inf, -1e-12, 10]), **opts)
            except (RuntimeError, ValueError):
                continue
            rms = float(np.sqrt(np.mean((sig - power(tau, *p)) ** 2)))
            if best is None or rms < best[3]:
                best = (p[0], p[1], p[2], rms)
    else:
        g = (t0 - t[0]) / span
        try:
            p, _ = curve_fit(lambda x, A, z: power(x, A, g, z), tau, sig, p0=[1 / (1 - g), 1.0], method="trf", **opts)
            best = (p[0], g, p[1], float(np.sqrt(np.mean((sig - power(tau, p[0], g, p[1])) ** 2))))
        except (RuntimeError, ValueError):
            return None
    if best is None:
        return None
    a, g, z, rms = best
    return (float(a * sc / span ** z), float(t[0] + g * span), float(z), rms * sc)


def local_exponents(t, s, t0, step=0.02):
    """d ln s / d ln (t - t0) by central differences, the points thinned to
    steps of `step` in ln (t - t0): (t, zeta) arrays"""
    lt = np.log(t - t0)
    keep = [0]
    for i in range(1, len(t)):
        if lt[i] - lt[keep[-1]] >= step:
            keep.append(i)
    k = np.array(keep)
    if len(k) < 3:
        return np.array([]), np.array([])
    ls = np.log(s[k])
    z = (ls[2:] - ls[:-2]) / (lt[k][2:] - lt[k][:-2])
    return t[k][1:-1], z


def windows(t):
    """index masks of the early, late and velocity windows of a span"""
    a, b = t[0], t[-1]
    return t <= a + EARLY * (b - a), t >= b - LATE * (b - a), t >= b - VEL * (b - a)


def direction(t, s, w_d):
    """the fits of one direction: dict"""
    ok = np.isfinite(s) & (s >= w_d / 2)
    t, s = t[ok], s[ok]
    out = {"points": int(len(t))}
    if len(t) < 8:
        out["error"] = "fewer than 8 points past the defect radius"
        return out
    early, late, vel = windows(t)
    e = fit_power(t[early], s[early])
    if e is None:
        out["error"] = "the early fit failed"
        return out
    out["early"] = {"A": e[0], "t0_s": e[1], "zeta": e[2], "rms_m": e[3], "points": int(early.sum())}
    lfit = fit_power(t[late], s[late], t0=e[1])
    if lfit:
        out["late"] = {"A": lfit[0], "zeta": lfit[2], "rms_m": lfit[3], "points": int(late.sum())}
    tl, zl = local_exponents(t, s, e[1])
    out["local"] = {"t_s": tl.tolist(), "zeta": zl.tolist()}
    out["speed_end_m_per_s"] = float(np.polyfit(t[vel], s[vel], 1)[0]) if vel.sum() >= 2 else None
    out["t_s"], out["s_m"] = t.tolist(), s.tolist()
    return out


def selftest():
    """exact power laws: the early fit recovers (A, t0, zeta) and the late
    and local exponents zeta; a law whose exponent rises from 0.65 to 1
    gives a late exponent near 1"""
    t = np.linspace(2.0, 12.0, 400)
    worst = 0.0
    for A, t0, z in ((3e-6, 1.7, 0.65), (1e-6, 1.2, 0.62), (5e-7, 1.95, 1.0)):
        d = direction(t, power(t, A, t0, z), 0.0)
        worst = max(worst, abs(d["early"]["zeta"] / z - 1), abs(d["early"]["t0_s"] - t0) / (t[-1] - t[0]),
                    abs(d["late"]["zeta"] / z - 1), max(abs(np.array(d["local"]["zeta"]) / z - 1)))
    print("fig2_13 selftest: exact power laws, worst relative error of zeta and t0 %.2e (tolerance 1e-6)" % worst)
    # crossover: s = a (t - t0)^0.65 + c (t - t0): the local exponent tends to 1
    s = 2e-6 * (t - 1.5) ** 0.65 + 4e-6 * (t - 1.5)
    d = direction(t, s, 0.0)
    zl = d["late"]["zeta"]
    exact = np.gradient(np.log(s), np.log(t - 1.5))[t >= t[-1] - LATE * (t[-1] - t[0])].mean()
    print("fig2_13 selftest: crossover 0.65 -> 1: late zeta %.4f against the exact local exponent's mean %.4f "
          "over the window (tolerance 0.02)" % (zl, exact))
    return 0 if worst <= 1e-6 and abs(zl - exact) <= 0.02 else 1


def main(run, png, summary=None):
    import h5py
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.tri as mtri

    def param(f, key):
        v = f["parameters"].attrs[key]
        return v.decode() if isinstance(v, bytes) else float(v)

    with h5py.File(os.path.join(run, "run.h5"), "r") as f:
        S = f["series"]
        if "phi_cl" not in S:
            sys.exit("fig2_13.py: %s/run.h5 has no phi_cl series (a wetad older than the edge spot)" % run)
        t, phi_cl, rin, spots = S["t"][()], S["phi_cl"][()], S["r_cl_in"][()], S["spots"][()]
        r_d, w_d, hstar = param(f, "defect.r_d"), param(f, "defect.w_d"), param(f, "disjoining.h_star")
        phi0 = np.deg2rad(param(f, "film_mesh.phi0"))
        r_out, hf = f["r"][()], f["h"][()]
        fr = []
        fmesh = sorted((int(g.attrs["first_frame"]), g["tri"][()].astype(np.int64).reshape(-1, 3))
                       for g in f["frame_meshes"].values()) if "frame_meshes" in f else []
        for k, name in enumerate(sorted(f["profiles"].keys())):
            g = f["profiles"][name]
            T = [tr for first, tr in fmesh if first <= k]
            if not T:
                continue
            fr.append((float(g.attrs["t"]), g["x"][()], g["y"][()], g["h"][()], T[-1]))
        rev = f.attrs.get("wetad_git_revision", b"")
        rev = rev.decode() if isinstance(rev, bytes) else str(rev)
    if not r_d > 0:
        sys.exit("fig2_13.py: the defect is on the axis (r_d = 0): no edge spot")
    r_cs = r_d
    res = {"run": run, "wetad_git_revision": rev, "r_cs_m": r_cs, "w_d_m": w_d,
           "r_cs_reading": "the defect's radius r_d (the defect on the perimeter)",
           "windows": {"early": EARLY, "late": LATE, "speed": VEL}}
    az = direction(t, r_cs * phi_cl, w_d)
    ra = direction(t, r_cs - rin, w_d)
    res["azimuthal"], res["radial"] = az, ra
    res["zeta_azimuthal"], res["zeta_radial"] = az.get("early", {}).get("zeta"), ra.get("early", {}).get("zeta")
    res["zeta_azimuthal_late"], res["zeta_radial_late"] = az.get("late", {}).get("zeta"), ra.get("late", {}).get("zeta")
    va, vr = az.get("speed_end_m_per_s"), ra.get("speed_end_m_per_s")
    res["v_azimuthal_over_radial"] = va / vr if va and vr else None
    res["spots_besides_defect"] = int(np.nanmax(spots)) if np.isfinite(spots).any() else 0
    res["t_end_s"] = float(t[-1])
    # the inward rim: max h along phi = 0 on the wet side of r_cl_in, within r_cs / 4
    rim_in = np.full(len(t), np.nan)
    for i in range(len(t)):
        if np.isfinite(rin[i]):
            w = (r_out < rin[i]) & (r_out >= rin[i] - r_cs / 4)
            if w.any():
                rim_in[i] = hf[i][w].max()
    res["rim_inward_end_m"] = float(rim_in[-1]) if np.isfinite(rim_in[-1]) else None
    # frames: the apex rim on the arc r = r_cs, the crest along rays, the volumes
    t_d = t[np.argmax(np.isfinite(phi_cl))] if np.isfinite(phi_cl).any() else np.nan
    apex = []
    for (tk, x, y, h, T) in fr:
        k = np.searchsorted(t, tk)
        pc = phi_cl[min(k, len(t) - 1)]
        if not np.isfinite(pc):
            continue
        tri = mtri.Triangulation(x, y, T)
        ip = mtri.LinearTriInterpolator(tri, h)
        ph = np.linspace(pc, min(phi0, pc + 0.25), 200)
        hv = np.ma.filled(ip(r_cs * np.cos(ph), r_cs * np.sin(ph)), np.nan)
        if np.isfinite(hv).any():
            apex.append((tk, float(np.nanmax(hv))))
    apex = np.array(apex).reshape(-1, 2)
    res["apex_rim_height_m"] = apex.tolist()
    if len(apex) >= 2:
        late = apex[:, 0] >= apex[0, 0] + (1 - LATE) * (apex[-1, 0] - apex[0, 0])
        H = apex[late, 1]
        res["apex_rim_height_change"] = float(H[-1] / H[0] - 1) if len(H) >= 2 else None
    else:
        res["apex_rim_height_change"] = None

    def volumes(x, y, h, T):
        A = 0.5 * np.abs((x[T[:, 1]] - x[T[:, 0]]) * (y[T[:, 2]] - y[T[:, 0]])
                         - (x[T[:, 2]] - x[T[:, 0]]) * (y[T[:, 1]] - y[T[:, 0]]))
        hm = h[T].mean(axis=1)
        rc = np.hypot(x[T].mean(axis=1), y[T].mean(axis=1))
        return float((A * hm)[rc < r_cs].sum()), float((A * hm)[rc >= r_cs].sum())

    before = [f_ for f_ in fr if f_[0] < t_d]
    res["outward_volume_fraction"] = None
    if before and fr and fr[-1][0] > t_d:
        vi0, vo0 = volumes(*before[-1][1:])
        vi1, vo1 = volumes(*fr[-1][1:])
        if vi0 > vi1:
            res["outward_volume_fraction"] = (vo1 - vo0) / (vi0 - vi1)
            res["outward_volume_frames_s"] = [before[-1][0], fr[-1][0]]
    # the bulge: the rim crest along 91 rays from the defect on the last frame
    res["rim_bulge_near_perimeter"] = None
    if fr and np.isfinite(phi_cl[-1]):
        tk, x, y, h, T = fr[-1]
        ip = mtri.LinearTriInterpolator(mtri.Triangulation(x, y, T), h)
        crest, lr = [], []
        s_r = r_cs - rin[-1] if np.isfinite(rin[-1]) else np.nan
        for psi in np.linspace(0, np.pi, 91):
            rr = np.linspace(0, 3 * max(r_cs * phi_cl[-1], 1e-9), 1500)
            hx = np.ma.filled(ip(r_d + rr * np.cos(psi), rr * np.sin(psi)), np.nan)
            dry = np.where(hx < 1.5 * hstar)[0]
            if not len(dry) or dry[-1] + 1 >= len(rr):
                crest.append(np.nan), lr.append(np.nan)
                continue
            j = dry[-1] + 1
            w = (rr >= rr[j]) & (rr <= rr[j] + r_cs / 4)
            crest.append(np.nanmax(hx[w])), lr.append(np.hypot(r_d + rr[j] * np.cos(psi), rr[j] * np.sin(psi)))
        crest, lr = np.array(crest), np.array(lr)
        ia = np.nanargmin(np.abs(lr - r_cs)) if np.isfinite(lr).any() else None
        bulge = False
        for i in range(1, 90):
            if (np.isfinite(crest[i - 1:i + 2]).all() and crest[i] > crest[i - 1] and crest[i] >= crest[i + 1]
                    and abs(lr[i] - r_cs) <= 0.2 * s_r and ia is not None and crest[i] > 1.02 * crest[ia]):
                bulge = True
        res["rim_bulge_near_perimeter"] = bool(bulge)
        res["rim_crest_last_frame"] = {"psi_rad": np.linspace(0, np.pi, 91).tolist(), "crest_m": crest.tolist(),
                                       "line_r_m": lr.tolist(), "t_s": tk}
    # the figure
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, d, col, mk in (("azimuthal s_a", az, "tab:orange", "s"), ("radial s_r", ra, "tab:blue", "o")):
        if "t_s" not in d:
            continue
        tt, s = np.array(d["t_s"]), np.array(d["s_m"])
        ax[0].plot(tt, s * 1e6, mk, ms=2, color=col, label=name)
        if "early" in d:
            e = d["early"]
            tf = np.linspace(tt[0], tt[-1], 300)
            ax[0].plot(tf, power(tf, e["A"], e["t0_s"], e["zeta"]) * 1e6, "-", color=col, lw=1,
                       label="early fit, zeta = %.3f" % e["zeta"])
            ax[1].plot(d["local"]["t_s"], d["local"]["zeta"], mk, ms=2, color=col, label=name)
    ax[0].axhline(w_d / 2 * 1e6, color="purple", ls="-.", lw=0.8, label="defect radius w_d / 2")
    ax[0].set_xlabel("t [s]"), ax[0].set_ylabel("s [um]"), ax[0].legend(fontsize=7)
    ax[0].set_title("Fig 2.13: the edge spot's line")
    ax[1].axhline(1, color="k", lw=0.5)
    ax[1].set_xlabel("t [s]"), ax[1].set_ylabel("local exponent d ln s / d ln (t - t0)"), ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png + ".tmp.png", dpi=130)
    os.replace(png + ".tmp.png", png)
    # the run's own numbers (its summary.json): what the run cost and where it stands
    sp = os.path.join(run, "summary.json")
    if os.path.exists(sp):
        with open(sp) as fi:
            rs = json.load(fi)
        for k in ("case", "status", "steps", "film_nodes_max", "wall_s", "peak_rss_bytes", "git_revision",
                  "build_revision"):
            res["run_" + k if k in ("case", "status", "steps") else k] = rs.get(k)
    for js in [os.path.join(run, "fig2_13.json")] + ([summary] if summary else []):
        with open(js + ".tmp", "w") as fo:
            json.dump(res, fo, indent=1)
        os.replace(js + ".tmp", js)
    print("fig2_13: %s, %s: zeta_a %s, zeta_r %s, late %s / %s, v_a / v_r %s, spots besides the defect %d, "
          "outward volume fraction %s" % (png, js, res["zeta_azimuthal"], res["zeta_radial"],
                                           res["zeta_azimuthal_late"], res["zeta_radial_late"],
                                           res["v_azimuthal_over_radial"], res["spots_besides_defect"],
                                           res["outward_volume_fraction"]))
    return 0


if __name__ == "__main__":
    if len(sys.argv) >= 2 and sys.argv[1] == "--selftest":
        sys.exit(selftest())
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else os.path.join(sys.argv[1], "fig2_13.png"),
                  sys.argv[3] if len(sys.argv) > 3 else None))
