// Tests of the independent multiprecision reference (verification/reference.cpp, include/gt_reference.hpp).
//
// High-precision values come back from gt::ref::detail as decimal strings and are compared
// here in a 50-digit MPFR type. Every tolerance is justified next to its check. "eps" below
// means the unit roundoff of the precision under test: 1.9e-34 (quad), ~1e-50 (digits50).
#include <array>
#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "gt_reference.hpp"

namespace {

namespace bmp = boost::multiprecision;
using Mp = bmp::number<bmp::mpfr_float_backend<50>, bmp::et_off>;
using gt::ref::Law;
using gt::ref::Params;
using gt::ref::Precision;
using gt::ref::detail::Options;
using State = std::array<double, 6>;
using Jac = std::array<std::array<double, 6>, 6>;
constexpr double kPi = std::numbers::pi;

Mp mp_pi() { return boost::math::constants::pi<Mp>(); }

std::array<Mp, 6> mp6(const std::array<std::string, 6>& v) {
  std::array<Mp, 6> r;
  for (int i = 0; i < 6; ++i) r[i] = Mp(v[i]);
  return r;
}

std::array<Mp, 6> resp(const Params& p, const State& q, Precision pr, const Options& o = {}) {
  return mp6(gt::ref::detail::response_digits(p, q, pr, o));
}

// N(ν) of (3.23) in 50 digits.
Mp coordination(const Mp& nu) {
  const Mp pi = mp_pi(), s3 = sqrt(Mp(3));
  return (36 - 4 * pi * s3 - pi * pi * (1 + nu)) / (6 - pi * s3);
}

Mp mp_void_ratio(const Params& p, const State& q) {
  return Mp(p.nu0) + (1 + Mp(p.nu0)) * (Mp(q[0]) + Mp(q[3]));
}

// Largest difference between two responses, each component relative to the scale of its
// kind: max|σ| for σ_ab, R max|σ| + max|μ| for μ_a (μ = ∫ (M − R f_t) n Φ carries a factor
// of length R relative to σ).
double max_rel_diff(const std::array<Mp, 6>& a, const std::array<Mp, 6>& b, double R) {
  Mp ss = 0, sm = 0;
  for (int i = 0; i < 4; ++i) ss = std::max(ss, Mp(abs(a[i])));
  for (int i = 4; i < 6; ++i) sm = std::max(sm, Mp(abs(a[i])));
  const Mp scale_s = ss, scale_m = R * ss + sm;
  Mp worst = 0;
  for (int i = 0; i < 6; ++i) {
    const Mp scale = i < 4 ? scale_s : scale_m;
    if (scale == 0) {
      worst = std::max(worst, Mp(abs(a[i] - b[i])));
      continue;
    }
    worst = std::max(worst, Mp(abs(a[i] - b[i]) / scale));
  }
  return static_cast<double>(worst);
}

// A state with all four modes and κ ≠ 0 (default parameters): the mode pattern is not
// π-periodic.
const State kGeneral{0.006, 0.0003, -0.0002, -0.002, 0.05, -0.03};

// Deterministic pseudo-random states: strains up to the contact-loss strain scale
// |f_initial|/(2R k_n) ≈ 4e-3 and a little beyond, curvatures with R|κ| of the same order.
std::vector<State> random_states(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> e(-0.007, 0.007), k(-1.0, 1.0);
  std::vector<State> out;
  for (int i = 0; i < n; ++i) out.push_back({e(gen), e(gen), e(gen), e(gen), k(gen), k(gen)});
  return out;
}

// Roots θ in [0, 2π) of P sin 2θ + Q cos 2θ = D, i.e. ρ cos(2θ − φ) = D with ρ = hypot(P, Q),
// φ = atan2(P, Q).
std::vector<Mp> roots_2theta(const Mp& P, const Mp& Q, const Mp& D) {
  const Mp pi = mp_pi(), rho = sqrt(P * P + Q * Q);
  std::vector<Mp> r;
  if (abs(D) > rho) return r;
  const Mp phi = atan2(P, Q), a = acos(D / rho);
  for (int sg : {-1, 1})
    for (int k = 0; k < 2; ++k) {
      Mp t = (phi + sg * a) / 2 + k * pi;
      while (t < 0) t += 2 * pi;
      while (t >= 2 * pi) t -= 2 * pi;
      r.push_back(t);
    }
  return r;
}

// Distance on the circle.
Mp circ_dist(const Mp& a, const Mp& b) {
  const Mp two_pi = 2 * mp_pi();
  Mp d = abs(a - b);
  while (d > two_pi) d -= two_pi;
  return std::min(d, Mp(two_pi - d));
}

// The law of MODEL.md §4-§6 written once more, in double, and integrated by the midpoint
// rule on a fine uniform grid with pointwise classification: a brute-force cross-check that
// uses neither root finding nor regions.
std::array<double, 6> brute_force(const Params& p, const State& q, int n) {
  const double pi = kPi;
  const double nu = p.nu0 + (1 + p.nu0) * (q[0] + q[3]);
  const double N = gt::ref::coordination_number(nu);
  const double pref = N / (2 * pi) / (pi * p.R * (1 + nu));
  const double fcut = p.law == Law::cohesive ? p.f_c : 0.0;
  std::array<double, 6> s{};
  const double h = 2 * pi / n;
  for (int i = 0; i < n; ++i) {
    const double th = (i + 0.5) * h, c = std::cos(th), sn = std::sin(th);
    const double dun = 2 * p.R * (q[0] * c * c + (q[1] + q[2]) * c * sn + q[3] * sn * sn);
    const double kn = q[4] * c + q[5] * sn;
    const double dut =
        2 * p.R * ((q[3] - q[0]) * c * sn + q[2] * c * c - q[1] * sn * sn - p.R * kn);
    const double dw = 2 * p.R * kn;
    const double ft_ = p.f_initial + p.k_n * dun;
    if (!(ft_ < fcut)) continue;
    const double T = p.law == Law::cohesive ? p.mu * (p.f_c - ft_) : -p.mu * ft_;
    double fn = ft_, ftan, M;
    if (p.k_t * dut >= T) {
      ftan = T;
      M = p.k_s * dw;
    } else if (p.k_t * dut <= -T) {
      ftan = -T;
      M = p.k_s * dw;
    } else {
      ftan = p.k_t * dut;
      M = p.k_ns * dw;
    }
    const double w = h * (1 + p.chi * std::cos(2 * th));
    const double f1 = fn * c - ftan * sn, f2 = fn * sn + ftan * c;
    s[0] += f1 * c * w;
    s[1] += f1 * sn * w;
    s[2] += f2 * c * w;
    s[3] += f2 * sn * w;
    s[4] += (M - p.R * ftan) * c * w;
    s[5] += (M - p.R * ftan) * sn * w;
  }
  for (double& v : s) v *= pref;
  return s;
}

}  // namespace

