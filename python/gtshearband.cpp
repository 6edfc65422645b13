// The Python module gtshearband: gt::Model's material-point API (gt/model.hpp) on NumPy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gt/model.hpp"
#include "runtime/analysis/validity.hpp"
#include "runtime/core/text.hpp"

namespace py = pybind11;

namespace {

using InArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Keyword values as ModelParams::set reads them: str as given, numbers through format_double (reads back as the same double, NaN and ±inf included).
gt::ModelParams params_from_kwargs(const py::kwargs& kw) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto& [key, value] : kw) {
    const std::string name = py::str(key);
    if (py::isinstance<py::str>(value)) {
      pairs.emplace_back(name, value.cast<std::string>());
    } else if (!py::isinstance<py::bool_>(value) && (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
                                                     py::hasattr(value, "__float__"))) {
      pairs.emplace_back(name, gt::format_double(value.cast<double>()));
    } else {
      throw py::type_error("parameter " + name + ": expected a number or a str, got " +
                           std::string(py::str(py::type::of(value).attr("__name__"))));
    }
  }
  return gt::params_from_text(pairs);
}

std::string state_text(const double* q) {
  std::ostringstream o;
  o << "q = [";
  for (int i = 0; i < 6; ++i) o << (i ? ", " : "") << gt::format_double(q[i]);
  o << "]";
  return o.str();
}

[[noreturn]] void raise_status(gt::Status st, const double* q, std::ptrdiff_t index) {
  std::string where = index < 0 ? "" : "state " + std::to_string(index) + " ";
  throw py::value_error(where + "(" + state_text(q) + "): " + gt::status_message(st) + " (status " +
                        std::to_string(static_cast<int>(st)) + ", " + gt::status_name(st) + ")");
}

int checked_threads(int threads) {
  if (threads < 0)
    throw py::value_error("threads = " + std::to_string(threads) +
                          " must be >= 0 (0: all hardware threads, 1: the calling thread)");
  return threads;
}

