#pragma once
/// @file
/// The one mechanism for states beyond the 13 of the rigid body: a part of the model (the
/// actuators, the turbulence filters, the discrete gusts, a rotor, a sensor) declares its states
/// through this interface, and the Model lays the blocks out one after another in the state
/// vector. Names, rates, the trim's steady conditions, initial values and log columns then follow
/// from the interface, with no edits in the Model, the trim, the linearization or the logger.

#include <string>
#include <string_view>
#include <vector>

#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/vocabulary/flight_condition.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"
#include "uavdyn/vocabulary/step_inputs.hpp"

namespace uavdyn {

/// How a block's states behave in a steady flight, which decides the trim's conditions on them.
enum class TrimRule {
  steady,    ///< constant in a steady flight: the trim asks their rates to vanish (lags, filters, rotors)
  drifting,  ///< grow in a steady flight like a position (a gust's penetration distance): no condition
};

/// A part of the model with states of its own, or with log outputs of its own, or both.
///
/// A block is immutable after the model is assembled: it never keeps its states inside itself;
/// they live in the state vector at state_offset() (CONVENTIONS: model, state and computation kept
/// apart). Its inputs are the flight condition of the evaluation (t, position, attitude, air data,
/// effective deflections), the controls, the whole state vector and the step's held inputs
/// (StepInputs). Every method that runs in the derivative or the log writer must not allocate,
/// look up strings or do I/O; the name methods allocate and are for setup only.
///
/// Order of evaluation in Model::calc_derivative: the flight condition (which reads the actuator,
/// turbulence and gust states through their blocks; the actuators and the turbulence write their
/// rates in that same pass, which shares the mixed commands and the filter outputs), the forces,
/// the rigid-body equations, then calc_state_derivative of every other block with states, in
/// layout order.
class StateBlock {
 public:
  virtual ~StateBlock() = default;

  /// Short name, for logs and messages ("aero", "prop", "actuators", "turbulence").
  virtual std::string_view name() const = 0;

  /// Number of states (default none: a block with log outputs only).
  virtual int state_count() const { return 0; }
  /// Names of the states in layout order, with units ("act_elevator_rad", "rotor_speed_prop_radps");
  /// state_count() entries. Allocates.
  virtual std::vector<std::string> state_names() const { return {}; }

  /// Writes the rates of this block's states into xdot[state_offset() ...]. Called after the flight
  /// condition and the forces of the evaluation.
  /// @param fc the flight condition of the evaluation (at its t and x)
  /// @param u the control commands
  /// @param x the whole state vector
  /// @param in what the step holds beside the controls (turbulence noise and coefficients)
  /// @param xdot the whole derivative (units of each state per s)
  virtual void calc_state_derivative(const FlightCondition& fc, const Controls& u, const StateVector& x,
                                     const StepInputs& in, StateVector& xdot) const {
    (void)fc, (void)u, (void)x, (void)in, (void)xdot;
  }

  /// How the states behave in a steady flight (default: steady).
  virtual TrimRule trim_rule() const { return TrimRule::steady; }
  /// Sets the states in x to their steady values at fc and u, for initial conditions and trim
  /// guesses (default: leaves them as they are, e.g. turbulence filters at rest).
  virtual void settle_states(const FlightCondition& fc, const Controls& u, StateVector& x) const {
    (void)fc, (void)u, (void)x;
  }

  /// Number of the block's log columns beside its states (default none).
  virtual int output_count() const { return 0; }
  /// Their names, with units; output_count() entries. Allocates.
  virtual std::vector<std::string> output_names() const { return {}; }
  /// Writes output_names().size() values to out, at the flight condition fc of a logged sample and
  /// the state x. No allocation.
  virtual void calc_outputs(const FlightCondition& fc, const StateVector& x, double* out) const {
    (void)fc, (void)x, (void)out;
  }

  /// Index of the block's first state; set once by the Model that lays it out.
  void set_state_offset(int offset) { state_offset_ = offset; }
  int state_offset() const { return state_offset_; }

 private:
  int state_offset_ = -1;
};

}  // namespace uavdyn
