// Real roots on the circle of h(θ) = c0 + c1 cos θ + c2 sin θ + c3 cos 2θ + c4 sin 2θ.
//
// Method (see trig_roots.hpp for the contract):
//
//  1. Normalise c by a power of two (exact, so the answer is scale invariant bit for bit).
//     Two shortcuts, both giving what the general method gives:
//       - no root: |c0| > |(c1, c2)| + |(c3, c4)| + 32 eps Σ|c| bounds |h| away from 0 by more
//         than the tangency tolerance and the evaluation error (no_roots below);
//       - period π (c1 = c2 = 0): h is c0 + c3 cos φ + c4 sin φ in φ = 2θ, degree 1 on the
//         circle of φ, solved by the same steps; θ = φ/2 (exact) and θ + π.
//
//  2. Split points. Between two consecutive local extrema h is monotone, so it has at most one
//     root there and a sign change brackets it. The extrema are the sign changes of g = h', a
//     trigonometric polynomial of degree <= 2 with no constant term. Any *superset* of the
//     extrema works as split points (h is monotone on every sub-arc of a monotone arc), so
//     extra points are harmless and the method errs on the side of adding them.
//       - degree 1: the extremum points atan2(c2, c1) and atan2(−c2, −c1) (h there from the
//         point ±(c1, c2)/ρ itself).
//       - degree 2: g is factored into two degree-1 trigonometric polynomials by the pencil of
//         conics: on the unit circle (x, y) = (cos θ, sin θ), g equals the quadratic form
//         Q_λ(x, y, w) = g(x, y, w) − λ(x² + y² − w²) for every λ. For a root λ of the real
//         cubic det M(λ) = 0, Q_λ is a pair of lines, g = L1·L2 on the circle, and the roots of
//         g are the intersections of two lines with the circle (closed form). Errors in λ do
//         not change Q_λ on the circle, only how exactly rank 2 M(λ) is. The isolated λ is
//         used (a near double λ means a near double root of g). Each candidate, computed as
//         a point on the circle (its angle by atan2), is polished by Newton on g, the first
//         evaluation at that point (no sine or cosine); a nearly tangent line (near double root of g) is resolved by locating
//         the extremum of g (Newton on g' = h'') and the quadratic model there.
//       - if that fails (no usable λ, or Newton does not converge from a well separated
//         candidate), subdivision of the circle with Taylor exclusion bounds.
//
//  3. h at the split points; values too small to trust in double (|h| < 2^20 · error bound)
//     are re-evaluated in double-double, so a near tangency is decided on the exact
//     polynomial given by the double coefficients.
//
//  4. One root per arc with a strict sign change: safeguarded Halley (double) from a
//     half-cosine model of the arc (exact for degree 1); roots with small |h'| are then polished by Newton with h
//     in double-double. An arc ending at a split point with a tiny |h| (two roots very close
//     to an extremum, e.g. 1e-12 apart) is solved entirely in double-double, starting from
//     the quadratic model at the extremum. A split point with |h| ≤ 8 eps·Σ|c| and no sign
//     change next to it is returned as a tangency (double root), once. Every other root is
//     bracketed by a strict sign change, so roots alternate the sign of h by construction.
//     The arc through θ = 0 is solved on [x_last − 2π, x_0] (roots just above 0 keep their
//     relative precision); a root at exactly 0 (h(0) = 0 exactly) is returned as 0, once.
//
// Cost (bench_kernels' boundary functions, one core): the no-root certificate ~10 ns; period
// π with roots ~0.25 µs (4 roots); degree 2 with roots ~0.45 µs (about 2 evaluations, i.e.
// sin/cos, per root, 4 atan2 and a cubic for the split points). The double-double paths
// (~0.2 µs per evaluation) only near small |h'|. No allocation (fixed arrays).
#include "runtime/core/trig_roots.hpp"

#include "runtime/core/double_double.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace gt {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();  // 2^-52
constexpr double kPi = 0x1.921fb54442d18p+1;
constexpr double kTwoPiHi = 0x1.921fb54442d18p+2;  // fl(2π), 2π − kTwoPiHi = kTwoPiLo
constexpr double kTwoPiLo = 0x1.1a62633145c07p-52;

using namespace dd;  // two_sum, two_prod, add, mul, neg, sincos_dd (runtime/core/double_double.hpp)

// h(θ) and h'(θ) in double-double, rounded to double (full relative accuracy down to
// |h| ~ 1e-31 Σ|c|).
void eval_dd(const TrigPoly2& c, double x, double& h, double& h1) {
  DD S, C;
  sincos_dd(x, S, C);
  const DD C2 = add(mul(C, C), neg(mul(S, S)));
  DD S2 = mul(S, C);
  S2.hi *= 2.0, S2.lo *= 2.0;
  DD v = mul(C, c[1]);
  v = add(v, mul(S, c[2]));
  v = add(v, mul(C2, c[3]));
  v = add(v, mul(S2, c[4]));
  v = add(v, c[0]);
  DD d = mul(C, c[2]);
  d = add(d, mul(S, -c[1]));
  d = add(d, mul(C2, 2.0 * c[4]));
  d = add(d, mul(S2, -2.0 * c[3]));
  h = v.hi + v.lo;
  h1 = d.hi + d.lo;
}

// ---------------------------------------------------------------- double evaluation
struct Ev {
  double h, d1, d2, d3;  // h, h', h'', h'''
};

