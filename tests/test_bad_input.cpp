// The catalogue of bad inputs. Each case runs the binary and checks, as its own assertions:
// exit status 2, stderr exactly the expected message on ONE line (it names the value and the
// allowed range or set), and no output left behind (eval: nothing on stdout; run: the output
// directory is not created). The messages are spelled out here, not derived from the code.
//   - every parameter of MODEL.md §2–§3 (and f_c, law) at each bound and beyond, and NaN, +inf,
//     -inf, through `shearband eval --set` and through a scene file (with the line);
//   - the state components of `eval --strain/--curvature`: NaN, +inf, -inf, void ratio;
//   - every [analysis] option at each bound, choices, wrong types, malformed TOML, unknown keys
//     at every level (with "did you mean" when the edit distance is small), a default put out
//     of range by another key, [output] and [sweep] errors, an empty, missing or directory
//     scene file (keys and tables left out take their defaults: not an error);
//   - an unwritable output directory.
// Values at an inclusive bound are accepted (checked too, so that the bounds are where the
// messages say).
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "runtime/core/text.hpp"
#include "runtime/scene/scene.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using gt::test::Run;
using gt::test::shearband;
using gt::test::TempDir;

namespace {

// ------------------------------------------------------------------ eval

void check_eval(const std::string& args, const std::string& message) {
  INFO("shearband eval " << args);
  const Run r = shearband("eval " + args);
  CHECK(r.status == 2);
  CHECK(r.err == "shearband: error: " + message + "\n");
  CHECK(r.out.empty());
}

// The range clause of each parameter's message (ModelParams::validate), spelled out.
struct ParamText {
  const char* name;
  const char* text;  // "<what> must be finite and <range>"
};
const ParamText kParams[] = {
    {"R", "the particle radius [m] must be finite and > 0"},
    {"k_n", "the normal contact stiffness [N/m] must be finite and > 0"},
    {"k_t", "the tangential contact stiffness [N/m] must be finite and > 0"},
    {"k_s", "the rolling stiffness of sliding contacts [N m/rad] must be finite and >= 0"},
    {"k_ns", "the rolling stiffness of non-sliding contacts [N m/rad] must be finite and >= 0"},
    {"mu", "the friction coefficient must be finite and >= 0"},
    {"g", "the initial confinement (relative overlap) must be finite and >= 0"},
    {"nu0", "the initial void ratio (where 0 <= N(nu) <= 6 in (3.23)) must be finite and in "
            "[0.10265779084358417, 0.4422470294369918]"},
    {"chi", "the degree of contact anisotropy must be finite and in [0, 1)"},
    {"f_initial", "the initial normal contact force (compression negative) [N] must be finite and <= 0"},
    {"f_c", "the tensile strength of a contact [N] must be finite and >= 0"},
    {"eta_r", "the rolling-moment limit of law rolling_limit (|M| <= eta_r R |f_n|) must be finite and >= 0"},
    {"E_p", "the particle Young's modulus of law hertz_mindlin [Pa] must be finite and > 0"},
    {"nu_p", "the particle Poisson's ratio of law hertz_mindlin must be finite and in [0, 0.5)"},
};
std::string param_text(const std::string& name) {
  for (const auto& p : kParams)
    if (p.name == name) return p.text;
  FAIL("no such parameter in the test table: " << name);
  return "";
}
std::string out_of_range(const std::string& name, const std::string& shown) {
  return "parameter " + name + " = " + shown + " is out of range: " + param_text(name);
}

// (value as given, value as the message shows it) at each bound and beyond, per parameter:
// an exclusive bound itself, the nearest double beyond an inclusive bound, a value well beyond.
// nu0: nu_min = 0.10265779084358417 and nu_max = 0.4422470294369918 (2√3/π − 1 and
// (36 − 4π√3)/π² − 1 in double); the doubles just beyond them are ...416 and ...919.
const std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> kBeyond = {
    {"R", {{"0", "0"}, {"-5e-324", "-5e-324"}, {"-1", "-1"}}},
    {"k_n", {{"0", "0"}, {"-5e-324", "-5e-324"}, {"-4e7", "-4e+07"}}},
    {"k_t", {{"0", "0"}, {"-5e-324", "-5e-324"}, {"-4e7", "-4e+07"}}},
    {"k_s", {{"-5e-324", "-5e-324"}, {"-700", "-700"}}},
    {"k_ns", {{"-5e-324", "-5e-324"}, {"-700", "-700"}}},
    {"mu", {{"-5e-324", "-5e-324"}, {"-0.5", "-0.5"}}},
    {"g", {{"-5e-324", "-5e-324"}, {"-0.05", "-0.05"}}},
    {"nu0", {{"0.10265779084358416", "0.10265779084358416"}, {"0", "0"},
             {"0.4422470294369919", "0.4422470294369919"}, {"1", "1"}}},
    {"chi", {{"1", "1"}, {"-5e-324", "-5e-324"}, {"2", "2"}}},
    {"f_initial", {{"5e-324", "5e-324"}, {"1", "1"}}},
    {"f_c", {{"-5e-324", "-5e-324"}, {"-1", "-1"}}},
    // The laws' own parameters: their range is checked before whether the law uses them.
    {"eta_r", {{"-5e-324", "-5e-324"}, {"-1", "-1"}}},
    {"E_p", {{"0", "0"}, {"-5e-324", "-5e-324"}, {"-7e10", "-7e+10"}}},
    {"nu_p", {{"0.5", "0.5"}, {"-5e-324", "-5e-324"}, {"1", "1"}}},
};

// Values at an inclusive bound (or just inside an exclusive one) that must be accepted.
const std::vector<std::string> kAtBound = {
    "k_s=0", "k_ns=0", "mu=0", "g=0", "nu0=0.10265779084358417", "nu0=0.4422470294369918",
    "chi=0", "chi=0.9999999999999999", "f_initial=0", "f_c=0", "R=1e-300", "k_n=5e-324",
};

// ------------------------------------------------------------------ scenes

const std::string& default_text() {
  static const std::string t(gt::default_scene_text());
  return t;
}

int lines_in(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

struct SceneCase {
  std::string what, text;
  int line;             // the line the message names
  std::string message;  // after "<file>, line <line>: "
};

// The default scene with the line `key = ...` replaced by `replacement`; the line number is
// that line's (1-based).
std::pair<std::string, int> edit(const std::string& key, const std::string& replacement,
                                 const std::string& base = default_text()) {
  std::istringstream in(base);
  std::string out, l;
  int n = 0, at = 0;
  while (std::getline(in, l)) {
    ++n;
    if (!at && l.rfind(key + " = ", 0) == 0) {
      l = replacement;
      at = n;
    }
    out += l + "\n";
  }
  REQUIRE(at > 0);
  return {out, at};
}
int line_of(const std::string& key) { return edit(key, key + " = 0").second; }
// As edit() for a [model] key; a key the default scene leaves out (a parameter of another law
// than its "paper") is put on the line after [model].
std::pair<std::string, int> edit_model(const std::string& key, const std::string& replacement) {
  const std::string& base = default_text();
  if (base.find("\n" + key + " = ") != std::string::npos) return edit(key, replacement);
  const auto at = base.find('\n', base.find("\n[model]") + 1) + 1;
  return {base.substr(0, at) + replacement + "\n" + base.substr(at),
          lines_in(base.substr(0, at)) + 1};
}

// The default scene with a [sweep] table of `body`; body line k (1-based) is line sweep_line(k).
std::string with_sweep(const std::string& body) { return default_text() + "\n[sweep]\n" + body; }
int sweep_line(int k) { return lines_in(default_text()) + 2 + k; }

// The default scene with its [output] series array replaced by `value`.
std::string with_series(const std::string& value) {
  std::string t = default_text();
  const auto a = t.find("series = [");
  const auto b = t.find(']', a);
  REQUIRE(a != std::string::npos);
  t.replace(a, b + 1 - a, "series = " + value);
  return t;
}

class SceneRunner {
 public:
  SceneRunner() : dir_("bad_input") {}
  void check(const SceneCase& c) {
    INFO(c.what);
    const fs::path scene = dir_.path / "bad.toml", out = dir_.path / "never";
    std::ofstream(scene, std::ios::binary) << c.text;
    const Run r = shearband("run " + scene.string() + " --out " + out.string());
    CHECK(r.status == 2);
    CHECK(r.err == "shearband run: error: " + scene.string() + ", line " + std::to_string(c.line) + ": " +
                       c.message + "\n");
    CHECK_FALSE(fs::exists(out));
  }
  const fs::path& dir() const { return dir_.path; }

 private:
  TempDir dir_;
};

const char* kModelKeys =
    "R, k_n, k_t, k_s, k_ns, mu, g, nu0, chi, f_initial, f_c, eta_r, E_p, nu_p, law";
const char* kAnalysisKeys =
    "spin, thickness, lateral, step_control, void_ratio_limit, scan_from_deg, scan_to_deg, scan_step_deg, path_dgamma, "
    "path_gamma_max, onset_tol, inclination_tol_deg, band_inclination_deg, band, band_dgamma, band_gamma_stop, "
    "profile_points, profile_extent_diameters, overlap_warning, polar, polar_points";
const char* kTopKeys = "description, model, analysis, output, sweep";
const char* kSweepKeys = "R, k_n, k_t, k_s, k_ns, mu, g, nu0, chi, f_initial, f_c, eta_r, E_p, nu_p";
const char* kSeries =
    "\"bifurcation_curve\", \"homogeneous_path\", \"band_evolution\", \"profile\", \"profile_history\", "
    "\"polar_onset\", \"polar_band\"";
const char* kNu0Range = "in [0.10265779084358417, 0.4422470294369918]";
const char* kNameRange = "a non-empty directory name of letters, digits, '.', '_', '-' (not \".\" or \"..\")";

}  // namespace

// ================================================================== eval

TEST_CASE("bad input, eval: every parameter at each bound and beyond", "[bad_input][cli]") {
  for (const auto& [name, values] : kBeyond)
    for (const auto& [given, shown] : values) check_eval("--set " + name + "=" + given, out_of_range(name, shown));
  // f_initial of (3.2) computed from g k_n R overflows: the message says it was computed
  check_eval("--set g=1e300 --set k_n=1e10",
             "parameter f_initial = -inf is out of range: the initial normal contact force -g k_n R/(2 pi) of "
             "(3.2) [N] must be finite and <= 0");
  check_eval("--set law=foo", "parameter law = 'foo' is unknown (known: paper, cohesive, rolling_limit, hertz_mindlin)");
  // LAWS.md: a parameter of another law, refused by name, its range first; hertz_mindlin's
  // f_initial < 0 (the f_initial check precedes the Model's unknown-law check)
  check_eval("--set eta_r=0.2", "parameter eta_r = 0.2 is not used by law paper: it is a parameter of law rolling_limit");
  check_eval("--set eta_r=-1", out_of_range("eta_r", "-1"));
  check_eval("--set law=hertz_mindlin --set f_initial=0",
             "parameter f_initial = 0 is out of range: the initial normal contact force [N] must be < 0 under law "
             "hertz_mindlin (the initial Hertz overlap needs compression)");
  check_eval("--set law=rolling_limit --set eta_r=-0.5", out_of_range("eta_r", "-0.5"));
  // under its own law eta_r is taken
  const Run ok = shearband("eval --set law=rolling_limit --set eta_r=0.2");
  CHECK(ok.status == 0);
  CHECK(ok.err.empty());
}

TEST_CASE("bad input, eval: values at an inclusive bound are accepted", "[bad_input][cli]") {
  for (const auto& s : kAtBound) {
    INFO("--set " << s);
    const Run r = shearband("eval --set " + s);
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    CHECK(gt::test::JsonChecker::valid(r.out));
  }
}

TEST_CASE("bad input, eval: NaN, +inf and -inf for every parameter", "[bad_input][cli]") {
  for (const auto& p : kParams)
    for (const char* v : {"nan", "inf", "-inf"}) check_eval(std::string("--set ") + p.name + "=" + v, out_of_range(p.name, v));
  check_eval("--set nu0=NaN", out_of_range("nu0", "nan"));
  check_eval("--set chi=-nan", out_of_range("chi", "-nan"));
  check_eval("--set R=infinity", out_of_range("R", "inf"));
}

TEST_CASE("bad input, eval: command-line syntax errors are one line and exit 2", "[bad_input][cli]") {
  check_eval("--bogus", "The following argument was not expected: --bogus (see shearband --help)");
  check_eval("--steps 3", "The following arguments were not expected: 3 --steps (see shearband --help)");
  check_eval("--method", "--method: 1 required TEXT missing (see shearband --help)");
  const Run r = shearband("");
  CHECK(r.status == 2);
  CHECK(r.err == "shearband: error: A subcommand is required (see shearband --help)\n");
}

TEST_CASE("bad input, eval: values that are not numbers, unknown names", "[bad_input][cli]") {
  check_eval("--set mu=abc", "parameter mu: 'abc' is not a number");
  check_eval("--set mu=", "parameter mu: '' is not a number");
  check_eval("--set mu=0.5x", "parameter mu: '0.5x' is not a number");
  check_eval("--set mu=1e999",
             "parameter mu = 1e999 is out of range: a double must be at most 1.7976931348623157e+308 in magnitude");
  check_eval("--set mu=1e-400", "parameter mu = 1e-400 is out of range: a double must be 0 or at least 5e-324 in magnitude");
  check_eval("--set nu=0.3", std::string("unknown parameter 'nu' (known: ") + kModelKeys + "); did you mean 'nu0'?");
  check_eval("--set Mu=0.3", std::string("unknown parameter 'Mu' (known: ") + kModelKeys + "); did you mean 'mu'?");
  check_eval("--set f_intial=-1", std::string("unknown parameter 'f_intial' (known: ") + kModelKeys +
                                      "); did you mean 'f_initial'?");
  check_eval("--set bogus=1", std::string("unknown parameter 'bogus' (known: ") + kModelKeys + ")");
  check_eval("--set x=1", std::string("unknown parameter 'x' (known: ") + kModelKeys + ")");
  check_eval("--set mu", "--set expects name=value, got 'mu'");
}

TEST_CASE("bad input, eval: NaN, +inf, -inf in every state component, and the void ratio", "[bad_input][cli]") {
  const char* strain[] = {"e11", "e12", "e21", "e22"};
  for (int i = 0; i < 4; ++i)
    for (const char* v : {"nan", "inf", "-inf"}) {
      std::string s;
      for (int j = 0; j < 4; ++j) s += std::string(j ? "," : "") + (j == i ? v : "0");
      check_eval("--strain " + s, std::string("state ") + strain[i] + " = " + v + " is not finite");
    }
  const char* curv[] = {"k1", "k2"};
  for (int i = 0; i < 2; ++i)
    for (const char* v : {"nan", "inf", "-inf"}) {
      const std::string s = i == 0 ? std::string(v) + ",0" : "0," + std::string(v);
      check_eval("--curvature " + s, std::string("state ") + curv[i] + " = " + v + " is not finite");
    }
  // ν = 0.25 + 1.25·0.2 = 0.5 (3.25), above nu_max
  check_eval("--strain 0.1,0,0,0.1",
             "state void ratio nu = 0.5 (3.25) is outside [0.10265779084358417, 0.4422470294369918], the range of "
             "(3.23) where 0 <= N <= 6");
  check_eval("--strain 1,2,3", "--strain needs 4 comma-separated values, got 3 ('1,2,3')");
  check_eval("--strain a,0,0,0", "--strain: 'a' is not a number");
  check_eval("--strain 1e999,0,0,0",
             "--strain: '1e999' is out of range: a double must be at most 1.7976931348623157e+308 in magnitude");
  check_eval("--curvature 0,-1e-400", "--curvature: '-1e-400' is out of range: a double must be 0 or at least 5e-324 in magnitude");
  check_eval("--curvature 1", "--curvature needs 2 comma-separated values, got 1 ('1')");
}

// ================================================================== scene files

TEST_CASE("bad input, scene: every [model] parameter at each bound and beyond", "[bad_input][scene][cli]") {
  SceneRunner run;
  for (const auto& [name, values] : kBeyond)
    for (const auto& [given, shown] : values) {
      // a TOML float: the integers of the table get a ".0"
      const std::string v = given.find_first_of(".e") == std::string::npos ? given + ".0" : given;
      const auto [text, line] = edit_model(name, name + " = " + v);
      run.check({name + " = " + v, text, line, out_of_range(name, shown)});
    }
  // f_initial of (3.2) overflows from g and k_n: reported at the f_initial line
  const auto [t1, l1] = edit("g", "g = 1e300");
  const auto [t2, l2] = edit("k_n", "k_n = 1e10", t1);
  run.check({"g k_n overflow", t2, line_of("f_initial"),
             "parameter f_initial = -inf is out of range: the initial normal contact force -g k_n R/(2 pi) of (3.2) "
             "[N] must be finite and <= 0"});
  const auto [t3, l3] = edit("f_initial", "f_initial = \"twice\"");
  run.check({"f_initial reading", t3, l3,
             "[model] f_initial = \"twice\" is out of range: allowed \"printed\", \"g_kn_R\" or a number <= 0"});
  const auto [t4, l4] = edit("law", "law = \"magic\"");
  run.check({"law", t4, l4, "parameter law = 'magic' is unknown (known: paper, cohesive, rolling_limit, hertz_mindlin)"});
  // a parameter of another law (LAWS.md), at its line
  const auto [t5, l5] = edit_model("eta_r", "eta_r = 0.2");
  run.check({"eta_r under paper", t5, l5,
             "parameter eta_r = 0.2 is not used by law paper: it is a parameter of law rolling_limit"});
}

TEST_CASE("bad input, scene: values at an inclusive bound are accepted", "[bad_input][scene]") {
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"k_s", "0.0"}, {"k_ns", "0"}, {"mu", "0.0"}, {"g", "0.0"}, {"nu0", "0.10265779084358417"},
           {"nu0", "0.4422470294369918"}, {"chi", "0.9999999999999999"}, {"f_initial", "0.0"}, {"f_c", "0.0"},
           {"scan_from_deg", "89.9"}, {"scan_to_deg", "0.0"}, {"scan_to_deg", "180.0"}, {"scan_step_deg", "0.001"}, {"path_dgamma", "1e-5"},
           {"path_gamma_max", "1.0"}, {"onset_tol", "1e-14"}, {"inclination_tol_deg", "10.0"},
           {"band_gamma_stop", "1.0"}, {"profile_points", "3"}, {"profile_points", "20001"},
           {"profile_extent_diameters", "10000.0"}, {"polar_points", "8"}, {"polar_points", "1000000"},
           {"overlap_warning", "0.0"}, {"overlap_warning", "2.0"}}) {
    INFO(key << " = " << value);
    const auto [text, line] = edit(key, key + " = " + value);
    CHECK_NOTHROW(gt::scene_cases(gt::parse_scene(text, "ok.toml")));
  }
}

