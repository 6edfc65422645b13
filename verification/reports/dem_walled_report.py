#!/usr/bin/env python3
"""The walled DEM specimen against the analysis, the layer and the 2D FE (issue 13): the section
"Walled specimen" of verification/DEM.md, imported by dem_report.py.

    python3 -m verification.reports.dem_walled_report fe-scene RUNDIR           the FE scene at the DEM's
                                                                                geometry and mapping (stdout)
    python3 -m verification.reports.dem_walled_report fe-band FE_OUT OUT.json   ω, Ω and γ inside the FE's
                                                                                band (its last field)

RUNDIR holds the walled run (run.json, series.csv) and what dem_band.py made of it
(band.csv, band_profiles.csv, band_fields.csv.gz, band_resolution.json); RUNDIR/fe the FE run at
the same geometry and parameters (summary.json, load_displacement.csv, fe_band.json). The model
side runs `shearband run` and `shearband layer` at the matched parameters. The mapping is the
periodic runs' (b): ν₀ = N⁻¹(Z of the prepared specimen) by (3.23), f_initial = its mean normal
contact force; nothing is fitted.
"""
import functools, gzip, json, math, os, subprocess, sys, tempfile, types

import numpy as np

from verification.reports import common, dem_band
from verification.reports.common import save
from verification.reports.dem_rules import agreement, direction_agreement, nu_of_N

plt = common.pyplot()
die = functools.partial(common.die, "dem_walled_report")

# The DEM onset rule, fixed before the run was looked at: the first interval from which, in it and
# every later one, the band's contrast (index - 1) is at least 3 times that of the shuffled field
# and the band direction stays within 10° of the last interval's.
ONSET_CONTRAST = 3.0
ONSET_DIRECTION_DEG = 10.0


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
    """The onset rule's contrast test: the band's contrast (index − 1) at least ONSET_CONTRAST
    times the shuffled field's."""
    return (r["index"] - 1) >= ONSET_CONTRAST * (r["index_shuffled"] - 1)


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


def figures(rundir, plotdir, band, ser, onset, marks):
    fields = {}
    for r in common.read_csv(os.path.join(rundir, "band_fields.csv.gz")):
        fields.setdefault(int(r["interval"]), []).append((float(r["x"]), float(r["y"]), float(r["dgamma"])))
    fe_field = os.path.join(rundir, "fe", "fe_field.csv.gz")
    fig, ax = plt.subplots(1, len(fields) + os.path.exists(fe_field), figsize=(4 * (len(fields) + 1), 6))
    if os.path.exists(fe_field):
        pts = [(float(r["x_diameters"]), float(r["y_diameters"]), float(r["dgamma"])) for r in common.read_csv(fe_field)]
        x, y, v = (np.array(t) for t in zip(*pts))
        a = np.atleast_1d(ax)[-1]
        sc = a.scatter(x, y, c=v, s=2, marker="s", cmap="viridis", vmin=0, vmax=np.percentile(v, 99))
        a.set_aspect("equal")
        a.set_title("FE at the same geometry: Δγ of its last step\n(x, y in diameters)", fontsize=8)
        fig.colorbar(sc, ax=a, shrink=0.5)
    for a, (k, pts) in zip(np.atleast_1d(ax), sorted(fields.items())):
        x, y, v = (np.array(t) for t in zip(*pts))
        lim = np.percentile(v, 98)
        sc = a.scatter(x, y, c=v, s=4, cmap="viridis", vmin=0, vmax=lim)
        r = band[k - 1]
        a.set_aspect("equal")
        a.set_title("Δγ, interval %d (γ %.3f → %.3f)\nband φ = %d°, %.1f d" % (
            k, r["gamma_from"], r["gamma_to"], r["phi_deg"], r["thickness_diameters"]), fontsize=8)
        fig.colorbar(sc, ax=a, shrink=0.5)
    fig.tight_layout()
    save(fig, os.path.join(plotdir, "walled_fields.png"), 72)

    g = [0.5 * (r["gamma_from"] + r["gamma_to"]) for r in band]
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    ax[0].plot(g, [r["index"] for r in band], "k.-", label="localisation index (DEM)")
    ax[0].plot(g, [r["index_shuffled"] for r in band], "k:", label="same, field shuffled")
    a2 = ax[0].twinx()
    a2.plot([r["gamma"] for r in ser], [r["stress_ratio"] for r in ser], "C0-", lw=1)
    a2.set_ylabel("σ22/σ11 (DEM)", color="C0")
    for (lab, gv, st) in marks:
        if gv is not None and math.isfinite(gv):
            ax[0].axvline(gv, ls=st, color="C3" if "DEM" in lab else "C2", lw=1)
            ax[0].text(gv, ax[0].get_ylim()[1], lab, rotation=90, va="top", fontsize=7)
    ax[0].set_xlabel("γ (global)"); ax[0].set_ylabel("index"); ax[0].legend(fontsize=7, loc="center right")
    ax[1].plot(g, [r["thickness_diameters"] for r in band], "k.-", label="DEM thickness [d]")
    ax[1].plot(g, [r["inclination_deg"] / 10 for r in band], "C1.-", label="DEM inclination / 10 [°]")
    if onset is not None:
        ax[1].axvline(band[onset]["gamma_from"], color="C3", lw=1)
    ax[1].set_xlabel("γ (global)"); ax[1].legend(fontsize=7)
    fig.tight_layout()
    save(fig, os.path.join(plotdir, "walled_evolution.png"), 100)


