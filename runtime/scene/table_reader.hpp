// One reader of scene tables (toml++) for `run`, `layer` (scene.cpp) and shearband-fe
// (runtime/fe/fe_scene.cpp): a table of Field<T> keys read into a T, and the [model] table, each
// fault reported as "<source>, line <n>: <table> <key> = <value> ..." with the allowed range.
#pragma once
#include <toml++/toml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/analysis/field.hpp"
#include "runtime/core/text.hpp"
#include "runtime/scene/scene.hpp"

namespace gt {

// Text for messages and scene files.
std::string list_of(const std::vector<std::string>& v, bool quote);
std::string toml_quote(const std::string& s);
std::string toml_double(double v);  // a TOML float: always with a '.' or an exponent
const char* type_text(const toml::node& n);
std::string value_text(const toml::node& n);  // a node's value as TOML text
const char* expected_text(FieldKind k);
std::string toml_value(const FieldValue& v);  // a field value as TOML text
// A node read as a value of kind k (an integer where a number is wanted too); std::monostate
// when the node is of another type.
FieldValue read_node(const toml::node& n, FieldKind k);

// The messages of one source (a file name, or a name for an embedded text).
class Parser {
 public:
  explicit Parser(std::string source) : src_(std::move(source)) {}

  // One line: control characters of a message (e.g. from the TOML parser) become spaces.
  [[noreturn]] void fail(uint32_t line, const std::string& msg) const {
    std::string m = msg;
    for (char& c : m)
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    throw SceneError(src_ + ", line " + std::to_string(line) + ": " + m);
  }
  static uint32_t line_of(const toml::node& n) { return n.source().begin.line; }

  // Unknown keys of a table (checked before anything else in it).
  void check_keys(const toml::table& t, const std::string& section,
                  const std::vector<std::string>& allowed) const {
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        fail(k.source().begin.line, "unknown key '" + key + "' in " + section + " (value " + value_text(v) +
                                        "); allowed keys: " + list_of(allowed, false) + did_you_mean(key, allowed));
    }
  }

  const toml::node& need(const toml::table& t, const std::string& section, const std::string& key,
                         const std::string& range) const {
    const toml::node* n = t.get(key);
    if (!n)
      fail(line_of(t), section + " is missing the key '" + key + "' (allowed: " + range +
                           "); every key must be stated, see scenes/default.toml");
    return *n;
  }

  [[noreturn]] void wrong_type(const toml::node& n, const std::string& section, const std::string& key,
                               const char* expected, const std::string& range) const {
    fail(line_of(n), section + " " + key + " = " + value_text(n) + " has the wrong type (" + type_text(n) +
                         "): expected " + expected + (range.empty() ? "" : " (allowed: " + range + ")"));
  }
  [[noreturn]] void out_of_range(const toml::node& n, const std::string& section, const std::string& key,
                                 const std::string& range) const {
    fail(line_of(n), section + " " + key + " = " + value_text(n) + " is out of range: allowed " + range);
  }

  double number(const toml::node& n, const std::string& section, const std::string& key,
                const std::string& range) const {
    if (auto v = n.as_floating_point()) return v->get();
    if (auto v = n.as_integer()) return static_cast<double>(v->get());
    wrong_type(n, section, key, "a number", range);
  }
  std::string string(const toml::node& n, const std::string& section, const std::string& key,
                     const std::string& range) const {
    auto v = n.as_string();
    if (!v) wrong_type(n, section, key, "a string", range);
    return v->get();
  }

  const std::string& src() const { return src_; }

 private:
  std::string src_;
};

template <class T>
std::vector<std::string> names_of(const std::vector<Field<T>>& fields) {
  std::vector<std::string> v;
  for (const auto& f : fields) v.push_back(f.name);
  return v;
}

// The "allowed ..." clause of an out-of-range message: a choice says "one of" and suggests.
template <class T>
std::string allowed_clause(const Field<T>& f, const std::string& range, const FieldValue& v) {
  if (f.kind != FieldKind::choice) return range;
  const auto* s = std::get_if<std::string>(&v);
  return "one of " + range + (s ? did_you_mean(*s, f.choices, '"') : "");
}

// The stated keys of table t (nullptr: absent) into sc, per the field table; keys left out keep
// sc's defaults. The first fault in key order is reported: a wrong type, or a value outside a
// range of its own; ranges that name another key are checked once every key is read
// (check_fields), so that they state that key's value as the scene gives it.
template <class T>
void read_fields(const Parser& P, const toml::table* t, const std::string& S, const std::vector<Field<T>>& fields,
                 T& sc) {
  if (!t) return;
  struct Fault {
    const Field<T>* f;
    const toml::node* n;
    FieldValue v;  // monostate: the wrong type
  };
  std::optional<Fault> fault;
  for (const auto& f : fields) {
    const toml::node* n = t->get(f.name);
    if (!n || f.kind == FieldKind::text_list) continue;
    FieldValue v = read_node(*n, f.kind);
    const bool wrong_type = std::holds_alternative<std::monostate>(v);
    if (wrong_type || (f.depends_on.empty() && !field_allows(f, sc, v))) {
      if (!fault) fault = Fault{&f, n, std::move(v)};
      continue;
    }
    f.set(sc, v);
  }
  if (!fault) return;
  const Field<T>& f = *fault->f;
  const std::string r = f.range(sc);
  if (std::holds_alternative<std::monostate>(fault->v)) P.wrong_type(*fault->n, S, f.name, expected_text(f.kind), r);
  P.out_of_range(*fault->n, S, f.name, allowed_clause(f, r, fault->v));
}

// Every field of sc, stated or default, within its range given the others (first_violation).
// A default can be put out of range only by the key its range names: that key's line is named.
template <class T>
void check_fields(const Parser& P, const toml::table* t, const std::string& S, const std::vector<Field<T>>& fields,
                  const T& sc) {
  const auto v = first_violation(fields, sc);
  if (!v) return;
  const Field<T>& f = *v->field;
  const toml::node* n = t ? t->get(f.name) : nullptr;
  if (n) P.out_of_range(*n, S, f.name, allowed_clause(f, v->range, v->value));
  const toml::node* d = t && !f.depends_on.empty() ? t->get(f.depends_on) : nullptr;
  const uint32_t line = d ? Parser::line_of(*d) : t ? Parser::line_of(*t) : 1;
  P.fail(line, S + " " + f.name + " = " + toml_value(v->value) + " (its default: the key is left out) is out of " +
                   "range: allowed " + allowed_clause(f, v->range, v->value));
}

// A table of fields (t nullptr: left out): its keys, values and ranges.
template <class T>
void read_field_table(const Parser& P, const toml::table* t, const std::string& S, const std::vector<Field<T>>& fields,
                      T& sc) {
  if (t) P.check_keys(*t, S, names_of(fields));
  read_fields(P, t, S, fields, sc);
  check_fields(P, t, S, fields, sc);
}

// [model] of a scene into sc.model and sc.f_initial (tp nullptr: left out), as `run` reads it.
void read_model_table(const Parser& P, const toml::table* tp, Scene& sc);

}  // namespace gt
