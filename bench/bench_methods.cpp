// Speed against error of every evaluation method (runtime/methods/quadrature.hpp), side by side in one
// run on one fixed, seeded state set, against the 50-digit referee of verification/:
//   closed form (automatic variant and general only), adaptive Gauss–Kronrod and tanh–sinh on
//   the contact regions at tolerances 1e-4 … 1e-14, fixed direction sums N = 36 … 36,000, and
//   the multiprecision referee itself.
// Per method and setting: time per state (median of the repetitions, and their min–max), the
// σ error max and p99 (‖Δσ‖/‖σ‖), the μ error max (‖Δμ‖/(‖μ‖ + R‖σ‖)), and for s + J the
// worst tangent block error (tests/support/compare.hpp) on the first --j-states states.
// Writes a CSV (--csv) and prints the ratios of the issue, measured in this run.
// --png FILE draws the log–log plot of that CSV (one curve per method; verification/reports/performance_report.py).
//   bench_methods [--states N] [--reps R] [--j-states M] [--csv FILE [--png FILE]] [--quick]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "runtime/methods/evaluate_method.hpp"
#include "tests/support/compare.hpp"
#include "tests/support/sampling.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Row {
  std::string method, setting, family;  // family: the method's curve in the plot
  bool tangent = false;
  double us_median = 0, us_min = 0, us_max = 0;
  double sigma_max = 0, sigma_p99 = 0, mu_max = 0, J_max = NAN;
  long calls = 0;  // integrand calls per state (mean)
  int states = 0;  // states measured (a slow setting's s + J runs on the first --j-states only)
  int unconverged = 0;
};

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * (v.size() - 1))];
}

struct Setup {
  std::vector<gt::test::Sample> samples;
  std::vector<gt::Model> models;
  std::vector<std::array<double, 6>> ref_s;
  std::vector<std::array<std::array<double, 6>, 6>> ref_J;
};

// Times `spec` over the states `idx` (reps repetitions), and measures its errors.
Row measure(const Setup& S, const std::vector<int>& idx, const gt::MethodSpec& spec, bool tangent, int reps,
            const std::string& family) {
  Row row;
  row.method = spec.name();
  row.family = family;
  row.tangent = tangent;
  const auto colon = row.method.find(':');
  row.setting = colon == std::string::npos ? "" : row.method.substr(colon + 1);
  std::vector<double> per_state_us;
  std::vector<gt::MethodResult> results(S.samples.size());
  volatile double sink = 0;
  const auto w0 = Clock::now();
  for (int i : idx) sink = sink + gt::evaluate_method(S.models[i], S.samples[i].q, spec, tangent).s[0];  // warm-up
  if (std::chrono::duration<double>(Clock::now() - w0).count() > 3.0) reps = 1;  // a very slow setting: once
  for (int rep = 0; rep < reps; ++rep) {
    const auto t0 = Clock::now();
    for (int i : idx) {
      results[i] = gt::evaluate_method(S.models[i], S.samples[i].q, spec, tangent);
      sink = sink + results[i].s[0];
    }
    per_state_us.push_back(1e6 * std::chrono::duration<double>(Clock::now() - t0).count() / idx.size());
  }
  row.us_median = quantile(per_state_us, 0.5);
  row.us_min = *std::min_element(per_state_us.begin(), per_state_us.end());
  row.us_max = *std::max_element(per_state_us.begin(), per_state_us.end());
  std::vector<double> es, em, ej;
  long calls = 0;
  for (int i : idx) {
    const auto e = gt::test::response_error(results[i].s, S.ref_s[i], S.samples[i].p.R);
    es.push_back(e.sigma_rel);
    em.push_back(e.mu_rel);
    calls += results[i].integrand_calls;
    row.unconverged += results[i].converged ? 0 : 1;
    if (tangent && static_cast<size_t>(i) < S.ref_J.size())
      ej.push_back(gt::test::tangent_error(results[i].J, S.ref_J[i], S.samples[i].p.R));
  }
  row.sigma_max = quantile(es, 1.0);
  row.sigma_p99 = quantile(es, 0.99);
  row.mu_max = quantile(em, 1.0);
  if (!ej.empty()) row.J_max = quantile(ej, 1.0);
  row.calls = calls / static_cast<long>(idx.size());
  row.states = static_cast<int>(idx.size());
  return row;
}

void print_row(const Row& r) {
  std::printf("%-26s %-5s %10.3f %10.3f %10.3f %10.2e %10.2e %10.2e %10.2e %9ld %4d %6d\n", r.method.c_str(),
              r.tangent ? "s+J" : "s", r.us_median, r.us_min, r.us_max, r.sigma_max, r.sigma_p99, r.mu_max, r.J_max,
              r.calls, r.unconverged, r.states);
  std::fflush(stdout);
}

