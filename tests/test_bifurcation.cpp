// Tests of the bifurcation analysis (runtime/analysis/bifurcation.hpp, SHEARBAND.md §2–§4).
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <complex>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "runtime/analysis/bifurcation.hpp"

using namespace gt;
using cplx = std::complex<double>;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double deg = kPi / 180.0;

double delta(int a, int b) { return a == b ? 1.0 : 0.0; }

// Isotropic linear-elastic Cosserat tangent (§ task): C_abcd = λ δ_ab δ_cd + (G+Gc) δ_ac δ_bd
// + (G−Gc) δ_ad δ_bc, F = B δ, D = E = 0.
TangentParts iso_parts(double lambda, double G, double Gc, double B) {
  TangentParts p;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      p.F[a][b] = B * delta(a, b);
      for (int c = 0; c < 2; ++c)
        for (int d = 0; d < 2; ++d)
          p.C[a][b][c][d] = lambda * delta(a, b) * delta(c, d) +
                            (G + Gc) * delta(a, c) * delta(b, d) +
                            (G - Gc) * delta(a, d) * delta(b, c);
    }
  return p;
}

Response pressure(double p) { return Response{-p, 0.0, 0.0, -p, 0.0, 0.0}; }

struct Rng {
  std::mt19937 gen{20240611u};  // fixed seed: deterministic tests
  double operator()(double lo = -1.0, double hi = 1.0) {
    return std::uniform_real_distribution<double>(lo, hi)(gen);
  }
};

// A random tangent: C O(10) with a positive "diagonal" so that F'_yy det A is not tiny, F
// positive definite, D and E of size `coupling` (0: decoupled).
TangentParts random_parts(Rng& rng, double coupling) {
  TangentParts p;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      for (int c = 0; c < 2; ++c) {
        for (int d = 0; d < 2; ++d) p.C[a][b][c][d] = 3.0 * rng();
        p.D[a][b][c] = coupling * rng();
        p.E[a][b][c] = coupling * rng();
      }
      p.C[a][b][a][b] += 10.0;
    }
  const double f = rng(0.0, 0.3);
  p.F = T2{Vec2{1.0 + rng(0.0, 1.0), f}, Vec2{f, 1.0 + rng(0.0, 1.0)}};
  return p;
}

Response random_stress(Rng& rng) {
  return Response{rng(-2.0, 0.0), 0.3 * rng(), 0.3 * rng(), rng(-2.0, 0.0), 0.1 * rng(), 0.1 * rng()};
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// Permanent of a 3×3 matrix with non-negative entries: the sum of the magnitudes of the six
// Leibniz terms, the natural scale of a determinant's rounding error.
double permanent(const Eigen::Matrix3d& m) {
  return m(0, 0) * (m(1, 1) * m(2, 2) + m(1, 2) * m(2, 1)) +
         m(0, 1) * (m(1, 0) * m(2, 2) + m(1, 2) * m(2, 0)) +
         m(0, 2) * (m(1, 0) * m(2, 1) + m(1, 1) * m(2, 0));
}

// Scale of det M(β): permanent of |M0| + |β||M1| + |β|²|F'_yy| e3e3ᵀ, which bounds both
// Σ_k |c_k| |β|^k (the polynomial's rounding scale) and perm|M(β)| (the LU determinant's).
double det_scale(const BandTangent& bt, cplx beta) {
  Eigen::Matrix3d S = bt.M0.cwiseAbs() + std::abs(beta) * bt.M1.cwiseAbs();
  S(2, 2) += std::norm(beta) * std::abs(bt.Fyy);
  return permanent(S);
}

// (E1)–(E3) evaluated directly from the band-axis tensors by generic contraction, for fields
// ∝ e^{iβy} with amplitudes v = (X, Y, W) of (v_x', v_y', w). (E1), (E2) are the brackets
// (after dividing d/dy = iβ out), (E3) is the full equation. Independent of the hand-written
// entries of M0 and M1 in bifurcation.cpp.
Eigen::Vector3cd equilibrium_residual(const BandTangent& bt, cplx beta, const Eigen::Vector3cd& v,
                                      Spin spin) {
  const cplx i(0.0, 1.0);
  const cplx Xa = v(0), Ya = v(1), Wa = v(2);
  cplx eps[2][2] = {{0.0, Xa + Wa}, {-Wa, Ya}};  // ε̇_xx, ε̇_xy; ε̇_yx, ε̇_yy  (§3)
  cplx kap[2] = {0.0, i * beta * Wa};            // κ̇_x, κ̇_y = w'
  const auto& r = bt.rotated;
  cplx sig[2][2] = {};
  cplx mu[2] = {};
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) {
        for (int d = 0; d < 2; ++d) sig[a][b] += r.C[a][b][c][d] * eps[c][d];
        sig[a][b] += r.D[a][b][c] * kap[c];
      }
    for (int c = 0; c < 2; ++c) {
      for (int d = 0; d < 2; ++d) mu[a] += r.E[a][c][d] * eps[c][d];
      mu[a] += r.F[a][c] * kap[c];
    }
  }
  const cplx Om = spin == Spin::continuum ? 0.5 * Xa : -Wa;  // Ω_xy
  const auto& s = bt.stress.sigma;
  Eigen::Vector3cd res;
  res(0) = sig[0][1] + Om * (s[1][1] - s[0][0]);         // (E1)
  res(1) = sig[1][1] - Om * (s[0][1] + s[1][0]);         // (E2)
  res(2) = i * beta * mu[1] + sig[1][0] - sig[0][1];     // (E3)
  return res;
}

