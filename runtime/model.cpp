// evaluate(q): regions, region integrals (generated kernels), Leibniz terms, void ratio.
#include "runtime/model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "generated/registry.hpp"
#include "runtime/law_kernels.hpp"
#include "runtime/trig_roots.hpp"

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
  const double* h;      // 3 × 5 harmonic coefficients of h_c, h_+, h_-
  const double* dh_dq;  // their q-derivatives, [(5f + c) * 6 + j]
  TrigPoly2 poly(int f) const { return {h[5 * f], h[5 * f + 1], h[5 * f + 2], h[5 * f + 3], h[5 * f + 4]}; }
  TrigPoly2 dpoly(int f, int j) const {
    TrigPoly2 d;
    for (int c = 0; c < 5; ++c) d[c] = dh_dq[(5 * f + c) * 6 + j];
    return d;
  }
};

// h scaled by a power of two (exact) so that max |c_k| is in [1, 2), as trig_roots does: the mode
// rule needs signs only, and with tiny coefficients (absurd but valid parameters such as
// k_n = 1e-319) the values of h would underflow to 0 and flip the mode between roots.
TrigPoly2 unit(const TrigPoly2& c) {
  double m = 0;
  for (double v : c) m = std::max(m, std::abs(v));
  if (!(m > 0) || !std::isfinite(m)) return c;
  const int e = std::ilogb(m);
  TrigPoly2 u;
  for (int k = 0; k < 5; ++k) u[k] = std::scalbn(c[k], -e);
  return u;
}

// The mode rule of MODEL.md §6, evaluated (never inferred from root order).
Mode mode_at(const BoundaryData& B, double theta) {
  if (!(trig_eval(unit(B.poly(0)), theta) < 0)) return Mode::none;
  if (trig_eval(unit(B.poly(1)), theta) >= 0) return Mode::slide_plus;
  if (trig_eval(unit(B.poly(2)), theta) <= 0) return Mode::slide_minus;
  return Mode::stick;
}

// Which boundary function changes sign between two modes (for dθ_b/dq).
int owner(Mode a, Mode b) {
  if (a == Mode::none || b == Mode::none) return 0;  // loss of contact: h_c
  if (a == Mode::slide_plus || b == Mode::slide_plus) return 1;
  return 2;
}

// Regions on [0, period) (period 2π, or π when the pattern repeats every π). Each region
// is [from, to) with from in [0, period); the last one may wrap past `period`.
std::vector<Region> find_regions(const BoundaryData& B, double period) {
  std::vector<double> cuts;
  for (int f = 0; f < 3; ++f)
    for (double r : trig_roots(B.poly(f)))
      cuts.push_back(period < kTwoPi ? std::fmod(r, period) : r);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  if (cuts.empty()) return {{0.0, period, mode_at(B, 0.5 * period)}};

  std::vector<Region> raw;
  for (size_t i = 0; i < cuts.size(); ++i) {
    const double a = cuts[i];
    const double b = (i + 1 < cuts.size()) ? cuts[i + 1] : cuts[0] + period;
    if (!(b > a)) continue;
    raw.push_back({a, b, mode_at(B, 0.5 * (a + b))});
  }
  // Merge neighbours of the same mode, circularly.
  std::vector<Region> out;
  for (const Region& r : raw) {
    if (!out.empty() && out.back().mode == r.mode) out.back().to = r.to;
    else out.push_back(r);
  }
  if (out.size() > 1 && out.front().mode == out.back().mode) {
    out.front().from = out.back().from;
    out.front().to += period;
    out.pop_back();
    // keep `from` in [0, period)
    if (out.front().from >= period) {
      out.front().from -= period;
      out.front().to -= period;
    }
  }
  if (out.size() == 1) return {{0.0, period, out.front().mode}};
  std::sort(out.begin(), out.end(), [](const Region& a, const Region& b) { return a.from < b.from; });
  return out;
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

}  // namespace

