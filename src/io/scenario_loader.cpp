// Scenarios: the top level and the default NED origin, for files and texts alike (the vehicle
// entry is read by vehicle_loader.cpp).

#include "io/internal/controller_section.hpp"
#include "io/internal/loop_section.hpp"
#include "io/internal/sections.hpp"
#include "io/internal/turbulence_section.hpp"

namespace uavdyn {

namespace io_detail {

Scenario read_scenario(const Value& root, const std::string& name, const VehicleConfig* vehicle) {
  // monte_carlo: the ensemble's section, read by io/scenario_template.hpp (a single run flies the
  // nominal scenario).
  const MapReader r(root, {"vehicle", "earth", "gravity", "atmosphere", "wind", "turbulence", "gust", "initial",
                           "controls", "simulation", "output", "autopilot", "mission", "sensors", "monte_carlo",
                           "sitl", "controller"});
  Scenario s;
  s.file = name;
  s.vehicle = vehicle != nullptr ? *vehicle : read_scenario_vehicle(r.require("vehicle"), name);
  s.input_files = {name};
  for (const auto& kv : root.node()) {
    const std::string key = kv.first.Scalar();
    s.key_lines[key] = kv.first.Mark().line + 1;
    if (kv.second.IsMap()) {
      for (const auto& sub : kv.second) {
        s.key_lines[key + "." + sub.first.Scalar()] = sub.first.Mark().line + 1;
      }
    }
  }
  if (s.vehicle.file != name) {
    s.input_files.push_back(s.vehicle.file);
  }
  EarthSection earth = read_earth(r.require("earth"));
  s.gravity = read_gravity(r.require("gravity"), earth);
  s.atmosphere = read_atmosphere(r.require("atmosphere"));
  if (const auto wind = r.find("wind")) {
    s.wind = read_wind(*wind);
  }
  if (const auto turbulence = r.find("turbulence")) {
    const TurbulenceSection t = read_turbulence(*turbulence, s.vehicle.reference.span);
    s.turbulence = t.params;
    s.terrain_height = t.terrain_height;
  }
  if (const auto gust = r.find("gust")) {
    s.gusts = read_gusts(*gust);
  }
  s.initial = read_initial(r.require("initial"), s.initial_trim);
  if (const auto controls = r.find("controls")) {
    s.controls = read_controls(*controls, name, s.input_files, s.vehicle);  // tables: relative to the scenario's folder
  }
  // Default NED origin: the initial geodetic position (latitude, longitude and height), else 0, 0, 0.
  if (!earth.origin_given && s.initial.position_kind == InitialCondition::Position::geodetic) {
    earth.earth.origin = s.initial.geodetic;
  }
  s.earth = earth.earth;
  const OutputSection output = read_output(r.find("output"));
  const Value simulation = r.require("simulation");
  s.simulation = read_simulation(simulation, output.rate_hz);
  if (s.turbulence && s.simulation.integrator != IntegratorKind::rk4) {
    const YAML::Node integrator = simulation.node()["integrator"];
    throw_config_error(name, integrator.Mark().is_null() ? simulation.line() : integrator.Mark().line + 1,
                       "simulation.integrator = dp45: turbulence needs the fixed-step rk4 integrator (the "
                       "noise's intensity is set by the step)");
  }
  s.output_file = output.file;
  s.component_forces = output.component_forces;
  read_loop(r, s);
  if (const auto sitl = r.find("sitl")) {
    s.sitl = read_sitl(*sitl);
  }
  read_controller(r, s);
  return s;
}

}  // namespace io_detail

std::string scenario_location(const Scenario& scenario, std::string_view key) {
  if (scenario.file.empty()) {
    return "";
  }
  while (!key.empty()) {
    if (const auto it = scenario.key_lines.find(key); it != scenario.key_lines.end() && it->second > 0) {
      return fmt::format("{}:{}: ", scenario.file, it->second);
    }
    const std::size_t dot = key.rfind('.');
    key = dot == std::string_view::npos ? std::string_view() : key.substr(0, dot);
  }
  return scenario.file + ": ";
}

Scenario load_scenario(const std::string& path) {
  return io_detail::read_scenario(io_detail::make_root_value(io_detail::load_yaml_file(path), path), path);
}

}  // namespace uavdyn
