#!/usr/bin/env python3
"""Plots of one `shearband run` output directory (SHEARBAND.md section 7, Figs. 2-9).

Usage: /usr/bin/python3 runtime/plot/plot.py OUTDIR

Reads OUTDIR/summary.json and the CSV files it lists, writes PNGs next to them (matplotlib, Agg
backend), each to <name>.png.tmp and renamed, and prints "wrote <name>.png" per file on stdout.
Exit status: 0 done, 2 bad usage or unreadable output, 3 matplotlib cannot be imported,
128 + signal on SIGINT/SIGTERM/SIGHUP (the temporary PNG being written is removed first).

  bifurcation_curves.png         Figs. 2, 3: onset shear strain vs band inclination, per case,
                                 and the line through the minima when there are several cases
  band_thickness.png             Figs. 4, 5: band thickness / (2R) vs centre shear strain
  void_ratio.png                 Fig. 6: void ratio, homogeneous path before onset, band centre after
  polar_onset[_<case>].png       Fig. 7: f_n/<f_n>, f_t/<f_n> and contact modes at onset
  polar_band[_<case>].png        Fig. 8: the same in the band centre at the end of the band evolution
  rotation_profile.png           Fig. 9: accumulated rotation omega across the band at the end

Each case keeps one colour in every figure that shows several cases: matplotlib's C<i> for the
case at index i of the summary's "runs" (modulo 10), whether or not the other cases appear in
that figure. (The polar figures show one case each; their colours are f_t's sign and the modes.)
"""
import csv
import json
import math
import os
import signal
import sys

_pending = []  # temporary files being written


def _on_signal(signum, frame):
    """SIGINT or SIGTERM (from `shearband run`, which waits for us, or from the terminal):
    remove the temporary files being written and exit with 128 + signal at once. Further
    signals are ignored from here on, so that a second one cannot cut the cleanup short."""
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, signal.SIG_IGN)
    for tmp in list(_pending):
        try:
            os.remove(tmp)
        except OSError:
            pass
    os._exit(128 + signum)


# Installed alone (beside the program or in share/gtshearband): no import of verification/reports.
def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows


