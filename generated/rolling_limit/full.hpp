// ------------------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.
// Generator: gt_generator (generator/main.cpp), from the contact laws in generator/laws.cpp.
// Regenerate: cmake --build --preset release --target regenerate
// Law "rolling_limit", variant "full": region kernels, integrands and boundary functions.
// Law: the paper's law with the rolling moment capped at eta_r*R*|f_n| (LAWS.md 1)
// ------------------------------------------------------------------------------------
#pragma once
#include "gt/contact_params.hpp"
#include "../basis.hpp"

namespace gt::generated::rolling_limit::full {

// Boundary functions h_f(θ) = h[5f] + h[5f+1] cos θ + h[5f+2] sin θ + h[5f+3] cos 2θ
// + h[5f+4] sin 2θ for f = 0 (h_c), 1 (h_+), 2 (h_-); dh_dq[(5f+c)*6 + j] = ∂h[5f+c]/∂q_j.
// dh_dq may be null: then only h is computed.
inline void boundary_functions(const ContactParams& p, const double* q, double* h, double* dh_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double mu = p.mu;
  const double f_initial = p.f_initial;
  // intermediate terms
  const double t0 = R*e11*k_n;
  const double t1 = (-R*e12*k_t);
  const double t2 = R*e11*k_n*mu;
  const double t3 = R*e21*k_t;
  const double t4 = R*e22*k_n*mu;
  const double t5 = (R*R);
  const double t6 = (-2.0*t5*k1*k_t);
  const double t7 = (-2.0*t5*k2*k_t);
  const double t8 = (-R*e22*k_n*mu);
  const double t9 = R*e12*k_t;
  const double t10 = (-R*e11*k_t);
  const double t11 = R*e22*k_t;
  const double t12 = (-R*e11*k_n*mu);
  // outputs
  h[0] = (t0 + R*e22*k_n + f_initial);
  h[1] = 0.0;
  h[2] = 0.0;
  h[3] = ((-R*e22*k_n) + t0);
  h[4] = (R*e12*k_n + R*e21*k_n);
  h[5] = (t1 + t2 + t3 + t4 + f_initial*mu);
  h[6] = t6;
  h[7] = t7;
  h[8] = (t8 + t2 + t9 + t3);
  h[9] = (t10 + R*e12*k_n*mu + R*e21*k_n*mu + t11);
  h[10] = (t12 + t1 + t8 - f_initial*mu + t3);
  h[11] = t6;
  h[12] = t7;
  h[13] = (t12 + t9 + t3 + t4);
  h[14] = (t10 - R*e12*k_n*mu - R*e21*k_n*mu + t11);
  if (!dh_dq) return;  // values only
  // intermediate terms (derivatives)
  const double t13 = R*k_n;
  const double t14 = R*k_n*mu;
  const double t15 = (-R*k_t);
  const double t16 = R*k_t;
  const double t17 = (-2.0*t5*k_t);
  const double t18 = (-R*k_n*mu);
  // outputs (derivatives)
  dh_dq[0] = t13;
  dh_dq[1] = 0.0;
  dh_dq[2] = 0.0;
  dh_dq[3] = t13;
  dh_dq[4] = 0.0;
  dh_dq[5] = 0.0;
  dh_dq[6] = 0.0;
  dh_dq[7] = 0.0;
  dh_dq[8] = 0.0;
  dh_dq[9] = 0.0;
  dh_dq[10] = 0.0;
  dh_dq[11] = 0.0;
  dh_dq[12] = 0.0;
  dh_dq[13] = 0.0;
  dh_dq[14] = 0.0;
  dh_dq[15] = 0.0;
  dh_dq[16] = 0.0;
  dh_dq[17] = 0.0;
  dh_dq[18] = t13;
  dh_dq[19] = 0.0;
  dh_dq[20] = 0.0;
  dh_dq[21] = (-R*k_n);
  dh_dq[22] = 0.0;
  dh_dq[23] = 0.0;
  dh_dq[24] = 0.0;
  dh_dq[25] = t13;
  dh_dq[26] = t13;
  dh_dq[27] = 0.0;
  dh_dq[28] = 0.0;
  dh_dq[29] = 0.0;
  dh_dq[30] = t14;
  dh_dq[31] = t15;
  dh_dq[32] = t16;
  dh_dq[33] = t14;
  dh_dq[34] = 0.0;
  dh_dq[35] = 0.0;
  dh_dq[36] = 0.0;
  dh_dq[37] = 0.0;
  dh_dq[38] = 0.0;
  dh_dq[39] = 0.0;
  dh_dq[40] = t17;
  dh_dq[41] = 0.0;
  dh_dq[42] = 0.0;
  dh_dq[43] = 0.0;
  dh_dq[44] = 0.0;
  dh_dq[45] = 0.0;
  dh_dq[46] = 0.0;
  dh_dq[47] = t17;
  dh_dq[48] = t14;
  dh_dq[49] = t16;
  dh_dq[50] = t16;
  dh_dq[51] = t18;
  dh_dq[52] = 0.0;
  dh_dq[53] = 0.0;
  dh_dq[54] = t15;
  dh_dq[55] = t14;
  dh_dq[56] = t14;
  dh_dq[57] = t16;
  dh_dq[58] = 0.0;
  dh_dq[59] = 0.0;
  dh_dq[60] = t18;
  dh_dq[61] = t15;
  dh_dq[62] = t16;
  dh_dq[63] = t18;
  dh_dq[64] = 0.0;
  dh_dq[65] = 0.0;
  dh_dq[66] = 0.0;
  dh_dq[67] = 0.0;
  dh_dq[68] = 0.0;
  dh_dq[69] = 0.0;
  dh_dq[70] = t17;
  dh_dq[71] = 0.0;
  dh_dq[72] = 0.0;
  dh_dq[73] = 0.0;
  dh_dq[74] = 0.0;
  dh_dq[75] = 0.0;
  dh_dq[76] = 0.0;
  dh_dq[77] = t17;
  dh_dq[78] = t18;
  dh_dq[79] = t16;
  dh_dq[80] = t16;
  dh_dq[81] = t14;
  dh_dq[82] = 0.0;
  dh_dq[83] = 0.0;
  dh_dq[84] = t15;
  dh_dq[85] = t18;
  dh_dq[86] = t18;
  dh_dq[87] = t16;
  dh_dq[88] = 0.0;
  dh_dq[89] = 0.0;
}

// boundary_functions computed in T (compensated.cpp: T = double-double), for h_c near
// total loss of contact, where f_initial and k_n Δu_n cancel. dh_dq may be null.
template <class T>
inline void compensated_boundary_functions(const ContactParams& p, const double* q, T* h, T* dh_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T k1 = q[4];
  const T k2 = q[5];
  const T R = p.R;
  const T k_n = p.k_n;
  const T k_t = p.k_t;
  const T mu = p.mu;
  const T f_initial = p.f_initial;
  // intermediate terms
  const T t0 = R*e11*k_n;
  const T t1 = (-R*e12*k_t);
  const T t2 = R*e11*k_n*mu;
  const T t3 = R*e21*k_t;
  const T t4 = R*e22*k_n*mu;
  const T t5 = (R*R);
  const T t6 = (-2.0*t5*k1*k_t);
  const T t7 = (-2.0*t5*k2*k_t);
  const T t8 = (-R*e22*k_n*mu);
  const T t9 = R*e12*k_t;
  const T t10 = (-R*e11*k_t);
  const T t11 = R*e22*k_t;
  const T t12 = (-R*e11*k_n*mu);
  // outputs
  h[0] = (t0 + R*e22*k_n + f_initial);
  h[1] = 0.0;
  h[2] = 0.0;
  h[3] = ((-R*e22*k_n) + t0);
  h[4] = (R*e12*k_n + R*e21*k_n);
  h[5] = (t1 + t2 + t3 + t4 + f_initial*mu);
  h[6] = t6;
  h[7] = t7;
  h[8] = (t8 + t2 + t9 + t3);
  h[9] = (t10 + R*e12*k_n*mu + R*e21*k_n*mu + t11);
  h[10] = (t12 + t1 + t8 - f_initial*mu + t3);
  h[11] = t6;
  h[12] = t7;
  h[13] = (t12 + t9 + t3 + t4);
  h[14] = (t10 - R*e12*k_n*mu - R*e21*k_n*mu + t11);
  if (!dh_dq) return;  // values only
  // intermediate terms (derivatives)
  const T t13 = R*k_n;
  const T t14 = R*k_n*mu;
  const T t15 = (-R*k_t);
  const T t16 = R*k_t;
  const T t17 = (-2.0*t5*k_t);
  const T t18 = (-R*k_n*mu);
  // outputs (derivatives)
  dh_dq[0] = t13;
  dh_dq[1] = 0.0;
  dh_dq[2] = 0.0;
  dh_dq[3] = t13;
  dh_dq[4] = 0.0;
  dh_dq[5] = 0.0;
  dh_dq[6] = 0.0;
  dh_dq[7] = 0.0;
  dh_dq[8] = 0.0;
  dh_dq[9] = 0.0;
  dh_dq[10] = 0.0;
  dh_dq[11] = 0.0;
  dh_dq[12] = 0.0;
  dh_dq[13] = 0.0;
  dh_dq[14] = 0.0;
  dh_dq[15] = 0.0;
  dh_dq[16] = 0.0;
  dh_dq[17] = 0.0;
  dh_dq[18] = t13;
  dh_dq[19] = 0.0;
  dh_dq[20] = 0.0;
  dh_dq[21] = (-R*k_n);
  dh_dq[22] = 0.0;
  dh_dq[23] = 0.0;
  dh_dq[24] = 0.0;
  dh_dq[25] = t13;
  dh_dq[26] = t13;
  dh_dq[27] = 0.0;
  dh_dq[28] = 0.0;
  dh_dq[29] = 0.0;
  dh_dq[30] = t14;
  dh_dq[31] = t15;
  dh_dq[32] = t16;
  dh_dq[33] = t14;
  dh_dq[34] = 0.0;
  dh_dq[35] = 0.0;
  dh_dq[36] = 0.0;
  dh_dq[37] = 0.0;
  dh_dq[38] = 0.0;
  dh_dq[39] = 0.0;
  dh_dq[40] = t17;
  dh_dq[41] = 0.0;
  dh_dq[42] = 0.0;
  dh_dq[43] = 0.0;
  dh_dq[44] = 0.0;
  dh_dq[45] = 0.0;
  dh_dq[46] = 0.0;
  dh_dq[47] = t17;
  dh_dq[48] = t14;
  dh_dq[49] = t16;
  dh_dq[50] = t16;
  dh_dq[51] = t18;
  dh_dq[52] = 0.0;
  dh_dq[53] = 0.0;
  dh_dq[54] = t15;
  dh_dq[55] = t14;
  dh_dq[56] = t14;
  dh_dq[57] = t16;
  dh_dq[58] = 0.0;
  dh_dq[59] = 0.0;
  dh_dq[60] = t18;
  dh_dq[61] = t15;
  dh_dq[62] = t16;
  dh_dq[63] = t18;
  dh_dq[64] = 0.0;
  dh_dq[65] = 0.0;
  dh_dq[66] = 0.0;
  dh_dq[67] = 0.0;
  dh_dq[68] = 0.0;
  dh_dq[69] = 0.0;
  dh_dq[70] = t17;
  dh_dq[71] = 0.0;
  dh_dq[72] = 0.0;
  dh_dq[73] = 0.0;
  dh_dq[74] = 0.0;
  dh_dq[75] = 0.0;
  dh_dq[76] = 0.0;
  dh_dq[77] = t17;
  dh_dq[78] = t18;
  dh_dq[79] = t16;
  dh_dq[80] = t16;
  dh_dq[81] = t14;
  dh_dq[82] = 0.0;
  dh_dq[83] = 0.0;
  dh_dq[84] = t15;
  dh_dq[85] = t18;
  dh_dq[86] = t18;
  dh_dq[87] = t16;
  dh_dq[88] = 0.0;
  dh_dq[89] = 0.0;
}

// The second yield condition (rolling): 4 boundary functions g_f, f = 2p (g_+) and 2p + 1
// (g_-) of pair p; a contact of tangential mode m uses the pair starting at kRollingPair[m].
// In contact: roll_plus <=> g_+ >= 0, roll_minus <=> g_- <= 0, else roll_stick.
inline constexpr int kRollingFunctions = 4;
inline constexpr int kRollingPair[4] = {-1, 0, 0, 2};

// g_f(θ) = h[5f] + h[5f+1] cos θ + h[5f+2] sin θ + h[5f+3] cos 2θ + h[5f+4] sin 2θ;
// dh_dq[(5f+c)*6 + j] = ∂h[5f+c]/∂q_j (dh_dq may be null: then only h is computed).
inline void rolling_boundary_functions(const ContactParams& p, const double* q, double* h, double* dh_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double k_ns = p.k_ns;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  // intermediate terms
  const double t0 = (R*R);
  const double t1 = t0*e11*eta_r*k_n;
  const double t2 = t0*e22*eta_r*k_n;
  const double t3 = (R*eta_r*f_initial + t1 + t2);
  const double t4 = 2.0*R*k1*k_s;
  const double t5 = 2.0*R*k2*k_s;
  const double t6 = (-t0*e22*eta_r*k_n);
  const double t7 = (t6 + t1);
  const double t8 = (t0*e12*eta_r*k_n + t0*e21*eta_r*k_n);
  const double t9 = (-t0*e11*eta_r*k_n);
  const double t10 = ((-R*eta_r*f_initial) + t9 + t6);
  const double t11 = (t9 + t2);
  const double t12 = ((-t0*e12*eta_r*k_n) - t0*e21*eta_r*k_n);
  const double t13 = 2.0*R*k1*k_ns;
  const double t14 = 2.0*R*k2*k_ns;
  // outputs
  h[0] = t3;
  h[1] = t4;
  h[2] = t5;
  h[3] = t7;
  h[4] = t8;
  h[5] = t10;
  h[6] = t4;
  h[7] = t5;
  h[8] = t11;
  h[9] = t12;
  h[10] = t3;
  h[11] = t13;
  h[12] = t14;
  h[13] = t7;
  h[14] = t8;
  h[15] = t10;
  h[16] = t13;
  h[17] = t14;
  h[18] = t11;
  h[19] = t12;
  if (!dh_dq) return;  // values only
  // intermediate terms (derivatives)
  const double t15 = t0*eta_r*k_n;
  const double t16 = 2.0*R*k_s;
  const double t17 = (-t0*eta_r*k_n);
  const double t18 = 2.0*R*k_ns;
  // outputs (derivatives)
  dh_dq[0] = t15;
  dh_dq[1] = 0.0;
  dh_dq[2] = 0.0;
  dh_dq[3] = t15;
  dh_dq[4] = 0.0;
  dh_dq[5] = 0.0;
  dh_dq[6] = 0.0;
  dh_dq[7] = 0.0;
  dh_dq[8] = 0.0;
  dh_dq[9] = 0.0;
  dh_dq[10] = t16;
  dh_dq[11] = 0.0;
  dh_dq[12] = 0.0;
  dh_dq[13] = 0.0;
  dh_dq[14] = 0.0;
  dh_dq[15] = 0.0;
  dh_dq[16] = 0.0;
  dh_dq[17] = t16;
  dh_dq[18] = t15;
  dh_dq[19] = 0.0;
  dh_dq[20] = 0.0;
  dh_dq[21] = t17;
  dh_dq[22] = 0.0;
  dh_dq[23] = 0.0;
  dh_dq[24] = 0.0;
  dh_dq[25] = t15;
  dh_dq[26] = t15;
  dh_dq[27] = 0.0;
  dh_dq[28] = 0.0;
  dh_dq[29] = 0.0;
  dh_dq[30] = t17;
  dh_dq[31] = 0.0;
  dh_dq[32] = 0.0;
  dh_dq[33] = t17;
  dh_dq[34] = 0.0;
  dh_dq[35] = 0.0;
  dh_dq[36] = 0.0;
  dh_dq[37] = 0.0;
  dh_dq[38] = 0.0;
  dh_dq[39] = 0.0;
  dh_dq[40] = t16;
  dh_dq[41] = 0.0;
  dh_dq[42] = 0.0;
  dh_dq[43] = 0.0;
  dh_dq[44] = 0.0;
  dh_dq[45] = 0.0;
  dh_dq[46] = 0.0;
  dh_dq[47] = t16;
  dh_dq[48] = t17;
  dh_dq[49] = 0.0;
  dh_dq[50] = 0.0;
  dh_dq[51] = t15;
  dh_dq[52] = 0.0;
  dh_dq[53] = 0.0;
  dh_dq[54] = 0.0;
  dh_dq[55] = t17;
  dh_dq[56] = t17;
  dh_dq[57] = 0.0;
  dh_dq[58] = 0.0;
  dh_dq[59] = 0.0;
  dh_dq[60] = t15;
  dh_dq[61] = 0.0;
  dh_dq[62] = 0.0;
  dh_dq[63] = t15;
  dh_dq[64] = 0.0;
  dh_dq[65] = 0.0;
  dh_dq[66] = 0.0;
  dh_dq[67] = 0.0;
  dh_dq[68] = 0.0;
  dh_dq[69] = 0.0;
  dh_dq[70] = t18;
  dh_dq[71] = 0.0;
  dh_dq[72] = 0.0;
  dh_dq[73] = 0.0;
  dh_dq[74] = 0.0;
  dh_dq[75] = 0.0;
  dh_dq[76] = 0.0;
  dh_dq[77] = t18;
  dh_dq[78] = t15;
  dh_dq[79] = 0.0;
  dh_dq[80] = 0.0;
  dh_dq[81] = t17;
  dh_dq[82] = 0.0;
  dh_dq[83] = 0.0;
  dh_dq[84] = 0.0;
  dh_dq[85] = t15;
  dh_dq[86] = t15;
  dh_dq[87] = 0.0;
  dh_dq[88] = 0.0;
  dh_dq[89] = 0.0;
  dh_dq[90] = t17;
  dh_dq[91] = 0.0;
  dh_dq[92] = 0.0;
  dh_dq[93] = t17;
  dh_dq[94] = 0.0;
  dh_dq[95] = 0.0;
  dh_dq[96] = 0.0;
  dh_dq[97] = 0.0;
  dh_dq[98] = 0.0;
  dh_dq[99] = 0.0;
  dh_dq[100] = t18;
  dh_dq[101] = 0.0;
  dh_dq[102] = 0.0;
  dh_dq[103] = 0.0;
  dh_dq[104] = 0.0;
  dh_dq[105] = 0.0;
  dh_dq[106] = 0.0;
  dh_dq[107] = t18;
  dh_dq[108] = t17;
  dh_dq[109] = 0.0;
  dh_dq[110] = 0.0;
  dh_dq[111] = t15;
  dh_dq[112] = 0.0;
  dh_dq[113] = 0.0;
  dh_dq[114] = 0.0;
  dh_dq[115] = t17;
  dh_dq[116] = t17;
  dh_dq[117] = 0.0;
  dh_dq[118] = 0.0;
  dh_dq[119] = 0.0;
}

// rolling_boundary_functions computed in T (compensated.cpp: T = double-double).
template <class T>
inline void compensated_rolling_boundary_functions(const ContactParams& p, const double* q, T* h, T* dh_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T k1 = q[4];
  const T k2 = q[5];
  const T R = p.R;
  const T k_n = p.k_n;
  const T k_s = p.k_s;
  const T k_ns = p.k_ns;
  const T f_initial = p.f_initial;
  const T eta_r = p.eta_r;
  // intermediate terms
  const T t0 = (R*R);
  const T t1 = t0*e11*eta_r*k_n;
  const T t2 = t0*e22*eta_r*k_n;
  const T t3 = (R*eta_r*f_initial + t1 + t2);
  const T t4 = 2.0*R*k1*k_s;
  const T t5 = 2.0*R*k2*k_s;
  const T t6 = (-t0*e22*eta_r*k_n);
  const T t7 = (t6 + t1);
  const T t8 = (t0*e12*eta_r*k_n + t0*e21*eta_r*k_n);
  const T t9 = (-t0*e11*eta_r*k_n);
  const T t10 = ((-R*eta_r*f_initial) + t9 + t6);
  const T t11 = (t9 + t2);
  const T t12 = ((-t0*e12*eta_r*k_n) - t0*e21*eta_r*k_n);
  const T t13 = 2.0*R*k1*k_ns;
  const T t14 = 2.0*R*k2*k_ns;
  // outputs
  h[0] = t3;
  h[1] = t4;
  h[2] = t5;
  h[3] = t7;
  h[4] = t8;
  h[5] = t10;
  h[6] = t4;
  h[7] = t5;
  h[8] = t11;
  h[9] = t12;
  h[10] = t3;
  h[11] = t13;
  h[12] = t14;
  h[13] = t7;
  h[14] = t8;
  h[15] = t10;
  h[16] = t13;
  h[17] = t14;
  h[18] = t11;
  h[19] = t12;
  if (!dh_dq) return;  // values only
  // intermediate terms (derivatives)
  const T t15 = t0*eta_r*k_n;
  const T t16 = 2.0*R*k_s;
  const T t17 = (-t0*eta_r*k_n);
  const T t18 = 2.0*R*k_ns;
  // outputs (derivatives)
  dh_dq[0] = t15;
  dh_dq[1] = 0.0;
  dh_dq[2] = 0.0;
  dh_dq[3] = t15;
  dh_dq[4] = 0.0;
  dh_dq[5] = 0.0;
  dh_dq[6] = 0.0;
  dh_dq[7] = 0.0;
  dh_dq[8] = 0.0;
  dh_dq[9] = 0.0;
  dh_dq[10] = t16;
  dh_dq[11] = 0.0;
  dh_dq[12] = 0.0;
  dh_dq[13] = 0.0;
  dh_dq[14] = 0.0;
  dh_dq[15] = 0.0;
  dh_dq[16] = 0.0;
  dh_dq[17] = t16;
  dh_dq[18] = t15;
  dh_dq[19] = 0.0;
  dh_dq[20] = 0.0;
  dh_dq[21] = t17;
  dh_dq[22] = 0.0;
  dh_dq[23] = 0.0;
  dh_dq[24] = 0.0;
  dh_dq[25] = t15;
  dh_dq[26] = t15;
  dh_dq[27] = 0.0;
  dh_dq[28] = 0.0;
  dh_dq[29] = 0.0;
  dh_dq[30] = t17;
  dh_dq[31] = 0.0;
  dh_dq[32] = 0.0;
  dh_dq[33] = t17;
  dh_dq[34] = 0.0;
  dh_dq[35] = 0.0;
  dh_dq[36] = 0.0;
  dh_dq[37] = 0.0;
  dh_dq[38] = 0.0;
  dh_dq[39] = 0.0;
  dh_dq[40] = t16;
  dh_dq[41] = 0.0;
  dh_dq[42] = 0.0;
  dh_dq[43] = 0.0;
  dh_dq[44] = 0.0;
  dh_dq[45] = 0.0;
  dh_dq[46] = 0.0;
  dh_dq[47] = t16;
  dh_dq[48] = t17;
  dh_dq[49] = 0.0;
  dh_dq[50] = 0.0;
  dh_dq[51] = t15;
  dh_dq[52] = 0.0;
  dh_dq[53] = 0.0;
  dh_dq[54] = 0.0;
  dh_dq[55] = t17;
  dh_dq[56] = t17;
  dh_dq[57] = 0.0;
  dh_dq[58] = 0.0;
  dh_dq[59] = 0.0;
  dh_dq[60] = t15;
  dh_dq[61] = 0.0;
  dh_dq[62] = 0.0;
  dh_dq[63] = t15;
  dh_dq[64] = 0.0;
  dh_dq[65] = 0.0;
  dh_dq[66] = 0.0;
  dh_dq[67] = 0.0;
  dh_dq[68] = 0.0;
  dh_dq[69] = 0.0;
  dh_dq[70] = t18;
  dh_dq[71] = 0.0;
  dh_dq[72] = 0.0;
  dh_dq[73] = 0.0;
  dh_dq[74] = 0.0;
  dh_dq[75] = 0.0;
  dh_dq[76] = 0.0;
  dh_dq[77] = t18;
  dh_dq[78] = t15;
  dh_dq[79] = 0.0;
  dh_dq[80] = 0.0;
  dh_dq[81] = t17;
  dh_dq[82] = 0.0;
  dh_dq[83] = 0.0;
  dh_dq[84] = 0.0;
  dh_dq[85] = t15;
  dh_dq[86] = t15;
  dh_dq[87] = 0.0;
  dh_dq[88] = 0.0;
  dh_dq[89] = 0.0;
  dh_dq[90] = t17;
  dh_dq[91] = 0.0;
  dh_dq[92] = 0.0;
  dh_dq[93] = t17;
  dh_dq[94] = 0.0;
  dh_dq[95] = 0.0;
  dh_dq[96] = 0.0;
  dh_dq[97] = 0.0;
  dh_dq[98] = 0.0;
  dh_dq[99] = 0.0;
  dh_dq[100] = t18;
  dh_dq[101] = 0.0;
  dh_dq[102] = 0.0;
  dh_dq[103] = 0.0;
  dh_dq[104] = 0.0;
  dh_dq[105] = 0.0;
  dh_dq[106] = 0.0;
  dh_dq[107] = t18;
  dh_dq[108] = t17;
  dh_dq[109] = 0.0;
  dh_dq[110] = 0.0;
  dh_dq[111] = t15;
  dh_dq[112] = 0.0;
  dh_dq[113] = 0.0;
  dh_dq[114] = 0.0;
  dh_dq[115] = t17;
  dh_dq[116] = t17;
  dh_dq[117] = 0.0;
  dh_dq[118] = 0.0;
  dh_dq[119] = 0.0;
}

// F with g_+ = F h_c, g_- = -F h_c at κ = 0: where F > 0 every contact roll-sticks at κ = 0.
inline void kappa0_stick_factor(const ContactParams& p, double* out) {
  // inputs
  const double R = p.R;
  const double eta_r = p.eta_r;
  // outputs
  *out = R*eta_r;
}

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
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (1.0/2.0)*R*chi*k_n;
  const double t1 = (3.0/4.0)*R*k_n;
  const double t2 = (7.0/8.0)*R*chi*k_n;
  const double t3 = (1.0/2.0)*R*k_n*mu;
  const double t4 = (1.0/8.0)*R*chi*k_n*mu;
  const double t5 = (1.0/4.0)*R*k_n;
  const double t6 = (1.0/4.0)*R*chi*k_n*mu;
  const double t7 = (1.0/4.0)*R*k_n*mu;
  const double t8 = (1.0/8.0)*R*chi*k_n;
  const double t9 = (1.0/2.0)*R*k_n;
  const double t10 = (t9 + t8);
  const double t11 = (-(1.0/4.0)*R*k_n*mu);
  const double t12 = (1.0/4.0)*R*chi*k_n;
  const double t13 = (t12 + t5);
  const double t14 = (-(1.0/8.0)*R*chi*k_n*mu);
  const double t15 = (t14 + t3);
  const double t16 = (-(1.0/4.0)*R*k_n);
  const double t17 = (t11 + t6);
  const double t18 = (-(1.0/8.0)*R*chi*k_n);
  const double t19 = (-(1.0/2.0)*R*chi*k_n*mu);
  const double t20 = (-R*k_n*mu);
  const double t21 = (t18 + t9);
  const double t22 = (t16 + t12);
  const double t23 = (-(1.0/2.0)*R*k_n*mu);
  const double t24 = (t23 + t14);
  const double t25 = (-(1.0/4.0)*R*chi*k_n*mu);
  const double t26 = (t25 + t11);
  const double t27 = (-(1.0/2.0)*R*chi*k_n);
  const double t28 = (R*R);
  const double t29 = (3.0/2.0)*t28*k_n*mu;
  const double t30 = (1.0/2.0)*t28*k_n*mu;
  const double t31 = (3.0/4.0)*t28*chi*k_n*mu;
  const double t32 = (1.0/4.0)*t28*chi*k_n*mu;
  const double t33 = (t30 + t32);
  const double t34 = (-(1.0/2.0)*t28*k_n*mu);
  const double t35 = (t34 + t32);
  const double t36 = (-(1.0/4.0)*t28*chi*k_n*mu);
  const double t37 = (1.0/2.0)*R*chi*k_s;
  const double t38 = R*k_s;
  const double t39 = R*chi*k_s;
  const double t40 = (-(1.0/2.0)*R*chi*k_s);
  const double t41 = (1.0/2.0)*f_initial;
  const double t42 = (1.0/4.0)*chi*f_initial;
  const double t43 = (1.0/2.0)*chi*f_initial;
  const double t44 = (1.0/2.0)*f_initial*mu;
  const double t45 = (-(1.0/4.0)*chi*f_initial*mu);
  const double t46 = (-(1.0/2.0)*f_initial*mu);
  const double t47 = (-(1.0/4.0)*chi*f_initial);
  const double t48 = (1.0/2.0)*R*chi*f_initial*mu;
  const double t49 = R*f_initial*mu;
  // outputs
  D[0] = (t0 + t1)*B[0] + (t2 + R*k_n)*B[2] + (t3 + t4)*B[8] + (t0 + t5)*B[4] + (t6 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[1] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[2] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[3] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[7] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[8] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[9] = (t19 + (3.0/4.0)*R*k_n*mu)*B[0] + (t20 + (7.0/8.0)*R*chi*k_n*mu)*B[2] + t21*B[8] + (t19 + t7)*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t19 - (3.0/4.0)*R*k_n*mu)*B[0] + (t20 - (7.0/8.0)*R*chi*k_n*mu)*B[2] + t10*B[8] + (t19 + t11)*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[13] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[14] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[15] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[19] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[20] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[21] = (t27 + t1)*B[0] + ((-R*k_n) + t2)*B[2] + (t23 + t4)*B[8] + (t27 + t5)*B[4] + (t25 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = (t29 + t28*chi*k_n*mu)*B[1] + (t30 + t31)*B[3] + t32*B[5];
  D[25] = t30*B[7] + t33*B[9] + t32*B[11];
  D[26] = t30*B[7] + t33*B[9] + t32*B[11];
  D[27] = t30*B[1] + t35*B[3] + t36*B[5];
  D[28] = (t37 + t38)*B[0] + (t39 + t38)*B[2] + t37*B[4];
  D[29] = t38*B[8] + t37*B[10];
  D[30] = t30*B[7] + t33*B[9] + t32*B[11];
  D[31] = t30*B[1] + t35*B[3] + t36*B[5];
  D[32] = t30*B[1] + t35*B[3] + t36*B[5];
  D[33] = ((-t28*chi*k_n*mu) + t29)*B[7] + (t34 + t31)*B[9] + t36*B[11];
  D[34] = t38*B[8] + t37*B[10];
  D[35] = (t40 + t38)*B[0] + ((-R*k_s) + t39)*B[2] + t40*B[4];
  s[0] = (t41 + t42)*B[0] + (t43 + t41)*B[2] + t44*B[8] + t42*B[4] + (1.0/4.0)*chi*f_initial*mu*B[10] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t45 + t44)*B[0] + (t46 + (1.0/2.0)*chi*f_initial*mu)*B[2] + t41*B[8] + t45*B[4] + t42*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (t46 + t45)*B[0] + ((-(1.0/2.0)*chi*f_initial*mu) + t46)*B[2] + t41*B[8] + t45*B[4] + t42*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = (t47 + t41)*B[0] + ((-(1.0/2.0)*f_initial) + t43)*B[2] + t46*B[8] + t47*B[4] + t45*B[10] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = (t48 + t49)*B[1] + t48*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27] + k1*D[28] + k2*D[29];
  s[5] = ((-(1.0/2.0)*R*chi*f_initial*mu) + t49)*B[7] + t48*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33] + k1*D[34] + k2*D[35];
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
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (3.0/4.0)*R*k_n;
  const double t1 = (1.0/4.0)*R*k_n*mu;
  const double t2 = (1.0/4.0)*R*k_n;
  const double t3 = (-(1.0/2.0)*R*chi*k_n*mu);
  const double t4 = (-(1.0/4.0)*R*k_n*mu);
  const double t5 = R*k_s;
  const double t6 = (1.0/2.0)*f_initial;
  const double t7 = (-(1.0/4.0)*chi*f_initial*mu);
  // outputs
  D[0] = ((1.0/2.0)*R*chi*k_n + t0)*B[0];
  D[1] = t1*B[0];
  D[2] = t1*B[0];
  D[3] = t2*B[0];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t1*B[0];
  D[7] = t2*B[0];
  D[8] = t2*B[0];
  D[9] = (t3 + (3.0/4.0)*R*k_n*mu)*B[0];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t3 - (3.0/4.0)*R*k_n*mu)*B[0];
  D[13] = t2*B[0];
  D[14] = t2*B[0];
  D[15] = t4*B[0];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t2*B[0];
  D[19] = t4*B[0];
  D[20] = t4*B[0];
  D[21] = ((-(1.0/2.0)*R*chi*k_n) + t0)*B[0];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = 0.0;
  D[25] = 0.0;
  D[26] = 0.0;
  D[27] = 0.0;
  D[28] = ((1.0/2.0)*R*chi*k_s + t5)*B[0];
  D[29] = 0.0;
  D[30] = 0.0;
  D[31] = 0.0;
  D[32] = 0.0;
  D[33] = 0.0;
  D[34] = 0.0;
  D[35] = ((-(1.0/2.0)*R*chi*k_s) + t5)*B[0];
  s[0] = (t6 + (1.0/4.0)*chi*f_initial)*B[0] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t7 + (1.0/2.0)*f_initial*mu)*B[0] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = ((-(1.0/2.0)*f_initial*mu) + t7)*B[0] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = ((-(1.0/4.0)*chi*f_initial) + t6)*B[0] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = k1*D[28];
  s[5] = k2*D[35];
}

