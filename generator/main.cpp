// gt_generator: derives, with GiNaC, the region integrals of (3.17)–(3.18) for every contact
// law set of laws.cpp, and emits them as C++ into generated/.
//
//   gt_generator --out DIR [--law NAME]... [--namespace NS]
//
// For each law and contact mode the integrands of (2.1)–(2.2) are trigonometric polynomials
// in θ (harmonics 0..6) whose coefficients are polynomials in the state q and the parameters.
// Their exact integral over a region [x, y] is a linear combination of the harmonic basis
//   B[0] = y − x,  B[k] = ∫ cos kθ,  B[6+k] = ∫ sin kθ   (k = 1..6),
// evaluated in sum-to-product form (generated/basis.hpp), so a region 1e-12 rad wide keeps full
// relative accuracy. The same coefficients times the point basis (1, cos kθ, sin kθ) give the
// integrand at one angle, needed for the Leibniz terms of moving boundaries.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "codegen.hpp"
#include "harmonics.hpp"
#include "laws.hpp"

using namespace GiNaC;
namespace fs = std::filesystem;

namespace gen {
namespace {

constexpr int K = 6;           // highest harmonic of any integrand (degree 2 · 2 · 2)
constexpr int NB = 2 * K + 1;  // size of the harmonic basis

const char* const kOutputName[6] = {"sigma11", "sigma12", "sigma21", "sigma22", "mu1", "mu2"};
const char* const kQName[6] = {"e11", "e12", "e21", "e22", "k1", "k2"};

struct Context {
  Symbols S;
  std::string ns;
  std::vector<std::pair<std::string, std::string>> inputs;  // symbol → defining line
  std::ostringstream summary;
  Context() {
    const auto q = S.q();
    for (int i = 0; i < 6; ++i)
      inputs.emplace_back(kQName[i],
                          "const double " + std::string(kQName[i]) + " = q[" + std::to_string(i) + "];");
    for (const auto& p : S.params())
      inputs.emplace_back(p.get_name(), "const double " + p.get_name() + " = p." + p.get_name() + ";");
    // LAWS.md §2: E* = E_p/(2(1 − ν_p²)), G* = E_p/(4(2 − ν_p)(1 + ν_p)), R* = R/2 and the initial
    // overlap δ₀ = (|f_initial| / ((4/3) E* √R*))^(2/3), each from the fields directly.
    const std::string E_star = "p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p))";
    inputs.emplace_back("E_star", "const double E_star = " + E_star + ";");
    inputs.emplace_back("G_star", "const double G_star = p.E_p / (4.0 * (2.0 - p.nu_p) * (1.0 + p.nu_p));");
    inputs.emplace_back("sqrt_R_star", "const double sqrt_R_star = std::sqrt(0.5 * p.R);");
    inputs.emplace_back("delta0", "const double delta0 = std::cbrt(std::pow(std::abs(p.f_initial) / ((4.0 / 3.0) * (" + E_star +
                                      ") * std::sqrt(0.5 * p.R)), 2.0));");
  }
};

// The integrands of (2.1) and (2.2) for one contact mode, in the order of s.
std::array<ex, 6> integrands(const Symbols& S, const ContactResponse& r) {
  const ex n[2] = {S.c, S.s};
  const ex t[2] = {-S.s, S.c};
  const ex phi = fabric_shape(S);
  const ex f[2] = {r.f_n * n[0] + r.f_t * t[0], r.f_n * n[1] + r.f_t * t[1]};  // f_a
  const int e3[2][2] = {{0, 1}, {-1, 0}};                                     // e_ab3
  std::array<ex, 6> w;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) w[2 * a + b] = f[a] * n[b] * phi;  // (2.1) f_a n_b Φ
  for (int a = 0; a < 2; ++a) {
    ex lever = 0;  // R e_bφ3 f_b n_a n_φ
    for (int b = 0; b < 2; ++b)
      for (int p = 0; p < 2; ++p) lever += S.R * e3[b][p] * f[b] * n[a] * n[p];
    w[4 + a] = (r.M * n[a] + lever) * phi;  // (2.2)
  }
  return w;
}

// Whether every integrand is affine in q (all second q-derivatives vanish): then the values
// are computed from the first derivatives (region kernels, integrands).
bool affine_in_q(const std::array<ex, 6>& w, const std::array<ex, 6>& q) {
  for (const ex& wi : w)
    for (int j = 0; j < 6; ++j) {
      const ex d = wi.diff(ex_to<symbol>(q[j]));
      for (int l = j; l < 6; ++l)
        if (!expand(d.diff(ex_to<symbol>(q[l]))).is_zero()) return false;
    }
  return true;
}

// Σ_k a_k B[k] + b_k B[K+k] as an output; `even_only` drops odd harmonics (κ = 0 variant,
// see law_file). Each coefficient is mapped by f and expanded; zero terms are skipped.
Output contract(const std::string& lhs, const Harmonics& H, bool even_only,
                const std::function<ex(const ex&)>& f) {
  Output o{lhs, 0};
  auto term = [&](const ex& coef, int index) {
    const ex c = expand(f(coef));
    if (!c.is_zero()) o.terms.emplace_back(c, "B[" + std::to_string(index) + "]");
  };
  term(H.a[0], 0);
  for (int k = 1; k <= H.degree(); ++k) {
    if (even_only && k % 2) continue;
    term(H.a[k], k);
    term(H.b[k], K + k);
  }
  return o;
}
ex identity(const ex& e) { return e; }

// The outputs of a kernel contracting the six integrands' harmonics H with a basis B: the
// values value[i] (value = "s" or "w") and, when with_derivs, ds_dq[6i+j] = ∂value[i]/∂q_j.
//  * affine in q: the derivatives D[6i+j] first (into ds_dq, or a local array), then
//    value[i] = value|_{q=0} + Σ_j q_j D[6i+j]: cheaper than the values on their own. In the
//    κ = 0 variant q_4 = q_5 = 0, so ∂/∂κ is computed past the guard, for the tangent only.
//  * otherwise: the values, then the derivatives past the guard.
struct KernelForm {
  std::vector<Output> outs;
  std::vector<std::string> prologue;
  size_t split = 0;
  std::string guard;
};
KernelForm kernel_outputs(const std::array<Harmonics, 6>& H, const std::array<ex, 6>& q, const lst& q_zero,
                          bool reduced, const std::function<ex(const ex&)>& restrict, bool affine,
                          const std::string& value, bool with_derivs) {
  KernelForm k;
  auto diff = [&](int j) {
    const symbol& qj = ex_to<symbol>(q[j]);
    return [&restrict, &qj](const ex& e) { return restrict(e.diff(qj)); };
  };
  auto name = [](const std::string& array, int index) { return array + "[" + std::to_string(index) + "]"; };
  if (affine) {
    std::vector<Output> first, second;
    std::array<bool, 36> nonzero{};
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        Output d = contract(name("D", 6 * i + j), H[i], reduced, diff(j));
        nonzero[6 * i + j] = !d.terms.empty();
        if (reduced && j >= 4) {
          if (with_derivs) second.push_back(std::move(d));
        } else if (with_derivs || nonzero[6 * i + j]) {
          first.push_back(std::move(d));
        }
      }
    for (int i = 0; i < 6; ++i) {
      Output v = contract(name(value, i), H[i], reduced, [&](const ex& e) { return restrict(e.subs(q_zero)); });
      for (int j = 0; j < (reduced ? 4 : 6); ++j)
        if (nonzero[6 * i + j]) v.terms.emplace_back(q[j], name("D", 6 * i + j));
      first.push_back(std::move(v));
    }
    k.split = first.size();
    k.outs = std::move(first);
    k.outs.insert(k.outs.end(), second.begin(), second.end());
    if (with_derivs) {
      k.prologue = {"double D_local[36];", "double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j"};
      k.guard = "if (!ds_dq) return;  // values only (they do not need ∂s/∂κ at κ = 0)";
    } else {
      k.prologue = {"double D[36];  // D[6i+j] = ∂" + value + "[i]/∂q_j (" + value + " is affine in q)"};
    }
    return k;
  }
  std::vector<Output> derivs;
  for (int i = 0; i < 6; ++i) {
    // In the κ = 0 variant μ = 0 by symmetry: its value has only odd harmonics.
    k.outs.push_back(contract(name(value, i), H[i], reduced, restrict));
    if (with_derivs)
      for (int j = 0; j < 6; ++j) derivs.push_back(contract(name("ds_dq", 6 * i + j), H[i], reduced, diff(j)));
  }
  k.split = k.outs.size();
  k.outs.insert(k.outs.end(), derivs.begin(), derivs.end());
  if (with_derivs) k.guard = "if (!ds_dq) return;  // values only";
  return k;
}

