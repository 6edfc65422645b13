// Real roots on the circle of a trigonometric polynomial of degree <= 2:
//   h(θ) = c[0] + c[1] cos θ + c[2] sin θ + c[3] cos 2θ + c[4] sin 2θ.
// These are the boundary functions h_c, h_+, h_- of MODEL.md §6.
#pragma once
#include <array>
#include <vector>

namespace gt {

using TrigPoly2 = std::array<double, 5>;

// Value and θ-derivative of h at θ.
double trig_eval(const TrigPoly2& c, double theta);
double trig_deriv(const TrigPoly2& c, double theta);

// All real roots of h in [0, 2π), ascending, each polished to full double accuracy where it
// is well conditioned. Robust to: double roots (a tangency is returned once, or as a close
// pair when h crosses), pairs of roots closer than 1e-12, roots at 0 = 2π (returned as 0),
// leading coefficients that vanish (degree drop) and h ≡ 0 or h without roots (empty).
// Spurious extra roots are harmless to callers (they classify by evaluating criteria
// between roots); a missed sign change is not, so the routine errs on the side of returning.
std::vector<double> trig_roots(const TrigPoly2& c);

}  // namespace gt
