// The Cosserat finite elements of cosserat_fe.hpp (FE.md §1, §3). The one deal.II translation
// unit of the solver: keep it so (each deal.II TU costs ~25 s and ~1.3 GB to compile).
#include "runtime/fe/cosserat_fe.hpp"

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/petsc_precondition.h>
#include <deal.II/lac/petsc_solver.h>
#include <deal.II/lac/petsc_sparse_matrix.h>
#include <deal.II/lac/petsc_vector.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <petscksp.h>
#include <slepceps.h>

#include "runtime/fe/gamg_solver.hpp"
#include "runtime/fe/mumps_solver.hpp"
#include "runtime/io/atomic_file.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace gt::fe {

using namespace dealii;

const char* newton_status_name(NewtonStatus s) {
  switch (s) {
    case NewtonStatus::converged: return "converged";
    case NewtonStatus::iteration_limit: return "iteration_limit";
    case NewtonStatus::material_failure: return "material_failure";
    case NewtonStatus::solver_failure: return "solver_failure";
    case NewtonStatus::diverged: return "diverged";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// One component of the vector field (u1, u2, ω) given by a scalar function of (x, y).
class ComponentFunction : public Function<2> {
 public:
  ComponentFunction(std::function<double(double, double)> f, int component)
      : Function<2>(3), f_(std::move(f)), c_(component) {}
  double value(const Point<2>& p, unsigned int c) const override {
    return static_cast<int>(c) == c_ ? f_(p[0], p[1]) : 0.0;
  }

 private:
  std::function<double(double, double)> f_;
  int c_;
};

class VectorFunction : public Function<2> {
 public:
  explicit VectorFunction(std::function<std::array<double, 3>(double, double)> f) : Function<2>(3), f_(std::move(f)) {}
  double value(const Point<2>& p, unsigned int c) const override { return f_(p[0], p[1])[c]; }

 private:
  std::function<std::array<double, 3>(double, double)> f_;
};

ComponentMask mask_of(int component) {
  std::vector<bool> m(3, false);
  m[static_cast<size_t>(component)] = true;
  return ComponentMask(m);
}

}  // namespace

struct CosseratFE::Impl {
  Problem p;
  MPI_Comm comm;
  parallel::distributed::Triangulation<2> tria;
  FESystem<2> fe;
  DoFHandler<2> dof;
  MappingQ<2> mapping;  // degree 1 on the rectangle, the element's on the curved annulus
  IndexSet owned, relevant;
  AffineConstraints<double> constraints;  // homogeneous: the Newton update
  std::map<types::global_dof_index, double> fixed_zero;  // point fixes (always 0)
  PETScWrappers::MPI::SparseMatrix K;
  PETScWrappers::MPI::Vector u, u_prev, R, f_int, du;  // owned
  PETScWrappers::MPI::Vector u_ghost;                  // relevant
  PETScWrappers::MPI::Vector f_int_ghost;
  double lam = 0, lam_prev = 0;
  bool have_prev = false;
  // Arc length (set up at its first use): g = du/dλ of the prescribed values (the pattern of
  // the Dirichlet data, affine in λ), dRdl = dR/dλ = −K g with the homogeneous constraints,
  // wsq the squared weights of the norm per dof.
  bool arc_ready = false;
  PETScWrappers::MPI::Vector g, dRdl, wsq, a_vec, b_vec;  // owned
  PETScWrappers::MPI::Vector g_ghost;                      // relevant
  std::vector<Workspace> ws;  // per active cell × quadrature point (warm starts)
  MumpsSolver mumps;          // one symbolic factorisation per run
  GamgSolver gamg;            // [loading] solver = "gamg"
  std::array<PETScWrappers::MPI::Vector, 3> rigid_modes;  // its near-null space
  // The eigen-analysis (tangent_eigenvalues, set up at its first use): pm = P M^½ (0 on the
  // constrained dofs), pminv = P M^-½, wvec the weights w_c; mode the last mode found.
  bool metric_ready = false, have_mode = false;
  PETScWrappers::MPI::Vector pm, pminv, wvec, mode;  // owned
  PETScWrappers::MPI::Vector mode_ghost;              // relevant
  QGauss<2> quad;
  QGauss<1> face_quad;

  // restart: a mesh file of CosseratFE::save, loaded onto the same coarse mesh (empty: refined here).
  Impl(Problem pr, MPI_Comm c, const std::string& restart = "")
      : p(std::move(pr)),
        comm(c),
        tria(c),
        fe(FE_Q<2>(p.u_degree), 2, FE_Q<2>(p.omega_degree), 1),
        mapping(p.annulus.b > 0 ? static_cast<unsigned>(p.u_degree) : 1u),
        quad(p.u_degree + 1),
        face_quad(p.u_degree + 1) {
    if (p.materials.empty()) throw std::invalid_argument("CosseratFE: no material");
    const auto& m = p.mesh;
    double size = std::max(m.W, m.H);
    if (p.annulus.b > 0) {
      const QuarterAnnulus an = p.annulus;
      if (!(an.a > 0 && an.b > an.a && an.n_r > 0 && an.n_theta > 0)) throw std::invalid_argument("CosseratFE: annulus");
      // The (s, θ) rectangle mapped to r = a (b/a)^s: cells of aspect ≈ 1 when n_r ≈ n_θ ln(b/a)/(π/2).
      Triangulation<2> coarse;
      GridGenerator::subdivided_hyper_rectangle(coarse, {static_cast<unsigned>(an.n_r), static_cast<unsigned>(an.n_theta)},
                                                Point<2>(0, 0), Point<2>(1, 0.5 * M_PI), true);
      GridTools::transform(
          [an](const Point<2>& st) {
            const double r = an.a * std::pow(an.b / an.a, st[0]);
            return Point<2>(r * std::cos(st[1]), r * std::sin(st[1]));
          },
          coarse);
      tria.copy_triangulation(coarse);
      tria.set_all_manifold_ids(0);
      tria.set_manifold(0, PolarManifold<2>(Point<2>(0, 0)));
      size = an.b;
    } else {
      // p4est keeps the coarse mesh on every rank, so the nx × ny mesh is built as the coarsest
      // grid whose k-fold global refinement it is (k as large as both counts allow): a rank then
      // stores its own part of the fine mesh, not all of it (with the material workspaces
      // below, sized by the cells a rank knows).
      int k = 0;
      while (k < 12 && m.nx % (2 << k) == 0 && m.ny % (2 << k) == 0) ++k;
      GridGenerator::subdivided_hyper_rectangle(
          tria, {static_cast<unsigned>(m.nx >> k), static_cast<unsigned>(m.ny >> k)}, Point<2>(m.x0, m.y0),
          Point<2>(m.x0 + m.W, m.y0 + m.H), true);
      if (restart.empty()) tria.refine_global(static_cast<unsigned>(k));
    }
    if (!restart.empty()) tria.load(restart);  // the refinement saved, on any number of ranks
    dof.reinit(tria);
    dof.distribute_dofs(fe);
    owned = dof.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof, relevant);

    constraints.clear();
    constraints.reinit(relevant);
    DoFTools::make_hanging_node_constraints(dof, constraints);
    for (const auto& d : p.dirichlet)
      VectorTools::interpolate_boundary_values(mapping, dof, static_cast<types::boundary_id>(d.side),
                                               Functions::ZeroFunction<2>(3), constraints, mask_of(d.component));
    const double tol = 1e-9 * size;
    for (const auto& f : p.fixes) {
      for (const auto& cell : dof.active_cell_iterators()) {
        if (cell->is_artificial()) continue;
        for (unsigned v = 0; v < GeometryInfo<2>::vertices_per_cell; ++v) {
          const Point<2> x = cell->vertex(v);
          if (std::abs(x[0] - f.x) > tol || std::abs(x[1] - f.y) > tol) continue;
          const auto i = cell->vertex_dof_index(v, static_cast<unsigned>(f.component));
          if (relevant.is_element(i) && !constraints.is_constrained(i)) constraints.add_line(i);
          fixed_zero[i] = 0.0;
        }
      }
    }
    constraints.close();

    DynamicSparsityPattern dsp(relevant);
    DoFTools::make_sparsity_pattern(dof, dsp, constraints, false);
    SparsityTools::distribute_sparsity_pattern(dsp, owned, comm, relevant);
    K.reinit(owned, owned, dsp, comm);
    for (auto* v : {&u, &u_prev, &R, &f_int, &du}) v->reinit(owned, comm);
    u_ghost.reinit(owned, relevant, comm);
    f_int_ghost.reinit(owned, relevant, comm);
    ws.assign(tria.n_active_cells() * quad.size(), Workspace{});
  }

  int material_of(const Point<2>& c) const {
    if (!p.material_of) return 0;
    const int k = p.material_of(c[0], c[1]);
    if (k < 0 || k >= static_cast<int>(p.materials.size())) throw std::out_of_range("CosseratFE: material index");
    return k;
  }

  // Sets the Dirichlet values at λ into u (owned entries), then refreshes the ghosts.
  void impose(PETScWrappers::MPI::Vector& x, double lambda) {
    std::map<types::global_dof_index, double> bv;
    for (const auto& d : p.dirichlet) {
      auto f = d.value;
      ComponentFunction g([f, lambda](double X, double Y) { return f(X, Y, lambda); }, d.component);
      VectorTools::interpolate_boundary_values(mapping, dof, static_cast<types::boundary_id>(d.side), g, bv,
                                               mask_of(d.component));
    }
    for (const auto& [i, v] : fixed_zero) bv[i] = v;
    for (const auto& [i, v] : bv)
      if (owned.is_element(i)) x(i) = v;
    x.compress(VectorOperation::insert);
  }

  // q at quadrature point k of a cell from the ghosted solution (B of FE.md §1).
  static void fill_B(const FEValues<2>& fv, const FESystem<2>& fe, unsigned i, unsigned k, double* B) {
    for (int j = 0; j < 6; ++j) B[j] = 0.0;
    const unsigned c = fe.system_to_component_index(i).first;
    const Tensor<1, 2> g = fv.shape_grad_component(i, k, c);
    if (c == 0) { B[0] = g[0]; B[1] = g[1]; }              // ε11 = u1,1, ε12 = u1,2
    else if (c == 1) { B[2] = g[0]; B[3] = g[1]; }         // ε21 = u2,1, ε22 = u2,2
    else {                                                 // ε12 += ω, ε21 −= ω, κ = ∇ω
      const double v = fv.shape_value_component(i, k, 2);
      B[1] = v; B[2] = -v; B[4] = g[0]; B[5] = g[1];
    }
  }

  // Assembles K (if wanted), R = f_ext − f_int (constrained rows zero) and f_int, and with
  // with_dRdl (needs the matrix) dRdl = −K g, the change of R per unit λ through the prescribed
  // dofs: the local tangent times the local pattern, with the same constraints. Returns the
  // first material status that is not ok.
  Status assemble(bool with_matrix, double& t_material, std::string& message, bool with_dRdl = false) {
    const UpdateFlags flags = update_values | update_gradients | update_JxW_values | update_quadrature_points;
    FEValues<2> fv(mapping, fe, quad, flags);
    FEFaceValues<2> ffv(mapping, fe, face_quad,
                        update_values | update_JxW_values | update_quadrature_points | update_normal_vectors);
    const unsigned n = fe.n_dofs_per_cell(), nq = quad.size();
    FullMatrix<double> Kc(n, n);
    Vector<double> Rc(n), Fc(n), gc(n), Lc(n);
    std::vector<types::global_dof_index> ids(n);
    std::vector<double> Bs(static_cast<size_t>(n) * 6), cell_u(n);
    if (with_matrix) K = 0;
    if (with_dRdl) dRdl = 0;
    R = 0;
    f_int = 0;
    Status status = Status::ok;
    for (const auto& cell : dof.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      fv.reinit(cell);
      cell->get_dof_indices(ids);
      for (unsigned i = 0; i < n; ++i) cell_u[i] = u_ghost(ids[i]);
      const CosseratMaterial& mat = *p.materials[static_cast<size_t>(material_of(cell->center()))];
      Kc = 0;
      Rc = 0;
      for (unsigned k = 0; k < nq; ++k) {
        double q[6] = {0, 0, 0, 0, 0, 0}, s[6], J[36];
        for (unsigned i = 0; i < n; ++i) {
          fill_B(fv, fe, i, k, &Bs[6 * i]);
          for (int a = 0; a < 6; ++a) q[a] += Bs[6 * i + a] * cell_u[i];
        }
        const auto t0 = Clock::now();
        const Status st = mat.evaluate(q, s, with_matrix ? J : nullptr,
                                       &ws[cell->active_cell_index() * nq + k]);
        t_material += seconds_since(t0);
        if (st != Status::ok) {
          if (status == Status::ok) {
            status = st;
            message = "material status " + std::to_string(static_cast<int>(st)) + " at (" +
                      std::to_string(fv.quadrature_point(k)[0]) + ", " + std::to_string(fv.quadrature_point(k)[1]) +
                      "), q = (" + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " + std::to_string(q[2]) +
                      ", " + std::to_string(q[3]) + ", " + std::to_string(q[4]) + ", " + std::to_string(q[5]) + ")";
          }
          continue;
        }
        const double w = fv.JxW(k);
        for (unsigned i = 0; i < n; ++i) {
          const double* Bi = &Bs[6 * i];
          double r = 0;
          for (int a = 0; a < 6; ++a) r += s[a] * Bi[a];
          Rc(i) -= r * w;  // −∫ σ_ab δε_ab + μ_a δκ_a
          if (!with_matrix) continue;
          double BJ[6] = {0, 0, 0, 0, 0, 0};  // B_iᵀ J
          for (int a = 0; a < 6; ++a)
            if (Bi[a] != 0.0)
              for (int b = 0; b < 6; ++b) BJ[b] += Bi[a] * J[6 * a + b];
          for (unsigned j = 0; j < n; ++j) {
            const double* Bj = &Bs[6 * j];
            double kij = 0;
            for (int b = 0; b < 6; ++b) kij += BJ[b] * Bj[b];
            Kc(i, j) += kij * w;
          }
        }
      }
      for (unsigned i = 0; i < n; ++i) Fc(i) = -Rc(i);  // f_int before the loads
      for (const auto& tr : p.tractions)
        for (unsigned f = 0; f < GeometryInfo<2>::faces_per_cell; ++f) {
          if (!cell->face(f)->at_boundary() || cell->face(f)->boundary_id() != static_cast<types::boundary_id>(tr.side)) continue;
          ffv.reinit(cell, f);
          for (unsigned k = 0; k < face_quad.size(); ++k) {
            const Point<2> x = ffv.quadrature_point(k);
            const Tensor<1, 2> nv = ffv.normal_vector(k);
            const std::array<double, 3> t = tr.field ? tr.field(x[0], x[1], nv[0], nv[1]) : tr.t;
            for (unsigned i = 0; i < n; ++i) {
              const unsigned c = fe.system_to_component_index(i).first;
              Rc(i) += t[c] * ffv.shape_value_component(i, k, c) * ffv.JxW(k);
            }
          }
        }
      if (with_matrix && with_dRdl) {
        for (unsigned i = 0; i < n; ++i) gc(i) = g_ghost(ids[i]);
        Kc.vmult(Lc, gc);
        Lc *= -1.0;
        constraints.distribute_local_to_global(Lc, ids, dRdl);
      }
      if (with_matrix) constraints.distribute_local_to_global(Kc, Rc, ids, K, R);
      else constraints.distribute_local_to_global(Rc, ids, R);
      f_int.add(ids, Fc);
    }
    if (with_matrix) K.compress(VectorOperation::add);
    if (with_dRdl) dRdl.compress(VectorOperation::add);
    R.compress(VectorOperation::add);
    f_int.compress(VectorOperation::add);
    // The first failure anywhere fails every rank.
    const int mine = static_cast<int>(status);
    const int any = Utilities::MPI::max(mine, comm);
    if (any != 0 && status == Status::ok) {
      status = static_cast<Status>(any);
      message = "material status " + std::to_string(any) + " on another rank";
    }
    return status;
  }

  // K x = b for each (b, x): one MUMPS factorisation (MumpsSolver) for all, or one AMG
  // preconditioner and a GMRES solve each; the constrained entries of x from the constraints.
  bool linear_solve(std::initializer_list<std::pair<const PETScWrappers::MPI::Vector*, PETScWrappers::MPI::Vector*>> rhs,
                    NewtonReport& rep) {
    try {
      if (p.solver == LinearSolver::mumps) {
        std::string what;
        bool failed = mumps.factor(K.petsc_matrix(), comm) != 0;
        for (auto it = rhs.begin(); !failed && it != rhs.end(); ++it) failed = mumps.solve(*it->first, *it->second, what) != 0;
        if (failed) {
          rep.message = "linear solver: " + (what.empty() ? std::string("MUMPS factorisation failed") : what);
          return false;
        }
      } else if (p.solver == LinearSolver::gamg) {
        std::string what;
        if (!gamg.has_modes() && set_rigid_modes() != 0) what = "GAMG: the near-null space could not be set";
        bool failed = !what.empty() || gamg.setup(K.petsc_matrix(), comm, p.gmres_rtol, p.gmres_max, 200) != 0;
        if (failed && what.empty()) what = "GAMG setup failed";
        for (auto it = rhs.begin(); !failed && it != rhs.end(); ++it) {
          *it->second = 0;
          failed = gamg.solve(*it->first, *it->second, rep.linear_iterations, what) != 0;
        }
        if (failed) {
          rep.message = "linear solver: " + what;
          return false;
        }
      } else {
        PETScWrappers::PreconditionBoomerAMG::AdditionalData ad;
        ad.symmetric_operator = false;
        PETScWrappers::PreconditionBoomerAMG amg(K, ad);
        for (auto [b, x] : rhs) {
          SolverControl sc(static_cast<unsigned>(p.gmres_max), p.gmres_rtol * std::max(b->l2_norm(), 1e-300));
          PETScWrappers::SolverGMRES solver(sc, comm, PETScWrappers::SolverGMRES::AdditionalData(200));
          *x = 0;
          solver.solve(K, *x, *b, amg);
          rep.linear_iterations += static_cast<int>(sc.last_step());
        }
      }
    } catch (const std::exception& e) {
      rep.message = std::string("linear solver: ") + e.what();
      return false;
    }
    for (const auto& bx : rhs) constraints.distribute(*bx.second);
    return true;
  }

  // f(global index, component) for every locally owned dof (once per cell that holds it).
  template <class F>
  void for_owned_dofs(F f) const {
    std::vector<types::global_dof_index> ids(fe.n_dofs_per_cell());
    for (const auto& cell : dof.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      cell->get_dof_indices(ids);
      for (unsigned i = 0; i < ids.size(); ++i)
        if (owned.is_element(ids[i])) f(ids[i], fe.system_to_component_index(i).first);
    }
  }

  // The rigid modes of the operator (translations in u1 and u2, the rotation u = θ(−y, x), ω = θ
  // about the mesh's centre) at the owned dofs, given to GAMG.
  PetscErrorCode set_rigid_modes() {
    std::map<types::global_dof_index, Point<2>> at;
    DoFTools::map_dofs_to_support_points(mapping, dof, at);
    const Point<2> c(p.mesh.x0 + 0.5 * p.mesh.W, p.mesh.y0 + 0.5 * p.mesh.H);
    for (auto& v : rigid_modes) v.reinit(owned, comm);
    for_owned_dofs([&](types::global_dof_index i, unsigned comp) {
      const Tensor<1, 2> x = at.at(i) - c;
      rigid_modes[0](i) = comp == 0 ? 1.0 : 0.0;
      rigid_modes[1](i) = comp == 1 ? 1.0 : 0.0;
      rigid_modes[2](i) = comp == 0 ? -x[1] : comp == 1 ? x[0] : 1.0;
    });
    std::vector<Vec> v;
    for (auto& m : rigid_modes) {
      m.compress(VectorOperation::insert);
      v.push_back(static_cast<const Vec&>(m));
    }
    return gamg.set_modes(K.petsc_matrix(), comm, v);
  }

  // K a = R and K b = dRdl (the bordered systems of arc length and of the tangent predictor).
  bool linear_solve_two(NewtonReport& rep) { return linear_solve({{&R, &a_vec}, {&dRdl, &b_vec}}, rep); }

  // Assembles at the current u (ghosts refreshed), timing it into rep.
  Status timed_assemble(NewtonReport& rep, bool with_dRdl, std::string& message) {
    u_ghost = u;
    const auto t0 = Clock::now();
    double tm = 0;
    const Status st = assemble(true, tm, message, with_dRdl);
    rep.t_assembly += seconds_since(t0);
    rep.t_material += tm;
    return st;
  }

  // A step's end: a converged state becomes the last one (the previous kept for the predictors),
  // anything else restores the state from before the step.
  void conclude(NewtonReport& rep, const PETScWrappers::MPI::Vector& u_saved, const std::vector<Workspace>& ws_saved,
                double lambda) {
    if (rep.status == NewtonStatus::converged) {
      u_prev = u_saved;
      lam_prev = lam;
      lam = lambda;
      have_prev = true;
    } else {
      u = u_saved;
      ws = ws_saved;
    }
    rep.lambda = lambda;
    u_ghost = u;
  }

  // The head of a Newton iteration, shared by Δ and arc-length control: assembles K and R (and
  // dR/dλ), then tests convergence and the loop's bounds. True when rep.status is final
  // (converged, or why it stopped); false: solve and go on.
  bool assess(NewtonReport& rep, int it, double& res0, bool with_dRdl) {
    if (timed_assemble(rep, with_dRdl, rep.message) != Status::ok) {
      rep.status = NewtonStatus::material_failure;
      return true;
    }
    rep.residual = R.linfty_norm();
    rep.residual_scale = f_int.linfty_norm();
    if (!std::isfinite(rep.residual)) { rep.status = NewtonStatus::diverged; rep.message = "non-finite residual"; return true; }
    if (res0 < 0) res0 = rep.residual;
    if (rep.residual <= p.newton_rtol * rep.residual_scale || rep.residual <= p.newton_atol) {
      rep.status = NewtonStatus::converged;
      rep.iterations = it;
      return true;
    }
    if (it >= p.newton_max) { rep.status = NewtonStatus::iteration_limit; rep.iterations = it; return true; }
    if (it > 3 && rep.residual > 1e8 * res0) { rep.status = NewtonStatus::diverged; rep.message = "residual grew 1e8-fold"; return true; }
    return false;
  }


  // pm, pminv and wvec of the eigen-analysis: M_ii = w_c² ∫ N_i dA (lumped: every FE_Q
  // Lagrange basis function has a positive integral on squares, so M > 0).
  void setup_metric() {
    if (metric_ready) return;
    PETScWrappers::MPI::Vector mass(owned, comm);
    for (auto* v : {&pm, &pminv, &wvec, &mode}) v->reinit(owned, comm);
    mode_ghost.reinit(owned, relevant, comm);
    FEValues<2> fv(mapping, fe, quad, update_values | update_JxW_values);
    const unsigned n = fe.n_dofs_per_cell();
    Vector<double> mc(n);
    std::vector<types::global_dof_index> ids(n);
    for (const auto& cell : dof.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      fv.reinit(cell);
      cell->get_dof_indices(ids);
      mc = 0;
      for (unsigned i = 0; i < n; ++i) {
        const unsigned c = fe.system_to_component_index(i).first;
        for (unsigned k = 0; k < quad.size(); ++k) mc(i) += fv.shape_value_component(i, k, c) * fv.JxW(k);
        mc(i) *= p.arc_weight[c] * p.arc_weight[c];
      }
      mass.add(ids, mc);
    }
    mass.compress(VectorOperation::add);
    for_owned_dofs([&](types::global_dof_index i, unsigned comp) {
      const double m = mass(i);
      if (!(m > 0)) throw std::logic_error("CosseratFE: a lumped metric entry is not positive");
      const bool free = !constraints.is_constrained(i);
      pm(i) = free ? std::sqrt(m) : 0.0;
      pminv(i) = free ? 1.0 / std::sqrt(m) : 0.0;
      wvec(i) = p.arc_weight[comp];
    });
    for (auto* v : {&pm, &pminv, &wvec}) v->compress(VectorOperation::insert);
    metric_ready = true;
  }

  // K assembled at the current u, the warm starts as before (the load path does not depend on
  // whether the eigen-analysis runs).
  Status assemble_here(std::string& message) {
    const std::vector<Workspace> ws_saved = ws;
    u_ghost = u;
    double tm = 0;
    const Status st = assemble(true, tm, message);
    ws = ws_saved;
    return st;
  }

  // The shell operator y = P M^½ K⁻¹ M^½ P x on the last MUMPS factorisation.
  struct Shell {
    Impl* m;
    Vec t1, t2;
    std::string what;
  };
  static PetscErrorCode shell_mult(Mat A, Vec x, Vec y) {
    Shell* s = nullptr;
    PetscErrorCode e = MatShellGetContext(A, &s);
    if (!e) e = VecPointwiseMult(s->t1, x, s->m->pm);
    if (!e) e = s->m->mumps.solve(s->t1, s->t2, s->what);
    if (!e) e = VecPointwiseMult(y, s->t2, s->m->pm);
    return e;
  }

  TangentEigen tangent_eigenvalues(int n, double tol) {
    TangentEigen out;
    if (n < 1) throw std::invalid_argument("CosseratFE::tangent_eigenvalues: n = " + std::to_string(n) + ", must be >= 1");
    setup_metric();
    std::string msg;
    if (assemble_here(msg) != Status::ok) {
      out.message = "the tangent could not be assembled: " + msg;
      return out;
    }
    if (mumps.factor(K.petsc_matrix(), comm) != 0) {
      out.message = "MUMPS factorisation of the tangent failed";
      return out;
    }
    const Vec& ref = pm;
    PetscInt local = 0, global = 0;
    Shell sh{this, nullptr, nullptr, {}};
    Mat A = nullptr;
    EPS eps = nullptr;
    Vec xr = nullptr, xi = nullptr;
    PetscErrorCode e = VecGetLocalSize(ref, &local);
    if (!e) e = VecGetSize(ref, &global);
    if (!e) e = VecDuplicate(ref, &sh.t1);
    if (!e) e = VecDuplicate(ref, &sh.t2);
    if (!e) e = VecDuplicate(ref, &xr);
    if (!e) e = VecDuplicate(ref, &xi);
    if (!e) e = MatCreateShell(comm, local, local, global, global, &sh, &A);
    if (!e) e = MatShellSetOperation(A, MATOP_MULT, reinterpret_cast<void (*)(void)>(&Impl::shell_mult));
    if (!e) e = EPSCreate(comm, &eps);
    if (!e) e = EPSSetOperators(eps, A, nullptr);
    if (!e) e = EPSSetProblemType(eps, EPS_NHEP);
    if (!e) e = EPSSetType(eps, EPSKRYLOVSCHUR);
    // The largest θ of the inverted operator are the λ = 1/θ nearest 0.
    if (!e) e = EPSSetWhichEigenpairs(eps, EPS_LARGEST_MAGNITUDE);
    if (!e) e = EPSSetDimensions(eps, n, std::max(2 * n + 10, 24), PETSC_DEFAULT);
    if (!e) e = EPSSetTolerances(eps, tol, 1000);
    // The start vector lies in the free dofs (pm: nonzero on every one, the same on any rank count).
    Vec v0 = pm;
    if (!e) e = EPSSetInitialSpace(eps, 1, &v0);
    if (!e) e = EPSSolve(eps);
    PetscInt nconv = 0, its = 0;
    if (!e) e = EPSGetConverged(eps, &nconv);
    if (!e) e = EPSGetIterationNumber(eps, &its);
    struct Pair {
      std::complex<double> lambda;
      double error;
      PetscInt index;
    };
    std::vector<Pair> pairs;
    for (PetscInt i = 0; !e && i < nconv; ++i) {
      PetscScalar kr = 0, ki = 0;
      PetscReal err = 0;
      e = EPSGetEigenvalue(eps, i, &kr, &ki);
      if (!e) e = EPSComputeError(eps, i, EPS_ERROR_RELATIVE, &err);
      const std::complex<double> theta(kr, ki);
      if (!e && std::abs(theta) > 0) pairs.push_back({1.0 / theta, err, i});
    }
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return std::abs(a.lambda) < std::abs(b.lambda); });
    if (static_cast<int>(pairs.size()) > n) pairs.resize(static_cast<size_t>(n));
    // The mode of the smallest real part: x = M^-½ y (its real part), scaled to max w_c |x_i| = 1.
    if (!e && !pairs.empty()) {
      const Pair& low = *std::min_element(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
        return a.lambda.real() < b.lambda.real();
      });
      PetscScalar kr = 0, ki = 0;
      e = EPSGetEigenpair(eps, low.index, &kr, &ki, xr, xi);
      if (!e) e = VecPointwiseMult(mode, xr, pminv);
      if (!e) e = VecPointwiseMult(sh.t1, mode, wvec);
      PetscReal hi = 0, lo = 0;
      if (!e) e = VecMax(sh.t1, nullptr, &hi);
      if (!e) e = VecMin(sh.t1, nullptr, &lo);
      const double scale = -lo > hi ? 1.0 / lo : 1.0 / hi;
      if (!e && std::isfinite(scale)) e = VecScale(mode, scale);
      if (!e) {
        mode_ghost = mode;
        have_mode = true;
      }
    }
    if (e) out.message = "SLEPc/PETSc error " + std::to_string(static_cast<int>(e)) + (sh.what.empty() ? "" : " (" + sh.what + ")");
    else if (static_cast<int>(pairs.size()) < n)
      out.message = "Krylov-Schur converged " + std::to_string(pairs.size()) + " of " + std::to_string(n) + " eigenvalues";
    for (const Pair& pr : pairs) {
      out.values.push_back(pr.lambda);
      out.errors.push_back(pr.error);
    }
    out.iterations = static_cast<int>(its);
    if (eps) EPSDestroy(&eps);
    if (A) MatDestroy(&A);
    for (Vec* v : {&sh.t1, &sh.t2, &xr, &xi})
      if (*v) VecDestroy(v);
    return out;
  }

  NewtonReport solve(double lambda) {
    NewtonReport rep;
    PETScWrappers::MPI::Vector u_saved(u);
    const std::vector<Workspace> ws_saved = ws;
    // Predictor: linear extrapolation from the last two converged states; without them (the
    // first step) the tangent one.
    if (have_prev && lam != lam_prev) {
      du = u;
      du -= u_prev;
      u.add((lambda - lam) / (lam - lam_prev), du);
    } else if (!have_prev && lambda != lam) {
      tangent_predictor(lambda, rep);
    }
    impose(u, lambda);
    double res0 = -1;
    for (int it = 0;; ++it) {
      if (assess(rep, it, res0, false)) break;
      const auto t0 = Clock::now();
      const bool ok = linear_solve({{&R, &du}}, rep);
      rep.t_solve += seconds_since(t0);
      if (!ok) { rep.status = NewtonStatus::solver_failure; break; }
      u += du;
      rep.iterations = it + 1;
    }
    conclude(rep, u_saved, ws_saved, lambda);
    return rep;
  }

  // The first step's predictor: u + a + Δλ b with K a = R, K b = dR/dλ at the current state,
  // the linearised response to the whole load step. Without it the first iterate moves only the
  // prescribed values, so the row of cells next to the platen takes the whole step (strain
  // Δ/h: at h <= 0.125 the void ratio left (3.23) there for every halving allowed). Skipped
  // (u unchanged) where the Dirichlet data are not affine in λ or a solve fails.
  void tangent_predictor(double lambda, NewtonReport& rep) {
    try {
      setup_arc();
    } catch (const std::invalid_argument&) {
      return;
    }
    std::string msg;
    if (timed_assemble(rep, true, msg) != Status::ok) return;
    const auto t0 = Clock::now();
    NewtonReport lin;
    const bool ok = linear_solve_two(lin);
    rep.t_solve += seconds_since(t0);
    rep.linear_iterations += lin.linear_iterations;
    if (!ok) return;
    u += a_vec;
    u.add(lambda - lam, b_vec);
  }

  // The pattern g, checked affine (g(2) = 2 g(1) − g(0) to rounding), and the weights.
  void setup_arc() {
    if (arc_ready) return;
    for (auto* v : {&g, &dRdl, &wsq, &a_vec, &b_vec}) v->reinit(owned, comm);
    g_ghost.reinit(owned, relevant, comm);
    PETScWrappers::MPI::Vector z0(owned, comm), z2(owned, comm);
    impose(z0, 0.0);
    impose(g, 1.0);
    impose(z2, 2.0);
    g -= z0;
    z2 -= z0;
    z2.add(-2.0, g);
    if (z2.linfty_norm() > 1e-12 * std::max(1.0, g.linfty_norm()))
      throw std::invalid_argument("CosseratFE: arc length needs Dirichlet values affine in the load parameter");
    g_ghost = g;
    for_owned_dofs([&](types::global_dof_index i, unsigned comp) {
      const double w = p.arc_weight[comp];
      wsq(i) = w * w;
    });
    wsq.compress(VectorOperation::insert);
    arc_ready = true;
  }

  // (x, y)_w = Σ w_i² x_i y_i
  double dot_w(const PETScWrappers::MPI::Vector& x, const PETScWrappers::MPI::Vector& y) const {
    PETScWrappers::MPI::Vector t(x);
    t.scale(wsq);
    return t * y;
  }

  double last_increment_norm() {
    if (!have_prev) return 0.0;
    setup_arc();
    PETScWrappers::MPI::Vector d(u);
    d -= u_prev;
    return std::sqrt(dot_w(d, d));
  }

  NewtonReport solve_arc_length(double length) {
    NewtonReport rep;
    if (!have_prev) throw std::logic_error("CosseratFE::solve_arc_length: no converged increment to start from");
    setup_arc();
    PETScWrappers::MPI::Vector u_saved(u), d_old(u), Du(u), t(u);
    const std::vector<Workspace> ws_saved = ws;
    d_old -= u_prev;  // the last converged increment (the secant)
    const double n_old = std::sqrt(dot_w(d_old, d_old));
    rep.lambda = lam;
    if (!(n_old > 0) || !(length > 0)) {
      rep.status = NewtonStatus::diverged;
      rep.message = "arc length: no increment to follow (norm 0)";
      return rep;
    }
    const double l2 = length * length, scale = length / n_old;
    double lambda = lam + scale * (lam - lam_prev);  // predictor: the secant scaled to the arc length
    u.add(scale, d_old);
    impose(u, lambda);
    double res0 = -1;
    for (int it = 0;; ++it) {
      if (assess(rep, it, res0, true)) break;
      const auto t0 = Clock::now();
      const bool ok = linear_solve_two(rep);
      rep.t_solve += seconds_since(t0);
      if (!ok) { rep.status = NewtonStatus::solver_failure; break; }
      // The corrector: Δx = (u − u_saved) + a + δλ t, t = b + g (the total change per unit λ),
      // with |Δx|_w = length: A δλ² + B δλ + C = 0 (Crisfield 1981, cylindrical).
      t = b_vec;
      t += g;
      Du = u;
      Du -= u_saved;
      Du += a_vec;
      const double A = dot_w(t, t), B = 2 * dot_w(Du, t), C = dot_w(Du, Du) - l2, disc = B * B - 4 * A * C;
      double dl;
      if (A > 0 && disc >= 0) {
        // Of the two roots the one whose increment turns least from the last step's (Crisfield).
        const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
        const double r1 = q / A, r2 = q != 0 ? C / q : r1;
        const double c1 = dot_w(d_old, Du) + r1 * dot_w(d_old, t), c2 = dot_w(d_old, Du) + r2 * dot_w(d_old, t);
        dl = c1 >= c2 ? r1 : r2;
      } else {
        // No real root (the corrector left the sphere's reach): the constraint linearised at the
        // current increment D = u − u_saved, (D, D + a + δλ t)_w = length² (updated normal plane).
        PETScWrappers::MPI::Vector D(u);
        D -= u_saved;
        const double dt = dot_w(D, t);
        if (dt == 0) { rep.status = NewtonStatus::diverged; rep.message = "arc length: the constraint is singular"; break; }
        dl = (l2 - dot_w(D, Du)) / dt;
        ++rep.fallbacks;
      }
      u += a_vec;
      u.add(dl, b_vec);
      lambda += dl;
      impose(u, lambda);
      rep.iterations = it + 1;
    }
    conclude(rep, u_saved, ws_saved, lambda);
    return rep;
  }
};

