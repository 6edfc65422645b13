#!/usr/bin/env python3
"""The walled DEM specimen against the analysis, the layer and the 2D FE (issue 13): the section
"Walled specimen" of verification/DEM.md, imported by dem_report.py.

    python3 -m verification.reports.dem_walled_report fe-scene RUNDIR           the FE scene at the DEM's
                                                                                geometry and mapping (stdout)
    python3 -m verification.reports.dem_walled_report fe-band FE_OUT OUT.json   ω, Ω and γ inside the FE's
                                                                                band (its last field)

RUNDIR holds the walled run (run.json, series.csv) and what dem_band.py made of it
(band.csv, band_accumulated.csv, band_accumulated_profiles.csv, band_accumulated_field.csv.gz,
band_profiles.csv, band_fields.csv.gz, band_resolution.json); RUNDIR/fe the FE run at the same
geometry and parameters (summary.json, load_displacement.csv, fe_band.json). The model side runs
`shearband run` (under every reading of the spin) and `shearband layer` at the matched
parameters; summary() puts the seeds side by side. The mapping is the
periodic runs' (b): ν₀ = N⁻¹(Z of the prepared specimen) by (3.23), f_initial = its mean normal
contact force; nothing is fitted.
"""
import functools, gzip, json, math, os, subprocess, sys, tempfile, types

import numpy as np

from verification.reports import common, dem_band
from verification.reports.common import save
from verification.reports.dem_rules import (ONSET_CONTRAST, ONSET_DIRECTION_DEG, agreement, band_strong,
                                            direction_agreement, nu_of_N, onset_issue20)

plt = common.pyplot()
die = functools.partial(common.die, "dem_walled_report")

# The onset rule declared for the issue-13 run (dem_onset), shown beside the rule of issue 20
# (dem_rules.onset_issue20): the first interval from which, in it and every later one, the band's
# contrast (index - 1) is at least ONSET_CONTRAST times that of the shuffled field and the band
# direction stays within ONSET_DIRECTION_DEG of the last interval's.
SPINS = ("continuum", "cosserat", "none")   # the analysis's readings of the spin (readings.py)


def matched_params(meta):
    a, ini = meta["args"], meta["initial_state"]
    return {"R": meta["radius_mean"], "k_n": a["k_n"], "k_t": a["k_t"], "k_s": a["k_r"], "k_ns": a["k_r"],
            "mu": a["mu"], "nu0": nu_of_N(ini["Z"]), "f_initial": ini["fn_mean"]}


def model_table(p):
    return "[model]\n" + "".join("%s = %r\n" % kv for kv in p.items())


def geometry(meta):
    d = 2.0 * meta["radius_mean"]
    return max(4, round(meta["width0"] / d)), max(8, round(meta["height0"] / d))


def fe_scene(meta):
    W, H = geometry(meta)
    return ('description = "FE at the walled DEM specimen\'s geometry (%d x %d diameters) and matched parameters"\n'
            % (W, H) + model_table(matched_params(meta)) +
            "[specimen]\nW = %.1f\nH = %.1f\nh = 1.0\nweak_y = %.1f\n" % (W, H, 0.5 * H) +
            "[loading]\nstrain_max = 0.3\n[output]\nname = \"fe_walled\"\nplots = false\nvtu_every = 100000\n")


def fe_band(fe_out, out_json):
    """Rotation inside the FE's band at its last field: the cells whose last step increment of γ
    is above half its contrast (median + (max − median)/2, the FWHM level of the FE's own band
    measure, applied cell by cell); there the mean |ω|, |Ω| (Ω = ω − (ε12 − ε21)/2), ω/Ω and
    the mean γ (totals since the start).
    The band's line, inclination and thickness are the FE's own (summary.json)."""
    summ = json.load(open(os.path.join(fe_out, "summary.json")))
    steps = sorted(f for f in os.listdir(fe_out) if f.startswith("fields_") and f.endswith(".csv"))
    if not steps:
        die("%s has no fields_<step>.csv" % fe_out)
    rows = common.read_csv(os.path.join(fe_out, steps[-1]), numbers=True)
    col = lambda k: np.array([r[k] for r in rows])
    dg, om, g = col("dgamma"), col("omega"), col("gamma")
    Om = om - 0.5 * (col("eps12") - col("eps21"))
    med = float(np.median(dg))
    inb = dg > med + 0.5 * (float(np.max(dg)) - med)
    # the two arms of a chevron turn opposite ways: magnitudes, and ω/Ω as the least-squares slope
    res = {"fields": steps[-1], "cells": len(rows), "cells_in_band": int(np.sum(inb)),
           "omega_abs_band": float(np.mean(np.abs(om[inb]))), "Omega_abs_band": float(np.mean(np.abs(Om[inb]))),
           "omega_over_Omega": float(np.sum(om[inb] * Om[inb]) / np.sum(Om[inb] ** 2)),
           "gamma_band": float(np.mean(g[inb])), "omega_abs_outside": float(np.mean(np.abs(om[~inb]))),
           "Omega_abs_outside": float(np.mean(np.abs(Om[~inb]))), "gamma_outside": float(np.mean(g[~inb])),
           "band_summary": summ.get("band"), "status": summ.get("status")}
    with open(out_json + ".tmp", "w") as f:
        json.dump(res, f, indent=1)
    os.replace(out_json + ".tmp", out_json)
    # the last step's Δγ field, for the report's picture (small: 4 significant digits, gzip)
    fld = os.path.join(os.path.dirname(out_json), "fe_field.csv.gz")
    with gzip.GzipFile(fld + ".tmp", "wb", mtime=0) as g:
        g.write(b"x_diameters,y_diameters,dgamma\n")
        g.write("".join("%.4g,%.4g,%.4g\n" % (r["x_diameters"], r["y_diameters"], r["dgamma"]) for r in rows).encode())
    os.replace(fld + ".tmp", fld)


