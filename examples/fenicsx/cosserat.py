"""A 2D Cosserat continuum in DOLFINx 0.5 with the material evaluated outside UFL (FE.md §1).

Unknowns u (vector, Q_p) and omega (Q_p'), the generalised strain q = (eps11, eps12, eps21, eps22,
kappa1, kappa2) at the quadrature points, the stress s = (sigma11, sigma12, sigma21, sigma22, mu1, mu2)
and the tangent J = ds/dq held in quadrature functions, filled by a material callable
    material(q (n, 6)) -> s (n, 6), J (n, 6, 6), status (n,) [0 = ok]
for all points of a rank at once. The residual and the tangent are UFL forms over those
functions, Newton uses a PETSc direct solver (MUMPS). The same code for the project's model
(biaxial.py) and a linear Cosserat solid (the analytic checks).
"""
import os
# One BLAS thread per rank (before NumPy and PETSc load it): the ranks are the parallelism, and
# OpenBLAS's spinning threads made each MUMPS solve ~7x slower on 2 busy cores.
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import time

import basix
import numpy as np
import ufl
from dolfinx import fem, mesh as dmesh
from dolfinx.fem import petsc as fpetsc
from mpi4py import MPI
from petsc4py import PETSc

U1, U2, OMEGA = 0, 1, 2  # components of (u1, u2, omega)


def generalised_strain(u, omega):
    """FE.md §1: eps_ab = u_a,b + e_ab3 omega (eps12 = u1,2 + omega, eps21 = u2,1 - omega), kappa_a = omega,a."""
    return ufl.as_vector([u[0].dx(0), u[0].dx(1) + omega, u[1].dx(0) - omega, u[1].dx(1),
                          omega.dx(0), omega.dx(1)])


