// Onset search on the homogeneous path (SHEARBAND.md §1, §4), see onset.hpp.
//
// The homogeneous path (§1) does not depend on θ_B, so it is marched once, on the grid
// γ_k = k·path_dgamma (until path_gamma_max, the void-ratio limit of (3.23) or a state where
// σ11 = σ11⁰ cannot be held: BifurcationCurve::path_end), and at every grid state the band-axis
// scalars det M0, det A, F'_yy of an inclination are formed by band_m0 (the builder of
// band_tangent, so the same numbers bit for bit). θ_B = 0° and 90° are handled like any other
// inclination (M0 is not singular there; a NaN β² counts as no band). The first grid interval
// on which β² = det M0/(F'_yy det A) becomes positive brackets the onset; the bracket is then
// narrowed with every trial state already computed for other inclinations (a cache of
// homogeneous states keyed by γ: neighbouring inclinations cross at nearly the same γ, so a
// refinement usually starts from a bracket of a few 1e-6 in γ), and refined by Brent's zero
// finder (inverse quadratic / secant steps, bisection safeguard) on the scalar that changes
// sign continuously:
//   det M0        (β² crosses 0 from below, β → 0)                            "detM0"
//   F'_yy det A   (β² jumps from −∞ to +∞: det A → 0, β → ∞)                    "detA"
//                 (or F'_yy → 0 with det A of one sign, not met in this model)  "Fyy"
// each trial re-solving the homogeneous state (BiaxialPath::at_gamma). The reported γ is the
// end of the final bracket on the side where β² > 0 (the smallest γ found with a band), so it
// over-estimates the exact crossing by at most onset_tol/2; analyse(band_tangent) finds a band
// there too (the same M0), which is where band_evolution starts. When both scalars change sign
// in one grid interval, or the tangent is coupled (D, E ≠ 0, polynomial path of analyse()),
// the refinement is a bisection on the predicate "a real positive β exists".
#include "runtime/analysis/onset.hpp"
#include "runtime/core/text.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace gt::detail {

namespace {
const auto fmt = format_double;
}  // namespace

StateData make_state_data(PathState st) {
  StateData d{std::move(st), {}, false};
  d.in = band_input(d.st.ev.s, d.st.ev.J);
  d.decoupled = is_decoupled(d.st.ev.J);  // frame independent
  return d;
}

OnsetSearch::OnsetSearch(const Model& model, const AnalysisOptions& opt)
    : opt_(opt), path_(model, opt.lateral, opt.limits) {
  kmax_ = static_cast<long>(std::floor(opt.path_gamma_max / opt.path_dgamma * (1 + 1e-12)));
  grid_.push_back(make_state_data(path_.at_e22(0.0, 0.0)));
}

const StateData* OnsetSearch::grid(long k) {
  while (static_cast<long>(grid_.size()) <= k) {
    if (ended_ || static_cast<long>(grid_.size()) > kmax_) return nullptr;
    const long n = static_cast<long>(grid_.size());
    try {
      grid_.push_back(make_state_data(path_.at_gamma(n * opt_.path_dgamma, grid_.back().st)));
    } catch (const std::domain_error& e) {  // (3.23): void ratio out of range, path ends
      ended_ = true;
      end_reason_ = std::string("void_ratio_limit: ") + e.what();
      return nullptr;
    } catch (const IterationLimit& e) {  // a path solve reached its bound: reported
      ended_ = true;
      end_reason_ = e.what();
      limit_hit_ = e.hit;
      return nullptr;
    } catch (const std::runtime_error& e) {  // σ11 = σ11⁰ not attainable (a limit point)
      ended_ = true;
      end_reason_ = std::string("path_not_solved: ") + e.what();
      return nullptr;
    }
  }
  return &grid_[k];
}

long OnsetSearch::first_band_index(const BandFrame& inc) {
  for (long k = 1; k <= kmax_ + 1; ++k) {  // grid(k) is null past kmax_: at most kmax_ states
    const StateData* d = grid(k);
    if (!d) return -1;
    if (band_scalars(*d, inc, opt_.spin).band) return k;
  }
  return -1;
}

const StateData& OnsetSearch::trial(double gamma, const PathState& near) {
  auto it = cache_.find(gamma);
  if (it != cache_.end()) return it->second;
  StateData d = make_state_data(path_.at_gamma(gamma, near));
  return cache_.emplace(gamma, std::move(d)).first->second;
}

std::vector<PathState> OnsetSearch::path_to(const Onset& o) const {
  std::vector<PathState> path;
  for (const StateData& d : grid_) {
    if (o.found && !(d.st.gamma() < o.gamma)) break;
    path.push_back(d.st);
  }
  if (o.found) path.push_back(o.state);
  return path;
}

