#!/usr/bin/env python3
# DEM smoke test (ctest dem_smoke, label dem): runs verification/dem/periodic_biaxial.py end to
# end on 200 discs (about 20k preparation steps and 6k test steps) and checks
#  1. the stiffnesses YADE uses, read back from every interaction, against the mapping of
#     MODEL.md §5 onto CohFrictMat (dem_common.py): K_n = k_n, K_t = k_t, K_r = k_r 2R1R2/(R1²+R2²),
#     tan φ = μ of the test;
#     and the rolling moment YADE applied at every contact, m_roll = K_r theta_roll (issue 20);
#  2. that run.json (with its rolling_check), series.csv and sliding_bins.csv are written and well formed;
#  3. that bad input is refused with a message naming the value, non-zero exit, no output.
# --law rolling_limit | hertz_mindlin (LAWS.md, issue 22): the same run under that law; 1 and 1b become
# the law's (rolling_limit: the cap of every contact and |m_roll| <= cap; hertz_mindlin: the Hertz and
# Mindlin stiffnesses YADE holds at each contact's force, moments applied), 3 its parameters' ranges.
# Standard library only. Usage: smoke.py --yade YADE --script periodic_biaxial.py --out DIR [--law LAW]
import argparse, csv, json, math, os, shutil, subprocess, sys

ap = argparse.ArgumentParser()
ap.add_argument('--yade', required=True)
ap.add_argument('--script', required=True)
ap.add_argument('--out', required=True)
ap.add_argument('--law', default='paper', choices=('paper', 'rolling_limit', 'hertz_mindlin'))
a = ap.parse_args()

failures = []
def check(cond, what):
    if not cond:
        failures.append(what)
        print('FAIL:', what)

# Parameters of the run (the paper's stiffnesses, MODEL.md §2; a non-default μ so that the
# friction read back is the test's and not the default's).
k_n, k_t, k_r, mu, n, strain, outputs = 4e7, 3e7, 7e2, 0.4, 200, 0.01, 4
p0 = 1.38e5
# Double rounding: K_r is the longest formula in YADE's Ip2 (about 12 roundings of 2^-53 each,
# ≈ 1.3e-15) and the expected value here adds about 6 more; 1e-14 leaves a margin of ~5.
tol_stiff = 1e-14
tol_mu = 4 * 2.0 ** -52    # tan(atan(μ)) in double: a few ulps
env = dict(os.environ, OMP_NUM_THREADS='1')
shutil.rmtree(a.out, ignore_errors=True)
run = os.path.join(a.out, 'run')
cmd = [a.yade, '-n', '-x', a.script, '--out', run, '--n', str(n), '--seed', '7', '--k_n', str(k_n),
       '--k_t', str(k_t), '--k_r', str(k_r), '--mu', str(mu), '--p0', str(p0),
       '--strain', str(strain), '--outputs', str(outputs)]
eta_r, E_p, nu_p = 0.1, 7e10, 0.25      # issue 22's runs: eta_r = 0.1, glass
R = 0.005                               # the script's default mean radius (the cap's R)
if a.law == 'rolling_limit':
    cmd += ['--law', a.law, '--eta_r', str(eta_r)]
elif a.law == 'hertz_mindlin':
    cmd += ['--law', a.law, '--E_p', str(E_p), '--nu_p', str(nu_p), '--record_creation_turns']
print('smoke:', ' '.join(cmd))
res = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=280)
check(res.returncode == 0, 'the DEM run exits with 0 (got %d): %s' % (res.returncode, res.stderr[-2000:]))

