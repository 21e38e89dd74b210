// The simulator: output on exact times, the ground stop located at the analytic impact time, and
// the stop rules for a non-finite state and for leaving the atmosphere; both integrators against
// the analytic vacuum trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/sim/simulator.hpp"

namespace uavdyn {
namespace {

constexpr double kG = 9.80665;

/// A force that is zero until t_bad, then NaN (to provoke the non-finite stop).
class NanAfter final : public ForceComponent {
 public:
  explicit NanAfter(double t_bad) : t_bad_(t_bad) {}
  std::string_view name() const override { return "nan_after"; }
  Wrench calc_wrench(const FlightCondition& fc, const Controls&, const StateVector&) const override {
    Wrench w;
    if (fc.t >= t_bad_) {
      w.F_B.x() = std::numeric_limits<double>::quiet_NaN();
    }
    return w;
  }

 private:
  double t_bad_;
};

// A vacuum over a flat Earth with constant gravity: the exact solution is a parabola.
Model vacuum_model(std::vector<std::unique_ptr<ForceComponent>> components = {}) {
  Environment env;  // flat, constant g = 9.80665, US 1976
  return Model(RigidBody(MassProperties{}), env, std::move(components));
}

StateVector launch(const Model& model, double h0, const Vec3& v_N) {
  InitialCondition ic;
  ic.p_NoBo_N = Vec3(0.0, 0.0, -h0);
  ic.velocity_kind = InitialCondition::Velocity::ned;
  ic.v_NB_N = v_N;
  return model.make_state(ic);
}

struct Recorded {
  std::vector<double> t, h, north;
};

SimResult run(const Model& model, const StateVector& x0, const SimSettings& s, Recorded& rec) {
  return simulate(model, x0, s, {}, [&](const FlightCondition& fc, const StateVector&) {
    rec.t.push_back(fc.t);
    rec.h.push_back(fc.geo.h);
    rec.north.push_back(fc.p_NoBo_N.x());
  });
}

class BothIntegrators : public ::testing::TestWithParam<IntegratorKind> {};

TEST_P(BothIntegrators, SamplesLandOnExactOutputTimesAndFollowTheParabola) {
  const Model model = vacuum_model();
  SimSettings s;
  s.integrator = GetParam();
  s.duration = 2.05;       // not a multiple of the output interval: a last sample at 2.05 s
  s.step = 0.03;           // not a divisor of the output interval
  s.output_interval = 0.1;
  s.rtol = s.atol = 1e-12;
  Recorded rec;
  const SimResult r = run(model, launch(model, 500.0, Vec3(20.0, 0.0, -15.0)), s, rec);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  ASSERT_EQ(rec.t.size(), 22u);  // 0, 0.1, ..., 2.0 and 2.05
  for (size_t k = 0; k + 1 < rec.t.size(); ++k) {
    EXPECT_EQ(rec.t[k], static_cast<double>(k) * 0.1) << "sample " << k;
  }
  EXPECT_EQ(rec.t.back(), 2.05);
  // Both methods integrate a quadratic exactly (RK4 is exact for polynomials of degree <= 4).
  for (size_t k = 0; k < rec.t.size(); ++k) {
    const double t = rec.t[k];
    EXPECT_NEAR(rec.h[k], 500.0 + 15.0 * t - 0.5 * kG * t * t, 1e-9);
    EXPECT_NEAR(rec.north[k], 20.0 * t, 1e-9);
  }
}

TEST_P(BothIntegrators, GroundStopAtTheAnalyticImpactTime) {
  const Model model = vacuum_model();
  SimSettings s;
  s.integrator = GetParam();
  s.duration = 100.0;
  s.step = 0.05;
  s.rtol = s.atol = 1e-12;
  Recorded rec;
  const double h0 = 100.0, climb = 5.0;
  const SimResult r = run(model, launch(model, h0, Vec3(0.0, 0.0, -climb)), s, rec);
  ASSERT_EQ(r.reason, StopReason::ground) << r.message;
  // h(t) = h0 + climb t - g t^2 / 2 = 0
  const double t_impact = (climb + std::sqrt(climb * climb + 2.0 * kG * h0)) / kG;
  EXPECT_NEAR(r.t_end, t_impact, 1e-9);
  EXPECT_EQ(rec.t.back(), r.t_end);
  EXPECT_NEAR(rec.h.back(), 0.0, 1e-7);
  EXPECT_NE(r.message.find("reached the ground"), std::string::npos);
}

TEST_P(BothIntegrators, NonFiniteStateStopsTheRunAndSaysWhen) {
  std::vector<std::unique_ptr<ForceComponent>> comps;
  comps.push_back(std::make_unique<NanAfter>(1.0));
  const Model model = vacuum_model(std::move(comps));
  SimSettings s;
  s.integrator = GetParam();
  s.duration = 5.0;
  s.step = 0.01;
  Recorded rec;
  const SimResult r = run(model, launch(model, 1000.0, Vec3::Zero()), s, rec);
  EXPECT_EQ(r.reason, StopReason::nonfinite) << r.message;
  EXPECT_LE(r.t_end, 1.0);
  EXPECT_GT(r.t_end, 0.9);
  EXPECT_NE(r.message.find("non-finite"), std::string::npos) << r.message;
  for (double h : rec.h) {
    EXPECT_TRUE(std::isfinite(h));  // no garbage in the log
  }
}

TEST_P(BothIntegrators, LeavingTheAtmosphereStopsTheRun) {
  const Model model = vacuum_model();
  SimSettings s;
  s.integrator = GetParam();
  s.duration = 100.0;
  s.step = 0.1;
  Recorded rec;
  // 2 km/s straight up from 80 km: above 86 km after about 3 s.
  const SimResult r = run(model, launch(model, 80000.0, Vec3(0.0, 0.0, -2000.0)), s, rec);
  EXPECT_EQ(r.reason, StopReason::atmosphere_range) << r.message;
  EXPECT_LT(r.t_end, 3.5);
  EXPECT_NE(r.message.find("valid range"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Integrators, BothIntegrators, ::testing::Values(IntegratorKind::rk4, IntegratorKind::dp45),
                         [](const ::testing::TestParamInfo<IntegratorKind>& p) {
                           return std::string(p.param == IntegratorKind::rk4 ? "rk4" : "dp45");
                         });

// The RK4 time rule t = t_anchor + n h (sim/step_core.hpp): a run whose output interval is a
// multiple of the step takes duration / step steps, each state at a whole multiple of the step from
// the last output, and the output times are exact. Summing h instead (600 s of 0.01 s) falls short
// of 600 s by rounding and takes one more, tiny, step.
TEST(Simulator, Rk4TakesDurationOverStepStepsWithOutputOnlyAtTheEnd) {
  Environment env;
  FlatGravityParams g;
  g.g = 1e-6;  // nearly weightless, so that 600 s of flight stay inside the atmosphere
  env.gravity = FlatGravityModel(g);
  const Model model(RigidBody(MassProperties{}), env, {});
  SimSettings s;
  s.integrator = IntegratorKind::rk4;
  s.duration = 600.0;
  s.step = 0.01;
  s.output_interval = 600.0;
  s.stop_at_ground = false;
  Recorded rec;
  const SimResult r = run(model, launch(model, 1000.0, Vec3(10.0, 0.0, 0.0)), s, rec);
  EXPECT_EQ(r.reason, StopReason::completed) << r.message;
  EXPECT_EQ(r.steps, 60000);
  EXPECT_EQ(r.t_end, 600.0);
  ASSERT_EQ(rec.t.size(), 2u);
  EXPECT_EQ(rec.t.back(), 600.0);
  EXPECT_NEAR(rec.north.back(), 6000.0, 1e-6);  // 10 m/s for 600 s
  // Output every 0.1 s over 60 s: 10 steps between outputs, 6,000 in all, each sample at k * 0.1.
  s.duration = 60.0;
  s.output_interval = 0.1;
  Recorded every;
  EXPECT_EQ(run(model, launch(model, 1000.0, Vec3(10.0, 0.0, 0.0)), s, every).steps, 6000);
  ASSERT_EQ(every.t.size(), 601u);
  for (std::size_t k = 0; k < every.t.size(); ++k) {
    EXPECT_EQ(every.t[k], static_cast<double>(k) * 0.1) << k;
  }
}

TEST(Simulator, RejectsBadSettings) {
  const Model model = vacuum_model();
  SimSettings s;
  s.step = -1.0;
  EXPECT_THROW(simulate(model, launch(model, 10.0, Vec3::Zero()), s, {}, {}), ConfigError);
}

}  // namespace
}  // namespace uavdyn
