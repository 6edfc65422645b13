// One load level of the layer (layer.hpp): Newton's method on the bordered system
//   F(u) − T_x e_top,x − T_y e_top,y = 0 (free dofs),   u_i = 0 (fixed dofs),   c(u) = target
// with T_x an unknown and c either the tangential jump u_x(H/2) (Control::jump) or the centre
// shear strain γ(0) (Control::centre_gamma). Loading::vertical (the paper's (ii), spec.hpp):
// T_y is a second unknown, c(u) under Control::jump is the vertical jump Δ2 = s·u_x + c·u_y at
// y = H/2, and the extra row T_x cos θ_B − T_y sin θ_B = t1 holds the global horizontal traction.
// Exact tangent, Eigen SparseLU, a bounded loop.
#pragma once
#include <string>
#include <vector>

#include "runtime/layer/layer.hpp"

namespace gt::layer {

struct NewtonOptions {
  int max_iterations = 25;
  double tol = 1e-10;  // ‖force residual‖_∞ ≤ tol · traction scale
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  double residual = 0;  // ‖force residual‖_∞ / traction scale at the last iterate
  Status status = Status::ok;
  std::string why;      // empty when converged
};

struct LoadLevel {
  Control control = Control::jump;
  double target = 0;  // U [m] or γ(0)
  double Ty = 0;      // normal traction held
  double scale = 1;   // traction scale of the residual test [N/m]
  Loading loading = Loading::tangential;
  double t1 = 0;      // Loading::vertical: the global horizontal traction held [N/m] (Ty: the start iterate)
};

// u (size ndof) and Tx: in, the start iterate; out, the solution (unchanged if not converged).
// Ty (Loading::vertical, may be null: start from load.Ty): the same for the normal traction.
NewtonResult solve_level(Layer& L, std::vector<double>& u, double& Tx, const LoadLevel& load, const NewtonOptions& o,
                         double* Ty = nullptr);
// The global vertical jump Δ2 = u_x sin θ_B + u_y cos θ_B at y = H/2 (u = 0 at y = −H/2).
double vertical_jump(const Layer& L, const std::vector<double>& u);

// The dofs held at zero: u_x, u_y at y = −H/2, and ω at both ends when rough.
std::vector<int> fixed_dofs(const Layer& L);
inline int top_ux(const Layer& L) { return 3 * (L.nodes() - 1) + 0; }
inline int top_uy(const Layer& L) { return 3 * (L.nodes() - 1) + 1; }

}  // namespace gt::layer
