#include "runtime/analysis/biaxial.hpp"
#include "runtime/core/text.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gt {

BiaxialPath::BiaxialPath(const Model& model, Lateral lateral, const IterationLimits& limits)
    : model_(model), lateral_(lateral), limits_(limits), sigma11_0_(model.evaluate(State{}, false).s[0]) {}

namespace {

// The stress scale of a state for the residual tolerance: max(|σ11⁰|, |σ_ab|).
double stress_scale(const Response& s, double sigma11_0) {
  const double m = std::max({std::abs(sigma11_0), std::abs(s[0]), std::abs(s[1]), std::abs(s[2]), std::abs(s[3])});
  return m > 0 ? m : 1.0;
}

struct Solve {
  bool converged = false;
  double lo = NAN, hi = NAN, x = NAN, r = NAN;  // final bracket (NaN: that side not found), iterate
  std::string text() const {
    const bool bracketed = std::isfinite(lo) && std::isfinite(hi);
    return "last iterate " + format_double(x) + ", residual " + format_double(r) +
           (bracketed ? ", bracket [" + format_double(std::min(lo, hi)) + ", " + format_double(std::max(lo, hi)) + "]"
                      : ", no bracket found");
  }
};

// Root of an increasing residual r(x) (r as evaluated by `eval`, which also leaves the state,
// the slope dr/dx and the state's stress scale in place): Newton, safeguarded by a bracket
// lo < root < hi (bisection whenever Newton leaves it or the slope is not positive), outward
// steps until bracketed. Converged when |r| ≤ 1e-14 · scale, scale = max(|σ11⁰|, |σ_ab|) of the
// state (the roundoff of σ11 grows with the largest stress, not with σ11⁰: at γ ≈ 0.3, |σ22| ≈
// 100 |σ11⁰| and a tolerance relative to σ11⁰ alone is below roundoff), or when the Newton
// step is below the resolution of x. At most max_iter steps.
template <class Eval>
Solve solve_increasing(Eval&& eval, double x, int max_iter) {
  double slope = 0.0, scale = 0.0;
  double r = eval(x, slope, scale);
  double lo = NAN, hi = NAN;  // r(lo) < 0 < r(hi)
  (r < 0 ? lo : hi) = x;
  auto done = [&](bool ok) { return Solve{ok, lo, hi, x, r}; };
  for (int it = 0;; ++it) {
    if (std::abs(r) <= 1e-14 * scale) return done(true);
    if (slope > 0 && std::abs(r) <= 4e-16 * std::max(1.0, std::abs(x)) * slope) return done(true);
    if (it >= max_iter) return done(false);
    double next = (slope > 0) ? x - r / slope : NAN;
    const bool bracketed = std::isfinite(lo) && std::isfinite(hi);
    if (!std::isfinite(next) || (bracketed && !(next > std::min(lo, hi) && next < std::max(lo, hi)))) {
      if (bracketed) {
        next = 0.5 * (lo + hi);
      } else {
        // No bracket yet and Newton unusable: step outwards.
        const double step = std::max(1e-6, std::abs(x) * 0.5);
        next = std::isfinite(lo) ? x + step : x - step;
      }
    }
    if (bracketed && std::abs(hi - lo) <= 4e-16 * std::max(1.0, std::abs(x))) return done(true);
    x = next;
    r = eval(x, slope, scale);
    (r < 0 ? lo : hi) = x;
  }
}

}  // namespace

PathState BiaxialPath::at_e22(double e22, double e11_guess) const {
  PathState st;
  st.e22 = e22;
  if (lateral_ == Lateral::eps11_constant) {
    st.e11 = 0.0;
    st.ev = model_.evaluate(st.q());
    return st;
  }
  // residual r(ε11) = σ11 − σ11⁰, increasing in ε11 while the sample is stable.
  auto eval = [&](double e11, double& slope, double& scale) {
    st.e11 = e11;
    st.ev = model_.evaluate(st.q());
    slope = st.ev.J[0][0];  // ∂σ11/∂ε11
    scale = stress_scale(st.ev.s, sigma11_0_);
    return st.ev.s[0] - sigma11_0_;
  };
  const Solve r = solve_increasing(eval, e11_guess, limits_.path_newton);
  if (r.converged) return st;
  throw IterationLimit({"path_newton", limits_.path_newton,
                        "biaxial path: sigma11 = sigma11_0 for e11 at e22 = " + format_double(e22) + ": " + r.text()});
}

PathState BiaxialPath::at_gamma(double gamma, const PathState& near) const {
  if (near.gamma() == gamma) return near;
  if (lateral_ == Lateral::eps11_constant) return at_e22(-gamma, 0.0);  // ε11 = 0: γ = −ε22
  // σ11 held. Predictor from the tangent at `near`: along the path dσ11 = J00 dε11 + J03 dε22
  // = 0, so dε11/dε22 = −J03/J00 and dγ/dε22 = dε11/dε22 − 1.
  const Tangent& J = near.ev.J;
  const double de11_de22 = J[0][0] > 0 ? -J[0][3] / J[0][0] : 0.0;
  const double e22_pred = near.e22 + (gamma - near.gamma()) / (de11_de22 - 1.0);
  // Corrector: Newton in ε22 on the line ε11 = ε22 + γ (γ exact by construction),
  // r(ε22) = σ11(ε22 + γ, ε22) − σ11⁰, dr/dε22 = J00 + J03 (increasing while stable).
  PathState st;
  auto eval = [&](double e22, double& slope, double& scale) {
    st.e22 = e22;
    st.e11 = e22 + gamma;
    st.ev = model_.evaluate(st.q());
    slope = st.ev.J[0][0] + st.ev.J[0][3];
    scale = stress_scale(st.ev.s, sigma11_0_);
    return st.ev.s[0] - sigma11_0_;
  };
  if (solve_increasing(eval, e22_pred, limits_.path_newton).converged) return st;

  // Fallback: secant on ε22 over states of the path (γ(ε22) = ε11(ε22) − ε22 is monotone
  // decreasing in ε22 on the path), starting from the predictor.
  double a = near.e22, ga = near.gamma() - gamma;
  double b = e22_pred, gb;
  PathState sb = at_e22(b, near.e11 + de11_de22 * (b - a));
  gb = sb.gamma() - gamma;
  for (int it = 0;; ++it) {
    if (std::abs(gb) <= 1e-15 * std::max(1.0, std::abs(gamma))) return sb;
    if (it >= limits_.path_secant)
      throw IterationLimit({"path_secant", limits_.path_secant,
                            "biaxial path: gamma = " + format_double(gamma) + " on the path, last e22 = " +
                                format_double(b) + " at gamma = " + format_double(sb.gamma())});
    const double c = (gb != ga) ? b - gb * (b - a) / (gb - ga) : 0.5 * (a + b);
    a = b, ga = gb;
    const double e11_prev = sb.e11;
    b = c;
    sb = at_e22(b, e11_prev);
    gb = sb.gamma() - gamma;
  }
}

}  // namespace gt
