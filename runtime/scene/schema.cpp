#include "runtime/scene/schema.hpp"
#include "runtime/scene/scene.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "runtime/analysis/option_fields.hpp"
#include "runtime/layer/layer_fields.hpp"

namespace gt {

namespace {

std::string directory_safe(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return o;
}

}  // namespace

bool is_output_name(const std::string& s) {
  return !s.empty() && s.size() <= 200 && s != "." && s != ".." && directory_safe(s) == s;
}

std::string default_output_name(const std::string& source) {
  std::string s = directory_safe(std::filesystem::path(source).stem().string()).substr(0, 200);
  return is_output_name(s) ? s : "scene";
}

bool series_needs_band(const std::string& s) {
  return s == "band_evolution" || s == "profile" || s == "profile_history" || s == "polar_band";
}
bool series_needs_polar(const std::string& s) { return s == "polar_onset" || s == "polar_band"; }

std::vector<std::string> default_series(bool band, bool polar) {
  std::vector<std::string> v;
  for (const auto& s : kSeriesNames)
    if ((band || !series_needs_band(s)) && (polar || !series_needs_polar(s))) v.push_back(s);
  return v;
}

const std::vector<Field<Scene>>& scene_analysis_fields() {
  static const std::vector<Field<Scene>> t = [] {
    std::vector<Field<Scene>> v;
    for (const auto& f : analysis_fields()) {
      if (f.name == "band_dgamma")
        v.push_back(bool_field<Scene>("band", &Scene::band, "run the band evolution after onset (SHEARBAND.md section 5)"));
      v.push_back(lift(f, &Scene::analysis));
    }
    v.push_back(bool_field<Scene>("polar", &Scene::polar, "polar contact forces at onset (and at the band's end if band)"));
    v.push_back(integer_field<Scene>("polar_points", &Scene::polar_points, "directions on [0, 360) deg", 8, 1000000));
    return v;
  }();
  return t;
}

const std::vector<Field<Scene>>& scene_layer_fields() {
  static const std::vector<Field<Scene>> t = [] {
    std::vector<Field<Scene>> v;
    for (const auto& f : layer::layer_fields()) v.push_back(lift(f, &Scene::layer));
    return v;
  }();
  return t;
}

const std::vector<Field<Scene>>& scene_output_fields() {
  static const std::vector<Field<Scene>> t = [] {
    std::vector<Field<Scene>> v;
    v.push_back(lift(output_name_field<SceneOutput>(
                         &SceneOutput::name,
                         "a non-empty directory name of letters, digits, '.', '_', '-' (not \".\" or \"..\")",
                         "the scene file's name without .toml"),
                     &Scene::output));
    v.push_back(lift(bool_field<SceneOutput>("plots", &SceneOutput::plots, "PNGs by runtime/plot/plot.py (--no-plots: none)"),
                     &Scene::output));
    Field<Scene> series;
    series.name = "series";
    series.kind = FieldKind::text_list;
    series.doc = "the CSV series to write (summary.json is always written)";
    series.choices = kSeriesNames;
    series.default_note = "every series that band and polar allow";
    series.get = [](const Scene& s) { return FieldValue(s.output.series); };
    series.set = [](Scene& s, const FieldValue& x) { s.output.series = std::get<std::vector<std::string>>(x); };
    series.range = [](const Scene&) { return "an array of distinct strings from " + list_text(kSeriesNames, true); };
    series.ok = [](const Scene& s, const FieldValue& x) {
      const auto& l = std::get<std::vector<std::string>>(x);
      for (size_t i = 0; i < l.size(); ++i) {
        if (std::find(kSeriesNames.begin(), kSeriesNames.end(), l[i]) == kSeriesNames.end()) return false;
        if (std::find(l.begin(), l.begin() + static_cast<long>(i), l[i]) != l.begin() + static_cast<long>(i)) return false;
        if ((series_needs_band(l[i]) && !s.band) || (series_needs_polar(l[i]) && !s.polar)) return false;
      }
      return true;
    };
    v.push_back(series);
    return v;
  }();
  return t;
}

}  // namespace gt

namespace gt {

namespace {

// "    key = default" padded, then the meaning and the range.
std::string help_line(const std::string& key, const std::string& def, const std::string& doc, const std::string& range) {
  std::string head = "    " + key + " = " + def;
  if (head.size() < 34) head.resize(34, ' ');
  else head += "\n" + std::string(34, ' ');
  const size_t last = head.size() - head.rfind('\n') - 1;  // the column after the head
  if (range.empty()) return head + doc + "\n";
  if (last + doc.size() + range.size() + 2 <= 100) return head + doc + "; " + range + "\n";
  return head + doc + "\n" + std::string(34, ' ') + range + "\n";  // the range on a line of its own
}

std::string quoted_default(const Field<Scene>& f) {
  const bool text = f.kind == FieldKind::choice || f.kind == FieldKind::text;
  if (!f.default_note.empty()) return "(" + f.default_note + ")";
  return text ? "\"" + default_text(f) + "\"" : default_text(f);
}

// The range as help states it: the default scene's values where it names another key.
std::string help_range(const Field<Scene>& f, const Scene& d) {
  if (f.kind == FieldKind::choice) return "one of " + f.range(d);
  if (f.kind == FieldKind::boolean) return "";
  return f.range(d);
}

}  // namespace

std::string scene_keys_help() {
  Scene d;  // the defaults (the ranges that name another key state its default)
  d.output.series = default_series(d.band, d.polar);
  std::string o = "  description = \"...\"           optional free text\n  [model]   MODEL.md section 2, SI units\n";
  for (const ParamInfo& p : param_info()) {
    if (p.name == "f_initial")
      o += help_line("f_initial", "\"printed\"", "the initial normal contact force [N]",
                     "\"printed\" (-g k_n R/(2 pi), (3.2) as printed) | \"g_kn_R\" (-g k_n R, MODEL.md 7.1) | a "
                     "number <= 0");
    else
      o += help_line(p.name, param_default_text(p), p.what, p.range);
  }
  o += help_line("law", "\"paper\"", "the contact-law set", "the name of a generated law set (\"paper\", \"cohesive\")");
  o += "  [analysis]   SHEARBAND.md; the section 6 choices are stated in summary.json\n";
  for (const auto& f : scene_analysis_fields()) o += help_line(f.name, quoted_default(f), f.doc, help_range(f, d));
  o += "  [output]\n";
  for (const auto& f : scene_output_fields()) o += help_line(f.name, quoted_default(f), f.doc, help_range(f, d));
  return o;
}

std::string params_help() {
  std::string o = "Parameters (--set name=value; code names of MODEL.md section 2, paper defaults):\n";
  for (const ParamInfo& p : param_info()) {
    std::string head = "  " + p.name + "=" + param_default_text(p);
    if (head.size() < 22) head.resize(22, ' ');
    else head += "  ";
    o += head + p.what + ", " + p.range + "\n";
  }
  return o + "  law=paper             the contact-law set: paper | cohesive (f_c: its tensile strength)\n";
}

}  // namespace gt
