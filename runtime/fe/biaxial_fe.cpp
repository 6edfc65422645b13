// run_biaxial (biaxial_fe.hpp): FE.md §2 and the outputs of §5.
#include "runtime/fe/biaxial_fe.hpp"

#include "runtime/io/atomic_file.hpp"  // every result file: rank 0 only
#include "runtime/scene/validity_json.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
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

// Gathers every rank's cells on rank 0 (x, y, 6 q, 6 s, ω, ν, material).
std::vector<CellData> gather(const std::vector<CellData>& mine, MPI_Comm comm) {
  constexpr int K = 17;
  std::vector<double> flat;
  for (const auto& c : mine) {
    flat.insert(flat.end(), {c.x, c.y});
    flat.insert(flat.end(), c.q.begin(), c.q.end());
    flat.insert(flat.end(), c.s.begin(), c.s.end());
    flat.insert(flat.end(), {c.omega, c.nu, static_cast<double>(c.material)});
  }
  int n = static_cast<int>(flat.size()), size = 1;
  MPI_Comm_size(comm, &size);
  std::vector<int> counts(static_cast<size_t>(size)), displs(static_cast<size_t>(size));
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  int total = 0;
  for (int r = 0; r < size; ++r) displs[static_cast<size_t>(r)] = total, total += counts[static_cast<size_t>(r)];
  std::vector<double> all(static_cast<size_t>(total));
  MPI_Allgatherv(flat.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, comm);
  std::vector<CellData> out(static_cast<size_t>(total / K));
  for (size_t i = 0; i < out.size(); ++i) {
    const double* p = &all[i * K];
    CellData& c = out[i];
    c.x = p[0], c.y = p[1];
    std::copy(p + 2, p + 8, c.q.begin());
    std::copy(p + 8, p + 14, c.s.begin());
    c.omega = p[14], c.nu = p[15], c.material = static_cast<int>(p[16]);
  }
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

// summary.json of a run (FE.md §5); validity: the worst diagnostics over the steps; field_steps:
// the steps whose fields were written.
std::string summary_json(const BiaxialRun& run, const FeScene& sc, const ValidityExtremes& validity,
                         const std::vector<int>& field_steps) {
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
  j << "  \"validity\": " << validity_json(validity).compact() << ",\n";
  j << "  \"steps\": " << run.steps.size() << ",\n  \"newton\": {\"iterations\": " << run.newton_total
    << ", \"cuts\": " << run.cuts_total << ", \"linear_iterations\": " << run.linear_total << "},\n";
  j << "  \"time_s\": {\"setup\": " << num(run.t_setup) << ", \"assembly\": " << num(run.t_assembly)
    << ", \"material\": " << num(run.t_material) << ", \"solve\": " << num(run.t_solve) << ", \"output\": " << num(run.t_output)
    << ", \"total\": " << num(run.t_total) << ", \"note\": \"assembly includes material (rank 0's share)\"},\n";
  j << "  \"field_steps\": [";
  for (size_t i = 0; i < field_steps.size(); ++i) j << (i ? ", " : "") << field_steps[i];
  j << "],\n  \"choices\": [";
  for (size_t i = 0; i < run.notes.size(); ++i) {
    j << (i ? ",\n    " : "\n    ") << "\"";
    for (char c : run.notes[i]) j << (c == '"' ? std::string("\\\"") : std::string(1, c));
    j << "\"";
  }
  j << "\n  ]\n}\n";
  return j.str();
}

}  // namespace

