"""The claim on the limit of the shear strain (γ < 0.4, Section 3)."""
from verification.reports.common import finite, fnum
from verification.reports.reproduction.markdown import fmt, table
from verification.reports.reproduction.outputs import GAMMA_LIMIT, SCENES, col
from verification.reports.reproduction.verdicts import Claim, failed_claim


def claim_limit(ctx):
    c = Claim("limit", "Results limited to shear strains below 0.4",
              "“results presented in Section 4 are arbitrarily limited to small shear strains of less than 0.4.”")
    rows = []
    ends_ok, onsets_ok, stops_ok = True, True, True
    curve_pts = []
    any_scene = False
    for n in SCENES:
        s = ctx.scenes[n]
        if not s.ok:
            rows.append((n, "—", "—", "—", s.error))
            continue
        any_scene = True
        stop = fnum(s.summary.get("options", {}).get("band_gamma_stop"))
        pmax = fnum(s.summary.get("options", {}).get("path_gamma_max"))
        band_on = bool(s.summary.get("options", {}).get("band"))
        if band_on and not (stop <= GAMMA_LIMIT + 1e-12):
            stops_ok = False
        gend, onsets, above, total = [], [], 0, 0
        for r in s.runs():
            g = fnum(r.get("onset", {}).get("shear_strain"))
            if finite(g):
                onsets.append(g)
                if g >= GAMMA_LIMIT:
                    onsets_ok = False
            ev = s.rows(r, "band_evolution")
            if ev:
                ge = max(v for v in col(ev, "gamma") if finite(v))
                gend.append(ge)
                if ge > GAMMA_LIMIT + 1e-9:
                    ends_ok = False
            cv = s.rows(r, "bifurcation_curve")
            if cv:
                gs = [v for v in col(cv, "gamma") if finite(v)]
                total += len(gs)
                above += sum(1 for v in gs if v >= GAMMA_LIMIT)
        if total:
            curve_pts.append((n, above, total, pmax))
        rows.append((n, fmt(stop) if band_on else "(no band)", fmt(max(gend), 5) if gend else "—",
                     fmt(max(onsets), 5) if onsets else "—",
                     "%d of %d (scan to γ = %s)" % (above, total, fmt(pmax)) if total else "—"))
    c.body.append("Project (all scenes):")
    c.body.append("")
    c.body.append(table(["scene", "band_gamma_stop", "largest band γ reached", "largest onset γ",
                         "bifurcation-curve points with γ ≥ 0.4"], rows))
    c.body.append("")
    c.body.append("The bifurcation scan searches the homogeneous path up to `path_gamma_max`, so the curves of Figs. 2 and "
                  "3 contain (and plot) crossings above 0.4 at steep and shallow inclinations; they are outside the "
                  "paper's range but do not enter any verdict (only the minima do, and they are below 0.4).")
    c.criterion = ("every scene with a band stops it at γ ≤ 0.4; no band evolution goes beyond γ = 0.4; every onset "
                   "(curve minimum) is below 0.4.")
    if not any_scene:
        return failed_claim(c, "no scene output found")
    c.check("band_gamma_stop ≤ 0.4 in every band scene", stops_ok)
    c.check("no band evolution beyond γ = 0.4", ends_ok)
    c.check("every onset below 0.4", onsets_ok)
    c.decide()
    c.key_numbers = "bands stop at 0.4; %d curve points ≥ 0.4 (scan to 0.5)" % sum(p[1] for p in curve_pts)
    return c
