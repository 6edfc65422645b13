#include "runtime/cli/run.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "runtime/cli/run_scene.hpp"
#include "runtime/core/text.hpp"
#include "runtime/io/interrupts.hpp"
#include "runtime/scene/scene.hpp"
#include "runtime/scene/schema.hpp"

namespace gt::cli {

namespace {

// The scene format: the keys come from the tables of runtime/scene/schema.hpp.
std::string run_footer_head() {
  return "Scene format (TOML; the documented example is scenes/default.toml, also printed by\n"
         "--print-default). A scene states what differs from the defaults: every key left out takes\n"
         "the default shown (every table too; a scene without any key is refused). Each run writes the\n"
         "scene as run, every key resolved, to scene.toml in its output directory.\n" +
         scene_keys_help() +
         "  [sweep]    optional: parameter = a numeric [model] key, values = [...] (one case each),\n"
         "             extra = [{ key = number, ... }] (optional further cases, e.g. { k_ns = 0.0 })\n";
}

const char* kRunFooter =
    "Errors (one line on stderr, exit status 2) name the line, the key, the value and the allowed\n"
    "range, with \"did you mean 'x'?\" for a misspelt key; nothing is written then.\n"
    "\n"
    "Output directory (each file written to <name>.tmp and renamed; summary.json last, so that\n"
    "summary.json present means the run completed):\n"
    "  scene.toml                      the scene as run, every key stated (after the CSV files)\n"
    "  bifurcation_curve[_<case>].csv  inclination_deg,gamma,crossing (detM0|detA|Fyy|polynomial|none)\n"
    "  sweep_minima.csv                per case: the minimum of its curve (sweeps only)\n"
    "  homogeneous_path[_<case>].csv   gamma,e11,e22,nu,sigma11,sigma22 up to onset, then V\n"
    "  band_evolution[_<case>].csv     gamma,thickness_diameters,beta,V1,V2,nu_centre,sigma..,mu..,\n"
    "                                  modes_centre (mode:from-to in degrees),moment_residual\n"
    "                                  (max over the band of |mu_y' + sigma_yx - sigma_xy| relative\n"
    "                                  to max |sigma_yx - sigma_xy|: SHEARBAND.md 5, last bullet), V\n"
    "                                  (the band centre; the overlap the largest over the profile)\n"
    "  V (validity columns)            overlap_over_R (largest overlap over the directions, in R:\n"
    "                                  -f_n/k_n, or the Hertz delta0 - du_n under hertz_mindlin),\n"
    "                                  coordination_number (3.23),contact_fraction,sliding_fraction\n"
    "                                  (of the contacts; both fabric-weighted),nu_to_min,nu_to_max\n"
    "                                  (distance of nu to the ends of (3.23)); the extremes in\n"
    "                                  summary.json validity\n"
    "  profile[_<case>].csv            y,omega,nu,y_diameters,e11,e12,e21,e22,k1,k2 (final profile)\n"
    "  profile_history[_<case>].csv    step,gamma,y,y_diameters,omega (omega(y) at every band step)\n"
    "  polar_onset[_<case>].csv, polar_band[_<case>].csv\n"
    "                                  theta_deg,fn_scaled,ft_scaled,mode,f_n,f_t,M (scaled by the\n"
    "                                  fabric-weighted mean normal force of contacting directions)\n"
    "  summary.json                    scene, parameters, options, status, onset, band, validity\n"
    "                                  (the extremes of V and their gamma), runs, plots,\n"
    "                                  errors, warnings, files (byte-identical between two runs)\n"
    "  timing.json                     wall-clock seconds: timing_s of the run and of each case\n"
    "  *.png                           by runtime/plot/plot.py with /usr/bin/python3 (or $GT_PYTHON);\n"
    "                                  without matplotlib: a warning, CSV/JSON still written, exit 0\n"
    "<case> is the sweep value (e.g. 0.18) or the extra case (e.g. k_ns_0).\n"
    "Each case has a status in summary.json runs[i].status: \"ok\", \"error\" or \"iteration_limit\"\n"
    "(a bounded solver loop reached its bound: iteration_limit says which loop, the bound and where;\n"
    "results computed before it are written). The top-level status is \"ok\" or \"failed\".\n"
    "\n"
    "Interrupts: on SIGINT, SIGTERM or SIGHUP the temporary file being written and a summary.json\n"
    "still pending the plots are removed, the plot script is stopped (and waited for), and the run\n"
    "exits 130, 143 or 129; CSV files already complete stay. Temporary files (*.csv.tmp,\n"
    "*.json.tmp, *.png.tmp, *.toml.tmp) left by a killed run are removed by the next run into\n"
    "the directory.\n"
    "Two runs of a scene give byte-identical CSV and summary.json; wall-clock times are in\n"
    "timing.json only.\n"
    "\n"
    "Environment: GT_PYTHON (the plot interpreter), GT_PLOT_SCRIPT (a plot script instead of the\n"
    "plot.py beside the executable, or <prefix>/share/gtshearband/plot.py when installed),\n"
    "GT_PLOT_TIMEOUT_S (default 600: a plot script still running then is stopped, exit status 4).\n"
    "\n"
    "Exit status: 0 done (also when plots were skipped for want of matplotlib), 2 bad scene or\n"
    "unwritable output, 3 the analysis of some case failed (an error or an iteration limit),\n"
    "4 the plot script failed or timed out, 130/143/129 interrupted by SIGINT/SIGTERM/SIGHUP.\n";

class ProgressLine {
 public:
  ProgressLine() : tty_(::isatty(STDERR_FILENO) == 1), t0_(std::chrono::steady_clock::now()) {}
  ~ProgressLine() { finish(); }
  void operator()(double f, const std::string& what) {
    if (!tty_) return;
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::milliseconds(100) && f < 1.0) return;
    last_ = now;
    shown_ = true;
    const double s = std::chrono::duration<double>(now - t0_).count();
    std::fprintf(stderr, "\r\033[Kshearband: [%3d%%] %.60s  (%.1f s)", static_cast<int>(100 * f + 0.5),
                 what.c_str(), s);
    std::fflush(stderr);
  }
  void finish() {
    if (tty_ && shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }
  bool enabled() const { return tty_; }

 private:
  bool tty_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point t0_, last_{};
};

}  // namespace

const char* scene_format_brief() {
  return "\nshearband run [SCENE] [--out DIR]: runs a scene (TOML: [model], [analysis], [output],\n"
         "optional [sweep]); without SCENE the embedded scenes/default.toml (the documented\n"
         "example). See `shearband run --help` for the format and the files written.\n";
}

CLI::App* add_run_subcommand(CLI::App& app, RunArgs& args) {
  auto* run = app.add_subcommand(
      "run",
      "Run a scene (TOML) of the shear-band analysis: bifurcation curve, band evolution, polar data; "
      "writes CSV, summary.json and PNG plots to an output directory");
  run->add_option("scene", args.scene,
                  "scene file (TOML); default: the embedded scenes/default.toml (paper's Fig. 2 parameters, "
                  "nu0 = 0.25)");
  run->add_option("--out", args.out, "output directory (created if needed); default: out/<[output] name>");
  run->add_flag("--no-plots", args.no_plots, "do not make PNG plots (CSV and JSON only)");
  run->add_flag("--check", args.check, "parse and validate the scene, print its cases, write nothing");
  run->add_flag("--print-default", args.print_default,
                "print the embedded default scene (scenes/default.toml) to stdout and exit");
  run->footer(run_footer_head() + kRunFooter);
  return run;
}

int run_command(const RunArgs& args) {
  if (args.print_default) {
    std::cout << default_scene_text();
    return 0;
  }
  Scene scene;
  try {
    scene = args.scene.empty() ? default_scene() : load_scene(args.scene);
  } catch (const std::exception& e) {
    std::cerr << "shearband run: error: " << e.what() << "\n";
    return 2;
  }
  std::vector<SceneCase> cases;
  try {
    cases = scene_cases(scene);
  } catch (const std::exception& e) {
    std::cerr << "shearband run: error: " << scene.source << ": " << e.what() << "\n";
    return 2;
  }
  const std::filesystem::path out = args.out.empty() ? std::filesystem::path("out") / scene.output.name
                                                     : std::filesystem::path(args.out);
  if (std::filesystem::exists(out) && !std::filesystem::is_directory(out)) {
    std::cerr << "shearband run: error: output directory '" << out.string()
              << "' exists and is not a directory; --out must name a directory that can be created and written\n";
    return 2;
  }
  if (args.check) {
    std::cout << "scene " << scene.output.name << " (" << scene.source << "): valid, " << cases.size()
              << (cases.size() == 1 ? " case" : " cases") << ", output directory " << out.string() << "\n";
    for (const auto& c : cases)
      std::cout << "  " << (c.label.empty() ? "(single case)" : c.label)
                << ": f_initial = " << format_double(c.params.f_initial_resolved()) << " N\n";
    return 0;
  }
  install_interrupt_cleanup();
  ProgressLine progress;
  RunSettings settings;
  settings.plots = !args.no_plots;
  if (progress.enabled()) settings.progress = [&progress](double f, const std::string& w) { progress(f, w); };
  RunResult r;
  try {
    r = run_scene(scene, out, settings);
  } catch (const std::exception& e) {
    progress.finish();
    std::cerr << "shearband run: error: " << e.what() << "\n";
    return 2;
  }
  progress.finish();
  std::printf("shearband run: scene %s: wrote %zu files to %s in %.2f s (plots: %s)\n", scene.output.name.c_str(),
              r.files.size(), out.string().c_str(), r.seconds, r.plots_status.c_str());
  if (!r.errors.empty()) {
    std::cerr << "shearband run: " << r.errors.size() << " case(s) failed; see summary.json \"errors\"\n";
    return 3;
  }
  if (r.plots_status == "failed") {
    std::cerr << "shearband run: the plot script failed (CSV and summary.json are written)\n";
    return 4;
  }
  return 0;
}

}  // namespace gt::cli