// Global components from band components: T_ab = Q_ia Q_jb T'_ij, i.e. rotation by Q(−θ) = Qᵀ.
TangentParts to_global(const TangentParts& band, double theta) {
  return rotate(band, band_rotation(-theta));
}

}  // namespace

// ------------------------------------------------------------------ index maps, rotation

TEST_CASE("split/assemble follow the q and s index order of MODEL.md", "[bifurcation]") {
  Tangent J{};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) J[i][j] = 10.0 * i + j;
  const TangentParts p = split_tangent(J);
  CHECK(p.C[0][1][1][0] == J[1][2]);  // ∂σ12/∂ε21
  CHECK(p.C[1][0][1][1] == J[2][3]);  // ∂σ21/∂ε22
  CHECK(p.D[1][1][0] == J[3][4]);     // ∂σ22/∂κ1
  CHECK(p.E[1][0][1] == J[5][1]);     // ∂μ2/∂ε12
  CHECK(p.F[0][1] == J[4][5]);        // ∂μ1/∂κ2
  CHECK(assemble_tangent(p) == J);    // exact round trip (copies only)
  const Response s{1, 2, 3, 4, 5, 6};
  const StressParts sp = split_stress(s);
  CHECK(sp.sigma[0][1] == 2.0);
  CHECK(sp.sigma[1][0] == 3.0);
  CHECK(sp.mu[1] == 6.0);
  CHECK(assemble_stress(sp) == s);
}

TEST_CASE("band rotation: rows x̂, ŷ, isotropic tensors invariant, brute-force agreement",
          "[bifurcation]") {
  const double th = 0.3;
  const T2 Q = band_rotation(th);
  CHECK(Q[0][0] == std::cos(th));
  CHECK(Q[0][1] == std::sin(th));
  CHECK(Q[1][0] == -std::sin(th));
  CHECK(Q[1][1] == std::cos(th));

  // Isotropic C, F: every component is a sum of ≤ 16 products of O(1) terms of moduli ≤ 3,
  // so rounding stays below ~1e-14; 1e-13 absolute is a few-ulp margin.
  const TangentParts iso = iso_parts(2.0, 1.0, 0.5, 0.7);
  for (double t : {0.0, 0.1, 0.7, 1.3, 2.0, 3.0, 5.5}) {
    const TangentParts r = rotate(iso, band_rotation(t));
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        CHECK(r.F[a][b] == Approx(iso.F[a][b]).margin(1e-13));
        for (int c = 0; c < 2; ++c)
          for (int d = 0; d < 2; ++d)
            CHECK(r.C[a][b][c][d] == Approx(iso.C[a][b][c][d]).margin(1e-13));
      }
  }

  // rotate4 (index-by-index passes) against the direct 8-fold sum, and the inverse rotation.
  Rng rng;
  const TangentParts p = random_parts(rng, 1.0);
  const T4 r4 = rotate4(p.C, Q);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) {
          double sum = 0.0;
          for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b)
              for (int c = 0; c < 2; ++c)
                for (int d = 0; d < 2; ++d)
                  sum += Q[i][a] * Q[j][b] * Q[k][c] * Q[l][d] * p.C[a][b][c][d];
          // Same 16 products summed in a different order; entries ≤ 13: 1e-13 absolute.
          CHECK(r4[i][j][k][l] == Approx(sum).margin(1e-13));
        }
  const TangentParts back = to_global(rotate(p, Q), th);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) {
        CHECK(back.D[a][b][c] == Approx(p.D[a][b][c]).margin(1e-13));
        CHECK(back.E[a][b][c] == Approx(p.E[a][b][c]).margin(1e-13));
        for (int d = 0; d < 2; ++d)
          CHECK(back.C[a][b][c][d] == Approx(p.C[a][b][c][d]).margin(1e-13));
      }
}

TEST_CASE("θ and θ+π give the same M0 and F'_yy, and M1 of opposite sign", "[bifurcation]") {
  Rng rng;
  for (int n = 0; n < 20; ++n) {
    const TangentParts p = random_parts(rng, 0.5);
    const Response s = random_stress(rng);
    const Tangent J = assemble_tangent(p);
    const double th = rng(0.0, kPi);
    for (Spin spin : {Spin::continuum, Spin::cosserat}) {
      const BandTangent a = band_tangent(s, J, th, spin);
      const BandTangent b = band_tangent(s, J, th + kPi, spin);
      // Q(θ+π) = −Q(θ) up to the rounding of cos, sin (~1e-16): C' (4 factors), σ', F'
      // (2 factors) are unchanged, D', E' (3 factors) flip. Entries ≤ ~15: 1e-12 absolute.
      CHECK(max_abs(a.M0 - b.M0) < 1e-12);
      CHECK(max_abs(a.M1 + b.M1) < 1e-12);
      CHECK(a.Fyy == Approx(b.Fyy).epsilon(1e-13));
    }
  }
}

