// The NESC atmospheric check-cases (uavdyn/verify/nesc.hpp).

#include "uavdyn/verify/nesc.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <variant>

#include "uavdyn/assembly/scenario_flight.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/sim/controller.hpp"
#include "uavdyn/sim/simulator.hpp"
#include "verify/internal/csv_table.hpp"
#include "verify/internal/fold.hpp"

namespace uavdyn {

namespace {

constexpr double kFt = 0.3048;                                     // m per ft (exact)
constexpr double kSlugPerFt3 = 14.5939029372 / (kFt * kFt * kFt);  // kg/m^3 per slug/ft^3
constexpr double kPsf = 4.4482216152605 / (kFt * kFt);             // Pa per lbf/ft^2
constexpr double kKnot = 1852.0 / 3600.0;                          // m/s per kt

// 1716.56 ft lbf/(slug degR) in J/(kg K): the gas constant of several of the NASA tools.
constexpr double kToolsGasConstant = 287.0526;

constexpr const char* kReference = "NASA/TM-2015-218675, envelope of the 6 NASA tools";

double wrap180(double a) { return std::remainder(a, 360.0); }

/// A flown scenario: its log rows keyed by time in ms, and the column index of each name.
struct Log {
  std::map<long, std::vector<double>> rows;
  std::map<std::string, std::size_t> column;
  SimResult result;
};

/// Flies `scenario` as `uavdyn sim` does (ScenarioFlight: its start, a trim if it asks for one, and
/// its controller: the control timeline, or the closed loop).
Log fly(const Scenario& scenario) {
  const ScenarioFlight flight(scenario);
  const std::unique_ptr<Controller> controller = flight.make_controller();
  Log log;
  const std::vector<std::string> columns = flight.log_column_names(*controller);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    log.column[columns[i]] = i;
  }
  std::vector<double> row(columns.size());
  log.result = flight.fly(*controller, [&](const FlightCondition& fc, const StateVector& x) {
    flight.fill_log_row(*controller, fc, x, row.data());
    log.rows[std::lround(fc.t * 1000.0)] = row;
  });
  return log;
}

}  // namespace

const std::vector<NescCase>& nesc_cases() {
  static const std::vector<NescCase> cases = {
      {"Atmos_01", "atmos_01_dropped_sphere.yaml", "nesc/Atmos_01_samples.csv", "dropped sphere, no drag"},
      {"Atmos_02", "atmos_02_tumbling_brick_no_damping.yaml", "nesc/Atmos_02_samples.csv",
       "tumbling brick, no damping"},
      {"Atmos_03", "atmos_03_tumbling_brick_damping.yaml", "nesc/Atmos_03_samples.csv", "tumbling brick, damping"},
      {"Atmos_04", "atmos_04_dropped_sphere_round_nonrotating.yaml", "nesc/Atmos_04_samples.csv",
       "dropped sphere, drag, round non-rotating Earth"},
      {"Atmos_05", "atmos_05_dropped_sphere_round_rotating.yaml", "nesc/Atmos_05_samples.csv",
       "dropped sphere, drag, round rotating Earth"},
      {"Atmos_06", "atmos_06_dropped_sphere_ellipsoidal.yaml", "nesc/Atmos_06_samples.csv",
       "dropped sphere, drag, WGS-84 rotating Earth"},
      {"Atmos_07", "atmos_07_dropped_sphere_steady_wind.yaml", "nesc/Atmos_07_samples.csv",
       "dropped sphere, steady wind"},
      {"Atmos_08", "atmos_08_dropped_sphere_wind_shear.yaml", "nesc/Atmos_08_samples.csv",
       "dropped sphere, wind shear"},
      {"Atmos_09", "atmos_09_eastward_cannonball.yaml", "nesc/Atmos_09_samples.csv", "eastward cannonball"},
      {"Atmos_10", "atmos_10_northward_cannonball.yaml", "nesc/Atmos_10_samples.csv", "northward cannonball"},
  };
  return cases;
}

