// Discrete gusts in the flight model: each gust adds one penetration state, the gust velocity
// enters the air-relative velocity of the wind triangle and the logged gust, and a flight through
// two gusts matches the analytic 1-cosine shapes (MIL-F-8785C 3.7.4) at the analytic penetration
// distance: the distance flown through the air mass, x = integral of the mean airspeed from t0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "allocation_counter.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/sim/simulator.hpp"

namespace uavdyn {
namespace {

constexpr double kPiTest = 3.14159265358979323846;
constexpr double kG = 9.81;            // m/s^2, the constant gravity of the test
const Vec3 kWind_N(-5.0, 0.0, 0.0);    // a 5 m/s head wind for a northbound flight
constexpr double kGroundSpeed = 30.0;  // m/s, north, level at the start
constexpr double kAirspeed0 = 35.0;    // |v_NB_N - v_NA_N| at the start
/// Gusts in body axes (the body stays aligned with N: no forces but gravity, no rates).
constexpr double kT0Rise = 0.5, kDRise = 50.0, kVmRise = 4.0;      // w: rise_and_hold
constexpr double kT0Cycle = 1.0, kDCycle = 20.0, kVmCycle = -3.0;  // u: full_cycle

/// The analytic 1-cosine shapes.
double rise_and_hold(double x, double d, double Vm) {
  return x < 0.0 ? 0.0 : x <= d ? 0.5 * Vm * (1.0 - std::cos(kPiTest * x / d)) : Vm;
}
double full_cycle(double x, double d, double Vm) {
  return x < 0.0 || x > 2.0 * d ? 0.0 : 0.5 * Vm * (1.0 - std::cos(kPiTest * x / d));
}

/// Distance flown through the air from 0 to t in free fall from level flight with horizontal
/// airspeed a: integral of sqrt(a^2 + (g t)^2) dt = (t sqrt(a^2 + g^2 t^2) + (a^2 / g) asinh(g t / a)) / 2.
double air_distance(double t) {
  const double a = kAirspeed0;
  return 0.5 * (t * std::sqrt(a * a + kG * kG * t * t) + a * a / kG * std::asinh(kG * t / a));
}

Model gust_model() {
  Environment env;
  FlatGravityParams g;
  g.g = kG;
  env.gravity = FlatGravityModel(g);
  WindParams w;
  w.steady_N = kWind_N;
  env.wind = WindModel(w);
  DiscreteGustParams rise;
  rise.start_time = kT0Rise;
  rise.length_B = Vec3::Constant(kDRise);
  rise.amplitude_B = Vec3(0.0, 0.0, kVmRise);
  DiscreteGustParams cycle;
  cycle.start_time = kT0Cycle;
  cycle.length_B = Vec3::Constant(kDCycle);
  cycle.amplitude_B = Vec3(kVmCycle, 0.0, 0.0);
  cycle.shape = DiscreteGustShape::full_cycle;
  env.gusts = {DiscreteGustModel(rise), DiscreteGustModel(cycle)};
  return Model(RigidBody(MassProperties{}), env, {});
}

StateVector start(const Model& m) {
  InitialCondition ic;
  ic.p_NoBo_N = Vec3(0.0, 0.0, -500.0);
  ic.velocity_kind = InitialCondition::Velocity::ned;
  ic.v_NB_N = Vec3(kGroundSpeed, 0.0, 0.0);
  return m.make_state(ic);
}

TEST(ModelGust, EachGustAddsOnePenetrationState) {
  const Model m = gust_model();
  ASSERT_EQ(m.state_count(), 15);
  EXPECT_EQ(m.gust_offset(), 13);
  const auto names = m.state_names();
  EXPECT_EQ(names[13], "gust0_x_m");
  EXPECT_EQ(names[14], "gust1_x_m");
  const StateVector x = start(m);
  EXPECT_EQ(x[13], 0.0);
  EXPECT_EQ(x[14], 0.0);
}

TEST(ModelGust, TheGustEntersTheWindTriangleAtAGivenPenetration) {
  const Model m = gust_model();
  StateVector x = start(m);
  for (double X : {0.0, 7.5, 25.0, 49.0, 60.0, 130.0}) {
    x[13] = X;
    x[14] = 0.4 * X;
    const FlightCondition fc = m.calc_flight_condition(2.0, x);
    const Vec3 gust(full_cycle(0.4 * X, kDCycle, kVmCycle), 0.0, rise_and_hold(X, kDRise, kVmRise));
    const Vec3 v_AB_B = Vec3(kGroundSpeed, 0.0, 0.0) - kWind_N - gust;  // body = NED here
    EXPECT_NEAR((fc.v_AB_B - v_AB_B).norm(), 0.0, 1e-12) << "x = " << X;
    EXPECT_NEAR((fc.gust.v_B - gust).norm(), 0.0, 1e-12) << "x = " << X;
    EXPECT_NEAR(fc.air.alpha, std::atan2(-gust.z(), kAirspeed0 - gust.x()), 1e-12) << "x = " << X;
    // The penetration is flown at the mean airspeed, without the gust in it.
    EXPECT_NEAR(fc.mean_airspeed, kAirspeed0, 1e-12);
  }
}

TEST(ModelGust, PenetrationRatesAreTheMeanAirspeedAfterTheStart) {
  const Model m = gust_model();
  const StateVector x = start(m);
  StateVector xdot(m.state_count());
  m.calc_derivative(0.2, x, Controls{}, StepInputs{}, xdot);
  EXPECT_EQ(xdot[13], 0.0);
  EXPECT_EQ(xdot[14], 0.0);
  m.calc_derivative(0.7, x, Controls{}, StepInputs{}, xdot);
  EXPECT_NEAR(xdot[13], kAirspeed0, 1e-12);
  EXPECT_EQ(xdot[14], 0.0);
  m.calc_derivative(1.0, x, Controls{}, StepInputs{}, xdot);
  EXPECT_NEAR(xdot[14], kAirspeed0, 1e-12);
}

TEST(ModelGust, AFlightThroughTwoGustsFollowsTheAnalyticShapes) {
  const Model m = gust_model();
  SimSettings s;
  s.duration = 3.0;
  s.step = 1e-3;
  s.output_interval = 0.01;
  // RK4 meets the jump of dx/dt at t0 inside at most one step: the distance is off by at most the
  // mean airspeed (< 50 m/s here) times one step; the smooth rest integrates to ~1e-12 m.
  const double tol_x = 50.0 * s.step;
  int samples = 0;
  double max_gust_error = 0.0;
  const SimResult r = simulate(m, start(m), s, {}, [&](const FlightCondition& fc, const StateVector& x) {
    ++samples;
    const double t = fc.t;
    const double x_rise = t >= kT0Rise ? air_distance(t) - air_distance(kT0Rise) : 0.0;
    const double x_cycle = t >= kT0Cycle ? air_distance(t) - air_distance(kT0Cycle) : 0.0;
    EXPECT_NEAR(x[13], x_rise, tol_x) << "t = " << t;
    EXPECT_NEAR(x[14], x_cycle, tol_x) << "t = " << t;
    // The gust at the state's penetration is the analytic shape to rounding ...
    const Vec3 gust(full_cycle(x[14], kDCycle, kVmCycle), 0.0, rise_and_hold(x[13], kDRise, kVmRise));
    EXPECT_NEAR((fc.gust.v_B - gust).norm(), 0.0, 1e-12) << "t = " << t;
    // ... and what the wind triangle removes from the ground velocity.
    const Vec3 removed = fc.v_B - fc.R_NB.transpose() * fc.v_NA_N - fc.v_AB_B;
    EXPECT_NEAR((removed - gust).norm(), 0.0, 1e-12) << "t = " << t;
    // At the analytic penetration the shape differs by at most its steepest slope times tol_x.
    const Vec3 analytic(full_cycle(x_cycle, kDCycle, kVmCycle), 0.0, rise_and_hold(x_rise, kDRise, kVmRise));
    max_gust_error = std::max(max_gust_error, (fc.gust.v_B - analytic).norm());
  });
  EXPECT_EQ(r.reason, StopReason::completed) << r.message;
  EXPECT_EQ(samples, 301);
  const double max_slope = std::hypot(kVmRise * kPiTest / (2.0 * kDRise), kVmCycle * kPiTest / (2.0 * kDCycle));
  EXPECT_LE(max_gust_error, max_slope * tol_x);
}

TEST(ModelGust, TheDerivativeDoesNotAllocate) {
  const Model m = gust_model();
  StateVector x = start(m);
  x[13] = 10.0;
  x[14] = 5.0;
  StateVector xdot(m.state_count());
  test::start_counting_allocations();
  for (int i = 0; i < 10; ++i) {
    m.calc_derivative(1.5, x, Controls{}, StepInputs{}, xdot);
  }
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  EXPECT_TRUE(xdot.allFinite());
}

}  // namespace
}  // namespace uavdyn
