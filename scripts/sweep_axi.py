"""sweep_axi.py -- the axisymmetric dewetting studies of thesis ch. 2 and 3,
run by scripts/sweep.py (list / order / case / collect): fig2_10, fig2_11,
fig3_11, fig3_12, fig2_14.  Each sweep is a base case with some keys
overridden per case; the collectors read the runs' summary.json and run.h5
and write the sweep's summary (our numbers next to the thesis's) and PNG.
The readings of the thesis are in the *_DOC strings, copied into each
summary under "choices"."""
import math
import os

import numpy as np

BASES = {"fig2_10": "fig2_9", "fig2_11": "fig2_11_base", "fig3_11": "fig3_12_base",
         "fig3_12": "fig3_12_base", "fig2_14": "fig2_14_base"}
MESH_KEYS = {"geometry", "mesh", ("substrate", "H_sub"), ("substrate", "R_sub")}

# ---------------------------------------------------------------- fig2_10
NM = [(3, 2), (4, 3), (5, 4)]
# The contact line's cohesive zone (where Pi acts, l ~ E* |S| / Pi_max^2, the
# Maugis-Dugdale length) is ~80 nm for (3, 2), ~18 nm for (4, 3), ~8 nm for
# (5, 4): dr_cl follows it.  Measured, t_d -> r_cl = 20 um of (4, 3) changes
# by -12% from 0.05 to 0.025 um, -0.5% to 0.0125 um, +0.06% to 0.00625 um;
# t_d -> r_cl = 15 um of (5, 4) by -18% from 0.025 to 0.0125 um and -3.3%
# to 0.00625 um.
# (3, 2) is fig2_9 itself: co-moving nodes at the spacing derived from its
# cohesive zone (l/2 = 40 nm; the halved run sets cl_resolution = 0.25).
# (4, 3) and (5, 4) stay on fixed nodes at these spacings: on moving nodes
# their rims dry early and their lines' patterns cost more steps than the
# lattice (README, "The co-moving contact line").
DR_CL_UM = {(3, 2): None, (4, 3): 0.025, (5, 4): 0.00625}
# The fine (4, 3) and (5, 4) grids are affordable only in narrow windows: a
# 1 um half-width round each contact line (instead of 3 um) and a
# nucleation watch only where the wet film is thinner than 3 h* (instead of
# 10 h*, which covers the whole ~45 nm contact film of these runs).  (4, 3)
# at 0.05 um: 2.967 s from t_d to 20 um with these windows, 2.983 s with the
# wide ones (-0.5%), 60x faster.  (3, 2) keeps fig2_9's windows.
WINDOWS = {(4, 3): ("1 um", "3"), (5, 4): ("1 um", "3")}
GRID_TOL = 0.03  # the dewetting issue's grid check: within 3% on halving dr_cl
# the halved-spacing runs stop at r_cl = 50 um; (5, 4)'s at 15 um: at
# 3 nm it advanced ~0.5 um a minute on a shared core
R_GRID_UM = {(3, 2): 50, (4, 3): 50, (5, 4): 15}
FIG2_10_DOC = """fig2_10: the fig2_9 case for (n, m) = (3, 2), (4, 3), (5, 4), each also
with the contact-line spacing dr_cl halved up to r_cl = 50 um (15 um for
(5, 4), whose halved spacing is 3 nm; the grid check: the time from t_d to
that r_cl may change by less than 3%%).  (3, 2) is fig2_9 on co-moving nodes
at the spacing derived from its cohesive zone (l/2 = 40 nm, halved:
cl_resolution = 0.25); (4, 3) and (5, 4) run on fixed nodes
(motion = fixed), where their rims' events cost fewer steps.
dr_cl follows the cohesive zone of the contact line, which shrinks with n
and m; (4, 3) and (5, 4) use fine windows of half-width 1 um round the
contact lines and a nucleation watch where h < 3 h* ([film] cl_window,
thin_window), (3, 2) fig2_9's derived 25 l = 2 um and 10 h*.  r_cl/r_cs is compared with Eq. 2.2 in the run's
own time, (t - t_d)/(t_cs - t_d) = I(x; kappa)/I(1; kappa), with kappa of
Eq. 2.3 evaluated with h = <h>_crit and the run's r_cs: no fitted
parameter.  rms_dev_eq2_2 is the RMS of r_cl/r_cs minus that curve over
0.1 < r_cl/r_cs < 0.9 (the figure's horizontal axis is (t - t_d)/(t_cs -
t_d); the thesis plots t/t_cs).  Spacings dr_cl [um]: %s."""

