// The scene of `shearband-fe` (FE.md §2): [model] exactly as `shearband run` reads it
// (runtime/scene/scene.hpp, the same parser and messages), and the tables [specimen], [loading],
// [output] of the biaxial specimen, each key described once in a Field table (runtime/analysis/
// field.hpp) that the parser, fe_to_toml and --help read. Omitted keys take the defaults below;
// an unknown key, a wrong type or a value out of range is refused with the key, the value and
// the range. scenes/fe_default.toml states every key and is embedded in the program.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "runtime/analysis/field.hpp"
#include "runtime/scene/scene.hpp"

namespace gt::fe {

struct SpecimenSpec {
  double W = 10.0, H = 20.0;   // width, height [particle diameters 2R]
  double h = 1.0;              // element size [diameters]: nx = round(W/h), ny = round(H/h)
  int u_degree = 2, omega_degree = 2;
  std::string platens = "smooth";        // "smooth" (m = 0, u1 free) | "rough" (ω = 0 on the platens)
  std::string imperfection = "weak_zone";  // "weak_zone" | "random" | "none" | "eigenmode"
  double weak_dnu0 = 0.02;     // ν₀ raised by this in the weak zone (or the random field's amplitude)
  double weak_x = 0.0;         // weak zone centre [diameters from the left side]
  double weak_y = 10.0;        // [diameters from the bottom]
  double weak_radius = 1.5;    // cells whose centre is within this [diameters]
  int seed = 1;                // the random field's seed
  int random_levels = 8;       // the random field: ν₀ + dnu0·k/levels, k uniform in [0, levels] (eigenmode: k ∝ γ_mode)
};

struct LoadingSpec {
  double strain_max = 0.3;     // the top platen's last Δ/H (nominal axial strain, compression)
  double strain_step = 0.005;  // Δ/H per load step (cut on non-convergence)
  int max_cuts = 3;            // halvings of a step before the run stops
  std::string lateral = "initial";  // lateral dead load σ11 = σ⁰ (the model's stress at q = 0)
  std::string solver = "mumps";     // "mumps" | "gmres_amg" | "gamg"
  double newton_rtol = 1e-10;  // ‖R‖∞ ≤ rtol · ‖f_int‖∞
  int newton_max = 25;
  bool stop_after_band = true;  // stop some steps after the band has formed
  int steps_after_band = 2;
  // The model outside (3.23)'s void-ratio range (ModelParams::void_ratio_limit, as the analysis'
  // [analysis] void_ratio_limit): "stop" (the point fails) | "extrapolate" | "clamp".
  std::string void_ratio_limit = "stop";
  // The load control (FE.md §2): "displacement" (Δ prescribed; the run stops when a step fails
  // after max_cuts halvings) | "auto" (Δ control, switching to arc length when a Δ step fails
  // after its halvings) | "arc_length" (arc length from the second step on; the first is a Δ
  // step, whose increment gives the arc length). Arc length: Crisfield's cylindrical constraint
  // on the whole increment (u / D, ω), halved on non-convergence like a Δ step.
  std::string control = "displacement";
  int arc_steps_max = 200;     // arc-length steps before the run stops (status arc_step_limit)
};

struct FeOutputSpec {
  std::string name = "fe_default";
  bool plots = true;
  int vtu_every = 10;          // a VTU every this many steps (and the last); 0: the last only
  int picture_count = 3;       // field pictures at this many steps spread over the run (≥ 1)
  double overlap_warning = 0.1;  // warn past this largest contact overlap, in R (0: off); as [analysis] of `run`
  // The eigenvalues of the tangent nearest 0 at every converged step (and at the start):
  // eigenvalues.csv, eigenmode.csv and summary.json "eigenvalues" (FE.md §5). 0: off.
  int eigenvalues = 0;
};

struct FeScene {
  std::string source;
  Scene base;                  // description and [model] (the rest of it is unused)
  SpecimenSpec specimen;
  LoadingSpec loading;
  FeOutputSpec output;
};

const std::vector<Field<SpecimenSpec>>& specimen_fields();
const std::vector<Field<LoadingSpec>>& loading_fields();
const std::vector<Field<FeOutputSpec>>& fe_output_fields();

// Throws SceneError naming the source, the table, the key, the value and the range.
FeScene parse_fe_scene(std::string_view text, const std::string& source);
FeScene load_fe_scene(const std::string& path);
std::string_view fe_default_scene_text();
FeScene fe_default_scene();
std::string fe_to_toml(const FeScene& s);  // every key resolved; parse_fe_scene reads it back
std::string fe_keys_help();                // the keys of [specimen], [loading], [output]

}  // namespace gt::fe
