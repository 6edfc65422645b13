#include "runtime/analysis/polar.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gt {

using std::numbers::pi;

ContactForce contact_force(const ModelParams& p, const State& q, double theta) {
  return Model(p).contact(q, theta);
}

PolarData polar_data(const ModelParams& p, const State& q, int points) {
  if (points < 1) throw std::invalid_argument("polar data: points must be >= 1");
  const Model model(p);
  PolarData d;
  d.samples.reserve(static_cast<size_t>(points));
  double w_all = 0, w_contact = 0, fn_sum = 0;
  for (int i = 0; i < points; ++i) {
    const double th = 2 * pi * i / points;
    const ContactForce c = model.contact(q, th);
    const double w = 1 + p.chi * std::cos(2 * th);  // fabric shape (2.4); N/(2π) cancels
    w_all += w;
    if (c.mode != Mode::none) {
      w_contact += w;
      fn_sum += w * c.f_n;
    }
    d.samples.push_back({th, c, 0, 0});
  }
  d.mean_fn = w_contact > 0 ? fn_sum / w_contact : NAN;
  d.contact_fraction = w_all > 0 ? w_contact / w_all : 0;
  for (auto& s : d.samples) {
    const bool contact = s.c.mode != Mode::none;
    s.fn_scaled = contact ? s.c.f_n / d.mean_fn : 0.0;
    s.ft_scaled = contact ? s.c.f_t / d.mean_fn : 0.0;
  }
  return d;
}

}  // namespace gt
