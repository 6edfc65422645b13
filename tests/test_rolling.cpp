// The rolling_limit law (LAWS.md §1, issue 22): the product of modes (tangential × rolling)
// against the referee's independent implementation (verification/reference_rolling.hpp) on the
// hard-case families of this law, and its exact properties (κ = 0 is the paper's law; η_r → ∞
// tends to it). Tolerances are the issue's: σ, μ <= 1e-13 of their scale (MODEL.md's error
// measures, tests/support/compare.hpp), J <= 1e-10 of each block's scale.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "support/compare.hpp"

namespace {

gt::ModelParams rolling(double eta_r) {
  gt::ModelParams p;
  p.law = "rolling_limit";
  p.eta_r = eta_r;
  p.k_s = 300.0;  // k_s ≠ k_ns: the pair of g_± changes at slip boundaries, and M jumps there
  p.k_ns = 900.0;
  return p;
}

struct Result {
  gt::Evaluation ev;
  int rolling_regions = 0;  // regions in roll_plus or roll_minus
};

// fd_step: the referee's central-difference step; 0 uses its default (1e-18).
Result check(const gt::ModelParams& p, const gt::State& q, bool tangent = true, double fd_step = 0) {
  const gt::Model model(p);
  Result r{model.evaluate(q), 0};
  for (const auto& g : r.ev.regions) r.rolling_regions += g.roll != gt::RollMode::stick;
  const auto rp = gt::test::to_ref(p);
  const auto ref = gt::ref::response(rp, q);
  const auto e = gt::test::response_error(r.ev.s, ref, p.R);
  INFO("eta_r " << p.eta_r << " q " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << " " << q[4] << " " << q[5]
                << ": sigma " << e.sigma_rel << " mu " << e.mu_rel << ", " << r.ev.regions.size() << " regions, "
                << r.rolling_regions << " rolling");
  CHECK(e.sigma_rel <= 1e-13);
  CHECK(e.mu_rel <= 1e-13);
  if (tangent) {
    const auto J = fd_step > 0 ? gt::ref::detail::tangent(rp, q, gt::ref::Precision::digits50, fd_step)
                               : gt::ref::tangent(rp, q);
    const double ej = gt::test::tangent_error(r.ev.J, J, p.R);
    INFO("tangent error " << ej);
    CHECK(ej <= 1e-10);
  }
  return r;
}

// The referee's region names for the runtime's regions ("stick roll_plus", ...).
std::string name(const gt::Region& r) { return std::string(gt::mode_name(r.mode)) + " " + gt::roll_mode_name(r.roll); }

// |κ| at which k Δω = 2R k |κ| reaches the cap η_r R |f_initial| at one direction of an
// unstrained sample (every contact at f_n = f_initial, non-sliding: k = k_ns).
double kappa_at_cap(const gt::ModelParams& p) { return p.eta_r * std::abs(p.f_initial_resolved()) / (2.0 * p.k_ns); }

}  // namespace

TEST_CASE("rolling_limit against the referee: random states with curvature", "[rolling][reference]") {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int rolled = 0;
  for (int n = 0; n < 24; ++n) {
    gt::ModelParams p = rolling(std::array{0.02, 0.1, 0.3}[n % 3]);
    p.chi = n % 4 == 0 ? 0.3 : 0.0;
    const double a = 4e-3 * std::abs(U(rng));
    const gt::State q{a * U(rng), a * U(rng), a * U(rng), a * U(rng), 0.4 * U(rng), 0.4 * U(rng)};
    rolled += check(p, q, n < 12).rolling_regions > 0;
  }
  CHECK(rolled >= 12);  // the family exercises the rolling modes, not only the paper's
}

