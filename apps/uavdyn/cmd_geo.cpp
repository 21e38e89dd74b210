// geo2ecef, ecef2geo, geo2ned, ned2geo: line filters from standard input to standard output, like
// GeographicLib's CartConvert. Thin: parse (line_reader.hpp), call uavdyn::frames, print.
#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "geo_conversions.hpp"
#include "line_reader.hpp"
#include "standard_input.hpp"
#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/frames/ned.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn::cli {

namespace {

const std::string kFilterFooter = fmt::format(
    "Input (standard input): one point per line, three numbers separated by spaces or\n"
    "  tabs, in the C locale ('.' decimal point, exponent allowed: 4.5e1). Blank lines and\n"
    "  lines whose first non-blank character is '#' are skipped and write nothing; line\n"
    "  numbers count every line.\n"
    "Accepted ranges: lat_deg in [{}, {}], lon_deg in [{}, {}], h_m in [{}, {}]\n"
    "  (with {} m of slack for rounding), on input and on results: the range where\n"
    "  ecef2geo is accurate to 1e-8 m; a result out of it is a bad line. NaN and inf are\n"
    "  rejected.\n"
    "Output (standard output): one line per good input line, three numbers separated by\n"
    "  one space, each in the shortest decimal form that reads back to the same double\n"
    "  (round-trip exact); lat_deg in [-90, 90], lon_deg in (-180, 180].\n"
    "Errors: a bad line writes 'error: line N: REASON' to standard error and the command\n"
    "  goes on with the next line; a line longer than {} bytes is one such bad line (it\n"
    "  is skipped to its newline, not stored). Input quoted in a message shows bytes\n"
    "  outside printable ASCII as \\xNN. Input with no newline in its first {} MiB\n"
    "  (e.g. /dev/zero) is not lines: the command stops there, with exit status 1; so it\n"
    "  does when standard input is a directory or cannot be read.\n"
    "Exit status: 0 when every line converted (empty input too), 1 when any line failed,\n"
    "  2 on a usage error (a missing or bad option).\n"
    "Ellipsoid: WGS-84 (a = 6378137 m, 1/f = 298.257223563); x_m y_m z_m are ECEF\n"
    "  (frame E): x to lat 0 lon 0, z to the north pole.",
    kMinLat_deg, kMaxLat_deg, kMinLon_deg, kMaxLon_deg, kMinHeight_m, kMaxHeight_m, kHeightSlack_m, kMaxLineBytes,
    kMaxSkipBytes >> 20);

const std::string kNedFooter =
    "NED (frame N): north_m east_m down_m of the point from the origin No, in the plane\n"
    "  tangent to the ellipsoid at No (down along the ellipsoid normal at No, not along\n"
    "  local gravity).\n"
    "--origin: geodetic position of No, lat_deg lon_deg h_m in the ranges above; a bad\n"
    "  origin is a usage error (exit 2).";

int run_geo2ecef() { return run_triple_filter_on_standard_input(kGeoColumns, make_geo2ecef()); }

int run_ecef2geo() { return run_triple_filter_on_standard_input(kEcefColumns, make_ecef2geo()); }

int run_geo2ned(const Geodetic& origin) {
  const LocalNed ned(origin);
  return run_triple_filter_on_standard_input(kGeoColumns, make_geo2ned(ned));
}

int run_ned2geo(const Geodetic& origin) {
  const LocalNed ned(origin);
  return run_triple_filter_on_standard_input(kNedColumns, make_ned2geo(ned));
}

// Adds the required --origin LAT_DEG LON_DEG H_M option; it is checked while parsing, so that a
// bad origin is a usage error (exit 2) before any input is read.
void add_origin_option(CLI::App* sub, const std::shared_ptr<Geodetic>& origin) {
  sub->add_option_function<std::vector<double>>(
         "--origin",
         [origin](const std::vector<double>& deg) {
           if (auto reason = check_geodetic_deg(deg.at(0), deg.at(1), deg.at(2))) {
             throw CLI::ValidationError("--origin", *reason);
           }
           *origin = to_geodetic({deg[0], deg[1], deg[2]});
         },
         "geodetic position of the NED origin No: latitude (deg), longitude (deg), height above "
         "the WGS-84 ellipsoid (m)")
      ->expected(3)
      ->required()
      ->type_name("LAT_DEG LON_DEG H_M");
}

}  // namespace

void register_geo_commands(CLI::App& app) {
  CLI::App* geo2ecef =
      app.add_subcommand("geo2ecef",
                         "geodetic to ECEF, WGS-84: reads lines 'lat_deg lon_deg h_m' (deg, deg, m), writes "
                         "'x_m y_m z_m' (m)");
  geo2ecef->footer(kFilterFooter);
  set_action(geo2ecef, [] { return run_geo2ecef(); });

  CLI::App* ecef2geo =
      app.add_subcommand("ecef2geo",
                         "ECEF to geodetic, WGS-84: reads lines 'x_m y_m z_m' (m), writes 'lat_deg lon_deg h_m' "
                         "(deg, deg, m)");
  ecef2geo->footer(kFilterFooter);
  set_action(ecef2geo, [] { return run_ecef2geo(); });

  auto geo2ned_origin = std::make_shared<Geodetic>();
  CLI::App* geo2ned =
      app.add_subcommand("geo2ned",
                         "geodetic to local NED at --origin: reads lines 'lat_deg lon_deg h_m' (deg, deg, m), writes "
                         "'north_m east_m down_m' (m)");
  add_origin_option(geo2ned, geo2ned_origin);
  geo2ned->footer(kFilterFooter + "\n" + kNedFooter);
  set_action(geo2ned, [geo2ned_origin] { return run_geo2ned(*geo2ned_origin); });

  auto ned2geo_origin = std::make_shared<Geodetic>();
  CLI::App* ned2geo =
      app.add_subcommand("ned2geo",
                         "local NED at --origin to geodetic: reads lines 'north_m east_m down_m' (m), writes "
                         "'lat_deg lon_deg h_m' (deg, deg, m)");
  add_origin_option(ned2geo, ned2geo_origin);
  ned2geo->footer(kFilterFooter + "\n" + kNedFooter);
  set_action(ned2geo, [ned2geo_origin] { return run_ned2geo(*ned2geo_origin); });
}

}  // namespace uavdyn::cli
