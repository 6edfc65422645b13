#include "gt/params.hpp"
#include "runtime/core/text.hpp"

#include <charconv>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace gt {

using std::numbers::pi;

namespace {
const double kSqrt3 = std::sqrt(3.0);
const auto fmt = format_double;

[[noreturn]] void out_of_range(const std::string& name, double v, const std::string& range,
                               const std::string& what) {
  throw std::invalid_argument("parameter " + name + " = " + fmt(v) + " is out of range: " +
                              what + " must be " + range);
}

}  // namespace

double nu_min() { return 2.0 * kSqrt3 / pi - 1.0; }
double nu_max() { return (36.0 - 4.0 * pi * kSqrt3) / (pi * pi) - 1.0; }

// (3.23) Hinrichsen et al.: N = [36 − 4π√3 − π²(1+ν)] / (6 − π√3)
double coordination_number(double nu) {
  return (36.0 - 4.0 * pi * kSqrt3 - pi * pi * (1.0 + nu)) / (6.0 - pi * kSqrt3);
}
double coordination_number_dnu(double) { return -pi * pi / (6.0 - pi * kSqrt3); }

const char* void_ratio_limit_name(VoidRatioLimit l) {
  switch (l) {
    case VoidRatioLimit::stop: return "stop";
    case VoidRatioLimit::extrapolate: return "extrapolate";
    case VoidRatioLimit::clamp: return "clamp";
  }
  return "?";
}
double nu_lowest(VoidRatioLimit l) { return l == VoidRatioLimit::stop ? nu_min() : 0.0; }
double coordination_number(double nu, VoidRatioLimit l) {
  return l == VoidRatioLimit::clamp && nu < nu_min() ? 6.0 : coordination_number(nu);
}
double coordination_number_dnu(double nu, VoidRatioLimit l) {
  return l == VoidRatioLimit::clamp && nu < nu_min() ? 0.0 : coordination_number_dnu(nu);
}

double ModelParams::f_initial_resolved() const {
  return f_initial ? *f_initial : -g * k_n * R / (2.0 * pi);  // (3.2) as printed
}

std::string FInitialSpec::text() const {
  switch (kind) {
    case Kind::printed: return "printed";
    case Kind::g_kn_R: return "g_kn_R";
    case Kind::value: return format_double(value);
  }
  return "?";
}

std::optional<double> FInitialSpec::resolve(const ModelParams& p) const {
  switch (kind) {
    case Kind::printed: return std::nullopt;  // ModelParams: (3.2) as printed, −g k_n R/(2π)
    case Kind::g_kn_R: return -p.g * p.k_n * p.R;
    case Kind::value: return value;
  }
  return std::nullopt;
}

std::optional<FInitialSpec::Kind> FInitialSpec::reading(std::string_view text) {
  if (text == "printed") return Kind::printed;
  if (text == "g_kn_R") return Kind::g_kn_R;
  return std::nullopt;
}

ContactParams ModelParams::contact() const {
  ContactParams c;
  static_cast<ContactLawParams&>(c) = *this;
  c.f_initial = f_initial_resolved();
  return c;
}