# ---------------------------------------------------------------- fig2_11
Y_MPA = [0.5, 0.7, 1.0, 1.365, 2.0, 2.73]
S_MNM = [1.25, 1.75, 2.5, 3.5, 5.0]
Y0, S0 = 1.365, 2.5
FIG2_11_DOC = """fig2_11: the fig2_9 case (50 nm defect, lc_fine = 2 um: v_cl moves by
0.1%% from lc_fine = 1 um) run until r_cl = 28 um, for Y = %s MPa at
|S| = 2.5 mN/m and |S| = %s mN/m at Y = 1.365 MPa.  v_cl at r0 = 25 um is
the slope of r_cl(t) over r0 +- 10%%.  exponent_Y and exponent_S are power-law
fits of v_cl itself (Eq. 2.27 predicts -1/2 and 3/2; thesis -0.505 and 1.508);
the _adjusted exponents fit v_cl <h>_crit^(1/3), the "h^(1/3) adjustment"
of 2.5.1 (Eq. 2.24 predicts -2/3 and 5/3).  <h>_crit = 2 r_cs^-2 int_0^r_cs
h r dr at the last step before the dry spot; x = (w_d |S| / Y)^(1/2) with
the defect's half-width w_d = 5 um (2.5.1).  E_crit is the slope of the
linear fit <h>_crit = E_crit x + c (with its intercept c: the defect's own
depth is an offset the thesis's Eq. 2.26 does not have); E_crit_origin is
the fit through the origin."""

# ---------------------------------------------------------------- fig3_12
A_NM = [0, 10, 20, 35, 50]
LAM_UM = [2.0, 3.0, 6.0]
FIG3_12_DOC = """fig3_12: the fig2_9 case (lc_fine = 2 um) with |S| = 8 mN/m (chapter 3's
measured S = -8 +- 2 mN/m, Eq. 3.2; fig2_9 has 2.5) and the substrate profile
z = A sin(2 pi (r - r_start) / lambda) on r_start = 30 um ... r_start + 4 lambda
(thesis 3.6.1 leaves r_start, the number of periods and its sign open);
the contact lines on co-moving nodes at dr_cl = l/2 = 12.5 nm (the cohesive
zone l is 25 nm at 8 mN/m; the moving nodes see the pattern at their own
positions), [roughness] dr = lambda / 40 over the rest of the pattern (40
nodes a wavelength: 0.05 / 0.075 / 0.15 um at lambda = 2 / 3 / 6 um).
v_avg = 2 lambda / (time from r_start + lambda to r_start + 3 lambda): two
wavelengths after the first.  A = 0 is the flat reference over the same
radii.  Over the pattern a dry spot nucleated within one wavelength ahead of
the line joins it (the line "advances by nucleating a secondary dry spot");
liquid entrapment = wet islands left between the joined dry regions at the
end of the run.  Per run: hops = jumps of r_cl by more than lambda / 4 in one
step inside the v_avg window (the line advancing by a secondary dry spot),
longest_pin_s = the longest time the line stayed within lambda / 4 of one
radius there, v_avg_over_flat = v_avg / v_avg of the A = 0 run of the same
lambda.  With fig2_9's |S| = 2.5 mN/m the line already hops at A = 20 nm,
lambda = 2 um, and once it hops the wait for the next apex shortens as A
grows (v_avg 4.36 / 1.82 / 2.58 um/s at A = 0 / 20 / 50 nm, not monotonic)."""
def fig3_12_dr(lam_um):
    """[roughness] dr of a fig3_12 run: 40 nodes a wavelength"""
    return lam_um / 40