// Mode slide_plus: region_slide_plus computed in T, from B in T (ds_dq may be null).
template <class T>
inline void compensated_region_slide_plus(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T k1 = q[4];
  const T k2 = q[5];
  const T R = p.R;
  const T k_n = p.k_n;
  const T k_s = p.k_s;
  const T mu = p.mu;
  const T chi = p.chi;
  const T f_initial = p.f_initial;
  T D_local[36];
  T* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const T t0 = (1.0/2.0)*R*chi*k_n;
  const T t1 = (3.0/4.0)*R*k_n;
  const T t2 = (7.0/8.0)*R*chi*k_n;
  const T t3 = (1.0/2.0)*R*k_n*mu;
  const T t4 = (1.0/8.0)*R*chi*k_n*mu;
  const T t5 = (1.0/4.0)*R*k_n;
  const T t6 = (1.0/4.0)*R*chi*k_n*mu;
  const T t7 = (1.0/4.0)*R*k_n*mu;
  const T t8 = (1.0/8.0)*R*chi*k_n;
  const T t9 = (1.0/2.0)*R*k_n;
  const T t10 = (t9 + t8);
  const T t11 = (-(1.0/4.0)*R*k_n*mu);
  const T t12 = (1.0/4.0)*R*chi*k_n;
  const T t13 = (t12 + t5);
  const T t14 = (-(1.0/8.0)*R*chi*k_n*mu);
  const T t15 = (t14 + t3);
  const T t16 = (-(1.0/4.0)*R*k_n);
  const T t17 = (t11 + t6);
  const T t18 = (-(1.0/8.0)*R*chi*k_n);
  const T t19 = (-(1.0/2.0)*R*chi*k_n*mu);
  const T t20 = (-R*k_n*mu);
  const T t21 = (t18 + t9);
  const T t22 = (t16 + t12);
  const T t23 = (-(1.0/2.0)*R*k_n*mu);
  const T t24 = (t23 + t14);
  const T t25 = (-(1.0/4.0)*R*chi*k_n*mu);
  const T t26 = (t25 + t11);
  const T t27 = (-(1.0/2.0)*R*chi*k_n);
  const T t28 = (R*R);
  const T t29 = (3.0/2.0)*t28*k_n*mu;
  const T t30 = (1.0/2.0)*t28*k_n*mu;
  const T t31 = (3.0/4.0)*t28*chi*k_n*mu;
  const T t32 = (1.0/4.0)*t28*chi*k_n*mu;
  const T t33 = (t30 + t32);
  const T t34 = (-(1.0/2.0)*t28*k_n*mu);
  const T t35 = (t34 + t32);
  const T t36 = (-(1.0/4.0)*t28*chi*k_n*mu);
  const T t37 = (1.0/2.0)*R*chi*k_s;
  const T t38 = R*k_s;
  const T t39 = R*chi*k_s;
  const T t40 = (-(1.0/2.0)*R*chi*k_s);
  const T t41 = (1.0/2.0)*f_initial;
  const T t42 = (1.0/4.0)*chi*f_initial;
  const T t43 = (1.0/2.0)*chi*f_initial;
  const T t44 = (1.0/2.0)*f_initial*mu;
  const T t45 = (-(1.0/4.0)*chi*f_initial*mu);
  const T t46 = (-(1.0/2.0)*f_initial*mu);
  const T t47 = (-(1.0/4.0)*chi*f_initial);
  const T t48 = (1.0/2.0)*R*chi*f_initial*mu;
  const T t49 = R*f_initial*mu;
  // outputs
  D[0] = (t0 + t1)*B[0] + (t2 + R*k_n)*B[2] + (t3 + t4)*B[8] + (t0 + t5)*B[4] + (t6 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[1] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[2] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[3] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[7] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[8] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[9] = (t19 + (3.0/4.0)*R*k_n*mu)*B[0] + (t20 + (7.0/8.0)*R*chi*k_n*mu)*B[2] + t21*B[8] + (t19 + t7)*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t19 - (3.0/4.0)*R*k_n*mu)*B[0] + (t20 - (7.0/8.0)*R*chi*k_n*mu)*B[2] + t10*B[8] + (t19 + t11)*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[13] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[14] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[15] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[19] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[20] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[21] = (t27 + t1)*B[0] + ((-R*k_n) + t2)*B[2] + (t23 + t4)*B[8] + (t27 + t5)*B[4] + (t25 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = (t29 + t28*chi*k_n*mu)*B[1] + (t30 + t31)*B[3] + t32*B[5];
  D[25] = t30*B[7] + t33*B[9] + t32*B[11];
  D[26] = t30*B[7] + t33*B[9] + t32*B[11];
  D[27] = t30*B[1] + t35*B[3] + t36*B[5];
  D[28] = (t37 + t38)*B[0] + (t39 + t38)*B[2] + t37*B[4];
  D[29] = t38*B[8] + t37*B[10];
  D[30] = t30*B[7] + t33*B[9] + t32*B[11];
  D[31] = t30*B[1] + t35*B[3] + t36*B[5];
  D[32] = t30*B[1] + t35*B[3] + t36*B[5];
  D[33] = ((-t28*chi*k_n*mu) + t29)*B[7] + (t34 + t31)*B[9] + t36*B[11];
  D[34] = t38*B[8] + t37*B[10];
  D[35] = (t40 + t38)*B[0] + ((-R*k_s) + t39)*B[2] + t40*B[4];
  s[0] = (t41 + t42)*B[0] + (t43 + t41)*B[2] + t44*B[8] + t42*B[4] + (1.0/4.0)*chi*f_initial*mu*B[10] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t45 + t44)*B[0] + (t46 + (1.0/2.0)*chi*f_initial*mu)*B[2] + t41*B[8] + t45*B[4] + t42*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (t46 + t45)*B[0] + ((-(1.0/2.0)*chi*f_initial*mu) + t46)*B[2] + t41*B[8] + t45*B[4] + t42*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = (t47 + t41)*B[0] + ((-(1.0/2.0)*f_initial) + t43)*B[2] + t46*B[8] + t47*B[4] + t45*B[10] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = (t48 + t49)*B[1] + t48*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27] + k1*D[28] + k2*D[29];
  s[5] = ((-(1.0/2.0)*R*chi*f_initial*mu) + t49)*B[7] + t48*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33] + k1*D[34] + k2*D[35];
}

// Mode slide_plus: the contact at one direction, out = (Δu_n, Δu_t, Δω, f_n, f_t, M).
inline void contact_slide_plus(const ContactParams& p, const double* q, double theta, double* out) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double f_initial = p.f_initial;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  out[0] = (2.0*R*t0*e11 + 2.0*R*t1*e22 + 2.0*R*c*e12*s + 2.0*R*c*e21*s);
  out[1] = ((-2.0*R*t1*e12) - 2.0*R*c*e11*s - 2.0*t2*c*k1 - 2.0*t2*k2*s + 2.0*R*t0*e21 + 2.0*R*c*e22*s);
  out[2] = (2.0*R*c*k1 + 2.0*R*k2*s);
  out[3] = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  out[4] = ((-f_initial*mu) - 2.0*R*t0*e11*k_n*mu - 2.0*R*t1*e22*k_n*mu - 2.0*R*c*e12*k_n*mu*s - 2.0*R*c*e21*k_n*mu*s);
  out[5] = (2.0*R*c*k1*k_s + 2.0*R*k2*k_s*s);
}

// Mode slide_plus: the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)
// without the prefactor (Leibniz boundary terms, pointwise quadrature).
inline void integrand_slide_plus(const ContactParams& p, const double* q, double c, double s, double* w) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  // outputs
  const double f_n = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  const double f_t = ((-f_initial*mu) - 2.0*R*t0*e11*k_n*mu - 2.0*R*t1*e22*k_n*mu - 2.0*R*c*e12*k_n*mu*s - 2.0*R*c*e21*k_n*mu*s);
  const double M = (2.0*R*c*k1*k_s + 2.0*R*k2*k_s*s);
  // (2.1)–(2.2) from the contact's f_n, f_t, M
  // intermediate terms (derivatives)
  const double t2 = (c*c*c);
  const double t3 = (c*c*c*c);
  const double t4 = (s*s*s);
  const double t5 = (-t0*t1*chi*f_t);
  const double t6 = (-t4*c*chi*f_n);
  const double t7 = t2*chi*f_n*s;
  const double t8 = (s*s*s*s);
  const double t9 = c*f_n*s;
  // outputs (derivatives)
  w[0] = ((-t0*t1*chi*f_n) - t2*chi*f_t*s - c*f_t*s + t0*f_n + t3*chi*f_n + t4*c*chi*f_t);
  w[1] = (t5 - t1*f_t + t6 + t7 + t8*chi*f_t + t9);
  w[2] = (t5 + t6 + t0*f_t + t7 + t3*chi*f_t + t9);
  w[3] = ((-t4*c*chi*f_t) - t8*chi*f_n + t0*t1*chi*f_n + t2*chi*f_t*s + t1*f_n + c*f_t*s);
  w[4] = ((-M*t1*c*chi) - R*t2*f_t - R*(c*c*c*c*c)*chi*f_t - R*t1*c*f_t + M*t2*chi + M*c + R*t8*c*chi*f_t);
  w[5] = ((-M*t4*chi) - R*t0*f_t*s - R*t3*chi*f_t*s - R*t4*f_t + M*t0*chi*s + M*s + R*(s*s*s*s*s)*chi*f_t);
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
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (1.0/2.0)*R*chi*k_n;
  const double t1 = (3.0/4.0)*R*k_n;
  const double t2 = (7.0/8.0)*R*chi*k_n;
  const double t3 = (-(1.0/2.0)*R*k_n*mu);
  const double t4 = (-(1.0/8.0)*R*chi*k_n*mu);
  const double t5 = (1.0/4.0)*R*k_n;
  const double t6 = (-(1.0/4.0)*R*chi*k_n*mu);
  const double t7 = (-(1.0/4.0)*R*k_n*mu);
  const double t8 = (1.0/8.0)*R*chi*k_n;
  const double t9 = (1.0/2.0)*R*k_n;
  const double t10 = (t9 + t8);
  const double t11 = (1.0/4.0)*R*k_n*mu;
  const double t12 = (1.0/4.0)*R*chi*k_n;
  const double t13 = (t12 + t5);
  const double t14 = (1.0/8.0)*R*chi*k_n*mu;
  const double t15 = (t3 + t14);
  const double t16 = (-(1.0/4.0)*R*k_n);
  const double t17 = (t6 + t11);
  const double t18 = (-(1.0/8.0)*R*chi*k_n);
  const double t19 = (1.0/2.0)*R*chi*k_n*mu;
  const double t20 = R*k_n*mu;
  const double t21 = (t18 + t9);
  const double t22 = (t16 + t12);
  const double t23 = (1.0/2.0)*R*k_n*mu;
  const double t24 = (t23 + t14);
  const double t25 = (1.0/4.0)*R*chi*k_n*mu;
  const double t26 = (t25 + t11);
  const double t27 = (-(1.0/2.0)*R*chi*k_n);
  const double t28 = (R*R);
  const double t29 = (-(3.0/2.0)*t28*k_n*mu);
  const double t30 = (-(1.0/2.0)*t28*k_n*mu);
  const double t31 = (-(3.0/4.0)*t28*chi*k_n*mu);
  const double t32 = (-(1.0/4.0)*t28*chi*k_n*mu);
  const double t33 = (t30 + t32);
  const double t34 = (1.0/2.0)*t28*k_n*mu;
  const double t35 = (t32 + t34);
  const double t36 = (1.0/4.0)*t28*chi*k_n*mu;
  const double t37 = (1.0/2.0)*R*chi*k_s;
  const double t38 = R*k_s;
  const double t39 = R*chi*k_s;
  const double t40 = (-(1.0/2.0)*R*chi*k_s);
  const double t41 = (1.0/2.0)*f_initial;
  const double t42 = (1.0/4.0)*chi*f_initial;
  const double t43 = (1.0/2.0)*chi*f_initial;
  const double t44 = (-(1.0/2.0)*f_initial*mu);
  const double t45 = (1.0/4.0)*chi*f_initial*mu;
  const double t46 = (1.0/2.0)*f_initial*mu;
  const double t47 = (-(1.0/4.0)*chi*f_initial);
  const double t48 = (-R*f_initial*mu);
  const double t49 = (-(1.0/2.0)*R*chi*f_initial*mu);
  // outputs
  D[0] = (t0 + t1)*B[0] + (t2 + R*k_n)*B[2] + (t3 + t4)*B[8] + (t0 + t5)*B[4] + (t6 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[1] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[2] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[3] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[7] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[8] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[9] = ((-(3.0/4.0)*R*k_n*mu) + t19)*B[0] + ((-(7.0/8.0)*R*chi*k_n*mu) + t20)*B[2] + t21*B[8] + (t7 + t19)*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t19 + (3.0/4.0)*R*k_n*mu)*B[0] + ((7.0/8.0)*R*chi*k_n*mu + t20)*B[2] + t10*B[8] + (t19 + t11)*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[13] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[14] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[15] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[19] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[20] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[21] = (t27 + t1)*B[0] + ((-R*k_n) + t2)*B[2] + (t4 + t23)*B[8] + (t27 + t5)*B[4] + (t7 + t25)*B[10] + t8*B[6] + t4*B[12];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = ((-t28*chi*k_n*mu) + t29)*B[1] + (t30 + t31)*B[3] + t32*B[5];
  D[25] = t30*B[7] + t33*B[9] + t32*B[11];
  D[26] = t30*B[7] + t33*B[9] + t32*B[11];
  D[27] = t30*B[1] + t35*B[3] + t36*B[5];
  D[28] = (t37 + t38)*B[0] + (t39 + t38)*B[2] + t37*B[4];
  D[29] = t38*B[8] + t37*B[10];
  D[30] = t30*B[7] + t33*B[9] + t32*B[11];
  D[31] = t30*B[1] + t35*B[3] + t36*B[5];
  D[32] = t30*B[1] + t35*B[3] + t36*B[5];
  D[33] = (t29 + t28*chi*k_n*mu)*B[7] + (t31 + t34)*B[9] + t36*B[11];
  D[34] = t38*B[8] + t37*B[10];
  D[35] = (t40 + t38)*B[0] + ((-R*k_s) + t39)*B[2] + t40*B[4];
  s[0] = (t41 + t42)*B[0] + (t43 + t41)*B[2] + t44*B[8] + t42*B[4] + (-(1.0/4.0)*chi*f_initial*mu)*B[10] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t44 + t45)*B[0] + ((-(1.0/2.0)*chi*f_initial*mu) + t46)*B[2] + t41*B[8] + t45*B[4] + t42*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (t46 + t45)*B[0] + ((1.0/2.0)*chi*f_initial*mu + t46)*B[2] + t41*B[8] + t45*B[4] + t42*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = (t47 + t41)*B[0] + ((-(1.0/2.0)*f_initial) + t43)*B[2] + t46*B[8] + t47*B[4] + t45*B[10] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = (t48 + t49)*B[1] + t49*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27] + k1*D[28] + k2*D[29];
  s[5] = (t48 + (1.0/2.0)*R*chi*f_initial*mu)*B[7] + t49*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33] + k1*D[34] + k2*D[35];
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
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (3.0/4.0)*R*k_n;
  const double t1 = (-(1.0/4.0)*R*k_n*mu);
  const double t2 = (1.0/4.0)*R*k_n;
  const double t3 = (1.0/2.0)*R*chi*k_n*mu;
  const double t4 = (1.0/4.0)*R*k_n*mu;
  const double t5 = R*k_s;
  const double t6 = (1.0/2.0)*f_initial;
  const double t7 = (1.0/4.0)*chi*f_initial*mu;
  // outputs
  D[0] = ((1.0/2.0)*R*chi*k_n + t0)*B[0];
  D[1] = t1*B[0];
  D[2] = t1*B[0];
  D[3] = t2*B[0];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t1*B[0];
  D[7] = t2*B[0];
  D[8] = t2*B[0];
  D[9] = ((-(3.0/4.0)*R*k_n*mu) + t3)*B[0];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t3 + (3.0/4.0)*R*k_n*mu)*B[0];
  D[13] = t2*B[0];
  D[14] = t2*B[0];
  D[15] = t4*B[0];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t2*B[0];
  D[19] = t4*B[0];
  D[20] = t4*B[0];
  D[21] = ((-(1.0/2.0)*R*chi*k_n) + t0)*B[0];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = 0.0;
  D[25] = 0.0;
  D[26] = 0.0;
  D[27] = 0.0;
  D[28] = ((1.0/2.0)*R*chi*k_s + t5)*B[0];
  D[29] = 0.0;
  D[30] = 0.0;
  D[31] = 0.0;
  D[32] = 0.0;
  D[33] = 0.0;
  D[34] = 0.0;
  D[35] = ((-(1.0/2.0)*R*chi*k_s) + t5)*B[0];
  s[0] = (t6 + (1.0/4.0)*chi*f_initial)*B[0] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = ((-(1.0/2.0)*f_initial*mu) + t7)*B[0] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = ((1.0/2.0)*f_initial*mu + t7)*B[0] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = ((-(1.0/4.0)*chi*f_initial) + t6)*B[0] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = k1*D[28];
  s[5] = k2*D[35];
}

