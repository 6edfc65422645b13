"""The "## Readings" section: the claims judged under every reading (verification.reports.readings)."""
import json
import os

from verification.reports.common import ROOT, fnum
from verification.reports.reproduction.claims import CLAIMS, evaluate_claims
from verification.reports.reproduction.figures import draw_verdicts
from verification.reports.reproduction.markdown import fmt, table
from verification.reports.reproduction.outputs import Ctx


CLAIM_SHORT = {"fig2": "Fig. 2", "fig3": "Fig. 3", "fig4": "Fig. 4", "fig5": "Fig. 5", "fig6": "Fig. 6",
               "fig7": "Fig. 7", "fig8": "Fig. 8", "fig9": "Fig. 9", "limit": "γ < 0.4"}
VERDICT_POINTS = {"agree": 2, "partly": 1}


KEYS = [fn.__name__.replace("claim_", "") for fn in CLAIMS]


def score(cl):
    """(claims that agree, verdict points) of one reading's claims {key: Claim}."""
    return (sum(1 for k in KEYS if k in cl and cl[k].verdict == "agree"),
            sum(VERDICT_POINTS.get(cl[k].verdict, 0) for k in KEYS if k in cl))


def judged_readings(rdir, report):
    """(readings.json, [(reading, {key: Claim})]) of a readings directory; raises OSError or
    ValueError when readings.json cannot be read."""
    with open(os.path.join(rdir, "readings.json")) as f:
        doc = json.load(f)
    results = []
    for r in doc.get("readings", []):
        claims = evaluate_claims(Ctx(os.path.join(rdir, r["name"]), report))
        results.append((r, {c.key: c for c in claims}))
    return doc, results


def best_reading(results):
    """The reading that agrees with the most claims (then the most points; ties: the first listed)."""
    return max(results, key=lambda rc: score(rc[1]))  # max keeps the first of equals: the listed order


def onset_cell(ctx, scene):
    """The onset shear strain of every run of a scene: 'label γ' joined (— for none)."""
    s = ctx.scenes[scene]
    if not s.ok:
        return "—"
    parts = []
    for r in s.runs():
        g = fnum((r.get("onset") or {}).get("shear_strain"))
        parts.append("%s%s" % (r.get("label") + ": " if r.get("label") else "", fmt(g, 4) if g == g else "none"))
    return "; ".join(parts) or "—"


def claim_cell(c):
    """A verdict-matrix cell: the claim's verdict and its key number (or the sub-criteria that hold)."""
    if c is None:
        return "—"
    held = sum(1 for _, v in c.checks if v is True)
    num = c.short or ("%d/%d sub-criteria" % (held, len(c.checks)) if c.checks else "")
    return "**%s** %s" % (c.verdict, num) if num else "**%s**" % c.verdict


def verdict_counts(cl):
    """'agree / partly / disagree' counts of one set of claims {key: Claim}."""
    counts = {}
    for k in KEYS:
        v = cl[k].verdict if k in cl else "not evaluated"
        counts[v] = counts.get(v, 0) + 1
    return "%d / %d / %d" % (counts.get("agree", 0), counts.get("partly", 0), counts.get("disagree", 0))


