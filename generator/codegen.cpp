#include "codegen.hpp"

#include <algorithm>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

using namespace GiNaC;

namespace gen {
namespace {

bool is_leaf(const ex& e) { return is_a<symbol>(e) || is_a<numeric>(e); }

// GiNaC orders the operands of sums and products by hash values that depend on type-info
// addresses, which change from run to run. Every order the emitted text depends on is
// therefore taken from this key instead: a serialisation with operands sorted by their keys.
class Canon {
 public:
  const std::string& key(const ex& e) {
    if (auto it = memo_.find(e); it != memo_.end()) return it->second;
    std::string k;
    if (is_a<symbol>(e)) {
      k = ex_to<symbol>(e).get_name();
    } else if (is_a<numeric>(e)) {
      std::ostringstream o;
      o << ex_to<numeric>(e);
      k = "#" + o.str();
    } else {
      std::vector<std::string> parts;
      for (const ex& c : children(e)) parts.push_back(key(c));
      k = is_a<add>(e) ? "+(" : is_a<mul>(e) ? "*(" : is_a<power>(e) ? "^(" : "?(";
      for (size_t i = 0; i < parts.size(); ++i) k += (i ? "," : "") + parts[i];
      k += ")";
    }
    return memo_.emplace(e, std::move(k)).first->second;
  }
  // Operands in a deterministic order (sorted by key for sums and products).
  std::vector<ex> children(const ex& e) {
    std::vector<ex> c;
    for (size_t i = 0; i < e.nops(); ++i) c.push_back(e.op(i));
    if (is_a<add>(e) || is_a<mul>(e))
      std::sort(c.begin(), c.end(), [&](const ex& a, const ex& b) { return key(a) < key(b); });
    return c;
  }

 private:
  std::map<ex, std::string, ex_is_less> memo_;
};

// exact: the constant must be a double exactly (a dyadic rational), as the templated kernels
// need for their scalar type to keep its precision.
std::string number(const numeric& n, bool exact) {
  if (!n.is_rational()) throw std::runtime_error("codegen: non-rational constant");
  if (exact) {
    const numeric d = n.denom();
    const bool dyadic = d.is_pos_integer() && d < numeric(1L << 62) && (d.to_long() & (d.to_long() - 1)) == 0;
    if (!dyadic || abs(n.numer()) > numeric(1L << 53))
      throw std::runtime_error("codegen: a constant of a templated kernel is not a double");
  }
  auto integer = [](const numeric& i) {
    std::ostringstream o;
    o << i << ".0";
    return o.str();
  };
  if (n.is_integer()) return integer(n);
  std::ostringstream o;  // (not "(" + std::string&&: GCC 12 reports a false -Wrestrict)
  o << "(" << integer(n.numer()) << "/" << integer(n.denom()) << ")";
  return o.str();
}

class Printer {
 public:
  Printer(Canon& canon, bool exact) : canon_(canon), exact_(exact) {}
  std::map<ex, std::string, ex_is_less> temps;  // subexpression → temporary name
  OpCount ops;

  std::string print(const ex& e) {
    if (auto it = temps.find(e); it != temps.end()) return it->second;
    return print_node(e);
  }

  std::string print_node(const ex& e) {
    if (is_a<symbol>(e)) return ex_to<symbol>(e).get_name();
    if (is_a<numeric>(e)) {
      const numeric& n = ex_to<numeric>(e);
      return n.is_negative() ? "(-" + number(-n, exact_) + ")" : number(n, exact_);
    }
    if (is_a<add>(e)) {
      std::string out;
      const std::vector<ex> terms = canon_.children(e);
      for (size_t i = 0; i < terms.size(); ++i) {
        const ex& term = terms[i];
        const bool neg = is_a<mul>(term) && is_a<numeric>(term.op(term.nops() - 1)) &&
                         ex_to<numeric>(term.op(term.nops() - 1)).is_negative();
        const bool negnum = is_a<numeric>(term) && ex_to<numeric>(term).is_negative();
        if (temps.count(term)) {
          out += (i ? " + " : "") + temps.at(term);
          if (i) ++ops.add;
        } else if (i == 0) {
          out += print_factor(term);
        } else if (neg || negnum) {
          out += " - " + print_factor(-term);
          ++ops.add;
        } else {
          out += " + " + print_factor(term);
          ++ops.add;
        }
      }
      return "(" + out + ")";
    }
    if (is_a<mul>(e)) {
      std::vector<std::string> num, den;
      numeric coef = 1;
      for (const ex& f : canon_.children(e)) {
        if (is_a<numeric>(f)) {
          coef *= ex_to<numeric>(f);
        } else if (is_a<power>(f) && is_a<numeric>(f.op(1)) &&
                   ex_to<numeric>(f.op(1)).is_negative()) {
          den.push_back(print_factor(pow(f.op(0), -f.op(1))));
        } else {
          num.push_back(print_factor(f));
        }
      }
      std::string out;
      const bool neg = coef.is_negative();
      if (neg) coef = -coef;
      if (coef != 1 || num.empty()) num.insert(num.begin(), number(coef, exact_));
      for (size_t i = 0; i < num.size(); ++i) {
        if (i) ++ops.mul;
        out += (i ? "*" : "") + num[i];
      }
      for (const auto& d : den) {
        ++ops.div;
        out += "/" + d;
      }
      return neg ? "(-" + out + ")" : out;
    }
    if (is_a<power>(e)) {
      const ex base = e.op(0), expo = e.op(1);
      if (is_a<numeric>(expo) && ex_to<numeric>(expo).is_integer()) {
        const long n = ex_to<numeric>(expo).to_long();
        const std::string b = print_factor(base);
        if (n < 0) {
          if (exact_) throw std::runtime_error("codegen: a division in a templated kernel");
          ++ops.div;
          return "(1.0/" + print_factor(pow(base, -n)) + ")";
        }
        std::string out = b;
        for (long i = 1; i < n; ++i) {
          out += "*" + b;
          ++ops.mul;
        }
        return "(" + out + ")";
      }
      throw std::runtime_error("codegen: non-integer power");
    }
    std::ostringstream o;
    o << e;
    throw std::runtime_error("codegen: unsupported expression " + o.str());
  }

