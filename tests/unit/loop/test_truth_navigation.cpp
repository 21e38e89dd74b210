// TruthNavigation (loop/navigation.hpp) with and without the heading: roll and pitch equal
// calc_euler_from_R_NB's bit for bit in every attitude, gimbal lock included; psi is the yaw with
// the heading and NaN without it; the rest of the solution does not depend on the choice.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "uavdyn/loop/navigation.hpp"
#include "uavdyn/math/euler.hpp"

namespace uavdyn {
namespace {

FlightCondition condition(const EulerAngles& e) {
  FlightCondition fc;
  fc.R_NB = calc_R_NB_from_euler(e);
  fc.v_NB_N = Vec3(20.0, -7.0, 1.5);
  fc.w_IB_B = Vec3(0.1, -0.2, 0.3);
  fc.geo.h = 120.0;
  fc.air.airspeed = 24.0;
  fc.air.beta = 0.01;
  fc.p_NoBo_N = Vec3(5.0, 6.0, -120.0);
  return fc;
}

void expect_same_attitude(const EulerAngles& e) {
  const FlightCondition fc = condition(e);
  const ControllerInput in{1.5, nullptr, &fc};
  NavigationSolution with, without;
  TruthNavigation().update(in, nullptr, with);
  TruthNavigation(false).update(in, nullptr, without);
  const EulerAngles ref = calc_euler_from_R_NB(fc.R_NB);
  EXPECT_EQ(with.autopilot.phi, ref.roll);
  EXPECT_EQ(with.autopilot.theta, ref.pitch);
  EXPECT_EQ(with.autopilot.psi, ref.yaw);
  EXPECT_EQ(without.autopilot.phi, ref.roll) << e.roll << " " << e.pitch << " " << e.yaw;
  EXPECT_EQ(without.autopilot.theta, ref.pitch) << e.roll << " " << e.pitch << " " << e.yaw;
  EXPECT_TRUE(std::isnan(without.autopilot.psi));
  EXPECT_EQ(without.autopilot.chi, with.autopilot.chi);
  EXPECT_EQ(without.autopilot.groundspeed, with.autopilot.groundspeed);
  EXPECT_EQ(without.autopilot.h_dot, with.autopilot.h_dot);
  EXPECT_EQ(without.guidance.p_N, with.guidance.p_N);
}

TEST(TruthNavigation, RollAndPitchWithoutTheHeadingAreCalcEulersBitForBit) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> pitch(-0.5 * kPi, 0.5 * kPi);
  for (int i = 0; i < 1000; ++i) {
    expect_same_attitude(EulerAngles{angle(rng), pitch(rng), angle(rng)});
  }
}

TEST(TruthNavigation, RollAndPitchWithoutTheHeadingAtGimbalLock) {
  for (const double p : {0.5 * kPi, -0.5 * kPi, std::nextafter(0.5 * kPi, 0.0)}) {
    expect_same_attitude(EulerAngles{0.3, p, -1.2});
  }
  const FlightCondition fc = condition(EulerAngles{0.3, 0.5 * kPi, -1.2});
  NavigationSolution nav;
  TruthNavigation(false).update(ControllerInput{0.0, nullptr, &fc}, nullptr, nav);
  EXPECT_EQ(nav.autopilot.phi, 0.0);  // the rule of calc_euler_from_R_NB: yaw carries it all
}

}  // namespace
}  // namespace uavdyn
