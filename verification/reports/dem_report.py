#!/usr/bin/env python3
"""Compare YADE periodic biaxial runs with the model at matched parameters; write verification/DEM.md.

Usage: /usr/bin/python3 -m verification.reports.dem_report SHEARBAND REPORT PLOTDIR RUNDIR [RUNDIR ...]

SHEARBAND is the `shearband` executable; each RUNDIR holds run.json, series.csv and sliding_bins.csv
of verification/dem/periodic_biaxial.py. For every run the model is run along its homogeneous
biaxial path (`shearband path`, sigma11 held) under two mappings of the DEM's initial state:
  (a) nu0 = the DEM's void ratio;             f_initial = the DEM's mean normal contact force;
  (b) nu0 = N^-1(Z_DEM) by (3.23), Z_DEM the DEM's coordination number (all discs); same f_initial;
with k_n, k_t, k_s = k_ns = k_r, mu and R (the mean radius) of the DEM; nothing is fitted. The
model's contact regions at DEM states come from `shearband eval`; its contact forces per direction
(for the anisotropies) from (3.1), (3.3), (3.14)-(3.15) at kappa = 0, checked here against the
regions `shearband eval` prints. Every number in REPORT is read from those runs. PNGs go to PLOTDIR.
Needs matplotlib (Debian's /usr/bin/python3). Exit status 0 written, 2 bad usage or a failed run.
"""
import functools, json, math, os, subprocess, sys, tempfile, time

# The anisotropy measure is the DEM scripts' own (stdlib only), so both sides use one definition.
from verification.dem.dem_common import harmonic2
from verification.reports import common
from verification.reports.common import save
from verification.reports.dem_rules import N_of_nu, agreement, critical_state, direction_agreement, nu_of_N

plt = common.pyplot()
die = functools.partial(common.die, "dem_report")

N_BINS = 18


def law_sets(meta):
    """The model's parameters of a run's contact law (LAWS.md names; run.json 'law', issue 22):
    {} for the paper's (and for the runs from before it)."""
    p = dict(meta.get("law", {}))
    name = p.pop("name", "paper")
    return {} if name == "paper" else dict({"law": name}, **p)


def model_params(meta, nu0, f_init):
    a = meta["args"]
    return dict({"R": meta["radius_mean"], "k_n": a["k_n"], "k_t": a["k_t"], "k_s": a["k_r"],
                 "k_ns": a["k_r"], "mu": a["mu"], "nu0": nu0, "f_initial": f_init}, **law_sets(meta))


def sets(p):
    out = []
    for k, v in p.items():   # numbers to all digits (repr), names (the law) as they are
        out += ["--set", ("%s=%s" if isinstance(v, str) else "%s=%r") % (k, v)]
    return out


def run_path(exe, p, gamma_max, steps):
    cmd = [exe, "path", "--gamma-max", repr(gamma_max), "--steps", str(steps)] + sets(p)
    return cmd, subprocess.run(cmd, capture_output=True, text=True)


def model_path(exe, p, gamma_max, steps=300):
    """The model's homogeneous path to gamma_max; where the model's void ratio (3.25) leaves the
    range of (3.23) first, the path to the largest gamma it reaches (bisection to 1e-3 of gamma_max),
    with a note saying so."""
    cmd, r = run_path(exe, p, gamma_max, steps)
    stop = ""
    if r.returncode != 0:
        if "outside" not in r.stderr:
            die("model path failed: %s\n%s" % (" ".join(cmd), r.stderr))
        lo, hi = 0.0, gamma_max
        while hi - lo > 1e-3 * gamma_max:
            mid = 0.5 * (lo + hi)
            if run_path(exe, p, mid, 10)[1].returncode == 0:
                lo = mid
            else:
                hi = mid
        stop = ("the model's path stops at γ = %.4f: its void ratio (3.25) leaves the range of (3.23) "
                "(shearband: %s)" % (lo, r.stderr.strip().splitlines()[-1].replace("shearband: error: ", "")))
        cmd, r = run_path(exe, p, lo, steps)
        if r.returncode != 0:
            die("model path failed: %s\n%s" % (" ".join(cmd), r.stderr))
    rows, head, note = [], None, []
    for line in r.stdout.splitlines():
        if line.startswith("#"):
            note.append(line[1:].strip())
            continue
        f = line.split()
        if not f:
            continue
        if head is None:
            head = f
            continue
        rows.append({k: float(v) for k, v in zip(head, f)})
    return rows, note, stop


def interp(rows, key, g):
    # `shearband path` prints gamma to 6 digits: a path run to the DEM's last gamma may end up to
    # 5e-6 of it short, which is the same state
    if rows and rows[-1]["gamma"] < g <= rows[-1]["gamma"] * (1 + 1e-5):
        g = rows[-1]["gamma"]
    for a, b in zip(rows, rows[1:]):
        if a["gamma"] <= g <= b["gamma"]:
            w = (g - a["gamma"]) / (b["gamma"] - a["gamma"]) if b["gamma"] > a["gamma"] else 0.0
            return a[key] + w * (b[key] - a[key])
    return float("nan")


def model_regions(exe, p, states):
    """Contact regions from `shearband eval` at states (e11, e22) (one call per state: the batch
    mode prints no regions)."""
    out = []
    for e11, e22 in states:
        cmd = [exe, "eval", "--strain", "%r,0,0,%r" % (e11, e22), "--no-tangent"] + sets(p)
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            die("model eval failed: %s\n%s" % (" ".join(cmd), r.stderr))
        out.append(json.loads(r.stdout))
    return out


def region_mode(regions, th):
    for reg in regions:
        a, b = reg["from"], reg["to"]
        for s in (0.0, 2 * math.pi, -2 * math.pi):
            if a <= th + s < b:
                return reg["mode"], min(abs(th + s - a), abs(th + s - b))
    return "none", 0.0


def model_micro(p, e11, e22, regions, n=3600):
    """Contact forces per direction at (e11, e22), kappa = 0: (3.1), (3.3), (3.14)-(3.15).
    The modes are checked against `shearband eval`'s regions (away from their boundaries)."""
    R, kn, kt, mu, fi = p["R"], p["k_n"], p["k_t"], p["mu"], p["f_initial"]
    samples, mismatch = [], 0
    for k in range(n):
        th = (k + 0.5) * 2 * math.pi / n
        c, s = math.cos(th), math.sin(th)
        du_n = 2 * R * (e11 * c * c + e22 * s * s)
        du_t = 2 * R * (e22 - e11) * c * s
        fn = fi + kn * du_n
        if fn >= 0:
            mode, ft, fn = "none", 0.0, 0.0
        elif kt * abs(du_t) >= mu * abs(fn):
            mode, ft = ("slide+" if du_t > 0 else "slide-"), math.copysign(mu * abs(fn), du_t)
        else:
            mode, ft = "stick", kt * du_t
        m2, dist = region_mode(regions, th)
        if m2 != mode and dist > 1e-6:
            mismatch += 1
        samples.append((th, mode, fn, ft))
    if mismatch:
        die("the model's contact modes computed here disagree with shearband eval at %d directions" % mismatch)
    return samples


