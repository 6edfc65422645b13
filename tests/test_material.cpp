// The material-point API (Model::evaluate_point, evaluate_batch): status codes from real
// inputs, equality with evaluate(), batches against single calls, the warm start against the
// cold path (paths, root births and deaths, jumps), no allocation, the tangent against central
// differences.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "gt/model.hpp"
#include "runtime/core/law_kernels.hpp"
#include "runtime/core/model_internals.hpp"
#include "runtime/core/regions.hpp"
#include "runtime/core/trig_roots.hpp"
#include "tests/support/sampling.hpp"
#include "tests/support/warm_compare.hpp"

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Point {
  gt::Status st = gt::Status::ok;
  double s[6] = {}, J[36] = {};
  std::vector<gt::Region> regions;
  gt::PointInfo info;
};

Point point(const gt::Model& m, const gt::State& q, bool tangent, gt::Workspace* ws = nullptr,
            gt::Kernels k = gt::Kernels::automatic) {
  Point p;
  gt::Region buf[64];
  gt::RegionBuffer rb{buf, 64, 0};
  p.st = m.evaluate_point(q.data(), p.s, tangent ? p.J : nullptr, &rb, &p.info, ws, k);
  if (p.st == gt::Status::ok) p.regions.assign(buf, buf + rb.count);
  return p;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A loading path: n states from q0 to q1 in equal steps.
std::vector<gt::State> path(const gt::State& q0, const gt::State& q1, int n) {
  std::vector<gt::State> v;
  for (int k = 0; k <= n; ++k) {
    gt::State q;
    for (int i = 0; i < 6; ++i) q[i] = q0[i] + (q1[i] - q0[i]) * k / n;
    v.push_back(q);
  }
  return v;
}

struct WarmStats {
  int states = 0, warm = 0, root_count_changes = 0, region_changes = 0, degree1_changes = 0;
  double s_ulps = 0, J_ulps = 0, theta = 0;  // largest differences: in eps of the scale, rad
};

// The number of roots of h_c, h_+, h_- at q, by the cold root finder as find_regions calls it;
// a function of degree 1 in the variable its roots are sought in (θ, or 2θ when π-periodic)
// counts as 100 + its roots (its count is decided in closed form, warm or cold).
std::array<int, 3> root_counts(const gt::Model& m, const gt::State& q, bool reduced) {
  double h[15];
  gt::find_law(m.params().law).boundary(m.params().contact(), q.data(), h, nullptr);
  std::array<int, 3> n{};
  for (int f = 0; f < 3; ++f) {
    const gt::TrigPoly2 c{h[5 * f], h[5 * f + 1], h[5 * f + 2], h[5 * f + 3], h[5 * f + 4]};
    double r[gt::kMaxTrigRoots];
    n[f] = reduced ? gt::trig_roots_half_period(c, r) : -1;
    if (n[f] < 0) n[f] = gt::trig_roots(c, r);
    const bool pi_periodic = c[1] == 0 && c[2] == 0;
    if (pi_periodic || (c[3] == 0 && c[4] == 0)) n[f] += 100;
  }
  return n;
}

// Every state of seq evaluated warm (one workspace along seq) and cold; they must agree as
// tests/support/warm_compare.hpp says (regions, s with its Leibniz bound, J), and a root born or
// lost must have been searched cold.
WarmStats warm_against_cold(const gt::Model& m, const std::vector<gt::State>& seq, bool tangent,
                            bool strict = false) {
  WarmStats st;
  gt::Workspace ws{};
  ws.strict = strict;
  size_t prev_regions = 0;
  std::array<int, 3> prev_counts{};
  bool prev_reduced = false, first = true;
  for (const auto& q : seq) {
    const Point w = point(m, q, tangent, &ws), c = point(m, q, tangent);
    REQUIRE(w.st == c.st);
    if (c.st != gt::Status::ok) {
      first = true;
      continue;
    }
    ++st.states;
    st.warm += w.info.warm;
    INFO("state " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << " " << q[4] << " " << q[5]);
    const gt::test::WarmColdDiff d = gt::test::check_warm_against_cold(
        m, q, w.s, tangent ? w.J : nullptr, w.regions, c.s, tangent ? c.J : nullptr, c.regions);
    st.s_ulps = std::max(st.s_ulps, d.s_ulps);
    st.J_ulps = std::max(st.J_ulps, d.J_ulps);
    st.theta = std::max(st.theta, d.theta);
    const size_t nr = c.regions.size();
    const auto counts = root_counts(m, q, c.info.reduced_kernel);
    bool born_or_lost = false, degree1_change = false;
    for (int f = 0; f < 3 && !first; ++f) {
      if (counts[f] == prev_counts[f] && c.info.reduced_kernel == prev_reduced) continue;
      (counts[f] >= 100 && prev_counts[f] >= 100 ? degree1_change : born_or_lost) = true;
    }
    if (born_or_lost) {
      // A root of a degree-2 function born or lost (the cold finder's count changed): the
      // certificate must have failed; at least one function was searched cold.
      ++st.root_count_changes;
      CHECK(w.info.cold_functions > 0);
    }
    st.degree1_changes += degree1_change;
    st.region_changes += !first && nr != prev_regions;
    prev_regions = nr, prev_counts = counts, prev_reduced = c.info.reduced_kernel;
    first = false;
  }
  return st;
}

}  // namespace