CosseratFE::CosseratFE(Problem p, MPI_Comm comm) : impl_(std::make_unique<Impl>(std::move(p), comm)) {
  impl_->impose(impl_->u, 0.0);
  impl_->u_ghost = impl_->u;
}
CosseratFE::CosseratFE(Problem p, MPI_Comm comm, const std::string& mesh_file, const SavedState& state)
    : impl_(std::make_unique<Impl>(std::move(p), comm, mesh_file)) {
  Impl& m = *impl_;
  parallel::distributed::SolutionTransfer<2, PETScWrappers::MPI::Vector> transfer(m.dof);
  std::vector<PETScWrappers::MPI::Vector*> into = {&m.u, &m.u_prev};
  transfer.deserialize(into);
  for (auto* v : into) v->compress(VectorOperation::insert);
  m.lam = state.lambda;
  m.lam_prev = state.lambda_prev;
  m.have_prev = state.have_prev;
  m.u_ghost = m.u;
}

CosseratFE::SavedState CosseratFE::save(const std::string& mesh_file) const {
  const Impl& m = *impl_;
  // SolutionTransfer packs from ghosted vectors (the dofs of every locally owned cell).
  PETScWrappers::MPI::Vector u(m.owned, m.relevant, m.comm), up(m.owned, m.relevant, m.comm);
  u = m.u;
  up = m.u_prev;
  parallel::distributed::SolutionTransfer<2, PETScWrappers::MPI::Vector> transfer(m.dof);
  transfer.prepare_for_serialization(std::vector<const PETScWrappers::MPI::Vector*>{&u, &up});
  m.tria.save(mesh_file);
  return {m.lam, m.lam_prev, m.have_prev};
}

