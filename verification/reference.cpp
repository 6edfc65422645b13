// Independent multiprecision reference of (3.17)-(3.18): see include/gt_reference.hpp and README.md.
//
// Structure (everything is templated on the real type Real):
//   Ctx          parameters and state converted to Real, derived constants, ν and N(ν)
//   kinematics   Δu_n, Δu_t, Δω (3.14)-(3.16) for any scalar type S (Real or a Taylor jet)
//   boundary     the three boundary functions g_c, g_+, g_- for any S
//   classify     the contact law (3.1)/(3.3) pointwise: which mode holds at one direction
//   forces       f_n, f_t, M for a given mode
//   RootFinder   all roots on [0, 2π) of the boundary functions, by sampling, derivative-
//                bound exclusion, recursive location of extrema (roots of derivatives) and
//                TOMS 748 on every monotone piece with a sign change
//   build_regions  sub-intervals between consecutive roots, classified at their midpoints,
//                merged when neighbours share a mode
//   integrate    Gauss-Legendre panels over each region, all six outputs per node
#include "gt_reference.hpp"

#include <quadmath.h>

// The project compiles with -std=c++20 (no GNU extensions), where Boost.Config leaves
// BOOST_HAS_FLOAT128 undefined; Boost.Multiprecision's float128 then cannot convert from
// __float128 (std::numeric_limits<float128>::min() fails to compile, which TOMS 748 needs).
// Define it for the type-traits and multiprecision headers only, and undefine it before
// Boost.Math, whose float128 code paths use `Q` literals (a GNU extension). Boost.Math then
// treats float128 as a generic multiprecision type (Gauss nodes from 110-digit tables).
#ifndef BOOST_HAS_FLOAT128
#define BOOST_HAS_FLOAT128
#define GT_REF_UNDEF_FLOAT128
#endif
#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <boost/type_traits/is_floating_point.hpp>
static_assert(boost::is_floating_point<__float128>::value,
              "boost/type_traits/is_floating_point.hpp was included before BOOST_HAS_FLOAT128 "
              "was defined; include this file's Boost headers first");
#ifdef GT_REF_UNDEF_FLOAT128
#undef BOOST_HAS_FLOAT128
#undef GT_REF_UNDEF_FLOAT128
#endif

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <ios>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "reference_rolling.hpp"

namespace gt::ref {
namespace {

using rolling::Roll;

namespace bmp = boost::multiprecision;

constexpr double pi_d = std::numbers::pi;

// 113-bit IEEE quad (libquadmath), for bulk checks of s.
using Quad = bmp::float128;
// 50 decimal digits, MPFR with the limbs inside the object (no heap allocation per number),
// expression templates off. Measured on the development machine (g++ 12, -O2): 47 ns per
// arithmetic operation and 1.6 µs per sin+cos, against 80 ns and 4.0 µs for
// cpp_bin_float_50 (72 ns and 1.7 µs for the heap-allocating mpfr_float_50), so this MPFR
// type is used for the 50-digit precision. float128: 20 ns per operation, 0.7 µs per sin+cos.
using Mp50 = bmp::number<bmp::mpfr_float_backend<50, bmp::allocate_stack>, bmp::et_off>;

enum class Mode : int { none = 0, slide_plus = 1, slide_minus = 2, stick = 3 };

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::none: return "none";
    case Mode::slide_plus: return "slide+";
    case Mode::slide_minus: return "slide-";
    case Mode::stick: return "stick";
  }
  return "?";
}

// sin and cos together, in the precision of the type.
inline void sin_cos(const Quad& x, Quad& s, Quad& c) {
  __float128 ss, cc;
  ::sincosq(x.backend().value(), &ss, &cc);
  s = ss;
  c = cc;
}
inline void sin_cos(const Mp50& x, Mp50& s, Mp50& c) {
  mpfr_sin_cos(s.backend().data(), c.backend().data(), x.backend().data(), MPFR_RNDN);
}

template <class Real>
std::string to_digits(const Real& x) {
  return x.str(std::numeric_limits<Real>::max_digits10, std::ios_base::scientific);
}

template <class Real>
double to_double(const Real& x) {
  return static_cast<double>(x);
}

// ------------------------------------------------------------------ Taylor jets
// Truncated Taylor series in θ, a[j] = g^(j)(θ)/j!, j = 0..K. Sums, products and products
// with scalars are exact operations on the series, so any expression in cos θ and sin θ
// built from +, −, × yields its derivatives up to order K at no extra modelling effort.
constexpr int kJetOrder = 4;

template <class Real>
struct Jet {
  std::array<Real, kJetOrder + 1> a{};
};

