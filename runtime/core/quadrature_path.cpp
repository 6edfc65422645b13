#include "runtime/core/quadrature_path.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace gt::core {

namespace {

// The mapped rule on x in [−1, 1] (θ = m + h x): x_k = −cos(π t_k) and weight π sin(π t_k) w_k
// for the Gauss–Legendre nodes t_k, weights w_k on [0, 1] (so Σ weights · h integrates over the
// panel). Nodes t_k by Newton on the Legendre recurrence in long double, from the Chebyshev
// guesses; symmetric pairs are made exactly symmetric.
struct MappedRule {
  int n = 0;
  std::array<double, kMaxQuadratureNodes> x{}, w{};    // the cos-mapped rule
  std::array<double, kMaxQuadratureNodes> gx{}, gw{};  // plain Gauss–Legendre on [−1, 1]
};

MappedRule make_rule(int n) {
  MappedRule r;
  r.n = n;
  const long double pi = 3.141592653589793238462643383279502884L;
  for (int i = 0; i < (n + 1) / 2; ++i) {
    long double z = std::cos(pi * (i + 0.75L) / (n + 0.5L)), dp = 0;  // root of P_n in (−1, 1), descending
    for (int it = 0; it < 100; ++it) {
      long double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const long double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1, p1 = z;
      dp = n * (z * p1 - p0) / (z * z - 1);
      const long double dz = p1 / dp;
      z -= dz;
      if (std::fabs(dz) < 1e-19L) break;
    }
    // Gauss–Legendre on [−1, 1]: node z, weight 2/((1 − z²) P_n'(z)²); on [0, 1]: t = (1 + z)/2, w/2.
    const long double wgl = 1 / ((1 - z * z) * dp * dp);  // = (2/((1−z²)P'²)) / 2
    for (const long double zz : {z, -z}) {
      const long double t = (1 + zz) / 2;
      const int k = zz > 0 ? n - 1 - i : i;
      r.x[k] = static_cast<double>(-std::cos(pi * t));
      r.w[k] = static_cast<double>(pi * std::sin(pi * t) * wgl);
      r.gx[k] = static_cast<double>(zz);
      r.gw[k] = static_cast<double>(2 * wgl);
    }
  }
  return r;
}

const MappedRule& rule(int n) {
  static const auto table = [] {
    std::array<MappedRule, kMaxQuadratureNodes + 1> t;
    for (int k = 1; k <= kMaxQuadratureNodes; ++k) t[k] = make_rule(k);
    return t;
  }();
  return table[n];
}

// One region piece [from, to] of one mode, in panels <= kQuadraturePanel. An end where contact
// is lost (δ → 0 linearly: √δ branches there) is mapped quadratically, θ − a ∝ t²: both ends by
// θ = m − h cos(πt), one end by θ = a + L t² (or b − L t²), t in [0, 1]; other ends (slip
// boundaries, panel cuts: the integrand is analytic across them) by plain Gauss–Legendre.
void panels(const LawKernels& law, const ContactParams& cp, const double* q, Mode mode, double from, double to,
            bool loss_from, bool loss_to, const MappedRule& R, double* raw, double* rawJ) {
  const int n = R.n;
  double ct[kMaxQuadratureNodes], st[kMaxQuadratureNodes], wt[kMaxQuadratureNodes];
  double sa[kMaxQuadratureNodes / 2 + 1], ca[kMaxQuadratureNodes / 2 + 1];
  bool plain_ready = false;  // sa, ca, wt hold the plain rule's values for this h
  const double width = to - from, wmax = g_quadrature_panel;
  // Mapped panels space their nodes wider than plain ones of the same width: with z in [−1, 1],
  // dθ/dz is at most L/2 plain, (π/4)L for the cos map (mid-panel), L for the square map (far
  // end). So a panel with a contact-loss end is at most wmax/2 wide, and one region with both
  // ends at contact loss is one cos-mapped panel only up to (2/π) wmax: the same largest node
  // spacing as the widest plain panel. (Sweep of 2026-12-22, seed 1006: a 1.46 rad region with
  // both ends at contact loss as one cos-mapped panel, 6.3e-13 at 20 nodes; 9e-16 as two.)
  int np = std::max(1, static_cast<int>(std::ceil(width / wmax)));
  if ((loss_from || loss_to) && !(loss_from && loss_to && width <= (2 / std::numbers::pi) * wmax))
    np = std::max(np, static_cast<int>(std::ceil(width / (0.5 * wmax))));
  const double h = 0.5 * width / np;
  for (int p = 0; p < np; ++p) {
    const bool la = loss_from && p == 0, lb = loss_to && p == np - 1;
    const double m = from + (2 * p + 1) * h;
    if (la != lb) {  // one contact-loss end: θ = end ∓ 2h t², t = (1 + z)/2
      const double end = la ? m - h : m + h, dir = la ? 1.0 : -1.0;
      for (int k = 0; k < n; ++k) {
        const double t = 0.5 * (1 + R.gx[k]);
        const double theta = end + dir * 2 * h * t * t;
        ct[k] = std::cos(theta), st[k] = std::sin(theta);
        wt[k] = 0.5 * R.gw[k] * 4 * h * t;
      }
      plain_ready = false;  // wt overwritten
      law.quadrature[static_cast<int>(mode)](cp, q, n, ct, st, wt, raw, rawJ);
      continue;
    }
    const double sm = std::sin(m), cm = std::cos(m);
    // Pairs x, −x share sin(h x), cos(h x): cos(m ± h x) = cm c ∓ sm s, sin(m ± h x) = sm c ± cm s.
    // The plain panels of a piece share h, so their sin(h x), cos(h x) and weights are computed
    // once (a quarter of s's instructions went to these sincos calls, callgrind).
    if (la || !plain_ready) {
      const auto& x = la ? R.x : R.gx;  // cos-mapped (both ends) or plain (neither)
      const auto& w = la ? R.w : R.gw;
      for (int k = 0; k < (n + 1) / 2; ++k) {
        const double a = h * x[n - 1 - k];  // x[n − 1 − k] >= 0
        sa[k] = std::sin(a), ca[k] = std::cos(a);
      }
      for (int k = 0; k < n; ++k) wt[k] = h * w[k];
      plain_ready = !la;
    }
    for (int k = 0; k < (n + 1) / 2; ++k) {
      const int kk = n - 1 - k;
      ct[kk] = cm * ca[k] - sm * sa[k], st[kk] = sm * ca[k] + cm * sa[k];
      ct[k] = cm * ca[k] + sm * sa[k], st[k] = sm * ca[k] - cm * sa[k];
    }
    law.quadrature[static_cast<int>(mode)](cp, q, n, ct, st, wt, raw, rawJ);
  }
}

// Gauss–Legendre in u over [u0, u1], n + kSinhNodesPerUnit nodes per unit of u (the u-interval
// grows as the log of how close the branch point is), for a map θ(u): map(u, hw, θ, w) sets θ and
// the weight w = hw dθ/du (hw: the Gauss weight times the half-width). The common part of the
// three maps below.
template <class Map>
void u_mapped_piece(const LawKernels& law, const ContactParams& cp, const double* q, Mode mode, double u0, double u1,
                    int n, Map map, double* raw, double* rawJ) {
  const int ns = std::clamp(n + static_cast<int>(std::ceil(kSinhNodesPerUnit * (u1 - u0))), 1, kMaxQuadratureNodes);
  const MappedRule& R = rule(ns);
  double ct[kMaxQuadratureNodes], st[kMaxQuadratureNodes], wt[kMaxQuadratureNodes];
  const double hu = 0.5 * (u1 - u0);
  for (int k = 0; k < ns; ++k) {
    double theta;
    map(u0 + hu * (1 + R.gx[k]), hu * R.gw[k], theta, wt[k]);
    ct[k] = std::cos(theta), st[k] = std::sin(theta);
  }
  law.quadrature[static_cast<int>(mode)](cp, q, ns, ct, st, wt, raw, rawJ);
}

// [from, to] near a near-zero minimum m of δ (δ ≈ ε + α(θ − m)², branch points of √δ at
// m ± iσ, σ = √(ε/α); m inside, at an end or just outside): θ = m + σ sinh u, Gauss–Legendre in
// u over [asinh((from − m)/σ), asinh((to − m)/σ)]. Then δ ≈ ε cosh² u: √δ is analytic in a strip
// of half-width ~π/2 in u where it was nearly singular in θ.
void sinh_piece(const LawKernels& law, const ContactParams& cp, const double* q, Mode mode, double from, double to,
                double m, double sigma, int n, double* raw, double* rawJ) {
  u_mapped_piece(
      law, cp, q, mode, std::asinh((from - m) / sigma), std::asinh((to - m) / sigma), n,
      [&](double u, double hw, double& theta, double& w) {
        theta = m + sigma * std::sinh(u);
        w = hw * sigma * std::cosh(u);
      },
      raw, rawJ);
}

// [from, to] beside a narrow gap of contact loss: δ ≈ −ε' + α(θ − m)² (ε' > 0) vanishes at m ± s,
// s = √(ε'/α), and the piece starts at one of them: θ = m ± s cosh u makes δ ≈ ε' sinh² u, so
// both roots' branch points are resolved (the square map takes care of the near one only).
void cosh_piece(const LawKernels& law, const ContactParams& cp, const double* q, Mode mode, double from, double to,
                double m, double s, int n, double* raw, double* rawJ) {
  const double dir = from + to > 2 * m ? 1.0 : -1.0;
  const double ua = std::acosh(std::max(1.0, dir * (from - m) / s)), ub = std::acosh(std::max(1.0, dir * (to - m) / s));
  u_mapped_piece(
      law, cp, q, mode, std::min(ua, ub), std::max(ua, ub), n,
      [&](double u, double hw, double& theta, double& w) {
        theta = m + dir * s * std::cosh(u);
        w = hw * s * std::sinh(u);
      },
      raw, rawJ);
}

// [from, to] near a contact-loss root r outside it (a narrow region between): √δ ~ √(θ − r)
// branches at distance D = min |end − r|; θ = r ± D cosh² u makes √(θ − r) = √D cosh u analytic.
void root_piece(const LawKernels& law, const ContactParams& cp, const double* q, Mode mode, double from, double to,
                double r, int n, double* raw, double* rawJ) {
  const double dir = from + to > 2 * r ? 1.0 : -1.0;
  const double D = std::min(std::abs(from - r), std::abs(to - r));
  const double ua = std::acosh(std::sqrt(std::max(1.0, std::abs(from - r) / D)));
  const double ub = std::acosh(std::sqrt(std::max(1.0, std::abs(to - r) / D)));
  u_mapped_piece(
      law, cp, q, mode, std::min(ua, ub), std::max(ua, ub), n,
      [&](double u, double hw, double& theta, double& w) {
        const double c = std::cosh(u);
        theta = r + dir * D * c * c;
        w = hw * 2 * D * c * std::sinh(u);
      },
      raw, rawJ);
}

// What is at the end of a piece: nothing special, a contact-loss root, a near-zero minimum of δ
// close to it (at the end or just beyond: its branch points nearly touch the piece), or a
// contact-loss root of a narrow gap (the gap's other root nearly touches the piece).
struct End {
  enum Kind { plain, loss, minimum, gap, root } kind = plain;
  double m = 0, sigma = 0;  // gap: its centre and half width; root: the root
};

void piece(const LawKernels& law, const ContactParams& cp, const double* q, Mode mode, double x, double y, const End& a,
           const End& b, const MappedRule& R, double* raw, double* rawJ) {
  const bool sa = a.kind >= End::minimum, sb = b.kind >= End::minimum;
  if (!sa && !sb) {
    panels(law, cp, q, mode, x, y, a.kind == End::loss, b.kind == End::loss, R, raw, rawJ);
    return;
  }
  if (sa != sb && (sa ? b : a).kind == End::plain) {
    const End& e = sa ? a : b;
    if (e.kind == End::minimum) sinh_piece(law, cp, q, mode, x, y, e.m, e.sigma, R.n, raw, rawJ);
    else if (e.kind == End::gap) cosh_piece(law, cp, q, mode, x, y, e.m, e.sigma, R.n, raw, rawJ);
    else root_piece(law, cp, q, mode, x, y, e.m, R.n, raw, rawJ);
    return;
  }
  // A minimum at one end and a contact-loss end or another minimum at the other: each half its map.
  const double mid = 0.5 * (x + y);
  piece(law, cp, q, mode, x, mid, a, End{}, R, raw, rawJ);
  piece(law, cp, q, mode, mid, y, End{}, b, R, raw, rawJ);
}

TrigPoly2 derivative(const TrigPoly2& c) { return {0.0, c[2], -c[1], 2 * c[4], -2 * c[3]}; }

// The largest σ (distance of a branch point from the real axis) at which n-point Gauss–Legendre
// on a panel of half width h misses kPlainTolerance: ρ^(−2n) = tol, ρ = y + √(1 + y²) with
// y = σ/h, so y = (ρ² − 1)/(2ρ) (quadrature_path.hpp).
double sinh_sigma_max(int n, double h) {
  const double rho = std::pow(kPlainTolerance, -0.5 / n);
  return h * (rho * rho - 1) / (2 * rho);
}

}  // namespace

