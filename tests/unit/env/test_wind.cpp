// Tests of uavdyn/env/wind.hpp: the steady wind, linear shear and the power-law and logarithmic
// profiles with height. Independent references: the closed-form profiles evaluated here (with
// heights chosen so that the factor is an exact number: (z/z_ref)^p = 2, ln(z/z0)/ln(z_ref/z0) =
// 1/2), hand values computed apart (Python), and the MIL-F-8785C 3.7.3 Category C example
// (z0 = 0.15 ft, W20 at 20 ft); and each validation message.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "allocation_counter.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/env/wind.hpp"

namespace uavdyn {
namespace {

/// pow and log of exact arguments differ from the correctly rounded result by an ulp or two; times
/// |v_ref| = 10 m/s and a factor up to 2: a few 1e-15 m/s.
constexpr double kProfileTol = 1e-13;  // m/s
constexpr double kFt = 0.3048;         // m per ft, exact

const Vec3 kSteady(8.0, -6.0, 0.0);  // |v| = 10 m/s at the reference height

std::string message_of(const auto& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

WindParams power_law(double z_ref, double p, double terrain = 0.0) {
  WindParams w;
  w.steady_N = kSteady;
  w.shear = WindShearKind::power_law;
  w.reference_height = z_ref;
  w.exponent = p;
  w.terrain_height = terrain;
  return w;
}

WindParams logarithmic(double z_ref, double z0, double terrain = 0.0) {
  WindParams w;
  w.steady_N = kSteady;
  w.shear = WindShearKind::logarithmic;
  w.reference_height = z_ref;
  w.roughness_length = z0;
  w.terrain_height = terrain;
  return w;
}

void expect_wind(const WindModel& m, double h, double factor, const char* what) {
  const Vec3 v = m.calc_wind_N(h);
  SCOPED_TRACE(what);
  EXPECT_NEAR(v.x(), kSteady.x() * factor, kProfileTol) << "h = " << h;
  EXPECT_NEAR(v.y(), kSteady.y() * factor, kProfileTol) << "h = " << h;
  EXPECT_EQ(v.z(), 0.0);
}

TEST(Wind, SteadyAndLinearShear) {
  WindParams w;
  w.steady_N = kSteady;
  const WindModel steady(w);
  EXPECT_EQ(steady.calc_wind_N(-50.0), kSteady);
  EXPECT_EQ(steady.calc_wind_N(3000.0), kSteady);
  w.shear = WindShearKind::linear;
  w.gradient_N = Vec3(0.0, 0.01, 0.0);
  w.reference_height = 100.0;
  const WindModel linear(w);
  EXPECT_NEAR((linear.calc_wind_N(600.0) - (kSteady + Vec3(0.0, 5.0, 0.0))).norm(), 0.0, kProfileTol);
  EXPECT_NEAR((linear.calc_wind_N(0.0) - (kSteady - Vec3(0.0, 1.0, 0.0))).norm(), 0.0, kProfileTol);
}

// is_calm (the flight condition skips the wind when it holds) must agree with calc_wind_N: zero at
// every height exactly when it says calm.
TEST(Wind, CalmExactlyWhenTheWindIsZeroAtEveryHeight) {
  const double heights[] = {-50.0, 0.0, 1.0, 100.0, 3000.0};
  auto zero_everywhere = [&](const WindModel& m) {
    for (double h : heights) {
      if (!m.calc_wind_N(h).isZero(0.0)) {
        return false;
      }
    }
    return true;
  };
  WindParams calm_linear;  // zero steady wind, linear shear with zero gradient
  calm_linear.shear = WindShearKind::linear;
  WindParams sheared = calm_linear;  // zero at h_ref only
  sheared.gradient_N = Vec3(0.0, 0.0, 1e-3);
  WindParams steady;
  steady.steady_N = Vec3(0.0, -1e-9, 0.0);
  WindParams zero_profile = power_law(10.0, 0.2);
  zero_profile.steady_N = Vec3::Zero();
  const struct {
    const char* what;
    WindParams params;
    bool calm;
  } cases[] = {{"default", WindParams{}, true},
               {"linear, no gradient", calm_linear, true},
               {"linear shear", sheared, false},
               {"tiny steady wind", steady, false},
               {"power law of zero", zero_profile, true},
               {"power law", power_law(10.0, 0.2), false},
               {"logarithmic", logarithmic(10.0, 0.5), false}};
  for (const auto& c : cases) {
    const WindModel m(c.params);
    EXPECT_EQ(m.is_calm(), c.calm) << c.what;
    EXPECT_EQ(zero_everywhere(m), c.calm) << c.what;
  }
}

TEST(Wind, PowerLawFollowsTheAnalyticProfile) {
  const WindModel half(power_law(10.0, 0.5));
  expect_wind(half, 10.0, 1.0, "at the reference height");
  expect_wind(half, 40.0, 2.0, "(40/10)^0.5 = 2");
  expect_wind(half, 2.5, 0.5, "(2.5/10)^0.5 = 1/2");
  for (double z : {0.01, 0.3, 7.0, 55.5, 1234.0}) {
    expect_wind(half, z, std::sqrt(z / 10.0), "sqrt(z / 10)");
  }
  // The open-terrain 1/7 law: (80/10)^(1/7) = 2^(3/7) = 1.3459001926323562 (by hand, Python).
  const WindModel seventh(power_law(10.0, 1.0 / 7.0));
  expect_wind(seventh, 80.0, 1.3459001926323562, "2^(3/7)");
  // Zero at and below the ground.
  expect_wind(seventh, 0.0, 0.0, "at the ground");
  expect_wind(seventh, -3.0, 0.0, "below the ground");
  // Exponent 0: uniform above the ground.
  expect_wind(WindModel(power_law(10.0, 0.0)), 500.0, 1.0, "p = 0");
}

TEST(Wind, PowerLawHeightsAreAboveTheTerrain) {
  const WindModel m(power_law(10.0, 0.5, 1000.0));  // terrain at 1000 m above the ellipsoid
  expect_wind(m, 1010.0, 1.0, "reference height above the terrain");
  expect_wind(m, 1040.0, 2.0, "40 m above the terrain");
  expect_wind(m, 999.0, 0.0, "below the terrain");
  expect_wind(m, 40.0, 0.0, "40 m above the ellipsoid is below the terrain");
}

TEST(Wind, LogarithmicFollowsTheAnalyticProfile) {
  const WindModel m(logarithmic(10.0, 0.1));  // ln(z_ref / z0) = ln 100
  expect_wind(m, 10.0, 1.0, "at the reference height");
  expect_wind(m, 1.0, 0.5, "ln 10 / ln 100");
  expect_wind(m, 100.0, 1.5, "ln 1000 / ln 100");
  for (double z : {0.11, 0.5, 3.0, 42.0, 900.0}) {
    expect_wind(m, z, std::log10(z / 0.1) / 2.0, "log10(z / z0) / 2");
  }
  expect_wind(m, 0.1, 0.0, "at z0");
  expect_wind(m, 0.05, 0.0, "below z0");
  expect_wind(m, -1.0, 0.0, "below the ground");
  // Terrain offset.
  const WindModel high(logarithmic(10.0, 0.1, 250.0));
  expect_wind(high, 251.0, 0.5, "1 m above terrain at 250 m");
  expect_wind(high, 1.0, 0.0, "below the terrain");
}

TEST(Wind, MilF8785cCategoryCExample) {
  // u_w = W20 ln(h / z0) / ln(20 / z0), z0 = 0.15 ft (Category C). Hand values (Python):
  // h = 300 ft: 1.5534706666098466; h = 1000 ft: 1.7995383467138506.
  const WindModel m(logarithmic(20.0 * kFt, 0.15 * kFt));
  expect_wind(m, 300.0 * kFt, 1.5534706666098466, "300 ft");
  expect_wind(m, 1000.0 * kFt, 1.7995383467138506, "1000 ft");
  expect_wind(m, 20.0 * kFt, 1.0, "20 ft");
}

TEST(Wind, ProfilesAreContinuousAtTheGround) {
  // The power law (p > 0) tends to 0 at the ground; the log profile to 0 at z0.
  const WindModel p(power_law(10.0, 0.2));
  EXPECT_LT(p.calc_wind_N(1e-9).norm(), 10.0 * std::pow(1e-10, 0.2) * 1.000001);
  const WindModel l(logarithmic(10.0, 0.1));
  EXPECT_LT(l.calc_wind_N(0.1 * (1.0 + 1e-9)).norm(), 1e-8);
}

TEST(Wind, EvaluationDoesNotAllocate) {
  const WindModel p(power_law(10.0, 0.2));
  const WindModel l(logarithmic(10.0, 0.1));
  Vec3 sum = Vec3::Zero();
  test::start_counting_allocations();
  for (int i = 0; i < 100; ++i) {
    sum += p.calc_wind_N(0.5 * i) + l.calc_wind_N(0.5 * i);
  }
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  EXPECT_TRUE(sum.allFinite());
}

TEST(Wind, ValidationMessages) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto msg = [](const WindParams& p) { return message_of([&] { p.validate("w"); }); };
  EXPECT_EQ(msg(power_law(0.0, 0.2)),
            "w.shear.reference_h_m = 0: must be > 0 (a height above the terrain, where the wind is steady_ned_mps)");
  EXPECT_EQ(msg(logarithmic(-2.0, 0.1)),
            "w.shear.reference_h_m = -2: must be > 0 (a height above the terrain, where the wind is steady_ned_mps)");
  EXPECT_EQ(msg(power_law(10.0, -0.1)),
            "w.shear.exponent = -0.1: must be finite and >= 0 (a negative exponent makes the wind infinite at the "
            "ground)");
  EXPECT_EQ(msg(power_law(10.0, nan)),
            "w.shear.exponent = nan: must be finite and >= 0 (a negative exponent makes the wind infinite at the "
            "ground)");
  EXPECT_EQ(msg(logarithmic(10.0, 0.0)),
            "w.shear.roughness_length_m = 0: must be finite, > 0 and < shear.reference_h_m = 10");
  EXPECT_EQ(msg(logarithmic(10.0, 10.0)),
            "w.shear.roughness_length_m = 10: must be finite, > 0 and < shear.reference_h_m = 10");
  EXPECT_EQ(msg(logarithmic(10.0, inf)),
            "w.shear.roughness_length_m = inf: must be finite, > 0 and < shear.reference_h_m = 10");
  EXPECT_EQ(msg(power_law(10.0, 0.2, nan)), "w.shear.terrain_h_m = nan: must be finite");
  EXPECT_EQ(msg(power_law(inf, 0.2)), "w.shear.reference_h_m = inf: must be finite");
  // The model validates with the prefix "wind".
  EXPECT_EQ(message_of([] { WindModel m(power_law(10.0, -1.0)); }),
            "wind.shear.exponent = -1: must be finite and >= 0 (a negative exponent makes the wind infinite at the "
            "ground)");
  // Linear shear keeps any finite reference height; the unused keys of other models are not checked.
  WindParams linear;
  linear.shear = WindShearKind::linear;
  linear.reference_height = -100.0;
  EXPECT_NO_THROW(linear.validate());
  EXPECT_NO_THROW(WindParams{}.validate());
}

}  // namespace
}  // namespace uavdyn
