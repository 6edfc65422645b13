// The Model: construction, evaluate() over the material-point path (point.cpp) with its
// messages, and the pieces a quadrature needs (regions, pointwise integrand, contact).
#include "runtime/core/model_internals.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <stdexcept>
#include <string>

#include "generated/registry.hpp"
#include "runtime/core/regions.hpp"
#include "runtime/core/text.hpp"

namespace gt {

using std::numbers::pi;

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::none: return "none";
    case Mode::slide_plus: return "slide+";
    case Mode::slide_minus: return "slide-";
    case Mode::stick: return "stick";
  }
  return "?";
}

double block_scale(const Tangent& J, double R) {
  double c = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double scaled = std::abs(J[i][j]) / ((i >= 4 ? R : 1.0) * (j >= 4 ? R : 1.0));
      c = std::max(c, scaled);
    }
  return c;
}

const LawKernels& find_law(const std::string& name) {
  for (const auto& L : generated::kLaws)
    if (name == L.name) return L;
  std::string known;
  for (const auto& L : generated::kLaws) known += (known.empty() ? "" : ", ") + std::string(L.name);
  throw std::invalid_argument("parameter law = '" + name + "' is unknown (known: " + known + ")");
}

Model::Model(ModelParams p) : p_(std::move(p)) {
  p_.validate();  // before the law's name, as its message names the parameter
  cp_ = p_.contact();
  law_ = &find_law(p_.law);
}

Model::Model(ModelParams p, const LawHandle& law) : p_(std::move(p)) {
  p_.validate();
  cp_ = p_.contact();
  law_ = &law;
}

namespace {

using namespace core;

const char* const kQ[6] = {"e11", "e12", "e21", "e22", "k1", "k2"};
const char* const kS[6] = {"s11", "s12", "s21", "s22", "m1", "m2"};

// Absurd but valid inputs (R = 5e-324, a shear strain of 1e303, ...) overflow
// double: refuse them by name rather than return inf or NaN, or modes decided on inf.
// "e11 = ..., e12 = ..., ..., k2 = ..." for messages.
std::string state_text(const State& q) {
  std::string at;
  for (int i = 0; i < 6; ++i) at += (i ? ", " : "") + std::string(kQ[i]) + " = " + format_double(q[i]);
  return at;
}

[[noreturn]] void overflows(const std::string& what, double v, const State& q, const ModelParams& p) {
  const std::string at = state_text(q);
  std::string with;
  for (const auto& [k, x] : p.describe())
    if (k != "f_initial_source") with += (with.empty() ? "" : ", ") + k + " = " + x;
  throw std::invalid_argument(what + " = " + format_double(v) + " is not finite in double: the state (" + at +
                              ") with the parameters (" + with + ") is out of the range of double arithmetic");
}

const char* const kH[3] = {"h_c", "h_+", "h_-"};

[[noreturn]] void non_finite_state(int i, double v) {
  throw std::invalid_argument(std::string("state ") + kQ[i] + " = " + format_double(v) + " is not finite");
}

[[noreturn]] void void_ratio_outside(double nu, VoidRatioLimit l) {
  if (l == VoidRatioLimit::stop)
    throw std::domain_error("state void ratio nu = " + format_double(nu) + " (3.25) is outside [" +
                            format_double(nu_min()) + ", " + format_double(nu_max()) +
                            "], the range of (3.23) where 0 <= N <= 6");
  throw std::domain_error("state void ratio nu = " + format_double(nu) + " (3.25) is outside [0, " +
                          format_double(nu_max()) + "] (void_ratio_limit = " + void_ratio_limit_name(l) +
                          ": N = 0 at " + format_double(nu_max()) + " stays a limit)");
}

// The exception evaluate() throws for a failed evaluation.
[[noreturn]] void explain(const detail::Failure& why, const State& q, const ModelParams& p) {
  using F = detail::Failure;
  switch (why.kind) {
    case F::state: non_finite_state(why.i, why.value);
    case F::void_ratio: void_ratio_outside(why.value, p.void_ratio_limit);
    case F::boundary:
      overflows(std::string("boundary function ") + kH[why.i / 5] + " coefficient " + std::to_string(why.i % 5),
                why.value, q, p);
    case F::response: overflows(std::string("response ") + kS[why.i], why.value, q, p);
    case F::tangent: overflows("tangent d" + std::string(kS[why.i]) + "/d" + kQ[why.j], why.value, q, p);
    case F::leibniz: overflows("Leibniz part of d" + std::string(kS[why.i]) + "/d" + kQ[why.j], why.value, q, p);
    case F::roots:
    case F::none: break;
  }
  throw std::runtime_error(std::string("the roots of boundary function ") + kH[why.i % 3] + " at the state (" +
                           state_text(q) + ") exceed the root finder's bounded list of split points");
}

// The boundary functions' coefficients must be finite for the root finder and the mode rule
// (the message is evaluate()'s for the same failure).
void check_boundary(const double* h, const State& q, const ModelParams& p) {
  for (int k = 0; k < 15; ++k)
    if (!std::isfinite(h[k])) explain(detail::Failure{detail::Failure::boundary, k, 0, h[k]}, q, p);
}

}  // namespace