TEST_CASE("band_tangent is rotation covariant: a band-axis tangent rotated to global axes",
          "[bifurcation]") {
  Rng rng;
  const TangentParts band = random_parts(rng, 0.5);
  StressParts sb = split_stress(random_stress(rng));
  const double th = 0.9;
  const Tangent Jg = assemble_tangent(to_global(band, th));
  const Response sg = assemble_stress(rotate(sb, band_rotation(-th)));
  const BandTangent g = band_tangent(sg, Jg, th);
  const BandTangent l = band_tangent(assemble_stress(sb), assemble_tangent(band), 0.0);
  // Two rotations of O(10) entries (rounding ~1e-15 each): 1e-12 absolute.
  CHECK(max_abs(g.M0 - l.M0) < 1e-12);
  CHECK(max_abs(g.M1 - l.M1) < 1e-12);
  CHECK(g.Fyy == Approx(l.Fyy).epsilon(1e-13));
}

// ------------------------------------------------------------------ M0, M1 against (E1)–(E3)

TEST_CASE("M(β) = M0 + iβM1 − β²F'_yy e3e3ᵀ reproduces (E1)–(E3) by direct contraction",
          "[bifurcation]") {
  Rng rng;
  for (int n = 0; n < 30; ++n) {
    const TangentParts p = random_parts(rng, n % 3 == 0 ? 0.0 : 0.7);
    const Response s = random_stress(rng);
    const double th = rng(0.0, kPi);
    for (Spin spin : {Spin::continuum, Spin::cosserat}) {
      const BandTangent bt = band_tangent(s, assemble_tangent(p), th, spin);
      const cplx beta{rng(0.1, 3.0), rng(-0.5, 0.5)};  // braces: left-to-right evaluation
      const cplx v0{rng(), rng()}, v1{rng(), rng()}, v2{rng(), rng()};
      const Eigen::Vector3cd v(v0, v1, v2);
      const Eigen::Vector3cd direct = equilibrium_residual(bt, beta, v, spin);
      const Eigen::Vector3cd viaM = band_matrix(bt, beta) * v;
      // Both are sums of ~20 products of O(10) numbers: rounding ~1e-13; 1e-11 absolute.
      CHECK((direct - viaM).cwiseAbs().maxCoeff() < 1e-11);
    }
  }
}

TEST_CASE("Cosserat spin: M0 coincides with the continuum one when v_x' + 2w = 0",
          "[bifurcation]") {
  // Ω_xy = ½ v_x' (continuum) and Ω_xy = −w (Cosserat) are equal when X = −2W: this fixes the
  // sign of the Cosserat spin independently of its derivation (ε̇_xy = ε̇_yx, no relative
  // rotation between the particles and the continuum).
  Rng rng;
  for (int n = 0; n < 10; ++n) {
    const Tangent J = assemble_tangent(random_parts(rng, 0.0));
    const Response s = random_stress(rng);
    const double th = rng(0.0, kPi);
    const BandTangent c = band_tangent(s, J, th, Spin::continuum);
    const BandTangent w = band_tangent(s, J, th, Spin::cosserat);
    const Eigen::Vector3d v(-2.0, rng(), 1.0);
    CHECK((c.M0 * v - w.M0 * v).cwiseAbs().maxCoeff() < 1e-12);  // O(10) sums: 1e-12
    CHECK(max_abs(c.M0 - w.M0) > 0.01);  // but the matrices differ (σ' is not isotropic)
  }
  // Under an isotropic pressure the spin terms vanish (σ'_yy = σ'_xx, σ'_xy = σ'_yx = 0).
  const Tangent J = assemble_tangent(iso_parts(2.0, 1.0, 0.5, 1.0));
  const BandTangent c = band_tangent(pressure(0.3), J, 0.4, Spin::continuum);
  const BandTangent w = band_tangent(pressure(0.3), J, 0.4, Spin::cosserat);
  CHECK(max_abs(c.M0 - w.M0) < 1e-14);  // rounding of −p Q Qᵀ only
}

// ------------------------------------------------------------------ closed form

