// Contact-law parameters (MODEL.md §2, LAWS.md): declared once, here.
// The generated code in generated/ takes ContactParams; a law in generator/laws.cpp may use any
// of its fields. Adding a parameter to a law means adding a field to ContactLawParams and a row
// to the parameter table (gt/params.hpp, param_info()).
#pragma once

namespace gt {

// The contact law's parameters as a user sets them: every field the kernels read except
// f_initial, whose reading (a number or a rule of (3.2)) ModelParams resolves. ModelParams is
// one of these (p.k_n), so no field is written twice.
struct ContactLawParams {
  double R = 0.005;    // particle radius [m]
  double k_n = 4e7;    // normal contact stiffness [N/m] (not used by law "hertz_mindlin")
  double k_t = 4e7;    // tangential contact stiffness [N/m] (not used by law "hertz_mindlin")
  double k_s = 7e2;    // rolling stiffness, sliding contacts [N m/rad]
  double k_ns = 7e2;   // rolling stiffness, non-sliding contacts [N m/rad]
  double mu = 0.5;     // inter-particle friction coefficient
  double chi = 0.0;    // degree of initial contact anisotropy, 0 <= chi < 1
  double f_c = 0.0;    // tensile strength of a contact [N] (law "cohesive" only)
  double eta_r = 0.1;  // rolling-moment limit |M| <= eta_r R |f_n| (law "rolling_limit"; LAWS.md §1)
  double E_p = 7e10;   // particle Young's modulus [Pa] (law "hertz_mindlin"; LAWS.md §2)
  double nu_p = 0.25;  // particle Poisson's ratio, 0 <= nu_p < 0.5 (law "hertz_mindlin")
};

// The contact-law parameters as the generated kernels see them: f_initial resolved.
struct ContactParams : ContactLawParams {
  double f_initial = 0.0;  // initial normal contact force [N] (compressive < 0), resolved
};

}  // namespace gt
