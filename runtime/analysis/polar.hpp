// The pointwise contact law over the directions of one state: the data of the polar plots
// (Figs. 7, 8).
#pragma once
#include <vector>

#include "gt/model.hpp"

namespace gt {

// The contact of direction θ at state q for the parameters p (Model::contact: the mode rule of
// MODEL.md §6 and the generated law set p.law, so the law is written only in generator/laws.cpp).
// Throws std::invalid_argument for invalid parameters or a law set that is not generated.
using ContactForce = Contact;
ContactForce contact_force(const ModelParams& p, const State& q, double theta);

// The polar data of one state on `points` equally spaced directions θ_i = 2π i/points.
// <f_n> is the mean normal force over the contacting directions weighted by the fabric
// Φ ∝ 1 + χ cos 2θ (2.4): Σ_contact Φ_i f_n,i / Σ_contact Φ_i (negative: compression), and the
// scaled forces are f_n/<f_n> (positive in contact) and f_t/<f_n> (so of opposite sign to f_t).
struct PolarSample {
  double theta;  // rad
  ContactForce c;
  double fn_scaled, ft_scaled;
};
struct PolarData {
  double mean_fn = 0;           // <f_n> [N]; NaN when no direction is in contact
  double contact_fraction = 0;  // Σ_contact Φ_i / Σ Φ_i
  std::vector<PolarSample> samples;
};
PolarData polar_data(const ModelParams& p, const State& q, int points);

}  // namespace gt
