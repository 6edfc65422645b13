// ------------------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.
// Generator: gt_generator (generator/main.cpp), from the contact laws in generator/laws.cpp.
// Regenerate: cmake --build --preset release --target regenerate
// Law "cohesive", variant "kappa0_chi0": region kernels for kappa = 0, chi = 0 (integrate over [0, pi) and double).
// Law: cohesive contact: tension up to f_c, Coulomb capacity mu*(f_c - f_n)
// ------------------------------------------------------------------------------------
#pragma once
#include "runtime/contact_params.hpp"

namespace gt::generated::cohesive::kappa0_chi0 {

// Mode slide_plus: s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))
// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with
// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.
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
  const double f_c = p.f_c;
  // intermediate terms
  const double t0 = (1.0/2.0)*f_initial;
  const double t1 = (1.0/4.0)*R*e12*k_n*mu;
  const double t2 = (1.0/4.0)*R*e21*k_n*mu;
  const double t3 = (1.0/4.0)*R*e22*k_n;
  const double t4 = (-(1.0/2.0)*f_c*mu);
  const double t5 = (1.0/2.0)*R*e12*k_n;
  const double t6 = (1.0/2.0)*R*e21*k_n;
  const double t7 = (1.0/2.0)*f_initial*mu;
  const double t8 = (-(1.0/4.0)*R*e12*k_n*mu);
  const double t9 = (-(1.0/4.0)*R*e21*k_n*mu);
  const double t10 = (1.0/4.0)*R*e11*k_n;
  const double t11 = (t8 + t9 - t3 + t10);
  const double t12 = (-(1.0/4.0)*R*e22*k_n*mu);
  const double t13 = (1.0/4.0)*R*e11*k_n*mu;
  const double t14 = (1.0/4.0)*R*e12*k_n;
  const double t15 = (1.0/4.0)*R*e21*k_n;
  const double t16 = (3.0/4.0)*R*k_n;
  const double t17 = (1.0/2.0)*R*k_n*mu;
  const double t18 = (1.0/4.0)*R*k_n;
  const double t19 = (1.0/4.0)*R*k_n*mu;
  const double t20 = (1.0/2.0)*R*k_n;
  const double t21 = (-(1.0/4.0)*R*k_n*mu);
  const double t22 = (-(1.0/4.0)*R*k_n);
  const double t23 = (-(1.0/2.0)*f_initial*mu);
  const double t24 = (1.0/2.0)*f_c*mu;
  const double t25 = (1.0/2.0)*R*e11*k_n;
  const double t26 = (1.0/2.0)*R*e22*k_n;
  const double t27 = ((-(1.0/4.0)*R*e11*k_n*mu) - t14 - t15 + (1.0/4.0)*R*e22*k_n*mu);
  const double t28 = (-R*k_n*mu);
  const double t29 = (-(1.0/2.0)*R*k_n*mu);
  const double t30 = R*k_s;
  // outputs
  s[0] = (t0 + t1 + t2 + t3 + (3.0/4.0)*R*e11*k_n)*B[0] + (t0 + R*e11*k_n)*B[2] + (t4 + (1.0/2.0)*R*e11*k_n*mu + t5 + t6 + (1.0/2.0)*R*e22*k_n*mu + t7)*B[8] + t11*B[4] + (t12 + t13 + t14 + t15)*B[10];
  ds_dq[0] = t16*B[0] + R*k_n*B[2] + t17*B[8] + t18*B[4] + t19*B[10];
  ds_dq[1] = t19*B[0] + t20*B[8] + t21*B[4] + t18*B[10];
  ds_dq[2] = t19*B[0] + t20*B[8] + t21*B[4] + t18*B[10];
  ds_dq[3] = t18*B[0] + t17*B[8] + t22*B[4] + t21*B[10];
  ds_dq[4] = 0.0;
  ds_dq[5] = 0.0;
  s[1] = (t4 + t7 + t13 + t14 + t15 + (3.0/4.0)*R*e22*k_n*mu)*B[0] + ((-R*e22*k_n*mu) + t23 + t24)*B[2] + (t25 + (1.0/2.0)*R*e12*k_n*mu + (1.0/2.0)*R*e21*k_n*mu + t26 + t0)*B[8] + t27*B[4] + t11*B[10];
  ds_dq[6] = t19*B[0] + t20*B[8] + t21*B[4] + t18*B[10];
  ds_dq[7] = t18*B[0] + t17*B[8] + t22*B[4] + t21*B[10];
  ds_dq[8] = t18*B[0] + t17*B[8] + t22*B[4] + t21*B[10];
  ds_dq[9] = (3.0/4.0)*R*k_n*mu*B[0] + t28*B[2] + t20*B[8] + t19*B[4] + t22*B[10];
  ds_dq[10] = 0.0;
  ds_dq[11] = 0.0;
  s[2] = (t23 + t12 - (3.0/4.0)*R*e11*k_n*mu + t24 + t14 + t15)*B[0] + ((-R*e11*k_n*mu) + t23 + t24)*B[2] + ((-(1.0/2.0)*R*e12*k_n*mu) - (1.0/2.0)*R*e21*k_n*mu + t25 + t26 + t0)*B[8] + t27*B[4] + t11*B[10];
  ds_dq[12] = (-(3.0/4.0)*R*k_n*mu)*B[0] + t28*B[2] + t20*B[8] + t21*B[4] + t18*B[10];
  ds_dq[13] = t18*B[0] + t29*B[8] + t22*B[4] + t21*B[10];
  ds_dq[14] = t18*B[0] + t29*B[8] + t22*B[4] + t21*B[10];
  ds_dq[15] = t21*B[0] + t20*B[8] + t19*B[4] + t22*B[10];
  ds_dq[16] = 0.0;
  ds_dq[17] = 0.0;
  s[3] = (t8 + t9 + t0 + t10 + (3.0/4.0)*R*e22*k_n)*B[0] + ((-R*e22*k_n) - t0)*B[2] + ((-(1.0/2.0)*R*e11*k_n*mu) - (1.0/2.0)*R*e22*k_n*mu + t23 + t5 + t6 + t24)*B[8] + ((-(1.0/4.0)*R*e11*k_n) + t1 + t2 + t3)*B[4] + t27*B[10];
  ds_dq[18] = t18*B[0] + t29*B[8] + t22*B[4] + t21*B[10];
  ds_dq[19] = t21*B[0] + t20*B[8] + t19*B[4] + t22*B[10];
  ds_dq[20] = t21*B[0] + t20*B[8] + t19*B[4] + t22*B[10];
  ds_dq[21] = t16*B[0] + (-R*k_n)*B[2] + t29*B[8] + t18*B[4] + t19*B[10];
  ds_dq[22] = 0.0;
  ds_dq[23] = 0.0;
  s[4] = 0.0;
  ds_dq[24] = 0.0;
  ds_dq[25] = 0.0;
  ds_dq[26] = 0.0;
  ds_dq[27] = 0.0;
  ds_dq[28] = t30*B[0] + t30*B[2];
  ds_dq[29] = t30*B[8];
  s[5] = 0.0;
  ds_dq[30] = 0.0;
  ds_dq[31] = 0.0;
  ds_dq[32] = 0.0;
  ds_dq[33] = 0.0;
  ds_dq[34] = t30*B[8];
  ds_dq[35] = t30*B[0] + (-R*k_s)*B[2];
}

