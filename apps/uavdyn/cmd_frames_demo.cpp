// frames-demo: a short human-readable report on a small scenario (examples/frames/demo.txt, or the
// same values built in): ECEF and NED of each waypoint, their round-trip errors, and the wind
// triangle. Thin: parse the scenario, call uavdyn::frames and uavdyn::math, print.
#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "line_reader.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/core/printable.hpp"
#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/frames/ned.hpp"
#include "uavdyn/frames/wind_triangle.hpp"
#include "uavdyn/io/input_file.hpp"
#include "uavdyn/math/euler.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn::cli {

namespace {

// The data lines of examples/frames/demo.txt (tests/cli/frames_demo.sh checks that both give the
// same report).
constexpr std::string_view kBuiltinScenario = R"(
origin 35.72 -120.77 250
waypoint origin     35.72 -120.77 250
waypoint north_1km  35.729 -120.77 350
waypoint east_2km   35.72 -120.748 300
waypoint coast      36.60 -121.90 100
ground_velocity_mps 18 8 -1
wind_mps -3 5 0
attitude_deg 2 6 8
)";

struct Waypoint {
  std::string name;
  Geodetic geo;  // (rad, rad, m)
};

struct Scenario {
  std::optional<Geodetic> origin;  // No (rad, rad, m)
  std::vector<Waypoint> waypoints;
  std::optional<Vec3> v_NB_N;        // ground velocity (m/s, expressed in N)
  std::optional<Vec3> v_NA_N;        // wind (m/s, expressed in N)
  std::optional<EulerAngles> euler;  // attitude of B in N (rad)
};

// Parses the numbers of fields[first..first+2]; throws ConfigError naming the source and line.
Triple parse_numbers(const std::vector<std::string_view>& fields, std::size_t first, const std::string& where,
                     const ColumnNames& names) {
  if (fields.size() != first + 3) {
    throw ConfigError(fmt::format("{}: {} needs 3 numbers ({} {} {}), got {}", where, fields[0], names[0], names[1],
                                  names[2], fields.size() - first));
  }
  Triple v{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (auto reason = parse_finite(fields[first + i], v[i])) {
      throw ConfigError(fmt::format("{}: {}.{}: {}", where, fields[0], names[i], *reason));
    }
  }
  return v;
}

Geodetic parse_geodetic(const std::vector<std::string_view>& fields, std::size_t first, const std::string& where) {
  const Triple deg = parse_numbers(fields, first, where, {"lat_deg", "lon_deg", "h_m"});
  if (auto reason = check_geodetic_deg(deg[0], deg[1], deg[2])) {
    throw ConfigError(fmt::format("{}: {}: {}", where, fields[0], *reason));
  }
  return {deg[0] * kRadPerDeg, deg[1] * kRadPerDeg, deg[2]};
}

template <class T>
void set_once(std::optional<T>& slot, T value, std::string_view key, const std::string& where) {
  if (slot) {
    throw ConfigError(fmt::format("{}: {} given twice", where, key));
  }
  slot = value;
}

Scenario parse_scenario(std::istream& in, const std::string& source) {
  Scenario s;
  std::string line;
  for (long line_no = 1; std::getline(in, line); ++line_no) {
    const std::string_view text = std::string_view(line).substr(0, line.find('#'));
    const std::vector<std::string_view> fields = split_fields(text);
    if (fields.empty()) {
      continue;
    }
    const std::string where = fmt::format("{}:{}", source, line_no);
    const std::string_view key = fields[0];
    if (key == "origin") {
      set_once(s.origin, parse_geodetic(fields, 1, where), key, where);
    } else if (key == "waypoint") {
      if (fields.size() < 2) {
        throw ConfigError(fmt::format("{}: waypoint needs NAME LAT_DEG LON_DEG H_M", where));
      }
      s.waypoints.push_back({std::string(fields[1]), parse_geodetic(fields, 2, where)});
    } else if (key == "ground_velocity_mps" || key == "wind_mps") {
      const Triple v = parse_numbers(fields, 1, where, {"north", "east", "down"});
      set_once(key == "wind_mps" ? s.v_NA_N : s.v_NB_N, Vec3(v[0], v[1], v[2]), key, where);
    } else if (key == "attitude_deg") {
      const Triple d = parse_numbers(fields, 1, where, {"roll", "pitch", "yaw"});
      if (!(std::abs(d[1]) <= 90.0 && std::abs(d[0]) <= 360.0 && std::abs(d[2]) <= 360.0)) {
        throw ConfigError(fmt::format("{}: attitude_deg = {} {} {}: need |pitch| <= 90, |roll| and |yaw| <= 360", where,
                                      d[0], d[1], d[2]));
      }
      set_once(s.euler, EulerAngles{d[0] * kRadPerDeg, d[1] * kRadPerDeg, d[2] * kRadPerDeg}, key, where);
    } else {
      throw ConfigError(
          fmt::format("{}: unknown key {} (known: origin, waypoint, ground_velocity_mps, wind_mps, "
                      "attitude_deg)",
                      where, quote(key)));
    }
  }
  if (in.bad()) {
    throw ConfigError(fmt::format("{}: read error", source));
  }
  const auto require = [&source](bool present, std::string_view key) {
    if (!present) {
      throw ConfigError(fmt::format("{}: {} missing", source, key));
    }
  };
  require(s.origin.has_value(), "origin");
  require(!s.waypoints.empty(), "waypoint");
  require(s.v_NB_N.has_value(), "ground_velocity_mps");
  require(s.v_NA_N.has_value(), "wind_mps");
  require(s.euler.has_value(), "attitude_deg");
  return s;
}

std::string fmt_vec(const Vec3& v) { return fmt::format("({:.3f}, {:.3f}, {:.3f})", v.x(), v.y(), v.z()); }