template <class Real>
Jet<Real> operator+(const Jet<Real>& x, const Jet<Real>& y) {
  Jet<Real> r;
  for (int i = 0; i <= kJetOrder; ++i) r.a[i] = x.a[i] + y.a[i];
  return r;
}
template <class Real>
Jet<Real> operator-(const Jet<Real>& x, const Jet<Real>& y) {
  Jet<Real> r;
  for (int i = 0; i <= kJetOrder; ++i) r.a[i] = x.a[i] - y.a[i];
  return r;
}
template <class Real>
Jet<Real> operator-(const Jet<Real>& x) {
  Jet<Real> r;
  for (int i = 0; i <= kJetOrder; ++i) r.a[i] = -x.a[i];
  return r;
}
template <class Real>
Jet<Real> operator*(const Jet<Real>& x, const Jet<Real>& y) {
  Jet<Real> r;
  for (int i = 0; i <= kJetOrder; ++i)
    for (int j = 0; i + j <= kJetOrder; ++j) r.a[i + j] += x.a[i] * y.a[j];
  return r;
}
template <class Real>
Jet<Real> operator*(const Real& s, const Jet<Real>& x) {
  Jet<Real> r;
  for (int i = 0; i <= kJetOrder; ++i) r.a[i] = s * x.a[i];
  return r;
}
template <class Real>
Jet<Real> operator+(const Real& s, const Jet<Real>& x) {
  Jet<Real> r = x;
  r.a[0] += s;
  return r;
}
template <class Real>
Jet<Real> operator-(const Real& s, const Jet<Real>& x) {
  Jet<Real> r = -x;
  r.a[0] += s;
  return r;
}
template <class Real>
Jet<Real> operator-(const Jet<Real>& x, const Real& s) {
  Jet<Real> r = x;
  r.a[0] -= s;
  return r;
}

// 1/j!, j = 0..K (computed once per type; immutable afterwards).
template <class Real>
const std::array<Real, kJetOrder + 1>& inverse_factorials() {
  static const std::array<Real, kJetOrder + 1> table = [] {
    std::array<Real, kJetOrder + 1> r;
    Real f = 1;
    for (int j = 0; j <= kJetOrder; ++j) {
      if (j > 0) f *= j;
      r[j] = 1 / f;
    }
    return r;
  }();
  return table;
}

// Taylor jets of the direction functions c = cos θ, s = sin θ, c², cs, s² at one angle.
// The derivatives of c and s cycle c, −s, −c, s, ...; the products are jet products.
template <class Real>
struct BasisJets {
  Jet<Real> c, s, c2, cs, s2;
};

template <class Real>
BasisJets<Real> basis_jets(const Real& c, const Real& s) {
  const std::array<Real, kJetOrder + 1>& inv = inverse_factorials<Real>();
  BasisJets<Real> b;
  for (int j = 0; j <= kJetOrder; ++j) {
    switch (j % 4) {
      case 0: b.c.a[j] = c * inv[j]; b.s.a[j] = s * inv[j]; break;
      case 1: b.c.a[j] = -s * inv[j]; b.s.a[j] = c * inv[j]; break;
      case 2: b.c.a[j] = -c * inv[j]; b.s.a[j] = -s * inv[j]; break;
      default: b.c.a[j] = s * inv[j]; b.s.a[j] = -c * inv[j]; break;
    }
  }
  b.c2 = b.c * b.c;
  b.cs = b.c * b.s;
  b.s2 = b.s * b.s;
  return b;
}

// Sample angles θ_i = 2π i/n, i = 0..n (θ_n = 2π closes the circle), with the basis jets.
// cos and sin come from the first quadrant by exact quarter-turn symmetry. The jets depend
// on the angle only, not on the state, so the table for the default n is built once per type
// (function-local static, thread-safe initialisation, immutable afterwards).
template <class Real>
struct SampleTable {
  std::vector<Real> theta;
  std::vector<BasisJets<Real>> jets;
};

template <class Real>
SampleTable<Real> make_samples(int n) {
  const Real two_pi = 2 * boost::math::constants::pi<Real>();
  const int q4 = n / 4;
  std::vector<Real> c(n), s(n);
  c[0] = 1;
  s[0] = 0;
  for (int r = 1; r < q4; ++r) sin_cos(Real(two_pi * r / n), s[r], c[r]);
  for (int i = q4; i < n; ++i) {
    const int quadrant = i / q4, r = i % q4;
    switch (quadrant) {
      case 1: c[i] = -s[r]; s[i] = c[r]; break;
      case 2: c[i] = -c[r]; s[i] = -s[r]; break;
      default: c[i] = s[r]; s[i] = -c[r]; break;
    }
  }
  SampleTable<Real> t;
  t.theta.resize(n + 1);
  t.jets.reserve(n + 1);
  for (int i = 0; i < n; ++i) {
    t.theta[i] = two_pi * i / n;
    t.jets.push_back(basis_jets(c[i], s[i]));
  }
  t.theta[n] = two_pi;
  t.jets.push_back(t.jets[0]);
  return t;
}

constexpr int kDefaultSamples = 128;

template <class Real>
const SampleTable<Real>& default_samples() {
  static const SampleTable<Real> table = make_samples<Real>(kDefaultSamples);
  return table;
}

// ------------------------------------------------------------------ context
template <class Real>
struct Ctx {
  // parameters
  Real R, k_n, k_t, k_s, k_ns, mu, chi, f_initial, f_c, f_cut, eta_r;
  bool cohesive = false;
  bool rolling = false;  // law rolling_limit: the moment limit of reference_rolling.hpp
  // state
  Real e11, e12, e21, e22, k1, k2;
  // derived
  Real pi, two_pi, two_R, e12p, e22m11;
  Real nu, N, prefactor;  // prefactor = N/(2π) · 1/(πR(1+ν)), (2.1)-(2.4)
};

