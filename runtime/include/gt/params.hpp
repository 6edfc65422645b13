// Model parameters (MODEL.md §2) with validation, and the coordination number (3.23).
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gt/contact_params.hpp"

namespace gt {

// Valid void-ratio range: 0 <= N(ν) <= 6 (MODEL.md §3).
double nu_min();  // 2√3/π − 1 ≈ 0.1027 (N = 6)
double nu_max();  // (36 − 4π√3)/π² − 1 ≈ 0.44225 (N = 0; MODEL.md §3 prints ≈ 0.4417)

// The void ratio (3.25) at strain (ε11, ε22) from ν0: ν0 + (1 + ν0)(ε11 + ε22). The one place
// the formula is written; dν/dε11 = dν/dε22 = 1 + ν0.
inline double void_ratio(double nu0, double eps11, double eps22) { return nu0 + (1.0 + nu0) * (eps11 + eps22); }

// N(ν), Hinrichsen et al. (3.23), and dN/dν.
double coordination_number(double nu);
double coordination_number_dnu(double nu);

// What the model does where the void ratio leaves the range of (3.23) (SHEARBAND.md §6):
//   stop:        ν must lie in [nu_min(), nu_max()] (0 <= N <= 6); outside, no evaluation
//   extrapolate: ν in [0, nu_max()]: the linear N(ν) of (3.23) continued past N = 6 (dense side)
//   clamp:       ν in [0, nu_max()]: N = 6 (dN/dν = 0) for ν < nu_min()
// The loose side N = 0 (ν > nu_max()) stays a limit in every case; ν < 0 is no void ratio.
enum class VoidRatioLimit { stop, extrapolate, clamp };
const char* void_ratio_limit_name(VoidRatioLimit l);  // "stop" | "extrapolate" | "clamp"
double nu_lowest(VoidRatioLimit l);                   // nu_min() for stop, else 0
inline bool void_ratio_allowed(double nu, VoidRatioLimit l) { return nu >= nu_lowest(l) && nu <= nu_max(); }
// N(ν) and dN/dν under the limit (ν allowed).
double coordination_number(double nu, VoidRatioLimit l);
double coordination_number_dnu(double nu, VoidRatioLimit l);

struct ModelParams;

// One numeric parameter: its code name, its meaning, its allowed range as messages state it, the
// check, and how to read and write it. The one parameter table: validate(), set(), get(),
// describe(), names(), the scene parser and the --help texts all read it (MODEL.md §2–§3, f_c).
struct ParamInfo {
  std::string name;   // code name (MODEL.md §2)
  std::string what;   // meaning [unit]
  std::string range;  // e.g. "> 0", "in [0, 1)"; every value must also be finite
  bool (*ok)(double);
  double (*get)(const ModelParams&);   // f_initial: as resolved
  void (*set)(ModelParams&, double);   // f_initial: the explicit value
};
// R, k_n, k_t, k_s, k_ns, mu, g, nu0, chi, f_initial, f_c (MODEL.md §2 order, then f_c).
const std::vector<ParamInfo>& param_info();
const ParamInfo* find_param_info(const std::string& name);  // nullptr for law or an unknown name
// The default of a parameter as --help and scenes state it: the number, or for f_initial the
// rule of (3.2) as printed.
std::string param_default_text(const ParamInfo& p);

struct ModelParams {
  double R = 0.005;
  double k_n = 4e7;
  double k_t = 4e7;
  double k_s = 7e2;
  double k_ns = 7e2;
  double mu = 0.5;  // not printed in the paper's Fig. 2 list; MODEL.md §7.2
  double g = 0.05;
  double nu0 = 0.25;
  double chi = 0.0;
  std::optional<double> f_initial;  // unset: (3.2) as printed, −g k_n R / (2π)
  double f_c = 0.0;                 // law "cohesive" only: tensile strength of a contact
  double E_p = 7e10;                // law "hertz_mindlin" only: particle Young's modulus [Pa]
  double nu_p = 0.25;               // law "hertz_mindlin" only: particle Poisson's ratio
  std::string law = "paper";        // contact-law set, see generator/laws.cpp
  // Outside the range of (3.23): not a numeric parameter (not in param_info, names or
  // describe()); set from the analysis option void_ratio_limit, which outputs state.
  VoidRatioLimit void_ratio_limit = VoidRatioLimit::stop;

  // f_initial as used: the explicit value, or (3.2) as printed.
  double f_initial_resolved() const;
  ContactParams contact() const;

  // Throws std::invalid_argument naming the first offending value and its allowed range.
  void validate() const;

  // Set one parameter by its code name (MODEL.md §2 plus f_c and law); throws
  // std::invalid_argument for an unknown name (with a "did you mean" suggestion) or a value that
  // does not parse as a double ("nan", "inf", "-inf" parse; a value beyond the double range
  // does not). Ranges are checked by validate().
  void set(const std::string& name, const std::string& value);
  // The same with the number itself (no text between a scene's number and the field): throws as
  // above for an unknown name, and for law (its value is text).
  void set(const std::string& name, double value);
  // A numeric parameter by its code name (f_initial: as resolved); throws for law or unknown.
  double get(const std::string& name) const;
  // (name, value) pairs of every parameter, for metadata output.
  std::vector<std::pair<std::string, std::string>> describe() const;
  static const std::vector<std::string>& names();
};

// f_initial as a scene, --set, the C ABI or Python state it: a reading of (3.2) or a number.
// The one place the readings are named and resolved (runtime/scene/scene.cpp and
// params_from_text below both use it).
struct FInitialSpec {
  enum class Kind { printed, g_kn_R, value };
  Kind kind = Kind::printed;
  double value = 0.0;        // Kind::value only [N]
  std::string text() const;  // "printed", "g_kn_R" or the number
  // The resolved f_initial for parameters p (p.f_initial itself is ignored).
  std::optional<double> resolve(const ModelParams& p) const;  // nullopt: (3.2) as printed
  // "printed" ((3.2) as printed, −g k_n R/(2π)) or "g_kn_R" (−g k_n R); nullopt for any other.
  static std::optional<Kind> reading(std::string_view text);
};

// Model parameters from (name, text) pairs as the CLI's --set, the C ABI and Python give them:
// f_initial also reads the readings of FInitialSpec ("printed", the default, and "g_kn_R",
// resolved with the final g, k_n and R); a later pair for the same name overrides an earlier
// one. Throws std::invalid_argument with ModelParams::set's message; ranges are left to
// validate() (the Model constructor).
ModelParams params_from_text(const std::vector<std::pair<std::string, std::string>>& pairs);

}  // namespace gt
