// Tests of uavdyn/analysis/linearize.hpp against analytic Jacobians: a force-free, torque-free
// rigid body with a full inertia tensor in constant gravity, whose equations of motion
//   p_dot = R_NB v,   v_dot = R_NB^T g - w x v,   w_dot = -I^-1 (w x I w),
//   q_dot = 1/2 q (x) (0, w) + k (1 - |q|^2) q,    euler_dot = E(roll, pitch) w
// have derivatives written out below by hand (and independently of the library's rotation code);
// the outputs' gradients likewise; the residualization of the extra states by the steady-state
// equivalence it must keep. The published Aerosonde matrices are in test_linearize_mavsim.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "uavdyn/analysis/linearize.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/rigid_body.hpp"
#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/frames/ned.hpp"
#include "uavdyn/math/quaternion.hpp"

namespace uavdyn {
namespace {

// Central differences with h = cbrt(eps) max(|x|, scale) have a relative truncation error of
// about eps^(2/3) = 4e-11 and a rounding error eps |f| / h of about 1e-10 of |f| for these
// states; the analytic test functions are quadratic (exact for central differences) or
// trigonometric (scale 1 rad). 1e-8 relative leaves a factor of 100.
constexpr double kJacobianTol = 1e-8;
constexpr double kG = 9.81;  // m/s^2

const Mat3 kInertia = make_inertia(1.2, 2.1, 2.9, 0.1, -0.15, 0.3);  // kg m^2, all products non-zero
const Vec3 kV_B(24.0, -1.5, 2.5);                                    // m/s
const Vec3 kW_B(0.3, -0.2, 0.45);                                    // rad/s
const EulerAngles kEuler{0.4, -0.3, 1.1};                            // rad
const Vec3 kP_N(120.0, -80.0, -950.0);                               // m

Model torque_free_model(EarthKind kind) {
  MassProperties mp;
  mp.mass = 3.0;
  mp.I_Bo_B = kInertia;
  Environment env;
  env.earth.kind = kind;
  env.earth.origin = Geodetic{0.6, -2.1, 500.0};
  if (kind == EarthKind::flat) {
    FlatGravityParams g;
    g.kind = FlatGravityKind::constant;
    g.g = kG;
    env.gravity = FlatGravityModel(g);
  } else {
    env.gravity = GravitationModel{};
  }
  return Model(RigidBody(mp), env, {});
}

StateVector flat_state(const EulerAngles& e = kEuler) {
  StateVector x = StateVector::Zero(13);
  x.segment<3>(0) = kP_N;
  x.segment<3>(3) = kV_B;
  x.segment<4>(6) = to_wxyz(calc_q_from_euler(e));
  x.segment<3>(10) = kW_B;
  return x;
}

Mat3 S(const Vec3& a) {
  Mat3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

// Active elementary rotations and their derivatives, written out: R_NB = Rz(yaw) Ry(pitch) Rx(roll).
Mat3 Rx(double a, bool derivative = false) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  if (derivative) {
    m << 0, 0, 0, 0, -s, -c, 0, c, -s;
  } else {
    m << 1, 0, 0, 0, c, -s, 0, s, c;
  }
  return m;
}
Mat3 Ry(double a, bool derivative = false) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  if (derivative) {
    m << -s, 0, c, 0, 0, 0, -c, 0, -s;
  } else {
    m << c, 0, s, 0, 1, 0, -s, 0, c;
  }
  return m;
}
Mat3 Rz(double a, bool derivative = false) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  if (derivative) {
    m << -s, -c, 0, c, -s, 0, 0, 0, 0;
  } else {
    m << c, -s, 0, s, c, 0, 0, 0, 1;
  }
  return m;
}
Mat3 R_NB_of(const EulerAngles& e) { return Rz(e.yaw) * Ry(e.pitch) * Rx(e.roll); }
/// dR_NB / d(roll, pitch, yaw)[k].
Mat3 dR_NB(const EulerAngles& e, int k) { return Rz(e.yaw, k == 2) * Ry(e.pitch, k == 1) * Rx(e.roll, k == 0); }

