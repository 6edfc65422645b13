// The allocation-free evaluation at one state behind Model::evaluate_point and Model::evaluate:
// void ratio (3.25), boundary functions, regions (roots cold or warm), region kernels,
// Leibniz terms, each failure reported as a Status (and, for evaluate's messages, a Failure).
#include <cmath>
#include <numbers>

#include "runtime/core/compensated.hpp"
#include "runtime/core/model_internals.hpp"
#include "runtime/core/quadrature_path.hpp"
#include "runtime/core/regions.hpp"
#include "runtime/core/rolling.hpp"
#include "runtime/core/warm_roots.hpp"

namespace gt {

namespace {

using std::numbers::pi;
using namespace core;

// Workspace::data: [0] a tag that this layout was written (garbage is not trusted), then one
// slot of warm::kSlot doubles per boundary function.
constexpr double kWorkspaceTag = 0x1.6a09e667f3bcdp+7;  // an arbitrary value, √2 · 128
constexpr int kSlotBase = 8;
static_assert(kSlotBase + 3 * warm::kSlot <= static_cast<int>(sizeof(Workspace::data) / sizeof(double)));

double* workspace_slots(Workspace* ws) {
  if (!ws) return nullptr;
  if (!ws->valid || ws->data[0] != kWorkspaceTag) {
    for (double& d : ws->data) d = 0.0;  // every slot: no certificate
    ws->data[0] = kWorkspaceTag;
    ws->valid = true;
  }
  return ws->data + kSlotBase;
}

Status fail(detail::Failure* why, detail::Failure::Kind kind, int i, int j, double v, Status st) {
  if (why) *why = {kind, i, j, v};
  return st;
}

// 0 when every x[0, n) is finite (x·0 is NaN for ±inf and NaN), NaN otherwise. Four partial
// sums: one running sum is a chain of dependent additions the compiler may not reorder (it
// cost ~400 instructions per state with J); lanes in a fixed order vectorise.
double non_finite(const double* x, int n) {
  double acc[4] = {0.0, 0.0, 0.0, 0.0};
  int k = 0;
  for (; k + 4 <= n; k += 4)
    for (int l = 0; l < 4; ++l) acc[l] += x[k + l] * 0.0;
  for (; k < n; ++k) acc[0] += x[k] * 0.0;
  return (acc[0] + acc[1]) + (acc[2] + acc[3]);
}

}  // namespace

Status ModelInternals::evaluate(const Model& m, const double* q, double* s, double* J, double* J_leibniz,
                                RegionBuffer* rb, PointInfo* info, Workspace* ws, bool allow_reduced,
                                detail::Failure* why) noexcept {
  using F = detail::Failure;
  const ModelParams& p_ = m.params();
  const ContactParams& cp_ = m.contact_params();
  const LawKernels* const law_ = &m.law();
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(q[i])) return fail(why, F::state, i, 0, q[i], Status::non_finite_input);
  // (3.25) void ratio, valid where (3.23) gives 0 <= N <= 6.
  const double nu = void_ratio(p_.nu0, q[0], q[3]);
  if (!void_ratio_allowed(nu, p_.void_ratio_limit)) return fail(why, F::void_ratio, 0, 0, nu, Status::void_ratio_out_of_range);
  // (3.23) coordination number and the prefactor of (3.17)–(3.18): 1/(πR(1+ν)) · N/(2π).
  const double N = coordination_number(nu, p_.void_ratio_limit);
  const double P = N / (2.0 * pi * pi * p_.R * (1.0 + nu));
  const bool with_tangent = J != nullptr;

  // The generated boundary functions and region kernels skip the q-derivatives when given a
  // null output for them: s alone needs none.
  double h[15], dh_dq[90];
  law_->boundary(cp_, q, h, with_tangent ? dh_dq : nullptr);
  if (non_finite(h, 15) != 0.0)
    for (int k = 0; k < 15; ++k)
      if (!std::isfinite(h[k])) return fail(why, F::boundary, k, 0, h[k], Status::response_overflow);
  const BoundaryData B{h, with_tangent ? dh_dq : nullptr};

