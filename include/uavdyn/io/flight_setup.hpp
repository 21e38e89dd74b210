#pragma once
/// @file
/// The scenario of a vehicle in a simple environment, for analysis without a scenario file (the
/// `uavdyn trim` and `uavdyn linearize` commands, and Python): the Earth, the gravity, the
/// atmosphere and a steady wind chosen by a few options. Its Model: build_model(vehicle, setup),
/// uavdyn/assembly/build_model.hpp.
#include <optional>
#include "uavdyn/dynamics/earth_model.hpp"
#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// The environment options of an analysis.
struct FlightSetup {
  EarthKind earth = EarthKind::flat;  ///< flat (N inertial) or ellipsoidal (rotating WGS-84)
  Geodetic origin;                    ///< No: latitude, longitude (rad), height (m) of the origin
  /// Constant air density (kg/m^3, Beard & McLain's constant atmosphere), or the US 1976 standard
  /// atmosphere when not given.
  std::optional<double> density;
  /// Constant gravity (m/s^2, flat Earth only), or else WGS-84 normal gravity (flat Earth) or
  /// J2 gravitation (ellipsoidal Earth).
  std::optional<double> gravity;
  Vec3 wind_N = Vec3::Zero();  ///< steady wind, NED (m/s)
};

/// The scenario of a vehicle in a setup (its run settings left at their defaults).
/// Throws ConfigError naming the option (`density_kgpm3`, `gravity_mps2`, `wind_ned_mps`,
/// `lat_deg`) when a value is not valid, e.g. constant gravity with the ellipsoidal Earth.
Scenario make_setup_scenario(const VehicleConfig& vehicle, const FlightSetup& setup);

}  // namespace uavdyn
