// The FE gates' test runner: Catch2 inside MPI (deal.II's MPI_InitFinalize, which also starts
// PETSc). Under mpirun every rank runs the same tests; a failing check on any rank fails.
// The tests that start shearband-fe themselves (tags [ranks], [cli], [interrupt], [restart]) run
// without MPI here, so that the mpirun they start is not nested in this process's MPI.
#define CATCH_CONFIG_RUNNER
#include <deal.II/base/mpi.h>

#include <catch2/catch.hpp>
#include <memory>
#include <string>

int main(int argc, char** argv) {
  bool spawns = false;
  for (int i = 1; i < argc; ++i)
    for (const char* tag : {"[ranks]", "[cli]", "[interrupt]", "[restart]"}) spawns |= std::string(argv[i]) == tag;
  if (spawns) return Catch::Session().run(argc, argv);
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const int result = Catch::Session().run(argc, argv);
  return dealii::Utilities::MPI::max(result, MPI_COMM_WORLD);  // fail if any rank failed
}
