// Where the warm start's differences from the cold path come from, on the loading paths of
// tests/test_material.cpp (verification/PERFORMANCE.md, 2026-12-20 (2)). Warm (one Workspace
// along the path) and cold evaluate_point at every state; the largest |Δs| and |ΔJ| in eps of
// their scales (as the tests measure them), and for J the first-order effect of the region
// boundaries the two paths returned (roots of the same polynomial an ulp or two apart):
//   ΔJ ≈ Σ_b S_b Δθ_b,  S_b = dT_b/dθ + (∂w_L/∂q − ∂w_R/∂q)(θ_b),
// T_b(θ) = (w_L − w_R)(θ) ⊗ (−∂h_f/∂q / ∂h_f/∂θ)(θ) the Leibniz term of boundary b (its value
// moves with θ_b) and ∂w/∂q the integrand of the kernel part (the region it closes grows by
// Δθ_b). Derivatives by central differences of ModelInternals::pointwise (steps 1e-6 rad, 1e-6 |q_j|),
// plenty for a prediction multiplied by Δθ_b ~ 1e-15. The residual |ΔJ − Σ S_b Δθ_b| is what the
// roots do not explain (the kernels' rounding of inputs an ulp apart).
//   study_warm_tangent
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "gt/model.hpp"
#include "runtime/core/law_kernels.hpp"
#include "runtime/core/model_internals.hpp"
#include "runtime/core/regions.hpp"
#include "tests/support/sampling.hpp"

namespace {

using gt::State;
constexpr double kEps = 0x1p-52;

std::vector<State> path(const State& q0, const State& q1, int n) {
  std::vector<State> v;
  for (int k = 0; k <= n; ++k) {
    State q;
    for (int i = 0; i < 6; ++i) q[i] = q0[i] + (q1[i] - q0[i]) * k / n;
    v.push_back(q);
  }
  return v;
}

struct Point {
  gt::Status st;
  double s[6], J[36];
  std::vector<gt::Region> r;
};

Point point(const gt::Model& m, const State& q, gt::Workspace* ws) {
  Point p;
  gt::Region buf[64];
  gt::RegionBuffer rb{buf, 64, 0};
  p.st = m.evaluate_point(q.data(), p.s, p.J, &rb, nullptr, ws);
  if (p.st == gt::Status::ok) p.r.assign(buf, buf + rb.count);
  return p;
}

// T(θ)[k][j] = (w_L − w_R)_k(θ) · (−∂h_f/∂q_j / ∂h_f/∂θ)(θ)
void leibniz_term(const gt::Model& m, const State& q, gt::Mode L, gt::Mode R, int f, double t, double* T) {
  const gt::Pointwise pw = gt::ModelInternals::pointwise(m, q);
  double wl[6] = {0}, wr[6] = {0};
  if (L != gt::Mode::none) pw.integrand(t, L, wl);
  if (R != gt::Mode::none) pw.integrand(t, R, wr);
  double h[15], dh[90];
  gt::find_law(m.params().law).boundary(m.params().contact(), q.data(), h, dh);
  const double c[5] = {1.0, std::cos(t), std::sin(t), std::cos(2 * t), std::sin(2 * t)};
  const double dc[5] = {0.0, -std::sin(t), std::cos(t), -2 * std::sin(2 * t), 2 * std::cos(2 * t)};
  double hp = 0;
  for (int k = 0; k < 5; ++k) hp += h[5 * f + k] * dc[k];
  for (int j = 0; j < 6; ++j) {
    double dq = 0;
    for (int k = 0; k < 5; ++k) dq += dh[(5 * f + k) * 6 + j] * c[k];
    for (int i = 0; i < 6; ++i) T[6 * i + j] = (wl[i] - wr[i]) * (-dq / hp);
  }
}

// ∂w_M/∂q at θ, [k][j]
void dw_dq(const gt::Model& m, const State& q, gt::Mode M, double t, double* D) {
  for (int j = 0; j < 6; ++j) {
    const double step = 1e-6 * std::max(1e-3, std::abs(q[j]));
    State a = q, b = q;
    a[j] += step, b[j] -= step;
    double wa[6] = {0}, wb[6] = {0};
    if (M != gt::Mode::none) gt::ModelInternals::pointwise(m, a).integrand(t, M, wa), gt::ModelInternals::pointwise(m, b).integrand(t, M, wb);
    for (int k = 0; k < 6; ++k) D[6 * k + j] = (wa[k] - wb[k]) / (2 * step);
  }
}

void study(const char* name, const gt::Model& m, const std::vector<State>& seq) {
  const double R = m.params().R;
  gt::Workspace ws{};
  double ds_max = 0, dJ_max = 0, resid_max = 0, excess_max = 0, theta_max = 0;
  double at_pred = 0, at_dJ = 0, at_bound = 0;
  int states = 0, at_state = -1;
  for (size_t n = 0; n < seq.size(); ++n) {
    const State& q = seq[n];
    const Point w = point(m, q, &ws), c = point(m, q, nullptr);
    if (c.st != gt::Status::ok || w.st != gt::Status::ok || w.r.size() != c.r.size()) continue;
    ++states;
    double smax = 0, mmax = 0;
    for (int i = 0; i < 4; ++i) smax = std::max(smax, std::abs(c.s[i]));
    for (int i = 4; i < 6; ++i) mmax = std::max(mmax, std::abs(c.s[i]));
    for (int i = 0; i < 6; ++i) {
      const double scale = i < 4 ? smax : mmax + R * smax;
      if (scale > 0) ds_max = std::max(ds_max, std::abs(w.s[i] - c.s[i]) / (kEps * scale));
    }
    // first-order prediction and bound of ΔJ from the boundaries' differences
    double pred[36] = {0}, bound[36] = {0};
    const size_t nr = c.r.size();
    for (size_t b = 0; b < nr && nr > 1; ++b) {
      const double dt = w.r[b].to - c.r[b].to;
      theta_max = std::max(theta_max, std::abs(dt));
      if (dt == 0) continue;
      const gt::Mode L = c.r[b].mode, Rm = c.r[(b + 1) % nr].mode;
      const int f = gt::core::owner(L, Rm);
      const double tb = c.r[b].to, e = 1e-6;
      double Tp[36], Tm[36], DL[36], DR[36];
      leibniz_term(m, q, L, Rm, f, tb + e, Tp);
      leibniz_term(m, q, L, Rm, f, tb - e, Tm);
      dw_dq(m, q, L, tb, DL);
      dw_dq(m, q, Rm, tb, DR);
      for (int k = 0; k < 36; ++k) {
        const double S = (Tp[k] - Tm[k]) / (2 * e) + (DL[k] - DR[k]);
        pred[k] += S * dt, bound[k] += std::abs(S * dt);
      }
    }
    gt::Tangent Jt;
    for (int k = 0; k < 36; ++k) Jt[k / 6][k % 6] = c.J[k];
    const double C = gt::block_scale(Jt, R);
    for (int k = 0; k < 36; ++k) {
      const double scale = C * (k / 6 >= 4 ? R : 1.0) * (k % 6 >= 4 ? R : 1.0);
      if (!(scale > 0)) continue;
      const double dJ = (w.J[k] - c.J[k]) / (kEps * scale);
      resid_max = std::max(resid_max, std::abs(dJ - pred[k] / (kEps * scale)));
      excess_max = std::max(excess_max, std::abs(dJ) - bound[k] / (kEps * scale));
      if (std::abs(dJ) > dJ_max)
        dJ_max = std::abs(dJ), at_dJ = dJ, at_pred = pred[k] / (kEps * scale), at_bound = bound[k] / (kEps * scale),
        at_state = static_cast<int>(n);
    }
  }
  std::printf("%-36s %5d %7.2f %7.2f %9.2e %6d %7.2f %7.2f %7.2f %9.2f %9.2f\n", name, states, ds_max, dJ_max,
              theta_max, at_state, at_dJ, at_pred, at_bound, resid_max, excess_max);
}

}  // namespace