// ---------------------------------------------------------------- status codes

TEST_CASE("material point: status names and messages for every code", "[material]") {
  std::vector<std::string> names;
  for (int k = 0; k < gt::kStatusCount; ++k) {
    const auto s = static_cast<gt::Status>(k);
    names.push_back(gt::status_name(s));
    CHECK(!std::string(gt::status_message(s)).empty());
  }
  CHECK(names[0] == "ok");
  CHECK(names[2] == "void_ratio_out_of_range");
  std::sort(names.begin(), names.end());
  CHECK(std::unique(names.begin(), names.end()) == names.end());
}

TEST_CASE("material point: each status from a real input", "[material]") {
  const gt::Model m{gt::ModelParams{}};
  double s[6], J[36];
  const gt::State ok{-1e-3, 1e-4, 2e-4, -2e-3, 0, 0};
  CHECK(m.evaluate_point(ok.data(), s, J) == gt::Status::ok);
  const gt::State nan_q{0, 0, 0, 0, kNaN, 0};
  CHECK(m.evaluate_point(nan_q.data(), s, J) == gt::Status::non_finite_input);
  const gt::State inf_q{0, std::numeric_limits<double>::infinity(), 0, 0, 0, 0};
  CHECK(m.evaluate_point(inf_q.data(), s) == gt::Status::non_finite_input);
  const gt::State loose{0.1, 0, 0, 0.1, 0, 0};  // ν = 0.5 > nu_max
  CHECK(m.evaluate_point(loose.data(), s) == gt::Status::void_ratio_out_of_range);
  const gt::State dense{-0.1, 0, 0, -0.1, 0, 0};  // ν = 0 < nu_min
  CHECK(m.evaluate_point(dense.data(), s) == gt::Status::void_ratio_out_of_range);
  const gt::State huge{0, 1e303, 0, 0, 0, 0};  // the shear of tests/test_fuzz_regressions.cpp
  CHECK(m.evaluate_point(huge.data(), s, J) == gt::Status::response_overflow);
  CHECK_THROWS_WITH(m.evaluate(huge), Catch::Contains("is not finite in double"));
  CHECK(m.evaluate_point(nullptr, s) == gt::Status::invalid_argument);
  CHECK(m.evaluate_point(ok.data(), nullptr) == gt::Status::invalid_argument);
  gt::RegionBuffer negative{nullptr, -1, 0};
  CHECK(m.evaluate_point(ok.data(), s, nullptr, &negative) == gt::Status::invalid_argument);
  // region_capacity: a state with several regions, a buffer of one; count says how many.
  const gt::State sliding{0, 3e-3, 3e-3, -1e-3, 0, 0};
  const auto ev = m.evaluate(sliding);
  REQUIRE(ev.regions.size() > 1);
  gt::Region one[1];
  gt::RegionBuffer small{one, 1, 0};
  CHECK(m.evaluate_point(sliding.data(), s, J, &small) == gt::Status::region_capacity);
  CHECK(small.count == static_cast<int>(ev.regions.size()));
  gt::RegionBuffer none{nullptr, 0, 0};
  CHECK(m.evaluate_point(sliding.data(), s, J, &none) == gt::Status::region_capacity);
  // batch: bad strides, null pointers, negative thread count
  double qs[12] = {}, ss[12];
  gt::Batch b;
  b.n = 2, b.q = qs, b.s = ss;
  CHECK(m.evaluate_batch(b) == gt::Status::ok);
  gt::Batch bad = b;
  bad.q_stride = 5;
  CHECK(m.evaluate_batch(bad) == gt::Status::invalid_argument);
  bad = b, bad.s = nullptr;
  CHECK(m.evaluate_batch(bad) == gt::Status::invalid_argument);
  bad = b, bad.J = J, bad.J_stride = 35;
  CHECK(m.evaluate_batch(bad) == gt::Status::invalid_argument);
  bad = b, bad.threads = -1;
  CHECK(m.evaluate_batch(bad) == gt::Status::invalid_argument);
}

