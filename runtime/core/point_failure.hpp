// What made an evaluation fail, in enough detail for Model::evaluate's messages (the material-
// point path reports a Status only; evaluate turns this into its exception).
#pragma once

namespace gt::detail {

struct Failure {
  enum Kind { none, state, void_ratio, boundary, response, tangent, leibniz, roots } kind = none;
  int i = 0, j = 0;   // component: q_i (state), h coefficient i (boundary), s_i, ∂s_i/∂q_j
  double value = 0;   // the offending value (ν for void_ratio)
};

}  // namespace gt::detail
