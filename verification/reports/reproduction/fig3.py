"""The claim of Fig. 3 (MODEL.md §8)."""
from verification.reports.common import finite, fnum
from verification.reports.reproduction.markdown import deg, fmt, table
from verification.reports.reproduction.numerics import on_grid
from verification.reports.reproduction.outputs import col
from verification.reports.reproduction.verdicts import Claim, failed_claim


def claim_fig3(ctx):
    c = Claim("fig3", "Fig. 3 — three initial confinements; independence of particle size",
              "“In Fig. 3, bifurcation curves are shown for three initial confinement pressures (actually "
              "f_initial). [...] the higher initial normal force delays the onset of shear banding and decreases "
              "the minimum-strain shear band inclination angle. The onset and inclination angle are also predicted "
              "to be independent of particle size.”")
    s = ctx.scenes["fig3"]
    if not s.ok:
        return failed_claim(c, s.error)
    pts, rows = [], []
    for r in s.runs():
        o, p = r.get("onset", {}), r.get("parameters", {})
        fi, g, th = fnum(p.get("f_initial")), fnum(o.get("shear_strain")), fnum(o.get("inclination_deg"))
        pe = o.get("path_end", "")
        rows.append((r.get("label", ""), fmt(fi, 6), fmt(g, 5), deg(th), o.get("crossing", ""),
                     "γ = %s (%s)" % (fmt(fnum(o.get("path_gamma_end")), 5), pe)))
        pts.append((abs(fi), g, th))
    pts.sort()
    c.body.append("Project (`scenes/fig3.toml`, plot %s):" % ctx.link("fig3", "bifurcation_curves.png"))
    c.body.append("")
    c.body.append(table(["case", "f_initial (N)", "onset γ", "inclination", "crossing",
                         "homogeneous path searched up to (reason it ends)"], rows))
    gam = [p[1] for p in pts]
    ang = [p[2] for p in pts]
    c.criterion = ("with |f_initial| ascending, the onset γ increases strictly and the minimum-strain inclination "
                   "decreases strictly; across the particle radii of `scenes/fig5.toml` (same g, so f_initial ∝ R) the "
                   "onset γ differs by less than 10⁻⁶ and the inclination by less than 0.01°.")
    c.check("higher |f_initial| → later onset", all(finite(x) for x in gam) and all(b > a for a, b in zip(gam, gam[1:])))
    c.check("higher |f_initial| → smaller inclination", all(finite(x) for x in ang) and all(b < a for a, b in zip(ang, ang[1:])))
    s5 = ctx.scenes["fig5"]
    if s5.ok:
        size = [r for r in s5.runs() if r.get("value") is not None]
        gs = [fnum(r["onset"].get("shear_strain")) for r in size]
        ts = [fnum(r["onset"].get("inclination_deg")) for r in size]
        curves = [col(s5.rows(r, "bifurcation_curve") or [], "gamma") for r in size]
        dg5 = fnum(s5.summary.get("options", {}).get("path_dgamma"))
        dcurve = dclean = 0.0
        for cv in curves[1:]:
            for a, b in zip(curves[0], cv):
                if finite(a) and finite(b):
                    dcurve = max(dcurve, abs(a - b))
                    if not (on_grid(a, dg5) or on_grid(b, dg5)):
                        dclean = max(dclean, abs(a - b))
                elif finite(a) != finite(b):
                    dcurve = dclean = float("inf")
        ok_size = all(finite(x) for x in gs + ts) and (max(gs) - min(gs) < 1e-6) and (max(ts) - min(ts) < 0.01)
        c.body.append("")
        c.body.append("Particle size (`scenes/fig5.toml`, R = %s m at ν₀ = 0.25): onset γ spread %s, inclination spread "
                      "%s°, largest difference between the sampled curves %s, or %s without the unrefined curve points "
                      "listed under Observations (“unrefined bifurcation-curve points”) (plot %s)."
                      % (", ".join(fmt(fnum(r.get("value"))) for r in size), fmt(max(gs) - min(gs)),
                         fmt(max(ts) - min(ts)), fmt(dcurve), fmt(dclean), ctx.link("fig5", "bifurcation_curves.png")))
        c.check("onset and inclination independent of R", ok_size)
    else:
        c.check("onset and inclination independent of R (fig5 not available: %s)" % s5.error, None)
    c.decide()
    c.key_numbers = "; ".join("|f_i| %s N: γ %s at %s" % (fmt(p[0], 4), fmt(p[1], 3), deg(p[2], 1)) for p in pts)
    if pts:
        c.short = "γ %s → %s, θ %s → %s" % (fmt(pts[0][1], 3), fmt(pts[-1][1], 3), deg(pts[0][2], 1), deg(pts[-1][2], 1))
    return c
