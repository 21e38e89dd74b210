#pragma once
/// @file
/// Scenario and vehicle files (YAML): loading them into validated configuration structs (plain
/// data; uavdyn/assembly/build_model.hpp builds the Model from them). The schema, with every key,
/// its unit, default and rule, is in docs/scenario_format.md; examples/nesc/ holds the NESC
/// check-cases 1 to 16 in this format (11 to 16 with a DAVE-ML `controller`).
///
/// Units: SI, angles in degrees only in the files (converted to rad on load); every key whose unit
/// could be ambiguous carries it in its name (`h_m`, `duration_s`, `density_kgpm3`).
///
/// Errors: every problem with a file is a ConfigError whose message starts with the file and the
/// 1-based line of the offending key, then the key path, the value where there is one, and the
/// rule, e.g.
///   `examples/nesc/atmos_01.yaml:14: simulation.step_s = -1: must be finite and > 0`
///   `s.yaml:17: unknown key 'duraton_s' in simulation (did you mean 'duration_s'?)`
/// Unknown keys, NaN/inf values, strings where numbers belong and a wrong number of vector
/// components are all rejected; nothing is silently ignored.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "uavdyn/analysis/trim_spec.hpp"
#include "uavdyn/dynamics/control_system.hpp"
#include "uavdyn/dynamics/earth_model.hpp"
#include "uavdyn/dynamics/initial_condition.hpp"
#include "uavdyn/dynamics/mass_properties.hpp"
#include "uavdyn/env/atmosphere.hpp"
#include "uavdyn/env/discrete_gust.hpp"
#include "uavdyn/env/gravity.hpp"
#include "uavdyn/env/turbulence_model.hpp"
#include "uavdyn/env/wind.hpp"
// The parameters of the registered component kinds, for ComponentConfig::params<P>().
#include "uavdyn/io/component_config.hpp"
#include "uavdyn/loop/daveml_law_trim.hpp"
#include "uavdyn/loop/flight_loop_params.hpp"
#include "uavdyn/sim/control_timeline.hpp"
#include "uavdyn/sim/sim_settings.hpp"
#include "uavdyn/sitl/channel_map.hpp"
#include "uavdyn/vocabulary/reference_geometry.hpp"