/// The Euler-rate matrix E(roll, pitch) of euler_dot = E w, and its derivatives by roll and pitch.
Mat3 E_of(double f, double t, int derivative = -1) {
  const double sf = std::sin(f), cf = std::cos(f), tt = std::tan(t), ct = std::cos(t), st = std::sin(t);
  Mat3 m;
  if (derivative == 0) {
    m << 0, cf * tt, -sf * tt, 0, -sf, -cf, 0, cf / ct, -sf / ct;
  } else if (derivative == 1) {
    m << 0, sf / (ct * ct), cf / (ct * ct), 0, 0, 0, 0, sf * st / (ct * ct), cf * st / (ct * ct);
  } else {
    m << 1, sf * tt, cf * tt, 0, cf, -sf, 0, sf / ct, cf / ct;
  }
  return m;
}

/// d(w_dot)/dw of the torque-free Euler equation: I^-1 (S(I w) - S(w) I).
Mat3 dwdot_dw(const Vec3& w) { return kInertia.inverse() * (S(kInertia * w) - S(w) * kInertia); }

/// Every entry of `actual` within kJacobianTol (1 + |expected|) of `expected`.
void expect_block_near(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected, const std::string& what) {
  ASSERT_EQ(actual.rows(), expected.rows()) << what;
  ASSERT_EQ(actual.cols(), expected.cols()) << what;
  for (Eigen::Index i = 0; i < expected.rows(); ++i) {
    for (Eigen::Index j = 0; j < expected.cols(); ++j) {
      EXPECT_NEAR(actual(i, j), expected(i, j), kJacobianTol * (1.0 + std::abs(expected(i, j))))
          << what << " (" << i << ", " << j << ")";
    }
  }
}

TEST(Linearize, InputNamesAreTheControlsInOrder) {
  EXPECT_EQ(linear_input_names(),
            (std::vector<std::string>{"elevator_rad", "aileron_rad", "rudder_rad", "throttle", "flaps_rad"}));
}

TEST(Linearize, QuaternionFormOfATorqueFreeBodyMatchesTheAnalyticJacobian) {
  const Model model = torque_free_model(EarthKind::flat);
  const StateVector x = flat_state();
  const LinearModel lm = linearize(model, x, Controls{});
  EXPECT_EQ(lm.state_names, model.state_names());
  ASSERT_EQ(lm.A.rows(), 13);
  const Mat3 R = R_NB_of(kEuler);
  const Vec4 q = x.segment<4>(6);
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(13, 13);
  expected.block<3, 3>(0, 3) = R;                 // p_dot by v
  expected.block<3, 3>(3, 3) = -S(kW_B);          // v_dot by v
  expected.block<3, 3>(3, 10) = S(kV_B);          // v_dot by w
  expected.block<3, 3>(10, 10) = dwdot_dw(kW_B);  // w_dot by w
  // q_dot = 1/2 q (x) (0, w) + k (1 - |q|^2) q at |q| = 1: by q 1/2 Omega(w) - 2 k q q^T, by w
  // 1/2 [-q_v^T; q_w I + S(q_v)].
  const double wx = kW_B.x(), wy = kW_B.y(), wz = kW_B.z();
  Eigen::Matrix4d Omega;
  Omega << 0, -wx, -wy, -wz, wx, 0, wz, -wy, wy, -wz, 0, wx, wz, wy, -wx, 0;
  expected.block<4, 4>(6, 6) = 0.5 * Omega - 2.0 * kQuaternionNormGain * q * q.transpose();
  const Vec3 qv = q.tail<3>();
  expected.block<1, 3>(6, 10) = -0.5 * qv.transpose();
  expected.block<3, 3>(7, 10) = 0.5 * (q[0] * Mat3::Identity() + S(qv));
  // Every block but d(p_dot, v_dot)/dq (the derivative of the normalised R(q / |q|)).
  const std::vector<int> rows_pv = {0, 1, 2, 3, 4, 5}, rows_qw = {6, 7, 8, 9, 10, 11, 12};
  const std::vector<int> cols_not_q = {0, 1, 2, 3, 4, 5, 10, 11, 12}, all = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  expect_block_near(lm.A(rows_pv, cols_not_q), expected(rows_pv, cols_not_q), "A (p, v rows)");
  expect_block_near(lm.A(rows_qw, all), expected(rows_qw, all), "A (q, w rows)");
  // No force components: nothing depends on the controls.
  EXPECT_EQ(lm.B, Eigen::MatrixXd::Zero(13, 5));
}

