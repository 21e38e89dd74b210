#pragma once
/// @file
/// Hamilton unit quaternions q_NB (rotating B-vectors into N, like R_NB), scalar first, and their
/// conversions to and from DCMs, 3-2-1 Euler angles and axis-angle.

#include "uavdyn/math/euler.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// Rotation by `angle` (rad) about a unit `axis` (right-hand rule).
struct AxisAngle {
  Vec3 axis = Vec3::UnitX();  ///< unit rotation axis (same components in both frames)
  double angle = 0.0;         ///< rotation angle (rad), in [0, pi] when produced by uavdyn
};

/// R_NB = I + 2 qw S(qv) + 2 S(qv)^2 from the unit quaternion q_NB / |q_NB| (the identity for
/// q = 0). Evaluated in the homogeneous form, with s = 2 / |q|^2 in place of the 2 of a unit q:
/// the same matrix without the square root and the four divisions of normalizing.
/// Inline: it runs in every derivative evaluation.
inline Mat3 calc_R_from_q(const Quat& q_NB) {
  const double w = q_NB.w(), x = q_NB.x(), y = q_NB.y(), z = q_NB.z();
  const double n2 = w * w + x * x + y * y + z * z;
  const double s = n2 > 0.0 ? 2.0 / n2 : 0.0;
  Mat3 R;
  R << 1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y),  //
      s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x),   //
      s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y);
  return R;
}

/// Unit quaternion from a rotation matrix by Shepperd's method: picks the largest of
/// (trace, R11, R22, R33) as the pivot, so that no branch divides by a small number.
/// The result has qw >= 0.
Quat calc_q_from_R(const Mat3& R_NB);

/// q_NB from 3-2-1 Euler angles (rad): q = qz(yaw) * qy(pitch) * qx(roll), with qw >= 0.
Quat calc_q_from_euler(const EulerAngles& e);

/// 3-2-1 Euler angles (rad) from q_NB, with the same gimbal-lock rule as calc_euler_from_R_NB.
EulerAngles calc_euler_from_q(const Quat& q_NB);

/// Quaternion of a rotation of `angle` (rad) about `axis` (normalized here; must be non-zero).
Quat calc_q_from_axis_angle(const AxisAngle& aa);

/// Axis and angle in [0, pi] of a quaternion; the axis is x when the angle is 0.
AxisAngle calc_axis_angle_from_q(const Quat& q);

/// Rotation matrix of an axis-angle pair (Rodrigues' formula).
Mat3 calc_R_from_axis_angle(const AxisAngle& aa);

/// Scalar-first 4-vector (qw, qx, qy, qz) of a quaternion, for state vectors and files.
inline Vec4 to_wxyz(const Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }
/// Quaternion from a scalar-first 4-vector (qw, qx, qy, qz).
inline Quat from_wxyz(const Vec4& v) { return Quat(v[0], v[1], v[2], v[3]); }

}  // namespace uavdyn