class Cosserat:
    """The discrete problem on `msh` (quadrilaterals): spaces, quadrature functions, forms, Newton.

    materials: list of callables (above); cell_material: for each local cell (owned and ghost)
    the index of its material. Dirichlet data by dirichlet(); dead loads by traction().
    """

    def __init__(self, msh, materials, cell_material, u_degree=2, omega_degree=2, newton_rtol=1e-10,
                 newton_atol=0.0, newton_max=25):
        self.mesh, self.comm = msh, msh.comm
        self.materials = materials
        self.newton_rtol, self.newton_atol, self.newton_max = newton_rtol, newton_atol, newton_max
        cell = msh.ufl_cell()
        self.W = fem.FunctionSpace(msh, ufl.MixedElement([ufl.VectorElement("Lagrange", cell, u_degree),
                                                           ufl.FiniteElement("Lagrange", cell, omega_degree)]))
        # Gauss (p+1) x (p+1), as shearband-fe (deal.II QGauss(p+1)): basix's default rule of degree 2p.
        self.qdeg = 2 * u_degree
        self.qpoints, self.qweights = basix.make_quadrature(basix.CellType.quadrilateral, self.qdeg)
        self.nq = len(self.qweights)
        qe = dict(quad_scheme="default")
        self.S = fem.FunctionSpace(msh, ufl.VectorElement("Quadrature", cell, self.qdeg, dim=6, **qe))
        self.T = fem.FunctionSpace(msh, ufl.TensorElement("Quadrature", cell, self.qdeg, shape=(6, 6), **qe))
        self.s, self.J = fem.Function(self.S), fem.Function(self.T)
        self.w = fem.Function(self.W)   # (u, omega), the current state
        self.w_prev = None              # the previous converged state (the predictor's secant)
        self.lam = self.lam_prev = 0.0

        tdim = msh.topology.dim
        self.n_cells = msh.topology.index_map(tdim).size_local
        self.cells = np.arange(self.n_cells, dtype=np.int32)
        cm = np.asarray(cell_material)[: self.n_cells]
        self.points_of = [np.flatnonzero(np.repeat(cm == k, self.nq)) for k in range(len(materials))]
        # Where a cell's point values live in the quadrature functions' arrays (the dofmaps may
        # be reordered, so never assume cell-major order).
        self.s_dofs = self.S.dofmap.list.array.reshape(-1, self.nq)[: self.n_cells].ravel()
        self.J_dofs = self.T.dofmap.list.array.reshape(-1, self.nq)[: self.n_cells].ravel()

        u, omega = ufl.split(self.w)
        self.q_at_points = fem.Expression(generalised_strain(u, omega), self.qpoints)
        self.omega_at_points = fem.Expression(omega, self.qpoints)
        dv, dw = ufl.TestFunctions(self.W)
        du, dom = ufl.TrialFunctions(self.W)
        self.dx = ufl.Measure("dx", domain=msh, metadata={"quadrature_degree": self.qdeg, "quadrature_scheme": "default"})
        self._dv = dv  # the test function of u (dead loads)
        # FE.md §1: f_int = ∫ (sigma_ab deps_ab + mu_a dkappa_a) dOmega; K = ∫ dq(v)^T J dq(du) dOmega.
        self.f_int_form = fem.form(ufl.inner(self.s, generalised_strain(dv, dw)) * self.dx)
        self.K_form = fem.form(ufl.inner(ufl.dot(self.J, generalised_strain(du, dom)), generalised_strain(dv, dw)) * self.dx)
        self.f_ext_terms = []
        self.bcs, self._bc_values = [], []
        self.K = fpetsc.create_matrix(self.K_form)
        self.f_int = fpetsc.create_vector(self.f_int_form)
        self.R = self.f_int.duplicate()
        self.f_ext = None
        self.ksp = PETSc.KSP().create(self.comm)
        self.ksp.setOperators(self.K)
        self.ksp.setType("preonly")
        self.ksp.getPC().setType("lu")
        self.ksp.getPC().setFactorSolverType("mumps")
        self.times = {"assembly": 0.0, "material": 0.0, "solve": 0.0, "model": 0.0}  # model: the material calls alone
        self.iterations = 0

    # ------------------------------------------------------------------ boundary data
    def subspace(self, component):
        return self.W.sub(1) if component == OMEGA else self.W.sub(0).sub(component)

    def dirichlet(self, component, value, facets=None, marker=None):
        """component = value(x, lam) (x of shape (3, n)) on the facets (topological) or at the dofs
        where marker(x) holds (geometrical, e.g. one point against rigid motion)."""
        Vs = self.subspace(component)
        Vc, _ = Vs.collapse()
        if facets is not None:
            dofs = fem.locate_dofs_topological((Vs, Vc), self.mesh.topology.dim - 1, facets)
        else:
            dofs = fem.locate_dofs_geometrical((Vs, Vc), marker)
        g = fem.Function(Vc)
        self.bcs.append(fem.dirichletbc(g, dofs, Vs))
        self._bc_values.append((g, value))
        return dofs[0]

    def traction(self, t, ds):
        """A dead load t = (t1, t2) (UFL vector) on the boundary measure ds: f_ext += ∫ t . du dGamma."""
        self.f_ext_terms.append(ufl.inner(t, self._dv) * ds)
        self.f_ext = None

    def _set_load(self, lam):
        for g, value in self._bc_values:
            g.interpolate(lambda x, value=value: value(x, lam))

    # ------------------------------------------------------------------ material
    def update_material(self):
        """q at every quadrature point of the rank's cells, then s and J from the materials in one
        batch call each; False when a point fails on any rank (its status is in self.failure)."""
        t0 = time.perf_counter()
        q = self.q_at_points.eval(self.cells).reshape(-1, 6)  # (cell, point) rows
        s_all, J_all = np.empty_like(q), np.empty((q.shape[0], 6, 6))
        bad = None
        for k, material in enumerate(self.materials):
            idx = self.points_of[k]
            if idx.size == 0:
                continue
            tm = time.perf_counter()
            s, J, status = material(q[idx])
            self.times["model"] += time.perf_counter() - tm
            s_all[idx], J_all[idx] = s, J
            if bad is None and np.any(status != 0):
                i = int(np.flatnonzero(status != 0)[0])
                bad = (int(status[i]), q[idx[i]])
        self.s.x.array.reshape(-1, 6)[self.s_dofs] = s_all
        self.J.x.array.reshape(-1, 36)[self.J_dofs] = J_all.reshape(-1, 36)
        self.times["material"] += time.perf_counter() - t0
        self.failure = bad
        return self.comm.allreduce(0 if bad is None else 1, op=MPI.MAX) == 0

    # ------------------------------------------------------------------ assembly
    def _assemble_f_ext(self):
        self.f_ext = self.f_int.duplicate()
        self.f_ext.set(0.0)
        if self.f_ext_terms:
            fpetsc.assemble_vector(self.f_ext, fem.form(sum(self.f_ext_terms[1:], self.f_ext_terms[0])))
            self.f_ext.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)

    def assemble(self, lifting=False):
        """K (Dirichlet rows: identity), f_int and R = f_int - f_ext with the Dirichlet rows
        w - g (zero once the values are imposed); lifting: the columns of the prescribed
        increment g - w moved to the right-hand side (the first step's tangent predictor)."""
        t0 = time.perf_counter()
        if self.f_ext is None:
            self._assemble_f_ext()
        self.K.zeroEntries()
        fpetsc.assemble_matrix(self.K, self.K_form, bcs=self.bcs)
        self.K.assemble()
        with self.f_int.localForm() as f:
            f.set(0.0)
        fpetsc.assemble_vector(self.f_int, self.f_int_form)
        self.f_int.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        self.f_int.copy(self.R)
        self.R.axpy(-1.0, self.f_ext)
        if lifting:
            lift = self.R.duplicate()
            lift.set(0.0)
            fpetsc.apply_lifting(lift, [self.K_form], bcs=[self.bcs], x0=[self.w.vector], scale=-1.0)
            lift.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
            self.R.axpy(1.0, lift)
        fpetsc.set_bc(self.R, self.bcs, self.w.vector, -1.0)
        self.times["assembly"] += time.perf_counter() - t0

    def _newton_update(self):
        """K dw = R, w -= dw (MUMPS); False if the factorisation fails."""
        t0 = time.perf_counter()
        dw = self.R.duplicate()
        self.ksp.solve(self.R, dw)
        ok = self.ksp.getConvergedReason() > 0
        self.w.vector.axpy(-1.0, dw)
        self.w.x.scatter_forward()
        self.times["solve"] += time.perf_counter() - t0
        return ok

    # ------------------------------------------------------------------ one load step
    def solve(self, lam):
        """Newton at load parameter lam from the last converged state, as shearband-fe's
        CosseratFE::solve: predictor the secant of the last two states (the first step: the
        tangent one), then iterations until |R|inf <= rtol |f_int|inf. Returns a dict (status
        "converged" | "iteration_limit" | "material_failure" | "solver_failure" | "diverged",
        iterations, residual, message); on anything but converged the state is restored."""
        saved = self.w.x.array.copy()
        report = {"status": "iteration_limit", "iterations": 0, "residual": np.nan, "message": ""}
        self._set_load(lam)
        if self.w_prev is not None and lam != self.lam and self.lam != self.lam_prev:
            self.w.x.array[:] += (lam - self.lam) / (self.lam - self.lam_prev) * (saved - self.w_prev)
        elif self.w_prev is None and lam != self.lam:
            if self.update_material():
                self.assemble(lifting=True)
                self._newton_update()
        fpetsc.set_bc(self.w.vector, self.bcs)
        self.w.x.scatter_forward()
        res0 = None
        it = 0
        while True:
            if not self.update_material():
                report["status"] = "material_failure"
                if self.failure is not None:
                    code, q = self.failure
                    report["message"] = f"material status {code} at q = (" + ", ".join(f"{v:.6g}" for v in q) + ")"
                break
            self.assemble()
            res, scale = self.R.norm(PETSc.NormType.NORM_INFINITY), self.f_int.norm(PETSc.NormType.NORM_INFINITY)
            report["residual"] = res
            if not np.isfinite(res):
                report.update(status="diverged", message="non-finite residual")
                break
            res0 = res if res0 is None else res0
            if res <= self.newton_rtol * scale or res <= self.newton_atol:
                report["status"] = "converged"
                break
            if it >= self.newton_max:
                break
            if it > 3 and res > 1e8 * res0:
                report.update(status="diverged", message="residual grew 1e8-fold")
                break
            if not self._newton_update():
                report["status"] = "solver_failure"
                break
            it += 1
        report["iterations"] = it
        self.iterations += it
        if report["status"] == "converged":
            self.w_prev = saved
            self.lam_prev, self.lam = self.lam, lam
        else:
            self.w.x.array[:] = saved
            self._set_load(self.lam)
        self.w.x.scatter_forward()
        return report

    # ------------------------------------------------------------------ results
    def reaction(self, dofs):
        """The internal force summed over these (local, unrolled) dofs of W, over all ranks, at the
        last converged state (solve's last assembly was there)."""
        owned = dofs[dofs < self.W.dofmap.index_map.size_local * self.W.dofmap.index_map_bs]
        return self.comm.allreduce(float(self.f_int.array[owned].sum()), op=MPI.SUM)

    def cell_means(self):
        """Per owned cell: the centre (x, y), q (6) and omega averaged over the quadrature points
        (the weights; the cells are affine, so the Jacobian cancels)."""
        w = self.qweights / self.qweights.sum()
        q = self.q_at_points.eval(self.cells).reshape(self.n_cells, self.nq, 6)
        om = self.omega_at_points.eval(self.cells).reshape(self.n_cells, self.nq)
        x = self.mesh.geometry.x
        geo = self.mesh.geometry.dofmap.array.reshape(-1, 4)[: self.n_cells]
        centre = x[geo].mean(axis=1)[:, :2]
        return centre, np.einsum("k,ckj->cj", w, q), om @ w


def rectangle(comm, x0, y0, W, H, nx, ny):
    """[x0, x0 + W] x [y0, y0 + H] in nx x ny quadrilaterals (the rectangle of shearband-fe)."""
    return dmesh.create_rectangle(comm, [np.array([x0, y0]), np.array([x0 + W, y0 + H])], [nx, ny],
                                  cell_type=dmesh.CellType.quadrilateral)
