#include "runtime/methods/evaluate_method.hpp"

#include <stdexcept>

namespace gt {

ref::Params to_reference_params(const ModelParams& p) {
  ref::Params r;
  r.R = p.R;
  r.k_n = p.k_n;
  r.k_t = p.k_t;
  r.k_s = p.k_s;
  r.k_ns = p.k_ns;
  r.mu = p.mu;
  r.chi = p.chi;
  r.f_initial = p.f_initial_resolved();
  r.f_c = p.f_c;
  r.eta_r = p.eta_r;
  r.nu0 = p.nu0;
  r.E_p = p.E_p;
  r.nu_p = p.nu_p;
  if (p.law == "paper") r.law = ref::Law::paper;
  else if (p.law == "cohesive") r.law = ref::Law::cohesive;
  else if (p.law == "rolling_limit") r.law = ref::Law::rolling_limit;
  else if (p.law == "hertz_mindlin") r.law = ref::Law::hertz_mindlin;
  else
    throw std::invalid_argument("law = '" + p.law +
                                "' has no multiprecision reference (known: paper, cohesive, rolling_limit, hertz_mindlin)");
  return r;
}

MethodResult evaluate_method(const Model& model, const State& q, const MethodSpec& spec, bool with_tangent) {
  if (spec.method != Method::multiprecision) return evaluate_quadrature(model, q, spec, with_tangent);
  const ref::Params rp = to_reference_params(model.params());
  MethodResult out;
  out.s = ref::response(rp, q, ref::Precision::digits50);
  out.nu = ref::void_ratio(rp, q);
  if (with_tangent) {
    const auto J = ref::tangent(rp, q);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) out.J[i][j] = J[i][j];
  }
  return out;
}

}  // namespace gt
