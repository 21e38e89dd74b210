#pragma once
/// @file
/// The rule for control commands handed to the library from outside (the step API, a Python
/// Controls, a control function of simulate()): every command finite, the throttle in [0, 1], as
/// the scenario reader requires of `controls.throttle` (src/io/controls_loader.cpp). A surface
/// command may be any finite angle (rad): the control system saturates it at its actuator's limits
/// (ActuatorParams::min/max, control_system.hpp), as a real actuator does, and reports the
/// effective deflection in FlightCondition::deflections.

#include <optional>
#include <string>
#include <string_view>

#include "uavdyn/vocabulary/controls.hpp"

namespace uavdyn {

/// "must be finite"; nothing for a finite surface command (rad).
std::optional<std::string> check_surface_command(double rad);
/// "must be finite and in [0, 1]"; nothing for a throttle in [0, 1].
std::optional<std::string> check_throttle_command(double throttle);

/// Throws ConfigError "<prefix>.<field> = <value>: <rule>" for the first command that breaks its rule,
/// the fields named as in Python: elevator_rad, aileron_rad, rudder_rad, throttle, flaps_rad
/// (e.g. "stepper.controls.throttle = nan: must be finite and in [0, 1]"). Allocates nothing when
/// the commands are good (a control loop calls it every step).
void validate_controls(const Controls& u, std::string_view prefix = "controls");

}  // namespace uavdyn