// q as (6,) or (n, 6); returns n, or -1 for a single state.
py::ssize_t points_of(const InArray& q) {
  if (q.ndim() == 1 && q.shape(0) == 6) return -1;
  if (q.ndim() == 2 && q.shape(1) == 6) return q.shape(0);
  std::string shape = "(";
  for (py::ssize_t d = 0; d < q.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(q.shape(d));
  throw py::value_error("q must have shape (6,) or (n, 6), got " + shape + (q.ndim() == 1 ? ",)" : ")"));
}

py::object evaluate(const gt::Model& m, const InArray& q, bool tangent, bool return_status, int threads) {
  checked_threads(threads);
  const py::ssize_t n = points_of(q);
  const bool single = n < 0;
  const py::ssize_t np = single ? 1 : n;
  py::array_t<double> s(single ? std::vector<py::ssize_t>{6} : std::vector<py::ssize_t>{np, 6});
  py::array_t<double> J;
  if (tangent) J = py::array_t<double>(single ? std::vector<py::ssize_t>{6, 6} : std::vector<py::ssize_t>{np, 6, 6});
  py::array_t<int> status(std::vector<py::ssize_t>{np});
  gt::Batch b;
  b.n = static_cast<std::size_t>(np);
  b.q = q.data();
  b.s = s.mutable_data();
  b.J = tangent ? J.mutable_data() : nullptr;
  b.status_code = status.mutable_data();
  b.threads = threads;
  gt::Status first;
  {
    py::gil_scoped_release release;
    first = m.evaluate_batch(b);
  }
  if (!return_status && first != gt::Status::ok) {
    const int* st = status.data();
    const py::ssize_t i = std::find_if(st, st + np, [](int v) { return v != 0; }) - st;
    raise_status(first, q.data() + 6 * i, single ? -1 : i);
  }
  py::object st = single ? py::object(py::int_(status.data()[0])) : py::object(status);
  if (tangent && return_status) return py::make_tuple(s, J, st);
  if (tangent) return py::make_tuple(s, J);
  if (return_status) return py::make_tuple(s, st);
  return s;
}

py::list regions(const gt::Model& m, const InArray& q) {
  if (points_of(q) >= 0) throw py::value_error("regions: q must have shape (6,)");
  // A few regions as a rule; when there are more, evaluate_point reports their number
  // (region_capacity) and the second call has room for all of them.
  std::vector<gt::Region> buf(16);
  gt::RegionBuffer rb{buf.data(), static_cast<int>(buf.size()), 0};
  double s[6];
  gt::Status st = m.evaluate_point(q.data(), s, nullptr, &rb);
  if (st == gt::Status::region_capacity) {
    buf.resize(static_cast<std::size_t>(rb.count));
    rb = {buf.data(), rb.count, 0};
    st = m.evaluate_point(q.data(), s, nullptr, &rb);
  }
  if (st != gt::Status::ok) raise_status(st, q.data(), -1);
  py::list out;
  // A law with a rolling limit: (from, to, mode, roll), roll "roll_stick" | "roll_plus" | "roll_minus".
  for (int i = 0; i < rb.count; ++i)
    out.append(m.has_rolling_limit() ? py::make_tuple(buf[i].from, buf[i].to, gt::mode_name(buf[i].mode),
                                                      gt::roll_mode_name(buf[i].roll))
                                     : py::make_tuple(buf[i].from, buf[i].to, gt::mode_name(buf[i].mode)));
  return out;
}

// The validity measure of runtime/analysis/validity.hpp (summary.json's max_overlap_over_R) at
// q (6,) or every row of q (n, 6): (overlap in R, its direction θ in [0, π)).
py::object largest_overlap(const gt::Model& m, const InArray& q) {
  const py::ssize_t n = points_of(q);
  auto at = [&](py::ssize_t i) {
    gt::State x;
    std::copy(q.data() + 6 * i, q.data() + 6 * i + 6, x.begin());
    return gt::largest_overlap(m.params(), x);
  };
  if (n < 0) {
    const gt::Overlap o = at(0);
    return py::make_tuple(o.over_R, o.theta);
  }
  py::array_t<double> over(n), theta(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const gt::Overlap o = at(i);
    over.mutable_data()[i] = o.over_R;
    theta.mutable_data()[i] = o.theta;
  }
  return py::make_tuple(over, theta);
}

// shearband's warning line for a run's largest overlap (the law's own measure named), from the
// numbers of summary.json's "validity"; "" when the overlap did not pass the threshold.
std::string overlap_warning_text(const gt::Model& m, double max_overlap, double gamma_at_max, double threshold,
                                 double first_gamma_over) {
  gt::ValidityExtremes e(threshold);
  e.max_overlap_over_R = max_overlap;
  e.gamma_at_max_overlap = gamma_at_max;
  e.first_gamma_over_threshold = threshold > 0 ? first_gamma_over : NAN;
  e.overlap_measure = gt::overlap_measure(m.params());
  return gt::overlap_warning_text(e, "");
}

py::dict params_dict(const gt::ModelParams& p) {
  py::dict d;
  for (const gt::ParamInfo& i : gt::param_info())  // as describe() lists them: the law's own
    if (gt::param_listed_under(i, p.law)) d[py::str(i.name)] = i.get(p);
  d["law"] = p.law;
  return d;
}

}  // namespace

