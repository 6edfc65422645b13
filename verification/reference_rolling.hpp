// The referee's rolling-moment limit (LAWS.md §1), pointwise, for any real or jet type; included
// by reference.cpp only (nothing here comes from generated/ or runtime/). Given the paper's
// normal force f_n < 0 and trial moment M_trial = k Δω of a contact ((3.1), (3.4)–(3.5)):
//
//   M = M_trial          if |M_trial| <  η_r R |f_n|    (rolling stick)
//     = +η_r R |f_n|     if M_trial ≥  η_r R |f_n|      (rolling slide +)
//     = −η_r R |f_n|     if M_trial ≤ −η_r R |f_n|      (rolling slide −)
//
// and the boundary functions g_± = M_trial ± η_r R f_n whose roots bound the rolling regions
// (roll+ ⇔ g_+ ≥ 0, roll− ⇔ g_− ≤ 0), for both rolling stiffnesses k_s and k_ns.
#pragma once
#include <array>

namespace gt::ref::rolling {

enum class Roll : int { stick = 0, plus = 1, minus = 2 };

inline const char* roll_name(Roll r) {
  switch (r) {
    case Roll::stick: return "roll_stick";
    case Roll::plus: return "roll_plus";
    case Roll::minus: return "roll_minus";
  }
  return "?";
}

template <class Real>
struct Moment {
  Roll roll;
  Real M;
};

// The law at one contact: |f_n| = −f_n (f_n < 0 in contact).
template <class Real>
Moment<Real> limit(const Real& eta_r, const Real& R, const Real& f_n, const Real& M_trial) {
  const Real cap = eta_r * R * (-f_n);  // η_r R |f_n| >= 0
  if (M_trial >= cap) return {Roll::plus, cap};
  if (M_trial <= -cap) return {Roll::minus, Real(-cap)};
  return {Roll::stick, M_trial};
}

// The moment of a contact known to be in rolling mode r (inside a region of that mode).
template <class Real>
Real moment(Roll r, const Real& eta_r, const Real& R, const Real& f_n, const Real& M_trial) {
  const Real cap = eta_r * R * (-f_n);
  return r == Roll::plus ? cap : (r == Roll::minus ? Real(-cap) : M_trial);
}

// g_+ and g_− for k = k_s (sliding contacts) and k = k_ns (non-sliding): {g_+^s, g_−^s, g_+^ns,
// g_−^ns}; S may be a Taylor jet in θ (f_trial = f_initial + k_n Δu_n and Δω as jets).
template <class Real, class S>
std::array<S, 4> boundary(const Real& eta_r, const Real& R, const Real& k_s, const Real& k_ns, const S& f_trial,
                          const S& dw) {
  const Real a = eta_r * R;
  const S cap = a * f_trial;  // −η_r R |f_n| in contact
  const S ms = k_s * dw, mns = k_ns * dw;
  return {ms + cap, ms - cap, mns + cap, mns - cap};
}

}  // namespace gt::ref::rolling
