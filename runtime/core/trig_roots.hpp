// Real roots on the circle of a trigonometric polynomial of degree <= 2:
//   h(θ) = c[0] + c[1] cos θ + c[2] sin θ + c[3] cos 2θ + c[4] sin 2θ.
// These are the boundary functions h_c, h_+, h_- of MODEL.md §6.
#pragma once
#include <array>
#include <vector>

namespace gt {

using TrigPoly2 = std::array<double, 5>;

// Value and θ-derivative of h at θ. Evaluated in double; when the result is below its
// rounding-error bound (4 eps Σ|c_k|, e.g. at the midpoint of a 1e-12 wide region) it is
// recomputed in double-double (~1e-31 Σ|c_k|), so its sign is that of the exact h.
double trig_eval(const TrigPoly2& c, double theta);
double trig_deriv(const TrigPoly2& c, double theta);

// An angle with its sine and cosine (and those of 2θ), computed once, for evaluating several
// polynomials at the same θ. trig_eval(c, TrigAngle(θ)) is bit for bit trig_eval(c, θ).
struct TrigAngle {
  explicit TrigAngle(double theta);
  double theta, S, C, S2, C2;
};
double trig_eval(const TrigPoly2& c, const TrigAngle& a);
double trig_deriv(const TrigPoly2& c, const TrigAngle& a);

// All real roots of h in [0, 2π), ascending, each polished to full double accuracy where it
// is well conditioned. Robust to: double roots (a tangency is returned once, or as a close
// pair when h crosses), pairs of roots closer than 1e-12, roots at 0 = 2π (returned as 0),
// leading coefficients that vanish (degree drop) and h ≡ 0 or h without roots (empty).
// Spurious extra roots are harmless to callers (they classify by evaluating criteria
// between roots); a missed sign change is not, so the routine errs on the side of returning.
//
// Roots are those of the polynomial with exactly the given double coefficients: every sign
// change is bracketed and solved, with h in double-double wherever |h'| is small, so a simple
// root is accurate to ~4 eps Σ|c|/|h'(root)| (double path) or a couple of ulp, and the two
// roots of an exactly representable pair 1e-12 apart are both returned to about an ulp. A
// tangency (|h| <= 8 eps Σ|c| at an extremum, no sign change) is returned once. A root just
// below 2π is returned as is (2π − tiny); non-finite coefficients give an empty result.
// Invariant under scaling c by powers of two (bit for bit).
std::vector<double> trig_roots(const TrigPoly2& c);

// The same roots without allocating: written to out[0, n) ascending, n returned. No input
// gives more than kMaxTrigRoots roots (at most one per split point, of which there are at
// most 160, plus a root at 0).
inline constexpr int kMaxTrigRoots = 168;
int trig_roots(const TrigPoly2& c, double (&out)[kMaxTrigRoots]);

// For h of period π (c[1] == c[2] == 0): its roots in [0, π), ascending (those in [π, 2π) are
// these plus π). Solved as a polynomial of degree 1 in φ = 2θ, the same way trig_roots does
// for such h. Returns -1 (and writes nothing) when c[1] or c[2] is not zero.
int trig_roots_half_period(const TrigPoly2& c, double (&out)[kMaxTrigRoots]);

namespace detail {
// The same, with the split points always found by the subdivision fallback instead of the
// factorisation of h' (for tests of the fallback).
std::vector<double> trig_roots_subdivision(const TrigPoly2& c);
}  // namespace detail

}  // namespace gt