TEST_CASE("material point: evaluate keeps its messages and contact checks the state", "[material]") {
  const gt::Model m{gt::ModelParams{}};
  CHECK_THROWS_WITH(m.evaluate({0, 0, 0, 0, kNaN, 0}), Catch::Contains("state k1 = nan is not finite"));
  CHECK_THROWS_AS(m.evaluate({0.1, 0, 0, 0.1, 0, 0}), std::domain_error);
  CHECK_THROWS_AS(m.contact({0.1, 0, 0, 0.1, 0, 0}, 0.3), std::domain_error);
  CHECK_THROWS_WITH(m.contact({0.1, 0, 0, 0.1, 0, 0}, 0.3), Catch::Contains("void ratio nu = 0.5"));
  CHECK_THROWS_WITH(m.contact({kNaN, 0, 0, 0, 0, 0}, 0.3), Catch::Contains("state e11 = nan is not finite"));
  CHECK(m.contact({-1e-3, 0, 0, -1e-3, 0, 0}, 0.3).mode == gt::Mode::stick);
}

// ---------------------------------------------------------------- equal to evaluate

TEST_CASE("material point: evaluate_point equals evaluate bit for bit on random states", "[material]") {
  std::mt19937_64 rng(2026);
  int multi = 0;
  for (int n = 0; n < 400; ++n) {
    const gt::test::Sample smp = gt::test::draw(rng, n);
    const gt::Model m(smp.p);
    for (bool general : {false, true}) {
      const auto ev = m.evaluate(smp.q, true, !general);
      const Point p = point(m, smp.q, true, nullptr, general ? gt::Kernels::general : gt::Kernels::automatic);
      const auto evs = m.evaluate(smp.q, false, !general);
      double s_only[6];
      REQUIRE(m.evaluate_point(smp.q.data(), s_only, nullptr, nullptr, nullptr, nullptr,
                               general ? gt::Kernels::general : gt::Kernels::automatic) == gt::Status::ok);
      REQUIRE(p.st == gt::Status::ok);
      INFO(smp.kind << " sample " << n);
      for (int i = 0; i < 6; ++i) {
        CHECK(same_bits(p.s[i], ev.s[i]));
        CHECK(same_bits(s_only[i], evs.s[i]));
        for (int j = 0; j < 6; ++j) CHECK(same_bits(p.J[6 * i + j], ev.J[i][j]));
      }
      REQUIRE(p.regions.size() == ev.regions.size());
      for (size_t k = 0; k < ev.regions.size(); ++k) {
        CHECK(same_bits(p.regions[k].from, ev.regions[k].from));
        CHECK(same_bits(p.regions[k].to, ev.regions[k].to));
        CHECK(p.regions[k].mode == ev.regions[k].mode);
      }
      CHECK(same_bits(p.info.nu, ev.nu));
      CHECK(p.info.reduced_kernel == ev.reduced_kernel);
      multi += ev.regions.size() > 1;
    }
  }
  CHECK(multi > 50);  // the sample exercises several regions (roots, Leibniz terms)
}

