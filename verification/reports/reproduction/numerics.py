"""Numerics on the outputs: the bifurcation curve, band statistics, angles, polar CSVs, profiles."""
import math

from verification.reports.common import NAN, finite
from verification.reports.reproduction.outputs import col


def curve_minimum(rows):
    """(inclination, gamma, index, n_finite, interior) of the sampled bifurcation curve."""
    th = col(rows, "inclination_deg")
    g = col(rows, "gamma")
    idx = [i for i, v in enumerate(g) if finite(v)]
    if not idx:
        return NAN, NAN, None, 0, False
    i = min(idx, key=lambda k: g[k])
    interior = i != idx[0] and i != idx[-1] and g[idx[0]] > g[i] and g[idx[-1]] > g[i]
    return th[i], g[i], i, len(idx), interior


def interp(xs, ys, x):
    """Linear interpolation of y at x on a monotone x list (finite pairs only); NaN outside."""
    pts = [(a, b) for a, b in zip(xs, ys) if finite(a) and finite(b)]
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        if (x0 - x) * (x1 - x) <= 0 and x1 != x0:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    if pts and abs(pts[-1][0] - x) < 1e-12:
        return pts[-1][1]
    return NAN


def band_stats(rows):
    """Numbers of one band_evolution CSV."""
    g = col(rows, "gamma")
    t = col(rows, "thickness_diameters")
    pts = [(a, b) for a, b in zip(g, t) if finite(a) and finite(b)]
    if not pts:
        return None
    g_end, t_end = pts[-1]
    t_back = interp([p[0] for p in pts], [p[1] for p in pts], g_end - 0.05)
    rel = (t_end - t_back) / t_back if finite(t_back) and t_back != 0 else NAN
    diffs = [b1 - b0 for (_, b0), (_, b1) in zip(pts, pts[1:])]
    return {
        "gamma_end": g_end,
        "t_end": t_end,
        "t_back": t_back,
        "rel_last": rel,
        "t_min": min(p[1] for p in pts),
        "t_initial": pts[0][1],
        "monotone_decreasing": all(d <= 0 for d in diffs),
        "t_at": lambda x: interp([p[0] for p in pts], [p[1] for p in pts], x),
        "nan_rows": sum(1 for a, b in zip(g, t) if not finite(b)),
    }


def on_grid(g, dg):
    """True if gamma is (to roundoff) a point k*path_dgamma of the path grid that brackets crossings."""
    if not (finite(g) and finite(dg)) or g <= 0 or dg <= 0:
        return False
    k = round(g / dg)
    return k >= 1 and abs(g - k * dg) <= 1e-12 * max(1.0, g)


def circ_dist180(a, b):
    """Angular distance between two axes (mod 180°), in [0, 90]."""
    d = (a - b) % 180.0
    return min(d, 180.0 - d)


def wrap180(a):
    """Signed angle in (-90, 90] for an axis difference."""
    a = (a + 90.0) % 180.0 - 90.0
    return 90.0 if a == -90.0 else a


class Polar:
    """One polar CSV: per direction theta f_n, f_t, mode."""

    def __init__(self, rows, chi=0.0):
        self.th = col(rows, "theta_deg")
        self.fn = col(rows, "f_n")
        self.ft = col(rows, "f_t")
        self.fns = col(rows, "fn_scaled")
        self.mode = [r.get("mode", "") for r in rows]
        self.n = len(rows)
        self.dth = 360.0 / self.n if self.n else NAN
        self.w = [1.0 + chi * math.cos(2 * math.radians(t)) for t in self.th]
        self.contact = [m != "none" for m in self.mode]

    def lost_fraction(self):
        tot = sum(self.w)
        return sum(w for w, c in zip(self.w, self.contact) if not c) / tot

    def fraction(self, mode):
        return sum(1 for m in self.mode if m == mode) / self.n

    def arcs(self, flags):
        """Cyclic runs of True: list of (centre_deg, width_deg)."""
        n = self.n
        if all(flags):
            return [(NAN, 360.0)]
        if not any(flags):
            return []
        start = next(i for i in range(n) if not flags[i])  # a False index: runs do not wrap past it
        out = []
        i = 1
        while i <= n:
            k = (start + i) % n
            if flags[k]:
                j = i
                while j <= n and flags[(start + j) % n]:
                    j += 1
                length = j - i
                first = self.th[(start + i) % n]
                centre = (first + (length - 1) * self.dth / 2.0) % 360.0
                out.append((centre, length * self.dth))
                i = j
            else:
                i += 1
        return out

    def principal_fn(self):
        """Major axis (deg, in [0, 180)) of the fabric-weighted tensor sum |f_n| n n."""
        txx = tyy = txy = 0.0
        for t, f, w in zip(self.th, self.fn, self.w):
            c, s = math.cos(math.radians(t)), math.sin(math.radians(t))
            a = abs(f) * w
            txx += a * c * c
            tyy += a * s * s
            txy += a * c * s
        return (0.5 * math.degrees(math.atan2(2 * txy, txx - tyy))) % 180.0

    def argmax_fn(self):
        i = max(range(self.n), key=lambda k: abs(self.fn[k]))
        return self.th[i] % 180.0, abs(self.fn[i])

    def contact_centre(self):
        """Centre (mod 180) of the contact arcs, the widest first."""
        arcs = self.arcs(self.contact)
        if not arcs:
            return NAN
        return max(arcs, key=lambda a: a[1])[0] % 180.0

    def ft_lobes(self):
        a = [abs(v) for v in self.ft]
        m = max(a) if a else 0.0
        tol = 1e-9 * m
        n = self.n
        return sum(1 for i in range(n) if a[i] > tol and a[i] > a[i - 1] and a[i] >= a[(i + 1) % n])

    def ft_sign_changes(self):
        m = max(abs(v) for v in self.ft) if self.ft else 0.0
        signs = [1 if v > 0 else -1 for v in self.ft if abs(v) > 1e-9 * m]
        return sum(1 for i in range(len(signs)) if signs[i] != signs[i - 1]) if signs else 0

    def at(self, angle):
        """Index of the sample nearest to the direction angle (deg, on the full circle)."""
        def d360(t):
            d = (t - angle) % 360.0
            return min(d, 360.0 - d)
        return min(range(self.n), key=lambda k: d360(self.th[k]))


def profile_width(y, w, frac):
    """Full width (same unit as y) where |omega| >= frac * max|omega|, from the centre out."""
    a = [abs(v) for v in w]
    m = max(a)
    thr = frac * m
    i0 = a.index(m)
    for i in range(i0 + 1, len(a)):
        if a[i] < thr:
            y0, y1, a0, a1 = y[i - 1], y[i], a[i - 1], a[i]
            yc = y0 + (y1 - y0) * (a0 - thr) / (a0 - a1) if a0 != a1 else y1
            return 2.0 * yc
    return NAN  # never drops below: wider than the grid
