// Checks of quaternions, DCMs and Euler pitch angles that come from outside the library.
#include "uavdyn/math/validate_rotation.hpp"

#include <fmt/format.h>
#include <cmath>

#include "uavdyn/core/error.hpp"

namespace uavdyn {

std::optional<std::string> check_unit_quaternion(const Vec4& q) {
  if (!q.allFinite()) {
    return std::string("must be finite");
  }
  const double norm = q.norm();
  if (!(std::abs(norm - 1.0) <= kUnitQuaternionTolerance)) {
    return fmt::format("must be a unit quaternion, | |q| - 1 | <= {} (norm {})", kUnitQuaternionTolerance, norm);
  }
  return std::nullopt;
}

std::optional<std::string> check_rotation_matrix(const Mat3& R) {
  if (!R.allFinite()) {
    return std::string("must be finite");
  }
  const double deviation = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (!(deviation <= kRotationMatrixTolerance)) {
    return fmt::format("must be orthonormal, |R^T R - I| <= {} (largest deviation {})", kRotationMatrixTolerance,
                       deviation);
  }
  const double det = R.determinant();
  if (!(det > 0.0)) {  // orthonormal: det is +-1 within the tolerance
    return fmt::format("must be a proper rotation, det = +1 (det {}: a reflection)", det);
  }
  return std::nullopt;
}

std::optional<std::string> check_pitch_rad(double pitch) {
  if (!(std::isfinite(pitch) && std::abs(pitch) <= kPi / 2.0)) {
    return std::string("must be finite and in [-pi/2, pi/2] (3-2-1 Euler pitch; degrees given as radians?)");
  }
  return std::nullopt;
}

std::string format_quaternion(const Vec4& q) { return fmt::format("[{}, {}, {}, {}]", q[0], q[1], q[2], q[3]); }

std::string format_matrix(const Mat3& R) {
  return fmt::format("[[{}, {}, {}], [{}, {}, {}], [{}, {}, {}]]", R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2),
                     R(2, 0), R(2, 1), R(2, 2));
}

void require_unit_quaternion(const Vec4& q, const std::string& name) {
  if (const auto rule = check_unit_quaternion(q)) {
    throw ConfigError(fmt::format("{} = {}: {}", name, format_quaternion(q), *rule));
  }
}

void require_rotation_matrix(const Mat3& R, const std::string& name) {
  if (const auto rule = check_rotation_matrix(R)) {
    throw ConfigError(fmt::format("{} = {}: {}", name, format_matrix(R), *rule));
  }
}

}  // namespace uavdyn
