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
// check, how to read and write it, and the laws that use it. The one parameter table:
// validate(), set(), get(), describe(), names(), the scene parser and the --help texts all read it
// (MODEL.md §2–§3, f_c; LAWS.md for eta_r, E_p, nu_p).
struct ParamInfo {
  std::string name;   // code name (MODEL.md §2)
  std::string what;   // meaning [unit]
  std::string range;  // e.g. "> 0", "in [0, 1)"; every value must also be finite
  bool (*ok)(double);
  double (*get)(const ModelParams&);   // f_initial: as resolved
  void (*set)(ModelParams&, double);   // f_initial: the explicit value
  std::vector<std::string> laws;       // the laws whose kernels use it; empty: every law
  // true: a parameter of its laws only (eta_r, E_p, nu_p): set under another law it is refused
  // by name, and describe() lists it under its laws only. false: accepted and listed under every
  // law (f_c: every scene states f_c = 0.0 with law "paper"; k_n, k_t: the readings of
  // f_initial in (3.2) use them under every law).
  bool law_only = false;
  // Throws std::invalid_argument "parameter <name> = <v> is out of range: <what> must be finite
  // and <range>" unless v is finite and in range: the one range check (validate() calls it).
  void check(double v) const;
};
// R, k_n, k_t, k_s, k_ns, mu, g, nu0, chi, f_initial, f_c (MODEL.md §2 order, then f_c), then
// eta_r (rolling_limit), E_p, nu_p (hertz_mindlin).
const std::vector<ParamInfo>& param_info();
const ParamInfo* find_param_info(const std::string& name);  // nullptr for law or an unknown name
// The default of a parameter as --help and scenes state it: the number, or for f_initial the
// rule of (3.2) as printed.
std::string param_default_text(const ParamInfo& p);
// Does law use p (its kernels read it)? Does describe() list p under law?
bool param_used_by(const ParamInfo& p, const std::string& law);
bool param_listed_under(const ParamInfo& p, const std::string& law);
// The parameters describe() lists under law that its kernels do not use, in table order (e.g.
// "k_n", "k_t" under hertz_mindlin, LAWS.md §2; "f_c" under paper): what summary.json states.
std::vector<std::string> unused_parameters(const std::string& law);

// The parameters of a model. The contact law's are the fields of ContactLawParams (p.k_n,
// p.mu, ...: ModelParams is one, so each is declared once), beside them the fabric and the
// confinement (g, nu0), f_initial's reading and the law's name. A C++ user writes the fields
// (p.k_n = 1e7) or sets them by name (p.set("k_n", 1e7), as scenes, --set, C and Python do);
// contact() is what the kernels take, f_initial resolved. validate() is the one range check: the
// Model constructor calls it, and a scene calls it first only to name the offending line.
struct ModelParams : ContactLawParams {
  double g = 0.05;
  double nu0 = 0.25;
  std::optional<double> f_initial;  // unset: (3.2) as printed, −g k_n R / (2π)
  std::string law = "paper";        // contact-law set, see generator/laws.cpp
  // Outside the range of (3.23): not a numeric parameter (not in param_info, names or
  // describe()); set from the analysis option void_ratio_limit, which outputs state.
  VoidRatioLimit void_ratio_limit = VoidRatioLimit::stop;

  // f_initial as used: the explicit value, or (3.2) as printed.
  double f_initial_resolved() const;
  // The parameters as the generated kernels take them (f_initial resolved).
  ContactParams contact() const;

  // Throws std::invalid_argument naming the first offending value and its allowed range: every
  // parameter's range (param_info, in table order), then a parameter of another law that was
  // set (by set() or to a value other than its default: "parameter eta_r is a parameter of law
  // rolling_limit; law is paper"), then the checks of the law (hertz_mindlin: f_initial < 0).
  // Whether the law exists is the Model constructor's check (its kernels).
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
  // (name, value) pairs of every parameter listed under the law (param_listed_under), for
  // metadata output.
  std::vector<std::pair<std::string, std::string>> describe() const;
  static const std::vector<std::string>& names();

 private:
  unsigned long long named_ = 0;  // bit i: param_info()[i] was set by name (set())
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
