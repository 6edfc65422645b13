// The options of AnalysisOptions as one table (runtime/analysis/field.hpp): name, kind, meaning,
// allowed range, default. validate() is the one check of the options: the library's entry points
// (bifurcation_curve, band_evolution) call it, and the scene parser reads the same table.
#pragma once
#include <vector>

#include "runtime/analysis/field.hpp"
#include "runtime/analysis/solver.hpp"

namespace gt {

// In scene order: spin, thickness, lateral, step_control, void_ratio_limit, scan_from_deg, scan_to_deg,
// scan_step_deg, path_dgamma, path_gamma_max, onset_tol, inclination_tol_deg,
// band_inclination_deg, band_dgamma, band_gamma_stop, profile_points, profile_extent_diameters,
// overlap_warning.
const std::vector<Field<AnalysisOptions>>& analysis_fields();

// Throws std::invalid_argument "analysis option <name> = <value> is out of range: allowed
// <range>" for the first option outside its range (analysis_fields, first_violation), or
// "analysis option limits: ..." for an iteration bound below 1.
void validate(const AnalysisOptions& o);

}  // namespace gt
