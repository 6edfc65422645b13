// run_layer (layer_run.hpp).
#include "runtime/layer/layer_run.hpp"

#include "runtime/core/text.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gt::layer {

SpinReading resolve_spin(LayerSpin s, int analysis_spin) {
  switch (s) {
    case LayerSpin::none: return SpinReading::none;
    case LayerSpin::continuum: return SpinReading::continuum;
    case LayerSpin::cosserat: return SpinReading::cosserat;
    case LayerSpin::analysis: break;
  }
  if (analysis_spin == static_cast<int>(Spin::none)) return SpinReading::none;
  return analysis_spin == static_cast<int>(Spin::cosserat) ? SpinReading::cosserat : SpinReading::continuum;
}

namespace {
double band_value_at(const BandEvolution& b, double gamma, double BandStep::*v) {
  const auto& s = b.steps;
  // The layer's last γ may pass the common stop by rounding (a few ulp): read the end there.
  if (!s.empty() && std::abs(gamma - s.back().gamma) <= 1e-9) return s.back().*v;
  for (size_t i = 1; i < s.size(); ++i)
    if (s[i - 1].gamma <= gamma && gamma <= s[i].gamma) {
      const double t = s[i].gamma > s[i - 1].gamma ? (gamma - s[i - 1].gamma) / (s[i].gamma - s[i - 1].gamma) : 0.0;
      return s[i - 1].*v + t * (s[i].*v - s[i - 1].*v);
    }
  return NAN;
}
}  // namespace

double band_thickness_at(const BandEvolution& b, double gamma) {
  return band_value_at(b, gamma, &BandStep::thickness_diameters);
}

double band_moment_residual_at(const BandEvolution& b, double gamma) {
  return band_value_at(b, gamma, &BandStep::moment_residual);
}

double band_moment_residual_max(const BandEvolution& b) {
  double m = NAN;
  for (const auto& s : b.steps)
    if (std::isfinite(s.moment_residual) && !(s.moment_residual <= m)) m = s.moment_residual;
  return m;
}

