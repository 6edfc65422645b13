// The validity diagnostics (runtime/analysis/validity.hpp, issue 21): the largest overlap in
// closed form against the contact law direction by direction, the contact and sliding fractions
// against the sampled polar data, the coordination number against (3.23) written out, and the
// run's extremes, columns and overlap warning in `shearband run` and `shearband layer`.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/analysis/polar.hpp"
#include "runtime/analysis/validity.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using gt::test::Run;
using gt::test::shearband;
using gt::test::slurp;
using gt::test::TempDir;
using std::numbers::pi;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// (3.23) written out (MODEL.md §3), independent of the runtime's coordination_number.
double hinrichsen(double nu) {
  return (36 - 4 * pi * std::sqrt(3.0) - pi * pi * (1 + nu)) / (6 - pi * std::sqrt(3.0));
}

// The number after "key": in a JSON text (the first occurrence); NaN for null or absent.
double json_number(const std::string& text, const std::string& key) {
  const auto at = text.find("\"" + key + "\": ");
  if (at == std::string::npos) return NAN;
  const std::string rest = text.substr(at + key.size() + 4);
  if (rest.rfind("null", 0) == 0) return NAN;
  return std::stod(rest);
}

// Column `name` of a CSV file as numbers.
std::vector<double> csv_column(const fs::path& file, const std::string& name) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
  const auto col = std::find(head.begin(), head.end(), name) - head.begin();
  REQUIRE(col < static_cast<long>(head.size()));
  std::vector<double> v;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string c;
    for (long i = 0; i <= col; ++i) std::getline(ls, c, ',');
    v.push_back(std::stod(c));
  }
  return v;
}

long count_lines_with(const std::string& text, const std::string& what) {
  long n = 0;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);)
    if (line.find(what) != std::string::npos) ++n;
  return n;
}

}  // namespace

TEST_CASE("validity: the isotropic state has a uniform f_n, so the overlap is known in closed form",
          "[validity]") {
  const gt::ModelParams p;  // Fig. 2 set: f_initial = −g k_n R/(2π), g = 0.05, ν0 = 0.25
  const gt::Model model(p);
  for (double e : {-4e-3, 0.0, 1e-3}) {
    INFO("eps11 = eps22 = " << e);
    const gt::State q{e, 0, 0, e, 0, 0};
    const gt::Validity v = gt::validity_at(model, q);
    // (3.1), (3.14): Δu_n = 2R e in every direction, δ/R = g/(2π) − 2e. A few operations on
    // numbers of order 0.03: 8 ulp of that scale.
    const double want = p.g / (2 * pi) - 2 * e;
    CHECK(std::abs(v.overlap_over_R - want) <= 8 * kEps * 0.03);
    // the generated contact law, direction by direction: f_n uniform and equal to −k_n R δ/R
    for (int i = 0; i < 8; ++i) {
      const gt::Contact c = model.contact(q, 2 * pi * i / 8);
      CHECK(std::abs(-c.f_n / (p.k_n * p.R) - want) <= 8 * kEps * 0.03);
    }
    const double nu = p.nu0 + (1 + p.nu0) * 2 * e;  // (3.25)
    CHECK(std::abs(v.nu - nu) <= 4 * kEps);
    CHECK(std::abs(v.coordination_number - hinrichsen(nu)) <= 64 * kEps * 6);  // N ≤ 6, (3.23)'s few terms
    CHECK(std::abs(v.nu_to_min - (nu - (2 * std::sqrt(3.0) / pi - 1))) <= 8 * kEps);
    CHECK(std::abs(v.nu_to_max - ((36 - 4 * pi * std::sqrt(3.0)) / (pi * pi) - 1 - nu)) <= 8 * kEps);
    // every direction in contact and sticking (Δu_t = 0 < μ|f_n|/k_t): the circle is one region
    CHECK(v.contact_fraction == Approx(1.0).epsilon(4 * kEps));
    CHECK(v.sliding_fraction == 0.0);
  }
}

