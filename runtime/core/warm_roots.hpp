// The roots of one boundary function (h_c, h_+ or h_-) for the material-point API: cold
// exactly as find_regions has always sought them (trig_roots, trig_roots_half_period), or
// warm from a certificate anchored at an earlier cold call, kept in 32 doubles of the
// caller's Workspace.
//
// Certificate (anchor polynomial A with simple roots a_j, a new polynomial h): with M2 >=
// max |A''|, each root gets a window W_j = [a_j − w_j, a_j + w_j], w_j = s_j/(2 M2), s_j = |A'(a_j)|
// less its rounding bound, on which |A'| >= d_j = s_j/2; m is a lower bound of |A| on the
// circle outside the windows (at the window edges from Taylor, 3 s_j²/(8 M2) − |A(a_j)|; in
// between from A at the split points of the cold root finder, which bracket every extremum;
// halved for safety). For h, D = |Δc0| + |(Δc1, Δc2)| + |(Δc3, Δc4)| >= max |h − A| and
// D1 = |(Δc1, Δc2)| + 2 |(Δc3, Δc4)| >= max |h' − A'|. If D + margin < m and D1 + margin < d_j,
// then |h| > margin outside the windows (no root, no near tangency: nothing there for the cold
// path to return) and h is strictly monotone on each W_j with the signs of A at its ends:
// exactly one root in each window, no root born or lost. The margin (2^23 eps Σ|c|) keeps h
// clear of every tolerance of trig_roots (tangency 8 eps Σ|c|, double-double below
// 2^22 eps Σ|c|), so the cold path would take the same, double, Halley route to each root;
// the warm path runs that same Halley iteration, started from the last two calls' roots
// extrapolated linearly (inside the window; else the last root). A function of degree 1 in its
// search variable has a closed-form certificate instead (warm_degree1), and Halley starts from
// its roots' closed form, α ± acos(−c0/ρ).
#pragma once
#include "runtime/core/trig_roots.hpp"

namespace gt::warm {

inline constexpr int kSlot = 37;  // doubles per boundary function

// The roots cold, as find_regions always did: half_period (the κ = 0, χ = 0 evaluation on
// [0, π)): trig_roots_half_period, or trig_roots reduced mod π when h is not π-periodic; else
// trig_roots. With slot non-null, anchors the certificate there (or marks it unusable).
// dropped: the root finder's bounded list of split points overflowed (a root may be lost).
int cold_roots(const TrigPoly2& c, bool half_period, double (&out)[kMaxTrigRoots], double* slot, bool& dropped);

// The same roots from the certificate in slot, refined for c; -1 (nothing written but
// scratch) when the certificate does not hold for c: then call cold_roots.
int warm_roots(const TrigPoly2& c, bool half_period, double (&out)[kMaxTrigRoots], double* slot);

}  // namespace gt::warm