const std::vector<ParamInfo>& param_info() {
  using P = ModelParams;
  // One row per parameter; GT_PARAM_ACCESS: the member's read and write (f_initial below).
#define GT_PARAM_ACCESS(m) [](const P& p) { return p.m; }, [](P& p, double v) { p.m = v; }
  // LAWS.md §2: Hertz–Mindlin takes its stiffnesses from E_p, nu_p and the overlap, not k_n, k_t.
  const std::vector<std::string> not_hertz = {"paper", "cohesive", "rolling_limit"};
  static const std::vector<ParamInfo> t = {
      {"R", "the particle radius [m]", "> 0", [](double v) { return v > 0; }, GT_PARAM_ACCESS(R), {}, false},
      {"k_n", "the normal contact stiffness [N/m]", "> 0", [](double v) { return v > 0; }, GT_PARAM_ACCESS(k_n),
       not_hertz, false},
      {"k_t", "the tangential contact stiffness [N/m]", "> 0", [](double v) { return v > 0; }, GT_PARAM_ACCESS(k_t),
       not_hertz, false},
      {"k_s", "the rolling stiffness of sliding contacts [N m/rad]", ">= 0", [](double v) { return v >= 0; },
       GT_PARAM_ACCESS(k_s), {}, false},
      {"k_ns", "the rolling stiffness of non-sliding contacts [N m/rad]", ">= 0", [](double v) { return v >= 0; },
       GT_PARAM_ACCESS(k_ns), {}, false},
      {"mu", "the friction coefficient", ">= 0", [](double v) { return v >= 0; }, GT_PARAM_ACCESS(mu), {}, false},
      {"g", "the initial confinement (relative overlap)", ">= 0", [](double v) { return v >= 0; }, GT_PARAM_ACCESS(g),
       {}, false},
      {"nu0", "the initial void ratio (where 0 <= N(nu) <= 6 in (3.23))",
       "in [" + fmt(nu_min()) + ", " + fmt(nu_max()) + "]",
       [](double v) { return v >= nu_min() && v <= nu_max(); }, GT_PARAM_ACCESS(nu0), {}, false},
      {"chi", "the degree of contact anisotropy", "in [0, 1)", [](double v) { return v >= 0 && v < 1; },
       GT_PARAM_ACCESS(chi), {}, false},
      {"f_initial", "the initial normal contact force (compression negative) [N]", "<= 0",
       [](double v) { return v <= 0; }, [](const P& p) { return p.f_initial_resolved(); },
       [](P& p, double v) { p.f_initial = v; }, {}, false},
      {"f_c", "the tensile strength of a contact [N]", ">= 0", [](double v) { return v >= 0; }, GT_PARAM_ACCESS(f_c),
       {"cohesive"}, false},
      {"eta_r", "the rolling-moment limit of law rolling_limit (|M| <= eta_r R |f_n|)", ">= 0",
       [](double v) { return v >= 0; }, GT_PARAM_ACCESS(eta_r), {"rolling_limit"}, true},
      {"E_p", "the particle Young's modulus of law hertz_mindlin [Pa]", "> 0", [](double v) { return v > 0; }, GT_PARAM_ACCESS(E_p),
       {"hertz_mindlin"}, true},
      {"nu_p", "the particle Poisson's ratio of law hertz_mindlin", "in [0, 0.5)", [](double v) { return v >= 0 && v < 0.5; },
       GT_PARAM_ACCESS(nu_p), {"hertz_mindlin"}, true},
  };
#undef GT_PARAM_ACCESS
  return t;
}

void ParamInfo::check(double v) const {
  if (!ok(v) || !std::isfinite(v)) out_of_range(name, v, "finite and " + range, what);
}

bool param_used_by(const ParamInfo& p, const std::string& law) {
  return p.laws.empty() || std::find(p.laws.begin(), p.laws.end(), law) != p.laws.end();
}

bool param_listed_under(const ParamInfo& p, const std::string& law) { return !p.law_only || param_used_by(p, law); }

std::vector<std::string> unused_parameters(const std::string& law) {
  std::vector<std::string> u;
  for (const ParamInfo& p : param_info())
    if (param_listed_under(p, law) && !param_used_by(p, law)) u.push_back(p.name);
  return u;
}

const ParamInfo* find_param_info(const std::string& name) {
  for (const auto& p : param_info())
    if (p.name == name) return &p;
  return nullptr;
}

std::string param_default_text(const ParamInfo& p) {
  if (p.name == "f_initial") return "-g k_n R/(2 pi), (3.2) as printed";
  return fmt(p.get(ModelParams{}));
}

