#pragma once
/// @file
/// The aircraft's sensors (Beard & McLain, chapter 7): accelerometer, rate gyro, magnetometer,
/// barometric altimeter, differential pressure (indicated airspeed) and GPS, each sampled at its
/// own rate from the true state, with its own error model (white noise, constant and random-walk
/// bias, scale factor; the GPS with a first-order Gauss-Markov position error and a latency) and
/// its own seeded noise stream, independent of the turbulence's. Equations and sources:
/// docs/models.md, "Sensors".
///
/// The readings are held between samples (zero-order hold), as an autopilot reads them.
/// sample() does not allocate, look up strings or do I/O.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/math/types.hpp"
#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/vocabulary/flight_condition.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"

namespace uavdyn {

/// The truth a sample is taken from: the flight condition (FlightConditionDetail::full) and the
/// accelerations that the flight condition does not hold.
struct SensorTruth {
  double t = 0.0;
  const FlightCondition* fc = nullptr;
  Vec3 specific_force_B = Vec3::Zero();  ///< non-gravitational force / mass at Bo, in B (m/s^2)
  Vec3 w_dot_IB_B = Vec3::Zero();        ///< angular acceleration relative to I, in B (rad/s^2)
};

/// Fills `out` at (t, x) with the controls u held over the step that ended at x (the forces the
/// accelerometer feels): fc must be the full flight condition of (t, x, u). One wrench
/// evaluation; no allocation. Without `angular_acceleration` w_dot_IB_B is left as it was (a
/// suite whose accelerometer sits at the CG does not read it: SensorSuite::reads_angular_acceleration).
void calc_sensor_truth(const Model& model, double t, const StateVector& x, const Controls& u,
                       const FlightCondition& fc, SensorTruth& out, bool angular_acceleration = true);

/// The latest reading of every sensor (held between its samples). Units in the names.
struct SensorReadings {
  Vec3 accel_B_mps2 = Vec3::Zero();     ///< specific force at the accelerometer, in B
  Vec3 gyro_B_radps = Vec3::Zero();     ///< body rates relative to I, in B
  Vec3 mag_B = Vec3::Zero();            ///< magnetic field in B (unit of the params: nT)
  double baro_pressure_pa = 0.0;        ///< static pressure
  double baro_height_m = 0.0;           ///< pressure height (the atmosphere model inverted)
  double diff_pressure_pa = 0.0;        ///< pitot minus static
  double indicated_airspeed_mps = 0.0;  ///< sqrt(2 dp / rho_0), rho_0 = 1.225 kg/m^3
  Vec3 gps_p_N_m = Vec3::Zero();        ///< position from the origin No, NED
  Vec3 gps_v_N_mps = Vec3::Zero();      ///< ground velocity, NED
  double gps_height_m = 0.0;            ///< height above the ellipsoid
  double gps_course_rad = 0.0;          ///< atan2(v_E, v_N)
  double gps_groundspeed_mps = 0.0;     ///< horizontal speed
};

/// Which sensors are fitted and their error models: defined in sensors/sensor_params.hpp.
struct SensorSuiteParams;

/// The sensors of one aircraft. Holds its own noise streams; one per run (not shared between
/// threads).
class SensorSuite {
 public:
  /// `model` gives the atmosphere (for the barometric height); the suite keeps a copy of it.
  SensorSuite(const SensorSuiteParams& params, const Model& model);
  ~SensorSuite();
  SensorSuite(SensorSuite&&) noexcept;
  SensorSuite& operator=(SensorSuite&&) noexcept;

  /// Restarts the noise streams from `seed` (each sensor's stream derived from it and its own
  /// index, independent of the turbulence's), draws the initial biases, and takes every sensor's
  /// first sample from truth0.
  void reset(std::uint64_t seed, const SensorTruth& truth0);
  /// Samples every sensor whose sample time has come (t >= its next sample time) from `truth`;
  /// the others keep their last reading.
  void sample(const SensorTruth& truth);
  /// Whether sample() at t reads the truth's accelerations (specific_force_B, and w_dot_IB_B when
  /// reads_angular_acceleration()): the accelerometer is fitted and due at t. When false, a
  /// SensorTruth with only t and fc set samples the same readings, so a caller may skip
  /// calc_sensor_truth's wrench.
  bool reads_forces(double t) const;
  /// Whether the accelerometer reads w_dot_IB_B (it is fitted off the CG: the lever-arm terms).
  bool reads_angular_acceleration() const;
  const SensorReadings& readings() const;

  /// Log columns: every reading, with units ("accel_x_mps2", ..., "gps_course_deg").
  int output_count() const;
  std::vector<std::string> output_names() const;
  void calc_outputs(double* out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavdyn
