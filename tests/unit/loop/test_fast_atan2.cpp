// fast_atan2 (src/loop/internal/fast_atan2.hpp) against std::atan2: within 4 ulp of it over all
// four quadrants and magnitudes from 1e-300 to 1e300 (the bound of the header's error argument:
// the division's rounding, atan's own error and one rounding per sum), exactly std::atan2 for
// zeros of both signs, infinities and NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "loop/internal/fast_atan2.hpp"

namespace uavdyn {
namespace {

using loop_detail::fast_atan2;

/// |a - b| in units of the last place of b.
double ulps(double a, double b) {
  const double ulp = std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b);
  return std::abs(a - b) / ulp;
}

TEST(FastAtan2, WithinFourUlpOfStdAtan2InEveryQuadrant) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    // Half the draws of one scale (the navigation's case), half with independent magnitudes.
    const double s = std::pow(10.0, exponent(rng));
    const double y = unit(rng) * s;
    const double x = unit(rng) * (i % 2 == 0 ? s : std::pow(10.0, exponent(rng)));
    const double exact = std::atan2(y, x);
    const double fast = fast_atan2(y, x);
    worst = std::max(worst, ulps(fast, exact));
    ASSERT_LE(ulps(fast, exact), 4.0) << "y = " << y << ", x = " << x;
  }
  EXPECT_GT(worst, 0.0);  // not std::atan2 itself
  // Near the quadrant edges: |y| = |x| and the axes.
  for (const double y : {1.0, -1.0, 1e-300, -1e-300, 3.0, -3.0}) {
    for (const double x : {1.0, -1.0, 1e-300, -1e-300, 3.0, -3.0, std::nextafter(3.0, 4.0), -std::nextafter(3.0, 4.0)}) {
      EXPECT_LE(ulps(fast_atan2(y, x), std::atan2(y, x)), 4.0) << y << " " << x;
    }
  }
}

TEST(FastAtan2, ZerosInfinitiesAndNanAreStdAtan2s) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double y : {0.0, -0.0, inf, -inf, 1.0, -1.0}) {
    for (const double x : {0.0, -0.0, inf, -inf, 1.0, -1.0}) {
      if (std::isfinite(x) && std::isfinite(y) && (x != 0.0 || y != 0.0)) {
        continue;
      }
      const double exact = std::atan2(y, x);
      const double fast = fast_atan2(y, x);
      EXPECT_EQ(fast, exact) << y << " " << x;
      EXPECT_EQ(std::signbit(fast), std::signbit(exact)) << y << " " << x;
    }
  }
  EXPECT_TRUE(std::isnan(fast_atan2(nan, 1.0)));
  EXPECT_TRUE(std::isnan(fast_atan2(1.0, nan)));
  // Signed zeros with a negative x: +pi and -pi, as std::atan2.
  EXPECT_EQ(fast_atan2(0.0, -2.0), std::atan2(0.0, -2.0));
  EXPECT_EQ(fast_atan2(-0.0, -2.0), std::atan2(-0.0, -2.0));
  EXPECT_EQ(fast_atan2(-0.0, 2.0), -0.0);
  EXPECT_TRUE(std::signbit(fast_atan2(-0.0, 2.0)));
}

}  // namespace
}  // namespace uavdyn
