#pragma once
/// @file
/// From control commands to the effective deflections the force models see: the mixer (commands
/// to physical surfaces), the actuators (limits and first-order lag, as extra states) and the
/// de-mixer (surfaces back to elevator, aileron and rudder equivalents). docs/models.md,
/// "Controls and actuators".

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/vocabulary/state_block.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"

namespace uavdyn {

/// How the commands reach the physical surfaces.
enum class MixerKind {
  conventional,  ///< elevator, aileron, rudder, flaps: one surface each
  elevon,        ///< flying wing: right = elevator - aileron, left = elevator + aileron (rudder unused)
  vtail,         ///< V-tail: right = elevator + rudder, left = elevator - rudder
};

/// One actuator: position limits, rate limit and a first-order lag.
///   d(delta)/dt = clamp((clamp(cmd, min, max) - delta) / time_constant, -rate_limit, rate_limit)
/// With time_constant = 0 the actuator has no state: delta = clamp(cmd, min, max).
struct ActuatorParams {
  double min = -1e300;               ///< lower limit (rad, or 0..1 for the throttle); key min_deg / min
  double max = 1e300;                ///< upper limit; key max_deg / max
  double rate_limit = 1e300;         ///< (rad/s, or 1/s); key rate_limit_dps / rate_limit_per_s
  double time_constant = 0.0;        ///< lag (s), >= 0; key time_constant_s

  /// Throws ConfigError naming `prefix`.<key>: min < max, finite limits where given, rate > 0,
  /// time_constant finite and >= 0.
  void validate(const std::string& prefix) const;
};

/// Parameters of the control system of an airframe.
struct ControlSystemParams {
  MixerKind mixer = MixerKind::conventional;
  /// Actuators, in the order of the mixer's surfaces (see surface_names()):
  /// conventional: elevator, aileron, rudder, flaps; elevon: elevon_right, elevon_left;
  /// vtail: ruddervator_right, ruddervator_left, aileron, flaps. The throttle comes last in all.
  std::vector<ActuatorParams> actuators = {{}, {}, {}, {}, {0.0, 1.0}};

  /// Throws ConfigError when the number of actuators does not fit the mixer, or an actuator is bad.
  void validate(const std::string& prefix = "controls") const;
};

/// Names of the physical surfaces of a mixer, throttle last ("elevator", ..., "throttle").
std::vector<std::string> surface_names(MixerKind mixer);

/// The control system, built once and immutable: the state block of the actuators. Its states are
/// the positions of the actuators that have a lag (time_constant > 0), in surface order, starting
/// at state_offset(); they settle at the limited commands (TrimRule::steady).
class ControlSystem final : public StateBlock {
 public:
  static constexpr int kMaxSurfaces = 5;

  explicit ControlSystem(const ControlSystemParams& params = {});

  std::string_view name() const override { return "actuators"; }
  int state_count() const override { return state_count_; }
  /// "act_<surface>_rad" (or "act_throttle") for each lagged actuator.
  std::vector<std::string> state_names() const override;

  /// Effective deflections from the state (lagged actuators) and the commands (the others).
  Deflections calc_deflections(const StateVector& x, const Controls& u) const;
  /// Actuator rates into xdot.
  void calc_state_derivative(const StateVector& x, const Controls& u, StateVector& xdot) const;
  /// Both at once, with the commands mixed once: the effective deflections into d, and the
  /// actuator rates into xdot (the derivative evaluation's form; equal to the two calls).
  void calc_deflections_and_rates(const StateVector& x, const Controls& u, Deflections& d, StateVector& xdot) const;
  /// The block's form of the actuator rates (reads only x and u).
  void calc_state_derivative(const FlightCondition& fc, const Controls& u, const StateVector& x,
                             const StepInputs& in, StateVector& xdot) const override;
  /// Initial actuator states: each at its limited command (a settled actuator).
  void init_states(const Controls& u, StateVector& x) const;
  /// The block's form of init_states.
  void settle_states(const FlightCondition& fc, const Controls& u, StateVector& x) const override;

  const ControlSystemParams& params() const { return params_; }

 private:
  /// Surface commands (mixer applied), limited, throttle last.
  std::array<double, kMaxSurfaces> mix(const Controls& u) const;
  /// Deflections of the mixer's surfaces s (throttle last) as elevator, aileron, rudder equivalents.
  Deflections demix(const std::array<double, kMaxSurfaces>& s) const;
  /// Rate of lagged actuator i at position `delta` under the limited command `cmd`.
  double actuator_rate(std::size_t i, double cmd, double delta) const {
    return std::clamp((cmd - delta) * inv_tau_[i], -rate_limit_[i], rate_limit_[i]);
  }

  ControlSystemParams params_;
  int n_ = 0;                                   // surfaces including the throttle
  std::array<int, kMaxSurfaces> state_index_{};  // -1 for an actuator without lag, and past n_
  std::array<double, kMaxSurfaces> min_{};       // actuator limits, -inf / +inf past n_
  std::array<double, kMaxSurfaces> max_{};
  std::array<double, kMaxSurfaces> inv_tau_{};     // 1 / time_constant of the lagged actuators
  std::array<double, kMaxSurfaces> rate_limit_{};  // their rate limits
  int state_count_ = 0;
};

}  // namespace uavdyn
