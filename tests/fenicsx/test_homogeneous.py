"""FE.md §4 gate 2 in the FEniCSx host: without an imperfection the specimen of
examples/fenicsx/biaxial.py stays homogeneous and equals the homogeneous biaxial path
(SHEARBAND.md §1: sigma11 held at sigma0, eps22 stepped, eps12 = eps21 = kappa = 0) at every step, to
1e-8 of the strain and stress scales (the test of tests/fe/test_fe_homogeneous.cpp: W 2, H 4,
h 1, 5 steps to Delta/H = 0.03, Newton to 1e-13; Q2 represents the linear field exactly, so the
only error is Newton's). The path: eps11 from sigma11(eps11, eps22) = sigma0 by Newton on the same
gtshearband.Model, and that path against `shearband path` (the analysis' runtime/analysis/biaxial)
at its printed digits.

    mpirun -np 2 python3 tests/fenicsx/test_homogeneous.py SHEARBAND_EXE
"""
import csv
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples", "fenicsx"))
import biaxial  # noqa: E402  (sets one BLAS thread before NumPy loads)

import numpy as np  # noqa: E402
from mpi4py import MPI  # noqa: E402

import gtshearband  # noqa: E402

SCENE = """[model]
nu0 = 0.4
[specimen]
W = 2.0
H = 4.0
h = 1.0
imperfection = "none"
weak_y = 2.0
[loading]
strain_max = 0.03
strain_step = 0.006
newton_rtol = 1e-13
[output]
plots = false
vtu_every = 1
"""


def path_at(model, sigma0, e22, e11):
    """The homogeneous biaxial path at eps22: eps11 with sigma11 = sigma0 (Newton on J[0, 0])."""
    for _ in range(50):
        s, J = model.evaluate(np.array([e11, 0, 0, e22, 0, 0]))
        if abs(s[0] - sigma0) <= 1e-14 * abs(sigma0):
            return e11, s
        e11 -= (s[0] - sigma0) / J[0, 0]
    raise RuntimeError(f"the path did not converge at eps22 = {e22}")


def main():
    comm = MPI.COMM_WORLD
    shearband = sys.argv[1]
    work = tempfile.mkdtemp(prefix="fenicsx_homogeneous_") if comm.rank == 0 else None
    work = comm.bcast(work)
    scene = os.path.join(work, "scene.toml")
    if comm.rank == 0:
        with open(scene, "w") as f:
            f.write(SCENE)
    comm.barrier()
    rc = biaxial.main([scene, "--out", os.path.join(work, "out"), "-q"])
    ok = rc == 0
    if comm.rank == 0 and ok:
        out = os.path.join(work, "out")
        model = gtshearband.Model(nu0=0.4)
        sigma0 = model.evaluate(np.zeros(6), tangent=False)[0]
        curve = list(csv.DictReader(open(os.path.join(out, "load_displacement.csv"))))
        worst_e = worst_w = worst_s = 0.0
        e11 = 0.0
        for r in curve:
            e22 = -float(r["strain"])
            e11, s = path_at(model, sigma0, e22, e11)
            es, ss = max(abs(e11), abs(e22)), max(abs(s[0]), abs(s[3]))
            cells = list(csv.DictReader(open(os.path.join(out, "fields_%04d.csv" % int(r["step"])))))
            for c in cells:
                worst_e = max(worst_e, abs(float(c["eps11"]) - e11) / es, abs(float(c["eps22"]) - e22) / es,
                              abs(float(c["eps12"])) / es, abs(float(c["eps21"])) / es)
                worst_w = max(worst_w, abs(float(c["omega"])) / es)
            worst_s = max(worst_s, abs(float(r["mean_sigma22_N_per_m"]) - s[3]) / ss)
        # The same path from the analysis' program, printed to 8 significant digits: at the last
        # step's gamma, e11, e22 and sigma22 agree to 5e-8 relative (half a unit of the 8th digit).
        gamma = e11 - e22
        table = subprocess.run([shearband, "path", "--set", "nu0=0.4", "--gamma-max", repr(gamma), "--steps", "1"],
                               capture_output=True, text=True, check=True).stdout.splitlines()
        last = [float(v) for v in table[-1].split()[:6]]
        cli = max(abs(last[1] - e11) / abs(e11), abs(last[2] - e22) / abs(e22), abs(last[5] - s[3]) / abs(s[3]))
        print(f"homogeneous (FEniCSx, {comm.size} ranks): {len(curve)} steps, max relative error: strain {worst_e:.2e}, "
              f"omega {worst_w:.2e}, sigma22 {worst_s:.2e} (gate 1e-8); the path against `shearband path` "
              f"at gamma {gamma:.6f}: {cli:.1e} (its 8 digits: 5e-8)")
        ok = len(curve) == 5 and max(worst_e, worst_w, worst_s) <= 1e-8 and cli <= 5e-8
        if not ok:
            print("FAILED", file=sys.stderr)
    ok = comm.bcast(ok)
    if comm.rank == 0:
        shutil.rmtree(work, ignore_errors=True)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
