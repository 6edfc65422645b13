// Scenes (runtime/scene/scene.hpp): parsing, validation errors (key, value, range, line), the round
// trip through to_toml, the shipped scenes/*.toml and the embedded default.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include "gt/params.hpp"
#include "runtime/scene/scene.hpp"
#include "runtime/scene/schema.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;

namespace {

using gt::test::slurp;

const fs::path kScenes = fs::path(GT_SOURCE_DIR) / "scenes";

// The default scene's text with the first line starting with `key = ` replaced by `line`;
// returns the new text and the 1-based number of that line.
std::pair<std::string, int> with_line(const std::string& key, const std::string& line) {
  std::string text(gt::default_scene_text());
  std::istringstream in(text);
  std::string out, l;
  int n = 0, at = 0;
  while (std::getline(in, l)) {
    ++n;
    if (!at && l.rfind(key + " = ", 0) == 0) {
      l = line;
      at = n;
    }
    out += l + "\n";
  }
  REQUIRE(at > 0);
  return {out, at};
}

std::string error_of(const std::string& text) {
  try {
    (void)gt::parse_scene(text, "test.toml");
  } catch (const gt::SceneError& e) {
    return e.what();
  }
  return "";
}

// Field-by-field equality of two scenes (doubles exactly: the text form is the shortest
// round-trip representation, so a round trip must reproduce every bit).
void require_same(const gt::Scene& a, const gt::Scene& b) {
  CHECK(a.description == b.description);
  CHECK(a.model.R == b.model.R);
  CHECK(a.model.k_n == b.model.k_n);
  CHECK(a.model.k_t == b.model.k_t);
  CHECK(a.model.k_s == b.model.k_s);
  CHECK(a.model.k_ns == b.model.k_ns);
  CHECK(a.model.mu == b.model.mu);
  CHECK(a.model.g == b.model.g);
  CHECK(a.model.nu0 == b.model.nu0);
  CHECK(a.model.chi == b.model.chi);
  CHECK(a.model.f_c == b.model.f_c);
  CHECK(a.model.law == b.model.law);
  CHECK(a.model.f_initial_resolved() == b.model.f_initial_resolved());
  CHECK(a.f_initial.kind == b.f_initial.kind);
  CHECK(a.f_initial.value == b.f_initial.value);
  const auto &x = a.analysis, &y = b.analysis;
  CHECK(x.spin == y.spin);
  CHECK(x.thickness == y.thickness);
  CHECK(x.lateral == y.lateral);
  CHECK(x.step_control == y.step_control);
  CHECK(x.void_ratio_limit == y.void_ratio_limit);
  CHECK(x.scan_from_deg == y.scan_from_deg);
  CHECK(x.scan_to_deg == y.scan_to_deg);
  CHECK(x.scan_step_deg == y.scan_step_deg);
  CHECK(x.path_dgamma == y.path_dgamma);
  CHECK(x.path_gamma_max == y.path_gamma_max);
  CHECK(x.onset_tol == y.onset_tol);
  CHECK(x.inclination_tol_deg == y.inclination_tol_deg);
  CHECK(x.band_inclination_deg == y.band_inclination_deg);
  CHECK(x.band_dgamma == y.band_dgamma);
  CHECK(x.band_gamma_stop == y.band_gamma_stop);
  CHECK(x.profile_points == y.profile_points);
  CHECK(x.profile_extent_diameters == y.profile_extent_diameters);
  CHECK(a.band == b.band);
  CHECK(a.polar == b.polar);
  CHECK(a.polar_points == b.polar_points);
  CHECK(a.output.name == b.output.name);
  CHECK(a.output.plots == b.output.plots);
  CHECK(a.output.series == b.output.series);
  REQUIRE(a.sweep.has_value() == b.sweep.has_value());
  if (a.sweep) {
    CHECK(a.sweep->parameter == b.sweep->parameter);
    CHECK(a.sweep->values == b.sweep->values);
    CHECK(a.sweep->extra == b.sweep->extra);
  }
}

}  // namespace