FIG3_11 = {"A50_l2p86": (50, 2.86, "10 ms"), "A20_l1p144": (20, 1.144, "1 ms")}
FIG3_11_DOC = """fig3_11: A = 50 nm, lambda = 2.86 um and A = 20 nm, lambda = 1.144 um (the
same A / lambda, thesis Fig 3.11), dr_cl = 0.05 um; full-resolution profiles
every 10 ms and 1 ms once the line is within a wavelength of the pattern.
The elastomer-liquid interface is z_e = z_s + h."""

# ---------------------------------------------------------------- fig2_14
FIG2_14_DOC = """fig2_14: the squeeze film of cases/fig2_14_base.case (S_Pi = 0) with a
rigid substrate and with a soft one (an elastomer layer of thickness H_sub
on a rigid support, the lens's material).  Both supports move by the same
b(t) (Eq. 2.29); the forces are compared at equal support displacement, at
the end of the run (t = 20 s, key force_ratio_rigid_over_soft) and at
t = 1 s.  h(0, t) exponents are fitted over 2 s < t < 20 s."""


def tag(x):
    return ("%g" % x).replace(".", "p").replace("+", "")


def cases(sweep):
    out = {}
    if sweep == "fig2_10":
        # the longest run first: make -j starts the cases in this order, and
        # (5,4) alone takes ~45 min (the rest ~30 min on the other core)
        for (n, m) in reversed(NM):
            for fine in (0, 1):
                o = {("disjoining", "n"): "%d" % n, ("disjoining", "m"): "%d" % m,
                     ("output", "getdp_checks"): "0"}
                if DR_CL_UM[(n, m)] is None:  # fig2_9's co-moving nodes, derived spacing
                    if fine:
                        o[("film", "cl_resolution")] = "0.25"
                else:
                    o[("film", "motion")], o[("solver", "pc_keep_its")] = "fixed", "0"
                    o[("film", "dr_cl")] = "%g um" % (DR_CL_UM[(n, m)] / (2 if fine else 1))
                if (n, m) in WINDOWS:
                    o[("film", "cl_window")], o[("film", "thin_window")] = WINDOWS[(n, m)]
                if fine and (n, m) == (5, 4):
                    # at 3 nm cells under the approaching 0.7 um film the flux
                    # rows carry terms of ~1e12: Newton stalled at |F| ~ 3e-3
                    # (their rounding) and the run stopped at t = 0.27 s; it
                    # ends there when the update is below 1e-10 of the state
                    o[("solver", "snes_stol")] = "1e-10"
                if fine:
                    o[("output", "stop")] = "r_stop"
                    o[("output", "r_stop")] = "%g um" % R_GRID_UM[(n, m)]
                out["nm%d%d%s" % (n, m, "_fine" if fine else "")] = o
    elif sweep == "fig2_11":
        for y in Y_MPA:
            out["base" if y == Y0 else "Y_%s" % tag(y)] = {("material", "Y"): "%g MPa" % y}
        for sv in S_MNM:
            if sv != S0:
                out["S_%s" % tag(sv)] = {("disjoining", "S"): "%g mN/m" % sv}
    elif sweep == "fig3_12":
        for lam in LAM_UM:
            for a in A_NM:
                out["A%s_l%s" % (tag(a), tag(lam))] = {("roughness", "A"): "%g nm" % a,
                                                      ("roughness", "lambda"): "%g um" % lam,
                                                      ("roughness", "dr"): "%g um" % fig3_12_dr(lam)}
    elif sweep == "fig3_11":
        for name, (a, lam, dt) in FIG3_11.items():
            out[name] = {("roughness", "A"): "%g nm" % a, ("roughness", "lambda"): "%g um" % lam,
                         ("film", "dr_cl"): "0.05 um", ("film", "motion"): "fixed",
                         ("solver", "pc_keep_its"): "0", ("output", "profile_dt"): dt}
    elif sweep == "fig2_14":
        out["rigid"] = {("substrate", "model"): "rigid"}
        out["soft"] = {("substrate", "model"): "elastic"}
    else:
        raise KeyError(sweep)
    return out


