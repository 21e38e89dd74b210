// The sensors' streams (src/sensors/internal/sensor_noise.hpp): the stream layout of docs/models.md,
// "Sensors", read through the suite. The generator itself: tests/unit/core/test_normal_stream.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sensor_test_support.hpp"
#include "sensors/internal/sensor_noise.hpp"
#include "uavdyn/env/turbulence_noise.hpp"

namespace uavdyn::sensors_detail {
namespace {

// The sensors' streams of one seed and the turbulence's (salted "sensors" and "turbulnc") are apart:
// over 10^5 draws each, no two share a draw, and their sample correlations are within 5 / sqrt(n).
TEST(SensorNoiseStreams, AreApartFromEachOtherAndFromTheTurbulence) {
  constexpr int n = 100000;
  const std::uint64_t seed = 2026;
  std::vector<std::vector<double>> streams;
  for (std::uint64_t i = 0; i < 6; ++i) {
    NormalStream s(calc_sensor_stream_seed(seed, i));
    streams.emplace_back(n);
    for (double& x : streams.back()) x = s.normal();
  }
  TurbulenceNoise turbulence(seed);
  streams.emplace_back();
  for (int i = 0; i < n / 6; ++i) {
    for (double x : turbulence.draw(1.0)) streams.back().push_back(x);
  }
  for (std::size_t a = 0; a < streams.size(); ++a) {
    for (std::size_t b = a + 1; b < streams.size(); ++b) {
      const std::size_t m = std::min(streams[a].size(), streams[b].size());
      int equal = 0;
      double ab = 0.0, aa = 0.0, bb = 0.0;
      for (std::size_t k = 0; k < m; ++k) {
        equal += streams[a][k] == streams[b][k] ? 1 : 0;
        ab += streams[a][k] * streams[b][k];
        aa += streams[a][k] * streams[a][k];
        bb += streams[b][k] * streams[b][k];
      }
      EXPECT_EQ(equal, 0) << "streams " << a << " and " << b;
      EXPECT_LT(std::abs(ab / std::sqrt(aa * bb)), 5.0 / std::sqrt(static_cast<double>(m))) << a << ", " << b;
    }
  }
}

// The stream layout of docs/models.md: a term whose parameter is 0 draws nothing. A gyro with
// white noise only reads sigma times the successive normals of stream 1 (3 per sample, the first
// sample's at reset); one with a random walk only reads the sum of q sqrt(dt) times them (3 per
// sample, none at reset). Tolerance 1e-15 relative: the same operations as the suite's up to
// the order of two exact multiplications by 1.
TEST(SensorNoiseStreams, ATermWhoseParameterIsZeroDrawsNothing) {
  const Model model = test::make_bare_model();
  SensorSuiteParams p = test::make_perfect_params();
  test::enable_only(p, false, true, false, false, false, false);
  const std::uint64_t seed = 9;
  FlightCondition fc;
  const double sigma = 0.01;
  p.gyro.errors.noise = sigma;
  SensorSuite white(p, model);
  white.reset(seed, test::make_truth(0.0, fc));
  NormalStream n(calc_sensor_stream_seed(seed, 1));
  for (int i = 1; i <= 50; ++i) {
    Vec3 expected;
    for (int k = 0; k < 3; ++k) {  // in order (a constructor's arguments have none)
      expected[k] = sigma * n.normal();
    }
    EXPECT_LT((white.readings().gyro_B_radps - expected).norm(), 1e-15 * expected.norm()) << "sample " << i;
    white.sample(test::make_truth(i * 0.01, fc));
  }
  const double q = 0.1;
  p.gyro.errors.noise = 0.0;
  p.gyro.errors.bias_walk = q;
  SensorSuite walk(p, model);
  walk.reset(seed, test::make_truth(0.0, fc));
  EXPECT_EQ(walk.readings().gyro_B_radps, Vec3::Zero());
  NormalStream m(calc_sensor_stream_seed(seed, 1));
  Vec3 expected = Vec3::Zero();
  for (int i = 1; i <= 50; ++i) {
    const double step = q * std::sqrt(i * 0.01 - (i - 1) * 0.01);
    for (int k = 0; k < 3; ++k) {
      expected[k] += step * m.normal();
    }
    walk.sample(test::make_truth(i * 0.01, fc));
    EXPECT_LT((walk.readings().gyro_B_radps - expected).norm(), 1e-15 * expected.norm()) << "sample " << i;
  }
}

}  // namespace
}  // namespace uavdyn::sensors_detail
