// NASA NESC atmospheric check-cases 11 to 16 (NASA/TM-2015-218675): the F-16 flown from its
// DAVE-ML package (examples/nesc/vehicles/f16.yaml) with its control law as the scenarios'
// `controller` (examples/nesc/atmos_1[1-6]*.yaml). Their comparison with the tools' trajectories
// is the library's (uavdyn/verify/nesc.hpp), run for every case by test_nesc.cpp; this file checks
// what is particular to the F-16: its scenarios, its trim, and the cases' excused samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/assembly/scenario_flight.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/sim/log_columns.hpp"
#include "uavdyn/verify/nesc.hpp"

namespace uavdyn {
namespace {

const VerifyData kSourceData = source_tree_verify_data(UAVDYN_SOURCE_DIR);

std::vector<NescCase> f16_cases() {
  std::vector<NescCase> out;
  for (const NescCase& c : nesc_cases()) {
    if (c.rules == NescRuleSet::f16) out.push_back(c);
  }
  return out;
}

TEST(NescF16, TheEightScenariosLoadWithTheirControlLawAndBuildTheDavemlAirframe) {
  const std::vector<NescCase> cases = f16_cases();
  ASSERT_EQ(cases.size(), 8u);
  for (const NescCase& c : cases) {
    SCOPED_TRACE(c.id);
    const Scenario s = load_scenario(kSourceData.nesc(c.scenario));
    const Model m = build_model(s);
    EXPECT_EQ(m.components().size(), 2u);  // aero and engine, both DAVE-ML
    EXPECT_EQ(m.state_count(), 13);
    EXPECT_NEAR(s.vehicle.mass.mass, 637.1595 * 14.5939029372, 1e-8);
    ASSERT_TRUE(s.controller.has_value());
    ASSERT_TRUE(s.controller->trim.has_value());
    EXPECT_EQ(s.controller->trim->input_a, "trimmedPilotControl_throttle");
    // The closed-loop cases trim first with the SAS and the autopilot off (the documentation's trim).
    EXPECT_EQ(s.controller->trim->first_set.empty(), !c.step_effect);
  }
}

TEST(NescF16, Atmos11TrimsAtTheToolsPitch) {
  Scenario scenario = load_scenario(kSourceData.nesc("atmos_11_f16_trim_subsonic.yaml"));
  const ScenarioFlight flight(scenario);
  ASSERT_TRUE(flight.law_trim().has_value());
  const DavemlTrimResult& trim = *flight.law_trim();
  ASSERT_TRUE(trim.converged) << trim.message;
  const double pitch_deg = trim.pitch * 180.0 / M_PI;
  std::cout << "Atmos_11 trim: pitch " << pitch_deg << " deg, trimmedPilotControl_throttle " << trim.trim_a
            << ", trimmedPilotControl_long " << trim.trim_b << " (" << trim.iterations << " iterations)\n";
  // The tools' trimmed pitch: 2.6403, 2.6387, 2.6433 deg (sims 02, 04, 05; scenarios.json
  // theta_deg_trimmed_sims, the README's "2.639-2.643" rounded); ours must lie in their range.
  EXPECT_GE(pitch_deg, 2.6387);
  EXPECT_LE(pitch_deg, 2.6433);
  // The start is the trim: u_dot, w_dot, q_dot at rest to the trim's tolerance.
  EXPECT_LE(trim.residual_norm, 1e-10);
}

TEST(NescF16, Atmos13p1TrimsTheLawAsFlownAndStartsSteady) {
  // The second stage trims with the SAS and the autopilot on: the LQR's offsets from the file's
  // constant trimmedTheta go into the trim inputs, so that its pitch is the first stage's (the
  // documentation's trim) and the flight does not move before the command at 5 s.
  Scenario scenario = load_scenario(kSourceData.nesc("atmos_13p1_f16_altitude_change.yaml"));
  scenario.simulation.duration = 4.0;
  const ScenarioFlight flight(scenario);
  ASSERT_TRUE(flight.law_trim().has_value() && flight.law_trim()->converged);
  const double pitch0 = flight.law_trim()->pitch;
  EXPECT_GE(pitch0 * 180.0 / M_PI, 2.6387);
  EXPECT_LE(pitch0 * 180.0 / M_PI, 2.6433);
  const auto law = flight.make_controller();
  double h0 = NAN, h_last = NAN;
  const SimResult r = flight.fly(*law, [&](const FlightCondition& fc, const StateVector&) {
    if (std::isnan(h0)) h0 = fc.geo.h;
    h_last = fc.geo.h;
  });
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  // The tools' altitude moves by less than 0.05 ft in the first 4 s (the digest's samples).
  EXPECT_LT(std::abs(h_last - h0), 0.05 * 0.3048);
}

/// The aerodynamic loads at the start, in NESC units, with the law's first commands or with the
/// lateral surfaces at zero.
std::map<std::string, double> loads_at_start(const ScenarioFlight& flight, bool lateral_surfaces) {
  Controls u = flight.law_trim()->controls;
  if (!lateral_surfaces) {
    u.aileron = 0.0;
    u.rudder = 0.0;
  }
  const Model& m = flight.model();
  LogOptions options;
  options.component_forces = true;
  const std::vector<std::string> names = log_column_names(m, options);
  std::vector<double> row(names.size());
  const StateVector& x = flight.start().state;
  fill_log_row(m, m.calc_flight_condition(0.0, x, u), x, row.data(), options);
  std::map<std::string, double> out;
  for (const auto& [variable, rule] : nesc_variable_rules(NescRuleSet::f16)) {
    if (variable.rfind("aero_body", 0) == 0) {
      const auto at = std::find(names.begin(), names.end(), rule.column) - names.begin();
      out[variable] = row[static_cast<std::size_t>(at)] / rule.scale;
    }
  }
  return out;
}

TEST(NescF16, TheToolsLogTheStartsLoadsBeforeTheLawsFirstOutput) {
  // The excused lateral loads at t = 0 (cases 13 to 16): sim 05 starts with uavdyn's body rates
  // (zero relative to the local NED; at the pole the transport rate, -1.764 deg/s of yaw), and its
  // loads at t = 0 are uavdyn's with the lateral surfaces at zero, the first trim's (SAS and
  // autopilot off): it logs them before its law's first output, uavdyn after it. Within the F-16
  // rules' tolerance of the loads (0.1 lbf, 1 ft lbf); with the law's first output they differ by
  // up to 3,580 ft lbf.
  for (const char* file : {"atmos_13p1_f16_altitude_change.yaml", "atmos_15_f16_circle_north_pole.yaml"}) {
    SCOPED_TRACE(file);
    const ScenarioFlight flight(load_scenario(kSourceData.nesc(file)));
    const std::map<std::string, double> trim_surfaces = loads_at_start(flight, false);
    const std::map<std::string, double> law_surfaces = loads_at_start(flight, true);
    const std::string id = std::string(file).find("15") != std::string::npos ? "Atmos_15" : "Atmos_13p1";
    double worst_law = 0.0;
    for (const NescSample& s : read_nesc_samples(kSourceData.reference("nesc/" + id + "_samples.csv"))) {
      if (s.time != 0.0 || !trim_surfaces.count(s.variable)) continue;
      ASSERT_EQ(s.sims.size(), 3u) << s.variable;  // sims 02, 04, 05
      const double sim05 = s.sims[2];
      const double tolerance = nesc_variable_rules(NescRuleSet::f16).at(s.variable).tolerance;
      EXPECT_NEAR(trim_surfaces.at(s.variable), sim05, tolerance) << s.variable;
      worst_law = std::max(worst_law, std::abs(law_surfaces.at(s.variable) - sim05) / tolerance);
      std::cout << id << " t = 0 " << s.variable << ": sim 05 " << sim05 << ", uavdyn with the trim's surfaces "
                << trim_surfaces.at(s.variable) << ", with the law's first output " << law_surfaces.at(s.variable)
                << "\n";
    }
    EXPECT_GT(worst_law, 10.0);  // the law's first output is what puts them outside
  }
}

TEST(NescF16, TheToolsAirspeedMovesBeforeTheFirstCommandAndUavdynsHoldsItsStart) {
  // The excused airspeed-hold samples (cases 13 to 16): before 13p2's command (t = 5 s) each
  // tool's flight has left its own start (sim 05's true airspeed falls 0.0017 kt, 5e-6, in its
  // first 0.2 s; sim 04's dynamic pressure 0.13 lbf/ft^2), while uavdyn's starts at its law's
  // equilibrium (the two-stage trim) and holds the start's airspeed, sim 05's at t = 0. After the
  // command uavdyn stays above sim 05 by that fall.
  const ScenarioFlight flight(load_scenario(kSourceData.nesc("atmos_13p2_f16_airspeed_change.yaml")));
  const auto law = flight.make_controller();
  const double kt_per_mps = 1.0 / nesc_variable_rules(NescRuleSet::f16).at("trueAirspeed_nmi_h").scale;
  std::map<int, double> uavdyn_kt;  // at the 1 Hz samples
  const SimResult r = flight.fly(*law, [&](const FlightCondition& fc, const StateVector&) {
    uavdyn_kt[static_cast<int>(std::lround(fc.t))] = fc.air.airspeed * kt_per_mps;
  });
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  std::map<int, double> sim05_kt, sim04_psf;
  for (const NescSample& s : read_nesc_samples(kSourceData.reference("nesc/Atmos_13p2_samples.csv"))) {
    const int t = static_cast<int>(std::lround(s.time));
    if (s.variable == "trueAirspeed_nmi_h" && s.sims.size() == 2) sim05_kt[t] = s.sims[1];        // sims 02, 05
    if (s.variable == "dynamicPressure_lbf_ft2" && s.sims.size() == 2) sim04_psf[t] = s.sims[0];  // 04, 05
  }
  ASSERT_TRUE(sim05_kt.count(0) && sim05_kt.count(5) && sim05_kt.count(20) && sim04_psf.count(0) && sim04_psf.count(5));
  const double fall = sim05_kt.at(0) - sim05_kt.at(5);
  std::ostringstream line;
  line.precision(9);
  line << "Atmos_13p2 true airspeed (kt): uavdyn " << uavdyn_kt.at(0) << " at 0 s, " << uavdyn_kt.at(5) << " at 5 s, "
       << uavdyn_kt.at(20) << " at 20 s; sim 05 " << sim05_kt.at(0) << ", " << sim05_kt.at(5) << ", " << sim05_kt.at(20)
       << "; sim 04's dynamic pressure " << sim04_psf.at(0) << " -> " << sim04_psf.at(5) << " lbf/ft^2\n";
  std::cout << line.str();
  EXPECT_NEAR(uavdyn_kt.at(0), sim05_kt.at(0), 1e-4);           // the same start
  EXPECT_GT(fall, 1e-3);                                        // sim 05 moved before the command
  EXPECT_LT(sim04_psf.at(5) - sim04_psf.at(0), -0.1);           // and so did sim 04
  EXPECT_NEAR(uavdyn_kt.at(5), uavdyn_kt.at(0), 1e-5);          // uavdyn did not
  EXPECT_NEAR(uavdyn_kt.at(20) - sim05_kt.at(20), fall, 2e-4);  // the excused offset is that fall
}

TEST(NescF16, ExcusesNameComparedVariablesAndSpareTheOpenLoopCases) {
  for (const NescCase& c : f16_cases()) {
    SCOPED_TRACE(c.id);
    const auto& rules = nesc_variable_rules(c.rules);
    for (const NescExcuse& e : c.excuses) {
      EXPECT_TRUE(e.variable == "aero_body" || rules.count(e.variable) > 0) << e.variable;
      EXPECT_FALSE(e.reason.empty());
      EXPECT_LE(e.from_s, e.to_s);
    }
    // Cases 11 and 12 (SAS and autopilot off) are held to the envelope everywhere.
    EXPECT_EQ(c.excuses.empty(), !c.step_effect);
  }
}

}  // namespace
}  // namespace uavdyn
