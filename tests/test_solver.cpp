// Tests of the shear-band solver (runtime/analysis/solver.hpp, SHEARBAND.md §1–§6).
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "runtime/analysis/onset.hpp"
#include "runtime/analysis/solver.hpp"
#include "runtime/core/text.hpp"

using namespace gt;

namespace {

// One inclination only: the curve is then a single refined onset (the minimiser is skipped).
AnalysisOptions single(double theta_deg, double gamma_max = 0.3) {
  AnalysisOptions o;
  o.scan_from_deg = o.scan_to_deg = theta_deg;
  o.path_gamma_max = gamma_max;  // default parameters: onset ≈ 0.20–0.25 for 55°–65°
  return o;
}

// The reduced scan of the brief: 2° steps over 30°–80° (or its mirror image).
AnalysisOptions reduced(double from = 30.0, double to = 80.0) {
  AnalysisOptions o;
  o.scan_from_deg = from;
  o.scan_to_deg = to;
  o.scan_step_deg = 2.0;
  o.path_gamma_max = 0.45;  // 76°–78° cross near 0.41–0.45
  return o;
}

// The default scene (paper parameters, default options), computed once for several tests.
const Model& default_model() {
  static const Model m{ModelParams{}};
  return m;
}
const BifurcationCurve& default_curve() {
  static const BifurcationCurve c = bifurcation_curve(default_model(), AnalysisOptions{});
  return c;
}
const BandEvolution& default_band() {
  static const BandEvolution b = band_evolution(default_model(), AnalysisOptions{}, default_curve());
  return b;
}

bool same_or_both_nan(double a, double b, double tol) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::abs(a - b) <= tol;
}

}  // namespace

TEST_CASE("solver: the refined onset does not depend on the path step", "[solver]") {
  const Model& m = default_model();
  AnalysisOptions a = single(60.0), b = single(60.0);
  b.path_dgamma = 0.5 * a.path_dgamma;
  const BifurcationCurve ca = bifurcation_curve(m, a), cb = bifurcation_curve(m, b);
  REQUIRE(ca.points.size() == 1);
  REQUIRE(std::isfinite(ca.points[0].gamma));
  CHECK(ca.points[0].crossing == cb.points[0].crossing);
  // Each onset is the band end of a final bracket of width ≤ onset_tol/2 around the same root
  // (the homogeneous state at a given γ is unique to the path solver's 1e-14 relative residual,
  // so det M0(γ) is the same function for both steps): |Δ| ≤ onset_tol/2 = 5e-9 < 1e-8.
  CHECK(std::abs(ca.points[0].gamma - cb.points[0].gamma) < 1e-8);
  CHECK(std::abs(ca.minimum.gamma - cb.minimum.gamma) < 1e-8);
}

TEST_CASE("solver: every point of the default scan is refined, whatever the path step", "[solver]") {
  // The whole 0.25° scan at the default path step and at half of it. A crossing returned
  // unrefined (a grid point, up to path_dgamma = 2e-4 off) fails this; refined onsets agree to
  // 2·onset_tol/2 = 1e-8 (see the test above).
  const Model& m = default_model();
  AnalysisOptions b;
  b.path_dgamma = 0.5 * b.path_dgamma;
  const BifurcationCurve& ca = default_curve();
  const BifurcationCurve cb = bifurcation_curve(m, b);
  REQUIRE(ca.points.size() == cb.points.size());
  int finite = 0;
  for (size_t i = 0; i < ca.points.size(); ++i) {
    INFO("inclination " << ca.points[i].inclination_deg << ": " << ca.points[i].gamma << " vs " << cb.points[i].gamma);
    CHECK(same_or_both_nan(ca.points[i].gamma, cb.points[i].gamma, 1e-8));
    finite += std::isfinite(ca.points[i].gamma);
  }
  CHECK(finite > 100);
}