TEST_CASE("hand-computed β² for a small explicit tangent", "[bifurcation]") {
  // θ_B = 0: Q = I exactly, band axes = global axes (x = 1, y = 2).
  // σ11 = −1, σ12 = 0.4, σ21 = 0.6, σ22 = −3  ⇒ ½(σ_yy − σ_xx) = −1, ½(σ_xy + σ_yx) = 0.5.
  // C_1212 = 10, C_1222 = 1, C_1221 = 4, C_2212 = 2, C_2222 = 20, C_2221 = 1, C_2112 = 3,
  // C_2122 = 0.5, C_2121 = 1; F_22 = 0.5. Entries that multiply ε̇_xx = 0 or κ̇_x = 0
  // (C_1111 = 50, C_1211 = 7, F_21 = 0.2) and F_11 = 9 must not matter.
  // Continuum spin:
  //   M0 = | 10 − 1     1           10 − 4          |   | 9    1     6 |
  //        | 2 − 0.5    20          2 − 1           | = | 1.5  20    1 |
  //        | 3 − 10     0.5 − 1     (3−10) − (1−4)  |   | −7  −0.5  −4 |
  //   det A  = 9·20 − 1·1.5 = 178.5
  //   det M0 = 9(20·(−4) − 1·(−0.5)) − 1(1.5·(−4) − 1·(−7)) + 6(1.5·(−0.5) − 20·(−7))
  //          = 9(−79.5) − 1(1) + 6(139.25) = −715.5 − 1 + 835.5 = 119
  //   β² = 119 / (0.5 · 178.5) = 4/3.
  //   Null vector: row1 × row2 = (1·1 − 6·20, 6·1.5 − 9·1, 9·20 − 1·1.5) = (−119, 0, 178.5);
  //   row 3 with M33 = −4 − (4/3)(0.5) = −14/3: 833 − 833 = 0. X + W = 59.5 > 0, so the mode is
  //   (−1, 0, 1.5)/√3.25.
  // Cosserat spin (Ω_xy = −W): row1 = (10, 1, 6 + 2), row2 = (2, 20, 1 + 1), row3 unchanged:
  //   det A = 200 − 2 = 198,  det M0 = 10(−80 + 1) − 1(−8 + 14) + 8(−1 + 140) = 316,
  //   β² = 316 / 99.
  TangentParts p;
  p.C[0][1][0][1] = 10;
  p.C[0][1][1][1] = 1;
  p.C[0][1][1][0] = 4;
  p.C[1][1][0][1] = 2;
  p.C[1][1][1][1] = 20;
  p.C[1][1][1][0] = 1;
  p.C[1][0][0][1] = 3;
  p.C[1][0][1][1] = 0.5;
  p.C[1][0][1][0] = 1;
  p.C[0][0][0][0] = 50;
  p.C[0][1][0][0] = 7;
  p.F[1][1] = 0.5;
  p.F[1][0] = 0.2;
  p.F[0][0] = 9;
  const Response s{-1.0, 0.4, 0.6, -3.0, 0.0, 0.0};
  const Tangent J = assemble_tangent(p);

  const BandTangent bt = band_tangent(s, J, 0.0);
  Eigen::Matrix3d M0;
  M0 << 9, 1, 6, 1.5, 20, 1, -7, -0.5, -4;
  CHECK(bt.M0 == M0);  // exact: Q = I and every entry is a difference of small binary numbers
  CHECK(bt.M1 == Eigen::Matrix3d::Zero());
  CHECK(bt.Fyy == 0.5);
  // LU determinants of small integers/halves: exact up to a few ulps; 1e-13 relative.
  CHECK(bt.detA == Approx(178.5).epsilon(1e-13));
  CHECK(bt.detM0 == Approx(119.0).epsilon(1e-13));

  const Bifurcation b = analyse(bt);
  CHECK(b.closed_form);
  CHECK(b.beta2 == Approx(4.0 / 3.0).epsilon(1e-13));
  REQUIRE(b.real_beta.size() == 1);
  CHECK(b.real_beta[0] == Approx(2.0 / std::sqrt(3.0)).epsilon(1e-13));

  const Eigen::Vector3d mode = band_mode(bt, b.real_beta[0]);
  const double n = std::sqrt(3.25);
  // SVD null vector of an exactly singular O(20) matrix: error ~ ε·cond ≲ 1e-14; 1e-12.
  CHECK(mode(0) == Approx(-1.0 / n).epsilon(1e-12));
  CHECK(mode(1) == Approx(0.0).margin(1e-12));
  CHECK(mode(2) == Approx(1.5 / n).epsilon(1e-12));

  const BandTangent bc = band_tangent(s, J, 0.0, Spin::cosserat);
  Eigen::Matrix3d M0c;
  M0c << 10, 1, 8, 2, 20, 2, -7, -0.5, -4;
  CHECK(bc.M0 == M0c);
  CHECK(bc.detA == Approx(198.0).epsilon(1e-13));
  CHECK(bc.detM0 == Approx(316.0).epsilon(1e-13));
  CHECK(analyse(bc).beta2 == Approx(316.0 / 99.0).epsilon(1e-13));
}

TEST_CASE("isotropic elastic Cosserat tangent: no band at any inclination (1° scan)",
          "[bifurcation]") {
  // Analytically (band axes = any axes): M0 = [[G+Gc, 0, 2Gc], [0, λ+2G, 0], [−2Gc, 0, −4Gc]],
  // det M0 = −4 G Gc (λ+2G), det A = (G+Gc)(λ+2G), β² = −4 G Gc / (B (G+Gc)) < 0.
  const double lambda = 2.0, G = 1.0, Gc = 0.5, B = 0.01;
  const Tangent J = assemble_tangent(iso_parts(lambda, G, Gc, B));
  const double beta2_exact = -4.0 * G * Gc / (B * (G + Gc));
  for (double p : {0.0, 1e-3 * G}) {  // σ = 0 and a small isotropic pressure
    for (int d = 0; d <= 180; ++d) {
      const double th = d * deg;
      for (Spin spin : {Spin::continuum, Spin::cosserat}) {
        const BandTangent bt = band_tangent(pressure(p), J, th, spin);
        const Bifurcation b = analyse(bt);
        CHECK(b.closed_form);
        CHECK(b.beta2 < 0.0);
        // Rotated isotropic entries carry ~1e-16 rounding; β² is a ratio of 3×3 determinants
        // of O(1) entries: 1e-12 relative.
        CHECK(b.beta2 == Approx(beta2_exact).epsilon(1e-12));
        CHECK(b.real_beta.empty());
        CHECK(analyse_polynomial(bt).real_beta.empty());
      }
    }
  }
}

