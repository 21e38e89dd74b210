// LookupTable (include/uavdyn/math/lookup_table.hpp): multilinear interpolation against functions
// whose interpolant is known exactly (affine and multilinear functions are reproduced; for x^2 the
// error is (x - x0)(x1 - x)), the error bound h^2/8 max|f''| for a smooth function, clamping at
// the ends, the row-major layout, no allocation, and every validation message.
// (Kept with the forces tests, whose tables use it; the header is in the math area.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/math/lookup_table.hpp"

namespace uavdyn {
namespace {

// Rounding: the interpolant blends at most 16 values of magnitude <= ~30 with weights in [0, 1]
// and four reductions; 1e-13 is ~100 ulps of 30, far below any interpolation error tested.
constexpr double kRoundingTol = 1e-13;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

/// Table of f sampled on the grid (row-major, last dimension fastest).
LookupTableParams sample(const std::vector<std::vector<double>>& bp, const std::function<double(const double*)>& f) {
  LookupTableParams p;
  p.breakpoints = bp;
  const std::size_t dims = bp.size();
  std::size_t count = 1;
  for (const auto& b : bp) count *= b.size();
  std::vector<std::size_t> idx(dims, 0);
  for (std::size_t n = 0; n < count; ++n) {
    std::size_t rem = n;
    for (std::size_t d = dims; d-- > 0;) {
      idx[d] = rem % bp[d].size();
      rem /= bp[d].size();
    }
    double x[LookupTable::kMaxDims];
    for (std::size_t d = 0; d < dims; ++d) x[d] = bp[d][idx[d]];
    p.values.push_back(f(x));
  }
  return p;
}

TEST(LookupTable, OneDimensionalExactAtBreakpointsLinearBetweenClampedOutside) {
  LookupTableParams p;
  p.breakpoints = {{-1.0, 0.0, 0.5, 2.0}};
  p.values = {3.0, -1.0, 4.0, 1.0};
  const LookupTable t(p);
  EXPECT_EQ(t.dims(), 1);
  EXPECT_EQ(t.size(0), 4);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(t.calc({p.breakpoints[0][i]}), p.values[i]);  // grid points: the stored value, bit for bit
  }
  EXPECT_NEAR(t.calc({-0.5}), 1.0, kRoundingTol);  // halfway between 3 and -1
  EXPECT_NEAR(t.calc({0.1}), -1.0 + 0.2 * 5.0, kRoundingTol);
  EXPECT_NEAR(t.calc({1.25}), 4.0 - 0.5 * 3.0, kRoundingTol);
  // Clamping: constant beyond the ends, including at infinity.
  EXPECT_EQ(t.calc({-1.0001}), 3.0);
  EXPECT_EQ(t.calc({-1e300}), 3.0);
  EXPECT_EQ(t.calc({-std::numeric_limits<double>::infinity()}), 3.0);
  EXPECT_EQ(t.calc({2.5}), 1.0);
  EXPECT_EQ(t.calc({std::numeric_limits<double>::infinity()}), 1.0);
  EXPECT_TRUE(std::isnan(t.calc({std::numeric_limits<double>::quiet_NaN()})));
}

TEST(LookupTable, QuadraticHasTheExactLinearInterpolationError) {
  // For f = x^2 the chord minus the function is (x - x0)(x1 - x) on [x0, x1] (f''/2 = 1).
  const std::vector<double> x = {-2.0, -1.3, -0.2, 0.0, 0.7, 1.9, 3.0};
  const LookupTable t(sample({x}, [](const double* v) { return v[0] * v[0]; }));
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    for (double s : {0.1, 0.37, 0.5, 0.81}) {
      const double xi = x[i] + s * (x[i + 1] - x[i]);
      EXPECT_NEAR(t.calc({xi}) - xi * xi, (xi - x[i]) * (x[i + 1] - xi), kRoundingTol) << xi;
    }
  }
}

/// A multilinear function (affine in each variable with the others fixed) of up to 4 variables.
double multilinear(const double* v, int dims) {
  double f = 0.7;
  double prod = 1.0;
  for (int d = 0; d < dims; ++d) {
    f += (1.5 - 0.4 * d) * v[d];
    prod *= (0.3 + d) - (1.0 + 0.5 * d) * v[d];
  }
  return f + 2.0 * prod + (dims >= 2 ? -3.0 * v[0] * v[1] : 0.0);
}