def load_run(rundir, exe):
    """The walled run and its band measures, the FE at its geometry (when it was run) and the model
    at the matched parameters: the analysis and the layer, run here."""
    meta = json.load(open(os.path.join(rundir, "run.json")))
    resol = json.load(open(os.path.join(rundir, "band_resolution.json")))
    s = types.SimpleNamespace(
        meta=meta, ser=common.read_csv(os.path.join(rundir, "series.csv"), numbers=True),
        band=common.read_csv(os.path.join(rundir, "band.csv"), numbers=True), resol=resol,
        slip=resol["synthetic"][0]["measured_thickness"], p=matched_params(meta), fe=None, fe_b=None)
    with tempfile.TemporaryDirectory(prefix="dem_walled_") as work:
        s.an, _ = run_model(exe, "run", 'description = "walled DEM, matched"\n' + model_table(s.p), work)
        s.ly, ly_out = run_model(exe, "layer", 'description = "walled DEM, matched"\n' + model_table(s.p), work)
        s.lc = layer_centre(ly_out)
    fe_dir = os.path.join(rundir, "fe")
    if os.path.exists(os.path.join(fe_dir, "fe_band.json")):
        s.fe = json.load(open(os.path.join(fe_dir, "summary.json")))
        s.fe_b = json.load(open(os.path.join(fe_dir, "fe_band.json")))
    s.W, s.H = geometry(meta)
    return s


def band_onsets(s):
    """The stress peak, the declared rule's onset, and the dominant band (described after the
    first look; used for the comparison) with the intervals from its first that hold it."""
    s.ipk = max(range(len(s.ser)), key=lambda i: s.ser[i]["stress_ratio"])
    s.k_decl = dem_onset(s.band)
    s.dom = dominant_band(s.band)
    s.k_on = s.dom["first"] if s.dom else None
    s.onset_rule = "the dominant band's first interval, a description added after the first look"
    s.post = [s.band[k] for k in range(s.k_on, len(s.band)) if s.dom["hit"][k]] if s.k_on is not None else []


def fe_outcome(s):
    """The FE's band onset, or why it has no single band (a note for the table)."""
    s.fe_gamma = s.fe["band"]["gamma"] if fe_is_band(s.fe, s.W) else None
    s.fe_note = ""
    if s.fe and not fe_is_band(s.fe, s.W):
        s.fe_note = ("no single inclined band: its measure gives %.1f° and %.1f diameters at step %s (Δ/H %.4f), a "
                     "pattern of crossing bands from the platens (picture); status: %s" % (
                         s.fe["band"].get("inclination_folded_deg", float("nan")),
                         s.fe["band"].get("thickness_diameters", float("nan")),
                         s.fe["band"].get("step"), s.fe["band"].get("strain", float("nan")),
                         s.fe["status"].split(" (")[0]))


