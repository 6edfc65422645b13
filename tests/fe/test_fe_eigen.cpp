// The eigen-analysis of the tangent (CosseratFE::tangent_eigenvalues, verification/FE.md "Loss of
// stability of the discrete problem") against a dense eigen solve of the same assembled matrix:
// the 2 x 4 diameters specimen of the project's law (h = 1, Q2/Q2, 135 dofs) compressed into the
// sliding range, where the tangent is non-symmetric. The reference is the complex Schur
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
void compare_at(double strain, bool want_asymmetric) {
  FeScene sc = fe_default_scene();
  sc.specimen.W = 2, sc.specimen.H = 4, sc.specimen.h = 1;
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
  for (int i = 0; i < n; ++i) {
    const std::complex<double> a = te.values[static_cast<size_t>(i)], b = d.values[static_cast<size_t>(i)];
    const double kappa = d.condition[static_cast<size_t>(i)];
    // First-order perturbation: SLEPc stops at a relative residual ≤ tol of θ = 1/λ, an error of
    // θ of at most κ tol |θ|, i.e. κ tol |λ| in λ; the dense QR algorithm is backward stable,
    // an error of at most κ p(n) ε ‖S‖ with p(n) = n (LAPACK's usual bound, n = order of S).
    const double bound = kappa * (tol * std::abs(b) + static_cast<double>(d.values.size()) * eps * d.norm);
    std::printf("  lambda_%d: SLEPc %.12e %+.3e i, dense %.12e %+.3e i, |diff| %.2e, bound %.2e (kappa %.2f)\n", i,
                a.real(), a.imag(), b.real(), b.imag(), std::abs(a - b), bound, kappa);
    CHECK(std::abs(a - b) <= bound);
    CHECK(te.errors[static_cast<size_t>(i)] <= tol);
  }
}

}  // namespace

TEST_CASE("FE tangent eigenvalues agree with a dense eigen solve (elastic start)", "[eigen]") { compare_at(0.005, false); }

TEST_CASE("FE tangent eigenvalues agree with a dense eigen solve (sliding, non-symmetric)", "[eigen]") {
  compare_at(0.05, true);
}