TEST_CASE("validity: the closed-form overlap is the largest over the directions of the contact law",
          "[validity]") {
  gt::ModelParams p;
  p.chi = 0.3;
  const gt::Model model(p);
  const gt::State q{0.02, 0.013, -0.004, -0.05, 0, 0};
  const gt::Validity v = gt::validity_at(model, q);
  const int n = 36000;
  double sampled = -INFINITY;
  for (int i = 0; i < n; ++i) {
    const gt::Contact c = model.contact(q, 2 * pi * i / n);
    if (c.mode != gt::Mode::none) sampled = std::max(sampled, -c.f_n / (p.k_n * p.R));
  }
  // The nearest sample lies within Δθ/2 of the extreme direction: Δu_n there is larger by at
  // most 2Rρ(1 − cos Δθ), ρ = √(B² + C²) of ε_ab n_a n_b = A + B cos 2θ + C sin 2θ.
  const double rho = std::hypot(0.5 * (q[0] - q[3]), 0.5 * (q[1] + q[2]));
  const double spacing = 2 * rho * (1 - std::cos(2 * pi / n));
  CHECK(sampled <= v.overlap_over_R + 16 * kEps);
  CHECK(sampled >= v.overlap_over_R - spacing - 16 * kEps);
  // at the direction it names, the contact law gives that overlap (rounding of f_n / (k_n R))
  const gt::Contact c = model.contact(q, v.overlap_theta);
  CHECK(std::abs(-c.f_n / (p.k_n * p.R) - v.overlap_over_R) <= 64 * kEps);
}

TEST_CASE("validity: under hertz_mindlin the overlap is the Hertz one, from the law's own f_n", "[validity]") {
  gt::ModelParams p;
  p.law = "hertz_mindlin";
  p.f_initial = -200.0;
  const gt::Model model(p);
  const gt::State q{0.0004, 0.0002, -0.0001, -0.0009, 0, 0};
  const gt::Validity v = gt::validity_at(model, q);
  // LAWS.md §2: f_n = −(4/3) E* √R* δ^(3/2), so the overlap the law used is (−f_n / ((4/3) E* √R*))^(2/3)
  const double E_star = p.E_p / (2 * (1 - p.nu_p * p.nu_p));
  const gt::Contact c = model.contact(q, v.overlap_theta);
  REQUIRE(c.mode != gt::Mode::none);
  const double delta = std::pow(-c.f_n / (4.0 / 3.0 * E_star * std::sqrt(0.5 * p.R)), 2.0 / 3.0);
  // pow(·, 2/3) and the law's δ^(3/2) each round to a few ulp; δ = δ₀ − Δu_n is not small here
  // (about 1.5 δ₀), so no cancellation: 1e-13 relative is a wide margin over rounding.
  CHECK(std::abs(delta / p.R - v.overlap_over_R) <= 1e-13 * v.overlap_over_R);
  // and it is not the linear law's −f_n/(k_n R), which k_n (unused by this law) would give
  CHECK(std::abs(-c.f_n / (p.k_n * p.R) - v.overlap_over_R) > 1e-3 * v.overlap_over_R);
}

TEST_CASE("validity: contact and sliding fractions are the fabric-weighted ones of the sampled polar data",
          "[validity]") {
  gt::ModelParams p;
  p.chi = 0.4;
  const gt::Model model(p);
  // A sheared state with separation, sliding and sticking directions, and a curvature.
  const gt::State q{0.03, 0.01, 0.0, -0.06, 20.0, -5.0};
  const gt::Validity v = gt::validity_at(model, q);
  REQUIRE(v.contact_fraction > 0.05);
  REQUIRE(v.contact_fraction < 0.95);
  REQUIRE(v.sliding_fraction > 0.05);
  REQUIRE(v.sliding_fraction < 0.95);
  const int n = 200000;
  const gt::PolarData d = gt::polar_data(p, q, n);
  double w_slide = 0, w_contact = 0;
  for (const auto& s : d.samples) {
    const double w = 1 + p.chi * std::cos(2 * s.theta);
    if (s.c.mode != gt::Mode::none) w_contact += w;
    if (s.c.mode == gt::Mode::slide_plus || s.c.mode == gt::Mode::slide_minus) w_slide += w;
  }
  // Each of at most 12 boundaries (three functions of ≤ 4 roots, MODEL.md §6) moves a sample
  // of weight ≤ (1 + χ) out of the sum of weight n: the sampled fractions are within 12(1 + χ)/n,
  // the sliding one (a ratio of two such sums) within twice that over the contact fraction.
  const double tol = 12 * (1 + p.chi) / n;
  CHECK(std::abs(v.contact_fraction - d.contact_fraction) <= tol);
  CHECK(std::abs(v.sliding_fraction - w_slide / w_contact) <= 2 * tol / v.contact_fraction);
}

