#include "uavdyn/loop/navigation.hpp"

#include <cmath>
#include <limits>

#include "loop/internal/fast_atan2.hpp"
#include "uavdyn/math/euler.hpp"

namespace uavdyn {

namespace {

/// The angles and the ground speed of TruthNavigationMode::exact.
void fill_angles_exact(const FlightCondition& fc, AutopilotInput& a) {
  const EulerAngles e = calc_euler_from_R_NB(fc.R_NB);
  const Vec3& v = fc.v_NB_N;
  a.phi = e.roll;
  a.theta = e.pitch;
  a.psi = e.yaw;
  a.chi = std::atan2(v.y(), v.x());
  a.groundspeed = std::hypot(v.x(), v.y());
}

/// Those of TruthNavigationMode::autopilot: calc_euler_from_R_NB's roll and pitch (gimbal lock
/// included) without the yaw, with fast_atan2 and sqrt for atan2 and hypot.
void fill_angles_fast(const FlightCondition& fc, AutopilotInput& a) {
  const Mat3& R = fc.R_NB;
  const Vec3& v = fc.v_NB_N;
  const double cos_pitch = std::sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0));
  a.theta = loop_detail::fast_atan2(-R(2, 0), cos_pitch);
  const double roll = loop_detail::fast_atan2(R(2, 1), R(2, 2));  // in [-pi, pi]: wrap_pi moves -pi only
  a.phi = cos_pitch < kGimbalLockCosPitch ? 0.0 : (roll > -kPi ? roll : wrap_pi(roll));
  a.psi = std::numeric_limits<double>::quiet_NaN();
  a.chi = loop_detail::fast_atan2(v.y(), v.x());
  a.groundspeed = std::sqrt(v.x() * v.x() + v.y() * v.y());
}

/// The truth's part of both solutions but the angles and the ground speed (set before).
inline void fill_from_truth(const ControllerInput& truth, NavigationSolution& out) {
  const FlightCondition& fc = *truth.fc;
  const Vec3& v = fc.v_NB_N;
  AutopilotInput& a = out.autopilot;
  a.t = truth.t;
  a.p = fc.w_IB_B.x();
  a.q = fc.w_IB_B.y();
  a.r = fc.w_IB_B.z();
  a.h = fc.geo.h;
  a.airspeed = fc.air.airspeed;
  a.beta = fc.air.beta;
  a.h_dot = -v.z();
  GuidanceInput& g = out.guidance;
  g.t = truth.t;
  g.p_N = fc.p_NoBo_N;
  g.chi = a.chi;
  g.groundspeed = a.groundspeed;
  g.airspeed = a.airspeed;
  g.wind_N = fc.v_NA_N;
}

}  // namespace

void TruthNavigation::update(const ControllerInput& truth, const SensorReadings* readings, NavigationSolution& out) {
  (void)readings;
  if (mode_ == TruthNavigationMode::autopilot) {
    fill_angles_fast(*truth.fc, out.autopilot);
  } else {
    fill_angles_exact(*truth.fc, out.autopilot);
  }
  fill_from_truth(truth, out);
}

void SensorNavigation::update(const ControllerInput& truth, const SensorReadings* readings, NavigationSolution& out) {
  fill_angles_exact(*truth.fc, out.autopilot);
  fill_from_truth(truth, out);  // attitude and sideslip: no sensor measures them alone
  if (readings == nullptr) {
    return;
  }
  const SensorReadings& s = *readings;
  AutopilotInput& a = out.autopilot;
  a.p = s.gyro_B_radps.x();
  a.q = s.gyro_B_radps.y();
  a.r = s.gyro_B_radps.z();
  a.h = s.baro_height_m;
  a.airspeed = s.indicated_airspeed_mps;
  if (!have_fix_ || s.gps_p_N_m != fix_p_N_) {  // a new fix
    crab_ = wrap_pi(s.gps_course_rad - a.psi);
    have_fix_ = true;
    fix_p_N_ = s.gps_p_N_m;
    t_fix_ = truth.t;
  }
  a.chi = wrap_pi(a.psi + crab_);
  a.groundspeed = s.gps_groundspeed_mps;
  a.h_dot = -s.gps_v_N_mps.z();
  GuidanceInput& g = out.guidance;
  g.p_N = s.gps_p_N_m + s.gps_v_N_mps * (truth.t - t_fix_);
  g.chi = a.chi;
  g.groundspeed = a.groundspeed;
  g.airspeed = a.airspeed;
  g.wind_N = Vec3::Zero();
}

}  // namespace uavdyn
