// The symbols the generator works with: the direction (c, s) = (cos θ, sin θ), the state q
// and the contact parameters. Names are those of MODEL.md §2; they are also the names the
// emitted C++ uses for its inputs.
#pragma once
#include <ginac/ginac.h>

#include <array>
#include <string>
#include <vector>

namespace gen {

struct Symbols {
  GiNaC::realsymbol c{"c"}, s{"s"};  // cos θ, sin θ of the contact direction n
  // q = (ε11, ε12, ε21, ε22, κ1, κ2)
  GiNaC::realsymbol e11{"e11"}, e12{"e12"}, e21{"e21"}, e22{"e22"}, k1{"k1"}, k2{"k2"};
  // contact parameters (gt/contact_params.hpp)
  GiNaC::realsymbol R{"R"}, k_n{"k_n"}, k_t{"k_t"}, k_s{"k_s"}, k_ns{"k_ns"}, mu{"mu"},
      chi{"chi"}, f_initial{"f_initial"}, f_c{"f_c"}, E_p{"E_p"}, nu_p{"nu_p"};
  // Declared after the others: GiNaC orders symbols by creation, so the earlier laws' output
  // does not change.
  GiNaC::realsymbol eta_r{"eta_r"};
  // Constants derived from the parameters (law hertz_mindlin, LAWS.md §2), each defined in the
  // emitted C++ from the fields of ContactParams (main.cpp's inputs).
  GiNaC::realsymbol E_star{"E_star"}, G_star{"G_star"}, sqrt_R_star{"sqrt_R_star"}, delta0{"delta0"};
  // A pointwise value that is not a polynomial in c, s: rd = √δ, the square root of the overlap
  // of a law's LawSet::overlap, computed at each direction before the integrands.
  GiNaC::realsymbol rd{"rd"}, ird{"ird"};  // ird = 1/rd

  std::array<GiNaC::ex, 6> q() const { return {e11, e12, e21, e22, k1, k2}; }
  std::vector<GiNaC::realsymbol> params() const {
    return {R, k_n, k_t, k_s, k_ns, mu, chi, f_initial, f_c, eta_r, E_p, nu_p};
  }
};

}  // namespace gen
