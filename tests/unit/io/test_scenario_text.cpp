// Tests of uavdyn/io/scenario_text.hpp: a scenario read from text is the scenario read from the
// file with that text (the NESC examples, compared field by field and through the initial state
// vector), and the messages name the text's name and its lines.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_text.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/forces/constant_aero.hpp"

namespace uavdyn {
namespace {

namespace fs = std::filesystem;

const fs::path kNescDir = fs::path(UAVDYN_SOURCE_DIR) / "examples" / "nesc";

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_of(const std::string& text, const std::string& name) {
  try {
    load_scenario_from_string(text, name);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

/// A small valid scenario with an inline vehicle (the same as tests/unit/io/test_scenario.cpp's).
const std::string kGood = R"(vehicle:
  name: test ball
  mass_kg: 2.0
  inertia_kgm2: {Ixx: 0.1, Iyy: 0.2, Izz: 0.25}
  reference: {area_m2: 0.5, span_m: 2.0, chord_m: 0.25}
  aerodynamics: {model: constant, C_D: 0.05}
earth:
  model: flat
gravity:
  model: constant
atmosphere:
  model: constant
initial:
  position: {north_m: 10, east_m: 20, down_m: -100}
  velocity: {airspeed_mps: 25, alpha_deg: 2}
simulation:
  duration_s: 10
)";

TEST(ScenarioFromText, EachNescExampleEqualsTheFileItCameFrom) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kNescDir)) {
    const std::string n = entry.path().filename().string();
    // Cases 1 to 10 (constant aerodynamics); the F-16 cases are tests/reference/test_nesc_f16.cpp's.
    if (entry.path().extension() == ".yaml" && (n.rfind("atmos_0", 0) == 0 || n.rfind("atmos_10_", 0) == 0)) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 10u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const Scenario a = load_scenario(f.string());
    // The same name: the vehicle file (vehicles/sphere.yaml) is found next to it.
    const Scenario b = load_scenario_from_string(read_text(f), f.string());
    EXPECT_EQ(b.file, a.file);
    EXPECT_EQ(b.vehicle.name, a.vehicle.name);
    EXPECT_EQ(b.vehicle.file, a.vehicle.file);
    EXPECT_EQ(b.vehicle.mass.mass, a.vehicle.mass.mass);
    EXPECT_EQ(b.vehicle.mass.I_Bo_B, a.vehicle.mass.I_Bo_B);
    EXPECT_EQ(b.vehicle.aero.params<ConstantAeroParams>().C_D, a.vehicle.aero.params<ConstantAeroParams>().C_D);
    EXPECT_EQ(b.earth.origin.lat, a.earth.origin.lat);
    EXPECT_EQ(b.earth.origin.h, a.earth.origin.h);
    EXPECT_EQ(b.gravity.index(), a.gravity.index());
    EXPECT_EQ(b.simulation.duration, a.simulation.duration);
    EXPECT_EQ(b.simulation.integrator, a.simulation.integrator);
    EXPECT_EQ(b.simulation.output_interval, a.simulation.output_interval);
    EXPECT_EQ(b.simulation.stop_at_ground, a.simulation.stop_at_ground);
    EXPECT_EQ(b.output_file, a.output_file);
    // The whole initial condition and Earth, through the state vector they give.
    const Model ma = build_model(a);
    const Model mb = build_model(b);
    EXPECT_EQ(mb.make_state(b.initial), ma.make_state(a.initial));
  }
}

TEST(ScenarioFromText, AVehicleFileIsRelativeToTheFolderOfTheName) {
  const std::string text = read_text(kNescDir / "atmos_01_dropped_sphere.yaml");
  // atmos_01 has an inline vehicle; atmos_07 names vehicles/sphere.yaml.
  const std::string with_file = read_text(kNescDir / "atmos_07_dropped_sphere_steady_wind.yaml");
  const Scenario s = load_scenario_from_string(with_file, (kNescDir / "in_memory.yaml").string());
  EXPECT_EQ(s.vehicle.file, (kNescDir / "vehicles" / "sphere.yaml").lexically_normal().string());
  EXPECT_EQ(s.file, (kNescDir / "in_memory.yaml").string());
  EXPECT_EQ(s.vehicle.name, "NESC sphere");
  const std::string message = error_of(with_file, "<dict>");
  EXPECT_EQ(message.rfind("<dict>:", 0), 0u) << message;
  EXPECT_NE(message.find("vehicle = vehicles/sphere.yaml: vehicle file vehicles/sphere.yaml not found"),
            std::string::npos)
      << message;
  EXPECT_NO_THROW(load_scenario_from_string(text, "<dict>"));
}

