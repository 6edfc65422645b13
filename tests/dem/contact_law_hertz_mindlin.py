# ctest dem_contact_law_hertz_mindlin (label dem), `yade -n -x tests/dem/contact_law_hertz_mindlin.py ROOT`:
# what YADE applies under --law hertz_mindlin (LAWS.md §2, verification/dem/dem_common.py ContactLaw)
# from prescribed kinematics of two discs, body 1 at the origin and body 2 on +X1 (n = e1, t = e2),
# radii R1 = 2^-8 and R2 = 2^-7 m, glass (E_p = 7e10 Pa, nu_p = 0.25), mu = 0.5, k_r = 50 N m/rad.
# Every prescribed number is a binary fraction, so overlaps, turns and slips are exact; with
# E* = E_p/(2(1 - nu_p^2)), G* = E_p/(4(2 - nu_p)(1 + nu_p)), R* = R1 R2/(R1 + R2) (LAWS.md; R/2 for equal radii):
#   f_n = -(4/3) E* sqrt(R*) delta^(3/2),  k_t(delta) = 8 G* sqrt(R* delta),  M: K_r = k_r.
#   1. Body 2 starts 2^-23 m away and approaches at 2^-22 m per step while the discs roll on each
#      other without slip (w1 = 512, w2 = -256 rad/s: R1 w1 + R2 w2 = 0) for 64 steps; the contact
#      forms at the second step. While they turn, the moment is K_r (theta_roll + tau), tau = (w2 - w1) dt:
#      YADE's incremental moment counts the turn of the step the contact forms in, which the
#      orientations it starts from already hold (the 'when' of run.json's rolling_check). Then at
#      rest: delta1 = 127 2^-23, f_n(delta1), f_t = 0, M = K_r 63 tau = K_r theta_roll.
#   2. Both discs turn at w = 256 rad/s for 8 steps (a slip, no relative rotation): at rest
#      Du_t = -(R1 + R2) 8 w dt (the arms R_i: YADE's shear increment without ratcheting; with the
#      contact point's arms R_i - delta/2 step 1 would show a slip), f_t = k_t(delta1) Du_t.
#   3. Body 2 approaches 64 more steps, no turn: delta2 = 255 2^-23, f_n(delta2), and YADE keeps
#      f_t = k_t(delta1) Du_t (incremental) where LAWS.md's secant form gives k_t(delta2) Du_t.
#   4. The slip goes on 128 steps at w: f_t = -mu |f_n(delta2)| (Coulomb).
#   5. Step 1 again with YADE's default includeMoment = False: M = 0 (the test catches it).
# Each state: the forces and moment on the interaction and the force and torques on the bodies
# (O.forces: the force at the contact point, R_i - delta/2 from each centre, and M).
import os, sys
root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..', '..')
sys.path.insert(0, os.path.join(root, 'verification', 'dem'))
sys.path.insert(0, os.path.join(root, 'tests', 'dem'))
import math
import dem_common as dc
import prescribed as pr

# Relative tolerance 1e-12 (issue 20): the expected values are exact but for the rounding of the
# Hertz coefficients and powers (a few ulps each) and one rounding per step in the incremental
# sums (at most 200 steps of ~1e-16).
TOL = 1e-12
check = pr.Checks('dem_contact_law_hertz_mindlin')
E_p, nu_p, mu, k_r, density = 7e10, 0.25, 0.5, 50.0, 2650.0
R1, R2 = 2.0 ** -8, 2.0 ** -7
dt = 2.0 ** -24
step = 2.0 ** -22                    # approach per step [m]
v = step / dt
w1, w2, w = 512.0, -256.0, 256.0
law = dc.ContactLaw('hertz_mindlin', 4e7, 4e7, k_r, 0.5 * (R1 + R2), E_p=E_p, nu_p=nu_p)

# LAWS.md §2, written out here (not through dem_common) for the pair
E_s = E_p / (2 * (1 - nu_p ** 2))
G_s = E_p / (4 * (2 - nu_p) * (1 + nu_p))
R_s = R1 * R2 / (R1 + R2)
f_n = lambda d: -4.0 / 3.0 * E_s * math.sqrt(R_s) * d ** 1.5
k_t = lambda d: 8 * G_s * math.sqrt(R_s * d)
tau = (w2 - w1) * dt
d1, d2 = 127 * 2.0 ** -23, 255 * 2.0 ** -23
du = -(R1 + R2) * 8 * w * dt


def scene(moment_law):
    pr.two_discs(globals(), O, lambda r: law.material(globals(), mu, r, density),
                 law.interaction_loop(globals(), moment_law=moment_law), (R1, R2), R1 + R2 + 2.0 ** -23, dt)


