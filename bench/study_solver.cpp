// Solver-level speed against error: the onset γ and the inclination θ_B of the minimum of the
// bifurcation curve (default parameters, SHEARBAND.md) against the solver's discretisation
// settings, with wall time, measured side by side in one run.
// The referee is the same solver at much finer settings (path step 2.5e-5, onset tolerance
// 1e-13, inclination tolerance 1e-6 deg, scan step 0.25 deg): a self-convergence study; the
// kernels under it are verified separately against the 50-digit reference.
//   study_solver [--csv FILE]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "runtime/analysis/solver.hpp"

namespace {

struct Result {
  double gamma, theta, seconds;
};

Result solve(const gt::Model& model, const gt::AnalysisOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const gt::BifurcationCurve c = gt::bifurcation_curve(model, o);
  return {c.minimum.gamma, c.minimum.inclination_deg,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

}  // namespace

int main(int argc, char** argv) {
  std::string csv = "study_solver.csv";
  if (argc == 3 && std::string(argv[1]) == "--csv") csv = argv[2];
  else if (argc != 1) {
    std::fprintf(stderr, "usage: study_solver [--csv FILE]\n");
    return 2;
  }
  const gt::Model model{gt::ModelParams{}};
  gt::AnalysisOptions ref_opt;
  ref_opt.path_dgamma = 2.5e-5;
  ref_opt.onset_tol = 1e-13;
  ref_opt.inclination_tol_deg = 1e-6;
  const Result ref = solve(model, ref_opt);
  std::printf("study_solver: default parameters; referee (path step 2.5e-5, onset tol 1e-13, inclination tol 1e-6 deg):\n"
              "  gamma = %.15g, theta_B = %.12g deg, %.2f s\n",
              ref.gamma, ref.theta, ref.seconds);
  std::ofstream out(csv);
  out << "path_dgamma,onset_tol,inclination_tol_deg,scan_step_deg,gamma,theta_deg,gamma_err,theta_err_deg,seconds\n";
  std::printf("%12s %10s %10s %8s %12s %12s %10s\n", "path_dgamma", "onset_tol", "incl_tol", "scan", "gamma err",
              "theta err", "seconds");
  auto row = [&](double dg, double tol, double itol, double scan) {
    gt::AnalysisOptions o;
    o.path_dgamma = dg;
    o.onset_tol = tol;
    o.inclination_tol_deg = itol;
    o.scan_step_deg = scan;
    const Result r = solve(model, o);
    const double eg = std::abs(r.gamma - ref.gamma), et = std::abs(r.theta - ref.theta);
    std::printf("%12.1e %10.0e %10.0e %8.2f %12.2e %12.2e %10.3f%s\n", dg, tol, itol, scan, eg, et, r.seconds,
                eg <= 1e-8 ? "  gamma to 1e-8" : "");
    std::fflush(stdout);
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.3g,%.3g,%.3g,%.3g,%.17g,%.17g,%.6g,%.6g,%.6g\n", dg, tol, itol, scan, r.gamma,
                  r.theta, eg, et, r.seconds);
    out << buf;
  };
  // The path step and the onset tolerance together (inclination tolerance fine).
  for (double dg : {2e-3, 1e-3, 5e-4, 2e-4, 1e-4})
    for (double tol : {1e-4, 1e-6, 1e-8, 1e-10}) row(dg, tol, 1e-4, 0.25);
  // The inclination tolerance and the scan step (path step and onset tolerance the defaults).
  for (double itol : {1.0, 0.1, 0.01, 1e-3, 1e-4}) row(2e-4, 1e-8, itol, 0.25);
  for (double scan : {2.0, 1.0, 0.5}) row(2e-4, 1e-8, 0.01, scan);
  if (!out) {
    std::fprintf(stderr, "study_solver: cannot write %s\n", csv.c_str());
    return 1;
  }
  std::printf("wrote %s\n", csv.c_str());
  return 0;
}