def run_h5(res, name):
    import h5py
    return h5py.File(os.path.join(res[name]["_dir"], "run.h5"), "r")


def time_at(res, name, x):
    """first time r_cl reaches x (linear between steps)"""
    with run_h5(res, name) as f:
        t, r = f["series/t"][:], f["series/r_cl"][:]
    ok = ~np.isnan(r)
    t, r = t[ok], r[ok]
    i = int(np.argmax(r >= x))
    if r[i] < x:
        return float("nan")
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (t[i] - t[i - 1]) * (x - r[i - 1]) / (r[i] - r[i - 1]))


def num(v):
    return float("nan") if v is None else float(v)


def powfit(x, y):
    """exponent b and R^2 of y = a x^b (least squares in logs)"""
    lx, ly = np.log(np.asarray(x, float)), np.log(np.asarray(y, float))
    b, a = np.polyfit(lx, ly, 1)
    r2 = 1 - np.sum((a + b * lx - ly) ** 2) / np.sum((ly - ly.mean()) ** 2)
    return float(b), float(r2)


def linfit(x, y):
    """slope, intercept, R^2 of y = s x + c"""
    x, y = np.asarray(x, float), np.asarray(y, float)
    s, c = np.polyfit(x, y, 1)
    r2 = 1 - np.sum((s * x + c - y) ** 2) / np.sum((y - y.mean()) ** 2)
    return float(s), float(c), float(r2)


def rel(ours, thesis):
    return (ours - thesis) / abs(thesis)


# ---------------------------------------------------------------- collectors
def collect_fig2_10(res, plt):
    rms, grid, kap = {}, {}, {}
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    for (n, m) in NM:
        k, kf = "nm%d%d" % (n, m), "nm%d%d_fine" % (n, m)
        s, sf = res[k], res[kf]
        key = "%d,%d" % (n, m)
        rms[key] = s.get("rms_dev_eq2_2")
        kap[key] = s.get("eq2_3_kappa")
        rg = R_GRID_UM[(n, m)] * 1e-6
        d0 = time_at(res, k, rg) - num(s["t_d_s"])
        d1 = time_at(res, kf, rg) - num(sf["t_d_s"])
        grid[key] = {"dr_cl_m": num(s.get("dr_cl_m")), "motion": s.get("motion"), "r_cl_m": rg, "t_to_r_cl_minus_td_s": d0,
                     "t_to_r_cl_minus_td_half_dr_cl_s": d1, "rel_change": rel(d1, d0),
                     "converged": bool(abs(rel(d1, d0)) < GRID_TOL)}
        with run_h5(res, k) as f:
            t, rcl = f["series/t"][:], f["series/r_cl"][:]
            # Eq. 2.2 with the run's kappa of Eq. 2.3, as the run evaluated it (csrc: dewet_write_eq2_2)
            sc, xs = f["eq2_2/t_scaled_eq2_3"][:], f["eq2_2/x"][:]
        td, tcs, rcs = num(s["t_d_s"]), num(s["t_cs_s"]), num(s["r_cs_m"])
        sel = (t > td) & ~np.isnan(rcl)
        line, = ax[0].plot((t[sel] - td) / (tcs - td), rcl[sel] / rcs, label="(n, m) = (%d, %d)" % (n, m))
        ax[0].plot(sc, xs, ":", color=line.get_color(), lw=1)
        ax[1].plot(t[sel] / tcs, rcl[sel] * 1e6, color=line.get_color(), label="(%d, %d)" % (n, m))
    s1 = np.linspace(0, 1, 101)
    ax[0].plot(s1, s1 ** 0.75, "k-.", lw=1, label="Eq. 2.1")
    ax[0].plot([], [], "k:", lw=1, label="Eq. 2.2 (kappa of Eq. 2.3, per run)")
    ax[0].set_xlabel("(t - t_d) / (t_cs - t_d)")
    ax[0].set_ylabel("r_cl / r_cs")
    ax[0].set_xlim(0, 1.05)
    ax[0].set_ylim(0, 1.05)
    ax[0].legend(fontsize=7)
    ax[1].set_xlabel("t / t_cs")
    ax[1].set_ylabel("r_cl [um]")
    ax[1].legend(fontsize=7)
    fig.suptitle("Fig 2.10: contact line position for several (n, m)")
    vals = [num(rms[k]) for k in ("3,2", "4,3", "5,4")]
    summary = {"rms_dev_eq2_2": rms, "eq2_3_kappa": kap, "grid_check": grid,
               "rms_dev_decreases": bool(vals[0] > vals[1] > vals[2]),
               "thesis": {"statement": "(4, 3) and (5, 4) converge towards Eq. 2.2; (3, 2) differs significantly"},
               "choices": FIG2_10_DOC % ", ".join("(%d,%d): %s" % (n, m, "l/2, co-moving" if DR_CL_UM[(n, m)] is None
                                                             else "%g" % DR_CL_UM[(n, m)]) for n, m in NM)}
    return summary, fig


