// Onset search on the homogeneous biaxial path (SHEARBAND.md §1, §4), internal to the solver
// (runtime/analysis/solver.hpp is the public header): the path marched once on the grid
// γ_k = k·path_dgamma, a cache of trial states, the band-axis scalars det M0, det A, F'_yy at
// one inclination (band_m0.hpp: the same numbers as band_tangent), and the refinement of a
// crossing bracketed by the grid. The method is described in onset.cpp.
#pragma once
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "runtime/analysis/band_m0.hpp"
#include "runtime/analysis/solver.hpp"

namespace gt::detail {

inline constexpr double kDeg = std::numbers::pi / 180.0;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Inclination-independent data of one homogeneous state.
struct StateData {
  PathState st;
  BandInput in;     // global C, σ, F
  bool decoupled;   // D, E negligible (bifurcation.hpp kDecoupledTol)
};
StateData make_state_data(PathState st);

struct Scalars {
  double detM0 = kNaN, detA = kNaN, Fyy = kNaN, beta2 = kNaN;
  bool band = false;  // a real positive β exists (§4); the same answer as analyse(band_tangent)
};
// Inline, as band_m0: called for every grid state and open inclination of the scan.
inline Scalars band_scalars(const StateData& d, const BandFrame& inc, Spin spin) {
  Scalars r;
  if (!d.decoupled) {  // general tangent: the polynomial path of analyse()
    const BandTangent bt = band_tangent(d.st.ev.s, d.st.ev.J, inc.theta, spin);
    const Bifurcation b = analyse(bt);
    r.detM0 = bt.detM0, r.detA = bt.detA, r.Fyy = bt.Fyy;
    r.band = !b.real_beta.empty();
    r.beta2 = r.band ? b.real_beta.front() * b.real_beta.front() : kNaN;
    return r;
  }
  const BandM0 m = band_m0(d.in, inc, spin);
  r.detM0 = m.detM0, r.detA = m.detA, r.Fyy = m.Fyy;
  r.beta2 = r.detM0 / (r.Fyy * r.detA);  // §4, closed form (D = E = 0), as analyse()
  // analyse() finds the roots ±√β², real and one positive exactly when β² is finite and > 0.
  r.band = r.beta2 > 0.0 && std::isfinite(r.beta2);
  return r;
}

struct Onset {
  bool found = false;
  double gamma = kNaN;
  std::string crossing = "none";
  PathState state;  // homogeneous state on the band side (β² > 0) of the final bracket
};

// The homogeneous path on the γ grid, a cache of trial states, and the onset refinement.
class OnsetSearch {
 public:
  OnsetSearch(const Model& model, const AnalysisOptions& opt);

  // Grid state k, marching on demand; nullptr past path_gamma_max or where the path ends.
  const StateData* grid(long k);
  double last_gamma() const { return grid_.back().st.gamma(); }
  bool ended() const { return ended_; }  // void ratio out of range, or σ11⁰ not attainable
  const std::string& end_reason() const { return end_reason_; }
  const std::optional<LimitHit>& limit_hit() const { return limit_hit_; }

  // First grid index k ≥ 1 with a band at the inclination; −1 if none.
  long first_band_index(const BandFrame& inc);
  // Refined onset given the grid bracket (k − 1, k): no band at k − 1, band at k.
  Onset refine(const BandFrame& inc, long k);
  Onset onset_at(const BandFrame& inc) {
    const long k = first_band_index(inc);
    return k < 0 ? Onset{} : refine(inc, k);
  }

  // The homogeneous path from γ = 0 up to an onset: the grid states below it, then its state;
  // without an onset (o.found false), every grid state marched.
  std::vector<PathState> path_to(const Onset& o) const;

 private:
  const StateData& trial(double gamma, const PathState& near);

  AnalysisOptions opt_;
  BiaxialPath path_;
  std::deque<StateData> grid_;  // deque: references stay valid while the march extends it
  long kmax_ = 0;
  bool ended_ = false;
  std::string end_reason_;
  std::optional<LimitHit> limit_hit_;
  std::map<double, StateData> cache_;  // trial states of all refinements, keyed by γ
};

}  // namespace gt::detail
