#pragma once
/// @file
/// The geodetic positions that the frame conversions accept from outside (Python's
/// geodetic_to_ecef and friends; the same numbers as the CLI's geo2ecef, ecef2geo, geo2ned and
/// ned2geo, apps/uavdyn/line_reader.hpp): NaN and infinities are rejected, and each coordinate
/// must lie in its range. The height range is where calc_geodetic is accurate to 1e-8 m
/// (frames/geodetic.hpp); a conversion whose result leaves it is an error too.
///
/// Each check_* returns the rule that the value breaks, or nothing (no allocation when it passes).

#include <optional>
#include <string>

namespace uavdyn {

/// The accepted ranges, in degrees and metres.
struct GeodeticRange {
  static constexpr double kMinLat_deg = -90.0;  ///< latitude (deg)
  static constexpr double kMaxLat_deg = 90.0;
  /// Longitude (deg), as in GeographicLib: both 0..360 and -180..180 work.
  static constexpr double kMinLon_deg = -540.0;
  static constexpr double kMaxLon_deg = 540.0;
  /// Height above the WGS-84 ellipsoid (m), where calc_geodetic is accurate to 1e-8 m.
  static constexpr double kMinHeight_m = -10'000.0;
  static constexpr double kMaxHeight_m = 1'000'000.0;
  /// Slack (m) of the height range, so that rounding (about 1e-9 m) does not reject a point on the
  /// boundary after a round trip.
  static constexpr double kHeightSlack_m = 1e-3;
};

/// "must be finite" or "must be in [-90, 90]"; nothing for a good latitude (deg).
std::optional<std::string> check_latitude_deg(double lat_deg);
/// "must be finite" or "must be in [-540, 540]"; nothing for a good longitude (deg).
std::optional<std::string> check_longitude_deg(double lon_deg);
/// "must be finite" or "must be in [-10000, 1000000] m ..."; nothing for a good height (m).
std::optional<std::string> check_height_m(double h_m);

}  // namespace uavdyn