# 1. the stiffnesses YADE uses
rows = list(csv.DictReader(open(os.path.join(run, 'interactions.csv'))))
check(len(rows) >= n, 'at least one contact per disc on average (Z >= 2): %d interactions' % len(rows))
worst = {'kn': 0.0, 'ks': 0.0, 'kr': 0.0, 'mu': 0.0}
# hertz_mindlin: YADE holds the tangent stiffnesses at the contact's overlap delta, kn = (3/2) kno delta^(1/2),
# ks = kso delta^(1/2), and f_n = -kno delta^(3/2): so kn = (3/2) kno^(2/3) |f_n|^(1/3), ks = kso (|f_n|/kno)^(1/3),
# with LAWS.md's kno = (4/3) E* sqrt(R*), kso = 8 G* sqrt(R*) for the pair (written out here); K_r = k_r.
E_s = E_p / (2 * (1 - nu_p ** 2))
G_s = E_p / (4 * (2 - nu_p) * (1 + nu_p))
for r in rows:
    r1, r2 = float(r['r1']), float(r['r2'])
    if a.law == 'hertz_mindlin':
        Rs = r1 * r2 / (r1 + r2)
        kno, kso, fn = 4.0 / 3.0 * E_s * math.sqrt(Rs), 8 * G_s * math.sqrt(Rs), abs(float(r['f_n']))
        if fn == 0:
            continue
        worst['kn'] = max(worst['kn'], abs(float(r['kn']) / (1.5 * kno ** (2 / 3.0) * fn ** (1 / 3.0)) - 1))
        worst['ks'] = max(worst['ks'], abs(float(r['ks']) / (kso * (fn / kno) ** (1 / 3.0)) - 1))
        worst['kr'] = max(worst['kr'], abs(float(r['kr']) / k_r - 1))
    else:
        worst['kn'] = max(worst['kn'], abs(float(r['kn']) / k_n - 1))
        worst['ks'] = max(worst['ks'], abs(float(r['ks']) / k_t - 1))
        worst['kr'] = max(worst['kr'], abs(float(r['kr']) / (k_r * 2 * r1 * r2 / (r1 * r1 + r2 * r2)) - 1))
    worst['mu'] = max(worst['mu'], abs(float(r['tan_phi']) / mu - 1))
print('smoke: largest relative stiffness errors', worst)
# hertz_mindlin: kn, ks go through pow and a cube root of |f_n| on both sides (~10 roundings more): 1e-13
tol_k = tol_stiff if a.law != 'hertz_mindlin' else 1e-13
for k in ('kn', 'ks', 'kr'):
    check(worst[k] <= tol_k, '%s per interaction matches the mapping to %g (got %g)' % (k, tol_k, worst[k]))
check(worst['mu'] <= tol_mu, 'tan(friction angle) = mu of the test (got rel. error %g)' % worst['mu'])

# 1b. the rolling moment YADE applied (issue 20), from interactions.csv: m_roll = K_r theta_roll
# with K_r of the mapping. Both sides are made of the same orientation quaternions (YADE's bending,
# dem_common.rolling's angles), angles within 2 pi rounded to ~1e-15 rad against relative rotations
# of ~1e-3..1e-2 rad: 1e-12 of the largest moment leaves a margin of 10 (measured 4e-15); with the
# moment law off every m_roll is 0 and this fails with the error 1.
tol_roll = 1e-12
roll = json.load(open(os.path.join(run, 'run.json'))).get('rolling_check', {})
if a.law == 'rolling_limit':
    # the cap of every contact, m_cap = maxRollPl |f_n|, is eta_r R |f_n| (the mapping etaRoll_i = eta_r R/R_i;
    # two roundings); every moment within it to dem_common.CAP_TOL (1e-9, the moment scaled to the cap
    # is rounded once); a run where no contact reaches the cap would not test it (issue 20's runs:
    # mean |m|/(R|f_n|) ~ 0.8 without a cap, so eta_r = 0.1 puts many at it)
    cap_err = max(abs(float(r['m_cap']) - eta_r * R * abs(float(r['f_n']))) / (eta_r * R * abs(float(r['f_n'])))
                  for r in rows if float(r['f_n']) < 0)
    check(cap_err <= 1e-15, 'interactions.csv: m_cap = eta_r R |f_n| (worst rel. error %g)' % cap_err)
    over = max(abs(float(r['m_roll'])) - float(r['m_cap']) * (1 + 1e-9) for r in rows if float(r['f_n']) < 0)
    check(over <= 0, 'interactions.csv: |m_roll| <= m_cap (1 + 1e-9) at every contact (worst excess %g N m)' % over)
    at_cap = sum(1 for r in rows if float(r['f_n']) < 0 and abs(float(r['m_roll'])) >= float(r['m_cap']) * (1 - 1e-9))
    check(at_cap > 0, 'some contacts roll at the cap (%d of %d)' % (at_cap, len(rows)))
    check(roll.get('max_abs_moment_over_cap') is not None and roll['max_abs_moment_over_cap'] <= 1 + 1e-9
          and (roll.get('fraction_at_cap') or 0) > 0 and roll.get('max_rel_error', 0) is None,
          'run.json: rolling_check has max_abs_moment_over_cap <= 1 + 1e-9 (%r), fraction_at_cap > 0 (%r), '
          'max_rel_error None (incremental moment)' % (roll.get('max_abs_moment_over_cap'), roll.get('fraction_at_cap')))
