// Numerical stability on hard cases: the error of every method against the 50-digit referee
// along three one-parameter families of states (verification/PERFORMANCE.md, "Hard cases"):
//   width     a slide region narrows from 1e-1 to ~1e-15 rad: q(t) = (6e-3, t, −t, −6e-3, 0, 0);
//             the antisymmetric strain t changes the sign of f_t at the loss-of-contact
//             boundary, where a slide- region is born; t is found by bisection for each width;
//   tangency  contact loss approaches a double root of h_c: e22 = c0 (1 + δ) with
//             c0 = −f_initial/(2 R k_n) (h_c touches zero at θ = π/2 when δ = 0), e11 = −2e-3,
//             δ = ±10^-1 … ±10^-15;
//   contact   strong extension e11 = 1e-2, e22 = c0 (1 − δ): contact survives only in a sector
//             of width ~2√δ around θ = π/2, δ = 10^-1 … 10^-15 (total loss of contact at δ = 0);
//   magnitude q = a·(1, 0.3, −0.2, −1.5, 0.4/R, −0.3/R), a = 1e-14 … 1e-1.
//   named     the named hard cases of the kernels issue (tests/test_hard_cases.cpp);
// Writes one CSV row per (family, point, method): parameter, smallest region width, number of
// regions, σ error ‖Δσ‖/‖σ‖ and μ error ‖Δμ‖/(‖μ‖ + R‖σ‖).
//   study_hard_cases [--csv FILE]
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "runtime/methods/evaluate_method.hpp"
#include "tests/support/compare.hpp"

namespace {

const char* const kMethods[] = {"closed-form", "gauss-kronrod:1e-10", "gauss-kronrod:1e-13", "tanh-sinh:1e-10",
                                "fixed:360", "fixed:36000"};

double min_width(const std::vector<gt::Region>& rs) {
  double w = INFINITY;
  for (const auto& r : rs) w = std::min(w, r.to - r.from);
  return w;
}

struct Out {
  std::ofstream csv;
  void point(const gt::Model& model, const char* family, double param, const gt::State& q,
             const std::string& label = "") {
    const auto regions = model.regions(q);
    const double w = regions.size() > 1 ? min_width(regions) : NAN;
    const auto ref = gt::evaluate_method(model, q, gt::MethodSpec::parse("multiprecision"), false).s;
    std::printf("%-9s %12.3e  width %10.3e  regions %2zu ", family, param, w, regions.size());
    for (const char* m : kMethods) {
      double es = NAN, em = NAN;
      std::string status = "ok";
      try {
        const auto r = gt::evaluate_method(model, q, gt::MethodSpec::parse(m), false);
        const auto e = gt::test::response_error(r.s, ref, model.params().R);
        es = e.sigma_rel;
        em = e.mu_rel;
        if (!r.converged) status = "unconverged";
      } catch (const std::exception& ex) {
        status = "error";
      }
      std::printf(" %9.1e", es);
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s,%.17g,%.6g,%zu,%s,%.6g,%.6g,%s,%s\n", family, param, w, regions.size(), m, es,
                    em, status.c_str(), label.c_str());
      csv << buf;
    }
    std::printf("  %s\n", label.c_str());
    std::fflush(stdout);
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string csv = "study_hard_cases.csv";
  if (argc == 3 && std::string(argv[1]) == "--csv") csv = argv[2];
  else if (argc != 1) {
    std::fprintf(stderr, "usage: study_hard_cases [--csv FILE]\n");
    return 2;
  }
  Out out;
  out.csv.open(csv);
  out.csv << "family,parameter,min_width,regions,method,sigma_err,mu_err,status,label\n";
  const gt::ModelParams p;
  const gt::Model model(p);
  std::printf("%-9s %12s  %16s  %9s ", "family", "parameter", "", "");
  for (const char* m : kMethods) std::printf(" %9.9s", m);
  std::printf("   (sigma error)\n");

