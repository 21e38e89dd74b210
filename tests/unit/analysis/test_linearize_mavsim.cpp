// The Aerosonde's longitudinal and lateral models at mavsim's published trim (Va = 25 m/s,
// gamma = 0), against the published A_lon, B_lon, A_lat, B_lat (published_aerosonde.hpp for the
// source and the numbers).
//
// How mavsim computes them (chap5 compute_models.py, and confirmed below): forward differences of
// its f_euler with the step eps = 0.01 in every state and input, the Euler-angle rates through a
// finite-difference Jacobian of its quaternion-to-Euler map. A forward difference is first order:
// F(eps) = f' + eps/2 f'' + eps^2/6 f''' + ..., so the published entries carry errors up to 5 %
// (A_lon[1][3] = d(w_dot)/d(theta): -g sin(theta) = -0.4904, published -0.5394 = -0.4904 -
// eps/2 g cos(theta)). The tests:
//  1. mavsim's scheme applied to our model (f_euler below, written from Model::calc_derivative and
//     the Euler-rate formula) reproduces every published entry to its printed digits: our model is
//     mavsim's model, and the scheme is identified. Two documented exceptions (see kAllowance...).
//  2. linearize() agrees with each published entry within the printed precision plus 1.5 times
//     that entry's forward-difference error, estimated a posteriori by Richardson's rule
//     E = 2 (F(eps) - F(eps/2)) (exact for the eps term, 1.5 times the eps^2 term), plus the same
//     exceptions.
//  3. The entries that are kinematics or gravity alone, and the throttle column (the propeller
//     written out), equal their hand formulas to 1e-9.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "published_aerosonde.hpp"
#include "uavdyn/analysis/linearize.hpp"
#include "uavdyn/dynamics/state.hpp"
#include "uavdyn/math/kinematics.hpp"

