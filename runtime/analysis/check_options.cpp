// The checks of AnalysisOptions both entry points make, see check_options.hpp.
#include "runtime/analysis/check_options.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gt::detail {

void check_options(const AnalysisOptions& o) {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("analysis option " + what);
  };
  need(o.scan_step_deg > 0 && std::isfinite(o.scan_step_deg), "scan_step_deg must be > 0");
  need(std::isfinite(o.scan_from_deg) && std::isfinite(o.scan_to_deg) && o.scan_from_deg <= o.scan_to_deg,
       "scan_from_deg <= scan_to_deg required");
  need(o.path_dgamma > 0 && std::isfinite(o.path_dgamma), "path_dgamma must be > 0");
  need(o.path_gamma_max > 0 && std::isfinite(o.path_gamma_max), "path_gamma_max must be > 0");
  need(o.onset_tol >= 1e-14, "onset_tol must be >= 1e-14 (below it the crossing is roundoff)");
  // bounded work: a run must end
  need((o.scan_to_deg - o.scan_from_deg) / o.scan_step_deg <= 1e6, "scan: at most 1e6 inclinations");
  need(o.path_gamma_max / o.path_dgamma <= 1e6, "path_gamma_max / path_dgamma must be <= 1e6");
  need(std::abs(o.band_gamma_stop) / o.band_dgamma <= 1e6, "band_gamma_stop / band_dgamma must be <= 1e6");
  need(o.inclination_tol_deg > 0, "inclination_tol_deg must be > 0");
  need(o.band_dgamma > 0 && std::isfinite(o.band_dgamma), "band_dgamma must be > 0");
  need(std::isfinite(o.band_gamma_stop), "band_gamma_stop must be finite");
  need(o.profile_points >= 2, "profile_points must be >= 2");
  need(o.profile_extent_diameters > 0, "profile_extent_diameters must be > 0");
  const IterationLimits& l = o.limits;
  need(l.path_newton >= 1 && l.path_secant >= 1 && l.onset_brent >= 1 && l.onset_bisection >= 1 &&
           l.minimiser >= 1 && l.band_steps >= 0,
       "limits: every bound must be >= 1 (band_steps >= 0, 0 = automatic)");
}

}  // namespace gt::detail