PYBIND11_MODULE(gtshearband, mod) {
  mod.doc() =
      "The Gardiner & Tordesillas (2004) micropolar granular model at a material point.\n\n"
      "q = (eps11, eps12, eps21, eps22, kappa1, kappa2), s = (sigma11, sigma12, sigma21, sigma22,\n"
      "mu1, mu2), J[i, j] = ds_i/dq_j. Parameters by the names of the CLI's --set.";
  mod.attr("__version__") = GT_VERSION;

  py::enum_<gt::Status>(mod, "Status", py::arithmetic(), "Outcome of an evaluation (numbers of gt/material.h).")
      .value("ok", gt::Status::ok)
      .value("non_finite_input", gt::Status::non_finite_input)
      .value("void_ratio_out_of_range", gt::Status::void_ratio_out_of_range)
      .value("response_overflow", gt::Status::response_overflow)
      .value("iteration_limit", gt::Status::iteration_limit)
      .value("invalid_argument", gt::Status::invalid_argument)
      .value("region_capacity", gt::Status::region_capacity);

  mod.def(
      "status_message", [](int code) { return gt::status_message(static_cast<gt::Status>(code)); }, py::arg("code"),
      "One sentence for a status code; 'unknown status code' for a number that is none.");
  mod.def(
      "status_name", [](int code) { return gt::status_name(static_cast<gt::Status>(code)); }, py::arg("code"),
      "The name of a status code ('ok', 'non_finite_input', ...).");
  mod.attr("parameter_names") = gt::ModelParams::names();

  py::class_<gt::Model>(mod, "Model",
                        "The constitutive model with fixed parameters; immutable, shareable between threads.")
      .def(py::init([](const py::kwargs& kw) { return gt::Model(params_from_kwargs(kw)); }),
           "Model(**params): keyword parameters by the names of the CLI's --set (R, k_n, k_t, k_s,\n"
           "k_ns, mu, g, nu0, chi, f_initial, f_c, eta_r, E_p, nu_p, law), the paper's defaults for\n"
           "the rest; eta_r (law rolling_limit), E_p, nu_p (law hertz_mindlin) only with their law.\n"
           "Numbers or str: law='cohesive', f_initial='printed' | 'g_kn_R' (-g k_n R) | a number.\n"
           "Raises ValueError with the CLI's message for an unknown name or a value out of range.")
      .def("evaluate", &evaluate, py::arg("q"), py::kw_only(), py::arg("tangent") = true,
           py::arg("return_status") = false, py::arg("threads") = 1,
           "evaluate(q, *, tangent=True, return_status=False, threads=1)\n\n"
           "q of shape (6,) gives s (6,) and J (6, 6); q of shape (n, 6) gives s (n, 6) and\n"
           "J (n, 6, 6). Returns (s, J); s alone with tangent=False. A state that cannot be\n"
           "evaluated raises ValueError with the status message, unless return_status=True:\n"
           "then a status (int, or an int32 array of shape (n,); 0 = ok, see Status) is appended\n"
           "and s, J of points that are not ok are unspecified. threads: 1 the calling thread,\n"
           "0 all hardware threads, k at most that many (one per 64 points; results do not\n"
           "depend on it). The GIL is released during the evaluation.")
      .def("regions", &regions, py::arg("q"),
           "regions(q): the contact-mode regions at state q (6,): a list of (from, to, mode)\n"
           "with angles in rad covering [0, 2 pi) and mode 'none', 'slide+', 'slide-' or 'stick';\n"
           "for a law with a rolling limit (rolling_limit) (from, to, mode, roll), roll 'roll_stick',\n"
           "'roll_plus' or 'roll_minus'.")
      .def("largest_overlap", &largest_overlap, py::arg("q"),
           "largest_overlap(q) -> (overlap_over_R, theta)\n\n"
           "The project's validity measure (shearband's summary.json validity max_overlap_over_R,\n"
           "the CSV column overlap_over_R): the largest contact overlap over the directions at\n"
           "state q, in R, and a direction theta (rad, in [0, pi)) where it occurs. The law's own\n"
           "overlap: -f_n/(k_n R) under the linear normal law (3.1) (paper, cohesive,\n"
           "rolling_limit), the Hertz delta0 - du_n of LAWS.md 2 under hertz_mindlin; a closed\n"
           "form, nothing evaluated. q of shape (6,) gives two floats, (n, 6) two arrays (n,).")
      .def("overlap_warning_text", &overlap_warning_text, py::arg("max_overlap_over_R"),
           py::arg("gamma_at_max_overlap"), py::arg("overlap_warning"), py::arg("first_gamma_over_overlap_warning"),
           "overlap_warning_text(max_overlap_over_R, gamma_at_max_overlap, overlap_warning,\n"
           "first_gamma_over_overlap_warning) -> str\n\n"
           "shearband's warning (without 'shearband: warning: ') for a run whose largest overlap\n"
           "passed overlap_warning (the keys of summary.json's validity), naming this law's\n"
           "overlap; '' when overlap_warning is 0 (off) or first_gamma_over_overlap_warning is NaN.")
      .def_property_readonly(
          "params", [](const gt::Model& m) { return params_dict(m.params()); },
          "The parameters the law lists as a dict (f_initial as resolved, law as str).")
      .def("__repr__",
           [](const gt::Model& m) {
             std::string r = "gtshearband.Model(";
             for (const auto& [name, value] : m.params().describe())
               if (name != "f_initial_source") r += name + (name == "law" ? "='" + value + "', " : "=" + value + ", ");
             return r.substr(0, r.size() - 2) + ")";
           });
}
