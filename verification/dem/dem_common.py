# Shared by the YADE scripts of verification/dem (run inside `yade -n -x`): the mapping of the
# model's contact laws (MODEL.md §5) onto YADE's CohFrictMat, the 2D measurements, and the
# run record. Only the YADE python API and the standard library (yade's python has no numpy
# guarantee beyond its own needs).
import json, math, os, subprocess, sys, tempfile

# ---------------------------------------------------------------- the contact-law mapping
# Per particle i: young = k_n/R_i, poisson = k_t/k_n, alphaKr = k_r/(k_t R_i^2). YADE's Ip2
# (Ip2_CohFrictMat_CohFrictMat_CohFrictPhys) builds, for the pair (1, 2),
#   K_n = 2 E1 R1 E2 R2 / (E1 R1 + E2 R2)           = k_n       (every pair)
#   K_t = 2 E1 R1 v1 E2 R2 v2 / (E1 R1 v1 + E2 R2 v2) = k_t       (every pair)
#   K_r = R1 R2 K_t * 2 a1 a2 / (a1 + a2)            = k_r * 2 R1 R2 / (R1^2 + R2^2)
# so k_n and k_t are exact and K_r equals k_r for equal radii and is at most a few per cent
# smaller for unequal ones (0.956 k_r at the extreme ratio 0.85/1.15 of a ±15 % spread).
# Restriction: the law has one rolling stiffness for sliding and non-sliding contacts, so the
# DEM realises k_s = k_ns = k_r only (MODEL.md (3.4)-(3.5) with k_s != k_ns is not covered).


def expected_kr(k_r, r1, r2):
    """The rolling stiffness YADE's Ip2 gives the pair under the mapping above."""
    return k_r * 2.0 * r1 * r2 / (r1 * r1 + r2 * r2)


def make_material(yade_ns, k_n, k_t, k_r, mu, r, density):
    """One CohFrictMat per particle (young and alphaKr depend on R_i)."""
    return yade_ns['CohFrictMat'](
        young=k_n / r, poisson=k_t / k_n, alphaKr=k_r / (k_t * r * r), alphaKtw=0.0,
        frictionAngle=math.atan(mu), etaRoll=-1.0, etaTwist=-1.0, momentRotationLaw=True,
        isCohesive=False, normalCohesion=0.0, shearCohesion=0.0, density=density)


# What Law2_ScGeom6D_CohFrictPhys_CohesionMoment (YADE 2023.02a) does with these materials:
# - its moment law runs only when phys.momentRotationLaw and (the contact is cohesive or the
#   functor's always_use_moment_law): the contacts here are never cohesive (isCohesive=False,
#   cohesionBroken stays True), so without always_use_moment_law no contact has a moment (issue 20);
# - total form (useIncrementalForm False): moment_bending = kr * bending, bending the relative
#   rotation since the contact's creation (ScGeom6D: the angle-axis vector of
#   q1 q1_0^-1 q2_0 q2^-1, wrapped to (-pi, pi]); for discs turning about z, bending_z = th1 - th2;
# - torque -moment_bending on body 1, +moment_bending on body 2; etaRoll < 0: no rolling limit.
# So the model's M = k_r dw (3.4)-(3.5), dw = th2 - th1 seen from body 1 (MODEL.md §4), is
# M = -moment_bending_z, the torque on body 1. The Ig2 (updateRotations, avoidGranularRatcheting
# left at their defaults True) and the Ip2 of the mapping above complete the law.
LAW_SETTINGS = {'always_use_moment_law': True, 'useIncrementalForm': False}


def interaction_loop(yade_ns, walls=False, moment_law=True):
    """The InteractionLoop of every DEM script and test: disc-disc (and disc-box with walls)
    geometry, the Ip2 of the mapping and the Law2 with its moment law applied to every contact.
    moment_law=False (YADE's default) only for the contact-law test to show what it catches."""
    ig2 = [yade_ns['Ig2_Sphere_Sphere_ScGeom6D']()]
    if walls:
        ig2.append(yade_ns['Ig2_Box_Sphere_ScGeom6D']())
    return yade_ns['InteractionLoop'](
        ig2, [yade_ns['Ip2_CohFrictMat_CohFrictMat_CohFrictPhys']()],
        [yade_ns['Law2_ScGeom6D_CohFrictPhys_CohesionMoment'](
            **dict(LAW_SETTINGS, always_use_moment_law=moment_law))])


