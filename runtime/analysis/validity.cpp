#include "runtime/analysis/validity.hpp"
#include "runtime/analysis/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace gt {

using std::numbers::pi;

namespace {

// The overlap at q = 0, in R. The linear normal law (3.1) of "paper", "cohesive" and
// "rolling_limit": f_n = f_initial + k_n Δu_n, so δ₀ = −f_initial/k_n. "hertz_mindlin" (LAWS.md
// §2): δ₀ = (|f_initial| / ((4/3) E* √R*))^(2/3), E* = E_p / (2(1 − ν_p²)), R* = R/2.
double initial_overlap_over_R(const ModelParams& p) {
  const double f0 = p.f_initial_resolved();
  if (p.law != "hertz_mindlin") return -f0 / (p.k_n * p.R);
  const double E_star = p.E_p / (2 * (1 - p.nu_p * p.nu_p));
  return std::pow(std::abs(f0) / (4.0 / 3.0 * E_star * std::sqrt(0.5 * p.R)), 2.0 / 3.0) / p.R;
}

}  // namespace

OverlapMeasure overlap_measure(const ModelParams& p) {
  return p.law == "hertz_mindlin" ? OverlapMeasure::hertz : OverlapMeasure::linear;
}

Overlap largest_overlap(const ModelParams& p, const State& q) {
  const double A = 0.5 * (q[0] + q[3]), B = 0.5 * (q[0] - q[3]), C = 0.5 * (q[1] + q[2]);
  const double rho = std::hypot(B, C);
  // The overlap δ₀ − Δu_n under every law; (3.14) Δu_n = 2R ε_ab n_a n_b is smallest where
  // cos 2θ = −B/ρ, sin 2θ = −C/ρ.
  double th = rho > 0 ? 0.5 * std::atan2(-C, -B) : 0.0;
  if (th < 0) th += pi;
  return {initial_overlap_over_R(p) - 2.0 * (A - rho), th};
}

void include_overlap(Validity& v, const ModelParams& p, const State& q) {
  const Overlap o = largest_overlap(p, q);
  if (o.over_R > v.overlap_over_R) {
    v.overlap_over_R = o.over_R;
    v.overlap_theta = o.theta;
    v.overlap_measure = overlap_measure(p);
  }
}

Validity validity_at(const ModelParams& p, const State& q, const std::vector<Region>& regions, double nu) {
  Validity v;
  const Overlap o = largest_overlap(p, q);
  v.overlap_over_R = o.over_R;
  v.overlap_theta = o.theta;
  v.overlap_measure = overlap_measure(p);
  v.nu = nu;
  v.coordination_number = coordination_number(nu, p.void_ratio_limit);
  v.nu_to_min = nu - nu_min();
  v.nu_to_max = nu_max() - nu;
  // Φ(θ) ∝ 1 + χ cos 2θ (2.4): ∫_a^b Φ = (b − a) + χ/2 (sin 2b − sin 2a), of 2π over the circle.
  double w_contact = 0, w_slide = 0;
  for (const Region& r : regions) {
    if (r.mode == Mode::none) continue;
    const double w = (r.to - r.from) + 0.5 * p.chi * (std::sin(2 * r.to) - std::sin(2 * r.from));
    w_contact += w;
    if (r.mode == Mode::slide_plus || r.mode == Mode::slide_minus) w_slide += w;
  }
  v.contact_fraction = w_contact / (2 * pi);
  v.sliding_fraction = w_contact > 0 ? w_slide / w_contact : 0.0;
  return v;
}

Validity validity_at(const Model& model, const State& q) {
  const ModelParams& p = model.params();
  return validity_at(p, q, model.regions(q), void_ratio(p.nu0, q[0], q[3]));
}

Validity worst(const Validity& a, const Validity& b) {
  Validity w = a;
  if (b.overlap_over_R > a.overlap_over_R) {
    w.overlap_over_R = b.overlap_over_R;
    w.overlap_theta = b.overlap_theta;
    w.overlap_measure = b.overlap_measure;
  }
  w.coordination_number = std::min(a.coordination_number, b.coordination_number);
  w.contact_fraction = std::min(a.contact_fraction, b.contact_fraction);
  w.sliding_fraction = std::max(a.sliding_fraction, b.sliding_fraction);
  w.nu = std::min(a.nu, b.nu);
  w.nu_to_min = std::min(a.nu_to_min, b.nu_to_min);
  w.nu_to_max = std::min(a.nu_to_max, b.nu_to_max);
  return w;
}

ValidityExtremes::ValidityExtremes(double overlap_threshold) : threshold(overlap_threshold) {}

void ValidityExtremes::add(const Validity& v, double gamma) {
  ++samples;
  auto more = [&](double x, double& best, double& at) {  // true: x is the new extreme
    if (std::isnan(x) || !(std::isnan(best) || x > best)) return false;
    best = x, at = gamma;
    return true;
  };
  auto less = [&](double x, double& best, double& at) {
    if (!std::isnan(x) && (std::isnan(best) || x < best)) best = x, at = gamma;
  };
  if (more(v.overlap_over_R, max_overlap_over_R, gamma_at_max_overlap)) overlap_measure = v.overlap_measure;
  less(v.contact_fraction, min_contact_fraction, gamma_at_min_contact_fraction);
  more(v.sliding_fraction, max_sliding_fraction, gamma_at_max_sliding_fraction);
  less(v.coordination_number, min_coordination_number, gamma_at_min_coordination_number);
  double unused = 0;
  more(v.coordination_number, max_coordination_number, unused);
  less(v.nu_to_min, min_nu_to_min, gamma_at_min_nu_to_min);
  less(v.nu_to_max, min_nu_to_max, gamma_at_min_nu_to_max);
  if (threshold > 0 && std::isnan(first_gamma_over_threshold) && v.overlap_over_R > threshold)
    first_gamma_over_threshold = gamma;
}

bool ValidityExtremes::warned() const { return !std::isnan(first_gamma_over_threshold); }

ValidityExtremes run_validity(const ModelParams& p, const std::vector<PathState>& path,
                              const std::vector<BandStep>& steps, double overlap_threshold) {
  ValidityExtremes e(overlap_threshold);
  for (const PathState& s : path) e.add(validity_at(p, s.q(), s.ev.regions, s.ev.nu), s.gamma());
  for (const BandStep& s : steps) e.add(s.validity, s.gamma);
  return e;
}

std::string overlap_warning_text(const ValidityExtremes& e, const std::string& what) {
  if (!e.warned()) return "";
  // The linear laws' text is the one of issue 21 (byte for byte); Hertz theory is also a
  // small-overlap one (δ ≪ R*), so the meaning is the same with the law's own overlap.
  const bool hertz = e.overlap_measure == OverlapMeasure::hertz;
  char b[320];
  std::snprintf(b, sizeof b,
                "the largest contact overlap %s is %.3g R (at gamma = %.4g), past overlap_warning = %g R "
                "from gamma = %.4g: the %s contact law and the affine kinematics assume small overlaps",
                hertz ? "delta0 - du_n (Hertz, LAWS.md 2)" : "-f_n/k_n", e.max_overlap_over_R,
                e.gamma_at_max_overlap, e.threshold, e.first_gamma_over_threshold, hertz ? "Hertz" : "linear");
  return what + b;
}

}  // namespace gt
