// The shearband-fe scene (fe_scene.hpp).
#include "runtime/fe/fe_scene.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "fe_default_scene.hpp"
#include "runtime/core/text.hpp"
#include "runtime/io/schema.hpp"

namespace gt::fe {

namespace {

template <class T>
Field<T> positive(std::string name, double T::*m, std::string doc, double hi = 1e6) {
  const std::string r = "(0, " + format_double(hi) + "]";
  return number_field<T>(std::move(name), m, std::move(doc), [r](const T&) { return r; },
                         [hi](const T&, double v) { return v > 0 && v <= hi; });
}
template <class T>
Field<T> in_range(std::string name, double T::*m, std::string doc, double lo, double hi) {
  const std::string r = "[" + format_double(lo) + ", " + format_double(hi) + "]";
  return number_field<T>(std::move(name), m, std::move(doc), [r](const T&) { return r; },
                         [lo, hi](const T&, double v) { return v >= lo && v <= hi; });
}
template <class T>
Field<T> choice_string(std::string name, std::string T::*m, std::string doc, std::vector<std::string> choices) {
  Field<T> f;
  f.name = std::move(name);
  f.kind = FieldKind::choice;
  f.doc = std::move(doc);
  f.choices = choices;
  f.get = [m](const T& t) { return FieldValue(t.*m); };
  f.set = [m](T& t, const FieldValue& v) { t.*m = std::get<std::string>(v); };
  const std::string r = list_text(choices, true);
  f.range = [r](const T&) { return r; };
  return f;
}

std::string toml_text(const FieldValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) {
    std::string o = "\"";
    for (char c : *s) o += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return o + "\"";
  }
  if (const auto* d = std::get_if<double>(&v)) {
    std::string t = format_double(*d);
    if (t.find_first_of(".eEn") == std::string::npos) t += ".0";  // stays a float in TOML
    return t;
  }
  return field_text(v);
}

[[noreturn]] void fail(const std::string& source, const toml::node* n, const std::string& msg) {
  const unsigned line = n ? n->source().begin.line : 1;
  throw SceneError(source + ", line " + std::to_string(line) + ": " + msg);  // as the `run` parser
}

// A TOML value as a FieldValue of kind k (integers are accepted where numbers are wanted).
FieldValue read_value(const toml::node& n, FieldKind k) {
  switch (k) {
    case FieldKind::number:
      if (auto d = n.value<double>(); d && n.is_number()) return *d;
      break;
    case FieldKind::integer:
      if (auto i = n.as_integer()) return std::int64_t{i->get()};
      break;
    case FieldKind::boolean:
      if (auto b = n.as_boolean()) return b->get();
      break;
    case FieldKind::choice:
    case FieldKind::text:
      if (auto s = n.as_string()) return s->get();
      break;
    case FieldKind::text_list:
      break;
  }
  return std::monostate{};
}

const char* kind_text(FieldKind k) {
  switch (k) {
    case FieldKind::number: return "a number";
    case FieldKind::integer: return "an integer";
    case FieldKind::boolean: return "true or false";
    case FieldKind::choice: return "a string";
    case FieldKind::text: return "a string";
    case FieldKind::text_list: return "an array of strings";
  }
  return "?";
}

template <class T>
void read_table(const toml::table* t, const std::string& table, const std::vector<Field<T>>& fields, T& out,
                const std::string& source) {
  if (t) {
    for (const auto& [k, node] : *t) {
      bool known = false;
      for (const auto& f : fields) known |= f.name == k.str();
      if (!known) {
        std::vector<std::string> names;
        for (const auto& f : fields) names.push_back(f.name);
        fail(source, &node, "[" + table + "] unknown key '" + std::string(k.str()) + "' (allowed: " + list_text(names, false) + ")");
      }
    }
    for (const auto& f : fields) {
      const toml::node* n = t->get(f.name);
      if (!n) continue;
      const FieldValue v = read_value(*n, f.kind);
      if (std::holds_alternative<std::monostate>(v))
        fail(source, n, "[" + table + "] " + f.name + " must be " + kind_text(f.kind) + " in " + f.range(out));
      if (!field_allows(f, out, v) && f.depends_on.empty())
        fail(source, n, "[" + table + "] " + f.name + " = " + field_text(v) + " is out of range: allowed " + f.range(out));
      f.set(out, v);
    }
  }
  if (auto bad = first_violation(fields, out)) {
    const toml::node* n = t ? t->get(bad->field->name) : nullptr;
    fail(source, n, "[" + table + "] " + bad->field->name + " = " + field_text(bad->value) + " is out of range: allowed " + bad->range);
  }
}

template <class T>
void write_table(std::ostringstream& o, const char* table, const std::vector<Field<T>>& fields, const T& t) {
  o << "\n[" << table << "]\n";
  for (const auto& f : fields) o << f.name << " = " << toml_text(f.get(t)) << "\n";
}

template <class T>
void help_table(std::ostringstream& o, const char* table, const std::vector<Field<T>>& fields) {
  o << "[" << table << "]\n";
  for (const auto& f : fields)
    o << "  " << f.name << " (default " << toml_text(f.get(T{})) << "): " << f.doc << "; " << f.range(T{}) << "\n";
}

}  // namespace

