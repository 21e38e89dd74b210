// Tests of uavdyn/sim/log_columns.hpp: the propulsion columns (thrust, torque, rotor speed of each
// unit) against the closed-form 2012-book propeller and against the unit's own force and moment,
// the per-component force and moment columns on request (they sum to the model's total wrench,
// and the gravity columns are m g rotated into B, written out with the Euler angles), the discrete
// gust in the gust columns, unique names with units, and no allocation while filling a row.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/forces/constant_aero.hpp"
#include "uavdyn/forces/propulsion.hpp"
#include "uavdyn/sim/log_columns.hpp"

namespace uavdyn {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kG = 9.81;     // m/s^2
constexpr double kMass = 13.5;  // kg (the Aerosonde's)
/// Sums of a few terms of size up to ~100 N: a few ulps of 100.
constexpr double kForceTol = 1e-11;  // N, N m

Model log_model() {
  Environment env;
  FlatGravityParams g;
  g.g = kG;
  env.gravity = FlatGravityModel(g);
  std::vector<std::unique_ptr<ForceComponent>> comps;
  ConstantAeroParams aero;
  aero.C_D = 0.05;
  aero.C_L = 0.4;
  aero.C_Y = 0.02;
  aero.C_m = -0.01;
  aero.C_ell = 0.003;
  aero.p_BoP_B = Vec3(0.05, 0.0, 0.02);
  comps.push_back(std::make_unique<ConstantAero>(aero, ReferenceGeometry{0.55, 2.9, 0.19}));
  SimplePropellerParams front;  // the 2012 book's Aerosonde, with a torque model
  front.name = "front";
  front.k_T_P = 1e-6;
  front.k_Omega = 500.0;
  comps.push_back(std::make_unique<SimplePropeller>(front));
  MotorPropellerParams rear;  // mavsim's Aerosonde motor, with the rotor speed as a state
  rear.name = "rear";
  rear.rotor_dynamics = true;
  rear.rotor_inertia = 1e-3;
  rear.mount.p_BoP_B = Vec3(-0.3, 0.1, 0.0);
  rear.mount.spin = -1;
  comps.push_back(std::make_unique<MotorPropeller>(rear));
  MotorPropellerParams side;  // quasi-static rotor speed
  side.name = "side";
  side.mount.p_BoP_B = Vec3(0.0, 0.8, 0.0);
  comps.push_back(std::make_unique<MotorPropeller>(side));
  MassProperties mp;
  mp.mass = kMass;
  return Model(RigidBody(mp), env, std::move(comps));
}

const EulerAngles kEuler{20.0 * kDeg, 10.0 * kDeg, 30.0 * kDeg};

StateVector start(const Model& m, const Controls& u) {
  InitialCondition ic;
  ic.p_NoBo_N = Vec3(0.0, 0.0, -300.0);
  ic.velocity_kind = InitialCondition::Velocity::air;
  ic.airspeed = 25.0;
  ic.alpha = 3.0 * kDeg;
  ic.beta = 1.0 * kDeg;
  ic.euler = kEuler;
  return m.make_state(ic, u);
}

int index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << "no column " << name;
  return static_cast<int>(it - names.begin());
}

long count_of(const std::vector<std::string>& names, const std::string& name) {
  return std::count(names.begin(), names.end(), name);
}