# ---------------------------------------------------------------- the other contact laws
# LAWS.md §1-2, issue 22: `--law paper|rolling_limit|hertz_mindlin`, each built here only.
#
# rolling_limit (LAWS.md §1): the paper's mapping (above) with a rolling limit. YADE's Ip2 sets
# maxRollPl = min(etaRoll_1 R1, etaRoll_2 R2) and the Law2 caps |moment_bending| at
# maxRollPl |f_n|: a CohFrictMat user's etaRoll = eta_r gives the cap eta_r min(R1, R2) |f_n|,
# 0.85..1.15 (mean 0.95) of LAWS.md's eta_r R |f_n| for a +-15 % spread (R the mean radius).
# Mapped per disc, etaRoll_i = eta_r R / R_i, the cap is eta_r R |f_n| for every pair. The moment is
# the incremental form (useIncrementalForm True: YADE's total form with a cap logs a warning at every
# contact and step, as it is not irreversible): each step adds K_r times the relative turn and the
# sum is scaled back to the cap when it exceeds it (elastic-perfectly plastic), so after a rolling
# slip m != K_r theta_roll, and unloading from the cap goes down at once (LAWS.md's M of the total
# relative rotation would stay at the cap); on a monotonic path the two agree.
#
# hertz_mindlin (LAWS.md §2): FrictMat(young = E_p, poisson = nu_p) + Ip2_FrictMat_FrictMat_MindlinPhys
# + Law2_ScGeom_MindlinPhys_Mindlin. YADE 2023.02a's Ip2 for the pair:
#   E* = E1 E2 / ((1 - nu1^2) E2 + (1 - nu2^2) E1) = E_p / (2 (1 - nu_p^2)),  R* = R1 R2 / (R1 + R2),
#   kno = (4/3) E* sqrt(R*),  kso = 2 sqrt(4 R*) G / (2 - nu),  G = E_p / (2 (1 + nu_p))
# and its Law2 f_n = -kno delta^(3/2), k_t = kso sqrt(delta) = 8 G* sqrt(R* delta) (LAWS.md's
# G* = E_p / (4 (2 - nu_p)(1 + nu_p)); equal radii: R* = R/2 as LAWS.md), but applied incrementally:
# f_t += k_t(delta now) du_t each step, Coulomb-capped. LAWS.md's secant f_t = k_t(delta) Du_t equals it
# while delta stays constant under tangential loading; when delta changes at a given Du_t YADE keeps
# the force it had, the secant form rescales it by sqrt(delta_new/delta_old). The Mindlin law carries
# a rolling moment only with includeMoment = True; then K_r = the Ip2's krot for every pair (= k_r:
# k_s = k_ns = k_r, LAWS.md (3.4)-(3.5) unchanged), incremental, and no cap (Ip2 eta = 0). With
# YADE's default includeMoment = False the discs would roll freely (k_s = k_ns = 0), which is not
# LAWS.md's law, so the moment is on.
LAWS = ('paper', 'rolling_limit', 'hertz_mindlin')
LAW_PARAMS = {'rolling_limit': {'eta_r': 0.1}, 'hertz_mindlin': {'E_p': 7e10, 'nu_p': 0.25}}
LAW_SETTINGS_INCREMENTAL = {'always_use_moment_law': True, 'useIncrementalForm': True}
MINDLIN_SETTINGS = {'includeMoment': True}


class LawError(ValueError):
    """A law name or parameter out of range: (name, value, allowed)."""


