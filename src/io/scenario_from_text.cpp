// Scenarios from YAML text: the reader of load_scenario (io_detail::read_scenario in
// scenario_loader.cpp) on a parsed string, with the text's name in every message.

#include "io/internal/sections.hpp"
#include "uavdyn/io/scenario_text.hpp"

namespace uavdyn {

Scenario load_scenario_from_string(const std::string& text, const std::string& name) {
  return io_detail::read_scenario(io_detail::make_root_value(io_detail::parse_yaml_text(text, name), name), name);
}

}  // namespace uavdyn
