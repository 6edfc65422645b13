#!/usr/bin/env python3
"""Writes verification/PERFORMANCE.md (to stdout) and its plots from the outputs of
scripts/performance.sh: methods.csv, hard_cases.csv, solver.csv and the programs' logs.

  python3 -m verification.reports.performance_report --dir verification/performance --build build/release [--quick 0|1]
  python3 -m verification.reports.performance_report --methods-plot methods.csv speed_vs_error.png
"""
import argparse
import datetime
import os
import platform
import re
import subprocess
import sys

from verification.reports import common
from verification.reports.common import read_csv, save


def fmt(x):
    """A measured number in a table: 3 significant digits, scientific outside [1e-2, 1e4)."""
    v = float(x)
    if v != v:
        return "—"
    return f"{v:.2e}" if (v != 0 and (abs(v) < 1e-2 or abs(v) >= 1e4)) else f"{v:.3g}"


def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True, check=False).stdout.strip()
    except OSError:
        return ""


def cache_value(build, key):
    try:
        with open(os.path.join(build, "CMakeCache.txt")) as f:
            for line in f:
                if line.startswith(key + ":"):
                    return line.split("=", 1)[1].strip()
    except OSError:
        pass
    return "?"


def plot_methods(methods, png, plt):
    """The speed-against-error plot of bench_methods' CSV rows: one curve per method."""
    colours = {"closed-form": "k", "closed-form-general": "0.5", "gauss-kronrod": "tab:blue",
               "tanh-sinh": "tab:orange", "fixed": "tab:green", "multiprecision": "tab:red"}
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, what in zip(axes, ["s", "s+J"]):
        for fam, c in colours.items():
            rows = [r for r in methods if r["family"] == fam and r["what"] == what]
            if not rows:
                continue
            x = [float(r["us_median"]) for r in rows]
            # the referee's own error is 0: plot it at 1e-17 (the floor of the axis)
            y = [max(float(r["sigma_max"]), 1e-17) for r in rows]
            ax.plot(x, y, "o-", color=c, label=fam)
            for r, xi, yi in zip(rows, x, y):
                if r["setting"]:
                    ax.annotate(r["setting"], (xi, yi), fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("time per state [µs], one core (median)")
        ax.set_title(f"{what}: speed against error")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("σ error, max over the state set")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    save(fig, png, 120)


def plots(d, methods, hard, solver):
    try:
        plt = common.pyplot()
    except ImportError:
        return "matplotlib is not available: no plots were made."
    plot_methods(methods, os.path.join(d, "speed_vs_error.png"), plt)

    fams = ["width", "tangency+", "tangency-", "contact", "magnitude"]
    xlabel = {"width": "target width of the narrowing region [rad]", "tangency+": "δ (loss side)",
              "tangency-": "−δ (contact side)", "contact": "δ (contact sector ~2√δ)", "magnitude": "strain magnitude a"}
    fig, axes = plt.subplots(1, len(fams), figsize=(4 * len(fams), 4), sharey=True)
    meths = sorted({r["method"] for r in hard}, key=[r["method"] for r in hard].index)
    for ax, fam in zip(axes, fams):
        for m in meths:
            rows = [r for r in hard if r["family"] == fam and r["method"] == m]
            x = [abs(float(r["parameter"])) for r in rows]
            y = [max(float(r["sigma_err"]), 1e-17) if float(r["sigma_err"]) == float(r["sigma_err"]) else 1.0 for r in rows]
            ax.plot(x, y, "o-", ms=3, label=m)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(xlabel[fam])
        ax.set_title(fam)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("σ error against the 50-digit referee")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    save(fig, os.path.join(d, "hard_cases.png"), 120)

    fig, ax = plt.subplots(figsize=(6, 4.5))
    grid = [r for r in solver if r["inclination_tol_deg"] == "0.0001" and r["scan_step_deg"] == "0.25"]
    for tol in sorted({r["onset_tol"] for r in grid}, key=float):
        rows = [r for r in grid if r["onset_tol"] == tol]
        ax.plot([float(r["seconds"]) for r in rows], [max(float(r["gamma_err"]), 1e-16) for r in rows], "o-",
                label=f"onset_tol {tol}")
    ax.axhline(1e-8, color="0.5", ls="--", lw=1)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("bifurcation curve wall time [s] (path steps 2e-3 … 1e-4)")
    ax.set_ylabel("|γ − γ_ref| at the minimum")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    save(fig, os.path.join(d, "solver.png"), 120)
    return ""


# What the measurements mean; qualitative, so it stays true when the numbers are rerun.
FINDINGS = """### What the numbers say

- **Region-wise quadrature is the real competitor, and a strong one.** Inside one contact-mode region the
  integrand is a trigonometric polynomial of degree <= 6 (MODEL.md §5), i.e. entire: once the regions are
  known, one Gauss–Kronrod 15 panel per region (plus a few bisections on wide regions) reaches rounding
  level, whatever tolerance is asked above ~1e-12. Its cost is the same region finding as the closed form
  plus ~45–200 integrand calls; the closed form replaces those calls by one kernel call per mode. So for
  s alone the closed form wins by about an order of magnitude, not by 50x: the 50x target presumed a
  quadrature that needs many panels, which this smooth integrand does not. For s + J the quadratures
  must difference their s (12 more evaluations), and the ratio passes 50x — while their J stays at
  ~1e-8, where the closed form's Leibniz-term J is at rounding level.
- **Why s alone misses 0.3 µs** (profile: `bench_kernels`' stage breakdown and callgrind): states with
  one region cost ~0.2 µs, but the ~20% with sliding regions cost ~1.3 µs, almost all of it the roots
  of h_+ and h_- (~0.1 µs each on average, ~0.45 µs where they have roots: a few sin/cos and atan2
  calls per root, 20–30 ns of latency each, in sequence). What would reach it: warm-starting the roots
  from the previous state on a loading path (a stateful API), or vectorised sin/cos (libmvec, needs
  -mavx2: not portable). `-march=native` alone gains 2–4%.
- **Fixed direction sums (no region splitting) converge slowly**: the integrand has kinks (and jumps when
  k_s != k_ns or with the cohesive law) at the region boundaries, which the rule does not see, so the error
  falls like 1/N to 1/N² (N = 36000 still leaves ~1e-9 … 1e-6), and a contact sector narrower than
  2π/N is missed entirely (error 1 in the `contact` family).
- **Gauss–Kronrod at tolerance 1e-14 breaks**: its error estimate |K15 − G7| has a rounding floor near
  1e-15 of the L1 norm, so a tolerance below it is never met and the rule bisects to its depth limit
  (2^15 panels), 2–3 orders of magnitude slower, and reports no convergence for some states. Tanh–sinh
  stops at its own refinement limit instead and is merely slower.
- **Narrow regions are not hard** (`width`, `tangency±`): a region of width w contributes O(w) to the
  integral with a bounded integrand, and the root finder's double-double evaluation places its ends to
  an ulp, so every region-wise method stays at rounding level down to w = 1e-15.
- **Near total loss of contact only the closed form keeps full accuracy** (`contact`): the force
  f_n = f_initial + k_n Δu_n is a difference of two nearly equal numbers (f_n ~ δ f_initial), so in
  double the pointwise law itself loses ~log10(1/δ) digits, whatever the integration (the error
  ~0.7 eps/δ of every quadrature here; the referee evaluates the same double inputs in 50 digits).
  The closed form detects the case (every contact force below 1/32 of the terms of h_c, a bound
  from h_c's harmonics: `runtime/core/compensated.hpp`) and then recomputes in double-double:
  h_c and its q-derivatives (generated kernel templates), the region boundaries (Newton on that h,
  kept in double-double: ulp(π/2) alone is 1e-10 of a sector 2e-6 wide, first order in the
  moments), the harmonic basis, the region kernels and the Leibniz terms. So it stays at rounding
  level down to δ = 1e-15 (tests/test_hard_cases.cpp checks σ, μ <= 1e-13 and J <= 1e-9 down to
  δ = 1e-12). Its cost: ~40 µs (s) and ~85 µs (s and J) on a state that takes it, 1 in 2000 of
  bench_kernels' states, so within noise to +5% on the all-states average (bench_kernels'
  "compensated path", on against off; two runs on 2026-12-16: s 1.010 and 0.996, s and J 1.050
  and 1.025). The 10⁶-state sweep (`gt_verify_sweep`, which evaluates
  every state both ways against one reference): without it max σ error 1.11e-12 (5007 ulp), p99
  1.6e-15 (7.21 ulp), 13 states above 1e-13, all of this kind; with it max 1.37e-14 (61.6 ulp),
  p99 1.6e-15 (7.20 ulp), μ max 5.9e-15 (26.6 ulp), none above 1e-13.
- **Strain magnitude** (`magnitude`) is harmless from 1e-14 to 1e-1: the law is linear per mode, so the
  relative error does not depend on the scale until the mode pattern changes (a = 1e-2, contacts open).
- **Solver level**: the onset γ error is set by `onset_tol` (a tenth of it or less: Brent on a bracket)
  and much less by the path step, so γ to 1e-8 costs one bifurcation curve at the coarsest path step tried.
  The inclination of the minimum is ill-conditioned: γ(θ_B) is flat there (γ'' ≈ 2e-3 per deg²), so a γ
  error δγ moves θ_B by ~√(2δγ/γ''); 1e-4° needs γ to ~1e-11, and no setting gives θ_B better than ~1e-4°
  against a referee that is itself only good to ~1e-5°.
"""


def material_row(text, path, variant):
    """us/state of one variant line of bench_material's table for one path ('biaxial', 'general')."""
    block = text.split(path + " path", 1)
    if len(block) < 2:
        return None
    for line in block[1].splitlines():
        if line.strip().startswith(variant):
            m = re.search(r"\s([0-9.]+)\s+[0-9.]+\s*$", line)
            return float(m.group(1)) if m else None
    return None


def material_section(d, w):
    """The material-point API (bench_material) and the Python module (bench_python.py)."""
    path = os.path.join(d, "bench_material.txt")
    if not os.path.exists(path):
        return
    text = open(path).read()
    w("## Material-point API and warm start\n")
    w("`bench/bench_material.cpp`: `Model::evaluate_point` (no exception, no allocation, caller memory, a "
      "`Status`) against `Model::evaluate`, cold and warm (one `Workspace` per material point, the certificate of "
      "`runtime/core/warm_roots.hpp`), and `evaluate_batch`, on path-like sequences: material points each on its "
      "own loading path of equal increments, visited step by step (all points per step, as a finite-element loop "
      "does), workspaces emptied at the start of every round; interleaved rounds, medians; one-thread variants in "
      "the thread's CPU time, the two-thread batch in wall time.\n")
    w("```\n" + text.rstrip() + "\n```\n")
    targets = [("s", "evaluate_point, warm, s ", 0.25), ("s and J", "evaluate_point, warm, s and J", 0.40)]
    for p in ("biaxial", "general"):
        cells = []
        for what, variant, target in targets:
            v = material_row(text, p, variant)
            if v is not None:
                cells.append(f"{what} {v:.3f} µs ({'met' if v <= target else 'missed'}: target ≤ {target} µs)")
        if cells:
            w(f"- {p} path, warm: " + "; ".join(cells))
    w("")
    py = os.path.join(d, "bench_python.txt")
    if os.path.exists(py):
        w("### The Python module's batch against the C++ batch\n")
        w("`bench/bench_python.py`: the same `evaluate_batch` on the same states, timed inside the module (C++) and "
          "as a user calls it (`Model.evaluate`: conversion, output arrays, the GIL released); fastest of interleaved "
          "rounds. Target: overhead ≤ 10 % at n = 10^5.\n")
        w("```\n" + open(py).read().rstrip() + "\n```\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dir")
    ap.add_argument("--build")
    ap.add_argument("--quick", default="0")
    ap.add_argument("--methods-plot", nargs=2, metavar=("CSV", "PNG"),
                    help="only the speed-against-error plot of one bench_methods CSV (bench_methods --png)")
    a = ap.parse_args()
    if a.methods_plot:
        try:
            plt = common.pyplot()
        except ImportError:
            sys.exit("performance_report: matplotlib is not available: no plot made")
        plot_methods(read_csv(a.methods_plot[0]), a.methods_plot[1], plt)
        return
    if not a.dir or not a.build:
        ap.error("--dir and --build are required (or --methods-plot CSV PNG)")
    d = a.dir
    methods = read_csv(os.path.join(d, "methods.csv"))
    hard = read_csv(os.path.join(d, "hard_cases.csv"))
    solver = read_csv(os.path.join(d, "solver.csv"))
    log = {n: open(os.path.join(d, n + ".txt")).read() for n in ["bench_methods", "bench_kernels", "study_hard_cases",
                                                                  "study_solver"]}
    plot_note = plots(d, methods, hard, solver)
    rel = os.path.relpath(d, "verification")
    o = []
    w = o.append
    w("# Performance: speed against error, and numerical stability on hard cases\n")
    w("<!-- GENERATED by scripts/performance.sh (verification/reports/performance_report.py): do not edit; rerun it. -->\n")
    if a.quick == "1":
        w("**This is a quick smoke run (`--quick`, a small state set): rerun without `--quick` for the real numbers.**\n")
    w("Regenerate everything on this page (CSV, logs, plots and this file) with\n")
    w("```\nscripts/performance.sh\n```\n")
    w("on an otherwise idle machine (each program is pinned to core 0 with `taskset`). Each table is "
      "measured side by side in one run of one program; ratios are of medians taken in that run.\n")
    w("## Machine and build\n")
    cpu = re.search(r"Model name:\s*(.*)", sh("lscpu"))
    w(f"- date: {datetime.date.today().isoformat()}; commit `{sh('git rev-parse --short HEAD') or '?'}`"
      f"{' (tree modified)' if sh('git status --porcelain --untracked-files=no') else ''}")
    w(f"- CPU: {cpu.group(1) if cpu else platform.processor()}, {os.cpu_count()} cores; one core used")
    w(f"- compiler: {sh(cache_value(a.build, 'CMAKE_CXX_COMPILER') + ' --version').splitlines()[0] if cache_value(a.build, 'CMAKE_CXX_COMPILER') != '?' else '?'}")
    w(f"- flags: `{cache_value(a.build, 'CMAKE_CXX_FLAGS_RELEASE')} -std=c++20 -Wall -Wextra -Wpedantic` "
      f"(CMake preset `release`; no `-march`, so the binary is portable)\n")

    w("## Targets of the issue, as measured in this run\n")
    def row(fam, what):
        return next((r for r in methods if r["family"] == fam and r["what"] == what), None)
    def fastest(target, what):
        best = None
        for r in methods:
            if r["what"] != what or r["family"].startswith("closed-form") or r["family"] == "multiprecision":
                continue
            if float(r["sigma_max"]) <= target and (best is None or float(r["us_median"]) < float(best["us_median"])):
                best = r
        return best
    w("| target | measured | verdict |\n|---|---|---|")
    for what, goal in (("s+J", 1.0), ("s", 0.3)):
        r = row("closed-form", what)
        t = float(r["us_median"])
        w(f"| closed form {what} with region finding <= {goal} µs/state | {t:.3g} µs | "
          f"{'met' if t <= goal else f'missed by {t / goal:.1f}x'} |")
    for what in ("s", "s+J"):
        cf = row("closed-form", what)
        target = max(float(cf["sigma_max"]), 1e-12)
        q = fastest(target, what)
        if q:
            ratio = float(q["us_median"]) / float(cf["us_median"])
            w(f"| {what}: >= 50x faster than the fastest double quadrature reaching σ error <= {target:.1e} | "
              f"{ratio:.1f}x ({q['method']}, {fmt(q['us_median'])} µs, σ error {fmt(q['sigma_max'])}) | "
              f"{'met' if ratio >= 50 else f'missed by {50 / ratio:.1f}x'} |")
        else:
            w(f"| {what}: >= 50x faster than the fastest double quadrature reaching σ error <= {target:.1e} | "
              "no quadrature setting reaches it | met (no competitor) |")
    k = re.findall(r"(s\+J|s): kappa = 0 variant ([0-9.]+)x faster", log["bench_methods"])
    for what, ratio in k:
        w(f"| κ = 0 variant measurably faster than the general kernels on κ = 0 states ({what}) | {ratio}x | "
          f"{'met' if float(ratio) >= 1.1 else 'not met (< 1.1x)'} |")
    w("")
    w(FINDINGS)

    w("## The methods\n")
    w("All methods integrate the same pointwise law (the generated integrands of `generator/laws.cpp`); only the "
      "integration differs (`runtime/methods/quadrature.hpp`, `shearband eval --method`).\n")
    w("| method | what it does | its J |\n|---|---|---|")
    w("| closed-form | generated region kernels (κ = 0, χ = 0 variant where it applies) | generated, with Leibniz terms |")
    w("| closed-form-general | the general kernels only | generated |")
    w("| gauss-kronrod:TOL | Boost.Math adaptive Gauss–Kronrod 15 on each contact region (regions by the runtime's root finder) | central differences of its s |")
    w("| tanh-sinh:TOL | Boost.Math tanh–sinh on each contact region | central differences of its s |")
    w("| fixed:N | midpoint sum over N directions, no region splitting (DEM-style binning) | central differences of its s |")
    w("| multiprecision | the 50-digit reference of verification/ (the referee) | 50-digit central differences |\n")
    w("Central differences: 12 more evaluations of s, step 1e-6 of the state's strain scale (at least 1e-10).\n")

    w("## Speed against error (one seeded state set)\n")
    m = re.search(r"bench_methods: (.*)", log["bench_methods"])
    w(f"`bench_methods`: {m.group(1) if m else ''}. Errors against the 50-digit referee: σ as ‖Δσ‖/‖σ‖, μ as "
      "‖Δμ‖/(‖μ‖ + R‖σ‖), J as the worst block error (tests/support/compare.hpp) on the states that have a referee J.\n")
    w(f"![speed against error]({rel}/speed_vs_error.png)\n")
    w("| method | what | states | µs/state median | min–max | σ max | σ p99 | μ max | J max | integrand calls | unconverged |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in methods:
        w(f"| {r['method']} | {r['what']} | {r['states']} | {fmt(r['us_median'])} | {fmt(r['us_min'])}–{fmt(r['us_max'])} | "
          f"{fmt(r['sigma_max'])} | {fmt(r['sigma_p99'])} | {fmt(r['mu_max'])} | {fmt(r['J_max'])} | {r['calls']} | {r['unconverged']} |")
    w("")
    ratios = log["bench_methods"].split("ratios (medians, this run):")
    kappa = re.search(r"(kappa = 0, chi = 0 states only.*?)\n\n", log["bench_methods"], re.S)
    w("Ratios printed by the same run:\n")
    w("```")
    if kappa:
        w(kappa.group(1).strip())
        w("")
    if len(ratios) > 1:
        w(ratios[1].split("wrote")[0].strip())
    w("```\n")
    w("The closed form's own breakdown (`bench_kernels`):\n")
    w("```\n" + log["bench_kernels"].strip() + "\n```\n")

    w("## Solver level\n")
    ref = re.search(r"(gamma = .*)", log["study_solver"])
    w("`study_solver`: the minimum of the bifurcation curve (default parameters) against the solver's settings; "
      "the referee is the same solver at much finer settings (path step 2.5e-5, onset tolerance 1e-13, "
      f"inclination tolerance 1e-6°): {ref.group(1) if ref else ''}.\n")
    w(f"![solver]({rel}/solver.png)\n")
    w("| path_dgamma | onset_tol | inclination_tol [°] | scan step [°] | γ error | θ_B error [°] | wall time [s] | γ to 1e-8 |")
    w("|---|---|---|---|---|---|---|---|")
    for r in solver:
        ok = "yes" if float(r["gamma_err"]) <= 1e-8 else "no"
        w(f"| {r['path_dgamma']} | {r['onset_tol']} | {r['inclination_tol_deg']} | {r['scan_step_deg']} | "
          f"{fmt(r['gamma_err'])} | {fmt(r['theta_err_deg'])} | {float(r['seconds']):.3f} | {ok} |")
    w("")

    w("## Hard cases\n")
    w("`study_hard_cases`: σ error of every method along five one-parameter families (their construction is in "
      "`bench/study_hard_cases.cpp`). An error of 1 means the method returned zero stress (no direction in contact).\n")
    w(f"![hard cases]({rel}/hard_cases.png)\n")
    meths = list(dict.fromkeys(r["method"] for r in hard))
    for fam in dict.fromkeys(r["family"] for r in hard):
        rows = [r for r in hard if r["family"] == fam]
        params = list(dict.fromkeys(r["parameter"] for r in rows))
        w(f"**{fam}**\n")
        w(("| case" if fam == "named" else "| parameter") + " | smallest region [rad] | regions | " + " | ".join(meths) + " |")
        w("|---" * (3 + len(meths)) + "|")
        for p in params:
            pr = {r["method"]: r for r in rows if r["parameter"] == p}
            first = next(iter(pr.values()))
            name = first.get("label") or fmt(p)
            w(f"| {name} | {fmt(first['min_width'])} | {first['regions']} | " +
              " | ".join(fmt(pr[m]["sigma_err"]) + ("*" if pr[m]["status"] != "ok" else "") for m in meths) + " |")
        w("")
    w("(* the rule reported no convergence or an error.)\n")
    if plot_note:
        w(f"_{plot_note}_\n")
    material_section(d, w)
    sys.stdout.write("\n".join(o) + "\n")


if __name__ == "__main__":
    main()
