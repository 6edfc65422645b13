// The post-localisation band evolution (SHEARBAND.md §5), see runtime/analysis/solver.hpp.
//
// Conventions (SHEARBAND.md §5, §6):
// - Inclination θ_B = opt.band_inclination_deg, or the curve's minimum. The onset state is the
//   curve's onset at the minimum; for any other θ_B the onset at that θ_B is located afresh
//   (same path and refinement as the curve). The band side of the refined bracket is used, so
//   β² > 0 at the first step (the scan builds M0 as band_tangent does: band_m0.hpp). Outside
//   the band the material stays at the onset state.
// - Grid y_k = k·Y/(n − 1), k = 0 … n − 1, Y = profile_extent_diameters·2R (half profile; the
//   fields are even in y except κ_y, which is odd). Each point accumulates ε (4), κ (2), ω and ν,
//   initialised to the onset state (ω = 0: rotation since onset).
// - Step: the centre state (grid point 0) → σ, J (Model::evaluate); band_tangent at θ_B and the
//   closed form β² (κ = 0 at the centre); β = √β² (for a coupled tangent: the smallest real
//   positive root). β² ≤ 0: "arrested". d_B = π/(2β) for Thickness::pi_over_beta (2d_B = π/β,
//   w = 0 at the edges) and d_B = π/β for Thickness::two_pi_over_beta (2d_B = 2π/β: w' = 0 at
//   the edges, where w = −W; the outer parts of the band get the reversed rotation increment).
// - Mode (X, Y, W) = band_mode(β) (unit norm), then scaled by a signed factor so that the centre
//   shear strain γ = ε11 − ε22 (global axes, the bifurcation curve's axis) grows by exactly
//   h = min(Δγ, band_gamma_stop − γ): at y = 0 the band-axis increment T' = [[0, X+W], [−W, Y]]
//   maps to Δε11 − Δε22 = −sin 2θ_B X − cos 2θ_B Y. (For 0 < θ_B < 90° the band-axis shear of a
//   growing γ is negative, ε'_xy = −½ sin 2θ_B γ, so band_mode's X + W > 0 is not kept.)
// - Increments at every grid point with y < d_B (band axes, times the scale):
//   Δε_xy = (X+W) cos βy, Δε_yx = −W cos βy, Δε_yy = Y cos βy, Δκ_y = −βW sin βy, Δω = W cos βy,
//   rotated back: ε = Qᵀ ε' Q, κ = Qᵀ κ' (ω is invariant); ν by (3.25) from the point's ε.
// - Per step, at the state where β is computed: γ, 2d_B/(2R), β, the velocity jumps of that
//   step's increment V1* = 2 (X/β) sin βd_B, V2* = 2 (Y/β) sin βd_B (band axes: along and across
//   the band; they vanish for the 2π/β convention since sin π = 0), centre ν, s, regions. The
//   final record (γ = band_gamma_stop, or the arrest) has V1* = V2* = 0; an arrest record has
//   β = thickness = NaN.
// - The first step (issue 10, item 5): onset crosses det M0 = 0 (β → 0), so the onset's own β
//   would make a band wider than any grid (d_B ≈ 950 m at the default onset) and move the far
//   field by an amount that scales with Δγ. The first step is therefore taken with the β and the
//   mode of its end state: predict the centre's end state with the onset mode, evaluate β and the
//   mode there, re-take the centre increment from the onset with them, until β is stable to
//   1e-12 (kFirstStepIterations at most). The first record reports that β and thickness (the
//   band of its increment); the far field outside it stays at the onset state.
// - StepControl::adaptive: h starts at Δγ/16 and is halved (down to Δγ/64) when β changed by
//   more than 10 % over the last step, doubled (up to Δγ) when by less than 2 %.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "runtime/analysis/moment_residual.hpp"
#include "runtime/analysis/option_fields.hpp"
#include "runtime/analysis/onset.hpp"
#include "runtime/analysis/solver.hpp"
#include "runtime/core/text.hpp"

namespace gt {

using detail::kDeg;
using detail::kNaN;
using detail::Onset;
using detail::OnsetSearch;
using std::numbers::pi;

namespace {
const auto fmt = format_double;

// Bound of the first step's correctors (β is stable to 1e-12 after a few; a bound reached
// keeps the last β).
constexpr int kFirstStepIterations = 20;

// Adds the band-axis increment Δε_xy = (X+W) cy, Δε_yx = −W cy, Δε_yy = Y cy, Δκ_y = −W βsy
// (cy = cos βy, βsy = β sin βy) to q, rotated back to global axes: T_ab = Q_ia Q_jb T'_ij,
// κ_a = Q_ia κ'_i. At the centre cy = 1, βsy = 0.
void add_band_increment(State& q, const T2& Q, double X, double Y, double W, double cy, double bsy) {
  const T2 Tb{Vec2{0.0, (X + W) * cy}, Vec2{-W * cy, Y * cy}};
  const Vec2 kb{0.0, -W * bsy};
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      double v = 0.0;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) v += Q[i][a] * Q[j][b] * Tb[i][j];
      q[2 * a + b] += v;
    }
    q[4 + a] += Q[0][a] * kb[0] + Q[1][a] * kb[1];
  }
}
}  // namespace

