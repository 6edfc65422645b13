# Biaxial test of a polydisperse disc assembly in a periodic cell (homogeneous response), YADE.
#   yade -n -x verification/dem/periodic_biaxial.py --out DIR [--n 2000 --seed 1 ...]
# Writes DIR/run.json (parameters, seed, versions, stiffnesses read back, initial state),
# DIR/series.csv (one row per output state), DIR/sliding_bins.csv (sliding fraction by contact
# direction) and DIR/interactions.csv (radii, the stiffnesses YADE uses and the rolling moment and
# relative rotation of every contact, at the end; run.json's rolling_check sums them up). Compression along X2 at a constant rate, sigma11 held (SHEARBAND.md §1).
# --law rolling_limit | hertz_mindlin (with --eta_r, or --E_p and --nu_p): the other contact laws of
# LAWS.md, as dem_common.ContactLaw builds them (default paper: the mapping of MODEL.md §5).
# Preparation: isotropic compression to the confinement with a small friction mu_prep (frictionless
# preparation with rolling springs creeps without converging, issue 13), then the test's mu.
import argparse, math, os, sys, time
sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))  # yade sets __file__ to itself
import dem_common as dc
from yade import pack, utils

ap = argparse.ArgumentParser(prog='periodic_biaxial.py')
ap.add_argument('--out', required=True, help='output directory (created)')
ap.add_argument('--n', type=int, default=2000, help='number of discs')
ap.add_argument('--seed', type=int, default=1, help='seed of the random disc cloud')
ap.add_argument('--R', type=float, default=0.005, help='mean radius [m] (MODEL.md R)')
ap.add_argument('--spread', type=float, default=0.15, help='radius spread: R_i uniform in R(1 +- spread)')
ap.add_argument('--k_n', type=float, default=4e7, help='normal contact stiffness [N/m]')
ap.add_argument('--k_t', type=float, default=4e7, help='tangential contact stiffness [N/m]')
ap.add_argument('--k_r', type=float, default=7e2, help='rolling stiffness k_s = k_ns [N m/rad]')
ap.add_argument('--mu', type=float, default=0.5, help='friction coefficient of the test')
ap.add_argument('--mu_prep', type=float, default=0.1, help='friction coefficient during preparation')
ap.add_argument('--p0', type=float, default=1.38e5,
                help='confinement [N/m] (default: N(0.25) f_initial/(2 pi R (1.25)), (3.2) at g = 0.05)')
ap.add_argument('--strain', type=float, default=0.2, help='final axial strain -eps22')
ap.add_argument('--inertial', type=float, default=2e-4, help='inertial number I of the test (sets the rate)')
ap.add_argument('--density', type=float, default=2650.0, help='particle density [kg/m^3] (spheres)')
ap.add_argument('--damping', type=float, default=0.1, help='local damping of the test (0.2 in preparation)')
ap.add_argument('--outputs', type=int, default=80, help='number of output states over the test')
ap.add_argument('--prep_max_steps', type=int, default=400000, help='preparation step limit')
ap.add_argument('--law', default='paper', help='contact law (LAWS.md, dem_common.ContactLaw): ' + ' | '.join(dc.LAWS))
ap.add_argument('--eta_r', type=float, help='rolling_limit: moment cap eta_r R |f_n| (default %g)' % dc.LAW_PARAMS['rolling_limit']['eta_r'])
ap.add_argument('--E_p', type=float, help="hertz_mindlin: particle Young's modulus [Pa] (default %g)" % dc.LAW_PARAMS['hertz_mindlin']['E_p'])
ap.add_argument('--nu_p', type=float, help="hertz_mindlin: particle Poisson's ratio (default %g)" % dc.LAW_PARAMS['hertz_mindlin']['nu_p'])
ap.add_argument('--record_creation_turns', action='store_true',
                help="tests: record each contact's relative turn at its creation (dem_common.CreationTurns; "
                     "a python pass over the interactions every step, for a few hundred discs)")
args = ap.parse_args(sys.argv[1:])

def bad(name, value, allowed):
    sys.stderr.write('periodic_biaxial: %s = %r is out of range (allowed: %s)\n' % (name, value, allowed))
    sys.exit(2)

