// The homogeneous biaxial path before localisation (SHEARBAND.md §1): ε22 is stepped in
// compression, the lateral stress σ11 is held at its initial value (or ε11 held, the plane
// strain box), ε12 = ε21 = κ = 0; the void ratio follows (3.25) inside evaluate().
#pragma once
#include "runtime/analysis/limits.hpp"
#include "gt/model.hpp"

namespace gt {

enum class Lateral { sigma11_constant, eps11_constant };

struct PathState {
  double e11 = 0, e22 = 0;
  double gamma() const { return e11 - e22; }  // the shear strain of every axis, ε11 − ε22
  State q() const { return {e11, 0.0, 0.0, e22, 0.0, 0.0}; }
  Evaluation ev;
};

class BiaxialPath {
 public:
  explicit BiaxialPath(const Model& model, Lateral lateral = Lateral::sigma11_constant,
                       const IterationLimits& limits = {});
  double sigma11_initial() const { return sigma11_0_; }
  // The state at a given ε22: solves σ11(ε11, ε22) = σ11⁰ for ε11 by Newton on ∂σ11/∂ε11,
  // safeguarded by a bracket (bisection whenever Newton leaves it). `e11_guess` seeds it.
  // Throws IterationLimit (loop "path_newton") when limits.path_newton iterations do not solve it.
  PathState at_e22(double e22, double e11_guess) const;
  // The state at a given shear strain γ = ε11 − ε22 (solves for ε22 along the path): Newton on
  // the line ε11 = ε22 + γ, then, if that fails, a secant on ε22 over at_e22 states. Throws
  // IterationLimit ("path_newton" from at_e22, or "path_secant") when neither converges.
  PathState at_gamma(double gamma, const PathState& near) const;

 private:
  const Model& model_;
  Lateral lateral_;
  IterationLimits limits_;
  double sigma11_0_;
};

}  // namespace gt
