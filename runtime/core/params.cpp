#include "gt/params.hpp"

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

std::string format_double(double v) {
  char b[40];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

namespace {
const double kSqrt3 = std::sqrt(3.0);
const auto fmt = format_double;

[[noreturn]] void out_of_range(const std::string& name, double v, const std::string& range,
                               const std::string& what) {
  throw std::invalid_argument("parameter " + name + " = " + fmt(v) + " is out of range: " +
                              what + " must be " + range);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions).
size_t edit_distance(const std::string& a, const std::string& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<size_t>> d(n + 1, std::vector<size_t>(m + 1, 0));
  for (size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}
}  // namespace

std::string closest_name(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string w = lower(word);
  const size_t limit = w.size() <= 4 ? 1 : w.size() <= 8 ? 2 : 3;
  auto common_prefix = [&](const std::string& c) {
    size_t i = 0;
    while (i < w.size() && i < c.size() && w[i] == c[i]) ++i;
    return i;
  };
  auto subsequence = [&](const std::string& c) {  // every character of w, in order, in c
    size_t i = 0;
    for (char ch : c)
      if (i < w.size() && ch == w[i]) ++i;
    return i == w.size();
  };
  std::string best;
  size_t best_d = limit + 1, best_p = 0;
  bool best_s = false;
  for (const auto& c : candidates) {
    const std::string lc = lower(c);
    const size_t d = edit_distance(w, lc), p = common_prefix(lc);
    const bool sub = subsequence(lc);
    if (!(d == 0 || d < w.size())) continue;
    if (d < best_d || (d == best_d && (sub > best_s || (sub == best_s && p > best_p)))) {
      best = c;
      best_d = d;
      best_p = p;
      best_s = sub;
    }
  }
  return best;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates, char quote) {
  const std::string c = closest_name(word, candidates);
  return c.empty() ? "" : "; did you mean " + std::string(1, quote) + c + std::string(1, quote) + "?";
}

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
  return ContactParams{R, k_n, k_t, k_s, k_ns, mu, chi, f_initial_resolved(), f_c};
}

const std::vector<ParamInfo>& param_info() {
  using P = ModelParams;
  // One row per parameter; GT_PARAM_ACCESS: the member's read and write (f_initial below).
#define GT_PARAM_ACCESS(m) [](const P& p) { return p.m; }, [](P& p, double v) { p.m = v; }
  static const std::vector<ParamInfo> t = {
      {"R", "the particle radius [m]", "> 0", [](double v) { return v > 0; }, GT_PARAM_ACCESS(R)},
      {"k_n", "the normal contact stiffness [N/m]", "> 0", [](double v) { return v > 0; }, GT_PARAM_ACCESS(k_n)},
      {"k_t", "the tangential contact stiffness [N/m]", "> 0", [](double v) { return v > 0; }, GT_PARAM_ACCESS(k_t)},
      {"k_s", "the rolling stiffness of sliding contacts [N m/rad]", ">= 0", [](double v) { return v >= 0; },
       GT_PARAM_ACCESS(k_s)},
      {"k_ns", "the rolling stiffness of non-sliding contacts [N m/rad]", ">= 0", [](double v) { return v >= 0; },
       GT_PARAM_ACCESS(k_ns)},
      {"mu", "the friction coefficient", ">= 0", [](double v) { return v >= 0; }, GT_PARAM_ACCESS(mu)},
      {"g", "the initial confinement (relative overlap)", ">= 0", [](double v) { return v >= 0; }, GT_PARAM_ACCESS(g)},
      {"nu0", "the initial void ratio (where 0 <= N(nu) <= 6 in (3.23))",
       "in [" + fmt(nu_min()) + ", " + fmt(nu_max()) + "]",
       [](double v) { return v >= nu_min() && v <= nu_max(); }, GT_PARAM_ACCESS(nu0)},
      {"chi", "the degree of contact anisotropy", "in [0, 1)", [](double v) { return v >= 0 && v < 1; },
       GT_PARAM_ACCESS(chi)},
      {"f_initial", "the initial normal contact force (compression negative) [N]", "<= 0",
       [](double v) { return v <= 0; }, [](const P& p) { return p.f_initial_resolved(); },
       [](P& p, double v) { p.f_initial = v; }},
      {"f_c", "the tensile strength of a contact [N]", ">= 0", [](double v) { return v >= 0; }, GT_PARAM_ACCESS(f_c)},
  };
#undef GT_PARAM_ACCESS
  return t;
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
  for (const ParamInfo& p : param_info()) {
    const double v = get(p.name);
    if (p.ok(v) && std::isfinite(v)) continue;
    // f_initial from (3.2): say that it was computed, so that the message names its inputs.
    const std::string what = p.name == "f_initial" && !f_initial
                                 ? "the initial normal contact force -g k_n R/(2 pi) of (3.2) [N]"
                                 : p.what;
    out_of_range(p.name, v, "finite and " + p.range, what);
  }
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

ParseStatus parse_double(const std::string& text, double& v) {
  const char* b = text.data();
  const char* e = b + text.size();
  if (e - b > 1 && *b == '+' && b[1] != '-' && b[1] != '+') ++b;  // "+1e-3" (from_chars takes no '+')
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range && ptr == e) return ParseStatus::out_of_range;
  return ec == std::errc() && ptr == e && b != e ? ParseStatus::ok : ParseStatus::not_a_number;
}

std::string double_range_rule(const std::string& text) {
  const bool overflow = std::abs(std::strtod(text.c_str(), nullptr)) > 1.0;  // else underflow to 0
  return "a double must be " +
         (overflow ? "at most " + format_double(std::numeric_limits<double>::max())
                   : "0 or at least " + format_double(std::numeric_limits<double>::denorm_min())) +
         " in magnitude";
}

void ModelParams::set(const std::string& name, const std::string& value) {
  if (name == "law") {
    law = value;
    return;
  }
  const ParamInfo* p = find_param_info(name);
  if (!p) {
    std::string all;
    for (const auto& n : names()) all += (all.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown parameter '" + name + "' (known: " + all + ")" +
                                did_you_mean(name, names()));
  }
  double v = 0;
  switch (parse_double(value, v)) {
    case ParseStatus::ok: break;
    case ParseStatus::out_of_range:
      throw std::invalid_argument("parameter " + name + " = " + value + " is out of range: " + double_range_rule(value));
    case ParseStatus::not_a_number:
      throw std::invalid_argument("parameter " + name + ": '" + value + "' is not a number");
  }
  p->set(*this, v);
}

std::vector<std::pair<std::string, std::string>> ModelParams::describe() const {
  std::vector<std::pair<std::string, std::string>> d;
  for (const ParamInfo& p : param_info()) {
    d.emplace_back(p.name, fmt(p.get(*this)));
    if (p.name == "f_initial")
      d.emplace_back("f_initial_source", f_initial ? "explicit" : "(3.2) as printed: -g*k_n*R/(2*pi)");
  }
  d.emplace_back("law", law);
  return d;
}

}  // namespace gt
