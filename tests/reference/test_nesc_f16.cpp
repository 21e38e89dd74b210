// NASA NESC atmospheric check-cases 11 to 16 (NASA/TM-2015-218675): the F-16 flown from its
// DAVE-ML package (examples/nesc/vehicles/f16.yaml) in the scenarios of examples/nesc/, compared
// with the tools' trajectories through tests/data/nesc/Atmos_NN_samples.csv (copies of
// ../shared/refdata/nesc_checkcases/samples/) by the rules of tests/support/nesc_compare.hpp:
// inside the envelope of the tools, widened by a per-variable tolerance with its reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <variant>

#include "nesc_compare.hpp"
#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/io/daveml_file.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/loop/daveml_controller.hpp"
#include "uavdyn/sim/log_columns.hpp"
#include "uavdyn/sim/simulator.hpp"

namespace uavdyn {
namespace {

using namespace test::nesc;

// Tolerances (NESC units) and why. The F-16 cases are flown with RK4 at 0.01 s; where the tools
// agree to printing precision the tolerance is the effect of that step (checked by halving it).
const std::map<std::string, VariableRule> kRules = {
    {"altitudeMsl_ft", {"h_m", kFt, 1e-2}},
    {"latitude_deg", {"lat_deg", 1.0, 1e-7}},
    {"longitude_deg", {"lon_deg", 1.0, 1e-7}},
    {"feVelocity_ft_s_X", {"v_north_mps", kFt, 1e-3}},
    {"feVelocity_ft_s_Y", {"v_east_mps", kFt, 1e-3}},
    {"feVelocity_ft_s_Z", {"v_down_mps", kFt, 1e-3}},
    {"eulerAngle_deg_Roll", {"roll_deg", 1.0, 1e-3, true}},
    {"eulerAngle_deg_Pitch", {"pitch_deg", 1.0, 1e-3, true}},
    {"eulerAngle_deg_Yaw", {"yaw_deg", 1.0, 1e-3, true}},
    {"bodyAngularRateWrtEi_deg_s_Roll", {"p_dps", 1.0, 1e-4}},
    {"bodyAngularRateWrtEi_deg_s_Pitch", {"q_dps", 1.0, 1e-4}},
    {"bodyAngularRateWrtEi_deg_s_Yaw", {"r_dps", 1.0, 1e-4}},
    {"localGravity_ft_s2", {"gravity_mps2", kFt, 1e-6}},
    {"speedOfSound_ft_s", {"speed_of_sound_mps", kFt, 0.0, false, 2e-6}},
    {"airDensity_slug_ft3", {"density_kgpm3", kSlugPerFt3, 0.0, false, 2e-6}},
    {"ambientPressure_lbf_ft2", {"pressure_pa", kPsf, 0.0, false, 2e-6}},
    {"ambientTemperature_dgR", {"temperature_K", 5.0 / 9.0, 1e-4}},
    {"mach", {"mach", 1.0, 0.0, false, 2e-6}},
    {"dynamicPressure_lbf_ft2", {"qbar_pa", kPsf, 0.0, false, 2e-6}},
    {"trueAirspeed_nmi_h", {"airspeed_mps", kKnot, 1e-3}},
    {"aero_bodyForce_lbf_X", {"Fx_aero_N", kLbf, 1e-1}},
    {"aero_bodyForce_lbf_Y", {"Fy_aero_N", kLbf, 1e-1}},
    {"aero_bodyForce_lbf_Z", {"Fz_aero_N", kLbf, 1e-1}},
    {"aero_bodyMoment_ftlbf_L", {"Mx_aero_Nm", kLbf* kFt, 1.0}},
    {"aero_bodyMoment_ftlbf_M", {"My_aero_Nm", kLbf* kFt, 1.0}},
    {"aero_bodyMoment_ftlbf_N", {"Mz_aero_Nm", kLbf* kFt, 1.0}},
    {"altitudeRateWrtMsl_ft_min", {"v_down_mps", -kFt / 60.0, 1e-1}},
};

Scenario load(const char* file) { return load_scenario(std::string(UAVDYN_SOURCE_DIR) + "/examples/nesc/" + file); }

const std::string kF16 = std::string(UAVDYN_TEST_DATA_DIR) + "/nesc/F16_S119/";

/// How a case flies the F-16's control law: the file, its settings and its command steps.
struct LawSetup {
  const char* file = "F16_control.dml";
  std::vector<std::pair<std::string, double>> set;
  std::vector<DavemlCommandStep> commands;
};

/// The law of case 11 (SAS and autopilot off) with the commands at the trim.
LawSetup open_loop() {
  return {"F16_control.dml",
          {{"stabilityAugmentationOn_disc", 0},
           {"autopilotOn_disc", 0},
           {"equivalentAirspeedCommand", 287.8},
           {"altitudeMslCommand", 10013},
           {"lateralDeviationError", 0},
           {"trueBaseCourseCommand", 45},
           {"pilotControl_throttle", 0},
           {"pilotControl_long", 0},
           {"pilotControl_lat", 0},
           {"pilotControl_yaw", 0}},
          {}};
}

struct Flown {
  Log log;
  DavemlTrimResult trim;
};

/// Trims the scenario's initial condition with the law's own trim variables (SAS and autopilot
/// off), then flies it with the law of `setup` in the loop, its trim variables at the trim's.
Flown fly(const Scenario& scenario, const LawSetup& setup) {
  const Model model = build_model(scenario);
  auto law_model = std::make_shared<const DavemlModel>(load_daveml(kF16 + setup.file));
  DavemlControllerParams trim_params;
  trim_params.model = law_model;
  trim_params.set = open_loop().set;
  if (std::string(setup.file) == "F16_gnc.dml") {
    trim_params.set.erase(
        std::remove_if(
            trim_params.set.begin(), trim_params.set.end(),
            [](const auto& kv) { return kv.first == "lateralDeviationError" || kv.first == "trueBaseCourseCommand"; }),
        trim_params.set.end());
  }
  DavemlController trim_law(trim_params);
  const int throttle = trim_law.find_input("trimmedPilotControl_throttle");
  const int stick = trim_law.find_input("trimmedPilotControl_long");
  Flown out;
  out.trim = trim_daveml(model, trim_law, scenario.initial, throttle, stick);
  EXPECT_TRUE(out.trim.converged) << out.trim.message;

  DavemlControllerParams params;
  params.model = law_model;
  params.set = setup.set;
  params.set.emplace_back("trimmedPilotControl_throttle", out.trim.trim_a);
  params.set.emplace_back("trimmedPilotControl_long", out.trim.trim_b);
  params.commands = setup.commands;
  params.initial_controls = out.trim.controls;
  DavemlController law(params);

  LogOptions options;
  options.component_forces = true;  // the aerodynamic force and moment are compared
  const std::vector<std::string> columns = log_column_names(model, options);
  for (size_t i = 0; i < columns.size(); ++i) {
    out.log.column[columns[i]] = i;
  }
  std::vector<double> row(columns.size());
  const SimResult result =
      simulate(model, out.trim.state, scenario.simulation, law, [&](const FlightCondition& fc, const StateVector& x) {
        fill_log_row(model, fc, x, row.data(), options);
        out.log.rows[std::lround(fc.t * 1000.0)] = row;
      });
  EXPECT_EQ(result.reason, StopReason::completed) << result.message;
  return out;
}

Scenario with_tools_gas(Scenario s) {
  std::get<Us1976Params>(s.atmosphere).gas_constant = kToolsGasConstant;
  return s;
}

TEST(NescF16, Atmos11TrimsAtTheToolsPitch) {
  Scenario scenario = load("atmos_11_f16_trim_subsonic.yaml");
  scenario.simulation.duration = 0.1;
  const Flown f = fly(scenario, open_loop());
  ASSERT_TRUE(f.trim.converged) << f.trim.message;
  const double pitch_deg = f.trim.pitch * 180.0 / M_PI;
  std::cout << "Atmos_11 trim: pitch " << pitch_deg << " deg, trimmedPilotControl_throttle " << f.trim.trim_a
            << ", trimmedPilotControl_long " << f.trim.trim_b << " (" << f.trim.iterations << " iterations)\n";
  // The tools' trimmed pitch: 2.6403, 2.6387, 2.6433 deg (sims 02, 04, 05; scenarios.json
  // theta_deg_trimmed_sims, the README's "2.639-2.643" rounded); ours must lie in their range.
  EXPECT_GE(pitch_deg, 2.6387);
  EXPECT_LE(pitch_deg, 2.6433);
}

struct F16Case {
  const char* id;
  const char* scenario;
  LawSetup (*law)();
};
class NescF16Case : public ::testing::TestWithParam<F16Case> {};

TEST_P(NescF16Case, InsideTheEnvelopeOfTheNasaTools) {
  const F16Case c = GetParam();
  const Scenario scenario = load(c.scenario);
  const Flown f = fly(scenario, c.law());
  const Flown f_tools_gas = fly(with_tools_gas(scenario), c.law());
  const Worst w =
      compare_with_tools(c.id, read_samples(std::string(UAVDYN_TEST_DATA_DIR) + "/nesc/" + c.id + "_samples.csv"),
                         f.log, f_tools_gas.log, kRules);
  EXPECT_GT(w.compared, 100);
}

INSTANTIATE_TEST_SUITE_P(F16, NescF16Case,
                         ::testing::Values(F16Case{"Atmos_11", "atmos_11_f16_trim_subsonic.yaml", open_loop}),
                         [](const ::testing::TestParamInfo<F16Case>& p) { return std::string(p.param.id); });

}  // namespace
}  // namespace uavdyn
