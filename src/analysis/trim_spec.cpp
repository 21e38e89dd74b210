// The trim variables and the state of a trim's flight condition (no solving).

#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/internal/trim_point.hpp"
#include "uavdyn/analysis/trim.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/initial_condition.hpp"
#include "uavdyn/frames/wind_triangle.hpp"

namespace uavdyn {

std::string_view trim_variable_name(TrimVariable v) {
  switch (v) {
    case TrimVariable::airspeed: return "airspeed_mps";
    case TrimVariable::gamma: return "gamma_rad";
    case TrimVariable::alpha: return "alpha_rad";
    case TrimVariable::beta: return "beta_rad";
    case TrimVariable::roll: return "roll_rad";
    case TrimVariable::elevator: return "elevator_rad";
    case TrimVariable::aileron: return "aileron_rad";
    case TrimVariable::rudder: return "rudder_rad";
    case TrimVariable::throttle: return "throttle";
    case TrimVariable::flaps: return "flaps_rad";
  }
  return "?";
}

TrimSpec TrimSpec::steady(double airspeed, double gamma, double radius, TrimHold hold) {
  TrimSpec s;
  s.radius = radius;
  s.hold(TrimVariable::airspeed, airspeed);
  s.hold(TrimVariable::gamma, gamma);
  s.hold(TrimVariable::flaps, 0.0);
  s.release(TrimVariable::alpha, 0.05);
  s.release(TrimVariable::elevator, 0.0);
  s.release(TrimVariable::aileron, 0.0);
  s.release(TrimVariable::rudder, 0.0);
  s.release(TrimVariable::throttle, 0.5);
  const bool straight = !std::isfinite(radius);
  if (hold == TrimHold::roll || (hold == TrimHold::automatic && straight)) {
    s.hold(TrimVariable::roll, 0.0);
    s.release(TrimVariable::beta, 0.0);
  } else {
    s.hold(TrimVariable::beta, 0.0);
    // The coordinated-turn bank, tan(phi) = Va^2 cos(gamma) / (g R), as the first guess.
    const double bank = straight ? 0.0 : std::atan(airspeed * airspeed * std::cos(gamma) / (9.81 * radius));
    s.release(TrimVariable::roll, bank);
  }
  return s;
}

void TrimSpec::hold(TrimVariable v, double held_value) {
  value[static_cast<int>(v)] = held_value;
  free[static_cast<int>(v)] = false;
}

void TrimSpec::release(TrimVariable v, double guess) {
  value[static_cast<int>(v)] = guess;
  free[static_cast<int>(v)] = true;
}

int TrimSpec::free_count() const {
  return static_cast<int>(std::count(free.begin(), free.end(), true));
}

namespace internal {

Controls trim_controls(const TrimValues& v) {
  Controls u;
  u.elevator = v[static_cast<int>(TrimVariable::elevator)];
  u.aileron = v[static_cast<int>(TrimVariable::aileron)];
  u.rudder = v[static_cast<int>(TrimVariable::rudder)];
  u.throttle = v[static_cast<int>(TrimVariable::throttle)];
  u.flaps = v[static_cast<int>(TrimVariable::flaps)];
  return u;
}

double deflection_of(const Deflections& d, TrimVariable control) {
  switch (control) {
    case TrimVariable::elevator: return d.elevator;
    case TrimVariable::aileron: return d.aileron;
    case TrimVariable::rudder: return d.rudder;
    case TrimVariable::throttle: return d.throttle;
    default: return d.flaps;
  }
}

TrimPoint make_trim_point(const Model& model, const TrimSpec& spec, const TrimValues& v) {
  const double Va = v[static_cast<int>(TrimVariable::airspeed)];
  const double gamma = v[static_cast<int>(TrimVariable::gamma)];
  const double alpha = v[static_cast<int>(TrimVariable::alpha)];
  const double beta = v[static_cast<int>(TrimVariable::beta)];
  const double roll = v[static_cast<int>(TrimVariable::roll)];
  TrimPoint p;
  p.v_AB_B = calc_v_AB_B(Va, alpha, beta);
  // Pitch from the flight path: the down component of R_NB v_AB_B is -Va sin(gamma), i.e.
  // a sin(theta) - b cos(theta) = Va sin(gamma) with a = u_r, b = sin(phi) v_r + cos(phi) w_r.
  const double a = p.v_AB_B.x();
  const double b = std::sin(roll) * p.v_AB_B.y() + std::cos(roll) * p.v_AB_B.z();
  const double ratio = Va * std::sin(gamma) / std::hypot(a, b);
  p.geometry_ok = std::isfinite(ratio) && std::abs(ratio) <= 1.0;
  p.pitch = std::atan2(b, a) + std::asin(std::clamp(ratio, -1.0, 1.0));
  // The turn: the air-relative velocity turns at Va cos(gamma) / R about the local down axis.
  const double turn_rate = std::isfinite(spec.radius) ? Va * std::cos(gamma) / spec.radius : 0.0;
  const double sp = std::sin(p.pitch), cp = std::cos(p.pitch);
  p.w_NB_B = turn_rate * Vec3(-sp, std::sin(roll) * cp, std::cos(roll) * cp);

  InitialCondition ic;
  const Geodetic& origin = model.environment().earth.origin;
  if (model.environment().earth.kind == EarthKind::flat) {
    ic.position_kind = InitialCondition::Position::ned;
    ic.p_NoBo_N = Vec3(0.0, 0.0, origin.h - spec.h);
  } else {
    ic.position_kind = InitialCondition::Position::geodetic;
    ic.geodetic = Geodetic{origin.lat, origin.lon, spec.h};
  }
  ic.velocity_kind = InitialCondition::Velocity::air;
  ic.airspeed = Va;
  ic.alpha = alpha;
  ic.beta = beta;
  ic.euler = EulerAngles{roll, p.pitch, spec.yaw};
  ic.w_B = p.w_NB_B;
  ic.rates_frame = InitialCondition::RatesFrame::ned;
  p.controls = trim_controls(v);
  p.state = model.make_state(ic, p.controls);
  return p;
}

}  // namespace internal

StateVector make_trim_state(const Model& model, const TrimSpec& spec, const std::array<double, kTrimVariableCount>& variables) {
  return internal::make_trim_point(model, spec, variables).state;
}

}  // namespace uavdyn