  // κ = 0 and χ = 0: the mode pattern repeats every π; integrate [0, π) and double with the
  // κ = 0 kernels (the paper's (3.20)–(3.21)). Otherwise the general kernels on [0, 2π).
  // A law with a rolling limit (LAWS.md §1): its condition is skipped where it is inactive (κ = 0,
  // rolling_inactive), and the κ = 0 kernels (its roll_stick modes only) are taken only then.
  const RollingKernels* const rk = law_->rolling;
  const bool rolling = rk && !rolling_inactive(*rk, cp_, q);
  // A law on the quadrature path integrates the whole circle: it has no κ = 0 kernels.
  const bool quadrature = law_->uses_quadrature();
  const bool reduced = allow_reduced && !quadrature && q[4] == 0.0 && q[5] == 0.0 && cp_.chi == 0.0 && !rolling;
  const double period = reduced ? pi : kTwoPi;
  // The cuts: the roots of h_c, h_+, h_-, warm from the workspace's certificates where they
  // hold, else cold (and anchored anew in the workspace).
  double cuts[kMaxCuts];
  CutOwners owners;
  int nc = 0, cold = 0;
  double* slots = workspace_slots(ws);
  // Workspace::strict: with J, a function whose roots carry a jump of M (κ ≠ 0: h_c always,
  // h_± when k_s ≠ k_ns) goes cold, so that J equals the cold path's to rounding.
  const bool m_jumps = ws && ws->strict && with_tangent && (q[4] != 0.0 || q[5] != 0.0);
  for (int f = 0; f < 3; ++f) {
    double r[kMaxTrigRoots];
    double* slot = slots ? slots + f * warm::kSlot : nullptr;
    const bool go_cold = m_jumps && (f == 0 || p_.k_s != p_.k_ns);
    int n = slot && !go_cold ? warm::warm_roots(B.poly(f), reduced, r, slot) : -1;
    if (n < 0) {
      bool dropped = false;
      n = warm::cold_roots(B.poly(f), reduced, r, slot, dropped);
      ++cold;
      if (dropped) return fail(why, F::roots, f, 0, 0.0, Status::iteration_limit);
    }
    for (int k = 0; k < n; ++k) owners.f[nc] = f, cuts[nc++] = r[k];
  }
  // Near total loss of contact (every force small against its terms) the response is
  // recomputed in double-double below, from these cuts (find_regions sorts them in place).
  const bool compensate = !quadrature && needs_compensation(B.poly(0), cp_) && g_compensation;
  double cuts_in[kMaxCuts];
  if (compensate) std::copy(cuts, cuts + nc, cuts_in);
  RegionList regions;
  ModeBasis basis;  // the basis summed per mode (the kernels are linear in it)
  // Every function certified warm: the modes from the signs at θ = 0 and the order of the cuts
  // (regions_from_signs, exact), no mode rule at the midpoints. h_f(0) = c0 + c1 + c3 (scaled
  // copies: no overflow), its sign trusted only above its rounding bound.
  bool from_signs = false;
  if (slots && cold == 0) {
    bool clear = true;
    for (int f = 0; f < 3; ++f) {
      const TrigPoly2& u = B.sign_poly(f);
      const double v = u[0] + u[1] + u[3];
      clear = clear && std::abs(v) > 4.0 * 0x1p-52 * (std::abs(u[0]) + std::abs(u[1]) + std::abs(u[3]));
      owners.neg0[f] = v < 0;
    }
    if (clear && nc == 0) {
      // No cut: find_regions' one region with mode_at(B, 0), whose three values at θ = 0 are
      // these v bit for bit (sin 0 = 0, cos 0 = 1), their signs trusted above the same bound.
      regions.r[0] = {0.0, period, mode_from_signs(owners.neg0)};
      regions.n = 1;
      from_signs = true;
    } else {
      from_signs = clear && regions_from_signs(period, cuts, nc, owners, regions, rolling ? nullptr : &basis);
    }
  }
  if (!from_signs) find_regions(B, period, cuts, nc, regions, rolling ? nullptr : &basis);
  // With a rolling limit: the product regions, the tangential ones cut at the roots of their g
  // pair, and their basis per product mode (rolling.hpp).
  RollingData G;
  RollingRoots rroots;
  RegionList product;
  ProductBasis pbasis;
  if (rolling) {
    int bad = 0;
    if (!G.compute(*rk, cp_, q, with_tangent, bad))
      return fail(why, F::boundary, 15 + bad, 0, G.g[bad], Status::response_overflow);
    if (!rolling_roots(G, regions, rroots) || !split_rolling(G, rroots, regions, product, &pbasis))
      return fail(why, F::roots, 3, 0, 0.0, Status::iteration_limit);
  }
  const RegionList& regs = rolling ? product : regions;
  // The region kernel of a product mode (the roll_stick ones are the law's own).
  auto region_kernel = [&](Mode m, RollMode r) {
    return r == RollMode::stick ? (reduced ? law_->region_kappa0_chi0 : law_->region)[static_cast<int>(m)]
                                : rk->region[static_cast<int>(r) - 1][static_cast<int>(m)];
  };
  double raw[6] = {0}, rawJ[36], leibniz[36];
  if (with_tangent) std::fill(leibniz, leibniz + 36, 0.0);
  if (quadrature) {
    // No closed forms: each region by the fixed rule of quadrature_path.hpp (region boundaries
    // fixed; the Leibniz terms below as for any law).
    quadrature_response(*law_, cp_, q, B.poly(0), regions, g_quadrature_nodes, raw, with_tangent ? rawJ : nullptr);
  } else if (regs.n == 1 && regs.r[0].roll == RollMode::stick) {
    // One region covering the period (all contacts in one mode, the common case): its exact
    // basis and the mean kernel, which reads B[0] only (the region kernel for kernels given
    // explicitly). Written to raw, rawJ directly: no basis per mode to clear and sum.
    const Mode m = regs.r[0].mode;
    if (m == Mode::none) {
      if (with_tangent) std::fill(rawJ, rawJ + 36, 0.0);
    } else {
      double Bv[NB];
      full_period_basis(period, Bv);
      const generated::MeanKernels* mean = mean_kernels(law_);
      const int k = static_cast<int>(m);
      const RegionFn kernel = mean ? (reduced ? mean->kappa0_chi0 : mean->full)[k]
                                   : (reduced ? law_->region_kappa0_chi0 : law_->region)[k];
      kernel(cp_, q, Bv, raw, with_tangent ? rawJ : nullptr);
    }
  } else {
    // The first mode's kernel writes raw, rawJ; the others add to them.
    bool first = true;
    auto add = [&](RegionFn kernel, const double* Bv) {
      if (first) {
        kernel(cp_, q, Bv, raw, with_tangent ? rawJ : nullptr);
        first = false;
        return;
      }
      double s_r[6], ds_r[36];
      kernel(cp_, q, Bv, s_r, with_tangent ? ds_r : nullptr);
      for (int i = 0; i < 6; ++i) raw[i] += s_r[i];
      if (with_tangent)
        for (int i = 0; i < 36; ++i) rawJ[i] += ds_r[i];
    };
    if (!rolling) {
      for (int m = 1; m < 4; ++m)
        if (basis.used[m]) add((reduced ? law_->region_kappa0_chi0 : law_->region)[m], basis.B[m]);
    } else if (regs.n == 1) {  // one rolling mode all round (η_r = 0 at κ = 0): the exact basis
      double Bv[NB];
      full_period_basis(period, Bv);
      if (regs.r[0].mode != Mode::none) add(region_kernel(regs.r[0].mode, regs.r[0].roll), Bv);
    } else {
      for (int m = 1; m < 4; ++m)
        for (int r = 0; r < 3; ++r)
          if (pbasis.used[m][r]) add(region_kernel(static_cast<Mode>(m), static_cast<RollMode>(r)), pbasis.B[m][r]);
    }
    if (first && with_tangent) std::fill(rawJ, rawJ + 36, 0.0);  // every region out of contact
  }
  // The compensated path replaces s, its q-derivatives and the Leibniz terms (with a rolling
  // limit, from the product regions of the tangential and the rolling cuts).
  const bool compensated = compensate && compensated_response(law_, cp_, q, B, reduced, cuts_in, owners.f, nc, raw,
                                                              with_tangent ? rawJ : nullptr, leibniz,
                                                              rolling ? &G : nullptr, rolling ? &rroots : nullptr);
  if (reduced)
    for (double& v : raw) v *= 2.0;  // rawJ's factor 2 is applied where J is assembled (exact)

