// Benchmarks of the propulsion components: ns per calc_wrench (and per calc_state_derivative for
// the rotor-speed state), the way the derivative function calls them. Each benchmark walks a
// small precomputed array of flight conditions (airspeed 0-40 m/s, throttle 0-1) so that the
// call cannot be constant-folded or hoisted out of the loop.
#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <random>

#include "uavdyn/forces/propulsion.hpp"

namespace {

using uavdyn::FlightCondition;
using uavdyn::StateVector;

/// Inputs cycled through by each benchmark; a power of two so the index wraps with a mask.
constexpr std::size_t kInputs = 256;
constexpr int kOffset = 13;

std::array<FlightCondition, kInputs> make_conditions() {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> va(0.0, 40.0), dt(0.0, 1.0), w(-1.0, 1.0);
  std::array<FlightCondition, kInputs> out;
  for (FlightCondition& fc : out) {
    fc.atmosphere.density = 1.2682;
    fc.air.airspeed = va(rng);
    fc.v_AB_B = uavdyn::Vec3(fc.air.airspeed, 0.0, 0.0);
    fc.deflections.throttle = dt(rng);
    fc.w_IB_B = uavdyn::Vec3(w(rng), w(rng), w(rng));
  }
  return out;
}

StateVector make_state() {
  StateVector x = StateVector::Zero(kOffset + 1);
  x[kOffset] = 600.0;
  return x;
}

template <class Component>
void run_wrench(benchmark::State& state, const Component& c) {
  const auto fcs = make_conditions();
  const StateVector x = make_state();
  const uavdyn::Controls u;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.calc_wrench(fcs[i++ & (kInputs - 1)], u, x));
  }
}

void BM_SimplePropeller_calc_wrench(benchmark::State& state) {
  const uavdyn::SimplePropeller prop{uavdyn::SimplePropellerParams{}};
  run_wrench(state, prop);
}
BENCHMARK(BM_SimplePropeller_calc_wrench);

void BM_MotorPropeller_quasi_static_calc_wrench(benchmark::State& state) {
  const uavdyn::MotorPropeller prop{uavdyn::MotorPropellerParams{}};
  run_wrench(state, prop);
}
BENCHMARK(BM_MotorPropeller_quasi_static_calc_wrench);

uavdyn::MotorPropeller make_rotor_state_prop() {
  uavdyn::MotorPropellerParams p;
  p.rotor_dynamics = true;
  p.rotor_inertia = 0.002;
  uavdyn::MotorPropeller prop{p};
  prop.set_state_offset(kOffset);
  return prop;
}

void BM_MotorPropeller_rotor_state_calc_wrench(benchmark::State& state) {
  const uavdyn::MotorPropeller prop = make_rotor_state_prop();
  run_wrench(state, prop);
}
BENCHMARK(BM_MotorPropeller_rotor_state_calc_wrench);

void BM_MotorPropeller_rotor_state_calc_state_derivative(benchmark::State& state) {
  const uavdyn::MotorPropeller prop = make_rotor_state_prop();
  const auto fcs = make_conditions();
  const StateVector x = make_state();
  StateVector xdot = StateVector::Zero(kOffset + 1);
  const uavdyn::Controls u;
  const uavdyn::StepInputs in;
  std::size_t i = 0;
  for (auto _ : state) {
    prop.calc_state_derivative(fcs[i++ & (kInputs - 1)], u, x, in, xdot);
    benchmark::DoNotOptimize(xdot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MotorPropeller_rotor_state_calc_state_derivative);

}  // namespace