err = [abs(float(r['m_roll']) - k_r * 2 * float(r['r1']) * float(r['r2']) / (float(r['r1']) ** 2 + float(r['r2']) ** 2)
           * float(r['theta_roll'])) for r in rows]
m_max = max(abs(float(r['m_roll'])) for r in rows)
# m_roll = K_r theta_roll holds for the paper's total-form moment only: the incremental moments of the
# other laws differ after a rolling slip (rolling_limit) and by the creation step's turn (hertz_mindlin,
# run.json 'when'; the prescribed tests show both exactly)
if a.law == 'paper':
    check(m_max > 0 and max(err) <= tol_roll * m_max, 'interactions.csv: m_roll = K_r theta_roll to %g of max |m_roll| '
          '(max |m_roll| %g N m, worst %g)' % (tol_roll, m_max, max(err) / m_max if m_max > 0 else float('inf')))
else:
    check(m_max > 0, 'interactions.csv: the contacts carry rolling moments (max |m_roll| %g N m)' % m_max)

# 2. outputs well formed
meta = json.load(open(os.path.join(run, 'run.json')))
for key in ('args', 'versions', 'n_discs', 'dt', 'rate', 'stiffness_check', 'initial_state', 'mapping'):
    check(key in meta, 'run.json has %s' % key)
check(meta.get('args', {}).get('seed') == 7, 'run.json records the seed')
roll = meta.get('rolling_check', {})
if a.law == 'paper':
    check(roll.get('max_rel_error') is not None and roll['max_rel_error'] <= tol_roll,
          'run.json: rolling_check.max_rel_error <= %g (got %r)' % (tol_roll, roll.get('max_rel_error')))
check(roll.get('law', {}).get('name', 'paper') == a.law and meta.get('law', {}).get('name') == a.law,
      'run.json names the law %s (rolling_check.law, law)' % a.law)
if a.law == 'hertz_mindlin':
    sc = meta.get('stiffness_check', {})
    check(all(sc.get(k) is not None and sc[k] <= tol_stiff for k in ('max_rel_err_kno', 'max_rel_err_kso', 'max_rel_err_kr')),
          'run.json: kno, kso, K_r of every pair match LAWS.md to %g (%r)' % (tol_stiff, sc))
    # the incremental moment is K_r (theta_roll + the relative turn of the contact's first step)
    # (dem_common.CreationTurns, recorded during the run): one rounding per step in YADE's sum, about
    # 3e4 steps of 1.1e-16 of the moment, 3e-12 (measured 4.7e-12 in a 200-disc run); 1e-10 leaves 20
    tol_c = 1e-10
    ec = roll.get('max_rel_error_creation_corrected')
    check(ec is not None and ec <= tol_c and roll.get('n_contacts_creation_recorded') == roll.get('n_contacts'),
          'run.json: m_roll = K_r (theta_roll + creation turn) at all %r contacts to %g of max |m_roll| (got %r; '
          'without the creation turn %r)' % (roll.get('n_contacts'), tol_c, ec, roll.get('max_rel_error')))
check((roll.get('mean_abs_moment_over_R_fn') or 0) > 0 and (roll.get('mean_abs_theta_roll') or 0) > 0,
      'run.json: the contacts carry rolling moments, mean |m|/(R |f_n|) = %r > 0' % roll.get('mean_abs_moment_over_R_fn'))
check('2023' in meta.get('versions', {}).get('yade', '') or meta.get('versions', {}).get('yade', '').startswith('Yade'),
      'run.json records the yade version (%s)' % meta.get('versions'))
check(meta.get('n_discs') == n, 'run.json: n_discs = %d' % n)
# the report's 2D stress (1/A) sum f (x) l against YADE's getStress(A) at the last state: the same
# sum in another order, so rounding only (a few hundred terms of ~1e-16 relative each): 1e-12 of p0
check(meta.get('stress_vs_yade_getStress_rel_p0', 1.0) <= 1e-12,
      'stress = YADE getStress(A) to rounding (got %r)' % meta.get('stress_vs_yade_getStress_rel_p0'))
series = list(csv.DictReader(open(os.path.join(run, 'series.csv'))))
cols = ['step', 'eps11', 'eps22', 'gamma', 'eps_v', 'eps_v_log', 's11', 's12', 's21', 's22', 'stress_ratio', 'sin_phi',
        'void_ratio', 'Z', 'Z_mech', 'n_contacts', 'n_rattlers', 'fn_mean', 'a_c', 'theta_c', 'a_n',
        'theta_n', 'a_t', 'theta_t', 'sliding_fraction', 'unbalanced']