TEST_CASE("solver: the onset is the smallest gamma with a band, to the tolerance", "[solver]") {
  const Model& m = default_model();
  const AnalysisOptions o = single(60.0);
  const BifurcationCurve c = bifurcation_curve(m, o);
  REQUIRE(std::isfinite(c.minimum.gamma));
  const double th = 60.0 * 3.14159265358979323846 / 180.0;
  // At the returned state a band exists (the band side of the bracket) ...
  CHECK_FALSE(analyse(c.onset.ev.s, c.onset.ev.J, th).real_beta.empty());
  CHECK(c.onset.gamma() == c.minimum.gamma);
  // ... and one tolerance below it none does (the root lies within onset_tol/2 below).
  const BiaxialPath path(m);
  const PathState below = path.at_gamma(c.minimum.gamma - o.onset_tol, c.onset);
  CHECK(analyse(below.ev.s, below.ev.J, th).real_beta.empty());
}

TEST_CASE("solver: inclinations theta and 180 - theta give the same onset", "[solver]") {
  // Before banding σ12 = σ21 = 0 and the fabric is isotropic (χ = 0): the state is symmetric
  // under the reflection X1 → −X1, which maps a band at θ_B onto one at 180° − θ_B.
  const Model& m = default_model();
  const BifurcationCurve lo = bifurcation_curve(m, reduced(30.0, 80.0));
  const BifurcationCurve hi = bifurcation_curve(m, reduced(100.0, 150.0));
  REQUIRE(lo.points.size() == hi.points.size());
  const size_t n = lo.points.size();
  int finite = 0;
  for (size_t i = 0; i < n; ++i) {
    const CurvePoint& p = lo.points[i];
    const CurvePoint& q = hi.points[n - 1 - i];
    INFO("theta = " << p.inclination_deg << " vs " << q.inclination_deg);
    // Scan values are from + i·step (integers here), so the sum is 180 to roundoff.
    REQUIRE(std::abs(p.inclination_deg + q.inclination_deg - 180.0) < 1e-9);
    // The same root det M0(γ) = 0 (up to roundoff of the rotated entries), each reported within
    // onset_tol/2 on its band side: |Δ| ≤ onset_tol/2 < 1e-8.
    CHECK(same_or_both_nan(p.gamma, q.gamma, 1e-8));
    CHECK(p.crossing == q.crossing);
    finite += std::isfinite(p.gamma) ? 1 : 0;
  }
  CHECK(finite >= 10);  // the comparison is not vacuous
  // Each minimiser is within inclination_tol_deg of its minimum.
  CHECK(std::abs(lo.minimum.inclination_deg + hi.minimum.inclination_deg - 180.0) <= 2 * 0.01);
  CHECK(std::abs(lo.minimum.gamma - hi.minimum.gamma) < 1e-8);
}