// ---------------------------------------------------------------- batch

TEST_CASE("material point: batch equals single calls, any thread count and strides", "[material][batch]") {
  gt::ModelParams prm;
  prm.k_s = 300, prm.k_ns = 900, prm.chi = 0.2;
  const gt::Model m(prm);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  // n above 8 × 64 (evaluate_batch uses a thread per 64 points at most): 8 chunks do run.
  constexpr int n = 1601, qs = 8, ss = 7, js = 40;
  std::vector<double> q(n * qs, -7.0);
  for (int i = 0; i < n; ++i) {
    const double a = 3e-3 * std::abs(U(rng));
    const gt::State x{a * U(rng), a * U(rng), a * U(rng), a * U(rng), 0.3 * U(rng), 0.3 * U(rng)};
    for (int k = 0; k < 6; ++k) q[i * qs + k] = x[k];
  }
  q[5 * qs + 2] = kNaN;                        // non_finite_input
  q[17 * qs + 0] = q[17 * qs + 3] = 0.1;       // void ratio 0.5
  q[40 * qs + 1] = 1e303;                      // response_overflow
  // the single calls, two passes with a workspace each (the second warm)
  std::vector<gt::Workspace> ws1(n);
  std::vector<double> s1(n * 6), J1(n * 36);
  std::vector<gt::Status> st1(n);
  // (the moved states stored, not q + 1e-7 − 1e-7, which need not round back to q)
  std::vector<double> q2(q);
  for (double& v : q2) v += 1e-7;
  for (const std::vector<double>* x : {&q, &q2})
    for (int i = 0; i < n; ++i)
      st1[i] = m.evaluate_point(&(*x)[i * qs], &s1[i * 6], &J1[i * 36], nullptr, nullptr, &ws1[i]);
  CHECK(st1[5] == gt::Status::non_finite_input);
  CHECK(st1[17] == gt::Status::void_ratio_out_of_range);
  CHECK(st1[40] == gt::Status::response_overflow);
  for (int threads : {1, 2, 3, 8, 0}) {
    std::vector<gt::Workspace> ws(n);
    std::vector<double> s(n * ss, -1.0), J(n * js, -1.0);
    std::vector<gt::Status> st(n);
    std::vector<int> code(n, -1);
    gt::Batch b;
    b.n = n, b.q = q.data(), b.q_stride = qs, b.s = s.data(), b.s_stride = ss, b.J = J.data(), b.J_stride = js;
    b.status = st.data(), b.status_code = code.data(), b.ws = ws.data(), b.threads = threads;
    CHECK(m.evaluate_batch(b) == gt::Status::non_finite_input);  // the first bad point (index 5)
    b.q = q2.data();
    CHECK(m.evaluate_batch(b) == gt::Status::non_finite_input);
    INFO("threads " << threads);
    for (int i = 0; i < n; ++i) {
      CHECK(st[i] == st1[i]);
      CHECK(code[i] == static_cast<int>(st1[i]));  // the int twin of the status array
      if (st[i] != gt::Status::ok) continue;
      for (int k = 0; k < 6; ++k) CHECK(same_bits(s[i * ss + k], s1[i * 6 + k]));
      for (int k = 0; k < 36; ++k) CHECK(same_bits(J[i * js + k], J1[i * 36 + k]));
      CHECK(s[i * ss + 6] == -1.0);  // the stride's gap untouched
      CHECK(ws[i].valid == ws1[i].valid);  // (fields, not bytes: the padding is unspecified)
      CHECK(std::memcmp(ws[i].data, ws1[i].data, sizeof ws[i].data) == 0);
    }
  }
}

// ---------------------------------------------------------------- warm start

