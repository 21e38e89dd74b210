#include "uavdyn/math/kinematics.hpp"

#include <cmath>
#include <limits>

#include "uavdyn/math/skew.hpp"

namespace uavdyn {

Mat3 calc_R_NB_dot(const Mat3& R_NB, const Vec3& w_NB_B) { return R_NB * calc_skew(w_NB_B); }

EulerRates calc_euler_rates(const EulerAngles& e, const Vec3& w) {
  const double cp = std::cos(e.pitch);
  EulerRates out;
  if (!(std::abs(cp) >= kGimbalLockCosPitch)) {
    out.valid = false;
    out.rates.setConstant(std::numeric_limits<double>::quiet_NaN());
    return out;
  }
  const double cr = std::cos(e.roll), sr = std::sin(e.roll);
  const double a = w.y() * sr + w.z() * cr;
  out.rates = Vec3(w.x() + a * std::sin(e.pitch) / cp, w.y() * cr - w.z() * sr, a / cp);
  out.valid = true;
  return out;
}

Vec3 calc_body_rates_from_euler_rates(const EulerAngles& e, const Vec3& d) {
  const double cr = std::cos(e.roll), sr = std::sin(e.roll);
  const double cp = std::cos(e.pitch), sp = std::sin(e.pitch);
  return {d.x() - d.z() * sp, d.y() * cr + d.z() * sr * cp, -d.y() * sr + d.z() * cr * cp};
}

}  // namespace uavdyn