TEST_CASE("the embedded default scene equals scenes/default.toml byte for byte", "[scene]") {
  const std::string file = slurp(kScenes / "default.toml");
  REQUIRE_FALSE(file.empty());
  CHECK(std::string(gt::default_scene_text()) == file);
}

TEST_CASE("the default scene is the paper's Fig. 2 parameters at nu0 = 0.25", "[scene]") {
  const gt::Scene s = gt::default_scene();
  CHECK(s.model.R == 0.005);
  CHECK(s.model.k_n == 4e7);
  CHECK(s.model.k_t == 4e7);
  CHECK(s.model.k_s == 700);
  CHECK(s.model.k_ns == 700);
  CHECK(s.model.g == 0.05);
  CHECK(s.model.nu0 == 0.25);
  CHECK(s.model.chi == 0);
  CHECK(s.model.mu == 0.5);
  CHECK(s.f_initial.kind == gt::FInitialSpec::Kind::printed);
  // (3.2) as printed; the same expression, so equal to the last bit
  CHECK(s.model.f_initial_resolved() == -0.05 * 4e7 * 0.005 / (2 * std::numbers::pi));
  CHECK(s.band);
  CHECK(s.polar);
  CHECK_FALSE(s.analysis.band_inclination_deg.has_value());  // at the curve minimum
  CHECK(s.analysis.band_gamma_stop == 0.4);
  CHECK_FALSE(s.sweep.has_value());
  CHECK(s.output.name == "default");
  CHECK(s.output.series == gt::kSeriesNames);
  const auto cases = gt::scene_cases(s);
  REQUIRE(cases.size() == 1);
  CHECK(cases[0].suffix.empty());
}

TEST_CASE("every scenes/*.toml parses, validates and is named after its file", "[scene]") {
  std::set<std::string> found;
  for (const auto& e : fs::directory_iterator(kScenes)) {
    if (e.path().extension() != ".toml") continue;
    const std::string stem = e.path().stem().string();
    // scenes/fe_*.toml are shearband-fe scenes, parsed by runtime/fe (tests/fe/test_fe_cli.cpp)
    if (stem.rfind("fe_", 0) == 0) continue;
    INFO(e.path().string());
    gt::Scene s;
    // scenes/layer*.toml are `shearband layer` scenes ([layer], no sweep)
    const auto kind = stem.rfind("layer", 0) == 0 ? gt::SceneKind::layer : gt::SceneKind::run;
    REQUIRE_NOTHROW(s = gt::load_scene(e.path(), kind));
    CHECK(s.output.name == stem);
    CHECK_FALSE(s.description.empty());
    std::vector<gt::SceneCase> cases;
    REQUIRE_NOTHROW(cases = gt::scene_cases(s));
    for (const auto& c : cases) CHECK_NOTHROW(c.params.validate());
    found.insert(stem);
  }
  for (const char* n : {"default", "fig2", "fig3", "fig4", "fig5", "fig6", "fig7", "fig8", "fig9"}) {
    INFO(n);
    CHECK(found.count(n) == 1);
  }
}

