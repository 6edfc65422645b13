#!/usr/bin/env python3
"""Run the default scene and the figure scenes under every contact law (issue 22, item 6).

Usage: /usr/bin/python3 -m verification.reports.laws OUTDIR [SHEARBAND]   (from the repository root)

For each variant below, scenes/default.toml and scenes/fig2.toml ... scenes/fig9.toml, as shipped
(the Readings matrix's literal row), are copied to OUTDIR/<variant>/scenes/ with the variant's
[model] keys set and run with `SHEARBAND run SCENE --out OUTDIR/<variant>/<scene> --no-plots`, two
at a time (the runner of verification/reports/readings.py).

Variants (LAWS.md; nothing is fitted):
  paper                    law = "paper", the shipped scenes themselves
  rolling_limit_0.05, _0.1, _0.3
                           law = "rolling_limit", eta_r = 0.05, 0.1, 0.3
  hertz_mindlin_kn         law = "hertz_mindlin", E_p such that the Hertz normal stiffness at the
                           initial overlap of scenes/default.toml equals its k_n (hertz_kn_E_p),
                           nu_p at its default
  hertz_mindlin_glass      law = "hertz_mindlin", E_p = 7e10 Pa (glass), nu_p at its default

The layer (LAYER.md; issue 22, item 6: the rolling limit can act only where the moment balance is
solved across the band): scenes/layer.toml as shipped (the continuum reading) and its cosserat and
none readings ([layer] spin set, as verification/LAYER.md's runs do), each under every variant,
copied to OUTDIR/<variant>/layer_<reading>/scenes/layer.toml and run with `SHEARBAND layer SCENE
--out OUTDIR/<variant>/layer_<reading>/layer --no-plots`. For a law with a rolling limit, every
quadrature point of the last profile (layer_profiles.csv: the global state there) is evaluated with
`SHEARBAND eval` under the run's recorded parameters, and the Φ-weighted fraction (2.4) of its
contact directions in a rolling-slide region (roll_plus, roll_minus) is written to
OUTDIR/<variant>/layer_<reading>/rolling.json beside the contact fraction found so (checked against
the profile's own contact_fraction column).

OUTDIR/laws.json lists every variant (name, label, overrides, exit statuses, seconds) and the
derivation of hertz_mindlin_kn's E_p; verification/reports/reproduction reads it for its
"## Other contact laws" section. Standard library only. Exit status: 0 every run finished (a scene
whose analysis fails still counts: the section says so); 1 missing binary; 2 bad usage.
"""
import concurrent.futures
import json
import math
import os
import subprocess
import sys
import time
import tomllib

from verification.reports.common import ROOT, fnum, read_csv
from verification.reports.readings import JOBS, outdir_and_binary, run_all
from verification.reports.reproduction.outputs import SCENES

LAW_SCENES = ["default"] + SCENES
NU_P_DEFAULT = 0.25  # LAWS.md §2's default of nu_p, which the hertz_mindlin variants keep
GLASS_E_P = 7.0e10   # Pa, LAWS.md §2's default of E_p (glass)


def hertz_kn_E_p(scene="default"):
    """The E_p whose Hertz normal stiffness at the initial overlap equals the scene's k_n (LAWS.md §2).

    f_n = −(4/3) E* √R* δ^(3/2) gives k(δ) = −df_n/dδ = 2 E* √R* δ^(1/2) = (3/2) |f_n|/δ, so
    k(δ₀) = k_n at δ₀ = (3/2) |f_initial| / k_n, and then E* = 3 |f_initial| / (4 √R* δ₀^(3/2)),
    E_p = 2 (1 − ν_p²) E*, R* = R/2. Returns a dict of the inputs and results."""
    with open(os.path.join(ROOT, "scenes", scene + ".toml"), "rb") as f:
        m = tomllib.load(f)["model"]
    R, k_n, g = float(m["R"]), float(m["k_n"]), float(m["g"])
    fi = m.get("f_initial", "printed")
    # MODEL.md §7.1: "printed" is (3.2) as printed, −g k_n R/(2π); "g_kn_R" is −g k_n R
    f0 = {"printed": -g * k_n * R / (2 * math.pi), "g_kn_R": -g * k_n * R}.get(fi, fi)
    f0 = float(f0)
    delta0 = 1.5 * abs(f0) / k_n
    E_star = 3 * abs(f0) / (4 * math.sqrt(R / 2) * delta0 ** 1.5)
    return {"scene": "scenes/%s.toml" % scene, "R": R, "k_n": k_n, "g": g, "f_initial": f0,
            "nu_p": NU_P_DEFAULT, "delta0": delta0, "delta0_over_R": delta0 / R, "E_star": E_star,
            "E_p": 2 * (1 - NU_P_DEFAULT ** 2) * E_star}


