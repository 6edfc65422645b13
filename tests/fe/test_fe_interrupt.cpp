// An interrupted run (shearband-fe's run directory, runtime/io/run_directory.hpp): SIGINT on one
// rank of a 2-rank run after its first load step stops every rank (the signalled one exits 130,
// mpirun stops the other with SIGTERM and exits with the first non-zero status, 130), leaves no
// temporary file and no summary.json (an earlier run's summary in the directory is removed when
// the run starts), and keeps the files completed before (scene.toml, the step's fields and VTU).
// Every file write pauses 100 ms before its rename (GT_TEST_WRITE_DELAY_MS), so that the signal
// is likely to arrive while a temporary file exists. Cost: 2 runs to their first step, 10-41 s
// at load average 12 on 2 cores.
#include <catch2/catch.hpp>

#include "tests/fe/spawn.hpp"

using namespace gt::fe::test;

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

TEST_CASE("shearband-fe interrupted on one rank: every rank stops, no summary.json, exit 130", "[interrupt]") {
  for (int target : {1, 0}) {
    const auto dir = fresh_dir("interrupt_" + std::to_string(target));
    const auto out = dir / "out";
    std::filesystem::create_directories(out);
    {
      std::ofstream f(dir / "scene.toml");  // 300 steps of a few ms each: it runs long past step 1
      f << "[specimen]\nW = 4.0\nH = 8.0\nh = 1.0\nweak_y = 4.0\n[loading]\nstrain_max = 0.3\nstrain_step = 0.001\n"
           "stop_after_band = false\n[output]\nvtu_every = 1\nplots = false\n";
      std::ofstream(out / "summary.json") << "{\"from\": \"an earlier run\"}\n";
    }
    ::setenv("GT_TEST_WRITE_DELAY_MS", "100", 1);
    const pid_t mpirun = spawn({GT_MPIEXEC, "-np", "2", "-x", "GT_TEST_WRITE_DELAY_MS", GT_SHEARBAND_FE_EXE,
                                (dir / "scene.toml").string(), "--out", out.string()},
                               dir / "run.log");
    ::unsetenv("GT_TEST_WRITE_DELAY_MS");
    const bool stepped = wait_for([&] { return std::filesystem::exists(out / "solution_0001.pvtu"); }, 40);
    std::vector<pid_t> ranks;
    for (pid_t c : children_of(mpirun))
      if (mpi_rank_of(c) >= 0) ranks.push_back(c);
    pid_t victim = 0;
    for (pid_t c : ranks)
      if (mpi_rank_of(c) == target) victim = c;
    if (victim > 0) ::kill(victim, SIGINT);
    else ::kill(mpirun, SIGKILL);  // not found: end the run, and fail below
    const int code = wait_exit(mpirun);
    const std::string log = read_text(dir / "run.log");
    INFO("SIGINT to rank " << target << "\n" << log);
    REQUIRE(stepped);
    REQUIRE(ranks.size() == 2);
    REQUIRE(victim > 0);
    CHECK(code == 130);
    CHECK(log.find("shearband-fe: interrupted (SIGINT): temporary files removed, exit status 130") != std::string::npos);
    for (pid_t c : ranks) CHECK(!running(c));  // no rank left running
    CHECK(!std::filesystem::exists(out / "summary.json"));
    int temporaries = 0;
    for (const auto& e : std::filesystem::directory_iterator(out)) temporaries += e.path().extension() == ".tmp";
    CHECK(temporaries == 0);
    CHECK(std::filesystem::exists(out / "scene.toml"));
    CHECK(ends_with(read_text(out / "solution_0001.pvtu"), "</VTKFile>\n"));
    CHECK(ends_with(read_text(out / "solution_0001.1.vtu"), "</VTKFile>\n"));
    CHECK(std::filesystem::exists(out / "fields_0001.csv"));
    std::filesystem::remove_all(dir);
  }
}
