#include "runtime/io/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "gt/model.hpp"
#include "runtime/core/law_kernels.hpp"
#include "runtime/core/text.hpp"
#include "runtime/io/schema.hpp"
// kDefaultScene: scenes/default.toml, embedded at configure time (runtime/default_scene.hpp.in)
#include "default_scene.hpp"

namespace gt {

namespace {

// The numeric [model] keys but f_initial (which may also be a string), in MODEL.md §2 order,
// from the one parameter table of ModelParams::validate (param_info), and their ranges.
const std::vector<std::string>& numeric_model_keys() {
  static const std::vector<std::string> k = [] {
    std::vector<std::string> v;
    for (const auto& p : param_info())
      if (p.name != "f_initial") v.push_back(p.name);
    return v;
  }();
  return k;
}

std::string model_range(const std::string& key) {
  if (key == "f_initial") return "\"printed\", \"g_kn_R\" or a number <= 0";
  if (key == "law") return "the name of a generated law set (e.g. \"paper\", \"cohesive\")";
  if (const ParamInfo* p = find_param_info(key)) return p->range;
  return "";
}

bool is_numeric_model_key(const std::string& key) { return find_param_info(key) != nullptr; }

std::vector<std::string> names_of(const std::vector<Field<Scene>>& fields) {
  std::vector<std::string> v;
  for (const auto& f : fields) v.push_back(f.name);
  return v;
}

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
    s = "[";
    for (size_t i = 0; i < a->size(); ++i) s += (i ? ", " : "") + value_text(*a->get(i));
    s += "]";
  } else if (auto t = n.as_table()) {
    s = "{";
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

// Validate one [model] value on its own (the other parameters at their valid defaults), so that
// the message of ModelParams::validate can be prefixed with this key's line.
void validate_model_value(const Parser& P, const toml::node& n, const std::string& key, double v) {
  ModelParams d;
  try {
    d.set(key, format_double(v));
    d.validate();
  } catch (const std::invalid_argument& e) {
    P.fail(Parser::line_of(n), e.what());
  }
}

// A node read as a value of kind k; std::monostate when the node is of another type.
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

// The "allowed ..." clause of an out-of-range message: a choice says "one of" and suggests.
std::string allowed_clause(const Field<Scene>& f, const std::string& range, const FieldValue& v) {
  if (f.kind != FieldKind::choice) return range;
  const auto* s = std::get_if<std::string>(&v);
  return "one of " + range + (s ? did_you_mean(*s, f.choices, '"') : "");
}

// The stated keys of table t (nullptr: absent) into sc, per the field table; keys left out keep
// sc's defaults. The first fault in key order is reported: a wrong type, or a value outside a
// range of its own; ranges that name another key are checked once every key is read
// (check_fields), so that they state that key's value as the scene gives it.
void read_fields(const Parser& P, const toml::table* t, const std::string& S, const std::vector<Field<Scene>>& fields,
                 Scene& sc) {
  if (!t) return;
  struct Fault {
    const Field<Scene>* f;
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
  const Field<Scene>& f = *fault->f;
  const std::string r = f.range(sc);
  if (std::holds_alternative<std::monostate>(fault->v)) P.wrong_type(*fault->n, S, f.name, expected_text(f.kind), r);
  P.out_of_range(*fault->n, S, f.name, allowed_clause(f, r, fault->v));
}

// Every field of sc, stated or default, within its range given the others (first_violation).
// A default can be put out of range only by the key its range names: that key's line is named.
void check_fields(const Parser& P, const toml::table* t, const std::string& S, const std::vector<Field<Scene>>& fields,
                  const Scene& sc) {
  const auto v = first_violation(fields, sc);
  if (!v) return;
  const Field<Scene>& f = *v->field;
  const toml::node* n = t ? t->get(f.name) : nullptr;
  if (n) P.out_of_range(*n, S, f.name, allowed_clause(f, v->range, v->value));
  const toml::node* d = t && !f.depends_on.empty() ? t->get(f.depends_on) : nullptr;
  const uint32_t line = d ? Parser::line_of(*d) : t ? Parser::line_of(*t) : 1;
  P.fail(line, S + " " + f.name + " = " + toml_value(v->value) + " (its default: the key is left out) is out of " +
                   "range: allowed " + allowed_clause(f, v->range, v->value));
}

std::string sanitize(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return o;
}

ModelParams case_params(const Scene& sc, const ParamSet& set) {
  ModelParams p = sc.model;
  p.f_initial.reset();
  bool explicit_f = false;
  for (const auto& [k, v] : set) {
    p.set(k, format_double(v));
    if (k == "f_initial") explicit_f = true;
  }
  if (!explicit_f) p.f_initial = sc.f_initial.resolve(p);
  p.validate();
  return p;
}

std::string label_of(const ParamSet& set) {
  std::string o;
  for (const auto& [k, v] : set) o += (o.empty() ? "" : ", ") + k + " = " + format_double(v);
  return o;
}
std::string suffix_of(const ParamSet& set) {
  std::string o;
  for (const auto& [k, v] : set) o += (o.empty() ? "" : "_") + k + "_" + format_double(v);
  return sanitize(o);
}

}  // namespace


const char* spin_name(Spin s) {
  return s == Spin::continuum ? "continuum" : s == Spin::cosserat ? "cosserat" : "none";
}
const char* thickness_name(Thickness t) {
  return t == Thickness::pi_over_beta ? "pi_over_beta" : "two_pi_over_beta";
}
const char* lateral_name(Lateral l) {
  return l == Lateral::sigma11_constant ? "sigma11_constant" : "eps11_constant";
}
const char* step_control_name(StepControl s) { return s == StepControl::fixed ? "fixed" : "adaptive"; }

bool SceneOutput::wants(const std::string& s) const {
  return std::find(series.begin(), series.end(), s) != series.end();
}

std::vector<SceneCase> scene_cases(const Scene& sc) {
  std::vector<SceneCase> out;
  if (!sc.sweep) {
    out.push_back({"", "", std::nullopt, case_params(sc, {})});
    return out;
  }
  for (double v : sc.sweep->values) {
    const ParamSet set = {{sc.sweep->parameter, v}};
    out.push_back({label_of(set), sanitize(format_double(v)), v, case_params(sc, set)});
  }
  for (const auto& set : sc.sweep->extra) out.push_back({label_of(set), suffix_of(set), std::nullopt, case_params(sc, set)});
  return out;
}

Scene parse_scene(std::string_view text, const std::string& source, SceneKind kind) {
  const Parser P(source);
  const std::string empty =
      "the scene is empty: it states no key (state at least one; every key left out takes its default, see "
      "scenes/default.toml)";
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) P.fail(1, empty);
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    P.fail(e.source().begin.line, std::string("TOML syntax error: ") + std::string(e.description()));
  }
  if (root.empty()) P.fail(1, empty);
  Scene sc;
  sc.source = source;
  sc.kind = kind;
  const bool layer = kind == SceneKind::layer;

