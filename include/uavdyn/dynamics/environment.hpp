#pragma once
/// @file
/// The environment of a scenario: the Earth, gravity, the atmosphere, the mean wind, turbulence
/// and discrete gusts. A value type built from validated parameters and immutable afterwards.

#include <optional>
#include <variant>
#include <vector>

#include "uavdyn/dynamics/earth_model.hpp"
#include "uavdyn/env/atmosphere.hpp"
#include "uavdyn/env/discrete_gust.hpp"
#include "uavdyn/env/gravity.hpp"
#include "uavdyn/env/turbulence_model.hpp"
#include "uavdyn/env/wind.hpp"

namespace uavdyn {

/// Gravity model: FlatGravityModel (gravity in N) for the flat Earth, GravitationModel
/// (gravitation in E) for the ellipsoidal Earth.
using GravityModel = std::variant<FlatGravityModel, GravitationModel>;

/// Earth, gravity, atmosphere and wind of one scenario.
struct Environment {
  EarthModel earth;
  GravityModel gravity = FlatGravityModel{};
  AtmosphereModel atmosphere;
  WindModel wind;
  /// Continuous turbulence (Dryden or von Karman filters as extra states), if any.
  std::optional<TurbulenceModel> turbulence;
  /// Terrain height (m above the ellipsoid) from which the turbulence's height above ground is
  /// measured.
  double terrain_height = 0.0;
  /// Discrete 1-cosine gusts (MIL-F-8785C), in body axes, each a function of its own penetration
  /// distance: one extra state per gust, "gust<i>_x_m" (i = 0, 1, ...), after the turbulence
  /// filters. Their velocities add to the turbulence's in FlightCondition::gust.
  std::vector<DiscreteGustModel> gusts;

  /// Throws ConfigError when the gravity model does not fit the Earth (flat needs a flat-Earth
  /// gravity, constant or normal; ellipsoidal needs point_mass or j2 gravitation), or the origin
  /// is not a valid geodetic position.
  void validate() const;
};

}  // namespace uavdyn
