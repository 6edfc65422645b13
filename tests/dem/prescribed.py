# Shared by the contact-law tests of tests/dem (run inside `yade -n -x`): two discs with prescribed
# kinematics (every degree of freedom blocked, so NewtonIntegrator keeps the velocities the test
# sets) and the pass/fail bookkeeping. Standard library and the YADE namespace only.
import sys
from yade import utils


class Checks:
    """Prints every check; exit() ends the test with 1 if any failed."""

    def __init__(self, name):
        self.name, self.failures = name, []

    def __call__(self, cond, what):
        print(('ok:   ' if cond else 'FAIL: ') + what)
        if not cond:
            self.failures.append(what)

    def exit(self):
        print('%s: %s' % (self.name, 'FAILED' if self.failures else 'passed'))
        sys.exit(1 if self.failures else 0)


def rel(got, want):
    return abs(got - want) / abs(want)


def two_discs(yade_ns, O, make_material, loop, radii, x2, dt):
    """Body 0 of radius radii[0] at the origin, body 1 of radius radii[1] at (x2, 0, 0) on +X1
    (n = e1, t = e2), all degrees of freedom blocked; materials from make_material(r), the
    InteractionLoop loop."""
    O.reset()
    O.dt = dt
    for x, r in ((0.0, radii[0]), (x2, radii[1])):
        mid = O.materials.append(make_material(r))
        b = utils.sphere((x, 0, 0), r, material=mid)
        b.state.blockedDOFs = 'xyzXYZ'
        O.bodies.append(b)
    O.engines = [yade_ns['ForceResetter'](), yade_ns['InsertionSortCollider']([yade_ns['Bo1_Sphere_Aabb']()]),
                 loop, yade_ns['NewtonIntegrator'](damping=0.0)]


def move(yade_ns, O, steps, v2=0.0, w1=0.0, w2=0.0):
    """steps steps with body 1 moving at v2 along X1 and the discs turning at w1, w2 about +z, then
    the velocities set to 0 (the next step is a step at rest)."""
    V = yade_ns['Vector3']
    O.bodies[1].state.vel = V(v2, 0, 0)
    O.bodies[0].state.angVel = V(0, 0, w1)
    O.bodies[1].state.angVel = V(0, 0, w2)
    if steps:
        O.run(steps, True)
    for b in O.bodies:
        b.state.vel = V(0, 0, 0)
        b.state.angVel = V(0, 0, 0)


def applied(yade_ns, O, bending):
    """What the law applied at the last step: f_n, f_t (seen from body 0, MODEL.md §1), the model's
    M (the moment on body 0 about +z) and the force and torques on the bodies (O.forces)."""
    i = O.interactions[0, 1]
    F1 = O.forces.f(0)
    return {'f_n': -i.phys.normalForce.dot(i.geom.normal),
            'f_t': -i.phys.shearForce.dot(yade_ns['Vector3'](0, 1, 0)),
            'M': -bending(i.phys)[2], 'F1x': F1[0], 'F1y': F1[1],
            'T1': O.forces.t(0)[2], 'T2': O.forces.t(1)[2], 'delta': i.geom.penetrationDepth}