// The loading paths of the warm-start tests: the paper's model and one with k_s != k_ns and fabric.
struct WarmPaths {
  gt::Model paper{gt::ModelParams{}};
  gt::Model fabric{[] {
    gt::ModelParams prm;
    prm.k_s = 300, prm.k_ns = 900, prm.chi = 0.3;
    return prm;
  }()};
  // biaxial compression (κ = 0: the π-periodic kernels) into sliding, small increments
  std::vector<gt::State> biaxial = path({0, 0, 0, 0, 0, 0}, {2e-3, 0, 0, -4e-3, 0, 0}, 400);
  // a non-symmetric shear path with curvature (general kernels, degree-2 boundary functions)
  std::vector<gt::State> general =
      path({-1e-3, 1e-4, -2e-4, -1e-3, 0.05, -0.02}, {1e-3, 2e-3, 1.5e-3, -3e-3, 0.3, 0.2}, 400);
};

TEST_CASE("warm start: equals the cold path along loading paths", "[material][warm]") {
  const WarmPaths w;
  for (bool tangent : {false, true}) {
    const auto a = warm_against_cold(w.paper, w.biaxial, tangent);
    const auto b = warm_against_cold(w.fabric, w.general, tangent);
    const auto c = warm_against_cold(w.paper, w.general, tangent);
    // The certificate must hold on most steps of such paths (else the warm start is useless).
    CHECK(a.warm > a.states / 2);
    CHECK(b.warm > b.states / 2);
    CHECK(c.warm > c.states / 2);
    WARN("largest warm-cold differences: s " << std::max({a.s_ulps, b.s_ulps, c.s_ulps}) << " eps, J "
                                             << std::max({a.J_ulps, b.J_ulps, c.J_ulps}) << " eps, boundaries "
                                             << std::max({a.theta, b.theta, c.theta}) << " rad");
    WARN("warm fraction: biaxial " << a.warm << "/" << a.states << ", general (chi) " << b.warm << "/" << b.states
                                   << ", general " << c.warm << "/" << c.states);
  }
}

TEST_CASE("warm start, strict: s and J within 4 eps of the cold path's (the issue's reading)", "[material][warm]") {
  // Workspace::strict searches cold the functions whose boundaries carry a jump of the couple
  // integrand, where J moves at first order with a boundary 1-2 ulp off; what is left moves J
  // only through the rounding of kernels at boundaries an ulp apart (measured <= 3.1 eps,
  // verification/PERFORMANCE.md 2026-12-20 (2)). The bound is the issue's: 4 eps of the scale.
  // Default (not strict) measured 6.1 eps for J on the fabric path.
  const WarmPaths w;
  const auto a = warm_against_cold(w.paper, w.biaxial, true, true);
  const auto b = warm_against_cold(w.fabric, w.general, true, true);
  const auto c = warm_against_cold(w.paper, w.general, true, true);
  for (const auto* st : {&a, &b, &c}) {
    CHECK(st->s_ulps <= 4.0);
    CHECK(st->J_ulps <= 4.0);
  }
  // κ = 0 on the biaxial path: M = 0, nothing jumps, strict stays warm there
  CHECK(a.warm > a.states / 2);
  WARN("strict: largest warm-cold differences s " << std::max({a.s_ulps, b.s_ulps, c.s_ulps}) << " eps, J "
                                                << std::max({a.J_ulps, b.J_ulps, c.J_ulps}) << " eps; warm "
                                                << a.warm << "/" << a.states << ", " << b.warm << "/" << b.states
                                                << ", " << c.warm << "/" << c.states);
}