std::string banner(const std::string& what, const std::string& law_line) {
  return "// ------------------------------------------------------------------------------------\n"
         "// GENERATED FILE - DO NOT EDIT.\n"
         "// Generator: gt_generator (generator/main.cpp), from the contact laws in generator/laws.cpp.\n"
         "// Regenerate: cmake --build --preset release --target regenerate\n"
         "// " + what + "\n" + (law_line.empty() ? "" : "// " + law_line + "\n") +
         "// ------------------------------------------------------------------------------------\n"
         "#pragma once\n";
}

// With a guard, outs[0, split) are the values and the rest their derivatives, computed only
// past the guard (see make_body).
// A templated function (scalar "T") computes in T: its inputs are converted to T before any
// operation (exactly), its constants are doubles exactly (make_body).
std::string function(Context& C, const std::string& doc, const std::string& signature,
                     const std::string& name, const std::vector<Output>& outs,
                     const std::vector<std::string>& prologue = {}, size_t split = 0,
                     const std::string& guard = "", const std::string& scalar = "double") {
  auto inputs = C.inputs;
  if (scalar != "double")
    for (auto& [symbol, line] : inputs) line = "const " + scalar + " " + line.substr(std::string("const double ").size());
  Body body = make_body(outs, inputs, split, guard, scalar);
  body.inputs.insert(body.inputs.end(), prologue.begin(), prologue.end());
  char line[200];
  std::snprintf(line, sizeof line, "  %-44s %4zu temporaries %5ld add %5ld mul %3ld div",
                name.c_str(), body.intermediate.size() + body.intermediate2.size(), body.ops.add,
                body.ops.mul, body.ops.div);
  C.summary << line;
  if (!body.guard.empty())
    std::snprintf(line, sizeof line, "   (values only: %5ld add %5ld mul)", body.ops_first.add, body.ops_first.mul);
  else
    line[0] = 0;
  C.summary << line << "\n";
  const std::string head = scalar == "double" ? "inline void " : "template <class " + scalar + ">\ninline void ";
  return doc + head + signature + " {\n" + render(body) + "}\n\n";
}

// ---- generated/basis.hpp: the stable harmonic basis, law independent ----------------------
std::string basis_file(const Context& C) {
  std::ostringstream o;
  o << banner("Harmonic basis of the region integrals, sum-to-product form.", "");
  o << "#include <cmath>\n\nnamespace " << C.ns << " {\n\n";
  o << "inline constexpr int kHarmonics = " << K << ";\n";
  o << "inline constexpr int kBasisSize = " << NB << ";\n\n";
  o << "// B[0] = y - x, B[k] = ∫_x^y cos kθ dθ = (2/k) sin(k h) cos(k m),\n"
       "// B[" << K << "+k] = ∫_x^y sin kθ dθ = (2/k) sin(k h) sin(k m), h = (y-x)/2, m = (x+y)/2.\n"
       "// No difference of nearly equal sines is ever formed: relative accuracy is kept for\n"
       "// regions of any width. sin, cos of h and m are computed once; multiples of the angle by\n"
       "// the angle-addition recurrence (a rotation, so errors grow only linearly in k).\n";
  o << "// With sin m and cos m of the midpoint m = (x+y)/2 given (std::sin(m), std::cos(m), e.g.\n"
       "// shared with an evaluation at the midpoint).\n"
       "inline void harmonic_basis(double x, double y, double sin_m, double cos_m, double* B) {\n"
       "  // inputs\n"
       "  const double h = 0.5 * (y - x);\n"
       "  // intermediate terms\n"
       "  double sh[" << K + 1 << "], ch[" << K + 1 << "], sm[" << K + 1 << "], cm[" << K + 1 << "];\n"
       "  sh[1] = std::sin(h); ch[1] = std::cos(h); sm[1] = sin_m; cm[1] = cos_m;\n"
       "  for (int k = 1; k < " << K << "; ++k) {\n"
       "    sh[k + 1] = sh[k] * ch[1] + ch[k] * sh[1];\n"
       "    ch[k + 1] = ch[k] * ch[1] - sh[k] * sh[1];\n"
       "    sm[k + 1] = sm[k] * cm[1] + cm[k] * sm[1];\n"
       "    cm[k + 1] = cm[k] * cm[1] - sm[k] * sm[1];\n"
       "  }\n"
       "  // outputs\n"
       "  B[0] = y - x;\n"
       "  for (int k = 1; k <= " << K << "; ++k) {\n"
       "    const double w = (2.0 / k) * sh[k];\n"
       "    B[k] = w * cm[k];\n"
       "    B[" << K << " + k] = w * sm[k];\n"
       "  }\n"
       "}\n\n";
  o << "inline void harmonic_basis(double x, double y, double* B) {\n"
       "  const double m = 0.5 * (x + y);\n"
       "  harmonic_basis(x, y, std::sin(m), std::cos(m), B);\n"
       "}\n\n";
  o << "// Point basis: B[0] = 1, B[k] = cos kθ, B[" << K << "+k] = sin kθ; with it a region kernel\n"
       "// returns the integrand at θ instead of its integral.\n";
  o << "inline void point_basis_cs(double c1, double s1, double* B) {  // c1 = cos θ, s1 = sin θ\n"
       "  // outputs\n"
       "  B[0] = 1.0;\n"
       "  B[1] = c1;\n"
       "  B[" << K + 1 << "] = s1;\n"
       "  for (int k = 1; k < " << K << "; ++k) {\n"
       "    B[k + 1] = B[k] * c1 - B[" << K << " + k] * s1;\n"
       "    B[" << K + 1 << " + k] = B[" << K << " + k] * c1 + B[k] * s1;\n"
       "  }\n"
       "}\n\n";
  o << "inline void point_basis(double theta, double* B) { point_basis_cs(std::cos(theta), std::sin(theta), B); }\n\n"
       "}  // namespace " << C.ns << "\n";
  return o.str();
}