class ContactLaw:
    """One of LAWS with its parameters; builds the YADE material and functors and says what YADE
    applies. k_n, k_t are the paper law's (unused by hertz_mindlin), R the model's radius (the mean)."""

    def __init__(self, name, k_n, k_t, k_r, R, **params):
        if name not in LAWS:
            raise LawError('--law', name, ' | '.join(LAWS))
        for key, value in params.items():
            if value is not None and key not in LAW_PARAMS.get(name, {}):
                raise LawError('--' + key, value, 'only with --law %s' % ' or '.join(
                    n for n in LAWS if key in LAW_PARAMS.get(n, {})))
        p = dict(LAW_PARAMS.get(name, {}))
        p.update({k: v for k, v in params.items() if v is not None})
        if name == 'rolling_limit' and not p['eta_r'] >= 0:
            raise LawError('--eta_r', p['eta_r'], '>= 0')
        if name == 'hertz_mindlin':
            if not p['E_p'] > 0:
                raise LawError('--E_p', p['E_p'], '> 0')
            if not 0 <= p['nu_p'] < 0.5:
                raise LawError('--nu_p', p['nu_p'], '0 <= nu_p < 0.5')
        self.name, self.params = name, p
        self.k_n, self.k_t, self.k_r, self.R = k_n, k_t, k_r, R

    # -- what YADE is given
    def material(self, yade_ns, mu, r, density):
        if self.name == 'hertz_mindlin':
            return yade_ns['FrictMat'](young=self.params['E_p'], poisson=self.params['nu_p'],
                                       frictionAngle=math.atan(mu), density=density)
        m = make_material(yade_ns, self.k_n, self.k_t, self.k_r, mu, r, density)
        if self.name == 'rolling_limit':
            m.etaRoll = self.params['eta_r'] * self.R / r
        return m

    def settings(self):
        return {'paper': LAW_SETTINGS, 'rolling_limit': LAW_SETTINGS_INCREMENTAL,
                'hertz_mindlin': MINDLIN_SETTINGS}[self.name]

    def interaction_loop(self, yade_ns, walls=False, moment_law=True):
        if self.name == 'paper':
            return interaction_loop(yade_ns, walls, moment_law)
        ig2 = [yade_ns['Ig2_Sphere_Sphere_ScGeom6D']()]
        if walls:
            ig2.append(yade_ns['Ig2_Box_Sphere_ScGeom6D']())
        if self.name == 'rolling_limit':
            return yade_ns['InteractionLoop'](
                ig2, [yade_ns['Ip2_CohFrictMat_CohFrictMat_CohFrictPhys']()],
                [yade_ns['Law2_ScGeom6D_CohFrictPhys_CohesionMoment'](
                    **dict(LAW_SETTINGS_INCREMENTAL, always_use_moment_law=moment_law))])
        return yade_ns['InteractionLoop'](
            ig2, [yade_ns['Ip2_FrictMat_FrictMat_MindlinPhys'](krot=self.k_r, eta=0.0)],
            [yade_ns['Law2_ScGeom_MindlinPhys_Mindlin'](includeMoment=moment_law)])

    def time_step(self, utils, p0, r_min, density):
        """0.4 of the p-wave step of the smallest disc (the paper's laws: utils.PWaveTimeStep());
        Hertz: the same formula, r sqrt(rho r^3 / k) with k the Hertz tangent stiffness of two
        smallest discs at 10 times the contact force scale p0 2R (so the step stays stable when the
        forces grow 10-fold; the stiffness grows as f^(1/3))."""
        if self.name != 'hertz_mindlin':
            return 0.4 * utils.PWaveTimeStep()
        kno = self.hertz_kno(r_min, r_min)
        d_ref = (10.0 * p0 * 2.0 * self.R / kno) ** (2.0 / 3.0)
        k_ref = 1.5 * kno * math.sqrt(d_ref)
        return 0.4 * math.sqrt(density * r_min ** 3 / k_ref)

    # -- what YADE applies (for the checks)
    def hertz_kno(self, r1, r2):
        E, nu = self.params['E_p'], self.params['nu_p']
        return 4.0 / 3.0 * E / (2.0 * (1.0 - nu * nu)) * math.sqrt(r1 * r2 / (r1 + r2))

    def hertz_kso(self, r1, r2):
        E, nu = self.params['E_p'], self.params['nu_p']
        return 4.0 * math.sqrt(r1 * r2 / (r1 + r2)) * E / (2.0 * (1.0 + nu)) / (2.0 - nu)

    def kr(self, r1, r2):
        """The rolling stiffness YADE gives the pair."""
        return self.k_r if self.name == 'hertz_mindlin' else expected_kr(self.k_r, r1, r2)

    def cap_per_fn(self):
        """The rolling moment cap over |f_n| (eta_r R), None without a cap."""
        return self.params['eta_r'] * self.R if self.name == 'rolling_limit' else None

    def mapping(self):
        if self.name == 'hertz_mindlin':
            return {'law': 'FrictMat + Ip2_FrictMat_FrictMat_MindlinPhys + Law2_ScGeom_MindlinPhys_Mindlin',
                    'young': 'E_p', 'poisson': 'nu_p', 'frictionAngle': 'atan(mu)',
                    'Ip2': {'krot': 'k_r', 'eta': 0.0}, 'law_settings': MINDLIN_SETTINGS,
                    'pair': 'kno = 4/3 E* sqrt(R*), kso = 8 G* sqrt(R*), E* = E_p/(2(1-nu_p^2)), '
                            'G* = E_p/(4(2-nu_p)(1+nu_p)), R* = R1 R2/(R1+R2); K_r = k_r every pair',
                    'restriction': 'tangential force incremental (YADE) against the secant form of LAWS.md: '
                                   'equal while the overlap is constant under tangential loading; '
                                   'rolling moment incremental, no cap; k_s = k_ns = k_r'}
        m = {'young': 'k_n/R_i', 'poisson': 'k_t/k_n', 'alphaKr': 'k_r/(k_t R_i^2)',
             'frictionAngle': 'atan(mu)', 'etaRoll': -1, 'momentRotationLaw': True,
             'law': 'CohFrictMat + Ip2_CohFrictMat_CohFrictMat_CohFrictPhys + Law2_ScGeom6D_CohFrictPhys_CohesionMoment',
             'law_settings': self.settings(),
             'restriction': 'one rolling stiffness: k_s = k_ns = k_r; K_r = k_r 2 R1 R2/(R1^2+R2^2) per pair'}
        if self.name == 'rolling_limit':
            m['etaRoll'] = 'eta_r R/R_i (cap eta_r R |f_n| for every pair; etaRoll = eta_r would give eta_r min(R1,R2) |f_n|)'
            m['restriction'] += ('; the moment is incremental (elastic-perfectly plastic at the cap), '
                                 'LAWS.md caps K_r times the total relative rotation: equal on monotonic paths')
        return m


