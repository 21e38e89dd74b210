// More states than the state vector's fixed storage (kMaxStates) is a ConfigError when the model
// is built, whatever adds them (issue 13, class 1: many gusts or motors with rotor dynamics wrote
// past the end of the inline storage). At the limit the model still builds and flies.
#include <gtest/gtest.h>

#include <string>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_text.hpp"

namespace uavdyn {
namespace {

std::string scenario_with(int gusts, int rotors) {
  std::string text = R"(vehicle:
  name: test plane
  mass_kg: 2.0
  inertia_kgm2: {Ixx: 0.1, Iyy: 0.2, Izz: 0.25}
  reference: {area_m2: 0.5, span_m: 2.0, chord_m: 0.25}
  aerodynamics: {model: constant, C_D: 0.05}
)";
  if (rotors > 0) {
    text += "  propulsion:\n";
    for (int i = 0; i < rotors; ++i) {
      text += "    - {name: m" + std::to_string(i) +
              ", model: motor_propeller, position_m: [0, 0, 0], thrust_axis: [1, 0, 0], spin: 1, "
              "diameter_m: 0.508, kv_rpm_per_volt: 145.0, resistance_ohm: 0.042, no_load_current_A: 1.5, cells: 12, "
              "cell_voltage_V: 3.7, C_T0: 0.09357, C_T1: -0.06044, C_T2: -0.1079, C_Q0: 0.00523, C_Q1: 0.00497, "
              "C_Q2: -0.01664, rotor_dynamics: true, rotor_inertia_kg_m2: 0.001}\n";
    }
  }
  text += R"(earth: {model: flat}
gravity: {model: constant, g_mps2: 9.81}
atmosphere: {model: constant, density_kgpm3: 1.2682}
initial:
  position: {north_m: 0, east_m: 0, down_m: -100}
  velocity: {airspeed_mps: 25, alpha_deg: 2}
simulation: {duration_s: 1, integrator: rk4, step_s: 0.01}
)";
  if (gusts > 0) {
    text += "gust:\n";
    for (int i = 0; i < gusts; ++i) {
      text += "  - {start_time_s: " + std::to_string(i) + ", length_m: 10, amplitude_mps: [0, 0, 1]}\n";
    }
  }
  return text;
}

std::string build_error(const std::string& text) {
  try {
    const Scenario s = load_scenario_from_string(text, "limit.yaml");
    (void)build_model(s);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(StateLimit, GustsUpToTheLimitBuildOneMoreIsAnError) {
  const int room = kMaxStates - 13;  // 13 rigid-body states, one state per gust
  const Scenario at_limit = load_scenario_from_string(scenario_with(room, 0), "limit.yaml");
  const Model model = build_model(at_limit);
  EXPECT_EQ(model.state_count(), kMaxStates);
  StateVector xdot(model.state_count());
  model.calc_derivative(0.0, model.make_state(at_limit.initial), Controls{}, StepInputs{}, xdot);
  EXPECT_TRUE(xdot.allFinite());

  const std::string msg = build_error(scenario_with(room + 1, 0));
  EXPECT_NE(msg.find("the model has 49 states, more than the limit of 48"), std::string::npos) << msg;
  EXPECT_NE(msg.find("36 discrete-gust"), std::string::npos) << msg;
  EXPECT_NE(build_error(scenario_with(1000, 0)).find("more than the limit of 48"), std::string::npos);
}

TEST(StateLimit, MotorsWithRotorDynamicsPastTheLimitAreAnError) {
  const std::string msg = build_error(scenario_with(0, 40));
  EXPECT_NE(msg.find("the model has 53 states, more than the limit of 48"), std::string::npos) << msg;
  EXPECT_NE(msg.find("40 component"), std::string::npos) << msg;
}

}  // namespace
}  // namespace uavdyn
