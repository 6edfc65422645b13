"""The DEM reports' formulas and comparison rules (DEM.md): the coordination number of the void
ratio, the two agreement rules, and the onset and critical-state rules of issue 20, shared by
dem_report and dem_walled_report."""
import math


def N_of_nu(nu):
    """Coordination number of the void ratio, MODEL.md (3.23)."""
    sq3 = math.sqrt(3.0)
    return (36 - 4 * math.pi * sq3 - math.pi ** 2 * (1 + nu)) / (6 - math.pi * sq3)


def nu_of_N(N):
    """(3.23) inverted: the void ratio whose coordination number is N."""
    sq3 = math.sqrt(3.0)
    return (36 - 4 * math.pi * sq3 - N * (6 - math.pi * sq3)) / math.pi ** 2 - 1


# the comparison rules of DEM.md


def agreement(model, dem, missing="no comparison"):
    """A scalar: the model *agrees* within 20 % of the DEM, else *differs* with the factor;
    missing where either value is not finite or the DEM's is 0."""
    if not (math.isfinite(model) and math.isfinite(dem)) or dem == 0:
        return missing
    r = model / dem
    return "agrees" if abs(r - 1) <= 0.2 else "differs (model/DEM = %.2f)" % r


def direction_agreement(a, b, digits=0):
    """Two directions in degrees (mod 180): agree within 15°."""
    d = abs((a - b + 90) % 180 - 90)
    return ("agrees" if d <= 15 else "differs") + " (%.*f° apart)" % (digits, d)


# the rules of issue 20
# Fixed, and committed, before the runs with rolling resistance were made (issue 20 item 4); the
# reports apply them as written and show the earlier onset rule beside.
ONSET_CONTRAST = 3.0        # a band's contrast (index - 1) at least 3 times the shuffled field's
ONSET_DIRECTION_DEG = 10.0  # folded inclinations (a band and its conjugate alike) within 10°


def band_strong(r, key='index', shuffled='index_shuffled'):
    """A measured band stands out of noise: contrast at least ONSET_CONTRAST times the same field
    shuffled among the discs."""
    return (r[key] - 1) >= ONSET_CONTRAST * (r[shuffled] - 1)


def onset_issue20(band, accumulated):
    """The onset of localisation (rule of issue 20). band: the intervals' rows (index,
    index_shuffled, inclination_deg: folded into [0°, 90°]); accumulated: the band of the field
    accumulated from the start of the test to its end (index, index_shuffled, inclination_deg).
    No band when the accumulated field has none (band_strong fails). Otherwise an interval shows
    the band when it is strong and within ONSET_DIRECTION_DEG of the accumulated band's
    inclination; the onset is the first interval that shows it from which on at least half of
    the intervals to the end show it. Returns (interval index or None, the per-interval flags)."""
    if not band_strong(accumulated):
        return None, [False] * len(band)
    ref = accumulated['inclination_deg']
    hit = [band_strong(r) and abs(r['inclination_deg'] - ref) <= ONSET_DIRECTION_DEG for r in band]
    first = next((k for k in range(len(band)) if hit[k] and 2 * sum(hit[k:]) >= len(band) - k), None)
    return first, hit


# A critical state: over the last quarter of the test's gamma the least-squares drifts (slope x the
# window) of the void ratio, the coordination number and the stress ratio (relative) below these.
CRITICAL_DRIFT = {'void_ratio': 0.005, 'Z': 0.05, 'stress_ratio': 0.05}


def critical_state(rows, window=0.25):
    """rows: series rows (gamma, void_ratio, Z or absent, stress_ratio). Returns the drifts over the
    last `window` of the gamma range, the means there, and whether every drift is below
    CRITICAL_DRIFT (the stress ratio's relative to its mean)."""
    g_end = rows[-1]['gamma']
    g0 = rows[0]['gamma'] + (1 - window) * (g_end - rows[0]['gamma'])
    w = [r for r in rows if r['gamma'] >= g0]
    out = {'gamma_from': g0, 'gamma_to': g_end, 'n': len(w)}
    ok = len(w) >= 3
    for k, tol in CRITICAL_DRIFT.items():
        if k not in w[0]:
            continue
        gm = sum(r['gamma'] for r in w) / len(w)
        vm = sum(r[k] for r in w) / len(w)
        sgg = sum((r['gamma'] - gm) ** 2 for r in w)
        slope = sum((r['gamma'] - gm) * (r[k] - vm) for r in w) / sgg if sgg > 0 else float('nan')
        drift = slope * (g_end - g0)
        rel = drift / vm if k == 'stress_ratio' else drift
        out[k] = {'mean': vm, 'drift': drift, 'flat': abs(rel) <= tol}
        ok = ok and abs(rel) <= tol
    out['critical'] = ok
    return out
