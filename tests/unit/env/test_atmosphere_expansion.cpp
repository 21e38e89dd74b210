// Tests of uavdyn/env/atmosphere_expansion.hpp: the US 1976 atmosphere's series about an altitude,
// against the standard's own equations (NOAA-S/T 76-1562, eq. 18, 23, 33a/b, 42, 50, 51) evaluated
// here in long double from its defining constants and Table 4's layers, and against
// Us1976Atmosphere::calc, within the expansion's 16 m of random altitudes from -5 km to 80 km,
// on the standard day and with a temperature offset and another gas constant; where it must
// decline (layer bases, 80 km, the range's ends, the constant atmosphere) it returns false.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "uavdyn/env/atmosphere.hpp"
#include "uavdyn/env/atmosphere_expansion.hpp"

namespace uavdyn {
namespace {

/// The series itself: p(z) / p(z0) and rho(z) / rho(z0) against the same ratios of the long
/// double equations. The terms it leaves out are below 1e-19; Horner's rule and the ratio round
/// to a few ulp (2.2e-16 each). A wrong coefficient of degree 1 to 4 is 2e-12 to 4e-3 off (the
/// degree-5 and -6 terms, 8e-16 and 3e-19 at most, are below what a test can see).
constexpr double kSeriesRelTol = 1e-15;
/// p, rho, mu and nu themselves, against the long double equations and against calc: the series
/// starts from calc(z0), whose double evaluation of the layer-base pressures and of
/// exp(k log(T_b / T_M)) is up to 6.4e-15 from the long double equations at 78 km (measured over
/// 200,000 altitudes); test_atmosphere.cpp's tolerance for one formula computed two ways.
constexpr double kRelTol = 1e-14;
/// T, a and T_M follow from T as calc computes them: a few ulp.
constexpr double kTemperatureRelTol = 1e-15;

/// The standard's equations in long double, from its constants (Table 2) and Table 4 alone.
struct Reference {
  long double T, p, rho, a, mu, nu;
};

Reference reference(long double z, long double dT, long double R) {
  constexpr std::array<long double, 8> Hb = {0, 11000, 20000, 32000, 47000, 51000, 71000, 84852};
  constexpr std::array<long double, 8> Lb = {-0.0065L, 0, 0.001L, 0.0028L, 0, -0.0028L, -0.002L, 0};
  const long double g0 = 9.80665L, Rstar = 8.31432L, M0 = 28.9644e-3L, r0 = 6356766.0L;
  const long double k = g0 * M0 / Rstar;
  const long double H = r0 * z / (r0 + z);
  long double Tb = 288.15L, pb = 101325.0L;
  int b = 0;
  while (b < 6 && H >= Hb[b + 1]) {
    const long double dH = Hb[b + 1] - Hb[b];
    const long double Tt = Tb + Lb[b] * dH;
    pb = Lb[b] != 0 ? pb * std::pow(Tb / Tt, k / Lb[b]) : pb * std::exp(-k * dH / Tb);
    Tb = Tt;
    ++b;
  }
  const long double dH = H - Hb[b];
  const long double Tm = Tb + Lb[b] * dH;
  const long double p = Lb[b] != 0 ? pb * std::pow(Tb / Tm, k / Lb[b]) : pb * std::exp(-k * dH / Tb);
  Reference r{};
  r.T = Tm + dT;
  r.p = p;
  r.rho = p / (R * r.T);
  r.a = std::sqrt(1.4L * R * r.T);
  r.mu = 1.458e-6L * r.T * std::sqrt(r.T) / (r.T + 110.4L);
  r.nu = r.mu / r.rho;
  return r;
}

double rel(double value, long double ref) { return static_cast<double>(std::fabs((value - ref) / ref)); }

void check_random_altitudes(const Us1976Params& params, std::uint64_t seed) {
  const AtmosphereModel model{AtmosphereParams{params}};
  const Us1976Atmosphere exact(params);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> z0s(-5000.0 + AtmosphereExpansion::kRadius,
                                             80000.0 - AtmosphereExpansion::kRadius);
  std::uniform_real_distribution<double> dzs(-AtmosphereExpansion::kRadius, AtmosphereExpansion::kRadius);
  int used = 0;
  double worst_p = 0.0, worst_rho = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double z0 = z0s(rng);
    AtmosphereExpansion e;
    if (!e.reset(model, z0)) {
      continue;  // within 16 m of a layer base
    }
    ++used;
    const double z = z0 + dzs(rng);
    AtmosphereState s;
    ASSERT_TRUE(e.calc(z, s)) << z0 << " " << z;
    const Reference r = reference(z, params.temperature_offset, params.gas_constant);
    const Reference r0 = reference(z0, params.temperature_offset, params.gas_constant);
    const AtmosphereState x0 = exact.calc(z0);
    const double p_ratio = rel(s.pressure / x0.pressure, r.p / r0.p);
    const double rho_ratio = rel(s.density / x0.density, r.rho / r0.rho);
    EXPECT_LE(p_ratio, kSeriesRelTol) << "z = " << z << " about " << z0;
    EXPECT_LE(rho_ratio, kSeriesRelTol) << "z = " << z << " about " << z0;
    EXPECT_LE(rel(s.pressure, r.p), kRelTol) << "z = " << z << " about " << z0;
    EXPECT_LE(rel(s.density, r.rho), kRelTol) << "z = " << z << " about " << z0;
    EXPECT_LE(rel(s.temperature, r.T), kTemperatureRelTol) << z;
    EXPECT_LE(rel(s.molecular_scale_temperature, r.T), kTemperatureRelTol) << z;
    EXPECT_LE(rel(s.speed_of_sound, r.a), kTemperatureRelTol) << z;
    EXPECT_LE(rel(s.dynamic_viscosity, r.mu), kRelTol) << z;
    EXPECT_LE(rel(s.kinematic_viscosity, r.nu), kRelTol) << z;
    EXPECT_FALSE(s.out_of_range);
    const AtmosphereState x = exact.calc(z);
    EXPECT_LE(std::abs(s.pressure - x.pressure) / x.pressure, kRelTol) << z;
    EXPECT_LE(std::abs(s.density - x.density) / x.density, kRelTol) << z;
    worst_p = std::max(worst_p, p_ratio);
    worst_rho = std::max(worst_rho, rho_ratio);
  }
  // The layer bases exclude 32 m of each of 7 bases from 85 km: nearly every anchor is used.
  EXPECT_GT(used, 19900);
  std::printf("[ max err  ] the series against the long double equations: p %.3g, rho %.3g (relative)\n", worst_p,
              worst_rho);
}

TEST(AtmosphereExpansion, MatchesTheStandardsEquationsWithin16m) { check_random_altitudes(Us1976Params{}, 7); }

TEST(AtmosphereExpansion, MatchesWithATemperatureOffsetAndAnotherGasConstant) {
  Us1976Params hot;
  hot.temperature_offset = 25.0;
  hot.gas_constant = 287.0526;
  check_random_altitudes(hot, 8);
  Us1976Params cold;
  cold.temperature_offset = -40.0;
  check_random_altitudes(cold, 9);
}

TEST(AtmosphereExpansion, IsCalcBitForBitAtItsAltitude) {
  const AtmosphereModel model;
  const Us1976Atmosphere exact;
  for (double z0 : {-4900.0, 0.0, 300.0, 10000.0, 15000.0, 25000.0, 40000.0, 50000.0, 60000.0, 79000.0}) {
    AtmosphereExpansion e;
    ASSERT_TRUE(e.reset(model, z0)) << z0;
    AtmosphereState s;
    ASSERT_TRUE(e.calc(z0, s));
    const AtmosphereState x = exact.calc(z0);
    EXPECT_EQ(s.temperature, x.temperature) << z0;
    EXPECT_EQ(s.molecular_scale_temperature, x.molecular_scale_temperature) << z0;
    EXPECT_EQ(s.pressure, x.pressure) << z0;
    EXPECT_EQ(s.density, x.density) << z0;
    EXPECT_EQ(s.speed_of_sound, x.speed_of_sound) << z0;
    EXPECT_EQ(s.dynamic_viscosity, x.dynamic_viscosity) << z0;
    EXPECT_EQ(s.kinematic_viscosity, x.kinematic_viscosity) << z0;
  }
}

TEST(AtmosphereExpansion, DeclinesLayerBasesTheEndsFarAltitudesAndTheConstantAtmosphere) {
  const AtmosphereModel model;
  AtmosphereExpansion e;
  // 11 km' (the tropopause) as a geometric altitude, and 8 m either side: both straddle it.
  const double tropopause = calc_geometric_altitude(11000.0);
  EXPECT_FALSE(e.reset(model, tropopause));
  EXPECT_FALSE(e.reset(model, tropopause - 8.0));
  EXPECT_FALSE(e.reset(model, tropopause + 8.0));
  EXPECT_TRUE(e.reset(model, tropopause - 17.0));
  EXPECT_TRUE(e.reset(model, tropopause + 17.0));
  // The range's low end, 80 km (M / M0 departs from 1) and beyond.
  EXPECT_FALSE(e.reset(model, -5000.0));
  EXPECT_FALSE(e.reset(model, -4990.0));
  EXPECT_FALSE(e.reset(model, 79990.0));
  EXPECT_FALSE(e.reset(model, 85000.0));
  EXPECT_FALSE(e.reset(model, 1.0e7));
  EXPECT_FALSE(e.reset(model, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(e.reset(model, std::numeric_limits<double>::infinity()));
  ASSERT_TRUE(e.reset(model, 300.0));
  AtmosphereState s;
  s.pressure = -1.0;
  EXPECT_TRUE(e.calc(300.0 + AtmosphereExpansion::kRadius, s));
  s.pressure = -1.0;
  EXPECT_FALSE(e.calc(300.0 + 1.0001 * AtmosphereExpansion::kRadius, s));
  EXPECT_FALSE(e.calc(std::numeric_limits<double>::quiet_NaN(), s));
  EXPECT_EQ(s.pressure, -1.0);  // untouched
  e.clear();
  EXPECT_FALSE(e.calc(300.0, s));
  EXPECT_FALSE(e.reset(AtmosphereModel(ConstantAtmosphereParams{}), 300.0));
}

}  // namespace
}  // namespace uavdyn
