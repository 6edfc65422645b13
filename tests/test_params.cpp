// Parameter validation: every violation names the value and the allowed range.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "gt/model.hpp"
#include "runtime/core/text.hpp"

namespace {
// validate()'s message ("" when p is valid).
std::string validate_error(const gt::ModelParams& p) {
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
std::string error_of(const std::string& name, const std::string& value) {
  gt::ModelParams p;
  p.set(name, value);
  return validate_error(p);
}
}  // namespace

TEST_CASE("paper defaults are valid and f_initial follows (3.2) as printed", "[params]") {
  gt::ModelParams p;
  REQUIRE_NOTHROW(p.validate());
  CHECK(p.f_initial_resolved() == Approx(-0.05 * 4e7 * 0.005 / (2 * std::numbers::pi)).epsilon(1e-15));
  p.set("f_initial", "-2000");
  CHECK(p.f_initial_resolved() == -2000.0);
}

TEST_CASE("each out-of-range parameter is refused with its name, value and range", "[params]") {
  struct Case { const char* name; const char* value; const char* range; };
  const Case cases[] = {{"R", "0", "> 0"},          {"k_n", "-1", "> 0"},      {"k_t", "0", "> 0"},
                        {"k_s", "-1e-3", ">= 0"},   {"k_ns", "-5", ">= 0"},    {"mu", "-0.1", ">= 0"},
                        {"g", "-0.01", ">= 0"},     {"chi", "1", "in [0, 1)"}, {"chi", "-0.5", "in [0, 1)"},
                        {"nu0", "0.05", "in [0.10265"}, {"nu0", "0.45", "in [0.10265"}, {"f_c", "-1", ">= 0"},
                        {"f_initial", "10", "<= 0"}, {"R", "inf", "finite"}, {"mu", "nan", "finite"},
                        // LAWS.md's ranges, checked before whether law paper uses them
                        {"eta_r", "-1", ">= 0"},    {"E_p", "0", "> 0"},       {"nu_p", "0.5", "in [0, 0.5)"},
                        {"nu_p", "-0.1", "in [0, 0.5)"}};
  for (const auto& c : cases) {
    const std::string msg = error_of(c.name, c.value);
    INFO(c.name << " = " << c.value << ": '" << msg << "'");
    CHECK_THAT(msg, Catch::Contains(std::string("parameter ") + c.name + " = "));
    CHECK_THAT(msg, Catch::Contains(c.range));
  }
}

TEST_CASE("unknown parameter names and unparsable values are errors", "[params]") {
  gt::ModelParams p;
  CHECK_THROWS_WITH(p.set("kn", "1"), Catch::Contains("unknown parameter 'kn'"));
  CHECK_THROWS_WITH(p.set("mu", "0.5x"), Catch::Contains("'0.5x' is not a number"));
  p.set("law", "nonsense");
  CHECK_THROWS_WITH(gt::Model(p), Catch::Contains("law = 'nonsense' is unknown"));
}

TEST_CASE("coordination number (3.23) spans 6..0 over the valid void-ratio range", "[params]") {
  // Closed-form limits; 1e-13 absolute covers the rounding of the π√3 terms.
  CHECK(std::abs(gt::coordination_number(gt::nu_min()) - 6.0) < 1e-13);
  CHECK(std::abs(gt::coordination_number(gt::nu_max())) < 1e-13);
  CHECK(gt::nu_min() == Approx(0.1027).margin(1e-4));
  // MODEL.md §3 prints ≈ 0.4417; the formula it gives, (36 − 4π√3)/π² − 1, is 0.44225.
  CHECK(gt::nu_max() == Approx(0.44225).margin(1e-5));
}

TEST_CASE("a state whose void ratio leaves the range of (3.23) is refused", "[params]") {
  const gt::Model model(gt::ModelParams{});
  // ν = ν0 + (1+ν0)(ε11+ε22) = 0.25 + 1.25·0.2 = 0.5 > 0.4417
  CHECK_THROWS_AS(model.evaluate({0.1, 0, 0, 0.1, 0, 0}), std::domain_error);
  CHECK_THROWS_WITH(model.evaluate({0.1, 0, 0, 0.1, 0, 0}), Catch::Contains("void ratio nu = 0.5"));
  CHECK_THROWS_WITH(model.evaluate({0, 0, 0, 0, NAN, 0}), Catch::Contains("state k1 = nan is not finite"));
}

TEST_CASE("parse_double: all of the text, an optional leading '+', range errors told apart", "[params]") {
  double v = 0;
  CHECK(gt::parse_double("+0.4", v) == gt::ParseStatus::ok);
  CHECK(v == 0.4);
  CHECK(gt::parse_double("-2.5e-3", v) == gt::ParseStatus::ok);
  CHECK(v == -2.5e-3);
  for (const char* bad : {"", "+", "++1", "+-1", " 1", "1 ", "0.5x", "abc"}) {
    INFO("'" << bad << "'");
    CHECK(gt::parse_double(bad, v) == gt::ParseStatus::not_a_number);
  }
  CHECK(gt::parse_double("1e999", v) == gt::ParseStatus::out_of_range);
  CHECK(gt::double_range_rule("1e999") == "a double must be at most 1.7976931348623157e+308 in magnitude");
  CHECK(gt::parse_double("-1e-400", v) == gt::ParseStatus::out_of_range);
  CHECK(gt::double_range_rule("-1e-400") == "a double must be 0 or at least 5e-324 in magnitude");
  gt::ModelParams p;
  p.set("mu", "+0.4");
  CHECK(p.mu == 0.4);
}

TEST_CASE("set(name, double) and set(name, text) set the same value, with the same errors", "[params]") {
  // Values a text round trip must keep exactly: an odd last bit, a subnormal, a negative zero.
  for (const double v : {0.1 + 0.2, 5e-324, -0.0, 1.25}) {
    for (const auto& info : gt::param_info()) {
      INFO(info.name << " = " << gt::format_double(v));
      gt::ModelParams by_number, by_text;
      by_number.set(info.name, v);
      by_text.set(info.name, gt::format_double(v));
      CHECK(std::signbit(by_number.get(info.name)) == std::signbit(by_text.get(info.name)));
      CHECK(by_number.get(info.name) == by_text.get(info.name));
    }
  }
  gt::ModelParams p;
  std::string by_number, by_text;
  try { p.set("muu", 0.4); } catch (const std::invalid_argument& e) { by_number = e.what(); }
  try { p.set("muu", std::string("0.4")); } catch (const std::invalid_argument& e) { by_text = e.what(); }
  CHECK_THAT(by_number, Catch::Matchers::StartsWith("unknown parameter 'muu'"));
  CHECK(by_number == by_text);
  CHECK_THROWS_WITH(p.set("law", 1.0), Catch::Matchers::StartsWith("parameter law is text"));
}

TEST_CASE("the parameter table drives set, get, describe and names", "[params]") {
  // Each parameter set by name reads back by name and through its member, and describe() lists
  // it in table order; a value that no default has (1.25 or, for f_initial, -1.25) tells them apart.
  const auto& table = gt::param_info();
  REQUIRE(table.size() == 14);
  for (const auto& info : table) {
    INFO(info.name);
    gt::ModelParams p;
    const double v = info.name == "f_initial" ? -1.25 : 1.25;
    p.set(info.name, gt::format_double(v));
    CHECK(p.get(info.name) == v);
    CHECK(info.get(p) == v);
    gt::ModelParams q;
    info.set(q, v);
    CHECK(q.get(info.name) == v);
    int changed = 0;  // exactly one parameter differs from the defaults
    for (const auto& other : table) changed += other.get(p) != other.get(gt::ModelParams{});
    // f_initial of (3.2) follows g, k_n and R: setting one of those changes it too
    const bool moves_f = info.name == "g" || info.name == "k_n" || info.name == "R";
    CHECK(changed == (moves_f ? 2 : 1));
  }
  std::vector<std::string> names;
  for (const auto& info : table) names.push_back(info.name);
  names.push_back("law");
  CHECK(gt::ModelParams::names() == names);
  std::vector<std::string> described;
  for (const auto& [k, v] : gt::ModelParams{}.describe()) described.push_back(k);
  // under law paper: all but the parameters of the other laws (LAWS.md: eta_r, E_p, nu_p)
  std::vector<std::string> expect = {"R", "k_n", "k_t", "k_s", "k_ns", "mu", "g", "nu0", "chi", "f_initial",
                                     "f_initial_source", "f_c", "law"};
  CHECK(described == expect);
  CHECK(gt::param_default_text(*gt::find_param_info("R")) == "0.005");
  CHECK(gt::param_default_text(*gt::find_param_info("f_initial")) == "-g k_n R/(2 pi), (3.2) as printed");
}

TEST_CASE("a parameter of another law is refused by name; f_c under paper stays accepted", "[params]") {
  // Set by name, even at its default, or written to a value other than its default.
  for (const auto& [name, value, law] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"eta_r", "0.2", "rolling_limit"}, {"eta_r", "0.1", "rolling_limit"}, {"E_p", "1e+09", "hertz_mindlin"},
           {"nu_p", "0.25", "hertz_mindlin"}}) {
    INFO(name << " = " << value);
    gt::ModelParams p;
    p.set(name, value);
    CHECK(validate_error(p) == "parameter " + name + " = " + value + " is not used by law paper: it is a parameter of law " + law);
    p.law = "cohesive";
    CHECK_THAT(validate_error(p), Catch::Contains("is not used by law cohesive"));
    p.law = law;  // its own law: accepted by validate() (whether the law exists is the Model's check)
    CHECK(validate_error(p).empty());
  }
  gt::ModelParams w;
  w.eta_r = 0.3;
  CHECK(validate_error(w) == "parameter eta_r = 0.3 is not used by law paper: it is a parameter of law rolling_limit");
  // f_c under law paper: accepted as before this check existed (every scene states f_c = 0.0).
  gt::ModelParams c;
  c.set("f_c", "5");
  CHECK(validate_error(c).empty());
  // A law the table does not name: left to the Model constructor, which names the known laws.
  gt::ModelParams u;
  u.set("eta_r", "0.2");
  u.law = "nonsense";
  CHECK(validate_error(u).empty());
  CHECK_THROWS_WITH(gt::Model(u), Catch::StartsWith("parameter law = 'nonsense' is unknown (known: paper"));
}