const std::vector<Field<SpecimenSpec>>& specimen_fields() {
  using S = SpecimenSpec;
  static const std::vector<Field<S>> t = [] {
    std::vector<Field<S>> v;
    v.push_back(positive<S>("W", &S::W, "specimen width [particle diameters 2R]", 1e4));
    v.push_back(positive<S>("H", &S::H, "specimen height [diameters]", 1e4));
    auto h = number_field<S>("h", &S::h, "element size [diameters]; nx = round(W/h), ny = round(H/h), each >= 1",
                             [](const S& s) { return "(0, min(W, H)] = (0, " + format_double(std::min(s.W, s.H)) + "]"; },
                             [](const S& s, double x) { return x > 0 && x <= std::min(s.W, s.H) && s.W / x * (s.H / x) <= 4e6; },
                             "W");
    v.push_back(h);
    v.push_back(integer_field<S>("u_degree", &S::u_degree, "polynomial degree of u (FE_Q)", 1, 4));
    v.push_back(integer_field<S>("omega_degree", &S::omega_degree, "polynomial degree of the micro-rotation (FE_Q)", 1, 4));
    v.push_back(choice_string<S>("platens", &S::platens,
                                 "smooth: u1 free (one point fixed), m = 0; rough: also omega = 0 on both platens",
                                 {"smooth", "rough"}));
    v.push_back(choice_string<S>("imperfection", &S::imperfection,
                                 "weak_zone: nu0 + weak_dnu0 in the cells within weak_radius of (weak_x, weak_y); random: a "
                                 "seeded field nu0 + weak_dnu0 k/random_levels; none: homogeneous",
                                 {"weak_zone", "random", "none"}));
    v.push_back(in_range<S>("weak_dnu0", &S::weak_dnu0, "void-ratio increase of the imperfection", 0.0, 0.2));
    auto wx = number_field<S>("weak_x", &S::weak_x, "weak zone centre [diameters from the left side]",
                              [](const S& s) { return "[0, W] = [0, " + format_double(s.W) + "]"; },
                              [](const S& s, double x) { return x >= 0 && x <= s.W; }, "W");
    v.push_back(wx);
    auto wy = number_field<S>("weak_y", &S::weak_y, "weak zone centre [diameters from the bottom]",
                              [](const S& s) { return "[0, H] = [0, " + format_double(s.H) + "]"; },
                              [](const S& s, double y) { return y >= 0 && y <= s.H; }, "H");
    v.push_back(wy);
    v.push_back(positive<S>("weak_radius", &S::weak_radius, "weak zone radius [diameters]", 1e4));
    v.push_back(integer_field<S>("seed", &S::seed, "seed of the random imperfection", 0, 2147483647));
    v.push_back(integer_field<S>("random_levels", &S::random_levels, "levels of the random imperfection (materials)", 1, 64));
    return v;
  }();
  return t;
}

const std::vector<Field<LoadingSpec>>& loading_fields() {
  using L = LoadingSpec;
  static const std::vector<Field<L>> t = [] {
    std::vector<Field<L>> v;
    v.push_back(in_range<L>("strain_max", &L::strain_max, "last nominal axial strain Delta/H of the top platen (compression)",
                            1e-8, 0.5));
    auto st = number_field<L>("strain_step", &L::strain_step, "Delta/H per load step (halved on non-convergence)",
                              [](const L& l) { return "(0, strain_max] = (0, " + format_double(l.strain_max) + "]"; },
                              [](const L& l, double x) { return x > 0 && x <= l.strain_max && l.strain_max / x <= 1e5; },
                              "strain_max");
    v.push_back(st);
    v.push_back(integer_field<L>("max_cuts", &L::max_cuts, "halvings of a load step before the run stops", 0, 30));
    v.push_back(choice_string<L>("lateral", &L::lateral,
                                 "lateral dead load: initial = sigma11 held at the model's stress at q = 0", {"initial"}));
    v.push_back(choice_string<L>("solver", &L::solver, "linear solver: MUMPS direct, or GMRES with BoomerAMG",
                                 {"mumps", "gmres_amg"}));
    v.push_back(in_range<L>("newton_rtol", &L::newton_rtol, "Newton: |R|inf <= newton_rtol |f_int|inf", 1e-15, 1e-3));
    v.push_back(integer_field<L>("newton_max", &L::newton_max, "Newton iterations per step", 1, 200));
    v.push_back(bool_field<L>("stop_after_band", &L::stop_after_band, "stop steps_after_band steps after the band forms"));
    v.push_back(integer_field<L>("steps_after_band", &L::steps_after_band, "steps run after the band forms", 0, 100000));
    v.push_back(choice_string<L>("void_ratio_limit", &L::void_ratio_limit,
                                 "void ratio outside (3.23): stop (Newton fails there) | extrapolate N past 6 (dense side) | "
                                 "clamp N at 6 (as [analysis] void_ratio_limit of `shearband run`)",
                                 {"stop", "extrapolate", "clamp"}));
    v.push_back(choice_string<L>("control", &L::control,
                                 "load control: displacement (Delta prescribed, stop when a step fails after max_cuts) | "
                                 "auto (Delta, then arc length when a Delta step fails after its halvings) | arc_length "
                                 "(from step 2; Crisfield's cylindrical constraint on the increment of u/D and omega)",
                                 {"displacement", "auto", "arc_length"}));
    v.push_back(integer_field<L>("arc_steps_max", &L::arc_steps_max, "arc-length steps before the run stops", 1, 100000));
    return v;
  }();
  return t;
}

