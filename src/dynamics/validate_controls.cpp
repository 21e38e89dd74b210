// The rule for control commands handed to the library from outside.
#include "uavdyn/dynamics/validate_controls.hpp"

#include <fmt/format.h>
#include <cmath>

#include "uavdyn/core/error.hpp"

namespace uavdyn {

std::optional<std::string> check_surface_command(double rad) {
  if (!std::isfinite(rad)) {
    return std::string("must be finite");
  }
  return std::nullopt;
}

std::optional<std::string> check_throttle_command(double throttle) {
  if (!(std::isfinite(throttle) && throttle >= 0.0 && throttle <= 1.0)) {
    return std::string("must be finite and in [0, 1]");
  }
  return std::nullopt;
}

void validate_controls(const Controls& u, std::string_view prefix) {
  const struct {
    const char* name;
    double value;
    bool throttle;
  } fields[] = {{"elevator_rad", u.elevator, false},
                {"aileron_rad", u.aileron, false},
                {"rudder_rad", u.rudder, false},
                {"throttle", u.throttle, true},
                {"flaps_rad", u.flaps, false}};
  for (const auto& f : fields) {
    if (const auto rule = f.throttle ? check_throttle_command(f.value) : check_surface_command(f.value)) {
      throw ConfigError(fmt::format("{}.{} = {}: {}", prefix, f.name, f.value, *rule));
    }
  }
}

}  // namespace uavdyn
