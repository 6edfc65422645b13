"""Numbers and tables in the report's markdown."""
import math

from verification.reports.common import finite


def fmt(x, digits=4):
    if x is None:
        return "—"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return str(x)
    if not math.isfinite(x):
        return "—"
    if x == 0:
        return "0"
    a = abs(x)
    if a >= 1e5 or a < 1e-3:
        return "%.*e" % (max(digits - 1, 1), x)
    return "%.*g" % (digits, x)


def pct(x, digits=3):
    return "—" if not finite(x) else "%s %%" % fmt(100.0 * x, digits)


def deg(x, digits=2):
    return "—" if not finite(x) else "%.*f°" % (digits, x)


def cell(s):
    return str(s).replace("|", "\\|").replace("\n", " ")


def table(header, rows):
    out = ["| " + " | ".join(cell(h) for h in header) + " |",
           "|" + "|".join("---" for _ in header) + "|"]
    for r in rows:
        out.append("| " + " | ".join(cell(c) for c in r) + " |")
    return "\n".join(out)


def yesno(b):
    return "yes" if b else "**no**"