TEST_CASE("validity: worst() and the extremes keep the side toward leaving the range", "[validity]") {
  // overlap, its direction, N, contact fraction, sliding fraction, ν, ν − ν_min, ν_max − ν
  const gt::Validity a{0.1, 0.5, 4, 0.9, 0.2, 0.2, 0.1, 0.2}, b{0.3, 1.0, 5, 0.7, 0.1, 0.15, 0.05, 0.3};
  const gt::Validity w = gt::worst(a, b);
  CHECK(std::vector<double>{w.overlap_over_R, w.overlap_theta, w.coordination_number, w.contact_fraction,
                            w.sliding_fraction, w.nu, w.nu_to_min, w.nu_to_max} ==
        std::vector<double>{0.3, 1.0, 4, 0.7, 0.2, 0.15, 0.05, 0.2});
  gt::ValidityExtremes e(0.2);
  e.add(a, 0.01);
  e.add(gt::Validity{}, 0.015);  // not computed (NaN): skipped
  e.add(b, 0.02);
  CHECK(e.samples == 3);
  CHECK(std::vector<double>{e.max_overlap_over_R, e.gamma_at_max_overlap, e.min_contact_fraction,
                            e.max_sliding_fraction, e.gamma_at_max_sliding_fraction, e.first_gamma_over_threshold} ==
        std::vector<double>{0.3, 0.02, 0.7, 0.2, 0.01, 0.02});
  CHECK(e.warned());
  CHECK_FALSE(gt::ValidityExtremes(0.0).warned());
}

TEST_CASE("validity: shearband run writes the columns and the extremes, and warns once past overlap_warning",
          "[validity][run][cli]") {
  TempDir d("validity_run");
  for (double threshold : {0.1, 0.0, 2.0}) {
    INFO("overlap_warning = " << threshold);
    gt::Scene s = gt::test::tiny_scene("tiny");
    s.analysis.overlap_warning = threshold;
    const fs::path scene = gt::test::write_scene(d.path, s);
    const fs::path out = d.path / ("out_" + std::to_string(threshold));
    const Run r = shearband("run " + scene.string() + " --out " + out.string());
    INFO(r.err);
    REQUIRE(r.status == 0);  // the warning never stops the run
    const std::string sum = slurp(out / "summary.json");
    // The tiny scene's band reaches γ = 0.3 with overlaps near 0.34 R (0.008 R at the start).
    const double max_overlap = json_number(sum, "max_overlap_over_R");
    std::vector<double> all = csv_column(out / "homogeneous_path.csv", "overlap_over_R");
    const std::vector<double> band = csv_column(out / "band_evolution.csv", "overlap_over_R");
    all.insert(all.end(), band.begin(), band.end());
    CHECK(max_overlap == *std::max_element(all.begin(), all.end()));  // the CSV prints every digit
    CHECK(all.front() == Approx(0.05 / (2 * pi)).epsilon(1e-14));     // γ = 0: g/(2π)
    CHECK(json_number(sum, "overlap_warning") == threshold);
    const long lines = count_lines_with(r.err, "past overlap_warning");
    if (threshold == 0.1) {
      REQUIRE(max_overlap > 0.1);
      CHECK(lines == 1);
      CHECK(count_lines_with(sum, "past overlap_warning") == 1);  // also in summary.json warnings
      const double first = json_number(sum, "first_gamma_over_overlap_warning");
      CHECK(first > 0);
      CHECK(first <= json_number(sum, "gamma_at_max_overlap"));
    } else {
      CHECK(lines == 0);  // 0 = off; 2 R is never reached
      CHECK(std::isnan(json_number(sum, "first_gamma_over_overlap_warning")));
    }
    // The onset state's overlap from its strains, in closed form (A − |B|, ε12 = ε21 = 0).
    const double e11 = json_number(sum, "e11"), e22 = json_number(sum, "e22");
    const double onset = 0.05 / (2 * pi) - 2 * (0.5 * (e11 + e22) - 0.5 * std::abs(e11 - e22));
    CHECK(json_number(sum, "overlap_over_R") == Approx(onset).epsilon(1e-12));  // e11, e22 printed in full
  }
}

