#pragma once
/// @file
/// The assembly layer: a Model from the plain data that io read (a Scenario, or a VehicleConfig
/// in a FlightSetup). It never names a component kind: each force component is built by its
/// ComponentConfig (uavdyn/io/component_config.hpp), whose kind is registered once in
/// src/io/component_kinds.cpp.

#include <memory>
#include <vector>

#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/io/flight_setup.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/vocabulary/state_block.hpp"

namespace uavdyn {

/// The Model of a scenario: a RigidBody from the mass properties; an Environment from the Earth,
/// gravity, atmosphere, wind, turbulence and gusts; the components, first the aerodynamics
/// (`vehicle.aero.build(vehicle.reference)`: ConstantAero, BeardMcLainAero or TableAero) and then
/// each propulsion unit (SimplePropeller or MotorPropeller), validated with its place in the list
/// ("vehicle.propulsion[1].k_motor_mps = ..."), in file order; and the ControlSystem of
/// `vehicle.controls`. Throws ConfigError (prefixed with the scenario's file when it has one) when
/// a hand-made Scenario does not validate. `extra_blocks` are laid out after the components
/// (Model's class doc).
Model build_model(const Scenario& scenario, std::vector<std::unique_ptr<StateBlock>> extra_blocks = {});

/// build_model(make_setup_scenario(vehicle, setup)) (uavdyn/io/flight_setup.hpp).
Model build_model(const VehicleConfig& vehicle, const FlightSetup& setup);

}  // namespace uavdyn
