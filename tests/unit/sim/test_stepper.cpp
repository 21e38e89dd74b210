// Tests of uavdyn/sim/stepper.hpp. The independent reference is simulate() with integrator rk4:
// the stepper must take the same RK4 steps (rk4_step, then normalize_attitude) with the controls
// held over each step (and, with turbulence, the same seeded noise per step), so with steps that
// simulate() does not shorten (a power-of-two step that divides the output interval, both exact
// in binary) the states are bit-identical, and the stop rules give the same time, state and
// message. Plus: a step does not allocate, and bad settings, states, times and controls are
// ConfigErrors that name the value and leave the stepper as it was (issue 13, class 3).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "uavdyn/assembly/build_model.hpp"
#include "config_error.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/control_system.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_start.hpp"
#include "uavdyn/sim/control_timeline.hpp"
#include "uavdyn/sim/simulator.hpp"
#include "uavdyn/sim/stepper.hpp"

namespace uavdyn {
namespace {

namespace fs = std::filesystem;

// Steps that simulate() takes unchanged: h = 1/64 s and samples every 1/8 s are exact binary
// fractions, so t + h lands on every output time exactly and no step is shortened.
constexpr double kStep = 1.0 / 64.0;
constexpr double kOutputInterval = 1.0 / 8.0;
constexpr int kStepsPerSample = 8;

std::string nesc(const std::string& name) {
  return (fs::path(UAVDYN_SOURCE_DIR) / "examples" / "nesc" / name).string();
}

/// A force that follows the controls, so that holding them over a step matters: thrust along x_B
/// of 40 N per unit throttle, a pitching moment of 2 N m per rad of elevator and a rolling moment
/// of 1 N m per rad of aileron.
class ControlForce final : public ForceComponent {
 public:
  std::string_view name() const override { return "control_force"; }
  Wrench calc_wrench(const FlightCondition&, const Controls& u, const StateVector&) const override {
    Wrench w;
    w.F_B.x() = 40.0 * u.throttle;
    w.M_B.x() = 1.0 * u.aileron;
    w.M_B.y() = 2.0 * u.elevator;
    return w;
  }
};

/// A force that is zero until t_bad, then NaN.
class NanAfter final : public ForceComponent {
 public:
  explicit NanAfter(double t_bad) : t_bad_(t_bad) {}
  std::string_view name() const override { return "nan_after"; }
  Wrench calc_wrench(const FlightCondition& fc, const Controls&, const StateVector&) const override {
    Wrench w;
    if (fc.t >= t_bad_) {
      w.F_B.x() = std::numeric_limits<double>::quiet_NaN();
    }
    return w;
  }

 private:
  double t_bad_;
};

/// Flat Earth, constant gravity, US 1976, with the given components and a 2 kg body.
Model flat_model(std::vector<std::unique_ptr<ForceComponent>> components) {
  MassProperties mass;
  mass.mass = 2.0;
  mass.I_Bo_B = Vec3(0.1, 0.2, 0.25).asDiagonal();
  const Environment env;  // flat, constant g = 9.80665 m/s^2, US 1976, calm
  return Model(RigidBody(mass), env, std::move(components));
}

StateVector launch(const Model& model, double h0, const Vec3& v_N, const Vec3& w_B = Vec3::Zero()) {
  InitialCondition ic;
  ic.p_NoBo_N = Vec3(0.0, 0.0, -h0);
  ic.velocity_kind = InitialCondition::Velocity::ned;
  ic.v_NB_N = v_N;
  ic.euler = EulerAngles{0.1, 0.2, 0.3};
  ic.w_B = w_B;
  return model.make_state(ic);
}

SimSettings rk4_settings(double duration) {
  SimSettings s;
  s.integrator = IntegratorKind::rk4;
  s.step = kStep;
  s.output_interval = kOutputInterval;
  s.duration = duration;
  return s;
}

struct Sample {
  double t;
  StateVector x;
  double airspeed;
  double throttle;  ///< effective throttle in the logged flight condition
};

std::vector<Sample> record(const Model& model, const StateVector& x0, const SimSettings& s,
                           const ControlSchedule& controls, SimResult& result) {
  std::vector<Sample> out;
  result = simulate(model, x0, s, controls, [&](const FlightCondition& fc, const StateVector& x) {
    out.push_back({fc.t, x, fc.air.airspeed, fc.deflections.throttle});
  });
  return out;
}

void expect_same_state(const StateVector& a, const StateVector& b, const std::string& where) {
  ASSERT_EQ(a.size(), b.size()) << where;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i], b[i]) << where << ", state " << i;  // bit-identical: the same operations
  }
}

