// The fuzzers' inputs without libFuzzer: every file of fuzz/corpus/<target>/ (the seeds) and
// fuzz/regressions/<target>/ (inputs that once failed) goes through the fuzzer's own check
// (fuzz/fuzz_checks.hpp). Then the bugs the fuzzers found, as named cases (fuzz/README.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "fuzz/fuzz_checks.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

using Check = void (*)(const uint8_t*, size_t);

// Every regular file of both directories of the target, sorted; the seed corpus must be there.
void replay(const std::string& target, Check check) {
  const fs::path fuzz = fs::path(GT_SOURCE_DIR) / "fuzz";
  std::vector<fs::path> files;
  size_t seeds = 0;
  for (const char* dir : {"corpus", "regressions"}) {
    const fs::path d = fuzz / dir / target;
    if (!fs::is_directory(d)) continue;
    for (const auto& e : fs::directory_iterator(d))
      if (e.is_regular_file()) {
        files.push_back(e.path());
        if (std::string(dir) == "corpus") ++seeds;
      }
  }
  std::sort(files.begin(), files.end());
  REQUIRE(seeds >= 5);
  for (const auto& f : files) {
    const std::string bytes = gt::test::slurp(f);
    INFO(fs::relative(f, fuzz).string() << " (" << bytes.size() << " bytes)");
    CHECK_NOTHROW(check(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
  }
}

constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace

TEST_CASE("fuzz_scene: corpus and regressions pass the fuzzer's check", "[fuzz]") {
  replay("fuzz_scene", gt::fuzz::check_scene);
}

TEST_CASE("fuzz_evaluate: corpus and regressions pass the fuzzer's check", "[fuzz]") {
  replay("fuzz_evaluate", gt::fuzz::check_evaluate);
}

TEST_CASE("fuzz_regions: corpus and regressions pass the fuzzer's check", "[fuzz]") {
  replay("fuzz_regions", gt::fuzz::check_regions);
}

TEST_CASE("fuzz found: a response that overflows double is refused by name", "[fuzz][model]") {
  gt::ModelParams p;
  p.R = 5e-324;  // valid (> 0), absurd: the prefactor N/(2π²R(1+ν)) overflows
  const gt::Model m(p);
  CHECK_THROWS_MATCHES(m.evaluate({0, 0, 0, 0, 0, 0}), std::invalid_argument,
                       Catch::Matchers::Predicate<std::invalid_argument>([](const std::invalid_argument& e) {
                         const std::string s = e.what();
                         return s.find("response s11 = -inf is not finite") != std::string::npos &&
                                s.find("R = 5e-324") != std::string::npos && s.find("e11 = 0") != std::string::npos;
                       }));
  // A shear strain of 1e303 overflows the boundary functions: no mode decided on inf.
  CHECK_THROWS_WITH(gt::Model(gt::ModelParams{}).evaluate({0, 1e303, 0, 0, 0, 0}),
                    Contains("boundary function h_c coefficient") && Contains("e12 = 1e+303"));
}

TEST_CASE("fuzz found: only the tangent overflows, the response alone is returned", "[fuzz][model]") {
  gt::ModelParams p;
  p.R = 9.94112505261573e-310;
  p.law = "cohesive";
  p.f_initial = -3.164358384036942e-304;
  const gt::Model m(p);
  const gt::State q{0.007598876953125, 0, 0, 0, 3.0517578125e-05, 7.922816251426434e+28};
  const auto ev = m.evaluate(q, false);
  for (double v : ev.s) CHECK(std::isfinite(v));
  CHECK_THROWS_WITH(m.evaluate(q, true), Contains("tangent d") && Contains("is not finite in double"));
}

TEST_CASE("fuzz found: the mirror of a region narrower than ulp(pi) is no empty region", "[fuzz][regions]") {
  // κ = 0, χ = 0: the pattern on [0, π) is repeated at θ + π; a region [0, 1.7e-21) maps to the
  // empty [π, π), which was returned (to == from), between neighbours that sorted at the same from.
  const auto ev = gt::Model(gt::ModelParams{}).evaluate({0, 2305843009213693952.0, 0, 0, 0, 0}, false);
  REQUIRE(ev.reduced_kernel);
  REQUIRE(ev.regions.size() > 1);
  double width = 0;
  for (size_t i = 0; i < ev.regions.size(); ++i) {
    const auto& r = ev.regions[i];
    const auto& next = ev.regions[(i + 1) % ev.regions.size()];
    CHECK(r.to > r.from);
    CHECK(next.mode != r.mode);
    CHECK(std::abs(std::fmod(r.to, kTwoPi) - next.from) <= 1e-15 * kTwoPi);
    width += r.to - r.from;
  }
  CHECK(std::abs(width - kTwoPi) <= 1e-14);
}

TEST_CASE("fuzz found: the subdivision fallback sees an extremum just below 2 pi", "[fuzz][trig_roots]") {
  // h' = 103 sin θ + c2 cos θ vanishes at θ = −c2/103, inside [fl(2π), 2π) for 0 < c2 < 2.5e-14:
  // between the last subdivision interval and the first one; the maximum of h was missed and
  // with it the sign changes of h.
  for (double c2 : {1e-20, 1e-300, 2.03e-322}) {
    for (const gt::TrigPoly2& c : {gt::TrigPoly2{-32, -103, c2, 0, 0}, gt::TrigPoly2{-32, 0, 0, -103, c2}}) {
      INFO("c = {" << c[0] << ", " << c[1] << ", " << c[2] << ", " << c[3] << ", " << c[4] << "}");
      const auto main = gt::trig_roots(c);
      const auto sub = gt::detail::trig_roots_subdivision(c);
      REQUIRE(main.size() == (c[3] != 0 ? 4u : 2u));
      REQUIRE(sub.size() == main.size());
      for (size_t k = 0; k < main.size(); ++k) CHECK(std::abs(sub[k] - main[k]) <= 1e-15);
    }
  }
}

TEST_CASE("fuzz found: no hang when the non-constant coefficients are subnormal", "[fuzz][trig_roots]") {
  // After the power-of-two normalisation these are subnormal, the subdivision's rounding bounds
  // underflowed and it subdivided without end. |c0| > 2 Σ|c_k|: no roots.
  CHECK(gt::trig_roots({66, 6e-322, 0, 3e-322, 0}).empty());
  CHECK(gt::detail::trig_roots_subdivision({66, 6e-322, 0, 3e-322, 0}).empty());
  CHECK(gt::trig_roots({-1.5, 0, 1e-310, 1e-310, 0}).empty());
}

TEST_CASE("fuzz found: the subdivision keeps every split point near a triple zero of h'", "[fuzz][trig_roots]") {
  // c1 = 4 c3 exactly: h' = −c1 sin θ (1 + cos θ) + 2 c4 cos 2θ has a (near) triple zero at π,
  // which leaves ~2 split points per dyadic level of the subdivision: more than the 32 the list
  // held, so the split point at θ = 0 was dropped and both roots of h were missed.
  const gt::TrigPoly2 c{0, 5794984624128, 0, 1448746156032, -0.000396728515625};
  const auto main = gt::trig_roots(c);
  const auto sub = gt::detail::trig_roots_subdivision(c);
  REQUIRE(main.size() == 2);  // cos θ = (√6 − 2)/2 (c4 ≈ 0): θ ≈ 1.3441, 4.9391
  REQUIRE(sub.size() == 2);
  for (size_t k = 0; k < 2; ++k) CHECK(std::abs(sub[k] - main[k]) <= 1e-15);
  CHECK(std::abs(main[0] - std::acos((std::sqrt(6.0) - 2) / 2)) <= 1e-15);
}
