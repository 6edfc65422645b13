"""The section "Other contact laws" of verification/DEM.md (issue 22 item 6, the DEM side): the periodic
YADE runs of `scripts/dem.sh --laws` (periodic_biaxial.py --law rolling_limit | hertz_mindlin,
verification/dem/dem_common.py ContactLaw) beside the paper law's runs of the same discs, cut at the
same axial strain, and the model under the same law where this build's `shearband` has it.

Called by dem_report.main (section()); reads only the runs. Every number is from them or from
`shearband path` / `shearband eval`; a law the model does not have is said so in the table."""
import math
import os
import subprocess

from verification.reports import common
from verification.reports.common import save
from verification.reports.dem_report import analyse, group, law_sets, ln_area, model_ln_area, quantities, sets, spread

plt = common.pyplot()

LAWS = ("rolling_limit", "hertz_mindlin")


def law_of(meta):
    """The law of a run (runs before issue 22 have no 'law' block: the paper's)."""
    return meta.get("law", {}).get("name", "paper")


def law_label(meta):
    p = meta["law"]
    if p["name"] == "rolling_limit":
        return "rolling_limit, η_r = %g" % p["eta_r"]
    return "hertz_mindlin, E_p = %.3g Pa, ν_p = %g" % (p["E_p"], p["nu_p"])


def case_of(c):
    """The paper-law case of a law run: rolling_limit_dense_s1 -> dense."""
    return group(c["name"][len(law_of(c["meta"])) + 1:])


def model_available(exe, meta):
    """(True, '') when `shearband eval --set law=...` takes the run's law, else (False, why)."""
    cmd = [exe, "eval", "--strain", "0,0,0,-0.001", "--no-tangent"] + sets(law_sets(meta))
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode == 0:
        return True, ""
    why = (r.stderr.strip().splitlines() or ["exit status %d" % r.returncode])[-1]
    return False, why.replace("shearband: error: ", "")


def cut(case, eps22_end):
    """A paper-law run cut at the axial strain a law run ends at (the law runs are shorter), as a
    case dict for dem_report.quantities."""
    ser = [r for r in case["series"] if r["eps22"] >= eps22_end - 1e-12]
    ipk = max(range(len(ser)), key=lambda i: ser[i]["stress_ratio"])
    return {"name": case["name"], "meta": case["meta"], "series": ser, "ipk": ipk, "models": {}}


ROWS = [("ν₀ (after preparation)", "nu0", 4), ("Z₀ (all discs)", "Z0", 3), ("peak σ22/σ11", "ratio_pk", 3),
        ("γ at the peak", "gamma_pk", 4), ("σ22/σ11 at γ = 0.1", "ratio_01", 3),
        ("ln(A/A₀) at the end", "lnA_end", 4), ("dilatancy d ln(A/A₀)/dγ, last quarter", "dilatancy", 3),
        ("void ratio ν at the end", "nu_end", 4), ("Z at the end", "Z_end", 3), ("γ at the end", "gamma_end", 4)]
MODEL_KEYS = ("ratio_pk", "ratio_01", "lnA_end", "dilatancy", "nu_end")


def rolling_rows(runs):
    L = ["| run | law | contacts | max \\|m_roll\\|/cap | fraction at the cap | max \\|m_roll − K_r θ_roll\\| / max \\|m_roll\\| "
         "| mean \\|m_roll\\|/(R\\|f_n\\|) | mean \\|θ_roll\\| [rad] |", "|---|---|---|---|---|---|---|---|"]
    for c in runs:
        r = c["meta"]["rolling_check"]
        cap = r.get("max_abs_moment_over_cap")
        L.append("| %s | %s | %d | %s | %s | %s | %.3f | %.2e |" % (
            c["name"], law_label(c["meta"]), r["n_contacts"], "%.12f" % cap if cap is not None else "— (no cap)",
            "%.3f" % r["fraction_at_cap"] if r.get("fraction_at_cap") is not None else "—",
            "%.1e" % r["max_rel_error"] if r.get("max_rel_error") is not None else "— (plastic: does not apply)",
            r["mean_abs_moment_over_R_fn"], r["mean_abs_theta_roll"]))
    return L


def cost_rows(runs):
    L = ["| run | law | dt [s] | test steps | wall time: preparation, test [s] | load average at start, end (1 min) |",
         "|---|---|---|---|---|---|"]
    for c in runs:
        m = c["meta"]
        L.append("| %s | %s | %.3g | %d | %.0f, %.0f | %s, %s |" % (
            c["name"], law_of(m), m["dt"], m["steps_test"], m["wall_seconds"]["preparation"],
            m["wall_seconds"]["test"], m["load_average"]["start"][0], m["load_average"]["end"][0]))
    return L