TEST(Stepper, SameStepsAsSimulateGiveBitIdenticalStatesOnTheTumblingBrick) {
  // NESC Atmos_03: rotating WGS-84 Earth, J2, US 1976, a tumbling brick with rate damping, so
  // every block of the state (ECEF position, velocity, quaternion, rates) changes.
  Scenario sc = load_scenario(nesc("atmos_03_tumbling_brick_damping.yaml"));
  sc.simulation = rk4_settings(3.0);
  const Model model = build_model(sc);
  const StateVector x0 = model.make_state(sc.initial);
  SimResult r;
  const std::vector<Sample> ref = record(model, x0, sc.simulation, {}, r);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  ASSERT_EQ(ref.size(), 25u);  // 0, 1/8, ..., 3 s

  Stepper stepper(model, x0, StepperSettings::from(sc.simulation));
  expect_same_state(stepper.x(), ref[0].x, "t = 0");
  for (size_t k = 1; k < ref.size(); ++k) {
    for (int i = 0; i < kStepsPerSample; ++i) {
      ASSERT_TRUE(stepper.step()) << stepper.message();
    }
    ASSERT_EQ(stepper.t(), ref[k].t);
    expect_same_state(stepper.x(), ref[k].x, "sample " + std::to_string(k));
    EXPECT_EQ(stepper.flight_condition().air.airspeed, ref[k].airspeed) << "sample " << k;
    EXPECT_EQ(stepper.flight_condition().t, ref[k].t);
  }
  EXPECT_EQ(stepper.steps(), r.steps);
  EXPECT_FALSE(stepper.stopped());
}

TEST(Stepper, TheAerosondeInTurbulenceWithADoubletMatchesSimulateBitForBit) {
  // The full model: Beard & McLain aerodynamics, motor and propeller, actuators with lag (extra
  // states), Dryden turbulence (filter states, seeded noise drawn per step) and the scenario's
  // control timeline (a doublet at 5 s, here moved into the run).
  Scenario sc = load_scenario((fs::path(UAVDYN_SOURCE_DIR) / "examples" / "aerosonde" /
                               "doublet_in_turbulence.yaml").string());
  sc.simulation = [&] {
    SimSettings s = rk4_settings(3.0);
    s.seed = sc.simulation.seed;
    return s;
  }();
  ASSERT_FALSE(sc.controls.events.empty());
  sc.controls.events[0].start = 1.0;
  const Model model = build_model(sc);
  ASSERT_TRUE(model.has_turbulence());
  const ScenarioStart start = make_scenario_start(sc, model);  // the scenario starts from a trim
  const ControlTimeline timeline(start.controls);
  const StateVector x0 = start.state;
  SimResult r;
  const std::vector<Sample> ref = record(model, x0, sc.simulation, timeline, r);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;

  Stepper stepper(model, x0, StepperSettings::from(sc.simulation));
  const auto fly = [&] {
    for (size_t k = 1; k < ref.size(); ++k) {
      for (int i = 0; i < kStepsPerSample; ++i) {
        stepper.set_controls(timeline.at(stepper.t()));
        ASSERT_TRUE(stepper.step()) << stepper.message();
      }
      expect_same_state(stepper.x(), ref[k].x, "sample " + std::to_string(k));
      EXPECT_EQ(stepper.flight_condition().air.airspeed, ref[k].airspeed) << "sample " << k;
    }
  };
  fly();
  // The gusts act (the turbulence filter states moved) ...
  EXPECT_NE(stepper.x()[model.turbulence_offset()], 0.0);
  // ... and reset() restarts the noise stream: the same run again.
  stepper.reset(x0);
  fly();
}

