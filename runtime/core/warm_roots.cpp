// Cold and warm roots of one boundary function; the certificate is described in warm_roots.hpp.
#include "runtime/core/warm_roots.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>

namespace gt::warm {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kTwoPiHi = 0x1.921fb54442d18p+2;  // fl(2π)
constexpr double kPiHi = 0x1.921fb54442d18p+1;     // fl(π)
constexpr double kTwoPiLo = 0x1.1a62633145c07p-52;  // 2π − fl(2π)
constexpr int kMaxAnchored = 4;  // a trigonometric polynomial of degree <= 2 has <= 4 roots

// The slot: what each double holds.
enum : int {
  kKind = 0, kExp = 1, kCount = 2, kCoef = 3, kL1 = 8, kM = 9, kRoot = 10, kW = 14, kD = 18, kSlope = 22,
  kPrev = 26,   // the roots found by the last call
  kPrev2 = 30,  // and by the call before (for a linear extrapolation along a path)
  kDeg1 = 34,   // 1: degree 1 (the closed-form certificate of warm_degree1)
};
static_assert(kDeg1 < kSlot);

// How the roots are sought: on the circle (plain), in φ = 2θ for a π-periodic h whose roots are
// wanted on [0, π) (half) or on [0, 2π) (doubled, the θ + π copies added). 0: no certificate.
enum Kind : int { kNone = 0, kPlain = 1, kHalf = 2, kDoubled = 3 };

double l1(const TrigPoly2& c) { return std::abs(c[0]) + std::abs(c[1]) + std::abs(c[2]) + std::abs(c[3]) + std::abs(c[4]); }
double lg(const TrigPoly2& c) { return std::abs(c[1]) + std::abs(c[2]) + 2.0 * (std::abs(c[3]) + std::abs(c[4])); }
double m2(const TrigPoly2& c) { return std::abs(c[1]) + std::abs(c[2]) + 4.0 * (std::abs(c[3]) + std::abs(c[4])); }
// min |h| >= |c0| − |(c1, c2)| − |(c3, c4)| (rounding of the norms allowed for).
double norm_bound(const TrigPoly2& c) {
  const double r1 = std::sqrt(c[1] * c[1] + c[2] * c[2]), r2 = std::sqrt(c[3] * c[3] + c[4] * c[4]);
  return std::abs(c[0]) - (r1 + r2) * (1.0 + 16.0 * kEps) - 4.0 * kEps * l1(c);
}
TrigPoly2 phi_poly(const TrigPoly2& n) { return {n[0], n[3], n[4], 0.0, 0.0}; }

void mark_unusable(double* slot) {
  if (slot) slot[kKind] = kNone;
}

// The certificate of Q (normalised, the polynomial the roots were sought on) with roots r[0, n)
// ascending in [0, 2π) and the root finder's split points (ns of them; none when a shortcut
// answered, then n = 0 and the norm bound is used).
void anchor(double* slot, Kind kind, int e, const TrigPoly2& Q, const double* r, int n, const double* sx,
            const double* sv, int ns, bool shortcut) {
  slot[kKind] = kNone;
  slot[kDeg1] = 0;
  if (n > kMaxAnchored || n % 2 != 0) return;
  if (Q[3] == 0.0 && Q[4] == 0.0) {
    // Degree 1: the closed-form certificate of warm_degree1 needs no window, and its roots no
    // starting points (their closed form is the start).
    if (n != 0 && n != 2) return;
    slot[kExp] = e;
    slot[kDeg1] = 1;
    slot[kKind] = kind;
    return;
  }
  const double L1 = l1(Q), E = 4.0 * kEps * L1, Eg = 4.0 * kEps * lg(Q), M2 = m2(Q);
  double m = std::numeric_limits<double>::infinity();
  if (n == 0 && shortcut) {
    m = norm_bound(Q);
  } else {
    if (n > 0 && !(M2 > 0)) return;
    for (int j = 0; j < n; ++j) {
      const double C = std::cos(r[j]), S = std::sin(r[j]);
      const double C2 = (C - S) * (C + S), S2 = 2.0 * S * C;
      const double h = Q[0] + Q[1] * C + Q[2] * S + Q[3] * C2 + Q[4] * S2;
      const double d1 = (Q[2] * C - Q[1] * S) + 2.0 * (Q[4] * C2 - Q[3] * S2);
      const double s = std::abs(d1) - Eg;
      // Well conditioned only (|h'| >= Σ|c|/8): the cold path polishes flatter roots in
      // double-double, which the warm path does not repeat.
      if (!(s >= 0.125 * L1)) return;
      slot[kRoot + j] = r[j];
      slot[kW + j] = s / (2.0 * M2);
      slot[kD + j] = 0.5 * s;
      slot[kSlope + j] = d1 > 0 ? 1.0 : -1.0;
      slot[kPrev + j] = slot[kPrev2 + j] = r[j];
      m = std::min(m, 3.0 * s * s / (8.0 * M2) - std::abs(h) - E);  // |h| at the window edges
    }
    for (int j = 0; j < n; ++j) {  // windows disjoint, slopes alternating (each a sign change)
      const int k = (j + 1) % n;
      const double next = k == 0 ? r[0] + kTwoPiHi : r[k];
      if (!(r[j] + slot[kW + j] < next - slot[kW + k])) return;
      if (n > 1 && slot[kSlope + j] == slot[kSlope + k]) return;
    }
    for (int k = 0; k < ns; ++k) {  // the extrema outside the windows
      bool inside = false;
      for (int j = 0; j < n && !inside; ++j) {
        const double d = std::abs(sx[k] - r[j]);
        inside = std::min(d, kTwoPiHi - d) <= slot[kW + j];
      }
      if (!inside) m = std::min(m, std::abs(sv[k]) - E);
    }
    m *= 0.5;  // safety: the split points locate the extrema to rounding only
  }
  if (!(m > 0) || !std::isfinite(m)) return;
  slot[kExp] = e;
  slot[kCount] = n;
  for (int k = 0; k < 5; ++k) slot[kCoef + k] = Q[k];
  slot[kL1] = L1;
  slot[kM] = m;
  slot[kKind] = kind;
}

// The roots on the circle of the π-periodic h from those in [0, π): trig_roots' period-π branch.
int doubled_output(const double* half, int m, double (&out)[kMaxTrigRoots]) {
  int k = 0;
  for (int i = 0; i < m && k < kMaxTrigRoots; ++i) out[k++] = half[i];
  for (int i = 0; i < m && k < kMaxTrigRoots; ++i) out[k++] = detail::trig_add_pi(half[i]);
  std::sort(out, out + k);
  return static_cast<int>(std::unique(out, out + k) - out);
}

// A root found on a real interval, to [0, 2π) as trig_roots returns it.
double to_circle(double x) {
  if (x >= kTwoPiHi) x = (x - kTwoPiHi) - kTwoPiLo;
  if (x < 0) x = detail::trig_wrap_negative(x);
  return x;
}

// Degree 1, Q = c0 + ρ cos(x − α): the maximum at α, the minimum at α + π (the cold path's split
// points, to an ulp), so exactly 2 roots when ρ − |c0| clears the margin (one on each
// arc between them, where Q is monotone) and none when |c0| − ρ does; otherwise -1 (cold). The
// margin as in warm_roots.hpp keeps Q clear of trig_roots' tolerances; a root with |Q'| =
// sqrt(ρ² − c0²) below Σ|c|/16 (polished in double-double by the cold path) also goes cold.
int warm_degree1(const TrigPoly2& Q, double* r) {
  const double rho = std::sqrt(Q[1] * Q[1] + Q[2] * Q[2]), a0 = std::abs(Q[0]);
  const double L1 = l1(Q), margin = 0x1p23 * kEps * L1;
  if (!(rho > 0)) return -1;
  if (a0 - rho * (1.0 + 16.0 * kEps) > margin) return 0;
  if (!(rho * (1.0 - 16.0 * kEps) - a0 > margin)) return -1;
  if (!(std::sqrt((rho - a0) * (rho + a0)) > 1.01 * 0.0625 * L1)) return -1;
  if (detail::trig_zero_at_0(Q)) return -1;  // the cold path returns such a root as exactly 0
  // The minimum as amax ∓ π, not a second atan2 (3% of a warm κ = 0 call): it is within an ulp
  // of the cold path's atan2(−c2, −c1), and the arcs only bracket Halley (each root is >= 1/16
  // rad from them, |Q'| = ρ |sin(x − α)| >= Σ|c|/16 there), so the roots do not depend on it.
  const double amax = std::atan2(Q[2], Q[1]);
  const double amin = amax > 0 ? amax - kPiHi : amax + kPiHi;
  const double lo[2] = {amax, amin};
  const double hi[2] = {amin > amax ? amin : amin + kTwoPiHi, amax > amin ? amax : amax + kTwoPiHi};
  // Halley starts from the closed form, Q = 0 at x = α ± β with β = acos(−c0/ρ) (as the cold
  // path's start on these arcs): within a few ulp of the root (|Q'| >= Σ|c|/16 bounds the
  // conditioning of acos here), so one evaluation ends the iteration, where a start
  // extrapolated from the last calls' roots took two or three (the roots move like 1/t on a
  // path from q = 0: extrapolation errors of 1e-5 rad and more).
  const double beta = std::acos(std::clamp(-Q[0] / rho, -1.0, 1.0));
  double raw[2];
  for (int j = 0; j < 2; ++j) {  // j = 0: Q falls from its maximum (Q(lo) > 0); j = 1: rises
    double x0 = j == 0 ? amax + beta : amax - beta;
    x0 += kTwoPiHi * std::nearbyint((0.5 * (lo[j] + hi[j]) - x0) / kTwoPiHi);  // into (lo, hi)
    if (!(x0 > lo[j] && x0 < hi[j])) x0 = 0.5 * (lo[j] + hi[j]);
    raw[j] = detail::trig_refine_root(Q, lo[j], hi[j], j == 0, x0);
    if (!(raw[j] >= lo[j] && raw[j] <= hi[j])) return -1;
  }
  for (int j = 0; j < 2; ++j) r[j] = to_circle(raw[j]);
  if (r[1] < r[0]) std::swap(r[0], r[1]);
  return 2;
}

// The roots of the search variable r[0, n) (ascending, in [0, 2π)) as the caller wants them.
int finish(int kind, double* r, int n, double (&out)[kMaxTrigRoots]) {
  if (kind == kPlain) {
    std::copy(r, r + n, out);
    return n;
  }
  for (int j = 0; j < n; ++j) r[j] *= 0.5;
  if (kind == kHalf) {
    std::copy(r, r + n, out);
    return n;
  }
  return doubled_output(r, n, out);
}

}  // namespace

