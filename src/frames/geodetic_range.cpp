// The accepted ranges of geodetic positions at the library's boundaries.
#include "uavdyn/frames/geodetic_range.hpp"

#include <fmt/format.h>
#include <cmath>

namespace uavdyn {

namespace {

std::optional<std::string> check_range(double v, double lo, double hi, const char* unit_note) {
  if (!std::isfinite(v)) {
    return std::string("must be finite");
  }
  if (!(v >= lo && v <= hi)) {
    return fmt::format("must be in [{}, {}]{}", lo, hi, unit_note);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> check_latitude_deg(double lat_deg) {
  return check_range(lat_deg, GeodeticRange::kMinLat_deg, GeodeticRange::kMaxLat_deg, "");
}

std::optional<std::string> check_longitude_deg(double lon_deg) {
  return check_range(lon_deg, GeodeticRange::kMinLon_deg, GeodeticRange::kMaxLon_deg, "");
}

std::optional<std::string> check_height_m(double h_m) {
  if (std::isfinite(h_m) && h_m >= GeodeticRange::kMinHeight_m - GeodeticRange::kHeightSlack_m &&
      h_m <= GeodeticRange::kMaxHeight_m + GeodeticRange::kHeightSlack_m) {
    return std::nullopt;
  }
  return check_range(h_m, GeodeticRange::kMinHeight_m, GeodeticRange::kMaxHeight_m,
                     " m above the WGS-84 ellipsoid (where the conversions are accurate to 1e-8 m)");
}

}  // namespace uavdyn