void check_params(const Params& p) {
  auto finite = [](double x) { return std::isfinite(x); };
  if (!finite(p.R) || p.R <= 0) throw std::invalid_argument("gt::ref: R must be > 0");
  if (!finite(p.k_n) || p.k_n < 0) throw std::invalid_argument("gt::ref: k_n must be >= 0");
  if (!finite(p.k_t) || p.k_t < 0) throw std::invalid_argument("gt::ref: k_t must be >= 0");
  if (!finite(p.k_s) || p.k_s < 0) throw std::invalid_argument("gt::ref: k_s must be >= 0");
  if (!finite(p.k_ns) || p.k_ns < 0) throw std::invalid_argument("gt::ref: k_ns must be >= 0");
  if (!finite(p.mu) || p.mu < 0) throw std::invalid_argument("gt::ref: mu must be >= 0");
  if (!finite(p.chi) || !(std::fabs(p.chi) < 1))
    throw std::invalid_argument("gt::ref: chi must satisfy |chi| < 1");
  if (!finite(p.f_initial)) throw std::invalid_argument("gt::ref: f_initial must be finite");
  if (!finite(p.nu0) || p.nu0 <= -1) throw std::invalid_argument("gt::ref: nu0 must be > -1");
  if (p.law == Law::cohesive && (!finite(p.f_c) || p.f_c < 0))
    throw std::invalid_argument("gt::ref: f_c must be >= 0 for the cohesive law");
  if (p.law == Law::rolling_limit && (!finite(p.eta_r) || p.eta_r < 0))
    throw std::invalid_argument("gt::ref: eta_r must be >= 0 for the rolling_limit law");
}

template <class Real>
std::array<Real, 6> to_real(const std::array<double, 6>& q) {
  for (double x : q)
    if (!std::isfinite(x)) throw std::invalid_argument("gt::ref: state q must be finite");
  std::array<Real, 6> r;
  for (int i = 0; i < 6; ++i) r[i] = Real(q[i]);
  return r;
}

// N(ν) of (3.23).
template <class Real>
Real coordination(const Real& nu, const Real& pi) {
  using std::sqrt;
  const Real s3 = sqrt(Real(3));
  return (36 - 4 * pi * s3 - pi * pi * (1 + nu)) / (6 - pi * s3);
}

template <class Real>
Ctx<Real> make_ctx(const Params& p, const std::array<Real, 6>& q) {
  check_params(p);
  Ctx<Real> k;
  k.R = p.R;
  k.k_n = p.k_n;
  k.k_t = p.k_t;
  k.k_s = p.k_s;
  k.k_ns = p.k_ns;
  k.mu = p.mu;
  k.chi = p.chi;
  k.f_initial = p.f_initial;
  k.cohesive = p.law == Law::cohesive;
  k.f_c = k.cohesive ? Real(p.f_c) : Real(0);
  k.f_cut = k.f_c;  // contact iff f_trial < f_cut (0 for the paper law)
  k.rolling = p.law == Law::rolling_limit;
  k.eta_r = k.rolling ? Real(p.eta_r) : Real(0);
  k.e11 = q[0];
  k.e12 = q[1];
  k.e21 = q[2];
  k.e22 = q[3];
  k.k1 = q[4];
  k.k2 = q[5];
  k.pi = boost::math::constants::pi<Real>();
  k.two_pi = 2 * k.pi;
  k.two_R = 2 * k.R;
  k.e12p = k.e12 + k.e21;
  k.e22m11 = k.e22 - k.e11;
  const Real nu0 = p.nu0;
  k.nu = nu0 + (1 + nu0) * (k.e11 + k.e22);  // (3.25)
  k.N = coordination(k.nu, k.pi);
  if (!(k.N >= 0 && k.N <= 6)) {
    std::ostringstream os;
    os.precision(17);
    os << "gt::ref: void ratio nu = " << to_double(k.nu)
       << " is outside the range of (3.23) where 0 <= N(nu) <= 6 (N = " << to_double(k.N)
       << ", valid nu in [" << 2 * std::sqrt(3.0) / pi_d - 1 << ", "
       << (36 - 4 * pi_d * std::sqrt(3.0)) / (pi_d * pi_d) - 1 << "])";
    throw std::domain_error(os.str());
  }
  k.prefactor = k.N / (k.two_pi * k.pi * k.R * (1 + k.nu));
  return k;
}

// ------------------------------------------------------------------ the law, pointwise
template <class S>
struct Kin {
  S du_n, du_t, dw;
};

// (3.14)-(3.16) with c = cos θ, s = sin θ and the products c², cs, s² supplied by the caller:
//   Δu_n = 2R ε_ab n_a n_b = 2R (ε11 c² + (ε12+ε21) cs + ε22 s²)
//   Δu_t = 2R (ε_ab n_b t_a − R κ_u n_u) = 2R ((ε22−ε11) cs + ε21 c² − ε12 s² − R(κ1 c + κ2 s))
//   Δω   = 2R κ_a n_a
template <class Real, class S>
Kin<S> kinematics(const Ctx<Real>& k, const S& c, const S& s, const S& c2, const S& cs,
                  const S& s2) {
  const S kappa_n = k.k1 * c + k.k2 * s;
  Kin<S> r;
  r.du_n = k.two_R * (k.e11 * c2 + k.e12p * cs + k.e22 * s2);
  r.du_t = k.two_R * (k.e22m11 * cs + k.e21 * c2 - k.e12 * s2 - k.R * kappa_n);
  r.dw = k.two_R * kappa_n;
  return r;
}

