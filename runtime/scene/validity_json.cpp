#include "runtime/scene/validity_json.hpp"

#include <utility>

namespace gt {

Json validity_json(const ValidityExtremes& e) {
  // Json::num: NaN (no finite sample) is null
  const std::pair<const char*, double> members[] = {
      {"max_overlap_over_R", e.max_overlap_over_R},
      {"gamma_at_max_overlap", e.gamma_at_max_overlap},
      {"overlap_warning", e.threshold},
      {"first_gamma_over_overlap_warning", e.first_gamma_over_threshold},
      {"min_contact_fraction", e.min_contact_fraction},
      {"gamma_at_min_contact_fraction", e.gamma_at_min_contact_fraction},
      {"max_sliding_fraction", e.max_sliding_fraction},
      {"gamma_at_max_sliding_fraction", e.gamma_at_max_sliding_fraction},
      {"min_coordination_number", e.min_coordination_number},
      {"gamma_at_min_coordination_number", e.gamma_at_min_coordination_number},
      {"max_coordination_number", e.max_coordination_number},
      {"min_nu_to_min", e.min_nu_to_min},
      {"gamma_at_min_nu_to_min", e.gamma_at_min_nu_to_min},
      {"min_nu_to_max", e.min_nu_to_max},
      {"gamma_at_min_nu_to_max", e.gamma_at_min_nu_to_max},
  };
  Json j = Json::obj();
  for (const auto& [name, value] : members) j.add(name, Json::num(value));
  j.add("samples", Json::integer(e.samples));
  return j;
}

}  // namespace gt
