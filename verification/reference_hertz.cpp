// The referee of law hertz_mindlin (LAWS.md §2): its own pointwise law, root finder and
// quadrature, in 113-bit float128 or 50-digit MPFR; nothing shared with generated/ or runtime/
// (nor with reference.cpp's paper-law code beyond the public types of gt_reference.hpp).
//
//   law        E* = E_p/(2(1−ν_p²)), G* = E_p/(4(2−ν_p)(1+ν_p)), R* = R/2,
//              δ₀ = (|f_initial|/((4/3)E*√R*))^(2/3), δ = δ₀ − Δu_n, contact ⇔ δ > 0,
//              f_n = −(4/3)E*√R* δ^(3/2), k_t = 8G*√(R*δ), Coulomb with μ|f_n|, M as (3.4)–(3.5)
//   cuts       the roots of −δ, 6G*Δu_t ∓ μE*δ (degree-2 trigonometric polynomials, coefficients
//              derived here from (3.14)–(3.15) by hand), found by recursion on derivatives: the
//              roots of h^(k) split the circle into pieces where h^(k−1) is monotone, each with at
//              most one root (TOMS 748); the deepest level by sampling
//   modes      each interval between cuts classified by the pointwise law at its midpoint
//   quadrature tanh-sinh (double-exponential; endpoint branch points δ^(1/2), δ^(3/2) cost it
//              nothing) on each region, split at the critical points of δ (so that a near-zero
//              minimum of δ, a near tangency, is an endpoint), refined by halving the step until
//              two levels agree to kTol of the integrand's L1 size
#include <quadmath.h>

#ifndef BOOST_HAS_FLOAT128
#define BOOST_HAS_FLOAT128
#define GT_REF_UNDEF_FLOAT128
#endif
#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/mpfr.hpp>
#ifdef GT_REF_UNDEF_FLOAT128
#undef BOOST_HAS_FLOAT128
#undef GT_REF_UNDEF_FLOAT128
#endif

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "gt_reference.hpp"

namespace gt::ref::hertz {
namespace {

namespace bmp = boost::multiprecision;
using Quad = bmp::float128;
using Mp50 = bmp::number<bmp::mpfr_float_backend<50, bmp::allocate_stack>, bmp::et_off>;

enum class Mode { none, slide_plus, slide_minus, stick };
const char* name_of(Mode m) {
  switch (m) {
    case Mode::none: return "none";
    case Mode::slide_plus: return "slide+";
    case Mode::slide_minus: return "slide-";
    case Mode::stick: return "stick";
  }
  return "?";
}

// Stopping tolerance of the tanh-sinh refinement (difference of two levels, relative to the L1
// size): the finer level is then accurate far below it (the error of a level is about the square
// of the previous one's, relative). In float128 (eps 1.9e-34, the sweep's referee) 1e-17: measured
// against the 50-digit referee on the hard cases of tests/support/hertz_cases.hpp and 150 seeded
// states, the error stays at 7.6e-35 (rounding), as with 1e-25, for half the nodes (at 1e-13 it
// is 1.6e-31 for 7% fewer instructions); a referee certifying 1e-13 needs ≲ 1e-16. 1e-36 in 50 digits.
template <class Real>
Real tolerance();
template <>
Quad tolerance<Quad>() { return Quad(1e-17); }
template <>
Mp50 tolerance<Mp50>() { return Mp50("1e-36"); }

void check(const Params& p) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("gt::ref (hertz_mindlin): " + what); };
  if (!std::isfinite(p.R) || !(p.R > 0)) bad("R must be > 0");
  if (!std::isfinite(p.k_s) || p.k_s < 0 || !std::isfinite(p.k_ns) || p.k_ns < 0) bad("k_s, k_ns must be >= 0");
  if (!std::isfinite(p.mu) || p.mu < 0) bad("mu must be >= 0");
  if (!std::isfinite(p.chi) || !(std::fabs(p.chi) < 1)) bad("chi must satisfy |chi| < 1");
  if (!std::isfinite(p.f_initial) || !(p.f_initial < 0)) bad("f_initial must be < 0");
  if (!std::isfinite(p.E_p) || !(p.E_p > 0)) bad("E_p must be > 0");
  if (!std::isfinite(p.nu_p) || !(p.nu_p >= 0 && p.nu_p < 0.5)) bad("nu_p must be in [0, 0.5)");
  if (!std::isfinite(p.nu0) || p.nu0 <= -1) bad("nu0 must be > -1");
}

