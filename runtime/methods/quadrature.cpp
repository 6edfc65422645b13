// The quadrature methods of quadrature.hpp: the same pointwise law, integrated numerically.
#include "runtime/methods/quadrature.hpp"

#include "runtime/core/model_internals.hpp"
#include "runtime/core/text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <ostream>
#include <stdexcept>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>

namespace gt {

namespace {

using std::numbers::pi;

// The six integrands as one value for Boost's vector-capable rules. The couple-stress rows are
// carried divided by R so that every component has the units of stress: the rules' error and
// L1 estimates (through abs(), the max norm) then weigh σ and μ/R alike.
struct Vec6 {
  double v[6] = {0, 0, 0, 0, 0, 0};
  Vec6() = default;
  Vec6(int zero) { (void)zero; }  // tanh–sinh starts its sums from `result_type sum = 0`
  Vec6& operator+=(const Vec6& o) {
    for (int i = 0; i < 6; ++i) v[i] += o.v[i];
    return *this;
  }
};
Vec6 operator+(Vec6 a, const Vec6& b) { return a += b; }
Vec6 operator-(Vec6 a, const Vec6& b) {
  for (int i = 0; i < 6; ++i) a.v[i] -= b.v[i];
  return a;
}
Vec6 operator-(Vec6 a) {
  for (double& x : a.v) x = -x;
  return a;
}
std::ostream& operator<<(std::ostream& o, const Vec6& a) {  // Boost's error messages print values
  for (int i = 0; i < 6; ++i) o << (i ? " " : "") << a.v[i];
  return o;
}
Vec6 operator*(double c, Vec6 a) {
  for (double& x : a.v) x *= c;
  return a;
}
Vec6 operator*(const Vec6& a, double c) { return c * a; }
double abs(const Vec6& a) {
  double m = 0;
  for (double x : a.v) m = std::max(m, std::abs(x));
  return m;
}

// s by quadrature of each contact region (gauss-kronrod, tanh-sinh) or by a fixed direction
// sum over the circle (fixed).
Response integrate(const Model& model, const State& q, const MethodSpec& spec, MethodResult& out) {
  const Pointwise pw = ModelInternals::pointwise(model, q);
  out.nu = pw.nu();
  const double R = model.params().R;
  Response s{};
  if (spec.method == Method::fixed) {
    // Midpoint rule on N equal sectors; the mode of each direction by the rule of MODEL.md §6.
    const double d = 2.0 * pi / spec.n;
    double w[6];
    for (int k = 0; k < spec.n; ++k) {
      pw.integrand((k + 0.5) * d, w);
      for (int i = 0; i < 6; ++i) s[i] += d * w[i];
    }
    out.integrand_calls += spec.n;
    return s;
  }
  // Nodes are built once per thread (the rule extends its tables lazily, so it is not shared).
  static thread_local boost::math::quadrature::tanh_sinh<double> tanh_sinh_rule;
  double err_total = 0, l1_total = 0;
  for (const Region& r : model.regions(q)) {
    if (r.mode == Mode::none) continue;
    auto f = [&](double theta) {
      Vec6 w;
      pw.integrand(theta, r.mode, w.v, r.roll);
      w.v[4] /= R;
      w.v[5] /= R;
      ++out.integrand_calls;
      return w;
    };
    double err = 0, l1 = 0;
    Vec6 I;
    if (spec.method == Method::gauss_kronrod)
      I = boost::math::quadrature::gauss_kronrod<double, 15>::integrate(f, r.from, r.to, 15, spec.tol, &err, &l1);
    else
      I = tanh_sinh_rule.integrate(f, r.from, r.to, spec.tol, &err, &l1);
    err_total += err;
    l1_total += l1;
    for (int i = 0; i < 6; ++i) s[i] += I.v[i];
  }
  s[4] *= R;
  s[5] *= R;
  const double rel = l1_total > 0 ? err_total / l1_total : 0.0;
  out.error_estimate = std::max(out.error_estimate, rel);
  if (!(rel <= 10 * spec.tol)) out.converged = false;  // Boost's estimates are conservative
  return s;
}

// Central-difference step: kFdRelStep of the state's strain scale (ε and Rκ), at least
// kFdRelStep · 1e-4. Truncation error ~ (h/scale)² ≈ 1e-12, the rule's noise ~ tol · scale / h.
constexpr double kFdRelStep = 1e-6;

}  // namespace

MethodSpec MethodSpec::parse(const std::string& text) {
  const auto colon = text.find(':');
  const std::string head = text.substr(0, colon);
  const bool has_arg = colon != std::string::npos;
  const std::string arg = has_arg ? text.substr(colon + 1) : "";
  const std::string forms =
      "closed-form | closed-form-general | gauss-kronrod[:TOL] | tanh-sinh[:TOL] | fixed[:N] | multiprecision";
  auto number = [&](double lo, double hi) {
    double v = NAN;
    if (parse_double(arg, v) != ParseStatus::ok || !(v >= lo && v <= hi))
      throw std::invalid_argument("--method " + text + ": '" + arg + "' must be a number in [" + format_double(lo) +
                                  ", " + format_double(hi) + "]");
    return v;
  };
  MethodSpec m;
  if (head == "closed-form" || head == "closed-form-general" || head == "multiprecision") {
    if (has_arg) throw std::invalid_argument("--method " + text + ": " + head + " takes no ':' argument");
    m.method = head == "multiprecision" ? Method::multiprecision : Method::closed_form;
    m.allow_reduced = head != "closed-form-general";
  } else if (head == "gauss-kronrod" || head == "tanh-sinh") {
    m.method = head == "gauss-kronrod" ? Method::gauss_kronrod : Method::tanh_sinh;
    if (has_arg) m.tol = number(1e-16, 0.1);
  } else if (head == "fixed") {
    m.method = Method::fixed;
    if (has_arg) {
      const double n = number(4, 1e7);
      if (n != std::floor(n)) throw std::invalid_argument("--method " + text + ": N = '" + arg + "' must be an integer");
      m.n = static_cast<int>(n);
    }
  } else {
    throw std::invalid_argument("--method '" + text + "' is unknown; allowed: " + forms);
  }
  return m;
}

std::string MethodSpec::name() const {
  switch (method) {
    case Method::closed_form: return allow_reduced ? "closed-form" : "closed-form-general";
    case Method::gauss_kronrod: return "gauss-kronrod:" + format_double(tol);
    case Method::tanh_sinh: return "tanh-sinh:" + format_double(tol);
    case Method::fixed: return "fixed:" + std::to_string(n);
    case Method::multiprecision: return "multiprecision";
  }
  return "?";
}

const char* MethodSpec::tangent_source() const {
  switch (method) {
    case Method::closed_form: return "generated closed form with Leibniz terms";
    case Method::multiprecision: return "50-digit central differences of the 50-digit response";
    default: return "central differences of this method's s (step 1e-6 of the strain scale)";
  }
}

MethodResult evaluate_quadrature(const Model& model, const State& q, const MethodSpec& spec, bool with_tangent) {
  MethodResult out;
  if (spec.method == Method::multiprecision)
    throw std::invalid_argument("evaluate_quadrature: multiprecision is evaluated by runtime/methods");
  if (spec.method == Method::closed_form) {
    const Evaluation ev = model.evaluate(q, with_tangent, spec.allow_reduced);
    out.s = ev.s;
    out.J = ev.J;
    out.nu = ev.nu;
    return out;
  }
  out.s = integrate(model, q, spec, out);
  if (!with_tangent) return out;
  const double R = model.params().R;
  double scale = 1e-4;
  for (int j = 0; j < 6; ++j) scale = std::max(scale, std::abs(q[j]) * (j >= 4 ? R : 1.0));
  for (int j = 0; j < 6; ++j) {
    const double h = kFdRelStep * scale / (j >= 4 ? R : 1.0);
    State qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    MethodResult scratch;
    const Response sp = integrate(model, qp, spec, scratch);
    const Response sm = integrate(model, qm, spec, scratch);
    out.integrand_calls += scratch.integrand_calls;
    for (int i = 0; i < 6; ++i) out.J[i][j] = (sp[i] - sm[i]) / (qp[j] - qm[j]);
  }
  return out;
}

}  // namespace gt