def micro_stats(samples):
    """The same functionals as dem_common.measure, over contacting directions (chi = 0)."""
    con = [(th % math.pi, fn, ft, mode) for th, mode, fn, ft in samples if mode != "none"]
    if not con:
        return None
    frac = len(con) / len(samples)
    a_c, th_c = harmonic2([(t, 1.0) for t, _, _, _ in con])
    bins = [[] for _ in range(N_BINS)]
    for t, fn, ft, mode in con:
        bins[min(int(t / math.pi * N_BINS), N_BINS - 1)].append((fn, ft, mode))
    centres = [(k + 0.5) * math.pi / N_BINS for k in range(N_BINS)]
    fn_bar = [(centres[k], -sum(x[0] for x in b) / len(b)) for k, b in enumerate(bins) if b]
    a_n, th_n = harmonic2(fn_bar)
    f0 = sum(-fn for _, fn, _, _ in con) / len(con)
    st = sum(sum(x[1] for x in b) / len(b) * math.sin(2 * centres[k]) for k, b in enumerate(bins) if b)
    ct = sum(sum(x[1] for x in b) / len(b) * math.cos(2 * centres[k]) for k, b in enumerate(bins) if b)
    nb = sum(1 for b in bins if b)
    a_t = 2.0 * math.hypot(st, ct) / (nb * f0)
    th_t = math.degrees(0.5 * math.atan2(ct, -st)) % 180.0
    slide = sum(1 for c in con if c[3].startswith("slide")) / len(con)
    per_bin = [{"theta_deg": math.degrees(centres[k]), "contact": len(b) / (len(samples) / (2 * N_BINS)),
                "plus": sum(1 for x in b if x[2] == "slide+") / len(b) if b else 0.0,
                "minus": sum(1 for x in b if x[2] == "slide-") / len(b) if b else 0.0}
               for k, b in enumerate(bins)]
    return {"contact_fraction": frac, "a_c": a_c, "theta_c": th_c, "a_n": a_n, "theta_n": th_n,
            "a_t": a_t, "theta_t": th_t, "sliding_fraction": slide, "bins": per_bin}


def fmt(x, d=3):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    return "%.*f" % (d, x)


def ln_area(r):
    """ln(A/A₀) of a DEM series row (the runs before issue 20 have no eps_v_log column)."""
    return r["eps_v_log"] if "eps_v_log" in r else math.log((1 + r["eps11"]) * (1 + r["eps22"]))


def model_ln_area(r):
    """ln(A/A₀) on the model's path: its cell's area ratio (1 + ε11)(1 + ε22)."""
    return math.log((1 + r["e11"]) * (1 + r["e22"]))


def group(name):
    """The case of a run: dense_s1 -> dense."""
    return name.rsplit("_s", 1)[0] if "_s" in name else name


def lsq_slope(xs, ys):
    xm, ym = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - xm) ** 2 for x in xs)
    return sum((x - xm) * (y - ym) for x, y in zip(xs, ys)) / sxx if sxx > 0 else float("nan")


def analyse(exe, rundir, micro=True, model=True):
    """A run and the model at its parameters: the model's path under both mappings (not with
    model=False: the contrast runs), and its microstructure at the DEM's states (only with micro:
    the runs with a detailed section; `shearband eval` per state is the report's largest cost)."""
    meta = json.load(open(os.path.join(rundir, "run.json")))
    ser = common.read_csv(os.path.join(rundir, "series.csv"), numbers=True)
    bins = common.read_csv(os.path.join(rundir, "sliding_bins.csv"), numbers=True)
    ini = meta["initial_state"]
    f_init = ini["fn_mean"]
    maps = {"a": model_params(meta, ini["void_ratio"], f_init),
            "b": model_params(meta, nu_of_N(ini["Z"]), f_init)}
    g_end = ser[-1]["gamma"]
    models = {}
    ipk = max(range(len(ser)), key=lambda i: ser[i]["stress_ratio"])
    picks = sorted(set([min(range(len(ser)), key=lambda i: abs(ser[i]["gamma"] - 0.005)), ipk, len(ser) - 1]))
    for key, p in (maps.items() if model else []):
        path, note, err = model_path(exe, p, g_end)
        # the model's microstructure at the DEM's output shear strains (where the path reaches)
        gs = [r["gamma"] for r in ser if r["gamma"] <= path[-1]["gamma"]]
        states = [(interp(path, "e11", g), interp(path, "e22", g)) for g in gs]
        regs = model_regions(exe, p, states) if micro else []
        micro_rows = []
        for g, st, rg in zip(gs, states, regs):
            m = micro_stats(model_micro(p, st[0], st[1], rg["regions"]))
            nu = interp(path, "nu", g)
            m.update({"gamma": g, "nu": nu, "N": N_of_nu(nu), "N_eff": N_of_nu(nu) * m["contact_fraction"],
                      "regions": rg["regions"]})
            micro_rows.append(m)
        models[key] = {"params": p, "path": path, "note": note, "stderr": err, "micro": micro_rows,
                       "sigma0": N_of_nu(p["nu0"]) * p["f_initial"] / (2 * math.pi * p["R"] * (1 + p["nu0"]))}
    return {"dir": rundir, "name": os.path.basename(os.path.normpath(rundir)), "meta": meta, "series": ser,
            "bins": bins, "models": models, "ipk": ipk, "picks": picks}


STYLE = {"a": ("C1", "--", "model (a) ν₀ = DEM void ratio"), "b": ("C2", ":", "model (b) N(ν₀) = DEM Z")}


def wrap(theta, a):
    """A direction mod 180 shown in (-45, 135] (0 and 180 coincide); none where a ~ 0."""
    if a < 1e-6:
        return float("nan")
    return theta - 180.0 if theta > 135.0 else theta


