// Hard-case families of law hertz_mindlin (LAWS.md §2) for its accuracy tests and the quadrature
// study (bench/bench_hertz.cpp): near loss of contact, tangency of h_c from either side, narrow
// sliding regions, large curvature, fabric anisotropy, each for glass (E_p = 7e10 Pa) and for the
// E_p that gives the paper's k_n at the initial overlap. The states are placed by the law's own
// formulas (δ₀, the slip threshold of symmetric shear), derived below, not by the code under test.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "gt/model.hpp"

namespace gt::test {

struct HertzCase {
  std::string name;
  ModelParams p;
  State q;
  bool smooth = true;  // no region born or lost within 1e-7 of the state (central differences apply)
  // J's tolerance (of the block scale). 1e-10 (the issue's), except at an exact double root of
  // h_c: there the roots of the double-rounded h_c move by √(4ε|h_c|/α) ≈ √(4ε) ≈ 3e-8 rad
  // (α ≈ |h_c|: curvature of a cos 2θ tangency), and the κκ block's integrand, k_s 2R² n⊗n
  // of the sliding regions ending there, moves with them: ~2 · 3e-8 / π of the block ≈ 2e-8.
  double J_tol = 1e-10;
};

// E* and δ₀ of LAWS.md §2 for these parameters.
inline double hertz_E_star(const ModelParams& p) { return p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p)); }
inline double hertz_G_star(const ModelParams& p) { return p.E_p / (4.0 * (2.0 - p.nu_p) * (1.0 + p.nu_p)); }
inline double hertz_delta0(const ModelParams& p) {
  const double F = std::abs(p.f_initial_resolved());
  return std::cbrt(std::pow(F / ((4.0 / 3.0) * hertz_E_star(p) * std::sqrt(p.R / 2)), 2.0));
}

// The E_p whose Hertz stiffness at the initial overlap, dF/dδ = 2E*√(R*δ₀), equals k_n: with
// F₀ = (4/3)E*√R* δ₀^(3/2), that is E*√R* = (k_n/2)^(3/2) / (3F₀/4)^(1/2).
inline double hertz_E_p_matching_k_n(const ModelParams& p) {
  const double F = std::abs(p.f_initial_resolved());
  const double E_star = std::pow(p.k_n / 2, 1.5) / std::sqrt(0.75 * F) / std::sqrt(p.R / 2);
  return E_star * 2.0 * (1.0 - p.nu_p * p.nu_p);
}

