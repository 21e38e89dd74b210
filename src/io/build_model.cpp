// A Model from a Scenario: rigid body, environment, the aerodynamics and propulsion components,
// and the control system.

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "uavdyn/core/error.hpp"
#include "uavdyn/io/scenario.hpp"

namespace uavdyn {

namespace {

GravityModel make_gravity(const std::variant<FlatGravityParams, GravitationParams>& params) {
  if (const auto* flat = std::get_if<FlatGravityParams>(&params)) {
    return FlatGravityModel(*flat);
  }
  return GravitationModel(std::get<GravitationParams>(params));
}

std::unique_ptr<ForceComponent> make_aero(const AeroParams& aero, const ReferenceGeometry& geometry) {
  return std::visit(
      [&](const auto& p) -> std::unique_ptr<ForceComponent> {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, ConstantAeroParams>) {
          return std::make_unique<ConstantAero>(p, geometry);
        } else if constexpr (std::is_same_v<P, BeardMcLainAeroParams>) {
          return std::make_unique<BeardMcLainAero>(p, geometry);
        } else {
          return std::make_unique<TableAero>(p, geometry);
        }
      },
      aero);
}

/// Validates the unit with its place in the list ("vehicle.propulsion[1].diameter_m = ..."), then
/// builds it.
std::unique_ptr<ForceComponent> make_propulsion(const PropulsionParams& unit, std::size_t index) {
  return std::visit(
      [&](const auto& p) -> std::unique_ptr<ForceComponent> {
        p.validate("vehicle.propulsion[" + std::to_string(index) + "]");
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, SimplePropellerParams>) {
          return std::make_unique<SimplePropeller>(p);
        } else {
          return std::make_unique<MotorPropeller>(p);
        }
      },
      unit);
}

Model make_model(const Scenario& s, std::vector<std::unique_ptr<StateBlock>> extra_blocks) {
  Environment env;
  env.earth = s.earth;
  env.gravity = make_gravity(s.gravity);
  env.atmosphere = AtmosphereModel(s.atmosphere);
  env.wind = WindModel(s.wind);
  if (s.turbulence) {
    env.turbulence = TurbulenceModel(*s.turbulence);
    env.terrain_height = s.terrain_height;
  }
  for (std::size_t i = 0; i < s.gusts.size(); ++i) {
    s.gusts[i].validate("gust[" + std::to_string(i) + "]");
    env.gusts.emplace_back(s.gusts[i]);
  }
  std::vector<std::unique_ptr<ForceComponent>> components;
  components.push_back(make_aero(s.vehicle.aero, s.vehicle.reference));
  for (std::size_t i = 0; i < s.vehicle.propulsion.size(); ++i) {
    components.push_back(make_propulsion(s.vehicle.propulsion[i], i));
  }
  s.vehicle.controls.validate("vehicle.controls");
  return Model(RigidBody(s.vehicle.mass), env, std::move(components), ControlSystem(s.vehicle.controls),
               std::move(extra_blocks));
}

}  // namespace

Model build_model(const Scenario& scenario, std::vector<std::unique_ptr<StateBlock>> extra_blocks) {
  try {
    return make_model(scenario, std::move(extra_blocks));
  } catch (const ConfigError& e) {
    if (scenario.file.empty()) {
      throw;
    }
    throw ConfigError(scenario.file + ": " + e.what());
  }
}

}  // namespace uavdyn
