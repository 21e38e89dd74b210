#include "uavdyn/sim/step_core.hpp"

#include <fmt/format.h>
#include <cmath>
#include <utility>
#include <vector>

#include "uavdyn/core/error.hpp"

namespace uavdyn {

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::completed:
      return "completed";
    case StopReason::ground:
      return "ground";
    case StopReason::nonfinite:
      return "nonfinite";
    case StopReason::integrator_failure:
      return "integrator_failure";
    case StopReason::atmosphere_range:
      return "atmosphere_range";
    case StopReason::interrupted:
      return "interrupted";
  }
  return "unknown";
}

std::string ground_stop_message(double ground_height, double t) {
  return fmt::format("reached the ground (h < {} m) at t = {:.6f} s", ground_height, t);
}

std::string atmosphere_stop_message(double h, double t) {
  return fmt::format("h = {:.1f} m left the atmosphere model's valid range at t = {} s", h, t);
}

std::string nonfinite_stop_message(const Model& model, const StateVector& x, double t) {
  const std::vector<std::string> names = model.state_names();
  Eigen::Index i = 0;
  while (i + 1 < x.size() && std::isfinite(x[i])) {
    ++i;
  }
  return fmt::format("the state became non-finite at t = {} s ({} = {})", t, names[static_cast<std::size_t>(i)], x[i]);
}

StepCore::StepCore(const Model& model, const StepCoreSettings& settings)
    : model_(model), settings_(settings), noise_(settings.seed), data_(model.make_data()) {}

void StepCore::reset(const StateVector& x0, double t0, const Controls& u) {
  if (x0.size() != model_.state_count()) {
    throw ConfigError(
        fmt::format("step core: the state has {} entries, the model needs {}", x0.size(), model_.state_count()));
  }
  if (!std::isfinite(t0)) {
    throw ConfigError(fmt::format("step core: t0_s = {}: must be finite", t0));
  }
  x_ = x0;
  x_prev_ = x0;
  t_ = t0;
  steps_ = 0;
  noise_ = TurbulenceNoise(settings_.seed);
  stopped_ = false;
  reason_ = StopReason::completed;
  message_.clear();
  stop_time_ = t0;
  data_.clear_expansion();  // a run's steps do not depend on what ran before it
  model_.expand_about(x_, data_);
  fc_ = model_.calc_flight_condition(t_, x_, u, settings_.detail);
}

void StepCore::stop_at(StopReason reason, double t, std::string message) {
  stopped_ = true;
  reason_ = reason;
  message_ = std::move(message);
  stop_time_ = t;
}

void StepCore::stop(StopReason reason, std::string message) { stop_at(reason, t_, std::move(message)); }

bool StepCore::step(double h, double t_next, const Controls& u) {
  if (stopped_) {
    return false;
  }
  if (!(std::isfinite(h) && h > 0.0 && std::isfinite(t_next))) {
    // A driver's mistake, never a numerical outcome: an error that names the values.
    throw ConfigError(fmt::format("step core: h = {} s to t = {} s: h must be finite and > 0, t finite", h, t_next));
  }
  if (model_.has_turbulence()) {
    // Held over the step: the noise drawn for its length, the coefficients of its start (fc_).
    model_.calc_step_inputs(fc_, noise_.draw(h), inputs_);
  }
  const auto f = [this, &u](double t, const StateVector& x, StateVector& xdot) {
    model_.calc_derivative(t, x, u, inputs_, xdot, &data_);
  };
  const double t_prev = t_;
  x_prev_ = x_;
  double t = t_;
  if (rk4_step(f, t, x_, h, ws_) != StepStatus::ok) {
    // The state stays at the start of the step; the message names the first non-finite entry of
    // the candidate state and the time it would have had.
    stop_at(StopReason::nonfinite, t_prev + h, nonfinite_stop_message(model_, ws_.x_tmp, t_prev + h));
    return false;
  }
  normalize_attitude(x_);
  ++steps_;
  t_ = t_next;
  model_.expand_about(x_, data_);  // for the next step's stages; the end's flight condition is exact
  fc_ = model_.calc_flight_condition(t_, x_, u, settings_.detail);
  if (fc_.atmosphere.out_of_range) {
    stop_at(StopReason::atmosphere_range, t_, atmosphere_stop_message(fc_.geo.h, t_));
    return false;
  }
  if (settings_.stop_at_ground && fc_.geo.h < settings_.ground_height) {
    const auto state_at = [&](double tau, StateVector& out) {
      out = x_prev_;
      double tt = t_prev;
      model_.expand_about(out, data_);
      rk4_step(f, tt, out, tau - t_prev, ws_);
      normalize_attitude(out);
    };
    t_ = find_ground_crossing(model_, t_prev, t_, settings_.ground_height, state_at, x_try_);
    x_ = x_try_;
    fc_ = model_.calc_flight_condition(t_, x_, u, settings_.detail);
    stop_at(StopReason::ground, t_, ground_stop_message(settings_.ground_height, t_));
    return false;
  }
  return true;
}

}  // namespace uavdyn
