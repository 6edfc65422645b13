// Law hertz_mindlin (LAWS.md §2) on the generated quadrature path against its own 50-digit
// referee (verification/reference_hertz.cpp), on the hard-case families of
// tests/support/hertz_cases.hpp; and the law's checks that need no referee.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "runtime/core/law_kernels.hpp"
#include "support/compare.hpp"
#include "support/hertz_cases.hpp"

TEST_CASE("hertz_mindlin: the generator chose the quadrature path and says why", "[hertz]") {
  const gt::LawKernels& law = gt::find_law("hertz_mindlin");
  CHECK(law.uses_quadrature());
  CHECK(std::string(law.path) == "quadrature: integrands contain delta^(3/2), delta^(1/2)");
  CHECK(!gt::find_law("paper").uses_quadrature());
  CHECK(std::string(gt::find_law("paper").path) == "closed form");
}

TEST_CASE("hertz_mindlin: s and J agree with the 50-digit referee on the hard cases", "[hertz][reference]") {
  for (const gt::test::HertzCase& c : gt::test::hertz_cases()) {
    const gt::Model model(c.p);
    const auto ev = model.evaluate(c.q);
    const auto rp = gt::test::to_ref(c.p);
    const auto ref = gt::ref::response(rp, c.q, gt::ref::Precision::digits50);
    const auto e = gt::test::response_error(ev.s, ref, c.p.R);
    const double ej = gt::test::tangent_rel(ev.J, gt::ref::tangent(rp, c.q), c.p.R);
    INFO(c.name << ": sigma " << e.sigma_rel << " mu " << e.mu_rel << " J " << ej);
    // LAWS.md §3 / the issue: σ, μ to 1e-13 of their scale, J to 1e-10 of the block scale
    // (J_tol: the exact double root, see hertz_cases.hpp).
    CHECK(e.sigma_rel <= 1e-13);
    CHECK(e.mu_rel <= 1e-13);
    CHECK(ej <= c.J_tol);
  }
}

TEST_CASE("hertz_mindlin: J equals a central-difference Jacobian of its own s", "[hertz][tangent]") {
  for (const gt::test::HertzCase& c : gt::test::hertz_cases()) {
    if (!c.smooth) continue;  // a region born within the difference step: no derivative to compare
    const gt::Model model(c.p);
    const auto ev = model.evaluate(c.q);
    const double cs = gt::block_scale(ev.J, c.p.R);
    double smax = 0;
    for (double v : ev.s) smax = std::max(smax, std::abs(v));
    for (int j = 0; j < 6; ++j) {
      // As test_model's twin test: step 1e-8 of the strain scale d ~ 7e-3 (curvature: of d/R);
      // rounding ~ 50 ε |s| / h and the O(h²) truncation (~1e-16 relative) within 1e-6 of the
      // block scale.
      const double d = gt::test::hertz_delta0(c.p) / (2 * c.p.R);
      const double h = (j < 4 ? d : d / c.p.R) * 1e-8;
      gt::State qp = c.q, qm = c.q;
      qp[j] += h;
      qm[j] -= h;
      const auto sp = model.evaluate(qp, false), sm = model.evaluate(qm, false);
      for (int i = 0; i < 6; ++i) {
        const double fd = (sp.s[i] - sm.s[i]) / (2 * h);
        const double scale = cs * (i >= 4 ? c.p.R : 1.0) * (j >= 4 ? c.p.R : 1.0);
        const double smax_i = i >= 4 ? smax * c.p.R : smax;
        INFO(c.name << " J[" << i << "][" << j << "] = " << ev.J[i][j] << " fd " << fd);
        CHECK(std::abs(fd - ev.J[i][j]) <= 1e-6 * scale + 50 * 2.2e-16 * smax_i / h);
      }
    }
  }
}

TEST_CASE("hertz_mindlin: zero strain gives the isotropic stress N f_initial/(2πR(1+ν0))", "[hertz]") {
  gt::ModelParams p;
  p.law = "hertz_mindlin";
  const gt::Model model(p);
  const auto ev = model.evaluate({0, 0, 0, 0, 0, 0});
  // δ = δ₀ everywhere, so f_n = f_initial (δ₀ is defined by it) and f_t = 0: σ = N f_initial/(2πR(1+ν0)) δ_ab.
  const double N = gt::coordination_number(p.nu0);
  const double sigma = N * p.f_initial_resolved() / (2 * std::numbers::pi * p.R * (1 + p.nu0));
  // 1e-14: a few ulp of the cube root, the square root and the quadrature sum of ~80 terms.
  CHECK(std::abs(ev.s[0] - sigma) <= 1e-14 * std::abs(sigma));
  CHECK(std::abs(ev.s[3] - sigma) <= 1e-14 * std::abs(sigma));
  CHECK(std::abs(ev.s[1]) <= 1e-14 * std::abs(sigma));
  CHECK(std::abs(ev.s[2]) <= 1e-14 * std::abs(sigma));
}

TEST_CASE("hertz_mindlin: bad parameters are refused by name and range", "[hertz][params]") {
  auto refused = [](const std::string& name, double v, const std::string& range) {
    gt::ModelParams p;
    p.law = "hertz_mindlin";
    p.set(name, v);
    try {
      p.validate();
      FAIL("accepted " << name << " = " << v);
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      INFO(m);
      CHECK(m.find(name) != std::string::npos);
      CHECK(m.find(range) != std::string::npos);
    }
  };
  refused("E_p", 0.0, "> 0");
  refused("E_p", -1.0, "> 0");
  refused("nu_p", 0.5, "[0, 0.5)");
  refused("nu_p", -0.1, "[0, 0.5)");
  refused("f_initial", 0.0, "< 0");
}
