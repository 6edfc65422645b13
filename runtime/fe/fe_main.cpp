// shearband-fe [SCENE] [--out DIR]: the biaxial specimen by Cosserat finite elements (FE.md).
// One rank plain, or many under mpirun -np N (the same results up to solver tolerance).
#include <deal.II/base/mpi.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "runtime/fe/biaxial_fe.hpp"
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
    "fields_<step>.csv (cell fields), solution_<step>.pvtu/.vtu (ParaView) and PNGs (plot_fe.py).\n"
    "Progress: one line per load step on stderr. Exit 0: run done (see summary status); 2: bad input.\n"
    "Run in parallel: mpirun -np 2 shearband-fe SCENE.";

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
  try {
    sc = scene_path.empty() ? gt::fe::fe_default_scene() : gt::fe::load_fe_scene(scene_path);
  } catch (const std::exception& e) {
    if (root) std::cerr << "shearband-fe: " << e.what() << "\n";
    return 2;
  }
  if (no_plots) sc.output.plots = false;
  namespace fs = std::filesystem;
  const fs::path dir = out.empty() ? fs::path("out") / sc.output.name : fs::path(out);
  try {
    if (root) gt::RunDirectory(dir).write("scene.toml", gt::fe::fe_to_toml(sc));
    MPI_Barrier(MPI_COMM_WORLD);
    const auto run = gt::fe::run_biaxial(sc, dir.string(), MPI_COMM_WORLD, !quiet);
    if (root) {
      std::cerr << "shearband-fe: " << run.status << "; band " << (run.band_formed ? "formed" : "not formed");
      if (run.band_formed)
        std::cerr << " at step " << run.band_step << " (strain " << run.band_strain << "), inclination "
                  << run.band.inclination_deg << " deg, thickness " << run.band.thickness << " diameters";
      std::cerr << "; " << run.t_total << " s; outputs in " << dir.string() << "\n";
      if (sc.output.plots) {
        // The plot runner of `shearband run` (its interpreter, timeout and reaping); the script
        // is the FE's own, beside the executable.
        const fs::path script = fs::path(argv[0]).parent_path() / "plot_fe.py";
        const gt::PlotOutcome po = gt::run_plot_script(gt::find_python(""), script.string(), dir, gt::find_plot_timeout(0),
                                                       {std::to_string(sc.output.picture_count)});
        if (po.status != "ok")
          std::cerr << "shearband-fe: the plots failed (" << po.message << "); the data files are complete\n";
      }
    }
  } catch (const std::exception& e) {
    if (root) std::cerr << "shearband-fe: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
