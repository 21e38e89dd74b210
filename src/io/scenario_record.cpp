// The record of a scenario's resolved settings.
#include "uavdyn/io/scenario_record.hpp"

#include <limits>
#include <string>
#include <type_traits>

#include "uavdyn/analysis/records.hpp"
#include "uavdyn/autopilot/autopilot_params.hpp"
#include "uavdyn/daveml/model.hpp"

namespace uavdyn {

namespace {

std::vector<double> values(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

Record gravity_record(const std::variant<FlatGravityParams, GravitationParams>& gravity) {
  Record r;
  if (const auto* flat = std::get_if<FlatGravityParams>(&gravity)) {
    r.add("model", flat->kind == FlatGravityKind::constant ? "constant" : "normal");
    if (flat->kind == FlatGravityKind::constant) {
      r.add("g_mps2", flat->g);
    }
  } else {
    const auto& round = std::get<GravitationParams>(gravity);
    r.add("model", round.kind == GravitationKind::j2 ? "j2" : "point_mass");
    r.add("GM_m3ps2", round.GM);
    if (round.kind == GravitationKind::j2) {
      r.add("radius_m", round.radius);
      r.add("J2", round.J2);
    }
  }
  return r;
}

Record atmosphere_record(const AtmosphereParams& atmosphere) {
  Record r;
  if (const auto* us = std::get_if<Us1976Params>(&atmosphere)) {
    r.add("model", "us1976");
    r.add("temperature_offset_K", us->temperature_offset);
  } else {
    const auto& c = std::get<ConstantAtmosphereParams>(atmosphere);
    r.add("model", "constant");
    r.add("density_kgpm3", c.density);
    r.add("temperature_K", c.temperature);
    r.add("pressure_pa", c.pressure);
  }
  return r;
}

const char* shear_name(WindShearKind k) {
  switch (k) {
    case WindShearKind::none: return "none";
    case WindShearKind::linear: return "linear";
    case WindShearKind::power_law: return "power_law";
    case WindShearKind::logarithmic: return "logarithmic";
  }
  return "?";
}

Record initial_record(const Scenario& s) {
  Record r;
  if (s.initial_trim) {
    r.add("trim", to_record(*s.initial_trim));
    return r;
  }
  const InitialCondition& ic = s.initial;
  using IC = InitialCondition;
  if (ic.position_kind == IC::Position::geodetic) {
    r.add("position", "geodetic");
    r.add("lat_rad", ic.geodetic.lat).add("lon_rad", ic.geodetic.lon).add("h_m", ic.geodetic.h);
  } else {
    r.add("position", "ned");
    r.add("north_m", ic.p_NoBo_N.x()).add("east_m", ic.p_NoBo_N.y()).add("down_m", ic.p_NoBo_N.z());
  }
  switch (ic.velocity_kind) {
    case IC::Velocity::ned:
      r.add("velocity", "ned").add("v_NB_N_mps", values(ic.v_NB_N));
      break;
    case IC::Velocity::body:
      r.add("velocity", "body").add("v_B_mps", values(ic.v_B));
      break;
    case IC::Velocity::air:
      r.add("velocity", "air").add("airspeed_mps", ic.airspeed).add("alpha_rad", ic.alpha).add("beta_rad", ic.beta);
      break;
  }
  r.add("roll_rad", ic.euler.roll).add("pitch_rad", ic.euler.pitch).add("yaw_rad", ic.euler.yaw);
  r.add("body_rates_radps", values(ic.w_B));
  r.add("rates_relative_to", ic.rates_frame == IC::RatesFrame::inertial ? "inertial"
                             : ic.rates_frame == IC::RatesFrame::earth  ? "earth"
                                                                        : "ned");
  return r;
}

/// The loop's sections in brief: the autopilot's input, the mission's waypoints (or its command
/// schedule), whether sensors are modelled; null for a section not given.
Record loop_record(const FlightLoopConfig& loop) {
  Record r;
  if (loop.autopilot) {
    r.add("autopilot", Record().add("input", to_string(loop.autopilot->input)));
  } else {
    r.add("autopilot", RecordNull{});
  }
  if (loop.mission) {
    Record m;
    m.add("waypoints", static_cast<std::int64_t>(loop.mission->waypoints.size()));
    m.add("command_schedule", loop.mission->commands.has_value());
    m.add("airspeed_mps", loop.mission->airspeed);
    r.add("mission", std::move(m));
  } else {
    r.add("mission", RecordNull{});
  }
  r.add("sensors", loop.sensors.has_value());
  return r;
}

/// A DAVE-ML controller: its file and model, sample period, set inputs and command steps (in the
/// file's units, as written), the cross-track input and the trim's inputs; null without one.
RecordValue controller_record(const std::optional<ScenarioController>& controller) {
  if (!controller) {
    return RecordNull{};
  }
  const DavemlControllerParams& law = controller->law;
  Record r;
  r.add("file", law.model ? law.model->document.file : std::string());
  r.add("model", law.model ? law.model->document.model_name : std::string());
  r.add("period_s", law.period_s);
  Record set;
  for (const auto& [name, value] : law.set) {
    set.add(name, value);
  }
  r.add("set", std::move(set));
  std::vector<Record> commands;
  for (const DavemlCommandStep& c : law.commands) {
    commands.push_back(
        Record().add("t_s", c.t_s).add("variable", c.variable).add("value", c.value).add("change", c.change));
  }
  r.add("commands", std::move(commands));
  r.add("track_input", law.track_input.empty() ? RecordValue(RecordNull{}) : RecordValue(law.track_input));
  if (controller->trim) {
    r.add("trim",
          Record().add("inputs", std::vector<std::string>{controller->trim->input_a, controller->trim->input_b}));
  } else {
    r.add("trim", RecordNull{});
  }
  return r;
}

}  // namespace

Record to_record(const Scenario& s) {
  Record vehicle;
  vehicle.add("name", s.vehicle.name).add("file", s.vehicle.file).add("mass_kg", s.vehicle.mass.mass);
  Record earth;
  earth.add("model", s.earth.kind == EarthKind::flat ? "flat" : "ellipsoidal");
  earth.add("origin_lat_rad", s.earth.origin.lat).add("origin_lon_rad", s.earth.origin.lon);
  earth.add("origin_h_m", s.earth.origin.h).add("rotation_radps", s.earth.rotation_rate());
  Record wind;
  wind.add("steady_ned_mps", values(s.wind.steady_N)).add("shear", shear_name(s.wind.shear));
  const SimSettings& sim = s.simulation;
  Record simulation;
  simulation.add("duration_s", sim.duration)
      .add("integrator", sim.integrator == IntegratorKind::rk4 ? "rk4" : "dp45")
      .add("step_s", sim.step)
      .add("rtol", sim.rtol)
      .add("atol", sim.atol)
      .add("output_interval_s", sim.output_interval)
      .add("stop_at_ground", sim.stop_at_ground)
      .add("ground_h_m", sim.ground_height);
  // A Record holds signed 64-bit integers: a seed above 2^63 - 1 is given as its decimal digits.
  if (sim.seed <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    simulation.add("seed", static_cast<std::int64_t>(sim.seed));
  } else {
    simulation.add("seed", std::to_string(sim.seed));
  }
  Record output;
  output.add("file", s.output_file).add("component_forces", s.component_forces);

  Record r;
  r.add("file", s.file);
  r.add("vehicle", std::move(vehicle));
  r.add("earth", std::move(earth));
  r.add("gravity", gravity_record(s.gravity));
  r.add("atmosphere", atmosphere_record(s.atmosphere));
  r.add("wind", std::move(wind));
  r.add("turbulence", s.turbulence.has_value());
  r.add("gusts", static_cast<std::int64_t>(s.gusts.size()));
  r.add("initial", initial_record(s));
  r.add("simulation", std::move(simulation));
  r.add("loop", loop_record(s.loop));
  r.add("controller", controller_record(s.controller));
  r.add("output", std::move(output));
  return r;
}

}  // namespace uavdyn
