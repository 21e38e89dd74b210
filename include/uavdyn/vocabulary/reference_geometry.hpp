#pragma once
/// @file
/// The reference geometry of an airframe: what the aerodynamic models, the turbulence's rate
/// filters and the vehicle file share.

#include <string>

namespace uavdyn {

/// Reference geometry of an airframe.
struct ReferenceGeometry {
  double area = 1.0;   ///< S (m^2); key area_m2
  double span = 1.0;   ///< b (m); key span_m
  double chord = 1.0;  ///< mean aerodynamic chord c (m); key chord_m

  /// Throws ConfigError naming `prefix`.area_m2 / span_m / chord_m: each finite and > 0.
  void validate(const std::string& prefix = "vehicle.reference") const;
};

}  // namespace uavdyn
