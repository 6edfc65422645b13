// Gate 2 of FE.md §4: the project's law without an imperfection. The specimen must stay
// homogeneous and equal the homogeneous path of runtime/analysis/biaxial.hpp (σ11 held, ε22
// stepped) at every step: ε11 in every cell and the platen stress σ22, to 1e-8 (relative to the
// strain and stress scales). The FE can represent the linear displacement field exactly, so the
// only error is Newton's (rtol 1e-13 here).
#include <mpi.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "runtime/analysis/biaxial.hpp"
#include "runtime/analysis/validity.hpp"
#include "runtime/fe/biaxial_fe.hpp"

TEST_CASE("FE specimen without imperfection equals the homogeneous path", "[homogeneous]") {
  using namespace gt::fe;
  FeScene sc = fe_default_scene();
  sc.specimen.W = 2, sc.specimen.H = 4, sc.specimen.h = 1;
  sc.specimen.imperfection = "none";
  sc.loading.strain_max = 0.03;
  sc.loading.strain_step = 0.006;
  sc.loading.newton_rtol = 1e-13;
  const gt::Model model(sc.base.model);
  const gt::BiaxialPath path(model);
  double e11_guess = 0, worst_e = 0, worst_s = 0, worst_w = 0, worst_v = 0, worst_f = 0, max_overlap = 0;
  int checked = 0;
  const auto run = run_biaxial(sc, "", MPI_COMM_WORLD, false, [&](const StepRecord& r, const CosseratFE& fe) {
    const gt::PathState ps = path.at_e22(-r.strain, e11_guess);
    e11_guess = ps.e11;
    const double es = std::max(std::abs(ps.e11), std::abs(ps.e22));
    const double ss = std::max(std::abs(ps.ev.s[0]), std::abs(ps.ev.s[3]));
    for (const auto& c : fe.cell_data()) {
      worst_e = std::max({worst_e, std::abs(c.q[0] - ps.e11) / es, std::abs(c.q[3] - ps.e22) / es,
                          std::abs(c.q[1]) / es, std::abs(c.q[2]) / es});
      worst_w = std::max(worst_w, std::abs(c.omega) / es);
      worst_s = std::max(worst_s, std::abs(c.s[3] - ps.ev.s[3]) / ss);
    }
    worst_s = std::max(worst_s, std::abs(r.mean_sigma22 - ps.ev.s[3]) / ss);
    // The validity diagnostics (validity.hpp) of the homogeneous specimen are the path state's:
    // the overlap g/(2π) − 2(A − |B|) is linear in the strain, so it carries the strain error
    // (1e-8 of es) times 4. The fractions move with the region boundaries, dθ = −(∂h/∂q)/(∂h/∂θ) dq:
    // 1e-6 allows |∂h/∂θ| down to 1e-2 of its scale (no step sits at a region's birth).
    const gt::Validity want = gt::validity_at(model, ps.q());
    worst_v = std::max(worst_v, std::abs(r.validity.overlap_over_R - want.overlap_over_R) / es);
    worst_f = std::max({worst_f, std::abs(r.validity.contact_fraction - want.contact_fraction),
                        std::abs(r.validity.sliding_fraction - want.sliding_fraction)});
    max_overlap = std::max(max_overlap, r.validity.overlap_over_R);
    ++checked;
  });
  std::printf("homogeneous: %d steps, max relative error: strain %.2e, omega %.2e, sigma22 %.2e\n", checked, worst_e,
              worst_w, worst_s);
  CHECK(run.status == "strain_max");
  CHECK(checked == 5);
  CHECK(worst_e <= 1e-8);
  CHECK(worst_w <= 1e-8);
  CHECK(worst_s <= 1e-8);
  CHECK(worst_v <= 4e-8);
  CHECK(worst_f <= 1e-6);
  CHECK(run.validity.max_overlap_over_R == max_overlap);
  CHECK(run.validity.samples == checked);
}

// The first load step with the platen's whole Δ at once: Δ/h = 0.8 (the default Δ/H = 0.005 on
// a mesh of h = 0.125 diameters). Moving only the prescribed values would put a strain of 0.8
// into the row of cells at the platen, far outside (3.23) (the void ratio leaves it there above
// Δ/h ≈ 0.05, so no halving allowed could save it); the tangent predictor of CosseratFE::solve
// spreads the step over the specimen, and Newton converges to the homogeneous state.
TEST_CASE("FE first load step of Delta/h = 0.8 converges to the homogeneous path without cuts", "[homogeneous]") {
  using namespace gt::fe;
  FeScene sc = fe_default_scene();
  sc.specimen.W = 1.25, sc.specimen.H = 2.5, sc.specimen.h = 0.125;
  sc.specimen.imperfection = "none";
  sc.loading.strain_step = 0.04;  // Δ = 0.1 diameters = 0.8 h
  sc.loading.strain_max = 0.04;
  sc.loading.newton_rtol = 1e-13;
  const gt::Model model(sc.base.model);
  const gt::BiaxialPath path(model);
  double worst = 0;
  const auto run = run_biaxial(sc, "", MPI_COMM_WORLD, false, [&](const StepRecord& r, const CosseratFE& fe) {
    const gt::PathState ps = path.at_e22(-r.strain, 0.0);
    const double es = std::max(std::abs(ps.e11), std::abs(ps.e22));
    for (const auto& c : fe.cell_data())
      worst = std::max({worst, std::abs(c.q[0] - ps.e11) / es, std::abs(c.q[3] - ps.e22) / es});
  });
  std::printf("first step Delta/h = 0.8: %s, cuts %d, Newton %d, max relative strain error %.2e\n", run.status.c_str(),
              run.cuts_total, run.newton_total, worst);
  CHECK(run.status == "strain_max");
  CHECK(run.cuts_total == 0);
  CHECK(worst <= 1e-8);  // as the test above: Newton's error only
}