def states_expected(name, got, want):
    for k, x in want.items():
        if x == 0:
            check(abs(got[k]) <= TOL * abs(got['f_n']), '%s: %-5s = %.3g, expected 0' % (name, k, got[k]))
        else:
            e = pr.rel(got[k], x)
            check(e <= TOL, '%s: %-5s = %.15g, expected %.15g (rel. error %.1e)' % (name, k, got[k], x, e))


def torques(d, ft, M):
    return {'T1': (R1 - d / 2) * ft + M, 'T2': (R2 - d / 2) * ft - M, 'F1x': f_n(d), 'F1y': ft}


scene(True)
O.bodies[1].state.vel = Vector3(-v, 0, 0)
O.bodies[0].state.angVel = Vector3(0, 0, w1)
O.bodies[1].state.angVel = Vector3(0, 0, w2)
O.run(64, True)
m_run, th_run = dc.rolling(O, O.interactions[0, 1])
check(pr.rel(th_run, 62 * tau) <= TOL and pr.rel(m_run, k_r * (th_run + tau)) <= TOL,
      '1 (turning): m_roll = %.15g N m = K_r (theta_roll + tau), theta_roll = %.15g rad = 62 tau '
      '(K_r theta_roll would be %.15g)' % (m_run, th_run, k_r * th_run))
pr.move(globals(), O, 0)
O.run(1, True)
s1 = pr.applied(globals(), O, dc.bending)
check(s1['delta'] == d1, '1: delta = %r m, expected 127 2^-23 = %r' % (s1['delta'], d1))
states_expected('1', s1, dict({'f_n': f_n(d1), 'f_t': 0.0, 'M': k_r * 63 * tau}, **torques(d1, 0.0, k_r * 63 * tau)))
m1, th1 = dc.rolling(O, O.interactions[0, 1])
check(pr.rel(m1, k_r * th1) <= TOL, '1 (at rest): dem_common.rolling() m_roll = K_r theta_roll (%.15g, %.15g)' % (m1, k_r * th1))

pr.move(globals(), O, 8, w1=w, w2=w)
O.run(1, True)
s2 = pr.applied(globals(), O, dc.bending)
check(abs(du * k_t(d1)) < mu * abs(f_n(d1)), '2: the slip stays below the friction limit')
states_expected('2', s2, dict({'f_n': f_n(d1), 'f_t': k_t(d1) * du, 'M': k_r * 63 * tau},
                              **torques(d1, k_t(d1) * du, k_r * 63 * tau)))

pr.move(globals(), O, 64, v2=-v)
O.run(1, True)
s3 = pr.applied(globals(), O, dc.bending)
check(s3['delta'] == d2, '3: delta = %r m, expected 255 2^-23' % s3['delta'])
states_expected('3', s3, dict({'f_n': f_n(d2), 'f_t': k_t(d1) * du, 'M': k_r * 63 * tau},
                              **torques(d2, k_t(d1) * du, k_r * 63 * tau)))
ratio = s3['f_t'] / (k_t(d2) * du)
check(pr.rel(ratio, math.sqrt(d1 / d2)) <= TOL,
      '3: YADE keeps f_t = k_t(delta1) Du_t = %.6g N after the overlap grew; LAWS.md (secant) gives '
      'k_t(delta2) Du_t = %.6g N: YADE / secant = %.15g = sqrt(delta1/delta2) (equal on paths at constant overlap only)'
      % (s3['f_t'], k_t(d2) * du, ratio))

pr.move(globals(), O, 128, w1=w, w2=w)
O.run(1, True)
s4 = pr.applied(globals(), O, dc.bending)
check(k_t(d1) * abs(du) + k_t(d2) * 128 * (R1 + R2) * w * dt > mu * abs(f_n(d2)), '4: the slip passes the friction limit')
states_expected('4', s4, dict({'f_n': f_n(d2), 'f_t': mu * f_n(d2), 'M': k_r * 63 * tau},
                              **torques(d2, mu * f_n(d2), k_r * 63 * tau)))

scene(False)
pr.move(globals(), O, 64, v2=-v, w1=w1, w2=w2)
O.run(1, True)
s5 = pr.applied(globals(), O, dc.bending)
check(s5['M'] == 0 and pr.rel(s5['T1'], k_r * 63 * tau) > 0.5,
      '5: with includeMoment = False (YADE default) M = %r and the torque on body 1 misses K_r 63 tau (caught)' % s5['M'])
check.exit()
