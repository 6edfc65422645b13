// Tests of runtime/trig_roots: real roots on [0, 2π) of
//   h(θ) = c0 + c1 cos θ + c2 sin θ + c3 cos 2θ + c4 sin 2θ.
//
// Conventions used in the tolerances below. eps = 2^-52. L1 = Σ|c_k|. Rounding each
// coefficient to double perturbs h by at most (eps/2)·L1 anywhere on the circle, so a simple
// root r moves by at most (eps/2)·L1/|h'(r)| (its conditioning), and a double root splits or
// vanishes within ~sqrt(2·eps·L1/|h''|). trig_roots evaluates h in double (error <= 4 eps L1)
// and switches to double-double (error ~1e-31 L1) where |h'| or |h| is small, so against the
// exact roots of the double coefficients its error is at most ~4 eps L1/|h'(r)| plus a few
// units in the last place of r (ulp(r) <= 2^-50 ≈ 8.9e-16 on [0, 2π)).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "runtime/core/trig_roots.hpp"

namespace {

using gt::TrigPoly2;
using ld = long double;
__extension__ typedef __float128 f128;  // GCC/Clang on x86-64: 113-bit reference arithmetic

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kTwoPi = 2.0 * std::numbers::pi;
const ld kTwoPiL = 2.0L * std::numbers::pi_v<long double>;

double l1norm(const TrigPoly2& c) {
  double s = 0;
  for (double v : c) s += std::abs(v);
  return s;
}

// h and h' in long double (the double angles from the single ones: a few 2^-64 roundings).
ld h_ld(const TrigPoly2& c, ld t) {
  const ld C = std::cos(t), S = std::sin(t);
  return c[0] + c[1] * C + c[2] * S + c[3] * (C - S) * (C + S) + c[4] * (2 * S * C);
}
ld dh_ld(const TrigPoly2& c, ld t) {
  const ld C = std::cos(t), S = std::sin(t);
  return -c[1] * S + c[2] * C - 2 * c[3] * (2 * S * C) + 2 * c[4] * (C - S) * (C + S);
}

// ------------------------------------------------------------------ __float128 reference
// sin and cos by argument reduction by π/2 (π/2 to ~1e-49 from three doubles) and Taylor
// series with 17 terms (|r| <= π/4: truncation < 1e-40); all in 113-bit arithmetic.
void sincos_q(f128 x, f128& s, f128& c) {
  const f128 pio2 = (f128)0x1.921fb54442d18p+0 + (f128)0x1.1a62633145c07p-54 + (f128)-0x1.f1976b7ed8fbcp-110;
  const double kd = std::nearbyint(static_cast<double>(x / pio2));
  const f128 r = x - (f128)kd * pio2;
  const f128 z = r * r;
  f128 ps = 1, pc = 1;
  for (int n = 17; n >= 1; --n) {
    ps = 1 - z * ps / ((2 * n) * (2 * n + 1));
    pc = 1 - z * pc / ((2 * n - 1) * (2 * n));
  }
  const f128 sr = r * ps;
  switch (static_cast<int>(kd - 4 * std::floor(kd / 4))) {
    case 0: s = sr, c = pc; break;
    case 1: s = pc, c = -sr; break;
    case 2: s = -sr, c = -pc; break;
    default: s = -pc, c = sr; break;
  }
}
f128 h_q(const TrigPoly2& c, f128 t) {
  f128 s, co;
  sincos_q(t, s, co);
  return c[0] + c[1] * co + c[2] * s + c[3] * (co * co - s * s) + c[4] * (2 * s * co);
}
// The root of h in [lo, hi] (h(lo), h(hi) of opposite signs) by bisection in 113 bits.
ld bisect_q(const TrigPoly2& c, ld lo_, ld hi_) {
  f128 lo = lo_, hi = hi_;
  const bool pos_lo = h_q(c, lo) > 0;
  for (int it = 0; it < 200 && hi - lo > (f128)1e-33; ++it) {
    const f128 m = (lo + hi) / 2;
    const f128 hm = h_q(c, m);
    if (hm == 0) return static_cast<ld>(m);
    if ((hm > 0) == pos_lo) lo = m;
    else hi = m;
  }
  return static_cast<ld>((lo + hi) / 2);
}
bool sign_change_q(const TrigPoly2& c, ld a, ld b) {
  const f128 ha = h_q(c, a), hb = h_q(c, b);
  return (ha > 0 && hb < 0) || (ha < 0 && hb > 0);
}

// ------------------------------------------------------------------ prescribed roots
// Π_{i=1..4} sin((θ − r_i)/2) has exactly the roots r_i (mod 2π), simple when distinct. With
// sin a sin b = [cos(a − b) − cos(a + b)]/2 the pair (1, 2) gives [cos δ12 − cos(θ − u)]/2,
// u = (r1 + r2)/2, δ12 = (r2 − r1)/2, and likewise (3, 4) with w, δ34. The product of the two
// pairs, with cos(θ − u) cos(θ − w) = [cos(u − w) + cos(2θ − u − w)]/2, is
//   c0 = cos δ12 cos δ34 / 4 + cos(u − w)/8,
//   c1 = −(cos δ12 cos w + cos δ34 cos u)/4,   c2 = −(cos δ12 sin w + cos δ34 sin u)/4,
//   c3 = cos(u + w)/8,                           c4 = sin(u + w)/8.
// Its derivative at a simple root is h'(r_i) = ½ Π_{j≠i} sin((r_i − r_j)/2), and at a double
// root r1 = r2 (h = sin²((θ − r1)/2) P34) h''(r1) = ½ sin((r1 − r3)/2) sin((r1 − r4)/2).
std::array<ld, 5> expand_ld(const std::array<ld, 4>& r) {
  const ld u = (r[0] + r[1]) / 2, w = (r[2] + r[3]) / 2;
  const ld A = std::cos((r[1] - r[0]) / 2), B = std::cos((r[3] - r[2]) / 2);
  return {A * B / 4 + std::cos(u - w) / 8, -(A * std::cos(w) + B * std::cos(u)) / 4,
          -(A * std::sin(w) + B * std::sin(u)) / 4, std::cos(u + w) / 8, std::sin(u + w) / 8};
}
TrigPoly2 from_roots(const std::array<ld, 4>& r) {
  const auto e = expand_ld(r);
  return {(double)e[0], (double)e[1], (double)e[2], (double)e[3], (double)e[4]};
}
ld product_ld(const std::array<ld, 4>& r, ld t) {
  ld p = 1;
  for (ld ri : r) p *= std::sin((t - ri) / 2);
  return p;
}
ld dh_at_root(const std::array<ld, 4>& r, int i) {
  ld p = 0.5L;
  for (int j = 0; j < 4; ++j)
    if (j != i) p *= std::sin((r[i] - r[j]) / 2);
  return p;
}

ld wrap(ld x) {
  x = std::fmod(x, kTwoPiL);
  return x < 0 ? x + kTwoPiL : x;
}
ld cdist(ld a, ld b) {
  const ld d = std::abs(wrap(a) - wrap(b));
  return std::min(d, kTwoPiL - d);
}
ld nearest(const std::vector<double>& roots, ld x) {
  ld best = 1e9;
  for (double r : roots) best = std::min(best, cdist(r, x));
  return best;
}

// Product of two degree-1 trigonometric polynomials (a0 + a1 cos + a2 sin)(b0 + b1 cos + b2 sin)
// with cos² = (1 + cos 2θ)/2, sin² = (1 − cos 2θ)/2, sin cos = sin 2θ / 2. Exact in double
// when the a, b have few enough significant bits (checked by the callers).
TrigPoly2 line_product(const ld a[3], const ld b[3]) {
  const ld c[5] = {a[0] * b[0] + (a[1] * b[1] + a[2] * b[2]) / 2, a[0] * b[1] + a[1] * b[0],
                   a[0] * b[2] + a[2] * b[0], (a[1] * b[1] - a[2] * b[2]) / 2, (a[1] * b[2] + a[2] * b[1]) / 2};
  TrigPoly2 out;
  for (int k = 0; k < 5; ++k) {
    out[k] = (double)c[k];
    REQUIRE((ld)out[k] == c[k]);  // the construction relies on exact coefficients
  }
  return out;
}
// Roots of a0 + a1 cos θ + a2 sin θ (|a0| < hypot(a1, a2)): atan2(a2, a1) ± acos(−a0/ρ).
void line_roots(const ld a[3], std::vector<ld>& out) {
  const ld rho = std::sqrt(a[1] * a[1] + a[2] * a[2]);
  const ld phi = std::atan2(a[2], a[1]), beta = std::acos(-a[0] / rho);
  out.push_back(wrap(phi + beta));
  out.push_back(wrap(phi - beta));
}

// No sign change of h is missed: between cyclically consecutive returned roots (or on the whole
// circle if there are none), h sampled in long double at `n` interior points keeps one sign,
// ignoring samples within the long double rounding noise (64 · 2^-64 · L1) of zero.
bool no_missed_sign_change(const TrigPoly2& c, const std::vector<double>& roots, int n = 256) {
  const ld noise = 64 * std::numeric_limits<ld>::epsilon() * l1norm(c);
  auto one_sign = [&](ld a, ld b) {
    int s0 = 0;
    for (int k = 1; k < n; ++k) {
      const ld v = h_ld(c, a + (b - a) * k / n);
      if (std::abs(v) <= noise) continue;
      const int s = v > 0 ? 1 : -1;
      if (s0 == 0) s0 = s;
      else if (s != s0) return false;
    }
    return true;
  };
  if (roots.empty()) return one_sign(0, kTwoPiL);
  for (size_t i = 0; i < roots.size(); ++i) {
    const ld a = roots[i];
    const ld b = i + 1 < roots.size() ? (ld)roots[i + 1] : roots[0] + kTwoPiL;
    if (!one_sign(a, b)) return false;
  }
  return true;
}

bool sorted_in_range(const std::vector<double>& roots) {
  for (size_t i = 0; i < roots.size(); ++i) {
    if (!(roots[i] >= 0.0 && roots[i] < kTwoPi)) return false;
    if (i > 0 && roots[i] < roots[i - 1]) return false;
  }
  return true;
}

// Sign-change roots of h by dense sampling (n points) and bisection, in long double.
std::vector<ld> brute_roots(const TrigPoly2& c, int n) {
  std::vector<ld> out;
  ld t0 = 0, h0 = h_ld(c, 0);
  for (int k = 1; k <= n; ++k) {
    const ld t1 = kTwoPiL * k / n, h1 = h_ld(c, t1);
    if (h0 == 0) out.push_back(t0);
    else if ((h0 < 0 && h1 > 0) || (h0 > 0 && h1 < 0)) {
      ld lo = t0, hi = t1;
      for (int it = 0; it < 80; ++it) {
        const ld m = (lo + hi) / 2, hm = h_ld(c, m);
        if ((hm > 0) == (h0 > 0)) lo = m;
        else hi = m;
      }
      out.push_back((lo + hi) / 2);
    }
    t0 = t1, h0 = h1;
  }
  return out;
}

std::array<ld, 4> random_separated_roots(std::mt19937_64& rng, ld min_sep) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::array<ld, 4> r;
  for (;;) {
    for (auto& x : r) x = U(rng) * kTwoPiL;
    std::sort(r.begin(), r.end());
    bool ok = true;
    for (int i = 0; i < 4; ++i) ok = ok && (i < 3 ? r[i + 1] - r[i] : r[0] + kTwoPiL - r[3]) >= min_sep;
    if (ok) return r;
  }
}

}  // namespace