// ---- generated/psi.hpp: the paper's ψ1..ψ8 (3.22), derived the same way ------------------
std::string psi_file(Context& C) {
  const Symbols& S = C.S;
  const ex w[8] = {pow(S.c, 2),          S.c * S.s,           pow(S.s, 2),
                   pow(S.c, 4),          pow(S.c, 3) * S.s,   pow(S.c, 2) * pow(S.s, 2),
                   S.c * pow(S.s, 3),    pow(S.s, 4)};
  const char* wname[8] = {"cos^2", "cos sin", "sin^2", "cos^4", "cos^3 sin", "cos^2 sin^2",
                          "cos sin^3", "sin^4"};
  std::ostringstream o;
  o << banner("The paper's psi integrals (3.22), psi_k(x, y) = ∫_x^y w_k(θ) dθ, stable form.", "");
  o << "#include \"basis.hpp\"\n\nnamespace " << C.ns << " {\n\n";
  for (int k = 0; k < 8; ++k) {
    const Harmonics H = to_harmonics(w[k], S, K);
    std::vector<Output> outs{contract("*out", H, false, identity)};
    o << function(C, "// psi" + std::to_string(k + 1) + ": w = " + wname[k] + "\n",
                  "psi" + std::to_string(k + 1) + "_from_basis(const double* B, double* out)",
                  "psi" + std::to_string(k + 1), outs);
    o << "inline double psi" << k + 1 << "(double x, double y) {\n"
      << "  double B[kBasisSize];\n  harmonic_basis(x, y, B);\n  double out;\n"
      << "  psi" << k + 1 << "_from_basis(B, &out);\n  return out;\n}\n\n";
  }
  o << "}  // namespace " << C.ns << "\n";
  return o.str();
}

// The outputs of boundary functions hs (degree <= 2): h[5f + c], the harmonic coefficients
// (1, cos θ, sin θ, cos 2θ, sin 2θ) of hs[f], then dh_dq[(5f + c)*6 + j] from outs[split] on.
std::vector<Output> boundary_outputs(const std::vector<ex>& hs, const Symbols& S, size_t& split) {
  const auto q = S.q();
  std::vector<Output> outs, derivs;
  for (size_t f = 0; f < hs.size(); ++f) {
    const Harmonics H = to_harmonics(hs[f], S, 2);
    const ex coef[5] = {H.a[0], H.a[1], H.b[1], H.a[2], H.b[2]};
    for (size_t c = 0; c < 5; ++c) {
      outs.push_back({"h[" + std::to_string(5 * f + c) + "]", coef[c]});
      for (size_t j = 0; j < 6; ++j)
        derivs.push_back({"dh_dq[" + std::to_string((5 * f + c) * 6 + j) + "]",
                          expand(coef[c].diff(ex_to<symbol>(q[j])))});
    }
  }
  split = outs.size();
  outs.insert(outs.end(), derivs.begin(), derivs.end());
  return outs;
}

// The second yield condition of L (LAWS.md §1): its distinct boundary functions g (the pair of
// slide+ and slide− is one, k = k_s), which pair each tangential mode uses, and the κ = 0
// factor, checked: g_+|_{κ=0} = F h_c and g_−|_{κ=0} = −F h_c for every pair.
std::string rolling_functions(Context& C, const LawSet& L) {
  const Symbols& S = C.S;
  if (L.rolling.size() > 1)
    throw std::invalid_argument("law '" + L.name + "' declares " + std::to_string(L.rolling.size()) +
                                " yield conditions beyond the tangential one; the runtime's product of modes takes 1");
  const YieldCondition& Y = L.rolling[0];
  const lst kappa_zero{S.k1 == 0, S.k2 == 0};
  std::vector<ex> g;
  int pair[kModes] = {-1, -1, -1, -1};
  for (int m = slide_plus; m <= stick; ++m) {
    const YieldPair& P = Y.pair[m];
    if (!expand(P.plus.subs(kappa_zero) - Y.kappa0_factor * L.h_c).is_zero() ||
        !expand(P.minus.subs(kappa_zero) + Y.kappa0_factor * L.h_c).is_zero())
      throw std::invalid_argument("law '" + L.name + "': the rolling pair of mode " + kModeName[m] +
                                  " is not +-kappa0_factor * h_c at kappa = 0");
    for (size_t f = 0; f < g.size() && pair[m] < 0; f += 2)
      if (expand(g[f] - P.plus).is_zero() && expand(g[f + 1] - P.minus).is_zero())
        pair[m] = static_cast<int>(f);
    if (pair[m] < 0) {
      pair[m] = static_cast<int>(g.size());
      g.push_back(P.plus);
      g.push_back(P.minus);
    }
  }
  std::ostringstream o;
  o << "// The second yield condition (rolling): " << g.size() << " boundary functions g_f, f = 2p (g_+) and 2p + 1\n"
       "// (g_-) of pair p; a contact of tangential mode m uses the pair starting at kRollingPair[m].\n"
       "// In contact: roll_plus <=> g_+ >= 0, roll_minus <=> g_- <= 0, else roll_stick.\n";
  o << "inline constexpr int kRollingFunctions = " << g.size() << ";\n";
  o << "inline constexpr int kRollingPair[4] = {" << pair[0] << ", " << pair[1] << ", " << pair[2] << ", " << pair[3]
    << "};\n\n";
  size_t split = 0;
  const std::vector<Output> outs = boundary_outputs(g, S, split);
  o << function(C,
                "// g_f(θ) = h[5f] + h[5f+1] cos θ + h[5f+2] sin θ + h[5f+3] cos 2θ + h[5f+4] sin 2θ;\n"
                "// dh_dq[(5f+c)*6 + j] = ∂h[5f+c]/∂q_j (dh_dq may be null: then only h is computed).\n",
                "rolling_boundary_functions(const ContactParams& p, const double* q, double* h, double* dh_dq)",
                L.name + "::rolling_boundary_functions", outs, {}, split, "if (!dh_dq) return;  // values only");
  o << function(C, "// rolling_boundary_functions computed in T (compensated.cpp: T = double-double).\n",
                "compensated_rolling_boundary_functions(const ContactParams& p, const double* q, T* h, T* dh_dq)",
                L.name + "::compensated_rolling_boundary_functions", outs, {}, split,
                "if (!dh_dq) return;  // values only", "T");
  o << function(C,
                "// F with g_+ = F h_c, g_- = -F h_c at κ = 0: where F > 0 every contact roll-sticks at κ = 0.\n",
                "kappa0_stick_factor(const ContactParams& p, double* out)", L.name + "::kappa0_stick_factor",
                {{"*out", expand(Y.kappa0_factor)}});
  return o.str();
}

