// BatchStepper at N = 1024 against the plain C++ loop over 1024 Steppers: the Aerosonde
// (data/airframes/aerosonde.yaml: motor, actuators with lag) in moderate Dryden turbulence, RK4 at
// 0.01 s, from its trim (examples/aerosonde/doublet_in_turbulence.yaml). Each iteration is one step
// of all N aircraft (N aircraft-steps); the aircraft are reset to the trim every 2000 steps
// (20 s, outside the timing) so that none reaches a stop rule. Reports aircraft-steps per second.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_start.hpp"
#include "uavdyn/sim/batch_stepper.hpp"
#include "uavdyn/sim/control_timeline.hpp"

namespace {

constexpr long kAircraft = 1024;
constexpr int kStepsBetweenResets = 2000;

struct Aerosonde {
  uavdyn::Scenario sc =
      uavdyn::load_scenario(std::string(UAVDYN_SOURCE_DIR) + "/examples/aerosonde/doublet_in_turbulence.yaml");
  uavdyn::Model model = uavdyn::build_model(sc);
  uavdyn::ScenarioStart start = uavdyn::make_scenario_start(sc, model);
  uavdyn::Controls u0 = uavdyn::ControlTimeline(start.controls).at(0.0);
  uavdyn::StepperSettings settings = uavdyn::StepperSettings::from(sc.simulation);
};

const Aerosonde& aerosonde() {
  static const Aerosonde a;
  return a;
}

void BM_BatchStepper1024(benchmark::State& state) {
  const Aerosonde& a = aerosonde();
  uavdyn::BatchStepper batch(a.model, a.start.state, a.u0, a.settings, kAircraft, static_cast<int>(state.range(0)));
  int k = 0;
  for (auto _ : state) {
    if (++k == kStepsBetweenResets) {
      state.PauseTiming();
      for (long i = 0; i < kAircraft; ++i) {
        batch.reset(i, a.start.state);
      }
      k = 0;
      state.ResumeTiming();
    }
    batch.step();
  }
  state.counters["aircraft_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kAircraft), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BatchStepper1024)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The baseline: the same aircraft as a plain vector of N Steppers stepped in a C++ loop (N = 1024:
// BM_BatchStepper1024's). N = 1 to 1024 gives the cost per aircraft-step against the working set
// (sizeof(Stepper) is 5.2 KB: the RK4 vectors and the flight conditions; the noise stream is one
// word since session 15, its mt19937_64 was 2.5 KB), from one aircraft that stays in the L1 cache,
// as the ensemble flies it, to 1024 (5.4 MB) that the loop streams through every step.
void BM_SteppersLoopN(benchmark::State& state) {
  const Aerosonde& a = aerosonde();
  const long n = state.range(0);
  std::vector<uavdyn::Stepper> aircraft;
  aircraft.reserve(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    uavdyn::StepperSettings s = a.settings;
    s.seed = uavdyn::BatchStepper::aircraft_seed(a.settings.seed, i);
    aircraft.emplace_back(a.model, a.start.state, s);
    aircraft.back().set_controls(a.u0);
    aircraft.back().reset(a.start.state);
  }
  int k = 0;
  for (auto _ : state) {
    if (++k == kStepsBetweenResets) {
      state.PauseTiming();
      for (uavdyn::Stepper& s : aircraft) {
        s.reset(a.start.state);
      }
      k = 0;
      state.ResumeTiming();
    }
    for (uavdyn::Stepper& s : aircraft) {
      s.step();
    }
  }
  state.counters["aircraft_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * n), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SteppersLoopN)->Arg(1)->Arg(8)->Arg(64)->Arg(1024)->UseRealTime();

}  // namespace
