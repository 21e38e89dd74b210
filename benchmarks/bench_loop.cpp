// The cost of the closed loop per step: the Aerosonde of examples/aerosonde/waypoint_mission.yaml
// in moderate Dryden turbulence, RK4 at 0.01 s, stepped on the stepping core (sim/step_core.hpp)
// with the controls of each step from
//   open:           the trim's commands (a ScheduleController; flight condition at dynamics detail)
//   closed:         the FlightLoop without sensors (guidance and autopilot at 100 Hz on the truth)
//   closed_sensors: the FlightLoop with the bundled MEMS sensors logged (their sampling each step)
//   sensors_input:  the FlightLoop reading the sensors (gyro, baro, pitot, GPS)
// Items are steps: steps per second of what simulate() does per step, without the log.
//
// Issue 15's target: the closed loop with sensors at most 25 % over the open loop. Instructions
// per step (the step core's step plus the controller's update, inclusive; callgrind 3.19, GCC 12
// -O3 with LTO, x86-64), from
//   valgrind --tool=callgrind bench_loop --benchmark_filter='BM_MissionStep/variant:N$'
//     --benchmark_min_time=0.2   (one command)
//   callgrind_annotate --inclusive=yes --tree=calling --threshold=100
// divided by the calls of StepCore::step:
//   variant           before (7a98f8d)   after     over open
//   open                  9,361         9,361
//   closed               10,998        10,125     +17.5 % -> +8.2 %
//   closed_sensors       12,644        11,675     +35.1 % -> +24.7 %
//   sensors_input        12,729        12,221     +36.0 % -> +30.5 %
// closed_sensors' FlightLoop::update, before -> after: sensor sampling 1,041 -> 1,002, the sensor
// truth's wrench 586 -> 518, truth navigation 750 -> 284, guidance 627 -> 219, the autopilot and the
// loop 292 -> 302 (docs/models.md, "The closed loop's step at lower cost").
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "uavdyn/assembly/scenario_flight.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/sim/step_core.hpp"

namespace {

using uavdyn::ControllerInput;
using uavdyn::Controls;

enum Variant { kOpen, kClosed, kClosedSensors, kSensorsInput };

void BM_MissionStep(benchmark::State& state) {
  uavdyn::Scenario sc =
      uavdyn::load_scenario(std::string(UAVDYN_SOURCE_DIR) + "/examples/aerosonde/waypoint_mission.yaml");
  const auto variant = static_cast<Variant>(state.range(0));
  if (variant == kOpen) {
    sc.loop = uavdyn::FlightLoopConfig{};
  } else if (variant == kClosed) {
    sc.loop.sensors.reset();
  } else if (variant == kSensorsInput) {
    sc.loop.autopilot->input = uavdyn::LoopInput::sensors;
  }
  const uavdyn::ScenarioFlight flight(sc);
  const std::unique_ptr<uavdyn::Controller> controller = flight.make_controller();
  uavdyn::StepCoreSettings cs;
  cs.detail = controller->reads_state() ? uavdyn::FlightConditionDetail::full : uavdyn::FlightConditionDetail::dynamics;
  uavdyn::StepCore core(flight.model(), cs);
  Controls u = controller->initial_controls();
  const auto input = [&] {
    return controller->reads_state() ? ControllerInput{core.t(), &core.x(), &core.flight_condition()}
                                     : ControllerInput{core.t(), nullptr, nullptr};
  };
  const auto restart = [&] {
    u = controller->initial_controls();
    core.reset(flight.start().state, 0.0, u);
    controller->reset(input());
  };
  restart();
  long n = 0;
  for (auto _ : state) {
    controller->update(input(), u);
    core.step(0.01, 0.01 * static_cast<double>(core.steps() + 1), u);
    benchmark::DoNotOptimize(core.x().data());
    if (++n % 1000 == 0) {
      restart();  // 10 s of the mission, then again: the open loop spirals into the ground in about 40 s
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MissionStep)->ArgName("variant")->Arg(kOpen)->Arg(kClosed)->Arg(kClosedSensors)->Arg(kSensorsInput);

}  // namespace
