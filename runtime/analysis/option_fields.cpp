#include "runtime/analysis/option_fields.hpp"
#include "runtime/core/text.hpp"

#include <stdexcept>
#include <string>

namespace gt {

namespace {

using A = AnalysisOptions;
const auto fmt = format_double;

RangeText<A> fixed(std::string r) {
  return [r](const A&) { return r; };
}

}  // namespace

const std::vector<Field<A>>& analysis_fields() {
  // The lower bounds keep a run finite: at most 1.8e5 inclinations, 1e5 path states, 1e5 band
  // steps. Inclinations span [0, 180]: theta and 180 - theta are mirror images (a scan across 90
  // deg, or beyond it, is allowed; the figures scan [0, 90]).
  static const std::vector<Field<A>> t = {
      choice_field("spin", &A::spin,
                   "Jaumann spin: continuum Omega (the seed's Gamma) | cosserat w | none (no initial-stress terms)",
                   {"continuum", "cosserat", "none"}),
      choice_field("thickness", &A::thickness, "band thickness 2 d_B = pi/beta | 2 pi/beta",
                   {"pi_over_beta", "two_pi_over_beta"}),
      choice_field("lateral", &A::lateral, "biaxial path: sigma11 held | eps11 held (plane-strain box)",
                   {"sigma11_constant", "eps11_constant"}),
      choice_field("step_control", &A::step_control, "band steps: fixed (band_dgamma) | adaptive",
                   {"fixed", "adaptive"}),
      choice_field("void_ratio_limit", &A::void_ratio_limit,
                   "void ratio outside (3.23): stop there | extrapolate N past 6 (dense side) | clamp N at 6",
                   {"stop", "extrapolate", "clamp"}),
      number_field<A>("scan_from_deg", &A::scan_from_deg, "bifurcation curve: first band inclination scanned [deg]",
                      fixed("in [0, 180)"), [](const A&, double v) { return v >= 0 && v < 180; }),
      // scan_to_deg = scan_from_deg: the curve at one inclination
      number_field<A>(
          "scan_to_deg", &A::scan_to_deg, "last band inclination scanned [deg]",
          [](const A& a) { return "in [scan_from_deg = " + fmt(a.scan_from_deg) + ", 180]"; },
          [](const A& a, double v) { return v >= a.scan_from_deg && v <= 180; }, "scan_from_deg"),
      number_field<A>("scan_step_deg", &A::scan_step_deg, "step of the inclination scan [deg]",
                      fixed("in [0.001, 90]"), [](const A&, double v) { return v >= 0.001 && v <= 90; }),
      number_field<A>("path_dgamma", &A::path_dgamma,
                      "gamma step on the homogeneous path that brackets crossings", fixed("in [1e-05, 0.1]"),
                      [](const A&, double v) { return v >= 1e-5 && v <= 0.1; }),
      number_field<A>(
          "path_gamma_max", &A::path_gamma_max, "no crossing up to this gamma: \"none\"",
          [](const A& a) { return "in (path_dgamma = " + fmt(a.path_dgamma) + ", 1]"; },
          [](const A& a, double v) { return v > a.path_dgamma && v <= 1; }, "path_dgamma"),
      number_field<A>(
          "onset_tol", &A::onset_tol, "tolerance in gamma of each crossing",
          [](const A& a) { return "in [1e-14, path_dgamma = " + fmt(a.path_dgamma) + ")"; },
          [](const A& a, double v) { return v >= 1e-14 && v < a.path_dgamma; }, "path_dgamma"),
      number_field<A>("inclination_tol_deg", &A::inclination_tol_deg,
                      "tolerance of the minimiser over the inclination [deg]", fixed("in (0, 10]"),
                      [](const A&, double v) { return v > 0 && v <= 10; }),
      optional_number_field<A>("band_inclination_deg", &A::band_inclination_deg,
                               "inclination of the band evolution [deg]", "in (0, 90) (or leave the key out)",
                               [](double v) { return v > 0 && v < 90; }, "unset: at the minimum of the curve"),
      number_field<A>(
          "band_dgamma", &A::band_dgamma, "centre shear-strain increment per band step",
          [](const A& a) { return "in [1e-05, band_gamma_stop = " + fmt(a.band_gamma_stop) + ")"; },
          [](const A& a, double v) { return v >= 1e-5 && v < a.band_gamma_stop; }, "band_gamma_stop"),
      number_field<A>("band_gamma_stop", &A::band_gamma_stop,
                      "stop at this centre shear strain (the paper's limit)", fixed("in (0, 1]"),
                      [](const A&, double v) { return v > 0 && v <= 1; }),
      integer_field<A>("profile_points", &A::profile_points, "grid across the band, y in [0, Y]", 3, 20001),
      number_field<A>("profile_extent_diameters", &A::profile_extent_diameters, "Y in particle diameters 2R",
                      fixed("in (0, 10000]"), [](const A&, double v) { return v > 0 && v <= 10000; }),
      // 2: an overlap of 2R puts two centres together, beyond any reading of the contact law.
      number_field<A>("overlap_warning", &A::overlap_warning,
                      "warn when the largest contact overlap (-f_n/k_n under the linear laws) passes this, in R (0 = off; the run completes)",
                      fixed("in [0, 2]"), [](const A&, double v) { return v >= 0 && v <= 2; }),
  };
  return t;
}

void validate(const AnalysisOptions& o) {
  if (const auto v = first_violation(analysis_fields(), o))
    throw std::invalid_argument("analysis option " + v->field->name + " = " + field_text(v->value) +
                                " is out of range: allowed " +
                                (v->field->kind == FieldKind::choice ? "one of " : "") + v->range);
  const IterationLimits& l = o.limits;
  if (!(l.path_newton >= 1 && l.path_secant >= 1 && l.onset_brent >= 1 && l.onset_bisection >= 1 &&
        l.minimiser >= 1 && l.band_steps >= 0))
    throw std::invalid_argument("analysis option limits: every bound must be >= 1 (band_steps >= 0, 0 = automatic)");
}

}  // namespace gt