double Model::checked_void_ratio(const State& q) const {
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(q[i])) non_finite_state(i, q[i]);
  // (3.25) void ratio, valid where (3.23) gives 0 <= N <= 6.
  const double nu = void_ratio(p_.nu0, q[0], q[3]);
  if (!void_ratio_allowed(nu, p_.void_ratio_limit)) void_ratio_outside(nu, p_.void_ratio_limit);
  return nu;
}

std::vector<Region> Model::regions(const State& q) const {
  checked_void_ratio(q);
  double h[15];
  law_->boundary(cp_, q.data(), h, nullptr);  // values only
  check_boundary(h, q, p_);
  const BoundaryData B{h, nullptr};
  double cuts[kMaxCuts];
  const int nc = cold_cuts(B, kTwoPi, cuts);
  RegionList list;
  find_regions(B, kTwoPi, cuts, nc, list);
  return std::vector<Region>(list.r, list.r + list.n);
}

Pointwise ModelInternals::pointwise(const Model& m, const State& q) {
  Pointwise w;
  w.nu_ = m.checked_void_ratio(q);
  w.law_ = &m.law();
  w.cp_ = m.contact_params();
  w.q_ = q;
  w.law_->boundary(w.cp_, q.data(), w.h_, nullptr);  // the mode rule needs values only
  check_boundary(w.h_, q, m.params());
  // the prefactor of (3.17)–(3.18): 1/(πR(1+ν)) · N/(2π)
  w.P_ = coordination_number(w.nu_, m.params().void_ratio_limit) / (2.0 * pi * pi * m.params().R * (1.0 + w.nu_));
  return w;
}

Mode Pointwise::mode(double theta) const { return mode_at(BoundaryData{h_, nullptr}, theta); }

void Pointwise::integrand(double theta, Mode m, double* w) const {
  if (m == Mode::none) {
    for (int i = 0; i < 6; ++i) w[i] = 0.0;
    return;
  }
  law_->integrand[static_cast<int>(m)](cp_, q_.data(), std::cos(theta), std::sin(theta), w);
  for (int i = 0; i < 6; ++i) w[i] *= P_;
}

void Pointwise::integrand(double theta, double* w) const { integrand(theta, mode(theta), w); }

Contact Model::contact(const State& q, double theta) const {
  checked_void_ratio(q);  // the same checks as evaluate: finite q, ν in the range of (3.23)
  double h[15];
  law_->boundary(cp_, q.data(), h, nullptr);  // values only
  check_boundary(h, q, p_);
  Contact c;
  c.mode = mode_at(BoundaryData{h, nullptr}, theta);
  // Δu and Δω do not depend on the mode: take them from any mode's kernel.
  const Mode m = c.mode == Mode::none ? Mode::stick : c.mode;
  double out[6];
  law_->contact[static_cast<int>(m)](cp_, q.data(), theta, out);
  c.du_n = out[0], c.du_t = out[1], c.dw = out[2];
  if (c.mode != Mode::none) c.f_n = out[3], c.f_t = out[4], c.M = out[5];
  return c;
}

Evaluation Model::evaluate(const State& q, bool with_tangent, bool allow_reduced) const {
  Evaluation ev;
  Region full[2 * kMaxCuts];
  RegionBuffer rb{full, 2 * kMaxCuts, 0};
  PointInfo info;
  detail::Failure why;
  double J[36], Jl[36];
  const Status st = ModelInternals::evaluate(*this, q.data(), ev.s.data(), with_tangent ? J : nullptr, with_tangent ? Jl : nullptr,
                                            &rb, &info, nullptr, allow_reduced, &why);
  if (st != Status::ok) explain(why, q, p_);
  if (with_tangent)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) ev.J[i][j] = J[6 * i + j], ev.J_leibniz[i][j] = Jl[6 * i + j];
  ev.nu = info.nu;
  ev.reduced_kernel = info.reduced_kernel;
  ev.regions.assign(full, full + rb.count);
  return ev;
}

}  // namespace gt
