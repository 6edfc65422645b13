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
// Pieces of trig_roots for the warm start (runtime/core/warm_roots.cpp), which repeats
// trig_roots' top level with them and must give the same roots.
inline constexpr int kMaxSplitPoints = 160;
// out = c · 2^-e with max |out_k| in [1, 2) (exact); false for c ≡ 0 or a non-finite c.
bool trig_normalise(const TrigPoly2& c, TrigPoly2& out, int& e);
// The no-root shortcut of trig_roots on a normalised polynomial.
bool trig_no_roots(const TrigPoly2& n);
// The root finder on a normalised polynomial (no shortcut but its own), with the split points
// it used (ascending in [0, 2π), a superset of the extrema of n, with n there) and whether
// its bounded list of split points overflowed (a root may then be missing).
int trig_solve_normalised(const TrigPoly2& n, double (&out)[kMaxTrigRoots], double* split_x, double* split_v,
                          int& nsplit, bool& dropped);
// Its safeguarded Halley iteration for the root in [lo, hi] (h(lo) > 0 iff pos_lo), from x0.
double trig_refine_root(const TrigPoly2& n, double lo, double hi, bool pos_lo, double x0);
double trig_add_pi(double x);         // x + π rounded once as trig_roots does (0 when it reaches 2π)
double trig_wrap_negative(double r);  // r + 2π for r < 0 as trig_roots does (0 when it reaches 2π)
bool trig_zero_at_0(const TrigPoly2& n);  // n(0) = 0 exactly (then trig_roots returns 0 as a root)

// The same, with the split points always found by the subdivision fallback instead of the
// factorisation of h' (for tests of the fallback).
std::vector<double> trig_roots_subdivision(const TrigPoly2& c);
}  // namespace detail

}  // namespace gt
