// The DAVE-ML force components of a vehicle file: `aerodynamics: {model: daveml, file: ...}` and a
// propulsion unit `{name: ..., model: daveml, file: ...}` (docs/scenario_format.md, "DAVE-ML force
// components"), registered in src/io/component_kinds.cpp.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "io/internal/component_kinds.hpp"
#include "io/internal/daveml_file_key.hpp"

namespace uavdyn::io_detail {

namespace {

/// A mapping {model variable: key} read with `parse` (a key to an optional enumerator).
template <class E, class Parse>
std::vector<std::pair<std::string, E>> read_map(const MapReader& r, std::string_view key, Parse parse,
                                                std::string_view choices) {
  std::vector<std::pair<std::string, E>> out;
  const auto section = r.find(key);
  if (!section) {
    return out;
  }
  if (!section->is_map()) {
    section->fail_plain(fmt::format("expected a mapping of model variables to {}, got {}", key, section->describe()));
  }
  for (const auto& kv : section->node()) {
    const std::string var = kv.first.Scalar();
    const Value v(kv.second, section->file(), section->path() + "." + var, kv.first.Mark().line + 1);
    const std::string word = v.string();
    const auto e = parse(word);
    if (!e) {
      v.fail(fmt::format("must be one of {}", choices));
    }
    out.emplace_back(var, *e);
  }
  return out;
}

/// Every key of an enum's N values, ", "-separated, for the "must be one of" messages.
template <class Enum, int N>
std::string choices() {
  std::string s;
  for (int i = 0; i < N; ++i) {
    if (i > 0) {
      s += ", ";
    }
    s += to_string(static_cast<Enum>(i));
  }
  return s;
}

DavemlForcesParams read_daveml(const MapReader& r, std::string name) {
  DavemlForcesParams p;
  p.name = std::move(name);
  p.model = read_daveml_file(r.require("file"));
  p.inputs = read_map<DavemlInput>(r, "inputs", daveml_input_from_string, choices<DavemlInput, kDavemlInputCount>());
  p.outputs =
      read_map<DavemlOutput>(r, "outputs", daveml_output_from_string, choices<DavemlOutput, kDavemlOutputCount>());
  p.p_BoP_B = r.vec3_or("reference_point_m", Vec3::Zero(), "x, y, z in B");
  r.validated([&](const std::string& prefix) { p.validate(prefix); });
  return p;
}

}  // namespace

DavemlForcesParams read_daveml_aero(const MapReader& aerodynamics) {
  // The other models' keys: the coefficients are the DAVE-ML model's.
  for (std::string_view key : {"damping_min_airspeed_mps",
                               "C_ell_p",
                               "C_ell_r",
                               "C_m_q",
                               "C_n_p",
                               "C_n_r",
                               "C_D",
                               "C_Y",
                               "C_L",
                               "C_ell",
                               "C_m",
                               "C_n",
                               "C_D_q",
                               "C_Y_p",
                               "C_Y_r",
                               "C_L_q",
                               "force_axes",
                               "C_L_0",
                               "C_L_alpha",
                               "C_L_delta_e",
                               "C_D_0",
                               "C_D_alpha",
                               "C_D_p",
                               "C_D_delta_e",
                               "C_m_0",
                               "C_m_alpha",
                               "C_m_delta_e",
                               "C_Y_0",
                               "C_Y_beta",
                               "C_Y_delta_a",
                               "C_Y_delta_r",
                               "C_ell_0",
                               "C_ell_beta",
                               "C_ell_delta_a",
                               "C_ell_delta_r",
                               "C_n_0",
                               "C_n_beta",
                               "C_n_delta_a",
                               "C_n_delta_r",
                               "M",
                               "alpha0_deg",
                               "alpha0_rad",
                               "e_oswald",
                               "drag_model"}) {
    aerodynamics.forbid(key, "does not apply to model daveml (the DAVE-ML file gives the coefficients)");
  }
  return read_daveml(aerodynamics, "aero");
}

DavemlForcesParams read_daveml_propulsion(const MapReader& unit) {
  for (std::string_view key : {"position_m",     "thrust_axis",
                               "spin",           "S_prop_m2",
                               "C_prop",         "k_motor_mps",
                               "k_T_P_N_m_s2",   "k_Omega_radps",
                               "diameter_m",     "C_T0",
                               "C_T1",           "C_T2",
                               "C_Q0",           "C_Q1",
                               "C_Q2",           "kv_rpm_per_volt",
                               "resistance_ohm", "no_load_current_A",
                               "cells",          "cell_voltage_V",
                               "rotor_dynamics", "rotor_inertia_kg_m2"}) {
    unit.forbid(key,
                "does not apply to model daveml (the DAVE-ML file gives the thrust; its moment reference "
                "point is reference_point_m)");
  }
  return read_daveml(unit, unit.require("name").string());
}

}  // namespace uavdyn::io_detail
