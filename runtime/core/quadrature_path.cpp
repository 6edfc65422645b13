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
  std::array<double, kMaxQuadratureNodes> x{}, w{};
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

}  // namespace

void quadrature_response(const LawKernels& law, const ContactParams& cp, const double* q, const RegionList& regions,
                         int n, double* raw, double* rawJ) noexcept {
  n = std::clamp(n, 1, kMaxQuadratureNodes);  // (noexcept callers: no throw)
  const MappedRule& R = rule(n);
  std::fill(raw, raw + 6, 0.0);
  if (rawJ) std::fill(rawJ, rawJ + 36, 0.0);
  double ct[kMaxQuadratureNodes], st[kMaxQuadratureNodes], wt[kMaxQuadratureNodes];
  for (int i = 0; i < regions.n; ++i) {
    const Region& g = regions.r[i];
    if (g.mode == Mode::none) continue;
    const double width = g.to - g.from;
    const int panels = std::max(1, static_cast<int>(std::ceil(width / kQuadraturePanel)));
    const double h = 0.5 * width / panels;
    for (int p = 0; p < panels; ++p) {
      const double m = g.from + (2 * p + 1) * h;
      const double sm = std::sin(m), cm = std::cos(m);
      // Pairs x, −x share sin(h x), cos(h x): cos(m ± h x) = cm c ∓ sm s, sin(m ± h x) = sm c ± cm s.
      for (int k = 0; k < (n + 1) / 2; ++k) {
        const int kk = n - 1 - k;
        const double a = h * R.x[kk];  // x[kk] >= 0
        const double sa = std::sin(a), ca = std::cos(a);
        ct[kk] = cm * ca - sm * sa, st[kk] = sm * ca + cm * sa;
        ct[k] = cm * ca + sm * sa, st[k] = sm * ca - cm * sa;
      }
      for (int k = 0; k < n; ++k) wt[k] = h * R.w[k];
      law.quadrature[static_cast<int>(g.mode)](cp, q, n, ct, st, wt, raw, rawJ);
    }
  }
}

}  // namespace gt::core