TEST_CASE("reference: zero strain gives the isotropic stress N f_initial/(2πR(1+ν0)) δ_ab",
          "[reference]") {
  const Params p;
  const State q{};
  // ∫ f_initial n_a n_b Φ dθ = f_initial N/(2π) π δ_ab, so σ_ab = N f_initial/(2πR(1+ν0)) δ_ab;
  // Δu_t = 0 everywhere, so every contact sticks with f_t = 0 and M = 0: μ = 0.
  const Mp nu = Mp(p.nu0);
  const Mp expected = coordination(nu) * Mp(p.f_initial) / (2 * mp_pi() * Mp(p.R) * (1 + nu));
  // digits50: rounding of a ~200-term Gauss sum is ~1e-48 relative; the quadrature is exact
  // for this constant-times-harmonic-2 integrand. 1e-30 leaves a wide margin.
  // quad: the same sum at eps = 1.9e-34 gives ~1e-32; 1e-30 again has margin.
  for (Precision pr : {Precision::digits50, Precision::quad}) {
    const std::array<Mp, 6> s = resp(p, q, pr);
    CHECK(static_cast<double>(abs(s[0] / expected - 1)) < 1e-30);
    CHECK(static_cast<double>(abs(s[3] / expected - 1)) < 1e-30);
    CHECK(static_cast<double>(abs(s[1] / expected)) < 1e-30);
    CHECK(static_cast<double>(abs(s[2] / expected)) < 1e-30);
    CHECK(static_cast<double>(abs(s[4] / (expected * Mp(p.R)))) < 1e-30);
    CHECK(static_cast<double>(abs(s[5] / (expected * Mp(p.R)))) < 1e-30);
  }
  const std::vector<gt::ref::Region> r = gt::ref::regions(p, q);
  REQUIRE(r.size() == 1);
  CHECK(r[0].mode == "stick");
  CHECK(r[0].from == 0.0);
  CHECK(r[0].to == 2 * kPi);
}

TEST_CASE("reference: zero strain with fabric anisotropy χ", "[reference]") {
  Params p;
  p.chi = 0.3;
  // σ11 = f_initial/(πR(1+ν0)) N/(2π) ∫ c²(1 + χ cos 2θ) dθ = (...)(π + χπ/2), σ22 with −χ.
  const Mp nu = Mp(p.nu0), chi = Mp(p.chi);
  const Mp A = coordination(nu) * Mp(p.f_initial) / (2 * mp_pi() * Mp(p.R) * (1 + nu));
  const std::array<Mp, 6> s = resp(p, State{}, Precision::digits50);
  // Same rounding argument as for χ = 0: 1e-30 relative.
  CHECK(static_cast<double>(abs(s[0] / (A * (1 + chi / 2)) - 1)) < 1e-30);
  CHECK(static_cast<double>(abs(s[3] / (A * (1 - chi / 2)) - 1)) < 1e-30);
  CHECK(static_cast<double>(abs(s[1] / A)) < 1e-30);
}

