// Acceptance of the generated double kernels against the independent multiprecision
// reference, on seeded random states: ‖Δσ‖ ≤ 1e-13‖σ‖, ‖Δμ‖ ≤ 1e-13(‖μ‖ + R‖σ‖), and every
// block of J within 1e-9 of its scale. The 10⁶-state sweep is `gt_verify_sweep`, not CI.
#include <catch2/catch.hpp>

#include <random>

#include "support/compare.hpp"
#include "support/sampling.hpp"

using gt::test::draw;
using gt::test::Sample;

namespace {

void response_batch(unsigned seed, int count) {
  std::mt19937_64 rng(seed);
  std::vector<double> es, em;
  double worst_s = 0, worst_m = 0;
  for (int n = 0; n < count; ++n) {
    const Sample s = draw(rng, n);
    const gt::Model model(s.p);
    const auto got = model.evaluate(s.q, false);
    const auto ref = gt::ref::response(gt::test::to_ref(s.p), s.q);
    const auto e = gt::test::response_error(got.s, ref, s.p.R);
    es.push_back(e.sigma_rel);
    em.push_back(e.mu_rel);
    worst_s = std::max(worst_s, e.sigma_rel);
    worst_m = std::max(worst_m, e.mu_rel);
    INFO("state " << n << " (" << s.kind << ") q = " << s.q[0] << ", " << s.q[1] << ", " << s.q[2] << ", "
                  << s.q[3] << ", " << s.q[4] << ", " << s.q[5] << " law " << s.p.law);
    CHECK(e.sigma_rel <= 1e-13);
    CHECK(e.mu_rel <= 1e-13);
  }
  gt::test::print_distribution("stress ‖Δσ‖/‖σ‖ seed " + std::to_string(seed), es);
  gt::test::print_distribution("couple stress ‖Δμ‖/(‖μ‖+R‖σ‖) seed " + std::to_string(seed), em);
}

void tangent_batch(unsigned seed, int count) {
  std::mt19937_64 rng(seed);
  std::vector<double> ej;
  for (int n = 0; n < count; ++n) {
    const Sample s = draw(rng, n);
    const gt::Model model(s.p);
    const auto got = model.evaluate(s.q);
    const auto ref = gt::ref::tangent(gt::test::to_ref(s.p), s.q);
    const double e = gt::test::tangent_error(got.J, ref, s.p.R);
    ej.push_back(e);
    INFO("state " << n << " (" << s.kind << ") q = " << s.q[0] << ", " << s.q[1] << ", " << s.q[2] << ", "
                  << s.q[3] << ", " << s.q[4] << ", " << s.q[5] << " law " << s.p.law);
    CHECK(e <= 1e-9);
  }
  gt::test::print_distribution("tangent block error seed " + std::to_string(seed), ej);
}

}  // namespace

// 4 × 2,500 = 10,000 states, split so that ctest runs them on both cores.
TEST_CASE("generated kernels match the reference on 2,500 random states (batch 1)", "[acceptance]") { response_batch(1, 2500); }
TEST_CASE("generated kernels match the reference on 2,500 random states (batch 2)", "[acceptance]") { response_batch(2, 2500); }
TEST_CASE("generated kernels match the reference on 2,500 random states (batch 3)", "[acceptance]") { response_batch(3, 2500); }
TEST_CASE("generated kernels match the reference on 2,500 random states (batch 4)", "[acceptance]") { response_batch(4, 2500); }
// 2 × 250 = 500 states for the tangent (50-digit central differences are the costly part).
TEST_CASE("generated tangent matches 50-digit central differences (batch 1)", "[acceptance][tangent]") { tangent_batch(11, 250); }
TEST_CASE("generated tangent matches 50-digit central differences (batch 2)", "[acceptance][tangent]") { tangent_batch(12, 250); }
