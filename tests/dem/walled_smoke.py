#!/usr/bin/env python3
# Walled-specimen smoke test (ctest dem_walled_smoke, label dem): runs
# verification/dem/walled_biaxial.py end to end on 300 discs (about 25k preparation and 5k test
# steps, 10-15 s) and verification/reports/dem_band.py on its snapshots, and checks
#  1. the run record: run.json with the initial contact state the model's mapping needs
#     (Z, mean normal force), the snapshots asked for, series.csv well formed;
#  2. the servo: the right wall holds sigma11 = -p0 through the test, the top wall moves at the
#     prescribed rate;
#  3. dem_band.py writes one row per interval with finite values;
#  4. bad input is refused with a message naming the value, a non-zero exit and no output;
#  5. the rolling moment YADE applied at every disc-disc contact (interactions.csv, run.json's
#     rolling_check), as in smoke.py;
#  6. the restart: the same run stopped in its preparation (after its 2nd save, --interrupt_after),
#     resumed and stopped again in the test, then resumed to the end, writes the same files, byte
#     for byte, as the uninterrupted run.
# Usage: walled_smoke.py --yade YADE --python PY --root SOURCE_DIR --out DIR
import argparse, csv, json, math, os, shutil, subprocess, sys

ap = argparse.ArgumentParser()
ap.add_argument('--yade', required=True)
ap.add_argument('--python', required=True, help='python with numpy (for dem_band.py)')
ap.add_argument('--root', required=True)
ap.add_argument('--out', required=True)
a = ap.parse_args()

failures = []
def check(cond, what):
    if not cond:
        failures.append(what)
        print('FAIL:', what)

n, strain, snapshots, p0 = 300, 0.01, 5, 1.38e5
script = os.path.join(a.root, 'verification', 'dem', 'walled_biaxial.py')
env = dict(os.environ, OMP_NUM_THREADS='1')
shutil.rmtree(a.out, ignore_errors=True)
run = os.path.join(a.out, 'run')
# the state saved every 4000 preparation steps (several saves before the test) in both runs
cmd = [a.yade, '-n', '-x', script, '--out', run, '--n', str(n), '--seed', '5', '--strain', str(strain),
       '--snapshots', str(snapshots), '--outputs', '20', '--p0', str(p0), '--prep_save_every', '4000']
print('walled_smoke:', ' '.join(cmd))
res = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=280)
check(res.returncode == 0, 'the walled run exits with 0 (got %d): %s' % (res.returncode, res.stderr[-2000:]))

# 1. the run record
meta = json.load(open(os.path.join(run, 'run.json')))
ini = meta.get('initial_state', {})
check(2.0 <= ini.get('Z', 0) <= 6.0, 'initial Z of a jammed disc packing, in [2, 6] (got %r)' % ini.get('Z'))
check(ini.get('fn_mean', 0) < 0, 'mean normal force negative (compression), as f_initial (got %r)' % ini.get('fn_mean'))
check(0 < ini.get('void_ratio', -1) < 1, 'initial void ratio in (0, 1)')
check(len(meta.get('snapshots', [])) == snapshots, '%d snapshots recorded (got %d)' % (snapshots, len(meta.get('snapshots', []))))
for s in meta.get('snapshots', []):
    check(os.path.exists(os.path.join(run, s['file'])), 'snapshot %s written' % s['file'])
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(os.path.join(run, 'series.csv')))]
check(len(rows) >= 20, 'series.csv has the output states (got %d)' % len(rows))
# ln(A/A0) against the strains it is made of: the same two box lengths, rounding only
check(all(abs(r['eps_v_log'] - math.log((1 + r['eps11']) * (1 + r['eps22']))) <= 1e-12 for r in rows),
      'series.csv: eps_v_log = ln(A/A0)')

# 2. the servo. sigma11: the preparation settles to 1 % of p0; during the test a wall of ~15
# contacts fluctuates by a few per cent; 3 % bounds every state (the proportional servo without
# its integral part lagged 6-7 % at this rate, so this fails for a lost or lagging servo).
worst = max(abs(r['s11'] + p0) / p0 for r in rows)
check(worst <= 0.03, 'sigma11 = -p0 within 3 %% at every output (worst %.4f)' % worst)
# eps22: the top wall moves at rate * h0 (engineering strain), so the last state is -strain to
# within one output interval's rounding of the step count (1 step of rate dt)
check(abs(rows[-1]['eps22'] + strain) <= meta['rate'] * meta['dt'] * 1.01 + 1e-9,
      'final eps22 = -%g (got %.6g)' % (strain, rows[-1]['eps22']))
check(all(b['eps22'] < a_['eps22'] for a_, b in zip(rows, rows[1:])), 'eps22 decreases monotonically')

# 3. the band measure runs on the snapshots
bd = os.path.join(a.out, 'band')
# the band measure is a module of the report package: run from the source root's package path
res = subprocess.run([a.python, '-m', 'verification.reports.dem_band', run, bd], capture_output=True, text=True,
                     env=dict(os.environ, PYTHONPATH=a.root), timeout=120)
check(res.returncode == 0, 'dem_band.py exits with 0: %s' % res.stderr[-2000:])
if res.returncode == 0:
    band = list(csv.DictReader(open(os.path.join(bd, 'band.csv'))))
    check(len(band) == snapshots, 'band.csv: one row per interval (%d, got %d)' % (snapshots, len(band)))
    check(all(math.isfinite(float(v)) for r in band for v in r.values()), 'band.csv values finite')
    for f in ('band_profiles.csv', 'band_fields.csv.gz', 'band_resolution.json', 'band_accumulated.csv',
              'band_accumulated_profiles.csv', 'band_accumulated_field.csv.gz'):
        check(os.path.exists(os.path.join(bd, f)), 'dem_band.py wrote %s' % f)