const std::map<std::string, NescVariableRule>& nesc_variable_rules() {
  // Tolerances in NESC units, each with its reason.
  static const std::string kAltitude =
      "1e-3 ft = 0.3 mm: the tools print altitude to 1e-4..1e-7 ft; gravitation and GM differences between the "
      "tools already spread it by 2e-3 ft in 30 s";
  static const std::string kLatLon =
      "1e-9 deg = 0.1 mm on the Earth; several tools print 3-6 significant digits of tiny values";
  static const std::string kVelocity = "1e-4 ft/s: a thousandth of the Coriolis drift of the cannonballs";
  static const std::string kAttitude =
      "1e-3 deg of attitude and 1e-4 deg/s of rate: far below the tools' own disagreement where they disagree "
      "(degrees, in the tumbling cases) and at their printing precision elsewhere";
  static const std::string kGravity = "1e-6 ft/s^2 (3e-8 relative): J2 gravitation is a closed formula";
  static const std::string kAir =
      "2e-6 relative: the level at which the tools' own constants differ (one implies R = 287.05242, 2.3e-6 below "
      "the standard's, in both p / (rho T) and a^2 / T)";
  static const std::string kTemperature = "1e-4 degR: the tools print 4-7 decimals of a closed formula";
  static const std::string kAirspeed = "1e-3 kt: the tools print 3-6 decimals";
  static const std::map<std::string, NescVariableRule> rules = {
      {"altitudeMsl_ft", {"h_m", kFt, 1e-3, false, 0.0, kAltitude}},
      {"latitude_deg", {"lat_deg", 1.0, 1e-9, false, 0.0, kLatLon}},
      {"longitude_deg", {"lon_deg", 1.0, 1e-9, false, 0.0, kLatLon}},
      {"feVelocity_ft_s_X", {"v_north_mps", kFt, 1e-4, false, 0.0, kVelocity}},
      {"feVelocity_ft_s_Y", {"v_east_mps", kFt, 1e-4, false, 0.0, kVelocity}},
      {"feVelocity_ft_s_Z", {"v_down_mps", kFt, 1e-4, false, 0.0, kVelocity}},
      {"eulerAngle_deg_Roll", {"roll_deg", 1.0, 1e-3, true, 0.0, kAttitude}},
      {"eulerAngle_deg_Pitch", {"pitch_deg", 1.0, 1e-3, true, 0.0, kAttitude}},
      {"eulerAngle_deg_Yaw", {"yaw_deg", 1.0, 1e-3, true, 0.0, kAttitude}},
      {"bodyAngularRateWrtEi_deg_s_Roll", {"p_dps", 1.0, 1e-4, false, 0.0, kAttitude}},
      {"bodyAngularRateWrtEi_deg_s_Pitch", {"q_dps", 1.0, 1e-4, false, 0.0, kAttitude}},
      {"bodyAngularRateWrtEi_deg_s_Yaw", {"r_dps", 1.0, 1e-4, false, 0.0, kAttitude}},
      {"localGravity_ft_s2", {"gravity_mps2", kFt, 1e-6, false, 0.0, kGravity}},
      {"speedOfSound_ft_s", {"speed_of_sound_mps", kFt, 0.0, false, 2e-6, kAir}},
      {"airDensity_slug_ft3", {"density_kgpm3", kSlugPerFt3, 0.0, false, 2e-6, kAir}},
      {"ambientPressure_lbf_ft2", {"pressure_pa", kPsf, 0.0, false, 2e-6, kAir}},
      {"ambientTemperature_dgR", {"temperature_K", 5.0 / 9.0, 1e-4, false, 0.0, kTemperature}},
      {"mach", {"mach", 1.0, 0.0, false, 2e-6, kAir}},
      {"dynamicPressure_lbf_ft2", {"qbar_pa", kPsf, 0.0, false, 2e-6, kAir}},
      {"trueAirspeed_nmi_h", {"airspeed_mps", kKnot, 1e-3, false, 0.0, kAirspeed}},
  };
  return rules;
}

std::vector<NescSample> read_nesc_samples(const std::string& path) {
  const verify_detail::CsvTable t = verify_detail::read_csv_table(path);
  const std::vector<std::string> fixed = {"time_s", "variable", "n_sims", "mean", "min", "max", "spread"};
  if (t.header.size() <= fixed.size() || !std::equal(fixed.begin(), fixed.end(), t.header.begin())) {
    throw ConfigError(fmt::format("{}:1: header '{}': must start with {},sim_01", path, fmt::join(t.header, ","),
                                  fmt::join(fixed, ",")));
  }
  std::vector<NescSample> out;
  out.reserve(t.rows.size());
  for (const verify_detail::CsvTable::Row& row : t.rows) {
    NescSample s;
    s.line = row.line;
    s.time = t.number(row, 0);
    if (!(s.time >= 0.0)) {
      throw ConfigError(fmt::format("{}:{}: time_s = {}: must be >= 0", path, row.line, s.time));
    }
    s.variable = t.text(row, 1);
    if (s.variable.empty()) {
      throw ConfigError(fmt::format("{}:{}: variable is empty", path, row.line));
    }
    const double n_sims = t.number(row, 2);
    if (!t.optional_number(row, 3, s.mean)) {
      s.mean = std::nan("");
    }
    for (std::size_t i = fixed.size(); i < row.cells.size(); ++i) {
      double v = 0.0;
      if (t.optional_number(row, i, v)) {
        s.sims.push_back(v);
      }
    }
    if (n_sims != static_cast<double>(s.sims.size())) {
      throw ConfigError(fmt::format("{}:{}: n_sims = {}, but {} tools' values are given", path, row.line,
                                    t.text(row, 2), s.sims.size()));
    }
    out.push_back(std::move(s));
  }
  return out;
}