TEST_CASE("bad input, scene: NaN, +inf, -inf for every numeric key", "[bad_input][scene][cli]") {
  SceneRunner run;
  for (const auto& p : kParams)
    for (const auto& [toml, shown] : std::vector<std::pair<std::string, std::string>>{
             {"nan", "nan"}, {"+nan", "nan"}, {"inf", "inf"}, {"+inf", "inf"}, {"-inf", "-inf"}}) {
      const auto [text, line] = edit_model(p.name, std::string(p.name) + " = " + toml);
      run.check({std::string(p.name) + " = " + toml, text, line, out_of_range(p.name, shown)});
    }
  // [analysis] floats: the range named is the key's own
  const std::vector<std::pair<std::string, std::string>> ranges = {
      {"scan_from_deg", "in [0, 180)"},
      {"scan_to_deg", "in [scan_from_deg = 0, 180]"},
      {"scan_step_deg", "in [0.001, 90]"},
      {"path_dgamma", "in [1e-05, 0.1]"},
      {"path_gamma_max", "in (path_dgamma = 2e-04, 1]"},
      {"onset_tol", "in [1e-14, path_dgamma = 2e-04)"},
      {"inclination_tol_deg", "in (0, 10]"},
      {"band_gamma_stop", "in (0, 1]"},
      {"band_dgamma", "in [1e-05, band_gamma_stop = 0.4)"},
      {"profile_extent_diameters", "in (0, 10000]"},
      {"overlap_warning", "in [0, 2]"}};
  for (const auto& [key, range] : ranges)
    for (const char* v : {"nan", "inf", "-inf"}) {
      const auto [text, line] = edit(key, key + " = " + v);
      run.check({key + " = " + v, text, line,
                 "[analysis] " + key + " = " + v + " is out of range: allowed " + range});
    }
  // integers: a NaN is a float, the wrong type
  for (const auto& [key, range] : std::vector<std::pair<std::string, std::string>>{
           {"profile_points", "an integer in [3, 20001]"}, {"polar_points", "an integer in [8, 1000000]"}}) {
    const auto [text, line] = edit(key, key + " = nan");
    run.check({key + " = nan", text, line,
               "[analysis] " + key + " = nan has the wrong type (a float): expected an integer (allowed: " + range + ")"});
  }
  const std::string band = default_text();
  std::string t = band;
  t.replace(t.find("# band_inclination_deg = 60.0"), 29, "band_inclination_deg = nan");
  run.check({"band_inclination_deg = nan", t, line_of("band") - 1,
             "[analysis] band_inclination_deg = nan is out of range: allowed in (0, 90) (or leave the key out)"});
  run.check({"sweep value nan", with_sweep("parameter = \"mu\"\nvalues = [nan]\n"), sweep_line(2),
             "[sweep] values[0] = nan: " + out_of_range("mu", "nan")});
  run.check({"sweep value inf", with_sweep("parameter = \"R\"\nvalues = [inf]\n"), sweep_line(2),
             "[sweep] values[0] = inf: " + out_of_range("R", "inf")});
  run.check({"sweep value -inf", with_sweep("parameter = \"f_initial\"\nvalues = [-inf]\n"), sweep_line(2),
             "[sweep] values[0] = -inf: " + out_of_range("f_initial", "-inf")});
  run.check({"sweep extra nan", with_sweep("parameter = \"nu0\"\nvalues = [0.2]\nextra = [{ k_ns = nan }]\n"),
             sweep_line(3), "[sweep] extra[0] = { k_ns = nan }: " + out_of_range("k_ns", "nan")});
}

