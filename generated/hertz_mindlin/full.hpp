// ------------------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.
// Generator: gt_generator (generator/main.cpp), from the contact laws in generator/laws.cpp.
// Regenerate: cmake --build --preset release --target regenerate
// Law "hertz_mindlin": quadrature path (integrands contain delta^(3/2), delta^(1/2), so the region integrals have no closed form): pointwise integrands, their q-derivatives and the boundary functions.
// Law: Hertz normal force, Mindlin tangential stiffness (secant), Coulomb friction (LAWS.md 2)
// ------------------------------------------------------------------------------------
#pragma once
#include <cmath>

#include "gt/contact_params.hpp"

namespace gt::generated::hertz_mindlin::full {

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
  const double mu = p.mu;
  const double E_star = p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p));
  const double G_star = p.E_p / (4.0 * (2.0 - p.nu_p) * (1.0 + p.nu_p));
  const double delta0 = std::cbrt(std::pow(std::abs(p.f_initial) / ((4.0 / 3.0) * (p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p))) * std::sqrt(0.5 * p.R)), 2.0));
  // intermediate terms
  const double t0 = R*e11;
  const double t1 = (-6.0*G_star*R*e12);
  const double t2 = 6.0*G_star*R*e21;
  const double t3 = E_star*R*e11*mu;
  const double t4 = E_star*R*e22*mu;
  const double t5 = (R*R);
  const double t6 = (-12.0*G_star*t5*k1);
  const double t7 = (-12.0*G_star*t5*k2);
  const double t8 = (-E_star*R*e22*mu);
  const double t9 = 6.0*G_star*R*e12;
  const double t10 = (-6.0*G_star*R*e11);
  const double t11 = 6.0*G_star*R*e22;
  const double t12 = (-E_star*R*e11*mu);
  // outputs
  h[0] = ((-delta0) + t0 + R*e22);
  h[1] = 0.0;
  h[2] = 0.0;
  h[3] = ((-R*e22) + t0);
  h[4] = (R*e12 + R*e21);
  h[5] = ((-E_star*delta0*mu) + t1 + t2 + t3 + t4);
  h[6] = t6;
  h[7] = t7;
  h[8] = (t8 + t9 + t2 + t3);
  h[9] = (t10 + t11 + E_star*R*e12*mu + E_star*R*e21*mu);
  h[10] = (t12 + t8 + t1 + t2 + E_star*delta0*mu);
  h[11] = t6;
  h[12] = t7;
  h[13] = (t12 + t9 + t2 + t4);
  h[14] = ((-E_star*R*e12*mu) - E_star*R*e21*mu + t10 + t11);
  if (!dh_dq) return;  // values only
  // intermediate terms (derivatives)
  const double t13 = E_star*R*mu;
  const double t14 = (-6.0*G_star*R);
  const double t15 = 6.0*G_star*R;
  const double t16 = (-12.0*G_star*t5);
  const double t17 = (-E_star*R*mu);
  // outputs (derivatives)
  dh_dq[0] = R;
  dh_dq[1] = 0.0;
  dh_dq[2] = 0.0;
  dh_dq[3] = R;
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
  dh_dq[18] = R;
  dh_dq[19] = 0.0;
  dh_dq[20] = 0.0;
  dh_dq[21] = (-R);
  dh_dq[22] = 0.0;
  dh_dq[23] = 0.0;
  dh_dq[24] = 0.0;
  dh_dq[25] = R;
  dh_dq[26] = R;
  dh_dq[27] = 0.0;
  dh_dq[28] = 0.0;
  dh_dq[29] = 0.0;
  dh_dq[30] = t13;
  dh_dq[31] = t14;
  dh_dq[32] = t15;
  dh_dq[33] = t13;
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
  dh_dq[48] = t13;
  dh_dq[49] = t15;
  dh_dq[50] = t15;
  dh_dq[51] = t17;
  dh_dq[52] = 0.0;
  dh_dq[53] = 0.0;
  dh_dq[54] = t14;
  dh_dq[55] = t13;
  dh_dq[56] = t13;
  dh_dq[57] = t15;
  dh_dq[58] = 0.0;
  dh_dq[59] = 0.0;
  dh_dq[60] = t17;
  dh_dq[61] = t14;
  dh_dq[62] = t15;
  dh_dq[63] = t17;
  dh_dq[64] = 0.0;
  dh_dq[65] = 0.0;
  dh_dq[66] = 0.0;
  dh_dq[67] = 0.0;
  dh_dq[68] = 0.0;
  dh_dq[69] = 0.0;
  dh_dq[70] = t16;
  dh_dq[71] = 0.0;
  dh_dq[72] = 0.0;
  dh_dq[73] = 0.0;
  dh_dq[74] = 0.0;
  dh_dq[75] = 0.0;
  dh_dq[76] = 0.0;
  dh_dq[77] = t16;
  dh_dq[78] = t17;
  dh_dq[79] = t15;
  dh_dq[80] = t15;
  dh_dq[81] = t13;
  dh_dq[82] = 0.0;
  dh_dq[83] = 0.0;
  dh_dq[84] = t14;
  dh_dq[85] = t17;
  dh_dq[86] = t17;
  dh_dq[87] = t15;
  dh_dq[88] = 0.0;
  dh_dq[89] = 0.0;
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
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double E_star = p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p));
  const double sqrt_R_star = std::sqrt(0.5 * p.R);
  const double delta0 = std::cbrt(std::pow(std::abs(p.f_initial) / ((4.0 / 3.0) * (p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p))) * std::sqrt(0.5 * p.R)), 2.0));
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // outputs
  const double delta = ((-2.0*R*(c*c)*e11) - 2.0*R*(s*s)*e22 - 2.0*R*c*e12*s - 2.0*R*c*e21*s + delta0);
  const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  const double t3 = (rd*rd*rd);
  // outputs
  out[0] = (2.0*R*t0*e11 + 2.0*R*t1*e22 + 2.0*R*c*e12*s + 2.0*R*c*e21*s);
  out[1] = ((-2.0*R*t1*e12) - 2.0*R*c*e11*s - 2.0*t2*c*k1 - 2.0*t2*k2*s + 2.0*R*t0*e21 + 2.0*R*c*e22*s);
  out[2] = (2.0*R*c*k1 + 2.0*R*k2*s);
  out[3] = (-(4.0/3.0)*E_star*t3*sqrt_R_star);
  out[4] = (4.0/3.0)*E_star*t3*mu*sqrt_R_star;
  out[5] = (2.0*R*c*k1*k_s + 2.0*R*k2*k_s*s);
}

