// ------------------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.
// Generator: gt_generator (generator/main.cpp), from the contact laws in generator/laws.cpp.
// Regenerate: cmake --build --preset release --target regenerate
// Registry of the generated law sets, looked up by name at run time.
// ------------------------------------------------------------------------------------
#pragma once
#include "runtime/core/law_kernels.hpp"
#include "paper/full.hpp"
#include "paper/kappa0_chi0.hpp"
#include "cohesive/full.hpp"
#include "cohesive/kappa0_chi0.hpp"
#include "rolling_limit/full.hpp"
#include "rolling_limit/kappa0_chi0.hpp"
#include "hertz_mindlin/full.hpp"

namespace gt::generated {

inline constexpr ::gt::RollingKernels kRolling_rolling_limit = {
    &rolling_limit::full::rolling_boundary_functions, rolling_limit::full::kRollingFunctions,
    {rolling_limit::full::kRollingPair[0], rolling_limit::full::kRollingPair[1], rolling_limit::full::kRollingPair[2], rolling_limit::full::kRollingPair[3]},
    {{nullptr, &rolling_limit::full::region_slide_plus_roll_plus, &rolling_limit::full::region_slide_minus_roll_plus, &rolling_limit::full::region_stick_roll_plus},
     {nullptr, &rolling_limit::full::region_slide_plus_roll_minus, &rolling_limit::full::region_slide_minus_roll_minus, &rolling_limit::full::region_stick_roll_minus}},
    {{nullptr, &rolling_limit::full::integrand_slide_plus_roll_plus, &rolling_limit::full::integrand_slide_minus_roll_plus, &rolling_limit::full::integrand_stick_roll_plus},
     {nullptr, &rolling_limit::full::integrand_slide_plus_roll_minus, &rolling_limit::full::integrand_slide_minus_roll_minus, &rolling_limit::full::integrand_stick_roll_minus}},
    {{nullptr, &rolling_limit::full::contact_slide_plus_roll_plus, &rolling_limit::full::contact_slide_minus_roll_plus, &rolling_limit::full::contact_stick_roll_plus},
     {nullptr, &rolling_limit::full::contact_slide_plus_roll_minus, &rolling_limit::full::contact_slide_minus_roll_minus, &rolling_limit::full::contact_stick_roll_minus}},
    &rolling_limit::full::kappa0_stick_factor};

inline constexpr ::gt::LawKernels kLaws[] = {
    {"paper", "Gardiner & Tordesillas (2004) (3.1)-(3.5): cohesionless contact, Coulomb friction", &paper::full::boundary_functions,
     {nullptr, &paper::full::region_slide_plus, &paper::full::region_slide_minus, &paper::full::region_stick},
     {nullptr, &paper::full::integrand_slide_plus, &paper::full::integrand_slide_minus, &paper::full::integrand_stick},
     {nullptr, &paper::full::contact_slide_plus, &paper::full::contact_slide_minus, &paper::full::contact_stick},
     {nullptr, &paper::kappa0_chi0::region_slide_plus, &paper::kappa0_chi0::region_slide_minus, &paper::kappa0_chi0::region_stick},
     nullptr,
     {nullptr, nullptr, nullptr, nullptr},
     "closed form"},
    {"cohesive", "cohesive contact: tension up to f_c, Coulomb capacity mu*(f_c - f_n)", &cohesive::full::boundary_functions,
     {nullptr, &cohesive::full::region_slide_plus, &cohesive::full::region_slide_minus, &cohesive::full::region_stick},
     {nullptr, &cohesive::full::integrand_slide_plus, &cohesive::full::integrand_slide_minus, &cohesive::full::integrand_stick},
     {nullptr, &cohesive::full::contact_slide_plus, &cohesive::full::contact_slide_minus, &cohesive::full::contact_stick},
     {nullptr, &cohesive::kappa0_chi0::region_slide_plus, &cohesive::kappa0_chi0::region_slide_minus, &cohesive::kappa0_chi0::region_stick},
     nullptr,
     {nullptr, nullptr, nullptr, nullptr},
     "closed form"},
    {"rolling_limit", "the paper's law with the rolling moment capped at eta_r*R*|f_n| (LAWS.md 1)", &rolling_limit::full::boundary_functions,
     {nullptr, &rolling_limit::full::region_slide_plus, &rolling_limit::full::region_slide_minus, &rolling_limit::full::region_stick},
     {nullptr, &rolling_limit::full::integrand_slide_plus, &rolling_limit::full::integrand_slide_minus, &rolling_limit::full::integrand_stick},
     {nullptr, &rolling_limit::full::contact_slide_plus, &rolling_limit::full::contact_slide_minus, &rolling_limit::full::contact_stick},
     {nullptr, &rolling_limit::kappa0_chi0::region_slide_plus, &rolling_limit::kappa0_chi0::region_slide_minus, &rolling_limit::kappa0_chi0::region_stick},
     &kRolling_rolling_limit,
     {nullptr, nullptr, nullptr, nullptr},
     "closed form"},
    {"hertz_mindlin", "Hertz normal force, Mindlin tangential stiffness (secant), Coulomb friction (LAWS.md 2)", &hertz_mindlin::full::boundary_functions,
     {nullptr, nullptr, nullptr, nullptr},
     {nullptr, &hertz_mindlin::full::integrand_slide_plus, &hertz_mindlin::full::integrand_slide_minus, &hertz_mindlin::full::integrand_stick},
     {nullptr, &hertz_mindlin::full::contact_slide_plus, &hertz_mindlin::full::contact_slide_minus, &hertz_mindlin::full::contact_stick},
     {nullptr, nullptr, nullptr, nullptr},
     nullptr,
     {nullptr, &hertz_mindlin::full::quadrature_slide_plus, &hertz_mindlin::full::quadrature_slide_minus, &hertz_mindlin::full::quadrature_stick},
     "quadrature: integrands contain delta^(3/2), delta^(1/2)"},
};

// Per law set (same order as kLaws): the kernels for a region covering the whole period
// (mean_<mode>, only B[0] read), of the general and the kappa = 0, chi = 0 variant.
struct MeanKernels {
  ::gt::RegionFn full[4];
  ::gt::RegionFn kappa0_chi0[4];
};
inline constexpr MeanKernels kMeanKernels[] = {
    {{nullptr, &paper::full::mean_slide_plus, &paper::full::mean_slide_minus, &paper::full::mean_stick},
     {nullptr, &paper::kappa0_chi0::mean_slide_plus, &paper::kappa0_chi0::mean_slide_minus, &paper::kappa0_chi0::mean_stick}},
    {{nullptr, &cohesive::full::mean_slide_plus, &cohesive::full::mean_slide_minus, &cohesive::full::mean_stick},
     {nullptr, &cohesive::kappa0_chi0::mean_slide_plus, &cohesive::kappa0_chi0::mean_slide_minus, &cohesive::kappa0_chi0::mean_stick}},
    {{nullptr, &rolling_limit::full::mean_slide_plus, &rolling_limit::full::mean_slide_minus, &rolling_limit::full::mean_stick},
     {nullptr, &rolling_limit::kappa0_chi0::mean_slide_plus, &rolling_limit::kappa0_chi0::mean_slide_minus, &rolling_limit::kappa0_chi0::mean_stick}},
    {{nullptr, nullptr, nullptr, nullptr}, {nullptr, nullptr, nullptr, nullptr}},  // hertz_mindlin: quadrature
};

}  // namespace gt::generated
