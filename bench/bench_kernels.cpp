// Speed against error of the stress evaluation, measured side by side in one run:
//   * the generated closed-form kernels (Model::evaluate, with and without the tangent),
//   * Gauss–Legendre quadrature in double of the same regions with the generated integrands
//     (n points per region), the obvious alternative to closed forms,
//   * the 113-bit reference (the referee; its error is the reference itself).
// Errors are measured against the 113-bit reference as ‖Δσ‖/‖σ‖ and ‖Δμ‖/(‖μ‖+R‖σ‖).
// Then, timed side by side (passes interleaved round by round, fastest round reported, so that
// load from other processes hits every variant alike; compare ratios):
//   * s only against s and J, on all states and on states with one region / several regions,
//   * on the κ = 0, χ = 0 states: the general kernels (allow_reduced = false) against the
//     κ = 0 variant (allow_reduced = true),
//   * the compensated path near total loss of contact on against off (its cost on all states),
//   * a breakdown of Model::evaluate by stage (general kernels), each stage a pass of its own
//     over the same states through the public pieces (a replica of evaluate's steps).
// The targets (one core): s and J <= 1 us per state, s alone <= 0.3 us.
//   bench_kernels [states] [rounds]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include <boost/math/quadrature/gauss.hpp>

#include "generated/registry.hpp"
#include "runtime/core/compensated.hpp"
#include "runtime/core/law_kernels.hpp"
#include "runtime/core/trig_roots.hpp"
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
      law.integrand[static_cast<int>(r.mode)](cp, q.data(), std::cos(m + h * t), std::sin(m + h * t), v);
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

// ---------------------------------------------------------------- side-by-side timing
// A pass runs one variant over its states. The passes of a group are interleaved round by
// round and each variant's fastest round is kept.
struct Pass {
  std::string name;
  size_t states;
  std::function<void()> run;
  double best = 1e300;  // seconds
  double ns() const { return states ? 1e9 * best / static_cast<double>(states) : 0.0; }
};

// cpu: time the passes in this thread's CPU time (clock_gettime), which a preemption does not
// count: on a loaded machine the wall time of a pass of a few ms can include another process's
// time slices in every round alike (seen: one pass 7x slower in all rounds of a run, at random).
double thread_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void rounds(std::vector<Pass>& passes, int n, bool cpu = false) {
  for (int r = 0; r < n; ++r)
    for (Pass& p : passes) {
      const auto t0 = Clock::now();
      const double c0 = cpu ? thread_seconds() : 0.0;
      p.run();
      const double t = cpu ? thread_seconds() - c0 : std::chrono::duration<double>(Clock::now() - t0).count();
      p.best = std::min(p.best, t);
    }
}

volatile double g_sink = 0;  // keeps the passes' results alive

// One state, prepared for the stage replicas (general kernels, as evaluate(q, ·, false)).
struct Prepared {
  const gt::LawKernels* law;
  const gt::generated::MeanKernels* mean;  // null if the law is not in the registry
  gt::ContactParams cp;
  gt::State q;
  double h[15], dh[90];
  std::vector<gt::Region> regions;  // as evaluate reports them (general path: its own regions)
  std::vector<double> sin_mid, cos_mid;  // at the regions' midpoints (evaluate has them from the modes)
  double Bsum[4][gt::generated::kBasisSize];
  bool used[4];
};

gt::TrigPoly2 poly(const double* h, int f) { return {h[5 * f], h[5 * f + 1], h[5 * f + 2], h[5 * f + 3], h[5 * f + 4]}; }

int owner(gt::Mode a, gt::Mode b) {  // as in model.cpp
  if (a == gt::Mode::none || b == gt::Mode::none) return 0;
  if (a == gt::Mode::slide_plus || b == gt::Mode::slide_plus) return 1;
  return 2;
}

// B summed per mode, as evaluate (which gets sin, cos of the midpoints from the modes).
void basis_of(const Prepared& s, double* Bsum, bool* used) {
  constexpr int NB = gt::generated::kBasisSize;
  for (int m = 0; m < 4; ++m) used[m] = false;
  for (size_t i = 0; i < s.regions.size(); ++i) {
    const gt::Region& r = s.regions[i];
    if (r.mode == gt::Mode::none) continue;
    const int m = static_cast<int>(r.mode);
    double Bv[NB] = {};
    if (s.regions.size() == 1) Bv[0] = 2.0 * std::numbers::pi;  // the exact full-circle basis
    else gt::generated::harmonic_basis(r.from, r.to, s.sin_mid[i], s.cos_mid[i], Bv);
    for (int k = 0; k < NB; ++k) Bsum[NB * m + k] = (used[m] ? Bsum[NB * m + k] : 0.0) + Bv[k];
    used[m] = true;
  }
}

