#include "uavdyn/forces/propulsion.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "uavdyn/core/error.hpp"
#include "uavdyn/core/validate.hpp"

namespace uavdyn {

namespace {

void require_name(const std::string& name, const std::string& prefix) {
  if (name.empty()) {
    throw ConfigError(fmt::format("{}.name = \"\": must be non-empty", prefix));
  }
}
std::string format_vec(const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

constexpr double kTwoPi = 2.0 * kPi;
constexpr double kFourPiSquared = 4.0 * kPi * kPi;

/// Airframe wrench of a propulsion unit about Bo: F = T a, M_P = -spin Q_motor a + M_gyro.
Wrench make_wrench(const PropulsionMount& m, double thrust, double motor_torque, const Vec3& M_gyro_B) {
  Wrench w{thrust * m.axis_B, -static_cast<double>(m.spin) * motor_torque * m.axis_B + M_gyro_B};
  shift_to_cg(w, m.p_BoP_B);
  return w;
}

}  // namespace

void PropulsionMount::validate(const std::string& prefix) const {
  if (!p_BoP_B.allFinite()) {
    throw ConfigError(fmt::format("{}.position_m = {}: every component must be finite", prefix, format_vec(p_BoP_B)));
  }
  const double norm = axis_B.norm();
  if (!(axis_B.allFinite() && std::abs(norm - 1.0) <= kAxisNormTolerance)) {
    throw ConfigError(fmt::format("{}.thrust_axis = {}: must be a finite unit vector (|a| = {}, allowed 1 +- {})",
                                  prefix, format_vec(axis_B), norm, kAxisNormTolerance));
  }
  if (spin != 1 && spin != -1) {
    throw ConfigError(fmt::format("{}.spin = {}: must be +1 (right-handed about the axis) or -1", prefix, spin));
  }
}

// ------------------------------------------------------------------------------------------------
// SimplePropeller

void SimplePropellerParams::validate(const std::string& prefix) const {
  require_name(name, prefix);
  require_positive(S_prop, prefix + ".S_prop_m2");
  require_positive(C_prop, prefix + ".C_prop");
  require_positive(k_motor, prefix + ".k_motor_mps");
  require_non_negative(k_T_P, prefix + ".k_T_P_N_m_s2");
  require_non_negative(k_Omega, prefix + ".k_Omega_radps");
  mount.validate(prefix);
}

SimplePropeller::SimplePropeller(const SimplePropellerParams& params) : p_(params) { p_.validate(); }

PropulsionOperatingPoint SimplePropeller::calc_operating_point(const FlightCondition& fc) const {
  const double rho = fc.atmosphere.density;
  const double Va = fc.air.airspeed;
  const double dt = fc.deflections.throttle;
  const double exit_speed = p_.k_motor * dt;
  PropulsionOperatingPoint op;
  op.thrust = 0.5 * rho * p_.S_prop * p_.C_prop * (exit_speed * exit_speed - Va * Va);
  op.rotor_speed = p_.k_Omega * dt;
  op.torque = p_.k_T_P * op.rotor_speed * op.rotor_speed;
  op.motor_torque = op.torque;
  op.current = 0.0;
  return op;
}

Wrench SimplePropeller::calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const {
  (void)u, (void)x;
  const PropulsionOperatingPoint op = calc_operating_point(fc);
  return make_wrench(p_.mount, op.thrust, op.motor_torque, Vec3::Zero());
}

// ------------------------------------------------------------------------------------------------
// MotorPropeller

void MotorPropellerParams::validate(const std::string& prefix) const {
  require_name(name, prefix);
  require_positive(diameter, prefix + ".diameter_m");
  require_finite(C_T0, prefix + ".C_T0");
  require_finite(C_T1, prefix + ".C_T1");
  require_finite(C_T2, prefix + ".C_T2");
  require_positive(C_Q0, prefix + ".C_Q0");
  require_finite(C_Q1, prefix + ".C_Q1");
  require_finite(C_Q2, prefix + ".C_Q2");
  require_positive(kv_rpm_per_volt, prefix + ".kv_rpm_per_volt");
  require_positive(resistance, prefix + ".resistance_ohm");
  require_non_negative(no_load_current, prefix + ".no_load_current_A");
  if (!(cells >= 1)) {
    throw ConfigError(fmt::format("{}.cells = {}: must be >= 1", prefix, cells));
  }
  require_positive(cell_voltage, prefix + ".cell_voltage_V");
  if (rotor_dynamics) {
    if (!(std::isfinite(rotor_inertia) && rotor_inertia > 0.0)) {
      throw ConfigError(fmt::format("{}.rotor_inertia_kg_m2 = {}: must be finite and > 0 with rotor_dynamics", prefix,
                                    rotor_inertia));
    }
  } else {
    require_non_negative(rotor_inertia, prefix + ".rotor_inertia_kg_m2");
  }
  mount.validate(prefix);
}

MotorPropeller::MotorPropeller(const MotorPropellerParams& params) : p_(params) {
  p_.validate();
  K_V_ = 60.0 / (kTwoPi * p_.kv_rpm_per_volt);
  V_max_ = p_.cell_voltage * static_cast<double>(p_.cells);
  const double D = p_.diameter;
  const double D2 = D * D, D3 = D2 * D, D4 = D3 * D, D5 = D4 * D;
  T_WW_ = D4 * p_.C_T0 / kFourPiSquared;
  T_VW_ = D3 * p_.C_T1 / kTwoPi;
  T_VV_ = D2 * p_.C_T2;
  Q_WW_ = D5 * p_.C_Q0 / kFourPiSquared;
  Q_VW_ = D4 * p_.C_Q1 / kTwoPi;
  Q_VV_ = D3 * p_.C_Q2;
  K_V_over_R_ = K_V_ / p_.resistance;
}

std::vector<std::string> SimplePropeller::output_names() const {
  return {"thrust_" + p_.name + "_N", "torque_" + p_.name + "_Nm", "rotor_speed_" + p_.name + "_radps"};
}

void SimplePropeller::calc_outputs(const FlightCondition& fc, const StateVector& x, double* out) const {
  (void)x;
  const PropulsionOperatingPoint op = calc_operating_point(fc);
  out[0] = op.thrust;
  out[1] = op.torque;
  out[2] = op.rotor_speed;
}

std::vector<std::string> MotorPropeller::output_names() const {
  std::vector<std::string> names = {"thrust_" + p_.name + "_N", "torque_" + p_.name + "_Nm"};
  if (!p_.rotor_dynamics) {
    names.push_back("rotor_speed_" + p_.name + "_radps");
  }
  return names;
}

void MotorPropeller::calc_outputs(const FlightCondition& fc, const StateVector& x, double* out) const {
  const PropulsionOperatingPoint op = calc_operating_point(fc, x);
  out[0] = op.thrust;
  out[1] = op.torque;
  if (!p_.rotor_dynamics) {
    out[2] = op.rotor_speed;
  }
}

std::vector<std::string> MotorPropeller::state_names() const {
  if (!p_.rotor_dynamics) {
    return {};
  }
  return {"rotor_speed_" + p_.name + "_radps"};
}

double MotorPropeller::calc_rotor_speed_quasi_static(const FlightCondition& fc) const {
  const double rho = fc.atmosphere.density;
  const double Va = fc.air.airspeed;
  const double V_in = V_max_ * fc.deflections.throttle;
  const double K_Q = K_V_;
  // Q(Omega) - Q_motor(Omega) = a Omega^2 + b Omega + c (mavsim's coefficients):
  // a = rho D^5 C_Q0 / (4 pi^2), b = rho D^4 C_Q1 Va / (2 pi) + K_Q K_V / R,
  // c = rho D^3 C_Q2 Va^2 - K_Q V_in / R + K_Q i0.
  const double a = rho * Q_WW_;
  const double b = rho * Q_VW_ * Va + K_Q * K_V_over_R_;
  const double c = rho * Q_VV_ * Va * Va - K_V_over_R_ * V_in + K_Q * p_.no_load_current;
  const double disc = b * b - 4.0 * a * c;
  if (!(disc >= 0.0)) {
    return 0.0;  // no balance at any speed: the rotor stops (also catches NaN)
  }
  const double s = std::sqrt(disc);
  // Larger root without cancellation: for b > 0, (-b + s) / (2a) = -2c / (b + s).
  const double omega = b > 0.0 ? -2.0 * c / (b + s) : (s - b) / (2.0 * a);
  return std::max(omega, 0.0);
}

PropulsionOperatingPoint MotorPropeller::calc_operating_point_at(const FlightCondition& fc, double rotor_speed) const {
  const double rho = fc.atmosphere.density;
  const double Va = fc.air.airspeed;
  const double V_in = V_max_ * fc.deflections.throttle;
  const double W = rotor_speed;
  PropulsionOperatingPoint op;
  op.rotor_speed = W;
  // T = rho D^4 C_T0 W^2 / (4 pi^2) + rho D^3 C_T1 Va W / (2 pi) + rho D^2 C_T2 Va^2; Q alike
  op.thrust = rho * (T_WW_ * W * W + T_VW_ * Va * W + T_VV_ * Va * Va);
  op.torque = rho * (Q_WW_ * W * W + Q_VW_ * Va * W + Q_VV_ * Va * Va);
  op.current = (V_in - K_V_ * W) / p_.resistance;
  op.motor_torque = K_V_ * (op.current - p_.no_load_current);  // K_Q = K_V
  return op;
}

PropulsionOperatingPoint MotorPropeller::calc_operating_point(const FlightCondition& fc, const StateVector& x) const {
  if (p_.rotor_dynamics) {
    const double omega = x[state_offset()];
    PropulsionOperatingPoint op = calc_operating_point_at(fc, std::max(omega, 0.0));
    if (omega <= 0.0 && op.motor_torque < op.torque) {
      op.motor_torque = op.torque;  // held at rest by friction: no reverse rotation
    }
    return op;
  }
  PropulsionOperatingPoint op = calc_operating_point_at(fc, calc_rotor_speed_quasi_static(fc));
  // The torque balance holds by construction (the two torques differ by rounding only); at a
  // clamped Omega = 0 the rotor is held by friction. Either way the shaft passes the propeller's
  // torque to the airframe.
  op.motor_torque = op.torque;
  return op;
}

Wrench MotorPropeller::calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const {
  (void)u;
  const PropulsionOperatingPoint op = calc_operating_point(fc, x);
  Vec3 M_gyro_B = Vec3::Zero();
  if (p_.rotor_inertia > 0.0) {
    const Vec3 h_B = (p_.rotor_inertia * op.rotor_speed * static_cast<double>(p_.mount.spin)) * p_.mount.axis_B;
    M_gyro_B = -fc.w_IB_B.cross(h_B);
  }
  return make_wrench(p_.mount, op.thrust, op.motor_torque, M_gyro_B);
}

void MotorPropeller::calc_state_derivative(const FlightCondition& fc, const Controls& u, const StateVector& x,
                                           const StepInputs& in, StateVector& xdot) const {
  (void)u, (void)in;
  if (!p_.rotor_dynamics) {
    return;
  }
  const PropulsionOperatingPoint op = calc_operating_point(fc, x);
  xdot[state_offset()] = (op.motor_torque - op.torque) / p_.rotor_inertia;
}

void MotorPropeller::settle_states(const FlightCondition& fc, const Controls& u, StateVector& x) const {
  (void)u;
  if (p_.rotor_dynamics) {
    x[state_offset()] = calc_rotor_speed_quasi_static(fc);
  }
}

}  // namespace uavdyn
