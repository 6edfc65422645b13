// shearband: the command-line interface.
//   shearband eval  --strain e11,e12,e21,e22 --curvature k1,k2 [--set name=value]...
//                   [--method M] [--batch FILE] [--no-tangent] [--output FILE]
//   shearband path  [--set name=value]... [--gamma-max G] [--steps N]
//   shearband run   [SCENE] [--out DIR] (runtime/cli/run.cpp)
//   shearband layer [SCENE] [--out DIR] (runtime/cli/layer_cmd.cpp)
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/analysis/biaxial.hpp"
#include "runtime/cli/layer_cmd.hpp"
#include "runtime/cli/run.hpp"
#include "runtime/cli/summary_json.hpp"
#include "runtime/core/law_kernels.hpp"
#include "runtime/core/text.hpp"
#include "runtime/methods/evaluate_method.hpp"
#include "gt/model.hpp"
#include "runtime/io/atomic_file.hpp"
#include "runtime/io/json.hpp"
#include "runtime/scene/schema.hpp"

namespace {

using gt::Json;

// One number of a list; `what` names where it came from. Throws std::invalid_argument.
double parse_number(const std::string& what, const std::string& item) {
  double x = 0;
  switch (gt::parse_double(item, x)) {
    case gt::ParseStatus::ok: return x;
    case gt::ParseStatus::out_of_range:
      throw std::invalid_argument(what + " '" + item + "' is out of range: " + gt::double_range_rule(item));
    case gt::ParseStatus::not_a_number: break;
  }
  throw std::invalid_argument(what + " '" + item + "' is not a number");
}

std::vector<double> parse_list(const std::string& what, const std::string& text, size_t n) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(parse_number(what + ":", item));
  if (v.size() != n)
    throw std::invalid_argument(what + " needs " + std::to_string(n) + " comma-separated values, got " +
                                std::to_string(v.size()) + " ('" + text + "')");
  return v;
}

// --set name=value pairs as the C ABI and Python give them (gt::params_from_text, f_initial's
// readings included); their ranges are the Model constructor's check.
gt::ModelParams parse_params(const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--set expects name=value, got '" + s + "'");
    pairs.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  return gt::params_from_text(pairs);
}

// The parameters as ModelParams::describe gives them: its numbers (shortest round-trip text,
// read back exactly) as numbers, law and f_initial_source as text.
Json params_json(const gt::ModelParams& p) {
  Json o = Json::obj();
  for (const auto& [k, v] : p.describe()) {
    double x = 0;
    const bool is_text = (k == "law" || k == "f_initial_source");
    if (!is_text) std::from_chars(v.data(), v.data() + v.size(), x);
    o.add(k, is_text ? Json::str(v) : Json::num(x));
  }
  return gt::add_law_json(o, p);
}

// One state from a --batch line: six numbers separated by blanks and/or commas.
gt::State parse_batch_line(const std::string& file, int line_no, const std::string& line) {
  std::string t = line;
  for (char& c : t)
    if (c == ',' || c == '\t' || c == '\r') c = ' ';
  std::stringstream ss(t);
  std::vector<std::string> fields;
  for (std::string f; ss >> f;) fields.push_back(f);
  const std::string where = "--batch " + file + " line " + std::to_string(line_no);
  if (fields.size() != 6)
    throw std::invalid_argument(where + ": expected 6 numbers (e11 e12 e21 e22 k1 k2), got " +
                                std::to_string(fields.size()) + " ('" + line + "')");
  gt::State q{};
  for (int i = 0; i < 6; ++i) q[i] = parse_number(where + ": field " + std::to_string(i + 1), fields[i]);
  return q;
}

struct BatchState {
  int line;
  gt::State q;
};

// Every state of a batch file ("-": standard input), read and checked before any evaluation so
// that a malformed file produces no output at all. Blank lines and '#' comments are skipped.
std::vector<BatchState> read_batch(const std::string& file) {
  std::ifstream in;
  if (file != "-") {
    in.open(file);
    if (!in) throw std::invalid_argument("--batch " + file + ": cannot open the file");
  }
  std::istream& src = file == "-" ? std::cin : in;
  std::vector<BatchState> states;
  std::string line;
  for (int n = 1; std::getline(src, line); ++n) {
    const auto hash = line.find('#');
    const std::string body = line.substr(0, hash);
    if (body.find_first_not_of(" \t\r,") == std::string::npos) continue;
    states.push_back({n, parse_batch_line(file, n, body)});
  }
  if (states.empty()) throw std::invalid_argument("--batch " + file + ": no states (one per line: e11 e12 e21 e22 k1 k2)");
  return states;
}

