"""The two FE hosts on the same specimen: the default FE scene (scenes/fe_default.toml, h = 1,
200 cells, Q2/Q2) by shearband-fe (deal.II) and by examples/fenicsx/biaxial.py (DOLFINx + the
Python module), both on 2 ranks. The platen force of the FEniCSx run, interpolated linearly in
Delta/H, must be within 0.5 % of shearband-fe's at every step of shearband-fe up to its force
peak (issue 24's tolerance; the two discretisations are the same, so agreement is expected to be
at Newton's tolerance, and the test prints the number), and both must see the band form.

    python3 tests/fenicsx/test_fe_curve.py MPIEXEC SHEARBAND_FE_EXE
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
SCENE = os.path.join(ROOT, "scenes", "fe_default.toml")
TOLERANCE = 0.005  # issue 24: "within 0.5 %"
# The validity diagnostic (the largest overlap over the cells' mean states, issue 21) of both hosts
# at the same steps: the hosts solve the same discrete equations to newton_rtol = 1e-10, and their
# cell fields agree to 1.7e-12 (FE.md, "An independent FE host"); 1e-6 sits far above that and far
# below what another definition would give (a Gauss-point maximum instead of cell means: percents).
OVERLAP_TOLERANCE = 1e-6


def curve(out):
    rows = list(csv.DictReader(open(os.path.join(out, "load_displacement.csv"))))
    return (np.array([float(r["strain"]) for r in rows]), np.array([float(r["force_N"]) for r in rows]),
            np.array([float(r["overlap_over_R"]) for r in rows]))


def main():
    mpiexec, fe_exe = sys.argv[1], sys.argv[2]
    work = tempfile.mkdtemp(prefix="fenicsx_curve_")
    try:
        a, b = os.path.join(work, "dealii"), os.path.join(work, "fenicsx")
        subprocess.run([mpiexec, "-np", "2", fe_exe, SCENE, "--out", a, "--no-plots", "-q"], check=True)
        subprocess.run([mpiexec, "-np", "2", sys.executable, os.path.join(ROOT, "examples", "fenicsx", "biaxial.py"), SCENE,
                        "--out", b, "--no-plots", "-q"], check=True)
        ea, fa, oa = curve(a)
        eb, fb, ob = curve(b)
        k = int(np.argmax(fa))  # up to the force peak of shearband-fe
        if eb[-1] < ea[k]:
            print(f"FAILED: the FEniCSx run stops at Delta/H {eb[-1]} before the peak at {ea[k]}", file=sys.stderr)
            return 1
        dev = np.abs(np.interp(ea[: k + 1], eb, fb) - fa[: k + 1]) / np.abs(fa[: k + 1])
        same = min(k + 1, len(eb))
        same_steps = np.array_equal(ea[:same], eb[:same])
        dov = float(np.max(np.abs(oa[:same] - ob[:same]) / np.abs(oa[:same]))) if same_steps else float("inf")
        sa, sb = (json.load(open(os.path.join(d, "summary.json"))) for d in (a, b))
        print(f"default FE scene, 2 ranks: shearband-fe {len(ea)} steps, peak {fa[k]:.6g} N at Delta/H {ea[k]:.6g} "
              f"(step {k + 1}); FEniCSx {len(eb)} steps, peak {fb.max():.6g} N at {eb[np.argmax(fb)]:.6g}; "
              f"largest relative force difference up to the peak {dev.max():.2e} (tolerance {TOLERANCE}); "
              f"largest overlap per step {oa[k]:.4g} R at the peak, the hosts' difference {dov:.2e} relative "
              f"(tolerance {OVERLAP_TOLERANCE}; the same steps: {same_steps}); "
              f"band step {sa['band']['step']} / {sb['band']['step']}; wall {sa['time_s']['total']:.1f} s / "
              f"{sb['time_s']['total']:.1f} s")
        ok = dev.max() <= TOLERANCE and dov <= OVERLAP_TOLERANCE and sa["band"]["formed"] and sb["band"]["formed"]
        if not ok:
            print("FAILED", file=sys.stderr)
        return 0 if ok else 1
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
