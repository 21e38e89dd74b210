#pragma once
/// @file
/// Propulsion components: a propeller driven by an electric motor, as two models of Beard &
/// McLain's Aerosonde:
///  - `SimplePropeller`: the throttle-to-thrust model of "Small Unmanned Aircraft: Theory and
///    Practice" (2012), eq. 4.18 and Appendix E;
///  - `MotorPropeller`: the propeller and DC motor model of McLain's propeller addendum, as the
///    current book simulator implements it (randybeard/mavsim_public, chap4 `forces_moments` /
///    `motor_thrust_torque`), with the rotor speed either from the quasi-static torque balance or,
///    optionally, as a state of its own.
///
/// Both compute the thrust T along the thrust axis a_B and the propeller torque Q at the
/// propeller's point P, apply to the airframe the force T a_B and the torque reaction
/// -spin Q_motor a_B (plus, for a spinning rotor with inertia, the gyroscopic moment), and move the
/// wrench to Bo. Equations, signs and sources: docs/models.md, "Propulsion".

#include <string>
#include <string_view>
#include <vector>

#include "uavdyn/forces/force_component.hpp"

namespace uavdyn {

/// Where a propulsion unit sits and which way it turns (common to both models).
struct PropulsionMount {
  /// Position of the propeller hub P from the CG Bo, in B (m); key position_m.
  Vec3 p_BoP_B = Vec3::Zero();
  /// Unit vector of the thrust direction in B (-); key thrust_axis. Default +x_B (a tractor
  /// propeller on the centre line).
  Vec3 axis_B = Vec3::UnitX();
  /// +1: the propeller turns right-handed about axis_B (clockwise seen from behind for a tractor
  /// along +x_B), -1: left-handed; key spin.
  int spin = 1;

  /// Throws ConfigError naming `prefix`.position_m (finite), .thrust_axis (finite, |a| = 1 within
  /// kAxisNormTolerance), .spin (+1 or -1).
  void validate(const std::string& prefix) const;

  /// Allowed deviation of |axis_B| from 1 (-), loose enough for axes typed with 6-7 digits.
  static constexpr double kAxisNormTolerance = 1e-6;
};

/// The state of a propulsion unit at one evaluation, for logs and for the wrench. All scalars
/// refer to the thrust axis; signs are the sources' (Beard & McLain, mavsim).
struct PropulsionOperatingPoint {
  /// Thrust T along axis_B (N); negative when the propeller brakes (windmilling at low throttle).
  double thrust = 0.0;
  /// Aerodynamic torque of the propeller Q (N m), the torque the shaft must supply: positive when
  /// the propeller absorbs power, negative when the air drives it. mavsim's Q_p.
  double torque = 0.0;
  /// Torque of the motor on the rotor (N m); equals `torque` in the quasi-static models. The
  /// airframe carries its reaction, -spin motor_torque axis_B.
  double motor_torque = 0.0;
  /// Rotor speed Omega >= 0 (rad/s), the magnitude; the direction is spin axis_B.
  double rotor_speed = 0.0;
  /// Motor current i (A); 0 in SimplePropeller, which has no electric model.
  double current = 0.0;
};

// ------------------------------------------------------------------------------------------------
// Beard & McLain (2012), eq. 4.18

/// Parameters of the 2012 book's propeller model; defaults: the Aerosonde of Appendix E, Table E.1.
struct SimplePropellerParams {
  std::string name = "prop";  ///< component name in logs (non-empty); key name
  double S_prop = 0.2027;     ///< propeller disc area S_prop (m^2); key S_prop_m2
  double C_prop = 1.0;        ///< propeller efficiency coefficient C_prop (-); key C_prop
  double k_motor = 80.0;      ///< exit speed per unit throttle k_motor (m/s); key k_motor_mps
  double k_T_P = 0.0;         ///< torque constant k_T_P (N m s^2/rad^2); key k_T_P_N_m_s2
  double k_Omega = 0.0;       ///< rotor speed per unit throttle k_Omega (rad/s); key k_Omega_radps
  PropulsionMount mount;      ///< position, axis, spin

  /// Throws ConfigError naming `prefix`.<key>: name non-empty; S_prop, C_prop, k_motor finite
  /// and > 0; k_T_P, k_Omega finite and >= 0; the mount (PropulsionMount::validate).
  void validate(const std::string& prefix = "vehicle.propulsion") const;
};

/// The 2012 book's model (Beard & McLain, Small Unmanned Aircraft, 2012, eq. 4.18; torque in
/// the moment equation l, Appendix E): with delta_t = fc.deflections.throttle (0..1), Va the
/// airspeed and rho the density,
///
///     T     = 1/2 rho S_prop C_prop ((k_motor delta_t)^2 - Va^2)     (momentum-theory form)
///     Q     = k_T_P (k_Omega delta_t)^2,   Omega = k_Omega delta_t
///     F_B   = T axis_B,   M_P = -spin Q axis_B,   M_Bo = M_P + p_BoP_B x F_B
///
/// With the defaults (axis +x_B, spin +1) this is the book's fx += T, l += -k_T_P (k_Omega dt)^2.
/// T < 0 when Va > k_motor delta_t (the model's drag of a slow propeller). Stateless.
class SimplePropeller final : public ForceComponent {
 public:
  /// Validates the parameters (throws ConfigError).
  explicit SimplePropeller(const SimplePropellerParams& params);

