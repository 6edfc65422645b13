/* The model at one state and along a loading path, from C (gtshearband::capi, gt/material.h). */
#include <stdio.h>

#include "gt/material.h"

int main(void) {
  const char* names[] = {"mu"}; /* the names of the CLI's --set */
  const double values[] = {0.4};
  char err[256];
  gt_model* m = gt_model_create(names, values, 1, err, sizeof err);
  if (!m) {
    fprintf(stderr, "%s\n", err); /* the CLI's message */
    return 1;
  }
  const double q[6] = {-1e-3, 2e-4, -1e-4, -5e-4, 0.1, -0.05}; /* eps11 eps12 eps21 eps22 kappa1 kappa2 */
  double s[6], J[36];
  int st = gt_model_evaluate(m, q, s, J);
  if (st != GT_STATUS_OK) {
    fprintf(stderr, "%s\n", gt_status_message(st));
    gt_model_destroy(m);
    return 1;
  }
  printf("s =");
  for (int i = 0; i < 6; ++i) printf(" %.17g", s[i]);
  printf("\ndsigma11/deps11 = %.17g\n", J[0]); /* J[6 i + j] = ds_i/dq_j */

  double path[4 * 6], s_path[4 * 6]; /* 4 states along a loading path, evaluated as one batch */
  int status[4];
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 6; ++j) path[6 * k + j] = 0.25 * (k + 1) * q[j];
  st = gt_model_evaluate_batch(m, 4, path, s_path, NULL, status, 0); /* 0: all hardware threads */
  gt_model_destroy(m);
  if (st != GT_STATUS_OK) return 1;
  printf("path sigma11:");
  for (int k = 0; k < 4; ++k) printf(" %.17g", s_path[6 * k]);
  printf("\n");
  return 0;
}