TEST_CASE("warm start: modes from the order of the cuts equal the mode rule as roots pass each other",
          "[material][warm]") {
  using namespace gt::core;
  // h_f = σ_f (cos(θ − m_f) − cos w_f): simple roots at m_f ± w_f and no other, as the warm
  // certificate guarantees. One root of h_+ sweeps past both roots of h_- and back out of the
  // contact arc of h_c (no root born or lost, the order of the cuts changing).
  auto put = [](double* h, double m, double w, double sigma) {
    h[0] = -sigma * std::cos(w), h[1] = sigma * std::cos(m), h[2] = sigma * std::sin(m), h[3] = h[4] = 0.0;
  };
  int fast = 0, fallback = 0, orders = 0;
  std::vector<int> last_order;
  for (int step = 0; step <= 400; ++step) {
    double h[15];
    put(h, 2.65, 2.35, -1.0);                    // h_c < 0 (contact) on (0.3, 5.0)
    put(h + 5, 1.2 + 2.0 * step / 400.0, 0.6, 1.0);  // h_+: roots 0.6 .. 2.6 and 1.8 .. 3.8
    put(h + 10, 2.0, 0.5, -1.0);                 // h_-: roots 1.5, 2.5
    const BoundaryData B(h, nullptr);
    double cuts[kMaxCuts];
    CutOwners own;
    int nc = 0;
    for (int f = 0; f < 3; ++f) {
      for (double r : gt::trig_roots(B.poly(f))) own.f[nc] = f, cuts[nc++] = r;
      const auto& u = B.sign_poly(f);
      own.neg0[f] = u[0] + u[1] + u[3] < 0;  // far from 0 here: no rounding question
    }
    REQUIRE(nc == 6);
    std::vector<std::pair<double, int>> sorted;
    for (int i = 0; i < nc; ++i) sorted.push_back({cuts[i], own.f[i]});
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> order;
    for (auto& x : sorted) order.push_back(x.second);
    orders += order != last_order;
    last_order = order;
    RegionList fr, rule;
    ModeBasis bf, br;
    const bool ok = regions_from_signs(kTwoPi, cuts, nc, own, fr, &bf);
    find_regions(B, kTwoPi, cuts, nc, rule, &br);
    ok ? ++fast : ++fallback;
    if (!ok) continue;
    INFO("step " << step);
    REQUIRE(fr.n == rule.n);
    for (int i = 0; i < fr.n; ++i) {
      CHECK(same_bits(fr.r[i].from, rule.r[i].from));
      CHECK(same_bits(fr.r[i].to, rule.r[i].to));
      CHECK(fr.r[i].mode == rule.r[i].mode);
    }
    for (int m = 0; m < 4; ++m) {
      REQUIRE(bf.used[m] == br.used[m]);
      for (int k = 0; k < NB && bf.used[m]; ++k) CHECK(same_bits(bf.B[m][k], br.B[m][k]));
    }
  }
  // h_+'s roots 1.8 + step/200 and 0.6 + step/200 pass h_-'s 2.5 (step 140), 1.5 (180) and 2.5
  // (380): the first order and three changes. At those three steps the two roots meet to
  // rounding, closer than kSignGap: the order is not trusted there and the mode rule decides; at
  // every other step all gaps are >= 1/200 rad, far above kSignGap, so the fast path answers.
  CHECK(orders == 4);
  CHECK(fallback == 3);
  CHECK(fast == 398);
}

TEST_CASE("warm start: root births and deaths, tangencies and jumps fall back to cold", "[material][warm]") {
  const gt::Model m{gt::ModelParams{}};
  gt::ModelParams prm;
  prm.chi = 0.4;
  const gt::Model fabric(prm);
  WarmStats total;
  auto add = [&](const WarmStats& s) {
    total.states += s.states, total.warm += s.warm, total.root_count_changes += s.root_count_changes;
    total.region_changes += s.region_changes, total.degree1_changes += s.degree1_changes;
    total.s_ulps = std::max(total.s_ulps, s.s_ulps), total.J_ulps = std::max(total.J_ulps, s.J_ulps);
    total.theta = std::max(total.theta, s.theta);
  };
  for (bool tangent : {false, true}) {
    // sliding appears as shear grows from 0 (all stick first), then contacts are lost
    add(warm_against_cold(m, path({-1e-3, 0, 0, -1e-3, 0, 0}, {-1e-3, 4e-3, 4e-3, -1e-3, 0, 0}, 300), tangent));
    add(warm_against_cold(m, path({-1e-3, 1e-3, 0, -1e-3, 0, 0}, {6e-3, 1e-3, 0, -1e-3, 0, 0}, 300), tangent));
    // extension through the loss of contact and back (contact regions appear and vanish)
    add(warm_against_cold(fabric, path({-2e-3, 1e-4, 0, 2e-3, 0.1, 0}, {8e-3, -1e-4, 3e-4, 6e-3, -0.1, 0.1}, 300),
                          tangent));
    add(warm_against_cold(fabric, path({8e-3, -1e-4, 3e-4, 6e-3, -0.1, 0.1}, {-2e-3, 1e-4, 0, 2e-3, 0.1, 0}, 300),
                          tangent));
    // big jumps: random states one after another through one workspace
    std::mt19937_64 rng(5);
    std::vector<gt::State> jumps;
    for (int k = 0; k < 200; ++k) jumps.push_back(gt::test::draw(rng, 3 * (k % 2)).q);
    add(warm_against_cold(m, jumps, tangent));
  }
  // the sequences do cross births and deaths of roots (each taken cold, checked per step)
  CHECK(total.root_count_changes > 10);
  CHECK(total.degree1_changes > 0);
  CHECK(total.region_changes > 10);
  CHECK(total.warm < total.states);
  WARN("births and deaths: " << total.warm << " of " << total.states << " warm, " << total.root_count_changes
                             << " births or deaths (degree 2), " << total.degree1_changes << " (degree 1), " << total.region_changes << " of the regions; largest differences s " << total.s_ulps << " eps, J "
                             << total.J_ulps << " eps, boundaries " << total.theta << " rad");
}

