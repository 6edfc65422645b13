// A 2D Cosserat continuum on a rectangle (or a quarter annulus), by finite elements on deal.II (FE.md §1, §3):
// unknowns (u1, u2, ω), FE_Q(p_u)² × FE_Q(p_ω) on a parallel::distributed::Triangulation<2>,
// PETSc distributed matrix, MUMPS direct solve (or GMRES + BoomerAMG), Newton with the exact,
// non-symmetric tangent of a CosseratMaterial per cell. This header keeps deal.II out of its
// users (pimpl): the program, the gates' tests and the benchmark include only this.
#pragma once
#include <mpi.h>

#include <array>
#include <complex>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gt/cosserat_material.hpp"

namespace gt::fe {

// deal.II's colorized boundary ids of a rectangle.
enum Side : int { left = 0, right = 1, bottom = 2, top = 3 };
enum Component : int { u1 = 0, u2 = 1, omega = 2 };

struct Rectangle {
  double x0 = 0, y0 = 0, W = 1, H = 1;  // [x0, x0 + W] × [y0, y0 + H]
  int nx = 4, ny = 4;                   // cells
};

// A quarter annulus a ≤ r ≤ b, 0 ≤ θ ≤ π/2 about the origin (the quarter plate with a hole, FE.md
// §4), n_r × n_theta cells graded geometrically in r (r = a (b/a)^s, s uniform), exact geometry
// (polar manifold, mapping of the element's degree). Its sides, as a rectangle in (s, θ): left =
// the hole (r = a), right = the outer arc (r = b), bottom = the x axis (θ = 0), top = the y axis.
struct QuarterAnnulus {
  double a = 0, b = 0;  // b > a > 0: used instead of Problem::mesh
  int n_r = 0, n_theta = 0;
};

// A prescribed value of one component on one side: value(x, y, λ), λ the load parameter.
struct Dirichlet {
  int side;
  int component;
  std::function<double(double x, double y, double lambda)> value;
};
// One component held at 0 at the mesh vertex nearest (x, y) (against rigid motion).
struct PointFix {
  double x, y;
  int component;
};
// A dead load on one side: (t1, t2, m) per unit length, constant t, or field(x, y, n1, n2) if
// given (n the outward unit normal there); not scaled by λ.
struct Traction {
  int side;
  std::array<double, 3> t;
  std::function<std::array<double, 3>(double x, double y, double n1, double n2)> field = {};
};

// gamg: GMRES + PETSc GAMG given the rigid modes as near-null space (gamg_solver.hpp).
enum class LinearSolver { mumps, gmres_amg, gamg };

struct Problem {
  Rectangle mesh;
  QuarterAnnulus annulus;  // b > 0: this mesh instead of the rectangle
  int u_degree = 2, omega_degree = 2;
  std::vector<Dirichlet> dirichlet;
  std::vector<PointFix> fixes;
  std::vector<Traction> tractions;
  std::vector<const CosseratMaterial*> materials;  // not owned; at least one
  std::function<int(double x, double y)> material_of;  // cell centre → index (null: 0)
  LinearSolver solver = LinearSolver::mumps;
  double newton_rtol = 1e-10;   // ‖R‖∞ ≤ rtol · ‖f_int‖∞ (the internal force scale) ...
  double newton_atol = 0.0;     // ... or ‖R‖∞ ≤ atol
  int newton_max = 25;
  double gmres_rtol = 1e-12;
  int gmres_max = 2000;
  // Arc-length control (CosseratFE::solve_arc_length): the increment's norm is
  // sqrt(Σ (w_c Δx_i)²) over every dof i of component c (the prescribed ones too), so that
  // displacements and rotations are made commensurate (the biaxial test: u / D and ω).
  std::array<double, 3> arc_weight = {1.0, 1.0, 1.0};
};

enum class NewtonStatus { converged, iteration_limit, material_failure, solver_failure, diverged };
const char* newton_status_name(NewtonStatus s);

struct NewtonReport {
  NewtonStatus status = NewtonStatus::iteration_limit;
  int iterations = 0;
  double residual = 0, residual_scale = 0;
  int linear_iterations = 0;          // GMRES iterations summed (0 for MUMPS)
  double t_assembly = 0, t_material = 0, t_solve = 0;  // seconds, summed over the iterations
  std::string message;                // what failed, if anything
  double lambda = 0;                  // the load parameter reached (solve: the one asked for)
  int fallbacks = 0;                  // arc length: corrector steps on the linearised constraint
};

// Per-cell averages over the quadrature points (locally owned cells only).
struct CellData {
  double x, y;                    // centre
  std::array<double, 6> q, s;     // (ε11, ε12, ε21, ε22, κ1, κ2), (σ11, σ12, σ21, σ22, μ1, μ2)
  double omega;                   // mean micro-rotation
  double nu;                      // void ratio (0 for materials without one)
  int material;
};

// The eigenvalues of the tangent nearest 0 (CosseratFE::tangent_eigenvalues): K x = λ M x on the
// free dofs, K the exact (non-symmetric) tangent at the current state, M the lumped L2 metric of
// the weighted field (M_ii = w_c² ∫ N_i dA, w = Problem::arc_weight: (u/D, ω) in the biaxial
// test, so M is an area in D² and λ has the units of K).
struct TangentEigen {
  std::vector<std::complex<double>> values;  // nearest 0 first (|λ| ascending)
  std::vector<double> errors;                // SLEPc's relative residual of each pair (of the inverted operator)
  int iterations = 0;                        // Krylov–Schur restarts
  std::string message;                       // non-empty: it failed (what)
};

// The mode at cell centres (tangent_eigenvalues' mode of smallest real part, real part): the
// weighted field scaled to max_i w_c |x_i| = 1, the largest entry positive.
struct ModeCell {
  double x, y;                  // centre [m]
  double u1, u2, omega;         // the mode there
  std::array<double, 6> q;      // its strains (ε11, ε12, ε21, ε22, κ1, κ2)
};

class CosseratFE {
 public:
  CosseratFE(Problem p, MPI_Comm comm);
  ~CosseratFE();

