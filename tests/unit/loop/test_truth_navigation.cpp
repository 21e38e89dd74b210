// TruthNavigation (loop/navigation.hpp) in its two modes. exact: roll, pitch, yaw are
// calc_euler_from_R_NB's, the course std::atan2's and the ground speed std::hypot's, bit for bit.
// autopilot: psi NaN; roll, pitch and course within 6 ulp of the exact mode's (fast_atan2's 4 ulp,
// plus one for sqrt(a^2 + b^2) in the pitch's cos; src/loop/internal/fast_atan2.hpp), the ground
// speed within 2 ulp (sqrt(a^2 + b^2) against hypot: three roundings under the root, halved, and
// the root's); the gimbal-lock rule the same; every other field the same doubles.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "uavdyn/loop/navigation.hpp"
#include "uavdyn/math/euler.hpp"

namespace uavdyn {
namespace {

double ulps(double a, double b) {
  if (a == b) {
    return 0.0;
  }
  const double ulp = std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b);
  return std::abs(a - b) / ulp;
}

FlightCondition condition(const EulerAngles& e, const Vec3& v_NB_N) {
  FlightCondition fc;
  fc.R_NB = calc_R_NB_from_euler(e);
  fc.v_NB_N = v_NB_N;
  fc.w_IB_B = Vec3(0.1, -0.2, 0.3);
  fc.geo.h = 120.0;
  fc.air.airspeed = 24.0;
  fc.air.beta = 0.01;
  fc.p_NoBo_N = Vec3(5.0, 6.0, -120.0);
  return fc;
}

void expect_modes(const EulerAngles& e, const Vec3& v_NB_N) {
  const FlightCondition fc = condition(e, v_NB_N);
  const ControllerInput in{1.5, nullptr, &fc};
  NavigationSolution exact, fast;
  TruthNavigation().update(in, nullptr, exact);
  TruthNavigation(TruthNavigationMode::autopilot).update(in, nullptr, fast);
  const EulerAngles ref = calc_euler_from_R_NB(fc.R_NB);
  const AutopilotInput& x = exact.autopilot;
  const AutopilotInput& f = fast.autopilot;
  EXPECT_EQ(x.phi, ref.roll);
  EXPECT_EQ(x.theta, ref.pitch);
  EXPECT_EQ(x.psi, ref.yaw);
  EXPECT_EQ(x.chi, std::atan2(v_NB_N.y(), v_NB_N.x()));
  EXPECT_EQ(x.groundspeed, std::hypot(v_NB_N.x(), v_NB_N.y()));
  EXPECT_LE(ulps(f.phi, x.phi), 6.0) << e.roll << " " << e.pitch << " " << e.yaw;
  EXPECT_LE(ulps(f.theta, x.theta), 6.0) << e.roll << " " << e.pitch << " " << e.yaw;
  EXPECT_TRUE(std::isnan(f.psi));
  EXPECT_LE(ulps(f.chi, x.chi), 4.0) << v_NB_N.transpose();
  EXPECT_LE(ulps(f.groundspeed, x.groundspeed), 2.0) << v_NB_N.transpose();
  EXPECT_EQ(fast.guidance.chi, f.chi);
  EXPECT_EQ(fast.guidance.groundspeed, f.groundspeed);
  EXPECT_EQ(f.t, x.t);
  EXPECT_EQ(f.p, x.p);
  EXPECT_EQ(f.q, x.q);
  EXPECT_EQ(f.r, x.r);
  EXPECT_EQ(f.h, x.h);
  EXPECT_EQ(f.airspeed, x.airspeed);
  EXPECT_EQ(f.beta, x.beta);
  EXPECT_EQ(f.h_dot, x.h_dot);
  EXPECT_EQ(fast.guidance.p_N, exact.guidance.p_N);
  EXPECT_EQ(fast.guidance.wind_N, exact.guidance.wind_N);
  EXPECT_EQ(fast.guidance.airspeed, exact.guidance.airspeed);
}

TEST(TruthNavigation, TheAutopilotModeIsTheExactModeToAFewUlp) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> pitch(-0.5 * kPi, 0.5 * kPi);
  std::uniform_real_distribution<double> speed(-40.0, 40.0);
  for (int i = 0; i < 20000; ++i) {
    expect_modes(EulerAngles{angle(rng), pitch(rng), angle(rng)}, Vec3(speed(rng), speed(rng), speed(rng)));
  }
}

TEST(TruthNavigation, GimbalLockAndCourseEdges) {
  for (const double p : {0.5 * kPi, -0.5 * kPi, std::nextafter(0.5 * kPi, 0.0)}) {
    expect_modes(EulerAngles{0.3, p, -1.2}, Vec3(20.0, 0.0, 0.0));
  }
  for (const Vec3& v : {Vec3(-20.0, 0.0, 0.0), Vec3(-20.0, -0.0, 1.0), Vec3(0.0, 20.0, 0.0), Vec3(0.0, -20.0, 0.0),
                        Vec3(-20.0, 20.0, 0.0), Vec3(20.0, -20.0, 0.0), Vec3(0.0, 0.0, -3.0)}) {
    expect_modes(EulerAngles{0.1, 0.2, 0.3}, v);
  }
  const FlightCondition fc = condition(EulerAngles{0.3, 0.5 * kPi, -1.2}, Vec3(20.0, 0.0, 0.0));
  NavigationSolution nav;
  TruthNavigation(TruthNavigationMode::autopilot).update(ControllerInput{0.0, nullptr, &fc}, nullptr, nav);
  EXPECT_EQ(nav.autopilot.phi, 0.0);  // the rule of calc_euler_from_R_NB: yaw carries it all
}

}  // namespace
}  // namespace uavdyn