CosseratFE::~CosseratFE() = default;

NewtonReport CosseratFE::solve(double lambda) { return impl_->solve(lambda); }
TangentEigen CosseratFE::tangent_eigenvalues(int n, double tol) { return impl_->tangent_eigenvalues(n, tol); }

std::vector<ModeCell> CosseratFE::mode_cells() const {
  const Impl& m = *impl_;
  std::vector<ModeCell> out;
  if (!m.have_mode) return out;
  const QMidpoint<2> centre;
  FEValues<2> fv(m.mapping, m.fe, centre, update_values | update_gradients | update_quadrature_points);
  const unsigned n = m.fe.n_dofs_per_cell();
  std::vector<types::global_dof_index> ids(n);
  std::vector<double> B(6);
  for (const auto& cell : m.dof.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fv.reinit(cell);
    cell->get_dof_indices(ids);
    ModeCell c{};
    c.x = fv.quadrature_point(0)[0];
    c.y = fv.quadrature_point(0)[1];
    double v[3] = {0, 0, 0};
    for (unsigned i = 0; i < n; ++i) {
      const double xi = m.mode_ghost(ids[i]);
      const unsigned comp = m.fe.system_to_component_index(i).first;
      v[comp] += fv.shape_value_component(i, 0, comp) * xi;
      Impl::fill_B(fv, m.fe, i, 0, B.data());
      for (int a = 0; a < 6; ++a) c.q[static_cast<size_t>(a)] += B[static_cast<size_t>(a)] * xi;
    }
    c.u1 = v[0], c.u2 = v[1], c.omega = v[2];
    out.push_back(c);
  }
  return out;
}