int main() {
  gt::ModelParams prm;
  const gt::Model paper(prm);
  gt::ModelParams p3 = prm;
  p3.k_s = 300, p3.k_ns = 900, p3.chi = 0.3;
  const gt::Model fabric3(p3);
  gt::ModelParams p4 = prm;
  p4.chi = 0.4;
  const gt::Model fabric4(p4);
  std::printf("study_warm_tangent: warm against cold evaluate_point; differences in eps of the scales of "
              "tests/test_material.cpp\n");
  std::printf("  ds, dJ: largest |Δs|, |ΔJ|; dtheta: largest boundary difference (rad); at the largest |ΔJ| (state):\n"
              "  its signed value, the first-order prediction sum S_b dtheta_b and bound sum |S_b dtheta_b|;\n"
              "  resid: largest |ΔJ - prediction|, excess: largest |ΔJ| - bound, over all states and entries\n");
  std::printf("%-36s %5s %7s %7s %9s %6s %7s %7s %7s %9s %9s\n", "path", "n", "ds", "dJ", "dtheta", "state", "dJ",
              "pred", "bound", "resid", "excess");
  const auto general = path({-1e-3, 1e-4, -2e-4, -1e-3, 0.05, -0.02}, {1e-3, 2e-3, 1.5e-3, -3e-3, 0.3, 0.2}, 400);
  study("biaxial (paper)", paper, path({0, 0, 0, 0, 0, 0}, {2e-3, 0, 0, -4e-3, 0, 0}, 400));
  study("general (k_s 300, k_ns 900, chi 0.3)", fabric3, general);
  study("general (paper)", paper, general);
  study("shear from stick (paper)", paper, path({-1e-3, 0, 0, -1e-3, 0, 0}, {-1e-3, 4e-3, 4e-3, -1e-3, 0, 0}, 300));
  study("extension (paper)", paper, path({-1e-3, 1e-3, 0, -1e-3, 0, 0}, {6e-3, 1e-3, 0, -1e-3, 0, 0}, 300));
  study("loss of contact (chi 0.4)", fabric4,
        path({-2e-3, 1e-4, 0, 2e-3, 0.1, 0}, {8e-3, -1e-4, 3e-4, 6e-3, -0.1, 0.1}, 300));
  study("and back (chi 0.4)", fabric4, path({8e-3, -1e-4, 3e-4, 6e-3, -0.1, 0.1}, {-2e-3, 1e-4, 0, 2e-3, 0.1, 0}, 300));
  std::mt19937_64 rng(5);
  std::vector<State> jumps;
  for (int k = 0; k < 200; ++k) jumps.push_back(gt::test::draw(rng, 3 * (k % 2)).q);
  study("random jumps (paper)", paper, jumps);
  return 0;
}