def collect_fig2_11(res, plt):
    ynames = ["base" if y == Y0 else "Y_%s" % tag(y) for y in Y_MPA]
    snames = ["base" if sv == S0 else "S_%s" % tag(sv) for sv in S_MNM]
    v = lambda n: num(res[n]["v_cl_r0_m_per_s"])
    hc = lambda n: num(res[n]["h_crit_avg_m"])
    Ys = [y * 1e6 for y in Y_MPA]
    Ss = [sv * 1e-3 for sv in S_MNM]
    eY, r2Y = powfit(Ys, [v(n) for n in ynames])
    eS, r2S = powfit(Ss, [v(n) for n in snames])
    eYa, _ = powfit(Ys, [v(n) * hc(n) ** (1 / 3) for n in ynames])
    eSa, _ = powfit(Ss, [v(n) * hc(n) ** (1 / 3) for n in snames])
    w_half = 5e-6
    pts = {}
    for n, y in zip(ynames, Ys):
        pts[n] = (math.sqrt(w_half * S0 * 1e-3 / y), hc(n))
    for n, sv in zip(snames, Ss):
        pts[n] = (math.sqrt(w_half * sv / (Y0 * 1e6)), hc(n))
    xs = [p[0] for p in pts.values()]
    hs = [p[1] for p in pts.values()]
    E, c, r2 = linfit(xs, hs)
    E0 = float(np.dot(xs, hs) / np.dot(xs, xs))
    fig, ax = plt.subplots(2, 2, figsize=(10, 8))
    for n, sv in zip(snames, S_MNM):
        with run_h5(res, n) as f:
            r, H, rcl = f["r"][:], f["h"][:], f["series/r_cl"][:]
        i = int(np.nanargmin(np.abs(rcl - 25e-6)))
        ax[0, 0].plot(r * 1e6, H[i] * 1e9, label="|S| = %g mN/m" % sv)
    ax[0, 0].set_xlim(0, 300)
    ax[0, 0].set_ylim(0, 300)
    ax[0, 0].set_xlabel("r [um]")
    ax[0, 0].set_ylabel("h [nm] at r_cl = 25 um")
    ax[0, 0].legend(fontsize=7)
    ax[0, 1].plot(np.array(xs) * 1e9, np.array(hs) * 1e9, "o")
    xx = np.linspace(0, max(xs) * 1.1, 10)
    ax[0, 1].plot(xx * 1e9, (E * xx + c) * 1e9, "-", label="fit: %.3g x + %.3g nm (R^2 %.4f)" % (E, c * 1e9, r2))
    ax[0, 1].set_xlabel("(w_d |S| / Y)^(1/2) [nm]")
    ax[0, 1].set_ylabel("<h>_crit [nm]")
    ax[0, 1].legend(fontsize=7)
    ax[1, 0].loglog(Y_MPA, [v(n) * 1e6 for n in ynames], "o-", label="exponent %.3f (thesis -0.505)" % eY)
    ax[1, 0].set_xlabel("Y [MPa]")
    ax[1, 0].set_ylabel("v_cl(r0) [um/s]")
    ax[1, 0].legend(fontsize=7)
    ax[1, 1].loglog(S_MNM, [v(n) * 1e6 for n in snames], "s-", label="exponent %.3f (thesis 1.508)" % eS)
    ax[1, 1].set_xlabel("|S| [mN/m]")
    ax[1, 1].set_ylabel("v_cl(r0) [um/s]")
    ax[1, 1].legend(fontsize=7)
    fig.suptitle("Fig 2.11: film at r_cl = r0, <h>_crit against Eq. 2.26, v_cl(r0) against Y and |S|")
    summary = {"exponent_Y": eY, "exponent_Y_r2": r2Y, "exponent_S": eS, "exponent_S_r2": r2S,
               "exponent_Y_adjusted": eYa, "exponent_S_adjusted": eSa,
               "E_crit": E, "E_crit_intercept_m": c, "E_crit_r2": r2, "E_crit_origin": E0,
               "v_cl_r0_m_per_s": {n: v(n) for n in res}, "h_crit_avg_m": {n: hc(n) for n in res},
               "thesis": {"exponent_Y": -0.505, "exponent_S": 1.508, "E_crit": 18.9},
               "rel_diff": {"exponent_Y": rel(eY, -0.505), "exponent_S": rel(eS, 1.508), "E_crit": rel(E, 18.9)},
               "eq2_27": {"exponent_Y": -0.5, "exponent_S": 1.5},
               "eq2_24": {"exponent_Y_adjusted": -2 / 3, "exponent_S_adjusted": 5 / 3},
               "choices": FIG2_11_DOC % (", ".join("%g" % y for y in Y_MPA), ", ".join("%g" % s for s in S_MNM))}
    return summary, fig