// Mode slide_plus: the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)
// without the prefactor (Leibniz boundary terms).
inline void integrand_slide_plus(const ContactParams& p, const double* q, double c, double s, double* w) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double chi = p.chi;
  const double E_star = p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p));
  const double sqrt_R_star = std::sqrt(0.5 * p.R);
  const double delta0 = std::cbrt(std::pow(std::abs(p.f_initial) / ((4.0 / 3.0) * (p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p))) * std::sqrt(0.5 * p.R)), 2.0));
  // outputs
  const double delta = ((-2.0*R*(c*c)*e11) - 2.0*R*(s*s)*e22 - 2.0*R*c*e12*s - 2.0*R*c*e21*s + delta0);
  const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)
  // intermediate terms
  const double t0 = (rd*rd*rd);
  // outputs
  const double f_n = (-(4.0/3.0)*E_star*t0*sqrt_R_star);
  const double f_t = (4.0/3.0)*E_star*t0*mu*sqrt_R_star;
  const double M = (2.0*R*c*k1*k_s + 2.0*R*k2*k_s*s);
  // (2.1)–(2.2) from the contact's f_n, f_t, M
  // intermediate terms (derivatives)
  const double t1 = (c*c);
  const double t2 = (s*s);
  const double t3 = (c*c*c);
  const double t4 = (c*c*c*c);
  const double t5 = (s*s*s);
  const double t6 = (-t1*t2*chi*f_t);
  const double t7 = (-t5*c*chi*f_n);
  const double t8 = t3*chi*f_n*s;
  const double t9 = (s*s*s*s);
  const double t10 = c*f_n*s;
  // outputs (derivatives)
  w[0] = ((-t1*t2*chi*f_n) - t3*chi*f_t*s - c*f_t*s + t1*f_n + t4*chi*f_n + t5*c*chi*f_t);
  w[1] = (t6 - t2*f_t + t7 + t8 + t9*chi*f_t + t10);
  w[2] = (t6 + t7 + t1*f_t + t8 + t4*chi*f_t + t10);
  w[3] = ((-t5*c*chi*f_t) - t9*chi*f_n + t1*t2*chi*f_n + t3*chi*f_t*s + t2*f_n + c*f_t*s);
  w[4] = ((-M*t2*c*chi) - R*t3*f_t - R*(c*c*c*c*c)*chi*f_t - R*t2*c*f_t + M*t3*chi + M*c + R*t9*c*chi*f_t);
  w[5] = ((-M*t5*chi) - R*t1*f_t*s - R*t4*chi*f_t*s - R*t5*f_t + M*t1*chi*s + M*s + R*(s*s*s*s*s)*chi*f_t);
}