// Mode slide_minus: region_slide_minus computed in T, from B in T (ds_dq may be null).
template <class T>
inline void compensated_region_slide_minus(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T k1 = q[4];
  const T k2 = q[5];
  const T R = p.R;
  const T k_n = p.k_n;
  const T k_s = p.k_s;
  const T mu = p.mu;
  const T chi = p.chi;
  const T f_initial = p.f_initial;
  T D_local[36];
  T* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const T t0 = (1.0/2.0)*R*chi*k_n;
  const T t1 = (3.0/4.0)*R*k_n;
  const T t2 = (7.0/8.0)*R*chi*k_n;
  const T t3 = (-(1.0/2.0)*R*k_n*mu);
  const T t4 = (-(1.0/8.0)*R*chi*k_n*mu);
  const T t5 = (1.0/4.0)*R*k_n;
  const T t6 = (-(1.0/4.0)*R*chi*k_n*mu);
  const T t7 = (-(1.0/4.0)*R*k_n*mu);
  const T t8 = (1.0/8.0)*R*chi*k_n;
  const T t9 = (1.0/2.0)*R*k_n;
  const T t10 = (t9 + t8);
  const T t11 = (1.0/4.0)*R*k_n*mu;
  const T t12 = (1.0/4.0)*R*chi*k_n;
  const T t13 = (t12 + t5);
  const T t14 = (1.0/8.0)*R*chi*k_n*mu;
  const T t15 = (t3 + t14);
  const T t16 = (-(1.0/4.0)*R*k_n);
  const T t17 = (t6 + t11);
  const T t18 = (-(1.0/8.0)*R*chi*k_n);
  const T t19 = (1.0/2.0)*R*chi*k_n*mu;
  const T t20 = R*k_n*mu;
  const T t21 = (t18 + t9);
  const T t22 = (t16 + t12);
  const T t23 = (1.0/2.0)*R*k_n*mu;
  const T t24 = (t23 + t14);
  const T t25 = (1.0/4.0)*R*chi*k_n*mu;
  const T t26 = (t25 + t11);
  const T t27 = (-(1.0/2.0)*R*chi*k_n);
  const T t28 = (R*R);
  const T t29 = (-(3.0/2.0)*t28*k_n*mu);
  const T t30 = (-(1.0/2.0)*t28*k_n*mu);
  const T t31 = (-(3.0/4.0)*t28*chi*k_n*mu);
  const T t32 = (-(1.0/4.0)*t28*chi*k_n*mu);
  const T t33 = (t30 + t32);
  const T t34 = (1.0/2.0)*t28*k_n*mu;
  const T t35 = (t32 + t34);
  const T t36 = (1.0/4.0)*t28*chi*k_n*mu;
  const T t37 = (1.0/2.0)*R*chi*k_s;
  const T t38 = R*k_s;
  const T t39 = R*chi*k_s;
  const T t40 = (-(1.0/2.0)*R*chi*k_s);
  const T t41 = (1.0/2.0)*f_initial;
  const T t42 = (1.0/4.0)*chi*f_initial;
  const T t43 = (1.0/2.0)*chi*f_initial;
  const T t44 = (-(1.0/2.0)*f_initial*mu);
  const T t45 = (1.0/4.0)*chi*f_initial*mu;
  const T t46 = (1.0/2.0)*f_initial*mu;
  const T t47 = (-(1.0/4.0)*chi*f_initial);
  const T t48 = (-R*f_initial*mu);
  const T t49 = (-(1.0/2.0)*R*chi*f_initial*mu);
  // outputs
  D[0] = (t0 + t1)*B[0] + (t2 + R*k_n)*B[2] + (t3 + t4)*B[8] + (t0 + t5)*B[4] + (t6 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[1] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[2] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[3] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[7] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[8] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[9] = ((-(3.0/4.0)*R*k_n*mu) + t19)*B[0] + ((-(7.0/8.0)*R*chi*k_n*mu) + t20)*B[2] + t21*B[8] + (t7 + t19)*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t19 + (3.0/4.0)*R*k_n*mu)*B[0] + ((7.0/8.0)*R*chi*k_n*mu + t20)*B[2] + t10*B[8] + (t19 + t11)*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[13] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[14] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[15] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[19] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[20] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[21] = (t27 + t1)*B[0] + ((-R*k_n) + t2)*B[2] + (t4 + t23)*B[8] + (t27 + t5)*B[4] + (t7 + t25)*B[10] + t8*B[6] + t4*B[12];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = ((-t28*chi*k_n*mu) + t29)*B[1] + (t30 + t31)*B[3] + t32*B[5];
  D[25] = t30*B[7] + t33*B[9] + t32*B[11];
  D[26] = t30*B[7] + t33*B[9] + t32*B[11];
  D[27] = t30*B[1] + t35*B[3] + t36*B[5];
  D[28] = (t37 + t38)*B[0] + (t39 + t38)*B[2] + t37*B[4];
  D[29] = t38*B[8] + t37*B[10];
  D[30] = t30*B[7] + t33*B[9] + t32*B[11];
  D[31] = t30*B[1] + t35*B[3] + t36*B[5];
  D[32] = t30*B[1] + t35*B[3] + t36*B[5];
  D[33] = (t29 + t28*chi*k_n*mu)*B[7] + (t31 + t34)*B[9] + t36*B[11];
  D[34] = t38*B[8] + t37*B[10];
  D[35] = (t40 + t38)*B[0] + ((-R*k_s) + t39)*B[2] + t40*B[4];
  s[0] = (t41 + t42)*B[0] + (t43 + t41)*B[2] + t44*B[8] + t42*B[4] + (-(1.0/4.0)*chi*f_initial*mu)*B[10] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t44 + t45)*B[0] + ((-(1.0/2.0)*chi*f_initial*mu) + t46)*B[2] + t41*B[8] + t45*B[4] + t42*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (t46 + t45)*B[0] + ((1.0/2.0)*chi*f_initial*mu + t46)*B[2] + t41*B[8] + t45*B[4] + t42*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = (t47 + t41)*B[0] + ((-(1.0/2.0)*f_initial) + t43)*B[2] + t46*B[8] + t47*B[4] + t45*B[10] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = (t48 + t49)*B[1] + t49*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27] + k1*D[28] + k2*D[29];
  s[5] = (t48 + (1.0/2.0)*R*chi*f_initial*mu)*B[7] + t49*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33] + k1*D[34] + k2*D[35];
}

// Mode slide_minus: the contact at one direction, out = (Δu_n, Δu_t, Δω, f_n, f_t, M).
inline void contact_slide_minus(const ContactParams& p, const double* q, double theta, double* out) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double f_initial = p.f_initial;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  out[0] = (2.0*R*t0*e11 + 2.0*R*t1*e22 + 2.0*R*c*e12*s + 2.0*R*c*e21*s);
  out[1] = ((-2.0*R*t1*e12) - 2.0*R*c*e11*s - 2.0*t2*c*k1 - 2.0*t2*k2*s + 2.0*R*t0*e21 + 2.0*R*c*e22*s);
  out[2] = (2.0*R*c*k1 + 2.0*R*k2*s);
  out[3] = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  out[4] = (2.0*R*t0*e11*k_n*mu + 2.0*R*t1*e22*k_n*mu + 2.0*R*c*e12*k_n*mu*s + 2.0*R*c*e21*k_n*mu*s + f_initial*mu);
  out[5] = (2.0*R*c*k1*k_s + 2.0*R*k2*k_s*s);
}

// Mode slide_minus: the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)
// without the prefactor (Leibniz boundary terms, pointwise quadrature).
inline void integrand_slide_minus(const ContactParams& p, const double* q, double c, double s, double* w) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  // outputs
  const double f_n = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  const double f_t = (2.0*R*t0*e11*k_n*mu + 2.0*R*t1*e22*k_n*mu + 2.0*R*c*e12*k_n*mu*s + 2.0*R*c*e21*k_n*mu*s + f_initial*mu);
  const double M = (2.0*R*c*k1*k_s + 2.0*R*k2*k_s*s);
  // (2.1)–(2.2) from the contact's f_n, f_t, M
  // intermediate terms (derivatives)
  const double t2 = (c*c*c);
  const double t3 = (c*c*c*c);
  const double t4 = (s*s*s);
  const double t5 = (-t0*t1*chi*f_t);
  const double t6 = (-t4*c*chi*f_n);
  const double t7 = t2*chi*f_n*s;
  const double t8 = (s*s*s*s);
  const double t9 = c*f_n*s;
  // outputs (derivatives)
  w[0] = ((-t0*t1*chi*f_n) - t2*chi*f_t*s - c*f_t*s + t0*f_n + t3*chi*f_n + t4*c*chi*f_t);
  w[1] = (t5 - t1*f_t + t6 + t7 + t8*chi*f_t + t9);
  w[2] = (t5 + t6 + t0*f_t + t7 + t3*chi*f_t + t9);
  w[3] = ((-t4*c*chi*f_t) - t8*chi*f_n + t0*t1*chi*f_n + t2*chi*f_t*s + t1*f_n + c*f_t*s);
  w[4] = ((-M*t1*c*chi) - R*t2*f_t - R*(c*c*c*c*c)*chi*f_t - R*t1*c*f_t + M*t2*chi + M*c + R*t8*c*chi*f_t);
  w[5] = ((-M*t4*chi) - R*t0*f_t*s - R*t3*chi*f_t*s - R*t4*f_t + M*t0*chi*s + M*s + R*(s*s*s*s*s)*chi*f_t);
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
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double k_ns = p.k_ns;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (1.0/2.0)*R*chi*k_n;
  const double t1 = (1.0/4.0)*R*k_t;
  const double t2 = (3.0/4.0)*R*k_n;
  const double t3 = (1.0/8.0)*R*chi*k_t;
  const double t4 = (7.0/8.0)*R*chi*k_n;
  const double t5 = (-(1.0/4.0)*R*k_t);
  const double t6 = (1.0/4.0)*R*k_n;
  const double t7 = (-(1.0/8.0)*R*chi*k_t);
  const double t8 = (1.0/8.0)*R*chi*k_n;
  const double t9 = (t7 + t8);
  const double t10 = (1.0/2.0)*R*k_n;
  const double t11 = (1.0/2.0)*R*k_t;
  const double t12 = (t7 + t10 + t11 + t8);
  const double t13 = (1.0/4.0)*R*chi*k_n;
  const double t14 = (1.0/4.0)*R*chi*k_t;
  const double t15 = (t5 + t13 + t14 + t6);
  const double t16 = (-(1.0/2.0)*R*k_t);
  const double t17 = (t16 + t7 + t10 + t8);
  const double t18 = (-(1.0/4.0)*R*chi*k_t);
  const double t19 = (t18 + t5 + t13 + t6);
  const double t20 = (t5 + t6);
  const double t21 = (-(1.0/4.0)*R*k_n);
  const double t22 = (t21 + t1);
  const double t23 = (-(1.0/8.0)*R*chi*k_n);
  const double t24 = (t23 + t3);
  const double t25 = (R*R);
  const double t26 = (1.0/2.0)*t25*k_t;
  const double t27 = (1.0/4.0)*t25*chi*k_t;
  const double t28 = (t26 + t27);
  const double t29 = (-(1.0/2.0)*t25*k_t);
  const double t30 = (t29 + t27);
  const double t31 = (-(1.0/4.0)*t25*chi*k_t);
  const double t32 = (-(1.0/2.0)*R*chi*k_t);
  const double t33 = (3.0/4.0)*R*k_t;
  const double t34 = (7.0/8.0)*R*chi*k_t;
  const double t35 = (t16 + t23 + t10 + t3);
  const double t36 = (t18 + t21 + t13 + t1);
  const double t37 = (-t25*chi*k_t);
  const double t38 = (t37 + (3.0/2.0)*t25*k_t);
  const double t39 = (t29 + (3.0/4.0)*t25*chi*k_t);
  const double t40 = (1.0/2.0)*R*chi*k_t;
  const double t41 = (t23 + t10 + t11 + t3);
  const double t42 = (t21 + t13 + t14 + t1);
  const double t43 = (t37 - (3.0/2.0)*t25*k_t);
  const double t44 = (t29 - (3.0/4.0)*t25*chi*k_t);
  const double t45 = (t29 + t31);
  const double t46 = (-(1.0/2.0)*R*chi*k_n);
  const double t47 = (t31 + t26);
  const double t48 = (1.0/2.0)*R*chi*k_ns;
  const double t49 = (R*R*R);
  const double t50 = (1.0/2.0)*t49*chi*k_t;
  const double t51 = R*k_ns;
  const double t52 = t49*k_t;
  const double t53 = R*chi*k_ns;
  const double t54 = t49*chi*k_t;
  const double t55 = (t48 + t50);
  const double t56 = (t51 + t52);
  const double t57 = (-(1.0/2.0)*R*chi*k_ns);
  const double t58 = (-(1.0/2.0)*t49*chi*k_t);
  const double t59 = (1.0/2.0)*f_initial;
  const double t60 = (1.0/4.0)*chi*f_initial;
  const double t61 = (1.0/2.0)*chi*f_initial;
  const double t62 = (-(1.0/4.0)*chi*f_initial);
  // outputs
  D[0] = (t0 + t1 + t2)*B[0] + (t3 + t4 + R*k_n)*B[2] + (t5 + t0 + t6)*B[4] + t9*B[6];
  D[1] = t12*B[8] + t15*B[10] + t9*B[12];
  D[2] = t17*B[8] + t19*B[10] + t9*B[12];
  D[3] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[4] = t26*B[7] + t28*B[9] + t27*B[11];
  D[5] = t26*B[1] + t30*B[3] + t31*B[5];
  D[6] = t12*B[8] + t15*B[10] + t9*B[12];
  D[7] = (t32 + t6 + t33)*B[0] + ((-R*k_t) + t8 + t34)*B[2] + (t32 + t21 + t1)*B[4] + t24*B[6];
  D[8] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[9] = t35*B[8] + t36*B[10] + t24*B[12];
  D[10] = t26*B[1] + t30*B[3] + t31*B[5];
  D[11] = t38*B[7] + t39*B[9] + t31*B[11];
  D[12] = t17*B[8] + t19*B[10] + t9*B[12];
  D[13] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[14] = (t40 + t6 + t33)*B[0] + (t8 + t34 + R*k_t)*B[2] + (t21 + t40 + t1)*B[4] + t24*B[6];
  D[15] = t41*B[8] + t42*B[10] + t24*B[12];
  D[16] = t43*B[1] + t44*B[3] + t31*B[5];
  D[17] = t29*B[7] + t45*B[9] + t31*B[11];
  D[18] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[19] = t35*B[8] + t36*B[10] + t24*B[12];
  D[20] = t41*B[8] + t42*B[10] + t24*B[12];
  D[21] = (t46 + t1 + t2)*B[0] + ((-R*k_n) + t3 + t4)*B[2] + (t46 + t5 + t6)*B[4] + t9*B[6];
  D[22] = t29*B[7] + t45*B[9] + t31*B[11];
  D[23] = t29*B[1] + t47*B[3] + t27*B[5];
  D[24] = t26*B[7] + t28*B[9] + t27*B[11];
  D[25] = t26*B[1] + t30*B[3] + t31*B[5];
  D[26] = t43*B[1] + t44*B[3] + t31*B[5];
  D[27] = t29*B[7] + t45*B[9] + t31*B[11];
  D[28] = (t48 + t50 + t51 + t52)*B[0] + (t53 + t51 + t54 + t52)*B[2] + t55*B[4];
  D[29] = t56*B[8] + t55*B[10];
  D[30] = t26*B[1] + t30*B[3] + t31*B[5];
  D[31] = t38*B[7] + t39*B[9] + t31*B[11];
  D[32] = t29*B[7] + t45*B[9] + t31*B[11];
  D[33] = t29*B[1] + t47*B[3] + t27*B[5];
  D[34] = t56*B[8] + t55*B[10];
  D[35] = (t57 + t58 + t51 + t52)*B[0] + ((-R*k_ns) - t52 + t53 + t54)*B[2] + (t57 + t58)*B[4];
  s[0] = (t59 + t60)*B[0] + (t61 + t59)*B[2] + t60*B[4] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3] + k1*D[4] + k2*D[5];
  s[1] = t59*B[8] + t60*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9] + k1*D[10] + k2*D[11];
  s[2] = t59*B[8] + t60*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15] + k1*D[16] + k2*D[17];
  s[3] = (t62 + t59)*B[0] + ((-(1.0/2.0)*f_initial) + t61)*B[2] + t62*B[4] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21] + k1*D[22] + k2*D[23];
  s[4] = e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27] + k1*D[28] + k2*D[29];
  s[5] = e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33] + k1*D[34] + k2*D[35];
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
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double k_ns = p.k_ns;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (1.0/4.0)*R*k_t;
  const double t1 = (3.0/4.0)*R*k_n;
  const double t2 = (1.0/4.0)*R*k_n;
  const double t3 = ((-(1.0/4.0)*R*k_t) + t2);
  const double t4 = (3.0/4.0)*R*k_t;
  const double t5 = (R*R*R);
  const double t6 = R*k_ns;
  const double t7 = t5*k_t;
  const double t8 = (1.0/2.0)*f_initial;
  // outputs
  D[0] = ((1.0/2.0)*R*chi*k_n + t0 + t1)*B[0];
  D[1] = 0.0;
  D[2] = 0.0;
  D[3] = t3*B[0];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = 0.0;
  D[7] = ((-(1.0/2.0)*R*chi*k_t) + t2 + t4)*B[0];
  D[8] = t3*B[0];
  D[9] = 0.0;
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = 0.0;
  D[13] = t3*B[0];
  D[14] = ((1.0/2.0)*R*chi*k_t + t2 + t4)*B[0];
  D[15] = 0.0;
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t3*B[0];
  D[19] = 0.0;
  D[20] = 0.0;
  D[21] = ((-(1.0/2.0)*R*chi*k_n) + t0 + t1)*B[0];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = 0.0;
  D[25] = 0.0;
  D[26] = 0.0;
  D[27] = 0.0;
  D[28] = ((1.0/2.0)*R*chi*k_ns + (1.0/2.0)*t5*chi*k_t + t6 + t7)*B[0];
  D[29] = 0.0;
  D[30] = 0.0;
  D[31] = 0.0;
  D[32] = 0.0;
  D[33] = 0.0;
  D[34] = 0.0;
  D[35] = ((-(1.0/2.0)*R*chi*k_ns) - (1.0/2.0)*t5*chi*k_t + t6 + t7)*B[0];
  s[0] = (t8 + (1.0/4.0)*chi*f_initial)*B[0] + e11*D[0] + e22*D[3];
  s[1] = e12*D[7] + e21*D[8];
  s[2] = e12*D[13] + e21*D[14];
  s[3] = ((-(1.0/4.0)*chi*f_initial) + t8)*B[0] + e11*D[18] + e22*D[21];
  s[4] = k1*D[28];
  s[5] = k2*D[35];
}