void CosseratFE::dense_tangent(std::vector<double>& Kd, std::vector<double>& Md, std::vector<bool>& free) {
  Impl& m = *impl_;
  if (Utilities::MPI::n_mpi_processes(m.comm) != 1) throw std::logic_error("CosseratFE::dense_tangent: one rank only");
  m.setup_metric();
  std::string msg;
  if (m.assemble_here(msg) != Status::ok) throw std::runtime_error("CosseratFE::dense_tangent: " + msg);
  const unsigned long n = m.dof.n_dofs();
  Kd.assign(n * n, 0.0);
  Md.assign(n, 0.0);
  free.assign(n, false);
  for (unsigned long i = 0; i < n; ++i) {
    for (auto it = m.K.begin(i); it != m.K.end(i); ++it) Kd[i * n + it->column()] = it->value();
    free[i] = !m.constraints.is_constrained(i);
    const double s = m.pm(i);
    Md[i] = s * s;  // 0 on the constrained dofs
  }
}

NewtonReport CosseratFE::solve_arc_length(double length) { return impl_->solve_arc_length(length); }
double CosseratFE::last_increment_norm() const { return impl_->last_increment_norm(); }
double CosseratFE::lambda() const { return impl_->lam; }
unsigned long CosseratFE::n_dofs() const { return impl_->dof.n_dofs(); }
unsigned long CosseratFE::n_cells() const { return impl_->tria.n_global_active_cells(); }