def fe_is_band(fe, W):
    """The FE's own measure names a single inclined band: formed, folded inclination in
    [20°, 80°] and thickness below W/4 (else it measured a pattern: crossing platen bands fit no
    one line, FE.md finding 10)."""
    b = fe["band"] if fe else None
    return bool(b and b.get("formed") and 20 <= b["inclination_folded_deg"] <= 80 and b["thickness_diameters"] < W / 4)


def run_model(exe, sub, text, workdir):
    """`shearband SUB` on the scene text in workdir/SUB; its summary and output directory."""
    d = os.path.join(workdir, sub)
    os.makedirs(d)
    scene = os.path.join(d, "scene.toml")
    with open(scene, "w") as f:
        f.write(text)
    r = subprocess.run([exe, sub, scene, "--out", os.path.join(d, "out"), "--no-plots"], capture_output=True, text=True)
    if r.returncode != 0:
        die("shearband %s failed: %s" % (sub, r.stderr))
    return json.load(open(os.path.join(d, "out", "summary.json"))), os.path.join(d, "out")


def layer_centre(outdir):
    """The layer's last profile at its centre: γ (profile's centre shear strain), ω, Ω."""
    rows = common.read_csv(os.path.join(outdir, "layer_profiles.csv"), numbers=True)
    last = max(r["profile"] for r in rows)
    c = min((r for r in rows if r["profile"] == last), key=lambda r: abs(r["y"]))
    return {"gamma": c["gamma"], "omega": c["omega"], "Omega": c["omega"] - 0.5 * (c["e12"] - c["e21"])}


def strong(r):
    """The onset rules' contrast test (dem_rules.band_strong)."""
    return band_strong(r)


def band_rotation(rows):
    """Over intervals: Δω/ΔΩ in the band as the least-squares slope (sign-free: a band and its
    conjugate turn opposite ways), Σ|ΔΩ|/ΣΔγ and the band shear ΣΔγ."""
    sw = sum(r["dOmega_band"] ** 2 for r in rows)
    gb = sum(r["dgamma_band"] for r in rows)
    return (sum(r["domega_band"] * r["dOmega_band"] for r in rows) / sw if sw else float("nan"),
            sum(abs(r["dOmega_band"]) for r in rows) / gb if gb else float("nan"), gb)


def dem_onset(band):
    """The declared rule: the first interval of the trailing run of intervals that pass it."""
    last = band[-1]["phi_deg"]
    def near(r):
        return abs((r["phi_deg"] - last + 90) % 180 - 90) <= ONSET_DIRECTION_DEG
    ok = [strong(r) and near(r) for r in band]
    k = len(ok)
    while k > 0 and ok[k - 1]:
        k -= 1
    return k if k < len(ok) else None


def dominant_band(band):
    """A description added after the first look at the 12000-disc run (not a rule fixed
    beforehand): the intervals that pass the onset rule's contrast test, their modal folded
    inclination (the 1° value with most such intervals within ONSET_DIRECTION_DEG), and the
    first interval from which such intervals (contrast and that inclination) are at least half
    of the intervals to the end."""
    passing = [r for r in band if strong(r)]
    if not passing:
        return None
    mode = max(range(91), key=lambda a: sum(abs(r["inclination_deg"] - a) <= ONSET_DIRECTION_DEG for r in passing))
    hit = [strong(r) and abs(r["inclination_deg"] - mode) <= ONSET_DIRECTION_DEG for r in band]
    first = next((k for k in range(len(band)) if hit[k] and 2 * sum(hit[k:]) >= len(band) - k), None)
    return {"inclination": mode, "first": first, "hit": hit, "hits": sum(hit), "n": len(band), "strong": len(passing)}


def resolution_corrected(t, slip):
    """Thickness less the measure's own width in quadrature (the synthetic bands of
    band_resolution.json follow sqrt(t^2 + slip^2) within 5 % for t >= 1)."""
    return math.sqrt(max(t * t - slip * slip, 0.0))


def ln_area(r):
    """ln(A/A₀) of a series row (series written before issue 20 have no eps_v_log column)."""
    return r["eps_v_log"] if "eps_v_log" in r else math.log((1 + r["eps11"]) * (1 + r["eps22"]))


def columns(path, keys):
    """Columns of a CSV file (gzip when .gz) as float arrays."""
    rows = common.read_csv(path)
    return {k: np.array([float(r[k]) for r in rows]) for k in keys}


