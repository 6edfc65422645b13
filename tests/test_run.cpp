// `shearband run`: the pointwise contact law of the polar data (runtime/analysis/polar.hpp)
// against the model's stress integrals, atomic file writes (runtime/io/atomic_file.hpp), the
// JSON value of the outputs (runtime/io/json.hpp), runs of tiny scenes through the binary
// (documented files and summary keys, no *.tmp left, bad scenes write nothing), the plot
// script's colours and where the program finds it.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "gt/model.hpp"
#include "runtime/analysis/polar.hpp"
#include "runtime/io/atomic_file.hpp"
#include "runtime/io/json.hpp"
#include "runtime/scene/scene.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;

namespace {

using gt::test::any_tmp;
using gt::test::listing;
using gt::test::Run;
using gt::test::shearband;
using gt::test::slurp;
using gt::test::TempDir;
using gt::test::tiny_scene;
using gt::test::write_scene;

std::string first_line(const fs::path& p) {
  std::ifstream in(p);
  std::string l;
  std::getline(in, l);
  return l;
}

bool have_matplotlib() {
  return ::access("/usr/bin/python3", X_OK) == 0 &&
         std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0;
}

// Stress and couple stress (3.17)–(3.18) by the midpoint rule over the pointwise contact law.
gt::Response integrate_pointwise(const gt::ModelParams& p, const gt::State& q, int n, double* max_abs_M) {
  const double pi = std::numbers::pi;
  const double nu = p.nu0 + (1 + p.nu0) * (q[0] + q[3]);  // (3.25)
  const double N = gt::coordination_number(nu);
  const double pref = 1.0 / (pi * p.R * (1 + nu));
  gt::Response s{};
  *max_abs_M = 0;
  const double h = 2 * pi / n;
  for (int i = 0; i < n; ++i) {
    const double th = (i + 0.5) * h;
    const gt::ContactForce c = gt::contact_force(p, q, th);
    const double nn[2] = {std::cos(th), std::sin(th)}, tt[2] = {-nn[1], nn[0]};
    const double phi = N / (2 * pi) * (1 + p.chi * std::cos(2 * th));
    const double f[2] = {c.f_n * nn[0] + c.f_t * tt[0], c.f_n * nn[1] + c.f_t * tt[1]};
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) s[static_cast<size_t>(2 * a + b)] += pref * f[a] * nn[b] * phi * h;
      s[static_cast<size_t>(4 + a)] += pref * (c.M - p.R * c.f_t) * nn[a] * phi * h;
    }
    *max_abs_M = std::max(*max_abs_M, std::abs(c.M));
  }
  return s;
}

}  // namespace

TEST_CASE("pointwise contact law: its integral is the model's stress, its modes the model's regions", "[run]") {
  struct Case {
    const char* what;
    gt::ModelParams p;
    gt::State q;
  };
  std::vector<Case> cases;
  gt::ModelParams p0;
  cases.push_back({"isotropic start", p0, {0, 0, 0, 0, 0, 0}});
  cases.push_back({"kappa = 0, contacts lost", p0, {0.0678, 0, 0, -0.135, 0, 0}});
  gt::ModelParams p1;
  p1.mu = 0.4;
  cases.push_back({"general state with curvature", p1, {0.001, 0.0002, -0.0001, -0.002, 3, 1}});
  gt::ModelParams p2;
  p2.chi = 0.3;
  p2.f_initial = -2000.0;
  cases.push_back({"anisotropic fabric", p2, {0.004, 0.001, -0.0005, -0.006, -2, 5}});
  gt::ModelParams p3;
  p3.law = "cohesive";
  p3.f_c = 500;
  cases.push_back({"cohesive law in tension", p3, {0.0025, 0.0004, 0.0001, -0.003, 1, -2}});
  for (const auto& c : cases) {
    INFO(c.what);
    const gt::Model model(c.p);
    const gt::Evaluation ev = model.evaluate(c.q, false);
    const int n = 200000;
    double max_M = 0;
    const gt::Response s = integrate_pointwise(c.p, c.q, n, &max_M);
    double sig_scale = 0;
    for (int i = 0; i < 4; ++i) sig_scale = std::max(sig_scale, std::abs(ev.s[static_cast<size_t>(i)]));
    // σ: the forces are continuous in θ (MODEL.md §6), only their slope jumps at a boundary, so
    // the midpoint rule errs by O(h²) ≈ 1e-9 relative; 1e-7 leaves a wide margin.
    for (int i = 0; i < 4; ++i) CHECK(std::abs(s[static_cast<size_t>(i)] - ev.s[static_cast<size_t>(i)]) <= 1e-7 * sig_scale);
    // μ: M jumps at slip and contact boundaries (≤ 12 boundaries, each jump ≤ 2 max|M|); the
    // midpoint rule errs by at most |jump|·h per boundary, times the prefactor and max Φ. The
    // smooth part errs like σ, relative to R·σ (μ carries one length more than σ).
    const double pi = std::numbers::pi;
    const double nu = ev.nu;
    const double bound = 1.0 / (pi * c.p.R * (1 + nu)) * gt::coordination_number(nu) / (2 * pi) * (1 + c.p.chi) * 12 *
                             2 * max_M * (2 * pi / n) +
                         1e-7 * c.p.R * sig_scale;
    for (int i = 4; i < 6; ++i) CHECK(std::abs(s[static_cast<size_t>(i)] - ev.s[static_cast<size_t>(i)]) <= bound);
    // Modes: at the middle of every region of the model's partition, the pointwise law agrees.
    for (const auto& r : ev.regions) {
      if (r.to - r.from < 1e-6) continue;
      const double mid = 0.5 * (r.from + r.to);
      CHECK(gt::mode_name(gt::contact_force(c.p, c.q, mid).mode) == std::string(gt::mode_name(r.mode)));
    }
  }
}