// Mode slide_plus: acc[i] += Σ_k wt[k] w_i(θ_k) and dacc[6i+j] += Σ_k wt[k] ∂w_i/∂q_j(θ_k) over the
// n directions (c, s) = (cos_t[k], sin_t[k]) (the runtime's nodes and weights of a region in this
// mode), w_i as integrand_slide_plus. dacc may be null: then only acc is computed.
inline void quadrature_slide_plus(const ContactParams& p, const double* q, int n, const double* cos_t, const double* sin_t,
                const double* wt, double* acc, double* dacc) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double chi = p.chi;
  const double E_star = p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p));
  const double sqrt_R_star = std::sqrt(0.5 * p.R);
  const double delta0 = std::cbrt(std::pow(std::abs(p.f_initial) / ((4.0 / 3.0) * (p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p))) * std::sqrt(0.5 * p.R)), 2.0));
  double v[6];
  if (!dacc) {
    for (int k = 0; k < n; ++k) {
      const double c = cos_t[k];
      const double s = sin_t[k];
      // outputs
      const double delta = ((-2.0*R*(c*c)*e11) - 2.0*R*(s*s)*e22 - 2.0*R*c*e12*s - 2.0*R*c*e21*s + delta0);
      const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)
      // intermediate terms
      const double ta0 = (rd*rd*rd);
      // outputs
      const double f_n = (-(4.0/3.0)*E_star*ta0*sqrt_R_star);
      const double f_t = (4.0/3.0)*E_star*ta0*mu*sqrt_R_star;
      const double M = (2.0*R*c*k1*k_s + 2.0*R*k2*k_s*s);
      const double phi = (1.0 - (s*s)*chi + (c*c)*chi);
      // outputs
      const double F1 = ((-f_t*s) + c*f_n);
      const double F2 = (c*f_t + f_n*s);
      const double g = ((-R*f_t) + M);
      const double cphi = c*phi;
      const double sphi = phi*s;
      // outputs
      v[0] = F1*cphi;
      v[1] = F1*sphi;
      v[2] = F2*cphi;
      v[3] = F2*sphi;
      v[4] = cphi*g;
      v[5] = g*sphi;
      for (int i = 0; i < 6; ++i) acc[i] += wt[k] * v[i];
    }
    return;
  }
  double dv[36];
  for (int k = 0; k < n; ++k) {
    const double c = cos_t[k];
    const double s = sin_t[k];
    // outputs
    const double delta = ((-2.0*R*(c*c)*e11) - 2.0*R*(s*s)*e22 - 2.0*R*c*e12*s - 2.0*R*c*e21*s + delta0);
    const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)
    const double ird = rd > 0.0 ? 1.0 / rd : 0.0;  // δ = 0 to rounding: its terms carry Δu_t → 0
    // intermediate terms
    const double ta0 = (rd*rd*rd);
    const double ta1 = (s*s);
    const double ta2 = (c*c);
    const double ta3 = (rd*rd);
    const double ta4 = 4.0*E_star*R*ta3*c*ird*s*sqrt_R_star;
    const double ta5 = (-4.0*E_star*R*ta3*c*ird*mu*s*sqrt_R_star);
    // outputs
    const double f_n = (-(4.0/3.0)*E_star*ta0*sqrt_R_star);
    const double f_t = (4.0/3.0)*E_star*ta0*mu*sqrt_R_star;
    const double M = (2.0*R*c*k1*k_s + 2.0*R*k2*k_s*s);
    const double phi = (1.0 - ta1*chi + ta2*chi);
    const double df_n0 = 4.0*E_star*R*ta2*ta3*ird*sqrt_R_star;
    const double df_t0 = (-4.0*E_star*R*ta2*ta3*ird*mu*sqrt_R_star);
    const double dM0 = 0.0;
    const double df_n1 = ta4;
    const double df_t1 = ta5;
    const double dM1 = 0.0;
    const double df_n2 = ta4;
    const double df_t2 = ta5;
    const double dM2 = 0.0;
    const double df_n3 = 4.0*E_star*R*ta3*ta1*ird*sqrt_R_star;
    const double df_t3 = (-4.0*E_star*R*ta3*ta1*ird*mu*sqrt_R_star);
    const double dM3 = 0.0;
    const double df_n4 = 0.0;
    const double df_t4 = 0.0;
    const double dM4 = 2.0*R*c*k_s;
    const double df_n5 = 0.0;
    const double df_t5 = 0.0;
    const double dM5 = 2.0*R*k_s*s;
    // outputs
    const double F1 = ((-f_t*s) + c*f_n);
    const double F2 = (c*f_t + f_n*s);
    const double g = ((-R*f_t) + M);
    const double cphi = c*phi;
    const double sphi = phi*s;
    const double dF1_0 = ((-df_t0*s) + c*df_n0);
    const double dF2_0 = (c*df_t0 + df_n0*s);
    const double dg0 = ((-R*df_t0) + dM0);
    const double dF1_1 = ((-df_t1*s) + c*df_n1);
    const double dF2_1 = (c*df_t1 + df_n1*s);
    const double dg1 = ((-R*df_t1) + dM1);
    const double dF1_2 = ((-df_t2*s) + c*df_n2);
    const double dF2_2 = (c*df_t2 + df_n2*s);
    const double dg2 = ((-R*df_t2) + dM2);
    const double dF1_3 = ((-df_t3*s) + c*df_n3);
    const double dF2_3 = (c*df_t3 + df_n3*s);
    const double dg3 = ((-R*df_t3) + dM3);
    const double dF1_4 = ((-df_t4*s) + c*df_n4);
    const double dF2_4 = (c*df_t4 + df_n4*s);
    const double dg4 = ((-R*df_t4) + dM4);
    const double dF1_5 = ((-df_t5*s) + c*df_n5);
    const double dF2_5 = (c*df_t5 + df_n5*s);
    const double dg5 = ((-R*df_t5) + dM5);
    // outputs
    v[0] = F1*cphi;
    v[1] = F1*sphi;
    v[2] = F2*cphi;
    v[3] = F2*sphi;
    v[4] = cphi*g;
    v[5] = g*sphi;
    dv[0] = cphi*dF1_0;
    dv[1] = cphi*dF1_1;
    dv[2] = cphi*dF1_2;
    dv[3] = cphi*dF1_3;
    dv[4] = cphi*dF1_4;
    dv[5] = cphi*dF1_5;
    dv[6] = dF1_0*sphi;
    dv[7] = dF1_1*sphi;
    dv[8] = dF1_2*sphi;
    dv[9] = dF1_3*sphi;
    dv[10] = dF1_4*sphi;
    dv[11] = dF1_5*sphi;
    dv[12] = cphi*dF2_0;
    dv[13] = cphi*dF2_1;
    dv[14] = cphi*dF2_2;
    dv[15] = cphi*dF2_3;
    dv[16] = cphi*dF2_4;
    dv[17] = cphi*dF2_5;
    dv[18] = dF2_0*sphi;
    dv[19] = dF2_1*sphi;
    dv[20] = dF2_2*sphi;
    dv[21] = dF2_3*sphi;
    dv[22] = dF2_4*sphi;
    dv[23] = dF2_5*sphi;
    dv[24] = cphi*dg0;
    dv[25] = cphi*dg1;
    dv[26] = cphi*dg2;
    dv[27] = cphi*dg3;
    dv[28] = cphi*dg4;
    dv[29] = cphi*dg5;
    dv[30] = dg0*sphi;
    dv[31] = dg1*sphi;
    dv[32] = dg2*sphi;
    dv[33] = dg3*sphi;
    dv[34] = dg4*sphi;
    dv[35] = dg5*sphi;
    for (int i = 0; i < 6; ++i) acc[i] += wt[k] * v[i];
    for (int i = 0; i < 36; ++i) dacc[i] += wt[k] * dv[i];
  }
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
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double E_star = p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p));
  const double sqrt_R_star = std::sqrt(0.5 * p.R);
  const double delta0 = std::cbrt(std::pow(std::abs(p.f_initial) / ((4.0 / 3.0) * (p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p))) * std::sqrt(0.5 * p.R)), 2.0));
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // outputs
  const double delta = ((-2.0*R*(c*c)*e11) - 2.0*R*(s*s)*e22 - 2.0*R*c*e12*s - 2.0*R*c*e21*s + delta0);
  const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  const double t3 = (rd*rd*rd);
  // outputs
  out[0] = (2.0*R*t0*e11 + 2.0*R*t1*e22 + 2.0*R*c*e12*s + 2.0*R*c*e21*s);
  out[1] = ((-2.0*R*t1*e12) - 2.0*R*c*e11*s - 2.0*t2*c*k1 - 2.0*t2*k2*s + 2.0*R*t0*e21 + 2.0*R*c*e22*s);
  out[2] = (2.0*R*c*k1 + 2.0*R*k2*s);
  out[3] = (-(4.0/3.0)*E_star*t3*sqrt_R_star);
  out[4] = (-(4.0/3.0)*E_star*t3*mu*sqrt_R_star);
  out[5] = (2.0*R*c*k1*k_s + 2.0*R*k2*k_s*s);
}

