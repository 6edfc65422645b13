# Biaxial test of a disc assembly between rigid frictionless walls (the band geometry), YADE.
#   yade -n -x verification/dem/walled_biaxial.py --out DIR [--n 1000 --seed 3 ...]
#   yade -n -x verification/dem/walled_biaxial.py --resume DIR      (continue an interrupted run)
# Same discs and contact-law mapping as periodic_biaxial.py (dem_common.py). Preparation as there
# (isotropic, small mu_prep, then the test's mu); then the top wall moves down at a constant
# engineering strain rate while the right wall holds sigma11 (force per height). Writes
# DIR/run.json (with the rolling_check of dem_common), DIR/series.csv (global response),
# DIR/particles_<k>.csv at a few states (x, y, radius, displacement and rotation about z since
# the start of the test) and DIR/interactions.csv (disc-disc contacts at the end, with m_roll and
# theta_roll).
# Restart: every --prep_save_every steps of the preparation, at the start of the test and at every
# snapshot the scene is saved (O.save, DIR/state_<n>.yade) with the script's own state
# (DIR/checkpoint.json, written last), and the run goes on from what it saved (O.load), so
# `--resume DIR` after an interruption continues the very run that was interrupted.
import argparse, json, math, os, sys, time
sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))  # yade sets __file__ to itself
import dem_common as dc
from yade import pack, utils

ap = argparse.ArgumentParser(prog='walled_biaxial.py')
ap.add_argument('--out', help='output directory (created); required unless --resume')
ap.add_argument('--resume', metavar='DIR', help='continue the run in DIR from its last saved state (its arguments are used)')
ap.add_argument('--interrupt_after', type=int, default=0, metavar='K',
                help='stop with exit status 3 once the run has saved its state K times in all (for the restart test)')
ap.add_argument('--prep_save_every', type=int, default=20000, metavar='STEPS',
                help='save the state every STEPS steps of the preparation (a multiple of 2000)')
ap.add_argument('--n', type=int, default=1000, help='number of discs (makeCloud may place a few fewer)')
ap.add_argument('--seed', type=int, default=3)
ap.add_argument('--aspect', type=float, default=1.6, help='height / width of the initial cloud (about 2 once prepared)')
ap.add_argument('--R', type=float, default=0.005)
ap.add_argument('--spread', type=float, default=0.15)
ap.add_argument('--k_n', type=float, default=4e7)
ap.add_argument('--k_t', type=float, default=4e7)
ap.add_argument('--k_r', type=float, default=7e2)
ap.add_argument('--mu', type=float, default=0.5)
ap.add_argument('--mu_prep', type=float, default=0.1)
ap.add_argument('--p0', type=float, default=1.38e5, help='confinement [N/m]')
ap.add_argument('--strain', type=float, default=0.12, help='final axial strain -eps22')
ap.add_argument('--inertial', type=float, default=2.5e-4, help='inertial number I of the test (sets the rate)')
ap.add_argument('--density', type=float, default=2650.0)
ap.add_argument('--damping', type=float, default=0.1)
ap.add_argument('--snapshots', type=int, default=30, help='particle snapshots over the test')
ap.add_argument('--outputs', type=int, default=150, help='output states (rotations are unwrapped at each)')
cli = ap.parse_args(sys.argv[1:])

def bad(msg):
    sys.stderr.write('walled_biaxial: %s\n' % msg)
    sys.exit(2)

RUN_ONLY = ('out', 'resume', 'interrupt_after')    # not part of the run's definition
if cli.resume:
    ck_path = os.path.join(cli.resume, 'checkpoint.json')
    if not os.path.isfile(ck_path):
        bad('--resume %s: no %s (the run saves its state from the start of the test on)' % (cli.resume, ck_path))
    with open(ck_path) as f:
        ck = json.load(f)
    args = argparse.Namespace(**dict(ck['args'], out=cli.resume, resume=cli.resume, interrupt_after=cli.interrupt_after))
