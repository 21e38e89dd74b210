#include "uavdyn/sim/control_timeline.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "uavdyn/core/error.hpp"

namespace uavdyn {

namespace {

double& channel_of(Controls& u, ControlChannel c) {
  switch (c) {
    case ControlChannel::aileron:
      return u.aileron;
    case ControlChannel::rudder:
      return u.rudder;
    case ControlChannel::throttle:
      return u.throttle;
    case ControlChannel::flaps:
      return u.flaps;
    case ControlChannel::elevator:
      break;
  }
  return u.elevator;
}

double interpolate(const std::vector<double>& ts, const std::vector<double>& vs, double t) {
  if (t <= ts.front()) {
    return vs.front();
  }
  if (t >= ts.back()) {
    return vs.back();
  }
  const auto it = std::upper_bound(ts.begin(), ts.end(), t);
  const size_t i = static_cast<size_t>(it - ts.begin());
  const double dt = ts[i] - ts[i - 1], dv = vs[i] - vs[i - 1];
  if (std::isfinite(dt) && std::isfinite(dv)) {
    return vs[i - 1] + (t - ts[i - 1]) / dt * dv;
  }
  // Rows near +-1.8e308 (finite, so valid): their differences overflow; halved they do not, and
  // the blend of the two values stays between them (found by fuzzing: 0 * inf was NaN).
  const double w = (0.5 * t - 0.5 * ts[i - 1]) / (0.5 * ts[i] - 0.5 * ts[i - 1]);
  return vs[i - 1] * (1.0 - w) + vs[i] * w;
}

double increment(const ControlEvent& e, double t) {
  if (t < e.start) {
    return 0.0;
  }
  switch (e.kind) {
    case ControlEvent::Kind::step:
      return e.amplitude;
    case ControlEvent::Kind::doublet:
      if (t < e.start + 0.5 * e.duration) {
        return e.amplitude;
      }
      return t < e.start + e.duration ? -e.amplitude : 0.0;
    case ControlEvent::Kind::ramp:
      return e.amplitude * std::min(1.0, (t - e.start) / e.duration);
    case ControlEvent::Kind::table:
      break;
  }
  return 0.0;
}

}  // namespace

void ControlTimelineParams::validate(const std::string& prefix) const {
  const double base_values[] = {base.elevator, base.aileron, base.rudder, base.throttle, base.flaps};
  for (double v : base_values) {
    if (!std::isfinite(v)) {
      throw ConfigError(fmt::format("{}: every base command must be finite", prefix));
    }
  }
  for (size_t i = 0; i < events.size(); ++i) {
    const ControlEvent& e = events[i];
    const std::string at = fmt::format("{}.events[{}]", prefix, i);
    if (e.kind == ControlEvent::Kind::table) {
      if (e.times.size() < 2 || e.times.size() != e.values.size()) {
        throw ConfigError(fmt::format("{}: a table needs at least 2 points and as many values as times (got {} and {})",
                                      at, e.times.size(), e.values.size()));
      }
      for (size_t k = 0; k < e.times.size(); ++k) {
        if (!(std::isfinite(e.times[k]) && std::isfinite(e.values[k]))) {
          throw ConfigError(fmt::format("{}: point {} is not finite", at, k));
        }
        if (k > 0 && !(e.times[k] > e.times[k - 1])) {
          throw ConfigError(fmt::format("{}: time {} s at point {} does not increase", at, e.times[k], k));
        }
      }
      continue;
    }
    if (!(std::isfinite(e.start) && e.start >= 0.0)) {
      throw ConfigError(fmt::format("{}.start_s = {}: must be finite and >= 0", at, e.start));
    }
    if (!std::isfinite(e.amplitude)) {
      throw ConfigError(fmt::format("{}: the amplitude must be finite", at));
    }
    if (e.kind != ControlEvent::Kind::step && !(std::isfinite(e.duration) && e.duration > 0.0)) {
      throw ConfigError(fmt::format("{}.duration_s = {}: must be finite and > 0", at, e.duration));
    }
  }
}

ControlTimeline::ControlTimeline(const ControlTimelineParams& params) : params_(params) { params_.validate(); }

Controls ControlTimeline::at(double t) const {
  Controls u = params_.base;
  for (const ControlEvent& e : params_.events) {
    if (e.kind == ControlEvent::Kind::table) {
      channel_of(u, e.channel) = interpolate(e.times, e.values, t);
    }
  }
  for (const ControlEvent& e : params_.events) {
    if (e.kind != ControlEvent::Kind::table) {
      channel_of(u, e.channel) += increment(e, t);
    }
  }
  return u;
}

}  // namespace uavdyn