// Mode stick: region_stick computed in T, from B in T (ds_dq may be null).
template <class T>
inline void compensated_region_stick(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T k1 = q[4];
  const T k2 = q[5];
  const T R = p.R;
  const T k_n = p.k_n;
  const T k_t = p.k_t;
  const T k_ns = p.k_ns;
  const T chi = p.chi;
  const T f_initial = p.f_initial;
  T D_local[36];
  T* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const T t0 = (1.0/2.0)*R*chi*k_n;
  const T t1 = (1.0/4.0)*R*k_t;
  const T t2 = (3.0/4.0)*R*k_n;
  const T t3 = (1.0/8.0)*R*chi*k_t;
  const T t4 = (7.0/8.0)*R*chi*k_n;
  const T t5 = (-(1.0/4.0)*R*k_t);
  const T t6 = (1.0/4.0)*R*k_n;
  const T t7 = (-(1.0/8.0)*R*chi*k_t);
  const T t8 = (1.0/8.0)*R*chi*k_n;
  const T t9 = (t7 + t8);
  const T t10 = (1.0/2.0)*R*k_n;
  const T t11 = (1.0/2.0)*R*k_t;
  const T t12 = (t7 + t10 + t11 + t8);
  const T t13 = (1.0/4.0)*R*chi*k_n;
  const T t14 = (1.0/4.0)*R*chi*k_t;
  const T t15 = (t5 + t13 + t14 + t6);
  const T t16 = (-(1.0/2.0)*R*k_t);
  const T t17 = (t16 + t7 + t10 + t8);
  const T t18 = (-(1.0/4.0)*R*chi*k_t);
  const T t19 = (t18 + t5 + t13 + t6);
  const T t20 = (t5 + t6);
  const T t21 = (-(1.0/4.0)*R*k_n);
  const T t22 = (t21 + t1);
  const T t23 = (-(1.0/8.0)*R*chi*k_n);
  const T t24 = (t23 + t3);
  const T t25 = (R*R);
  const T t26 = (1.0/2.0)*t25*k_t;
  const T t27 = (1.0/4.0)*t25*chi*k_t;
  const T t28 = (t26 + t27);
  const T t29 = (-(1.0/2.0)*t25*k_t);
  const T t30 = (t29 + t27);
  const T t31 = (-(1.0/4.0)*t25*chi*k_t);
  const T t32 = (-(1.0/2.0)*R*chi*k_t);
  const T t33 = (3.0/4.0)*R*k_t;
  const T t34 = (7.0/8.0)*R*chi*k_t;
  const T t35 = (t16 + t23 + t10 + t3);
  const T t36 = (t18 + t21 + t13 + t1);
  const T t37 = (-t25*chi*k_t);
  const T t38 = (t37 + (3.0/2.0)*t25*k_t);
  const T t39 = (t29 + (3.0/4.0)*t25*chi*k_t);
  const T t40 = (1.0/2.0)*R*chi*k_t;
  const T t41 = (t23 + t10 + t11 + t3);
  const T t42 = (t21 + t13 + t14 + t1);
  const T t43 = (t37 - (3.0/2.0)*t25*k_t);
  const T t44 = (t29 - (3.0/4.0)*t25*chi*k_t);
  const T t45 = (t29 + t31);
  const T t46 = (-(1.0/2.0)*R*chi*k_n);
  const T t47 = (t31 + t26);
  const T t48 = (1.0/2.0)*R*chi*k_ns;
  const T t49 = (R*R*R);
  const T t50 = (1.0/2.0)*t49*chi*k_t;
  const T t51 = R*k_ns;
  const T t52 = t49*k_t;
  const T t53 = R*chi*k_ns;
  const T t54 = t49*chi*k_t;
  const T t55 = (t48 + t50);
  const T t56 = (t51 + t52);
  const T t57 = (-(1.0/2.0)*R*chi*k_ns);
  const T t58 = (-(1.0/2.0)*t49*chi*k_t);
  const T t59 = (1.0/2.0)*f_initial;
  const T t60 = (1.0/4.0)*chi*f_initial;
  const T t61 = (1.0/2.0)*chi*f_initial;
  const T t62 = (-(1.0/4.0)*chi*f_initial);
  // outputs
  D[0] = (t0 + t1 + t2)*B[0] + (t3 + t4 + R*k_n)*B[2] + (t5 + t0 + t6)*B[4] + t9*B[6];
  D[1] = t12*B[8] + t15*B[10] + t9*B[12];
  D[2] = t17*B[8] + t19*B[10] + t9*B[12];
  D[3] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[4] = t26*B[7] + t28*B[9] + t27*B[11];
  D[5] = t26*B[1] + t30*B[3] + t31*B[5];
  D[6] = t12*B[8] + t15*B[10] + t9*B[12];
  D[7] = (t32 + t6 + t33)*B[0] + ((-R*k_t) + t8 + t34)*B[2] + (t32 + t21 + t1)*B[4] + t24*B[6];
  D[8] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[9] = t35*B[8] + t36*B[10] + t24*B[12];
  D[10] = t26*B[1] + t30*B[3] + t31*B[5];
  D[11] = t38*B[7] + t39*B[9] + t31*B[11];
  D[12] = t17*B[8] + t19*B[10] + t9*B[12];
  D[13] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[14] = (t40 + t6 + t33)*B[0] + (t8 + t34 + R*k_t)*B[2] + (t21 + t40 + t1)*B[4] + t24*B[6];
  D[15] = t41*B[8] + t42*B[10] + t24*B[12];
  D[16] = t43*B[1] + t44*B[3] + t31*B[5];
  D[17] = t29*B[7] + t45*B[9] + t31*B[11];
  D[18] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[19] = t35*B[8] + t36*B[10] + t24*B[12];
  D[20] = t41*B[8] + t42*B[10] + t24*B[12];
  D[21] = (t46 + t1 + t2)*B[0] + ((-R*k_n) + t3 + t4)*B[2] + (t46 + t5 + t6)*B[4] + t9*B[6];
  D[22] = t29*B[7] + t45*B[9] + t31*B[11];
  D[23] = t29*B[1] + t47*B[3] + t27*B[5];
  D[24] = t26*B[7] + t28*B[9] + t27*B[11];
  D[25] = t26*B[1] + t30*B[3] + t31*B[5];
  D[26] = t43*B[1] + t44*B[3] + t31*B[5];
  D[27] = t29*B[7] + t45*B[9] + t31*B[11];
  D[28] = (t48 + t50 + t51 + t52)*B[0] + (t53 + t51 + t54 + t52)*B[2] + t55*B[4];
  D[29] = t56*B[8] + t55*B[10];
  D[30] = t26*B[1] + t30*B[3] + t31*B[5];
  D[31] = t38*B[7] + t39*B[9] + t31*B[11];
  D[32] = t29*B[7] + t45*B[9] + t31*B[11];
  D[33] = t29*B[1] + t47*B[3] + t27*B[5];
  D[34] = t56*B[8] + t55*B[10];
  D[35] = (t57 + t58 + t51 + t52)*B[0] + ((-R*k_ns) - t52 + t53 + t54)*B[2] + (t57 + t58)*B[4];
  s[0] = (t59 + t60)*B[0] + (t61 + t59)*B[2] + t60*B[4] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3] + k1*D[4] + k2*D[5];
  s[1] = t59*B[8] + t60*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9] + k1*D[10] + k2*D[11];
  s[2] = t59*B[8] + t60*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15] + k1*D[16] + k2*D[17];
  s[3] = (t62 + t59)*B[0] + ((-(1.0/2.0)*f_initial) + t61)*B[2] + t62*B[4] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21] + k1*D[22] + k2*D[23];
  s[4] = e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27] + k1*D[28] + k2*D[29];
  s[5] = e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33] + k1*D[34] + k2*D[35];
}

// Mode stick: the contact at one direction, out = (Δu_n, Δu_t, Δω, f_n, f_t, M).
inline void contact_stick(const ContactParams& p, const double* q, double theta, double* out) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double k_ns = p.k_ns;
  const double f_initial = p.f_initial;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  out[0] = (2.0*R*t0*e11 + 2.0*R*t1*e22 + 2.0*R*c*e12*s + 2.0*R*c*e21*s);
  out[1] = ((-2.0*R*t1*e12) - 2.0*R*c*e11*s - 2.0*t2*c*k1 - 2.0*t2*k2*s + 2.0*R*t0*e21 + 2.0*R*c*e22*s);
  out[2] = (2.0*R*c*k1 + 2.0*R*k2*s);
  out[3] = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  out[4] = ((-2.0*R*t1*e12*k_t) - 2.0*R*c*e11*k_t*s - 2.0*t2*c*k1*k_t - 2.0*t2*k2*k_t*s + 2.0*R*t0*e21*k_t + 2.0*R*c*e22*k_t*s);
  out[5] = (2.0*R*c*k1*k_ns + 2.0*R*k2*k_ns*s);
}

// Mode stick: the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)
// without the prefactor (Leibniz boundary terms, pointwise quadrature).
inline void integrand_stick(const ContactParams& p, const double* q, double c, double s, double* w) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double k_ns = p.k_ns;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  const double f_n = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  const double f_t = ((-2.0*R*t1*e12*k_t) - 2.0*R*c*e11*k_t*s - 2.0*t2*c*k1*k_t - 2.0*t2*k2*k_t*s + 2.0*R*t0*e21*k_t + 2.0*R*c*e22*k_t*s);
  const double M = (2.0*R*c*k1*k_ns + 2.0*R*k2*k_ns*s);
  // (2.1)–(2.2) from the contact's f_n, f_t, M
  // intermediate terms (derivatives)
  const double t3 = (c*c*c);
  const double t4 = (c*c*c*c);
  const double t5 = (s*s*s);
  const double t6 = (-t0*t1*chi*f_t);
  const double t7 = (-t5*c*chi*f_n);
  const double t8 = t3*chi*f_n*s;
  const double t9 = (s*s*s*s);
  const double t10 = c*f_n*s;
  // outputs (derivatives)
  w[0] = ((-t0*t1*chi*f_n) - t3*chi*f_t*s - c*f_t*s + t0*f_n + t4*chi*f_n + t5*c*chi*f_t);
  w[1] = (t6 - t1*f_t + t7 + t8 + t9*chi*f_t + t10);
  w[2] = (t6 + t7 + t0*f_t + t8 + t4*chi*f_t + t10);
  w[3] = ((-t5*c*chi*f_t) - t9*chi*f_n + t0*t1*chi*f_n + t3*chi*f_t*s + t1*f_n + c*f_t*s);
  w[4] = ((-M*t1*c*chi) - R*t3*f_t - R*(c*c*c*c*c)*chi*f_t - R*t1*c*f_t + M*t3*chi + M*c + R*t9*c*chi*f_t);
  w[5] = ((-M*t5*chi) - R*t0*f_t*s - R*t4*chi*f_t*s - R*t5*f_t + M*t0*chi*s + M*s + R*(s*s*s*s*s)*chi*f_t);
}

// Mode slide_plus_roll_plus: s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))
// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with
// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.
// Linear in B. ds_dq may be null: then only s is computed.
// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.
inline void region_slide_plus_roll_plus(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (1.0/2.0)*R*chi*k_n;
  const double t1 = (3.0/4.0)*R*k_n;
  const double t2 = (7.0/8.0)*R*chi*k_n;
  const double t3 = (1.0/2.0)*R*k_n*mu;
  const double t4 = (1.0/8.0)*R*chi*k_n*mu;
  const double t5 = (1.0/4.0)*R*k_n;
  const double t6 = (1.0/4.0)*R*chi*k_n*mu;
  const double t7 = (1.0/4.0)*R*k_n*mu;
  const double t8 = (1.0/8.0)*R*chi*k_n;
  const double t9 = (1.0/2.0)*R*k_n;
  const double t10 = (t9 + t8);
  const double t11 = (-(1.0/4.0)*R*k_n*mu);
  const double t12 = (1.0/4.0)*R*chi*k_n;
  const double t13 = (t12 + t5);
  const double t14 = (-(1.0/8.0)*R*chi*k_n*mu);
  const double t15 = (t14 + t3);
  const double t16 = (-(1.0/4.0)*R*k_n);
  const double t17 = (t11 + t6);
  const double t18 = (-(1.0/8.0)*R*chi*k_n);
  const double t19 = (-(1.0/2.0)*R*chi*k_n*mu);
  const double t20 = (-R*k_n*mu);
  const double t21 = (t18 + t9);
  const double t22 = (t16 + t12);
  const double t23 = (-(1.0/2.0)*R*k_n*mu);
  const double t24 = (t23 + t14);
  const double t25 = (-(1.0/4.0)*R*chi*k_n*mu);
  const double t26 = (t25 + t11);
  const double t27 = (-(1.0/2.0)*R*chi*k_n);
  const double t28 = (R*R);
  const double t29 = (-(3.0/2.0)*t28*eta_r*k_n);
  const double t30 = (3.0/2.0)*t28*k_n*mu;
  const double t31 = (-(1.0/2.0)*t28*eta_r*k_n);
  const double t32 = (-(3.0/4.0)*t28*chi*eta_r*k_n);
  const double t33 = (1.0/2.0)*t28*k_n*mu;
  const double t34 = (3.0/4.0)*t28*chi*k_n*mu;
  const double t35 = (-(1.0/4.0)*t28*chi*eta_r*k_n);
  const double t36 = (1.0/4.0)*t28*chi*k_n*mu;
  const double t37 = (t35 + t36);
  const double t38 = (t31 + t33);
  const double t39 = (t31 + t35 + t33 + t36);
  const double t40 = (-(1.0/2.0)*t28*k_n*mu);
  const double t41 = (1.0/2.0)*t28*eta_r*k_n;
  const double t42 = (t40 + t35 + t41 + t36);
  const double t43 = ((-(1.0/4.0)*t28*chi*k_n*mu) + (1.0/4.0)*t28*chi*eta_r*k_n);
  const double t44 = (1.0/2.0)*f_initial;
  const double t45 = (1.0/4.0)*chi*f_initial;
  const double t46 = (1.0/2.0)*chi*f_initial;
  const double t47 = (1.0/2.0)*f_initial*mu;
  const double t48 = (-(1.0/4.0)*chi*f_initial*mu);
  const double t49 = (-(1.0/2.0)*f_initial*mu);
  const double t50 = (-(1.0/4.0)*chi*f_initial);
  const double t51 = (-R*eta_r*f_initial);
  const double t52 = (-(1.0/2.0)*R*chi*eta_r*f_initial);
  const double t53 = (1.0/2.0)*R*chi*f_initial*mu;
  const double t54 = R*f_initial*mu;
  const double t55 = (t52 + t53);
  // outputs
  D[0] = (t0 + t1)*B[0] + (t2 + R*k_n)*B[2] + (t3 + t4)*B[8] + (t0 + t5)*B[4] + (t6 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[1] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[2] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[3] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[7] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[8] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[9] = (t19 + (3.0/4.0)*R*k_n*mu)*B[0] + (t20 + (7.0/8.0)*R*chi*k_n*mu)*B[2] + t21*B[8] + (t19 + t7)*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t19 - (3.0/4.0)*R*k_n*mu)*B[0] + (t20 - (7.0/8.0)*R*chi*k_n*mu)*B[2] + t10*B[8] + (t19 + t11)*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[13] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[14] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[15] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[19] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[20] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[21] = (t27 + t1)*B[0] + ((-R*k_n) + t2)*B[2] + (t23 + t4)*B[8] + (t27 + t5)*B[4] + (t25 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = ((-t28*chi*eta_r*k_n) + t29 + t30 + t28*chi*k_n*mu)*B[1] + (t31 + t32 + t33 + t34)*B[3] + t37*B[5];
  D[25] = t38*B[7] + t39*B[9] + t37*B[11];
  D[26] = t38*B[7] + t39*B[9] + t37*B[11];
  D[27] = t38*B[1] + t42*B[3] + t43*B[5];
  D[28] = 0.0;
  D[29] = 0.0;
  D[30] = t38*B[7] + t39*B[9] + t37*B[11];
  D[31] = t38*B[1] + t42*B[3] + t43*B[5];
  D[32] = t38*B[1] + t42*B[3] + t43*B[5];
  D[33] = ((-t28*chi*k_n*mu) + t29 + t30 + t28*chi*eta_r*k_n)*B[7] + (t40 + t32 + t41 + t34)*B[9] + t43*B[11];
  D[34] = 0.0;
  D[35] = 0.0;
  s[0] = (t44 + t45)*B[0] + (t46 + t44)*B[2] + t47*B[8] + t45*B[4] + (1.0/4.0)*chi*f_initial*mu*B[10] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t48 + t47)*B[0] + (t49 + (1.0/2.0)*chi*f_initial*mu)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (t49 + t48)*B[0] + ((-(1.0/2.0)*chi*f_initial*mu) + t49)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = (t50 + t44)*B[0] + ((-(1.0/2.0)*f_initial) + t46)*B[2] + t49*B[8] + t50*B[4] + t48*B[10] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = (t51 + t52 + t53 + t54)*B[1] + t55*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27];
  s[5] = (t51 - t53 + (1.0/2.0)*R*chi*eta_r*f_initial + t54)*B[7] + t55*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33];
}

// Mode slide_plus_roll_plus: region_slide_plus_roll_plus computed in T, from B in T (ds_dq may be null).
template <class T>
inline void compensated_region_slide_plus_roll_plus(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T R = p.R;
  const T k_n = p.k_n;
  const T mu = p.mu;
  const T chi = p.chi;
  const T f_initial = p.f_initial;
  const T eta_r = p.eta_r;
  T D_local[36];
  T* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const T t0 = (1.0/2.0)*R*chi*k_n;
  const T t1 = (3.0/4.0)*R*k_n;
  const T t2 = (7.0/8.0)*R*chi*k_n;
  const T t3 = (1.0/2.0)*R*k_n*mu;
  const T t4 = (1.0/8.0)*R*chi*k_n*mu;
  const T t5 = (1.0/4.0)*R*k_n;
  const T t6 = (1.0/4.0)*R*chi*k_n*mu;
  const T t7 = (1.0/4.0)*R*k_n*mu;
  const T t8 = (1.0/8.0)*R*chi*k_n;
  const T t9 = (1.0/2.0)*R*k_n;
  const T t10 = (t9 + t8);
  const T t11 = (-(1.0/4.0)*R*k_n*mu);
  const T t12 = (1.0/4.0)*R*chi*k_n;
  const T t13 = (t12 + t5);
  const T t14 = (-(1.0/8.0)*R*chi*k_n*mu);
  const T t15 = (t14 + t3);
  const T t16 = (-(1.0/4.0)*R*k_n);
  const T t17 = (t11 + t6);
  const T t18 = (-(1.0/8.0)*R*chi*k_n);
  const T t19 = (-(1.0/2.0)*R*chi*k_n*mu);
  const T t20 = (-R*k_n*mu);
  const T t21 = (t18 + t9);
  const T t22 = (t16 + t12);
  const T t23 = (-(1.0/2.0)*R*k_n*mu);
  const T t24 = (t23 + t14);
  const T t25 = (-(1.0/4.0)*R*chi*k_n*mu);
  const T t26 = (t25 + t11);
  const T t27 = (-(1.0/2.0)*R*chi*k_n);
  const T t28 = (R*R);
  const T t29 = (-(3.0/2.0)*t28*eta_r*k_n);
  const T t30 = (3.0/2.0)*t28*k_n*mu;
  const T t31 = (-(1.0/2.0)*t28*eta_r*k_n);
  const T t32 = (-(3.0/4.0)*t28*chi*eta_r*k_n);
  const T t33 = (1.0/2.0)*t28*k_n*mu;
  const T t34 = (3.0/4.0)*t28*chi*k_n*mu;
  const T t35 = (-(1.0/4.0)*t28*chi*eta_r*k_n);
  const T t36 = (1.0/4.0)*t28*chi*k_n*mu;
  const T t37 = (t35 + t36);
  const T t38 = (t31 + t33);
  const T t39 = (t31 + t35 + t33 + t36);
  const T t40 = (-(1.0/2.0)*t28*k_n*mu);
  const T t41 = (1.0/2.0)*t28*eta_r*k_n;
  const T t42 = (t40 + t35 + t41 + t36);
  const T t43 = ((-(1.0/4.0)*t28*chi*k_n*mu) + (1.0/4.0)*t28*chi*eta_r*k_n);
  const T t44 = (1.0/2.0)*f_initial;
  const T t45 = (1.0/4.0)*chi*f_initial;
  const T t46 = (1.0/2.0)*chi*f_initial;
  const T t47 = (1.0/2.0)*f_initial*mu;
  const T t48 = (-(1.0/4.0)*chi*f_initial*mu);
  const T t49 = (-(1.0/2.0)*f_initial*mu);
  const T t50 = (-(1.0/4.0)*chi*f_initial);
  const T t51 = (-R*eta_r*f_initial);
  const T t52 = (-(1.0/2.0)*R*chi*eta_r*f_initial);
  const T t53 = (1.0/2.0)*R*chi*f_initial*mu;
  const T t54 = R*f_initial*mu;
  const T t55 = (t52 + t53);
  // outputs
  D[0] = (t0 + t1)*B[0] + (t2 + R*k_n)*B[2] + (t3 + t4)*B[8] + (t0 + t5)*B[4] + (t6 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[1] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[2] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[3] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[7] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[8] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[9] = (t19 + (3.0/4.0)*R*k_n*mu)*B[0] + (t20 + (7.0/8.0)*R*chi*k_n*mu)*B[2] + t21*B[8] + (t19 + t7)*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t19 - (3.0/4.0)*R*k_n*mu)*B[0] + (t20 - (7.0/8.0)*R*chi*k_n*mu)*B[2] + t10*B[8] + (t19 + t11)*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[13] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[14] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[15] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[19] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[20] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[21] = (t27 + t1)*B[0] + ((-R*k_n) + t2)*B[2] + (t23 + t4)*B[8] + (t27 + t5)*B[4] + (t25 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = ((-t28*chi*eta_r*k_n) + t29 + t30 + t28*chi*k_n*mu)*B[1] + (t31 + t32 + t33 + t34)*B[3] + t37*B[5];
  D[25] = t38*B[7] + t39*B[9] + t37*B[11];
  D[26] = t38*B[7] + t39*B[9] + t37*B[11];
  D[27] = t38*B[1] + t42*B[3] + t43*B[5];
  D[28] = 0.0;
  D[29] = 0.0;
  D[30] = t38*B[7] + t39*B[9] + t37*B[11];
  D[31] = t38*B[1] + t42*B[3] + t43*B[5];
  D[32] = t38*B[1] + t42*B[3] + t43*B[5];
  D[33] = ((-t28*chi*k_n*mu) + t29 + t30 + t28*chi*eta_r*k_n)*B[7] + (t40 + t32 + t41 + t34)*B[9] + t43*B[11];
  D[34] = 0.0;
  D[35] = 0.0;
  s[0] = (t44 + t45)*B[0] + (t46 + t44)*B[2] + t47*B[8] + t45*B[4] + (1.0/4.0)*chi*f_initial*mu*B[10] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t48 + t47)*B[0] + (t49 + (1.0/2.0)*chi*f_initial*mu)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (t49 + t48)*B[0] + ((-(1.0/2.0)*chi*f_initial*mu) + t49)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = (t50 + t44)*B[0] + ((-(1.0/2.0)*f_initial) + t46)*B[2] + t49*B[8] + t50*B[4] + t48*B[10] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = (t51 + t52 + t53 + t54)*B[1] + t55*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27];
  s[5] = (t51 - t53 + (1.0/2.0)*R*chi*eta_r*f_initial + t54)*B[7] + t55*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33];
}

// Mode slide_plus_roll_plus: the contact at one direction, out = (Δu_n, Δu_t, Δω, f_n, f_t, M).
inline void contact_slide_plus_roll_plus(const ContactParams& p, const double* q, double theta, double* out) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double mu = p.mu;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  out[0] = (2.0*R*t0*e11 + 2.0*R*t1*e22 + 2.0*R*c*e12*s + 2.0*R*c*e21*s);
  out[1] = ((-2.0*R*t1*e12) - 2.0*R*c*e11*s - 2.0*t2*c*k1 - 2.0*t2*k2*s + 2.0*R*t0*e21 + 2.0*R*c*e22*s);
  out[2] = (2.0*R*c*k1 + 2.0*R*k2*s);
  out[3] = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  out[4] = ((-f_initial*mu) - 2.0*R*t0*e11*k_n*mu - 2.0*R*t1*e22*k_n*mu - 2.0*R*c*e12*k_n*mu*s - 2.0*R*c*e21*k_n*mu*s);
  out[5] = ((-R*eta_r*f_initial) - 2.0*t2*t0*e11*eta_r*k_n - 2.0*t2*t1*e22*eta_r*k_n - 2.0*t2*c*e12*eta_r*k_n*s - 2.0*t2*c*e21*eta_r*k_n*s);
}

