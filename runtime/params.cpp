#include "runtime/params.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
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
}  // namespace

double nu_min() { return 2.0 * kSqrt3 / pi - 1.0; }
double nu_max() { return (36.0 - 4.0 * pi * kSqrt3) / (pi * pi) - 1.0; }

// (3.23) Hinrichsen et al.: N = [36 − 4π√3 − π²(1+ν)] / (6 − π√3)
double coordination_number(double nu) {
  return (36.0 - 4.0 * pi * kSqrt3 - pi * pi * (1.0 + nu)) / (6.0 - pi * kSqrt3);
}
double coordination_number_dnu(double) { return -pi * pi / (6.0 - pi * kSqrt3); }

double ModelParams::f_initial_resolved() const {
  return f_initial ? *f_initial : -g * k_n * R / (2.0 * pi);  // (3.2) as printed
}

ContactParams ModelParams::contact() const {
  return ContactParams{R, k_n, k_t, k_s, k_ns, mu, chi, f_initial_resolved(), f_c};
}

void ModelParams::validate() const {
  // Each check: the value, its allowed range and what it is; NaN fails every comparison and
  // ±inf is excluded explicitly, so non-finite values get the same message with the range.
  auto check = [](const char* name, double v, bool ok, const std::string& range, const char* what) {
    if (!(ok && std::isfinite(v))) out_of_range(name, v, "finite and " + range, what);
  };
  check("R", R, R > 0, "> 0", "the particle radius [m]");
  check("k_n", k_n, k_n > 0, "> 0", "the normal contact stiffness [N/m]");
  check("k_t", k_t, k_t > 0, "> 0", "the tangential contact stiffness [N/m]");
  check("k_s", k_s, k_s >= 0, ">= 0", "the rolling stiffness of sliding contacts [N m/rad]");
  check("k_ns", k_ns, k_ns >= 0, ">= 0", "the rolling stiffness of non-sliding contacts [N m/rad]");
  check("mu", mu, mu >= 0, ">= 0", "the friction coefficient");
  check("g", g, g >= 0, ">= 0", "the initial confinement (relative overlap)");
  check("chi", chi, chi >= 0 && chi < 1, "in [0, 1)", "the degree of contact anisotropy");
  check("nu0", nu0, nu0 >= nu_min() && nu0 <= nu_max(), "in [" + fmt(nu_min()) + ", " + fmt(nu_max()) + "]",
        "the initial void ratio (where 0 <= N(nu) <= 6 in (3.23))");
  const double f0 = f_initial_resolved();
  check("f_initial", f0, f0 <= 0, "<= 0",
        f_initial ? "the initial normal contact force (compression negative) [N]"
                  : "the initial normal contact force -g k_n R/(2 pi) of (3.2) [N]");
  check("f_c", f_c, f_c >= 0, ">= 0", "the tensile strength of a contact [N]");
}

const std::vector<std::string>& ModelParams::names() {
  static const std::vector<std::string> n = {"R",  "k_n", "k_t", "k_s",       "k_ns", "mu",
                                             "g",  "nu0", "chi", "f_initial", "f_c",  "law"};
  return n;
}

void ModelParams::set(const std::string& name, const std::string& value) {
  if (name == "law") {
    law = value;
    return;
  }
  double v = 0;
  const char* b = value.data();
  const char* e = b + value.size();
  auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || ptr != e)
    throw std::invalid_argument("parameter " + name + ": '" + value + "' is not a number");
  if (name == "R") R = v;
  else if (name == "k_n") k_n = v;
  else if (name == "k_t") k_t = v;
  else if (name == "k_s") k_s = v;
  else if (name == "k_ns") k_ns = v;
  else if (name == "mu") mu = v;
  else if (name == "g") g = v;
  else if (name == "nu0") nu0 = v;
  else if (name == "chi") chi = v;
  else if (name == "f_initial") f_initial = v;
  else if (name == "f_c") f_c = v;
  else {
    std::string all;
    for (const auto& n : names()) all += (all.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown parameter '" + name + "' (known: " + all + ")");
  }
}

std::vector<std::pair<std::string, std::string>> ModelParams::describe() const {
  return {{"R", fmt(R)},
          {"k_n", fmt(k_n)},
          {"k_t", fmt(k_t)},
          {"k_s", fmt(k_s)},
          {"k_ns", fmt(k_ns)},
          {"mu", fmt(mu)},
          {"g", fmt(g)},
          {"nu0", fmt(nu0)},
          {"chi", fmt(chi)},
          {"f_initial", fmt(f_initial_resolved())},
          {"f_initial_source", f_initial ? "explicit" : "(3.2) as printed: -g*k_n*R/(2*pi)"},
          {"f_c", fmt(f_c)},
          {"law", law}};
}

}  // namespace gt