// Mode slide_minus: the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)
// without the prefactor (Leibniz boundary terms).
inline void integrand_slide_minus(const ContactParams& p, const double* q, double c, double s, double* w) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double chi = p.chi;
  const double E_star = p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p));
  const double sqrt_R_star = std::sqrt(0.5 * p.R);
  const double delta0 = std::cbrt(std::pow(std::abs(p.f_initial) / ((4.0 / 3.0) * (p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p))) * std::sqrt(0.5 * p.R)), 2.0));
  // outputs
  const double delta = ((-2.0*R*(c*c)*e11) - 2.0*R*(s*s)*e22 - 2.0*R*c*e12*s - 2.0*R*c*e21*s + delta0);
  const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)
  // intermediate terms
  const double t0 = (rd*rd*rd);
  // outputs
  const double f_n = (-(4.0/3.0)*E_star*t0*sqrt_R_star);
  const double f_t = (-(4.0/3.0)*E_star*t0*mu*sqrt_R_star);
  const double M = (2.0*R*c*k1*k_s + 2.0*R*k2*k_s*s);
  // (2.1)–(2.2) from the contact's f_n, f_t, M
  // intermediate terms (derivatives)
  const double t1 = (c*c);
  const double t2 = (s*s);
  const double t3 = (c*c*c);
  const double t4 = (c*c*c*c);
  const double t5 = (s*s*s);
  const double t6 = (-t1*t2*chi*f_t);
  const double t7 = (-t5*c*chi*f_n);
  const double t8 = t3*chi*f_n*s;
  const double t9 = (s*s*s*s);
  const double t10 = c*f_n*s;
  // outputs (derivatives)
  w[0] = ((-t1*t2*chi*f_n) - t3*chi*f_t*s - c*f_t*s + t1*f_n + t4*chi*f_n + t5*c*chi*f_t);
  w[1] = (t6 - t2*f_t + t7 + t8 + t9*chi*f_t + t10);
  w[2] = (t6 + t7 + t1*f_t + t8 + t4*chi*f_t + t10);
  w[3] = ((-t5*c*chi*f_t) - t9*chi*f_n + t1*t2*chi*f_n + t3*chi*f_t*s + t2*f_n + c*f_t*s);
  w[4] = ((-M*t2*c*chi) - R*t3*f_t - R*(c*c*c*c*c)*chi*f_t - R*t2*c*f_t + M*t3*chi + M*c + R*t9*c*chi*f_t);
  w[5] = ((-M*t5*chi) - R*t1*f_t*s - R*t4*chi*f_t*s - R*t5*f_t + M*t1*chi*s + M*s + R*(s*s*s*s*s)*chi*f_t);
}