TEST_CASE("polar data: scaled by the fabric-weighted mean normal force of contacting directions", "[run]") {
  gt::ModelParams p;
  p.chi = 0.5;
  const gt::PolarData iso = gt::polar_data(p, {0, 0, 0, 0, 0, 0}, 72);
  REQUIRE(iso.samples.size() == 72);
  CHECK(iso.mean_fn == Approx(p.f_initial_resolved()).epsilon(1e-14));
  CHECK(iso.contact_fraction == Approx(1.0).epsilon(1e-14));
  for (const auto& s : iso.samples) {
    CHECK(s.c.mode == gt::Mode::stick);
    CHECK(s.fn_scaled == Approx(1.0).epsilon(1e-14));
    CHECK(s.ft_scaled == 0.0);
  }
  // A state with lost contacts: <f_n> lies between the extreme normal forces in contact, the
  // scaled normal force is positive in contact and zero elsewhere.
  gt::ModelParams p0;
  const gt::PolarData d = gt::polar_data(p0, {0.0678, 0, 0, -0.135, 0, 0}, 360);
  double lo = 0, hi = -INFINITY;
  int lost = 0;
  for (const auto& s : d.samples) {
    if (s.c.mode == gt::Mode::none) {
      ++lost;
      CHECK(s.fn_scaled == 0.0);
      continue;
    }
    lo = std::min(lo, s.c.f_n);
    hi = std::max(hi, s.c.f_n);
    CHECK(s.fn_scaled > 0);
  }
  CHECK(lost > 0);
  CHECK(d.mean_fn >= lo);
  CHECK(d.mean_fn <= hi);
  CHECK(d.contact_fraction == Approx(1.0 - lost / 360.0).epsilon(1e-12));  // χ = 0: equal weights
  // contacts are lost perpendicular to the compression (X2): around θ = 0 and 180°
  CHECK(d.samples[0].c.mode == gt::Mode::none);
  CHECK(d.samples[180].c.mode == gt::Mode::none);
  CHECK(d.samples[90].c.mode != gt::Mode::none);
  gt::ModelParams bad;
  bad.law = "unknown-law";
  CHECK_THROWS_AS(gt::contact_force(bad, {0, 0, 0, 0, 0, 0}, 0.0), std::invalid_argument);
}

