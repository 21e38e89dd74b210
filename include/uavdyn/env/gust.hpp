#pragma once
/// @file
/// The gust of the air: linear and angular velocity in body axes, the vocabulary that the
/// turbulence, the discrete gusts and the flight condition share.

#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// Linear and angular gust velocity of the turbulence, in body axes.
struct Gust {
  /// Gust velocity of the air (u_g, v_g, w_g) (m/s, expressed in B); the air-relative velocity
  /// is v_AB_B = v_NB_B - R_BN v_NA_N - gust.v_B.
  Vec3 v_B = Vec3::Zero();
  /// Gust angular rates (p_g, q_g, r_g) (rad/s, expressed in B); the air-relative rates are
  /// w_AB_B = w_NB_B - gust.w_B.
  Vec3 w_B = Vec3::Zero();
};

}  // namespace uavdyn
