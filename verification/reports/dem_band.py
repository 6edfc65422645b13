#!/usr/bin/env python3
"""The band of the walled DEM specimen (issue 13): measured from YADE's particle snapshots.

    python3 -m verification.reports.dem_band RUNDIR OUTDIR      (from the repository root)

RUNDIR is a run of verification/dem/walled_biaxial.py (run.json, series.csv, particles_<k>.csv:
id, x, y, r and the displacement ux, uy and rotation rot since the start of the test). For each
interval between two snapshots:
  * every disc's incremental displacement gradient G_ab = d(Δu_a)/dx_b, a least-squares plane
    through the increments of the discs whose centres lie within FIT_RADIUS mean diameters;
    from it the shear strain increment Δγ = sqrt((G11 - G22)^2 + (G12 + G21)^2) and the
    continuum rotation ΔΩ = (G21 - G12)/2 (MODEL.md (3.12): ε_ab = u_a,b + e_ab3 ω, so
    ω - Ω = (ε12 - ε21)/2 is the rotation of the discs relative to the continuum);
  * the band: the straight line of largest contrast of Δγ (profile in slices half a mean
    diameter wide across the direction φ, φ scanned in 1° steps; contrast = largest slice mean
    - median slice mean), its thickness the full width at half contrast (linear between slices),
    in mean diameters. Discs closer than FIT_RADIUS to a wall are left out of the profiles (their
    planes are one-sided);
  * the localisation index (largest slice value / median) beside the same measure of the field
    shuffled among the discs (no band by construction: what noise alone gives);
  * inside the band (|distance| <= half the thickness) and outside: mean Δγ, Δω, ΔΩ.
And the same band measure on the fields accumulated from the start of the test to each snapshot
(issue 20), in the snapshot's configuration: the shear strain γ and continuum rotation Ω of the
displacement since the start, the discs' rotation ω since the start, and the void ratio of the
slices across the band (the discs' exact areas between the slice edges); their profiles at the
last snapshot (slice medians, as the paper's Figs. 6 and 9 and the layer's profiles).
Writes OUTDIR/band.csv (one row per interval), OUTDIR/band_accumulated.csv (one row per
snapshot), OUTDIR/band_accumulated_profiles.csv (distance across the band in diameters, γ, ω,
Ω, void ratio of the slices at the last snapshot), OUTDIR/band_accumulated_field.csv.gz (x, y,
γ, ω accumulated to the last snapshot, discs inside the measure's box), OUTDIR/band_fields.csv.gz (x, y, Δγ, Δω of three
intervals for the pictures), OUTDIR/band_profiles.csv (the profiles across the band of every
interval) and OUTDIR/band_resolution.json (the measure applied to synthetic bands of known
thickness on the specimen's discs: what the fit radius does to a thickness). numpy only.
"""
import csv, functools, gzip, json, math, os, sys

import numpy as np

from verification.reports import common
from verification.reports.common import read_csv

die = functools.partial(common.die, "dem_band")

FIT_RADIUS = 1.5   # mean diameters: about 7 neighbours in the plane fit, the smallest that stays
                   # well posed for every disc
SLICE = 0.5        # mean diameters per profile slice


def load(path):
    """A snapshot as arrays sorted by id."""
    rows = read_csv(path)
    if not rows:
        die("%s holds no discs" % path)
    a = {k: np.array([float(r[k]) for r in rows]) for k in ("id", "x", "y", "r", "ux", "uy", "rot")}
    order = np.argsort(a["id"])
    return {k: v[order] for k, v in a.items()}


def pairs_within(x, y, radius):
    """All (i, j), i != j, with centre distance <= radius (cell lists)."""
    cx, cy = np.floor(x / radius).astype(int), np.floor(y / radius).astype(int)
    cells = {}
    for k, key in enumerate(zip(cx.tolist(), cy.tolist())):
        cells.setdefault(key, []).append(k)
    cells = {k: np.array(v) for k, v in cells.items()}
    I, J = [], []
    for (a, b), mine in cells.items():
        near = [cells[(a + da, b + db)] for da in (-1, 0, 1) for db in (-1, 0, 1) if (a + da, b + db) in cells]
        cand = np.concatenate(near)
        d2 = (x[mine, None] - x[None, cand]) ** 2 + (y[mine, None] - y[None, cand]) ** 2
        ii, jj = np.nonzero((d2 <= radius * radius) & (mine[:, None] != cand[None, :]))
        I.append(mine[ii]); J.append(cand[jj])
    return np.concatenate(I), np.concatenate(J)