def figures(s, plotdir, marks):
    """<name>_fields.png (Δγ of three intervals, γ accumulated over the test, the FE's last Δγ;
    x, y in mean diameters, colour limits at the 2nd and 98th percentiles) and
    <name>_evolution.png (index, thickness and inclination against γ)."""
    band, acc = s.band, s.acc
    fields = {}
    for r in common.read_csv(os.path.join(s.dir, "band_fields.csv.gz")):
        fields.setdefault(int(r["interval"]), []).append((float(r["x"]) / s.dbar, float(r["y"]) / s.dbar, float(r["dgamma"])))
    panels = [("Δγ, interval %d (γ %.3f → %.3f)\nband φ = %d°, %.1f d" % (
        k, band[k - 1]["gamma_from"], band[k - 1]["gamma_to"], band[k - 1]["phi_deg"], band[k - 1]["thickness_diameters"]),
        [np.array(t) for t in zip(*pts)], "Δγ") for k, pts in sorted(fields.items())]
    accf = os.path.join(s.dir, "band_accumulated_field.csv.gz")
    if acc and os.path.exists(accf):
        a = columns(accf, ("x", "y", "gamma"))
        panels.append(("γ accumulated over the test (to γ = %.3f)\nband φ = %d°, %.1f d" % (
            acc[-1]["gamma"], acc[-1]["phi_deg"], acc[-1]["thickness_diameters"]),
            [a["x"] / s.dbar, a["y"] / s.dbar, a["gamma"]], "γ"))
    fe_field = os.path.join(s.dir, "fe", "fe_field.csv.gz")
    if os.path.exists(fe_field):
        a = columns(fe_field, ("x_diameters", "y_diameters", "dgamma"))
        panels.append(("FE at the same geometry:\nΔγ of its last step", [a["x_diameters"], a["y_diameters"], a["dgamma"]], "Δγ"))
    fig, ax = plt.subplots(1, len(panels), figsize=(3.4 * len(panels), 6.2))
    for a, (title, (x, y, v), lab) in zip(np.atleast_1d(ax), panels):
        # colour limits at percentiles: a few rearranging discs would otherwise set the scale
        sc = a.scatter(x - x.min(), y - y.min(), c=v, s=2, cmap="viridis", vmin=np.percentile(v, 2), vmax=np.percentile(v, 98))
        a.set_aspect("equal")
        a.set_title(title, fontsize=7)
        a.set_xlabel("x [mean diameters]", fontsize=7); a.set_ylabel("y [mean diameters]", fontsize=7)
        a.tick_params(labelsize=6)
        fig.colorbar(sc, ax=a, shrink=0.45).set_label(lab, fontsize=7)
    fig.tight_layout()
    save(fig, os.path.join(plotdir, s.files["fields"]), 60)

    g = [0.5 * (r["gamma_from"] + r["gamma_to"]) for r in band]
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    ax[0].plot(g, [r["index"] for r in band], "k.-", label="localisation index of Δγ (DEM)")
    ax[0].plot(g, [r["index_shuffled"] for r in band], "k:", label="same, field shuffled")
    if acc:
        ax[0].plot([r["gamma"] for r in acc], [r["index"] for r in acc], "C3.-", label="index of the accumulated γ")
    a2 = ax[0].twinx()
    a2.plot([r["gamma"] for r in s.ser], [r["stress_ratio"] for r in s.ser], "C0-", lw=1)
    a2.set_ylabel("σ22/σ11 (DEM)", color="C0")
    for lab, gv, st in marks:
        if gv is not None and math.isfinite(gv):   # named in the legend: marks close in γ would overprint as text
            ax[0].axvline(gv, ls=st, color="C3" if "DEM" in lab else "C2", lw=1, label="%s, γ = %.4f" % (lab, gv))
    ax[0].set_xlabel("γ (global)"); ax[0].set_ylabel("localisation index"); ax[0].legend(fontsize=7, loc="upper right")
    ax[1].plot(g, [r["thickness_diameters"] for r in band], "k.-", label="thickness of Δγ per interval")
    if acc:
        ax[1].plot([r["gamma"] for r in acc], [r["thickness_diameters"] for r in acc], "C3.-", label="thickness of the accumulated γ")
    ax[1].set_ylabel("thickness [mean diameters]")
    b2 = ax[1].twinx()
    b2.plot(g, [r["inclination_deg"] for r in band], "C1.")
    b2.set_ylabel("inclination per interval from X1 [°] (folded)", color="C1")
    if s.k_on is not None:
        ax[1].axvline(band[s.k_on]["gamma_from"], color="C3", lw=1, label="DEM onset")
    ax[1].set_xlabel("γ (global)"); ax[1].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    save(fig, os.path.join(plotdir, s.files["evolution"]), 90)


def profiles_figure(s, plotdir):
    """<name>_profiles.png: the DEM's profiles across its band accumulated over the test beside the
    layer's last profiles (as the paper's Figs. 6 and 9): shear strain, disc rotation ω and the
    continuum rotation Ω, void ratio; distances in mean diameters on both sides."""
    path = os.path.join(s.dir, "band_accumulated_profiles.csv")
    if not os.path.exists(path):
        return None
    dp = common.read_csv(path, numbers=True)
    last = max(r["profile"] for r in s.ly_prof)
    lp = [r for r in s.ly_prof if r["profile"] == last]
    d = [r["distance_diameters"] for r in dp]
    yl = [r["y_diameters"] for r in lp]
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    ax[0].plot(d, [r["gamma"] for r in dp], "k.-", ms=3, label="DEM: γ accumulated (slice medians)")
    ax[0].plot(yl, [math.hypot(r["e11"] - r["e22"], r["e12"] + r["e21"]) for r in lp], "C2-",
               label="layer: γ at its last profile (γ = %.3f)" % lp[0]["gamma"])
    ax[0].set_ylabel("shear strain γ")
    ax[1].plot(d, [r["omega"] for r in dp], "k.-", ms=3, label="DEM: disc rotation ω")
    ax[1].plot(d, [r["Omega"] for r in dp], "k:", label="DEM: continuum rotation Ω")
    ax[1].plot(yl, [r["omega"] for r in lp], "C2-", label="layer: ω")
    ax[1].plot(yl, [r["omega"] - 0.5 * (r["e12"] - r["e21"]) for r in lp], "C2:", label="layer: Ω")
    ax[1].set_ylabel("rotation [rad] (anticlockwise +)")
    ax[2].plot(d, [r["void_ratio"] for r in dp], "k.-", ms=3, label="DEM: void ratio of the slices")
    ax[2].plot(yl, [r["nu"] for r in lp], "C2-", label="layer: ν")
    ax[2].set_ylabel("void ratio")
    for a in ax:
        a.set_xlabel("distance across the band [mean diameters]")
        a.legend(fontsize=7)
    fig.suptitle("%s: profiles across the band, accumulated from the start of the test (DEM), and the layer's "
                 "last profile" % s.name, fontsize=9)
    fig.tight_layout()
    f = "%s_profiles.png" % s.name
    save(fig, os.path.join(plotdir, f), 80)
    return f


