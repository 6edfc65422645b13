#!/usr/bin/env python3
"""The two FE hosts side by side (verification/FE.md, "An independent FE host"):

    /usr/bin/python3 -m verification.reports.fenicsx_report [--run] [--h 1 0.5] [--ranks 2] [--table-only] WORK

--run: for each element size h, the default FE scene (scenes/fe_default.toml with that h) by
shearband-fe (deal.II) and by examples/fenicsx/biaxial.py (DOLFINx + gtshearband), one after the
other on --ranks ranks, into WORK/h<h>/dealii and WORK/h<h>/fenicsx (the 1-minute load average
before and after each). Then, from those directories: verification/fe/fenicsx_load_displacement.png
(both curves at every h and their difference), verification/fe/fenicsx_fields_h<h>.png at the
finest h (each host's step increment and micro-rotation at its band step) and a Markdown table on
stdout (steps, band step, peak, the largest differences, Newton iterations, time per iteration in
assembly / material / solve, wall), which FE.md shows.
Needs build/release (shearband-fe, the Python module) and mpirun.
"""
import argparse
import json
import os
import re
import subprocess
import sys

import numpy as np

from verification.reports.common import ROOT, pyplot, read_csv as read_rows, save

plt = pyplot()
BUILD = os.path.join(ROOT, "build", "release")
FIG = os.path.join(ROOT, "verification", "fe")
HOSTS = ("dealii", "fenicsx")
LABEL = {"dealii": "shearband-fe (deal.II)", "fenicsx": "FEniCSx + gtshearband"}


def read_csv(path):
    """The numeric columns of a CSV file as arrays."""
    rows = read_rows(path, numbers=True)
    return {k: np.array([r[k] for r in rows]) for k in rows[0] if isinstance(rows[0][k], float)}


def run(work, h, ranks):
    scene_text = re.sub(r"(?m)^h = 1\.0", f"h = {h!r}", open(os.path.join(ROOT, "scenes", "fe_default.toml")).read())
    d = os.path.join(work, f"h{h:g}")
    os.makedirs(d, exist_ok=True)
    scene = os.path.join(d, "scene.toml")
    open(scene, "w").write(scene_text)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               PYTHONPATH=os.path.join(BUILD, "python"))
    commands = {
        "dealii": [os.path.join(BUILD, "runtime", "fe", "shearband-fe"), scene, "--out", os.path.join(d, "dealii"),
                   "--no-plots", "-q"],
        "fenicsx": [sys.executable, os.path.join(ROOT, "examples", "fenicsx", "biaxial.py"), scene, "--out",
                    os.path.join(d, "fenicsx"), "--no-plots", "-q"],
    }
    for host in HOSTS:
        before = os.getloadavg()[0]
        subprocess.run(["mpirun", "-np", str(ranks), *commands[host]], check=True, env=env)
        after = os.getloadavg()[0]
        json.dump({"load_before": before, "load_after": after}, open(os.path.join(d, host, "load.json"), "w"))


def host_data(d, host):
    s = json.load(open(os.path.join(d, host, "summary.json")))
    c = read_csv(os.path.join(d, host, "load_displacement.csv"))
    load = os.path.join(d, host, "load.json")
    s["load"] = json.load(open(load)) if os.path.exists(load) else {}
    return s, c


def field_difference(d, data):
    """The largest difference of gamma, dgamma and omega between the hosts' cells at the band step
    (the same step in both), relative to each field's largest magnitude."""
    steps = [data[h][0]["band"]["step"] for h in HOSTS]
    if steps[0] != steps[1] or steps[0] < 0:
        return None
    a, b = (read_csv(os.path.join(d, h, "fields_%04d.csv" % steps[0])) for h in HOSTS)
    return max(float(np.abs(a[k] - b[k]).max() / np.abs(a[k]).max()) for k in ("gamma", "dgamma", "omega"))


