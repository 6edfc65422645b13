// Path following of the layer (march.hpp).
#include "runtime/layer/march.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace gt::layer {

std::optional<Spin> analysis_spin(SpinReading s) {
  switch (s) {
    case SpinReading::continuum: return Spin::continuum;
    case SpinReading::cosserat: return Spin::cosserat;
    case SpinReading::none: return Spin::none;
  }
  return std::nullopt;
}

double peak_width(const std::vector<double>& y, const std::vector<double>& v, double frac, double lo, double hi) {
  const size_t n = v.size();
  if (n == 0) return NAN;
  size_t ip = 0;
  for (size_t i = 1; i < n; ++i)
    if (v[i] > v[ip]) ip = i;
  const double level = frac * v[ip];
  if (!(v[ip] > 0)) return NAN;
  size_t r = ip;
  while (r + 1 < n && v[r + 1] >= level) ++r;
  size_t l = ip;
  while (l > 0 && v[l - 1] >= level) --l;
  double yr = hi, yl = lo;
  if (r + 1 < n) yr = y[r] + (y[r + 1] - y[r]) * (v[r] - level) / (v[r] - v[r + 1]);
  if (l > 0) yl = y[l] - (y[l] - y[l - 1]) * (v[l] - level) / (v[l] - v[l - 1]);
  return yr - yl;
}

namespace {

// The Gauss point (reference coordinate) of quadrature point i: three per element, as layer.cpp.
double gauss_xi(size_t i) { return (int(i % 3) - 1) * 0.7745966692414834; }

struct Context {
  Layer& L;
  const MarchOptions& o;
  double H, diameter, Ty, scale;
};

void fill_record(Context& c, const std::vector<double>& u, double Tx, StepRecord& rec, bool have_rate) {
  Layer& L = c.L;
  const auto& P = L.problem();
  const auto& last = L.last();
  const auto& qp = L.qpoints();
  rec.U = u[top_ux(L)];
  rec.V = u[top_uy(L)];
  rec.V2 = vertical_jump(L, u);
  rec.Tx = Tx;
  rec.Ty = c.Ty;
  std::vector<double> y(qp.size()), rate(qp.size());
  double mean = 0;
  for (size_t i = 0; i < qp.size(); ++i) {
    y[i] = qp[i].y;
    rate[i] = last[i].g[0] - qp[i].g_start[0];
    mean += qp[i].w * rate[i];
  }
  mean /= c.H;
  const int ce = P.mesh.central_element();
  // Both measures are taken on the fields oriented by their sign at the centre (the band): the
  // layer outside the band unloads, so the increment there has the opposite sign.
  if (have_rate) {
    const double centre = rate[3 * ce + 1], sg = centre < 0 ? -1.0 : 1.0;
    for (double& v : rate) v *= sg;
    rec.thickness_rate = peak_width(y, rate, 0.5, P.mesh.x.front(), P.mesh.x.back()) / c.diameter;
    rec.rate_ratio = centre / mean;
  }
  std::vector<double> yn(L.nodes()), om(L.nodes());
  const double sw = u[3 * (2 * ce + 1) + 2] < 0 ? -1.0 : 1.0;  // ω at the centre node
  for (int n = 0; n < L.nodes(); ++n) {
    yn[n] = L.node_y(n);
    om[n] = sw * u[3 * n + 2];
  }
  rec.thickness_omega = peak_width(yn, om, 0.1, P.mesh.x.front(), P.mesh.x.back()) / c.diameter;
  if (c.o.validity)
    for (size_t i = 0; i < qp.size(); ++i) {
      const int e = int(i / 3);
      const Validity v = c.o.validity(L.q_of(L.g_at(u, e, gauss_xi(i))), e);
      rec.validity = i == 0 ? v : worst(rec.validity, v);
    }
  // Centre state: γ and the analysis of the same reading there.
  const State q = L.q_of(L.g_at(u, ce, 0.0));
  rec.gamma = q[0] - q[3];
  rec.nu_centre = P.material[ce]->void_ratio(q.data());
  if (auto spin = analysis_spin(P.spin)) {
    Response s;
    Tangent J;
    if (P.material[ce]->evaluate(q.data(), s.data(), &J[0][0], nullptr) == Status::ok) {
      const Bifurcation b = analyse(s, J, P.theta_B, *spin);
      rec.beta2 = b.beta2;
      if (b.beta2 > 0) rec.pi_over_beta = std::numbers::pi / std::sqrt(b.beta2) / c.diameter;
    }
  }
}

// The moment rows of the residual at u: over the traction scale, and over the rows' own size
// ∫ |σ_xy − σ_yx| |N_i| dy (the analogue of moment_residual.hpp's normalisation of the §5 procedure).
void moment_rows_residual(Context& c, const std::vector<double>& u, StepRecord& rec) {
  std::vector<double> F;
  std::vector<int> fixed = fixed_dofs(c.L);
  if (c.L.residual(u, F, nullptr) != Status::ok) {
    rec.moment_residual = rec.moment_residual_relative = NAN;
    return;
  }
  const auto& last = c.L.last();
  const auto& qp = c.L.qpoints();
  std::vector<double> size(c.L.nodes(), 0.0);
  for (size_t i = 0; i < qp.size(); ++i) {
    const int e = int(i / 3);
    const double xi = gauss_xi(i);
    const double N[3] = {0.5 * xi * (xi - 1.0), 1.0 - xi * xi, 0.5 * xi * (xi + 1.0)};
    for (int a = 0; a < 3; ++a) size[2 * e + a] += qp[i].w * std::abs(last[i].r[2]) * std::abs(N[a]);
  }
  double m = 0, mr = 0, smax = 0;
  for (double v : size) smax = std::max(smax, v);
  for (int n = 0; n < c.L.nodes(); ++n) {
    const int i = 3 * n + 2;
    if (std::find(fixed.begin(), fixed.end(), i) != fixed.end()) continue;
    m = std::max(m, std::abs(F[i]));
    // a row whose couple term is at rounding level (the uniform start) is measured against the largest
    mr = std::max(mr, std::abs(F[i]) / std::max(size[n], 1e-9 * smax + 1e-300));
  }
  rec.moment_residual = m / c.scale;
  rec.moment_residual_relative = mr;
}

Profile make_profile(Context& c, const std::vector<double>& u, double gamma, const ContactFraction& contact) {
  Layer& L = c.L;
  Profile p;
  p.gamma = gamma;
  for (int n = 0; n < L.nodes(); ++n) {
    p.y_node.push_back(L.node_y(n));
    p.ux.push_back(u[3 * n]);
    p.uy.push_back(u[3 * n + 1]);
    p.omega.push_back(u[3 * n + 2]);
  }
  const auto& qp = L.qpoints();
  for (size_t i = 0; i < qp.size(); ++i) {
    const int e = int(i / 3);
    const auto g = L.g_at(u, e, gauss_xi(i));
    const State q = L.q_of(g);
    p.y_qp.push_back(qp[i].y);
    p.omega_qp.push_back(g[2]);
    p.q.push_back(q);
    p.nu.push_back(L.problem().material[e]->void_ratio(q.data()));
    p.contact_fraction.push_back(contact ? contact(q, e) : NAN);
  }
  return p;
}

}  // namespace

