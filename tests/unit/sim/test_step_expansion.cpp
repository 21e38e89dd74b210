// Tests of Model::expand_about (dynamics/model.hpp), the step's expansion of the geodetic position
// and the US 1976 atmosphere that the stepping core uses: the bundled Aerosonde over the rotating
// WGS-84 Earth with J2 gravitation and US 1976. The derivative at the expansion's point is the
// exact one bit for bit; nearby it is the exact one to the rounding that the expansions' own tests
// bound (tests/unit/frames/test_geodetic_expansion.cpp, tests/unit/env/test_atmosphere_expansion.cpp);
// a 60 s flight through the stepping core stays with the same flight integrated without it; and a
// reset makes a run independent of what the core flew before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_start.hpp"
#include "uavdyn/sim/control_timeline.hpp"
#include "uavdyn/sim/integrators.hpp"
#include "uavdyn/sim/step_core.hpp"

namespace uavdyn {
namespace {

namespace fs = std::filesystem;

/// The derivative near the point, relative to each entry's scale (its magnitude, at least 1):
/// calc_geodetic rounds h to 3e-9 m, and the expansion's h differs from it by up to 7e-9 m, which
/// moves the density by 1e-4 / m * 7e-9 m = 7e-13 relative, and the aerodynamic accelerations
/// (about g, 9.8 m/s^2) by 7e-12 m/s^2; the lateral and series terms are below that. A series
/// without its second-order height term would be 2e-5 m off at 16 m (3e-8 m/s^2).
constexpr double kDerivativeRelTol = 1e-11;
/// 60 s of flight (6000 RK4 steps of 10 ms) with and without the expansion: the per-step
/// difference of the accelerations (below 1e-11 m/s^2, as above) adds up to at most
/// 6000 * 0.01 s * 1e-11 = 6e-10 m/s and 60 s * 6e-10 m/s = 4e-8 m, if it never cancels.
constexpr double kVelocityTol_mps = 1e-8;
constexpr double kPositionTol_m = 1e-6;

Scenario realistic_aerosonde() {
  Scenario sc =
      load_scenario((fs::path(UAVDYN_SOURCE_DIR) / "examples" / "aerosonde" / "doublet_in_turbulence.yaml").string());
  sc.earth.kind = EarthKind::ellipsoidal;
  sc.gravity = GravitationParams{};
  sc.atmosphere = Us1976Params{};
  sc.turbulence.reset();  // the exact loop below holds no noise
  return sc;
}

struct Flight {
  Model model;
  ScenarioStart start;
  Controls u;
};

Flight make_flight() {
  const Scenario sc = realistic_aerosonde();
  Model model = build_model(sc);
  ScenarioStart start = make_scenario_start(sc, model);
  const Controls u = ControlTimeline(start.controls).at(0.0);
  return Flight{std::move(model), std::move(start), u};
}

double worst_relative(const StateVector& a, const StateVector& b) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(1.0, std::abs(b[i])));
  }
  return worst;
}

TEST(StepExpansion, TheDerivativeAtItsPointIsTheExactOneBitForBit) {
  const Flight f = make_flight();
  DerivativeData data = f.model.make_data();
  DerivativeData exact_data = f.model.make_data();
  f.model.expand_about(f.start.state, data);
  StateVector expanded(f.model.state_count());
  StateVector exact(f.model.state_count());
  f.model.calc_derivative(0.0, f.start.state, f.u, StepInputs{}, expanded, &data);
  f.model.calc_derivative(0.0, f.start.state, f.u, StepInputs{}, exact, &exact_data);
  for (Eigen::Index i = 0; i < exact.size(); ++i) {
    EXPECT_EQ(expanded[i], exact[i]) << i;
  }
  // The evaluations' flight conditions, held by their scratch.
  const FlightCondition& a = data.flight_condition();
  const FlightCondition& b = exact_data.flight_condition();
  EXPECT_EQ(a.geo.lat, b.geo.lat);
  EXPECT_EQ(a.geo.lon, b.geo.lon);
  EXPECT_EQ(a.geo.h, b.geo.h);
  EXPECT_EQ(a.atmosphere.density, b.atmosphere.density);
  EXPECT_EQ(a.qbar, b.qbar);
  EXPECT_TRUE(a.R_NB == b.R_NB);
}

