#pragma once
/// @file
/// The interface of a force and moment model (aerodynamics, a propeller, later landing gear).

#include <string_view>

#include "uavdyn/forces/wrench.hpp"
#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/vocabulary/flight_condition.hpp"
#include "uavdyn/vocabulary/state_block.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"

namespace uavdyn {

/// A force and moment model: one part of the airframe (its aerodynamics, a propulsion unit) that
/// computes its wrench at its own point and returns it shifted to Bo, in B.
///
/// Inputs: the flight condition of the evaluation (position, attitude, air data, atmosphere and
/// the effective deflections after the mixer and the actuators), the control commands and the
/// state vector. Output: a Wrench about Bo in B (gravity is not a component: the rigid-body
/// equations add it). A component is built once from validated parameters and is immutable.
///
/// A component is a StateBlock: one with dynamics of its own (a rotor's speed) declares states,
/// their rates, their steady values and its log outputs (thrust, torque) through that interface,
/// and never keeps them inside itself (CONVENTIONS). The Model lays the components' states out
/// after the actuators', the turbulence's and the gusts' and sums the wrenches in component order.
class ForceComponent : public StateBlock {
 public:
  /// Force and moment about Bo, in B. Must not allocate, look up strings or do I/O.
  /// @param fc the flight condition at this time
  /// @param u the control commands
  /// @param x the whole state vector (own states at state_offset())
  virtual Wrench calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const = 0;
};

}  // namespace uavdyn
