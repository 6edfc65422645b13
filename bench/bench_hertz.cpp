// Law hertz_mindlin on the generated quadrature path (runtime/core/quadrature_path.hpp): the
// convergence of its rule on the hard cases, and its speed against error beside the other ways
// to integrate the same pointwise law, in one run (verification/PERFORMANCE.md).
//   bench_hertz convergence [W]      error vs nodes per panel on tests/support/hertz_cases.hpp, widest
//                                    panel W rad (default: the runtime's)
//   bench_hertz speed [N] [reps]     N seeded states (default 400): the quadrature path (s; s + J),
//                                    adaptive Gauss–Kronrod on the same regions (1e-10 … 1e-14) and
//                                    the fixed-direction sum (N = 36 … 36,000), errors against
//                                    the 113-bit referee (s) and the 50-digit one (J, first 20);
//                                    the paper's closed form on the same states for a ratio
//   bench_hertz speed-path [N] [reps] the same without the slow alternatives
//   bench_hertz profile T reps [law]  only the material-point calls on speed's first 200 states
//                                    (T = 1: with J), for callgrind: --toggle-collect='*profile_loop*'
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <time.h>

#include "runtime/core/quadrature_path.hpp"
#include "runtime/methods/evaluate_method.hpp"
#include "tests/support/compare.hpp"
#include "tests/support/hertz_cases.hpp"
#include "tests/support/sampling.hpp"

namespace {

// Thread CPU time: the machine is shared (a loaded core's wall time counts the waits too).
double now_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e6 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_nsec);
}

int convergence(double panel) {
  gt::core::g_quadrature_panel = panel;
  std::printf("# widest panel %.4f rad\n", panel);
  const auto cases = gt::test::hertz_cases();
  const int nodes[] = {4, 6, 8, 10, 12, 14, 16, 20, 24, 32};
  std::printf("# error of the quadrature path vs nodes per panel (50-digit referee); s: max(sigma, mu) rel, J: of block scale\n");
  std::printf("%-72s", "case");
  for (int n : nodes) std::printf(" %9d", n);
  std::printf("\n");
  std::vector<double> worst_s(std::size(nodes), 0.0), worst_J(std::size(nodes), 0.0);
  for (const auto& c : cases) {
    const gt::Model model(c.p);
    const auto rp = gt::test::to_ref(c.p);
    const auto ref = gt::ref::response(rp, c.q, gt::ref::Precision::digits50);
    const auto refJ = gt::ref::tangent(rp, c.q);
    std::string ls, lj;
    for (size_t k = 0; k < std::size(nodes); ++k) {
      gt::core::g_quadrature_nodes = nodes[k];
      const auto ev = model.evaluate(c.q);
      const auto e = gt::test::response_error(ev.s, ref, c.p.R);
      const double es = std::max(e.sigma_rel, e.mu_rel), ej = gt::test::tangent_rel(ev.J, refJ, c.p.R);
      worst_s[k] = std::max(worst_s[k], es);
      worst_J[k] = std::max(worst_J[k], ej);
      char b[32];
      std::snprintf(b, sizeof b, " %9.1e", es);
      ls += b;
      std::snprintf(b, sizeof b, " %9.1e", ej);
      lj += b;
    }
    std::printf("%-68.68s s  %s\n%-68.68s J  %s\n", c.name.c_str(), ls.c_str(), "", lj.c_str());
    std::fflush(stdout);
  }
  gt::core::g_quadrature_nodes = gt::core::kQuadratureNodes;
  std::printf("%-68s s ", "worst");
  for (double v : worst_s) std::printf(" %9.1e", v);
  std::printf("\n%-68s J ", "worst");
  for (double v : worst_J) std::printf(" %9.1e", v);
  std::printf("\n");
  return 0;
}