TEST_CASE("bad input, scene: every [analysis] option at each bound and beyond", "[bad_input][scene][cli]") {
  SceneRunner run;
  struct Bound {
    const char* key;
    const char* value;  // as written (the message repeats it as TOML)
    const char* shown;
    const char* range;
  };
  const Bound bounds[] = {
      {"scan_from_deg", "-5e-324", "-5e-324", "in [0, 180)"},
      {"scan_from_deg", "180.0", "180.0", "in [0, 180)"},
      {"scan_to_deg", "-5e-324", "-5e-324", "in [scan_from_deg = 0, 180]"},
      {"scan_to_deg", "180.00000000000003", "180.00000000000003", "in [scan_from_deg = 0, 180]"},
      {"scan_step_deg", "0.00099999", "0.00099999", "in [0.001, 90]"},
      {"scan_step_deg", "90.00000000000001", "90.00000000000001", "in [0.001, 90]"},
      {"path_dgamma", "9.99e-6", "9.99e-06", "in [1e-05, 0.1]"},
      {"path_dgamma", "0.10000000000000002", "0.10000000000000002", "in [1e-05, 0.1]"},
      {"path_gamma_max", "2.0e-4", "2e-04", "in (path_dgamma = 2e-04, 1]"},
      {"path_gamma_max", "1.0000000000000002", "1.0000000000000002", "in (path_dgamma = 2e-04, 1]"},
      {"onset_tol", "9.9e-15", "9.9e-15", "in [1e-14, path_dgamma = 2e-04)"},
      {"onset_tol", "2.0e-4", "2e-04", "in [1e-14, path_dgamma = 2e-04)"},
      {"inclination_tol_deg", "0.0", "0.0", "in (0, 10]"},
      {"inclination_tol_deg", "10.000000000000002", "10.000000000000002", "in (0, 10]"},
      {"band_gamma_stop", "0.0", "0.0", "in (0, 1]"},
      {"band_gamma_stop", "1.0000000000000002", "1.0000000000000002", "in (0, 1]"},
      {"band_dgamma", "9.99e-6", "9.99e-06", "in [1e-05, band_gamma_stop = 0.4)"},
      {"band_dgamma", "0.4", "0.4", "in [1e-05, band_gamma_stop = 0.4)"},
      {"profile_points", "2", "2", "an integer in [3, 20001]"},
      {"profile_points", "20002", "20002", "an integer in [3, 20001]"},
      {"profile_extent_diameters", "0.0", "0.0", "in (0, 10000]"},
      {"profile_extent_diameters", "10000.000000000002", "10000.000000000002", "in (0, 10000]"},
      {"polar_points", "7", "7", "an integer in [8, 1000000]"},
      {"polar_points", "1000001", "1000001", "an integer in [8, 1000000]"},
      {"overlap_warning", "-5e-324", "-5e-324", "in [0, 2]"},
      {"overlap_warning", "2.0000000000000004", "2.0000000000000004", "in [0, 2]"},
  };
  for (const auto& b : bounds) {
    const auto [text, line] = edit(b.key, std::string(b.key) + " = " + b.value);
    run.check({std::string(b.key) + " = " + b.value, text, line,
               std::string("[analysis] ") + b.key + " = " + b.shown + " is out of range: allowed " + b.range});
  }
  for (const char* v : {"0.0", "90.0", "-1.0"}) {
    std::string t = default_text();
    t.replace(t.find("# band_inclination_deg = 60.0"), 29, std::string("band_inclination_deg = ") + v);
    run.check({std::string("band_inclination_deg = ") + v, t, line_of("band") - 1,
               std::string("[analysis] band_inclination_deg = ") + v +
                   " is out of range: allowed in (0, 90) (or leave the key out)"});
  }
  struct Choice {
    const char* key;
    const char* value;
    const char* message;
  };
  const Choice choices[] = {
      {"spin", "\"vortex\"", "[analysis] spin = \"vortex\" is out of range: allowed one of \"continuum\", \"cosserat\", \"none\""},
      {"spin", "\"cosserrat\"",
       "[analysis] spin = \"cosserrat\" is out of range: allowed one of \"continuum\", \"cosserat\", \"none\"; did you mean "
       "\"cosserat\"?"},
      {"thickness", "\"pi\"",
       "[analysis] thickness = \"pi\" is out of range: allowed one of \"pi_over_beta\", \"two_pi_over_beta\""},
      {"lateral", "\"sigma11\"",
       "[analysis] lateral = \"sigma11\" is out of range: allowed one of \"sigma11_constant\", \"eps11_constant\""},
      {"step_control", "\"adaptiv\"",
       "[analysis] step_control = \"adaptiv\" is out of range: allowed one of \"fixed\", \"adaptive\"; did you mean "
       "\"adaptive\"?"},
      {"void_ratio_limit", "\"extrapolat\"",
       "[analysis] void_ratio_limit = \"extrapolat\" is out of range: allowed one of \"stop\", \"extrapolate\", "
       "\"clamp\"; did you mean \"extrapolate\"?"},
      {"void_ratio_limit", "\"none\"",
       "[analysis] void_ratio_limit = \"none\" is out of range: allowed one of \"stop\", \"extrapolate\", \"clamp\""},
  };
  for (const auto& c : choices) {
    const auto [text, line] = edit(c.key, std::string(c.key) + " = " + c.value);
    run.check({std::string(c.key) + " = " + c.value, text, line, c.message});
  }
}