else:
    ck = None
    args = cli
    if not args.out:
        bad('--out DIR is required (or --resume DIR)')
    for nm in ('R', 'p0', 'strain', 'inertial', 'density', 'aspect', 'k_n', 'k_t'):
        if not getattr(args, nm) > 0:
            bad('--%s = %r is out of range (allowed: > 0)' % (nm, getattr(args, nm)))
    if not (1 <= args.snapshots <= args.outputs):
        bad('--snapshots = %d is out of range (allowed: 1 <= snapshots <= --outputs = %d)' % (args.snapshots, args.outputs))
    if args.n < 50 or not (0 < args.spread < 0.5):
        bad('--n = %d / --spread = %r out of range (allowed: n >= 50, 0 < spread < 0.5)' % (args.n, args.spread))
    if args.k_r < 0:
        bad('--k_r = %r is out of range (allowed: >= 0)' % args.k_r)
    if args.prep_save_every < 2000 or args.prep_save_every % 2000:
        bad('--prep_save_every = %d is out of range (allowed: a multiple of 2000, >= 2000)' % args.prep_save_every)
    os.makedirs(args.out, exist_ok=True)
load_start = open('/proc/loadavg').read().split()[:3]

R, sp_ = args.R, args.spread
th = 5 * R       # half thickness of a wall box
Lz = 10 * R
zc = 0.0


def build():
    """The disc cloud, one material per disc, the four wall boxes and the engines."""
    global discs, disc_set, area_solid, walls
    area_est = args.n * math.pi * R * R * (1 + sp_ * sp_ / 3)
    W0 = math.sqrt(area_est / 0.45 / args.aspect)
    H0 = args.aspect * W0
    cloud = pack.SpherePack()
    cloud.makeCloud((R * 1.2, R * 1.2, zc), (W0 - R * 1.2, H0 - R * 1.2, zc), rMean=R, rRelFuzz=sp_,
                    num=args.n, seed=args.seed)
    for c, r in cloud:
        mid = O.materials.append(dc.make_material(globals(), args.k_n, args.k_t, args.k_r, args.mu_prep, r, args.density))
        O.bodies.append(utils.sphere(c, r, material=mid))
    for b in O.bodies:
        b.state.blockedDOFs = 'zXY'
    discs = [b.id for b in O.bodies]
    disc_set = set(discs)
    area_solid = sum(math.pi * b.shape.radius ** 2 for b in O.bodies)
    # walls: frictionless boxes, fixed (moved by their velocity)
    wmat = O.materials.append(dc.make_material(globals(), args.k_n, args.k_t, 0.0, 0.0, R, args.density))
    walls = {}
    for name, centre, half in (('left', (-th, H0 / 2, zc), (th, 2 * H0, Lz)), ('right', (W0 + th, H0 / 2, zc), (th, 2 * H0, Lz)),
                               ('bottom', (W0 / 2, -th, zc), (2 * W0, th, Lz)), ('top', (W0 / 2, H0 + th, zc), (2 * W0, th, Lz))):
        walls[name] = O.bodies.append(utils.box(center=centre, extents=half, fixed=True, material=wmat))
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
                 dc.interaction_loop(globals(), walls=True), NewtonIntegrator(damping=0.2),
                 PyRunner(command='servo()', iterPeriod=SERVO_PERIOD)]
    O.dt = 0.4 * utils.PWaveTimeStep()


def newton():
    return next(e for e in O.engines if isinstance(e, NewtonIntegrator))


def box():
    x0 = O.bodies[walls['left']].state.pos[0] + th
    x1 = O.bodies[walls['right']].state.pos[0] - th
    y0 = O.bodies[walls['bottom']].state.pos[1] + th
    y1 = O.bodies[walls['top']].state.pos[1] - th
    return x1 - x0, y1 - y0

def wall_stress():
    """sigma11, sigma22 (tension positive) from the right and top walls' forces per length
    (the discs push the right wall to +x and the top wall to +y when compressed)."""
    w, h = box()
    return -O.forces.f(walls['right'])[0] / h, -O.forces.f(walls['top'])[1] / w

state = {'mode': 'iso', 'v_top': 0.0, 'rmax': 20.0, 'gain': 0.3, 'I': {'right': 0.0, 'top': 0.0}}
SERVO_PERIOD = 5
INTEGRAL = 0.05   # per servo period: an integral time of 20 periods against the proportional ~3

def wall_stiffness(wid):
    """sum of K_n over the wall's contacts: the stiffness the wall feels over a few steps
    (the packing behind them only softens it, so a gain < 1 on it under-corrects: stable)."""
    k = 0.0
    for i in O.interactions.withBody(wid):
        if i.isReal:
            k += i.phys.kn
    return k

