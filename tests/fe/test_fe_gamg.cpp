// [loading] solver = "gamg" (GMRES + PETSc GAMG given the rigid modes, gamg_solver.hpp) follows
// the same load path as MUMPS: the default specimen with its weak zone at h = 1, 4 steps of
// Δ/H = 0.005. Both Newton runs stop at |R|inf <= 1e-10 |f_int|inf and GMRES solves to 1e-12 of
// |b|, so the converged states differ by the Newton tolerance through the tangent; 1e-8 of the
// force (the homogeneous gate's tolerance) leaves a factor 100 for its conditioning. The GMRES
// iterations are printed (a benchmark is bench_fe --solver mumps,gamg). Cost: 12 s on 2 ranks at load 12.
#include <mpi.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "runtime/fe/biaxial_fe.hpp"

TEST_CASE("FE GMRES + GAMG with the rigid modes follows the MUMPS load path", "[gamg]") {
  using namespace gt::fe;
  FeScene sc = fe_default_scene();
  sc.loading.strain_max = 0.02;
  const auto direct = run_biaxial(sc, "", MPI_COMM_WORLD, false);
  sc.loading.solver = "gamg";
  const auto amg = run_biaxial(sc, "", MPI_COMM_WORLD, false);
  REQUIRE(direct.steps.size() == 4);
  REQUIRE(amg.steps.size() == direct.steps.size());
  double worst = 0;
  for (size_t i = 0; i < amg.steps.size(); ++i)
    worst = std::max(worst, std::abs(amg.steps[i].force - direct.steps[i].force) / std::abs(direct.steps[i].force));
  std::printf("GAMG against MUMPS: %zu steps, platen force to %.2e relative; %d GMRES iterations in %d Newton iterations\n",
              amg.steps.size(), worst, amg.linear_total, amg.newton_total);
  CHECK(direct.linear_total == 0);
  CHECK(amg.linear_total > 0);
  CHECK(worst <= 1e-8);
}
