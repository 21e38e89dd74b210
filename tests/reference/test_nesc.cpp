// NASA NESC atmospheric check-cases 1 to 10 (NASA/TM-2015-218675): each scenario of examples/nesc/
// is flown and compared, every 5 s (20 s for none of these), with the published trajectories of
// the six simulation tools, through the digest tests/data/nesc/Atmos_NN_samples.csv (a copy of
// ../shared/refdata/nesc_checkcases/samples/). uavdyn's value must lie inside the envelope of the
// tools (their min..max at that time), widened by a small per-variable tolerance that covers the
// digits the tools print and the cases where they all agree (spread ~0).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/sim/log_columns.hpp"
#include "uavdyn/sim/simulator.hpp"

namespace uavdyn {
namespace {

constexpr double kFt = 0.3048;                                   // m per ft (exact)
constexpr double kSlugPerFt3 = 14.5939029372 / (kFt * kFt * kFt);  // kg/m^3 per slug/ft^3
constexpr double kPsf = 4.4482216152605 / (kFt * kFt);           // Pa per lbf/ft^2
constexpr double kKnot = 1852.0 / 3600.0;                        // m/s per kt

/// How a NESC variable is computed from a uavdyn log column, and how closely it must agree.
struct VariableRule {
  const char* column;  // uavdyn log column
  double scale;        // NESC value = uavdyn value / scale
  double tolerance;    // added on both sides of the tools' envelope, in NESC units
  bool angle = false;  // compare modulo 360 deg
  double relative = 0.0;  // further tolerance, relative to the value
};

// Tolerances (NESC units) and why:
const std::map<std::string, VariableRule> kRules = {
    // 1e-3 ft = 0.3 mm: the tools print altitude to 1e-4..1e-7 ft; gravitation and GM differences
    // between the tools already spread it by 2e-3 ft in 30 s.
    {"altitudeMsl_ft", {"h_m", kFt, 1e-3}},
    // 1e-9 deg = 0.1 mm on the Earth; several tools print 3-6 significant digits of tiny values.
    {"latitude_deg", {"lat_deg", 1.0, 1e-9}},
    {"longitude_deg", {"lon_deg", 1.0, 1e-9}},
    // 1e-4 ft/s: a thousandth of the Coriolis drift of the cannonballs.
    {"feVelocity_ft_s_X", {"v_north_mps", kFt, 1e-4}},
    {"feVelocity_ft_s_Y", {"v_east_mps", kFt, 1e-4}},
    {"feVelocity_ft_s_Z", {"v_down_mps", kFt, 1e-4}},
    // 1e-3 deg of attitude and 1e-4 deg/s of rate: far below the tools' own disagreement where
    // they disagree (degrees, in the tumbling cases) and at their printing precision elsewhere.
    {"eulerAngle_deg_Roll", {"roll_deg", 1.0, 1e-3, true}},
    {"eulerAngle_deg_Pitch", {"pitch_deg", 1.0, 1e-3, true}},
    {"eulerAngle_deg_Yaw", {"yaw_deg", 1.0, 1e-3, true}},
    {"bodyAngularRateWrtEi_deg_s_Roll", {"p_dps", 1.0, 1e-4}},
    {"bodyAngularRateWrtEi_deg_s_Pitch", {"q_dps", 1.0, 1e-4}},
    {"bodyAngularRateWrtEi_deg_s_Yaw", {"r_dps", 1.0, 1e-4}},
    // 1e-6 ft/s^2 (3e-8 relative): J2 gravitation is a closed formula.
    {"localGravity_ft_s2", {"gravity_mps2", kFt, 1e-6}},
    // Atmosphere and air data: 2e-6 relative, the level at which the tools' own constants differ
    // (one implies R = 287.05242, 2.3e-6 below the standard's, in both p / (rho T) and a^2 / T).
    {"speedOfSound_ft_s", {"speed_of_sound_mps", kFt, 0.0, false, 2e-6}},
    {"airDensity_slug_ft3", {"density_kgpm3", kSlugPerFt3, 0.0, false, 2e-6}},
    {"ambientPressure_lbf_ft2", {"pressure_pa", kPsf, 0.0, false, 2e-6}},
    {"ambientTemperature_dgR", {"temperature_K", 5.0 / 9.0, 1e-4}},
    {"mach", {"mach", 1.0, 0.0, false, 2e-6}},
    {"dynamicPressure_lbf_ft2", {"qbar_pa", kPsf, 0.0, false, 2e-6}},
    {"trueAirspeed_nmi_h", {"airspeed_mps", kKnot, 1e-3}},
};

struct Sample {
  double time;
  std::string variable;
  double mean;
  std::vector<double> sims;  // the tools that output the variable
};

std::vector<Sample> read_samples(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::vector<Sample> out;
  std::string line;
  std::getline(in, line);  // header: time_s,variable,n_sims,mean,min,max,spread,sim_01..sim_06
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> f;
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      f.push_back(cell);
    }
    if (f.size() < 7) {
      continue;
    }
    Sample s{std::stod(f[0]), f[1], f[3].empty() ? NAN : std::stod(f[3]), {}};
    for (size_t i = 7; i < f.size(); ++i) {
      if (!f[i].empty()) {
        s.sims.push_back(std::stod(f[i]));
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

double wrap180(double a) { return std::remainder(a, 360.0); }

// 1716.56 ft lbf/(slug degR) in J/(kg K): the gas constant of several of the NASA tools.
constexpr double kToolsGasConstant = 287.0526;

/// A flown scenario: its log rows keyed by time in ms, and the column index of each name.
struct Log {
  std::map<long, std::vector<double>> rows;
  std::map<std::string, size_t> column;
};

Log fly(const Scenario& scenario) {
  const Model model = build_model(scenario);
  Log log;
  const std::vector<std::string> columns = log_column_names(model);
  for (size_t i = 0; i < columns.size(); ++i) {
    log.column[columns[i]] = i;
  }
  std::vector<double> row(columns.size());
  const SimResult result = simulate(model, model.make_state(scenario.initial), scenario.simulation, {},
                                    [&](const FlightCondition& fc, const StateVector& x) {
                                      fill_log_row(model, fc, x, row.data());
                                      log.rows[std::lround(fc.t * 1000.0)] = row;
                                    });
  EXPECT_EQ(result.reason, StopReason::completed) << result.message;
  return log;
}

struct NescCase {
  const char* id;
  const char* scenario;
};

class NescCheckCase : public ::testing::TestWithParam<NescCase> {};

TEST_P(NescCheckCase, InsideTheEnvelopeOfTheNasaTools) {
  const NescCase c = GetParam();
  const Scenario scenario = load_scenario(std::string(UAVDYN_SOURCE_DIR) + "/examples/nesc/" + c.scenario);
  ASSERT_TRUE(std::holds_alternative<Us1976Params>(scenario.atmosphere));
  Scenario tools_gas = scenario;
  std::get<Us1976Params>(tools_gas.atmosphere).gas_constant = kToolsGasConstant;
  const Log log = fly(scenario);
  const Log log_tools_gas = fly(tools_gas);
  const std::map<std::string, size_t>& col = log.column;

  const std::vector<Sample> samples =
      read_samples(std::string(UAVDYN_TEST_DATA_DIR) + "/nesc/" + c.id + "_samples.csv");
  std::map<std::string, double> worst_excess, worst_from_mean;
  int compared = 0;
  for (const Sample& s : samples) {
    const auto rule_it = kRules.find(s.variable);
    if (rule_it == kRules.end() || s.sims.empty()) {
      continue;
    }
    const VariableRule& rule = rule_it->second;
    const long key = std::lround(s.time * 1000.0);
    ASSERT_TRUE(log.rows.count(key) && log_tools_gas.rows.count(key)) << "no uavdyn sample at t = " << s.time;
    const double ours = log.rows.at(key)[col.at(rule.column)] / rule.scale;
    const double ours_tools_gas = log_tools_gas.rows.at(key)[col.at(rule.column)] / rule.scale;
    const double gas_effect = rule.angle ? std::abs(wrap180(ours - ours_tools_gas)) : std::abs(ours - ours_tools_gas);
    const double tolerance = rule.tolerance + rule.relative * std::abs(ours) + gas_effect;
    // Differences to each tool; inside the envelope means 0 lies between the extremes.
    double lo = 1e300, hi = -1e300;
    for (double v : s.sims) {
      const double d = rule.angle ? wrap180(ours - v) : ours - v;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    const double excess = std::max({0.0, lo, -hi});  // distance outside the envelope
    const double from_mean = rule.angle ? std::abs(wrap180(ours - s.mean)) : std::abs(ours - s.mean);
    worst_excess[s.variable] = std::max(worst_excess[s.variable], excess);
    worst_from_mean[s.variable] = std::max(worst_from_mean[s.variable], from_mean);
    EXPECT_LE(excess, tolerance) << c.id << " t = " << s.time << " s " << s.variable << ": uavdyn "
                                      << ours << ", tools' envelope of differences [" << lo << ", " << hi
                                      << "]";
    ++compared;
  }
  EXPECT_GT(compared, 50);
  // Summary for the notes: worst distance outside the envelope (before the tolerance) and from the
  // tools' mean.
  for (const auto& [name, excess] : worst_excess) {
    std::cout << c.id << " " << name << ": outside envelope " << excess << ", |uavdyn - mean| "
              << worst_from_mean[name] << "\n";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Atmospheric, NescCheckCase,
    ::testing::Values(NescCase{"Atmos_01", "atmos_01_dropped_sphere.yaml"},
                      NescCase{"Atmos_02", "atmos_02_tumbling_brick_no_damping.yaml"},
                      NescCase{"Atmos_03", "atmos_03_tumbling_brick_damping.yaml"},
                      NescCase{"Atmos_04", "atmos_04_dropped_sphere_round_nonrotating.yaml"},
                      NescCase{"Atmos_05", "atmos_05_dropped_sphere_round_rotating.yaml"},
                      NescCase{"Atmos_06", "atmos_06_dropped_sphere_ellipsoidal.yaml"},
                      NescCase{"Atmos_07", "atmos_07_dropped_sphere_steady_wind.yaml"},
                      NescCase{"Atmos_08", "atmos_08_dropped_sphere_wind_shear.yaml"},
                      NescCase{"Atmos_09", "atmos_09_eastward_cannonball.yaml"},
                      NescCase{"Atmos_10", "atmos_10_northward_cannonball.yaml"}),
    [](const ::testing::TestParamInfo<NescCase>& p) { return std::string(p.param.id); });

}  // namespace
}  // namespace uavdyn
