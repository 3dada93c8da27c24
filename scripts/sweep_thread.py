"""sweep_thread.py -- thread breakup (thesis 6.1, Fig 6.2; model thread), run
by scripts/sweep.py (list / order / case / collect): fig6_2, the breakup of
threads of three widths, and the grid check of the narrowest.  The
collector writes per width the breakup time, the droplets, the
selected wavelength, the droplets' end aspect ratios, and the fit of
the wavelength against the width (the thesis's open question, L1246:
"Further research could try to determine the scaling of the instability
wavelength with the rim or thread width"); the readings are in FIG6_2_DOC,
copied into the summary under "choices"."""
import os
import subprocess
import sys

import numpy as np

BASES = {"fig6_2": "fig6_2_base"}
MESH_KEYS = {"thread"}  # a thread case makes its own grid: none waits for another

HALF_WIDTHS_UM = [0.5, 0.75, 1.0]
GRID_CHECK_UM = 0.5   # its spacing halved: cl_resolution 0.25 (20 nm, l/4)
FIG6_2_DOC = """fig6_2: cases/fig6_2_base.case (its readings: fig2_9's elastomer as a
half-space under a mean contact pressure of 100 kPa, fig2_9's liquid and
(3, 2) isotherm, h* = 5 nm, |S| = 2.5 mN/m, cohesive zone l = 80 nm, the grid
at l/2 = 40 nm) for threads of half-width w = %s um (widths W = 2w), each in a box of
Lx = 4w across (mirror planes at the axis and at Lx) and Ly = 40w along
(periodic), from the tunnel crack's Griffith cross-section with 2%% rms edge
perturbations of random phase, until every droplet's footprint has an
aspect ratio <= 1.1.  wavelength_m is the selected wavelength: the peak of the
spectrum of the liquid's cross-section along the thread when its largest mode
first reaches 10%% (the onset of the nonlinear stage), refined by the vertex
of the parabola through ln(amplitude) of the peak mode and its neighbours
(the modes start from equal amplitudes).  The wider threads relax for
seconds before they ripple (their modes decay, then grow), so the selection
is that of the whole history, not of one growth rate.  The grid check reruns w = %g um at half the spacing (20 nm,
l/4).  At l (80 nm) the w = 0.5 um wavelength came out 14%% shorter and its
breakup 27%% earlier than at l/2, and the w = 0.75 um thread lattice-pinned
(its edge on a node line); at 2l (160 nm) the thread never breaks (200 s)."""


def tag(x):
    return ("%g" % x).replace(".", "p").replace("+", "")


def case_name(w, fine=False):
    return "w%sum%s" % (tag(w), "_fine" if fine else "")


def cases(sweep):
    if sweep != "fig6_2":
        raise SystemExit("sweep_thread.py: unknown sweep %r" % sweep)
    out = {}
    # the largest first (the grid check at l/4 has as many nodes as the
    # widest thread at l/2): make -j starts the cases in this order
    fine = {}
    for w in reversed(HALF_WIDTHS_UM):
        s = (w / HALF_WIDTHS_UM[0]) ** 2  # the thread's times grow about as w^2
        over = {("thread", "half_width"): "%g um" % w, ("output", "profile_dt"): "%.3g s" % (0.02 * s),
                ("optics", "frame_dt"): "%.3g s" % (0.05 * s), ("optics", "kymo_dt"): "%.3g s" % (0.01 * s)}
        out[case_name(w)] = over
        if w == GRID_CHECK_UM:
            fine[case_name(w, True)] = {**over, ("thread", "cl_resolution"): "0.25"}
    return {**fine, **out}


def num(v):
    return float("nan") if v is None else float(v)


