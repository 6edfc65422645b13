// The quadrature path of a law without closed-form region integrals (hertz_mindlin, LAWS.md §2):
// each region of the boundary functions' root finder integrated by a fixed rule, the generated
// pointwise kernels (LawKernels::quadrature) evaluated at its nodes. Internal to runtime/core.
//
// The rule: θ = m − h cos(πt) (m, h the region's midpoint and half width, t in [0, 1]) and
// n-point Gauss–Legendre in t. At a contact-loss end δ vanishes linearly in θ, so f_n ~ δ^(3/2)
// and ∂f_t/∂q ~ δ^(−1/2) have branch points there; with θ − a ∝ t² the integrands times dθ/dt are
// analytic in t (√(θ − a) ∝ sin(πt/2)), so Gauss–Legendre converges geometrically again. Regions
// wider than kQuadraturePanel are split into equal panels, each mapped the same way. n: see
// verification/PERFORMANCE.md ("Hertz–Mindlin: the quadrature rule").
#pragma once
#include "runtime/core/law_kernels.hpp"
#include "runtime/core/regions.hpp"

namespace gt::core {

// Nodes per panel (Gauss–Legendre in t) and the widest panel [rad]: chosen from the measured
// convergence table in PERFORMANCE.md.
inline constexpr int kQuadratureNodes = 20;
inline constexpr double kQuadraturePanel = std::numbers::pi / 2;
inline constexpr int kMaxQuadratureNodes = 64;

// The node count and panel width actually used (the convergence study changes them, this thread only).
inline thread_local int g_quadrature_nodes = kQuadratureNodes;
inline thread_local double g_quadrature_panel = kQuadraturePanel;

// A minimum of δ inside a region closer to zero than kNearTangency of h_c's size (Σ|harmonics|)
// is a near tangency: √δ has branch points at a complex distance ~√(δ_min/α) from the real axis,
// which the panels from that point resolve by θ = m ± σ sinh u (quadrature_path.cpp), with
// n + kSinhNodesPerUnit · asinh(L/σ) nodes.
inline constexpr double kNearTangency = 1.0;
inline constexpr double kResolvable = 1e-12;
inline constexpr double kSinhNodesPerUnit = 4.0;
// ... and only when n-point Gauss–Legendre on the widest panel (half width h) would not already
// resolve them: its error bound for a singularity at distance σ from the real axis is ~ρ^(−2n),
// ρ = σ/h + √(1 + σ²/h²) (the Bernstein ellipse through it, worst with the singularity over the
// panel's middle), so the map is used while ρ^(−2n) > kPlainTolerance, i.e. σ below
// sinh_sigma_max(n, h) (0.81 rad at n = 20). σ here is the quadratic estimate √(ε/α); for this
// law's δ (harmonics 0 and 2) the true distance is asinh √(ε/α), so at the threshold the bound is
// 2.8e-15, not 2^-52, times the branch point's strength (~2e-6 of the scale, measured). (A fixed
// 0.3 rad let states with σ = 0.30 … 0.41 through at 20 nodes, errors up to 6.3e-13: the sweep of
// 2026-12-22.)
inline constexpr double kPlainTolerance = 0x1p-52;
// A near-zero minimum of δ outside a region counts at its end when its branch points, at
// distance hypot(m − end, σ), are closer than kNearEnd of the region's width.
inline constexpr double kNearEnd = 0.25;

// raw[6] = Σ over the regions in contact of ∫ w dθ (without the prefactor P), and with rawJ,
// rawJ[36] = ∫ ∂w/∂q dθ (the boundaries held fixed: the Leibniz terms are the caller's).
// regions cover [0, 2π) (no reduced period); hc: h_c = −δ as harmonics. n is clamped to
// [1, kMaxQuadratureNodes].
void quadrature_response(const LawKernels& law, const ContactParams& cp, const double* q, const TrigPoly2& hc,
                         const RegionList& regions, int n, double* raw, double* rawJ) noexcept;

}  // namespace gt::core