// Mode slide_minus: acc[i] += Σ_k wt[k] w_i(θ_k) and dacc[6i+j] += Σ_k wt[k] ∂w_i/∂q_j(θ_k) over the
// n directions (c, s) = (cos_t[k], sin_t[k]) (the runtime's nodes and weights of a region in this
// mode), w_i as integrand_slide_minus. dacc may be null: then only acc is computed.
inline void quadrature_slide_minus(const ContactParams& p, const double* q, int n, const double* cos_t, const double* sin_t,
                const double* wt, double* acc, double* dacc) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_s = p.k_s;
  const double mu = p.mu;
  const double chi = p.chi;
  const double E_star = p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p));
  const double sqrt_R_star = std::sqrt(0.5 * p.R);
  const double delta0 = std::cbrt(std::pow(std::abs(p.f_initial) / ((4.0 / 3.0) * (p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p))) * std::sqrt(0.5 * p.R)), 2.0));
  double v[6];
  if (!dacc) {
    for (int k = 0; k < n; ++k) {
      const double c = cos_t[k];
      const double s = sin_t[k];
      // outputs
      const double delta = ((-2.0*R*(c*c)*e11) - 2.0*R*(s*s)*e22 - 2.0*R*c*e12*s - 2.0*R*c*e21*s + delta0);
      const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)
      // intermediate terms
      const double ta0 = (rd*rd*rd);
      // outputs
      const double f_n = (-(4.0/3.0)*E_star*ta0*sqrt_R_star);
      const double f_t = (-(4.0/3.0)*E_star*ta0*mu*sqrt_R_star);
      const double M = (2.0*R*c*k1*k_s + 2.0*R*k2*k_s*s);
      const double phi = (1.0 - (s*s)*chi + (c*c)*chi);
      // outputs
      const double F1 = ((-f_t*s) + c*f_n);
      const double F2 = (c*f_t + f_n*s);
      const double g = ((-R*f_t) + M);
      const double cphi = c*phi;
      const double sphi = phi*s;
      // outputs
      v[0] = F1*cphi;
      v[1] = F1*sphi;
      v[2] = F2*cphi;
      v[3] = F2*sphi;
      v[4] = cphi*g;
      v[5] = g*sphi;
      for (int i = 0; i < 6; ++i) acc[i] += wt[k] * v[i];
    }
    return;
  }
  double dv[36];
  for (int k = 0; k < n; ++k) {
    const double c = cos_t[k];
    const double s = sin_t[k];
    // outputs
    const double delta = ((-2.0*R*(c*c)*e11) - 2.0*R*(s*s)*e22 - 2.0*R*c*e12*s - 2.0*R*c*e21*s + delta0);
    const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)
    const double ird = rd > 0.0 ? 1.0 / rd : 0.0;  // δ = 0 to rounding: its terms carry Δu_t → 0
    // intermediate terms
    const double ta0 = (rd*rd*rd);
    const double ta1 = (s*s);
    const double ta2 = (c*c);
    const double ta3 = (rd*rd);
    const double ta4 = 4.0*E_star*R*ta3*c*ird*s*sqrt_R_star;
    const double ta5 = 4.0*E_star*R*ta3*c*ird*mu*s*sqrt_R_star;
    // outputs
    const double f_n = (-(4.0/3.0)*E_star*ta0*sqrt_R_star);
    const double f_t = (-(4.0/3.0)*E_star*ta0*mu*sqrt_R_star);
    const double M = (2.0*R*c*k1*k_s + 2.0*R*k2*k_s*s);
    const double phi = (1.0 - ta1*chi + ta2*chi);
    const double df_n0 = 4.0*E_star*R*ta2*ta3*ird*sqrt_R_star;
    const double df_t0 = 4.0*E_star*R*ta2*ta3*ird*mu*sqrt_R_star;
    const double dM0 = 0.0;
    const double df_n1 = ta4;
    const double df_t1 = ta5;
    const double dM1 = 0.0;
    const double df_n2 = ta4;
    const double df_t2 = ta5;
    const double dM2 = 0.0;
    const double df_n3 = 4.0*E_star*R*ta3*ta1*ird*sqrt_R_star;
    const double df_t3 = 4.0*E_star*R*ta3*ta1*ird*mu*sqrt_R_star;
    const double dM3 = 0.0;
    const double df_n4 = 0.0;
    const double df_t4 = 0.0;
    const double dM4 = 2.0*R*c*k_s;
    const double df_n5 = 0.0;
    const double df_t5 = 0.0;
    const double dM5 = 2.0*R*k_s*s;
    // outputs
    const double F1 = ((-f_t*s) + c*f_n);
    const double F2 = (c*f_t + f_n*s);
    const double g = ((-R*f_t) + M);
    const double cphi = c*phi;
    const double sphi = phi*s;
    const double dF1_0 = ((-df_t0*s) + c*df_n0);
    const double dF2_0 = (c*df_t0 + df_n0*s);
    const double dg0 = ((-R*df_t0) + dM0);
    const double dF1_1 = ((-df_t1*s) + c*df_n1);
    const double dF2_1 = (c*df_t1 + df_n1*s);
    const double dg1 = ((-R*df_t1) + dM1);
    const double dF1_2 = ((-df_t2*s) + c*df_n2);
    const double dF2_2 = (c*df_t2 + df_n2*s);
    const double dg2 = ((-R*df_t2) + dM2);
    const double dF1_3 = ((-df_t3*s) + c*df_n3);
    const double dF2_3 = (c*df_t3 + df_n3*s);
    const double dg3 = ((-R*df_t3) + dM3);
    const double dF1_4 = ((-df_t4*s) + c*df_n4);
    const double dF2_4 = (c*df_t4 + df_n4*s);
    const double dg4 = ((-R*df_t4) + dM4);
    const double dF1_5 = ((-df_t5*s) + c*df_n5);
    const double dF2_5 = (c*df_t5 + df_n5*s);
    const double dg5 = ((-R*df_t5) + dM5);
    // outputs
    v[0] = F1*cphi;
    v[1] = F1*sphi;
    v[2] = F2*cphi;
    v[3] = F2*sphi;
    v[4] = cphi*g;
    v[5] = g*sphi;
    dv[0] = cphi*dF1_0;
    dv[1] = cphi*dF1_1;
    dv[2] = cphi*dF1_2;
    dv[3] = cphi*dF1_3;
    dv[4] = cphi*dF1_4;
    dv[5] = cphi*dF1_5;
    dv[6] = dF1_0*sphi;
    dv[7] = dF1_1*sphi;
    dv[8] = dF1_2*sphi;
    dv[9] = dF1_3*sphi;
    dv[10] = dF1_4*sphi;
    dv[11] = dF1_5*sphi;
    dv[12] = cphi*dF2_0;
    dv[13] = cphi*dF2_1;
    dv[14] = cphi*dF2_2;
    dv[15] = cphi*dF2_3;
    dv[16] = cphi*dF2_4;
    dv[17] = cphi*dF2_5;
    dv[18] = dF2_0*sphi;
    dv[19] = dF2_1*sphi;
    dv[20] = dF2_2*sphi;
    dv[21] = dF2_3*sphi;
    dv[22] = dF2_4*sphi;
    dv[23] = dF2_5*sphi;
    dv[24] = cphi*dg0;
    dv[25] = cphi*dg1;
    dv[26] = cphi*dg2;
    dv[27] = cphi*dg3;
    dv[28] = cphi*dg4;
    dv[29] = cphi*dg5;
    dv[30] = dg0*sphi;
    dv[31] = dg1*sphi;
    dv[32] = dg2*sphi;
    dv[33] = dg3*sphi;
    dv[34] = dg4*sphi;
    dv[35] = dg5*sphi;
    for (int i = 0; i < 6; ++i) acc[i] += wt[k] * v[i];
    for (int i = 0; i < 36; ++i) dacc[i] += wt[k] * dv[i];
  }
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
  const double k_ns = p.k_ns;
  const double E_star = p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p));
  const double G_star = p.E_p / (4.0 * (2.0 - p.nu_p) * (1.0 + p.nu_p));
  const double sqrt_R_star = std::sqrt(0.5 * p.R);
  const double delta0 = std::cbrt(std::pow(std::abs(p.f_initial) / ((4.0 / 3.0) * (p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p))) * std::sqrt(0.5 * p.R)), 2.0));
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  // outputs
  const double delta = ((-2.0*R*(c*c)*e11) - 2.0*R*(s*s)*e22 - 2.0*R*c*e12*s - 2.0*R*c*e21*s + delta0);
  const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)
  // intermediate terms
  const double t0 = (c*c);
  const double t1 = (s*s);
  const double t2 = (R*R);
  // outputs
  out[0] = (2.0*R*t0*e11 + 2.0*R*t1*e22 + 2.0*R*c*e12*s + 2.0*R*c*e21*s);
  out[1] = ((-2.0*R*t1*e12) - 2.0*R*c*e11*s - 2.0*t2*c*k1 - 2.0*t2*k2*s + 2.0*R*t0*e21 + 2.0*R*c*e22*s);
  out[2] = (2.0*R*c*k1 + 2.0*R*k2*s);
  out[3] = (-(4.0/3.0)*E_star*(rd*rd*rd)*sqrt_R_star);
  out[4] = ((-16.0*G_star*R*t1*e12*rd*sqrt_R_star) - 16.0*G_star*R*c*e11*rd*s*sqrt_R_star - 16.0*G_star*t2*c*k1*rd*sqrt_R_star - 16.0*G_star*t2*k2*rd*s*sqrt_R_star + 16.0*G_star*R*t0*e21*rd*sqrt_R_star + 16.0*G_star*R*c*e22*rd*s*sqrt_R_star);
  out[5] = (2.0*R*c*k1*k_ns + 2.0*R*k2*k_ns*s);
}