inline std::vector<HertzCase> hertz_cases() {
  std::vector<HertzCase> out;
  ModelParams base;
  base.law = "hertz_mindlin";
  for (const bool glass : {true, false}) {
    ModelParams p = base;
    if (!glass) p.E_p = hertz_E_p_matching_k_n(p);
    const std::string tag = glass ? " (glass)" : " (E_p: paper's k_n)";
    // d: the strain ε11 at which the direction θ = 0 loses contact (Δu_n = 2R ε11 = δ₀).
    const double d = hertz_delta0(p) / (2 * p.R);
    auto add = [&](const std::string& name, const State& q, ModelParams pp, bool smooth = true, double J_tol = 1e-10) {
      out.push_back({name + tag, pp, q, smooth, J_tol});
    };
    add("compression, stick everywhere", {-0.1 * d, 0.01 * d, 0.0, -0.15 * d, 0, 0}, p);
    add("extension: contact lost near theta = 0, pi", {1.5 * d, 0.2 * d, 0.1 * d, -0.5 * d, 0, 0}, p);
    add("extension with shear: sliding beside contact loss", {0.8 * d, 0.5 * d, 0.4 * d, 0.3 * d, 0, 0}, p);
    add("h_c nearly tangent from inside (min delta = 2e-6 delta0)", {d * (1 - 1e-6), 0, 0, 0, 0, 0}, p);
    add("h_c nearly tangent from inside (min delta = 2e-3 delta0)", {d * (1 - 1e-3), 0, 0, 0, 0, 0}, p);
    add("h_c tangent (double root, to rounding)", {d, 0, 0, 0, 0, 0}, p, false, 5e-8);
    add("h_c just past tangency (contact lost on 2 arcs of ~1e-4 rad)", {d * (1 + 1e-8), 0, 0, 0, 0, 0}, p, false);
    // Symmetric shear ε12 = ε21 = γ: Δu_n = 2Rγ sin 2θ, Δu_t = 2Rγ cos 2θ, so max_θ h_+ =
    // 2Rγ √(36G*² + μ²E*²) − μE*δ₀, zero at γ* = μE*δ₀ / (2R √(36G*² + μ²E*²)).
    const double E = hertz_E_star(p), G = hertz_G_star(p);
    const double gamma_star = p.mu * E * hertz_delta0(p) / (2 * p.R * std::sqrt(36 * G * G + p.mu * p.mu * E * E));
    add("narrow sliding regions (shear 1e-6 past the slip threshold)", {0, gamma_star * (1 + 1e-6), gamma_star * (1 + 1e-6), 0, 0, 0}, p);
    add("narrow sliding regions (shear 1e-10 past the slip threshold)", {0, gamma_star * (1 + 1e-10), gamma_star * (1 + 1e-10), 0, 0, 0}, p, false);
    add("shear just below the slip threshold (stick, h_+ nearly tangent)", {0, gamma_star * (1 - 1e-6), gamma_star * (1 - 1e-6), 0, 0, 0}, p);
    ModelParams pk = p;
    pk.k_s = 300.0, pk.k_ns = 900.0, pk.chi = 0.3;  // M jumps at slip boundaries and contact loss
    add("large curvature (R kappa ~ 5 d), k_s != k_ns, chi = 0.3", {-0.2 * d, 0.1 * d, 0.0, -0.3 * d, 5 * d / p.R, -2 * d / p.R}, pk);
    add("curvature with contact loss, k_s != k_ns, chi = 0.3", {1.2 * d, 0.3 * d, -0.2 * d, 0.2 * d, 0.5 * d / p.R, 0.3 * d / p.R}, pk);
    ModelParams pc = p;
    pc.chi = 0.9;
    add("chi = 0.9 with shear and contact loss", {0.9 * d, 0.6 * d, 0.1 * d, -0.2 * d, 0.1 * d / p.R, 0}, pc);
    // Contact everywhere, δ's complex zeros a moderate distance s from the real axis (the sweep's
    // failures of 2026-12-22 had s = 0.30 … 0.41 rad and a sliding region across a minimum of δ).
    // With ε22 = 0 and ε12 = −ε21 = −w: δ = δ₀ − Rε11(1 + cos 2θ), zero at cos 2θ = δ₀/(Rε11) − 1
    // = cosh 2s, so ε11 = 2d/(1 + cosh 2s); Δu_t = 2Rw (uniform), so h_+ = 12G*Rw − μE*δ ≥ 0 where
    // δ ≤ 12G*Rw/(μE*): w = μE*δ_min/(6G*R) slides where δ < 2δ_min, δ_min = δ₀ − 2Rε11, around
    // the minima θ = 0, π. The curvature (a first harmonic in Δu_t) lengthens one sliding region,
    // so a minimum sits inside a wide panel: at s = 0.35 the rule before the fix gave 7.9e-13.
    for (const double s : {0.35, 0.4, 0.6}) {
      const double e11 = 2 * d / (1 + std::cosh(2 * s)), w = p.mu * E * (hertz_delta0(p) - 2 * p.R * e11) / (6 * G * p.R);
      const std::string at = " (zeros of delta " + std::to_string(s).substr(0, 4) + " rad off the axis)";
      add("contact everywhere, sliding across the minima" + at, {e11, -w, w, 0, 0, 0}, p);
      ModelParams pr = pk;
      pr.chi = 0.2;
      add("contact everywhere, sliding, curvature, k_s != k_ns" + at, {e11, -w, w, 0, 0.5 * d / p.R, -0.3 * d / p.R}, pr);
    }
    // Two contact arcs of width L about θ = ±π/2, each with both ends at contact loss (the sweep's
    // failure of 2026-12-22, seed 1006: L = 1.46 rad as one cos-mapped panel, 6.3e-13). With
    // ε22 = 0 and ε12 = −ε21 = −w: δ = δ₀ − Rε11(1 + cos 2θ) > 0 where cos 2θ < δ₀/(Rε11) − 1 =: r,
    // an arc of width π − acos r, so r = −cos L and ε11 = 2d/(1 + r); Δu_t = 2R(w − ε11 cs) ≥
    // 2R(w − ε11/2), so h_+ = 6G*Δu_t − μE*δ ≥ 0 on the whole arc (δ ≤ δ₀) when
    // w ≥ ε11/2 + μE*δ₀/(12G*R): w = ε11/2 + μE*δ₀/(6G*R), one slide+ region per arc.
    for (const double L : {1.2, 1.46}) {
      const double e11 = 2 * d / (1 - std::cos(L)), w = e11 / 2 + p.mu * E * hertz_delta0(p) / (6 * G * p.R);
      const std::string arcs = " (two contact arcs of " + std::to_string(L).substr(0, 4) + " rad, both ends at contact loss)";
      add("sliding" + arcs, {e11, -w, w, 0, 0, 0}, p);
      ModelParams pf = p;
      pf.chi = 0.25;
      add("sliding, chi = 0.25" + arcs, {e11, -w, w, 0, 0, 0}, pf);
    }
  }
  return out;
}

}  // namespace gt::test