def gradients(x, y, dux, duy, I, J):
    """Least-squares G per disc from its neighbours and itself (centred moments)."""
    n = len(x)
    ii = np.concatenate([I, np.arange(n)])
    jj = np.concatenate([J, np.arange(n)])
    cnt = np.bincount(ii, minlength=n).astype(float)
    def mean(v):
        return np.bincount(ii, weights=v[jj], minlength=n) / cnt
    mx, my, mu, mv = mean(x), mean(y), mean(dux), mean(duy)
    X, Y = x[jj] - mx[ii], y[jj] - my[ii]
    U, V = dux[jj] - mu[ii], duy[jj] - mv[ii]
    s = lambda w: np.bincount(ii, weights=w, minlength=n)
    Sxx, Sxy, Syy = s(X * X), s(X * Y), s(Y * Y)
    Sux, Suy, Svx, Svy = s(U * X), s(U * Y), s(V * X), s(V * Y)
    det = Sxx * Syy - Sxy * Sxy
    ok = det > 1e-6 * (Sxx + Syy) ** 2
    det = np.where(ok, det, np.nan)
    G11 = (Sux * Syy - Suy * Sxy) / det   # du/dx
    G12 = (Suy * Sxx - Sux * Sxy) / det   # du/dy
    G21 = (Svx * Syy - Svy * Sxy) / det   # dv/dx
    G22 = (Svy * Sxx - Svx * Sxy) / det   # dv/dy
    return G11, G12, G21, G22


def smooth(v, I, J):
    """Mean of v over each disc and its neighbours (the pairs of the fit): the plane fits of
    neighbouring discs share most of their discs, so this costs little resolution and removes
    the scatter of single fits."""
    n = len(v)
    ii = np.concatenate([I, np.arange(n)])
    jj = np.concatenate([J, np.arange(n)])
    ok = np.isfinite(v[jj])
    return np.bincount(ii[ok], weights=v[jj][ok], minlength=n) / np.maximum(np.bincount(ii[ok], minlength=n), 1)


def profile(x, y, v, phi_deg, width, centre):
    """Slice medians of v across the direction phi (signed distance d from the line through
    centre); medians, since a few rearranging discs give local strain increments far above the
    band's. Slices with fewer discs than half the median count (the corners) are left out."""
    ph = math.radians(phi_deg)
    d = -(x - centre[0]) * math.sin(ph) + (y - centre[1]) * math.cos(ph)
    k = np.floor(d / width).astype(int)
    order = np.argsort(k, kind="stable")
    ks, vs = k[order], v[order]
    starts = np.flatnonzero(np.r_[True, ks[1:] != ks[:-1]])
    groups = np.split(vs, starts[1:])
    cnt = np.array([len(g) for g in groups])
    keep = cnt >= max(3, 0.5 * np.median(cnt))
    s = (ks[starts][keep] + 0.5) * width
    m = np.array([np.median(g) for g, kp in zip(groups, keep) if kp])
    return s, m, d


def half_width(s, m, j, level):
    """Full width of the profile (s, m) around its slice j above level (linear between slices)."""
    lo = j
    while lo > 0 and m[lo - 1] > level:
        lo -= 1
    hi = j
    while hi < len(m) - 1 and m[hi + 1] > level:
        hi += 1
    left = s[lo] - (s[lo] - s[lo - 1]) * (m[lo] - level) / (m[lo] - m[lo - 1]) if lo > 0 else s[lo]
    right = s[hi] + (s[hi + 1] - s[hi]) * (m[hi] - level) / (m[hi] - m[hi + 1]) if hi < len(m) - 1 else s[hi]
    return right - left, 0.5 * (left + right)


