#include "runtime/scene/scene.hpp"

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
#include "runtime/scene/schema.hpp"
#include "runtime/scene/table_reader.hpp"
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

// The range of one [model] value on its own (ParamInfo::check, the check of
// ModelParams::validate), so that its message can be prefixed with this key's line. What
// depends on the other keys (the law's parameters, f_initial under hertz_mindlin) is checked
// once the table is read.
void validate_model_value(const Parser& P, const toml::node& n, const std::string& key, double v) {
  try {
    find_param_info(key)->check(v);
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
    p.set(k, v);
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



// [output] series (np nullptr: left out, the default series of the band and polar choices):
// distinct names, each allowed by the [analysis] choices.
void read_series(const Parser& P, const toml::node* np, const std::string& S, Scene& sc) {
  if (!np) {
    sc.output.series = default_series(sc.band, sc.polar);
    return;
  }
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
}

// [sweep]: the parameter, its values and the extra cases, each case checked as it would run
// (case_params) at its line.
Sweep read_sweep(const Parser& P, const toml::table& t, const Scene& sc) {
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
  return sw;
}

}  // namespace

// [model] (tp nullptr: left out): each number checked on its own at its line, f_initial's
// reading or number, the law by name, then the checks across parameters.
void read_model_table(const Parser& P, const toml::table* tp, Scene& sc) {
  static const toml::table kNone;
  const toml::table& t = tp ? *tp : kNone;
  const std::string S = "[model]";
  P.check_keys(t, S, ModelParams::names());
  for (const auto& key : numeric_model_keys()) {
    const toml::node* n = t.get(key);
    if (!n) continue;  // the default of ModelParams
    const double v = P.number(*n, S, key, model_range(key));
    validate_model_value(P, *n, key, v);
    sc.model.set(key, v);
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

  // ------------------------------------------------------------ [model]
  read_model_table(P, table("model"), sc);

  // ------------------------------------------------------------ [analysis]
  read_field_table(P, table("analysis"), "[analysis]", scene_analysis_fields(), sc);

  // ------------------------------------------------------------ [layer] (shearband layer)
  if (layer) {
    const toml::table* t = table("layer");
    const std::string S = "[layer]";
    read_field_table(P, t, S, scene_layer_fields(), sc);
    if (sc.layer.start_gamma && *sc.layer.start_gamma >= sc.layer.gamma_stop)
      P.out_of_range(*t->get("start_gamma"), S, "start_gamma",
                     "in [0, gamma_stop = " + format_double(sc.layer.gamma_stop) + ")");
  }

  // ------------------------------------------------------------ [output]
  if (layer) {
    const toml::table* t = table("output");
    const std::vector<Field<Scene>> fields(scene_output_fields().begin(), scene_output_fields().begin() + 2);
    sc.output.name = default_output_name(source);
    read_field_table(P, t, "[output]", fields, sc);
  } else {
    const toml::table* t = table("output");
    const std::string S = "[output]";
    const auto& fields = scene_output_fields();
    if (t) P.check_keys(*t, S, names_of(fields));
    sc.output.name = default_output_name(source);
    read_fields(P, t, S, fields, sc);
    read_series(P, t ? t->get("series") : nullptr, S, sc);
    check_fields(P, t, S, fields, sc);
  }

  // ------------------------------------------------------------ [sweep]
  if (const toml::table* t = table("sweep")) sc.sweep = read_sweep(P, *t, sc);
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
  for (const auto& k : numeric_model_keys())  // the law's own: another law's parameter would be refused
    if (param_listed_under(*find_param_info(k), sc.model.law)) o << k << " = " << toml_double(sc.model.get(k)) << "\n";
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
