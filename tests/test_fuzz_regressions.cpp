// The bugs the fuzzers found (fuzz/README.md), as named cases; and (with the fuzzers' checks)
// their inputs replayed.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "runtime/trig_roots.hpp"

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
