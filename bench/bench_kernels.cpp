// Speed against error of the stress evaluation, measured side by side in one run:
//   * the generated closed-form kernels (Model::evaluate, with and without the tangent),
//   * Gauss–Legendre quadrature in double of the same regions with the generated integrands
//     (n points per region), the obvious alternative to closed forms,
//   * the 113-bit reference (the referee; its error is the reference itself).
// Errors are measured against the 113-bit reference as ‖Δσ‖/‖σ‖ and ‖Δμ‖/(‖μ‖+R‖σ‖).
//   bench_kernels [states]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

#include <boost/math/quadrature/gauss.hpp>

#include "runtime/law_kernels.hpp"
#include "tests/support/compare.hpp"
#include "tests/support/sampling.hpp"

namespace {

using Clock = std::chrono::steady_clock;

template <int Points>
gt::Response quadrature(const gt::Model& model, const gt::State& q, const gt::Evaluation& regions) {
  const gt::LawKernels& law = gt::find_law(model.params().law);
  const gt::ContactParams cp = model.params().contact();
  const double nu = regions.nu, R = model.params().R;
  const double P = gt::coordination_number(nu) / (2 * std::numbers::pi * std::numbers::pi * R * (1 + nu));
  const auto& x = boost::math::quadrature::gauss<double, Points>::abscissa();
  const auto& w = boost::math::quadrature::gauss<double, Points>::weights();
  gt::Response s{};
  for (const auto& r : regions.regions) {
    if (r.mode == gt::Mode::none) continue;
    const double h = 0.5 * (r.to - r.from), m = 0.5 * (r.to + r.from);
    auto add = [&](double t, double weight) {
      double v[6];
      law.integrand[static_cast<int>(r.mode)](cp, q.data(), m + h * t, v);
      for (int i = 0; i < 6; ++i) s[i] += P * h * weight * v[i];
    };
    // Boost stores the non-negative half of the symmetric rule.
    for (size_t k = 0; k < x.size(); ++k) {
      if (x[k] == 0) add(0.0, w[k]);
      else {
        add(x[k], w[k]);
        add(-x[k], w[k]);
      }
    }
  }
  return s;
}

struct Row {
  explicit Row(const char* n) : name(n) {}
  const char* name;
  double seconds = 0;
  std::vector<double> es, em;
};

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[static_cast<size_t>(p * (v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 2000;
  if (n <= 0) {
    std::fprintf(stderr, "usage: bench_kernels [states > 0]\n");
    return 2;
  }
  std::mt19937_64 rng(5);
  std::vector<gt::test::Sample> samples;
  std::vector<gt::Model> models;
  for (int i = 0; i < n; ++i) {
    samples.push_back(gt::test::draw(rng, i));
    models.emplace_back(samples.back().p);
  }
  std::vector<std::array<double, 6>> ref(n);
  Row rref("reference, float128 (per state)"), rgen("generated closed form, s only"),
      rgenJ("generated closed form, s and J"), rq4("Gauss-Legendre double, 4 pts/region"),
      rq8("Gauss-Legendre double, 8 pts/region"), rq16("Gauss-Legendre double, 16 pts/region");
  auto time = [&](Row& row, auto&& f) {
    const auto t0 = Clock::now();
    for (int rep = 0; rep < 3; ++rep)
      for (int i = 0; i < n; ++i) f(i, rep == 0);
    row.seconds = std::chrono::duration<double>(Clock::now() - t0).count() / 3;
  };
  {
    const auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) ref[i] = gt::ref::response(gt::test::to_ref(samples[i].p), samples[i].q);
    rref.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  auto record = [&](Row& row, int i, const gt::Response& s) {
    const auto e = gt::test::response_error(s, ref[i], samples[i].p.R);
    row.es.push_back(e.sigma_rel);
    row.em.push_back(e.mu_rel);
  };
  volatile double sink = 0;
  for (int i = 0; i < n; ++i) sink = sink + models[i].evaluate(samples[i].q).s[0];  // warm-up
  time(rgen, [&](int i, bool rec) {
    const auto ev = models[i].evaluate(samples[i].q, false);
    sink = sink + ev.s[0];
    if (rec) record(rgen, i, ev.s);
  });
  time(rgenJ, [&](int i, bool rec) {
    const auto ev = models[i].evaluate(samples[i].q, true);
    sink = sink + ev.J[0][0];
    if (rec) record(rgenJ, i, ev.s);
  });
  // Quadrature rows reuse the regions (so their time excludes root finding: a lower bound).
  std::vector<gt::Evaluation> regions(n);
  for (int i = 0; i < n; ++i) regions[i] = models[i].evaluate(samples[i].q, false, false);
  time(rq4, [&](int i, bool rec) { const auto s = quadrature<4>(models[i], samples[i].q, regions[i]); sink = sink + s[0]; if (rec) record(rq4, i, s); });
  time(rq8, [&](int i, bool rec) { const auto s = quadrature<8>(models[i], samples[i].q, regions[i]); sink = sink + s[0]; if (rec) record(rq8, i, s); });
  time(rq16, [&](int i, bool rec) { const auto s = quadrature<16>(models[i], samples[i].q, regions[i]); sink = sink + s[0]; if (rec) record(rq16, i, s); });

  std::printf("bench_kernels: %d random states (tests/support/sampling.hpp), one core\n", n);
  std::printf("%-40s %12s %10s %12s %12s %12s %12s\n", "method", "us/state", "vs gen", "sigma max", "sigma p99",
              "mu max", "mu p99");
  for (Row* r : {&rgen, &rgenJ, &rq4, &rq8, &rq16, &rref}) {
    const double us = 1e6 * r->seconds / n;
    if (r->es.empty())
      std::printf("%-40s %12.2f %10.1f %12s %12s %12s %12s\n", r->name, us, r->seconds / rgen.seconds, "(ref)", "", "", "");
    else
      std::printf("%-40s %12.2f %10.2f %12.2e %12.2e %12.2e %12.2e\n", r->name, us, r->seconds / rgen.seconds,
                  percentile(r->es, 1.0), percentile(r->es, 0.99), percentile(r->em, 1.0), percentile(r->em, 0.99));
  }
  return 0;
}
