// Propulsion components: McLain's motor and propeller model against the published mavsim chap4
// checks, the 2012 book's model against its formula evaluated by hand, the torque balance and the
// rotor-speed state, the moment transfer from the propeller's point, the gyroscopic moment, the
// behaviour where the torque balance has no positive root, no allocation, and the validation
// messages.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "allocation_counter.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/forces/propulsion.hpp"

namespace uavdyn {
namespace {

// Published outputs of mavsim_public chap4_check.py (commit a514cf1), as transcribed in
// shared/refdata/aerosonde_beard_mclain/mavsim_reference_checks.json. Python printed them with
// repr(), i.e. every digit of the double.
constexpr double kRho = 1.2682;  // params_mavsim2020.json "rho" (kg/m^3)
// chap4 case 1: Va 25 m/s, delta_t 0.5, no wind.
constexpr double kCase1Va = 25.0;
constexpr double kCase1Throttle = 0.5;
constexpr double kCase1Tp = -12.43072534597213;
constexpr double kCase1Qp = -0.49879620097737787;
// chap4 case with wind: Va 27.39323489287441 m/s (the published Va), delta_t 1.
constexpr double kCase2Va = 27.39323489287441;
constexpr double kCase2Throttle = 1.0;
constexpr double kCase2Tp = 31.31315544701058;
constexpr double kCase2Qp = 1.58778287798956;

// Relative tolerance against the published T_p, Q_p. mavsim takes the root of the torque
// balance as (-b + sqrt(b^2 - 4ac)) / (2a), which loses about one digit to cancellation
// (b = 0.109, the root's numerator 0.0039 in case 1); uavdyn uses -2c / (b + sqrt(b^2 - 4ac)),
// whose result is the correctly rounded root (checked against 40-digit arithmetic:
// 340.96648293201537 rad/s, mavsim's formula gives 340.966482932015). That moves T_p by 3.0e-15
// and Q_p by 4.5e-15 relative in case 1 (case 2: no difference). 1e-14 bounds that with room
// for a few more roundings in the evaluation order (about 45 ulp), and is far below the 1e-8 at
// which a wrong coefficient or sign would show.
constexpr double kPublishedRel = 1e-14;

FlightCondition make_fc(double rho, double Va, double throttle) {
  FlightCondition fc;
  fc.atmosphere.density = rho;
  fc.air.airspeed = Va;
  fc.v_AB_B = Vec3(Va, 0.0, 0.0);
  fc.qbar = 0.5 * rho * Va * Va;
  fc.deflections.throttle = throttle;
  return fc;
}

void expect_rel(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "relative error " << (actual - expected) / expected;
}

void expect_config_error(const std::function<void()>& f, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "no ConfigError, expected: " << message;
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

const StateVector kNoState;  // quasi-static components read no state

// ------------------------------------------------------------------------------------------------
// MotorPropeller against mavsim

TEST(MotorPropeller, DefaultsAreMavsimAerosonde) {
  const MotorPropeller prop{MotorPropellerParams{}};
  // params_mavsim2020.json: KV_V_s_per_rad = KQ = 0.0658572178311291, V_max = 44.4.
  EXPECT_NEAR(prop.motor_constant(), 0.0658572178311291, 1e-16);
  EXPECT_NEAR(prop.max_voltage(), 44.4, 1e-14);
  EXPECT_EQ(prop.state_count(), 0);
  EXPECT_TRUE(prop.state_names().empty());
}

TEST(MotorPropeller, MavsimChap4Case1) {
  const MotorPropeller prop{MotorPropellerParams{}};
  const FlightCondition fc = make_fc(kRho, kCase1Va, kCase1Throttle);
  const PropulsionOperatingPoint op = prop.calc_operating_point(fc, kNoState);
  expect_rel(op.thrust, kCase1Tp, kPublishedRel);
  expect_rel(op.torque, kCase1Qp, kPublishedRel);
  // mavsim adds fx += T_p and l += -Q_p; the thrust line is the x axis through the CG.
  const Wrench w = prop.calc_wrench(fc, Controls{}, kNoState);
  expect_rel(w.F_B.x(), kCase1Tp, kPublishedRel);
  expect_rel(w.M_B.x(), -kCase1Qp, kPublishedRel);
  EXPECT_EQ(w.F_B.y(), 0.0);
  EXPECT_EQ(w.F_B.z(), 0.0);
  EXPECT_EQ(w.M_B.y(), 0.0);
  EXPECT_EQ(w.M_B.z(), 0.0);
  // At this throttle the back-EMF K_V Omega = 22.455 V exceeds V_in = 22.2 V: the current is
  // negative, the motor brakes a windmilling propeller (T < 0, Q < 0).
  EXPECT_LT(op.current, 0.0);
  EXPECT_GT(op.rotor_speed, 0.0);
}

TEST(MotorPropeller, MavsimChap4CaseWithWind) {
  const MotorPropeller prop{MotorPropellerParams{}};
  const FlightCondition fc = make_fc(kRho, kCase2Va, kCase2Throttle);
  const PropulsionOperatingPoint op = prop.calc_operating_point(fc, kNoState);
  expect_rel(op.thrust, kCase2Tp, kPublishedRel);
  expect_rel(op.torque, kCase2Qp, kPublishedRel);
  const Wrench w = prop.calc_wrench(fc, Controls{}, kNoState);
  expect_rel(w.F_B.x(), kCase2Tp, kPublishedRel);
  expect_rel(w.M_B.x(), -kCase2Qp, kPublishedRel);
  EXPECT_GT(op.current, 0.0);
}

// The expanded thrust and torque polynomials equal rho n^2 D^4 C_T(J) and rho n^2 D^5 C_Q(J)
// with J = 2 pi Va / (Omega D), n = Omega / (2 pi) (McLain's addendum), evaluated here directly.
TEST(MotorPropeller, ExpandedFormsEqualAdvanceRatioForms) {
  const MotorPropellerParams p;
  const MotorPropeller prop{p};
  for (double Va : {0.0, 5.0, 18.0, 25.0, 35.0}) {
    for (double omega : {50.0, 300.0, 700.0}) {
      const FlightCondition fc = make_fc(kRho, Va, 0.7);
      const PropulsionOperatingPoint op = prop.calc_operating_point_at(fc, omega);
      const double n = omega / (2.0 * kPi), D = p.diameter;
      const double J = Va / (n * D);
      const double CT = p.C_T2 * J * J + p.C_T1 * J + p.C_T0;
      const double CQ = p.C_Q2 * J * J + p.C_Q1 * J + p.C_Q0;
      const double T = kRho * n * n * std::pow(D, 4) * CT, Q = kRho * n * n * std::pow(D, 5) * CQ;
      // Rounding only: the largest term is rho n^2 D^4 |C_T2| J^2 <= 30 N for these inputs.
      EXPECT_NEAR(op.thrust, T, 1e-12) << "Va " << Va << " Omega " << omega;
      EXPECT_NEAR(op.torque, Q, 1e-13) << "Va " << Va << " Omega " << omega;
      // Motor: i = (V_in - K_V Omega) / R, Q_motor = K_Q (i - i0).
      const double K = 60.0 / (2.0 * kPi * p.kv_rpm_per_volt), V_in = 3.7 * 12 * 0.7;
      EXPECT_NEAR(op.current, (V_in - K * omega) / p.resistance, 1e-10);
      EXPECT_NEAR(op.motor_torque, K * ((V_in - K * omega) / p.resistance - p.no_load_current), 1e-12);
    }
  }
}

// Torque-balance residual allowed: the balance subtracts terms up to K_Q V_max / R = 70 N m and
// K_Q K_V Omega / R (same size), so rounding leaves some 70 * 2.2e-16 = 1.6e-14 N m per term.
constexpr double kBalanceTol = 1e-12;  // N m

TEST(MotorPropeller, QuasiStaticSpeedBalancesTheTorques) {
  const MotorPropeller prop{MotorPropellerParams{}};
  for (double Va = 0.0; Va <= 40.0; Va += 2.5) {
    for (double throttle = 0.0; throttle <= 1.0; throttle += 0.125) {
      const FlightCondition fc = make_fc(kRho, Va, throttle);
      const double omega = prop.calc_rotor_speed_quasi_static(fc);
      ASSERT_TRUE(std::isfinite(omega));
      EXPECT_GE(omega, 0.0);
      const PropulsionOperatingPoint at = prop.calc_operating_point_at(fc, omega);
      if (omega > 0.0) {
        EXPECT_NEAR(at.motor_torque, at.torque, kBalanceTol) << "Va " << Va << " throttle " << throttle;
      } else {
        // Clamped: at rest the motor cannot overcome the propeller's torque and the friction.
        EXPECT_LE(at.motor_torque, at.torque) << "Va " << Va << " throttle " << throttle;
      }
      const Wrench w = prop.calc_wrench(fc, Controls{}, kNoState);
      EXPECT_TRUE(w.F_B.allFinite() && w.M_B.allFinite());
    }
  }
}

// Throttle 0: V_in = 0, the motor's terminals short the winding through R.
// Above Va = sqrt(K_Q i0 / (rho D^3 |C_Q2|)) = 5.976 m/s the air turns the propeller against the
// generator's braking torque (current < 0, drag T < 0); below it friction holds the rotor.
TEST(MotorPropeller, ThrottleZeroWindmillsAboveThresholdAndStopsBelow) {
  const MotorPropellerParams p;
  const MotorPropeller prop{p};
  const double K = prop.motor_constant();
  const double Va_threshold = std::sqrt(K * p.no_load_current / (kRho * std::pow(p.diameter, 3) * -p.C_Q2));
  EXPECT_NEAR(Va_threshold, 5.9756, 1e-4);

  const FlightCondition fast = make_fc(kRho, 30.0, 0.0);
  const PropulsionOperatingPoint op = prop.calc_operating_point(fast, kNoState);
  EXPECT_GT(op.rotor_speed, 0.0);
  EXPECT_LT(op.current, 0.0);
  EXPECT_LT(op.thrust, 0.0);
  EXPECT_LT(op.torque, 0.0);

  const FlightCondition slow = make_fc(kRho, 0.99 * Va_threshold, 0.0);
  const PropulsionOperatingPoint stopped = prop.calc_operating_point(slow, kNoState);
  EXPECT_EQ(stopped.rotor_speed, 0.0);
  // A stopped propeller: T = rho D^2 C_T2 Va^2, Q = rho D^3 C_Q2 Va^2.
  const double Va = slow.air.airspeed;
  EXPECT_NEAR(stopped.thrust, kRho * p.diameter * p.diameter * p.C_T2 * Va * Va, 1e-14);
  EXPECT_NEAR(stopped.torque, kRho * std::pow(p.diameter, 3) * p.C_Q2 * Va * Va, 1e-15);
  EXPECT_EQ(stopped.motor_torque, stopped.torque);

  // Continuous through the threshold: just above it the speed is small.
  const double just_above = prop.calc_rotor_speed_quasi_static(make_fc(kRho, 1.001 * Va_threshold, 0.0));
  EXPECT_GT(just_above, 0.0);
  EXPECT_LT(just_above, 1.0);

  // At rest in still air: nothing, and no NaN from J = Va / (n D) = 0 / 0.
  const Wrench w = prop.calc_wrench(make_fc(kRho, 0.0, 0.0), Controls{}, kNoState);
  EXPECT_EQ(w.F_B, Vec3::Zero());
  EXPECT_EQ(w.M_B, Vec3::Zero());
}

// No real root: with C_Q1 < 0 the coefficient b = rho D^4 C_Q1 Va / (2 pi) + K_Q^2 / R vanishes
// at Va = 2 pi K_Q^2 / (R rho D^4 |C_Q1|); with C_Q2 = 0 and throttle 0, c = K_Q i0 and then
// b^2 - 4 a c = -4 a K_Q i0 < 0: the propeller's torque exceeds the motor's at every speed.
TEST(MotorPropeller, NoRealRootGivesZeroSpeed) {
  MotorPropellerParams p;
  p.C_Q1 = -1.0;
  p.C_Q2 = 0.0;
  const MotorPropeller prop{p};
  const double K = prop.motor_constant();
  const double Va = 2.0 * kPi * K * K / (p.resistance * kRho * std::pow(p.diameter, 4) * -p.C_Q1);
  const FlightCondition fc = make_fc(kRho, Va, 0.0);
  EXPECT_EQ(prop.calc_rotor_speed_quasi_static(fc), 0.0);
  const Wrench w = prop.calc_wrench(fc, Controls{}, kNoState);
  EXPECT_TRUE(w.F_B.allFinite() && w.M_B.allFinite());
}

// ------------------------------------------------------------------------------------------------
// Rotor speed as a state

MotorPropellerParams with_rotor_state() {
  MotorPropellerParams p;
  p.name = "prop1";
  p.rotor_dynamics = true;
  p.rotor_inertia = 0.002;  // kg m^2: about a 0.1 kg, 20-in propeller (m D^2 / 12)
  return p;
}

constexpr int kOffset = 13;  // after the 13 rigid-body states

StateVector state_with_speed(double omega) {
  StateVector x = StateVector::Zero(kOffset + 1);
  x[kOffset] = omega;
  return x;
}

TEST(MotorPropeller, RotorStateIsDeclared) {
  MotorPropeller prop{with_rotor_state()};
  EXPECT_EQ(prop.state_count(), 1);
  ASSERT_EQ(prop.state_names().size(), 1u);
  EXPECT_EQ(prop.state_names()[0], "rotor_speed_prop1_radps");
}

TEST(MotorPropeller, RotorStateDerivativeIsTheTorqueImbalance) {
  MotorPropeller prop{with_rotor_state()};
  prop.set_state_offset(kOffset);
  const FlightCondition fc = make_fc(kRho, kCase2Va, kCase2Throttle);
  const double omega = 500.0;
  const StateVector x = state_with_speed(omega);
  StateVector xdot = StateVector::Zero(kOffset + 1);
  prop.calc_state_derivative(fc, Controls{}, x, StepInputs{}, xdot);
  const PropulsionOperatingPoint at = prop.calc_operating_point_at(fc, omega);
  EXPECT_NEAR(xdot[kOffset], (at.motor_torque - at.torque) / 0.002, 1e-9);
  EXPECT_GT(xdot[kOffset], 0.0);  // below the balance speed (657.85 rad/s): spins up
  for (int i = 0; i < kOffset; ++i) {
    EXPECT_EQ(xdot[i], 0.0);  // touches its own state only
  }
  // The wrench uses the state's speed and reacts the motor's torque.
  const Wrench w = prop.calc_wrench(fc, Controls{}, x);
  EXPECT_EQ(w.F_B.x(), at.thrust);
  EXPECT_EQ(w.M_B.x(), -at.motor_torque);
}

// The equilibrium of dOmega/dt = (Q_motor - Q) / J_rotor is the quasi-static speed: integrate
// from rest (RK4, 1 ms, 2 s = about 100 time constants J / sqrt(b^2 - 4ac) = 0.002 / 0.109 s).
TEST(MotorPropeller, RotorStateSettlesOnQuasiStaticSpeed) {
  MotorPropeller prop{with_rotor_state()};
  prop.set_state_offset(kOffset);
  MotorPropellerParams qs_params = with_rotor_state();
  qs_params.rotor_dynamics = false;
  const MotorPropeller quasi_static{qs_params};
  struct Case {
    double Va, throttle;
  };
  for (const Case c : {Case{kCase1Va, kCase1Throttle}, Case{kCase2Va, kCase2Throttle}, Case{30.0, 0.0}, Case{0.0, 1.0},
                       Case{3.0, 0.0}}) {
    const FlightCondition fc = make_fc(kRho, c.Va, c.throttle);
    auto f = [&](double omega) {
      StateVector xdot = StateVector::Zero(kOffset + 1);
      prop.calc_state_derivative(fc, Controls{}, state_with_speed(omega), StepInputs{}, xdot);
      return xdot[kOffset];
    };
    double omega = 0.0;
    const double h = 1e-3;
    for (int k = 0; k < 2000; ++k) {
      const double k1 = f(omega), k2 = f(omega + 0.5 * h * k1), k3 = f(omega + 0.5 * h * k2), k4 = f(omega + h * k3);
      omega += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    const double omega_qs = quasi_static.calc_rotor_speed_quasi_static(fc);
    // What is left: e^-100 of the start, and the balance's rounding (1e-13 N m) over its slope
    // (0.1 N m s), 1e-12 rad/s.
    EXPECT_NEAR(std::max(omega, 0.0), omega_qs, 1e-9) << "Va " << c.Va << " throttle " << c.throttle;
    // Same wrench at the same speed, up to the rounding of the torque balance.
    const Wrench w_state = prop.calc_wrench(fc, Controls{}, state_with_speed(omega_qs));
    const Wrench w_qs = quasi_static.calc_wrench(fc, Controls{}, kNoState);
    EXPECT_NEAR((w_state.F_B - w_qs.F_B).norm(), 0.0, 1e-12);
    EXPECT_NEAR((w_state.M_B - w_qs.M_B).norm(), 0.0, kBalanceTol);
  }
}

// settle_states starts the rotor at its balance: the torque imbalance there is zero (to the
// rounding of the balance, 1e-13 N m over J = 0.002 kg m^2).
TEST(MotorPropeller, InitStatesSetsTheBalanceSpeed) {
  MotorPropeller prop{with_rotor_state()};
  prop.set_state_offset(kOffset);
  const FlightCondition fc = make_fc(kRho, kCase2Va, kCase2Throttle);
  StateVector x = state_with_speed(0.0);
  prop.settle_states(fc, Controls{}, x);
  EXPECT_NEAR(x[kOffset], 657.85, 0.01);  // the balance speed quoted above
  StateVector xdot = StateVector::Zero(kOffset + 1);
  prop.calc_state_derivative(fc, Controls{}, x, StepInputs{}, xdot);
  EXPECT_NEAR(xdot[kOffset], 0.0, 1e-9);
}

TEST(MotorPropeller, RotorStateDoesNotTurnBackwards) {
  MotorPropeller prop{with_rotor_state()};
  prop.set_state_offset(kOffset);
  const FlightCondition fc = make_fc(kRho, 0.0, 0.0);  // only friction acts
  StateVector xdot = StateVector::Zero(kOffset + 1);
  prop.calc_state_derivative(fc, Controls{}, state_with_speed(0.0), StepInputs{}, xdot);
  EXPECT_EQ(xdot[kOffset], 0.0);
  prop.calc_state_derivative(fc, Controls{}, state_with_speed(-1e-6), StepInputs{}, xdot);
  EXPECT_EQ(xdot[kOffset], 0.0);
  const PropulsionOperatingPoint op = prop.calc_operating_point(fc, state_with_speed(-1e-6));
  EXPECT_EQ(op.rotor_speed, 0.0);
  // Spinning down from a positive speed is still allowed.
  prop.calc_state_derivative(fc, Controls{}, state_with_speed(10.0), StepInputs{}, xdot);
  EXPECT_LT(xdot[kOffset], 0.0);
}

// ------------------------------------------------------------------------------------------------
// Mounting: moment transfer, axis, spin, gyroscopic moment

TEST(MotorPropeller, ThrustLineBelowCgGivesNoseUpMoment) {
  MotorPropellerParams p;
  p.mount.p_BoP_B = Vec3(0.4, 0.0, 0.1);  // 0.4 m ahead of and 0.1 m below (z down) the CG
  const MotorPropeller prop{p};
  const FlightCondition fc = make_fc(kRho, kCase2Va, kCase2Throttle);
  const Wrench w = prop.calc_wrench(fc, Controls{}, kNoState);
  // M = p x F = (0.4, 0, 0.1) x (T, 0, 0) = (0, 0.1 T, 0): T > 0 below the CG pitches nose up.
  expect_rel(w.F_B.x(), kCase2Tp, kPublishedRel);
  expect_rel(w.M_B.y(), 0.1 * kCase2Tp, kPublishedRel);
  EXPECT_GT(w.M_B.y(), 0.0);
  expect_rel(w.M_B.x(), -kCase2Qp, kPublishedRel);
  EXPECT_EQ(w.M_B.z(), 0.0);
}

TEST(MotorPropeller, TiltedAxisAndLeftHandedSpin) {
  MotorPropellerParams p;
  const double tilt = 5.0 * kRadPerDeg;  // thrust line tilted 5 deg down (toward +z_B)
  p.mount.axis_B = Vec3(std::cos(tilt), 0.0, std::sin(tilt));
  p.mount.p_BoP_B = Vec3(0.5, -0.8, 0.0);  // on the left wing
  p.mount.spin = -1;
  const MotorPropeller prop{p};
  const FlightCondition fc = make_fc(kRho, kCase2Va, kCase2Throttle);
  const Wrench w = prop.calc_wrench(fc, Controls{}, kNoState);
  const Vec3 F = kCase2Tp * p.mount.axis_B;
  const Vec3 M = (+1.0) * kCase2Qp * p.mount.axis_B + p.mount.p_BoP_B.cross(F);  // -spin Q a + p x F
  EXPECT_NEAR((w.F_B - F).norm(), 0.0, kPublishedRel * kCase2Tp);
  EXPECT_NEAR((w.M_B - M).norm(), 0.0, 1e-13);
  // By hand: F = T (cos 5, 0, sin 5); M_x = Q cos 5 - 0.8 T sin 5, M_z = Q sin 5 + 0.8 T cos 5.
  EXPECT_NEAR(w.M_B.x(), kCase2Qp * std::cos(tilt) - 0.8 * kCase2Tp * std::sin(tilt), 1e-13);
  EXPECT_NEAR(w.M_B.y(), -0.5 * kCase2Tp * std::sin(tilt), 1e-13);
  EXPECT_NEAR(w.M_B.z(), kCase2Qp * std::sin(tilt) + 0.8 * kCase2Tp * std::cos(tilt), 1e-13);
}

// A rotor with angular momentum h = J Omega spin a, in a body pitching at q: the airframe carries
// -w x h = -(0, q, 0) x (h, 0, 0) = (0, 0, q h), a yaw to the right for a right-handed propeller
// pitching up.
TEST(MotorPropeller, GyroscopicMoment) {
  MotorPropellerParams p;
  p.rotor_inertia = 0.002;
  const MotorPropeller prop{p};
  FlightCondition fc = make_fc(kRho, kCase2Va, kCase2Throttle);
  fc.w_IB_B = Vec3(0.0, 0.3, 0.0);
  const Wrench w = prop.calc_wrench(fc, Controls{}, kNoState);
  const double omega = prop.calc_rotor_speed_quasi_static(fc);
  EXPECT_NEAR(w.M_B.z(), 0.3 * 0.002 * omega, 1e-14);
  EXPECT_EQ(w.M_B.y(), 0.0);
  expect_rel(w.M_B.x(), -kCase2Qp, kPublishedRel);
}

// ------------------------------------------------------------------------------------------------
// SimplePropeller: Beard & McLain (2012), eq. 4.18, Aerosonde of Appendix E

TEST(SimplePropeller, AerosondeThrustByHand) {
  const SimplePropeller prop{SimplePropellerParams{}};
  // T = 1/2 rho S_prop C_prop ((k_motor dt)^2 - Va^2)
  //   = 0.5 * 1.2682 * 0.2027 * 1 * (40^2 - 25^2) = 0.12853207 * 975 = 125.31876825 N.
  const FlightCondition fc = make_fc(1.2682, 25.0, 0.5);
  const PropulsionOperatingPoint op = prop.calc_operating_point(fc);
  EXPECT_NEAR(op.thrust, 125.31876825, 1e-12);
  EXPECT_EQ(op.torque, 0.0);  // k_T_P = k_Omega = 0 in Appendix E
  const Wrench w = prop.calc_wrench(fc, Controls{}, kNoState);
  EXPECT_NEAR(w.F_B.x(), 125.31876825, 1e-12);
  EXPECT_EQ(w.F_B.y(), 0.0);
  EXPECT_EQ(w.F_B.z(), 0.0);
  EXPECT_EQ(w.M_B, Vec3::Zero());
  // Throttle 0: the drag term alone, -0.12853207 * 625 = -80.33254375 N.
  EXPECT_NEAR(prop.calc_operating_point(make_fc(1.2682, 25.0, 0.0)).thrust, -80.33254375, 1e-12);
}

TEST(SimplePropeller, TorqueAndOffset) {
  SimplePropellerParams p;
  p.k_T_P = 2e-6;
  p.k_Omega = 1000.0;
  p.mount.p_BoP_B = Vec3(0.3, 0.0, 0.05);
  const SimplePropeller prop{p};
  const FlightCondition fc = make_fc(1.2682, 25.0, 0.5);
  const PropulsionOperatingPoint op = prop.calc_operating_point(fc);
  // Omega = k_Omega dt = 500 rad/s; Q = k_T_P Omega^2 = 2e-6 * 250000 = 0.5 N m.
  EXPECT_NEAR(op.rotor_speed, 500.0, 1e-13);
  EXPECT_NEAR(op.torque, 0.5, 1e-15);
  const Wrench w = prop.calc_wrench(fc, Controls{}, kNoState);
  // The book: l += -k_T_P (k_Omega dt)^2; the offset adds p x F = (0, 0.05 T, 0).
  EXPECT_NEAR(w.M_B.x(), -0.5, 1e-15);
  EXPECT_NEAR(w.M_B.y(), 0.05 * 125.31876825, 1e-12);
  EXPECT_EQ(w.M_B.z(), 0.0);
}

// ------------------------------------------------------------------------------------------------
// No allocation in the step

TEST(Propulsion, CalcWrenchDoesNotAllocate) {
  const SimplePropeller simple{SimplePropellerParams{}};
  MotorPropellerParams gyro;
  gyro.rotor_inertia = 0.002;
  const MotorPropeller quasi_static{gyro};
  MotorPropeller with_state{with_rotor_state()};
  with_state.set_state_offset(kOffset);
  FlightCondition fc = make_fc(kRho, kCase2Va, kCase2Throttle);
  fc.w_IB_B = Vec3(0.1, 0.2, 0.3);
  const StateVector x = state_with_speed(600.0);
  StateVector xdot = StateVector::Zero(kOffset + 1);
  Wrench sum;
  test::start_counting_allocations();
  sum += simple.calc_wrench(fc, Controls{}, x);
  sum += quasi_static.calc_wrench(fc, Controls{}, x);
  sum += with_state.calc_wrench(fc, Controls{}, x);
  with_state.calc_state_derivative(fc, Controls{}, x, StepInputs{}, xdot);
  const PropulsionOperatingPoint op = quasi_static.calc_operating_point(fc, x);
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  EXPECT_TRUE(sum.F_B.allFinite() && std::isfinite(op.thrust) && std::isfinite(xdot[kOffset]));
}

// ------------------------------------------------------------------------------------------------
// Validation messages

TEST(PropulsionValidation, NegativeDiameter) {
  MotorPropellerParams p;
  p.diameter = -0.5;
  expect_config_error([&] { MotorPropeller{p}; }, "vehicle.propulsion.diameter_m = -0.5: must be finite and > 0");
}

TEST(PropulsionValidation, ZeroCells) {
  MotorPropellerParams p;
  p.cells = 0;
  expect_config_error([&] { MotorPropeller{p}; }, "vehicle.propulsion.cells = 0: must be >= 1");
}

TEST(PropulsionValidation, NanResistance) {
  MotorPropellerParams p;
  p.resistance = std::numeric_limits<double>::quiet_NaN();
  expect_config_error([&] { MotorPropeller{p}; }, "vehicle.propulsion.resistance_ohm = nan: must be finite and > 0");
}

TEST(PropulsionValidation, ZeroKv) {
  MotorPropellerParams p;
  p.kv_rpm_per_volt = 0.0;
  expect_config_error([&] { MotorPropeller{p}; }, "vehicle.propulsion.kv_rpm_per_volt = 0: must be finite and > 0");
}

TEST(PropulsionValidation, NegativeNoLoadCurrent) {
  MotorPropellerParams p;
  p.no_load_current = -1.5;
  expect_config_error([&] { MotorPropeller{p}; },
                      "vehicle.propulsion.no_load_current_A = -1.5: must be finite and >= 0");
}

TEST(PropulsionValidation, ZeroStaticTorqueCoefficient) {
  MotorPropellerParams p;
  p.C_Q0 = 0.0;
  expect_config_error([&] { MotorPropeller{p}; }, "vehicle.propulsion.C_Q0 = 0: must be finite and > 0");
}

TEST(PropulsionValidation, InfiniteThrustCoefficient) {
  MotorPropellerParams p;
  p.C_T1 = std::numeric_limits<double>::infinity();
  expect_config_error([&] { MotorPropeller{p}; }, "vehicle.propulsion.C_T1 = inf: must be finite");
}

TEST(PropulsionValidation, NegativeCellVoltage) {
  MotorPropellerParams p;
  p.cell_voltage = -3.7;
  expect_config_error([&] { MotorPropeller{p}; }, "vehicle.propulsion.cell_voltage_V = -3.7: must be finite and > 0");
}

TEST(PropulsionValidation, RotorDynamicsNeedInertia) {
  MotorPropellerParams p;
  p.rotor_dynamics = true;
  expect_config_error([&] { MotorPropeller{p}; },
                      "vehicle.propulsion.rotor_inertia_kg_m2 = 0: must be finite and > 0 with rotor_dynamics");
}

TEST(PropulsionValidation, NegativeRotorInertia) {
  MotorPropellerParams p;
  p.rotor_inertia = -0.1;
  expect_config_error([&] { MotorPropeller{p}; },
                      "vehicle.propulsion.rotor_inertia_kg_m2 = -0.1: must be finite and >= 0");
}

TEST(PropulsionValidation, EmptyName) {
  MotorPropellerParams p;
  p.name = "";
  expect_config_error([&] { MotorPropeller{p}; }, "vehicle.propulsion.name = \"\": must be non-empty");
}

TEST(PropulsionValidation, ZeroAxis) {
  MotorPropellerParams p;
  p.mount.axis_B = Vec3::Zero();
  expect_config_error([&] { MotorPropeller{p}; },
                      "vehicle.propulsion.thrust_axis = [0, 0, 0]: must be a finite unit vector (|a| = 0, "
                      "allowed 1 +- 1e-06)");
}

TEST(PropulsionValidation, AxisNotUnit) {
  MotorPropellerParams p;
  p.mount.axis_B = Vec3(1.0, 0.0, 0.1);
  expect_config_error([&] { MotorPropeller{p}; },
                      "vehicle.propulsion.thrust_axis = [1, 0, 0.1]: must be a finite unit vector (|a| = "
                      "1.004987562112089, allowed 1 +- 1e-06)");
}

TEST(PropulsionValidation, AxisNan) {
  MotorPropellerParams p;
  p.mount.axis_B = Vec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  expect_config_error([&] { MotorPropeller{p}; },
                      "vehicle.propulsion.thrust_axis = [nan, 0, 0]: must be a finite unit vector (|a| = nan, "
                      "allowed 1 +- 1e-06)");
}

TEST(PropulsionValidation, SpinNotPlusMinusOne) {
  MotorPropellerParams p;
  p.mount.spin = 0;
  expect_config_error([&] { MotorPropeller{p}; },
                      "vehicle.propulsion.spin = 0: must be +1 (right-handed about the axis) or -1");
}

TEST(PropulsionValidation, PositionNotFinite) {
  SimplePropellerParams p;
  p.mount.p_BoP_B = Vec3(0.0, std::numeric_limits<double>::infinity(), 0.0);
  expect_config_error([&] { SimplePropeller{p}; },
                      "vehicle.propulsion.position_m = [0, inf, 0]: every component must be finite");
}

TEST(PropulsionValidation, SimpleNegativePropArea) {
  SimplePropellerParams p;
  p.S_prop = -0.2027;
  expect_config_error([&] { SimplePropeller{p}; }, "vehicle.propulsion.S_prop_m2 = -0.2027: must be finite and > 0");
}

TEST(PropulsionValidation, SimpleZeroKmotor) {
  SimplePropellerParams p;
  p.k_motor = 0.0;
  expect_config_error([&] { SimplePropeller{p}; }, "vehicle.propulsion.k_motor_mps = 0: must be finite and > 0");
}

TEST(PropulsionValidation, SimpleZeroCprop) {
  SimplePropellerParams p;
  p.C_prop = 0.0;
  expect_config_error([&] { SimplePropeller{p}; }, "vehicle.propulsion.C_prop = 0: must be finite and > 0");
}

TEST(PropulsionValidation, SimpleNegativeTorqueConstant) {
  SimplePropellerParams p;
  p.k_T_P = -1e-6;
  expect_config_error([&] { SimplePropeller{p}; }, "vehicle.propulsion.k_T_P_N_m_s2 = -1e-06: must be finite and >= 0");
}

TEST(PropulsionValidation, SimpleNegativeKOmega) {
  SimplePropellerParams p;
  p.k_Omega = -10.0;
  expect_config_error([&] { SimplePropeller{p}; }, "vehicle.propulsion.k_Omega_radps = -10: must be finite and >= 0");
}

TEST(PropulsionValidation, PrefixIsUsed) {
  MotorPropellerParams p;
  p.diameter = 0.0;
  expect_config_error([&] { p.validate("vehicle.propulsion[1]"); },
                      "vehicle.propulsion[1].diameter_m = 0: must be finite and > 0");
}

}  // namespace
}  // namespace uavdyn
