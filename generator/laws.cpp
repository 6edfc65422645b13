// =============================================================================================
// THE CONTACT LAWS. This is the one file to edit to change a law; then regenerate:
//     cmake --build --preset release --target regenerate
// and rebuild. Everything is written as in MODEL.md (Gardiner & Tordesillas 2004, §3):
// kinematics (3.14)–(3.16), fabric (2.4), and the contact laws (3.1)–(3.5). Forces are
// tension-positive (f_n < 0 is compression). The generator turns these expressions into
// region integrals of (3.17)–(3.18), their q-derivatives and the boundary functions.
//
// Rules a law must follow:
//  * the boundary functions are polynomials in c = cos θ and s = sin θ, and so are f_n, f_t, M
//    for closed-form region integrals; a law may instead write them with rd = √overlap (set
//    LawSet::overlap), and then gets the quadrature path (hertz_mindlin);
//  * the mode rule is fixed (laws.hpp): contact ⇔ h_c < 0; slide+ ⇔ h_plus ≥ 0;
//    slide− ⇔ h_minus ≤ 0; otherwise stick — write h_c, h_plus, h_minus accordingly;
//  * a second yield condition (LawSet::rolling, laws.hpp) has the same form per tangential
//    mode; the modes are then the product (tangential × rolling) and roll[r][m] the responses;
//  * for the κ = 0 kernel variant the law must be symmetric under θ → θ + π at κ = 0
//    (true for any law built on the kinematics below); a test compares the variants.
// A new parameter is a new field of gt/contact_params.hpp and a new symbol in
// symbols.hpp.
// =============================================================================================
#include "laws.hpp"

using GiNaC::ex;

