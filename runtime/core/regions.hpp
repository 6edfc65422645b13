// The contact-mode regions on the circle from the boundary functions h_c, h_+, h_- (MODEL.md
// §6), the harmonic basis summed per mode, and the fixed-capacity lists they live in (no
// allocation). Internal to runtime/core (model.cpp, point.cpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

#include "generated/registry.hpp"
#include "gt/model.hpp"
#include "runtime/core/law_kernels.hpp"
#include "runtime/core/trig_roots.hpp"

namespace gt::core {

inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The mode rule needs signs only: with tiny or huge coefficients (absurd but valid parameters
// such as k_n = 1e-319) h would underflow to 0 or overflow between roots, so decide on h scaled
// by a power of two (exact) to max |c_k| in [1, 2), as trig_roots does.
inline TrigPoly2 sign_copy(const TrigPoly2& p) {
  double m = 0;
  for (int c = 0; c < 5; ++c) m = std::max(m, std::abs(p[c]));
  TrigPoly2 u = p;
  if (m > 0 && std::isfinite(m) && !(m > 1e-250 && m < 1e250)) {
    const int e = std::ilogb(m);
    for (int c = 0; c < 5; ++c) u[c] = std::scalbn(p[c], -e);
  }
  return u;
}

struct BoundaryData {
  BoundaryData(const double* h_, const double* dh_dq_) : h(h_), dh_dq(dh_dq_) {
    for (int f = 0; f < 3; ++f) {
      for (int c = 0; c < 5; ++c) p[f][c] = h[5 * f + c];
      u[f] = sign_copy(p[f]);
    }
  }
  const double* h;      // 3 × 5 harmonic coefficients of h_c, h_+, h_-
  const double* dh_dq;  // their q-derivatives, [(5f + c) * 6 + j] (null when not computed)
  TrigPoly2 p[3];       // h as polynomials
  TrigPoly2 u[3];       // the same scaled by powers of two (exact), for the signs of the mode rule
  const TrigPoly2& poly(int f) const { return p[f]; }
  const TrigPoly2& sign_poly(int f) const { return u[f]; }
  TrigPoly2 dpoly(int f, int j) const {
    TrigPoly2 d;
    for (int c = 0; c < 5; ++c) d[c] = dh_dq[(5 * f + c) * 6 + j];
    return d;
  }
};

// The mode rule of MODEL.md §6, evaluated (never inferred from root order). sin θ, cos θ are
// computed once for the (up to) three boundary functions; signs from the scaled copies.
inline Mode mode_at(const BoundaryData& B, const TrigAngle& a) {
  if (!(trig_eval(B.sign_poly(0), a) < 0)) return Mode::none;
  if (trig_eval(B.sign_poly(1), a) >= 0) return Mode::slide_plus;
  if (trig_eval(B.sign_poly(2), a) <= 0) return Mode::slide_minus;
  return Mode::stick;
}
inline Mode mode_at(const BoundaryData& B, double theta) { return mode_at(B, TrigAngle(theta)); }

// Which boundary function changes sign between two modes (for dθ_b/dq).
inline int owner(Mode a, Mode b) {
  if (a == Mode::none || b == Mode::none) return 0;  // loss of contact: h_c
  if (a == Mode::slide_plus || b == Mode::slide_plus) return 1;
  return 2;
}

// A fixed-capacity region list (no allocation): at most one region per cut, and the cuts are
// the roots of three boundary functions.
constexpr int kMaxCuts = 3 * kMaxTrigRoots;
// (A union: Region's default member initializer would otherwise store into every element of r
// at each construction, on the hot path.)
struct RegionList {
  RegionList() {}
  union {
    Region r[kMaxCuts];
  };
  int n = 0;
};

// Insertion sort of a short array (n <= kMaxCuts; n² / 2 steps at most).
template <class T, class Less>
void small_sort(T* a, int n, Less less) {
  for (int i = 1; i < n; ++i) {
    const T v = a[i];
    int j = i;
    for (; j > 0 && less(v, a[j - 1]); --j) a[j] = a[j - 1];
    a[j] = v;
  }
}

constexpr int NB = generated::kBasisSize;

// The harmonic basis summed over the regions of each mode (the region kernels are linear in
// it, so each mode's kernel is called once with the sum).
struct ModeBasis {
  double B[4][NB];
  bool used[4] = {false, false, false, false};
  void add(Mode mode, const double* Bv) {
    const int m = static_cast<int>(mode);
    if (!used[m]) std::copy(Bv, Bv + NB, B[m]);
    else
      for (int k = 0; k < NB; ++k) B[m][k] += Bv[k];
    used[m] = true;
  }
};

// The product mode (tangential, rolling) of two regions is the same.
inline bool same_mode(const Region& a, const Region& b) { return a.mode == b.mode && a.roll == b.roll; }

// Regions r[0, n) in circular order over one period: neighbours of the same mode merged, the last
// into the first across θ = 0 (keeping `from` in [0, period)), a single region made the whole
// period, and the list sorted by `from` (small_sort is stable). Returns the new count.
inline int merge_regions(Region* r, int n, double period) {
  int w = 0;
  for (int i = 0; i < n; ++i) {
    if (w > 0 && same_mode(r[w - 1], r[i])) r[w - 1].to = r[i].to;
    else r[w++] = r[i];
  }
  n = w;
  if (n > 1 && same_mode(r[0], r[n - 1])) {
    r[0].from = r[n - 1].from;
    r[0].to += period;
    --n;
    if (r[0].from >= period) {
      r[0].from -= period;
      r[0].to -= period;
    }
  }
  if (n == 1) {
    r[0] = {0.0, period, r[0].mode, r[0].roll};
    return 1;
  }
  small_sort(r, n, [](const Region& x, const Region& y) { return x.from < y.from; });
  return n;
}

// The mode rule of MODEL.md §6 from strict signs (neg[f]: h_f < 0), as mode_at decides it.
inline Mode mode_from_signs(const bool* neg) {
  if (!neg[0]) return Mode::none;
  if (!neg[1]) return Mode::slide_plus;
  if (neg[2]) return Mode::slide_minus;
  return Mode::stick;
}

// What the warm path knows about its cuts (every function certified, runtime/core/warm_roots.hpp):
// which function each cut is a root of (in the caller's order of the cuts) and the sign of each
// h_f at θ = 0.
struct CutOwners {
  int f[kMaxCuts];
  bool neg0[3];
};

// The least gap between sorted cuts (and between a cut and θ = 0 or the period) for which the
// signs are read from the order of the cuts. A certified warm root is a simple root with |h'| >=
// Σ|c|/16 refined to a residual of a few eps Σ|c|, so it is within ~1e-13 of the true root of
// the double polynomial (half that in θ where the search variable is φ = 2θ); a midpoint 2^-31
// (4.7e-10) from its ends lies on the side of every true root that the order says, with a margin
// thousands of times the root error.
inline constexpr double kSignGap = 0x1p-30;

// find_regions' regions and basis with the mode of each interval from the signs instead of
// mode_at at its midpoint. Exact, not a heuristic: when every function is certified (exactly one
// simple root in each window, no other sign change: warm_roots.hpp), the sign of h_f on an
// interval between consecutive cuts is its sign at θ = 0 flipped once per root of f between 0
// and the interval; with the gaps of kSignGap that is also the exact sign at the interval's
// midpoint, which is what mode_at evaluates (trig_eval's sign is exact). So the modes, hence the
// regions and the basis (the same harmonic_basis calls with the same sin, cos of the same
// midpoints), are bit for bit find_regions'. Whatever the order of the cuts is now: nothing of
// an earlier call is reused, so roots of two functions passing each other need no special case.
// Returns false (out, basis untouched) for no cut, a gap below kSignGap, or an odd root count.
inline bool regions_from_signs(double period, const double* cuts_in, int nc, const CutOwners& k, RegionList& out,
                               ModeBasis* basis) {
  if (nc == 0) return false;
  struct Cut {
    double x;
    int f;
  };
  Cut c[kMaxCuts];
  for (int i = 0; i < nc; ++i) c[i] = {cuts_in[i], k.f[i]};
  small_sort(c, nc, [](const Cut& a, const Cut& b) { return a.x < b.x; });
  if (!(c[0].x >= kSignGap && c[nc - 1].x <= period - kSignGap)) return false;
  for (int i = 1; i < nc; ++i)
    if (!(c[i].x - c[i - 1].x >= kSignGap)) return false;
  // Each function has an even number of roots per period (a sign change each).
  int count[3] = {0, 0, 0};
  for (int i = 0; i < nc; ++i) ++count[c[i].f];
  if (count[0] % 2 || count[1] % 2 || count[2] % 2) return false;
  bool neg[3] = {k.neg0[0], k.neg0[1], k.neg0[2]};
  out.n = 0;
  for (int i = 0; i < nc; ++i) {
    neg[c[i].f] = !neg[c[i].f];  // past a simple root of f
    const double a = c[i].x;
    const double b = (i + 1 < nc) ? c[i + 1].x : c[0].x + period;
    const Mode m = mode_from_signs(neg);
    if (basis && m != Mode::none) {
      const double mid = 0.5 * (a + b);  // as TrigAngle(mid) in find_regions
      double Bv[NB];
      generated::harmonic_basis(a, b, std::sin(mid), std::cos(mid), Bv);
      basis->add(m, Bv);
    }
    if (out.n > 0 && out.r[out.n - 1].mode == m) out.r[out.n - 1].to = b;
    else out.r[out.n++] = {a, b, m};
  }
  out.n = merge_regions(out.r, out.n, period);
  return true;
}

// Regions on [0, period) (period 2π, or π when the pattern repeats every π) from the cuts (the
// roots of the three boundary functions, any order, duplicates allowed; sorted here). Each
// region is [from, to) with from in [0, period); the last one may wrap past `period`. With
// `basis`, the harmonic basis of every interval between consecutive cuts in contact is added to
// it (sin, cos of the midpoint shared with the mode evaluation there); it is left empty when
// there is one region only (the caller then uses the exact basis of the whole period).
inline void find_regions(const BoundaryData& B, double period, double* cuts, int nc, RegionList& out,
                         ModeBasis* basis = nullptr) {
  small_sort(cuts, nc, [](double x, double y) { return x < y; });
  nc = static_cast<int>(std::unique(cuts, cuts + nc) - cuts);
  out.n = 0;
  if (nc == 0) {  // no sign change anywhere: one mode, taken at θ = 0 (where sin, cos are cheap)
    out.r[out.n++] = {0.0, period, mode_at(B, 0.0)};
    return;
  }
  // Regions between consecutive cuts, neighbours of the same mode merged as they come.
  for (int i = 0; i < nc; ++i) {
    const double a = cuts[i];
    const double b = (i + 1 < nc) ? cuts[i + 1] : cuts[0] + period;
    if (!(b > a)) continue;
    const TrigAngle mid(0.5 * (a + b));
    const Mode m = mode_at(B, mid);
    if (basis && m != Mode::none) {
      double Bv[NB];
      generated::harmonic_basis(a, b, mid.S, mid.C, Bv);
      basis->add(m, Bv);
    }
    if (out.n > 0 && out.r[out.n - 1].mode == m) out.r[out.n - 1].to = b;
    else out.r[out.n++] = {a, b, m};
  }
  out.n = merge_regions(out.r, out.n, period);
}

// The cuts of the three boundary functions, cold (find_regions' root search of old):
// trig_roots, or on [0, π) trig_roots_half_period. Returns their number (<= kMaxCuts).
inline int cold_cuts(const BoundaryData& B, double period, double* cuts) {
  int nc = 0;
  const bool half = period < kTwoPi;
  for (int f = 0; f < 3; ++f) {
    double r[kMaxTrigRoots];
    int n = half ? trig_roots_half_period(B.poly(f), r) : -1;  // roots in [0, π) directly
    if (n < 0) {
      n = trig_roots(B.poly(f), r);
      if (half)
        for (int k = 0; k < n; ++k) r[k] = std::fmod(r[k], period);
    }
    for (int k = 0; k < n; ++k) cuts[nc++] = r[k];  // n <= kMaxTrigRoots, 3 functions
  }
  return nc;
}

// The kernels for a region covering the whole period (only B[0] read) when the law set is one
// of the registry's; null for kernels given explicitly (then the general kernels are used).
inline const generated::MeanKernels* mean_kernels(const LawKernels* law) {
  for (size_t i = 0; i < std::size(generated::kLaws); ++i)
    if (law == &generated::kLaws[i]) return &generated::kMeanKernels[i];
  return nullptr;
}

// The harmonic basis of a region covering the whole period [0, period), exactly: ∫ cos kθ = 0,
// and ∫ sin kθ = 0 over [0, 2π), 2/k (k odd) or 0 (k even) over [0, π).
inline void full_period_basis(double period, double* Bv) {
  constexpr int K = generated::kHarmonics;
  Bv[0] = period;
  for (int k = 1; k <= K; ++k) {
    Bv[k] = 0.0;
    Bv[K + k] = (period < kTwoPi && k % 2 == 1) ? 2.0 / k : 0.0;
  }
}


// The regions over the whole circle as Evaluation::regions lists them, from those of one period
// (the reduced pattern repeated at θ + π): from in [0, 2π), ascending, no empty region. full
// must hold 2 r.n regions. Returns their number.
inline int full_circle(const RegionList& r, bool reduced, Region* full) {
  constexpr double pi = std::numbers::pi;
  int n = 0;
  if (reduced && r.n > 1) {
    for (int i = 0; i < r.n; ++i) full[n++] = r.r[i];
    for (int i = 0; i < r.n; ++i) full[n++] = {r.r[i].from + pi, r.r[i].to + pi, r.r[i].mode, r.r[i].roll};
  } else if (reduced) {
    full[n++] = Region{0.0, kTwoPi, r.r[0].mode, r.r[0].roll};
  } else {
    for (int i = 0; i < r.n; ++i) full[n++] = r.r[i];
  }
  for (int i = 0; i < n; ++i)
    if (full[i].from >= kTwoPi) full[i].from -= kTwoPi, full[i].to -= kTwoPi;
  // The θ + π image of a region narrower than ulp(π) (e.g. [0, 1e-21)) rounds to an empty
  // [π, π); it has its Leibniz terms, but is no region: drop it and merge neighbours of the
  // same mode (circularly). small_sort is stable: the list is in circular order already.
  int w = 0;
  for (int i = 0; i < n; ++i)
    if (full[i].to > full[i].from) full[w++] = full[i];
  const bool collapsed = w < n;
  n = w;
  small_sort(full, n, [](const Region& a, const Region& b) { return a.from < b.from; });
  if (collapsed) n = merge_regions(full, n, kTwoPi);
  return n;
}

}  // namespace gt::core
