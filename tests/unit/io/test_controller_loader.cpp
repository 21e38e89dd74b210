// The scenario's `controller` section (src/io/controller_loader.cpp): a DAVE-ML control law in the
// loop. What it reads, and its messages "file:line: key: rule" for bad files, names and values.
// The law is the NESC F-16's F16_control.dml (examples/nesc/vehicles/F16_S119).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "config_error.hpp"
#include "uavdyn/assembly/scenario_flight.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_text.hpp"

namespace uavdyn {
namespace {

// The scenario text is named as if it were a file of examples/nesc/, so that its vehicle and the
// law's file resolve against that folder.
const std::string kName = std::string(UAVDYN_SOURCE_DIR) + "/examples/nesc/s.yaml";

const std::string kBase = R"(vehicle: vehicles/f16.yaml
earth: {model: wgs84, rotating: true}
gravity: {model: j2}
atmosphere: {model: us1976}
initial:
  position: {lat_deg: 36.01916667, lon_deg: -75.67444444, h_m: 3051.9624}
  velocity: {ned_mps: [121.92, 121.92, 0]}
  euler_deg: {roll: 0, pitch: 2.64, yaw: 45}
  body_rates_dps: {p: 0, q: 0, r: 0, relative_to: ned}
simulation: {duration_s: 1, integrator: rk4, step_s: 0.01}
)";  // 10 lines: the controller section starts at line 11

// Every input the law needs, set (line 15 onwards is `extra`).
const std::string kLaw = R"(controller:
  model: daveml
  file: vehicles/F16_S119/F16_control.dml
  set: {stabilityAugmentationOn_disc: 1, autopilotOn_disc: 1, equivalentAirspeedCommand: 287.8, altitudeMslCommand: 10013, lateralDeviationError: 0, trueBaseCourseCommand: 45, pilotControl_throttle: 0, pilotControl_long: 0, pilotControl_lat: 0, pilotControl_yaw: 0}
)";

std::string message_of(const std::string& text) {
  return test::config_error_of([&] { (void)load_scenario_from_string(text, kName); });
}

std::string with_law(const std::string& extra) { return kBase + kLaw + extra; }

/// kLaw with its `key: value` line replaced.
std::string law_with(const std::string& from, const std::string& to) {
  std::string law = kLaw;
  law.replace(law.find(from), from.size(), to);
  return kBase + law;
}

TEST(ControllerLoader, ReadsTheLawItsStepsItsLineAndItsTrim) {
  const Scenario s = load_scenario_from_string(with_law(R"(  period_s: 0.02
  commands:
    - {t_s: 5, input: altitudeMslCommand, value: 10113}
    - {t_s: 6, input: keasCmd, change: -5}
  cross_track:
    input: latOffset
    course_deg: 45
    offsets: [{t_s: 20, right_m: 609.6}, {t_s: 30, right_m: 0}]
  trim:
    inputs: [trimmedPilotControl_throttle, longStkTrim]
    first_set: {autopilotOn_disc: 0}
    from_trim: {equivalentAirspeedCommand: equivalentAirspeed}
)"),
                                               kName);
  ASSERT_TRUE(s.controller);
  const ScenarioController& c = *s.controller;
  ASSERT_TRUE(c.law.model);
  EXPECT_EQ(c.law.period_s, 0.02);
  EXPECT_EQ(c.law.set.size(), 10u);
  ASSERT_EQ(c.law.commands.size(), 2u);
  EXPECT_EQ(c.law.commands[0].t_s, 5.0);
  EXPECT_EQ(c.law.commands[0].variable, "altitudeMslCommand");
  EXPECT_EQ(c.law.commands[0].value, 10113.0);
  EXPECT_FALSE(c.law.commands[0].change);
  EXPECT_EQ(c.law.commands[1].variable, "keasCmd");  // a varID is as good as a name
  EXPECT_TRUE(c.law.commands[1].change);
  EXPECT_EQ(c.law.commands[1].value, -5.0);
  EXPECT_EQ(c.law.track_input, "latOffset");
  EXPECT_DOUBLE_EQ(c.law.track_course, M_PI / 4);
  ASSERT_EQ(c.law.track_offsets.size(), 2u);
  EXPECT_EQ(c.law.track_offsets[0], (std::pair<double, double>(20.0, 609.6)));
  ASSERT_TRUE(c.trim);
  EXPECT_EQ(c.trim->input_a, "trimmedPilotControl_throttle");
  EXPECT_EQ(c.trim->input_b, "longStkTrim");
  ASSERT_EQ(c.trim->first_set.size(), 1u);
  EXPECT_EQ(c.trim->first_set[0], (std::pair<std::string, double>("autopilotOn_disc", 0.0)));
  ASSERT_EQ(c.trim->from_trim.size(), 1u);
  EXPECT_EQ(c.trim->from_trim[0].second, "equivalentAirspeed");
  // The law's file is an input of the scenario (an output may not overwrite it).
  EXPECT_EQ(s.input_files.back(), std::string(UAVDYN_SOURCE_DIR) + "/examples/nesc/vehicles/F16_S119/F16_control.dml");
}