TEST_CASE("trig_roots: trig_eval and trig_deriv", "[trig_roots]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    TrigPoly2 c;
    for (double& v : c) v = U(rng);
    const double t = 3.5 + 3.5 * U(rng);
    // Double evaluation: each of the ~10 roundings and of sin/cos is <= eps relative to a term
    // bounded by |c_k| (times 2 for the derivative of the second harmonic): 4 eps L1 bounds it.
    const double L1 = l1norm(c);
    CHECK(std::abs(gt::trig_eval(c, t) - h_ld(c, t)) <= 4 * kEps * L1);
    CHECK(std::abs(gt::trig_deriv(c, t) - dh_ld(c, t)) <= 8 * kEps * L1);
  }
  // Near a root the value is tiny and is recomputed in double-double: check it against the
  // 113-bit value at the double nearest to the roots of h = sin θ (cos θ − 0.5).
  const TrigPoly2 c{0.0, 0.0, -0.5, 0.0, 0.5};
  for (double t : {std::numbers::pi / 3, std::numbers::pi, 5 * std::numbers::pi / 3, kTwoPi}) {
    const double v = gt::trig_eval(c, t);
    const ld ref = static_cast<ld>(h_q(c, t));
    // double-double: absolute error ~1e-31 (relative to L1 = 1); |v| is ~1e-16 here.
    CHECK(std::abs(v - ref) <= 1e-30L);
    CHECK(v != 0.0);
  }
}

