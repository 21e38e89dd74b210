#include "uavdyn/sim/stepper.hpp"

#include <cmath>
#include <fmt/format.h>

#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/validate_controls.hpp"
#include "uavdyn/dynamics/validate_state.hpp"

namespace uavdyn {

StepperSettings StepperSettings::from(const SimSettings& sim) {
  StepperSettings s;
  s.step = sim.step;
  s.stop_at_ground = sim.stop_at_ground;
  s.ground_height = sim.ground_height;
  s.seed = sim.seed;
  return s;
}

void StepperSettings::validate(const std::string& prefix) const {
  if (!(std::isfinite(step) && step > 0.0)) {
    throw ConfigError(fmt::format("{}.step_s = {}: must be finite and > 0", prefix, step));
  }
  if (!(step >= kMinStep && step <= kMaxStep)) {
    throw ConfigError(fmt::format("{}.step_s = {}: must be in [{}, {}] s", prefix, step, kMinStep, kMaxStep));
  }
  if (!std::isfinite(ground_height)) {
    throw ConfigError(fmt::format("{}.min_h_m = {}: must be finite", prefix, ground_height));
  }
}

namespace {
StepCoreSettings core_settings(const StepperSettings& s) {
  StepCoreSettings c;
  c.stop_at_ground = s.stop_at_ground;
  c.ground_height = s.ground_height;
  c.seed = s.seed;
  c.detail = FlightConditionDetail::full;  // the flight condition the stepper reports
  return c;
}
}  // namespace

Stepper::Stepper(const Model& model, const StateVector& x0, const StepperSettings& settings, double t0)
    : model_(model), settings_(settings), core_(model, core_settings(settings)) {
  settings_.validate();
  reset(x0, t0);
}

void Stepper::reset(const StateVector& x0, double t0) {
  validate_state(model_, {x0.data(), static_cast<std::size_t>(x0.size())}, "stepper: ");
  if (!(std::isfinite(t0) && std::abs(t0) <= kMaxAbsTime)) {
    throw ConfigError(fmt::format("stepper: t0_s = {}: must be finite and in [-{}, {}] s", t0, kMaxAbsTime,
                                  kMaxAbsTime));
  }
  t0_ = t0;
  core_.reset(x0, t0, u_);
  const FlightCondition& fc = core_.flight_condition();
  if (fc.atmosphere.out_of_range) {
    core_.stop(StopReason::atmosphere_range,
               fmt::format("h = {:.1f} m is outside the atmosphere model's valid range at the start, t = {} s",
                           fc.geo.h, t0));
  }
}

void Stepper::set_controls(const Controls& u) {
  validate_controls(u, "stepper.controls");
  u_ = u;
}

bool Stepper::step() {
  // t0 + n h rather than an accumulated sum: no drift over long runs.
  const double h = settings_.step;
  return core_.step(h, t0_ + static_cast<double>(core_.steps() + 1) * h, u_);
}

long Stepper::step_many(long n) {
  long taken = 0;
  for (long i = 0; i < n && !core_.stopped(); ++i) {
    const long before = core_.steps();
    step();
    taken += core_.steps() - before;
  }
  return taken;
}

}  // namespace uavdyn