# ---------------------------------------------------------------- 2D measurements
# Discs are spheres in the plane z = const with blockedDOFs 'zXY'. Stresses are 2D (force per
# length): sigma = -(1/A) sum_c F_c (x) l_c, F_c the force on body 2, l_c the branch vector
# 1 -> 2 (tension positive, MODEL.md §1); YADE's getStress(A) computes the same sum.
# Contact direction theta from the branch normal n (1 -> 2), t = n turned by +90 degrees;
# seen from body 1 (neighbour at n) the force is -F: f_n = -F.n < 0 in compression and
# f_t = -F.t; the same values hold at theta + pi for body 2, so directions are taken mod pi.


def contacts(O):
    """Real contacts as (id1, id2, nx, ny, f_n, f_t, lx, ly, mu_c) with f_n < 0 compressive."""
    out = []
    H = O.cell.hSize
    for i in O.interactions:
        if not i.isReal or i.geom.penetrationDepth <= 0:
            continue
        n = i.geom.normal
        F = i.phys.normalForce + i.phys.shearForce
        nx, ny = n[0], n[1]
        f_n = -(F[0] * nx + F[1] * ny)
        f_t = -(-F[0] * ny + F[1] * nx)
        p1 = O.bodies[i.id1].state.pos
        p2 = O.bodies[i.id2].state.pos + H * i.cellDist
        out.append((i.id1, i.id2, nx, ny, f_n, f_t, p2[0] - p1[0], p2[1] - p1[1],
                    i.phys.tangensOfFrictionAngle))
    return out


def harmonic2(values):
    """Second Fourier harmonic of samples (theta, w): (amplitude a, direction in degrees) of
    w(theta) ~ w0 (1 + a cos 2(theta - theta_a)), a = 2 |sum w e^{2i theta}| / sum w."""
    sw = sum(w for _, w in values)
    if sw == 0:
        return 0.0, 0.0
    c = sum(w * math.cos(2 * t) for t, w in values)
    s = sum(w * math.sin(2 * t) for t, w in values)
    return 2.0 * math.hypot(c, s) / sw, math.degrees(0.5 * math.atan2(s, c)) % 180.0


