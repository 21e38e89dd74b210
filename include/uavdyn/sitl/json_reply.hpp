#pragma once
/// @file
/// The physics' answer in ArduPilot's JSON SITL protocol (ArduPilot,
/// libraries/SITL/examples/JSON/readme.md, "SITL input"): one line of JSON, preceded and ended by
/// "\n", with the mandatory fields timestamp (s, the physics time), imu.gyro (rad/s, body) and
/// imu.accel_body (m/s^2, body: the specific force an accelerometer reads), position (m, NED from
/// the origin), velocity (m/s, NED), the attitude as quaternion [q1..q4] (scalar first, R_NB),
/// and the optional airspeed (m/s). Written by a pure function into a caller's buffer.

#include <cstddef>

#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// What the reply carries (SI, frames in the names).
struct SitlReplyState {
  double t = 0.0;                       ///< physics time (s)
  Vec3 gyro_B = Vec3::Zero();           ///< body rates (rad/s, in B)
  Vec3 accel_B = Vec3::Zero();          ///< specific force (m/s^2, in B)
  Vec3 p_NoBo_N = Vec3::Zero();         ///< position from the origin (m, NED)
  Vec3 v_NB_N = Vec3::Zero();           ///< ground velocity (m/s, NED)
  Vec4 q_NB_wxyz = Vec4(1, 0, 0, 0);    ///< attitude quaternion, scalar first
  double airspeed = 0.0;                ///< true airspeed (m/s)
};

/// Largest reply: 18 numbers of at most 24 characters plus 117 characters of names and brackets.
inline constexpr std::size_t kSitlReplyMaxSize = 640;

/// Writes "\n{...}\n" to out (capacity `capacity`, at least kSitlReplyMaxSize) with every number
/// in its shortest round-trip form; a non-finite value is written as null (JSON has no NaN).
/// @return the number of characters written (no terminating zero), or 0 when capacity is too
/// small. No allocation.
std::size_t format_sitl_reply(const SitlReplyState& s, char* out, std::size_t capacity);

}  // namespace uavdyn
