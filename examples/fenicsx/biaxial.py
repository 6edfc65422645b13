#!/usr/bin/env python3
"""The biaxial specimen of FE.md in FEniCSx (DOLFINx 0.5) with the model from gtshearband.

    mpirun -np 2 python3 examples/fenicsx/biaxial.py [SCENE.toml] [--out DIR] [--threads N]

The specimen, loading, boundary conditions and weak zone of a shearband-fe scene (default:
scenes/fe_default.toml): W x H diameters in quadrilaterals of h, u in Q2 (vector) and omega in Q2,
the bottom platen u2 = 0, the top u2 = -Delta (Delta/H stepped, halved on non-convergence),
u1 = 0 at the bottom-left corner only (smooth platens; rough: omega = 0 on both), the sides under
the dead load sigma11 = sigma0 (the model's stress at q = 0, FE.md §2), nu0 raised in the cells
whose centre is in the weak zone. Newton with the exact tangent, MUMPS. Writes to DIR (default
out/<[output] name>_fenicsx): load_displacement.csv, summary.json, fields_<step>.csv (cell means),
solution.xdmf (u, omega and the cell fields for ParaView) and, with [output] plots, the PNGs of
runtime/plot/plot_fe.py. Progress: one line per step on stderr. Exit 0: run done (see the
summary's status); 2: bad input or a missing module (nothing written).
"""
import os
# One BLAS thread per rank (before NumPy and PETSc load it): the ranks are the parallelism, and
# OpenBLAS's spinning threads made each MUMPS solve ~7x slower on 2 busy cores.
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import argparse
import json
import math
import subprocess
import sys
import time


def use_debian_python():
    """DOLFINx 0.5 is Debian's package, for /usr/bin/python3; a `python3` earlier on PATH (pyenv,
    a venv) lacks it. Re-run this script under /usr/bin/python3 then, before anything (MPI
    included) is initialised, so `mpirun -np 2 python3 examples/fenicsx/biaxial.py` works."""
    import importlib.util
    debian = "/usr/bin/python3"
    if importlib.util.find_spec("dolfinx") is None and os.path.realpath(sys.executable) != os.path.realpath(debian) \
            and os.path.exists(debian) and not os.environ.get("GT_FENICSX_REEXEC"):
        os.environ["GT_FENICSX_REEXEC"] = "1"  # once: a Debian python without dolfinx reports it
        os.execv(debian, [debian] + sys.argv)


def use_build_tree_module():
    """gtshearband from the project's build tree when it is not installed (build/release/python,
    where `cmake --build --preset release` leaves it)."""
    import importlib.util
    if importlib.util.find_spec("gtshearband") is None:
        build = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "release", "python")
        if os.path.isdir(build):
            sys.path.append(os.path.normpath(build))


use_debian_python()
use_build_tree_module()


def missing(e):
    """A module this example needs is not importable: say where it comes from, exit 2."""
    print(f"biaxial.py: cannot import {e.name} in {sys.executable}: DOLFINx 0.5 is Debian's python3-dolfinx for "
          "/usr/bin/python3 (scripts/setup.sh --profile fenicsx), gtshearband the project's module "
          "(PYTHONPATH=build/release/python)", file=sys.stderr)
    sys.exit(2)


try:
    import numpy as np
except ImportError as e:
    missing(e)

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from scene import SceneError, load_scene  # noqa: E402

DEFAULT_SCENE = os.path.join(HERE, "..", "..", "scenes", "fe_default.toml")
BAND_LOCALISATION = 3.0  # as shearband-fe: the step's increment peak / median (a detection threshold)


def model_response(model, threads):
    """The model as the Cosserat host wants it: s, J and the status of all points in one batch
    (gtshearband releases the GIL and uses `threads` threads)."""
    def material(q):
        return model.evaluate(q, tangent=True, return_status=True, threads=threads)
    return material


