#!/usr/bin/python3
"""plot_dewetting.py RUN_DIR OUT.png -- thesis Fig 2.9 style panels of an
axisymmetric dewetting run (results/<case>/run.h5 + summary.json):
(a) h(r) at several times, (b) P(r) and (c) -dP/dr against Hertz for the
contact-spot radius r_cs, (d) r_cl(t - t_d) with the fits of Eqs 2.1 and 2.2.
Run with /usr/bin/python3 (Debian's h5py and matplotlib)."""
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(run_dir, out):
    with h5py.File(os.path.join(run_dir, "run.h5"), "r") as f:
        r, t, H, P = f["r"][:], f["series/t"][:], f["h"][:], f["P"][:]
        rcl = f["series/r_cl"][:]
        # Eq. 2.2 with the fitted kappa, tau, as the run evaluated it (csrc: dewet_write_eq2_2)
        eq22 = (f["eq2_2/x"][:], f["eq2_2/t_fit_s"][:]) if "eq2_2" in f else None
        R = f["parameters"].attrs["geometry.R_L"]
        Es = f.attrs["E_star_Pa"]
        name = f.attrs["case_name"]
        name = name.decode() if isinstance(name, bytes) else name
    s = json.load(open(os.path.join(run_dir, "summary.json")))
    td, rcs = s["t_d_s"], s["r_cs_m"]
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    times = [0.05, 0.15, 0.5, 1, 3, 10]
    if td:
        times += [td * 0.999, td + 0.25 * (t[-1] - td), td + 0.6 * (t[-1] - td), t[-1]]
    times = sorted(x for x in times if x <= t[-1])
    cm = plt.cm.viridis(np.linspace(0, 1, len(times)))
    for c, tt in zip(cm, times):
        i = min(np.searchsorted(t, tt), len(t) - 1)
        ax[0, 0].semilogy(r * 1e6, H[i] * 1e9, color=c, label="t = %.3g s" % t[i])
        ax[0, 1].plot(r * 1e6, P[i] / 1e3, color=c)
        dP = -np.gradient(P[i], r)
        ax[1, 0].plot(r * 1e6, dP / 1e9, color=c)
    if rcs:
        P0 = 2 * rcs * Es / (np.pi * R)
        rr = np.linspace(0, rcs * 0.999, 300)
        ax[0, 1].plot(rr * 1e6, P0 * np.sqrt(1 - (rr / rcs) ** 2) / 1e3, "k--", label="Hertz, a = r_cs")
        ax[1, 0].plot(rr * 1e6, P0 * rr / (rcs**2 * np.sqrt(1 - (rr / rcs) ** 2)) / 1e9, "k--")
        ax[1, 0].set_ylim(0, 5 * P0 / rcs / 1e9)
    ax[0, 0].set(xlabel="r [um]", ylabel="h [nm]", title="(a) film thickness")
    ax[0, 0].legend(fontsize=7)
    ax[0, 1].set(xlabel="r [um]", ylabel="P [kPa]", title="(b) pressure")
    ax[0, 1].legend(fontsize=8)
    ax[1, 0].set(xlabel="r [um]", ylabel="-dP/dr [kPa/um]", title="(c) pressure gradient")
    m = ~np.isnan(rcl) & (t > (td or 0) + 1e-3)  # the first instants after the onset span decades of t - t_d
    a = ax[1, 1]
    if td and m.any():
        tt = t[m] - td
        a.loglog(tt, rcl[m] * 1e6, "o", ms=2, label="simulation")
        if s.get("eq2_1_prefactor_m_per_s34"):
            a.loglog(tt, s["eq2_1_prefactor_m_per_s34"] * tt**0.75 * 1e6, "-.", label="Eq. 2.1 (r ~ t^3/4)")
        if s.get("eq2_2_kappa") and rcs and eq22 is not None:
            k, tau = s["eq2_2_kappa"], s["eq2_2_tau_s"]
            x22, t22 = eq22
            sel = (x22 >= 0.01) & (x22 <= 0.95)
            a.loglog(t22[sel] - td, x22[sel] * rcs * 1e6, "--",
                     label="Eq. 2.2, kappa = %.3g, tau = %.3g s" % (k, tau))
        a.axhline(rcs * 1e6, color="gray", lw=0.8)
    a.set(xlabel="t - t_d [s]", ylabel="r_cl [um]", title="(d) contact line")
    a.legend(fontsize=8)
    fig.suptitle("%s: t_d = %s s, r_cs = %s um" % (name, "%.3g" % td if td else "-",
                                                   "%.4g" % (rcs * 1e6) if rcs else "-"))
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
