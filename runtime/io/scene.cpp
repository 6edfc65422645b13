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
  // A finite number satisfying ok(v).
  template <class Ok>
  double number_in(const toml::table& t, const std::string& section, const std::string& key,
                   const std::string& range, Ok ok) const {
    const toml::node& n = need(t, section, key, range);
    const double v = number(n, section, key, range);
    if (!std::isfinite(v) || !ok(v)) out_of_range(n, section, key, range);
    return v;
  }
  template <class Ok>
  int64_t integer_in(const toml::table& t, const std::string& section, const std::string& key,
                     const std::string& range, Ok ok) const {
    const toml::node& n = need(t, section, key, range);
    auto v = n.as_integer();
    if (!v) wrong_type(n, section, key, "an integer", range);
    if (!ok(v->get())) out_of_range(n, section, key, range);
    return v->get();
  }
  bool boolean(const toml::table& t, const std::string& section, const std::string& key) const {
    const toml::node& n = need(t, section, key, "true, false");
    auto v = n.as_boolean();
    if (!v) wrong_type(n, section, key, "a boolean", "true, false");
    return v->get();
  }
  std::string string(const toml::node& n, const std::string& section, const std::string& key,
                     const std::string& range) const {
    auto v = n.as_string();
    if (!v) wrong_type(n, section, key, "a string", range);
    return v->get();
  }
  // One of a fixed set of strings; returns its index.
  size_t choice(const toml::table& t, const std::string& section, const std::string& key,
                const std::vector<std::string>& allowed) const {
    const std::string range = list_of(allowed, true);
    const toml::node& n = need(t, section, key, range);
    const std::string s = string(n, section, key, range);
    const auto it = std::find(allowed.begin(), allowed.end(), s);
    if (it == allowed.end()) out_of_range(n, section, key, "one of " + range + did_you_mean(s, allowed, '"'));
    return static_cast<size_t>(it - allowed.begin());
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


const char* spin_name(Spin s) { return s == Spin::continuum ? "continuum" : "cosserat"; }
const char* thickness_name(Thickness t) {
  return t == Thickness::pi_over_beta ? "pi_over_beta" : "two_pi_over_beta";
}
const char* lateral_name(Lateral l) {
  return l == Lateral::sigma11_constant ? "sigma11_constant" : "eps11_constant";
}
const char* step_control_name(StepControl s) { return s == StepControl::fixed ? "fixed" : "adaptive"; }

std::string FInitialSpec::text() const {
  switch (kind) {
    case Kind::printed: return "printed";
    case Kind::g_kn_R: return "g_kn_R";
    case Kind::value: return format_double(value);
  }
  return "?";
}

std::optional<double> FInitialSpec::resolve(const ModelParams& p) const {
  switch (kind) {
    case Kind::printed: return std::nullopt;  // ModelParams: (3.2) as printed, −g k_n R/(2π)
    case Kind::g_kn_R: return -p.g * p.k_n * p.R;
    case Kind::value: return value;
  }
  return std::nullopt;
}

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

Scene parse_scene(std::string_view text, const std::string& source) {
  const Parser P(source);
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
    P.fail(1, "the scene is empty: it needs the tables [model], [analysis] and [output] (see scenes/default.toml)");
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    P.fail(e.source().begin.line, std::string("TOML syntax error: ") + std::string(e.description()));
  }
  Scene sc;
  sc.source = source;

  P.check_keys(root, "the top level", {"description", "model", "analysis", "output", "sweep"});
  if (const toml::node* d = root.get("description")) sc.description = P.string(*d, "the top level", "description", "any text");
  auto table = [&](const std::string& key, bool required) -> const toml::table* {
    const toml::node* n = root.get(key);
    if (!n) {
      if (required)
        P.fail(1, "the scene has no [" + key + "] table (required tables: [model], [analysis], [output]; "
                  "see scenes/default.toml)");
      return nullptr;
    }
    if (!n->is_table()) P.wrong_type(*n, "the top level", key, "a table", "[" + key + "]");
    return n->as_table();
  };

  // ------------------------------------------------------------ [model]
  {
    const toml::table& t = *table("model", true);
    const std::string S = "[model]";
    P.check_keys(t, S, ModelParams::names());
    for (const auto& key : numeric_model_keys()) {
      const std::string r = model_range(key);
      const toml::node& n = P.need(t, S, key, r);
      const double v = P.number(n, S, key, r);
      validate_model_value(P, n, key, v);
      sc.model.set(key, format_double(v));
    }
    {
      const std::string r = model_range("f_initial");
      const toml::node& n = P.need(t, S, "f_initial", r);
      if (auto s = n.as_string()) {
        if (s->get() == "printed") sc.f_initial.kind = FInitialSpec::Kind::printed;
        else if (s->get() == "g_kn_R") sc.f_initial.kind = FInitialSpec::Kind::g_kn_R;
        else P.out_of_range(n, S, "f_initial", r);
      } else if (n.is_number()) {
        const double v = P.number(n, S, "f_initial", r);
        validate_model_value(P, n, "f_initial", v);
        sc.f_initial = {FInitialSpec::Kind::value, v};
      } else {
        P.wrong_type(n, S, "f_initial", "a string or a number", r);
      }
    }
    {
      const std::string r = model_range("law");
      const toml::node& n = P.need(t, S, "law", r);
      sc.model.law = P.string(n, S, "law", r);
      try {
        (void)find_law(sc.model.law);
      } catch (const std::invalid_argument& e) {
        P.fail(Parser::line_of(n), e.what());
      }
    }
    sc.model.f_initial = sc.f_initial.resolve(sc.model);
    try {
      sc.model.validate();
    } catch (const std::invalid_argument& e) {
      // A check across parameters: name the line of the parameter the message names.
      uint32_t line = Parser::line_of(t);
      const std::string msg = e.what();
      for (const auto& key : ModelParams::names())
        if (msg.rfind("parameter " + key + " ", 0) == 0 && t.get(key)) line = Parser::line_of(*t.get(key));
      P.fail(line, msg);
    }
  }

  // ------------------------------------------------------------ [analysis]
  {
    const toml::table& t = *table("analysis", true);
    const std::string S = "[analysis]";
    P.check_keys(t, S,
                 {"spin", "thickness", "lateral", "step_control", "scan_from_deg", "scan_to_deg", "scan_step_deg",
                  "path_dgamma", "path_gamma_max", "onset_tol", "inclination_tol_deg", "band_inclination_deg",
                  "band", "band_dgamma", "band_gamma_stop", "profile_points", "profile_extent_diameters", "polar",
                  "polar_points"});
    AnalysisOptions& a = sc.analysis;
    a.spin = P.choice(t, S, "spin", {"continuum", "cosserat"}) == 0 ? Spin::continuum : Spin::cosserat;
    a.thickness = P.choice(t, S, "thickness", {"pi_over_beta", "two_pi_over_beta"}) == 0 ? Thickness::pi_over_beta
                                                                                          : Thickness::two_pi_over_beta;
    a.lateral = P.choice(t, S, "lateral", {"sigma11_constant", "eps11_constant"}) == 0 ? Lateral::sigma11_constant
                                                                                       : Lateral::eps11_constant;
    a.step_control = P.choice(t, S, "step_control", {"fixed", "adaptive"}) == 0 ? StepControl::fixed
                                                                                : StepControl::adaptive;
    a.scan_from_deg = P.number_in(t, S, "scan_from_deg", "in [0, 90)", [](double v) { return v >= 0 && v < 90; });
    const double from = a.scan_from_deg;
    a.scan_to_deg = P.number_in(t, S, "scan_to_deg", "in (scan_from_deg = " + format_double(from) + ", 90]",
                                [&](double v) { return v > from && v <= 90; });
    // Lower bounds keep a run finite: at most 9e4 inclinations, 1e5 path states, 1e5 band steps.
    a.scan_step_deg = P.number_in(t, S, "scan_step_deg", "in [0.001, 90]", [](double v) { return v >= 0.001 && v <= 90; });
    a.path_dgamma = P.number_in(t, S, "path_dgamma", "in [1e-05, 0.1]", [](double v) { return v >= 1e-5 && v <= 0.1; });
    const double dg = a.path_dgamma;
    a.path_gamma_max = P.number_in(t, S, "path_gamma_max", "in (path_dgamma = " + format_double(dg) + ", 1]",
                                   [&](double v) { return v > dg && v <= 1; });
    a.onset_tol = P.number_in(t, S, "onset_tol", "in [1e-14, path_dgamma = " + format_double(dg) + ")",
                              [&](double v) { return v >= 1e-14 && v < dg; });
    a.inclination_tol_deg =
        P.number_in(t, S, "inclination_tol_deg", "in (0, 10]", [](double v) { return v > 0 && v <= 10; });
    if (t.get("band_inclination_deg"))
      a.band_inclination_deg = P.number_in(t, S, "band_inclination_deg", "in (0, 90) (or leave the key out)",
                                           [](double v) { return v > 0 && v < 90; });
    else
      a.band_inclination_deg.reset();
    sc.band = P.boolean(t, S, "band");
    a.band_gamma_stop =
        P.number_in(t, S, "band_gamma_stop", "in (0, 1]", [](double v) { return v > 0 && v <= 1; });
    const double stop = a.band_gamma_stop;
    a.band_dgamma = P.number_in(t, S, "band_dgamma", "in [1e-05, band_gamma_stop = " + format_double(stop) + ")",
                                [&](double v) { return v >= 1e-5 && v < stop; });
    a.profile_points = static_cast<int>(
        P.integer_in(t, S, "profile_points", "an integer in [3, 20001]", [](int64_t v) { return v >= 3 && v <= 20001; }));
    a.profile_extent_diameters = P.number_in(t, S, "profile_extent_diameters", "in (0, 10000]",
                                             [](double v) { return v > 0 && v <= 10000; });
    sc.polar = P.boolean(t, S, "polar");
    sc.polar_points = static_cast<int>(P.integer_in(t, S, "polar_points", "an integer in [8, 1000000]",
                                                    [](int64_t v) { return v >= 8 && v <= 1000000; }));
  }

  // ------------------------------------------------------------ [output]
  {
    const toml::table& t = *table("output", true);
    const std::string S = "[output]";
    P.check_keys(t, S, {"name", "plots", "series"});
    {
      const std::string r = "a non-empty directory name of letters, digits, '.', '_', '-' (not \".\" or \"..\")";
      const toml::node& n = P.need(t, S, "name", r);
      sc.output.name = P.string(n, S, "name", r);
      const std::string& s = sc.output.name;
      const bool ok = !s.empty() && s.size() <= 200 && s != "." && s != ".." && sanitize(s) == s;
      if (!ok) P.out_of_range(n, S, "name", r);
    }
    sc.output.plots = P.boolean(t, S, "plots");
    {
      const std::string r = "an array of distinct strings from " + list_of(kSeriesNames, true);
      const toml::node& n = P.need(t, S, "series", r);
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
        const bool needs_band =
            s == "band_evolution" || s == "profile" || s == "profile_history" || s == "polar_band";
        const bool needs_polar = s == "polar_onset" || s == "polar_band";
        if (needs_band && !sc.band)
          P.out_of_range(e, S, key, "only with [analysis] band = true (it is false)");
        if (needs_polar && !sc.polar)
          P.out_of_range(e, S, key, "only with [analysis] polar = true (it is false)");
      }
      for (const auto& s : kSeriesNames)
        if (seen.count(s)) sc.output.series.push_back(s);
    }
  }

  // ------------------------------------------------------------ [sweep]
  if (const toml::table* tp = table("sweep", false)) {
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

Scene load_scene(const std::filesystem::path& path) {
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
  return parse_scene(s.str(), path.string());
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
  const AnalysisOptions& a = sc.analysis;
  o << "\n[analysis]\n"
    << "spin = " << toml_quote(spin_name(a.spin)) << "\n"
    << "thickness = " << toml_quote(thickness_name(a.thickness)) << "\n"
    << "lateral = " << toml_quote(lateral_name(a.lateral)) << "\n"
    << "step_control = " << toml_quote(step_control_name(a.step_control)) << "\n"
    << "scan_from_deg = " << toml_double(a.scan_from_deg) << "\n"
    << "scan_to_deg = " << toml_double(a.scan_to_deg) << "\n"
    << "scan_step_deg = " << toml_double(a.scan_step_deg) << "\n"
    << "path_dgamma = " << toml_double(a.path_dgamma) << "\n"
    << "path_gamma_max = " << toml_double(a.path_gamma_max) << "\n"
    << "onset_tol = " << toml_double(a.onset_tol) << "\n"
    << "inclination_tol_deg = " << toml_double(a.inclination_tol_deg) << "\n";
  if (a.band_inclination_deg) o << "band_inclination_deg = " << toml_double(*a.band_inclination_deg) << "\n";
  o << "band = " << (sc.band ? "true" : "false") << "\n"
    << "band_dgamma = " << toml_double(a.band_dgamma) << "\n"
    << "band_gamma_stop = " << toml_double(a.band_gamma_stop) << "\n"
    << "profile_points = " << a.profile_points << "\n"
    << "profile_extent_diameters = " << toml_double(a.profile_extent_diameters) << "\n"
    << "polar = " << (sc.polar ? "true" : "false") << "\n"
    << "polar_points = " << sc.polar_points << "\n";
  o << "\n[output]\nname = " << toml_quote(sc.output.name) << "\nplots = " << (sc.output.plots ? "true" : "false")
    << "\nseries = [";
  for (size_t i = 0; i < sc.output.series.size(); ++i) o << (i ? ", " : "") << toml_quote(sc.output.series[i]);
  o << "]\n";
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
