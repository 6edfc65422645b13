// The interface between the runtime and one generated law set (generated/registry.hpp).
#pragma once
#include <string>
#include <string_view>

#include "gt/contact_params.hpp"

namespace gt {

// h: 3 boundary functions × 5 harmonic coefficients; dh_dq: their q-derivatives (may be null:
// values only, cheaper).
using BoundaryFn = void (*)(const ContactParams&, const double* q, double* h, double* dh_dq);
// s[6] and ds_dq[36] of one mode over the region whose harmonic basis is B (ds_dq may be null:
// s only).
using RegionFn = void (*)(const ContactParams&, const double* q, const double* B, double* s,
                          double* ds_dq);
// The integrand w[6] of one mode at the direction (c, s) = (cos θ, sin θ).
using IntegrandFn = void (*)(const ContactParams&, const double* q, double c, double s, double* w);
// The contact of one mode at angle θ: out = (Δu_n, Δu_t, Δω, f_n, f_t, M).
using ContactFn = void (*)(const ContactParams&, const double* q, double theta, double* out);

// A second yield condition (LAWS.md §1, the rolling limit), whose modes multiply the
// tangential ones: its boundary functions g (5 coefficients each, as BoundaryFn), the pair a
// tangential mode m uses (g[pair[m]] = g_+, g[pair[m] + 1] = g_-; in contact roll_plus ⇔ g_+ ≥ 0,
// roll_minus ⇔ g_- ≤ 0, else roll_stick) and the kernels of the rolling modes, [roll − 1][m].
// kappa0_stick writes F: where F > 0 every contact roll-sticks at κ = 0 (g_± = ±F h_c there).
struct RollingKernels {
  BoundaryFn boundary;
  int functions;
  int pair[4];
  RegionFn region[2][4];
  IntegrandFn integrand[2][4];
  ContactFn contact[2][4];
  void (*kappa0_stick)(const ContactParams&, double* F);
};
inline constexpr int kMaxRollingFunctions = 4;
// The quadrature path's kernel of one mode (a law without closed forms): acc[i] += Σ_k wt[k]
// w_i(θ_k) and dacc[6i+j] += Σ_k wt[k] ∂w_i/∂q_j(θ_k), (cos θ_k, sin θ_k) = (cos_t[k], sin_t[k]);
// dacc may be null (values only).
using QuadratureFn = void (*)(const ContactParams&, const double* q, int n, const double* cos_t, const double* sin_t,
                              const double* wt, double* acc, double* dacc);

// One generated law set. The installed headers name it only as the opaque LawHandle
// (gt/types.hpp); the runtime calls it LawKernels.
struct LawHandle {
  const char* name;
  const char* description;
  BoundaryFn boundary;
  RegionFn region[4];  // indexed by Mode; [0] (no contact) is null. With `rolling`: roll_stick
  IntegrandFn integrand[4];
  ContactFn contact[4];
  RegionFn region_kappa0_chi0[4];  // κ = 0, χ = 0 variant over half the circle
  const RollingKernels* rolling;   // null: one yield condition
  // Non-null iff the region integrals have no closed form (then region, region_kappa0_chi0 are
  // null and runtime/core/quadrature_path.hpp integrates with these).
  QuadratureFn quadrature[4];
  const char* path;  // "closed form" or "quadrature: <why>", as the generator decided
  bool uses_quadrature() const { return quadrature[1] != nullptr; }
};
using LawKernels = LawHandle;

// The generated law set of that name; throws std::invalid_argument listing the known ones.
const LawKernels& find_law(const std::string& name);

}  // namespace gt
