// Every evaluation method of runtime/methods/quadrature.hpp behind one call, including the 50-digit
// multiprecision reference of verification/ (this small library is the only runtime code that
// links the reference; the reference itself includes nothing of runtime/ or generated/).
#pragma once
#include "runtime/methods/quadrature.hpp"
#include "gt_reference.hpp"  // gt_reference's own include directory (verification/include)

namespace gt {

// The reference's parameters for a model's (f_initial resolved, law by name).
ref::Params to_reference_params(const ModelParams& p);

// s (and J when asked) at q by the method of `spec`. Multiprecision: s by the 50-digit
// reference, J by its 50-digit central differences. Same exceptions as Model::evaluate.
MethodResult evaluate_method(const Model& model, const State& q, const MethodSpec& spec, bool with_tangent);

}  // namespace gt
