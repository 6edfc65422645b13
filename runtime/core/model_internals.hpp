// What the runtime, its tests and benchmarks reach below the public Model (gt/model.hpp), and
// no installed header shows: a model of given kernels, the pointwise integrand a quadrature
// integrates, and the one evaluation path with what failed.
#pragma once
#include <string>

#include "gt/model.hpp"
#include "runtime/core/law_kernels.hpp"
#include "runtime/core/point_failure.hpp"

namespace gt {

// The integrand of (3.17)–(3.18) at one state, evaluated direction by direction: what a
// quadrature method integrates. w(θ) = P · (integrand of the mode at θ), with the prefactor
// P = N(ν)/(2π² R (1+ν)) included, so that s = ∫_0^{2π} w dθ. Built by ModelInternals::pointwise.
class Pointwise {
 public:
  Mode mode(double theta) const;                          // the mode rule of MODEL.md §6
  void integrand(double theta, double* w) const;          // w[6] at θ, mode by the rule
  void integrand(double theta, Mode m, double* w) const;  // w[6] at θ with the mode given
  double prefactor() const { return P_; }
  double nu() const { return nu_; }

 private:
  friend struct ModelInternals;
  const LawKernels* law_ = nullptr;
  ContactParams cp_{};
  State q_{};
  double h_[15]{};
  double P_ = 0, nu_ = 0;
};

struct ModelInternals {
  // With kernels given explicitly (for example freshly generated ones); p.law is ignored.
  static Model with_kernels(ModelParams p, const LawKernels& law) { return Model(std::move(p), law); }
  static const LawKernels& kernels(const Model& m) { return m.law(); }
  // The pointwise integrand at state q (same checks on q as Model::evaluate()).
  static Pointwise pointwise(const Model& m, const State& q);
  // The one evaluation path (runtime/core/point.cpp) behind evaluate_point and evaluate:
  // J_leibniz (optional, with J) the Leibniz part of J; why (optional) what failed.
  static Status evaluate(const Model& m, const double* q, double* s, double* J, double* J_leibniz,
                         RegionBuffer* regions, PointInfo* info, Workspace* ws, bool allow_reduced,
                         detail::Failure* why) noexcept;
};

}  // namespace gt
