#include "uavdyn/forces/constant_aero.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "uavdyn/core/error.hpp"
#include "uavdyn/core/validate.hpp"
#include "uavdyn/frames/aero_frames.hpp"

namespace uavdyn {

void ConstantAeroParams::validate(const std::string& prefix) const {
  const std::pair<const char*, double> coefficients[] = {
      {"C_D", C_D},         {"C_Y", C_Y},         {"C_L", C_L},     {"C_ell", C_ell}, {"C_m", C_m},    {"C_n", C_n},
      {"C_ell_p", C_ell_p}, {"C_ell_r", C_ell_r}, {"C_m_q", C_m_q}, {"C_n_p", C_n_p}, {"C_n_r", C_n_r}};
  for (const auto& [key, value] : coefficients) {
    require_finite(value, prefix + "." + key);
  }
  require_positive(damping_min_airspeed, prefix + ".damping_min_airspeed_mps");
  if (!p_BoP_B.allFinite()) {
    throw ConfigError(fmt::format("{}.reference_point_m: every component must be finite", prefix));
  }
}

ConstantAero::ConstantAero(const ConstantAeroParams& params, const ReferenceGeometry& geometry)
    : p_(params), geo_(geometry) {
  p_.validate();
  geo_.validate();
}

Wrench ConstantAero::calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const {
  (void)u, (void)x;
  const double qS = fc.qbar * geo_.area;
  const Vec3 F_W(-p_.C_D * qS, p_.C_Y * qS, -p_.C_L * qS);
  const AirData& a = fc.air;
  const Vec3 F_B = calc_R_WB(a.cos_alpha, a.sin_alpha, a.cos_beta, a.sin_beta).transpose() * F_W;
  const double V = std::max(fc.air.airspeed, p_.damping_min_airspeed);
  const double b = geo_.span, c = geo_.chord;
  const Vec3& w = fc.w_AB_B;
  const double ph = w.x() * b / (2.0 * V), qh = w.y() * c / (2.0 * V), rh = w.z() * b / (2.0 * V);
  const Vec3 M_P(qS * b * (p_.C_ell + p_.C_ell_p * ph + p_.C_ell_r * rh),  //
                 qS * c * (p_.C_m + p_.C_m_q * qh),                        //
                 qS * b * (p_.C_n + p_.C_n_p * ph + p_.C_n_r * rh));
  Wrench wrench{F_B, M_P};
  shift_to_cg(wrench, p_.p_BoP_B);
  return wrench;
}

}  // namespace uavdyn