TEST(LogColumns, PropulsionColumnsAreAlwaysThereAndComponentColumnsOnRequest) {
  const Model m = log_model();
  const std::vector<std::string> plain = log_column_names(m);
  for (const char* n : {"thrust_front_N", "torque_front_Nm", "rotor_speed_front_radps", "thrust_rear_N",
                        "torque_rear_Nm", "thrust_side_N", "torque_side_Nm", "rotor_speed_side_radps"}) {
    EXPECT_EQ(count_of(plain, n), 1) << n;
  }
  // The rear unit's rotor speed is its state: one column of that name, the state's.
  EXPECT_EQ(count_of(plain, "rotor_speed_rear_radps"), 1);
  EXPECT_EQ(count_of(plain, "Fx_aero_N"), 0);
  EXPECT_EQ(count_of(plain, "Fx_gravity_N"), 0);

  LogOptions with;
  with.component_forces = true;
  const std::vector<std::string> all = log_column_names(m, with);
  ASSERT_EQ(all.size(), plain.size() + 4 * 6 + 3);
  EXPECT_TRUE(std::equal(plain.begin(), plain.end(), all.begin()));  // the extra columns come last
  for (const char* c : {"aero", "front", "rear", "side"}) {
    for (const char* q : {"Fx_", "Fy_", "Fz_"}) {
      EXPECT_EQ(count_of(all, std::string(q) + c + "_N"), 1) << q << c;
    }
    for (const char* q : {"Mx_", "My_", "Mz_"}) {
      EXPECT_EQ(count_of(all, std::string(q) + c + "_Nm"), 1) << q << c;
    }
  }
  EXPECT_EQ(all[all.size() - 3], "Fx_gravity_N");
  EXPECT_EQ(all[all.size() - 1], "Fz_gravity_N");
  // Every name unique, and each new one carries its unit.
  EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), all.size());
  for (std::size_t i = plain.size() - 7; i < all.size(); ++i) {
    const std::string& n = all[i];
    const bool unit = n.ends_with("_N") || n.ends_with("_Nm") || n.ends_with("_radps");
    EXPECT_TRUE(unit) << n;
  }
}

class LogRow : public ::testing::Test {
 protected:
  void SetUp() override {
    u_.throttle = 0.9;  // the motor units give positive thrust at 25 m/s
    x_ = start(m_, u_);
    fc_ = m_.calc_flight_condition(0.0, x_, u_);
    names_ = log_column_names(m_, options_);
    row_.assign(names_.size(), std::nan(""));
    fill_log_row(m_, fc_, x_, row_.data(), options_);
  }
  double col(const std::string& name) { return row_[static_cast<std::size_t>(index_of(names_, name))]; }
  Vec3 force(const std::string& c) { return {col("Fx_" + c + "_N"), col("Fy_" + c + "_N"), col("Fz_" + c + "_N")}; }
  Vec3 moment(const std::string& c) { return {col("Mx_" + c + "_Nm"), col("My_" + c + "_Nm"), col("Mz_" + c + "_Nm")}; }

  const Model m_ = log_model();
  LogOptions options_{true};
  Controls u_;
  StateVector x_;
  FlightCondition fc_;
  std::vector<std::string> names_;
  std::vector<double> row_;
};

TEST_F(LogRow, EveryColumnIsWritten) {
  for (std::size_t i = 0; i < row_.size(); ++i) {
    EXPECT_TRUE(std::isfinite(row_[i])) << names_[i];
  }
}

TEST_F(LogRow, SimplePropellerColumnsAreTheBookModel) {
  // Beard & McLain (2012) eq. 4.18: T = rho S C ((k dt)^2 - Va^2) / 2, Omega = k_Omega dt, Q = k_T_P Omega^2.
  const double rho = fc_.atmosphere.density, Va = fc_.air.airspeed;
  EXPECT_NEAR(Va, 25.0, 1e-12);
  const double T = 0.5 * rho * 0.2027 * 1.0 * (std::pow(80.0 * 0.9, 2) - Va * Va);
  EXPECT_NEAR(col("thrust_front_N"), T, 1e-10);
  EXPECT_NEAR(col("rotor_speed_front_radps"), 500.0 * 0.9, 1e-12);
  EXPECT_NEAR(col("torque_front_Nm"), 1e-6 * 450.0 * 450.0, 1e-15);
  // The unit at Bo along +x_B, spin +1: F = T x_B, M = -Q x_B.
  EXPECT_NEAR((force("front") - Vec3(T, 0.0, 0.0)).norm(), 0.0, kForceTol);
  EXPECT_NEAR((moment("front") - Vec3(-1e-6 * 450.0 * 450.0, 0.0, 0.0)).norm(), 0.0, kForceTol);
}

