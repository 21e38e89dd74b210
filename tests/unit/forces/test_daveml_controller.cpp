// Tests of the DAVE-ML controller (uavdyn/loop/daveml_controller.hpp) on the NESC F-16's
// F16_control.dml: its outputs against the file's own equations evaluated by hand (el = -25 stick,
// PWR = 100 throttle, the LQR gains of the file), the unit conversions at the boundary, the
// command steps, the sample-and-hold, no allocation in update, and the parameter messages.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "allocation_counter.hpp"
#include "config_error.hpp"
#include "flight_condition_builder.hpp"
#include "uavdyn/io/daveml_file.hpp"
#include "uavdyn/loop/daveml_controller.hpp"
#include "uavdyn/math/euler.hpp"

namespace uavdyn {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kFt = 0.3048;
constexpr double kKnot = 1852.0 / 3600.0;

std::shared_ptr<const DavemlModel> control_law() {
  return std::make_shared<const DavemlModel>(
      load_daveml(std::string(UAVDYN_SOURCE_DIR) + "/examples/nesc/vehicles/F16_S119/F16_control.dml"));
}

DavemlControllerParams open_loop(double sas = 0, double ap = 0) {
  DavemlControllerParams p;
  p.model = control_law();
  p.set = {{"stabilityAugmentationOn_disc", sas},
           {"autopilotOn_disc", ap},
           {"equivalentAirspeedCommand", 287.8},
           {"altitudeMslCommand", 10013},
           {"lateralDeviationError", 0},
           {"trueBaseCourseCommand", 45},
           {"pilotControl_throttle", 0},
           {"pilotControl_long", 0},
           {"pilotControl_lat", 0},
           {"pilotControl_yaw", 0},
           {"trimmedPilotControl_throttle", 0.2},
           {"trimmedPilotControl_long", 0.1}};
  return p;
}

/// A level flight condition at 10013 ft, heading 45 deg.
FlightCondition level(double pitch_deg, double q_radps = 0.0) {
  FlightCondition fc = test::make_flight_condition(172.42, pitch_deg * kDeg, 0.0, Vec3::Zero(), 0, 0, 0, 0.0, 0.904);
  fc.geo.h = 10013 * kFt;
  fc.R_NB = calc_R_NB_from_euler({0.0, pitch_deg * kDeg, 45 * kDeg});
  fc.w_IB_B = Vec3(0.0, q_radps, 0.0);
  return fc;
}

TEST(DavemlController, WithSasOffTheCommandsAreTheTrimSticks) {
  DavemlController law(open_loop());
  const Controls u = law.calc_controls(0.0, level(3.0));
  EXPECT_NEAR(u.elevator, -25.0 * 0.1 * kDeg, 1e-15);  // el = -25 deg per unit stick
  EXPECT_NEAR(u.throttle, 0.2, 1e-15);                 // PWR = 100 throttle pct = 0.2
  EXPECT_EQ(u.aileron, 0.0);
  EXPECT_EQ(u.rudder, 0.0);
}

TEST(DavemlController, SasActsOnPitchRateWithTheFilesGain) {
  // With the SAS on and everything at the file's trim but q, the stick is longStkTrim -
  // longLQR13 q (s/rad; 10.113432224566077), the elevator -25 deg per unit: the feedback reaches
  // the law in rad/s (its unit), through the conversion at the boundary.
  DavemlControllerParams p = open_loop(1, 0);
  DavemlController law(p);
  const double q = 0.01;  // rad/s
  FlightCondition fc = level(2.653813535191715, q);
  fc.air.alpha = 2.653813535191715 * kDeg;
  // KEAS = the file's trimmedKEAS, the reference of the SAS with the autopilot off
  fc.atmosphere.density = 1.225 * std::pow(287.8088596053291 * kKnot / fc.air.airspeed, 2);
  const Controls u = law.calc_controls(0.0, fc);
  EXPECT_NEAR(u.elevator, -25.0 * (0.1 - 10.113432224566077 * q) * kDeg, 1e-9);
}

TEST(DavemlController, CommandStepsAndTheHold) {
  DavemlControllerParams p = open_loop();
  p.commands = {{2.0, "trimmedPilotControl_long", 0.3}};
  p.period_s = 0.5;
  DavemlController law(p);
  const FlightCondition fc = level(3.0);
  const StateVector x;
  ControllerInput in{0.0, &x, &fc};
  law.reset(in);
  Controls u;
  for (double t : {0.0, 0.25, 0.5, 1.9}) {
    in.t = t;
    law.update(in, u);
    EXPECT_NEAR(u.elevator, -2.5 * kDeg, 1e-15) << t;
  }
  in.t = 2.0;
  law.update(in, u);
  EXPECT_NEAR(u.elevator, -7.5 * kDeg, 1e-15);
}

TEST(DavemlController, UpdateAllocatesNothing) {
  DavemlController law(open_loop(1, 1));
  const FlightCondition fc = level(3.0, 0.01);
  const StateVector x;
  ControllerInput in{0.0, &x, &fc};
  law.reset(in);
  Controls u;
  test::start_counting_allocations();
  for (int i = 0; i < 100; ++i) {
    in.t = 0.01 * i;
    law.update(in, u);
  }
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  EXPECT_TRUE(std::isfinite(u.elevator + u.throttle + u.aileron + u.rudder));
}

TEST(DavemlController, Messages) {
  DavemlControllerParams none;
  EXPECT_EQ(test::config_error_of([&] { DavemlController c(none); }), "controller.file: a DAVE-ML model is required");
  DavemlControllerParams p = open_loop();
  p.set.pop_back();
  p.set.push_back({"trimedPilotControl_long", 0.1});
  EXPECT_NE(test::config_error_of([&] { DavemlController c(p); }).find("did you mean 'trimmedPilotControl_long'"),
            std::string::npos);
  p = open_loop();
  p.set.push_back({"el", 1});
  EXPECT_NE(test::config_error_of([&] { DavemlController c(p); }).find("the model computes this variable"),
            std::string::npos);
  p = open_loop();
  p.set.push_back({"angleOfAttack", 1});
  EXPECT_NE(test::config_error_of([&] { DavemlController c(p); }).find("fed back from the flight condition"),
            std::string::npos);
  p = open_loop();
  p.set[0].second = NAN;
  EXPECT_NE(test::config_error_of([&] { DavemlController c(p); }).find("must be finite"), std::string::npos);
  p = open_loop();
  p.set.erase(p.set.begin() + 3);  // altitudeMslCommand: no default
  EXPECT_NE(test::config_error_of([&] { DavemlController c(p); }).find("input 'altCmd' (altitudeMslCommand"),
            std::string::npos);
  p = open_loop();
  p.period_s = -1;
  EXPECT_EQ(test::config_error_of([&] { DavemlController c(p); }), "controller.period_s = -1: must be finite and >= 0");
  p = open_loop();
  p.commands = {{-1.0, "altitudeMslCommand", 1}};
  EXPECT_EQ(test::config_error_of([&] { DavemlController c(p); }),
            "controller.commands[0].t_s = -1: must be finite and >= 0");
}

}  // namespace
}  // namespace uavdyn