// Mode stick: the integrand w_i at the direction (c, s) = (cos θ, sin θ), (2.1)–(2.2)
// without the prefactor (Leibniz boundary terms).
inline void integrand_stick(const ContactParams& p, const double* q, double c, double s, double* w) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_ns = p.k_ns;
  const double chi = p.chi;
  const double E_star = p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p));
  const double G_star = p.E_p / (4.0 * (2.0 - p.nu_p) * (1.0 + p.nu_p));
  const double sqrt_R_star = std::sqrt(0.5 * p.R);
  const double delta0 = std::cbrt(std::pow(std::abs(p.f_initial) / ((4.0 / 3.0) * (p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p))) * std::sqrt(0.5 * p.R)), 2.0));
  // outputs
  const double delta = ((-2.0*R*(c*c)*e11) - 2.0*R*(s*s)*e22 - 2.0*R*c*e12*s - 2.0*R*c*e21*s + delta0);
  const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)
  // intermediate terms
  const double t0 = (s*s);
  const double t1 = (R*R);
  const double t2 = (c*c);
  // outputs
  const double f_n = (-(4.0/3.0)*E_star*(rd*rd*rd)*sqrt_R_star);
  const double f_t = ((-16.0*G_star*R*t0*e12*rd*sqrt_R_star) - 16.0*G_star*R*c*e11*rd*s*sqrt_R_star - 16.0*G_star*t1*c*k1*rd*sqrt_R_star - 16.0*G_star*t1*k2*rd*s*sqrt_R_star + 16.0*G_star*R*t2*e21*rd*sqrt_R_star + 16.0*G_star*R*c*e22*rd*s*sqrt_R_star);
  const double M = (2.0*R*c*k1*k_ns + 2.0*R*k2*k_ns*s);
  // (2.1)–(2.2) from the contact's f_n, f_t, M
  // intermediate terms (derivatives)
  const double t3 = (c*c*c);
  const double t4 = (c*c*c*c);
  const double t5 = (s*s*s);
  const double t6 = (-t2*t0*chi*f_t);
  const double t7 = (-t5*c*chi*f_n);
  const double t8 = t3*chi*f_n*s;
  const double t9 = (s*s*s*s);
  const double t10 = c*f_n*s;
  // outputs (derivatives)
  w[0] = ((-t2*t0*chi*f_n) - t3*chi*f_t*s - c*f_t*s + t2*f_n + t4*chi*f_n + t5*c*chi*f_t);
  w[1] = (t6 - t0*f_t + t7 + t8 + t9*chi*f_t + t10);
  w[2] = (t6 + t7 + t2*f_t + t8 + t4*chi*f_t + t10);
  w[3] = ((-t5*c*chi*f_t) - t9*chi*f_n + t2*t0*chi*f_n + t3*chi*f_t*s + t0*f_n + c*f_t*s);
  w[4] = ((-M*t0*c*chi) - R*t3*f_t - R*(c*c*c*c*c)*chi*f_t - R*t0*c*f_t + M*t3*chi + M*c + R*t9*c*chi*f_t);
  w[5] = ((-M*t5*chi) - R*t2*f_t*s - R*t4*chi*f_t*s - R*t5*f_t + M*t2*chi*s + M*s + R*(s*s*s*s*s)*chi*f_t);
}