  // A factor of a product: sums are parenthesised by print_node already.
  std::string print_factor(const ex& e) { return print(e); }

 private:
  Canon& canon_;
  bool exact_;
};

void collect_symbols(const ex& e, std::set<std::string>& used) {
  if (is_a<symbol>(e)) {
    used.insert(ex_to<symbol>(e).get_name());
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), used);
}

}  // namespace

Body make_body(const std::vector<Output>& outs,
               const std::vector<std::pair<std::string, std::string>>& inputs, size_t split,
               const std::string& guard, const std::string& scalar, const std::string& temp_prefix) {
  Body body;
  if (guard.empty() || split > outs.size()) split = outs.size();
  body.guard = split < outs.size() ? guard : "";
  // Count every non-leaf subexpression; a repeated one is counted once (its children are
  // then reached through the temporary).
  std::map<ex, int, ex_is_less> count;
  std::function<void(const ex&)> visit = [&](const ex& e) {
    if (is_leaf(e)) return;
    if (++count[e] > 1) return;
    for (size_t i = 0; i < e.nops(); ++i) visit(e.op(i));
  };
  for (const auto& o : outs) {
    visit(o.rhs);
    for (const auto& t : o.terms) visit(t.first);
  }

  Canon canon;
  Printer pr(canon, scalar != "double");
  std::set<ex, ex_is_less> repeated;
  for (const auto& [e, n] : count)
    if (n > 1) repeated.insert(e);

  // Emit temporaries in dependency order: children before parents, first use first.
  std::vector<std::string>* lines = &body.intermediate;
  std::function<void(const ex&)> emit = [&](const ex& e) {
    if (is_leaf(e) || pr.temps.count(e)) return;
    for (const ex& c : canon.children(e)) emit(c);
    if (repeated.count(e)) {
      const std::string name = temp_prefix + std::to_string(pr.temps.size());
      lines->push_back("const " + scalar + " " + name + " = " + pr.print_node(e) + ";");
      pr.temps.emplace(e, name);
    }
  };
  auto part = [&](size_t from, size_t to, std::vector<std::string>& temps, std::vector<std::string>& results) {
    lines = &temps;
    for (size_t i = from; i < to; ++i) {
      emit(outs[i].rhs);
      for (const auto& t : outs[i].terms) emit(t.first);
    }
    for (size_t i = from; i < to; ++i) {
      const Output& o = outs[i];
      std::string rhs;
      if (!o.rhs.is_zero() || o.terms.empty()) rhs = pr.print(o.rhs);
      for (const auto& [coef, factor] : o.terms) {
        if (!rhs.empty()) {
          rhs += " + ";
          ++pr.ops.add;
        }
        rhs += pr.print(coef) + "*" + factor;
        ++pr.ops.mul;
      }
      results.push_back(o.lhs + " = " + rhs + ";");
    }
  };
  part(0, split, body.intermediate, body.outputs);
  body.ops_first = pr.ops;
  part(split, outs.size(), body.intermediate2, body.outputs2);
  body.ops = pr.ops;

  std::set<std::string> used;
  for (const auto& o : outs) {
    collect_symbols(o.rhs, used);
    for (const auto& t : o.terms) collect_symbols(t.first, used);
  }
  for (const auto& [name, line] : inputs)
    if (used.count(name)) body.inputs.push_back(line);
  return body;
}

std::string render(const Body& b, const std::string& indent) {
  std::string out;
  auto section = [&](const char* title, const std::vector<std::string>& lines) {
    if (lines.empty()) return;
    out += indent + "// " + title + "\n";
    for (const auto& l : lines) out += indent + l + "\n";
  };
  section("inputs", b.inputs);
  section("intermediate terms", b.intermediate);
  section("outputs", b.outputs);
  if (!b.guard.empty()) {
    out += indent + b.guard + "\n";
    section("intermediate terms (derivatives)", b.intermediate2);
    section("outputs (derivatives)", b.outputs2);
  }
  return out;
}

}  // namespace gen
