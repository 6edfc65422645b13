// The evaluation methods of runtime/methods/quadrature.hpp and `shearband eval --method/--batch`:
// each quadrature against the 50-digit referee, the fixed sums' exactness and convergence, the
// central-difference J, and the batch interface's output and errors.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "support/compare.hpp"
#include "support/process.hpp"
#include "support/sampling.hpp"

using gt::test::shearband;

namespace {

double sigma_error(const gt::Model& model, const gt::State& q, const std::string& method) {
  const auto got = gt::evaluate_method(model, q, gt::MethodSpec::parse(method), false).s;
  const auto ref = gt::ref::response(gt::test::to_ref(model.params()), q, gt::ref::Precision::digits50);
  return gt::test::response_error(got, ref, model.params().R).sigma_rel;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace

TEST_CASE("method names parse, round-trip and reject bad text with the allowed forms", "[methods]") {
  for (const char* text : {"closed-form", "closed-form-general", "gauss-kronrod:1e-08", "tanh-sinh:1e-12", "fixed:720",
                           "multiprecision"})
    CHECK(gt::MethodSpec::parse(text).name() == text);
  CHECK(gt::MethodSpec::parse("gauss-kronrod").tol == 1e-10);
  CHECK(gt::MethodSpec::parse("fixed").n == 360);
  auto message = [](const std::string& text) {
    try {
      gt::MethodSpec::parse(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  CHECK(message("simpson") ==
        "--method 'simpson' is unknown; allowed: closed-form | closed-form-general | gauss-kronrod[:TOL] | "
        "tanh-sinh[:TOL] | fixed[:N] | multiprecision");
  CHECK(message("gauss-kronrod:0") == "--method gauss-kronrod:0: '0' must be a number in [1e-16, 0.1]");
  CHECK(message("tanh-sinh:nan") == "--method tanh-sinh:nan: 'nan' must be a number in [1e-16, 0.1]");
  CHECK(message("fixed:3") == "--method fixed:3: '3' must be a number in [4, 1e+07]");
  CHECK(message("fixed:36.5") == "--method fixed:36.5: N = '36.5' must be an integer");
  CHECK(message("closed-form:2") == "--method closed-form:2: closed-form takes no ':' argument");
}

TEST_CASE("adaptive quadratures on the regions agree with the 50-digit referee", "[methods]") {
  // Tolerance: each rule is asked for 1e-10 relative to the max-norm of each region's
  // integral; over up to 8 regions, 4 components (2-norm) and moderate cancellation between
  // regions, 1e-9 of ‖σ‖ is the bound the request implies with a 6x margin.
  std::mt19937_64 rng(3);
  for (int i = 0; i < 24; ++i) {
    const auto sample = gt::test::draw(rng, i);
    const gt::Model model(sample.p);
    INFO("state " << i << " (" << sample.kind << ")");
    CHECK(sigma_error(model, sample.q, "gauss-kronrod:1e-10") <= 1e-9);
    CHECK(sigma_error(model, sample.q, "tanh-sinh:1e-10") <= 1e-9);
  }
}

TEST_CASE("fixed direction sums: exact for full contact, converging with N otherwise", "[methods]") {
  // In full contact (one stick region) the integrand is a trigonometric polynomial of degree
  // <= 6 (MODEL.md §5), which the N-point midpoint rule integrates exactly for N > 6: the
  // error is rounding of a 36-term sum (~36 eps).
  gt::ModelParams p;
  p.chi = 0.5;
  const gt::Model model(p);
  const gt::State compressed{-2e-3, 1e-4, -5e-5, -2.5e-3, 2e-3 / p.R, -1e-3 / p.R};
  REQUIRE(model.regions(compressed).size() == 1);
  CHECK(sigma_error(model, compressed, "fixed:36") <= 36 * 0x1p-52);
  // With mode boundaries, w has kinks (and jumps if k_s != k_ns) that the rule does not see:
  // error O(1/N) to O(1/N²), so ten times the directions gain at least a factor 5.
  const gt::Model paper{gt::ModelParams{}};
  const gt::State extended{6e-3, 1e-3, -1e-3, -6e-3, 0, 0};
  REQUIRE(paper.regions(extended).size() == 8);
  const double e360 = sigma_error(paper, extended, "fixed:360"), e3600 = sigma_error(paper, extended, "fixed:3600");
  CHECK(e360 > 1e-8);  // the rule really is inexact here
  CHECK(e3600 <= e360 / 5);
}

TEST_CASE("a quadrature's central-difference J matches the generated tangent", "[methods][tangent]") {
  // Error budget of the differences (quadrature.cpp): truncation ~ (step/scale)² = 1e-12 and
  // the rule's noise tol/step = 1e-12/1e-6 = 1e-6 relative to the block scale.
  std::mt19937_64 rng(8);
  for (int i = 0; i < 6; ++i) {
    const auto sample = gt::test::draw(rng, i);
    const gt::Model model(sample.p);
    const auto J = gt::evaluate_method(model, sample.q, gt::MethodSpec::parse("gauss-kronrod:1e-12"), true).J;
    const auto ev = model.evaluate(sample.q);
    std::array<std::array<double, 6>, 6> ref{};
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) ref[r][c] = ev.J[r][c];
    INFO("state " << i << " (" << sample.kind << ")");
    CHECK(gt::test::tangent_error(J, ref, sample.p.R) <= 1e-6);
  }
}

TEST_CASE("shearband eval --method prints the method and agrees across methods", "[methods][cli]") {
  const std::string state = "--strain 0.001,0.0002,-0.0001,-0.002 --curvature 3,1";
  const auto cf = shearband("eval " + state);
  const auto mp = shearband("eval " + state + " --method multiprecision");
  REQUIRE(cf.status == 0);
  REQUIRE(mp.status == 0);
  CHECK_THAT(cf.out, Catch::Contains("\"method\": \"closed-form\""));
  CHECK_THAT(mp.out, Catch::Contains("\"method\": \"multiprecision\""));
  CHECK_THAT(mp.out, Catch::Contains("\"tangent_source\": \"50-digit central differences"));
  // σ11 of both to 12 digits (the closed form is within ~1e-14 of the referee)
  CHECK_THAT(cf.out, Catch::Contains("\"stress\": [[-128247.465908138"));
  CHECK_THAT(mp.out, Catch::Contains("\"stress\": [[-128247.465908138"));
  const auto fx = shearband("eval " + state + " --method fixed:720 --no-tangent");
  REQUIRE(fx.status == 0);
  CHECK_THAT(fx.out, Catch::Contains("\"integrand_calls\": 720"));
  CHECK_THAT(fx.out, !Catch::Contains("\"tangent\"") && !Catch::Contains("\"regions\""));
  const auto bad = shearband("eval --method gauss-kronrod:1");
  CHECK(bad.status == 2);
  CHECK(bad.out.empty());
  CHECK(bad.err == "shearband: error: --method gauss-kronrod:1: '1' must be a number in [1e-16, 0.1]\n");
}

TEST_CASE("shearband eval --batch: one JSON line per state, errors per line or for the whole file", "[methods][cli]") {
  const std::string good = write_temp("gt_batch_good", "# e11 e12 e21 e22 k1 k2\n0.001 0.0002 -0.0001 -0.002 3 1\n\n"
                                                       "0,0,0,0,0,0   # zero strain\n");
  auto r = shearband("eval --batch " + good + " --no-tangent");
  REQUIRE(r.status == 0);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 2);
  CHECK_THAT(r.out, Catch::StartsWith("{\"line\": 2, \"state\": [0.001, 2e-04, -1e-04, -0.002, 3, 1], \"stress\": [["));
  CHECK_THAT(r.out, Catch::Contains("{\"line\": 4, \"state\": [0, 0, 0, 0, 0, 0], \"stress\": [[-137662.99536"));

  // A malformed line stops the whole batch before any output.
  const std::string short_line = write_temp("gt_batch_short", "0 0 0 0 0 0\n1e-3 0 0 -1e-3 0\n");
  r = shearband("eval --batch " + short_line);
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(r.err == "shearband: error: --batch " + short_line +
                     " line 2: expected 6 numbers (e11 e12 e21 e22 k1 k2), got 5 ('1e-3 0 0 -1e-3 0')\n");
  const std::string word = write_temp("gt_batch_word", "0 0 0 zero 0 0\n");
  r = shearband("eval --batch " + word);
  CHECK(r.status == 2);
  CHECK(r.err == "shearband: error: --batch " + word + " line 1: field 4 'zero' is not a number\n");
  r = shearband("eval --batch /nonexistent/states.txt");
  CHECK(r.status == 2);
  CHECK(r.err == "shearband: error: --batch /nonexistent/states.txt: cannot open the file\n");
  r = shearband("eval --batch " + good + " --strain 0,0,0,0");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("give no --strain or --curvature"));

  // A state outside the model's range is reported on its own line; the others still run.
  const std::string mixed = write_temp("gt_batch_mixed", "0 0 0 0 0 0\n0.5 0 0 0.5 0 0\n");
  r = shearband("eval --batch " + mixed + " --no-tangent");
  CHECK(r.status == 3);
  CHECK_THAT(r.out, Catch::Contains("{\"line\": 1,") && Catch::Contains("\"stress\""));
  CHECK_THAT(r.out, Catch::Contains("{\"line\": 2, \"state\": [0.5, 0, 0, 0.5, 0, 0], \"error\": \"state void ratio nu = 1.5"));
  CHECK(r.err == "shearband: error: 1 of the batch states failed (see their \"error\" lines)\n");

  // --output: all or nothing.
  const auto out = std::filesystem::temp_directory_path() / ("gt_batch_out_" + std::to_string(::getpid()) + ".jsonl");
  r = shearband("eval --batch " + good + " --output " + out.string());
  CHECK(r.status == 0);
  CHECK(r.out.empty());
  CHECK(std::count(std::istreambuf_iterator<char>(std::ifstream(out).rdbuf()), {}, '\n') == 2);
  std::filesystem::remove(out);
  r = shearband("eval --batch " + short_line + " --output " + out.string());
  CHECK(r.status == 2);
  CHECK(!std::filesystem::exists(out));
  for (const auto& f : {good, short_line, word, mixed}) std::filesystem::remove(f);
}