TEST_CASE("figure scenes: the sweeps and open choices of SHEARBAND.md section 7", "[scene]") {
  const auto fig = [](const char* n) { return gt::load_scene(kScenes / (std::string(n) + ".toml")); };
  const std::vector<double> nus = {0.18, 0.25, 0.33, 0.41};
  for (const char* n : {"fig2", "fig4", "fig6"}) {
    const gt::Scene s = fig(n);
    REQUIRE(s.sweep);
    CHECK(s.sweep->parameter == "nu0");
    CHECK(s.sweep->values == nus);
  }
  const gt::Scene f3 = fig("fig3");
  REQUIRE(f3.sweep);
  CHECK(f3.sweep->values.size() == 3);
  CHECK(f3.f_initial.kind == gt::FInitialSpec::Kind::printed);
  const gt::Scene f5 = fig("fig5");
  REQUIRE(f5.sweep);
  CHECK(f5.sweep->parameter == "R");
  CHECK(std::count(f5.sweep->values.begin(), f5.sweep->values.end(), 0.001) == 1);  // 1 mm
  REQUIRE(f5.sweep->extra.size() == 2);
  CHECK(f5.sweep->extra[0] == gt::ParamSet{{"k_ns", 0.0}});
  const auto c5 = gt::scene_cases(f5);
  REQUIRE(c5.size() == 6);
  CHECK(c5[4].suffix == "k_ns_0");
  CHECK(c5[4].params.k_ns == 0.0);
  CHECK(c5[4].params.k_s == f5.model.k_s);
  CHECK(c5[4].params.R == f5.model.R);
  CHECK(c5[5].params.k_s == 0.0);  // zero rolling resistance altogether
  CHECK(c5[5].params.k_ns == 0.0);
  CHECK(fig("fig4").band);
  CHECK(fig("fig7").output.wants("polar_onset"));
  CHECK(fig("fig8").output.wants("polar_band"));
  CHECK(fig("fig9").output.wants("profile"));
  CHECK(fig("fig6").output.wants("homogeneous_path"));
}

TEST_CASE("scene round trip through to_toml", "[scene]") {
  SECTION("the default scene") {
    const gt::Scene a = gt::default_scene();
    const std::string t = gt::to_toml(a);
    const gt::Scene b = gt::parse_scene(t, "roundtrip.toml");
    require_same(a, b);
    CHECK(gt::to_toml(b) == t);
  }
  SECTION("every option changed from the default, with a sweep and extra cases") {
    gt::Scene a = gt::default_scene();
    a.description = "quote \" backslash \\ tab\t";
    a.model.R = 0.0025;
    a.model.mu = 0.3;
    a.model.chi = 0.2;
    a.model.law = "cohesive";
    a.model.f_c = 12.5;
    a.f_initial = {gt::FInitialSpec::Kind::value, -1234.5678901234567};
    a.analysis.spin = gt::Spin::cosserat;
    a.analysis.thickness = gt::Thickness::two_pi_over_beta;
    a.analysis.lateral = gt::Lateral::eps11_constant;
    a.analysis.step_control = gt::StepControl::adaptive;
    a.analysis.void_ratio_limit = gt::VoidRatioLimit::clamp;
    a.analysis.scan_from_deg = 30;
    a.analysis.scan_to_deg = 80.5;
    a.analysis.scan_step_deg = 0.1;
    a.analysis.path_dgamma = 1e-3;
    a.analysis.path_gamma_max = 0.7;
    a.analysis.onset_tol = 1e-9;
    a.analysis.inclination_tol_deg = 0.001;
    a.analysis.band_inclination_deg = 57.3;
    a.analysis.band_dgamma = 2e-3;
    a.analysis.band_gamma_stop = 0.35;
    a.analysis.profile_points = 101;
    a.analysis.profile_extent_diameters = 12.5;
    a.polar_points = 90;
    a.output.name = "rt-test_1.0";
    a.output.plots = false;
    a.output.series = {"bifurcation_curve", "polar_band"};
    a.sweep = gt::Sweep{"nu0", {0.2, 0.3}, {{{"k_ns", 0.0}, {"k_s", 0.0}}, {{"mu", 0.1}}}};
    const std::string t = gt::to_toml(a);
    INFO(t);
    gt::Scene b;
    REQUIRE_NOTHROW(b = gt::parse_scene(t, "roundtrip.toml"));
    a.model.f_initial = a.f_initial.resolve(a.model);
    require_same(a, b);
    CHECK(gt::to_toml(b) == t);
  }
}