def plot(g, paper, laws, plotdir):
    """σ22/σ11 and ln(A/A₀) against γ: the paper law's runs (seed 1 black, others grey) and each
    law's runs (DEM solid, the model (b) dashed where it has the law)."""
    fig, ax = plt.subplots(1, 2, figsize=(10, 4.6))
    for j, c in enumerate(paper):
        s = c["series"]
        kw = {"color": "k", "lw": 1.2, "label": "paper law, DEM seed %d" % c["meta"]["args"]["seed"]} if j == 0 else \
             {"color": "0.65", "lw": 0.8, "label": "paper law, DEM other seeds" if j == 1 else None}
        ax[0].plot([r["gamma"] for r in s], [r["stress_ratio"] for r in s], **kw)
        ax[1].plot([r["gamma"] for r in s], [ln_area(r) for r in s], **kw)
    for k, c in enumerate(laws):
        col = "C%d" % k
        s = c["series"]
        lab = "%s, DEM seed %d" % (law_label(c["meta"]), c["meta"]["args"]["seed"])
        ax[0].plot([r["gamma"] for r in s], [r["stress_ratio"] for r in s], color=col, lw=1.2, label=lab)
        ax[1].plot([r["gamma"] for r in s], [ln_area(r) for r in s], color=col, lw=1.2, label=lab)
        m = c["models"].get("b")
        if m:
            pg = [r["gamma"] for r in m["path"]]
            ax[0].plot(pg, [r["sigma22"] / r["sigma11"] for r in m["path"]], color=col, ls="--", lw=1,
                       label="%s, model (b)" % c["meta"]["law"]["name"])
            ax[1].plot(pg, [model_ln_area(r) for r in m["path"]], color=col, ls="--", lw=1,
                       label="%s, model (b)" % c["meta"]["law"]["name"])
    ax[0].set_xlabel("shear strain γ = ε11 − ε22"); ax[0].set_ylabel("stress ratio σ22/σ11 (σ11 held)")
    ax[1].set_xlabel("shear strain γ = ε11 − ε22"); ax[1].set_ylabel("volumetric strain ln(A/A₀)")
    fig.legend(*ax[0].get_legend_handles_labels(), loc="lower center", ncol=2, fontsize=8)
    fig.suptitle("periodic biaxial test, %s: the DEM under each contact law" % g, fontsize=10)
    fig.tight_layout(rect=(0, 0.17, 1, 1))
    name = "laws_%s_stress_volume.png" % g
    save(fig, os.path.join(plotdir, name), 110)
    return name


