// shearband: the command-line interface.
//   shearband eval  --strain e11,e12,e21,e22 --curvature k1,k2 [--set name=value]...
//   shearband path  [--set name=value]... [--gamma-max G] [--steps N]
//   shearband run   [SCENE] [--out DIR] (runtime/cli/run.cpp)
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/biaxial.hpp"
#include "runtime/cli/run.hpp"
#include "runtime/model.hpp"

namespace {

// Shortest text that reads back as the same double (the project's one number formatter).
std::string num(double v) { return gt::format_double(v); }

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::vector<double> parse_list(const std::string& what, const std::string& text, size_t n) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(item, &used);
    } catch (...) {
      used = 0;
    }
    if (used == 0 || used != item.size())
      throw std::invalid_argument(what + ": '" + item + "' is not a number");
    v.push_back(x);
  }
  if (v.size() != n)
    throw std::invalid_argument(what + " needs " + std::to_string(n) + " comma-separated values, got " +
                                std::to_string(v.size()) + " ('" + text + "')");
  return v;
}

gt::ModelParams parse_params(const std::vector<std::string>& sets) {
  gt::ModelParams p;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--set expects name=value, got '" + s + "'");
    p.set(s.substr(0, eq), s.substr(eq + 1));
  }
  p.validate();
  return p;
}

std::string params_json(const gt::ModelParams& p) {
  std::string o = "{";
  bool first = true;
  for (const auto& [k, v] : p.describe()) {
    const bool is_text = (k == "law" || k == "f_initial_source");
    o += (first ? "" : ", ") + json_string(k) + ": " + (is_text ? json_string(v) : v);
    first = false;
  }
  return o + "}";
}

const char* kParamHelp =
    "Parameters (--set name=value; code names of MODEL.md section 2, paper defaults):\n"
    "  R=0.005 [m]  k_n=4e7 k_t=4e7 [N/m]  k_s=700 k_ns=700 [N m/rad]  mu=0.5  g=0.05\n"
    "  nu0=0.25  chi=0  f_initial (default (3.2) as printed: -g k_n R/(2 pi))\n"
    "  law=paper|cohesive  f_c=0 [N] (cohesive law: tensile strength of a contact)\n";

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "shearband: Gardiner & Tordesillas (2004) micropolar granular model and its shear-band "
      "analysis.\nState q = (e11, e12, e21, e22, k1, k2); tension positive."};
  app.require_subcommand(1);
  app.footer(std::string(kParamHelp) + gt::cli::scene_format_brief());

  auto* eval = app.add_subcommand("eval", "Evaluate stress, couple stress, tangent and contact regions at one state; prints JSON");
  std::string strain = "0,0,0,0", curvature = "0,0";
  std::vector<std::string> eval_sets;
  eval->add_option("--strain", strain, "e11,e12,e21,e22 (micropolar strain, non-symmetric)")->capture_default_str();
  eval->add_option("--curvature", curvature, "k1,k2 (curvature, 1/m)")->capture_default_str();
  eval->add_option("--set", eval_sets, "name=value, repeatable (see below)");
  eval->footer(kParamHelp);

  auto* path = app.add_subcommand("path", "Evaluate the model along the homogeneous biaxial path (sigma11 held); prints a table");
  std::vector<std::string> path_sets;
  double gamma_max = 0.02;
  int steps = 20;
  path->add_option("--set", path_sets, "name=value, repeatable (see below)");
  path->add_option("--gamma-max", gamma_max, "last shear strain gamma = e11 - e22, in (0, 1]")->capture_default_str();
  path->add_option("--steps", steps, "number of steps")->capture_default_str()->check(CLI::Range(1, 100000));
  path->footer(kParamHelp);

  gt::cli::RunArgs run_args;
  auto* run = gt::cli::add_run_subcommand(app, run_args);

  CLI11_PARSE(app, argc, argv);
  if (*run) return gt::cli::run_command(run_args);
  try {
    if (*eval) {
      const gt::ModelParams p = parse_params(eval_sets);
      const auto e = parse_list("--strain", strain, 4);
      const auto k = parse_list("--curvature", curvature, 2);
      const gt::Model model(p);
      const gt::Evaluation ev = model.evaluate({e[0], e[1], e[2], e[3], k[0], k[1]});
      // JSON has no NaN or infinity: an overflowing state is an error, not a malformed file.
      bool finite = true;
      for (int i = 0; i < 6; ++i) {
        finite &= std::isfinite(ev.s[i]);
        for (int j = 0; j < 6; ++j) finite &= std::isfinite(ev.J[i][j]);
      }
      if (!finite)
        throw std::runtime_error("the response at this state is not finite in double precision "
                                 "(stress, couple stress or tangent overflow); reduce the strain, curvature or parameters");
      std::string o = "{\n  \"stress\": [[" + num(ev.s[0]) + ", " + num(ev.s[1]) + "], [" + num(ev.s[2]) +
                      ", " + num(ev.s[3]) + "]],\n  \"couple_stress\": [" + num(ev.s[4]) + ", " + num(ev.s[5]) +
                      "],\n  \"tangent\": [";
      for (int i = 0; i < 6; ++i) {
        o += i ? ",\n              [" : "[";
        for (int j = 0; j < 6; ++j) o += (j ? ", " : "") + num(ev.J[i][j]);
        o += "]";
      }
      o += "],\n  \"void_ratio\": " + num(ev.nu) + ",\n  \"regions\": [";
      for (size_t i = 0; i < ev.regions.size(); ++i) {
        const auto& r = ev.regions[i];
        o += std::string(i ? ",\n              " : "") + "{\"from\": " + num(r.from) + ", \"to\": " + num(r.to) +
             ", \"mode\": " + json_string(gt::mode_name(r.mode)) + "}";
      }
      o += "],\n  \"parameters\": " + params_json(p) + "\n}\n";
      std::cout << o;
      return 0;
    }
    if (*path) {
      if (!(gamma_max > 0 && gamma_max <= 1))  // (NaN passes CLI11's range check)
        throw std::invalid_argument("--gamma-max = " + gt::format_double(gamma_max) + " must be in (0, 1]");
      const gt::ModelParams p = parse_params(path_sets);
      const gt::Model model(p);
      const gt::BiaxialPath bp(model);
      std::printf("# homogeneous biaxial path, sigma11 held at %.6g Pa; law %s, mu = %g, f_initial = %.6g N\n",
                  bp.sigma11_initial(), p.law.c_str(), p.mu, p.f_initial_resolved());
      std::printf("%12s %14s %14s %10s %14s %14s %14s %8s\n", "gamma", "e11", "e22", "nu", "sigma11",
                  "sigma22", "dsigma22/de22", "regions");
      gt::PathState st = bp.at_e22(0.0, 0.0);
      for (int i = 0; i <= steps; ++i) {
        const double g = gamma_max * i / steps;
        if (i) st = bp.at_gamma(g, st);
        std::printf("%12.6g %14.8g %14.8g %10.6f %14.8g %14.8g %14.8g %8zu\n", st.gamma(), st.e11, st.e22,
                    st.ev.nu, st.ev.s[0], st.ev.s[3], st.ev.J[3][3], st.ev.regions.size());
      }
      return 0;
    }
  } catch (const std::exception& ex) {
    std::cerr << "shearband: error: " << ex.what() << "\n";
    return 2;
  }
  return 0;
}