// h and its derivatives from C = cos x, S = sin x.
inline Ev eval_cs(const TrigPoly2& c, double C, double S) {
  const double S2 = 2.0 * S * C, C2 = (C - S) * (C + S);
  Ev e;
  e.h = c[0] + c[1] * C + c[2] * S + c[3] * C2 + c[4] * S2;
  e.d1 = (c[2] * C - c[1] * S) + 2.0 * (c[4] * C2 - c[3] * S2);
  e.d2 = -(c[1] * C + c[2] * S) - 4.0 * (c[3] * C2 + c[4] * S2);
  e.d3 = (c[1] * S - c[2] * C) + 8.0 * (c[3] * S2 - c[4] * C2);
  return e;
}
inline Ev eval(const TrigPoly2& c, double x) { return eval_cs(c, std::cos(x), std::sin(x)); }

// acos(x) / π to ~2e-5, for initial guesses only (Abramowitz & Stegun 4.4.45).
inline double acos_over_pi_approx(double x) {
  const double a = std::abs(x);
  const double r = std::sqrt(1.0 - a) * (1.5707288 + a * (-0.2121144 + a * (0.0742610 - 0.0187293 * a)));
  return (x >= 0 ? r : kPi - r) * (1.0 / kPi);
}

inline double sgn(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

// A split point: x in [0, 2π) (after normalisation), h(x) and h''(x).
struct Pt {
  double x, v, h2;
};

// Small fixed-capacity vector (no allocation on the hot path).
template <class T, int N>
struct SmallVec {
  T a[N];
  int n = 0;
  bool dropped = false;  // a push found the vector full (a split point, hence maybe a root, lost)
  void push(const T& t) {
    if (n < N) a[n++] = t;
    else dropped = true;
  }
};

class Solver {
 public:
  explicit Solver(const TrigPoly2& c) : c_(c), deg2_(c[3] != 0.0 || c[4] != 0.0) {
    double l1 = 0, lg = 0;
    for (int k = 0; k < 5; ++k) l1 += std::abs(c_[k]);
    lg = std::abs(c_[1]) + std::abs(c_[2]) + 2.0 * (std::abs(c_[3]) + std::abs(c_[4]));
    E_ = 4.0 * kEps * l1;        // bound on the rounding error of h in double
    Eg_ = 4.0 * kEps * lg;       // same for g = h'
    Vdd_ = 0x1p20 * E_;          // below: decide in double-double
    Tt_ = 2.0 * E_;              // tangency tolerance (8 eps Σ|c|)
    Tdd_ = 0x1p-100 * l1;        // rounding level of the double-double evaluation
    tau_dd_ = l1 * 0x1p-4;       // |h'(root)| below: polish the root in double-double
  }

  // Writes the roots to out (at most pts_ capacity + 1 <= kMaxTrigRoots), returns how many.
  int run(bool force_subdivision, double* out) {
    const bool deg2 = c_[3] != 0.0 || c_[4] != 0.0;
    if (!deg2 && c_[1] == 0.0 && c_[2] == 0.0) return 0;  // constant (h ≡ 0 included)
    // |c0| > 2 Σ_{k>=1} |c_k|: |h| >= |c0|/2, no root and no tangency. (Also where the other
    // coefficients are subnormal after the normalisation, e.g. {66, 6e-322, 0, 3e-322, 0}: the
    // subdivision's rounding bounds underflow there and it would not terminate.)
    if (std::abs(c_[0]) > 2.0 * (std::abs(c_[1]) + std::abs(c_[2]) + std::abs(c_[3]) + std::abs(c_[4]))) return 0;
    if (force_subdivision) {
      splits_subdivide();
    } else if (deg2) {
      if (!splits_pencil()) {
        pts_.n = 0;
        splits_subdivide();
      }
    } else {
      // The extrema: the maximum at (cos, sin) = (c1, c2)/ρ, the minimum opposite; h and h''
      // there from that point (no sine or cosine to evaluate), the angle by atan2.
      const double rho = std::sqrt(c_[1] * c_[1] + c_[2] * c_[2]);  // c normalised: no overflow
      const double C = c_[1] / rho, S = c_[2] / rho;
      add_point_cs(std::atan2(c_[2], c_[1]), C, S);    // maximum
      add_point_cs(std::atan2(-c_[2], -c_[1]), -C, -S);  // minimum (not α + π: that rounds once more)
    }
    return finish(out);
  }

  // After run(): the split points (normalised, sorted, distinct) with h there, and whether
  // the bounded list of them overflowed.
  int split_points(double* x, double* v) const {
    for (int k = 0; k < nsplit_; ++k) x[k] = pts_.a[k].x, v[k] = pts_.a[k].v;
    return nsplit_;
  }
  bool dropped() const { return pts_.dropped; }
  // The root finder's safeguarded Halley iteration on [lo, hi], for refining a root (warm start).
  double refine(double lo, double hi, bool pos_lo, double x0) {
    double dh;
    return halley(lo, hi, pos_lo, x0, dh);
  }

 private:
  TrigPoly2 c_;
  bool deg2_;
  double E_, Eg_, Vdd_, Tt_, Tdd_, tau_dd_;
  // A near-triple zero of h' leaves ~2 split points per dyadic level of the subdivision (some 60;
  // fuzz_regions found one with more than 32): room for all of them, with margin.
  static constexpr int kMaxPts = 160;
  static_assert(kMaxPts + 1 <= kMaxTrigRoots, "finish() returns at most one root per split point, plus 0");
  SmallVec<Pt, kMaxPts> pts_;
  int nsplit_ = 0;  // split points kept by finish()
  bool pencil_ok_ = true;

  void add_point(double x) {
    const Ev e = eval(c_, x);
    pts_.push({x, e.h, e.d2});
  }
  // A split point at angle x given (C, S) ≈ (cos x, sin x) to a few ulp, as an extremum of h
  // (or a root of g = h') is computed algebraically: h there is flat, so the value differs
  // from h(x) by far less than its rounding error.
  void add_point_cs(double x, double C, double S) {
    const Ev e = eval_cs(c_, C, S);
    pts_.push({x, e.h, e.d2});
  }

  // Newton on g = h' from x0; pushes the result (or the last iterate if Newton does not
  // converge). Returns whether it converged.
  bool polish_g(double x0) { return polish_g(x0, std::cos(x0), std::sin(x0)); }
  // The same, with cos x0, sin x0 given (to a few ulp) for the first evaluation.
  bool polish_g(double x0, double C0, double S0) {
    double x = x0;
    for (int it = 0; it < 8; ++it) {
      const Ev e = it == 0 ? eval_cs(c_, C0, S0) : eval(c_, x);
      const double g = e.d1, g1 = e.d2;
      if (std::abs(g) <= Eg_) {
        pts_.push({x, e.h, e.d2});
        return true;
      }
      const double step = -g / g1;
      if (!(std::abs(step) <= 0.05)) {
        pts_.push({x, e.h, e.d2});
        return false;
      }
      // Newton's next error ≈ |g''/(2g')| step²; when negligible, take the step and
      // Taylor-update h and h'' instead of evaluating again.
      if (std::abs(e.d3 / (2.0 * g1)) * step * step <= 1e-18) {
        pts_.push({x + step, e.h + step * (g + 0.5 * g1 * step), g1 + e.d3 * step});
        return true;
      }
      x += step;
    }
    add_point(x);
    return false;
  }

  // A near double root of g near psi0: locate the extremum of g (root of g' = h''), then
  // either two roots from the quadratic model there, or none. All points found are pushed.
  void cluster_g(double psi0, double maxstep) {
    double psi = psi0;
    Ev e = eval(c_, psi);
    for (int it = 0; it < 12; ++it) {
      const double step = -e.d2 / e.d3;
      if (!(std::abs(step) <= maxstep)) break;
      psi += step;
      e = eval(c_, psi);
      if (std::abs(step) <= 1e-15) break;
    }
    pts_.push({psi, e.h, e.d2});
    const double g = e.d1, gpp = e.d3;
    if (g * gpp < 0) {
      const double t = std::sqrt(-2.0 * g / gpp);
      const int before = pts_.n;
      polish_g(psi - t);
      if (pts_.n > before && !(pts_.a[pts_.n - 1].x < psi)) add_point(psi - t);
      const int mid = pts_.n;
      polish_g(psi + t);
      if (pts_.n > mid && !(pts_.a[pts_.n - 1].x > psi)) add_point(psi + t);
    }
  }

  // Roots of the line a0 x + a1 y + a2 = 0 on the unit circle, as candidates for roots of g.
  void line_candidates(const double a[3]) {
    const double s = std::max({std::abs(a[0]), std::abs(a[1]), std::abs(a[2])});
    if (!(s > 0)) return;
    const double inv = 1.0 / s, a0 = a[0] * inv, a1 = a[1] * inv, a2 = a[2] * inv;
    const double rho = std::sqrt(a0 * a0 + a1 * a1);  // no over/underflow after scaling
    if (!(rho > 0)) return;
    const double kappa = -a2 / rho;
    if (!(std::abs(kappa) <= 1.0 + 1e-6)) return;
    // The line meets the circle at κ u ± sqrt(1 − κ²) u⊥, u = (a0, a1)/ρ, u⊥ = (−u_y, u_x):
    // at the angles ψ0 ± β, ψ0 = arg u (κ >= 0) or arg u + π, β = acos|κ|.
    const double ak = std::min(std::abs(kappa), 1.0);
    const double sb = std::sqrt((1.0 - ak) * (1.0 + ak));  // sin β
    if (sb > 9.999998333333417e-4) {  // β > 1e-3 (sin β > sin 1e-3)
      // Well separated simple roots of g: Newton must converge, or the factorisation is off.
      // The first evaluation at the intersection points themselves (no sine or cosine).
      const double ux = a0 / rho, uy = a1 / rho, k = std::copysign(ak, kappa);
      const double Cm = k * ux + sb * uy, Sm = k * uy - sb * ux;  // ψ0 − β
      const double Cp = k * ux - sb * uy, Sp = k * uy + sb * ux;  // ψ0 + β
      if (!polish_g(std::atan2(Sm, Cm), Cm, Sm)) pencil_ok_ = false;
      if (!polish_g(std::atan2(Sp, Cp), Cp, Sp)) pencil_ok_ = false;
    } else {
      const double phi = std::atan2(a1, a0);
      cluster_g(kappa >= 0 ? phi : phi + kPi, 1e-2);
    }
  }

  // Split points from the factorisation g = L1·L2 (pencil of conics). False on failure.
  bool splits_pencil() {
    // g = d1 cos + d2 sin + d3 cos2 + d4 sin2 (no constant term); conic matrix
    // M(λ) = [[d3−λ, d4, e], [d4, −d3−λ, f], [e, f, λ]], e = d1/2, f = d2/2.
    const double d3 = 2.0 * c_[4], d4 = -2.0 * c_[3];
    const double e = 0.5 * c_[2], f = -0.5 * c_[1];
    // det M(λ) = −(λ³ + Pλ + Q).
    const double P = e * e + f * f - d3 * d3 - d4 * d4;
    const double Q = d3 * (e * e - f * f) + 2.0 * d4 * e * f;
    double lam[3];
    int nl = 0;
    const double D = 0.25 * Q * Q + (P / 3.0) * (P / 3.0) * (P / 3.0);
    if (D > 0) {
      const double A = -0.5 * Q - std::copysign(std::sqrt(D), Q);
      const double u = std::cbrt(A);
      lam[nl++] = u != 0 ? u - P / (3.0 * u) : 0.0;
    } else {
      const double r = std::sqrt(std::max(-P / 3.0, 0.0));
      if (r == 0) {
        lam[nl++] = 0.0;
      } else {
        const double ca = std::clamp(-0.5 * Q / (r * r * r), -1.0, 1.0);
        const double ph = std::acos(ca);
        const double l0 = 2 * r * std::cos(ph / 3.0);  // the largest root, >= 0
        // The other two solve λ² + l0 λ + (l0² + P) = 0 (the roots sum to zero).
        const double sq = std::sqrt(std::max(-3.0 * l0 * l0 - 4.0 * P, 0.0));
        const double l1 = -0.5 * (l0 + sq);                           // smallest
        const double l2 = l1 != 0 ? (l0 * l0 + P) / l1 : 0.0;         // middle
        if (l0 - l2 >= l2 - l1) lam[0] = l0, lam[1] = l1;
        else lam[0] = l1, lam[1] = l0;
        lam[2] = l2;
        nl = 3;
      }
    }
    for (int k = 0; k < nl; ++k) {
      double L = lam[k];
      for (int it = 0; it < 2; ++it) {  // Newton polish on the cubic
        const double fv = (L * L + P) * L + Q, fd = 3.0 * L * L + P;
        if (fd != 0) L -= fv / fd;
      }
      if (!std::isfinite(L)) continue;
      if (factor_and_split(L, d3, d4, e, f)) return true;
      pts_.n = 0;
    }
    return false;
  }

  bool factor_and_split(double L, double d3, double d4, double e, double f) {
    const double M[3][3] = {{d3 - L, d4, e}, {d4, -d3 - L, f}, {e, f, L}};
    // adj(M) = −(l×m)(l×m)^T / 4 for M = (l m^T + m l^T)/2 (real lines: −B_ii >= 0).
    double B[3][3];
    B[0][0] = M[1][1] * M[2][2] - M[1][2] * M[1][2];
    B[1][1] = M[0][0] * M[2][2] - M[0][2] * M[0][2];
    B[2][2] = M[0][0] * M[1][1] - M[0][1] * M[0][1];
    B[0][1] = B[1][0] = M[0][2] * M[1][2] - M[0][1] * M[2][2];
    B[0][2] = B[2][0] = M[0][1] * M[1][2] - M[0][2] * M[1][1];
    B[1][2] = B[2][1] = M[0][1] * M[0][2] - M[0][0] * M[1][2];
    int i = 0;
    for (int k = 1; k < 3; ++k)
      if (-B[k][k] > -B[i][i]) i = k;
    double scale = 0;
    for (int r = 0; r < 3; ++r)
      for (int s = 0; s < 3; ++s) scale = std::max(scale, std::abs(M[r][s]));
    if (!(-B[i][i] > 1e-300 + 1e-30 * scale * scale)) return false;
    const double beta = std::sqrt(-B[i][i]);
    const double p[3] = {B[0][i] / beta, B[1][i] / beta, B[2][i] / beta};
    // C = M + [p]_× = l m^T (rank 1).
    const double C[3][3] = {{M[0][0], M[0][1] + p[2], M[0][2] - p[1]},
                            {M[1][0] - p[2], M[1][1], M[1][2] + p[0]},
                            {M[2][0] + p[1], M[2][1] - p[0], M[2][2]}};
    int bi = 0, bj = 0;
    for (int r = 0; r < 3; ++r)
      for (int s = 0; s < 3; ++s)
        if (std::abs(C[r][s]) > std::abs(C[bi][bj])) bi = r, bj = s;
    if (!std::isfinite(C[bi][bj]) || C[bi][bj] == 0) return false;
    const double l1[3] = {C[0][bj], C[1][bj], C[2][bj]};
    const double l2[3] = {C[bi][0], C[bi][1], C[bi][2]};
    pencil_ok_ = true;
    line_candidates(l1);
    line_candidates(l2);
    if (!pencil_ok_) return false;
    // g changes sign at least twice: at least two distinct candidates are required.
    int distinct = 0;
    for (int k = 0; k < pts_.n && distinct < 2; ++k) {
      if (!std::isfinite(pts_.a[k].x) || !std::isfinite(pts_.a[k].v)) return false;
      if (k == 0 || std::abs(pts_.a[k].x - pts_.a[0].x) > 1e-12) ++distinct;
    }
    return distinct >= 2;
  }

  // Fallback: the sign changes of g by subdivision with Taylor exclusion bounds. On [m − r,
  // m + r], |g − g(m) − g'(m)(θ − m)| <= M2 r²/2 and |g' − g'(m)| <= M2 r with M2 >= max|g''|:
  // an interval is dropped when g cannot vanish on it, or when g is monotone there and has no
  // sign change at its ends; what survives down to r ~ 1e-9 (a near double root of g) becomes a
  // split point. Complete up to rounding; costs some 100 evaluations.
  void splits_subdivide() {
    const double M2 = std::abs(c_[1]) + std::abs(c_[2]) + 8.0 * (std::abs(c_[3]) + std::abs(c_[4]));
    const double Eg2 = 2.0 * Eg_;  // rounding bound for g' = h''
    struct Iv {
      double a, b;
    };
    Iv stack[128];
    int ns = 0;
    double run_b = -1.0, run_g = 0;  // the current run of unresolved intervals
    Pt run_last{};
    constexpr int kStart = 16;
    for (int k = kStart - 1; k >= 0; --k) stack[ns++] = {kTwoPiHi * k / kStart, kTwoPiHi * (k + 1) / kStart};
    // An explicit bound on the visits (a bisection tree to r ~ 1e-9 has ~28 levels; the few
    // near-double roots of g need ~100 visits). Past it every interval left becomes a split
    // point at its midpoint (up to the capacity of the list): extra split points are harmless.
    constexpr int kMaxVisits = 20000;
    for (int visits = 0; ns > 0; ++visits) {
      const Iv iv = stack[--ns];
      const double m = 0.5 * (iv.a + iv.b), r = 0.5 * (iv.b - iv.a);
      const Ev e = eval(c_, m);
      if (visits >= kMaxVisits) {
        pts_.push({m, e.h, e.d2});
        continue;
      }
      if (std::abs(e.d1) > std::abs(e.d2) * r + 0.5 * M2 * r * r + Eg_) continue;  // g ≠ 0
      if (std::abs(e.d2) > M2 * r + Eg2) {  // g monotone on the interval
        const double ga = eval(c_, iv.a).d1, gb = eval(c_, iv.b).d1;
        if (ga == 0) add_point(iv.a);
        if (sgn(ga) * sgn(gb) < 0) {  // (not ga * gb: the product of tiny values underflows to 0)
          double lo = iv.a, hi = iv.b;
          for (int it = 0; it < 200 && hi - lo > 4 * kEps * std::max(1.0, hi); ++it) {
            const double x = 0.5 * (lo + hi), gx = eval(c_, x).d1;
            if (gx == 0) lo = hi = x;
            else if (sgn(gx) == sgn(ga)) lo = x;
            else hi = x;
          }
          polish_g(0.5 * (lo + hi));
        }
        continue;
      }
      if (r < 1e-9 || ns + 2 > 128) {
        // Unresolved: g and g' both ~0 (a near multiple root of g, h nearly flat). Intervals are
        // visited left to right; of a run of them (gaps below 1e-7) keep the first and the last
        // midpoint and those where the sign of g (above its rounding noise) changes.
        if (!(iv.a - run_b <= 1e-7)) {  // (small gaps: intervals decided at the noise level)
          if (run_b >= 0) pts_.push(run_last);
          pts_.push({m, e.h, e.d2});
          run_g = 0;
        } else if (e.d1 * run_g < 0 && std::abs(e.d1) > Eg_) {
          pts_.push({m, e.h, e.d2});
        }
        run_last = {m, e.h, e.d2};
        if (std::abs(e.d1) > Eg_) run_g = e.d1;  // a sign above the rounding noise
        run_b = iv.b;
        continue;
      }
      stack[ns++] = {m, iv.b};
      stack[ns++] = {iv.a, m};
    }
    if (run_b >= 0) pts_.push(run_last);
    // The seam: the intervals end at fl(2π), 2.4e-16 below 2π, so a sign change of g on
    // [fl(2π), 2π) (an extremum just below 0, e.g. c = {−32, −103, 1e-20, 0, 0}) is in none
    // of them: a split point at 0.
    if (sgn(eval(c_, kTwoPiHi).d1) * sgn(eval(c_, 0.0).d1) < 0) add_point(0.0);
    if (pts_.n == 0) add_point(0.0);
  }

  // Safeguarded Halley in double on [lo, hi] (h(lo), h(hi) of opposite signs), from x0.
  double halley(double lo, double hi, bool pos_lo, double x0, double& dh) {
    double x = x0;
    dh = 0;
    for (int it = 0; it < 100; ++it) {
      const Ev e = eval(c_, x);
      dh = e.d1;
      if (e.h == 0) return x;
      if (std::abs(e.h) > E_) {
        if ((e.h > 0) == pos_lo) lo = x;
        else hi = x;
      } else {  // value at the noise level: one last Newton step, then stop
        const double xn = x - e.h / e.d1;
        return (xn > lo && xn < hi) ? xn : x;
      }
      const double den = 2.0 * e.d1 * e.d1 - e.h * e.d2;
      const double step = den != 0 ? -2.0 * e.h * e.d1 / den : -e.h / e.d1;
      const double xn = x + step;
      const bool inside = xn > lo && xn < hi;
      // Halley's next error ≈ K |step|³ with K = |3h''² − 2h'h'''| / (12 h'²).
      const double Kn = std::abs(3.0 * e.d2 * e.d2 - 2.0 * e.d1 * e.d3);
      if (Kn * std::abs(step) * step * step <= 12e-18 * e.d1 * e.d1 ||
          std::abs(step) <= kEps * std::abs(x))
        return inside ? xn : x;
      if (!inside) {
        x = 0.5 * (lo + hi);
        if (hi - lo <= 4 * kEps * std::max(1.0, std::abs(x))) return x;
        continue;
      }
      x = xn;
    }
    return x;
  }

  // Bracketed Newton with h in double-double, from x0 in (lo, hi).
  double newton_dd(double lo, double hi, bool pos_lo, double x0) {
    double x = x0;
    for (int it = 0; it < 120; ++it) {
      double h, h1;
      eval_dd(c_, x, h, h1);
      if (h == 0) return x;
      if ((h > 0) == pos_lo) lo = x;
      else hi = x;
      double xn = x - h / h1;
      const bool inside = xn > lo && xn < hi;
      // Quadratic convergence: a step of at most 2 ulp means x is within rounding of the root.
      if (std::abs(xn - x) <= 2.0 * kEps * std::abs(x)) return inside ? xn : x;
      if (!inside) xn = lo + 0.5 * (hi - lo);
      if (hi - lo <= 2.0 * kEps * std::abs(xn)) return xn;
      x = xn;
    }
    return x;
  }

  // The root of h in the monotone arc (a, b); va = h(a), vb = h(b) of strictly opposite signs.
  double solve_arc(const Pt& A, double b, const Pt& B) {
    const double a = A.x, va = A.v, vb = B.v;
    const bool pos_lo = va > 0;
    double x0 = std::numeric_limits<double>::quiet_NaN();
    const double sa = std::abs(va), sb = std::abs(vb);
    // Initial guess: the quadratic model at an extremum whose value is much smaller than at
    // the other end (root close to it), otherwise the half-cosine through both ends.
    if (sa < 0.05 * sb && va * A.h2 < 0) x0 = a + std::sqrt(-2.0 * va / A.h2);
    else if (sb < 0.05 * sa && vb * B.h2 < 0) x0 = b - std::sqrt(-2.0 * vb / B.h2);
    if (!(x0 > a && x0 < b)) {
      const double m = 0.5 * (va + vb), d = 0.5 * (va - vb);
      // (Exact for degree 1, where h is such a cosine: then acos itself, and the guess is the
      // root to rounding; for degree 2 an approximation of acos is as good a guess.)
      const double t = std::clamp(-m / d, -1.0, 1.0);
      const double u = deg2_ ? acos_over_pi_approx(t) : std::acos(t) / kPi;
      x0 = a + u * (b - a);
      if (!(x0 > a && x0 < b)) x0 = 0.5 * (a + b);
    }
    if (sa < Vdd_ || sb < Vdd_) return newton_dd(a, b, pos_lo, x0);
    double dh;
    double x = halley(a, b, pos_lo, x0, dh);
    if (std::abs(dh) < tau_dd_) {
      // Newton with h in double-double (h' in double-double too).
      for (int it = 0; it < 3; ++it) {
        double h, h1;
        eval_dd(c_, x, h, h1);
        if (h == 0 || h1 == 0) break;
        const double xn = x - h / h1;
        if (!(xn >= a && xn <= b)) break;
        const double step = xn - x;
        x = xn;
        if (std::abs(step) <= 4 * kEps * std::max(1.0, std::abs(x))) break;
      }
    }
    return x;
  }

  int finish(double* roots) {
    // Normalise to [0, 2π), sort, drop duplicates.
    Pt* p = pts_.a;
    int m = pts_.n;
    for (int k = 0; k < m; ++k) {
      double& x = p[k].x;
      if (x < 0 || x >= kTwoPiHi) x -= kTwoPiHi * std::floor(x / kTwoPiHi);
      if (x >= kTwoPiHi || x < 0) x = 0;
    }
    std::sort(p, p + m, [](const Pt& a, const Pt& b) { return a.x < b.x; });
    int w = 0;
    for (int k = 0; k < m; ++k)  // the same point reached twice (to rounding)
      if (w == 0 || p[k].x - p[w - 1].x > 4 * kEps * std::max(1.0, p[k].x)) p[w++] = p[k];
    m = w;
    if (m >= 2 && p[0].x + kTwoPiHi - p[m - 1].x <= 32 * kEps) --m;
    nsplit_ = m;
    for (int k = 0; k < m; ++k)
      if (std::abs(p[k].v) < Vdd_) {
        double h1;
        eval_dd(c_, p[k].x, p[k].v, h1);
        // Below the double-double rounding level the sign is noise: a zero (tangency).
        if (std::abs(p[k].v) <= Tdd_) p[k].v = 0;
      }

    int nr = 0;  // at most one root per split point (m <= kMaxPts) below, and one at 0
    auto push = [&](double r) {
      if (nr < kMaxTrigRoots) roots[nr++] = r;
    };
    for (int j = 0; j < m; ++j) {
      const int k = (j + 1) % m;
      const double vj = p[j].v, vk = p[k].v;
      if (vj == 0) {
        push(p[j].x);
        continue;
      }
      const double vp = p[(j + m - 1) % m].v;
      if (std::abs(vj) <= Tt_ && !(vj * vp < 0) && !(vj * vk < 0)) push(p[j].x);
      if (vj * vk < 0) {
        if (k != 0) {
          push(solve_arc(p[j], p[k].x, p[k]));
        } else {
          // The arc through θ = 0 is solved on [x_last − 2π, x_0], so that a root just above 0
          // keeps its full relative precision. A root below 0 is returned as 2π − |r| (or as 0
          // when that rounds up to 2π).
          Pt A = p[j];
          A.x = (A.x - kTwoPiHi) - kTwoPiLo;  // x − 2π (the first subtraction is exact)
          double r = solve_arc(A, p[0].x, p[0]);
          if (r < 0) {
            const DD s = two_sum(r, kTwoPiHi);  // r + 2π, rounded once
            r = s.hi + (s.lo + kTwoPiLo);
            if (!(r < kTwoPiHi)) r = 0;
          }
          push(r);
        }
      }
    }
    // A root at exactly 0 = 2π (h(0) = c0 + c1 + c3 = 0, decided exactly in double-double) may
    // have come out as 2π − 1 ulp or a few ulp above 0: return it as 0, once.
    const DD h0 = add(two_sum(c_[0], c_[1]), c_[3]);
    if (h0.hi == 0 && h0.lo == 0) {
      double* best = nullptr;
      double dbest = 8 * kEps;
      for (int k = 0; k < nr; ++k) {
        const double d = std::min(roots[k], kTwoPiHi - roots[k]);
        if (d <= dbest) best = &roots[k], dbest = d;
      }
      if (best) *best = 0;
      else push(0.0);
    }
    std::sort(roots, roots + nr);
    return nr;
  }
};

// Power-of-two normalisation so that max |c_k| is in [1, 2): exact, hence scale invariant.
// The scaling is one multiplication by 2^-e (bit pattern), the correctly rounded product, as
// std::scalbn gives; scalbn only where 2^-e is not a normal double.
bool normalise(const TrigPoly2& c, TrigPoly2& out) {
  const double a0 = std::abs(c[0]), a1 = std::abs(c[1]), a2 = std::abs(c[2]), a3 = std::abs(c[3]),
               a4 = std::abs(c[4]);
  if (!std::isfinite(a0 + a1 + a2 + a3 + a4)) {  // a NaN or an infinity (or a sum that overflows)
    for (double v : c)
      if (!std::isfinite(v)) return false;
  }
  const double s = std::max(std::max(std::max(a0, a1), std::max(a2, a3)), a4);
  if (s == 0) return false;
  const int biased = static_cast<int>((std::bit_cast<std::uint64_t>(s) >> 52) & 0x7ff);
  const int e = biased - 1023;  // ilogb(s) for normal s
  if (biased >= 1 && e >= -1022 && e <= 1022) {
    const double f = std::bit_cast<double>(static_cast<std::uint64_t>(1023 - e) << 52);  // 2^-e
    for (int k = 0; k < 5; ++k) out[k] = c[k] * f;
  } else {
    const int ee = std::ilogb(s);
    for (int k = 0; k < 5; ++k) out[k] = std::scalbn(c[k], -ee);
  }
  return true;
}

// A cheap certificate that a normalised h has no root (and no tangency): |h(θ)| >= |c0| −
// |(c1, c2)| − |(c3, c4)| for every θ. Accepted only with a margin of 32 eps Σ|c| above the
// rounding of the bound, so that h in double is everywhere further than the tangency
// tolerance (8 eps Σ|c|) from 0 and of one sign: the full method would find no root either.
bool no_roots(const TrigPoly2& c) {
  const double l1 = std::abs(c[0]) + std::abs(c[1]) + std::abs(c[2]) + std::abs(c[3]) + std::abs(c[4]);
  const double r1 = std::sqrt(c[1] * c[1] + c[2] * c[2]), r2 = std::sqrt(c[3] * c[3] + c[4] * c[4]);
  return std::abs(c[0]) > (r1 + r2) * (1.0 + 16.0 * kEps) + 32.0 * kEps * l1;
}

constexpr double kPiLo = 0x1.1a62633145c07p-53;  // π − kPi

// Roots in [0, π) of a normalised h with c1 = c2 = 0 and (c3, c4) ≠ 0: h is c0 + c3 cos φ +
// c4 sin φ in φ = 2θ, a polynomial of degree 1 on the circle of φ, solved by the degree-1
// path (split points at the two extrema in closed form, no factorisation of h'). θ = φ/2 is
// exact, and h(φ/2) is the same polynomial, so the contract of trig_roots holds unchanged
// (the error bound of a simple root in θ is half that in φ, as h'_θ = 2 h'_φ). At most 3
// roots (two split points and a root at 0).
int half_period_roots(const TrigPoly2& c, double* out) {
  const int n = Solver(TrigPoly2{c[0], c[3], c[4], 0.0, 0.0}).run(false, out);
  for (int k = 0; k < n; ++k) out[k] *= 0.5;
  return n;
}

}  // namespace

