// The product of modes (tangential × rolling) of a law with a second yield condition, the
// rolling limit of LAWS.md §1: its boundary functions g, the rolling mode rule, and the contact
// regions of the tangential rule split at the roots of the g pair each tangential mode uses.
// The g functions are always searched cold (no certificate in the Workspace: its 120 doubles
// hold the three tangential functions' slots). Internal to runtime/core (point.cpp, model.cpp).
#pragma once
#include "runtime/core/regions.hpp"
#include "runtime/core/warm_roots.hpp"

namespace gt::core {

// The g functions at one state, as BoundaryData holds h.
struct RollingData {
  const RollingKernels* k = nullptr;
  double g[5 * kMaxRollingFunctions];
  double dg_dq[30 * kMaxRollingFunctions];
  TrigPoly2 p[kMaxRollingFunctions];  // g as polynomials
  TrigPoly2 u[kMaxRollingFunctions];  // scaled by powers of two, for the signs (sign_copy)
  // False (with `bad` the first non-finite coefficient) when a coefficient is not finite.
  bool compute(const RollingKernels& rk, const ContactParams& cp, const double* q, bool with_tangent, int& bad) {
    k = &rk;
    rk.boundary(cp, q, g, with_tangent ? dg_dq : nullptr);
    for (int f = 0; f < rk.functions; ++f) {
      for (int c = 0; c < 5; ++c) {
        if (!std::isfinite(g[5 * f + c])) {
          bad = 5 * f + c;
          return false;
        }
        p[f][c] = g[5 * f + c];
      }
      u[f] = sign_copy(p[f]);
    }
    return true;
  }
  // The g function that changes sign between two rolling modes of tangential mode m.
  int owner(Mode m, RollMode a, RollMode b) const {
    return k->pair[static_cast<int>(m)] + ((a == RollMode::plus || b == RollMode::plus) ? 0 : 1);
  }
};

// Whether the rolling condition is skipped at q: at κ = 0 with F > 0 every contact roll-sticks
// (g_± = ±F h_c there, so g_+ < 0 < g_- wherever h_c < 0): the law is that of its roll_stick
// modes, exactly.
inline bool rolling_inactive(const RollingKernels& rk, const ContactParams& cp, const double* q) {
  if (q[4] != 0.0 || q[5] != 0.0) return false;
  double F = 0.0;
  rk.kappa0_stick(cp, &F);
  return F > 0.0;
}

// The rolling mode rule of LAWS.md §1 at a direction in contact of tangential mode m.
inline RollMode roll_at(const RollingData& G, Mode m, const TrigAngle& a) {
  if (m == Mode::none) return RollMode::stick;
  const int f = G.k->pair[static_cast<int>(m)];
  if (trig_eval(G.u[f], a) >= 0) return RollMode::plus;
  if (trig_eval(G.u[f + 1], a) <= 0) return RollMode::minus;
  return RollMode::stick;
}

// The harmonic basis summed per product mode [mode][roll].
struct ProductBasis {
  double B[4][3][NB];
  bool used[4][3] = {};
  void add(Mode mode, RollMode roll, const double* Bv) {
    const int m = static_cast<int>(mode), r = static_cast<int>(roll);
    if (!used[m][r]) std::copy(Bv, Bv + NB, B[m][r]);
    else
      for (int k = 0; k < NB; ++k) B[m][r][k] += Bv[k];
    used[m][r] = true;
  }
};

// The roots on [0, 2π), cold, of the g functions that the tangential regions T use: those of the
// pairs of the tangential modes in contact there (the others get none: no region asks for them);
// a function equal to one searched already (k_s = k_ns makes both pairs one) takes its roots.
// False when a search overflowed its bounded list.
struct RollingRoots {
  double r[kMaxRollingFunctions][kMaxTrigRoots];
  int n[kMaxRollingFunctions];
};
inline bool rolling_roots(const RollingData& G, const RegionList& T, RollingRoots& out) {
  bool needed[kMaxRollingFunctions] = {};
  for (int i = 0; i < T.n; ++i)
    if (T.r[i].mode != Mode::none) {
      const int f = G.k->pair[static_cast<int>(T.r[i].mode)];
      needed[f] = needed[f + 1] = true;
    }
  bool dropped = false;
  for (int f = 0; f < G.k->functions; ++f) {
    out.n[f] = 0;
    if (!needed[f]) continue;
    int same = -1;
    for (int e = 0; e < f && same < 0; ++e)
      if (needed[e] && G.p[e] == G.p[f]) same = e;
    if (same >= 0) {
      std::copy(out.r[same], out.r[same] + out.n[same], out.r[f]);
      out.n[f] = out.n[same];
      continue;
    }
    out.n[f] = warm::cold_roots(G.p[f], false, out.r[f], nullptr, dropped);
    if (dropped) return false;
  }
  return true;
}

// The product regions over [0, 2π): each contact region of T (the tangential regions, merged,
// in order) cut at the roots of its g pair inside it, each piece given its rolling mode at its
// midpoint (never from the order of the roots), equal neighbours merged (across θ = 0 too).
// With basis, the harmonic basis of every piece in contact is added to it (not when one region
// is left: the caller uses the exact basis of the whole period). False when the pieces exceed
// the list's capacity. rr: the roots of the g functions (rolling_roots).
inline bool split_rolling(const RollingData& G, const RollingRoots& rr, const RegionList& T, RegionList& out,
                          ProductBasis* basis) {
  out.n = 0;
  auto append = [&](double a, double b, Mode m, RollMode r) {
    if (out.n > 0 && out.r[out.n - 1].mode == m && out.r[out.n - 1].roll == r) {
      out.r[out.n - 1].to = b;
      return true;
    }
    if (out.n == kMaxCuts) return false;
    out.r[out.n++] = {a, b, m, r};
    return true;
  };
  // The segments to cut, in circular order from θ = 0: a region straddling θ = 0 (the last of T,
  // to > 2π) as its part [0, next from) first and [from, 2π) last, so that every piece has its
  // ends among the tangential cuts and the roots themselves (no angle shifted by 2π and back:
  // neighbours keep bit-equal boundaries); merge_regions joins the two parts again.
  auto cut = [&](double from, double to, Mode mode) {
    if (mode == Mode::none) return append(from, to, mode, RollMode::stick);
    double x[2 * kMaxTrigRoots];  // the roots of the pair inside (from, to)
    int nx = 0;
    const int f0 = G.k->pair[static_cast<int>(mode)];
    for (int f = f0; f < f0 + 2; ++f)
      for (int k = 0; k < rr.n[f]; ++k)
        if (rr.r[f][k] > from && rr.r[f][k] < to) x[nx++] = rr.r[f][k];
    small_sort(x, nx, [](double a, double b) { return a < b; });
    double a = from;
    for (int k = 0; k <= nx; ++k) {
      const double b = k < nx ? x[k] : to;
      if (!(b > a)) continue;
      const TrigAngle mid(0.5 * (a + b));
      const RollMode r = roll_at(G, mode, mid);
      if (basis) {
        double Bv[NB];
        generated::harmonic_basis(a, b, mid.S, mid.C, Bv);
        basis->add(mode, r, Bv);
      }
      if (!append(a, b, mode, r)) return false;
      a = b;
    }
    return true;
  };
  const Region& last = T.r[T.n - 1];
  const bool straddles = T.n > 1 && last.to > kTwoPi;
  if (straddles && !cut(0.0, T.r[0].from, last.mode)) return false;
  for (int i = 0; i < T.n - (straddles ? 1 : 0); ++i)
    if (!cut(T.r[i].from, T.r[i].to, T.r[i].mode)) return false;
  if (straddles && !cut(last.from, kTwoPi, last.mode)) return false;
  out.n = merge_regions(out.r, out.n, kTwoPi);
  return true;
}

}  // namespace gt::core
