// Speed of the trim: the Aerosonde (motor, actuators) in the book's constant air, straight and
// level, in a climbing turn, and a trim that fails (below the stall speed: the diagnosis scans
// the lift curve).
#include <benchmark/benchmark.h>

#include "uavdyn/analysis/trim.hpp"
#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/io/flight_setup.hpp"

namespace {

using namespace uavdyn;

Model book_aerosonde() {
  FlightSetup setup;
  setup.density = 1.2682;
  setup.gravity = 9.81;
  return build_model(load_vehicle(std::string(UAVDYN_SOURCE_DIR) + "/data/airframes/aerosonde.yaml"), setup);
}

void run(benchmark::State& state, const TrimSpec& spec) {
  const Model m = book_aerosonde();
  int evaluations = 0;
  for (auto _ : state) {
    const TrimResult r = trim(m, spec);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.residual_norm);
  }
  state.counters["evaluations"] = evaluations;
}

void BM_TrimStraight(benchmark::State& state) { run(state, TrimSpec::steady(25.0)); }
void BM_TrimClimbingTurn(benchmark::State& state) { run(state, TrimSpec::steady(22.0, 0.05, -200.0)); }
void BM_TrimBelowStall(benchmark::State& state) { run(state, TrimSpec::steady(8.0)); }

BENCHMARK(BM_TrimStraight)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrimClimbingTurn)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrimBelowStall)->Unit(benchmark::kMillisecond);

}  // namespace
