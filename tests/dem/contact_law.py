# ctest dem_contact_law (label dem), run as `yade -n -x tests/dem/contact_law.py ROOT`: what YADE
# applies at one contact built by verification/dem/dem_common.py, against the mapping of
# MODEL.md §5, from prescribed kinematics only (issue 20).
# Two discs of unequal radii; body 1 at the origin, body 2 on +X1 (n = e1, t = e2). For 64 steps
# body 2 approaches along -n and both discs turn at prescribed angular velocities, then one step
# at rest. Every prescribed number is a binary fraction, so the positions, the overlap and the
# turns are exact in double and the expected values follow from the kinematics alone:
#   overlap   delta = delta0 + 64 v dt                       f_n = -k_n delta      (3.1)
#   turns     th_i = 64 w_i dt                               M = K_r (th2 - th1)   (3.4)-(3.5)
#   slip at the contact, the model's (3.15) with R1, R2:     du_t = -(R1 th1 + R2 th2), f_t = k_t du_t (3.3)
# (the normal stays e1, so YADE's incremental shear update has no rotation term and is exact).
# The force and torques YADE applied to the bodies (O.forces) are checked against them, and so are
# dem_common.rolling() (what every run records) one step earlier, while the discs still turn.
# Then the same with the functor's always_use_moment_law off (YADE's default): the test must
# see the missing moment, so it cannot pass with the law the scripts used before issue 20.
import os, sys
root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..', '..')
sys.path.insert(0, os.path.join(root, 'verification', 'dem'))
sys.path.insert(0, os.path.join(root, 'tests', 'dem'))
import dem_common as dc
import prescribed as pr
from yade import utils

# Relative tolerance 1e-12 (issue 20): the expected values are exact; YADE's side rounds about
# once per step in the shear sum and the orientation products (64 steps of ~1e-16, ~1e-14).
TOL = 1e-12
k_n, k_t, k_r, mu, density = 4e7, 3e7, 7e2, 0.5, 2650.0
R1, R2 = 2.0 ** -8, 5 * 2.0 ** -10          # 3.9 mm and 4.9 mm
dt = 2.0 ** -24
steps = 64
delta0 = 2.0 ** -20                          # initial overlap [m]
v = 4.0                                      # approach speed [m/s]: 2^-22 m per step
w1, w2 = 256.0, -512.0                       # angular velocities [rad/s]: 2^-16, -2^-15 rad per step

check = pr.Checks('dem_contact_law')
rel = pr.rel

def run(moment_law):
    O.reset()
    O.dt = dt
    ids = []
    for x, r in ((0.0, R1), (R1 + R2 - delta0, R2)):
        mid = O.materials.append(dc.make_material(globals(), k_n, k_t, k_r, mu, r, density))
        b = utils.sphere((x, 0, 0), r, material=mid)
        b.state.blockedDOFs = 'xyzXYZ'       # kinematics prescribed: the integrator keeps the velocities
        ids.append(O.bodies.append(b))
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 dc.interaction_loop(globals(), moment_law=moment_law), NewtonIntegrator(damping=0.0)]
    O.bodies[0].state.angVel = Vector3(0, 0, w1)
    O.bodies[1].state.vel = Vector3(-v, 0, 0)
    O.bodies[1].state.angVel = Vector3(0, 0, w2)
    O.run(steps, True)
    i = O.interactions[0, 1]
    # one step before the end the law saw the orientations of step 63 (the discs still turn)
    m_run, th_run = dc.rolling(O, i)
    for b in O.bodies:
        b.state.vel = Vector3(0, 0, 0)
        b.state.angVel = Vector3(0, 0, 0)
    O.run(1, True)
    i = O.interactions[0, 1]
    F1, T1, T2 = O.forces.f(0), O.forces.t(0), O.forces.t(1)
    return {'f_n': -i.phys.normalForce.dot(i.geom.normal),
            'f_t': -i.phys.shearForce.dot(Vector3(0, 1, 0)),
            'M': -i.phys.moment_bending[2], 'F1x': F1[0], 'F1y': F1[1], 'T1': T1[2], 'T2': T2[2],
            'm_run': m_run, 'th_run': th_run, 'rolling_after': dc.rolling(O, i)}

# expected, from the kinematics
delta = delta0 + steps * v * dt
th1, th2 = steps * w1 * dt, steps * w2 * dt
K_r = dc.expected_kr(k_r, R1, R2)
f_n = -k_n * delta
f_t = k_t * -(R1 * th1 + R2 * th2)
M = K_r * (th2 - th1)
th_63 = (steps - 1) * (w2 - w1) * dt
want = {'f_n': f_n, 'f_t': f_t, 'M': M, 'F1x': f_n, 'F1y': f_t,
        # torques about +z: the force at the contact point (R_i - delta/2 from each centre) and M
        'T1': (R1 - delta / 2) * f_t + M, 'T2': (R2 - delta / 2) * f_t - M,
        'm_run': K_r * th_63, 'th_run': th_63}
check(abs(f_t) < mu * abs(f_n), 'the prescribed slip stays below the friction limit (|f_t| = %.1f N < mu |f_n| = %.1f N)'
      % (abs(f_t), mu * abs(f_n)))

got = run(True)
for k in ('f_n', 'f_t', 'M', 'F1x', 'F1y', 'T1', 'T2', 'm_run', 'th_run'):
    e = rel(got[k], want[k])
    check(e <= TOL, 'moment law on: %-6s = %.15g, expected %.15g (rel. error %.1e)' % (k, got[k], want[k], e))
m_after, th_after = got['rolling_after']
check(rel(m_after, M) <= TOL and rel(th_after, th2 - th1) <= TOL,
      'moment law on: dem_common.rolling() at rest = (%.15g N m, %.15g rad), expected (%.15g, %.15g)'
      % (m_after, th_after, M, th2 - th1))

off = run(False)
e_M, e_T1 = rel(off['M'], want['M']), rel(off['T1'], want['T1'])
print('moment law off (YADE default): M = %r (rel. error %.3g), T1 rel. error %.3g, f_n rel. error %.1e, f_t rel. error %.1e'
      % (off['M'], e_M, e_T1, rel(off['f_n'], f_n), rel(off['f_t'], f_t)))
check(e_M > 0.5 and e_T1 > TOL, 'with always_use_moment_law off the missing moment is caught (M error %.3g, torque error %.3g)'
      % (e_M, e_T1))
check.exit()
