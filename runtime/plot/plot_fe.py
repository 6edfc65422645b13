#!/usr/bin/env python3
"""Pictures of a shearband-fe run (FE.md section 5), from the files the program wrote:

    plot_fe.py OUT_DIR [PICTURE_COUNT]

load_displacement.png  the mean platen stress -sigma22 against the nominal axial strain Delta/H
                       (the band's formation step marked), from load_displacement.csv
fields_<step>.png      per chosen step: the shear-strain increment of that step, the accumulated
                       shear strain gamma and the micro-rotation omega per cell, from fields_<step>.csv
eigenvalues.png        with [output] eigenvalues > 0: the real parts of the tangent's eigenvalues
                       nearest 0 against the mean shear strain (the zero crossing marked)
eigenmode.png          the mode of eigenmode.csv: u (arrows) over its shear strain, and omega
PICTURE_COUNT (default 3) of the written field steps are drawn, spread over the run, always the
last and the band's formation step (summary.json band.step) when there is one.

The protocol of plot.py (runtime/io/plot_runner.hpp): each PNG to <name>.png.tmp and renamed,
"wrote <name>.png" per file on stdout; exit status 0 done, 2 bad usage or unreadable output,
3 matplotlib cannot be imported, 128 + signal on SIGINT/SIGTERM/SIGHUP (the temporary PNG being
written is removed first).
"""
import csv
import json
import os
import signal
import sys

_pending = []  # temporary files being written
plt = None  # matplotlib.pyplot, imported by main (exit 3 without it)


def _on_signal(signum, frame):
    """Remove the temporary PNG being written and exit with 128 + signal at once (shearband-fe,
    which waits for us, passes its interrupt on); a second signal cannot cut the cleanup short."""
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, signal.SIG_IGN)
    for tmp in list(_pending):
        try:
            os.remove(tmp)
        except OSError:
            pass
    os._exit(128 + signum)


def save(fig, out, name):
    final = os.path.join(out, name)
    tmp = final + ".tmp"
    _pending.append(tmp)
    try:
        fig.savefig(tmp, format="png", dpi=110)
        os.replace(tmp, final)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
        _pending.remove(tmp)
        plt.close(fig)
    print("wrote " + name, flush=True)


def number(text):
    try:
        return float(text)
    except ValueError:
        return text  # a text column (load_displacement.csv's control)


# Installed alone (beside the program or in share/gtshearband): no import of verification/reports.
def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [number(r[k]) for r in rows] for k in rows[0]} if rows else {}


def cell_grid(d):
    """The cell columns of d (x_diameters, y_diameters) on their grid: grid(key) as rows of y, and
    the image extent. The centres are rounded to 1e-6 diameters first (eigenmode.csv's come from
    the mapping, whose rounding differs between cells)."""
    d["x_diameters"] = [round(x, 6) for x in d["x_diameters"]]
    d["y_diameters"] = [round(y, 6) for y in d["y_diameters"]]
    xs, ys = sorted(set(d["x_diameters"])), sorted(set(d["y_diameters"]))
    ix = {x: i for i, x in enumerate(xs)}
    iy = {y: j for j, y in enumerate(ys)}

    def grid(key):
        g = [[float("nan")] * len(xs) for _ in ys]
        for x, y, v in zip(d["x_diameters"], d["y_diameters"], d[key]):
            g[iy[y]][ix[x]] = v
        return g

    h = xs[1] - xs[0] if len(xs) > 1 else 1.0
    return grid, [xs[0] - h / 2, xs[-1] + h / 2, ys[0] - h / 2, ys[-1] + h / 2]


def field_picture(out, step, title):
    d = read_csv(os.path.join(out, "fields_%04d.csv" % step))
    if not d:
        return None
    grid, ext = cell_grid(d)
    fig, axes = plt.subplots(1, 3, figsize=(12, 6), constrained_layout=True)
    for ax, key, label, cmap in (
        (axes[0], "dgamma", "shear-strain increment of the step", "magma"),
        (axes[1], "gamma", "shear strain |(e11-e22, e12+e21)|", "viridis"),
        (axes[2], "omega", "micro-rotation omega [rad]", "RdBu_r"),
    ):
        im = ax.imshow(grid(key), origin="lower", extent=ext, cmap=cmap, aspect="equal")
        ax.set_title(label, fontsize=9)
        ax.set_xlabel("x [diameters]")
        ax.set_ylabel("y [diameters]")
        fig.colorbar(im, ax=ax, shrink=0.8)
    fig.suptitle(title)
    save(fig, out, "fields_%04d.png" % step)


