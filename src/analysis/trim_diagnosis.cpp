// The verdict on a trim: saturated controls, stall, impossible geometry, or the residual.

#include "analysis/internal/trim_diagnosis.hpp"

#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <string>

#include "uavdyn/frames/aero_frames.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn::internal {

namespace {

struct ControlCheck {
  TrimVariable variable;
  double command;
  double effective;
};

bool is_angle(TrimVariable v) { return v != TrimVariable::throttle; }

std::string show(TrimVariable v, double value) {
  return is_angle(v) ? fmt::format("{:.4g} deg", value * kDegPerRad) : fmt::format("{:.4g}", value);
}

std::string_view control_name(TrimVariable v) {
  switch (v) {
    case TrimVariable::elevator: return "elevator";
    case TrimVariable::aileron: return "aileron";
    case TrimVariable::rudder: return "rudder";
    case TrimVariable::throttle: return "throttle";
    default: return "flaps";
  }
}

/// The deflection that the control system makes of `command` on control v, the others as at p.
double effective(const Model& model, const TrimPoint& p, const TrimValues& values, TrimVariable v, double command) {
  TrimValues changed = values;
  changed[static_cast<int>(v)] = command;
  const Controls u = trim_controls(changed);
  StateVector x = p.state;
  model.control_system().init_states(u, x);  // lagged actuators settle at the limited command
  return deflection_of(model.control_system().calc_deflections(x, u), v);
}

/// The first free control at or beyond one of its limits: a small move of the command outwards
/// does not move the deflection.
std::optional<ControlCheck> find_saturated(const Model& model, const TrimSpec& spec, const TrimPoint& p,
                                           const TrimValues& values) {
  const ControlCheck checks[] = {
      {TrimVariable::throttle, p.controls.throttle, 0.0}, {TrimVariable::elevator, p.controls.elevator, 0.0},
      {TrimVariable::aileron, p.controls.aileron, 0.0},   {TrimVariable::rudder, p.controls.rudder, 0.0},
      {TrimVariable::flaps, p.controls.flaps, 0.0},
  };
  constexpr double h = 1e-7;
  for (ControlCheck c : checks) {
    if (!spec.is_free(c.variable)) {
      continue;
    }
    c.effective = effective(model, p, values, c.variable, c.command);
    const bool at_upper = effective(model, p, values, c.variable, c.command + h) - c.effective < 0.5 * h;
    const bool at_lower = c.effective - effective(model, p, values, c.variable, c.command - h) < 0.5 * h;
    if (at_upper || at_lower) {
      // Report the side the solver pushed against.
      c.command = at_upper && (!at_lower || c.command >= c.effective) ? std::max(c.command, c.effective + h)
                                                                       : std::min(c.command, c.effective - h);
      return c;
    }
  }
  return std::nullopt;
}

std::string saturation_message(const ControlCheck& c) {
  const bool upper = c.command > c.effective;  // find_saturated puts the command outside
  const std::string limit = fmt::format("{} limit {}", upper ? "upper" : "lower", show(c.variable, c.effective));
  if (c.variable == TrimVariable::throttle) {
    return upper ? fmt::format("throttle saturated at its {}: the flight needs more thrust than is available",
                               limit)
                 : fmt::format("throttle at its {}: even at idle the airframe gains speed on this flight path",
                               limit);
  }
  return fmt::format("{} saturated at its {}: the {} moment cannot be balanced", control_name(c.variable),
                     limit, c.variable == TrimVariable::elevator ? "pitching"
                            : c.variable == TrimVariable::aileron ? "rolling"
                            : c.variable == TrimVariable::rudder ? "yawing"
                                                                 : "flap");
}

/// The components' force along x_B (N) at the trim point with another throttle.
double calc_axial_force(const Model& model, const TrimPoint& p, double throttle) {
  Controls u = p.controls;
  u.throttle = throttle;
  StateVector x = p.state;
  model.settle_extra_states(0.0, u, x);
  const FlightCondition fc = model.calc_flight_condition(0.0, x, u, FlightConditionDetail::dynamics);
  return model.calc_total_wrench(fc, u, x).F_B.x();
}

/// True when no throttle near the trim point's gives less force along x_B: the propulsion is at
/// its least thrust (idle, or the most windmilling drag).
bool throttle_at_least_thrust(const Model& model, const TrimPoint& p) {
  const double here = calc_axial_force(model, p, p.controls.throttle);
  return here <= calc_axial_force(model, p, p.controls.throttle + 0.01) + 1e-9 &&
         here <= calc_axial_force(model, p, p.controls.throttle - 0.01) + 1e-9;
}

/// Lift (N): minus the z_W component of the components' force, at the trim variables v.
double calc_lift(const Model& model, const TrimSpec& spec, const TrimValues& v) {
  const TrimPoint p = make_trim_point(model, spec, v);
  const FlightCondition fc = model.calc_flight_condition(0.0, p.state, p.controls, FlightConditionDetail::dynamics);
  const Wrench w = model.calc_total_wrench(fc, p.controls, p.state);
  return -(calc_R_WB(fc.air.alpha, fc.air.beta) * w.F_B).z();
}

/// The stall: the first peak of the lift as alpha grows from 0 (the other variables as in v).
struct Stall {
  bool found = false;
  double alpha = 0.0;  ///< (rad)
  double lift = 0.0;   ///< (N)
};

Stall find_stall(const Model& model, const TrimSpec& spec, TrimValues v) {
  constexpr double kStep = 0.25 / kDegPerRad;
  auto lift_at = [&](int k) {
    v[static_cast<int>(TrimVariable::alpha)] = k * kStep;
    return calc_lift(model, spec, v);
  };
  double previous = lift_at(0);
  for (int k = 1; k * kStep < kPi / 2.0; ++k) {
    const double lift = lift_at(k);
    if (lift < previous) {
      return {true, (k - 1) * kStep, previous};
    }
    previous = lift;
  }
  return {};
}

/// The lift the flight needs (N): the weight's share across the path times the turn's load factor.
double required_lift(const Model& model, const TrimValues& v, double radius) {
  const double Va = v[static_cast<int>(TrimVariable::airspeed)];
  const double gamma = v[static_cast<int>(TrimVariable::gamma)];
  const double g = 9.80665;
  const double turn = std::isfinite(radius) ? Va * Va * std::cos(gamma) / (g * radius) : 0.0;
  return model.body().mass() * g * std::cos(gamma) * std::sqrt(1.0 + turn * turn);
}

bool finite(const Controls& u) {
  return std::isfinite(u.elevator) && std::isfinite(u.aileron) && std::isfinite(u.rudder) &&
         std::isfinite(u.throttle) && std::isfinite(u.flaps);
}

std::string largest_residual(const TrimResult& r) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < r.residual.size() && std::isfinite(r.residual[k]); ++i) {
    if (!std::isfinite(r.residual[i]) || std::abs(r.residual[i]) > std::abs(r.residual[k])) {
      k = i;  // a non-finite residual is the largest
    }
  }
  return fmt::format("{} = {:.3g}", r.residual_names[k], r.residual[k]);
}

}  // namespace