TEST(Stepper, ControlsHeldOverEachStepMatchAControlScheduleBitForBit) {
  std::vector<std::unique_ptr<ForceComponent>> comps;
  comps.push_back(std::make_unique<ControlForce>());
  const Model model = flat_model(std::move(comps));
  const StateVector x0 = launch(model, 1000.0, Vec3(20.0, 0.0, 0.0), Vec3(0.1, -0.2, 0.3));
  // simulate() asks the schedule at the start of every step: the stepper's caller sets the same
  // value before each step.
  const ControlSchedule schedule = [](double t) {
    Controls u;
    u.throttle = 0.5 + 0.5 * std::sin(3.0 * t);
    u.elevator = 0.1 * std::cos(2.0 * t);
    u.aileron = t < 1.0 ? 0.05 : -0.05;
    return u;
  };
  const SimSettings s = rk4_settings(2.0);
  SimResult r;
  const std::vector<Sample> ref = record(model, x0, s, schedule, r);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;

  Stepper stepper(model, x0, StepperSettings::from(s));
  for (size_t k = 1; k < ref.size(); ++k) {
    for (int i = 0; i < kStepsPerSample; ++i) {
      stepper.set_controls(schedule(stepper.t()));
      ASSERT_TRUE(stepper.step());
    }
    expect_same_state(stepper.x(), ref[k].x, "sample " + std::to_string(k));
    EXPECT_EQ(stepper.flight_condition().deflections.throttle, ref[k].throttle) << "sample " << k;
  }
  // The controls do act: without them the state differs.
  Stepper free(model, x0, StepperSettings::from(s));
  free.step_many(static_cast<long>(2.0 / kStep));
  EXPECT_NE(free.x()[0], stepper.x()[0]);
}

TEST(Stepper, GroundStopAtTheSameTimeStateAndMessageAsSimulate) {
  const Model model = flat_model({});
  const StateVector x0 = launch(model, 12.0, Vec3(15.0, 2.0, -4.0));
  const SimSettings s = rk4_settings(10.0);
  SimResult r;
  const std::vector<Sample> ref = record(model, x0, s, {}, r);
  ASSERT_EQ(r.reason, StopReason::ground) << r.message;

  Stepper stepper(model, x0, StepperSettings::from(s));
  long n = 0;
  while (stepper.step()) {
    ++n;
  }
  EXPECT_TRUE(stepper.stopped());
  EXPECT_EQ(stepper.reason(), StopReason::ground);
  EXPECT_EQ(stepper.message(), r.message);
  EXPECT_EQ(stepper.t(), r.t_end);
  EXPECT_EQ(stepper.steps(), r.steps);
  EXPECT_EQ(stepper.steps(), n + 1);  // the step that reached the ground counts
  expect_same_state(stepper.x(), ref.back().x, "ground");
  EXPECT_LT(std::abs(stepper.flight_condition().geo.h), 1e-6);
  // A stopped run stays put.
  const StateVector x_end = stepper.x();
  EXPECT_FALSE(stepper.step());
  EXPECT_EQ(stepper.step_many(10), 0);
  expect_same_state(stepper.x(), x_end, "after the stop");
  // reset() starts again.
  stepper.reset(x0);
  EXPECT_FALSE(stepper.stopped());
  EXPECT_TRUE(stepper.message().empty());
  EXPECT_EQ(stepper.t(), 0.0);
  EXPECT_EQ(stepper.steps(), 0);
  EXPECT_TRUE(stepper.step());
  expect_same_state(stepper.x(), [&] {
    Stepper fresh(model, x0, StepperSettings::from(s));
    fresh.step();
    return fresh.x();
  }(), "after reset");
}

TEST(Stepper, GroundStopCanBeSwitchedOffOrMoved) {
  const Model model = flat_model({});
  const StateVector x0 = launch(model, 12.0, Vec3::Zero());
  StepperSettings off;
  off.step = kStep;
  off.stop_at_ground = false;
  Stepper free_fall(model, x0, off);
  EXPECT_EQ(free_fall.step_many(200), 200);  // 3.1 s: about 35 m below the ground
  EXPECT_LT(free_fall.flight_condition().geo.h, -20.0);

  StepperSettings high = off;
  high.stop_at_ground = true;
  high.ground_height = 7.0;
  Stepper stepper(model, x0, high);
  stepper.step_many(1000);
  EXPECT_EQ(stepper.reason(), StopReason::ground);
  EXPECT_NEAR(stepper.flight_condition().geo.h, 7.0, 1e-6);
  // h = 12 - g t^2 / 2 = 7
  EXPECT_NEAR(stepper.t(), std::sqrt(2.0 * 5.0 / 9.80665), 1e-6);
}