TEST_CASE("f_initial readings: printed, g_kn_R, a number, and a sweep of g carries f_initial", "[scene]") {
  const double pi = std::numbers::pi;
  auto [t1, l1] = with_line("f_initial", "f_initial = \"g_kn_R\"");
  const gt::Scene s1 = gt::parse_scene(t1, "t");
  CHECK(s1.model.f_initial_resolved() == -0.05 * 4e7 * 0.005);  // MODEL.md 7.1, the other reading
  auto [t2, l2] = with_line("f_initial", "f_initial = -2000");
  CHECK(gt::parse_scene(t2, "t").model.f_initial_resolved() == -2000.0);
  const gt::Scene s3 = gt::parse_scene(std::string(gt::default_scene_text()) +
                                           "\n[sweep]\nparameter = \"g\"\nvalues = [0.025, 0.1]\n",
                                       "t");
  const auto c = gt::scene_cases(s3);
  REQUIRE(c.size() == 2);
  CHECK(c[0].label == "g = 0.025");
  CHECK(c[0].suffix == "0.025");
  CHECK(c[0].params.f_initial_resolved() == Approx(-0.025 * 4e7 * 0.005 / (2 * pi)).epsilon(1e-15));
  CHECK(c[1].params.f_initial_resolved() == Approx(-0.1 * 4e7 * 0.005 / (2 * pi)).epsilon(1e-15));
  const gt::Scene s4 = gt::parse_scene(t1 + "\n[sweep]\nparameter = \"R\"\nvalues = [0.001]\n", "t");
  CHECK(gt::scene_cases(s4)[0].params.f_initial_resolved() == -0.05 * 4e7 * 0.001);
}

