// Tests of uavdyn/analysis/transfer_functions.hpp at mavsim's published Aerosonde trim
// (published_aerosonde.hpp): against the published tf_coeffs, and against the coefficients'
// closed forms written out here (Beard & McLain 2012, sec. 5.4, with mavsim's propeller).
//
// What the published numbers are (mavsim chap5 compute_models.py compute_tf_model): closed forms
// evaluated at Va_trim, alpha_trim, theta_trim (printed to 16 digits) and the trim inputs (printed
// to 6 decimals, and the published checks were evaluated with them as printed: see
// test_linearize_mavsim.cpp, PublishedPointAndResidualsAreReproduced), except
//  - a_V1 = rho Va S (C_D_0 + C_D_alpha alpha + C_D_delta_e delta_e) / m - dT/dVa / m: the LINEAR
//    drag, while mavsim's simulation (and our airframe) use the quadratic polar;
//  - dT/dVa and dT/d(delta_t) (hence a_V1 and a_V2 = dT/d(delta_t) / m) are forward differences
//    of the thrust with the step 0.01, and leave out the factor cos(alpha) cos(beta) with which
//    the thrust along x_B enters dVa/dt = v_AB . v_AB_dot / Va.
// Our coefficients are the exact derivatives of the model (definitions in docs/models.md,
// "Transfer functions").
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "published_aerosonde.hpp"
#include "uavdyn/analysis/linearize.hpp"
#include "uavdyn/analysis/transfer_functions.hpp"
#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/core/error.hpp"