TEST(Stepper, NonFiniteStopKeepsTheStartOfTheStepAndSaysWhatSimulateSays) {
  const auto make = [] {
    std::vector<std::unique_ptr<ForceComponent>> comps;
    comps.push_back(std::make_unique<NanAfter>(1.0));
    return flat_model(std::move(comps));
  };
  const Model model = make();
  const StateVector x0 = launch(model, 1000.0, Vec3(10.0, 0.0, 0.0));
  const SimSettings s = rk4_settings(5.0);
  SimResult r;
  const std::vector<Sample> ref = record(model, x0, s, {}, r);
  ASSERT_EQ(r.reason, StopReason::nonfinite) << r.message;

  Stepper stepper(model, x0, StepperSettings::from(s));
  stepper.step_many(1000);
  EXPECT_EQ(stepper.reason(), StopReason::nonfinite);
  EXPECT_EQ(stepper.message(), r.message);
  EXPECT_EQ(stepper.t(), ref.back().t);  // simulate() logs the last good state at the end
  expect_same_state(stepper.x(), ref.back().x, "last good state");
  EXPECT_TRUE(stepper.x().allFinite());
}

TEST(Stepper, LeavingTheAtmosphereStopsLikeSimulate) {
  const Model model = flat_model({});
  const StateVector x0 = launch(model, 85'900.0, Vec3(0.0, 0.0, -200.0));
  const SimSettings s = rk4_settings(10.0);
  SimResult r;
  const std::vector<Sample> ref = record(model, x0, s, {}, r);
  ASSERT_EQ(r.reason, StopReason::atmosphere_range) << r.message;

  Stepper stepper(model, x0, StepperSettings::from(s));
  stepper.step_many(10'000);
  EXPECT_EQ(stepper.reason(), StopReason::atmosphere_range);
  EXPECT_EQ(stepper.message(), r.message);
  EXPECT_EQ(stepper.t(), r.t_end);
  expect_same_state(stepper.x(), ref.back().x, "out of the atmosphere");
}

TEST(Stepper, AStepDoesNotAllocate) {
  Scenario sc = load_scenario(nesc("atmos_03_tumbling_brick_damping.yaml"));
  const Model model = build_model(sc);
  Stepper stepper(model, model.make_state(sc.initial), StepperSettings::from(sc.simulation));
  Controls u;
  u.throttle = 0.3;
  stepper.step();  // warm up
  test::start_counting_allocations();
  for (int i = 0; i < 200; ++i) {
    stepper.set_controls(u);
    stepper.step();
  }
  const long allocations = test::stop_counting_allocations();
  EXPECT_EQ(allocations, 0);
  EXPECT_FALSE(stepper.stopped()) << stepper.message();
}

TEST(Stepper, TheGroundStopDoesNotAllocateEither) {
  const Model model = flat_model({});
  Stepper stepper(model, launch(model, 3.0, Vec3::Zero()), StepperSettings{});
  test::start_counting_allocations();
  while (stepper.step()) {
  }
  // Only the stop message is formatted (one string, possibly a few allocations in fmt).
  const long allocations = test::stop_counting_allocations();
  EXPECT_LE(allocations, 3);
  EXPECT_EQ(stepper.reason(), StopReason::ground);
}

TEST(Stepper, RejectsBadSettingsAndStates) {
  const Model model = flat_model({});
  const StateVector x0 = launch(model, 100.0, Vec3::Zero());
  StepperSettings bad;
  bad.step = 0.0;
  try {
    Stepper s(model, x0, bad);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "stepper.step_s = 0: must be finite and > 0");
  }
  bad.step = 0.01;
  bad.ground_height = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Stepper(model, x0, bad), ConfigError);

  Stepper stepper(model, x0, StepperSettings{});
  StateVector short_state = x0.head(12);
  try {
    stepper.reset(short_state);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "stepper: the state has 12 entries, the model needs 13");
  }
  StateVector nan_state = x0;
  nan_state[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(stepper.reset(nan_state), ConfigError);
  EXPECT_THROW(stepper.reset(x0, std::numeric_limits<double>::infinity()), ConfigError);
}