TEST_CASE("solver: onset and inclination do not depend on the particle size", "[solver]") {
  // Held: k_n, k_t, μ, g, ν₀, χ, and f_initial = −g k_n R/(2π) (3.2), i.e. unset, so that f_n ∝ R.
  // Then (3.14)–(3.16) give Δu_n, Δu_t ∝ R (at κ = 0), so f_n, f_t ∝ k R and (3.17) gives
  // σ = ∫ f n Φ/(πR(1+ν)) independent of R; C = ∂σ/∂ε likewise. The homogeneous path (κ = 0)
  // therefore does not depend on R, k_s or k_ns, nor do M0 and A, which contain only C and σ
  // (§4). F'_yy (∝ R² with k_s ∝ R², and > 0) enters β² = det M0/(F'_yy det A) as a positive
  // factor only, so the sign of β² — the onset and the curve's minimum — is R-independent
  // whether k_s, k_ns are held (case a) or scaled with R² (case b: μ = ∫(M − R f_t) n Φ/(πR(1+ν))
  // with M = k Δω = 2 k R κ·n scales like R·σ for every κR only if k_s, k_ns ∝ R²; then the whole
  // problem is similar and β·R, the thickness in diameters, is R-independent too).
  ModelParams big;  // R = 0.005
  ModelParams small_held = big, small_scaled = big;
  small_held.R = small_scaled.R = 0.001;
  const double s2 = (0.001 / 0.005) * (0.001 / 0.005);
  small_scaled.k_s = big.k_s * s2;
  small_scaled.k_ns = big.k_ns * s2;
  const Model mb(big), mh(small_held), ms(small_scaled);
  AnalysisOptions o = reduced(50.0, 70.0);
  o.path_gamma_max = 0.3;
  const BifurcationCurve cb = bifurcation_curve(mb, o), ch = bifurcation_curve(mh, o),
                         cs = bifurcation_curve(ms, o);
  for (const BifurcationCurve* c : {&ch, &cs}) {
    REQUIRE(c->points.size() == cb.points.size());
    for (size_t i = 0; i < cb.points.size(); ++i) {
      INFO("theta = " << cb.points[i].inclination_deg);
      // Identical up to roundoff of the R-scaled arithmetic; each within onset_tol/2 of it.
      CHECK(same_or_both_nan(c->points[i].gamma, cb.points[i].gamma, 1e-8));
      CHECK(c->points[i].crossing == cb.points[i].crossing);
    }
    // Both minimisers converge to within inclination_tol_deg of the same minimum.
    CHECK(std::abs(c->minimum.inclination_deg - cb.minimum.inclination_deg) <= 2 * o.inclination_tol_deg);
    CHECK(std::abs(c->minimum.gamma - cb.minimum.gamma) < 1e-8);
  }

  // Case b: the post-localisation problem is similar, so the thickness in diameters agrees
  // (same prescribed inclination for both, so that the minimiser's tolerance does not enter).
  AnalysisOptions ob = o;
  ob.band_inclination_deg = cb.minimum.inclination_deg;
  ob.band_gamma_stop = cb.minimum.gamma + 0.02;
  const BandEvolution bb = band_evolution(mb, ob, cb), bs = band_evolution(ms, ob, cs);
  REQUIRE(bb.steps.size() >= 10);
  REQUIRE(bs.steps.size() >= 10);
  for (size_t k = 2; k < 10; ++k) {
    INFO("step " << k);
    // The two onsets differ by ≤ onset_tol/2 = 5e-9 in γ; from step 2 on γ − γ_onset ≥ 2e-3
    // and β² ∝ γ − γ_onset near onset, so the thickness can differ by ≤ ½·5e-9/2e-3 ≈ 1.3e-6
    // relative (measured: 1e-13, the onsets coincide to roundoff); 1e-5 bounds it.
    CHECK(bs.steps[k].thickness_diameters == Approx(bb.steps[k].thickness_diameters).epsilon(1e-5));
  }
}

TEST_CASE("solver: the default curve has its minimum between 50 and 70 degrees", "[solver]") {
  const BifurcationCurve& c = default_curve();
  WARN("default scene: minimum at theta_B = " << c.minimum.inclination_deg << " deg, onset gamma = "
                                              << c.minimum.gamma << " (" << c.minimum.crossing << ")");
  REQUIRE(std::isfinite(c.minimum.gamma));
  CHECK(c.minimum.inclination_deg > 50.0);  // the paper's claim (Section 4, Fig. 2)
  CHECK(c.minimum.inclination_deg < 70.0);
  CHECK(c.onset.gamma() == c.minimum.gamma);
  CHECK(c.path_end == "gamma_max");  // inclinations near 0° and 90° never cross below 0.4
}

TEST_CASE("solver: the minimiser improves on the scan within one scan step", "[solver]") {
  const BifurcationCurve& c = default_curve();
  const AnalysisOptions o;
  const auto best = std::min_element(c.points.begin(), c.points.end(), [](const CurvePoint& a, const CurvePoint& b) {
    if (std::isnan(a.gamma)) return false;
    if (std::isnan(b.gamma)) return true;
    return a.gamma < b.gamma;
  });
  REQUIRE(best != c.points.end());
  REQUIRE(std::isfinite(best->gamma));
  // The minimiser searches [best − step, best + step] and keeps the best point evaluated.
  CHECK(std::abs(c.minimum.inclination_deg - best->inclination_deg) <= o.scan_step_deg);
  CHECK(c.minimum.gamma <= best->gamma);
  // It is a minimum: 0.05° away (5× the minimiser's tolerance; the curve's measured curvature
  // ≈ 6e-4 per deg² makes that ≥ 1e-6 higher) the onset is not lower, to onset_tol.
  for (double d : {-0.05, 0.05}) {
    const BifurcationCurve n = bifurcation_curve(default_model(), single(c.minimum.inclination_deg + d));
    CHECK(n.points[0].gamma >= c.minimum.gamma - o.onset_tol);
  }
}