def plots(case, plotdir, others=(), contrast=None):
    """The case's figures; others: the same case's other seeds (DEM curves in grey), contrast:
    the earlier run of the same discs rolling freely (dashed grey)."""
    n = case["name"]
    ser, models = case["series"], case["models"]
    g = [r["gamma"] for r in ser]
    files = {}
    # 1. stress ratio and volumetric strain ln(A/A0)
    fig, ax = plt.subplots(1, 2, figsize=(10, 4.6))
    ax[0].semilogy(g, [r["stress_ratio"] for r in ser], "k-", label="DEM (YADE), seed %d" % case["meta"]["args"]["seed"])
    ax[1].plot(g, [ln_area(r) for r in ser], "k-", label="DEM (YADE), seed %d" % case["meta"]["args"]["seed"])
    for j, o in enumerate(others):
        lab = "DEM, other seeds" if j == 0 else None
        ax[0].semilogy([r["gamma"] for r in o["series"]], [r["stress_ratio"] for r in o["series"]], color="0.6", lw=0.8, label=lab)
        ax[1].plot([r["gamma"] for r in o["series"]], [ln_area(r) for r in o["series"]], color="0.6", lw=0.8, label=lab)
    if contrast:
        cs = contrast["series"]
        lab = "contrast: the same discs rolling freely (earlier run)"
        ax[0].semilogy([r["gamma"] for r in cs], [r["stress_ratio"] for r in cs], color="0.5", ls="--", lw=0.8, label=lab)
        ax[1].plot([r["gamma"] for r in cs], [ln_area(r) for r in cs], color="0.5", ls="--", lw=0.8, label=lab)
    for k, m in models.items():
        col, ls, lab = STYLE[k]
        pg = [r["gamma"] for r in m["path"]]
        ax[0].semilogy(pg, [r["sigma22"] / r["sigma11"] for r in m["path"]], color=col, ls=ls, label=lab)
        ax[1].plot(pg, [model_ln_area(r) for r in m["path"]], color=col, ls=ls, label=lab)
    ax[0].set_xlabel("shear strain γ = ε11 − ε22"); ax[0].set_ylabel("stress ratio σ22/σ11 (σ11 held)")
    ax[1].set_xlabel("shear strain γ = ε11 − ε22"); ax[1].set_ylabel("volumetric strain ln(A/A₀)")
    # one legend below both panels: inside, it would cover curves in one of them
    fig.legend(*ax[0].get_legend_handles_labels(), loc="lower center", ncol=3, fontsize=8)
    fig.suptitle("periodic biaxial test, %s: DEM and the model at matched parameters" % n, fontsize=10)
    fig.tight_layout(rect=(0, 0.12, 1, 1)); files["stress"] = "%s_stress_volume.png" % n
    save(fig, os.path.join(plotdir, files["stress"]), 110)
    # 2. coordination number vs void ratio against (3.23)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    nus = [0.1027 + i * (0.4417 - 0.1027) / 100 for i in range(101)]
    ax.plot(nus, [N_of_nu(x) for x in nus], "0.6", label="(3.23) N(ν)")
    ax.plot([r["void_ratio"] for r in ser], [r["Z"] for r in ser], "k.-", ms=2, lw=0.8, label="DEM Z (all discs)")
    ax.plot([r["void_ratio"] for r in ser], [r["Z_mech"] for r in ser], "k^-", ms=2, lw=0.8, mfc="none", label="DEM Z (rattlers removed)")
    for k, m in models.items():
        col, ls, lab = STYLE[k]
        ax.plot([x["nu"] for x in m["micro"]], [x["N_eff"] for x in m["micro"]], color=col, ls=ls,
                label=lab.split(" ν₀")[0].split(" N(")[0] + ": N(ν)·(contact fraction)")
    ax.plot([ser[0]["void_ratio"]], [ser[0]["Z"]], "ro", label="DEM start")
    ax.set_xlabel("void ratio ν"); ax.set_ylabel("coordination number")
    ax.legend(fontsize=8); fig.tight_layout(); files["Z"] = "%s_coordination.png" % n
    save(fig, os.path.join(plotdir, files["Z"]), 110)
    # 3. anisotropies and directions
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for key, mk in (("a_c", "o"), ("a_n", "s"), ("a_t", "^")):
        ax[0].plot(g, [r[key] for r in ser], "k-", marker=mk, ms=3, label="DEM " + key)
        ax[1].plot(g, [wrap(r[key.replace("a_", "theta_")], r[key]) for r in ser], "k-", marker=mk, ms=3, label="DEM θ" + key[1:])
        for k, m in models.items():
            col, ls, lab = STYLE[k]
            ax[0].plot([x["gamma"] for x in m["micro"]], [x[key] for x in m["micro"]], color=col, ls=ls,
                       marker=mk, ms=3, label="model (%s) %s" % (k, key))
            ax[1].plot([x["gamma"] for x in m["micro"]], [wrap(x[key.replace("a_", "theta_")], x[key]) for x in m["micro"]],
                       color=col, ls=ls, marker=mk, ms=3, label="model (%s) θ%s" % (k, key[1:]))
    ax[0].set_xlabel("γ"); ax[0].set_ylabel("anisotropy (second harmonic)")
    ax[1].set_xlabel("γ"); ax[1].set_ylabel("direction [deg from X1, mod 180, in (−45, 135]]")
    ax[0].legend(fontsize=6, ncol=3); ax[1].legend(fontsize=6, ncol=3)
    fig.tight_layout(); files["aniso"] = "%s_anisotropy.png" % n
    save(fig, os.path.join(plotdir, files["aniso"]), 110)
    # 4. sliding fraction by contact direction at three states
    picks = case["picks"]
    fig, ax = plt.subplots(1, len(picks), figsize=(4.2 * len(picks), 3.8), sharey=True)
    for j, i in enumerate(picks):
        r = ser[i]
        bs = [b for b in case["bins"] if int(b["step"]) == int(r["step"])]
        th = [b["theta_deg"] for b in bs]
        w = 180.0 / N_BINS * 0.8
        ax[j].bar(th, [b["sliding_plus"] for b in bs], width=w, color="C0", alpha=0.7, label="DEM sliding +")
        ax[j].bar(th, [-b["sliding_minus"] for b in bs], width=w, color="C3", alpha=0.7, label="DEM sliding −")
        m = min(case["models"]["b"]["micro"], key=lambda x: abs(x["gamma"] - r["gamma"]))
        mt = [b["theta_deg"] for b in m["bins"]]
        ax[j].step(mt, [b["plus"] for b in m["bins"]], where="mid", color="C0", label="model (b) sliding +")
        ax[j].step(mt, [-b["minus"] for b in m["bins"]], where="mid", color="C3", label="model (b) sliding −")
        for b in m["bins"]:
            if b["contact"] < 0.5:
                ax[j].axvspan(b["theta_deg"] - 5, b["theta_deg"] + 5, color="0.85", zorder=0)
        ax[j].axhline(0, color="k", lw=0.5)
        ax[j].set_title("γ = %.3f" % r["gamma"], fontsize=9); ax[j].set_xlabel("contact direction θ [deg]")
    ax[0].set_ylabel("fraction of contacts sliding (+ up, − down)")
    ax[0].legend(fontsize=7); fig.suptitle("sliding by contact direction (grey: model no-contact directions)", fontsize=9)
    fig.tight_layout(); files["sliding"] = "%s_sliding.png" % n
    save(fig, os.path.join(plotdir, files["sliding"]), 110)
    return files


def sign_agreement(bins, step):
    """Of the DEM's sliding contacts at step, the fraction whose sign is the model's for its
    direction (sliding - for 0 < theta < 90 deg, + for 90 < theta < 180 deg, as in every model
    state here); 0.5 = no preference."""
    good = tot = 0.0
    for b in bins:
        if int(b["step"]) != int(step):
            continue
        plus, minus = b["sliding_plus"] * b["n"], b["sliding_minus"] * b["n"]
        good += minus if b["theta_deg"] < 90 else plus
        tot += plus + minus
    return good / tot if tot else float("nan")


def at_gamma(micro, g):
    return min(micro, key=lambda x: abs(x["gamma"] - g)) if micro else None


