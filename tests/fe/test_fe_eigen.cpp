// The eigen-analysis of the tangent (CosseratFE::tangent_eigenvalues, verification/FE.md "Loss of
// stability of the discrete problem") against a dense eigen solve of the same assembled matrix:
// the 2 x 4 and 4 x 8 diameters specimens of the project's law (h = 1, Q2/Q2, 135 and 459 dofs)
// compressed into the sliding range, where the tangent is non-symmetric (and, at 4 x 8 and
// Δ/H = 0.15, has complex pairs among its lowest eigenvalues). The reference is the complex Schur
// decomposition (Eigen's ComplexEigenSolver, LAPACK's algorithm) of S = M^-½ K_ff M^-½ on the
// free dofs only, so a constrained dof that leaked into SLEPc's operator would show as an
// eigenvalue the reference has not.
#include <mpi.h>

#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>

#include "runtime/fe/biaxial_fe.hpp"

namespace {

using namespace gt::fe;

struct Dense {
  std::vector<std::complex<double>> values;  // |λ| ascending
  std::vector<double> condition;             // of each eigenvalue: |y| |x| / |yᴴ x|
  double norm = 0;                           // ‖S‖_F
  double asymmetry = 0;                      // ‖S − Sᵀ‖_F / ‖S‖_F
};

Dense dense_eigen(CosseratFE& fe) {
  std::vector<double> K, M;
  std::vector<bool> free;
  fe.dense_tangent(K, M, free);
  const size_t n = M.size();
  std::vector<size_t> f;
  for (size_t i = 0; i < n; ++i)
    if (free[i]) f.push_back(i);
  const Eigen::Index m = static_cast<Eigen::Index>(f.size());
  Eigen::MatrixXd S(m, m);
  for (Eigen::Index a = 0; a < m; ++a)
    for (Eigen::Index b = 0; b < m; ++b) {
      const size_t i = f[static_cast<size_t>(a)], j = f[static_cast<size_t>(b)];
      S(a, b) = K[i * n + j] / std::sqrt(M[i] * M[j]);
    }
  Dense d;
  d.norm = S.norm();
  d.asymmetry = (S - S.transpose()).norm() / d.norm;
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(S.cast<std::complex<double>>());
  REQUIRE(es.info() == Eigen::Success);
  const Eigen::MatrixXcd V = es.eigenvectors(), Vinv = V.inverse();  // the rows of V⁻¹: the left eigenvectors
  std::vector<Eigen::Index> order(static_cast<size_t>(m));
  for (Eigen::Index i = 0; i < m; ++i) order[static_cast<size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::abs(es.eigenvalues()(a)) < std::abs(es.eigenvalues()(b));
  });
  for (const Eigen::Index i : order) {
    d.values.push_back(es.eigenvalues()(i));
    d.condition.push_back(V.col(i).norm() * Vinv.row(i).norm());  // yᴴ x = 1 for y the row of V⁻¹
  }
  return d;
}

// The specimen of the homogeneous gate (test_fe_homogeneous.cpp) at Δ/H = `strain`.
void compare_at(double strain, bool want_asymmetric, double W = 2) {
  FeScene sc = fe_default_scene();
  sc.specimen.W = W, sc.specimen.H = 2 * W, sc.specimen.h = 1;
  sc.specimen.imperfection = "none";
  const BiaxialSpecimen spec = biaxial_specimen(sc);
  CosseratFE fe(spec.problem, MPI_COMM_WORLD);
  for (double s = 0.005; s <= strain + 1e-12; s += 0.005) REQUIRE(fe.solve(s).status == NewtonStatus::converged);
  const int n = 6;
  const double tol = 1e-10;
  const TangentEigen te = fe.tangent_eigenvalues(n, tol);
  INFO(te.message);
  REQUIRE(te.message.empty());
  REQUIRE(static_cast<int>(te.values.size()) == n);
  const Dense d = dense_eigen(fe);
  std::printf("eigen at strain %.3f: asymmetry of S %.3e, %d Krylov-Schur restarts\n", strain, d.asymmetry, te.iterations);
  if (want_asymmetric) CHECK(d.asymmetry > 1e-3);  // the non-symmetric path is what is tested here
  const double eps = std::numeric_limits<double>::epsilon();
  // First-order perturbation: SLEPc stops at a relative residual ≤ tol of θ = 1/λ, an error of θ
  // of at most κ tol |θ|, i.e. κ tol |λ| in λ; the dense QR algorithm is backward stable, an error
  // of at most κ p(n) ε ‖S‖ with p(n) = n (LAPACK's usual bound, n = order of S).
  auto bound = [&](size_t j) {
    return d.condition[j] * (tol * std::abs(d.values[j]) + static_cast<double>(d.values.size()) * eps * d.norm);
  };
  // The dense eigenvalue nearest a SLEPc one (conjugate pairs have equal |λ|: no order to rely on).
  auto nearest = [&](std::complex<double> a) {
    size_t best = 0;
    for (size_t j = 1; j < d.values.size(); ++j)
      if (std::abs(d.values[j] - a) < std::abs(d.values[best] - a)) best = j;
    return best;
  };
  std::vector<bool> matched(d.values.size(), false);
  for (int i = 0; i < n; ++i) {
    const std::complex<double> a = te.values[static_cast<size_t>(i)];
    const size_t j = nearest(a);
    const std::complex<double> b = d.values[j];
    matched[j] = true;
    std::printf("  lambda_%d: SLEPc %.12e %+.3e i, dense #%zu %.12e %+.3e i, |diff| %.2e, bound %.2e (kappa %.2f)\n", i,
                a.real(), a.imag(), j, b.real(), b.imag(), std::abs(a - b), bound(j), d.condition[j]);
    CHECK(std::abs(a - b) <= bound(j));
    CHECK(te.errors[static_cast<size_t>(i)] <= tol);
  }
  // None of the dense n nearest 0 is missing (but one tied in |λ| with the (n+1)-th, the other
  // half of a conjugate pair cut at n; 1e-8: far above the ties' rounding, far below the gaps).
  for (size_t j = 0; j < static_cast<size_t>(n); ++j) {
    const bool tied = std::abs(std::abs(d.values[j]) - std::abs(d.values[static_cast<size_t>(n)])) <= 1e-8 * std::abs(d.values[j]);
    if (!tied) CHECK(matched[j]);
  }
}

}  // namespace

