"""What the report generators share: the repository root, CSV reading, numbers, errors and the
plotting style (matplotlib imported only by the reports that draw)."""
import csv
import gzip
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NAN = float("nan")


def fnum(x):
    """float of a CSV/JSON value; NaN for empty, None, 'nan' or garbage."""
    if x is None:
        return NAN
    try:
        return float(x)
    except (TypeError, ValueError):
        return NAN


def finite(x):
    return isinstance(x, (int, float)) and math.isfinite(x)


def _number_or_text(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return v


def read_csv(path, numbers=False):
    """A CSV file (gzip when the name ends in .gz) as a list of rows (dicts): the values as text,
    or with numbers=True as floats where they parse (a column of words stays text)."""
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", newline="") as f:
        rows = list(csv.DictReader(f))
    if numbers:
        return [{k: _number_or_text(v) for k, v in r.items()} for r in rows]
    return rows


def die(prog, msg, status=2):
    """The reports' error: `prog: msg` on stderr and exit status 2 (bad input or a failed run)."""
    sys.stderr.write("%s: %s\n" % (prog, msg))
    sys.exit(status)


def pyplot():
    """matplotlib's pyplot on the file-only backend (no display on the machines that run reports)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save(fig, path, dpi):
    """Write a figure and free it (the reports draw many in one process)."""
    import matplotlib.pyplot as plt
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