def servo():
    """Proportional-integral control of each servoed wall. The proportional part moves the wall,
    over the next SERVO_PERIOD steps, by gain times the displacement that would cancel its force
    error on its own contacts (a gain on a packing-scale stiffness instead chattered: the wall
    contacts are h/2R times stiffer). The integral part learns the velocity the packing needs
    (the lateral expansion in the test): without it the error is that velocity over the
    proportional gain, tens of per cent of p0 at the test rate. It is not accumulated while the
    velocity is at its bound rmax (strain per unit time), so no wind-up during compaction."""
    w, h = box()
    def v_for(name, axis, length, span):
        wid = walls[name]
        f = O.forces.f(wid)[axis]          # the discs push the right/top wall to +x/+y
        err = f - args.p0 * span           # > 0: too much compression, move out
        k = wall_stiffness(wid)
        vmax = state['rmax'] * length
        if k <= 0:
            state['I'][name] = 0.0
            return -vmax                   # no contact yet: close in
        vp = state['gain'] * err / (k * O.dt * SERVO_PERIOD)
        v = vp + state['I'][name]
        if abs(v) < vmax:
            state['I'][name] += INTEGRAL * vp
        return max(-vmax, min(vmax, v))
    O.bodies[walls['right']].state.vel = Vector3(v_for('right', 0, w, h), 0, 0)
    if state['mode'] == 'iso':
        O.bodies[walls['top']].state.vel = Vector3(0, v_for('top', 1, h, w), 0)
    else:
        O.bodies[walls['top']].state.vel = Vector3(0, state['v_top'], 0)

PREP_MAX_STEPS = 300000   # per stage of the preparation

def settle(tag):
    """Run the current preparation stage until the unbalanced force and both wall stresses settle,
    saving the state every --prep_save_every steps (run['prep_done'] counts the stage's steps)."""
    while run['prep_done'] < PREP_MAX_STEPS:
        O.run(2000, True)
        run['prep_done'] += 2000
        run['prep_steps'] += 2000
        s11, s22 = wall_stress()
        if run['prep_done'] % 20000 == 0:
            print('walled_biaxial: %s step %d: sigma11/p0 %.4f, sigma22/p0 %.4f, unbalanced %.2e, box %.4f x %.4f m' % (
                (tag, run['prep_done'], -s11 / args.p0, -s22 / args.p0, utils.unbalancedForce()) + box()), flush=True)
        # walls see few contacts: 1 % of p0 and an unbalanced force of 2e-3 (the periodic cell: 0.5 %, 1e-3)
        if utils.unbalancedForce() < 2e-3 and abs(s11 + args.p0) < 1e-2 * args.p0 and abs(s22 + args.p0) < 1e-2 * args.p0:
            return
        if run['prep_done'] % args.prep_save_every == 0:
            checkpoint()
    sys.stderr.write('walled_biaxial: %s did not settle in %d steps (stresses %r, unbalanced %g)\n'
                     % (tag, PREP_MAX_STEPS, wall_stress(), utils.unbalancedForce()))
    sys.exit(1)

def contact_state():
    """Disc-disc contacts after preparation: coordination number Z = 2 contacts / discs and the
    mean normal force (negative in compression, as f_initial), for the model's mapping."""
    fn = []
    for i in O.interactions:
        if i.isReal and i.id1 in disc_set and i.id2 in disc_set and i.geom.penetrationDepth > 0:
            fn.append(-i.phys.normalForce.norm())
    return {'Z': 2.0 * len(fn) / len(discs), 'fn_mean': sum(fn) / len(fn) if fn else 0.0, 'contacts': len(fn)}

# accumulated rotation about z: the orientation's angle, unwrapped at every output state (a disc
# turns far less than pi between two outputs; no per-step python)
def track_rot():
    for k, i in enumerate(discs):
        a = dc.z_angle(O.bodies[i].state.ori)
        run['rot'][k] += dc.wrap(a - run['ang_last'][k])
        run['ang_last'][k] = a

