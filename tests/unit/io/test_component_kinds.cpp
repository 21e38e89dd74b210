// Tests of the registry of component kinds (uavdyn/io/component_kinds.hpp, the table of
// src/io/component_kinds.cpp): exactly the eight kinds under their sections, the loaders' `model:`
// choice made from it, and what each registered kind reads into (uavdyn/io/component_config.hpp).

#include "uavdyn/io/component_kinds.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "uavdyn/core/error.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_text.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/forces/propulsion.hpp"
#include "uavdyn/forces/table_aero.hpp"
#include "uavdyn/forces/constant_aero.hpp"
#include "uavdyn/forces/beard_mclain_aero.hpp"

namespace uavdyn {
namespace {

std::string message_of(const std::string& vehicle_text) {
  try {
    (void)load_vehicle_from_string(vehicle_text, "v.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

std::string joined(const std::vector<std::string_view>& keys) {
  std::string out;
  for (std::string_view k : keys) {
    out += out.empty() ? "" : ", ";
    out += k;
  }
  return out;
}

const std::string kBase = R"(name: test
mass_kg: 2.0
inertia_kgm2: {Ixx: 0.2, Iyy: 0.3, Izz: 0.45}
reference: {area_m2: 0.5, span_m: 2.0, chord_m: 0.25}
)";

// One vehicle with one component of every registered kind but the aerodynamics, which is one of
// three; each text below is read as it is written in docs/scenario_format.md.
const std::string kPropulsion = R"(propulsion:
  - name: front
    model: motor_propeller
    diameter_m: 0.5
    C_T0: 0.09
    C_T1: -0.1
    C_T2: -0.08
    C_Q0: 0.005
    C_Q1: 0.0005
    C_Q2: -0.01
    kv_rpm_per_volt: 145
    resistance_ohm: 0.042
    no_load_current_A: 1.5
    cells: 12
  - name: rear
    model: simple
    S_prop_m2: 0.2
    C_prop: 1.0
    k_motor_mps: 80
)";

TEST(ComponentKinds, TheRegistryListsExactlyTheEightKindsUnderTheirSections) {
  const std::vector<ComponentKindKey> kinds = component_kinds();
  const std::vector<std::pair<std::string, std::string>> expected = {{"aerodynamics", "constant"},
                                                                     {"aerodynamics", "beard_mclain"},
                                                                     {"aerodynamics", "table"},
                                                                     {"aerodynamics", "daveml"},
                                                                     {"propulsion", "simple"},
                                                                     {"propulsion", "motor_propeller"},
                                                                     {"propulsion", "daveml"},
                                                                     {"landing_gear", "spring_damper"}};
  ASSERT_EQ(kinds.size(), expected.size());
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    EXPECT_EQ(kinds[i].section, expected[i].first) << i;
    EXPECT_EQ(kinds[i].model, expected[i].second) << i;
  }
  EXPECT_EQ(component_models("aerodynamics"), (std::vector<std::string_view>{"constant", "beard_mclain", "table", "daveml"}));
  EXPECT_EQ(component_models("propulsion"), (std::vector<std::string_view>{"simple", "motor_propeller", "daveml"}));
  EXPECT_EQ(component_models("landing_gear"), (std::vector<std::string_view>{"spring_damper"}));
  EXPECT_TRUE(component_models("wings").empty());
}

TEST(ComponentKinds, AnUnknownModelKeyListsTheRegisteredOnes) {
  // The message is made from the table: the same list as component_models, in its order.
  const std::string aero = message_of(kBase + "aerodynamics:\n  model: vlm\n");
  EXPECT_EQ(aero, "v.yaml:6: aerodynamics.model = vlm: must be one of " + joined(component_models("aerodynamics")));
  EXPECT_EQ(aero, "v.yaml:6: aerodynamics.model = vlm: must be one of constant, beard_mclain, table, daveml");
  const std::string prop =
      message_of(kBase + "aerodynamics:\n  model: constant\npropulsion:\n  - name: p\n    model: turbofan\n");
  EXPECT_EQ(prop, "v.yaml:9: propulsion[0].model = turbofan: must be one of " + joined(component_models("propulsion")));
  EXPECT_EQ(prop, "v.yaml:9: propulsion[0].model = turbofan: must be one of simple, motor_propeller, daveml");
}

TEST(ComponentKinds, EachKindReadsIntoAConfigOfItsSectionModelAndParams) {
  const VehicleConfig c =
      load_vehicle_from_string(kBase + "aerodynamics:\n  model: constant\n  C_D: 0.1\n" + kPropulsion, "c.yaml");
  EXPECT_EQ(c.aero.section(), "aerodynamics");
  EXPECT_EQ(c.aero.model(), "constant");
  EXPECT_EQ(c.aero.name(), "");  // the aerodynamics has no name of its own in the file
  EXPECT_TRUE(c.aero.holds<ConstantAeroParams>());
  EXPECT_EQ(c.aero.params<ConstantAeroParams>().C_D, 0.1);
  ASSERT_EQ(c.propulsion.size(), 2u);
  EXPECT_EQ(c.propulsion[0].section(), "propulsion");
  EXPECT_EQ(c.propulsion[0].model(), "motor_propeller");
  EXPECT_EQ(c.propulsion[0].name(), "front");
  EXPECT_EQ(c.propulsion[0].params<MotorPropellerParams>().cells, 12);
  EXPECT_EQ(c.propulsion[1].section(), "propulsion");
  EXPECT_EQ(c.propulsion[1].model(), "simple");
  EXPECT_EQ(c.propulsion[1].name(), "rear");
  EXPECT_EQ(c.propulsion[1].params<SimplePropellerParams>().k_motor, 80.0);

  const VehicleConfig b =
      load_vehicle_from_string(kBase + "aerodynamics:\n  model: beard_mclain\n  C_L_alpha: 5\n", "b.yaml");
  EXPECT_EQ(b.aero.model(), "beard_mclain");
  EXPECT_EQ(b.aero.params<BeardMcLainAeroParams>().C_L_alpha, 5.0);
  EXPECT_TRUE(b.propulsion.empty());

  const VehicleConfig t = load_vehicle_from_string(
      kBase +
          "aerodynamics:\n  model: table\n  C_L:\n    - axes: [{variable: alpha, breakpoints_deg: [0, 10]}]\n"
          "      values: [0, 1]\n",
      "t.yaml");
  EXPECT_EQ(t.aero.model(), "table");
  EXPECT_EQ(t.aero.params<TableAeroParams>().C_L.size(), 1u);
}

}  // namespace
}  // namespace uavdyn