TEST_CASE("bad input, scene: wrong types", "[bad_input][scene][cli]") {
  SceneRunner run;
  struct Case {
    const char* key;
    const char* value;
    const char* message;
  };
  const Case cases[] = {
      {"k_n", "\"stiff\"", "[model] k_n = \"stiff\" has the wrong type (a string): expected a number (allowed: > 0)"},
      {"mu", "true", "[model] mu = true has the wrong type (a boolean): expected a number (allowed: >= 0)"},
      {"nu0", "[0.25]",
       "[model] nu0 = [0.25] has the wrong type (an array): expected a number (allowed: in [0.10265779084358417, "
       "0.4422470294369918])"},
      {"R", "{ v = 1 }", "[model] R = { v = 1 } has the wrong type (a table): expected a number (allowed: > 0)"},
      {"law", "1",
       "[model] law = 1 has the wrong type (an integer): expected a string (allowed: the name of a generated law set "
       "(e.g. \"paper\", \"cohesive\"))"},
      {"f_initial", "true",
       "[model] f_initial = true has the wrong type (a boolean): expected a string or a number (allowed: "
       "\"printed\", \"g_kn_R\" or a number <= 0)"},
      {"profile_points", "401.5",
       "[analysis] profile_points = 401.5 has the wrong type (a float): expected an integer (allowed: an integer in "
       "[3, 20001])"},
      {"polar_points", "\"720\"",
       "[analysis] polar_points = \"720\" has the wrong type (a string): expected an integer (allowed: an integer in "
       "[8, 1000000])"},
      {"band", "1", "[analysis] band = 1 has the wrong type (an integer): expected a boolean (allowed: true, false)"},
      {"polar", "\"yes\"",
       "[analysis] polar = \"yes\" has the wrong type (a string): expected a boolean (allowed: true, false)"},
      {"spin", "0",
       "[analysis] spin = 0 has the wrong type (an integer): expected a string (allowed: \"continuum\", \"cosserat\", \"none\")"},
      {"scan_step_deg", "1979-05-27",
       "[analysis] scan_step_deg = 1979-05-27 has the wrong type (a date): expected a number (allowed: in [0.001, 90])"},
      {"name", "5", "[output] name = 5 has the wrong type (an integer): expected a string (allowed: a non-empty "
                    "directory name of letters, digits, '.', '_', '-' (not \".\" or \"..\"))"},
      {"plots", "\"no\"", "[output] plots = \"no\" has the wrong type (a string): expected a boolean (allowed: true, false)"},
      {"description", "5",
       "the top level description = 5 has the wrong type (an integer): expected a string (allowed: any text)"},
  };
  for (const auto& c : cases) {
    const auto [text, line] = edit(c.key, std::string(c.key) + " = " + c.value);
    run.check({std::string(c.key) + " = " + c.value, text, line, c.message});
  }
  const int series = line_of("series");
  run.check({"series not an array", with_series("\"profile\""), series,
             std::string("[output] series = \"profile\" has the wrong type (a string): expected an array of strings "
                         "(allowed: an array of distinct strings from ") + kSeries + ")"});
  run.check({"series element", with_series("[1, \"profile\"]"), series,
             std::string("[output] series[0] = 1 has the wrong type (an integer): expected a string (allowed: an array "
                         "of distinct strings from ") + kSeries + ")"});
  run.check({"sweep values not an array", with_sweep("parameter = \"R\"\nvalues = 0.1\n"), sweep_line(2),
             "[sweep] values = 0.1 has the wrong type (a float): expected an array of numbers (allowed: a non-empty "
             "array of distinct numbers, each allowed for [model] R (> 0))"});
  run.check({"sweep value a string", with_sweep("parameter = \"R\"\nvalues = [\"0.1\"]\n"), sweep_line(2),
             "[sweep] values[0] = \"0.1\" has the wrong type (a string): expected a number (allowed: a non-empty "
             "array of distinct numbers, each allowed for [model] R (> 0))"});
}