int speed(int n, int reps, bool only_path) {
  std::vector<gt::test::Sample> S;
  std::mt19937_64 rng(2026);
  for (int i = 0; i < n; ++i) {
    auto s = gt::test::draw(rng, i % 6000);
    s.p.law = "hertz_mindlin";
    s.p.f_c = 0.0;
    S.push_back(s);
  }
  std::vector<gt::Model> models;
  for (const auto& s : S) models.emplace_back(s.p);
  std::vector<std::array<double, 6>> ref(n);
  for (int i = 0; i < n; ++i) ref[i] = gt::ref::response(gt::test::to_ref(S[i].p), S[i].q);
  const int nj = std::min(n, 20);
  std::vector<std::array<std::array<double, 6>, 6>> refJ(nj);
  for (int i = 0; i < nj; ++i) refJ[i] = gt::ref::tangent(gt::test::to_ref(S[i].p), S[i].q);
  std::printf("# %d states (gt::test::draw, law hertz_mindlin), %d repetitions after an untimed one, median of thread CPU time; errors: max over the states\n", n, reps);
  std::printf("%-34s %-6s %12s %12s %12s %12s\n", "method", "output", "us/state", "sigma max", "mu max", "J max (20)");
  struct R {
    gt::Response s;
    gt::Tangent J;
  };
  auto run = [&](const std::string& label, bool tangent, auto&& eval) {
    std::vector<double> t;
    double es = 0, em = 0, ej = 0;
    for (int i = 0; i < n; ++i) eval(i, tangent);  // untimed: first-use tables (the rule's nodes), caches
    for (int r = 0; r < reps; ++r) {
      const double t0 = now_us();
      double sink = 0;
      for (int i = 0; i < n; ++i) sink += eval(i, tangent).s[0];
      t.push_back((now_us() - t0) / n);
      if (sink == 12345.678) std::printf(" ");
    }
    for (int i = 0; i < n; ++i) {
      const auto res = eval(i, tangent);
      const auto e = gt::test::response_error(res.s, ref[i], S[i].p.R);
      es = std::max(es, e.sigma_rel), em = std::max(em, e.mu_rel);
      if (tangent && i < nj) ej = std::max(ej, gt::test::tangent_rel(res.J, refJ[i], S[i].p.R));
    }
    std::sort(t.begin(), t.end());
    if (tangent) std::printf("%-34s %-6s %12.3f %12.2e %12.2e %12.2e\n", label.c_str(), "s + J", t[t.size() / 2], es, em, ej);
    else std::printf("%-34s %-6s %12.3f %12.2e %12.2e %12s\n", label.c_str(), "s", t[t.size() / 2], es, em, "");
    std::fflush(stdout);
  };
  // The paper's law (closed form) on the same states, for a ratio that survives a busy machine.
  std::vector<gt::Model> paper;
  for (const auto& s : S) {
    gt::ModelParams pp = s.p;
    pp.law = "paper";
    paper.emplace_back(pp);
  }
  for (const bool tangent : {false, true}) {
    std::vector<double> t;
    for (int r = 0; r <= reps; ++r) {  // r = 0 untimed (first use)
      const double t0 = now_us();
      double sink = 0;
      for (int i = 0; i < n; ++i) {
        R x{};
        paper[i].evaluate_point(S[i].q.data(), x.s.data(), tangent ? &x.J[0][0] : nullptr);
        sink += x.s[0];
      }
      if (r > 0) t.push_back((now_us() - t0) / n);
      if (sink == 12345.678) std::printf(" ");
    }
    std::sort(t.begin(), t.end());
    std::printf("%-34s %-6s %12.3f %12s %12s %12s\n", "(law paper, closed form, same q)", tangent ? "s + J" : "s", t[t.size() / 2], "",
                "", "");
  }
  for (const bool tangent : {false, true}) {
    run("quadrature path (generated)", tangent, [&](int i, bool tg) {
      R r{};
      models[i].evaluate_point(S[i].q.data(), r.s.data(), tg ? &r.J[0][0] : nullptr);  // the material-point call
      return r;
    });
    if (only_path) continue;
    for (const char* m : {"gauss-kronrod:1e-10", "gauss-kronrod:1e-12", "gauss-kronrod:1e-14", "fixed:36", "fixed:360",
                          "fixed:3600", "fixed:36000"}) {
      const auto spec = gt::MethodSpec::parse(m);
      if (tangent && std::string(m) == "fixed:36000") continue;  // 13 × 36,000 directions per state
      run(m, tangent, [&](int i, bool tg) {
        const auto res = gt::evaluate_method(models[i], S[i].q, spec, tg);
        return R{res.s, res.J};
      });
    }
  }
  return 0;
}

// No referee, no timing: reps passes of evaluate_point over speed's first 200 states, the
// instruction counts per state from two runs' difference (first-use tables cancel).
__attribute__((noinline)) double profile_loop(const std::vector<gt::Model>& models, const std::vector<gt::test::Sample>& S,
                                              bool tangent, int reps) {
  double sink = 0;
  for (int r = 0; r < reps; ++r)
    for (size_t i = 0; i < S.size(); ++i) {
      double s[6], J[36];
      models[i].evaluate_point(S[i].q.data(), s, tangent ? J : nullptr);
      sink += s[0];
    }
  return sink;
}

int profile(bool tangent, int reps, const std::string& law) {
  std::vector<gt::test::Sample> S;
  std::mt19937_64 rng(2026);
  for (int i = 0; i < 200; ++i) {
    auto s = gt::test::draw(rng, i % 6000);  // as speed()
    s.p.law = law;
    s.p.f_c = 0.0;
    S.push_back(s);
  }
  std::vector<gt::Model> models;
  for (const auto& s : S) models.emplace_back(s.p);
  std::printf("%.17g\n", profile_loop(models, S, tangent, reps));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "convergence") return convergence(argc > 2 ? std::atof(argv[2]) : gt::core::kQuadraturePanel);
  if (what == "speed" || what == "speed-path")
    return speed(argc > 2 ? std::atoi(argv[2]) : 400, argc > 3 ? std::atoi(argv[3]) : 5, what == "speed-path");
  if (what == "profile" && argc >= 4 && std::atoi(argv[3]) > 0)
    return profile(std::atoi(argv[2]) != 0, std::atoi(argv[3]), argc > 4 ? argv[4] : "hertz_mindlin");
  std::fprintf(stderr, "usage: bench_hertz convergence [W] | speed [N > 0] [reps > 0] | speed-path [N] [reps] | profile T reps [law]\n");
  return 2;
}