std::string boundary_function(Context& C, const LawSet& L, const std::vector<Output>& outs, size_t split) {
  return function(C,
                  "// Boundary functions h_f(θ) = h[5f] + h[5f+1] cos θ + h[5f+2] sin θ + h[5f+3] cos 2θ\n"
                  "// + h[5f+4] sin 2θ for f = 0 (h_c), 1 (h_+), 2 (h_-); dh_dq[(5f+c)*6 + j] = ∂h[5f+c]/∂q_j.\n"
                  "// dh_dq may be null: then only h is computed.\n",
                  "boundary_functions(const ContactParams& p, const double* q, double* h, double* dh_dq)",
                  L.name + "::boundary_functions", outs, {}, split, "if (!dh_dq) return;  // values only");
}

// ---- generated/<law>/full.hpp and kappa0_chi0.hpp ---------------------------------------
std::string law_file(Context& C, const LawSet& L, bool reduced) {
  const Symbols& S = C.S;
  const auto q = S.q();
  const std::string variant = reduced ? "kappa0_chi0" : "full";
  // The κ = 0, χ = 0 variant (the paper's (3.20)–(3.21)): with κ = 0 the mode pattern repeats
  // every π, so the runtime integrates over [0, π) and doubles. Odd harmonics then cancel and
  // are dropped; κ = χ = 0 is substituted after differentiation, so ∂μ/∂κ (F) is kept.
  auto restrict = [&](const ex& e) {
    return reduced ? expand(e.subs(lst{S.k1 == 0, S.k2 == 0, S.chi == 0})) : e;
  };
  std::ostringstream o;
  o << banner("Law \"" + L.name + "\", variant \"" + variant + "\": region kernels" +
                  (reduced ? " for kappa = 0, chi = 0 (integrate over [0, pi) and double)." :
                             ", integrands and boundary functions."),
              "Law: " + L.description);
  o << "#include \"gt/contact_params.hpp\"\n";
  if (!reduced) o << "#include \"../basis.hpp\"\n";
  o << "\nnamespace " << C.ns << "::" << L.name << "::" << variant << " {\n\n";

  if (!reduced) {
    size_t split = 0;
    const std::vector<Output> outs = boundary_outputs({L.h_c, L.h_plus, L.h_minus}, S, split);
    o << boundary_function(C, L, outs, split);
    o << function(C,
                  "// boundary_functions computed in T (compensated.cpp: T = double-double), for h_c near\n"
                  "// total loss of contact, where f_initial and k_n Δu_n cancel. dh_dq may be null.\n",
                  "compensated_boundary_functions(const ContactParams& p, const double* q, T* h, T* dh_dq)",
                  L.name + "::compensated_boundary_functions", outs, {}, split, "if (!dh_dq) return;  // values only",
                  "T");
    if (!L.rolling.empty()) o << rolling_functions(C, L);
  }
  const lst q_zero{S.e11 == 0, S.e12 == 0, S.e21 == 0, S.e22 == 0, S.k1 == 0, S.k2 == 0};
  // The kernels of one contact mode: region, compensated, and in the full variant contact and
  // integrand; `mean`: also the mean kernel (the roll_stick modes, as of the laws with one yield
  // condition; a rolling mode never covers the whole circle in contact, as Δω changes sign).
  auto mode_kernels = [&](const std::string& mode, const ContactResponse& r, bool mean_kernel) {
    const auto w = integrands(S, r);
    const bool affine = affine_in_q(w, q);
    std::array<Harmonics, 6> H, H0;  // H0: harmonic 0 only (a region covering the period)
    for (int i = 0; i < 6; ++i) {
      H[i] = to_harmonics(w[i], S, K);
      H0[i] = H[i];
      for (int k = 1; k <= K; ++k) H0[i].a[k] = H0[i].b[k] = 0;
    }
    const std::string kernel_args = "(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq)";
    const std::string affine_doc = affine ? "// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.\n" : "";
    const KernelForm region = kernel_outputs(H, q, q_zero, reduced, restrict, affine, "s", true);
    o << function(C,
                  "// Mode " + mode + ": s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))\n"
                  "// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with\n"
                  "// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.\n"
                  "// Linear in B. ds_dq may be null: then only s is computed.\n" + affine_doc,
                  "region_" + mode + kernel_args, L.name + "::" + variant + "::region_" + mode, region.outs,
                  region.prologue, region.split, region.guard);
    if (mean_kernel) {
      // The same integral over a region covering the whole period: there every B[k], k >= 1, the
      // variant uses is 0 (over [0, 2π); over [0, π) the odd sines are not, but the κ = 0 variant
      // has no odd harmonics), so only the mean, harmonic 0, is left.
      const KernelForm mean = kernel_outputs(H0, q, q_zero, reduced, restrict, affine, "s", true);
      o << function(C,
                    "// Mode " + mode + ": region_" + mode + " for a region covering the whole period, where\n"
                    "// B[k] = 0 for every harmonic k >= 1 of this variant: reads B[0] only.\n" + affine_doc,
                    "mean_" + mode + kernel_args, L.name + "::" + variant + "::mean_" + mode, mean.outs, mean.prologue,
                    mean.split, mean.guard);
    }
    {
      // The values of region_<mode> computed in T (compensated.cpp: T = double-double): near
      // total loss of contact every force is a small difference f_initial + k_n Δu_n, which
      // double leaves with ~eps |f_initial| / |f_n| relative error.
      KernelForm compensated = kernel_outputs(H, q, q_zero, reduced, restrict, affine, "s", true);
      for (auto& line : compensated.prologue)
        for (const std::string from : {"double* ", "double "})
          if (line.rfind(from, 0) == 0) line = "T" + line.substr(6);
      o << function(C,
                    "// Mode " + mode + ": region_" + mode + " computed in T, from B in T (ds_dq may be null).\n",
                    "compensated_region_" + mode + "(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq)",
                    L.name + "::" + variant + "::compensated_region_" + mode, compensated.outs, compensated.prologue,
                    compensated.split, compensated.guard, "T");
    }
    if (!reduced) {
      const std::vector<Output> contact = {{"out[0]", expand(L.du_n)}, {"out[1]", expand(L.du_t)},
                                           {"out[2]", expand(L.dw)},   {"out[3]", expand(r.f_n)},
                                           {"out[4]", expand(r.f_t)},  {"out[5]", expand(r.M)}};
      o << function(C, "// Mode " + mode + ": the contact at one direction, out = (Δu_n, Δu_t, Δω, f_n, f_t, M).\n",
                    "contact_" + mode + "(const ContactParams& p, const double* q, double theta, double* out)",
                    L.name + "::contact_" + mode, contact,
                    {"const double c = std::cos(theta);", "const double s = std::sin(theta);"});
      // The integrand at one direction in two stages: the contact's f_n, f_t, M, then (2.1)–(2.2)
      // from them (fully expanded in c, s it costs more than a region kernel with the point
      // basis; this way a fraction of it).
      const realsymbol fn("f_n"), ft("f_t"), mc("M");
      const auto wf = integrands(S, ContactResponse{fn, ft, mc});
      std::vector<Output> point = {{"const double f_n", expand(r.f_n)}, {"const double f_t", expand(r.f_t)},
                                   {"const double M", expand(r.M)}};
      for (int i = 0; i < 6; ++i) point.push_back({"w[" + std::to_string(i) + "]", expand(wf[i])});
      o << function(C,
                    "// Mode " + mode + ": the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)\n"
                    "// without the prefactor (Leibniz boundary terms, pointwise quadrature).\n",
                    "integrand_" + mode + "(const ContactParams& p, const double* q, double c, double s, double* w)",
                    L.name + "::integrand_" + mode, point, {}, 3, "// (2.1)–(2.2) from the contact's f_n, f_t, M");
    }
  };
  for (int m = slide_plus; m <= stick; ++m) mode_kernels(kModeName[m], L.mode[m], true);
  // The rolling modes of a second yield condition (full variant only: at κ = 0 the runtime
  // skips the condition where its kappa0_factor > 0, and does not take the κ = 0 variant else).
  if (!reduced && !L.rolling.empty())
    for (int r = roll_plus; r <= roll_minus; ++r)
      for (int m = slide_plus; m <= stick; ++m)
        mode_kernels(std::string(kModeName[m]) + "_" + kRollModeName[r], L.roll[r][m], false);
  o << "}  // namespace " << C.ns << "::" << L.name << "::" << variant << "\n";
  return o.str();
}