TEST_CASE("classical limit: A = n·C·n + geometric terms, and with F'_yy → 0 β² changes sign "
          "where det A crosses zero",
          "[bifurcation]") {
  SECTION("A − n·C·n holds only the spin terms (random tangent and stress)") {
    Rng rng;
    for (int k = 0; k < 10; ++k) {
      const TangentParts p = random_parts(rng, 0.0);
      const Response s = random_stress(rng);
      const double th = rng(0.0, kPi);
      const BandTangent bt = band_tangent(s, assemble_tangent(p), th);
      // Acoustic tensor (n·C·n)_ac = C_abcd n_b n_d in global axes, n = ŷ, then its band-axis
      // components (t = x̂, n = ŷ).
      const Vec2 n{-std::sin(th), std::cos(th)};
      T2 nCn{};
      for (int a = 0; a < 2; ++a)
        for (int c = 0; c < 2; ++c)
          for (int b = 0; b < 2; ++b)
            for (int d = 0; d < 2; ++d) nCn[a][c] += p.C[a][b][c][d] * n[b] * n[d];
      const T2 nCnb = rotate2(nCn, band_rotation(th));
      const T2& sg = bt.stress.sigma;
      Eigen::Matrix2d expected;
      expected << nCnb[0][0] + 0.5 * (sg[1][1] - sg[0][0]), nCnb[0][1],
          nCnb[1][0] - 0.5 * (sg[0][1] + sg[1][0]), nCnb[1][1];
      CHECK(max_abs(bt.A - expected) < 1e-12);  // O(10) entries, two rotations: 1e-12
    }
  }

  SECTION("softening shear tangent, det A = 0 at θ* = 30° and 60°") {
    // C = isotropic(λ, G, Gc) − h P⊗P with P = e1⊗e1 − e2⊗e2 (a softening of the deviatoric
    // response along the principal axes), σ = 0, F = B δ with B tiny. In band axes P'_xx =
    // −P'_yy = cos 2θ, P'_xy = P'_yx = −sin 2θ, so with a = G+Gc, b = λ+2G:
    //   det A(θ) = ab − h (a cos²2θ + b sin²2θ),   zero at θ* = 30° for h = ab/(a/4 + 3b/4).
    // λ = 2, G = 1, Gc = 0.5: a = 1.5, b = 4, h = 6/3.375 = 16/9; det A < 0 on (30°, 60°).
    const double lambda = 2.0, G = 1.0, Gc = 0.5, B = 1e-10;
    const double a = G + Gc, b = lambda + 2.0 * G, h = a * b / (a / 4 + 3 * b / 4);
    TangentParts p = iso_parts(lambda, G, Gc, B);
    const double P[2][2] = {{1.0, 0.0}, {0.0, -1.0}};
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        for (int k = 0; k < 2; ++k)
          for (int l = 0; l < 2; ++l) p.C[i][j][k][l] -= h * P[i][j] * P[k][l];
    const Tangent J = assemble_tangent(p);
    const Response s0{};

    auto detA_exact = [&](double th) {
      const double c2 = std::cos(2 * th), s2 = std::sin(2 * th);
      return a * b - h * (a * c2 * c2 + b * s2 * s2);
    };
    // det A(θ) from the band tangent matches the closed expression (O(10) products: 1e-12).
    for (int d = 0; d <= 90; ++d)
      CHECK(band_tangent(s0, J, d * deg).detA == Approx(detA_exact(d * deg)).margin(1e-12));

    for (double th_star : {30.0 * deg, 60.0 * deg}) {
      const double dth = 0.5 * deg;
      const BandTangent lo = band_tangent(s0, J, th_star - dth);
      const BandTangent hi = band_tangent(s0, J, th_star + dth);
      CHECK(lo.detA * hi.detA < 0.0);    // det A crosses zero at θ*
      CHECK(lo.detM0 * hi.detM0 > 0.0);  // det M0 does not
      const Bifurcation blo = analyse(lo), bhi = analyse(hi);
      CHECK(blo.beta2 * bhi.beta2 < 0.0);  // β² changes sign through ±∞ …
      CHECK(std::abs(blo.beta2) > 1e8);    // … with |β²| ~ 1/F'_yy on both sides
      CHECK(std::abs(bhi.beta2) > 1e8);
      // Bisection on det A(θ) recovers θ* (det A is smooth with slope O(10)/rad there; 60
      // halvings of 1° reach the rounding floor of det A, ~1e-15/10 rad: 1e-12 rad).
      double l = th_star - dth, r = th_star + dth;
      const double sl = lo.detA;
      for (int it = 0; it < 60; ++it) {
        const double m = 0.5 * (l + r);
        if ((band_tangent(s0, J, m).detA > 0.0) == (sl > 0.0)) l = m; else r = m;
      }
      CHECK(0.5 * (l + r) == Approx(th_star).margin(1e-12));
    }
    // A 1° scan: every sign change of β² between neighbours is at a sign change of det A or
    // of det M0 (β → ∞ or β → 0), and both det A crossings (30°, 60°) are found.
    int detA_changes = 0;
    for (int d = 0; d < 90; ++d) {
      const Bifurcation u = analyse(s0, J, (d + 0.5) * deg);
      const Bifurcation v = analyse(s0, J, (d + 1.5) * deg);
      if (u.beta2 * v.beta2 < 0.0) {
        const bool byA = u.detA * v.detA < 0.0, byM0 = u.detM0 * v.detM0 < 0.0;
        CHECK((byA || byM0));
        if (byA) {
          ++detA_changes;
          const double mid = (d + 1.0) * deg;
          CHECK((std::abs(mid - 30 * deg) < 1.01 * deg || std::abs(mid - 60 * deg) < 1.01 * deg));
        }
      }
    }
    CHECK(detA_changes == 2);
  }
}

// ------------------------------------------------------------------ polynomial path

