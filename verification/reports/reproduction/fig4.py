"""The claim of Fig. 4 (MODEL.md §8)."""
from verification.reports.common import finite, fnum
from verification.reports.reproduction.markdown import fmt, pct, table, yesno
from verification.reports.reproduction.numerics import band_stats
from verification.reports.reproduction.outputs import GAMMA_LIMIT
from verification.reports.reproduction.verdicts import Claim, failed_claim


def claim_fig4(ctx):
    c = Claim("fig4", "Fig. 4 — band thickness vs shear strain for the four void ratios",
              "“Fig. 4 gives the prediction of how the shear band thickness evolves with shear strain. [...] All but "
              "one of the curves show the shear band thickness decreasing to a steady value of approximately three "
              "particle diameters. [...] The exception to the persistent shear band width is the case of an initial "
              "void ratio of 0.41”. Section 4 also: “the shear band thickness at a shear strain of 0.4 is only 2–3 "
              "particle diameters (Fig. 4)”.")
    s = ctx.scenes["fig4"]
    if not s.ok:
        return failed_claim(c, s.error)
    rows, key = [], []
    steady_others, missing, exception_ok = [], [], None
    short4 = ""
    for r in s.runs():
        nu0 = fnum(r.get("value"))
        b, o = r.get("band", {}), r.get("onset", {})
        ev = s.rows(r, "band_evolution")
        st = band_stats(ev) if ev else None
        if st is None:
            rows.append((fmt(nu0), fmt(fnum(o.get("shear_strain")), 4), b.get("status", ""), "—", "—", "—", "—", "—", "—", "—",
                         "no band: %s" % o.get("path_end", "")))
            if abs(nu0 - 0.41) > 1e-9:
                missing.append(nu0)
            key.append("ν₀ %s: no band" % fmt(nu0))
            continue
        reached = b.get("status") == "reached_gamma_stop" and st["gamma_end"] >= GAMMA_LIMIT - 1e-9
        in_range = 2.0 <= st["t_end"] <= 4.0
        steady = finite(st["rel_last"]) and abs(st["rel_last"]) <= 0.10
        passes = reached and in_range and steady
        note = b.get("message", "") if b.get("status") != "reached_gamma_stop" else ""
        rows.append((fmt(nu0), fmt(fnum(o.get("shear_strain")), 4), b.get("status", ""), fmt(st["gamma_end"], 4),
                     fmt(st["t_initial"], 4), fmt(st["t_at"](0.3), 3), fmt(st["t_end"], 3), fmt(st["t_min"], 3),
                     pct(st["rel_last"]), yesno(st["monotone_decreasing"]), note))
        if abs(nu0 - 0.41) < 1e-9:
            exception_ok = not passes
        else:
            steady_others.append((nu0, passes))
        key.append("ν₀ %s: %s at γ %s (%s)" % (fmt(nu0), fmt(st["t_end"], 3), fmt(st["gamma_end"], 3),
                                               "steady" if steady else "Δ %s over last 0.05" % pct(st["rel_last"], 2)))
        if abs(nu0 - 0.25) < 1e-9:
            short4 = "ν₀ 0.25: %s diam. at γ %s" % (fmt(st["t_end"], 3), fmt(st["gamma_end"], 3))
    conv = {"pi_over_beta": "2d_B = π/β", "two_pi_over_beta": "2d_B = 2π/β"}.get(
        s.summary.get("options", {}).get("thickness"), str(s.summary.get("options", {}).get("thickness")))
    c.body.append("Project (`scenes/fig4.toml`, plot %s; thickness %s in particle diameters 2R, at the band "
                  "centre; the first row of each evolution is the onset itself):"
                  % (ctx.link("fig4", "band_thickness.png"), conv))
    c.body.append("")
    c.body.append(table(["ν₀", "onset γ", "band status", "last γ", "thickness at onset", "at γ = 0.30",
                         "at last γ", "minimum", "relative change over the last 0.05 of γ", "monotone decreasing",
                         "note"], rows))
    c.criterion = ("for every ν₀ other than 0.41: the band reaches γ = 0.4, its thickness there is in [2, 4] diameters, "
                   "and it is steady: the relative change of thickness over the last 0.05 of γ is at most 10 %; "
                   "ν₀ = 0.41 is the exception (it fails at least one of these).")
    for nu0, passes in steady_others:
        c.check("ν₀ = %s decreases to a steady 2–4 diameters at γ = 0.4" % fmt(nu0), passes)
    for nu0 in missing:
        c.check("ν₀ = %s has a band (it has no onset, see Fig. 2)" % fmt(nu0), None)
    c.check("ν₀ = 0.41 is not persistent", exception_ok if exception_ok is not None else None)
    # rule: the claim is about the steady cases; the exception alone agreeing is not agreement
    c.decide()
    if steady_others and not any(p for _, p in steady_others):
        c.verdict = "disagree"
        c.reason = ("no ν₀ other than 0.41 reaches a steady 2–4 diameters (the exception holding alone does not count). "
                    + c.reason)
    c.criterion += (" Verdict: as the general rule, except that the claim is **disagree** when no ν₀ other than 0.41 "
                    "passes, whatever ν₀ = 0.41 does.")
    c.key_numbers = "; ".join(key)
    c.short = short4
    return c