// ---- hostile input (issue 13, class 3): every bad value is a ConfigError naming it, and leaves the
// stepper as it was ----------------------------------------------------------------------------------

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(StepperHostileInput, NonFiniteControlsAreRejectedAndTheOldOnesKept) {
  std::vector<std::unique_ptr<ForceComponent>> parts;
  parts.push_back(std::make_unique<ControlForce>());
  const Model model = flat_model(std::move(parts));
  Stepper stepper(model, launch(model, 100.0, Vec3(10.0, 0.0, 0.0)), StepperSettings{});
  Controls good;
  good.throttle = 0.25;
  stepper.set_controls(good);
  Controls bad = good;
  bad.throttle = kNaN;
  EXPECT_EQ(test::config_error_of([&] { stepper.set_controls(bad); }),
            "stepper.controls.throttle = nan: must be finite and in [0, 1]");
  bad = good;
  bad.elevator = kInf;
  EXPECT_EQ(test::config_error_of([&] { stepper.set_controls(bad); }),
            "stepper.controls.elevator_rad = inf: must be finite");
  bad = good;
  bad.aileron = -kInf;
  EXPECT_EQ(test::config_error_of([&] { stepper.set_controls(bad); }),
            "stepper.controls.aileron_rad = -inf: must be finite");
  bad = good;
  bad.rudder = kNaN;
  EXPECT_EQ(test::config_error_of([&] { stepper.set_controls(bad); }), "stepper.controls.rudder_rad = nan: must be finite");
  bad = good;
  bad.flaps = kNaN;
  EXPECT_EQ(test::config_error_of([&] { stepper.set_controls(bad); }), "stepper.controls.flaps_rad = nan: must be finite");
  EXPECT_EQ(stepper.controls().throttle, 0.25);  // unchanged by the rejected calls
  EXPECT_TRUE(stepper.step());
  EXPECT_TRUE(stepper.x().allFinite());
}

TEST(StepperHostileInput, AThrottleOutsideZeroToOneIsRejectedAsTheScenarioReaderDoes) {
  const Model model = flat_model({});
  Stepper stepper(model, launch(model, 100.0, Vec3::Zero()), StepperSettings{});
  Controls u;
  for (const double throttle : {2.0, -1.0, 1.0 + 1e-12, -1e-300}) {
    u.throttle = throttle;
    EXPECT_NE(test::config_error_of([&] { stepper.set_controls(u); }).find("stepper.controls.throttle = "),
              std::string::npos)
        << throttle;
  }
  for (const double throttle : {0.0, 0.5, 1.0}) {  // the ends of the range are good
    u.throttle = throttle;
    stepper.set_controls(u);
    EXPECT_EQ(stepper.controls().throttle, throttle);
  }
}

TEST(StepperHostileInput, ASurfaceCommandBeyondItsActuatorLimitIsSaturated) {
  // The control system's rule (control_system.hpp): the effective deflection is the command clamped
  // to [min, max]. An elevator limited to +-0.3 rad, commanded 5 rad, deflects 0.3 rad.
  ControlSystemParams cs;
  cs.actuators[0].min = -0.3;
  cs.actuators[0].max = 0.3;
  std::vector<std::unique_ptr<ForceComponent>> parts;
  parts.push_back(std::make_unique<ControlForce>());
  MassProperties mass;
  mass.mass = 2.0;
  mass.I_Bo_B = Vec3(0.1, 0.2, 0.25).asDiagonal();
  const Environment env;
  const Model model(RigidBody(mass), env, std::move(parts), ControlSystem(cs));
  Stepper stepper(model, launch(model, 100.0, Vec3::Zero()), StepperSettings{});
  Controls u;
  u.elevator = 5.0;
  stepper.set_controls(u);
  ASSERT_TRUE(stepper.step());
  EXPECT_EQ(stepper.flight_condition().deflections.elevator, 0.3);
  EXPECT_EQ(stepper.controls().elevator, 5.0);  // the command is kept as given
}