TEST_CASE("warm start: a stale or foreign workspace only costs a cold search", "[material][warm]") {
  const gt::Model a{gt::ModelParams{}};
  gt::ModelParams prm;
  prm.mu = 0.2;
  const gt::Model b(prm);
  gt::Workspace ws{};
  const gt::State q{0, 2e-3, 1e-3, -1e-3, 0.2, 0.1};  // curvature: degree-2 boundary functions
  point(a, q, true, &ws);
  const Point w = point(b, q, true, &ws), c = point(b, q, true);
  REQUIRE(w.regions.size() == c.regions.size());
  CHECK(w.info.cold_functions > 0);  // mu changed h_+, h_-: their certificates fail
  // h_c does not depend on mu and may stay warm: the tolerance of warm_against_cold (64 eps of
  // the scale; the boundaries agree to rounding)
  double smax = 0;
  for (int i = 0; i < 4; ++i) smax = std::max(smax, std::abs(c.s[i]));
  for (int i = 0; i < 6; ++i) CHECK(std::abs(w.s[i] - c.s[i]) <= 64 * kEps * smax);
  // garbage marked valid is not trusted (the layout tag)
  gt::Workspace junk{};
  junk.valid = true;
  for (double& d : junk.data) d = 0.5;
  const Point g = point(b, q, true, &junk);
  CHECK(g.info.cold_functions == 3);
  for (int i = 0; i < 6; ++i) CHECK(same_bits(g.s[i], c.s[i]));
}

// ---------------------------------------------------------------- tangent

TEST_CASE("material point: the tangent equals central differences of s (twin test)", "[material][tangent]") {
  gt::ModelParams prm;
  prm.k_s = 300, prm.k_ns = 900, prm.chi = 0.3;
  const gt::Model m(prm);
  const gt::State states[] = {{-1e-3, 2e-3, 1e-3, -2e-3, 0.2, -0.1},
                              {1e-3, -5e-4, 5e-4, -3e-3, 0.0, 0.3},
                              {-2e-3, 1e-3, 1e-3, -1e-3, -0.3, 0.1}};
  for (const auto& q : states) {
    gt::Workspace ws{};
    double s[6], J[36];
    REQUIRE(m.evaluate_point(q.data(), s, J, nullptr, nullptr, &ws) == gt::Status::ok);
    gt::Tangent T;
    for (int i = 0; i < 36; ++i) T[i / 6][i % 6] = J[i];
    const double C = gt::block_scale(T, prm.R);
    double smax = 0;
    for (double v : s) smax = std::max(smax, std::abs(v));
    for (int j = 0; j < 6; ++j) {
      // as tests/test_model.cpp: step 1e-8 of the strain (1e-3) or curvature (0.2) scale;
      // rounding ~50 eps |s| / h plus O(h²) truncation within 1e-6 of the block scale.
      const double h = (j < 4 ? 1e-3 : 0.2) * 1e-8;
      gt::State qp = q, qm = q;
      qp[j] += h, qm[j] -= h;
      double sp[6], sm[6];
      REQUIRE(m.evaluate_point(qp.data(), sp, nullptr, nullptr, nullptr, &ws) == gt::Status::ok);  // warm
      REQUIRE(m.evaluate_point(qm.data(), sm, nullptr, nullptr, nullptr, &ws) == gt::Status::ok);
      for (int i = 0; i < 6; ++i) {
        const double fd = (sp[i] - sm[i]) / (2 * h);
        const double scale = C * (i >= 4 ? prm.R : 1.0) * (j >= 4 ? prm.R : 1.0);
        const double smax_i = i >= 4 ? smax * prm.R : smax;
        INFO("J[" << i << "][" << j << "] = " << J[6 * i + j] << " fd " << fd);
        CHECK(std::abs(fd - J[6 * i + j]) <= 1e-6 * scale + 50 * kEps * smax_i / h);
      }
    }
  }
}