// ---- generated/<law>/full.hpp of a law without closed forms (the quadrature path) ----------
// The responses contain rd = √δ (δ = LawSet::overlap), so each direction is computed in two
// stages: δ and rd (temporaries "r"), then the rest in terms of rd (temporaries "t").
struct Staged {
  std::vector<std::string> inputs;  // the defining lines both stages use, in Context order
  std::string text;                 // the per-direction code
  OpCount ops;
};

Staged staged_body(Context& C, const LawSet& L, const std::vector<Output>& outs, size_t split,
                   const std::string& guard, const std::string& indent) {
  Body b1 = make_body({{"const double delta", expand(L.overlap)}}, C.inputs, 0, "", "double", "r");
  Body b2 = make_body(outs, C.inputs, split, guard);
  Staged st;
  for (const auto& [symbol, line] : C.inputs)
    if (std::find(b1.inputs.begin(), b1.inputs.end(), line) != b1.inputs.end() ||
        std::find(b2.inputs.begin(), b2.inputs.end(), line) != b2.inputs.end())
      st.inputs.push_back(line);
  b1.inputs.clear();
  b2.inputs.clear();
  bool inverse = false;  // 1/rd once, where used
  for (const Output& o : outs) inverse = inverse || o.rhs.has(C.S.ird);
  st.text = render(b1, indent) + indent + "const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)\n" +
            (inverse ? indent + "const double ird = rd > 0.0 ? 1.0 / rd : 0.0;  // δ = 0 to rounding: its terms carry Δu_t → 0\n" : "") + render(b2, indent);
  st.ops = {b1.ops.add + b2.ops.add, b1.ops.mul + b2.ops.mul, b1.ops.div + b2.ops.div};
  return st;
}

// The same with any number of stages after δ, rd, each its own body (temporaries ta*, tb*, ...),
// so that every stage may use the symbols the earlier ones define. Each stage's expressions
// must be expanded (no products of sums: their GiNaC form varies from run to run).
Staged staged_body(Context& C, const LawSet& L, const std::vector<std::vector<Output>>& stages, const std::string& indent) {
  std::vector<Body> bodies{make_body({{"const double delta", expand(L.overlap)}}, C.inputs, 0, "", "double", "r")};
  for (size_t k = 0; k < stages.size(); ++k)
    bodies.push_back(make_body(stages[k], C.inputs, 0, "", "double", std::string("t") + char('a' + k)));
  Staged st;
  for (const auto& [symbol, line] : C.inputs)
    for (const Body& b : bodies)
      if (std::find(b.inputs.begin(), b.inputs.end(), line) != b.inputs.end()) {
        st.inputs.push_back(line);
        break;
      }
  bool inverse = false;  // 1/rd once, where used
  for (const auto& stage : stages)
    for (const Output& o : stage) inverse = inverse || o.rhs.has(C.S.ird);
  for (size_t k = 0; k < bodies.size(); ++k) {
    bodies[k].inputs.clear();
    st.text += render(bodies[k], indent);
    st.ops = {st.ops.add + bodies[k].ops.add, st.ops.mul + bodies[k].ops.mul, st.ops.div + bodies[k].ops.div};
    if (k == 0)
      st.text += indent + "const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)\n" +
                 (inverse ? indent + "const double ird = rd > 0.0 ? 1.0 / rd : 0.0;  // δ = 0 to rounding: its terms carry Δu_t → 0\n" : "");
  }
  return st;
}