namespace uavdyn {

/// A vehicle (an airframe): mass properties, reference geometry, aerodynamics, propulsion units
/// and the control system (mixer and actuators). The schema of the file is in
/// docs/scenario_format.md, "Vehicle file"; data/airframes/ holds the bundled airframes
/// (see uavdyn/io/airframe_path.hpp for the lookup by name).
struct VehicleConfig {
  std::string name;            ///< key `name`
  std::string source;          ///< where the numbers come from; key `source` (optional)
  MassProperties mass;         ///< keys `mass_kg`, `inertia_kgm2` (kg, kg m^2 about Bo in B)
  ReferenceGeometry reference; ///< key `reference` (m^2, m)
  /// Key `aerodynamics`: a ComponentConfig of section "aerodynamics" (model constant,
  /// beard_mclain or table: the kinds registered in src/io/component_kinds.cpp), e.g.
  /// `aero.params<BeardMcLainAeroParams>()`. Empty in a default-constructed VehicleConfig.
  ComponentConfig aero;
  /// Key `propulsion` (optional: none): one ComponentConfig of section "propulsion" per unit
  /// (model simple or motor_propeller), in file order; build_model adds them after the
  /// aerodynamics in this order.
  std::vector<ComponentConfig> propulsion;
  /// Key `controls` (optional: the conventional mixer, no limits or lag on the surfaces, the
  /// throttle limited to 0..1).
  ControlSystemParams controls;
  /// Key `landing_gear` (optional: empty, no ground contact): a ComponentConfig of section
  /// "landing_gear" (model spring_damper); build_model adds it after the propulsion units.
  ComponentConfig landing_gear;
  /// The file the vehicle was read from: the vehicle file, or the scenario file for an inline
  /// vehicle mapping.
  std::string file;
};

/// A control law from a DAVE-ML file flown in the loop (key `controller`; docs/scenario_format.md,
/// "A DAVE-ML controller"): the law's params (model, set values, command steps, cross-track
/// feed) and, optionally, the trim of its own trim inputs that starts the flight.
struct ScenarioController {
  DavemlControllerParams law;
  std::optional<DavemlLawTrimSpec> trim;  ///< key `controller.trim`
};

/// A scenario: the vehicle, its environment, its initial condition and the run settings. Every
/// member has been validated by load_scenario.
struct Scenario {
  std::string file;        ///< the scenario file, as passed to load_scenario
  VehicleConfig vehicle;   ///< key `vehicle`: a file relative to the scenario's folder, a bundled airframe's name, or inline
  EarthModel earth;        ///< key `earth` (origin in rad, rad, m)
  /// Key `gravity`: FlatGravityParams (constant, normal) for the flat Earth, GravitationParams
  /// (point_mass, j2) for the round Earths.
  std::variant<FlatGravityParams, GravitationParams> gravity;
  AtmosphereParams atmosphere;  ///< key `atmosphere`
  WindParams wind;              ///< key `wind` (optional: calm)
  std::optional<TurbulenceParams> turbulence;  ///< key `turbulence` (optional: none)
  double terrain_height = 0.0;  ///< key `turbulence.terrain_h_m`: ground for the turbulence's height (m)
  /// Key `gust` (optional: none): discrete 1-cosine gusts in body axes, in file order.
  std::vector<DiscreteGustParams> gusts;
  InitialCondition initial;     ///< key `initial` (SI, rad); unused with initial_trim
  /// Key `initial.trim`: start from this trim instead (see make_scenario_start,
  /// uavdyn/io/scenario_start.hpp).
  std::optional<TrimSpec> initial_trim;
  SimSettings simulation;       ///< keys `simulation` and `output.rate_hz`
  ControlTimelineParams controls;  ///< key `controls` (optional: all commands 0)
  /// Keys `autopilot`, `mission` and `sensors` (optional: open loop, no sensors).
  FlightLoopConfig loop;
  /// Key `controller` (optional): a DAVE-ML control law instead of the control timeline; not with
  /// the loop's sections, `controls` or `sitl`.
  std::optional<ScenarioController> controller;
  /// Key `output.file`, exactly as written in the file (not resolved against any folder); empty
  /// when not given.
  std::string output_file;
  /// Key `output.component_forces` (default false): log the force and moment of each component
  /// (LogOptions::component_forces).
  bool component_forces = false;
  /// The files this scenario was read from: the scenario file, the vehicle file and each control
  /// table, in the order read (an output may not be one of them; see OutputFile).
  std::vector<std::string> input_files;
  /// Key `sitl` (optional): the channel map of `uavdyn sitl` (ArduPilot's JSON SITL protocol).
  std::optional<SitlParams> sitl;
  /// The 1-based line of each top-level key of the scenario file and of each key one level below
  /// ("simulation", "simulation.step_s", "initial.trim", ...), for the messages of the checks made
  /// after loading (scenario_location). Empty for a scenario built in code.
  std::map<std::string, int, std::less<>> key_lines;
};

/// "<file>:<line>: " of `key` in the scenario's file (key_lines; a key that is not there falls
/// back to its parent, "simulation.step_s" to "simulation"), "<file>: " when neither is there, and
/// "" for a scenario without a file.
std::string scenario_location(const Scenario& scenario, std::string_view key);

/// Reads and validates a vehicle file (docs/scenario_format.md, "Vehicle file"). `path` may also
/// be the name of a bundled airframe ("aerosonde"): it is resolved with
/// resolve_airframe(path, "") (uavdyn/io/airframe_path.hpp), so an existing file wins.
/// Throws ConfigError "<path>:<line>: <key path>...: <rule>".
VehicleConfig load_vehicle(const std::string& path);

/// Reads and validates a scenario file and the vehicle file it names (docs/scenario_format.md).
/// Throws ConfigError "<path>:<line>: <key path>...: <rule>".
Scenario load_scenario(const std::string& path);

}  // namespace uavdyn
