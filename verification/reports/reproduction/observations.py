"""Observations: numbers worth a second look, computed, without a verdict."""
import math
import os

from verification.reports.common import NAN, finite, fnum, read_csv
from verification.reports.reproduction.markdown import deg, fmt, pct
from verification.reports.reproduction.numerics import band_stats, curve_minimum, on_grid
from verification.reports.reproduction.outputs import SCENES, col


def observations(ctx):
    out = ["## Observations (computed; not verdicts)", ""]
    items = []
    # 1. crossing type at onset and the first band step
    kinds = {}
    for n in SCENES:
        s = ctx.scenes[n]
        for r in s.runs():
            cr = r.get("onset", {}).get("crossing")
            if cr and cr != "none":
                kinds.setdefault(cr, []).append("%s %s" % (n, r.get("label") or ""))
    if kinds:
        items.append("Onset crossing type (SHEARBAND.md §4): " + "; ".join(
            "**%s** in %d case(s)" % (k, len(v)) for k, v in sorted(kinds.items())) +
            ". At a det M0 crossing β → 0 at the onset itself; the first band step is taken with the β of its end "
            "state (SHEARBAND.md §5 as implemented, issue 10 item 5), so its band is finite (the first row of every "
            "band_evolution CSV gives it).")
    s9 = ctx.scenes["fig9"]
    if s9.ok:
        r = s9.runs()[0]
        pr = s9.rows(r, "profile")
        if pr:
            nu = col(pr, "nu")
            nu_on = fnum(r.get("onset", {}).get("nu"))
            w_far, dnu_far = col(pr, "omega")[-1], nu[-1] - nu_on
            items.append("Fig. 9 profile far from the band (y = %s diameters): ω = %s rad and ν − ν_onset = %s: %s"
                         % (fmt(col(pr, "y_diameters")[-1]), fmt(w_far, 4), fmt(dnu_far, 3),
                            "the material outside the band stays at the onset state (rigid), as SHEARBAND.md §5 has it."
                            if w_far == 0 and dnu_far == 0 else
                            "the material outside the band is not exactly rigid after onset."))
    # moment balance of the procedure (SHEARBAND.md §5, last bullet)
    res = []
    for n in ("fig4", "fig5"):
        for r in ctx.scenes[n].runs():
            b = r.get("band", {})
            if finite(fnum(b.get("moment_residual_max"))):
                res.append("%s %s: max %s at γ %s, %s at the end (γ %s)" % (
                    n, r.get("label") or "", pct(fnum(b.get("moment_residual_max")), 3),
                    fmt(fnum(b.get("moment_residual_max_at_gamma")), 3), pct(fnum(b.get("moment_residual_final")), 3),
                    fmt(fnum(b.get("final_shear_strain")), 3)))
    if res:
        items.append("Moment balance of the band procedure (SHEARBAND.md §5, last bullet: the largest |μ_y′ + σ_yx − "
                     "σ_xy| over the band relative to the largest |σ_yx − σ_xy|, column moment_residual of "
                     "band_evolution.csv): " + "; ".join(res) + ". The procedure applies the centre's tangent across "
                     "the band, so the accumulated state off the centre is not in moment equilibrium by this much; "
                     "LAYER.md solves the band without it.")
    # 2. sub-diameter thickness
    thin = []
    for n in ("fig4", "fig5"):
        s = ctx.scenes[n]
        for r in s.runs():
            ev = s.rows(r, "band_evolution")
            st = band_stats(ev) if ev else None
            if st and st["t_min"] < 1.0:
                g_at = next((fnum(x["gamma"]) for x in ev if fnum(x["thickness_diameters"]) < 1.0), NAN)
                thin.append("%s %s: min %s diameters (below 1 from γ = %s; status %s)" % (
                    n, r.get("label", ""), fmt(st["t_min"], 3), fmt(g_at, 4), r.get("band", {}).get("status", "")))
            if st and st["nan_rows"]:
                thin.append("%s %s: %d final row(s) with thickness NaN (β² ≤ 0: %s)" % (
                    n, r.get("label", ""), st["nan_rows"], r.get("band", {}).get("message", "")))
    if thin:
        items.append("Band thinner than one particle diameter (a continuum band narrower than a grain; in the arrested "
                     "cases β grows without bound in the last steps, as it does when det A → 0, before β² turns "
                     "negative): " + "; ".join(thin) + ".")
    # 3. tensile principal stress at the band centre
    tens = []
    s4 = ctx.scenes["fig4"]
    for r in s4.runs():
        ev = s4.rows(r, "band_evolution")
        if not ev:
            continue
        last = [x for x in ev if finite(fnum(x.get("sigma11")))][-1]
        s11, s12, s21, s22 = (fnum(last[k]) for k in ("sigma11", "sigma12", "sigma21", "sigma22"))
        sm = 0.5 * (s12 + s21)
        mean, rad = 0.5 * (s11 + s22), math.hypot(0.5 * (s11 - s22), sm)
        first = next((fnum(x["gamma"]) for x in ev if fnum(x["sigma11"]) > 0), NAN)
        if mean + rad > 0:
            tens.append("%s: σ11 = %s N/m, σ22 = %s N/m, σ12 = %s N/m, σ21 = %s N/m at γ = %s; largest principal value "
                        "of the symmetric part %s N/m (σ11 > 0 from γ = %s)" % (r.get("label", ""), fmt(s11, 4), fmt(s22, 4),
                                                                         fmt(s12, 4), fmt(s21, 4), fmt(fnum(last["gamma"]), 4),
                                                                         fmt(mean + rad, 4), fmt(first, 4)))
    if tens:
        items.append("Physically suspicious (tension positive): the band-centre stress of Fig. 4 becomes tensile in one "
                     "principal direction of its symmetric part, although the contacts are cohesionless (f_n ≤ 0, "
                     "|f_t| ≤ μ|f_n|). In σ11 = ∫(f_n cos²θ − f_t sinθ cosθ)Φ dθ/(πR(1+ν)) the first term is ≤ 0, so "
                     "the tension comes from the tangential forces, with no contacts left near X1: "
                     + "; ".join(tens) + ".")
    # 4. consistency of sweep_minima.csv, summary.json and the sampled curves
    bad = []
    for n in ("fig2", "fig3", "fig5"):
        s = ctx.scenes[n]
        if not s.ok:
            continue
        mp = os.path.join(s.dir, s.summary.get("sweep", {}).get("minima_file") or "sweep_minima.csv")
        mins = read_csv(mp) if os.path.exists(mp) else []
        for r, mrow in zip(s.runs(), mins):
            g = fnum(r["onset"].get("shear_strain"))
            gm = fnum(mrow.get("gamma"))
            _, gs, _, _, _ = curve_minimum(s.rows(r, "bifurcation_curve") or [])
            if finite(g) != finite(gm) or (finite(g) and (abs(g - gm) > 1e-12 or g > gs + 1e-9)):
                bad.append("%s %s: summary %s, sweep_minima %s, sampled curve minimum %s" % (n, r.get("label"), fmt(g, 6),
                                                                                            fmt(gm, 6), fmt(gs, 6)))
    items.append("Cross-check of `summary.json` onset, `sweep_minima.csv` and the sampled curve minimum (the refined "
                 "minimum must equal the former and not exceed the latter): " +
                 ("consistent in every sweep case." if not bad else "**inconsistent**: " + "; ".join(bad) + "."))
    # 5. curve points left on the path grid (not refined to onset_tol)
    flagged, total = [], 0
    for n in SCENES:
        s = ctx.scenes[n]
        if not s.ok:
            continue
        dg = fnum(s.summary.get("options", {}).get("path_dgamma"))
        tol = fnum(s.summary.get("options", {}).get("onset_tol"))
        for r in s.runs():
            cv = s.rows(r, "bifurcation_curve")
            if not cv:
                continue
            for row in cv:
                g = fnum(row.get("gamma"))
                if finite(g):
                    total += 1
                    if on_grid(g, dg):
                        flagged.append((n, r.get("label") or "", fnum(row.get("inclination_deg")), g, dg, tol))
    if flagged:
        spread = []
        s5 = ctx.scenes["fig5"]
        if s5.ok:  # the R cases of fig5 have identical curves in exact arithmetic (Fig. 3 claim)
            size = [r for r in s5.runs() if r.get("value") is not None]
            curves = [{fnum(x["inclination_deg"]): fnum(x["gamma"]) for x in (s5.rows(r, "bifurcation_curve") or [])}
                      for r in size]
            for n, lab, th, g, dg, tol in flagged:
                if n != "fig5":
                    continue
                vals = [c.get(th, NAN) for c in curves]
                other = [v for v in vals if finite(v) and not on_grid(v, dg)]
                if other:
                    spread.append("%s at %s: %s against %s in the other radii" % (lab, deg(th), fmt(g, 6),
                                                                             fmt(other[0], 8)))
        items.append("**Bug suspicion — unrefined bifurcation-curve points.** SHEARBAND.md §4 asks for every crossing "
                     "located to a tolerance (onset_tol = %s), not to the path step; %d of %d curve points are exactly "
                     "a point k·path_dgamma of the bracketing grid, i.e. the upper end of the bracket was returned "
                     "without refinement (an error of up to path_dgamma = %s): %s. Evidence from the radii of Fig. 5, "
                     "whose curves must coincide: %s. The curve minima (onsets) are not affected."
                     % (fmt(flagged[0][5]), len(flagged), total, fmt(flagged[0][4]),
                        "; ".join("%s %s %s γ = %s" % (n, lab, deg(th), fmt(g, 6)) for n, lab, th, g, _, _ in flagged),
                        "; ".join(spread) if spread else "none available"))
    else:
        items.append("Every bifurcation-curve point is off the path grid (refined), %d points checked." % total)
    out += ["%d. %s" % (i + 1, t) for i, t in enumerate(items)]
    out.append("")
    return out