LayerRun run_layer(const ModelParams& mp, const AnalysisOptions& ao_in, const LayerSpec& spec, const MarchOptions& extra) {
  LayerRun run;
  Model model(mp);
  AnalysisOptions ao = ao_in;
  const SpinReading reading = resolve_spin(spec.spin, static_cast<int>(ao_in.spin));
  run.spin = reading;
  const std::optional<Spin> aspin = analysis_spin(reading);
  if (aspin) ao.spin = *aspin;  // θ_B and onset from the analysis of the layer's own reading
  const double D = 2.0 * mp.R;
  run.diameter = D;
  double theta_deg = 0, onset = NAN;
  std::vector<PathState> path;
  if (ao.band_inclination_deg) {
    // the curve at one inclination gives its onset
    AnalysisOptions a1 = ao;
    a1.scan_from_deg = a1.scan_to_deg = *ao.band_inclination_deg;
    BifurcationCurve c = bifurcation_curve(model, a1);
    theta_deg = *ao.band_inclination_deg;
    onset = c.points.front().gamma;  // the onset at θ_B itself (the minimiser may move off it)
    run.theta_source = "band_inclination_deg";
  } else {
    BifurcationCurve c = bifurcation_curve(model, ao);
    theta_deg = c.minimum.inclination_deg;
    onset = c.minimum.gamma;
    run.theta_source = std::string("analysis minimum (spin ") + spin_reading_name(reading) + ")";
    ao.band_inclination_deg = theta_deg;
  }
  run.theta_B_deg = theta_deg;
  run.analysis_onset_gamma = onset;
  if (!spec.start_gamma && !std::isfinite(onset))
    throw std::runtime_error("the analysis finds no onset at theta_B = " + format_double(theta_deg) +
                             " deg up to path_gamma_max; give [layer] start_gamma");
  run.start_gamma = spec.start_gamma ? *spec.start_gamma : onset - spec.start_margin;
  if (!(run.start_gamma >= 0) || run.start_gamma >= spec.gamma_stop)
    throw std::invalid_argument("layer start_gamma = " + format_double(run.start_gamma) + " is outside [0, gamma_stop = " +
                                format_double(spec.gamma_stop) + ")");
  BiaxialPath bp(model, ao.lateral, ao.limits);
  PathState near;
  // March to the start state in steps (at_gamma needs a nearby state).
  const int nsub = std::max(1, int(std::ceil(run.start_gamma / 0.01)));
  for (int i = 1; i <= nsub; ++i) near = bp.at_gamma(run.start_gamma * i / nsub, near);
  // Mesh and materials.
  run.H = spec.H_diameters * D;
  Mesh mesh = graded_mesh(run.H, spec.h_diameters * D, spec.zone_diameters * D, spec.grading, spec.h_max_diameters * D);
  run.elements = mesh.elements();
  run.h_min = mesh.x[mesh.central_element() + 1] - mesh.x[mesh.central_element()];
  auto base = std::make_unique<MicromechanicalMaterial>(mp);
  ModelParams mi = mp;
  mi.nu0 = mp.nu0 * (1.0 + spec.imperfection);  // its range: the Model constructor's check
  auto weak = std::make_unique<MicromechanicalMaterial>(mi);
  Problem p;
  p.mesh = mesh;
  p.theta_B = theta_deg * std::numbers::pi / 180.0;
  p.q0 = near.q();
  p.spin = reading;
  p.omega_bc = spec.omega_bc;
  const int ce = mesh.central_element();
  for (int e = 0; e < mesh.elements(); ++e) {
    const double yc = 0.5 * (mesh.x[e] + mesh.x[e + 1]);
    const bool in = e == ce || std::abs(yc) < 0.5 * spec.imperfection_width_diameters * D;
    p.material.push_back(in && spec.imperfection != 0 ? weak.get() : base.get());
  }
  Layer L(p);
  MarchOptions mo = extra;
  mo.control = spec.control;
  mo.loading = spec.loading;
  mo.gamma_stop = spec.gamma_stop;
  mo.diameter = D;
  mo.dgamma = spec.dgamma;
  mo.max_cuts = spec.max_cuts;
  mo.max_steps = spec.max_steps;
  mo.newton.max_iterations = spec.newton_iterations;
  mo.profile_gammas.clear();
  for (int i = 0; i < spec.profiles; ++i)
    mo.profile_gammas.push_back(spec.profiles == 1 ? spec.gamma_stop
                                                   : run.start_gamma + (spec.gamma_stop - run.start_gamma) * i / (spec.profiles - 1));
  const Model* mbase = &base->model();
  const Model* mweak = &weak->model();
  auto contact = [&](const State& q, int e) -> double {
    const Model* m = p.material[e] == weak.get() ? mweak : mbase;
    Region buf[64];
    RegionBuffer rb{buf, 64, 0};
    double s[6];
    if (m->evaluate_point(q.data(), s, nullptr, &rb) != Status::ok || rb.count > 64) return NAN;
    double c = 0;
    for (int i = 0; i < rb.count; ++i)
      if (buf[i].mode != Mode::none) c += buf[i].to - buf[i].from;
    return c / (2.0 * std::numbers::pi);
  };
  mo.validity = [&](const State& q, int e) -> Validity {
    const Model* m = p.material[e] == weak.get() ? mweak : mbase;
    Region buf[64];
    RegionBuffer rb{buf, 64, 0};
    double s[6];
    PointInfo info;
    if (m->evaluate_point(q.data(), s, nullptr, &rb, &info) != Status::ok || rb.count > 64)
      return {};
    return validity_at(m->params(), q, std::vector<Region>(buf, buf + rb.count), info.nu);
  };
  const auto t0 = std::chrono::steady_clock::now();
  run.march = march(L, mo, contact);
  run.seconds_march = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (spec.compare_band_m0 && aspin) {
    try {
      AnalysisOptions ab = ao;
      ab.band_gamma_stop = spec.gamma_stop;
      ab.scan_from_deg = ab.scan_to_deg = theta_deg;
      BifurcationCurve c = bifurcation_curve(model, ab);
      run.band = band_evolution(model, ab, c);
    } catch (const std::exception& e) {
      run.band_error = e.what();
    }
  }
  return run;
}

}  // namespace gt::layer