def find_band(x, y, v, dbar, centre, slice_=SLICE):
    """The band of the field v at (x, y): direction phi (degrees from X1), thickness (FWHM, in dbar),
    offset of its centre line from centre, localisation index, and every point's signed distance
    from the line through centre at that direction (dist). slice_: the slice width in dbar
    (on a grid of cells, at least the cell size)."""
    best = None
    for phi in range(180):
        s, m, d = profile(x, y, v, phi, slice_ * dbar, centre)
        med = float(np.median(m))
        j = int(np.argmax(m))
        if best is None or m[j] - med > best["contrast"]:
            best = {"phi": phi, "contrast": float(m[j] - med), "median": med, "peak": float(m[j]), "s": s, "m": m, "j": j,
                    "dist": d}
    w, mid = half_width(best["s"], best["m"], best["j"], best["median"] + 0.5 * best["contrast"])
    best["thickness"] = w / dbar
    best["offset"] = mid
    best["inclination"] = best["phi"] if best["phi"] <= 90 else 180 - best["phi"]
    best["index"] = best["peak"] / best["median"] if best["median"] > 0 else float("nan")
    return best


def strip_void_ratio(x, y, r, phi_deg, width, centre, box):
    """The void ratio of slices `width` wide across the direction phi (signed distance d from the
    line through centre, as profile()), inside the rectangle box = (x0, x1, y0, y1): the slice's
    area in the box over the area of the discs (centres in the box) that lies between its two
    edge lines (the exact disc-strip intersection: smooth, where a count of centres in slices half
    a diameter wide would scatter by tens of per cent). Discs across the box's edge count whole:
    a bias of about a disc per slice end. Slices shorter than half the box's smaller side are
    left out (the corners). Returns (slice centres, void ratios)."""
    ph = math.radians(phi_deg)
    nx, ny = -math.sin(ph), math.cos(ph)
    d = (x - centre[0]) * nx + (y - centre[1]) * ny

    def below(h):     # each disc's area on the side d' <= h of a line at h from its centre
        h = np.clip(h, -r, r)
        return r * r * np.arccos(-h / r) + h * np.sqrt(r * r - h * h)

    def clip_area(lo, hi):   # the box cut to lo <= (p - centre).n <= hi (Sutherland-Hodgman, shoelace)
        poly = [(box[0], box[2]), (box[1], box[2]), (box[1], box[3]), (box[0], box[3])]
        for sgn, c in ((1.0, lo), (-1.0, -hi)):
            f = [sgn * ((px - centre[0]) * nx + (py - centre[1]) * ny) - c for px, py in poly]
            out = []
            for j in range(len(poly)):
                p0, p1, f0, f1 = poly[j], poly[(j + 1) % len(poly)], f[j], f[(j + 1) % len(poly)]
                if f0 >= 0:
                    out.append(p0)
                if (f0 >= 0) != (f1 >= 0):
                    t = f0 / (f0 - f1)
                    out.append((p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1])))
            poly = out
            if not poly:
                return 0.0
        n = len(poly)
        return 0.5 * abs(sum(poly[j][0] * poly[(j + 1) % n][1] - poly[(j + 1) % n][0] * poly[j][1] for j in range(n)))

    s, e = [], []
    for k in range(int(math.floor((d - r).min() / width)), int(math.floor((d + r).max() / width)) + 1):
        lo, hi = k * width, (k + 1) * width
        solid = float(np.sum(below(hi - d) - below(lo - d)))
        area = clip_area(lo, hi)
        if solid > 0 and area >= 0.5 * width * min(box[1] - box[0], box[3] - box[2]):
            s.append((k + 0.5) * width)
            e.append(area / solid - 1.0)
    return np.array(s), np.array(e)