TEST(StepExpansion, TheDerivativeNearItsPointIsTheExactOneToRounding) {
  const Flight f = make_flight();
  DerivativeData data = f.model.make_data();
  f.model.expand_about(f.start.state, data);
  StateVector expanded(f.model.state_count());
  StateVector exact(f.model.state_count());
  double worst = 0.0;
  // Along each axis and diagonally, up to the series' 16 m, and the air data with them.
  for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, -1, 1).normalized()}) {
    for (const double r : {-16.0, -8.0, -0.25, 0.25, 8.0, 16.0}) {
      StateVector x = f.start.state;
      x.segment<3>(StateIndex::kPosition) += r * dir;
      x[StateIndex::kVelocity] += 0.1 * r;  // another airspeed
      f.model.calc_derivative(0.0, x, f.u, StepInputs{}, expanded, &data);
      f.model.calc_derivative(0.0, x, f.u, StepInputs{}, exact);
      const double w = worst_relative(expanded, exact);
      EXPECT_LE(w, kDerivativeRelTol) << "r = " << r << " along " << dir.transpose();
      worst = std::max(worst, w);
    }
  }
  std::printf("[ max err  ] the derivative within 16 m: %.3g relative\n", worst);
}

TEST(StepExpansion, MovesItsPointOnlyBeyondHalfTheSeriesRadius) {
  const Flight f = make_flight();
  DerivativeData data = f.model.make_data();
  f.model.expand_about(f.start.state, data);
  StateVector x = f.start.state;
  x.segment<3>(StateIndex::kPosition) += Vec3(0.0, 0.0, Model::kReexpandDistance);  // stays
  f.model.expand_about(x, data);
  StateVector at_start(f.model.state_count());
  StateVector exact(f.model.state_count());
  f.model.calc_derivative(0.0, f.start.state, f.u, StepInputs{}, at_start, &data);
  f.model.calc_derivative(0.0, f.start.state, f.u, StepInputs{}, exact);
  EXPECT_TRUE(at_start == exact);                               // still expanded about the start
  x.segment<3>(StateIndex::kPosition) += Vec3(0.0, 0.0, 0.01);  // moves
  f.model.expand_about(x, data);
  f.model.calc_derivative(0.0, x, f.u, StepInputs{}, at_start, &data);
  f.model.calc_derivative(0.0, x, f.u, StepInputs{}, exact);
  EXPECT_TRUE(at_start == exact);  // expanded about x now
  data.clear_expansion();
  f.model.calc_derivative(0.0, f.start.state, f.u, StepInputs{}, at_start, &data);
  f.model.calc_derivative(0.0, f.start.state, f.u, StepInputs{}, exact);
  EXPECT_TRUE(at_start == exact);
}

TEST(StepExpansion, ASixtySecondFlightStaysWithTheExactIntegration) {
  const Flight f = make_flight();
  StepCore core(f.model, StepCoreSettings{});
  core.reset(f.start.state, 0.0, f.u);
  StateVector x = f.start.state;
  const auto exact = [&](double t, const StateVector& xx, StateVector& xd) {
    f.model.calc_derivative(t, xx, f.u, StepInputs{}, xd);
  };
  Rk4Workspace ws;
  double t = 0.0;
  constexpr int kSteps = 6000;
  for (int n = 1; n <= kSteps; ++n) {
    ASSERT_TRUE(core.step(0.01, 0.01 * n, f.u)) << core.message();
    ASSERT_EQ(rk4_step(exact, t, x, 0.01, ws), StepStatus::ok);
    normalize_attitude(x);
  }
  const double dp = (core.x().segment<3>(StateIndex::kPosition) - x.segment<3>(StateIndex::kPosition)).norm();
  const double dv = (core.x().segment<3>(StateIndex::kVelocity) - x.segment<3>(StateIndex::kVelocity)).norm();
  std::printf("[ max err  ] after 60 s: position %.3g m, velocity %.3g m/s\n", dp, dv);
  EXPECT_LE(dp, kPositionTol_m);
  EXPECT_LE(dv, kVelocityTol_mps);
  // The flight went somewhere: 1.5 km, so that the expansion moved its point about 190 times.
  EXPECT_GT((x.segment<3>(StateIndex::kPosition) - f.start.state.segment<3>(StateIndex::kPosition)).norm(), 1000.0);
}

TEST(StepExpansion, AResetRunDoesNotDependOnWhatTheCoreFlewBefore) {
  const Flight f = make_flight();
  StepCore fresh(f.model, StepCoreSettings{});
  StepCore reused(f.model, StepCoreSettings{});
  StateVector moved = f.start.state;
  moved.segment<3>(StateIndex::kPosition) += Vec3(3.0, -2.0, 1.0);  // within 8 m of the start
  reused.reset(moved, 0.0, f.u);
  for (int n = 1; n <= 10; ++n) {
    ASSERT_TRUE(reused.step(0.01, 0.01 * n, f.u));
  }
  fresh.reset(f.start.state, 0.0, f.u);
  reused.reset(f.start.state, 0.0, f.u);
  for (int n = 1; n <= 100; ++n) {
    ASSERT_TRUE(fresh.step(0.01, 0.01 * n, f.u));
    ASSERT_TRUE(reused.step(0.01, 0.01 * n, f.u));
  }
  EXPECT_TRUE(fresh.x() == reused.x());
}

}  // namespace
}  // namespace uavdyn