  // --- named: the hard cases of the kernels issue (tests/test_hard_cases.cpp).
  {
    struct Named {
      const char* label;
      gt::ModelParams p;
      gt::State q;
    };
    gt::ModelParams mu0, chi99, ks;
    mu0.mu = 0;
    chi99.chi = 0.99;
    ks.k_s = 100;
    ks.k_ns = 1500;
    const double e22_tangent = -p.f_initial_resolved() / (2 * p.R * p.k_n);
    const Named named[] = {
        {"zero strain", p, {0, 0, 0, 0, 0, 0}},
        {"isotropic compression", p, {-2e-3, 0, 0, -2e-3, 0, 0}},
        {"contact loss exactly tangent", p, {-2e-3, 0, 0, e22_tangent, 0, 0}},
        {"region straddling 0", p, {6e-3, 4e-4, 1e-4, -6e-3, 0, 0}},
        {"all contacts lost", p, {1e-2, 0, 0, 1e-2, 0, 0}},
        {"mu = 0", mu0, {1e-3, 5e-4, -2e-4, -2e-3, 0.1, -0.2}},
        {"strains of 1e-12", p, {1e-12, -3e-13, 7e-13, -2e-12, 1e-10, -3e-10}},
        {"strains of 1e-1", p, {1e-1, 5e-2, -3e-2, -1e-1, 0, 0}},
        {"strains of 1e-1, curvature", p, {-1e-1, 2e-2, 1e-2, 5e-2, 4.0, -6.0}},
        {"chi = 0.99", chi99, {1e-3, 2e-4, -3e-4, -2.5e-3, 0, 0}},
        {"chi = 0.99, curvature", chi99, {1e-3, 2e-4, -3e-4, -2.5e-3, 0.3, 0.2}},
        {"k_s != k_ns, curvature", ks, {1e-3, 2e-4, -3e-4, -2.5e-3, 0.4, -0.3}},
    };
    int i = 0;
    for (const auto& c : named) out.point(gt::Model(c.p), "named", i++, c.q, c.label);
  }
  // --- width: bisection on t for each target width of the narrowing slide region.
  {
    auto q_of = [](double t) { return gt::State{6e-3, t, -t, -6e-3, 0, 0}; };
    // Width of the slide- region just before the first loss-of-contact region. At t* ≈ 4.49e-3
    // f_t changes sign at the loss boundary and a slide- region (with a stick sliver) is born
    // there with zero width; it grows with t − t* (0.36 rad at t = 8e-3). 0 while absent.
    auto width = [&](double t) {
      const auto rs = model.regions(q_of(t));
      for (size_t i = 0; i < rs.size(); ++i)
        if (rs[(i + 1) % rs.size()].mode == gt::Mode::none)
          return rs[i].mode == gt::Mode::slide_minus ? rs[i].to - rs[i].from : 0.0;
      return 0.0;
    };
    const double t_in = 4e-3, t_out = 8e-3;
    for (double target = 1e-1; target >= 1e-15; target /= 10) {
      double lo = t_in, hi = t_out;  // width(lo) < target <= width(hi)
      for (int i = 0; i < 200 && lo < hi && std::nextafter(lo, hi) < hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (width(mid) < target ? lo : hi) = mid;
      }
      out.point(model, "width", target, q_of(hi));
    }
  }
  // --- tangency: h_c approaches a double root at θ = π/2 from both sides.
  {
    const double c0 = -p.f_initial_resolved() / (2 * p.R * p.k_n);
    for (int sign : {+1, -1})
      for (double d = 1e-1; d >= 1e-15; d /= 10) out.point(model, sign > 0 ? "tangency+" : "tangency-", sign * d,
                                                           {-2e-3, 0, 0, c0 * (1 + sign * d), 0, 0});
  }
  // --- contact: strong extension, contact only in a narrowing sector around θ = π/2 (width
  // ~ 2√δ): every force is a small difference f_initial + k_n Δu_n (the 10⁶-sweep outliers).
  {
    const double c0 = -p.f_initial_resolved() / (2 * p.R * p.k_n);
    for (double d = 1e-1; d >= 1e-15; d /= 10) out.point(model, "contact", d, {1e-2, 0, 0, c0 * (1 - d), 0, 0});
  }
  // --- magnitude: one direction of strain and curvature, scaled.
  for (double a = 1e-14; a <= 0.11; a *= 10) {
    const gt::State q{a, 0.3 * a, -0.2 * a, -1.5 * a, 0.4 * a / p.R, -0.3 * a / p.R};
    out.point(model, "magnitude", a, q);
  }
  if (!out.csv) {
    std::fprintf(stderr, "study_hard_cases: cannot write %s\n", csv.c_str());
    return 1;
  }
  std::printf("wrote %s\n", csv.c_str());
  return 0;
}