def quantities(c):
    """The headline quantities of one run, DEM and model (a), (b)."""
    ser, ini = c["series"], c["meta"]["initial_state"]
    pk = ser[c["ipk"]]
    end = ser[-1]
    q = [r for r in ser if r["gamma"] >= 0.75 * end["gamma"]]
    cs = critical_state(ser)
    dem = {"nu0": ini["void_ratio"], "Z0": ini["Z"], "ratio_pk": pk["stress_ratio"], "gamma_pk": pk["gamma"],
           "ratio_01": interp(ser, "stress_ratio", 0.1), "sin_phi_pk": pk["sin_phi"],
           "lnA_end": ln_area(end), "nu_end": end["void_ratio"], "Z_end": end["Z"], "gamma_end": end["gamma"],
           "dilatancy": lsq_slope([r["gamma"] for r in q], [ln_area(r) for r in q]),
           "critical": cs["critical"], "cs": cs}
    mod = {}
    for k, m in c.get("models", {}).items():
        mr = [dict(r, ratio=r["sigma22"] / r["sigma11"], lnA=model_ln_area(r)) for r in m["path"]]
        mq = [r for r in mr if r["gamma"] >= 0.75 * end["gamma"]]
        mod[k] = {"ratio_pk": interp(mr, "ratio", pk["gamma"]), "ratio_01": interp(mr, "ratio", 0.1),
                  "lnA_end": interp(mr, "lnA", end["gamma"]), "nu_end": interp(mr, "nu", end["gamma"]),
                  "dilatancy": lsq_slope([r["gamma"] for r in mq], [r["lnA"] for r in mq])
                  if len(mq) >= 3 and mr[-1]["gamma"] >= end["gamma"] * (1 - 1e-5) else float("nan")}
    return dem, mod


def spread(vals, d):
    v = [x for x in vals if isinstance(x, (int, float)) and math.isfinite(x)]
    if not v:
        return "—", float("nan")
    m = sum(v) / len(v)
    if len(v) == 1:
        return "%.*f" % (d, m), m
    return "%.*f (%.*f to %.*f)" % (d, m, d, min(v), d, max(v)), m


ROWS = [("ν₀ (after preparation)", "nu0", 4, False), ("Z₀ (all discs)", "Z0", 3, False),
        ("peak σ22/σ11", "ratio_pk", 3, True), ("γ at the peak", "gamma_pk", 4, False),
        ("σ22/σ11 at γ = 0.1", "ratio_01", 3, True), ("sin φ at the peak", "sin_phi_pk", 3, False),
        ("ln(A/A₀) at the end", "lnA_end", 4, True), ("void ratio ν at the end", "nu_end", 4, True),
        ("Z at the end", "Z_end", 3, False),
        ("dilatancy d ln(A/A₀)/dγ, last quarter", "dilatancy", 3, True)]


def headline(cases, contrast):
    """Per case (dense, loose): DEM mean (min–max) over the seeds against the model's, with the
    same discs rolling freely (the earlier runs) as a labelled contrast column."""
    L = []
    groups = {}
    for c in cases:
        groups.setdefault(group(c["name"]), []).append(c)
    for g, cs in groups.items():
        qs = [quantities(c) for c in cs]
        free = contrast.get(g)
        fq = quantities(free)[0] if free else None
        L += ["### %s (seeds %s)" % (g, ", ".join(str(c["meta"]["args"]["seed"]) for c in cs)), "",
              "| quantity | DEM, mean (min to max) | model (a) | model (b) | model (b) against the DEM | contrast: the same discs rolling freely (earlier run, seed %s) |" % (
                  free["meta"]["args"]["seed"] if free else "—"),
              "|---|---|---|---|---|---|"]
        for label, key, d, has_model in ROWS:
            dtxt, dm = spread([q[0][key] for q in qs], d)
            if has_model:
                atxt, _ = spread([q[1]["a"][key] for q in qs], d)
                btxt, bm = spread([q[1]["b"][key] for q in qs], d)
                # the verdict over the seeds where the model's path (b) reaches the quantity
                both = [(q[0][key], q[1]["b"][key]) for q in qs if math.isfinite(q[1]["b"][key])]
                verdict = agreement(sum(v[1] for v in both) / len(both) if both else float("nan"),
                                    sum(v[0] for v in both) / len(both) if both else float("nan"),
                                    "no comparison (no model value)")
                if both and len(both) < len(qs):
                    verdict += " (over the %d of %d seeds with a model value)" % (len(both), len(qs))
            else:
                atxt = btxt = verdict = "—"
            ftxt = ("%.*f" % (d, fq[key])) if fq and math.isfinite(fq[key]) else "—"
            L.append("| %s | %s | %s | %s | %s | %s |" % (label, dtxt, atxt, btxt, verdict, ftxt))
        crit = [q[0]["critical"] for q in qs]
        L += ["", "Critical state (the rule of issue 20, dem_rules.critical_state: drifts over the last quarter of γ below "
              "0.005 in ν, 0.05 in Z, 5 %% of σ22/σ11): %d of %d seeds. Over that last quarter the means are ν %s, "
              "Z %s, σ22/σ11 %s (per run in the table below)." % (
                  sum(crit), len(crit), spread([q[0]["cs"]["void_ratio"]["mean"] for q in qs], 4)[0],
                  spread([q[0]["cs"]["Z"]["mean"] for q in qs], 3)[0],
                  spread([q[0]["cs"]["stress_ratio"]["mean"] for q in qs], 3)[0]), ""]
    return L


def critical_table(cases):
    L = ["| run | γ window | ν mean (drift) | Z mean (drift) | σ22/σ11 mean (drift) | critical state |", "|---|---|---|---|---|---|"]
    for c in cases:
        cs = critical_state(c["series"])
        L.append("| %s | %.3f–%.3f | %.4f (%+.4f) | %.3f (%+.3f) | %.3f (%+.1f %%) | %s |" % (
            c["name"], cs["gamma_from"], cs["gamma_to"], cs["void_ratio"]["mean"], cs["void_ratio"]["drift"],
            cs["Z"]["mean"], cs["Z"]["drift"], cs["stress_ratio"]["mean"],
            100 * cs["stress_ratio"]["drift"] / cs["stress_ratio"]["mean"], "yes" if cs["critical"] else "no"))
    return L


def rolling_table(cases):
    L = ["| run | contacts | max \\|m_roll\\| [N·m] | max \\|m_roll − K_r θ_roll\\| / max \\|m_roll\\| | mean \\|m_roll\\|/(R\\|f_n\\|) | mean \\|θ_roll\\| [rad] |",
         "|---|---|---|---|---|---|"]
    for c in cases:
        r = c["meta"].get("rolling_check")
        if not r:
            L.append("| %s | — | not recorded (run before issue 20: the law applied no moment) | — | — | — |" % c["name"])
            continue
        L.append("| %s | %d | %.3g | %.1e | %.3f | %.2e |" % (c["name"], r["n_contacts"], r["max_abs_moment"],
                 r["max_rel_error"] if r["max_rel_error"] is not None else float("nan"),
                 r["mean_abs_moment_over_R_fn"], r["mean_abs_theta_roll"]))
    return L

