// The N(0, 1) stream of the turbulence and the sensors (uavdyn/core/normal_stream.hpp, the 256-layer
// ziggurat) against the normal distribution itself: its moments, its CDF at points in the fast layers, the
// wedges and the tail (Phi(z) = erfc(-z / sqrt 2) / 2), a chi-square over 92 cells, the table's
// closure, and its determinism. n = 2^22 draws from one stream; each bound is stated per check,
// at about 5 standard deviations of the estimator, and the seeds are fixed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "uavdyn/core/normal_stream.hpp"

namespace uavdyn {
namespace {

constexpr int kDraws = 1 << 22;

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

std::vector<double> draws(std::uint64_t seed, int n) {
  NormalStream noise(seed);
  std::vector<double> out(static_cast<std::size_t>(n));
  for (double& x : out) {
    x = noise.normal();
  }
  return out;
}

// The table closes: the top layer, of width x[255] and height 1 - f[255], has the area v of the
// others (r to double precision), and each layer's f is exp(-x^2 / 2) of its edge.
TEST(NormalStream, TheZigguratLayersHaveEqualAreas) {
  const ZigguratTable& t = ziggurat_table();
  const double r = kZigguratR;
  const double v = r * std::exp(-0.5 * r * r) + std::sqrt(std::numbers::pi / 2.0) * std::erfc(r / std::sqrt(2.0));
  // Marsaglia & Tsang (2000), 256 layers, printed to 12 significant digits (and computed with
  // their own erfc): agreement to 5e-14, 1e-11 relative.
  EXPECT_NEAR(v, 0.00492867323399, 5e-14);
  EXPECT_EQ(t.x[1], r);
  for (int k = 1; k < kZigguratLayers; ++k) {
    EXPECT_NEAR(t.x[k] * (t.f[k + 1] - t.f[k]), v, 1e-13 * v) << "layer " << k;
    EXPECT_NEAR(t.f[k], std::exp(-0.5 * t.x[k] * t.x[k]), 1e-15) << "layer " << k;
    EXPECT_GT(t.x[k], t.x[k + 1]);
  }
  EXPECT_NEAR(t.x[0] * t.f[1], v, 1e-15);
}

// Moments of n draws: the mean has deviation 1/sqrt(n), the second moment sqrt(2/n), the third
// sqrt(15/n), the fourth sqrt((105 - 9)/n) (the normal's moments 1, 3, 15, 105).
TEST(NormalStream, HasTheNormalMoments) {
  const std::vector<double> x = draws(2024, kDraws);
  double m1 = 0.0, m2 = 0.0, m3 = 0.0, m4 = 0.0;
  for (double v : x) {
    m1 += v;
    m2 += v * v;
    m3 += v * v * v;
    m4 += v * v * v * v;
  }
  const double n = kDraws;
  EXPECT_NEAR(m1 / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(m2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m3 / n, 0.0, 5.0 * std::sqrt(15.0 / n));
  EXPECT_NEAR(m4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));
}

// The empirical CDF at z against Phi(z), deviation sqrt(p (1 - p) / n), bound 5 deviations: on a
// grid through the layers and the wedges, and in the tail beyond r = 3.654 on both sides (where
// P(x > 4) = 3.2e-5 is 133 draws, deviation 8.7 %).
TEST(NormalStream, FollowsTheNormalCdfInTheLayersAndTheTail) {
  std::vector<double> x = draws(77, kDraws);
  std::sort(x.begin(), x.end());
  const double n = kDraws;
  const auto fraction_below = [&](double z) {
    return static_cast<double>(std::lower_bound(x.begin(), x.end(), z) - x.begin()) / n;
  };
  std::vector<double> zs;
  for (int i = -36; i <= 36; ++i) {
    zs.push_back(0.1 * i);
  }
  for (double z : {3.7, 4.0, 4.5}) {
    zs.push_back(z);
    zs.push_back(-z);
  }
  for (double z : zs) {
    const double p = normal_cdf(z);
    EXPECT_NEAR(fraction_below(z), p, 5.0 * std::sqrt(p * (1.0 - p) / n)) << "z = " << z;
  }
  EXPECT_LT(x.front(), -kZigguratR);  // the tail is reached on both sides
  EXPECT_GT(x.back(), kZigguratR);
}

// Pearson's chi-square over the cells (-inf, -4.5), [-4.5 + 0.1 j, -4.4 + 0.1 j) j = 0..89,
// [4.5, inf): 92 cells, 91 degrees of freedom. Bound 172 = mean + 6 standard deviations (91 +
// 6 sqrt(182)), P(chi2_91 > 172) about 1e-6 (Wilson-Hilferty). A generator that accepted the
// whole wedges (the ziggurat's overhang, about 1 % of the draws) exceeds it many times over.
TEST(NormalStream, PassesAChiSquareTestOnFineCells) {
  const std::vector<double> x = draws(31337, kDraws);
  constexpr int kInner = 90;
  std::vector<double> count(kInner + 2, 0.0);
  for (double v : x) {
    const double c = std::floor((v + 4.5) / 0.1);
    const int cell = c < 0.0 ? 0 : (c >= kInner ? kInner + 1 : static_cast<int>(c) + 1);
    count[static_cast<std::size_t>(cell)] += 1.0;
  }
  double chi2 = 0.0;
  for (int cell = 0; cell < kInner + 2; ++cell) {
    const double lo = cell == 0 ? -INFINITY : -4.5 + 0.1 * (cell - 1);
    const double hi = cell == kInner + 1 ? INFINITY : -4.5 + 0.1 * cell;
    const double expected = kDraws * (normal_cdf(hi) - normal_cdf(lo));
    const double d = count[static_cast<std::size_t>(cell)] - expected;
    chi2 += d * d / expected;
  }
  EXPECT_LT(chi2, 172.0);
}

// Successive draws are uncorrelated (lag-1 sample correlation within 5 / sqrt(n)); the same seed
// repeats the stream bit for bit, and adjacent seeds (states one apart, the closest two seeds can be)
// give streams that share no draw.
TEST(NormalStream, IsDeterministicAndUncorrelated) {
  const std::vector<double> a = draws(5, kDraws);
  double s01 = 0.0, s00 = 0.0;
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    s01 += a[i] * a[i + 1];
    s00 += a[i] * a[i];
  }
  EXPECT_LT(std::abs(s01 / s00), 5.0 / std::sqrt(static_cast<double>(kDraws)));
  EXPECT_EQ(draws(5, 1000), std::vector<double>(a.begin(), a.begin() + 1000));
  const std::vector<double> g = draws(6, 1000);
  int equal = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    equal += g[i] == a[i] ? 1 : 0;
  }
  EXPECT_EQ(equal, 0);
}

}  // namespace
}  // namespace uavdyn
