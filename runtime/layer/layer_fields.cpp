#include "runtime/layer/layer_fields.hpp"

#include "runtime/core/text.hpp"

#include <string>

namespace gt::layer {

namespace {
using L = LayerSpec;
const auto fmt = format_double;
RangeText<L> fixed(std::string r) {
  return [r](const L&) { return r; };
}
}  // namespace

const std::vector<Field<L>>& layer_fields() {
  // The bounds keep a run finite: at most ~1e5 elements per half layer, 1e6 steps.
  static const std::vector<Field<L>> t = {
      choice_field("spin", &L::spin,
                   "equilibrium reading (LAYER.md section 2): analysis = the [analysis] spin | none (no "
                   "initial-stress terms) | continuum | cosserat",
                   {"analysis", "none", "continuum", "cosserat"}),
      number_field<L>("H_diameters", &L::H_diameters, "layer height H in particle diameters 2R", fixed("in [1, 2000]"),
                      [](const L&, double v) { return v >= 1 && v <= 2000; }),
      number_field<L>(
          "h_diameters", &L::h_diameters, "element size in the band zone [diameters]",
          [](const L& l) { return "in [0.001, H_diameters = " + fmt(l.H_diameters) + "]"; },
          [](const L& l, double v) { return v >= 0.001 && v <= l.H_diameters; }, "H_diameters"),
      number_field<L>("zone_diameters", &L::zone_diameters,
                      "half-width of the zone of element size h about the centre [diameters]", fixed("in [0, 1000]"),
                      [](const L&, double v) { return v >= 0 && v <= 1000; }),
      number_field<L>("grading", &L::grading, "element growth ratio outside the zone", fixed("in [1, 2]"),
                      [](const L&, double v) { return v >= 1 && v <= 2; }),
      number_field<L>(
          "h_max_diameters", &L::h_max_diameters, "largest element [diameters]",
          [](const L& l) { return "in [h_diameters = " + fmt(l.h_diameters) + ", 100]"; },
          [](const L& l, double v) { return v >= l.h_diameters && v <= 100; }, "h_diameters"),
      choice_field("omega_bc", &L::omega_bc, "rotation at y = +-H/2: rough (omega = 0) | smooth (mu_y = 0)",
                   {"rough", "smooth"}),
      choice_field("control", &L::control,
                   "loading: jump (the tangential jump stepped) | centre_gamma (the centre shear strain stepped, "
                   "the jump found: follows snap-backs)",
                   {"jump", "centre_gamma"}),
      choice_field("loading", &L::loading,
                   "loading mode: tangential (the tangential jump driven, T_y held) | vertical (the paper's (ii): "
                   "the global vertical jump driven, the horizontal one found with the global horizontal traction held)",
                   {"tangential", "vertical"}),
      number_field<L>("imperfection", &L::imperfection,
                      "relative raise of nu0 in the central element(s) (0: none, a perfectly uniform layer)",
                      fixed("in [0, 0.1]"), [](const L&, double v) { return v >= 0 && v <= 0.1; }),
      number_field<L>("imperfection_width_diameters", &L::imperfection_width_diameters,
                      "elements with their centre inside |y| < width/2 are weakened (0: the central element only)",
                      fixed("in [0, 1000]"), [](const L&, double v) { return v >= 0 && v <= 1000; }),
      optional_number_field<L>("start_gamma", &L::start_gamma, "centre gamma of the uniform start state",
                               "in [0, 1) and below gamma_stop (or leave the key out)",
                               [](double v) { return v >= 0 && v < 1; },
                               "unset: the analysis onset minus start_margin"),
      number_field<L>("start_margin", &L::start_margin, "start this far below the analysis onset (start_gamma unset)",
                      fixed("in [0, 0.2]"), [](const L&, double v) { return v >= 0 && v <= 0.2; }),
      number_field<L>("gamma_stop", &L::gamma_stop, "stop at this centre shear strain", fixed("in (0, 1]"),
                      [](const L&, double v) { return v > 0 && v <= 1; }),
      number_field<L>(
          "dgamma", &L::dgamma, "nominal step of the centre gamma (control = jump: of U/H)",
          [](const L& l) { return "in [1e-06, gamma_stop = " + fmt(l.gamma_stop) + ")"; },
          [](const L& l, double v) { return v >= 1e-6 && v < l.gamma_stop; }, "gamma_stop"),
      integer_field<L>("max_cuts", &L::max_cuts, "halvings of the step (from dgamma) when its Newton solve fails; a step of "
                       "dgamma/2^max_cuts that fails stops the run",
                       0, 40),
      integer_field<L>("max_steps", &L::max_steps, "bound of the number of steps (status iteration_limit)", 1, 1000000),
      integer_field<L>("newton_iterations", &L::newton_iterations, "bound of the Newton iterations of one step", 1, 1000),
      integer_field<L>("profiles", &L::profiles, "profiles written at this many centre gamma, equally spaced from "
                       "the start to gamma_stop", 0, 1000),
      bool_field<L>("compare_band_m0", &L::compare_band_m0,
                    "also run the section 5 procedure of SHEARBAND.md at the same inclination (continuum, cosserat)"),
  };
  return t;
}

}  // namespace gt::layer
