// ------------------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.
// Generator: gt_generator (generator/main.cpp), from the contact laws in generator/laws.cpp.
// Regenerate: cmake --build --preset release --target regenerate
// Harmonic basis of the region integrals, sum-to-product form.
// ------------------------------------------------------------------------------------
#pragma once
#include <cmath>

namespace gt::generated {

inline constexpr int kHarmonics = 6;
inline constexpr int kBasisSize = 13;

// B[0] = y - x, B[k] = ∫_x^y cos kθ dθ = (2/k) sin(k h) cos(k m),
// B[6+k] = ∫_x^y sin kθ dθ = (2/k) sin(k h) sin(k m), h = (y-x)/2, m = (x+y)/2.
// No difference of nearly equal sines is ever formed: relative accuracy is kept for
// regions of any width. sin, cos of h and m are computed once; multiples of the angle by
// the angle-addition recurrence (a rotation, so errors grow only linearly in k).
// With sin m and cos m of the midpoint m = (x+y)/2 given (std::sin(m), std::cos(m), e.g.
// shared with an evaluation at the midpoint).
inline void harmonic_basis(double x, double y, double sin_m, double cos_m, double* B) {
  // inputs
  const double h = 0.5 * (y - x);
  // intermediate terms
  double sh[7], ch[7], sm[7], cm[7];
  sh[1] = std::sin(h); ch[1] = std::cos(h); sm[1] = sin_m; cm[1] = cos_m;
  for (int k = 1; k < 6; ++k) {
    sh[k + 1] = sh[k] * ch[1] + ch[k] * sh[1];
    ch[k + 1] = ch[k] * ch[1] - sh[k] * sh[1];
    sm[k + 1] = sm[k] * cm[1] + cm[k] * sm[1];
    cm[k + 1] = cm[k] * cm[1] - sm[k] * sm[1];
  }
  // outputs
  B[0] = y - x;
  for (int k = 1; k <= 6; ++k) {
    const double w = (2.0 / k) * sh[k];
    B[k] = w * cm[k];
    B[6 + k] = w * sm[k];
  }
}

inline void harmonic_basis(double x, double y, double* B) {
  const double m = 0.5 * (x + y);
  harmonic_basis(x, y, std::sin(m), std::cos(m), B);
}

// Point basis: B[0] = 1, B[k] = cos kθ, B[6+k] = sin kθ; with it a region kernel
// returns the integrand at θ instead of its integral.
inline void point_basis_cs(double c1, double s1, double* B) {  // c1 = cos θ, s1 = sin θ
  // outputs
  B[0] = 1.0;
  B[1] = c1;
  B[7] = s1;
  for (int k = 1; k < 6; ++k) {
    B[k + 1] = B[k] * c1 - B[6 + k] * s1;
    B[7 + k] = B[6 + k] * c1 + B[k] * s1;
  }
}

inline void point_basis(double theta, double* B) { point_basis_cs(std::cos(theta), std::sin(theta), B); }

}  // namespace gt::generated
