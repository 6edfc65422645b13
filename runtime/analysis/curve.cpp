// The bifurcation curve (SHEARBAND.md §4): the onset γ(θ_B) over a scan of inclinations on
// the homogeneous path, and its minimum, see runtime/analysis/solver.hpp.
//
// The path is marched once and every open inclination of the scan is tested at every grid
// state (the state is shared); every bracketed crossing is then refined in scan order, each
// refinement reusing its neighbours' trial states (onset.cpp). The minimum over θ_B is found
// by Brent's minimiser (golden section + parabolic steps) on the refined onset γ(θ_B), inside
// [best scan point ± scan_step], to inclination_tol_deg; the best point evaluated is kept, so
// the minimum is never above the best scan point. The onset state returned (and used by
// band_evolution) is that refinement's band end, and the states marched up to it are the
// curve's homogeneous path.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "runtime/analysis/brent_minimise.hpp"
#include "runtime/analysis/option_fields.hpp"
#include "runtime/analysis/onset.hpp"
#include "runtime/analysis/solver.hpp"
#include "runtime/core/text.hpp"

namespace gt {

using detail::kDeg;
using detail::kNaN;
using detail::Onset;
using detail::OnsetSearch;
using detail::StateData;
using detail::band_scalars;
using detail::brent_minimise;

namespace {
const auto fmt = format_double;
}  // namespace

BifurcationCurve bifurcation_curve(const Model& model, const AnalysisOptions& opt,
                                   const Progress& progress) {
  validate(opt);  // the one check of the options (option_fields.cpp), also the scene's
  const Model m = model.with_void_ratio_limit(opt.void_ratio_limit);
  OnsetSearch search(m, opt);

  // The scan: scan_from, scan_from + step, …, ≤ scan_to (θ and 180° − θ mirror each other, §3).
  std::vector<double> thetas;
  const long n = static_cast<long>(std::floor((opt.scan_to_deg - opt.scan_from_deg) / opt.scan_step_deg + 1e-9));
  std::vector<BandFrame> incs;
  for (long i = 0; i <= n; ++i) {
    thetas.push_back(opt.scan_from_deg + i * opt.scan_step_deg);
    incs.emplace_back(thetas.back() * kDeg);
  }

  BifurcationCurve curve;
  curve.points.resize(thetas.size());
  std::vector<long> bracket(thetas.size(), -1);  // first grid index with a band
  std::vector<size_t> open(thetas.size());
  for (size_t i = 0; i < thetas.size(); ++i) {
    open[i] = i;
    curve.points[i] = CurvePoint{thetas[i], kNaN, "none"};
  }

  // March once; every open inclination is tested at every grid state (the state is shared).
  for (long k = 1; !open.empty(); ++k) {
    const StateData* d = search.grid(k);
    if (!d) break;
    std::vector<size_t> still;
    still.reserve(open.size());
    for (size_t i : open) {
      if (band_scalars(*d, incs[i], opt.spin).band)
        bracket[i] = k;
      else
        still.push_back(i);
    }
    open.swap(still);
    if (progress && k % 100 == 0)
      progress(0.5 * std::min(1.0, k * opt.path_dgamma / opt.path_gamma_max),
               "bifurcation curve: homogeneous path at gamma = " + fmt(k * opt.path_dgamma));
  }

  curve.path_end = open.empty() ? "all_crossed"
                   : search.ended() ? search.end_reason()
                                    : "gamma_max";
  if (!open.empty() && search.limit_hit()) curve.limit_hit = search.limit_hit();

  // Refine every crossing, in scan order (each refinement reuses its neighbours' trial states).
  for (size_t i = 0; i < thetas.size(); ++i) {
    if (bracket[i] < 0) continue;
    const Onset o = search.refine(incs[i], bracket[i]);
    curve.points[i].gamma = o.gamma;
    curve.points[i].crossing = o.crossing;
    if (progress && i % 20 == 0)
      progress(0.5 + 0.4 * static_cast<double>(i) / thetas.size(),
               "bifurcation curve: onset at " + fmt(thetas[i]) + " deg");
  }

  // The minimum: Brent's minimiser around the best scan point, objective = refined onset γ.
  long best = -1;
  for (size_t i = 0; i < thetas.size(); ++i)
    if (std::isfinite(curve.points[i].gamma) && (best < 0 || curve.points[i].gamma < curve.points[best].gamma))
      best = static_cast<long>(i);
  curve.minimum = CurvePoint{kNaN, kNaN, "none"};
  curve.path_gamma_end = search.last_gamma();
  if (best < 0) {
    curve.onset = PathState{};  // no band up to path_gamma_max: onset left at its default
    curve.path = search.path_to(Onset{});
    if (progress) progress(1.0, "bifurcation curve: no onset up to gamma = " + fmt(opt.path_gamma_max));
    return curve;
  }
  std::map<double, Onset> evaluated;  // θ (deg) → onset, for the minimiser's result
  auto objective = [&](double th_deg) {
    Onset o = search.onset_at(BandFrame(th_deg * kDeg));
    const double f = o.found ? o.gamma : std::numeric_limits<double>::infinity();
    evaluated.emplace(th_deg, std::move(o));
    return f;
  };
  const double lo = std::max(opt.scan_from_deg, thetas[best] - opt.scan_step_deg);
  const double hi = std::min(opt.scan_to_deg, thetas[best] + opt.scan_step_deg);
  double th_min = thetas[best];
  if (hi > lo) {
    bool hit = false;
    double a_end = lo, b_end = hi;
    const auto [x, fx] = brent_minimise(objective, lo, hi, thetas[best], curve.points[best].gamma,
                                        opt.inclination_tol_deg / 3.0, opt.limits.minimiser, &hit, &a_end, &b_end);
    if (fx < curve.points[best].gamma) th_min = x;
    if (hit && !curve.limit_hit)
      curve.limit_hit = LimitHit{"minimiser", opt.limits.minimiser,
                                 "minimum of the onset over the inclination, interval [" + fmt(a_end) + ", " +
                                     fmt(b_end) + "] deg not narrowed to inclination_tol_deg = " +
                                     fmt(opt.inclination_tol_deg) + "; best point " + fmt(x) + " deg kept"};
  }
  const Onset o = th_min == thetas[best] ? search.refine(incs[best], bracket[best]) : evaluated.at(th_min);
  curve.minimum = CurvePoint{th_min, o.gamma, o.crossing};
  curve.onset = o.state;
  curve.path = search.path_to(o);
  curve.path_gamma_end = search.last_gamma();
  if (progress) progress(1.0, "bifurcation curve: minimum at " + fmt(curve.minimum.inclination_deg) + " deg");
  return curve;
}

}  // namespace gt
