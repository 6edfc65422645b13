"""The claim of Fig. 5 (MODEL.md §8)."""
import math

from verification.reports.common import NAN, finite, fnum
from verification.reports.reproduction.markdown import fmt, pct, table
from verification.reports.reproduction.numerics import band_stats
from verification.reports.reproduction.outputs import GAMMA_LIMIT
from verification.reports.reproduction.verdicts import Claim, failed_claim


def claim_fig5(ctx):
    c = Claim("fig5", "Fig. 5 — particle-size dependence of the scaled thickness",
              "“Fig. 5 shows the particle size dependency for the void ratio 0.25 [...] the constitutive model predicts "
              "the scaled shear band widths to increase with decreasing particle size, with a shear band thickness of "
              "approximately 10 particle diameters for a particle size of 1 mm. In the current model this particle "
              "size dependency originates from the contact moments i.e. terms involving k_no slid + R²k_t. Therefore, "
              "a zero rolling resistance k_no slid = 0 is the limiting case of an increasing particle size.”")
    s = ctx.scenes["fig5"]
    if not s.ok:
        return failed_claim(c, s.error)
    size, extra, rows = [], [], []
    for r in s.runs():
        p, b = r.get("parameters", {}), r.get("band", {})
        ev = s.rows(r, "band_evolution")
        st = band_stats(ev) if ev else None
        R = fnum(p.get("R"))
        t04 = st["t_at"](GAMMA_LIMIT) if st else NAN
        rows.append((r.get("label", ""), fmt(R), fmt(fnum(p.get("k_ns"))), fmt(fnum(p.get("k_s"))), b.get("status", ""),
                     fmt(st["t_at"](0.25), 3) if st else "—", fmt(t04, 3), fmt(t04 * 2 * R * 1000, 3) if finite(t04) else "—",
                     pct(st["rel_last"]) if st else "—"))
        (size if r.get("value") is not None else extra).append((R, t04, r))
    c.body.append("Project (`scenes/fig5.toml`, plot %s):" % ctx.link("fig5", "band_thickness.png"))
    c.body.append("")
    c.body.append(table(["case", "R (m)", "k_ns", "k_s", "band status", "thickness at γ = 0.25 (diam.)",
                         "thickness at γ = 0.4 (diam.)", "thickness at γ = 0.4 (mm)",
                         "relative change over the last 0.05"], rows))
    size.sort()
    ts = [t for _, t, _ in size]
    # dimensional analysis: (thickness/2R)^2 = A + B / R^2 when g is fixed (C, sigma ∝ k_n; F ∝ k + R^2 k_t)
    xs = [1.0 / (R * R) for R, t, _ in size if finite(t)]
    ys = [t * t for _, t, _ in size if finite(t)]
    A = B = NAN
    resid = NAN
    if len(xs) >= 2:
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        sxx = sum((x - mx) ** 2 for x in xs)
        B = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
        A = my - B * mx
        resid = max(abs(A + B * x - y) / y for x, y in zip(xs, ys))
    c.body.append("")
    if finite(A):
        c.body.append("Least-squares fit of (thickness/2R)² = A + B/R² over the radii at γ = 0.4 (the form dimensional "
                      "analysis gives at fixed g: stress and C scale with k_n, the couple-stress tangent with "
                      "k + R²k_t): A = %s, B = %s m², largest relative residual %s; the large-particle limit R → ∞ is "
                      "then √A = %s diameters." % (fmt(A), fmt(B), pct(resid), fmt(math.sqrt(A), 3) if A > 0 else "—"))
    mono = all(finite(t) for t in ts) and all(b < a for a, b in zip(ts, ts[1:]))
    c.criterion = ("the thickness at γ = 0.4 in diameters increases strictly as R decreases; at R = 1 mm it is in "
                   "[7, 13] diameters (≈ 10); the k_ns = 0 case is at or below the largest-R case (the large-particle "
                   "limit bounds the sequence from below).")
    c.check("scaled thickness grows as R decreases", mono)
    t1 = [t for R, t, _ in size if abs(R - 0.001) < 1e-12]
    if t1:
        c.check("≈ 10 diameters (7–13) at R = 1 mm (project: %s)" % fmt(t1[0], 3), finite(t1[0]) and 7 <= t1[0] <= 13)
    else:
        c.check("a case R = 1 mm exists", None)
    if extra and size:
        tk = extra[0][1]
        c.check("k_ns = 0 (%s) ≤ largest R (%s)" % (fmt(tk, 3), fmt(size[-1][1], 3)), finite(tk) and tk <= size[-1][1])
        if finite(A) and A > 0:
            c.body.append("")
            c.body.append("The k_ns = 0 case (at R = %s m, k_s = %s kept) gives %s diameters against the extrapolated "
                          "R → ∞ limit %s: with k_ns = 0 the rolling stiffness k_s of the *sliding* contacts still "
                          "acts, so k_ns = 0 alone is not the large-particle limit in this model."
                          % (fmt(extra[0][0]), fmt(fnum(extra[0][2]["parameters"].get("k_s"))), fmt(tk, 3),
                             fmt(math.sqrt(A), 3)))
    else:
        c.check("a k_ns = 0 case exists", None)
    for R_x, t_x, r_x in extra[1:]:  # further limit cases (e.g. k_s = k_ns = 0): reported, not judged
        px = r_x.get("parameters", {})
        c.body.append("")
        c.body.append("Case %s (k_s = %s, k_ns = %s at R = %s m): %s diameters at γ = 0.4%s." % (
            r_x.get("label", ""), fmt(fnum(px.get("k_s"))), fmt(fnum(px.get("k_ns"))), fmt(R_x), fmt(t_x, 3),
            (" (extrapolated R → ∞ limit: %s)" % fmt(math.sqrt(A), 3)) if finite(A) and A > 0 else ""))
    if mono:
        c.decide()
    else:
        c.decide()
        c.verdict = "disagree"
    c.criterion += " Verdict: the general rule, but **disagree** whenever the size trend itself fails."
    c.key_numbers = "; ".join("R %s mm: %s" % (fmt(R * 1000), fmt(t, 3)) for R, t, _ in size)
    if size:
        c.short = "R %s → %s mm: %s → %s diam." % (fmt(size[0][0] * 1000), fmt(size[-1][0] * 1000), fmt(size[0][1], 3),
                                                 fmt(size[-1][1], 3))
    if extra:
        c.key_numbers += "; k_ns = 0: %s diam." % fmt(extra[0][1], 3)
    for _, t_x, r_x in extra[1:]:
        c.key_numbers += "; %s: %s diam." % (r_x.get("label", ""), fmt(t_x, 3))
    return c