TEST_CASE("solver: band evolution of the default scene", "[solver]") {
  const BifurcationCurve& c = default_curve();
  const BandEvolution& b = default_band();
  const AnalysisOptions o;
  const double R = default_model().params().R;
  CHECK(b.inclination_deg == c.minimum.inclination_deg);
  CHECK(b.status == "reached_gamma_stop");
  REQUIRE(b.steps.size() >= 2);
  WARN("default band: " << b.steps.size() << " records, final gamma = " << b.steps.back().gamma
                        << ", thickness = " << b.steps.back().thickness_diameters << " diameters");
  // γ at the centre: the onset, then + band_dgamma per step (the mode is scaled exactly so),
  // the last step shortened to land on band_gamma_stop; 1e-12 allows the rounding of the sums.
  // The first record is the onset state itself (the same ε11 − ε22): equal to rounding.
  CHECK(b.steps.front().gamma == Approx(c.minimum.gamma).margin(1e-15));
  for (size_t k = 1; k + 1 < b.steps.size(); ++k)
    CHECK(b.steps[k].gamma - b.steps[k - 1].gamma == Approx(o.band_dgamma).margin(1e-12));
  CHECK(b.steps.back().gamma == Approx(o.band_gamma_stop).margin(1e-12));
  double smax = 0.0;
  for (const BandStep& s : b.steps) {
    CHECK(std::isfinite(s.thickness_diameters));
    CHECK(s.thickness_diameters > 0.0);
    CHECK(s.beta > 0.0);
    smax = std::max({smax, std::abs(s.s_centre[0]), std::abs(s.s_centre[3])});
  }
  // κ = 0 at the centre by symmetry: Δκ_y = −βW sin(β·0) = 0 exactly, so the bound is 0.
  CHECK(b.q[0][4] == 0.0);
  CHECK(b.q[0][5] == 0.0);
  // Hence μ = 0 there at every step (π-periodic mode pattern); μ's natural scale is R·|σ|
  // (tests/support/compare.hpp) and 1e-12 of it leaves a 1e4 margin over roundoff.
  for (const BandStep& s : b.steps) {
    CHECK(std::abs(s.s_centre[4]) <= 1e-12 * R * smax);
    CHECK(std::abs(s.s_centre[5]) <= 1e-12 * R * smax);
  }
  // The profile: ν per point is (3.25) of its ε, and the centre record matches the model's ν
  // (the same formula evaluated twice: 1e-14 is a few ulps of ν ≈ 0.25).
  const double nu0 = default_model().params().nu0;
  for (size_t k = 0; k < b.y.size(); k += 50)
    CHECK(b.nu[k] == Approx(nu0 + (1 + nu0) * (b.q[k][0] + b.q[k][3])).margin(1e-14));
  CHECK(b.steps.back().nu_centre == Approx(b.nu[0]).margin(1e-14));
  CHECK(b.y.size() == static_cast<size_t>(o.profile_points));
  CHECK(b.y.back() == Approx(o.profile_extent_diameters * 2 * R).epsilon(1e-14));  // one division
  // The accumulated rotation is largest at the centre (cos βy ≤ 1; 1e-15 ≪ ω(0) ≈ 0.05 allows
  // rounding of equal sums in the early steps, when the band covers the whole profile).
  CHECK(std::abs(b.omega[0]) >= *std::max_element(b.omega.begin(), b.omega.end(),
                                                  [](double x, double y) { return std::abs(x) < std::abs(y); }) -
                                    1e-15);
  // ω(y) is recorded per step (§5); the last record holds the final profile, the first zero.
  REQUIRE(b.steps.back().omega.size() == b.omega.size());
  CHECK(b.steps.back().omega == b.omega);
  for (double w : b.steps.front().omega) CHECK(w == 0.0);
}