// Mode slide_plus_roll_plus: the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)
// without the prefactor (Leibniz boundary terms, pointwise quadrature).
inline void integrand_slide_plus_roll_plus(const ContactParams& p, const double* q, double c, double s, double* w) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  const double f_n = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  const double f_t = ((-f_initial*mu) - 2.0*R*t0*e11*k_n*mu - 2.0*R*t1*e22*k_n*mu - 2.0*R*c*e12*k_n*mu*s - 2.0*R*c*e21*k_n*mu*s);
  const double M = ((-R*eta_r*f_initial) - 2.0*t2*t0*e11*eta_r*k_n - 2.0*t2*t1*e22*eta_r*k_n - 2.0*t2*c*e12*eta_r*k_n*s - 2.0*t2*c*e21*eta_r*k_n*s);
  // (2.1)–(2.2) from the contact's f_n, f_t, M
  // intermediate terms (derivatives)
  const double t3 = (c*c*c);
  const double t4 = (c*c*c*c);
  const double t5 = (s*s*s);
  const double t6 = (-t0*t1*chi*f_t);
  const double t7 = (-t5*c*chi*f_n);
  const double t8 = t3*chi*f_n*s;
  const double t9 = (s*s*s*s);
  const double t10 = c*f_n*s;
  // outputs (derivatives)
  w[0] = ((-t0*t1*chi*f_n) - t3*chi*f_t*s - c*f_t*s + t0*f_n + t4*chi*f_n + t5*c*chi*f_t);
  w[1] = (t6 - t1*f_t + t7 + t8 + t9*chi*f_t + t10);
  w[2] = (t6 + t7 + t0*f_t + t8 + t4*chi*f_t + t10);
  w[3] = ((-t5*c*chi*f_t) - t9*chi*f_n + t0*t1*chi*f_n + t3*chi*f_t*s + t1*f_n + c*f_t*s);
  w[4] = ((-M*t1*c*chi) - R*t3*f_t - R*(c*c*c*c*c)*chi*f_t - R*t1*c*f_t + M*t3*chi + M*c + R*t9*c*chi*f_t);
  w[5] = ((-M*t5*chi) - R*t0*f_t*s - R*t4*chi*f_t*s - R*t5*f_t + M*t0*chi*s + M*s + R*(s*s*s*s*s)*chi*f_t);
}

// Mode slide_minus_roll_plus: s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))
// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with
// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.
// Linear in B. ds_dq may be null: then only s is computed.
// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.
inline void region_slide_minus_roll_plus(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (1.0/2.0)*R*chi*k_n;
  const double t1 = (3.0/4.0)*R*k_n;
  const double t2 = (7.0/8.0)*R*chi*k_n;
  const double t3 = (-(1.0/2.0)*R*k_n*mu);
  const double t4 = (-(1.0/8.0)*R*chi*k_n*mu);
  const double t5 = (1.0/4.0)*R*k_n;
  const double t6 = (-(1.0/4.0)*R*chi*k_n*mu);
  const double t7 = (-(1.0/4.0)*R*k_n*mu);
  const double t8 = (1.0/8.0)*R*chi*k_n;
  const double t9 = (1.0/2.0)*R*k_n;
  const double t10 = (t9 + t8);
  const double t11 = (1.0/4.0)*R*k_n*mu;
  const double t12 = (1.0/4.0)*R*chi*k_n;
  const double t13 = (t12 + t5);
  const double t14 = (1.0/8.0)*R*chi*k_n*mu;
  const double t15 = (t3 + t14);
  const double t16 = (-(1.0/4.0)*R*k_n);
  const double t17 = (t6 + t11);
  const double t18 = (-(1.0/8.0)*R*chi*k_n);
  const double t19 = (1.0/2.0)*R*chi*k_n*mu;
  const double t20 = R*k_n*mu;
  const double t21 = (t18 + t9);
  const double t22 = (t16 + t12);
  const double t23 = (1.0/2.0)*R*k_n*mu;
  const double t24 = (t23 + t14);
  const double t25 = (1.0/4.0)*R*chi*k_n*mu;
  const double t26 = (t25 + t11);
  const double t27 = (-(1.0/2.0)*R*chi*k_n);
  const double t28 = (R*R);
  const double t29 = (-(3.0/2.0)*t28*eta_r*k_n);
  const double t30 = (-(3.0/2.0)*t28*k_n*mu);
  const double t31 = (-(1.0/2.0)*t28*eta_r*k_n);
  const double t32 = (-(1.0/2.0)*t28*k_n*mu);
  const double t33 = (-(3.0/4.0)*t28*chi*eta_r*k_n);
  const double t34 = (-(3.0/4.0)*t28*chi*k_n*mu);
  const double t35 = (-(1.0/4.0)*t28*chi*eta_r*k_n);
  const double t36 = (-(1.0/4.0)*t28*chi*k_n*mu);
  const double t37 = (t35 + t36);
  const double t38 = (t31 + t32);
  const double t39 = (t31 + t32 + t35 + t36);
  const double t40 = (1.0/2.0)*t28*eta_r*k_n;
  const double t41 = (1.0/2.0)*t28*k_n*mu;
  const double t42 = (t35 + t36 + t40 + t41);
  const double t43 = ((1.0/4.0)*t28*chi*eta_r*k_n + (1.0/4.0)*t28*chi*k_n*mu);
  const double t44 = (1.0/2.0)*f_initial;
  const double t45 = (1.0/4.0)*chi*f_initial;
  const double t46 = (1.0/2.0)*chi*f_initial;
  const double t47 = (-(1.0/2.0)*f_initial*mu);
  const double t48 = (1.0/4.0)*chi*f_initial*mu;
  const double t49 = (1.0/2.0)*f_initial*mu;
  const double t50 = (-(1.0/4.0)*chi*f_initial);
  const double t51 = (-R*eta_r*f_initial);
  const double t52 = (-R*f_initial*mu);
  const double t53 = (-(1.0/2.0)*R*chi*eta_r*f_initial);
  const double t54 = (-(1.0/2.0)*R*chi*f_initial*mu);
  const double t55 = (t53 + t54);
  // outputs
  D[0] = (t0 + t1)*B[0] + (t2 + R*k_n)*B[2] + (t3 + t4)*B[8] + (t0 + t5)*B[4] + (t6 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[1] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[2] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[3] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[7] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[8] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[9] = ((-(3.0/4.0)*R*k_n*mu) + t19)*B[0] + ((-(7.0/8.0)*R*chi*k_n*mu) + t20)*B[2] + t21*B[8] + (t7 + t19)*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t19 + (3.0/4.0)*R*k_n*mu)*B[0] + ((7.0/8.0)*R*chi*k_n*mu + t20)*B[2] + t10*B[8] + (t19 + t11)*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[13] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[14] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[15] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[19] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[20] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[21] = (t27 + t1)*B[0] + ((-R*k_n) + t2)*B[2] + (t4 + t23)*B[8] + (t27 + t5)*B[4] + (t7 + t25)*B[10] + t8*B[6] + t4*B[12];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = ((-t28*chi*eta_r*k_n) - t28*chi*k_n*mu + t29 + t30)*B[1] + (t31 + t32 + t33 + t34)*B[3] + t37*B[5];
  D[25] = t38*B[7] + t39*B[9] + t37*B[11];
  D[26] = t38*B[7] + t39*B[9] + t37*B[11];
  D[27] = t38*B[1] + t42*B[3] + t43*B[5];
  D[28] = 0.0;
  D[29] = 0.0;
  D[30] = t38*B[7] + t39*B[9] + t37*B[11];
  D[31] = t38*B[1] + t42*B[3] + t43*B[5];
  D[32] = t38*B[1] + t42*B[3] + t43*B[5];
  D[33] = (t29 + t30 + t28*chi*eta_r*k_n + t28*chi*k_n*mu)*B[7] + (t33 + t34 + t40 + t41)*B[9] + t43*B[11];
  D[34] = 0.0;
  D[35] = 0.0;
  s[0] = (t44 + t45)*B[0] + (t46 + t44)*B[2] + t47*B[8] + t45*B[4] + (-(1.0/4.0)*chi*f_initial*mu)*B[10] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t47 + t48)*B[0] + ((-(1.0/2.0)*chi*f_initial*mu) + t49)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (t49 + t48)*B[0] + ((1.0/2.0)*chi*f_initial*mu + t49)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = (t50 + t44)*B[0] + ((-(1.0/2.0)*f_initial) + t46)*B[2] + t49*B[8] + t50*B[4] + t48*B[10] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = (t51 + t52 + t53 + t54)*B[1] + t55*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27];
  s[5] = (t51 + t52 + (1.0/2.0)*R*chi*eta_r*f_initial + (1.0/2.0)*R*chi*f_initial*mu)*B[7] + t55*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33];
}

// Mode slide_minus_roll_plus: region_slide_minus_roll_plus computed in T, from B in T (ds_dq may be null).
template <class T>
inline void compensated_region_slide_minus_roll_plus(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T R = p.R;
  const T k_n = p.k_n;
  const T mu = p.mu;
  const T chi = p.chi;
  const T f_initial = p.f_initial;
  const T eta_r = p.eta_r;
  T D_local[36];
  T* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const T t0 = (1.0/2.0)*R*chi*k_n;
  const T t1 = (3.0/4.0)*R*k_n;
  const T t2 = (7.0/8.0)*R*chi*k_n;
  const T t3 = (-(1.0/2.0)*R*k_n*mu);
  const T t4 = (-(1.0/8.0)*R*chi*k_n*mu);
  const T t5 = (1.0/4.0)*R*k_n;
  const T t6 = (-(1.0/4.0)*R*chi*k_n*mu);
  const T t7 = (-(1.0/4.0)*R*k_n*mu);
  const T t8 = (1.0/8.0)*R*chi*k_n;
  const T t9 = (1.0/2.0)*R*k_n;
  const T t10 = (t9 + t8);
  const T t11 = (1.0/4.0)*R*k_n*mu;
  const T t12 = (1.0/4.0)*R*chi*k_n;
  const T t13 = (t12 + t5);
  const T t14 = (1.0/8.0)*R*chi*k_n*mu;
  const T t15 = (t3 + t14);
  const T t16 = (-(1.0/4.0)*R*k_n);
  const T t17 = (t6 + t11);
  const T t18 = (-(1.0/8.0)*R*chi*k_n);
  const T t19 = (1.0/2.0)*R*chi*k_n*mu;
  const T t20 = R*k_n*mu;
  const T t21 = (t18 + t9);
  const T t22 = (t16 + t12);
  const T t23 = (1.0/2.0)*R*k_n*mu;
  const T t24 = (t23 + t14);
  const T t25 = (1.0/4.0)*R*chi*k_n*mu;
  const T t26 = (t25 + t11);
  const T t27 = (-(1.0/2.0)*R*chi*k_n);
  const T t28 = (R*R);
  const T t29 = (-(3.0/2.0)*t28*eta_r*k_n);
  const T t30 = (-(3.0/2.0)*t28*k_n*mu);
  const T t31 = (-(1.0/2.0)*t28*eta_r*k_n);
  const T t32 = (-(1.0/2.0)*t28*k_n*mu);
  const T t33 = (-(3.0/4.0)*t28*chi*eta_r*k_n);
  const T t34 = (-(3.0/4.0)*t28*chi*k_n*mu);
  const T t35 = (-(1.0/4.0)*t28*chi*eta_r*k_n);
  const T t36 = (-(1.0/4.0)*t28*chi*k_n*mu);
  const T t37 = (t35 + t36);
  const T t38 = (t31 + t32);
  const T t39 = (t31 + t32 + t35 + t36);
  const T t40 = (1.0/2.0)*t28*eta_r*k_n;
  const T t41 = (1.0/2.0)*t28*k_n*mu;
  const T t42 = (t35 + t36 + t40 + t41);
  const T t43 = ((1.0/4.0)*t28*chi*eta_r*k_n + (1.0/4.0)*t28*chi*k_n*mu);
  const T t44 = (1.0/2.0)*f_initial;
  const T t45 = (1.0/4.0)*chi*f_initial;
  const T t46 = (1.0/2.0)*chi*f_initial;
  const T t47 = (-(1.0/2.0)*f_initial*mu);
  const T t48 = (1.0/4.0)*chi*f_initial*mu;
  const T t49 = (1.0/2.0)*f_initial*mu;
  const T t50 = (-(1.0/4.0)*chi*f_initial);
  const T t51 = (-R*eta_r*f_initial);
  const T t52 = (-R*f_initial*mu);
  const T t53 = (-(1.0/2.0)*R*chi*eta_r*f_initial);
  const T t54 = (-(1.0/2.0)*R*chi*f_initial*mu);
  const T t55 = (t53 + t54);
  // outputs
  D[0] = (t0 + t1)*B[0] + (t2 + R*k_n)*B[2] + (t3 + t4)*B[8] + (t0 + t5)*B[4] + (t6 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[1] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[2] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[3] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[7] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[8] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[9] = ((-(3.0/4.0)*R*k_n*mu) + t19)*B[0] + ((-(7.0/8.0)*R*chi*k_n*mu) + t20)*B[2] + t21*B[8] + (t7 + t19)*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t19 + (3.0/4.0)*R*k_n*mu)*B[0] + ((7.0/8.0)*R*chi*k_n*mu + t20)*B[2] + t10*B[8] + (t19 + t11)*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[13] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[14] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[15] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[19] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[20] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[21] = (t27 + t1)*B[0] + ((-R*k_n) + t2)*B[2] + (t4 + t23)*B[8] + (t27 + t5)*B[4] + (t7 + t25)*B[10] + t8*B[6] + t4*B[12];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = ((-t28*chi*eta_r*k_n) - t28*chi*k_n*mu + t29 + t30)*B[1] + (t31 + t32 + t33 + t34)*B[3] + t37*B[5];
  D[25] = t38*B[7] + t39*B[9] + t37*B[11];
  D[26] = t38*B[7] + t39*B[9] + t37*B[11];
  D[27] = t38*B[1] + t42*B[3] + t43*B[5];
  D[28] = 0.0;
  D[29] = 0.0;
  D[30] = t38*B[7] + t39*B[9] + t37*B[11];
  D[31] = t38*B[1] + t42*B[3] + t43*B[5];
  D[32] = t38*B[1] + t42*B[3] + t43*B[5];
  D[33] = (t29 + t30 + t28*chi*eta_r*k_n + t28*chi*k_n*mu)*B[7] + (t33 + t34 + t40 + t41)*B[9] + t43*B[11];
  D[34] = 0.0;
  D[35] = 0.0;
  s[0] = (t44 + t45)*B[0] + (t46 + t44)*B[2] + t47*B[8] + t45*B[4] + (-(1.0/4.0)*chi*f_initial*mu)*B[10] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t47 + t48)*B[0] + ((-(1.0/2.0)*chi*f_initial*mu) + t49)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (t49 + t48)*B[0] + ((1.0/2.0)*chi*f_initial*mu + t49)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = (t50 + t44)*B[0] + ((-(1.0/2.0)*f_initial) + t46)*B[2] + t49*B[8] + t50*B[4] + t48*B[10] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = (t51 + t52 + t53 + t54)*B[1] + t55*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27];
  s[5] = (t51 + t52 + (1.0/2.0)*R*chi*eta_r*f_initial + (1.0/2.0)*R*chi*f_initial*mu)*B[7] + t55*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33];
}

// Mode slide_minus_roll_plus: the contact at one direction, out = (Δu_n, Δu_t, Δω, f_n, f_t, M).
inline void contact_slide_minus_roll_plus(const ContactParams& p, const double* q, double theta, double* out) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double mu = p.mu;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  out[0] = (2.0*R*t0*e11 + 2.0*R*t1*e22 + 2.0*R*c*e12*s + 2.0*R*c*e21*s);
  out[1] = ((-2.0*R*t1*e12) - 2.0*R*c*e11*s - 2.0*t2*c*k1 - 2.0*t2*k2*s + 2.0*R*t0*e21 + 2.0*R*c*e22*s);
  out[2] = (2.0*R*c*k1 + 2.0*R*k2*s);
  out[3] = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  out[4] = (2.0*R*t0*e11*k_n*mu + 2.0*R*t1*e22*k_n*mu + 2.0*R*c*e12*k_n*mu*s + 2.0*R*c*e21*k_n*mu*s + f_initial*mu);
  out[5] = ((-R*eta_r*f_initial) - 2.0*t2*t0*e11*eta_r*k_n - 2.0*t2*t1*e22*eta_r*k_n - 2.0*t2*c*e12*eta_r*k_n*s - 2.0*t2*c*e21*eta_r*k_n*s);
}

// Mode slide_minus_roll_plus: the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)
// without the prefactor (Leibniz boundary terms, pointwise quadrature).
inline void integrand_slide_minus_roll_plus(const ContactParams& p, const double* q, double c, double s, double* w) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  const double f_n = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  const double f_t = (2.0*R*t0*e11*k_n*mu + 2.0*R*t1*e22*k_n*mu + 2.0*R*c*e12*k_n*mu*s + 2.0*R*c*e21*k_n*mu*s + f_initial*mu);
  const double M = ((-R*eta_r*f_initial) - 2.0*t2*t0*e11*eta_r*k_n - 2.0*t2*t1*e22*eta_r*k_n - 2.0*t2*c*e12*eta_r*k_n*s - 2.0*t2*c*e21*eta_r*k_n*s);
  // (2.1)–(2.2) from the contact's f_n, f_t, M
  // intermediate terms (derivatives)
  const double t3 = (c*c*c);
  const double t4 = (c*c*c*c);
  const double t5 = (s*s*s);
  const double t6 = (-t0*t1*chi*f_t);
  const double t7 = (-t5*c*chi*f_n);
  const double t8 = t3*chi*f_n*s;
  const double t9 = (s*s*s*s);
  const double t10 = c*f_n*s;
  // outputs (derivatives)
  w[0] = ((-t0*t1*chi*f_n) - t3*chi*f_t*s - c*f_t*s + t0*f_n + t4*chi*f_n + t5*c*chi*f_t);
  w[1] = (t6 - t1*f_t + t7 + t8 + t9*chi*f_t + t10);
  w[2] = (t6 + t7 + t0*f_t + t8 + t4*chi*f_t + t10);
  w[3] = ((-t5*c*chi*f_t) - t9*chi*f_n + t0*t1*chi*f_n + t3*chi*f_t*s + t1*f_n + c*f_t*s);
  w[4] = ((-M*t1*c*chi) - R*t3*f_t - R*(c*c*c*c*c)*chi*f_t - R*t1*c*f_t + M*t3*chi + M*c + R*t9*c*chi*f_t);
  w[5] = ((-M*t5*chi) - R*t0*f_t*s - R*t4*chi*f_t*s - R*t5*f_t + M*t0*chi*s + M*s + R*(s*s*s*s*s)*chi*f_t);
}

// Mode stick_roll_plus: s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))
// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with
// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.
// Linear in B. ds_dq may be null: then only s is computed.
// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.
inline void region_stick_roll_plus(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (1.0/2.0)*R*chi*k_n;
  const double t1 = (1.0/4.0)*R*k_t;
  const double t2 = (3.0/4.0)*R*k_n;
  const double t3 = (1.0/8.0)*R*chi*k_t;
  const double t4 = (7.0/8.0)*R*chi*k_n;
  const double t5 = (-(1.0/4.0)*R*k_t);
  const double t6 = (1.0/4.0)*R*k_n;
  const double t7 = (-(1.0/8.0)*R*chi*k_t);
  const double t8 = (1.0/8.0)*R*chi*k_n;
  const double t9 = (t7 + t8);
  const double t10 = (1.0/2.0)*R*k_n;
  const double t11 = (1.0/2.0)*R*k_t;
  const double t12 = (t7 + t10 + t11 + t8);
  const double t13 = (1.0/4.0)*R*chi*k_n;
  const double t14 = (1.0/4.0)*R*chi*k_t;
  const double t15 = (t5 + t13 + t14 + t6);
  const double t16 = (-(1.0/2.0)*R*k_t);
  const double t17 = (t16 + t7 + t10 + t8);
  const double t18 = (-(1.0/4.0)*R*chi*k_t);
  const double t19 = (t18 + t5 + t13 + t6);
  const double t20 = (t5 + t6);
  const double t21 = (-(1.0/4.0)*R*k_n);
  const double t22 = (t21 + t1);
  const double t23 = (-(1.0/8.0)*R*chi*k_n);
  const double t24 = (t23 + t3);
  const double t25 = (R*R);
  const double t26 = (1.0/2.0)*t25*k_t;
  const double t27 = (1.0/4.0)*t25*chi*k_t;
  const double t28 = (t26 + t27);
  const double t29 = (-(1.0/2.0)*t25*k_t);
  const double t30 = (t29 + t27);
  const double t31 = (-(1.0/4.0)*t25*chi*k_t);
  const double t32 = (-(1.0/2.0)*R*chi*k_t);
  const double t33 = (3.0/4.0)*R*k_t;
  const double t34 = (7.0/8.0)*R*chi*k_t;
  const double t35 = (t16 + t23 + t10 + t3);
  const double t36 = (t18 + t21 + t13 + t1);
  const double t37 = (-t25*chi*k_t);
  const double t38 = (t37 + (3.0/2.0)*t25*k_t);
  const double t39 = (t29 + (3.0/4.0)*t25*chi*k_t);
  const double t40 = (1.0/2.0)*R*chi*k_t;
  const double t41 = (t23 + t10 + t11 + t3);
  const double t42 = (t21 + t13 + t14 + t1);
  const double t43 = (t37 - (3.0/2.0)*t25*k_t);
  const double t44 = (t29 - (3.0/4.0)*t25*chi*k_t);
  const double t45 = (t29 + t31);
  const double t46 = (-(1.0/2.0)*R*chi*k_n);
  const double t47 = (t31 + t26);
  const double t48 = (-(3.0/2.0)*t25*eta_r*k_n);
  const double t49 = (-(1.0/2.0)*t25*eta_r*k_n);
  const double t50 = (-(3.0/4.0)*t25*chi*eta_r*k_n);
  const double t51 = (-(1.0/4.0)*t25*chi*eta_r*k_n);
  const double t52 = (t49 + t51);
  const double t53 = (1.0/2.0)*t25*eta_r*k_n;
  const double t54 = (t51 + t53);
  const double t55 = (1.0/4.0)*t25*chi*eta_r*k_n;
  const double t56 = (R*R*R);
  const double t57 = (1.0/2.0)*t56*chi*k_t;
  const double t58 = t56*k_t;
  const double t59 = t56*chi*k_t;
  const double t60 = (-(1.0/2.0)*t56*chi*k_t);
  const double t61 = (1.0/2.0)*f_initial;
  const double t62 = (1.0/4.0)*chi*f_initial;
  const double t63 = (1.0/2.0)*chi*f_initial;
  const double t64 = (-(1.0/4.0)*chi*f_initial);
  const double t65 = (-R*eta_r*f_initial);
  const double t66 = (-(1.0/2.0)*R*chi*eta_r*f_initial);
  // outputs
  D[0] = (t0 + t1 + t2)*B[0] + (t3 + t4 + R*k_n)*B[2] + (t5 + t0 + t6)*B[4] + t9*B[6];
  D[1] = t12*B[8] + t15*B[10] + t9*B[12];
  D[2] = t17*B[8] + t19*B[10] + t9*B[12];
  D[3] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[4] = t26*B[7] + t28*B[9] + t27*B[11];
  D[5] = t26*B[1] + t30*B[3] + t31*B[5];
  D[6] = t12*B[8] + t15*B[10] + t9*B[12];
  D[7] = (t32 + t6 + t33)*B[0] + ((-R*k_t) + t8 + t34)*B[2] + (t32 + t21 + t1)*B[4] + t24*B[6];
  D[8] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[9] = t35*B[8] + t36*B[10] + t24*B[12];
  D[10] = t26*B[1] + t30*B[3] + t31*B[5];
  D[11] = t38*B[7] + t39*B[9] + t31*B[11];
  D[12] = t17*B[8] + t19*B[10] + t9*B[12];
  D[13] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[14] = (t40 + t6 + t33)*B[0] + (t8 + t34 + R*k_t)*B[2] + (t21 + t40 + t1)*B[4] + t24*B[6];
  D[15] = t41*B[8] + t42*B[10] + t24*B[12];
  D[16] = t43*B[1] + t44*B[3] + t31*B[5];
  D[17] = t29*B[7] + t45*B[9] + t31*B[11];
  D[18] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[19] = t35*B[8] + t36*B[10] + t24*B[12];
  D[20] = t41*B[8] + t42*B[10] + t24*B[12];
  D[21] = (t46 + t1 + t2)*B[0] + ((-R*k_n) + t3 + t4)*B[2] + (t46 + t5 + t6)*B[4] + t9*B[6];
  D[22] = t29*B[7] + t45*B[9] + t31*B[11];
  D[23] = t29*B[1] + t47*B[3] + t27*B[5];
  D[24] = ((-t25*chi*eta_r*k_n) + t48)*B[1] + t26*B[7] + (t49 + t50)*B[3] + t28*B[9] + t51*B[5] + t27*B[11];
  D[25] = t26*B[1] + t49*B[7] + t30*B[3] + t52*B[9] + t31*B[5] + t51*B[11];
  D[26] = t43*B[1] + t49*B[7] + t44*B[3] + t52*B[9] + t31*B[5] + t51*B[11];
  D[27] = t49*B[1] + t29*B[7] + t54*B[3] + t45*B[9] + t55*B[5] + t31*B[11];
  D[28] = (t57 + t58)*B[0] + (t59 + t58)*B[2] + t57*B[4];
  D[29] = t58*B[8] + t57*B[10];
  D[30] = t26*B[1] + t49*B[7] + t30*B[3] + t52*B[9] + t31*B[5] + t51*B[11];
  D[31] = t49*B[1] + t38*B[7] + t54*B[3] + t39*B[9] + t55*B[5] + t31*B[11];
  D[32] = t49*B[1] + t29*B[7] + t54*B[3] + t45*B[9] + t55*B[5] + t31*B[11];
  D[33] = t29*B[1] + (t48 + t25*chi*eta_r*k_n)*B[7] + t47*B[3] + (t50 + t53)*B[9] + t27*B[5] + t55*B[11];
  D[34] = t58*B[8] + t57*B[10];
  D[35] = (t60 + t58)*B[0] + ((-t56*k_t) + t59)*B[2] + t60*B[4];
  s[0] = (t61 + t62)*B[0] + (t63 + t61)*B[2] + t62*B[4] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3] + k1*D[4] + k2*D[5];
  s[1] = t61*B[8] + t62*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9] + k1*D[10] + k2*D[11];
  s[2] = t61*B[8] + t62*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15] + k1*D[16] + k2*D[17];
  s[3] = (t64 + t61)*B[0] + ((-(1.0/2.0)*f_initial) + t63)*B[2] + t64*B[4] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21] + k1*D[22] + k2*D[23];
  s[4] = (t65 + t66)*B[1] + t66*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27] + k1*D[28] + k2*D[29];
  s[5] = (t65 + (1.0/2.0)*R*chi*eta_r*f_initial)*B[7] + t66*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33] + k1*D[34] + k2*D[35];
}

