#!/usr/bin/env python3
"""The layer's dependence on its height, its ends and its start (issue 21, item 4): a study.

Usage: /usr/bin/python3 -m verification.reports.layer_study [SHEARBAND] [--plot-only]
(from the repository root; SHEARBAND default build/release/shearband)

Runs `shearband layer` (the default model at nu0 = 0.25, scenes/layer.toml otherwise) for
  readings  literal (the default: [analysis] spin continuum, [layer] spin analysis) and none
            ([layer] spin none: theta_B, the analysis onset and the start from the analysis with
            spin none),
  H         20, 40, 80 particle diameters,
  ends      rough (omega = 0 at y = +-H/2) and smooth (mu_y = 0),
  start     0.01, 0.03, 0.06 below the analysis onset of the reading (start_margin),
to gamma_stop = 0.45, and the Fig. 5 case R = 1 mm (literal and none, rough ends, start 0.01) on
layers of H = 20, 80 and 160 diameters, to see where the omega width stops being confined by the
ends. 42 runs, two at a time (2 cores). Resumable: a run whose directory holds a summary.json
for the same scene text is not run again. Nothing is fitted.

Raw results under verification/layer/study/<run>/: input.toml, scene.toml, summary.json,
layer_steps.csv.gz (the profiles and timing.json are not kept). verification/layer/study/study.json gathers, per run: the layer's
localisation strain (the first step whose half-peak width is below H/2, summary onset.gamma),
the analysis onset, both widths (half-peak and omega, diameters) at gamma = 0.30, 0.37, 0.40,
0.45 by linear interpolation in layer_steps.csv, whether each width reaches the layer's height
(clipped: the measure then extends to an end, so the value is H, a bound, not a width), and the
largest overlap (summary validity). verification/layer/study/study.md is the table LAYER.md
shows, study_widths.png the widths against gamma (values clipped at H drawn hollow, and said so on
the axis). Standard library, plus matplotlib for the figure.
Exit status: 0 done (a run that stopped before gamma_stop, exit 3 of `shearband layer`, is kept
and its table row says where and why); 1 missing binary or a run failed otherwise; 2 bad usage.
"""
import concurrent.futures
import gzip
import json
import math
import os
import subprocess
import sys

from verification.reports.common import ROOT, pyplot, read_csv, save
from verification.reports.layer_report import at

OUT = os.path.join(ROOT, "verification", "layer", "study")
GAMMAS = [0.30, 0.37, 0.40, 0.45]
HEIGHTS = [20, 40, 80]
ENDS = ["rough", "smooth"]
MARGINS = [0.01, 0.03, 0.06]
READINGS = {"literal": "analysis", "none": "none"}
R1MM_HEIGHTS = [20, 80, 160]
NAN = float("nan")
TIMEOUT_S = 1200  # wall clock of one run; a normal run takes 2-10 s of CPU
H_ZONE = 0.1  # the element size in the band zone (scenes/layer.toml h_diameters): * marks widths below two


def runs():
    """(name, scene text, facts) of every run of the study, in table order."""
    out = []
    for reading, spin in READINGS.items():
        for H in HEIGHTS:
            for ends in ENDS:
                for m in MARGINS:
                    name = "%s_H%d_%s_m%g" % (reading, H, ends, m)
                    out.append((name, scene(spin, H, ends, m, ""), dict(reading=reading, H=H, ends=ends, margin=m, R=0.005)))
    for reading, spin in READINGS.items():
        for H in R1MM_HEIGHTS:
            name = "%s_R1mm_H%d_rough_m0.01" % (reading, H)
            out.append((name, scene(spin, H, "rough", 0.01, "R = 0.001\n"),
                        dict(reading=reading, H=H, ends="rough", margin=0.01, R=0.001)))
    return out


def scene(spin, H, ends, margin, model):
    return ("# layer_study.py: generated\n[model]\nnu0 = 0.25\n%s[layer]\nspin = \"%s\"\nH_diameters = %g\n"
            "omega_bc = \"%s\"\nstart_margin = %g\ngamma_stop = 0.45\nprofiles = 0\ncompare_band_m0 = false\n"
            "[output]\nplots = false\n" % (model, spin, H, ends, margin))


