#include "runtime/io/validity_json.hpp"

namespace gt {

Json validity_json(const ValidityExtremes& e) {
  const auto num = Json::num;  // NaN (no finite sample): null
  Json j = Json::obj();
  j.add("max_overlap_over_R", num(e.max_overlap_over_R))
      .add("gamma_at_max_overlap", num(e.gamma_at_max_overlap))
      .add("overlap_warning", Json::num(e.threshold))
      .add("first_gamma_over_overlap_warning", num(e.first_gamma_over_threshold))
      .add("min_contact_fraction", num(e.min_contact_fraction))
      .add("gamma_at_min_contact_fraction", num(e.gamma_at_min_contact_fraction))
      .add("max_sliding_fraction", num(e.max_sliding_fraction))
      .add("gamma_at_max_sliding_fraction", num(e.gamma_at_max_sliding_fraction))
      .add("min_coordination_number", num(e.min_coordination_number))
      .add("gamma_at_min_coordination_number", num(e.gamma_at_min_coordination_number))
      .add("max_coordination_number", num(e.max_coordination_number))
      .add("min_nu_to_min", num(e.min_nu_to_min))
      .add("gamma_at_min_nu_to_min", num(e.gamma_at_min_nu_to_min))
      .add("min_nu_to_max", num(e.min_nu_to_max))
      .add("gamma_at_min_nu_to_max", num(e.gamma_at_min_nu_to_max))
      .add("samples", Json::integer(e.samples));
  return j;
}

}  // namespace gt