def setup_text(s):
    """The specimen, the matched parameters, how the band is measured and its resolution."""
    ini = s.meta["initial_state"]
    return ["## Walled specimen: the band", "",
         "%d discs in a box of %.3f m × %.3f m (%d × %d mean diameters) between frictionless rigid walls: the top wall "
         "moves down at a constant rate (inertial number %.1e), the right wall holds σ11 = −p₀ = %.3g N/m (servo on the "
         "stiffness of its own contacts), left and bottom are fixed. Seed %d, μ_prep = %g, μ = %g. After preparation: void "
         "ratio %.4f, Z = %.3f (disc–disc contacts), mean f_n = %.1f N. Preparation %d steps, test %d steps of %.3g s; "
         "wall time %.0f s + %.0f s (%.2f µs per disc-step; load average %s → %s). %d particle snapshots; the raw "
         "snapshots are not committed (`scripts/dem.sh --walled` regenerates them, and everything below, in one command)." % (
             s.meta["n_discs"], s.meta["width0"], s.meta["height0"], s.W, s.H, s.meta["args"]["inertial"], s.meta["args"]["p0"],
             s.meta["args"]["seed"], s.meta["args"]["mu_prep"], s.meta["args"]["mu"], ini["void_ratio"], ini["Z"], ini["fn_mean"],
             s.meta["steps_preparation"], s.meta["steps_test"], s.meta["dt"], s.meta["wall_seconds"]["preparation"],
             s.meta["wall_seconds"]["test"], s.meta["cost_us_per_particle_step"], "/".join(s.meta["load_average"]["start"]),
             "/".join(s.meta["load_average"]["end"]), len(s.meta["snapshots"])), "",
         "Matched model parameters (mapping (b) of the periodic runs, from this specimen's own state): ν₀ = N⁻¹(Z) = %.4f, "
         "f_initial = %.1f N, k_n = %g, k_t = %g, k_s = k_ns = %g, μ = %g, R = %.5g m. The analysis (`shearband run`) and "
         "the layer (`shearband layer`, its default options) run at these; the FE (`shearband-fe`, scene from "
         "`dem_walled_report.py fe-scene`) on a %d × %d diameter specimen with h = 1 diameter, smooth platens, σ11 held and "
         "its default weak zone at mid-height of the left side; the FE's band is its own measure (summary.json), the rotation "
         "in it the mean over the cells above half the contrast of the last step's Δγ (`fe-band`)." % (
             s.p["nu0"], s.p["f_initial"], s.p["k_n"], s.p["k_t"], s.p["k_s"], s.p["mu"], s.p["R"], s.W, s.H), "",
         "**How the DEM's band is measured** (verification/reports/dem_band.py): per interval between snapshots, each disc's incremental "
         "displacement gradient is a least-squares plane through the increments of the discs within %.1f mean diameters; "
         "Δγ = √((G11−G22)² + (G12+G21)²), averaged over the same neighbours; the band is the straight line of largest "
         "contrast of Δγ's slice medians (slices %.1f diameter wide, direction scanned in 1° steps), its thickness the "
         "full width at half contrast. The localisation index is the largest slice median over the median slice; the same "
         "measure on the field shuffled among the discs gives the index of noise. Onset rule (fixed before the run was "
         "looked at): the first interval from which the contrast (index − 1) is at least %g times the shuffled field's "
         "and the band direction within %g° of the last interval's, in it and every later one. On this run that rule "
         "answers %s: the dominant line alternates between a band and its conjugate (bands reflect at the "
         "frictionless walls) and a few intervals fall short of the contrast. So a description was added after the "
         "first look, and the comparison below uses it: the *dominant band* is the modal inclination, folded into "
         "[0°, 90°], of the intervals that pass the contrast test (here %s°, %s of the %d intervals), its *first "
         "interval* the first from which such intervals are at least half of those to the end (%s); the band's "
         "measures below are means over the intervals from there that hold it." % (
             dem_band.FIT_RADIUS, dem_band.SLICE, ONSET_CONTRAST, ONSET_DIRECTION_DEG,
             ("interval %d (γ = %.4f)" % (s.k_decl + 1, s.band[s.k_decl]["gamma_from"])) if s.k_decl is not None else "no onset",
             s.dom["inclination"] if s.dom else "—", s.dom["hits"] if s.dom else 0, len(s.band),
             ("interval %d, γ = %.4f" % (s.k_on + 1, s.band[s.k_on]["gamma_from"])) if s.k_on is not None else "none"), "",
         "**Resolution** (the measure on synthetic Gaussian shear bands at 60° on this specimen's discs): true thickness → "
         "measured: %s diameters. A slip line reads as %.2f diameters; the measured thickness behaves as √(t² + %.2f²), so "
         "the table also gives t = √(measured² − %.2f²)." % (
             ", ".join("%g → %.2f" % (r["true_thickness"], r["measured_thickness"]) for r in s.resol["synthetic"]),
             s.slip, s.slip, s.slip), "",
         "Per interval (· the intervals that hold the dominant band; first: its first interval):", "",
         "| interval | γ from → to | band φ | inclination | thickness measured [d] | t corrected [d] | index (shuffled) | Δγ in band / outside | Δω in band | ΔΩ in band |",
         "|---|---|---|---|---|---|---|---|---|---|"]


