// Tests of ComponentConfig (uavdyn/io/component_config.hpp): the typed access and its failure,
// value semantics (deep copies), building, and build_model's refusal of a config in the wrong
// place (uavdyn/assembly/build_model.hpp).

#include "uavdyn/io/component_config.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>

#include "uavdyn/assembly/build_model.hpp"
#include "config_error.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/forces/constant_aero.hpp"
#include "uavdyn/forces/propulsion.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_text.hpp"

namespace uavdyn {
namespace {

ComponentConfig constant_aero(double C_D) {
  ConstantAeroParams p;
  p.C_D = C_D;
  return ComponentConfig("aerodynamics", "constant", p, &make_component<ConstantAero, ConstantAeroParams>);
}

ComponentConfig simple_propeller(const std::string& name) {
  SimplePropellerParams p;
  p.name = name;
  return ComponentConfig("propulsion", "simple", p, &make_component<SimplePropeller, SimplePropellerParams>);
}

TEST(ComponentConfig, AccessAsTheWrongTypeFailsNamingTheKindAndBothTypes) {
  const ComponentConfig aero = constant_aero(0.2);
  EXPECT_EQ(aero.params<ConstantAeroParams>().C_D, 0.2);
  EXPECT_FALSE(aero.holds<SimplePropellerParams>());
  EXPECT_EQ(test::config_error_of([&] { (void)aero.params<SimplePropellerParams>(); }),
            "ComponentConfig: the aerodynamics model 'constant' holds uavdyn::ConstantAeroParams, not "
            "uavdyn::SimplePropellerParams");
  // A programming error: ConfigError is a std::logic_error (std::invalid_argument).
  EXPECT_THROW((void)aero.params<MotorPropellerParams>(), std::logic_error);
  ComponentConfig mutable_aero = aero;
  EXPECT_THROW((void)mutable_aero.params<SimplePropellerParams>(), ConfigError);
}

TEST(ComponentConfig, AnEmptyConfigHasNoModelAndRefusesEverything) {
  const ComponentConfig empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(empty.section(), "");
  EXPECT_EQ(empty.model(), "");
  EXPECT_EQ(empty.name(), "");
  EXPECT_FALSE(empty.holds<ConstantAeroParams>());
  EXPECT_EQ(test::config_error_of([&] { (void)empty.params<ConstantAeroParams>(); }),
            "ComponentConfig: empty (no model), asked for uavdyn::ConstantAeroParams");
  EXPECT_EQ(test::config_error_of([&] { (void)empty.build(ReferenceGeometry{}); }), "ComponentConfig: empty (no model)");
  EXPECT_EQ(test::config_error_of([&] { empty.validate("x"); }), "ComponentConfig: empty (no model)");
}

TEST(ComponentConfig, CopiesAreDeep) {
  ComponentConfig a = simple_propeller("left");
  ComponentConfig b = a;
  b.params<SimplePropellerParams>().name = "right";
  EXPECT_EQ(a.name(), "left");
  EXPECT_EQ(b.name(), "right");
  a = b;
  b.params<SimplePropellerParams>().k_motor = 1.0;
  EXPECT_EQ(a.name(), "right");
  EXPECT_EQ(a.params<SimplePropellerParams>().k_motor, SimplePropellerParams{}.k_motor);
  const ComponentConfig moved = std::move(b);
  EXPECT_EQ(moved.params<SimplePropellerParams>().k_motor, 1.0);
}

TEST(ComponentConfig, BuildsItsComponentAndValidatesWithThePrefixGiven) {
  const ComponentConfig prop = simple_propeller("nose");
  const auto component = prop.build(ReferenceGeometry{});
  ASSERT_NE(component, nullptr);
  EXPECT_EQ(component->name(), "nose");
  SimplePropellerParams bad;
  bad.k_motor = -1.0;
  const ComponentConfig bad_prop("propulsion", "simple", bad, &make_component<SimplePropeller, SimplePropellerParams>);
  EXPECT_EQ(test::config_error_of([&] { bad_prop.validate("vehicle.propulsion[3]"); }),
            "vehicle.propulsion[3].k_motor_mps = -1: must be finite and > 0");
}

TEST(BuildModel, RefusesAVehicleWithoutAerodynamicsOrAComponentInTheWrongSection) {
  const VehicleConfig good = load_vehicle_from_string(R"(name: test
mass_kg: 2.0
inertia_kgm2: {Ixx: 0.2, Iyy: 0.3, Izz: 0.45}
reference: {area_m2: 0.5, span_m: 2.0, chord_m: 0.25}
aerodynamics: {model: constant}
)",
                                                      "v.yaml");
  Scenario s;
  s.vehicle = good;
  EXPECT_EQ(build_model(s).state_count(), 13);
  s.vehicle.aero = ComponentConfig();
  EXPECT_EQ(test::config_error_of([&] { (void)build_model(s); }),
            "vehicle.aerodynamics: missing (the vehicle has no aerodynamic model)");
  s.vehicle.aero = simple_propeller("p");
  EXPECT_EQ(test::config_error_of([&] { (void)build_model(s); }),
            "vehicle.aerodynamics: the propulsion model 'simple' is not an aerodynamic model");
  s.vehicle = good;
  s.vehicle.propulsion.push_back(constant_aero(0.0));
  EXPECT_EQ(test::config_error_of([&] { (void)build_model(s); }),
            "vehicle.propulsion[0]: the aerodynamics model 'constant' is not a propulsion model");
  s.vehicle.propulsion = {ComponentConfig()};
  EXPECT_EQ(test::config_error_of([&] { (void)build_model(s); }),
            "vehicle.propulsion[0]: missing (the unit has no propulsion model)");
}

}  // namespace
}  // namespace uavdyn
