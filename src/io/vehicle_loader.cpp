// Vehicle (airframe) files and inline vehicle mappings: name, source, mass properties, reference
// geometry, and the sections read by aero_loader.cpp (aerodynamics), propulsion_loader.cpp
// (propulsion) and actuator_loader.cpp (controls).

#include <filesystem>
#include <system_error>
#include <tuple>

#include <utility>
#include <vector>

#include "io/internal/component_kinds.hpp"
#include "io/internal/daveml_mass.hpp"
#include "io/internal/sections.hpp"
#include "uavdyn/io/airframe_path.hpp"
#include "uavdyn/io/input_file.hpp"
#include "uavdyn/io/scenario_text.hpp"

namespace uavdyn {
namespace io_detail {

namespace fs = std::filesystem;

bool is_file(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

namespace {

MassProperties read_mass(const MapReader& vehicle) {
  const MapReader inertia(vehicle.require("inertia_kgm2"), {"Ixx", "Iyy", "Izz", "Ixy", "Iyz", "Ixz"});
  MassProperties mass;
  mass.mass = vehicle.number("mass_kg");
  mass.I_Bo_B =
      make_inertia(inertia.number("Ixx"), inertia.number("Iyy"), inertia.number("Izz"), inertia.number_or("Ixy", 0.0),
                   inertia.number_or("Iyz", 0.0), inertia.number_or("Ixz", 0.0));
  vehicle.validated([&](const std::string& prefix) { mass.validate(prefix); }, {{"inertia", "inertia_kgm2"}});
  return mass;
}

/// The inertia of a point mass m at d from the axes' origin: m (|d|^2 1 - d d^T) (kg m^2).
Mat3 point_inertia(double m, const Vec3& d) { return m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()); }

/// The mass section with `cg_m` and `ballast` (docs/scenario_format.md, "CG and ballast"): the
/// airframe's own mass and inertia (about its own CG, at cg_m from the file's reference point R)
/// plus the ballast's point masses (at their position_m from R), combined about the combined CG
/// by the parallel-axis theorem. Returns the combined mass properties and the combined CG from R
/// (m, in B).
std::pair<MassProperties, Vec3> read_mass_and_ballast(const MapReader& vehicle) {
  MassProperties own;
  Vec3 p_RC_B = Vec3::Zero();
  if (const auto file = vehicle.find("mass_daveml")) {
    for (std::string_view key : {"mass_kg", "inertia_kgm2", "cg_m"}) {
      vehicle.forbid(key, "not with mass_daveml (the DAVE-ML mass model gives the mass, the inertia and the CG)");
    }
    std::tie(own, p_RC_B) = read_daveml_mass(*file);
    try {
      own.validate("mass_daveml");
    } catch (const ConfigError& e) {
      file->fail(e.what());
    }
  } else {
    own = read_mass(vehicle);
    p_RC_B = vehicle.vec3_or("cg_m", Vec3::Zero(), "x, y, z in B from the reference point");
  }
  struct Point {
    double mass;
    Vec3 p_R_B;
  };
  std::vector<Point> points;
  if (const auto ballast = vehicle.find("ballast")) {
    for (const Value& item : ballast->items()) {
      const MapReader b(item, {"name", "mass_kg", "position_m"});
      if (const auto name = b.find("name")) {
        (void)name->string();
      }
      points.push_back({b.positive("mass_kg"), b.require("position_m").vec3("x, y, z in B from the reference point")});
    }
  }
  if (points.empty() && p_RC_B.isZero(0.0)) {
    return {own, Vec3::Zero()};  // the file's positions are from the CG, as without these keys
  }
  double total = own.mass;
  Vec3 moment = own.mass * p_RC_B;
  for (const Point& p : points) {
    total += p.mass;
    moment += p.mass * p.p_R_B;
  }
  const Vec3 p_RBo_B = moment / total;
  MassProperties combined;
  combined.mass = total;
  combined.I_Bo_B = own.I_Bo_B + point_inertia(own.mass, p_RC_B - p_RBo_B);
  for (const Point& p : points) {
    combined.I_Bo_B += point_inertia(p.mass, p.p_R_B - p_RBo_B);
  }
  vehicle.validated([&](const std::string& prefix) { combined.validate(prefix); }, {{"inertia", "inertia_kgm2"}});
  return {combined, p_RBo_B};
}

/// Moves every component's point (the aerodynamic reference point, the propellers' hubs) from
/// "from R" to "from the CG Bo": p_BoP = p_RP - p_RBo.
void shift_to_cg(std::vector<ComponentConfig*> components, const Vec3& p_RBo_B) {
  for (ComponentConfig* c : components) {
    if (c->holds<BeardMcLainAeroParams>()) {
      c->params<BeardMcLainAeroParams>().p_BoP_B -= p_RBo_B;
    } else if (c->holds<ConstantAeroParams>()) {
      c->params<ConstantAeroParams>().p_BoP_B -= p_RBo_B;
    } else if (c->holds<TableAeroParams>()) {
      c->params<TableAeroParams>().p_BoP_B -= p_RBo_B;
    } else if (c->holds<DavemlForcesParams>()) {
      c->params<DavemlForcesParams>().p_BoP_B -= p_RBo_B;
    } else if (c->holds<SimplePropellerParams>()) {
      c->params<SimplePropellerParams>().mount.p_BoP_B -= p_RBo_B;
    } else if (c->holds<MotorPropellerParams>()) {
      c->params<MotorPropellerParams>().mount.p_BoP_B -= p_RBo_B;
    } else if (c->holds<LandingGearParams>()) {
      for (ContactPointParams& point : c->params<LandingGearParams>().points) {
        point.p_BoC_B -= p_RBo_B;
      }
    } else {
      throw ConfigError(
          fmt::format("{} model '{}': its position cannot be moved to the CG (cg_m, ballast); this "
                      "kind needs a line in shift_to_cg (src/io/vehicle_loader.cpp)",
                      c->section(), c->model()));
    }
  }
}

ReferenceGeometry read_reference(const Value& value) {
  const MapReader r(value, {"area_m2", "span_m", "chord_m"});
  ReferenceGeometry g;
  g.area = r.number("area_m2");
  g.span = r.number("span_m");
  g.chord = r.number("chord_m");
  r.validated([&](const std::string& prefix) { g.validate(prefix); });
  return g;
}

}  // namespace

VehicleConfig read_vehicle(const Value& vehicle) {
  const MapReader r(vehicle, {"name", "source", "mass_kg", "inertia_kgm2", "cg_m", "ballast", "reference",
                              "aerodynamics", "propulsion", "controls", "landing_gear", "mass_daveml"});
  VehicleConfig v;
  v.file = vehicle.file();
  v.name = r.require("name").string();
  if (const auto source = r.find("source")) {
    v.source = source->string();
  }
  const auto [mass, p_RBo_B] = read_mass_and_ballast(r);
  v.mass = mass;
  v.reference = read_reference(r.require("reference"));
  v.aero = read_aerodynamics(r.require("aerodynamics"));
  if (const auto propulsion = r.find("propulsion")) {
    v.propulsion = read_propulsion(*propulsion);
  }
  if (const auto gear = r.find("landing_gear")) {
    v.landing_gear = read_landing_gear(*gear);
  }
  if (const auto controls = r.find("controls")) {
    v.controls = read_control_system(*controls);
  }
  if (!p_RBo_B.isZero(0.0)) {
    std::vector<ComponentConfig*> all{&v.aero};
    for (ComponentConfig& unit : v.propulsion) {
      all.push_back(&unit);
    }
    if (!v.landing_gear.empty()) {
      all.push_back(&v.landing_gear);
    }
    shift_to_cg(all, p_RBo_B);
  }
  return v;
}

VehicleConfig read_scenario_vehicle(const Value& entry, const std::string& scenario_name) {
  if (entry.is_map()) {
    return read_vehicle(entry);
  }
  if (!entry.is_scalar()) {
    entry.fail_plain(fmt::format("expected a vehicle file name or a vehicle mapping, got {}", entry.describe()));
  }
  std::string path;
  const std::string folder = fs::path(scenario_name).parent_path().string();
  try {
    path = resolve_airframe(entry.string(), folder);
  } catch (const ConfigError& e) {
    // An unknown bare name; but when a non-regular file has that name, say what it is.
    path = (fs::path(folder) / entry.string()).lexically_normal().string();
    if (describe_non_regular(path).empty()) {
      entry.fail(e.what());
    }
  }
  if (!is_file(path)) {
    const std::string kind = describe_non_regular(path);
    entry.fail(kind.empty() ? fmt::format("vehicle file {} not found", path)
                            : fmt::format("vehicle file {} is {}, not a regular file", path, kind));
  }
  return load_vehicle(path);
}

}  // namespace io_detail

VehicleConfig load_vehicle(const std::string& path) {
  // An existing file is read under the name given; anything else goes through the airframe rule.
  std::string file = path;
  if (!io_detail::is_file(path)) {
    try {
      const std::string resolved = resolve_airframe(path, "");
      if (io_detail::is_file(resolved)) {
        file = resolved;
      }
    } catch (const ConfigError& e) {
      if (describe_non_regular(path).empty()) {
        throw ConfigError(path + ": " + e.what());
      }  // else a FIFO, a folder ... of that name: load_yaml_file says what it is
    }
  }
  return io_detail::read_vehicle(io_detail::make_root_value(io_detail::load_yaml_file(file), file));
}

VehicleConfig load_vehicle_from_string(const std::string& text, const std::string& name) {
  return io_detail::read_vehicle(io_detail::make_root_value(io_detail::parse_yaml_text(text, name), name));
}

}  // namespace uavdyn
