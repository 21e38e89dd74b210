#pragma once
// The conversions of the geodesy line filters (geo2ecef, ecef2geo, geo2ned, ned2geo), each a
// Convert for run_triple_filter (line_reader.hpp) with its input and result checks. One home for
// the CLI (cmd_geo.cpp) and the fuzz target of the filters (fuzz/entries/feed_geodesy_lines.cpp).
#include "line_reader.hpp"
#include "uavdyn/frames/ned.hpp"

namespace uavdyn::cli {

inline constexpr ColumnNames kGeoColumns{"lat_deg", "lon_deg", "h_m"};
inline constexpr ColumnNames kEcefColumns{"x_m", "y_m", "z_m"};
inline constexpr ColumnNames kNedColumns{"north_m", "east_m", "down_m"};

/// A point in degrees (lat_deg, lon_deg, h_m) as a Geodetic (rad, rad, m).
Geodetic to_geodetic(const Triple& deg);

/// lat_deg lon_deg h_m -> ECEF x_m y_m z_m (input checked with check_geodetic_deg).
Convert make_geo2ecef();
/// ECEF -> lat_deg lon_deg h_m (result finite and in the height range).
Convert make_ecef2geo();
/// lat_deg lon_deg h_m -> north_m east_m down_m from the origin of `ned`, which must outlive it.
Convert make_geo2ned(const LocalNed& ned);
/// north_m east_m down_m from the origin of `ned` -> lat_deg lon_deg h_m; `ned` must outlive it.
Convert make_ned2geo(const LocalNed& ned);

}  // namespace uavdyn::cli