def write_report(cases, report, plotdir, started, contrast):
    """The report's periodic part. contrast: case name -> the earlier run of the same discs rolling
    freely (before issue 20), shown as a labelled contrast only."""
    L = []
    up = open("/proc/loadavg").read().split()[:3]
    yv = cases[0]["meta"]["versions"].get("yade", "?")
    L += ["# Validation against discrete elements (YADE)", "",
          "Generated by `scripts/dem.sh` (verification/reports/dem_report.py) from the runs listed below, on this machine,",
          "%s UTC; load average at report time %s (1, 5, 15 min)." % (
              time.strftime("%Y-%m-%d %H:%M", time.gmtime(started)), ", ".join(up)),
          "DEM: %s, python %s. Model: `shearband path` / `shearband eval` of this tree." % (
              yv, cases[0]["meta"]["versions"].get("python", "?")), "",
          "## The rolling resistance YADE applies", "",
          "Before issue 20 the DEM's contact law stored a rolling stiffness but applied no rolling moment:",
          "Law2_ScGeom6D_CohFrictPhys_CohesionMoment runs its moment law only for cohesive contacts or with",
          "`always_use_moment_law`, and the scripts had neither, so the discs rolled freely. Every run below is",
          "made with the law of verification/dem/dem_common.py (`interaction_loop`): `always_use_moment_law = True`,",
          "total form (`useIncrementalForm = False`): the moment is K_r times the relative rotation accumulated",
          "since the contact formed, with no rolling limit. The ctest `dem_contact_law` checks, from prescribed",
          "kinematics of two discs, that YADE applies f_n = −k_n δ, f_t = k_t Δu_t and M = K_r Δω (force and torques",
          "on both bodies) to 1e-12, and that it fails with the flag off (the moment then is 0). In every run,",
          "at its last state, the moment of every disc–disc contact against K_r times its relative rotation",
          "(θ_roll from the discs' orientations, K_r of the mapping below; run.json `rolling_check`):", ""]
    L += rolling_table(cases + [contrast[k] for k in sorted(contrast)])
    L += ["",
          "## What is compared", "",
          "The same discs and contact laws: a polydisperse disc assembly in a periodic cell (homogeneous",
          "response), compressed along X2 at a constant rate with σ11 held (SHEARBAND.md §1), and the model's",
          "homogeneous biaxial path at matched parameters. Contact law in YADE: CohFrictMat +",
          "Ip2_CohFrictMat_CohFrictMat_CohFrictPhys + Law2_ScGeom6D_CohFrictPhys_CohesionMoment (moment law on",
          "every contact, above) with, per",
          "disc, young = k_n/R_i, poisson = k_t/k_n, alphaKr = k_r/(k_t R_i²), frictionAngle = atan μ,",
          "etaRoll = −1 (no rolling limit), momentRotationLaw = True. YADE then uses K_n = k_n and K_t = k_t",
          "for every pair and K_r = k_r·2R₁R₂/(R₁²+R₂²) (read back from every interaction, table below).",
          "**Restriction:** the law has one rolling stiffness, so only k_s = k_ns = k_r is covered (the",
          "model's (3.4)–(3.5) with k_s ≠ k_ns would need a C++ variant of the law). In the periodic cell the",
          "deformation is homogeneous, κ = 0, and the rolling stiffness does not enter the model's stress;",
          "in the DEM it resists the particles' relative rotations.", "",
          "Stresses are 2D, force per length [N/m] throughout this page: σ = −(1/A) Σ_c F_c ⊗ l_c, tension",
          "positive (so the confinement is σ11 = −p₀); strains are",
          "engineering strains of the cell (the model's ε = u_a,b); γ = ε11 − ε22; the volumetric strain is",
          "ln(A/A₀) of the cell's area on both sides (the model's cell (1+ε11)(1+ε22)). Anisotropies are second",
          "harmonics measured the same way on both sides (verification/dem/dem_common.py, verification/reports/dem_report.py):",
          "a_c of the contact directions (the model: of the contacting directions, χ = 0), a_n of the mean",
          "|f_n| per 10° direction bin, a_t of the mean f_t per bin (scaled by the mean |f_n|), with their",
          "directions θ in degrees from X1. A DEM contact slides when |f_t| ≥ μ|f_n|(1 − 10⁻⁶) (the law",
          "rescales sliding contacts to μ f_n); the sign is that of f_t (f_t > 0 ⇔ the model's Δu_t > 0).", "",
          "**Mapping of the initial state (stated, not fitted).** k_n, k_t, k_s = k_ns = k_r, μ and R = the",
          "DEM's mean radius are the DEM's. f_initial = the DEM's mean normal contact force after preparation.",
          "The model's coordination number is a function of the void ratio, (3.23), so the DEM's void ratio",
          "and coordination number cannot both be matched: mapping (a) takes ν₀ = the DEM's void ratio,",
          "mapping (b) takes ν₀ = N⁻¹(Z_DEM) so that the model starts with the DEM's coordination number",
          "(Z over all discs, as the model's N counts contacts per particle).", ""]
    L += ["## Runs", "",
          "| run | discs | seed | radius spread | μ_prep → μ | ν₀ (DEM) | Z (all) | Z (no rattlers) | mean f_n [N] | p₀ [N/m] | dt [s] | test steps | I | wall time prep + test [s] | µs per disc-step |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in cases:
        m, a, ini = c["meta"], c["meta"]["args"], c["meta"]["initial_state"]
        L.append("| %s | %d | %d | ±%g %% | %g → %g | %.4f | %.3f | %.3f | %.1f | %.4g | %.3g | %d | %.1e | %.0f + %.0f | %.2f |" % (
            c["name"], m["n_discs"], a["seed"], 100 * a["spread"], a["mu_prep"], a["mu"], ini["void_ratio"],
            ini["Z"], ini["Z_mech"], ini["fn_mean"], a["p0"], m["dt"], m["steps_test"], a["inertial"],
            m["wall_seconds"]["preparation"], m["wall_seconds"]["test"], m["cost_us_per_particle_step"]))
    loads = ["%s: %s → %s" % (c["name"], "/".join(c["meta"]["load_average"]["start"]), "/".join(c["meta"]["load_average"]["end"]))
             for c in cases if "load_average" in c["meta"]]
    L += ["", "Machine load (1/5/15-min load averages, 2 cores; the runs shared them with other jobs, so the wall times are upper bounds): " + (
        "; ".join(loads) if loads else
        "not recorded by the script version of these runs; `uptime` read 6.7–10.3 (1-min) throughout them "
        "(another helper's jobs and a build shared the cores), so the wall times are upper bounds.")]
    L += ["", "Stiffnesses read back from every interaction at the end of each run (relative errors against the mapping):", "",
          "| run | interactions | max err K_n | max err K_t | max err K_r vs k_r·2R₁R₂/(R₁²+R₂²) | K_r/k_r min, mean, max |",
          "|---|---|---|---|---|---|"]
    for c in cases:
        s = c["meta"]["stiffness_check"]
        L.append("| %s | %d | %.1e | %.1e | %.1e | %.4f, %.4f, %.4f |" % (
            c["name"], s["n_interactions"], s["max_rel_err_kn"], s["max_rel_err_kt"],
            s["max_rel_err_kr_vs_pair_formula"], s["kr_over_k_r_min"], s["kr_over_k_r_mean"], s["kr_over_k_r_max"]))
    L += ["", "Regenerate: `scripts/dem.sh` (the periodic runs two at a time, one core each: up to ~%d min per run here) "
          "or `scripts/dem.sh --report-only`; the walled specimens: `scripts/dem.sh --walled-only`." % max(1, round(max(
              c["meta"]["wall_seconds"]["preparation"] + c["meta"]["wall_seconds"]["test"] for c in cases) / 60)), ""]
    L += ["## Headline: the seeds' mean and spread against the model", "",
          "Per case, the DEM's mean and range over its seeds, and the model's under the two mappings (each seed's",
          "own initial state; mean and range over the seeds). The verdict compares model (b) with the DEM's mean",
          "(*agrees* within 20 %). The last column is the same discs rolling freely (the earlier run without the",
          "moment law): a contrast, not a comparison.", ""]
    L += headline(cases, contrast)
    L += ["Critical state per run (dem_rules.critical_state, the rule fixed before these runs: over the last",
          "quarter of γ the least-squares drifts below 0.005 in ν, 0.05 in Z and 5 % of σ22/σ11):", ""]
    L += critical_table(cases) + [""]
    firsts = {}
    for c in cases:
        firsts.setdefault(group(c["name"]), c)
    L += ["The detailed sections below are for the first seed of each case (%s); the other seeds enter the" % (
              ", ".join(c["name"] for c in firsts.values())),
          "tables above and the grey curves of the first figure.", ""]
    for c in firsts.values():
        ser, ini, n = c["series"], c["meta"]["initial_state"], c["name"]
        others = [o for o in cases if group(o["name"]) == group(n) and o is not c]
        files = plots(c, plotdir, others, contrast.get(group(n)))
        rel = os.path.relpath(plotdir, os.path.dirname(os.path.abspath(report)))
        pk = ser[c["ipk"]]
        end = ser[-1]
        iv = min(range(len(ser)), key=lambda i: ln_area(ser[i]))
        L += ["## Run %s" % n, "", "Model parameters:", "",
              "| mapping | ν₀ | N(ν₀) | f_initial [N] | initial σ11 = N f_initial/(2πR(1+ν₀)) [N/m] | DEM σ11 at start [N/m] | path note |",
              "|---|---|---|---|---|---|---|"]
        for k, m in c["models"].items():
            p = m["params"]
            L.append("| (%s) | %.4f | %.3f | %.1f | %.4g | %.4g | %s |" % (
                k, p["nu0"], N_of_nu(p["nu0"]), p["f_initial"], m["sigma0"], ser[0]["s11"],
                (m["stderr"] or "reached γ = %.3f" % m["path"][-1]["gamma"]).replace("|", "/")))
        L += ["", "![stress ratio and volumetric strain](%s/%s)" % (rel, files["stress"]), "",
              "| quantity | DEM | model (a) | model (b) |", "|---|---|---|---|"]
        def mval(k, key, g):
            path = c["models"][k]["path"]
            if key == "ratio":
                return interp([dict(r, v=r["sigma22"] / r["sigma11"]) for r in path], "v", g)
            return interp([dict(r, v=model_ln_area(r)) for r in path], "v", g)
        L.append("| σ22/σ11 at the DEM's peak, γ = %.4f | %.3f | %.3f | %.3f |" % (
            pk["gamma"], pk["stress_ratio"], mval("a", "ratio", pk["gamma"]), mval("b", "ratio", pk["gamma"])))
        L.append("| σ22/σ11 at the end, γ = %.4f | %.3f | %.3f | %.3f |" % (
            end["gamma"], end["stress_ratio"], mval("a", "ratio", end["gamma"]), mval("b", "ratio", end["gamma"])))
        L.append("| mobilised friction sin φ = (σ11−σ22)/−(σ11+σ22) at the DEM's peak | %.3f | %.3f | %.3f |" % (
            pk["sin_phi"], *[(mval(k, "ratio", pk["gamma"]) - 1) / (mval(k, "ratio", pk["gamma"]) + 1) for k in ("a", "b")]))
        L.append("| ln(A/A₀) at the DEM's largest compaction, γ = %.4f | %.5f | %.5f | %.5f |" % (
            ser[iv]["gamma"], ln_area(ser[iv]), mval("a", "v", ser[iv]["gamma"]), mval("b", "v", ser[iv]["gamma"])))
        L.append("| ln(A/A₀) at the end | %.5f | %.5f | %.5f |" % (ln_area(end), mval("a", "v", end["gamma"]), mval("b", "v", end["gamma"])))
        L.append("| void ratio at the end | %.4f | %.4f | %.4f |" % (
            end["void_ratio"], *[interp(c["models"][k]["path"], "nu", end["gamma"]) for k in ("a", "b")]))
        # dilatancy over the last quarter
        q = [r for r in ser if r["gamma"] >= 0.75 * end["gamma"]]
        dil = lsq_slope([r["gamma"] for r in q], [ln_area(r) for r in q])   # least squares: the DEM's curve is noisy
        def mdil(k):
            g0, g1 = q[0]["gamma"], q[-1]["gamma"]
            return (mval(k, "v", g1) - mval(k, "v", g0)) / (g1 - g0)
        L.append("| dilatancy d ln(A/A₀)/dγ over the last quarter of the test | %.3f | %.3f | %.3f |" % (dil, mdil("a"), mdil("b")))
        L += ["", "![coordination number against void ratio](%s/%s)" % (rel, files["Z"]), "",
              "| state | DEM ν | DEM Z (all / no rattlers) | (3.23) N(ν_DEM) | model (a) ν, N(ν)·contact fraction | model (b) ν, N(ν)·contact fraction |",
              "|---|---|---|---|---|---|"]
        for i in c["picks"]:
            r = ser[i]
            ma, mb = at_gamma(c["models"]["a"]["micro"], r["gamma"]), at_gamma(c["models"]["b"]["micro"], r["gamma"])
            L.append("| γ = %.4f | %.4f | %.3f / %.3f | %.3f | %.4f, %.3f | %.4f, %.3f |" % (
                r["gamma"], r["void_ratio"], r["Z"], r["Z_mech"], N_of_nu(r["void_ratio"]),
                ma["nu"], ma["N_eff"], mb["nu"], mb["N_eff"]))
        L += ["", "![anisotropies](%s/%s)" % (rel, files["aniso"]), "",
              "| state | | a_c (θ_c) | a_n (θ_n) | a_t (θ_t) | sliding fraction of contacts |", "|---|---|---|---|---|---|"]
        for i in c["picks"]:
            r = ser[i]
            L.append("| γ = %.4f | DEM | %.3f (%.0f°) | %.3f (%.0f°) | %.3f (%.0f°) | %.3f |" % (
                r["gamma"], r["a_c"], r["theta_c"], r["a_n"], r["theta_n"], r["a_t"], r["theta_t"], r["sliding_fraction"]))
            for k in ("a", "b"):
                m = at_gamma(c["models"][k]["micro"], r["gamma"])
                L.append("| | model (%s) | %.3f (%.0f°) | %.3f (%.0f°) | %.3f (%.0f°) | %.3f |" % (
                    k, m["a_c"], m["theta_c"], m["a_n"], m["theta_n"], m["a_t"], m["theta_t"], m["sliding_fraction"]))
        L += ["", "![sliding by direction](%s/%s)" % (rel, files["sliding"]), "",
              "Model (b) contact modes at the same γ (`shearband eval`; degrees from X1 over [0°, 180°), the pattern repeats every 180°):", ""]
        for i in c["picks"]:
            m = at_gamma(c["models"]["b"]["micro"], ser[i]["gamma"])
            L.append("- γ = %.4f: %s" % (ser[i]["gamma"], "; ".join(
                "%s %.0f°–%.0f°" % (rg["mode"], math.degrees(rg["from"]), math.degrees(rg["to"]))
                for rg in m["regions"] if rg["from"] < math.pi)))
        # DEM: where sliding concentrates at the peak
        bs = [b for b in c["bins"] if int(b["step"]) == int(pk["step"])]
        top = sorted(bs, key=lambda b: -(b["sliding_plus"] + b["sliding_minus"]))[:3]
        L += ["", "DEM at the peak (γ = %.4f): the three direction bins with most sliding: %s." % (pk["gamma"], ", ".join(
            "%.0f° (%.2f +, %.2f −)" % (b["theta_deg"], b["sliding_plus"], b["sliding_minus"]) for b in top)), ""]
        c["detailed"] = True
        c["summary"] = {"pk": pk, "end": end, "dil": dil, "mdil": {k: mdil(k) for k in ("a", "b")},
                        "ratio_pk": {k: mval(k, "ratio", pk["gamma"]) for k in ("a", "b")},
                        "ratio_end": {k: mval(k, "ratio", end["gamma"]) for k in ("a", "b")}}
    return L


def monotone(path):
    r = [x["sigma22"] / x["sigma11"] for x in path]
    if all(b >= a for a, b in zip(r, r[1:])):
        return "The model's ratio increases monotonically over the whole test range: it has no peak."
    i = max(range(len(r)), key=lambda k: r[k])
    return "The model's ratio peaks at %.3f at γ = %.4f." % (r[i], path[i]["gamma"])


def closing_note(cases):
    """The headline in words, per case over its seeds: the stress ratio at the DEM's peak and at
    γ = 0.1 against model (b), and the critical state."""
    L = ["### Closing note: the headline (periodic runs; the walled band below where its runs are finished)", ""]
    groups = {}
    for c in cases:
        groups.setdefault(group(c["name"]), []).append(quantities(c))
    for g, qs in groups.items():
        def sp(key, side="dem", d=3):
            return spread([q[0][key] if side == "dem" else q[1]["b"][key] for q in qs], d)[0]
        crit = sum(1 for q in qs if q[0]["critical"])
        L.append("- **%s** (%d seed(s)): the DEM peaks at σ22/σ11 = %s at γ = %s, where model (b) gives %s; at γ = 0.1 the "
                 "DEM has %s and model (b) %s. Critical state by the rule: %d of %d seeds; over the last quarter ν = %s, "
                 "Z = %s, σ22/σ11 = %s." % (
                     g, len(qs), sp("ratio_pk"), sp("gamma_pk", d=3), sp("ratio_pk", "b", 1), sp("ratio_01"),
                     sp("ratio_01", "b", 1), crit, len(qs),
                     spread([q[0]["cs"]["void_ratio"]["mean"] for q in qs], 3)[0],
                     spread([q[0]["cs"]["Z"]["mean"] for q in qs], 2)[0],
                     spread([q[0]["cs"]["stress_ratio"]["mean"] for q in qs], 2)[0]))
    return L + [""]


def findings(cases, walled=False):
    """The comparison in words; every number from the runs, each verdict from the stated rule."""
    L = ["## Findings", "",
         "Rules used for the words below: *agrees* when the model is within 20 % of the DEM (a scalar) or",
         "within 15° (a direction); *differs* otherwise, with the factor. Numbers are from the tables above.", ""]
    every = cases
    cases = [c for c in cases if c.get("detailed")]
    for c in cases:
        s, ser, ini = c["summary"], c["series"], c["meta"]["initial_state"]
        pk, end = s["pk"], s["end"]
        mb = c["models"]["b"]["micro"]
        m_pk, m_end = at_gamma(mb, pk["gamma"]), at_gamma(mb, end["gamma"])
        n_dem, n_323 = ini["Z"], N_of_nu(ini["void_ratio"])
        def verdict(model, dem):
            return agreement(model, dem, "no model value (its path stopped earlier)")
        dverdict = direction_agreement
        L += ["### %s (ν₀ = %.4f, Z = %.3f)" % (c["name"], ini["void_ratio"], n_dem), "",
              "1. **Coordination number at the start** (3.23): N(ν₀ = %.4f) = %.3f against the DEM's Z = %.3f "
              "(%.3f without rattlers): %s. Along the test the DEM's Z goes from %.3f to %.3f while its void ratio "
              "goes from %.4f to %.4f; (3.23) would give %.3f at the final void ratio (%s)." % (
                  ini["void_ratio"], n_323, n_dem, ini["Z_mech"], verdict(n_323, n_dem), ser[0]["Z"], end["Z"],
                  ser[0]["void_ratio"], end["void_ratio"], N_of_nu(end["void_ratio"]),
                  "against the DEM's %.3f: %s" % (end["Z"], verdict(N_of_nu(end["void_ratio"]), end["Z"])))
              + (" Z and ν move the same way, against (3.23)'s slope." if (end["Z"] - ser[0]["Z"]) * (end["void_ratio"] - ser[0]["void_ratio"]) > 0
                 else " Z and ν move in opposite directions, as (3.23)'s slope says."),
              "2. **Stress ratio.** The DEM peaks at σ22/σ11 = %.3f at γ = %.4f and ends at %.3f (γ = %.4f). "
              "The model: %.3f (a) / %.3f (b) at the DEM's peak strain and %.3f / %.3f at the end: "
              "%s at the peak, %s at the end. %s" % (
                  pk["stress_ratio"], pk["gamma"], end["stress_ratio"], end["gamma"], s["ratio_pk"]["a"],
                  s["ratio_pk"]["b"], s["ratio_end"]["a"], s["ratio_end"]["b"],
                  verdict(s["ratio_pk"]["b"], pk["stress_ratio"]), verdict(s["ratio_end"]["b"], end["stress_ratio"]),
                  monotone(c["models"]["b"]["path"])),
              "3. **Volume.** Over the last quarter of the test the DEM %s (d ln(A/A₀)/dγ = %.3f); %s." % (
                  "dilates" if s["dil"] > 0 else "compacts", s["dil"],
                  ("the model %s (%.3f (a), %.3f (b)): %s" % (
                      "dilates" if s["mdil"]["b"] > 0 else "compacts", s["mdil"]["a"], s["mdil"]["b"],
                      "the sign agrees" if (s["dil"] > 0) == (s["mdil"]["b"] > 0) else "the sign differs"))
                  if math.isfinite(s["mdil"]["b"]) else "the model's path (b) stops before the last quarter: no comparison"),
              "4. **Anisotropies at the DEM's peak** (model (b)): contact normals a_c %.3f against %.3f, directions %s; "
              "normal force a_n %.3f against %.3f (%s), directions %s; tangential force a_t %.3f against %.3f (%s), "
              "directions %s." % (
                  m_pk["a_c"], pk["a_c"], dverdict(m_pk["theta_c"], pk["theta_c"]) if m_pk["a_c"] > 1e-6 else "(the model has none yet)",
                  m_pk["a_n"], pk["a_n"], verdict(m_pk["a_n"], pk["a_n"]), dverdict(m_pk["theta_n"], pk["theta_n"]),
                  m_pk["a_t"], pk["a_t"], verdict(m_pk["a_t"], pk["a_t"]), dverdict(m_pk["theta_t"], pk["theta_t"])),
              "5. **Stiffness.** Secant dσ22/dε22 over the first output interval (γ ≤ %.4f): DEM %.4g N/m, model (b) "
              "%.4g N/m: %s. The model's tangent at the start is %.4g N/m (`shearband path`)." % (
                  ser[1]["gamma"], (ser[1]["s22"] - ser[0]["s22"]) / (ser[1]["eps22"] - ser[0]["eps22"]),
                  (interp(c["models"]["b"]["path"], "sigma22", ser[1]["gamma"]) - c["models"]["b"]["path"][0]["sigma22"])
                  / (interp(c["models"]["b"]["path"], "e22", ser[1]["gamma"])),
                  verdict((interp(c["models"]["b"]["path"], "sigma22", ser[1]["gamma"]) - c["models"]["b"]["path"][0]["sigma22"])
                          / (interp(c["models"]["b"]["path"], "e22", ser[1]["gamma"])),
                          (ser[1]["s22"] - ser[0]["s22"]) / (ser[1]["eps22"] - ser[0]["eps22"])),
                  c["models"]["b"]["path"][0]["dsigma22/de22"]),
              "6. **Sliding.** Fraction of contacts sliding at the DEM's peak: DEM %.3f, model %.3f; at the end DEM %.3f, "
              "model %.3f. Sliding by direction: see the figure and the bins listed above; the model's sliding "
              "regions are exact mode regions (fraction 0 or 1 in each direction), the DEM's sliding is a fraction "
              "of the contacts of each direction. Of the DEM's sliding contacts, the fraction with the model's sign "
              "for their direction (− below 90°, + above; 0.5 = no preference): %s." % (
                  pk["sliding_fraction"], m_pk["sliding_fraction"], end["sliding_fraction"], m_end["sliding_fraction"],
                  ", ".join("%.2f at γ = %.4f" % (sign_agreement(c["bins"], ser[i]["step"]), ser[i]["gamma"])
                            for i in c["picks"])),
              ""]
    sg = [sign_agreement(c["bins"], c["series"][i]["step"]) for c in cases for i in c["picks"]]
    zr = [N_of_nu(r["void_ratio"]) / r["Z"] for c in cases for r in (c["series"][0], c["series"][-1])]
    pk_ratio = [c["summary"]["ratio_pk"]["b"] / c["summary"]["pk"]["stress_ratio"] for c in cases]
    dil_sign = [(c["summary"]["dil"] > 0) == (c["summary"]["mdil"]["b"] > 0) for c in cases
                if math.isfinite(c["summary"]["mdil"]["b"])]
    L += ["### Where the model agrees and where not", "",
          "Over the detailed runs (numbers above): the model's σ22/σ11 at the DEM's peak strain is %s times the" % (
              ", ".join("%.2f" % x for x in pk_ratio)),
          "DEM's (mapping (b)); the sign of the dilatancy over the last quarter %s; (3.23) at the DEM's own void" % (
              ("agrees in every run that has a model value" if all(dil_sign) else "differs in %d of %d runs with a model value" % (
                  dil_sign.count(False), len(dil_sign))) if dil_sign else "has no model value in any run (the paths stop earlier)"),
          "ratio gives %.2f–%.2f times the DEM's Z at the start and the end; of the DEM's sliding contacts %.0f–%.0f %%" % (
              min(zr), max(zr), 100 * min(sg), 100 * max(sg)),
          "have the model's sign for their direction (0.5 = no preference). The headline table gives the spread over",
          "the seeds. A candidate cause of the differences, not tested here: the affine kinematics (3.14)–(3.16),",
          "under which every contact follows the mean strain (the DEM's non-affine displacements are not measured",
          "on this page). Not fitted, not tuned: the model runs once per mapping at each run's parameters.", ""]
    L += closing_note(every) + ["### Not done", ""]
    if walled:
        L += ["- k_s ≠ k_ns (one rolling stiffness in YADE's law), χ ≠ 0 (the DEM starts isotropic) and other",
              "  confinements or void ratios than the runs above.", ""]
        return L
    L += ["- The walled specimens (the band) with rolling resistance: no finished run in verification/dem/runs/walled_s<seed>",
          "  (`scripts/dem.sh --walled-only`; each run saves its state and resumes). The earlier walled run",
          "  (verification/dem/runs/walled_free_rolling, the discs rolling freely) is not compared here.",
          "- k_s ≠ k_ns (one rolling stiffness in YADE's law), χ ≠ 0 (the DEM starts isotropic) and other",
          "  confinements or void ratios than the runs above.", ""]
    return L


def main():
    if len(sys.argv) < 5:
        die("usage: python3 -m verification.reports.dem_report SHEARBAND REPORT PLOTDIR RUNDIR [RUNDIR ...]")
    exe, report, plotdir, runs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
    if not os.access(exe, os.X_OK):
        die("%s is not an executable (build: cmake --build --preset release)" % exe)
    started = time.time()
    os.makedirs(plotdir, exist_ok=True)
    walled = [r for r in runs if json.load(open(os.path.join(r, "run.json")))["program"].endswith("walled_biaxial.py")]
    # the runs under the other contact laws (issue 22): their own section, beside the paper law's
    laws = [r for r in runs if r not in walled and law_sets(json.load(open(os.path.join(r, "run.json"))))]
    runs = [r for r in runs if r not in laws]
    # a run without rolling_check is from before issue 20 (the discs rolled freely): a contrast only
    free = [r for r in runs if r not in walled and "rolling_check" not in json.load(open(os.path.join(r, "run.json")))]
    seen = set()
    cases = []
    for r in runs:
        if r not in walled and r not in free:
            g = group(os.path.basename(os.path.normpath(r)))
            cases.append(analyse(exe, r, micro=g not in seen))   # the first seed of a case: its detailed section
            seen.add(g)
    contrast = {}
    for r in free:
        c = analyse(exe, r, micro=False, model=False)
        contrast[group(c["name"]).replace("_free_rolling", "")] = c
    L = write_report(cases, report, plotdir, started, contrast)
    L += findings(cases, bool(walled))
    rel = os.path.relpath(plotdir, os.path.dirname(os.path.abspath(report)))
    if laws:
        from verification.reports import dem_laws_report  # imports this module
        L += dem_laws_report.section(exe, laws, cases, plotdir, rel)
    if walled:
        from verification.reports import dem_walled_report  # the band
        res = []
        for r in walled:
            lines, rr = dem_walled_report.section(r, plotdir, rel, exe)
            L += lines
            res.append(rr)
        L += dem_walled_report.summary(res)
    d = os.path.dirname(os.path.abspath(report))
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".tmp_")
    with os.fdopen(fd, "w") as f:
        f.write("\n".join(L) + "\n")
    os.replace(tmp, report)
    print("dem_report: wrote %s and %d plots in %s" % (report, 4 * sum(1 for c in cases if c.get("detailed")), plotdir))


if __name__ == "__main__":
    main()