Onset OnsetSearch::refine(const BandFrame& theta, long k) {
  const Spin spin = opt_.spin;
  struct Pt {
    const StateData* d;
    Scalars s;
    double x() const { return d->st.gamma(); }
  };
  Pt lo{&grid_[k - 1], band_scalars(grid_[k - 1], theta, spin)};
  Pt hi{&grid_[k], band_scalars(grid_[k], theta, spin)};

  // Narrow the bracket with trial states cached by other refinements: the first cached state
  // inside (lo, hi) with a band becomes hi, the last one before it without a band becomes lo.
  for (auto it = cache_.upper_bound(lo.x()); it != cache_.end() && it->first < hi.x(); ++it) {
    const Scalars s = band_scalars(it->second, theta, spin);
    if (s.band) {
      hi = Pt{&it->second, s};
      break;
    }
    lo = Pt{&it->second, s};
  }

  const double tol = 0.5 * opt_.onset_tol;  // final bracket width; the answer is its band end
  auto changes = [](double a, double b) { return (a > 0) != (b > 0); };
  const bool m0 = changes(lo.s.detM0, hi.s.detM0);
  const bool den = changes(lo.s.Fyy * lo.s.detA, hi.s.Fyy * hi.s.detA);
  const bool smooth = lo.d->decoupled && hi.d->decoupled && (m0 != den);

  if (smooth) {
    // Brent's zero finder (Brent 1973, "zeroin") on g = det M0 or F'_yy det A, signed so that
    // g > 0 on the band side; b is the latest iterate, c the contrapoint (opposite sign).
    auto g = [&](const Scalars& s) {
      const double v = m0 ? s.detM0 : s.Fyy * s.detA;
      return (m0 ? hi.s.detM0 : hi.s.Fyy * hi.s.detA) > 0 ? v : -v;
    };
    Pt a = lo, b = hi, c = lo;
    double fa = g(a.s), fb = g(b.s), fc = fa;
    double dstep = b.x() - a.x(), estep = dstep;
    const int limit = opt_.limits.onset_brent;
    for (int it = 0;; ++it) {
      if ((fb > 0) == (fc > 0)) {
        c = a, fc = fa;
        dstep = estep = b.x() - a.x();
      }
      if (std::abs(fc) < std::abs(fb)) {
        a = b, fa = fb;
        b = c, fb = fc;
        c = a, fc = fa;
      }
      const double tol1 = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b.x()) + 0.5 * tol;
      const double xm = 0.5 * (c.x() - b.x());
      // No early exit on fb == 0: g = 0 is the no-band side (a band needs β² > 0), so the
      // bracket is narrowed on until its band end is within tol of the crossing.
      if (std::abs(xm) <= tol1) break;
      if (it >= limit)
        throw IterationLimit({"onset_brent", limit,
                              "crossing at theta_B = " + fmt(theta.theta / kDeg) + " deg, bracket gamma in [" +
                                  fmt(std::min(b.x(), c.x())) + ", " + fmt(std::max(b.x(), c.x())) + "], width " +
                                  fmt(std::abs(c.x() - b.x())) + " > onset_tol/2 = " + fmt(tol)});
      if (std::abs(estep) >= tol1 && std::abs(fa) > std::abs(fb)) {
        double p, q;
        const double s = fb / fa;
        if (a.d == c.d) {  // secant
          p = 2.0 * xm * s;
          q = 1.0 - s;
        } else {  // inverse quadratic interpolation
          const double qq = fa / fc, r = fb / fc;
          p = s * (2.0 * xm * qq * (qq - r) - (b.x() - a.x()) * (r - 1.0));
          q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
        }
        if (p > 0) q = -q;
        p = std::abs(p);
        if (2.0 * p < std::min(3.0 * xm * q - std::abs(tol1 * q), std::abs(estep * q))) {
          estep = dstep;
          dstep = p / q;
        } else {
          dstep = xm;
          estep = dstep;
        }
      } else {
        dstep = xm;
        estep = dstep;
      }
      a = b, fa = fb;
      const double xn = b.x() + (std::abs(dstep) > tol1 ? dstep : (xm > 0 ? tol1 : -tol1));
      const StateData& nd = trial(xn, std::abs(xn - b.x()) < std::abs(xn - c.x()) ? b.d->st : c.d->st);
      b = Pt{&nd, band_scalars(nd, theta, spin)};
      fb = g(b.s);
    }
    // The band end of the final bracket [b, c] (g > 0 ⇔ β² > 0 between sign changes).
    const Pt& band_end = (fb > 0) ? b : c;
    Onset o;
    o.found = true;
    o.state = band_end.d->st;
    o.gamma = o.state.gamma();
    o.crossing = m0 ? "detM0" : (changes(lo.s.detA, hi.s.detA) ? "detA" : "Fyy");
    // The band end must carry a band (β² > 0); otherwise fall through to the predicate bisection.
    if (band_scalars(*band_end.d, theta, spin).band) return o;
  }

  // Bisection on the predicate (coupled tangent, or both scalars change sign in the bracket).
  const int bis_limit = opt_.limits.onset_bisection;
  for (int it = 0; hi.x() - lo.x() > tol; ++it) {
    if (it >= bis_limit)
      throw IterationLimit({"onset_bisection", bis_limit,
                            "crossing at theta_B = " + fmt(theta.theta / kDeg) + " deg, bracket gamma in [" +
                                fmt(lo.x()) + ", " + fmt(hi.x()) + "], width " + fmt(hi.x() - lo.x()) +
                                " > onset_tol/2 = " + fmt(tol)});
    const double xm = 0.5 * (lo.x() + hi.x());
    const StateData& nd = trial(xm, lo.d->st);
    const Pt p{&nd, band_scalars(nd, theta, spin)};
    (p.s.band ? hi : lo) = p;
  }
  Onset o;
  o.found = true;
  o.state = hi.d->st;
  o.gamma = o.state.gamma();
  if (changes(lo.s.detM0, hi.s.detM0))
    o.crossing = "detM0";
  else if (changes(lo.s.detA, hi.s.detA))
    o.crossing = "detA";
  else
    // no scalar changed sign: the band appeared through the roots of det M(β) (coupled tangent)
    o.crossing = changes(lo.s.Fyy, hi.s.Fyy) ? "Fyy" : "polynomial";
  return o;
}

}  // namespace gt::detail