TrigAngle::TrigAngle(double t) : theta(t) {
  if (t == 0.0) {  // θ = 0 (one region, the mode at 0): sin ±0 = ±0, cos 0 = 1 exactly, no call
    S = t, C = 1.0;
  } else {
    S = std::sin(t), C = std::cos(t);
  }
  S2 = 2.0 * S * C;
  C2 = (C - S) * (C + S);
}

double trig_eval(const TrigPoly2& c, const TrigAngle& a) {
  const double v = c[0] + c[1] * a.C + c[2] * a.S + c[3] * a.C2 + c[4] * a.S2;
  const double bound = 4.0 * kEps *
                       (std::abs(c[0]) + std::abs(c[1]) + std::abs(c[2]) + std::abs(c[3]) + std::abs(c[4]));
  if (std::abs(v) > bound || !std::isfinite(v) || !(std::abs(a.theta) <= 1e6)) return v;
  if (bound == 0) return v;  // h ≡ 0 (and v = 0): double-double gives 0 too
  double h, h1;  // too close to zero to trust the sign: recompute in double-double
  eval_dd(c, a.theta, h, h1);
  return h;
}

double trig_deriv(const TrigPoly2& c, const TrigAngle& a) {
  const double d = (c[2] * a.C - c[1] * a.S) + 2.0 * (c[4] * a.C2 - c[3] * a.S2);
  const double bound =
      4.0 * kEps * (std::abs(c[1]) + std::abs(c[2]) + 2.0 * (std::abs(c[3]) + std::abs(c[4])));
  if (std::abs(d) > bound || !std::isfinite(d) || !(std::abs(a.theta) <= 1e6)) return d;
  if (bound == 0) return d;  // h' ≡ 0
  double h, h1;
  eval_dd(c, a.theta, h, h1);
  return h1;
}

