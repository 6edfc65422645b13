// evaluate(q): the consistent tangent against an independent numerical Jacobian (MFront-style
// twin test), closed-form states, and the structure of the region list.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "gt/model.hpp"

using std::numbers::pi;

namespace {

gt::State random_state(std::mt19937_64& rng, bool curvature) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double a = 4e-3 * std::abs(U(rng));
  gt::State q{a * U(rng), a * U(rng), a * U(rng), a * U(rng), 0.0, 0.0};
  if (curvature) {
    q[4] = 0.4 * U(rng);  // R κ ~ 2e-3, comparable to the strains
    q[5] = 0.4 * U(rng);
  }
  return q;
}

}  // namespace

TEST_CASE("tangent equals a central-difference Jacobian (double)", "[model][tangent]") {
  std::mt19937_64 rng(7);
  // rolling_limit (default η_r = 0.1): with these curvatures k Δω exceeds the cap η_r R |f_n|
  // on part of the circle, so its rolling modes and their boundaries are in the test.
  for (const char* law : {"paper", "cohesive", "rolling_limit"}) {
    gt::ModelParams p;
    p.law = law;
    if (std::string(law) == "cohesive") p.f_c = 500.0;
    p.k_s = 300.0;  // k_s ≠ k_ns: moments jump at slip boundaries (Leibniz terms)
    p.k_ns = 900.0;
    p.chi = 0.3;
    const gt::Model model(p);
    for (int n = 0; n < 200; ++n) {
      const gt::State q = random_state(rng, n % 2 == 0);
      const auto ev = model.evaluate(q);
      const double c = gt::block_scale(ev.J, p.R);
      double smax = 0;
      for (double v : ev.s) smax = std::max(smax, std::abs(v));
      for (int j = 0; j < 6; ++j) {
        // Step 1e-8 of the strain scale (1e-3) resp. curvature scale (0.2). Central
        // differences err by the rounding of s, ~ε·|s|/h (bounded with a factor 50 for the
        // sums inside s), plus the O(h²) truncation, ~1e-10 relative and covered by 1e-6 of
        // the block scale (C, R·C, R²·C: μ and κ carry a length R).
        const double h = (j < 4 ? 1e-3 : 0.2) * 1e-8;
        gt::State qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        const auto sp = model.evaluate(qp, false), sm = model.evaluate(qm, false);
        for (int i = 0; i < 6; ++i) {
          const double fd = (sp.s[i] - sm.s[i]) / (2 * h);
          const double scale = c * (i >= 4 ? p.R : 1.0) * (j >= 4 ? p.R : 1.0);
          const double smax_i = i >= 4 ? smax * p.R : smax;
          INFO(law << " state " << n << " J[" << i << "][" << j << "] = " << ev.J[i][j] << " fd " << fd);
          CHECK(std::abs(fd - ev.J[i][j]) <= 1e-6 * scale + 50 * 2.2e-16 * smax_i / h);
        }
      }
    }
  }
}

TEST_CASE("zero strain gives the isotropic initial stress N f_initial/(2πR(1+ν0))", "[model][hard]") {
  const gt::ModelParams p;
  const gt::Model model(p);
  const auto ev = model.evaluate({0, 0, 0, 0, 0, 0});
  const double N = gt::coordination_number(p.nu0);
  const double expected = N * p.f_initial_resolved() / (2 * pi * p.R * (1 + p.nu0));
  // a sum of ~20 roundings: 1e-14 relative
  CHECK(std::abs(ev.s[0] - expected) <= 1e-14 * std::abs(expected));
  CHECK(std::abs(ev.s[3] - expected) <= 1e-14 * std::abs(expected));
  CHECK(std::abs(ev.s[1]) <= 1e-14 * std::abs(expected));
  CHECK(std::abs(ev.s[2]) <= 1e-14 * std::abs(expected));
  CHECK(ev.s[4] == 0.0);
  CHECK(ev.s[5] == 0.0);
  REQUIRE(ev.regions.size() == 1);
  CHECK(ev.regions[0].mode == gt::Mode::stick);
}

TEST_CASE("isotropic compression: all stick, σ = N f_n/(2πR(1+ν)) δ", "[model][hard]") {
  const gt::ModelParams p;
  const gt::Model model(p);
  const double e = -1e-3;
  const auto ev = model.evaluate({e, 0, 0, e, 0, 0});
  const double nu = p.nu0 + (1 + p.nu0) * 2 * e;
  const double f_n = p.f_initial_resolved() + p.k_n * 2 * p.R * e;  // Δu_n = 2Rε, Δu_t = 0
  const double expected = gt::coordination_number(nu) * f_n / (2 * pi * p.R * (1 + nu));
  CHECK(std::abs(ev.s[0] - expected) <= 1e-14 * std::abs(expected));
  CHECK(std::abs(ev.s[3] - expected) <= 1e-14 * std::abs(expected));
  REQUIRE(ev.regions.size() == 1);
  CHECK(ev.regions[0].mode == gt::Mode::stick);
}

TEST_CASE("all contacts lost: s = 0 and J = 0 exactly", "[model][hard]") {
  const gt::Model model(gt::ModelParams{});
  const auto ev = model.evaluate({0.01, 0, 0, 0.01, 0, 0});  // uniform extension ≫ g/(4π)
  for (int i = 0; i < 6; ++i) {
    CHECK(ev.s[i] == 0.0);
    for (int j = 0; j < 6; ++j) CHECK(ev.J[i][j] == 0.0);
  }
  REQUIRE(ev.regions.size() == 1);
  CHECK(ev.regions[0].mode == gt::Mode::none);
}

TEST_CASE("regions tile the circle and neighbours differ in mode", "[model][regions]") {
  std::mt19937_64 rng(11);
  const gt::Model model(gt::ModelParams{});
  for (int n = 0; n < 2000; ++n) {
    const auto ev = model.evaluate(random_state(rng, n % 2 == 1), false);
    double width = 0;
    for (size_t i = 0; i < ev.regions.size(); ++i) {
      const auto& r = ev.regions[i];
      CHECK(r.from >= 0.0);
      CHECK(r.from < 2 * pi);
      CHECK(r.to > r.from);
      width += r.to - r.from;
      if (ev.regions.size() > 1) {
        const auto& next = ev.regions[(i + 1) % ev.regions.size()];
        CHECK(next.mode != r.mode);
        CHECK(std::abs(std::fmod(r.to, 2 * pi) - next.from) <= 1e-15 * 2 * pi);
      }
    }
    CHECK(std::abs(width - 2 * pi) <= 1e-14);
  }
}