TEST_CASE("bad input, scene: malformed TOML, with the line", "[bad_input][scene][cli]") {
  SceneRunner run;
  const auto [t1, l1] = edit("g", "g = = 0.05");
  run.check({"= =", t1, l1, "TOML syntax error: Error while parsing value: could not determine value type"});
  const auto [t2, l2] = edit("law", "law = \"paper");
  run.check({"unterminated string", t2, l2,
             "TOML syntax error: Error while parsing string: unescaped control characters other than TAB (U+0009) "
             "are explicitly prohibited"});
  std::string t3 = default_text();
  t3.replace(t3.find("\n[analysis]"), 11, "\n[analysis");
  run.check({"table header", t3, line_of("spin") - 1,
             "TOML syntax error: Error while parsing table header: expected ']', saw '#'"});
  const auto [t4, l4] = edit("mu", "mu = 0.5\nmu = 0.4");
  run.check({"duplicate key", t4, l4 + 1,
             "TOML syntax error: Error while parsing key-value pair: cannot redefine existing floating-point 'mu'"});
  const auto [t5, l5] = edit("profile_points", "profile_points = 99999999999999999999");
  run.check({"integer overflow", t5, l5,
             "TOML syntax error: Error while parsing decimal integer: '99999999999999999999' is not representable in "
             "64 bits"});
}