TEST(ScenarioFromText, MessagesNameTheTextAndItsLines) {
  EXPECT_NO_THROW(load_scenario_from_string(kGood, "<dict>"));
  std::string bad = kGood;
  bad.replace(bad.find("  duration_s: 10"), 16, "  duraton_s: 10");
  EXPECT_EQ(error_of(bad, "<dict>"),
            "<dict>:17: unknown key 'duraton_s' in simulation (did you mean 'duration_s'?)");
  std::string negative = kGood;
  negative.replace(negative.find("mass_kg: 2.0"), 12, "mass_kg: -1");
  EXPECT_EQ(error_of(negative, "mission"), "mission:3: vehicle.mass_kg = -1: must be finite and > 0");
  EXPECT_EQ(error_of(kGood + "output: {rate_hz: .nan}\n", "t.yaml"),
            "t.yaml:18: output.rate_hz = .nan: must be finite (NaN and infinity are not allowed)");
}

TEST(ScenarioFromText, AcceptsTheSameTopLevelKeysAsTheFileLoader) {
  // The message for an unknown top-level key lists the allowed keys: the same list from both
  // loaders means that neither has a section the other lacks.
  const fs::path dir = fs::temp_directory_path() / ("uavdyn_test_scenario_text_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "unknown_key.yaml";
  const std::string text = kGood + "zzzz_not_a_section: 1\n";
  std::ofstream(file) << text;
  std::string from_file;
  try {
    load_scenario(file.string());
  } catch (const ConfigError& e) {
    from_file = e.what();
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  EXPECT_NE(from_file.find("allowed: vehicle, earth"), std::string::npos) << from_file;
  EXPECT_EQ(error_of(text, file.string()), from_file);
}

/// The outcome of a loader: the vehicle's name, or the error message.
template <class Load>
std::string outcome(Load&& load) {
  try {
    return "vehicle " + load().vehicle.name;
  } catch (const ConfigError& e) {
    return e.what();
  }
}

TEST(ScenarioFromText, ResolvesTheVehicleEntryLikeTheFileLoader) {
  // A vehicle given by a bare name ("aerosonde", a bundled airframe's name) and by a path that
  // does not exist: whatever the file loader does with them, the text loader must do the same.
  const fs::path dir = fs::temp_directory_path() / ("uavdyn_test_scenario_vehicle_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string rest = kGood.substr(kGood.find("earth:"));
  for (const std::string vehicle : {"aerosonde", "craft/missing.yaml", "../nesc_missing.yaml"}) {
    SCOPED_TRACE(vehicle);
    const fs::path file = dir / "s.yaml";
    const std::string text = "vehicle: " + vehicle + "\n" + rest;
    std::ofstream(file) << text;
    EXPECT_EQ(outcome([&] { return load_scenario_from_string(text, file.string()); }),
              outcome([&] { return load_scenario(file.string()); }));
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
}

TEST(ScenarioFromText, MalformedEmptyAndMultiDocumentText) {
  const std::string malformed = error_of("vehicle: [1, 2\nearth: {", "<text>");
  EXPECT_EQ(malformed.rfind("<text>:", 0), 0u) << malformed;
  EXPECT_NE(malformed.find("malformed YAML"), std::string::npos) << malformed;
  EXPECT_EQ(error_of("", "<text>"), "<text>:1: the file is empty: expected a mapping of keys");
  EXPECT_EQ(error_of(kGood + "---\n" + kGood, "<text>"),
            "<text>: holds 2 YAML documents (separated by ---): expected one");
  EXPECT_EQ(error_of("- 1\n- 2\n", "<text>"), "<text>:1: expected a mapping, got a list of 2 items");
}

}  // namespace
}  // namespace uavdyn
