#!/usr/bin/python3
"""sweep.py -- parameter sweeps of the electroadhesion model (thesis ch. 5).

    sweep.py list SWEEP            the case names of the sweep (for make)
    sweep.py order SWEEP...        "sweep/case:sweep/leader" pairs: a case that
                                   needs the mesh its leader makes (for make)
    sweep.py case SWEEP NAME       write OUT/SWEEP/cases/NAME.case
    sweep.py collect SWEEP         OUT/SWEEP/summary.json and SWEEP.png

OUT is $SWEEP_OUT (default results).  Each case is cases/fig5_base.case with
some keys overridden; `make SWEEP` runs the cases (in parallel under make -j)
and then collects them.  A case file is rewritten only when its text
changes, so editing one sweep does not rerun the others.  Cases that share a
mesh wait for the first of them (the mesh is cached by its geometry).  The
choices where the thesis is silent are written into each summary.
"""
import json
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BASE = os.path.join(ROOT, "cases", "fig5_base.case")
OUT = os.environ.get("SWEEP_OUT") or "results"

# sections and keys whose values change the mesh
MESH_KEYS = {"domain", "layers", "lens", "emesh", ("electrodes", "n_el"), ("electrodes", "a_el"),
             ("electrodes", "b_el")}

FIG5_6_DOC = """fig5_6: F_es against V0 (0.1 - 2.5 kV) for the electrostatic model, constant
air conductivity, and Eq. 5.5 with the (E_c, s_L) pairs below; every point is
its own solve (the linear models too: their slope is measured, not assumed).
Fig 5.6 names E_c = 14.4 MV/m with s_L = 5 um/V (the best fit) and E_c = 3 MV/m
with s_L = 0.1 and 10 um/V; its "variations of E_c" are read as E_c = 1 and
10 MV/m at s_L = 1 um/V (the dashed lines of Fig 5.3 vary E_c at s_L = 1 um/V)."""

FIG5_7_DOC = """fig5_7: F_es at V0 = 2 kV (constant conductivities, Eq. 5.3) against the
lens's bulk conductivity sigma_L (no surface conductivity) and against its
surface conductivity sigma_s (Eq. 5.4).  In the surface model the lens bulk
is a near-insulator, sigma_L = 1e-18 S/m (the thesis does not say; its bulk
must be nonzero for the conduction problem to be well posed).  Both series
are fitted with Eq. 5.9, F = c0 + c1 / (1 + c2 / sigma); lambda = c2(surface)
/ c2(bulk) is the ratio sigma_s / sigma_L at which the two models give the
same force, and the bulk fit's zero crossing is compared with sigma_air."""

FIG5_8_DOC = """fig5_8: F_es at V0 = 2 kV.  (a) constant conductivities, sweeping
sigma_air and sigma_e; (b) electrostatic, sweeping eps_L and eps_e; (c) array
width w_a at fixed n = 16 and a/b = 110/190 (w_a = 2 [b (n - 1) + a], the
stripes' extent; Table 5.1 gives 5.92 mm; the electrode-edge element size is
min(10 um, a/4)) and (d) elastomer thickness h_e, each for the electrostatic
model, constant conductivities and Eq. 5.5 with E_c = 3 MV/m, s_L = 1 um/V.
The h_e series are fitted with F = A exp(-h_e / l) over the three thickest
films (the thesis draws these fits; it prints no numbers)."""

# ---------------------------------------------------------------- fig5_6
V0_KV = [0.1, 0.2, 0.4, 0.8, 1.2, 1.6, 1.8, 2.0, 2.5]
PAIRS = [(14.4, 5.0), (3.0, 0.1), (3.0, 1.0), (3.0, 10.0), (1.0, 1.0), (10.0, 1.0)]
LINEAR = {"es": "electrostatic", "cond": "conduction"}

# ---------------------------------------------------------------- fig5_7
SIG_L = [1e-17, 1e-16, 1e-15, 4e-15, 1e-14, 1e-13, 1e-12, 1e-11, 1e-10, 1e-9]
SIG_S = [1e-21, 1e-20, 1e-19, 1e-18, 1e-17, 1e-16, 1e-15, 1e-14, 1e-13]
SIG_L_SURFACE_MODEL = 1e-18