if args.n < 20: bad('--n', args.n, '>= 20')
if not (0 < args.spread < 0.5): bad('--spread', args.spread, '0 < spread < 0.5')
for nm in ('R', 'k_n', 'k_t', 'p0', 'strain', 'inertial', 'density'):
    if not getattr(args, nm) > 0: bad('--' + nm, getattr(args, nm), '> 0')
if args.k_r < 0: bad('--k_r', args.k_r, '>= 0')
if args.mu < 0 or args.mu_prep < 0: bad('--mu/--mu_prep', (args.mu, args.mu_prep), '>= 0')
if not (0 <= args.damping < 1): bad('--damping', args.damping, '0 <= damping < 1')
if args.outputs < 2: bad('--outputs', args.outputs, '>= 2')
try:
    law = dc.ContactLaw(args.law, args.k_n, args.k_t, args.k_r, args.R,
                        eta_r=args.eta_r, E_p=args.E_p, nu_p=args.nu_p)
except dc.LawError as e:
    bad(*e.args)
os.makedirs(args.out, exist_ok=True)
t_start = time.time()
load_start = open('/proc/loadavg').read().split()[:3]

# ---------------------------------------------------------------- the assembly
R, sp_ = args.R, args.spread
area_est = args.n * math.pi * R * R * (1 + sp_ * sp_ / 3)    # E[r^2] of the uniform spread
L0 = math.sqrt(area_est / 0.45)                              # initial packing fraction 0.45
Lz = 6 * R * (1 + sp_)                                       # no contacts with z images
O.periodic = True
O.cell.hSize = Matrix3(L0, 0, 0, 0, L0, 0, 0, 0, Lz)
cloud = pack.SpherePack()
made = cloud.makeCloud((0, 0, Lz / 2), (L0, L0, Lz / 2), rMean=R, rRelFuzz=sp_, num=args.n,
                       periodic=True, seed=args.seed)
if made != args.n:
    sys.stderr.write('periodic_biaxial: the cloud holds %d discs, not --n = %d\n' % (made, args.n))
    sys.exit(1)
for c, r in cloud:
    mid = O.materials.append(law.material(globals(), args.mu_prep, r, args.density))
    b = utils.sphere(c, r, material=mid)
    O.bodies.append(b)
for b in O.bodies:
    b.state.blockedDOFs = 'zXY'      # discs: translation in the plane, rotation about z only
area_solid = sum(math.pi * b.shape.radius ** 2 for b in O.bodies)

newton = NewtonIntegrator(damping=0.2)
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
             law.interaction_loop(globals()), newton]
creation = None
if args.record_creation_turns:
    creation = dc.CreationTurns(O)
    O.engines = O.engines[:-1] + [PyRunner(command='creation.watch()', iterPeriod=1), newton]
# dt: 0.4 of the p-wave step of the smallest disc (the rotational modes with k_t and k_r at the
# paper's values are within a factor 2 of the translational one); Hertz: dem_common.ContactLaw.time_step
O.dt = law.time_step(utils, args.p0, min(b.shape.radius for b in O.bodies), args.density)

# ---------------------------------------------------------------- strain-rate servo
# The cell's velocity gradient is set every step. A stress-controlled direction follows
#   d eps = -gain (sigma - sigma_target) / K_aff,  K_aff = (1/A) sum_c k_n n_a^2 l_a^2,
# the affine stiffness (an upper bound of the true one, so gain < 1 under-corrects: stable).
target = -args.p0
state = {'mask': (True, True), 'rate22': 0.0, 'K': (0.0, 0.0), 'rmax': 0.0, 'H0': (1.0, 1.0)}

def affine_stiffness():
    H = O.cell.hSize
    A = H[0, 0] * H[1, 1]
    k1 = k2 = 0.0
    if law.name == 'hertz_mindlin':    # the tangent normal stiffness of each contact (MindlinPhys.kn)
        for i in O.interactions:
            if i.isReal and i.geom.penetrationDepth > 0:
                n = i.geom.normal
                l = O.bodies[i.id2].state.pos + H * i.cellDist - O.bodies[i.id1].state.pos
                k1 += i.phys.kn * (n[0] * l[0]) ** 2
                k2 += i.phys.kn * (n[1] * l[1]) ** 2
        return k1 / A, k2 / A
    for c in dc.contacts(O):
        k1 += args.k_n * (c[2] * c[6]) ** 2
        k2 += args.k_n * (c[3] * c[7]) ** 2
    return k1 / A, k2 / A

