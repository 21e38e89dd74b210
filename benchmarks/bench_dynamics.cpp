// Speed of the dynamics hot loop: one derivative evaluation and one RK4 step of a rigid body with
// constant-coefficient aerodynamics (the NESC brick), over the flat and the rotating WGS-84 Earth,
// a whole simulate() run without output (steps per second), and one RK4 step of the Aerosonde.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/env/turbulence.hpp"
#include "uavdyn/forces/constant_aero.hpp"
#include "uavdyn/forces/propulsion.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_start.hpp"
#include "uavdyn/sim/control_timeline.hpp"
#include "uavdyn/sim/integrators.hpp"
#include "uavdyn/sim/simulator.hpp"
#include "uavdyn/sim/step_core.hpp"

#include <array>
#include <string>

namespace {

using namespace uavdyn;

// range(0): 0 flat Earth (normal gravity), 1 rotating WGS-84 (J2); range(1): 1 with the aero
// component, 0 the bare rigid body (gravity only).
Model make_model(EarthKind kind, bool with_aero = true) {
  MassProperties mp;
  mp.mass = 2.26796;
  mp.I_Bo_B = make_inertia(0.0025682, 0.0084210, 0.0097547);
  Environment env;
  env.earth.kind = kind;
  env.earth.origin = Geodetic{0.6, -1.3, 0.0};
  if (kind == EarthKind::ellipsoidal) {
    env.gravity = GravitationModel{};
  } else {
    FlatGravityParams g;
    g.kind = FlatGravityKind::normal;
    env.gravity = FlatGravityModel(g);
  }
  ConstantAeroParams aero;
  aero.C_D = 0.01;
  aero.C_ell_p = aero.C_m_q = aero.C_n_r = -1.0;
  std::vector<std::unique_ptr<ForceComponent>> components;
  if (with_aero) {
    components.push_back(std::make_unique<ConstantAero>(aero, ReferenceGeometry{0.020645, 0.1016, 0.2032}));
  }
  return Model(RigidBody(mp), env, std::move(components));
}

StateVector initial_state(const Model& model) {
  InitialCondition ic;
  ic.position_kind = InitialCondition::Position::geodetic;
  ic.geodetic = Geodetic{0.6, -1.3, 3000.0};
  ic.velocity_kind = InitialCondition::Velocity::body;
  ic.v_B = Vec3(30.0, 1.0, 2.0);
  ic.euler = {0.1, 0.05, 0.7};
  ic.w_B = Vec3(0.17, 0.35, 0.52);
  return model.make_state(ic);
}

void BM_Derivative(benchmark::State& state) {
  const Model model = make_model(static_cast<EarthKind>(state.range(0)), state.range(1) != 0);
  const StateVector x = initial_state(model);
  StateVector xdot(model.state_count());
  const Controls u;
  const StepInputs in;
  DerivativeData data = model.make_data();
  double t = 0.0;
  for (auto _ : state) {
    model.calc_derivative(t, x, u, in, xdot, &data);
    benchmark::DoNotOptimize(xdot.data());
    t += 1e-3;
  }
}
BENCHMARK(BM_Derivative)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"ellipsoidal", "aero"});

void BM_Rk4Step(benchmark::State& state) {
  const Model model = make_model(static_cast<EarthKind>(state.range(0)), state.range(1) != 0);
  StateVector x = initial_state(model);
  const Controls u;
  const StepInputs in;
  DerivativeData data = model.make_data();
  const auto f = [&](double tt, const StateVector& xx, StateVector& xd) {
    model.calc_derivative(tt, xx, u, in, xd, &data);
  };
  Rk4Workspace ws;
  double t = 0.0;
  for (auto _ : state) {
    rk4_step(f, t, x, 1e-3, ws);
    normalize_attitude(x);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Rk4Step)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"ellipsoidal", "aero"});