check(series and list(series[0].keys()) == cols, 'series.csv has the documented columns')
check(outputs + 1 <= len(series) <= outputs + 2, 'series.csv has %d..%d rows (got %d)' % (outputs + 1, outputs + 2, len(series)))
vals = [{c: float(r[c]) for c in cols} for r in series]
check(all(math.isfinite(v) for r in vals for v in r.values()), 'every value in series.csv is finite')
e22 = [r['eps22'] for r in vals]
check(all(b < a for a, b in zip(e22, e22[1:])), 'eps22 decreases monotonically')
# the last step ends within one step's strain increment of the target
# (velGrad is set every 5 steps from the current cell, a relative drift of <= 5 rate dt ~ 1e-5)
check(abs(e22[-1] + strain) <= meta['rate'] * meta['dt'] * 1.01 + 1e-4 * strain, 'final eps22 = -%g (got %g)' % (strain, e22[-1]))
# sigma11 held: the servo corrects 30 % of the error every 5 steps; its lag at the test rate is
# ~0.5 % of p0 in the runs measured, dynamic fluctuations of a 200-disc cell add about as much;
# 2 % is that with a margin of 2 (a lost servo gives tens of per cent).
check(all(abs(r['s11'] + p0) <= 0.02 * p0 for r in vals), 'sigma11 = -p0 within 2 %% (worst %g)'
      % max(abs(r['s11'] + p0) / p0 for r in vals))
check(all(0 < r['void_ratio'] < 1 for r in vals), 'void ratio in (0, 1)')
check(all(2 <= r['Z'] <= 6 for r in vals), 'coordination number in [2, 6] (a jammed disc packing)')
check(all(0 <= r['sliding_fraction'] <= 1 and 0 <= r['a_c'] <= 2 for r in vals), 'fractions and anisotropies in range')
check(vals[-1]['s22'] < vals[0]['s22'], 'compression along X2 raises |sigma22|')
bins = list(csv.DictReader(open(os.path.join(run, 'sliding_bins.csv'))))
by_step = {}
for b in bins:
    by_step.setdefault(int(b['step']), []).append(b)
check(sorted(by_step) == [int(r['step']) for r in vals], 'sliding_bins.csv has the steps of series.csv')
for r in vals:
    bs = by_step.get(int(r['step']), [])
    check(len(bs) == 18, '18 direction bins at step %d' % r['step'])
    check(sum(int(b['n']) for b in bs) == int(r['n_contacts']), 'bins hold every contact at step %d' % r['step'])
    check(all(0 <= float(b['sliding_plus']) + float(b['sliding_minus']) <= 1 for b in bs), 'bin fractions in [0, 1]')

# 3. bad input
bads = {'paper': [(['--spread', '0.7'], '--spread', '0.7')],
        'rolling_limit': [(['--law', 'rolling_limit', '--eta_r', '-0.1'], '--eta_r', '-0.1'),
                          (['--law', 'rolling_limit', '--E_p', '1e9'], '--E_p', 'hertz_mindlin'),
                          (['--law', 'rolling'], '--law', 'rolling_limit')],
        'hertz_mindlin': [(['--law', 'hertz_mindlin', '--nu_p', '0.5'], '--nu_p', '0.5'),
                          (['--law', 'hertz_mindlin', '--E_p', '0'], '--E_p', '0'),
                          (['--law', 'hertz_mindlin', '--eta_r', '0.1'], '--eta_r', 'rolling_limit')]}[a.law]
for k, (extra, name, shown) in enumerate(bads):
    bad_out = os.path.join(a.out, 'bad%d' % k)
    res = subprocess.run([a.yade, '-n', '-x', a.script, '--out', bad_out] + extra,
                         capture_output=True, text=True, env=env, timeout=120)
    check(res.returncode != 0, '%s is refused with a non-zero exit' % ' '.join(extra))
    check(name in res.stderr and shown in res.stderr and 'allowed' in res.stderr,
          'the message names %s, %s and the allowed range (%s)' % (name, shown, res.stderr.strip()[-200:]))
    check(not os.path.exists(bad_out), 'no output directory for refused input')

print('smoke: %d interactions checked; %s' % (len(rows), 'FAILED' if failures else 'passed'))
sys.exit(1 if failures else 0)