TEST_CASE("polynomial path agrees with the closed-form β² when D = E = 0", "[bifurcation]") {
  Rng rng;
  int positive = 0, negative = 0;
  for (int n = 0; n < 200; ++n) {
    TangentParts p = random_parts(rng, 0.0);
    // Soften some tangents so that both signs of β² occur.
    if (n % 2) p.C[0][1][0][1] -= 12.0;
    const Response s = random_stress(rng);
    const BandTangent bt = band_tangent(s, assemble_tangent(p), rng(0.0, kPi));
    REQUIRE(bt.decoupled);
    const std::vector<cplx> c = det_polynomial(bt);
    REQUIRE(c.size() == 3);  // degree 2, c1 ≡ 0 exactly (no M1)
    CHECK(c[1] == cplx(0.0, 0.0));
    // det M(β) = det M0 − β² F'_yy det A: same numbers, summed in another order (1e-12 rel).
    CHECK(c[0].real() == Approx(bt.detM0).epsilon(1e-12).margin(1e-12));
    CHECK(c[2].real() == Approx(-bt.Fyy * bt.detA).epsilon(1e-12).margin(1e-12));

    const Bifurcation cf = analyse(bt);
    const Bifurcation pp = analyse_polynomial(bt);
    REQUIRE(cf.closed_form);
    REQUIRE_FALSE(pp.closed_form);
    REQUIRE(pp.roots.size() == 2);
    const double r = std::sqrt(std::abs(cf.beta2));
    // Newton-polished roots of a quadratic with well-separated roots: ~1e-15 relative; the
    // closed form has the same rounding: 1e-10 relative (|β²| is not near 0 in this sample,
    // checked by the sign counts below; near β² = 0 only sqrt(ε)-accuracy is available).
    for (const cplx& z : pp.roots) CHECK(std::abs(z) == Approx(r).epsilon(1e-10));
    if (cf.beta2 > 0.0) {
      ++positive;
      REQUIRE(pp.real_beta.size() == 1);
      REQUIRE(cf.real_beta.size() == 1);
      CHECK(pp.real_beta[0] == Approx(cf.real_beta[0]).epsilon(1e-10));
      REQUIRE(pp.real_roots.size() == 2);
      CHECK(pp.real_roots[0] == Approx(-r).epsilon(1e-10));
    } else {
      ++negative;
      CHECK(pp.real_beta.empty());
      CHECK(pp.real_roots.empty());
      for (const cplx& z : pp.roots) CHECK(std::abs(z.real()) < 1e-10 * r);
    }
  }
  CHECK(positive > 20);
  CHECK(negative > 20);
}

TEST_CASE("coupled tangent (D, E != 0): coefficient structure and roots of det M(β)",
          "[bifurcation]") {
  Rng rng;
  for (int n = 0; n < 100; ++n) {
    TangentParts p = random_parts(rng, 2.0);
    if (n % 2) p.C[0][1][0][1] -= 12.0;
    const Response s = random_stress(rng);
    const BandTangent bt = band_tangent(s, assemble_tangent(p), rng(0.0, kPi));
    REQUIRE_FALSE(bt.decoupled);
    const std::vector<cplx> c = det_polynomial(bt);
    REQUIRE(c.size() <= 5);  // degree ≤ 4 as promised (by structure ≤ 2)
    CHECK(c.size() <= 3);
    // Real even, imaginary odd coefficients: exact, since M0 and F are real and iM1 has zero
    // real parts, so the complex products have exactly zero parts where claimed.
    for (std::size_t k = 0; k < c.size(); ++k) {
      if (k % 2 == 0) CHECK(c[k].imag() == 0.0);
      else CHECK(c[k].real() == 0.0);
    }
    const Bifurcation b = analyse(bt);
    CHECK_FALSE(b.closed_form);
    CHECK(std::isnan(b.beta2));
    REQUIRE(b.roots.size() == c.size() - 1);
    for (const cplx& z : b.roots) {
      // |det M(β)| (by LU on the 3×3 complex matrix, independent of the polynomial) relative
      // to the permanent-type scale of its terms: LU and the polished root each leave
      // ≲ 10 ε of that scale; 1e-10 is generous.
      CHECK(std::abs(band_matrix(bt, z).determinant()) <= 1e-10 * det_scale(bt, z));
      // Roots are symmetric under β → −conj(β) (det M is a real polynomial in iβ).
      bool mirrored = false;
      for (const cplx& w : b.roots) mirrored |= std::abs(w + std::conj(z)) <= 1e-8 * std::abs(z);
      CHECK(mirrored);
    }
    for (double r : b.real_beta) {
      CHECK(r > 0.0);
      CHECK(std::abs(band_matrix(bt, r).determinant()) <= 1e-10 * det_scale(bt, r));
    }
  }
}

