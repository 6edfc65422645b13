#include "runtime/cli/summary_json.hpp"

#include <charconv>
#include <system_error>

namespace gt {

Json params_json(const ModelParams& p, const Scene& sc) {
  Json j = Json::obj();
  for (const auto& [k, v] : p.describe()) {
    double x = 0;
    const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
    const bool number = r.ec == std::errc() && r.ptr == v.data() + v.size() && !v.empty();
    j.add(k, number ? Json::num(x) : Json::str(v));  // law, f_initial_source and any other text
  }
  j.add("f_initial_spec", Json::str(sc.f_initial.text()));
  return j;
}

Json options_json(const Scene& sc) {
  const AnalysisOptions& a = sc.analysis;
  Json j = Json::obj();
  j.add("spin", Json::str(spin_name(a.spin)))
      .add("thickness", Json::str(thickness_name(a.thickness)))
      .add("lateral", Json::str(lateral_name(a.lateral)))
      .add("step_control", Json::str(step_control_name(a.step_control)))
      .add("scan_from_deg", Json::num(a.scan_from_deg))
      .add("scan_to_deg", Json::num(a.scan_to_deg))
      .add("scan_step_deg", Json::num(a.scan_step_deg))
      .add("path_dgamma", Json::num(a.path_dgamma))
      .add("path_gamma_max", Json::num(a.path_gamma_max))
      .add("onset_tol", Json::num(a.onset_tol))
      .add("inclination_tol_deg", Json::num(a.inclination_tol_deg))
      .add("band_inclination_deg", a.band_inclination_deg ? Json::num(*a.band_inclination_deg) : Json::null())
      .add("band", Json::boolean(sc.band))
      .add("band_dgamma", Json::num(a.band_dgamma))
      .add("band_gamma_stop", Json::num(a.band_gamma_stop))
      .add("profile_points", Json::num(a.profile_points))
      .add("profile_extent_diameters", Json::num(a.profile_extent_diameters))
      .add("polar", Json::boolean(sc.polar))
      .add("polar_points", Json::num(sc.polar_points));
  const IterationLimits& l = a.limits;
  Json lim = Json::obj();
  lim.add("path_newton", Json::num(l.path_newton))
      .add("path_secant", Json::num(l.path_secant))
      .add("onset_brent", Json::num(l.onset_brent))
      .add("onset_bisection", Json::num(l.onset_bisection))
      .add("minimiser", Json::num(l.minimiser))
      .add("band_steps", l.band_steps > 0 ? Json::num(static_cast<double>(l.band_steps)) : Json::str("auto"));
  j.add("iteration_limits", lim);
  return j;
}

Json polar_json(const PolarData& d, const std::string& file) {
  Json j = Json::obj();
  double w[4] = {0, 0, 0, 0};
  for (const auto& s : d.samples) w[static_cast<int>(s.c.mode)] += 1.0;
  const double n = d.samples.empty() ? 1.0 : static_cast<double>(d.samples.size());
  Json modes = Json::obj();
  for (Mode m : {Mode::none, Mode::slide_plus, Mode::slide_minus, Mode::stick})
    modes.add(mode_name(m), Json::num(w[static_cast<int>(m)] / n));
  j.add("mean_fn", Json::num(d.mean_fn)).add("contact_fraction", Json::num(d.contact_fraction)).add("direction_fraction", modes);
  if (!file.empty()) j.add("file", Json::str(file));
  return j;
}

}  // namespace gt
