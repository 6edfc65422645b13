// ------------------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.
// Generator: gt_generator (generator/main.cpp), from the contact laws in generator/laws.cpp.
// Regenerate: cmake --build --preset release --target regenerate
// The compensated (double-double) kernels of every law set, in kLaws' order.
// ------------------------------------------------------------------------------------
#pragma once
#include <iterator>

#include "registry.hpp"
#include "runtime/core/double_double.hpp"

namespace gt::generated {

using CompensatedBoundaryFn = void (*)(const ::gt::ContactParams&, const double* q, ::gt::dd::DD* h,
                                       ::gt::dd::DD* dh_dq);
using CompensatedRegionFn = void (*)(const ::gt::ContactParams&, const double* q, const ::gt::dd::DD* B,
                                     ::gt::dd::DD* s, ::gt::dd::DD* ds_dq);
struct CompensatedKernels {
  CompensatedBoundaryFn boundary;
  CompensatedRegionFn full[4];         // indexed by Mode; [0] (no contact) is null
  CompensatedRegionFn kappa0_chi0[4];
  // A law with a rolling limit (null otherwise): its g functions, and its rolling modes'
  // region kernels [roll - 1][mode] (full variant).
  CompensatedBoundaryFn rolling_boundary;
  CompensatedRegionFn roll[2][4];
};
inline constexpr CompensatedKernels kCompensatedKernels[] = {
    {&paper::full::compensated_boundary_functions<::gt::dd::DD>,
     {nullptr, &paper::full::compensated_region_slide_plus<::gt::dd::DD>, &paper::full::compensated_region_slide_minus<::gt::dd::DD>,
      &paper::full::compensated_region_stick<::gt::dd::DD>},
     {nullptr, &paper::kappa0_chi0::compensated_region_slide_plus<::gt::dd::DD>, &paper::kappa0_chi0::compensated_region_slide_minus<::gt::dd::DD>,
      &paper::kappa0_chi0::compensated_region_stick<::gt::dd::DD>},
     nullptr, {{nullptr, nullptr, nullptr, nullptr}, {nullptr, nullptr, nullptr, nullptr}}},
    {&cohesive::full::compensated_boundary_functions<::gt::dd::DD>,
     {nullptr, &cohesive::full::compensated_region_slide_plus<::gt::dd::DD>, &cohesive::full::compensated_region_slide_minus<::gt::dd::DD>,
      &cohesive::full::compensated_region_stick<::gt::dd::DD>},
     {nullptr, &cohesive::kappa0_chi0::compensated_region_slide_plus<::gt::dd::DD>, &cohesive::kappa0_chi0::compensated_region_slide_minus<::gt::dd::DD>,
      &cohesive::kappa0_chi0::compensated_region_stick<::gt::dd::DD>},
     nullptr, {{nullptr, nullptr, nullptr, nullptr}, {nullptr, nullptr, nullptr, nullptr}}},
    {&rolling_limit::full::compensated_boundary_functions<::gt::dd::DD>,
     {nullptr, &rolling_limit::full::compensated_region_slide_plus<::gt::dd::DD>, &rolling_limit::full::compensated_region_slide_minus<::gt::dd::DD>,
      &rolling_limit::full::compensated_region_stick<::gt::dd::DD>},
     {nullptr, &rolling_limit::kappa0_chi0::compensated_region_slide_plus<::gt::dd::DD>, &rolling_limit::kappa0_chi0::compensated_region_slide_minus<::gt::dd::DD>,
      &rolling_limit::kappa0_chi0::compensated_region_stick<::gt::dd::DD>},
     &rolling_limit::full::compensated_rolling_boundary_functions<::gt::dd::DD>,
     {{nullptr, &rolling_limit::full::compensated_region_slide_plus_roll_plus<::gt::dd::DD>, &rolling_limit::full::compensated_region_slide_minus_roll_plus<::gt::dd::DD>, &rolling_limit::full::compensated_region_stick_roll_plus<::gt::dd::DD>},
      {nullptr, &rolling_limit::full::compensated_region_slide_plus_roll_minus<::gt::dd::DD>, &rolling_limit::full::compensated_region_slide_minus_roll_minus<::gt::dd::DD>, &rolling_limit::full::compensated_region_stick_roll_minus<::gt::dd::DD>}}},
    {nullptr, {nullptr, nullptr, nullptr, nullptr}, {nullptr, nullptr, nullptr, nullptr},
     nullptr, {{nullptr, nullptr, nullptr, nullptr}, {nullptr, nullptr, nullptr, nullptr}}},  // hertz_mindlin: quadrature
};
static_assert(std::size(kCompensatedKernels) == std::size(kLaws));

}  // namespace gt::generated
