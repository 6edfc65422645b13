// The compensated response near total loss of contact (compensated.hpp): double-double h_c,
// roots polished on it, double-double harmonic basis and region kernels.
#include "runtime/core/compensated.hpp"

#include <algorithm>
#include <iterator>
#include <numbers>

#include "generated/compensated.hpp"
#include "runtime/core/double_double.hpp"
#include "runtime/core/rolling.hpp"

namespace gt::core {

namespace {

using dd::DD;
constexpr int K = generated::kHarmonics;

// π and 2π in double-double (hi = fl(π), lo = π − hi to ~1e-32).
constexpr DD kPiDD{0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53};
constexpr DD kTwoPiDD{0x1.921fb54442d18p+2, 0x1.1a62633145c07p-52};

// h(θ) and h'(θ) in double-double from double-double coefficients.
void eval(const DD* c, DD theta, DD& h, DD& h1) {
  DD S, C;
  dd::sincos_dd(theta, S, C);
  const DD C2 = C * C - S * S, S2 = 2.0 * (S * C);
  h = c[0] + c[1] * C + c[2] * S + c[3] * C2 + c[4] * S2;
  h1 = c[2] * C - c[1] * S + 2.0 * (c[4] * C2 - c[3] * S2);
}

// The root of h near a double root estimate x, in double-double. The estimate comes from h's
// double coefficients, whose rounding moves a root by ~eps |f_initial| / |h'| (1e-10 rad where
// |h'| is small near total loss of contact); and even the correctly rounded double of the root
// is ulp(θ) ~ 2e-16 off, 1e-10 of a sector 2e-6 wide: first order in the integrals whose
// integrand does not vanish at the cut (the moments k_s Δω). Newton with h in double-double,
// a few steps; the step is trusted only while the root stays near the estimate (else x is
// returned: a tangency, or a root the double coefficients do not separate).
DD polish(const DD* c, double x, double period) {
  DD r = x;
  for (int it = 0; it < 5; ++it) {
    DD h, h1;
    eval(c, r, h, h1);
    const double d = static_cast<double>(h1);
    if (!(d != 0.0)) return x;
    const double step = static_cast<double>(h) / d;
    const DD next = r - step;
    if (!(std::abs(static_cast<double>(next - x)) < 1e-6)) return x;
    if (next.hi == r.hi && next.lo == r.lo) break;
    r = next;
  }
  return (r.hi >= 0.0 && r.hi < period) ? r : DD(x);
}

// The harmonic basis of [a, b] in double-double (generated/basis.hpp's sum-to-product form):
// B[0] = b − a, B[k] = (2/k) sin(k h) cos(k m), B[K+k] = (2/k) sin(k h) sin(k m).
void harmonic_basis_dd(DD a, DD b, DD* B) {
  B[0] = b - a;
  const DD h = 0.5 * B[0], m = 0.5 * (a + b);
  DD sh[K + 1], ch[K + 1], sm[K + 1], cm[K + 1];
  dd::sincos_dd(h, sh[1], ch[1]);
  dd::sincos_dd(m, sm[1], cm[1]);
  for (int k = 1; k < K; ++k) {
    sh[k + 1] = sh[k] * ch[1] + ch[k] * sh[1];
    ch[k + 1] = ch[k] * ch[1] - sh[k] * sh[1];
    sm[k + 1] = sm[k] * cm[1] + cm[k] * sm[1];
    cm[k + 1] = cm[k] * cm[1] - sm[k] * sm[1];
  }
  for (int k = 1; k <= K; ++k) {
    const DD w = (2.0 * sh[k]) / DD(static_cast<double>(k));
    B[k] = w * cm[k];
    B[K + k] = w * sm[k];
  }
}

// The point basis at θ (1, cos kθ, sin kθ) in double-double: a region kernel given it returns
// the integrand at θ.
void point_basis_dd(DD theta, DD* B) {
  DD S, C;
  dd::sincos_dd(theta, S, C);
  B[0] = 1.0;
  B[1] = C;
  B[K + 1] = S;
  for (int k = 1; k < K; ++k) {
    B[k + 1] = B[k] * C - B[K + k] * S;
    B[K + k + 1] = B[K + k] * C + B[k] * S;
  }
}

struct Interval {
  DD from, to;
  Mode mode;
  RollMode roll;
};

constexpr int kMaxAllCuts = kMaxCuts + kMaxRollingFunctions * kMaxTrigRoots;

}  // namespace

bool compensated_response(const LawKernels* law, const ContactParams& cp, const double* q, const BoundaryData& B,
                          bool reduced, const double* cuts_in, const int* cut_owner, int nc, double* raw, double* rawJ,
                          double* leibniz, const RollingData* G, const RollingRoots* rr) {
  const generated::CompensatedKernels* ck = nullptr;
  for (size_t i = 0; i < std::size(generated::kLaws); ++i)
    if (law == &generated::kLaws[i]) ck = &generated::kCompensatedKernels[i];
  if (!ck || (G && (!ck->rolling_boundary || !rr || reduced))) return false;
  const bool with_tangent = rawJ != nullptr;
  DD h[15], dh[90];
  ck->boundary(cp, q, h, with_tangent ? dh : nullptr);
  DD g[5 * kMaxRollingFunctions], dg[30 * kMaxRollingFunctions];
  if (G) ck->rolling_boundary(cp, q, g, with_tangent ? dg : nullptr);
  const double period = reduced ? std::numbers::pi : kTwoPi;
  const DD period_dd = reduced ? kPiDD : kTwoPiDD;
  DD cuts[kMaxAllCuts];
  for (int i = 0; i < nc; ++i) cuts[i] = polish(h + 5 * cut_owner[i], cuts_in[i], period);
  if (G)  // the roots of the g functions, polished on g
    for (int f = 0; f < G->k->functions; ++f)
      for (int k = 0; k < rr->n[f]; ++k) cuts[nc++] = polish(g + 5 * f, rr->r[f][k], period);
  auto less = [](DD x, DD y) { return x.hi < y.hi || (x.hi == y.hi && x.lo < y.lo); };
  small_sort(cuts, nc, less);
  nc = static_cast<int>(std::unique(cuts, cuts + nc, [](DD x, DD y) { return x.hi == y.hi && x.lo == y.lo; }) - cuts);

  // The modes between consecutive cuts as find_regions decides them (the mode rule at the
  // midpoint, on the double h: its signs there are those of the exact h away from the cuts),
  // neighbours of the same mode merged (for the Leibniz terms).
  DD Bsum[4][3][NB];
  bool used[4][3] = {};
  auto add = [&](Mode mode, RollMode roll, const DD* Bv) {
    const int m = static_cast<int>(mode), r = static_cast<int>(roll);
    for (int k = 0; k < NB; ++k) Bsum[m][r][k] = used[m][r] ? Bsum[m][r][k] + Bv[k] : Bv[k];
    used[m][r] = true;
  };
  // The product mode at θ: the tangential rule, then (with a rolling limit) the rolling rule.
  auto roll_of = [&](Mode mode, double theta) { return G ? roll_at(*G, mode, TrigAngle(theta)) : RollMode::stick; };
  Interval regions[kMaxAllCuts];
  int nr = 0;
  DD Bv[NB];
  if (nc == 0) {  // one mode over the whole period: its exact basis
    const Mode mode = mode_at(B, 0.0);
    if (mode != Mode::none) {
      Bv[0] = period_dd;
      for (int k = 1; k <= K; ++k) Bv[k] = 0.0, Bv[K + k] = (reduced && k % 2 == 1) ? DD(2.0) / DD(k) : DD(0.0);
      add(mode, roll_of(mode, 0.0), Bv);
    }
  }
  for (int i = 0; i < nc; ++i) {
    const DD a = cuts[i];
    const DD b = (i + 1 < nc) ? cuts[i + 1] : cuts[0] + period_dd;
    const double mid = static_cast<double>(0.5 * (a + b));
    const Mode mode = mode_at(B, mid);
    const RollMode roll = roll_of(mode, mid);
    if (nr > 0 && regions[nr - 1].mode == mode && regions[nr - 1].roll == roll) regions[nr - 1].to = b;
    else regions[nr++] = {a, b, mode, roll};
    if (mode == Mode::none) continue;
    harmonic_basis_dd(a, b, Bv);
    add(mode, roll, Bv);
  }
  if (nr > 1 && regions[0].mode == regions[nr - 1].mode && regions[0].roll == regions[nr - 1].roll)
    regions[0].from = regions[--nr].from;  // across θ = 0
  // The compensated kernel of a product mode (the roll_stick ones are the law's own).
  auto kernel = [&](Mode m, RollMode r) {
    return r == RollMode::stick ? (reduced ? ck->kappa0_chi0 : ck->full)[static_cast<int>(m)]
                                : ck->roll[static_cast<int>(r) - 1][static_cast<int>(m)];
  };
  DD sum[6], sumJ[36];
  for (int m = 1; m < 4; ++m)
    for (int r = 0; r < 3; ++r) {
      if (!used[m][r]) continue;
      DD s[6], ds[36];
      kernel(static_cast<Mode>(m), static_cast<RollMode>(r))(cp, q, Bsum[m][r], s, with_tangent ? ds : nullptr);
      for (int i = 0; i < 6; ++i) sum[i] += s[i];
      if (with_tangent)
        for (int i = 0; i < 36; ++i) sumJ[i] += ds[i];
    }
  // Double-double overflows earlier than double (Dekker's splitting at ~1e300): a non-finite
  // result keeps the double one (absurd but valid inputs are reported as double reports them).
  auto finite = [](const DD* v, int n) {
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(v[i].hi) || !std::isfinite(v[i].lo)) return false;
    return true;
  };
  // s must not depend on whether J is asked for (fuzz_evaluate checks it bit for bit): an
  // overflow of J alone keeps the compensated s and the double J and Leibniz terms.
  if (!finite(sum, 6)) return false;
  for (int i = 0; i < 6; ++i) raw[i] = static_cast<double>(sum[i]);
  if (!with_tangent) return true;
  if (!finite(sumJ, 36)) return false;
  for (int i = 0; i < 36; ++i) rawJ[i] = static_cast<double>(sumJ[i]);
  if (!leibniz || nr < 2) return true;
  // Leibniz terms as point.cpp's: a boundary θ_b between modes L and R contributes
  // (w_L − w_R)(θ_b) ⊗ dθ_b/dq, dθ_b/dq = −(∂h/∂q)/(∂h/∂θ), here at the polished θ_b with the
  // general kernels' integrands and h in double-double (w_L, w_R ~ 0 where contact is lost).
  DD acc[36];
  for (int i = 0; i < nr; ++i) {
    const Interval& L = regions[i];
    const Interval& R = regions[(i + 1) % nr];
    const DD theta = L.to.hi >= kTwoPi ? L.to - kTwoPiDD : L.to;
    // The function changing sign: tangential, or between rolling modes of one tangential mode g.
    const bool by_roll = L.mode == R.mode;
    const int f = by_roll ? G->owner(L.mode, L.roll, R.roll) : owner(L.mode, R.mode);
    const DD* hf = by_roll ? g + 5 * f : h + 5 * f;
    const DD* dhf = by_roll ? dg : dh;
    DD v, dh_dtheta;
    eval(hf, theta, v, dh_dtheta);
    DD Bp[NB], wl[6], wr[6];
    point_basis_dd(theta, Bp);
    auto integrand = [&](const Interval& X, DD* w) {  // the general kernels' integrand, any variant
      (X.roll == RollMode::stick ? ck->full[static_cast<int>(X.mode)]
                                 : ck->roll[static_cast<int>(X.roll) - 1][static_cast<int>(X.mode)])(cp, q, Bp, w, nullptr);
    };
    if (L.mode != Mode::none) integrand(L, wl);
    if (R.mode != Mode::none) integrand(R, wr);
    for (int j = 0; j < 6; ++j) {
      DD d[5];
      for (int c = 0; c < 5; ++c) d[c] = dhf[(5 * f + c) * 6 + j];
      DD dv, unused;
      eval(d, theta, dv, unused);
      if (dv.hi == 0.0) continue;
      const DD dtheta = -(dv / dh_dtheta);
      for (int k = 0; k < 6; ++k) acc[6 * k + j] += (wl[k] - wr[k]) * dtheta;
    }
  }
  // The κ = 0 symmetry of point.cpp: the θ + π copies double the (σ, ε) and (μ, κ) blocks and
  // cancel the others. (Non-finite: false, point.cpp then takes its double Leibniz terms.)
  if (!finite(acc, 36)) return false;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      leibniz[6 * i + j] = reduced ? (((i < 4) == (j < 4)) ? 2.0 * static_cast<double>(acc[6 * i + j]) : 0.0)
                                   : static_cast<double>(acc[6 * i + j]);
  return true;
}

}  // namespace gt::core