# 4. bad input
bad_out = os.path.join(a.out, 'bad')
res = subprocess.run([a.yade, '-n', '-x', script, '--out', bad_out, '--strain', '-0.1'], capture_output=True,
                     text=True, env=env, timeout=120)
check(res.returncode != 0, 'strain -0.1 is refused with a non-zero exit')
check('--strain' in res.stderr and '-0.1' in res.stderr and 'allowed' in res.stderr,
      'the message names --strain, its value and the allowed range')
check(not os.path.exists(bad_out), 'no output directory for refused input')

# 5. the rolling moment (tolerance as in smoke.py: both sides from the same quaternions, 1e-12 of
# the largest moment; 0 moments with the moment law off give the error 1)
tol_roll = 1e-12
k_r = meta.get('args', {}).get('k_r', 0.0)
ints = list(csv.DictReader(open(os.path.join(run, 'interactions.csv'))))
check(len(ints) >= n, 'interactions.csv: the disc-disc contacts (%d)' % len(ints))
if ints:
    m_max = max(abs(float(r['m_roll'])) for r in ints)
    worst_roll = max(abs(float(r['m_roll']) - k_r * 2 * float(r['r1']) * float(r['r2'])
                         / (float(r['r1']) ** 2 + float(r['r2']) ** 2) * float(r['theta_roll'])) for r in ints)
    check(m_max > 0 and worst_roll <= tol_roll * m_max, 'interactions.csv: m_roll = K_r theta_roll to %g of max |m_roll| (got %g)'
          % (tol_roll, worst_roll / m_max if m_max > 0 else float('inf')))
roll = meta.get('rolling_check', {})
check(roll.get('max_rel_error') is not None and roll['max_rel_error'] <= tol_roll,
      'run.json: rolling_check.max_rel_error <= %g (got %r)' % (tol_roll, roll.get('max_rel_error')))
check((roll.get('mean_abs_moment_over_R_fn') or 0) > 0, 'run.json: mean |m|/(R |f_n|) = %r > 0'
      % roll.get('mean_abs_moment_over_R_fn'))

# 6. the restart: stopped at the 2nd save (in the preparation), then 2 saves before the end (at a
# snapshot), each time resumed
rerun = os.path.join(a.out, 'interrupted')
saves = meta.get('restart', {}).get('saves', 0)
check(saves >= 2 + 1 + snapshots, 'the run saved its state in the preparation, at the test start and at every snapshot '
      '(%d saves)' % saves)
res = subprocess.run(cmd[:cmd.index('--out')] + ['--out', rerun] + cmd[cmd.index('--out') + 2:] + ['--interrupt_after', '2'],
                     capture_output=True, text=True, env=env, timeout=280)
phase = json.load(open(os.path.join(rerun, 'checkpoint.json')))['run']['phase'] if res.returncode == 3 else None
check(res.returncode == 3 and phase == 'prep', 'the run stops at its 2nd save, in the preparation (exit %d, phase %s): %s'
      % (res.returncode, phase, res.stderr[-1000:]))
res = subprocess.run([a.yade, '-n', '-x', script, '--resume', rerun, '--interrupt_after', str(saves - 2)],
                     capture_output=True, text=True, env=env, timeout=280)
phase = json.load(open(os.path.join(rerun, 'checkpoint.json')))['run']['phase'] if res.returncode == 3 else None
check(res.returncode == 3 and phase == 'test', 'resumed, it stops again at save %d, in the test (exit %d, phase %s): %s'
      % (saves - 2, res.returncode, phase, res.stderr[-1000:]))
check(not os.path.exists(os.path.join(rerun, 'series.csv')), 'the interrupted run has not written its results')
res = subprocess.run([a.yade, '-n', '-x', script, '--resume', rerun], capture_output=True, text=True, env=env, timeout=280)
check(res.returncode == 0, '--resume continues it to the end (got %d): %s' % (res.returncode, res.stderr[-1000:]))
for f in ['series.csv', 'interactions.csv'] + ['particles_%d.csv' % k for k in range(1, snapshots + 1)]:
    same = (os.path.exists(os.path.join(rerun, f)) and
            open(os.path.join(run, f), 'rb').read() == open(os.path.join(rerun, f), 'rb').read())
    check(same, 'interrupted + resumed: %s identical to the uninterrupted run' % f)
if os.path.exists(os.path.join(rerun, 'run.json')):
    m2 = json.load(open(os.path.join(rerun, 'run.json')))
    varying = ('wall_seconds', 'load_average', 'cost_us_per_particle_step', 'restart', 'versions')
    check({k: v for k, v in meta.items() if k not in varying} == {k: v for k, v in m2.items() if k not in varying},
          'interrupted + resumed: run.json identical but for the wall times, loads and sessions')
    check(not any(f.startswith('state_') for f in os.listdir(rerun)), 'the finished run removed its saved states')
    check(m2.get('restart', {}).get('sessions') == 3 and m2['restart'].get('saves') == saves,
          'the resumed run records 3 sessions and the same %d saves (%r)' % (saves, m2.get('restart')))
res = subprocess.run([a.yade, '-n', '-x', script, '--resume', os.path.join(a.out, 'nothing')], capture_output=True,
                     text=True, env=env, timeout=120)
check(res.returncode != 0 and 'checkpoint.json' in res.stderr, '--resume of a directory without a saved state is refused')

print('walled_smoke: sigma11 worst %.4f of p0; %s' % (worst, 'FAILED' if failures else 'passed'))
sys.exit(1 if failures else 0)