bool all_finite(const gt::MethodResult& r, bool with_tangent) {
  bool finite = true;
  for (int i = 0; i < 6; ++i) {
    finite &= std::isfinite(r.s[i]);
    for (int j = 0; j < 6 && with_tangent; ++j) finite &= std::isfinite(r.J[i][j]);
  }
  return finite;
}

// A JSON array of the n numbers at v.
Json numbers(const double* v, int n) {
  Json a = Json::arr();
  for (int i = 0; i < n; ++i) a.push(Json::num(v[i]));
  return a;
}

// The result of one state: stress, couple stress, tangent, void ratio, integrand calls.
void add_result(Json& o, const gt::MethodResult& r, bool with_tangent) {
  o.add("stress", Json::arr().push(numbers(&r.s[0], 2)).push(numbers(&r.s[2], 2)))
      .add("couple_stress", numbers(&r.s[4], 2));
  if (with_tangent) {
    Json t = Json::arr();
    for (int i = 0; i < 6; ++i) t.push(numbers(r.J[i].data(), 6));
    o.add("tangent", t);
  }
  o.add("void_ratio", Json::num(r.nu));
  if (r.integrand_calls > 0)
    o.add("integrand_calls", Json::integer(r.integrand_calls)).add("converged", Json::boolean(r.converged));
}

// The layout of one evaluated state: a member a line, the rows of the tangent and the regions
// each on a line of their own aligned under the first, "converged" beside "integrand_calls".
std::string eval_text(const Json& o) {
  std::string t = "{";
  bool first = true;
  for (const auto& [k, v] : o.members()) {
    t += k == "converged" ? ", " : first ? "\n  " : ",\n  ";
    first = false;
    const std::string key = gt::json_quote(k) + ": ";
    t += key;
    if (k == "tangent" || k == "regions") {
      const std::string align = ",\n" + std::string(2 + key.size() + 1, ' ');
      t += "[";
      for (size_t i = 0; i < v.elements().size(); ++i) t += (i ? align : "") + v.elements()[i].compact();
      t += "]";
    } else {
      t += v.compact();
    }
  }
  return t + "\n}\n";
}

