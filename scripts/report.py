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
    if isinstance(s, list):  # "3.key": element 3 (negative counts from the end)
        head, _, rest = path.partition(".")
        if head.lstrip("-").isdigit() and -len(s) <= int(head) < len(s):
            return get(s[int(head)], rest) if rest else s[int(head)]
        return None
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
    ("fig2_10", "Contact line for several (n, m) (thesis Fig 2.10)", "fig2_10.png", [
        ("RMS of r_cl/r_cs - Eq. 2.2, (3, 2)", "rms_dev_eq2_2.3,2", 1, "", None, None),
        ("RMS of r_cl/r_cs - Eq. 2.2, (4, 3)", "rms_dev_eq2_2.4,3", 1, "", None, None),
        ("RMS of r_cl/r_cs - Eq. 2.2, (5, 4)", "rms_dev_eq2_2.5,4", 1, "", None, None),
        ("RMS decreases with (n, m)", "rms_dev_decreases", 1, "", None, "section 2.5.1: (4,3), (5,4) converge towards Eq. 2.2"),
        ("grid check (dr_cl halved), (3, 2)", "grid_check.3,2.rel_change", 1, "", None, "the dewetting issue: < 3%"),
        ("grid check (dr_cl halved), (4, 3)", "grid_check.4,3.rel_change", 1, "", None, "the dewetting issue: < 3%"),
        ("grid check (dr_cl halved), (5, 4)", "grid_check.5,4.rel_change", 1, "", None, "the dewetting issue: < 3%"),
    ]),
    ("fig2_11", "Dewetting speed against Y and |S| (thesis Fig 2.11)", "fig2_11.png", [
        ("exponent of v_cl(r0) against Y", "exponent_Y", 1, "", -0.505, "section 2.5.1, Fig 2.11(c)"),
        ("exponent of v_cl(r0) against |S|", "exponent_S", 1, "", 1.508, "section 2.5.1, Fig 2.11(d)"),
        ("exponent of v_cl <h>^(1/3) against Y", "exponent_Y_adjusted", 1, "", -2.0 / 3, "Eq. 2.24"),
        ("exponent of v_cl <h>^(1/3) against |S|", "exponent_S_adjusted", 1, "", 5.0 / 3, "Eq. 2.24"),
        ("E: slope of <h>_crit against (w_d |S| / Y)^(1/2)", "E_crit", 1, "", 18.9, "Eq. 2.26, Fig 2.11(b)"),
        ("R^2 of that linear fit", "E_crit_r2", 1, "", None, None),
        ("its intercept [nm]", "E_crit_intercept_m", 1e9, "nm", None, None),
    ]),
    ("fig3_11", "Interface profiles over a sinusoidal substrate (thesis Fig 3.11)", "fig3_11.png", [
        ("A = 50 nm, lambda = 2.86 um: entrapment", "runs.A50_l2p86.entrapped", 1, "", None, "section 3.6.1: pins, entraps liquid"),
        ("A = 20 nm, lambda = 1.144 um: entrapment", "runs.A20_l1p144.entrapped", 1, "", None, "section 3.6.1: moves continuously"),
        ("A = 50 nm: v_avg [um/s]", "runs.A50_l2p86.v_avg_m_per_s", 1e6, "um/s", None, None),
        ("A = 20 nm: v_avg [um/s]", "runs.A20_l1p144.v_avg_m_per_s", 1e6, "um/s", None, None),
    ]),
    ("fig3_12", "Contact line speed over a sinusoidal substrate (thesis Fig 3.12)", "fig3_12.png", [
        ("v_avg falls with A at every lambda", "v_avg_falls_with_A", 1, "", None, "section 3.6.1"),
        ("v_avg rises with lambda at every A > 0", "v_avg_rises_with_lambda", 1, "", None, "section 3.6.1"),
        ("flat substrate, lambda = 3 um range: v_avg [um/s]", "runs.5.v_avg_m_per_s", 1e6, "um/s", None, None),
        ("A = 50 nm, lambda = 2 um: v_avg [um/s]", "runs.4.v_avg_m_per_s", 1e6, "um/s", None, None),
        ("runs with entrapment", "entrapped_runs", 1, "", None, None),
        ("runs whose line hopped (a secondary dry spot ahead joined it)", "hopping_runs", 1, "", None,
         "section 3.6.1: the pinned line advances by nucleating at the adjacent apex"),
        ("A = 20 nm, lambda = 2 um: longest pinning [s]", "runs.2.longest_pin_s", 1, "s", None, None),
        ("A = 50 nm, lambda = 2 um: longest pinning [s]", "runs.4.longest_pin_s", 1, "s", None, None),
    ]),
    ("fig2_14", "Rigid and soft substrate, S_Pi = 0 (thesis Fig 2.14)", "fig2_14.png", [
        ("force rigid / soft at equal support displacement (t = 20 s)", "force_ratio_rigid_over_soft", 1, "", 1.19,
         "section 2.5 appendix: 19% larger for the rigid substrate"),
        ("the same at t = 1 s", "force_ratio_rigid_over_soft_1s", 1, "", 1.19, "(the thesis does not say when)"),
        ("h(0, t) exponent, rigid", "runs.rigid.h0_exponent_2_20s", 1, "", -0.5, "Fig 2.14: h(0, t) ~ t^-1/2"),
        ("h(0, t) exponent, soft", "runs.soft.h0_exponent_2_20s", 1, "", -0.5, "Fig 2.14: h(0, t) ~ t^-1/2"),
        ("film more uniform on the soft substrate", "soft_more_uniform", 1, "", None, "section 2.5 appendix"),
        ("layer thickness H_sub [um]", "H_sub_m", 1e6, "um", None, "our choice (experiments: 200-300 um)"),
    ]),
    ("soft_dewetting", "Dewetting on the soft substrate (beyond the thesis: its ALE model did not converge)",
     "soft_dewetting.png", [
        ("dewetting time t_d [s]", "t_d_s", 1, "s", None, None),
        ("contact-spot radius r_cs [um]", "r_cs_m", 1e6, "um", None, None),
        ("v_cl at r0 = 5 um [um/s] (the run stops at r_cl = 10 um)", "v_cl_r0_m_per_s", 1e6, "um/s", None, None),
        ("getdp cross-check of both solids (max relative)", "getdp_mismatch_rel", 1, "", None, None),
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
    ran = len(SECTIONS) - len(missing)
    print("report: %s (%d section%s, %d not run)" % (dst, ran, "" if ran == 1 else "s", len(missing)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "results"))
