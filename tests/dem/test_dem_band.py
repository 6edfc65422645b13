#!/usr/bin/env python3
# ctest dem_band_measure (label dem): verification/reports/dem_band.py's band measure on synthetic fields on a
# jittered triangular lattice of unit spacing (50 x 115 "discs", dbar = 1), no YADE:
#  1. the least-squares displacement gradient is exact on an affine field;
#  2. a Gaussian shear band is found at its inclination, and its measured thickness follows the
#     resolution model the report uses, sqrt(t^2 + s^2) with s the measured width of a slip line;
#  3. the same for the band of the accumulated field (issue 20), and its rotation profile;
#  4. the slices' void ratio on a square lattice, where it is known exactly.
# numpy only; about 3 s.
# Run with the source root on PYTHONPATH (ctest sets it).
import math, sys
import numpy as np

from verification.reports import dem_band as db

failures = []
def check(cond, what):
    if not cond:
        failures.append(what)
        print('FAIL:', what)

rng = np.random.default_rng(1)
pts = [(i + 0.5 * (j % 2) + rng.uniform(-0.15, 0.15), j * math.sqrt(3) / 2 + rng.uniform(-0.15, 0.15))
       for j in range(115) for i in range(50)]
x, y = np.array([p[0] for p in pts]), np.array([p[1] for p in pts])
I, J = db.pairs_within(x, y, db.FIT_RADIUS)
c = (float(np.mean(x)), float(np.mean(y)))

# 1. affine: u = G x + const. Centred moments over ~10 neighbours at coordinates up to 100:
# rounding ~1e-14 of |G|; 1e-12 leaves a margin of 100.
G = np.array([[0.01, -0.003], [0.007, -0.02]])
g = db.gradients(x, y, G[0, 0] * x + G[0, 1] * y + 0.3, G[1, 0] * x + G[1, 1] * y - 0.1, I, J)
err = max(float(np.max(np.abs(g[a] - G.flat[a]))) for a in range(4))
check(err <= 1e-12 * 0.02, 'affine gradient recovered to rounding (max error %g)' % err)

# 2. Gaussian bands (strain profile FWHM t) at three inclinations
def measure(incl, t):
    ph = math.radians(incl)
    tx, ty = math.cos(ph), math.sin(ph)
    d = -(x - c[0]) * ty + (y - c[1]) * tx
    if t == 0:
        r = np.where(d > 0, 1.0, 0.0)
    else:
        sig = t / (2 * math.sqrt(2 * math.log(2)))
        r = 0.5 * (1 + np.array([math.erf(q / (math.sqrt(2) * sig)) for q in d]))
    gg = db.gradients(x, y, 0.01 * r * tx, 0.01 * r * ty, I, J)
    return db.find_band(x, y, db.smooth(np.sqrt((gg[0] - gg[3]) ** 2 + (gg[1] + gg[2]) ** 2), I, J), 1.0, c)

for incl in (30, 60, 120):
    s = measure(incl, 0.0)["thickness"]
    check(1.0 <= s <= 3.0, '%d°: a slip line reads as 1-3 diameters (the fit radius %.1f each side; got %.2f)'
          % (incl, db.FIT_RADIUS, s))
    for t in (4.0, 8.0):
        b = measure(incl, t)
        # the scan is in 1° steps: the found direction within 1° of the band's
        check(abs((b["phi"] - incl + 90) % 180 - 90) <= 1, '%d°, t = %g: direction found %d°' % (incl, t, b["phi"]))
        model = math.sqrt(t * t + s * s)
        # the quadrature rule is exact for Gaussians convolved with a Gaussian kernel; the fit's
        # kernel is not one: the report states 10 %
        check(abs(b["thickness"] / model - 1) <= 0.10, '%d°, t = %g: measured %.3f against sqrt(t² + s²) = %.3f'
              % (incl, t, b["thickness"], model))
# 3. the accumulated measure (issue 20) on the same kind of band, t = 4, at 60°, as displacements
# since a start state: found where the interval measure finds it, with the same resolution rule;
# a uniform disc rotation (0.02 rad) reads back exactly in every slice (medians of one value)
ph = math.radians(60.0)
tx, ty = math.cos(ph), math.sin(ph)
dist = -(x - c[0]) * ty + (y - c[1]) * tx
ramp = 0.5 * (1 + np.array([math.erf(q / (math.sqrt(2) * 4.0 / (2 * math.sqrt(2 * math.log(2))))) for q in dist]))
zero = {"x": x, "y": y, "r": np.full_like(x, 0.5), "ux": 0 * x, "uy": 0 * x, "rot": 0 * x}
end = {"ux": 0.01 * ramp * tx, "uy": 0.01 * ramp * ty, "r": zero["r"], "rot": np.full_like(x, 0.02)}
end["x"], end["y"] = x + end["ux"], y + end["uy"]
row, (prof, _) = db.accumulated(zero, end, 1.0, 0, with_profiles=True)
s60 = measure(60, 0.0)["thickness"]
check(abs((row["phi_deg"] - 60 + 90) % 180 - 90) <= 1, 'accumulated: direction found %d° (60°)' % row["phi_deg"])
check(abs(row["thickness_diameters"] / math.sqrt(16 + s60 * s60) - 1) <= 0.10,
      'accumulated: thickness %.3f against sqrt(t² + s²) = %.3f' % (row["thickness_diameters"], math.sqrt(16 + s60 * s60)))
check(row["gamma_band"] > 2 * row["gamma_outside"], 'accumulated: γ in the band %.4g > 2 x outside %.4g'
      % (row["gamma_band"], row["gamma_outside"]))
check(all(p_["omega"] == 0.02 for p_ in prof), 'accumulated: a uniform rotation of 0.02 in every slice')

# 4. the slices' void ratio on a square lattice of touching discs (r = 0.5, spacing 1), slices
# along and across the rows through a disc centre: every slice holds half-discs only, so its void
# ratio is the lattice's, 4/π − 1, to rounding (1e-12: sums of ~100 areas of ~1e-16 each)
gx, gy = np.meshgrid(np.arange(40.0), np.arange(40.0))
sx, sy = gx.ravel(), gy.ravel()
for phi in (0, 90):
    sc, e = db.strip_void_ratio(sx, sy, np.full_like(sx, 0.5), phi, 0.5, (19.0, 20.0), (-0.5, 39.5, -0.5, 39.5))
    check(len(e) >= 70 and float(np.max(np.abs(e - (4 / math.pi - 1)))) <= 1e-12,
          'square lattice, slices at %d°: %d slices, void ratio 4/π − 1 to %.1e' % (
              phi, len(e), float(np.max(np.abs(e - (4 / math.pi - 1))))))
print('dem_band_measure: %s' % ('FAILED' if failures else 'passed'))
sys.exit(1 if failures else 0)
