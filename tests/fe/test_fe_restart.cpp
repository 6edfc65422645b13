// Checkpoint and restart (runtime/fe/checkpoint.hpp, verification/FE.md "Restart"). The coarse
// specimen of the arc-length gate (h = 2 diameters, void_ratio_limit = "extrapolate", control =
// "arc_length": one Δ step, then 24 arc-length steps) runs on 2 ranks uninterrupted, and again
// with --checkpoint-every 4, killed (SIGKILL, both ranks) once the checkpoint of step 8 or later
// is in place (the arc-length state: its length and ceiling, the secant of the last two states). That directory restarted on 2 ranks and on 1 rank
// reaches the same load curve: every row, every column to 1e-10 of the column's scale, but
// newton, cuts and residual (which rounding may move by an iteration) and the band line's
// inclination and thickness before a band exists (equal scores of many lines decided by
// rounding), as the ranks gate. Newton stops at |R|inf <= 1e-12 |f_int|inf, so the converged
// states agree to about the solve's rounding; 1e-10 leaves a factor 100 for the conditioning of
// the tangent near the peak. The material's warm starts are a cache and start cold after a
// restart (what remains of the difference). Refused, exit 2, by name: a restart from a
// directory without a checkpoint, with another scene, into another --out, from a corrupt checkpoint.
// Cost: 4 runs of 25 steps on 50 cells, 2 of them partial: 31-38 s at load 12 on 2 cores.
#include <catch2/catch.hpp>
#include <cstdio>

#include "tests/fe/csv_compare.hpp"
#include "tests/fe/spawn.hpp"

using namespace gt::fe::test;
namespace fs = std::filesystem;

namespace {

const char* kScene =
    "[specimen]\nh = 2.0\n"
    "[loading]\nvoid_ratio_limit = \"extrapolate\"\nstop_after_band = false\ncontrol = \"arc_length\"\n"
    "arc_steps_max = 24\nnewton_rtol = 1e-12\n"
    "[output]\nvtu_every = 0\nplots = false\n";

std::string quoted(const fs::path& p) {
  std::string q = "\"";  // (appended: GCC 12 warns falsely, -Wrestrict, on "\"" + s + "\"")
  q += p.string();
  q += '"';
  return q;
}

}  // namespace

TEST_CASE("shearband-fe killed after a checkpoint continues to the same load curve on 2 and on 1 rank", "[restart]") {
  const auto dir = fresh_dir("restart");
  const fs::path scene = dir / "scene.toml";
  std::ofstream(scene) << kScene;
  const std::string exe = quoted(GT_SHEARBAND_FE_EXE), mpi2 = std::string(GT_MPIEXEC) + " -np 2 ";

  const Ran full = run_command(mpi2 + exe + " " + quoted(scene) + " -q --out " + quoted(dir / "full"), dir / "full.log");
  INFO(full.out);
  REQUIRE(full.code == 0);

  // Killed once a checkpoint of the arc-length phase is in place.
  const pid_t mpirun = spawn({GT_MPIEXEC, "-np", "2", GT_SHEARBAND_FE_EXE, scene.string(), "-q", "--out",
                              (dir / "killed").string(), "--checkpoint-every", "4"},
                             dir / "killed.log");
  const fs::path state = dir / "killed" / "checkpoint" / "state.toml";
  auto saved_step = [&] {  // the step of the checkpoint in place, 0 before the first
    const std::string t = read_text(state);
    const auto at = t.find("\nstep = ");
    return at == std::string::npos ? 0 : std::atoi(t.c_str() + at + 8);
  };
  const bool saved = wait_for([&] { return saved_step() >= 8; }, 300);
  for (pid_t c : children_of(mpirun))
    if (mpi_rank_of(c) >= 0) ::kill(c, SIGKILL);
  if (!saved) ::kill(mpirun, SIGKILL);
  (void)wait_exit(mpirun);
  INFO(read_text(dir / "killed.log"));
  REQUIRE(saved);
  REQUIRE(!fs::exists(dir / "killed" / "summary.json"));  // it did not finish
  for (const char* copy : {"r2", "r1", "corrupt"}) fs::copy(dir / "killed", dir / copy, fs::copy_options::recursive);

  const Ran r2 = run_command(mpi2 + exe + " --restart " + quoted(dir / "r2"), dir / "r2.log");
  const Ran r1 = run_command(exe + " --restart " + quoted(dir / "r1") + " -q", dir / "r1.log");
  INFO(r2.out);
  INFO(r1.out);
  REQUIRE(r2.code == 0);
  REQUIRE(r1.code == 0);
  const auto at = r2.out.find("after step ");
  REQUIRE(at != std::string::npos);
  const int k = std::atoi(r2.out.c_str() + at + 11);
  const auto a = read_numbers(dir / "full" / "load_displacement.csv");
  const std::vector<size_t> skip = {7, 8, 9, 11, 12};
  const double e2 = worst_relative(a, read_numbers(dir / "r2" / "load_displacement.csv"), skip);
  const double e1 = worst_relative(a, read_numbers(dir / "r1" / "load_displacement.csv"), skip);
  std::printf("restart after step %d of %zu: load curve against the uninterrupted run %.2e (2 ranks), "
              "%.2e (1 rank), relative to each column's scale\n",
              k, a.size(), e2, e1);
  CHECK(k >= 8);
  CHECK(static_cast<size_t>(k) < a.size());
  CHECK(e2 <= 1e-10);
  CHECK(e1 <= 1e-10);
  auto status = [](const fs::path& summary) {  // summary.json's first "status", the run's
    const std::string s = read_text(summary);
    const auto at = s.find("\"status\": \"");
    return at == std::string::npos ? std::string("none") : s.substr(at + 11, s.find('"', at + 11) - at - 11);
  };
  CHECK(status(dir / "r2" / "summary.json") == status(dir / "full" / "summary.json"));
  CHECK(status(dir / "r1" / "summary.json") == status(dir / "full" / "summary.json"));

  // Refused by name, exit 2, nothing written.
  const Ran none = run_command(exe + " --restart " + quoted(dir / "full"), dir / "none.log");
  CHECK(none.code == 2);
  CHECK(none.out.find("no checkpoint there") != std::string::npos);
  std::ofstream(dir / "other.toml") << "[specimen]\nh = 1.0\n";
  const Ran other = run_command(exe + " " + quoted(dir / "other.toml") + " --restart " + quoted(dir / "r2"), dir / "other.log");
  CHECK(other.code == 2);
  CHECK(other.out.find("is of another scene") != std::string::npos);
  CHECK(other.out.find("h = 2.0") != std::string::npos);
  const Ran elsewhere = run_command(exe + " --restart " + quoted(dir / "r2") + " --out " + quoted(dir / "elsewhere"),
                                    dir / "elsewhere.log");
  CHECK(elsewhere.code == 2);
  CHECK(elsewhere.out.find("name different directories") != std::string::npos);
  CHECK(!fs::exists(dir / "elsewhere"));
  {
    std::fstream f(dir / "corrupt" / "checkpoint" / "mesh_fixed.data", std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(100);
    const char c = static_cast<char>(f.get() ^ 0xff);  // one byte changed
    f.seekp(100);
    f.put(c);
  }
  const Ran bad = run_command(exe + " --restart " + quoted(dir / "corrupt"), dir / "corrupt.log");
  INFO(bad.out);
  CHECK(bad.code == 2);
  CHECK(bad.out.find("is corrupt: mesh_fixed.data does not match its checksum") != std::string::npos);
  CHECK(!fs::exists(dir / "corrupt" / "summary.json"));
  fs::remove_all(dir);
}
