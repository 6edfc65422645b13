"""Compare the outputs of scripts/reproduce.sh with what the paper reports (MODEL.md section 8).

Usage: /usr/bin/python3 -m verification.reports.reproduction OUTDIR [REPORT] [--readings RDIR] [--laws LDIR]
       /usr/bin/python3 -m verification.reports.reproduction --laws-only LDIR [REPORT]
(from the repository root)

OUTDIR holds one `shearband run` output directory per figure scene (OUTDIR/fig2 ... OUTDIR/fig9,
each with summary.json and its CSV files). REPORT (default verification/REPRODUCTION.md) is written
to a temporary file next to it and renamed. The figures it links are drawn into
verification/reproduction/ (figures.py: matplotlib, the one dependency beyond the standard library).

For every claim of MODEL.md section 8 the report gives the paper's statement, the project's numbers
computed here from the CSV/JSON files, a link to the plot, an explicit criterion and the verdict
("agree", "partly", "disagree") that this script derives from that criterion. Nothing in the
verdicts is typed by hand: change the outputs and the verdicts follow.

With --readings RDIR (the output of verification/reports/readings.py) the report ends with "## Readings": the same
claims judged under every reading, one row per reading, and a paragraph computed from that table.
With --laws LDIR (the output of verification/reports/laws.py) the report ends with "## Other contact
laws" (laws_section.py), between its markers; without it, that section is kept as REPORT has it.
--laws-only LDIR rewrites that section alone in an existing REPORT (the rest byte for byte).

Exit status: 0 report written; 2 bad usage or the report cannot be written.
"""
import os
import sys
import tempfile

from verification.reports.common import ROOT
from verification.reports.reproduction.claims import evaluate_claims
from verification.reports.reproduction.header import header
from verification.reports.reproduction.markdown import fmt, table
from verification.reports.reproduction.observations import observations
from verification.reports.reproduction.outputs import Ctx
from verification.reports.reproduction.figures import DEST, draw, figure_files
from verification.reports.reproduction.readings_section import best_reading, judged_readings, readings_section
from verification.reports.reproduction.laws_section import committed_section, laws_section, not_run, replace_section


def overlap_line(scene):
    """The largest contact overlap of a scene's runs (summary.json validity), per run."""
    parts = []
    for r in scene.runs():
        v = r.get("validity") or {}
        m, g = v.get("max_overlap_over_R"), v.get("gamma_at_max_overlap")
        o = (r.get("onset") or {}).get("overlap_over_R")
        if m is None:
            parts.append("%s: not recorded" % (r.get("label") or "run"))
            continue
        parts.append("%s%s R at γ = %s%s" % (r.get("label") + ": " if r.get("label") else "", fmt(m, 3), fmt(g, 4),
                                           " (onset %s R)" % fmt(o, 3) if o is not None else ""))
    return ("Largest contact overlap −f_n/(k_n R) (summary.json `validity`; the linear contact law and the affine "
            "kinematics assume it small): " + ("; ".join(parts) if parts else "no run") + ".")


def option(argv, name):
    """(value of `name VALUE` or None, argv without them); value False when VALUE is missing."""
    if name not in argv:
        return None, argv
    i = argv.index(name)
    if i + 1 >= len(argv):
        return False, argv
    return argv[i + 1], argv[:i] + argv[i + 2:]


