// Tests of the scenario sections added for wind shear profiles, discrete gusts and per-component
// logging (src/io/wind_loader.cpp, gust_loader.cpp, output_loader.cpp): values load into the
// parameter structs as written (SI), a Model builds with the gust states, and every rule gives a
// message naming the file, the line and the key (docs/scenario_format.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_text.hpp"

namespace uavdyn {
namespace {

/// A small valid scenario, without wind, gust or output sections; `extra` is appended.
std::string scenario(const std::string& extra) {
  return R"(vehicle:
  name: test ball
  mass_kg: 2.0
  inertia_kgm2: {Ixx: 0.1, Iyy: 0.2, Izz: 0.25}
  reference: {area_m2: 0.5, span_m: 2.0, chord_m: 0.25}
  aerodynamics: {model: constant, C_D: 0.05}
earth:
  model: flat
gravity:
  model: constant
  g_mps2: 9.81
atmosphere:
  model: constant
  density_kgpm3: 1.2682
initial:
  position: {north_m: 0, east_m: 0, down_m: -100}
  velocity: {airspeed_mps: 25}
simulation:
  duration_s: 1
)" + extra;
}

const std::string kName = "s.yaml";

/// 1-based number of the first line of `text` that contains `needle`.
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << needle << "' not in the text";
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

/// Expects loading scenario(extra) to fail with "s.yaml:<line of `at`>: <rest>".
void expect_bad(const std::string& extra, const std::string& at, const std::string& rest) {
  const std::string text = scenario(extra);
  std::string message = "(no ConfigError)";
  try {
    (void)load_scenario_from_string(text, kName);
  } catch (const ConfigError& e) {
    message = e.what();
  }
  EXPECT_EQ(message, kName + ":" + std::to_string(line_of(text, at)) + ": " + rest) << text;
}

// ------------------------------------------------------------------------------------------------
// wind.shear: power_law and logarithmic
// ------------------------------------------------------------------------------------------------

TEST(ShearSection, PowerLawLoads) {
  const Scenario s = load_scenario_from_string(scenario(R"(wind:
  steady_ned_mps: [3, 4, 0]
  shear: {model: power_law, reference_h_m: 10, exponent: 0.142857, terrain_h_m: 120}
)"),
                                               kName);
  EXPECT_EQ(s.wind.shear, WindShearKind::power_law);
  EXPECT_EQ(s.wind.steady_N, Vec3(3.0, 4.0, 0.0));
  EXPECT_EQ(s.wind.reference_height, 10.0);
  EXPECT_EQ(s.wind.exponent, 0.142857);
  EXPECT_EQ(s.wind.terrain_height, 120.0);
  // The model sees the profile: at 10 m above the 120 m terrain the wind is steady_ned_mps.
  const Model m = build_model(s);
  EXPECT_EQ(m.environment().wind.calc_wind_N(130.0), Vec3(3.0, 4.0, 0.0));
  EXPECT_EQ(m.environment().wind.calc_wind_N(100.0), Vec3::Zero());
}

TEST(ShearSection, LogarithmicLoadsWithTheTerrainAtTheEllipsoidByDefault) {
  const Scenario s = load_scenario_from_string(scenario(R"(wind:
  steady_ned_mps: [5, 0, 0]
  shear: {model: logarithmic, reference_h_m: 6.096, roughness_length_m: 0.04572}
)"),
                                               kName);
  EXPECT_EQ(s.wind.shear, WindShearKind::logarithmic);
  EXPECT_EQ(s.wind.reference_height, 6.096);
  EXPECT_EQ(s.wind.roughness_length, 0.04572);
  EXPECT_EQ(s.wind.terrain_height, 0.0);
}

TEST(ShearSection, RequiredKeys) {
  expect_bad("wind:\n  shear: {model: power_law, exponent: 0.2}\n",
             "shear:", "missing required key 'wind.shear.reference_h_m'");
  expect_bad("wind:\n  shear: {model: power_law, reference_h_m: 10}\n",
             "shear:", "missing required key 'wind.shear.exponent'");
  expect_bad("wind:\n  shear: {model: logarithmic, reference_h_m: 10}\n",
             "shear:", "missing required key 'wind.shear.roughness_length_m'");
}

TEST(ShearSection, KeysThatDoNotApplyToTheModel) {
  expect_bad(
      "wind:\n  shear:\n    model: power_law\n    reference_h_m: 10\n    exponent: 0.2\n"
      "    roughness_length_m: 0.1\n",
      "roughness_length_m", "wind.shear.roughness_length_m: applies only to model logarithmic");
  expect_bad(
      "wind:\n  shear:\n    model: logarithmic\n    reference_h_m: 10\n    roughness_length_m: 0.1\n"
      "    exponent: 0.2\n",
      "exponent", "wind.shear.exponent: applies only to model power_law");
  expect_bad("wind:\n  shear:\n    model: linear\n    gradient_ned_mps_per_m: [0, 0.01, 0]\n    terrain_h_m: 5\n",
             "terrain_h_m", "wind.shear.terrain_h_m: applies only to models power_law and logarithmic");
  expect_bad(
      "wind:\n  shear:\n    model: power_law\n    reference_h_m: 10\n    exponent: 0.2\n"
      "    gradient_ned_mps_per_m: [0, 0.01, 0]\n",
      "gradient_ned_mps_per_m", "wind.shear.gradient_ned_mps_per_m: applies only to model linear");
  expect_bad("wind:\n  shear:\n    model: none\n    reference_h_m: 10\n", "reference_h_m",
             "wind.shear.reference_h_m: applies only to models linear, power_law and logarithmic");
}

TEST(ShearSection, PhysicalRulesNameTheLineAndKey) {
  expect_bad("wind:\n  shear:\n    model: power_law\n    reference_h_m: 0\n    exponent: 0.2\n", "reference_h_m",
             "wind.shear.reference_h_m = 0: must be > 0 (a height above the terrain, where the wind is "
             "steady_ned_mps)");
  expect_bad("wind:\n  shear:\n    model: power_law\n    reference_h_m: 10\n    exponent: -0.5\n", "exponent",
             "wind.shear.exponent = -0.5: must be finite and >= 0 (a negative exponent makes the wind infinite at "
             "the ground)");
  expect_bad("wind:\n  shear:\n    model: logarithmic\n    reference_h_m: 10\n    roughness_length_m: 0\n",
             "roughness_length_m",
             "wind.shear.roughness_length_m = 0: must be finite, > 0 and < shear.reference_h_m = 10");
  expect_bad("wind:\n  shear:\n    model: logarithmic\n    reference_h_m: 2\n    roughness_length_m: 3\n",
             "roughness_length_m",
             "wind.shear.roughness_length_m = 3: must be finite, > 0 and < shear.reference_h_m = 2");
  expect_bad("wind:\n  shear:\n    model: power_law\n    reference_h_m: 10\n    exponent: .nan\n", "exponent",
             "wind.shear.exponent = .nan: must be finite (NaN and infinity are not allowed)");
  expect_bad("wind:\n  shear: {model: powerlaw}\n",
             "shear:", "wind.shear.model = powerlaw: must be one of none, linear, power_law, logarithmic");
}

// ------------------------------------------------------------------------------------------------
// gust
// ------------------------------------------------------------------------------------------------

TEST(GustSection, OneMappingLoadsWithItsDefaults) {
  const Scenario s = load_scenario_from_string(scenario("gust: {length_m: 50, amplitude_mps: [0, 0, 3]}\n"), kName);
  ASSERT_EQ(s.gusts.size(), 1u);
  EXPECT_EQ(s.gusts[0].start_time, 0.0);
  EXPECT_EQ(s.gusts[0].length_B, Vec3::Constant(50.0));
  EXPECT_EQ(s.gusts[0].amplitude_B, Vec3(0.0, 0.0, 3.0));
  EXPECT_EQ(s.gusts[0].shape, DiscreteGustShape::rise_and_hold);
  const Model m = build_model(s);
  EXPECT_EQ(m.state_count(), 14);
  EXPECT_EQ(m.state_names().back(), "gust0_x_m");
  EXPECT_EQ(m.gust_offset(), 13);
}

TEST(GustSection, AListLoadsInOrder) {
  const Scenario s = load_scenario_from_string(scenario(R"(gust:
  - {start_time_s: 2, length_m: [30, 40, 50], amplitude_mps: [1, 2, 3], shape: full_cycle}
  - {start_time_s: 5, length_m: 60, amplitude_mps: [0, 0, -3]}
)"),
                                               kName);
  ASSERT_EQ(s.gusts.size(), 2u);
  EXPECT_EQ(s.gusts[0].start_time, 2.0);
  EXPECT_EQ(s.gusts[0].length_B, Vec3(30.0, 40.0, 50.0));
  EXPECT_EQ(s.gusts[0].shape, DiscreteGustShape::full_cycle);
  EXPECT_EQ(s.gusts[1].start_time, 5.0);
  EXPECT_EQ(s.gusts[1].amplitude_B, Vec3(0.0, 0.0, -3.0));
  const Model m = build_model(s);
  const auto names = m.state_names();
  ASSERT_EQ(names.size(), 15u);
  EXPECT_EQ(names[13], "gust0_x_m");
  EXPECT_EQ(names[14], "gust1_x_m");
}

TEST(GustSection, ErrorsNameTheLineAndKey) {
  expect_bad("gust: {amplitude_mps: [0, 0, 3]}\n", "gust:", "missing required key 'gust.length_m'");
  expect_bad("gust: {length_m: 50}\n", "gust:", "missing required key 'gust.amplitude_mps'");
  expect_bad("gust:\n  length_m: -5\n  amplitude_mps: [0, 0, 3]\n", "length_m",
             "gust.length_m = [-5, -5, -5]: every component must be finite and > 0");
  expect_bad("gust:\n  length_m: [10, 0, 10]\n  amplitude_mps: [0, 0, 3]\n", "length_m",
             "gust.length_m = [10, 0, 10]: every component must be finite and > 0");
  expect_bad("gust:\n  length_m: 50\n  amplitude_mps: [0, 3]\n", "amplitude_mps",
             "gust.amplitude_mps: expected a list of 3 numbers [u, v, w (body axes)], got a list of 2 items");
  expect_bad("gust:\n  start_time_s: -1\n  length_m: 50\n  amplitude_mps: [0, 0, 3]\n", "start_time_s",
             "gust.start_time_s = -1: must be >= 0 (the penetration distance starts at 0 at t = 0: a gust begins "
             "during the run)");
  expect_bad("gust:\n  length_m: 50\n  amplitude_mps: [0, 0, 3]\n  shape: bump\n", "shape",
             "gust.shape = bump: must be one of rise_and_hold, full_cycle");
  expect_bad(
      "gust:\n  - {length_m: 50, amplitude_mps: [0, 0, 3]}\n  - {length_m: 50, amplitude_mps: [0, 0, 3], "
      "lenght_m: 3}\n",
      "lenght_m", "unknown key 'lenght_m' in gust[1] (did you mean 'length_m'?)");
  expect_bad("gust:\n  - {length_m: 50, amplitude_mps: [0, 0, 3]}\n  - length_m: 0.0\n    amplitude_mps: [1, 0, 0]\n",
             "length_m: 0.0", "gust[1].length_m = [0, 0, 0]: every component must be finite and > 0");
}

// ------------------------------------------------------------------------------------------------
// output.component_forces
// ------------------------------------------------------------------------------------------------

TEST(OutputSection, ComponentForcesDefaultsToFalse) {
  EXPECT_FALSE(load_scenario_from_string(scenario(""), kName).component_forces);
  const Scenario s = load_scenario_from_string(scenario("output: {file: a.csv, rate_hz: 5}\n"), kName);
  EXPECT_FALSE(s.component_forces);
  EXPECT_EQ(s.output_file, "a.csv");
  EXPECT_DOUBLE_EQ(s.simulation.output_interval, 0.2);
  EXPECT_TRUE(load_scenario_from_string(scenario("output: {component_forces: true}\n"), kName).component_forces);
}

TEST(OutputSection, Errors) {
  expect_bad("output:\n  component_forces: yes\n", "component_forces",
             "output.component_forces = yes: expected true or false");
  expect_bad("output:\n  component_force: true\n", "component_force",
             "unknown key 'component_force' in output (did you mean 'component_forces'?)");
  expect_bad("output:\n  rate_hz: 0\n", "rate_hz", "output.rate_hz = 0: must be finite and > 0");
}

TEST(OutputSection, PropulsionUnitsCannotTakeTheNamesOfTheOtherComponents) {
  for (const std::string reserved : {"aero", "gravity"}) {
    std::string text = scenario("");
    const std::string aero = "  aerodynamics: {model: constant, C_D: 0.05}\n";
    text.replace(text.find(aero), aero.size(),
                 aero + "  propulsion:\n    - {name: " + reserved +
                     ", model: simple, S_prop_m2: 0.2, C_prop: 1, k_motor_mps: 80}\n");
    std::string message = "(no ConfigError)";
    try {
      (void)load_scenario_from_string(text, kName);
    } catch (const ConfigError& e) {
      message = e.what();
    }
    EXPECT_EQ(message, kName + ":" + std::to_string(line_of(text, "- {name: ")) +
                           ": vehicle.propulsion[0].name = " + reserved +
                           ": is reserved: the logs name the aerodynamics 'aero' and the weight 'gravity' "
                           "(Fx_aero_N, Fx_gravity_N)");
  }
}

}  // namespace
}  // namespace uavdyn
