// The compensated response near total loss of contact (issue 10, item 4). Where every contact
// force is small, f_n = f_initial + k_n Δu_n is a difference of nearly equal numbers, and each
// term of the region integrals is ~|f_initial| while their sum is ~|f_n|: double leaves a
// relative error ~eps |f_initial| / |f_n| (1e-4 at |f_n| = 1e-12 |f_initial|). There the
// response is recomputed in double-double: h_c's coefficients (generated, templated), the roots
// of the boundary functions polished on them, the harmonic basis, the region kernels and
// (for the tangent) the Leibniz terms.
// Internal to runtime/core (point.cpp).
#pragma once
#include "gt/contact_params.hpp"
#include "runtime/core/law_kernels.hpp"
#include "runtime/core/regions.hpp"

namespace gt::core {

// The switch of the compensated path, per thread, on by default: bench_kernels and
// gt_verify_sweep turn it off to measure the double path side by side with it. Read only
// where needs_compensation holds (a thread-local access is not free).
inline thread_local bool g_compensation = true;

// The ratio below which the compensated path is taken: the largest contact force (a bound)
// against the magnitude of the terms making h_c. At the threshold double errs by about
// eps / kCompensationRatio ≈ 7e-15 of the response (the contact family of study_hard_cases:
// error ≈ 0.7 eps / ratio), so below 1e-13 with a margin of ten.
inline constexpr double kCompensationRatio = 1.0 / 32.0;

// Whether every contact force h_c < 0 is below kCompensationRatio of the scale |f_initial| +
// Σ|harmonics of h_c|. The bound on the force: −min h_c <= −c0 + |(c1, c2)| + |(c3, c4)|.
// False when there is no contact at all (nothing to integrate) or h is not finite.
inline bool needs_compensation(const TrigPoly2& hc, const ContactParams& cp) {
  const double r1 = std::sqrt(hc[1] * hc[1] + hc[2] * hc[2]), r2 = std::sqrt(hc[3] * hc[3] + hc[4] * hc[4]);
  const double force = -hc[0] + r1 + r2;
  const double scale = std::abs(cp.f_initial) + std::abs(hc[0]) + r1 + r2;
  return force > 0 && force < kCompensationRatio * scale;
}

// The region integrals summed over the modes (s before the prefactor P and, for the κ = 0
// variant on [0, π), before the doubling), computed in double-double and rounded: raw[6]; with
// rawJ, their q-derivatives (the same form), and with leibniz, the Leibniz terms of the moving
// boundaries (point.cpp's, the κ = 0 symmetry applied, before P). cuts[0, nc) are the roots of
// the boundary functions, cut_owner[i] the function each is a root of, in any order. False
// when the law set has no compensated kernels (kernels given explicitly, not from the
// registry) or double-double overflowed (raw, rawJ untouched then; when only the q-derivatives
// overflowed, raw written and rawJ, leibniz untouched; when only the Leibniz terms overflowed,
// raw and rawJ written and leibniz untouched).
// With a rolling limit (G, rr: its g functions and their roots, rolling.hpp; never with the κ = 0
// variant) the regions are the product ones, cut at the roots of the g functions too, each
// polished on g in double-double, and the rolling modes' compensated kernels are used.
struct RollingData;
struct RollingRoots;
bool compensated_response(const LawKernels* law, const ContactParams& cp, const double* q, const BoundaryData& B,
                          bool reduced, const double* cuts, const int* cut_owner, int nc, double* raw, double* rawJ,
                          double* leibniz, const RollingData* G = nullptr, const RollingRoots* rr = nullptr);

}  // namespace gt::core