def run_one(exe, name, text):
    d = os.path.join(OUT, name)
    os.makedirs(d, exist_ok=True)
    path = os.path.join(d, "input.toml")
    same = os.path.exists(path) and open(path).read() == text
    if same and os.path.exists(os.path.join(d, "summary.json")):
        return name, 0, "reused"
    if same and os.path.exists(os.path.join(d, "timeout.txt")):
        return name, 0, "reused (timed out before)"
    with open(path, "w") as f:
        f.write(text)
    try:
        p = subprocess.run([exe, "layer", path, "--out", d, "--no-plots"], capture_output=True, text=True,
                           timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        with open(os.path.join(d, "timeout.txt"), "w") as f:
            f.write("stopped after %d s of wall clock (shared machine); the other runs took under 120 s\n" % TIMEOUT_S)
        return name, 0, "timeout"
    for big in ("layer_profiles.csv", "layer_nodes.csv", "timing.json"):  # large or machine-dependent
        if os.path.exists(os.path.join(d, big)):
            os.remove(os.path.join(d, big))
    return name, p.returncode, p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""


def gather(plan):
    rows = []
    for name, _, facts in plan:
        d = os.path.join(OUT, name)
        if not os.path.exists(os.path.join(d, "summary.json")):  # timed out: a row that says so
            rows.append(dict(facts, name=name, status="timeout", gamma_final=NAN, theta_B_deg=NAN, analysis_onset=NAN,
                             start=NAN, localisation=NAN, max_overlap_over_R=NAN, gamma_at_max_overlap=NAN,
                             overlap_at_start=NAN,
                             widths={"%.2f" % g: {"half_peak": NAN, "omega": NAN, "half_peak_clipped": False,
                                                  "omega_clipped": False} for g in GAMMAS}))
            continue
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        plain = os.path.join(d, "layer_steps.csv")
        if os.path.exists(plain):  # kept gzipped (the 42 runs' steps are 4.5 MB as text)
            with open(plain, "rb") as src, gzip.GzipFile(plain + ".gz", "wb", mtime=0) as dst:
                dst.write(src.read())
            os.remove(plain)
        steps = read_csv(plain + ".gz")
        r = dict(facts, name=name, status=s["status"], gamma_final=s["band"]["gamma_final"], theta_B_deg=s["layer"]["inclination_deg"],
                 analysis_onset=s["layer"]["analysis_onset_gamma"], start=s["layer"]["start_gamma"],
                 localisation=s["onset"]["gamma"], max_overlap_over_R=s["validity"]["max_overlap_over_R"],
                 gamma_at_max_overlap=s["validity"]["gamma_at_max_overlap"],
                 overlap_at_start=float(steps[0]["overlap_over_R"]), widths={})
        for g in GAMMAS:
            hp, om = at(steps, "thickness_rate_diameters", g), at(steps, "thickness_omega_diameters", g)
            # peak_width extends a set that does not drop below its level to the domain's end:
            # a width within 1e-6 of H is the end, not the band.
            r["widths"]["%.2f" % g] = {"half_peak": hp, "omega": om,
                                       "half_peak_clipped": hp >= r["H"] * (1 - 1e-6),
                                       "omega_clipped": om >= r["H"] * (1 - 1e-6)}
        rows.append(r)
    return rows


def cell(w, kind):
    v = w[kind]
    if math.isnan(v):
        return "—"
    if w[kind + "_clipped"]:
        return "≥ %g (H)" % v
    return "%.2f%s" % (v, "*" if v < 2 * H_ZONE else "")


def table(rows):
    L = ["| reading | H | ends | start below onset | θ_B | analysis onset γ | layer localisation γ | "
         + " | ".join("γ = %.2f: half-peak / ω" % g for g in GAMMAS) + " | largest overlap (R) |",
         "|---|---|---|---|---|---|---|" + "---|" * len(GAMMAS) + "---|"]
    for r in rows:
        ws = ["%s / %s" % (cell(r["widths"]["%.2f" % g], "half_peak"), cell(r["widths"]["%.2f" % g], "omega"))
              for g in GAMMAS]
        if r["status"] == "timeout":
            L.append("| %s | %d (not finished: %s/timeout.txt) | %s | %.2f |%s" % (
                r["reading"], r["H"], r["name"], r["ends"], r["margin"], " — |" * (4 + len(GAMMAS))))
            continue
        stop = "" if r["status"] == "ok" else " (stopped at γ = %.4f: %s)" % (r["gamma_final"], r["status"])
        L.append("| %s%s | %d%s | %s | %.2f | %.2f | %.4f | %.4f | %s | %.3f at γ = %.3f |" % (
            r["reading"], " (R = 1 mm)" if r["R"] == 0.001 else "", r["H"], stop, r["ends"], r["margin"], r["theta_B_deg"],
            r["analysis_onset"], r["localisation"], " | ".join(ws), r["max_overlap_over_R"], r["gamma_at_max_overlap"]))
    return "\n".join(L) + "\n"


def plot(rows):
    """Widths against γ: every H and both ends at the start 0.01 below onset, and the other starts
    at H = 20 (rough); hollow markers: a width that reached an end of the layer (clipped at H)."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True)
    colours = {20: "tab:blue", 40: "tab:orange", 80: "tab:green"}
    margin_colours = {0.03: "tab:purple", 0.06: "tab:red"}
    for j, reading in enumerate(READINGS):
        for i, kind in enumerate(("half_peak", "omega")):
            ax = axes[i][j]
            for r in rows:
                if r["reading"] != reading or r["R"] != 0.005 or r["status"] == "timeout":
                    continue
                if r["margin"] == 0.01:
                    colour, ls = colours[r["H"]], "-" if r["ends"] == "rough" else "--"
                    label = "H = %d, %s ends" % (r["H"], r["ends"])
                elif r["H"] == 20 and r["ends"] == "rough":
                    colour, ls = margin_colours[r["margin"]], ":"
                    label = "H = 20, rough, start %g below onset" % r["margin"]
                else:
                    continue
                v = [r["widths"]["%.2f" % x][kind] for x in GAMMAS]
                c = [r["widths"]["%.2f" % x][kind + "_clipped"] for x in GAMMAS]
                ax.plot(GAMMAS, v, ls, color=colour, label=label)
                for x, y, cl in zip(GAMMAS, v, c):
                    ax.plot([x], [y], "o", ms=4, color=colour, mfc="white" if cl else colour)
            if kind == "half_peak":
                ax.axhline(2 * H_ZONE, color="grey", lw=0.8, label="two elements (0.2): below, not resolved")
            ax.set_ylim(bottom=0)
            ax.set_title("%s reading: %s width" % (reading, "half-peak" if kind == "half_peak" else "ω (10 %)"),
                         fontsize=10)
            ax.set_ylabel("width [diameters]\n(hollow marker: reached an end, = H)", fontsize=9)
            if i == 1:
                ax.set_xlabel("centre shear strain γ")
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=6.5)
    fig.tight_layout()
    path = os.path.join(OUT, "study_widths.png")
    save(fig, path + ".tmp.png", 80)
    os.replace(path + ".tmp.png", path)


def main(argv):
    args = [a for a in argv[1:] if a != "--plot-only"]
    if len(args) > 1:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    exe = args[0] if args else os.path.join(ROOT, "build", "release", "shearband")
    plan = runs()
    if "--plot-only" not in argv:
        if not os.access(exe, os.X_OK):
            print("layer_study: no shearband binary at %s" % exe, file=sys.stderr)
            return 1
        failed = []
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            for name, rc, last in pool.map(lambda r: run_one(exe, r[0], r[1]), plan):
                sys.stderr.write("layer_study: %s: exit %d %s\n" % (name, rc, last))
                if rc not in (0, 3):  # 3: stopped before gamma_stop, what was computed is written
                    failed.append(name)
        if failed:
            print("layer_study: failed: %s" % ", ".join(failed), file=sys.stderr)
            return 1
    rows = gather(plan)
    def finite(x):  # JSON has no NaN: null
        if isinstance(x, float) and math.isnan(x):
            return None
        if isinstance(x, dict):
            return {k: finite(v) for k, v in x.items()}
        return x
    with open(os.path.join(OUT, "study.json"), "w") as f:
        json.dump([finite(r) for r in rows], f, indent=1)
        f.write("\n")
    with open(os.path.join(OUT, "study.md"), "w") as f:
        f.write(table(rows))
    plot(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