TEST_CASE("rolling_limit: regions are the referee's, product modes named", "[rolling][regions]") {
  const gt::ModelParams p = rolling(0.1);
  const gt::State q{2e-3, 1e-3, -5e-4, -3e-3, 0.3, -0.2};
  const gt::Model model(p);
  const auto ours = model.regions(q);
  const auto ref = gt::ref::regions(gt::test::to_ref(p), q);
  REQUIRE(ours.size() == ref.size());
  int rolling = 0;
  for (size_t i = 0; i < ours.size(); ++i) {
    INFO("region " << i << " [" << ours[i].from << ", " << ours[i].to << ") " << name(ours[i]) << "; referee ["
                   << ref[i].from << ", " << ref[i].to << ") " << ref[i].mode);
    CHECK(name(ours[i]) == ref[i].mode);
    // Roots of the double polynomials: a few ulp of 2π from the exact ones for simple roots.
    CHECK(std::abs(ours[i].from - ref[i].from) <= 1e-13);
    CHECK(std::abs(ours[i].to - ref[i].to) <= 1e-13);
    rolling += ours[i].roll != gt::RollMode::stick;
  }
  CHECK(rolling >= 2);
  // Contact at one direction: the moment is capped in a rolling region, and the referee agrees.
  for (const auto& r : ours) {
    if (r.roll == gt::RollMode::stick) continue;
    const double theta = 0.5 * (r.from + r.to);
    const gt::Contact c = model.contact(q, theta);
    CHECK(c.roll == r.roll);
    CHECK(std::abs(std::abs(c.M) - p.eta_r * p.R * std::abs(c.f_n)) <= 1e-15 * std::abs(c.M));
    const auto pt = gt::ref::detail::contact_point(gt::test::to_ref(p), q, theta > 2 * M_PI ? theta - 2 * M_PI : theta,
                                                   gt::ref::Precision::quad);
    CHECK(pt.mode == name(r));
  }
}

TEST_CASE("rolling_limit hard case: narrow rolling regions", "[rolling][hard]") {
  // Unstrained, with |κ| just above kappa_at_cap: k Δω exceeds the cap in a sector of width
  // ~2√(2δ) around the direction of κ (and its opposite, roll−): 2e-6 rad at δ = 1e-12.
  const gt::ModelParams p = rolling(0.1);
  const double k0 = kappa_at_cap(p);
  for (double d : {1e-3, 1e-6, 1e-9, 1e-12}) {
    const double k = k0 * (1 + d);
    const auto r = check(p, {0, 0, 0, 0, k * 0.6, k * 0.8}, d >= 1e-6);
    CHECK(r.rolling_regions == 2);
  }
}

TEST_CASE("rolling_limit hard case: tangency of g_±", "[rolling][hard]") {
  // |κ| at the cap itself: g_+ touches 0 at its maximum (a double root), and just below and
  // above: the rolling region born or vanishing. The response is continuous there (the
  // region's width ~√δ times an integrand that vanishes at its ends), the tangent too
  // (M − k Δω ~ δ in the sector). A region born on one side only gives s(q + h) − s(q) a term
  // ~h^{3/2}, so the referee's central differences err by ~√h: its default step 1e-18 (1e-18/R
  // in κ) leaves ~5e-9, a step of 1e-30 in 50 digits ~1e-15 (as for the paper's tangency in
  // test_hard_cases).
  const gt::ModelParams p = rolling(0.1);
  const double k0 = kappa_at_cap(p);
  for (double d : {-1e-14, 0.0, 1e-14}) check(p, {0, 0, 0, 0, k0 * (1 + d), 0.0}, true, 1e-30);
}

