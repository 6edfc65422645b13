"""Compare the outputs of scripts/reproduce.sh with what the paper reports (MODEL.md section 8).

Usage: /usr/bin/python3 -m verification.reports.reproduction OUTDIR [REPORT] [--readings RDIR]
(from the repository root)

OUTDIR holds one `shearband run` output directory per figure scene (OUTDIR/fig2 ... OUTDIR/fig9,
each with summary.json and its CSV files). REPORT (default verification/REPRODUCTION.md) is written
to a temporary file next to it and renamed. Standard library only, so it runs with any Python 3.

For every claim of MODEL.md section 8 the report gives the paper's statement, the project's numbers
computed here from the CSV/JSON files, a link to the plot, an explicit criterion and the verdict
("agree", "partly", "disagree") that this script derives from that criterion. Nothing in the
verdicts is typed by hand: change the outputs and the verdicts follow.

With --readings RDIR (the output of verification/reports/readings.py) the report ends with "## Readings": the same
claims judged under every reading, one row per reading, and a paragraph computed from that table.

Exit status: 0 report written; 2 bad usage or the report cannot be written.
"""
import os
import sys
import tempfile

from verification.reports.common import ROOT
from verification.reports.reproduction.claims import evaluate_claims
from verification.reports.reproduction.header import header
from verification.reports.reproduction.markdown import table
from verification.reports.reproduction.observations import observations
from verification.reports.reproduction.outputs import Ctx
from verification.reports.reproduction.readings_section import readings_section


def main(argv):
    rdir = None
    if "--readings" in argv:  # --readings RDIR: the matrix of verification/reports/readings.py
        i = argv.index("--readings")
        if i + 1 >= len(argv):
            sys.stderr.write(__doc__)
            return 2
        rdir = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
    if len(argv) not in (2, 3):
        sys.stderr.write(__doc__)
        return 2
    outdir = argv[1]
    report = argv[2] if len(argv) == 3 else os.path.join(ROOT, "verification", "REPRODUCTION.md")
    if not os.path.isdir(outdir):
        sys.stderr.write("reproduction_report: %s is not a directory (run scripts/reproduce.sh first)\n" % outdir)
        return 2
    ctx = Ctx(outdir, report)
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
    for c in claims:
        lines.append(c.markdown())
    try:
        lines += observations(ctx)
    except Exception as e:  # noqa: BLE001
        lines += ["## Observations", "", "(could not be computed: %s: %s)" % (type(e).__name__, e), ""]
    if rdir is not None:
        lines += readings_section(rdir, report)
    else:
        lines += ["## Readings", "", "Not run: `scripts/reproduce.sh --readings` runs the matrix of readings "
                  "(verification/reports/readings.py) and adds it here.", ""]
    text = "\n".join(lines).rstrip() + "\n"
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
        return 2
    print("reproduction_report: wrote %s (%s)" % (report, ", ".join("%s %d" % kv for kv in sorted(counts.items()))))
    return 0