TEST_CASE("bad input, scene: unknown keys at every level, with 'did you mean'", "[bad_input][scene][cli]") {
  SceneRunner run;
  const std::string model = std::string("; allowed keys: ") + kModelKeys;
  const std::string analysis = std::string("; allowed keys: ") + kAnalysisKeys;
  const std::string top = std::string("; allowed keys: ") + kTopKeys;
  const std::string sweep = std::string("; allowed keys: ") + kSweepKeys;
  auto key = [&](const std::string& k, const std::string& line_text, const std::string& message) {
    const auto [text, line] = edit(k, line_text);
    run.check({line_text, text, line, message});
  };
  key("mu", "mu2 = 0.5", "unknown key 'mu2' in [model] (value 0.5)" + model + "; did you mean 'mu'?");
  key("mu", "friction = 0.5", "unknown key 'friction' in [model] (value 0.5)" + model);
  key("k_ns", "kns = 700.0", "unknown key 'kns' in [model] (value 700.0)" + model + "; did you mean 'k_ns'?");
  key("spin", "spinn = \"continuum\"",
      "unknown key 'spinn' in [analysis] (value \"continuum\")" + analysis + "; did you mean 'spin'?");
  key("scan_step_deg", "scan_step = 0.25",
      "unknown key 'scan_step' in [analysis] (value 0.25)" + analysis + "; did you mean 'scan_step_deg'?");
  key("band_dgamma", "band_dgama = 1.0e-3",
      "unknown key 'band_dgama' in [analysis] (value 0.001)" + analysis + "; did you mean 'band_dgamma'?");
  key("polar_points", "points = 720", "unknown key 'points' in [analysis] (value 720)" + analysis);
  key("plots", "plot = true",
      "unknown key 'plot' in [output] (value true); allowed keys: name, plots, series; did you mean 'plots'?");
  key("name", "Name = \"default\"",
      "unknown key 'Name' in [output] (value \"default\"); allowed keys: name, plots, series; did you mean 'name'?");
  key("description", "descripton = \"x\"",
      "unknown key 'descripton' in the top level (value \"x\")" + top + "; did you mean 'description'?");
  std::string t = default_text();
  t.replace(t.find("\n[model]"), 8, "\n[modle]");
  run.check({"[modle]", t, line_of("R") - 1,
             "unknown key 'modle' in the top level (value { R = 0.005, chi = 0.0, f_c = 0.0, f_initial = \"printed\", "
             "g = 0.05, k_n = 4e+...)" + top + "; did you mean 'model'?"});
  run.check({"[foo]", default_text() + "\n[foo]\nx = 1\n", lines_in(default_text()) + 2,
             "unknown key 'foo' in the top level (value { x = 1 })" + top});
  const auto [t2, l2] = edit("f_c", "f_c = 0.0\n[model.extra]\nx = 1");
  run.check({"[model.extra]", t2, l2 + 1, "unknown key 'extra' in [model] (value { x = 1 })" + model});
  run.check({"[sweep] value", with_sweep("parameter = \"nu0\"\nvalue = [0.2]\n"), sweep_line(2),
             "unknown key 'value' in [sweep] (value [0.2]); allowed keys: parameter, values, extra; did you mean "
             "'values'?"});
  run.check({"[sweep] extra k_nss", with_sweep("parameter = \"nu0\"\nvalues = [0.2]\nextra = [{ k_nss = 0.0 }]\n"),
             sweep_line(3), "unknown key 'k_nss' in [sweep] extra[0] (value 0.0)" + sweep + "; did you mean 'k_ns'?"});
  run.check({"[sweep] extra zzz", with_sweep("parameter = \"nu0\"\nvalues = [0.2]\nextra = [{ zzz = 0.0 }]\n"),
             sweep_line(3), "unknown key 'zzz' in [sweep] extra[0] (value 0.0)" + sweep});
  run.check({"[sweep] parameter nu", with_sweep("parameter = \"nu\"\nvalues = [0.2]\n"), sweep_line(1),
             "[sweep] parameter = \"nu\" is out of range: allowed one of the numeric [model] keys \"R\", \"k_n\", "
             "\"k_t\", \"k_s\", \"k_ns\", \"mu\", \"g\", \"nu0\", \"chi\", \"f_initial\", \"f_c\", \"eta_r\", \"E_p\", \"nu_p\"; did you mean \"nu0\"?"});
  run.check({"[sweep] parameter law", with_sweep("parameter = \"law\"\nvalues = [0.2]\n"), sweep_line(1),
             "[sweep] parameter = \"law\" is out of range: allowed one of the numeric [model] keys \"R\", \"k_n\", "
             "\"k_t\", \"k_s\", \"k_ns\", \"mu\", \"g\", \"nu0\", \"chi\", \"f_initial\", \"f_c\", \"eta_r\", \"E_p\", \"nu_p\""});
  // a sweep over a parameter of another law: each value refused by name (LAWS.md)
  run.check({"[sweep] parameter eta_r", with_sweep("parameter = \"eta_r\"\nvalues = [0.2]\n"), sweep_line(2),
             "[sweep] values[0] = 0.2: parameter eta_r = 0.2 is not used by law paper: it is a parameter of law "
             "rolling_limit"});
}

