// Benchmarks of the DAVE-ML importer on the NESC F-16 package (examples/nesc/vehicles/F16_S119): the time
// to read, parse and compile the five files (issue 20's target: under 20 ms), the aero file alone,
// and one evaluation of the compiled aero model (9 inputs, 6 coefficients from 17 gridded tables)
// over a precomputed array of flight conditions so that the call cannot be hoisted.
#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <random>
#include <string>

#include "uavdyn/io/daveml_file.hpp"

namespace {

const std::string kDir = std::string(UAVDYN_SOURCE_DIR) + "/examples/nesc/vehicles/F16_S119/";

void BM_DavemlLoadCompileF16Package(benchmark::State& state) {
  for (auto _ : state) {
    for (const char* f : {"F16_aero.dml", "F16_prop.dml", "F16_inertia.dml", "F16_control.dml", "F16_gnc.dml"}) {
      uavdyn::DavemlModel m = uavdyn::load_daveml(kDir + f);
      benchmark::DoNotOptimize(m);
    }
  }
}
BENCHMARK(BM_DavemlLoadCompileF16Package)->Unit(benchmark::kMillisecond);

void BM_DavemlLoadCompileF16Aero(benchmark::State& state) {
  for (auto _ : state) {
    uavdyn::DavemlModel m = uavdyn::load_daveml(kDir + "F16_aero.dml");
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_DavemlLoadCompileF16Aero)->Unit(benchmark::kMillisecond);

void BM_DavemlEvaluateF16Aero(benchmark::State& state) {
  const uavdyn::DavemlModel m = uavdyn::load_daveml(kDir + "F16_aero.dml");
  const auto& p = m.program;
  uavdyn::daveml::ProgramData d = p.make_data();
  const std::array<int, 9> in = {p.index("vt"), p.index("alpha"), p.index("beta"), p.index("p"), p.index("q"),
                                 p.index("r"),  p.index("el"),    p.index("ail"),  p.index("rdr")};
  constexpr std::size_t kInputs = 256;
  std::array<std::array<double, 9>, kInputs> cases{};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> vt(300, 900), a(-10, 45), b(-20, 20), w(-1, 1), s(-25, 25);
  for (auto& c : cases) {
    c = {vt(rng), a(rng), b(rng), w(rng), w(rng), w(rng), s(rng), s(rng), s(rng)};
  }
  const std::size_t cz = static_cast<std::size_t>(p.index("cz"));
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& c = cases[k++ & (kInputs - 1)];
    for (std::size_t i = 0; i < in.size(); ++i) {
      d.values[static_cast<std::size_t>(in[i])] = c[i];
    }
    p.evaluate(d);
    benchmark::DoNotOptimize(d.values[cz]);
  }
}
BENCHMARK(BM_DavemlEvaluateF16Aero);

}  // namespace