  P.check_keys(root, "the top level",
               layer ? std::vector<std::string>{"description", "model", "analysis", "layer", "output"}
                     : std::vector<std::string>{"description", "model", "analysis", "output", "sweep"});
  if (const toml::node* d = root.get("description")) sc.description = P.string(*d, "the top level", "description", "any text");
  // A table, or nullptr when the scene leaves it out (its keys then take their defaults).
  auto table = [&](const std::string& key) -> const toml::table* {
    const toml::node* n = root.get(key);
    if (!n) return nullptr;
    if (!n->is_table()) P.wrong_type(*n, "the top level", key, "a table", "[" + key + "]");
    return n->as_table();
  };
  static const toml::table kNone;

  // ------------------------------------------------------------ [model]
  {
    const toml::table* tp = table("model");
    const toml::table& t = tp ? *tp : kNone;
    const std::string S = "[model]";
    P.check_keys(t, S, ModelParams::names());
    for (const auto& key : numeric_model_keys()) {
      const toml::node* n = t.get(key);
      if (!n) continue;  // the default of ModelParams
      const double v = P.number(*n, S, key, model_range(key));
      validate_model_value(P, *n, key, v);
      sc.model.set(key, format_double(v));
    }
    if (const toml::node* np = t.get("f_initial")) {
      const toml::node& n = *np;
      const std::string r = model_range("f_initial");
      if (auto s = n.as_string()) {
        if (const auto k = FInitialSpec::reading(s->get())) sc.f_initial.kind = *k;
        else P.out_of_range(n, S, "f_initial", r);
      } else if (n.is_number()) {
        const double v = P.number(n, S, "f_initial", r);
        validate_model_value(P, n, "f_initial", v);
        sc.f_initial = {FInitialSpec::Kind::value, v};
      } else {
        P.wrong_type(n, S, "f_initial", "a string or a number", r);
      }
    }
    if (const toml::node* n = t.get("law")) {
      sc.model.law = P.string(*n, S, "law", model_range("law"));
      try {
        (void)find_law(sc.model.law);
      } catch (const std::invalid_argument& e) {
        P.fail(Parser::line_of(*n), e.what());
      }
    }
    sc.model.f_initial = sc.f_initial.resolve(sc.model);
    try {
      sc.model.validate();
    } catch (const std::invalid_argument& e) {
      // A check across parameters: name the line of the parameter the message names.
      uint32_t line = tp ? Parser::line_of(t) : 1;
      const std::string msg = e.what();
      for (const auto& key : ModelParams::names())
        if (msg.rfind("parameter " + key + " ", 0) == 0 && t.get(key)) line = Parser::line_of(*t.get(key));
      P.fail(line, msg);
    }
  }