def variants(E_p_kn):
    """name, family, label, {(table, key): TOML value}, as the readings runner takes them."""
    def law(name, key, value):
        return {("model", "law"): '"%s"' % name, ("model", key): repr(value)}
    rl = [("rolling_limit_%g" % e, "rolling_limit", "rolling_limit η_r = %g" % e, law("rolling_limit", "eta_r", e))
          for e in (0.05, 0.1, 0.3)]
    hm = [("hertz_mindlin_kn", "hertz_mindlin", "hertz_mindlin E_p = %.4g Pa (k_n at δ₀)" % E_p_kn,
           law("hertz_mindlin", "E_p", E_p_kn)),
          ("hertz_mindlin_glass", "hertz_mindlin", "hertz_mindlin E_p = 7e10 Pa (glass)",
           law("hertz_mindlin", "E_p", GLASS_E_P))]
    return [("paper", "paper", "paper (the shipped scenes)", {})] + rl + hm


# name, what it is, the [layer] keys set on scenes/layer.toml (as verification/LAYER.md's runs)
LAYER_READINGS = [
    ("continuum", "scenes/layer.toml as shipped: [analysis] spin continuum, [layer] spin analysis", {}),
    ("cosserat", "[layer] spin cosserat (θ_B and the start from the continuum analysis)", {("layer", "spin"): '"cosserat"'}),
    ("none", "[layer] spin none (θ_B, the analysis onset and the start from the analysis with spin none)",
     {("layer", "spin"): '"none"'}),
]
# summary.json "parameters" members that are not `--set` parameters
NOT_PARAMETERS = ("f_initial_source", "f_initial_spec", "law_path", "unused_parameters")


def layer_dir(outdir, variant, reading):
    """The directory of one layer run's scene copy, log and rolling.json; its output is <it>/layer."""
    return os.path.join(outdir, variant, "layer_" + reading)


def layer_jobs(vs):
    """(name, family, label, overrides) of every (variant, layer reading), for readings.run_all."""
    return [("%s/layer_%s" % (n, r), f, l, {**ov, **rov}) for n, f, l, ov in vs for r, _, rov in LAYER_READINGS]


def eval_args(params):
    """`--set` arguments that give `shearband eval` the parameters a run recorded (its law's only:
    a parameter of another law is refused)."""
    unused = set(params.get("unused_parameters", []))
    out = []
    for k, v in params.items():
        if k in NOT_PARAMETERS or k in unused:
            continue
        out += ["--set", "%s=%s" % (k, v if isinstance(v, str) else repr(v))]
    return out


def roll_fractions(binary, params, q):
    """(Φ-weighted fraction of the contact directions in roll_plus/roll_minus, contact fraction) at
    the global state q = (e11, e12, e21, e22, k1, k2), from the regions `shearband eval` prints."""
    p = subprocess.run([binary, "eval", "--strain", ",".join(repr(x) for x in q[:4]),
                        "--curvature", ",".join(repr(x) for x in q[4:]), "--no-tangent"] + eval_args(params),
                       capture_output=True, text=True, check=True)
    chi = float(params.get("chi", 0))
    w_contact = w_roll = 0.0
    for r in json.loads(p.stdout)["regions"]:
        if r["mode"] == "none":
            continue
        a, b = r["from"], r["to"]
        w = (b - a) + 0.5 * chi * (math.sin(2 * b) - math.sin(2 * a))  # ∫ (1 + χ cos 2θ) dθ, as (2.4)
        w_contact += w
        if r.get("roll") in ("roll_plus", "roll_minus"):
            w_roll += w
    return (w_roll / w_contact if w_contact > 0 else 0.0), w_contact / (2 * math.pi)


