// The text helpers and the node reader of table_reader.hpp.
#include "runtime/scene/table_reader.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "runtime/core/text.hpp"

namespace gt {

std::string list_of(const std::vector<std::string>& v, bool quote) {
  std::string o;
  for (const auto& s : v) o += (o.empty() ? "" : ", ") + (quote ? "\"" + s + "\"" : s);
  return o;
}

std::string toml_quote(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    if (c == '"') o += "\\\"";
    else if (c == '\\') o += "\\\\";
    else if (c == '\n') o += "\\n";
    else if (c == '\t') o += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else o += char(c);
  }
  return o + "\"";
}

// A double as a TOML float (always with a '.' or an exponent, so it reads back as a float).
std::string toml_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = format_double(v);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

const char* type_text(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "an unknown type";
  }
}

// The value of a node as TOML text, for messages.
std::string value_text(const toml::node& n) {
  std::string s;
  if (auto v = n.as_string()) s = toml_quote(v->get());
  else if (auto v = n.as_integer()) s = std::to_string(v->get());
  else if (auto v = n.as_floating_point()) s = toml_double(v->get());
  else if (auto v = n.as_boolean()) s = v->get() ? "true" : "false";
  else if (auto a = n.as_array()) {
    s += '[';  // (s is empty; `s = "["` here trips GCC 12's false -Wrestrict once inlined)
    for (size_t i = 0; i < a->size(); ++i) s += (i ? ", " : "") + value_text(*a->get(i));
    s += "]";
  } else if (auto t = n.as_table()) {
    s += '{';
    bool first = true;
    for (auto&& [k, v] : *t) {
      s += (first ? " " : ", ") + std::string(k.str()) + " = " + value_text(v);
      first = false;
    }
    s += first ? "}" : " }";
  } else if (n.is_date() || n.is_time() || n.is_date_time()) {
    std::ostringstream o;
    n.visit([&](auto&& v) { o << v; });
    s = o.str();
  } else {
    s = std::string("(") + type_text(n) + ")";
  }
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

const char* expected_text(FieldKind k) {
  switch (k) {
    case FieldKind::number: return "a number";
    case FieldKind::integer: return "an integer";
    case FieldKind::boolean: return "a boolean";
    case FieldKind::text_list: return "an array of strings";
    default: return "a string";
  }
}

// A field value as TOML text (to_toml, and the messages about a default).
std::string toml_value(const FieldValue& v) {
  struct {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return toml_double(d); }
    std::string operator()(const std::string& s) const { return toml_quote(s); }
    std::string operator()(const std::vector<std::string>& l) const {
      std::string o = "[";
      for (size_t i = 0; i < l.size(); ++i) o += (i ? ", " : "") + toml_quote(l[i]);
      return o + "]";
    }
  } visit;
  return std::visit(visit, v);
}

FieldValue read_node(const toml::node& n, FieldKind k) {
  switch (k) {
    case FieldKind::number:
      if (auto v = n.as_floating_point()) return v->get();
      if (auto v = n.as_integer()) return static_cast<double>(v->get());
      break;
    case FieldKind::integer:
      if (auto v = n.as_integer()) return v->get();
      break;
    case FieldKind::boolean:
      if (auto v = n.as_boolean()) return v->get();
      break;
    case FieldKind::choice:
    case FieldKind::text:
      if (auto v = n.as_string()) return v->get();
      break;
    case FieldKind::text_list: break;  // read by its own code ([output] series)
  }
  return {};
}

}  // namespace gt
