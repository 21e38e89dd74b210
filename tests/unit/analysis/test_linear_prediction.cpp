// The linear model predicts the nonlinear response to a small elevator doublet from a trim.
//
// The Euler-form linearization of the whole model (actuators included) is flown with RK4 at the
// same step as the nonlinear model. What remains between the two is the second-order part of
// the response: it must be small (below 1 % of the pitch-rate response for a 0.5 deg doublet),
// and it must scale with the square of the amplitude (doubling the doublet multiplies it by
// 4, within 10 %): a wrong entry of A or B would leave a first-order error, which scales by 2.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "trim_fixture.hpp"
#include "uavdyn/analysis/linearize.hpp"
#include "uavdyn/analysis/trim.hpp"
#include "uavdyn/math/euler.hpp"
#include "uavdyn/sim/simulator.hpp"

namespace uavdyn {
namespace {

constexpr double kStep = 0.01;
constexpr double kDuration = 10.0;

Controls doublet(const Controls& trim, double amplitude, double t) {
  Controls u = trim;
  if (t >= 1.0 && t < 1.5) {
    u.elevator += amplitude;
  } else if (t >= 1.5 && t < 2.0) {
    u.elevator -= amplitude;
  }
  return u;
}

struct Errors {
  double q_error = 0.0;     // max |q_nonlinear - q_linear| (rad/s)
  double q_response = 0.0;  // max |q_nonlinear - q_trim| (rad/s)
  double theta_error = 0.0;
};

Errors compare(double amplitude) {
  const Model m = test::book_model("aerosonde");
  const TrimResult r = trim(m, TrimSpec::steady(25.0));
  EXPECT_TRUE(r.converged);
  LinearizeOptions options;
  options.form = AttitudeForm::euler;
  const LinearModel lin = linearize(m, r.state, r.controls, options);
  const int q_index = 10, theta_index = 7;  // [.., roll, pitch, yaw, p, q, r, ..]
  EXPECT_EQ(lin.state_names[static_cast<std::size_t>(q_index)], "q_radps");
  EXPECT_EQ(lin.state_names[static_cast<std::size_t>(theta_index)], "pitch_rad");

  // Linear: dx' = A dx + B du, du = (d_elevator, 0, 0, 0, 0), RK4 with du held over a step.
  Eigen::VectorXd dx = Eigen::VectorXd::Zero(lin.A.rows());
  std::vector<double> q_linear, theta_linear;
  SimSettings settings;
  settings.duration = kDuration;
  settings.step = kStep;
  settings.output_interval = kStep;
  Errors e;
  const EulerAngles trim_euler = calc_euler_from_R_NB(m.calc_flight_condition(0.0, r.state).R_NB);
  double t_lin = 0.0;
  const SimResult run = simulate(
      m, r.state, settings, [&](double t) { return doublet(r.controls, amplitude, t); },
      [&](const FlightCondition& fc, const StateVector&) {
        // Advance the linear model to fc.t (the samples are one step apart).
        while (t_lin < fc.t - 1e-9) {
          Eigen::VectorXd du = Eigen::VectorXd::Zero(lin.B.cols());
          du[0] = doublet(r.controls, amplitude, t_lin).elevator - r.controls.elevator;
          auto f = [&](const Eigen::VectorXd& x) { return Eigen::VectorXd(lin.A * x + lin.B * du); };
          const Eigen::VectorXd k1 = f(dx), k2 = f(dx + 0.5 * kStep * k1), k3 = f(dx + 0.5 * kStep * k2),
                                k4 = f(dx + kStep * k3);
          dx += kStep / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
          t_lin += kStep;
        }
        const double dq = fc.w_NB_B.y() - r.state[11];
        const double dtheta = calc_euler_from_R_NB(fc.R_NB).pitch - trim_euler.pitch;
        e.q_response = std::max(e.q_response, std::abs(dq));
        e.q_error = std::max(e.q_error, std::abs(dq - dx[q_index]));
        e.theta_error = std::max(e.theta_error, std::abs(dtheta - dx[theta_index]));
      });
  EXPECT_EQ(run.reason, StopReason::completed) << run.message;
  return e;
}

TEST(LinearPrediction, DoubletResponse) {
  const double amplitude = 0.5 / 57.29577951308232;
  const Errors small = compare(amplitude);
  const Errors large = compare(2.0 * amplitude);
  EXPECT_GT(small.q_response, 0.01);  // a real response: some 0.05 rad/s
  EXPECT_LT(small.q_error, 0.01 * small.q_response);
  const double ratio = large.q_error / small.q_error;
  EXPECT_NEAR(ratio, 4.0, 0.4) << "q error " << small.q_error << " -> " << large.q_error;
  EXPECT_NEAR(large.theta_error / small.theta_error, 4.0, 0.4);
}

}  // namespace
}  // namespace uavdyn
