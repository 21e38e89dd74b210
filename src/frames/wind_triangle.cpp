#include "uavdyn/frames/wind_triangle.hpp"

#include <algorithm>
#include <cmath>

#include "uavdyn/math/euler.hpp"

namespace uavdyn {

namespace {
double flight_path_angle(const Vec3& v_N) { return std::atan2(-v_N.z(), std::hypot(v_N.x(), v_N.y())); }
}  // namespace

AirData calc_air_data(const Vec3& v_AB_B) {
  AirData out;
  out.airspeed = v_AB_B.norm();
  if (out.airspeed > 0.0) {
    // atan(w/u) where u > 0 (every attached flight): the same angle as atan2 to an ulp of w/u, at
    // half of glibc's atan2 cost (this runs in every derivative evaluation).
    out.alpha = v_AB_B.x() > 0.0 ? std::atan(v_AB_B.z() / v_AB_B.x()) : std::atan2(v_AB_B.z(), v_AB_B.x());
    out.sin_beta = std::clamp(v_AB_B.y() / out.airspeed, -1.0, 1.0);
    out.beta = std::asin(out.sin_beta);
    // sqrt of the sum of squares: hypot's overflow protection is not needed for speeds.
    const double uw = std::sqrt(v_AB_B.x() * v_AB_B.x() + v_AB_B.z() * v_AB_B.z());
    out.cos_beta = uw / out.airspeed;
    if (uw > 0.0) {
      out.cos_alpha = v_AB_B.x() / uw;
      out.sin_alpha = v_AB_B.z() / uw;
    }
  }
  return out;
}

Vec3 calc_v_AB_B(double airspeed, double alpha, double beta) {
  const double cb = std::cos(beta);
  return airspeed * Vec3(std::cos(alpha) * cb, std::sin(beta), std::sin(alpha) * cb);
}

WindTriangle calc_wind_triangle(const Vec3& v_NB_N, const Vec3& v_NA_N, const Mat3& R_NB) {
  WindTriangle out;
  const Vec3 v_AB_N = v_NB_N - v_NA_N;  // ERRATA 10: V_a = V_g - V_w in one frame
  out.v_AB_B = R_NB.transpose() * v_AB_N;
  const AirData air = calc_air_data(out.v_AB_B);
  out.airspeed = air.airspeed;
  out.alpha = air.alpha;
  out.beta = air.beta;
  out.ground_speed = v_NB_N.norm();
  out.course = std::atan2(v_NB_N.y(), v_NB_N.x());
  out.gamma = flight_path_angle(v_NB_N);
  out.gamma_a = flight_path_angle(v_AB_N);
  out.heading = calc_euler_from_R_NB(R_NB).yaw;
  out.crab = wrap_pi(out.course - out.heading);
  return out;
}

}  // namespace uavdyn
