// shearband-fe [SCENE] [--out DIR] [--checkpoint-every N] [--restart DIR]: the biaxial specimen by
// Cosserat finite elements (FE.md).
// One rank plain, or many under mpirun -np N (the same results up to solver tolerance).
#include <deal.II/base/mpi.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "runtime/fe/biaxial_fe.hpp"
#include "runtime/fe/checkpoint.hpp"
#include "runtime/io/atomic_file.hpp"
#include "runtime/io/interrupts.hpp"
#include "runtime/io/plot_runner.hpp"
#include "runtime/io/run_directory.hpp"

namespace {

const char* kAbout =
    "shearband-fe: the biaxial test of FE.md on a 2D Cosserat finite-element mesh (deal.II, MPI).\n"
    "A rectangular specimen W x H (particle diameters) of the micromechanical model, compressed by\n"
    "the top platen (displacement control, or arc length past the load peak: [loading] control),\n"
    "lateral dead load sigma11 = sigma0, an imperfection\n"
    "(nu0 raised in a few cells) from which a shear band forms. Writes to the output directory:\n"
    "scene.toml (every key resolved), summary.json (band inclination and thickness measured from\n"
    "the field, the step it formed, Newton/solver statistics, time per phase), load_displacement.csv,\n"
    "fields_<step>.csv (cell fields), solution_<step>.pvtu/.vtu (ParaView) and PNGs (plot_fe.py);\n"
    "with [output] eigenvalues = N also eigenvalues.csv and eigenmode.csv (the tangent's eigenvalues\n"
    "nearest 0 per step, the mode where the lowest real part first crosses 0).\n"
    "Progress: one line per load step on stderr. summary.json is written last: a directory without it\n"
    "holds an unfinished run (an earlier run's outputs there are removed when a run starts).\n"
    "Exit 0: run done (see summary status); 2: bad input or an output directory that cannot be\n"
    "written; 1: the run failed; 4: the plot script failed (the data files and summary.json are\n"
    "complete); 130/143/129: interrupted by SIGINT/SIGTERM/SIGHUP on any rank (temporary files\n"
    "removed; under mpirun the other ranks are stopped too, and mpirun exits with the first rank's\n"
    "status). --checkpoint-every N saves the mesh, the solution and the path-following state into\n"
    "<out>/checkpoint every N steps; --restart DIR continues the run in DIR from it (on any number of\n"
    "ranks; the scene is the checkpoint's, or SCENE if given, which must be the same; exit 2 if DIR\n"
    "has no checkpoint, a corrupt one or one of another scene). Run in parallel: mpirun -np 2\n"
    "shearband-fe SCENE.";

namespace fs = std::filesystem;

// The files an earlier shearband-fe run left in dir: removed when a run starts, since they would
// describe other data if this run stops early (as `shearband run` removes its summary first).
std::vector<std::string> earlier_outputs(const fs::path& dir) {
  static const std::regex mine(
      R"((summary\.json|load_displacement\.(csv|png)|eigenvalues\.(csv|png)|eigenmode\.(csv|png)|fields_\d{4}\.(csv|png)|solution_\d{4}(\.\d+\.vtu|\.pvtu)))");
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (std::regex_match(name, mine)) out.push_back(name);
  }
  return out;
}