def accumulated(a, b, dbar, seed, with_profiles=False):
    """The band of the fields accumulated from state a (the start of the test) to state b, in b's
    configuration: γ and Ω = (G21 - G12)/2 of the least-squares gradient of the displacement since
    a, the discs' rotation ω since a, and the void ratio of slices across the band
    (strip_void_ratio). Returns the band's row and, with with_profiles, the profiles across it
    (distance from its centre line in dbar)."""
    x, y = b["x"], b["y"]
    I, J = pairs_within(x, y, FIT_RADIUS * dbar)
    G11, G12, G21, G22 = gradients(x, y, b["ux"] - a["ux"], b["uy"] - a["uy"], I, J)
    g = smooth(np.sqrt((G11 - G22) ** 2 + (G12 + G21) ** 2), I, J)
    Om = smooth(0.5 * (G21 - G12), I, J)
    om = b["rot"] - a["rot"]
    margin = FIT_RADIUS * dbar
    box = (x.min() + margin, x.max() - margin, y.min() + margin, y.max() - margin)
    inner = ((x > box[0]) & (x < box[1]) & (y > box[2]) & (y < box[3]) & np.isfinite(g) & np.isfinite(Om))
    centre = (float(np.mean(x[inner])), float(np.mean(y[inner])))
    xi, yi = x[inner], y[inner]
    bd = find_band(xi, yi, g[inner], dbar, centre)
    b0 = find_band(xi, yi, np.random.default_rng(seed).permutation(g[inner]), dbar, centre)
    inb = np.abs(bd["dist"] - bd["offset"]) <= 0.5 * bd["thickness"] * dbar
    v = {"gamma": g[inner], "omega": om[inner], "Omega": Om[inner]}
    row = {"phi_deg": bd["phi"], "inclination_deg": bd["inclination"], "thickness_diameters": bd["thickness"],
           "index": bd["index"], "index_shuffled": b0["index"], "discs_in_band": int(np.sum(inb))}
    for k, arr in v.items():
        row[k + "_band"] = float(np.mean(arr[inb])) if np.any(inb) else float("nan")
        row[k + "_outside"] = float(np.mean(arr[~inb])) if np.any(~inb) else float("nan")
    # profiles: slice medians of γ, ω, Ω; the slices' void ratio; distances from the band's centre line
    cols = {k: profile(xi, yi, arr, bd["phi"], SLICE * dbar, centre)[:2] for k, arr in v.items()}
    cols["void_ratio"] = strip_void_ratio(xi, yi, b["r"][inner], bd["phi"], SLICE * dbar, centre, box)
    cols = {k: dict(zip(np.round((s_ - bd["offset"]) / dbar, 6).tolist(), m_.tolist())) for k, (s_, m_) in cols.items()}
    ins = {dd: abs(dd) <= 0.5 * bd["thickness"] for dd in cols["void_ratio"]}
    ev_in = [q for dd, q in cols["void_ratio"].items() if ins[dd]]
    ev_out = [q for dd, q in cols["void_ratio"].items() if not ins[dd]]
    row["void_ratio_band"] = float(np.mean(ev_in)) if ev_in else float("nan")
    row["void_ratio_outside"] = float(np.median(ev_out)) if ev_out else float("nan")
    if not with_profiles:
        return row, None
    prof = [dict({"distance_diameters": d}, **{k: cols[k].get(d, float("nan")) for k in cols}) for d in sorted(cols["gamma"])]
    return row, (prof, (xi, yi, v["gamma"], v["omega"]))


def synthetic_resolution(x, y, I, J, dbar, centre):
    """The measure on synthetic simple-shear bands at 60° whose shear strain has a Gaussian
    profile of full width at half maximum t (t = 0: a slip line), on the specimen's discs: what
    it reports for t."""
    out = []
    ph = math.radians(60.0)
    tx, ty = math.cos(ph), math.sin(ph)
    d = -(x - centre[0]) * ty + (y - centre[1]) * tx
    erf = np.frompyfunc(math.erf, 1, 1)
    for t in (0.0, 1.0, 2.0, 4.0, 8.0):
        sig = t * dbar / (2.0 * math.sqrt(2.0 * math.log(2.0)))
        ramp = (np.where(d > 0, 1.0, 0.0) if t == 0 else
                0.5 * (1.0 + erf(d / (math.sqrt(2.0) * sig)).astype(float))) * 0.01 * dbar
        G11, G12, G21, G22 = gradients(x, y, ramp * tx, ramp * ty, I, J)
        dg = smooth(np.sqrt((G11 - G22) ** 2 + (G12 + G21) ** 2), I, J)
        b = find_band(x, y, dg, dbar, centre)
        out.append({"true_thickness": t, "measured_thickness": b["thickness"], "inclination": b["inclination"]})
    return out