TEST_CASE("scene errors name the key, the value, the allowed range and the line", "[scene]") {
  SECTION("unknown key") {
    auto [t, line] = with_line("mu", "mu = 0.5\nfriction = 0.4");
    const std::string e = error_of(t);
    CHECK_THAT(e, Catch::Contains("line " + std::to_string(line + 1)) && Catch::Contains("unknown key 'friction'") &&
                      Catch::Contains("[model]") && Catch::Contains("0.4") && Catch::Contains("allowed keys: R, k_n"));
  }
  SECTION("unknown key in [analysis]") {
    auto [t, line] = with_line("spin", "spinn = \"continuum\"");
    const std::string e = error_of(t);
    CHECK_THAT(e, Catch::Contains("line " + std::to_string(line)) && Catch::Contains("unknown key 'spinn'") &&
                      Catch::Contains("\"continuum\"") && Catch::Contains("scan_from_deg"));
  }
  SECTION("unknown table") {
    const std::string e = error_of(std::string(gt::default_scene_text()) + "\n[extras]\nx = 1\n");
    CHECK_THAT(e, Catch::Contains("unknown key 'extras'") && Catch::Contains("line "));
  }
  SECTION("wrong type: a string for a number") {
    auto [t, line] = with_line("k_n", "k_n = \"stiff\"");
    const std::string e = error_of(t);
    CHECK_THAT(e, Catch::Contains("line " + std::to_string(line)) && Catch::Contains("k_n = \"stiff\"") &&
                      Catch::Contains("wrong type") && Catch::Contains("a number") && Catch::Contains("> 0"));
  }
  SECTION("wrong type: a float for an integer") {
    auto [t, line] = with_line("profile_points", "profile_points = 401.5");
    const std::string e = error_of(t);
    CHECK_THAT(e, Catch::Contains("line " + std::to_string(line)) && Catch::Contains("profile_points = 401.5") &&
                      Catch::Contains("an integer") && Catch::Contains("[3, 20001]"));
  }
  SECTION("wrong type: a number for a boolean") {
    auto [t, line] = with_line("band", "band = 1");
    const std::string e = error_of(t);
    CHECK_THAT(e, Catch::Contains("line " + std::to_string(line)) && Catch::Contains("band = 1") &&
                      Catch::Contains("a boolean") && Catch::Contains("true, false"));
  }
  SECTION("out of range: a model parameter, through ModelParams::validate") {
    auto [t, line] = with_line("mu", "mu = -1");
    const std::string e = error_of(t);
    CHECK_THAT(e, Catch::Contains("test.toml, line " + std::to_string(line) + ": parameter mu = -1") &&
                      Catch::Contains(">= 0"));
  }
  SECTION("out of range: the void ratio") {
    auto [t, line] = with_line("nu0", "nu0 = 0.6");
    const std::string e = error_of(t);
    CHECK_THAT(e, Catch::Contains("line " + std::to_string(line)) && Catch::Contains("nu0 = 0.6") &&
                      Catch::Contains("in [0.10"));
  }
  SECTION("out of range: f_initial tensile, and an unknown reading") {
    auto [t, line] = with_line("f_initial", "f_initial = 5.0");
    CHECK_THAT(error_of(t), Catch::Contains("line " + std::to_string(line)) && Catch::Contains("f_initial = 5") &&
                                Catch::Contains("<= 0"));
    auto [t2, line2] = with_line("f_initial", "f_initial = \"twice\"");
    CHECK_THAT(error_of(t2), Catch::Contains("line " + std::to_string(line2)) &&
                                 Catch::Contains("f_initial = \"twice\"") && Catch::Contains("\"g_kn_R\""));
  }
  SECTION("out of range: unknown law") {
    auto [t, line] = with_line("law", "law = \"magic\"");
    CHECK_THAT(error_of(t), Catch::Contains("line " + std::to_string(line)) && Catch::Contains("magic") &&
                                Catch::Contains("known: paper"));
  }
  SECTION("out of range: an analysis option") {
    auto [t, line] = with_line("scan_step_deg", "scan_step_deg = -0.5");
    CHECK_THAT(error_of(t), Catch::Contains("line " + std::to_string(line)) &&
                                Catch::Contains("[analysis] scan_step_deg = -0.5") &&
                                Catch::Contains("out of range: allowed in [0.001, 90]"));
    auto [t2, line2] = with_line("spin", "spin = \"vortex\"");
    CHECK_THAT(error_of(t2), Catch::Contains("line " + std::to_string(line2)) && Catch::Contains("\"vortex\"") &&
                                 Catch::Contains("\"continuum\", \"cosserat\""));
    auto [t3, line3] = with_line("scan_to_deg", "scan_to_deg = -1.0");
    CHECK_THAT(error_of(t3), Catch::Contains("line " + std::to_string(line3)) &&
                                 Catch::Contains("scan_to_deg = -1.0") && Catch::Contains("scan_from_deg = 0"));
  }
  SECTION("out of range: series needing the band when band = false") {
    auto [t, line] = with_line("band", "band = false");
    const std::string e = error_of(t);
    CHECK_THAT(e, Catch::Contains("series[2] = \"band_evolution\"") && Catch::Contains("band = true"));
  }
  SECTION("out of range: the output name") {
    auto [t, line] = with_line("name", "name = \"../escape\"");
    CHECK_THAT(error_of(t), Catch::Contains("line " + std::to_string(line)) && Catch::Contains("../escape") &&
                                Catch::Contains("directory name"));
  }
  SECTION("TOML syntax error") {
    auto [t, line] = with_line("g", "g = = 0.05");
    CHECK_THAT(error_of(t), Catch::Contains("line " + std::to_string(line)) && Catch::Contains("TOML syntax"));
  }
  SECTION("sweep: a value out of range names its own line") {
    const std::string base(gt::default_scene_text());
    const int nlines = static_cast<int>(std::count(base.begin(), base.end(), '\n'));
    const std::string e =
        error_of(base + "[sweep]\nparameter = \"nu0\"\nvalues = [\n  0.25,\n  0.9,\n]\n");
    CHECK_THAT(e, Catch::Contains("line " + std::to_string(nlines + 5)) && Catch::Contains("values[1] = 0.9") &&
                      Catch::Contains("nu0 = 0.9") && Catch::Contains("in [0.10"));
  }
  SECTION("sweep: unknown parameter and unknown extra key") {
    const std::string base(gt::default_scene_text());
    CHECK_THAT(error_of(base + "[sweep]\nparameter = \"law\"\nvalues = [1.0]\n"),
               Catch::Contains("parameter = \"law\"") && Catch::Contains("numeric [model] keys"));
    CHECK_THAT(error_of(base + "[sweep]\nparameter = \"nu0\"\nvalues = [0.2]\nextra = [{ k_x = 0.0 }]\n"),
               Catch::Contains("unknown key 'k_x'") && Catch::Contains("k_ns"));
    CHECK_THAT(error_of(base + "[sweep]\nparameter = \"nu0\"\nvalues = []\n"),
               Catch::Contains("values = []") && Catch::Contains("non-empty"));
  }
  {
    // values that would make a run endless are outside the ranges (review finding)
    const auto [t2, line2] = with_line("path_dgamma", "path_dgamma = 1e-12");
    CHECK_THAT(error_of(t2), Catch::Contains("line " + std::to_string(line2)) &&
                                 Catch::Contains("path_dgamma = 1e-12") && Catch::Contains("[1e-05, 0.1]"));
  }
}

