#!/usr/bin/python3
"""sweep.py -- parameter sweeps: the electroadhesion model (thesis ch. 5,
fig5_6, fig5_7, fig5_8 from cases/fig5_base.case), the pillar unit cell
(thesis ch. 4, fig4_9, fig4_10 from cases/fig4_base.case) and the
axisymmetric dewetting studies (thesis ch. 2-3, fig2_10, fig2_11, fig3_11,
fig3_12, fig2_14: scripts/sweep_axi.py) and the thread breakup (thesis 6.1,
fig6_2: scripts/sweep_thread.py).

    sweep.py list SWEEP            the case names of the sweep (for make)
    sweep.py order SWEEP...        "sweep/case:sweep/leader" pairs: a case that
                                   needs the mesh its leader makes (for make)
    sweep.py case SWEEP NAME       write OUT/SWEEP/cases/NAME.case
    sweep.py collect SWEEP         OUT/SWEEP/summary.json and SWEEP.png

OUT is $SWEEP_OUT (default results).  Each case is the sweep's base case
with some keys overridden; `make SWEEP` runs the cases (in parallel under make -j)
and then collects them.  A case file is rewritten only when its text
changes, so editing one sweep does not rerun the others.  Cases that share a
mesh wait for the first of them (the mesh is cached by its geometry).  The
choices where the thesis is silent are written into each summary.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_axi  # noqa: E402
import sweep_thread  # noqa: E402

MODULES = (sweep_axi, sweep_thread)  # sweeps defined in their own files

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BASES = {"fig5_6": "fig5_base", "fig5_7": "fig5_base", "fig5_8": "fig5_base",
         "fig4_9": "fig4_base", "fig4_10": "fig4_base", **sweep_axi.BASES, **sweep_thread.BASES}


def base_path(sweep):
    if sweep not in BASES:
        raise SystemExit("sweep.py: unknown sweep %r" % sweep)
    return os.path.join(ROOT, "cases", BASES[sweep] + ".case")
OUT = os.environ.get("SWEEP_OUT") or "results"

# sections and keys whose values change the mesh
MESH_KEYS = {"domain", "layers", "lens", "emesh", ("electrodes", "n_el"), ("electrodes", "a_el"),
             ("electrodes", "b_el"), "pmesh", ("cell", "d_p"), ("cell", "r_p"), ("cell", "H")} | sweep_axi.MESH_KEYS | sweep_thread.MESH_KEYS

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


# ---------------------------------------------------------------- fig4_9, fig4_10
R_P_UM = 3.5
GAPS_UM = [0.5, 1, 2, 4, 8, 16, 32, 64, 128, 256, 512]
N_LARGE = 3  # the fit of Eq. 4.6 over the largest gaps (128 - 512 um)
DP_CONTACT_UM = [8, 9, 10, 12, 14, 17, 21, 25]
DELTA_OVER_DELTA1 = 3.0
CONTACT_STEPS = 40
C_F_CONTACT = 1e19
FIG4_9_DOC = """fig4_9: the free model (no contact with the base plane, h_p effectively
infinite as in the thesis) at constant p_av = 20 kPa (not printed in the
thesis; the model is linear, so the exponents do not depend on it) for gap
widths d_p - 2 r_p = 0.5 ... 512 um, r_p = 3.5 um, H = 10 d_p.  Mesh:
lc_edge = min(0.1 um, gap / 5) at the pillar edge, lc_surf = d_p / 34 on the
surface, lc_far = H / 8.  The exponent of delta + Delta z against the gap
is fitted over the %d largest gaps (Eq. 4.6: delta ~ d_p^2)."""
FIG4_10_DOC = """fig4_10: the contact model (Eq. 4.5) for d_p = 8 ... 25 um (h_p = 1 um,
r_p = 3.5 um): indentation to %g delta1 (delta1: first contact at beta,
from a free solve first): one linear step to 0.99 delta1, then %d steps
growing geometrically from 0.004 delta1 (F2 lies within a few per cent of
F1 for sparse arrays).  C_f = %g Pa m^-3/2 instead of the
thesis's 1e17: with 1e17 the overlap with the base plane reaches 7.8%% of h_p
at F_p = 117 uN (d_p = 17 um); %g keeps it below 1%% at every load of the
sweep, and Newton still converges (about 11 iterations a step instead of 6).
F1: the force at first contact at beta (exact, the problem is linear until
then); F2: the contact regions of neighbouring cells merge at alpha
(interpolated between steps)."""


def cell_geometry(d):
    g = d - 2 * R_P_UM
    return {("cell", "d_p"): "%g um" % d, ("cell", "H"): "%g um" % (10 * d),
            ("pmesh", "lc_edge"): "%.4g um" % min(0.1, g / 5),
            ("pmesh", "lc_surf"): "%.4g um" % (d / 34.0),
            ("pmesh", "lc_far"): "%.4g um" % (10 * d / 8.0)}


def tag(x):
    return ("%g" % x).replace(".", "p").replace("+", "")


def electrodes_for_width(w_a):
    """a, b [m] of n stripes spanning w_a = 2 [b (n - 1) + a] at fixed a/b"""
    b = w_a / (2 * (N_EL - 1) + 2 * A_OVER_B)
    return A_OVER_B * b, b


def cases(sweep):
    """ordered {name: {(section, key): value}} of the sweep's cases"""
    out = {}
    for mod in MODULES:
        if sweep in mod.BASES:
            return mod.cases(sweep)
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
    elif sweep == "fig4_9":
        for g in GAPS_UM:
            out["gap_%s" % tag(g)] = cell_geometry(2 * R_P_UM + g)
    elif sweep == "fig4_10":
        for d in DP_CONTACT_UM:
            out["dp_%s" % tag(d)] = {**cell_geometry(d), ("load", "model"): "contact",
                                     ("load", "delta_over_delta1"): "%g" % DELTA_OVER_DELTA1,
                                     ("load", "steps"): "%d" % CONTACT_STEPS,
                                     ("contact", "C_f"): "%g Pa/m^1.5" % C_F_CONTACT}
    else:
        raise SystemExit("sweep.py: unknown sweep %r" % sweep)
    if sweep.startswith("fig5"):
        for o in out.values():
            o[("eoutput", "energy_check")] = "0"
    return out