TEST(LookupTable, ReproducesMultilinearFunctionsInTwoToFourDimensions) {
  const std::vector<std::vector<double>> all = {
      {-1.0, -0.25, 0.0, 0.6, 1.0}, {0.0, 0.1, 0.4, 2.0}, {-3.0, -1.0, 5.0}, {0.0, 0.5, 0.75, 1.0, 4.0}};
  std::mt19937_64 rng(11);
  for (int dims = 1; dims <= 4; ++dims) {
    const std::vector<std::vector<double>> bp(all.begin(), all.begin() + dims);
    const LookupTable t(sample(bp, [dims](const double* v) { return multilinear(v, dims); }));
    ASSERT_EQ(t.dims(), dims);
    for (int n = 0; n < 500; ++n) {
      double x[4], xc[4];
      for (int d = 0; d < dims; ++d) {
        const double lo = bp[d].front(), hi = bp[d].back();
        // 20% of the draws fall outside the grid, where the value is that of the clamped point.
        std::uniform_real_distribution<double> u(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo));
        x[d] = u(rng);
        xc[d] = std::clamp(x[d], lo, hi);
      }
      EXPECT_NEAR(t.calc(std::span<const double>(x, dims)), multilinear(xc, dims), kRoundingTol) << "dims " << dims;
    }
  }
}

TEST(LookupTable, GridPointsAreExactAndLayoutIsRowMajor) {
  const std::vector<std::vector<double>> bp = {{0.0, 1.0, 3.0}, {-2.0, 2.0}, {10.0, 20.0, 30.0, 40.0}};
  // Non-multilinear so that a wrong layout would show: values encode their own indices.
  const auto f = [](const double* v) { return 100.0 * v[0] + std::exp(v[1]) + v[2] * v[2]; };
  const LookupTableParams p = sample(bp, f);
  const LookupTable t(p);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      for (std::size_t k = 0; k < 4; ++k) {
        const double x[3] = {bp[0][i], bp[1][j], bp[2][k]};
        EXPECT_EQ(t.calc(x), f(x));
        EXPECT_EQ(p.values[(i * 2 + j) * 4 + k], f(x));  // the documented layout
      }
    }
  }
  ASSERT_EQ(t.breakpoints(2).size(), 4U);
  EXPECT_EQ(t.breakpoints(2)[3], 40.0);
  EXPECT_EQ(t.values().size(), 24U);
}

TEST(LookupTable, SmoothFunctionWithinTheInterpolationErrorBound) {
  // f = sin(x) cos(2y): |f_xx| <= 1, |f_yy| <= 4, so |error| <= hx^2/8 + 4 hy^2/8 per cell.
  std::vector<double> x, y;
  for (int i = 0; i <= 20; ++i) x.push_back(-1.0 + 0.1 * i);
  for (int j = 0; j <= 12; ++j) y.push_back(0.05 * j * j);  // non-uniform
  const LookupTable t(sample({x, y}, [](const double* v) { return std::sin(v[0]) * std::cos(2.0 * v[1]); }));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(x.front(), x.back()), uy(y.front(), y.back());
  double worst_ratio = 0.0;
  for (int n = 0; n < 2000; ++n) {
    const double xs = ux(rng), ys = uy(rng);
    const std::size_t j = std::upper_bound(y.begin(), y.end(), ys) - y.begin() - 1;
    const double hx = 0.1, hy = y[std::min(j + 1, y.size() - 1)] - y[j];
    const double bound = hx * hx / 8.0 + 4.0 * hy * hy / 8.0;
    const double err = std::abs(t.calc({xs, ys}) - std::sin(xs) * std::cos(2.0 * ys));
    EXPECT_LE(err, bound + kRoundingTol);
    worst_ratio = std::max(worst_ratio, err / bound);
  }
  EXPECT_GT(worst_ratio, 0.1);  // the bound is not vacuous: the errors reach a fair part of it
}