inline void sincos_of(const Quad& x, Quad& s, Quad& c) {
  __float128 ss, cc;
  ::sincosq(x.backend().value(), &ss, &cc);
  s = ss;
  c = cc;
}
inline void sincos_of(const Mp50& x, Mp50& s, Mp50& c) {
  mpfr_sin_cos(s.backend().data(), c.backend().data(), x.backend().data(), MPFR_RNDN);
}

// A degree-2 trigonometric polynomial a0 + a1 cos θ + b1 sin θ + a2 cos 2θ + b2 sin 2θ.
template <class Real>
struct Trig {
  Real a0, a1, b1, a2, b2;
  Real at(const Real& c, const Real& s) const { return a0 + a1 * c + b1 * s + a2 * (c * c - s * s) + b2 * (2 * c * s); }
  Real at(const Real& theta) const {
    Real s, c;
    sincos_of(theta, s, c);
    return at(c, s);
  }
  Trig deriv() const { return {Real(0), b1, -a1, 2 * b2, -2 * a2}; }
};

// ---- roots on [0, 2π): see roots() below
constexpr int kDepth = 4;     // derivative levels above the sampled one
constexpr int kSamples = 512;  // samples of the deepest level

template <class Real>
struct Law {
  Real R, k_s, k_ns, mu, chi, E, G, sqrtRs, d0;
  double f_initial;
  Real e11, e12, e21, e22, k1, k2;
  Real pi, two_pi, prefactor;
  Trig<Real> du_n, du_t;  // (3.14), (3.15) as harmonics
  Trig<Real> g[3];        // −δ, 6G*Δu_t − μE*δ, 6G*Δu_t + μE*δ
  std::vector<Real> sample_c, sample_s;  // cos, sin of the root finder's samples (roots() below)
};

