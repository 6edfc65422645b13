// The model at one state and along a loading path, from C++ (gtshearband::model, gt/model.hpp).
#include <cstdio>

#include "gt/model.hpp"

int main() {
  gt::ModelParams p;
  p.set("mu", "0.4");    // the names and texts of the CLI's --set
  const gt::Model m(p);  // validates: std::invalid_argument with the CLI's message
  const double q[6] = {-1e-3, 2e-4, -1e-4, -5e-4, 0.1, -0.05};  // eps11 eps12 eps21 eps22 kappa1 kappa2
  double s[6], J[36];                                            // s = sigma11 .. sigma22, mu1, mu2
  const gt::Status st = m.evaluate_point(q, s, J);               // no exception, no allocation
  if (st != gt::Status::ok) {
    std::fprintf(stderr, "%s\n", gt::status_message(st));
    return 1;
  }
  std::printf("s =");
  for (double v : s) std::printf(" %.17g", v);
  std::printf("\ndsigma11/deps11 = %.17g\n", J[0]);  // J[6 i + j] = ds_i/dq_j

  double path[4][6], s_path[4][6];  // 4 states along a loading path, evaluated as one batch
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 6; ++j) path[k][j] = 0.25 * (k + 1) * q[j];
  gt::Batch b;
  b.n = 4;
  b.q = &path[0][0];
  b.s = &s_path[0][0];
  b.threads = 0;  // all hardware threads
  if (m.evaluate_batch(b) != gt::Status::ok) return 1;
  std::printf("path sigma11:");
  for (const auto& sk : s_path) std::printf(" %.17g", sk[0]);
  std::printf("\n");
}