  // ------------------------------------------------------------ [analysis]
  {
    const toml::table* t = table("analysis");
    const std::string S = "[analysis]";
    const auto& fields = scene_analysis_fields();
    if (t) P.check_keys(*t, S, names_of(fields));
    read_fields(P, t, S, fields, sc);
    check_fields(P, t, S, fields, sc);
  }

  // ------------------------------------------------------------ [layer] (shearband layer)
  if (layer) {
    const toml::table* t = table("layer");
    const std::string S = "[layer]";
    const auto& fields = scene_layer_fields();
    if (t) P.check_keys(*t, S, names_of(fields));
    read_fields(P, t, S, fields, sc);
    check_fields(P, t, S, fields, sc);
    if (sc.layer.start_gamma && *sc.layer.start_gamma >= sc.layer.gamma_stop)
      P.out_of_range(*t->get("start_gamma"), S, "start_gamma",
                     "in [0, gamma_stop = " + format_double(sc.layer.gamma_stop) + ")");
  }

  // ------------------------------------------------------------ [output]
  if (layer) {
    const toml::table* t = table("output");
    const std::vector<Field<Scene>> fields(scene_output_fields().begin(), scene_output_fields().begin() + 2);
    if (t) P.check_keys(*t, "[output]", names_of(fields));
    sc.output.name = default_output_name(source);
    read_fields(P, t, "[output]", fields, sc);
    check_fields(P, t, "[output]", fields, sc);
  } else {
    const toml::table* t = table("output");
    const std::string S = "[output]";
    const auto& fields = scene_output_fields();
    if (t) P.check_keys(*t, S, names_of(fields));
    sc.output.name = default_output_name(source);
    read_fields(P, t, S, fields, sc);
    if (const toml::node* np = t ? t->get("series") : nullptr) {
      const toml::node& n = *np;
      const std::string r = "an array of distinct strings from " + list_of(kSeriesNames, true);
      const toml::array* arr = n.as_array();
      if (!arr) P.wrong_type(n, S, "series", "an array of strings", r);
      std::set<std::string> seen;
      for (size_t i = 0; i < arr->size(); ++i) {
        const toml::node& e = *arr->get(i);
        const std::string key = "series[" + std::to_string(i) + "]";
        const std::string s = P.string(e, S, key, r);
        if (std::find(kSeriesNames.begin(), kSeriesNames.end(), s) == kSeriesNames.end())
          P.out_of_range(e, S, key, "one of " + list_of(kSeriesNames, true) + did_you_mean(s, kSeriesNames, '"'));
        if (!seen.insert(s).second) P.out_of_range(e, S, key, "each series once (\"" + s + "\" repeats)");
        if (series_needs_band(s) && !sc.band)
          P.out_of_range(e, S, key, "only with [analysis] band = true (it is false)");
        if (series_needs_polar(s) && !sc.polar)
          P.out_of_range(e, S, key, "only with [analysis] polar = true (it is false)");
      }
      for (const auto& s : kSeriesNames)
        if (seen.count(s)) sc.output.series.push_back(s);
    } else {
      sc.output.series = default_series(sc.band, sc.polar);
    }
    check_fields(P, t, S, fields, sc);
  }

