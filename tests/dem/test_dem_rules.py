#!/usr/bin/env python3
# ctest dem_rules (label dem): the onset and critical-state rules of issue 20
# (verification/reports/dem_rules.py) on hand-made inputs whose answers follow from the rules'
# wording. Standard library only; < 1 s. Run with the source root on PYTHONPATH (ctest sets it).
import sys

from verification.reports import dem_rules as dc

failures = []
def check(cond, what):
    print(('ok:   ' if cond else 'FAIL: ') + what)
    if not cond:
        failures.append(what)

def band(index, incl, shuffled=1.2):
    return {'index': index, 'index_shuffled': shuffled, 'inclination_deg': incl}

acc = band(2.0, 55)                         # contrast 1.0 >= 3 x 0.2: a band at 55°
noise = band(1.3, 55)                       # contrast 0.3 < 0.6: not strong
# 1. no band in the accumulated field: no onset whatever the intervals show
k, hit = dc.onset_issue20([band(2.0, 55)] * 4, band(1.5, 55))
check(k is None and not any(hit), 'accumulated field without a band: no onset')
# 2. the first interval from which at least half show the band: intervals 0, 1 noise, 2 the band,
# 3 strong but 20° off, 4, 5 the band: from 2 on, 3 of 4 show it (interval 0 and 1 do not)
k, hit = dc.onset_issue20([noise, noise, band(2.0, 50), band(2.0, 75), band(2.0, 60), band(2.0, 56)], acc)
check(k == 2 and hit == [False, False, True, False, True, True], 'onset at the first interval of a majority (got %r, %r)' % (k, hit))
# the direction limit is inclusive at 10° and exclusive beyond
k, hit = dc.onset_issue20([band(2.0, 45), band(2.0, 44.5)], acc)
check(hit == [True, False], 'within 10° of the accumulated band counts, 10.5° does not (%r)' % hit)
# 3. a band early on that does not persist: one of five is not half
k, hit = dc.onset_issue20([band(2.0, 55), noise, noise, noise, noise], acc)
check(k is None, 'a band in one interval of five is no onset (got %r)' % k)
# 4. critical state over the last quarter of gamma in [0, 1]: the window is gamma >= 0.75 (drifts
# compared to 1e-12: a least-squares slope of 26 exact-ish values rounds at ~1e-15)
def series(nu_slope, ratio_slope):
    return [{'gamma': g / 100, 'void_ratio': 0.2 + nu_slope * g / 100, 'Z': 3.3,
             'stress_ratio': 2.0 + ratio_slope * g / 100} for g in range(101)]
c = dc.critical_state(series(0.0, 0.0))
check(c['critical'] and abs(c['gamma_from'] - 0.75) < 1e-12 and c['n'] == 26, 'constant state: critical, window γ >= 0.75, 26 rows')
c = dc.critical_state(series(0.04, 0.0))     # drift 0.04 x 0.25 = 0.01 > 0.005
check(not c['critical'] and abs(c['void_ratio']['drift'] - 0.01) < 1e-12, 'ν rising by 0.01 over the window: not critical (%r)'
      % c['void_ratio']['drift'])
c = dc.critical_state(series(0.0, 0.4))      # drift 0.1 on a mean of 2.375: 4.2 % < 5 %
check(c['critical'] and abs(c['stress_ratio']['drift'] - 0.1) < 1e-12, 'stress ratio drifting 4 % of its mean: critical')
c = dc.critical_state(series(0.0, 0.6))      # 0.15 / 2.5625 = 5.9 %
check(not c['critical'], 'stress ratio drifting 6 % of its mean: not critical')
print('dem_rules: %s' % ('FAILED' if failures else 'passed'))
sys.exit(1 if failures else 0)
