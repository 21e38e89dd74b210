// Tests of uavdyn/frames/geodetic_expansion.hpp: the second-order expansion of ECEF -> geodetic
// about a point, against GeographicLib (GeographicLib::Geocentric, the independent oracle of
// test_geodetic.cpp) with the accuracy geodetic.hpp promises, and against calc_geodetic at the
// rounding level, at random points and displacements up to the expansion's 16 m; where it must
// decline (far points, the polar axis, non-finite input) it returns false.
#include <gtest/gtest.h>
#include <GeographicLib/Geocentric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "uavdyn/frames/ellipsoid.hpp"
#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/frames/geodetic_expansion.hpp"
#include "uavdyn/math/types.hpp"

namespace {

using uavdyn::Geodetic;
using uavdyn::GeodeticExpansion;
using uavdyn::GeodeticTrig;
using uavdyn::kDegPerRad;
using uavdyn::kPi;
using uavdyn::kRadPerDeg;
using uavdyn::kWgs84;
using uavdyn::Vec3;

/// GeographicLib's tolerances of test_geodetic.cpp: the accuracy geodetic.hpp promises.
constexpr double kHeightTol_m = 1e-8;
constexpr double kAngleTol_deg = 1e-12;
/// Against calc_geodetic at the same point. Latitude: the terms the expansion leaves out are
/// below 2e-17 rad within 16 m; each side rounds to about one ulp of the angle (2.2e-16 rad
/// below pi/2) and calc_geodetic is within 2e-16 rad of the converged value, so 6e-16 rad. The
/// second-order terms that the expansion keeps are up to 6e-12 rad (dlat1 dh1 / (M + h)) and
/// 3e-14 rad (M' dlat1^2 / 2 / (M + h)), far above it.
constexpr double kLatTol_rad = 6e-16;
/// Longitude: one ulp of pi (4.4e-16 rad) on each side.
constexpr double kLonTol_rad = 1e-15;
/// Height: calc_geodetic rounds h to 3e-9 m at each end (the three terms of h); the left-out
/// terms are below 1e-10 m. The kept second-order term (M + h) dlat1^2 / 2 is up to 2e-5 m.
constexpr double kHeightVsExactTol_m = 7e-9;
/// sin and cos of lat and lon against the trigonometric functions of the expansion's angles: a
/// few ulp of 1.
constexpr double kTrigTol = 1e-15;

constexpr int kPoints = 20000;
constexpr std::uint64_t kSeed = 0x6e0e'4a11ULL;

Vec3 oracle_forward(double lat_deg, double lon_deg, double h_m) {
  double x = 0.0, y = 0.0, z = 0.0;
  GeographicLib::Geocentric::WGS84().Forward(lat_deg, lon_deg, h_m, x, y, z);
  return Vec3(x, y, z);
}

struct Expected {
  double lat_deg, lon_deg, h_m;
};

Expected oracle_reverse(const Vec3& p) {
  Expected e{};
  GeographicLib::Geocentric::WGS84().Reverse(p.x(), p.y(), p.z(), e.lat_deg, e.lon_deg, e.h_m);
  return e;
}

double lon_diff_rad(double a, double b) { return std::remainder(a - b, 2.0 * kPi); }

// A random displacement of length up to r, in a random direction.
Vec3 random_displacement(std::mt19937_64& rng, double r) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec3 d(n(rng), n(rng), n(rng));
  return d.normalized() * (r * std::cbrt(u(rng)));
}

TEST(GeodeticExpansion, MatchesGeographicLibAndCalcGeodeticWithin16m) {
  std::mt19937_64 rng(kSeed);
  // Latitudes whose distance from the axis is at least 1000 km at every height used.
  std::uniform_real_distribution<double> lat_deg(-80.0, 80.0);
  std::uniform_real_distribution<double> lon_deg(-180.0, 180.0);
  std::uniform_real_distribution<double> h_m(-10e3, 1000e3);
  double max_h = 0.0, max_lat = 0.0, max_lon = 0.0, max_trig = 0.0;
  for (int i = 0; i < kPoints; ++i) {
    const Vec3 p0 = oracle_forward(lat_deg(rng), lon_deg(rng), h_m(rng));
    GeodeticExpansion e;
    ASSERT_TRUE(e.reset(p0, kWgs84)) << p0.transpose();
    const Vec3 p = p0 + random_displacement(rng, GeodeticExpansion::kRadius);
    Geodetic geo;
    GeodeticTrig trig;
    ASSERT_TRUE(e.calc(p, geo, trig));
    const Expected ref = oracle_reverse(p);
    EXPECT_LE(std::abs(geo.lat * kDegPerRad - ref.lat_deg), kAngleTol_deg) << p.transpose();
    EXPECT_LE(std::abs(lon_diff_rad(geo.lon, ref.lon_deg * kRadPerDeg)) * kDegPerRad, kAngleTol_deg);
    EXPECT_LE(std::abs(geo.h - ref.h_m), kHeightTol_m) << p.transpose();
    GeodeticTrig exact_trig;
    const Geodetic exact = uavdyn::calc_geodetic(p, kWgs84, exact_trig);
    const double dlat = std::abs(geo.lat - exact.lat);
    const double dlon = std::abs(lon_diff_rad(geo.lon, exact.lon));
    const double dh = std::abs(geo.h - exact.h);
    EXPECT_LE(dlat, kLatTol_rad) << p.transpose();
    EXPECT_LE(dlon, kLonTol_rad) << p.transpose();
    EXPECT_LE(dh, kHeightVsExactTol_m) << p.transpose();
    const double dtrig = std::max({std::abs(trig.s_lat - std::sin(geo.lat)), std::abs(trig.c_lat - std::cos(geo.lat)),
                                   std::abs(trig.s_lon - std::sin(geo.lon)), std::abs(trig.c_lon - std::cos(geo.lon))});
    EXPECT_LE(dtrig, kTrigTol) << p.transpose();
    EXPECT_GT(geo.lon, -kPi);
    EXPECT_LE(geo.lon, kPi);
    max_h = std::max(max_h, dh);
    max_lat = std::max(max_lat, dlat);
    max_lon = std::max(max_lon, dlon);
    max_trig = std::max(max_trig, dtrig);
  }
  std::printf("[ max err  ] against calc_geodetic: lat %.3g rad, lon %.3g rad, h %.3g m; trig %.3g\n", max_lat, max_lon,
              max_h, max_trig);
}

