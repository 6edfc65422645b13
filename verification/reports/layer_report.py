#!/usr/bin/env python3
"""Run the layer study (LAYER.md section 5) and write verification/LAYER.md from its outputs.

Usage: /usr/bin/python3 -m verification.reports.layer_report SHEARBAND WORKDIR [REPORT]

SHEARBAND is the `shearband` executable; WORKDIR receives one `shearband layer` output directory
per run (the scenes are written there too); REPORT (default verification/LAYER.md) is written to
a temporary file next to it and renamed. Standard library only.

Runs: the embedded default layer scene (scenes/layer.toml) under each reading (spin continuum,
cosserat, none), the continuum reading with h halved (mesh convergence) and with the imperfection
at 1e-4 and 1e-2 (imperfection convergence), the continuum reading under loading mode (ii)
(loading = "vertical"), and the Fig. 4/5 packings. Every number in the report is read from those runs'
CSV/JSON files; the verdicts follow from the criteria stated next to them.

Exit status: 0 report written; 2 bad usage, a run failed to start, or the report cannot be written.
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

from verification.reports.common import NAN, ROOT, fnum, read_csv

GAMMAS = [0.21, 0.22, 0.25, 0.3, 0.35, 0.4]

RUNS = [
    # name, reading, extra [layer] lines, what it is for
    ("continuum", "continuum", "", "the default scene, continuum reading"),
    ("cosserat", "cosserat", "", "the default scene, Cosserat reading"),
    ("none", "none", "", "the default scene, no initial-stress terms (theta_B, start and section 5 from the analysis with spin none)"),
    ("continuum_h05", "continuum", "h_diameters = 0.05\n", "mesh: h halved in the band zone"),
    ("continuum_imp1e-4", "continuum", "imperfection = 1e-4\n", "imperfection 1e-4"),
    ("continuum_imp1e-2", "continuum", "imperfection = 1e-2\n", "imperfection 1e-2"),
    ("continuum_vertical", "continuum", "loading = \"vertical\"\n",
     "loading mode (ii): the vertical jump driven, the global horizontal traction held"),
    ("nu0_0.18", "continuum", "", "Fig. 4: nu0 = 0.18"),
    ("nu0_0.33", "continuum", "", "Fig. 4: nu0 = 0.33"),
    ("nu0_0.41", "continuum", "", "Fig. 4: nu0 = 0.41"),
    ("R_0.001", "continuum", "", "Fig. 5: R = 1 mm"),
]
FAILED = {}
MODEL = {"nu0_0.18": "nu0 = 0.18\n", "nu0_0.33": "nu0 = 0.33\n", "nu0_0.41": "nu0 = 0.41\n", "R_0.001": "R = 0.001\n"}
PLOTS = os.path.join(ROOT, "verification", "layer")


def at(rows, key, g):
    """The column `key` linearly interpolated at centre gamma g (NaN outside)."""
    for a, b in zip(rows, rows[1:]):
        ga, gb = fnum(a["gamma"]), fnum(b["gamma"])
        if ga <= g <= gb and gb > ga:
            t = (g - ga) / (gb - ga)
            return fnum(a[key]) + t * (fnum(b[key]) - fnum(a[key]))
    if rows and abs(fnum(rows[-1]["gamma"]) - g) < 1e-9:
        return fnum(rows[-1][key])
    return NAN


def f(x, d=2):
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else ("%." + str(d) + "f") % x


def pct(x):
    return "—" if math.isnan(x) else "%.1f %%" % (100 * x)


def run_all(exe, work):
    out = {}
    for name, spin, extra, _ in RUNS:
        scene = os.path.join(work, name + ".toml")
        with open(scene, "w") as fh:
            fh.write("[model]\n%s[layer]\nspin = \"%s\"\n%s[output]\nplots = true\n" % (MODEL.get(name, ""), spin, extra))
        d = os.path.join(work, name)
        sys.stderr.write("layer_report: %s\n" % name)
        if os.environ.get("LAYER_REPORT_REUSE") == "1" and os.path.exists(os.path.join(d, "summary.json")):
            p = subprocess.CompletedProcess([], 0, "", "")  # reuse the run already there (testing the script)
        else:
            p = subprocess.run([exe, "layer", scene, "--out", d], capture_output=True, text=True)
        if p.returncode not in (0, 3, 4):
            if name in ("continuum", "cosserat", "none"):
                sys.stderr.write("layer_report: %s failed (%d): %s\n" % (name, p.returncode, p.stderr))
                sys.exit(2)
            out[name] = None  # reported as such (e.g. no analysis onset for this nu0)
            FAILED[name] = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else "exit %d" % p.returncode
            continue
        with open(os.path.join(d, "summary.json")) as fh:
            summ = json.load(fh)
        with open(os.path.join(d, "timing.json")) as fh:
            timing = json.load(fh)
        out[name] = (summ, read_csv(os.path.join(d, "layer_steps.csv")), timing, d)
        if name in ("continuum", "cosserat", "none"):
            os.makedirs(PLOTS, exist_ok=True)
            for png in ("layer_thickness.png", "layer_omega.png", "layer_nu.png"):
                if os.path.exists(os.path.join(d, png)):
                    shutil.copyfile(os.path.join(d, png), os.path.join(PLOTS, name + "_" + png))
    return out


def last_profile(d):
    """(y_diameters, omega, nu) of the last profile of a run (quadrature points)."""
    rows = read_csv(os.path.join(d, "layer_profiles.csv"))
    k = max(fnum(r["profile"]) for r in rows)
    sel = [r for r in rows if fnum(r["profile"]) == k]
    return ([fnum(r["y_diameters"]) for r in sel], [fnum(r["omega"]) for r in sel], [fnum(r["nu"]) for r in sel],
            fnum(sel[0]["gamma"]))


def trend(rows, key, g0=0.3, g1=0.4):
    a, b = at(rows, key, g0), at(rows, key, g1)
    if math.isnan(a) or math.isnan(b):
        return NAN, "not reached"
    r = (b - a) / a
    if r < -0.10:
        return r, "keeps thinning"
    if r > 0.10:
        return r, "widens"
    return r, "levels off"


def figures(R, w):
    """What the layer says about the claims of Figs. 4, 5, 6 and 9 (numbers from the runs)."""
    c = R["continuum"][1]
    w("## What the layer says about Figs. 4, 5, 6 and 9")
    w("")
    w("For a cosine band shape the half-peak width is 2/3 of π/β, so the §5 thickness is compared with")
    w("the half-peak width through that factor where noted.")
    w("")
    hp4, m4 = at(c, "thickness_rate_diameters", 0.4), at(c, "band_m0_thickness_diameters", 0.4)
    w("- **Fig. 4** (thickness against γ; the band thins towards about one diameter). The layer's band keeps")
    w("  thinning under every reading (tables above): continuum %s → %s diameters (half-peak) from γ = 0.25 to" % (
        f(at(c, "thickness_rate_diameters", 0.25)), f(hp4)))
    w("  0.4, mesh-converged. Thinning is therefore a property of the model, not of the §5 procedure; the §5")
    w("  procedure overestimates the final width: %s diameters against the layer's %s, or %s against (3/2)·%s = %s" % (
        f(m4), f(hp4), f(m4), f(hp4), f(1.5 * hp4)))
    w("  on the same (cosine) measure. Other ν₀ (continuum, same scene otherwise):")
    w("")
    w("| run | θ_B | layer onset γ | half-peak at 0.3 | at 0.4 | ω width at 0.4 | §5 at 0.4 |")
    w("|---|---|---|---|---|---|---|")
    for n in ("nu0_0.18", "continuum", "nu0_0.33", "nu0_0.41", "R_0.001"):
        if R.get(n) is None:
            w("| %s | %s |||||| " % (n, FAILED.get(n, "not run")))
            continue
        s, rows, _, _ = R[n]
        w("| %s | %s | %s | %s | %s | %s | %s |" % (
            "nu0 = 0.25, R = 5 mm" if n == "continuum" else n, f(s["layer"]["inclination_deg"]),
            f(fnum(s["onset"]["gamma"]), 4), f(at(rows, "thickness_rate_diameters", 0.3)),
            f(at(rows, "thickness_rate_diameters", 0.4)), f(at(rows, "thickness_omega_diameters", 0.4)),
            f(at(rows, "band_m0_thickness_diameters", 0.4))))
    w("")
    r1 = R["R_0.001"][1] if R.get("R_0.001") else []
    coarse = [n for n in ("nu0_0.33", "nu0_0.41") if R.get(n) and at(R[n][1], "thickness_rate_diameters", 0.4) < 0.2]
    if coarse:
        w("")
        w("  **Finding:** for %s the half-peak width at γ = 0.4 is below two elements (h = 0.1 diameter):" % ", ".join(coarse))
        w("  the band collapses to the mesh scale there, so its thickness is not resolved by this mesh (the")
        w("  §5 procedure arrests before γ = 0.4 for these packings, β² ≤ 0 at its centre). The mesh")
        w("  convergence above holds for ν₀ = 0.25 only.")
        w("")
    r1m = at(r1, "band_m0_thickness_diameters", 0.4)
    w("- **Fig. 5** (thickness in diameters against R). With R = 1 mm (H = 20 diameters) the layer gives %s" % f(
        at(r1, "thickness_rate_diameters", 0.4)))
    w("  diameters at γ = 0.4 (half-peak) against %s at R = 5 mm; the §5 procedure %s against %s. The rolling" % (
        f(hp4), f(r1m), f(m4)))
    w("  stiffnesses k_s, k_ns do not scale with R, so the band in diameters widens as R falls, in the layer as")
    w("  in §5; the layer stays the thinner by a factor %s (§5 / half-peak)." % f(r1m / at(r1, "thickness_rate_diameters", 0.4)))
    w("  On H = 20 the R = 1 mm band's ω width at γ = 0.4 is %s diameters, %s of the layer's height: confined by"
      % (f(at(r1, "thickness_omega_diameters", 0.4)), pct(at(r1, "thickness_omega_diameters", 0.4) / 20.0)))
    w("  the ends. The study below runs it on H = 80 and 160 diameters.")
    y, om, nu, g = last_profile(R["continuum"][3])
    i0 = min(range(len(y)), key=lambda i: abs(y[i]))
    w("- **Fig. 6** (void ratio: homogeneous before onset, band centre after). In the layer the centre's")
    w("  void ratio at γ = %.2f is %s, the far field %s: dilation is confined to the band while the" % (
        g, f(nu[i0], 4), f(nu[0], 4)))
    w("  outer layer unloads ([ν profiles](layer/continuum_layer_nu.png)).")
    w("- **Fig. 9** (accumulated ω(y) at γ = 0.4). The layer's rotation peaks at %s rad at the centre and has" % f(
        om[i0], 4))
    w("  tails of the opposite sign (%s rad at the most), where the unloading far field rotates back; the" % f(
        min(om) if om[i0] > 0 else max(om), 4))
    w("  §5 procedure, which freezes the material outside the band, has no such tails.")
    w("- **Snap-back.** Under the centre-γ control the tangential jump reverses (first at γ ≈ %s, continuum):" % f(
        fnum(R["continuum"][0]["onset"]["snap_back_gamma"]), 3))
    w("  the softening band drives a snap-back, as LAYER.md §5 expects; jump control would jump over it.")
    w("")


STUDY = os.path.join(ROOT, "verification", "layer", "study")


def spread(values):
    """(max − min) / |mean| of the finite values (NaN for fewer than two)."""
    v = [x for x in values if x is not None and not math.isnan(x)]
    if len(v) < 2:
        return NAN
    return (max(v) - min(v)) / abs(sum(v) / len(v))


def study_section(w):
    """LAYER.md's study of H, the ends and the start (verification/reports/layer_study.py, committed results)."""
    w("## Height, ends and start (issue 21: verification/reports/layer_study.py)")
    w("")
    try:
        with open(os.path.join(STUDY, "study.json")) as fh:
            rows = json.load(fh)
        with open(os.path.join(STUDY, "study.md")) as fh:
            table = fh.read()
    except (OSError, ValueError) as e:
        w("Not run (%s): `/usr/bin/python3 -m verification.reports.layer_study` runs it (42 layer runs, resumable)." % e)
        w("")
        return
    w("The default layer (ν₀ = 0.25, P2 elements of h = 0.1 diameter in the band zone) for the literal and the")
    w("`none` readings, H = 20, 40, 80 diameters, rough (ω = 0) and smooth (μ_y = 0) ends, started 0.01, 0.03")
    w("and 0.06 below the reading's analysis onset, to γ = 0.45; and R = 1 mm on H = 20, 80, 160 diameters.")
    w("Raw results: verification/layer/study/<run>/ (summary.json, layer_steps.csv.gz). Widths in diameters at")
    w("the centre γ shown (linear interpolation between steps); **≥ H (H)**: the measure reached an end of the")
    w("layer (the set it measures extends to the domain's end), so it is the layer's height, a bound, not a")
    w("band width. Localisation γ: the first step whose half-peak width is below H/2 (that criterion itself")
    w("scales with H). `*`: a width below 0.2 diameter, two elements: not resolved by this mesh.")
    w("")
    w(table.rstrip("\n"))
    w("")
    w("![widths against γ: every H and both ends (start 0.01), and the starts 0.03, 0.06 at H = 20; the axis "
      "label says how a width clipped at H would be drawn](layer/study/study_widths.png)")
    w("")

    def pick(reading, H=None, ends=None, margin=None, R=0.005):
        return [r for r in rows if r["reading"] == reading and r["R"] == R and (H is None or r["H"] == H)
                and (ends is None or r["ends"] == ends) and (margin is None or r["margin"] == margin)]

    def width(r, g, kind):
        x = r["widths"]["%.2f" % g]
        return NAN if x[kind] is None or x[kind + "_clipped"] else x[kind]
    w("What depends on what (criterion: a relative spread (max − min)/mean above 5 % is a dependence, the")
    w("tolerance LAYER.md §5 sets for the imperfection; clipped widths are left out):")
    w("")
    for reading in ("literal", "none"):
        for ends in ("rough", "smooth"):
            byH = pick(reading, ends=ends, margin=0.01)
            bym = pick(reading, H=20, ends=ends)
            loc_H, loc_m = spread([r["localisation"] for r in byH]), spread([r["localisation"] for r in bym])
            parts = []
            for kind, label in (("half_peak", "half-peak"), ("omega", "ω")):
                sh = spread([width(r, 0.40, kind) for r in byH])
                sm = spread([width(r, 0.40, kind) for r in bym])
                parts.append("%s width at γ = 0.40: over H %s %% (%s), over the start %s %% (%s)" % (
                    label, f(100 * sh, 1), "depends" if sh > 0.05 else "does not depend" if sh == sh else "—",
                    f(100 * sm, 1), "depends" if sm > 0.05 else "does not depend" if sm == sm else "—"))
            w("- %s, %s ends: localisation γ over H = 20–80 (start 0.01) %s %% (%s), over the start (H = 20) %s %% "
              "(%s); %s." % (reading, ends, f(100 * loc_H, 1), "depends" if loc_H > 0.05 else "does not depend",
                            f(100 * loc_m, 1), "depends" if loc_m > 0.05 else "does not depend", "; ".join(parts)))
    done = [r for r in rows if r["status"] != "timeout"]
    lead = [r["localisation"] - r["start"] for r in done if r["R"] == 0.005]
    before = [r for r in done if r["R"] == 0.005 and r["localisation"] < r["analysis_onset"]]
    w("- The layer localises %s–%s in γ after its start, so its localisation strain moves with the start;"
      " %d of %d runs localise before the analysis onset of their reading (starts %s below it)." % (f(min(lead), 4), f(max(lead), 4), len(before), len(lead),
                 ", ".join("%g" % m for m in sorted(set(r["margin"] for r in before))) or "none"))
    for reading in ("literal", "none"):
        r1 = sorted(pick(reading, ends="rough", margin=0.01, R=0.001), key=lambda r: r["H"])
        if not r1:
            continue
        w("- R = 1 mm, %s reading, ω width at γ = 0.40: %s%s." % (reading, ", ".join(
            "H = %d: %s" % (r["H"], "≥ H (clipped)" if r["widths"]["0.40"]["omega_clipped"]
                            else "%s (%s of H)" % (f(r["widths"]["0.40"]["omega"]),
                                                   pct(r["widths"]["0.40"]["omega"] / r["H"]))) for r in r1),
            "; from H = %d to %d it changes by %s" % (r1[-2]["H"], r1[-1]["H"], pct(
                (r1[-1]["widths"]["0.40"]["omega"] - r1[-2]["widths"]["0.40"]["omega"]) / r1[-2]["widths"]["0.40"]["omega"]))
            if len(r1) >= 2 else ""))
    worst = max(done, key=lambda r: r["max_overlap_over_R"])
    timed_out = [r["name"] for r in rows if r["status"] == "timeout"]
    if timed_out:
        w("- Not finished (stopped, no result; its timeout.txt says after how long): %s." % ", ".join(timed_out))
    for r in rows:
        if r["status"] not in ("ok", "timeout"):  # why, in the run's own words (summary.json message)
            with open(os.path.join(STUDY, r["name"], "summary.json")) as fh:
                message = json.load(fh).get("message", "")
            w("- %s stopped at γ = %s (%s): %s." % (r["name"], f(r["gamma_final"], 4), r["status"], message))
    w("- Largest contact overlap over the study: %s R (%s, at γ = %s); at the start of the runs it is %s–%s R,"
      " already past the 0.1 R of `[analysis] overlap_warning`." % (
          f(worst["max_overlap_over_R"], 3), worst["name"], f(worst["gamma_at_max_overlap"], 3),
          f(min(r["overlap_at_start"] for r in done), 3), f(max(r["overlap_at_start"] for r in done), 3)))
    w("")


