// The FlightLoop's rule for the sensor truth (loop/flight_loop.cpp): the wrench only when the
// accelerometer samples (SensorSuite::reads_forces), its angular acceleration only off the CG
// (reads_angular_acceleration). Reference: the same suite fed the full calc_sensor_truth at every
// sample; the readings must be the same doubles at every step, with noise on every sensor, the
// accelerometer at the CG or off it, at the step's rate or at one that is not a multiple of it,
// or not fitted.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "sensor_test_support.hpp"

namespace uavdyn {
namespace {

/// A wrench that changes with the flight condition (so that a stale one would show).
class StateWrench final : public ForceComponent {
 public:
  std::string_view name() const override { return "state_wrench"; }
  Wrench calc_wrench(const FlightCondition& fc, const Controls&, const StateVector&) const override {
    Wrench w;
    w.F_B = Vec3(-0.3, 0.2, -0.5).cwiseProduct(fc.v_B) + Vec3(1.0, 0.0, -9.0);
    w.M_B = Vec3(-0.05, -0.07, 0.02).cwiseProduct(fc.w_IB_B) + Vec3(0.0, 0.01, 0.0);
    return w;
  }
};

Model make_model() {
  MassProperties mp;
  mp.mass = 2.0;
  mp.I_Bo_B = make_inertia(0.1, 0.2, 0.25);
  std::vector<std::unique_ptr<ForceComponent>> c;
  c.push_back(std::make_unique<StateWrench>());
  Environment env;
  return Model(RigidBody(mp), env, std::move(c));
}

void expect_equal(const SensorReadings& a, const SensorReadings& b, int k) {
  EXPECT_EQ(a.accel_B_mps2, b.accel_B_mps2) << k;
  EXPECT_EQ(a.gyro_B_radps, b.gyro_B_radps) << k;
  EXPECT_EQ(a.mag_B, b.mag_B) << k;
  EXPECT_EQ(a.baro_pressure_pa, b.baro_pressure_pa) << k;
  EXPECT_EQ(a.diff_pressure_pa, b.diff_pressure_pa) << k;
  EXPECT_EQ(a.gps_p_N_m, b.gps_p_N_m) << k;
  EXPECT_EQ(a.gps_v_N_mps, b.gps_v_N_mps) << k;
}

/// 300 steps of 0.01 s through changing states; returns how many steps skipped the wrench.
int compare(const SensorSuiteParams& p) {
  const Model model = make_model();
  SensorSuite full(p, model), rule(p, model);
  int skipped = 0;
  for (int k = 0; k < 300; ++k) {
    const double t = 0.01 * k;
    InitialCondition ic;
    ic.p_NoBo_N = Vec3(25.0 * t, 3.0 * t, -100.0 - t);
    ic.v_B = Vec3(25.0 + t, 0.5 * t, 1.0 - t);
    ic.euler = {0.2 * t, 0.05 - 0.03 * t, 0.1 * t};
    ic.w_B = Vec3(0.3 - 0.1 * t, 0.1 * t, 0.2);
    const StateVector x = model.make_state(ic);
    const Controls u;
    const FlightCondition fc = model.calc_flight_condition(t, x, u);
    SensorTruth a, b;
    calc_sensor_truth(model, t, x, u, fc, a);
    if (k == 0) {
      full.reset(7, a);
      rule.reset(7, a);
      continue;
    }
    if (rule.reads_forces(t)) {
      calc_sensor_truth(model, t, x, u, fc, b, rule.reads_angular_acceleration());
    } else {
      b.t = t;
      b.fc = &fc;
      ++skipped;
    }
    full.sample(a);
    rule.sample(b);
    expect_equal(full.readings(), rule.readings(), k);
  }
  return skipped;
}

SensorSuiteParams noisy(double accel_rate_hz, const Vec3& r_BoS_B) {
  SensorSuiteParams p = SensorSuiteParams::mems_aerosonde();
  p.accelerometer.rate_hz = accel_rate_hz;
  p.accelerometer.r_BoS_B = r_BoS_B;
  p.accelerometer.errors.bias_walk = 0.01;
  p.gyro.errors.bias_walk = 0.001;
  return p;
}

TEST(SensorTruthSkip, AtTheCgEveryStepTheReadingsAreTheFullTruths) {
  SensorSuite s(noisy(100.0, Vec3::Zero()), make_model());
  EXPECT_FALSE(s.reads_angular_acceleration());
  EXPECT_EQ(compare(noisy(100.0, Vec3::Zero())), 0);
}

TEST(SensorTruthSkip, OffTheCgTheAngularAccelerationIsRead) {
  const Vec3 r(0.3, -0.1, 0.05);
  SensorSuite s(noisy(100.0, r), make_model());
  EXPECT_TRUE(s.reads_angular_acceleration());
  EXPECT_EQ(compare(noisy(100.0, r)), 0);
}

TEST(SensorTruthSkip, ASlowerAccelerometerSkipsTheWrenchBetweenItsSamples) {
  // 30 Hz on 100 Hz steps: a sample at the first step at or after each k / 30 s, 2 or 3 steps
  // apart; about 300 - 90 of the 299 steps skip.
  const int skipped = compare(noisy(30.0, Vec3(0.3, -0.1, 0.05)));
  EXPECT_GE(skipped, 200);
  EXPECT_LE(skipped, 215);
}

TEST(SensorTruthSkip, WithoutAnAccelerometerNoStepReadsForces) {
  SensorSuiteParams p = noisy(100.0, Vec3::Zero());
  p.accelerometer.enabled = false;
  SensorSuite s(p, make_model());
  EXPECT_FALSE(s.reads_angular_acceleration());
  EXPECT_EQ(compare(p), 299);
}

}  // namespace
}  // namespace uavdyn
