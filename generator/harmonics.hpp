// Reduction of a trigonometric polynomial, written as a polynomial in c = cos θ and
// s = sin θ, to its harmonics:  w(θ) = a[0] + Σ_k a[k] cos kθ + b[k] sin kθ.
#pragma once
#include <vector>

#include "symbols.hpp"

namespace gen {

struct Harmonics {
  std::vector<GiNaC::ex> a, b;  // a[0..K], b[0..K]; b[0] = 0
  int degree() const { return static_cast<int>(a.size()) - 1; }
};

// Exact: substitutes c = (z + 1/z)/2, s = (z − 1/z)/(2i) and reads off the Laurent
// coefficients. Throws if e is not a polynomial in c, s of degree ≤ max_degree.
Harmonics to_harmonics(const GiNaC::ex& e, const Symbols& S, int max_degree);

}  // namespace gen