TEST_CASE("validity: the overlap warning names the law's own overlap", "[validity]") {
  gt::ModelParams linear, hertz;
  hertz.law = "hertz_mindlin";
  const gt::State q{0.002, 0.0005, 0.0, -0.004, 0, 0};
  for (const gt::ModelParams* p : {&linear, &hertz}) {
    INFO("law " << p->law);
    gt::ValidityExtremes e(0.001);
    e.add(gt::Validity{}, 0.0);  // not computed: no measure of its own
    e.add(gt::validity_at(gt::Model(*p), q), 0.1);
    const std::string text = gt::overlap_warning_text(e, "");
    REQUIRE(e.warned());
    if (p == &hertz) {
      CHECK(e.overlap_measure == gt::OverlapMeasure::hertz);
      CHECK_THAT(text, Catch::Contains("overlap delta0 - du_n (Hertz, LAWS.md 2) is") &&
                           Catch::Contains("the Hertz contact law"));
      CHECK_THAT(text, !Catch::Contains("f_n/k_n") && !Catch::Contains("linear"));
    } else {  // the text of issue 21, unchanged
      CHECK(e.overlap_measure == gt::OverlapMeasure::linear);
      CHECK_THAT(text, Catch::StartsWith("the largest contact overlap -f_n/k_n is ") &&
                           Catch::EndsWith(": the linear contact law and the affine kinematics assume small overlaps"));
    }
  }
}

TEST_CASE("validity: a hertz_mindlin run warns with the Hertz overlap", "[validity][run][cli][hertz]") {
  TempDir d("validity_hertz_run");
  gt::Scene s = gt::test::tiny_scene("tiny_hertz");
  s.model.law = "hertz_mindlin";
  s.analysis.overlap_warning = 0.1;
  const fs::path scene = gt::test::write_scene(d.path, s);
  const fs::path out = d.path / "out";
  const Run r = shearband("run " + scene.string() + " --out " + out.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string sum = slurp(out / "summary.json");
  REQUIRE(json_number(sum, "max_overlap_over_R") > 0.1);  // the band's overlaps pass 0.1 R, as the paper's do
  CHECK(count_lines_with(r.err, "past overlap_warning") == 1);
  CHECK(count_lines_with(r.err, "the largest contact overlap delta0 - du_n (Hertz, LAWS.md 2) is") == 1);
  CHECK(count_lines_with(r.err, "-f_n/k_n") == 0);
  CHECK(count_lines_with(sum, "delta0 - du_n (Hertz, LAWS.md 2)") == 1);  // summary.json's warnings too
}

TEST_CASE("validity: shearband layer writes the worst over the layer per step and warns past the threshold",
          "[validity][layer][cli]") {
  TempDir d("validity_layer");
  for (const char* threshold : {"0.1", "0.0"}) {
    INFO("overlap_warning = " << threshold);
    const fs::path scene = d.path / "small.toml";
    std::ofstream(scene) << "[analysis]\nband_inclination_deg = 60.0\noverlap_warning = " << threshold
                         << "\n[layer]\nH_diameters = 6.0\nh_diameters = 0.25\nzone_diameters = 2.0\n"
                            "start_margin = 0.005\ngamma_stop = 0.215\ndgamma = 0.002\nprofiles = 2\n"
                            "compare_band_m0 = false\n[output]\nplots = false\n";
    const fs::path out = d.path / (std::string("out_") + threshold);
    const Run r = shearband("layer " + scene.string() + " --out " + out.string());
    INFO(r.err);
    REQUIRE(r.status == 0);
    const std::string sum = slurp(out / "summary.json");
    const std::vector<double> overlap = csv_column(out / "layer_steps.csv", "overlap_over_R");
    const std::vector<double> contact = csv_column(out / "layer_steps.csv", "contact_fraction");
    REQUIRE(!overlap.empty());
    CHECK(json_number(sum, "max_overlap_over_R") == *std::max_element(overlap.begin(), overlap.end()));
    CHECK(json_number(sum, "min_contact_fraction") == *std::min_element(contact.begin(), contact.end()));
    // the start is near the onset (γ ≈ 0.2): overlaps near 0.28 R, past 0.1 from the first step
    CHECK(overlap.front() > 0.1);
    CHECK(count_lines_with(r.err, "past overlap_warning") == (std::string(threshold) == "0.1" ? 1 : 0));
  }
}
