#pragma once
/// @file
/// The checks of rotations that come from outside the library (Python arrays, state vectors set by
/// a caller): a quaternion must be a finite unit quaternion, a DCM a finite proper rotation matrix,
/// a 3-2-1 pitch angle finite and within [-pi/2, pi/2]. The conversions of quaternion.hpp and
/// euler.hpp accept anything (calc_R_from_q turns q = 0 into the identity, a scaled DCM gives a
/// quaternion of some other rotation), so that every boundary checks here first, and the caller
/// gets an error instead of a rotation nobody asked for.
///
/// Each check_* returns the rule that the value breaks, or nothing; it neither allocates nor throws
/// when the value is good, so that it can run inside a loop over many rows. Each require_* throws
/// ConfigError "<name> = <value>: <rule>", e.g. "q_NB = [0, 0, 0, 0]: must be a unit quaternion,
/// | |q| - 1 | <= 1e-06 (norm 0)".

#include <optional>
#include <string>

#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// Largest | |q| - 1 | of a quaternion taken as a unit quaternion. A quaternion within it is a unit
/// quaternion up to rounding (float32 storage is about 1e-7, the renormalized state of a step far
/// less); the library normalizes it (q / |q|, as normalize_attitude and calc_R_from_q do). Anything
/// further off is not meant to be a rotation (a zero vector, a wrong layout, a slip of units), and
/// normalizing it would hide the mistake.
inline constexpr double kUnitQuaternionTolerance = 1e-6;

/// Largest |(R^T R - I)_ij| of a matrix taken as a rotation matrix, for the same reasons as
/// kUnitQuaternionTolerance. A matrix within it is used as given.
inline constexpr double kRotationMatrixTolerance = 1e-6;

/// The rule that the scalar-first quaternion (qw, qx, qy, qz) breaks: "must be finite", or "must be
/// a unit quaternion, | |q| - 1 | <= 1e-06 (norm 0)"; nothing when it is a finite unit quaternion
/// within kUnitQuaternionTolerance.
std::optional<std::string> check_unit_quaternion(const Vec4& q_wxyz);

/// The rule that R breaks: "must be finite", "must be orthonormal, |R^T R - I| <= 1e-06 (largest
/// deviation 3)" or "must be a proper rotation, det = +1 (det -1: a reflection)"; nothing when R is
/// a rotation matrix within kRotationMatrixTolerance.
std::optional<std::string> check_rotation_matrix(const Mat3& R);

/// The rule that a 3-2-1 Euler pitch angle (rad) breaks: "must be finite and in [-pi/2, pi/2]"
/// (pitch is defined there, as the scenario reader's euler_deg.pitch in [-90, 90]; a pitch beyond
/// it is most often degrees given as radians); nothing when it is good.
std::optional<std::string> check_pitch_rad(double pitch);

/// "[qw, qx, qy, qz]" in the shortest form that reads back ("[0, 0, 0, 0]"), for messages.
std::string format_quaternion(const Vec4& q_wxyz);
/// "[[r11, r12, r13], [r21, r22, r23], [r31, r32, r33]]", for messages.
std::string format_matrix(const Mat3& R);

/// Throws ConfigError "<name> = [qw, qx, qy, qz]: <rule>" unless check_unit_quaternion passes.
void require_unit_quaternion(const Vec4& q_wxyz, const std::string& name);
/// Throws ConfigError "<name> = [[...], ...]: <rule>" unless check_rotation_matrix passes.
void require_rotation_matrix(const Mat3& R, const std::string& name);

}  // namespace uavdyn
