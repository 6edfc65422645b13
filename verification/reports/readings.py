#!/usr/bin/env python3
"""Run the figure scenes under every reading of the paper (issue 10, item 3).

Usage: /usr/bin/python3 -m verification.reports.readings OUTDIR [SHEARBAND]   (from the repository root)

For each reading below, the figure scenes scenes/fig2.toml ... scenes/fig9.toml are copied to
OUTDIR/<reading>/scenes/ with that reading's keys set ([model] / [analysis] overrides of the
scene text; the shipped scenes stay the literal reading) and run with
`SHEARBAND run SCENE --out OUTDIR/<reading>/figN --no-plots`, two at a time (2 cores).

Readings (SHEARBAND.md section 6, MODEL.md section 7; nothing is fitted):
  literal                today's defaults: continuum spin, mu = 0.5, f_initial as printed, stop,
                         2 d_B = pi/beta
  spin_cosserat, spin_none, mu_0.25, mu_0.3, mu_0.4, mu_0.6, f_initial_g_kn_R,
  void_ratio_extrapolate, thickness_2pi
                         one choice changed each
  combinations           chosen from the single readings' verdicts by RULE below (a second pass)

RULE: a single reading "points to" a change when it improves the verdict of at least one claim
of MODEL.md section 8 over the literal reading (agree > partly > disagree/not evaluated). Of each
option family (spin, mu, f_initial, void_ratio_limit, thickness) the pointing reading with the
most verdict points is kept (ties: the first listed); the combinations are every pair of kept
readings from different families and, with three or more kept, all of them together. A single
reading with a claim that cannot be evaluated at all while one of its homogeneous paths ends at
the void-ratio limit of (3.23) points to void_ratio_limit = "extrapolate": it is also run so.

OUTDIR/readings.json lists every reading (name, label, overrides, kind, exit statuses, seconds)
and the rule's outcome; verification/reports/reproduction reads it for its "## Readings" section.
Standard library only. Exit status: 0 every run finished (a scene that fails analysis still
counts: its verdicts say so); 1 missing binary; 2 bad usage.
"""
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import time

from verification.reports.common import ROOT
# the same criteria as the main report
from verification.reports.reproduction.claims import evaluate_claims
from verification.reports.reproduction.outputs import SCENES, Ctx, Scene

JOBS = 2  # the machine's cores

# name, family, label, {(table, key): TOML value}
SINGLE = [
    ("literal", None, "literal (defaults)", {}),
    ("spin_cosserat", "spin", "spin cosserat", {("analysis", "spin"): '"cosserat"'}),
    ("spin_none", "spin", "spin none", {("analysis", "spin"): '"none"'}),
    ("mu_0.25", "mu", "μ = 0.25", {("model", "mu"): "0.25"}),
    ("mu_0.3", "mu", "μ = 0.3", {("model", "mu"): "0.3"}),
    ("mu_0.4", "mu", "μ = 0.4", {("model", "mu"): "0.4"}),
    ("mu_0.6", "mu", "μ = 0.6", {("model", "mu"): "0.6"}),
    ("f_initial_g_kn_R", "f_initial", "f_initial = −g k_n R", {("model", "f_initial"): '"g_kn_R"'}),
    ("void_ratio_extrapolate", "void_ratio_limit", "void_ratio_limit extrapolate",
     {("analysis", "void_ratio_limit"): '"extrapolate"'}),
    ("thickness_2pi", "thickness", "thickness 2π/β", {("analysis", "thickness"): '"two_pi_over_beta"'}),
]
POINTS = {"agree": 2, "partly": 1}


def set_key(text, table, key, value):
    """The scene text with `key = value` in [table]: the key's line replaced, or inserted after
    the table's header (the table appended when absent)."""
    lines = text.split("\n")
    head = None
    for i, line in enumerate(lines):
        if re.match(r"^\s*\[%s\]" % re.escape(table), line):
            head = i
            break
    new = "%s = %s  # set by verification/reports/readings.py" % (key, value)
    if head is None:
        return text.rstrip("\n") + "\n\n[%s]\n%s\n" % (table, new)
    end = len(lines)
    for j in range(head + 1, len(lines)):
        if re.match(r"^\s*\[", lines[j]):
            end = j
            break
    for j in range(head + 1, end):
        if re.match(r"^\s*%s\s*=" % re.escape(key), lines[j]):
            lines[j] = new
            return "\n".join(lines)
    lines.insert(head + 1, new)
    return "\n".join(lines)


def reading_scenes(outdir, name, overrides, scenes=SCENES):
    d = os.path.join(outdir, name, "scenes")
    os.makedirs(d, exist_ok=True)
    paths = []
    for s in scenes:
        with open(os.path.join(ROOT, "scenes", s + ".toml")) as f:
            text = f.read()
        for (table, key), value in sorted(overrides.items()):
            text = set_key(text, table, key, value)
        p = os.path.join(d, s + ".toml")
        with open(p, "w") as f:
            f.write(text)
        paths.append((s, p))
    return paths


def run_all(outdir, binary, readings, scenes=SCENES, command="run"):
    """Runs every (reading, scene) in parallel with `binary COMMAND` ("run", or "layer" for a layer
    scene); returns {name: {scene: exit status}}, seconds."""
    jobs = []
    for name, _, _, overrides in readings:
        for scene, path in reading_scenes(outdir, name, overrides, scenes):
            jobs.append((name, scene, path))
    status = {name: {} for name, _, _, _ in readings}
    secs = {name: 0.0 for name, _, _, _ in readings}

    def one(job):
        name, scene, path = job
        out = os.path.join(outdir, name, scene)
        t = time.monotonic()
        with open(os.path.join(outdir, name, scene + ".log"), "w") as log:
            rc = subprocess.call([binary, command, path, "--out", out, "--no-plots"], stdout=log, stderr=log)
        return name, scene, rc, time.monotonic() - t

    with concurrent.futures.ThreadPoolExecutor(max_workers=JOBS) as ex:
        for name, scene, rc, dt in ex.map(one, jobs):
            status[name][scene] = rc
            secs[name] += dt
    return status, secs