def measure(O, area_solid, n_bins=18, slide_tol=1e-6):
    """Everything the CSV records at one state. Returns (row dict, bins list)."""
    H = O.cell.hSize
    A = H[0, 0] * H[1, 1] - H[0, 1] * H[1, 0]
    cs = contacts(O)
    s11 = s12 = s21 = s22 = 0.0
    deg = {}
    for (a, b, nx, ny, f_n, f_t, lx, ly, _m) in cs:
        # the force on body 2 is F = -(f_n n + f_t t)
        Fx = -(f_n * nx - f_t * ny)
        Fy = -(f_n * ny + f_t * nx)
        s11 -= Fx * lx; s12 -= Fx * ly; s21 -= Fy * lx; s22 -= Fy * ly
        deg[a] = deg.get(a, 0) + 1
        deg[b] = deg.get(b, 0) + 1
    s11 /= A; s12 /= A; s21 /= A; s22 /= A
    n_p = len(O.bodies)
    n_c = len(cs)
    # mechanical coordination number: particles with at least 2 contacts (rattlers removed once)
    mech = [k for k, v in deg.items() if v >= 2]
    n_c_mech = sum(1 for c in cs if deg[c[0]] >= 2 and deg[c[1]] >= 2)
    Z = 2.0 * n_c / n_p
    Z_mech = 2.0 * n_c_mech / len(mech) if mech else 0.0
    # directions mod pi; fabric from counts, force anisotropies from bin means (independent of
    # the contact density), sliding per bin by sign of f_t (Delta u_t > 0 <=> f_t > 0).
    th = [math.atan2(c[3], c[2]) % math.pi for c in cs]
    a_c, th_c = harmonic2([(t, 1.0) for t in th])
    bins = [{'n': 0, 'fn': 0.0, 'ft': 0.0, 'plus': 0, 'minus': 0} for _ in range(n_bins)]
    n_slide = 0
    for t, c in zip(th, cs):
        k = min(int(t / math.pi * n_bins), n_bins - 1)
        bk = bins[k]
        bk['n'] += 1
        bk['fn'] += c[4]
        bk['ft'] += c[5]
        if abs(c[5]) >= c[8] * abs(c[4]) * (1 - slide_tol) and c[4] < 0:
            n_slide += 1
            if c[5] > 0:
                bk['plus'] += 1
            else:
                bk['minus'] += 1
    centres = [(k + 0.5) * math.pi / n_bins for k in range(n_bins)]
    fn_bar = [(centres[k], -b['fn'] / b['n']) for k, b in enumerate(bins) if b['n'] > 0]
    a_n, th_n = harmonic2(fn_bar)
    # normal: |f_n|(theta) ~ f0 (1 + a_n cos 2(theta - theta_n)) from bin means (above);
    # tangential: f_t(theta) ~ -f0 a_t sin 2(theta - theta_t) with f0 the mean |f_n|
    f0 = sum(abs(c[4]) for c in cs) / n_c if n_c else 0.0
    st = sum(b['ft'] / b['n'] * math.sin(2 * centres[k]) for k, b in enumerate(bins) if b['n'])
    ct = sum(b['ft'] / b['n'] * math.cos(2 * centres[k]) for k, b in enumerate(bins) if b['n'])
    nb = sum(1 for b in bins if b['n'])
    a_t = 2.0 * math.hypot(st, ct) / (nb * f0) if f0 > 0 and nb else 0.0
    th_t = math.degrees(0.5 * math.atan2(ct, -st)) % 180.0 if a_t > 0 else 0.0
    void = (A - area_solid) / area_solid
    row = {'s11': s11, 's12': s12, 's21': s21, 's22': s22, 'void_ratio': void,
           'Z': Z, 'Z_mech': Z_mech, 'n_contacts': n_c, 'n_rattlers': n_p - len(mech),
           'fn_mean': -f0, 'a_c': a_c, 'theta_c': th_c, 'a_n': a_n, 'theta_n': th_n,
           'a_t': a_t, 'theta_t': th_t, 'sliding_fraction': n_slide / n_c if n_c else 0.0}
    out_bins = [{'theta_deg': math.degrees(centres[k]), 'n': b['n'],
                 'sliding_plus': b['plus'] / b['n'] if b['n'] else 0.0,
                 'sliding_minus': b['minus'] / b['n'] if b['n'] else 0.0}
                for k, b in enumerate(bins)]
    return row, out_bins


