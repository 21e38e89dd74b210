// A DAVE-ML controller's command dispersed by an ensemble (docs/scenario_format.md, "Monte Carlo
// ensembles": `controller.commands[i].value`): the NESC F-16 altitude change (Atmos_13p1, whose
// law steps its altitude command from 10013 ft to 10113 ft at 5 s) with that step's value drawn.
// Each run's law gets its draw, and the autopilot follows it: the height gained by 20 s has the
// sign of the step and grows with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "temp_files.hpp"
#include "uavdyn/ensemble/ensemble.hpp"

namespace uavdyn {
namespace {

namespace fs = std::filesystem;

constexpr double kFtToM = 0.3048;
constexpr double kStartAltitude_ft = 10013.0;  // the case's start and the law's set command

// Atmos_13p1 with its files named absolutely, and an ensemble of 5 runs that draws the step's value.
std::string dispersed_altitude_change() {
  const fs::path nesc = fs::path(UAVDYN_SOURCE_DIR) / "examples" / "nesc";
  std::ifstream in(nesc / "atmos_13p1_f16_altitude_change.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto replace = [&s](const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
  };
  replace("vehicle: vehicles/f16.yaml", "vehicle: " + (nesc / "vehicles" / "f16.yaml").string());
  replace("file: vehicles/F16_S119/F16_control.dml", "file: " + (nesc / "vehicles/F16_S119/F16_control.dml").string());
  return s + R"(
monte_carlo:
  runs: 5
  seed: 13
  dispersions:
    - {path: "controller.commands[0].value", distribution: uniform, low: 9813, high: 10313}
  metrics:
    - {kind: final, column: h_m}
)";
}

TEST(ControllerDispersion, EachRunsLawFollowsItsDrawnAltitudeCommand) {
  const test::TempFiles files;
  const Ensemble ensemble(files.write("altitude_change.yaml", dispersed_altitude_change()));
  ASSERT_EQ(ensemble.dispersions().names(), std::vector<std::string>{"controller.commands[0].value"});
  const EnsembleResult result = run_ensemble(ensemble, EnsembleOptions{});
  ASSERT_EQ(result.runs.size(), 5U);
  std::vector<std::pair<double, double>> step_and_gain;  // (command step ft, height gained m)
  for (const RunRecord& r : result.runs) {
    ASSERT_EQ(r.reason, "completed") << r.message;
    ASSERT_EQ(r.values.size(), 1U);
    // The draw reaches the law: the scenario of run k commands it.
    const Scenario s = ensemble.scenario().make(r.values);
    ASSERT_TRUE(s.controller.has_value());
    ASSERT_EQ(s.controller->law.commands.size(), 1U);
    EXPECT_EQ(s.controller->law.commands[0].value, r.values[0]);
    EXPECT_EQ(s.controller->law.commands[0].variable, "altitudeMslCommand");
    const double step_ft = r.values[0] - kStartAltitude_ft;
    const double gain_m = r.metrics.at(0) - kStartAltitude_ft * kFtToM;
    step_and_gain.emplace_back(step_ft, gain_m);
  }
  std::sort(step_and_gain.begin(), step_and_gain.end());
  // The draws span both signs of the step (uniform on [-200, +300] ft about the start).
  EXPECT_LT(step_and_gain.front().first, 0.0);
  EXPECT_GT(step_and_gain.back().first, 0.0);
  for (std::size_t i = 0; i < step_and_gain.size(); ++i) {
    const auto [step_ft, gain_m] = step_and_gain[i];
    std::printf("[ run      ] command step %+.1f ft (%+.2f m): %+.2f m gained by 20 s\n", step_ft, step_ft * kFtToM,
                gain_m);
    if (std::abs(step_ft) > 20.0) {
      EXPECT_EQ(gain_m > 0.0, step_ft > 0.0) << "step " << step_ft << " ft, gain " << gain_m << " m";
    }
    if (i > 0) {
      EXPECT_GT(gain_m, step_and_gain[i - 1].second) << "a larger step climbs higher";
    }
  }
}

}  // namespace
}  // namespace uavdyn
