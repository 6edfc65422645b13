"""The claim of Fig. 7 (MODEL.md §8)."""
from verification.reports.common import NAN, finite, fnum
from verification.reports.reproduction.markdown import deg, fmt, pct, table
from verification.reports.reproduction.numerics import Polar, circ_dist180
from verification.reports.reproduction.verdicts import Claim, failed_claim


def claim_fig7(ctx):
    c = Claim("fig7", "Fig. 7 — contact forces and modes at onset (ν₀ = 0.25)",
              "Fig. 7 shows f_n and f_t at the onset of banding, both scaled by the current average normal contact "
              "force, and the contact modes; “the predicted contact distributions have no contacts in the direction "
              "perpendicular to the applied compression”, with “the normal contact force being a maximum in the "
              "direction of the applied compression”, and (the DEM studies it agrees with) “the tangential contact "
              "force is seen to contain four lobes with a minimum tangential contact force in directions both "
              "parallel and perpendicular to the applied normal compression.”")
    s = ctx.scenes["fig7"]
    if not s.ok:
        return failed_claim(c, s.error)
    r = s.runs()[0]
    rows = s.rows(r, "polar_onset")
    if rows is None:
        return failed_claim(c, "no polar_onset CSV in %s" % s.dir)
    P = Polar(rows, fnum(r["parameters"].get("chi")))
    gaps = P.arcs([not x for x in P.contact])
    gap_off = max((circ_dist180(g[0], 0.0) for g in gaps), default=NAN)
    i90 = P.at(90.0)
    th_max, fmax = P.argmax_fn()
    lobes = P.ft_lobes()
    sc = P.ft_sign_changes()
    ftmax = max(abs(v) for v in P.ft)
    ft90 = abs(P.ft[i90]) / ftmax if ftmax > 0 else NAN
    pol = r.get("polar_onset", {})
    c.body.append("Project (`scenes/fig7.toml`, plot %s; %d directions; compression along X2 = 90°):"
                  % (ctx.link("fig7", "polar_onset.png"), P.n))
    c.body.append("")
    c.body.append(table(["quantity", "value"], [
        ("onset γ, inclination", "%s, %s" % (fmt(fnum(r["onset"].get("shear_strain")), 5), deg(fnum(r["onset"].get("inclination_deg"))))),
        ("mean normal force of the contacting directions ⟨f_n⟩", "%s N" % fmt(fnum(pol.get("mean_fn")), 5)),
        ("fraction of directions without contact (contacts lost)", pct(P.lost_fraction())),
        ("no-contact arcs (centre, width)", "; ".join("%s, %s" % (deg(a), deg(w)) for a, w in gaps) or "none"),
        ("largest distance of a no-contact arc centre from X1 (0°/180°); their angle to X2", "%s; %s" % (
            deg(gap_off), deg(90.0 - gap_off) if finite(gap_off) else "—")),
        ("contact mode at 90° (X2)", P.mode[i90]),
        ("direction of the largest |f_n| (mod 180°), f_n/⟨f_n⟩ there", "%s, %s" % (deg(th_max), fmt(fmax / abs(fnum(pol.get("mean_fn"))), 4))),
        ("principal axis of Σ|f_n| n⊗n (mod 180°)", deg(P.principal_fn())),
        ("local maxima of |f_t| around the circle (lobes)", str(lobes)),
        ("sign changes of f_t around the circle (zeros skipped)", str(sc)),
        ("|f_t| at 90° / max |f_t|; largest |f_t|/|⟨f_n⟩|", "%s; %s" % (fmt(ft90, 3), fmt(ftmax / abs(fnum(pol.get("mean_fn"))), 4))),
        ("direction fractions none / stick / slide+ / slide−", " / ".join(pct(P.fraction(m)) for m in ("none", "stick", "slide+", "slide-"))),
    ]))
    c.criterion = ("every no-contact arc is centred within 2° of X1 (perpendicular to the compression) and X2 is in "
                   "contact; the largest |f_n| is within 2° of X2; |f_t| has exactly four local maxima around the "
                   "circle; |f_t| at X2 is at most 5 % of its maximum (at X1 it is zero: no contact).")
    c.check("contacts lost perpendicular to the compression", bool(gaps) and gap_off <= 2.0 and P.contact[i90])
    c.check("f_n largest along the compression", circ_dist180(th_max, 90.0) <= 2.0)
    c.check("f_t has four lobes (project: %d)" % lobes, lobes == 4)
    c.check("f_t minimal parallel and perpendicular to the compression", finite(ft90) and ft90 <= 0.05 and not P.contact[P.at(0.0)])
    c.decide()
    c.key_numbers = "lost %s of directions, gaps centred %s from X1; f_n max at %s; %d f_t lobes" % (
        pct(P.lost_fraction()), deg(gap_off, 1), deg(th_max, 1), lobes)
    return c