  // ------------------------------------------------------------ [sweep]
  if (const toml::table* tp = table("sweep")) {
    const toml::table& t = *tp;
    const std::string S = "[sweep]";
    P.check_keys(t, S, {"parameter", "values", "extra"});
    std::vector<std::string> numeric;
    for (const auto& p : param_info()) numeric.push_back(p.name);
    Sweep sw;
    {
      const std::string r = "one of the numeric [model] keys " + list_of(numeric, true);
      const toml::node& n = P.need(t, S, "parameter", r);
      sw.parameter = P.string(n, S, "parameter", r);
      if (!is_numeric_model_key(sw.parameter)) P.out_of_range(n, S, "parameter", r + did_you_mean(sw.parameter, numeric, '"'));
    }
    auto check_case = [&](const toml::node& n, const std::string& key, const ParamSet& set) {
      try {
        (void)case_params(sc, set);
      } catch (const std::invalid_argument& e) {
        P.fail(Parser::line_of(n), S + " " + key + " = " + value_text(n) + ": " + e.what());
      }
    };
    {
      const std::string r = "a non-empty array of distinct numbers, each allowed for [model] " + sw.parameter +
                            " (" + model_range(sw.parameter) + ")";
      const toml::node& n = P.need(t, S, "values", r);
      const toml::array* arr = n.as_array();
      if (!arr) P.wrong_type(n, S, "values", "an array of numbers", r);
      if (arr->empty()) P.out_of_range(n, S, "values", r);
      for (size_t i = 0; i < arr->size(); ++i) {
        const toml::node& e = *arr->get(i);
        const std::string key = "values[" + std::to_string(i) + "]";
        const double v = P.number(e, S, key, r);
        if (std::find(sw.values.begin(), sw.values.end(), v) != sw.values.end())
          P.out_of_range(e, S, key, "distinct values (" + format_double(v) + " repeats)");
        check_case(e, key, {{sw.parameter, v}});
        sw.values.push_back(v);
      }
    }
    if (const toml::node* n = t.get("extra")) {
      const std::string r = "an array of inline tables {key = number, ...} of numeric [model] keys";
      const toml::array* arr = n->as_array();
      if (!arr) P.wrong_type(*n, S, "extra", "an array of inline tables", r);
      std::set<std::string> suffixes;
      for (double v : sw.values) suffixes.insert(sanitize(format_double(v)));
      for (size_t i = 0; i < arr->size(); ++i) {
        const toml::node& e = *arr->get(i);
        const std::string key = "extra[" + std::to_string(i) + "]";
        const toml::table* et = e.as_table();
        if (!et) P.wrong_type(e, S, key, "an inline table {key = number, ...}", r);
        if (et->empty()) P.out_of_range(e, S, key, "at least one key = number");
        ParamSet set;
        for (auto&& [k, v] : *et) {
          const std::string pk(k.str());
          const std::string ek = key + "." + pk;
          if (!is_numeric_model_key(pk))
            P.fail(k.source().begin.line, "unknown key '" + pk + "' in " + S + " " + key + " (value " +
                                              value_text(v) + "); allowed keys: " + list_of(numeric, false) +
                                              did_you_mean(pk, numeric));
          const double x = P.number(v, S, ek, model_range(pk));
          set.emplace_back(pk, x);
        }
        check_case(e, key, set);
        if (!suffixes.insert(suffix_of(set)).second)
          P.out_of_range(e, S, key, "cases distinct from the values and from each other");
        sw.extra.push_back(set);
      }
    }
    sc.sweep = std::move(sw);
  }
  return sc;
}