TEST_CASE("band_inclination_deg is optional and range checked", "[scene]") {
  const std::string base(gt::default_scene_text());
  const std::string marker = "# band_inclination_deg = 60.0";
  const auto at = base.find(marker);
  REQUIRE(at != std::string::npos);
  std::string t = base;
  t.replace(at, 2, "");  // uncomment
  CHECK(gt::parse_scene(t, "t").analysis.band_inclination_deg == 60.0);
  std::string bad = t;
  bad.replace(bad.find("band_inclination_deg = 60.0"), 27, "band_inclination_deg = 95.0");
  const int line = 1 + static_cast<int>(std::count(base.begin(), base.begin() + static_cast<long>(at), '\n'));
  CHECK_THAT(error_of(bad), Catch::Contains("line " + std::to_string(line)) &&
                                Catch::Contains("band_inclination_deg = 95.0") && Catch::Contains("in (0, 90)"));
}

// ================================================================== keys left out

TEST_CASE("a key left out takes its default, and to_toml states it", "[scene]") {
  auto [t, line] = with_line("chi", "# chi removed");
  std::string text = t;
  text.replace(text.find("onset_tol = "), std::string("onset_tol = ").size(), "# onset_tol = ");
  const gt::Scene s = gt::parse_scene(text, "t.toml");
  CHECK(s.model.chi == gt::ModelParams{}.chi);
  CHECK(s.analysis.onset_tol == gt::AnalysisOptions{}.onset_tol);
  const std::string out = gt::to_toml(s);
  CHECK_THAT(out, Catch::Contains("\nchi = 0.0\n") && Catch::Contains("\nonset_tol = 1e-08\n"));
  // every key of every table is stated (band_inclination_deg only when set; a parameter of
  // another law than "paper" never: it would be refused)
  for (const auto& p : gt::param_info()) {
    if (gt::param_listed_under(p, "paper")) CHECK_THAT(out, Catch::Contains("\n" + p.name + " = "));
    else CHECK_THAT(out, !Catch::Contains(p.name + " = "));
  }
  for (const auto* fields : {&gt::scene_analysis_fields(), &gt::scene_output_fields()})
    for (const auto& f : *fields)
      if (f.name != "band_inclination_deg") CHECK_THAT(out, Catch::Contains("\n" + f.name + " = "));
}