TEST_CASE("reference: all contacts lost gives s = 0 exactly", "[reference]") {
  const Params p;
  // f_trial = f_initial + 2R k_n (0.01 + 0.001 sin 2θ) >= −1591.5 + 3800 > 0 for every θ.
  const State q{0.01, 0.001, 0.001, 0.01, 0.3, -0.2};
  for (Precision pr : {Precision::quad, Precision::digits50}) {
    const std::array<double, 6> s = gt::ref::response(p, q, pr);
    for (double v : s) CHECK(v == 0.0);  // no region contributes: exactly zero
    const std::vector<gt::ref::Region> r = gt::ref::regions(p, q, pr);
    REQUIRE(r.size() == 1);
    CHECK(r[0].mode == "none");
  }
}

TEST_CASE("reference: quadrature unchanged by halved panels and by a 30-node rule",
          "[reference]") {
  const Params p;
  std::vector<State> states = random_states(4, 7);
  states.push_back(kGeneral);
  for (const State& q : states) {
    // quad: default (20 nodes, panels <= π/4) vs halved panels vs 30 nodes. The quadrature
    // error bound is 1e-45 (README), so only rounding differs: sums of a few hundred terms
    // at eps = 1.9e-34 give ~1e-32. Tolerance 1e-31.
    const std::array<Mp, 6> a = resp(p, q, Precision::quad);
    CHECK(max_rel_diff(a, resp(p, q, Precision::quad, Options{128, 2, false}), p.R) < 1e-31);
    CHECK(max_rel_diff(a, resp(p, q, Precision::quad, Options{128, 1, true}), p.R) < 1e-31);
    // digits50: default 25 nodes (bound 2e-61) vs halved panels vs 30 nodes; rounding
    // ~1e-48. Tolerance 1e-46.
    const std::array<Mp, 6> b = resp(p, q, Precision::digits50);
    CHECK(max_rel_diff(b, resp(p, q, Precision::digits50, Options{128, 2, false}), p.R) <
          1e-46);
    CHECK(max_rel_diff(b, resp(p, q, Precision::digits50, Options{128, 1, true}), p.R) < 1e-46);
    // Fewer or more samples for the root bracketing change nothing either (same roots).
    CHECK(max_rel_diff(b, resp(p, q, Precision::digits50, Options{64, 1, false}), p.R) < 1e-46);
    CHECK(max_rel_diff(b, resp(p, q, Precision::digits50, Options{256, 1, false}), p.R) <
          1e-46);
    // quad against digits50: the quad result is accurate to its rounding, ~1e-32.
    CHECK(max_rel_diff(b, a, p.R) < 1e-31);
  }
}

TEST_CASE("reference: e_bφ3 f_b n_φ = −f_t pointwise", "[reference]") {
  const Params p;
  int modes_seen[4] = {0, 0, 0, 0};
  for (int i = 0; i < 97; ++i) {
    const double theta = 2 * kPi * (i + 0.37) / 97;
    const gt::ref::detail::PointDigits pt =
        gt::ref::detail::contact_point(p, kGeneral, theta, Precision::digits50);
    const Mp fn = Mp(pt.f_n), ft = Mp(pt.f_t), perm = Mp(pt.perm);
    // perm = f_1 n_2 − f_2 n_1 = (f_n c − f_t s)s − (f_n s + f_t c)c = −f_t: a cancellation
    // of terms of size |f|, so the residual is a few eps |f| (eps ~1e-50). Tolerance 1e-45.
    CHECK(static_cast<double>(abs(perm + ft)) <=
          1e-45 * static_cast<double>(abs(fn) + abs(ft) + 1));
    if (pt.mode == "none") ++modes_seen[0];
    if (pt.mode == "slide+") ++modes_seen[1];
    if (pt.mode == "slide-") ++modes_seen[2];
    if (pt.mode == "stick") ++modes_seen[3];
  }
  // the identity was exercised in every mode
  for (int m : modes_seen) CHECK(m > 0);
}

