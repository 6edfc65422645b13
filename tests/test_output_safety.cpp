// Output safety and determinism of `shearband run` (runtime/cli/run_scene.hpp): a run interrupted by
// SIGINT or SIGTERM — while a temporary file exists, while computing, while the plot script
// runs — removes its temporaries, leaves only complete files (no summary.json), exits 130/143,
// and a rerun into the same directory completes; a killed run's temporaries are removed by the
// next run; a hanging plot script is stopped; two runs give byte-identical CSV and JSON.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "runtime/core/text.hpp"
#include "runtime/scene/scene.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace gt::test;

namespace {

// Polls pred every 2 ms for up to `seconds`; true when it held.
bool wait_for(const std::function<bool()>& pred, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return pred();
}

size_t count_csv(const fs::path& dir) {
  size_t n = 0;
  for (const auto& f : listing(dir)) n += ends_with(f, ".csv");
  return n;
}

// A sweep of `n` cases of the tiny scene (7 CSV files per case, sweep_minima.csv, timing.json,
// summary.json); `fine` makes each case take ~0.1 s of computation instead of ~0.01 s.
gt::Scene sweep_scene(const std::string& name, int n, bool fine) {
  gt::Scene s = tiny_scene(name);
  if (fine) {
    s.analysis.scan_step_deg = 0.5;
    s.analysis.path_dgamma = 2e-4;
    s.analysis.onset_tol = 1e-8;
    s.analysis.band_dgamma = 2e-3;
  }
  const std::vector<double> nu0 = {0.22, 0.24, 0.26, 0.28, 0.3, 0.32};
  s.sweep = gt::Sweep{"nu0", std::vector<double>(nu0.begin(), nu0.begin() + n), {}};
  return s;
}

// After an interruption: no temporary file, no summary.json (the run did not finish), every
// file present a complete CSV file; returns how many there are.
size_t check_interrupted_dir(const fs::path& out) {
  CHECK_FALSE(any_tmp(out));
  CHECK_FALSE(fs::exists(out / "summary.json"));
  CHECK_FALSE(fs::exists(out / "timing.json"));
  size_t n = 0;
  for (const auto& f : listing(out)) {
    INFO(f);
    if (ends_with(f, ".png")) continue;  // written by a plot script before the interruption
    if (f == "scene.toml") continue;     // written after the CSV files, complete (write_file_atomic)
    CHECK(ends_with(f, ".csv"));
    CHECK(csv_complete(slurp(out / f)));
    ++n;
  }
  return n;
}

// A rerun into the same directory completes: exit 0, valid summary.json, no temporary file,
// the files of an uninterrupted run.
void check_rerun(const fs::path& scene, const fs::path& out, const std::vector<std::string>& expected) {
  const Run r = shearband("run " + scene.string() + " --out " + out.string());
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(JsonChecker::valid(slurp(out / "summary.json")));
  CHECK_FALSE(any_tmp(out));
  CHECK(listing(out) == expected);
}

std::vector<std::string> full_listing(const gt::Scene& s) {
  std::vector<std::string> v;
  for (double x : s.sweep->values)
    for (const auto& series : gt::kSeriesNames) v.push_back(series + "_" + gt::format_double(x) + ".csv");
  v.insert(v.end(), {"scene.toml", "summary.json", "sweep_minima.csv", "timing.json"});
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST_CASE("SIGINT while a temporary file exists: it is removed, exit 130, a rerun completes", "[run][cli][signal]") {
  TempDir d("sigint");
  const gt::Scene s = sweep_scene("sigint", 4, false);
  const fs::path scene = write_scene(d.path, s), out = d.path / "o";
  // Every write pauses 300 ms between the temporary file and its rename (testing aid).
  Child c = spawn_shearband({"run", scene.string(), "--out", out.string()}, {{"GT_TEST_WRITE_DELAY_MS", "300"}});
  const bool paused = wait_for([&] { return count_csv(out) >= 2 && any_tmp(out); }, 30);
  CHECK(paused);  // two files renamed, the third being written
  const std::vector<std::string> before = listing(out);
  ::kill(c.pid, SIGINT);
  const Run r = finish(c);
  INFO(r.err);
  CHECK(r.status == 130);
  CHECK_THAT(r.err, Catch::Contains("interrupted (SIGINT)"));
  CHECK(std::count_if(before.begin(), before.end(), [](const std::string& f) { return ends_with(f, ".tmp"); }) == 1);
  const size_t kept = check_interrupted_dir(out);
  CHECK(kept >= 2);
  CHECK(kept < full_listing(s).size());  // interrupted partway
  check_rerun(scene, out, full_listing(s));
}

TEST_CASE("SIGTERM while computing: exit 143, only complete files, a rerun completes", "[run][cli][signal]") {
  TempDir d("sigterm");
  const gt::Scene s = sweep_scene("sigterm", 6, true);
  const fs::path scene = write_scene(d.path, s), out = d.path / "o";
  Child c = spawn_shearband({"run", scene.string(), "--out", out.string()});
  // The first case's curve is written; five cases (~0.5 s) remain.
  const bool started = wait_for([&] { return fs::exists(out / "bifurcation_curve_0.22.csv"); }, 30);
  CHECK(started);
  ::kill(c.pid, SIGTERM);
  const Run r = finish(c);
  INFO(r.err);
  CHECK(r.status == 143);
  CHECK_THAT(r.err, Catch::Contains("terminated (SIGTERM)"));
  const size_t kept = check_interrupted_dir(out);
  CHECK(kept >= 1);
  CHECK_FALSE(fs::exists(out / "bifurcation_curve_0.32.csv"));  // the last case never ran
  check_rerun(scene, out, full_listing(s));
}

TEST_CASE("SIGINT while the plot script runs: it is stopped and cleans up, the pending summary goes", "[run][cli][signal]") {
  TempDir d("sigplot");
  gt::Scene s = tiny_scene("sigplot");
  s.output.plots = true;
  s.band = false;
  s.output.series = {"bifurcation_curve"};
  const fs::path scene = write_scene(d.path, s), out = d.path / "o";
  // A stand-in for runtime/plot/plot.py: writes a temporary PNG, waits; on INT/TERM removes it.
  const fs::path script = d.path / "slow_plot.sh";
  std::ofstream(script) << "trap 'rm -f \"$1/fake.png.tmp\"; kill $p 2>/dev/null; exit 130' INT TERM\n"
                           "echo partial > \"$1/fake.png.tmp\"\n"
                           "sleep 30 & p=$!\n"
                           "wait $p\n";
  Child c = spawn_shearband({"run", scene.string(), "--out", out.string()},
                            {{"GT_PYTHON", "/bin/sh"}, {"GT_PLOT_SCRIPT", script.string()}});
  const bool plotting = wait_for([&] { return fs::exists(out / "fake.png.tmp"); }, 30);
  CHECK(plotting);
  // While plotting, summary.json exists (the script reads it), valid, with plots "pending".
  const std::string pending = slurp(out / "summary.json");
  CHECK(JsonChecker::valid(pending));
  CHECK_THAT(pending, Catch::Contains("\"status\": \"pending\""));
  ::kill(c.pid, SIGINT);
  const Run r = finish(c);
  INFO(r.err);
  CHECK(r.status == 130);
  CHECK_FALSE(fs::exists(out / "fake.png.tmp"));  // the script was signalled and waited for
  CHECK(check_interrupted_dir(out) == 1);           // bifurcation_curve.csv
  s.output.plots = false;
  const fs::path scene2 = write_scene(d.path, s);
  check_rerun(scene2, out, {"bifurcation_curve.csv", "scene.toml", "summary.json", "timing.json"});
}

TEST_CASE("a killed run's temporary files are removed by the next run into the directory", "[run][cli][signal]") {
  TempDir d("sigkill");
  gt::Scene s = tiny_scene("sigkill");
  s.band = false;
  s.polar = false;
  s.output.series = {"bifurcation_curve", "homogeneous_path"};
  const fs::path scene = write_scene(d.path, s), out = d.path / "o";
  Child c = spawn_shearband({"run", scene.string(), "--out", out.string()}, {{"GT_TEST_WRITE_DELAY_MS", "10000"}});
  CHECK(wait_for([&] { return any_tmp(out); }, 30));
  ::kill(c.pid, SIGKILL);  // no handler runs: the temporary file stays
  CHECK(finish(c).status == 1000 + SIGKILL);
  CHECK(listing(out) == std::vector<std::string>{"bifurcation_curve.csv.tmp"});
  std::ofstream(out / "notes.txt") << "not ours\n";
  check_rerun(scene, out,
              {"bifurcation_curve.csv", "homogeneous_path.csv", "notes.txt", "scene.toml", "summary.json",
               "timing.json"});
}

TEST_CASE("a plot script that does not finish is stopped after GT_PLOT_TIMEOUT_S: exit 4", "[run][cli][signal]") {
  TempDir d("plottimeout");
  gt::Scene s = tiny_scene("plottimeout");
  s.output.plots = true;
  s.band = false;
  s.output.series = {"bifurcation_curve"};
  const fs::path scene = write_scene(d.path, s), out = d.path / "o";
  const fs::path script = d.path / "hang.sh";
  std::ofstream(script) << "exec sleep 30\n";
  const auto t0 = std::chrono::steady_clock::now();
  const Run r = shearband("run " + scene.string() + " --out " + out.string(),
                          "GT_PYTHON=/bin/sh GT_PLOT_SCRIPT=" + script.string() + " GT_PLOT_TIMEOUT_S=0.5");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(r.err);
  CHECK(r.status == 4);
  CHECK(seconds < 10);  // 0.5 s for the script, the rest is the tiny run; not the script's 30 s
  const std::string sum = slurp(out / "summary.json");
  CHECK(JsonChecker::valid(sum));
  CHECK_THAT(sum, Catch::Contains("\"status\": \"failed\"") && Catch::Contains("did not finish within 0.5 s"));
}

TEST_CASE("determinism: two runs of a scene write byte-identical CSV and JSON (timing.json apart)", "[run][cli]") {
  TempDir d("determinism");
  const gt::Scene s = sweep_scene("determinism", 3, false);
  const fs::path scene = write_scene(d.path, s);
  const Run r1 = shearband("run " + scene.string() + " --out " + (d.path / "a").string());
  const Run r2 = shearband("run " + scene.string() + " --out " + (d.path / "b").string());
  REQUIRE(r1.status == 0);
  REQUIRE(r2.status == 0);
  const auto files = listing(d.path / "a");
  CHECK(files == full_listing(s));
  CHECK(listing(d.path / "b") == files);
  for (const auto& f : files) {
    INFO(f);
    const std::string a = slurp(d.path / "a" / f), b = slurp(d.path / "b" / f);
    if (f == "timing.json") {
      CHECK(JsonChecker::valid(a));
      CHECK_THAT(a, Catch::Contains("\"timing_s\": "));
      continue;
    }
    CHECK(a == b);
  }
  CHECK(JsonChecker::valid(slurp(d.path / "a" / "summary.json")));
  CHECK_THAT(slurp(d.path / "a" / "summary.json"), !Catch::Contains("timing_s"));
}

TEST_CASE("the JSON checker of the tests accepts JSON and rejects what is not", "[support]") {
  CHECK(JsonChecker::valid("{\"a\": [1, -2.5e3, true, null, \"x\\n\"], \"b\": {}}\n"));
  CHECK_FALSE(JsonChecker::valid("{\"a\": nan}"));
  CHECK_FALSE(JsonChecker::valid("{\"a\": [1, 2,]}"));
  CHECK_FALSE(JsonChecker::valid("{\"a\": 1"));
  CHECK(csv_complete("a,b\n1,2\n\"x,y\",3\n"));
  CHECK_FALSE(csv_complete("a,b\n1,2\n3"));
  CHECK_FALSE(csv_complete("a,b\n1\n"));
}

TEST_CASE("run --help documents interrupts, timing.json, case statuses and the exit statuses", "[run][cli]") {
  const Run h = shearband("run --help");
  CHECK(h.status == 0);
  for (const char* s : {"timing.json", "iteration_limit", "SIGINT", "130/143/129", "GT_PLOT_TIMEOUT_S",
                        "did you mean", "summary.json present means the run completed"})
    CHECK_THAT(h.out, Catch::Contains(s));
}