def readings_section(rdir, report, results=None, doc=None):
    """'## Readings': every reading of readings.json judged by evaluate_claims, the same criteria
    as the sections above, and a paragraph computed from that table."""
    out = ["## Readings", ""]
    if results is None:
        try:
            doc, results = judged_readings(rdir, report)
        except (OSError, ValueError) as e:
            out += ["Not run (%s): `scripts/reproduce.sh --readings` runs the matrix." % e, ""]
            return out
    keys = KEYS
    out.append("**A listed search, not a fit.** The readings below are a list fixed before the runs (the "
               "single readings of SHEARBAND.md §6 and MODEL.md §7, and the combinations one stated rule takes "
               "from their verdicts); %d were run, and the best row is the best of that list, judged post hoc "
               "by the same criteria as above. No parameter is adjusted to the paper's curves, so the best row "
               "is not a fitted model: the reading that agrees most is named as a finding about the list, "
               "not as the paper's intended model." % len(results))
    out.append("")
    picture = os.path.join(ROOT, "verification", "reproduction", "readings_verdicts.png")
    draw_verdicts([(r["name"], [cl[k].verdict if k in cl else "not evaluated" for k in keys]) for r, cl in results],
                  [CLAIM_SHORT[k] for k in keys], picture)
    rel = os.path.relpath(picture, os.path.dirname(os.path.abspath(report))).replace(os.sep, "/")
    out.append("![the verdict matrix: readings × claims, green agree, yellow partly, red disagree](%s)" % rel)
    out.append("")
    out.append("Generated from `scripts/reproduce.sh --readings` (it runs `python3 -m verification.reports.readings %s`): every figure "
               "scene under each reading, its keys set in a copy of the scene (the shipped scenes stay the literal "
               "reading), %d runs at a time, without plots, in %s s wall clock in all. Each cell is the verdict of "
               "the claim by the criteria of the sections above (the same code) and a key number, or the count of "
               "sub-criteria that hold. The single readings are those of SHEARBAND.md §6 and MODEL.md §7; the "
               "combinations follow one rule, applied to the single readings' verdicts: %s."
               % (os.path.relpath(os.path.abspath(rdir), ROOT), doc.get("jobs", 2),
                  fmt(fnum(doc.get("total_seconds")), 3), doc.get("rule", "")))
    out.append("")
    if doc.get("kept"):
        out.append("Kept by the rule: " + "; ".join(
            "`%s` (improves %s)" % (k["reading"], ", ".join(CLAIM_SHORT.get(x, x) for x in k["improves"]))
            for k in doc["kept"]) + ".")
    else:
        out.append("Kept by the rule: none (no single reading improves a verdict), so no combination is run.")
    out.append("")

    rows = []
    for r, cl in results:
        failed = [sc for sc, rc in sorted(r.get("exit_status", {}).items()) if rc != 0]
        label = "`%s`" % r["name"] + (" (exit ≠ 0: %s)" % ", ".join(failed) if failed else "")
        rows.append([label, ", ".join("%s = %s" % kv for kv in r.get("overrides", {}).items()) or "(none)",
                     verdict_counts(cl)]
                    + [claim_cell(cl.get(k)) for k in keys])
    out.append(table(["reading", "keys set", "agree / partly / disagree"] + [CLAIM_SHORT[k] for k in keys], rows))
    out.append("")

    # the onset strain of every run, per scene (the table above shows one number per claim)
    out.append("The onset shear strain per scene and run (the bifurcation-curve minimum; none: no band up to "
               "path_gamma_max or the void-ratio limit):")
    out.append("")
    scenes = ["fig%d" % n for n in range(2, 10)]
    out.append(table(["reading"] + [CLAIM_SHORT[sc] for sc in scenes],
                     [["`%s`" % r["name"]] + [onset_cell(Ctx(os.path.join(rdir, r["name"]), report), sc) for sc in scenes]
                      for r, _ in results]))
    out.append("")

    # the paragraph, from the table
    lit = next((cl for r, cl in results if r["name"] == "literal"), None)
    best = best_reading(results)
    top = [r["name"] for r, cl in results if score(cl) == score(best[1])]
    a, pts = score(best[1])
    text = ["**Which reading agrees with the most claims.** `%s`: %d of %d claims agree (%d verdict points, agree 2, "
            "partly 1)" % (best[0]["name"], a, len(keys), pts)]
    if len(top) > 1:
        text.append(", tied with %s" % ", ".join("`%s`" % n for n in top[1:]))
    if lit is not None:
        la, lp = score(lit)
        text.append("; the literal reading: %d agree (%d points)" % (la, lp))
    text.append(". Claims that no reading reproduces: %s." % (", ".join(
        CLAIM_SHORT[k] for k in keys if not any(k in cl and cl[k].verdict == "agree" for _, cl in results)) or "none"))
    out.append("".join(text))
    out.append("")
    if lit is not None:
        out.append("**What each reading changes against the literal one** (a claim it breaks: a worse verdict; "
                   "fixes: a better one):")
        out.append("")
        for r, cl in results:
            if r["name"] == "literal":
                bad = [CLAIM_SHORT[k] for k in keys if k in cl and cl[k].verdict != "agree"]
                out.append("- `literal`: does not agree on %s." % (", ".join(bad) or "nothing"))
                continue
            rank = lambda c: VERDICT_POINTS.get(c.verdict, 0) if c is not None else 0  # noqa: E731
            worse = ["%s (%s → %s)" % (CLAIM_SHORT[k], lit[k].verdict, cl[k].verdict) for k in keys
                     if k in cl and k in lit and rank(cl[k]) < rank(lit[k])]
            better = ["%s (%s → %s)" % (CLAIM_SHORT[k], lit[k].verdict, cl[k].verdict) for k in keys
                      if k in cl and k in lit and rank(cl[k]) > rank(lit[k])]
            out.append("- `%s`: breaks %s; fixes %s." % (r["name"], ", ".join(worse) or "nothing",
                                                       ", ".join(better) or "nothing"))
        out.append("")
    return out