int cold_roots(const TrigPoly2& c, bool half_period, double (&out)[kMaxTrigRoots], double* slot, bool& dropped) {
  dropped = false;
  mark_unusable(slot);
  double sx[detail::kMaxSplitPoints], sv[detail::kMaxSplitPoints];
  int ns = 0;
  if (half_period && (c[1] != 0.0 || c[2] != 0.0)) {  // not π-periodic: the circle, reduced mod π
    const int n = trig_roots(c, out);
    for (int k = 0; k < n; ++k) out[k] = std::fmod(out[k], 3.141592653589793);
    return n;
  }
  TrigPoly2 n;
  int e = 0;
  if (!detail::trig_normalise(c, n, e)) return 0;
  const bool pi_periodic = n[1] == 0.0 && n[2] == 0.0 && (n[3] != 0.0 || n[4] != 0.0);
  const Kind kind = half_period ? kHalf : (pi_periodic ? kDoubled : kPlain);
  const TrigPoly2 Q = kind == kPlain ? n : phi_poly(n);
  if (detail::trig_no_roots(n)) {
    if (slot) anchor(slot, kind, e, Q, nullptr, 0, nullptr, nullptr, 0, true);
    return 0;
  }
  if (half_period && !pi_periodic) {  // constant: no root (trig_roots_half_period)
    if (slot) anchor(slot, kind, e, Q, nullptr, 0, nullptr, nullptr, 0, true);
    return 0;
  }
  if (kind == kPlain) {
    const int r = detail::trig_solve_normalised(n, out, sx, sv, ns, dropped);
    if (slot) anchor(slot, kind, e, Q, out, r, sx, sv, ns, ns == 0);
    return r;
  }
  double phi[kMaxTrigRoots];
  const int r = detail::trig_solve_normalised(Q, phi, sx, sv, ns, dropped);
  if (slot) anchor(slot, kind, e, Q, phi, r, sx, sv, ns, ns == 0);
  for (int k = 0; k < r; ++k) phi[k] *= 0.5;
  if (kind == kHalf) {
    std::copy(phi, phi + r, out);
    return r;
  }
  return doubled_output(phi, r, out);
}

