// run_biaxial (biaxial_fe.hpp): FE.md §2 and the outputs of §5.
#include "runtime/fe/biaxial_fe.hpp"
#include "runtime/fe/checkpoint.hpp"

#include "runtime/io/atomic_file.hpp"  // every result file: rank 0 only
#include "runtime/scene/validity_json.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>

namespace gt::fe {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int rank_of(MPI_Comm c) {
  int r = 0;
  MPI_Comm_rank(c, &r);
  return r;
}

std::string num(double x) {
  if (!std::isfinite(x)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);  // round-trip precision: runs compare
  return b;
}

// The shear-strain magnitude of an increment: sqrt((Δε11 − Δε22)² + (Δε12 + Δε21)²).
double shear(const std::array<double, 6>& a, const std::array<double, 6>& b) {
  const double d = (a[0] - b[0]) - (a[3] - b[3]), s = (a[1] - b[1]) + (a[2] - b[2]);
  return std::sqrt(d * d + s * s);
}

// Every rank's doubles on every rank, in rank order.
std::vector<double> gather_doubles(const std::vector<double>& flat, MPI_Comm comm) {
  int n = static_cast<int>(flat.size()), size = 1;
  MPI_Comm_size(comm, &size);
  std::vector<int> counts(static_cast<size_t>(size)), displs(static_cast<size_t>(size));
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  int total = 0;
  for (int r = 0; r < size; ++r) displs[static_cast<size_t>(r)] = total, total += counts[static_cast<size_t>(r)];
  std::vector<double> all(static_cast<size_t>(total));
  MPI_Allgatherv(flat.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, comm);
  return all;
}

// Gathers every rank's cells on every rank (x, y, 6 q, 6 s, ω, ν, material: pack_cells).
std::vector<CellData> gather(const std::vector<CellData>& mine, MPI_Comm comm) {
  const std::vector<double> all = gather_doubles(pack_cells(mine), comm);
  std::vector<CellData> out = unpack_cells(all.data(), all.size() / kCellDoubles);
  // A rank-independent order (row by row), so that outputs compare across rank counts.
  std::sort(out.begin(), out.end(), [](const CellData& a, const CellData& b) {
    return a.y != b.y ? a.y < b.y : a.x < b.x;
  });
  return out;
}

// fields_<step>.csv: the cell fields at a step, dgamma the shear-strain increment since `before`.
std::string fields_csv(const std::vector<CellData>& now, const std::vector<CellData>& before, double D) {
  std::ostringstream o;
  o << "x_diameters,y_diameters,gamma,dgamma,omega,eps11,eps12,eps21,eps22,kappa1,kappa2,sigma11,sigma12,sigma21,"
       "sigma22,mu1,mu2,void_ratio,material\n";
  const std::array<double, 6> zero{};
  for (size_t i = 0; i < now.size(); ++i) {
    const auto& c = now[i];
    o << num(c.x / D) << "," << num(c.y / D) << "," << num(shear(c.q, zero)) << "," << num(shear(c.q, before[i].q)) << ","
      << num(c.omega);
    for (double v : c.q) o << "," << num(v);
    for (double v : c.s) o << "," << num(v);
    o << "," << num(c.nu) << "," << c.material << "\n";
  }
  return o.str();
}

// Every rank's mode cells (CosseratFE::mode_cells) on every rank, row by row.
std::vector<ModeCell> gather_modes(const std::vector<ModeCell>& mine, MPI_Comm comm) {
  constexpr size_t k = 11;
  std::vector<double> flat;
  for (const ModeCell& c : mine) {
    flat.insert(flat.end(), {c.x, c.y, c.u1, c.u2, c.omega});
    flat.insert(flat.end(), c.q.begin(), c.q.end());
  }
  const std::vector<double> all = gather_doubles(flat, comm);
  std::vector<ModeCell> out(all.size() / k);
  for (size_t i = 0; i < out.size(); ++i) {
    const double* c = &all[k * i];
    out[i] = {c[0], c[1], c[2], c[3], c[4], {c[5], c[6], c[7], c[8], c[9], c[10]}};
  }
  std::sort(out.begin(), out.end(), [](const ModeCell& a, const ModeCell& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  return out;
}

double mode_shear(const ModeCell& c) { return shear(c.q, std::array<double, 6>{}); }

// eigenmode.csv: the mode at every cell centre; u in diameters and κ per diameter, as the mode is
// scaled (max over the dofs of |u|/D and |ω| = 1).
std::string eigenmode_csv(const std::vector<ModeCell>& cells, double D) {
  std::ostringstream o;
  o << "x_diameters,y_diameters,u1_diameters,u2_diameters,omega,gamma,eps11,eps12,eps21,eps22,kappa1_per_diameter,"
       "kappa2_per_diameter\n";
  for (const ModeCell& c : cells) {
    o << num(c.x / D) << "," << num(c.y / D) << "," << num(c.u1 / D) << "," << num(c.u2 / D) << "," << num(c.omega) << ","
      << num(mode_shear(c));
    for (int a = 0; a < 4; ++a) o << "," << num(c.q[static_cast<size_t>(a)]);
    o << "," << num(c.q[4] * D) << "," << num(c.q[5] * D) << "\n";
  }
  return o.str();
}

// The measures of a step from its cell fields: the mean shear strain, the largest rotation and
// the band in the shear-strain increment since `prev` (h: the cell size in diameters).
void measure_step(StepRecord& r, const std::vector<CellData>& now, const std::vector<CellData>& prev, double D, double h) {
  std::vector<CellSample> inc;
  double gsum = 0;
  for (size_t i = 0; i < now.size(); ++i) {
    inc.push_back({now[i].x / D, now[i].y / D, h * h, shear(now[i].q, prev[i].q)});
    gsum += now[i].q[0] - now[i].q[3];
    r.omega_max = std::max(r.omega_max, std::abs(now[i].omega));
  }
  r.gamma_mean = gsum / static_cast<double>(now.size());
  r.increment = measure_band(inc);
}


// The materials of a specimen (the base ν₀ and the imperfection's raised values, one material per
// distinct ν₀), the cell → material map and the note that says which.
void add_imperfection(const FeScene& sc, BiaxialSpecimen& out, std::function<int(double, double)>& material_of,
                      const std::vector<ModeCell>& mode) {
  const SpecimenSpec& sp = sc.specimen;
  const LoadingSpec& ld = sc.loading;
  const ModelParams& p0 = sc.base.model;
  const double D = out.D, Wm = sp.W * D, Hm = sp.H * D;
  auto& mats = out.materials;
  std::vector<std::string>& notes = out.notes;
  auto add_material = [&](double dnu) {
    ModelParams p = p0;
    p.nu0 = p0.nu0 + dnu;
    p.void_ratio_limit = ld.void_ratio_limit == "clamp"         ? VoidRatioLimit::clamp
                         : ld.void_ratio_limit == "extrapolate" ? VoidRatioLimit::extrapolate
                                                                : VoidRatioLimit::stop;
    p.validate();  // names ν₀ and its range if the imperfection leaves it
    mats.push_back(std::make_unique<MicromechanicalMaterial>(p));
  };
  add_material(0.0);
  if (sp.imperfection == "weak_zone") {
    add_material(sp.weak_dnu0);
    const double cx = sp.weak_x * D, cy = sp.weak_y * D, r = sp.weak_radius * D;
    material_of = [=](double x, double y) { return std::hypot(x - cx, y - cy) <= r ? 1 : 0; };
    notes.push_back("imperfection: nu0 + " + num(sp.weak_dnu0) + " in the cells whose centre is within " +
                    num(sp.weak_radius) + " diameters of (" + num(sp.weak_x) + ", " + num(sp.weak_y) + ") diameters");
  } else if (sp.imperfection == "random") {
    for (int k = 1; k <= sp.random_levels; ++k) add_material(sp.weak_dnu0 * k / sp.random_levels);
    const int nx = std::max(1, static_cast<int>(std::lround(sp.W / sp.h)));
    const int ny = std::max(1, static_cast<int>(std::lround(sp.H / sp.h)));
    auto field = std::make_shared<std::vector<int>>(static_cast<size_t>(nx * ny));
    std::mt19937 rng(static_cast<unsigned>(sp.seed));
    std::uniform_int_distribution<int> pick(0, sp.random_levels);
    for (auto& v : *field) v = pick(rng);  // the same on every rank (same seed, same order)
    const double hx = Wm / nx, hy = Hm / ny;
    material_of = [=](double x, double y) {
      const int i = std::clamp(static_cast<int>(x / hx), 0, nx - 1), j = std::clamp(static_cast<int>(y / hy), 0, ny - 1);
      return (*field)[static_cast<size_t>(j * nx + i)];
    };
    notes.push_back("imperfection: random nu0 + weak_dnu0 k/" + std::to_string(sp.random_levels) +
                    " per cell, k uniform in [0, levels], seed " + std::to_string(sp.seed));
  } else if (sp.imperfection == "eigenmode") {
    // ν₀ raised ∝ the mode's shear strain: an imperfection of the same kind (and amplitude key)
    // as the weak zone and the random field, the geometry unchanged; |γ_mode| does not depend on
    // the mode's sign.
    if (mode.empty()) throw std::logic_error("imperfection = \"eigenmode\" without a mode");
    for (int k = 1; k <= sp.random_levels; ++k) add_material(sp.weak_dnu0 * k / sp.random_levels);
    const int nx = std::max(1, static_cast<int>(std::lround(sp.W / sp.h)));
    const int ny = std::max(1, static_cast<int>(std::lround(sp.H / sp.h)));
    const double hx = Wm / nx, hy = Hm / ny;
    double top = 0;
    for (const ModeCell& c : mode) top = std::max(top, mode_shear(c));
    if (!(top > 0)) throw std::runtime_error("imperfection = \"eigenmode\": the mode has no shear strain");
    auto field = std::make_shared<std::vector<int>>(static_cast<size_t>(nx * ny), 0);
    for (const ModeCell& c : mode) {
      const int i = std::clamp(static_cast<int>(c.x / hx), 0, nx - 1), j = std::clamp(static_cast<int>(c.y / hy), 0, ny - 1);
      (*field)[static_cast<size_t>(j * nx + i)] = static_cast<int>(std::lround(sp.random_levels * mode_shear(c) / top));
    }
    material_of = [=](double x, double y) {
      const int i = std::clamp(static_cast<int>(x / hx), 0, nx - 1), j = std::clamp(static_cast<int>(y / hy), 0, ny - 1);
      return (*field)[static_cast<size_t>(j * nx + i)];
    };
    notes.push_back("imperfection: eigenmode, nu0 + weak_dnu0 k/" + std::to_string(sp.random_levels) +
                    " per cell, k = round(levels gamma_mode / max gamma_mode), the mode of the first pass (below)");
  } else {
    notes.push_back("imperfection: none (the specimen stays homogeneous)");
  }
}

// The boundary-value problem of FE.md §2: the mesh, the platens (top: u2 = −λH), the lateral dead
// load σ⁰ n, the materials and the solver settings.
void set_boundary_value_problem(const FeScene& sc, BiaxialSpecimen& out, std::function<int(double, double)> material_of) {
  const SpecimenSpec& sp = sc.specimen;
  const LoadingSpec& ld = sc.loading;
  const double D = out.D, Wm = sp.W * D, Hm = sp.H * D, s11 = out.sigma0;
  Problem& pb = out.problem;
  pb.mesh = {0.0, 0.0, Wm, Hm, std::max(1, static_cast<int>(std::lround(sp.W / sp.h))),
             std::max(1, static_cast<int>(std::lround(sp.H / sp.h)))};
  pb.u_degree = sp.u_degree;
  pb.omega_degree = sp.omega_degree;
  pb.dirichlet.push_back({Side::bottom, Component::u2, [](double, double, double) { return 0.0; }});
  pb.dirichlet.push_back({Side::top, Component::u2, [Hm](double, double, double lam) { return -lam * Hm; }});
  pb.fixes.push_back({0.0, 0.0, Component::u1});
  if (sp.platens == "rough") {
    pb.dirichlet.push_back({Side::bottom, Component::omega, [](double, double, double) { return 0.0; }});
    pb.dirichlet.push_back({Side::top, Component::omega, [](double, double, double) { return 0.0; }});
  }
  pb.tractions.push_back({Side::left, {-s11, 0.0, 0.0}});  // t = σ⁰ n, n = (−1, 0)
  pb.tractions.push_back({Side::right, {s11, 0.0, 0.0}});
  for (const auto& m : out.materials) pb.materials.push_back(m.get());
  pb.material_of = std::move(material_of);
  pb.solver = ld.solver == "gmres_amg" ? LinearSolver::gmres_amg
              : ld.solver == "gamg"    ? LinearSolver::gamg
                                       : LinearSolver::mumps;
  pb.newton_rtol = ld.newton_rtol;
  pb.newton_max = ld.newton_max;
  pb.arc_weight = {1.0 / D, 1.0 / D, 1.0};  // u in diameters, ω in radians
}

// The choices of a specimen as summary.json lists them (after the imperfection's note).
void add_choice_notes(const FeScene& sc, BiaxialSpecimen& out) {
  const SpecimenSpec& sp = sc.specimen;
  const LoadingSpec& ld = sc.loading;
  const Problem& pb = out.problem;
  std::vector<std::string>& notes = out.notes;
  notes.push_back("elements: FE_Q(" + std::to_string(sp.u_degree) + ")^2 for u, FE_Q(" +
                  std::to_string(sp.omega_degree) + ") for omega, " + std::to_string(pb.mesh.nx) + " x " +
                  std::to_string(pb.mesh.ny) + " cells, Gauss " + std::to_string(sp.u_degree + 1) + "^2");
  notes.push_back("bottom platen: u2 = 0; top platen: u2 = -Delta (Delta prescribed, or found by the arc-length "
                  "constraint: control below); u1 = 0 at the bottom-left corner only (smooth platens)");
  notes.push_back("lateral sides: dead load t = sigma0 n (sigma11 = sigma0 = " + num(out.sigma0) + " N/m held), no shear");
  notes.push_back(sp.platens == "rough" ? "rotation: omega = 0 on both platens (rough), m = 0 on the sides"
                                        : "rotation: free, m = 0 on every side");
  notes.push_back("void ratio outside (3.23): " + ld.void_ratio_limit +
                  (ld.void_ratio_limit == "stop" ? " (a point there fails its Newton step)" : " (N past / at 6 on the dense side)"));
  notes.push_back(
      ld.control == "displacement"
          ? std::string("control: displacement (Delta prescribed; the run stops when a step fails after its halvings)")
          : std::string("control: ") + ld.control +
                " (arc length, Crisfield's cylindrical constraint on the step's increment of (u1/D, u2/D, omega) over "
                "every dof, Delta the unknown load parameter, bordered Newton system with dR/dDelta exact, secant "
                "predictor; " +
                (ld.control == "auto" ? "entered when a Delta step fails after its halvings" : "from step 2") +
                "; the arc length starts at the last converged increment's norm times 2^-max_cuts (auto) or at the "
                "first step's norm (arc_length), is halved on non-convergence and doubled after a converged step up to "
                "2^max_cuts times that norm (auto) or that norm scaled to a full strain_step (arc_length))");
  notes.push_back("formulation: small strain, no initial-stress terms (the spin = \"none\" reading of the analysis)");
  notes.push_back(std::string("linear solver: ") +
                  (pb.solver == LinearSolver::mumps       ? "MUMPS (direct, non-symmetric)"
                   : pb.solver == LinearSolver::gmres_amg ? "GMRES + BoomerAMG"
                                                          : "GMRES + GAMG with the rigid modes (u1, u2 translations; "
                                                            "u = theta (-y, x), omega = theta) as near-null space"));
}

}  // namespace

BiaxialSpecimen biaxial_specimen(const FeScene& sc, const std::vector<ModeCell>& mode) {
  BiaxialSpecimen out;
  out.D = 2.0 * sc.base.model.R;
  std::function<int(double, double)> material_of;
  add_imperfection(sc, out, material_of, mode);
  // σ⁰: the model's stress at q = 0 (isotropic; FE.md §2).
  const double q[6] = {0, 0, 0, 0, 0, 0};
  double s[6];
  if (out.materials[0]->evaluate(q, s, nullptr, nullptr) != Status::ok)
    throw std::runtime_error("the model cannot be evaluated at q = 0");
  out.sigma0 = s[0];
  set_boundary_value_problem(sc, out, std::move(material_of));
  add_choice_notes(sc, out);
  return out;
}

namespace {


// The biaxial test as a load-stepping program (deal.II step-44 style): the specimen and its
// solver set up, one load step at a time (a converged step, or a cut of the step size), the
// outputs of each step, and the summary at the end.
class BiaxialTest {
 public:
  using OnStep = std::function<void(const StepRecord&, const CosseratFE&)>;
  // mode: the eigenmode imperfection's (biaxial_specimen); stop_at_crossing: the first pass of it.
  BiaxialTest(const FeScene& sc, const std::string& out_dir, MPI_Comm comm, bool progress, const OnStep& on_step,
              const CheckpointPlan& plan, const std::vector<ModeCell>& mode = {}, bool stop_at_crossing = false);
  BiaxialRun run();

 private:
  bool load_step();                         // one attempt; false when the run stops
  bool cut_step(const NewtonReport& rep);   // a failed attempt: halve, switch to arc length, or stop
  StepRecord record_step(const NewtonReport& rep, std::vector<CellData>& now);
  bool finish_step(const StepRecord& r, const std::vector<CellData>& now);  // false: the last step
  void advance_path(double target);
  Validity cell_validity(const std::vector<CellData>& cells) const;
  void write_fields(int step, const std::vector<CellData>& now, const std::vector<CellData>& before);
  void write_step_outputs(int step, const std::vector<CellData>& now, const std::vector<CellData>& before);
  void append_curve_row(const StepRecord& r);
  void write_load_curve();
  void restore(const RunCheckpoint& c);
  void save_checkpoint();
  void eigen_step(int step, double strain, double gamma);
  void write_eigenmode(int step);

  const Clock::time_point t_start_ = Clock::now();
  const FeScene& sc_;
  const SpecimenSpec& sp_;
  const LoadingSpec& ld_;
  const std::string out_dir_;
  MPI_Comm comm_;
  const bool progress_, root_, write_;
  const OnStep& on_step_;
  const CheckpointPlan plan_;
  const bool stop_at_crossing_;
  const BiaxialSpecimen spec_;  // before fe_: the problem refers to its materials
  std::unique_ptr<CosseratFE> fe_;
  double t_before_ = 0;  // a restarted run: the wall time before its checkpoint
  BiaxialRun run_;
  LoadPath path_;
  std::ostringstream curve_;
  ValidityExtremes validity_;
  std::vector<CellData> prev_, before_;  // the cells at the last two converged steps
  std::ostringstream eigen_csv_;          // eigenvalues.csv ([output] eigenvalues > 0)
  double eigen_prev_re_ = 0, eigen_prev_strain_ = 0, eigen_prev_gamma_ = 0;  // the last step's lowest real part
};

BiaxialTest::BiaxialTest(const FeScene& sc, const std::string& out_dir, MPI_Comm comm, bool progress, const OnStep& on_step,
                         const CheckpointPlan& plan, const std::vector<ModeCell>& mode, bool stop_at_crossing)
    : sc_(sc), sp_(sc.specimen), ld_(sc.loading), out_dir_(out_dir), comm_(comm), progress_(progress),
      root_(rank_of(comm) == 0), write_(!out_dir.empty()), on_step_(on_step), plan_(plan),
      stop_at_crossing_(stop_at_crossing), spec_(biaxial_specimen(sc, mode)),
      fe_(plan.restart ? std::make_unique<CosseratFE>(spec_.problem, comm, (plan.restart->dir / "mesh").string(),
                                                      plan.restart->fe)
                       : std::make_unique<CosseratFE>(spec_.problem, comm)),
      validity_(sc.output.overlap_warning) {
  MPI_Comm_size(comm, &run_.ranks);
  run_.D = spec_.D;
  run_.sigma0 = spec_.sigma0;
  run_.notes = spec_.notes;
  run_.dofs = fe_->n_dofs();
  run_.cells = fe_->n_cells();
  run_.t_setup = since(t_start_);
  if (root_ && progress_)
    std::cerr << "shearband-fe: " << run_.cells << " cells, " << run_.dofs << " unknowns, " << run_.ranks
              << " rank(s), sigma0 = " << run_.sigma0 << " N/m\n";
  curve_ << "step,strain,delta_m,force_N,mean_sigma22_N_per_m,gamma_mean,omega_max,newton,cuts,residual,"
            "localisation,band_inclination_deg,band_thickness_diameters,control,arc_length,overlap_over_R,"
            "coordination_number,contact_fraction,sliding_fraction,nu_to_min,nu_to_max\n";
  if (plan.restart) {
    // The eigenvalues' crossing is found between consecutive steps, which a checkpoint does not keep.
    if (sc.output.eigenvalues > 0)
      throw std::invalid_argument("[output] eigenvalues = " + std::to_string(sc.output.eigenvalues) +
                                  " cannot continue a run from a checkpoint (--restart): allowed 0 there");
    restore(*plan.restart);
    return;
  }
  prev_ = gather(fe_->cell_data(), comm);
  before_ = prev_;
  write_fields(0, prev_, prev_);
  path_.ds = ld_.strain_step;
  if (sc.output.eigenvalues > 0) {
    run_.eigen.count = sc.output.eigenvalues;
    const double q[6] = {0, 0, 0, 0, 0, 0};
    double s[6], J[36];
    if (spec_.materials[0]->evaluate(q, s, J, nullptr) != Status::ok || !(J[0] > 0))
      throw std::runtime_error("the model's tangent at q = 0 is not positive: no scale for the eigenvalues");
    run_.eigen.modulus = J[0];
    eigen_csv_ << "step,strain,gamma_mean,index,re,im,relative_error\n";
    eigen_step(0, 0.0, 0.0);
  }
}

// The eigenvalues of the tangent at this converged step (FE.md §5): their rows, the lowest real
// part, the crossing (the first step where it is negative after a positive one) and its mode.
void BiaxialTest::eigen_step(int step, double strain, double gamma) {
  EigenSummary& e = run_.eigen;
  const TangentEigen te = fe_->tangent_eigenvalues(e.count);
  if (!te.message.empty()) {
    ++e.failures;
    if (root_ && progress_) std::cerr << "  step " << step << ": eigenvalues: " << te.message << "\n";
  }
  double low = std::numeric_limits<double>::quiet_NaN();
  bool real_negative = false;
  for (size_t i = 0; i < te.values.size(); ++i) {
    const std::complex<double> v = te.values[i] / e.modulus;
    if (!(v.real() >= low)) low = v.real();  // NaN at first
    // real: SLEPc returns a real eigenvalue with imaginary part exactly 0 (real arithmetic)
    if (v.imag() == 0.0 && v.real() < 0) real_negative = true;
    eigen_csv_ << step << "," << num(strain) << "," << num(gamma) << "," << i << "," << num(v.real()) << ","
               << num(v.imag()) << "," << num(te.errors[i]) << "\n";
  }
  if (step == 0) e.first_re = low;
  e.last_re = low;
  if (!e.crossed && step > 0 && eigen_prev_re_ > 0 && low < 0) {
    e.crossed = true;
    e.step = step;
    const double t = eigen_prev_re_ / (eigen_prev_re_ - low);
    e.strain = eigen_prev_strain_ + t * (strain - eigen_prev_strain_);
    e.gamma = eigen_prev_gamma_ + t * (gamma - eigen_prev_gamma_);
    write_eigenmode(step);
  }
  if (e.real_step < 0 && step > 0 && real_negative) {
    e.real_step = step;
    e.real_strain_before = eigen_prev_strain_, e.real_strain = strain;
    e.real_gamma_before = eigen_prev_gamma_, e.real_gamma = gamma;
  }
  eigen_prev_re_ = low, eigen_prev_strain_ = strain, eigen_prev_gamma_ = gamma;
  if (root_ && progress_ && std::isfinite(low))
    std::fprintf(stderr, "  step %d: lowest Re(lambda)/E = %.6g%s\n", step, low, e.step == step ? " (crossed zero)" : "");
}

void BiaxialTest::write_eigenmode(int step) {
  run_.mode = gather_modes(fe_->mode_cells(), comm_);
  run_.eigen.mode_step = step;
  if (!write_) return;
  if (root_) write_file_atomic(std::filesystem::path(out_dir_) / "eigenmode.csv", eigenmode_csv(run_.mode, run_.D));
}

// A restarted run: the path, the run so far (its load curve's rows written again from the step
// records, the validity extremes added again in order) and the cells of the last two steps.
void BiaxialTest::restore(const RunCheckpoint& c) {
  const BiaxialRun here = run_;
  run_ = c.run;
  run_.ranks = here.ranks, run_.D = here.D, run_.sigma0 = here.sigma0, run_.notes = here.notes;
  run_.dofs = here.dofs, run_.cells = here.cells, run_.t_setup = here.t_setup;
  t_before_ = c.run.t_total;
  // The checkpoint stores the numbers; what they measure follows from the scene's law.
  const OverlapMeasure measure = overlap_measure(sc_.base.model);
  for (StepRecord& r : run_.steps) {
    r.validity.overlap_measure = measure;
    validity_.add(r.validity, r.gamma_mean);
    append_curve_row(r);
  }
  path_ = c.path;
  prev_ = c.prev;
  before_ = c.before;
  if (root_ && progress_)
    std::cerr << "shearband-fe: restarted from " << c.dir.string() << " (saved on " << c.ranks << " rank(s)) after step "
              << path_.step << ", strain " << path_.strain << "\n";
}

// A checkpoint after this step (checkpoint.hpp): the mesh and solutions by every rank into
// checkpoint.new, then rank 0's files and the swap into place.
void BiaxialTest::save_checkpoint() {
  const auto t0 = Clock::now();
  namespace fs = std::filesystem;
  const fs::path fresh = fs::path(out_dir_) / "checkpoint.new";
  if (root_) {
    fs::remove_all(fresh);
    fs::create_directories(fresh);
  }
  MPI_Barrier(comm_);
  RunCheckpoint c;
  c.fe = fe_->save((fresh / "mesh").string());
  MPI_Barrier(comm_);
  if (root_) {
    c.scene = fe_to_toml(sc_);
    c.path = path_;
    c.run = run_;
    c.run.t_total = since(t_start_) + t_before_;
    c.prev = prev_;
    c.before = before_;
    c.ranks = run_.ranks;
    write_checkpoint_files(fresh, c);
    commit_checkpoint(out_dir_, fresh);
  }
  MPI_Barrier(comm_);
  run_.t_output += since(t0);
}

BiaxialRun BiaxialTest::run() {
  run_.status = "strain_max";
  while ((path_.arc || path_.strain < ld_.strain_max * (1 - 1e-12)) && load_step()) {
    if (stop_at_crossing_ && run_.eigen.crossed) {
      run_.status = "eigen_crossing";
      break;
    }
  }
  // A run stopped by the step cuts: the last converged state's fields too (prev and before hold it).
  if (!run_.steps.empty() && (run_.field_steps.empty() || run_.field_steps.back() != path_.step))
    write_step_outputs(path_.step, prev_, before_);
  if (!run_.steps.empty() && run_.band.cells == 0) run_.band = run_.steps.back().increment;
  run_.t_total = since(t_start_) + t_before_;
  run_.validity = validity_;
  if (root_ && validity_.warned()) std::cerr << "shearband-fe: warning: " << overlap_warning_text(validity_, "") << "\n";
  if (run_.eigen.count > 0 && !run_.eigen.crossed && !run_.steps.empty()) write_eigenmode(path_.step);
  if (write_ && root_) write_load_curve();
  if (write_ && run_.eigen.count > 0) {
    if (root_) write_file_atomic(std::filesystem::path(out_dir_) / "eigenvalues.csv", eigen_csv_.str());
    run_.files.insert(run_.files.end(), {"eigenvalues.csv", "eigenmode.csv"});
  }
  return run_;
}

bool BiaxialTest::load_step() {
  LoadPath& p = path_;
  if (p.arc && p.arc_steps >= ld_.arc_steps_max) {
    run_.status = "arc_step_limit";
    return false;
  }
  const auto t0 = Clock::now();
  const NewtonReport rep = p.arc ? fe_->solve_arc_length(p.dl) : fe_->solve(std::min(p.strain + p.ds, ld_.strain_max));
  run_.t_assembly += rep.t_assembly;
  run_.t_material += rep.t_material;
  run_.t_solve += rep.t_solve;
  run_.newton_total += rep.iterations;
  run_.linear_total += rep.linear_iterations;
  if (rep.status != NewtonStatus::converged) return cut_step(rep);
  ++p.step;
  std::vector<CellData> now;
  StepRecord r = record_step(rep, now);
  if (run_.eigen.count > 0) eigen_step(p.step, r.strain, r.gamma_mean);
  r.seconds = since(t0);
  if (!run_.band_formed && r.increment.localisation >= kBandLocalisation) {
    run_.band_formed = true;
    run_.band_step = p.step;
    run_.band_strain = r.strain;
    run_.band_gamma = r.gamma_mean;
    p.after_band = 0;
    write_step_outputs(p.step, now, prev_);
  } else if (p.after_band >= 0) {
    ++p.after_band;
  }
  run_.steps.push_back(r);
  if (on_step_) on_step_(r, *fe_);
  append_curve_row(r);
  if (r.force > run_.force_peak) run_.force_peak = r.force, run_.strain_at_peak = r.strain;
  if (root_ && progress_)
    std::fprintf(stderr, "  step %d%s: strain %.5f  sigma22 %.5g N/m  Newton %d  |R| %.2e  localisation %.2f  %.2f s\n",
                 p.step, p.arc ? " [arc length]" : "", r.strain, r.mean_sigma22, r.newton, r.residual,
                 r.increment.localisation, r.seconds);
  return finish_step(r, now);
}

bool BiaxialTest::cut_step(const NewtonReport& rep) {
  LoadPath& p = path_;
  ++p.cuts;
  ++run_.cuts_total;
  if (root_ && progress_)
    std::cerr << "  step " << p.step + 1 << (p.arc ? " [arc length " + num(p.dl) + "]" : "") << ": strain " << rep.lambda
              << " " << newton_status_name(rep.status) << (rep.message.empty() ? "" : " (" + rep.message + ")")
              << ", halving the " << (p.arc ? "arc length" : "step") << "\n";
  if (p.cuts <= ld_.max_cuts) {
    if (p.arc) p.dl *= 0.5;
    else p.ds *= 0.5;
    return true;
  }
  if (!p.arc && ld_.control != "displacement" && p.step >= 1) {  // Δ control is exhausted here: arc length from the last increment
    p.arc = true;
    p.dl_max = std::ldexp(fe_->last_increment_norm(), ld_.max_cuts);
    p.dl = std::ldexp(fe_->last_increment_norm(), -ld_.max_cuts);
    p.cuts = 0;
    if (root_ && progress_) std::cerr << "  step " << p.step + 1 << ": switching to arc-length control, arc length " << p.dl << "\n";
    return true;
  }
  run_.status = std::string(p.arc ? "arc_length_cut_limit: " : "step_cut_limit: ") + newton_status_name(rep.status) +
                " at strain " + num(rep.lambda) + " after " + std::to_string(ld_.max_cuts) + " halvings" +
                (rep.message.empty() ? "" : " (" + rep.message + ")");
  return false;
}

// The record of a converged step: its load, the platen force and the measures of its cells (now).
// The reaction first: it assembles, and the warm starts it leaves are those cell_data starts from.
StepRecord BiaxialTest::record_step(const NewtonReport& rep, std::vector<CellData>& now) {
  const LoadPath& p = path_;
  const double Hm = sp_.H * run_.D, Wm = sp_.W * run_.D;
  StepRecord r;
  r.step = p.step;
  r.strain = rep.lambda;
  r.delta = rep.lambda * Hm;
  r.cuts = p.cuts;
  r.newton = rep.iterations;
  r.control = p.arc ? "arc_length" : "displacement";
  r.arc_length = p.arc ? p.dl : 0.0;
  r.fallbacks = rep.fallbacks;
  if (p.arc) {
    ++path_.arc_steps;
    if (run_.switch_step < 0) run_.switch_step = p.step;
  }
  r.residual = rep.residual;
  r.force = -fe_->reaction(Side::top, Component::u2);  // internal force at the top = −(platen load)
  r.mean_sigma22 = -r.force / Wm;
  now = gather(fe_->cell_data(), comm_);
  measure_step(r, now, prev_, run_.D, sp_.h);
  r.validity = cell_validity(now);
  validity_.add(r.validity, r.gamma_mean);
  return r;
}

// After a converged step: its outputs if it is the last one (strain_max, the steps after the band,
// or the arc length back at Δ ≤ 0) or a vtu_every step, then the path moves on.
bool BiaxialTest::finish_step(const StepRecord& r, const std::vector<CellData>& now) {
  const LoadPath& p = path_;
  const bool unloaded = p.arc && r.strain <= 0;
  const bool band_done = ld_.stop_after_band && p.after_band >= ld_.steps_after_band;
  const bool last = band_done || r.strain >= ld_.strain_max * (1 - 1e-12) || unloaded;
  if (unloaded) run_.status = "arc_length_unloaded";
  if (last) {
    if (band_done) run_.status = "band_formed";
    run_.band = r.increment;
  }
  if (last || (sc_.output.vtu_every > 0 && p.step % sc_.output.vtu_every == 0)) write_step_outputs(p.step, now, prev_);
  before_ = prev_;
  prev_ = now;
  if (last) return false;
  advance_path(r.strain);
  if (write_ && plan_.every > 0 && p.step % plan_.every == 0) save_checkpoint();
  return true;
}

// The next step's size: Δ and arc length grow back after a cut; "arc_length" control from the
// second step on (the first Δ step's increment gives the arc length).
void BiaxialTest::advance_path(double target) {
  LoadPath& p = path_;
  p.strain = target;
  p.ds = std::min(ld_.strain_step, 2 * p.ds);
  if (p.arc) p.dl = std::min(p.dl_max, 2 * p.dl);
  p.cuts = 0;
  if (!p.arc && ld_.control == "arc_length") {
    p.arc = true;
    p.dl = fe_->last_increment_norm();
    p.dl_max = p.dl * ld_.strain_step / target;  // the first step scaled to a full Δ step
  }
}

// The validity diagnostics of a step: the worst over the cells' mean states (validity.hpp).
Validity BiaxialTest::cell_validity(const std::vector<CellData>& cells) const {
  Validity w;
  for (size_t i = 0; i < cells.size(); ++i) {
    const auto* mm =
        dynamic_cast<const MicromechanicalMaterial*>(spec_.problem.materials[static_cast<size_t>(cells[i].material)]);
    if (!mm) continue;
    Validity v;
    try {
      v = validity_at(mm->model(), cells[i].q);
    } catch (const std::exception&) {  // ν outside (3.23): the overlap and ν still say where
      v = validity_at(mm->model().params(), cells[i].q, {}, cells[i].nu);
      v.contact_fraction = v.sliding_fraction = NAN;
    }
    w = i == 0 ? v : worst(w, v);
  }
  return w;
}

void BiaxialTest::write_fields(int step, const std::vector<CellData>& now, const std::vector<CellData>& before) {
  if (!write_) return;
  const auto t0 = Clock::now();
  char name[64];
  std::snprintf(name, sizeof name, "fields_%04d.csv", step);
  if (root_) write_file_atomic(std::filesystem::path(out_dir_) / name, fields_csv(now, before, run_.D));
  run_.files.push_back(name);
  run_.field_steps.push_back(step);
  run_.t_output += since(t0);
}

// fields_<step>.csv and solution_<step>.pvtu of a step.
void BiaxialTest::write_step_outputs(int step, const std::vector<CellData>& now, const std::vector<CellData>& before) {
  write_fields(step, now, before);
  if (!write_) return;
  const auto t0 = Clock::now();
  const std::vector<std::string> vtu = fe_->write_vtu(out_dir_, "solution", static_cast<unsigned>(step));
  run_.files.insert(run_.files.end(), vtu.begin(), vtu.end());
  run_.t_output += since(t0);
}

void BiaxialTest::append_curve_row(const StepRecord& r) {
  curve_ << r.step << "," << num(r.strain) << "," << num(r.delta) << "," << num(r.force) << "," << num(r.mean_sigma22)
         << "," << num(r.gamma_mean) << "," << num(r.omega_max) << "," << r.newton << "," << r.cuts << ","
         << num(r.residual) << "," << num(r.increment.localisation) << "," << num(r.increment.inclination_deg) << ","
         << num(r.increment.thickness) << "," << r.control << "," << num(r.arc_length) << ","
         << num(r.validity.overlap_over_R) << "," << num(r.validity.coordination_number) << ","
         << num(r.validity.contact_fraction) << "," << num(r.validity.sliding_fraction) << ","
         << num(r.validity.nu_to_min) << "," << num(r.validity.nu_to_max) << "\n";
}

void BiaxialTest::write_load_curve() {
  write_file_atomic(std::filesystem::path(out_dir_) / "load_displacement.csv", curve_.str());
  run_.files.push_back("load_displacement.csv");
}

}  // namespace

std::string fe_summary_json(const BiaxialRun& run, const FeScene& sc, const Json& plots,
                            const std::vector<std::string>& files) {
  const std::vector<int>& field_steps = run.field_steps;
  const SpecimenSpec& sp = sc.specimen;
  const LoadingSpec& ld = sc.loading;
  std::ostringstream j;
  const auto& b = run.band;
  j << "{\n  \"program\": \"shearband-fe\",\n  \"scene\": " << "\"scene.toml\",\n  \"status\": \"" << run.status << "\",\n";
  j << "  \"mesh\": {\"cells\": " << run.cells << ", \"unknowns\": " << run.dofs << ", \"ranks\": " << run.ranks
    << ", \"h_diameters\": " << num(sp.h) << "},\n";
  j << "  \"sigma0_N_per_m\": " << num(run.sigma0) << ",\n";
  j << "  \"band\": {\"formed\": " << (run.band_formed ? "true" : "false") << ", \"step\": " << run.band_step
    << ", \"strain\": " << num(run.band_strain) << ", \"gamma\": " << num(run.band_gamma)
    << ", \"inclination_deg\": " << num(b.inclination_deg) << ", \"inclination_folded_deg\": " << num(b.inclination_folded_deg)
    << ", \"thickness_diameters\": " << num(b.thickness) << ", \"length_diameters\": " << num(b.length)
    << ", \"localisation\": " << num(b.localisation) << ", \"cells\": " << b.cells
    << ", \"contrast\": " << num(b.contrast)
    << ", \"measured\": \"the last step's shear-strain increment: the straight line of largest mean excess over the "
       "median (Hough scan, inclination from X1; folded: min(theta, 180 - theta)), thickness the full width at half "
       "maximum across it\"},\n";
  int arc_count = 0, fallbacks = 0;
  for (const auto& r : run.steps) arc_count += r.control == "arc_length", fallbacks += r.fallbacks;
  j << "  \"control\": {\"mode\": \"" << ld.control << "\", \"first_arc_length_step\": " << run.switch_step
    << ", \"displacement_steps\": " << run.steps.size() - static_cast<size_t>(arc_count) << ", \"arc_length_steps\": " << arc_count
    << ", \"linearised_constraint_iterations\": " << fallbacks
    << ", \"force_peak_N\": " << num(run.force_peak) << ", \"strain_at_peak\": " << num(run.strain_at_peak)
    << ", \"last_force_N\": " << num(run.steps.empty() ? 0.0 : run.steps.back().force)
    << ", \"last_strain\": " << num(run.steps.empty() ? 0.0 : run.steps.back().strain) << "},\n";
  if (run.eigen.count > 0) {
    const EigenSummary& e = run.eigen;
    j << "  \"eigenvalues\": {\"count\": " << e.count << ", \"modulus_N_per_m\": " << num(e.modulus)
      << ", \"lowest_re_start\": " << num(e.first_re) << ", \"lowest_re_last\": " << num(e.last_re) << ", \"crossing\": ";
    if (e.crossed)
      j << "{\"step\": " << e.step << ", \"strain\": " << num(e.strain) << ", \"gamma\": " << num(e.gamma) << "}";
    else
      j << "\"none\"";
    j << ", \"real_crossing\": ";
    if (e.real_step >= 0)
      j << "{\"step\": " << e.real_step << ", \"strain\": [" << num(e.real_strain_before) << ", " << num(e.real_strain)
        << "], \"gamma\": [" << num(e.real_gamma_before) << ", " << num(e.real_gamma) << "]}";
    else
      j << "\"none\"";
    j << ", \"mode_step\": " << e.mode_step << ", \"failures\": " << e.failures
      << ", \"problem\": \"K x = lambda M x on the free dofs, K the tangent, M the lumped L2 metric of (u/D, omega); "
         "lambda / modulus (dsigma11/deps11 at q = 0); SLEPc Krylov-Schur, shift-and-invert at 0 on MUMPS; crossing: the "
         "lowest real part's first sign change, interpolated linearly in strain and mean gamma; real_crossing: the first "
         "step with a negative real eigenvalue (det K < 0 when one crossed), between the steps' strain and gamma\"},\n";
  }
  j << "  \"validity\": " << validity_json(run.validity).compact() << ",\n";
  j << "  \"steps\": " << run.steps.size() << ",\n  \"newton\": {\"iterations\": " << run.newton_total
    << ", \"cuts\": " << run.cuts_total << ", \"linear_iterations\": " << run.linear_total << "},\n";
  j << "  \"time_s\": {\"setup\": " << num(run.t_setup) << ", \"assembly\": " << num(run.t_assembly)
    << ", \"material\": " << num(run.t_material) << ", \"solve\": " << num(run.t_solve) << ", \"output\": " << num(run.t_output)
    << ", \"total\": " << num(run.t_total) << ", \"note\": \"assembly includes material (rank 0's share)\"},\n";
  j << "  \"field_steps\": [";
  for (size_t i = 0; i < field_steps.size(); ++i) j << (i ? ", " : "") << field_steps[i];
  j << "],\n  \"plots\": " << plots.compact() << ",\n  \"files\": [";
  for (size_t i = 0; i < files.size(); ++i) j << (i ? ", " : "") << Json::str(files[i]).compact();
  j << "],\n  \"choices\": [";
  for (size_t i = 0; i < run.notes.size(); ++i) {
    j << (i ? ",\n    " : "\n    ") << "\"";
    for (char c : run.notes[i]) j << (c == '"' ? std::string("\\\"") : std::string(1, c));
    j << "\"";
  }
  j << "\n  ]\n}\n";
  return j.str();
}

BiaxialRun run_biaxial(const FeScene& sc, const std::string& out_dir, MPI_Comm comm, bool progress,
                       const std::function<void(const StepRecord&, const CosseratFE&)>& on_step,
                       const CheckpointPlan& plan) {
  if (sc.specimen.imperfection != "eigenmode") return BiaxialTest(sc, out_dir, comm, progress, on_step, plan).run();
  FeScene first = sc;
  first.specimen.imperfection = "none";
  first.output.eigenvalues = std::max(6, sc.output.eigenvalues);  // as the runs of verification/FE.md
  first.loading.stop_after_band = false;
  if (rank_of(comm) == 0 && progress) std::cerr << "shearband-fe: eigenmode imperfection: the first pass, no imperfection\n";
  const BiaxialRun pass = BiaxialTest(first, "", comm, progress, {}, {}, {}, true).run();
  if (pass.mode.empty()) throw std::runtime_error("imperfection = \"eigenmode\": the first pass found no mode (" + pass.status + ")");
  BiaxialRun run = BiaxialTest(sc, out_dir, comm, progress, on_step, plan, pass.mode).run();
  const EigenSummary& e = pass.eigen;
  run.notes.push_back("eigenmode of the first pass (imperfection none, " + std::to_string(first.output.eigenvalues) +
                      " eigenvalues): " +
                      (e.crossed ? "the crossing at step " + std::to_string(e.step) + " (strain " + num(e.strain) +
                                       ", mean gamma " + num(e.gamma) + ")"
                                 : "no crossing, the last step " + std::to_string(e.mode_step) + " (" + pass.status + ")"));
  return run;
}

}  // namespace gt::fe
