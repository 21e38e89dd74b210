#pragma once
/// @file
/// Attitude kinematics: the DCM rate (ERRATA 4), the quaternion rate with a norm-correction term,
/// and Euler-angle rates from body rates and back (ERRATA 3), with the gimbal-lock singularity
/// reported by a flag.

#include "uavdyn/math/euler.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// dR_NB/dt = R_NB S(w_NB_B) for the body-to-parent DCM.
/// @param R_NB orientation of B in N
/// @param w_NB_B angular velocity of B relative to N (rad/s, expressed in B)
Mat3 calc_R_NB_dot(const Mat3& R_NB, const Vec3& w_NB_B);

/// dq_NB/dt = 1/2 q_NB (x) (0, w_NB_B) + k (1 - |q|^2) q_NB, scalar first.
/// The second term is a norm correction: it leaves a unit quaternion unchanged and drives |q|
/// back to 1 at the rate 2k|q|^2 (1/s) when integration error makes it drift.
/// @param q_NB attitude quaternion, scalar first (qw, qx, qy, qz)
/// @param w_NB_B angular velocity of B relative to N (rad/s, expressed in B)
/// @param k_norm gain of the norm correction (1/s); 0 turns it off
/// Inline: it runs in every derivative evaluation.
inline Vec4 calc_q_dot(const Vec4& q_NB, const Vec3& w_NB_B, double k_norm = 0.0) {
  const double qw = q_NB[0], qx = q_NB[1], qy = q_NB[2], qz = q_NB[3];
  const double p = w_NB_B.x(), r_q = w_NB_B.y(), r = w_NB_B.z();
  const Vec4 rate(-qx * p - qy * r_q - qz * r,    //
                  qw * p + qy * r - qz * r_q,     //
                  qw * r_q + qz * p - qx * r,     //
                  qw * r + qx * r_q - qy * p);
  return 0.5 * rate + k_norm * (1.0 - q_NB.squaredNorm()) * q_NB;
}

/// Rates of the 3-2-1 Euler angles, and whether they are defined.
struct EulerRates {
  Vec3 rates = Vec3::Zero();  ///< (roll_dot, pitch_dot, yaw_dot) in rad/s; NaN when !valid
  bool valid = false;         ///< false at gimbal lock: |cos(pitch)| < kGimbalLockCosPitch
};

/// Euler-angle rates from body rates (ERRATA 3):
/// roll_dot = p + (q s(roll) + r c(roll)) t(pitch), pitch_dot = q c(roll) - r s(roll),
/// yaw_dot = (q s(roll) + r c(roll)) / c(pitch).
/// Singular at pitch = +-90 deg: there `valid` is false and the rates are NaN; never a silent
/// division by zero.
/// @param e current attitude (rad)
/// @param w_NB_B body rates p, q, r (rad/s, expressed in B)
EulerRates calc_euler_rates(const EulerAngles& e, const Vec3& w_NB_B);

/// Body rates from Euler-angle rates (ERRATA 3), defined everywhere:
/// p = roll_dot - yaw_dot s(pitch), q = pitch_dot c(roll) + yaw_dot s(roll) c(pitch),
/// r = -pitch_dot s(roll) + yaw_dot c(roll) c(pitch).
/// @param e current attitude (rad)
/// @param euler_rates (roll_dot, pitch_dot, yaw_dot) (rad/s)
/// @return w_NB_B (rad/s, expressed in B)
Vec3 calc_body_rates_from_euler_rates(const EulerAngles& e, const Vec3& euler_rates);

}  // namespace uavdyn