def load_run(rundir, exe):
    """The walled run and its band measures, the FE at its geometry (when it was run) and the model
    at the matched parameters: the analysis under every reading of the spin and the layer, run here."""
    meta = json.load(open(os.path.join(rundir, "run.json")))
    resol = json.load(open(os.path.join(rundir, "band_resolution.json")))
    name = os.path.basename(os.path.normpath(rundir))
    accp = os.path.join(rundir, "band_accumulated.csv")
    s = types.SimpleNamespace(
        dir=rundir, name=name, meta=meta, ser=common.read_csv(os.path.join(rundir, "series.csv"), numbers=True),
        band=common.read_csv(os.path.join(rundir, "band.csv"), numbers=True), resol=resol,
        acc=common.read_csv(accp, numbers=True) if os.path.exists(accp) else [],
        slip=resol["synthetic"][0]["measured_thickness"], dbar=resol["mean_diameter"], p=matched_params(meta),
        fe=None, fe_b=None, an={},
        files={"fields": "%s_fields.png" % name, "evolution": "%s_evolution.png" % name})
    with tempfile.TemporaryDirectory(prefix="dem_walled_") as work:
        for spin in SPINS:
            s.an[spin], _ = run_model(exe, "run", 'description = "walled DEM, matched"\n' + model_table(s.p) +
                                      '[analysis]\nspin = "%s"\n' % spin, os.path.join(work, spin))
        s.ly, ly_out = run_model(exe, "layer", 'description = "walled DEM, matched"\n' + model_table(s.p), work)
        s.lc = layer_centre(ly_out)
        s.ly_prof = common.read_csv(os.path.join(ly_out, "layer_profiles.csv"), numbers=True)
    fe_dir = os.path.join(rundir, "fe")
    if os.path.exists(os.path.join(fe_dir, "fe_band.json")):
        s.fe = json.load(open(os.path.join(fe_dir, "summary.json")))
        s.fe_b = json.load(open(os.path.join(fe_dir, "fe_band.json")))
    s.W, s.H = geometry(meta)
    return s


def band_onsets(s):
    """The stress peak; the onset by the rule of issue 20 (dem_rules.onset_issue20, on the
    accumulated band; used for the comparison) with the intervals from it that show the band; the
    earlier rules beside: the declared rule of issue 13 and the folded description added after the
    first look at that run."""
    s.ipk = max(range(len(s.ser)), key=lambda i: s.ser[i]["stress_ratio"])
    if s.acc:
        s.k_on, s.hit = onset_issue20(s.band, s.acc[-1])
    else:
        s.k_on, s.hit = None, [False] * len(s.band)
    s.k_decl = dem_onset(s.band)
    s.dom = dominant_band(s.band)
    s.post = [s.band[k] for k in range(s.k_on, len(s.band)) if s.hit[k]] if s.k_on is not None else []


def fe_outcome(s):
    """The FE's band onset, or why it has no single band (a note for the table)."""
    s.fe_ok = fe_is_band(s.fe, s.W)
    s.fe_gamma = s.fe["band"]["gamma"] if s.fe_ok else None
    s.fe_note = ""
    if s.fe and not s.fe_ok:
        s.fe_note = ("no single inclined band: its measure gives %.1f° and %.1f diameters at step %s (Δ/H %.4f), a "
                     "pattern of crossing bands from the platens (picture); status: %s" % (
                         s.fe["band"].get("inclination_folded_deg", float("nan")),
                         s.fe["band"].get("thickness_diameters", float("nan")),
                         s.fe["band"].get("step"), s.fe["band"].get("strain", float("nan")),
                         s.fe["status"].split(" (")[0]))


