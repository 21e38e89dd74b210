// Model::calc_derivative with a DerivativeData (the model's scratch), which keeps the flight
// condition between evaluations and overwrites it in place: whatever the scratch held before (another model's
// evaluation: wind or calm, turbulence or none, discrete gusts, the other Earth, a bare body), the
// derivative and the flight condition equal those of a fresh evaluation bit for bit. Reference:
// calc_derivative without scratch and calc_flight_condition, which build a new flight condition.
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/forces/constant_aero.hpp"

namespace uavdyn {
namespace {

struct Variant {
  EarthKind earth = EarthKind::flat;
  bool wind = false;
  bool turbulence = false;
  bool gust = false;
  bool aero = true;
};

Model make_model(const Variant& v) {
  Environment env;
  env.earth.kind = v.earth;
  env.earth.origin = Geodetic{0.6, -1.3, 0.0};
  if (v.earth == EarthKind::ellipsoidal) {
    env.gravity = GravitationModel{};
  }
  if (v.wind) {
    WindParams w;
    w.steady_N = Vec3(-4.0, 3.0, 0.5);
    env.wind = WindModel(w);
  }
  if (v.turbulence) {
    TurbulenceParams tp;
    tp.severity = TurbulenceSeverity::moderate;
    env.turbulence = TurbulenceModel(tp);
  }
  if (v.gust) {
    DiscreteGustParams g;
    g.length_B = Vec3::Constant(20.0);
    g.amplitude_B = Vec3(1.0, -2.0, 3.0);
    env.gusts = {DiscreteGustModel(g)};
  }
  std::vector<std::unique_ptr<ForceComponent>> comps;
  if (v.aero) {
    ConstantAeroParams aero;
    aero.C_D = 0.05;
    aero.C_L = 0.4;
    comps.push_back(std::make_unique<ConstantAero>(aero, ReferenceGeometry{0.5, 2.0, 0.25}));
  }
  return Model(RigidBody(MassProperties{}), env, std::move(comps));
}

StateVector make_state(const Model& m) {
  InitialCondition ic;
  ic.position_kind = InitialCondition::Position::geodetic;
  ic.geodetic = Geodetic{0.6001, -1.2999, 300.0};
  ic.velocity_kind = InitialCondition::Velocity::body;
  ic.v_B = Vec3(25.0, 1.0, 2.0);
  ic.euler = {0.1, 0.05, 0.7};
  ic.w_B = Vec3(0.1, -0.2, 0.3);
  StateVector x = m.make_state(ic);
  for (int i = StateIndex::kRigidBodyCount; i < m.state_count(); ++i) {
    x[i] = 0.1 * (i - StateIndex::kRigidBodyCount + 1);  // filter states and penetration distances
  }
  return x;
}

/// Every number of a flight condition, in declaration order.
std::vector<double> numbers(const FlightCondition& fc) {
  std::vector<double> v = {fc.t, fc.geo.lat, fc.geo.lon, fc.geo.h};
  auto add = [&v](const auto& m) { v.insert(v.end(), m.data(), m.data() + m.size()); };
  add(fc.p_NoBo_N), add(fc.R_NB), add(fc.R_XB), add(fc.v_B), add(fc.v_NB_N), add(fc.w_IB_B), add(fc.w_NB_B);
  add(fc.w_AB_B);
  const AtmosphereState& a = fc.atmosphere;
  v.insert(v.end(), {a.temperature, a.pressure, a.density, a.speed_of_sound, a.dynamic_viscosity, a.kinematic_viscosity,
                     a.molecular_scale_temperature, a.out_of_range ? 1.0 : 0.0});
  add(fc.v_NA_N), add(fc.gust.v_B), add(fc.gust.w_B);
  v.push_back(fc.mean_airspeed);
  add(fc.v_AB_B);
  const AirData& d = fc.air;
  v.insert(v.end(), {d.airspeed, d.alpha, d.beta, d.cos_alpha, d.sin_alpha, d.cos_beta, d.sin_beta, fc.qbar, fc.mach});
  add(fc.gravity);
  const Deflections& e = fc.deflections;
  v.insert(v.end(), {e.elevator, e.aileron, e.rudder, e.throttle, e.flaps, fc.local_gravity});
  return v;
}

// numbers() must list every field, or a field the fill forgets would go unnoticed: each 8 bytes of
// FlightCondition is one of its numbers (the atmosphere's out_of_range flag fills a padded slot),
// so a field added to the struct but not to numbers() fails this.
TEST(DerivativeData, TheComparisonCoversEveryField) {
  EXPECT_EQ(numbers(FlightCondition{}).size() * sizeof(double), sizeof(FlightCondition));
}

TEST(DerivativeData, ReusedForAnyModelGivesTheFreshEvaluation) {
  const std::vector<std::pair<std::string, Variant>> variants = {
      {"wind, turbulence and a gust", {EarthKind::flat, true, true, true, true}},
      {"calm, a gust only", {EarthKind::flat, false, false, true, true}},
      {"calm, turbulence only", {EarthKind::flat, false, true, false, true}},
      {"bare body (rigid-body detail)", {EarthKind::flat, false, false, false, false}},
      {"ellipsoidal, wind and turbulence", {EarthKind::ellipsoidal, true, true, false, true}},
      {"ellipsoidal bare body", {EarthKind::ellipsoidal, false, false, false, false}},
      {"calm, nothing else", {EarthKind::flat, false, false, false, true}},
  };
  const std::array<double, 6> noise = {0.5, -1.0, 2.0, -0.7, 0.3, 0.1};
  Controls u;
  u.elevator = -0.05;
  u.throttle = 0.6;
  DerivativeData ws = make_model(variants.front().second).make_data();
  StepInputs in;
  in.turbulence_noise = noise;
  // Each model after every other (so each sees a workspace left by each of the others).
  for (int round = 0; round < 2; ++round) {
    for (const auto& [name, variant] : variants) {
      const Model m = make_model(variant);
      const StateVector x = make_state(m);
      StateVector reused(m.state_count()), fresh(m.state_count());
      m.calc_derivative(0.25, x, u, in, reused, &ws);
      m.calc_derivative(0.25, x, u, in, fresh);
      EXPECT_EQ(reused, fresh) << name;
      const FlightConditionDetail detail = variant.aero || variant.turbulence || variant.gust
                                               ? FlightConditionDetail::dynamics
                                               : FlightConditionDetail::rigid_body;
      EXPECT_EQ(numbers(ws.flight_condition()), numbers(m.calc_flight_condition(0.25, x, u, detail))) << name;
    }
  }
}

// The stepping detail (what the stepping core reads between steps: the geodetic position, the
// atmosphere, the mean airspeed) equals the dynamics detail bit for bit but for the fields it leaves
// at their defaults (the deflections, the gust, v_AB_B, w_AB_B, the air data, qbar and mach),
// whatever the Earth, wind, turbulence and gusts.
TEST(DerivativeData, TheSteppingDetailIsTheDynamicsDetailUpToTheMeanAirspeed) {
  const std::vector<std::pair<std::string, Variant>> variants = {
      {"flat, wind, turbulence and a gust", {EarthKind::flat, true, true, true, true}},
      {"flat, calm", {EarthKind::flat, false, false, false, true}},
      {"ellipsoidal, wind and turbulence", {EarthKind::ellipsoidal, true, true, false, true}},
      {"ellipsoidal bare body", {EarthKind::ellipsoidal, false, false, false, false}},
  };
  Controls u;
  u.elevator = -0.05;
  u.throttle = 0.6;
  for (const auto& [name, variant] : variants) {
    const Model m = make_model(variant);
    const StateVector x = make_state(m);
    const FlightCondition dynamics = m.calc_flight_condition(0.25, x, u, FlightConditionDetail::dynamics);
    const FlightCondition step = m.calc_flight_condition(0.25, x, u, FlightConditionDetail::stepping);
    FlightCondition expected = dynamics;  // with the fields the detail leaves out at their defaults
    const FlightCondition defaults;
    expected.deflections = defaults.deflections;
    expected.gust = defaults.gust;
    expected.v_AB_B = defaults.v_AB_B;
    expected.w_AB_B = defaults.w_AB_B;
    expected.air = defaults.air;
    expected.qbar = defaults.qbar;
    expected.mach = defaults.mach;
    EXPECT_EQ(numbers(step), numbers(expected)) << name;
    EXPECT_GT(dynamics.mean_airspeed, 20.0) << name;  // a flight condition with something in it
    EXPECT_GT(dynamics.atmosphere.density, 1.0) << name;
    EXPECT_NE(dynamics.air.alpha, 0.0) << name;
  }
}

}  // namespace
}  // namespace uavdyn
