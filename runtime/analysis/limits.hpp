// Bounds of the solver's iterations, and how reaching one is reported.
//
// Every loop of the solver whose trip count depends on convergence has an explicit bound here
// (the defaults are far above what converging iterations need: the tests of the default scenes
// never come near them). Reaching a bound is never silent: a refinement that cannot give an
// answer throws IterationLimit; a march that can stop with a partial but valid result (the
// homogeneous path of the bifurcation curve, the minimiser over the inclination, the band
// evolution) records a LimitHit next to its result. `shearband run` reports either as the case
// status "iteration_limit" in summary.json, with the loop, its bound and where it was reached,
// and counts the case as failed (exit status 3).
#pragma once
#include <stdexcept>
#include <string>
#include <utility>

namespace gt {

struct IterationLimits {
  int path_newton = 100;      // biaxial.cpp: safeguarded Newton for σ11 = σ11⁰ at one state
  int path_secant = 100;      // biaxial.cpp: secant fallback of at_gamma (each trial a Newton solve)
  int onset_brent = 200;      // onset.cpp: Brent's zero finder refining one crossing
  int onset_bisection = 200;  // onset.cpp: bisection on the band predicate refining one crossing
  int minimiser = 200;        // curve.cpp: Brent's minimiser of the onset over the inclination
  long band_steps = 0;        // band_evolution.cpp: band evolution steps; 0 = automatic: the steps
                              // needed from the onset to band_gamma_stop at the smallest step, + 100
};

// Which loop reached its bound, the bound, and where (the state or bracket it was working on).
struct LimitHit {
  std::string loop;  // "path_newton", "path_secant", "onset_brent", "onset_bisection",
                     // "minimiser", "band_steps", "companion_schur"
  long limit = 0;    // the bound reached (= the iterations done)
  std::string where;
  std::string message() const {
    return "iteration limit: " + loop + " reached its bound of " + std::to_string(limit) + " iterations (" + where +
           ")";
  }
};

struct IterationLimit : std::runtime_error {
  explicit IterationLimit(LimitHit h) : std::runtime_error(h.message()), hit(std::move(h)) {}
  LimitHit hit;
};

}  // namespace gt