// ---------------------------------------------------------------- no allocation
// A replaced global operator new counts the allocations made while t_counting is set. Under
// AddressSanitizer (the asan preset) the sanitizer's own operator new is kept, and this test
// is not built (its replacement would bypass ASan's allocation checks for the whole binary).
#if defined(__SANITIZE_ADDRESS__)
#define GT_TEST_NO_NEW_REPLACEMENT 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GT_TEST_NO_NEW_REPLACEMENT 1
#endif
#endif

#ifndef GT_TEST_NO_NEW_REPLACEMENT
namespace {
thread_local bool t_counting = false;
thread_local long t_allocations = 0;
}  // namespace

void* operator new(std::size_t n) {
  if (t_counting) ++t_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (t_counting) ++t_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

TEST_CASE("material point: evaluate_point and a batch allocate nothing (the pool once started)", "[material][alloc]") {
  gt::ModelParams prm;
  prm.k_s = 300, prm.k_ns = 900;
  const gt::Model m(prm);
  const auto seq = path({-1e-3, 0, 0, -1e-3, 0, 0}, {1e-3, 3e-3, 2e-3, -3e-3, 0.2, 0.1}, 200);
  const auto biax = path({0, 0, 0, 0, 0, 0}, {2e-3, 0, 0, -4e-3, 0, 0}, 200);
  // the counter itself counts (the check can fail)
  t_counting = true;
  std::vector<double>* probe = new std::vector<double>(3);
  t_counting = false;
  CHECK(t_allocations == 2);
  delete probe;
  t_allocations = 0;
  gt::Workspace ws{};
  gt::Region buf[64];
  double s[6], J[36];
  int warm = 0, multi = 0;
  for (const auto* v : {&seq, &biax})
    for (const auto& q : *v) {
      gt::RegionBuffer rb{buf, 64, 0};
      gt::PointInfo info;
      t_counting = true;
      const gt::Status st1 = m.evaluate_point(q.data(), s, J, &rb, &info, &ws);
      const gt::Status st2 = m.evaluate_point(q.data(), s, nullptr, nullptr, nullptr, nullptr);
      t_counting = false;
      REQUIRE(st1 == gt::Status::ok);
      REQUIRE(st2 == gt::Status::ok);
      warm += info.warm;
      multi += rb.count > 1;
    }
  CHECK(t_allocations == 0);
  CHECK(warm > 0);
  CHECK(multi > 0);
  std::vector<double> qs;
  for (const auto& q : seq) qs.insert(qs.end(), q.begin(), q.end());
  std::vector<double> ss(qs.size());
  gt::Batch b;
  b.n = seq.size(), b.q = qs.data(), b.s = ss.data();
  t_counting = true;
  const gt::Status st = m.evaluate_batch(b);
  t_counting = false;
  CHECK(st == gt::Status::ok);
  CHECK(t_allocations == 0);
  // Two threads: the first call may start the pool's thread (allocates), later calls do not.
  b.threads = 2;
  REQUIRE(m.evaluate_batch(b) == gt::Status::ok);
  t_counting = true;
  const gt::Status st2 = m.evaluate_batch(b);
  t_counting = false;
  CHECK(st2 == gt::Status::ok);
  CHECK(t_allocations == 0);
}
#endif