void ModelParams::validate() const {
  // Each check: the value, its allowed range and what it is; NaN fails every comparison and
  // ±inf is excluded explicitly, so non-finite values get the same message with the range.
  const auto& table = param_info();
  for (const ParamInfo& p : table) {
    const double v = get(p.name);
    if (p.name == "f_initial" && !f_initial && (!p.ok(v) || !std::isfinite(v)))
      // f_initial from (3.2): say that it was computed, so that the message names its inputs.
      out_of_range(p.name, v, "finite and " + p.range, "the initial normal contact force -g k_n R/(2 pi) of (3.2) [N]");
    p.check(v);
  }
  // A parameter of other laws, set by name or away from its default: refused, since the law
  // would ignore it silently. Laws the table does not name are left to the Model constructor,
  // which refuses them as unknown.
  bool named_law = false;
  for (const ParamInfo& p : table)
    named_law = named_law || std::find(p.laws.begin(), p.laws.end(), law) != p.laws.end();
  const ModelParams d;
  for (size_t i = 0; i < table.size(); ++i) {
    const ParamInfo& p = table[i];
    const bool set = ((named_ >> i) & 1) || p.get(*this) != p.get(d);
    if (named_law && p.law_only && set && !param_used_by(p, law)) {
      std::string laws;
      for (const auto& l : p.laws) laws += (laws.empty() ? "" : ", ") + l;
      throw std::invalid_argument("parameter " + p.name + " = " + fmt(p.get(*this)) + " is not used by law " + law +
                                  ": it is a parameter of law " + laws);
    }
  }
  // LAWS.md §2: the Hertz overlap δ₀ = (|f_initial| / ((4/3) E* √R*))^(2/3) needs compression.
  if (law == "hertz_mindlin" && !(f_initial_resolved() < 0))
    out_of_range("f_initial", f_initial_resolved(), "< 0 under law hertz_mindlin (the initial Hertz overlap needs compression)",
                 "the initial normal contact force [N]");
}

double ModelParams::get(const std::string& name) const {
  if (const ParamInfo* p = find_param_info(name)) return p->get(*this);
  throw std::invalid_argument("parameter '" + name + "' is not numeric" + did_you_mean(name, names()));
}

const std::vector<std::string>& ModelParams::names() {
  static const std::vector<std::string> n = [] {
    std::vector<std::string> v;
    for (const auto& p : param_info()) v.push_back(p.name);
    v.push_back("law");
    return v;
  }();
  return n;
}

namespace {

// The numeric parameter of that name; throws for an unknown one, naming the known ones.
const ParamInfo& known_param(const std::string& name) {
  const ParamInfo* p = find_param_info(name);
  if (p) return *p;
  std::string all;
  for (const auto& n : ModelParams::names()) all += (all.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown parameter '" + name + "' (known: " + all + ")" +
                              did_you_mean(name, ModelParams::names()));
}

}  // namespace

void ModelParams::set(const std::string& name, double value) {
  if (name == "law")
    throw std::invalid_argument("parameter law is text (the name of a generated law set), not the number " +
                                format_double(value));
  const ParamInfo& p = known_param(name);
  p.set(*this, value);
  named_ |= 1ULL << (&p - param_info().data());
}

void ModelParams::set(const std::string& name, const std::string& value) {
  if (name == "law") {
    law = value;
    return;
  }
  (void)known_param(name);  // an unknown name before its value
  double v = 0;
  switch (parse_double(value, v)) {
    case ParseStatus::ok: break;
    case ParseStatus::out_of_range:
      throw std::invalid_argument("parameter " + name + " = " + value + " is out of range: " + double_range_rule(value));
    case ParseStatus::not_a_number:
      throw std::invalid_argument("parameter " + name + ": '" + value + "' is not a number");
  }
  set(name, v);
}

std::vector<std::pair<std::string, std::string>> ModelParams::describe() const {
  std::vector<std::pair<std::string, std::string>> d;
  for (const ParamInfo& p : param_info()) {
    if (!param_listed_under(p, law)) continue;
    d.emplace_back(p.name, fmt(p.get(*this)));
    if (p.name == "f_initial")
      d.emplace_back("f_initial_source", f_initial ? "explicit" : "(3.2) as printed: -g*k_n*R/(2*pi)");
  }
  d.emplace_back("law", law);
  return d;
}

ModelParams params_from_text(const std::vector<std::pair<std::string, std::string>>& pairs) {
  ModelParams p;
  FInitialSpec f;  // printed unless a pair says otherwise
  for (const auto& [name, text] : pairs) {
    if (name == "f_initial") {
      if (const auto k = FInitialSpec::reading(text)) {
        f = {*k, 0.0};
        continue;
      }
      p.set(name, text);  // a number (or ModelParams::set's error)
      f = {FInitialSpec::Kind::value, *p.f_initial};
      continue;
    }
    p.set(name, text);
  }
  p.f_initial = f.resolve(p);
  return p;
}

}  // namespace gt
