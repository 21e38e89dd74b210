// Cost of the linear analysis of the Aerosonde (data/airframes/aerosonde.yaml: Beard & McLain
// aerodynamics, motor and propeller, three lagged actuators: 16 states) at mavsim's published trim
// (Va = 25 m/s, level): linearize() in the quaternion form (16 states + 5 inputs: 42 derivative
// evaluations) and the Euler form (15 + 5: 40), the decoupled models, their modes, and the
// transfer-function coefficients (20 evaluations).
#include <benchmark/benchmark.h>

#include <string>

#include "uavdyn/analysis/linearize.hpp"
#include "uavdyn/analysis/modes.hpp"
#include "uavdyn/analysis/transfer_functions.hpp"
#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/frames/wind_triangle.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_text.hpp"
#include "uavdyn/math/quaternion.hpp"

namespace {

using namespace uavdyn;

const std::string kScenario = R"(vehicle: aerosonde
earth: {model: flat}
gravity: {model: constant, g_mps2: 9.81}
atmosphere: {model: constant, density_kgpm3: 1.2682}
initial:
  position: {north_m: 0, east_m: 0, down_m: -100}
  velocity: {airspeed_mps: 25}
simulation: {duration_s: 1}
)";

const Controls kTrimInput{-0.124778, 0.001836, -0.000303, 0.676752, 0.0};

Model aerosonde() {
  return build_model(load_scenario_from_string(kScenario, std::string(UAVDYN_SOURCE_DIR) + "/bench.yaml"));
}

StateVector trim_state(const Model& model) {
  StateVector x = StateVector::Zero(model.state_count());
  x[2] = -100.0;
  x.segment<3>(3) = calc_v_AB_B(25.000000291201477, 0.05001104395214544, 0.0);
  x.segment<4>(6) = to_wxyz(calc_q_from_euler(EulerAngles{0.0, 0.05001119284259128, 0.0}));
  model.settle_extra_states(0.0, kTrimInput, x);
  return x;
}

void BM_LinearizeQuaternionForm(benchmark::State& state) {
  const Model model = aerosonde();
  const StateVector x = trim_state(model);
  for (auto _ : state) {
    benchmark::DoNotOptimize(linearize(model, x, kTrimInput));
  }
}
BENCHMARK(BM_LinearizeQuaternionForm)->Unit(benchmark::kMicrosecond);

void BM_LinearizeEulerForm(benchmark::State& state) {
  const Model model = aerosonde();
  const StateVector x = trim_state(model);
  LinearizeOptions options;
  options.form = AttitudeForm::euler;
  for (auto _ : state) {
    benchmark::DoNotOptimize(linearize(model, x, kTrimInput, options));
  }
}
BENCHMARK(BM_LinearizeEulerForm)->Unit(benchmark::kMicrosecond);

void BM_LongitudinalAndLateral(benchmark::State& state) {
  const Model model = aerosonde();
  LinearizeOptions options;
  options.form = AttitudeForm::euler;
  const LinearModel e = linearize(model, trim_state(model), kTrimInput, options);
  for (auto _ : state) {
    benchmark::DoNotOptimize(longitudinal(e));
    benchmark::DoNotOptimize(lateral(e));
  }
}
BENCHMARK(BM_LongitudinalAndLateral)->Unit(benchmark::kMicrosecond);

void BM_LongitudinalAndLateralModes(benchmark::State& state) {
  const Model model = aerosonde();
  LinearizeOptions options;
  options.form = AttitudeForm::euler;
  const LinearModel e = linearize(model, trim_state(model), kTrimInput, options);
  const LinearModel lon = longitudinal(e), lat = lateral(e);
  for (auto _ : state) {
    benchmark::DoNotOptimize(calc_longitudinal_modes(lon));
    benchmark::DoNotOptimize(calc_lateral_modes(lat));
  }
}
BENCHMARK(BM_LongitudinalAndLateralModes)->Unit(benchmark::kMicrosecond);

void BM_TransferFunctionCoefficients(benchmark::State& state) {
  const Model model = aerosonde();
  TrimResult trim;
  trim.converged = true;
  trim.state = trim_state(model);
  trim.controls = kTrimInput;
  for (auto _ : state) {
    benchmark::DoNotOptimize(calc_transfer_function_coefficients(model, trim));
  }
}
BENCHMARK(BM_TransferFunctionCoefficients)->Unit(benchmark::kMicrosecond);

}  // namespace
