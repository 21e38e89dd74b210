// The `propulsion:` list of a vehicle: one mapping per unit, and the readers of its models simple
// (Beard & McLain 2012, eq. 4.18) and motor_propeller (McLain's propeller addendum, mavsim),
// registered in src/io/component_kinds.cpp (docs/scenario_format.md, "propulsion").

#include <cmath>
#include <cstddef>
#include <string_view>
#include <vector>

#include "io/internal/component_kinds.hpp"
#include "io/internal/sections.hpp"

namespace uavdyn::io_detail {

namespace {

constexpr std::string_view kSimpleOnly[] = {"S_prop_m2", "C_prop", "k_motor_mps", "k_T_P_N_m_s2", "k_Omega_radps"};
constexpr std::string_view kMotorOnly[] = {"diameter_m",     "C_T0",
                                           "C_T1",           "C_T2",
                                           "C_Q0",           "C_Q1",
                                           "C_Q2",           "kv_rpm_per_volt",
                                           "resistance_ohm", "no_load_current_A",
                                           "cells",          "cell_voltage_V",
                                           "rotor_dynamics", "rotor_inertia_kg_m2"};

/// A number that must be a whole number in [lo, hi] (as written: 12, not 12.5).
int whole_number(const Value& v, int lo, int hi, std::string_view rule) {
  const double x = v.number();
  if (!(x == std::floor(x) && x >= lo && x <= hi)) {
    v.fail(rule);
  }
  return static_cast<int>(x);
}

PropulsionMount read_mount(const MapReader& r) {
  PropulsionMount m;
  m.p_BoP_B = r.vec3_or("position_m", Vec3::Zero(), "x, y, z in B");
  m.axis_B = r.vec3_or("thrust_axis", Vec3::UnitX(), "x, y, z in B");
  if (const auto spin = r.find("spin")) {
    // +1 or -1; any other whole number is left to PropulsionMount::validate (same rule).
    m.spin = whole_number(*spin, -1000, 1000, "must be +1 (right-handed about the axis) or -1");
  }
  return m;
}

}  // namespace

SimplePropellerParams read_simple(const MapReader& r) {
  for (std::string_view k : kMotorOnly) {
    r.forbid(k, "applies only to model motor_propeller");
  }
  SimplePropellerParams p;
  p.name = r.require("name").string();
  p.S_prop = r.number("S_prop_m2");
  p.C_prop = r.number("C_prop");
  p.k_motor = r.number("k_motor_mps");
  p.k_T_P = r.number_or("k_T_P_N_m_s2", 0.0);
  p.k_Omega = r.number_or("k_Omega_radps", 0.0);
  p.mount = read_mount(r);
  r.validated([&](const std::string& prefix) { p.validate(prefix); });
  return p;
}

MotorPropellerParams read_motor_propeller(const MapReader& r) {
  for (std::string_view k : kSimpleOnly) {
    r.forbid(k, "applies only to model simple");
  }
  MotorPropellerParams p;
  p.name = r.require("name").string();
  p.diameter = r.number("diameter_m");
  p.C_T0 = r.number("C_T0");
  p.C_T1 = r.number("C_T1");
  p.C_T2 = r.number("C_T2");
  p.C_Q0 = r.number("C_Q0");
  p.C_Q1 = r.number("C_Q1");
  p.C_Q2 = r.number("C_Q2");
  p.kv_rpm_per_volt = r.number("kv_rpm_per_volt");
  p.resistance = r.number("resistance_ohm");
  p.no_load_current = r.number("no_load_current_A");
  p.cells = whole_number(r.require("cells"), -1000000, 1000000, "must be a whole number of cells >= 1");
  p.cell_voltage = r.number_or("cell_voltage_V", p.cell_voltage);
  p.rotor_dynamics = r.boolean_or("rotor_dynamics", false);
  p.rotor_inertia = r.number_or("rotor_inertia_kg_m2", 0.0);
  p.mount = read_mount(r);
  r.validated([&](const std::string& prefix) { p.validate(prefix); });
  return p;
}

std::vector<ComponentConfig> read_propulsion(const Value& list) {
  std::vector<ComponentConfig> units;
  std::vector<Value> names;  // the `name` of each unit, for the check that names are unique
  for (const Value& item : list.items()) {
    const MapReader r(item, {"name",           "model",
                             "position_m",     "thrust_axis",
                             "spin",           "S_prop_m2",
                             "C_prop",         "k_motor_mps",
                             "k_T_P_N_m_s2",   "k_Omega_radps",
                             "diameter_m",     "C_T0",
                             "C_T1",           "C_T2",
                             "C_Q0",           "C_Q1",
                             "C_Q2",           "kv_rpm_per_volt",
                             "resistance_ohm", "no_load_current_A",
                             "cells",          "cell_voltage_V",
                             "rotor_dynamics", "rotor_inertia_kg_m2",
                             "file",           "inputs",
                             "outputs",        "reference_point_m"});
    const Value name = r.require("name");
    const std::string n = name.string();
    if (n == "aero" || n == "gravity") {
      name.fail("is reserved: the logs name the aerodynamics 'aero' and the weight 'gravity' (Fx_aero_N, Fx_gravity_N)");
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i].text() == n) {
        name.fail(
            fmt::format("the name is already used by {} (line {}): names must be unique (logs and state "
                        "names use them)",
                        names[i].path(), names[i].line()));
      }
    }
    names.push_back(name);
    const ComponentKind& kind = choose_component_kind("propulsion", r.require("model"));
    if (kind.model != "daveml") {
      for (std::string_view key : kDavemlKeys) {
        r.forbid(key, "applies only to model daveml");
      }
      r.forbid("reference_point_m", "applies only to model daveml");
    }
    units.push_back(kind.read(kind, r));
  }
  return units;
}

}  // namespace uavdyn::io_detail