def base_values(sweep):
    """{(section, key): value text} of the sweep's base case"""
    vals, section = {}, None
    for raw in open(base_path(sweep)):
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
    pairs = []
    for s in sweeps:
        first, base = {}, base_values(s)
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
    for raw in open(base_path(sweep)):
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
    return "# %s: generated by scripts/sweep.py from cases/%s.case\n" % (name, BASES[sweep]) + "".join(lines)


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
            res[n]["_dir"] = os.path.join(OUT, sweep, n)
    return res


def tool_versions(run_dir):
    """gmsh, getdp and HDF5 versions from a case's HDF5 provenance"""
    import glob
    import h5py
    for h in glob.glob(os.path.join(run_dir, "*.h5")):
        with h5py.File(h, "r") as f:
            v = {k: (f.attrs[k].decode() if isinstance(f.attrs[k], bytes) else str(f.attrs[k]))
                 for k in ("gmsh_version", "getdp_version", "hdf5_version") if k in f.attrs}
            if v:
                return v
    return {}


def write_summary(sweep, summary, res):
    first = next(iter(res.values()))
    revs = {n: r.get("git_revision", "unknown") for n, r in res.items()}
    # one revision when every case agrees, else the revision of each case
    summary["git_revision"] = first.get("git_revision", "unknown") if len(set(revs.values())) == 1 else "mixed"
    summary["case_git_revisions"] = revs
    summary["tool_versions"] = tool_versions(first["_dir"])
    summary["base_case"] = "cases/%s.case" % BASES[sweep]
    summary["cases"] = {n: {"%s.%s" % k: v for k, v in o.items()} for n, o in cases(sweep).items()}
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
    sty = {"es": ("o", "tab:blue", "electrostatic"), "cond": ("+", "orange", "constant conductivity"),
           "field": ("*", "tab:red", "Eq. 5.5, E_c = 3 MV/m, s_L = 1 um/V")}
    ax = axs[1, 0]
    for m, ys in wa.items():
        ax.semilogy(W_A_MM, [f * 1e3 for f in ys], marker=sty[m][0], ls="-", color=sty[m][1], label=sty[m][2])
    ax.set_xlabel("w_a [mm]"); ax.set_ylabel("F_es [mN]"); ax.legend(fontsize=7); ax.set_title("(c)")
    ax = axs[1, 1]
    hs = np.linspace(H_E_UM[0], H_E_UM[-1], 100)
    for m, ys in he.items():
        ax.semilogy(H_E_UM, [f * 1e3 for f in ys], marker=sty[m][0], ls="none", color=sty[m][1], label=sty[m][2])
        ax.semilogy(hs, [1e3 * fits[m]["A_N"] * math.exp(-h * 1e-6 / fits[m]["decay_length_m"]) for h in hs],
                    "-", color=sty[m][1], lw=0.8)
    ax.set_xlabel("h_e [um]"); ax.set_ylabel("F_es [mN]"); ax.legend(fontsize=7)
    ax.set_title("(d) lines: exponential fits, three thickest")
    fig.suptitle("fig5_8: electric parameters and geometry, 2 kV")
    return summary, fig