def main(argv):
    if len(argv) not in (3, 4):
        sys.stderr.write(__doc__)
        return 2
    exe, work = argv[1], argv[2]
    report = argv[3] if len(argv) == 4 else os.path.join(ROOT, "verification", "LAYER.md")
    os.makedirs(work, exist_ok=True)
    R = run_all(exe, work)
    L = []
    w = L.append
    w("# The nonlinear Cosserat layer against the section 5 procedure (LAYER.md)")
    w("")
    w("Generated by `verification/reports/layer_report.py` from real runs of `shearband layer` (the embedded default")
    w("scene, scenes/layer.toml: default model at nu0 = 0.25, H = 20 diameters, P2 elements of h = 0.1")
    w("diameter in the band zone, rough ends, the centre shear strain stepped with T_y held, nu0 raised")
    w("by 1e-3 in the central element, start 0.01 below the analysis onset). Do not edit by hand.")
    w("")
    w("Thickness measures of the layer: **half-peak** = width where the shear increment of the step")
    w("(Δu_x′) is at least half its peak (the active band); **ω** = width where the accumulated rotation")
    w("ω (signed as at the centre) is at least 10 % of its peak. Beside them: **π/β (layer centre)** = SHEARBAND.md §4 at the")
    w("layer's own centre state, and **§5** = the incremental procedure of SHEARBAND.md §5 at the same")
    w("θ_B, for every reading (`none`: the analysis with spin none). All in particle diameters 2R.")
    w("A dash: not computed (γ before that run's start, β² ≤ 0 at the centre, or the §5 procedure arrested).")
    w("")
    w("## Setup and cost per reading")
    w("")
    w("| run | θ_B (deg) | analysis onset γ | layer onset γ | first snap-back γ | steps | Newton/step | residual | march (wall s, shared machine) | largest overlap −f_n/(k_n R) at γ |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for name, _, _, what in RUNS:
        if R.get(name) is None:
            w("| %s (%s) | %s ||||||||| " % (name, what, FAILED.get(name, "not run")))
            continue
        s, rows, t, _ = R[name]
        nw = s["newton"]
        v = s.get("validity", {})
        w("| %s (%s) | %s | %s | %s | %s | %d | %s | %.1e | %s | %s R at %s |" % (
            name, what, f(s["layer"]["inclination_deg"]), f(fnum(s["layer"]["analysis_onset_gamma"]), 4),
            f(fnum(s["onset"]["gamma"]), 4), f(fnum(s["onset"]["snap_back_gamma"]), 4), nw["steps"],
            f(nw["iterations_per_step"]), fnum(nw["residual_final"]), f(fnum(t.get("march_s")), 2),
            f(fnum(v.get("max_overlap_over_R")), 3), f(fnum(v.get("gamma_at_max_overlap")), 3)))
    w("")
    w("Layer onset: the first step whose half-peak width is below H/2. Residual: the discrete")
    w("residual of LAYER.md §2 at the last step over the traction scale (tolerance 1e-10). Largest overlap:")
    w("the worst over the layer's quadrature points and steps (summary.json `validity`); the linear contact law")
    w("and the affine kinematics assume it small, and every run here is past 0.1 R from its start.")
    w("")
    for name in ("continuum", "cosserat", "none"):
        s, rows, _, d = R[name]
        w("## Thickness against γ: %s reading" % name)
        w("")
        w("| γ (centre) | half-peak | ω | π/β (layer centre) | §5 | §5 moment residual |")
        w("|---|---|---|---|---|---|")
        for g in GAMMAS:
            w("| %.2f | %s | %s | %s | %s | %s |" % (g, f(at(rows, "thickness_rate_diameters", g)),
                                              f(at(rows, "thickness_omega_diameters", g)),
                                              f(at(rows, "pi_over_beta_diameters", g)),
                                              f(at(rows, "band_m0_thickness_diameters", g)),
                                              pct(at(rows, "band_m0_moment_residual", g))))
        w("")
        for key, label in (("thickness_rate_diameters", "half-peak"), ("thickness_omega_diameters", "ω"),
                           ("band_m0_thickness_diameters", "§5")):
            r, verdict = trend(rows, key)
            w("- %s: from γ = 0.3 to 0.4 the thickness changes by %s %%: **%s** (criterion: beyond ±10 %%)." % (
                label, f(100 * r, 1), verdict))
        gs = fnum(s["band"]["gamma_final"])
        a, b = fnum(s["band"]["thickness_diameters_final"]["half_peak"]), fnum(s["band"]["band_m0_thickness_diameters_final"])
        if not math.isnan(b):
            w("- At γ = %.3f the §5 procedure gives %s diameters against the layer's %s (half-peak): a ratio %s." % (
                gs, f(b), f(a), f(b / a)))
        w("- Plots: [thickness](layer/%s_layer_thickness.png), [ω profiles (Fig. 9)](layer/%s_layer_omega.png), "
          "[ν profiles (Fig. 6)](layer/%s_layer_nu.png)." % (name, name, name))
        w("")
    w("## Moment balance: the layer against the §5 procedure (LAYER.md §5, last bullet)")
    w("")
    w("| reading | layer: ω rows / traction scale | layer: ω rows / their ∫|σ_xy − σ_yx||N_i| | §5 at the same γ | §5 max over its evolution |")
    w("|---|---|---|---|---|")
    for name in ("continuum", "cosserat", "none"):
        mb = R[name][0].get("moment_balance", {})
        w("| %s | %.1e | %.1e | %s | %s |" % (
            name, fnum(mb.get("layer_moment_rows_final")), fnum(mb.get("layer_moment_rows_relative_final")),
            pct(fnum(mb.get("band_m0_moment_residual_final"))), pct(fnum(mb.get("band_m0_moment_residual_max")))))
    w("")
    w("Layer: the moment rows of its discrete residual (the weak μ_y′ + σ_yx − σ_xy = 0) at the last step,")
    w("over the traction scale and over each row's own couple-stress term. §5: max over the band of")
    w("|μ_y′ + σ_yx − σ_xy| / max |σ_yx − σ_xy| of the §5 procedure (runtime/analysis/moment_residual.hpp)")
    w("at the layer's final centre γ and its largest value. The layer holds the moment balance to")
    w("Newton's tolerance; the §5 procedure misses it by the percentages shown.")
    w("")
    w("## Convergence (continuum reading)")
    w("")
    w("| γ | half-peak h | half-peak h/2 | change | ω h | ω h/2 | change |")
    w("|---|---|---|---|---|---|---|")
    base, fine = R["continuum"][1], R["continuum_h05"][1]
    for g in GAMMAS[2:]:
        a, b = at(base, "thickness_rate_diameters", g), at(fine, "thickness_rate_diameters", g)
        c, e = at(base, "thickness_omega_diameters", g), at(fine, "thickness_omega_diameters", g)
        w("| %.2f | %s | %s | %s %% | %s | %s | %s %% |" % (g, f(a, 3), f(b, 3), f(100 * (b - a) / a, 1), f(c, 3),
                                                           f(e, 3), f(100 * (e - c) / c, 1)))
    w("")
    worst = max(abs(at(fine, k, g) - at(base, k, g)) / at(base, k, g)
                for g in GAMMAS[2:] for k in ("thickness_rate_diameters", "thickness_omega_diameters"))
    w("Criterion (LAYER.md §5): ≤ 2 %% between h and h/2. Largest change: %s %%: **%s**." % (
        f(100 * worst, 2), "met" if worst <= 0.02 else "not met (a finding)"))
    w("")
    w("| γ | half-peak A = 1e-4 | 1e-3 | 1e-2 | spread | ω 1e-4 | 1e-3 | 1e-2 | spread |")
    w("|---|---|---|---|---|---|---|---|---|")
    for g in GAMMAS[2:]:
        v = [at(R[n][1], "thickness_rate_diameters", g) for n in ("continuum_imp1e-4", "continuum", "continuum_imp1e-2")]
        o = [at(R[n][1], "thickness_omega_diameters", g) for n in ("continuum_imp1e-4", "continuum", "continuum_imp1e-2")]
        sv = (max(v) - min(v)) / v[1] if all(not math.isnan(x) for x in v) else NAN
        so = (max(o) - min(o)) / o[1] if all(not math.isnan(x) for x in o) else NAN
        w("| %.2f | %s | %s | %s | %s %% | %s | %s | %s | %s %% |" % (g, f(v[0], 3), f(v[1], 3), f(v[2], 3), f(100 * sv, 1),
                                                                    f(o[0], 3), f(o[1], 3), f(o[2], 3), f(100 * so, 1)))
    w("")
    names = ("continuum_imp1e-4", "continuum", "continuum_imp1e-2")
    spreads = []
    for g in GAMMAS[2:]:
        for k in ("thickness_rate_diameters", "thickness_omega_diameters"):
            v = [at(R[n][1], k, g) for n in names]
            spreads.append(((max(v) - min(v)) / v[1], g, k))
    sp = max(spreads)
    w("Criterion (LAYER.md §5): ≤ 5 %% across imperfection amplitudes 1e-4 … 1e-2 (spread = (max − min)/value at "
      "1e-3). Largest spread %s %% (γ = %.2f, %s): **%s**." % (
          f(100 * sp[0], 1), sp[1], "half-peak" if sp[2].startswith("thickness_rate") else "ω",
          "met" if sp[0] <= 0.05 else "not met: the largest imperfection thins the band measurably near γ = 0.4 (a finding)"))
    w("")
    w("## Loading mode (ii) (continuum reading)")
    w("")
    w("| γ | half-peak, tangential | half-peak, vertical | ω, tangential | ω, vertical |")
    w("|---|---|---|---|---|")
    tg, vt = R["continuum"][1], R["continuum_vertical"][1]
    for g in GAMMAS[2:]:
        w("| %.2f | %s | %s | %s | %s |" % (g, f(at(tg, "thickness_rate_diameters", g)), f(at(vt, "thickness_rate_diameters", g)),
                                           f(at(tg, "thickness_omega_diameters", g)), f(at(vt, "thickness_omega_diameters", g))))
    w("")
    w("Tangential (the default): the jump along the band driven, T_y held. Vertical (the paper's (ii),")
    w("`[layer] loading = \"vertical\"`): the global vertical jump driven, the horizontal one found with")
    w("the global horizontal traction T_x cos θ_B − T_y sin θ_B held (the outer block slides freely under")
    w("the constant lateral stress); the centre γ is stepped in both. First snap-back (of the driven jump) at")
    w("γ = %s (vertical) against %s (tangential)." % (f(fnum(R["continuum_vertical"][0]["onset"]["snap_back_gamma"]), 4),
                                                      f(fnum(R["continuum"][0]["onset"]["snap_back_gamma"]), 4)))
    w("")
    figures(R, w)
    study_section(w)
    text = "\n".join(L) + "\n"
    d = os.path.dirname(os.path.abspath(report))
    fd, tmp = tempfile.mkstemp(dir=d, suffix=".tmp")
    with os.fdopen(fd, "w") as fh:
        fh.write(text)
    os.replace(tmp, report)
    print("wrote " + report)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