BiaxialSpecimen biaxial_specimen(const FeScene& sc) {
  BiaxialSpecimen out;
  const SpecimenSpec& sp = sc.specimen;
  const LoadingSpec& ld = sc.loading;
  const ModelParams& p0 = sc.base.model;
  out.D = 2.0 * p0.R;
  const double D = out.D, Wm = sp.W * D, Hm = sp.H * D;
  auto& mats = out.materials;
  std::vector<std::string>& notes = out.notes;
  // Materials: the base ν₀, and the imperfection's raised ν₀ (one material per distinct value).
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
  std::function<int(double, double)> material_of;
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
  } else {
    notes.push_back("imperfection: none (the specimen stays homogeneous)");
  }

  // σ⁰: the model's stress at q = 0 (isotropic; FE.md §2).
  {
    const double q[6] = {0, 0, 0, 0, 0, 0};
    double s[6];
    if (mats[0]->evaluate(q, s, nullptr, nullptr) != Status::ok)
      throw std::runtime_error("the model cannot be evaluated at q = 0");
    out.sigma0 = s[0];
  }
  const double s11 = out.sigma0;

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
  for (const auto& m : mats) pb.materials.push_back(m.get());
  pb.material_of = material_of;
  pb.solver = ld.solver == "gmres_amg" ? LinearSolver::gmres_amg : LinearSolver::mumps;
  pb.newton_rtol = ld.newton_rtol;
  pb.newton_max = ld.newton_max;
  pb.arc_weight = {1.0 / D, 1.0 / D, 1.0};  // u in diameters, ω in radians
  notes.push_back("elements: FE_Q(" + std::to_string(sp.u_degree) + ")^2 for u, FE_Q(" +
                  std::to_string(sp.omega_degree) + ") for omega, " + std::to_string(pb.mesh.nx) + " x " +
                  std::to_string(pb.mesh.ny) + " cells, Gauss " + std::to_string(sp.u_degree + 1) + "^2");
  notes.push_back("bottom platen: u2 = 0; top platen: u2 = -Delta (Delta prescribed, or found by the arc-length "
                  "constraint: control below); u1 = 0 at the bottom-left corner only (smooth platens)");
  notes.push_back("lateral sides: dead load t = sigma0 n (sigma11 = sigma0 = " + num(s11) + " N/m held), no shear");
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
  notes.push_back(std::string("linear solver: ") + (pb.solver == LinearSolver::mumps ? "MUMPS (direct, non-symmetric)"
                                                                                   : "GMRES + BoomerAMG"));

  return out;
}

