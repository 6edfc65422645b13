// From symbolic outputs to a C++ function body: common-subexpression elimination and a
// printer for double (or templated) arithmetic, with operation counts. Output is
// deterministic: it depends only on the expressions (GiNaC's canonical order) and the order
// of the outputs.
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
  // With a split (see make_body): the second part, computed only past the guard line.
  std::string guard;                       // e.g. "if (!ds_dq) return;" (empty: no split)
  std::vector<std::string> intermediate2;  // temporaries needed by the second part only
  std::vector<std::string> outputs2;
  OpCount ops_first;                       // operations of the first part alone
};

// inputs: symbol name → the line that defines it (only those used are emitted, in the order
// of this list). With a guard, outs[0, split) form the first part and outs[split, end) the
// second, emitted after the guard: common subexpressions are found over all outputs, the
// first part computes only the temporaries it needs, the second the remaining ones.
// scalar: the type of the temporaries; other than "double" (a template parameter) every
// constant must be exactly a double and no division is allowed, so that the kernel computes
// in the precision of that type (the compensated kernels). temp_prefix names the temporaries
// (two bodies in one function need different ones).
Body make_body(const std::vector<Output>& outs,
               const std::vector<std::pair<std::string, std::string>>& inputs,
               size_t split = 0, const std::string& guard = "", const std::string& scalar = "double",
               const std::string& temp_prefix = "t");

// Indented text of a body with its three sections.
std::string render(const Body& b, const std::string& indent = "  ");

}  // namespace gen