TEST_CASE("trig_roots: prescribed-root expansion matches the product of sines", "[trig_roots]") {
  const std::array<std::array<ld, 4>, 3> sets{{{0.1L, 1.3L, 2.9L, 5.0L}, {1.0L, 1.0L, 3.0L, 6.0L}, {0.0L, 2.0L, 4.0L, 6.2L}}};
  for (const auto& r : sets) {
    const auto e = expand_ld(r);
    for (ld t : {0.0L, 0.7L, 1.9L, 3.3L, 4.4L, 6.1L}) {
      const ld direct = product_ld(r, t);
      const ld expanded = e[0] + e[1] * std::cos(t) + e[2] * std::sin(t) + e[3] * std::cos(2 * t) + e[4] * std::sin(2 * t);
      // both sides are O(1) sums of long double roundings (2^-64 ≈ 5.4e-20 each)
      CHECK(std::abs(direct - expanded) <= 1e-18L);
    }
    for (int i = 0; i < 4; ++i) CHECK(std::abs(product_ld(r, r[i])) <= 1e-18L);
  }
}

TEST_CASE("trig_roots: random well-separated roots", "[trig_roots]") {
  std::mt19937_64 rng(20240601);
  int reference_checks = 0;
  for (int k = 0; k < 3000; ++k) {
    const auto r = random_separated_roots(rng, 0.05L);
    const TrigPoly2 c = from_roots(r);
    const double L1 = l1norm(c);
    const std::vector<double> got = gt::trig_roots(c);
    REQUIRE(got.size() == 4);
    REQUIRE(sorted_in_range(got));
    for (int i = 0; i < 4; ++i) {
      const ld d = std::abs(dh_at_root(r, i));
      // Against the prescribed root: coefficient rounding ((eps/2) L1/|h'|) plus the method's
      // error (<= 4 eps L1/|h'| + 2 ulp <= 2e-15): 8 eps L1/|h'| + 2e-15.
      const ld tol = 8 * kEps * L1 / d + 2e-15L;
      CHECK(std::abs(got[i] - r[i]) <= tol);
    }
    if (k < 150) {
      // Against the exact roots of the double coefficients (113-bit bisection in a ±1e-9 bracket
      // around the prescribed root; the rounding shift is < 8 eps L1/|h'| < 1e-10 here):
      // method error only, 4 eps L1/|h'| + 2 ulp.
      for (int i = 0; i < 4; ++i) {
        const ld lo = r[i] - 1e-9L, hi = r[i] + 1e-9L;
        REQUIRE(sign_change_q(c, lo, hi));
        const ld ref = bisect_q(c, lo, hi);
        const ld d = std::abs(dh_at_root(r, i));
        CHECK(std::abs(got[i] - ref) <= 4 * kEps * L1 / d + 2e-15L);
        ++reference_checks;
      }
    }
  }
  CHECK(reference_checks == 600);
}

TEST_CASE("trig_roots: two roots 1e-12 apart", "[trig_roots]") {
  // A pair 1e-12 apart is not representable by rounding Π sin((θ − r_i)/2): h at the extremum
  // between the two roots is ~h''·(5e-13)²/2 ~ 1e-25, far below the (eps/2)·L1 ~ 1e-16 change of
  // h caused by rounding the coefficients, which turns the pair into a tangency-like pair ~1e-8
  // apart (or removes it; see the next section). The pair is therefore built as the product of
  // two degree-1 polynomials with exactly representable coefficients, L2 being L1 rotated by
  // ~1e-12: (a0 + p cos θ + q sin θ)(a0 + (p − q e) cos θ + (q + p e) sin θ), e = 1e-12 rounded to
  // a multiple of 2^-42 so that all products are exact (checked in line_product).
  SECTION("exact coefficients") {
    struct Case {
      ld a0, p, q;
    };
    const Case cases[] = {{0, 3, 4}, {1, 3, 4}, {-2, 3, 4}, {4, -3, 4}, {0.5L, 5, -12}, {-7, -12, -5}, {3, 8, 15}, {-1, -15, -8}};
    const ld es[] = {1e-12L, 0x1p-40L, 3e-12L};
    for (const Case& cs : cases)
      for (ld e0 : es) {
        const ld e = std::ldexp(std::round(std::ldexp(e0, 42)), -42);
        const ld a[3] = {cs.a0, cs.p, cs.q};
        const ld b[3] = {cs.a0, cs.p - cs.q * e, cs.q + cs.p * e};
        const TrigPoly2 c = line_product(a, b);
        std::vector<ld> ref;
        line_roots(a, ref);
        line_roots(b, ref);
        std::sort(ref.begin(), ref.end());
        const std::vector<double> got = gt::trig_roots(c);
        REQUIRE(got.size() == 4);
        REQUIRE(sorted_in_range(got));
        for (int i = 0; i < 4; ++i) {
          // The reference (long double closed form, each line root well conditioned) is good to
          // ~1e-18; the returned double should be within 2 ulp (<= 1.8e-15 on [0, 2π)).
          CHECK(std::abs(got[i] - ref[i]) <= 2 * std::ldexp(1.0L, std::ilogb(got[i] + 1e-300) - 52) + 1e-18L);
        }
        // The two 1e-12 pairs: their widths to 2 ulp of the roots, i.e. a relative error below
        // 2 · 8.9e-16 / 1e-12 ≈ 1.8e-3 ("a few %" is the requirement).
        int pairs = 0;
        for (int i = 0; i < 4; ++i) {
          const int j = (i + 1) % 4;
          const ld wref = wrap(ref[j] - ref[i]);
          if (wref > 1e-9L) continue;
          ++pairs;
          const ld wgot = wrap((ld)got[j] - got[i]);
          CHECK(std::abs(wgot / wref - 1) <= 2e-3L);
        }
        CHECK(pairs == 2);
      }
  }
  SECTION("rounded prescribed pair: consistent with the rounded polynomial") {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (int k = 0; k < 200; ++k) {
      const ld r1 = U(rng) * 6.0L;
      const std::array<ld, 4> r{r1, r1 + 1e-12L, r1 + 2.1L, r1 + 4.2L};
      const TrigPoly2 c = from_roots(r);
      const std::vector<double> got = gt::trig_roots(c);
      REQUIRE(sorted_in_range(got));
      CHECK(no_missed_sign_change(c, got));
      // What is left of the pair lies within sqrt(2·eps·L1/h'') ~ 3e-8 (h'' >= 0.2) of r1.
      int near = 0;
      for (double g : got) {
        if (cdist(g, r1) < 1e-3L) {
          CHECK(cdist(g, r1) <= 1e-7L);
          ++near;
        }
      }
      CHECK(near <= 2);
      CHECK(nearest(got, r[2]) <= 1e-14L);
      CHECK(nearest(got, r[3]) <= 1e-14L);
    }
  }
}