def main():
    if len(sys.argv) != 3:
        die("usage: python3 -m verification.reports.dem_band RUNDIR OUTDIR")
    rundir, outdir = sys.argv[1], sys.argv[2]
    meta = json.load(open(os.path.join(rundir, "run.json")))
    snaps = meta["snapshots"]
    if len(snaps) < 3:
        die("%s has %d snapshots (need >= 3)" % (rundir, len(snaps)))
    os.makedirs(outdir, exist_ok=True)
    P = [load(os.path.join(rundir, s["file"])) for s in snaps]
    dbar = 2.0 * float(np.mean(P[0]["r"]))
    zero = {k: (np.zeros_like(P[0][k]) if k in ("ux", "uy", "rot") else P[0][k]) for k in P[0]}
    # the state at the start of the test: positions less the first snapshot's displacements
    zero["x"], zero["y"] = P[0]["x"] - P[0]["ux"], P[0]["y"] - P[0]["uy"]
    states = [zero] + P
    gammas = [0.0] + [s["gamma"] for s in snaps]
    rows, profiles, fields = [], [], {}
    plot_at = sorted({len(P) // 4, len(P) // 2, len(P) - 1})
    for k in range(1, len(states)):
        a, b = states[k - 1], states[k]
        x, y = a["x"], a["y"]
        I, J = pairs_within(x, y, FIT_RADIUS * dbar)
        dux, duy, drot = b["ux"] - a["ux"], b["uy"] - a["uy"], b["rot"] - a["rot"]
        G11, G12, G21, G22 = gradients(x, y, dux, duy, I, J)
        dg = smooth(np.sqrt((G11 - G22) ** 2 + (G12 + G21) ** 2), I, J)
        dOm = 0.5 * (G21 - G12)
        inner = ((x - x.min() > FIT_RADIUS * dbar) & (x.max() - x > FIT_RADIUS * dbar) &
                 (y - y.min() > FIT_RADIUS * dbar) & (y.max() - y > FIT_RADIUS * dbar) & np.isfinite(dg))
        centre = (float(np.mean(x[inner])), float(np.mean(y[inner])))
        bd = find_band(x[inner], y[inner], dg[inner], dbar, centre)
        rng = np.random.default_rng(k)
        b0 = find_band(x[inner], y[inner], rng.permutation(dg[inner]), dbar, centre)
        band = np.abs(bd["dist"] - bd["offset"]) <= 0.5 * bd["thickness"] * dbar
        xi = {key: v[inner] for key, v in (("dg", dg), ("drot", drot), ("dOm", dOm))}
        def mean(v, sel):
            return float(np.mean(v[sel])) if np.any(sel) else float("nan")
        rows.append({
            "interval": k, "gamma_from": gammas[k - 1], "gamma_to": gammas[k], "phi_deg": bd["phi"],
            "inclination_deg": bd["inclination"], "thickness_diameters": bd["thickness"],
            "index": bd["index"], "index_shuffled": b0["index"], "discs_in_band": int(np.sum(band)),
            "dgamma_band": mean(xi["dg"], band), "dgamma_outside": mean(xi["dg"], ~band),
            "domega_band": mean(xi["drot"], band), "domega_outside": mean(xi["drot"], ~band),
            "dOmega_band": mean(xi["dOm"], band), "dOmega_outside": mean(xi["dOm"], ~band),
            "dgamma_global": gammas[k] - gammas[k - 1]})
        for s_, m_ in zip(bd["s"], bd["m"]):
            profiles.append((k, s_ / dbar, m_))
        if k - 1 in plot_at:
            fields[k] = (x, y, dg, drot)
        print("dem_band: interval %d (γ %.4f → %.4f): φ %d°, thickness %.2f d, index %.2f (shuffled %.2f)" % (
            k, gammas[k - 1], gammas[k], bd["phi"], bd["thickness"], bd["index"], b0["index"]), flush=True)
    # the accumulated fields, from the start of the test to each snapshot
    acc_rows = []
    for k in range(1, len(states)):
        row, last = accumulated(states[0], states[k], dbar, 1000 + k, with_profiles=(k == len(states) - 1))
        acc_rows.append(dict({"snapshot": k, "gamma": gammas[k]}, **row))
        if last is not None:
            acc_prof, acc_field = last
        print("dem_band: accumulated to snapshot %d (γ %.4f): φ %d°, thickness %.2f d, index %.2f (shuffled %.2f)" % (
            k, gammas[k], row["phi_deg"], row["thickness_diameters"], row["index"], row["index_shuffled"]), flush=True)
    xe, ye = P[-1]["x"], P[-1]["y"]
    res = synthetic_resolution(xe, ye, *pairs_within(xe, ye, FIT_RADIUS * dbar), dbar,
                               (float(np.mean(xe)), float(np.mean(ye))))
    cols = list(rows[0].keys())
    tmp = os.path.join(outdir, ".band.csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f); w.writerow(cols)
        for r in rows:
            w.writerow([("%.6g" % r[c]) if isinstance(r[c], float) else r[c] for c in cols])
    os.replace(tmp, os.path.join(outdir, "band.csv"))
    for name, table in (("band_accumulated.csv", acc_rows), ("band_accumulated_profiles.csv", acc_prof)):
        tmp = os.path.join(outdir, "." + name + ".tmp")
        with open(tmp, "w", newline="") as f:
            w = csv.writer(f); w.writerow(list(table[0].keys()))
            for r in table:
                w.writerow([("%.6g" % v) if isinstance(v, float) else v for v in r.values()])
        os.replace(tmp, os.path.join(outdir, name))
    tmp = os.path.join(outdir, ".band_profiles.csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f); w.writerow(["interval", "distance_diameters", "dgamma"])
        for r in profiles:
            w.writerow([r[0], "%.4f" % r[1], "%.5g" % r[2]])
    os.replace(tmp, os.path.join(outdir, "band_profiles.csv"))
    tmp = os.path.join(outdir, ".band_fields.csv.gz.tmp")
    with gzip.GzipFile(tmp, "wb", mtime=0) as g:
        g.write(b"interval,x,y,dgamma,domega\n")
        for k, (x, y, dg, dr) in sorted(fields.items()):
            g.write("".join("%d,%.5g,%.5g,%.4g,%.4g\n" % (k, *t) for t in zip(x, y, dg, dr)).encode())
    os.replace(tmp, os.path.join(outdir, "band_fields.csv.gz"))
    tmp = os.path.join(outdir, ".band_accumulated_field.csv.gz.tmp")
    with gzip.GzipFile(tmp, "wb", mtime=0) as g:
        g.write(b"x,y,gamma,omega\n")
        g.write("".join("%.5g,%.5g,%.4g,%.4g\n" % t for t in zip(*acc_field)).encode())
    os.replace(tmp, os.path.join(outdir, "band_accumulated_field.csv.gz"))
    tmp = os.path.join(outdir, ".band_resolution.json.tmp")
    with open(tmp, "w") as f:
        json.dump({"fit_radius_diameters": FIT_RADIUS, "slice_diameters": SLICE, "mean_diameter": dbar,
                   "synthetic": res}, f, indent=1)
    os.replace(tmp, os.path.join(outdir, "band_resolution.json"))
    print("dem_band: %d intervals; synthetic thickness %s; wrote %s" % (
        len(rows), ", ".join("%.0f→%.2f" % (r["true_thickness"], r["measured_thickness"]) for r in res), outdir))


if __name__ == "__main__":
    main()