TEST(StepperHostileInput, AbsurdStepsAreRejected) {
  const Model model = flat_model({});
  const StateVector x0 = launch(model, 100.0, Vec3::Zero());
  StepperSettings s;
  const auto error_for = [&](double step) {
    s.step = step;
    return test::config_error_of([&] { Stepper st(model, x0, s); });
  };
  EXPECT_EQ(error_for(kNaN), "stepper.step_s = nan: must be finite and > 0");
  EXPECT_EQ(error_for(-0.01), "stepper.step_s = -0.01: must be finite and > 0");
  EXPECT_EQ(error_for(kInf), "stepper.step_s = inf: must be finite and > 0");
  EXPECT_EQ(error_for(1e-9), "stepper.step_s = 1e-09: must be in [1e-06, 10] s");
  EXPECT_EQ(error_for(3600.0), "stepper.step_s = 3600: must be in [1e-06, 10] s");
  EXPECT_EQ(error_for(StepperSettings::kMinStep), "(no ConfigError)");
  EXPECT_EQ(error_for(StepperSettings::kMaxStep), "(no ConfigError)");
}

TEST(StepperHostileInput, ABadStateOrTimeNamesTheEntryAndKeepsTheRun) {
  const Model model = flat_model({});
  const StateVector x0 = launch(model, 100.0, Vec3(5.0, 0.0, 0.0));
  Stepper stepper(model, x0, StepperSettings{});
  ASSERT_TRUE(stepper.step());
  const StateVector x1 = stepper.x();
  const double t1 = stepper.t();

  StateVector bad = x0;
  bad[4] = kNaN;
  EXPECT_EQ(test::config_error_of([&] { stepper.reset(bad); }), "stepper: state[4] (v_mps) = nan: must be finite");
  bad = x0;
  bad[0] = -kInf;
  EXPECT_EQ(test::config_error_of([&] { stepper.reset(bad); }), "stepper: state[0] (north_m) = -inf: must be finite");
  bad = x0;
  bad.segment<4>(6).setZero();  // a zero quaternion: calc_R_from_q would make it the identity
  EXPECT_EQ(test::config_error_of([&] { stepper.reset(bad); }),
            "stepper: state[6..9] (qw, qx, qy, qz) = [0, 0, 0, 0]: must be a unit quaternion, | |q| - 1 | <= 1e-06 "
            "(norm 0)");
  bad = x0;
  bad.segment<4>(6) *= 2.0;  // not a unit quaternion
  EXPECT_NE(test::config_error_of([&] { stepper.reset(bad); }).find("must be a unit quaternion"), std::string::npos);
  EXPECT_NE(test::config_error_of([&] { stepper.reset(x0, kNaN); }).find("stepper: t0_s = nan: must be finite"),
            std::string::npos);
  EXPECT_EQ(test::config_error_of([&] { stepper.reset(x0, 1e12); }),
            "stepper: t0_s = 1000000000000: must be finite and in [-1000000000, 1000000000] s");
  // Every rejected reset left the run where it was.
  EXPECT_EQ(stepper.t(), t1);
  expect_same_state(stepper.x(), x1, "after rejected resets");
  EXPECT_EQ(stepper.steps(), 1);

  // A quaternion within the tolerance is taken as given (the step normalizes it, as simulate's does).
  StateVector almost = x0;
  almost.segment<4>(6) *= 1.0 + 1e-9;
  stepper.reset(almost);
  ASSERT_TRUE(stepper.step());
  EXPECT_NEAR(stepper.x().segment<4>(6).norm(), 1.0, 1e-15);
}

TEST(StepperHostileInput, AStartOutsideTheAtmosphereStopsAtOnce) {
  // US 1976 is valid from -5 km to 86 km: a start at 200 km is flagged, never stepped as a good state.
  const Model model = flat_model({});
  Stepper stepper(model, launch(model, 200'000.0, Vec3::Zero()), StepperSettings{});
  EXPECT_TRUE(stepper.stopped());
  EXPECT_EQ(stepper.reason(), StopReason::atmosphere_range);
  EXPECT_NE(stepper.message().find("outside the atmosphere model's valid range"), std::string::npos);
  EXPECT_FALSE(stepper.step());
  EXPECT_EQ(stepper.steps(), 0);
}

TEST(StepperSettings, FromSimSettingsTakesTheStepAndTheStopRules) {
  SimSettings sim;
  sim.step = 0.02;
  sim.stop_at_ground = false;
  sim.ground_height = -3.0;
  const StepperSettings s = StepperSettings::from(sim);
  EXPECT_EQ(s.step, 0.02);
  EXPECT_FALSE(s.stop_at_ground);
  EXPECT_EQ(s.ground_height, -3.0);
  EXPECT_EQ(s.seed, sim.seed);
}

}  // namespace
}  // namespace uavdyn
