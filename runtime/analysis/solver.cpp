// The shear-band solver (SHEARBAND.md §1–§6), see runtime/analysis/solver.hpp.
//
// Bifurcation curve (§4). The homogeneous path (§1) does not depend on θ_B, so it is marched
// once, on the grid γ_k = k·path_dgamma (until path_gamma_max, the void-ratio limit of (3.23)
// or a state where σ11 = σ11⁰ cannot be held: BifurcationCurve::path_end), and at every grid
// state the band-axis scalars det M0, det A, F'_yy of every still open inclination of the scan
// are formed by a direct contraction of C, σ, F with x̂, ŷ (the same entries as band_tangent,
// agreeing to roundoff; ~100 multiply-adds instead of full tensor rotations). θ_B = 0° and 90°
// are scanned like any other inclination (M0 is not singular there; a NaN β² counts as no
// band). The first grid interval on which
// β² = det M0/(F'_yy det A) becomes positive brackets the onset; the bracket is then narrowed
// with every trial state already computed for other inclinations (a cache of homogeneous states
// keyed by γ: neighbouring inclinations cross at nearly the same γ, so a refinement usually
// starts from a bracket of a few 1e-6 in γ), and refined by Brent's zero finder (inverse
// quadratic / secant steps, bisection safeguard) on the scalar that changes sign continuously:
//   det M0        (β² crosses 0 from below, β → 0)                            "detM0"
//   F'_yy det A   (β² jumps from −∞ to +∞: det A → 0, β → ∞)                    "detA"
//                 (or F'_yy → 0 with det A of one sign, not met in this model)  "Fyy"
// each trial re-solving the homogeneous state (BiaxialPath::at_gamma). The reported γ is the
// end of the final bracket on the side where β² > 0 (the smallest γ found with a band), so it
// over-estimates the exact crossing by at most onset_tol/2. When both scalars change sign in
// one grid interval, or the tangent is coupled (D, E ≠ 0, polynomial path of analyse()), the
// refinement is a bisection on the predicate "a real positive β exists".
// The minimum over θ_B is found by Brent's minimiser (golden section + parabolic steps) on the
// refined onset γ(θ_B), inside [best scan point ± scan_step], to inclination_tol_deg; the best
// point evaluated is kept, so the minimum is never above the best scan point. The onset state
// returned (and used by band_evolution) is that refinement's band end, moved further to the
// band side by steps of onset_tol/4 in the rare case where it lies so close to det M0 = 0
// that analyse(band_tangent) disagrees in the sign of β² (roundoff).
//
// Band evolution (§5): see band_evolution() below for the exact conventions.
#include "runtime/analysis/solver.hpp"
#include "runtime/analysis/option_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace gt {

namespace {

using std::numbers::pi;
constexpr double kDeg = pi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const auto fmt = format_double;

// ------------------------------------------------------------------ band-axis scalars

// Inclination-independent data of one homogeneous state.
struct StateData {
  PathState st;
  double C[4][4];   // C_abcd = J[2a+b][2c+d] = ∂σ_ab/∂ε_cd (global axes)
  double sig[4];    // σ_ab = s[2a+b]
  double F[4];      // F_ac = J[4+a][4+c] at [2a+c]
  bool decoupled;   // D, E negligible (bifurcation.hpp kDecoupledTol)
};

StateData make_state_data(PathState st, Spin spin) {
  StateData d;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) d.C[i][j] = st.ev.J[i][j];
    d.sig[i] = st.ev.s[i];
  }
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) d.F[2 * a + c] = st.ev.J[4 + a][4 + c];
  d.decoupled = band_tangent(st.ev.s, st.ev.J, 0.0, spin).decoupled;  // frame independent
  d.st = std::move(st);
  return d;
}

// The rotation weights of one inclination: w[m][2a+b] = e_i[a] e_j[b] for the index pairs
// m = (i, j) = xy, yy, yx, xx, with e_x = x̂ = (cos θ_B, sin θ_B), e_y = ŷ = (−sin θ_B, cos θ_B)
// (§3), so that T'_ij = w[ij]·T for a 2-tensor and C'_ijkl = w[ij]·C·w[kl].
struct Inclination {
  double theta;  // rad
  double w[4][4];
  explicit Inclination(double th) : theta(th) {
    const double c = std::cos(th), s = std::sin(th);
    const double e[2][2] = {{c, s}, {-s, c}};
    constexpr int pairs[4][2] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};  // xy, yy, yx, xx
    for (int m = 0; m < 4; ++m)
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) w[m][2 * a + b] = e[pairs[m][0]][a] * e[pairs[m][1]][b];
  }
};

