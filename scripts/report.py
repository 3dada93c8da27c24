#!/usr/bin/python3
"""report.py -- results/REPORT.md: one section per reproduced figure, generated
from the results' summary.json files (never typed by hand): our figure, our
numbers, the thesis's numbers where it prints them, and the relative
difference.  A target that has not been run is listed with the make
command that produces it.

    report.py [RESULTS_DIR]      (default results; `make report`)

The thesis's reference numbers are below, each with where the thesis states
it.  Run with /usr/bin/python3."""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def get(s, path):
    """s["a"]["b"]... for path "a.b" (keys may hold dots themselves: the
    longest key that matches wins); None if missing"""
    if not isinstance(s, dict):
        return None
    if path in s:
        return s[path]
    parts = path.split(".")
    for i in range(len(parts) - 1, 0, -1):
        k = ".".join(parts[:i])
        if k in s:
            return get(s[k], ".".join(parts[i:]))
    return None


# target: (title, figure file or None, rows); a row is
# (label, our key path, unit scale, unit, thesis value or None, thesis source or analytic key path)
SECTIONS = [
    ("hertz", "Elastic surface operator against Hertz (thesis 2.2.3, 2.2.7)", None, [
        ("contact force [mN]", "force_N", 1e3, "mN", ("key", "force_hertz_N"), "Hertz, the same P0 and a"),
        ("shape deviation of u_z inside the contact", "shape_dev_rel", 1, "", None, None),
    ]),
    ("fig2_9", "Axisymmetric soft-EHL dewetting, (n, m) = (3, 2) (thesis Fig 2.9)", "fig2_9.png", [
        ("dewetting time t_d [s]", "t_d_s", 1, "s", 15.0, "thesis Fig 2.9, section 2.5: about 15 s"),
        ("film-thinning exponent of h(0, t)", "h_film_exponent", 1, "", -0.5, "squeeze film, h ~ t^-1/2 (section 2.5.1)"),
        ("peak pressure / Hertz P0(r_cs)", "p_peak_over_hertz", 1, "", 1.0, "Hertz"),
        ("time to the contact-spot edge t_cs [s]", "t_cs_s", 1, "s", None, None),
        ("contact-spot radius r_cs [um]", "r_cs_m", 1e6, "um", None, None),
        ("v_cl at r0 = 25 um [um/s]", "v_cl_r0_m_per_s", 1e6, "um/s", None, None),
        ("<h>_crit [nm]", "h_crit_avg_m", 1e9, "nm", None, None),
        ("Eq. 2.2 fit kappa", "eq2_2_kappa", 1, "", None, None),
    ]),
    ("table5_1", "Electroadhesion force, Table 5.1, electrostatic, 2 kV (thesis 5.4-5.5)", "lens_stress.png", [
        ("F_es, Maxwell stress [mN]", "F_es_N", -1e3, "mN", ("key", "F_energy_N"), "the energy route dW/d(delta) (independent)"),
    ]),
    ("fig5_6", "F_es against V0 (thesis Fig 5.6)", "fig5_6.png", [
        ("log-log slope, electrostatic, 0.1-0.8 kV", "slope_electrostatic", 1, "", 2.0, "F ~ V0^2 (section 5.5)"),
        ("log-log slope, constant conductivity, 0.1-0.8 kV", "slope_conduction_constant", 1, "", 2.0, "F ~ V0^2 (section 5.5)"),
        ("slope, Eq. 5.5 (14.4 MV/m, 5 um/V), 1.2-2.5 kV", "slope_field_dependent_high", 1, "", None, None),
        ("F at 1.8 kV, Eq. 5.5 (14.4 MV/m, 5 um/V) [mN]", "force_at_1p8kV_N.field_Ec14.4MVm_sL5umV", 1e3, "mN", 5.0,
         "measured, about 5 mN at 1.8 kV (section 5.5)"),
        ("F at 1.8 kV, electrostatic [mN]", "force_at_1p8kV_N.electrostatic", 1e3, "mN", None, None),
        ("F at 1.8 kV, constant conductivity [mN]", "force_at_1p8kV_N.conduction_constant", 1e3, "mN", None, None),
    ]),
    ("fig5_7", "Surface and bulk conductivity of the lens (thesis Fig 5.7)", "fig5_7.png", [
        ("lambda = sigma_s / sigma_L at equal force [um]", "lambda_m", 1e6, "um", 122.0, "section 5.5: lambda ~ 122 um"),
        ("zero crossing of the bulk fit [fS/m]", "zero_crossing_sigma_L_S_per_m", 1e15, "fS/m", 4.0,
         "section 5.5: at sigma_L = sigma_air = 4 fS/m"),
        ("Eq. 5.9 fit R^2, bulk", "fit_eq5_9_bulk.r2", 1, "", None, None),
    ]),
    ("fig5_8", "Electric parameters and geometry (thesis Fig 5.8)", "fig5_8.png", [
        ("F(w_a = 5.92 mm) / F(8 mm), electrostatic", "c_w_a.saturation_F_5p92mm_over_F_8mm.electrostatic", 1, "", None, None),
        ("h_e decay length, electrostatic [um]", "d_h_e.exp_fit_three_thickest.electrostatic.decay_length_m", 1e6, "um", None, None),
        ("h_e decay length, constant conductivity [um]", "d_h_e.exp_fit_three_thickest.conduction_constant.decay_length_m", 1e6, "um", None, None),
        ("h_e decay length, Eq. 5.5 [um]", "d_h_e.exp_fit_three_thickest.field_Ec3MVm_sL1umV.decay_length_m", 1e6, "um", None, None),
        ("log-log slope against sigma_air", "a_sigma_air.slope_loglog", 1, "", None, None),
    ]),
    ("fig4_9", "Protrusion against the gap at constant p_av (thesis Fig 4.9)", "fig4_9.png", [
        ("exponent of delta + Delta z at beta, large periods", "exponent_large_period", 1, "", 2.0, "Eq. 4.6 and Fig 4.9"),
        ("exponent at alpha", "exponent_large_period_alpha", 1, "", 2.0, "Eq. 4.6 and Fig 4.9"),
    ]),
    ("fig4_10", "Dry contact between the pillars (thesis Fig 4.10)", "fig4_10.png", [
        ("F2/F1 at the smallest d_p", "F2_over_F1.0", 1, "", None, None),
        ("F2/F1 at the largest d_p", "F2_over_F1.-1", 1, "", None, None),
        ("F2/F1 grows as d_p -> 2 r_p", "F2_over_F1_grows_as_d_p_falls", 1, "", None, "section 4.4.3: F2 >> F1 for d_p ~ 2 r_p"),
        ("largest overlap / h_p", "max_overlap_over_h_p", 1, "", None, None),
    ]),
]


