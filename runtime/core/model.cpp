// evaluate(q): regions, region integrals (generated kernels), Leibniz terms, void ratio.
#include "gt/model.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <stdexcept>
#include <string>

#include "generated/registry.hpp"
#include "runtime/core/law_kernels.hpp"
#include "runtime/core/trig_roots.hpp"

namespace gt {

using std::numbers::pi;

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::none: return "none";
    case Mode::slide_plus: return "slide+";
    case Mode::slide_minus: return "slide-";
    case Mode::stick: return "stick";
  }
  return "?";
}

double block_scale(const Tangent& J, double R) {
  double c = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double scaled = std::abs(J[i][j]) / ((i >= 4 ? R : 1.0) * (j >= 4 ? R : 1.0));
      c = std::max(c, scaled);
    }
  return c;
}

const LawKernels& find_law(const std::string& name) {
  for (const auto& L : generated::kLaws)
    if (name == L.name) return L;
  std::string known;
  for (const auto& L : generated::kLaws) known += (known.empty() ? "" : ", ") + std::string(L.name);
  throw std::invalid_argument("parameter law = '" + name + "' is unknown (known: " + known + ")");
}

Model::Model(ModelParams p) : Model(std::move(p), nullptr) {}

Model::Model(ModelParams p, const LawKernels* law) : p_(std::move(p)) {
  p_.validate();
  cp_ = p_.contact();
  law_ = law ? law : &find_law(p_.law);
}

