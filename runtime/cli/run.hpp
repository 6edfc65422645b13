// `shearband run [SCENE] [--out DIR]`: runs a scene file (scenes/*.toml; without one the
// embedded scenes/default.toml) and writes CSV, summary.json and PNGs to the output directory.
#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace gt::cli {

struct RunArgs {
  std::string scene;  // empty: the embedded default scene
  std::string out;    // empty: out/<[output] name>
  bool no_plots = false;
  bool check = false;
  bool print_default = false;
};

// A short description of the scene format, for the top-level --help footer.
const char* scene_format_brief();

// Registers the `run` subcommand on app; the options land in args.
CLI::App* add_run_subcommand(CLI::App& app, RunArgs& args);

// Runs it; returns the process exit status (0 success, 2 bad scene or I/O error, 3 the analysis
// of some case failed while the others were written, 4 the plot script failed). A signal during
// the run exits 128 + signal from its handler (runtime/io/interrupts.hpp).
int run_command(const RunArgs& args);

}  // namespace gt::cli