TEST_CASE("trig_roots: exact double root (tangency)", "[trig_roots]") {
  SECTION("rounded coefficients of sin²((θ − r1)/2) sin((θ − r3)/2) sin((θ − r4)/2)") {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (int k = 0; k < 500; ++k) {
      const ld r1 = U(rng) * kTwoPiL;
      // r3, r4 at +2π/3, +4π/3: h''(r1) = ½ sin(π/3) sin(2π/3) = 3/8.
      const std::array<ld, 4> r{r1, r1, r1 + kTwoPiL / 3, r1 + 2 * kTwoPiL / 3};
      const TrigPoly2 c = from_roots(r);
      const double L1 = l1norm(c);
      const std::vector<double> got = gt::trig_roots(c);
      REQUIRE(sorted_in_range(got));
      CHECK(no_missed_sign_change(c, got));
      // Rounding moves h by at most (eps/2) L1 (<= eps L1 with the long double construction).
      // If the rounded h stays on the side of h'' at the extremum, a tangency is returned once,
      // at the extremum (itself within ~eps L1/h'' of r1); if it dips through zero by at most
      // eps L1, there are two roots within sqrt(2 eps L1/h'') of r1: a pair of width < 1e-7.
      const ld w = std::sqrt(2 * kEps * L1 / 0.375L) + 1e-15L;
      REQUIRE(2 * w < 1e-7L);
      std::vector<double> near;
      for (double g : got)
        if (cdist(g, r1) < 1e-3L) near.push_back(g);
      CHECK(near.size() <= 2);
      for (double g : near) CHECK(cdist(g, r1) <= w);
      CHECK(nearest(got, r[2]) <= 1e-14L);
      CHECK(nearest(got, r[3]) <= 1e-14L);
    }
  }
  SECTION("exact coefficients: returned exactly once") {
    // (1 − cos θ)(2 + sin θ) = 2 − 2 cos θ + sin θ − ½ sin 2θ: double root at 0, h(0) = 0.
    std::vector<double> got = gt::trig_roots({2.0, -2.0, 1.0, 0.0, -0.5});
    REQUIRE(got.size() == 1);
    CHECK(got[0] == 0.0);
    // (1 − cos θ)² = 3/2 − 2 cos θ + ½ cos 2θ: quadruple root at 0.
    got = gt::trig_roots({1.5, -2.0, 0.0, 0.5, 0.0});
    REQUIRE(got.size() == 1);
    CHECK(got[0] == 0.0);
    // −(1 + cos θ)(1 − sin θ) = −(1 + cos θ − sin θ − ½ sin 2θ) <= 0 touches zero at π/2 and at
    // π (two double roots, no sign change). π/2 and π are not doubles: h at the nearest doubles
    // is ~1e-32, so each tangency comes out once, or as a pair within an ulp or two.
    got = gt::trig_roots({-1.0, -1.0, 1.0, 0.0, 0.5});
    REQUIRE(sorted_in_range(got));
    CHECK(no_missed_sign_change({-1.0, -1.0, 1.0, 0.0, 0.5}, got));
    CHECK(got.size() >= 2);
    CHECK(got.size() <= 4);
    CHECK(nearest(got, std::numbers::pi_v<ld> / 2) <= 1e-15L);
    CHECK(nearest(got, std::numbers::pi_v<ld>) <= 1e-15L);
    for (double g : got) CHECK(std::min(cdist(g, std::numbers::pi_v<ld> / 2), cdist(g, std::numbers::pi_v<ld>)) <= 1e-15L);
  }
}