void kernels_of(const Prepared& s, bool with_ds) {
  double out[6], ds[36];
  for (int m = 1; m < 4; ++m) {
    if (!s.used[m]) continue;
    const gt::RegionFn k = (s.mean && s.regions.size() == 1) ? s.mean->full[m] : s.law->region[m];
    k(s.cp, s.q.data(), s.Bsum[m], out, with_ds ? ds : nullptr);
    g_sink = g_sink + out[0];
  }
}

void leibniz_of(const Prepared& s) {
  const size_t n = s.regions.size();
  if (n < 2) return;
  double acc = 0;
  for (size_t i = 0; i < n; ++i) {
    const gt::Region& L = s.regions[i];
    const gt::Region& R = s.regions[(i + 1) % n];
    const gt::TrigAngle theta(std::fmod(L.to, 2.0 * std::numbers::pi));
    const int f = owner(L.mode, R.mode);
    const double dh_dtheta = gt::trig_deriv(poly(s.h, f), theta);
    double Bp[gt::generated::kBasisSize], wl[6] = {0}, wr[6] = {0};
    gt::generated::point_basis_cs(theta.C, theta.S, Bp);
    if (L.mode != gt::Mode::none) s.law->region[static_cast<int>(L.mode)](s.cp, s.q.data(), Bp, wl, nullptr);
    if (R.mode != gt::Mode::none) s.law->region[static_cast<int>(R.mode)](s.cp, s.q.data(), Bp, wr, nullptr);
    for (int j = 0; j < 6; ++j) {
      gt::TrigPoly2 d;
      for (int c = 0; c < 5; ++c) d[c] = s.dh[(5 * f + c) * 6 + j];
      const double dtheta = -gt::trig_eval(d, theta) / dh_dtheta;
      for (int k = 0; k < 6; ++k) acc += (wl[k] - wr[k]) * dtheta;
    }
  }
  g_sink = g_sink + acc;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 2000;
  const int nrounds = argc > 2 ? std::atoi(argv[2]) : 9;
  if (n <= 0 || nrounds <= 0) {
    std::fprintf(stderr, "usage: bench_kernels [states > 0] [rounds > 0]\n");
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

  // ---------------------------------------------------------------- side by side
  std::vector<int> all(n), single, multi, k0;
  for (int i = 0; i < n; ++i) {
    all[i] = i;
    (regions[i].regions.size() == 1 ? single : multi).push_back(i);
    if (samples[i].q[4] == 0 && samples[i].q[5] == 0 && samples[i].p.chi == 0) k0.push_back(i);
  }
  auto eval_pass = [&](const std::string& name, const std::vector<int>& set, bool J, bool allow_reduced) {
    return Pass{name, set.size(), [&, &set = set, J, allow_reduced] {
                  double acc = 0;
                  for (int i : set) {
                    const auto ev = models[i].evaluate(samples[i].q, J, allow_reduced);
                    acc += J ? ev.J[0][0] : ev.s[0];
                  }
                  g_sink = g_sink + acc;
                }};
  };
  std::vector<Pass> headline = {
      eval_pass("all states, s only", all, false, true),
      eval_pass("all states, s and J", all, true, true),
      eval_pass("one region (" + std::to_string(single.size()) + "), s only", single, false, true),
      eval_pass("one region, s and J", single, true, true),
      eval_pass("several regions (" + std::to_string(multi.size()) + "), s only", multi, false, true),
      eval_pass("several regions, s and J", multi, true, true),
      eval_pass("kappa = 0 (" + std::to_string(k0.size()) + "), general, s only", k0, false, false),
      eval_pass("kappa = 0, kappa0 variant, s only", k0, false, true),
      eval_pass("kappa = 0, general, s and J", k0, true, false),
      eval_pass("kappa = 0, kappa0 variant, s and J", k0, true, true),
  };
  rounds(headline, nrounds);
  std::printf("\nModel::evaluate side by side (%d interleaved rounds, fastest; targets: s and J <= 1 us, s <= 0.3 us)\n",
              nrounds);
  std::printf("%-44s %10s %10s\n", "states, variant", "us/state", "ratio");
  for (size_t k = 0; k < headline.size(); ++k) {
    // ratio: s and J against s only (rows in pairs), the kappa0 variant against the general one
    const double ratio = (k % 2) ? headline[k].ns() / headline[k - 1].ns() : 1.0;
    std::printf("%-44s %10.3f %10.2f%s\n", headline[k].name.c_str(), 1e-3 * headline[k].ns(), ratio,
                k < 6 ? ((k % 2) ? "  (s and J / s)" : "") : ((k % 2) ? "  (kappa0 / general)" : ""));
  }

  // ---------------------------------------------------------------- the rolling_limit law
  // LAWS.md §1 against the paper's law on the same states (the cohesive ones taken as the
  // paper's), eta_r = 0.1, interleaved. Target (issue 22): s and J <= 1.3x the paper's law.
  {
    std::vector<gt::Model> paper, roll;
    int rolling_states = 0;
    for (int i = 0; i < n; ++i) {
      gt::ModelParams p = samples[i].p;
      p.law = "paper";
      paper.emplace_back(p);
      p.law = "rolling_limit";
      p.eta_r = 0.1;
      roll.emplace_back(p);
      for (const auto& r : roll.back().evaluate(samples[i].q, false).regions)
        if (r.roll != gt::RollMode::stick) {
          ++rolling_states;
          break;
        }
    }
    auto law_pass = [&](const std::string& name, const std::vector<gt::Model>& ms, bool J) {
      return Pass{name, all.size(), [&ms, &samples, J] {
                    double acc = 0;
                    for (size_t i = 0; i < ms.size(); ++i) {
                      const auto ev = ms[i].evaluate(samples[i].q, J);
                      acc += J ? ev.J[0][0] : ev.s[0];
                    }
                    g_sink = g_sink + acc;
                  }};
    };
    std::vector<Pass> laws = {law_pass("paper, s only", paper, false), law_pass("rolling_limit, s only", roll, false),
                              law_pass("paper, s and J", paper, true), law_pass("rolling_limit, s and J", roll, true)};
    rounds(laws, nrounds, true);
    std::printf("\nrolling_limit (eta_r = 0.1) against the paper's law, all %d states (%d with a rolling region), "
                "%d interleaved rounds, fastest in thread CPU time; target: s and J <= 1.3x\n",
                n, rolling_states, nrounds);
    std::printf("%-44s %10s %10s\n", "law, variant", "us/state", "ratio");
    for (size_t k = 0; k < laws.size(); ++k)
      std::printf("%-44s %10.3f %10.2f%s\n", laws[k].name.c_str(), 1e-3 * laws[k].ns(),
                  (k % 2) ? laws[k].ns() / laws[k - 1].ns() : 1.0, (k % 2) ? "  (rolling_limit / paper)" : "");
  }

  // ---------------------------------------------------------------- compensated path
  // Its cost on all states: evaluate with the compensated path (near total loss of contact,
  // runtime/core/compensated.hpp) against the same without it, interleaved.
  {
    auto toggled = [&](const std::string& name, bool J, bool on) {
      Pass p = eval_pass(name, all, J, true);
      p.run = [run = p.run, on] {
        gt::core::g_compensation = on;
        run();
        gt::core::g_compensation = true;
      };
      return p;
    };
    std::vector<Pass> comp = {toggled("all states, s only, compensation off", false, false),
                              toggled("all states, s only, compensation on", false, true),
                              toggled("all states, s and J, compensation off", true, false),
                              toggled("all states, s and J, compensation on", true, true)};
    rounds(comp, nrounds);
    int taken = 0;
    for (int i = 0; i < n; ++i) {
      double h[15];
      const gt::ContactParams cp = samples[i].p.contact();
      gt::find_law(samples[i].p.law).boundary(cp, samples[i].q.data(), h, nullptr);
      taken += gt::core::needs_compensation(poly(h, 0), cp);
    }
    std::printf("\nCompensated path (near total loss of contact): taken on %d of %d states; side by side "
                "(%d interleaved rounds, fastest)\n", taken, n, nrounds);
    std::printf("%-44s %10s %10s\n", "states, variant", "us/state", "ratio");
    for (size_t k = 0; k < comp.size(); ++k)
      std::printf("%-44s %10.3f %10.3f%s\n", comp[k].name.c_str(), 1e-3 * comp[k].ns(),
                  (k % 2) ? comp[k].ns() / comp[k - 1].ns() : 1.0, (k % 2) ? "  (on / off)" : "");
  }

  // ---------------------------------------------------------------- stage breakdown
  std::vector<Prepared> prep(n);
  for (int i = 0; i < n; ++i) {
    Prepared& s = prep[i];
    s.law = &gt::find_law(samples[i].p.law);
    s.mean = nullptr;
    for (size_t k = 0; k < std::size(gt::generated::kLaws); ++k)
      if (s.law == &gt::generated::kLaws[k]) s.mean = &gt::generated::kMeanKernels[k];
    s.cp = samples[i].p.contact();
    s.q = samples[i].q;
    s.law->boundary(s.cp, s.q.data(), s.h, s.dh);
    s.regions = regions[i].regions;
    for (const gt::Region& r : s.regions) {
      s.sin_mid.push_back(std::sin(0.5 * (r.from + r.to)));
      s.cos_mid.push_back(std::cos(0.5 * (r.from + r.to)));
    }
    basis_of(s, &s.Bsum[0][0], s.used);
  }
  auto over = [&](auto&& f) {
    return [&, f] {
      for (const Prepared& s : prep) f(s);
    };
  };
  std::vector<Pass> stages = {
      {"boundary functions h, values", prep.size(), over([](const Prepared& s) {
         double h[15];
         s.law->boundary(s.cp, s.q.data(), h, nullptr);
         g_sink = g_sink + h[0];
       })},
      {"boundary functions h and dh/dq", prep.size(), over([](const Prepared& s) {
         double h[15], dh[90];
         s.law->boundary(s.cp, s.q.data(), h, dh);
         g_sink = g_sink + dh[0];
       })},
  };
  for (int f = 0; f < 3; ++f) {
    const char* names[3] = {"roots of h_c", "roots of h_+", "roots of h_-"};
    stages.push_back({names[f], prep.size(), over([f](const Prepared& s) {
                        double r[gt::kMaxTrigRoots];
                        g_sink = g_sink + gt::trig_roots(poly(s.h, f), r);
                      })});
  }
  stages.push_back({"Model::regions (checks, h, roots, modes, 1 vector)", prep.size(), [&] {
                      double acc = 0;
                      for (int i = 0; i < n; ++i) acc += static_cast<double>(models[i].regions(samples[i].q).size());
                      g_sink = g_sink + acc;
                    }});
  stages.push_back({"harmonic basis (sin, cos of half widths), summed per mode", prep.size(), over([](const Prepared& s) {
                      double B[4 * gt::generated::kBasisSize];
                      bool used[4];
                      basis_of(s, B, used);
                      g_sink = g_sink + B[0];
                    })});
  stages.push_back({"region kernels, s", prep.size(), over([](const Prepared& s) { kernels_of(s, false); })});
  stages.push_back({"region kernels, s and ds/dq", prep.size(), over([](const Prepared& s) { kernels_of(s, true); })});
  stages.push_back({"Leibniz terms (tangent only)", prep.size(), over([](const Prepared& s) { leibniz_of(s); })});
  stages.push_back({"allocation: Evaluation::regions (1 vector)", prep.size(), over([](const Prepared& s) {
                      std::vector<gt::Region> v;
                      v.reserve(s.regions.size());
                      v.assign(s.regions.begin(), s.regions.end());
                      g_sink = g_sink + v[0].to;
                    })});
  stages.push_back(eval_pass("Model::evaluate(q, false, false), s only", all, false, false));
  stages.push_back(eval_pass("Model::evaluate(q, true, false), s and J", all, true, false));
  rounds(stages, nrounds);
  auto ns = [&](const char* prefix) {
    for (const Pass& p : stages)
      if (p.name.rfind(prefix, 0) == 0) return p.ns();
    return 0.0;
  };
  const double roots = ns("roots of h_c") + ns("roots of h_+") + ns("roots of h_-");
  const double assembly = ns("Model::regions") - ns("boundary functions h, values") - roots;
  std::printf("\nStage breakdown, general kernels (allow_reduced = false), all %d states, ns/state\n", n);
  double mean_regions = 0;
  for (const auto& s : prep) mean_regions += static_cast<double>(s.regions.size()) / n;
  std::printf("(%.2f regions per state on average; %zu of the states have one region)\n", mean_regions, single.size());
  for (const Pass& p : stages)
    if (p.states) std::printf("  %-56s %8.1f\n", p.name.c_str(), p.ns());
  std::printf("  %-56s %8.1f\n", "= region assembly (modes, cuts, merge) + 1 vector", assembly);
  const double s_sum = ns("Model::regions") + ns("harmonic basis") + ns("region kernels, s") + ns("allocation");
  const double j_sum = ns("Model::regions") - ns("boundary functions h, values") + ns("boundary functions h and dh/dq") +
                       ns("harmonic basis") + ns("region kernels, s and ds/dq") + ns("Leibniz") + ns("allocation");
  std::printf("  %-56s %8.1f  (evaluate: %.1f)\n", "sum of the stages of s only", s_sum, ns("Model::evaluate(q, false"));
  std::printf("  %-56s %8.1f  (evaluate: %.1f)\n", "sum of the stages of s and J", j_sum, ns("Model::evaluate(q, true"));
  return g_sink == 12345.678 ? 1 : 0;
}
