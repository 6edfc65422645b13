// The parts of summary.json that describe the inputs (the parameters of a case, the scene's
// analysis options) and the polar data of a state.
#pragma once
#include <string>
#include <vector>

#include "runtime/analysis/polar.hpp"
#include "runtime/io/json.hpp"
#include "runtime/io/run_directory.hpp"  // plots_json
#include "runtime/scene/scene.hpp"

namespace gt {

// Every parameter (ModelParams::describe: numbers as numbers, law and f_initial_source as text)
// and the scene's f_initial spec.
Json params_json(const ModelParams& p, const Scene& sc);
// Adds "law_path" (the generator's path for p.law) and "unused_parameters" (the parameters listed
// that its kernels do not read) to j.
Json& add_law_json(Json& j, const ModelParams& p);
// The [analysis] options and the iteration limits.
Json options_json(const Scene& sc);
// <f_n>, the contact fraction, the fraction of directions in each mode, and the CSV file (if any).
Json polar_json(const PolarData& d, const std::string& file);

}  // namespace gt
