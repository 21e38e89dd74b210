#pragma once
/// @file
/// Scenarios from YAML text instead of a file: for programs that build a scenario in memory (the
/// Python package's scenario_from_dict) or receive it over a connection. Same schema, same rules
/// and the same messages as load_scenario (include/uavdyn/io/scenario.hpp,
/// docs/scenario_format.md), with `name` in the place of the file name.

#include <string>

#include "uavdyn/io/scenario.hpp"

namespace uavdyn {

/// Reads and validates a scenario from YAML text (one document).
/// @param text the YAML text of a scenario file
/// @param name what the messages call the text, in the place of a file name ("<dict>",
///        "mission.yaml"); also Scenario::file. A `vehicle:` file name is relative to the folder of
///        `name` (the current folder when `name` has none), exactly as for a file of that name.
/// Throws ConfigError "<name>:<line>: <key path>...: <rule>", the line counted in `text`.
Scenario load_scenario_from_string(const std::string& text, const std::string& name);

/// Reads and validates a vehicle (airframe) from YAML text: the schema, rules and messages of
/// load_vehicle (docs/scenario_format.md, "Vehicle file"), with `name` in the place of the file
/// name (also VehicleConfig::file). Throws ConfigError "<name>:<line>: <key path>...: <rule>".
VehicleConfig load_vehicle_from_string(const std::string& text, const std::string& name);

}  // namespace uavdyn