struct Scalars {
  double detM0 = kNaN, detA = kNaN, Fyy = kNaN, beta2 = kNaN;
  bool band = false;  // a real positive β exists (§4)
};

// det M0, det A, F'_yy and β² at one inclination: the entries of band_tangent's M0 (§4) from
// C'_ijkl = w[ij]·C·w[kl], σ'_ij = w[ij]·σ, F'_yy = w[yy]·F (a hundred multiply-adds).
Scalars band_scalars(const StateData& d, const Inclination& inc, Spin spin) {
  Scalars r;
  if (!d.decoupled) {  // general tangent: the polynomial path of analyse()
    const BandTangent bt = band_tangent(d.st.ev.s, d.st.ev.J, inc.theta, spin);
    const Bifurcation b = analyse(bt);
    r.detM0 = bt.detM0, r.detA = bt.detA, r.Fyy = bt.Fyy;
    r.band = !b.real_beta.empty();
    r.beta2 = r.band ? b.real_beta.front() * b.real_beta.front() : kNaN;
    return r;
  }
  enum { xy = 0, yy = 1, yx = 2, xx = 3 };
  double S[3][4];  // S[ij][cd] = w[ij]·C[·][cd]
  for (int m = 0; m < 3; ++m)
    for (int k = 0; k < 4; ++k)
      S[m][k] = inc.w[m][0] * d.C[0][k] + inc.w[m][1] * d.C[1][k] + inc.w[m][2] * d.C[2][k] +
                inc.w[m][3] * d.C[3][k];
  double Cp[3][3];  // Cp[ij][kl] = C'_ijkl
  for (int m = 0; m < 3; ++m)
    for (int n = 0; n < 3; ++n)
      Cp[m][n] = inc.w[n][0] * S[m][0] + inc.w[n][1] * S[m][1] + inc.w[n][2] * S[m][2] + inc.w[n][3] * S[m][3];
  auto dot4 = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; };
  const double sxx = dot4(inc.w[xx], d.sig), syy = dot4(inc.w[yy], d.sig);
  const double sxy = dot4(inc.w[xy], d.sig), syx = dot4(inc.w[yx], d.sig);
  r.Fyy = dot4(inc.w[yy], d.F);
  // Ω_xy = ω1 X + ω3 W (bifurcation.hpp, Spin); rows (E1), (E2), (E3) of M0 (§4).
  const double w1 = spin == Spin::continuum ? 0.5 : 0.0;
  const double w3 = spin == Spin::continuum ? 0.0 : -1.0;
  const double dsig = syy - sxx, ssum = sxy + syx;
  const double m00 = Cp[xy][xy] + w1 * dsig, m01 = Cp[xy][yy];
  const double m02 = Cp[xy][xy] - Cp[xy][yx] + w3 * dsig;
  const double m10 = Cp[yy][xy] - w1 * ssum, m11 = Cp[yy][yy];
  const double m12 = Cp[yy][xy] - Cp[yy][yx] - w3 * ssum;
  const double m20 = Cp[yx][xy] - Cp[xy][xy], m21 = Cp[yx][yy] - Cp[xy][yy];
  const double m22 = (Cp[yx][xy] - Cp[xy][xy]) - (Cp[yx][yx] - Cp[xy][yx]);
  r.detA = m00 * m11 - m01 * m10;
  r.detM0 = m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) + m02 * (m10 * m21 - m11 * m20);
  r.beta2 = r.detM0 / (r.Fyy * r.detA);  // §4, closed form (D = E = 0)
  r.band = r.beta2 > 0.0 && std::isfinite(r.beta2);
  return r;
}

// ------------------------------------------------------------------ onset search

struct Onset {
  bool found = false;
  double gamma = kNaN;
  std::string crossing = "none";
  PathState state;  // homogeneous state on the band side (β² > 0) of the final bracket
};

// The homogeneous path on the γ grid, a cache of trial states, and the onset refinement.
class OnsetSearch {
 public:
  OnsetSearch(const Model& model, const AnalysisOptions& opt)
      : opt_(opt), path_(model, opt.lateral, opt.limits) {
    kmax_ = static_cast<long>(std::floor(opt.path_gamma_max / opt.path_dgamma * (1 + 1e-12)));
    grid_.push_back(make_state_data(path_.at_e22(0.0, 0.0), opt.spin));
  }