// Friction capacity T (>= 0 in contact): paper −μ f_trial = μ|f_n|; cohesive μ (f_c − f_n).
// With f_c = 0 both expressions give bit-identical results (0 − x == −x exactly).
template <class Real, class S>
S capacity(const Ctx<Real>& k, const S& f_trial) {
  if (k.cohesive) return k.mu * (k.f_c - f_trial);
  return -(k.mu * f_trial);
}

// The boundary functions: g_c = f_trial − f_cut (contact iff < 0), g_+ = k_tΔu_t − T
// (slide+ iff >= 0), g_- = k_tΔu_t + T (slide- iff <= 0); for the rolling_limit law then the
// four of reference_rolling.hpp (zero otherwise, and not searched: functions()).
constexpr int kFunctions = 7;
template <class Real>
int functions(const Ctx<Real>& k) {
  return k.rolling ? 7 : 3;
}
template <class Real, class S>
std::array<S, kFunctions> boundary(const Ctx<Real>& k, const S& du_n, const S& du_t, const S& dw) {
  const S f_trial = k.f_initial + k.k_n * du_n;
  const S T = capacity(k, f_trial);
  const S ft = k.k_t * du_t;
  std::array<S, kFunctions> g{f_trial - k.f_cut, ft - T, ft + T};
  if (k.rolling) {
    const std::array<S, 4> r = rolling::boundary(k.eta_r, k.R, k.k_s, k.k_ns, f_trial, dw);
    for (int i = 0; i < 4; ++i) g[3 + i] = r[i];
  }
  return g;
}

// The law (3.1), (3.3) at one direction: which mode holds.
template <class Real>
Mode classify(const Ctx<Real>& k, const Real& du_n, const Real& du_t) {
  const Real f_trial = k.f_initial + k.k_n * du_n;
  if (!(f_trial < k.f_cut)) return Mode::none;
  const Real T = capacity(k, f_trial);
  const Real ft = k.k_t * du_t;
  if (ft >= T) return Mode::slide_plus;   // k_t|Δu_t| >= T with Δu_t > 0
  if (ft <= -T) return Mode::slide_minus;  // k_t|Δu_t| >= T with Δu_t < 0
  return Mode::stick;
}

template <class Real>
struct Forces {
  Real f_n, f_t, M;
};

// (3.1)-(3.5) for a known mode.
template <class Real>
Forces<Real> forces(const Ctx<Real>& k, Mode mode, const Kin<Real>& kin) {
  Forces<Real> f{Real(0), Real(0), Real(0)};
  if (mode == Mode::none) return f;
  f.f_n = k.f_initial + k.k_n * kin.du_n;
  switch (mode) {
    case Mode::slide_plus:
      f.f_t = capacity(k, f.f_n);
      f.M = k.k_s * kin.dw;
      break;
    case Mode::slide_minus:
      f.f_t = -capacity(k, f.f_n);
      f.M = k.k_s * kin.dw;
      break;
    default:
      f.f_t = k.k_t * kin.du_t;
      f.M = k.k_ns * kin.dw;
      break;
  }
  return f;
}

template <class Real>
Kin<Real> kinematics_at(const Ctx<Real>& k, const Real& theta) {
  Real s, c;
  sin_cos(theta, s, c);
  return kinematics(k, c, s, Real(c * c), Real(c * s), Real(s * s));
}

// ------------------------------------------------------------------ roots
// Taylor coefficients a_j = g^(j)(θ)/j!, j = 0..4, of the three boundary functions at one
// point (positive multiples of the derivatives: same signs and zeros).
template <class Real>
using Coefs = std::array<std::array<Real, kJetOrder + 1>, kFunctions>;

template <class Real>
Coefs<Real> coefs_from(const Ctx<Real>& k, const BasisJets<Real>& b) {
  const Kin<Jet<Real>> kin = kinematics(k, b.c, b.s, b.c2, b.cs, b.s2);
  const std::array<Jet<Real>, kFunctions> g = boundary(k, kin.du_n, kin.du_t, kin.dw);
  Coefs<Real> a;
  for (int m = 0; m < kFunctions; ++m) a[m] = g[m].a;
  return a;
}

template <class Real>
class RootFinder {
 public:
  RootFinder(const Ctx<Real>& k, int samples) : k_(k), n_(samples) {
    using std::abs;
    if (samples == kDefaultSamples) {
      table_ = &default_samples<Real>();
    } else {
      own_ = make_samples<Real>(samples);
      table_ = &own_;
    }
    a_.resize(n_ + 1);
    for (int i = 0; i < n_; ++i) a_[i] = coefs_from(k_, table_->jets[i]);
    a_[n_] = a_[0];
    // Bounds B[m][j] >= max over the circle of |a_j| = |g_m^(j)|/j!: twice the sampled
    // maximum. For a trigonometric polynomial of degree d sampled at spacing h the true
    // maximum exceeds the sampled one by at most a factor 1/cos(d h/2) (≈ 1.001 for d = 2,
    // h = 2π/128), so the factor 2 is a wide margin, valid for any degree d < n/6.
    for (int m = 0; m < functions(k_); ++m)
      for (int j = 0; j <= kJetOrder; ++j) {
        Real mx = 0;
        for (int i = 0; i < n_; ++i) mx = std::max(mx, Real(abs(a_[i][m][j])));
        bound_[m][j] = 2 * mx;
      }
    // Absolute tolerance of the root bracket in θ (θ <= 2π): a few ulp of 2π.
    tol_ = 16 * std::numeric_limits<Real>::epsilon();
  }

