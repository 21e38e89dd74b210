#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "uavdyn/core/error.hpp"
#include "uavdyn/core/limits.hpp"
#include "uavdyn/sim/simulator.hpp"

namespace uavdyn {

namespace {
void require_positive(double v, const std::string& prefix, const char* key) {
  if (!(std::isfinite(v) && v > 0.0)) {
    throw ConfigError(fmt::format("{}.{} = {}: must be finite and > 0", prefix, key, v));
  }
}
}  // namespace

void SimSettings::validate(const std::string& prefix) const {
  require_positive(duration, prefix, "duration_s");
  require_positive(step, prefix, "step_s");
  require_positive(rtol, prefix, "rtol");
  require_positive(atol, prefix, "atol");
  if (!(std::isfinite(output_interval) && output_interval > 0.0)) {
    throw ConfigError(fmt::format(
        "{}.output_interval = {} s: must be finite and > 0 (in a scenario file: output.rate_hz = 1 / output_interval)",
        prefix, output_interval));
  }
  // Resource limits (uavdyn/core/limits.hpp), checked before the run: a mistyped step or rate must
  // not run for days or fill the disk.
  if (integrator == IntegratorKind::rk4) {
    const double steps = duration / std::min(step, output_interval);
    if (steps > kMaxRunSteps) {
      throw ConfigError(fmt::format(
          "{}.step_s = {}: duration_s / step_s = {:.3g} RK4 steps, more than the limit of {:.0e} steps per run "
          "(the limit keeps a mistyped step from running for days; docs/limits.md)",
          prefix, step, steps, kMaxRunSteps));
    }
  }
  if (const double rows = duration / output_interval; rows > kMaxLogRows) {
    throw ConfigError(fmt::format(
        "{}.output_interval = {} s: duration_s / output_interval = {:.3g} log rows, more than the limit of {:.0e} "
        "rows per run (the limit keeps a mistyped rate from filling the disk; docs/limits.md; in a scenario file: "
        "output.rate_hz = 1 / output_interval)",
        prefix, output_interval, rows, kMaxLogRows));
  }
  if (!std::isfinite(ground_height)) {
    throw ConfigError(fmt::format("{}.stop.min_h_m = {}: must be finite", prefix, ground_height));
  }
}

}  // namespace uavdyn
