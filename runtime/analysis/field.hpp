// A field of an option struct T (name, kind, meaning, allowed values, default, access): a table
// of Field<T> is the one description of T that validation, scene parsing and to_toml, the
// summary JSON and --help all read (runtime/analysis/options.hpp, runtime/scene/schema.hpp).
#pragma once
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "gt/params.hpp"
#include "runtime/core/text.hpp"

namespace gt {

enum class FieldKind { number, integer, boolean, choice, text, text_list };

// A value of a field: unset (an optional field left out) or one of the kinds' types.
using FieldValue = std::variant<std::monostate, bool, std::int64_t, double, std::string, std::vector<std::string>>;

template <class T>
struct Field {
  std::string name;
  FieldKind kind = FieldKind::number;
  std::string doc;                   // meaning [unit], for --help and scene comments
  std::vector<std::string> choices;  // choice, text_list: the allowed strings
  bool optional = false;             // may be unset (std::monostate)
  std::string depends_on;            // the field its range names ("" for none); checked after it
  std::string default_note;          // the default in words where T{}'s value does not say it
  std::function<FieldValue(const T&)> get;
  std::function<void(T&, const FieldValue&)> set;
  std::function<std::string(const T&)> range;               // as messages state it
  std::function<bool(const T&, const FieldValue&)> ok;      // extra rule beyond the kind's
};

// "a", "b" or a, b: the words of a list for messages.
inline std::string list_text(const std::vector<std::string>& v, bool quote) {
  std::string o;
  for (const auto& s : v) o += (o.empty() ? "" : ", ") + (quote ? "\"" + s + "\"" : s);
  return o;
}

// A value as messages and --help show it (numbers by format_double, strings without quotes).
inline std::string field_text(const FieldValue& v) {
  struct {
    std::string operator()(std::monostate) const { return "unset"; }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return format_double(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<std::string>& l) const { return "[" + list_text(l, true) + "]"; }
  } visit;
  return std::visit(visit, v);
}

// Whether v is of f's kind, finite (numbers), one of the choices, and satisfies f.ok given t.
template <class T>
bool field_allows(const Field<T>& f, const T& t, const FieldValue& v) {
  if (std::holds_alternative<std::monostate>(v)) return f.optional;
  switch (f.kind) {
    case FieldKind::number:
      if (!std::holds_alternative<double>(v) || !std::isfinite(std::get<double>(v))) return false;
      break;
    case FieldKind::integer:
      if (!std::holds_alternative<std::int64_t>(v)) return false;
      break;
    case FieldKind::boolean:
      if (!std::holds_alternative<bool>(v)) return false;
      break;
    case FieldKind::choice: {
      const auto* s = std::get_if<std::string>(&v);
      if (!s) return false;
      bool found = false;
      for (const auto& c : f.choices) found |= c == *s;
      if (!found) return false;
      break;
    }
    case FieldKind::text:
      if (!std::holds_alternative<std::string>(v)) return false;
      break;
    case FieldKind::text_list:
      if (!std::holds_alternative<std::vector<std::string>>(v)) return false;
      break;
  }
  return !f.ok || f.ok(t, v);
}

template <class T>
struct FieldViolation {
  const Field<T>* field;
  FieldValue value;
  std::string range;  // the range as it stands given the other fields
};

// The first field of t whose value is not allowed: fields with a range of their own first, then
// those whose range names another field (so that a bad value of that one is reported as its own).
template <class T>
std::optional<FieldViolation<T>> first_violation(const std::vector<Field<T>>& fields, const T& t) {
  for (int pass = 0; pass < 2; ++pass)
    for (const Field<T>& f : fields) {
      if (f.depends_on.empty() != (pass == 0)) continue;
      FieldValue v = f.get(t);
      if (!field_allows(f, t, v)) return FieldViolation<T>{&f, std::move(v), f.range(t)};
    }
  return std::nullopt;
}

// The default as --help states it: default_note, else the value in a default-made T.
template <class T>
std::string default_text(const Field<T>& f) {
  return f.default_note.empty() ? field_text(f.get(T{})) : f.default_note;
}

// ------------------------------------------------------------------ builders

template <class T>
using RangeText = std::function<std::string(const T&)>;

// A finite double member with the rule ok(t, v).
template <class T>
Field<T> number_field(std::string name, double T::*m, std::string doc, RangeText<T> range,
                      std::function<bool(const T&, double)> ok, std::string depends_on = "") {
  Field<T> f;
  f.name = std::move(name);
  f.kind = FieldKind::number;
  f.doc = std::move(doc);
  f.depends_on = std::move(depends_on);
  f.get = [m](const T& t) { return FieldValue(t.*m); };
  f.set = [m](T& t, const FieldValue& v) { t.*m = std::get<double>(v); };
  f.range = std::move(range);
  f.ok = [ok](const T& t, const FieldValue& v) { return ok(t, std::get<double>(v)); };
  return f;
}

// An optional double member (unset allowed).
template <class T>
Field<T> optional_number_field(std::string name, std::optional<double> T::*m, std::string doc, std::string range,
                               std::function<bool(double)> ok, std::string default_note) {
  Field<T> f;
  f.name = std::move(name);
  f.kind = FieldKind::number;
  f.doc = std::move(doc);
  f.optional = true;
  f.default_note = std::move(default_note);
  f.get = [m](const T& t) { return t.*m ? FieldValue(*(t.*m)) : FieldValue(); };
  f.set = [m](T& t, const FieldValue& v) {
    if (const double* d = std::get_if<double>(&v)) t.*m = *d;
    else t.*m = std::nullopt;
  };
  f.range = [range](const T&) { return range; };
  f.ok = [ok](const T&, const FieldValue& v) { return ok(std::get<double>(v)); };
  return f;
}

// An int member, checked as the 64-bit integer a scene states (before it is narrowed).
template <class T>
Field<T> integer_field(std::string name, int T::*m, std::string doc, std::int64_t lo, std::int64_t hi) {
  Field<T> f;
  f.name = std::move(name);
  f.kind = FieldKind::integer;
  f.doc = std::move(doc);
  f.get = [m](const T& t) { return FieldValue(std::int64_t{t.*m}); };
  f.set = [m](T& t, const FieldValue& v) { t.*m = static_cast<int>(std::get<std::int64_t>(v)); };
  const std::string r = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  f.range = [r](const T&) { return r; };
  f.ok = [lo, hi](const T&, const FieldValue& v) {
    const std::int64_t i = std::get<std::int64_t>(v);
    return i >= lo && i <= hi;
  };
  return f;
}

template <class T>
Field<T> bool_field(std::string name, bool T::*m, std::string doc) {
  Field<T> f;
  f.name = std::move(name);
  f.kind = FieldKind::boolean;
  f.doc = std::move(doc);
  f.get = [m](const T& t) { return FieldValue(t.*m); };
  f.set = [m](T& t, const FieldValue& v) { t.*m = std::get<bool>(v); };
  f.range = [](const T&) { return std::string("true, false"); };
  return f;
}

// An enum member whose values 0, 1, ... are spelt `names`.
template <class T, class E>
Field<T> choice_field(std::string name, E T::*m, std::string doc, std::vector<std::string> names) {
  Field<T> f;
  f.name = std::move(name);
  f.kind = FieldKind::choice;
  f.doc = std::move(doc);
  f.choices = names;
  f.get = [m, names](const T& t) { return FieldValue(names.at(static_cast<size_t>(t.*m))); };
  f.set = [m, names](T& t, const FieldValue& v) {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == std::get<std::string>(v)) t.*m = static_cast<E>(i);
  };
  const std::string r = list_text(names, true);
  f.range = [r](const T&) { return r; };
  return f;
}

// Field f of the member `part` of Outer, as a field of Outer.
template <class Outer, class Inner>
Field<Outer> lift(const Field<Inner>& f, Inner Outer::*part) {
  Field<Outer> o;
  o.name = f.name;
  o.kind = f.kind;
  o.doc = f.doc;
  o.choices = f.choices;
  o.optional = f.optional;
  o.depends_on = f.depends_on;
  o.default_note = f.default_note;
  o.get = [g = f.get, part](const Outer& x) { return g(x.*part); };
  o.set = [s = f.set, part](Outer& x, const FieldValue& v) { s(x.*part, v); };
  o.range = [r = f.range, part](const Outer& x) { return r(x.*part); };
  if (f.ok) o.ok = [ok = f.ok, part](const Outer& x, const FieldValue& v) { return ok(x.*part, v); };
  return o;
}

}  // namespace gt
