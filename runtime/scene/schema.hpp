// The tables of a scene's [analysis] and [output] keys (runtime/analysis/field.hpp): the scene
// parser, to_toml, the summary's "options" and `shearband run --help` read them. [model] is the
// parameter table of gt/params.hpp (param_info) plus f_initial's readings and law.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "runtime/analysis/field.hpp"

namespace gt {

struct Scene;  // runtime/scene/scene.hpp: declared, not included, so that scene and schema do not include each other

// analysis_fields() (runtime/analysis/option_fields.hpp) as fields of Scene, with the scene's own
// band (after band_inclination_deg), polar and polar_points (last).
const std::vector<Field<Scene>>& scene_analysis_fields();

// [layer] (shearband layer): runtime/layer/layer_fields.hpp as fields of Scene.
const std::vector<Field<Scene>>& scene_layer_fields();

// name, plots, series (in this order: a layer scene's [output] has the first two). series' elements are checked by the parser (each a known series, once,
// and only with the band or polar data it needs); its default depends on band and polar.
const std::vector<Field<Scene>>& scene_output_fields();

// A directory-safe name: letters, digits, '.', '_', '-', not "." or "..", at most 200 characters.
bool is_output_name(const std::string& s);

// The [output] name key of an output table T (member m, checked by is_output_name), for `run`,
// `layer` and shearband-fe alike; range: the allowed names as the messages state them.
template <class T>
Field<T> output_name_field(std::string T::*m, std::string range, std::string default_note = "") {
  Field<T> f;
  f.name = "name";
  f.kind = FieldKind::text;
  f.doc = "default output directory out/<name> (--out overrides)";
  f.default_note = std::move(default_note);
  f.get = [m](const T& o) { return FieldValue(o.*m); };
  f.set = [m](T& o, const FieldValue& x) { o.*m = std::get<std::string>(x); };
  f.range = [range](const T&) { return range; };
  f.ok = [](const T&, const FieldValue& x) { return is_output_name(std::get<std::string>(x)); };
  return f;
}
// [output] name when the scene leaves it out: the scene file's name without its extension, made
// directory-safe ("scene" if nothing is left).
std::string default_output_name(const std::string& source);
// [output] series when the scene leaves it out: every series that band and polar allow.
std::vector<std::string> default_series(bool band, bool polar);
// Whether series s needs the band evolution / the polar data.
bool series_needs_band(const std::string& s);
bool series_needs_polar(const std::string& s);

}  // namespace gt

namespace gt {

// The keys of a scene for `shearband run --help`: per table, each key with its default, meaning
// and allowed range, from the tables above and param_info().
std::string scene_keys_help();
// The parameters for --set (`shearband eval/path --help`), from param_info().
std::string params_help();

}  // namespace gt
