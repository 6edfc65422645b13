// What a contact-law set is, for the generator. The sets themselves live in laws.cpp.
#pragma once
#include <string>
#include <vector>

#include "symbols.hpp"

namespace gen {

// The contact mode of a direction. The runtime assigns modes by the fixed rule
//   contact ⇔ h_c < 0;  in contact: slide+ ⇔ h_plus ≥ 0, slide− ⇔ h_minus ≤ 0, else stick,
// so a law set states its boundary functions in that form (MODEL.md §6).
enum Mode { none = 0, slide_plus = 1, slide_minus = 2, stick = 3 };
inline constexpr int kModes = 4;
inline const char* const kModeName[kModes] = {"none", "slide_plus", "slide_minus", "stick"};

// Contact force (normal, tangential) and moment of one mode, as functions of (c, s), q and
// the parameters: polynomials in c and s (a trigonometric polynomial in θ), or, for a law with
// an overlap, polynomials in c, s and rd = √overlap (then no closed form: quadrature path).
struct ContactResponse {
  GiNaC::ex f_n, f_t, M;
};

// A yield condition beyond the tangential one (LAWS.md §1, the rolling limit): in contact,
// roll_plus ⇔ g_plus ≥ 0, roll_minus ⇔ g_minus ≤ 0, else roll_stick. Its pair may depend on the
// tangential mode (k = k_s in sliding, k_ns in non-sliding contacts): pair[m] for m = slide_plus,
// slide_minus, stick; the generator emits each distinct function once.
enum RollMode { roll_stick = 0, roll_plus = 1, roll_minus = 2 };
inline constexpr int kRollModes = 3;
inline const char* const kRollModeName[kRollModes] = {"roll_stick", "roll_plus", "roll_minus"};
struct YieldPair {
  GiNaC::ex plus, minus;
};
struct YieldCondition {
  YieldPair pair[kModes];  // pair[none] unused
  // A parameter expression F with pair[m].plus|_{κ=0} = F h_c and pair[m].minus|_{κ=0} = −F h_c
  // (the generator checks it): where F > 0, at κ = 0 every contact (h_c < 0) roll-sticks, so the
  // runtime skips the condition there and the law's κ = 0 response is that of its roll_stick modes.
  GiNaC::ex kappa0_factor;
};

struct LawSet {
  std::string name;         // selects the law at run time (`--set law=NAME`)
  std::string description;  // one line, copied into the generated banner
  GiNaC::ex du_n, du_t, dw;  // relative motion at the contact (reported pointwise)
  GiNaC::ex h_c, h_plus, h_minus;
  ContactResponse mode[kModes];  // mode[none] is all zero; with `rolling`, the roll_stick modes
  // At most one more yield condition (the runtime's product of modes is tangential × rolling):
  // empty for the laws with one. roll[r][m]: the response of mode m in rolling mode r (r ≥ 1).
  std::vector<YieldCondition> rolling;
  ContactResponse roll[kRollModes][kModes];
  // A law whose responses contain S.rd = √overlap (overlap a polynomial in c, s, > 0 in
  // contact): its integrands are not trigonometric polynomials, so the generator emits the
  // pointwise integrands and their q-derivatives for the runtime's quadrature path instead of
  // region integrals. non_polynomial says what, for the banner.
  GiNaC::ex overlap = 0;
  std::string non_polynomial;
};

// Whether the region integrals of L have closed forms: every response a polynomial in c, s
// (no S.rd); otherwise the quadrature path.
bool has_closed_form(const LawSet& L, const Symbols& S);

// The fabric Φ(θ)/(N/2π) = 1 + χ cos 2θ of (2.4).
GiNaC::ex fabric_shape(const Symbols& S);

// Every law set the project ships, in a fixed order (the order of generation).
std::vector<LawSet> law_sets(const Symbols& S);

}  // namespace gen