TrimVerdict diagnose_trim(const Model& model, const TrimSpec& spec, const TrimResult& result, const TrimPoint& point,
                          double tolerance, int solver_status) {
  const TrimValues& v = result.variables;
  const bool small = result.residual_norm <= tolerance && std::isfinite(result.residual_norm);
  if (!std::isfinite(result.residual_norm) || !point.state.allFinite() || !finite(point.controls)) {
    return {false, fmt::format("the model gives non-finite numbers at this flight condition ({}): no trim can be "
                               "found here; check the airframe's coefficients and the flight condition",
                               std::isfinite(result.residual_norm) ? std::string("a non-finite state or control")
                                                                   : largest_residual(result))};
  }
  const FlightCondition fc = model.calc_flight_condition(0.0, point.state, point.controls,
                                                         FlightConditionDetail::dynamics);
  if (fc.atmosphere.out_of_range) {
    return {false, fmt::format("h = {:.1f} m is outside the atmosphere model's valid range: the air there is "
                               "extrapolated, so no trim is reported",
                               fc.geo.h)};
  }
  if (!point.geometry_ok) {
    return {false, fmt::format("no pitch attitude gives the flight-path angle {:.4g} deg with this alpha, sideslip "
                               "and bank",
                               v[static_cast<int>(TrimVariable::gamma)] * kDegPerRad)};
  }
  if (std::abs(v[static_cast<int>(TrimVariable::roll)]) >= kPi / 2.0) {
    return {false, fmt::format("bank {:.4g} deg is beyond 90 deg: the turn of radius {:.4g} m is too tight for "
                               "this airspeed",
                               v[static_cast<int>(TrimVariable::roll)] * kDegPerRad, spec.radius)};
  }
  if (spec.is_free(TrimVariable::alpha)) {
    const double alpha = v[static_cast<int>(TrimVariable::alpha)];
    const Stall stall = find_stall(model, spec, v);
    if (stall.found && small && alpha > stall.alpha) {
      return {false, fmt::format("alpha {:.4g} deg is past the stall (the lift peaks at alpha {:.3g} deg): a "
                                 "post-stall equilibrium is not a trim",
                                 alpha * kDegPerRad, stall.alpha * kDegPerRad)};
    }
    const double needed = required_lift(model, v, spec.radius);
    if (stall.found && !small && stall.lift < needed) {
      return {false, fmt::format("below the stall speed: the most lift at {:.4g} m/s is {:.4g} N (at the stall, "
                                 "alpha {:.3g} deg), less than the {:.4g} N this flight needs",
                                 v[static_cast<int>(TrimVariable::airspeed)], stall.lift, stall.alpha * kDegPerRad,
                                 needed)};
    }
  }
  if (const auto sat = find_saturated(model, spec, point, v); sat && !small) {
    return {false, saturation_message(*sat)};
  }
  if (!small && spec.is_free(TrimVariable::throttle) && result.residual[0] > 0.0 &&
      throttle_at_least_thrust(model, point)) {
    return {false, fmt::format("throttle at its least thrust (throttle {:.3g}): even there the airframe gains speed "
                               "on this flight path",
                               point.controls.throttle)};
  }
  if (!small) {
    return {false, fmt::format("did not converge in {} iterations (solver status {}): the largest residual is {}",
                               result.iterations, solver_status, largest_residual(result))};
  }
  return {true, fmt::format("trimmed: largest residual {:.2g} after {} iterations", result.residual_norm,
                            result.iterations)};
}

}  // namespace uavdyn::internal
