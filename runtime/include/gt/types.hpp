// The vocabulary of the model's API: states, responses, tangents, contact modes and regions,
// and the status of one evaluation (also the numbers of the C ABI, gt/material.h).
#pragma once
#include <array>

namespace gt {

// q = (ε11, ε12, ε21, ε22, κ1, κ2), s = (σ11, σ12, σ21, σ22, μ1, μ2).
using State = std::array<double, 6>;
using Response = std::array<double, 6>;
using Tangent = std::array<std::array<double, 6>, 6>;  // J[i][j] = ∂s_i/∂q_j

enum class Mode { none = 0, slide_plus = 1, slide_minus = 2, stick = 3 };
const char* mode_name(Mode m);  // "none", "slide+", "slide-", "stick"

struct Region {
  double from;  // rad, in [0, 2π)
  double to;    // rad, from < to <= from + 2π (a region may straddle θ = 0)
  Mode mode;
};

// The outcome of one evaluation. The numbers are part of the C ABI (gt/material.h): append
// new codes, never renumber.
enum class Status : int {
  ok = 0,
  non_finite_input = 1,         // a component of q is NaN or ±inf
  void_ratio_out_of_range = 2,  // ν of (3.25) outside [nu_min(), nu_max()], where (3.23) holds
  response_overflow = 3,        // s, J or a boundary function is not finite in double
  iteration_limit = 4,          // the root finder's bounded list of split points overflowed
                                // (a root may be lost; no input known to reach it)
  invalid_argument = 5,         // a null pointer where one is required, or a bad count/stride
  region_capacity = 6,          // more regions than the caller's RegionBuffer holds
};
inline constexpr int kStatusCount = 7;
const char* status_name(Status s) noexcept;     // "ok", "non_finite_input", ... (the enumerator)
const char* status_message(Status s) noexcept;  // one sentence, for a log line

// One contact law's generated kernels, opaque: only the runtime defines and hands them out (a
// Model holds the one its law names).
struct LawHandle;

}  // namespace gt