TEST(ControllerLoader, TheFileIsCheckedWhereItIsNamed) {
  EXPECT_EQ(message_of(law_with("model: daveml", "model: simulink")),
            kName + ":12: controller.model = simulink: must be one of daveml");
  EXPECT_EQ(message_of(law_with("  file: vehicles/F16_S119/F16_control.dml\n", "")),
            kName + ":11: missing required key 'controller.file'");
  const std::string missing = message_of(law_with("F16_control.dml", "F16_nothing.dml"));
  EXPECT_EQ(missing.rfind(kName + ":13: controller.file = vehicles/F16_S119/F16_nothing.dml: ", 0), 0u) << missing;
  EXPECT_NE(missing.find("file not found"), std::string::npos) << missing;
  const std::string folder = message_of(law_with("F16_S119/F16_control.dml", "F16_S119"));
  EXPECT_NE(folder.find("not a regular file"), std::string::npos) << folder;
  const std::string yaml = message_of(law_with("F16_S119/F16_control.dml", "f16.yaml"));  // not XML
  EXPECT_EQ(yaml.rfind(kName + ":13: controller.file = vehicles/f16.yaml: ", 0), 0u) << yaml;
  EXPECT_EQ(message_of(law_with("F16_S119/F16_control.dml", "")).rfind(kName + ":13: controller.file", 0), 0u);
}

TEST(ControllerLoader, EachNameOfTheLawIsCheckedAtItsLine) {
  const std::string typo = message_of(law_with("autopilotOn_disc: 1", "autopilotOn_dsc: 1"));
  EXPECT_EQ(typo.rfind(kName + ":14: controller.set 'autopilotOn_dsc': the model ", 0), 0u) << typo;
  EXPECT_NE(typo.find("did you mean 'autopilotOn_disc'"), std::string::npos) << typo;
  const std::string computed = message_of(law_with("pilotControl_yaw: 0", "pilotControl_yaw: 0, el: 1"));
  EXPECT_NE(computed.find("controller.set 'el': the model computes this variable"), std::string::npos) << computed;
  const std::string fed = message_of(law_with("pilotControl_yaw: 0", "pilotControl_yaw: 0, altitudeMsl: 1"));
  EXPECT_NE(fed.find("controller.set 'altitudeMsl': fed back from the flight condition"), std::string::npos) << fed;
  EXPECT_EQ(message_of(law_with("pilotControl_yaw: 0", "pilotControl_yaw: .nan")).rfind(kName + ":14: ", 0), 0u);
  EXPECT_EQ(message_of(law_with("pilotControl_yaw: 0", "pilotControl_yaw: abc")).rfind(kName + ":14: ", 0), 0u);
  EXPECT_EQ(message_of(law_with("pilotControl_yaw: 0}", "pilotControl_yaw: 0}\n  period_s: -1")),
            kName + ":15: controller.period_s = -1: must be >= 0 (0: sampled at every step)");
  // An input left without a value (pedal has no default in the file).
  const std::string unset = message_of(law_with(", pilotControl_yaw: 0", ""));
  EXPECT_EQ(unset.rfind(kName + ":11: controller: the model ", 0), 0u) << unset;
  EXPECT_NE(unset.find("input 'pedal' (pilotControl_yaw"), std::string::npos) << unset;
  EXPECT_EQ(
      message_of(kBase + "controller:\n  model: daveml\n  file: vehicles/F16_S119/F16_control.dml\n  set: [1, 2]\n"),
      kName + ":14: controller.set: expected a mapping of model inputs to values, got a list of 2 items");
}