def interval_table(s, rel):
    """One row per interval, and the two pictures."""
    L = []
    for r in s.band:
        L.append("| %d%s | %.4f → %.4f | %d° | %d° | %.2f | %.2f | %.2f (%.2f) | %.4f / %.4f | %+.4f | %+.4f |" % (
            r["interval"], (" (first)" if s.k_on is not None and r["interval"] - 1 == s.k_on else "") +
            (" ·" if s.dom and s.dom["hit"][int(r["interval"]) - 1] else ""), r["gamma_from"],
            r["gamma_to"], r["phi_deg"], r["inclination_deg"], r["thickness_diameters"],
            resolution_corrected(r["thickness_diameters"], s.slip), r["index"], r["index_shuffled"], r["dgamma_band"],
            r["dgamma_outside"], r["domega_band"], r["dOmega_band"]))
    L += ["", "![Δγ fields](%s/walled_fields.png)" % rel, "", "![band evolution](%s/walled_evolution.png)" % rel, ""]
    return L


def band_after_onset(s):
    """The dominant band over the intervals after its onset: onset, inclination, thickness, rotation."""
    def mean(key, rows):
        return sum(r[key] for r in rows) / len(rows) if rows else float("nan")
    d = types.SimpleNamespace()
    if s.post:
        d.dem_ratio, om_per_g, gb = band_rotation(s.post)
        d.dem_on = s.band[s.k_on]["gamma_from"]
        d.dem_incl = mean("inclination_deg", s.post)
        d.dem_t = mean("thickness_diameters", s.post)
        d.dem_rot = ("Δω/ΔΩ = %.2f (least-squares slope over the intervals after onset, sign-free: conjugate bands "
                     "turn the other way), Σ|ΔΩ|/ΣΔγ = %.2f over a band shear of %.3f" % (
                         d.dem_ratio, om_per_g, gb))
    else:
        d.dem_on = d.dem_incl = d.dem_t = d.dem_ratio = float("nan")
        d.dem_rot = "no band by the onset rule"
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
    """The DEM against the analysis, the layer and the FE."""
    return ["### DEM against the model", "",
          "| quantity | DEM | analysis | layer | FE |", "|---|---|---|---|---|",
          "| onset of localisation, γ | %s (stress peak at %.4f) | %.4f (%s) | %.4f | %s |" % (
              ("%.4f (%s)" % (d.dem_on, s.onset_rule)) if math.isfinite(d.dem_on) else "none", s.ser[s.ipk]["gamma"], s.an["onset"]["shear_strain"],
              s.an["onset"]["crossing"], s.ly["onset"]["gamma"],
              ("%.4f (mean γ at the band step %d, Δ/H %.4f)" % (s.fe_gamma, s.fe["band"]["step"], s.fe["band"]["strain"])) if s.fe_gamma
              else (s.fe_note or "—")),
          "| inclination from X1 [°] | %s | %.2f | %.2f (imposed) | %s |" % (
              "%.1f (mean after onset)" % d.dem_incl if math.isfinite(d.dem_incl) else "—", s.an["onset"]["inclination_deg"],
              s.ly["layer"]["inclination_deg"],
              ("%.1f (folded)" % s.fe["band"]["inclination_folded_deg"]) if s.fe_gamma else "—"),
          "| thickness [diameters] | %s | %.2f at onset, %.2f at γ = %.2f (π/β) | %.2f (half peak, γ_c = %.2f) | %s |" % (
              ("%.2f measured, %.2f corrected (mean after onset)" % (d.dem_t, resolution_corrected(d.dem_t, s.slip))) if math.isfinite(d.dem_t) else "—",
              s.an["band"]["thickness_diameters_initial"], s.an["band"]["thickness_diameters_final"], s.an["band"]["final_shear_strain"],
              s.ly["band"]["thickness_diameters_final"]["half_peak"], s.ly["band"]["gamma_final"],
              ("%.2f (FWHM of the step increment, ±h/2)" % s.fe["band"]["thickness_diameters"]) if s.fe_gamma else "—"),
          "| rotation in the band | %s | ω at the centre %.4f rad at γ = %.2f | ω = %+.4f, Ω = %+.4f at γ_c = %.3f: ω/Ω = %.2f | %s |" % (
              d.dem_rot, s.an["band"]["omega_centre_final"], s.an["band"]["final_shear_strain"], s.lc["omega"], s.lc["Omega"],
              s.lc["gamma"], s.lc["omega"] / s.lc["Omega"] if s.lc["Omega"] else float("nan"),
              ("mean \\|ω\\| = %.4f, \\|Ω\\| = %.4f at γ = %.3f in the band (%d cells): ω/Ω = %.2f" % (
                  s.fe_b["omega_abs_band"], s.fe_b["Omega_abs_band"], s.fe_b["gamma_band"], s.fe_b["cells_in_band"],
                  s.fe_b["omega_over_Omega"])) if s.fe else "—"), ""]