def collect_fig6_2(res, plt):
    widths, rows = [], {}
    for w in HALF_WIDTHS_UM:
        r = res[case_name(w)]
        rows[case_name(w)] = {k: r.get(k) for k in (
            "thread_width_m", "thread_height_m", "breakup_time_s", "n_droplets", "n_droplets_at_breakup",
            "wavelength_m", "wavelength_over_width", "growth_rate_max_per_s", "wavelength_at_breakup_m",
            "drop_spacing_m", "aspect_ratio_max_end", "aspect_ratio_mean_end", "round_time_s",
            "width_over_elastocapillary", "volume_change_rel", "film_nodes", "steps", "wall_s")}
        widths.append(w)
    W = np.array([num(res[case_name(w)]["thread_width_m"]) for w in widths])
    lam = np.array([num(res[case_name(w)]["wavelength_m"]) for w in widths])
    tb = np.array([num(res[case_name(w)]["breakup_time_s"]) for w in widths])
    ok = np.isfinite(lam)
    fit = {}
    if ok.sum() >= 2:
        c = float(np.sum(lam[ok] * W[ok]) / np.sum(W[ok] ** 2))  # lambda = c W through the origin
        resid = lam[ok] - c * W[ok]
        b, _ = np.polyfit(np.log(W[ok]), np.log(lam[ok]), 1)  # lambda = A W^b
        fit = {"wavelength_over_width": c,
               "wavelength_over_width_rms_rel": float(np.sqrt(np.mean((resid / lam[ok]) ** 2))),
               "wavelength_width_exponent": float(b),
               "per_width": [float(x) for x in lam[ok] / W[ok]]}
    okt = np.isfinite(tb)
    tfit = {}
    if okt.sum() >= 2:
        bt, _ = np.polyfit(np.log(W[okt]), np.log(tb[okt]), 1)
        tfit = {"breakup_time_width_exponent": float(bt)}
    g, f = res[case_name(GRID_CHECK_UM)], res[case_name(GRID_CHECK_UM, True)]
    grid = {"spacing_m": [num(g["grid_spacing_m"]), num(f["grid_spacing_m"])],
            "wavelength_m": [num(g["wavelength_m"]), num(f["wavelength_m"])],
            "breakup_time_s": [num(g["breakup_time_s"]), num(f["breakup_time_s"])],
            "wavelength_change": num(f["wavelength_m"]) / num(g["wavelength_m"]) - 1,
            "breakup_time_change": num(f["breakup_time_s"]) / num(g["breakup_time_s"]) - 1}
    summary = {"figure": "thesis Fig 6.2 (6.1): thread breakup, the wavelength against the thread width",
               "choices": FIG6_2_DOC % (", ".join("%g" % w for w in HALF_WIDTHS_UM), GRID_CHECK_UM),
               "widths": rows, "thread_width_m": [float(x) for x in W],
               "breakup_time_s": [float(x) for x in tb], "wavelength_m": [float(x) for x in lam],
               "n_droplets": [num(res[case_name(w)]["n_droplets"]) for w in widths],
               "aspect_ratio_max_end": [num(res[case_name(w)]["aspect_ratio_max_end"]) for w in widths],
               "wavelength_over_width": fit.get("wavelength_over_width", float("nan")),
               "wavelength_fit": fit, "breakup_time_fit": tfit, "grid_check": grid}
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(W * 1e6, lam * 1e6, "o", label="selected wavelength")
    if fit:
        x = np.linspace(0, W.max() * 1.15, 10)
        ax[0].plot(x * 1e6, fit["wavelength_over_width"] * x * 1e6, "k--",
                   label="lambda = %.2f W (exponent %.2f)" % (fit["wavelength_over_width"],
                                                               fit["wavelength_width_exponent"]))
    sp = [num(res[case_name(w)]["drop_spacing_m"]) for w in widths]
    ax[0].plot(W * 1e6, np.array(sp) * 1e6, "s", mfc="none", label="droplet spacing at the end")
    ax[0].plot([g["thread_width_m"] * 1e6], [num(f["wavelength_m"]) * 1e6], "x", color="C3",
               label="grid check (l/4)")
    ax[0].set_xlabel("thread width W [um]")
    ax[0].set_ylabel("wavelength [um]")
    ax[0].set_xlim(0)
    ax[0].set_ylim(0)
    ax[0].legend(fontsize=8)
    ax[1].plot(W * 1e6, tb, "o-")
    ax[1].set_xlabel("thread width W [um]")
    ax[1].set_ylabel("breakup time [s]")
    ax[1].set_title("exponent %.2f" % tfit.get("breakup_time_width_exponent", float("nan")), fontsize=9)
    # the stages of each width (scripts/plot_thread.py)
    here = os.path.dirname(os.path.abspath(__file__))
    for w in widths:
        d = res[case_name(w)]["_dir"]
        subprocess.run([sys.executable, os.path.join(here, "plot_thread.py"), d, os.path.join(d, "thread.png")],
                       check=True)
    return summary, fig


COLLECT = {"fig6_2": collect_fig6_2}
