// ------------------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.
// Generator: gt_generator (generator/main.cpp), from the contact laws in generator/laws.cpp.
// Regenerate: cmake --build --preset release --target regenerate
// The paper's psi integrals (3.22), psi_k(x, y) = ∫_x^y w_k(θ) dθ, stable form.
// ------------------------------------------------------------------------------------
#pragma once
#include "basis.hpp"

namespace gt::generated {

// psi1: w = cos^2
inline void psi1_from_basis(const double* B, double* out) {
  // outputs
  *out = (1.0/2.0)*B[0] + (1.0/2.0)*B[2];
}

inline double psi1(double x, double y) {
  double B[kBasisSize];
  harmonic_basis(x, y, B);
  double out;
  psi1_from_basis(B, &out);
  return out;
}

// psi2: w = cos sin
inline void psi2_from_basis(const double* B, double* out) {
  // outputs
  *out = (1.0/2.0)*B[8];
}

inline double psi2(double x, double y) {
  double B[kBasisSize];
  harmonic_basis(x, y, B);
  double out;
  psi2_from_basis(B, &out);
  return out;
}

// psi3: w = sin^2
inline void psi3_from_basis(const double* B, double* out) {
  // outputs
  *out = (1.0/2.0)*B[0] + (-(1.0/2.0))*B[2];
}

inline double psi3(double x, double y) {
  double B[kBasisSize];
  harmonic_basis(x, y, B);
  double out;
  psi3_from_basis(B, &out);
  return out;
}

// psi4: w = cos^4
inline void psi4_from_basis(const double* B, double* out) {
  // outputs
  *out = (3.0/8.0)*B[0] + (1.0/2.0)*B[2] + (1.0/8.0)*B[4];
}

inline double psi4(double x, double y) {
  double B[kBasisSize];
  harmonic_basis(x, y, B);
  double out;
  psi4_from_basis(B, &out);
  return out;
}

// psi5: w = cos^3 sin
inline void psi5_from_basis(const double* B, double* out) {
  // outputs
  *out = (1.0/4.0)*B[8] + (1.0/8.0)*B[10];
}

inline double psi5(double x, double y) {
  double B[kBasisSize];
  harmonic_basis(x, y, B);
  double out;
  psi5_from_basis(B, &out);
  return out;
}

// psi6: w = cos^2 sin^2
inline void psi6_from_basis(const double* B, double* out) {
  // outputs
  *out = (1.0/8.0)*B[0] + (-(1.0/8.0))*B[4];
}

inline double psi6(double x, double y) {
  double B[kBasisSize];
  harmonic_basis(x, y, B);
  double out;
  psi6_from_basis(B, &out);
  return out;
}

// psi7: w = cos sin^3
inline void psi7_from_basis(const double* B, double* out) {
  // outputs
  *out = (1.0/4.0)*B[8] + (-(1.0/8.0))*B[10];
}

inline double psi7(double x, double y) {
  double B[kBasisSize];
  harmonic_basis(x, y, B);
  double out;
  psi7_from_basis(B, &out);
  return out;
}

// psi8: w = sin^4
inline void psi8_from_basis(const double* B, double* out) {
  // outputs
  *out = (3.0/8.0)*B[0] + (-(1.0/2.0))*B[2] + (1.0/8.0)*B[4];
}

inline double psi8(double x, double y) {
  double B[kBasisSize];
  harmonic_basis(x, y, B);
  double out;
  psi8_from_basis(B, &out);
  return out;
}

}  // namespace gt::generated