std::array<double, 2> CosseratFE::l2_errors(const std::function<std::array<double, 3>(double, double)>& exact) const {
  const Impl& m = *impl_;
  VectorFunction f(exact);
  Vector<float> cellwise(m.tria.n_active_cells());
  const QGauss<2> q(m.p.u_degree + 2);
  std::array<double, 2> e{};
  const ComponentSelectFunction<2> su(std::make_pair(0u, 2u), 3), sw(2u, 3);
  VectorTools::integrate_difference(m.mapping, m.dof, m.u_ghost, f, cellwise, q, VectorTools::L2_norm, &su);
  e[0] = VectorTools::compute_global_error(m.tria, cellwise, VectorTools::L2_norm);
  VectorTools::integrate_difference(m.mapping, m.dof, m.u_ghost, f, cellwise, q, VectorTools::L2_norm, &sw);
  e[1] = VectorTools::compute_global_error(m.tria, cellwise, VectorTools::L2_norm);
  return e;
}

double CosseratFE::reaction(int side, int component) const {
  Impl& m = *impl_;
  m.u_ghost = m.u;
  double tm = 0;
  std::string msg;
  (void)m.assemble(false, tm, msg);
  const IndexSet b = DoFTools::extract_boundary_dofs(m.dof, mask_of(component), {static_cast<types::boundary_id>(side)});
  double sum = 0;
  for (const auto i : b)
    if (m.owned.is_element(i)) sum += m.f_int(i);
  return Utilities::MPI::sum(sum, m.comm);
}

