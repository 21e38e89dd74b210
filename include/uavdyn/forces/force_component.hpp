#pragma once
/// @file
/// The interface of a force and moment model (aerodynamics, a propeller, later landing gear).
/// A component is built once from validated parameters and is immutable: it computes its wrench at
/// its own point and returns it shifted to Bo. A component with dynamics of its own (actuator lag,
/// motor speed) declares extra states; it never keeps them inside itself (CONVENTIONS).

#include <string>
#include <string_view>
#include <vector>

#include "uavdyn/dynamics/controls.hpp"
#include "uavdyn/dynamics/flight_condition.hpp"
#include "uavdyn/dynamics/state_vector.hpp"
#include "uavdyn/forces/wrench.hpp"

namespace uavdyn {

class ForceComponent {
 public:
  virtual ~ForceComponent() = default;

  /// Short name used in logs ("aero", "prop1").
  virtual std::string_view name() const = 0;

  /// Force and moment about Bo, in B. Must not allocate, look up strings or do I/O.
  /// @param fc the flight condition at this time
  /// @param u the control commands
  /// @param x the whole state vector (extra states at the offset given by set_state_offset)
  virtual Wrench calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const = 0;

  /// Number of extra states this component declares (default none).
  virtual int state_count() const { return 0; }
  /// Names of the extra states, with units.
  virtual std::vector<std::string> state_names() const { return {}; }
  /// Writes the derivatives of this component's states into xdot (default none).
  virtual void calc_state_derivative(const FlightCondition& fc, const Controls& u, const StateVector& x,
                                     StateVector& xdot) const {
    (void)fc, (void)u, (void)x, (void)xdot;
  }

  /// Sets this component's extra states in x to their steady values at fc and u (for initial
  /// conditions and trim guesses; default: leaves them as they are).
  virtual void init_states(const FlightCondition& fc, const Controls& u, StateVector& x) const {
    (void)fc, (void)u, (void)x;
  }
  /// Index of this component's first extra state; set once when the model is assembled.
  void set_state_offset(int offset) { state_offset_ = offset; }
  int state_offset() const { return state_offset_; }

 private:
  int state_offset_ = -1;
};

}  // namespace uavdyn
