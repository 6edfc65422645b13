// Running a scene and writing its results: a CSV file per series and case (series_csv.hpp),
// summary.json, timing.json, and PNGs by the plot script (runtime/io/plot_runner.hpp).
//
// Output safety:
// - Every file is written atomically (runtime/io/atomic_file.hpp; runtime/plot/plot.py does the same
//   for its PNGs), so no result file is ever half-written.
// - summary.json is removed when a run starts and written only when the CSV files are; while the
//   plot script runs it exists with plots status "pending", and timing.json is written just
//   before the final summary.json. summary.json present therefore means the run completed.
// - SIGINT, SIGTERM, SIGHUP, once install_interrupt_cleanup has run (runtime/io/interrupts.hpp):
//   the temporary file being written and a "pending" summary.json are removed, the plot script
//   is stopped, and the process exits with 128 + signal.
// - Determinism: the CSV files and summary.json of two runs of one scene are byte-identical;
//   wall-clock times are written to timing.json only.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/analysis/solver.hpp"
#include "runtime/scene/scene.hpp"

namespace gt {

struct RunSettings {
  bool plots = true;        // ANDed with the scene's [output] plots
  std::string python;       // empty: $GT_PYTHON, else /usr/bin/python3 if present, else python3
  std::string plot_script;  // empty: $GT_PLOT_SCRIPT, else plot.py beside the executable or installed
                            // in ../share/gtshearband/ (find_plot_script)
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