const char* kMethodHelp =
    "Methods (--method; all integrate the same generated pointwise law):\n"
    "  closed-form          generated region kernels; the kappa = 0, chi = 0 variant where it applies (default)\n"
    "  closed-form-general  generated general kernels only\n"
    "  gauss-kronrod[:TOL]  adaptive Gauss-Kronrod 15 on each contact region, TOL in [1e-16, 0.1] (1e-10)\n"
    "  tanh-sinh[:TOL]      tanh-sinh on each contact region, TOL in [1e-16, 0.1] (1e-10)\n"
    "  fixed[:N]            N equally spaced directions over the circle, no region split, N in [4, 1e7] (360)\n"
    "  multiprecision       the 50-digit reference of verification/ (slow: milliseconds per state)\n"
    "  J: generated (closed-form), 50-digit differences (multiprecision), else central differences of s.\n"
    "Batch (--batch FILE, '-' = stdin): one state per line 'e11 e12 e21 e22 k1 k2' (blanks or commas;\n"
    "  '#' comments); prints one JSON object per line with \"line\", \"state\" and the results, or \"error\".\n";

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "shearband: Gardiner & Tordesillas (2004) micropolar granular model and its shear-band "
      "analysis.\nState q = (e11, e12, e21, e22, k1, k2); tension positive."};
  app.require_subcommand(1);
  const std::string param_help = gt::params_help();  // from the parameter table
  app.footer(param_help + gt::cli::scene_format_brief());

  auto* eval = app.add_subcommand("eval", "Evaluate stress, couple stress, tangent and contact regions at one state; prints JSON");
  std::string strain = "0,0,0,0", curvature = "0,0";
  std::vector<std::string> eval_sets;
  eval->add_option("--strain", strain, "e11,e12,e21,e22 (micropolar strain, non-symmetric)")->capture_default_str();
  eval->add_option("--curvature", curvature, "k1,k2 (curvature, 1/m)")->capture_default_str();
  eval->add_option("--set", eval_sets, "name=value, repeatable (see below)");
  std::string method_text = "closed-form", batch_file, output_file;
  bool no_tangent = false;
  eval->add_option("--method", method_text, "evaluation method (see below)")->capture_default_str();
  eval->add_option("--batch", batch_file, "states from FILE, one per line ('-' = stdin); JSON lines out");
  eval->add_flag("--no-tangent", no_tangent, "stress and couple stress only (no J)");
  eval->add_option("--output", output_file, "write to FILE (atomically: all or nothing) instead of stdout");
  eval->footer(std::string(kMethodHelp) + param_help);

  auto* path = app.add_subcommand("path", "Evaluate the model along the homogeneous biaxial path (sigma11 held); prints a table");
  std::vector<std::string> path_sets;
  double gamma_max = 0.02;
  int steps = 20;
  path->add_option("--set", path_sets, "name=value, repeatable (see below)");
  path->add_option("--gamma-max", gamma_max, "last shear strain gamma = e11 - e22, in (0, 1]")->capture_default_str();
  path->add_option("--steps", steps, "number of steps")->capture_default_str()->check(CLI::Range(1, 100000));
  path->footer(param_help);

  gt::cli::RunArgs run_args;
  auto* run = gt::cli::add_run_subcommand(app, run_args);
  gt::cli::LayerArgs layer_args;
  auto* layer = gt::cli::add_layer_subcommand(app, layer_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, exit 2, as for every other bad input (CLI11's own exit codes are its internals).
    std::cerr << "shearband: error: " << e.what() << " (see shearband --help)\n";
    return 2;
  }
  if (*run) return gt::cli::run_command(run_args);
  if (*layer) return gt::cli::layer_command(layer_args);
  try {
    if (*eval) {
      const gt::ModelParams p = parse_params(eval_sets);
      const gt::Model model(p);  // validates p: before the method, as the parameters come first
      const gt::MethodSpec spec = gt::MethodSpec::parse(method_text);
      const bool with_tangent = !no_tangent;
      if (spec.method == gt::Method::multiprecision) gt::to_reference_params(p);  // law has a reference?
      std::string o;
      int failed = 0;
      if (!batch_file.empty()) {
        if (app.get_subcommand("eval")->count("--strain") || app.get_subcommand("eval")->count("--curvature"))
          throw std::invalid_argument("--batch reads the states from FILE: give no --strain or --curvature");
        for (const auto& [line, q] : read_batch(batch_file)) {
          Json j = Json::obj();
          j.add("line", Json::integer(line)).add("state", numbers(q.data(), 6));
          try {
            const gt::MethodResult r = gt::evaluate_method(model, q, spec, with_tangent);
            if (!all_finite(r, with_tangent)) throw std::runtime_error("the response is not finite in double precision");
            add_result(j, r, with_tangent);
          } catch (const std::exception& ex) {
            j.add("error", Json::str(ex.what()));
            ++failed;
          }
          o += j.compact() + "\n";
        }
      } else {
        const auto e = parse_list("--strain", strain, 4);
        const auto k = parse_list("--curvature", curvature, 2);
        const gt::State q{e[0], e[1], e[2], e[3], k[0], k[1]};
        const gt::MethodResult r = gt::evaluate_method(model, q, spec, with_tangent);
        // JSON has no NaN or infinity: an overflowing state is an error, not a malformed file.
        if (!all_finite(r, with_tangent))
          throw std::runtime_error("the response at this state is not finite in double precision "
                                   "(stress, couple stress or tangent overflow); reduce the strain, curvature or parameters");
        Json j = Json::obj();
        j.add("method", Json::str(spec.name()));
        add_result(j, r, with_tangent);
        // A law without closed forms: the default method is the generated quadrature path.
        const bool quadrature = spec.method == gt::Method::closed_form && gt::find_law(p.law).uses_quadrature();
        if (with_tangent)
          j.add("tangent_source", Json::str(quadrature ? "generated quadrature path (pointwise q-derivatives) with Leibniz terms"
                                                       : spec.tangent_source()));
        if (spec.method != gt::Method::fixed) {  // the regions the method integrates over
          Json regions = Json::arr();
          for (const auto& rg : model.regions(q)) {
            Json one = Json::obj()
                           .add("from", Json::num(rg.from))
                           .add("to", Json::num(rg.to))
                           .add("mode", Json::str(gt::mode_name(rg.mode)));
            if (model.has_rolling_limit()) one.add("roll", Json::str(gt::roll_mode_name(rg.roll)));
            regions.push(one);
          }
          j.add("regions", regions);
        }
        j.add("parameters", params_json(p));
        o = eval_text(j);
      }
      if (output_file.empty()) std::cout << o;
      else gt::write_file_atomic(output_file, o);
      if (failed) {
        std::cerr << "shearband: error: " << failed << " of the batch states failed (see their \"error\" lines)\n";
        return 3;
      }
      return 0;
    }
    if (*path) {
      if (!(gamma_max > 0 && gamma_max <= 1))  // (NaN passes CLI11's range check)
        throw std::invalid_argument("--gamma-max = " + gt::format_double(gamma_max) + " must be in (0, 1]");
      const gt::ModelParams p = parse_params(path_sets);
      const gt::Model model(p);
      const gt::BiaxialPath bp(model);
      std::printf("# homogeneous biaxial path, sigma11 held at %.6g N/m; law %s, mu = %g, f_initial = %.6g N\n",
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