TEST(Linearize, EulerFormOfATorqueFreeBodyMatchesTheAnalyticJacobian) {
  const Model model = torque_free_model(EarthKind::flat);
  LinearizeOptions options;
  options.form = AttitudeForm::euler;
  const LinearModel lm = linearize(model, flat_state(), Controls{}, options);
  EXPECT_EQ(lm.state_names,
            (std::vector<std::string>{"north_m", "east_m", "down_m", "u_mps", "v_mps", "w_mps", "roll_rad", "pitch_rad",
                                      "yaw_rad", "p_radps", "q_radps", "r_radps"}));
  const Mat3 R = R_NB_of(kEuler);
  const Vec3 g_N(0.0, 0.0, kG);
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(12, 12);
  expected.block<3, 3>(0, 3) = R;
  expected.block<3, 3>(3, 3) = -S(kW_B);
  expected.block<3, 3>(3, 9) = S(kV_B);
  for (int k = 0; k < 3; ++k) {
    expected.block<3, 1>(0, 6 + k) = dR_NB(kEuler, k) * kV_B;             // R_NB v by the angles
    expected.block<3, 1>(3, 6 + k) = dR_NB(kEuler, k).transpose() * g_N;  // R_BN g by the angles
  }
  expected.block<3, 1>(6, 6) = E_of(kEuler.roll, kEuler.pitch, 0) * kW_B;
  expected.block<3, 1>(6, 7) = E_of(kEuler.roll, kEuler.pitch, 1) * kW_B;
  expected.block<3, 3>(6, 9) = E_of(kEuler.roll, kEuler.pitch);
  expected.block<3, 3>(9, 9) = dwdot_dw(kW_B);
  expect_block_near(lm.A, expected, "A");
}

TEST(Linearize, EulerFormOverTheRotatingEllipsoidMatchesTheAnalyticBlocks) {
  // Over the ellipsoid the velocity equation has the Coriolis term and the rates w_XB = w_IB -
  // R_BE w_IE: d(v_dot)/dv = -2 S(R_BE w_IE) - S(w_EB_B), d(v_dot)/dw = S(v); the Euler form's
  // p, q, r are the model's w_IB_B, so d(euler_dot)/dw = E; its position is in the tangent plane at
  // No: d(p_N_dot)/dv = R_NE(No) R_EN(Bo) R_NB.
  const Model model = torque_free_model(EarthKind::ellipsoidal);
  const LocalNed& ned = model.local_ned();
  const Vec3 p_E = ned.calc_p_EoP_E(kP_N);
  const Geodetic geo = calc_geodetic(p_E);
  const Mat3 R_EB = calc_R_EN(geo.lat, geo.lon) * R_NB_of(kEuler);
  StateVector x = StateVector::Zero(13);
  x.segment<3>(0) = p_E;
  x.segment<3>(3) = kV_B;
  x.segment<4>(6) = to_wxyz(calc_q_from_R(R_EB));
  x.segment<3>(10) = kW_B;
  LinearizeOptions options;
  options.form = AttitudeForm::euler;
  const LinearModel lm = linearize(model, x, Controls{}, options);
  const Vec3 w_IE_B = R_EB.transpose() * Vec3(0.0, 0.0, model.environment().earth.ellipsoid.omega);
  expect_block_near(lm.A.block(0, 3, 3, 3), ned.R_EN().transpose() * R_EB, "d(p_N_dot)/dv");
  expect_block_near(lm.A.block(3, 3, 3, 3), -2.0 * S(w_IE_B) - S(kW_B - w_IE_B), "d(v_dot)/dv");
  expect_block_near(lm.A.block(3, 9, 3, 3), S(kV_B), "d(v_dot)/dw");
  expect_block_near(lm.A.block(6, 9, 3, 3), E_of(kEuler.roll, kEuler.pitch), "d(euler_dot)/dw");
  expect_block_near(lm.A.block(9, 9, 3, 3), dwdot_dw(kW_B), "d(w_dot)/dw");
  expect_block_near(lm.A.block(9, 0, 3, 9), Eigen::MatrixXd::Zero(3, 9), "d(w_dot)/d(p, v, angles)");
}

