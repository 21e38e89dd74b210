#pragma once
/// @file
/// The one stepping core of every fixed-step driver: simulate() with RK4, the Stepper that a
/// Python loop or a learning environment drives, and the drivers to come (the ensemble, the
/// autopilot loop, the SITL bridge). It owns what a run keeps from step to step: the state and its
/// time, the seeded turbulence noise, the step's held inputs, the derivative's scratch (with the
/// stages' expansion, Model::expand_about) and the flight condition at the end of the last step;
/// and it applies the stop rules, each once:
/// - nonfinite: the candidate state of the step has a NaN or an infinity; the state stays at the
///   start of the step;
/// - atmosphere_range: the height left the atmosphere model's valid range;
/// - ground: the height above the ellipsoid fell below `ground_height` during the step (when
///   `stop_at_ground`); the crossing time is found by bisection on a shortened RK4 step from the
///   start of the step (find_ground_crossing), and the state and time stop there.
/// The driver owns the time rule (which h, which time the step reaches) and the controls.
///
/// One step: with turbulence, six white-noise samples of variance 1/h are drawn from the run's
/// TurbulenceNoise and held over the step with the filters' coefficients of the step's start
/// (Model::calc_step_inputs); one rk4_step of Model::calc_derivative with the controls held; the
/// attitude quaternion renormalized (normalize_attitude); the flight condition at the step's end
/// at the settings' detail; then the stop checks. A step neither allocates nor does I/O (a stop
/// formats its message once).

#include <cstdint>
#include <string>

#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/env/turbulence_noise.hpp"
#include "uavdyn/sim/integrators.hpp"
#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/vocabulary/flight_condition.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"
#include "uavdyn/vocabulary/step_inputs.hpp"

namespace uavdyn {

/// How a run ended.
enum class StopReason {
  completed,           ///< reached the duration
  ground,              ///< h fell below ground_height; the last sample is at the crossing time
  nonfinite,           ///< the state or its derivative became NaN or infinite
  integrator_failure,  ///< the adaptive step fell below its floor
  atmosphere_range,    ///< h left the atmosphere model's valid range (US 1976: -5 km to 86 km)
  interrupted,         ///< the caller asked the run to stop (a signal: SIGINT, SIGTERM)
};

/// "completed", "ground", "nonfinite", "integrator_failure", "atmosphere_range", "interrupted".
const char* to_string(StopReason reason);

/// The stop messages, one wording for every driver and integrator.
/// "reached the ground (h < 0 m) at t = 1.234000 s"
std::string ground_stop_message(double ground_height, double t);
/// "h = 90000.0 m left the atmosphere model's valid range at t = 3 s"
std::string atmosphere_stop_message(double h, double t);
/// "the state became non-finite at t = 0.5 s (v_mps = nan)": the first non-finite entry of x.
std::string nonfinite_stop_message(const Model& model, const StateVector& x, double t);

/// Bisection on (t0, t1] for the first time the height falls below `ground`, given the state at
/// any time of the interval (`state_at(tau, x_out)`); 60 halvings reach the resolution of double.
/// Leaves the state at the returned time in x_out.
template <class StateAt>
double find_ground_crossing(const Model& model, double t0, double t1, double ground, StateAt&& state_at,
                            StateVector& x_out) {
  double lo = t0, hi = t1;
  for (int i = 0; i < 60 && hi - lo > 0.0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) {
      break;
    }
    state_at(mid, x_out);
    if (model.calc_flight_condition(mid, x_out, FlightConditionDetail::dynamics).geo.h < ground) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  state_at(hi, x_out);
  return hi;
}

/// Settings of a StepCore (the drivers validate them).
struct StepCoreSettings {
  bool stop_at_ground = true;  ///< stop when h < ground_height
  double ground_height = 0.0;  ///< height above the ellipsoid that ends the run (m)
  std::uint64_t seed = 1;      ///< seed of the turbulence noise
  /// Detail of the flight condition at the end of each step: stepping where only the core reads
  /// it (the turbulence's coefficients and the stop checks: simulate without a state-reading
  /// controller), full where the driver reports it (the Stepper).
  FlightConditionDetail detail = FlightConditionDetail::dynamics;
};

/// The stepping core (see the file doc). Holds a reference to the Model, which must outlive it.
class StepCore {
 public:
  StepCore(const Model& model, const StepCoreSettings& settings);

  /// Starts at (x0, t0) with the controls u: clears the stop and the step count, restarts the
  /// noise from the seed and computes the flight condition. Throws ConfigError when x0 does not
  /// have model().state_count() entries or t0 is not finite; its values are taken as given (the
  /// drivers check them: Stepper::reset, simulate()).
  void reset(const StateVector& x0, double t0, const Controls& u);

  /// One RK4 step of length h (s) with the controls u held over it; the new state's time is
  /// t_next (the driver's time rule: t0 + n h, or an output time that the step lands on). Then the
  /// stop checks. Throws ConfigError unless h is finite and > 0 and t_next finite. @return false
  /// when the run is stopped (by this step or before: then nothing happens).
  bool step(double h, double t_next, const Controls& u);

  /// Ends the run by a driver's own rule (interrupted, out of the atmosphere at the start).
  void stop(StopReason reason, std::string message);

  double t() const { return t_; }              ///< time of the current state (s)
  const StateVector& x() const { return x_; }  ///< current state
  long steps() const { return steps_; }        ///< steps taken since reset (a ground stop's counts)
  /// Flight condition of the current state, at the settings' detail, with the controls of the
  /// last step (of reset before the first).
  const FlightCondition& flight_condition() const { return fc_; }
  bool stopped() const { return stopped_; }
  StopReason reason() const { return reason_; }  ///< meaningful only when stopped()
  const std::string& message() const { return message_; }
  /// When the stop happened: t(), except after a nonfinite step, where the state stays at the
  /// start of the step and this is the time that the step would have reached.
  double stop_time() const { return stop_time_; }
  const Model& model() const { return model_; }
  const StepCoreSettings& settings() const { return settings_; }

 private:
  void stop_at(StopReason reason, double t, std::string message);

  const Model& model_;
  StepCoreSettings settings_;
  double t_ = 0.0;
  long steps_ = 0;
  StateVector x_;
  StateVector x_prev_;
  StateVector x_try_;
  Rk4Workspace ws_;
  TurbulenceNoise noise_;
  StepInputs inputs_;
  DerivativeData data_;
  FlightCondition fc_;
  bool stopped_ = false;
  StopReason reason_ = StopReason::completed;
  std::string message_;
  double stop_time_ = 0.0;
};

}  // namespace uavdyn