double deg(double rad) { return rad * kDegPerRad; }

void print_report(const Scenario& s, const std::string& source) {
  const LocalNed ned(*s.origin);
  fmt::print("uavdyn frames-demo: {}\n\n", printable(source, 256));
  fmt::print("origin No: lat {} deg, lon {} deg, h {} m (WGS-84)\n", deg(s.origin->lat), deg(s.origin->lon),
             s.origin->h);
  fmt::print("  p_EoNo_E = {} m\n\n", fmt_vec(ned.p_EoNo_E()));

  fmt::print("waypoints: position p_EoP_E in ECEF and p_NoP_N in NED (m); round trip: distance (m)\n");
  fmt::print("from p_EoP_E to the point rebuilt from the geodetic position recovered from ECEF / NED\n");
  for (const Waypoint& wp : s.waypoints) {
    const Vec3 p_EoP_E = calc_p_EoP_E(wp.geo);
    const Vec3 p_NoP_N = ned.calc_p_NoP_N(wp.geo);
    const double rt_ecef = (calc_p_EoP_E(calc_geodetic(p_EoP_E)) - p_EoP_E).norm();
    const double rt_ned = (calc_p_EoP_E(ned.calc_geodetic(p_NoP_N)) - p_EoP_E).norm();
    fmt::print("  {}: lat {} deg, lon {} deg, h {} m\n", printable(wp.name), deg(wp.geo.lat), deg(wp.geo.lon),
               wp.geo.h);
    fmt::print("    p_EoP_E = {} m\n", fmt_vec(p_EoP_E));
    fmt::print("    p_NoP_N = {} m, horizontal distance {:.3f} m\n", fmt_vec(p_NoP_N),
               std::hypot(p_NoP_N.x(), p_NoP_N.y()));
    fmt::print("    round trip: via ECEF {:.1e} m, via NED {:.1e} m\n", rt_ecef, rt_ned);
  }

  const EulerAngles& e = *s.euler;
  const WindTriangle wt = calc_wind_triangle(*s.v_NB_N, *s.v_NA_N, calc_R_NB_from_euler(e));
  fmt::print("\nwind triangle: v_AB = v_NB - v_NA in N, then rotated into B\n");
  fmt::print("  ground velocity v_NB_N = {} m/s, ground speed {:.3f} m/s\n", fmt_vec(*s.v_NB_N), wt.ground_speed);
  fmt::print("  wind v_NA_N = {} m/s, speed {:.3f} m/s\n", fmt_vec(*s.v_NA_N), s.v_NA_N->norm());
  fmt::print("  attitude: roll {:.3f} deg, pitch {:.3f} deg, yaw {:.3f} deg\n", deg(e.roll), deg(e.pitch), deg(e.yaw));
  fmt::print("  air-relative velocity v_AB_B = (u_r, v_r, w_r) = {} m/s\n", fmt_vec(wt.v_AB_B));
  fmt::print("  airspeed V_a = {:.3f} m/s\n", wt.airspeed);
  fmt::print("  angle of attack alpha = {:.3f} deg, sideslip beta = {:.3f} deg\n", deg(wt.alpha), deg(wt.beta));
  fmt::print("  course chi = {:.3f} deg, heading psi = {:.3f} deg, crab chi - psi = {:.3f} deg\n", deg(wt.course),
             deg(wt.heading), deg(wt.crab));
  fmt::print("  flight-path angle gamma = {:.3f} deg (ground), gamma_a = {:.3f} deg (air mass)\n", deg(wt.gamma),
             deg(wt.gamma_a));
}

int run_frames_demo(const std::string& file) {
  Scenario s;
  std::string source;
  if (file.empty()) {
    source = "built-in scenario (the values of examples/frames/demo.txt)";
    std::istringstream in{std::string(kBuiltinScenario)};
    s = parse_scenario(in, "built-in scenario");
  } else {
    // Checked as an argument already (input_file_check); read_input_file repeats the checks, for a
    // file that changed since, and never reads more than the input-file limit.
    source = file;
    std::istringstream in{read_input_file(file)};
    s = parse_scenario(in, printable(file, 256));
  }
  print_report(s, source);
  return 0;
}

}  // namespace

void register_frames_demo_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* sub =
      app.add_subcommand("frames-demo",
                         "report on a small scenario: ECEF and NED (m) of waypoints given as lat, lon (deg) and h "
                         "(m), their round-trip error (m), and the wind triangle (speeds m/s, angles deg)");
  sub->add_option("file", *file,
                  "scenario file (format: examples/frames/demo.txt); without it the same values, "
                  "built in")
      ->check(input_file_check());
  sub->footer(
      "Scenario keys: origin LAT_DEG LON_DEG H_M; waypoint NAME LAT_DEG LON_DEG H_M (one or "
      "more);\n"
      "  ground_velocity_mps NORTH EAST DOWN (v_NB_N, m/s); wind_mps NORTH EAST DOWN (v_NA_N, "
      "m/s);\n"
      "  attitude_deg ROLL PITCH YAW (3-2-1 Euler angles of B in N, deg). Heights are above the\n"
      "  WGS-84 ellipsoid; '#' starts a comment.\n"
      "Report: angles in deg, lengths in m, speeds in m/s; alpha = atan2(w_r, u_r),\n"
      "  beta = asin(v_r / V_a), course chi = atan2(v_E, v_N), crab = chi - psi "
      "(docs/notation.md).\n"
      "Exit status: 0 ok, 1 when the scenario file cannot be read or has a bad line, 2 when FILE\n"
      "  is missing or not a regular file (a directory, a device, a FIFO), a usage error.");
  set_action(sub, [file] { return run_frames_demo(*file); });
}

}  // namespace uavdyn::cli