TEST_CASE("the defaults are the values scenes/default.toml states", "[scene]") {
  // A scene that states only the description and the name resolves to the default scene.
  const gt::Scene d = gt::default_scene();
  const gt::Scene s =
      gt::parse_scene("description = \"" + d.description + "\"\n[output]\nname = \"default\"\n", "other.toml");
  CHECK(gt::to_toml(s) == gt::to_toml(d));
  // and scenes/default.toml states every key (band_inclination_deg and the parameters of the
  // other laws: as the comments they are)
  const std::string file(gt::default_scene_text());
  for (const auto& p : gt::param_info())
    CHECK_THAT(file, Catch::Contains((gt::param_listed_under(p, "paper") ? "\n" : "\n# ") + p.name + " = "));
  for (const auto* fields : {&gt::scene_analysis_fields(), &gt::scene_output_fields()})
    for (const auto& f : *fields) {
      INFO(f.name);
      std::string line = f.optional ? "\n# " : "\n";
      line += f.name;
      line += " = ";
      CHECK_THAT(file, Catch::Contains(line));
    }
}

TEST_CASE("defaults of [output]: the name of the scene file, every series the flags allow", "[scene]") {
  const gt::Scene a = gt::parse_scene("[model]\nnu0 = 0.3\n", "dir/my-run.1.toml");
  CHECK(a.output.name == "my-run.1");
  CHECK(a.output.series == gt::kSeriesNames);
  CHECK(a.output.plots);
  const gt::Scene b = gt::parse_scene("[analysis]\nband = false\n", "odd name!.toml");
  CHECK(b.output.name == "odd_name_");
  CHECK(b.output.series == std::vector<std::string>{"bifurcation_curve", "homogeneous_path", "polar_onset"});
  const gt::Scene c = gt::parse_scene("[analysis]\nband = false\npolar = false\n", "..");
  CHECK(c.output.name == "scene");  // nothing directory-safe is left of ".."
  CHECK(c.output.series == std::vector<std::string>{"bifurcation_curve", "homogeneous_path"});
}

TEST_CASE("scene round trip through to_toml of a resolved short scene", "[scene]") {
  const gt::Scene a = gt::parse_scene(
      "[model]\nf_initial = \"g_kn_R\"\n[analysis]\nband_inclination_deg = 55.5\npolar = false\n"
      "[sweep]\nparameter = \"mu\"\nvalues = [0.3, 0.6]\n",
      "short.toml");
  const std::string t = gt::to_toml(a);
  INFO(t);
  gt::Scene b;
  REQUIRE_NOTHROW(b = gt::parse_scene(t, "scene.toml"));
  require_same(a, b);
  CHECK(gt::to_toml(b) == t);
  CHECK(b.output.name == "short");  // stated in the resolved text, not taken from "scene.toml"
}

namespace {

// summary.json without its scene_source line (the one line that names the scene file).
std::string without_source(const std::string& summary) {
  std::istringstream in(summary);
  std::string o, l;
  while (std::getline(in, l))
    if (l.find("\"scene_source\": ") == std::string::npos) o += l + "\n";
  return o;
}

}  // namespace

