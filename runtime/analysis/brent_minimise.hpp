// Brent's minimiser (Brent 1973, "localmin"): golden section and parabolic steps; used by the
// bifurcation curve (curve.cpp) for the minimum of the onset over the inclination.
#pragma once
#include <cmath>
#include <utility>

namespace gt::detail {

// Brent's minimiser of f on [a, b] starting from x (a ≤ x ≤ b) with
// known f(x), to absolute tolerance tol, in at most max_iter steps; returns (x_min, f(x_min)),
// the best point evaluated. *hit is set when max_iter was reached before the tolerance (the
// best point so far is returned), with the final interval [*a_end, *b_end].
template <class F>
std::pair<double, double> brent_minimise(F&& f, double a, double b, double x, double fx, double tol, int max_iter,
                                         bool* hit, double* a_end, double* b_end) {
  *hit = false;
  constexpr double cgold = 0.3819660112501051;
  if (!(x > a && x < b)) {  // the start must be interior: golden point of [a, b]
    x = a + cgold * (b - a);
    fx = f(x);
  }
  double w = x, v = x, fw = fx, fv = fx, d = 0.0, e = 0.0;
  for (int it = 0;; ++it) {
    const double xm = 0.5 * (a + b);
    const double tol1 = tol + 1e-12 * std::abs(x), tol2 = 2.0 * tol1;
    if (std::abs(x - xm) <= tol2 - 0.5 * (b - a)) break;
    if (it >= max_iter) {
      *hit = true;
      *a_end = a;
      *b_end = b;
      break;
    }
    bool golden = true;
    if (std::abs(e) > tol1) {  // parabola through x, w, v
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0) p = -p;
      q = std::abs(q);
      const double etemp = e;
      e = d;
      if (std::isfinite(p) && std::isfinite(q) && std::abs(p) < std::abs(0.5 * q * etemp) &&
          p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = xm >= x ? tol1 : -tol1;
        golden = false;
      }
    }
    if (golden) {
      e = (x >= xm) ? a - x : b - x;
      d = cgold * e;
    }
    const double u = std::abs(d) >= tol1 ? x + d : x + (d > 0 ? tol1 : -tol1);
    const double fu = f(u);
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w, fv = fw;
      w = x, fw = fx;
      x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw;
        w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return {x, fx};
}

}  // namespace gt::detail
