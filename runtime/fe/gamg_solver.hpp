// An iterative solve of the non-symmetric Newton system: GMRES preconditioned by PETSc's
// smoothed-aggregation AMG (GAMG) that is given the near-null space of the 2D Cosserat operator
// (issue 23 item 4): the two translations and the rigid rotation u = θ(−y, x), ω = θ, which
// leave the strains ε_ab = u_b,a − e_ab ω and κ = ∇ω zero. One object per run; each Newton
// iteration's matrix has the same pattern, so GAMG keeps its interpolation (reuse) and rebuilds
// the coarse operators. The option beside MUMPS ([loading] solver = "gamg"), not the default.
#pragma once
#include <petscksp.h>

#include <string>
#include <vector>

namespace gt::fe {

class GamgSolver {
 public:
  GamgSolver() = default;
  GamgSolver(const GamgSolver&) = delete;
  GamgSolver& operator=(const GamgSolver&) = delete;
  ~GamgSolver() { reset(); }

  bool has_modes() const { return nsp_ != nullptr; }
  // The near-null space (vectors laid out as A's rows), orthonormalised here and attached to A.
  PetscErrorCode set_modes(Mat A, MPI_Comm comm, const std::vector<Vec>& modes) {
    PetscErrorCode e = 0;
    for (size_t i = 0; !e && i < modes.size(); ++i) {  // Gram-Schmidt, twice for rounding
      for (int pass = 0; !e && pass < 2; ++pass)
        for (size_t j = 0; !e && j < i; ++j) {
          PetscScalar d = 0;
          e = VecDot(modes[i], modes[j], &d);
          if (!e) e = VecAXPY(modes[i], -d, modes[j]);
        }
      if (!e) e = VecNormalize(modes[i], nullptr);
    }
    if (!e) e = MatNullSpaceCreate(comm, PETSC_FALSE, static_cast<PetscInt>(modes.size()), modes.data(), &nsp_);
    if (!e) e = MatSetNearNullSpace(A, nsp_);
    return e;
  }
  // Sets up the preconditioner for A (the first call creates the solver).
  PetscErrorCode setup(Mat A, MPI_Comm comm, double rtol, int max_its, int restart) {
    PetscErrorCode e = 0;
    if (!ksp_) {
      PC pc;
      e = KSPCreate(comm, &ksp_);
      if (!e) e = KSPSetType(ksp_, KSPGMRES);
      if (!e) e = KSPGMRESSetRestart(ksp_, restart);
      if (!e) e = KSPSetPCSide(ksp_, PC_RIGHT);  // the tolerance on the true residual |b − A x| / |b|
      if (!e) e = KSPSetTolerances(ksp_, rtol, 0.0, PETSC_DEFAULT, max_its);
      if (!e) e = KSPGetPC(ksp_, &pc);
      if (!e) e = PCSetType(pc, PCGAMG);
      if (!e) e = PCGAMGSetReuseInterpolation(pc, PETSC_TRUE);
    }
    if (!e) e = KSPSetOperators(ksp_, A, A);
    if (!e) e = KSPSetUp(ksp_);
    if (e) reset_solver();
    return e;
  }
  // x = A⁻¹ b to the relative tolerance (zero initial guess); its iterations, and in `what` a
  // message on failure.
  PetscErrorCode solve(Vec b, Vec x, int& its, std::string& what) {
    PetscErrorCode e = KSPSolve(ksp_, b, x);
    KSPConvergedReason why = KSP_CONVERGED_ITS;
    PetscInt n = 0;
    if (!e) e = KSPGetConvergedReason(ksp_, &why);
    if (!e) e = KSPGetIterationNumber(ksp_, &n);
    its += static_cast<int>(n);
    if (e || why < 0) {
      what = "GMRES + GAMG (PETSc error " + std::to_string(static_cast<int>(e)) + ", reason " +
             std::to_string(static_cast<int>(why)) + " after " + std::to_string(static_cast<int>(n)) + " iterations)";
      return e ? e : PETSC_ERR_NOT_CONVERGED;
    }
    return 0;
  }

 private:
  void reset_solver() {
    if (ksp_) KSPDestroy(&ksp_);
    ksp_ = nullptr;
  }
  void reset() {
    reset_solver();
    if (nsp_) MatNullSpaceDestroy(&nsp_);
    nsp_ = nullptr;
  }
  KSP ksp_ = nullptr;
  MatNullSpace nsp_ = nullptr;
};

}  // namespace gt::fe