std::string staged_function(Context& C, const std::string& doc, const std::string& signature, const std::string& name,
                            const std::vector<std::string>& prologue, const Staged& st, const std::string& body) {
  char line[200];
  std::snprintf(line, sizeof line, "  %-44s per direction %5ld add %5ld mul %3ld div + 1 sqrt\n", name.c_str(), st.ops.add,
                st.ops.mul, st.ops.div);
  C.summary << line;
  std::string out = doc + "inline void " + signature + " {\n  // inputs\n";
  for (const auto& l : st.inputs) out += "  " + l + "\n";
  for (const auto& l : prologue) out += "  " + l + "\n";
  return out + body + "}\n\n";
}

std::string quadrature_law_file(Context& C, const LawSet& L) {
  const Symbols& S = C.S;
  const auto q = S.q();
  std::ostringstream o;
  o << banner("Law \"" + L.name + "\": quadrature path (" + L.non_polynomial +
                  ", so the region integrals have no closed form): pointwise integrands, their q-derivatives and "
                  "the boundary functions.",
              "Law: " + L.description);
  o << "#include <cmath>\n\n#include \"gt/contact_params.hpp\"\n";
  o << "\nnamespace " << C.ns << "::" << L.name << "::full {\n\n";
  size_t split = 0;
  const std::vector<Output> hb = boundary_outputs({L.h_c, L.h_plus, L.h_minus}, S, split);
  o << boundary_function(C, L, hb, split);
  const realsymbol fn("f_n"), ft("f_t"), mc("M");
  const auto wf = integrands(S, ContactResponse{fn, ft, mc});  // (2.1)–(2.2) in f_n, f_t, M
  for (int m = slide_plus; m <= stick; ++m) {
    const ContactResponse& r = L.mode[m];
    const std::string mode = kModeName[m];
    {  // the contact at one direction
      const std::vector<Output> outs = {{"out[0]", expand(L.du_n)}, {"out[1]", expand(L.du_t)}, {"out[2]", expand(L.dw)},
                                        {"out[3]", expand(r.f_n)},  {"out[4]", expand(r.f_t)},  {"out[5]", expand(r.M)}};
      const Staged st = staged_body(C, L, outs, 0, "", "  ");
      o << staged_function(C, "// Mode " + mode + ": the contact at one direction, out = (Δu_n, Δu_t, Δω, f_n, f_t, M).\n",
                           "contact_" + mode + "(const ContactParams& p, const double* q, double theta, double* out)",
                           L.name + "::contact_" + mode,
                           {"const double c = std::cos(theta);", "const double s = std::sin(theta);"}, st, st.text);
    }
    std::vector<Output> values = {{"const double f_n", expand(r.f_n)}, {"const double f_t", expand(r.f_t)},
                                  {"const double M", expand(r.M)}};
    const size_t n_first = values.size();
    std::vector<Output> w_out;
    for (int i = 0; i < 6; ++i) w_out.push_back({"w[" + std::to_string(i) + "]", expand(wf[i])});
    {  // the integrand at one direction (Leibniz terms)
      std::vector<Output> outs = values;
      outs.insert(outs.end(), w_out.begin(), w_out.end());
      const Staged st = staged_body(C, L, outs, n_first, "// (2.1)–(2.2) from the contact's f_n, f_t, M", "  ");
      o << staged_function(C,
                           "// Mode " + mode + ": the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)\n"
                           "// without the prefactor (Leibniz boundary terms).\n",
                           "integrand_" + mode + "(const ContactParams& p, const double* q, double c, double s, double* w)",
                           L.name + "::integrand_" + mode, {}, st, st.text);
    }
    // The quadrature kernel: weighted sums of w and ∂w/∂q over the nodes. w depends on q only
    // through f_n, f_t, M, so ∂w_i/∂q_j = Σ_X ∂w_i/∂X · dX/dq_j, X = f_n, f_t, M, with the total
    // dX/dq_j = ∂X/∂q_j + ∂X/∂rd · ∂rd/∂q_j and ∂rd/∂q_j = ∂δ/∂q_j / (2 rd).
    // Three stages: f_n, f_t, M (and their total q-derivatives); then f_1 = f_n c − f_t s,
    // f_2 = f_n s + f_t c, g = M − R f_t (so that (2.2) is (M − R f_t) n_a, MODEL.md §6) and the
    // fabric Φ; then w = (f_1 n, f_2 n, g n) Φ and ∂w/∂q from the same products.
    const Symbols& Sy = C.S;
    const realsymbol F1("F1"), F2("F2"), Gs("g"), PHI("phi");
    const ex X[3] = {expand(r.f_n), expand(r.f_t), expand(r.M)};
    const realsymbol CPHI("cphi"), SPHI("sphi");  // n_a Φ
    const std::vector<Output> forces = {{"const double f_n", X[0]},
                                        {"const double f_t", X[1]},
                                        {"const double M", X[2]},
                                        {"const double phi", expand(fabric_shape(Sy))}};
    const std::vector<Output> mixed = {{"const double F1", expand(fn * Sy.c - ft * Sy.s)},
                                       {"const double F2", expand(fn * Sy.s + ft * Sy.c)},
                                       {"const double g", expand(mc - Sy.R * ft)},
                                       {"const double cphi", Sy.c * PHI},
                                       {"const double sphi", Sy.s * PHI}};
    const ex Fs[3] = {F1, F2, Gs};
    std::vector<Output> vals_out;
    for (int i = 0; i < 6; ++i) vals_out.push_back({"v[" + std::to_string(i) + "]", Fs[i / 2] * (i % 2 ? SPHI : CPHI)});
    std::vector<Output> d_forces = forces, d_mixed = mixed, d_out = vals_out;
    const char* xname[3] = {"df_n", "df_t", "dM"};
    const char* fname[3] = {"dF1_", "dF2_", "dg"};
    for (int j = 0; j < 6; ++j) {
      const symbol& qj = ex_to<symbol>(q[j]);
      ex d[3];
      for (int x = 0; x < 3; ++x) {
        d[x] = realsymbol(std::string(xname[x]) + std::to_string(j));
        d_forces.push_back({"const double " + std::string(xname[x]) + std::to_string(j),
                            expand(X[x].diff(qj) + X[x].diff(Sy.rd) * L.overlap.diff(qj) * Sy.ird / 2)});
      }
      const ex dF[3] = {expand(d[0] * Sy.c - d[1] * Sy.s), expand(d[0] * Sy.s + d[1] * Sy.c), expand(d[2] - Sy.R * d[1])};
      for (int x = 0; x < 3; ++x) d_mixed.push_back({"const double " + std::string(fname[x]) + std::to_string(j), dF[x]});
    }
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const realsymbol dFi(std::string(fname[i / 2]) + std::to_string(j));
        d_out.push_back({"dv[" + std::to_string(6 * i + j) + "]", dFi * (i % 2 ? SPHI : CPHI)});
      }
    const Staged sv = staged_body(C, L, std::vector<std::vector<Output>>{forces, mixed, vals_out}, "      ");
    const Staged sd = staged_body(C, L, std::vector<std::vector<Output>>{d_forces, d_mixed, d_out}, "    ");
    Staged st = sd;  // inputs: those of the tangent variant include the values'
    for (const auto& l : sv.inputs)
      if (std::find(st.inputs.begin(), st.inputs.end(), l) == st.inputs.end()) st.inputs.push_back(l);
    const std::string loop_head = "  for (int k = 0; k < n; ++k) {\n    const double c = cos_t[k];\n    const double s = sin_t[k];\n";
    const std::string body = "  double v[6];\n  if (!dacc) {\n"
                             "    for (int k = 0; k < n; ++k) {\n      const double c = cos_t[k];\n      const double s = sin_t[k];\n" +
                             sv.text + "      for (int i = 0; i < 6; ++i) acc[i] += wt[k] * v[i];\n    }\n    return;\n  }\n"
                             "  double dv[36];\n" + loop_head + sd.text +
                             "    for (int i = 0; i < 6; ++i) acc[i] += wt[k] * v[i];\n"
                             "    for (int i = 0; i < 36; ++i) dacc[i] += wt[k] * dv[i];\n  }\n";
    o << staged_function(C,
                         "// Mode " + mode + ": acc[i] += Σ_k wt[k] w_i(θ_k) and dacc[6i+j] += Σ_k wt[k] ∂w_i/∂q_j(θ_k) over the\n"
                         "// n directions (c, s) = (cos_t[k], sin_t[k]) (the runtime's nodes and weights of a region in this\n"
                         "// mode), w_i as integrand_" + mode + ". dacc may be null: then only acc is computed.\n",
                         "quadrature_" + mode +
                             "(const ContactParams& p, const double* q, int n, const double* cos_t, const double* sin_t,\n"
                             "                const double* wt, double* acc, double* dacc)",
                         L.name + "::quadrature_" + mode, {}, st, body);
  }
  o << "}  // namespace " << C.ns << "::" << L.name << "::full\n";
  return o.str();
}