TEST_CASE("reference: cohesive law with f_c = 0 is the paper law, with f_c > 0 it is not",
          "[reference]") {
  Params paper;
  Params coh = paper;
  coh.law = Law::cohesive;
  coh.f_c = 0.0;
  std::vector<State> states = random_states(5, 11);
  states.push_back(kGeneral);
  for (const State& q : states) {
    // With f_c = 0 the capacity μ(0 − f_trial) equals −μ f_trial bit for bit: identical.
    CHECK(gt::ref::detail::response_digits(paper, q, Precision::quad) ==
          gt::ref::detail::response_digits(coh, q, Precision::quad));
    const auto ra = gt::ref::regions(paper, q), rb = gt::ref::regions(coh, q);
    REQUIRE(ra.size() == rb.size());
    for (std::size_t i = 0; i < ra.size(); ++i) {
      CHECK(ra[i].from == rb[i].from);
      CHECK(ra[i].mode == rb[i].mode);
    }
  }
  // f_c > 0 changes a generic state by far more than rounding.
  Params coh2 = coh;
  coh2.f_c = 300.0;
  CHECK(max_rel_diff(resp(paper, kGeneral, Precision::quad),
                     resp(coh2, kGeneral, Precision::quad), paper.R) > 1e-3);

  // Isotropic extension with 0 < f_trial < f_c: every contact holds in tension and sticks
  // (Δu_t = 0 < T = μ(f_c − f_n)), so σ_ab = N f_trial/(2πR(1+ν)) δ_ab; the paper law has
  // lost every contact there.
  const double e = 0.0045;  // f_trial = f_initial + 2R k_n e ≈ +208.5 N
  const State q{e, 0, 0, e, 0, 0};
  Params coh3 = coh;
  coh3.f_c = 500.0;
  const Mp nu = mp_void_ratio(coh3, q);
  const Mp f_trial = Mp(coh3.f_initial) + Mp(coh3.k_n) * 2 * Mp(coh3.R) * Mp(e);
  const Mp expected = coordination(nu) * f_trial / (2 * mp_pi() * Mp(coh3.R) * (1 + nu));
  REQUIRE(f_trial > 0);
  const std::array<Mp, 6> s = resp(coh3, q, Precision::digits50);
  // rounding as in the zero-strain test: 1e-30 relative
  CHECK(static_cast<double>(abs(s[0] / expected - 1)) < 1e-30);
  CHECK(static_cast<double>(abs(s[3] / expected - 1)) < 1e-30);
  const auto r = gt::ref::regions(coh3, q);
  REQUIRE(r.size() == 1);
  CHECK(r[0].mode == "stick");
  for (double v : gt::ref::response(paper, q)) CHECK(v == 0.0);
}

TEST_CASE("reference: curvature breaks the θ → θ+π symmetry, κ = 0 gives μ = 0", "[reference]") {
  const Params p;
  State flat = kGeneral;
  flat[4] = flat[5] = 0;
  // κ = 0: M = 0, f_t(θ+π) = f_t(θ) and n(θ+π) = −n(θ), so μ cancels to rounding; quad
  // rounding relative to R max|σ| is ~1e-32. Tolerance 1e-30.
  {
    const std::array<Mp, 6> s = resp(p, flat, Precision::quad);
    Mp smax = 0;
    for (int i = 0; i < 4; ++i) smax = std::max(smax, Mp(abs(s[i])));
    CHECK(static_cast<double>(abs(s[4]) / (Mp(p.R) * smax)) < 1e-30);
    CHECK(static_cast<double>(abs(s[5]) / (Mp(p.R) * smax)) < 1e-30);
    // and the regions repeat every π (to the root accuracy; 1e-28 rad in quad)
    const auto r = gt::ref::detail::regions_digits(p, flat, Precision::quad);
    REQUIRE(r.size() % 2 == 0);
    const std::size_t h = r.size() / 2;
    for (std::size_t i = 0; i < h; ++i) {
      CHECK(r[i].mode == r[i + h].mode);
      CHECK(static_cast<double>(circ_dist(Mp(r[i].from) + mp_pi(), Mp(r[i + h].from))) < 1e-28);
    }
  }
  // κ ≠ 0: μ is of the order of R σ, and the region pattern is not π-periodic.
  {
    const std::array<Mp, 6> s = resp(p, kGeneral, Precision::quad);
    Mp smax = 0;
    for (int i = 0; i < 4; ++i) smax = std::max(smax, Mp(abs(s[i])));
    CHECK(static_cast<double>(abs(s[4]) / (Mp(p.R) * smax)) > 1e-3);
    const auto r = gt::ref::regions(p, kGeneral);
    REQUIRE(r.size() % 2 == 0);
    const std::size_t h = r.size() / 2;
    double worst = 0;
    for (std::size_t i = 0; i < h; ++i)
      worst = std::max(worst, std::fabs(std::remainder(r[i].from + kPi - r[i + h].from,
                                                       2 * kPi)));
    CHECK(worst > 1e-3);
  }
}