TEST_CASE("Json: escaping, non-finite numbers as null, the indented and the one-line layout", "[run][json]") {
  using gt::Json;
  // RFC 8259 section 7: quote, backslash and the control characters below 0x20 are escaped.
  CHECK(gt::json_quote("a\"b\\c\nd\te\x01") == "\"a\\\"b\\\\c\\nd\\te\\u0001\"");
  Json o = Json::obj();
  o.add("x", Json::num(0.1)).add("nan", Json::num(NAN)).add("inf", Json::num(INFINITY)).add("n", Json::integer(100000));
  o.add("v", Json::arr().push(Json::num(1)).push(Json::boolean(true)).push(Json::str("s")));
  o.add("rows", Json::arr().push(Json::arr().push(Json::num(1))).push(Json::obj()));
  o.insert(1, "first", Json::null());
  CHECK(o.compact() ==
        "{\"x\": 0.1, \"first\": null, \"nan\": null, \"inf\": null, \"n\": 100000, \"v\": [1, true, \"s\"], "
        "\"rows\": [[1], {}]}");
  CHECK(o.text() ==
        "{\n  \"x\": 0.1,\n  \"first\": null,\n  \"nan\": null,\n  \"inf\": null,\n  \"n\": 100000,\n"
        "  \"v\": [1, true, \"s\"],\n  \"rows\": [\n    [1],\n    {}\n  ]\n}\n");
  REQUIRE(o.find("v") != nullptr);
  CHECK(o.find("v")->elements().size() == 3);
  CHECK(o.find("missing") == nullptr);
}

TEST_CASE("write_file_atomic writes through a temporary file and leaves none behind", "[run]") {
  TempDir d("atomic");
  const fs::path f = d.path / "a.csv";
  gt::write_file_atomic(f, "x,y\n1,2\n");
  CHECK(slurp(f) == "x,y\n1,2\n");
  gt::write_file_atomic(f, "replaced\n");
  CHECK(slurp(f) == "replaced\n");
  CHECK(listing(d.path) == std::vector<std::string>{"a.csv"});
  CHECK_THROWS_AS(gt::write_file_atomic(d.path / "missing_dir" / "b.csv", "z"), gt::OutputError);
  CHECK_FALSE(any_tmp(d.path));
}