  // All roots of g_m on [0, 2π), appended to out, each in [0, 2π).
  void roots(int m, std::vector<Real>& out) {
    const std::vector<Real>& th = table_->theta;
    const std::size_t first = out.size();
    for (int i = 0; i < n_; ++i) find(m, 0, th[i], a_[i][m], th[i + 1], a_[i + 1][m], out);
    for (std::size_t i = first; i < out.size(); ++i) {
      Real& r = out[i];
      if (r >= k_.two_pi) r -= k_.two_pi;
      if (r < 0) r += k_.two_pi;
    }
  }

 private:
  using D1 = std::array<Real, kJetOrder + 1>;

  static int sgn(const Real& x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }

  // True when g_m^(j) provably has no zero on [a, b]: a zero at θ* would need
  // |g^(j)(a)| <= (θ*−a) max|g^(j+1)| and |g^(j)(b)| <= (b−θ*) max|g^(j+1)|, hence
  // |g^(j)(a)| + |g^(j)(b)| <= (b−a) max|g^(j+1)|; in Taylor coefficients
  // (g^(j) = j! a_j) that reads |a_j(a)| + |a_j(b)| <= (b−a)(j+1) B_{j+1}.
  // Exact zeros at the ends are never excluded.
  bool no_root(int m, int j, const Real& a, const D1& ja, const Real& b, const D1& jb) const {
    using std::abs;
    if (j >= kJetOrder) return false;
    const int sa = sgn(ja[j]), sb = sgn(jb[j]);
    if (sa == 0 || sa != sb) return false;
    return abs(ja[j]) + abs(jb[j]) > (b - a) * (j + 1) * bound_[m][j + 1];
  }

  // Roots of g_m^(k) in [a, b) (a root exactly at b belongs to the next interval). The
  // interval is cut at the roots of g_m^(k+1) (the extrema of g_m^(k)), found recursively
  // unless g_m^(k+1) provably keeps one sign; on each resulting monotone piece a sign
  // change is bracketed and solved with TOMS 748. At the deepest level (k = 3) g^(k) is taken
  // as monotone between samples unless excluded (a 4-fold degenerate coincidence otherwise).
  void find(int m, int k, const Real& a, const D1& ja, const Real& b, const D1& jb,
            std::vector<Real>& out) {
    if (no_root(m, k, a, ja, b, jb)) return;
    std::vector<Real> inner;
    if (k + 1 < kJetOrder && !no_root(m, k + 1, a, ja, b, jb)) {
      find(m, k + 1, a, ja, b, jb, inner);
    }
    Real x = a;
    D1 jx = ja;
    for (const Real& p : inner) {
      if (!(p > x && p < b)) continue;
      const Coefs<Real> dp = coefs_at(p);
      piece(m, k, x, jx[k], p, dp[m][k], out);
      x = p;
      jx = dp[m];
    }
    piece(m, k, x, jx[k], b, jb[k], out);
  }

  void piece(int m, int k, const Real& x, const Real& fx, const Real& y, const Real& fy,
             std::vector<Real>& out) {
    if (fx == 0) {
      out.push_back(x);
      return;
    }
    if (fy == 0 || (fx < 0) == (fy < 0)) return;
    out.push_back(solve(m, k, x, y, fx, fy));
  }

  Coefs<Real> coefs_at(const Real& theta) const {
    Real s, c;
    sin_cos(theta, s, c);
    return coefs_from(k_, basis_jets(c, s));
  }

  Real value(int m, int k, const Real& theta) const {
    if (k == 0) {
      const Kin<Real> kin = kinematics_at(k_, theta);
      return boundary(k_, kin.du_n, kin.du_t, kin.dw)[m];
    }
    return coefs_at(theta)[m][k];
  }

  Real solve(int m, int k, const Real& a, const Real& b, const Real& fa, const Real& fb) const {
    using std::abs;
    auto f = [&](const Real& t) { return value(m, k, t); };
    const Real tol = tol_;
    auto stop = [&tol](const Real& lo, const Real& hi) { return abs(hi - lo) <= tol; };
    std::uintmax_t iterations = 200;
    const std::pair<Real, Real> r =
        boost::math::tools::toms748_solve(f, a, b, fa, fb, stop, iterations);
    return (r.first + r.second) / 2;
  }

  const Ctx<Real>& k_;
  int n_;
  const SampleTable<Real>* table_ = nullptr;
  SampleTable<Real> own_;  // only for a non-default number of samples
  std::vector<Coefs<Real>> a_;
  std::array<std::array<Real, kJetOrder + 1>, kFunctions> bound_;
  Real tol_;
};

template <class Real>
struct RegionR {
  Real from, to;
  Mode mode;
  Roll roll = Roll::stick;  // the rolling_limit law's rolling mode (stick for the others)
  bool same_mode(const RegionR& o) const { return mode == o.mode && roll == o.roll; }
};

// The moment of a contact under the rolling_limit law (reference_rolling.hpp) from the paper's
// forces (f.M = k Δω, the trial moment): its rolling mode, and f.M replaced by the limited one.
template <class Real>
Roll apply_rolling(const Ctx<Real>& k, Mode mode, Forces<Real>& f) {
  if (!k.rolling || mode == Mode::none) return Roll::stick;
  const rolling::Moment<Real> m = rolling::limit(k.eta_r, k.R, f.f_n, f.M);
  f.M = m.M;
  return m.roll;
}