TEST_CASE("solver: the thickness convention does not change the centre's evolution", "[solver]") {
  // y = 0 is inside the band with either convention, so the centre receives the same
  // increments: the same β sequence (bit for bit), and 2d_B = 2π/β is twice π/β.
  AnalysisOptions o;
  o.band_gamma_stop = default_curve().minimum.gamma + 0.05;
  AnalysisOptions o2 = o;
  o2.thickness = Thickness::two_pi_over_beta;
  const BandEvolution a = band_evolution(default_model(), o, default_curve());
  const BandEvolution b = band_evolution(default_model(), o2, default_curve());
  REQUIRE(a.steps.size() == b.steps.size());
  for (size_t k = 0; k < a.steps.size(); ++k) {
    CHECK(b.steps[k].beta == a.steps[k].beta);
    // π/β against π/(2β): equal up to one rounding each.
    CHECK(b.steps[k].thickness_diameters == Approx(2.0 * a.steps[k].thickness_diameters).epsilon(1e-14));
    CHECK(b.steps[k].V1 == Approx(0.0).margin(1e-12 * std::abs(a.steps[k].V1)));  // sin(π) = 0 (header)
  }
}

TEST_CASE("solver: other options run to a status", "[solver]") {
  const BifurcationCurve& c = default_curve();
  SECTION("adaptive steps reach the stop exactly") {
    AnalysisOptions o;
    o.step_control = StepControl::adaptive;
    const BandEvolution b = band_evolution(default_model(), o, c);
    CHECK(b.status == "reached_gamma_stop");
    // The last step is shortened to land on the stop; 1e-12 allows the rounding of the sums.
    CHECK(b.steps.back().gamma == Approx(o.band_gamma_stop).margin(1e-12));
    for (size_t k = 1; k < b.steps.size(); ++k) CHECK(b.steps[k].gamma > b.steps[k - 1].gamma);
  }
  SECTION("a prescribed inclination uses its own onset") {
    AnalysisOptions o;
    o.band_inclination_deg = 55.0;
    o.band_gamma_stop = 0.3;
    const BandEvolution b = band_evolution(default_model(), o, c);
    const BifurcationCurve at55 = bifurcation_curve(default_model(), single(55.0));
    CHECK(b.inclination_deg == 55.0);
    CHECK(b.steps.front().gamma == Approx(at55.minimum.gamma).margin(1e-8));  // both within onset_tol/2
    CHECK(b.status == "reached_gamma_stop");
  }
}

