// The plot script (runtime/plot/plot.py) of a run: found, started on the output directory, bounded
// in time, stopped by an interrupt (runtime/io/interrupts.hpp); its PNGs are its own atomic
// writes (<name>.png.tmp renamed), each reported as a line "wrote <name>.png" on its stdout.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace gt {

// The interpreter: `given` if not empty, else $GT_PYTHON, else /usr/bin/python3 if present,
// else python3 (from PATH).
std::string find_python(const std::string& given);
// The script: `given` if not empty, else $GT_PLOT_SCRIPT, else plot.py beside the executable
// (the build tree, where the build copies runtime/plot/plot.py), else ../share/gtshearband/plot.py
// relative to the executable's directory (the install); empty when neither exists.
std::string find_plot_script(const std::string& given);
// The time the script may take [s]: `given` if > 0, else $GT_PLOT_TIMEOUT_S if a positive
// number, else 600.
double find_plot_timeout(double given);

struct PlotOutcome {
  std::string status;              // "ok", "skipped" (no matplotlib, no python), "failed"
  std::string message;             // why, when not "ok"
  std::vector<std::string> files;  // the PNGs written, names relative to the directory
};

// Runs `python script dir args...`; the script prints "wrote <file>" per PNG on stdout and exits
// with 3 when matplotlib cannot be imported. A script still running after timeout_s is stopped
// (SIGTERM, then SIGKILL 5 s later): "failed".
PlotOutcome run_plot_script(const std::string& python, const std::string& script, const std::filesystem::path& dir,
                            double timeout_s, const std::vector<std::string>& args = {});

}  // namespace gt
