// The rotation weights and the inputs of the M0 builder, see band_m0.hpp.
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

}  // namespace gt