std::string registry_file(const Context& C, const std::vector<LawSet>& laws) {
  std::ostringstream o;
  o << banner("Registry of the generated law sets, looked up by name at run time.", "");
  o << "#include \"runtime/core/law_kernels.hpp\"\n";
  for (const auto& L : laws) {
    o << "#include \"" << L.name << "/full.hpp\"\n";
    if (has_closed_form(L, C.S)) o << "#include \"" << L.name << "/kappa0_chi0.hpp\"\n";
  }
  o << "\nnamespace " << C.ns << " {\n\n";
  // The second yield condition of a law that has one (laws.hpp, LawSet::rolling).
  for (const auto& L : laws) {
    if (L.rolling.empty()) continue;
    const std::string f = L.name + "::full::";
    o << "inline constexpr ::gt::RollingKernels kRolling_" << L.name << " = {\n"
      << "    &" << f << "rolling_boundary_functions, " << f << "kRollingFunctions,\n"
      << "    {" << f << "kRollingPair[0], " << f << "kRollingPair[1], " << f << "kRollingPair[2], " << f
      << "kRollingPair[3]},\n";
    for (const std::string kind : {"region", "integrand", "contact"}) {
      o << "    {";
      for (int r = roll_plus; r <= roll_minus; ++r) {
        o << (r == roll_plus ? "{nullptr" : ",\n     {nullptr");
        for (int m = slide_plus; m <= stick; ++m) o << ", &" << f << kind << "_" << kModeName[m] << "_" << kRollModeName[r];
        o << "}";
      }
      o << "},\n";
    }
    o << "    &" << f << "kappa0_stick_factor};\n\n";
  }
  o << "inline constexpr ::gt::LawKernels kLaws[] = {\n";
  const std::string none4 = "{nullptr, nullptr, nullptr, nullptr}";
  for (const auto& L : laws) {
    const bool closed = has_closed_form(L, C.S);
    const std::string f = L.name + "::full::", r = L.name + "::kappa0_chi0::";
    auto modes = [&](const std::string& ns, const std::string& kernel) {
      return "{nullptr, &" + ns + kernel + "_slide_plus, &" + ns + kernel + "_slide_minus, &" + ns + kernel + "_stick}";
    };
    o << "    {\"" << L.name << "\", \"" << L.description << "\", &" << f << "boundary_functions,\n"
      << "     " << (closed ? modes(f, "region") : none4) << ",\n"
      << "     " << modes(f, "integrand") << ",\n"
      << "     " << modes(f, "contact") << ",\n"
      << "     " << (closed ? modes(r, "region") : none4) << ",\n"
      << "     " << (L.rolling.empty() ? "nullptr" : "&kRolling_" + L.name) << ",\n"
      << "     " << (closed ? none4 : modes(f, "quadrature")) << ",\n"
      << "     \"" << (closed ? "closed form" : "quadrature: " + L.non_polynomial) << "\"},\n";
  }
  o << "};\n\n";
  o << "// Per law set (same order as kLaws): the kernels for a region covering the whole period\n"
       "// (mean_<mode>, only B[0] read), of the general and the kappa = 0, chi = 0 variant.\n"
       "struct MeanKernels {\n"
       "  ::gt::RegionFn full[4];\n"
       "  ::gt::RegionFn kappa0_chi0[4];\n"
       "};\n";
  o << "inline constexpr MeanKernels kMeanKernels[] = {\n";
  for (const auto& L : laws) {
    const std::string f = L.name + "::full::", r = L.name + "::kappa0_chi0::";
    if (!has_closed_form(L, C.S)) {
      o << "    {{nullptr, nullptr, nullptr, nullptr}, {nullptr, nullptr, nullptr, nullptr}},  // " << L.name
        << ": quadrature\n";
      continue;
    }
    o << "    {{nullptr, &" << f << "mean_slide_plus, &" << f << "mean_slide_minus, &" << f << "mean_stick},\n"
      << "     {nullptr, &" << r << "mean_slide_plus, &" << r << "mean_slide_minus, &" << r << "mean_stick}},\n";
  }
  o << "};\n\n}  // namespace " << C.ns << "\n";
  return o.str();
}