Contact Model::contact(const State& q, double theta) const {
  double h[15], dh_dq[90];
  law_->boundary(cp_, q.data(), h, dh_dq);
  Contact c;
  c.mode = mode_at(BoundaryData{h, dh_dq}, theta);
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
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(q[i]))
      throw std::invalid_argument(std::string("state ") + kQ[i] + " = " + format_double(q[i]) + " is not finite");
  // (3.25) void ratio, (3.23) coordination number, and the prefactor of (3.17)–(3.18):
  // 1/(πR(1+ν)) · N/(2π).
  const double nu = p_.nu0 + (1.0 + p_.nu0) * (q[0] + q[3]);
  if (!(nu >= nu_min() && nu <= nu_max()))
    throw std::domain_error("state void ratio nu = " + format_double(nu) + " (3.25) is outside [" +
                            format_double(nu_min()) + ", " + format_double(nu_max()) +
                            "], the range of (3.23) where 0 <= N <= 6");
  ev.nu = nu;
  const double N = coordination_number(nu);
  const double P = N / (2.0 * pi * pi * p_.R * (1.0 + nu));
  const double dP_dnu =
      (coordination_number_dnu(nu) * (1.0 + nu) - N) / (2.0 * pi * pi * p_.R * (1.0 + nu) * (1.0 + nu));

  double h[15], dh_dq[90];
  law_->boundary(cp_, q.data(), h, dh_dq);
  static const char* const kH[3] = {"h_c", "h_+", "h_-"};
  for (int k = 0; k < 15; ++k)
    if (!std::isfinite(h[k]))
      overflows(std::string("boundary function ") + kH[k / 5] + " coefficient " + std::to_string(k % 5), h[k], q, p_);
  const BoundaryData B{h, dh_dq};

  // κ = 0 and χ = 0: the mode pattern repeats every π; integrate [0, π) and double with the
  // κ = 0 kernels (the paper's (3.20)–(3.21)). Otherwise the general kernels on [0, 2π).
  const bool reduced = allow_reduced && q[4] == 0.0 && q[5] == 0.0 && cp_.chi == 0.0;
  ev.reduced_kernel = reduced;
  const double period = reduced ? pi : kTwoPi;
  const std::vector<Region> regions = find_regions(B, period);

  double raw[6] = {0}, rawJ[36] = {0}, leibniz[36] = {0};
  double Bv[generated::kBasisSize], s_r[6], ds_r[36];
  for (const Region& r : regions) {
    if (r.mode == Mode::none) continue;
    generated::harmonic_basis(r.from, r.to, Bv);
    const RegionFn kernel = (reduced ? law_->region_kappa0_chi0 : law_->region)[static_cast<int>(r.mode)];
    kernel(cp_, q.data(), Bv, s_r, ds_r);
    for (int i = 0; i < 6; ++i) raw[i] += s_r[i];
    for (int i = 0; i < 36; ++i) rawJ[i] += ds_r[i];
  }
  if (reduced) {
    for (double& v : raw) v *= 2.0;
    for (double& v : rawJ) v *= 2.0;
  }

  // The regions over the whole circle (the reduced pattern repeated at θ + π).
  ev.regions = regions;
  if (reduced && !(regions.size() == 1 && regions[0].to - regions[0].from >= period)) {
    for (const Region& r : regions) ev.regions.push_back({r.from + pi, r.to + pi, r.mode});
  } else if (reduced) {
    ev.regions = {{0.0, kTwoPi, regions[0].mode}};
  }

  if (with_tangent) {
    // Leibniz terms: a boundary θ_b between modes L (before) and R (after) contributes
    // (w_L − w_R)(θ_b) ⊗ dθ_b/dq, with dθ_b/dq = −(∂h/∂q)/(∂h/∂θ) for the h that changes sign.
    const size_t n = ev.regions.size();
    if (n > 1) {
      for (size_t i = 0; i < n; ++i) {
        const Region& L = ev.regions[i];
        const Region& R = ev.regions[(i + 1) % n];
        const double theta = std::fmod(L.to, kTwoPi);
        const int f = owner(L.mode, R.mode);
        const double dh_dtheta = trig_deriv(B.poly(f), theta);
        double wl[6] = {0}, wr[6] = {0};
        if (L.mode != Mode::none) law_->integrand[static_cast<int>(L.mode)](cp_, q.data(), theta, wl);
        if (R.mode != Mode::none) law_->integrand[static_cast<int>(R.mode)](cp_, q.data(), theta, wr);
        for (int j = 0; j < 6; ++j) {
          const double dtheta = -trig_eval(B.dpoly(f, j), theta) / dh_dtheta;
          if (dtheta == 0.0) continue;
          for (int k = 0; k < 6; ++k) leibniz[6 * k + j] += (wl[k] - wr[k]) * dtheta;
        }
      }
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
    for (int j = 0; j < 6; ++j) {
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
  // the same mode (circularly). Stable sort: the list is in circular order already.
  const auto empty = [](const Region& r) { return !(r.to > r.from); };
  const bool collapsed = std::any_of(ev.regions.begin(), ev.regions.end(), empty);
  std::erase_if(ev.regions, empty);
  std::stable_sort(ev.regions.begin(), ev.regions.end(), [](const Region& a, const Region& b) { return a.from < b.from; });
  if (collapsed) {
    std::vector<Region> merged;
    for (const Region& r : ev.regions) {
      if (!merged.empty() && merged.back().mode == r.mode) merged.back().to = r.to;
      else merged.push_back(r);
    }
    if (merged.size() > 1 && merged.front().mode == merged.back().mode) {
      merged.back().to = merged.front().to + kTwoPi;
      merged.erase(merged.begin());
    }
    if (merged.size() == 1) merged = {{0.0, kTwoPi, merged.front().mode}};
    ev.regions = std::move(merged);
  }
  return ev;
}

}  // namespace gt