  std::string_view name() const override { return p_.name; }
  Wrench calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const override;

  /// Thrust, torque and rotor speed at fc (airspeed, density, throttle); what calc_wrench uses.
  PropulsionOperatingPoint calc_operating_point(const FlightCondition& fc) const;

  /// thrust_<name>_N, torque_<name>_Nm, rotor_speed_<name>_radps (calc_operating_point).
  int output_count() const override { return 3; }
  std::vector<std::string> output_names() const override;
  void calc_outputs(const FlightCondition& fc, const StateVector& x, double* out) const override;

  const SimplePropellerParams& params() const { return p_; }

 private:
  SimplePropellerParams p_;
};

// ------------------------------------------------------------------------------------------------
// McLain's propeller addendum / mavsim

/// Parameters of the motor and propeller model; defaults: mavsim's Aerosonde
/// (mavsim_public/mavsim_python/parameters/aerosonde_parameters.py: 20-in propeller, KV 145
/// RPM/V, 0.042 ohm, 1.5 A, 12 cells).
struct MotorPropellerParams {
  std::string name = "prop";  ///< component name in logs and in the state name (non-empty); key name
  double diameter = 0.508;    ///< propeller diameter D (m); key diameter_m
  /// Thrust coefficient C_T(J) = C_T2 J^2 + C_T1 J + C_T0 (-); keys C_T0, C_T1, C_T2.
  double C_T0 = 0.09357, C_T1 = -0.06044, C_T2 = -0.1079;
  /// Torque coefficient C_Q(J) = C_Q2 J^2 + C_Q1 J + C_Q0 (-); keys C_Q0 (> 0), C_Q1, C_Q2.
  double C_Q0 = 0.00523, C_Q1 = 0.00497, C_Q2 = -0.01664;
  /// Motor velocity constant KV as on data sheets (RPM/V); key kv_rpm_per_volt. The model uses
  /// K_V = 60 / (2 pi KV) (V s/rad) and K_Q = K_V (N m/A).
  double kv_rpm_per_volt = 145.0;
  double resistance = 0.042;     ///< motor winding resistance R (ohm); key resistance_ohm
  double no_load_current = 1.5;  ///< no-load current i0 (A), >= 0; key no_load_current_A
  int cells = 12;                ///< battery cells in series (>= 1); key cells
  double cell_voltage = 3.7;     ///< voltage per cell (V); key cell_voltage_V
  /// Rotor speed as a state of its own (true) or from the quasi-static torque balance (false,
  /// mavsim); key rotor_dynamics.
  bool rotor_dynamics = false;
  /// Polar moment of inertia of the rotor (propeller, hub, motor rotor) about its axis
  /// (kg m^2), >= 0, > 0 with rotor_dynamics; key rotor_inertia_kg_m2. When > 0 the gyroscopic
  /// moment of the spinning rotor is applied to the airframe in both modes.
  double rotor_inertia = 0.0;
  PropulsionMount mount;  ///< position, axis, spin

  /// Throws ConfigError naming `prefix`.<key>: name non-empty; diameter, kv, resistance,
  /// cell_voltage, C_Q0 finite and > 0; the other coefficients finite; no_load_current finite and
  /// >= 0; cells >= 1; rotor_inertia finite and >= 0, and > 0 with rotor_dynamics; the mount.
  void validate(const std::string& prefix = "vehicle.propulsion") const;
};

/// McLain's propeller and DC motor model (mavsim_public chap4 `motor_thrust_torque`). With
/// delta_t = fc.deflections.throttle (0..1), Va the airspeed, rho the density, n = Omega / (2 pi)
/// and the advance ratio J = Va / (n D) = 2 pi Va / (Omega D):
///
///     T = rho n^2 D^4 C_T(J) = rho D^4 C_T0 Omega^2 / (4 pi^2) + rho D^3 C_T1 Va Omega / (2 pi) + rho D^2 C_T2 Va^2
///     Q = rho n^2 D^5 C_Q(J) = rho D^5 C_Q0 Omega^2 / (4 pi^2) + rho D^4 C_Q1 Va Omega / (2 pi) + rho D^3 C_Q2 Va^2
///     V_in = cells cell_voltage delta_t,   i = (V_in - K_V Omega) / R,   Q_motor = K_Q (i - i0)
///
/// (the expanded forms have no division by Omega, so Omega = 0 is allowed). Rotor speed:
///  - quasi-static (default, mavsim): Q_motor = Q, i.e. a Omega^2 + b Omega + c = 0 with
///    a = rho D^5 C_Q0 / (4 pi^2), b = rho D^4 C_Q1 Va / (2 pi) + K_Q K_V / R,
///    c = rho D^3 C_Q2 Va^2 - K_Q V_in / R + K_Q i0; Omega is the larger root,
///    computed without cancellation, and 0 when that root is negative or complex (see
///    calc_rotor_speed_quasi_static);
///  - rotor_dynamics: Omega is the state x[state_offset()] ("rotor_speed_<name>_radps"), with
///    dOmega/dt = (Q_motor - Q) / J_rotor; its equilibrium is the quasi-static Omega.
///
/// Airframe wrench at P: F = T a, M_P = -spin Q_motor a - w_IB_B x (J_rotor Omega spin a), then
/// moved to Bo. Valid for the range of J the coefficients were fitted on (about 0..1 for the
/// Aerosonde's); Va is the airspeed (as in mavsim), not its component along a.
class MotorPropeller final : public ForceComponent {
 public:
  /// Validates the parameters (throws ConfigError).
  explicit MotorPropeller(const MotorPropellerParams& params);