# ---------------------------------------------------------------- fig5_8
SIG_AIR = [1e-16, 1e-15, 4e-15, 1e-14, 1e-13, 1e-12]
SIG_E = [1e-15, 1e-14, 2.5e-14, 1e-13, 1e-12, 1e-11]
EPS_L = [1, 2, 5, 10, 20]
EPS_E = [1, 2.5, 5, 10, 20]
W_A_MM = [1, 2, 3, 4, 5.92, 8]
H_E_UM = [10, 25, 55, 100, 150, 200]
N_EL, A_OVER_B = 16, 110.0 / 190.0
MODELS3 = {"es": {("conduction", "model"): "electrostatic"},
           "cond": {("conduction", "model"): "conduction"},
           "field": {("conduction", "model"): "field", ("conduction", "E_c"): "3 MV/m",
                     ("conduction", "s_L"): "1 um/V"}}


def tag(x):
    return ("%g" % x).replace(".", "p").replace("+", "")


def electrodes_for_width(w_a):
    """a, b [m] of n stripes spanning w_a = 2 [b (n - 1) + a] at fixed a/b"""
    b = w_a / (2 * (N_EL - 1) + 2 * A_OVER_B)
    return A_OVER_B * b, b


def cases(sweep):
    """ordered {name: {(section, key): value}} of the sweep's cases"""
    out = {}
    if sweep == "fig5_6":
        for m, model in LINEAR.items():
            for v in V0_KV:
                out["%s_V%s" % (m, tag(v))] = {("conduction", "model"): model,
                                               ("electrodes", "V0"): "%g kV" % v}
        for ec, sl in PAIRS:
            for v in V0_KV:
                out["field_Ec%s_sL%s_V%s" % (tag(ec), tag(sl), tag(v))] = {
                    ("conduction", "model"): "field",
                    ("conduction", "E_c"): "%g MV/m" % ec,
                    ("conduction", "s_L"): "%g um/V" % sl,
                    ("electrodes", "V0"): "%g kV" % v,
                }
    elif sweep == "fig5_7":
        for s in SIG_L:
            out["bulk_%s" % tag(s)] = {("conduction", "model"): "conduction",
                                       ("conduction", "sig_L"): "%g S/m" % s}
        for s in SIG_S:
            out["surf_%s" % tag(s)] = {("conduction", "model"): "conduction",
                                       ("conduction", "sig_L"): "%g S/m" % SIG_L_SURFACE_MODEL,
                                       ("conduction", "sig_s"): "%g S" % s}
    elif sweep == "fig5_8":
        cond = {("conduction", "model"): "conduction"}
        es = {("conduction", "model"): "electrostatic"}
        for s in SIG_AIR:
            out["sigair_%s" % tag(s)] = {**cond, **{("conduction", "sig_air"): "%g S/m" % s}}
        for s in SIG_E:
            out["sige_%s" % tag(s)] = {**cond, **{("conduction", "sig_e"): "%g S/m" % s}}
        for e in EPS_L:
            out["epsL_%s" % tag(e)] = {**es, **{("permittivity", "eps_L"): "%g" % e}}
        for e in EPS_E:
            out["epse_%s" % tag(e)] = {**es, **{("permittivity", "eps_e"): "%g" % e}}
        for w in W_A_MM:
            a, b = electrodes_for_width(w * 1e-3)
            geo = {("electrodes", "a_el"): "%.6g um" % (a * 1e6), ("electrodes", "b_el"): "%.6g um" % (b * 1e6),
                   ("emesh", "lc_edge"): "%.4g um" % min(10.0, a * 1e6 / 4)}
            for m, mo in MODELS3.items():
                out["wa_%s_%s" % (tag(w), m)] = {**mo, **geo}
        for h in H_E_UM:
            for m, mo in MODELS3.items():
                out["he_%s_%s" % (tag(h), m)] = {**mo, **{("layers", "h_e"): "%g um" % h}}
    else:
        raise SystemExit("sweep.py: unknown sweep %r" % sweep)
    for o in out.values():
        o[("eoutput", "energy_check")] = "0"
    return out


def base_values():
    """{(section, key): value text} of the base case"""
    vals, section = {}, None
    for raw in open(BASE):
        s = raw.split("#")[0].strip()
        if s.startswith("[") and s.endswith("]"):
            section = s[1:-1]
        elif "=" in s:
            k, v = s.split("=", 1)
            vals[(section, k.strip())] = v.strip()
    return vals


