// Contact-law parameters as the generated kernels see them (MODEL.md §2).
// The generated code in generated/ takes this struct; a law in generator/laws.cpp may use
// any of these fields. Adding a parameter to a law means adding a field here.
#pragma once

namespace gt {

struct ContactParams {
  double R = 0.005;        // particle radius [m]
  double k_n = 4e7;        // normal contact stiffness [N/m]
  double k_t = 4e7;        // tangential contact stiffness [N/m]
  double k_s = 7e2;        // rolling stiffness, sliding contacts [N m/rad]
  double k_ns = 7e2;       // rolling stiffness, non-sliding contacts [N m/rad]
  double mu = 0.5;         // inter-particle friction coefficient
  double chi = 0.0;        // degree of initial contact anisotropy, 0 <= chi < 1
  double f_initial = 0.0;  // initial normal contact force [N] (compressive < 0), resolved
  double f_c = 0.0;        // tensile strength of a contact [N] (law "cohesive" only)
  double E_p = 7e10;       // particle Young's modulus [Pa] (law "hertz_mindlin" only), > 0
  double nu_p = 0.25;      // particle Poisson's ratio (law "hertz_mindlin" only), [0, 0.5)
};

}  // namespace gt