def value(s, path):
    head, _, last = path.rpartition(".")
    if last.lstrip("-").isdigit() and head:
        arr = get(s, head)
        return arr[int(last)] if isinstance(arr, list) and arr else None
    return get(s, path)


def fmt(v):
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float)):
        return "%.4g" % v
    return "-" if v is None else str(v)


def main(res):
    rev = subprocess.run(["git", "-C", ROOT, "describe", "--always", "--dirty"], capture_output=True,
                         text=True).stdout.strip() or "unknown"
    out = ["# wetadhesion: reproduced numbers", "",
           "Generated by `scripts/report.py` from `%s/*/summary.json` (git %s). Each section: our figure, our "
           "numbers, the thesis's where it prints them (with where), and the relative difference." % (res, rev), ""]
    missing = []
    for target, title, png, rows in SECTIONS:
        path = os.path.join(res, target, "summary.json")
        if not os.path.exists(path):
            missing.append(target)
            continue
        with open(path) as f:
            s = json.load(f)
        out += ["## %s: %s" % (target, title), ""]
        if png and os.path.exists(os.path.join(res, target, png)):
            out += ["![%s](%s/%s)" % (target, target, png), ""]
        out += ["| quantity | ours | thesis / reference | relative difference | source |", "|---|---|---|---|---|"]
        for label, key, scale, unit, ref, src in rows:
            v = value(s, key)
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                v = v * scale
            r = None
            if isinstance(ref, tuple):
                r = get(s, ref[1])
                r = r * scale if isinstance(r, (int, float)) else r
            elif ref is not None:
                r = ref
            rel = "%+.1f%%" % (100 * (v / r - 1)) if isinstance(v, (int, float)) and isinstance(r, (int, float)) \
                and not isinstance(v, bool) and r != 0 else "-"
            out.append("| %s | %s | %s | %s | %s |" % (label, fmt(v), fmt(r), rel, src or "-"))
        rv = s.get("git_revision")
        out += ["", "From `%s` (git %s)." % (path, rv or "unknown"), ""]
    if missing:
        out += ["## Not run yet", ""] + ["- %s: `make %s`" % (t, t) for t in missing] + [""]
    dst = os.path.join(res, "REPORT.md")
    with open(dst + ".tmp", "w") as f:
        f.write("\n".join(out))
    os.rename(dst + ".tmp", dst)
    print("report: %s (%d sections, %d not run)" % (dst, len(SECTIONS) - len(missing), len(missing)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "results"))
