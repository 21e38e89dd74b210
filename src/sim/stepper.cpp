#include "uavdyn/sim/stepper.hpp"

#include <cmath>
#include <fmt/format.h>
#include <utility>
#include <vector>

#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/state.hpp"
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

Stepper::Stepper(const Model& model, const StateVector& x0, const StepperSettings& settings, double t0)
    : model_(model), settings_(settings), noise_source_(settings.seed) {
  settings_.validate();
  reset(x0, t0);
}

void Stepper::reset(const StateVector& x0, double t0) {
  validate_state(model_, {x0.data(), static_cast<std::size_t>(x0.size())}, "stepper: ");
  if (!(std::isfinite(t0) && std::abs(t0) <= kMaxAbsTime)) {
    throw ConfigError(fmt::format("stepper: t0_s = {}: must be finite and in [-{}, {}] s", t0, kMaxAbsTime,
                                  kMaxAbsTime));
  }
  x_ = x0;
  x_prev_ = x0;
  t0_ = t0;
  t_ = t0;
  steps_ = 0;
  noise_source_ = TurbulenceNoise(settings_.seed);
  workspace_ = DerivativeWorkspace{};
  stopped_ = false;
  reason_ = StopReason::completed;
  message_.clear();
  fc_ = model_.calc_flight_condition(t_, x_, u_, FlightConditionDetail::full);
  if (fc_.atmosphere.out_of_range) {
    stop_(StopReason::atmosphere_range,
          fmt::format("h = {:.1f} m is outside the atmosphere model's valid range at the start, t = {} s", fc_.geo.h,
                      t_));
  }
}

void Stepper::set_controls(const Controls& u) {
  validate_controls(u, "stepper.controls");
  u_ = u;
}

void Stepper::stop_(StopReason reason, std::string message) {
  stopped_ = true;
  reason_ = reason;
  message_ = std::move(message);
}

bool Stepper::step() {
  if (stopped_) {
    return false;
  }
  const Controls& u = u_;
  const auto f = [this, &u](double t, const StateVector& x, StateVector& xdot) {
    model_.calc_derivative(t, x, u, workspace_, xdot);
  };
  const double h = settings_.step;
  if (model_.has_turbulence()) {
    workspace_.turbulence.start_step(noise_source_.draw(h));  // held over the step, as simulate() does
  }
  const double t_prev = t_;
  x_prev_ = x_;
  double t = t_;
  if (rk4_step(f, t, x_, h, ws_) != StepStatus::ok) {
    // As simulate(): the state stays at the start of the step; the message names the first
    // non-finite component of the candidate state and the time it would have had.
    const std::vector<std::string> names = model_.state_names();
    Eigen::Index i = 0;
    while (i < ws_.x_tmp.size() && std::isfinite(ws_.x_tmp[i])) {
      ++i;
    }
    stop_(StopReason::nonfinite, fmt::format("the state became non-finite at t = {} s ({} = {})", t_prev + h,
                                             names[static_cast<size_t>(i)], ws_.x_tmp[i]));
    return false;
  }
  normalize_attitude(x_);
  ++steps_;
  // t0 + n h rather than an accumulated sum (integrators.hpp): no drift over long runs.
  t_ = t0_ + static_cast<double>(steps_) * h;
  fc_ = model_.calc_flight_condition(t_, x_, u_, FlightConditionDetail::full);
  if (fc_.atmosphere.out_of_range) {
    stop_(StopReason::atmosphere_range,
          fmt::format("h = {:.1f} m left the atmosphere model's valid range at t = {} s", fc_.geo.h, t_));
    return false;
  }
  if (settings_.stop_at_ground && fc_.geo.h < settings_.ground_height) {
    // Bisection on (t_prev, t] with a shortened RK4 step from the start of the step: the rule of
    // find_ground_crossing in simulator.cpp (internal there, so repeated here; the test compares
    // the two), 60 halvings reach the resolution of double.
    StateVector x_try;
    const auto state_at = [&](double tau, StateVector& out) {
      out = x_prev_;
      double tt = t_prev;
      rk4_step(f, tt, out, tau - t_prev, ws_);
      normalize_attitude(out);
    };
    double lo = t_prev, hi = t_;
    for (int i = 0; i < 60 && hi - lo > 0.0; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) {
        break;
      }
      state_at(mid, x_try);
      if (model_.calc_flight_condition(mid, x_try, FlightConditionDetail::dynamics).geo.h < settings_.ground_height) {
        hi = mid;
      } else {
        lo = mid;
      }
    }
    state_at(hi, x_try);
    x_ = x_try;
    t_ = hi;
    fc_ = model_.calc_flight_condition(t_, x_, u_, FlightConditionDetail::full);
    stop_(StopReason::ground,
          fmt::format("reached the ground (h < {} m) at t = {:.6f} s", settings_.ground_height, t_));
    return false;
  }
  return true;
}

long Stepper::step_many(long n) {
  long taken = 0;
  for (long i = 0; i < n && !stopped_; ++i) {
    const long before = steps_;
    step();
    taken += steps_ - before;
  }
  return taken;
}

}  // namespace uavdyn
