// Gate d (the brief, FE.md §3): one rank and two ranks give the same results up to solver
// tolerance. The same small scene (a weak zone, so the field is not homogeneous) is run plainly
// and under mpirun -np 2; the load curve and the last step's cell fields (written in a
// rank-independent order) must agree to 1e-9 of each column's scale: both runs stop Newton at
// |R|inf <= 1e-12 |f_int|inf, and 1e-9 leaves a factor 1000 for the conditioning of the solve.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "tests/fe/csv_compare.hpp"
#include "tests/fe/spawn.hpp"

namespace {

std::filesystem::path last_fields(const std::filesystem::path& d) {
  std::filesystem::path best;
  for (const auto& e : std::filesystem::directory_iterator(d))
    if (e.path().extension() == ".csv" && e.path().filename().string().rfind("fields_", 0) == 0 && e.path() > best)
      best = e.path();
  return best;
}

}  // namespace

TEST_CASE("FE one rank and two ranks agree to solver tolerance", "[ranks]") {
  using namespace gt::fe::test;
  const auto dir = fresh_dir("ranks");
  {
    std::ofstream f(dir / "scene.toml");
    f << "[specimen]\nW = 6.0\nH = 12.0\nh = 1.0\nweak_y = 6.0\nweak_dnu0 = 0.05\n"
         "[loading]\nstrain_max = 0.02\nstrain_step = 0.005\nnewton_rtol = 1e-12\n[output]\nvtu_every = 0\nplots = false\n";
  }
  const std::string exe = GT_SHEARBAND_FE_EXE, scene = (dir / "scene.toml").string();
  const Ran one = run_command("\"" + exe + "\" \"" + scene + "\" -q --out \"" + (dir / "one").string() + "\"", dir / "one.log");
  INFO(one.out);
  REQUIRE(one.code == 0);
  const Ran two = run_command(std::string(GT_MPIEXEC) + " -np 2 \"" + exe + "\" \"" + scene + "\" -q --out \"" +
                                  (dir / "two").string() + "\"",
                              dir / "two.log");
  INFO(two.out);
  REQUIRE(two.code == 0);
  // Columns newton (7), cuts (8), residual (9) differ legitimately; so do the band line's
  // inclination and thickness (11, 12) before a band exists: in a near-uniform increment equal
  // scores of many lines are decided by rounding.
  const double curve = worst_relative(read_numbers(dir / "one" / "load_displacement.csv"),
                                      read_numbers(dir / "two" / "load_displacement.csv"), {7, 8, 9, 11, 12});
  const auto f1 = last_fields(dir / "one"), f2 = last_fields(dir / "two");
  REQUIRE(f1.filename() == f2.filename());
  const double fields = worst_relative(read_numbers(f1), read_numbers(f2), {});
  CHECK(read_text(dir / "two" / "summary.json").find("\"ranks\": 2") != std::string::npos);
  CHECK(read_text(dir / "one" / "summary.json").find("\"ranks\": 1") != std::string::npos);
  std::printf("1 vs 2 ranks: load curve %.2e, cell fields %.2e (relative to each column's scale)\n", curve, fields);
  CHECK(curve <= 1e-9);
  CHECK(fields <= 1e-9);
  std::filesystem::remove_all(dir);
}
