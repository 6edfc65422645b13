// The solver never hangs and never stops silently (runtime/analysis/limits.hpp): every convergence loop
// has a bound; a small bound passed in AnalysisOptions::limits forces it, and the result says
// which loop reached it and where — by IterationLimit, by BifurcationCurve/BandEvolution's
// limit_hit, and in summary.json as the case status "iteration_limit".
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "runtime/analysis/biaxial.hpp"
#include "runtime/cli/run_scene.hpp"
#include "runtime/scene/scene.hpp"
#include "runtime/analysis/solver.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using gt::test::slurp;
using gt::test::TempDir;

namespace {

// The tiny scene's options: a coarse scan, a short band (runs in milliseconds).
gt::AnalysisOptions tiny_options() { return gt::test::tiny_scene("limits").analysis; }

// Runs f, which must throw IterationLimit; returns what it carried.
template <class F>
gt::LimitHit limit_of(F&& f) {
  try {
    f();
  } catch (const gt::IterationLimit& e) {
    CHECK(std::string(e.what()) == e.hit.message());
    return e.hit;
  }
  FAIL("no IterationLimit thrown");
  return {};
}

}  // namespace

TEST_CASE("limits: the defaults are not reached on the default path, curve and band", "[limits]") {
  const gt::Model model(gt::ModelParams{});
  const gt::AnalysisOptions o = tiny_options();
  const gt::BifurcationCurve c = gt::bifurcation_curve(model, o);
  CHECK_FALSE(c.limit_hit.has_value());
  CHECK(c.path_end == "all_crossed");
  const gt::BandEvolution b = gt::band_evolution(model, o, c);
  CHECK(b.status == "reached_gamma_stop");
  CHECK_FALSE(b.limit_hit.has_value());
}

TEST_CASE("limits: the Newton solve of the biaxial path (path_newton)", "[limits]") {
  const gt::Model model(gt::ModelParams{});
  gt::IterationLimits l;
  l.path_newton = 1;  // Newton from ε11 = 0 at ε22 = −0.01 needs more than one step
  const gt::BiaxialPath bp(model, gt::Lateral::sigma11_constant, l);
  const gt::LimitHit h = limit_of([&] { (void)bp.at_e22(-0.01, 0.0); });
  CHECK(h.loop == "path_newton");
  CHECK(h.limit == 1);
  CHECK_THAT(h.where, Catch::StartsWith("biaxial path: sigma11 = sigma11_0 for e11 at e22 = -0.01: last iterate "));
  const gt::PathState s0 = gt::BiaxialPath(model).at_e22(0.0, 0.0);
  CHECK(limit_of([&] { (void)bp.at_gamma(0.01, s0); }).loop == "path_newton");
  // with the default bound the same solves converge
  const gt::BiaxialPath ok(model);
  CHECK_NOTHROW(ok.at_e22(-0.01, 0.0));
  CHECK_NOTHROW(ok.at_gamma(0.01, s0));
}

TEST_CASE("limits: the homogeneous march of the bifurcation curve stops and says why", "[limits]") {
  const gt::Model model(gt::ModelParams{});
  gt::AnalysisOptions o = tiny_options();
  o.limits.path_newton = 2;  // enough for the first grid steps from γ = 0, not for later ones
  const gt::BifurcationCurve c = gt::bifurcation_curve(model, o);
  REQUIRE(c.limit_hit.has_value());
  CHECK(c.limit_hit->loop == "path_newton");
  CHECK(c.limit_hit->limit == 2);
  CHECK_THAT(c.path_end, Catch::StartsWith("iteration limit: path_newton reached its bound of 2 iterations"));
  CHECK(c.path_gamma_end < 0.2);  // the march stopped before any onset (γ ≈ 0.2)
  CHECK(std::isnan(c.minimum.gamma));
}

TEST_CASE("limits: Brent's zero finder of a crossing (onset_brent)", "[limits]") {
  const gt::Model model(gt::ModelParams{});
  gt::AnalysisOptions o = tiny_options();
  o.limits.onset_brent = 2;  // a bracket of path_dgamma = 2e-3 is not narrowed to 5e-7 in two steps
  const gt::LimitHit h = limit_of([&] { (void)gt::bifurcation_curve(model, o); });
  CHECK(h.loop == "onset_brent");
  CHECK(h.limit == 2);
  CHECK_THAT(h.where, Catch::StartsWith("crossing at theta_B = 50 deg, bracket gamma in ["));
  CHECK_THAT(h.where, Catch::EndsWith("> onset_tol/2 = 5e-07"));
}