BiaxialRun run_biaxial(const FeScene& sc, const std::string& out_dir, MPI_Comm comm, bool progress,
                       const std::function<void(const StepRecord&, const CosseratFE&)>& on_step) {
  const auto t_start = Clock::now();
  BiaxialRun run;
  MPI_Comm_size(comm, &run.ranks);
  const bool root = rank_of(comm) == 0;
  const SpecimenSpec& sp = sc.specimen;
  const LoadingSpec& ld = sc.loading;
  const BiaxialSpecimen spec = biaxial_specimen(sc);
  run.D = spec.D;
  run.sigma0 = spec.sigma0;
  run.notes = spec.notes;
  const double D = run.D, Wm = sp.W * D, Hm = sp.H * D, s11 = run.sigma0;
  const Problem& pb = spec.problem;

  CosseratFE fe(pb, comm);
  run.dofs = fe.n_dofs();
  run.cells = fe.n_cells();
  run.t_setup = since(t_start);
  if (root && progress)
    std::cerr << "shearband-fe: " << run.cells << " cells, " << run.dofs << " unknowns, " << run.ranks << " rank(s), sigma0 = "
              << s11 << " N/m\n";

  const bool write = !out_dir.empty();
  std::ostringstream curve;
  curve << "step,strain,delta_m,force_N,mean_sigma22_N_per_m,gamma_mean,omega_max,newton,cuts,residual,"
           "localisation,band_inclination_deg,band_thickness_diameters,control,arc_length,overlap_over_R,"
           "coordination_number,contact_fraction,sliding_fraction,nu_to_min,nu_to_max\n";
  // The validity diagnostics of a step: the worst over the cells' mean states (validity.hpp).
  ValidityExtremes validity(sc.output.overlap_warning);
  auto cell_validity = [&](const std::vector<CellData>& cells) {
    Validity w;
    for (size_t i = 0; i < cells.size(); ++i) {
      const auto* mm = dynamic_cast<const MicromechanicalMaterial*>(pb.materials[static_cast<size_t>(cells[i].material)]);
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
  };
  std::vector<CellData> prev = gather(fe.cell_data(), comm), before = prev;
  std::vector<int> field_steps;
  auto write_fields = [&](int step, const std::vector<CellData>& now, const std::vector<CellData>& before) {
    if (!write) return;
    const auto t0 = Clock::now();
    if (root) {
      char name[64];
      std::snprintf(name, sizeof name, "fields_%04d.csv", step);
      write_file_atomic(std::filesystem::path(out_dir) / name, fields_csv(now, before, D));
    }
    field_steps.push_back(step);
    run.t_output += since(t0);
  };
  auto write_vtu = [&](int step) {
    if (!write) return;
    const auto t0 = Clock::now();
    fe.write_vtu(out_dir, "solution", static_cast<unsigned>(step));
    run.t_output += since(t0);
  };
  write_fields(0, prev, prev);

  double strain = 0, ds = ld.strain_step;
  int step = 0, cuts = 0, after_band = -1;
  // Arc length: active or not, its length and its ceiling. auto: the last converged increment's
  // norm scaled as the Δ attempts were, 2^-max_cuts (the smallest Δ step that failed, relative
  // to it), growing to at most 2^max_cuts times it; arc_length: the first step's norm, growing to
  // at most that norm scaled to a full Δ step.
  const bool may_arc = ld.control != "displacement";
  bool arc = false;
  double dl = 0, dl_max = 0;
  int arc_steps = 0;
  run.status = "strain_max";
  while (arc || strain < ld.strain_max * (1 - 1e-12)) {
    if (arc && arc_steps >= ld.arc_steps_max) {
      run.status = "arc_step_limit";
      break;
    }
    const auto t0 = Clock::now();
    const double target_asked = std::min(strain + ds, ld.strain_max);
    const NewtonReport rep = arc ? fe.solve_arc_length(dl) : fe.solve(target_asked);
    const double target = rep.lambda;
    run.t_assembly += rep.t_assembly;
    run.t_material += rep.t_material;
    run.t_solve += rep.t_solve;
    run.newton_total += rep.iterations;
    run.linear_total += rep.linear_iterations;
    if (rep.status != NewtonStatus::converged) {
      ++cuts;
      ++run.cuts_total;
      if (root && progress)
        std::cerr << "  step " << step + 1 << (arc ? " [arc length " + num(dl) + "]" : "") << ": strain " << target << " "
                  << newton_status_name(rep.status) << (rep.message.empty() ? "" : " (" + rep.message + ")")
                  << ", halving the " << (arc ? "arc length" : "step") << "\n";
      if (cuts > ld.max_cuts) {
        if (!arc && may_arc && step >= 1) {  // Δ control is exhausted here: arc length from the last increment
          arc = true;
          dl_max = std::ldexp(fe.last_increment_norm(), ld.max_cuts);
          dl = std::ldexp(fe.last_increment_norm(), -ld.max_cuts);
          cuts = 0;
          if (root && progress)
            std::cerr << "  step " << step + 1 << ": switching to arc-length control, arc length " << dl << "\n";
          continue;
        }
        run.status = std::string(arc ? "arc_length_cut_limit: " : "step_cut_limit: ") + newton_status_name(rep.status) +
                     " at strain " + num(target) + " after " + std::to_string(ld.max_cuts) + " halvings" +
                     (rep.message.empty() ? "" : " (" + rep.message + ")");
        break;
      }
      if (arc) dl *= 0.5;
      else ds *= 0.5;
      continue;
    }
    ++step;
    StepRecord r;
    r.step = step;
    r.strain = target;
    r.delta = target * Hm;
    r.cuts = cuts;
    r.newton = rep.iterations;
    r.control = arc ? "arc_length" : "displacement";
    r.arc_length = arc ? dl : 0.0;
    r.fallbacks = rep.fallbacks;
    if (arc) {
      ++arc_steps;
      if (run.switch_step < 0) run.switch_step = step;
    }
    r.residual = rep.residual;
    r.force = fe.reaction(Side::top, Component::u2);  // internal force at the top = −(platen load)
    r.force = -r.force;
    r.mean_sigma22 = -r.force / Wm;
    const std::vector<CellData> now = gather(fe.cell_data(), comm);
    measure_step(r, now, prev, D, sp.h);
    r.validity = cell_validity(now);
    validity.add(r.validity, r.gamma_mean);
    r.seconds = since(t0);
    if (!run.band_formed && r.increment.localisation >= kBandLocalisation) {
      run.band_formed = true;
      run.band_step = step;
      run.band_strain = target;
      run.band_gamma = r.gamma_mean;
      after_band = 0;
      write_fields(step, now, prev);
      write_vtu(step);
    } else if (after_band >= 0) {
      ++after_band;
    }
    run.steps.push_back(r);
    if (on_step) on_step(r, fe);
    curve << step << "," << num(r.strain) << "," << num(r.delta) << "," << num(r.force) << "," << num(r.mean_sigma22) << ","
          << num(r.gamma_mean) << "," << num(r.omega_max) << "," << r.newton << "," << r.cuts << "," << num(r.residual) << ","
          << num(r.increment.localisation) << "," << num(r.increment.inclination_deg) << ","
          << num(r.increment.thickness) << "," << r.control << "," << num(r.arc_length) << "," << num(r.validity.overlap_over_R)
          << "," << num(r.validity.coordination_number) << "," << num(r.validity.contact_fraction) << ","
          << num(r.validity.sliding_fraction) << "," << num(r.validity.nu_to_min) << "," << num(r.validity.nu_to_max) << "\n";
    if (r.force > run.force_peak) run.force_peak = r.force, run.strain_at_peak = r.strain;
    if (root && progress)
      std::fprintf(stderr, "  step %d%s: strain %.5f  sigma22 %.5g N/m  Newton %d  |R| %.2e  localisation %.2f  %.2f s\n",
                   step, arc ? " [arc length]" : "", target, r.mean_sigma22, r.newton, r.residual, r.increment.localisation,
                   r.seconds);
    const bool unloaded = arc && target <= 0;
    const bool last = (ld.stop_after_band && after_band >= ld.steps_after_band) || target >= ld.strain_max * (1 - 1e-12) || unloaded;
    if (unloaded) run.status = "arc_length_unloaded";
    if (last) {
      if (after_band >= ld.steps_after_band && ld.stop_after_band) run.status = "band_formed";
      run.band = r.increment;
      write_fields(step, now, prev);
      write_vtu(step);
      before = prev;
      prev = now;
      break;
    }
    if (sc.output.vtu_every > 0 && step % sc.output.vtu_every == 0) {
      write_fields(step, now, prev);
      write_vtu(step);
    }
    before = prev;
    prev = now;
    strain = target;
    ds = std::min(ld.strain_step, 2 * ds);  // grows back after a cut
    if (arc) dl = std::min(dl_max, 2 * dl);
    cuts = 0;
    // "arc_length": from the second step on (the first Δ step's increment gives the arc length).
    if (!arc && ld.control == "arc_length") {
      arc = true;
      dl = fe.last_increment_norm();
      dl_max = dl * ld.strain_step / target;  // the first step scaled to a full Δ step
    }
  }
  // A run stopped by the step cuts: the last converged state's fields too (prev and before hold it).
  if (!run.steps.empty() && (field_steps.empty() || field_steps.back() != step)) {
    write_fields(step, prev, before);
    write_vtu(step);
  }
  if (!run.steps.empty() && run.band.cells == 0) run.band = run.steps.back().increment;
  run.t_total = since(t_start);
  run.validity = validity;
  if (root && validity.warned()) std::cerr << "shearband-fe: warning: " << overlap_warning_text(validity, "") << "\n";

  if (write && root) {
    namespace fs = std::filesystem;
    write_file_atomic(fs::path(out_dir) / "load_displacement.csv", curve.str());
    write_file_atomic(fs::path(out_dir) / "summary.json", summary_json(run, sc, validity, field_steps));
  }
  return run;
}

}  // namespace gt::fe
