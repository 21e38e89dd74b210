#pragma once
// atan2 at about half the cost of the C library's, for the autopilot's truth navigation
// (loop/navigation.hpp, TruthNavigationMode::autopilot). glibc's atan2 is correctly rounded and
// costs about 130 instructions a call (callgrind, x86-64); its atan about 50. Here the ratio of the
// smaller to the larger magnitude, t in [-1, 1], goes through std::atan and the quadrant adds
// +-pi or +-pi/2:
//   |x| >= |y|: atan(y / x), plus pi (y >= +0) or minus pi (y <= -0) when x < 0;
//   |y| >  |x|: +-pi/2 - atan(x / y), the sign of y.
// Error: the division's rounding moves atan by at most its own relative error (|t| <= 1:
// t / ((1 + t^2) atan t) <= 1), the sums add one rounding each; within 4 ulp of std::atan2
// (tested, test_fast_atan2). Both arguments zero, both infinite, or a NaN go to std::atan2 itself,
// with its rules for signed zeros and infinities; one infinity gives std::atan2's value too.
#include <cmath>

#include "uavdyn/math/types.hpp"

namespace uavdyn::loop_detail {

inline double fast_atan2(double y, double x) {
  constexpr double kHalfPi = 0.5 * kPi;
  const double ax = std::abs(x), ay = std::abs(y);
  // The quotient is NaN for two zeros, two infinities or a NaN (an infinity over a finite value
  // gives the limit's zero, which the formulas carry to atan2's value): those take std::atan2.
  double r = 0.0;
  if (ax >= ay) {
    const double a = std::atan(y / x);
    r = x > 0.0 ? a : (std::signbit(y) ? a - kPi : a + kPi);
  } else {
    const double a = std::atan(x / y);
    r = std::signbit(y) ? -kHalfPi - a : kHalfPi - a;
  }
  return r == r ? r : std::atan2(y, x);
}

}  // namespace uavdyn::loop_detail