// Mode slide_minus: s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))
// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with
// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.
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
  const double f_c = p.f_c;
  // intermediate terms
  const double t0 = (-(1.0/4.0)*R*e12*k_n*mu);
  const double t1 = (-(1.0/4.0)*R*e21*k_n*mu);
  const double t2 = (1.0/2.0)*f_initial;
  const double t3 = (1.0/4.0)*R*e22*k_n;
  const double t4 = (-(1.0/2.0)*f_initial*mu);
  const double t5 = (1.0/2.0)*R*e12*k_n;
  const double t6 = (1.0/2.0)*R*e21*k_n;
  const double t7 = (1.0/2.0)*f_c*mu;
  const double t8 = (1.0/4.0)*R*e11*k_n;
  const double t9 = (1.0/4.0)*R*e12*k_n*mu;
  const double t10 = (1.0/4.0)*R*e21*k_n*mu;
  const double t11 = ((-(1.0/4.0)*R*e22*k_n) + t8 + t9 + t10);
  const double t12 = (-(1.0/4.0)*R*e11*k_n*mu);
  const double t13 = (1.0/4.0)*R*e12*k_n;
  const double t14 = (1.0/4.0)*R*e21*k_n;
  const double t15 = (1.0/4.0)*R*e22*k_n*mu;
  const double t16 = (3.0/4.0)*R*k_n;
  const double t17 = (-(1.0/2.0)*R*k_n*mu);
  const double t18 = (1.0/4.0)*R*k_n;
  const double t19 = (-(1.0/4.0)*R*k_n*mu);
  const double t20 = (1.0/2.0)*R*k_n;
  const double t21 = (1.0/4.0)*R*k_n*mu;
  const double t22 = (-(1.0/4.0)*R*k_n);
  const double t23 = (-(1.0/2.0)*f_c*mu);
  const double t24 = (1.0/2.0)*f_initial*mu;
  const double t25 = (1.0/2.0)*R*e11*k_n;
  const double t26 = (1.0/2.0)*R*e22*k_n;
  const double t27 = ((-(1.0/4.0)*R*e12*k_n) - t14 - t15 + (1.0/4.0)*R*e11*k_n*mu);
  const double t28 = R*k_n*mu;
  const double t29 = (1.0/2.0)*R*k_n*mu;
  const double t30 = R*k_s;
  // outputs
  s[0] = (t0 + t1 + t2 + t3 + (3.0/4.0)*R*e11*k_n)*B[0] + (t2 + R*e11*k_n)*B[2] + ((-(1.0/2.0)*R*e11*k_n*mu) - (1.0/2.0)*R*e22*k_n*mu + t4 + t5 + t6 + t7)*B[8] + t11*B[4] + (t12 + t13 + t14 + t15)*B[10];
  ds_dq[0] = t16*B[0] + R*k_n*B[2] + t17*B[8] + t18*B[4] + t19*B[10];
  ds_dq[1] = t19*B[0] + t20*B[8] + t21*B[4] + t18*B[10];
  ds_dq[2] = t19*B[0] + t20*B[8] + t21*B[4] + t18*B[10];
  ds_dq[3] = t18*B[0] + t17*B[8] + t22*B[4] + t21*B[10];
  ds_dq[4] = 0.0;
  ds_dq[5] = 0.0;
  s[1] = (t4 + t12 - (3.0/4.0)*R*e22*k_n*mu + t7 + t13 + t14)*B[0] + (t23 + t24 + R*e22*k_n*mu)*B[2] + ((-(1.0/2.0)*R*e12*k_n*mu) - (1.0/2.0)*R*e21*k_n*mu + t25 + t26 + t2)*B[8] + t27*B[4] + t11*B[10];
  ds_dq[6] = t19*B[0] + t20*B[8] + t21*B[4] + t18*B[10];
  ds_dq[7] = t18*B[0] + t17*B[8] + t22*B[4] + t21*B[10];
  ds_dq[8] = t18*B[0] + t17*B[8] + t22*B[4] + t21*B[10];
  ds_dq[9] = (-(3.0/4.0)*R*k_n*mu)*B[0] + t28*B[2] + t20*B[8] + t19*B[4] + t22*B[10];
  ds_dq[10] = 0.0;
  ds_dq[11] = 0.0;
  s[2] = (t23 + t24 + t13 + t14 + t15 + (3.0/4.0)*R*e11*k_n*mu)*B[0] + (t23 + t24 + R*e11*k_n*mu)*B[2] + (t25 + (1.0/2.0)*R*e12*k_n*mu + (1.0/2.0)*R*e21*k_n*mu + t26 + t2)*B[8] + t27*B[4] + t11*B[10];
  ds_dq[12] = (3.0/4.0)*R*k_n*mu*B[0] + t28*B[2] + t20*B[8] + t21*B[4] + t18*B[10];
  ds_dq[13] = t18*B[0] + t29*B[8] + t22*B[4] + t21*B[10];
  ds_dq[14] = t18*B[0] + t29*B[8] + t22*B[4] + t21*B[10];
  ds_dq[15] = t21*B[0] + t20*B[8] + t19*B[4] + t22*B[10];
  ds_dq[16] = 0.0;
  ds_dq[17] = 0.0;
  s[3] = (t2 + t8 + t9 + t10 + (3.0/4.0)*R*e22*k_n)*B[0] + ((-R*e22*k_n) - t2)*B[2] + (t23 + (1.0/2.0)*R*e11*k_n*mu + t5 + t6 + (1.0/2.0)*R*e22*k_n*mu + t24)*B[8] + ((-(1.0/4.0)*R*e11*k_n) + t0 + t1 + t3)*B[4] + t27*B[10];
  ds_dq[18] = t18*B[0] + t29*B[8] + t22*B[4] + t21*B[10];
  ds_dq[19] = t21*B[0] + t20*B[8] + t19*B[4] + t22*B[10];
  ds_dq[20] = t21*B[0] + t20*B[8] + t19*B[4] + t22*B[10];
  ds_dq[21] = t16*B[0] + (-R*k_n)*B[2] + t29*B[8] + t18*B[4] + t19*B[10];
  ds_dq[22] = 0.0;
  ds_dq[23] = 0.0;
  s[4] = 0.0;
  ds_dq[24] = 0.0;
  ds_dq[25] = 0.0;
  ds_dq[26] = 0.0;
  ds_dq[27] = 0.0;
  ds_dq[28] = t30*B[0] + t30*B[2];
  ds_dq[29] = t30*B[8];
  s[5] = 0.0;
  ds_dq[30] = 0.0;
  ds_dq[31] = 0.0;
  ds_dq[32] = 0.0;
  ds_dq[33] = 0.0;
  ds_dq[34] = t30*B[8];
  ds_dq[35] = t30*B[0] + (-R*k_s)*B[2];
}