template <class Real>
Law<Real> make_law(const Params& p, const std::array<Real, 6>& q) {
  check(p);
  using std::sqrt, std::cbrt, std::abs;
  Law<Real> L;
  L.R = p.R, L.k_s = p.k_s, L.k_ns = p.k_ns, L.mu = p.mu, L.chi = p.chi;
  L.f_initial = p.f_initial;
  const Real Ep = p.E_p, nup = p.nu_p;
  L.E = Ep / (2 * (1 - nup * nup));
  L.G = Ep / (4 * (2 - nup) * (1 + nup));
  L.sqrtRs = sqrt(L.R / 2);
  const Real x = abs(Real(p.f_initial)) / (Real(4) / 3 * L.E * L.sqrtRs);
  L.d0 = cbrt(x * x);
  L.e11 = q[0], L.e12 = q[1], L.e21 = q[2], L.e22 = q[3], L.k1 = q[4], L.k2 = q[5];
  L.pi = boost::math::constants::pi<Real>();
  L.two_pi = 2 * L.pi;
  L.sample_c.resize(kSamples + 1), L.sample_s.resize(kSamples + 1);
  for (int i = 0; i <= kSamples; ++i) sincos_of(Real(L.two_pi * i / kSamples), L.sample_s[i], L.sample_c[i]);
  // (3.25), (3.23) and the prefactor N/(2π) · 1/(πR(1+ν)) of (2.1)–(2.4).
  const Real nu0 = p.nu0;
  const Real nu = nu0 + (1 + nu0) * (L.e11 + L.e22);
  const Real s3 = sqrt(Real(3));
  const Real N = (36 - 4 * L.pi * s3 - L.pi * L.pi * (1 + nu)) / (6 - L.pi * s3);
  if (!(N >= 0 && N <= 6))
    throw std::domain_error("gt::ref (hertz_mindlin): void ratio nu = " + std::to_string(static_cast<double>(nu)) +
                            " is outside the range of (3.23) where 0 <= N(nu) <= 6");
  L.prefactor = N / (L.two_pi * L.pi * L.R * (1 + nu));
  // Δu_n = 2R(ε11 c² + (ε12+ε21) cs + ε22 s²), Δu_t = 2R((ε22−ε11) cs + ε21 c² − ε12 s² − R(κ1 c + κ2 s)),
  // with c² = (1 + cos 2θ)/2, s² = (1 − cos 2θ)/2, cs = sin 2θ / 2.
  const Real R = L.R;
  L.du_n = {R * (L.e11 + L.e22), Real(0), Real(0), R * (L.e11 - L.e22), R * (L.e12 + L.e21)};
  L.du_t = {R * (L.e21 - L.e12), -2 * R * R * L.k1, -2 * R * R * L.k2, R * (L.e21 + L.e12), R * (L.e22 - L.e11)};
  const Trig<Real>& n = L.du_n;
  const Trig<Real>& t = L.du_t;
  // −δ = Δu_n − δ₀
  L.g[0] = {n.a0 - L.d0, n.a1, n.b1, n.a2, n.b2};
  for (int sign = 0; sign < 2; ++sign) {
    const Real m = sign == 0 ? -L.mu * L.E : L.mu * L.E;  // ∓ μ E* δ = ± μ E* (Δu_n − δ₀)
    L.g[1 + sign] = {6 * L.G * t.a0 - m * (n.a0 - L.d0), 6 * L.G * t.a1 - m * n.a1, 6 * L.G * t.b1 - m * n.b1,
                     6 * L.G * t.a2 - m * n.a2, 6 * L.G * t.b2 - m * n.b2};
  }
  // (the sign: −m(Δu_n − δ₀) = m δ with m = −μE* for h_+ = 6G*Δu_t − μE*δ, +μE* for h_−)
  return L;
}

// The contact at one direction, pointwise (c = cos θ, s = sin θ).
template <class Real>
struct Point {
  Real du_n, du_t, dw, delta;
};
template <class Real>
Point<Real> point(const Law<Real>& L, const Real& c, const Real& s) {
  Point<Real> P;
  P.du_n = 2 * L.R * (L.e11 * c * c + (L.e12 + L.e21) * c * s + L.e22 * s * s);
  P.du_t = 2 * L.R * ((L.e22 - L.e11) * c * s + L.e21 * c * c - L.e12 * s * s - L.R * (L.k1 * c + L.k2 * s));
  P.dw = 2 * L.R * (L.k1 * c + L.k2 * s);
  P.delta = L.d0 - P.du_n;
  return P;
}

template <class Real>
Mode classify(const Law<Real>& L, const Point<Real>& P) {
  using std::sqrt, std::abs;
  if (!(P.delta > 0)) return Mode::none;
  const Real fn_abs = Real(4) / 3 * L.E * L.sqrtRs * P.delta * sqrt(P.delta);
  const Real kt = 8 * L.G * L.sqrtRs * sqrt(P.delta);
  if (kt * P.du_t >= L.mu * fn_abs) return Mode::slide_plus;
  if (kt * P.du_t <= -L.mu * fn_abs) return Mode::slide_minus;
  return Mode::stick;
}

