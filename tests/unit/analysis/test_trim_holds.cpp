// A trim holds: flying the nonlinear model from it for 60 s with the trim's controls and no
// other input keeps the airspeed, the flight-path angle and, in a turn, the radius.
//
// Bounds: the trim's residual is ~1e-15 m/s^2; the Aerosonde's spiral mode diverges at
// 0.089 1/s (x210 in 60 s) and RK4 at 0.01 s adds a truncation error of order (omega h)^5 per
// step at the turn rate omega = 0.17 rad/s, 1e-17. So a drift above 1e-6 m/s, 1e-7 rad or 1e-4 m
// would be a wrong trim (a residual of 1e-6 m/s^2 alone gives 6e-5 m/s in 60 s).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "trim_fixture.hpp"
#include "uavdyn/analysis/trim.hpp"
#include "uavdyn/sim/simulator.hpp"

namespace uavdyn {
namespace {

struct Drift {
  double airspeed = 0.0;  // max |Va - Va_trim| (m/s)
  double gamma = 0.0;     // max |gamma_a - gamma_trim| (rad)
  double radius = 0.0;    // max ||p_h - centre| - R| (m)
  double t_end = 0.0;
};

Drift fly_from_trim(const Model& m, double Va, double gamma, double radius) {
  const TrimResult r = trim(m, TrimSpec::steady(Va, gamma, radius));
  EXPECT_TRUE(r.converged) << r.message;
  SimSettings settings;
  settings.duration = 60.0;
  settings.step = 0.01;
  settings.output_interval = 0.5;
  Drift d;
  bool first = true;
  Vec3 centre = Vec3::Zero();
  const SimResult run = simulate(
      m, r.state, settings, [&](double) { return r.controls; },
      [&](const FlightCondition& fc, const StateVector&) {
        const Vec3 v_air_N = fc.R_NB * fc.v_AB_B;
        d.airspeed = std::max(d.airspeed, std::abs(fc.air.airspeed - Va));
        d.gamma = std::max(d.gamma, std::abs(std::asin(-v_air_N.z() / fc.air.airspeed) - gamma));
        if (std::isfinite(radius)) {
          // Centre of the circle: R to the right of the horizontal velocity at the start.
          const Vec3 horizontal(v_air_N.x(), v_air_N.y(), 0.0);
          if (first) {
            centre = fc.p_NoBo_N + radius * Vec3(-horizontal.y(), horizontal.x(), 0.0).normalized();
            first = false;
          }
          const Vec3 offset = fc.p_NoBo_N - centre;
          d.radius = std::max(d.radius, std::abs(std::hypot(offset.x(), offset.y()) - std::abs(radius)));
        }
        d.t_end = fc.t;
      });
  EXPECT_EQ(run.reason, StopReason::completed) << run.message;
  return d;
}

TEST(TrimHolds, StraightAndLevel) {
  const Drift d = fly_from_trim(test::book_model("aerosonde"), 25.0, 0.0, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(d.t_end, 60.0, 1e-9);
  EXPECT_LT(d.airspeed, 1e-6);
  EXPECT_LT(d.gamma, 1e-7);
}

TEST(TrimHolds, ClimbingTurns) {
  for (double radius : {150.0, -250.0}) {
    const Drift d = fly_from_trim(test::book_model("aerosonde"), 25.0, 0.05, radius);
    EXPECT_NEAR(d.t_end, 60.0, 1e-9);
    EXPECT_LT(d.airspeed, 1e-6) << radius;
    EXPECT_LT(d.gamma, 1e-7) << radius;
    EXPECT_LT(d.radius, 1e-4) << radius;
  }
}

}  // namespace
}  // namespace uavdyn