def main(argv):
    only, argv = option(argv, "--laws-only")  # LDIR: only the laws section of REPORT rewritten
    if only is not None:
        if only is False or len(argv) > 2:
            sys.stderr.write(__doc__)
            return 2
        return laws_only(only, argv[1] if len(argv) == 2 else os.path.join(ROOT, "verification", "REPRODUCTION.md"))
    rdir, argv = option(argv, "--readings")  # the matrix of verification/reports/readings.py
    ldir, argv = option(argv, "--laws")      # the runs of verification/reports/laws.py
    if rdir is False or ldir is False or len(argv) not in (2, 3):
        sys.stderr.write(__doc__)
        return 2
    outdir = argv[1]
    report = argv[2] if len(argv) == 3 else os.path.join(ROOT, "verification", "REPRODUCTION.md")
    if not os.path.isdir(outdir):
        sys.stderr.write("reproduction_report: %s is not a directory (run scripts/reproduce.sh first)\n" % outdir)
        return 2
    ctx = Ctx(outdir, report)
    # The committed figures first (the claims link them): the literal reading beside the reading
    # that agrees with the most claims, when the readings were run.
    judged = None
    best, best_name = None, None
    if rdir is not None:
        try:
            judged = judged_readings(rdir, report)
            b = best_reading(judged[1])[0]["name"]
            best, best_name = Ctx(os.path.join(rdir, b), report), b
        except (OSError, ValueError):
            judged = None
    draw(ctx, best, best_name)
    claims = evaluate_claims(ctx)
    lines = header(ctx)
    lines.append("## Summary of the verdicts")
    lines.append("")
    lines.append(table(["claim (MODEL.md §8)", "verdict", "key numbers (project)"],
                       [(c.title, "**%s**" % c.verdict, c.key_numbers) for c in claims]))
    lines.append("")
    counts = {}
    for c in claims:
        counts[c.verdict] = counts.get(c.verdict, 0) + 1
    lines.append("Totals: " + ", ".join("%s %d" % (k, v) for k, v in sorted(counts.items())) + ".")
    lines.append("")
    figures_dir = os.path.relpath(DEST, os.path.dirname(os.path.abspath(report))).replace(os.sep, "/")
    for c in claims:
        lines.append(c.markdown())
        for f in figure_files(c.key):
            lines.append("![%s: the literal reading (left) and `%s` (right)](%s/%s)" % (
                f, best_name or "no readings run", figures_dir, f))
            lines.append("")
        if c.key in ctx.scenes:
            lines.append(overlap_line(ctx.scenes[c.key]))
            lines.append("")
    try:
        lines += observations(ctx)
    except Exception as e:  # noqa: BLE001
        lines += ["## Observations", "", "(could not be computed: %s: %s)" % (type(e).__name__, e), ""]
    if rdir is not None:
        lines += readings_section(rdir, report, judged[1] if judged else None, judged[0] if judged else None)
    else:
        lines += ["## Readings", "", "Not run: `scripts/reproduce.sh --readings` runs the matrix of readings "
                  "(verification/reports/readings.py) and adds it here.", ""]
    if ldir is not None:
        lines += laws_section(ldir, report)
    else:  # the section as the report has it (it is made only by --laws)
        lines += committed_section(report) or not_run()
    text = "\n".join(lines).rstrip() + "\n"
    if not write_report(report, text):
        return 2
    print("reproduction_report: wrote %s (%s)" % (report, ", ".join("%s %d" % kv for kv in sorted(counts.items()))))
    return 0


def write_report(report, text):
    """Write text to report through a temporary file renamed over it; False (and a message) on error."""
    d = os.path.dirname(os.path.abspath(report))
    try:
        os.makedirs(d, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".REPRODUCTION.", suffix=".tmp", dir=d)
        try:
            with os.fdopen(fd, "w") as f:
                f.write(text)
            os.chmod(tmp, 0o644)
            os.replace(tmp, report)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
    except OSError as e:
        sys.stderr.write("reproduction_report: cannot write %s: %s\n" % (report, e))
        return False
    return True


def laws_only(ldir, report):
    """--laws-only: only the laws section of an existing report rewritten, the rest left byte for byte."""
    if not os.path.isfile(report):
        sys.stderr.write("reproduction_report: --laws-only needs an existing report, %s is not one\n" % report)
        return 2
    if not write_report(report, replace_section(report, laws_section(ldir, report))):
        return 2
    print("reproduction_report: wrote the section 'Other contact laws' of %s" % report)
    return 0
