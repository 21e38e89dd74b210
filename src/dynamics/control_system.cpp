#include "uavdyn/dynamics/control_system.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "uavdyn/core/error.hpp"

namespace uavdyn {

void ActuatorParams::validate(const std::string& prefix) const {
  if (std::isnan(min) || std::isnan(max) || !(min < max)) {
    throw ConfigError(fmt::format("{}: min = {}, max = {}: need min < max", prefix, min, max));
  }
  if (!(rate_limit > 0.0)) {
    throw ConfigError(fmt::format("{}.rate_limit = {}: must be > 0", prefix, rate_limit));
  }
  if (!(std::isfinite(time_constant) && time_constant >= 0.0)) {
    throw ConfigError(fmt::format("{}.time_constant_s = {}: must be finite and >= 0", prefix, time_constant));
  }
}

std::vector<std::string> surface_names(MixerKind mixer) {
  switch (mixer) {
    case MixerKind::elevon:
      return {"elevon_right", "elevon_left", "throttle"};
    case MixerKind::vtail:
      return {"ruddervator_right", "ruddervator_left", "aileron", "flaps", "throttle"};
    case MixerKind::conventional:
      break;
  }
  return {"elevator", "aileron", "rudder", "flaps", "throttle"};
}

void ControlSystemParams::validate(const std::string& prefix) const {
  const std::vector<std::string> names = surface_names(mixer);
  if (actuators.size() != names.size()) {
    throw ConfigError(fmt::format("{}: the mixer needs {} actuators, got {}", prefix, names.size(), actuators.size()));
  }
  for (size_t i = 0; i < names.size(); ++i) {
    actuators[i].validate(prefix + "." + names[i]);
  }
}

ControlSystem::ControlSystem(const ControlSystemParams& params) : params_(params) {
  params_.validate();
  n_ = static_cast<int>(params_.actuators.size());
  min_.fill(-std::numeric_limits<double>::infinity());  // surfaces past n_ stay 0
  max_.fill(std::numeric_limits<double>::infinity());
  for (int i = 0; i < n_; ++i) {
    min_[static_cast<size_t>(i)] = params_.actuators[static_cast<size_t>(i)].min;
    max_[static_cast<size_t>(i)] = params_.actuators[static_cast<size_t>(i)].max;
  }
  state_index_.fill(-1);  // also past n_, where the fixed-count loops below find no actuator
  for (int i = 0; i < n_; ++i) {
    const ActuatorParams& a = params_.actuators[static_cast<size_t>(i)];
    state_index_[static_cast<size_t>(i)] = a.time_constant > 0.0 ? state_count_++ : -1;
    if (a.time_constant > 0.0) {
      inv_tau_[static_cast<size_t>(i)] = 1.0 / a.time_constant;
      rate_limit_[static_cast<size_t>(i)] = a.rate_limit;
    }
  }
}

std::vector<std::string> ControlSystem::state_names() const {
  const std::vector<std::string> names = surface_names(params_.mixer);
  std::vector<std::string> out;
  for (int i = 0; i < n_; ++i) {
    if (state_index_[static_cast<size_t>(i)] >= 0) {
      const std::string& n = names[static_cast<size_t>(i)];
      out.push_back(n == "throttle" ? "act_throttle" : "act_" + n + "_rad");
    }
  }
  return out;
}

std::array<double, ControlSystem::kMaxSurfaces> ControlSystem::mix(const Controls& u) const {
  // Each surface limited as it is mixed (no array written and read back).
  const auto lim = [this](std::size_t i, double c) { return std::clamp(c, min_[i], max_[i]); };
  switch (params_.mixer) {
    case MixerKind::elevon:
      return {lim(0, u.elevator - u.aileron), lim(1, u.elevator + u.aileron), lim(2, u.throttle), 0.0, 0.0};
    case MixerKind::vtail:
      return {lim(0, u.elevator + u.rudder), lim(1, u.elevator - u.rudder), lim(2, u.aileron), lim(3, u.flaps),
              lim(4, u.throttle)};
    case MixerKind::conventional:
      break;
  }
  return {lim(0, u.elevator), lim(1, u.aileron), lim(2, u.rudder), lim(3, u.flaps), lim(4, u.throttle)};
}

Deflections ControlSystem::demix(const std::array<double, kMaxSurfaces>& s) const {
  Deflections d;
  switch (params_.mixer) {
    case MixerKind::conventional:
      d = {s[0], s[1], s[2], s[4], s[3]};
      break;
    case MixerKind::elevon:  // right = e - a, left = e + a
      d.elevator = 0.5 * (s[0] + s[1]);
      d.aileron = 0.5 * (s[1] - s[0]);
      d.throttle = s[2];
      break;
    case MixerKind::vtail:  // right = e + r, left = e - r
      d.elevator = 0.5 * (s[0] + s[1]);
      d.rudder = 0.5 * (s[0] - s[1]);
      d.aileron = s[2];
      d.flaps = s[3];
      d.throttle = s[4];
      break;
  }
  return d;
}

Deflections ControlSystem::calc_deflections(const StateVector& x, const Controls& u) const {
  std::array<double, kMaxSurfaces> s = mix(u);
  for (size_t i = 0; i < kMaxSurfaces; ++i) {  // a fixed count: unrolled, s stays in registers
    const int k = state_index_[i];
    if (k >= 0) {
      s[i] = x[state_offset() + k];
    }
  }
  return demix(s);
}

void ControlSystem::calc_state_derivative(const StateVector& x, const Controls& u, StateVector& xdot) const {
  if (state_count_ > 0) {
    Deflections unused;
    calc_deflections_and_rates(x, u, unused, xdot);
  }
}

void ControlSystem::calc_deflections_and_rates(const StateVector& x, const Controls& u, Deflections& d,
                                               StateVector& xdot) const {
  std::array<double, kMaxSurfaces> s = mix(u);  // the limited commands, then the deflections
  for (size_t i = 0; i < kMaxSurfaces; ++i) {   // a fixed count: unrolled, s stays in registers
    const int k = state_index_[i];
    if (k >= 0) {
      const double delta = x[state_offset() + k];
      xdot[state_offset() + k] = actuator_rate(i, s[i], delta);
      s[i] = delta;
    }
  }
  d = demix(s);
}

void ControlSystem::calc_state_derivative(const FlightCondition& fc, const Controls& u, const StateVector& x,
                                          const StepInputs& in, StateVector& xdot) const {
  (void)fc, (void)in;
  calc_state_derivative(x, u, xdot);
}

void ControlSystem::settle_states(const FlightCondition& fc, const Controls& u, StateVector& x) const {
  (void)fc;
  init_states(u, x);
}

void ControlSystem::init_states(const Controls& u, StateVector& x) const {
  const std::array<double, kMaxSurfaces> cmd = mix(u);
  for (int i = 0; i < n_; ++i) {
    const int k = state_index_[static_cast<size_t>(i)];
    if (k >= 0) {
      x[state_offset() + k] = cmd[static_cast<size_t>(i)];
    }
  }
}

}  // namespace uavdyn