  double Jl[36];
  if (with_tangent) {
    // Leibniz terms: a boundary θ_b between modes L (before) and R (after) contributes
    // (w_L − w_R)(θ_b) ⊗ dθ_b/dq, with dθ_b/dq = −(∂h/∂q)/(∂h/∂θ) for the h that changes sign.
    auto integrand = [&](const Region& X) {
      return X.roll == RollMode::stick ? law_->integrand[static_cast<int>(X.mode)]
                                       : rk->integrand[static_cast<int>(X.roll) - 1][static_cast<int>(X.mode)];
    };
    auto boundary_term = [&](const Region& L, const Region& R) {
      // fmod(L.to, 2π) for L.to in [0, 4π): exact either way, so the same double
      const TrigAngle theta(L.to >= kTwoPi ? L.to - kTwoPi : L.to);
      // The function that changes sign there: a tangential one, or between rolling modes of
      // one tangential mode a g function.
      const bool by_roll = L.mode == R.mode;
      const int f = by_roll ? G.owner(L.mode, L.roll, R.roll) : owner(L.mode, R.mode);
      const TrigPoly2& hp = by_roll ? G.p[f] : B.poly(f);
      const double dh_dtheta = trig_deriv(hp, theta);
      // The integrands w_L, w_R at θ_b, from the generated pointwise integrands.
      double wl[6] = {0}, wr[6] = {0};
      if (L.mode != Mode::none) integrand(L)(cp_, q, theta.C, theta.S, wl);
      if (R.mode != Mode::none) integrand(R)(cp_, q, theta.C, theta.S, wr);
      double dw[6];
      for (int k = 0; k < 6; ++k) dw[k] = wl[k] - wr[k];
      // ∂h/∂q_j at θ_b for the six j at once (dh_dq holds them side by side), each as
      // trig_eval sums it; where it is below trig_eval's rounding bound (or not finite),
      // trig_eval itself (its double-double sign): the same values bit for bit.
      const double* d = (by_roll ? G.dg_dq : B.dh_dq) + 5 * f * 6;
      double v[6], bound[6];
      for (int j = 0; j < 6; ++j) {
        v[j] = d[j] + d[6 + j] * theta.C + d[12 + j] * theta.S + d[18 + j] * theta.C2 + d[24 + j] * theta.S2;
        bound[j] = 4.0 * 0x1p-52 *
                   (std::abs(d[j]) + std::abs(d[6 + j]) + std::abs(d[12 + j]) + std::abs(d[18 + j]) + std::abs(d[24 + j]));
      }
      for (int j = 0; j < 6; ++j) {
        const double dq = (std::abs(v[j]) > bound[j] && std::isfinite(v[j]))
                              ? v[j]
                              : trig_eval(TrigPoly2{d[j], d[6 + j], d[12 + j], d[18 + j], d[24 + j]}, theta);
        const double dtheta = -dq / dh_dtheta;
        if (dtheta == 0.0) continue;
        for (int k = 0; k < 6; ++k) leibniz[6 * k + j] += dw[k] * dtheta;
      }
    };
    const int n = regs.n;
    if (n > 1 && !compensated) {
      for (int i = 0; i < n; ++i) boundary_term(regs.r[i], regs.r[(i + 1) % n]);
      // The boundaries of [0, π) and the same at θ_b + π, where the modes are the same. At
      // κ = 0, χ = 0 (the symmetry the κ = 0 kernels rest on), under θ → θ + π the σ integrands
      // and ∂h/∂ε are even, the μ integrands and ∂h/∂κ odd: the second copy doubles the
      // (σ, ε) and (μ, κ) blocks and cancels the others (which the κ = 0 kernels give as 0 too).
      if (reduced)
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) leibniz[6 * i + j] *= ((i < 4) == (j < 4)) ? 2.0 : 0.0;
    }
    const double dP_dnu =
        (coordination_number_dnu(nu, p_.void_ratio_limit) * (1.0 + nu) - N) / (2.0 * pi * pi * p_.R * (1.0 + nu) * (1.0 + nu));
    // ν depends on q through ε11 + ε22 (3.25): the column factors (dP/dν)(dν/dq_j), as
    // dP_dnu * dnu * raw[i] rounds them.
    const double dnu = 1.0 + p_.nu0;
    const double dPj[6] = {dP_dnu * dnu, dP_dnu * 0.0, dP_dnu * 0.0, dP_dnu * dnu, dP_dnu * 0.0, dP_dnu * 0.0};
    const double g = reduced ? 2.0 : 1.0;  // the κ = 0 kernels' half period (exact)
    // In local arrays, one flat loop (vectorised; J itself might alias for the compiler).
    double col[36], Jv[36];
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) col[6 * i + j] = dPj[j] * raw[i];
    for (int k = 0; k < 36; ++k) {
      Jl[k] = P * leibniz[k];
      Jv[k] = P * (g * rawJ[k] + leibniz[k]) + col[k];
    }
    std::copy(Jv, Jv + 36, J);
    if (J_leibniz) std::copy(Jl, Jl + 36, J_leibniz);
  }
  for (int i = 0; i < 6; ++i) s[i] = P * raw[i];
  // Absurd but valid inputs (R = 5e-324, a shear strain of 1e303, ...) overflow double: a
  // status rather than inf or NaN. The first offender in evaluate's order: s_i, then row i of J.
  if (non_finite(s, 6) + (with_tangent ? non_finite(J, 36) + non_finite(Jl, 36) : 0.0) != 0.0) {
    for (int i = 0; i < 6; ++i) {
      if (!std::isfinite(s[i])) return fail(why, F::response, i, 0, s[i], Status::response_overflow);
      for (int j = 0; j < 6 && with_tangent; ++j) {
        if (!std::isfinite(J[6 * i + j])) return fail(why, F::tangent, i, j, J[6 * i + j], Status::response_overflow);
        if (!std::isfinite(Jl[6 * i + j])) return fail(why, F::leibniz, i, j, Jl[6 * i + j], Status::response_overflow);
      }
    }
  }
  if (info) {
    info->nu = nu;
    info->reduced_kernel = reduced;
    info->warm = slots && cold == 0;
    info->cold_functions = cold;
  }
  if (rb) {
    Region full[2 * kMaxCuts];
    const int n = full_circle(regs, reduced, full);
    rb->count = n;
    if (n > rb->capacity || !rb->data) return Status::region_capacity;
    std::copy(full, full + n, rb->data);
  }
  return Status::ok;
}

}  // namespace gt
