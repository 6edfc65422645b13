// Running a scene and writing its results (CSV per series, summary.json, PNGs via
// scripts/plot.py), plus the pointwise contact law used for the polar plots (Figs. 7, 8).
//
// Output safety:
// - Every file is written to "<name>.tmp" in the same directory, fsynced and renamed into place
//   (scripts/plot.py does the same for its PNGs), so no result file is ever half-written.
// - summary.json is removed when a run starts and written only when the CSV files are; while the
//   plot script runs it exists with plots status "pending", and timing.json is written just
//   before the final summary.json. summary.json present therefore means the run completed.
// - SIGINT, SIGTERM, SIGHUP (install_interrupt_cleanup): the temporary file being written and a
//   "pending" summary.json are removed, the plot script is sent the same signal and waited for
//   (up to 5 s, then killed) so that it removes its own temporary PNG, and the process exits
//   with 128 + signal (130, 143, 129). CSV files already renamed into place are complete and stay.
// - Temporary result files left by a killed run (SIGKILL) are removed when the next run into the
//   directory starts. Two runs into one directory at the same time are not supported.
// - Determinism: the CSV files and summary.json of two runs of one scene are byte-identical;
//   wall-clock times are written to timing.json only.
#pragma once
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "gt/model.hpp"
#include "runtime/io/scene.hpp"
#include "runtime/analysis/solver.hpp"

namespace gt {

// ---------------------------------------------------------------- pointwise contact law
// The contact of direction θ at state q for the parameters p (Model::contact: the mode rule of
// MODEL.md §6 and the generated law set p.law, so the law is written only in generator/laws.cpp).
// Throws std::invalid_argument for invalid parameters or a law set that is not generated.
using ContactForce = Contact;
ContactForce contact_force(const ModelParams& p, const State& q, double theta);

// The polar data of one state on `points` equally spaced directions θ_i = 2π i/points.
// <f_n> is the mean normal force over the contacting directions weighted by the fabric
// Φ ∝ 1 + χ cos 2θ (2.4): Σ_contact Φ_i f_n,i / Σ_contact Φ_i (negative: compression), and the
// scaled forces are f_n/<f_n> (positive in contact) and f_t/<f_n> (so of opposite sign to f_t).
struct PolarSample {
  double theta;  // rad
  ContactForce c;
  double fn_scaled, ft_scaled;
};
struct PolarData {
  double mean_fn = 0;           // <f_n> [N]; NaN when no direction is in contact
  double contact_fraction = 0;  // Σ_contact Φ_i / Σ Φ_i
  std::vector<PolarSample> samples;
};
PolarData polar_data(const ModelParams& p, const State& q, int points);

// ---------------------------------------------------------------- files
// A result file cannot be written (the run stops).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// `v` as a JSON string literal, with quotes, backslashes and control characters escaped (the
// escaping of summary.json; shearband eval uses it too).
std::string json_quote(const std::string& v);
// Writes `content` to path.tmp (same directory), fsyncs and renames it to path.
// (Testing aid: $GT_TEST_WRITE_DELAY_MS pauses that long between writing and renaming.)
void write_file_atomic(const std::filesystem::path& path, std::string_view content);
// Creates the output directory if needed and checks that a file can be created in it (throws
// OutputError naming the directory and the reason); removes stale *.csv.tmp, *.json.tmp,
// *.png.tmp files of a killed earlier run.
void prepare_output_dir(const std::filesystem::path& dir);
// For a signal handler (async-signal-safe): removes the temporary file being written and a
// "pending" summary.json, if any, and stops the plotting child process, if one is running
// (sends it `sig`, waits up to 5 s for it to exit, then kills it).
void cleanup_pending_output(int sig) noexcept;
// Installs SIGINT/SIGTERM/SIGHUP handlers that call cleanup_pending_output and then _exit with
// 128 + the signal number.
void install_interrupt_cleanup();

// ---------------------------------------------------------------- running a scene
struct RunSettings {
  bool plots = true;        // ANDed with the scene's [output] plots
  std::string python;       // empty: $GT_PYTHON, else /usr/bin/python3 if present, else python3
  std::string plot_script;  // empty: $GT_PLOT_SCRIPT, else GT_SOURCE_DIR/scripts/plot.py
  double plot_timeout_s = 0;  // <= 0: $GT_PLOT_TIMEOUT_S, else 600; then the script is stopped
  Progress progress;        // overall fraction in [0, 1] and what is being done
};

struct RunResult {
  std::vector<std::string> files;     // written, names relative to the output directory
  std::vector<std::string> warnings;  // also printed on stderr as they happen
  std::vector<std::string> errors;    // per-case failures of the analysis (run continued)
  std::string plots_status;           // "ok", "disabled", "skipped" (no matplotlib/python), "failed"
  double seconds = 0;                 // wall clock of the whole run (also in timing.json)
};

// Runs every case of the scene and writes the series it asks for to out_dir (created if
// needed). Throws on an error that stops the whole run (e.g. the directory cannot be written).
RunResult run_scene(const Scene& scene, const std::filesystem::path& out_dir, const RunSettings& settings);

}  // namespace gt