def stiffness_record(O, k_n, k_t, k_r, ids=None, law=None):
    """Stiffnesses YADE uses, read back from every interaction (between the bodies ids only, when
    given: not the walls), against the mapping (of law, a ContactLaw; None: the paper's)."""
    if law is not None and law.name == 'hertz_mindlin':
        return hertz_stiffness_record(O, law, ids)
    kn = []; kt = []; kr_rel = []; kr_abs = []; cap = []
    for i in O.interactions:
        if not i.isReal or (ids is not None and (i.id1 not in ids or i.id2 not in ids)):
            continue
        kr_abs.append(i.phys.kr / k_r)
        r1 = O.bodies[i.id1].shape.radius
        r2 = O.bodies[i.id2].shape.radius
        kn.append(i.phys.kn / k_n - 1.0)
        kt.append(i.phys.ks / k_t - 1.0)
        kr_rel.append(i.phys.kr / expected_kr(k_r, r1, r2) - 1.0)
        if law is not None and law.cap_per_fn() is not None:
            cap.append(i.phys.maxRollPl / law.cap_per_fn() - 1.0)
    extra = {}
    if law is not None and law.cap_per_fn() is not None:
        extra = {'max_rel_err_maxRollPl_vs_eta_r_R': max(abs(x) for x in cap) if cap else None}
    return dict(extra, **{'n_interactions': len(kn),
            'max_rel_err_kn': max(abs(x) for x in kn) if kn else None,
            'max_rel_err_kt': max(abs(x) for x in kt) if kt else None,
            'max_rel_err_kr_vs_pair_formula': max(abs(x) for x in kr_rel) if kr_rel else None,
            'kr_over_k_r_min': min(kr_abs) if kr_abs else None,
            'kr_over_k_r_mean': sum(kr_abs) / len(kr_abs) if kr_abs else None,
            'kr_over_k_r_max': max(kr_abs) if kr_abs else None})


def hertz_stiffness_record(O, law, ids=None):
    """hertz_mindlin: the Hertz and Mindlin coefficients (kno, kso), K_r and tan(phi) YADE holds
    for every pair, against the formulas of LAWS.md §2 (see ContactLaw)."""
    kno = []; kso = []; kr = []
    for i in O.interactions:
        if not i.isReal or (ids is not None and (i.id1 not in ids or i.id2 not in ids)):
            continue
        r1, r2 = O.bodies[i.id1].shape.radius, O.bodies[i.id2].shape.radius
        kno.append(i.phys.kno / law.hertz_kno(r1, r2) - 1.0)
        kso.append(i.phys.kso / law.hertz_kso(r1, r2) - 1.0)
        kr.append(i.phys.kr / law.k_r - 1.0)
    worst = lambda xs: max(abs(x) for x in xs) if xs else None
    return {'n_interactions': len(kno), 'max_rel_err_kno': worst(kno), 'max_rel_err_kso': worst(kso),
            'max_rel_err_kr': worst(kr)}


def z_angle(q):
    """The rotation angle about +z of a disc's orientation quaternion (x, y, z, w)."""
    return 2.0 * math.atan2(q[2], q[3])


def wrap(a):
    """An angle in (-pi, pi]."""
    return a - 2.0 * math.pi * math.ceil((a - math.pi) / (2.0 * math.pi))


def rolling(O, i):
    """(m_roll, theta_roll) of a disc-disc interaction: the contact's moment on body 1 about +z
    (N m, = -moment_bending_z, the model's M) and the relative rotation th2 - th1 accumulated
    since the contact formed (rad, the model's dw), from the bodies' orientations and not from
    YADE's bending. Read after O.run: NewtonIntegrator has turned each disc by angVel dt since
    the law last ran, so that turn is taken off to get the orientations the moment was made of."""
    def turned(k):
        st = O.bodies[k].state
        return z_angle(st.ori) - st.angVel[2] * O.dt
    th = (turned(i.id2) - z_angle(i.geom.initialOrientation2)) - (turned(i.id1) - z_angle(i.geom.initialOrientation1))
    return -bending(i.phys)[2], wrap(th)


def bending(phys):
    """The contact's bending moment (CohFrictPhys.moment_bending, MindlinPhys.momentBend; both
    laws put -it on body 1 and +it on body 2)."""
    return phys.moment_bending if hasattr(phys, 'moment_bending') else phys.momentBend


def disc_contacts(O, ids=None):
    """(interaction, R1, R2) of every real contact (penetration > 0), between the bodies ids only
    when given (not the walls)."""
    for i in O.interactions:
        if not i.isReal or i.geom.penetrationDepth <= 0:
            continue
        if ids is not None and (i.id1 not in ids or i.id2 not in ids):
            continue
        yield i, O.bodies[i.id1].shape.radius, O.bodies[i.id2].shape.radius


# the rolling limit's check: a moment at the cap is scaled to it (one rounding, ~1e-16), so 1e-9
# separates "at the cap" from "below it" and bounds |m| / cap with room for rounding
CAP_TOL = 1e-9


