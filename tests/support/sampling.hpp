// Seeded random states for the acceptance tests and the long sweep: six families
// (compression, extension, shear, curvature, anisotropic fabric, k_s != k_ns), with the
// friction coefficient, the law and the fabric varied too.
#pragma once
#include <cmath>
#include <random>

#include "gt/model.hpp"

namespace gt::test {

struct Sample {
  gt::ModelParams p;
  gt::State q;
  const char* kind;
};

// A state drawn from one of six families, with parameters varied too. With law (a name), every
// state has that law; for "rolling_limit" η_r is drawn too, log-uniform in [0.01, 1], after the
// rest (the states and parameters are those of the default draw).
inline Sample draw(std::mt19937_64& rng, int n, const char* law = nullptr) {
  std::uniform_real_distribution<double> U(-1.0, 1.0), U01(0.0, 1.0);
  auto logu = [&](double lo, double hi) { return lo * std::pow(hi / lo, U01(rng)); };
  Sample s;
  s.p.mu = 1.0 * U01(rng);
  s.p.law = (n % 7 == 3) ? "cohesive" : "paper";
  if (s.p.law == "cohesive") s.p.f_c = 2000.0 * U01(rng);
  const double a = logu(1e-5, 8e-3);  // strain magnitude; contacts are lost near g/(4π) ≈ 4e-3
  s.q = {0, 0, 0, 0, 0, 0};
  switch (n % 6) {
    case 0:  // biaxial compression
      s.kind = "compression";
      s.q = {a * U(rng), 0.1 * a * U(rng), 0.1 * a * U(rng), -a * U01(rng), 0, 0};
      break;
    case 1:  // extension (contact loss)
      s.kind = "extension";
      s.q = {a * U01(rng), 0.2 * a * U(rng), 0.2 * a * U(rng), a * U(rng), 0, 0};
      break;
    case 2:  // shear, non-symmetric
      s.kind = "shear";
      s.q = {0.2 * a * U(rng), a * U(rng), a * U(rng), 0.2 * a * U(rng), 0, 0};
      break;
    case 3:  // curvature: breaks the θ → θ + π symmetry
      s.kind = "curvature";
      s.q = {a * U(rng), a * U(rng), a * U(rng), a * U(rng), a / s.p.R * U(rng), a / s.p.R * U(rng)};
      break;
    case 4:  // anisotropic fabric
      s.kind = "chi";
      s.p.chi = 0.95 * U01(rng);
      s.q = {a * U(rng), a * U(rng), a * U(rng), a * U(rng), 0.3 * a / s.p.R * U(rng), 0.3 * a / s.p.R * U(rng)};
      break;
    default:  // different rolling stiffnesses with curvature (Leibniz terms)
      s.kind = "k_s != k_ns";
      s.p.k_s = 2000.0 * U01(rng);
      s.p.k_ns = 2000.0 * U01(rng);
      s.p.chi = 0.5 * U01(rng);
      s.q = {a * U(rng), a * U(rng), a * U(rng), a * U(rng), a / s.p.R * U(rng), a / s.p.R * U(rng)};
      break;
  }
  if (law) {
    s.p.law = law;
    if (s.p.law == "rolling_limit") s.p.eta_r = logu(0.01, 1.0);
  }
  return s;
}

}  // namespace gt::test