// A whole run through simulate(): 60 s at 1 ms RK4 steps, no sink, so steps/s include the
// simulator's per-step checks (finite state, atmosphere range, ground).
void BM_SimulateRun(benchmark::State& state) {
  const Model model = make_model(static_cast<EarthKind>(state.range(0)), state.range(1) != 0);
  const StateVector x0 = initial_state(model);
  SimSettings s;
  s.duration = 60.0;
  s.step = 1e-3;
  s.output_interval = 1.0;
  long steps = 0;
  for (auto _ : state) {
    const SimResult r = simulate(model, x0, s, {}, {});
    steps += r.steps;
    benchmark::DoNotOptimize(r.t_end);
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateRun)->ArgsProduct({{0, 1}, {1}})->ArgNames({"ellipsoidal", "aero"})->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

uavdyn::Scenario aerosonde_example() {
  return uavdyn::load_scenario(std::string(UAVDYN_SOURCE_DIR) + "/examples/aerosonde/doublet_in_turbulence.yaml");
}

/// RK4 steps of scenario `sc`'s aircraft from its trim, with the held inputs recomputed per step as
/// the stepping core does (counter "states": the state vector's size).
void run_rk4_steps(benchmark::State& state, const uavdyn::Scenario& sc) {
  const Model model = uavdyn::build_model(sc);
  const uavdyn::ScenarioStart start = uavdyn::make_scenario_start(sc, model);  // from its trim
  const Controls u = uavdyn::ControlTimeline(start.controls).at(0.0);
  StateVector x = start.state;
  uavdyn::TurbulenceNoise source(1);
  const std::array<double, 6> noise = source.draw(0.01);
  uavdyn::DerivativeData data = model.make_data();
  uavdyn::StepInputs in;
  const auto f = [&](double tt, const StateVector& xx, StateVector& xd) {
    model.calc_derivative(tt, xx, u, in, xd, &data);
  };
  Rk4Workspace ws;
  double t = 0.0;
  const StateVector x0 = x;
  const uavdyn::FlightCondition fc0 = model.calc_flight_condition(t, x, u, uavdyn::FlightConditionDetail::dynamics);
  long n = 0;
  for (auto _ : state) {
    model.calc_step_inputs(fc0, noise, in);  // per step, as the stepping core computes them
    model.expand_about(x, data);             // and the stages' expansion, as it does at a step's end
    rk4_step(f, t, x, 0.01, ws);
    normalize_attitude(x);
    benchmark::DoNotOptimize(x.data());
    if (++n % 2000 == 0) {
      x = x0;  // stay near the trimmed flight
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["states"] = static_cast<double>(model.state_count());
}

/// Steps of scenario `sc`'s aircraft from its trim through the stepping core (sim/step_core.hpp).
void run_step_core(benchmark::State& state, const uavdyn::Scenario& sc) {
  const Model model = uavdyn::build_model(sc);
  const uavdyn::ScenarioStart start = uavdyn::make_scenario_start(sc, model);
  const Controls u = uavdyn::ControlTimeline(start.controls).at(0.0);
  uavdyn::StepCore core(model, uavdyn::StepCoreSettings{});
  core.reset(start.state, 0.0, u);
  long n = 0;
  for (auto _ : state) {
    core.step(0.01, 0.01 * static_cast<double>(core.steps() + 1), u);
    benchmark::DoNotOptimize(core.x().data());
    if (++n % 2000 == 0) {
      core.reset(start.state, 0.0, u);  // stay near the trimmed flight
    }
  }
  state.SetItemsProcessed(state.iterations());
}

// The Aerosonde of the README's main job (Beard & McLain aerodynamics, motor and propeller,
// actuator lags from the bundled airframe, Dryden turbulence): one RK4 step at 10 ms, with the
// turbulence noise and filter coefficients held over the step as the stepping core holds them
// (the coefficients computed once per step, from a flight condition that the core has anyway for
// its stop checks and that this benchmark takes once).
void BM_AerosondeRk4Step(benchmark::State& state) { run_rk4_steps(state, aerosonde_example()); }
BENCHMARK(BM_AerosondeRk4Step);

// The same Aerosonde through the stepping core (sim/step_core.hpp) that simulate() and the Stepper
// run: the noise draw, the held inputs, the RK4 step, the flight condition at its end and the stop
// checks; steps per second of what a driver gets.
void BM_AerosondeStepCore(benchmark::State& state) { run_step_core(state, aerosonde_example()); }
BENCHMARK(BM_AerosondeStepCore);

}  // namespace

namespace {

// Issue #22, target 1: the Aerosonde of BM_AerosondeRk4Step (motor, actuator lags, Dryden) over
// the Earth of most scenarios, and its flat twin. range(0) = 0: the flat Earth with constant
// gravity (9.81 m/s^2) and constant density (the example file as it is, the same aircraft as
// BM_AerosondeRk4Step); range(0) = 1: the rotating WGS-84 Earth with J2 gravitation and the US
// 1976 atmosphere, the same aircraft, origin, turbulence, trim and step. Both are trimmed at 25 m/s
// and 300 m in their own environment.
//
// range(1) (the scaling with the number of extra states, issue #22 "Scaling"):
//   0 none: no actuator lag, no turbulence, the motor without rotor dynamics (13 states);
//   1 + the motor's rotor speed (rotor_dynamics, 0.002 kg m^2: a 0.1 kg 20-in propeller);
//   2 + the lags of elevator, aileron and rudder (the airframe's 0.02 s);
//   3 + Dryden turbulence (the example's moderate severity);
//   4 the airframe as bundled (lags and Dryden, the motor without rotor dynamics).
uavdyn::Scenario make_aerosonde_scenario(bool realistic, int extras) {
  uavdyn::Scenario sc =
      uavdyn::load_scenario(std::string(UAVDYN_SOURCE_DIR) + "/examples/aerosonde/doublet_in_turbulence.yaml");
  if (realistic) {
    sc.earth.kind = EarthKind::ellipsoidal;  // WGS-84 and its rotation (kWgs84)
    sc.gravity = GravitationParams{};        // J2
    sc.atmosphere = Us1976Params{};
  }
  if (extras < 4) {
    auto& motor = sc.vehicle.propulsion.at(0).params<MotorPropellerParams>();
    if (extras >= 1) {
      motor.rotor_dynamics = true;
      motor.rotor_inertia = 0.002;
    }
    if (extras < 2) {
      for (auto& a : sc.vehicle.controls.actuators) {
        a.time_constant = 0.0;
      }
    }
    if (extras < 3) {
      sc.turbulence.reset();
    }
  }
  return sc;
}

void BM_AerosondeEarthRk4Step(benchmark::State& state) {
  run_rk4_steps(state, make_aerosonde_scenario(state.range(0) != 0, static_cast<int>(state.range(1))));
}
BENCHMARK(BM_AerosondeEarthRk4Step)->ArgsProduct({{0, 1}, {0, 1, 2, 3, 4}})->ArgNames({"realistic", "extras"});

// The same pair through the stepping core (BM_AerosondeStepCore), the airframe as bundled.
void BM_AerosondeEarthStepCore(benchmark::State& state) {
  run_step_core(state, make_aerosonde_scenario(state.range(0) != 0, 4));
}
BENCHMARK(BM_AerosondeEarthStepCore)->Arg(0)->Arg(1)->ArgName("realistic");

}  // namespace