double trig_eval(const TrigPoly2& c, double theta) { return trig_eval(c, TrigAngle(theta)); }
double trig_deriv(const TrigPoly2& c, double theta) { return trig_deriv(c, TrigAngle(theta)); }

int trig_roots(const TrigPoly2& c, double (&out)[kMaxTrigRoots]) {
  TrigPoly2 n;
  if (!normalise(c, n)) return 0;
  if (no_roots(n)) return 0;
  if (n[1] == 0.0 && n[2] == 0.0 && (n[3] != 0.0 || n[4] != 0.0)) {
    // Period π: the roots in [0, π) and the same plus π (rounded once; one that rounds up
    // to 2π is returned as 0, as in the general path).
    double half[kMaxTrigRoots];
    const int m = half_period_roots(n, half);
    int k = 0;
    for (int i = 0; i < m && k < kMaxTrigRoots; ++i) out[k++] = half[i];
    for (int i = 0; i < m && k < kMaxTrigRoots; ++i) {
      const DD t = two_sum(half[i], kPi);
      double r = t.hi + (t.lo + kPiLo);
      if (!(r < kTwoPiHi)) r = 0;
      out[k++] = r;
    }
    std::sort(out, out + k);
    return static_cast<int>(std::unique(out, out + k) - out);
  }
  return Solver(n).run(false, out);
}