TEST_CASE("reference: region boundaries of biaxial compression match the analytic roots",
          "[reference]") {
  const Params p;
  // ε11 = b > 0, ε22 = −a < 0, no shear, no curvature. In double angles (C = cos 2θ,
  // S = sin 2θ): f_trial = f_i + R k_n((b−a) + (b+a) C), k_tΔu_t = −R k_t (a+b) S, so
  //   g_c = 0:  R k_n (a+b) C = −(f_i + R k_n (b−a))
  //   g_+ = 0:  −R k_t (a+b) S + μ R k_n (a+b) C = −μ (f_i + R k_n (b−a))
  //   g_- = 0:  −R k_t (a+b) S − μ R k_n (a+b) C = +μ (f_i + R k_n (b−a))
  // each of the form P S + Q C = D. Contact is lost within ~30° of the extension axis X1.
  const double b = 0.006, a_neg = -0.002;
  const State q{b, 0, 0, a_neg, 0, 0};
  const Mp R = Mp(p.R), kn = Mp(p.k_n), kt = Mp(p.k_t), mu = Mp(p.mu), fi = Mp(p.f_initial);
  const Mp B = Mp(b), A = -Mp(a_neg);
  const Mp D0 = fi + R * kn * (B - A);
  std::vector<Mp> analytic;
  for (const auto& roots : {roots_2theta(0, R * kn * (A + B), -D0),
                            roots_2theta(-R * kt * (A + B), mu * R * kn * (A + B), -mu * D0),
                            roots_2theta(-R * kt * (A + B), -mu * R * kn * (A + B), mu * D0)})
    analytic.insert(analytic.end(), roots.begin(), roots.end());
  REQUIRE(analytic.size() == 12);

  const std::vector<std::string> expected_modes{"slide-", "stick", "slide+", "none",
                                                "slide-", "stick", "slide+", "none"};
  // digits50: simple roots with |g'| ~ |g| are located to a few eps ~1e-49; 1e-25 is the
  // required accuracy. quad: the same argument gives ~1e-33; tolerance 1e-30.
  for (auto [pr, tol] : {std::pair{Precision::digits50, 1e-25}, std::pair{Precision::quad, 1e-30}}) {
    const auto r = gt::ref::detail::regions_digits(p, q, pr);
    REQUIRE(r.size() == expected_modes.size());
    for (std::size_t i = 0; i < r.size(); ++i) {
      CHECK(r[i].mode == expected_modes[i]);
      Mp best = 10;
      for (const Mp& t : analytic) best = std::min(best, circ_dist(Mp(r[i].from), t));
      CHECK(static_cast<double>(best) < tol);
      // consecutive regions share their boundary
      const Mp next_from = Mp(r[(i + 1) % r.size()].from) + (i + 1 == r.size() ? Mp(2 * mp_pi()) : Mp(0));
      CHECK(static_cast<double>(abs(Mp(r[i].to) - next_from)) < tol);
    }
    // the no-contact region around θ = 0 straddles it
    CHECK(Mp(r.back().to) > 2 * mp_pi());
    // contact loss at cos²θ = (a − f_i/(2R k_n))/(a+b), the first root of g_c (≈ 30.3°)
    const Mp c2 = (A - fi / (2 * R * kn)) / (A + B);
    CHECK(static_cast<double>(abs(Mp(r.back().to) - 2 * mp_pi() - acos(sqrt(c2)))) < tol);
  }
  // the double API reports the same
  const auto rd = gt::ref::regions(p, q);
  REQUIRE(rd.size() == 8);
  CHECK(rd.back().to > 2 * kPi);
  CHECK(rd.front().from > 0.5);
}

TEST_CASE("reference: two roots 1.6e-13 rad apart (far closer than the sampling) are found",
          "[reference]") {
  // f_trial = f_i + K (ē + Δ cos 2θ + B sin 2θ), K = 2R k_n = 1024, with the maximum over θ
  // exceeding 0 by only 4e-27 K: contact is lost on a sliver of width 1.6e-13 around
  // θ0 = atan2(B, Δ)/2 ≈ 0.4636 (between the sampling points 2π i/128) and around θ0 + π.
  // The sampled g_c is negative at every sample; only the extremum search finds the sliver.
  Params p;
  p.R = 0.5;
  p.k_n = 1024;
  p.k_t = 1024;
  p.f_initial = -0.5;
  const State q{3.0 / 8 / 1024, 0.25 / 1024, 0.25 / 1024, 2e-26 / 1024, 0, 0};
  const Mp K = 2 * Mp(p.R) * Mp(p.k_n), f = Mp(p.f_initial);
  const Mp eb = (Mp(q[0]) + Mp(q[3])) / 2, Dl = (Mp(q[0]) - Mp(q[3])) / 2,
           Bs = (Mp(q[1]) + Mp(q[2])) / 2;
  const Mp rho = sqrt(Dl * Dl + Bs * Bs), phi = atan2(Bs, Dl);
  const Mp half = acos(-(f / K + eb) / rho) / 2;  // half-width of the sliver
  REQUIRE(static_cast<double>(2 * half) > 1e-13);
  REQUIRE(static_cast<double>(2 * half) < 2e-13);
  // digits50: near a double root the root error is eps |g|/|g'| with |g'| ~ 1e-13 |g|, i.e.
  // ~1e-37; required 1e-25. quad: ~2e-34/1e-13 ~ 1e-21; tolerance 1e-20.
  for (auto [pr, tol] : {std::pair{Precision::digits50, 1e-25}, std::pair{Precision::quad, 1e-20}}) {
    const auto r = gt::ref::detail::regions_digits(p, q, pr);
    std::vector<std::size_t> gaps;
    for (std::size_t i = 0; i < r.size(); ++i)
      if (r[i].mode == "none") gaps.push_back(i);
    REQUIRE(gaps.size() == 2);
    for (int k = 0; k < 2; ++k) {
      const auto& g = r[gaps[k]];
      const Mp centre = phi / 2 + k * mp_pi();
      CHECK(static_cast<double>(abs(Mp(g.from) - (centre - half))) < tol);
      CHECK(static_cast<double>(abs(Mp(g.to) - (centre + half))) < tol);
      // sliding on both sides: slide+ before, slide- after (Δu_t changes sign at θ0)
      CHECK(r[(gaps[k] + r.size() - 1) % r.size()].mode == "slide+");
      CHECK(r[(gaps[k] + 1) % r.size()].mode == "slide-");
    }
  }
}