def hops(res, name):
    """how the line crossed the v_avg window [r_start + lambda, r_start + 3 lambda]:
    the jumps of r_cl by more than lambda / 4 in one step at more than 10 times
    the line's mean speed over the window (a secondary dry spot ahead joining
    it: the line's outer edge jumps to the spot's; the speed condition keeps a
    long step of a moving line from counting, as co-moving nodes take: the
    flat A = 0, lambda = 2 um run advanced 0.5 um in one step) and the longest
    time the line stayed within lambda / 4 of one radius there (a pinned line)"""
    with run_h5(res, name) as f:
        t, r = f["series/t"][:], f["series/r_cl"][:]
        rs = float(f["parameters"].attrs["roughness.r_start"])
        lam = float(f["parameters"].attrs["roughness.lambda"])
    lo, hi = rs + lam, rs + 3 * lam
    ok = np.isfinite(r)
    t, r = t[ok], r[ok]
    win = (r >= lo) & (r <= hi)
    dr, dt = np.diff(r), np.diff(t)
    iw = np.flatnonzero(win)
    v_mean = (r[iw[-1]] - r[iw[0]]) / (t[iw[-1]] - t[iw[0]]) if len(iw) > 1 and t[iw[-1]] > t[iw[0]] else 0.0
    n_hops = int(np.sum((dr > lam / 4) & (dr > 10 * v_mean * dt) & win[1:]))
    pin, i0 = 0.0, None
    for i in np.flatnonzero(win):
        if i0 is None or r[i] - r[i0] > lam / 4:
            i0 = i
        pin = max(pin, t[i] - t[i0])
    return n_hops, pin