TEST_CASE("shearband run on a tiny scene writes the documented files and summary keys", "[run][cli]") {
  TempDir d("tiny");
  const fs::path scene = write_scene(d.path, tiny_scene("tiny"));
  const fs::path out = d.path / "out";
  const Run r = shearband("run " + scene.string() + " --out " + out.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::vector<std::string> expected = {"band_evolution.csv", "bifurcation_curve.csv", "homogeneous_path.csv",
                                             "polar_band.csv",     "polar_onset.csv",       "profile.csv",
                                             "profile_history.csv", "scene.toml",     "summary.json",
                                             "timing.json"};
  CHECK(listing(out) == expected);
  CHECK_FALSE(any_tmp(out));
  CHECK(first_line(out / "bifurcation_curve.csv") == "inclination_deg,gamma,crossing");
  CHECK_THAT(first_line(out / "band_evolution.csv"),
             Catch::StartsWith("gamma,thickness_diameters,beta,V1,V2,nu_centre,sigma11,"));
  const char* validity_columns =
      ",overlap_over_R,coordination_number,contact_fraction,sliding_fraction,nu_to_min,nu_to_max";
  CHECK_THAT(first_line(out / "band_evolution.csv"),
             Catch::EndsWith(std::string(",modes_centre,moment_residual") + validity_columns));
  CHECK(first_line(out / "homogeneous_path.csv") == std::string("gamma,e11,e22,nu,sigma11,sigma22") + validity_columns);
  CHECK_THAT(first_line(out / "profile.csv"), Catch::StartsWith("y,omega,nu,"));
  CHECK(first_line(out / "profile_history.csv") == "step,gamma,y,y_diameters,omega");
  CHECK_THAT(first_line(out / "homogeneous_path.csv"), Catch::StartsWith("gamma,e11,e22,nu,"));
  CHECK_THAT(first_line(out / "polar_onset.csv"), Catch::StartsWith("theta_deg,fn_scaled,ft_scaled,mode,"));
  CHECK_THAT(first_line(out / "polar_band.csv"), Catch::StartsWith("theta_deg,fn_scaled,ft_scaled,mode,"));
  const std::string sum = slurp(out / "summary.json");
  for (const char* key : {"\"scene\": \"tiny\"", "\"parameters\": {", "\"options\": {", "\"onset\": {",
                          "\"shear_strain\": ", "\"inclination_deg\": ", "\"crossing\": ", "\"band\": {",
                          "\"status\": ", "\"final_shear_strain\": ", "\"thickness_diameters_final\": ",
                          "\"f_initial_spec\": \"printed\"", "\"spin\": \"continuum\"",
                          "\"thickness\": \"pi_over_beta\"", "\"mu\": 0.5", "\"plots\": {", "\"status\": \"disabled\"",
                          "\"void_ratio_limit\": \"stop\"", "\"moment_residual_max\": ", "\"moment_residual_final\": ",
                          "\"validity\": {", "\"max_overlap_over_R\": ", "\"gamma_at_max_overlap\": "})
    CHECK_THAT(sum, Catch::Contains(key));
  // wall-clock times are in timing.json only (summary.json is deterministic)
  CHECK_THAT(sum, !Catch::Contains("timing_s"));
  CHECK_THAT(slurp(out / "timing.json"), Catch::Contains("\"timing_s\": ") && Catch::Contains("\"runs\": ["));
  CHECK_THAT(sum, Catch::Contains("\"timing.json\""));  // listed among the files
  // the tiny scene's band forms: an onset was found (the default parameters bifurcate near γ = 0.2)
  CHECK_THAT(sum, !Catch::Contains("\"shear_strain\": null"));
  // 36 polar directions and 21 profile points, plus the header line
  const std::string polar = slurp(out / "polar_onset.csv");
  CHECK(std::count(polar.begin(), polar.end(), '\n') == 37);
  const std::string prof = slurp(out / "profile.csv");
  CHECK(std::count(prof.begin(), prof.end(), '\n') == 22);
  // The homogeneous path is the states the analysis marched: it ends at the band's onset, the
  // state of the band's first record (the same double, so the same shortest text).
  const std::string path = slurp(out / "homogeneous_path.csv"), bandcsv = slurp(out / "band_evolution.csv");
  const size_t last = path.rfind('\n', path.size() - 2) + 1;
  const size_t first = bandcsv.find('\n') + 1;
  CHECK(path.substr(last, path.find(',', last) - last) == bandcsv.substr(first, bandcsv.find(',', first) - first));
  if (::access("/usr/bin/python3", X_OK) == 0) {  // the summary is valid JSON
    CHECK(std::system(("/usr/bin/python3 -c 'import json,sys; json.load(open(sys.argv[1]))' " +
                       (out / "summary.json").string())
                          .c_str()) == 0);
  }
}

TEST_CASE("shearband run states spin none and void_ratio_limit in summary.json and scene.toml", "[run][cli][readings]") {
  TempDir d("readings");
  gt::Scene sc = tiny_scene("readings");
  sc.analysis.spin = gt::Spin::none;
  sc.analysis.void_ratio_limit = gt::VoidRatioLimit::extrapolate;
  const fs::path scene = write_scene(d.path, sc);
  const fs::path out = d.path / "out";
  const Run r = shearband("run " + scene.string() + " --out " + out.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string sum = slurp(out / "summary.json"), resolved = slurp(out / "scene.toml");
  CHECK_THAT(sum, Catch::Contains("\"spin\": \"none\"") && Catch::Contains("\"void_ratio_limit\": \"extrapolate\""));
  CHECK_THAT(resolved, Catch::Contains("\nspin = \"none\"") && Catch::Contains("\nvoid_ratio_limit = \"extrapolate\""));
}

TEST_CASE("shearband run of a sweep writes one file per case and the minima", "[run][cli]") {
  TempDir d("sweep");
  gt::Scene s = tiny_scene("tinysweep");
  s.band = false;
  s.polar = false;
  s.output.series = {"bifurcation_curve"};
  s.sweep = gt::Sweep{"nu0", {0.25, 0.33}, {{{"k_ns", 0.0}}}};
  const fs::path scene = write_scene(d.path, s);
  const fs::path out = d.path / "o";
  const Run r = shearband("run " + scene.string() + " --out " + out.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(listing(out) == std::vector<std::string>{"bifurcation_curve_0.25.csv", "bifurcation_curve_0.33.csv",
                                                  "bifurcation_curve_k_ns_0.csv", "scene.toml",
                                                  "summary.json", "sweep_minima.csv", "timing.json"});
  const std::string minima = slurp(out / "sweep_minima.csv");
  CHECK_THAT(minima, Catch::StartsWith("nu0,label,inclination_deg,gamma,crossing\n0.25,nu0 = 0.25,"));
  CHECK(std::count(minima.begin(), minima.end(), '\n') == 4);
  const std::string sum = slurp(out / "summary.json");
  CHECK_THAT(sum, Catch::Contains("\"primary_run\": 0") && Catch::Contains("\"label\": \"k_ns = 0\"") &&
                      Catch::Contains("\"status\": \"not_run\""));
}

TEST_CASE("shearband run without matplotlib warns, writes CSV and JSON, exits 0", "[run][cli]") {
  TempDir d("nompl");
  gt::Scene s = tiny_scene("nompl");
  s.output.plots = true;
  s.band = false;
  s.output.series = {"bifurcation_curve", "polar_onset"};
  const fs::path scene = write_scene(d.path, s);
  // A python whose site packages are hidden (-S) cannot import matplotlib; without
  // /usr/bin/python3 a python that does not exist tests the same path.
  std::string python = "/nonexistent/python3";
  if (::access("/usr/bin/python3", X_OK) == 0) {
    python = (d.path / "python-no-site").string();
    std::ofstream(python) << "#!/bin/sh\nexec /usr/bin/python3 -S \"$@\"\n";
    fs::permissions(python, fs::perms::owner_all);
  }
  const fs::path out = d.path / "o";
  const Run r = shearband("run " + scene.string() + " --out " + out.string(), "GT_PYTHON=" + python);
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK_THAT(r.err, Catch::Contains("warning") && (Catch::Contains("matplotlib") || Catch::Contains("could not be run")));
  CHECK(listing(out) ==
        std::vector<std::string>{"bifurcation_curve.csv", "polar_onset.csv", "scene.toml", "summary.json",
                                 "timing.json"});
  CHECK_THAT(slurp(out / "summary.json"), Catch::Contains("\"status\": \"skipped\""));
  CHECK_FALSE(any_tmp(out));
}

TEST_CASE("shearband run exits 4 when the plot script fails, with CSV and JSON written", "[run][cli]") {
  TempDir d("badplot");
  gt::Scene s = tiny_scene("badplot");
  s.output.plots = true;
  s.band = false;
  s.output.series = {"bifurcation_curve"};
  const fs::path scene = write_scene(d.path, s);
  // The "python" is /bin/sh and the "plot script" a shell script that fails.
  const fs::path script = d.path / "fail.sh";
  std::ofstream(script) << "exit 1\n";
  const fs::path out = d.path / "o";
  const Run r = shearband("run " + scene.string() + " --out " + out.string(),
                          "GT_PYTHON=/bin/sh GT_PLOT_SCRIPT=" + script.string());
  INFO(r.err);
  CHECK(r.status == 4);
  CHECK_THAT(slurp(out / "summary.json"), Catch::Contains("\"status\": \"failed\""));
  CHECK(fs::exists(out / "bifurcation_curve.csv"));
  CHECK_FALSE(any_tmp(out));
}

TEST_CASE("shearband run makes the PNG plots when matplotlib is there", "[run][cli][plots]") {
  if (!have_matplotlib()) {
    WARN("no matplotlib for /usr/bin/python3: plot test skipped");
    return;
  }
  TempDir d("plots");
  gt::Scene s = tiny_scene("plots");
  s.output.plots = true;
  const fs::path scene = write_scene(d.path, s);
  const fs::path out = d.path / "o";
  const Run r = shearband("run " + scene.string() + " --out " + out.string(), "GT_PYTHON=/usr/bin/python3");
  INFO(r.err);
  REQUIRE(r.status == 0);
  for (const char* png : {"bifurcation_curves.png", "band_thickness.png", "void_ratio.png", "polar_onset.png",
                          "polar_band.png", "rotation_profile.png"}) {
    INFO(png);
    CHECK(fs::file_size(out / png) > 1000);
  }
  CHECK_THAT(slurp(out / "summary.json"), Catch::Contains("\"status\": \"ok\"") && Catch::Contains("rotation_profile.png"));
  CHECK_FALSE(any_tmp(out));
}

TEST_CASE("runtime/plot/plot.py gives each case one colour in every figure", "[run][cli][plots]") {
  if (!have_matplotlib()) {
    WARN("no matplotlib for /usr/bin/python3: plot colour test skipped");
    return;
  }
  // A sweep whose first case (nu0 = 0.18, dense) has no band: it is in the bifurcation curves
  // and the void ratio but not in the band thickness or the rotation profile, so colours taken
  // from the position in each figure's own list would shift there.
  TempDir d("colours");
  gt::Scene s = tiny_scene("colours");
  s.polar = false;
  s.output.series = {"bifurcation_curve", "homogeneous_path", "band_evolution", "profile"};
  s.sweep = gt::Sweep{"nu0", {0.18, 0.25, 0.33}, {}};
  const fs::path scene = write_scene(d.path, s);
  const fs::path out = d.path / "o";
  const Run r = shearband("run " + scene.string() + " --out " + out.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  REQUIRE_FALSE(fs::exists(out / "band_evolution_0.18.csv"));
  REQUIRE(fs::exists(out / "band_evolution_0.25.csv"));
  // The script as the build placed it beside the executables, run with Axes.plot wrapped so
  // that each line's figure (the PNG it is saved to), label and colour are printed.
  const fs::path rec = d.path / "record.py";
  std::ofstream(rec) << "import runpy, sys\n"
                        "import matplotlib\n"
                        "matplotlib.use('Agg')\n"
                        "import matplotlib.axes, matplotlib.colors, matplotlib.figure\n"
                        "lines, plot, save = [], matplotlib.axes.Axes.plot, matplotlib.figure.Figure.savefig\n"
                        "def rec_plot(self, *a, **k):\n"
                        "    got = plot(self, *a, **k)\n"
                        "    lines.extend((l.get_label(), matplotlib.colors.to_hex(l.get_color())) for l in got)\n"
                        "    return got\n"
                        "def rec_save(self, name, *a, **k):\n"
                        "    for label, c in lines: print('line\\t%s\\t%s\\t%s' % (name, c, label))\n"
                        "    del lines[:]\n"
                        "    return save(self, name, *a, **k)\n"
                        "matplotlib.axes.Axes.plot, matplotlib.figure.Figure.savefig = rec_plot, rec_save\n"
                        "sys.argv = sys.argv[1:]\n"
                        "runpy.run_path(sys.argv[0], run_name='__main__')\n";
  const fs::path listing_file = d.path / "lines.txt";
  const std::string cmd = "/usr/bin/python3 " + rec.string() + " " GT_BINARY_DIR "/plot.py " + out.string() + " > " +
                          listing_file.string();
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::map<std::string, std::set<std::string>> colours, figures;  // per case label
  std::istringstream in(slurp(listing_file));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("line\t", 0) != 0) continue;
    std::istringstream f(line.substr(5));
    std::string png, colour, label;
    std::getline(f, png, '\t');
    std::getline(f, colour, '\t');
    std::getline(f, label);
    if (label.rfind("nu0 = ", 0) != 0) continue;  // minima, unlabelled band-centre lines
    label = label.substr(0, label.find(" (no onset)"));
    colours[label].insert(colour);
    figures[label].insert(fs::path(png).filename().string());
  }
  INFO(slurp(listing_file));
  REQUIRE(colours.size() == 3);
  for (const auto& [label, c] : colours) {
    INFO(label);
    CHECK(c.size() == 1);
  }
  CHECK(figures["nu0 = 0.18"] == std::set<std::string>{"bifurcation_curves.png.tmp", "void_ratio.png.tmp"});
  CHECK(figures["nu0 = 0.25"] == std::set<std::string>{"band_thickness.png.tmp", "bifurcation_curves.png.tmp",
                                                        "rotation_profile.png.tmp", "void_ratio.png.tmp"});
  CHECK(*colours["nu0 = 0.18"].begin() != *colours["nu0 = 0.25"].begin());
  CHECK(*colours["nu0 = 0.25"].begin() != *colours["nu0 = 0.33"].begin());
  CHECK(*colours["nu0 = 0.18"].begin() != *colours["nu0 = 0.33"].begin());
}

// The plot script is found relative to the executable, so that a copy of the program outside
// the build tree (an install: bin/shearband, share/gtshearband/plot.py) needs no source tree.
// The "python" is /bin/sh and the "plot script" a shell script, so no matplotlib is needed.
TEST_CASE("shearband finds the plot script in the install layout and says where it looked when missing", "[run][cli]") {
  TempDir d("install");
  gt::Scene s = tiny_scene("install");
  s.output.plots = true;
  s.band = false;
  s.polar = false;
  s.output.series = {"bifurcation_curve"};
  const fs::path scene = write_scene(d.path, s);
  fs::create_directories(d.path / "prefix" / "bin");
  const fs::path exe = d.path / "prefix" / "bin" / "shearband";
  fs::copy_file(GT_SHEARBAND_EXE, exe);
  auto run = [&](const std::string& name) {
    const fs::path err = d.path / (name + ".err");
    const std::string cmd = "env -u GT_PLOT_SCRIPT GT_PYTHON=/bin/sh " + exe.string() + " run " + scene.string() +
                            " --out " + (d.path / name).string() + " > /dev/null 2> " + err.string();
    const int rc = std::system(cmd.c_str());
    return std::pair{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(err)};
  };
  // Not installed: the run says where it looked and exits 4 (the plot script failed).
  const auto [rc_missing, err_missing] = run("missing");
  INFO(err_missing);
  CHECK(rc_missing == 4);
  CHECK_THAT(err_missing, Catch::Contains("plot script not found: neither '" + (d.path / "prefix/bin/plot.py").string() +
                                          "' nor '" + (d.path / "prefix/share/gtshearband/plot.py").string() +
                                          "' exists"));
  fs::create_directories(d.path / "prefix" / "share" / "gtshearband");
  std::ofstream(d.path / "prefix" / "share" / "gtshearband" / "plot.py") << "echo 'wrote installed.png'\n";
  const auto [rc_installed, err_installed] = run("installed");
  INFO(err_installed);
  CHECK(rc_installed == 0);
  CHECK_THAT(slurp(d.path / "installed" / "summary.json"),
             Catch::Contains("\"status\": \"ok\"") && Catch::Contains("\"installed.png\""));
}

TEST_CASE("shearband run with a bad scene exits non-zero and writes nothing", "[run][cli]") {
  TempDir d("bad");
  const auto [text, line] = [] {
    std::string t(gt::default_scene_text());
    const auto at = t.find("\nmu = 0.5");
    REQUIRE(at != std::string::npos);
    t.replace(at, 9, "\nmu = -0.5");
    return std::pair{t, 1 + static_cast<int>(std::count(t.begin(), t.begin() + static_cast<long>(at) + 1, '\n'))};
  }();
  const fs::path scene = d.path / "bad.toml";
  std::ofstream(scene) << text;
  const fs::path out = d.path / "never";
  Run r = shearband("run " + scene.string() + " --out " + out.string());
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("line " + std::to_string(line)) && Catch::Contains("mu = -0.5") &&
                        Catch::Contains(">= 0"));
  CHECK_FALSE(fs::exists(out));
  r = shearband("run " + (d.path / "missing.toml").string() + " --out " + out.string());
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("cannot read scene file"));
  CHECK_FALSE(fs::exists(out));
  std::ofstream(scene) << std::string(gt::default_scene_text()) << "\n[model2]\n";
  r = shearband("run " + scene.string() + " --out " + out.string());
  CHECK(r.status == 2);
  CHECK_FALSE(fs::exists(out));
  CHECK(listing(d.path) == std::vector<std::string>{"bad.toml"});
}

