#include "uavdyn/loop/navigation.hpp"

#include <cmath>
#include <limits>

#include "uavdyn/math/euler.hpp"

namespace uavdyn {

namespace {

/// Roll and pitch of R_NB as calc_euler_from_R_NB (math/euler.cpp) computes them, bit for bit
/// (tested), without the yaw's atan2.
void calc_roll_pitch(const Mat3& R, double& roll, double& pitch) {
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  pitch = std::atan2(-R(2, 0), cos_pitch);
  roll = cos_pitch < kGimbalLockCosPitch ? 0.0 : wrap_pi(std::atan2(R(2, 1), R(2, 2)));
}

/// The truth's part of both solutions; psi only `with_heading` (NaN otherwise).
void fill_from_truth(const ControllerInput& truth, bool with_heading, NavigationSolution& out) {
  const FlightCondition& fc = *truth.fc;
  const Vec3& v = fc.v_NB_N;
  AutopilotInput& a = out.autopilot;
  a.t = truth.t;
  if (with_heading) {
    const EulerAngles e = calc_euler_from_R_NB(fc.R_NB);
    a.phi = e.roll;
    a.theta = e.pitch;
    a.psi = e.yaw;
  } else {
    calc_roll_pitch(fc.R_NB, a.phi, a.theta);
    a.psi = std::numeric_limits<double>::quiet_NaN();
  }
  a.chi = std::atan2(v.y(), v.x());
  a.p = fc.w_IB_B.x();
  a.q = fc.w_IB_B.y();
  a.r = fc.w_IB_B.z();
  a.h = fc.geo.h;
  a.airspeed = fc.air.airspeed;
  a.beta = fc.air.beta;
  a.groundspeed = std::hypot(v.x(), v.y());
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
  fill_from_truth(truth, heading_, out);
}

void SensorNavigation::update(const ControllerInput& truth, const SensorReadings* readings, NavigationSolution& out) {
  fill_from_truth(truth, true, out);  // attitude and sideslip: no sensor measures them alone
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