namespace {

constexpr double kTwoPi = 2.0 * pi;

struct BoundaryData {
  BoundaryData(const double* h_, const double* dh_dq_) : h(h_), dh_dq(dh_dq_) {
    for (int f = 0; f < 3; ++f) {
      double m = 0;
      for (int c = 0; c < 5; ++c) m = std::max(m, std::abs(p[f][c] = h[5 * f + c]));
      // The mode rule needs signs only: with tiny or huge coefficients (absurd but valid
      // parameters such as k_n = 1e-319) h would underflow to 0 or overflow between roots, so
      // decide on h scaled by a power of two (exact) to max |c_k| in [1, 2), as trig_roots does.
      u[f] = p[f];
      if (m > 0 && std::isfinite(m) && !(m > 1e-250 && m < 1e250)) {
        const int e = std::ilogb(m);
        for (int c = 0; c < 5; ++c) u[f][c] = std::scalbn(p[f][c], -e);
      }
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
Mode mode_at(const BoundaryData& B, const TrigAngle& a) {
  if (!(trig_eval(B.sign_poly(0), a) < 0)) return Mode::none;
  if (trig_eval(B.sign_poly(1), a) >= 0) return Mode::slide_plus;
  if (trig_eval(B.sign_poly(2), a) <= 0) return Mode::slide_minus;
  return Mode::stick;
}
Mode mode_at(const BoundaryData& B, double theta) { return mode_at(B, TrigAngle(theta)); }

// Which boundary function changes sign between two modes (for dθ_b/dq).
int owner(Mode a, Mode b) {
  if (a == Mode::none || b == Mode::none) return 0;  // loss of contact: h_c
  if (a == Mode::slide_plus || b == Mode::slide_plus) return 1;
  return 2;
}

// A fixed-capacity region list (no allocation): at most one region per cut, and the cuts are
// the roots of three boundary functions.
constexpr int kMaxCuts = 3 * kMaxTrigRoots;
struct RegionList {
  Region r[kMaxCuts];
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

// Regions on [0, period) (period 2π, or π when the pattern repeats every π). Each region
// is [from, to) with from in [0, period); the last one may wrap past `period`. With `basis`,
// the harmonic basis of every interval between consecutive cuts in contact is added to it
// (sin, cos of the midpoint shared with the mode evaluation there); it is left empty when
// there is one region only (the caller then uses the exact basis of the whole period).
// Regions r[0, n) in circular order over one period: neighbours of the same mode merged, the last
// into the first across θ = 0 (keeping `from` in [0, period)), a single region made the whole
// period, and the list sorted by `from` (small_sort is stable). Returns the new count.
int merge_regions(Region* r, int n, double period) {
  int w = 0;
  for (int i = 0; i < n; ++i) {
    if (w > 0 && r[w - 1].mode == r[i].mode) r[w - 1].to = r[i].to;
    else r[w++] = r[i];
  }
  n = w;
  if (n > 1 && r[0].mode == r[n - 1].mode) {
    r[0].from = r[n - 1].from;
    r[0].to += period;
    --n;
    if (r[0].from >= period) {
      r[0].from -= period;
      r[0].to -= period;
    }
  }
  if (n == 1) {
    r[0] = {0.0, period, r[0].mode};
    return 1;
  }
  small_sort(r, n, [](const Region& x, const Region& y) { return x.from < y.from; });
  return n;
}

void find_regions(const BoundaryData& B, double period, RegionList& out, ModeBasis* basis = nullptr) {
  double cuts[kMaxCuts];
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

// The kernels for a region covering the whole period (only B[0] read) when the law set is one
// of the registry's; null for kernels given explicitly (then the general kernels are used).
const generated::MeanKernels* mean_kernels(const LawKernels* law) {
  for (size_t i = 0; i < std::size(generated::kLaws); ++i)
    if (law == &generated::kLaws[i]) return &generated::kMeanKernels[i];
  return nullptr;
}

// The harmonic basis of a region covering the whole period [0, period), exactly: ∫ cos kθ = 0,
// and ∫ sin kθ = 0 over [0, 2π), 2/k (k odd) or 0 (k even) over [0, π).
void full_period_basis(double period, double* Bv) {
  constexpr int K = generated::kHarmonics;
  Bv[0] = period;
  for (int k = 1; k <= K; ++k) {
    Bv[k] = 0.0;
    Bv[K + k] = (period < kTwoPi && k % 2 == 1) ? 2.0 / k : 0.0;
  }
}

const char* const kQ[6] = {"e11", "e12", "e21", "e22", "k1", "k2"};

// Absurd but valid inputs (R = 5e-324, a shear strain of 1e303, ...) overflow
// double: refuse them by name rather than return inf or NaN, or modes decided on inf.
[[noreturn]] void overflows(const std::string& what, double v, const State& q, const ModelParams& p) {
  std::string at;
  for (int i = 0; i < 6; ++i) at += (i ? ", " : "") + std::string(kQ[i]) + " = " + format_double(q[i]);
  std::string with;
  for (const auto& [k, x] : p.describe())
    if (k != "f_initial_source") with += (with.empty() ? "" : ", ") + k + " = " + x;
  throw std::invalid_argument(what + " = " + format_double(v) + " is not finite in double: the state (" + at +
                              ") with the parameters (" + with + ") is out of the range of double arithmetic");
}

// The boundary functions' coefficients must be finite for the root finder and the mode rule.
void check_boundary(const double* h, const State& q, const ModelParams& p) {
  static const char* const kH[3] = {"h_c", "h_+", "h_-"};
  for (int k = 0; k < 15; ++k)
    if (!std::isfinite(h[k]))
      overflows(std::string("boundary function ") + kH[k / 5] + " coefficient " + std::to_string(k % 5), h[k], q, p);
}

}  // namespace

double Model::checked_void_ratio(const State& q) const {
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(q[i]))
      throw std::invalid_argument(std::string("state ") + kQ[i] + " = " + format_double(q[i]) + " is not finite");
  // (3.25) void ratio, valid where (3.23) gives 0 <= N <= 6.
  const double nu = void_ratio(p_.nu0, q[0], q[3]);
  if (!(nu >= nu_min() && nu <= nu_max()))
    throw std::domain_error("state void ratio nu = " + format_double(nu) + " (3.25) is outside [" +
                            format_double(nu_min()) + ", " + format_double(nu_max()) +
                            "], the range of (3.23) where 0 <= N <= 6");
  return nu;
}

std::vector<Region> Model::regions(const State& q) const {
  checked_void_ratio(q);
  double h[15];
  law_->boundary(cp_, q.data(), h, nullptr);  // values only
  check_boundary(h, q, p_);
  RegionList list;
  find_regions(BoundaryData{h, nullptr}, kTwoPi, list);
  return std::vector<Region>(list.r, list.r + list.n);
}

Pointwise Model::pointwise(const State& q) const {
  Pointwise w;
  w.nu_ = checked_void_ratio(q);
  w.law_ = law_;
  w.cp_ = cp_;
  w.q_ = q;
  law_->boundary(cp_, q.data(), w.h_, nullptr);  // the mode rule needs values only
  check_boundary(w.h_, q, p_);
  // the prefactor of (3.17)–(3.18): 1/(πR(1+ν)) · N/(2π)
  w.P_ = coordination_number(w.nu_) / (2.0 * pi * pi * p_.R * (1.0 + w.nu_));
  return w;
}

Mode Pointwise::mode(double theta) const { return mode_at(BoundaryData{h_, nullptr}, theta); }

void Pointwise::integrand(double theta, Mode m, double* w) const {
  if (m == Mode::none) {
    for (int i = 0; i < 6; ++i) w[i] = 0.0;
    return;
  }
  law_->integrand[static_cast<int>(m)](cp_, q_.data(), theta, w);
  for (int i = 0; i < 6; ++i) w[i] *= P_;
}

void Pointwise::integrand(double theta, double* w) const { integrand(theta, mode(theta), w); }

Contact Model::contact(const State& q, double theta) const {
  double h[15];
  law_->boundary(cp_, q.data(), h, nullptr);  // values only
  check_boundary(h, q, p_);
  Contact c;
  c.mode = mode_at(BoundaryData{h, nullptr}, theta);
  // Δu and Δω do not depend on the mode: take them from any mode's kernel.
  const Mode m = c.mode == Mode::none ? Mode::stick : c.mode;
  double out[6];
  law_->contact[static_cast<int>(m)](cp_, q.data(), theta, out);
  c.du_n = out[0], c.du_t = out[1], c.dw = out[2];
  if (c.mode != Mode::none) c.f_n = out[3], c.f_t = out[4], c.M = out[5];
  return c;
}

Evaluation Model::evaluate(const State& q, bool with_tangent, bool allow_reduced) const {
  Evaluation ev;
  const double nu = checked_void_ratio(q);
  ev.nu = nu;
  // (3.23) coordination number and the prefactor of (3.17)–(3.18): 1/(πR(1+ν)) · N/(2π).
  const double N = coordination_number(nu);
  const double P = N / (2.0 * pi * pi * p_.R * (1.0 + nu));
  const double dP_dnu =
      (coordination_number_dnu(nu) * (1.0 + nu) - N) / (2.0 * pi * pi * p_.R * (1.0 + nu) * (1.0 + nu));

  // The generated boundary functions and region kernels skip the q-derivatives when given a
  // null output for them: s alone needs none.
  double h[15], dh_dq[90];
  law_->boundary(cp_, q.data(), h, with_tangent ? dh_dq : nullptr);
  check_boundary(h, q, p_);
  const BoundaryData B{h, with_tangent ? dh_dq : nullptr};

  // κ = 0 and χ = 0: the mode pattern repeats every π; integrate [0, π) and double with the
  // κ = 0 kernels (the paper's (3.20)–(3.21)). Otherwise the general kernels on [0, 2π).
  const bool reduced = allow_reduced && q[4] == 0.0 && q[5] == 0.0 && cp_.chi == 0.0;
  ev.reduced_kernel = reduced;
  const double period = reduced ? pi : kTwoPi;
  RegionList regions;
  ModeBasis basis;  // the basis summed per mode (the kernels are linear in it)
  find_regions(B, period, regions, &basis);
  if (regions.n == 1) {  // one region covering the period: its exact basis
    basis = ModeBasis{};
    if (regions.r[0].mode != Mode::none) {
      double Bv[NB];
      full_period_basis(period, Bv);
      basis.add(regions.r[0].mode, Bv);
    }
  }
  const auto& Bsum = basis.B;
  const auto& used = basis.used;
  double raw[6] = {0}, rawJ[36], leibniz[36];
  if (with_tangent) std::fill(rawJ, rawJ + 36, 0.0), std::fill(leibniz, leibniz + 36, 0.0);
  // One region covering the period (all contacts in one mode, the common case): the mean
  // kernel, which reads B[0] only.
  const generated::MeanKernels* mean = regions.n == 1 ? mean_kernels(law_) : nullptr;
  for (int m = 1; m < 4; ++m) {
    if (!used[m]) continue;
    double s_r[6], ds_r[36];
    const RegionFn kernel = mean ? (reduced ? mean->kappa0_chi0 : mean->full)[m]
                                 : (reduced ? law_->region_kappa0_chi0 : law_->region)[m];
    kernel(cp_, q.data(), Bsum[m], s_r, with_tangent ? ds_r : nullptr);
    for (int i = 0; i < 6; ++i) raw[i] += s_r[i];
    if (with_tangent)
      for (int i = 0; i < 36; ++i) rawJ[i] += ds_r[i];
  }
  if (reduced) {
    for (double& v : raw) v *= 2.0;
    if (with_tangent)
      for (double& v : rawJ) v *= 2.0;
  }

  // The regions over the whole circle (the reduced pattern repeated at θ + π).
  if (reduced && regions.n > 1) {
    ev.regions.reserve(2 * regions.n);
    ev.regions.assign(regions.r, regions.r + regions.n);
    for (int i = 0; i < regions.n; ++i) {
      const Region& r = regions.r[i];
      ev.regions.push_back({r.from + pi, r.to + pi, r.mode});
    }
  } else if (reduced) {
    ev.regions.assign(1, Region{0.0, kTwoPi, regions.r[0].mode});
  } else {
    ev.regions.assign(regions.r, regions.r + regions.n);
  }

  if (with_tangent) {
    // Leibniz terms: a boundary θ_b between modes L (before) and R (after) contributes
    // (w_L − w_R)(θ_b) ⊗ dθ_b/dq, with dθ_b/dq = −(∂h/∂q)/(∂h/∂θ) for the h that changes sign.
    auto boundary_term = [&](const Region& L, const Region& R) {
      const TrigAngle theta(std::fmod(L.to, kTwoPi));
      const int f = owner(L.mode, R.mode);
      const double dh_dtheta = trig_deriv(B.poly(f), theta);
      // The integrands w_L, w_R at θ_b: the (general) region kernels with the point basis,
      // computed once for both, give the integrands (values only).
      double Bp[NB];
      generated::point_basis_cs(theta.C, theta.S, Bp);
      double wl[6] = {0}, wr[6] = {0};
      if (L.mode != Mode::none) law_->region[static_cast<int>(L.mode)](cp_, q.data(), Bp, wl, nullptr);
      if (R.mode != Mode::none) law_->region[static_cast<int>(R.mode)](cp_, q.data(), Bp, wr, nullptr);
      for (int j = 0; j < 6; ++j) {
        const double dtheta = -trig_eval(B.dpoly(f, j), theta) / dh_dtheta;
        if (dtheta == 0.0) continue;
        for (int k = 0; k < 6; ++k) leibniz[6 * k + j] += (wl[k] - wr[k]) * dtheta;
      }
    };
    if (reduced) {
      // The boundaries of [0, π) and the same at θ_b + π, where the modes are the same. At
      // κ = 0, χ = 0 (the symmetry the κ = 0 kernels rest on), under θ → θ + π the σ integrands
      // and ∂h/∂ε are even, the μ integrands and ∂h/∂κ odd: the second copy doubles the
      // (σ, ε) and (μ, κ) blocks and cancels the others (which the κ = 0 kernels give as 0 too).
      const int n = regions.n;
      if (n > 1) {
        for (int i = 0; i < n; ++i) boundary_term(regions.r[i], regions.r[(i + 1) % n]);
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) leibniz[6 * i + j] *= ((i < 4) == (j < 4)) ? 2.0 : 0.0;
      }
    } else {
      const size_t n = ev.regions.size();
      if (n > 1)
        for (size_t i = 0; i < n; ++i) boundary_term(ev.regions[i], ev.regions[(i + 1) % n]);
    }
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        // ν depends on q through ε11 + ε22 (3.25)
        const double dnu = (j == 0 || j == 3) ? (1.0 + p_.nu0) : 0.0;
        ev.J_leibniz[i][j] = P * leibniz[6 * i + j];
        ev.J[i][j] = P * (rawJ[6 * i + j] + leibniz[6 * i + j]) + dP_dnu * dnu * raw[i];
      }
  }
  for (int i = 0; i < 6; ++i) ev.s[i] = P * raw[i];
  static const char* const kS[6] = {"s11", "s12", "s21", "s22", "m1", "m2"};
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(ev.s[i])) overflows(std::string("response ") + kS[i], ev.s[i], q, p_);
    for (int j = 0; j < 6 && with_tangent; ++j) {  // (J is zero without the tangent)
      if (!std::isfinite(ev.J[i][j]))
        overflows("tangent d" + std::string(kS[i]) + "/d" + kQ[j], ev.J[i][j], q, p_);
      if (!std::isfinite(ev.J_leibniz[i][j]))
        overflows("Leibniz part of d" + std::string(kS[i]) + "/d" + kQ[j], ev.J_leibniz[i][j], q, p_);
    }
  }
  for (Region& r : ev.regions) {
    if (r.from >= kTwoPi) {
      r.from -= kTwoPi;
      r.to -= kTwoPi;
    }
  }
  // The θ + π image of a region narrower than ulp(π) (e.g. [0, 1e-21)) rounds to an empty
  // [π, π); it has its Leibniz terms above, but is no region: drop it and merge neighbours of
  // the same mode (circularly). small_sort is stable: the list is in circular order already.
  const auto empty = [](const Region& r) { return !(r.to > r.from); };
  const bool collapsed = std::any_of(ev.regions.begin(), ev.regions.end(), empty);
  std::erase_if(ev.regions, empty);
  small_sort(ev.regions.data(), static_cast<int>(ev.regions.size()),
             [](const Region& a, const Region& b) { return a.from < b.from; });
  if (collapsed)
    ev.regions.resize(merge_regions(ev.regions.data(), static_cast<int>(ev.regions.size()), kTwoPi));
  return ev;
}

}  // namespace gt
