// Independent multiprecision reference of the Gardiner & Tordesillas (2004) constitutive law,
// (3.17)-(3.18) with the contact laws (3.1)-(3.5), MODEL.md sections 3-6.
//
// This is the referee of the generated kernels: it includes nothing from generated/ or
// runtime/ and shares no code with them. It evaluates the contact law pointwise in high
// precision (113-bit float128 or a 50-decimal-digit MPFR type), finds the contact-mode
// region boundaries numerically (bracketing + TOMS 748 on sampled boundary functions and
// their derivatives), and integrates region by region with Gauss-Legendre panels
// (Boost.Math). See verification/README.md.
//
// All functions are reentrant and thread-safe: there is no mutable global state (Boost.Math
// caches its Gauss nodes in function-local statics, initialised thread-safely).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace gt::ref {

enum class Law {
  paper,     // (3.1)-(3.5): contact iff f_initial + k_n Δu_n < 0, Coulomb friction μ|f_n|
  cohesive,  // contact iff f_trial < f_c (tension up to f_c >= 0), friction μ(f_c − f_n)
  rolling_limit,  // the paper's law with |M| <= η_r R |f_n| (LAWS.md §1, reference_rolling.hpp)
  hertz_mindlin,  // LAWS.md §2: Hertz f_n ∝ δ^(3/2), Mindlin k_t ∝ δ^(1/2) (reference_hertz.cpp)
};

// Parameters, already resolved (f_initial is a number). Defaults: the paper's Fig. 2 set,
// μ = 0.5 (MODEL.md §7.2) and f_initial = −g k_n R/(2π) with g = 0.05 as printed in (3.2).
struct Params {
  double R = 0.005;      // particle radius [m]
  double k_n = 4e7;      // normal contact stiffness [N/m]
  double k_t = 4e7;      // tangential contact stiffness [N/m]
  double k_s = 700.0;    // rolling stiffness of sliding contacts [N m/rad]
  double k_ns = 700.0;   // rolling stiffness of non-sliding contacts [N m/rad]
  double mu = 0.5;       // friction coefficient
  double chi = 0.0;      // fabric anisotropy, Φ = N/(2π)(1 + χ cos 2θ), |χ| < 1
  double f_initial = -0.05 * 4e7 * 0.005 / (2.0 * 3.14159265358979323846);  // [N]
  double f_c = 0.0;      // tensile strength of a contact [N], law cohesive only, >= 0
  double eta_r = 0.1;    // rolling-moment limit, law rolling_limit only, >= 0
  double nu0 = 0.25;     // initial void ratio, ν = ν0 + (1+ν0)(ε11+ε22) (3.25)
  double E_p = 7e10;     // particle Young's modulus [Pa], law hertz_mindlin only, > 0
  double nu_p = 0.25;    // particle Poisson's ratio, law hertz_mindlin only, in [0, 0.5)
  Law law = Law::paper;
};

enum class Precision {
  quad,      // boost::multiprecision::float128, 113-bit significand (eps ≈ 1.9e-34)
  digits50,  // MPFR, 50 decimal digits (168-bit significand), stack-allocated
};

// One contact-mode region: θ in [from, to), from in [0, 2π), to > from (to may exceed 2π
// when the region straddles θ = 0). mode is "none" | "slide+" | "slide-" | "stick"; for the
// rolling_limit law followed by " roll_stick" | " roll_plus" | " roll_minus" ("none roll_stick").
// Regions are listed in increasing θ, cover the circle, and neighbours differ in mode.
struct Region {
  double from, to;
  std::string mode;
};

// q = (ε11, ε12, ε21, ε22, κ1, κ2)  ->  s = (σ11, σ12, σ21, σ22, μ1, μ2).
// Throws std::domain_error when ν(q) leaves the range where 0 <= N(ν) <= 6 (3.23), and
// std::invalid_argument for invalid parameters or non-finite input.
std::array<double, 6> response(const Params& p, const std::array<double, 6>& q,
                               Precision precision = Precision::quad);

// J[i][j] = ∂s_i/∂q_j by central differences of the 50-digit response, including the
// void-ratio dependence through (3.25) and the moving region boundaries. Steps: 1e-18 for
// strains, 1e-18/R for curvatures (see README: truncation and rounding both < 1e-24 rel).
std::array<std::array<double, 6>, 6> tangent(const Params& p, const std::array<double, 6>& q);

// The contact-mode regions at state q, computed in the given precision.
std::vector<Region> regions(const Params& p, const std::array<double, 6>& q,
                            Precision precision = Precision::quad);

// Law hertz_mindlin's own implementation (verification/reference_hertz.cpp): pointwise law,
// root finder by derivative recursion, tanh-sinh on each region split at the extrema of δ.
// response(), tangent() and regions() above call these for p.law == Law::hertz_mindlin (k_n,
// k_t unused).
namespace hertz {
std::array<double, 6> response(const Params& p, const std::array<double, 6>& q, Precision precision);
// step: strains (curvatures step/R); at an exact tangency s gains ~h^(3/2) on one side, so the
// error is ~√h there: a smaller step (1e-30) for such states.
std::array<std::array<double, 6>, 6> tangent(const Params& p, const std::array<double, 6>& q, double step = 1e-18);
std::vector<Region> regions(const Params& p, const std::array<double, 6>& q, Precision precision);
}  // namespace hertz

// Void ratio (3.25) and coordination number (3.23), in double, for convenience.
double void_ratio(const Params& p, const std::array<double, 6>& q);
double coordination_number(double nu);

// ---------------------------------------------------------------------------------------
// Internal hooks for the reference's own tests (tests/test_reference.cpp). High-precision
// values are returned as decimal strings with all significant digits of the precision, so
// that this header needs no multiprecision includes.
namespace detail {

struct Options {
  int samples = 128;         // sampling points for root bracketing; a multiple of 4, >= 8
  int panel_refinement = 1;  // divides the maximum panel width π/4 (2 = halved panels)
  bool alt_nodes = false;    // use the alternative Gauss rule (30 nodes) instead of the default
};

std::array<std::string, 6> response_digits(const Params& p, const std::array<double, 6>& q,
                                           Precision precision, const Options& options = {});

struct RegionDigits {
  std::string from, to, mode;
};
std::vector<RegionDigits> regions_digits(const Params& p, const std::array<double, 6>& q,
                                         Precision precision, const Options& options = {});

// The contact law evaluated at one direction θ: kinematics (3.14)-(3.16), mode, forces,
// moment, and perm = e_bφ3 f_b n_φ (which equals −f_t).
struct PointDigits {
  std::string mode, du_n, du_t, dw, f_n, f_t, M, perm;
};
PointDigits contact_point(const Params& p, const std::array<double, 6>& q, double theta,
                          Precision precision);

// Central-difference tangent in the given precision, with strain step `step` and curvature
// step step/R.
std::array<std::array<double, 6>, 6> tangent(const Params& p, const std::array<double, 6>& q,
                                             Precision precision, double step,
                                             const Options& options = {});

}  // namespace detail
}  // namespace gt::ref
