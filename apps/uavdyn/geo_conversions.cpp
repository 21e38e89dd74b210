#include "geo_conversions.hpp"

#include <cmath>

#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn::cli {

Geodetic to_geodetic(const Triple& deg) { return Geodetic{deg[0] * kRadPerDeg, deg[1] * kRadPerDeg, deg[2]}; }

namespace {

Triple to_triple_deg(const Geodetic& geo) { return {geo.lat * kDegPerRad, geo.lon * kDegPerRad, geo.h}; }

Triple to_triple(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// Checks the geodetic result of a conversion: finite and in the height range.
std::optional<std::string> check_result(const Triple& geo_deg) {
  for (const double v : geo_deg) {
    if (!std::isfinite(v)) {
      return "the conversion gave NaN/inf";
    }
  }
  return check_result_height(geo_deg[2]);
}

}  // namespace

Convert make_geo2ecef() {
  return [](const Triple& in, Triple& out) -> std::optional<std::string> {
    if (auto reason = check_geodetic_deg(in[0], in[1], in[2])) {
      return reason;
    }
    out = to_triple(calc_p_EoP_E(to_geodetic(in)));
    return std::nullopt;
  };
}

Convert make_ecef2geo() {
  return [](const Triple& in, Triple& out) -> std::optional<std::string> {
    out = to_triple_deg(calc_geodetic(Vec3(in[0], in[1], in[2])));
    return check_result(out);
  };
}

Convert make_geo2ned(const LocalNed& ned) {
  return [&ned](const Triple& in, Triple& out) -> std::optional<std::string> {
    if (auto reason = check_geodetic_deg(in[0], in[1], in[2])) {
      return reason;
    }
    out = to_triple(ned.calc_p_NoP_N(to_geodetic(in)));
    return std::nullopt;
  };
}

Convert make_ned2geo(const LocalNed& ned) {
  return [&ned](const Triple& in, Triple& out) -> std::optional<std::string> {
    out = to_triple_deg(ned.calc_geodetic(Vec3(in[0], in[1], in[2])));
    return check_result(out);
  };
}

}  // namespace uavdyn::cli