// Rank 0 prepares the directory (RunDirectory: created, probed, an earlier run's files removed,
// but those a restart's checkpoint lists in `kept`; an earlier run's checkpoint too when this is
// not a restart) and writes scene.toml; every rank learns whether it could (false: rank 0 has
// said why).
bool prepare_run_directory(std::optional<gt::RunDirectory>& dir, const fs::path& path, const gt::fe::FeScene& sc,
                           bool root, const std::vector<std::string>* kept) {
  int ok = 1;
  if (root) {
    try {
      std::vector<std::string> stale = earlier_outputs(path);
      if (kept)
        stale.erase(std::remove_if(stale.begin(), stale.end(),
                                   [&](const std::string& f) { return std::find(kept->begin(), kept->end(), f) != kept->end(); }),
                    stale.end());
      dir.emplace(path, stale);
      for (const char* c : {"checkpoint.new", "checkpoint", "checkpoint.old"})
        if (!kept || std::string(c) == "checkpoint.new") fs::remove_all(path / c);
      dir->write("scene.toml", gt::fe::fe_to_toml(sc));
    } catch (const std::exception& e) {
      std::cerr << "shearband-fe: error: " << e.what() << "\n";
      ok = 0;
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return ok == 1;
}

// The scene of the run (SCENE, the embedded default, or a restart's checkpoint's) and, with
// --restart, the checkpoint it continues: a checkpoint that is missing, corrupt, of another scene
// (but for [output] plots: a restart may add or drop --no-plots) or an --out elsewhere is
// refused. False: refused, rank 0 has said why.
bool resolve_scene(const std::string& scene_path, const std::string& restart, const std::string& out, bool root,
                   gt::fe::FeScene& sc, std::optional<gt::fe::RunCheckpoint>& checkpoint) {
  try {
    if (restart.empty()) {
      sc = scene_path.empty() ? gt::fe::fe_default_scene() : gt::fe::load_fe_scene(scene_path);
      return true;
    }
    checkpoint = gt::fe::read_checkpoint(restart);
    sc = scene_path.empty() ? gt::fe::parse_fe_scene(checkpoint->scene, (checkpoint->dir / "scene.toml").string())
                            : gt::fe::load_fe_scene(scene_path);
    gt::fe::FeScene saved = gt::fe::parse_fe_scene(checkpoint->scene, "the checkpoint's scene"), given = sc;
    saved.output.plots = given.output.plots = true;
    gt::fe::check_same_scene(gt::fe::fe_to_toml(saved), gt::fe::fe_to_toml(given), checkpoint->dir,
                             scene_path.empty() ? "the checkpoint's scene" : scene_path);
    std::error_code ec;
    if (!out.empty() && !fs::equivalent(out, restart, ec))
      throw gt::fe::CheckpointError("--out '" + out + "' and --restart '" + restart +
                                    "' name different directories: a restart continues in its run directory");
    return true;
  } catch (const std::exception& e) {
    if (root) std::cerr << "shearband-fe: " << e.what() << "\n";
    return false;
  }
}

// The plots (plot_fe.py beside the executable, the plot runner's interpreter, timeout and
// interrupt handling) and the final summary.json (rank 0). Returns the plots' outcome.
gt::PlotOutcome finish_run(const gt::RunDirectory& dir, const gt::fe::BiaxialRun& run, const gt::fe::FeScene& sc,
                           bool want_plots, const std::string& why_not, const fs::path& exe) {
  auto write_summary = [&](const gt::PlotOutcome& po) {
    std::vector<std::string> files = dir.files();
    files.insert(files.end(), run.files.begin(), run.files.end());
    files.insert(files.end(), po.files.begin(), po.files.end());
    files.push_back("summary.json");
    gt::write_file_atomic(dir.path() / "summary.json",
                          gt::fe::fe_summary_json(run, sc, gt::plots_json(po.status, po.message, po.files), files));
  };
  const gt::PlotRequest plots{gt::find_python(""), (exe.parent_path() / "plot_fe.py").string(), gt::find_plot_timeout(0),
                              {std::to_string(sc.output.picture_count)}};
  return gt::plot_and_finish(dir.path() / "summary.json", want_plots, why_not, plots, write_summary);
}

}  // namespace

int main(int argc, char** argv) {
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  CLI::App app(kAbout, "shearband-fe");
  std::string scene_path, out;
  bool print_default = false, no_plots = false, quiet = false, keys = false;
  app.add_option("scene", scene_path, "scene file (TOML); without it the embedded default (--print-default)");
  app.add_option("--out", out, "output directory (default out/<[output] name>)");
  app.add_flag("--print-default", print_default, "print the embedded default scene and exit");
  app.add_flag("--keys", keys, "list every scene key with its default and range, and exit");
  app.add_flag("--no-plots", no_plots, "no PNGs (as [output] plots = false)");
  app.add_flag("-q,--quiet", quiet, "no progress lines");
  int checkpoint_every = 0;
  std::string restart;
  app.add_option("--checkpoint-every", checkpoint_every, "a checkpoint every N load steps into <out>/checkpoint (0: none)")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--restart", restart,
                 "continue the run in DIR from DIR/checkpoint (the scene: the checkpoint's, or SCENE, which must be the same)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return root ? app.exit(e) : (e.get_exit_code() == 0 ? 0 : 2);
  }
  if (print_default) {
    if (root) std::cout << gt::fe::fe_default_scene_text();
    return 0;
  }
  if (keys) {
    if (root) std::cout << gt::fe::fe_keys_help();
    return 0;
  }
  gt::fe::FeScene sc;
  std::optional<gt::fe::RunCheckpoint> checkpoint;
  if (!resolve_scene(scene_path, restart, out, root, sc, checkpoint)) return 2;
  // The eigenvalues' crossing is found between consecutive steps, which a checkpoint does not keep
  // (a restart's scene is the checkpoint's, so refusing the checkpoints refuses the restart too).
  if (sc.output.eigenvalues > 0 && checkpoint_every > 0) {
    if (root)
      std::cerr << "shearband-fe: [output] eigenvalues = " << sc.output.eigenvalues << " with --checkpoint-every "
                << checkpoint_every << ": allowed together only with --checkpoint-every 0 (a restart would lose the "
                << "eigenvalues of the steps before it)\n";
    return 2;
  }
  const bool want_plots = sc.output.plots && !no_plots;
  if (no_plots) sc.output.plots = false;
  const fs::path path = checkpoint ? fs::path(restart) : out.empty() ? fs::path("out") / sc.output.name : fs::path(out);
  // Every rank: an interrupt on any of them removes its temporary file and exits 128 + signal;
  // mpirun then stops the others (SIGTERM: the same cleanup).
  gt::install_interrupt_cleanup("shearband-fe");
  std::optional<gt::RunDirectory> dir;
  if (!prepare_run_directory(dir, path, sc, root, checkpoint ? &checkpoint->run.files : nullptr)) return 2;
  try {
    const auto run = gt::fe::run_biaxial(sc, path.string(), MPI_COMM_WORLD, !quiet, {},
                                         {checkpoint_every, checkpoint ? &*checkpoint : nullptr});
    if (!root) return 0;
    std::cerr << "shearband-fe: " << run.status << "; band " << (run.band_formed ? "formed" : "not formed");
    if (run.band_formed)
      std::cerr << " at step " << run.band_step << " (strain " << run.band_strain << "), inclination "
                << run.band.inclination_deg << " deg, thickness " << run.band.thickness << " diameters";
    std::cerr << "; " << run.t_total << " s; outputs in " << path.string() << "\n";
    const gt::PlotOutcome po =
        finish_run(*dir, run, sc, want_plots, no_plots ? "--no-plots" : "[output] plots = false", fs::path(argv[0]));
    if (po.status == "failed") {
      std::cerr << "shearband-fe: the plot script failed (" << po.message << "); the data files and summary.json are complete\n";
      return 4;
    }
    if (po.status == "skipped") std::cerr << "shearband-fe: warning: no plots (" << po.message << ")\n";
  } catch (const std::exception& e) {
    // A failure on one rank (rank 0's writes) would leave the others waiting in a collective.
    const unsigned rank = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    std::cerr << "shearband-fe: error" << (root ? "" : " (rank " + std::to_string(rank) + ")") << ": " << e.what() << "\n";
    if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1) MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
  return 0;
}