TEST(ControllerLoader, CommandsCrossTrackAndTrimAreCheckedAtTheirLines) {
  const auto cmd = [](const std::string& item) { return message_of(with_law("  commands:\n    - " + item + "\n")); };
  EXPECT_EQ(cmd("{t_s: 5, input: altitudeMslCommand, value: 1, change: 2}"),
            kName +
                ":16: controller.commands[0]: give exactly one of value (the input's new value) and change (added "
                "to its value at t = 0)");
  EXPECT_EQ(cmd("{t_s: 5, input: altitudeMslCommand}"),
            kName +
                ":16: controller.commands[0]: give exactly one of value (the input's new value) and change (added "
                "to its value at t = 0)");
  EXPECT_EQ(cmd("{t_s: -1, input: altitudeMslCommand, value: 1}"),
            kName + ":16: controller.commands[0].t_s = -1: must be >= 0");
  EXPECT_EQ(cmd("{t_s: .nan, input: altitudeMslCommand, value: 1}").rfind(kName + ":16: controller.commands[0].t_s", 0),
            0u);
  const std::string bad_input = cmd("{t_s: 1, input: altitude, value: 1}");
  EXPECT_EQ(bad_input.rfind(kName + ":16: controller.commands[0].input 'altitude': the model ", 0), 0u) << bad_input;
  EXPECT_EQ(message_of(with_law("  cross_track: {input: latOffset, course_deg: .inf}\n")).rfind(kName + ":15: ", 0),
            0u);
  EXPECT_EQ(message_of(with_law("  cross_track: {input: latOffset, course_deg: 45, offsets: [{t_s: 5, right_m: 1}, "
                                "{t_s: 4, right_m: 2}]}\n")),
            kName +
                ":15: controller.cross_track.offsets[1].t_s = 4: must be >= 0 and not before the previous offset's "
                "5 s");
  const std::string track = message_of(with_law("  cross_track: {input: phi, course_deg: 45}\n"));
  EXPECT_NE(track.find("controller.cross_track.input 'phi': fed back"), std::string::npos) << track;
  const auto trim = [](const std::string& body) { return message_of(with_law("  trim:\n" + body)); };
  EXPECT_EQ(trim("    inputs: [throttleTrim]\n"),
            kName + ":16: controller.trim.inputs: 1 inputs: the trim solves exactly two inputs with the pitch angle");
  EXPECT_EQ(trim("    inputs: [throttleTrim, trimmedPilotControl_throttle]\n"),
            kName +
                ":15: controller.trim.inputs: 'throttleTrim' and 'trimmedPilotControl_throttle' are the same "
                "input; the trim solves two");
  const std::string from = trim("    inputs: [throttleTrim, longStkTrim]\n    from_trim: {keasCmd: Vequivv}\n");
  EXPECT_EQ(from.rfind(kName + ":17: controller.trim.from_trim.keasCmd 'Vequivv': the model ", 0), 0u) << from;
  const std::string first = trim("    inputs: [throttleTrim, longStkTrim]\n    first_set: {sasOnn: 0}\n");
  EXPECT_EQ(first.rfind(kName + ":17: controller.trim.first_set 'sasOnn'", 0), 0u) << first;
  EXPECT_EQ(message_of(with_law("  schedule: 1\n")).rfind(kName + ":15: unknown key 'schedule' in controller", 0), 0u);
}

TEST(ControllerLoader, ItIsNotFlownWithTheSectionsThatAlsoSetTheControls) {
  EXPECT_EQ(message_of(with_law("controls: {throttle: 0.5}\n")),
            kName +
                ":15: controls: not flown with a controller section, whose law sets the controls of every step "
                "(set the law's inputs under controller.set or controller.commands)");
  const std::string dp45 =
      message_of(kBase.substr(0, kBase.find("simulation:")) + "simulation: {duration_s: 1, integrator: dp45}\n" + kLaw);
  EXPECT_EQ(dp45, kName +
                      ":11: controller: needs simulation.integrator rk4 (the law is sampled at the start of each "
                      "step)");
  // initial.trim (its 2 lines for the initial section's 5): the controller section is at line 8.
  std::string trimmed = kBase;
  const std::size_t from = trimmed.find("initial:"), to = trimmed.find("simulation:");
  trimmed.replace(from, to - from, "initial:\n  trim: {airspeed_mps: 170, h_m: 3000, yaw_deg: 45}\n");
  EXPECT_EQ(message_of(trimmed + kLaw + "  trim: {inputs: [throttleTrim, longStkTrim]}\n"),
            kName + ":8: controller.trim: the scenario starts from initial.trim already; give one of the two trims");
}

TEST(ControllerLoader, AChangeNeedsAValueAtTheStart) {
  // pedal (pilotControl_yaw) has no default: a change of it without a set value is refused.
  const std::string text = law_with(", pilotControl_yaw: 0", "") +
                           "  commands:\n    - {t_s: 0, input: pilotControl_yaw, value: 0}\n"
                           "    - {t_s: 1, input: pilotControl_yaw, change: 1}\n";
  const std::string m = message_of(text);
  EXPECT_NE(m.find("a change of 'pilotControl_yaw' needs its value at t = 0"), std::string::npos) << m;
}

TEST(ControllerLoader, ALawTrimThatCannotConvergeIsAnErrorBeforeAnyStep) {
  // 1 m/s: no pitch and stick hold the F-16 up.
  std::string text = with_law("  trim: {inputs: [throttleTrim, longStkTrim]}\n");
  text.replace(text.find("[121.92, 121.92, 0]"), 19, "[0.7, 0.7, 0]");
  const Scenario s = load_scenario_from_string(text, kName);
  const std::string m = test::config_error_of([&] { const ScenarioFlight flight(s); });
  EXPECT_EQ(m.rfind(kName + ":15: controller.trim: the law's trim did not converge: ", 0), 0u) << m;
}

}  // namespace
}  // namespace uavdyn