// Mode stick: acc[i] += Σ_k wt[k] w_i(θ_k) and dacc[6i+j] += Σ_k wt[k] ∂w_i/∂q_j(θ_k) over the
// n directions (c, s) = (cos_t[k], sin_t[k]) (the runtime's nodes and weights of a region in this
// mode), w_i as integrand_stick. dacc may be null: then only acc is computed.
inline void quadrature_stick(const ContactParams& p, const double* q, int n, const double* cos_t, const double* sin_t,
                const double* wt, double* acc, double* dacc) {
  // inputs
  const double e11 = q[0];
  const double e12 = q[1];
  const double e21 = q[2];
  const double e22 = q[3];
  const double k1 = q[4];
  const double k2 = q[5];
  const double R = p.R;
  const double k_ns = p.k_ns;
  const double chi = p.chi;
  const double E_star = p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p));
  const double G_star = p.E_p / (4.0 * (2.0 - p.nu_p) * (1.0 + p.nu_p));
  const double sqrt_R_star = std::sqrt(0.5 * p.R);
  const double delta0 = std::cbrt(std::pow(std::abs(p.f_initial) / ((4.0 / 3.0) * (p.E_p / (2.0 * (1.0 - p.nu_p * p.nu_p))) * std::sqrt(0.5 * p.R)), 2.0));
  double v[6];
  if (!dacc) {
    for (int k = 0; k < n; ++k) {
      const double c = cos_t[k];
      const double s = sin_t[k];
      // outputs
      const double delta = ((-2.0*R*(c*c)*e11) - 2.0*R*(s*s)*e22 - 2.0*R*c*e12*s - 2.0*R*c*e21*s + delta0);
      const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)
      // intermediate terms
      const double ta0 = (s*s);
      const double ta1 = (R*R);
      const double ta2 = (c*c);
      // outputs
      const double f_n = (-(4.0/3.0)*E_star*(rd*rd*rd)*sqrt_R_star);
      const double f_t = ((-16.0*G_star*R*ta0*e12*rd*sqrt_R_star) - 16.0*G_star*R*c*e11*rd*s*sqrt_R_star - 16.0*G_star*ta1*c*k1*rd*sqrt_R_star - 16.0*G_star*ta1*k2*rd*s*sqrt_R_star + 16.0*G_star*R*ta2*e21*rd*sqrt_R_star + 16.0*G_star*R*c*e22*rd*s*sqrt_R_star);
      const double M = (2.0*R*c*k1*k_ns + 2.0*R*k2*k_ns*s);
      const double phi = (1.0 - ta0*chi + ta2*chi);
      // outputs
      const double F1 = ((-f_t*s) + c*f_n);
      const double F2 = (c*f_t + f_n*s);
      const double g = ((-R*f_t) + M);
      const double cphi = c*phi;
      const double sphi = phi*s;
      // outputs
      v[0] = F1*cphi;
      v[1] = F1*sphi;
      v[2] = F2*cphi;
      v[3] = F2*sphi;
      v[4] = cphi*g;
      v[5] = g*sphi;
      for (int i = 0; i < 6; ++i) acc[i] += wt[k] * v[i];
    }
    return;
  }
  double dv[36];
  for (int k = 0; k < n; ++k) {
    const double c = cos_t[k];
    const double s = sin_t[k];
    // outputs
    const double delta = ((-2.0*R*(c*c)*e11) - 2.0*R*(s*s)*e22 - 2.0*R*c*e12*s - 2.0*R*c*e21*s + delta0);
    const double rd = std::sqrt(std::fmax(delta, 0.0));  // √δ (δ > 0 in contact)
    const double ird = rd > 0.0 ? 1.0 / rd : 0.0;  // δ = 0 to rounding: its terms carry Δu_t → 0
    // intermediate terms
    const double ta0 = (s*s);
    const double ta1 = (R*R);
    const double ta2 = (c*c);
    const double ta3 = (rd*rd);
    const double ta4 = (c*c*c);
    const double ta5 = (R*R*R);
    const double ta6 = 4.0*E_star*R*ta3*c*ird*s*sqrt_R_star;
    const double ta7 = (-16.0*G_star*ta1*ta2*ta0*e22*ird*sqrt_R_star);
    const double ta8 = (-16.0*G_star*ta1*ta4*e21*ird*s*sqrt_R_star);
    const double ta9 = 16.0*G_star*ta1*ta2*ta0*e11*ird*sqrt_R_star;
    const double ta10 = (s*s*s);
    const double ta11 = 16.0*G_star*ta1*ta10*c*e12*ird*sqrt_R_star;
    const double ta12 = 16.0*G_star*ta5*ta2*ird*k1*s*sqrt_R_star;
    const double ta13 = 16.0*G_star*ta5*ta0*c*ird*k2*sqrt_R_star;
    // outputs
    const double f_n = (-(4.0/3.0)*E_star*(rd*rd*rd)*sqrt_R_star);
    const double f_t = ((-16.0*G_star*R*ta0*e12*rd*sqrt_R_star) - 16.0*G_star*R*c*e11*rd*s*sqrt_R_star - 16.0*G_star*ta1*c*k1*rd*sqrt_R_star - 16.0*G_star*ta1*k2*rd*s*sqrt_R_star + 16.0*G_star*R*ta2*e21*rd*sqrt_R_star + 16.0*G_star*R*c*e22*rd*s*sqrt_R_star);
    const double M = (2.0*R*c*k1*k_ns + 2.0*R*k2*k_ns*s);
    const double phi = (1.0 - ta0*chi + ta2*chi);
    const double df_n0 = 4.0*E_star*R*ta2*ta3*ird*sqrt_R_star;
    const double df_t0 = ((-16.0*G_star*R*c*rd*s*sqrt_R_star) - 16.0*G_star*ta1*ta4*e22*ird*s*sqrt_R_star - 16.0*G_star*ta1*(c*c*c*c)*e21*ird*sqrt_R_star + 16.0*G_star*ta1*ta2*ta0*e12*ird*sqrt_R_star + 16.0*G_star*ta1*ta4*e11*ird*s*sqrt_R_star + 16.0*G_star*ta5*ta2*ird*k2*s*sqrt_R_star + 16.0*G_star*ta5*ta4*ird*k1*sqrt_R_star);
    const double dM0 = 0.0;
    const double df_n1 = ta6;
    const double df_t1 = ((-16.0*G_star*R*ta0*rd*sqrt_R_star) + ta7 + ta8 + ta9 + ta11 + ta12 + ta13);
    const double dM1 = 0.0;
    const double df_n2 = ta6;
    const double df_t2 = (ta7 + ta8 + 16.0*G_star*R*ta2*rd*sqrt_R_star + ta9 + ta11 + ta12 + ta13);
    const double dM2 = 0.0;
    const double df_n3 = 4.0*E_star*R*ta3*ta0*ird*sqrt_R_star;
    const double df_t3 = ((-16.0*G_star*ta1*ta2*ta0*e21*ird*sqrt_R_star) - 16.0*G_star*ta1*ta10*c*e22*ird*sqrt_R_star + 16.0*G_star*R*c*rd*s*sqrt_R_star + 16.0*G_star*ta1*ta10*c*e11*ird*sqrt_R_star + 16.0*G_star*ta1*(s*s*s*s)*e12*ird*sqrt_R_star + 16.0*G_star*ta5*ta0*c*ird*k1*sqrt_R_star + 16.0*G_star*ta5*ta10*ird*k2*sqrt_R_star);
    const double dM3 = 0.0;
    const double df_n4 = 0.0;
    const double df_t4 = (-16.0*G_star*ta1*c*rd*sqrt_R_star);
    const double dM4 = 2.0*R*c*k_ns;
    const double df_n5 = 0.0;
    const double df_t5 = (-16.0*G_star*ta1*rd*s*sqrt_R_star);
    const double dM5 = 2.0*R*k_ns*s;
    // outputs
    const double F1 = ((-f_t*s) + c*f_n);
    const double F2 = (c*f_t + f_n*s);
    const double g = ((-R*f_t) + M);
    const double cphi = c*phi;
    const double sphi = phi*s;
    const double dF1_0 = ((-df_t0*s) + c*df_n0);
    const double dF2_0 = (c*df_t0 + df_n0*s);
    const double dg0 = ((-R*df_t0) + dM0);
    const double dF1_1 = ((-df_t1*s) + c*df_n1);
    const double dF2_1 = (c*df_t1 + df_n1*s);
    const double dg1 = ((-R*df_t1) + dM1);
    const double dF1_2 = ((-df_t2*s) + c*df_n2);
    const double dF2_2 = (c*df_t2 + df_n2*s);
    const double dg2 = ((-R*df_t2) + dM2);
    const double dF1_3 = ((-df_t3*s) + c*df_n3);
    const double dF2_3 = (c*df_t3 + df_n3*s);
    const double dg3 = ((-R*df_t3) + dM3);
    const double dF1_4 = ((-df_t4*s) + c*df_n4);
    const double dF2_4 = (c*df_t4 + df_n4*s);
    const double dg4 = ((-R*df_t4) + dM4);
    const double dF1_5 = ((-df_t5*s) + c*df_n5);
    const double dF2_5 = (c*df_t5 + df_n5*s);
    const double dg5 = ((-R*df_t5) + dM5);
    // outputs
    v[0] = F1*cphi;
    v[1] = F1*sphi;
    v[2] = F2*cphi;
    v[3] = F2*sphi;
    v[4] = cphi*g;
    v[5] = g*sphi;
    dv[0] = cphi*dF1_0;
    dv[1] = cphi*dF1_1;
    dv[2] = cphi*dF1_2;
    dv[3] = cphi*dF1_3;
    dv[4] = cphi*dF1_4;
    dv[5] = cphi*dF1_5;
    dv[6] = dF1_0*sphi;
    dv[7] = dF1_1*sphi;
    dv[8] = dF1_2*sphi;
    dv[9] = dF1_3*sphi;
    dv[10] = dF1_4*sphi;
    dv[11] = dF1_5*sphi;
    dv[12] = cphi*dF2_0;
    dv[13] = cphi*dF2_1;
    dv[14] = cphi*dF2_2;
    dv[15] = cphi*dF2_3;
    dv[16] = cphi*dF2_4;
    dv[17] = cphi*dF2_5;
    dv[18] = dF2_0*sphi;
    dv[19] = dF2_1*sphi;
    dv[20] = dF2_2*sphi;
    dv[21] = dF2_3*sphi;
    dv[22] = dF2_4*sphi;
    dv[23] = dF2_5*sphi;
    dv[24] = cphi*dg0;
    dv[25] = cphi*dg1;
    dv[26] = cphi*dg2;
    dv[27] = cphi*dg3;
    dv[28] = cphi*dg4;
    dv[29] = cphi*dg5;
    dv[30] = dg0*sphi;
    dv[31] = dg1*sphi;
    dv[32] = dg2*sphi;
    dv[33] = dg3*sphi;
    dv[34] = dg4*sphi;
    dv[35] = dg5*sphi;
    for (int i = 0; i < 6; ++i) acc[i] += wt[k] * v[i];
    for (int i = 0; i < 36; ++i) dacc[i] += wt[k] * dv[i];
  }
}

}  // namespace gt::generated::hertz_mindlin::full
