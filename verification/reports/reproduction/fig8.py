"""The claim of Fig. 8 (MODEL.md §8)."""
from verification.reports.common import NAN, finite, fnum
from verification.reports.reproduction.markdown import deg, fmt, pct, table
from verification.reports.reproduction.numerics import Polar, circ_dist180, wrap180
from verification.reports.reproduction.verdicts import Claim, failed_claim


def claim_fig8(ctx):
    c = Claim("fig8", "Fig. 8 — contact forces and modes inside the band at γ = 0.4",
              "“within the shear band, it can be seen that the contact orientations and the normal contact force are "
              "predicted to rotate away from the direction of the applied vertical deformation, with even more "
              "contacts lost in a direction along the shear band. Furthermore, [...] non-sliding contact regions are "
              "predicted to be present”; the DEM pictures it cites show “contacts are maintained across the shear "
              "band and generally lost along the shear band”.")
    s = ctx.scenes["fig8"]
    if not s.ok:
        return failed_claim(c, s.error)
    r = s.runs()[0]
    ro, rb = s.rows(r, "polar_onset"), s.rows(r, "polar_band")
    if ro is None or rb is None:
        return failed_claim(c, "polar_onset/polar_band CSV missing in %s" % s.dir)
    chi = fnum(r["parameters"].get("chi"))
    O, B = Polar(ro, chi), Polar(rb, chi)
    thb = fnum(r.get("band", {}).get("inclination_deg"))
    nrm = (thb + 90.0) % 180.0
    gb = fnum(r.get("polar_band", {}).get("shear_strain"))
    po, pb = O.principal_fn(), B.principal_fn()
    co, cb = O.contact_centre(), B.contact_centre()
    (ao, fo), (ab, fb) = O.argmax_fn(), B.argmax_fn()
    newly = [i for i in range(B.n) if O.contact[i] and not B.contact[i]]
    gained = [i for i in range(B.n) if B.contact[i] and not O.contact[i]]
    near_band = [i for i in newly if circ_dist180(B.th[i], thb) < circ_dist180(B.th[i], nrm)]
    share = len(near_band) / len(newly) if newly else NAN
    ib = B.at(thb)
    rot = wrap180(pb - po)
    toward_normal = circ_dist180(pb, nrm) < circ_dist180(po, nrm)
    mo = abs(fnum(r.get("polar_onset", {}).get("mean_fn")))
    mb = abs(fnum(r.get("polar_band", {}).get("mean_fn")))
    c.body.append("Project (`scenes/fig8.toml`, band centre at γ = %s, plots %s and %s; band inclination θ_B = %s, so the "
                  "band direction is %s and the band normal %s; compression along X2 = 90°):"
                  % (fmt(gb, 4), ctx.link("fig8", "polar_band.png"), ctx.link("fig8", "polar_onset.png"), deg(thb),
                     deg(thb), deg(nrm)))
    c.body.append("")
    c.body.append(table(["quantity", "onset", "band, γ = %s" % fmt(gb, 3)], [
        ("principal axis of Σ|f_n| n⊗n (mod 180°)", deg(po), deg(pb)),
        ("centre of the contact arc (mod 180°)", deg(co), deg(cb)),
        ("direction of the largest |f_n| (mod 180°)", deg(ao), deg(ab)),
        ("largest |f_n| (N); mean ⟨f_n⟩ (N)", "%s; %s" % (fmt(fo, 5), fmt(mo, 5)), "%s; %s" % (fmt(fb, 5), fmt(mb, 5))),
        ("fraction of directions without contact", pct(O.lost_fraction()), pct(B.lost_fraction())),
        ("no-contact arcs (centre, width)", "; ".join("%s, %s" % (deg(a), deg(w)) for a, w in O.arcs([not x for x in O.contact])),
         "; ".join("%s, %s" % (deg(a), deg(w)) for a, w in B.arcs([not x for x in B.contact]))),
        ("mode and f_n/⟨f_n⟩ along the band direction θ_B", "%s, %s" % (O.mode[O.at(thb)], fmt(O.fns[O.at(thb)], 3)),
         "%s, %s" % (B.mode[ib], fmt(B.fns[ib], 3))),
        ("direction fractions none / stick / slide+ / slide−",
         " / ".join(pct(O.fraction(m)) for m in ("none", "stick", "slide+", "slide-")),
         " / ".join(pct(B.fraction(m)) for m in ("none", "stick", "slide+", "slide-"))),
    ]))
    c.body.append("")
    c.body.append("Rotation of the principal axis of the normal-force distribution from onset to γ = %s: %s (positive = "
                  "anticlockwise); directions that lost their contact since onset: %s of the circle, of which %s are "
                  "closer (mod 180°) to the band direction than to the band normal; directions that gained a contact: %d."
                  % (fmt(gb, 3), deg(rot), pct(len(newly) / B.n), pct(share), len(gained)))
    c.criterion = ("the principal axis of the normal-force distribution turns by at least 1° from its onset direction, "
                   "towards the band normal (contacts kept across the band); more directions are without contact than "
                   "at onset; more than half of the newly lost directions are closer to the band direction than to the "
                   "band normal (lost along the band); some directions are non-sliding (stick).")
    c.check("normal force rotated away from the compression (|Δ| = %s ≥ 1°), towards the band normal" % deg(abs(rot)),
            abs(rot) >= 1.0 and toward_normal)
    c.check("more contacts lost than at onset", B.lost_fraction() > O.lost_fraction())
    c.check("newly lost contacts mostly along the band (%s)" % pct(share), finite(share) and share > 0.5)
    c.check("non-sliding contacts present in the band", B.fraction("stick") > 0)
    c.decide()
    c.key_numbers = "f_n axis %s → %s (Δ %s); lost %s → %s; %s of new losses nearer the band direction" % (
        deg(po, 1), deg(pb, 1), deg(rot, 1), pct(O.lost_fraction()), pct(B.lost_fraction()), pct(share))
    return c