namespace uavdyn {
namespace {

using namespace published;

constexpr double kMavsimStep = 0.01;  // compute_models.py df_dx, df_du

/// Printed precision: A_lon and B's entries have 8 decimals, A_lat's 9 significant digits; half a
/// unit of either is at most 5e-9 (1 + |x|).
double printed_tol(double x) { return 5e-9 * (1.0 + std::abs(x)); }

/// Exception 1: mavsim's Euler-angle rates come from a finite-difference Jacobian of its
/// quaternion-to-Euler map (step of its own), not from euler_dot = E(phi, theta) w; its rows
/// theta_dot (lon) and phi_dot, psi_dot (lat) are off by up to 2.6e-5 (A_lon[3][2] = 0.99997406
/// for the exact cos(phi) = 1). The exact values are tested in test 3.
constexpr double kAllowanceEulerRateRows = 3e-5;
/// Exception 2: the published v column of A_lat (d/dv of v_dot, p_dot, r_dot) is 8.0e-8 (relative)
/// larger than the forward difference of our model, the same factor in all three entries. That is
/// what (eps^2/6) (beta_m''' - beta''') V0 gives (eps = 0.01, V0 = sqrt(u^2 + w^2) = 25 m/s) for a
/// sideslip beta_m = asin(v / V0) evaluated with the unperturbed airspeed instead of our
/// asin(v / Va) = atan(v / V0): beta_m''' - beta''' = 3 / V0^3. The cause inside mavsim is not
/// known (its chap4 wind check also prints a beta that differs from asin(v_r / Va)).
constexpr double kAllowanceSideslipColumn = 1.2e-7;  // relative

/// mavsim's f_euler with our model: Euler state e = [pn, pe, pd, u, v, w, phi, theta, psi, p, q,
/// r], inputs d = [delta_e, delta_a, delta_r, delta_t]; the attitude enters through its quaternion,
/// the actuator states are settled at the inputs (mavsim has no actuators: the direct effect),
/// the Euler-angle rates are E(phi, theta) w.
Eigen::VectorXd f_euler(const Model& model, const Eigen::VectorXd& e, const Eigen::Vector4d& d) {
  const EulerAngles angles{e[6], e[7], e[8]};
  StateVector x = StateVector::Zero(model.state_count());
  x.segment<6>(0) = e.head<6>();
  x.segment<4>(6) = to_wxyz(calc_q_from_euler(angles));
  x.segment<3>(10) = e.segment<3>(9);
  const Controls u{d[0], d[1], d[2], d[3], 0.0};
  model.settle_extra_states(0.0, u, x);
  StateVector xdot(x.size());
  model.calc_derivative(0.0, x, u, StepInputs{}, xdot);
  Eigen::VectorXd f(12);
  f << xdot.head<6>(), calc_euler_rates(angles, e.segment<3>(9)).rates, xdot.segment<3>(10);
  return f;
}

struct Jacobians {
  Eigen::MatrixXd A, B;
};

/// mavsim's df_dx, df_du: forward differences with step eps.
Jacobians forward_jacobians(const Model& model, const Eigen::VectorXd& e0, const Eigen::Vector4d& d0, double eps) {
  const Eigen::VectorXd f0 = f_euler(model, e0, d0);
  Jacobians J{Eigen::MatrixXd(12, 12), Eigen::MatrixXd(12, 4)};
  for (int j = 0; j < 12; ++j) {
    Eigen::VectorXd e = e0;
    e[j] += eps;
    J.A.col(j) = (f_euler(model, e, d0) - f0) / eps;
  }
  for (int j = 0; j < 4; ++j) {
    Eigen::Vector4d d = d0;
    d[j] += eps;
    J.B.col(j) = (f_euler(model, e0, d) - f0) / eps;
  }
  return J;
}

/// compute_ss_model's extraction: lon [u, w, q, theta, h = -pd], [delta_e, delta_t]; lat
/// [v, p, r, phi, psi], [delta_a, delta_r].
struct Decoupled {
  Eigen::MatrixXd A_lon, B_lon, A_lat, B_lat;
};
Decoupled extract(const Jacobians& J) {
  const std::vector<int> lon = {3, 5, 10, 7, 2}, lat = {4, 9, 11, 6, 8}, ulon = {0, 3}, ulat = {1, 2};
  Eigen::VectorXd s = Eigen::VectorXd::Ones(5);
  s[4] = -1.0;
  return {s.asDiagonal() * J.A(lon, lon) * s.asDiagonal(), s.asDiagonal() * J.B(lon, ulon), J.A(lat, lat),
          J.B(lat, ulat)};
}

class MavsimTrim : public ::testing::Test {
 protected:
  void SetUp() override {
    x_ = trim_state(model_);
    e0_ = Eigen::VectorXd::Zero(12);
    e0_.head<6>() = x_.head<6>();
    e0_[7] = kThetaTrim;
    d0_ << kTrimInput.elevator, kTrimInput.aileron, kTrimInput.rudder, kTrimInput.throttle;
    LinearizeOptions options;
    options.form = AttitudeForm::euler;
    const LinearModel e = linearize(model_, x_, kTrimInput, options);
    lon_ = longitudinal(e);
    lat_ = lateral(e);
  }
  Model model_ = aerosonde_model();
  StateVector x_;
  Eigen::VectorXd e0_;
  Eigen::Vector4d d0_;
  LinearModel lon_, lat_;
};

TEST_F(MavsimTrim, PublishedPointAndResidualsAreReproduced) {
  // The full-precision Va, alpha, theta round to the printed trim_state.
  const double printed[13] = {0.0, 0.0, -100.0, 24.968743, 0.0, 1.249755, 0.999687, 0.0, 0.025003, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < 13; ++i) {
    EXPECT_NEAR(x_[i], printed[i], 5e-7) << i;
  }
  // f_euler_at_trim_residual (9 significant digits): the published checks were evaluated at this
  // point, with the trim inputs as printed.
  const double published_residual[6] = {-0.000512768098, 0.00158782607,   0.00998742522,
                                        -4.98388573e-05, -1.47473075e-06, 0.000251707628};
  const Eigen::VectorXd f = f_euler(model_, e0_, d0_);
  const int index[6] = {3, 4, 5, 9, 10, 11};  // u, v, w, p, q, r dots
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(f[index[k]], published_residual[k], 5e-9 * std::abs(published_residual[k]) + 1e-16) << k;
  }
}

/// Tolerance allowance of exception 1 or 2 for entry (i, j) of the named matrix.
double allowance(const std::string& which, int i, int j, double published_value) {
  if ((which == "A_lon" && i == 3) || (which == "A_lat" && (i == 3 || i == 4))) {
    return kAllowanceEulerRateRows;
  }
  if (which == "A_lat" && j == 0) {
    return kAllowanceSideslipColumn * std::abs(published_value);
  }
  return 0.0;
}

TEST_F(MavsimTrim, MavsimsForwardDifferenceOfOurModelReproducesThePublishedMatrices) {
  const Decoupled F = extract(forward_jacobians(model_, e0_, d0_, kMavsimStep));
  const auto check = [](const std::string& which, const Eigen::MatrixXd& ours, const Eigen::MatrixXd& pub) {
    for (Eigen::Index i = 0; i < pub.rows(); ++i) {
      for (Eigen::Index j = 0; j < pub.cols(); ++j) {
        const int ii = static_cast<int>(i), jj = static_cast<int>(j);
        EXPECT_NEAR(ours(i, j), pub(i, j), printed_tol(pub(i, j)) + allowance(which, ii, jj, pub(i, j)))
            << which << "[" << i << "][" << j << "]";
      }
    }
  };
  check("A_lon", F.A_lon, to_matrix(kALon));
  check("B_lon", F.B_lon, to_matrix(kBLon));
  check("A_lat", F.A_lat, to_matrix(kALat));
  check("B_lat", F.B_lat, to_matrix(kBLat));
}

TEST_F(MavsimTrim, LinearizeAgreesWithThePublishedMatricesWithinMavsimsForwardDifferenceError) {
  const Decoupled F = extract(forward_jacobians(model_, e0_, d0_, kMavsimStep));
  const Decoupled F2 = extract(forward_jacobians(model_, e0_, d0_, kMavsimStep / 2.0));
  const auto check = [](const std::string& which, const Eigen::MatrixXd& ours, const Eigen::MatrixXd& pub,
                        const Eigen::MatrixXd& f1, const Eigen::MatrixXd& f2) {
    for (Eigen::Index i = 0; i < pub.rows(); ++i) {
      for (Eigen::Index j = 0; j < pub.cols(); ++j) {
        const double E = 2.0 * (f1(i, j) - f2(i, j));  // Richardson estimate of the forward error
        const int ii = static_cast<int>(i), jj = static_cast<int>(j);
        EXPECT_NEAR(ours(i, j), pub(i, j),
                    printed_tol(pub(i, j)) + 1.5 * std::abs(E) + allowance(which, ii, jj, pub(i, j)))
            << which << "[" << i << "][" << j << "], forward-difference error estimate " << E;
      }
    }
  };
  check("A_lon", lon_.A, to_matrix(kALon), F.A_lon, F2.A_lon);
  check("B_lon", lon_.B, to_matrix(kBLon), F.B_lon, F2.B_lon);
  check("A_lat", lat_.A, to_matrix(kALat), F.A_lat, F2.A_lat);
  check("B_lat", lat_.B, to_matrix(kBLat), F.B_lat, F2.B_lat);
}

TEST_F(MavsimTrim, KinematicAndGravityEntriesAndTheThrottleColumnEqualTheirHandFormulas) {
  // Central differences of smooth functions with the documented steps: ~1e-10 relative.
  constexpr double kTol = 1e-9;
  const double th = kThetaTrim, u = x_[3], w = x_[5];
  const auto near = [&](double ours, double hand, const char* what) {
    EXPECT_NEAR(ours, hand, kTol * (1.0 + std::abs(hand))) << what;
  };
  near(lon_.A(0, 3), -kG * std::cos(th), "X_theta = -g cos(theta)");  // published -9.79511927
  near(lon_.A(1, 3), -kG * std::sin(th), "Z_theta = -g sin(theta)");  // published -0.53938541
  near(lon_.A(3, 2), 1.0, "theta_dot by q = cos(phi)");               // published 0.99997406
  near(lon_.A(4, 0), std::sin(th), "h_dot by u");
  near(lon_.A(4, 1), -std::cos(th), "h_dot by w");
  near(lon_.A(4, 3), u * std::cos(th) + w * std::sin(th), "h_dot by theta");  // published 24.99958361
  for (int j : {0, 1, 3, 4}) {
    near(lon_.A(3, j), 0.0, "theta_dot by u, w, theta, h");
  }
  near(lon_.B(0, 1), hand_thrust(kVaTrim, kTrimInput.throttle).dT_ddt / kMass, "X_delta_t = dT/d(delta_t) / m");
  near(lat_.A(0, 1), w, "Y_p = w (C_Y_p = 0)");
  near(lat_.A(0, 2), -u, "Y_r = -u (C_Y_r = 0)");
  near(lat_.A(0, 3), kG * std::cos(th), "Y_phi = g cos(theta)");  // published 9.79757127
  near(lat_.A(3, 1), 1.0, "phi_dot by p");                        // published 0.999999666
  near(lat_.A(3, 2), std::tan(th), "phi_dot by r = cos(phi) tan(theta)");
  near(lat_.A(4, 1), 0.0, "psi_dot by p");
  near(lat_.A(4, 2), 1.0 / std::cos(th), "psi_dot by r = cos(phi) / cos(theta)");  // published 1.00125153
}

}  // namespace
}  // namespace uavdyn