// The six integrands of (2.1)–(2.2) without the prefactor, for a given mode (δ clamped at 0:
// nodes within the root error of a contact-loss end).
template <class Real>
void integrand(const Law<Real>& L, Mode mode, const Real& c, const Real& s, Real* w) {
  using std::sqrt;
  Point<Real> P = point(L, c, s);
  if (P.delta < 0) P.delta = 0;
  const Real rd = sqrt(P.delta);
  const Real fn = -Real(4) / 3 * L.E * L.sqrtRs * P.delta * rd;
  Real ft, M;
  switch (mode) {
    case Mode::slide_plus: ft = -L.mu * fn, M = L.k_s * P.dw; break;
    case Mode::slide_minus: ft = L.mu * fn, M = L.k_s * P.dw; break;
    case Mode::stick: ft = 8 * L.G * L.sqrtRs * rd * P.du_t, M = L.k_ns * P.dw; break;
    default:
      for (int i = 0; i < 6; ++i) w[i] = 0;
      return;
  }
  const Real phi = 1 + L.chi * (c * c - s * s);
  const Real f1 = fn * c - ft * s, f2 = fn * s + ft * c;  // f = f_n n + f_t t, t = (−s, c)
  w[0] = f1 * c * phi;
  w[1] = f1 * s * phi;
  w[2] = f2 * c * phi;
  w[3] = f2 * s * phi;
  const Real lever = (M - L.R * ft) * phi;  // M n_a + R e_bφ3 f_b n_a n_φ = (M − R f_t) n_a
  w[4] = lever * c;
  w[5] = lever * s;
}

// ---- roots on [0, 2π) --------------------------------------------------------------------

template <class Real>
Real solve(const Trig<Real>& f, const Real& a, const Real& b, const Real& fa, const Real& fb) {
  using std::abs;
  const Real tol = 8 * std::numeric_limits<Real>::epsilon();
  auto stop = [&tol](const Real& lo, const Real& hi) { return abs(hi - lo) <= tol; };
  std::uintmax_t it = 300;
  const auto r = boost::math::tools::toms748_solve([&f](const Real& x) { return f.at(x); }, a, b, fa, fb, stop, it);
  return (r.first + r.second) / 2;
}

// The roots of f in [0, 2π): breakpoints = roots of f' (found the same way, level + 1), on each
// monotone piece at most one sign change. At the deepest level the pieces are the samples.
template <class Real>
std::vector<Real> roots(const Law<Real>& L, const Trig<Real>& f, int level) {
  std::vector<Real> breaks;
  if (level == kDepth) {
    for (int i = 0; i <= kSamples; ++i) breaks.push_back(L.two_pi * i / kSamples);
  } else {
    breaks = roots(L, f.deriv(), level + 1);
    breaks.insert(breaks.begin(), Real(0));
    breaks.push_back(L.two_pi);
  }
  std::vector<Real> out;
  // At the deepest level the breaks are the samples, whose cos and sin make_law tabulated (the
  // same values sincos gives: ~2/3 of the referee's time went to recomputing them per function).
  auto f_at = [&](size_t i) { return level == kDepth ? f.at(L.sample_c[i], L.sample_s[i]) : f.at(breaks[i]); };
  Real fa = f_at(0);
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const Real a = breaks[i], b = breaks[i + 1];
    const Real fb = f_at(i + 1);
    if (fa == 0) out.push_back(a);
    else if (fb != 0 && (fa < 0) != (fb < 0) && b > a) out.push_back(solve(f, a, b, fa, fb));
    fa = fb;
  }
  for (Real& r : out)
    if (r >= L.two_pi) r -= L.two_pi;
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

template <class Real>
struct Reg {
  Real from, to;
  Mode mode;
};

template <class Real>
Mode mode_at(const Law<Real>& L, const Real& theta) {
  Real s, c;
  sincos_of(theta, s, c);
  return classify(L, point(L, c, s));
}