TEST_CASE("reference: an exact tangency (double root) is harmless and s is continuous",
          "[reference]") {
  // The state of the previous test with ε22 = 0 makes the maximum of f_trial exactly 0, a
  // double root of g_c (and there Δu_t = 0 as well, so g_+ and g_- vanish at the same θ).
  // Nearby states ε22 = ±h open or close the sliver.
  Params p;
  p.R = 0.5;
  p.k_n = 1024;
  p.k_t = 1024;
  p.f_initial = -0.5;
  const double h = 2e-26 / 1024;
  State q0{3.0 / 8 / 1024, 0.25 / 1024, 0.25 / 1024, 0.0, 0, 0}, qp = q0, qm = q0;
  qp[3] = h;
  qm[3] = -h;
  for (Precision pr : {Precision::digits50, Precision::quad}) {
    const auto s0 = resp(p, q0, pr), sp = resp(p, qp, pr), sm = resp(p, qm, pr);
    std::array<Mp, 6> mid;
    for (int i = 0; i < 6; ++i) mid[i] = (sp[i] + sm[i]) / 2;
    // s is linear in ε22 across the tangency to within the sliver's contribution, which is
    // ~ width³ ~ 1e-39 (forces vanish at its edges), far below quad rounding: the
    // midpoint of s(±h) equals s(0) to rounding (~1e-32 in quad). Tolerance 1e-30.
    CHECK(max_rel_diff(s0, mid, p.R) < 1e-30);
    // the double API never reports an empty region, and neighbours differ
    const auto r = gt::ref::regions(p, q0, pr);
    for (std::size_t i = 0; i < r.size(); ++i) {
      CHECK(r[i].to > r[i].from);
      CHECK(r[i].mode != r[(i + 1) % r.size()].mode);
    }
  }
}

TEST_CASE("reference: regions partition the circle and agree with the pointwise law",
          "[reference]") {
  const Params p;
  std::vector<State> states = random_states(40, 3);
  states.push_back(kGeneral);
  for (const State& q : states) {
    const auto r = gt::ref::regions(p, q);
    REQUIRE(!r.empty());
    double total = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      CHECK(r[i].from >= 0.0);
      CHECK(r[i].from < 2 * kPi);
      CHECK(r[i].to > r[i].from);
      if (i + 1 < r.size()) {
        CHECK(r[i + 1].from > r[i].from);
        CHECK(r[i].to == r[i + 1].from);  // same Real boundary converted to double
      }
      if (r.size() > 1) CHECK(r[i].mode != r[(i + 1) % r.size()].mode);
      total += r[i].to - r[i].from;
      // the law at the region's midpoint gives the region's mode (regions wider than 1e-9)
      if (r[i].to - r[i].from > 1e-9) {
        const auto pt = gt::ref::detail::contact_point(p, q, 0.5 * (r[i].from + r[i].to),
                                                       Precision::quad);
        CHECK(pt.mode == r[i].mode);
      }
    }
    // the widths add up to 2π up to double rounding of the boundaries (1e-15 each)
    CHECK(std::fabs(total - 2 * kPi) < 1e-13);
  }
}

TEST_CASE("reference: agrees with a brute-force midpoint rule on 2^18 points", "[reference]") {
  // The midpoint rule with pointwise classification has an error of at most |jump| h/2 per
  // discontinuity of the integrand (M jumps at every slip and contact boundary, f_n jumps
  // from f_c to 0 at a cohesive contact boundary) and O(h²) per kink (f_t at a slip
  // boundary, f_n at a paper-law contact boundary), with h = 2π/2^18 = 2.4e-5. Measured
  // (relative to the scales of max_rel_diff): σ <= 6e-11 for the paper law (kinks only),
  // σ <= 5.4e-7 for the cohesive law and μ <= 2.3e-6 (jumps). Tolerances: 1e-9, 1e-5, 2e-5.
  const int n = 1 << 18;
  Params coh;
  coh.law = Law::cohesive;
  coh.f_c = 200.0;
  std::vector<std::pair<Params, State>> cases;
  for (const State& q : random_states(6, 5)) cases.push_back({Params{}, q});
  cases.push_back({Params{}, kGeneral});
  cases.push_back({coh, kGeneral});
  for (const State& q : random_states(3, 9)) cases.push_back({coh, q});
  for (const auto& [p, q] : cases) {
    const std::array<double, 6> a = gt::ref::response(p, q), bf = brute_force(p, q, n);
    double ss = 0, sm = 0;
    for (int i = 0; i < 4; ++i) ss = std::max(ss, std::fabs(a[i]));
    for (int i = 4; i < 6; ++i) sm = std::max(sm, std::fabs(a[i]));
    if (ss == 0) continue;
    const double tol_s = p.law == Law::paper ? 1e-9 : 1e-5;
    for (int i = 0; i < 4; ++i) CHECK(std::fabs(a[i] - bf[i]) < tol_s * ss);
    for (int i = 4; i < 6; ++i) CHECK(std::fabs(a[i] - bf[i]) < 2e-5 * (p.R * ss + sm));
  }
}

