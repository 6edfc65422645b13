// The one validation of the analysis options (runtime/analysis/option_fields.hpp): the library's
// entry points and the scene parser refuse the same values with the same words. Before it, the
// library took profile_points = 2, onset_tol >= path_dgamma and a NaN band_inclination_deg that
// the scene parser refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "runtime/analysis/option_fields.hpp"
#include "runtime/scene/scene.hpp"
#include "runtime/scene/schema.hpp"

namespace {

const gt::Model& model() {
  static const gt::Model m(gt::ModelParams{});
  return m;
}

// The message of bifurcation_curve and of band_evolution (both validate first, before any work).
std::pair<std::string, std::string> library_errors(const gt::AnalysisOptions& o) {
  std::string a, b;
  try {
    (void)gt::bifurcation_curve(model(), o);
  } catch (const std::invalid_argument& e) {
    a = e.what();
  }
  try {
    (void)gt::band_evolution(model(), o, gt::BifurcationCurve{});
  } catch (const std::invalid_argument& e) {
    b = e.what();
  }
  return {a, b};
}

std::string scene_error(const std::string& text) {
  try {
    (void)gt::parse_scene(text, "s.toml");
  } catch (const gt::SceneError& e) {
    return e.what();
  }
  return "";
}

struct Case {
  const char* what;
  void (*apply)(gt::AnalysisOptions&);
  const char* scene;       // the same value in a scene (on its line 2)
  const char* lib_tail;    // "<key> = <value> is out of range: allowed <range>", spelled out;
  const char* scene_tail;  // the same, the value as the scene writes it
};

}  // namespace

TEST_CASE("options: the library and the scene refuse the same values with the same words", "[options][scene]") {
  const Case cases[] = {
      {"profile_points = 2", [](gt::AnalysisOptions& o) { o.profile_points = 2; }, "[analysis]\nprofile_points = 2\n",
       "profile_points = 2 is out of range: allowed an integer in [3, 20001]",
       "profile_points = 2 is out of range: allowed an integer in [3, 20001]"},
      {"onset_tol = path_dgamma", [](gt::AnalysisOptions& o) { o.onset_tol = o.path_dgamma; },
       "[analysis]\nonset_tol = 2e-4\n", "onset_tol = 2e-04 is out of range: allowed in [1e-14, path_dgamma = 2e-04)",
       "onset_tol = 2e-04 is out of range: allowed in [1e-14, path_dgamma = 2e-04)"},
      {"onset_tol > path_dgamma", [](gt::AnalysisOptions& o) { o.onset_tol = 1e-3; },
       "[analysis]\nonset_tol = 1e-3\n", "onset_tol = 0.001 is out of range: allowed in [1e-14, path_dgamma = 2e-04)",
       "onset_tol = 0.001 is out of range: allowed in [1e-14, path_dgamma = 2e-04)"},
      {"band_inclination_deg = nan",
       [](gt::AnalysisOptions& o) { o.band_inclination_deg = std::numeric_limits<double>::quiet_NaN(); },
       "[analysis]\nband_inclination_deg = nan\n",
       "band_inclination_deg = nan is out of range: allowed in (0, 90) (or leave the key out)",
       "band_inclination_deg = nan is out of range: allowed in (0, 90) (or leave the key out)"},
      // refused before too, by both (with other words in the library)
      {"scan_step_deg = 0", [](gt::AnalysisOptions& o) { o.scan_step_deg = 0; }, "[analysis]\nscan_step_deg = 0.0\n",
       "scan_step_deg = 0 is out of range: allowed in [0.001, 90]",
       "scan_step_deg = 0.0 is out of range: allowed in [0.001, 90]"},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    gt::AnalysisOptions o;
    c.apply(o);
    const auto [curve, band] = library_errors(o);
    CHECK(curve == std::string("analysis option ") + c.lib_tail);
    CHECK(band == curve);
    CHECK(scene_error(c.scene) == std::string("s.toml, line 2: [analysis] ") + c.scene_tail);
  }
}

TEST_CASE("options: the defaults pass, a single inclination is a valid scan for both", "[options][scene]") {
  CHECK_NOTHROW(gt::validate(gt::AnalysisOptions{}));
  CHECK_FALSE(gt::first_violation(gt::analysis_fields(), gt::AnalysisOptions{}).has_value());
  gt::Scene d;
  d.output.name = "d";
  d.output.series = gt::default_series(true, true);
  CHECK_FALSE(gt::first_violation(gt::scene_analysis_fields(), d).has_value());
  CHECK_FALSE(gt::first_violation(gt::scene_output_fields(), d).has_value());
  gt::AnalysisOptions o;
  o.scan_from_deg = o.scan_to_deg = 60.0;
  CHECK_NOTHROW(gt::validate(o));
  const gt::Scene s = gt::parse_scene("[analysis]\nscan_from_deg = 60.0\nscan_to_deg = 60.0\n", "s.toml");
  CHECK(s.analysis.scan_to_deg == 60.0);
  // below it, both refuse
  o.scan_to_deg = 59.0;
  CHECK_THROWS_WITH(gt::validate(o), "analysis option scan_to_deg = 59 is out of range: allowed in [scan_from_deg = "
                                     "60, 180]");
  CHECK(scene_error("[analysis]\nscan_from_deg = 60.0\nscan_to_deg = 59.0\n") ==
        "s.toml, line 3: [analysis] scan_to_deg = 59.0 is out of range: allowed in [scan_from_deg = 60, 180]");
}

TEST_CASE("options: an iteration bound below 1 is refused by the library", "[options]") {
  gt::AnalysisOptions o;
  o.limits.minimiser = 0;
  CHECK_THROWS_WITH(gt::validate(o),
                    "analysis option limits: every bound must be >= 1 (band_steps >= 0, 0 = automatic)");
}

TEST_CASE("options: the analysis table lists every scene key of [analysis] but band, polar, polar_points",
          "[options][scene]") {
  std::vector<std::string> lib, scene;
  for (const auto& f : gt::analysis_fields()) lib.push_back(f.name);
  for (const auto& f : gt::scene_analysis_fields())
    if (f.name != "band" && f.name != "polar" && f.name != "polar_points") scene.push_back(f.name);
  CHECK(lib == scene);
  CHECK(lib.size() == 18);  // the members of AnalysisOptions but limits (runtime/analysis/solver.hpp)
}