def verdicts(outdir, name):
    """{claim key: (verdict, title)} of one reading's outputs, by the main report's criteria."""
    claims = evaluate_claims(Ctx(os.path.join(outdir, name), os.path.join(outdir, "READINGS.md")))
    return {c.key: c.verdict for c in claims}


def stops_at_void_limit(outdir, name):
    """Whether a homogeneous path of the reading's runs ended at the void-ratio limit."""
    for s in SCENES:
        sc = Scene(os.path.join(outdir, name), s)
        for r in sc.runs():
            if str(r.get("onset", {}).get("path_end", "")).startswith("void_ratio_limit"):
                return True
    return False


def points(v):
    return sum(POINTS.get(x, 0) for x in v.values())


def combinations(outdir, singles):
    """The rule of the module docstring: (kept singles, combination readings)."""
    lit = verdicts(outdir, "literal")
    best = {}
    for name, family, label, ov in singles:
        if family is None:
            continue
        v = verdicts(outdir, name)
        improves = [k for k in v if POINTS.get(v[k], 0) > POINTS.get(lit.get(k), 0)]
        if not improves:
            continue
        if family not in best or points(v) > best[family][0]:
            best[family] = (points(v), name, label, ov, improves)
    order = [s[1] for s in singles]
    kept = [best[f] for f in sorted(best, key=order.index)]
    combos = []
    ext = next(s for s in singles if s[0] == "void_ratio_extrapolate")
    for name, family, label, ov in singles:
        if family in (None, "void_ratio_limit"):
            continue
        if "not evaluated" in verdicts(outdir, name).values() and stops_at_void_limit(outdir, name):
            o = dict(ov)
            o.update(ext[3])
            combos.append((name + "+" + ext[0], "combination", label + " + " + ext[2], o))
    for i in range(len(kept)):
        for j in range(i + 1, len(kept)):
            a, b = kept[i], kept[j]
            ov = dict(a[3])
            ov.update(b[3])
            combos.append((a[1] + "+" + b[1], "combination", a[2] + " + " + b[2], ov))
    if len(kept) >= 3:
        ov = {}
        for k in kept:
            ov.update(k[3])
        combos.append(("+".join(k[1] for k in kept), "combination", " + ".join(k[2] for k in kept), ov))
    return [(k[1], k[4]) for k in kept], combos


def outdir_and_binary(argv, prog, usage):
    """(OUTDIR, SHEARBAND) of a runner's `OUTDIR [SHEARBAND]`, absolute, OUTDIR created; or the
    exit status after the message: 2 bad usage, 1 the binary is not built."""
    if len(argv) not in (2, 3):
        sys.stderr.write(usage)
        return 2
    outdir = os.path.abspath(argv[1])
    binary = os.path.abspath(argv[2] if len(argv) == 3 else os.path.join(ROOT, "build", "release", "shearband"))
    if not os.access(binary, os.X_OK):
        sys.stderr.write("%s: the binary %s is not built (cmake --build --preset release)\n" % (prog, binary))
        return 1
    os.makedirs(outdir, exist_ok=True)
    return outdir, binary


def main(argv):
    args = outdir_and_binary(argv, "readings", __doc__)
    if isinstance(args, int):
        return args
    outdir, binary = args
    t0 = time.monotonic()
    sys.stderr.write("readings: %d single readings x %d scenes, %d at a time\n" % (len(SINGLE), len(SCENES), JOBS))
    status, secs = run_all(outdir, binary, SINGLE)
    kept, combos = combinations(outdir, SINGLE)
    sys.stderr.write("readings: rule keeps %s; %d combinations\n" % (", ".join(k for k, _ in kept) or "none",
                                                                    len(combos)))
    if combos:
        s2, t2 = run_all(outdir, binary, combos)
        status.update(s2)
        secs.update(t2)
    total = time.monotonic() - t0
    doc = {
        "rule": ("a single reading points to a change when it improves the verdict of at least one claim over the "
                 "literal reading; per option family the pointing reading with the most verdict points is kept "
                 "(agree 2, partly 1); combinations: every pair of kept readings, and all of them when three or "
                 "more are kept; and a single reading with a claim that cannot be evaluated while one of its "
                 "paths ends at the void-ratio limit is also run with void_ratio_limit = \"extrapolate\""),
        "kept": [{"reading": k, "improves": imp} for k, imp in kept],
        "readings": [{"name": n, "kind": "single" if f != "combination" else "combination",
                      "family": f if f != "combination" else None, "label": l,
                      "overrides": {"[%s] %s" % tk: v for tk, v in sorted(ov.items())},
                      "exit_status": status[n], "seconds": round(secs[n], 2)}
                     for n, f, l, ov in SINGLE + combos],
        "total_seconds": round(total, 2),
        "jobs": JOBS,
    }
    with open(os.path.join(outdir, "readings.json"), "w") as f:
        json.dump(doc, f, indent=1, ensure_ascii=False)
        f.write("\n")
    sys.stderr.write("readings: %d readings in %.1f s wall clock (%s)\n" % (len(doc["readings"]), total, outdir))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
