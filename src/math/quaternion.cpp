#include "uavdyn/math/quaternion.hpp"

#include <array>
#include <cmath>

#include "uavdyn/math/skew.hpp"

namespace uavdyn {

namespace {
Quat with_positive_scalar(Quat q) {
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  return q;
}
}  // namespace

Quat calc_q_from_R(const Mat3& R) {
  const double trace = R.trace();
  const std::array<double, 4> pivots{trace, R(0, 0), R(1, 1), R(2, 2)};
  int k = 0;
  for (int i = 1; i < 4; ++i) {
    if (pivots[static_cast<size_t>(i)] > pivots[static_cast<size_t>(k)]) {
      k = i;
    }
  }
  double w, x, y, z;
  switch (k) {
    case 0: {
      w = 0.5 * std::sqrt(1.0 + trace);
      const double f = 0.25 / w;
      x = (R(2, 1) - R(1, 2)) * f;
      y = (R(0, 2) - R(2, 0)) * f;
      z = (R(1, 0) - R(0, 1)) * f;
      break;
    }
    case 1: {
      x = 0.5 * std::sqrt(1.0 + R(0, 0) - R(1, 1) - R(2, 2));
      const double f = 0.25 / x;
      w = (R(2, 1) - R(1, 2)) * f;
      y = (R(0, 1) + R(1, 0)) * f;
      z = (R(0, 2) + R(2, 0)) * f;
      break;
    }
    case 2: {
      y = 0.5 * std::sqrt(1.0 - R(0, 0) + R(1, 1) - R(2, 2));
      const double f = 0.25 / y;
      w = (R(0, 2) - R(2, 0)) * f;
      x = (R(0, 1) + R(1, 0)) * f;
      z = (R(1, 2) + R(2, 1)) * f;
      break;
    }
    default: {
      z = 0.5 * std::sqrt(1.0 - R(0, 0) - R(1, 1) + R(2, 2));
      const double f = 0.25 / z;
      w = (R(1, 0) - R(0, 1)) * f;
      x = (R(0, 2) + R(2, 0)) * f;
      y = (R(1, 2) + R(2, 1)) * f;
      break;
    }
  }
  return with_positive_scalar(Quat(w, x, y, z).normalized());
}

Quat calc_q_from_euler(const EulerAngles& e) {
  const double cr = std::cos(0.5 * e.roll), sr = std::sin(0.5 * e.roll);
  const double cp = std::cos(0.5 * e.pitch), sp = std::sin(0.5 * e.pitch);
  const double cy = std::cos(0.5 * e.yaw), sy = std::sin(0.5 * e.yaw);
  return with_positive_scalar(Quat(cr * cp * cy + sr * sp * sy,  //
                                   sr * cp * cy - cr * sp * sy,  //
                                   cr * sp * cy + sr * cp * sy,  //
                                   cr * cp * sy - sr * sp * cy));
}

EulerAngles calc_euler_from_q(const Quat& q_NB) { return calc_euler_from_R_NB(calc_R_from_q(q_NB)); }

Quat calc_q_from_axis_angle(const AxisAngle& aa) {
  const Vec3 n = aa.axis.normalized();
  const double s = std::sin(0.5 * aa.angle);
  return Quat(std::cos(0.5 * aa.angle), s * n.x(), s * n.y(), s * n.z());
}

AxisAngle calc_axis_angle_from_q(const Quat& q_in) {
  const Quat q = with_positive_scalar(q_in.normalized());
  const Vec3 v = q.vec();
  const double s = v.norm();
  AxisAngle aa;
  aa.angle = 2.0 * std::atan2(s, q.w());
  aa.axis = s > 0.0 ? Vec3(v / s) : Vec3(Vec3::UnitX());
  return aa;
}

Mat3 calc_R_from_axis_angle(const AxisAngle& aa) {
  const Mat3 K = calc_skew(aa.axis.normalized());
  return Mat3::Identity() + std::sin(aa.angle) * K + (1.0 - std::cos(aa.angle)) * K * K;
}

}  // namespace uavdyn