  std::string_view name() const override { return p_.name; }
  Wrench calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const override;

  /// 1 with rotor_dynamics, else 0.
  int state_count() const override { return p_.rotor_dynamics ? 1 : 0; }
  /// {"rotor_speed_<name>_radps"} with rotor_dynamics.
  std::vector<std::string> state_names() const override;
  /// Writes dOmega/dt = (Q_motor - Q) / J_rotor (rad/s^2) at x[state_offset()], from
  /// calc_operating_point; nothing without rotor_dynamics. At Omega <= 0 a negative net torque
  /// gives 0: the rotor does not turn backwards (friction holds it, as the quasi-static clamp does).
  void calc_state_derivative(const FlightCondition& fc, const Controls& u, const StateVector& x,
                             const StepInputs& in, StateVector& xdot) const override;
  /// With rotor_dynamics, sets Omega to calc_rotor_speed_quasi_static(fc), its equilibrium.
  void settle_states(const FlightCondition& fc, const Controls& u, StateVector& x) const override;
  /// thrust_<name>_N, torque_<name>_Nm (the propeller's aerodynamic torque Q), and
  /// rotor_speed_<name>_radps unless the rotor speed is a state (its state column has that name);
  /// from calc_operating_point(fc, x).
  int output_count() const override { return p_.rotor_dynamics ? 2 : 3; }
  std::vector<std::string> output_names() const override;
  void calc_outputs(const FlightCondition& fc, const StateVector& x, double* out) const override;

  /// The operating point that calc_wrench uses (and logs should use): with rotor_dynamics Omega is
  /// max(x[state_offset()], 0), and at Omega <= 0 a motor torque below the propeller's is raised
  /// to it (the rotor held at rest); without, Omega is calc_rotor_speed_quasi_static (x is not
  /// read) and motor_torque is set to the propeller torque it balances (equal up to rounding, and
  /// at a clamped Omega = 0 the friction holding the rotor makes up the difference).
  PropulsionOperatingPoint calc_operating_point(const FlightCondition& fc, const StateVector& x) const;
  /// Thrust, torques and current at a given rotor speed Omega >= 0 (rad/s).
  PropulsionOperatingPoint calc_operating_point_at(const FlightCondition& fc, double rotor_speed) const;
  /// The quasi-static rotor speed (rad/s): the larger root of a Omega^2 + b Omega + c = 0, as
  /// Omega = -2 c / (b + sqrt(b^2 - 4 a c)) for b > 0 (no cancellation; equal to mavsim's
  /// (-b + sqrt(b^2 - 4 a c)) / (2 a)), (-b + sqrt(b^2 - 4 a c)) / (2 a) otherwise. Returns 0
  /// when that root is negative (the motor torque at rest, K_Q (V_in / R - i0), does not overcome
  /// the friction and the air's torque: e.g. throttle 0 below about 6 m/s for the Aerosonde) or
  /// when b^2 < 4 a c (no balance at any speed: the rotor stops). Windmilling in reverse is not
  /// modelled. Never NaN for finite inputs.
  double calc_rotor_speed_quasi_static(const FlightCondition& fc) const;

  /// K_V = 60 / (2 pi KV) (V s/rad), also K_Q (N m/A).
  double motor_constant() const { return K_V_; }
  /// Battery voltage at full throttle, cells cell_voltage (V).
  double max_voltage() const { return V_max_; }
  const MotorPropellerParams& params() const { return p_; }

 private:
  MotorPropellerParams p_;
  double K_V_ = 0.0;    // V s/rad (= K_Q, N m/A)
  double V_max_ = 0.0;  // V
  // Constant factors of the polynomials, computed once (the step then divides twice, not a dozen
  // times): T / rho = T_WW W^2 + T_VW Va W + T_VV Va^2, Q / rho alike.
  double T_WW_ = 0.0, T_VW_ = 0.0, T_VV_ = 0.0;  // D^4 C_T0 / (4 pi^2), D^3 C_T1 / (2 pi), D^2 C_T2
  double Q_WW_ = 0.0, Q_VW_ = 0.0, Q_VV_ = 0.0;  // D^5 C_Q0 / (4 pi^2), D^4 C_Q1 / (2 pi), D^3 C_Q2
  double K_V_over_R_ = 0.0;  // K_V / R (A s/rad = A/V): K_Q V_in / R = K_V_over_R V_in, K_Q K_V / R
};

}  // namespace uavdyn