namespace gen {
namespace {

// Relative motion at a contact, first-order Taylor expansion (3.14)–(3.16).
struct Kinematics {
  ex du_n, du_t, dw;
};

Kinematics kinematics(const Symbols& S) {
  const ex n[2] = {S.c, S.s};   // n = (cos θ, sin θ)
  const ex t[2] = {-S.s, S.c};  // t = n turned by +90°
  const ex eps[2][2] = {{S.e11, S.e12}, {S.e21, S.e22}};
  const ex kappa[2] = {S.k1, S.k2};
  ex eps_nn = 0, eps_nt = 0, kappa_n = 0;
  for (int a = 0; a < 2; ++a) {
    kappa_n += kappa[a] * n[a];
    for (int b = 0; b < 2; ++b) {
      eps_nn += eps[a][b] * n[a] * n[b];
      eps_nt += eps[a][b] * n[b] * t[a];
    }
  }
  return {2 * S.R * eps_nn,                    // (3.14) Δu_n = 2R ε_ab n_a n_b
          2 * S.R * (eps_nt - S.R * kappa_n),  // (3.15) Δu_t = 2R(ε_ab n_b t_a − R κ_u n_u)
          2 * S.R * kappa_n};                  // (3.16) Δω  = 2R κ_a n_a
}

// The paper's laws (3.1)–(3.5): cohesionless linear normal contact with loss of contact,
// Coulomb friction, linear rolling resistance.
LawSet paper(const Symbols& S) {
  const Kinematics K = kinematics(S);
  const ex f_trial = S.f_initial + S.k_n * K.du_n;  // (3.1), while in contact
  LawSet L;
  L.name = "paper";
  L.du_n = K.du_n, L.du_t = K.du_t, L.dw = K.dw;
  L.description = "Gardiner & Tordesillas (2004) (3.1)-(3.5): cohesionless contact, Coulomb friction";
  L.h_c = f_trial;                              // contact ⇔ f_initial + k_n Δu_n < 0
  L.h_plus = S.k_t * K.du_t + S.mu * f_trial;   // k_t Δu_t ≥ μ|f_n|  (|f_n| = −f_n)
  L.h_minus = S.k_t * K.du_t - S.mu * f_trial;  // k_t Δu_t ≤ −μ|f_n|
  L.mode[none] = {0, 0, 0};
  L.mode[slide_plus] = {f_trial, -S.mu * f_trial, S.k_s * K.dw};  // (3.3) f_t = +μ|f_n|, (3.4)
  L.mode[slide_minus] = {f_trial, S.mu * f_trial, S.k_s * K.dw};  // (3.3) f_t = −μ|f_n|, (3.4)
  L.mode[stick] = {f_trial, S.k_t * K.du_t, S.k_ns * K.dw};       // (3.3) f_t = k_t Δu_t, (3.5)
  return L;
}

// An alternative law set, to show the "change a law, regenerate" workflow: a cohesive
// contact that holds tension up to f_c ≥ 0, with the Coulomb capacity shifted by the
// cohesion, |f_t| ≤ μ (f_c − f_n). Contact is lost where f_initial + k_n Δu_n ≥ f_c; there the
// normal force drops from f_c to 0 (a force jump, so the stress tangent gets Leibniz terms).
// With f_c = 0 it is the paper's law.
LawSet cohesive(const Symbols& S) {
  const Kinematics K = kinematics(S);
  const ex f_trial = S.f_initial + S.k_n * K.du_n;
  const ex capacity = S.mu * (S.f_c - f_trial);  // μ (f_c − f_n) ≥ 0 in contact
  LawSet L;
  L.name = "cohesive";
  L.du_n = K.du_n, L.du_t = K.du_t, L.dw = K.dw;
  L.description = "cohesive contact: tension up to f_c, Coulomb capacity mu*(f_c - f_n)";
  L.h_c = f_trial - S.f_c;
  L.h_plus = S.k_t * K.du_t - capacity;
  L.h_minus = S.k_t * K.du_t + capacity;
  L.mode[none] = {0, 0, 0};
  L.mode[slide_plus] = {f_trial, capacity, S.k_s * K.dw};
  L.mode[slide_minus] = {f_trial, -capacity, S.k_s * K.dw};
  L.mode[stick] = {f_trial, S.k_t * K.du_t, S.k_ns * K.dw};
  return L;
}

// LAWS.md §1: the paper's law with the rolling moment capped at η_r R |f_n| (YADE's
// CohFrictMat etaRoll). A second yield condition on the trial moment M_trial = k Δω, with
// k = k_s in sliding and k_ns in non-sliding contacts (3.4)–(3.5):
//   roll+ ⇔ g_+ = k Δω + η_r R f_n ≥ 0 (M = +η_r R|f_n|),  roll− ⇔ g_− = k Δω − η_r R f_n ≤ 0
//   (M = −η_r R|f_n|), else rolling stick (M = k Δω). Forces are the paper's in every mode.
LawSet rolling_limit(const Symbols& S) {
  LawSet L = paper(S);
  const Kinematics K = kinematics(S);
  const ex f_trial = S.f_initial + S.k_n * K.du_n;
  const ex cap = S.eta_r * S.R * f_trial;  // −η_r R |f_n| in contact (f_n < 0)
  L.name = "rolling_limit";
  L.description = "the paper's law with the rolling moment capped at eta_r*R*|f_n| (LAWS.md 1)";
  YieldCondition Y;
  const ex k_of[kModes] = {0, S.k_s, S.k_s, S.k_ns};  // (3.4) sliding, (3.5) non-sliding
  for (int m = slide_plus; m <= stick; ++m) {
    Y.pair[m] = {k_of[m] * K.dw + cap, k_of[m] * K.dw - cap};
    L.roll[roll_stick][m] = L.mode[m];
    L.roll[roll_plus][m] = {L.mode[m].f_n, L.mode[m].f_t, -cap};  // M = +η_r R |f_n|
    L.roll[roll_minus][m] = {L.mode[m].f_n, L.mode[m].f_t, cap};  // M = −η_r R |f_n|
  }
  Y.kappa0_factor = S.eta_r * S.R;  // Δω = 0 at κ = 0: g_± = ±η_r R f_n
  L.rolling.push_back(Y);
  return L;
}

// Hertz normal force, Mindlin tangential stiffness (secant form), Coulomb friction (LAWS.md §2).
// Discs as spheres in one plane, R* = R/2; with δ = δ₀ − Δu_n and rd = √δ:
//   f_n = −(4/3) E* √R* δ^(3/2),  k_t = 8 G* √(R* δ),  f_t = k_t Δu_t (stick), ∓ μ f_n (slide±)
// E*, G*, √R*, δ₀ are the generator's derived symbols (main.cpp defines them from E_p, nu_p, R,
// f_initial). The boundary functions are those of the paper's form divided by (4/3)√R* √δ > 0,
// so they stay degree-2 trigonometric polynomials.
LawSet hertz_mindlin(const Symbols& S) {
  const Kinematics K = kinematics(S);
  const ex delta = S.delta0 - K.du_n;                               // overlap δ(θ)
  const ex f_n = -ex(4) / 3 * S.E_star * S.sqrt_R_star * pow(S.rd, 3);  // Hertz, δ^(3/2)
  const ex k_t = 8 * S.G_star * S.sqrt_R_star * S.rd;                  // Mindlin, 8 G* √(R* δ)
  LawSet L;
  L.name = "hertz_mindlin";
  L.du_n = K.du_n, L.du_t = K.du_t, L.dw = K.dw;
  L.description = "Hertz normal force, Mindlin tangential stiffness (secant), Coulomb friction (LAWS.md 2)";
  L.h_c = K.du_n - S.delta0;                             // contact ⇔ δ > 0
  L.h_plus = 6 * S.G_star * K.du_t - S.mu * S.E_star * delta;   // k_t Δu_t ≥ μ|f_n|, ÷ (4/3)√R*√δ
  L.h_minus = 6 * S.G_star * K.du_t + S.mu * S.E_star * delta;  // k_t Δu_t ≤ −μ|f_n|
  L.mode[none] = {0, 0, 0};
  L.mode[slide_plus] = {f_n, -S.mu * f_n, S.k_s * K.dw};  // f_t = +μ|f_n|, (3.4)
  L.mode[slide_minus] = {f_n, S.mu * f_n, S.k_s * K.dw};  // f_t = −μ|f_n|, (3.4)
  L.mode[stick] = {f_n, k_t * K.du_t, S.k_ns * K.dw};     // f_t = k_t(δ) Δu_t, (3.5)
  L.overlap = delta;
  L.non_polynomial = "integrands contain delta^(3/2), delta^(1/2)";
  return L;
}

}  // namespace

bool has_closed_form(const LawSet& L, const Symbols& S) {
  for (const ContactResponse& r : L.mode)
    if (r.f_n.has(S.rd) || r.f_t.has(S.rd) || r.M.has(S.rd)) return false;
  return true;
}

// (2.4) with the reference direction m = e₁: Φ = N/(2π) (1 + χ cos 2θ), cos 2θ = c² − s².
ex fabric_shape(const Symbols& S) { return 1 + S.chi * (S.c * S.c - S.s * S.s); }

std::vector<LawSet> law_sets(const Symbols& S) { return {paper(S), cohesive(S), rolling_limit(S), hertz_mindlin(S)}; }

}  // namespace gen
