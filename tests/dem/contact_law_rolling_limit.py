# ctest dem_contact_law_rolling_limit (label dem), `yade -n -x tests/dem/contact_law_rolling_limit.py ROOT`:
# what YADE applies under --law rolling_limit (LAWS.md §1, verification/dem/dem_common.py ContactLaw),
# from prescribed kinematics of two discs, body 1 at the origin and body 2 on +X1 (n = e1), radii
# R1 = 2^-8 and R2 = 2^-7 m at a fixed overlap delta0 = 2^-20 m, turning at w1 = 512, w2 = -256 rad/s:
# R1 w1 + R2 w2 = 0, so they roll on each other without slip (f_t = 0, the moment alone turns
# them). Every prescribed number is a binary fraction, so the overlap and the turns are exact and
#   f_n = -k_n delta0                                     (3.1)
#   tau = (w2 - w1) dt, the relative turn per step; K_r = k_r 2 R1 R2 / (R1^2 + R2^2) (dem_common)
#   cap = eta_r R |f_n|, R = (R1 + R2)/2 the model's radius (the mapping etaRoll_i = eta_r R / R_i)
# and, the moment being incremental and capped (dem_common's note on rolling_limit):
#   A. 8 steps turning, then one at rest:   M = K_r 8 tau       (below the cap: 8 K_r |tau| < cap)
#   B. 16 more steps, one at rest:          M = -cap            (24 K_r |tau| > cap: rolling slip)
#   C. 4 steps turning back, one at rest:   M = -cap + 4 K_r |tau|  (elastic unloading from the cap)
# In C the moment of LAWS.md's form, clamp(K_r x the total relative rotation 20 tau), is still -cap:
# the test shows that YADE's law is the incremental (elastic-perfectly plastic) one, as the report says.
# Each state: the moment on the interaction and the torques on both bodies (O.forces: T1 = M,
# T2 = -M, no force), and at A dem_common.rolling() (what every run records).
import os, sys
root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..', '..')
sys.path.insert(0, os.path.join(root, 'verification', 'dem'))
sys.path.insert(0, os.path.join(root, 'tests', 'dem'))
import dem_common as dc
import prescribed as pr

# Relative tolerance 1e-12 (issue 20): the expected values are exact; YADE rounds once per step in
# the moment sum (28 steps of ~1e-16) and a few times in kn, maxRollPl and the scaling to the cap.
TOL = 1e-12
check = pr.Checks('dem_contact_law_rolling_limit')
k_n, k_t, k_r, mu, density, eta_r = 4e7, 3e7, 50.0, 0.5, 2650.0, 0.1
R1, R2 = 2.0 ** -8, 2.0 ** -7
R = 0.5 * (R1 + R2)
dt = 2.0 ** -24
delta0 = 2.0 ** -20
w1, w2 = 512.0, -256.0
law = dc.ContactLaw('rolling_limit', k_n, k_t, k_r, R, eta_r=eta_r)

f_n = -k_n * delta0
K_r = law.kr(R1, R2)
tau = (w2 - w1) * dt
cap = eta_r * R * abs(f_n)
check(8 * K_r * abs(tau) < cap < 24 * K_r * abs(tau) and 4 * K_r * abs(tau) < cap < 20 * K_r * abs(tau),
      'the prescribed turns are below the cap at A and past it at B and C (cap / (K_r |tau|) = %.2f steps)'
      % (cap / (K_r * abs(tau))))

pr.two_discs(globals(), O, lambda r: law.material(globals(), mu, r, density), law.interaction_loop(globals()),
             (R1, R2), R1 + R2 - delta0, dt)
i_maxroll = None
states = {}
for name, steps, sgn in (('A', 8, 1), ('B', 16, 1), ('C', 4, -1)):
    pr.move(globals(), O, steps, w1=sgn * w1, w2=sgn * w2)
    O.run(1, True)
    states[name] = pr.applied(globals(), O, dc.bending)
    if name == 'A':
        states['A']['rolling'] = dc.rolling(O, O.interactions[0, 1])
        i_maxroll = O.interactions[0, 1].phys.maxRollPl
want = {'A': 8 * K_r * tau, 'B': -cap, 'C': -cap + 4 * K_r * abs(tau)}
check(pr.rel(i_maxroll, eta_r * R) <= TOL,
      'maxRollPl = eta_r R (the mapping etaRoll_i = eta_r R/R_i): %.15g, expected %.15g; '
      'etaRoll = eta_r would give eta_r min(R1, R2) = %.3g of it' % (i_maxroll, eta_r * R, min(R1, R2) / R))
for name in ('A', 'B', 'C'):
    got = states[name]
    check(pr.rel(got['f_n'], f_n) <= TOL, '%s: f_n = %.15g, expected %.15g' % (name, got['f_n'], f_n))
    check(abs(got['f_t']) <= TOL * abs(f_n), '%s: f_t = %.3g (rolling without slip: 0)' % (name, got['f_t']))
    for k, w in (('M', want[name]), ('T1', want[name]), ('T2', -want[name])):
        e = pr.rel(got[k], w)
        check(e <= TOL, '%s: %-2s = %.15g, expected %.15g (rel. error %.1e)' % (name, k, got[k], w, e))
m_a, th_a = states['A']['rolling']
check(pr.rel(m_a, want['A']) <= TOL and pr.rel(th_a, 8 * tau) <= TOL,
      'A: dem_common.rolling() = (%.15g N m, %.15g rad), expected (%.15g, %.15g)' % (m_a, th_a, want['A'], 8 * tau))
total_form = max(-cap, min(cap, K_r * 20 * tau))
check(pr.rel(states['C']['M'], total_form) > 0.3,
      'C: YADE unloads from the cap (M = %.6g N m) where the moment of the total relative rotation, clamped, '
      'would stay at %.6g N m (LAWS.md form): the two agree on monotonic paths only' % (states['C']['M'], total_form))
check.exit()