const std::vector<Field<FeOutputSpec>>& fe_output_fields() {
  using O = FeOutputSpec;
  static const std::vector<Field<O>> t = [] {
    std::vector<Field<O>> v;
    Field<O> name;
    name.name = "name";
    name.kind = FieldKind::text;
    name.doc = "default output directory out/<name> (--out overrides)";
    name.get = [](const O& o) { return FieldValue(o.name); };
    name.set = [](O& o, const FieldValue& x) { o.name = std::get<std::string>(x); };
    name.range = [](const O&) { return std::string("a directory name of letters, digits, '.', '_', '-'"); };
    name.ok = [](const O&, const FieldValue& x) { return is_output_name(std::get<std::string>(x)); };
    v.push_back(name);
    v.push_back(bool_field<O>("plots", &O::plots, "PNGs by scripts/plot_fe.py (matplotlib)"));
    v.push_back(integer_field<O>("vtu_every", &O::vtu_every, "a PVTU/VTU every this many steps and at the end (0: the end only)",
                                 0, 1000000));
    v.push_back(integer_field<O>("picture_count", &O::picture_count, "field pictures at this many steps over the run", 1, 20));
    // 2: an overlap of 2R puts two centres together (as [analysis] overlap_warning of `shearband run`).
    v.push_back(in_range<O>("overlap_warning", &O::overlap_warning,
                            "warn when the largest contact overlap -f_n/k_n of a cell passes this, in R (0 = off; the run completes)",
                            0, 2));
    return v;
  }();
  return t;
}

FeScene parse_fe_scene(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw SceneError(source + ", line " + std::to_string(e.source().begin.line) + ": TOML syntax error: " +
                     std::string(e.description()));
  }
  for (const auto& [k, node] : root) {
    const std::string key(k.str());
    if (key != "description" && key != "model" && key != "specimen" && key != "loading" && key != "output")
      fail(source, &node, "unknown top-level key '" + key + "' (allowed: description, model, specimen, loading, output)");
    if (key != "description" && !node.is_table()) fail(source, &node, "'" + key + "' must be a table [" + key + "]");
  }
  FeScene sc;
  sc.source = source;
  // [model] and description through the `run` parser, on the text with every other table's lines
  // commented out, so that its messages keep their line numbers.
  {
    std::string kept;
    std::istringstream in{std::string(text)};
    std::string line;
    bool keep = true;
    while (std::getline(in, line)) {
      const auto b = line.find_first_not_of(" \t");
      if (b != std::string::npos && line[b] == '[') keep = line.compare(b, 7, "[model]") == 0;
      kept += (keep ? line : "# " + line) + "\n";
    }
    if (!root.get("model") && !root.get("description")) kept += "[model]\n";
    sc.base = parse_scene(kept, source);
  }
  auto table = [&](const char* k) { return root.get(k) ? root.get(k)->as_table() : nullptr; };
  read_table(table("specimen"), "specimen", specimen_fields(), sc.specimen, source);
  read_table(table("loading"), "loading", loading_fields(), sc.loading, source);
  read_table(table("output"), "output", fe_output_fields(), sc.output, source);
  return sc;
}

FeScene load_fe_scene(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw SceneError(path + ": cannot read the scene file");
  std::ostringstream b;
  b << f.rdbuf();
  return parse_fe_scene(b.str(), path);
}

std::string_view fe_default_scene_text() { return kFeDefaultScene; }
FeScene fe_default_scene() { return parse_fe_scene(kFeDefaultScene, "<embedded default FE scene>"); }

std::string fe_to_toml(const FeScene& s) {
  std::ostringstream o;
  // The [model] table (and description) as `run` writes them.
  const std::string full = to_toml(s.base);
  const auto a = full.find("\n[model]");
  const auto b = full.find("\n[", a + 2);
  o << "# shearband-fe scene, every key resolved (written by shearband-fe)\n";
  if (!s.base.description.empty()) o << "description = " << toml_text(FieldValue(s.base.description)) << "\n";
  o << full.substr(a, b - a) << "\n";
  write_table(o, "specimen", specimen_fields(), s.specimen);
  write_table(o, "loading", loading_fields(), s.loading);
  write_table(o, "output", fe_output_fields(), s.output);
  return o.str();
}

std::string fe_keys_help() {
  std::ostringstream o;
  o << "[model]: the keys of `shearband run --help` ([model] of scenes/default.toml)\n";
  help_table(o, "specimen", specimen_fields());
  help_table(o, "loading", loading_fields());
  help_table(o, "output", fe_output_fields());
  return o.str();
}

}  // namespace gt::fe