TEST_CASE("reference: void ratio outside the range of (3.23) is refused", "[reference]") {
  const Params p;
  const State loose{0.2, 0, 0, 0.2, 0, 0};       // ν = 0.25 + 1.25·0.4 = 0.75 > 0.4417
  const State dense{-0.07, 0, 0, -0.07, 0, 0};   // ν = 0.25 − 0.175 = 0.075 < 0.1027
  for (const State& q : {loose, dense}) {
    CHECK_THROWS_AS(gt::ref::response(p, q), std::domain_error);
    CHECK_THROWS_AS(gt::ref::response(p, q, Precision::digits50), std::domain_error);
    CHECK_THROWS_AS(gt::ref::tangent(p, q), std::domain_error);
    CHECK_THROWS_AS(gt::ref::regions(p, q), std::domain_error);
  }
  Params bad;
  bad.R = -1;
  CHECK_THROWS_AS(gt::ref::response(bad, State{}), std::invalid_argument);
  CHECK_NOTHROW(gt::ref::response(p, State{0.05, 0, 0, 0.05, 0, 0}));  // ν = 0.375: valid
}

TEST_CASE("reference: tangent at the isotropic state matches a hand derivation",
          "[reference]") {
  Params p;
  p.k_t = 2e7;  // k_t ≠ k_n so that the (k_n − k_t) entries are not trivially zero
  const State q{};
  const Jac J = gt::ref::tangent(p, q);
  // At q = 0 every contact sticks (Δu_t = 0 < μ|f_i|) and stays so under small changes.
  // σ_ab = A(ν) ∫ f_a n_b dθ with A = N(ν)/(2π² R (1+ν)); ν depends on ε11 + ε22 only,
  // dA/dν = A (N'/N − 1/(1+ν)), N' = −π²/(6 − π√3), dν/dε11 = dν/dε22 = 1 + ν0.
  // With ∫c⁴ = ∫s⁴ = 3π/4, ∫c²s² = π/4:
  //   ∂σ11/∂ε11 = A 2R π (3k_n + k_t)/4 + (1+ν0) A' f_i π
  //   ∂σ11/∂ε22 = A 2R π (k_n − k_t)/4  + (1+ν0) A' f_i π
  //   ∂σ12/∂ε12 = A 2R π (k_n + 3k_t)/4,  ∂σ12/∂ε21 = A 2R π (k_n − k_t)/4
  //   ∂μ1/∂κ1 = ∂μ2/∂κ2 = A 2R π (k_ns + R² k_t)   (M − R f_t with Δu_t ∋ −2R² κ·n)
  const Mp pi = mp_pi(), nu0 = Mp(p.nu0), R = Mp(p.R), kn = Mp(p.k_n), kt = Mp(p.k_t);
  const Mp N = coordination(nu0), Np = -pi * pi / (6 - pi * sqrt(Mp(3)));
  const Mp A = N / (2 * pi * pi * R * (1 + nu0));
  const Mp Ap = A * (Np / N - 1 / (1 + nu0));
  const Mp vr = (1 + nu0) * Ap * Mp(p.f_initial) * pi;
  const Mp e00 = A * 2 * R * pi * (3 * kn + kt) / 4 + vr;
  const Mp e03 = A * 2 * R * pi * (kn - kt) / 4 + vr;
  const Mp e11 = A * 2 * R * pi * (kn + 3 * kt) / 4;
  const Mp e12 = A * 2 * R * pi * (kn - kt) / 4;
  const Mp e44 = A * 2 * R * pi * (Mp(p.k_ns) + R * R * kt);
  // J is a 50-digit central difference (error < 1e-24 relative, README) rounded to double:
  // 1e-14 relative covers the double rounding with margin.
  auto rel = [](double x, const Mp& e) { return static_cast<double>(abs(Mp(x) / e - 1)); };
  CHECK(rel(J[0][0], e00) < 1e-14);
  CHECK(rel(J[0][3], e03) < 1e-14);
  CHECK(rel(J[3][3], e00) < 1e-14);
  CHECK(rel(J[3][0], e03) < 1e-14);
  CHECK(rel(J[1][1], e11) < 1e-14);
  CHECK(rel(J[2][2], e11) < 1e-14);
  CHECK(rel(J[1][2], e12) < 1e-14);
  CHECK(rel(J[2][1], e12) < 1e-14);
  CHECK(rel(J[4][4], e44) < 1e-14);
  CHECK(rel(J[5][5], e44) < 1e-14);
  // Entries that vanish by symmetry: σ–κ and μ–ε couplings, μ1–κ2, σ11–ε12 etc. They are
  // differences of equal 50-digit numbers, ~1e-48/1e-18 = 1e-30 of the scale; 1e-20.
  const double sc = std::fabs(J[0][0]), mc = std::fabs(J[4][4]);
  for (int i = 0; i < 4; ++i)
    for (int j = 4; j < 6; ++j) {
      CHECK(std::fabs(J[i][j]) * p.R < 1e-20 * sc);
      CHECK(std::fabs(J[j][i]) < 1e-20 * mc / p.R);
    }
  CHECK(std::fabs(J[4][5]) < 1e-20 * mc);
  CHECK(std::fabs(J[0][1]) < 1e-20 * sc);
  CHECK(std::fabs(J[0][2]) < 1e-20 * sc);
  CHECK(std::fabs(J[1][0]) < 1e-20 * sc);
}

