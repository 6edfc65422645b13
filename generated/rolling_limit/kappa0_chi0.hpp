// ------------------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.
// Generator: gt_generator (generator/main.cpp), from the contact laws in generator/laws.cpp.
// Regenerate: cmake --build --preset release --target regenerate
// Law "rolling_limit", variant "kappa0_chi0": region kernels for kappa = 0, chi = 0 (integrate over [0, pi) and double).
// Law: the paper's law with the rolling moment capped at eta_r*R*|f_n| (LAWS.md 1)
// ------------------------------------------------------------------------------------
#pragma once
#include "gt/contact_params.hpp"

namespace gt::generated::rolling_limit::kappa0_chi0 {

// Mode slide_plus: s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))
// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with
// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.
// Linear in B. ds_dq may be null: then only s is computed.
// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.
inline void region_slide_plus(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double f_initial = p.f_initial;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (3.0/4.0)*R*k_n;
  const double t1 = (1.0/2.0)*R*k_n*mu;
  const double t2 = (1.0/4.0)*R*k_n;
  const double t3 = (1.0/4.0)*R*k_n*mu;
  const double t4 = (1.0/2.0)*R*k_n;
  const double t5 = (-(1.0/4.0)*R*k_n*mu);
  const double t6 = (-(1.0/4.0)*R*k_n);
  const double t7 = (-R*k_n*mu);
  const double t8 = (-(1.0/2.0)*R*k_n*mu);
  const double t9 = (1.0/2.0)*f_initial;
  const double t10 = (1.0/2.0)*f_initial*mu;
  const double t11 = (-(1.0/2.0)*f_initial*mu);
  // outputs
  D[0] = t0*B[0] + R*k_n*B[2] + t1*B[8] + t2*B[4] + t3*B[10];
  D[1] = t3*B[0] + t4*B[8] + t5*B[4] + t2*B[10];
  D[2] = t3*B[0] + t4*B[8] + t5*B[4] + t2*B[10];
  D[3] = t2*B[0] + t1*B[8] + t6*B[4] + t5*B[10];
  D[6] = t3*B[0] + t4*B[8] + t5*B[4] + t2*B[10];
  D[7] = t2*B[0] + t1*B[8] + t6*B[4] + t5*B[10];
  D[8] = t2*B[0] + t1*B[8] + t6*B[4] + t5*B[10];
  D[9] = (3.0/4.0)*R*k_n*mu*B[0] + t7*B[2] + t4*B[8] + t3*B[4] + t6*B[10];
  D[12] = (-(3.0/4.0)*R*k_n*mu)*B[0] + t7*B[2] + t4*B[8] + t5*B[4] + t2*B[10];
  D[13] = t2*B[0] + t8*B[8] + t6*B[4] + t5*B[10];
  D[14] = t2*B[0] + t8*B[8] + t6*B[4] + t5*B[10];
  D[15] = t5*B[0] + t4*B[8] + t3*B[4] + t6*B[10];
  D[18] = t2*B[0] + t8*B[8] + t6*B[4] + t5*B[10];
  D[19] = t5*B[0] + t4*B[8] + t3*B[4] + t6*B[10];
  D[20] = t5*B[0] + t4*B[8] + t3*B[4] + t6*B[10];
  D[21] = t0*B[0] + (-R*k_n)*B[2] + t8*B[8] + t2*B[4] + t3*B[10];
  D[24] = 0.0;
  D[25] = 0.0;
  D[26] = 0.0;
  D[27] = 0.0;
  D[30] = 0.0;
  D[31] = 0.0;
  D[32] = 0.0;
  D[33] = 0.0;
  s[0] = t9*B[0] + t9*B[2] + t10*B[8] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = t10*B[0] + t11*B[2] + t9*B[8] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = t11*B[0] + t11*B[2] + t9*B[8] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = t9*B[0] + (-(1.0/2.0)*f_initial)*B[2] + t11*B[8] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = 0.0;
  s[5] = 0.0;
  if (!ds_dq) return;  // values only (they do not need ∂s/∂κ at κ = 0)
  // intermediate terms (derivatives)
  const double t12 = R*k_s;
  // outputs (derivatives)
  D[4] = 0.0;
  D[5] = 0.0;
  D[10] = 0.0;
  D[11] = 0.0;
  D[16] = 0.0;
  D[17] = 0.0;
  D[22] = 0.0;
  D[23] = 0.0;
  D[28] = t12*B[0] + t12*B[2];
  D[29] = t12*B[8];
  D[34] = t12*B[8];
  D[35] = t12*B[0] + (-R*k_s)*B[2];
}

// Mode slide_plus: region_slide_plus for a region covering the whole period, where
// B[k] = 0 for every harmonic k >= 1 of this variant: reads B[0] only.
// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.
inline void mean_slide_plus(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double f_initial = p.f_initial;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (3.0/4.0)*R*k_n;
  const double t1 = (1.0/4.0)*R*k_n*mu;
  const double t2 = (1.0/4.0)*R*k_n;
  const double t3 = (-(1.0/4.0)*R*k_n*mu);
  const double t4 = (1.0/2.0)*f_initial;
  // outputs
  D[0] = t0*B[0];
  D[1] = t1*B[0];
  D[2] = t1*B[0];
  D[3] = t2*B[0];
  D[6] = t1*B[0];
  D[7] = t2*B[0];
  D[8] = t2*B[0];
  D[9] = (3.0/4.0)*R*k_n*mu*B[0];
  D[12] = (-(3.0/4.0)*R*k_n*mu)*B[0];
  D[13] = t2*B[0];
  D[14] = t2*B[0];
  D[15] = t3*B[0];
  D[18] = t2*B[0];
  D[19] = t3*B[0];
  D[20] = t3*B[0];
  D[21] = t0*B[0];
  D[24] = 0.0;
  D[25] = 0.0;
  D[26] = 0.0;
  D[27] = 0.0;
  D[30] = 0.0;
  D[31] = 0.0;
  D[32] = 0.0;
  D[33] = 0.0;
  s[0] = t4*B[0] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (1.0/2.0)*f_initial*mu*B[0] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (-(1.0/2.0)*f_initial*mu)*B[0] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = t4*B[0] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = 0.0;
  s[5] = 0.0;
  if (!ds_dq) return;  // values only (they do not need ∂s/∂κ at κ = 0)
  // intermediate terms (derivatives)
  const double t5 = R*k_s;
  // outputs (derivatives)
  D[4] = 0.0;
  D[5] = 0.0;
  D[10] = 0.0;
  D[11] = 0.0;
  D[16] = 0.0;
  D[17] = 0.0;
  D[22] = 0.0;
  D[23] = 0.0;
  D[28] = t5*B[0];
  D[29] = 0.0;
  D[34] = 0.0;
  D[35] = t5*B[0];
}

// Mode slide_plus: region_slide_plus computed in T, from B in T (ds_dq may be null).
template <class T>
inline void compensated_region_slide_plus(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T R = p.R;
  const T k_n = p.k_n;
  const T k_s = p.k_s;
  const T mu = p.mu;
  const T f_initial = p.f_initial;
  T D_local[36];
  T* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const T t0 = (3.0/4.0)*R*k_n;
  const T t1 = (1.0/2.0)*R*k_n*mu;
  const T t2 = (1.0/4.0)*R*k_n;
  const T t3 = (1.0/4.0)*R*k_n*mu;
  const T t4 = (1.0/2.0)*R*k_n;
  const T t5 = (-(1.0/4.0)*R*k_n*mu);
  const T t6 = (-(1.0/4.0)*R*k_n);
  const T t7 = (-R*k_n*mu);
  const T t8 = (-(1.0/2.0)*R*k_n*mu);
  const T t9 = (1.0/2.0)*f_initial;
  const T t10 = (1.0/2.0)*f_initial*mu;
  const T t11 = (-(1.0/2.0)*f_initial*mu);
  // outputs
  D[0] = t0*B[0] + R*k_n*B[2] + t1*B[8] + t2*B[4] + t3*B[10];
  D[1] = t3*B[0] + t4*B[8] + t5*B[4] + t2*B[10];
  D[2] = t3*B[0] + t4*B[8] + t5*B[4] + t2*B[10];
  D[3] = t2*B[0] + t1*B[8] + t6*B[4] + t5*B[10];
  D[6] = t3*B[0] + t4*B[8] + t5*B[4] + t2*B[10];
  D[7] = t2*B[0] + t1*B[8] + t6*B[4] + t5*B[10];
  D[8] = t2*B[0] + t1*B[8] + t6*B[4] + t5*B[10];
  D[9] = (3.0/4.0)*R*k_n*mu*B[0] + t7*B[2] + t4*B[8] + t3*B[4] + t6*B[10];
  D[12] = (-(3.0/4.0)*R*k_n*mu)*B[0] + t7*B[2] + t4*B[8] + t5*B[4] + t2*B[10];
  D[13] = t2*B[0] + t8*B[8] + t6*B[4] + t5*B[10];
  D[14] = t2*B[0] + t8*B[8] + t6*B[4] + t5*B[10];
  D[15] = t5*B[0] + t4*B[8] + t3*B[4] + t6*B[10];
  D[18] = t2*B[0] + t8*B[8] + t6*B[4] + t5*B[10];
  D[19] = t5*B[0] + t4*B[8] + t3*B[4] + t6*B[10];
  D[20] = t5*B[0] + t4*B[8] + t3*B[4] + t6*B[10];
  D[21] = t0*B[0] + (-R*k_n)*B[2] + t8*B[8] + t2*B[4] + t3*B[10];
  D[24] = 0.0;
  D[25] = 0.0;
  D[26] = 0.0;
  D[27] = 0.0;
  D[30] = 0.0;
  D[31] = 0.0;
  D[32] = 0.0;
  D[33] = 0.0;
  s[0] = t9*B[0] + t9*B[2] + t10*B[8] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = t10*B[0] + t11*B[2] + t9*B[8] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = t11*B[0] + t11*B[2] + t9*B[8] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = t9*B[0] + (-(1.0/2.0)*f_initial)*B[2] + t11*B[8] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = 0.0;
  s[5] = 0.0;
  if (!ds_dq) return;  // values only (they do not need ∂s/∂κ at κ = 0)
  // intermediate terms (derivatives)
  const T t12 = R*k_s;
  // outputs (derivatives)
  D[4] = 0.0;
  D[5] = 0.0;
  D[10] = 0.0;
  D[11] = 0.0;
  D[16] = 0.0;
  D[17] = 0.0;
  D[22] = 0.0;
  D[23] = 0.0;
  D[28] = t12*B[0] + t12*B[2];
  D[29] = t12*B[8];
  D[34] = t12*B[8];
  D[35] = t12*B[0] + (-R*k_s)*B[2];
}

// Mode slide_minus: s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))
// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with
// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.
// Linear in B. ds_dq may be null: then only s is computed.
// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.
inline void region_slide_minus(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double f_initial = p.f_initial;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (3.0/4.0)*R*k_n;
  const double t1 = (-(1.0/2.0)*R*k_n*mu);
  const double t2 = (1.0/4.0)*R*k_n;
  const double t3 = (-(1.0/4.0)*R*k_n*mu);
  const double t4 = (1.0/2.0)*R*k_n;
  const double t5 = (1.0/4.0)*R*k_n*mu;
  const double t6 = (-(1.0/4.0)*R*k_n);
  const double t7 = R*k_n*mu;
  const double t8 = (1.0/2.0)*R*k_n*mu;
  const double t9 = (1.0/2.0)*f_initial;
  const double t10 = (-(1.0/2.0)*f_initial*mu);
  const double t11 = (1.0/2.0)*f_initial*mu;
  // outputs
  D[0] = t0*B[0] + R*k_n*B[2] + t1*B[8] + t2*B[4] + t3*B[10];
  D[1] = t3*B[0] + t4*B[8] + t5*B[4] + t2*B[10];
  D[2] = t3*B[0] + t4*B[8] + t5*B[4] + t2*B[10];
  D[3] = t2*B[0] + t1*B[8] + t6*B[4] + t5*B[10];
  D[6] = t3*B[0] + t4*B[8] + t5*B[4] + t2*B[10];
  D[7] = t2*B[0] + t1*B[8] + t6*B[4] + t5*B[10];
  D[8] = t2*B[0] + t1*B[8] + t6*B[4] + t5*B[10];
  D[9] = (-(3.0/4.0)*R*k_n*mu)*B[0] + t7*B[2] + t4*B[8] + t3*B[4] + t6*B[10];
  D[12] = (3.0/4.0)*R*k_n*mu*B[0] + t7*B[2] + t4*B[8] + t5*B[4] + t2*B[10];
  D[13] = t2*B[0] + t8*B[8] + t6*B[4] + t5*B[10];
  D[14] = t2*B[0] + t8*B[8] + t6*B[4] + t5*B[10];
  D[15] = t5*B[0] + t4*B[8] + t3*B[4] + t6*B[10];
  D[18] = t2*B[0] + t8*B[8] + t6*B[4] + t5*B[10];
  D[19] = t5*B[0] + t4*B[8] + t3*B[4] + t6*B[10];
  D[20] = t5*B[0] + t4*B[8] + t3*B[4] + t6*B[10];
  D[21] = t0*B[0] + (-R*k_n)*B[2] + t8*B[8] + t2*B[4] + t3*B[10];
  D[24] = 0.0;
  D[25] = 0.0;
  D[26] = 0.0;
  D[27] = 0.0;
  D[30] = 0.0;
  D[31] = 0.0;
  D[32] = 0.0;
  D[33] = 0.0;
  s[0] = t9*B[0] + t9*B[2] + t10*B[8] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = t10*B[0] + t11*B[2] + t9*B[8] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = t11*B[0] + t11*B[2] + t9*B[8] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = t9*B[0] + (-(1.0/2.0)*f_initial)*B[2] + t11*B[8] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = 0.0;
  s[5] = 0.0;
  if (!ds_dq) return;  // values only (they do not need ∂s/∂κ at κ = 0)
  // intermediate terms (derivatives)
  const double t12 = R*k_s;
  // outputs (derivatives)
  D[4] = 0.0;
  D[5] = 0.0;
  D[10] = 0.0;
  D[11] = 0.0;
  D[16] = 0.0;
  D[17] = 0.0;
  D[22] = 0.0;
  D[23] = 0.0;
  D[28] = t12*B[0] + t12*B[2];
  D[29] = t12*B[8];
  D[34] = t12*B[8];
  D[35] = t12*B[0] + (-R*k_s)*B[2];
}

// Mode slide_minus: region_slide_minus for a region covering the whole period, where
// B[k] = 0 for every harmonic k >= 1 of this variant: reads B[0] only.
// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.
inline void mean_slide_minus(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double f_initial = p.f_initial;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (3.0/4.0)*R*k_n;
  const double t1 = (-(1.0/4.0)*R*k_n*mu);
  const double t2 = (1.0/4.0)*R*k_n;
  const double t3 = (1.0/4.0)*R*k_n*mu;
  const double t4 = (1.0/2.0)*f_initial;
  // outputs
  D[0] = t0*B[0];
  D[1] = t1*B[0];
  D[2] = t1*B[0];
  D[3] = t2*B[0];
  D[6] = t1*B[0];
  D[7] = t2*B[0];
  D[8] = t2*B[0];
  D[9] = (-(3.0/4.0)*R*k_n*mu)*B[0];
  D[12] = (3.0/4.0)*R*k_n*mu*B[0];
  D[13] = t2*B[0];
  D[14] = t2*B[0];
  D[15] = t3*B[0];
  D[18] = t2*B[0];
  D[19] = t3*B[0];
  D[20] = t3*B[0];
  D[21] = t0*B[0];
  D[24] = 0.0;
  D[25] = 0.0;
  D[26] = 0.0;
  D[27] = 0.0;
  D[30] = 0.0;
  D[31] = 0.0;
  D[32] = 0.0;
  D[33] = 0.0;
  s[0] = t4*B[0] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (-(1.0/2.0)*f_initial*mu)*B[0] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (1.0/2.0)*f_initial*mu*B[0] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = t4*B[0] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = 0.0;
  s[5] = 0.0;
  if (!ds_dq) return;  // values only (they do not need ∂s/∂κ at κ = 0)
  // intermediate terms (derivatives)
  const double t5 = R*k_s;
  // outputs (derivatives)
  D[4] = 0.0;
  D[5] = 0.0;
  D[10] = 0.0;
  D[11] = 0.0;
  D[16] = 0.0;
  D[17] = 0.0;
  D[22] = 0.0;
  D[23] = 0.0;
  D[28] = t5*B[0];
  D[29] = 0.0;
  D[34] = 0.0;
  D[35] = t5*B[0];
}

// Mode slide_minus: region_slide_minus computed in T, from B in T (ds_dq may be null).
template <class T>
inline void compensated_region_slide_minus(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T R = p.R;
  const T k_n = p.k_n;
  const T k_s = p.k_s;
  const T mu = p.mu;
  const T f_initial = p.f_initial;
  T D_local[36];
  T* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const T t0 = (3.0/4.0)*R*k_n;
  const T t1 = (-(1.0/2.0)*R*k_n*mu);
  const T t2 = (1.0/4.0)*R*k_n;
  const T t3 = (-(1.0/4.0)*R*k_n*mu);
  const T t4 = (1.0/2.0)*R*k_n;
  const T t5 = (1.0/4.0)*R*k_n*mu;
  const T t6 = (-(1.0/4.0)*R*k_n);
  const T t7 = R*k_n*mu;
  const T t8 = (1.0/2.0)*R*k_n*mu;
  const T t9 = (1.0/2.0)*f_initial;
  const T t10 = (-(1.0/2.0)*f_initial*mu);
  const T t11 = (1.0/2.0)*f_initial*mu;
  // outputs
  D[0] = t0*B[0] + R*k_n*B[2] + t1*B[8] + t2*B[4] + t3*B[10];
  D[1] = t3*B[0] + t4*B[8] + t5*B[4] + t2*B[10];
  D[2] = t3*B[0] + t4*B[8] + t5*B[4] + t2*B[10];
  D[3] = t2*B[0] + t1*B[8] + t6*B[4] + t5*B[10];
  D[6] = t3*B[0] + t4*B[8] + t5*B[4] + t2*B[10];
  D[7] = t2*B[0] + t1*B[8] + t6*B[4] + t5*B[10];
  D[8] = t2*B[0] + t1*B[8] + t6*B[4] + t5*B[10];
  D[9] = (-(3.0/4.0)*R*k_n*mu)*B[0] + t7*B[2] + t4*B[8] + t3*B[4] + t6*B[10];
  D[12] = (3.0/4.0)*R*k_n*mu*B[0] + t7*B[2] + t4*B[8] + t5*B[4] + t2*B[10];
  D[13] = t2*B[0] + t8*B[8] + t6*B[4] + t5*B[10];
  D[14] = t2*B[0] + t8*B[8] + t6*B[4] + t5*B[10];
  D[15] = t5*B[0] + t4*B[8] + t3*B[4] + t6*B[10];
  D[18] = t2*B[0] + t8*B[8] + t6*B[4] + t5*B[10];
  D[19] = t5*B[0] + t4*B[8] + t3*B[4] + t6*B[10];
  D[20] = t5*B[0] + t4*B[8] + t3*B[4] + t6*B[10];
  D[21] = t0*B[0] + (-R*k_n)*B[2] + t8*B[8] + t2*B[4] + t3*B[10];
  D[24] = 0.0;
  D[25] = 0.0;
  D[26] = 0.0;
  D[27] = 0.0;
  D[30] = 0.0;
  D[31] = 0.0;
  D[32] = 0.0;
  D[33] = 0.0;
  s[0] = t9*B[0] + t9*B[2] + t10*B[8] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = t10*B[0] + t11*B[2] + t9*B[8] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = t11*B[0] + t11*B[2] + t9*B[8] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = t9*B[0] + (-(1.0/2.0)*f_initial)*B[2] + t11*B[8] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = 0.0;
  s[5] = 0.0;
  if (!ds_dq) return;  // values only (they do not need ∂s/∂κ at κ = 0)
  // intermediate terms (derivatives)
  const T t12 = R*k_s;
  // outputs (derivatives)
  D[4] = 0.0;
  D[5] = 0.0;
  D[10] = 0.0;
  D[11] = 0.0;
  D[16] = 0.0;
  D[17] = 0.0;
  D[22] = 0.0;
  D[23] = 0.0;
  D[28] = t12*B[0] + t12*B[2];
  D[29] = t12*B[8];
  D[34] = t12*B[8];
  D[35] = t12*B[0] + (-R*k_s)*B[2];
}

// Mode stick: s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))
// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with
// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.
// Linear in B. ds_dq may be null: then only s is computed.
// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.
inline void region_stick(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double k_ns = p.k_ns;
  const double f_initial = p.f_initial;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (1.0/4.0)*R*k_t;
  const double t1 = (t0 + (3.0/4.0)*R*k_n);
  const double t2 = (1.0/4.0)*R*k_n;
  const double t3 = ((-(1.0/4.0)*R*k_t) + t2);
  const double t4 = (1.0/2.0)*R*k_n;
  const double t5 = (t4 + (1.0/2.0)*R*k_t);
  const double t6 = ((-(1.0/2.0)*R*k_t) + t4);
  const double t7 = ((-(1.0/4.0)*R*k_n) + t0);
  const double t8 = (t2 + (3.0/4.0)*R*k_t);
  const double t9 = (1.0/2.0)*f_initial;
  // outputs
  D[0] = t1*B[0] + R*k_n*B[2] + t3*B[4];
  D[1] = t5*B[8] + t3*B[10];
  D[2] = t6*B[8] + t3*B[10];
  D[3] = t3*B[0] + t7*B[4];
  D[6] = t5*B[8] + t3*B[10];
  D[7] = t8*B[0] + (-R*k_t)*B[2] + t7*B[4];
  D[8] = t3*B[0] + t7*B[4];
  D[9] = t6*B[8] + t7*B[10];
  D[12] = t6*B[8] + t3*B[10];
  D[13] = t3*B[0] + t7*B[4];
  D[14] = t8*B[0] + R*k_t*B[2] + t7*B[4];
  D[15] = t5*B[8] + t7*B[10];
  D[18] = t3*B[0] + t7*B[4];
  D[19] = t6*B[8] + t7*B[10];
  D[20] = t5*B[8] + t7*B[10];
  D[21] = t1*B[0] + (-R*k_n)*B[2] + t3*B[4];
  D[24] = 0.0;
  D[25] = 0.0;
  D[26] = 0.0;
  D[27] = 0.0;
  D[30] = 0.0;
  D[31] = 0.0;
  D[32] = 0.0;
  D[33] = 0.0;
  s[0] = t9*B[0] + t9*B[2] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = t9*B[8] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = t9*B[8] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = t9*B[0] + (-(1.0/2.0)*f_initial)*B[2] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = 0.0;
  s[5] = 0.0;
  if (!ds_dq) return;  // values only (they do not need ∂s/∂κ at κ = 0)
  // intermediate terms (derivatives)
  const double t10 = (R*R*R);
  const double t11 = (R*k_ns + t10*k_t);
  // outputs (derivatives)
  D[4] = 0.0;
  D[5] = 0.0;
  D[10] = 0.0;
  D[11] = 0.0;
  D[16] = 0.0;
  D[17] = 0.0;
  D[22] = 0.0;
  D[23] = 0.0;
  D[28] = t11*B[0] + t11*B[2];
  D[29] = t11*B[8];
  D[34] = t11*B[8];
  D[35] = t11*B[0] + ((-R*k_ns) - t10*k_t)*B[2];
}

// Mode stick: region_stick for a region covering the whole period, where
// B[k] = 0 for every harmonic k >= 1 of this variant: reads B[0] only.
// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.
inline void mean_stick(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double k_ns = p.k_ns;
  const double f_initial = p.f_initial;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = ((1.0/4.0)*R*k_t + (3.0/4.0)*R*k_n);
  const double t1 = (1.0/4.0)*R*k_n;
  const double t2 = ((-(1.0/4.0)*R*k_t) + t1);
  const double t3 = (t1 + (3.0/4.0)*R*k_t);
  const double t4 = (1.0/2.0)*f_initial;
  // outputs
  D[0] = t0*B[0];
  D[1] = 0.0;
  D[2] = 0.0;
  D[3] = t2*B[0];
  D[6] = 0.0;
  D[7] = t3*B[0];
  D[8] = t2*B[0];
  D[9] = 0.0;
  D[12] = 0.0;
  D[13] = t2*B[0];
  D[14] = t3*B[0];
  D[15] = 0.0;
  D[18] = t2*B[0];
  D[19] = 0.0;
  D[20] = 0.0;
  D[21] = t0*B[0];
  D[24] = 0.0;
  D[25] = 0.0;
  D[26] = 0.0;
  D[27] = 0.0;
  D[30] = 0.0;
  D[31] = 0.0;
  D[32] = 0.0;
  D[33] = 0.0;
  s[0] = t4*B[0] + e11*D[0] + e22*D[3];
  s[1] = e12*D[7] + e21*D[8];
  s[2] = e12*D[13] + e21*D[14];
  s[3] = t4*B[0] + e11*D[18] + e22*D[21];
  s[4] = 0.0;
  s[5] = 0.0;
  if (!ds_dq) return;  // values only (they do not need ∂s/∂κ at κ = 0)
  // intermediate terms (derivatives)
  const double t5 = (R*k_ns + (R*R*R)*k_t);
  // outputs (derivatives)
  D[4] = 0.0;
  D[5] = 0.0;
  D[10] = 0.0;
  D[11] = 0.0;
  D[16] = 0.0;
  D[17] = 0.0;
  D[22] = 0.0;
  D[23] = 0.0;
  D[28] = t5*B[0];
  D[29] = 0.0;
  D[34] = 0.0;
  D[35] = t5*B[0];
}

// Mode stick: region_stick computed in T, from B in T (ds_dq may be null).
template <class T>
inline void compensated_region_stick(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T R = p.R;
  const T k_n = p.k_n;
  const T k_t = p.k_t;
  const T k_ns = p.k_ns;
  const T f_initial = p.f_initial;
  T D_local[36];
  T* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const T t0 = (1.0/4.0)*R*k_t;
  const T t1 = (t0 + (3.0/4.0)*R*k_n);
  const T t2 = (1.0/4.0)*R*k_n;
  const T t3 = ((-(1.0/4.0)*R*k_t) + t2);
  const T t4 = (1.0/2.0)*R*k_n;
  const T t5 = (t4 + (1.0/2.0)*R*k_t);
  const T t6 = ((-(1.0/2.0)*R*k_t) + t4);
  const T t7 = ((-(1.0/4.0)*R*k_n) + t0);
  const T t8 = (t2 + (3.0/4.0)*R*k_t);
  const T t9 = (1.0/2.0)*f_initial;
  // outputs
  D[0] = t1*B[0] + R*k_n*B[2] + t3*B[4];
  D[1] = t5*B[8] + t3*B[10];
  D[2] = t6*B[8] + t3*B[10];
  D[3] = t3*B[0] + t7*B[4];
  D[6] = t5*B[8] + t3*B[10];
  D[7] = t8*B[0] + (-R*k_t)*B[2] + t7*B[4];
  D[8] = t3*B[0] + t7*B[4];
  D[9] = t6*B[8] + t7*B[10];
  D[12] = t6*B[8] + t3*B[10];
  D[13] = t3*B[0] + t7*B[4];
  D[14] = t8*B[0] + R*k_t*B[2] + t7*B[4];
  D[15] = t5*B[8] + t7*B[10];
  D[18] = t3*B[0] + t7*B[4];
  D[19] = t6*B[8] + t7*B[10];
  D[20] = t5*B[8] + t7*B[10];
  D[21] = t1*B[0] + (-R*k_n)*B[2] + t3*B[4];
  D[24] = 0.0;
  D[25] = 0.0;
  D[26] = 0.0;
  D[27] = 0.0;
  D[30] = 0.0;
  D[31] = 0.0;
  D[32] = 0.0;
  D[33] = 0.0;
  s[0] = t9*B[0] + t9*B[2] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = t9*B[8] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = t9*B[8] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = t9*B[0] + (-(1.0/2.0)*f_initial)*B[2] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = 0.0;
  s[5] = 0.0;
  if (!ds_dq) return;  // values only (they do not need ∂s/∂κ at κ = 0)
  // intermediate terms (derivatives)
  const T t10 = (R*R*R);
  const T t11 = (R*k_ns + t10*k_t);
  // outputs (derivatives)
  D[4] = 0.0;
  D[5] = 0.0;
  D[10] = 0.0;
  D[11] = 0.0;
  D[16] = 0.0;
  D[17] = 0.0;
  D[22] = 0.0;
  D[23] = 0.0;
  D[28] = t11*B[0] + t11*B[2];
  D[29] = t11*B[8];
  D[34] = t11*B[8];
  D[35] = t11*B[0] + ((-R*k_ns) - t10*k_t)*B[2];
}

}  // namespace gt::generated::rolling_limit::kappa0_chi0
