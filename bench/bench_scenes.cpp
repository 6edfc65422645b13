// All figure scenes (Figs. 2–9) on one core, timed side by side in one run: the analysis and
// the CSV/JSON output of each scene (plots off; they are matplotlib's time, not ours).
// The goal of the solver issue: all of them together in ≤ 10 s.
//   bench_scenes [SCENES_DIR]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "runtime/cli/run_scene.hpp"
#include "runtime/scene/scene.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::path(GT_SOURCE_DIR) / "scenes";
  const fs::path out = fs::temp_directory_path() / ("gt_bench_scenes_" + std::to_string(::getpid()));
  gt::RunSettings settings;
  settings.plots = false;
  double total = 0;
  std::printf("bench_scenes: figure scenes from %s, one core, plots off\n", dir.c_str());
  std::vector<std::pair<std::string, double>> rows;
  for (int fig = 2; fig <= 9; ++fig) {
    const fs::path file = dir / ("fig" + std::to_string(fig) + ".toml");
    const gt::Scene scene = gt::load_scene(file);
    const auto t0 = std::chrono::steady_clock::now();
    gt::run_scene(scene, out / file.stem(), settings);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rows.emplace_back(file.stem().string(), s);
    total += s;
  }
  std::printf("%-8s %10s %8s\n", "scene", "seconds", "share");
  for (const auto& [name, s] : rows) std::printf("%-8s %10.3f %7.1f%%\n", name.c_str(), s, 100 * s / total);
  std::printf("%-8s %10.3f   budget 10 s: %s (%.1f%% of it)\n", "total", total, total <= 10 ? "met" : "NOT met",
              10 * total);
  fs::remove_all(out);
  return 0;
}
