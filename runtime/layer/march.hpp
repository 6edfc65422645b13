// Path following of the layer (LAYER.md §3, §5): from the uniform start state the centre shear
// strain (or the tangential jump) is stepped with T_y held, each level solved by Newton
// (newton.hpp), a failed level retried with the step halved, every loop bounded. Per step: the
// tractions, both band-thickness measures, the §5-style π/β of the same reading at the layer's
// centre state, snap-backs of the jump; profiles at chosen centre strains.
#pragma once
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "runtime/analysis/bifurcation.hpp"
#include "runtime/analysis/validity.hpp"
#include "runtime/layer/layer.hpp"
#include "runtime/layer/newton.hpp"

namespace gt::layer {

// The analysis' spin of a layer reading. `none` has no analysis counterpart on this branch yet:
// after the readings merge (runtime/analysis/solver.hpp gains Spin::none) map it here.
std::optional<Spin> analysis_spin(SpinReading s);

struct MarchOptions {
  Control control = Control::centre_gamma;
  Loading loading = Loading::tangential;
  double gamma_stop = 0.4;     // stop at this centre γ (global ε11 − ε22 at y = 0)
  double diameter = 1.0;       // 2R [m], the unit of the thickness measures
  double dgamma = 1e-3;        // nominal step of the controlled quantity (γ; U or −Δ2: dgamma·H)
  int max_cuts = 12;           // the smallest step is dgamma/2^max_cuts; a failed step there stops the march
  long max_steps = 100000;     // bound of the march
  NewtonOptions newton;
  std::vector<double> profile_gammas;  // centre γ at which to store profiles (the nearest step at or past)
  std::function<void(double fraction, const std::string& what)> progress;
  const volatile int* interrupted = nullptr;  // non-zero: stop after the current step
  // The validity diagnostics of the state q of element e (runtime/analysis/validity.hpp); set:
  // StepRecord::validity is the worst over the quadrature points, else it stays NaN.
  std::function<Validity(const State& q, int element)> validity;
};

struct StepRecord {
  double gamma = 0;              // centre γ
  double U = 0, V = 0;           // tangential and normal jumps u_x(H/2), u_y(H/2) [m]
  double V2 = 0;                 // global vertical jump U sin θ_B + V cos θ_B [m]
  double Tx = 0, Ty = 0;         // tractions on the planes y = const (with G) [N/m]
  int newton = 0, cuts = 0;      // Newton iterations of the accepted level, step halvings before it
  double residual = 0;           // ‖force residual‖_∞ / traction scale at convergence
  double moment_residual = 0;    // largest moment row of the discrete residual (the weak μ_y′ + σ_yx − σ_xy = 0)
                                 // over the traction scale (first and last step only; NaN between)
  double moment_residual_relative = NAN;  // the same rows over their own ∫|σ_xy − σ_yx| |N_i| dy (first and last)
  double thickness_rate = NAN;   // width about the centre where Δu_x′ of the step ≥ ½ its peak, diameters
  double thickness_omega = NAN;  // width about the centre where ω ≥ 10 % of its peak, diameters
                                 // (both with the sign of the centre value)
  double pi_over_beta = NAN;     // π/β of the same reading at the layer's centre state, diameters (NaN: β² ≤ 0 or no reading)
  double beta2 = NAN;            // β² there [1/m²]
  double rate_ratio = NAN;       // Δu_x′ at the centre over its mean across the layer
  double nu_centre = 0;
  bool snap_back = false;        // the jump of the loading mode (U, or Δ2 for vertical) moved against
                                 // its direction of the first step
  Validity validity;             // worst over the quadrature points
};

struct Profile {
  double gamma = 0;
  std::vector<double> y_node, ux, uy, omega;           // nodes
  std::vector<double> y_qp, omega_qp, nu, contact_fraction;  // quadrature points
  std::vector<State> q;                                // global (ε, κ) at the quadrature points
};

struct MarchResult {
  std::vector<StepRecord> steps;
  std::vector<Profile> profiles;
  std::string status;   // "reached_gamma_stop" | "step_failed" | "iteration_limit" | "interrupted"
  std::string message;
  double onset_gamma = NAN;     // first step whose rate half-peak width is below H/2
  double snap_back_gamma = NAN; // first step where the jump U moved back
  long newton_total = 0;
  int newton_max = 0;
  long cuts_total = 0;
  double final_residual = 0;
  long material_calls = 0;
  double material_seconds = 0;
  std::vector<double> u;        // final unknowns
};

// The centre material decides the contact fraction; contact_fraction(q) may be null (NaN stored).
using ContactFraction = std::function<double(const State& q, int element)>;

MarchResult march(Layer& L, const MarchOptions& o, const ContactFraction& contact = {});

// Width of the set {v ≥ frac · peak} around the peak of v(y) (v sampled at ascending y),
// by linear interpolation of the crossings; where v does not drop below before an end of the
// samples, the set extends to the domain's end lo or hi.
double peak_width(const std::vector<double>& y, const std::vector<double>& v, double frac, double lo, double hi);

}  // namespace gt::layer