TEST_CASE("FE tangent eigenvalues agree with a dense eigen solve (elastic start)", "[eigen]") { compare_at(0.005, false); }

TEST_CASE("FE tangent eigenvalues agree with a dense eigen solve (sliding, non-symmetric)", "[eigen]") {
  compare_at(0.05, true);
  compare_at(0.15, true, 4);
}

TEST_CASE("FE eigen-analysis leaves the load path unchanged and finds the homogeneous crossing", "[eigen]") {
  // The eigen-analysis assembles K again at each converged state, the warm starts restored: the
  // load curve with it on must be the same to the last bit as with it off.
  FeScene sc = fe_default_scene();
  sc.specimen.W = 2, sc.specimen.H = 4, sc.specimen.h = 1;
  sc.specimen.imperfection = "none";
  sc.loading.strain_max = 0.03;
  sc.loading.strain_step = 0.006;
  const BiaxialRun off = run_biaxial(sc, "", MPI_COMM_WORLD, false);
  sc.output.eigenvalues = 3;
  const BiaxialRun on = run_biaxial(sc, "", MPI_COMM_WORLD, false);
  REQUIRE(on.steps.size() == off.steps.size());
  for (size_t i = 0; i < on.steps.size(); ++i) {
    CHECK(on.steps[i].force == off.steps[i].force);
    CHECK(on.steps[i].gamma_mean == off.steps[i].gamma_mean);
  }
  CHECK(on.eigen.count == 3);
  CHECK(on.eigen.failures == 0);
  CHECK(on.eigen.first_re > 0);  // the unloaded specimen is stable
  CHECK(on.eigen.mode_step == static_cast<int>(on.steps.size()));  // no crossing this early: the last step's mode
  CHECK(on.mode.size() == on.cells);
}

TEST_CASE("FE eigenmode imperfection raises nu0 as the mode's shear strain", "[eigen]") {
  FeScene sc = fe_default_scene();
  sc.specimen.W = 2, sc.specimen.H = 4, sc.specimen.h = 1;
  sc.specimen.imperfection = "eigenmode";
  sc.specimen.random_levels = 4;
  const double D = 2 * sc.base.model.R;
  // A synthetic mode on the 2 x 4 cells: shear strain j/3 in row j (0, 1/3, 2/3, 1), so the
  // levels are round(4 j / 3) = 0, 1, 3, 4.
  std::vector<ModeCell> mode;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 2; ++i) mode.push_back({(i + 0.5) * D, (j + 0.5) * D, 0, 0, 0, {j / 3.0, 0, 0, 0, 0, 0}});
  const BiaxialSpecimen spec = biaxial_specimen(sc, mode);
  REQUIRE(spec.materials.size() == 5);  // ν₀ and the 4 raised levels
  const int want[4] = {0, 1, 3, 4};
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 2; ++i) CHECK(spec.problem.material_of((i + 0.5) * D, (j + 0.5) * D) == want[j]);
  CHECK(spec.materials[4]->model().params().nu0 == Approx(sc.base.model.nu0 + sc.specimen.weak_dnu0).epsilon(1e-15));
  CHECK_THROWS_AS(biaxial_specimen(sc), std::logic_error);  // no mode: refused
}