def section(exe, law_dirs, paper_cases, plotdir, rel):
    """The lines of the section. law_dirs: the law runs' directories; paper_cases: dem_report's
    analysed paper-law runs; rel: plotdir relative to the report."""
    runs = []
    avail = {}
    for d in law_dirs:
        c = analyse(exe, d, micro=False, model=False)
        key = law_of(c["meta"])
        if key not in avail:
            avail[key] = model_available(exe, c["meta"])
        if avail[key][0]:
            c = analyse(exe, d, micro=False, model=True)
        runs.append(c)
    L = ["## Other contact laws", "",
         "The same discs, cell and test as above (2000 discs, R = 5 mm ± 15 %, p₀ = 1.38·10⁵ N/m, μ = 0.5, "
         "k_r = 700 N·m/rad), under the two laws of LAWS.md (issue 22), each built in "
         "verification/dem/dem_common.py (`ContactLaw`, `--law` of periodic_biaxial.py):",
         "",
         "- **rolling_limit**: the paper law's mapping (k_n, k_t, K_r as above) with the rolling moment capped at "
         "η_r R |f_n|. YADE caps at min(etaRoll₁R₁, etaRoll₂R₂)|f_n|, so a user's etaRoll = η_r gives "
         "η_r min(R₁, R₂)|f_n|: 0.85 to 1.15 (mean 0.95) of η_r R |f_n| for the ±15 % spread; mapped per disc "
         "as etaRoll_i = η_r R/R_i (R the mean radius) the cap is η_r R |f_n| for every pair. YADE's capped "
         "moment is incremental (`useIncrementalForm`; its total form with a cap warns that it is not "
         "irreversible): elastic-perfectly plastic, so a contact that rolled at the cap unloads from it at "
         "once, where LAWS.md's moment of the total relative rotation would stay at the cap; the two agree on "
         "monotonic paths.",
         "- **hertz_mindlin**: FrictMat (E_p, ν_p) with Ip2_FrictMat_FrictMat_MindlinPhys and "
         "Law2_ScGeom_MindlinPhys_Mindlin: f_n = −(4/3)E*√R* δ^(3/2) and k_t = 8G*√(R*δ) with LAWS.md's E*, G*, "
         "R* = R₁R₂/(R₁+R₂), glass (E_p = 7·10¹⁰ Pa, ν_p = 0.25). YADE's tangential force is incremental "
         "(f_t += k_t(δ) Δu_t each step, Coulomb-capped): it equals LAWS.md's secant k_t(δ)Δu_t while δ is "
         "constant under tangential loading; when δ changes at a given Δu_t YADE keeps the force, the secant "
         "form scales it by √(δ_new/δ_old). The Mindlin law applies a rolling moment only with "
         "`includeMoment`, YADE's default being none (the discs would roll freely, k_s = k_ns = 0, not "
         "LAWS.md's law); the runs set it, with K_r = `krot` = k_r for every pair (k_s = k_ns = k_r, no cap), "
         "incremental. The time step is 0.4 of the p-wave step of the Hertz stiffness of the smallest discs "
         "at 10 times the force scale p₀·2R (`ContactLaw.time_step`). The DEM's confinement p₀ stays; the "
         "model's f_initial is the DEM's mean normal force after preparation, as for the paper law.",
         "",
         "What YADE applies under each law is checked from prescribed kinematics of two discs to 1e-12 "
         "(ctests `dem_contact_law_rolling_limit`, `dem_contact_law_hertz_mindlin`): the moment K_r Δθ below "
         "the cap and η_r R|f_n| at it, the elastic unloading from it; the Hertz force, k_t(δ)Δu_t, the kept "
         "force when δ grows (YADE/secant = √(δ₁/δ₂)), the Coulomb cap, and the moment. "
         "The rolling check of every run at its last state (run.json `rolling_check`): under rolling_limit "
         "|m_roll| ≤ cap (1 + 10⁻⁹) at every contact and the fraction of contacts at the cap (m_roll = "
         "K_r θ_roll does not hold after a rolling slip); under hertz_mindlin m_roll − K_r θ_roll is K_r "
         "times the relative turn of the step the contact formed in (YADE's increment counts it, the "
         "orientations the contact starts from already hold it), so that column measures it and is not "
         "rounding; the prescribed test shows it exactly, and `dem_smoke_hertz_mindlin` records every "
         "contact's turn at creation during a 200-disc run (`--record_creation_turns`) and checks "
         "m_roll = K_r (θ_roll + that turn) at every contact to 1e-10 of the largest moment.", ""]
    L += rolling_rows(runs) + [""]
    groups = {}
    for c in runs:
        groups.setdefault(case_of(c), []).append(c)
    for g, cs in sorted(groups.items()):
        paper = [p for p in paper_cases if group(p["name"]) == g]
        e22 = max(c["series"][-1]["eps22"] for c in cs)
        pq = [quantities(cut(p, e22))[0] for p in paper]
        by_law = [(l, [c for c in cs if law_of(c["meta"]) == l]) for l in LAWS]
        by_law = [(l, lc, [quantities(c) for c in lc]) for l, lc in by_law if lc]
        L += ["### %s: the DEM per law, to ε22 = %.2f" % (g, e22), "",
              "Means (min to max) over the seeds. The paper law's runs (seeds %s) are cut at the axial strain the "
              "law runs end at (the law runs are shorter than the paper law's 0.3). Model: mapping (b) of the "
              "section above (N(ν₀) = the DEM's Z₀, f_initial = the DEM's mean normal force), under the same law." % (
                  ", ".join(str(p["meta"]["args"]["seed"]) for p in paper) or "none"), ""]
        head = "| quantity | paper law, DEM |"
        for l, lc, _ in by_law:
            head += " %s: DEM (seeds %s) | %s: model (b) |" % (law_label(lc[0]["meta"]), ", ".join(
                str(c["meta"]["args"]["seed"]) for c in lc), l)
        L += [head, "|---|---|" + "---|---|" * len(by_law)]
        for label, key, d in ROWS:
            row = "| %s | %s |" % (label, spread([q[key] for q in pq], d)[0])
            for l, lc, qs in by_law:
                at_end = key in ("ratio_pk", "gamma_pk") and any(c["ipk"] == len(c["series"]) - 1 for c in lc)
                row += " %s%s |" % (spread([q[0][key] for q in qs], d)[0], " (at the end: no peak yet)" if at_end else "")
                if key not in MODEL_KEYS:
                    row += " — |"
                elif not avail[l][0]:
                    row += " model: law not available in this build |"
                else:
                    row += " %s |" % spread([q[1]["b"][key] for q in qs], d)[0]
            L.append(row)
        L += [""] + ["Model, %s: law not available in this build (`shearband eval --set law=%s ...`: %s); the "
                     "lead regenerates this page once the kernels have the law." % (l, l, avail[l][1])
                     for l, _, _ in by_law if not avail[l][0]]
        png = plot(g, [cut(p, e22) for p in paper], cs, plotdir)
        L += ["", "![%s under each law](%s/%s)" % (g, rel, png), ""]
    L += ["Cost of each run (two at a time on the 2-core machine, with other work on it):", ""]
    L += cost_rows(runs) + [""]
    return L