def collect_fig4_9(res):
    import numpy as np
    gap = [g * 1e-6 for g in GAPS_UM]
    r = [res["gap_%s" % tag(g)] for g in GAPS_UM]
    delta = [x["delta_m"] for x in r]
    pa = [x["protrusion_alpha_m"] for x in r]
    pb = [x["protrusion_beta_m"] for x in r]
    big = slice(len(gap) - N_LARGE, len(gap))
    ea, eb, ed = slope(gap[big], pa[big]), slope(gap[big], pb[big]), slope(gap[big], delta[big])
    summary = {
        "sweep": "fig4_9",
        "p_av_Pa": r[0]["p_av_Pa"],
        "gap_m": gap, "d_p_m": [x["d_p_m"] for x in r],
        "delta_m": delta, "protrusion_alpha_m": pa, "protrusion_beta_m": pb,
        "exponent_large_period": eb,
        "exponent_large_period_alpha": ea,
        "exponent_large_period_beta": eb,
        "exponent_large_period_delta": ed,
        "fit_gaps_m": gap[big],
        "thesis": {"exponent_large_period": 2.0, "note": "Fig 4.9 and Eq. 4.6: delta + Delta z ~ (d_p - 2 r_p)^2 for large periods"},
        "exponent_rel_diff_vs_thesis": eb / 2.0 - 1,
        "choices": FIG4_9_DOC % N_LARGE,
    }
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    gu = [g * 1e6 for g in gap]
    ax.loglog(gu, [x * 1e6 for x in delta], "ks-", label="delta")
    ax.loglog(gu, [x * 1e6 for x in pa], "o-", label="delta + Delta z at alpha")
    ax.loglog(gu, [x * 1e6 for x in pb], "^-", label="delta + Delta z at beta")
    gg = np.array(gu[big])
    ax.loglog(gg, pb[-1] * 1e6 * (gg / gg[-1]) ** eb * 0.5, "k--", lw=0.8,
              label="fit (x 0.5): exponent %.3f" % eb)
    ax.set_xlabel("d_p - 2 r_p [um]")
    ax.set_ylabel("[um]")
    ax.set_title("fig4_9: protrusion at constant p_av = %.3g kPa" % (r[0]["p_av_Pa"] / 1e3))
    ax.legend(fontsize=8)
    return summary, fig


def collect_fig4_10(res):
    import numpy as np
    r = [res["dp_%s" % tag(d)] for d in DP_CONTACT_UM]
    F1 = [x["F1_N"] for x in r]
    F2 = [x.get("F2_N") for x in r]
    ratio = [b / a if (a and b) else None for a, b in zip(F1, F2)]
    rows = []
    for d, x in zip(DP_CONTACT_UM, r):
        t = x["steps_table"]
        rows.append({"d_p_m": d * 1e-6, "F_p_N": t["F_p_N"], "s_cl_diag_m": t["s_cl_diag_m"],
                     "s_cl_axis_m": t["s_cl_axis_m"], "contact_area_m2": t["contact_area_m2"],
                     "max_overlap_over_h_p": x["max_overlap_over_h_p"]})
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import pillar_post
    for d in DP_CONTACT_UM:  # ParaView: u, overlap and contact pressure per load step
        pillar_post.main(res["dp_%s" % tag(d)]["_dir"])
    valid = [q for q in ratio if q is not None]
    summary = {
        "sweep": "fig4_10",
        "d_p_m": [d * 1e-6 for d in DP_CONTACT_UM],
        "F1_N": F1, "F2_N": F2, "F2_over_F1": ratio,
        "F2_over_F1_grows_as_d_p_falls": all(a >= b for a, b in zip(valid, valid[1:])),
        "max_overlap_over_h_p": max(x["max_overlap_over_h_p"] for x in r),
        "runs": rows,
        "thesis": {"note": "Fig 4.10: F1 and F2 similar for d_p >> 2 r_p, F2 >> F1 as d_p -> 2 r_p; s_cl along "
                           "the diagonal tends to sqrt(2)/2 d_p - r_p, along the axis it ends at d_p/2"},
        "choices": FIG4_10_DOC % (DELTA_OVER_DELTA1, CONTACT_STEPS, C_F_CONTACT, C_F_CONTACT),
    }
    plt = pyplot()
    fig, axs = plt.subplots(1, 3, figsize=(14, 4.4))
    ax = axs[0]
    drawn = draw_contact_map(ax, res["dp_17"])
    ax.set_title("(a) d_p = 17 um: contact at %d loads" % drawn)
    ax = axs[1]
    for i, (d, x) in enumerate(zip(DP_CONTACT_UM, r)):
        t = x["steps_table"]
        l, = ax.plot([f * 1e6 for f in t["F_p_N"]], [s * 1e6 for s in t["s_cl_diag_m"]], "-", label="d_p = %g um" % d)
        ax.plot([f * 1e6 for f in t["F_p_N"]], [s * 1e6 for s in t["s_cl_axis_m"]], "--", color=l.get_color())
    ax.set_xscale("log")
    ax.set_xlabel("F_p [uN]")
    ax.set_ylabel("s_cl [um] (solid: diagonal, dashed: axis)")
    ax.set_title("(b) extension of the dry contact")
    ax.legend(fontsize=7)
    ax = axs[2]
    ax.semilogy(DP_CONTACT_UM, [f * 1e6 for f in F1], "o-", label="F1 (contact at beta)")
    ax.semilogy(DP_CONTACT_UM, [f * 1e6 if f else float("nan") for f in F2], "s-", label="F2 (merged at alpha)")
    ax.axvline(2 * R_P_UM, color="grey", ls=":", label="d_p = 2 r_p")
    ax.set_xlabel("d_p [um]")
    ax.set_ylabel("F [uN]")
    ax.legend(fontsize=8)
    ax.set_title("critical forces")
    return summary, fig