// "slide+" etc., and for the rolling_limit law "slide+ roll_plus" etc.
template <class Real>
std::string region_mode_name(const Ctx<Real>& k, Mode m, Roll r) {
  return k.rolling ? std::string(mode_name(m)) + " " + rolling::roll_name(r) : std::string(mode_name(m));
}

// Regions: all roots of the three boundary functions, sub-intervals classified by evaluating
// the law at their midpoints (never by the order of the roots), equal neighbours merged.
template <class Real>
std::vector<RegionR<Real>> build_regions(const Ctx<Real>& k, int samples) {
  if (samples < 8 || samples % 4 != 0)
    throw std::invalid_argument("gt::ref: samples must be a multiple of 4, >= 8");
  std::vector<Real> roots;
  {
    RootFinder<Real> finder(k, samples);
    for (int m = 0; m < functions(k); ++m) finder.roots(m, roots);
  }
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());

  // [a, b) classified at θ (the midpoint): the mode, and for the rolling_limit law the rolling mode.
  auto region_at = [&k](const Real& a, const Real& b, const Real& theta) {
    const Kin<Real> kin = kinematics_at(k, theta);
    const Mode mode = classify(k, kin.du_n, kin.du_t);
    Forces<Real> f = forces(k, mode, kin);
    return RegionR<Real>{a, b, mode, apply_rolling(k, mode, f)};
  };
  std::vector<RegionR<Real>> raw;
  if (roots.empty()) {
    raw.push_back(region_at(Real(0), k.two_pi, k.pi));
    return raw;
  }
  const std::size_t n = roots.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Real a = roots[i];
    const Real b = i + 1 < n ? roots[i + 1] : roots[0] + k.two_pi;
    raw.push_back(region_at(a, b, Real((a + b) / 2)));
  }
  std::vector<RegionR<Real>> merged;
  for (const RegionR<Real>& r : raw) {
    if (!merged.empty() && merged.back().same_mode(r))
      merged.back().to = r.to;
    else
      merged.push_back(r);
  }
  if (merged.size() > 1 && merged.front().same_mode(merged.back())) {
    // the last region continues through θ = 2π into the first one
    merged.front().from = merged.back().from;
    merged.front().to += k.two_pi;
    merged.pop_back();
    // keep increasing order of `from`: the straddling region starts last
    std::rotate(merged.begin(), merged.begin() + 1, merged.end());
  }
  if (merged.size() == 1) {
    merged[0].from = 0;
    merged[0].to = k.two_pi;
  }
  return merged;
}

// ------------------------------------------------------------------ quadrature
// Gauss-Legendre panels of width <= π/4 on each region. The integrands of (2.1)-(2.2) inside
// one region are trigonometric polynomials of harmonic <= 6 (f_n, f_t: <= 2; n_a n_b or
// t_a n_b: 2; Φ: 2). For e^{iωθ} on a panel of width h, the N-point Gauss error relative to
// the integrand's amplitude is at most 2^{2N}(N!)^4/((2N+1)((2N)!)^3) · (ωh/2)^{2N}; with
// ω = 6, h = π/4:
//   N = 20: 1.3e-45   (quad, eps 1.9e-34: 11 orders of margin)
//   N = 25: 1.9e-61   (digits50, eps ~1e-50: 11 orders of margin)
//   N = 30: 3.5e-78   (alternative rule, used by the tests to check the default ones)
// Halving the panels (Options::panel_refinement = 2) lowers these by 2^{2N}; the tests check
// that both changes leave the result unchanged at the level of rounding.
template <class Real>
struct Rule;
template <>
struct Rule<Quad> {
  static constexpr unsigned nodes = 20;
};
template <>
struct Rule<Mp50> {
  static constexpr unsigned nodes = 25;
};
constexpr unsigned kAltNodes = 30;

