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

OUTDIR/laws.json lists every variant (name, label, overrides, exit statuses, seconds) and the
derivation of hertz_mindlin_kn's E_p; verification/reports/reproduction reads it for its
"## Other contact laws" section. Standard library only. Exit status: 0 every run finished (a scene
whose analysis fails still counts: the section says so); 1 missing binary; 2 bad usage.
"""
import json
import math
import os
import sys
import time
import tomllib

from verification.reports.common import ROOT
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
    total = time.monotonic() - t0
    doc = {
        "hertz_kn": kn,
        "variants": [{"name": n, "law": f, "label": l,
                      "overrides": {"[%s] %s" % tk: val for tk, val in sorted(ov.items())},
                      "exit_status": status[n], "seconds": round(secs[n], 2)} for n, f, l, ov in vs],
        "scenes": LAW_SCENES,
        "total_seconds": round(total, 2),
        "jobs": JOBS,
    }
    with open(os.path.join(outdir, "laws.json"), "w") as f:
        json.dump(doc, f, indent=1, ensure_ascii=False)
        f.write("\n")
    sys.stderr.write("laws: %d variants in %.1f s wall clock (%s)\n" % (len(vs), total, outdir))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