TEST_CASE("a one-line scene runs, and its scene.toml re-runs to the same files", "[scene][run][cli]") {
  gt::test::TempDir d("one_line");
  // One line: an inline [analysis] table of a coarse scan and a short band (well under a second).
  const fs::path scene = d.path / "one.toml";
  std::ofstream(scene) << "analysis = { scan_from_deg = 50.0, scan_to_deg = 70.0, scan_step_deg = 10.0, "
                          "path_dgamma = 2e-3, onset_tol = 1e-6, inclination_tol_deg = 0.1, band_dgamma = 0.02, "
                          "band_gamma_stop = 0.3, profile_points = 21, polar_points = 36 }\n";
  const fs::path a = d.path / "a", b = d.path / "b";
  const gt::test::Run r1 = gt::test::shearband("run " + scene.string() + " --no-plots --out " + a.string());
  INFO(r1.err);
  REQUIRE(r1.status == 0);
  REQUIRE(fs::exists(a / "scene.toml"));
  const std::string resolved = slurp(a / "scene.toml");
  const gt::Scene s = gt::parse_scene(resolved, "scene.toml");
  CHECK(s.output.name == "one");
  CHECK(s.analysis.profile_points == 21);
  CHECK(s.model.chi == 0.0);  // left out: the default, stated in scene.toml
  CHECK_THAT(resolved, Catch::Contains("\nchi = 0.0\n") && Catch::Contains("\nspin = \"continuum\"\n"));
  CHECK_THAT(slurp(a / "summary.json"), Catch::Contains("\"scene.toml\""));  // listed with the outputs
  // scene.toml run again: the same scene.toml, CSV files and summary.json byte for byte (the
  // summary's scene_source names the other file)
  const gt::test::Run r2 = gt::test::shearband("run " + (a / "scene.toml").string() + " --no-plots --out " + b.string());
  INFO(r2.err);
  REQUIRE(r2.status == 0);
  const auto files = gt::test::listing(a);
  REQUIRE(files == gt::test::listing(b));
  size_t compared = 0;
  for (const auto& f : files) {
    INFO(f);
    if (f == "timing.json") continue;  // wall-clock times
    if (f == "summary.json") CHECK(without_source(slurp(a / f)) == without_source(slurp(b / f)));
    else CHECK(slurp(a / f) == slurp(b / f));
    ++compared;
  }
  CHECK(compared == 9);  // 7 CSV series, scene.toml, summary.json
}

TEST_CASE("shearband run --help lists every scene key with its default, from the tables", "[scene][cli]") {
  const gt::test::Run h = gt::test::shearband("run --help");
  REQUIRE(h.status == 0);
  for (const auto& p : gt::param_info()) CHECK_THAT(h.out, Catch::Contains("    " + p.name + " = "));
  CHECK_THAT(h.out, Catch::Contains("    law = \"paper\""));
  for (const auto* fields : {&gt::scene_analysis_fields(), &gt::scene_output_fields()})
    for (const auto& f : *fields) {
      INFO(f.name);
      CHECK_THAT(h.out, Catch::Contains("    " + f.name + " = " + std::string(f.kind == gt::FieldKind::choice ? "\"" : "") +
                                        (f.default_note.empty() ? gt::default_text(f) : "(" + f.default_note + ")")));
      CHECK_THAT(h.out, Catch::Contains(f.doc));
    }
  const gt::test::Run top = gt::test::shearband("eval --help");
  for (const auto& p : gt::param_info()) CHECK_THAT(top.out, Catch::Contains("  " + p.name + "=" + gt::param_default_text(p)));
}

// The f_initial readings are named and resolved in one place (gt::FInitialSpec); the scene
// parser and the C ABI / Python parameter reader (gt::params_from_text) must resolve
// each reading to the same value, with the scene's own g, k_n and R.
TEST_CASE("f_initial readings: a scene and params_from_text resolve them alike", "[scene]") {
  for (const std::string reading : {"\"printed\"", "\"g_kn_R\"", "-12.5"}) {
    const std::string text = "[model]\ng = 0.07\nk_n = 3.0e7\nR = 0.004\nf_initial = " + reading + "\n";
    const gt::Scene s = gt::parse_scene(text, "f_initial.toml");
    const std::string bare = reading[0] == '"' ? reading.substr(1, reading.size() - 2) : reading;
    // The f_initial pair first: the reading resolves with the g, k_n, R that follow it.
    const gt::ModelParams p = gt::params_from_text(
        {{"f_initial", bare}, {"g", "0.07"}, {"k_n", "3.0e7"}, {"R", "0.004"}});
    INFO("f_initial = " << reading);
    CHECK(s.model.f_initial_resolved() == p.f_initial_resolved());
  }
  CHECK(gt::params_from_text({{"f_initial", "g_kn_R"}}).f_initial_resolved() == -0.05 * 4e7 * 0.005);
  CHECK_FALSE(gt::FInitialSpec::reading("G_KN_R"));
}
