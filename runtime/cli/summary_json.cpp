#include "runtime/cli/summary_json.hpp"
#include "runtime/core/law_kernels.hpp"
#include "runtime/scene/schema.hpp"

#include <charconv>
#include <cstdint>
#include <variant>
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
  return add_law_json(j, p);
}

Json& add_law_json(Json& j, const ModelParams& p) {
  // How the generator integrates this law (closed form or quadrature, and why), and the listed
  // parameters its kernels ignore (k_n, k_t under hertz_mindlin, LAWS.md §2).
  j.add("law_path", Json::str(find_law(p.law).path));
  Json unused = Json::arr();
  for (const auto& name : unused_parameters(p.law)) unused.push(Json::str(name));
  return j.add("unused_parameters", unused);
}

Json options_json(const Scene& sc) {
  const AnalysisOptions& a = sc.analysis;
  Json j = Json::obj();
  for (const auto& f : scene_analysis_fields()) {  // runtime/scene/schema.hpp: every [analysis] key
    const FieldValue v = f.get(sc);
    if (const auto* d = std::get_if<double>(&v)) j.add(f.name, Json::num(*d));
    else if (const auto* i = std::get_if<std::int64_t>(&v)) j.add(f.name, Json::num(static_cast<double>(*i)));
    else if (const auto* b = std::get_if<bool>(&v)) j.add(f.name, Json::boolean(*b));
    else if (const auto* t = std::get_if<std::string>(&v)) j.add(f.name, Json::str(*t));
    else j.add(f.name, Json::null());  // an unset optional key
  }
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
