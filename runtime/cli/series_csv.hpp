// The CSV text of each series a run writes (the columns are listed in `shearband run --help`):
// the bifurcation curve, the homogeneous path, the band evolution, the final profile, ω(y) at
// every band step, and the polar data.
#pragma once
#include <string>
#include <vector>

#include "runtime/analysis/biaxial.hpp"
#include "runtime/analysis/bifurcation.hpp"
#include "runtime/analysis/polar.hpp"
#include "runtime/analysis/solver.hpp"

namespace gt {

std::string curve_csv(const BifurcationCurve& c);
// p: the parameters of the path (its validity columns, runtime/analysis/validity.hpp).
std::string path_csv(const std::vector<PathState>& path, const ModelParams& p);
std::string band_csv(const BandEvolution& b);
std::string profile_csv(const BandEvolution& b, double R);
// ω(y) at every record of the band evolution, long format (one row per step and grid point).
std::string profile_history_csv(const BandEvolution& b, double R);
std::string polar_csv(const PolarData& d);

}  // namespace gt