int trig_roots_half_period(const TrigPoly2& c, double (&out)[kMaxTrigRoots]) {
  if (c[1] != 0.0 || c[2] != 0.0) return -1;
  TrigPoly2 n;
  if (!normalise(c, n)) return 0;
  if (no_roots(n) || (n[3] == 0.0 && n[4] == 0.0)) return 0;
  return half_period_roots(n, out);
}

std::vector<double> trig_roots(const TrigPoly2& c) {
  double r[kMaxTrigRoots];
  const int n = trig_roots(c, r);
  return std::vector<double>(r, r + n);
}

namespace detail {
bool trig_normalise(const TrigPoly2& c, TrigPoly2& out, int& e) {
  if (!normalise(c, out)) return false;
  double s = 0;
  for (double v : c) s = std::max(s, std::abs(v));
  const int biased = static_cast<int>((std::bit_cast<std::uint64_t>(s) >> 52) & 0x7ff);
  e = biased >= 1 ? biased - 1023 : std::ilogb(s);  // ilogb(s), from the bits where s is normal
  return true;
}
bool trig_no_roots(const TrigPoly2& n) { return no_roots(n); }

int trig_solve_normalised(const TrigPoly2& n, double (&out)[kMaxTrigRoots], double* split_x, double* split_v,
                          int& nsplit, bool& dropped) {
  Solver S(n);
  const int r = S.run(false, out);
  nsplit = S.split_points(split_x, split_v);
  dropped = S.dropped();
  return r;
}

double trig_refine_root(const TrigPoly2& n, double lo, double hi, bool pos_lo, double x0) {
  return Solver(n).refine(lo, hi, pos_lo, x0);
}

double trig_add_pi(double x) {
  const DD t = two_sum(x, kPi);
  const double r = t.hi + (t.lo + kPiLo);
  return r < kTwoPiHi ? r : 0.0;
}

double trig_wrap_negative(double r) {
  const DD s = two_sum(r, kTwoPiHi);  // r + 2π, rounded once
  r = s.hi + (s.lo + kTwoPiLo);
  return r < kTwoPiHi ? r : 0.0;
}

bool trig_zero_at_0(const TrigPoly2& n) {
  const DD h0 = add(two_sum(n[0], n[1]), n[3]);
  return h0.hi == 0 && h0.lo == 0;
}

std::vector<double> trig_roots_subdivision(const TrigPoly2& c) {
  TrigPoly2 n;
  if (!normalise(c, n)) return {};
  double r[kMaxTrigRoots];
  const int m = Solver(n).run(true, r);
  return std::vector<double>(r, r + m);
}
}  // namespace detail

}  // namespace gt
