// Newton on the bordered layer system (newton.hpp).
#include "runtime/layer/newton.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gt::layer {

std::vector<int> fixed_dofs(const Layer& L) {
  std::vector<int> f{0, 1};
  if (L.problem().omega_bc == OmegaBC::rough) {
    f.push_back(2);
    f.push_back(3 * (L.nodes() - 1) + 2);
  }
  return f;
}

double vertical_jump(const Layer& L, const std::vector<double>& u) {
  const double th = L.problem().theta_B;
  return std::sin(th) * u[top_ux(L)] + std::cos(th) * u[top_uy(L)];
}

NewtonResult solve_level(Layer& L, std::vector<double>& u_io, double& Tx_io, const LoadLevel& load,
                         const NewtonOptions& o, double* Ty_io) {
  NewtonResult res;
  const bool vert = load.loading == Loading::vertical;
  const int n = L.ndof(), N = n + (vert ? 2 : 1);  // unknowns: dofs, T_x (, T_y)
  const int tx = top_ux(L), ty = top_uy(L);
  const double cth = std::cos(L.problem().theta_B), sth = std::sin(L.problem().theta_B);
  std::vector<int> fixed = fixed_dofs(L);
  std::vector<char> is_fixed(n, 0);
  for (int i : fixed) is_fixed[i] = 1;
  std::vector<std::pair<int, double>> cg;
  double gamma0 = 0;
  L.centre_gamma_functional(cg, gamma0);

  std::vector<double> u = u_io, F;
  double Tx = Tx_io;
  double Ty = vert && Ty_io ? *Ty_io : load.Ty;
  std::vector<std::array<double, 3>> K;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  bool analysed = false;
  for (int it = 0; it <= o.max_iterations; ++it) {
    res.status = L.residual(u, F, &K);
    if (res.status != Status::ok) {
      res.why = std::string("material: ") + status_name(res.status);
      return res;
    }
    // Residual vector of the bordered system.
    Eigen::VectorXd r(N);
    double fmax = 0, kscale = 0;
    for (const auto& t : K)
      if (t[0] == t[1]) kscale = std::max(kscale, std::abs(t[2]));
    if (kscale == 0) kscale = 1;
    for (int i = 0; i < n; ++i) {
      if (is_fixed[i]) { r[i] = kscale * u[i]; continue; }
      double ri = F[i];
      if (i == tx) ri -= Tx;
      if (i == ty) ri -= Ty;
      r[i] = ri;
      fmax = std::max(fmax, std::abs(ri));
    }
    double c = 0;
    const double c2 = vert ? Tx * cth - Ty * sth - load.t1 : 0.0;  // the held horizontal traction
    if (load.control == Control::jump) {
      c = (vert ? sth * u[tx] + cth * u[ty] : u[tx]) - load.target;
    } else {
      c = gamma0 - load.target;
      for (const auto& [i, a] : cg) c += a * u[i];
    }
    res.residual = fmax / load.scale;
    // The constraint is linear: satisfied to rounding after one Newton step.
    const double cref = load.control == Control::jump ? std::max(std::abs(load.target), 1e-12)
                                                      : std::max(std::abs(load.target), 1e-6);
    const bool c_ok = std::abs(c) <= 1e-10 * cref && std::abs(c2) <= 1e-10 * load.scale;
    if (std::isfinite(res.residual) && res.residual <= o.tol && c_ok) {
      res.converged = true;
      res.iterations = it;
      u_io = u;
      Tx_io = Tx;
      if (vert && Ty_io) *Ty_io = Ty;
      return res;
    }
    if (!std::isfinite(res.residual)) { res.why = "residual not finite"; res.iterations = it; return res; }
    if (it == o.max_iterations) break;
    // Bordered matrix: rows of free dofs from K (T_x column −1 at the top u_x row), fixed rows
    // kscale·I, last row the constraint (scaled by kscale·(dc/du) so all rows are comparable).
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(K.size() + 32);
    for (const auto& t : K) {
      const int i = int(t[0]);
      if (!is_fixed[i]) trip.emplace_back(i, int(t[1]), t[2]);
    }
    for (int i : fixed) trip.emplace_back(i, i, kscale);
    trip.emplace_back(tx, n, -1.0);
    double crow_scale = kscale;
    if (load.control == Control::jump && vert) {
      trip.emplace_back(n, tx, crow_scale * sth);
      trip.emplace_back(n, ty, crow_scale * cth);
    } else if (load.control == Control::jump) {
      trip.emplace_back(n, tx, crow_scale);
    } else {
      double amax = 0;
      for (const auto& [i, a] : cg) amax = std::max(amax, std::abs(a));
      crow_scale = kscale / amax;
      for (const auto& [i, a] : cg) trip.emplace_back(n, i, crow_scale * a);
    }
    r[n] = crow_scale * c;
    if (vert) {  // column n+1: T_y in the top u_y row; row n+1: the horizontal traction (traction units)
      trip.emplace_back(ty, n + 1, -1.0);
      trip.emplace_back(n + 1, n, cth);
      trip.emplace_back(n + 1, n + 1, -sth);
      r[n + 1] = c2;
    }
    Eigen::SparseMatrix<double> A(N, N);
    A.setFromTriplets(trip.begin(), trip.end());
    A.makeCompressed();
    if (!analysed) { lu.analyzePattern(A); analysed = true; }
    lu.factorize(A);
    if (lu.info() != Eigen::Success) { res.why = "singular tangent"; res.iterations = it; return res; }
    Eigen::VectorXd dz = lu.solve(-r);
    if (lu.info() != Eigen::Success || !dz.allFinite()) { res.why = "linear solve failed"; res.iterations = it; return res; }
    for (int i = 0; i < n; ++i) u[i] += dz[i];
    Tx += dz[n];
    if (vert) Ty += dz[n + 1];
  }
  res.iterations = o.max_iterations;
  char why[160];  // %g: a residual near the tolerance must not print as 0.000000
  std::snprintf(why, sizeof why, "no convergence in %d Newton iterations (residual %.3g of the traction scale, tolerance %.3g)",
                o.max_iterations, res.residual, o.tol);
  res.why = why;
  return res;
}

}  // namespace gt::layer