BandEvolution band_evolution(const Model& given, const AnalysisOptions& opt,
                             const BifurcationCurve& curve, const Progress& progress) {
  validate(opt);  // the one check of the options (option_fields.cpp), also the scene's
  const Model model = given.with_void_ratio_limit(opt.void_ratio_limit);
  BandEvolution ev;
  const double R = model.params().R;
  const bool at_minimum = !opt.band_inclination_deg ||
                          *opt.band_inclination_deg == curve.minimum.inclination_deg;
  const double th_deg = at_minimum ? curve.minimum.inclination_deg : *opt.band_inclination_deg;
  if (!std::isfinite(th_deg))
    throw std::runtime_error("band evolution: the bifurcation curve has no minimum (no onset up to gamma = " +
                             fmt(curve.path_gamma_end) + ", path end: " + curve.path_end + ")");
  ev.inclination_deg = th_deg;
  const double theta = th_deg * kDeg;

  PathState onset;
  if (at_minimum) {
    if (!std::isfinite(curve.minimum.gamma))
      throw std::runtime_error("band evolution: the bifurcation curve has no onset");
    onset = curve.onset;
    ev.path = curve.path;
  } else {
    OnsetSearch search(model, opt);
    const Onset o = search.onset_at(BandFrame(theta));
    if (!o.found)
      throw std::runtime_error("band evolution: no bifurcation at theta_B = " + fmt(th_deg) +
                               " deg up to gamma = " + fmt(opt.path_gamma_max));
    onset = o.state;
    ev.path = search.path_to(o);
  }

  // Profile grid and accumulated fields.
  const int n = opt.profile_points;
  const double Yext = opt.profile_extent_diameters * 2.0 * R;
  const double nu0 = model.params().nu0;
  ev.y.resize(n);
  ev.omega.assign(n, 0.0);
  ev.q.assign(n, onset.q());
  ev.nu.assign(n, onset.ev.nu);
  for (int k = 0; k < n; ++k) ev.y[k] = (k == 0) ? 0.0 : Yext * k / (n - 1);

  const T2 Q = band_rotation(theta);
  const double s2 = std::sin(2.0 * theta), c2 = std::cos(2.0 * theta);
  const double g0 = onset.gamma(), gstop = opt.band_gamma_stop;
  double h = opt.step_control == StepControl::adaptive ? opt.band_dgamma / 16.0 : opt.band_dgamma;
  double beta_prev = kNaN;
  double dB_last = kNaN;  // the band of the last record with one (an arrest record has none)
  ev.status = "reached_gamma_stop";
  // The bound of the steps: given, or those needed at the smallest step (Δγ, or Δγ/64 when
  // adaptive) from the onset to the stop, plus 100 (each step adds h to γ up to rounding).
  const double h_min = opt.step_control == StepControl::adaptive ? opt.band_dgamma / 64.0 : opt.band_dgamma;
  const long max_steps =
      opt.limits.band_steps > 0
          ? opt.limits.band_steps
          : static_cast<long>(std::ceil(std::max(0.0, gstop - g0) / h_min)) + 100;

  for (long step = 0;; ++step) {
    const State& qc = ev.q[0];  // the centre: accumulated state at y = 0
    Evaluation e;
    try {
      e = model.evaluate(qc);
    } catch (const std::domain_error& err) {  // (3.23): void ratio out of the model's range
      ev.status = "void_ratio_limit";
      ev.message = err.what();
      break;
    }
    const double gamma = qc[0] - qc[3];
    BandStep rec{gamma, kNaN, kNaN, 0.0, 0.0, e.nu, e.s, e.regions, ev.omega, 0.0, Validity{}};
    const BandTangent bt = band_tangent(e.s, e.J, theta, opt.spin);
    const Bifurcation bif = analyse(bt);
    const bool band = !bif.real_beta.empty() && std::isfinite(bif.real_beta.front());
    double beta = band ? (bif.closed_form ? std::sqrt(bif.beta2) : bif.real_beta.front()) : kNaN;
    auto half_width = [&](double b) { return opt.thickness == Thickness::pi_over_beta ? pi / (2.0 * b) : pi / b; };
    double dB = half_width(beta);
    if (band) {
      rec.beta = beta;
      rec.thickness_diameters = 2.0 * dB / (2.0 * R);
      dB_last = dB;
    }
    rec.moment_residual = moment_residual(model, ev.y, ev.q, theta, dB_last);  // §5, last bullet
    rec.validity = validity_at(model.params(), qc, e.regions, e.nu);
    for (const State& qk : ev.q) include_overlap(rec.validity, model.params(), qk);
    const bool done = gamma >= gstop - 1e-12 * std::max(1.0, std::abs(gstop));
    if (done || !band) {
      ev.steps.push_back(std::move(rec));
      if (!done) {
        ev.status = "arrested";
        ev.message = "beta^2 = " + fmt(bif.beta2) + " <= 0 at the centre at gamma = " + fmt(gamma) +
                     ": the band is arrested";
      }
      break;
    }
    if (step >= max_steps) {  // the bound: this state is the last record, the run says why
      ev.steps.push_back(std::move(rec));
      ev.status = "iteration_limit";
      ev.limit_hit = LimitHit{"band_steps", max_steps,
                              "band evolution at theta_B = " + fmt(th_deg) + " deg stopped at gamma = " + fmt(gamma) +
                                  " before band_gamma_stop = " + fmt(gstop)};
      ev.message = ev.limit_hit->message();
      break;
    }
    if (!bt.decoupled)
      throw std::runtime_error("band evolution: coupled tangent at the band centre (kappa = " + fmt(qc[4]) +
                               ", " + fmt(qc[5]) + ")");

    // Mode (X, Y, W) of M(β), scaled (the factor returned) so that the centre γ grows by hh.
    auto scaled_mode = [&](const BandTangent& t, double b, double hh, Eigen::Vector3d& m) {
      m = band_mode(t, b);
      const double dgamma_unit = -s2 * m(0) - c2 * m(1);
      if (!(std::abs(dgamma_unit) > 1e-12 * m.norm()))
        throw std::runtime_error("band evolution: the band mode does not shear the centre (theta_B = " +
                                 fmt(th_deg) + " deg, gamma = " + fmt(gamma) + ")");
      return hh / dgamma_unit;
    };
    if (opt.step_control == StepControl::adaptive && std::isfinite(beta_prev)) {
      const double change = std::abs(beta - beta_prev) / beta;
      if (change > 0.1) h = std::max(0.5 * h, opt.band_dgamma / 64.0);
      if (change < 0.02) h = std::min(2.0 * h, opt.band_dgamma);
    }
    const double hh = std::min(h, gstop - gamma);
    Eigen::Vector3d mode;
    double scale = scaled_mode(bt, beta, hh, mode);
    if (step == 0) {
      // The first step (header): β, the mode and the band of its end state at the centre, by
      // fixed-point iteration from the onset's (a predictor, then correctors).
      for (int it = 0; it < kFirstStepIterations; ++it) {
        State qe = qc;
        add_band_increment(qe, Q, scale * mode(0), scale * mode(1), scale * mode(2), 1.0, 0.0);  // y = 0
        Evaluation ee;
        try {
          ee = model.evaluate(qe);
        } catch (const std::domain_error&) {
          break;  // the end state leaves (3.23): keep the last β (the step then stops the band)
        }
        const BandTangent bte = band_tangent(ee.s, ee.J, theta, opt.spin);
        const Bifurcation bife = analyse(bte);
        if (!bte.decoupled || !bife.closed_form || !(bife.beta2 > 0) || !std::isfinite(bife.beta2)) break;
        const double b1 = std::sqrt(bife.beta2);
        scale = scaled_mode(bte, b1, hh, mode);
        const bool converged = std::abs(b1 - beta) <= 1e-12 * b1;
        beta = b1;
        if (converged) break;
      }
      dB = half_width(beta);
      rec.beta = beta;
      rec.thickness_diameters = 2.0 * dB / (2.0 * R);
      dB_last = dB;
    }
    beta_prev = beta;
    const double X = scale * mode(0), Yv = scale * mode(1), W = scale * mode(2);
    rec.V1 = 2.0 * (X / beta) * std::sin(beta * dB);
    rec.V2 = 2.0 * (Yv / beta) * std::sin(beta * dB);
    ev.steps.push_back(std::move(rec));

    for (int k = 0; k < n && ev.y[k] < dB; ++k) {
      const double cy = std::cos(beta * ev.y[k]), sy = std::sin(beta * ev.y[k]);
      add_band_increment(ev.q[k], Q, X, Yv, W, cy, beta * sy);
      State& q = ev.q[k];
      ev.omega[k] += W * cy;
      ev.nu[k] = void_ratio(nu0, q[0], q[3]);  // (3.25)
    }
    if (progress && step % 20 == 0)
      progress(std::clamp((gamma - g0) / (gstop - g0), 0.0, 1.0),
               "band evolution: gamma = " + fmt(gamma));
  }
  if (progress) progress(1.0, "band evolution: " + ev.status);
  return ev;
}

}  // namespace gt
