#pragma once
/// @file
/// The rule for a state vector handed to the library from outside (the step API's reset, Python's
/// calc_derivative and linearize): the model's number of entries, each finite, the attitude a unit
/// quaternion within kUnitQuaternionTolerance (uavdyn/math/validate_rotation.hpp).

#include <span>
#include <string_view>

#include "uavdyn/dynamics/model.hpp"

namespace uavdyn {

/// Throws ConfigError "<prefix>the state has N entries, the model needs M",
/// "<prefix>state[i] (<name>) = <value>: must be finite" or "<prefix>state[6..9] (qw, qx, qy, qz)
/// = [...]: must be a unit quaternion ..." (prefix e.g. "stepper: "). Takes the numbers as a span,
/// so that a caller checks them before it copies them into a StateVector (whose inline storage
/// holds at most kMaxStates entries).
void validate_state(const Model& model, std::span<const double> x, std::string_view prefix = "");

}  // namespace uavdyn
