"""FE.md §4 gate 1 in the FEniCSx host: the glide layer of LAYER.md §5 (a linear isotropic
Cosserat solid) by examples/fenicsx/cosserat.py, the exact (u_x(y), 0, omega(y)) imposed on the
whole boundary of x in [0, 1], y in [-H/2, H/2]. The L2 errors of u and omega must fall at the
element's rate h^(p+1) = h^3 for Q2 between n = 8 and n = 16 cells a side. Run under mpirun -np 2.

    mpirun -np 2 python3 tests/fenicsx/test_glide.py
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples", "fenicsx"))
import cosserat as cs  # noqa: E402  (sets one BLAS thread before NumPy loads)

import numpy as np  # noqa: E402
import ufl  # noqa: E402
from dolfinx import fem, mesh as dmesh  # noqa: E402
from mpi4py import MPI  # noqa: E402

# λ, μ, μ_c, B as tests/fe/test_fe_glide.cpp: k H ≈ 5.2, a boundary layer in omega at both ends.
LAM, MU, MU_C, B, H, U = 1.0, 1.0, 0.5, 0.05, 1.0, 0.01
K = np.sqrt(4 * MU * MU_C / (B * (MU + MU_C)))
TAU = MU * (U / H) / (1 - 2 * MU_C * np.tanh(0.5 * K * H) / ((MU + MU_C) * K * H))  # τ / (U/H), LAYER.md §5


def exact(y, lib=np):
    """LAYER.md §5: omega(y) = -(τ/2μ)[1 - cosh(ky)/cosh(kH/2)], u_x' = (τ - 2 μ_c omega)/(μ + μ_c),
    u_x(-H/2) = 0 (u_x integrated in closed form)."""
    c = TAU / (2 * MU)
    omega = -c * (1 - lib.cosh(K * y) / np.cosh(0.5 * K * H))

    def F(z):
        return (TAU * z + 2 * MU_C * c * (z - lib.sinh(K * z) / (K * np.cosh(0.5 * K * H)))) / (MU + MU_C)
    return F(y) - F(-0.5 * H), omega


def linear_cosserat():
    """sigma = λ eps_cc δ + (μ + μ_c) eps + (μ - μ_c) eps^T, mu_a = B kappa_a, as a batch material."""
    D = np.zeros((6, 6))
    D[0, 0] = D[3, 3] = LAM + 2 * MU
    D[0, 3] = D[3, 0] = LAM
    D[1, 1] = D[2, 2] = MU + MU_C
    D[1, 2] = D[2, 1] = MU - MU_C
    D[4, 4] = D[5, 5] = B

    def material(q):
        return q @ D.T, np.broadcast_to(D, (q.shape[0], 6, 6)), np.zeros(q.shape[0], dtype=np.int32)
    return material


def errors(n):
    msh = cs.rectangle(MPI.COMM_WORLD, 0.0, -0.5 * H, 1.0, H, n, n)
    cells = msh.topology.index_map(2).size_local + msh.topology.index_map(2).num_ghosts
    fe = cs.Cosserat(msh, [linear_cosserat()], np.zeros(cells, dtype=np.int32), newton_rtol=1e-13)
    msh.topology.create_connectivity(1, 2)
    boundary = dmesh.exterior_facet_indices(msh.topology)
    fe.dirichlet(cs.U1, lambda x, lam: lam * exact(x[1])[0], facets=boundary)
    fe.dirichlet(cs.U2, lambda x, lam: np.zeros(x.shape[1]), facets=boundary)
    fe.dirichlet(cs.OMEGA, lambda x, lam: lam * exact(x[1])[1], facets=boundary)
    rep = fe.solve(1.0)
    assert rep["status"] == "converged", rep
    assert rep["iterations"] <= 1, rep  # linear: the predictor solves it, one iteration at most checks
    u, omega = ufl.split(fe.w)
    ux, om = exact(ufl.SpatialCoordinate(msh)[1], lib=ufl)
    dx = ufl.Measure("dx", domain=msh, metadata={"quadrature_degree": 8})
    e = [fem.assemble_scalar(fem.form(f * dx)) for f in ((u[0] - ux) ** 2 + u[1] ** 2, (omega - om) ** 2)]
    return [np.sqrt(msh.comm.allreduce(v, op=MPI.SUM)) for v in e]


def main():
    e8, e16 = errors(8), errors(16)
    rate = [np.log2(a / b) for a, b in zip(e8, e16)]
    if MPI.COMM_WORLD.rank == 0:
        print(f"glide layer (FEniCSx, Q2/Q2, {MPI.COMM_WORLD.size} ranks): n 8 -> 16: L2(u) {e8[0]:.3e} -> {e16[0]:.3e} "
              f"rate {rate[0]:.3f}; L2(omega) {e8[1]:.3e} -> {e16[1]:.3e} rate {rate[1]:.3f} (theory 3)")
    # The theoretical rate is 3 (Q2, smooth solution); within 0.15 of it on this pair, the margin of
    # tests/fe/test_fe_glide.cpp (pre-asymptotic deviation of the cosh profile on these meshes).
    ok = all(abs(r - 3.0) <= 0.15 for r in rate)
    if not ok and MPI.COMM_WORLD.rank == 0:
        print("FAILED: a rate is more than 0.15 from 3", file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