TEST_CASE("bad input, scene: a default put out of range, [output] and [sweep] values", "[bad_input][scene][cli]") {
  SceneRunner run;
  // band_dgamma left out keeps its default 1e-3, which band_gamma_stop = 5e-4 puts out of range:
  // the message names the default and the line of the key that did it.
  const auto [t0, l0] = edit("band_dgamma", "# band_dgamma removed");
  const auto [t1, l1] = edit("band_gamma_stop", "band_gamma_stop = 5e-4", t0);
  run.check({"default band_dgamma", t1, l1,
             "[analysis] band_dgamma = 0.001 (its default: the key is left out) is out of range: allowed in [1e-05, "
             "band_gamma_stop = 5e-04)"});
  run.check({"a one-key scene", "[analysis]\npath_dgamma = 1e-8\n", 2,
             "[analysis] path_dgamma = 1e-08 is out of range: allowed in [1e-05, 0.1]"});
  for (const char* name : {"\"../escape\"", "\"\"", "\".\"", "\"a b\""}) {
    const auto [t, l] = edit("name", std::string("name = ") + name);
    run.check({std::string("name = ") + name, t, l,
               std::string("[output] name = ") + name + " is out of range: allowed " + kNameRange});
  }
  const int series = line_of("series");
  run.check({"series unknown", with_series("[\"polar\", \"profile\"]"), series,
             std::string("[output] series[0] = \"polar\" is out of range: allowed one of ") + kSeries});
  run.check({"series misspelt", with_series("[\"profiles\"]"), series,
             std::string("[output] series[0] = \"profiles\" is out of range: allowed one of ") + kSeries +
                 "; did you mean \"profile\"?"});
  run.check({"series twice", with_series("[\"profile\", \"profile\"]"), series,
             "[output] series[1] = \"profile\" is out of range: allowed each series once (\"profile\" repeats)"});
  const auto [t3, l3] = edit("band", "band = false");
  run.check({"series needs the band", t3, series,
             "[output] series[2] = \"band_evolution\" is out of range: allowed only with [analysis] band = true (it is "
             "false)"});
  const auto [t4, l4] = edit("polar", "polar = false");
  run.check({"series needs polar", t4, series + 1,
             "[output] series[5] = \"polar_onset\" is out of range: allowed only with [analysis] polar = true (it is "
             "false)"});
  const std::string nu0 = std::string("a non-empty array of distinct numbers, each allowed for [model] nu0 (") +
                          kNu0Range + ")";
  run.check({"sweep values empty", with_sweep("parameter = \"nu0\"\nvalues = []\n"), sweep_line(2),
             "[sweep] values = [] is out of range: allowed " + nu0});
  run.check({"sweep values repeat", with_sweep("parameter = \"nu0\"\nvalues = [0.2, 0.2]\n"), sweep_line(2),
             "[sweep] values[1] = 0.2 is out of range: allowed distinct values (0.2 repeats)"});
  run.check({"sweep value out of range", with_sweep("parameter = \"nu0\"\nvalues = [0.2, 0.9]\n"), sweep_line(2),
             "[sweep] values[1] = 0.9: " + out_of_range("nu0", "0.9")});
  run.check({"sweep values missing", with_sweep("parameter = \"nu0\"\n"), sweep_line(0),
             "[sweep] is missing the key 'values' (allowed: " + nu0 + "); every key must be stated, see "
             "scenes/default.toml"});  // [sweep] has no defaults: a sweep needs its parameter and values
  run.check({"sweep extra empty", with_sweep("parameter = \"nu0\"\nvalues = [0.2]\nextra = [{}]\n"), sweep_line(3),
             "[sweep] extra[0] = {} is out of range: allowed at least one key = number"});
  run.check({"sweep extra repeat",
             with_sweep("parameter = \"nu0\"\nvalues = [0.2]\nextra = [{ k_ns = 0.0 }, { k_ns = 0.0 }]\n"),
             sweep_line(3),
             "[sweep] extra[1] = { k_ns = 0.0 } is out of range: allowed cases distinct from the values and from each "
             "other"});
}