template <class Real, unsigned N>
void integrate(const Ctx<Real>& k, const std::vector<RegionR<Real>>& regs, const Real& hmax,
               std::array<Real, 6>& out) {
  using G = boost::math::quadrature::gauss<Real, N>;
  const auto& X = G::abscissa();
  const auto& W = G::weights();
  constexpr unsigned H = (N + 1) / 2;  // stored abscissae: x = 0 first when N is odd
  std::array<Real, H> cd, sd;
  std::array<Real, 6> acc;

  // One node: the law for the region's mode, and all six integrands of (2.1)-(2.2)
  // (without the common factor, which is applied once per call), weighted by w Φ/Φ̄.
  auto node = [&](Mode mode, Roll roll, const Real& c, const Real& s, const Real& w) {
    const Real c2 = c * c, cs = c * s, s2 = s * s;
    const Kin<Real> kin = kinematics(k, c, s, c2, cs, s2);
    Forces<Real> f = forces(k, mode, kin);
    if (k.rolling) f.M = rolling::moment(roll, k.eta_r, k.R, f.f_n, f.M);  // the region's rolling mode
    const Real wphi = w * (1 + k.chi * (c2 - s2));  // Φ ∝ 1 + χ cos 2θ
    const Real f1 = f.f_n * c - f.f_t * s;          // f_a = f_n n_a + f_t t_a
    const Real f2 = f.f_n * s + f.f_t * c;
    const Real a1 = f1 * wphi, a2 = f2 * wphi;
    acc[0] += a1 * c;  // σ11: f_1 n_1
    acc[1] += a1 * s;  // σ12: f_1 n_2
    acc[2] += a2 * c;  // σ21: f_2 n_1
    acc[3] += a2 * s;  // σ22: f_2 n_2
    // (2.2) as written: M n_a + R e_bφ3 f_b n_a n_φ, with e_bφ3 f_b n_φ = e_123 f_1 n_2 +
    // e_213 f_2 n_1 = f_1 s − f_2 c.
    const Real perm = f1 * s - f2 * c;
    const Real mm = (f.M + k.R * perm) * wphi;
    acc[4] += mm * c;  // μ1
    acc[5] += mm * s;  // μ2
  };

  for (const RegionR<Real>& r : regs) {
    if (r.mode == Mode::none) continue;  // no contact: the integrand is 0
    using std::ceil;
    const Real width = r.to - r.from;
    int panels = static_cast<int>(ceil(width / hmax));
    if (panels < 1) panels = 1;
    const Real pw = width / panels;
    const Real hw = pw / 2;
    for (unsigned j = 0; j < H; ++j) sin_cos(Real(hw * X[j]), sd[j], cd[j]);
    for (Real& v : acc) v = 0;
    for (int p = 0; p < panels; ++p) {
      const Real mid = r.from + (2 * p + 1) * hw;
      Real sm, cm;
      sin_cos(mid, sm, cm);
      for (unsigned j = 0; j < H; ++j) {
        if (N % 2 == 1 && j == 0) {
          node(r.mode, r.roll, cm, sm, W[0]);
          continue;
        }
        const Real cc = cm * cd[j], ss = sm * sd[j], sc = sm * cd[j], cs = cm * sd[j];
        node(r.mode, r.roll, Real(cc - ss), Real(sc + cs), W[j]);  // θ = mid + hw x_j
        node(r.mode, r.roll, Real(cc + ss), Real(sc - cs), W[j]);  // θ = mid − hw x_j
      }
    }
    for (int i = 0; i < 6; ++i) out[i] += acc[i] * hw;
  }
}

template <class Real>
std::array<Real, 6> response_impl(const Ctx<Real>& k, const detail::Options& o) {
  const std::vector<RegionR<Real>> regs = build_regions(k, o.samples);
  if (o.panel_refinement < 1) throw std::invalid_argument("gt::ref: panel_refinement >= 1");
  const Real hmax = k.pi / (4 * o.panel_refinement);
  std::array<Real, 6> s;
  for (Real& v : s) v = 0;
  if (o.alt_nodes)
    integrate<Real, kAltNodes>(k, regs, hmax, s);
  else
    integrate<Real, Rule<Real>::nodes>(k, regs, hmax, s);
  for (Real& v : s) v *= k.prefactor;
  return s;
}

template <class Real>
std::array<Real, 6> response_real(const Params& p, const std::array<Real, 6>& q,
                                  const detail::Options& o) {
  return response_impl(make_ctx<Real>(p, q), o);
}

// Central differences in precision Real: J_ij = (s_i(q + h e_j) − s_i(q − h e_j)) / (2h),
// h = step for strains and step/R for curvatures (Δu_t mixes ε and R κ at equal weight).
template <class Real>
std::array<std::array<double, 6>, 6> tangent_impl(const Params& p, const std::array<double, 6>& q,
                                                  double step, const detail::Options& o) {
  if (!(step > 0)) throw std::invalid_argument("gt::ref: tangent step must be > 0");
  check_params(p);
  const std::array<Real, 6> q0 = to_real<Real>(q);
  std::array<std::array<double, 6>, 6> J{};
  for (int j = 0; j < 6; ++j) {
    const Real h = j < 4 ? Real(step) : Real(step) / Real(p.R);
    std::array<Real, 6> qp = q0, qm = q0;
    qp[j] += h;
    qm[j] -= h;
    const std::array<Real, 6> sp = response_real(p, qp, o);
    const std::array<Real, 6> sm = response_real(p, qm, o);
    for (int i = 0; i < 6; ++i) J[i][j] = to_double(Real((sp[i] - sm[i]) / (2 * h)));
  }
  return J;
}

// Regions in double. A region narrower than the resolution of double at its position (for
// example the zero-width sliver where g_c, g_+ and g_- vanish together at an exact tangency)
// cannot be represented with to > from; it is dropped and its neighbours are merged when
// they share a mode. regions_digits() keeps every region.
template <class Real>
std::vector<Region> regions_double(const Params& p, const std::array<double, 6>& q,
                                   const detail::Options& o) {
  const Ctx<Real> k = make_ctx<Real>(p, to_real<Real>(q));
  const std::vector<RegionR<Real>> regs = build_regions(k, o.samples);
  const double two_pi = 2 * pi_d;
  std::vector<Region> out;
  for (const RegionR<Real>& r : regs) {
    double from = to_double(r.from), to = to_double(r.to);
    if (from >= two_pi) {  // a root just below 2π that rounds up in double
      from = std::max(0.0, from - two_pi);
      to -= two_pi;
    }
    if (!(to > from)) continue;
    const std::string name = region_mode_name(k, r.mode, r.roll);
    if (!out.empty() && out.back().mode == name)
      out.back().to = to;
    else
      out.push_back({from, to, name});
  }
  if (out.size() > 1 && out.front().mode == out.back().mode) {
    out.back().to = out.front().to + two_pi;
    out.erase(out.begin());
  }
  if (out.size() == 1) {
    out[0].from = 0;
    out[0].to = two_pi;
  }
  if (out.empty()) out.push_back({0.0, two_pi, region_mode_name(k, regs.front().mode, regs.front().roll)});
  return out;
}

