// The checks of AnalysisOptions both entry points of the solver make (solver.hpp); internal.
#pragma once
#include "runtime/analysis/solver.hpp"

namespace gt::detail {

// Throws std::invalid_argument naming the option and its allowed range.
void check_options(const AnalysisOptions& o);

}  // namespace gt::detail