def classical_inclinations(ser, ipk):
    """Classical band inclinations from the DEM's own response (from X1, the minor principal
    stress direction): Coulomb 45° + φ/2 (peak friction angle), Roscoe 45° + ψ/2 (dilatancy
    angle after the peak, sin ψ = dε_v/dγ), Arthur 45° + (φ + ψ)/4."""
    rpk = ser[ipk]["stress_ratio"]
    phi_pk = math.degrees(math.asin((rpk - 1) / (rpk + 1)))
    tail = ser[ipk:]
    gm = sum(x["gamma"] for x in tail) / len(tail); vm = sum(x["eps_v"] for x in tail) / len(tail)
    slope = (sum((x["gamma"] - gm) * (x["eps_v"] - vm) for x in tail) / sum((x["gamma"] - gm) ** 2 for x in tail)
             if len(tail) > 2 else float("nan"))
    psi = math.degrees(math.asin(max(-1.0, min(1.0, slope)))) if math.isfinite(slope) else float("nan")
    return {"phi": phi_pk, "psi": psi, "coulomb": 45 + phi_pk / 2, "roscoe": 45 + psi / 2,
                 "arthur": 45 + (phi_pk + psi) / 4}


def section(rundir, plotdir, rel, exe):
    """The section "Walled specimen" of DEM.md (lines) and its numbers for findings (dict)."""
    s = load_run(rundir, exe)
    band_onsets(s)
    fe_outcome(s)
    marks = [("DEM onset", s.band[s.k_on]["gamma_from"] if s.k_on is not None else None, "-"),
             ("DEM peak", s.ser[s.ipk]["gamma"], "--"), ("analysis onset", s.an["onset"]["shear_strain"], "-."),
             ("layer onset", s.ly["onset"]["gamma"], ":"), ("FE band", s.fe_gamma, "-")]
    figures(rundir, plotdir, s.band, s.ser, s.k_on, marks)
    L = setup_text(s) + interval_table(s, rel)
    d = band_after_onset(s)
    peak_lines, pks = after_peak(s)
    L += peak_lines + comparison_table(s, d)
    if s.fe_note:
        L += ["The FE at the DEM's geometry: %s. Its rotation entry is over the cells above half the contrast of that "
              "pattern's last Δγ." % s.fe_note, ""]
    res = {"fe_gamma": s.fe_gamma, "fe_note": s.fe_note, "classical": classical_inclinations(s.ser, s.ipk),
           "dem_onset": d.dem_on, "onset_rule": s.onset_rule, "dem_ratio": d.dem_ratio, "dem_peak": s.ser[s.ipk]["gamma"],
           "analysis": s.an, "layer": s.ly, "layer_centre": s.lc, "fe": s.fe, "fe_band": s.fe_b, "post_peak": pks,
           "dem_incl": d.dem_incl, "dem_t": d.dem_t, "slip": s.slip, "post": s.post}
    return L + findings(res), res

