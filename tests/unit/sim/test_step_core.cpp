// Tests of uavdyn/sim/step_core.hpp, the stepping core under simulate() and the Stepper (which
// tests/unit/sim/test_stepper.cpp and test_simulator.cpp test through their drivers). Here: the
// core alone against the analytic vacuum parabola, its time rule left to the driver, and the
// driver mistakes it refuses (a step that is not finite and > 0, a state of the wrong size).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "config_error.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/sim/step_core.hpp"

namespace uavdyn {
namespace {

constexpr double kG = 9.80665;

Model vacuum() {
  const Environment env;  // flat, constant g, US 1976
  return Model(RigidBody(MassProperties{}), env, {});
}

StateVector thrown(const Model& m) {
  InitialCondition ic;
  ic.p_NoBo_N = Vec3(0.0, 0.0, -100.0);
  ic.velocity_kind = InitialCondition::Velocity::ned;
  ic.v_NB_N = Vec3(20.0, 0.0, -10.0);  // 10 m/s up
  return m.make_state(ic);
}

TEST(StepCore, FollowsTheVacuumParabolaAndTakesTheDriversTimes) {
  const Model m = vacuum();
  StepCore core(m, StepCoreSettings{});
  core.reset(thrown(m), 5.0, Controls{});
  for (int n = 1; n <= 100; ++n) {
    ASSERT_TRUE(core.step(0.01, 5.0 + 0.01 * n, Controls{})) << core.message();
  }
  EXPECT_EQ(core.t(), 5.0 + 0.01 * 100);  // the time the driver gave, not a sum
  EXPECT_EQ(core.steps(), 100);
  // h(t) = 100 + 10 t - g t^2 / 2 after t = 1 s; RK4 is exact for a quadratic (to rounding).
  EXPECT_NEAR(core.flight_condition().geo.h, 100.0 + 10.0 - 0.5 * kG, 1e-9);
  EXPECT_NEAR(core.flight_condition().p_NoBo_N.x(), 20.0, 1e-9);
}

TEST(StepCore, StopsAtTheGroundAtTheAnalyticImpactTime) {
  const Model m = vacuum();
  StepCore core(m, StepCoreSettings{});
  core.reset(thrown(m), 0.0, Controls{});
  long n = 0;
  while (core.step(0.01, 0.01 * static_cast<double>(n + 1), Controls{})) {
    ++n;
  }
  ASSERT_EQ(core.reason(), StopReason::ground);
  // 100 + 10 t - g t^2 / 2 = 0.
  const double t_impact = (10.0 + std::sqrt(100.0 + 2.0 * kG * 100.0)) / kG;
  EXPECT_NEAR(core.t(), t_impact, 1e-9);
  EXPECT_EQ(core.message(), ground_stop_message(0.0, core.t()));
  EXPECT_FALSE(core.step(0.01, core.t() + 0.01, Controls{}));  // stopped: nothing happens
}

TEST(StepCoreHostileInput, RefusesAStepThatIsNotFiniteAndPositiveAndAStateOfTheWrongSize) {
  const Model m = vacuum();
  StepCore core(m, StepCoreSettings{});
  core.reset(thrown(m), 0.0, Controls{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(test::config_error_of([&] { core.step(nan, 0.01, Controls{}); }),
            "step core: h = nan s to t = 0.01 s: h must be finite and > 0, t finite");
  EXPECT_EQ(test::config_error_of([&] { core.step(-0.01, 0.01, Controls{}); }),
            "step core: h = -0.01 s to t = 0.01 s: h must be finite and > 0, t finite");
  EXPECT_EQ(test::config_error_of([&] { core.step(0.01, std::numeric_limits<double>::infinity(), Controls{}); }),
            "step core: h = 0.01 s to t = inf s: h must be finite and > 0, t finite");
  EXPECT_EQ(core.steps(), 0);  // nothing taken
  EXPECT_EQ(test::config_error_of([&] { core.reset(StateVector::Zero(12), 0.0, Controls{}); }),
            "step core: the state has 12 entries, the model needs 13");
  EXPECT_EQ(test::config_error_of([&] { core.reset(thrown(m), nan, Controls{}); }), "step core: t0_s = nan: must be finite");
}

}  // namespace
}  // namespace uavdyn