TEST_CASE("rolling_limit hard case: near loss of contact, every contact rolls", "[rolling][hard][contact]") {
  // The contact family of test_hard_cases (contact survives in sectors ~2√δ wide around
  // θ = π/2, 3π/2, with forces ~δ f_initial) with curvature: there |f_n| is small and
  // k Δω ≠ 0, so every contact rolls (M = ±η_r R |f_n|). Each term of the integrals is
  // ~|f_initial|, their sum ~δ |f_initial|: the compensated path (double-double, rolling cuts
  // and kernels included) must keep 1e-13 down to δ = 1e-12. The tangent with the referee's
  // step 1e-30 (its s has a term ~δ^{3/2}: test_hard_cases' contact family), on fewer δ.
  const gt::ModelParams p = rolling(0.1);
  const double c0 = -p.f_initial_resolved() / (2 * p.R * p.k_n);
  for (double d = 0.5; d >= 0.9e-12; d /= 10) {
    const bool tangent = d > 0.4 || d < 1e-11 || std::abs(d - 5e-6) < 1e-7;
    const auto r = check(p, {1e-2, 0, 0, c0 * (1 - d), 0.3, -0.2}, tangent, 1e-30);
    bool contact = false;
    for (const auto& g : r.ev.regions) {
      INFO("delta " << d << ": " << name(g) << " [" << g.from << ", " << g.to << ")");
      if (d <= 1e-1) CHECK((g.mode == gt::Mode::none || g.roll != gt::RollMode::stick));
      contact |= g.mode != gt::Mode::none;
    }
    CHECK(contact);  // the family keeps a contact sector (not an empty integral)
  }
}

TEST_CASE("rolling_limit hard case: large curvature, the limit active on most of the circle", "[rolling][hard]") {
  for (double eta : {0.02, 0.1}) {
    const gt::ModelParams p = rolling(eta);
    const gt::State q{1e-3, 5e-4, -2e-4, -1e-3, 4.0, -3.0};
    const auto r = check(p, q, true);
    double rolled = 0;
    for (const auto& g : r.ev.regions)
      if (g.roll != gt::RollMode::stick) rolled += g.to - g.from;
    INFO("eta_r " << eta << ": rolling on " << rolled << " rad");
    CHECK(rolled > 0.9 * 2 * M_PI);
  }
}

TEST_CASE("rolling_limit at kappa = 0 is the paper's law, bit for bit", "[rolling][exact]") {
  // Δω = 0 at κ = 0: M_trial = 0 < η_r R |f_n| in every contact, so every contact roll-sticks
  // and the law is the paper's (LAWS.md §1); the runtime skips the rolling condition there and
  // its roll_stick kernels are the paper's (generated from the same expressions).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    gt::ModelParams p = rolling(0.1), paper = p;
    paper.law = "paper";
    p.chi = paper.chi = n % 2 ? 0.3 : 0.0;
    const double a = 8e-3 * std::abs(U(rng));
    const gt::State q{a * U(rng), a * U(rng), a * U(rng), a * U(rng), 0.0, 0.0};
    for (bool allow_reduced : {true, false}) {
      const auto x = gt::Model(p).evaluate(q, true, allow_reduced), y = gt::Model(paper).evaluate(q, true, allow_reduced);
      INFO("state " << n << " allow_reduced " << allow_reduced);
      CHECK(x.s == y.s);
      CHECK(x.J == y.J);
      CHECK(x.reduced_kernel == y.reduced_kernel);
      REQUIRE(x.regions.size() == y.regions.size());
      for (size_t i = 0; i < x.regions.size(); ++i) {
        CHECK(x.regions[i].mode == y.regions[i].mode);
        CHECK(x.regions[i].roll == gt::RollMode::stick);
        CHECK(x.regions[i].from == y.regions[i].from);
      }
    }
  }
}