def record(step):
    track_rot()
    w, h = box()
    s11, s22 = wall_stress()
    w0, h0 = run['w0'], run['h0']
    # eps_v_log = ln(A/A0), the volumetric strain at any strain (eps_v is the small-strain sum)
    run['rows'].append({'step': step, 'eps11': w / w0 - 1, 'eps22': h / h0 - 1, 'gamma': (w / w0 - 1) - (h / h0 - 1),
                        'eps_v': (w / w0 - 1) + (h / h0 - 1), 'eps_v_log': math.log(w * h / (w0 * h0)),
                        's11': s11, 's22': s22, 'stress_ratio': s22 / s11,
                        'void_ratio': (w * h - area_solid) / area_solid})

def snapshot(k, step):
    lines = ['id,x,y,r,ux,uy,rot']
    for n, i in enumerate(discs):
        b = O.bodies[i]
        u = b.state.pos - Vector3(*run['pos0'][n])
        lines.append('%d,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e' % (i, b.state.pos[0], b.state.pos[1], b.shape.radius,
                                                            u[0], u[1], run['rot'][n]))
    name = 'particles_%d.csv' % k
    dc.write_atomic(os.path.join(args.out, name), '\n'.join(lines) + '\n')
    run['snaps'].append({'file': name, 'step': step, 'gamma': run['rows'][-1]['gamma'], 'eps22': run['rows'][-1]['eps22']})

def checkpoint():
    """Save the scene and the script's state, then continue from what was saved: a run resumed
    from here and the run that saved it go on from the same loaded state (the collider and the
    interaction order are rebuilt by O.load in both). Stops the run (exit status 3) at the
    --interrupt_after-th save."""
    run['saves'] += 1
    scene = 'state_%d.yade' % run['saves']
    tmp = os.path.join(args.out, '.tmp_' + scene)
    O.save(tmp)
    os.replace(tmp, os.path.join(args.out, scene))
    run['prep_seconds' if run['phase'] == 'prep' else 'test_seconds'] += time.time() - run_clock[0]
    run_clock[0] = time.time()
    dc.write_json(os.path.join(args.out, 'checkpoint.json'),
                  {'args': {a: v for a, v in vars(args).items() if a not in RUN_ONLY}, 'scene': scene,
                   'servo': state, 'walls': walls, 'discs': discs, 'area_solid': area_solid, 'run': run})
    for f in os.listdir(args.out):       # the older states are superseded
        if f.startswith('state_') and f != scene:
            os.remove(os.path.join(args.out, f))
    restore(json.load(open(os.path.join(args.out, 'checkpoint.json'))))
    if run['saves'] == args.interrupt_after:
        print('walled_biaxial: interrupted after save %d (%s, --interrupt_after)' % (run['saves'], run['phase']), flush=True)
        sys.exit(3)

def restore(c):
    global walls, discs, disc_set, area_solid, run
    O.load(os.path.join(args.out, c['scene']))
    state.clear(); state.update(c['servo'])
    walls, discs, area_solid, run = c['walls'], c['discs'], c['area_solid'], c['run']
    disc_set = set(discs)