// Mode stick_roll_plus: region_stick_roll_plus computed in T, from B in T (ds_dq may be null).
template <class T>
inline void compensated_region_stick_roll_plus(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T k1 = q[4];
  const T k2 = q[5];
  const T R = p.R;
  const T k_n = p.k_n;
  const T k_t = p.k_t;
  const T chi = p.chi;
  const T f_initial = p.f_initial;
  const T eta_r = p.eta_r;
  T D_local[36];
  T* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const T t0 = (1.0/2.0)*R*chi*k_n;
  const T t1 = (1.0/4.0)*R*k_t;
  const T t2 = (3.0/4.0)*R*k_n;
  const T t3 = (1.0/8.0)*R*chi*k_t;
  const T t4 = (7.0/8.0)*R*chi*k_n;
  const T t5 = (-(1.0/4.0)*R*k_t);
  const T t6 = (1.0/4.0)*R*k_n;
  const T t7 = (-(1.0/8.0)*R*chi*k_t);
  const T t8 = (1.0/8.0)*R*chi*k_n;
  const T t9 = (t7 + t8);
  const T t10 = (1.0/2.0)*R*k_n;
  const T t11 = (1.0/2.0)*R*k_t;
  const T t12 = (t7 + t10 + t11 + t8);
  const T t13 = (1.0/4.0)*R*chi*k_n;
  const T t14 = (1.0/4.0)*R*chi*k_t;
  const T t15 = (t5 + t13 + t14 + t6);
  const T t16 = (-(1.0/2.0)*R*k_t);
  const T t17 = (t16 + t7 + t10 + t8);
  const T t18 = (-(1.0/4.0)*R*chi*k_t);
  const T t19 = (t18 + t5 + t13 + t6);
  const T t20 = (t5 + t6);
  const T t21 = (-(1.0/4.0)*R*k_n);
  const T t22 = (t21 + t1);
  const T t23 = (-(1.0/8.0)*R*chi*k_n);
  const T t24 = (t23 + t3);
  const T t25 = (R*R);
  const T t26 = (1.0/2.0)*t25*k_t;
  const T t27 = (1.0/4.0)*t25*chi*k_t;
  const T t28 = (t26 + t27);
  const T t29 = (-(1.0/2.0)*t25*k_t);
  const T t30 = (t29 + t27);
  const T t31 = (-(1.0/4.0)*t25*chi*k_t);
  const T t32 = (-(1.0/2.0)*R*chi*k_t);
  const T t33 = (3.0/4.0)*R*k_t;
  const T t34 = (7.0/8.0)*R*chi*k_t;
  const T t35 = (t16 + t23 + t10 + t3);
  const T t36 = (t18 + t21 + t13 + t1);
  const T t37 = (-t25*chi*k_t);
  const T t38 = (t37 + (3.0/2.0)*t25*k_t);
  const T t39 = (t29 + (3.0/4.0)*t25*chi*k_t);
  const T t40 = (1.0/2.0)*R*chi*k_t;
  const T t41 = (t23 + t10 + t11 + t3);
  const T t42 = (t21 + t13 + t14 + t1);
  const T t43 = (t37 - (3.0/2.0)*t25*k_t);
  const T t44 = (t29 - (3.0/4.0)*t25*chi*k_t);
  const T t45 = (t29 + t31);
  const T t46 = (-(1.0/2.0)*R*chi*k_n);
  const T t47 = (t31 + t26);
  const T t48 = (-(3.0/2.0)*t25*eta_r*k_n);
  const T t49 = (-(1.0/2.0)*t25*eta_r*k_n);
  const T t50 = (-(3.0/4.0)*t25*chi*eta_r*k_n);
  const T t51 = (-(1.0/4.0)*t25*chi*eta_r*k_n);
  const T t52 = (t49 + t51);
  const T t53 = (1.0/2.0)*t25*eta_r*k_n;
  const T t54 = (t51 + t53);
  const T t55 = (1.0/4.0)*t25*chi*eta_r*k_n;
  const T t56 = (R*R*R);
  const T t57 = (1.0/2.0)*t56*chi*k_t;
  const T t58 = t56*k_t;
  const T t59 = t56*chi*k_t;
  const T t60 = (-(1.0/2.0)*t56*chi*k_t);
  const T t61 = (1.0/2.0)*f_initial;
  const T t62 = (1.0/4.0)*chi*f_initial;
  const T t63 = (1.0/2.0)*chi*f_initial;
  const T t64 = (-(1.0/4.0)*chi*f_initial);
  const T t65 = (-R*eta_r*f_initial);
  const T t66 = (-(1.0/2.0)*R*chi*eta_r*f_initial);
  // outputs
  D[0] = (t0 + t1 + t2)*B[0] + (t3 + t4 + R*k_n)*B[2] + (t5 + t0 + t6)*B[4] + t9*B[6];
  D[1] = t12*B[8] + t15*B[10] + t9*B[12];
  D[2] = t17*B[8] + t19*B[10] + t9*B[12];
  D[3] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[4] = t26*B[7] + t28*B[9] + t27*B[11];
  D[5] = t26*B[1] + t30*B[3] + t31*B[5];
  D[6] = t12*B[8] + t15*B[10] + t9*B[12];
  D[7] = (t32 + t6 + t33)*B[0] + ((-R*k_t) + t8 + t34)*B[2] + (t32 + t21 + t1)*B[4] + t24*B[6];
  D[8] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[9] = t35*B[8] + t36*B[10] + t24*B[12];
  D[10] = t26*B[1] + t30*B[3] + t31*B[5];
  D[11] = t38*B[7] + t39*B[9] + t31*B[11];
  D[12] = t17*B[8] + t19*B[10] + t9*B[12];
  D[13] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[14] = (t40 + t6 + t33)*B[0] + (t8 + t34 + R*k_t)*B[2] + (t21 + t40 + t1)*B[4] + t24*B[6];
  D[15] = t41*B[8] + t42*B[10] + t24*B[12];
  D[16] = t43*B[1] + t44*B[3] + t31*B[5];
  D[17] = t29*B[7] + t45*B[9] + t31*B[11];
  D[18] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[19] = t35*B[8] + t36*B[10] + t24*B[12];
  D[20] = t41*B[8] + t42*B[10] + t24*B[12];
  D[21] = (t46 + t1 + t2)*B[0] + ((-R*k_n) + t3 + t4)*B[2] + (t46 + t5 + t6)*B[4] + t9*B[6];
  D[22] = t29*B[7] + t45*B[9] + t31*B[11];
  D[23] = t29*B[1] + t47*B[3] + t27*B[5];
  D[24] = ((-t25*chi*eta_r*k_n) + t48)*B[1] + t26*B[7] + (t49 + t50)*B[3] + t28*B[9] + t51*B[5] + t27*B[11];
  D[25] = t26*B[1] + t49*B[7] + t30*B[3] + t52*B[9] + t31*B[5] + t51*B[11];
  D[26] = t43*B[1] + t49*B[7] + t44*B[3] + t52*B[9] + t31*B[5] + t51*B[11];
  D[27] = t49*B[1] + t29*B[7] + t54*B[3] + t45*B[9] + t55*B[5] + t31*B[11];
  D[28] = (t57 + t58)*B[0] + (t59 + t58)*B[2] + t57*B[4];
  D[29] = t58*B[8] + t57*B[10];
  D[30] = t26*B[1] + t49*B[7] + t30*B[3] + t52*B[9] + t31*B[5] + t51*B[11];
  D[31] = t49*B[1] + t38*B[7] + t54*B[3] + t39*B[9] + t55*B[5] + t31*B[11];
  D[32] = t49*B[1] + t29*B[7] + t54*B[3] + t45*B[9] + t55*B[5] + t31*B[11];
  D[33] = t29*B[1] + (t48 + t25*chi*eta_r*k_n)*B[7] + t47*B[3] + (t50 + t53)*B[9] + t27*B[5] + t55*B[11];
  D[34] = t58*B[8] + t57*B[10];
  D[35] = (t60 + t58)*B[0] + ((-t56*k_t) + t59)*B[2] + t60*B[4];
  s[0] = (t61 + t62)*B[0] + (t63 + t61)*B[2] + t62*B[4] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3] + k1*D[4] + k2*D[5];
  s[1] = t61*B[8] + t62*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9] + k1*D[10] + k2*D[11];
  s[2] = t61*B[8] + t62*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15] + k1*D[16] + k2*D[17];
  s[3] = (t64 + t61)*B[0] + ((-(1.0/2.0)*f_initial) + t63)*B[2] + t64*B[4] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21] + k1*D[22] + k2*D[23];
  s[4] = (t65 + t66)*B[1] + t66*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27] + k1*D[28] + k2*D[29];
  s[5] = (t65 + (1.0/2.0)*R*chi*eta_r*f_initial)*B[7] + t66*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33] + k1*D[34] + k2*D[35];
}

// Mode stick_roll_plus: the contact at one direction, out = (Δu_n, Δu_t, Δω, f_n, f_t, M).
inline void contact_stick_roll_plus(const ContactParams& p, const double* q, double theta, double* out) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  out[0] = (2.0*R*t0*e11 + 2.0*R*t1*e22 + 2.0*R*c*e12*s + 2.0*R*c*e21*s);
  out[1] = ((-2.0*R*t1*e12) - 2.0*R*c*e11*s - 2.0*t2*c*k1 - 2.0*t2*k2*s + 2.0*R*t0*e21 + 2.0*R*c*e22*s);
  out[2] = (2.0*R*c*k1 + 2.0*R*k2*s);
  out[3] = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  out[4] = ((-2.0*R*t1*e12*k_t) - 2.0*R*c*e11*k_t*s - 2.0*t2*c*k1*k_t - 2.0*t2*k2*k_t*s + 2.0*R*t0*e21*k_t + 2.0*R*c*e22*k_t*s);
  out[5] = ((-R*eta_r*f_initial) - 2.0*t2*t0*e11*eta_r*k_n - 2.0*t2*t1*e22*eta_r*k_n - 2.0*t2*c*e12*eta_r*k_n*s - 2.0*t2*c*e21*eta_r*k_n*s);
}

// Mode stick_roll_plus: the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)
// without the prefactor (Leibniz boundary terms, pointwise quadrature).
inline void integrand_stick_roll_plus(const ContactParams& p, const double* q, double c, double s, double* w) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  const double f_n = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  const double f_t = ((-2.0*R*t1*e12*k_t) - 2.0*R*c*e11*k_t*s - 2.0*t2*c*k1*k_t - 2.0*t2*k2*k_t*s + 2.0*R*t0*e21*k_t + 2.0*R*c*e22*k_t*s);
  const double M = ((-R*eta_r*f_initial) - 2.0*t2*t0*e11*eta_r*k_n - 2.0*t2*t1*e22*eta_r*k_n - 2.0*t2*c*e12*eta_r*k_n*s - 2.0*t2*c*e21*eta_r*k_n*s);
  // (2.1)–(2.2) from the contact's f_n, f_t, M
  // intermediate terms (derivatives)
  const double t3 = (c*c*c);
  const double t4 = (c*c*c*c);
  const double t5 = (s*s*s);
  const double t6 = (-t0*t1*chi*f_t);
  const double t7 = (-t5*c*chi*f_n);
  const double t8 = t3*chi*f_n*s;
  const double t9 = (s*s*s*s);
  const double t10 = c*f_n*s;
  // outputs (derivatives)
  w[0] = ((-t0*t1*chi*f_n) - t3*chi*f_t*s - c*f_t*s + t0*f_n + t4*chi*f_n + t5*c*chi*f_t);
  w[1] = (t6 - t1*f_t + t7 + t8 + t9*chi*f_t + t10);
  w[2] = (t6 + t7 + t0*f_t + t8 + t4*chi*f_t + t10);
  w[3] = ((-t5*c*chi*f_t) - t9*chi*f_n + t0*t1*chi*f_n + t3*chi*f_t*s + t1*f_n + c*f_t*s);
  w[4] = ((-M*t1*c*chi) - R*t3*f_t - R*(c*c*c*c*c)*chi*f_t - R*t1*c*f_t + M*t3*chi + M*c + R*t9*c*chi*f_t);
  w[5] = ((-M*t5*chi) - R*t0*f_t*s - R*t4*chi*f_t*s - R*t5*f_t + M*t0*chi*s + M*s + R*(s*s*s*s*s)*chi*f_t);
}

// Mode slide_plus_roll_minus: s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))
// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with
// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.
// Linear in B. ds_dq may be null: then only s is computed.
// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.
inline void region_slide_plus_roll_minus(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (1.0/2.0)*R*chi*k_n;
  const double t1 = (3.0/4.0)*R*k_n;
  const double t2 = (7.0/8.0)*R*chi*k_n;
  const double t3 = (1.0/2.0)*R*k_n*mu;
  const double t4 = (1.0/8.0)*R*chi*k_n*mu;
  const double t5 = (1.0/4.0)*R*k_n;
  const double t6 = (1.0/4.0)*R*chi*k_n*mu;
  const double t7 = (1.0/4.0)*R*k_n*mu;
  const double t8 = (1.0/8.0)*R*chi*k_n;
  const double t9 = (1.0/2.0)*R*k_n;
  const double t10 = (t9 + t8);
  const double t11 = (-(1.0/4.0)*R*k_n*mu);
  const double t12 = (1.0/4.0)*R*chi*k_n;
  const double t13 = (t12 + t5);
  const double t14 = (-(1.0/8.0)*R*chi*k_n*mu);
  const double t15 = (t14 + t3);
  const double t16 = (-(1.0/4.0)*R*k_n);
  const double t17 = (t11 + t6);
  const double t18 = (-(1.0/8.0)*R*chi*k_n);
  const double t19 = (-(1.0/2.0)*R*chi*k_n*mu);
  const double t20 = (-R*k_n*mu);
  const double t21 = (t18 + t9);
  const double t22 = (t16 + t12);
  const double t23 = (-(1.0/2.0)*R*k_n*mu);
  const double t24 = (t23 + t14);
  const double t25 = (-(1.0/4.0)*R*chi*k_n*mu);
  const double t26 = (t25 + t11);
  const double t27 = (-(1.0/2.0)*R*chi*k_n);
  const double t28 = (R*R);
  const double t29 = (3.0/2.0)*t28*eta_r*k_n;
  const double t30 = (3.0/2.0)*t28*k_n*mu;
  const double t31 = (1.0/2.0)*t28*eta_r*k_n;
  const double t32 = (1.0/2.0)*t28*k_n*mu;
  const double t33 = (3.0/4.0)*t28*chi*eta_r*k_n;
  const double t34 = (3.0/4.0)*t28*chi*k_n*mu;
  const double t35 = (1.0/4.0)*t28*chi*eta_r*k_n;
  const double t36 = (1.0/4.0)*t28*chi*k_n*mu;
  const double t37 = (t35 + t36);
  const double t38 = (t31 + t32);
  const double t39 = (t31 + t32 + t35 + t36);
  const double t40 = (-(1.0/2.0)*t28*eta_r*k_n);
  const double t41 = (-(1.0/2.0)*t28*k_n*mu);
  const double t42 = (t40 + t41 + t35 + t36);
  const double t43 = ((-(1.0/4.0)*t28*chi*eta_r*k_n) - t36);
  const double t44 = (1.0/2.0)*f_initial;
  const double t45 = (1.0/4.0)*chi*f_initial;
  const double t46 = (1.0/2.0)*chi*f_initial;
  const double t47 = (1.0/2.0)*f_initial*mu;
  const double t48 = (-(1.0/4.0)*chi*f_initial*mu);
  const double t49 = (-(1.0/2.0)*f_initial*mu);
  const double t50 = (-(1.0/4.0)*chi*f_initial);
  const double t51 = (1.0/2.0)*R*chi*eta_r*f_initial;
  const double t52 = (1.0/2.0)*R*chi*f_initial*mu;
  const double t53 = R*eta_r*f_initial;
  const double t54 = R*f_initial*mu;
  const double t55 = (t51 + t52);
  // outputs
  D[0] = (t0 + t1)*B[0] + (t2 + R*k_n)*B[2] + (t3 + t4)*B[8] + (t0 + t5)*B[4] + (t6 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[1] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[2] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[3] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[7] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[8] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[9] = (t19 + (3.0/4.0)*R*k_n*mu)*B[0] + (t20 + (7.0/8.0)*R*chi*k_n*mu)*B[2] + t21*B[8] + (t19 + t7)*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t19 - (3.0/4.0)*R*k_n*mu)*B[0] + (t20 - (7.0/8.0)*R*chi*k_n*mu)*B[2] + t10*B[8] + (t19 + t11)*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[13] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[14] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[15] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[19] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[20] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[21] = (t27 + t1)*B[0] + ((-R*k_n) + t2)*B[2] + (t23 + t4)*B[8] + (t27 + t5)*B[4] + (t25 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = (t29 + t30 + t28*chi*eta_r*k_n + t28*chi*k_n*mu)*B[1] + (t31 + t32 + t33 + t34)*B[3] + t37*B[5];
  D[25] = t38*B[7] + t39*B[9] + t37*B[11];
  D[26] = t38*B[7] + t39*B[9] + t37*B[11];
  D[27] = t38*B[1] + t42*B[3] + t43*B[5];
  D[28] = 0.0;
  D[29] = 0.0;
  D[30] = t38*B[7] + t39*B[9] + t37*B[11];
  D[31] = t38*B[1] + t42*B[3] + t43*B[5];
  D[32] = t38*B[1] + t42*B[3] + t43*B[5];
  D[33] = ((-t28*chi*eta_r*k_n) - t28*chi*k_n*mu + t29 + t30)*B[7] + (t40 + t41 + t33 + t34)*B[9] + t43*B[11];
  D[34] = 0.0;
  D[35] = 0.0;
  s[0] = (t44 + t45)*B[0] + (t46 + t44)*B[2] + t47*B[8] + t45*B[4] + (1.0/4.0)*chi*f_initial*mu*B[10] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t48 + t47)*B[0] + (t49 + (1.0/2.0)*chi*f_initial*mu)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (t49 + t48)*B[0] + ((-(1.0/2.0)*chi*f_initial*mu) + t49)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = (t50 + t44)*B[0] + ((-(1.0/2.0)*f_initial) + t46)*B[2] + t49*B[8] + t50*B[4] + t48*B[10] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = (t51 + t52 + t53 + t54)*B[1] + t55*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27];
  s[5] = ((-(1.0/2.0)*R*chi*eta_r*f_initial) - t52 + t53 + t54)*B[7] + t55*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33];
}

