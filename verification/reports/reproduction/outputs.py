"""The outputs of scripts/reproduce.sh: one figure scene's directory (Scene) and all of them (Ctx)."""
import json
import os

from verification.reports.common import fnum, read_csv


SCENES = ["fig%d" % n for n in range(2, 10)]
GAMMA_LIMIT = 0.4  # the paper's limit of the shear strain (Section 3, end)


def col(rows, key):
    return [fnum(r.get(key)) for r in rows]


class Scene:
    """One scene's output directory: summary.json, timing.json and its files."""

    def __init__(self, outdir, name):
        self.name = name
        self.dir = os.path.join(outdir, name)
        self.summary = None
        self.timing = {}  # timing.json: wall-clock times (kept out of summary.json, which is deterministic)
        self.error = None
        path = os.path.join(self.dir, "summary.json")
        try:
            with open(path) as f:
                self.summary = json.load(f)
        except OSError as e:
            self.error = "no summary.json in %s (%s): the scene did not run or failed" % (self.dir, e.strerror)
        except ValueError as e:
            self.error = "unreadable %s: %s" % (path, e)
        try:
            with open(os.path.join(self.dir, "timing.json")) as f:
                self.timing = json.load(f)
        except (OSError, ValueError):
            self.timing = {}

    def run_timing(self, index):
        """Seconds of run `index` from timing.json (None when not recorded)."""
        runs = self.timing.get("runs", [])
        return runs[index].get("timing_s") if index < len(runs) else None

    @property
    def ok(self):
        return self.summary is not None

    def runs(self):
        return self.summary.get("runs", []) if self.ok else []

    def file(self, run, key):
        f = run.get("files", {}).get(key)
        return os.path.join(self.dir, f) if f else None

    def rows(self, run, key):
        p = self.file(run, key)
        if not p or not os.path.exists(p):
            return None
        return read_csv(p)

    def png(self, name):
        p = os.path.join(self.dir, name)
        return p if os.path.exists(p) else None


class Ctx:
    def __init__(self, outdir, report):
        self.outdir = outdir
        self.report = report
        self.scenes = {n: Scene(outdir, n) for n in SCENES}

    def link(self, scene, png):
        """A link to the committed figure that shows this scene's plot `png` (figures.py), relative
        to the report; a note when it is not in verification/reproduction/."""
        from verification.reports.reproduction.figures import DEST, OF_PLOT
        name = OF_PLOT.get((scene, png))
        p = os.path.join(DEST, name) if name else None
        if not p or not os.path.exists(p):
            return "`%s` (no committed figure: run scripts/reproduce.sh)" % (name or png)
        rel = os.path.relpath(p, os.path.dirname(os.path.abspath(self.report))).replace(os.sep, "/")
        return "[`%s`](%s)" % (rel, rel)