int warm_roots(const TrigPoly2& c, bool half_period, double (&out)[kMaxTrigRoots], double* slot) {
  const int kind = static_cast<int>(slot[kKind]);
  if (kind == kNone) return -1;
  if (half_period != (kind == kHalf)) return -1;
  const bool pi_periodic = c[1] == 0.0 && c[2] == 0.0 && (c[3] != 0.0 || c[4] != 0.0);
  if (kind == kHalf ? !pi_periodic : (pi_periodic != (kind == kDoubled))) return -1;
  // h in the anchor's scale (a power of two: exact unless it leaves the normal range).
  const int e = static_cast<int>(slot[kExp]);
  if (!(e >= -1000 && e <= 1000)) return -1;
  // 2^-e from its bit pattern (exact); c_k · 2^-e rounds only where it is subnormal, as ldexp.
  const double f = std::bit_cast<double>(static_cast<std::uint64_t>(1023 - e) << 52);
  if (kind == kHalf && slot[kDeg1] == 1) {
    // The common κ = 0 call without roots, written out: Q = (c0, c3, c4) · 2^-e, and the values
    // and decisions of the general path below and of warm_degree1 (c1 = c2 = 0 here, so their
    // terms are zeros that change no maximum and no sum); anything else takes that path.
    const double q0 = c[0] * f, q1 = c[3] * f, q2 = c[4] * f;
    const double a0 = std::abs(q0);
    const double mx = std::max(std::max(a0, std::abs(q1)), std::abs(q2));
    if (!(mx >= 0x1p-8 && mx <= 0x1p8)) return -1;
    const double rho = std::sqrt(q1 * q1 + q2 * q2);
    const double margin = 0x1p23 * kEps * ((a0 + std::abs(q1)) + std::abs(q2));
    if (rho > 0 && a0 - rho * (1.0 + 16.0 * kEps) > margin) return 0;
  }
  TrigPoly2 nn;
  double mx = 0;
  for (int k = 0; k < 5; ++k) mx = std::max(mx, std::abs(nn[k] = c[k] * f));
  if (!(mx >= 0x1p-8 && mx <= 0x1p8)) return -1;
  const TrigPoly2 Q = kind == kPlain ? nn : phi_poly(nn);
  double r[kMaxAnchored];
  int n = 0;
  if (slot[kDeg1] == 1) {
    if (Q[3] != 0.0 || Q[4] != 0.0) return -1;  // no longer of degree 1
    n = warm_degree1(Q, r);
    if (n < 0) return -1;
    return finish(kind, r, n, out);
  }
  TrigPoly2 A;
  for (int k = 0; k < 5; ++k) A[k] = slot[kCoef + k];
  double dl[5];
  for (int k = 0; k < 5; ++k) dl[k] = Q[k] - A[k];
  const double r1 = std::sqrt(dl[1] * dl[1] + dl[2] * dl[2]), r2 = std::sqrt(dl[3] * dl[3] + dl[4] * dl[4]);
  const double grow = 1.0 + 16.0 * kEps;  // rounding of the differences and norms
  const double L1 = l1(Q), La = slot[kL1];
  const double D = (std::abs(dl[0]) + r1 + r2) * grow, D1 = (r1 + 2.0 * r2) * grow;
  const double margin = 0x1p23 * kEps * (La + L1);
  if (!(D + margin < slot[kM])) return -1;
  n = static_cast<int>(slot[kCount]);
  if (n == 0) return 0;
  if (detail::trig_zero_at_0(Q)) return -1;  // the cold path returns such a root as exactly 0
  double raw[kMaxAnchored];
  for (int j = 0; j < n; ++j) {
    // In the window h' keeps its sign and |h'| stays above the cold path's double-double bound.
    if (!(D1 + margin < slot[kD + j] - 0.0625 * L1)) return -1;
    const double lo = slot[kRoot + j] - slot[kW + j], hi = slot[kRoot + j] + slot[kW + j];
    // Start from the last two roots extrapolated (a path moves them smoothly: the error is
    // second order in the step, and one Halley step is then enough), else the last root.
    double x0 = 2.0 * slot[kPrev + j] - slot[kPrev2 + j];
    if (!(x0 > lo && x0 < hi)) x0 = slot[kPrev + j];
    if (!(x0 > lo && x0 < hi)) x0 = slot[kRoot + j];
    const double x = detail::trig_refine_root(Q, lo, hi, slot[kSlope + j] < 0, x0);
    if (!(x >= lo && x <= hi)) return -1;
    raw[j] = x;
  }
  for (int j = 0; j < n; ++j) {
    slot[kPrev2 + j] = slot[kPrev + j];
    slot[kPrev + j] = raw[j];
    r[j] = to_circle(raw[j]);
  }
  for (int i = 1; i < n; ++i)  // insertion sort (n <= 4)
    for (int j = i; j > 0 && r[j] < r[j - 1]; --j) std::swap(r[j], r[j - 1]);
  return finish(kind, r, n, out);
}

}  // namespace gt::warm