def setup_text(s):
    """The specimen, its rolling check, the matched parameters, how the band is measured, the onset
    rules and the measure's resolution."""
    ini, m, roll = s.meta["initial_state"], s.meta, s.meta.get("rolling_check")
    loads = m["load_average"].get("sessions_start", [m["load_average"].get("start", [])])
    return ["## Walled specimen %s: the band" % s.name, "",
         "%d discs in a box of %.3f m × %.3f m (%d × %d mean diameters) between frictionless rigid walls: the top wall "
         "moves down at a constant rate (inertial number %.1e), the right wall holds σ11 = −p₀ = %.3g N/m (servo on the "
         "stiffness of its own contacts), left and bottom are fixed. Seed %d, μ_prep = %g, μ = %g. After preparation: void "
         "ratio %.4f, Z = %.3f (disc–disc contacts), mean f_n = %.1f N. Preparation %d steps, test %d steps of %.3g s; "
         "wall time %.0f s + %.0f s (%.2f µs per disc-step; load average at the start of each session %s, at the end %s). "
         "%d particle snapshots; the raw snapshots and the saved states are not committed (`scripts/dem.sh --walled` "
         "regenerates them, and everything below)." % (
             m["n_discs"], m["width0"], m["height0"], s.W, s.H, m["args"]["inertial"], m["args"]["p0"],
             m["args"]["seed"], m["args"]["mu_prep"], m["args"]["mu"], ini["void_ratio"], ini["Z"], ini["fn_mean"],
             m["steps_preparation"], m["steps_test"], m["dt"], m["wall_seconds"]["preparation"],
             m["wall_seconds"]["test"], m["cost_us_per_particle_step"], "; ".join("/".join(x) for x in loads),
             "/".join(m["load_average"]["end"]), len(m["snapshots"])), "",
         ("Rolling resistance applied (run.json rolling_check): at the end %d disc–disc contacts, m_roll = K_r θ_roll to "
          "%.1e of the largest moment (%.3g N·m), mean |m_roll|/(R|f_n|) = %.3f." % (
              roll["n_contacts"], roll["max_rel_error"], roll["max_abs_moment"], roll["mean_abs_moment_over_R_fn"])
          if roll else "**No rolling_check in this run's record: a run from before issue 20, its discs rolled freely.**"), "",
         "Matched model parameters (mapping (b) of the periodic runs, from this specimen's own state): ν₀ = N⁻¹(Z) = %.4f, "
         "f_initial = %.1f N, k_n = %g, k_t = %g, k_s = k_ns = %g, μ = %g, R = %.5g m. The analysis (`shearband run`, "
         "under each reading of the spin: %s) and the layer (`shearband layer`, its default options) run at these; the FE "
         "(`shearband-fe`, scene from `dem_walled_report fe-scene`) on a %d × %d diameter specimen with h = 1 diameter, "
         "smooth platens, σ11 held and its default weak zone at mid-height of the left side; the FE's band is its own "
         "measure (summary.json), the rotation in it the mean over the cells above half the contrast of the last step's Δγ "
         "(`fe-band`)." % (
             s.p["nu0"], s.p["f_initial"], s.p["k_n"], s.p["k_t"], s.p["k_s"], s.p["mu"], s.p["R"], ", ".join(SPINS), s.W, s.H), "",
         "**How the DEM's band is measured** (verification/reports/dem_band.py): per interval between snapshots, each disc's "
         "incremental displacement gradient is a least-squares plane through the increments of the discs within %.1f mean "
         "diameters; Δγ = √((G11−G22)² + (G12+G21)²), averaged over the same neighbours; the band is the straight line of "
         "largest contrast of Δγ's slice medians (slices %.1f diameter wide, direction scanned in 1° steps), its thickness "
         "the full width at half contrast. The localisation index is the largest slice median over the median slice; the "
         "same measure on the field shuffled among the discs gives the index of noise. The same measure on the fields "
         "accumulated from the start of the test (γ, Ω of the displacement since then and the discs' rotation ω, in the "
         "current configuration; the void ratio of each slice from the discs' exact areas in it) gives the accumulated "
         "band and its profiles." % (dem_band.FIT_RADIUS, dem_band.SLICE), "",
         "**Onset rule** (issue 20, dem_rules.onset_issue20, fixed and committed before these runs): no band unless the "
         "accumulated field has one (contrast at least %g times the shuffled field's); then the first interval showing the "
         "band (that contrast, folded inclination within %g° of the accumulated band's) from which on at least half of the "
         "intervals show it. Result: %s. The earlier rules on the same intervals, beside: the rule declared for the "
         "issue-13 run (every later interval strong, direction within %g° of the last one's) gives %s; the folded "
         "description added after the first look at that run gives %s." % (
             ONSET_CONTRAST, ONSET_DIRECTION_DEG,
             ("interval %d, γ = %.4f (%d of the %d intervals from there show the band)" % (
                 s.k_on + 1, s.band[s.k_on]["gamma_from"], sum(s.hit[s.k_on:]), len(s.band) - s.k_on))
             if s.k_on is not None else "no onset",
             ONSET_DIRECTION_DEG,
             ("interval %d (γ = %.4f)" % (s.k_decl + 1, s.band[s.k_decl]["gamma_from"])) if s.k_decl is not None else "no onset",
             ("interval %d (γ = %.4f, modal inclination %d°)" % (s.dom["first"] + 1, s.band[s.dom["first"]]["gamma_from"],
                                                                 s.dom["inclination"]))
             if s.dom and s.dom["first"] is not None else "no onset"), "",
         "**Resolution** (the measure on synthetic Gaussian shear bands at 60° on this specimen's discs): true thickness → "
         "measured: %s diameters. A slip line reads as %.2f diameters; the measured thickness behaves as √(t² + %.2f²), so "
         "the tables also give t = √(measured² − %.2f²)." % (
             ", ".join("%g → %.2f" % (r["true_thickness"], r["measured_thickness"]) for r in s.resol["synthetic"]),
             s.slip, s.slip, s.slip), "",
         "Per interval (· the intervals that show the band by the rule; first: the onset):", "",
         "| interval | γ from → to | band φ | inclination | thickness measured [d] | t corrected [d] | index (shuffled) | Δγ in band / outside | Δω in band | ΔΩ in band |",
         "|---|---|---|---|---|---|---|---|---|---|"]