def rolling_check(O, k_r, ids=None, law=None, creation=None):
    """The rolling moment YADE applied at every disc-disc contact against the mapping:
    max_rel_error = max |m_roll - K_r theta_roll| / max |m_roll| with K_r = expected_kr (None when
    no contact has a moment: the moment law is off), mean_abs_moment_over_R_fn = mean over the
    contacts of |m_roll| / (R |f_n|), R the pair's mean radius (how much the moments matter
    against the forces: the moment law applied makes it > 0). law (a ContactLaw; None: the
    paper's): rolling_limit: max_rel_error does not hold after a rolling slip (incremental moment),
    so None, and instead max |m_roll| / (maxRollPl |f_n|) (<= 1 + CAP_TOL) and the fraction of contacts
    at the cap; hertz_mindlin: K_r = k_r, and max_rel_error includes the creation step (see 'when')."""
    if law is not None and law.name != 'paper':
        return rolling_check_law(O, law, ids, creation)
    err = []; ratio = []; m_max = 0.0; th_abs = []
    for i, r1, r2 in disc_contacts(O, ids):
        m, th = rolling(O, i)
        err.append(abs(m - expected_kr(k_r, r1, r2) * th))
        m_max = max(m_max, abs(m))
        fn = i.phys.normalForce.norm()
        ratio.append(abs(m) / (0.5 * (r1 + r2) * fn) if fn > 0 else 0.0)
        th_abs.append(abs(th))
    n = len(err)
    return {'n_contacts': n, 'max_abs_moment': m_max,
            'max_rel_error': max(err) / m_max if n and m_max > 0 else None,
            'mean_abs_moment_over_R_fn': sum(ratio) / n if n else None,
            'mean_abs_theta_roll': sum(th_abs) / n if n else None,
            'law': dict(LAW_SETTINGS), 'when': 'the last output state'}


class CreationTurns:
    """Test instrumentation of the incremental moments (a python pass over the interactions at every
    step: for runs of a few hundred discs). Run by a PyRunner between the InteractionLoop and the
    NewtonIntegrator, it records for every contact the relative turn (w2 - w1) dt of the step it
    became real in, the angular velocities the law used in that step (NewtonIntegrator has not yet
    changed them): YADE's incremental moment holds K_r times that turn beyond K_r theta_roll."""

    def __init__(self, O):
        self.O, self.turns = O, {}

    def watch(self):
        O, it = self.O, self.O.iter
        for i in O.interactions:
            if not i.isReal:
                continue
            rec = self.turns.get((i.id1, i.id2))
            if rec is None or rec[1] != it - 1:      # new, or real again after a break
                w = O.bodies[i.id2].state.angVel[2] - O.bodies[i.id1].state.angVel[2]
                self.turns[(i.id1, i.id2)] = [w * O.dt, it]
            else:
                rec[1] = it

    def turn(self, i):
        rec = self.turns.get((i.id1, i.id2))
        return rec[0] if rec is not None and rec[1] == self.O.iter - 1 else None