def eigen_pictures(out, summary):
    e = summary.get("eigenvalues")
    d = read_csv(os.path.join(out, "eigenvalues.csv")) if e else {}
    if not d:
        return
    fig, ax = plt.subplots(figsize=(6, 4.5), constrained_layout=True)
    real = [(g, r) for g, r, i in zip(d["gamma_mean"], d["re"], d["im"]) if i == 0]
    cplx = [(g, r) for g, r, i in zip(d["gamma_mean"], d["re"], d["im"]) if i != 0]
    ax.plot([p[0] for p in real], [p[1] for p in real], "o", ms=3, color="C0", label="real")
    ax.plot([p[0] for p in cplx], [p[1] for p in cplx], "o", ms=4, mfc="none", color="C1", label="complex pair (Re)")
    lowest = {}
    for g, r in zip(d["gamma_mean"], d["re"]):
        lowest[g] = min(r, lowest.get(g, r))
    ax.plot(sorted(lowest), [lowest[g] for g in sorted(lowest)], "-", color="0.5", lw=0.8, label="lowest real part")
    ax.axhline(0, color="k", lw=0.6)
    cross = e.get("crossing")
    if isinstance(cross, dict):
        ax.axvline(cross["gamma"], color="r", ls="--", label="lowest Re crosses 0: mean gamma %.4f" % cross["gamma"])
    rc = e.get("real_crossing")
    if isinstance(rc, dict):
        ax.axvspan(rc["gamma"][0], rc["gamma"][1], color="r", alpha=0.15, label="a real one < 0 (step %d)" % rc["step"])
    ax.set_yscale("symlog", linthresh=1e-4)
    ax.set_xlabel("mean shear strain gamma = e11 - e22")
    ax.set_ylabel("Re lambda / (dsigma11/de11 at q = 0)")
    ax.set_title("tangent eigenvalues nearest 0 (K x = lambda M x)")
    ax.legend(fontsize=7)
    save(fig, out, "eigenvalues.png")
    m = read_csv(os.path.join(out, "eigenmode.csv"))
    if not m:
        return
    grid, ext = cell_grid(m)
    xs, ys = sorted(set(m["x_diameters"])), sorted(set(m["y_diameters"]))
    ix = {x: i for i, x in enumerate(xs)}
    iy = {y: j for j, y in enumerate(ys)}
    fig, axes = plt.subplots(1, 2, figsize=(8, 6), constrained_layout=True)
    im = axes[0].imshow(grid("gamma"), origin="lower", extent=ext, cmap="magma", aspect="equal")
    fig.colorbar(im, ax=axes[0], shrink=0.8)
    every = max(1, len(xs) // 10)
    q = [(x, y, u, v) for x, y, u, v in zip(m["x_diameters"], m["y_diameters"], m["u1_diameters"], m["u2_diameters"])
         if ix[x] % every == 0 and iy[y] % every == 0]
    axes[0].quiver([a[0] for a in q], [a[1] for a in q], [a[2] for a in q], [a[3] for a in q], color="c")
    axes[0].set_title("mode: shear strain, u (arrows)", fontsize=9)
    im = axes[1].imshow(grid("omega"), origin="lower", extent=ext, cmap="RdBu_r", aspect="equal")
    fig.colorbar(im, ax=axes[1], shrink=0.8)
    axes[1].set_title("mode: omega", fontsize=9)
    for ax in axes:
        ax.set_xlabel("x [diameters]")
        ax.set_ylabel("y [diameters]")
    fig.suptitle("eigenmode of the smallest real part, step %d" % e.get("mode_step", -1))
    save(fig, out, "eigenmode.png")


def main():
    global plt
    if len(sys.argv) < 2 or (len(sys.argv) > 2 and not sys.argv[2].isdigit()):
        sys.stderr.write(__doc__)
        return 2
    out = sys.argv[1]
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as pyplot
    except Exception as e:  # noqa: BLE001 - any import failure means no plots
        sys.stderr.write("plot_fe.py: matplotlib is not available for %s (%s)\n" % (sys.executable, e))
        return 3
    plt = pyplot
    try:
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        sys.stderr.write("plot_fe.py: cannot read %s/summary.json: %s\n" % (out, e))
        return 2
    band = summary.get("band", {})
    curve = read_csv(os.path.join(out, "load_displacement.csv"))
    fig, ax = plt.subplots(figsize=(6, 4.5), constrained_layout=True)
    if curve:
        stress = [-s for s in curve["mean_sigma22_N_per_m"]]
        control = curve.get("control", ["displacement"] * len(stress))
        ax.plot(curve["strain"], stress, "-", color="0.6", lw=1)
        for c, style in (("displacement", "o"), ("arc_length", "s")):
            pts = [(e, s) for e, s, k in zip(curve["strain"], stress, control) if k == c]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], style, ms=3, label="%s control" % c.replace("_", " "))
        if band.get("formed") or "arc_length" in control:
            if band.get("formed"):
                ax.axvline(band["strain"], color="r", ls="--", label="band forms (step %d)" % band["step"])
            ax.legend()
    ax.set_xlabel("nominal axial strain Delta/H")
    ax.set_ylabel("mean platen stress -sigma22 [N/m]")
    ax.set_title("load-displacement (%d cells, %d ranks)" % (summary["mesh"]["cells"], summary["mesh"]["ranks"]))
    save(fig, out, "load_displacement.png")
    eigen_pictures(out, summary)
    steps = [s for s in summary.get("field_steps", []) if s > 0]
    if steps:
        chosen = {steps[-1]}
        if band.get("formed") and band["step"] in steps:
            chosen.add(band["step"])
        k = 0
        while len(chosen) < min(count, len(steps)) and k < len(steps):
            chosen.add(steps[(k * (len(steps) - 1)) // max(1, count - 1)])
            k += 1
        for s in sorted(chosen):
            field_picture(out, s, "step %d%s" % (s, " (band forms)" if s == band.get("step") else ""))
    return 0


if __name__ == "__main__":
    for _s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(_s, _on_signal)
    sys.exit(main())