template <class Real>
std::vector<detail::RegionDigits> regions_digits_impl(const Params& p,
                                                      const std::array<double, 6>& q,
                                                      const detail::Options& o) {
  const Ctx<Real> k = make_ctx<Real>(p, to_real<Real>(q));
  std::vector<detail::RegionDigits> out;
  for (const RegionR<Real>& r : build_regions(k, o.samples))
    out.push_back({to_digits(r.from), to_digits(r.to), region_mode_name(k, r.mode, r.roll)});
  return out;
}

template <class Real>
detail::PointDigits point_impl(const Params& p, const std::array<double, 6>& q, double theta) {
  const Ctx<Real> k = make_ctx<Real>(p, to_real<Real>(q));
  const Real th = theta;
  Real s, c;
  sin_cos(th, s, c);
  const Kin<Real> kin = kinematics_at(k, th);
  const Mode mode = classify(k, kin.du_n, kin.du_t);
  Forces<Real> f = forces(k, mode, kin);
  const Roll roll = apply_rolling(k, mode, f);
  const Real f1 = f.f_n * c - f.f_t * s, f2 = f.f_n * s + f.f_t * c;
  const Real perm = f1 * s - f2 * c;  // e_bφ3 f_b n_φ
  return {region_mode_name(k, mode, roll),     to_digits(kin.du_n), to_digits(kin.du_t), to_digits(kin.dw),
          to_digits(f.f_n),    to_digits(f.f_t),    to_digits(f.M),      to_digits(perm)};
}

template <class Real>
std::array<std::string, 6> digits_of(const std::array<Real, 6>& s) {
  std::array<std::string, 6> r;
  for (int i = 0; i < 6; ++i) r[i] = to_digits(s[i]);
  return r;
}

template <class Real>
std::array<double, 6> doubles_of(const std::array<Real, 6>& s) {
  std::array<double, 6> r;
  for (int i = 0; i < 6; ++i) r[i] = to_double(s[i]);
  return r;
}

// The 50-digit tangent step: s is computed to ~1e-49 relative; a strain step of 1e-18 gives
// a rounding error ~1e-49 · |s|/(1e-18 |s'|) <= 1e-31 (|s|/|s'| <= 1 for strains <= 1), and a
// truncation error h²|s'''|/(6|s'|) ~ (h/δ)²/6 <= 1e-25 for any strain scale δ >= 1e-6 over
// which s varies (contacts are lost at strains δ ~ |f_initial|/(2R k_n) ≈ 4e-3 by default).
constexpr double kTangentStep50 = 1e-18;

}  // namespace

// ------------------------------------------------------------------ public API
std::array<double, 6> response(const Params& p, const std::array<double, 6>& q, Precision pr) {
  if (p.law == Law::hertz_mindlin) return hertz::response(p, q, pr);
  const detail::Options o;
  if (pr == Precision::quad) return doubles_of(response_real<Quad>(p, to_real<Quad>(q), o));
  return doubles_of(response_real<Mp50>(p, to_real<Mp50>(q), o));
}

std::array<std::array<double, 6>, 6> tangent(const Params& p, const std::array<double, 6>& q) {
  if (p.law == Law::hertz_mindlin) return hertz::tangent(p, q);
  return tangent_impl<Mp50>(p, q, kTangentStep50, detail::Options{});
}

std::vector<Region> regions(const Params& p, const std::array<double, 6>& q, Precision pr) {
  if (p.law == Law::hertz_mindlin) return hertz::regions(p, q, pr);
  const detail::Options o;
  if (pr == Precision::quad) return regions_double<Quad>(p, q, o);
  return regions_double<Mp50>(p, q, o);
}

double void_ratio(const Params& p, const std::array<double, 6>& q) {
  return p.nu0 + (1 + p.nu0) * (q[0] + q[3]);
}

double coordination_number(double nu) {
  const double s3 = std::sqrt(3.0);
  constexpr double pi = std::numbers::pi;
  return (36 - 4 * pi * s3 - pi * pi * (1 + nu)) / (6 - pi * s3);
}

namespace detail {

std::array<std::string, 6> response_digits(const Params& p, const std::array<double, 6>& q,
                                           Precision pr, const Options& o) {
  if (pr == Precision::quad) return digits_of(response_real<Quad>(p, to_real<Quad>(q), o));
  return digits_of(response_real<Mp50>(p, to_real<Mp50>(q), o));
}

std::vector<RegionDigits> regions_digits(const Params& p, const std::array<double, 6>& q,
                                         Precision pr, const Options& o) {
  if (pr == Precision::quad) return regions_digits_impl<Quad>(p, q, o);
  return regions_digits_impl<Mp50>(p, q, o);
}

PointDigits contact_point(const Params& p, const std::array<double, 6>& q, double theta,
                          Precision pr) {
  if (pr == Precision::quad) return point_impl<Quad>(p, q, theta);
  return point_impl<Mp50>(p, q, theta);
}

std::array<std::array<double, 6>, 6> tangent(const Params& p, const std::array<double, 6>& q,
                                             Precision pr, double step, const Options& o) {
  if (pr == Precision::quad) return tangent_impl<Quad>(p, q, step, o);
  return tangent_impl<Mp50>(p, q, step, o);
}

}  // namespace detail
}  // namespace gt::ref
