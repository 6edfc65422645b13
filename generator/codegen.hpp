// From symbolic outputs to a C++ function body: common-subexpression elimination and a
// printer for double arithmetic, with operation counts. Output is deterministic: it depends
// only on the expressions (GiNaC's canonical order) and the order of the outputs.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace gen {

struct OpCount {
  long add = 0, mul = 0, div = 0;
  long total() const { return add + mul + div; }
};

// lhs = rhs + Σ_i terms[i].first * terms[i].second. Products of sums are kept out of GiNaC
// (it normalises them in a run-dependent way): a coefficient multiplying a basis value is
// given as a term here, and the coefficients are expanded polynomials.
struct Output {
  std::string lhs;  // e.g. "s[3]"
  GiNaC::ex rhs;
  std::vector<std::pair<GiNaC::ex, std::string>> terms = {};
};

struct Body {
  std::vector<std::string> inputs;        // "const double R = p.R;" for the symbols used
  std::vector<std::string> intermediate;  // "const double t0 = ...;"
  std::vector<std::string> outputs;       // "s[0] = ...;"
  OpCount ops;
};

// inputs: symbol name → the line that defines it (only those used are emitted, in the order
// of this list).
Body make_body(const std::vector<Output>& outs,
               const std::vector<std::pair<std::string, std::string>>& inputs);

// Indented text of a body with its three sections.
std::string render(const Body& b, const std::string& indent = "  ");

}  // namespace gen