// Mode slide_plus_roll_minus: region_slide_plus_roll_minus computed in T, from B in T (ds_dq may be null).
template <class T>
inline void compensated_region_slide_plus_roll_minus(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T R = p.R;
  const T k_n = p.k_n;
  const T mu = p.mu;
  const T chi = p.chi;
  const T f_initial = p.f_initial;
  const T eta_r = p.eta_r;
  T D_local[36];
  T* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const T t0 = (1.0/2.0)*R*chi*k_n;
  const T t1 = (3.0/4.0)*R*k_n;
  const T t2 = (7.0/8.0)*R*chi*k_n;
  const T t3 = (1.0/2.0)*R*k_n*mu;
  const T t4 = (1.0/8.0)*R*chi*k_n*mu;
  const T t5 = (1.0/4.0)*R*k_n;
  const T t6 = (1.0/4.0)*R*chi*k_n*mu;
  const T t7 = (1.0/4.0)*R*k_n*mu;
  const T t8 = (1.0/8.0)*R*chi*k_n;
  const T t9 = (1.0/2.0)*R*k_n;
  const T t10 = (t9 + t8);
  const T t11 = (-(1.0/4.0)*R*k_n*mu);
  const T t12 = (1.0/4.0)*R*chi*k_n;
  const T t13 = (t12 + t5);
  const T t14 = (-(1.0/8.0)*R*chi*k_n*mu);
  const T t15 = (t14 + t3);
  const T t16 = (-(1.0/4.0)*R*k_n);
  const T t17 = (t11 + t6);
  const T t18 = (-(1.0/8.0)*R*chi*k_n);
  const T t19 = (-(1.0/2.0)*R*chi*k_n*mu);
  const T t20 = (-R*k_n*mu);
  const T t21 = (t18 + t9);
  const T t22 = (t16 + t12);
  const T t23 = (-(1.0/2.0)*R*k_n*mu);
  const T t24 = (t23 + t14);
  const T t25 = (-(1.0/4.0)*R*chi*k_n*mu);
  const T t26 = (t25 + t11);
  const T t27 = (-(1.0/2.0)*R*chi*k_n);
  const T t28 = (R*R);
  const T t29 = (3.0/2.0)*t28*eta_r*k_n;
  const T t30 = (3.0/2.0)*t28*k_n*mu;
  const T t31 = (1.0/2.0)*t28*eta_r*k_n;
  const T t32 = (1.0/2.0)*t28*k_n*mu;
  const T t33 = (3.0/4.0)*t28*chi*eta_r*k_n;
  const T t34 = (3.0/4.0)*t28*chi*k_n*mu;
  const T t35 = (1.0/4.0)*t28*chi*eta_r*k_n;
  const T t36 = (1.0/4.0)*t28*chi*k_n*mu;
  const T t37 = (t35 + t36);
  const T t38 = (t31 + t32);
  const T t39 = (t31 + t32 + t35 + t36);
  const T t40 = (-(1.0/2.0)*t28*eta_r*k_n);
  const T t41 = (-(1.0/2.0)*t28*k_n*mu);
  const T t42 = (t40 + t41 + t35 + t36);
  const T t43 = ((-(1.0/4.0)*t28*chi*eta_r*k_n) - t36);
  const T t44 = (1.0/2.0)*f_initial;
  const T t45 = (1.0/4.0)*chi*f_initial;
  const T t46 = (1.0/2.0)*chi*f_initial;
  const T t47 = (1.0/2.0)*f_initial*mu;
  const T t48 = (-(1.0/4.0)*chi*f_initial*mu);
  const T t49 = (-(1.0/2.0)*f_initial*mu);
  const T t50 = (-(1.0/4.0)*chi*f_initial);
  const T t51 = (1.0/2.0)*R*chi*eta_r*f_initial;
  const T t52 = (1.0/2.0)*R*chi*f_initial*mu;
  const T t53 = R*eta_r*f_initial;
  const T t54 = R*f_initial*mu;
  const T t55 = (t51 + t52);
  // outputs
  D[0] = (t0 + t1)*B[0] + (t2 + R*k_n)*B[2] + (t3 + t4)*B[8] + (t0 + t5)*B[4] + (t6 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[1] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[2] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[3] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[7] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[8] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[9] = (t19 + (3.0/4.0)*R*k_n*mu)*B[0] + (t20 + (7.0/8.0)*R*chi*k_n*mu)*B[2] + t21*B[8] + (t19 + t7)*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t19 - (3.0/4.0)*R*k_n*mu)*B[0] + (t20 - (7.0/8.0)*R*chi*k_n*mu)*B[2] + t10*B[8] + (t19 + t11)*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[13] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[14] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[15] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[19] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[20] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[21] = (t27 + t1)*B[0] + ((-R*k_n) + t2)*B[2] + (t23 + t4)*B[8] + (t27 + t5)*B[4] + (t25 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = (t29 + t30 + t28*chi*eta_r*k_n + t28*chi*k_n*mu)*B[1] + (t31 + t32 + t33 + t34)*B[3] + t37*B[5];
  D[25] = t38*B[7] + t39*B[9] + t37*B[11];
  D[26] = t38*B[7] + t39*B[9] + t37*B[11];
  D[27] = t38*B[1] + t42*B[3] + t43*B[5];
  D[28] = 0.0;
  D[29] = 0.0;
  D[30] = t38*B[7] + t39*B[9] + t37*B[11];
  D[31] = t38*B[1] + t42*B[3] + t43*B[5];
  D[32] = t38*B[1] + t42*B[3] + t43*B[5];
  D[33] = ((-t28*chi*eta_r*k_n) - t28*chi*k_n*mu + t29 + t30)*B[7] + (t40 + t41 + t33 + t34)*B[9] + t43*B[11];
  D[34] = 0.0;
  D[35] = 0.0;
  s[0] = (t44 + t45)*B[0] + (t46 + t44)*B[2] + t47*B[8] + t45*B[4] + (1.0/4.0)*chi*f_initial*mu*B[10] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t48 + t47)*B[0] + (t49 + (1.0/2.0)*chi*f_initial*mu)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (t49 + t48)*B[0] + ((-(1.0/2.0)*chi*f_initial*mu) + t49)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = (t50 + t44)*B[0] + ((-(1.0/2.0)*f_initial) + t46)*B[2] + t49*B[8] + t50*B[4] + t48*B[10] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = (t51 + t52 + t53 + t54)*B[1] + t55*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27];
  s[5] = ((-(1.0/2.0)*R*chi*eta_r*f_initial) - t52 + t53 + t54)*B[7] + t55*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33];
}

// Mode slide_plus_roll_minus: the contact at one direction, out = (Δu_n, Δu_t, Δω, f_n, f_t, M).
inline void contact_slide_plus_roll_minus(const ContactParams& p, const double* q, double theta, double* out) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double mu = p.mu;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  out[0] = (2.0*R*t0*e11 + 2.0*R*t1*e22 + 2.0*R*c*e12*s + 2.0*R*c*e21*s);
  out[1] = ((-2.0*R*t1*e12) - 2.0*R*c*e11*s - 2.0*t2*c*k1 - 2.0*t2*k2*s + 2.0*R*t0*e21 + 2.0*R*c*e22*s);
  out[2] = (2.0*R*c*k1 + 2.0*R*k2*s);
  out[3] = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  out[4] = ((-f_initial*mu) - 2.0*R*t0*e11*k_n*mu - 2.0*R*t1*e22*k_n*mu - 2.0*R*c*e12*k_n*mu*s - 2.0*R*c*e21*k_n*mu*s);
  out[5] = (2.0*t2*t0*e11*eta_r*k_n + 2.0*t2*t1*e22*eta_r*k_n + 2.0*t2*c*e12*eta_r*k_n*s + 2.0*t2*c*e21*eta_r*k_n*s + R*eta_r*f_initial);
}

// Mode slide_plus_roll_minus: the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)
// without the prefactor (Leibniz boundary terms, pointwise quadrature).
inline void integrand_slide_plus_roll_minus(const ContactParams& p, const double* q, double c, double s, double* w) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  const double f_n = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  const double f_t = ((-f_initial*mu) - 2.0*R*t0*e11*k_n*mu - 2.0*R*t1*e22*k_n*mu - 2.0*R*c*e12*k_n*mu*s - 2.0*R*c*e21*k_n*mu*s);
  const double M = (2.0*t2*t0*e11*eta_r*k_n + 2.0*t2*t1*e22*eta_r*k_n + 2.0*t2*c*e12*eta_r*k_n*s + 2.0*t2*c*e21*eta_r*k_n*s + R*eta_r*f_initial);
  // (2.1)–(2.2) from the contact's f_n, f_t, M
  // intermediate terms (derivatives)
  const double t3 = (c*c*c);
  const double t4 = (c*c*c*c);
  const double t5 = (s*s*s);
  const double t6 = (-t0*t1*chi*f_t);
  const double t7 = (-t5*c*chi*f_n);
  const double t8 = t3*chi*f_n*s;
  const double t9 = (s*s*s*s);
  const double t10 = c*f_n*s;
  // outputs (derivatives)
  w[0] = ((-t0*t1*chi*f_n) - t3*chi*f_t*s - c*f_t*s + t0*f_n + t4*chi*f_n + t5*c*chi*f_t);
  w[1] = (t6 - t1*f_t + t7 + t8 + t9*chi*f_t + t10);
  w[2] = (t6 + t7 + t0*f_t + t8 + t4*chi*f_t + t10);
  w[3] = ((-t5*c*chi*f_t) - t9*chi*f_n + t0*t1*chi*f_n + t3*chi*f_t*s + t1*f_n + c*f_t*s);
  w[4] = ((-M*t1*c*chi) - R*t3*f_t - R*(c*c*c*c*c)*chi*f_t - R*t1*c*f_t + M*t3*chi + M*c + R*t9*c*chi*f_t);
  w[5] = ((-M*t5*chi) - R*t0*f_t*s - R*t4*chi*f_t*s - R*t5*f_t + M*t0*chi*s + M*s + R*(s*s*s*s*s)*chi*f_t);
}

// Mode slide_minus_roll_minus: s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))
// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with
// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.
// Linear in B. ds_dq may be null: then only s is computed.
// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.
inline void region_slide_minus_roll_minus(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (1.0/2.0)*R*chi*k_n;
  const double t1 = (3.0/4.0)*R*k_n;
  const double t2 = (7.0/8.0)*R*chi*k_n;
  const double t3 = (-(1.0/2.0)*R*k_n*mu);
  const double t4 = (-(1.0/8.0)*R*chi*k_n*mu);
  const double t5 = (1.0/4.0)*R*k_n;
  const double t6 = (-(1.0/4.0)*R*chi*k_n*mu);
  const double t7 = (-(1.0/4.0)*R*k_n*mu);
  const double t8 = (1.0/8.0)*R*chi*k_n;
  const double t9 = (1.0/2.0)*R*k_n;
  const double t10 = (t9 + t8);
  const double t11 = (1.0/4.0)*R*k_n*mu;
  const double t12 = (1.0/4.0)*R*chi*k_n;
  const double t13 = (t12 + t5);
  const double t14 = (1.0/8.0)*R*chi*k_n*mu;
  const double t15 = (t3 + t14);
  const double t16 = (-(1.0/4.0)*R*k_n);
  const double t17 = (t6 + t11);
  const double t18 = (-(1.0/8.0)*R*chi*k_n);
  const double t19 = (1.0/2.0)*R*chi*k_n*mu;
  const double t20 = R*k_n*mu;
  const double t21 = (t18 + t9);
  const double t22 = (t16 + t12);
  const double t23 = (1.0/2.0)*R*k_n*mu;
  const double t24 = (t23 + t14);
  const double t25 = (1.0/4.0)*R*chi*k_n*mu;
  const double t26 = (t25 + t11);
  const double t27 = (-(1.0/2.0)*R*chi*k_n);
  const double t28 = (R*R);
  const double t29 = (-(3.0/2.0)*t28*k_n*mu);
  const double t30 = (3.0/2.0)*t28*eta_r*k_n;
  const double t31 = (-(1.0/2.0)*t28*k_n*mu);
  const double t32 = (-(3.0/4.0)*t28*chi*k_n*mu);
  const double t33 = (1.0/2.0)*t28*eta_r*k_n;
  const double t34 = (3.0/4.0)*t28*chi*eta_r*k_n;
  const double t35 = (-(1.0/4.0)*t28*chi*k_n*mu);
  const double t36 = (1.0/4.0)*t28*chi*eta_r*k_n;
  const double t37 = (t35 + t36);
  const double t38 = (t31 + t33);
  const double t39 = (t31 + t35 + t33 + t36);
  const double t40 = (-(1.0/2.0)*t28*eta_r*k_n);
  const double t41 = (1.0/2.0)*t28*k_n*mu;
  const double t42 = (t40 + t35 + t41 + t36);
  const double t43 = ((-(1.0/4.0)*t28*chi*eta_r*k_n) + (1.0/4.0)*t28*chi*k_n*mu);
  const double t44 = (1.0/2.0)*f_initial;
  const double t45 = (1.0/4.0)*chi*f_initial;
  const double t46 = (1.0/2.0)*chi*f_initial;
  const double t47 = (-(1.0/2.0)*f_initial*mu);
  const double t48 = (1.0/4.0)*chi*f_initial*mu;
  const double t49 = (1.0/2.0)*f_initial*mu;
  const double t50 = (-(1.0/4.0)*chi*f_initial);
  const double t51 = (-R*f_initial*mu);
  const double t52 = (-(1.0/2.0)*R*chi*f_initial*mu);
  const double t53 = (1.0/2.0)*R*chi*eta_r*f_initial;
  const double t54 = R*eta_r*f_initial;
  const double t55 = (t52 + t53);
  // outputs
  D[0] = (t0 + t1)*B[0] + (t2 + R*k_n)*B[2] + (t3 + t4)*B[8] + (t0 + t5)*B[4] + (t6 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[1] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[2] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[3] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[7] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[8] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[9] = ((-(3.0/4.0)*R*k_n*mu) + t19)*B[0] + ((-(7.0/8.0)*R*chi*k_n*mu) + t20)*B[2] + t21*B[8] + (t7 + t19)*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t19 + (3.0/4.0)*R*k_n*mu)*B[0] + ((7.0/8.0)*R*chi*k_n*mu + t20)*B[2] + t10*B[8] + (t19 + t11)*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[13] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[14] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[15] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[19] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[20] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[21] = (t27 + t1)*B[0] + ((-R*k_n) + t2)*B[2] + (t4 + t23)*B[8] + (t27 + t5)*B[4] + (t7 + t25)*B[10] + t8*B[6] + t4*B[12];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = ((-t28*chi*k_n*mu) + t29 + t30 + t28*chi*eta_r*k_n)*B[1] + (t31 + t32 + t33 + t34)*B[3] + t37*B[5];
  D[25] = t38*B[7] + t39*B[9] + t37*B[11];
  D[26] = t38*B[7] + t39*B[9] + t37*B[11];
  D[27] = t38*B[1] + t42*B[3] + t43*B[5];
  D[28] = 0.0;
  D[29] = 0.0;
  D[30] = t38*B[7] + t39*B[9] + t37*B[11];
  D[31] = t38*B[1] + t42*B[3] + t43*B[5];
  D[32] = t38*B[1] + t42*B[3] + t43*B[5];
  D[33] = ((-t28*chi*eta_r*k_n) + t29 + t30 + t28*chi*k_n*mu)*B[7] + (t40 + t32 + t41 + t34)*B[9] + t43*B[11];
  D[34] = 0.0;
  D[35] = 0.0;
  s[0] = (t44 + t45)*B[0] + (t46 + t44)*B[2] + t47*B[8] + t45*B[4] + (-(1.0/4.0)*chi*f_initial*mu)*B[10] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t47 + t48)*B[0] + ((-(1.0/2.0)*chi*f_initial*mu) + t49)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (t49 + t48)*B[0] + ((1.0/2.0)*chi*f_initial*mu + t49)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = (t50 + t44)*B[0] + ((-(1.0/2.0)*f_initial) + t46)*B[2] + t49*B[8] + t50*B[4] + t48*B[10] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = (t51 + t52 + t53 + t54)*B[1] + t55*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27];
  s[5] = (t51 - t53 + (1.0/2.0)*R*chi*f_initial*mu + t54)*B[7] + t55*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33];
}

// Mode slide_minus_roll_minus: region_slide_minus_roll_minus computed in T, from B in T (ds_dq may be null).
template <class T>
inline void compensated_region_slide_minus_roll_minus(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T R = p.R;
  const T k_n = p.k_n;
  const T mu = p.mu;
  const T chi = p.chi;
  const T f_initial = p.f_initial;
  const T eta_r = p.eta_r;
  T D_local[36];
  T* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const T t0 = (1.0/2.0)*R*chi*k_n;
  const T t1 = (3.0/4.0)*R*k_n;
  const T t2 = (7.0/8.0)*R*chi*k_n;
  const T t3 = (-(1.0/2.0)*R*k_n*mu);
  const T t4 = (-(1.0/8.0)*R*chi*k_n*mu);
  const T t5 = (1.0/4.0)*R*k_n;
  const T t6 = (-(1.0/4.0)*R*chi*k_n*mu);
  const T t7 = (-(1.0/4.0)*R*k_n*mu);
  const T t8 = (1.0/8.0)*R*chi*k_n;
  const T t9 = (1.0/2.0)*R*k_n;
  const T t10 = (t9 + t8);
  const T t11 = (1.0/4.0)*R*k_n*mu;
  const T t12 = (1.0/4.0)*R*chi*k_n;
  const T t13 = (t12 + t5);
  const T t14 = (1.0/8.0)*R*chi*k_n*mu;
  const T t15 = (t3 + t14);
  const T t16 = (-(1.0/4.0)*R*k_n);
  const T t17 = (t6 + t11);
  const T t18 = (-(1.0/8.0)*R*chi*k_n);
  const T t19 = (1.0/2.0)*R*chi*k_n*mu;
  const T t20 = R*k_n*mu;
  const T t21 = (t18 + t9);
  const T t22 = (t16 + t12);
  const T t23 = (1.0/2.0)*R*k_n*mu;
  const T t24 = (t23 + t14);
  const T t25 = (1.0/4.0)*R*chi*k_n*mu;
  const T t26 = (t25 + t11);
  const T t27 = (-(1.0/2.0)*R*chi*k_n);
  const T t28 = (R*R);
  const T t29 = (-(3.0/2.0)*t28*k_n*mu);
  const T t30 = (3.0/2.0)*t28*eta_r*k_n;
  const T t31 = (-(1.0/2.0)*t28*k_n*mu);
  const T t32 = (-(3.0/4.0)*t28*chi*k_n*mu);
  const T t33 = (1.0/2.0)*t28*eta_r*k_n;
  const T t34 = (3.0/4.0)*t28*chi*eta_r*k_n;
  const T t35 = (-(1.0/4.0)*t28*chi*k_n*mu);
  const T t36 = (1.0/4.0)*t28*chi*eta_r*k_n;
  const T t37 = (t35 + t36);
  const T t38 = (t31 + t33);
  const T t39 = (t31 + t35 + t33 + t36);
  const T t40 = (-(1.0/2.0)*t28*eta_r*k_n);
  const T t41 = (1.0/2.0)*t28*k_n*mu;
  const T t42 = (t40 + t35 + t41 + t36);
  const T t43 = ((-(1.0/4.0)*t28*chi*eta_r*k_n) + (1.0/4.0)*t28*chi*k_n*mu);
  const T t44 = (1.0/2.0)*f_initial;
  const T t45 = (1.0/4.0)*chi*f_initial;
  const T t46 = (1.0/2.0)*chi*f_initial;
  const T t47 = (-(1.0/2.0)*f_initial*mu);
  const T t48 = (1.0/4.0)*chi*f_initial*mu;
  const T t49 = (1.0/2.0)*f_initial*mu;
  const T t50 = (-(1.0/4.0)*chi*f_initial);
  const T t51 = (-R*f_initial*mu);
  const T t52 = (-(1.0/2.0)*R*chi*f_initial*mu);
  const T t53 = (1.0/2.0)*R*chi*eta_r*f_initial;
  const T t54 = R*eta_r*f_initial;
  const T t55 = (t52 + t53);
  // outputs
  D[0] = (t0 + t1)*B[0] + (t2 + R*k_n)*B[2] + (t3 + t4)*B[8] + (t0 + t5)*B[4] + (t6 + t7)*B[10] + t8*B[6] + t4*B[12];
  D[1] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[2] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[3] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[4] = 0.0;
  D[5] = 0.0;
  D[6] = t7*B[0] + t4*B[2] + t10*B[8] + t11*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[7] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[8] = t5*B[0] + t8*B[2] + t15*B[8] + t16*B[4] + t17*B[10] + t18*B[6] + t14*B[12];
  D[9] = ((-(3.0/4.0)*R*k_n*mu) + t19)*B[0] + ((-(7.0/8.0)*R*chi*k_n*mu) + t20)*B[2] + t21*B[8] + (t7 + t19)*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[10] = 0.0;
  D[11] = 0.0;
  D[12] = (t19 + (3.0/4.0)*R*k_n*mu)*B[0] + ((7.0/8.0)*R*chi*k_n*mu + t20)*B[2] + t10*B[8] + (t19 + t11)*B[4] + t13*B[10] + t14*B[6] + t8*B[12];
  D[13] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[14] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[15] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[16] = 0.0;
  D[17] = 0.0;
  D[18] = t5*B[0] + t8*B[2] + t24*B[8] + t16*B[4] + t26*B[10] + t18*B[6] + t14*B[12];
  D[19] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[20] = t11*B[0] + t14*B[2] + t21*B[8] + t7*B[4] + t22*B[10] + t4*B[6] + t18*B[12];
  D[21] = (t27 + t1)*B[0] + ((-R*k_n) + t2)*B[2] + (t4 + t23)*B[8] + (t27 + t5)*B[4] + (t7 + t25)*B[10] + t8*B[6] + t4*B[12];
  D[22] = 0.0;
  D[23] = 0.0;
  D[24] = ((-t28*chi*k_n*mu) + t29 + t30 + t28*chi*eta_r*k_n)*B[1] + (t31 + t32 + t33 + t34)*B[3] + t37*B[5];
  D[25] = t38*B[7] + t39*B[9] + t37*B[11];
  D[26] = t38*B[7] + t39*B[9] + t37*B[11];
  D[27] = t38*B[1] + t42*B[3] + t43*B[5];
  D[28] = 0.0;
  D[29] = 0.0;
  D[30] = t38*B[7] + t39*B[9] + t37*B[11];
  D[31] = t38*B[1] + t42*B[3] + t43*B[5];
  D[32] = t38*B[1] + t42*B[3] + t43*B[5];
  D[33] = ((-t28*chi*eta_r*k_n) + t29 + t30 + t28*chi*k_n*mu)*B[7] + (t40 + t32 + t41 + t34)*B[9] + t43*B[11];
  D[34] = 0.0;
  D[35] = 0.0;
  s[0] = (t44 + t45)*B[0] + (t46 + t44)*B[2] + t47*B[8] + t45*B[4] + (-(1.0/4.0)*chi*f_initial*mu)*B[10] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3];
  s[1] = (t47 + t48)*B[0] + ((-(1.0/2.0)*chi*f_initial*mu) + t49)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9];
  s[2] = (t49 + t48)*B[0] + ((1.0/2.0)*chi*f_initial*mu + t49)*B[2] + t44*B[8] + t48*B[4] + t45*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15];
  s[3] = (t50 + t44)*B[0] + ((-(1.0/2.0)*f_initial) + t46)*B[2] + t49*B[8] + t50*B[4] + t48*B[10] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21];
  s[4] = (t51 + t52 + t53 + t54)*B[1] + t55*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27];
  s[5] = (t51 - t53 + (1.0/2.0)*R*chi*f_initial*mu + t54)*B[7] + t55*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33];
}

// Mode slide_minus_roll_minus: the contact at one direction, out = (Δu_n, Δu_t, Δω, f_n, f_t, M).
inline void contact_slide_minus_roll_minus(const ContactParams& p, const double* q, double theta, double* out) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double mu = p.mu;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  out[0] = (2.0*R*t0*e11 + 2.0*R*t1*e22 + 2.0*R*c*e12*s + 2.0*R*c*e21*s);
  out[1] = ((-2.0*R*t1*e12) - 2.0*R*c*e11*s - 2.0*t2*c*k1 - 2.0*t2*k2*s + 2.0*R*t0*e21 + 2.0*R*c*e22*s);
  out[2] = (2.0*R*c*k1 + 2.0*R*k2*s);
  out[3] = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  out[4] = (2.0*R*t0*e11*k_n*mu + 2.0*R*t1*e22*k_n*mu + 2.0*R*c*e12*k_n*mu*s + 2.0*R*c*e21*k_n*mu*s + f_initial*mu);
  out[5] = (2.0*t2*t0*e11*eta_r*k_n + 2.0*t2*t1*e22*eta_r*k_n + 2.0*t2*c*e12*eta_r*k_n*s + 2.0*t2*c*e21*eta_r*k_n*s + R*eta_r*f_initial);
}