TEST_F(LogRow, MotorPropellerColumnsMatchItsForceAndMoment) {
  // Quasi-static unit at p = (0, 0.8, 0) along +x_B, spin +1: F = T x_B and, with Q_motor = Q,
  // M = -Q x_B + p x F = (-Q, 0, -0.8 T).
  const double T = col("thrust_side_N"), Q = col("torque_side_Nm");
  EXPECT_GT(T, 0.0);
  EXPECT_GT(col("rotor_speed_side_radps"), 0.0);
  EXPECT_NEAR((force("side") - Vec3(T, 0.0, 0.0)).norm(), 0.0, kForceTol);
  EXPECT_NEAR((moment("side") - Vec3(-Q, 0.0, -0.8 * T)).norm(), 0.0, 1e-9);
  // The rear unit's rotor speed is its state, settled at the quasi-static balance.
  EXPECT_EQ(col("rotor_speed_rear_radps"), x_[m_.components()[2]->state_offset()]);
  EXPECT_NEAR(col("rotor_speed_rear_radps"), col("rotor_speed_side_radps"), 1e-9);
  EXPECT_NEAR(col("thrust_rear_N"), T, 1e-9);
  EXPECT_NEAR(force("rear").x(), col("thrust_rear_N"), kForceTol);
}

TEST_F(LogRow, ComponentWrenchesSumToTheTotal) {
  const Wrench total = m_.calc_total_wrench(fc_, u_, x_);
  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
  for (const char* c : {"aero", "front", "rear", "side"}) {
    F += force(c);
    M += moment(c);
  }
  EXPECT_NEAR((F - total.F_B).norm(), 0.0, kForceTol);
  EXPECT_NEAR((M - total.M_B).norm(), 0.0, kForceTol);
  EXPECT_GT(force("aero").norm(), 1.0);  // the aerodynamics contribute
}

TEST_F(LogRow, GravityColumnsAreTheWeightInBodyAxes) {
  // m g R_BN [0, 0, 1] with the 3-2-1 angles: m g (-sin(theta), sin(phi) cos(theta), cos(phi) cos(theta)).
  const double phi = kEuler.roll, theta = kEuler.pitch;
  const Vec3 expected =
      kMass * kG * Vec3(-std::sin(theta), std::sin(phi) * std::cos(theta), std::cos(phi) * std::cos(theta));
  EXPECT_NEAR((force("gravity") - expected).norm(), 0.0, 1e-12 * kMass * kG);
}

TEST_F(LogRow, FillingARowDoesNotAllocate) {
  std::vector<double> plain(log_column_names(m_).size());
  test::start_counting_allocations();
  fill_log_row(m_, fc_, x_, row_.data(), options_);
  fill_log_row(m_, fc_, x_, plain.data());
  EXPECT_EQ(test::stop_counting_allocations(), 0);
}

TEST(LogColumns, TheGustColumnsHoldTheDiscreteGust) {
  Environment env;
  DiscreteGustParams g;
  g.length_B = Vec3::Constant(40.0);
  g.amplitude_B = Vec3(0.0, 1.0, -2.0);
  env.gusts = {DiscreteGustModel(g)};
  const Model m(RigidBody(MassProperties{}), env, {});
  InitialCondition ic;
  ic.p_NoBo_N = Vec3(0.0, 0.0, -100.0);
  ic.v_B = Vec3(20.0, 0.0, 0.0);
  StateVector x = m.make_state(ic);
  x[m.gust_offset()] = 10.0;  // a quarter of the build-up: (1 - cos(pi / 4)) / 2
  const std::vector<std::string> names = log_column_names(m);
  std::vector<double> row(names.size());
  fill_log_row(m, m.calc_flight_condition(1.0, x), x, row.data());
  const double f = 0.5 * (1.0 - std::cos(3.14159265358979323846 / 4.0));
  EXPECT_EQ(row[static_cast<std::size_t>(index_of(names, "gust_u_mps"))], 0.0);
  EXPECT_NEAR(row[static_cast<std::size_t>(index_of(names, "gust_v_mps"))], 1.0 * f, 1e-15);
  EXPECT_NEAR(row[static_cast<std::size_t>(index_of(names, "gust_w_mps"))], -2.0 * f, 1e-15);
  EXPECT_EQ(row[static_cast<std::size_t>(index_of(names, "gust0_x_m"))], 10.0);
}

}  // namespace
}  // namespace uavdyn