namespace uavdyn {
namespace {

using namespace published;

// tf_coeffs and the thrust derivatives (chap5_trim_Va25_gamma0), printed in full.
constexpr double kAPhi1 = 22.62885095683996, kAPhi2 = 130.88368124853207;
constexpr double kATheta1 = 5.294738359662443, kATheta2 = 99.94742395724161, kATheta3 = -36.11239040790846;
constexpr double kAV1 = 0.2817100013494505, kAV2 = 8.20722086381344, kAV3 = 9.809999999999892;
constexpr double kDTdVa = -2.3521982958853327, kDTdDeltaT = 90.27942950194785;

// a_phi1, a_phi2, a_theta1..3 depend on the trim only through Va (16 digits; the moments are
// linear in p, q, alpha and the deflections, and the inputs' rounding does not enter them), and
// a_V3 through theta - alpha: the published closed forms and our central differences (of functions
// linear in the perturbation: no truncation error) agree to rounding (measured: at most 3e-12).
constexpr double kClosedFormTol = 1e-9;  // relative

TrimResult published_trim(const Model& model) {
  TrimResult t;
  t.converged = true;
  t.state = trim_state(model);
  t.controls = kTrimInput;
  return t;
}

class TransferFunctions : public ::testing::Test {
 protected:
  Model model_ = aerosonde_model();
  TrimResult trim_ = published_trim(model_);
  TransferFunctionCoefficients c_ = calc_transfer_function_coefficients(model_, trim_);
};

void expect_relative(double ours, double expected, double tol, const char* what) {
  EXPECT_NEAR(ours, expected, tol * std::abs(expected)) << what;
}

TEST_F(TransferFunctions, RollPitchAndGravityCoefficientsEqualThePublishedOnes) {
  expect_relative(c_.a_phi1, kAPhi1, kClosedFormTol, "a_phi1");
  expect_relative(c_.a_phi2, kAPhi2, kClosedFormTol, "a_phi2");
  expect_relative(c_.a_theta1, kATheta1, kClosedFormTol, "a_theta1");
  expect_relative(c_.a_theta2, kATheta2, kClosedFormTol, "a_theta2");
  expect_relative(c_.a_theta3, kATheta3, kClosedFormTol, "a_theta3");
  expect_relative(c_.a_V3, kAV3, 1e-13, "a_V3 = g cos(theta - alpha)");
}

TEST_F(TransferFunctions, PublishedThrustDerivativesAreForwardDifferencesOfMavsimsPropeller) {
  // The propeller written out (hand_thrust) with mavsim's step 0.01 reproduces them to rounding
  // (the thrust, ~1 N, to ~1e-15 N, divided by 0.01): the published a_V2 is dT/d(delta_t) / m.
  const HandThrust h = hand_thrust(kVaTrim, kTrimInput.throttle);
  const double fwd_Va = (hand_thrust(kVaTrim + 0.01, kTrimInput.throttle).T - h.T) / 0.01;
  const double fwd_dt = (hand_thrust(kVaTrim, kTrimInput.throttle + 0.01).T - h.T) / 0.01;
  expect_relative(fwd_Va, kDTdVa, 1e-10, "dT_dVa");
  expect_relative(fwd_dt, kDTdDeltaT, 1e-10, "dT_ddelta_t");
  expect_relative(kAV2, kDTdDeltaT / kMass, 1e-15, "a_V2 = dT_ddelta_t / m");
  // Their first-order errors: 1.4e-4 and 0.86 % of the exact derivatives.
  EXPECT_NEAR(fwd_Va / h.dT_dVa - 1.0, 1.41e-4, 0.01e-4);
  EXPECT_NEAR(fwd_dt / h.dT_ddt - 1.0, 8.62e-3, 0.01e-3);
}

TEST_F(TransferFunctions, AirspeedCoefficientsEqualTheirExactClosedForms) {
  // dVa/dt = (T cos(alpha) cos(beta) - D) / m - g sin(theta - alpha) (wings level, no wind):
  //   a_V1 = rho Va S C_D(alpha, delta_e) / m - cos(alpha) cos(beta) dT/dVa / m
  //   a_V2 = cos(alpha) cos(beta) dT/d(delta_t) / m
  // with the quadratic polar C_D = C_D_p + (C_L_0 + C_L_alpha alpha)^2 / (pi e AR) + C_D_delta_e
  // delta_e of data/airframes/aerosonde.yaml and the exact thrust derivatives (beta = 0).
  const HandThrust h = hand_thrust(kVaTrim, kTrimInput.throttle);
  const double AR = kB * kB / kS;
  const double CL = kCL0 + kCLalpha * kAlphaTrim;
  const double CD = kCDp + CL * CL / (kPi * kOswald * AR) + kCDdeltae * kTrimInput.elevator;
  const double ca = std::cos(kAlphaTrim);
  // Central differences of smooth functions (the root of the torque balance, the drag polar):
  // truncation ~eps^(2/3) relative.
  constexpr double kTol = 1e-8;
  expect_relative(c_.a_V1, kRho * kVaTrim * kS * CD / kMass - ca * h.dT_dVa / kMass, kTol, "a_V1");
  expect_relative(c_.a_V2, ca * h.dT_ddt / kMass, kTol, "a_V2");
}

TEST_F(TransferFunctions, PublishedAirspeedPoleIsTheLinearDragHandFormula) {
  // The published a_V1 = 0.28171 is reproduced by the closed form with the linear drag and the
  // published (forward-difference) dT/dVa, to rounding: its difference from ours (0.2205) is the
  // drag model (C_D 0.0428 linear against 0.0044 quadratic at this alpha), plus cos(alpha) (1.3e-3
  // relative on the thrust term) and the forward difference (1.4e-4 relative).
  const double CD_linear = kCD0Linear + kCDalphaLinear * kAlphaTrim + kCDdeltae * kTrimInput.elevator;
  expect_relative(kRho * kVaTrim * kS * CD_linear / kMass - kDTdVa / kMass, kAV1, 1e-14, "published a_V1");
  EXPECT_GT(kAV1 - c_.a_V1, 0.06);
}

TEST_F(TransferFunctions, SideslipCoefficientsEqualTheirClosedForms) {
  // beta_dot = ... : a_beta1 = -rho Va S C_Y_beta / (2 m cos(beta)), a_beta2 = rho Va S
  // C_Y_delta_r / (2 m cos(beta)) (Beard & McLain 2012, eq. 5.26), beta = 0; linear in v (at
  // v = 0 Va does not change to first order) and in the rudder.
  expect_relative(c_.a_beta1, -kRho * kVaTrim * kS * kCYbeta / (2.0 * kMass), kClosedFormTol, "a_beta1");
  expect_relative(c_.a_beta2, kRho * kVaTrim * kS * kCYdeltar / (2.0 * kMass), kClosedFormTol, "a_beta2");
}

TEST_F(TransferFunctions, CoefficientsAreTheEntriesOfTheResidualizedLinearModels) {
  // Two paths to the same derivatives: the transfer functions settle the actuators on each
  // perturbed command, longitudinal() and lateral() residualize the actuator states.
  LinearizeOptions options;
  options.form = AttitudeForm::euler;
  const LinearModel e = linearize(model_, trim_.state, trim_.controls, options);
  const LinearModel lon = longitudinal(e), lat = lateral(e);
  expect_relative(c_.a_phi1, -lat.A(1, 1), kClosedFormTol, "a_phi1 = -L_p");
  expect_relative(c_.a_phi2, lat.B(1, 0), kClosedFormTol, "a_phi2 = L_delta_a");
  expect_relative(c_.a_beta1, -lat.A(0, 0), kClosedFormTol, "a_beta1 = -Y_v");
  expect_relative(c_.a_theta1, -lon.A(2, 2), kClosedFormTol, "a_theta1 = -M_q");
  expect_relative(c_.a_theta3, lon.B(2, 0), kClosedFormTol, "a_theta3 = M_delta_e");
}

TEST_F(TransferFunctions, ActuatorLagDoesNotChangeTheCoefficients) {
  // The same airframe without actuator states: the deflections are the commands.
  Scenario sc = aerosonde_scenario();
  for (int k = 0; k < 3; ++k) {
    sc.vehicle.controls.actuators[static_cast<size_t>(k)].time_constant = 0.0;
  }
  const Model direct = build_model(sc);
  ASSERT_EQ(direct.state_count(), 13);
  const TransferFunctionCoefficients d = calc_transfer_function_coefficients(direct, published_trim(direct));
  const double ours[10] = {c_.a_phi1,   c_.a_phi2,   c_.a_beta1, c_.a_beta2, c_.a_theta1,
                           c_.a_theta2, c_.a_theta3, c_.a_V1,    c_.a_V2,    c_.a_V3};
  const double theirs[10] = {d.a_phi1,   d.a_phi2,   d.a_beta1, d.a_beta2, d.a_theta1,
                             d.a_theta2, d.a_theta3, d.a_V1,    d.a_V2,    d.a_V3};
  for (int k = 0; k < 10; ++k) {
    EXPECT_NEAR(ours[k], theirs[k], 1e-12 * std::abs(theirs[k])) << k;
  }
}

TEST_F(TransferFunctions, UnconvergedTrimGivesNaNAndAWrongStateThrows) {
  TrimResult t = trim_;
  t.converged = false;
  const TransferFunctionCoefficients c = calc_transfer_function_coefficients(model_, t);
  EXPECT_TRUE(std::isnan(c.a_phi1) && std::isnan(c.a_V1) && std::isnan(c.a_V3) && std::isnan(c.a_beta2));
  t.converged = true;
  t.state = StateVector::Zero(13);
  EXPECT_THROW(calc_transfer_function_coefficients(model_, t), ConfigError);
}

}  // namespace
}  // namespace uavdyn
