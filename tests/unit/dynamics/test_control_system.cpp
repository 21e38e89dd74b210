// Control system: mixers and their inverse, limits, first-order lag against its analytic step
// response, the rate limit, state names and validation messages.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/control_system.hpp"
#include "uavdyn/sim/integrators.hpp"

namespace uavdyn {
namespace {

constexpr double kExact = 1e-15;  // mixing is a sum and a halving

ActuatorParams limited(double lim, double tau = 0.0, double rate = 1e300) {
  ActuatorParams a;
  a.min = -lim;
  a.max = lim;
  a.time_constant = tau;
  a.rate_limit = rate;
  return a;
}

TEST(ControlSystem, ConventionalPassesLimitedCommands) {
  ControlSystemParams p;
  p.actuators = {limited(0.4), limited(0.3), limited(0.5), limited(0.6), ActuatorParams{0.0, 1.0}};
  const ControlSystem cs(p);
  EXPECT_EQ(cs.state_count(), 0);
  const Deflections d = cs.calc_deflections(StateVector(13), Controls{0.1, -0.9, 0.2, 1.7, 0.3});
  EXPECT_EQ(d.elevator, 0.1);
  EXPECT_EQ(d.aileron, -0.3);
  EXPECT_EQ(d.rudder, 0.2);
  EXPECT_EQ(d.throttle, 1.0);
  EXPECT_EQ(d.flaps, 0.3);
}

TEST(ControlSystem, ElevonsMixAndUnmix) {
  ControlSystemParams p;
  p.mixer = MixerKind::elevon;
  p.actuators = {limited(0.5), limited(0.5), ActuatorParams{0.0, 1.0}};
  const ControlSystem cs(p);
  const StateVector x(13);
  Deflections d = cs.calc_deflections(x, Controls{0.1, 0.2, 0.0, 0.5, 0.0});
  EXPECT_NEAR(d.elevator, 0.1, kExact);
  EXPECT_NEAR(d.aileron, 0.2, kExact);
  EXPECT_EQ(d.rudder, 0.0);
  EXPECT_EQ(d.throttle, 0.5);
  // Saturation: elevator 0.4 and aileron 0.3 ask the left elevon for 0.7; it stops at 0.5, so the
  // aircraft gets elevator (0.1 + 0.5)/2 = 0.3 and aileron (0.5 - 0.1)/2 = 0.2.
  d = cs.calc_deflections(x, Controls{0.4, 0.3, 0.0, 0.5, 0.0});
  EXPECT_NEAR(d.elevator, 0.3, kExact);
  EXPECT_NEAR(d.aileron, 0.2, kExact);
}

TEST(ControlSystem, VtailMixesElevatorAndRudder) {
  ControlSystemParams p;
  p.mixer = MixerKind::vtail;
  p.actuators = {limited(0.5), limited(0.5), limited(0.4), limited(0.4), ActuatorParams{0.0, 1.0}};
  const ControlSystem cs(p);
  const Deflections d = cs.calc_deflections(StateVector(13), Controls{-0.1, 0.05, 0.2, 0.7, 0.1});
  EXPECT_NEAR(d.elevator, -0.1, kExact);
  EXPECT_NEAR(d.rudder, 0.2, kExact);
  EXPECT_EQ(d.aileron, 0.05);
  EXPECT_EQ(d.flaps, 0.1);
  EXPECT_EQ(d.throttle, 0.7);
}

TEST(ControlSystem, FirstOrderLagFollowsItsStepResponse) {
  const double tau = 0.05;
  ControlSystemParams p;
  p.actuators = {limited(0.5, tau), limited(0.5), limited(0.5), limited(0.5), ActuatorParams{0.0, 1.0}};
  ControlSystem cs(p);
  cs.set_state_offset(13);
  ASSERT_EQ(cs.state_count(), 1);
  EXPECT_EQ(cs.state_names(), std::vector<std::string>{"act_elevator_rad"});
  StateVector x = StateVector::Zero(14);
  const Controls u{0.2, 0.0, 0.0, 0.0, 0.0};
  const auto f = [&](double, const StateVector& xx, StateVector& xd) {
    xd.setZero();
    cs.calc_state_derivative(xx, u, xd);
  };
  Rk4Workspace ws;
  double t = 0.0;
  const double h = 1e-3;
  for (int i = 0; i < 100; ++i) {
    rk4_step(f, t, x, h, ws);
  }
  // delta(t) = 0.2 (1 - exp(-t / tau)); RK4 at h = tau / 50: error ~ (h/tau)^4 / 120 ~ 1e-9.
  EXPECT_NEAR(x[13], 0.2 * (1.0 - std::exp(-t / tau)), 1e-9);
  EXPECT_NEAR(cs.calc_deflections(x, u).elevator, x[13], 0.0);
}

TEST(ControlSystem, RateLimitCapsTheSlew) {
  // tau 0.01 s would move 0.4 rad at up to 40 rad/s; the limit of 1 rad/s makes it a ramp.
  ControlSystemParams p;
  p.actuators = {limited(0.5), limited(0.5, 0.01, 1.0), limited(0.5), limited(0.5), ActuatorParams{0.0, 1.0}};
  ControlSystem cs(p);
  cs.set_state_offset(13);
  StateVector x = StateVector::Zero(14);
  const Controls u{0.0, 0.4, 0.0, 0.0, 0.0};
  StateVector xd = StateVector::Zero(14);
  cs.calc_state_derivative(x, u, xd);
  EXPECT_EQ(xd[13], 1.0);
  x[13] = 0.39999;  // close to the target the lag, not the limit, sets the rate
  cs.calc_state_derivative(x, u, xd);
  EXPECT_NEAR(xd[13], 0.001, 1e-12);
}

TEST(ControlSystem, InitialStatesAreSettled) {
  ControlSystemParams p;
  p.actuators = {limited(0.3, 0.05), limited(0.5), limited(0.5), limited(0.5), ActuatorParams{0.0, 1.0, 1e300, 0.2}};
  ControlSystem cs(p);
  cs.set_state_offset(13);
  StateVector x = StateVector::Zero(15);
  const Controls u{0.9, 0.0, 0.0, 0.6, 0.0};
  cs.init_states(u, x);
  EXPECT_EQ(x[13], 0.3);  // limited
  EXPECT_EQ(x[14], 0.6);
  StateVector xd = StateVector::Zero(15);
  cs.calc_state_derivative(x, u, xd);
  EXPECT_EQ(xd[13], 0.0);
  EXPECT_EQ(xd[14], 0.0);
}

TEST(ControlSystem, ElevonDeflectionsAndLaggedRatesThroughTheBlockInterfaceAndInOnePass) {
  // Elevons with lags (right 0.02 s, left 0.04 s with a 5 rad/s limit) and a lagged throttle (0.1 s).
  ControlSystemParams p;
  p.mixer = MixerKind::elevon;
  p.actuators = {limited(0.5, 0.02), limited(0.5, 0.04, 5.0), ActuatorParams{0.0, 1.0, 1e300, 0.1}};
  ControlSystem cs(p);
  cs.set_state_offset(13);
  ASSERT_EQ(cs.state_count(), 3);
  StateVector x = StateVector::Zero(16);
  x[13] = 0.1, x[14] = -0.05, x[15] = 0.3;    // right, left, throttle
  const Controls u{0.2, 0.1, 0.0, 0.8, 0.0};  // right = e - a = 0.1, left = e + a = 0.3
  const StateBlock& block = cs;
  StateVector xd = StateVector::Constant(16, -7.0);
  block.calc_state_derivative(FlightCondition{}, u, x, StepInputs{}, xd);
  EXPECT_NEAR(xd[13], 0.0, kExact);        // (0.1 - 0.1) / 0.02
  EXPECT_EQ(xd[14], 5.0);                  // (0.3 + 0.05) / 0.04 = 8.75, limited
  EXPECT_NEAR(xd[15], 5.0, 1e-14);         // (0.8 - 0.3) / 0.1
  EXPECT_EQ(xd[12], -7.0);                 // nothing else written
  const Deflections d = cs.calc_deflections(x, u);
  EXPECT_NEAR(d.elevator, 0.025, kExact);  // (right + left) / 2
  EXPECT_NEAR(d.aileron, -0.075, kExact);  // (left - right) / 2
  EXPECT_EQ(d.throttle, 0.3);
  // The derivative's one-pass form gives the same rates and deflections.
  Deflections d1;
  StateVector xd1 = StateVector::Constant(16, -7.0);
  cs.calc_deflections_and_rates(x, u, d1, xd1);
  EXPECT_EQ(xd1, xd);
  EXPECT_EQ(d1.elevator, d.elevator);
  EXPECT_EQ(d1.aileron, d.aileron);
  EXPECT_EQ(d1.rudder, d.rudder);
  EXPECT_EQ(d1.flaps, d.flaps);
  EXPECT_EQ(d1.throttle, d.throttle);
  EXPECT_EQ(block.trim_rule(), TrimRule::steady);
  EXPECT_EQ(block.state_names(), (std::vector<std::string>{"act_elevon_right_rad", "act_elevon_left_rad", "act_throttle"}));
}

std::string message_of(const ControlSystemParams& p) {
  try {
    p.validate();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ControlSystem, ValidationMessages) {
  ControlSystemParams p;
  p.mixer = MixerKind::elevon;  // needs 3 actuators, has the 5 of the default
  EXPECT_EQ(message_of(p), "controls: the mixer needs 3 actuators, got 5");
  p = ControlSystemParams{};
  p.actuators[0] = limited(-0.1);
  EXPECT_EQ(message_of(p), "controls.elevator: min = 0.1, max = -0.1: need min < max");
  p = ControlSystemParams{};
  p.actuators[2].time_constant = -1.0;
  EXPECT_EQ(message_of(p), "controls.rudder.time_constant_s = -1: must be finite and >= 0");
  p = ControlSystemParams{};
  p.actuators[4].rate_limit = 0.0;
  EXPECT_EQ(message_of(p), "controls.throttle.rate_limit = 0: must be > 0");
}

}  // namespace
}  // namespace uavdyn
