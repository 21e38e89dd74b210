#pragma once
/// @file
/// The record of a scenario's resolved settings (uavdyn/core/record.hpp): what load_scenario made
/// of the file, after defaults and unit conversion (SI, rad), under the names of the file's keys
/// where there is one (docs/scenario_format.md): `uavdyn sim --settings-json` and Python's
/// Scenario.to_dict() both write it.
#include "uavdyn/core/record.hpp"
#include "uavdyn/io/scenario.hpp"

namespace uavdyn {

/// file; vehicle {name, file, mass_kg}; earth {model: flat | ellipsoidal, origin_lat_rad,
/// origin_lon_rad, origin_h_m, rotation_radps}; gravity {model: constant | normal | point_mass |
/// j2, g_mps2 (constant) or GM_m3ps2 (round)}; atmosphere {model: us1976 | constant, and
/// temperature_offset_K or density_kgpm3, temperature_K, pressure_pa}; wind {steady_ned_mps,
/// shear: none | linear | power_law | logarithmic}; turbulence (bool); gusts (count); initial:
/// {trim: the trim spec (analysis/records.hpp)} or {position: geodetic | ned, lat_rad, lon_rad,
/// h_m or north_m, east_m, down_m; velocity: ned | body | air and its values; roll_rad,
/// pitch_rad, yaw_rad; body_rates_radps, rates_relative_to}; simulation {duration_s,
/// integrator, step_s, rtol, atol, output_interval_s, stop_at_ground, ground_h_m, seed};
/// output {file, component_forces}.
Record to_record(const Scenario& scenario);

}  // namespace uavdyn
