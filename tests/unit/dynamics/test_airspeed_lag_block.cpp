// Tests of uavdyn/dynamics/airspeed_lag_block.hpp, and through it of the state-block mechanism: a
// block given to the Model gets its place in the layout, its names, its rates, its trim condition,
// its initial value and its log column with no edit anywhere else. References: the analytic
// first-order step response V_i(t) = Va + (V_i(0) - Va) exp(-t / tau) at a constant airspeed, and
// the lag's equilibrium V_i = Va.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "uavdyn/analysis/linearize.hpp"
#include "uavdyn/analysis/trim.hpp"
#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/airspeed_lag_block.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/sim/log_columns.hpp"
#include "uavdyn/sim/step_core.hpp"

namespace uavdyn {
namespace {

constexpr double kTau = 0.2;  // s

// The README's Aerosonde in calm air (its turbulence left out), so that a trimmed flight keeps its
// airspeed constant.
Model aerosonde_with_lag() {
  Scenario sc = load_scenario(std::string(UAVDYN_SOURCE_DIR) + "/examples/aerosonde/doublet_in_turbulence.yaml");
  sc.turbulence.reset();
  sc.gusts.clear();
  std::vector<std::unique_ptr<StateBlock>> blocks;
  blocks.push_back(std::make_unique<AirspeedLagBlock>(kTau));
  return build_model(sc, std::move(blocks));
}

TrimSpec level_flight() { return TrimSpec::steady(25.0); }  // at the default height, 100 m

TEST(AirspeedLagBlock, IsLaidOutLastAndNamedInTheStatesAndTheLog) {
  const Model m = aerosonde_with_lag();
  const std::vector<std::string> names = m.state_names();
  ASSERT_EQ(static_cast<int>(names.size()), m.state_count());
  EXPECT_EQ(names.back(), "airspeed_lag_mps");
  EXPECT_EQ(m.blocks().back()->state_offset(), m.state_count() - 1);
  const std::vector<std::string> columns = log_column_names(m);
  EXPECT_EQ(std::count(columns.begin(), columns.end(), "airspeed_lag_mps"), 1);
}

TEST(AirspeedLagBlock, TrimsAtTheAirspeedAndAddsItsRateToTheResiduals) {
  const Model m = aerosonde_with_lag();
  const TrimResult r = trim(m, level_flight());
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(r.residual_names.back(), "airspeed_lag_mps_dot");
  EXPECT_NEAR(r.state[m.state_count() - 1], 25.0, 1e-9);  // V_i = Va at the equilibrium
}

TEST(AirspeedLagBlock, LinearizesToItsPoleAndItsAirspeedInput) {
  const Model m = aerosonde_with_lag();
  const TrimResult r = trim(m, level_flight());
  ASSERT_TRUE(r.converged) << r.message;
  const LinearModel lm = linearize(m, r.state, r.controls);
  ASSERT_EQ(lm.state_names.back(), "airspeed_lag_mps");
  const Eigen::Index i = static_cast<Eigen::Index>(lm.state_names.size()) - 1;
  // d(V_i')/dV_i = -1/tau; the lag reads nothing else of the block's own states. Central
  // differences of a linear function are exact to rounding (the step is about 1e-5 relative).
  EXPECT_NEAR(lm.A(i, i), -1.0 / kTau, 1e-6);
  // d(V_i')/du_B = (1/tau) dVa/du_B = u_B / (Va tau) in calm air (Va = |v_B|).
  const auto col = [&](const std::string& name) {
    const auto it = std::find(lm.state_names.begin(), lm.state_names.end(), name);
    return static_cast<Eigen::Index>(it - lm.state_names.begin());
  };
  const double u_B = r.state[StateIndex::kVelocity];
  EXPECT_NEAR(lm.A(i, col("u_mps")), u_B / 25.0 / kTau, 1e-6);
}

TEST(AirspeedLagBlock, FollowsTheFirstOrderStepResponseInASteadyFlight) {
  const Model m = aerosonde_with_lag();
  const TrimResult r = trim(m, level_flight());
  ASSERT_TRUE(r.converged) << r.message;
  StateVector x = r.state;
  const int i = m.state_count() - 1;
  x[i] = 20.0;  // 5 m/s below the airspeed
  StepCore core(m, StepCoreSettings{});
  core.reset(x, 0.0, r.controls);
  for (int n = 1; n <= 100; ++n) {  // 1 s at 10 ms
    ASSERT_TRUE(core.step(0.01, 0.01 * n, r.controls)) << core.message();
  }
  // The trimmed flight holds Va = 25 m/s (to the trim's 1e-9 residual and the lag's own drift of
  // nothing: the block does not act on the airframe). RK4's error on exp(-t / tau) at h / tau =
  // 0.05 is about (h / tau)^4 / 120 per step of the 5 m/s deviation: below 1e-6 m/s over 100 steps.
  EXPECT_NEAR(core.flight_condition().air.airspeed, 25.0, 1e-6);
  EXPECT_NEAR(core.x()[i], 25.0 - 5.0 * std::exp(-1.0 / kTau), 1e-6);
}

TEST(AirspeedLagBlock, RejectsATimeConstantThatIsNotPositive) {
  for (double tau : {0.0, -1.0, std::nan("")}) {
    try {
      AirspeedLagBlock b(tau);
      ADD_FAILURE() << "no ConfigError for " << tau;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("airspeed_lag.time_constant_s"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace uavdyn
