// Benchmarks of the aerodynamics components: ns per calc_wrench for the Beard & McLain derivative
// model, for tables sampled from it (six 3-D tables of 76 x 9 x 11 points over alpha, beta and
// elevator plus three 2-D aileron-rudder tables, as in tests/unit/forces/test_table_aero.cpp), and
// for ConstantAero as the floor. Each benchmark cycles through a precomputed array of flight
// conditions so that the call cannot be hoisted out of the loop.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "uavdyn/forces/beard_mclain_aero.hpp"
#include "uavdyn/forces/constant_aero.hpp"
#include "uavdyn/forces/table_aero.hpp"
#include "uavdyn/math/lookup_table.hpp"

namespace {

using namespace uavdyn;

/// Inputs cycled through by each benchmark; a power of two so the index wraps with a mask.
constexpr std::size_t kInputs = 256;

FlightCondition make_fc(double Va, double alpha, double beta, const Vec3& w, double de, double da, double dr) {
  FlightCondition fc;
  fc.air.airspeed = Va;
  fc.air.alpha = alpha;
  fc.air.beta = beta;
  fc.air.cos_alpha = std::cos(alpha);
  fc.air.sin_alpha = std::sin(alpha);
  fc.air.cos_beta = std::cos(beta);
  fc.air.sin_beta = std::sin(beta);
  fc.qbar = 0.5 * 1.2682 * Va * Va;
  fc.w_AB_B = w;
  fc.deflections.elevator = de;
  fc.deflections.aileron = da;
  fc.deflections.rudder = dr;
  return fc;
}

const std::array<FlightCondition, kInputs>& flight_conditions() {
  static const std::array<FlightCondition, kInputs> out = [] {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> Va(15.0, 35.0), alpha(-0.3, 0.6), beta(-0.2, 0.2), rate(-0.5, 0.5),
        surface(-0.3, 0.3);
    std::array<FlightCondition, kInputs> fcs;
    for (FlightCondition& fc : fcs) {
      fc = make_fc(Va(rng), alpha(rng), beta(rng), Vec3(rate(rng), rate(rng), rate(rng)), surface(rng), surface(rng),
                   surface(rng));
    }
    return fcs;
  }();
  return out;
}

std::vector<double> degrees(int from, int to, int step) {
  std::vector<double> v;
  for (int d = from; d <= to; d += step) v.push_back(d * kRadPerDeg);
  return v;
}

TableAeroParams tables_from(const BeardMcLainAero& bm) {
  const std::vector<double> A = degrees(-30, 45, 1), B = degrees(-20, 20, 5), E = degrees(-25, 25, 5),
                            S = degrees(-20, 20, 5);
  const auto three_d = [&](double AeroCoefficients::*k) {
    AeroTableParams p;
    p.variables = {AeroVariable::alpha, AeroVariable::beta, AeroVariable::elevator};
    p.table.breakpoints = {A, B, E};
    for (double a : A)
      for (double b : B)
        for (double e : E) p.table.values.push_back(bm.calc_coefficients(make_fc(25, a, b, Vec3::Zero(), e, 0, 0)).*k);
    return p;
  };
  const auto controls = [&](double AeroCoefficients::*k) {
    AeroTableParams p;
    p.variables = {AeroVariable::aileron, AeroVariable::rudder};
    p.table.breakpoints = {S, S};
    for (double da : S)
      for (double dr : S) p.table.values.push_back(bm.calc_coefficients(make_fc(25, 0, 0, Vec3::Zero(), 0, da, dr)).*k);
    return p;
  };
  TableAeroParams t;
  t.force_axes = AeroForceAxes::stability;
  t.C_D = {three_d(&AeroCoefficients::C_D)};
  t.C_L = {three_d(&AeroCoefficients::C_L)};
  t.C_m = {three_d(&AeroCoefficients::C_m)};
  t.C_Y = {three_d(&AeroCoefficients::C_Y), controls(&AeroCoefficients::C_Y)};
  t.C_ell = {three_d(&AeroCoefficients::C_ell), controls(&AeroCoefficients::C_ell)};
  t.C_n = {three_d(&AeroCoefficients::C_n), controls(&AeroCoefficients::C_n)};
  const BeardMcLainAeroParams& p = bm.params();
  t.C_D_q = p.C_D_q, t.C_L_q = p.C_L_q, t.C_m_q = p.C_m_q;
  t.C_Y_p = p.C_Y_p, t.C_Y_r = p.C_Y_r, t.C_ell_p = p.C_ell_p, t.C_ell_r = p.C_ell_r, t.C_n_p = p.C_n_p,
  t.C_n_r = p.C_n_r;
  return t;
}

void run(benchmark::State& state, const ForceComponent& component) {
  const auto& fcs = flight_conditions();
  const Controls u;
  const StateVector x = StateVector::Zero(13);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(component.calc_wrench(fcs[i++ & (kInputs - 1)], u, x));
  }
}

void BM_BeardMcLainAero_calc_wrench(benchmark::State& state) {
  const BeardMcLainAero aero(aerosonde_mavsim2020(), aerosonde_geometry());
  run(state, aero);
}
BENCHMARK(BM_BeardMcLainAero_calc_wrench);

void BM_TableAero_calc_wrench(benchmark::State& state) {
  const BeardMcLainAero bm(aerosonde_mavsim2020(), aerosonde_geometry());
  const TableAero aero(tables_from(bm), aerosonde_geometry());
  run(state, aero);
}
BENCHMARK(BM_TableAero_calc_wrench);

void BM_ConstantAero_calc_wrench(benchmark::State& state) {
  ConstantAeroParams p;
  p.C_D = 0.05, p.C_L = 0.5, p.C_m = -0.02, p.C_ell_p = -0.4, p.C_m_q = -8.0, p.C_n_r = -0.1;
  const ConstantAero aero(p, aerosonde_geometry());
  run(state, aero);
}
BENCHMARK(BM_ConstantAero_calc_wrench);

/// One 3-D lookup (76 x 9 x 11 grid), the unit of work of TableAero.
void BM_LookupTable_3d(benchmark::State& state) {
  LookupTableParams p;
  p.breakpoints = {degrees(-30, 45, 1), degrees(-20, 20, 5), degrees(-25, 25, 5)};
  p.values.assign(76 * 9 * 11, 0.0);
  for (std::size_t k = 0; k < p.values.size(); ++k) p.values[k] = std::sin(0.01 * static_cast<double>(k));
  const LookupTable table(p);
  const auto& fcs = flight_conditions();
  std::size_t i = 0;
  for (auto _ : state) {
    const FlightCondition& fc = fcs[i++ & (kInputs - 1)];
    const double x[3] = {fc.air.alpha, fc.air.beta, fc.deflections.elevator};
    benchmark::DoNotOptimize(table.calc(x));
  }
}
BENCHMARK(BM_LookupTable_3d);

}  // namespace
