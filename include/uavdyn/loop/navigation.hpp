#pragma once
/// @file
/// Navigation: what the guidance and the autopilot are told about the aircraft, made from the
/// truth and the sensors' readings. uavdyn has no state estimator; this is the place where a
/// user's estimator plugs into the loop (FlightLoop takes any Navigation).

#include "uavdyn/autopilot/autopilot.hpp"
#include "uavdyn/guidance/guidance.hpp"
#include "uavdyn/sensors/sensor_suite.hpp"
#include "uavdyn/sim/controller.hpp"

namespace uavdyn {

/// The navigation solution of one sample.
struct NavigationSolution {
  AutopilotInput autopilot;
  GuidanceInput guidance;
};

/// Turns the truth and the readings into the navigation solution. update() must not allocate.
class Navigation {
 public:
  virtual ~Navigation() = default;
  /// @param truth the true state at the sample (ControllerInput: t, x, full flight condition)
  /// @param readings the sensors' latest readings, or null without sensors
  virtual void update(const ControllerInput& truth, const SensorReadings* readings, NavigationSolution& out) = 0;
};

/// What TruthNavigation computes.
enum class TruthNavigationMode {
  /// Every field: the attitude from calc_euler_from_R_NB, the course std::atan2(v_E, v_N), the
  /// ground speed std::hypot(v_N, v_E).
  exact,
  /// What the bundled Autopilot reads, at about half the cost: no heading (psi is NaN); roll,
  /// pitch and course from an atan2 within 4 ulp of std::atan2 (src/loop/internal/fast_atan2.hpp)
  /// and the horizontal lengths as sqrt(a^2 + b^2) (within an ulp of hypot): the exact mode's
  /// values to a few ulp (tested). The FlightLoop's default truth navigation.
  autopilot,
};

/// The true state: attitude, rates, height, airspeed, sideslip, course and ground speed, position
/// and wind from the flight condition.
class TruthNavigation : public Navigation {
 public:
  explicit TruthNavigation(TruthNavigationMode mode = TruthNavigationMode::exact) : mode_(mode) {}
  void update(const ControllerInput& truth, const SensorReadings* readings, NavigationSolution& out) override;

 private:
  TruthNavigationMode mode_ = TruthNavigationMode::exact;
};

/// The sensors where they measure the quantity, with no estimator: body rates from the gyro,
/// height from the barometer, airspeed from the pitot (indicated); the attitude and the sideslip,
/// which no single sensor measures, from the truth (an ideal attitude estimator). The wind is not
/// known (zero).
///
/// Between the GPS's fixes (1 Hz by default, far slower than the course loop: its bandwidth is
/// about 2 rad/s, and a course held for a whole second puts a delay of ~0.5 s into that loop,
/// which then limit-cycles at its bank limit) the GPS's slow quantities are carried at the
/// navigation's rate by the fast ones, with no filter: the course is the heading plus the crab
/// angle of the last fix, chi = psi + (chi_gps - psi_fix) (wrapped to [-pi, pi]; the crab angle
/// changes only with the wind and the sideslip), and the position is dead-reckoned with the
/// fix's ground velocity, p = p_gps + v_gps (t - t_fix). Ground speed: the last fix's. A new fix
/// is recognized by a change of the GPS position.
class SensorNavigation : public Navigation {
 public:
  void update(const ControllerInput& truth, const SensorReadings* readings, NavigationSolution& out) override;

 private:
  bool have_fix_ = false;
  Vec3 fix_p_N_ = Vec3::Zero();  ///< the last fix's position (m, NED)
  double t_fix_ = 0.0;           ///< when it was seen (s)
  double crab_ = 0.0;            ///< chi_gps - psi at the fix (rad)
};

}  // namespace uavdyn
