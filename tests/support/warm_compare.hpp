// One state evaluated warm (from a workspace) and cold: the comparison of the warm-start tests
// (test_material.cpp for the paper's law, test_laws_material.cpp for the laws of LAWS.md).
//  - the same regions (count, modes and rolling modes), boundaries within 128 eps rad: each side
//    is a root of the same h polished in double, accurate to ~4 eps Σ|c| / |h'|
//    (trig_roots.hpp), and the warm path certifies only roots with |h'| >= Σ|c|/16;
//  - s: both sides' boundaries are correct to rounding but need not be the same double. A
//    boundary moved by δ moves s by (w_L − w_R)(θ_b) δ (Leibniz): Σ_b |w_L − w_R|_i |Δθ_b| (the
//    integrands from ModelInternals::pointwise, Δθ_b measured); and the closed-form kernels round
//    differently for inputs an ulp apart, their own rounding error reaching 3.8e-14 ≈ 170 eps
//    of the scale (verification/PERFORMANCE.md, σ max against the 113-bit reference): 64 eps of
//    the scale (max |σ|; max |μ| + R max |σ| for μ) on top, below that documented level.
//    (The brief's target is 4 ulp; the tests WARN the largest difference met.)
//  - J: 64 eps of its block scale, widened by the factor of s's bound over its 64 eps (the
//    boundary terms of J scale with the same jumps).
#pragma once
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "gt/model.hpp"
#include "runtime/core/model_internals.hpp"

namespace gt::test {

struct WarmColdDiff {
  double s_ulps = 0, J_ulps = 0, theta = 0;  // largest differences: in eps of the scale, rad
};

// w*: the warm evaluation, c*: the cold one, at q (J null: no tangent compared).
inline WarmColdDiff check_warm_against_cold(const gt::Model& m, const gt::State& q, const double* ws,
                                            const double* wJ, const std::vector<gt::Region>& wr, const double* cs,
                                            const double* cJ, const std::vector<gt::Region>& cr) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  WarmColdDiff d;
  const double R = m.params().R;
  REQUIRE(wr.size() == cr.size());
  const gt::Pointwise pw = gt::ModelInternals::pointwise(m, q);
  double jump_bound[6] = {0};
  const size_t nr = cr.size();
  for (size_t k = 0; k < nr; ++k) {
    CHECK(wr[k].mode == cr[k].mode);
    CHECK(wr[k].roll == cr[k].roll);
    CHECK(std::abs(wr[k].from - cr[k].from) <= 128 * kEps);
    CHECK(std::abs(wr[k].to - cr[k].to) <= 128 * kEps);
    const double dt = std::abs(wr[k].to - cr[k].to);
    d.theta = std::max({d.theta, std::abs(wr[k].from - cr[k].from), dt});
    if (nr > 1) {  // the boundary at the end of region k
      const gt::Region& next = cr[(k + 1) % nr];
      double wl[6], wrr[6];
      pw.integrand(cr[k].to, cr[k].mode, wl, cr[k].roll);
      pw.integrand(cr[k].to, next.mode, wrr, next.roll);
      for (int i = 0; i < 6; ++i) jump_bound[i] += std::abs(wl[i] - wrr[i]) * dt * (1 + 1e-6);
    }
  }
  double smax = 0, mmax = 0, widen = 1;
  for (int i = 0; i < 4; ++i) smax = std::max(smax, std::abs(cs[i]));
  for (int i = 4; i < 6; ++i) mmax = std::max(mmax, std::abs(cs[i]));
  for (int i = 0; i < 6; ++i) {
    const double scale = i < 4 ? smax : mmax + R * smax;
    const double tol = jump_bound[i] + 64 * kEps * scale;
    CHECK(std::abs(ws[i] - cs[i]) <= tol);
    if (scale > 0) {
      d.s_ulps = std::max(d.s_ulps, std::abs(ws[i] - cs[i]) / (kEps * scale));
      widen = std::max(widen, tol / (64 * kEps * scale));
    }
  }
  if (wJ && cJ) {
    gt::Tangent J;
    for (int i = 0; i < 36; ++i) J[i / 6][i % 6] = cJ[i];
    const double C = gt::block_scale(J, R);
    for (int i = 0; i < 36; ++i) {
      const double scale = C * (i / 6 >= 4 ? R : 1.0) * (i % 6 >= 4 ? R : 1.0);
      CHECK(std::abs(wJ[i] - cJ[i]) <= 64 * kEps * scale * widen);
      if (scale > 0) d.J_ulps = std::max(d.J_ulps, std::abs(wJ[i] - cJ[i]) / (kEps * scale));
    }
  }
  return d;
}

}  // namespace gt::test