// The fastest row of the quadrature families (not closed form, not the referee) whose σ error
// (max over the set) is at most `target`, for s alone or s + J.
const Row* fastest_reaching(const std::vector<Row>& rows, double target, bool tangent) {
  const Row* best = nullptr;
  for (const Row& r : rows) {
    if (r.tangent != tangent || r.family.rfind("closed-form", 0) == 0 || r.family == "multiprecision") continue;
    if (!(r.sigma_max <= target)) continue;
    if (!best || r.us_median < best->us_median) best = &r;
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  int n = 400, reps = 5, j_states = 40;
  std::string csv, png;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* what) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_methods: %s needs a value\n", what);
        std::exit(2);
      }
      return std::string(argv[++i]);
    };
    if (a == "--states") n = std::atoi(value("--states").c_str());
    else if (a == "--reps") reps = std::atoi(value("--reps").c_str());
    else if (a == "--j-states") j_states = std::atoi(value("--j-states").c_str());
    else if (a == "--csv") csv = value("--csv");
    else if (a == "--png") png = value("--png");
    else if (a == "--quick") n = 60, reps = 3, j_states = 10;
    else {
      std::fprintf(stderr, "usage: bench_methods [--states N>0] [--reps R>0] [--j-states M>=0] [--csv FILE [--png FILE]] [--quick]\n");
      return 2;
    }
  }
  if (n <= 0 || reps <= 0 || j_states < 0) {
    std::fprintf(stderr, "bench_methods: --states = %d and --reps = %d must be > 0, --j-states = %d >= 0\n", n, reps,
                 j_states);
    return 2;
  }
  if (!png.empty() && csv.empty()) {
    std::fprintf(stderr, "bench_methods: --png needs --csv (the plot is drawn from the CSV)\n");
    return 2;
  }
  j_states = std::min(j_states, n);

  Setup S;
  std::mt19937_64 rng(11);  // the fixed state set: six families of tests/support/sampling.hpp
  for (int i = 0; i < n; ++i) {
    S.samples.push_back(gt::test::draw(rng, i));
    S.models.emplace_back(S.samples.back().p);
  }
  std::vector<int> all(n), kappa0;
  for (int i = 0; i < n; ++i) {
    all[i] = i;
    const auto& s = S.samples[i];
    if (s.q[4] == 0 && s.q[5] == 0 && s.p.chi == 0) kappa0.push_back(i);
  }
  // The referee: 50-digit response on every state, 50-digit central-difference J on the first
  // j_states; its own cost is measured here too.
  const gt::MethodSpec mp = gt::MethodSpec::parse("multiprecision");
  double ref_s_us = 0, ref_J_us = 0;
  {
    auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) S.ref_s.push_back(gt::evaluate_method(S.models[i], S.samples[i].q, mp, false).s);
    ref_s_us = 1e6 * std::chrono::duration<double>(Clock::now() - t0).count() / n;
    t0 = Clock::now();
    for (int i = 0; i < j_states; ++i) S.ref_J.push_back(gt::evaluate_method(S.models[i], S.samples[i].q, mp, true).J);
    ref_J_us = j_states ? 1e6 * std::chrono::duration<double>(Clock::now() - t0).count() / j_states : NAN;
  }

  std::printf("bench_methods: %d seeded states (%zu with kappa = 0, chi = 0), %d repetitions, one core\n", n,
              kappa0.size(), reps);
  std::printf("referee: 50-digit reference, s %.0f us/state, s+J %.0f us/state (J on %d states)\n", ref_s_us,
              ref_J_us, j_states);
  std::printf("%-26s %-5s %10s %10s %10s %10s %10s %10s %10s %9s %4s %6s\n", "method", "what", "us median", "us min",
              "us max", "sigma max", "sigma p99", "mu max", "J max", "calls", "nc", "states");
  std::printf("(nc: states whose adaptive rule reported an error above 10x its tolerance; calls: integrand calls per state)\n");
  std::vector<Row> rows;
  auto run = [&](const std::string& text, const std::string& family, bool with_J, int r) {
    const gt::MethodSpec spec = gt::MethodSpec::parse(text);
    rows.push_back(measure(S, all, spec, false, r, family));
    print_row(rows.back());
    if (!with_J) return;
    // s + J costs ~13 evaluations of s for the quadratures: a setting that would take more than
    // ~30 s runs once, on the states that have a reference J.
    const double estimate_s = 13e-6 * rows.back().us_median * n * (r + 1);
    if (estimate_s > 30 && j_states > 0) {
      const std::vector<int> first(all.begin(), all.begin() + j_states);
      rows.push_back(measure(S, first, spec, true, 1, family));
    } else {
      rows.push_back(measure(S, all, spec, true, r, family));
    }
    print_row(rows.back());
  };
  run("closed-form", "closed-form", true, reps);
  run("closed-form-general", "closed-form-general", true, reps);
  for (const char* tol : {"1e-4", "1e-6", "1e-8", "1e-10", "1e-12", "1e-14"})
    run(std::string("gauss-kronrod:") + tol, "gauss-kronrod", true, reps);
  for (const char* tol : {"1e-4", "1e-6", "1e-8", "1e-10", "1e-12", "1e-14"})
    run(std::string("tanh-sinh:") + tol, "tanh-sinh", true, reps);
  for (const char* N : {"36", "360", "3600", "36000"})
    run(std::string("fixed:") + N, "fixed", true, std::atoi(N) >= 36000 ? 1 : reps);
  {
    Row r;
    r.method = r.family = "multiprecision";
    r.states = n;
    r.us_median = r.us_min = r.us_max = ref_s_us;
    rows.push_back(r);
    print_row(r);
    r.tangent = true;
    r.us_median = r.us_min = r.us_max = ref_J_us;
    r.J_max = 0;
    r.states = j_states;
    rows.push_back(r);
    print_row(r);
  }

  // κ = 0, χ = 0 states: the reduced variant against the general kernels, same states.
  if (!kappa0.empty()) {
    std::printf("\nkappa = 0, chi = 0 states only (%zu):\n", kappa0.size());
    for (bool tangent : {false, true}) {
      const Row red = measure(S, kappa0, gt::MethodSpec::parse("closed-form"), tangent, reps, "closed-form");
      const Row gen = measure(S, kappa0, gt::MethodSpec::parse("closed-form-general"), tangent, reps, "closed-form-general");
      print_row(red);
      print_row(gen);
      std::printf("  %s: kappa = 0 variant %.2fx faster than the general kernels (median of %d; min-max %.2f-%.2f)\n",
                  tangent ? "s+J" : "s", gen.us_median / red.us_median, reps, gen.us_min / red.us_max,
                  gen.us_max / red.us_min);
    }
  }

  // The ratios of the issue.
  std::printf("\nratios (medians, this run):\n");
  for (bool tangent : {false, true}) {
    const Row* cf = nullptr;
    for (const Row& r : rows)
      if (r.family == "closed-form" && r.tangent == tangent) cf = &r;
    const char* what = tangent ? "s+J" : "s  ";
    const Row* same = fastest_reaching(rows, cf->sigma_max, tangent);
    if (same)
      std::printf("  %s closed form (%.3f us, sigma err %.1e) vs fastest quadrature reaching its error, %s (%.3f us): %.1fx\n",
                  what, cf->us_median, cf->sigma_max, same->method.c_str(), same->us_median, same->us_median / cf->us_median);
    else
      std::printf("  %s closed form (%.3f us, sigma err %.1e): no quadrature setting reaches its error\n", what,
                  cf->us_median, cf->sigma_max);
    for (double target : {1e-10, 1e-12}) {
      const Row* q = fastest_reaching(rows, target, tangent);
      if (q)
        std::printf("  %s closed form vs fastest quadrature reaching %.0e, %s (%.3f us, err %.1e): %.1fx\n", what, target,
                    q->method.c_str(), q->us_median, q->sigma_max, q->us_median / cf->us_median);
      else
        std::printf("  %s no quadrature setting reaches %.0e\n", what, target);
    }
  }

  {
    // For s + J the quadratures' J comes from differences of s, so its error has a floor far above
    // the closed form's: report the best J any quadrature setting reached, and at what cost.
    const Row *cf = nullptr, *bestJ = nullptr;
    for (const Row& r : rows) {
      if (!r.tangent) continue;
      if (r.family == "closed-form") cf = &r;
      else if (r.family != "multiprecision" && r.family.rfind("closed-form", 0) != 0 && std::isfinite(r.J_max) &&
               (!bestJ || r.J_max < bestJ->J_max))
        bestJ = &r;
    }
    if (cf && bestJ)
      std::printf("  J: closed form error %.1e; the best any quadrature reached is %.1e (%s, %.1f us, %.0fx the closed form's time)\n",
                  cf->J_max, bestJ->J_max, bestJ->method.c_str(), bestJ->us_median, bestJ->us_median / cf->us_median);
  }

  if (!csv.empty()) {
    std::ofstream out(csv);
    out << "method,family,setting,what,states,us_median,us_min,us_max,sigma_max,sigma_p99,mu_max,J_max,calls,unconverged\n";
    char buf[512];
    for (const Row& r : rows) {
      std::snprintf(buf, sizeof buf, "%s,%s,%s,%s,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%ld,%d\n", r.method.c_str(),
                    r.family.c_str(), r.setting.c_str(), r.tangent ? "s+J" : "s", r.states, r.us_median, r.us_min, r.us_max,
                    r.sigma_max, r.sigma_p99, r.mu_max, r.J_max, r.calls, r.unconverged);
      out << buf;
    }
    if (!out) {
      std::fprintf(stderr, "bench_methods: cannot write %s\n", csv.c_str());
      return 1;
    }
    std::printf("wrote %s\n", csv.c_str());
  }
  if (!png.empty()) {
    const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    // the report package runs as a module with the source root on its path (csv, png stay relative to here)
    const std::string cmd = "PYTHONPATH='" GT_SOURCE_DIR "' " + python +
                            " -m verification.reports.performance_report --methods-plot '" + csv + "' '" + png + "'";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "bench_methods: the plot was not made (%s)\n", cmd.c_str());
      return 1;
    }
    std::printf("wrote %s\n", png.c_str());
  }
  return 0;
}