MarchResult march(Layer& L, const MarchOptions& o, const ContactFraction& contact) {
  MarchResult res;
  const auto& P = L.problem();
  const double H = P.mesh.x.back() - P.mesh.x.front();
  std::vector<double> u(L.ndof(), 0.0), F;
  // Start state: uniform q0; T_y = σ'_yy there (outermost element: the unperturbed material).
  if (L.residual(u, F, nullptr) != Status::ok) {
    res.status = "step_failed";
    res.message = "the start state cannot be evaluated";
    return res;
  }
  const Evaluated& e0 = L.last().front();
  const double scale = std::max({std::abs(e0.sxx), std::abs(e0.syy), std::abs(e0.sxy), 1e-300});
  Context c{L, o, H, o.diameter, e0.syy, scale};
  L.begin_step_from_last();
  const bool vert = o.loading == Loading::vertical;
  const double cth = std::cos(P.theta_B), sth = std::sin(P.theta_B);
  LoadLevel load{o.control, 0.0, c.Ty, scale, o.loading, e0.sxy * cth - e0.syy * sth};
  double Ty = c.Ty;  // held (tangential) or found (vertical)
  std::vector<std::pair<int, double>> cg;
  double gamma0 = 0;
  L.centre_gamma_functional(cg, gamma0);
  // Jump control steps U = γ·H in the direction that raises the centre γ: dγ/du_x′ =
  // B_11 − B_22 of the u_x′ column = −sin 2θ_B (layer.cpp).
  const auto B = L.B();
  const double dgdu = B[0 * 4 + 0] - B[3 * 4 + 0];
  // Vertical: Δ2 < 0 shortens the layer along X2 (ε22 falls by cos θ_B·Δ2/H in a uniform layer).
  const double unit = o.control != Control::jump ? 1.0 : vert ? -H : (dgdu < 0 ? -H : H);
  double target = o.control == Control::jump ? 0.0 : gamma0;
  double Tx = e0.sxy;
  size_t next_profile = 0;
  auto record_profiles = [&](double gamma) {
    while (next_profile < o.profile_gammas.size() && gamma >= o.profile_gammas[next_profile] - 1e-12) {
      res.profiles.push_back(make_profile(c, u, gamma, contact));
      ++next_profile;
    }
  };
  // Level 0: the imperfection equilibrated at the start load.
  {
    load.target = target;
    NewtonResult nr = solve_level(L, u, Tx, load, o.newton, &Ty);
    if (!nr.converged) {
      res.status = "step_failed";
      res.message = "the start level did not converge: " + nr.why;
      return res;
    }
    StepRecord rec;
    rec.newton = nr.iterations;
    rec.residual = nr.residual;
    fill_record(c, u, Tx, rec, false);
    rec.Ty = Ty;
    moment_rows_residual(c, u, rec);
    L.residual(u, F, nullptr);  // last() back at u
    L.begin_step_from_last();
    res.steps.push_back(rec);
    res.newton_total += nr.iterations;
    record_profiles(rec.gamma);
  }
  std::vector<double> du_last(L.ndof(), 0.0);
  double dTx_last = 0, dTy_last = 0, step_last = 0;
  double step = o.dgamma * unit;
  // The smallest step: the halvings are counted from the nominal step, not per step. A count per
  // step lets the step shrink without a floor over consecutive hard steps (each may halve again),
  // so the march crawls at rounding-size steps that "converge" without moving, up to max_steps.
  const double nominal = o.dgamma * std::abs(unit), step_floor = std::ldexp(nominal, -o.max_cuts);
  int easy = 0, load_sign = 0;
  for (long n = 1;; ++n) {
    const double gamma_now = res.steps.back().gamma;
    if (gamma_now >= o.gamma_stop - 1e-12) { res.status = "reached_gamma_stop"; break; }
    if (o.interrupted && *o.interrupted) { res.status = "interrupted"; res.message = "interrupted at gamma = " + std::to_string(gamma_now); break; }
    if (n > o.max_steps) {
      res.status = "iteration_limit";
      res.message = "iteration limit: layer_steps reached its bound of " + std::to_string(o.max_steps) + " steps at gamma = " + std::to_string(gamma_now);
      break;
    }
    if (o.control == Control::centre_gamma) step = std::min(step, o.gamma_stop - target);
    // (jump control: the march stops at the first step whose centre γ reaches gamma_stop)
    int cuts = 0;
    NewtonResult nr;
    std::vector<double> ut;
    double Txt = 0, Tyt = 0;
    for (;;) {
      ut = u;
      Txt = Tx;
      Tyt = Ty;
      if (step_last != 0) {  // secant predictor from the last increment
        const double f = step / step_last;
        for (int i = 0; i < L.ndof(); ++i) ut[i] += f * du_last[i];
        Txt += f * dTx_last;
        Tyt += f * dTy_last;
      }
      load.target = target + step;
      nr = solve_level(L, ut, Txt, load, o.newton, &Tyt);
      if (nr.converged) break;
      if (0.5 * std::abs(step) < step_floor) break;  // (a step clipped at gamma_stop below the floor: tried once)
      ++cuts;
      step *= 0.5;
      easy = 0;
    }
    if (!nr.converged) {
      char what[200];
      std::snprintf(what, sizeof what,
                    "no converged step at gamma = %.9g (step %ld): the last step tried, %.6g%s, is not halved "
                    "below dgamma/2^max_cuts = %.6g (max_cuts = %d): ",
                    gamma_now, n, std::abs(step / unit), o.control == Control::jump ? " in U/H" : "",
                    step_floor / std::abs(unit), o.max_cuts);
      res.status = "step_failed";
      res.message = what + nr.why;
      break;
    }
    for (int i = 0; i < L.ndof(); ++i) du_last[i] = ut[i] - u[i];
    dTx_last = Txt - Tx;
    dTy_last = Tyt - Ty;
    step_last = step;
    target += step;
    u = ut;
    Tx = Txt;
    Ty = Tyt;
    StepRecord rec;
    rec.newton = nr.iterations;
    rec.cuts = cuts;
    rec.residual = nr.residual;
    fill_record(c, u, Tx, rec, true);
    rec.Ty = Ty;
    // The loading direction of the jump is that of the first step; a later step against it is a
    // snap-back (the band softens and the layer outside it unloads, LAYER.md §3).
    const double dU = vert ? rec.V2 - res.steps.back().V2 : rec.U - res.steps.back().U;
    if (load_sign == 0 && dU != 0) load_sign = dU > 0 ? 1 : -1;
    rec.snap_back = load_sign * dU < 0;
    res.newton_total += nr.iterations;
    res.newton_max = std::max(res.newton_max, nr.iterations);
    res.cuts_total += cuts;
    if (rec.snap_back && std::isnan(res.snap_back_gamma)) res.snap_back_gamma = rec.gamma;
    if (std::isnan(res.onset_gamma) && rec.thickness_rate < 0.5 * H / o.diameter) res.onset_gamma = rec.gamma;
    L.begin_step_from_last();  // the last residual() call was at the converged u
    rec.moment_residual = NAN;
    res.steps.push_back(rec);
    record_profiles(rec.gamma);
    if (o.progress) o.progress((rec.gamma - res.steps.front().gamma) / std::max(o.gamma_stop - res.steps.front().gamma, 1e-300),
                               "gamma " + std::to_string(rec.gamma));
    // Step growth back towards the nominal step after easy levels.
    if (nr.iterations <= 4 && ++easy >= 2 && std::abs(step) < nominal) {
      step = std::copysign(std::min(2 * std::abs(step), nominal), step);
      easy = 0;
    }
  }
  if (!res.steps.empty()) {
    res.final_residual = res.steps.back().residual;
    moment_rows_residual(c, u, res.steps.back());
  }
  res.u = u;
  res.material_calls = L.material_calls();
  res.material_seconds = L.material_seconds();
  return res;
}

}  // namespace gt::layer