template <class Real>
std::vector<Reg<Real>> build_regions(const Law<Real>& L) {
  std::vector<Real> cuts;
  for (int f = 0; f < 3; ++f) {
    const auto r = roots(L, L.g[f], 0);
    cuts.insert(cuts.end(), r.begin(), r.end());
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<Reg<Real>> raw;
  if (cuts.empty()) return {{Real(0), L.two_pi, mode_at(L, Real(1))}};
  for (size_t i = 0; i < cuts.size(); ++i) {
    const Real a = cuts[i], b = i + 1 < cuts.size() ? cuts[i + 1] : cuts[0] + L.two_pi;
    const Mode m = mode_at(L, Real((a + b) / 2));
    if (!raw.empty() && raw.back().mode == m) raw.back().to = b;
    else raw.push_back({a, b, m});
  }
  if (raw.size() > 1 && raw.front().mode == raw.back().mode) {
    raw.back().to = raw.front().to + L.two_pi;
    raw.erase(raw.begin());
  }
  if (raw.size() == 1) raw[0] = {Real(0), L.two_pi, raw[0].mode};
  return raw;
}

// ---- tanh-sinh ---------------------------------------------------------------------------
// ∫_a^b w dθ, θ = m + h tanh(π/2 sinh u), u = k·step, |u| <= u_max; levels halve the step (new
// nodes at odd multiples) until two successive levels differ by <= tol · L1 in every output.
template <class Real>
void tanh_sinh(const Law<Real>& L, Mode mode, const Real& a, const Real& b, Real* out) {
  using std::exp, std::cosh, std::sinh, std::abs;
  const Real m = (a + b) / 2, h = (b - a) / 2;
  const Real half_pi = L.pi / 2;
  // |u| <= u_max: the weights there are below e^{−π sinh u_max} (1e-101 at 5, 1e-37 at 4).
  const Real u_max = std::numeric_limits<Real>::digits10 > 40 ? Real(5) : Real(4);
  std::array<Real, 6> sum{}, l1{};  // Σ g(u) over the nodes so far (times the step: the integral)
  auto at = [&](const Real& theta, const Real& weight) {
    Real sn, cs, w[6];
    sincos_of(theta, sn, cs);
    integrand(L, mode, cs, sn, w);
    for (int i = 0; i < 6; ++i) {
      sum[i] += weight * w[i];
      l1[i] += weight * abs(w[i]);
    }
  };
  // The nodes ±u share their transcendental parts (4 of the 5 per node: half the cost of the rule).
  auto add_pair = [&](const Real& u) {  // u > 0
    // x = tanh(π/2 sinh u), 1 − |x| = 2/(1 + e^{π sinh |u|}) without cancellation; dx/du = π/2 cosh u / cosh²(π/2 sinh u)
    const Real sh = half_pi * sinh(u);
    const Real ch = cosh(sh);
    const Real weight = half_pi * cosh(u) / (ch * ch);
    const Real comp = 2 / (1 + exp(2 * abs(sh)));
    at(b - h * comp, weight);
    at(a + h * comp, weight);
  };
  at(m, half_pi);  // u = 0: weight π/2
  for (int k = 1; k <= static_cast<int>(u_max); ++k) add_pair(Real(k));
  Real step = 1;
  std::array<Real, 6> prev = sum;
  bool converged = false;
  for (int level = 1; level <= 12 && !converged; ++level) {
    step /= 2;
    for (int k = 1; Real(k) * step <= u_max; k += 2) add_pair(Real(k) * step);
    bool done = level >= 3;  // (two levels may agree by accident on a coarse grid)
    // Relative to the L1 size, with a floor of tol·|f_initial|(1 + R)(b − a): a piece whose
    // integrand is ~0 (a sliver next to a double root) then stops at rounding, not at level 12.
    const Real floor = Real(std::abs(L.f_initial)) * (1 + L.R) * (b - a);
    for (int i = 0; i < 6; ++i)
      done = done && abs(sum[i] * step - prev[i] * 2 * step) <= tolerance<Real>() * (l1[i] * step + floor);
    prev = sum;
    converged = done;
  }
  if (!converged) throw std::runtime_error("gt::ref (hertz_mindlin): tanh-sinh did not reach its tolerance in 12 levels");
  for (int i = 0; i < 6; ++i) out[i] += h * step * sum[i];
}

template <class Real>
std::array<Real, 6> response_of(const Law<Real>& L) {
  std::array<Real, 6> s{};
  const std::vector<Reg<Real>> regs = build_regions(L);
  // The critical points of δ (roots of δ'), where a near tangency of h_c would sit inside a region.
  std::vector<Real> crit = roots(L, L.g[0].deriv(), 1);
  for (const Reg<Real>& r : regs) {
    if (r.mode == Mode::none) continue;
    std::vector<Real> pts{r.from};
    for (const Real& c0 : crit)
      for (const Real& c : {c0, Real(c0 + L.two_pi)})
        if (c > r.from && c < r.to) pts.push_back(c);
    pts.push_back(r.to);
    std::sort(pts.begin(), pts.end());
    for (size_t i = 0; i + 1 < pts.size(); ++i) tanh_sinh(L, r.mode, pts[i], pts[i + 1], s.data());
  }
  for (Real& v : s) v *= L.prefactor;
  return s;
}

template <class Real>
std::array<Real, 6> to_real(const std::array<double, 6>& q) {
  std::array<Real, 6> r;
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(q[i])) throw std::invalid_argument("gt::ref (hertz_mindlin): state q must be finite");
    r[i] = q[i];
  }
  return r;
}