def mesh_key(over, base):
    return tuple(sorted((k, v) for k, v in over.items()
                        if (k in MESH_KEYS or k[0] in MESH_KEYS) and base.get(k) != v))


def order(sweeps):
    """case -> the first case of its sweep with the same mesh"""
    pairs, base = [], base_values()
    for s in sweeps:
        first = {}
        for name, over in cases(s).items():
            k = mesh_key(over, base)
            if k in first:
                pairs.append("%s/%s:%s" % (s, name, first[k]))
            else:
                first[k] = "%s/%s" % (s, name)
    return pairs


def case_text(sweep, name):
    over = dict(cases(sweep)[name])
    lines, section, seen = [], None, set()
    for raw in open(BASE):
        s = raw.strip()
        if s.startswith("[") and s.endswith("]"):
            # keys of the previous section that it did not hold yet
            for (sec, key), val in over.items():
                if sec == section and (sec, key) not in seen:
                    lines.append("%s = %s\n" % (key, val))
                    seen.add((sec, key))
            section = s[1:-1]
            lines.append(raw)
            continue
        key = s.split("=")[0].strip() if "=" in s and not s.startswith("#") else None
        if key and (section, key) in over:
            lines.append("%s = %s   # sweep %s\n" % (key, over[(section, key)], sweep))
            seen.add((section, key))
        else:
            lines.append(raw)
    for (sec, key), val in over.items():
        if (sec, key) not in seen:
            if sec != section:
                lines.append("[%s]\n" % sec)
                section = sec
            lines.append("%s = %s\n" % (key, val))
    return "# %s: generated by scripts/sweep.py from cases/fig5_base.case\n" % name + "".join(lines)


def write_case(sweep, name):
    text = case_text(sweep, name)
    d = os.path.join(OUT, sweep, "cases")
    os.makedirs(d, exist_ok=True)
    path = os.path.join(d, name + ".case")
    try:
        with open(path) as f:
            if f.read() == text:
                return  # unchanged: keep its time stamp, make keeps the result
    except OSError:
        pass
    tmp = path + ".tmp%d" % os.getpid()
    with open(tmp, "w") as f:
        f.write(text)
    os.rename(tmp, path)


# ---------------------------------------------------------------- fitting
def slope(xs, ys):
    lx = [math.log(x) for x in xs]
    ly = [math.log(abs(y)) for y in ys]
    n = len(lx)
    mx, my = sum(lx) / n, sum(ly) / n
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def fit_logistic(sig, F):
    """Eq. 5.9, F = c0 + c1 / (1 + c2 / sigma): (c0, c1, c2, r2)"""
    import numpy as np
    from scipy.optimize import curve_fit
    x, y = np.log(np.asarray(sig)), np.asarray(F)
    f = lambda lx, c0, c1, lc2: c0 + c1 / (1 + np.exp(lc2 - lx))
    i = int(np.argmin(abs(y - 0.5 * (y.min() + y.max()))))
    p, _ = curve_fit(f, x, y, p0=[y[0], y[-1] - y[0], x[i]], maxfev=20000)
    r2 = 1 - np.sum((f(x, *p) - y) ** 2) / np.sum((y - y.mean()) ** 2)
    return float(p[0]), float(p[1]), float(math.exp(p[2])), float(r2)


def fit_exp(x, y):
    """F = A exp(-x / l) through the points: (A, l)"""
    s = slope_lin(x, [math.log(v) for v in y])
    my = sum(math.log(v) for v in y) / len(y) - s * sum(x) / len(x)
    return math.exp(my), -1 / s


