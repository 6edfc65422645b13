// Numerical quadrature of (3.17)–(3.18): the alternatives to the generated closed form that a
// user would otherwise write, for speed-against-error comparisons (verification/PERFORMANCE.md)
// and `shearband eval --method`. All integrate the pointwise law of the same generated law set
// (ModelInternals::pointwise); only the integration differs.
//
//   closed-form        generated region kernels (Model::evaluate); J generated, with Leibniz terms
//   gauss-kronrod:TOL  adaptive Gauss–Kronrod 15 (Boost.Math) on each contact-mode region
//   tanh-sinh:TOL      tanh–sinh (Boost.Math) on each contact-mode region
//   fixed:N            N equally spaced directions over the whole circle, no region splitting
//                      (midpoint rule; what a DEM-style fabric binning does)
//   multiprecision     the 50-digit reference of verification/ (runtime/methods, not here)
//
// The quadratures' J is by central differences of their own s (12 more evaluations of s, each
// with its own regions), step 1e-6 of the strain scale (see kFdRelStep in quadrature.cpp).
#pragma once
#include <string>

#include "gt/model.hpp"

namespace gt {

enum class Method { closed_form, gauss_kronrod, tanh_sinh, fixed, multiprecision };

struct MethodSpec {
  Method method = Method::closed_form;
  double tol = 1e-10;  // relative tolerance (gauss-kronrod, tanh-sinh), in [1e-16, 0.1]
  int n = 360;         // directions (fixed), in [4, 10^7]
  bool allow_reduced = true;  // closed-form: use the κ = 0, χ = 0 kernels where they apply

  // "closed-form", "closed-form-general" (never the κ = 0 variant), "gauss-kronrod[:tol]",
  // "tanh-sinh[:tol]", "fixed[:N]", "multiprecision". Throws std::invalid_argument naming the
  // offending text and the allowed forms and ranges.
  static MethodSpec parse(const std::string& text);
  std::string name() const;  // canonical text, parse(name()) == *this
  // How this method obtains J, in words (for output metadata).
  const char* tangent_source() const;
};

struct MethodResult {
  Response s{};
  Tangent J{};              // set when asked for
  double nu = 0;            // void ratio (3.25)
  long integrand_calls = 0; // pointwise evaluations used (0 for closed-form)
  bool converged = true;    // false when an adaptive rule reported an error above its tolerance
  double error_estimate = 0;  // the rule's own error estimate (adaptive rules), relative
};

// Evaluates with one of the double-precision methods (not multiprecision: see
// runtime/methods/evaluate_method.hpp). Same exceptions as Model::evaluate.
MethodResult evaluate_quadrature(const Model& model, const State& q, const MethodSpec& spec,
                                 bool with_tangent);

}  // namespace gt