std::vector<CellData> CosseratFE::cell_data() const {
  Impl& m = *impl_;
  FEValues<2> fv(m.mapping, m.fe, m.quad, update_values | update_gradients | update_JxW_values);
  const unsigned n = m.fe.n_dofs_per_cell(), nq = m.quad.size();
  std::vector<types::global_dof_index> ids(n);
  std::vector<double> B(6);
  std::vector<CellData> out;
  for (const auto& cell : m.dof.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fv.reinit(cell);
    cell->get_dof_indices(ids);
    CellData d{};
    d.x = cell->center()[0];
    d.y = cell->center()[1];
    d.material = m.material_of(cell->center());
    const CosseratMaterial& mat = *m.p.materials[static_cast<size_t>(d.material)];
    double area = 0;
    for (unsigned k = 0; k < nq; ++k) {
      double q[6] = {0, 0, 0, 0, 0, 0}, s[6] = {0, 0, 0, 0, 0, 0}, w = 0;
      for (unsigned i = 0; i < n; ++i) {
        Impl::fill_B(fv, m.fe, i, k, B.data());
        const double ui = m.u_ghost(ids[i]);
        for (int a = 0; a < 6; ++a) q[a] += B[static_cast<size_t>(a)] * ui;
        if (m.fe.system_to_component_index(i).first == 2) w += fv.shape_value_component(i, k, 2) * ui;
      }
      Workspace wk = m.ws[cell->active_cell_index() * nq + k];
      if (mat.evaluate(q, s, nullptr, &wk) != Status::ok)
        for (double& x : s) x = std::numeric_limits<double>::quiet_NaN();
      const double jw = fv.JxW(k);
      area += jw;
      for (int a = 0; a < 6; ++a) {
        d.q[static_cast<size_t>(a)] += q[a] * jw;
        d.s[static_cast<size_t>(a)] += s[a] * jw;
      }
      d.omega += w * jw;
    }
    for (auto& x : d.q) x /= area;
    for (auto& x : d.s) x /= area;
    d.omega /= area;
    d.nu = mat.void_ratio(d.q.data());
    out.push_back(d);
  }
  return out;
}