TEST_CASE("solver: arrest and void-ratio stops", "[solver]") {
  SECTION("a loose sample (nu0 = 0.41): the band is arrested") {
    // Observed behaviour of the default model (β² turns negative at the centre at γ ≈ 0.25,
    // cf. the paper's Fig. 4, where ν₀ = 0.41 is the one case without a steady thickness).
    ModelParams p;
    p.nu0 = 0.41;
    const Model m(p);
    const BifurcationCurve c = bifurcation_curve(m, reduced(50.0, 70.0));
    const BandEvolution b = band_evolution(m, AnalysisOptions{}, c);
    CHECK(b.status == "arrested");
    CHECK_FALSE(b.message.empty());
    REQUIRE(b.steps.size() >= 2);
    CHECK(std::isnan(b.steps.back().beta));  // the arrest record (header)
    CHECK(b.steps.back().gamma < 0.4);
    for (size_t k = 0; k + 1 < b.steps.size(); ++k) {
      CHECK(std::isfinite(b.steps[k].thickness_diameters));
      CHECK(b.steps[k].thickness_diameters > 0.0);
    }
  }
  SECTION("a coarse band step takes the centre past the void-ratio range") {
    // ν₀ = 0.441 is within 1e-3 of the upper limit ≈ 0.4422 of (3.23), and a step Δγ = 0.05
    // dilates the centre beyond it.
    ModelParams p;
    p.nu0 = 0.441;
    p.mu = 0.3;
    const Model m(p);
    AnalysisOptions o = reduced(50.0, 70.0);
    o.band_dgamma = 0.05;
    const BifurcationCurve c = bifurcation_curve(m, o);
    const BandEvolution b = band_evolution(m, o, c);
    CHECK(b.status == "void_ratio_limit");
    CHECK(b.message.find("void ratio") != std::string::npos);
    CHECK_FALSE(b.steps.empty());  // the records up to the last valid state
  }
  SECTION("a dense sample (nu0 = 0.18) compacts to the limit before any band forms") {
    ModelParams p;
    p.nu0 = 0.18;
    const Model m(p);
    const BifurcationCurve c = bifurcation_curve(m, reduced(50.0, 70.0));
    CHECK(std::isnan(c.minimum.gamma));
    CHECK(c.minimum.crossing == "none");
    CHECK(c.path_end.rfind("void_ratio_limit", 0) == 0);
    CHECK(c.path_gamma_end < 0.2);  // measured: N(ν) = 6 is reached at γ ≈ 0.174
    CHECK_THROWS_AS(band_evolution(m, AnalysisOptions{}, c), std::runtime_error);
  }
}

TEST_CASE("solver: invalid options are refused", "[solver]") {
  AnalysisOptions o;
  o.scan_step_deg = 0.0;
  CHECK_THROWS_AS(bifurcation_curve(default_model(), o), std::invalid_argument);
  o = AnalysisOptions{};
  o.scan_from_deg = 80.0;
  o.scan_to_deg = 10.0;
  CHECK_THROWS_AS(bifurcation_curve(default_model(), o), std::invalid_argument);
  o = AnalysisOptions{};
  o.profile_points = 1;
  CHECK_THROWS_AS(band_evolution(default_model(), o, default_curve()), std::invalid_argument);
}

// ------------------------------------------------------------------ one M0, one march

namespace {
bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
}  // namespace

TEST_CASE("solver: the scan's band test is analyse's, bit for bit, up to the onset", "[solver]") {
  // The onset search (onset.cpp) and band_evolution (analyse of band_tangent) build M0 with the
  // one builder (band_m0.hpp): the same det M0, det A, F'_yy and β², so the sign of β² is the
  // same even within roundoff of det M0 = 0 — the onset state found by the scan carries a band
  // for band_evolution too. States: the last 40 of the default curve's path (the onset and the
  // grid just below it, where det M0 of the minimum's inclination changes sign), every 0.25°
  // and the minimum's inclination, both spins.
  const BifurcationCurve& c = default_curve();
  REQUIRE(c.path.size() > 40);
  std::vector<double> thetas{c.minimum.inclination_deg};
  for (int i = 0; i <= 720; ++i) thetas.push_back(0.25 * i);
  long compared = 0, bands = 0, differ = 0;
  std::string first;  // the first disagreement, if any
  for (size_t k = c.path.size() - 40; k < c.path.size(); ++k) {
    const detail::StateData d = detail::make_state_data(c.path[k]);
    REQUIRE(d.decoupled);  // κ = 0 on the path: the closed form (the coupled case calls analyse itself)
    for (Spin spin : {Spin::continuum, Spin::cosserat})
      for (double th : thetas) {
        const detail::Scalars sc = detail::band_scalars(d, BandFrame(th * detail::kDeg), spin);
        const Bifurcation b = analyse(c.path[k].ev.s, c.path[k].ev.J, th * detail::kDeg, spin);
        const bool same = same_bits(sc.detM0, b.detM0) && same_bits(sc.detA, b.detA) && same_bits(sc.Fyy, b.Fyy) &&
                          same_bits(sc.beta2, b.beta2) && sc.band == !b.real_beta.empty();
        if (!same && differ++ == 0)
          first = "gamma = " + format_double(c.path[k].gamma()) + ", theta = " + format_double(th) +
                  ": beta^2 " + format_double(sc.beta2) + " vs " + format_double(b.beta2);
        bands += sc.band;
        ++compared;
      }
  }
  INFO(first);
  CHECK(differ == 0);
  CHECK(compared == 40 * 2 * 722);
  CHECK(bands > 0);  // not vacuous: some inclinations have a band here
  // The onset itself: a band at the minimum's inclination, by either (it is band_evolution's start).
  CHECK_FALSE(analyse(c.onset.ev.s, c.onset.ev.J, c.minimum.inclination_deg * detail::kDeg).real_beta.empty());
}

