// The generated code: committed copy is fresh, ψ functions equal the paper's (3.22) and stay
// accurate on tiny regions, and the κ = 0, χ = 0 variant agrees with the general kernels.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <unistd.h>

#include "generated/psi.hpp"
#include "gt/model.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;

namespace {
using gt::test::slurp;
std::map<std::string, std::string> tree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = slurp(e.path());
  return files;
}
}  // namespace

TEST_CASE("committed generated/ is byte-identical to a fresh generation", "[generated]") {
  const fs::path tmp = fs::temp_directory_path() / ("gt_regen_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  const std::string cmd = std::string(GT_GENERATOR_EXE) + " --out " + tmp.string() + " > /dev/null";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const auto fresh = tree(tmp);
  const auto committed = tree(fs::path(GT_SOURCE_DIR) / "generated");
  fs::remove_all(tmp);
  REQUIRE(fresh.size() >= 6);
  for (const auto& [name, text] : fresh) {
    INFO("generated/" << name << " is stale: run `cmake --build --preset release --target regenerate`");
    REQUIRE(committed.count(name) == 1);
    CHECK(committed.at(name) == text);
  }
  for (const auto& [name, text] : committed) {
    INFO("generated/" << name << " is not produced by the generator any more");
    CHECK(fresh.count(name) == 1);
  }
}

namespace {
// The paper's (3.22), as printed (naive differences of sines).
template <class T>
T psi_paper(int k, T x, T y) {
  using std::cos, std::sin;
  const T d = y - x;
  switch (k) {
    case 1: return (2 * d + (sin(2 * y) - sin(2 * x))) / 4;
    case 2: return (cos(2 * x) - cos(2 * y)) / 4;
    case 3: return (2 * d - (sin(2 * y) - sin(2 * x))) / 4;
    case 4: return (12 * d + 8 * (sin(2 * y) - sin(2 * x)) + (sin(4 * y) - sin(4 * x))) / 32;
    case 5: return (4 * (cos(2 * x) - cos(2 * y)) + (cos(4 * x) - cos(4 * y))) / 32;
    case 6: return (4 * d - (sin(4 * y) - sin(4 * x))) / 32;
    case 7: return (-4 * (cos(2 * y) - cos(2 * x)) + (cos(4 * y) - cos(4 * x))) / 32;
    case 8: return (12 * d - 8 * (sin(2 * y) - sin(2 * x)) + (sin(4 * y) - sin(4 * x))) / 32;
  }
  return NAN;
}
double psi_generated(int k, double x, double y) {
  using namespace gt::generated;
  double (*f[8])(double, double) = {psi1, psi2, psi3, psi4, psi5, psi6, psi7, psi8};
  return f[k - 1](x, y);
}
// w_k(θ) of (3.22) and its second derivative, for the small-width expansion
// ∫_{m-h}^{m+h} w = 2h w(m) + (h³/3) w''(m) + O(h⁵).
long double w(int k, long double t) {
  const long double c = std::cos(t), s = std::sin(t);
  const long double v[8] = {c * c, c * s, s * s, c * c * c * c, c * c * c * s, c * c * s * s, c * s * s * s, s * s * s * s};
  return v[k - 1];
}
}  // namespace

TEST_CASE("generated psi1..psi8 equal the paper's (3.22)", "[generated][psi]") {
  std::mt19937_64 rng(2004);
  std::uniform_real_distribution<double> U(-7.0, 7.0);
  for (int n = 0; n < 2000; ++n) {
    const double x = U(rng), y = U(rng);
    for (int k = 1; k <= 8; ++k) {
      // |ψ_k| ≤ |y − x| ≤ 14 and the printed form in long double is accurate to ~1e-18 here;
      // the generated double form has a few roundings of terms ≤ 14: 1e-14 absolute bounds both.
      INFO("psi" << k << "(" << x << ", " << y << ")");
      CHECK(std::abs(psi_generated(k, x, y) - static_cast<double>(psi_paper<long double>(k, x, y))) <= 1e-14);
    }
  }
}

TEST_CASE("generated psi keep full relative accuracy on a region 1e-12 rad wide", "[generated][psi][hard]") {
  double naive_worst = 0;
  for (double m : {0.3, 1.0, 2.5, 4.0}) {
    const double x = m - 0.5e-12, y = m + 0.5e-12;
    // Reference: (y − x) w((x+y)/2) with the width taken exactly from the rounded inputs;
    // the next term, (y−x)³ w''/24, is 1e-25 relative and below double precision.
    for (int k = 1; k <= 8; ++k) {
      const long double ref = static_cast<long double>(y - x) * w(k, 0.5L * ((long double)x + y));
      if (std::abs(ref) < 1e-30) continue;  // w_k(m) = 0: no relative scale
      INFO("psi" << k << " at m = " << m);
      // A handful of roundings in the sum-to-product form: 1e-14 relative.
      CHECK(std::abs((psi_generated(k, x, y) - ref) / ref) <= 1e-14);
      // The printed (3.22) form in double differences sines of nearly equal angles and
      // loses about 12 digits here; this shows the check above can tell the two apart.
      const double naive = psi_paper<double>(k, x, y);
      naive_worst = std::max(naive_worst, static_cast<double>(std::abs((naive - ref) / ref)));
    }
  }
  CHECK(naive_worst > 1e-8);
}

TEST_CASE("kappa = 0, chi = 0 kernels agree with the general kernels", "[generated][variant]") {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (const char* law : {"paper", "cohesive"}) {
    gt::ModelParams p;
    p.law = law;
    if (std::string(law) == "cohesive") p.f_c = 400.0;
    p.k_s = 500.0;
    p.k_ns = 900.0;
    const gt::Model model(p);
    int used_reduced = 0;
    for (int n = 0; n < 500; ++n) {
      const double a = 3e-3 * U(rng);
      const gt::State q{a * U(rng), a * U(rng), a * U(rng), a * U(rng), 0.0, 0.0};
      const auto r = model.evaluate(q, true, true);
      const auto g = model.evaluate(q, true, false);
      used_reduced += r.reduced_kernel;
      REQUIRE_FALSE(g.reduced_kernel);
      double sscale = 0;
      for (int i = 0; i < 4; ++i) sscale = std::max(sscale, std::abs(g.s[i]));
      const double c = gt::block_scale(g.J, p.R);
      // Both sum the same exact integrals in different orders (half circle doubled vs whole
      // circle): a few hundred roundings of terms of the size of the total, 1e-13 relative.
      // The scale of μ is R·σ, of a κ column R times that of an ε column (MODEL.md units).
      for (int i = 0; i < 6; ++i) CHECK(std::abs(r.s[i] - g.s[i]) <= 1e-13 * sscale * (i >= 4 ? p.R : 1.0));
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
          INFO(law << " J[" << i << "][" << j << "] reduced " << r.J[i][j] << " general " << g.J[i][j]);
          CHECK(std::abs(r.J[i][j] - g.J[i][j]) <= 1e-13 * c * (i >= 4 ? p.R : 1.0) * (j >= 4 ? p.R : 1.0));
        }
      REQUIRE(r.regions.size() == g.regions.size());
    }
    CHECK(used_reduced == 500);
  }
}