std::vector<std::array<double, 3>> CosseratFE::values_at(const std::vector<std::array<double, 2>>& pts) const {
  const Impl& m = *impl_;
  std::vector<double> sum(pts.size() * 4, 0.0);
  Vector<double> v(3);
  for (size_t k = 0; k < pts.size(); ++k) {
    const Point<2> x(pts[k][0], pts[k][1]);
    try {
      const auto found = GridTools::find_active_cell_around_point(m.mapping, m.dof, x);
      if (!found.first->is_locally_owned()) continue;
      const Quadrature<2> qd(GeometryInfo<2>::project_to_unit_cell(found.second));
      FEValues<2> fv(m.mapping, m.fe, qd, update_values);
      fv.reinit(found.first);
      std::vector<Vector<double>> vals(1, Vector<double>(3));
      fv.get_function_values(m.u_ghost, vals);
      for (int c = 0; c < 3; ++c) sum[4 * k + static_cast<size_t>(c)] = vals[0][static_cast<unsigned>(c)];
      sum[4 * k + 3] = 1.0;
    } catch (...) {
      // not in this rank's part of the mesh
    }
  }
  Utilities::MPI::sum(sum, m.comm, sum);
  std::vector<std::array<double, 3>> out(pts.size());
  for (size_t k = 0; k < pts.size(); ++k)
    for (int c = 0; c < 3; ++c)
      out[k][static_cast<size_t>(c)] = sum[4 * k + 3] > 0 ? sum[4 * k + static_cast<size_t>(c)] / sum[4 * k + 3]
                                                          : std::numeric_limits<double>::quiet_NaN();
  return out;
}

