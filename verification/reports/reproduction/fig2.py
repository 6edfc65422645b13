"""The claim of Fig. 2 (MODEL.md §8)."""
from verification.reports.common import finite, fnum
from verification.reports.reproduction.markdown import deg, fmt, table, yesno
from verification.reports.reproduction.numerics import curve_minimum
from verification.reports.reproduction.verdicts import Claim, failed_claim


def claim_fig2(ctx):
    c = Claim("fig2", "Fig. 2 — bifurcation curves for four initial void ratios",
              "“Fig. 2 displays four bifurcation curves, showing the minimum shear strain ε11–ε22 at which a "
              "shear band could potentially form at various shear band inclinations. [...] the current "
              "constitutive equation predicts a minimum strain within each bifurcation curve. Furthermore, this "
              "minimum strain corresponds to a shear band inclination angle that is within the expected or "
              "observed shear band inclinations of 50–70°. Secondly, the void ratio is predicted to affect both "
              "the onset and inclination angle of the shear band, with denser granular materials having a "
              "delayed onset and a slightly larger inclination angle.” (ν₀ = 0.18, 0.25, 0.33, 0.41)")
    s = ctx.scenes["fig2"]
    if not s.ok:
        return failed_claim(c, s.error)
    rows, produced, missing = [], [], []
    for r in s.runs():
        o = r.get("onset", {})
        cr = s.rows(r, "bifurcation_curve") or []
        th_s, g_s, _, nfin, interior = curve_minimum(cr)
        g, th = fnum(o.get("shear_strain")), fnum(o.get("inclination_deg"))
        note = ""
        if not finite(g):
            note = "no onset up to γ = %s: %s" % (fmt(fnum(o.get("path_gamma_end"))), o.get("path_end", ""))
            missing.append(r)
        else:
            produced.append((fnum(r.get("value")), g, th, interior))
        rows.append((fmt(fnum(r.get("value"))), fmt(g, 5), deg(th), o.get("crossing", ""),
                     "%d of %d" % (nfin, len(cr)), fmt(g_s, 5), yesno(interior) if finite(g) else "—",
                     (yesno(50 <= th <= 70) if finite(th) else "—"), note))
    op = s.summary.get("options", {})
    c.body.append("Project (`scenes/fig2.toml`, plot %s; each crossing is refined to %s in γ, the minimum to %s° in "
                  "inclination; the curve is sampled every %s°):"
                  % (ctx.link("fig2", "bifurcation_curves.png"), fmt(fnum(op.get("onset_tol"))),
                     fmt(fnum(op.get("inclination_tol_deg"))), fmt(fnum(op.get("scan_step_deg")))))
    c.body.append("")
    c.body.append(table(["ν₀", "onset γ (curve minimum)", "inclination at the minimum", "crossing",
                         "inclinations with a crossing", "sampled minimum γ", "interior minimum", "in 50–70°",
                         "note"], rows))
    produced.sort()
    gam = [p[1] for p in produced]
    ang = [p[2] for p in produced]
    c.body.append("")
    if len(produced) >= 2:
        c.body.append("Trend with density over the ν₀ that have an onset (ν₀ ascending = looser): onset γ %s, "
                      "inclination %s." % (" → ".join(fmt(x, 4) for x in gam), " → ".join(deg(x) for x in ang)))
    c.criterion = ("each of the four ν₀ has a curve with an interior minimum (the minimum is neither end of the range "
                   "of inclinations that have a crossing, and both ends are higher) at an inclination in [50°, 70°]; "
                   "the onset γ at the minimum decreases strictly with ν₀ (denser → later onset); the inclination at "
                   "the minimum decreases strictly with ν₀ (denser → larger angle).")
    c.check("every ν₀ with an onset has an interior minimum", all(p[3] for p in produced) if produced else False)
    c.check("every minimum lies in 50–70°", all(50 <= p[2] <= 70 for p in produced) if produced else False)
    c.check("denser → later onset (γ strictly decreasing with ν₀)",
            all(b < a for a, b in zip(gam, gam[1:])) if len(gam) >= 2 else None)
    c.check("denser → larger inclination (strictly decreasing with ν₀)",
            all(b < a for a, b in zip(ang, ang[1:])) if len(ang) >= 2 else None)
    if missing:
        c.check("all four curves produced (missing: %s)" % ", ".join("ν₀ = %s" % fmt(fnum(r.get("value"))) for r in missing), None)
        c.body.append("")
        c.body.append("Not produced: " + "; ".join(
            "ν₀ = %s: the homogeneous path ends at γ = %s before any inclination bifurcates (%s), so this curve "
            "has no crossing and no minimum." % (fmt(fnum(r.get("value"))), fmt(fnum(r["onset"].get("path_gamma_end"))),
                                                r["onset"].get("path_end", "")) for r in missing))
    c.decide()
    c.key_numbers = "; ".join("ν₀ %s: γ %s at %s" % (fmt(p[0]), fmt(p[1], 3), deg(p[2], 1)) for p in produced)
    c.short = "%d/%d onsets" % (len(produced), len(produced) + len(missing))
    if produced:
        c.short += ", θ %s–%s" % (deg(min(p[2] for p in produced), 1), deg(max(p[2] for p in produced), 1))
    if missing:
        c.key_numbers += "; " + ", ".join("ν₀ %s: no onset" % fmt(fnum(r.get("value"))) for r in missing)
    return c