TEST_CASE("coupled tangent with real band roots: D'_yyy, E'_yyy on an isotropic C",
          "[bifurcation]") {
  // In band axes M0 = [[a, 0, 2Gc], [0, b, 0], [−2Gc, 0, −4Gc]] (isotropic, a = G+Gc, b = λ+2G)
  // and M1 has only M1_23 = D'_yyy = d, M1_32 = E'_yyy = e. Then
  //   det M(β) = a[b(−4Gc − β²F) + β² d e] + 4Gc² b = det M0 − β² (F det A − a d e),
  // with no odd term, so β² = det M0 / (F det A − a d e) = −4 G Gc b / (a(bF − de)): a band
  // exists (β² > 0) once d e > b F. λ = 2, G = 1, Gc = 0.5, F = 1, d = 3, e = 2:
  // det M0 = −8, det A = 6, β² = −8 / (6 − 9) = 8/3.
  const double lambda = 2.0, G = 1.0, Gc = 0.5, F = 1.0, d = 3.0, e = 2.0;
  TangentParts band = iso_parts(lambda, G, Gc, F);
  band.D[1][1][1] = d;
  band.E[1][1][1] = e;
  const double th = 0.7;
  const Tangent J = assemble_tangent(to_global(band, th));
  const BandTangent bt = band_tangent(pressure(0.0), J, th);
  CHECK_FALSE(bt.decoupled);
  const Bifurcation b = analyse(bt);
  CHECK_FALSE(b.closed_form);
  REQUIRE(b.real_beta.size() == 1);
  // The isotropic part leaves ~1e-16 off-structure entries after two rotations, giving an
  // odd coefficient ~1e-15 and so Im β ~ 1e-15 and β accurate to ~1e-14: 1e-12 relative.
  CHECK(b.real_beta[0] == Approx(std::sqrt(8.0 / 3.0)).epsilon(1e-12));
  REQUIRE(b.real_roots.size() == 2);
  const double beta = b.real_beta[0];
  CHECK(std::abs(band_matrix(bt, beta).determinant()) <= 1e-10 * det_scale(bt, beta));

  CHECK_THROWS_AS(band_mode(bt, beta), std::domain_error);
  const Eigen::Vector3cd v = band_mode_complex(bt, beta);
  CHECK(v.norm() == Approx(1.0).epsilon(1e-14));
  CHECK((v(0) + v(2)).real() > 0.0);
  CHECK(std::abs((v(0) + v(2)).imag()) < 1e-14);
  // SVD null vector of an O(10) matrix singular to ~1e-15: residual ~1e-15; 1e-12 relative.
  CHECK((band_matrix(bt, beta) * v).norm() <= 1e-12 * band_matrix(bt, beta).norm());
  // The coupling puts v_y' in quadrature (Y imaginary against real X, W): v_y is then
  // symmetric in y, unlike the seed's boundary condition (i) — reported, not corrected.
  CHECK(std::abs(v(1).real()) < 1e-12);
}

// ------------------------------------------------------------------ band_mode

TEST_CASE("band_mode: M(β)·mode ≈ 0, unit norm, X + W > 0", "[bifurcation]") {
  Rng rng;
  int found = 0;
  for (int n = 0; n < 200; ++n) {
    TangentParts p = random_parts(rng, 0.0);
    p.C[0][1][0][1] -= 12.0;
    const Response s = random_stress(rng);
    const BandTangent bt = band_tangent(s, assemble_tangent(p), rng(0.0, kPi));
    const Bifurcation b = analyse(bt);
    if (b.real_beta.empty()) continue;
    ++found;
    const double beta = b.real_beta[0];
    const Eigen::Vector3d v = band_mode(bt, beta);
    const Eigen::Matrix3d M = band_matrix_real(bt, beta);
    CHECK(v.norm() == Approx(1.0).epsilon(1e-14));
    CHECK(v(0) + v(2) > 0.0);
    // β² carries ~1e-15 relative error, so M(β) is singular to ~1e-15‖M‖; the SVD null vector
    // then has residual of that order: 1e-12 relative.
    CHECK((M * v).norm() <= 1e-12 * M.norm());
    // The independent (E1)–(E3) contraction also vanishes on the mode.
    const Eigen::Vector3cd r = equilibrium_residual(bt, beta, v.cast<cplx>(), Spin::continuum);
    CHECK(r.norm() <= 1e-12 * M.norm());
  }
  CHECK(found > 20);
}

TEST_CASE("degenerate inputs", "[bifurcation]") {
  // Zero tangent: det M(β) ≡ 0.
  const Tangent Z{};
  const Bifurcation b = analyse(Response{}, Z, 0.3);
  CHECK(b.degenerate);
  CHECK(b.real_beta.empty());
  CHECK(analyse_polynomial(band_tangent(Response{}, Z, 0.3)).degenerate);
  // Non-polar (F = 0): β² = ±∞, no finite root; the polynomial is the constant det M0.
  const Tangent J = assemble_tangent(iso_parts(2.0, 1.0, 0.5, 0.0));
  const Bifurcation n = analyse(Response{}, J, 0.3);
  CHECK(std::isinf(n.beta2));
  CHECK(n.real_beta.empty());
  CHECK(det_polynomial(band_tangent(Response{}, J, 0.3)).size() == 1);
  CHECK(analyse_polynomial(band_tangent(Response{}, J, 0.3)).roots.empty());
  // polynomial_roots of x² − 4 and of 3x.
  const auto r2 = polynomial_roots({cplx(-4.0), cplx(0.0), cplx(1.0)});
  REQUIRE(r2.size() == 2);
  CHECK(std::abs(std::abs(r2[0]) - 2.0) < 1e-14);  // exact to rounding
  const auto r1 = polynomial_roots({cplx(0.0), cplx(3.0)});
  REQUIRE(r1.size() == 1);
  CHECK(r1[0] == cplx(0.0, 0.0));
}

// ------------------------------------------------------------------ one M0 builder

