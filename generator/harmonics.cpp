#include "harmonics.hpp"

#include <stdexcept>

using namespace GiNaC;

namespace gen {

Harmonics to_harmonics(const ex& e, const Symbols& S, int max_degree) {
  const symbol z("z");
  const ex ez = expand(e.subs(lst{S.c == (z + 1 / z) / 2, S.s == (z - 1 / z) / (2 * I)}));
  if (ez.degree(z) > max_degree || ez.ldegree(z) < -max_degree)
    throw std::runtime_error("to_harmonics: degree above " + std::to_string(max_degree));
  Harmonics H;
  H.a.assign(max_degree + 1, 0);
  H.b.assign(max_degree + 1, 0);
  H.a[0] = ez.coeff(z, 0);
  for (int k = 1; k <= max_degree; ++k) {
    const ex cp = ez.coeff(z, k), cm = ez.coeff(z, -k);
    // z^k + z^-k = 2 cos kθ,  z^k − z^-k = 2i sin kθ
    H.a[k] = expand(cp + cm);
    H.b[k] = expand(I * (cp - cm));
  }
  for (int k = 0; k <= max_degree; ++k) {
    if (!expand(H.a[k].imag_part()).is_zero() || !expand(H.b[k].imag_part()).is_zero())
      throw std::runtime_error("to_harmonics: complex coefficient (is the input real?)");
    H.a[k] = expand(H.a[k].real_part());
    H.b[k] = expand(H.b[k].real_part());
  }
  return H;
}

}  // namespace gen
