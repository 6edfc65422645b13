// Model parameters from (name, text) pairs as the CLI's --set and the scene files read them,
// for the C ABI and the Python module (header only: neither links runtime/io).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "gt/params.hpp"

namespace gt::bindings {

// f_initial also reads "printed" ((3.2) as printed, the default) and "g_kn_R" (−g k_n R of the
// final g, k_n and R), as runtime/io/scene.cpp's FInitialSpec::resolve; a later pair for the
// same name overrides an earlier one. Throws std::invalid_argument with ModelParams::set's
// message; ranges are left to validate() (the Model constructor).
inline ModelParams params_from_text(const std::vector<std::pair<std::string, std::string>>& pairs) {
  ModelParams p;
  bool g_kn_R = false;
  for (const auto& [name, text] : pairs) {
    if (name == "f_initial" && (text == "printed" || text == "g_kn_R")) {
      p.f_initial.reset();
      g_kn_R = text == "g_kn_R";
      continue;
    }
    if (name == "f_initial") g_kn_R = false;
    p.set(name, text);
  }
  if (g_kn_R) p.f_initial = -p.g * p.k_n * p.R;
  return p;
}

// A double as text that ModelParams::set reads back as the same value (NaN and ±inf included).
inline std::string number_text(double v) { return format_double(v); }

}  // namespace gt::bindings
