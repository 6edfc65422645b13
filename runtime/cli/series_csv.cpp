#include "runtime/cli/series_csv.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "runtime/analysis/validity.hpp"
#include "runtime/io/csv.hpp"

namespace gt {

namespace {

using std::numbers::pi;

std::string modes_text(const std::vector<Region>& regions) {
  // "mode:from-to" in degrees, space separated (no commas inside a CSV field).
  std::string o;
  for (const auto& r : regions) {
    char b[96];
    std::snprintf(b, sizeof b, "%s%s:%.4f-%.4f", o.empty() ? "" : " ", mode_name(r.mode), r.from * 180 / pi,
                  r.to * 180 / pi);
    o += b;
  }
  return o;
}

// The validity columns (runtime/analysis/validity.hpp), appended to the path and band series.
constexpr const char* kValidityColumns =
    ",overlap_over_R,coordination_number,contact_fraction,sliding_fraction,nu_to_min,nu_to_max";

void validity_cells(Csv& o, const Validity& v) {
  o << v.overlap_over_R << v.coordination_number << v.contact_fraction << v.sliding_fraction << v.nu_to_min
    << v.nu_to_max;
}

}  // namespace

std::string curve_csv(const BifurcationCurve& c) {
  Csv o("inclination_deg,gamma,crossing");
  for (const auto& p : c.points) {
    o << p.inclination_deg << p.gamma << p.crossing;
    o.end_row();
  }
  return o.text();
}

std::string path_csv(const std::vector<PathState>& path, const ModelParams& p) {
  Csv o(std::string("gamma,e11,e22,nu,sigma11,sigma22") + kValidityColumns);
  for (const auto& st : path) {
    o << st.gamma() << st.e11 << st.e22 << st.ev.nu << st.ev.s[0] << st.ev.s[3];
    validity_cells(o, validity_at(p, st.q(), st.ev.regions, st.ev.nu));
    o.end_row();
  }
  return o.text();
}

std::string band_csv(const BandEvolution& b) {
  Csv o("gamma,thickness_diameters,beta,V1,V2,nu_centre,sigma11,sigma12,sigma21,sigma22,mu1,mu2,modes_centre,"
        "moment_residual" +
        std::string(kValidityColumns));
  for (const auto& s : b.steps) {
    o << s.gamma << s.thickness_diameters << s.beta << s.V1 << s.V2 << s.nu_centre;
    for (double x : s.s_centre) o << x;
    o << modes_text(s.regions_centre) << s.moment_residual;
    validity_cells(o, s.validity);
    o.end_row();
  }
  return o.text();
}

std::string profile_csv(const BandEvolution& b, double R) {
  Csv o("y,omega,nu,y_diameters,e11,e12,e21,e22,k1,k2");
  for (size_t i = 0; i < b.y.size(); ++i) {
    o << b.y[i] << (i < b.omega.size() ? b.omega[i] : NAN) << (i < b.nu.size() ? b.nu[i] : NAN) << b.y[i] / (2 * R);
    for (size_t k = 0; k < 6; ++k) o << (i < b.q.size() ? b.q[i][k] : NAN);
    o.end_row();
  }
  return o.text();
}

std::string profile_history_csv(const BandEvolution& b, double R) {
  Csv o("step,gamma,y,y_diameters,omega");
  for (size_t s = 0; s < b.steps.size(); ++s)
    for (size_t i = 0; i < b.y.size() && i < b.steps[s].omega.size(); ++i) {
      o << static_cast<double>(s) << b.steps[s].gamma << b.y[i] << b.y[i] / (2 * R) << b.steps[s].omega[i];
      o.end_row();
    }
  return o.text();
}

std::string polar_csv(const PolarData& d) {
  Csv o("theta_deg,fn_scaled,ft_scaled,mode,f_n,f_t,M");
  for (const auto& s : d.samples) {
    o << s.theta * 180 / pi << s.fn_scaled << s.ft_scaled << mode_name(s.c.mode) << s.c.f_n << s.c.f_t << s.c.M;
    o.end_row();
  }
  return o.text();
}

}  // namespace gt