TEST(LookupTable, CalcDoesNotAllocate) {
  const LookupTable t(sample({{0.0, 1.0, 2.0}, {0.0, 1.0}, {0.0, 0.5, 1.0}, {-1.0, 1.0}},
                             [](const double* v) { return v[0] + v[1] * v[2] - v[3]; }));
  const double x[4] = {0.3, 0.2, 0.9, 0.1};
  test::start_counting_allocations();
  double sum = 0.0;
  for (int i = 0; i < 100; ++i) sum += t.calc(x);
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(LookupTable, ValidationMessages) {
  const auto make = [](std::vector<std::vector<double>> bp, std::vector<double> v) {
    LookupTableParams p;
    p.breakpoints = std::move(bp);
    p.values = std::move(v);
    return p;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(message_of([&] { make({}, {}).validate("aero.C_L[0]"); }),
            "aero.C_L[0].breakpoints: 0 dimensions: must have 1 to 4");
  EXPECT_EQ(message_of([&] {
              make({{0, 1}, {0, 1}, {0, 1}, {0, 1}, {0, 1}}, std::vector<double>(32, 0.0)).validate("t");
            }),
            "t.breakpoints: 5 dimensions: must have 1 to 4");
  EXPECT_EQ(message_of([&] {
              make({{0, 1}, {2}}, {0, 0}).validate("t");
            }),
            "t.breakpoints[1]: 1 breakpoints: must have at least 2");
  EXPECT_EQ(message_of([&] {
              make({{0, nan, 2}}, {0, 0, 0}).validate("t");
            }),
            "t.breakpoints[0][1] = nan: must be finite");
  EXPECT_EQ(message_of([&] {
              make({{0, 1}, {-inf, 2}}, {0, 0, 0, 0}).validate("t");
            }),
            "t.breakpoints[1][0] = -inf: must be finite");
  EXPECT_EQ(message_of([&] {
              make({{0, 0.5, 0.5}}, {0, 0, 0}).validate("t");
            }),
            "t.breakpoints[0][2] = 0.5: must be greater than breakpoints[0][1] = 0.5 (strictly increasing)");
  EXPECT_EQ(message_of([&] {
              make({{0, 1}, {3, 2}}, {0, 0, 0, 0}).validate("t");
            }),
            "t.breakpoints[1][1] = 2: must be greater than breakpoints[1][0] = 3 (strictly increasing)");
  EXPECT_EQ(message_of([&] {
              make({{0, 1, 2}, {0, 1}}, {0, 0, 0, 0, 0}).validate("t");
            }),
            "t.values: 5 values: must be 3 x 2 = 6 (one per grid point, last dimension fastest)");
  EXPECT_EQ(message_of([&] { make({{0, 1}}, {0, inf}).validate("t"); }), "t.values[1] = inf: must be finite");
  // The constructor validates with its prefix.
  EXPECT_EQ(message_of([&] {
              LookupTable(make({{0, 1}}, {nan, 0}), "vehicle.aerodynamics.C_D[2]");
            }),
            "vehicle.aerodynamics.C_D[2].values[0] = nan: must be finite");
  EXPECT_NO_THROW(make({{0, 1}}, {0, 1}).validate("t"));
}

// Four axes of 65,536 breakpoints multiply to 2^64, which wrapped around to 0 in a size_t: a table
// with no values then passed validation and the lookup read nothing (issue 13). The product is now
// checked against kMaxTableValues before each multiplication.
TEST(LookupTable, GridLargerThanTheLimitIsRefusedBeforeItsProductCanWrap) {
  std::vector<double> axis(65536);
  for (std::size_t i = 0; i < axis.size(); ++i) {
    axis[i] = static_cast<double>(i);
  }
  LookupTableParams p;
  p.breakpoints = {axis, axis, axis, axis};
  const std::string wrapped = message_of([&] { p.validate("t"); });
  EXPECT_NE(wrapped.find("t.breakpoints: a grid of 65536 x 65536"), std::string::npos) << wrapped;
  EXPECT_NE(wrapped.find("more than the limit of 10000000 values per table"), std::string::npos) << wrapped;
  // Past the limit without wrapping: 4,000 x 3,000 = 1.2e7 points.
  p.breakpoints = {std::vector<double>(axis.begin(), axis.begin() + 4000),
                   std::vector<double>(axis.begin(), axis.begin() + 3000)};
  EXPECT_NE(message_of([&] { p.validate("t"); }).find("more than the limit"), std::string::npos);
  // Within it the counts are compared as before.
  p.breakpoints = {std::vector<double>(axis.begin(), axis.begin() + 4000), {0, 1}};
  EXPECT_EQ(message_of([&] { p.validate("t"); }),
            "t.values: 0 values: must be 4000 x 2 = 8000 (one per grid point, last dimension fastest)");
}

}  // namespace
}  // namespace uavdyn
