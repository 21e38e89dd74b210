#pragma once
/// @file
/// A fixed-step simulation driven from outside, one RK4 step at a time: the caller (a Python
/// control loop, a learning environment, a hardware-in-the-loop bridge) sets the controls, takes
/// a step, reads the state and the flight condition, and decides the next controls.
///
/// Each step is a step of the stepping core (include/uavdyn/sim/step_core.hpp) that simulate()
/// with `integrator: rk4` also runs on: one rk4_step of Model::calc_derivative with the controls
/// held constant over the step, the attitude quaternion renormalized, and the core's stop rules
/// (ground, nonfinite, atmosphere_range) with their messages. The Stepper's time rule is
/// t = t0 + n h. With continuous turbulence, each step draws six white-noise samples of variance
/// 1/h from a TurbulenceNoise seeded with `seed` and holds them, with the filters' coefficients of
/// the step's start, over the step; reset() restarts the stream, so the same seed and steps give
/// the same gusts. The same steps from the same state as simulate() therefore give bit-identical
/// states (tests/unit/sim/test_stepper.cpp). There is no end time: the caller decides when to
/// stop. After a stop, step() does nothing until reset().
///
/// A step neither allocates nor does I/O (only the stop message of a nonfinite or atmosphere
/// stop is formatted, once).
///
/// Every input from the caller is checked where it enters, so that a bad value is an error that
/// names it rather than a run of garbage reported as good: the settings (StepperSettings::validate:
/// a step in [kMinStep, kMaxStep]), the state and time of reset() (finite, a unit attitude
/// quaternion, |t0| <= kMaxAbsTime) and the controls of set_controls() (finite, throttle in
/// [0, 1]). Each throws ConfigError and leaves the stepper as it was.

#include <array>
#include <cstdint>
#include <string>

#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/sim/simulator.hpp"
#include "uavdyn/sim/step_core.hpp"
#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/vocabulary/flight_condition.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"

namespace uavdyn {

/// Settings of a Stepper. Times in s, heights in m.
struct StepperSettings {
  /// Shortest accepted step (s): 1 us. Far below any use (the fastest actuator lags are about 10 ms)
  /// and still 10^6 steps per simulated second; shorter is a mistyped number, and below the
  /// resolution of t (t0 + n h) it would not advance the time at all.
  static constexpr double kMinStep = 1e-6;
  /// Longest accepted step (s): 10 s. The fastest modes of an aircraft (roll subsidence, short
  /// period) have time constants below 1 s, and RK4 is unstable for steps much beyond them; a
  /// longer step is a mistyped number (ms given as s), not a simulation.
  static constexpr double kMaxStep = 10.0;

  double step = 0.01;           ///< RK4 step (s), in [kMinStep, kMaxStep]; SimSettings::step
  bool stop_at_ground = true;   ///< stop when h < ground_height; SimSettings::stop_at_ground
  double ground_height = 0.0;   ///< height above the ellipsoid that ends the run (m), finite
  std::uint64_t seed = 1;       ///< seed of the turbulence noise; SimSettings::seed

  /// The stepper settings of a scenario's run settings (step, stop_at_ground, ground_height, seed).
  static StepperSettings from(const SimSettings& sim);

  /// Throws ConfigError naming `prefix`.<key>, the value and the rule ("stepper.step_s = 0: must be
  /// finite and > 0"; "stepper.step_s = 1000: must be in [1e-06, 10] s"; "stepper.min_h_m = nan:
  /// must be finite").
  void validate(const std::string& prefix = "stepper") const;
};

/// Fixed-step RK4 simulation advanced by the caller. Holds a reference to the Model, which must
/// outlive it.
class Stepper {
 public:
  /// Largest |t| (s) of a start time: 10^9 s (about 32 years). Beyond it the resolution of t
  /// (about 1e-7 s there) approaches the shortest step, and t0 + n h would stop advancing.
  static constexpr double kMaxAbsTime = 1e9;

  /// Validates the settings (ConfigError) and resets to x0 at t0.
  /// @param model the flight model (kept by reference)
  /// @param x0 initial state, model.state_count() entries in the layout of dynamics/state.hpp
  /// @param settings step and stop rules
  /// @param t0 initial time (s)
  Stepper(const Model& model, const StateVector& x0, const StepperSettings& settings, double t0 = 0.0);

  /// Restarts at x0 and t0 (s): clears the stop and the step count, restarts the turbulence noise
  /// from the seed, and keeps the controls. Throws ConfigError, and keeps the current run, when
  /// x0 does not have model().state_count() entries ("stepper: the state has 12 entries, the model
  /// needs 13"), an entry is not finite ("stepper: state[4] (v_mps) = nan: must be finite"), its
  /// attitude quaternion is not a unit quaternion within kUnitQuaternionTolerance
  /// (math/validate_rotation.hpp: "stepper: state[6..9] (qw, qx, qy, qz) = [0, 0, 0, 0]: must be a
  /// unit quaternion, ..."; one within it is used as given and normalized by the first step, as
  /// simulate() does), or t0 is not finite and within kMaxAbsTime. A state whose height is outside
  /// the atmosphere model's range is accepted but stops the run at once (reason atmosphere_range,
  /// step() does nothing), so that its flight condition is never reported as a good one.
  void reset(const StateVector& x0, double t0 = 0.0);

  /// Sets the controls held constant over the following steps. Throws ConfigError (and keeps the
  /// current controls) unless every command is finite and the throttle is in [0, 1]
  /// ("stepper.controls.throttle = 2: must be finite and in [0, 1]"), the rule of the scenario
  /// reader's `controls.throttle` (dynamics/validate_controls.hpp). A surface command beyond its
  /// actuator's limits is accepted and saturated there by the control system, as the scenario's
  /// own commands are; flight_condition().deflections shows the effective value after the next
  /// step.
  void set_controls(const Controls& u);
  const Controls& controls() const { return u_; }

  /// One RK4 step of settings().step with the current controls, then the stop checks.
  /// @return true when the step was taken and the run can go on; false when this step stopped the
  ///         run (ground, nonfinite, atmosphere_range) or the run had stopped before (then nothing
  ///         happens).
  bool step();

  /// Up to n steps, fewer when the run stops. @return the number of steps taken (a step that ended
  /// on the ground counts; one that went non-finite does not).
  long step_many(long n);

  double t() const { return core_.t(); }                ///< time of the current state (s)
  const StateVector& x() const { return core_.x(); }    ///< current state
  long steps() const { return core_.steps(); }          ///< steps taken since reset()
  bool stopped() const { return core_.stopped(); }      ///< a stop rule ended the run
  /// Why the run stopped; meaningful only when stopped().
  StopReason reason() const { return core_.reason(); }
  /// How the run stopped, simulate()'s sentence ("reached the ground (h < 0 m) at t = 1.234 s");
  /// empty while running.
  const std::string& message() const { return core_.message(); }

  /// Flight condition (full detail: position, attitude relative to the local NED, air data,
  /// atmosphere, wind, gravity, effective deflections) of the current state, computed at the end of
  /// each step with the controls held over that step (by reset(): with the current controls), as
  /// simulate() logs it; reading it costs nothing. set_controls() does not recompute it.
  const FlightCondition& flight_condition() const { return core_.flight_condition(); }

  const Model& model() const { return model_; }
  const StepperSettings& settings() const { return settings_; }

 private:
  const Model& model_;
  StepperSettings settings_;
  Controls u_;
  double t0_ = 0.0;
  StepCore core_;
};

}  // namespace uavdyn
