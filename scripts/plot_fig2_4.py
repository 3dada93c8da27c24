#!/usr/bin/python3
"""plot_fig2_4.py RUN_DIR [PNG] -- thesis Fig 2.4 from a dewetting_3d run with
the defect off the axis (cases/fig2_4.case): the contact line's inward and
outward positions along the diameter through the nucleation centre, and
their fits to Eq. 2.1 and Eq. 2.2 as the thesis fits its experiment.

From RUN_DIR/run.h5 (series t, r_cl_in, r_cl_out; parameters r_d, w_d,
R_L, b1) it writes

  RUN_DIR/fig2_4.json  per direction (inward, outward): the fit of Eq. 2.1,
      s = A (t - t0)^(3/4) with A and t0 free over w_d / 2 <= s <= r_cs / 3,
      and of Eq. 2.2, t - t0 = tau I(s / r_cs; kappa) with tau, kappa and t0
      free over s >= w_d / 2 (I the integral of Eq. 2.2), their parameters
      and RMS residuals in s, and the points used;
  PNG (default RUN_DIR/fig2_4.png)  r_in(t) and r_out(t) with both fits.

s is the displacement from the defect (r_d - r_in, r_out - r_d); r_cs the
contact spot's radius, read as the Hertz radius of the final indentation,
(R_L |b1|)^(1/2) (250 um for fig2_9's lens).  The choices are the case
file's (cases/fig2_4.case).  Run with /usr/bin/python3 (Debian's numpy,
scipy, matplotlib, h5py)."""
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.integrate import quad  # noqa: E402
from scipy.optimize import curve_fit  # noqa: E402


def param(f, key):
    v = f["parameters"].attrs[key]
    return v.decode() if isinstance(v, bytes) else float(v)


def eq2_2_integral(x, kappa):
    """Eq. 2.2's I(x; kappa) = int_0^x xi^(1/3) / (1 + kappa xi^2 (1 - xi^2)^(-1/2)) dxi"""
    x = min(max(x, 0.0), 1.0 - 1e-12)
    return quad(lambda xi: xi ** (1 / 3) / (1 + kappa * xi * xi / np.sqrt(1 - xi * xi)), 0, x)[0]


def fit_direction(t, s, w_d, r_cs):
    out = {"points": int(len(s))}
    early = (s >= w_d / 2) & (s <= r_cs / 3)
    if early.sum() >= 4:
        t0g = t[early][0] - 1e-3 * (t[early][-1] - t[early][0] + 1e-9)
        f21 = lambda tt, A, t0: A * np.clip(tt - t0, 0, None) ** 0.75  # noqa: E731
        A0 = s[early][-1] / max(t[early][-1] - t0g, 1e-12) ** 0.75
        try:
            p, _ = curve_fit(f21, t[early], s[early], p0=[A0, t0g], maxfev=20000)
            res = s[early] - f21(t[early], *p)
            out["eq2_1"] = {"A_m_per_s34": p[0], "t0_s": p[1], "rms_m": float(np.sqrt(np.mean(res ** 2))),
                            "points": int(early.sum()), "s_max_m": float(s[early].max())}
        except RuntimeError as e:
            out["eq2_1"] = {"error": str(e)}
    ok = s >= w_d / 2
    if ok.sum() >= 5:
        x = s[ok] / r_cs
        tt = t[ok]

        def f22(xv, tau, kappa, t0):
            return t0 + tau * np.array([eq2_2_integral(v, max(kappa, 0.0)) for v in xv])

        tau0 = (tt[-1] - tt[0]) / max(eq2_2_integral(x[-1], 1.0), 1e-12)
        try:
            p, _ = curve_fit(f22, x, tt, p0=[tau0, 1.0, tt[0] - 1e-3], maxfev=4000)
            # residual in s: invert I at each time on a fine table
            xs = np.linspace(0, min(1 - 1e-9, x.max() * 1.5), 400)
            ts = f22(xs, *p)
            s_fit = np.interp(tt, ts, xs) * r_cs
            out["eq2_2"] = {"tau_s": p[0], "kappa": max(p[1], 0.0), "t0_s": p[2],
                            "rms_m": float(np.sqrt(np.mean((s[ok] - s_fit) ** 2))), "points": int(ok.sum())}
        except RuntimeError as e:
            out["eq2_2"] = {"error": str(e)}
    return out


def main():
    run = sys.argv[1]
    png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(run, "fig2_4.png")
    with h5py.File(os.path.join(run, "run.h5"), "r") as f:
        S = f["series"]
        if "r_cl_in" not in S:
            sys.exit("plot_fig2_4.py: %s/run.h5 has no r_cl_in series (a wetad older than the off-axis band)" % run)
        t, rin, rout = S["t"][()], S["r_cl_in"][()], S["r_cl_out"][()]
        r_d, w_d = param(f, "defect.r_d"), param(f, "defect.w_d")
        R_L, b1 = param(f, "geometry.R_L"), param(f, "kinematics.b1")
        rev = f.attrs.get("wetad_git_revision", b"")
        rev = rev.decode() if isinstance(rev, bytes) else str(rev)
    if not r_d > 0:
        sys.exit("plot_fig2_4.py: the defect is on the axis (r_d = 0): no inward and outward line")
    r_cs = np.sqrt(R_L * abs(b1))
    res = {"run": run, "wetad_git_revision": rev, "r_d_m": r_d, "w_d_m": w_d, "r_cs_m": float(r_cs),
           "r_cs_reading": "the Hertz radius of the final indentation, (R_L |b1|)^(1/2)"}
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, r, sign, col in (("inward", rin, -1, "tab:blue"), ("outward", rout, 1, "tab:orange")):
        ok = np.isfinite(r)
        tt, s = t[ok], sign * (r[ok] - r_d)
        fit = fit_direction(tt, s, w_d, r_cs)
        res[name] = fit
        ax[0].plot(tt, r[ok] * 1e6, ".", ms=2, color=col, label="%s, 3-D run" % name)
        ax[1].loglog(np.clip(tt - fit.get("eq2_1", {}).get("t0_s", tt[0]), 1e-9, None), s * 1e6, ".", ms=2,
                     color=col, label=name)
        if "A_m_per_s34" in fit.get("eq2_1", {}):
            e = fit["eq2_1"]
            tf = np.linspace(e["t0_s"], tt[-1], 300)
            sf = e["A_m_per_s34"] * np.clip(tf - e["t0_s"], 0, None) ** 0.75
            ax[0].plot(tf, (r_d + sign * sf) * 1e6, "--", color=col, lw=1, label="Eq. 2.1, %s" % name)
            ax[1].loglog(tf - e["t0_s"] + 1e-12, sf * 1e6, "--", color=col, lw=1)
        if "tau_s" in fit.get("eq2_2", {}):
            e = fit["eq2_2"]
            xs = np.linspace(0, min(1 - 1e-9, s.max() / r_cs * 1.05), 200)
            tf = e["t0_s"] + e["tau_s"] * np.array([eq2_2_integral(v, e["kappa"]) for v in xs])
            ax[0].plot(tf, (r_d + sign * xs * r_cs) * 1e6, "-.", color=col, lw=1,
                       label="Eq. 2.2, %s, kappa = %.3g" % (name, e["kappa"]))
    ax[0].axhline(r_d * 1e6, color="k", lw=0.5)
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("r_cl on phi = 0 [um]")
    ax[0].legend(fontsize=7)
    ax[0].set_title("Fig 2.4: the line along the diameter through the spot")
    ax[1].set_xlabel("t - t0 [s] (Eq. 2.1's t0)")
    ax[1].set_ylabel("s = |r_cl - r_d| [um]")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    tmp = png + ".tmp.png"
    fig.savefig(tmp, dpi=130)
    os.replace(tmp, png)
    js = os.path.join(run, "fig2_4.json")
    with open(js + ".tmp", "w") as fo:
        json.dump(res, fo, indent=1)
    os.replace(js + ".tmp", js)
    print("plot_fig2_4: %s, %s" % (png, js))
    for name in ("inward", "outward"):
        e1, e2 = res[name].get("eq2_1", {}), res[name].get("eq2_2", {})
        print("  %s: Eq. 2.1 A = %s, rms %s um; Eq. 2.2 kappa = %s, tau = %s s, rms %s um" % (
            name, "%.4g" % e1["A_m_per_s34"] if "A_m_per_s34" in e1 else "-",
            "%.3g" % (e1["rms_m"] * 1e6) if "rms_m" in e1 else "-",
            "%.3g" % e2["kappa"] if "kappa" in e2 else "-", "%.4g" % e2["tau_s"] if "tau_s" in e2 else "-",
            "%.3g" % (e2["rms_m"] * 1e6) if "rms_m" in e2 else "-"))


if __name__ == "__main__":
    main()