Scene load_scene(const std::filesystem::path& path, SceneKind kind) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw SceneError("cannot read scene file '" + path.string() + "': it is a directory (a scene is a TOML file)");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw SceneError("cannot read scene file '" + path.string() + "': " +
                     (err ? std::strerror(err) : "cannot be opened") + " (a scene is a readable TOML file)");
  }
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw SceneError("cannot read scene file '" + path.string() + "': read error");
  return parse_scene(s.str(), path.string(), kind);
}

std::string_view default_scene_text() { return kDefaultScene; }

Scene default_scene() { return parse_scene(kDefaultScene, "<embedded default scene>"); }

std::string to_toml(const Scene& sc) {
  std::ostringstream o;
  o << "# shearband scene (written by to_toml); format: scenes/default.toml\n";
  if (!sc.description.empty()) o << "description = " << toml_quote(sc.description) << "\n";
  o << "\n[model]\n";
  for (const auto& k : numeric_model_keys()) o << k << " = " << toml_double(sc.model.get(k)) << "\n";
  o << "f_initial = "
    << (sc.f_initial.kind == FInitialSpec::Kind::value ? toml_double(sc.f_initial.value) : toml_quote(sc.f_initial.text()))
    << "\n";
  o << "law = " << toml_quote(sc.model.law) << "\n";
  // Every key, defaults included (an unset optional key is left out), so that the text is the
  // complete record of the run.
  auto fields = [&](const char* table, const std::vector<Field<Scene>>& fs) {
    o << "\n[" << table << "]\n";
    for (const auto& f : fs) {
      const FieldValue v = f.get(sc);
      if (!std::holds_alternative<std::monostate>(v)) o << f.name << " = " << toml_value(v) << "\n";
    }
  };
  fields("analysis", scene_analysis_fields());
  if (sc.kind == SceneKind::layer) {
    fields("layer", scene_layer_fields());
    fields("output", std::vector<Field<Scene>>(scene_output_fields().begin(), scene_output_fields().begin() + 2));
  } else {
    fields("output", scene_output_fields());
  }
  if (sc.sweep) {
    o << "\n[sweep]\nparameter = " << toml_quote(sc.sweep->parameter) << "\nvalues = [";
    for (size_t i = 0; i < sc.sweep->values.size(); ++i) o << (i ? ", " : "") << toml_double(sc.sweep->values[i]);
    o << "]\n";
    if (!sc.sweep->extra.empty()) {
      o << "extra = [";
      for (size_t i = 0; i < sc.sweep->extra.size(); ++i) {
        o << (i ? ", " : "") << "{ ";
        for (size_t j = 0; j < sc.sweep->extra[i].size(); ++j)
          o << (j ? ", " : "") << sc.sweep->extra[i][j].first << " = " << toml_double(sc.sweep->extra[i][j].second);
        o << " }";
      }
      o << "]\n";
    }
  }
  return o.str();
}

}  // namespace gt