TEST_CASE("trig_roots: double root pushed up (no roots) or down (two close roots)", "[trig_roots]") {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int k = 0; k < 60; ++k) {
    const ld r1 = U(rng) * kTwoPiL;
    const std::array<ld, 4> r{r1, r1, r1 + 2.0L, r1 + 4.2L};
    const ld h2 = 0.5L * std::sin((r1 - r[2]) / 2) * std::sin((r1 - r[3]) / 2);  // h''(r1)
    const TrigPoly2 base = from_roots(r);
    const double L1 = l1norm(base);
    for (double delta : {1e-4, 1e-8, 1e-12, 1e-14}) {
      // Up: move h away from zero at r1 (same sign as h''): the double root disappears.
      TrigPoly2 up = base;
      up[0] += std::copysign(delta, (double)h2);
      std::vector<double> got = gt::trig_roots(up);
      REQUIRE(got.size() == 2);
      CHECK(no_missed_sign_change(up, got));
      // Down: two roots at r1 ± t0, t0 = sqrt(2δ/|h''|) to first order (>= 1e-7 here, while the
      // rounding of the coefficients shifts the double root by <= sqrt(eps L1/|h''|) ~ 2e-8 and
      // perturbs δ by (eps/2) L1 <= 1.1e-16).
      TrigPoly2 down = base;
      down[0] -= std::copysign(delta, (double)h2);
      got = gt::trig_roots(down);
      REQUIRE(got.size() == 4);
      REQUIRE(sorted_in_range(got));
      CHECK(no_missed_sign_change(down, got));
      const ld t0 = std::sqrt(2 * delta / std::abs(h2));
      // The reference roots of the rounded, pushed polynomial by 113-bit bisection in
      // [r1 − 3 t0, r1] and [r1, r1 + 3 t0] (h(r1) has the sign of −h'' and h(r1 ± 3 t0) that of h'').
      const ld lo = bisect_q(down, r1 - 3 * t0, r1), hi = bisect_q(down, r1, r1 + 3 * t0);
      REQUIRE(sign_change_q(down, r1 - 3 * t0, r1));
      REQUIRE(sign_change_q(down, r1, r1 + 3 * t0));
      // Method error 4 eps L1/|h'| + 2 ulp (|h'| ~ sqrt(2δ|h''|); for δ <= 1e-8 the roots are
      // polished in double-double and the first term does not apply, but it is not needed).
      CHECK(nearest(got, lo) <= 4 * kEps * L1 / std::abs(dh_ld(down, lo)) + 2e-15L);
      CHECK(nearest(got, hi) <= 4 * kEps * L1 / std::abs(dh_ld(down, hi)) + 2e-15L);
      // The width against the first-order prediction 2 t0: relative corrections are
      // O(t0 |h'''/h''|) ~ 1e-2 for δ = 1e-4, plus (eps/2) L1/δ from rounding.
      const ld width = hi - lo;
      CHECK(std::abs(width / (2 * t0) - 1) <= 2 * t0 + 0.5L * kEps * L1 / delta);
      // The two far roots moved by δ/|h'(r_i)| <= 3e-4: 113-bit references in r_i ± 1e-3.
      for (int i = 2; i < 4; ++i) {
        REQUIRE(sign_change_q(down, r[i] - 1e-3L, r[i] + 1e-3L));
        const ld ref = bisect_q(down, r[i] - 1e-3L, r[i] + 1e-3L);
        CHECK(nearest(got, ref) <= 4 * kEps * L1 / std::abs(dh_ld(down, ref)) + 2e-15L);
      }
    }
  }
}

TEST_CASE("trig_roots: roots at 0 and near 2π", "[trig_roots]") {
  SECTION("exact root at 0 is returned once, as 0") {
    // sin θ (cos θ − ½) = ½ sin 2θ − ½ sin θ: roots 0, π/3, π, 5π/3.
    std::vector<double> got = gt::trig_roots({0.0, 0.0, -0.5, 0.0, 0.5});
    REQUIRE(got.size() == 4);
    CHECK(got[0] == 0.0);
    const ld pi = std::numbers::pi_v<ld>;
    // the other three are simple with |h'| >= 3/4: 2 ulp
    CHECK(std::abs(got[1] - pi / 3) <= 4.5e-16L);
    CHECK(std::abs(got[2] - pi) <= 9e-16L);
    CHECK(std::abs(got[3] - 5 * pi / 3) <= 1.8e-15L);
    // sin 2θ: roots 0, π/2, π, 3π/2
    got = gt::trig_roots({0.0, 0.0, 0.0, 0.0, 1.0});
    REQUIRE(got.size() == 4);
    CHECK(got[0] == 0.0);
    // −sin θ + 0 (degree 1): roots 0 and π
    got = gt::trig_roots({0.0, 0.0, -1.0, 0.0, 0.0});
    REQUIRE(got.size() == 2);
    CHECK(got[0] == 0.0);
    CHECK(std::abs(got[1] - pi) <= 9e-16L);
  }
  SECTION("rounded prescribed root at 0: once, at 0 or just below 2π") {
    for (const auto& r : {std::array<ld, 4>{0.0L, 1.0L, 2.0L, 4.0L}, std::array<ld, 4>{0.0L, 0.5L, 3.0L, 5.0L},
                          std::array<ld, 4>{0.0L, 2.5L, 3.5L, 6.0L}}) {
      const TrigPoly2 c = from_roots(r);
      const std::vector<double> got = gt::trig_roots(c);
      REQUIRE(got.size() == 4);
      REQUIRE(sorted_in_range(got));
      int at_zero = 0;
      for (double g : got) at_zero += cdist(g, 0) <= 4e-15L;  // 8 eps L1/|h'(0)| + 2 ulp
      CHECK(at_zero == 1);
      for (int i = 1; i < 4; ++i) CHECK(nearest(got, r[i]) <= 4e-15L);
    }
  }
  SECTION("roots just above 0 and just below 2π") {
    for (ld tiny : {1e-9L, 1e-12L, 1e-15L}) {
      const std::array<ld, 4> r{tiny, 1.0L, 2.0L, 4.0L};
      std::vector<double> got = gt::trig_roots(from_roots(r));
      REQUIRE(got.size() == 4);
      // |h'(r_i)| >= 0.11 and L1 < 1: 8 eps L1/|h'| + 2 ulp < 2e-14
      CHECK(std::abs(got[0] - tiny) <= 2e-14L);
      const std::array<ld, 4> s{1.0L, 2.0L, 4.0L, kTwoPiL - tiny};
      got = gt::trig_roots(from_roots(s));
      REQUIRE(got.size() == 4);
      REQUIRE(sorted_in_range(got));
      CHECK(cdist(got[3], s[3]) <= 2e-14L);
      if (tiny >= 1e-12L) CHECK(got[3] > 6.0);  // not wrapped to 0
    }
  }
}

