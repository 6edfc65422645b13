"""The claim of Fig. 6 (MODEL.md §8)."""
from verification.reports.common import NAN, finite, fnum
from verification.reports.reproduction.markdown import fmt, table, yesno
from verification.reports.reproduction.numerics import interp
from verification.reports.reproduction.outputs import col
from verification.reports.reproduction.verdicts import Claim, failed_claim


def claim_fig6(ctx):
    c = Claim("fig6", "Fig. 6 — void ratio: compaction before banding, dilation inside the band",
              "“In Fig. 6 the change in void ratio prior to shear banding and within a shear band can be seen for the "
              "four initial void ratios [...] As expected, prior to shear band formation there is compression and "
              "then within the shear band there is dilation [...] there is also some indication of a final critical, "
              "or steady state, void ratio”.")
    s = ctx.scenes["fig6"]
    if not s.ok:
        return failed_claim(c, s.error)
    rows, key = [], []
    for r in s.runs():
        nu0 = fnum(r.get("value"))
        o, b = r.get("onset", {}), r.get("band", {})
        hp = s.rows(r, "homogeneous_path") or []
        nus = col(hp, "nu")
        gams = col(hp, "gamma")
        mono = all(b2 <= a2 + 1e-12 for a2, b2 in zip(nus, nus[1:])) if nus else False
        ev = s.rows(r, "band_evolution")
        nu_on = fnum(o.get("nu"))
        if ev:
            ne = col(ev, "nu_centre")
            ge = col(ev, "gamma")
            fin = [(g, n) for g, n in zip(ge, ne) if finite(g) and finite(n)]
            g_end, nu_end = fin[-1]
            first = (fin[min(len(fin) - 1, 10)][1] - fin[0][1]) / (fin[min(len(fin) - 1, 10)][0] - fin[0][0])
            back = interp([f[0] for f in fin], [f[1] for f in fin], g_end - 0.05)
            last = (nu_end - back) / 0.05 if finite(back) else NAN
            compaction = finite(nu_on) and nu_on < nu0
            dilation = nu_end > nu_on
            rows.append((fmt(nu0), yesno(mono), fmt(nu_on, 4), fmt(fnum(o.get("shear_strain")), 4), fmt(nu_end, 4),
                         fmt(g_end, 4), fmt(nu_end - nu_on, 3), fmt(first, 3), fmt(last, 3), b.get("status", "")))
            c.check("ν₀ = %s: compaction before onset (ν %s → %s)" % (fmt(nu0), fmt(nu0), fmt(nu_on, 4)), compaction)
            c.check("ν₀ = %s: dilation at the band centre (ν %s → %s)" % (fmt(nu0), fmt(nu_on, 4), fmt(nu_end, 4)), dilation)
            key.append("ν₀ %s: %s → %s → %s" % (fmt(nu0), fmt(nu0), fmt(nu_on, 3), fmt(nu_end, 3)))
        else:
            end = gams[-1] if gams else NAN
            rows.append((fmt(nu0), yesno(mono), "no onset", "—", "—", "—", "—", "—", "—",
                         "path ends at γ = %s with ν = %s: %s" % (fmt(end, 5), fmt(nus[-1] if nus else NAN, 5),
                                                                   o.get("path_end", ""))))
            c.check("ν₀ = %s: compaction along the homogeneous path (ν %s → %s, no onset)" % (
                fmt(nu0), fmt(nu0), fmt(nus[-1] if nus else NAN, 4)), mono and bool(nus) and nus[-1] < nu0)
            c.check("ν₀ = %s: dilation in a band (no band: the path reaches the void-ratio limit of (3.23))" % fmt(nu0), None)
            key.append("ν₀ %s: %s → %s, no band" % (fmt(nu0), fmt(nu0), fmt(nus[-1] if nus else NAN, 3)))
    c.body.append("Project (`scenes/fig6.toml`, plot %s; homogeneous path before onset, band centre after):"
                  % ctx.link("fig6", "void_ratio.png"))
    c.body.append("")
    c.body.append(table(["ν₀", "ν non-increasing on the homogeneous path", "ν at onset", "onset γ",
                         "ν at the band centre, end", "end γ", "dilation Δν in the band", "dν/dγ just after onset",
                         "dν/dγ over the last 0.05", "band status / note"], rows))
    c.body.append("")
    c.body.append("A levelling-off of dν/dγ would indicate the steady-state void ratio the paper mentions (not part of "
                  "the verdict; compare the two slope columns).")
    c.criterion = ("for every ν₀: the void ratio at onset is below ν₀ (compaction) and the band-centre void ratio at the "
                   "end of the band evolution is above the onset value (dilation).")
    c.decide()
    c.key_numbers = "; ".join(key)
    return c
