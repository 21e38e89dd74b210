// The assembled Model: initial conditions map to the state and back through the flight
// condition, drag opposes the air-relative velocity, and the derivative does not allocate.
#include <gtest/gtest.h>

#include <cmath>

#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/forces/constant_aero.hpp"
#include "uavdyn/math/quaternion.hpp"
#include "allocation_counter.hpp"

namespace uavdyn {
namespace {

constexpr double kTol = 1e-9;  // m/s and rad: conversions through ECEF at 6.4e6 m lose ~1e-10

Model make_model(EarthKind kind, const Vec3& wind_N = Vec3::Zero()) {
  MassProperties mp;
  mp.mass = 14.5939029372;
  mp.I_Bo_B = make_inertia(4.88, 4.88, 4.88);
  Environment env;
  env.earth.kind = kind;
  env.earth.origin = Geodetic{0.3, -1.2, 1000.0};
  if (kind == EarthKind::ellipsoidal) {
    env.gravity = GravitationModel{};
  }
  WindParams wp;
  wp.steady_N = wind_N;
  env.wind = WindModel(wp);
  ConstantAeroParams aero;
  aero.C_D = 0.1;
  std::vector<std::unique_ptr<ForceComponent>> components;
  components.push_back(std::make_unique<ConstantAero>(aero, ReferenceGeometry{0.018241, 1.0, 1.0}));
  return Model(RigidBody(mp), env, std::move(components));
}

InitialCondition make_ic() {
  InitialCondition ic;
  ic.position_kind = InitialCondition::Position::geodetic;
  ic.geodetic = Geodetic{0.3001, -1.2002, 1500.0};
  ic.velocity_kind = InitialCondition::Velocity::ned;
  ic.v_NB_N = Vec3(30.0, -10.0, 2.0);
  ic.euler = {0.1, 0.2, 2.5};
  ic.w_B = Vec3(0.01, -0.02, 0.03);
  ic.rates_frame = InitialCondition::RatesFrame::ned;
  return ic;
}

class ModelBothEarths : public ::testing::TestWithParam<EarthKind> {};

TEST_P(ModelBothEarths, InitialConditionRoundTripsThroughFlightCondition) {
  const Model model = make_model(GetParam());
  const InitialCondition ic = make_ic();
  const FlightCondition fc = model.calc_flight_condition(0.0, model.make_state(ic));
  EXPECT_LT((fc.v_NB_N - ic.v_NB_N).norm(), kTol);
  EXPECT_LT((fc.w_NB_B - ic.w_B).norm(), kTol);
  EXPECT_LT((fc.R_NB - calc_R_NB_from_euler(ic.euler)).cwiseAbs().maxCoeff(), kTol);
  EXPECT_NEAR(fc.geo.h, 1500.0, 1e-6);
  if (GetParam() == EarthKind::ellipsoidal) {  // the flat mapping is first order only
    EXPECT_NEAR(fc.geo.lat, ic.geodetic.lat, 1e-12);
    EXPECT_NEAR(fc.geo.lon, ic.geodetic.lon, 1e-12);
  }
}

TEST_P(ModelBothEarths, DragOpposesTheAirRelativeVelocity) {
  const Vec3 wind_N(5.0, 7.0, -1.0);
  const Model model = make_model(GetParam(), wind_N);
  const StateVector x = model.make_state(make_ic());
  const FlightCondition fc = model.calc_flight_condition(0.0, x);
  EXPECT_LT((fc.v_AB_B - fc.R_NB.transpose() * (make_ic().v_NB_N - wind_N)).norm(), kTol);
  const Wrench w = model.calc_total_wrench(fc, Controls{}, x);
  const double drag = 0.1 * fc.qbar * 0.018241;
  EXPECT_LT((w.F_B + drag * fc.v_AB_B.normalized()).norm(), 1e-9 * drag);
  EXPECT_LT(w.M_B.norm(), 1e-12);
}

// In calm air the flight condition skips the wind (WindModel::is_calm): the air-relative velocity
// is the state's v_B to the bit, and the logged wind is zero.
TEST_P(ModelBothEarths, CalmAirGivesTheGroundVelocityAsAirVelocity) {
  const Model model = make_model(GetParam());
  const StateVector x = model.make_state(make_ic());
  for (FlightConditionDetail detail : {FlightConditionDetail::dynamics, FlightConditionDetail::full}) {
    const FlightCondition fc = model.calc_flight_condition(0.0, x, detail);
    EXPECT_EQ(fc.v_AB_B, Vec3(x.segment<3>(StateIndex::kVelocity)));
    EXPECT_EQ(fc.v_NA_N, Vec3::Zero());
    EXPECT_EQ(fc.mean_airspeed, fc.v_AB_B.norm());
  }
}

TEST_P(ModelBothEarths, DerivativeDoesNotAllocate) {
  const Model model = make_model(GetParam(), Vec3(1.0, 2.0, 0.0));
  const StateVector x = model.make_state(make_ic());
  StateVector xdot(model.state_count());
  const Controls u;
  test::start_counting_allocations();
  for (int i = 0; i < 100; ++i) {
    model.calc_derivative(0.01 * i, x, u, StepInputs{}, xdot);
  }
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  EXPECT_TRUE(xdot.allFinite());
}

INSTANTIATE_TEST_SUITE_P(Earths, ModelBothEarths, ::testing::Values(EarthKind::flat, EarthKind::ellipsoidal));

TEST(Model, RejectsGravityThatDoesNotFitTheEarth) {
  Environment env;
  env.earth.kind = EarthKind::ellipsoidal;  // but the default gravity is the flat-Earth one
  EXPECT_THROW(Model(RigidBody(MassProperties{}), env, {}), ConfigError);
}

}  // namespace
}  // namespace uavdyn