def findings(r):
    """The band comparison in words, every number from section()'s results, verdicts by rule
    (20 % for a scalar, 15° for a direction)."""
    an, ly, fe, lc, fb = r["analysis"], r["layer"], r["fe"], r["layer_centre"], r["fe_band"]
    L = ["### Findings: the band", "",
         "Rules as above: a scalar *agrees* within 20 %, a direction within 15°.", ""]
    if not math.isfinite(r["dem_onset"]):
        pk = r["post_peak"]
        L += ["- **No persistent band** by the onset rule over the test: the dominant line changes direction from "
              "interval to interval (transient micro-bands, see the table). So there is no onset to compare."]
        if pk:
            L += ["- **The transient bands after the stress peak** against the model: inclination %.1f° ± %.1f° against the "
                  "analysis's %.2f° (%s); thickness %.2f diameters (corrected) against the layer's half-peak %.2f (%s) and the "
                  "FE's %s; disc rotation / continuum rotation %.2f against the layer's %.2f (%s)." % (
                      pk["incl"], pk["incl_sd"], an["onset"]["inclination_deg"],
                      "agrees" if abs(pk["incl"] - an["onset"]["inclination_deg"]) <= 15 else "differs",
                      resolution_corrected(pk["t"], r["slip"]), ly["band"]["thickness_diameters_final"]["half_peak"],
                      agreement(ly["band"]["thickness_diameters_final"]["half_peak"], resolution_corrected(pk["t"], r["slip"])),
                      ("%.2f" % fe["band"]["thickness_diameters"]) if r["fe_gamma"] is not None else "—",
                      pk["ratio"], lc["omega"] / lc["Omega"] if lc["Omega"] else float("nan"),
                      agreement(lc["omega"] / lc["Omega"] if lc["Omega"] else float("nan"), pk["ratio"]))]
        L += [""]
        return L
    fe_on = r["fe_gamma"] if r["fe_gamma"] is not None else float("nan")
    def ddeg(a, b):
        return direction_agreement(a, b, 1)
    t_dem = resolution_corrected(r["dem_t"], r["slip"])
    L += ["1. **Onset** (rule: %s). The DEM localises at γ = %.4f (its stress peak at %.4f). The analysis predicts %.4f: %s; "
          "the layer %.4f: %s; the FE's band forms at a mean γ of %s: %s." % (
              r["onset_rule"], r["dem_onset"], r["dem_peak"], an["onset"]["shear_strain"],
              agreement(an["onset"]["shear_strain"], r["dem_onset"]),
              ly["onset"]["gamma"], agreement(ly["onset"]["gamma"], r["dem_onset"]),
              "%.4f" % fe_on if math.isfinite(fe_on) else "— (no band)", agreement(fe_on, r["dem_onset"])),
          "2. **Inclination** from X1 (the lateral direction): DEM %.1f° (mean after onset), analysis %.2f°: %s; "
          "FE %s." % (
              r["dem_incl"], an["onset"]["inclination_deg"], ddeg(an["onset"]["inclination_deg"], r["dem_incl"]),
              ("%.1f°: %s" % (fe["band"]["inclination_folded_deg"], ddeg(fe["band"]["inclination_folded_deg"], r["dem_incl"])))
              if math.isfinite(fe_on) else "—"),
          "3. **Thickness.** DEM %.2f diameters measured, %.2f after the measure's own width is taken out. The layer's "
          "half-peak width at γ_c = %.2f is %.2f: %s; the analysis's π/β %.2f at onset and %.2f at γ = %.2f; the FE %s "
          "(its mesh h = 1 diameter bounds it from below)." % (
              r["dem_t"], t_dem, ly["band"]["gamma_final"], ly["band"]["thickness_diameters_final"]["half_peak"],
              agreement(ly["band"]["thickness_diameters_final"]["half_peak"], t_dem), an["band"]["thickness_diameters_initial"],
              an["band"]["thickness_diameters_final"], an["band"]["final_shear_strain"],
              ("%.2f: %s" % (fe["band"]["thickness_diameters"], agreement(fe["band"]["thickness_diameters"], t_dem)))
              if math.isfinite(fe_on) else "—")]
    c = r["classical"]
    L += ["4. **Classical inclinations from the DEM's own response** (from X1): its peak friction angle φ = %.1f° "
          "(σ22/σ11 at the peak) and dilatancy angle ψ = %.1f° (sin ψ = dε_v/dγ after the peak) give Coulomb "
          "45° + φ/2 = %.1f°, Roscoe 45° + ψ/2 = %.1f°, Arthur 45° + (φ + ψ)/4 = %.1f°; the DEM's band is at %.1f°, "
          "nearest %s." % (
              c["phi"], c["psi"], c["coulomb"], c["roscoe"], c["arthur"], r["dem_incl"],
              min((("Coulomb", c["coulomb"]), ("Roscoe", c["roscoe"]), ("Arthur", c["arthur"])),
                  key=lambda kv: abs(kv[1] - r["dem_incl"]) if math.isfinite(kv[1]) else 1e9)[0])]
    dem_ratio = r["dem_ratio"]
    lr = lc["omega"] / lc["Omega"] if lc["Omega"] else float("nan")
    L += ["5. **Rotation in the band.** After onset the DEM's discs in the band turn by %.2f times the continuum "
          "rotation Ω of their neighbourhood (Δω/ΔΩ, the least-squares slope over the intervals). The layer's centre: "
          "ω/Ω = %.2f: %s; the FE's band: ω/Ω = %s." % (
              dem_ratio, lr, agreement(lr, dem_ratio),
              ("%.2f: %s" % (fb["omega_over_Omega"], agreement(fb["omega_over_Omega"], dem_ratio))) if fb else "—"),
          "6. **Likely cause.** As in the periodic runs (above: the model much stiffer, without a peak, compacting "
          "where the DEM dilates), the affine kinematics (3.14)–(3.16): the DEM softens and dilates from its peak "
          "(γ = %.4f) and localises around it, at an inclination near Roscoe's dilatancy angle; the model hardens "
          "and compacts, and its bifurcation condition holds only at γ = %.4f, %.1f times later, at %.1f°, %.1f° "
          "from the DEM's band and %.1f° from Coulomb's angle of the DEM's own friction." % (
              r["dem_peak"], an["onset"]["shear_strain"], an["onset"]["shear_strain"] / r["dem_onset"],
              an["onset"]["inclination_deg"], abs(an["onset"]["inclination_deg"] - r["dem_incl"]),
              abs(an["onset"]["inclination_deg"] - c["coulomb"])), ""]
    return L


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "fe-scene":
        sys.stdout.write(fe_scene(json.load(open(os.path.join(sys.argv[2], "run.json")))))
    elif len(sys.argv) == 4 and sys.argv[1] == "fe-band":
        fe_band(sys.argv[2], sys.argv[3])
    else:
        die("usage: python3 -m verification.reports.dem_walled_report fe-scene RUNDIR | fe-band FE_OUT OUT.json")


if __name__ == "__main__":
    main()