template <class Real>
std::array<double, 6> response_double(const Params& p, const std::array<double, 6>& q) {
  const auto s = response_of(make_law<Real>(p, to_real<Real>(q)));
  std::array<double, 6> r;
  for (int i = 0; i < 6; ++i) r[i] = static_cast<double>(s[i]);
  return r;
}

}  // namespace

std::array<double, 6> response(const Params& p, const std::array<double, 6>& q, Precision precision) {
  return precision == Precision::quad ? response_double<Quad>(p, q) : response_double<Mp50>(p, q);
}

// Central differences of the 50-digit response, steps 1e-18 (strains) and 1e-18/R (curvatures):
// the response is good to ~1e-36 relative (tolerance<Mp50>), so the rounding part of the
// difference is ~1e-36 |s| / 1e-18 ≤ 1e-18 |J| for |s|/|J| ≤ 1 (strains ≤ 1), and the truncation
// part (h/δ)² ≤ 1e-24 for any strain scale δ ≥ 1e-6 over which s varies.
std::array<std::array<double, 6>, 6> tangent(const Params& p, const std::array<double, 6>& q, double step) {
  if (!(step > 0)) throw std::invalid_argument("gt::ref (hertz_mindlin): tangent step must be > 0");
  const std::array<Mp50, 6> q0 = to_real<Mp50>(q);
  std::array<std::array<double, 6>, 6> J{};
  for (int j = 0; j < 6; ++j) {
    const Mp50 h = j < 4 ? Mp50(step) : Mp50(step) / Mp50(p.R);
    std::array<Mp50, 6> qp = q0, qm = q0;
    qp[j] += h;
    qm[j] -= h;
    const auto sp = response_of(make_law<Mp50>(p, qp));
    const auto sm = response_of(make_law<Mp50>(p, qm));
    for (int i = 0; i < 6; ++i) J[i][j] = static_cast<double>((sp[i] - sm[i]) / (2 * h));
  }
  return J;
}

std::vector<Region> regions(const Params& p, const std::array<double, 6>& q, Precision precision) {
  auto conv = [](const auto& regs) {
    std::vector<Region> out;
    for (const auto& r : regs) out.push_back({static_cast<double>(r.from), static_cast<double>(r.to), name_of(r.mode)});
    return out;
  };
  if (precision == Precision::quad) return conv(build_regions(make_law<Quad>(p, to_real<Quad>(q))));
  return conv(build_regions(make_law<Mp50>(p, to_real<Mp50>(q))));
}

}  // namespace gt::ref::hertz
