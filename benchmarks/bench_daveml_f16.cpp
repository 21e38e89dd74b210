// Cost of the F-16 flown from its DAVE-ML package (examples/nesc/vehicles/f16.yaml: F16_aero.dml
// and F16_prop.dml evaluated per derivative, over the rotating WGS-84 Earth with J2 and US 1976)
// against the Aerosonde (Beard & McLain aerodynamics, motor and propeller; the same Earth, gravity
// and atmosphere, no turbulence, no actuator lags): one derivative evaluation and one RK4 step at
// 10 ms near each one's trim. (The time to load the package: bench_daveml.cpp.)
#include <benchmark/benchmark.h>

#include <string>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/assembly/scenario_flight.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_start.hpp"
#include "uavdyn/sim/control_timeline.hpp"
#include "uavdyn/sim/integrators.hpp"

namespace {

using namespace uavdyn;

const std::string kSource = UAVDYN_SOURCE_DIR;

struct Point {
  StateVector x;
  Controls u;
};

/// The F-16 of Atmos_11 at its trim: the scenario's controller (F16_control.dml, SAS and autopilot
/// off) trims its own trim inputs (loop/daveml_law_trim.hpp), as `uavdyn sim` flies it.
Point f16_trim(const ScenarioFlight& flight) { return {flight.start().state, flight.law_trim()->controls}; }

const ScenarioFlight& f16() {
  static const ScenarioFlight flight(load_scenario(kSource + "/examples/nesc/atmos_11_f16_trim_subsonic.yaml"));
  return flight;
}

Scenario aerosonde() {
  Scenario sc = load_scenario(kSource + "/examples/aerosonde/doublet_in_turbulence.yaml");
  sc.earth.kind = EarthKind::ellipsoidal;  // as the F-16's: rotating WGS-84, J2, US 1976
  sc.gravity = GravitationParams{};
  sc.atmosphere = Us1976Params{};
  sc.turbulence.reset();
  for (auto& a : sc.vehicle.controls.actuators) {
    a.time_constant = 0.0;
  }
  return sc;
}

Point aerosonde_trim(const Model& model, const Scenario& sc) {
  const ScenarioStart start = make_scenario_start(sc, model);
  return {start.state, ControlTimeline(start.controls).at(0.0)};
}

void derivative(benchmark::State& state, const Model& model, const Point& p) {
  StateVector xdot(p.x.size());
  DerivativeData data = model.make_data();
  for (auto _ : state) {
    model.calc_derivative(0.0, p.x, p.u, StepInputs{}, xdot, &data);
    benchmark::DoNotOptimize(xdot.data());
  }
  state.counters["states"] = static_cast<double>(model.state_count());
}

void rk4(benchmark::State& state, const Model& model, const Point& p) {
  DerivativeData data = model.make_data();
  const auto f = [&](double tt, const StateVector& xx, StateVector& xd) {
    model.calc_derivative(tt, xx, p.u, StepInputs{}, xd, &data);
  };
  Rk4Workspace ws;
  StateVector x = p.x;
  double t = 0.0;
  long n = 0;
  for (auto _ : state) {
    rk4_step(f, t, x, 0.01, ws);
    normalize_attitude(x);
    benchmark::DoNotOptimize(x.data());
    if (++n % 2000 == 0) {
      x = p.x;  // stay near the trim
      t = 0.0;
    }
  }
}

void BM_F16Derivative(benchmark::State& state) { derivative(state, f16().model(), f16_trim(f16())); }
BENCHMARK(BM_F16Derivative);

void BM_AerosondeDerivative(benchmark::State& state) {
  const Scenario sc = aerosonde();
  const Model model = build_model(sc);
  derivative(state, model, aerosonde_trim(model, sc));
}
BENCHMARK(BM_AerosondeDerivative);

void BM_F16Rk4Step(benchmark::State& state) { rk4(state, f16().model(), f16_trim(f16())); }
BENCHMARK(BM_F16Rk4Step);

void BM_AerosondeRk4Step(benchmark::State& state) {
  const Scenario sc = aerosonde();
  const Model model = build_model(sc);
  rk4(state, model, aerosonde_trim(model, sc));
}
BENCHMARK(BM_AerosondeRk4Step);

}  // namespace