def collect_fig3_12(res, plt):
    runs = []
    for lam in LAM_UM:
        for a in A_NM:
            n = "A%s_l%s" % (tag(a), tag(lam))
            s = res[n]
            nh, pin = hops(res, n)
            runs.append({"case": n, "A_m": a * 1e-9, "lambda_m": lam * 1e-6,
                         "v_avg_m_per_s": s.get("v_avg_m_per_s"), "entrapped": bool(s.get("entrapped")),
                         "islands_max": s.get("islands_max"), "status": s.get("status"),
                         "hops": nh, "longest_pin_s": pin})
    for r in runs:  # against the flat reference over the same radii
        flat = [f for f in runs if f["A_m"] == 0 and f["lambda_m"] == r["lambda_m"]]
        r["v_avg_over_flat"] = (num(r["v_avg_m_per_s"]) / num(flat[0]["v_avg_m_per_s"])
                                if flat and flat[0]["v_avg_m_per_s"] else None)
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    falls, rises = True, True
    for lam in LAM_UM:
        rr = [r for r in runs if r["lambda_m"] == lam * 1e-6]
        A = [r["A_m"] * 1e9 for r in rr]
        V = [num(r["v_avg_m_per_s"]) * 1e6 for r in rr]
        line, = ax.plot(A, V, "-", label="lambda = %g um" % lam)
        for a, vv, r in zip(A, V, rr):
            ax.plot(a, vv, "o", color=line.get_color(), mfc=line.get_color() if r["entrapped"] else "white")
        falls = falls and all(V[i + 1] < V[i] for i in range(len(V) - 1) if not math.isnan(V[i + 1]))
    for a in A_NM[1:]:
        V = [num(r["v_avg_m_per_s"]) for r in runs if r["A_m"] == a * 1e-9]
        rises = rises and all(V[i + 1] > V[i] for i in range(len(V) - 1))
    ax.plot([], [], "ko", label="entrapment (filled)")
    ax.set_xlabel("A [nm]")
    ax.set_ylabel("v_avg [um/s]")
    ax.set_yscale("log")
    ax.legend(fontsize=7)
    ax.set_title("Fig 3.12: contact line speed over a sinusoidal substrate")
    summary = {"runs": runs, "v_avg_falls_with_A": bool(falls), "v_avg_rises_with_lambda": bool(rises),
               "entrapped_runs": [r["case"] for r in runs if r["entrapped"]],
               "hopping_runs": [r["case"] for r in runs if r["hops"] > 0],
               "thesis": {"statement": "v_avg falls strongly with A, faster for small lambda; filled = entrapment"},
               "choices": FIG3_12_DOC}
    return summary, fig


