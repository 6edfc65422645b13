"""The claim of Fig. 9 (MODEL.md §8)."""
from verification.reports.common import NAN, finite, fnum
from verification.reports.reproduction.markdown import fmt, pct, table, yesno
from verification.reports.reproduction.numerics import band_stats, profile_width
from verification.reports.reproduction.outputs import col
from verification.reports.reproduction.verdicts import Claim, failed_claim


def claim_fig9(ctx):
    c = Claim("fig9", "Fig. 9 — accumulated particle rotation across the band",
              "“The total rotation [...] refers to the net accumulation of rotation ω since the onset of shear "
              "banding [...] up until the final strain, which is 40% in this figure. [...] the rotations are "
              "predicted to be unidirectional [...] The shear band thickness determined from the accumulated "
              "rotations is approximately twice the width, or 4–6 particle diameters, as those determined from the "
              "instantaneous shear band thickness shown in Fig. 4.” (and: “the shear band thickness at a shear "
              "strain of 0.4 is only 2–3 particle diameters”)")
    s = ctx.scenes["fig9"]
    if not s.ok:
        return failed_claim(c, s.error)
    r = s.runs()[0]
    pr = s.rows(r, "profile")
    ev = s.rows(r, "band_evolution")
    if pr is None or ev is None:
        return failed_claim(c, "profile/band_evolution CSV missing in %s" % s.dir)
    y = col(pr, "y_diameters")
    w = col(pr, "omega")
    a = [abs(v) for v in w]
    m = max(a)
    pos = sum(1 for v in w if v > 1e-12 * m)
    neg = sum(1 for v in w if v < -1e-12 * m)
    unidirectional = pos == 0 or neg == 0
    incr = max((a[i + 1] - a[i] for i in range(len(a) - 1)), default=0.0)
    monotone = incr <= 1e-9 * m
    st = band_stats(ev)
    t_inst = st["t_end"] if st else NAN
    widths = {f: profile_width(y, w, f) for f in (0.5, 0.1, 0.05)}
    w10 = widths[0.1]
    ratio = w10 / t_inst if finite(w10) and finite(t_inst) and t_inst > 0 else NAN
    plateau = a[-1] / m if m > 0 else NAN
    ext = fnum(s.summary.get("options", {}).get("profile_extent_diameters"))
    wide_steps = sum(1 for t in col(ev, "thickness_diameters") if finite(t) and t / 2.0 >= ext)
    c.body.append("Project (`scenes/fig9.toml`, plot %s; profile on y ∈ [0, %s] diameters, %d points, at γ = %s):"
                  % (ctx.link("fig9", "rotation_profile.png"), fmt(ext), len(y), fmt(st["gamma_end"] if st else NAN, 4)))
    c.body.append("")
    c.body.append(table(["quantity", "value"], [
        ("largest |ω| (rad), at y =", "%s, %s diameters" % (fmt(m, 4), fmt(y[a.index(m)], 3))),
        ("grid points with ω > 0 / ω < 0", "%d / %d" % (pos, neg)),
        ("|ω| non-increasing from the centre outwards", yesno(monotone)),
        ("full width where |ω| ≥ 50 % / 10 % / 5 % of its maximum (diameters)",
         " / ".join(fmt(widths[f], 3) for f in (0.5, 0.1, 0.05))),
        ("instantaneous thickness 2d_B at the end (band_evolution, diameters)", fmt(t_inst, 3)),
        ("ratio: 10 %-width of ω / instantaneous thickness", fmt(ratio, 3)),
        ("|ω| at the grid edge / max |ω|", pct(plateau)),
    ]))
    c.body.append("")
    c.body.append("Measure: the rotation-implied thickness is the full width 2y over which the accumulated |ω| is at "
                  "least 10 % of its maximum (linear interpolation between grid points); the instantaneous thickness "
                  "is the last 2d_B = π/β of the band evolution.")
    if wide_steps:
        c.body.append("")
        c.body.append("Note: in %d band step(s) (the first after onset, where β → 0 at a det M0 crossing) the band "
                      "half-width d_B exceeded the grid extent, so every grid point received rotation; this is the "
                      "uniform floor of %s of the maximum seen at the grid edge." % (wide_steps, pct(plateau)))
    c.criterion = ("the accumulated ω has one sign on the whole profile (unidirectional); the rotation-implied thickness "
                   "is in [4, 6] diameters; it is 1.5–2.5 times the instantaneous thickness (≈ twice).")
    c.check("rotations unidirectional", unidirectional)
    c.check("rotation-implied thickness 4–6 diameters (project: %s)" % fmt(w10, 3), finite(w10) and 4 <= w10 <= 6)
    c.check("≈ twice the instantaneous thickness (project: %s×)" % fmt(ratio, 3), finite(ratio) and 1.5 <= ratio <= 2.5)
    c.decide()
    c.key_numbers = "unidirectional: %s; ω width (10 %%) %s diam. vs instantaneous %s (×%s)" % (
        "yes" if unidirectional else "no", fmt(w10, 3), fmt(t_inst, 3), fmt(ratio, 3))
    c.short = "ω width %s diam. (×%s)" % (fmt(w10, 3), fmt(ratio, 3))
    return c
