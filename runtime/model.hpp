// The constitutive model at one state: stress, couple stress, consistent tangent, regions.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "runtime/params.hpp"

namespace gt {

// q = (ε11, ε12, ε21, ε22, κ1, κ2), s = (σ11, σ12, σ21, σ22, μ1, μ2).
using State = std::array<double, 6>;
using Response = std::array<double, 6>;
using Tangent = std::array<std::array<double, 6>, 6>;  // J[i][j] = ∂s_i/∂q_j

enum class Mode { none = 0, slide_plus = 1, slide_minus = 2, stick = 3 };
const char* mode_name(Mode m);  // "none", "slide+", "slide-", "stick"

struct Region {
  double from;  // rad, in [0, 2π)
  double to;    // rad, from < to <= from + 2π (a region may straddle θ = 0)
  Mode mode;
};

// One contact direction: mode by the rule of MODEL.md §6, relative motion (3.14)–(3.16) and
// forces (3.1)–(3.5), all from the generated law set (the law lives in generator/laws.cpp only).
struct Contact {
  Mode mode = Mode::none;
  double du_n = 0, du_t = 0, dw = 0;  // relative displacements and rotation
  double f_n = 0, f_t = 0, M = 0;     // normal, tangential force [N] and moment [N m]
};

struct Evaluation {
  Response s{};
  Tangent J{};
  Tangent J_leibniz{};          // the part of J from moving region boundaries (diagnostic)
  std::vector<Region> regions;  // cover the circle, adjacent regions differ in mode
  double nu = 0.0;              // void ratio at this state, (3.25)
  bool reduced_kernel = false;  // true when the κ = 0, χ = 0 kernel variant was used
};

// The natural scale of the blocks of J: max |∂σ/∂ε| (C). ∂σ/∂κ and ∂μ/∂ε are of order R·C,
// ∂μ/∂κ of order R²·C, since κ and μ carry one length (R) each; used to measure errors.
double block_scale(const Tangent& J, double R);

struct LawKernels;
class Model;

// The integrand of (3.17)–(3.18) at one state, evaluated direction by direction: what a
// quadrature method integrates. w(θ) = P · (integrand of the mode at θ), with the prefactor
// P = N(ν)/(2π² R (1+ν)) included, so that s = ∫_0^{2π} w dθ. Built by Model::pointwise.
class Pointwise {
 public:
  Mode mode(double theta) const;                       // the mode rule of MODEL.md §6
  void integrand(double theta, double* w) const;       // w[6] at θ, mode by the rule
  void integrand(double theta, Mode m, double* w) const;  // w[6] at θ with the mode given
  double prefactor() const { return P_; }
  double nu() const { return nu_; }

 private:
  friend class Model;
  const LawKernels* law_ = nullptr;
  ContactParams cp_{};
  State q_{};
  double h_[15]{};
  double P_ = 0, nu_ = 0;
};
// The generated law set of that name; throws std::invalid_argument listing the known ones.
const LawKernels& find_law(const std::string& name);

class Model {
 public:
  explicit Model(ModelParams p);  // validates p; kernels of the law named by p.law
  // With kernels given explicitly (for example freshly generated ones); p.law is ignored.
  Model(ModelParams p, const LawKernels* law);
  const ModelParams& params() const { return p_; }
  // Throws std::domain_error when the state's void ratio (3.25) leaves the range of (3.23).
  // allow_reduced = false forces the general kernels even where κ = 0 and χ = 0.
  Evaluation evaluate(const State& q, bool with_tangent = true, bool allow_reduced = true) const;
  // The contact of direction θ (rad) at state q.
  Contact contact(const State& q, double theta) const;
  // The contact-mode regions over the whole circle [0, 2π) (general path, no kernels):
  // what a quadrature over the regions needs. Same checks on q as evaluate().
  std::vector<Region> regions(const State& q) const;
  // The pointwise integrand at state q (same checks on q as evaluate()).
  Pointwise pointwise(const State& q) const;

 private:
  ModelParams p_;
  ContactParams cp_;
  const LawKernels* law_;
  // Checks q and returns ν (3.25); throws as documented at evaluate().
  double checked_void_ratio(const State& q) const;
};

}  // namespace gt