def interval_table(s, rel, profiles_png):
    """One row per interval, one per accumulated state, and the pictures."""
    L = []
    for k, r in enumerate(s.band):
        L.append("| %d%s | %.4f → %.4f | %d° | %d° | %.2f | %.2f | %.2f (%.2f) | %.4f / %.4f | %+.4f | %+.4f |" % (
            r["interval"], (" (first)" if s.k_on is not None and k == s.k_on else "") + (" ·" if s.hit[k] else ""),
            r["gamma_from"], r["gamma_to"], r["phi_deg"], r["inclination_deg"], r["thickness_diameters"],
            resolution_corrected(r["thickness_diameters"], s.slip), r["index"], r["index_shuffled"], r["dgamma_band"],
            r["dgamma_outside"], r["domega_band"], r["dOmega_band"]))
    if s.acc:
        L += ["", "Accumulated from the start of the test to each snapshot:", "",
              "| snapshot | γ | band φ | inclination | thickness measured [d] | t corrected [d] | index (shuffled) | γ in band / outside | ω in band | Ω in band | void ratio in band / outside |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in s.acc:
            L.append("| %d | %.4f | %d° | %d° | %.2f | %.2f | %.2f (%.2f) | %.4f / %.4f | %+.4f | %+.4f | %.4f / %.4f |" % (
                r["snapshot"], r["gamma"], r["phi_deg"], r["inclination_deg"], r["thickness_diameters"],
                resolution_corrected(r["thickness_diameters"], s.slip), r["index"], r["index_shuffled"], r["gamma_band"],
                r["gamma_outside"], r["omega_band"], r["Omega_band"], r["void_ratio_band"], r["void_ratio_outside"]))
    L += ["", "![Δγ fields](%s/%s)" % (rel, s.files["fields"]), "", "![band evolution](%s/%s)" % (rel, s.files["evolution"]), ""]
    if profiles_png:
        L += ["![profiles across the band](%s/%s)" % (rel, profiles_png), ""]
    return L


def band_after_onset(s):
    """The band over the intervals that show it from the onset on: onset, inclination, thickness,
    rotation; and the accumulated band's thickness (when the accumulated field has a band)."""
    def mean(key, rows):
        return sum(r[key] for r in rows) / len(rows) if rows else float("nan")
    d = types.SimpleNamespace()
    if s.post:
        d.dem_ratio, om_per_g, gb = band_rotation(s.post)
        d.dem_on = s.band[s.k_on]["gamma_from"]
        d.dem_incl = mean("inclination_deg", s.post)
        d.dem_t = mean("thickness_diameters", s.post)
        d.dem_rot = ("Δω/ΔΩ = %.2f (least-squares slope over the intervals that show the band, sign-free: conjugate "
                     "bands turn the other way), Σ|ΔΩ|/ΣΔγ = %.2f over a band shear of %.3f" % (d.dem_ratio, om_per_g, gb))
    else:
        d.dem_on = d.dem_incl = d.dem_t = d.dem_ratio = float("nan")
        d.dem_rot = "no band by the onset rule"
    a_end = s.acc[-1] if s.acc else None
    d.t_acc = a_end["thickness_diameters"] if a_end and band_strong(a_end) else float("nan")
    return d


def after_peak(s):
    """After the stress peak, persistent or not: the dominant line of each interval (lines, numbers)."""
    L = []
    pk = [r for r in s.band if r["gamma_from"] >= s.ser[s.ipk]["gamma"]]
    pks = {}
    if pk:
        inc = [r["inclination_deg"] for r in pk]
        ratio, om_per_g, _ = band_rotation(pk)
        pks = {"n": len(pk), "incl": sum(inc) / len(inc),
               "incl_sd": math.sqrt(sum((x - sum(inc) / len(inc)) ** 2 for x in inc) / max(1, len(inc) - 1)),
               "t": float(np.median([r["thickness_diameters"] for r in pk])),
               "ratio": ratio, "Om_per_g": om_per_g}
        L += ["After the stress peak (γ ≥ %.4f, %d intervals), persistent or not, the dominant line of each interval: "
              "inclination %.1f° ± %.1f° (mean ± standard deviation), thickness %.2f diameters measured (median), %.2f "
              "corrected; in it the discs turn by %.2f times the continuum rotation (least-squares slope of Δω on ΔΩ over "
              "the intervals; sign-free), and |ΔΩ| / Δγ = %.2f (simple shear: 0.5)." % (
                  s.ser[s.ipk]["gamma"], pks["n"], pks["incl"], pks["incl_sd"], pks["t"],
                  resolution_corrected(pks["t"], s.slip), pks["ratio"], pks["Om_per_g"]), ""]
    return L, pks


def comparison_table(s, d):
    """The DEM against the analysis (every reading), the layer and the FE (band quantities only where
    the FE has a single band)."""
    an = s.an
    a_end = s.acc[-1] if s.acc else None
    return ["### DEM against the model", "",
          "| quantity | DEM | analysis: %s | layer | FE |" % " / ".join(SPINS), "|---|---|---|---|---|",
          "| onset of localisation, γ | %s (stress peak at %.4f) | %s | %.4f | %s |" % (
              ("%.4f" % d.dem_on) if math.isfinite(d.dem_on) else "none", s.ser[s.ipk]["gamma"],
              " / ".join("%.4f" % an[k]["onset"]["shear_strain"] for k in SPINS), s.ly["onset"]["gamma"],
              ("%.4f (mean γ at the band step %d, Δ/H %.4f)" % (s.fe_gamma, s.fe["band"]["step"], s.fe["band"]["strain"]))
              if s.fe_gamma else (s.fe_note or "—")),
          "| inclination from X1 [°] | %s | %s | %.2f (imposed) | %s |" % (
              ("%.1f (mean of the intervals showing the band); accumulated %d°" % (d.dem_incl, a_end["inclination_deg"]))
              if math.isfinite(d.dem_incl) else "—",
              " / ".join("%.2f" % an[k]["onset"]["inclination_deg"] for k in SPINS), s.ly["layer"]["inclination_deg"],
              ("%.1f (folded)" % s.fe["band"]["inclination_folded_deg"]) if s.fe_ok else "—"),
          "| thickness [diameters] | %s | %.2f at onset, %.2f at γ = %.2f (π/β, continuum) | %.2f (half peak, γ_c = %.2f) | %s |" % (
              ("%.2f measured, %.2f corrected (mean of the intervals); accumulated %.2f measured, %.2f corrected" % (
                  d.dem_t, resolution_corrected(d.dem_t, s.slip), d.t_acc, resolution_corrected(d.t_acc, s.slip)))
              if math.isfinite(d.dem_t) else "—",
              an["continuum"]["band"]["thickness_diameters_initial"], an["continuum"]["band"]["thickness_diameters_final"],
              an["continuum"]["band"]["final_shear_strain"],
              s.ly["band"]["thickness_diameters_final"]["half_peak"], s.ly["band"]["gamma_final"],
              ("%.2f (FWHM of the step increment, ±h/2)" % s.fe["band"]["thickness_diameters"]) if s.fe_ok else "—"),
          "| rotation in the band | %s | ω at the centre %.4f rad at γ = %.2f (continuum) | ω = %+.4f, Ω = %+.4f at γ_c = %.3f: ω/Ω = %.2f | %s |" % (
              d.dem_rot, an["continuum"]["band"]["omega_centre_final"], an["continuum"]["band"]["final_shear_strain"],
              s.lc["omega"], s.lc["Omega"], s.lc["gamma"], s.lc["omega"] / s.lc["Omega"] if s.lc["Omega"] else float("nan"),
              ("mean \\|ω\\| = %.4f, \\|Ω\\| = %.4f at γ = %.3f in the band (%d cells): ω/Ω = %.2f" % (
                  s.fe_b["omega_abs_band"], s.fe_b["Omega_abs_band"], s.fe_b["gamma_band"], s.fe_b["cells_in_band"],
                  s.fe_b["omega_over_Omega"])) if s.fe_ok and s.fe_b else ("— (no single band)" if s.fe else "—")), ""]


def classical_inclinations(ser, ipk):
    """Classical band inclinations from the DEM's own response (from X1, the minor principal
    stress direction): Coulomb 45° + φ/2 (peak friction angle), Roscoe 45° + ψ/2 (dilatancy
    angle after the peak, sin ψ = d ln(A/A₀)/dγ, least squares), Arthur 45° + (φ + ψ)/4."""
    rpk = ser[ipk]["stress_ratio"]
    phi_pk = math.degrees(math.asin((rpk - 1) / (rpk + 1)))
    tail = ser[ipk:]
    gm = sum(x["gamma"] for x in tail) / len(tail); vm = sum(ln_area(x) for x in tail) / len(tail)
    sgg = sum((x["gamma"] - gm) ** 2 for x in tail)
    slope = sum((x["gamma"] - gm) * (ln_area(x) - vm) for x in tail) / sgg if len(tail) > 2 and sgg > 0 else float("nan")
    psi = math.degrees(math.asin(max(-1.0, min(1.0, slope)))) if math.isfinite(slope) else float("nan")
    return {"phi": phi_pk, "psi": psi, "coulomb": 45 + phi_pk / 2, "roscoe": 45 + psi / 2,
            "arthur": 45 + (phi_pk + psi) / 4}


def section(rundir, plotdir, rel, exe):
    """The section "Walled specimen <name>" of DEM.md (lines) and its numbers for findings and
    summary (dict)."""
    s = load_run(rundir, exe)
    band_onsets(s)
    fe_outcome(s)
    marks = [("DEM onset", s.band[s.k_on]["gamma_from"] if s.k_on is not None else None, "-"),
             ("DEM peak", s.ser[s.ipk]["gamma"], "--"),
             ("analysis onset (continuum)", s.an["continuum"]["onset"]["shear_strain"], "-."),
             ("layer onset", s.ly["onset"]["gamma"], ":"), ("FE band", s.fe_gamma, "-")]
    figures(s, plotdir, marks)
    L = setup_text(s) + interval_table(s, rel, profiles_figure(s, plotdir))
    d = band_after_onset(s)
    peak_lines, pks = after_peak(s)
    L += peak_lines + comparison_table(s, d)
    if s.fe_note:
        L += ["The FE at the DEM's geometry: %s; so it has no band quantities to compare." % s.fe_note, ""]
    res = {"name": s.name, "seed": s.meta["args"]["seed"], "fe_gamma": s.fe_gamma, "fe_ok": s.fe_ok,
           "classical": classical_inclinations(s.ser, s.ipk), "dem_onset": d.dem_on, "dem_ratio": d.dem_ratio,
           "dem_peak": s.ser[s.ipk]["gamma"], "ratio_peak": s.ser[s.ipk]["stress_ratio"], "analysis": s.an,
           "layer": s.ly, "layer_centre": s.lc, "fe": s.fe, "fe_band": s.fe_b, "post_peak": pks, "dem_incl": d.dem_incl,
           "dem_t": d.dem_t, "t_acc": d.t_acc, "acc": s.acc[-1] if s.acc else None, "slip": s.slip, "post": s.post,
           "onset_earlier": s.band[s.k_decl]["gamma_from"] if s.k_decl is not None else float("nan"),
           "onset_folded": s.band[s.dom["first"]]["gamma_from"] if s.dom and s.dom["first"] is not None else float("nan")}
    return L + findings(res), res


def findings(r):
    """The band comparison in words, every number from section()'s results; verdicts by rule (20 %
    for a scalar, 15° for a direction) and only where both sides have the quantity."""
    an, ly, fe, lc, fb = r["analysis"], r["layer"], r["fe"], r["layer_centre"], r["fe_band"]
    c = r["classical"]
    L = ["### Findings: the band of %s" % r["name"], "",
         "Rules as above: a scalar *agrees* within 20 %, a direction within 15°; no verdict where a side lacks the quantity.", "",
         "- **Classical inclinations from the DEM's own response** (from X1): peak friction angle φ = %.1f° (σ22/σ11 = "
         "%.3f at the peak, γ = %.4f) and dilatancy angle ψ = %.1f° (sin ψ = d ln(A/A₀)/dγ after the peak) give Coulomb "
         "45° + φ/2 = %.1f°, Roscoe 45° + ψ/2 = %.1f°, Arthur 45° + (φ + ψ)/4 = %.1f°." % (
             c["phi"], r["ratio_peak"], r["dem_peak"], c["psi"], c["coulomb"], c["roscoe"], c["arthur"])]
    if not math.isfinite(r["dem_onset"]):
        L += ["- **No band by the onset rule** over the test (the accumulated field's contrast %s): no onset, "
              "inclination, thickness or rotation of a DEM band to compare." % (
                  ("%.2f against the shuffled field's %.2f" % (r["acc"]["index"] - 1, r["acc"]["index_shuffled"] - 1))
                  if r["acc"] else "not measured"), ""]
        return L
    fe_on = r["fe_gamma"] if r["fe_gamma"] is not None else float("nan")
    t_dem = resolution_corrected(r["dem_t"], r["slip"])
    t_acc = resolution_corrected(r["t_acc"], r["slip"]) if math.isfinite(r["t_acc"]) else float("nan")

    def ddeg(a, b):
        return direction_agreement(a, b, 1) if math.isfinite(a) and math.isfinite(b) else "no comparison"
    lr = lc["omega"] / lc["Omega"] if lc["Omega"] else float("nan")
    L += ["- **Onset.** The DEM localises at γ = %.4f (its stress peak at %.4f). The analysis: %s; the layer %.4f: %s; "
          "the FE %s." % (
              r["dem_onset"], r["dem_peak"],
              "; ".join("%.4f (%s): %s" % (an[k]["onset"]["shear_strain"], k, agreement(an[k]["onset"]["shear_strain"], r["dem_onset"]))
                        for k in SPINS),
              ly["onset"]["gamma"], agreement(ly["onset"]["gamma"], r["dem_onset"]),
              ("%.4f: %s" % (fe_on, agreement(fe_on, r["dem_onset"]))) if math.isfinite(fe_on) else "has no single band"),
          "- **Inclination** from X1: DEM %.1f° (the intervals showing the band), accumulated band %d°. The analysis: %s; "
          "Coulomb %s, Roscoe %s, Arthur %s; the FE %s." % (
              r["dem_incl"], r["acc"]["inclination_deg"],
              "; ".join("%.2f° (%s): %s" % (an[k]["onset"]["inclination_deg"], k, ddeg(an[k]["onset"]["inclination_deg"], r["dem_incl"]))
                        for k in SPINS),
              ddeg(c["coulomb"], r["dem_incl"]), ddeg(c["roscoe"], r["dem_incl"]), ddeg(c["arthur"], r["dem_incl"]),
              ("%.1f°: %s" % (fe["band"]["inclination_folded_deg"], ddeg(fe["band"]["inclination_folded_deg"], r["dem_incl"])))
              if math.isfinite(fe_on) else "has no single band"),
          "- **Thickness.** DEM %.2f diameters from the intervals (%.2f after the measure's own width %.2f is taken out), "
          "%.2f from the accumulated field (%.2f corrected). The layer's half-peak width at γ_c = %.2f is %.2f: %s against "
          "the intervals' value, %s against the accumulated one; the analysis's π/β (continuum) %.2f at onset and %.2f at "
          "γ = %.2f; the FE %s." % (
              r["dem_t"], t_dem, r["slip"], r["t_acc"], t_acc, ly["band"]["gamma_final"],
              ly["band"]["thickness_diameters_final"]["half_peak"],
              agreement(ly["band"]["thickness_diameters_final"]["half_peak"], t_dem),
              agreement(ly["band"]["thickness_diameters_final"]["half_peak"], t_acc),
              an["continuum"]["band"]["thickness_diameters_initial"], an["continuum"]["band"]["thickness_diameters_final"],
              an["continuum"]["band"]["final_shear_strain"],
              ("%.2f: %s" % (fe["band"]["thickness_diameters"], agreement(fe["band"]["thickness_diameters"], t_dem)))
              if math.isfinite(fe_on) else "has no single band"),
          "- **Rotation in the band.** The DEM's discs in the band turn by %.2f times the continuum rotation Ω of their "
          "neighbourhood (Δω/ΔΩ, least-squares slope over the intervals showing the band). The layer's centre: ω/Ω = %.2f: "
          "%s; the FE %s." % (
              r["dem_ratio"], lr, agreement(lr, r["dem_ratio"]),
              ("band: ω/Ω = %.2f: %s" % (fb["omega_over_Omega"], agreement(fb["omega_over_Omega"], r["dem_ratio"])))
              if fb and r["fe_ok"] else "has no single band, so no rotation in a band to compare"), ""]
    return L


def summary(results):
    """The walled runs side by side over the seeds: the DEM's band measures, mean (min–max) over the
    seeds with a band, beside the model's at the first seed's parameters."""
    def sp(vals, d):
        v = [x for x in vals if x is not None and math.isfinite(x)]
        if not v:
            return "—"
        m = sum(v) / len(v)
        if len(v) == 1:
            return "%.*f (1 of %d seeds)" % (d, m, len(vals))
        return "%.*f (%.*f to %.*f, %d of %d seeds)" % (d, m, d, min(v), d, max(v), len(v), len(vals))
    rs = results
    an0, ly0, lc0 = rs[0]["analysis"], rs[0]["layer"], rs[0]["layer_centre"]
    cor = [resolution_corrected(r["dem_t"], r["slip"]) if math.isfinite(r["dem_t"]) else float("nan") for r in rs]
    cacc = [resolution_corrected(r["t_acc"], r["slip"]) if math.isfinite(r["t_acc"]) else float("nan") for r in rs]
    return ["## Walled specimens over the seeds", "",
            "%d runs (seeds %s); a band quantity counts only the seeds with a band by the onset rule of issue 20. The "
            "model at the first seed's matched parameters (the seeds' initial states differ by little)." % (
                len(rs), ", ".join(str(r["seed"]) for r in rs)), "",
            "| quantity | DEM, mean (min to max) | analysis: %s | layer |" % " / ".join(SPINS), "|---|---|---|---|",
            "| stress peak σ22/σ11 | %s | — | — |" % sp([r["ratio_peak"] for r in rs], 3),
            "| γ at the stress peak | %s | — | — |" % sp([r["dem_peak"] for r in rs], 4),
            "| onset γ (rule of issue 20) | %s | %s | %.4f |" % (
                sp([r["dem_onset"] for r in rs], 4), " / ".join("%.4f" % an0[k]["onset"]["shear_strain"] for k in SPINS),
                ly0["onset"]["gamma"]),
            "| onset γ, beside: the issue-13 declared rule / its folded description | %s / %s | — | — |" % (
                sp([r["onset_earlier"] for r in rs], 4), sp([r["onset_folded"] for r in rs], 4)),
            "| inclination from X1 [°] | %s | %s | %.2f (imposed) |" % (
                sp([r["dem_incl"] for r in rs], 1), " / ".join("%.2f" % an0[k]["onset"]["inclination_deg"] for k in SPINS),
                ly0["layer"]["inclination_deg"]),
            "| Coulomb / Roscoe / Arthur from the DEM's φ, ψ [°] | %s / %s / %s | — | — |" % (
                sp([r["classical"]["coulomb"] for r in rs], 1), sp([r["classical"]["roscoe"] for r in rs], 1),
                sp([r["classical"]["arthur"] for r in rs], 1)),
            "| thickness from the intervals, corrected [d] | %s | — | %.2f (half peak) |" % (
                sp(cor, 2), ly0["band"]["thickness_diameters_final"]["half_peak"]),
            "| thickness from the accumulated field, corrected [d] | %s | — | — |" % sp(cacc, 2),
            "| disc / continuum rotation in the band | %s | — | %.2f |" % (
                sp([r["dem_ratio"] for r in rs], 2), lc0["omega"] / lc0["Omega"] if lc0["Omega"] else float("nan")), ""]


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "fe-scene":
        sys.stdout.write(fe_scene(json.load(open(os.path.join(sys.argv[2], "run.json")))))
    elif len(sys.argv) == 4 and sys.argv[1] == "fe-band":
        fe_band(sys.argv[2], sys.argv[3])
    else:
        die("usage: python3 -m verification.reports.dem_walled_report fe-scene RUNDIR | fe-band FE_OUT OUT.json")


if __name__ == "__main__":
    main()