TEST_CASE("solver: the curve keeps the homogeneous states it marched, up to the onset", "[solver]") {
  const BifurcationCurve& c = default_curve();
  const AnalysisOptions o;
  REQUIRE(c.path.size() >= 2);
  // γ = 0 first: ε = 0 solves σ11 = σ11⁰ exactly (σ11⁰ is defined there).
  CHECK(c.path.front().e11 == 0.0);
  CHECK(c.path.front().e22 == 0.0);
  // The grid γ_k = k·path_dgamma below the onset: at_gamma holds ε11 = ε22 + γ_k, so e11 − e22
  // is γ_k up to the rounding of that sum and difference (|ε| < 0.2: 1e-16 absolute each).
  for (size_t k = 0; k + 1 < c.path.size(); ++k) {
    CHECK(c.path[k].gamma() == Approx(static_cast<double>(k) * o.path_dgamma).margin(1e-16));
    CHECK(c.path[k].gamma() < c.minimum.gamma);
  }
  // The last is the onset state itself (the same numbers: no second march).
  CHECK(c.path.back().e11 == c.onset.e11);
  CHECK(c.path.back().e22 == c.onset.e22);
  CHECK(c.path.back().ev.s == c.onset.ev.s);
  CHECK(c.path.size() == static_cast<size_t>(std::ceil(c.minimum.gamma / o.path_dgamma)) + 1);

  // The band at the minimum keeps the curve's path; its first record is the path's last state.
  const BandEvolution& b = default_band();
  REQUIRE(b.path.size() == c.path.size());
  CHECK(b.path.back().gamma() == b.steps.front().gamma);

  // A prescribed inclination: the path marched to its own onset, the same grid below it.
  AnalysisOptions p;
  p.band_inclination_deg = 55.0;
  p.band_gamma_stop = 0.26;
  const BandEvolution b55 = band_evolution(default_model(), p, c);
  REQUIRE(b55.path.size() >= 2);
  CHECK(b55.path.back().gamma() == b55.steps.front().gamma);
  CHECK(b55.path.back().gamma() > c.minimum.gamma);  // off the minimum: a later onset
  for (size_t k = 0; k + 1 < b55.path.size(); ++k)
    CHECK(b55.path[k].gamma() == Approx(static_cast<double>(k) * o.path_dgamma).margin(1e-16));
}

TEST_CASE("solver: without an onset the path is every state marched", "[solver]") {
  // Default parameters, γ ≤ 0.15 (the earliest onset is near 0.2): no crossing; the march goes
  // to path_gamma_max on the grid, 750 steps, with no cap on their number.
  AnalysisOptions o = reduced(50.0, 70.0);
  o.path_gamma_max = 0.15;
  const BifurcationCurve c = bifurcation_curve(default_model(), o);
  REQUIRE(std::isnan(c.minimum.gamma));
  CHECK(c.path_end == "gamma_max");
  REQUIRE(c.path.size() == 751);
  CHECK(c.path.back().gamma() == c.path_gamma_end);
  CHECK(c.path.back().gamma() == Approx(0.15).margin(1e-16));

  // A path of more than 2000 steps (the former series' cap): 0.15 / 5e-5 = 3000.
  o.path_dgamma = 5e-5;
  const BifurcationCurve f = bifurcation_curve(default_model(), o);
  CHECK(f.path.size() == 3001);
}