def draw_contact_map(ax, run):
    """the dry contact region (w > 0) of the whole unit cell at a few loads, from the run's u_out table"""
    import numpy as np
    import matplotlib.tri as mtri
    import meshio
    mesh = meshio.read(run["mesh_file"], file_format="gmsh")
    P = mesh.points
    d = run["d_p_m"]
    steps = run["steps_table"]
    # the case's u_out.txt: blocks of "count, then tag ux uy uz"
    udir = run["_dir"]
    blocks = []
    with open(os.path.join(udir, "solve", "u_out.txt")) as f:
        while True:
            line = f.readline()
            if not line:
                break
            n = int(line)
            a = np.array([f.readline().split() for _ in range(n)], dtype=float)
            blocks.append(a)
    # five loads from first contact to the largest, log-spaced; the largest drawn first
    wet = [k for k in range(min(len(blocks), len(steps["F_p_N"]))) if steps["contact_area_m2"][k] > 0]
    if not wet:
        return 0
    F = np.array(steps["F_p_N"])
    targets = np.geomspace(F[wet[0]], F[wet[-1]], 5)
    pick = sorted(set(int(wet[np.argmin(abs(F[wet] - t))]) for t in targets), reverse=True)
    colors = ["#d6503d", "#eb7f54", "#f59e72", "#facba6", "#fde0c5"]
    drawn = 0
    for ci, k in enumerate(pick):
        a = blocks[k]
        tags = a[:, 0].astype(int) - 1
        x, y, uz = P[tags, 0], P[tags, 1], a[:, 3]
        w = uz - (run["h_p_m"] - steps["delta_m"][k])
        # unfold the eighth to the whole cell (mirror in y = x, then the 4 quadrants)
        X = np.concatenate([x, y]); Y = np.concatenate([y, x]); W = np.concatenate([w, w])
        X = np.concatenate([X, -X, X, -X]); Y = np.concatenate([Y, Y, -Y, -Y]); W = np.concatenate([W] * 4)
        X = np.where(X < 0, X + d, X); Y = np.where(Y < 0, Y + d, Y)  # centred on beta's cell
        tri = mtri.Triangulation(X * 1e6, Y * 1e6)
        if (W > 0).any():
            ax.tricontourf(tri, W, levels=[0, 1], colors=[colors[ci % len(colors)]])
            drawn += 1
        ax.plot([], [], "s", color=colors[ci % len(colors)], label="F_p = %.3g uN" % (steps["F_p_N"][k] * 1e6))
    th = np.linspace(0, 2 * np.pi, 100)
    for cx in (0, d):
        for cy in (0, d):
            ax.fill(1e6 * (cx + run["r_p_m"] * np.cos(th)), 1e6 * (cy + run["r_p_m"] * np.sin(th)), color="0.6")
    ax.set_xlim(0, d * 1e6); ax.set_ylim(0, d * 1e6); ax.set_aspect("equal")
    ax.set_xlabel("x [um]"); ax.set_ylabel("y [um]")
    ax.legend(fontsize=6, loc="center")
    return drawn


def collect(sweep):
    res = load(sweep)
    mod = next((m for m in MODULES if sweep in m.COLLECT), None)
    if mod:
        summary, fig = mod.COLLECT[sweep](res, pyplot())
    else:
        summary, fig = {"fig5_6": collect_fig5_6, "fig5_7": collect_fig5_7, "fig5_8": collect_fig5_8,
                        "fig4_9": collect_fig4_9, "fig4_10": collect_fig4_10}[sweep](res)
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