def layer_rolling(binary, d):
    """rolling.json of one layer run of a law with a rolling limit: the fraction at every quadrature
    point of the last profile, and at the centre and the half-peak edges (nearest points)."""
    out = os.path.join(d, "layer")
    try:
        with open(os.path.join(out, "summary.json")) as f:
            summ = json.load(f)
        rows = read_csv(os.path.join(out, "layer_profiles.csv"))
    except (OSError, ValueError) as e:
        return {"error": str(e)}
    last = max(fnum(r["profile"]) for r in rows)
    rows = [r for r in rows if fnum(r["profile"]) == last]
    keys = ("e11", "e12", "e21", "e22", "k1", "k2")
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=JOBS) as ex:
            fr = list(ex.map(lambda r: roll_fractions(binary, summ["parameters"], [float(r[k]) for k in keys]), rows))
    except subprocess.CalledProcessError as e:  # recorded: the section says the fraction is not obtained
        return write_json(os.path.join(d, "rolling.json"),
                          {"error": "shearband eval failed (exit %d): %s" % (e.returncode, (e.stderr or "").strip())})
    y = [fnum(r["y_diameters"]) for r in rows]
    w = fnum(summ["band"]["thickness_diameters_final"]["half_peak"])
    R = float(summ["parameters"]["R"])

    def nearest(y0):
        i = min(range(len(y)), key=lambda j: abs(y[j] - y0))
        return {"y_diameters": y[i], "fraction": fr[i][0], "kappa_R": math.hypot(fnum(rows[i]["k1"]), fnum(rows[i]["k2"])) * R}
    imax = max(range(len(y)), key=lambda j: fr[j][0])
    doc = {"gamma": fnum(rows[0]["gamma"]), "points": len(rows), "half_peak_diameters": w,
           "centre": nearest(0.0),
           "edges": [nearest(-w / 2), nearest(w / 2)] if math.isfinite(w) else [],
           "max": {"y_diameters": y[imax], "fraction": fr[imax][0]},
           "contact_fraction_largest_difference": max(abs(c - fnum(r["contact_fraction"])) for (_, c), r in zip(fr, rows)),
           "profile": [[yy, f0] for yy, (f0, _) in zip(y, fr)]}
    return write_json(os.path.join(d, "rolling.json"), doc)


def write_json(path, doc):
    """doc written to path (indented, a final newline); returns doc."""
    with open(path, "w") as f:
        json.dump(doc, f, indent=1, ensure_ascii=False)
        f.write("\n")
    return doc


def run_layers(outdir, binary, vs):
    """Every variant's layer runs, then the rolling fractions of the rolling_limit ones;
    {variant: {reading: exit status}}, wall seconds of the runs, wall seconds of the fractions."""
    t0 = time.monotonic()
    status, _ = run_all(outdir, binary, layer_jobs(vs), ["layer"], command="layer")
    out = {n: {} for n, _, _, _ in vs}
    for name, st in status.items():
        v, r = name.split("/layer_")
        out[v][r] = st["layer"]
    t1 = time.monotonic()
    for n, f, _, _ in vs:
        if f == "rolling_limit":
            for r, _, _ in LAYER_READINGS:
                layer_rolling(binary, layer_dir(outdir, n, r))
    return out, t1 - t0, time.monotonic() - t1


def main(argv):
    args = outdir_and_binary(argv, "laws", __doc__)
    if isinstance(args, int):
        return args
    outdir, binary = args
    kn = hertz_kn_E_p()
    vs = variants(kn["E_p"])
    t0 = time.monotonic()
    sys.stderr.write("laws: %d variants x %d scenes, %d at a time\n" % (len(vs), len(LAW_SCENES), JOBS))
    status, secs = {}, {}
    for v in vs:  # one variant after the other, so that its seconds are its own
        s, t = run_all(outdir, binary, [v], LAW_SCENES)
        status.update(s)
        secs.update(t)
        sys.stderr.write("laws: %s in %.1f s (run seconds summed)\n" % (v[0], secs[v[0]]))
    sys.stderr.write("laws: the layer, %d variants x %d readings\n" % (len(vs), len(LAYER_READINGS)))
    layer_status, layer_s, rolling_s = run_layers(outdir, binary, vs)
    total = time.monotonic() - t0
    doc = {
        "hertz_kn": kn,
        "variants": [{"name": n, "law": f, "label": l,
                      "overrides": {"[%s] %s" % tk: val for tk, val in sorted(ov.items())},
                      "exit_status": status[n], "seconds": round(secs[n], 2)} for n, f, l, ov in vs],
        "scenes": LAW_SCENES,
        "layer": {"scene": "scenes/layer.toml", "readings": [{"name": r, "label": l,
                                                                "overrides": {"[%s] %s" % tk: val for tk, val in ov.items()}}
                                                               for r, l, ov in LAYER_READINGS],
                  "exit_status": layer_status, "seconds": round(layer_s, 2), "rolling_seconds": round(rolling_s, 2)},
        "total_seconds": round(total, 2),
        "jobs": JOBS,
    }
    write_json(os.path.join(outdir, "laws.json"), doc)
    sys.stderr.write("laws: %d variants in %.1f s wall clock (%s)\n" % (len(vs), total, outdir))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
