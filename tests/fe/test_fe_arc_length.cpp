// Arc-length control (FE.md §2, [loading] control): the default specimen on a coarse mesh
// (h = 2 diameters, 50 cells) with void_ratio_limit = "extrapolate", whose load path has a peak
// and then snaps back (Δ decreases while the platen force falls; Δ control stops there).
// (a) Before the peak the arc-length path is the displacement-control path: at each arc-length
//     step's Δ (an unknown the constraint found), a Δ-controlled solve of the same specimen to
//     exactly that Δ gives the same platen force. The model is a function s(q) of the current
//     state (no history), so the equilibrium at a given Δ does not depend on the path that led
//     there; both solves stop at |R|inf <= 1e-10 |f_int|inf, and the tolerance 1e-6 of the force
//     leaves a factor 1e4 for the conditioning of the tangent, which softens towards the peak.
// (b) Past the peak every step converged (the run records only converged steps, and no step
//     failed before the force had dropped) with the arc-length constraint held: each step's
//     increment has the step's arc length to 1e-9 (rounding of the quadratic's root; a step on
//     the linearised fallback is exempt and counted); Δ went back (the snap-back passed) and
//     the force fell at least 10 % below its peak: 250× the 0.04 % that displacement control
//     reached past the peak on h = 1 (verification/FE.md finding 6). Cost: 9 s on 2 ranks at load
//     average 3, 15–17 s at 4–6 (the arc-length run 38 steps, the Δ re-solves 28); with the auto
//     case below the ctest test fe_arc_length takes 30 s at load average 3.
#include <mpi.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "runtime/fe/biaxial_fe.hpp"

namespace {

gt::fe::FeScene coarse_scene(const char* control) {
  gt::fe::FeScene sc = gt::fe::fe_default_scene();
  sc.specimen.h = 2.0;
  sc.loading.void_ratio_limit = "extrapolate";
  sc.loading.stop_after_band = false;
  sc.loading.control = control;
  sc.loading.arc_steps_max = 80;
  return sc;
}

}  // namespace

TEST_CASE("FE arc length follows displacement control before the peak and passes the snap-back", "[arc]") {
  using namespace gt::fe;
  const FeScene sc = coarse_scene("arc_length");
  int off_constraint = 0, fallback_steps = 0;
  double worst_constraint = 0;
  const auto run = run_biaxial(sc, "", MPI_COMM_WORLD, false, [&](const StepRecord& r, const CosseratFE& fe) {
    if (r.control != "arc_length") return;
    if (r.fallbacks > 0) {
      ++fallback_steps;
      return;
    }
    const double n = fe.last_increment_norm(), e = std::abs(n - r.arc_length) / r.arc_length;
    if (e > 1e-9) ++off_constraint;
    worst_constraint = std::max(worst_constraint, e);
  });
  REQUIRE(run.steps.size() > 10);
  CHECK(run.steps[0].control == "displacement");
  CHECK(run.steps[1].control == "arc_length");

  // The peak and the arc-length steps before it.
  size_t peak = 0;
  for (size_t i = 0; i < run.steps.size(); ++i)
    if (run.steps[i].force > run.steps[peak].force) peak = i;
  const StepRecord& top = run.steps[peak];
  const StepRecord& last = run.steps.back();
  double strain_max = 0;
  for (const auto& r : run.steps) strain_max = std::max(strain_max, r.strain);
  std::printf("arc length: %zu steps, status %s; peak %.6g N/m at Delta/H %.6f (step %d); last %.6g N/m at Delta/H %.6f "
              "(%.2f %% below the peak); largest Delta/H %.6f; constraint error %.2e (%d steps on the linearised fallback)\n",
              run.steps.size(), run.status.c_str(), top.force, top.strain, top.step, last.force, last.strain,
              100 * (1 - last.force / top.force), strain_max, worst_constraint, fallback_steps);

  // (a) Δ control to each pre-peak arc-length Δ: the same force.
  const BiaxialSpecimen spec = biaxial_specimen(sc);
  CosseratFE fd(spec.problem, MPI_COMM_WORLD);
  double worst = 0;
  int compared = 0;
  for (size_t i = 0; i <= peak; ++i) {
    const double target = run.steps[i].strain;
    // Up to 2^4 sub-steps from the last converged Δ if the direct step fails.
    bool ok = false;
    for (int parts = 1; parts <= 16 && !ok; parts *= 2) {
      const double from = fd.lambda();
      ok = true;
      // (a failed sub-step keeps the last converged state: the next subdivision starts there)
      for (int k = 1; k <= parts && ok; ++k) ok = fd.solve(from + (target - from) * k / parts).status == NewtonStatus::converged;
    }
    REQUIRE(ok);
    const double f = -fd.reaction(Side::top, Component::u2);
    const double e = std::abs(f - run.steps[i].force) / top.force;
    worst = std::max(worst, e);
    ++compared;
  }
  std::printf("before the peak: %d arc-length points against Delta control, largest force difference %.2e of the peak\n",
              compared, worst);
  CHECK(compared >= 10);
  CHECK(worst <= 1e-6);

  // (b) Past the peak.
  CHECK(off_constraint == 0);
  CHECK(last.strain < top.strain - 0.005);       // Δ went back by more than one nominal step: the snap-back
  CHECK(last.force <= 0.9 * top.force);          // ≥ 10 % below the peak
  CHECK(run.status.rfind("step_cut_limit", 0) != 0);  // Δ control's stop was not reached
}

// control = "auto": Δ control until a step fails after its halvings (at the snap-back), then arc
// length; the same ≥ 10 % past the peak. Cost: about 20 s on 2 ranks at load average 3 (63
// steps, many of them halved Δ attempts near the snap-back).
TEST_CASE("FE auto control switches to arc length where displacement control stops", "[arc]") {
  using namespace gt::fe;
  const auto run = run_biaxial(coarse_scene("auto"), "", MPI_COMM_WORLD, false);
  REQUIRE(run.switch_step > 1);
  const auto first_arc = static_cast<size_t>(run.switch_step - 1);
  REQUIRE(run.steps.size() > first_arc + 5);
  bool displacement_before = true, arc_after = true;
  for (size_t i = 0; i < run.steps.size(); ++i) {
    if (i < first_arc) displacement_before &= run.steps[i].control == "displacement";
    else arc_after &= run.steps[i].control == "arc_length";
  }
  CHECK(displacement_before);
  CHECK(arc_after);
  std::printf("auto: switch at step %d (Delta/H %.6f), peak %.6g N/m at %.6f, last %.6g N/m at %.6f (%.2f %% below), %s\n",
              run.switch_step, run.steps[first_arc - 1].strain, run.force_peak, run.strain_at_peak, run.steps.back().force,
              run.steps.back().strain, 100 * (1 - run.steps.back().force / run.force_peak), run.status.c_str());
  CHECK(run.steps.back().force <= 0.9 * run.force_peak);
  CHECK(run.steps.back().strain < run.strain_at_peak - 0.005);
}