TEST_CASE("trig_roots: degree drop", "[trig_roots]") {
  SECTION("first harmonic only: 0 or 2 roots, closed form") {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int k = 0; k < 2000; ++k) {
      const TrigPoly2 c{U(rng), U(rng), U(rng), 0.0, 0.0};
      const std::vector<double> got = gt::trig_roots(c);
      REQUIRE(sorted_in_range(got));
      const ld R = std::sqrt((ld)c[1] * c[1] + (ld)c[2] * c[2]);
      const ld kappa = -c[0] / R;
      if (std::abs(kappa) > 1 + 1e-12L) {
        CHECK(got.empty());
      } else if (std::abs(kappa) < 1 - 1e-6L) {
        REQUIRE(got.size() == 2);
        const ld phi = std::atan2((ld)c[2], (ld)c[1]), beta = std::acos(kappa);
        // |h'| = R sin β at both roots: method error 4 eps L1/|h'| + 2 ulp
        const ld tol = 4 * kEps * l1norm(c) / (R * std::sin(beta)) + 2e-15L;
        CHECK(nearest(got, phi + beta) <= tol);
        CHECK(nearest(got, phi - beta) <= tol);
      }
      CHECK(no_missed_sign_change(c, got));
    }
  }
  SECTION("first harmonic, tangent and nearly tangent (exact coefficients)") {
    // 5 + 3 cos θ + 4 sin θ touches 0 at atan2(4, 3) + π: returned once (or as a pair within
    // ~1 ulp, since h at the nearest double is ~1e-32 of either sign).
    std::vector<double> got = gt::trig_roots({5.0, 3.0, 4.0, 0.0, 0.0});
    REQUIRE((got.size() == 1 || got.size() == 2));
    // The extremum atan2(−4, −3) is computed to 1 ulp (4.4e-16), h there is ~1e-30 > 0.
    for (double g : got) CHECK(cdist(g, std::atan2(4.0L, 3.0L) + std::numbers::pi_v<ld>) <= 1e-15L);
    // cos θ − (1 − 2^-40): roots ±acos(1 − 2^-40) ≈ ±1.35e-6 (2 ulp).
    got = gt::trig_roots({-(1.0 - 0x1p-40), 1.0, 0.0, 0.0, 0.0});
    REQUIRE(got.size() == 2);
    const ld beta = std::acos(1.0L - 0x1p-40L);
    CHECK(std::abs(got[0] - beta) <= 1e-21L);
    CHECK(std::abs(got[1] - (kTwoPiL - beta)) <= 1.8e-15L);
    // 1 − cos θ: a double root at 0 with h(0) = 0 exactly.
    got = gt::trig_roots({1.0, -1.0, 0.0, 0.0, 0.0});
    REQUIRE(got.size() == 1);
    CHECK(got[0] == 0.0);
  }
  SECTION("second harmonic only") {
    // 0.3 + cos 2θ: cos 2θ = −0.3, four roots (π ± acos(−0.3))/2 ... with |h'| = 2 sin(acos(-0.3)).
    const std::vector<double> got = gt::trig_roots({0.3, 0.0, 0.0, 1.0, 0.0});
    REQUIRE(got.size() == 4);
    const ld b = std::acos(-0.3L) / 2;
    const ld pi = std::numbers::pi_v<ld>;
    const ld ref[4] = {b, pi - b, pi + b, 2 * pi - b};
    for (int i = 0; i < 4; ++i) CHECK(std::abs(got[i] - ref[i]) <= 2e-15L);
  }
  SECTION("constant h: no roots") {
    CHECK(gt::trig_roots({3.0, 0.0, 0.0, 0.0, 0.0}).empty());
    CHECK(gt::trig_roots({-2.0, 0.0, 0.0, 0.0, 0.0}).empty());
    CHECK(gt::trig_roots({1e-300, 0.0, -0.0, 0.0, 0.0}).empty());
  }
  SECTION("nearly vanishing second harmonic") {
    // c3, c4 scaled by 1e-16 .. 1e-8: no spurious behaviour of the degree-2 machinery (the
    // quartic in e^{iθ} has two roots of modulus ~1/s and ~s here). Where the first harmonic
    // has two well separated roots (R >= 0.5, |c0|/R <= 0.9, so |h'| >= R sin(acos 0.9) >= 0.2),
    // the perturbation |Δh| <= 2s moves them by <= 2s/0.2 and adds none.
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
      TrigPoly2 c{0.5 * U(rng), U(rng), U(rng), U(rng), U(rng)};
      const double s = std::pow(10.0, -8.0 - 8.0 * std::abs(U(rng)));
      c[3] *= s, c[4] *= s;
      const std::vector<double> got = gt::trig_roots(c);
      REQUIRE(sorted_in_range(got));
      CHECK(no_missed_sign_change(c, got));
      const ld R = std::sqrt((ld)c[1] * c[1] + (ld)c[2] * c[2]);
      if (R >= 0.5L && std::abs(c[0]) <= 0.9L * R) {
        REQUIRE(got.size() == 2);
        const ld phi = std::atan2((ld)c[2], (ld)c[1]), beta = std::acos(-c[0] / R);
        CHECK(nearest(got, phi + beta) <= 10 * s + 1e-14L);
        CHECK(nearest(got, phi - beta) <= 10 * s + 1e-14L);
      }
    }
  }
}

TEST_CASE("trig_roots: h identically zero and h without roots", "[trig_roots]") {
  CHECK(gt::trig_roots({0.0, 0.0, 0.0, 0.0, 0.0}).empty());
  CHECK(gt::trig_roots({-0.0, 0.0, -0.0, 0.0, -0.0}).empty());
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    TrigPoly2 c{0.0, U(rng), U(rng), U(rng), U(rng)};
    const double m = std::abs(c[1]) + std::abs(c[2]) + std::abs(c[3]) + std::abs(c[4]);
    // c0 > Σ|c_{1..4}| (or < −Σ): h keeps one sign with a margin >= 1e-6 · m
    c[0] = (k % 2 ? 1 : -1) * m * (1.0 + 1e-6 + std::abs(U(rng)));
    CHECK(gt::trig_roots(c).empty());
  }
  // Strictly positive, nearly touching: (1 − cos θ)(2 + sin θ) + 1e-12.
  CHECK(gt::trig_roots({2.0 + 1e-12, -2.0, 1.0, 0.0, -0.5}).empty());
}

TEST_CASE("trig_roots: scale invariance", "[trig_roots]") {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  SECTION("powers of two: bit-identical") {
    for (int k = 0; k < 1000; ++k) {
      TrigPoly2 c;
      for (double& v : c) v = U(rng) * std::pow(10.0, -3.0 * std::abs(U(rng)));
      if (k % 5 == 0) c[3] = c[4] = 0.0;
      const std::vector<double> ref = gt::trig_roots(c);
      for (int e : {-900, -100, -1, 1, 100, 900}) {
        TrigPoly2 s;
        for (int i = 0; i < 5; ++i) s[i] = std::ldexp(c[i], e);
        CHECK(gt::trig_roots(s) == ref);
      }
    }
  }
  SECTION("1e-30 .. 1e30 and 1e±300") {
    // Multiplying by a decimal factor rounds each coefficient once more (relative eps/2), which
    // moves a simple root by <= (eps/2) L1/|h'|: compare with 8 eps L1/|h'| + 2 ulp.
    for (int k = 0; k < 500; ++k) {
      const auto r = random_separated_roots(rng, 0.2L);
      const TrigPoly2 c = from_roots(r);
      const std::vector<double> ref = gt::trig_roots(c);
      REQUIRE(ref.size() == 4);
      for (double f : {1e-300, 1e-30, 1e-10, 1e10, 1e30, 1e300, -1e30}) {
        TrigPoly2 s;
        for (int i = 0; i < 5; ++i) s[i] = c[i] * f;
        const std::vector<double> got = gt::trig_roots(s);
        REQUIRE(got.size() == 4);
        for (int i = 0; i < 4; ++i) {
          const ld tol = 8 * kEps * l1norm(c) / std::abs(dh_at_root(r, i)) + 2e-15L;
          CHECK(nearest(got, ref[i]) <= tol);
        }
      }
    }
  }
}

