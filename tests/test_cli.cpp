// The scripting interface `shearband eval`: output shape and bad-input errors.
#include <catch2/catch.hpp>

#include "support/process.hpp"

using gt::test::shearband;

TEST_CASE("shearband eval prints the documented JSON keys", "[cli]") {
  const auto r = shearband("eval --strain 0.001,0.0002,-0.0001,-0.002 --curvature 3,1 --set mu=0.4");
  REQUIRE(r.status == 0);
  for (const char* key : {"\"stress\": [[", "\"couple_stress\": [", "\"tangent\": [[", "\"regions\": [",
                          "\"from\": ", "\"to\": ", "\"mode\": \"", "\"parameters\": {", "\"mu\": 0.4",
                          "\"f_initial_source\""})
    CHECK_THAT(r.out, Catch::Contains(key));
}

TEST_CASE("shearband eval at zero strain prints the isotropic initial stress", "[cli]") {
  const auto r = shearband("eval --strain 0,0,0,0 --curvature 0,0");
  REQUIRE(r.status == 0);
  // N(0.25) f_initial / (2π R 1.25) = -137662.995364359 N/m (closed form, see test_model)
  CHECK_THAT(r.out, Catch::Contains("\"stress\": [[-137662.99536"));
  CHECK_THAT(r.out, Catch::Contains("\"mode\": \"stick\""));
}

TEST_CASE("bad input: clear error naming the value and range, non-zero exit", "[cli]") {
  auto r = shearband("eval --set mu=-1");
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("mu = -1") && Catch::Contains(">= 0"));
  CHECK(r.out.empty());
  r = shearband("eval --strain 1,2,3");
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("--strain needs 4"));
  r = shearband("eval --set nu0=0.6");
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("nu0 = 0.6"));
  r = shearband("eval --set bogus=1");
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("unknown parameter 'bogus'"));
}