namespace {

// The scan's former fast path (solver.cpp band_scalars before the M0 builder was shared,
// commit 2339744), verbatim: the reference the shared builder must reproduce bit for bit, so
// that the bifurcation curves computed before and after are the same numbers.
struct OldScalars {
  double detM0, detA, Fyy, beta2;
};
OldScalars old_fast_path(const Response& s, const Tangent& J, double th, Spin spin) {
  double C[4][4], sig[4], F[4];
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) C[i][j] = J[i][j];
    sig[i] = s[i];
  }
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) F[2 * a + c] = J[4 + a][4 + c];
  double w[4][4];
  const double c = std::cos(th), sn = std::sin(th);
  const double e[2][2] = {{c, sn}, {-sn, c}};
  constexpr int pairs[4][2] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  for (int m = 0; m < 4; ++m)
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) w[m][2 * a + b] = e[pairs[m][0]][a] * e[pairs[m][1]][b];
  enum { xy = 0, yy = 1, yx = 2, xx = 3 };
  double S[3][4];
  for (int m = 0; m < 3; ++m)
    for (int k = 0; k < 4; ++k)
      S[m][k] = w[m][0] * C[0][k] + w[m][1] * C[1][k] + w[m][2] * C[2][k] + w[m][3] * C[3][k];
  double Cp[3][3];
  for (int m = 0; m < 3; ++m)
    for (int n = 0; n < 3; ++n)
      Cp[m][n] = w[n][0] * S[m][0] + w[n][1] * S[m][1] + w[n][2] * S[m][2] + w[n][3] * S[m][3];
  auto dot4 = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; };
  const double sxx = dot4(w[xx], sig), syy = dot4(w[yy], sig);
  const double sxy = dot4(w[xy], sig), syx = dot4(w[yx], sig);
  OldScalars r;
  r.Fyy = dot4(w[yy], F);
  const double w1 = spin == Spin::continuum ? 0.5 : 0.0;
  const double w3 = spin == Spin::continuum ? 0.0 : -1.0;
  const double dsig = syy - sxx, ssum = sxy + syx;
  const double m00 = Cp[xy][xy] + w1 * dsig, m01 = Cp[xy][yy];
  const double m02 = Cp[xy][xy] - Cp[xy][yx] + w3 * dsig;
  const double m10 = Cp[yy][xy] - w1 * ssum, m11 = Cp[yy][yy];
  const double m12 = Cp[yy][xy] - Cp[yy][yx] - w3 * ssum;
  const double m20 = Cp[yx][xy] - Cp[xy][xy], m21 = Cp[yx][yy] - Cp[xy][yy];
  const double m22 = (Cp[yx][xy] - Cp[xy][xy]) - (Cp[yx][yx] - Cp[xy][yx]);
  r.detA = m00 * m11 - m01 * m10;
  r.detM0 = m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) + m02 * (m10 * m21 - m11 * m20);
  r.beta2 = r.detM0 / (r.Fyy * r.detA);
  return r;
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

}  // namespace

TEST_CASE("band_tangent's det M0, det A, F'_yy, beta^2 are the former scan fast path's, bit for bit",
          "[bifurcation]") {
  Rng rng;
  int compared = 0;
  for (int n = 0; n < 200; ++n) {
    const Tangent J = assemble_tangent(random_parts(rng, 0.0));
    const Response s = random_stress(rng);
    const double th = rng(0.0, kPi);
    for (Spin spin : {Spin::continuum, Spin::cosserat}) {
      const BandTangent bt = band_tangent(s, J, th, spin);
      const Bifurcation b = analyse(bt);
      const OldScalars o = old_fast_path(s, J, th, spin);
      INFO("theta = " << th);
      CHECK(same_bits(bt.detM0, o.detM0));
      CHECK(same_bits(bt.detA, o.detA));
      CHECK(same_bits(bt.Fyy, o.Fyy));
      CHECK(same_bits(b.beta2, o.beta2));
      ++compared;
    }
  }
  CHECK(compared == 400);
}

TEST_CASE("the shared M0 agrees with M0 from the fully rotated tangent to roundoff", "[bifurcation]") {
  // The former general builder: M0 (§4) from rotate4's C' and rotate2's σ'. Both sum products
  // of the same O(10) entries (C, σ from random_parts, random_stress) with rotation weights of
  // size ≤ 1, in another order: 16 products of ≤ 13 each, so 1e-12 is ~100 ulps of the terms.
  Rng rng;
  for (int n = 0; n < 100; ++n) {
    const Tangent J = assemble_tangent(random_parts(rng, 0.0));
    const Response s = random_stress(rng);
    const double th = rng(0.0, kPi);
    const BandTangent bt = band_tangent(s, J, th);
    const T4& C = bt.rotated.C;
    const T2& sg = bt.stress.sigma;
    constexpr int X = 0, Y = 1;
    const double dsig = sg[Y][Y] - sg[X][X], ssum = sg[X][Y] + sg[Y][X];
    Eigen::Matrix3d M0;
    M0 << C[X][Y][X][Y] + 0.5 * dsig, C[X][Y][Y][Y], C[X][Y][X][Y] - C[X][Y][Y][X],
        C[Y][Y][X][Y] - 0.5 * ssum, C[Y][Y][Y][Y], C[Y][Y][X][Y] - C[Y][Y][Y][X],
        C[Y][X][X][Y] - C[X][Y][X][Y], C[Y][X][Y][Y] - C[X][Y][Y][Y],
        (C[Y][X][X][Y] - C[X][Y][X][Y]) - (C[Y][X][Y][X] - C[X][Y][Y][X]);
    CHECK(max_abs(bt.M0 - M0) < 1e-12);
    CHECK(bt.detM0 == Approx(M0.determinant()).margin(1e-10 * permanent(M0.cwiseAbs())));
    CHECK(bt.Fyy == bt.rotated.F[Y][Y]);  // the same products, summed in the same order
  }
}