TEST_CASE("bad input, scene: an empty, blank, missing or directory scene file", "[bad_input][scene][cli]") {
  SceneRunner run;
  const std::string empty =
      "the scene is empty: it states no key (state at least one; every key left out takes its default, see "
      "scenes/default.toml)";
  run.check({"empty file", "", 1, empty});
  run.check({"blank file", "  \n\n\t\n", 1, empty});
  run.check({"comments only", "# nothing\n", 1, empty});
  const fs::path out = run.dir() / "never";
  const fs::path missing = run.dir() / "missing.toml";
  Run r = shearband("run " + missing.string() + " --out " + out.string());
  CHECK(r.status == 2);
  CHECK(r.err == "shearband run: error: cannot read scene file '" + missing.string() +
                     "': No such file or directory (a scene is a readable TOML file)\n");
  CHECK_FALSE(fs::exists(out));
  r = shearband("run " + run.dir().string() + " --out " + out.string());
  CHECK(r.status == 2);
  CHECK(r.err == "shearband run: error: cannot read scene file '" + run.dir().string() +
                     "': it is a directory (a scene is a TOML file)\n");
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("bad input: an output directory that cannot be created or written", "[bad_input][cli]") {
  TempDir d("unwritable");
  gt::Scene s = gt::test::tiny_scene("unwritable");
  s.band = false;
  s.output.series = {"bifurcation_curve"};
  const fs::path scene = gt::test::write_scene(d.path, s);
  const fs::path file = d.path / "a_file";
  std::ofstream(file) << "x\n";
  const std::string need = "; --out must name a directory that can be created and written\n";
  // below a regular file
  Run r = shearband("run " + scene.string() + " --out " + (file / "sub").string());
  CHECK(r.status == 2);
  CHECK(r.err == "shearband run: error: output directory '" + (file / "sub").string() +
                     "' cannot be created: Not a directory" + need);
  // a regular file
  r = shearband("run " + scene.string() + " --out " + file.string());
  CHECK(r.status == 2);
  CHECK(r.err == "shearband run: error: output directory '" + file.string() + "' exists and is not a directory" + need);
  CHECK(gt::test::slurp(file) == "x\n");
  // a directory without write permission (as root, permissions do not apply: /proc then, whose
  // top level no one can create files in)
  fs::path ro = d.path / "read_only";
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  std::string reason = "Permission denied";
  if (::geteuid() == 0) {
    ro = "/proc";
    reason = "No such file or directory";
  }
  r = shearband("run " + scene.string() + " --out " + ro.string());
  CHECK(r.status == 2);
  CHECK(r.err == "shearband run: error: output directory '" + ro.string() + "' is not writable: " + reason + need);
  if (ro != "/proc") {
    CHECK(gt::test::listing(ro).empty());
    fs::permissions(d.path / "read_only", fs::perms::owner_all);
  }
  CHECK(gt::test::listing(d.path) == std::vector<std::string>{"a_file", "read_only", "unwritable.toml"});
}

TEST_CASE("closest_name: typos within a small edit distance, nothing for unrelated words", "[bad_input][params]") {
  const std::vector<std::string> keys = gt::ModelParams::names();
  CHECK(gt::closest_name("mu2", keys) == "mu");        // an extra character
  CHECK(gt::closest_name("nu", keys) == "nu0");        // a missing one (not "mu": nu0 keeps every letter)
  CHECK(gt::closest_name("kns", keys) == "k_ns");      // a missing "_" (not "k_s")
  CHECK(gt::closest_name("k_tn", keys) == "k_t");      // distance 1 to k_t and k_n: the longer prefix
  CHECK(gt::closest_name("nu0", keys) == "nu0");       // exact
  CHECK(gt::closest_name("NU0", keys) == "nu0");       // case
  CHECK(gt::closest_name("f_intial", keys) == "f_initial");
  CHECK(gt::closest_name("fc_", keys) == "f_c");       // a transposition
  CHECK(gt::closest_name("x", keys).empty());          // one letter: any other is as close as nothing
  CHECK(gt::closest_name("friction", keys).empty());
  CHECK(gt::closest_name("", keys).empty());
  CHECK(gt::did_you_mean("mu2", keys) == "; did you mean 'mu'?");
  CHECK(gt::did_you_mean("spn", {"spin"}, '"') == "; did you mean \"spin\"?");
  CHECK(gt::did_you_mean("zzz", keys).empty());
}