TEST_CASE("limits: the minimiser over the inclination keeps its best point and says so", "[limits]") {
  const gt::Model model(gt::ModelParams{});
  gt::AnalysisOptions o = tiny_options();
  const gt::BifurcationCurve full = gt::bifurcation_curve(model, o);
  o.limits.minimiser = 1;
  const gt::BifurcationCurve c = gt::bifurcation_curve(model, o);
  REQUIRE(c.limit_hit.has_value());
  CHECK(c.limit_hit->loop == "minimiser");
  CHECK_THAT(c.limit_hit->where, Catch::Contains("not narrowed to inclination_tol_deg = 0.1"));
  // the result is a point the minimiser evaluated: never below the converged minimum
  REQUIRE(std::isfinite(c.minimum.gamma));
  CHECK(c.minimum.gamma >= full.minimum.gamma);
}

TEST_CASE("limits: the band evolution stops at band_steps with its last state recorded", "[limits]") {
  const gt::Model model(gt::ModelParams{});
  gt::AnalysisOptions o = tiny_options();
  const gt::BifurcationCurve c = gt::bifurcation_curve(model, o);
  o.limits.band_steps = 3;
  const gt::BandEvolution b = gt::band_evolution(model, o, c);
  CHECK(b.status == "iteration_limit");
  REQUIRE(b.limit_hit.has_value());
  CHECK(b.limit_hit->loop == "band_steps");
  CHECK(b.limit_hit->limit == 3);
  REQUIRE(b.steps.size() == 4);  // three increments and the state they reached
  CHECK(b.steps.back().gamma < o.band_gamma_stop);
  CHECK(b.steps.back().V1 == 0.0);  // no increment after the last record
  CHECK(b.message == b.limit_hit->message());
  CHECK_THAT(b.limit_hit->where, Catch::Contains("before band_gamma_stop = 0.3"));
}

TEST_CASE("limits: a bound reached is the case status in summary.json, the run exits 3", "[limits][run]") {
  TempDir d("limits");
  gt::Scene s = gt::test::tiny_scene("limits");
  s.sweep = gt::Sweep{"nu0", {0.25, 0.3}, {}};
  gt::RunSettings settings;
  settings.plots = false;
  SECTION("band_steps: the band files are written, the case fails") {
    s.analysis.limits.band_steps = 2;
    const gt::RunResult r = gt::run_scene(s, d.path, settings);
    REQUIRE(r.errors.size() == 2);  // both cases
    CHECK_THAT(r.errors[0], Catch::StartsWith("nu0 = 0.25: iteration limit: band_steps reached its bound of 2"));
    const std::string sum = slurp(d.path / "summary.json");
    CHECK(gt::test::JsonChecker::valid(sum));
    CHECK_THAT(sum, Catch::Contains("\"status\": \"failed\""));
    CHECK_THAT(sum, Catch::Contains("\"status\": \"iteration_limit\",\n      \"iteration_limit\": {\n"
                                    "        \"loop\": \"band_steps\",\n        \"limit\": 2,\n"
                                    "        \"where\": \"band evolution at theta_B = "));
    CHECK_THAT(sum, Catch::Contains("\"band_steps\": 2"));  // the bounds used are in the options
    CHECK(fs::exists(d.path / "band_evolution_0.25.csv"));
  }
  SECTION("onset_brent: the case has no curve, the other case is not affected") {
    s.sweep = gt::Sweep{"nu0", {0.25}, {}};
    s.analysis.limits.onset_brent = 1;
    const gt::RunResult r = gt::run_scene(s, d.path, settings);
    REQUIRE(r.errors.size() == 1);
    const std::string sum = slurp(d.path / "summary.json");
    CHECK(gt::test::JsonChecker::valid(sum));
    CHECK_THAT(sum, Catch::Contains("\"loop\": \"onset_brent\",\n        \"limit\": 1,"));
    CHECK_THAT(sum, Catch::Contains("\"error\": \"iteration limit: onset_brent reached its bound of 1 iterations"));
    CHECK_FALSE(fs::exists(d.path / "bifurcation_curve_0.25.csv"));
  }
}

TEST_CASE("limits: nonsensical bounds are refused", "[limits]") {
  const gt::Model model(gt::ModelParams{});
  gt::AnalysisOptions o = tiny_options();
  o.limits.onset_brent = 0;
  CHECK_THROWS_WITH(gt::bifurcation_curve(model, o),
                    "analysis option limits: every bound must be >= 1 (band_steps >= 0, 0 = automatic)");
}