def arguments(argv):
    p = argparse.ArgumentParser(prog="biaxial.py", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n\n", 1)[1])
    p.add_argument("scene", nargs="?", default=DEFAULT_SCENE, help="scene file (TOML); default scenes/fe_default.toml")
    p.add_argument("--out", help="output directory (default out/<[output] name>_fenicsx)")
    p.add_argument("--threads", type=int, default=1, help="threads of each rank's model batch (0: all; default 1)")
    p.add_argument("--no-plots", action="store_true", help="no PNGs (as [output] plots = false)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress lines")
    return p.parse_args(argv)


def write_atomic(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def shear(dq):
    """|(de11 - de22, de12 + de21)|, the shear-strain magnitude of shearband-fe."""
    return np.hypot(dq[:, 0] - dq[:, 3], dq[:, 1] + dq[:, 2])


def needed_modules():
    """mpi4py, dolfinx and gtshearband, or exit 2 saying where they come from."""
    try:
        from mpi4py import MPI
        import dolfinx  # noqa: F401
        import gtshearband
    except ImportError as e:
        missing(e)
    return MPI, gtshearband


def main(argv=None):
    args = arguments(argv)
    MPI, gtshearband = needed_modules()
    comm = MPI.COMM_WORLD
    root = comm.rank == 0
    try:
        if args.threads < 0:
            raise SceneError(f"--threads = {args.threads} must be >= 0 (0: all hardware threads)")
        sc = load_scene(args.scene)
        sp, ld, outp = sc["specimen"], sc["loading"], sc["output"]
        try:
            base = gtshearband.Model(**sc["model"])
            models = [base]
            if sp["imperfection"] == "weak_zone":
                models.append(gtshearband.Model(**{**sc["model"], "nu0": base.params["nu0"] + sp["weak_dnu0"]}))
        except (ValueError, TypeError) as e:
            raise SceneError(f"{args.scene}: [model] {e}") from None
    except SceneError as e:
        if root:
            print(f"biaxial.py: {e}", file=sys.stderr)
        return 2

    import logging
    import ufl
    from dolfinx import fem, io, mesh as dmesh
    import cosserat as cs
    logging.getLogger().setLevel(logging.WARNING)  # the form compiler's build log (INFO) off

    t_start = time.perf_counter()
    D = 2.0 * base.params["R"]
    Wm, Hm = sp["W"] * D, sp["H"] * D
    nx, ny = (max(1, math.floor(v / sp["h"] + 0.5)) for v in (sp["W"], sp["H"]))
    msh = cs.rectangle(comm, 0.0, 0.0, Wm, Hm, nx, ny)
    tdim = msh.topology.dim
    # The material of each cell from its centre (shearband-fe: the cells whose centre is within
    # weak_radius of the weak zone's centre have nu0 + weak_dnu0).
    msh.topology.create_connectivity(tdim, 0)
    n_all = msh.topology.index_map(tdim).size_local + msh.topology.index_map(tdim).num_ghosts
    centre = msh.geometry.x[msh.geometry.dofmap.array.reshape(-1, 4)[:n_all]].mean(axis=1)
    cell_material = np.zeros(n_all, dtype=np.int32)
    if sp["imperfection"] == "weak_zone":
        r = np.hypot(centre[:, 0] - sp["weak_x"] * D, centre[:, 1] - sp["weak_y"] * D)
        cell_material[r <= sp["weak_radius"] * D] = 1
    materials = [model_response(m, args.threads) for m in models]
    fe = cs.Cosserat(msh, materials, cell_material, sp["u_degree"], sp["omega_degree"],
                     newton_rtol=ld["newton_rtol"], newton_max=ld["newton_max"])

    # FE.md §2: the initial state q = 0 carries sigma0 (isotropic), held on the sides as a dead load.
    sigma0 = float(base.evaluate(np.zeros(6), tangent=False)[0])
    tol = 1e-9 * max(Wm, Hm)
    facets = {name: dmesh.locate_entities_boundary(msh, tdim - 1, f) for name, f in (
        ("left", lambda x: np.isclose(x[0], 0.0, atol=tol)), ("right", lambda x: np.isclose(x[0], Wm, atol=tol)),
        ("bottom", lambda x: np.isclose(x[1], 0.0, atol=tol)), ("top", lambda x: np.isclose(x[1], Hm, atol=tol)))}
    fe.dirichlet(cs.U2, lambda x, lam: np.zeros(x.shape[1]), facets=facets["bottom"])
    top_u2 = fe.dirichlet(cs.U2, lambda x, lam: np.full(x.shape[1], -lam * Hm), facets=facets["top"])
    fe.dirichlet(cs.U1, lambda x, lam: np.zeros(x.shape[1]),
                 marker=lambda x: np.isclose(x[0], 0.0, atol=tol) & np.isclose(x[1], 0.0, atol=tol))
    if sp["platens"] == "rough":
        for side in ("bottom", "top"):
            fe.dirichlet(cs.OMEGA, lambda x, lam: np.zeros(x.shape[1]), facets=facets[side])
    sides = np.concatenate([facets["left"], facets["right"]])
    order = np.argsort(sides)
    tags = dmesh.meshtags(msh, tdim - 1, sides[order], np.ones(sides.size, dtype=np.int32)[order])
    ds = ufl.Measure("ds", domain=msh, subdomain_data=tags, metadata={"quadrature_degree": fe.qdeg})
    fe.traction(sigma0 * ufl.FacetNormal(msh), ds(1))  # t = sigma0 n, no shear

    notes = [
        f"elements: Q{sp['u_degree']}^2 for u, Q{sp['omega_degree']} for omega (DOLFINx {__import__('dolfinx').__version__}), "
        f"{nx} x {ny} quadrilaterals, Gauss {sp['u_degree'] + 1}^2",
        "bottom platen: u2 = 0; top platen: u2 = -Delta (Delta prescribed); u1 = 0 at the bottom-left corner only",
        f"lateral sides: dead load t = sigma0 n (sigma11 = sigma0 = {sigma0!r} N/m held), no shear",
        "rotation: omega = 0 on both platens (rough), m = 0 on the sides" if sp["platens"] == "rough"
        else "rotation: free, m = 0 on every side",
        "imperfection: " + (f"nu0 + {sp['weak_dnu0']!r} in the cells whose centre is within {sp['weak_radius']!r} diameters "
                            f"of ({sp['weak_x']!r}, {sp['weak_y']!r}) diameters" if sp["imperfection"] == "weak_zone"
                            else "none (the specimen stays homogeneous)"),
        "material: gtshearband.Model.evaluate over all quadrature points of a rank per Newton iteration "
        f"(threads = {args.threads}); void ratio outside (3.23): stop (the step fails there)",
        "control: displacement (the run stops when a step fails after its halvings); no initial-stress terms "
        "(the spin = \"none\" reading); linear solver: MUMPS (PETSc)",
    ]
    out = args.out or os.path.join("out", outp["name"] + "_fenicsx")
    plots = outp["plots"] and not args.no_plots
    if root:
        os.makedirs(out, exist_ok=True)
    comm.barrier()
    xdmf = io.XDMFFile(comm, os.path.join(out, "solution.xdmf"), "w")
    xdmf.write_mesh(msh)
    V1 = fem.VectorFunctionSpace(msh, ("Lagrange", 1))
    Q1 = fem.FunctionSpace(msh, ("Lagrange", 1))
    DG0 = fem.FunctionSpace(msh, ("DG", 0))
    u_out, w_out = fem.Function(V1, name="u"), fem.Function(Q1, name="omega")
    cell_out = {k: fem.Function(DG0, name=k) for k in ("gamma", "dgamma", "omega_cell", "eps11", "eps22", "material")}
    dg0_dofs = DG0.dofmap.list.array.reshape(-1)[: fe.n_cells]

    def gathered():
        """Every cell's centre [diameters], q and omega on every rank, in shearband-fe's row order."""
        c, q, om = fe.cell_means()
        parts = comm.allgather(np.column_stack([c / D, q, om]))
        a = np.concatenate(parts)
        return a[np.lexsort((a[:, 0], a[:, 1]))]

    field_steps, curve = [], []

    def write_fields(step, now, before, local_now, local_before):
        if root:
            g, dg = shear(now[:, 2:8]), shear(now[:, 2:8] - before[:, 2:8])
            lines = ["x_diameters,y_diameters,gamma,dgamma,omega,eps11,eps12,eps21,eps22,kappa1,kappa2"]
            lines += [",".join(repr(float(v)) for v in (r[0], r[1], gg, dd, r[8], *r[2:8])) for r, gg, dd in zip(now, g, dg)]
            write_atomic(os.path.join(out, "fields_%04d.csv" % step), "\n".join(lines) + "\n")
        field_steps.append(step)
        u_out.interpolate(fe.w.sub(0).collapse())
        w_out.interpolate(fe.w.sub(1).collapse())
        _, q, om = local_now
        vals = {"gamma": shear(q), "dgamma": shear(q - local_before[1]), "omega_cell": om, "eps11": q[:, 0],
                "eps22": q[:, 3], "material": cell_material[: fe.n_cells].astype(float)}
        for k, f in cell_out.items():
            f.x.array[dg0_dofs] = vals[k]
            f.x.scatter_forward()
        for f in (u_out, w_out, *cell_out.values()):
            xdmf.write_function(f, float(step))

    prev = gathered()
    prev_local = fe.cell_means()
    if root and not args.quiet:
        print(f"biaxial.py: {nx * ny} cells, {fe.W.dofmap.index_map.size_global} unknowns, {comm.size} rank(s), "
              f"sigma0 = {sigma0:.6g} N/m", file=sys.stderr)
    strain, ds_, step, cuts, after_band = 0.0, ld["strain_step"], 0, 0, -1
    band = {"formed": False, "step": -1, "strain": 0.0, "gamma": 0.0}
    status, newton_total, cuts_total = "strain_max", 0, 0
    peak = (0.0, 0.0)
    # The largest overlap over the cells' mean states along the run (shearband-fe's summary "validity"):
    # the module's largest_overlap, the law's own overlap (nu0, raised in the weak zone, does not enter).
    validity = {"max_overlap_over_R": None, "gamma_at_max_overlap": None,
                "overlap_warning": outp["overlap_warning"], "first_gamma_over_overlap_warning": None}
    while strain < ld["strain_max"] * (1 - 1e-12):
        t0 = time.perf_counter()
        target = min(strain + ds_, ld["strain_max"])
        rep = fe.solve(target)
        newton_total += rep["iterations"]
        if rep["status"] != "converged":
            cuts += 1
            cuts_total += 1
            if root and not args.quiet:
                print(f"  step {step + 1}: strain {target:.6g} {rep['status']}"
                      + (f" ({rep['message']})" if rep["message"] else "") + ", halving the step", file=sys.stderr)
            if cuts > ld["max_cuts"]:
                status = (f"step_cut_limit: {rep['status']} at strain {target!r} after {ld['max_cuts']} halvings"
                          + (f" ({rep['message']})" if rep["message"] else ""))
                break
            ds_ *= 0.5
            continue
        step += 1
        force = -fe.reaction(top_u2)  # the internal force on the top platen's u2 dofs = -(platen load)
        now, now_local = gathered(), fe.cell_means()
        dg = shear(now[:, 2:8] - prev[:, 2:8])
        median = np.partition(dg, dg.size // 2)[dg.size // 2]  # shearband-fe's median (upper for even n)
        loc = float(dg.max() / median) if median > 0 else 0.0
        gamma_mean = float(np.mean(now[:, 2] - now[:, 5]))
        overlap = float(np.max(base.largest_overlap(now[:, 2:8])[0]))
        if validity["max_overlap_over_R"] is None or overlap > validity["max_overlap_over_R"]:
            validity.update(max_overlap_over_R=overlap, gamma_at_max_overlap=gamma_mean)
        if outp["overlap_warning"] > 0 and overlap > outp["overlap_warning"] \
                and validity["first_gamma_over_overlap_warning"] is None:
            validity["first_gamma_over_overlap_warning"] = gamma_mean
        row = {"step": step, "strain": target, "delta_m": target * Hm, "force_N": force,
               "mean_sigma22_N_per_m": -force / Wm, "gamma_mean": gamma_mean, "omega_max": float(np.abs(now[:, 8]).max()),
               "newton": rep["iterations"], "cuts": cuts, "residual": rep["residual"], "localisation": loc,
               "control": "displacement", "overlap_over_R": overlap}
        curve.append(row)
        if force > peak[0]:
            peak = (force, target)
        if root and not args.quiet:
            print(f"  step {step}: strain {target:.5f}  sigma22 {-force / Wm:.5g} N/m  Newton {rep['iterations']}  "
                  f"|R| {rep['residual']:.2e}  localisation {loc:.2f}  {time.perf_counter() - t0:.2f} s", file=sys.stderr)
        if not band["formed"] and loc >= BAND_LOCALISATION:
            band = {"formed": True, "step": step, "strain": target, "gamma": gamma_mean}
            after_band = 0
            write_fields(step, now, prev, now_local, prev_local)
        elif after_band >= 0:
            after_band += 1
        last = (ld["stop_after_band"] and after_band >= ld["steps_after_band"]) or target >= ld["strain_max"] * (1 - 1e-12)
        if last or (outp["vtu_every"] > 0 and step % outp["vtu_every"] == 0):
            if not field_steps or field_steps[-1] != step:
                write_fields(step, now, prev, now_local, prev_local)
        prev, prev_local, strain = now, now_local, target
        if last:
            if ld["stop_after_band"] and after_band >= ld["steps_after_band"]:
                status = "band_formed"
            break
        ds_ = min(ld["strain_step"], 2 * ds_)
        cuts = 0
    if step > 0 and (not field_steps or field_steps[-1] != step):  # stopped by the cuts: the last converged state
        write_fields(step, prev, prev, prev_local, prev_local)
    xdmf.close()
    t_total = time.perf_counter() - t_start

    times_max = {k: comm.allreduce(v, op=MPI.MAX) for k, v in fe.times.items()}
    if root:
        cols = ["step", "strain", "delta_m", "force_N", "mean_sigma22_N_per_m", "gamma_mean", "omega_max", "newton",
                "cuts", "residual", "localisation", "control", "overlap_over_R"]
        write_atomic(os.path.join(out, "load_displacement.csv"),
                     ",".join(cols) + "\n" + "".join(",".join(str(r[c]) if isinstance(r[c], (int, str)) else repr(float(r[c]))
                                                              for c in cols) + "\n" for r in curve))
        summary = {
            "program": "examples/fenicsx/biaxial.py", "scene": os.path.abspath(args.scene), "status": status,
            "mesh": {"cells": nx * ny, "unknowns": fe.W.dofmap.index_map.size_global, "ranks": comm.size,
                     "h_diameters": sp["h"]},
            "sigma0_N_per_m": sigma0, "band": band,
            "force_peak_N": peak[0], "strain_at_peak": peak[1], "steps": step,
            "newton": {"iterations": newton_total, "cuts": cuts_total},
            "time_s": {**fe.times, "total": t_total,
                       "note": "rank 0's (as shearband-fe); material: q at the points, gtshearband's batch, s and J into "
                               "the quadrature functions (model: the batch calls alone); assembly: K, f_int, R (no material); "
                               "solve: MUMPS"},
            "time_s_max_over_ranks": times_max,
            "validity": validity,
            "field_steps": field_steps, "choices": notes,
            "load_displacement": [{"strain": r["strain"], "force_N": r["force_N"]} for r in curve],
        }
        write_atomic(os.path.join(out, "summary.json"), json.dumps(summary, indent=2) + "\n")
        v = validity
        if v["first_gamma_over_overlap_warning"] is not None:
            print("biaxial.py: warning: " + base.overlap_warning_text(
                v["max_overlap_over_R"], v["gamma_at_max_overlap"], v["overlap_warning"],
                v["first_gamma_over_overlap_warning"]), file=sys.stderr)
        if not args.quiet:
            print(f"biaxial.py: {status}; band {'formed at step %d' % band['step'] if band['formed'] else 'not formed'}; "
                  f"{newton_total} Newton iterations, {t_total:.1f} s; outputs in {out}", file=sys.stderr)
        if plots:
            script = os.path.join(HERE, "..", "..", "runtime", "plot", "plot_fe.py")
            if subprocess.run([sys.executable, script, out, str(outp["picture_count"])]).returncode != 0:
                print(f"biaxial.py: the plots failed ({script}); the data files are complete", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