  // Checkpoint and restart: the mesh and the last two converged solutions (the state and the
  // predictors' previous one) go into mesh_file (deal.II's parallel::distributed save with
  // SolutionTransfer: mesh_file, .info, _fixed.data); the load parameters of both are returned
  // to be kept beside. Collective. The material workspaces are a cache (warm starts) and are
  // not saved: a restarted object starts them cold.
  struct SavedState {
    double lambda = 0, lambda_prev = 0;
    bool have_prev = false;
  };
  SavedState save(const std::string& mesh_file) const;
  // A CosseratFE continued from save(mesh_file): the same Problem (coarse mesh, elements,
  // boundary conditions), on any number of ranks.
  CosseratFE(Problem p, MPI_Comm comm, const std::string& mesh_file, const SavedState& state);
  CosseratFE(const CosseratFE&) = delete;
  CosseratFE& operator=(const CosseratFE&) = delete;

  // Newton at load parameter λ from the current solution (plus a linear predictor from the last
  // two converged states); on anything but converged the solution is restored.
  NewtonReport solve(double lambda);
  double lambda() const;  // of the last converged state

  // One step of arc-length control (Crisfield's cylindrical constraint, the bordered Newton
  // system): λ becomes an unknown and the step's total increment (u, ω, and the prescribed dofs
  // moving with λ) has the weighted norm `length` (Problem::arc_weight). Predictor: the secant
  // of the last two converged states, scaled to `length`; needs one converged solve() or
  // solve_arc_length() before. The Dirichlet values must be affine in λ (checked). On anything
  // but converged the solution is restored; report.lambda is the λ reached.
  NewtonReport solve_arc_length(double length);
  // The weighted norm of the last converged increment (0 before the first).
  double last_increment_norm() const;

  // The n eigenvalues of smallest magnitude of K x = λ M x (TangentEigen) at the current solution:
  // K assembled there (the warm starts restored after), MUMPS-factorised (a numeric
  // refactorisation after the first), SLEPc Krylov–Schur on the inverted operator
  // M^½ P K⁻¹ P M^½ (shift-and-invert at σ = 0 by hand), P the projection onto the free dofs:
  // the constrained rows of K (a diagonal entry put there by deal.II) lie in its null space and
  // give no eigenvalue. Collective. tol: SLEPc's relative tolerance.
  TangentEigen tangent_eigenvalues(int n, double tol = 1e-10);
  // The mode of the last tangent_eigenvalues (its eigenvalue of smallest real part) at the
  // locally owned cells' centres; empty before.
  std::vector<ModeCell> mode_cells() const;
  // The assembled tangent and metric as dense arrays on one rank (n_dofs² row-major, n_dofs), with
  // free[i] false on constrained dofs: the dense reference of the eigenvalue test (small meshes).
  void dense_tangent(std::vector<double>& K, std::vector<double>& M, std::vector<bool>& free);

  unsigned long n_dofs() const;
  unsigned long n_cells() const;  // global
  // L2 errors of u (both components together) and ω against exact(x, y) = (u1, u2, ω).
  std::array<double, 2> l2_errors(const std::function<std::array<double, 3>(double, double)>& exact) const;
  // The consistent reaction (internal force summed over the side's dofs of that component).
  double reaction(int side, int component) const;
  std::vector<CellData> cell_data() const;
  // The solution at points (every rank gets them; points outside: NaN).
  std::vector<std::array<double, 3>> values_at(const std::vector<std::array<double, 2>>& pts) const;
  // (σ11, σ12, σ21, σ22, μ1, μ2) of the material at points of the mesh (closures of cells: a vertex
  // is evaluated in one of its cells), every rank gets them; outside: NaN.
  std::vector<std::array<double, 6>> stress_at(const std::vector<std::array<double, 2>>& pts) const;
  // u, ω and the cell fields to <dir>/<stem>_<step>.pvtu and one <stem>_<step>.<rank>.vtu per
  // rank, each written atomically, the record last; returns every file's name (the pieces, then
  // the record).
  std::vector<std::string> write_vtu(const std::string& dir, const std::string& stem, unsigned step) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gt::fe
