// Where a state lies relative to the model's physical range (issue 21): the largest contact
// overlap, the coordination number, the contact and sliding fractions and the void ratio's
// distance to the ends of (3.23). The linear contact law (3.1) and the affine kinematics
// (3.14) are small-overlap assumptions; these numbers say how far a result is outside them.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "gt/model.hpp"

namespace gt {

// What Validity::overlap_over_R measures (the law's own overlap): −f_n/k_n under the linear normal
// law (3.1), the Hertz overlap δ₀ − Δu_n of LAWS.md §2 under "hertz_mindlin". The warning names it.
enum class OverlapMeasure { linear, hertz };
OverlapMeasure overlap_measure(const ModelParams& p);

struct Validity {  // NaN: not computed
  // max over θ of the overlap δ(θ) = δ₀ − Δu_n(θ) (3.14), in R, with δ₀ = −f_initial/k_n under
  // the linear normal law (3.1) ("paper", "cohesive", "rolling_limit": δ = −f_n/k_n in contact)
  // and LAWS.md §2's initial Hertz overlap under "hertz_mindlin". Closed
  // form: with ε_ab n_a n_b = A + B cos 2θ + C sin 2θ (A = (ε11+ε22)/2, B = (ε11−ε22)/2,
  // C = (ε12+ε21)/2), min_θ Δu_n = 2R (A − √(B² + C²)).
  double overlap_over_R = NAN;
  double overlap_theta = NAN;       // a direction of that overlap, rad in [0, π)
  double coordination_number = NAN; // N(ν) of (3.23) under the void-ratio limit
  double contact_fraction = NAN;    // Φ-weighted fraction (2.4) of the directions in contact
  double sliding_fraction = NAN;    // Φ-weighted fraction of the contacts that slide (slide+, slide−)
  double nu = NAN;                  // void ratio (3.25); worst(): the smaller
  double nu_to_min = NAN, nu_to_max = NAN;  // ν − ν_min and ν_max − ν, ν_min = nu_min() (N = 6), ν_max = nu_max() (N = 0)
  OverlapMeasure overlap_measure = OverlapMeasure::linear;  // of overlap_over_R
};

// The overlap of Validity::overlap_over_R at state q, and its direction θ in [0, π).
struct Overlap {
  double over_R, theta;
};
Overlap largest_overlap(const ModelParams& p, const State& q);
// v with the overlap of state q when that is larger (the other quantities unchanged).
void include_overlap(Validity& v, const ModelParams& p, const State& q);

// At one state with its regions (Evaluation::regions) and void ratio ν; nothing is evaluated.
Validity validity_at(const ModelParams& p, const State& q, const std::vector<Region>& regions, double nu);
// At one state; evaluates the regions (throws as Model::regions does: ν outside (3.23)).
Validity validity_at(const Model& model, const State& q);

// The worst of two diagnostics, each quantity separately, toward leaving the range: the larger
// overlap (with its direction) and sliding fraction, the smaller contact fraction, coordination
// number and distances. For a set of states (a band profile, a layer, the quadrature points).
Validity worst(const Validity& a, const Validity& b);

// The extremes of a run along its shear strain γ: each extreme with the γ where it occurred,
// and the first γ where the overlap passed a threshold (NaN: never, or threshold 0 = off).
struct ValidityExtremes {
  // NaN until a sample with a finite value arrives (a NaN value is skipped).
  double threshold = 0;  // [analysis] overlap_warning, in R
  long samples = 0;
  double max_overlap_over_R = NAN, gamma_at_max_overlap = NAN;
  double min_contact_fraction = NAN, gamma_at_min_contact_fraction = NAN;
  double max_sliding_fraction = NAN, gamma_at_max_sliding_fraction = NAN;
  double min_coordination_number = NAN, gamma_at_min_coordination_number = NAN;
  double max_coordination_number = NAN;
  double min_nu_to_min = NAN, gamma_at_min_nu_to_min = NAN;
  double min_nu_to_max = NAN, gamma_at_min_nu_to_max = NAN;
  double first_gamma_over_threshold = NAN;
  OverlapMeasure overlap_measure = OverlapMeasure::linear;  // of the sample with the largest overlap
  explicit ValidityExtremes(double overlap_threshold = 0);
  void add(const Validity& v, double gamma);
  bool warned() const;  // the overlap passed the threshold (threshold > 0)
};

struct PathState;
struct BandStep;
// The extremes along a run of `shearband run`: its homogeneous path (the void ratio and regions
// of each state's evaluation), then its band steps (BandStep::validity), by γ.
ValidityExtremes run_validity(const ModelParams& p, const std::vector<PathState>& path,
                              const std::vector<BandStep>& steps, double overlap_threshold);

// The warning line's text (without "shearband: warning: "): the largest overlap (named by its
// law's measure), its γ, the first γ past the threshold and what it means; "" when the overlap
// did not pass it.
std::string overlap_warning_text(const ValidityExtremes& e, const std::string& what);

}  // namespace gt