def start_test():
    """After the preparation: the test's rate, length and output plan, the reference state of the
    displacements and rotations, the first output, the first save."""
    run['prep_seconds'] += time.time() - run_clock[0]
    run_clock[0] = time.time()
    rho2 = 4.0 / 3.0 * R * args.density
    rate = args.inertial / (2 * R * math.sqrt(rho2 / args.p0))
    w0, h0 = box()
    steps_total = int(math.ceil(args.strain / (rate * O.dt)))
    every = max(1, steps_total // args.outputs)
    n_out = -(-steps_total // every)   # output states after the start
    run.update({'phase': 'test', 'initial_contacts': contact_state(),
                'rate': rate, 'w0': w0, 'h0': h0, 'steps_total': steps_total, 'every': every,
                # snapshot k (1..snapshots) at the output closest to k/snapshots of the test, the last at its end
                'snap_at': [max(1, round(n_out * (k + 1) / args.snapshots)) for k in range(args.snapshots)],
                'pos0': [list(O.bodies[i].state.pos) for i in discs], 'rot': [0.0] * len(discs),
                'ang_last': [dc.z_angle(O.bodies[i].state.ori) for i in discs], 'rows': [], 'snaps': [],
                'step': 0, 'k': 0, 'j': 0})
    state['mode'] = 'test'
    state['rmax'] = 5 * rate             # the lateral wall may follow the test (as in the periodic cell)
    state['v_top'] = -rate * h0          # constant engineering strain rate of the height
    servo()
    record(0)
    checkpoint()

run_clock = [time.time()]
if ck is None:
    build()
    run = {'phase': 'prep', 'stage': 0, 'prep_done': 0, 'prep_steps': 0, 'saves': 0, 'prep_seconds': 0.0,
           'test_seconds': 0.0, 'sessions': [load_start]}
else:
    restore(ck)
    run['sessions'].append(load_start)
    run_clock[0] = time.time()
    print('walled_biaxial: resumed %s after save %d (%s)' % (args.out, run['saves'], run['phase']), flush=True)
if run['phase'] == 'prep':
    if run['stage'] == 0:
        settle('preparation')
        state['rmax'] = 2.0
        for m in [O.materials[k] for k in range(len(discs))]:   # one material per disc, the wall last
            m.frictionAngle = math.atan(args.mu)
        for i in O.interactions:
            if i.isReal and i.id1 in disc_set and i.id2 in disc_set:
                i.phys.tangensOfFrictionAngle = args.mu
        newton().damping = args.damping
        run['stage'], run['prep_done'] = 1, 0
    settle('equilibrium at the test friction')
    print('walled_biaxial: prepared in %d steps, %.0f s' % (run['prep_steps'], run['prep_seconds'] + time.time() - run_clock[0]),
          flush=True)
    start_test()

t_test = time.time()
while run['step'] < run['steps_total']:
    n = min(run['every'], run['steps_total'] - run['step'])
    O.run(n, True)
    run['step'] += n
    run['j'] += 1
    record(run['step'])
    if run['k'] < args.snapshots and run['j'] >= run['snap_at'][run['k']]:
        run['k'] += 1
        snapshot(run['k'], run['step'])
        print('walled_biaxial: step %d of %d, gamma %.4f, ratio %.3f, %.0f s' % (
            run['step'], run['steps_total'], run['rows'][-1]['gamma'], run['rows'][-1]['stress_ratio'],
            time.time() - t_test), flush=True)
        checkpoint()
run['test_seconds'] += time.time() - run_clock[0]
cols = ['step', 'eps11', 'eps22', 'gamma', 'eps_v', 'eps_v_log', 's11', 's22', 'stress_ratio', 'void_ratio']
rows = run['rows']
dc.write_atomic(os.path.join(args.out, 'series.csv'), dc.csv_text(rows, cols))
dc.write_atomic(os.path.join(args.out, 'interactions.csv'), dc.interactions_text(O, disc_set))
dc.write_json(os.path.join(args.out, 'run.json'), {
    'program': 'verification/dem/walled_biaxial.py', 'args': {a: v for a, v in vars(args).items() if a not in RUN_ONLY},
    'versions': dc.versions(),
    'n_discs': len(discs), 'width0': run['w0'], 'height0': run['h0'], 'dt': O.dt, 'rate': run['rate'],
    'steps_test': run['steps_total'], 'steps_preparation': run['prep_steps'], 'snapshots': run['snaps'],
    'initial_void_ratio': rows[0]['void_ratio'],
    'initial_state': dict(run['initial_contacts'], void_ratio=rows[0]['void_ratio']),
    'radius_mean': sum(O.bodies[i].shape.radius for i in discs) / len(discs),
    'stiffness_check': dc.stiffness_record(O, args.k_n, args.k_t, args.k_r, disc_set),
    'rolling_check': dc.rolling_check(O, args.k_r, disc_set),
    'law_settings': dc.LAW_SETTINGS,
    'walls': 'frictionless boxes; left and bottom fixed, right holds sigma11, top moves at the rate',
    'restart': {'saves': run['saves'], 'sessions': len(run['sessions']), 'prep_save_every': args.prep_save_every},
    'wall_seconds': {'preparation': run['prep_seconds'], 'test': run['test_seconds']},
    'load_average': {'sessions_start': run['sessions'], 'end': open('/proc/loadavg').read().split()[:3]},
    'cost_us_per_particle_step': 1e6 * run['test_seconds'] / (run['steps_total'] * len(discs))})
for f in os.listdir(args.out):           # the run is complete: its saved states are not needed
    if f.startswith('state_') or f == 'checkpoint.json':
        os.remove(os.path.join(args.out, f))
print('walled_biaxial: %d discs, %d test steps, %.0f s; wrote %s' % (len(discs), run['steps_total'],
                                                                   run['prep_seconds'] + run['test_seconds'], args.out))
sys.exit(0)
