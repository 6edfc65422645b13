// Model parameters from (name, text) pairs as the CLI's --set and the scene files read them,
// for the C ABI and the Python module (header only: neither links runtime/io).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "gt/params.hpp"

namespace gt::bindings {

// f_initial also reads the readings of FInitialSpec ("printed", the default, and "g_kn_R",
// resolved with the final g, k_n and R); a later pair for the same name overrides an earlier
// one. Throws std::invalid_argument with ModelParams::set's message; ranges are left to
// validate() (the Model constructor).
inline ModelParams params_from_text(const std::vector<std::pair<std::string, std::string>>& pairs) {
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

// A double as text that ModelParams::set reads back as the same value (NaN and ±inf included).
inline std::string number_text(double v) { return format_double(v); }

}  // namespace gt::bindings