TEST(Linearize, OutputsHaveTheAnalyticGradients) {
  const Model model = torque_free_model(EarthKind::flat);
  // Yaw 2e-6 rad short of pi: the yaw step (6e-6 rad) crosses the wrap at +-pi, which the
  // derivative of the yaw and course outputs must not see.
  const EulerAngles e{kEuler.roll, kEuler.pitch, kPi - 2e-6};
  LinearizeOptions options;
  options.form = AttitudeForm::euler;
  options.outputs = {"airspeed_mps", "alpha_rad", "beta_rad", "gamma_rad", "course_rad", "h_m",  "roll_rad",
                     "pitch_rad",    "yaw_rad",   "p_radps",  "q_radps",   "r_radps",    "u_mps"};
  const LinearModel lm = linearize(model, flat_state(e), Controls{}, options);
  EXPECT_EQ(lm.output_names, options.outputs);
  ASSERT_EQ(lm.C.rows(), 13);
  ASSERT_EQ(lm.C.cols(), 12);
  const double u = kV_B.x(), v = kV_B.y(), w = kV_B.z(), Va = kV_B.norm();
  const double cos_beta = std::sqrt(u * u + w * w) / Va;
  // Ground velocity in N and its gradient by (v_B, angles): [R, dR_k v].
  const Mat3 R = R_NB_of(e);
  const Vec3 vN = R * kV_B;
  Eigen::Matrix<double, 3, 6> dvN;
  dvN.leftCols<3>() = R;
  for (int k = 0; k < 3; ++k) {
    dvN.col(3 + k) = dR_NB(e, k) * kV_B;
  }
  const double H2 = vN.x() * vN.x() + vN.y() * vN.y(), H = std::sqrt(H2), S2 = H2 + vN.z() * vN.z();
  const Eigen::RowVector3d dcourse_dvN(-vN.y() / H2, vN.x() / H2, 0.0);
  const Eigen::RowVector3d dgamma_dvN(vN.z() * vN.x() / (H * S2), vN.z() * vN.y() / (H * S2), -H / S2);

  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(13, 12);
  expected.block<1, 3>(0, 3) = kV_B.transpose() / Va;
  expected(1, 3) = -w / (u * u + w * w);
  expected(1, 5) = u / (u * u + w * w);
  expected.block<1, 3>(2, 3) = (Vec3::UnitY() / Va - v * kV_B / (Va * Va * Va)).transpose() / cos_beta;
  expected.block<1, 6>(3, 3) = dgamma_dvN * dvN;
  expected.block<1, 6>(4, 3) = dcourse_dvN * dvN;
  expected(5, 2) = -1.0;  // h = h0 - down
  for (int k = 0; k < 3; ++k) {
    expected(6 + k, 6 + k) = 1.0;  // roll, pitch, yaw
    expected(9 + k, 9 + k) = 1.0;  // p, q, r (flat Earth: w_NB_B = w_IB_B)
  }
  expected(12, 3) = 1.0;  // the state u_mps
  expect_block_near(lm.C, expected, "C");
  EXPECT_EQ(lm.D, Eigen::MatrixXd::Zero(13, 5));
}

TEST(Linearize, UnknownOutputNameThrowsListingTheValidNames) {
  const Model model = torque_free_model(EarthKind::flat);
  LinearizeOptions options;
  options.outputs = {"airspeed_mps", "altitude_ft"};
  try {
    linearize(model, flat_state(), Controls{}, options);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& err) {
    const std::string msg = err.what();
    EXPECT_NE(msg.find("unknown output 'altitude_ft'"), std::string::npos) << msg;
    for (const char* name : {"airspeed_mps", "alpha_rad", "beta_rad", "gamma_rad", "course_rad", "h_m", "roll_rad",
                             "pitch_rad", "yaw_rad", "p_radps", "q_radps", "r_radps", "north_m", "qw"}) {
      EXPECT_NE(msg.find(name), std::string::npos) << name << " missing in: " << msg;
    }
  }
}

TEST(Linearize, WrongStateSizeThrows) {
  const Model model = torque_free_model(EarthKind::flat);
  EXPECT_THROW(linearize(model, StateVector::Zero(12), Controls{}), ConfigError);
}

// ------------------------------------------------------------------------------------------------
// The decoupled forms

const std::vector<std::string> kEulerNames = {"north_m",  "east_m",    "down_m",  "u_mps",   "v_mps",   "w_mps",
                                              "roll_rad", "pitch_rad", "yaw_rad", "p_radps", "q_radps", "r_radps"};
