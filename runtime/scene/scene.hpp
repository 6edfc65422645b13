// Scenes: TOML files that state one complete run of the shear-band analysis (model parameters,
// the options of SHEARBAND.md §6, what to compute and what to write). scenes/default.toml is the
// documented example and is embedded in the binary (default_scene_text()).
//
// Format: every key may be left out and then takes its default (ModelParams, AnalysisOptions and
// the tables of runtime/scene/schema.hpp, which also give each key's type and range; `shearband run
// --help` lists them). A scene without any key is refused. to_toml writes every key resolved,
// and a run writes that beside its outputs (scene.toml), so the record stays complete while a
// scene states only what differs.
//   description = "..."                       optional, free text
//   [model]     R k_n k_t k_s k_ns mu g nu0 chi f_c (numbers; param_info), law (string),
//               f_initial = "printed" (−g k_n R/(2π), (3.2) as printed) | "g_kn_R" (−g k_n R,
//               MODEL.md §7.1) | a number [N] (≤ 0)
//   [analysis]  scene_analysis_fields(): the options of AnalysisOptions (analysis_fields(), the
//               one validation the library applies too) and band, polar, polar_points
//   [output]    scene_output_fields(): name (default: the scene file's name), plots, series
//               (default: every series that band and polar allow)
//   [sweep]     optional: parameter (a numeric [model] key), values (non-empty array of numbers),
//               extra (optional array of inline tables {key = number, ...}: further cases that
//               set other [model] keys on top of the base, e.g. the k_ns = 0 limit of Fig. 5)
// Errors (std::invalid_argument, SceneError) name the source, the line, the key, the value and the
// allowed range or set.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gt/params.hpp"
#include "runtime/analysis/solver.hpp"
#include "runtime/layer/spec.hpp"

namespace gt {

struct SceneError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The series a scene may ask for ([output] series).
//   bifurcation_curve  bifurcation_curve[_<case>].csv (and sweep_minima.csv when sweeping)
//   homogeneous_path   homogeneous_path[_<case>].csv: the biaxial path from γ = 0 to onset
//   band_evolution     band_evolution[_<case>].csv (needs band = true)
//   profile            profile[_<case>].csv: the final profile across the band (band = true)
//   profile_history    profile_history[_<case>].csv: ω(y) at every band step (band = true)
//   polar_onset        polar_onset[_<case>].csv (needs polar = true)
//   polar_band         polar_band[_<case>].csv, band centre at the end (band and polar = true)
inline const std::vector<std::string> kSeriesNames = {"bifurcation_curve", "homogeneous_path",
                                                      "band_evolution",    "profile",
                                                      "profile_history",   "polar_onset",
                                                      "polar_band"};

using ParamSet = std::vector<std::pair<std::string, double>>;  // [model] key → value

struct Sweep {
  std::string parameter;       // a numeric [model] key
  std::vector<double> values;  // curves per value
  std::vector<ParamSet> extra; // further cases (other keys set on top of the base [model])
};

struct SceneOutput {
  std::string name;  // output directory name (default out/<name>)
  bool plots = true;
  std::vector<std::string> series;  // subset of kSeriesNames, in kSeriesNames order
  bool wants(const std::string& s) const;
};

// run: `shearband run` ([model] [analysis] [output] [sweep]); layer: `shearband layer`
// ([model] [analysis] [layer] [output] with name and plots only; no sweep).
enum class SceneKind { run, layer };

struct Scene {
  SceneKind kind = SceneKind::run;
  std::string source;       // file path, or "<embedded default>"
  std::string description;  // optional free text
  ModelParams model;        // the [model] table; model.f_initial is set by cases()
  FInitialSpec f_initial;
  AnalysisOptions analysis;
  bool band = true;         // run the band evolution after onset
  bool polar = true;        // compute the polar contact-force data
  int polar_points = 720;   // directions on [0°, 360°) for the polar data
  std::optional<Sweep> sweep;
  SceneOutput output;
  layer::LayerSpec layer;   // the [layer] table (kind layer; runtime/layer/layer_fields.hpp)
};

// One run of a scene: the base, or one sweep value, or one extra case.
struct SceneCase {
  std::string label;   // e.g. "nu0 = 0.18", "k_ns = 0"; "" without a sweep
  std::string suffix;  // file-name suffix without the "_": "0.18", "k_ns_0"; "" without a sweep
  std::optional<double> value;  // the sweep value (nullopt for the base and extra cases)
  ModelParams params;           // validated, f_initial resolved per the scene's f_initial
};
std::vector<SceneCase> scene_cases(const Scene& scene);

// Parse and validate; `source` names the text in error messages. Throws SceneError.
Scene parse_scene(std::string_view text, const std::string& source, SceneKind kind = SceneKind::run);
Scene load_scene(const std::filesystem::path& path, SceneKind kind = SceneKind::run);  // reads the file, then parse_scene

// The embedded copy of scenes/default.toml (byte for byte; a test compares them).
std::string_view default_scene_text();
Scene default_scene();

// A complete scene file that parse_scene reads back to the same scene (round trip).
std::string to_toml(const Scene& scene);


// Names of the analysis options as scenes and summaries spell them.
const char* spin_name(Spin s);
const char* thickness_name(Thickness t);
const char* lateral_name(Lateral l);
const char* step_control_name(StepControl s);

}  // namespace gt
