// Comparison of the generated double kernels (runtime) with the multiprecision reference
// (verification/), in the error measures of the kernels issue:
//   ‖Δσ‖ ≤ tol ‖σ‖,  ‖Δμ‖ ≤ tol (‖μ‖ + R‖σ‖)   (μ vanishes at κ = 0, so its scale is Rσ)
// and, for the tangent, each block against its natural scale (C; R·C for D and E; R²·C for F).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "runtime/methods/evaluate_method.hpp"
#include "gt/model.hpp"
#include "gt_reference.hpp"

namespace gt::test {

inline ref::Params to_ref(const ModelParams& p) { return to_reference_params(p); }

inline double norm(const double* v, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += v[i] * v[i];
  return std::sqrt(s);
}

struct ResponseError {
  double sigma_rel, mu_rel;  // ‖Δσ‖/‖σ‖ and ‖Δμ‖/(‖μ‖ + R‖σ‖) (0 when both sides are 0)
};

inline ResponseError response_error(const Response& got, const std::array<double, 6>& ref, double R) {
  double ds[4], dm[2];
  for (int i = 0; i < 4; ++i) ds[i] = got[i] - ref[i];
  for (int i = 0; i < 2; ++i) dm[i] = got[4 + i] - ref[4 + i];
  const double ns = norm(ref.data(), 4), nm = norm(ref.data() + 4, 2);
  auto rel = [](double err, double scale) { return err == 0 ? 0.0 : (scale > 0 ? err / scale : INFINITY); };
  return {rel(norm(ds, 4), ns), rel(norm(dm, 2), nm + R * ns)};
}

// Largest block error of J, each block relative to its own scale:
//   C: ‖C‖;  D, E: ‖·‖ + R‖C‖;  F: ‖F‖ + R²‖C‖  (Frobenius norms of the reference).
inline double tangent_error(const Tangent& got, const std::array<std::array<double, 6>, 6>& ref, double R) {
  auto block = [&](int i0, int i1, int j0, int j1, bool diff) {
    double s = 0;
    for (int i = i0; i < i1; ++i)
      for (int j = j0; j < j1; ++j) {
        const double v = diff ? got[i][j] - ref[i][j] : ref[i][j];
        s += v * v;
      }
    return std::sqrt(s);
  };
  const double C = block(0, 4, 0, 4, false);
  const double scales[4] = {C, block(0, 4, 4, 6, false) + R * C, block(4, 6, 0, 4, false) + R * C,
                            block(4, 6, 4, 6, false) + R * R * C};
  const double errs[4] = {block(0, 4, 0, 4, true), block(0, 4, 4, 6, true), block(4, 6, 0, 4, true),
                          block(4, 6, 4, 6, true)};
  double worst = 0;
  for (int b = 0; b < 4; ++b)
    worst = std::max(worst, errs[b] == 0 ? 0.0 : (scales[b] > 0 ? errs[b] / scales[b] : INFINITY));
  return worst;
}

// max_ij |ΔJ_ij| / (c R^[i≥4] R^[j≥4]), c = block_scale of the reference: the measure of the
// kernels issue (J to 1e-10 of the block scale).
inline double tangent_rel(const Tangent& got, const std::array<std::array<double, 6>, 6>& ref, double R) {
  Tangent r{};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) r[i][j] = ref[i][j];
  const double c = block_scale(r, R);
  double worst = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      worst = std::max(worst, std::abs(got[i][j] - ref[i][j]) / (c * (i >= 4 ? R : 1.0) * (j >= 4 ? R : 1.0)));
  return worst;
}

// Prints max and 99th percentile, in units of double's ε = 2^-52 of the scale.
inline void print_distribution(const std::string& what, std::vector<double> rel) {
  if (rel.empty()) return;
  std::sort(rel.begin(), rel.end());
  const double eps = 0x1p-52;
  const double p99 = rel[static_cast<size_t>(0.99 * (rel.size() - 1))];
  std::printf("%-48s n = %6zu   max %8.2f ulp   p99 %8.2f ulp   median %6.2f ulp\n", what.c_str(), rel.size(),
              rel.back() / eps, p99 / eps, rel[rel.size() / 2] / eps);
}

}  // namespace gt::test
