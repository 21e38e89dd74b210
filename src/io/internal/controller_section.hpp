#pragma once
// The scenario key `controller` (src/io/controller_loader.cpp): a control law from a DAVE-ML file
// flown in the loop (docs/scenario_format.md, "A DAVE-ML controller").

#include "io/internal/yaml_reader.hpp"
#include "uavdyn/io/scenario.hpp"

namespace uavdyn::io_detail {

/// Reads the scenario's `controller` section into s.controller; s's loop, controls, initial trim,
/// simulation and sitl must be read already. Errors "<file>:<line>: controller...: <rule>": the
/// file's load errors, every name of `set`, `commands`, `cross_track` and `trim` checked against
/// the model (DavemlControllerParams::validate, DavemlLawTrimSpec::validate), and the sections it
/// cannot be flown with (autopilot, sensors, mission, controls, sitl, initial.trim with
/// controller.trim, the dp45 integrator).
void read_controller(const MapReader& r, Scenario& s);

}  // namespace uavdyn::io_detail