TEST_CASE("shearband run --help, --print-default and --check", "[run][cli]") {
  const Run top = shearband("--help");
  CHECK(top.status == 0);
  CHECK_THAT(top.out, Catch::Contains("run") && Catch::Contains("scenes/default.toml") && Catch::Contains("eval") &&
                          Catch::Contains("path"));
  const Run h = shearband("run --help");
  CHECK(h.status == 0);
  for (const char* s : {"--out", "--no-plots", "--check", "--print-default", "scenes/default.toml", "[model]",
                        "[analysis]", "[output]", "[sweep]", "f_initial", "summary.json", "band_inclination_deg",
                        "void_ratio_limit", "\"extrapolate\"", "\"none\"", "moment_residual"})
    CHECK_THAT(h.out, Catch::Contains(s));
  const Run p = shearband("run --print-default");
  CHECK(p.status == 0);
  CHECK(p.out == slurp(fs::path(GT_SOURCE_DIR) / "scenes" / "default.toml"));
  CHECK_THAT(p.out, Catch::Contains("\nvoid_ratio_limit = \"stop\"") && Catch::Contains("\"none\""));
  TempDir d("check");
  const Run c = shearband("run " + (fs::path(GT_SOURCE_DIR) / "scenes" / "fig5.toml").string() + " --check --out " +
                          (d.path / "o").string());
  CHECK(c.status == 0);
  CHECK_THAT(c.out, Catch::Contains("valid, 6 cases") && Catch::Contains("k_ns = 0") && Catch::Contains("k_ns = 0, k_s = 0"));
  CHECK_FALSE(fs::exists(d.path / "o"));
}