std::vector<std::array<double, 6>> CosseratFE::stress_at(const std::vector<std::array<double, 2>>& pts) const {
  const Impl& m = *impl_;
  std::vector<double> sum(pts.size() * 7, 0.0);
  const unsigned n = m.fe.n_dofs_per_cell();
  std::vector<types::global_dof_index> ids(n);
  std::vector<double> B(6);
  for (size_t k = 0; k < pts.size(); ++k) {
    const Point<2> x(pts[k][0], pts[k][1]);
    // The first locally owned cell that holds x (a search over the owned cells only: the
    // global search crashed on 2 ranks with the curved mapping of the annulus).
    auto cell = m.dof.end();
    Point<2> xi;
    for (auto c = m.dof.begin_active(); c != m.dof.end(); ++c) {
      if (!c->is_locally_owned()) continue;
      const double tol = 1e-6 * c->diameter();  // the vertex's box, for points on the cell's edge
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (unsigned v = 0; v < GeometryInfo<2>::vertices_per_cell; ++v)
        for (int d = 0; d < 2; ++d) {
          lo[d] = std::min(lo[d], c->vertex(v)[d]);
          hi[d] = std::max(hi[d], c->vertex(v)[d]);
        }
      // (a curved edge may bulge out of the vertices' box by a little: enlarged by a tenth)
      const double gx = 0.1 * (hi[0] - lo[0]) + tol, gy = 0.1 * (hi[1] - lo[1]) + tol;
      if (x[0] < lo[0] - gx || x[0] > hi[0] + gx || x[1] < lo[1] - gy || x[1] > hi[1] + gy) continue;
      try {
        xi = m.mapping.transform_real_to_unit_cell(c, x);
      } catch (...) {
        continue;
      }
      if (!GeometryInfo<2>::is_inside_unit_cell(xi, 1e-8)) continue;
      cell = c;
      break;
    }
    if (cell == m.dof.end()) continue;
    {
      const Quadrature<2> qd(GeometryInfo<2>::project_to_unit_cell(xi));
      FEValues<2> fv(m.mapping, m.fe, qd, update_values | update_gradients);
      fv.reinit(cell);
      cell->get_dof_indices(ids);
      double q[6] = {0, 0, 0, 0, 0, 0}, s[6];
      for (unsigned i = 0; i < n; ++i) {
        Impl::fill_B(fv, m.fe, i, 0, B.data());
        for (int a = 0; a < 6; ++a) q[a] += B[static_cast<size_t>(a)] * m.u_ghost(ids[i]);
      }
      const CosseratMaterial& mat = *m.p.materials[static_cast<size_t>(m.material_of(cell->center()))];
      Workspace wk{};
      if (mat.evaluate(q, s, nullptr, &wk) != Status::ok) continue;
      for (int a = 0; a < 6; ++a) sum[7 * k + static_cast<size_t>(a)] = s[a];
      sum[7 * k + 6] = 1.0;
    }
  }
  // A point on a rank boundary may be found on two ranks: the mean (the same value up to the
  // discontinuity of the stress between cells).
  Utilities::MPI::sum(sum, m.comm, sum);
  std::vector<std::array<double, 6>> out(pts.size());
  for (size_t k = 0; k < pts.size(); ++k)
    for (int a = 0; a < 6; ++a)
      out[k][static_cast<size_t>(a)] = sum[7 * k + 6] > 0 ? sum[7 * k + static_cast<size_t>(a)] / sum[7 * k + 6]
                                                          : std::numeric_limits<double>::quiet_NaN();
  return out;
}

std::vector<std::string> CosseratFE::write_vtu(const std::string& dir, const std::string& stem, unsigned step) const {
  const Impl& m = *impl_;
  const auto cells = cell_data();
  const unsigned nc = m.tria.n_active_cells();
  static const char* qn[6] = {"eps11", "eps12", "eps21", "eps22", "kappa1", "kappa2"};
  static const char* sn[6] = {"sigma11", "sigma12", "sigma21", "sigma22", "mu1", "mu2"};
  std::vector<Vector<float>> qv(6, Vector<float>(nc)), sv(6, Vector<float>(nc));
  Vector<float> nu(nc), mat(nc), contact(nc), sliding(nc), rank(nc);
  size_t k = 0;
  for (const auto& cell : m.tria.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    const CellData& d = cells[k++];
    const unsigned i = cell->active_cell_index();
    for (size_t a = 0; a < 6; ++a) {
      qv[a][i] = static_cast<float>(d.q[a]);
      sv[a][i] = static_cast<float>(d.s[a]);
    }
    nu[i] = static_cast<float>(d.nu);
    mat[i] = static_cast<float>(d.material);
    rank[i] = static_cast<float>(Utilities::MPI::this_mpi_process(m.comm));
    // Contact fractions (of the directions, χ = 0 weight) at the cell's mean state.
    if (const auto* mm = dynamic_cast<const MicromechanicalMaterial*>(m.p.materials[static_cast<size_t>(d.material)])) {
      try {
        double c = 0, sl = 0;
        for (const Region& r : mm->model().regions(State{{d.q[0], d.q[1], d.q[2], d.q[3], d.q[4], d.q[5]}})) {
          const double len = (r.to - r.from) / (2 * M_PI);
          if (r.mode != Mode::none) c += len;
          if (r.mode == Mode::slide_plus || r.mode == Mode::slide_minus) sl += len;
        }
        contact[i] = static_cast<float>(c);
        sliding[i] = static_cast<float>(sl);
      } catch (...) {
        contact[i] = sliding[i] = std::numeric_limits<float>::quiet_NaN();
      }
    }
  }
  DataOut<2> out;
  out.attach_dof_handler(m.dof);
  std::vector<std::string> names = {"u", "u", "omega"};
  std::vector<DataComponentInterpretation::DataComponentInterpretation> interp = {
      DataComponentInterpretation::component_is_part_of_vector, DataComponentInterpretation::component_is_part_of_vector,
      DataComponentInterpretation::component_is_scalar};
  out.add_data_vector(m.u_ghost, names, DataOut<2>::type_dof_data, interp);
  for (size_t a = 0; a < 6; ++a) {
    out.add_data_vector(qv[a], qn[a], DataOut<2>::type_cell_data);
    out.add_data_vector(sv[a], sn[a], DataOut<2>::type_cell_data);
  }
  out.add_data_vector(nu, "void_ratio", DataOut<2>::type_cell_data);
  out.add_data_vector(mat, "material", DataOut<2>::type_cell_data);
  out.add_data_vector(contact, "contact_fraction", DataOut<2>::type_cell_data);
  out.add_data_vector(sliding, "sliding_fraction", DataOut<2>::type_cell_data);
  out.add_data_vector(rank, "rank", DataOut<2>::type_cell_data);
  out.build_patches(m.mapping, static_cast<unsigned>(m.p.u_degree));
  // deal.II's write_vtu_with_pvtu_record writes in place; here each piece is written atomically
  // (an interrupt leaves no half-written file) and the record after every piece is complete.
  char base[64];
  std::snprintf(base, sizeof base, "_%04u", step);
  const std::string name = stem + base;
  const unsigned ranks = Utilities::MPI::n_mpi_processes(m.comm), me = Utilities::MPI::this_mpi_process(m.comm);
  std::vector<std::string> files;
  for (unsigned r = 0; r < ranks; ++r) files.push_back(name + "." + std::to_string(r) + ".vtu");
  std::ostringstream piece;
  out.write_vtu(piece);
  write_file_atomic(std::filesystem::path(dir) / files[me], piece.str());
  MPI_Barrier(m.comm);
  if (me == 0) {
    std::ostringstream record;
    out.write_pvtu_record(record, files);
    write_file_atomic(std::filesystem::path(dir) / (name + ".pvtu"), record.str());
  }
  files.push_back(name + ".pvtu");
  return files;
}

}  // namespace gt::fe