def rolling_check_law(O, law, ids=None, creation=None):
    """rolling_check under rolling_limit or hertz_mindlin (the incremental moments); creation: a
    CreationTurns that watched the run (hertz_mindlin: adds max_rel_error_creation_corrected,
    max |m_roll - K_r (theta_roll + the creation step's turn)| / max |m_roll|, which is rounding)."""
    err = []; ratio = []; m_max = 0.0; th_abs = []; over_cap = []; at_cap = 0; err_c = []
    for i, r1, r2 in disc_contacts(O, ids):
        m, th = rolling(O, i)
        t_c = creation.turn(i) if creation is not None else None
        if t_c is not None:
            err_c.append(abs(m - law.kr(r1, r2) * (th + t_c)))
        fn = i.phys.normalForce.norm()
        err.append(abs(m - law.kr(r1, r2) * th))
        m_max = max(m_max, abs(m))
        ratio.append(abs(m) / (0.5 * (r1 + r2) * fn) if fn > 0 else 0.0)
        th_abs.append(abs(th))
        if law.name == 'rolling_limit':
            cap = i.phys.maxRollPl * fn
            over_cap.append(abs(m) / cap if cap > 0 else (0.0 if m == 0 else float('inf')))
            at_cap += cap > 0 and abs(m) >= cap * (1 - CAP_TOL)
    n = len(err)
    out = {'n_contacts': n, 'max_abs_moment': m_max,
           'mean_abs_moment_over_R_fn': sum(ratio) / n if n else None,
           'mean_abs_theta_roll': sum(th_abs) / n if n else None,
           'law': dict(law.settings(), name=law.name, **law.params)}
    if law.name == 'rolling_limit':
        out.update({
            'max_rel_error': None, 'max_abs_moment_over_cap': max(over_cap) if n else None,
            'fraction_at_cap': at_cap / n if n else None, 'cap_tolerance': CAP_TOL,
            'when': 'the last output state. The moment is incremental and capped at maxRollPl |f_n| = '
                    'eta_r R |f_n| (elastic-perfectly plastic): once a contact has rolled at the cap, '
                    'm_roll != K_r theta_roll, so the check is |m_roll| <= cap (1 + cap_tolerance) at every '
                    'contact (max_abs_moment_over_cap) and the fraction of contacts at the cap '
                    '(|m_roll| >= cap (1 - cap_tolerance)); max_rel_error does not apply (None)'})
    else:
        out.update({
            'max_rel_error': max(err) / m_max if n and m_max > 0 else None,
            'when': 'the last output state. The moment is incremental with K_r = k_r and no cap: YADE adds '
                    'K_r times each step\'s relative turn from the step the contact is created on, and that '
                    'first step\'s turn is already in the orientations the contact starts from (theta_roll '
                    'counts from there), so m_roll - K_r theta_roll = K_r times the relative turn of one step '
                    'at the contact\'s creation; max_rel_error measures that, it is not rounding'})
        if creation is not None:
            out['max_rel_error_creation_corrected'] = max(err_c) / m_max if err_c and m_max > 0 else None
            out['n_contacts_creation_recorded'] = len(err_c)
    return out


def interactions_text(O, ids=None, law=None):
    """Every real interaction (between the bodies ids only, when given: not the walls): radii,
    k_n, k_t, k_r and tan(friction) as YADE holds them (hertz_mindlin: kn, ks the tangent stiffnesses
    at the current overlap), and the rolling moment m_roll [N m] and relative rotation theta_roll
    [rad] of rolling(); under another law than the paper's (law, a ContactLaw) also f_n [N, < 0 in
    compression] and, under rolling_limit, the moment cap m_cap = maxRollPl |f_n| [N m]."""
    extra = law is not None and law.name != 'paper'
    capped = extra and law.cap_per_fn() is not None
    lines = ['id1,id2,r1,r2,kn,ks,kr,tan_phi,m_roll,theta_roll' + (',f_n' if extra else '') + (',m_cap' if capped else '')]
    for i in O.interactions:
        if i.isReal and (ids is None or (i.id1 in ids and i.id2 in ids)):
            row = '%d,%d,%r,%r,%r,%r,%r,%r,%r,%r' % (
                (i.id1, i.id2, O.bodies[i.id1].shape.radius, O.bodies[i.id2].shape.radius,
                 i.phys.kn, i.phys.ks, i.phys.kr, i.phys.tangensOfFrictionAngle) + rolling(O, i))
            if extra:
                fn = i.phys.normalForce.norm() if i.geom.penetrationDepth > 0 else 0.0
                row += ',%r' % -fn
                if capped:
                    row += ',%r' % (i.phys.maxRollPl * fn)
            lines.append(row)
    return '\n'.join(lines) + '\n'


# ---------------------------------------------------------------- records and files


def versions():
    v = {'python': sys.version.split()[0]}
    try:
        out = subprocess.run(['yade', '--version'], capture_output=True, text=True, timeout=120)
        v['yade'] = out.stdout.strip().splitlines()[-1] if out.stdout.strip() else '?'
    except Exception as e:  # recorded, not fatal: the record says why it is missing
        v['yade'] = 'unknown (%s)' % e
    return v


def write_atomic(path, text):
    """Write to a temporary file beside path, then rename: no half-written output."""
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=d, prefix='.tmp_')
    with os.fdopen(fd, 'w') as f:
        f.write(text)
    os.replace(tmp, path)


def csv_text(rows, cols):
    lines = [','.join(cols)]
    for r in rows:
        lines.append(','.join(repr(float(r[c])) if isinstance(r[c], float) else str(r[c])
                              for c in cols))
    return '\n'.join(lines) + '\n'


def write_json(path, obj):
    write_atomic(path, json.dumps(obj, indent=2, sort_keys=True) + '\n')