def servo():
    H = O.cell.hSize
    A = H[0, 0] * H[1, 1]
    if O.iter % 500 == 0 or state['K'][0] <= 0:
        state['K'] = affine_stiffness()
    s = utils.getStress(A)
    rates = []
    for a in (0, 1):
        if state['mask'][a]:
            K = state['K'][a]
            if K <= 0:
                r = -state['rmax']
            else:
                r = -0.3 * (s[a, a] - target) / (K * O.dt * SERVO_PERIOD)
            r = max(-state['rmax'], min(state['rmax'], r))
        else:
            # constant engineering strain rate (the model's eps is u_a,b, not ln L)
            r = state['rate22'] * state['H0'][a] / H[a, a]
        rates.append(r)
    O.cell.velGrad = Matrix3(rates[0], 0, 0, 0, rates[1], 0, 0, 0, 0)

SERVO_PERIOD = 5   # steps between servo updates (python per step would cost more than the DEM)
O.engines = O.engines + [PyRunner(command='servo()', iterPeriod=SERVO_PERIOD, label='servoRunner')]

def stress_error():
    H = O.cell.hSize
    s = utils.getStress(H[0, 0] * H[1, 1])
    return max(abs(s[0, 0] - target), abs(s[1, 1] - target)) / args.p0

def settle(max_steps, tag):
    """Run until the unbalanced force < 1e-3 and both stresses within 0.5 % of the target."""
    done = 0
    while done < max_steps:
        O.run(2000, True)
        done += 2000
        if len(O.interactions) > 0 and utils.unbalancedForce() < 1e-3 and stress_error() < 5e-3:
            return done
    sys.stderr.write('periodic_biaxial: %s did not settle in %d steps (unbalanced %.3g, stress error %.3g)\n'
                     % (tag, max_steps, utils.unbalancedForce(), stress_error()))
    sys.exit(1)

# ---------------------------------------------------------------- preparation
state['rmax'] = 20.0            # fast isotropic compression (1/s), then the servo settles it
prep_steps = settle(args.prep_max_steps, 'preparation (mu_prep)')
print('periodic_biaxial: prepared in %d steps, %.0f s' % (prep_steps, time.time() - t_start), flush=True)
state['rmax'] = 2.0
for m in O.materials:
    m.frictionAngle = math.atan(args.mu)
for i in O.interactions:
    if i.isReal:
        i.phys.tangensOfFrictionAngle = args.mu
newton.damping = args.damping
prep_steps += settle(args.prep_max_steps, 'equilibrium at the test friction')
stiff = dc.stiffness_record(O, args.k_n, args.k_t, args.k_r, law=law)
init_row, _ = dc.measure(O, area_solid)

