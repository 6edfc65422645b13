"""The committed figures of REPRODUCTION.md (issue 21, item 1): Figs. 2-9 drawn from the CSV files
of the figure scenes, the literal reading on the left and, beside it, the reading that agrees with
the most claims (the Readings section's rule) on the right, with the paper's stated values
(MODEL.md section 8) marked where the paper gives numbers. Written to verification/reproduction/
(PNG, a few tens of kB each); matplotlib only here."""
import math
import os

from verification.reports.common import ROOT, fnum, pyplot, save

DEST = os.path.join(ROOT, "verification", "reproduction")
DPI = 72
PAPER = "#888888"  # the paper's stated values: grey, dashed, labelled "paper"

# figure file -> (scene, what it shows); the order REPRODUCTION.md links them in
# (the PNG plot.py writes into the scene's output directory -> the committed figure: OF_PLOT)
FIGURES = {
    "fig2_curves.png": ("fig2", "curves"),
    "fig3_curves.png": ("fig3", "curves"),
    "fig4_thickness.png": ("fig4", "thickness"),
    "fig5_thickness.png": ("fig5", "thickness"),
    "fig5_curves.png": ("fig5", "curves"),
    "fig6_void_ratio.png": ("fig6", "void_ratio"),
    "fig7_polar_onset.png": ("fig7", "polar_onset"),
    "fig8_polar_band.png": ("fig8", "polar_band"),
    "fig8_polar_onset.png": ("fig8", "polar_onset"),
    "fig9_rotation.png": ("fig9", "rotation"),
}
OF_PLOT = {("fig2", "bifurcation_curves.png"): "fig2_curves.png", ("fig3", "bifurcation_curves.png"): "fig3_curves.png",
           ("fig4", "band_thickness.png"): "fig4_thickness.png", ("fig5", "band_thickness.png"): "fig5_thickness.png",
           ("fig5", "bifurcation_curves.png"): "fig5_curves.png", ("fig6", "void_ratio.png"): "fig6_void_ratio.png",
           ("fig7", "polar_onset.png"): "fig7_polar_onset.png", ("fig8", "polar_band.png"): "fig8_polar_band.png",
           ("fig8", "polar_onset.png"): "fig8_polar_onset.png", ("fig9", "rotation_profile.png"): "fig9_rotation.png"}
# what the paper states (MODEL.md section 8), per figure: marked where it gives numbers
PAPER_NOTE = {
    "fig2_curves.png": "paper: each curve has its minimum within 50–70° (grey band)",
    "fig3_curves.png": "paper states no numbers (higher confinement: later onset, lower minimum inclination)",
    "fig4_thickness.png": "paper: all but ν₀ = 0.41 decrease to a steady ≈ 3 diameters (dashed); γ < 0.4 (dotted)",
    "fig5_thickness.png": "paper: ≈ 10 diameters at R = 1 mm (star); γ < 0.4 (dotted)",
    "fig5_curves.png": "paper states no numbers (onset and inclination independent of particle size)",
    "fig6_void_ratio.png": "paper states no numbers (compaction, then dilation in the band); γ < 0.4 (dotted)",
    "fig7_polar_onset.png": "paper states no numbers (contacts lost ⊥ compression, four lobes of f_t)",
    "fig8_polar_band.png": "paper states no numbers (rotated from the compression direction, more contacts lost)",
    "fig8_polar_onset.png": "paper states no numbers (the onset state of the Fig. 8 scene)",
    "fig9_rotation.png": "paper: rotation width 4–6 diameters (grey lines at ±2, ±3)",
}


def figure_files(scene):
    """The committed figures of one scene, in order."""
    return [f for f, (s, _) in FIGURES.items() if s == scene]


def _runs(ctx, scene):
    s = ctx.scenes[scene] if ctx is not None else None
    return (s, s.runs()) if s is not None and s.ok else (s, [])


def _label(run):
    return run.get("label") or "the scene's run"


def _curves(ax, ctx, scene, _what):
    s, runs = _runs(ctx, scene)
    for i, r in enumerate(runs):  # colour by run: the same case has the same colour in both panels
        rows = s.rows(r, "bifurcation_curve")
        if not rows:
            continue
        th = [fnum(x["inclination_deg"]) for x in rows]
        g = [fnum(x["gamma"]) for x in rows]
        none = not any(v == v for v in g)  # no onset at any inclination: named, nothing drawn
        ax.plot(th, g, color="C%d" % i, label=_label(r) + (" (no onset)" if none else ""))
    if scene == "fig2":
        ax.axvspan(50, 70, color=PAPER, alpha=0.15, label="paper: minima in 50–70°")
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi + 0.3 * (hi - lo))  # room above the curves for the legend
    ax.set_xlabel("band inclination θ_B [deg]")
    ax.set_ylabel("onset shear strain γ = ε11 − ε22")


def _thickness(ax, ctx, scene, _what):
    s, runs = _runs(ctx, scene)
    for i, r in enumerate(runs):
        rows = s.rows(r, "band_evolution")
        if not rows:
            ax.plot([], [], color="C%d" % i, label=_label(r) + " (no band)")
            continue
        ax.plot([fnum(x["gamma"]) for x in rows], [fnum(x["thickness_diameters"]) for x in rows], color="C%d" % i,
                label=_label(r))
    if scene == "fig4":
        ax.axhline(3.0, color=PAPER, ls="--", label="paper: steady ≈ 3")
    if scene == "fig5":
        ax.plot([0.4], [10.0], marker="*", ms=12, color=PAPER, ls="none", label="paper: ≈ 10 at R = 1 mm")
    ax.axvline(0.4, color=PAPER, ls=":", label="paper's limit γ = 0.4")
    ax.set_yscale("log")
    from matplotlib.ticker import FixedLocator, ScalarFormatter
    ax.yaxis.set_major_locator(FixedLocator([0.1, 0.2, 0.5, 1, 2, 3, 5, 10, 20, 50, 100]))
    ax.yaxis.set_major_formatter(ScalarFormatter())
    ax.yaxis.set_minor_formatter(plt_null())
    ax.set_xlabel("band-centre shear strain γ")
    ax.set_ylabel("band thickness 2d_B [diameters]")