def slope_lin(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    return sum((a - mx) * (b - my) for a, b in zip(xs, ys)) / sum((a - mx) ** 2 for a in xs)


# ---------------------------------------------------------------- collect
def load(sweep):
    res = {}
    for n in cases(sweep):
        with open(os.path.join(OUT, sweep, n, "summary.json")) as f:
            res[n] = json.load(f)
    return res


def write_summary(sweep, summary, res):
    summary["git_revision"] = next(iter(res.values())).get("git_revision", "unknown")
    summary["tool_versions"] = next(iter(res.values())).get("tool_versions", {})
    out = os.path.join(OUT, sweep, "summary.json")
    with open(out + ".tmp", "w") as f:
        json.dump(summary, f, indent=2)
    os.rename(out + ".tmp", out)
    return out


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save(fig, sweep):
    fig.tight_layout()
    png = os.path.join(OUT, sweep, sweep + ".png")
    fig.savefig(png + ".tmp.png", dpi=120)
    os.rename(png + ".tmp.png", png)


def collect_fig5_6(res):
    F = lambda n: -res[n]["F_es_N"]  # attraction as a positive force
    V = [v * 1e3 for v in V0_KV]
    lo = [i for i, v in enumerate(V0_KV) if 0.1 <= v <= 0.8]
    hi = [i for i, v in enumerate(V0_KV) if 1.2 <= v <= 2.5]
    i18 = V0_KV.index(1.8)
    series = {}
    for m, model in LINEAR.items():
        series["electrostatic" if m == "es" else "conduction_constant"] = \
            [F("%s_V%s" % (m, tag(v))) for v in V0_KV]
    for ec, sl in PAIRS:
        series["field_Ec%gMVm_sL%gumV" % (ec, sl)] = \
            [F("field_Ec%s_sL%s_V%s" % (tag(ec), tag(sl), tag(v))) for v in V0_KV]
    es, cond, best = series["electrostatic"], series["conduction_constant"], series["field_Ec14.4MVm_sL5umV"]
    summary = {
        "sweep": "fig5_6",
        "V0_V": V,
        "force_N": series,
        "slope_electrostatic": slope([V[i] for i in lo], [es[i] for i in lo]),
        "slope_conduction_constant": slope([V[i] for i in lo], [cond[i] for i in lo]),
        "slope_field_dependent_high": slope([V[i] for i in hi], [best[i] for i in hi]),
        "force_at_1p8kV_N": {k: ys[i18] for k, ys in series.items()},
        "thesis": {"slope_electrostatic": 2, "slope_conduction_constant": 2,
                   "force_at_1p8kV_N_measured": 5e-3,
                   "note": "thesis section 5.5: F ~ V0^2 for the linear models; Eq. 5.5 with E_c = "
                           "14.4 MV/m, s_L = 5 um/V fits the measurements (weaker than quadratic above "
                           "~0.8 kV); about 5 mN measured at 1.8 kV"},
        "choices": FIG5_6_DOC,
    }
    for k, ys in series.items():
        if k.startswith("field"):
            summary["slope_high_" + k] = slope([V[i] for i in hi], [ys[i] for i in hi])
            summary["slope_low_" + k] = slope([V[i] for i in lo], [ys[i] for i in lo])
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    kv = [v / 1e3 for v in V]
    ax.loglog(kv, [f * 1e3 for f in es], "k-.", label="electrostatic")
    ax.loglog(kv, [f * 1e3 for f in cond], "k--", label="constant air conductivity")
    for ec, sl in PAIRS:
        ys = series["field_Ec%gMVm_sL%gumV" % (ec, sl)]
        ax.loglog(kv, [f * 1e3 for f in ys], "o-", ms=4,
                  label="Eq. 5.5, E_c = %g MV/m, s_L = %g um/V" % (ec, sl))
    ax.set_xlabel("V0 [kV]")
    ax.set_ylabel("F_es [mN]")
    ax.set_title("fig5_6: electroadhesion force (whole lens)")
    ax.legend(fontsize=7)
    return summary, fig


def collect_fig5_7(res):
    F = lambda n: -res[n]["F_es_N"]
    bulk = [F("bulk_%s" % tag(s)) for s in SIG_L]
    surf = [F("surf_%s" % tag(s)) for s in SIG_S]
    cb, cs = fit_logistic(SIG_L, bulk), fit_logistic(SIG_S, surf)
    lam = cs[2] / cb[2]
    # zero crossing of the bulk fit: c0 + c1 / (1 + c2 / s) = 0
    c0, c1, c2 = cb[:3]
    zero = c2 / (-c1 / c0 - 1) if c0 * (c0 + c1) < 0 else float("nan")
    sig_air = 4e-15
    summary = {
        "sweep": "fig5_7",
        "V0_V": 2000.0,
        "sigma_L_S_per_m": SIG_L, "force_bulk_N": bulk,
        "sigma_s_S": SIG_S, "force_surface_N": surf,
        "sigma_L_in_surface_model_S_per_m": SIG_L_SURFACE_MODEL,
        "fit_eq5_9_bulk": {"c0_N": cb[0], "c1_N": cb[1], "c2_S_per_m": cb[2], "r2": cb[3]},
        "fit_eq5_9_surface": {"c0_N": cs[0], "c1_N": cs[1], "c2_S": cs[2], "r2": cs[3]},
        "lambda_m": lam,
        "zero_crossing_sigma_L_S_per_m": zero,
        "sigma_air_S_per_m": sig_air,
        "zero_crossing_over_sigma_air": zero / sig_air,
        "thesis": {"lambda_m": 122e-6, "zero_crossing_sigma_L_S_per_m": sig_air},
        "lambda_rel_diff_vs_thesis": lam / 122e-6 - 1,
        "choices": FIG5_7_DOC,
    }
    import numpy as np
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    ax.semilogx([s * lam for s in SIG_L], [f * 1e3 for f in bulk], "ro", mfc="none",
                label="bulk sigma_L (plotted at lambda sigma_L)")
    ax.semilogx(SIG_S, [f * 1e3 for f in surf], "bx", label="surface sigma_s")
    xs = np.logspace(math.log10(SIG_S[0]), math.log10(SIG_S[-1]), 200)
    ax.semilogx(xs, [1e3 * (cs[0] + cs[1] / (1 + cs[2] / x)) for x in xs], "b-", label="Eq. 5.9 fit, surface")
    ax.semilogx(xs, [1e3 * (cb[0] + cb[1] / (1 + cb[2] / (x / lam))) for x in xs], "r--",
                label="Eq. 5.9 fit, bulk")
    ax.axvline(sig_air * lam, color="grey", ls="--", label="sigma_L = sigma_air")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("sigma_s [S]  (bulk: lambda sigma_L, lambda = %.3g um)" % (lam * 1e6))
    ax.set_ylabel("F_es [mN]")
    ax.set_title("fig5_7: surface and bulk conductivity of the lens, 2 kV")
    ax.legend(fontsize=7)
    return summary, fig


def collect_fig5_8(res):
    F = lambda n: -res[n]["F_es_N"]
    ser = lambda fmt, xs: [F(fmt % tag(x)) for x in xs]
    wa = {m: [F("wa_%s_%s" % (tag(w), m)) for w in W_A_MM] for m in MODELS3}
    he = {m: [F("he_%s_%s" % (tag(h), m)) for h in H_E_UM] for m in MODELS3}
    fits = {}
    for m, ys in he.items():
        A, l = fit_exp([h * 1e-6 for h in H_E_UM[-3:]], ys[-3:])
        fits[m] = {"A_N": A, "decay_length_m": l}
    names = {"es": "electrostatic", "cond": "conduction_constant", "field": "field_Ec3MVm_sL1umV"}
    summary = {
        "sweep": "fig5_8",
        "V0_V": 2000.0,
        "a_sigma_air": {"sigma_S_per_m": SIG_AIR, "force_N": ser("sigair_%s", SIG_AIR),
                        "slope_loglog": slope(SIG_AIR, ser("sigair_%s", SIG_AIR))},
        "a_sigma_e": {"sigma_S_per_m": SIG_E, "force_N": ser("sige_%s", SIG_E)},
        "b_eps_L": {"eps_r": EPS_L, "force_N": ser("epsL_%s", EPS_L)},
        "b_eps_e": {"eps_r": EPS_E, "force_N": ser("epse_%s", EPS_E)},
        "c_w_a": {"w_a_m": [w * 1e-3 for w in W_A_MM],
                  "force_N": {names[m]: ys for m, ys in wa.items()},
                  "saturation_F_5p92mm_over_F_8mm": {names[m]: ys[W_A_MM.index(5.92)] / ys[-1]
                                                     for m, ys in wa.items()}},
        "d_h_e": {"h_e_m": [h * 1e-6 for h in H_E_UM],
                  "force_N": {names[m]: ys for m, ys in he.items()},
                  "exp_fit_three_thickest": {names[m]: f for m, f in fits.items()}},
        "thesis": {"note": "Fig 5.8: F_es falls with sigma_air, rises with sigma_e, eps_L, eps_e and w_a "
                           "(saturating near w_a = 5 mm), falls exponentially with h_e for thick films; no "
                           "numbers are printed"},
        "monotone": {
            "falls_with_sigma_air": all(a > b for a, b in zip(ser("sigair_%s", SIG_AIR), ser("sigair_%s", SIG_AIR)[1:])),
            "rises_with_sigma_e": all(a < b for a, b in zip(ser("sige_%s", SIG_E), ser("sige_%s", SIG_E)[1:])),
            "rises_with_eps_L": all(a < b for a, b in zip(ser("epsL_%s", EPS_L), ser("epsL_%s", EPS_L)[1:])),
            "rises_with_eps_e": all(a < b for a, b in zip(ser("epse_%s", EPS_E), ser("epse_%s", EPS_E)[1:])),
        },
        "choices": FIG5_8_DOC,
    }
    import numpy as np
    plt = pyplot()
    fig, axs = plt.subplots(2, 2, figsize=(9.6, 7.2))
    ax = axs[0, 0]
    ax.loglog(SIG_AIR, [f * 1e3 for f in ser("sigair_%s", SIG_AIR)], "ro-", label="sigma_air")
    ax.loglog(SIG_E, [f * 1e3 for f in ser("sige_%s", SIG_E)], "bs-", label="sigma_e")
    ax.plot([4e-15, 2.5e-14], [F("sigair_4e-15") * 1e3, F("sige_2p5e-14") * 1e3], "gD", label="Table 5.1")
    ax.set_xlabel("sigma [S/m]"); ax.set_ylabel("F_es [mN]"); ax.legend(fontsize=7); ax.set_title("(a)")
    ax = axs[0, 1]
    ax.plot(EPS_L, [f * 1e3 for f in ser("epsL_%s", EPS_L)], "s-", color="brown", label="eps_L")
    ax.plot(EPS_E, [f * 1e3 for f in ser("epse_%s", EPS_E)], "o-", color="violet", label="eps_e")
    ax.plot([5, 2.5], [F("epsL_5") * 1e3, F("epse_2p5") * 1e3], "gD", label="Table 5.1")
    ax.set_xlabel("eps_r"); ax.set_ylabel("F_es [mN]"); ax.legend(fontsize=7); ax.set_title("(b)")
    sty = {"es": ("bo-", "electrostatic"), "cond": ("+-", "constant conductivity"),
           "field": ("r*-", "Eq. 5.5, E_c = 3 MV/m, s_L = 1 um/V")}
    ax = axs[1, 0]
    for m, ys in wa.items():
        ax.semilogy(W_A_MM, [f * 1e3 for f in ys], sty[m][0], color="orange" if m == "cond" else None,
                    label=sty[m][1])
    ax.set_xlabel("w_a [mm]"); ax.set_ylabel("F_es [mN]"); ax.legend(fontsize=7); ax.set_title("(c)")
    ax = axs[1, 1]
    hs = np.linspace(H_E_UM[0], H_E_UM[-1], 100)
    for m, ys in he.items():
        c = "orange" if m == "cond" else None
        l, = ax.semilogy(H_E_UM, [f * 1e3 for f in ys], sty[m][0][:-1], color=c, label=sty[m][1])
        ax.semilogy(hs, [1e3 * fits[m]["A_N"] * math.exp(-h * 1e-6 / fits[m]["decay_length_m"]) for h in hs],
                    "-", color=l.get_color(), lw=0.8)
    ax.set_xlabel("h_e [um]"); ax.set_ylabel("F_es [mN]"); ax.legend(fontsize=7)
    ax.set_title("(d) lines: exponential fits, three thickest")
    fig.suptitle("fig5_8: electric parameters and geometry, 2 kV")
    return summary, fig


def collect(sweep):
    res = load(sweep)
    summary, fig = {"fig5_6": collect_fig5_6, "fig5_7": collect_fig5_7, "fig5_8": collect_fig5_8}[sweep](res)
    out = write_summary(sweep, summary, res)
    save(fig, sweep)
    print("%s: %s, %s.png" % (sweep, out, sweep))


def main(argv):
    if len(argv) == 3 and argv[1] == "list":
        print(" ".join(cases(argv[2])))
    elif len(argv) >= 3 and argv[1] == "order":
        print(" ".join(order(argv[2:])))
    elif len(argv) == 4 and argv[1] == "case":
        write_case(argv[2], argv[3])
    elif len(argv) == 3 and argv[1] == "collect":
        collect(argv[2])
    else:
        sys.stderr.write(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
