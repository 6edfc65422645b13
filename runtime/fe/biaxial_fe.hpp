// The biaxial test of FE.md §2 on the Cosserat finite elements: the specimen of an FeScene, its
// materials (one MicromechanicalMaterial per distinct ν₀), the boundary conditions, the load
// stepping with step cutting, the band measured from the field, and the outputs of FE.md §5.
#pragma once
#include <mpi.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "runtime/analysis/validity.hpp"
#include "runtime/fe/band_measure.hpp"
#include "runtime/fe/cosserat_fe.hpp"
#include "runtime/fe/fe_scene.hpp"
#include "runtime/io/json.hpp"

namespace gt::fe {

struct StepRecord {
  int step = 0;
  double strain = 0;       // Δ/H
  double delta = 0;        // Δ [m]
  double force = 0;        // top platen force, compression > 0 [N] (the 2D stress is in N/m)
  double mean_sigma22 = 0; // −force / W [N/m]
  double gamma_mean = 0;   // mean over cells of ε11 − ε22
  double omega_max = 0;    // max |ω| over cells
  int newton = 0, cuts = 0;
  double residual = 0;
  BandMeasure increment;   // the band of this step's shear-strain increment
  double seconds = 0;      // wall time of the step
  std::string control = "displacement";  // the control of this step: "displacement" | "arc_length"
  int fallbacks = 0;       // arc length: corrector iterations on the linearised constraint
  double arc_length = 0;   // arc length of the step (weighted norm of the increment; 0 under Δ control)
  Validity validity;       // the worst over the cells' mean states (runtime/analysis/validity.hpp)
};

// [output] eigenvalues = N (FE.md §5): the lowest real part of the N eigenvalues nearest 0 of
// K x = λ M x (CosseratFE::tangent_eigenvalues), divided by the model's dσ11/dε11 at q = 0, and
// where it first crosses zero (linear interpolation between the two steps, in Δ/H and mean γ).
struct EigenSummary {
  int count = 0;             // N (0: off)
  double modulus = 0;        // dσ11/dε11 at q = 0 [N/m], the divisor
  double first_re = 0, last_re = 0;  // the lowest real part at the start and at the last step
  bool crossed = false;
  int step = -1;             // the first step whose lowest real part is negative
  double strain = 0, gamma = 0;  // the crossing, interpolated
  // The first step with a negative real eigenvalue (det K changes sign there when one real
  // eigenvalue crossed; a complex pair with Re < 0 leaves det K > 0): bracketed, not interpolated,
  // since the eigenvalue that crosses may have been one of a complex pair at the step before.
  int real_step = -1;
  double real_strain_before = 0, real_strain = 0, real_gamma_before = 0, real_gamma = 0;
  int mode_step = -1;        // the step of eigenmode.csv (the crossing's, else the last)
  int failures = 0;          // steps where SLEPc did not converge all N (or failed)
};

struct BiaxialRun {
  std::vector<StepRecord> steps;
  EigenSummary eigen;
  std::vector<ModeCell> mode;  // eigenmode.csv's cells (every rank), at eigen.mode_step
  // "strain_max" | "band_formed" (stopped after it) | "step_cut_limit: ..." (Δ control) |
  // "arc_length_cut_limit: ..." | "arc_step_limit" | "arc_length_unloaded" (the path came back to Δ ≤ 0)
  std::string status;
  int switch_step = -1;    // the first arc-length step (-1: none)
  double force_peak = 0, strain_at_peak = 0;  // the largest platen force and its Δ/H
  bool band_formed = false;
  int band_step = -1;      // first step with a localised increment (localisation ≥ kBandLocalisation)
  double band_strain = 0, band_gamma = 0;
  BandMeasure band;        // measured at the last step (the developed band)
  double sigma0 = 0;       // the model's stress at q = 0 (σ11 = σ22) [N/m]
  double D = 0;            // particle diameter 2R [m]
  unsigned long dofs = 0, cells = 0;
  int ranks = 1;
  int newton_total = 0, cuts_total = 0, linear_total = 0;
  double t_setup = 0, t_assembly = 0, t_material = 0, t_solve = 0, t_output = 0, t_total = 0;
  std::vector<std::string> notes;  // the choices made (boundary conditions, element orders, ...)
  ValidityExtremes validity;       // over the steps, by the mean γ of the cells
  std::vector<int> field_steps;    // the steps whose fields_<step>.csv were written
  std::vector<std::string> files;  // the files written (rank 0's list), in order
};

// The path-following state between load steps: the load level, the step size and its cuts, the
// arc-length control and the band's count (what a restart continues from, beside the solution).
struct LoadPath {
  double strain = 0;          // Δ/H of the last converged step
  double ds = 0;              // the next Δ/H step (halved on a cut, grows back)
  int step = 0, cuts = 0;     // converged steps; cuts of the step being attempted
  int after_band = -1;        // steps since the band formed (-1: not formed)
  // Arc length: active or not, its length and its ceiling. auto: the last converged increment's
  // norm scaled as the Δ attempts were, 2^-max_cuts (the smallest Δ step that failed, relative
  // to it), growing to at most 2^max_cuts times it; arc_length: the first step's norm, growing to
  // at most that norm scaled to a full Δ step.
  bool arc = false;
  double dl = 0, dl_max = 0;
  int arc_steps = 0;
};

// A step's increment is localised (the band has formed) when its peak exceeds this multiple of
// its median: a detection threshold (the homogeneous specimen gives 1; the weak zone alone about
// 1.1 before the bifurcation), not a verification tolerance.
inline constexpr double kBandLocalisation = 3.0;

// The specimen of a scene (FE.md §2): its materials, the Problem that refers to them (boundary
// conditions, λ = Δ/H the top platen's load parameter, mesh, solver), σ⁰, and the choices made.
struct BiaxialSpecimen {
  std::vector<std::unique_ptr<MicromechanicalMaterial>> materials;
  Problem problem;
  double sigma0 = 0, D = 0;
  std::vector<std::string> notes;
};
// imperfection = "eigenmode" needs the mode of the first pass (BiaxialRun::mode, same mesh).
BiaxialSpecimen biaxial_specimen(const FeScene& sc, const std::vector<ModeCell>& mode = {});

struct RunCheckpoint;  // checkpoint.hpp
// Checkpoints and restart of run_biaxial (checkpoint.hpp).
struct CheckpointPlan {
  int every = 0;                          // a checkpoint every this many steps, out_dir/checkpoint (0: none)
  const RunCheckpoint* restart = nullptr;  // continue from this checkpoint (read_checkpoint of out_dir)
};

// Runs the scene (imperfection = "eigenmode": first a pass without imperfection and without
// files to the eigenvalue crossing, whose mode sets the imperfection): into out_dir (empty: no files) fields_<step>.csv, solution_<step>.pvtu/.vtu and
// load_displacement.csv, not summary.json (fe_summary_json). on_step (optional) sees every
// converged step (after a restart: the steps after the checkpoint).
BiaxialRun run_biaxial(const FeScene& sc, const std::string& out_dir, MPI_Comm comm, bool progress,
                       const std::function<void(const StepRecord&, const CosseratFE&)>& on_step = {},
                       const CheckpointPlan& plan = {});

// summary.json of a run (FE.md §5) with its "plots" (plots_json) and "files" (every file of the
// run directory, summary.json too).
std::string fe_summary_json(const BiaxialRun& run, const FeScene& sc, const Json& plots, const std::vector<std::string>& files);

}  // namespace gt::fe