// Mode slide_minus_roll_minus: the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)
// without the prefactor (Leibniz boundary terms, pointwise quadrature).
inline void integrand_slide_minus_roll_minus(const ContactParams& p, const double* q, double c, double s, double* w) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double R = p.R;
  const double k_n = p.k_n;
  const double mu = p.mu;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  const double f_n = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  const double f_t = (2.0*R*t0*e11*k_n*mu + 2.0*R*t1*e22*k_n*mu + 2.0*R*c*e12*k_n*mu*s + 2.0*R*c*e21*k_n*mu*s + f_initial*mu);
  const double M = (2.0*t2*t0*e11*eta_r*k_n + 2.0*t2*t1*e22*eta_r*k_n + 2.0*t2*c*e12*eta_r*k_n*s + 2.0*t2*c*e21*eta_r*k_n*s + R*eta_r*f_initial);
  // (2.1)–(2.2) from the contact's f_n, f_t, M
  // intermediate terms (derivatives)
  const double t3 = (c*c*c);
  const double t4 = (c*c*c*c);
  const double t5 = (s*s*s);
  const double t6 = (-t0*t1*chi*f_t);
  const double t7 = (-t5*c*chi*f_n);
  const double t8 = t3*chi*f_n*s;
  const double t9 = (s*s*s*s);
  const double t10 = c*f_n*s;
  // outputs (derivatives)
  w[0] = ((-t0*t1*chi*f_n) - t3*chi*f_t*s - c*f_t*s + t0*f_n + t4*chi*f_n + t5*c*chi*f_t);
  w[1] = (t6 - t1*f_t + t7 + t8 + t9*chi*f_t + t10);
  w[2] = (t6 + t7 + t0*f_t + t8 + t4*chi*f_t + t10);
  w[3] = ((-t5*c*chi*f_t) - t9*chi*f_n + t0*t1*chi*f_n + t3*chi*f_t*s + t1*f_n + c*f_t*s);
  w[4] = ((-M*t1*c*chi) - R*t3*f_t - R*(c*c*c*c*c)*chi*f_t - R*t1*c*f_t + M*t3*chi + M*c + R*t9*c*chi*f_t);
  w[5] = ((-M*t5*chi) - R*t0*f_t*s - R*t4*chi*f_t*s - R*t5*f_t + M*t0*chi*s + M*s + R*(s*s*s*s*s)*chi*f_t);
}

// Mode stick_roll_minus: s[i] = ∫_x^y w_i dθ (without the prefactor 1/(πR(1+ν))·N/(2π))
// and ds_dq[6i+j] = ∂s[i]/∂q_j, given B from harmonic_basis(x, y); with
// point_basis(θ) instead, the integrand w_i(θ) and its q-derivative.
// Linear in B. ds_dq may be null: then only s is computed.
// w is affine in q: s = s|_{q=0} + Σ_j q_j ∂s/∂q_j, from the derivatives.
inline void region_stick_roll_minus(const ContactParams& p, const double* q, const double* B, double* s, double* ds_dq) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  double D_local[36];
  double* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const double t0 = (1.0/2.0)*R*chi*k_n;
  const double t1 = (1.0/4.0)*R*k_t;
  const double t2 = (3.0/4.0)*R*k_n;
  const double t3 = (1.0/8.0)*R*chi*k_t;
  const double t4 = (7.0/8.0)*R*chi*k_n;
  const double t5 = (-(1.0/4.0)*R*k_t);
  const double t6 = (1.0/4.0)*R*k_n;
  const double t7 = (-(1.0/8.0)*R*chi*k_t);
  const double t8 = (1.0/8.0)*R*chi*k_n;
  const double t9 = (t7 + t8);
  const double t10 = (1.0/2.0)*R*k_n;
  const double t11 = (1.0/2.0)*R*k_t;
  const double t12 = (t7 + t10 + t11 + t8);
  const double t13 = (1.0/4.0)*R*chi*k_n;
  const double t14 = (1.0/4.0)*R*chi*k_t;
  const double t15 = (t5 + t13 + t14 + t6);
  const double t16 = (-(1.0/2.0)*R*k_t);
  const double t17 = (t16 + t7 + t10 + t8);
  const double t18 = (-(1.0/4.0)*R*chi*k_t);
  const double t19 = (t18 + t5 + t13 + t6);
  const double t20 = (t5 + t6);
  const double t21 = (-(1.0/4.0)*R*k_n);
  const double t22 = (t21 + t1);
  const double t23 = (-(1.0/8.0)*R*chi*k_n);
  const double t24 = (t23 + t3);
  const double t25 = (R*R);
  const double t26 = (1.0/2.0)*t25*k_t;
  const double t27 = (1.0/4.0)*t25*chi*k_t;
  const double t28 = (t26 + t27);
  const double t29 = (-(1.0/2.0)*t25*k_t);
  const double t30 = (t29 + t27);
  const double t31 = (-(1.0/4.0)*t25*chi*k_t);
  const double t32 = (-(1.0/2.0)*R*chi*k_t);
  const double t33 = (3.0/4.0)*R*k_t;
  const double t34 = (7.0/8.0)*R*chi*k_t;
  const double t35 = (t16 + t23 + t10 + t3);
  const double t36 = (t18 + t21 + t13 + t1);
  const double t37 = (-t25*chi*k_t);
  const double t38 = (t37 + (3.0/2.0)*t25*k_t);
  const double t39 = (t29 + (3.0/4.0)*t25*chi*k_t);
  const double t40 = (1.0/2.0)*R*chi*k_t;
  const double t41 = (t23 + t10 + t11 + t3);
  const double t42 = (t21 + t13 + t14 + t1);
  const double t43 = (t37 - (3.0/2.0)*t25*k_t);
  const double t44 = (t29 - (3.0/4.0)*t25*chi*k_t);
  const double t45 = (t29 + t31);
  const double t46 = (-(1.0/2.0)*R*chi*k_n);
  const double t47 = (t31 + t26);
  const double t48 = (3.0/2.0)*t25*eta_r*k_n;
  const double t49 = (1.0/2.0)*t25*eta_r*k_n;
  const double t50 = (3.0/4.0)*t25*chi*eta_r*k_n;
  const double t51 = (1.0/4.0)*t25*chi*eta_r*k_n;
  const double t52 = (t49 + t51);
  const double t53 = (-(1.0/2.0)*t25*eta_r*k_n);
  const double t54 = (t53 + t51);
  const double t55 = (-(1.0/4.0)*t25*chi*eta_r*k_n);
  const double t56 = (R*R*R);
  const double t57 = (1.0/2.0)*t56*chi*k_t;
  const double t58 = t56*k_t;
  const double t59 = t56*chi*k_t;
  const double t60 = (-(1.0/2.0)*t56*chi*k_t);
  const double t61 = (1.0/2.0)*f_initial;
  const double t62 = (1.0/4.0)*chi*f_initial;
  const double t63 = (1.0/2.0)*chi*f_initial;
  const double t64 = (-(1.0/4.0)*chi*f_initial);
  const double t65 = (1.0/2.0)*R*chi*eta_r*f_initial;
  const double t66 = R*eta_r*f_initial;
  // outputs
  D[0] = (t0 + t1 + t2)*B[0] + (t3 + t4 + R*k_n)*B[2] + (t5 + t0 + t6)*B[4] + t9*B[6];
  D[1] = t12*B[8] + t15*B[10] + t9*B[12];
  D[2] = t17*B[8] + t19*B[10] + t9*B[12];
  D[3] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[4] = t26*B[7] + t28*B[9] + t27*B[11];
  D[5] = t26*B[1] + t30*B[3] + t31*B[5];
  D[6] = t12*B[8] + t15*B[10] + t9*B[12];
  D[7] = (t32 + t6 + t33)*B[0] + ((-R*k_t) + t8 + t34)*B[2] + (t32 + t21 + t1)*B[4] + t24*B[6];
  D[8] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[9] = t35*B[8] + t36*B[10] + t24*B[12];
  D[10] = t26*B[1] + t30*B[3] + t31*B[5];
  D[11] = t38*B[7] + t39*B[9] + t31*B[11];
  D[12] = t17*B[8] + t19*B[10] + t9*B[12];
  D[13] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[14] = (t40 + t6 + t33)*B[0] + (t8 + t34 + R*k_t)*B[2] + (t21 + t40 + t1)*B[4] + t24*B[6];
  D[15] = t41*B[8] + t42*B[10] + t24*B[12];
  D[16] = t43*B[1] + t44*B[3] + t31*B[5];
  D[17] = t29*B[7] + t45*B[9] + t31*B[11];
  D[18] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[19] = t35*B[8] + t36*B[10] + t24*B[12];
  D[20] = t41*B[8] + t42*B[10] + t24*B[12];
  D[21] = (t46 + t1 + t2)*B[0] + ((-R*k_n) + t3 + t4)*B[2] + (t46 + t5 + t6)*B[4] + t9*B[6];
  D[22] = t29*B[7] + t45*B[9] + t31*B[11];
  D[23] = t29*B[1] + t47*B[3] + t27*B[5];
  D[24] = (t48 + t25*chi*eta_r*k_n)*B[1] + t26*B[7] + (t49 + t50)*B[3] + t28*B[9] + t51*B[5] + t27*B[11];
  D[25] = t26*B[1] + t49*B[7] + t30*B[3] + t52*B[9] + t31*B[5] + t51*B[11];
  D[26] = t43*B[1] + t49*B[7] + t44*B[3] + t52*B[9] + t31*B[5] + t51*B[11];
  D[27] = t49*B[1] + t29*B[7] + t54*B[3] + t45*B[9] + t55*B[5] + t31*B[11];
  D[28] = (t57 + t58)*B[0] + (t59 + t58)*B[2] + t57*B[4];
  D[29] = t58*B[8] + t57*B[10];
  D[30] = t26*B[1] + t49*B[7] + t30*B[3] + t52*B[9] + t31*B[5] + t51*B[11];
  D[31] = t49*B[1] + t38*B[7] + t54*B[3] + t39*B[9] + t55*B[5] + t31*B[11];
  D[32] = t49*B[1] + t29*B[7] + t54*B[3] + t45*B[9] + t55*B[5] + t31*B[11];
  D[33] = t29*B[1] + ((-t25*chi*eta_r*k_n) + t48)*B[7] + t47*B[3] + (t53 + t50)*B[9] + t27*B[5] + t55*B[11];
  D[34] = t58*B[8] + t57*B[10];
  D[35] = (t60 + t58)*B[0] + ((-t56*k_t) + t59)*B[2] + t60*B[4];
  s[0] = (t61 + t62)*B[0] + (t63 + t61)*B[2] + t62*B[4] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3] + k1*D[4] + k2*D[5];
  s[1] = t61*B[8] + t62*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9] + k1*D[10] + k2*D[11];
  s[2] = t61*B[8] + t62*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15] + k1*D[16] + k2*D[17];
  s[3] = (t64 + t61)*B[0] + ((-(1.0/2.0)*f_initial) + t63)*B[2] + t64*B[4] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21] + k1*D[22] + k2*D[23];
  s[4] = (t65 + t66)*B[1] + t65*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27] + k1*D[28] + k2*D[29];
  s[5] = ((-(1.0/2.0)*R*chi*eta_r*f_initial) + t66)*B[7] + t65*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33] + k1*D[34] + k2*D[35];
}

// Mode stick_roll_minus: region_stick_roll_minus computed in T, from B in T (ds_dq may be null).
template <class T>
inline void compensated_region_stick_roll_minus(const ContactParams& p, const double* q, const T* B, T* s, T* ds_dq) {
  // inputs
  const T e11 = q[0];
  const T e12 = q[1];
  const T e21 = q[2];
  const T e22 = q[3];
  const T k1 = q[4];
  const T k2 = q[5];
  const T R = p.R;
  const T k_n = p.k_n;
  const T k_t = p.k_t;
  const T chi = p.chi;
  const T f_initial = p.f_initial;
  const T eta_r = p.eta_r;
  T D_local[36];
  T* const D = ds_dq ? ds_dq : D_local;  // D[6i+j] = ∂s[i]/∂q_j
  // intermediate terms
  const T t0 = (1.0/2.0)*R*chi*k_n;
  const T t1 = (1.0/4.0)*R*k_t;
  const T t2 = (3.0/4.0)*R*k_n;
  const T t3 = (1.0/8.0)*R*chi*k_t;
  const T t4 = (7.0/8.0)*R*chi*k_n;
  const T t5 = (-(1.0/4.0)*R*k_t);
  const T t6 = (1.0/4.0)*R*k_n;
  const T t7 = (-(1.0/8.0)*R*chi*k_t);
  const T t8 = (1.0/8.0)*R*chi*k_n;
  const T t9 = (t7 + t8);
  const T t10 = (1.0/2.0)*R*k_n;
  const T t11 = (1.0/2.0)*R*k_t;
  const T t12 = (t7 + t10 + t11 + t8);
  const T t13 = (1.0/4.0)*R*chi*k_n;
  const T t14 = (1.0/4.0)*R*chi*k_t;
  const T t15 = (t5 + t13 + t14 + t6);
  const T t16 = (-(1.0/2.0)*R*k_t);
  const T t17 = (t16 + t7 + t10 + t8);
  const T t18 = (-(1.0/4.0)*R*chi*k_t);
  const T t19 = (t18 + t5 + t13 + t6);
  const T t20 = (t5 + t6);
  const T t21 = (-(1.0/4.0)*R*k_n);
  const T t22 = (t21 + t1);
  const T t23 = (-(1.0/8.0)*R*chi*k_n);
  const T t24 = (t23 + t3);
  const T t25 = (R*R);
  const T t26 = (1.0/2.0)*t25*k_t;
  const T t27 = (1.0/4.0)*t25*chi*k_t;
  const T t28 = (t26 + t27);
  const T t29 = (-(1.0/2.0)*t25*k_t);
  const T t30 = (t29 + t27);
  const T t31 = (-(1.0/4.0)*t25*chi*k_t);
  const T t32 = (-(1.0/2.0)*R*chi*k_t);
  const T t33 = (3.0/4.0)*R*k_t;
  const T t34 = (7.0/8.0)*R*chi*k_t;
  const T t35 = (t16 + t23 + t10 + t3);
  const T t36 = (t18 + t21 + t13 + t1);
  const T t37 = (-t25*chi*k_t);
  const T t38 = (t37 + (3.0/2.0)*t25*k_t);
  const T t39 = (t29 + (3.0/4.0)*t25*chi*k_t);
  const T t40 = (1.0/2.0)*R*chi*k_t;
  const T t41 = (t23 + t10 + t11 + t3);
  const T t42 = (t21 + t13 + t14 + t1);
  const T t43 = (t37 - (3.0/2.0)*t25*k_t);
  const T t44 = (t29 - (3.0/4.0)*t25*chi*k_t);
  const T t45 = (t29 + t31);
  const T t46 = (-(1.0/2.0)*R*chi*k_n);
  const T t47 = (t31 + t26);
  const T t48 = (3.0/2.0)*t25*eta_r*k_n;
  const T t49 = (1.0/2.0)*t25*eta_r*k_n;
  const T t50 = (3.0/4.0)*t25*chi*eta_r*k_n;
  const T t51 = (1.0/4.0)*t25*chi*eta_r*k_n;
  const T t52 = (t49 + t51);
  const T t53 = (-(1.0/2.0)*t25*eta_r*k_n);
  const T t54 = (t53 + t51);
  const T t55 = (-(1.0/4.0)*t25*chi*eta_r*k_n);
  const T t56 = (R*R*R);
  const T t57 = (1.0/2.0)*t56*chi*k_t;
  const T t58 = t56*k_t;
  const T t59 = t56*chi*k_t;
  const T t60 = (-(1.0/2.0)*t56*chi*k_t);
  const T t61 = (1.0/2.0)*f_initial;
  const T t62 = (1.0/4.0)*chi*f_initial;
  const T t63 = (1.0/2.0)*chi*f_initial;
  const T t64 = (-(1.0/4.0)*chi*f_initial);
  const T t65 = (1.0/2.0)*R*chi*eta_r*f_initial;
  const T t66 = R*eta_r*f_initial;
  // outputs
  D[0] = (t0 + t1 + t2)*B[0] + (t3 + t4 + R*k_n)*B[2] + (t5 + t0 + t6)*B[4] + t9*B[6];
  D[1] = t12*B[8] + t15*B[10] + t9*B[12];
  D[2] = t17*B[8] + t19*B[10] + t9*B[12];
  D[3] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[4] = t26*B[7] + t28*B[9] + t27*B[11];
  D[5] = t26*B[1] + t30*B[3] + t31*B[5];
  D[6] = t12*B[8] + t15*B[10] + t9*B[12];
  D[7] = (t32 + t6 + t33)*B[0] + ((-R*k_t) + t8 + t34)*B[2] + (t32 + t21 + t1)*B[4] + t24*B[6];
  D[8] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[9] = t35*B[8] + t36*B[10] + t24*B[12];
  D[10] = t26*B[1] + t30*B[3] + t31*B[5];
  D[11] = t38*B[7] + t39*B[9] + t31*B[11];
  D[12] = t17*B[8] + t19*B[10] + t9*B[12];
  D[13] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[14] = (t40 + t6 + t33)*B[0] + (t8 + t34 + R*k_t)*B[2] + (t21 + t40 + t1)*B[4] + t24*B[6];
  D[15] = t41*B[8] + t42*B[10] + t24*B[12];
  D[16] = t43*B[1] + t44*B[3] + t31*B[5];
  D[17] = t29*B[7] + t45*B[9] + t31*B[11];
  D[18] = t20*B[0] + t9*B[2] + t22*B[4] + t24*B[6];
  D[19] = t35*B[8] + t36*B[10] + t24*B[12];
  D[20] = t41*B[8] + t42*B[10] + t24*B[12];
  D[21] = (t46 + t1 + t2)*B[0] + ((-R*k_n) + t3 + t4)*B[2] + (t46 + t5 + t6)*B[4] + t9*B[6];
  D[22] = t29*B[7] + t45*B[9] + t31*B[11];
  D[23] = t29*B[1] + t47*B[3] + t27*B[5];
  D[24] = (t48 + t25*chi*eta_r*k_n)*B[1] + t26*B[7] + (t49 + t50)*B[3] + t28*B[9] + t51*B[5] + t27*B[11];
  D[25] = t26*B[1] + t49*B[7] + t30*B[3] + t52*B[9] + t31*B[5] + t51*B[11];
  D[26] = t43*B[1] + t49*B[7] + t44*B[3] + t52*B[9] + t31*B[5] + t51*B[11];
  D[27] = t49*B[1] + t29*B[7] + t54*B[3] + t45*B[9] + t55*B[5] + t31*B[11];
  D[28] = (t57 + t58)*B[0] + (t59 + t58)*B[2] + t57*B[4];
  D[29] = t58*B[8] + t57*B[10];
  D[30] = t26*B[1] + t49*B[7] + t30*B[3] + t52*B[9] + t31*B[5] + t51*B[11];
  D[31] = t49*B[1] + t38*B[7] + t54*B[3] + t39*B[9] + t55*B[5] + t31*B[11];
  D[32] = t49*B[1] + t29*B[7] + t54*B[3] + t45*B[9] + t55*B[5] + t31*B[11];
  D[33] = t29*B[1] + ((-t25*chi*eta_r*k_n) + t48)*B[7] + t47*B[3] + (t53 + t50)*B[9] + t27*B[5] + t55*B[11];
  D[34] = t58*B[8] + t57*B[10];
  D[35] = (t60 + t58)*B[0] + ((-t56*k_t) + t59)*B[2] + t60*B[4];
  s[0] = (t61 + t62)*B[0] + (t63 + t61)*B[2] + t62*B[4] + e11*D[0] + e12*D[1] + e21*D[2] + e22*D[3] + k1*D[4] + k2*D[5];
  s[1] = t61*B[8] + t62*B[10] + e11*D[6] + e12*D[7] + e21*D[8] + e22*D[9] + k1*D[10] + k2*D[11];
  s[2] = t61*B[8] + t62*B[10] + e11*D[12] + e12*D[13] + e21*D[14] + e22*D[15] + k1*D[16] + k2*D[17];
  s[3] = (t64 + t61)*B[0] + ((-(1.0/2.0)*f_initial) + t63)*B[2] + t64*B[4] + e11*D[18] + e12*D[19] + e21*D[20] + e22*D[21] + k1*D[22] + k2*D[23];
  s[4] = (t65 + t66)*B[1] + t65*B[3] + e11*D[24] + e12*D[25] + e21*D[26] + e22*D[27] + k1*D[28] + k2*D[29];
  s[5] = ((-(1.0/2.0)*R*chi*eta_r*f_initial) + t66)*B[7] + t65*B[9] + e11*D[30] + e12*D[31] + e21*D[32] + e22*D[33] + k1*D[34] + k2*D[35];
}

// Mode stick_roll_minus: the contact at one direction, out = (Δu_n, Δu_t, Δω, f_n, f_t, M).
inline void contact_stick_roll_minus(const ContactParams& p, const double* q, double theta, double* out) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  out[0] = (2.0*R*t0*e11 + 2.0*R*t1*e22 + 2.0*R*c*e12*s + 2.0*R*c*e21*s);
  out[1] = ((-2.0*R*t1*e12) - 2.0*R*c*e11*s - 2.0*t2*c*k1 - 2.0*t2*k2*s + 2.0*R*t0*e21 + 2.0*R*c*e22*s);
  out[2] = (2.0*R*c*k1 + 2.0*R*k2*s);
  out[3] = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  out[4] = ((-2.0*R*t1*e12*k_t) - 2.0*R*c*e11*k_t*s - 2.0*t2*c*k1*k_t - 2.0*t2*k2*k_t*s + 2.0*R*t0*e21*k_t + 2.0*R*c*e22*k_t*s);
  out[5] = (2.0*t2*t0*e11*eta_r*k_n + 2.0*t2*t1*e22*eta_r*k_n + 2.0*t2*c*e12*eta_r*k_n*s + 2.0*t2*c*e21*eta_r*k_n*s + R*eta_r*f_initial);
}

// Mode stick_roll_minus: the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)
// without the prefactor (Leibniz boundary terms, pointwise quadrature).
inline void integrand_stick_roll_minus(const ContactParams& p, const double* q, double c, double s, double* w) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_n = p.k_n;
  const double k_t = p.k_t;
  const double chi = p.chi;
  const double f_initial = p.f_initial;
  const double eta_r = p.eta_r;
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  const double f_n = (2.0*R*t0*e11*k_n + 2.0*R*t1*e22*k_n + 2.0*R*c*e12*k_n*s + 2.0*R*c*e21*k_n*s + f_initial);
  const double f_t = ((-2.0*R*t1*e12*k_t) - 2.0*R*c*e11*k_t*s - 2.0*t2*c*k1*k_t - 2.0*t2*k2*k_t*s + 2.0*R*t0*e21*k_t + 2.0*R*c*e22*k_t*s);
  const double M = (2.0*t2*t0*e11*eta_r*k_n + 2.0*t2*t1*e22*eta_r*k_n + 2.0*t2*c*e12*eta_r*k_n*s + 2.0*t2*c*e21*eta_r*k_n*s + R*eta_r*f_initial);
  // (2.1)–(2.2) from the contact's f_n, f_t, M
  // intermediate terms (derivatives)
  const double t3 = (c*c*c);
  const double t4 = (c*c*c*c);
  const double t5 = (s*s*s);
  const double t6 = (-t0*t1*chi*f_t);
  const double t7 = (-t5*c*chi*f_n);
  const double t8 = t3*chi*f_n*s;
  const double t9 = (s*s*s*s);
  const double t10 = c*f_n*s;
  // outputs (derivatives)
  w[0] = ((-t0*t1*chi*f_n) - t3*chi*f_t*s - c*f_t*s + t0*f_n + t4*chi*f_n + t5*c*chi*f_t);
  w[1] = (t6 - t1*f_t + t7 + t8 + t9*chi*f_t + t10);
  w[2] = (t6 + t7 + t0*f_t + t8 + t4*chi*f_t + t10);
  w[3] = ((-t5*c*chi*f_t) - t9*chi*f_n + t0*t1*chi*f_n + t3*chi*f_t*s + t1*f_n + c*f_t*s);
  w[4] = ((-M*t1*c*chi) - R*t3*f_t - R*(c*c*c*c*c)*chi*f_t - R*t1*c*f_t + M*t3*chi + M*c + R*t9*c*chi*f_t);
  w[5] = ((-M*t5*chi) - R*t0*f_t*s - R*t4*chi*f_t*s - R*t5*f_t + M*t0*chi*s + M*s + R*(s*s*s*s*s)*chi*f_t);
}

}  // namespace gt::generated::rolling_limit::full
