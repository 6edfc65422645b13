// summary.json's "validity" object (issue 21): the extremes of the validity diagnostics of a run
// (runtime/analysis/validity.hpp), each with the shear strain where it occurred. In the scene
// room, with the other code above analysis: the writers' room (runtime/io) stays above core only.
#pragma once
#include "runtime/analysis/validity.hpp"
#include "runtime/io/json.hpp"

namespace gt {

// max_overlap_over_R, gamma_at_max_overlap, overlap_warning (the threshold, 0 = off),
// first_gamma_over_overlap_warning (null: never), min_contact_fraction, max_sliding_fraction,
// min/max_coordination_number, min_nu_to_min, min_nu_to_max (with their gamma_at_...), samples.
// No finite sample: null.
Json validity_json(const ValidityExtremes& e);

}  // namespace gt