def col(rows, key):
    out = []
    for r in rows:
        try:
            out.append(float(r[key]))
        except (TypeError, ValueError):
            out.append(float("nan"))
    return out


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    outdir = argv[1]
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except Exception as e:  # noqa: BLE001 - any import failure means no plots
        sys.stderr.write("plot.py: matplotlib is not available for %s (%s)\n" % (sys.executable, e))
        return 3
    try:
        with open(os.path.join(outdir, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        sys.stderr.write("plot.py: cannot read %s/summary.json: %s\n" % (outdir, e))
        return 2

    runs = summary.get("runs", [])
    scene = summary.get("scene", "")
    written = []

    def save(fig, name):
        final = os.path.join(outdir, name)
        tmp = final + ".tmp"
        _pending.append(tmp)
        try:
            fig.savefig(tmp, format="png", dpi=120)
            os.replace(tmp, final)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
            _pending.remove(tmp)
            plt.close(fig)
        written.append(name)
        print("wrote " + name, flush=True)

    def label(run):
        return run.get("label") or scene

    def files(run, key):
        f = run.get("files", {}).get(key)
        return os.path.join(outdir, f) if f else None

    def color(i):
        """The colour of the case at index i of the scene's runs, the same in every figure."""
        return "C%d" % (i % 10)

    def with_file(key):
        """(index, run, file) of the runs that wrote the series `key`, indexed in all runs."""
        return [(i, r, files(r, key)) for i, r in enumerate(runs) if files(r, key)]

    # Figs. 2, 3: bifurcation curves and the line through their minima.
    curves = with_file("bifurcation_curve")
    if curves:
        fig, ax = plt.subplots(figsize=(6.4, 4.8))
        mins = []
        for i, r, path in curves:
            rows = read_csv(path)
            o = r.get("onset", {})
            none = o.get("shear_strain") is None
            ax.plot(col(rows, "inclination_deg"), col(rows, "gamma"), color=color(i),
                    label=label(r) + (" (no onset)" if none else ""))
            if o.get("shear_strain") is not None:
                mins.append((o["inclination_deg"], o["shear_strain"]))
        if len(mins) > 1:
            ax.plot([m[0] for m in mins], [m[1] for m in mins], "k--o", ms=4, label="minima")
        elif mins:
            ax.plot([mins[0][0]], [mins[0][1]], "ko", ms=4, label="minimum")
        ax.set_xlabel("band inclination from the X1 axis (deg)")
        ax.set_ylabel("onset shear strain  eps11 - eps22")
        ax.set_title("Bifurcation curves: " + scene)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, "bifurcation_curves.png")

    # Figs. 4, 5: band thickness vs shear strain (the onset value is huge when beta -> 0: clipped).
    bands = with_file("band_evolution")
    if bands:
        fig, ax = plt.subplots(figsize=(6.4, 4.8))
        top = 0.0
        for i, r, path in bands:
            rows = read_csv(path)
            t = col(rows, "thickness_diameters")
            ax.plot(col(rows, "gamma"), t, color=color(i), label=label(r))
            finite = sorted(x for x in t if math.isfinite(x))
            if finite:
                top = max(top, finite[len(finite) // 2])
        ax.set_ylim(0, max(10.0, min(60.0, 4 * top)))
        ax.set_xlabel("shear strain at the band centre")
        ax.set_ylabel("band thickness / particle diameter")
        ax.set_title("Band thickness: " + scene)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, "band_thickness.png")

    # Fig. 6: void ratio, homogeneous before onset, band centre after.
    paths = [(i, r) for i, r in enumerate(runs) if files(r, "homogeneous_path") or files(r, "band_evolution")]
    if paths:
        fig, ax = plt.subplots(figsize=(6.4, 4.8))
        for i, r in paths:
            p = files(r, "homogeneous_path")
            if p:
                rows = read_csv(p)
                ax.plot(col(rows, "gamma"), col(rows, "nu"), color=color(i), label=label(r))
            b = files(r, "band_evolution")
            if b:
                rows = read_csv(b)
                ax.plot(col(rows, "gamma"), col(rows, "nu_centre"), color=color(i), ls="--",
                        label=None if p else label(r))
        ax.set_xlabel("shear strain  eps11 - eps22 (band centre after onset)")
        ax.set_ylabel("void ratio")
        ax.set_title("Void ratio (solid: homogeneous, dashed: band centre): " + scene, fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, "void_ratio.png")

    # Figs. 7, 8: polar plots.
    mode_colors = {"none": "0.85", "stick": "tab:blue", "slide+": "tab:red", "slide-": "tab:orange"}
    for key, title in (("polar_onset", "at onset"), ("polar_band", "band centre, end of band evolution")):
        for _, r, path in with_file(key):  # one case a figure: colours are f_t's sign and the modes
            rows = read_csv(path)
            th = [math.radians(x) for x in col(rows, "theta_deg")]
            fn = col(rows, "fn_scaled")
            ft = col(rows, "ft_scaled")
            modes = [row["mode"] for row in rows]
            fig, axs = plt.subplots(1, 3, subplot_kw={"projection": "polar"}, figsize=(12, 4.4))
            for a in axs:
                a.set_rlabel_position(67.5)
                a.tick_params(axis="y", labelsize=7)
            axs[0].plot(th + th[:1], fn + fn[:1], color="k")
            axs[0].set_title("f_n / <f_n>", fontsize=10)
            # f_t/<f_n> is signed; plot its magnitude, coloured by the sign of f_t (<f_n> < 0)
            pos = [abs(v) if v < 0 else float("nan") for v in ft]  # f_t > 0
            neg = [abs(v) if v > 0 else float("nan") for v in ft]  # f_t < 0
            axs[1].plot(th, pos, color="tab:red", label="f_t > 0")
            axs[1].plot(th, neg, color="tab:blue", label="f_t < 0")
            axs[1].set_title("|f_t| / |<f_n>|", fontsize=10)
            axs[1].legend(fontsize=7, loc="lower right")
            width = 2 * math.pi / max(1, len(th))
            for m, c in mode_colors.items():
                sel = [t for t, mm in zip(th, modes) if mm == m]
                if sel:
                    axs[2].bar(sel, [1.0] * len(sel), width=width, bottom=1.0, color=c, label=m, linewidth=0)
            axs[2].set_ylim(0, 2.05)
            axs[2].set_yticks([])
            axs[2].set_title("contact modes", fontsize=10)
            axs[2].legend(fontsize=7, loc="lower right")
            sub = r.get(key, {})
            extra = ""
            if sub.get("mean_fn") is not None:
                extra = "  <f_n> = %.4g N, contacts %.0f%%" % (sub["mean_fn"], 100 * sub.get("contact_fraction", 0))
            fig.suptitle("%s %s%s" % (label(r), title, extra), fontsize=10)
            suffix = ("_" + r["suffix"]) if r.get("suffix") else ""
            save(fig, key + suffix + ".png")

    # Fig. 9: accumulated rotation across the band (mirrored: omega is symmetric in y).
    profs = with_file("profile")
    if profs:
        fig, ax = plt.subplots(figsize=(6.4, 4.8))
        for i, r, path in profs:
            rows = read_csv(path)
            y = col(rows, "y_diameters")
            w = col(rows, "omega")
            ys = [-v for v in reversed(y)] + y
            ws = list(reversed(w)) + w
            ax.plot(ys, ws, color=color(i), label=label(r))
        ax.set_xlabel("y / particle diameter (across the band)")
        ax.set_ylabel("accumulated rotation since onset (rad)")
        ax.set_title("Particle rotation across the band: " + scene)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, "rotation_profile.png")

    plot_layer(summary, outdir, plt, save)
    return 0


def plot_layer(summary, outdir, plt, save):
    """`shearband layer` (LAYER.md): thickness against gamma beside the section 5 curve, the
    omega profiles (Fig. 9) and the void-ratio profiles (Fig. 6)."""
    listed = summary.get("files", [])
    if "layer" not in summary or "layer_steps.csv" not in listed:
        return
    title = "%s reading, theta_B = %.2f deg" % (summary["layer"].get("spin"), summary["layer"].get("inclination_deg"))
    rows = read_csv(os.path.join(outdir, "layer_steps.csv"))
    g = col(rows, "gamma")
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    ax.plot(g, col(rows, "thickness_rate_diameters"), label="layer: half-peak width of the shear increment")
    ax.plot(g, col(rows, "thickness_omega_diameters"), label="layer: width of omega >= 10% of its centre peak")
    ax.plot(g, col(rows, "pi_over_beta_diameters"), "--", label="pi/beta at the layer's centre state")
    if "band_m0.csv" in listed:
        b = read_csv(os.path.join(outdir, "band_m0.csv"))
        ax.plot(col(b, "gamma"), col(b, "thickness_diameters"), ":", label="SHEARBAND.md section 5 procedure")
    ax.set_xlabel("shear strain at the band centre")
    h = summary.get("layer_options", {}).get("H_diameters", 20)
    # The axis stops at H, and a width measure that reaches an end of the layer is H itself (the
    # set extends to the domain's end): both said on the axis.
    ax.set_ylabel("band thickness / particle diameter\n(axis clipped at H = %g; a width = H is the layer, not the band)" % h,
                  fontsize=9)
    ax.set_ylim(0, h)
    ax.set_title("Layer band thickness: " + title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, "layer_thickness.png")
    if "layer_profiles.csv" not in listed:
        return
    prof = read_csv(os.path.join(outdir, "layer_profiles.csv"))
    ids = sorted(set(col(prof, "profile")))
    for key, ylabel, name in (("omega", "rotation omega since the start (rad)", "layer_omega.png"),
                              ("nu", "void ratio", "layer_nu.png")):
        fig, ax = plt.subplots(figsize=(6.4, 4.8))
        for k in ids:
            sel = [r for r in prof if float(r["profile"]) == k]
            ax.plot(col(sel, "y_diameters"), col(sel, key), label="gamma = %.3f" % float(sel[0]["gamma"]))
        ax.set_xlabel("y / particle diameter (across the layer)")
        ax.set_ylabel(ylabel)
        ax.set_title("Layer profiles: " + title)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, name)


if __name__ == "__main__":
    for _s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(_s, _on_signal)
    sys.exit(main(sys.argv))
