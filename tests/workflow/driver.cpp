// Built by tests/test_workflow.cpp against kernels freshly generated into a temporary
// directory (namespace gt::generated_tmp): evaluates the cohesive law with them and compares
// with the multiprecision reference evaluated with the same law. Exit 0 when all agree.
#include <cstdio>
#include <random>

#include "registry.hpp"  // the temporary generated/ (first on the include path)
#include "runtime/core/model_internals.hpp"
#include "tests/support/compare.hpp"

int main() {
  const gt::LawKernels* law = nullptr;
  for (const auto& L : gt::generated_tmp::kLaws)
    if (std::string(L.name) == "cohesive") law = &L;
  if (!law) {
    std::printf("cohesive law not in the temporary registry\n");
    return 2;
  }
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> U(-1.0, 1.0), U01(0.0, 1.0);
  double worst_s = 0, worst_m = 0, worst_j = 0;
  int failures = 0;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    gt::ModelParams p;
    p.law = "cohesive";
    p.f_c = 3000.0 * U01(rng);
    p.k_s = 1500.0 * U01(rng);
    p.k_ns = 1500.0 * U01(rng);
    const double a = 6e-3 * U01(rng);
    const gt::State q{a * U(rng), a * U(rng), a * U(rng), a * U(rng), (i % 2) * a / p.R * U(rng), (i % 2) * a / p.R * U(rng)};
    const gt::Model model = gt::ModelInternals::with_kernels(p, *law);
    const auto ev = model.evaluate(q, i < 30);
    const auto ref_p = gt::test::to_ref(p);
    const auto e = gt::test::response_error(ev.s, gt::ref::response(ref_p, q), p.R);
    worst_s = std::max(worst_s, e.sigma_rel);
    worst_m = std::max(worst_m, e.mu_rel);
    bool bad = e.sigma_rel > 1e-13 || e.mu_rel > 1e-13;
    if (i < 30) {  // the tangent on the first 30 states (50-digit central differences)
      const double ej = gt::test::tangent_error(ev.J, gt::ref::tangent(ref_p, q), p.R);
      worst_j = std::max(worst_j, ej);
      bad |= ej > 1e-9;
    }
    failures += bad;
  }
  std::printf("cohesive law, freshly generated kernels vs reference on %d states: max rel err sigma %.3g mu %.3g "
              "tangent %.3g; %d failures\n", n, worst_s, worst_m, worst_j, failures);
  return failures == 0 ? 0 : 1;
}
