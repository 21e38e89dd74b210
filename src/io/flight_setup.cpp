// The scenario of a vehicle in the few-option environment of an analysis.

#include "uavdyn/io/flight_setup.hpp"

#include <cmath>
#include <string>

#include "uavdyn/core/error.hpp"
#include "uavdyn/core/validate.hpp"

namespace uavdyn {

Scenario make_setup_scenario(const VehicleConfig& vehicle, const FlightSetup& setup) {
  Scenario s;
  s.vehicle = vehicle;
  s.earth.kind = setup.earth;
  s.earth.origin = setup.origin;
  if (!(std::isfinite(setup.origin.lat) && std::abs(setup.origin.lat) <= kPi / 2.0)) {
    throw ConfigError("lat_deg = " + std::to_string(setup.origin.lat * kDegPerRad) + ": must be in [-90, 90]");
  }
  require_finite(setup.origin.lon * kDegPerRad, "lon_deg");
  require_finite(setup.origin.h, "origin_h_m");
  if (setup.gravity) {
    if (setup.earth != EarthKind::flat) {
      throw ConfigError("gravity_mps2: constant gravity needs the flat Earth (the ellipsoidal Earth uses J2 gravitation)");
    }
    FlatGravityParams g;
    g.kind = FlatGravityKind::constant;
    require_positive(*setup.gravity, "gravity_mps2");
    g.g = *setup.gravity;
    s.gravity = g;
  } else if (setup.earth == EarthKind::flat) {
    FlatGravityParams g;
    g.kind = FlatGravityKind::normal;
    s.gravity = g;
  } else {
    s.gravity = GravitationParams{};
  }
  if (setup.density) {
    ConstantAtmosphereParams a;
    require_positive(*setup.density, "density_kgpm3");
    a.density = *setup.density;
    s.atmosphere = a;
  } else {
    s.atmosphere = Us1976Params{};
  }
  for (int i = 0; i < 3; ++i) {
    require_finite(setup.wind_N[i], "wind_ned_mps[" + std::to_string(i) + "]");
  }
  s.wind.steady_N = setup.wind_N;
  return s;
}

}  // namespace uavdyn
