// The shear-band solver (SHEARBAND.md): bifurcation curve over band inclinations on the
// homogeneous biaxial path, its minimum, and the post-localisation band evolution (§5).
// Every choice SHEARBAND.md §6 leaves open is an option here, stated in every output.
// The public header of the analysis layer; implemented in onset.cpp (the march of the path and
// the refinement of crossings), curve.cpp (the curve and its minimum), band_evolution.cpp.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "runtime/analysis/biaxial.hpp"
#include "runtime/analysis/bifurcation.hpp"
#include "runtime/analysis/limits.hpp"
#include "runtime/analysis/validity.hpp"
#include "gt/model.hpp"

namespace gt {

enum class Thickness { pi_over_beta, two_pi_over_beta };  // 2d_B = π/β (default) | 2π/β
enum class StepControl { fixed, adaptive };

struct AnalysisOptions {
  Spin spin = Spin::continuum;                  // Jaumann spin: continuum Ω (default) | Cosserat w
                                                // | none (no initial-stress terms)
  // Outside the range of (3.23), on the homogeneous path and in the band (SHEARBAND.md §6): the
  // entry points evaluate model.with_void_ratio_limit(void_ratio_limit), whatever the model's.
  VoidRatioLimit void_ratio_limit = VoidRatioLimit::stop;
  Thickness thickness = Thickness::pi_over_beta;
  Lateral lateral = Lateral::sigma11_constant;  // σ11 constant (default) | ε11 constant
  StepControl step_control = StepControl::fixed;
  // bifurcation curve
  double scan_from_deg = 0.0, scan_to_deg = 90.0, scan_step_deg = 0.25;
  double path_dgamma = 2e-4;      // step of γ on the homogeneous path used to bracket crossings
  double path_gamma_max = 0.5;    // give up (no band at this inclination) beyond this γ
                                  // (default parameters: the minimum's onset is at γ ≈ 0.203)
  double onset_tol = 1e-8;        // tolerance in γ of each crossing
  double inclination_tol_deg = 0.01;  // tolerance of the minimiser over θ_B
  // band evolution
  std::optional<double> band_inclination_deg;  // unset: at the minimum of the curve
  double band_dgamma = 1e-3;      // increment of the centre shear strain per step
  double band_gamma_stop = 0.4;   // the paper's limit
  int profile_points = 401;       // grid y ∈ [0, Y] (symmetric about y = 0)
  double profile_extent_diameters = 30.0;  // Y in particle diameters 2R
  IterationLimits limits;         // bounds of every iteration (runtime/analysis/limits.hpp)
  // A warning when the largest contact overlap −f_n/(k_n R) passes this (runtime/analysis/validity.hpp);
  // 0: off. It only warns: the run completes.
  double overlap_warning = 0.1;
};

struct CurvePoint {
  double inclination_deg;
  double gamma;          // onset shear strain γ = ε11 − ε22; NaN if none up to path_gamma_max
  std::string crossing;  // "detM0" (β → 0), "detA" (β → ∞), "none"; "Fyy" if F'_yy changed
                         // sign with det A of one sign (β² jumps from −∞ to +∞ through F'_yy);
                         // "polynomial" for a coupled tangent (D, E ≠ 0) where none of them did
};

struct BifurcationCurve {
  std::vector<CurvePoint> points;  // the scan
  CurvePoint minimum;              // located by a 1-D minimiser, not read off the grid
  PathState onset;                 // homogeneous state at the minimum (band side: β² > 0)
  double path_gamma_end = 0.0;     // γ of the last homogeneous state marched
  std::string path_end;            // why the march stopped: "gamma_max" (path_gamma_max reached),
                                   // "all_crossed" (every inclination has its onset),
                                   // "void_ratio_limit: <what>" (Model threw domain_error),
                                   // "iteration_limit: <what>" (a path solve reached its bound:
                                   // limit_hit) or "path_not_solved: <what>" (another failure)
  std::optional<LimitHit> limit_hit;  // a bound reached with this result kept: the path march
                                      // ("path_newton", "path_secant") or the minimiser
  // The homogeneous states marched, from γ = 0: the grid γ_k = k·path_dgamma below the onset
  // at the minimum, then that onset state (= onset); without an onset, every state marched
  // (up to path_gamma_end). The homogeneous_path series is this vector.
  std::vector<PathState> path;
};

// One record per centre state (band_evolution.cpp states the conventions): the state
// before the step's increment, and the increment's velocity jumps. The last record is the
// final state (γ = band_gamma_stop: V1 = V2 = 0; arrested: also β = thickness = NaN). The first
// record's β and thickness are those of its increment, i.e. of the first step's end state (the
// onset itself has β → 0: band_evolution.cpp).
struct BandStep {
  double gamma;                // centre shear strain γ = ε11 − ε22 (global axes, as the curve)
  double thickness_diameters;  // 2d_B / (2R)
  double beta, V1, V2;         // wavenumber [1/m]; jumps of v_x, v_y (band axes: along, across)
                               // over the band for this step's increment [m], 2(X, Y)/β·sin βd_B
  double nu_centre;            // void ratio at the centre
  Response s_centre;           // stress and couple stress at the centre
  std::vector<Region> regions_centre;
  std::vector<double> omega;   // accumulated rotation profile ω(y) at this record (SHEARBAND.md §5)
  double moment_residual = 0;  // max over the band of |μ_y′ + σ_yx − σ_xy| / max|σ_yx − σ_xy| at
                               // this record's profile (moment_residual.hpp; an arrest record:
                               // over the last band)
  Validity validity;           // at the centre (its regions), the overlap the largest over the
                               // profile (validity.hpp)
};

struct BandEvolution {
  double inclination_deg;
  std::vector<BandStep> steps;
  std::string status;            // "reached_gamma_stop" | "arrested" | "void_ratio_limit"
                                 // (the centre's void ratio left the range of (3.23): Model
                                 // threw std::domain_error; the last step is the last valid state)
                                 // | "iteration_limit" (limits.band_steps steps done before
                                 // band_gamma_stop; limit_hit says where)
  std::optional<LimitHit> limit_hit;
  std::string message;           // why it stopped, in words (empty when the stop was reached)
  std::vector<double> y;         // profile grid (m)
  std::vector<double> omega;     // accumulated rotation ω(y) since onset
  std::vector<State> q;          // accumulated (ε, κ) per grid point, global axes
  std::vector<double> nu;        // void ratio per grid point
  // The homogeneous path from γ = 0 to this band's onset (its last entry, the state of the
  // first record): the curve's path at its minimum, else the path marched to the onset at
  // inclination_deg (grid γ_k = k·path_dgamma below it, as the curve's).
  std::vector<PathState> path;
};

using Progress = std::function<void(double fraction, const std::string& what)>;

// Both throw IterationLimit when a refinement reaches its bound (runtime/analysis/limits.hpp).
BifurcationCurve bifurcation_curve(const Model& model, const AnalysisOptions& opt,
                                   const Progress& progress = {});
BandEvolution band_evolution(const Model& model, const AnalysisOptions& opt,
                             const BifurcationCurve& curve, const Progress& progress = {});

}  // namespace gt
