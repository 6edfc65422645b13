// gt_verify_sweep: the long verification sweep (not part of CI). Compares the generated double
// kernels with the 113-bit reference on N seeded random states (default 10⁶) on all cores and
// prints the error distribution in ulps of the scale (‖σ‖ for σ, ‖μ‖ + R‖σ‖ for μ). Each state
// is also evaluated without the compensated path near total loss of contact
// (runtime/core/compensated.hpp), against the same reference: the double path's distribution
// side by side (its worst states printed as "double path", not counted as failures).
//   gt_verify_sweep [--law NAME] [N] [seed] [threads]
// --law: every state under that law (the draws' other parameters kept; f_c only for cohesive),
// e.g. hertz_mindlin (its referee: verification/reference_hertz.cpp); default: the draws' mix.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "runtime/core/compensated.hpp"
#include "tests/support/compare.hpp"
#include "tests/support/sampling.hpp"

int main(int argc, char** argv) {
  std::string law;
  if (argc > 2 && std::string(argv[1]) == "--law") {
    law = argv[2];
    argv += 2;
    argc -= 2;
  }
  // The state of index i (as drawn, then under --law's law).
  auto sample = [&law](std::mt19937_64& rng, long i) {
    auto s = gt::test::draw(rng, static_cast<int>(i % 6000));
    if (!law.empty()) {
      s.p.law = law;
      if (law != "cohesive") s.p.f_c = 0.0;
    }
    return s;
  };
  const long n = argc > 1 ? std::atol(argv[1]) : 1000000;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atol(argv[2])) : 2026;
  const unsigned threads = argc > 3 ? static_cast<unsigned>(std::atol(argv[3])) : std::max(1u, std::thread::hardware_concurrency());
  if (n <= 0 || threads == 0) {
    std::fprintf(stderr, "usage: gt_verify_sweep [--law NAME] [N > 0] [seed] [threads > 0]\n");
    return 2;
  }
  std::vector<double> es(n), em(n), es_double(n), em_double(n);
  std::atomic<long> next{0}, failures{0}, failures_double{0};
  auto work = [&](unsigned t) {
    std::mt19937_64 rng(seed + 7919u * t);
    for (long i; (i = next.fetch_add(1)) < n;) {
      rng.seed(seed ^ (0x9e3779b97f4a7c15ULL * static_cast<unsigned long long>(i + 1)));
      const auto s = sample(rng, i);
      const gt::Model model(s.p);
      const auto ref = gt::ref::response(gt::test::to_ref(s.p), s.q);
      const auto e = gt::test::response_error(model.evaluate(s.q, false).s, ref, s.p.R);
      es[i] = e.sigma_rel;
      em[i] = e.mu_rel;
      gt::core::g_compensation = false;  // this thread only
      const auto ed = gt::test::response_error(model.evaluate(s.q, false).s, ref, s.p.R);
      gt::core::g_compensation = true;
      es_double[i] = ed.sigma_rel;
      em_double[i] = ed.mu_rel;
      if (ed.sigma_rel > 1e-13 || ed.mu_rel > 1e-13) {
        ++failures_double;
        std::fprintf(stderr, "state %ld (%s), double path: sigma %.3g mu %.3g\n", i, s.kind, ed.sigma_rel, ed.mu_rel);
      }
      if (e.sigma_rel > 1e-13 || e.mu_rel > 1e-13) {
        ++failures;
        std::fprintf(stderr, "state %ld (%s): sigma %.3g mu %.3g\n", i, s.kind, e.sigma_rel, e.mu_rel);
      }
      if (i % 100000 == 0) std::fprintf(stderr, "  %ld / %ld\n", i, n);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work, t);
  for (auto& th : pool) th.join();
  // the worst state of each measure, reproducible from its index
  auto worst = [&](const std::vector<double>& v, const char* what) {
    const long i = std::max_element(v.begin(), v.end()) - v.begin();
    std::mt19937_64 rng;
    rng.seed(seed ^ (0x9e3779b97f4a7c15ULL * static_cast<unsigned long long>(i + 1)));
    const auto s = sample(rng, i);
    std::printf("worst %s: state %ld (%s, law %s, mu %.3g, chi %.3g) q = %.6g %.6g %.6g %.6g %.6g %.6g: %.3g\n", what, i,
                s.kind, s.p.law.c_str(), s.p.mu, s.p.chi, s.q[0], s.q[1], s.q[2], s.q[3], s.q[4], s.q[5], v[i]);
  };
  std::printf("--- double path (compensation off)\n");
  worst(es_double, "sigma");
  worst(em_double, "mu");
  gt::test::print_distribution("stress ‖Δσ‖/‖σ‖", es_double);
  gt::test::print_distribution("couple stress ‖Δμ‖/(‖μ‖+R‖σ‖)", em_double);
  std::printf("%ld of %ld states outside 1e-13 (double path)\n", failures_double.load(), n);
  std::printf("--- evaluate as shipped (compensated near total loss of contact)\n");
  worst(es, "sigma");
  worst(em, "mu");
  gt::test::print_distribution("stress ‖Δσ‖/‖σ‖", es);
  gt::test::print_distribution("couple stress ‖Δμ‖/(‖μ‖+R‖σ‖)", em);
  std::printf("%ld of %ld states outside 1e-13\n", failures.load(), n);
  return failures == 0 ? 0 : 1;
}
