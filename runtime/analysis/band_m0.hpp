// The matrix M0 of the bifurcation condition (SHEARBAND.md §4) at one band inclination, with
// det M0, det A and F'_yy: the one builder of band_tangent (bifurcation.cpp) and of the onset
// search's scan over the homogeneous path (onset.cpp), so that both give the same numbers bit
// for bit (the sign of β² near det M0 = 0 is then the same wherever it is asked).
//
// Only the nine band-axis entries C'_ijkl with ij, kl ∈ {xy, yy, yx} and σ', F'_yy enter M0;
// they are formed by a direct contraction of the global C, σ, F with the rotation weights of
// x̂, ŷ (about a hundred multiply-adds, instead of the full rotation of the tangent).
#pragma once
#include "runtime/analysis/bifurcation.hpp"

namespace gt {

// The rotation weights of one inclination: w[m][2a+b] = e_i[a] e_j[b] for the index pairs
// m = (i, j) = xy, yy, yx, xx, with e_x = x̂ = (cos θ_B, sin θ_B), e_y = ŷ = (−sin θ_B, cos θ_B)
// (§3, the rows of band_rotation), so that T'_ij = w[ij]·T for a 2-tensor and
// C'_ijkl = w[ij]·C·w[kl].
struct BandFrame {
  double theta;  // θ_B (rad)
  double w[4][4];
  explicit BandFrame(double theta_B);
};

// The inclination-independent inputs of M0 at one state (global axes).
struct BandInput {
  double C[4][4];  // C_abcd = J[2a+b][2c+d] = ∂σ_ab/∂ε_cd
  double sig[4];   // σ_ab = s[2a+b]
  double F[4];     // F_ac = J[4+a][4+c] at [2a+c]
};
BandInput band_input(const Response& s, const Tangent& J);

struct BandM0 {
  double M0[3][3];  // rows (E1), (E2), (E3), columns X, Y, W (bifurcation.hpp)
  double detM0;     // cofactor expansion along the first row
  double detA;      // A = upper-left 2×2 block of M0
  double Fyy;       // F'_yy
};
BandM0 band_m0(const BandInput& in, const BandFrame& frame, Spin spin);

}  // namespace gt
