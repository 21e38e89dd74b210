// Trim: the spec, the geometry of the trim state, invariants of the solutions (symmetry, yaw,
// wind, custom trims agreeing with the steady one) and the failures in words.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "trim_fixture.hpp"
#include "uavdyn/analysis/trim.hpp"
#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/math/types.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/forces/propulsion.hpp"
#include "uavdyn/forces/beard_mclain_aero.hpp"

namespace uavdyn {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string message_of_bad_spec(const Model& m, const TrimSpec& spec) {
  try {
    (void)trim(m, spec);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TrimSpec, SteadyFreesBeardMcLainsSix) {
  const TrimSpec straight = TrimSpec::steady(25.0);
  EXPECT_EQ(straight.free_count(), 6);
  for (TrimVariable v : {TrimVariable::alpha, TrimVariable::beta, TrimVariable::elevator, TrimVariable::aileron,
                         TrimVariable::rudder, TrimVariable::throttle}) {
    EXPECT_TRUE(straight.is_free(v)) << trim_variable_name(v);
  }
  EXPECT_FALSE(straight.is_free(TrimVariable::roll));  // wings level
  EXPECT_EQ(straight.get(TrimVariable::roll), 0.0);
  const TrimSpec turn = TrimSpec::steady(25.0, 0.0, 100.0);
  EXPECT_FALSE(turn.is_free(TrimVariable::beta));  // coordinated
  EXPECT_TRUE(turn.is_free(TrimVariable::roll));
  const TrimSpec swapped = TrimSpec::steady(25.0, 0.0, 100.0, TrimHold::roll);
  EXPECT_TRUE(swapped.is_free(TrimVariable::beta));
  EXPECT_FALSE(swapped.is_free(TrimVariable::roll));
}

TEST(TrimSpec, WrongNumberOfFreeVariablesIsAConfigError) {
  const Model m = test::book_model("aerosonde");
  TrimSpec spec = TrimSpec::steady(25.0);
  spec.hold(TrimVariable::throttle, 0.5);
  EXPECT_EQ(message_of_bad_spec(m, spec),
            "trim: 5 variables are free (alpha_rad, beta_rad, elevator_rad, aileron_rad, rudder_rad); exactly 6 "
            "must be, one per acceleration");
  EXPECT_EQ(message_of_bad_spec(m, TrimSpec::steady(-3.0)), "trim: airspeed_mps = -3: must be > 0");
  EXPECT_EQ(message_of_bad_spec(m, TrimSpec::steady(std::nan(""))), "trim: airspeed_mps = nan: must be finite");
  EXPECT_EQ(message_of_bad_spec(m, TrimSpec::steady(25.0, 0.0, 0.0)),
            "trim: radius_m = 0: must be nonzero (infinite for straight flight)");
}

// The state of given trim variables has them: airspeed, alpha and beta relative to the air mass
// (with wind), the flight-path angle, the bank and yaw, and the turn rate Va cos(gamma) / R
// about the local down axis.
TEST(TrimState, HasTheRequestedFlightCondition) {
  FlightSetup setup = test::book_setup();
  setup.wind_N = Vec3(3.0, -4.0, 0.5);
  const Model m = test::book_model("aerosonde", setup);
  TrimSpec spec = TrimSpec::steady(22.0, 0.08, -120.0);
  spec.yaw = 0.7;
  spec.h = 250.0;
  auto v = spec.value;
  v[static_cast<int>(TrimVariable::alpha)] = 0.06;
  v[static_cast<int>(TrimVariable::beta)] = 0.02;
  v[static_cast<int>(TrimVariable::roll)] = -0.4;
  const StateVector x = make_trim_state(m, spec, v);
  const FlightCondition fc = m.calc_flight_condition(0.0, x);
  EXPECT_NEAR(fc.air.airspeed, 22.0, 1e-12);
  EXPECT_NEAR(fc.air.alpha, 0.06, 1e-14);
  EXPECT_NEAR(fc.air.beta, 0.02, 1e-14);
  EXPECT_NEAR(fc.geo.h, 250.0, 1e-9);
  const Vec3 v_air_N = fc.R_NB * fc.v_AB_B;
  EXPECT_NEAR(-v_air_N.z() / 22.0, std::sin(0.08), 1e-14);
  const EulerAngles e = calc_euler_from_R_NB(fc.R_NB);
  EXPECT_NEAR(e.roll, -0.4, 1e-14);
  EXPECT_NEAR(e.yaw, 0.7, 1e-14);
  // The turn rate about down, in N: R_NB w_NB_B = (0, 0, Va cos(gamma) / R).
  const Vec3 w_N = fc.R_NB * fc.w_NB_B;
  EXPECT_NEAR(w_N.x(), 0.0, 1e-15);
  EXPECT_NEAR(w_N.y(), 0.0, 1e-15);
  EXPECT_NEAR(w_N.z(), 22.0 * std::cos(0.08) / -120.0, 1e-15);
}

TrimResult trim_ok(const Model& m, const TrimSpec& spec) {
  const TrimResult r = trim(m, spec);
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_LT(r.residual_norm, 1e-9);
  return r;
}

// A symmetric airframe without propeller torque (the 2012 book's Aerosonde: k_T_P = 0) trims
// straight and level with no sideslip and no aileron or rudder, exactly.
TEST(Trim, SymmetricAirframeTrimsWithoutLateralControls) {
  const TrimResult r = trim_ok(test::book_model("aerosonde-2012"), TrimSpec::steady(25.0));
  EXPECT_NEAR(r.get(TrimVariable::beta), 0.0, 1e-12);
  EXPECT_NEAR(r.controls.aileron, 0.0, 1e-12);
  EXPECT_NEAR(r.controls.rudder, 0.0, 1e-12);
  EXPECT_NEAR(r.pitch, r.get(TrimVariable::alpha), 1e-14);  // level: theta = alpha + gamma
  EXPECT_EQ(r.residual_names.front(), "u_dot_mps2");
  EXPECT_EQ(r.residual.size(), r.residual_names.size());
}

// Over a flat Earth with constant air and gravity the trim does not depend on the yaw, and
// with a uniform steady wind the air-relative solution is the calm one (the trim is relative to
// the air mass), straight and turning.
TEST(Trim, YawAndWindDoNotChangeTheAirRelativeTrim) {
  const Model calm = test::book_model("aerosonde");
  FlightSetup windy_setup = test::book_setup();
  windy_setup.wind_N = Vec3(-6.0, 4.0, 0.0);
  const Model windy = test::book_model("aerosonde", windy_setup);
  for (double radius : {kInf, 200.0}) {
    const TrimResult base = trim_ok(calm, TrimSpec::steady(25.0, 0.05, radius));
    TrimSpec turned = TrimSpec::steady(25.0, 0.05, radius);
    turned.yaw = 2.0;
    for (const TrimResult& r : {trim_ok(calm, turned), trim_ok(windy, turned)}) {
      for (int i = 0; i < kTrimVariableCount; ++i) {
        EXPECT_NEAR(r.variables[i], base.variables[i], 1e-9) << trim_variable_name(static_cast<TrimVariable>(i));
      }
    }
  }
}

// Custom trims: holding the steady trim's throttle and freeing gamma finds gamma = 0 again;
// holding its elevator and freeing the airspeed finds 25 m/s.
TEST(Trim, CustomTrimsAgreeWithTheSteadyTrim) {
  const Model m = test::book_model("aerosonde");
  const TrimResult steady = trim_ok(m, TrimSpec::steady(25.0));
  TrimSpec fixed_throttle = TrimSpec::steady(25.0);
  fixed_throttle.hold(TrimVariable::throttle, steady.controls.throttle);
  fixed_throttle.release(TrimVariable::gamma, 0.1);
  const TrimResult a = trim_ok(m, fixed_throttle);
  EXPECT_NEAR(a.get(TrimVariable::gamma), 0.0, 1e-9);
  TrimSpec fixed_elevator = TrimSpec::steady(30.0);
  fixed_elevator.hold(TrimVariable::elevator, steady.controls.elevator);
  fixed_elevator.release(TrimVariable::airspeed, 30.0);
  const TrimResult b = trim_ok(m, fixed_elevator);
  EXPECT_NEAR(b.get(TrimVariable::airspeed), 25.0, 1e-8);
  EXPECT_NEAR(b.controls.throttle, steady.controls.throttle, 1e-9);
}

// With the rotor speed as a state, the rotor settles at its balance: its derivative is a residual
// and is zero at the trim, and the trim is the quasi-static rotor's.
TEST(Trim, RotorSpeedStateSettles) {
  VehicleConfig v = load_vehicle("aerosonde");
  auto& prop = v.propulsion.at(0).params<MotorPropellerParams>();
  const Model quasi_static = build_model(v, test::book_setup());
  prop.rotor_dynamics = true;
  prop.rotor_inertia = 0.002;
  const Model dynamic = build_model(v, test::book_setup());
  const TrimResult a = trim_ok(quasi_static, TrimSpec::steady(25.0));
  const TrimResult b = trim_ok(dynamic, TrimSpec::steady(25.0));
  ASSERT_EQ(b.residual_names.back(), "rotor_speed_prop_radps_dot");
  EXPECT_NEAR(b.residual.back(), 0.0, 1e-9);
  EXPECT_NEAR(b.controls.throttle, a.controls.throttle, 1e-9);
}

TEST(Trim, WorksOverTheRotatingEarth) {
  FlightSetup setup;
  setup.earth = EarthKind::ellipsoidal;
  setup.origin = Geodetic{0.7, -1.2, 0.0};
  setup.density = test::kBookDensity;
  const Model m = test::book_model("aerosonde", setup);
  for (double radius : {kInf, 150.0}) {
    TrimSpec spec = TrimSpec::steady(25.0, 0.0, radius);
    spec.yaw = 1.0;
    const TrimResult r = trim_ok(m, spec);
    const FlightCondition fc = m.calc_flight_condition(0.0, r.state, r.controls);
    EXPECT_NEAR(fc.air.airspeed, 25.0, 1e-9);
    EXPECT_NEAR(fc.geo.h, 100.0, 1e-6);
  }
}

TEST(Trim, FlyingWingTrims) {
  const TrimResult r = trim_ok(test::book_model("zagi"), TrimSpec::steady(15.0));
  EXPECT_FALSE(std::isnan(r.get(TrimVariable::alpha)));
}

void expect_failure(const Model& m, const TrimSpec& spec, const std::string& start) {
  const TrimResult r = trim(m, spec);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.message.substr(0, start.size()), start) << r.message;
  EXPECT_GT(r.residual_norm, 1e-6);
}

TEST(TrimFailure, EachReasonInWords) {
  const Model m = test::book_model("aerosonde");
  // Stall speed sqrt(2 m g / (rho S C_L,max)): C_L,max about 2.4 near alpha 24 deg gives 10.7 m/s.
  expect_failure(m, TrimSpec::steady(8.0), "below the stall speed: the most lift at 8 m/s is");
  // A 30 deg climb at 25 m/s needs m g sin(30 deg) = 54 N more thrust than the motor gives.
  expect_failure(m, TrimSpec::steady(25.0, 0.5), "throttle saturated at its upper limit 1: the flight needs more "
                                                 "thrust than is available");
  // A 29 deg dive at 25 m/s accelerates even at the least thrust: below throttle 0.128 the
  // propeller windmills with less drag, then stops (docs/models.md, "Propulsion").
  expect_failure(m, TrimSpec::steady(25.0, -0.5), "throttle at its least thrust (throttle 0.128)");
  // At 15 m/s the +-30 deg elevator cannot hold the nose up.
  expect_failure(m, TrimSpec::steady(15.0), "elevator saturated at its lower limit -30 deg");
}

// A residual that is NaN is no residual of 0 (std::max skips a NaN): at an airspeed of 1e300 m/s
// the dynamic pressure overflows and every acceleration is NaN (issue 13, class 3).
TEST(TrimFailure, NonFiniteResidualsNeverConverge) {
  const Model m = test::book_model("aerosonde");
  const TrimResult r = trim(m, TrimSpec::steady(1e300));
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(std::isnan(r.residual_norm)) << r.residual_norm;
  EXPECT_EQ(r.message.rfind("the model gives non-finite numbers at this flight condition (", 0), 0U) << r.message;
}

// A control held beyond the airframe's limits would be flown at the limit while the trim reported
// the value held ("converged" at throttle 2 with the thrust of throttle 1): refused, naming the limit.
TEST(TrimFailure, HeldControlsBeyondTheLimitsAreRefused) {
  const Model m = test::book_model("aerosonde");
  const auto error_of = [&](TrimVariable v, double value) {
    TrimSpec spec = TrimSpec::steady(25.0);
    spec.hold(v, value);
    spec.release(TrimVariable::gamma, 0.0);
    try {
      (void)trim(m, spec);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error_of(TrimVariable::throttle, 2.0).rfind("trim: throttle = 2: beyond the airframe's limits (the "
                                                        "actuators limit it to 1; limits: elevator -30 .. 30 deg",
                                                        0),
            0U);
  EXPECT_NE(error_of(TrimVariable::throttle, -0.1).find("limit it to 0;"), std::string::npos);
  EXPECT_NE(error_of(TrimVariable::elevator, 0.6).find("elevator_rad = 0.6 (34.38 deg): beyond the airframe's limits"),
            std::string::npos);
  // Within the limits the trim is solved as before (the climb at 80 % throttle).
  TrimSpec within = TrimSpec::steady(25.0);
  within.hold(TrimVariable::throttle, 0.8);
  within.release(TrimVariable::gamma, 0.0);
  EXPECT_TRUE(trim(m, within).converged);
}

// US 1976 is defined from -5 km to 86 km; below -5 km its layer is extrapolated, the air is denser
// and a trim would converge there: it is reported as a failure, with the height (issue 13).
TEST(TrimFailure, OutsideTheAtmospheresRangeIsNoTrim) {
  FlightSetup us1976;  // no density: the US 1976 standard atmosphere
  us1976.gravity = test::kBookGravity;
  const Model m = test::book_model("aerosonde", us1976);
  TrimSpec inside = TrimSpec::steady(25.0);
  inside.h = -4000.0;
  EXPECT_TRUE(trim(m, inside).converged);
  TrimSpec below = inside;
  below.h = -6000.0;
  const TrimResult r = trim(m, below);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.message.rfind("h = -6000.0 m is outside the atmosphere model's valid range", 0), 0U) << r.message;
  below.h = 90000.0;
  EXPECT_FALSE(trim(m, below).converged);
}

}  // namespace
}  // namespace uavdyn