TEST_CASE("the laws of LAWS.md: the range before the law, f_initial < 0 under hertz_mindlin", "[params]") {
  gt::ModelParams p;
  p.set("eta_r", "-1");  // out of range and of another law: the range is named
  CHECK_THAT(validate_error(p), Catch::StartsWith("parameter eta_r = -1 is out of range:"));
  gt::ModelParams h;
  h.law = "hertz_mindlin";
  CHECK(validate_error(h).empty());  // f_initial of (3.2) as printed is < 0
  for (const char* f : {"0", "-0"}) {
    h.set("f_initial", f);
    CHECK(validate_error(h) == std::string("parameter f_initial = ") + f +
                                   " is out of range: the initial normal contact force [N] must be < 0 under law "
                                   "hertz_mindlin (the initial Hertz overlap needs compression)");
  }
  h.set("g", "0");  // f_initial of (3.2) from g = 0 is 0 (or -0): refused the same way
  h.f_initial.reset();
  CHECK_THAT(validate_error(h), Catch::StartsWith("parameter f_initial = "));
  // A law whose kernels are not generated is an unknown law; the four shipped ones are.
  gt::ModelParams r;
  r.law = "coulomb";
  CHECK_THROWS_WITH(gt::Model(r), "parameter law = 'coulomb' is unknown (known: paper, cohesive, rolling_limit, hertz_mindlin)");
  r.law = "rolling_limit";
  CHECK_NOTHROW(gt::Model(r));
}

TEST_CASE("what each law uses: describe() lists a law's own parameters, the unused ones are named", "[params]") {
  CHECK(gt::unused_parameters("paper") == std::vector<std::string>{"f_c"});
  CHECK(gt::unused_parameters("cohesive").empty());
  CHECK(gt::unused_parameters("rolling_limit") == std::vector<std::string>{"f_c"});
  CHECK(gt::unused_parameters("hertz_mindlin") == std::vector<std::string>{"k_n", "k_t", "f_c"});  // LAWS.md §2
  auto listed = [](const std::string& law) {
    gt::ModelParams p;
    p.law = law;
    std::vector<std::string> n;
    for (const auto& [k, v] : p.describe())
      if (k == "eta_r" || k == "E_p" || k == "nu_p") n.push_back(k + "=" + v);
    return n;
  };
  CHECK(listed("paper").empty());
  CHECK(listed("rolling_limit") == std::vector<std::string>{"eta_r=0.1"});  // LAWS.md's defaults
  CHECK(listed("hertz_mindlin") == std::vector<std::string>{"E_p=7e+10", "nu_p=0.25"});
}