# ---------------------------------------------------------------- the biaxial test
# rate from the inertial number I = rate * d * sqrt(rho_2D / p0), rho_2D = m / (pi R^2)
rho2 = 4.0 / 3.0 * R * args.density
rate = args.inertial / (2 * R * math.sqrt(rho2 / args.p0))
state['mask'] = (True, False)
state['rate22'] = -rate
state['rmax'] = 5 * rate
H0 = Matrix3(O.cell.hSize)
state['H0'] = (H0[0, 0], H0[1, 1])
steps_total = int(math.ceil(args.strain / (rate * O.dt)))
every = max(1, steps_total // args.outputs)
cols = ['step', 'eps11', 'eps22', 'gamma', 'eps_v', 'eps_v_log', 's11', 's12', 's21', 's22', 'stress_ratio',
        'sin_phi', 'void_ratio', 'Z', 'Z_mech', 'n_contacts', 'n_rattlers', 'fn_mean', 'a_c',
        'theta_c', 'a_n', 'theta_n', 'a_t', 'theta_t', 'sliding_fraction', 'unbalanced']
rows, bin_rows = [], []

def record(step):
    H = O.cell.hSize
    e11 = H[0, 0] / H0[0, 0] - 1.0     # engineering strains (the model's eps is u_a,b)
    e22 = H[1, 1] / H0[1, 1] - 1.0
    r, bins = dc.measure(O, area_solid)
    # eps_v_log = ln(A/A0): the volumetric strain at any strain (eps_v = e11 + e22 is the model's
    # small-strain measure, (3.25))
    r.update({'step': step, 'eps11': e11, 'eps22': e22, 'gamma': e11 - e22, 'eps_v': e11 + e22,
              'eps_v_log': math.log((1 + e11) * (1 + e22)),
              'stress_ratio': r['s22'] / r['s11'],
              'sin_phi': (r['s11'] - r['s22']) / -(r['s11'] + r['s22']),
              'unbalanced': utils.unbalancedForce()})
    rows.append(r)
    for b in bins:
        b.update({'step': step, 'gamma': e11 - e22})
        bin_rows.append(b)

servo()                      # the test's velocity gradient from its first step on
t_test = time.time()
record(0)
step = 0
while step < steps_total:
    n = min(every, steps_total - step)
    O.run(n, True)
    step += n
    record(step)
    if len(rows) % 10 == 1:
        print('periodic_biaxial: step %d of %d, gamma %.4f, sigma22/sigma11 %.3f, %.0f s'
              % (step, steps_total, rows[-1]['gamma'], rows[-1]['stress_ratio'], time.time() - t_test), flush=True)
t_end = time.time()
# the 2D stress of dem_common.measure against YADE's own sum (getStress with the cell area)
H = O.cell.hSize
ys = utils.getStress(H[0, 0] * H[1, 1])
mine = rows[-1]
stress_check = max(abs(mine[k] - ys[a, b]) for k, a, b in
                   (('s11', 0, 0), ('s12', 0, 1), ('s21', 1, 0), ('s22', 1, 1))) / args.p0

meta = {'program': 'verification/dem/periodic_biaxial.py', 'args': vars(args),
        'versions': dc.versions(), 'n_discs': len(O.bodies),
        'radius_min': min(b.shape.radius for b in O.bodies),
        'radius_max': max(b.shape.radius for b in O.bodies),
        'radius_mean': sum(b.shape.radius for b in O.bodies) / len(O.bodies),
        'area_solid': area_solid, 'dt': O.dt, 'rate': rate, 'steps_test': steps_total,
        'steps_preparation': prep_steps,
        'mapping': law.mapping(), 'law': dict(law.params, name=law.name),
        'stiffness_check': stiff, 'initial_state': init_row,
        'rolling_check': dc.rolling_check(O, args.k_r, law=law, creation=creation),
        'stress_vs_yade_getStress_rel_p0': stress_check,
        'sliding_tolerance': '|f_t| >= mu |f_n| (1 - 1e-6): the law rescales sliding contacts to mu f_n',
        'wall_seconds': {'preparation': t_test - t_start, 'test': t_end - t_test},
        'load_average': {'start': load_start, 'end': open('/proc/loadavg').read().split()[:3]},
        'cost_us_per_particle_step': 1e6 * (t_end - t_test) / (steps_total * len(O.bodies))}
dc.write_atomic(os.path.join(args.out, 'series.csv'), dc.csv_text(rows, cols))
dc.write_atomic(os.path.join(args.out, 'sliding_bins.csv'),
                dc.csv_text(bin_rows, ['step', 'gamma', 'theta_deg', 'n', 'sliding_plus', 'sliding_minus']))
dc.write_atomic(os.path.join(args.out, 'interactions.csv'), dc.interactions_text(O, law=law))
dc.write_json(os.path.join(args.out, 'run.json'), meta)
print('periodic_biaxial: %d discs, nu0 %.4f, Z %.3f, f_mean %.1f N, %d test steps, %.0f s; wrote %s'
      % (len(O.bodies), init_row['void_ratio'], init_row['Z'], init_row['fn_mean'], steps_total,
         t_end - t_start, args.out))
sys.exit(0)