TEST_CASE("trig_roots: random coefficients against dense sampling and bisection in long double", "[trig_roots]") {
  std::mt19937_64 rng(2718);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  constexpr int N = 4096;
  for (int k = 0; k < 1500; ++k) {
    TrigPoly2 c;
    for (double& v : c) v = (2 * U(rng) - 1) * std::pow(10.0, -4.0 * U(rng));
    if (k % 7 == 0) c[3] = c[4] = 0.0;  // degree 1
    if (k % 11 == 0) c[1] = c[2] = 0.0;  // second harmonic only
    const double L1 = l1norm(c);
    const std::vector<double> got = gt::trig_roots(c);
    REQUIRE(sorted_in_range(got));
    CHECK(no_missed_sign_change(c, got, 128));
    // Every sign change found by sampling is returned. The two differ by the evaluation errors
    // (4 eps L1 in the routine, 2^-63 L1 in long double) over |h'|: 8 eps L1/|h'| + 2e-15,
    // capped below by the sampling bracket resolution (bisection to < 1e-18).
    for (ld t : brute_roots(c, N)) {
      const ld tol = 8 * kEps * L1 / std::abs(dh_ld(c, t)) + 2e-15L;
      CHECK(nearest(got, t) <= tol);
    }
    // Every returned root is a sign change of h (in 113 bits, within ±1e-9, generous against the
    // conditioning of these roots) or a tangency (|h| within the 8 eps L1 tolerance).
    for (double g : got) {
      const bool crossing = sign_change_q(c, g - 1e-9L, g + 1e-9L);
      const bool tangency = std::abs(h_ld(c, g)) <= 8 * kEps * L1;
      CHECK((crossing || tangency));
    }
  }
}

TEST_CASE("trig_roots: clusters and degenerate families: no missed sign change", "[trig_roots]") {
  std::mt19937_64 rng(31415);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto pm = [&] { return 2 * U(rng) - 1; };
  auto check = [](const TrigPoly2& c) {
    const std::vector<double> got = gt::trig_roots(c);
    REQUIRE(sorted_in_range(got));
    CHECK(got.size() <= 4 + 2);  // ≤ 4 sign changes, plus at most a tangency or duplicate
    CHECK(no_missed_sign_change(c, got, 128));
  };
  for (int k = 0; k < 1000; ++k) {  // four roots clustered within 10^-15 .. 1 of a base point
    const ld b = U(rng) * kTwoPiL;
    std::array<ld, 4> r;
    for (ld& x : r) x = b + (k % 3 == 0 ? 0.0 : pm() * std::pow(10.0, -15.0 * U(rng)));
    check(from_roots(r));
  }
  for (int k = 0; k < 1000; ++k) {  // triple roots, split or not
    const ld b = U(rng) * kTwoPiL;
    check(from_roots({b, b, b + (k % 2 ? 0.0 : pm() * std::pow(10.0, -10.0 * U(rng))), U(rng) * kTwoPiL}));
  }
  for (int k = 0; k < 1000; ++k) {  // small integer coefficients: exact coincidences abound
    TrigPoly2 c;
    for (double& v : c) v = std::floor(7 * U(rng)) - 3;
    check(c);
  }
  for (int k = 0; k < 1000; ++k) {  // exact products of lines with small integer coefficients
    ld a[3], b[3];
    for (int i = 0; i < 3; ++i) a[i] = std::floor(9 * U(rng)) - 4, b[i] = std::floor(9 * U(rng)) - 4;
    check(line_product(a, b));
  }
  for (int k = 0; k < 1000; ++k) {  // quadruple root, pushed by up to ±1e-20..1
    const ld b = U(rng) * kTwoPiL;
    TrigPoly2 c = from_roots({b, b, b, b});
    c[0] += pm() * std::pow(10.0, -20.0 * U(rng));
    check(c);
  }
}

TEST_CASE("trig_roots: subdivision fallback (used if the factorisation of h' fails)", "[trig_roots]") {
  // The fallback is not reached by any of the inputs above; exercise it directly.
  std::mt19937_64 rng(1618);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto pm = [&] { return 2 * U(rng) - 1; };
  for (int k = 0; k < 300; ++k) {  // well separated roots: same roots as the main path
    const auto r = random_separated_roots(rng, 0.05L);
    const TrigPoly2 c = from_roots(r);
    const std::vector<double> got = gt::detail::trig_roots_subdivision(c);
    REQUIRE(got.size() == 4);
    for (int i = 0; i < 4; ++i)  // as in "random well-separated roots"
      CHECK(std::abs(got[i] - r[i]) <= 8 * kEps * l1norm(c) / std::abs(dh_at_root(r, i)) + 2e-15L);
  }
  for (int k = 0; k < 300; ++k) {  // degenerate families: no missed sign change
    const ld b = U(rng) * kTwoPiL;
    TrigPoly2 c = k % 3 == 0 ? from_roots({b, b, b, b})
                 : k % 3 == 1 ? from_roots({b, b + pm() * std::pow(10.0, -12.0 * U(rng)), b + 1.0L, b + 3.0L})
                              : TrigPoly2{pm(), pm(), pm(), pm(), pm()};
    if (k % 3 == 0) c[0] += pm() * std::pow(10.0, -20.0 * U(rng));
    const std::vector<double> got = gt::detail::trig_roots_subdivision(c);
    REQUIRE(sorted_in_range(got));
    CHECK(no_missed_sign_change(c, got, 128));
  }
}

