// The direct solve of the non-symmetric Newton system: MUMPS through PETSc's KSP (preonly + LU),
// one object kept for a whole run. The matrix's sparsity never changes (the mesh and the
// constraints are fixed), so after the first factorisation PETSc redoes only the numeric one:
// MUMPS's analysis (ordering, symbolic factorisation; sequential on the host rank) runs once per
// run instead of once per Newton iteration (verification/PERFORMANCE.md, the FE section).
#pragma once
#include <petscksp.h>

#include <string>

namespace gt::fe {

class MumpsSolver {
 public:
  MumpsSolver() = default;
  MumpsSolver(const MumpsSolver&) = delete;
  MumpsSolver& operator=(const MumpsSolver&) = delete;
  ~MumpsSolver() { reset(); }

  // Factorises A (the symbolic part only at the first call, or after a failure). Returns the
  // PETSc error code (0: ok); on error the next call starts afresh.
  PetscErrorCode factor(Mat A, MPI_Comm comm) {
    PetscErrorCode e = 0;
    if (!ksp_) {
      PC pc;
      e = KSPCreate(comm, &ksp_);
      if (!e) e = KSPSetType(ksp_, KSPPREONLY);
      if (!e) e = KSPGetPC(ksp_, &pc);
      if (!e) e = PCSetType(pc, PCLU);
      if (!e) e = PCFactorSetMatSolverType(pc, MATSOLVERMUMPS);
    }
    if (!e) e = KSPSetOperators(ksp_, A, A);  // same nonzero pattern: numeric refactorisation
    if (!e) e = KSPSetUp(ksp_);
    if (e) reset();
    return e;
  }
  // x = A⁻¹ b with the last factorisation; the error code, and in `what` a message on failure.
  PetscErrorCode solve(Vec b, Vec x, std::string& what) {
    if (!ksp_) {
      what = "MUMPS: no factorisation";
      return PETSC_ERR_ORDER;
    }
    PetscErrorCode e = KSPSolve(ksp_, b, x);
    KSPConvergedReason why = KSP_CONVERGED_ITS;
    if (!e) e = KSPGetConvergedReason(ksp_, &why);
    if (e || why < 0) {
      what = "MUMPS (PETSc error " + std::to_string(static_cast<int>(e)) + ", reason " +
             std::to_string(static_cast<int>(why)) + ")";
      reset();
      return e ? e : PETSC_ERR_NOT_CONVERGED;
    }
    return 0;
  }

 private:
  void reset() {
    if (ksp_) KSPDestroy(&ksp_);
    ksp_ = nullptr;
  }
  KSP ksp_ = nullptr;
};

}  // namespace gt::fe