// Mode stick: s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))
// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with
// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.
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
  // intermediate terms
  const double t0 = (-(1.0/4.0)*R*e22*k_t);
  const double t1 = (1.0/2.0)*f_initial;
  const double t2 = (1.0/4.0)*R*e11*k_t;
  const double t3 = (1.0/4.0)*R*e22*k_n;
  const double t4 = (1.0/2.0)*R*e12*k_n;
  const double t5 = (1.0/2.0)*R*e21*k_n;
  const double t6 = (-(1.0/4.0)*R*e11*k_t);
  const double t7 = (1.0/4.0)*R*e11*k_n;
  const double t8 = (1.0/4.0)*R*e22*k_t;
  const double t9 = (t6 - t3 + t7 + t8);
  const double t10 = (-(1.0/4.0)*R*e12*k_t);
  const double t11 = (-(1.0/4.0)*R*e21*k_t);
  const double t12 = (1.0/4.0)*R*e12*k_n;
  const double t13 = (1.0/4.0)*R*e21*k_n;
  const double t14 = (1.0/4.0)*R*k_t;
  const double t15 = (t14 + (3.0/4.0)*R*k_n);
  const double t16 = (1.0/4.0)*R*k_n;
  const double t17 = ((-(1.0/4.0)*R*k_t) + t16);
  const double t18 = (1.0/2.0)*R*k_n;
  const double t19 = (t18 + (1.0/2.0)*R*k_t);
  const double t20 = ((-(1.0/2.0)*R*k_t) + t18);
  const double t21 = ((-(1.0/4.0)*R*k_n) + t14);
  const double t22 = (1.0/2.0)*R*e11*k_n;
  const double t23 = (1.0/2.0)*R*e22*k_n;
  const double t24 = ((-(1.0/4.0)*R*e12*k_n) - t13 + (1.0/4.0)*R*e12*k_t + (1.0/4.0)*R*e21*k_t);
  const double t25 = (t16 + (3.0/4.0)*R*k_t);
  const double t26 = (R*R*R);
  const double t27 = (R*k_ns + t26*k_t);
  // outputs
  s[0] = (t0 + t1 + t2 + t3 + (3.0/4.0)*R*e11*k_n)*B[0] + (t1 + R*e11*k_n)*B[2] + ((-(1.0/2.0)*R*e21*k_t) + t4 + (1.0/2.0)*R*e12*k_t + t5)*B[8] + t9*B[4] + (t10 + t11 + t12 + t13)*B[10];
  ds_dq[0] = t15*B[0] + R*k_n*B[2] + t17*B[4];
  ds_dq[1] = t19*B[8] + t17*B[10];
  ds_dq[2] = t20*B[8] + t17*B[10];
  ds_dq[3] = t17*B[0] + t21*B[4];
  ds_dq[4] = 0.0;
  ds_dq[5] = 0.0;
  s[1] = (t11 + t12 + t13 + (3.0/4.0)*R*e12*k_t)*B[0] + (-R*e12*k_t)*B[2] + ((-(1.0/2.0)*R*e22*k_t) + t22 + (1.0/2.0)*R*e11*k_t + t23 + t1)*B[8] + t24*B[4] + t9*B[10];
  ds_dq[6] = t19*B[8] + t17*B[10];
  ds_dq[7] = t25*B[0] + (-R*k_t)*B[2] + t21*B[4];
  ds_dq[8] = t17*B[0] + t21*B[4];
  ds_dq[9] = t20*B[8] + t21*B[10];
  ds_dq[10] = 0.0;
  ds_dq[11] = 0.0;
  s[2] = (t10 + t12 + t13 + (3.0/4.0)*R*e21*k_t)*B[0] + R*e21*k_t*B[2] + ((-(1.0/2.0)*R*e11*k_t) + t22 + t23 + (1.0/2.0)*R*e22*k_t + t1)*B[8] + t24*B[4] + t9*B[10];
  ds_dq[12] = t20*B[8] + t17*B[10];
  ds_dq[13] = t17*B[0] + t21*B[4];
  ds_dq[14] = t25*B[0] + R*k_t*B[2] + t21*B[4];
  ds_dq[15] = t19*B[8] + t21*B[10];
  ds_dq[16] = 0.0;
  ds_dq[17] = 0.0;
  s[3] = (t6 + t1 + t7 + t8 + (3.0/4.0)*R*e22*k_n)*B[0] + ((-R*e22*k_n) - t1)*B[2] + ((-(1.0/2.0)*R*e12*k_t) + t4 + t5 + (1.0/2.0)*R*e21*k_t)*B[8] + ((-(1.0/4.0)*R*e11*k_n) + t0 + t2 + t3)*B[4] + t24*B[10];
  ds_dq[18] = t17*B[0] + t21*B[4];
  ds_dq[19] = t20*B[8] + t21*B[10];
  ds_dq[20] = t19*B[8] + t21*B[10];
  ds_dq[21] = t15*B[0] + (-R*k_n)*B[2] + t17*B[4];
  ds_dq[22] = 0.0;
  ds_dq[23] = 0.0;
  s[4] = 0.0;
  ds_dq[24] = 0.0;
  ds_dq[25] = 0.0;
  ds_dq[26] = 0.0;
  ds_dq[27] = 0.0;
  ds_dq[28] = t27*B[0] + t27*B[2];
  ds_dq[29] = t27*B[8];
  s[5] = 0.0;
  ds_dq[30] = 0.0;
  ds_dq[31] = 0.0;
  ds_dq[32] = 0.0;
  ds_dq[33] = 0.0;
  ds_dq[34] = t27*B[8];
  ds_dq[35] = t27*B[0] + ((-R*k_ns) - t26*k_t)*B[2];
}

}  // namespace gt::generated::cohesive::kappa0_chi0