TEST_CASE("trig_roots: the fixed-array entry point returns the same roots", "[trig_roots]") {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    TrigPoly2 c;
    for (double& v : c) v = U(rng);
    if (k % 3 == 0) c[1] = c[2] = 0.0;  // period π
    if (k % 5 == 0) c[3] = c[4] = 0.0;  // degree 1
    double r[gt::kMaxTrigRoots];
    const int n = gt::trig_roots(c, r);
    REQUIRE(n >= 0);
    REQUIRE(n <= gt::kMaxTrigRoots);
    CHECK(std::vector<double>(r, r + n) == gt::trig_roots(c));
  }
}

TEST_CASE("trig_roots: no-root certificate at its threshold (exact tangency families)", "[trig_roots]") {
  // h = c0 − ρ1 cos(θ − θ*) − ρ2 cos 2(θ − θ*) has its minimum c0 − ρ1 − ρ2 at θ*: with
  // c0 = (ρ1 + ρ2)(1 + δ) there is no root for δ > 0 (a tangency at δ = 0, up to the
  // rounding of the coefficients) and two roots near θ* for δ < 0 (two pairs when ρ1 = 0,
  // at θ* and θ* + π). The certificate
  // |c0| > ρ1 + ρ2 (+ margin) must never hide them, and the result must agree with the
  // subdivision path, which does not use it.
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int k = 0; k < 400; ++k) {
    const double ts = U(rng) * kTwoPi;
    const double r1 = k % 4 == 0 ? 0.0 : 0.1 + U(rng), r2 = k % 4 == 1 ? 0.0 : 0.1 + U(rng);
    for (double delta : {1e-3, 1e-9, 1e-12, 1e-14, 0.0, -1e-14, -1e-12, -1e-9, -1e-3}) {
      const double sign = k % 2 ? 1.0 : -1.0;  // and the mirror image −h
      const TrigPoly2 c{sign * (r1 + r2) * (1 + delta), -sign * r1 * std::cos(ts), -sign * r1 * std::sin(ts),
                        -sign * r2 * std::cos(2 * ts), -sign * r2 * std::sin(2 * ts)};
      const std::vector<double> got = gt::trig_roots(c);
      REQUIRE(sorted_in_range(got));
      CHECK(no_missed_sign_change(c, got));
      if (delta >= 1e-12) CHECK(got.empty());
      if (delta <= -1e-9) {  // a pair at θ* (and at θ* + π when ρ1 = 0: period π)
        REQUIRE(got.size() == (r1 == 0 ? 4u : 2u));
        // half width sqrt(2|δ|(ρ1 + ρ2)/h''(θ*)) <= sqrt(2|δ|), h'' = ρ1 + 4ρ2
        const ld w = 1.5L * std::sqrt(2 * std::abs(delta));
        for (double g : got) CHECK(std::min(cdist(g, ts), r1 == 0 ? cdist(g, ts + std::numbers::pi) : 1.0L) <= w);
      }
      const std::vector<double> sub = gt::detail::trig_roots_subdivision(c);
      if (delta >= 1e-12 || delta <= -1e-9) CHECK(sub.size() == got.size());
    }
  }
}

TEST_CASE("trig_roots: period π (c1 = c2 = 0), solved in 2θ", "[trig_roots]") {
  std::mt19937_64 rng(1357);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const ld pi = std::numbers::pi_v<ld>;
  double half[gt::kMaxTrigRoots];
  CHECK(gt::trig_roots_half_period({1.0, 1e-300, 0.0, 0.5, 0.5}, half) == -1);
  CHECK(gt::trig_roots_half_period({1.0, 0.0, -2.0, 0.5, 0.5}, half) == -1);
  CHECK(gt::trig_roots_half_period({0.0, 0.0, 0.0, 0.0, 0.0}, half) == 0);
  CHECK(gt::trig_roots_half_period({1.0, 0.0, 0.0, 0.0, 0.0}, half) == 0);
  for (int k = 0; k < 3000; ++k) {
    TrigPoly2 c{U(rng), 0.0, 0.0, U(rng), U(rng)};
    if (k % 4 == 1) c[0] = std::copysign(std::hypot(c[3], c[4]), c[0]);  // tangency (to rounding)
    if (k % 4 == 2) c[0] = std::copysign(std::hypot(c[3], c[4]) * (1 - 1e-12), c[0]);  // close pairs
    const double L1 = l1norm(c);
    const std::vector<double> got = gt::trig_roots(c);
    REQUIRE(sorted_in_range(got));
    CHECK(no_missed_sign_change(c, got, 128));
    const int n = gt::trig_roots_half_period(c, half);
    REQUIRE(n >= 0);
    // the roots in [0, π) are those of trig_roots there, the others the same plus π (1 rounding)
    std::vector<double> lower, upper;
    for (double g : got) (g < std::numbers::pi ? lower : upper).push_back(g);
    CHECK(std::vector<double>(half, half + n) == lower);
    REQUIRE(upper.size() == lower.size());
    for (size_t i = 0; i < lower.size(); ++i) CHECK(std::abs(upper[i] - (lower[i] + pi)) <= 4.5e-16L);
    // against the general method (subdivision path, which solves h in θ directly)
    if (k % 4 == 0) {
      const std::vector<double> sub = gt::detail::trig_roots_subdivision(c);
      REQUIRE(sub.size() == got.size());
      for (double s : sub) CHECK(nearest(got, s) <= 8 * kEps * L1 / std::abs(dh_ld(c, s)) + 2e-15L);
    }
  }
  // roots exactly at 0 and π: −3 sin 2θ, and 1 − cos 2θ (double roots at 0 and π)
  std::vector<double> got = gt::trig_roots({0.0, 0.0, 0.0, 0.0, -3.0});
  REQUIRE(got.size() == 4);
  CHECK(got[0] == 0.0);
  CHECK(std::abs(got[2] - pi) <= 4.5e-16L);
  got = gt::trig_roots({1.0, 0.0, 0.0, -1.0, 0.0});
  CHECK(no_missed_sign_change({1.0, 0.0, 0.0, -1.0, 0.0}, got));
  REQUIRE(got.size() == 2);
  CHECK(got[0] == 0.0);
  CHECK(std::abs(got[1] - pi) <= 4.5e-16L);
}