  // Grid state k, marching on demand; nullptr past path_gamma_max or the void-ratio limit.
  const StateData* grid(long k) {
    while (static_cast<long>(grid_.size()) <= k) {
      if (ended_ || static_cast<long>(grid_.size()) > kmax_) return nullptr;
      const long n = static_cast<long>(grid_.size());
      try {
        grid_.push_back(make_state_data(path_.at_gamma(n * opt_.path_dgamma, grid_.back().st), opt_.spin));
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
  double last_gamma() const { return grid_.back().st.gamma(); }
  bool ended() const { return ended_; }  // void ratio out of range, or σ11⁰ not attainable
  const std::string& end_reason() const { return end_reason_; }
  const std::optional<LimitHit>& limit_hit() const { return limit_hit_; }

  // First grid index k ≥ 1 with a band at θ (rad), scanning from k = 1; −1 if none (grid(k)
  // is null past kmax_, so at most kmax_ states).
  long first_band_index(const Inclination& theta) {
    for (long k = 1; k <= kmax_ + 1; ++k) {
      const StateData* d = grid(k);
      if (!d) return -1;
      if (band_scalars(*d, theta, opt_.spin).band) return k;
    }
    return -1;
  }

  // Refined onset at θ (rad) given the grid bracket (k − 1, k): no band at k − 1, band at k.
  Onset refine(const Inclination& theta, long k);

  Onset onset_at(const Inclination& theta) {
    const long k = first_band_index(theta);
    return k < 0 ? Onset{} : refine(theta, k);
  }

  // The onset as a starting state for the band evolution: the refinement may end within
  // roundoff of det M0 = 0, where the sign of β² depends on the order of operations; move to
  // the band side (by onset_tol/4 steps, then doubling) until analyse(band_tangent) — what
  // band_evolution uses — finds a real β as well.
  Onset robust(const Inclination& theta, Onset o) {
    if (!o.found) return o;
    const double g0 = o.gamma;
    const int limit = opt_.limits.onset_band_side;
    for (int j = 0;; ++j) {
      if (!analyse(o.state.ev.s, o.state.ev.J, theta.theta, opt_.spin).real_beta.empty()) return o;
      if (j >= limit)
        throw IterationLimit({"onset_band_side", limit,
                              "no state with a band (analyse) found above the onset at theta_B = " +
                                  fmt(theta.theta / kDeg) + " deg, gamma = " + fmt(g0) + " .. " + fmt(o.gamma)});
      const double d = j < 4 ? 0.25 * (j + 1) * opt_.onset_tol : opt_.onset_tol * std::ldexp(1.0, j - 3);
      const StateData& nd = trial(g0 + d, o.state);
      o.state = nd.st;
      o.gamma = o.state.gamma();
    }
  }

  long trial_states() const { return static_cast<long>(cache_.size()); }

 private:
  const StateData& trial(double gamma, const PathState& near) {
    auto it = cache_.find(gamma);
    if (it != cache_.end()) return it->second;
    StateData d = make_state_data(path_.at_gamma(gamma, near), opt_.spin);
    return cache_.emplace(gamma, std::move(d)).first->second;
  }

  AnalysisOptions opt_;
  BiaxialPath path_;
  std::deque<StateData> grid_;  // deque: references stay valid while the march extends it
  long kmax_ = 0;
  bool ended_ = false;
  std::string end_reason_;
  std::optional<LimitHit> limit_hit_;
  std::map<double, StateData> cache_;  // trial states of all refinements, keyed by γ
};

Onset OnsetSearch::refine(const Inclination& theta, long k) {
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

// Brent's minimiser (Brent 1973, "localmin") of f on [a, b] starting from x (a ≤ x ≤ b) with
// known f(x), to absolute tolerance tol, in at most max_iter steps; returns (x_min, f(x_min)),
// the best point evaluated. *hit is set when max_iter was reached before the tolerance (the
// best point so far is returned), with the final interval [*a_end, *b_end].
template <class F>
std::pair<double, double> brent_minimise(F&& f, double a, double b, double x, double fx, double tol, int max_iter,
                                         bool* hit, double* a_end, double* b_end) {
  *hit = false;
  constexpr double cgold = 0.3819660112501051;
  if (!(x > a && x < b)) {  // the start must be interior: golden point of [a, b]
    x = a + cgold * (b - a);
    fx = f(x);
  }
  double w = x, v = x, fw = fx, fv = fx, d = 0.0, e = 0.0;
  for (int it = 0;; ++it) {
    const double xm = 0.5 * (a + b);
    const double tol1 = tol + 1e-12 * std::abs(x), tol2 = 2.0 * tol1;
    if (std::abs(x - xm) <= tol2 - 0.5 * (b - a)) break;
    if (it >= max_iter) {
      *hit = true;
      *a_end = a;
      *b_end = b;
      break;
    }
    bool golden = true;
    if (std::abs(e) > tol1) {  // parabola through x, w, v
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0) p = -p;
      q = std::abs(q);
      const double etemp = e;
      e = d;
      if (std::isfinite(p) && std::isfinite(q) && std::abs(p) < std::abs(0.5 * q * etemp) &&
          p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = xm >= x ? tol1 : -tol1;
        golden = false;
      }
    }
    if (golden) {
      e = (x >= xm) ? a - x : b - x;
      d = cgold * e;
    }
    const double u = std::abs(d) >= tol1 ? x + d : x + (d > 0 ? tol1 : -tol1);
    const double fu = f(u);
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w, fv = fw;
      w = x, fw = fx;
      x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw;
        w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return {x, fx};
}

}  // namespace

// ------------------------------------------------------------------ bifurcation curve

BifurcationCurve bifurcation_curve(const Model& model, const AnalysisOptions& opt,
                                   const Progress& progress) {
  validate(opt);  // the one check of the options (option_fields.cpp), also the scene's
  OnsetSearch search(model, opt);

  // The scan: scan_from, scan_from + step, …, ≤ scan_to (θ and 180° − θ mirror each other, §3).
  std::vector<double> thetas;
  const long n = static_cast<long>(std::floor((opt.scan_to_deg - opt.scan_from_deg) / opt.scan_step_deg + 1e-9));
  std::vector<Inclination> incs;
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
    if (progress) progress(1.0, "bifurcation curve: no onset up to gamma = " + fmt(opt.path_gamma_max));
    return curve;
  }
  std::map<double, Onset> evaluated;  // θ (deg) → onset, for the minimiser's result
  auto objective = [&](double th_deg) {
    Onset o = search.onset_at(Inclination(th_deg * kDeg));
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
  const Inclination inc_min(th_min * kDeg);
  const Onset o = search.robust(inc_min, th_min == thetas[best] ? search.refine(incs[best], bracket[best])
                                                                : evaluated.at(th_min));
  curve.minimum = CurvePoint{th_min, o.gamma, o.crossing};
  curve.onset = o.state;
  curve.path_gamma_end = search.last_gamma();
  if (progress) progress(1.0, "bifurcation curve: minimum at " + fmt(curve.minimum.inclination_deg) + " deg");
  return curve;
}

// ------------------------------------------------------------------ band evolution
//
// Conventions (SHEARBAND.md §5, §6):
// - Inclination θ_B = opt.band_inclination_deg, or the curve's minimum. The onset state is the
//   curve's onset at the minimum; for any other θ_B the onset at that θ_B is located afresh
//   (same path and refinement as the curve). The band side of the refined bracket is used, so
//   β² > 0 at the first step. Outside the band the material stays at the onset state.
// - Grid y_k = k·Y/(n − 1), k = 0 … n − 1, Y = profile_extent_diameters·2R (half profile; the
//   fields are even in y except κ_y, which is odd). Each point accumulates ε (4), κ (2), ω and ν,
//   initialised to the onset state (ω = 0: rotation since onset).
// - Step: the centre state (grid point 0) → σ, J (Model::evaluate); band_tangent at θ_B and the
//   closed form β² (κ = 0 at the centre); β = √β² (for a coupled tangent: the smallest real
//   positive root). β² ≤ 0: "arrested". d_B = π/(2β) for Thickness::pi_over_beta (2d_B = π/β,
//   w = 0 at the edges) and d_B = π/β for Thickness::two_pi_over_beta (2d_B = 2π/β: w' = 0 at
//   the edges, where w = −W; the outer parts of the band get the reversed rotation increment).
// - Mode (X, Y, W) = band_mode(β) (unit norm), then scaled by a signed factor so that the centre
//   shear strain γ = ε11 − ε22 (global axes, the bifurcation curve's axis) grows by exactly
//   h = min(Δγ, band_gamma_stop − γ): at y = 0 the band-axis increment T' = [[0, X+W], [−W, Y]]
//   maps to Δε11 − Δε22 = −sin 2θ_B X − cos 2θ_B Y. (For 0 < θ_B < 90° the band-axis shear of a
//   growing γ is negative, ε'_xy = −½ sin 2θ_B γ, so band_mode's X + W > 0 is not kept.)
// - Increments at every grid point with y < d_B (band axes, times the scale):
//   Δε_xy = (X+W) cos βy, Δε_yx = −W cos βy, Δε_yy = Y cos βy, Δκ_y = −βW sin βy, Δω = W cos βy,
//   rotated back: ε = Qᵀ ε' Q, κ = Qᵀ κ' (ω is invariant); ν by (3.25) from the point's ε.
// - Per step, at the state where β is computed: γ, 2d_B/(2R), β, the velocity jumps of that
//   step's increment V1* = 2 (X/β) sin βd_B, V2* = 2 (Y/β) sin βd_B (band axes: along and across
//   the band; they vanish for the 2π/β convention since sin π = 0), centre ν, s, regions. The
//   final record (γ = band_gamma_stop, or the arrest) has V1* = V2* = 0; an arrest record has
//   β = thickness = NaN.
// - StepControl::adaptive: h starts at Δγ/16 and is halved (down to Δγ/64) when β changed by
//   more than 10 % over the last step, doubled (up to Δγ) when by less than 2 %.

BandEvolution band_evolution(const Model& model, const AnalysisOptions& opt,
                             const BifurcationCurve& curve, const Progress& progress) {
  validate(opt);  // the one check of the options (option_fields.cpp), also the scene's
  BandEvolution ev;
  const double R = model.params().R;
  const bool at_minimum = !opt.band_inclination_deg ||
                          *opt.band_inclination_deg == curve.minimum.inclination_deg;
  const double th_deg = at_minimum ? curve.minimum.inclination_deg : *opt.band_inclination_deg;
  if (!std::isfinite(th_deg))
    throw std::runtime_error("band evolution: the bifurcation curve has no minimum (no onset up to gamma = " +
                             fmt(curve.path_gamma_end) + ", path end: " + curve.path_end + ")");
  ev.inclination_deg = th_deg;
  const double theta = th_deg * kDeg;

  PathState onset;
  if (at_minimum) {
    if (!std::isfinite(curve.minimum.gamma))
      throw std::runtime_error("band evolution: the bifurcation curve has no onset");
    onset = curve.onset;
  } else {
    OnsetSearch search(model, opt);
    const Inclination inc(theta);
    const Onset o = search.robust(inc, search.onset_at(inc));
    if (!o.found)
      throw std::runtime_error("band evolution: no bifurcation at theta_B = " + fmt(th_deg) +
                               " deg up to gamma = " + fmt(opt.path_gamma_max));
    onset = o.state;
  }

  // Profile grid and accumulated fields.
  const int n = opt.profile_points;
  const double Yext = opt.profile_extent_diameters * 2.0 * R;
  const double nu0 = model.params().nu0;
  ev.y.resize(n);
  ev.omega.assign(n, 0.0);
  ev.q.assign(n, onset.q());
  ev.nu.assign(n, onset.ev.nu);
  for (int k = 0; k < n; ++k) ev.y[k] = (k == 0) ? 0.0 : Yext * k / (n - 1);

  const T2 Q = band_rotation(theta);
  const double s2 = std::sin(2.0 * theta), c2 = std::cos(2.0 * theta);
  const double g0 = onset.gamma(), gstop = opt.band_gamma_stop;
  double h = opt.step_control == StepControl::adaptive ? opt.band_dgamma / 16.0 : opt.band_dgamma;
  double beta_prev = kNaN;
  ev.status = "reached_gamma_stop";
  // The bound of the steps: given, or those needed at the smallest step (Δγ, or Δγ/64 when
  // adaptive) from the onset to the stop, plus 100 (each step adds h to γ up to rounding).
  const double h_min = opt.step_control == StepControl::adaptive ? opt.band_dgamma / 64.0 : opt.band_dgamma;
  const long max_steps =
      opt.limits.band_steps > 0
          ? opt.limits.band_steps
          : static_cast<long>(std::ceil(std::max(0.0, gstop - g0) / h_min)) + 100;

  for (long step = 0;; ++step) {
    const State& qc = ev.q[0];  // the centre: accumulated state at y = 0
    Evaluation e;
    try {
      e = model.evaluate(qc);
    } catch (const std::domain_error& err) {  // (3.23): void ratio out of the model's range
      ev.status = "void_ratio_limit";
      ev.message = err.what();
      break;
    }
    const double gamma = qc[0] - qc[3];
    BandStep rec{gamma, kNaN, kNaN, 0.0, 0.0, e.nu, e.s, e.regions, ev.omega};
    const BandTangent bt = band_tangent(e.s, e.J, theta, opt.spin);
    const Bifurcation bif = analyse(bt);
    const bool band = !bif.real_beta.empty() && std::isfinite(bif.real_beta.front());
    const double beta = band ? (bif.closed_form ? std::sqrt(bif.beta2) : bif.real_beta.front()) : kNaN;
    const double dB = opt.thickness == Thickness::pi_over_beta ? pi / (2.0 * beta) : pi / beta;
    if (band) {
      rec.beta = beta;
      rec.thickness_diameters = 2.0 * dB / (2.0 * R);
    }
    const bool done = gamma >= gstop - 1e-12 * std::max(1.0, std::abs(gstop));
    if (done || !band) {
      ev.steps.push_back(std::move(rec));
      if (!done) {
        ev.status = "arrested";
        ev.message = "beta^2 = " + fmt(bif.beta2) + " <= 0 at the centre at gamma = " + fmt(gamma) +
                     ": the band is arrested";
      }
      break;
    }
    if (step >= max_steps) {  // the bound: this state is the last record, the run says why
      ev.steps.push_back(std::move(rec));
      ev.status = "iteration_limit";
      ev.limit_hit = LimitHit{"band_steps", max_steps,
                              "band evolution at theta_B = " + fmt(th_deg) + " deg stopped at gamma = " + fmt(gamma) +
                                  " before band_gamma_stop = " + fmt(gstop)};
      ev.message = ev.limit_hit->message();
      break;
    }
    if (!bt.decoupled)
      throw std::runtime_error("band evolution: coupled tangent at the band centre (kappa = " + fmt(qc[4]) +
                               ", " + fmt(qc[5]) + ")");

    // Mode (X, Y, W) of M(β), scaled so that the centre γ grows by h.
    const Eigen::Vector3d mode = band_mode(bt, beta);
    const double dgamma_unit = -s2 * mode(0) - c2 * mode(1);
    if (!(std::abs(dgamma_unit) > 1e-12 * mode.norm()))
      throw std::runtime_error("band evolution: the band mode does not shear the centre (theta_B = " +
                               fmt(th_deg) + " deg, gamma = " + fmt(gamma) + ")");
    if (opt.step_control == StepControl::adaptive && std::isfinite(beta_prev)) {
      const double change = std::abs(beta - beta_prev) / beta;
      if (change > 0.1) h = std::max(0.5 * h, opt.band_dgamma / 64.0);
      if (change < 0.02) h = std::min(2.0 * h, opt.band_dgamma);
    }
    beta_prev = beta;
    const double hh = std::min(h, gstop - gamma);
    const double scale = hh / dgamma_unit;
    const double X = scale * mode(0), Yv = scale * mode(1), W = scale * mode(2);
    rec.V1 = 2.0 * (X / beta) * std::sin(beta * dB);
    rec.V2 = 2.0 * (Yv / beta) * std::sin(beta * dB);
    ev.steps.push_back(std::move(rec));

    for (int k = 0; k < n && ev.y[k] < dB; ++k) {
      const double cy = std::cos(beta * ev.y[k]), sy = std::sin(beta * ev.y[k]);
      const T2 Tb{Vec2{0.0, (X + W) * cy}, Vec2{-W * cy, Yv * cy}};  // Δε' (band axes)
      const Vec2 kb{0.0, -beta * W * sy};                          // Δκ' = (0, w')
      // Back to global axes: T_ab = Q_ia Q_jb T'_ij, κ_a = Q_ia κ'_i.
      State& q = ev.q[k];
      for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b) {
          double v = 0.0;
          for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) v += Q[i][a] * Q[j][b] * Tb[i][j];
          q[2 * a + b] += v;
        }
        q[4 + a] += Q[0][a] * kb[0] + Q[1][a] * kb[1];
      }
      ev.omega[k] += W * cy;
      ev.nu[k] = void_ratio(nu0, q[0], q[3]);  // (3.25)
    }
    if (progress && step % 20 == 0)
      progress(std::clamp((gamma - g0) / (gstop - g0), 0.0, 1.0),
               "band evolution: gamma = " + fmt(gamma));
  }
  if (progress) progress(1.0, "band evolution: " + ev.status);
  return ev;
}

}  // namespace gt
