// The shearband-fe scene (fe_scene.hpp).
#include "runtime/fe/fe_scene.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "fe_default_scene.hpp"
#include "runtime/core/text.hpp"
#include "runtime/scene/schema.hpp"
#include "runtime/scene/table_reader.hpp"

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

template <class T>
void write_table(std::ostringstream& o, const char* table, const std::vector<Field<T>>& fields, const T& t) {
  o << "\n[" << table << "]\n";
  for (const auto& f : fields) o << f.name << " = " << toml_value(f.get(t)) << "\n";
}

template <class T>
void help_table(std::ostringstream& o, const char* table, const std::vector<Field<T>>& fields) {
  o << "[" << table << "]\n";
  for (const auto& f : fields)
    o << "  " << f.name << " (default " << toml_value(f.get(T{})) << "): " << f.doc << "; " << f.range(T{}) << "\n";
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
                                 "seeded field nu0 + weak_dnu0 k/random_levels; none: homogeneous; eigenmode: a first pass "
                                 "without imperfection (max(6, eigenvalues) eigenvalues) to the step where the lowest real part of the tangent's eigenvalues first is negative (the "
                                 "last step if it does not), then nu0 + weak_dnu0 k/random_levels with k = round(levels "
                                 "gamma_mode/max gamma_mode) per cell, gamma_mode the mode's shear strain",
                                 {"weak_zone", "random", "none", "eigenmode"}));
    v.push_back(in_range<S>("weak_dnu0", &S::weak_dnu0, "void-ratio increase of the imperfection (random, eigenmode: the largest)", 0.0, 0.2));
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
    v.push_back(integer_field<S>("random_levels", &S::random_levels, "levels of the random and eigenmode imperfections (materials)", 1, 64));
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
    v.push_back(choice_string<L>("solver", &L::solver, "linear solver: MUMPS direct, GMRES with BoomerAMG, or GMRES with GAMG given the rigid modes",
                                 {"mumps", "gmres_amg", "gamg"}));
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
    v.push_back(output_name_field<O>(&O::name, "a directory name of letters, digits, '.', '_', '-'"));
    v.push_back(bool_field<O>("plots", &O::plots, "PNGs by runtime/plot/plot_fe.py (matplotlib)"));
    v.push_back(integer_field<O>("vtu_every", &O::vtu_every, "a PVTU/VTU every this many steps and at the end (0: the end only)",
                                 0, 1000000));
    v.push_back(integer_field<O>("picture_count", &O::picture_count, "field pictures at this many steps over the run", 1, 20));
    // 2: an overlap of 2R puts two centres together (as [analysis] overlap_warning of `shearband run`).
    v.push_back(in_range<O>("overlap_warning", &O::overlap_warning,
                            "warn when the largest contact overlap (-f_n/k_n under the linear laws) of a cell passes this, in R (0 = off; the run completes)",
                            0, 2));
    v.push_back(integer_field<O>("eigenvalues", &O::eigenvalues,
                                 "the N eigenvalues nearest 0 of the tangent K x = lambda M x (free dofs, M the lumped L2 "
                                 "metric of (u/D, omega); SLEPc on a MUMPS factorisation whatever [loading] solver) at the start and "
                                 "every converged step, divided by the model's "
                                 "dsigma11/deps11 at q = 0: eigenvalues.csv, eigenmode.csv (the mode of the smallest real "
                                 "part at the first step where it is negative), summary.json eigenvalues (0 = off)",
                                 0, 50));
    return v;
  }();
  return t;
}

FeScene parse_fe_scene(std::string_view text, const std::string& source) {
  const Parser P(source);  // the `run` parser's reader and messages, table by table
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    P.fail(e.source().begin.line, std::string("TOML syntax error: ") + std::string(e.description()));
  }
  P.check_keys(root, "the top level", {"description", "model", "specimen", "loading", "output"});
  // A table, or nullptr when the scene leaves it out (its keys then take their defaults).
  auto table = [&](const std::string& key) -> const toml::table* {
    const toml::node* n = root.get(key);
    if (!n) return nullptr;
    if (!n->is_table()) P.wrong_type(*n, "the top level", key, "a table", "[" + key + "]");
    return n->as_table();
  };
  FeScene sc;
  sc.source = source;
  sc.base.source = source;
  if (const toml::node* d = root.get("description")) sc.base.description = P.string(*d, "the top level", "description", "any text");
  read_model_table(P, table("model"), sc.base);
  read_field_table(P, table("specimen"), "[specimen]", specimen_fields(), sc.specimen);
  read_field_table(P, table("loading"), "[loading]", loading_fields(), sc.loading);
  read_field_table(P, table("output"), "[output]", fe_output_fields(), sc.output);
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
  if (!s.base.description.empty()) o << "description = " << toml_value(FieldValue(s.base.description)) << "\n";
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
