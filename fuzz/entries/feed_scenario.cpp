// Entry functions of the YAML readers: scenarios and airframes, each built into a Model.

#include <string>

#include "fuzz_entries.hpp"
#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_text.hpp"

namespace uavdyn::fuzz {

Outcome feed_scenario(std::string_view input) {
  try {
    const Scenario scenario = load_scenario_from_string(std::string(input), "fuzz.yaml");
    const Model model = build_model(scenario);
    return {true, ""};
  } catch (const ConfigError& e) {
    return {false, e.what()};
  }
}

Outcome feed_airframe(std::string_view input) {
  try {
    Scenario scenario;
    scenario.vehicle = load_vehicle_from_string(std::string(input), "fuzz.yaml");
    const Model model = build_model(scenario);
    return {true, ""};
  } catch (const ConfigError& e) {
    return {false, e.what()};
  }
}

}  // namespace uavdyn::fuzz
