// The one builder of M0 (SHEARBAND.md §4), see band_m0.hpp; the rows are derived in
// bifurcation.cpp's header comment.
#include "runtime/analysis/band_m0.hpp"

#include <cmath>

namespace gt {

BandFrame::BandFrame(double theta_B) : theta(theta_B) {
  const double c = std::cos(theta_B), s = std::sin(theta_B);
  const double e[2][2] = {{c, s}, {-s, c}};  // x̂, ŷ: band_rotation(θ_B)
  constexpr int pairs[4][2] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};  // xy, yy, yx, xx
  for (int m = 0; m < 4; ++m)
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) w[m][2 * a + b] = e[pairs[m][0]][a] * e[pairs[m][1]][b];
}

BandInput band_input(const Response& s, const Tangent& J) {
  BandInput d;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) d.C[i][j] = J[i][j];
    d.sig[i] = s[i];
  }
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) d.F[2 * a + c] = J[4 + a][4 + c];
  return d;
}

BandM0 band_m0(const BandInput& in, const BandFrame& f, Spin spin) {
  enum { xy = 0, yy = 1, yx = 2, xx = 3 };
  double S[3][4];  // S[ij][cd] = w[ij]·C[·][cd]
  for (int m = 0; m < 3; ++m)
    for (int k = 0; k < 4; ++k)
      S[m][k] = f.w[m][0] * in.C[0][k] + f.w[m][1] * in.C[1][k] + f.w[m][2] * in.C[2][k] + f.w[m][3] * in.C[3][k];
  double Cp[3][3];  // Cp[ij][kl] = C'_ijkl
  for (int m = 0; m < 3; ++m)
    for (int n = 0; n < 3; ++n)
      Cp[m][n] = f.w[n][0] * S[m][0] + f.w[n][1] * S[m][1] + f.w[n][2] * S[m][2] + f.w[n][3] * S[m][3];
  auto dot4 = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; };
  const double sxx = dot4(f.w[xx], in.sig), syy = dot4(f.w[yy], in.sig);
  const double sxy = dot4(f.w[xy], in.sig), syx = dot4(f.w[yx], in.sig);
  BandM0 r;
  r.Fyy = dot4(f.w[yy], in.F);
  // Ω_xy = ω1 X + ω3 W (bifurcation.hpp, Spin).
  const double w1 = spin == Spin::continuum ? 0.5 : 0.0;
  const double w3 = spin == Spin::continuum ? 0.0 : -1.0;
  const double dsig = syy - sxx, ssum = sxy + syx;  // σ'_yy − σ'_xx (E1), σ'_xy + σ'_yx (E2)
  double(&M)[3][3] = r.M0;
  // (E1) σ°_xy + Ω_xy(σ_yy − σ_xx) = 0
  M[0][0] = Cp[xy][xy] + w1 * dsig;
  M[0][1] = Cp[xy][yy];
  M[0][2] = Cp[xy][xy] - Cp[xy][yx] + w3 * dsig;
  // (E2) σ°_yy − Ω_xy(σ_xy + σ_yx) = 0
  M[1][0] = Cp[yy][xy] - w1 * ssum;
  M[1][1] = Cp[yy][yy];
  M[1][2] = Cp[yy][xy] - Cp[yy][yx] - w3 * ssum;
  // (E3) σ°_yx − σ°_xy (the μ° part is in M1 and F'_yy)
  M[2][0] = Cp[yx][xy] - Cp[xy][xy];
  M[2][1] = Cp[yx][yy] - Cp[xy][yy];
  M[2][2] = (Cp[yx][xy] - Cp[xy][xy]) - (Cp[yx][yx] - Cp[xy][yx]);
  r.detA = M[0][0] * M[1][1] - M[0][1] * M[1][0];
  r.detM0 = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
            M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  return r;
}

}  // namespace gt