TEST_CASE("reference: tangent in quad and in 50 digits agree, the step is in the flat range",
          "[reference]") {
  const Params p;
  std::vector<State> states{kGeneral};
  for (const State& q : random_states(2, 21)) states.push_back(q);
  for (const State& q : states) {
    const Jac J50 = gt::ref::tangent(p, q);
    // quad central differences with step 1e-12: truncation (h/δ)²/6 ~ 1e-19 for the strain
    // scale δ ~ 1e-3, rounding eps|s|/(h|J|) ~ 2e-34·1e-3/1e-12 ~ 2e-25.
    const Jac Jq = gt::ref::detail::tangent(p, q, Precision::quad, 1e-12);
    // 50 digits with a 1000 times larger step: truncation (1e-15/δ)² ~ 1e-24.
    const Jac Jb = gt::ref::detail::tangent(p, q, Precision::digits50, 1e-15);
    for (int i = 0; i < 6; ++i) {
      // scale per row and per kind of column (strain columns, curvature columns)
      double se = 0, sk = 0;
      for (int j = 0; j < 4; ++j) se = std::max(se, std::fabs(J50[i][j]));
      for (int j = 4; j < 6; ++j) sk = std::max(sk, std::fabs(J50[i][j]));
      for (int j = 0; j < 6; ++j) {
        const double scale = j < 4 ? se : sk;
        // both errors are far below the double rounding of J (1.1e-16): 1e-13 of the scale
        CHECK(std::fabs(Jq[i][j] - J50[i][j]) <= 1e-13 * scale);
        CHECK(std::fabs(Jb[i][j] - J50[i][j]) <= 1e-13 * scale);
      }
    }
  }
}

TEST_CASE("reference: concurrent calls give identical results", "[reference]") {
  const Params p;
  std::vector<State> states = random_states(6, 13);
  states.push_back(kGeneral);
  std::vector<std::array<double, 6>> seq_q, seq_m;
  for (const State& q : states) {
    seq_q.push_back(gt::ref::response(p, q, Precision::quad));
    seq_m.push_back(gt::ref::response(p, q, Precision::digits50));
  }
  std::vector<std::array<double, 6>> par_q(states.size()), par_m(states.size());
  // MPFR keeps small per-thread caches (a few hundred bytes); a thread that used the
  // 50-digit precision releases them with mpfr_free_cache() before it ends.
  std::thread t1([&] {
    for (std::size_t i = 0; i < states.size(); ++i)
      par_q[i] = gt::ref::response(p, states[i], Precision::quad);
    mpfr_free_cache();
  });
  std::thread t2([&] {
    for (std::size_t i = 0; i < states.size(); ++i)
      par_m[i] = gt::ref::response(p, states[i], Precision::digits50);
    mpfr_free_cache();
  });
  t1.join();
  t2.join();
  for (std::size_t i = 0; i < states.size(); ++i) {
    CHECK(par_q[i] == seq_q[i]);
    CHECK(par_m[i] == seq_m[i]);
  }
}

TEST_CASE("reference: timing (not run by default)", "[.][timing]") {
  const Params p;
  const std::vector<State> states = random_states(200, 17);
  using clock = std::chrono::steady_clock;
  auto ms = [](clock::time_point a, clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  double sink = 0;
  auto t0 = clock::now();
  for (const State& q : states) sink += gt::ref::response(p, q, Precision::quad)[0];
  auto t1 = clock::now();
  for (int i = 0; i < 50; ++i) sink += gt::ref::response(p, states[i], Precision::digits50)[0];
  auto t2 = clock::now();
  for (int i = 0; i < 10; ++i) sink += gt::ref::tangent(p, states[i])[0][0];
  auto t3 = clock::now();
  std::cout << "gt::ref timing: response(quad) " << ms(t0, t1) / 200 << " ms, response(digits50) "
            << ms(t1, t2) / 50 << " ms, tangent " << ms(t2, t3) / 10 << " ms per call (" << sink
            << ")\n";
  SUCCEED();
}
