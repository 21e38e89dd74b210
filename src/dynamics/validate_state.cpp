#include "uavdyn/dynamics/validate_state.hpp"

#include <fmt/format.h>
#include <cmath>

#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/state.hpp"
#include "uavdyn/math/validate_rotation.hpp"

namespace uavdyn {

void validate_state(const Model& model, std::span<const double> x, std::string_view prefix) {
  if (x.size() != static_cast<std::size_t>(model.state_count())) {
    throw ConfigError(
        fmt::format("{}the state has {} entries, the model needs {}", prefix, x.size(), model.state_count()));
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      throw ConfigError(fmt::format("{}state[{}] ({}) = {}: must be finite", prefix, i, model.state_names()[i], x[i]));
    }
  }
  const std::size_t k = StateIndex::kQuaternion;
  const Vec4 q(x[k], x[k + 1], x[k + 2], x[k + 3]);
  if (const auto rule = check_unit_quaternion(q)) {
    throw ConfigError(fmt::format("{}state[{}..{}] (qw, qx, qy, qz) = {}: {}", prefix, StateIndex::kQuaternion,
                                  StateIndex::kQuaternion + 3, format_quaternion(q), *rule));
  }
}

}  // namespace uavdyn