// generated/compensated.hpp: per law set (kLaws' order) the compensated kernels instantiated
// with double-double, included by runtime/core/compensated.cpp only (the templates cost
// compile time where they are instantiated).
std::string compensated_file(const Context& C, const std::vector<LawSet>& laws) {
  std::ostringstream o;
  o << banner("The compensated (double-double) kernels of every law set, in kLaws' order.", "");
  o << "#include <iterator>\n\n#include \"registry.hpp\"\n#include \"runtime/core/double_double.hpp\"\n";
  o << "\nnamespace " << C.ns << " {\n\n";
  o << "using CompensatedBoundaryFn = void (*)(const ::gt::ContactParams&, const double* q, ::gt::dd::DD* h,\n"
       "                                       ::gt::dd::DD* dh_dq);\n"
       "using CompensatedRegionFn = void (*)(const ::gt::ContactParams&, const double* q, const ::gt::dd::DD* B,\n"
       "                                     ::gt::dd::DD* s, ::gt::dd::DD* ds_dq);\n"
       "struct CompensatedKernels {\n"
       "  CompensatedBoundaryFn boundary;\n"
       "  CompensatedRegionFn full[4];         // indexed by Mode; [0] (no contact) is null\n"
       "  CompensatedRegionFn kappa0_chi0[4];\n"
       "  // A law with a rolling limit (null otherwise): its g functions, and its rolling modes'\n"
       "  // region kernels [roll - 1][mode] (full variant).\n"
       "  CompensatedBoundaryFn rolling_boundary;\n"
       "  CompensatedRegionFn roll[2][4];\n"
       "};\n";
  o << "inline constexpr CompensatedKernels kCompensatedKernels[] = {\n";
  const std::string T = "<::gt::dd::DD>";
  for (const auto& L : laws) {
    const std::string f = L.name + "::full::", r = L.name + "::kappa0_chi0::";
    if (!has_closed_form(L, C.S)) {
      o << "    {nullptr, {nullptr, nullptr, nullptr, nullptr}, {nullptr, nullptr, nullptr, nullptr},\n"
           "     nullptr, {{nullptr, nullptr, nullptr, nullptr}, {nullptr, nullptr, nullptr, nullptr}}},  // "
        << L.name << ": quadrature\n";
      continue;
    }
    o << "    {&" << f << "compensated_boundary_functions" << T << ",\n";
    for (const std::string& v : {f, r})
      o << "     {nullptr, &" << v << "compensated_region_slide_plus" << T << ", &" << v << "compensated_region_slide_minus" << T
        << ",\n      &" << v << "compensated_region_stick" << T << "}" << ",\n";
    if (L.rolling.empty()) {
      o << "     nullptr, {{nullptr, nullptr, nullptr, nullptr}, {nullptr, nullptr, nullptr, nullptr}}},\n";
      continue;
    }
    o << "     &" << f << "compensated_rolling_boundary_functions" << T << ",\n     {";
    for (int k = roll_plus; k <= roll_minus; ++k) {
      o << (k == roll_plus ? "{nullptr" : ",\n      {nullptr");
      for (int m = slide_plus; m <= stick; ++m)
        o << ", &" << f << "compensated_region_" << kModeName[m] << "_" << kRollModeName[k] << T;
      o << "}";
    }
    o << "}},\n";
  }
  o << "};\nstatic_assert(std::size(kCompensatedKernels) == std::size(kLaws));\n\n}  // namespace " << C.ns << "\n";
  return o.str();
}

// Writes only when the content changed, so that regeneration does not force rebuilds.
void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::ostringstream old;
      old << in.rdbuf();
      if (old.str() == text) return;
    }
  }
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

int run(int argc, char** argv) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string out_dir;
  std::vector<std::string> only;
  Context C;
  C.ns = "gt::generated";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--out") out_dir = value();
    else if (a == "--law") only.push_back(value());
    else if (a == "--namespace") C.ns = value();
    else if (a == "--help" || a == "-h") {
      std::cout << "usage: gt_generator --out DIR [--law NAME]... [--namespace NS]\n"
                   "Derives the region kernels of every law set in generator/laws.cpp (or only\n"
                   "the named ones) and writes them under DIR (the project's generated/).\n";
      return 0;
    } else throw std::invalid_argument("unknown argument '" + a + "' (see --help)");
  }
  if (out_dir.empty()) throw std::invalid_argument("--out DIR is required (see --help)");

  std::vector<LawSet> laws;
  for (auto& L : law_sets(C.S))
    if (only.empty() || std::find(only.begin(), only.end(), L.name) != only.end()) laws.push_back(L);
  for (const auto& name : only)
    if (std::none_of(laws.begin(), laws.end(), [&](const LawSet& L) { return L.name == name; }))
      throw std::invalid_argument("unknown law '" + name + "'");

  const fs::path out(out_dir);
  write(out / "basis.hpp", basis_file(C));
  write(out / "psi.hpp", psi_file(C));
  for (const auto& L : laws) {
    if (!has_closed_form(L, C.S)) {  // the quadrature path: pointwise kernels only
      write(out / L.name / "full.hpp", quadrature_law_file(C, L));
      continue;
    }
    write(out / L.name / "full.hpp", law_file(C, L, false));
    write(out / L.name / "kappa0_chi0.hpp", law_file(C, L, true));
  }
  write(out / "registry.hpp", registry_file(C, laws));
  write(out / "compensated.hpp", compensated_file(C, laws));

  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "gt_generator: operation counts per kernel\n" << C.summary.str();
  std::printf("gt_generator: %zu law set(s) written to %s in %.2f s\n", laws.size(), out_dir.c_str(), secs);
  return 0;
}

}  // namespace
}  // namespace gen

int main(int argc, char** argv) {
  try {
    return gen::run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "gt_generator: error: " << e.what() << "\n";
    return 1;
  }
}