def fields_picture(d, h, data):
    fig, axes = plt.subplots(1, 4, figsize=(12, 4.9), constrained_layout=True)
    for i, host in enumerate(HOSTS):
        s, _ = data[host]
        step = s["band"]["step"] if s["band"]["formed"] else s["field_steps"][-1]
        f = read_csv(os.path.join(d, host, "fields_%04d.csv" % step))
        x, y = np.round(f["x_diameters"], 9), np.round(f["y_diameters"], 9)  # deal.II's centres carry round-off
        xs, ys = np.unique(x), np.unique(y)
        ix, iy = np.searchsorted(xs, x), np.searchsorted(ys, y)
        ext = [0, xs[-1] + xs[0], 0, ys[-1] + ys[0]]
        for j, (key, title, cmap) in enumerate((("dgamma", "shear-strain increment", "magma"),
                                                ("omega", "micro-rotation [rad]", "RdBu_r"))):
            g = np.full((ys.size, xs.size), np.nan)
            g[iy, ix] = f[key]
            ax = axes[2 * i + j]
            lim = np.nanmax(np.abs(g)) if key == "omega" else None
            im = ax.imshow(g, origin="lower", extent=ext, cmap=cmap, vmin=-lim if lim else None, vmax=lim)
            ax.set_title(f"{LABEL[host]}\n{title}, step {step}", fontsize=8)
            ax.set_xlabel("x [diameters]")
            fig.colorbar(im, ax=ax, shrink=0.7)
    axes[0].set_ylabel("y [diameters]")
    fig.suptitle(f"default FE scene at h = {h:g} diameters: the band step of each host")
    name = os.path.join(FIG, f"fenicsx_fields_h{h:g}.png")
    save(fig, name, 80)
    return name


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("work")
    ap.add_argument("--run", action="store_true")
    ap.add_argument("--h", type=float, nargs="+", default=[1.0, 0.5])
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--table-only", action="store_true", help="no pictures (the 1-rank timing runs)")
    a = ap.parse_args()
    if a.run:
        for h in a.h:
            run(a.work, h, a.ranks)
    fig, (ax, axd) = plt.subplots(1, 2, figsize=(10, 4.2), constrained_layout=True)
    rows = []
    for h, style in zip(a.h, ("-", "--", ":")):
        d = os.path.join(a.work, f"h{h:g}")
        data = {host: host_data(d, host) for host in HOSTS}
        ca, cb = data["dealii"][1], data["fenicsx"][1]
        k = int(np.argmax(ca["force_N"]))
        dev = np.abs(np.interp(ca["strain"][: k + 1], cb["strain"], cb["force_N"]) - ca["force_N"][: k + 1])
        dev = float((dev / ca["force_N"][: k + 1]).max())
        ax.plot(ca["strain"], ca["force_N"] / 1e3, "o" + style, ms=5, mfc="none", color="C0",
                label=f"{LABEL['dealii']}, h = {h:g}")
        ax.plot(cb["strain"], cb["force_N"] / 1e3, "x" + style, ms=4, color="C3", label=f"{LABEL['fenicsx']}, h = {h:g}")
        both = np.isin(cb["strain"], ca["strain"])
        rel = np.abs(cb["force_N"][both] - np.interp(cb["strain"][both], ca["strain"], ca["force_N"]))
        axd.semilogy(cb["strain"][both], np.maximum(rel / cb["force_N"][both], 1e-17), "x" + style, ms=4,
                     label=f"h = {h:g}")
        if not a.table_only and h == min(a.h):  # the finest common mesh
            fields_picture(d, h, data)
        fd = field_difference(d, data)
        for host, (s, c) in data.items():
            t = s["time_s"]
            its = s["newton"]["iterations"]
            assembly = t["assembly"] - (t["material"] if host == "dealii" else 0.0)  # deal.II's includes material
            rows.append(f"| {h:g} | {LABEL[host]} | {s['mesh']['unknowns']} | {len(c['step'])} | {s['band']['step']} | "
                        f"{c['force_N'].max() / 1e3:.4f} at {c['strain'][np.argmax(c['force_N'])]:.6f} | "
                        + (f"{dev:.1e} / {fd:.1e}" if host == "fenicsx" and fd is not None else
                           f"{dev:.1e} / —" if host == "fenicsx" else "—") + f" | {its} | "
                        f"{1e3 * assembly / its:.2f} / {1e3 * t['material'] / its:.2f}"
                        + (f" ({1e3 * t['model'] / its:.2f})" if "model" in t else "") + f" / {1e3 * t['solve'] / its:.2f} | "
                        f"{t['total']:.1f} s (load {s['load'].get('load_before', float('nan')):.1f}–"
                        f"{s['load'].get('load_after', float('nan')):.1f}) |")
    ax.set_xlabel("nominal axial strain Delta/H")
    ax.set_ylabel("platen force [kN]")
    ax.set_title("default FE scene: the two hosts, 2 ranks")
    ax.legend(fontsize=8)
    axd.set_xlabel("nominal axial strain Delta/H")
    axd.set_ylabel("|F(FEniCSx) - F(deal.II)| / F")
    axd.set_title("their difference at the common steps")
    axd.axhline(2.2e-16, color="0.6", lw=0.8)
    axd.legend(fontsize=8)
    if a.table_only:
        plt.close(fig)
    else:
        save(fig, os.path.join(FIG, "fenicsx_load_displacement.png"), 90)
    print("| h [diam.] | host | unknowns | steps | band step | peak force [kN] at Δ/H | largest difference: force to the peak / cell "
          "fields at the band step | Newton its | ms per iteration: assembly / material (the model batch alone) / solve | wall |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