void quadrature_response(const LawKernels& law, const ContactParams& cp, const double* q, const TrigPoly2& hc,
                         const RegionList& regions, int n, double* raw, double* rawJ) noexcept {
  n = std::clamp(n, 1, kMaxQuadratureNodes);  // (noexcept callers: no throw)
  const MappedRule& R = rule(n);
  std::fill(raw, raw + 6, 0.0);
  if (rawJ) std::fill(rawJ, rawJ + 36, 0.0);
  // Minima of δ = −h_c (maxima of h_c) that come near zero: near tangencies of h_c.
  const TrigPoly2 d1 = derivative(hc), d2 = derivative(d1);
  const double scale = std::abs(hc[0]) + std::abs(hc[1]) + std::abs(hc[2]) + std::abs(hc[3]) + std::abs(hc[4]);
  double crit[kMaxTrigRoots];
  int n_min = 0, n_gap = 0;
  const double sigma_max = sinh_sigma_max(n, 0.5 * g_quadrature_panel);
  double minima[4], sigma[4], gaps[4], half[4];
  for (int k = 0, nc = trig_roots(d1, crit); k < nc && n_min < 4 && n_gap < 4; ++k) {
    const double eps = -trig_eval(hc, crit[k]), alpha = -0.5 * trig_eval(d2, crit[k]);
    if (-eps > kResolvable * scale && -eps < kNearTangency * scale && alpha > 0) {  // a narrow gap
      gaps[n_gap] = crit[k];
      half[n_gap++] = std::sqrt(-eps / alpha);
    }
    // Above the rounding of δ = δ₀ − Δu_n (else the cusp is narrower than rounding resolves,
    // and its contribution, ~ε/√α, is below it too).
    if (eps > kResolvable * scale && eps < kNearTangency * scale && alpha > 0 && eps < sigma_max * sigma_max * alpha) {
      minima[n_min] = crit[k];
      sigma[n_min++] = std::sqrt(eps / alpha);
    }
  }
  // The contact-loss roots: the ends of the regions out of contact.
  double roots[2 * kMaxCuts];
  int n_roots = 0;
  for (int i = 0; i < regions.n && regions.n > 1; ++i)
    if (regions.r[i].mode == Mode::none) roots[n_roots++] = regions.r[i].from, roots[n_roots++] = regions.r[i].to;
  for (int i = 0; i < regions.n; ++i) {
    const Region& g = regions.r[i];
    if (g.mode == Mode::none) continue;
    const bool whole = regions.n == 1;
    // A region covering the circle: its ends are arbitrary, put them halfway between minima.
    double from = g.from, to = g.to;
    if (whole && n_min > 0) {
      double next = minima[0] + kTwoPi;
      for (int k = 1; k < n_min; ++k) next = std::min(next, minima[k] > minima[0] ? minima[k] : minima[k] + kTwoPi);
      from = 0.5 * (minima[0] + next), to = from + kTwoPi;
    }
    // Cuts: the region's ends and the minima inside (θ and θ ± 2π: the region may wrap past 2π).
    struct Cut {
      double x;
      End end;
    };
    Cut cuts[2 + 12];
    int nc = 0;
    auto end_at = [&](double x, bool loss) {
      if (loss) {
        // A root of a gap narrow against this region (within 1e-6 of s of m ± s, to rounding).
        for (int k = 0; k < n_gap; ++k)
          for (const double m : {gaps[k] - kTwoPi, gaps[k], gaps[k] + kTwoPi})
            if (std::abs(std::abs(x - m) - half[k]) < 1e-6 * half[k] + 1e-15 && 2 * half[k] < kNearEnd * (to - from))
              return End{End::gap, m, half[k]};
        return End{End::loss};
      }
      if (whole) return End{};
      // The nearest minimum outside the region whose branch points are close to this end,
      // against the region's width; else the nearest contact-loss root beyond a neighbour.
      End e{};
      double best = kNearEnd * (to - from);
      for (int k = 0; k < n_roots; ++k)
        for (const double r : {roots[k] - kTwoPi, roots[k], roots[k] + kTwoPi})
          if ((r < from || r > to) && std::abs(r - x) < best) e = {End::root, r, 0.0}, best = std::abs(r - x);
      for (int k = 0; k < n_min; ++k)
        for (const double m : {minima[k] - kTwoPi, minima[k], minima[k] + kTwoPi})
          if ((m <= from || m >= to) && std::hypot(m - x, sigma[k]) < kNearEnd * (to - from) &&
              (e.kind != End::minimum || std::abs(m - x) < std::abs(e.m - x)))
            e = {End::minimum, m, sigma[k]};
      return e;
    };
    const bool loss_from = regions.n > 1 && regions.r[(i + regions.n - 1) % regions.n].mode == Mode::none;
    const bool loss_to = regions.n > 1 && regions.r[(i + 1) % regions.n].mode == Mode::none;
    cuts[nc++] = {from, end_at(from, loss_from)};
    for (int k = 0; k < n_min; ++k)
      for (const double m : {minima[k] - kTwoPi, minima[k], minima[k] + kTwoPi})
        if (m > from && m < to) cuts[nc++] = {m, End{End::minimum, m, sigma[k]}};
    cuts[nc++] = {to, end_at(to, loss_to)};
    small_sort(cuts, nc, [](const Cut& a, const Cut& b) { return a.x < b.x; });
    for (int k = 0; k + 1 < nc; ++k) piece(law, cp, q, g.mode, cuts[k].x, cuts[k + 1].x, cuts[k].end, cuts[k + 1].end, R, raw, rawJ);
  }
}

}  // namespace gt::core