TEST(GeodeticExpansion, IsCalcGeodeticBitForBitAtItsPoint) {
  std::mt19937_64 rng(kSeed + 1);
  std::uniform_real_distribution<double> lat_deg(-80.0, 80.0);
  std::uniform_real_distribution<double> lon_deg(-180.0, 180.0);
  std::uniform_real_distribution<double> h_m(-10e3, 100e3);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 p0 = oracle_forward(lat_deg(rng), lon_deg(rng), h_m(rng));
    GeodeticExpansion e;
    ASSERT_TRUE(e.reset(p0, kWgs84));
    Geodetic geo;
    GeodeticTrig trig;
    ASSERT_TRUE(e.calc(p0, geo, trig));
    GeodeticTrig exact_trig;
    const Geodetic exact = uavdyn::calc_geodetic(p0, kWgs84, exact_trig);
    EXPECT_EQ(geo.lat, exact.lat);
    EXPECT_EQ(geo.lon, exact.lon);
    EXPECT_EQ(geo.h, exact.h);
    EXPECT_EQ(trig.s_lat, exact_trig.s_lat);
    EXPECT_EQ(trig.c_lat, exact_trig.c_lat);
    EXPECT_EQ(trig.s_lon, exact_trig.s_lon);
    EXPECT_EQ(trig.c_lon, exact_trig.c_lon);
  }
}

// The longitude's cubic term, t^3 / 3 with t = e / p: 1.4e-15 rad for 16 m east at 1000 km from
// the axis, where the reference atan2 is good to 1e-21 rad.
TEST(GeodeticExpansion, KeepsTheLongitudesCubicTermNearTheAxis) {
  const double lat = std::acos(1.01e6 / 6.4e6);  // just over 1000 km from the axis (81 deg)
  const Vec3 p0 = uavdyn::calc_p_EoP_E(Geodetic{lat, 0.0, 100.0}, kWgs84);
  GeodeticExpansion e;
  ASSERT_TRUE(e.reset(p0, kWgs84));
  const Vec3 p = p0 + Vec3(0.0, GeodeticExpansion::kRadius, 0.0);
  Geodetic geo;
  GeodeticTrig trig;
  ASSERT_TRUE(e.calc(p, geo, trig));
  const double exact = std::atan2(p.y(), p.x());
  EXPECT_GT(std::abs(p.y() / p.x() - exact), 1e-15);  // without the term, the check below would fail
  EXPECT_LE(std::abs(geo.lon - exact), 2e-16);
}

TEST(GeodeticExpansion, DeclinesFarPointsThePolarAxisAndNonFiniteInput) {
  const Vec3 p0 = uavdyn::calc_p_EoP_E(Geodetic{0.6, -1.3, 300.0}, kWgs84);
  GeodeticExpansion e;
  ASSERT_TRUE(e.reset(p0, kWgs84));
  Geodetic geo{1.0, 2.0, 3.0};
  GeodeticTrig trig;
  EXPECT_TRUE(e.calc(p0 + Vec3(0.0, 0.0, GeodeticExpansion::kRadius), geo, trig));
  geo = Geodetic{1.0, 2.0, 3.0};
  EXPECT_FALSE(e.calc(p0 + Vec3(0.0, 0.0, 1.0001 * GeodeticExpansion::kRadius), geo, trig));
  EXPECT_EQ(geo.h, 3.0);  // untouched
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(e.calc(Vec3(nan, p0.y(), p0.z()), geo, trig));
  EXPECT_FALSE(e.calc(Vec3(p0.x(), inf, p0.z()), geo, trig));
  e.clear();
  EXPECT_FALSE(e.usable());
  EXPECT_FALSE(e.calc(p0, geo, trig));
  // Within 1000 km of the polar axis (and on it), and for a non-finite or deep point: no series.
  EXPECT_FALSE(e.reset(uavdyn::calc_p_EoP_E(Geodetic{85.0 * kRadPerDeg, 0.3, 0.0}, kWgs84), kWgs84));
  EXPECT_FALSE(e.calc(uavdyn::calc_p_EoP_E(Geodetic{85.0 * kRadPerDeg, 0.3, 0.0}, kWgs84), geo, trig));
  EXPECT_FALSE(e.reset(Vec3(0.0, 0.0, 6.4e6), kWgs84));
  EXPECT_FALSE(e.reset(Vec3(nan, 0.0, 0.0), kWgs84));
  EXPECT_FALSE(e.reset(Vec3(inf, 0.0, 0.0), kWgs84));
  EXPECT_FALSE(e.reset(Vec3(1.0e6, 0.0, 0.0), kWgs84));  // h = -5378 km
}

}  // namespace