const std::vector<int> kLon = {3, 5, 10, 7, 2};  // u, w, q, pitch, down (h = -down)
const std::vector<int> kLat = {4, 9, 11, 6, 8};  // v, p, r, roll, yaw

/// A hand-made Euler-form model with two extra states; the lateral states couple neither to the
/// longitudinal ones nor to the extra states, so that the longitudinal part with the extra states
/// is a system of its own.
LinearModel hand_made_euler_model() {
  LinearModel e;
  e.state_names = kEulerNames;
  e.state_names.push_back("act_elevator_rad");
  e.state_names.push_back("filter");
  e.input_names = linear_input_names();
  e.output_names = {"y"};
  const int n = 14;
  e.A = Eigen::MatrixXd::Zero(n, n);
  e.B = Eigen::MatrixXd::Zero(n, 5);
  std::vector<int> sub = kLon;
  sub.push_back(12);
  sub.push_back(13);
  // A stable, diagonally dominant longitudinal-plus-extras block with couplings both ways.
  const double off[7][7] = {{-2.0, 0.3, -0.2, 0.1, 0.05, 0.4, -0.1}, {0.2, -3.0, 0.5, -0.3, 0.02, 0.6, 0.2},
                            {0.1, -0.4, -4.0, 0.2, 0.01, 0.9, 0.3},  {0.0, 0.0, 1.0, -2.5, 0.0, 0.0, 0.1},
                            {0.05, -0.3, 0.0, 0.4, -1.5, 0.1, 0.0},  {0.0, 0.0, 0.0, 0.0, 0.0, -50.0, 0.0},
                            {0.3, 0.1, 0.2, 0.0, 0.1, 0.5, -6.0}};
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      e.A(sub[i], sub[j]) = off[i][j];
    }
  }
  for (int k = 0; k < 5; ++k) {
    e.A(kLat[k], kLat[k]) = -1.0 - k;  // lateral: decoupled, stable
  }
  e.B(12, 0) = 50.0;  // the elevator actuator: (cmd - delta) / 0.02
  e.B(3, 3) = 8.0;    // throttle on u
  e.B(13, 3) = 0.7;   // and on the filter
  e.C = Eigen::MatrixXd::Zero(1, n);
  e.C(0, 2) = -1.0;  // y = -down + 0.5 filter
  e.C(0, 13) = 0.5;
  e.D = Eigen::MatrixXd::Zero(1, 5);
  e.D(0, 3) = 0.25;
  return e;
}

TEST(LinearizeDecoupled, ResidualizationKeepsTheSteadyStateGain) {
  // Holding the extra states at their quasi-steady values changes the dynamics but not the
  // steady state: -A_r^-1 B_r equals the full model's -A^-1 B on the kept states (h = -down), and
  // likewise for the outputs, C_r (-A_r^-1 B_r) + D_r = C (-A^-1 B) + D.
  const LinearModel e = hand_made_euler_model();
  std::vector<int> sub = kLon;
  sub.push_back(12);
  sub.push_back(13);
  const std::vector<int> inputs = {0, 3};
  const Eigen::MatrixXd A = e.A(sub, sub);
  const Eigen::MatrixXd G_full = -A.inverse() * e.B(sub, inputs);  // 7 x 2
  const LinearModel lon = longitudinal(e);
  EXPECT_EQ(lon.state_names, (std::vector<std::string>{"u_mps", "w_mps", "q_radps", "pitch_rad", "h_m"}));
  EXPECT_EQ(lon.input_names, (std::vector<std::string>{"elevator_rad", "throttle"}));
  const Eigen::MatrixXd G_lon = -lon.A.inverse() * lon.B;
  for (int i = 0; i < 5; ++i) {
    const double sign = i == 4 ? -1.0 : 1.0;
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(G_lon(i, j), sign * G_full(i, j), 1e-12 * (1.0 + std::abs(G_full(i, j)))) << i << ", " << j;
    }
  }
  const Eigen::MatrixXd Y_full = e.C(Eigen::all, sub) * G_full + e.D(Eigen::all, inputs);
  const Eigen::MatrixXd Y_lon = lon.C * G_lon + lon.D;
  EXPECT_NEAR(Y_lon(0, 0), Y_full(0, 0), 1e-12);
  EXPECT_NEAR(Y_lon(0, 1), Y_full(0, 1), 1e-12);
}