NescComparison compare_nesc(const NescCase& c, const Scenario& scenario, const std::vector<NescSample>& samples) {
  if (!std::holds_alternative<Us1976Params>(scenario.atmosphere)) {
    throw ConfigError(fmt::format("{}: the NESC case {} needs the us1976 atmosphere", scenario.file, c.id));
  }
  Scenario tools_gas = scenario;
  std::get<Us1976Params>(tools_gas.atmosphere).gas_constant = kToolsGasConstant;
  const Log log = fly(scenario);
  const Log log_tools_gas = fly(tools_gas);

  NescComparison out;
  out.check.id = "nesc." + c.id;
  out.check.reference = kReference;
  for (const Log* l : {&log, &log_tools_gas}) {
    if (l->result.reason != StopReason::completed) {
      out.check.error = fmt::format("{}: the flight stopped early: {}", scenario.file, l->result.message);
      return out;
    }
  }
  const std::map<std::string, NescVariableRule>& rules = nesc_variable_rules();
  for (const NescSample& s : samples) {
    const auto rule_it = rules.find(s.variable);
    if (rule_it == rules.end() || s.sims.empty()) {
      continue;
    }
    const NescVariableRule& rule = rule_it->second;
    const long key = std::lround(s.time * 1000.0);
    const auto row = log.rows.find(key);
    const auto row_tools_gas = log_tools_gas.rows.find(key);
    const auto col = log.column.find(rule.column);
    if (row == log.rows.end() || row_tools_gas == log_tools_gas.rows.end() || col == log.column.end()) {
      out.check.error = fmt::format("{}:{}: no uavdyn value of {} at t = {} s (log column {})", c.samples, s.line, s.variable,
                                    s.time, rule.column);
      return out;
    }
    const double ours = row->second[col->second] / rule.scale;
    const double ours_tools_gas = row_tools_gas->second[col->second] / rule.scale;
    const double gas_effect =
        rule.angle ? std::abs(wrap180(ours - ours_tools_gas)) : std::abs(ours - ours_tools_gas);
    const double tolerance = rule.tolerance + rule.relative * std::abs(ours) + gas_effect;
    // Differences to each tool; inside the envelope means 0 lies between the extremes.
    double lo = 1e300, hi = -1e300;
    for (double v : s.sims) {
      const double d = rule.angle ? wrap180(ours - v) : ours - v;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    double excess = std::max({0.0, lo, -hi});  // distance outside the envelope
    if (!std::isfinite(ours)) {
      excess = std::nan("");
    }
    const double from_mean = rule.angle ? std::abs(wrap180(ours - s.mean)) : std::abs(ours - s.mean);
    double& worst_excess = out.worst_excess[s.variable];
    worst_excess = std::max(worst_excess, excess);
    double& worst_from_mean = out.worst_from_mean[s.variable];
    worst_from_mean = std::max(worst_from_mean, from_mean);
    if (!(excess <= tolerance)) {
      out.misses.push_back({s.time, s.variable, ours, lo, hi, excess, tolerance});
    }
    verify_detail::fold(out.check, excess, tolerance,
                        [&] { return fmt::format("{} at t = {:g} s", s.variable, s.time); });
  }
  return out;
}

NescComparison compare_nesc_case(const NescCase& c, const VerifyData& data) {
  try {
    const Scenario scenario = load_scenario(data.nesc(c.scenario));
    return compare_nesc(c, scenario, read_nesc_samples(data.reference(c.samples)));
  } catch (const ConfigError& e) {
    NescComparison out;
    out.check.id = "nesc." + c.id;
    out.check.reference = kReference;
    out.check.error = e.what();
    return out;
  }
}

}  // namespace uavdyn