def collect_fig3_11(res, plt):
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    out = {}
    for n, (a, lam, dt) in FIG3_11.items():
        A, L = a * 1e-9, lam * 1e-6
        with run_h5(res, n) as f:
            rs = f["parameters"].attrs["roughness.r_start"]
            per = int(f["parameters"].attrs["roughness.periods"])
            keys = sorted(f["profiles"].keys()) if "profiles" in f else []
            prof = [(f["profiles"][k].attrs["t"], f["profiles"][k]["r"][:], f["profiles"][k]["h"][:]) for k in keys]
        zs = lambda r: np.where((r >= rs) & (r <= rs + per * L), A * np.sin(2 * np.pi * (r - rs) / L), 0)
        if prof:
            t, r, h = prof[len(prof) // 2]
            line, = ax[0].plot((r - rs) * 1e6, (zs(r) + h) * 1e9, label="A = %g nm, lambda = %g um: z_e, t = %.3f s" % (a, lam, t))
            ax[0].plot((r - rs) * 1e6, zs(r) * 1e9, "-.", color=line.get_color(), lw=1)
            for t, r, h in prof[:: max(1, len(prof) // 12)]:
                ax[1].plot((r - rs) / L, (zs(r) + h) / A, color=line.get_color(), lw=0.6,
                           ls="-" if a == 50 else "--")
        out[n] = {"profiles": len(prof), "profile_dt": dt, "entrapped": bool(res[n].get("entrapped")),
                  "v_avg_m_per_s": res[n].get("v_avg_m_per_s")}
    ax[0].set_xlim(-5, 15)
    ax[0].set_ylim(-60, 200)
    ax[0].set_xlabel("r - r_start [um]")
    ax[0].set_ylabel("z [nm]")
    ax[0].legend(fontsize=6)
    ax[1].set_xlim(-1, 4)
    ax[1].set_ylim(-1.5, 6)
    ax[1].set_xlabel("(r - r_start) / lambda")
    ax[1].set_ylabel("z_e / A")
    fig.suptitle("Fig 3.11: interface profiles over a sinusoidal substrate (dash-dot: substrate)")
    return {"runs": out, "choices": FIG3_11_DOC,
            "thesis": {"statement": "A = 20 nm moves continuously; A = 50 nm pins on the descending slope and entraps liquid"}}, fig


def collect_fig2_14(res, plt):
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    data = {}
    for n, ls in (("rigid", "--"), ("soft", "-")):
        with run_h5(res, n) as f:
            r, t, H = f["r"][:], f["series/t"][:], f["h"][:]
            F, h0 = f["series/force"][:], f["series/h_axis"][:]
            U = f["u_substrate"][:] if "u_substrate" in f else np.zeros_like(H)
            R = f["parameters"].attrs["geometry.R_L"]
            b0, b1, tc = (f["parameters"].attrs["kinematics." + k] for k in ("b0", "b1", "t_c"))
        i1 = int(np.argmin(abs(t - 1.0)))
        zs = -U[i1]
        ze = zs + H[i1]
        line, = ax[0].plot(r * 1e6, ze * 1e6, ls, label="%s: elastomer-liquid" % n)
        ax[0].plot(r * 1e6, zs * 1e6, ls, color=line.get_color(), lw=0.8, alpha=0.7)
        for tt in (0.5, 1, 2, 5, 10, 20):
            i = int(np.argmin(abs(t - tt)))
            ax[1].plot(r * 1e6, H[i] * 1e9, ls, color=line.get_color(), lw=0.8)
        sel = (t > 2) & (t <= 20.0001)
        e, r2 = powfit(t[sel], h0[sel])
        data[n] = {"F_end_N": float(F[-1]), "F_1s_N": float(F[i1]), "h0_exponent_2_20s": e,
                   "h0_exponent_r2": r2, "h_axis_end_m": float(h0[-1]), "h_min_end_m": float(H[-1][r < 400e-6].min()),
                   "uniformity_h_axis_over_h_min_end": float(h0[-1] / H[-1][r < 400e-6].min())}
    ax[0].set_xlim(0, 600)
    ax[0].set_xlabel("r [um]")
    ax[0].set_ylabel("z [um] at t = 1 s (thin: substrate surface)")
    ax[0].legend(fontsize=7)
    ax[1].set_xlim(0, 450)
    ax[1].set_ylim(0, 6000)
    ax[1].set_xlabel("r [um]")
    ax[1].set_ylabel("h [nm] at t = 0.5, 1, 2, 5, 10, 20 s")
    fig.suptitle("Fig 2.14: rigid (dashed) and soft (solid) substrate, S_Pi = 0")
    ratio = data["rigid"]["F_end_N"] / data["soft"]["F_end_N"]
    summary = {"force_ratio_rigid_over_soft": ratio,
               "force_ratio_rigid_over_soft_1s": data["rigid"]["F_1s_N"] / data["soft"]["F_1s_N"],
               "H_sub_m": res["soft"].get("H_sub_m"), "runs": data,
               "thesis": {"force_ratio_rigid_over_soft": 1.19, "h0_exponent": -0.5},
               "rel_diff": {"force_ratio_rigid_over_soft": rel(ratio, 1.19)},
               "soft_more_uniform": bool(data["soft"]["uniformity_h_axis_over_h_min_end"]
                                         < data["rigid"]["uniformity_h_axis_over_h_min_end"]),
               "choices": FIG2_14_DOC}
    return summary, fig


COLLECT = {"fig2_10": collect_fig2_10, "fig2_11": collect_fig2_11, "fig3_12": collect_fig3_12,
           "fig3_11": collect_fig3_11, "fig2_14": collect_fig2_14}