TEST(LinearizeDecoupled, HeightIsMinusDown) {
  const LinearModel e = hand_made_euler_model();
  LinearModel no_extras = e;  // the same without the extra states: nothing to residualize
  no_extras.state_names.resize(12);
  no_extras.A = e.A.topLeftCorner(12, 12);
  no_extras.B = e.B.topRows(12);
  no_extras.C = e.C.leftCols(12);
  const LinearModel lon = longitudinal(no_extras);
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      const double sign = (i == 4) != (j == 4) ? -1.0 : 1.0;
      EXPECT_EQ(lon.A(i, j), sign * e.A(kLon[i], kLon[j])) << i << ", " << j;
    }
    EXPECT_EQ(lon.B(i, 1), (i == 4 ? -1.0 : 1.0) * e.B(kLon[i], 3));
  }
  EXPECT_EQ(lon.C(0, 4), 1.0);  // y = -down = h
  const LinearModel lat = lateral(no_extras);
  EXPECT_EQ(lat.state_names, (std::vector<std::string>{"v_mps", "p_radps", "r_radps", "roll_rad", "yaw_rad"}));
  EXPECT_EQ(lat.input_names, (std::vector<std::string>{"aileron_rad", "rudder_rad"}));
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(lat.A(k, k), -1.0 - k);
  }
}

TEST(LinearizeDecoupled, FirstOrderActuatorGivesTheDirectControlEffect) {
  // delta_dot = (cmd - delta) / tau, q_dot = M_delta delta: A21 = 0, A22 = -1/tau, B2 = 1/tau, so
  // A_r = A11 and B_r = B1 - A12 A22^-1 B2 = M_delta, whatever tau.
  for (const double tau : {0.02, 0.5}) {
    LinearModel e;
    e.state_names = kEulerNames;
    e.state_names.push_back("act_elevator_rad");
    e.input_names = linear_input_names();
    e.A = Eigen::MatrixXd::Zero(13, 13);
    e.B = Eigen::MatrixXd::Zero(13, 5);
    e.A(10, 10) = -5.0;
    e.A(10, 12) = -36.0;  // M_delta (rad/s^2 per rad)
    e.A(12, 12) = -1.0 / tau;
    e.B(12, 0) = 1.0 / tau;
    const LinearModel lon = longitudinal(e);
    EXPECT_NEAR(lon.B(2, 0), -36.0, 1e-12);
    EXPECT_EQ(lon.A(2, 2), -5.0);
    EXPECT_EQ(lon.C.rows(), 0);
  }
}

TEST(LinearizeDecoupled, ExtraStateThatDrivesNothingIsLeftOut) {
  // A discrete gust's penetration distance outside the gust: x_dot = V (a pure integrator of the
  // velocity, A22 singular) that nothing reads. Leaving it out is exact: the result equals the
  // model without it.
  LinearModel e = hand_made_euler_model();
  e.A.col(13).setZero();
  e.C.col(13).setZero();
  e.A(13, 3) = 1.0;  // integrates u
  LinearModel without = e;
  without.state_names.resize(13);
  without.A = e.A.topLeftCorner(13, 13);
  without.B = e.B.topRows(13);
  without.C = e.C.leftCols(13);
  const LinearModel a = longitudinal(e), b = longitudinal(without);
  EXPECT_TRUE(a.A.allFinite());
  EXPECT_EQ(a.A, b.A);
  EXPECT_EQ(a.B, b.B);
  EXPECT_EQ(a.C, b.C);
  EXPECT_EQ(a.D, b.D);
}

TEST(LinearizeDecoupled, SingularExtraStateThatDrivesSomethingGivesNaN) {
  LinearModel e = hand_made_euler_model();
  e.A(13, 13) = 0.0;  // the filter becomes a pure integrator, and it still drives the rigid body
  e.A(13, 12) = 0.0;
  const LinearModel lon = longitudinal(e);
  EXPECT_TRUE(lon.A.array().isNaN().all());
  EXPECT_TRUE(lon.B.array().isNaN().all());
}

TEST(LinearizeDecoupled, QuaternionFormIsRefused) {
  const Model model = torque_free_model(EarthKind::flat);
  const LinearModel q = linearize(model, flat_state(), Controls{});
  EXPECT_THROW(longitudinal(q), ConfigError);
  EXPECT_THROW(lateral(q), ConfigError);
}

}  // namespace
}  // namespace uavdyn
