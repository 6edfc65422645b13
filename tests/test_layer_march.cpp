// The layer's path following (runtime/layer/march.hpp) where no step can pass a point: it must
// stop there with a status and a message, not crawl at ever smaller steps. The layer study's
// run literal_H80_rough_m0.03 did that (Newton cycling at γ ≈ 0.4253, the step halved again on
// every step with no floor, γ frozen to 9 digits for > 20 min, verification/LAYER.md).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "gt/cosserat_material.hpp"
#include "runtime/layer/layer.hpp"
#include "runtime/layer/march.hpp"

using namespace gt;
using namespace gt::layer;

namespace {

// A linear Cosserat solid that refuses states past gamma_fail in γ = ε11 − ε22 (as the model
// refuses a void ratio outside (3.23)'s range): every step that crosses it fails.
class FailingPast final : public CosseratMaterial {
 public:
  FailingPast(LinearCosseratParams p, double gamma_fail) : lin_(p), gamma_fail_(gamma_fail) {}
  Status evaluate(const double* q, double* s, double* J, Workspace* ws) const noexcept override {
    if (q[0] - q[3] > gamma_fail_) return Status::void_ratio_out_of_range;
    return lin_.evaluate(q, s, J, ws);
  }
  std::string name() const override { return "failing_past"; }

 private:
  LinearCosserat lin_;
  double gamma_fail_;
};

}  // namespace

TEST_CASE("layer march: a point no step can pass stops the march there, at the step floor", "[layer][march]") {
  const double gamma_fail = 0.2345;  // off the grid of dgamma = 0.01
  FailingPast mat({1.0, 1.0, 0.5, 1.0, -1.0}, gamma_fail);  // σ⁰ = −1: the traction scale
  Problem p;
  p.mesh = uniform_mesh(1.0, 5);
  p.material.assign(5, &mat);
  p.theta_B = std::numbers::pi / 4;  // dγ/du_x′ = −sin 2θ_B = −1: the shear drives γ
  p.spin = SpinReading::none;
  p.omega_bc = OmegaBC::smooth;  // with no imperfection the layer stays uniform: γ is the same everywhere
  Layer L(p);
  MarchOptions o;
  o.gamma_stop = 0.5;
  o.dgamma = 0.01;
  o.max_cuts = 6;
  o.max_steps = 20000;  // the crawl before the floor: it ends here, as iteration_limit
  const double floor = o.dgamma / 64;
  const MarchResult m = march(L, o);
  INFO("status " << m.status << ": " << m.message << " (" << m.steps.size() << " records)");
  CHECK(m.status == "step_failed");
  const double g = m.steps.back().gamma;
  // The last step of at least the floor crosses gamma_fail; the uniform state's γ is its target
  // to Newton's constraint test (1e-10 of γ, newton.cpp): 1e-9 absolute covers it.
  CHECK(g <= gamma_fail + 1e-9);
  CHECK(g > gamma_fail - floor - 1e-9);
  char gtext[32];
  std::snprintf(gtext, sizeof gtext, "gamma = %.9g", g);
  CHECK(m.message.find("no converged step at") != std::string::npos);
  CHECK(m.message.find(gtext) != std::string::npos);
  CHECK(m.message.find("material: void_ratio_out_of_range") != std::string::npos);
  // No accepted step below the floor (the same 1e-9 of the constraint test), so the march takes
  // at most γ/floor steps.
  int below = 0;
  for (size_t i = 1; i < m.steps.size(); ++i) below += m.steps[i].gamma - m.steps[i - 1].gamma < floor - 1e-9;
  CHECK(below == 0);
  CHECK(double(m.steps.size()) <= gamma_fail / floor + 2);
}
