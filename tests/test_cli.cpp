// The scripting interface `shearband eval`: output shape and bad-input errors.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace {
struct Run {
  int status;
  std::string out, err;
};
Run run(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid());
  const auto o = dir / ("gt_cli_out_" + tag), e = dir / ("gt_cli_err_" + tag);
  const std::string cmd = std::string(GT_SHEARBAND_EXE) + " " + args + " > " + o.string() + " 2> " + e.string();
  const int rc = std::system(cmd.c_str());
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  Run r{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(o), slurp(e)};
  std::filesystem::remove(o);
  std::filesystem::remove(e);
  return r;
}
}  // namespace

TEST_CASE("shearband eval prints the documented JSON keys", "[cli]") {
  const Run r = run("eval --strain 0.001,0.0002,-0.0001,-0.002 --curvature 3,1 --set mu=0.4");
  REQUIRE(r.status == 0);
  for (const char* key : {"\"stress\": [[", "\"couple_stress\": [", "\"tangent\": [[", "\"regions\": [",
                          "\"from\": ", "\"to\": ", "\"mode\": \"", "\"parameters\": {", "\"mu\": 0.4",
                          "\"f_initial_source\""})
    CHECK_THAT(r.out, Catch::Contains(key));
}

TEST_CASE("shearband eval at zero strain prints the isotropic initial stress", "[cli]") {
  const Run r = run("eval --strain 0,0,0,0 --curvature 0,0");
  REQUIRE(r.status == 0);
  // N(0.25) f_initial / (2π R 1.25) = -137662.995364359 Pa (closed form, see test_model)
  CHECK_THAT(r.out, Catch::Contains("\"stress\": [[-137662.99536"));
  CHECK_THAT(r.out, Catch::Contains("\"mode\": \"stick\""));
}

TEST_CASE("bad input: clear error naming the value and range, non-zero exit", "[cli]") {
  Run r = run("eval --set mu=-1");
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("mu = -1") && Catch::Contains(">= 0"));
  CHECK(r.out.empty());
  r = run("eval --strain 1,2,3");
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("--strain needs 4"));
  r = run("eval --set nu0=0.6");
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("nu0 = 0.6"));
  r = run("eval --set bogus=1");
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("unknown parameter 'bogus'"));
}