TEST_CASE("rolling_limit tends to the paper's law as eta_r grows", "[rolling][exact]") {
  // With κ ≠ 0 and contact loss, the rolling zones are the directions next to loss of contact
  // where |f_n| < k|Δω|/(η_r R): a width ∝ 1/η_r in which M differs by at most |k Δω|. So the
  // difference from the paper's law is O(1/η_r): a hundredfold η_r must shrink it at least
  // fiftyfold (2 for the constant of the first-order estimate), and the zones must lie next to
  // loss of contact (their width below 1/η_r rad here).
  const gt::State q{4e-3, 1e-3, 0.0, -2e-3, 0.3, -0.2};
  gt::ModelParams paper = rolling(0.1);
  paper.law = "paper";
  const auto s0 = gt::Model(paper).evaluate(q, false).s;
  double prev = 0;
  for (double eta : {1e2, 1e4, 1e6}) {
    const gt::ModelParams p = rolling(eta);
    const auto ev = gt::Model(p).evaluate(q, false);
    const auto e = gt::test::response_error(ev.s, s0, p.R);
    const double d = std::max(e.sigma_rel, e.mu_rel);
    INFO("eta_r " << eta << ": relative difference from the paper's law " << d);
    CHECK(d > 0);
    if (prev > 0) CHECK(d <= prev / 50);
    prev = d;
    for (size_t i = 0; i < ev.regions.size(); ++i) {
      const auto& g = ev.regions[i];
      if (g.roll == gt::RollMode::stick) continue;
      CHECK(g.to - g.from < 1.0 / eta);
      const auto& before = ev.regions[(i + ev.regions.size() - 1) % ev.regions.size()];
      const auto& after = ev.regions[(i + 1) % ev.regions.size()];
      CHECK((before.mode == gt::Mode::none || after.mode == gt::Mode::none));
    }
  }
  check(rolling(1e6), q, true);
}

TEST_CASE("rolling_limit: warm start and batch equal the cold single calls", "[rolling][material]") {
  // The tangential functions warm, the rolling ones cold (rolling.hpp): along a loading path
  // with curvature the responses equal the cold path's to the rounding of the warm roots
  // (Workspace: a few eps of the scale; 16 eps here), and a batch on 2 threads equals single
  // calls bit for bit.
  const gt::Model m(rolling(0.1));
  gt::Workspace ws;
  constexpr int n = 1100;  // several chunks: evaluate_batch uses a second thread (one per 64 points)
  std::vector<double> q(6 * n), s(6 * n), J(36 * n);
  int warm = 0, rolled = 0;
  for (int i = 0; i < n; ++i) {
    const double t = i / double(n);
    const gt::State qi{2e-3 * t, 1e-3 * t, -4e-4 * t, -3e-3 * t, 0.4 * t, -0.3 * t};
    std::copy(qi.begin(), qi.end(), q.begin() + 6 * i);
    double sw[6], Jw[36], sc[6], Jc[36];
    gt::PointInfo info;
    gt::Region buf[64];
    gt::RegionBuffer rb{buf, 64, 0};
    REQUIRE(m.evaluate_point(qi.data(), sw, Jw, nullptr, &info, &ws) == gt::Status::ok);
    REQUIRE(m.evaluate_point(qi.data(), sc, Jc, &rb) == gt::Status::ok);
    warm += info.warm;
    for (int k = 0; k < rb.count; ++k) rolled += buf[k].roll != gt::RollMode::stick;
    double ns = 0;
    for (int k = 0; k < 6; ++k) ns = std::max(ns, std::abs(sc[k]));
    for (int k = 0; k < 6; ++k) CHECK(std::abs(sw[k] - sc[k]) <= 16 * 0x1p-52 * ns);
  }
  CHECK(warm > n / 2);
  CHECK(rolled > 0);
  gt::Batch b;
  b.n = n;
  b.q = q.data();
  b.s = s.data();
  b.J = J.data();
  b.threads = 2;
  REQUIRE(m.evaluate_batch(b) == gt::Status::ok);
  for (int i = 0; i < n; i += 7) {
    double sc[6], Jc[36];
    REQUIRE(m.evaluate_point(q.data() + 6 * i, sc, Jc) == gt::Status::ok);
    for (int k = 0; k < 6; ++k) CHECK(s[6 * i + k] == sc[k]);
    for (int k = 0; k < 36; ++k) CHECK(J[36 * i + k] == Jc[k]);
  }
}