def plt_null():
    from matplotlib.ticker import NullFormatter
    return NullFormatter()


def _void_ratio(ax, ctx, scene, _what):
    s, runs = _runs(ctx, scene)
    for i, r in enumerate(runs):
        colour = "C%d" % (i % 10)
        path = s.rows(r, "homogeneous_path")
        band = s.rows(r, "band_evolution")
        if path:
            ax.plot([fnum(x["gamma"]) for x in path], [fnum(x["nu"]) for x in path], color=colour, label=_label(r))
        if band:
            ax.plot([fnum(x["gamma"]) for x in band], [fnum(x["nu_centre"]) for x in band], color=colour, ls="--")
    ax.axvline(0.4, color=PAPER, ls=":", label="paper's limit γ = 0.4")
    ax.set_xlabel("shear strain γ (solid: homogeneous path; dashed: band centre)")
    ax.set_ylabel("void ratio ν")


def _polar(ax, ctx, scene, what):
    s, runs = _runs(ctx, scene)
    if not runs:
        return
    r = runs[0]
    rows = s.rows(r, what)
    if not rows:
        return
    th = [math.radians(fnum(x["theta_deg"])) for x in rows]
    ax.plot(th, [fnum(x["fn_scaled"]) for x in rows], label="f_n / <f_n>")
    ax.plot(th, [abs(fnum(x["ft_scaled"])) for x in rows], label="|f_t| / <f_n>")
    lost = [t for t, x in zip(th, rows) if x["mode"] == "none"]
    if lost:
        top = max(fnum(x["fn_scaled"]) for x in rows)
        ax.plot(lost, [1.05 * top] * len(lost), ".", ms=2, color="k", label="directions without contact")


def _rotation(ax, ctx, scene, _what):
    s, runs = _runs(ctx, scene)
    for i, r in enumerate(runs):
        rows = s.rows(r, "profile")
        if not rows:
            continue
        y = [fnum(x["y_diameters"]) for x in rows]
        w = [fnum(x["omega"]) for x in rows]
        ax.plot([-v for v in reversed(y)] + y, list(reversed(w)) + w, color="C%d" % i, label=_label(r))  # ω even in y
    for x in (-3, -2, 2, 3):
        ax.axvline(x, color=PAPER, ls="--", lw=0.8, label="paper: width 4–6 diameters" if x == 3 else None)
    ax.set_xlim(-15, 15)
    ax.set_xlabel("distance across the band y [diameters]")
    ax.set_ylabel("accumulated rotation ω since onset [rad]")


DRAW = {"curves": _curves, "thickness": _thickness, "void_ratio": _void_ratio, "polar_onset": _polar,
        "polar_band": _polar, "rotation": _rotation}


def draw(literal, best, best_name):
    """Every figure of FIGURES into DEST: literal (a Ctx) left, best (a Ctx or None) right."""
    plt = pyplot()
    os.makedirs(DEST, exist_ok=True)
    written = []
    for name, (scene, what) in FIGURES.items():
        polar = what.startswith("polar")
        kw = {"subplot_kw": {"projection": "polar"}} if polar else {}
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.6), **kw)
        for ax, ctx, title in ((axes[0], literal, "literal reading"),
                               (axes[1], best, "reading `%s`" % best_name if best is not None else "(readings not run)")):
            DRAW[what](ax, ctx, scene, what)
            ax.set_title("%s, %s" % (scene.replace("fig", "Fig. "), title), fontsize=10, pad=20 if polar else 6)
            if not polar:
                ax.grid(True, which="both", alpha=0.3)
            handles, _ = ax.get_legend_handles_labels()
            if handles:
                if polar:
                    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(0.92, 1.08))
                else:
                    ax.legend(fontsize=7, loc="best")
        fig.text(0.5, 0.005, PAPER_NOTE[name], ha="center", fontsize=8, color="#555555")
        fig.tight_layout(rect=(0, 0.03, 1, 1))
        path = os.path.join(DEST, name)
        save(fig, path + ".tmp.png", DPI)
        os.replace(path + ".tmp.png", path)
        written.append(path)
    return written


VERDICT_COLOUR = {"agree": "#7fc97f", "partly": "#fdd86a", "disagree": "#f08080"}


def draw_verdicts(rows, claims, path):
    """The verdict matrix: one row per reading (name, [verdict per claim]), coloured cells."""
    plt = pyplot()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig, ax = plt.subplots(figsize=(1.6 + 0.95 * len(claims), 0.6 + 0.32 * len(rows)))
    ax.axis("off")
    text = [[v for v in verdicts] for _, verdicts in rows]
    colours = [[VERDICT_COLOUR.get(v, "#d9d9d9") for v in verdicts] for _, verdicts in rows]
    t = ax.table(cellText=text, cellColours=colours, rowLabels=[n for n, _ in rows], colLabels=claims,
                 loc="center", cellLoc="center")
    t.auto_set_font_size(False)
    t.set_fontsize(7)
    t.scale(1, 1.15)
    ax.set_title("verdict per claim (rows: the listed readings; grey: not evaluated)", fontsize=9)
    fig.savefig(path + ".tmp.png", dpi=DPI + 18, bbox_inches="tight")
    plt.close(fig)
    os.replace(path + ".tmp.png", path)
    return path

