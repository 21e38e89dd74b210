// Beard & McLain's transfer-function coefficients from the model's own derivatives
// (docs/models.md, "Transfer functions").
#include "uavdyn/analysis/transfer_functions.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "analysis/internal/finite_difference.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/state.hpp"
#include "uavdyn/frames/wind_triangle.hpp"
#include "uavdyn/math/euler.hpp"

namespace uavdyn {
namespace {

using internal::calc_central_slope;

constexpr int kU = StateIndex::kVelocity, kV = StateIndex::kVelocity + 1;
constexpr int kP = StateIndex::kRates, kQ = StateIndex::kRates + 1;

/// A perturbed point of the trim: the state and the commands, with the extra states settled.
struct Point {
  StateVector x;
  Controls u;
};

/// The model's derivative at a point whose extra states are first settled (actuators at the
/// commands, rotor speeds steady: the quasi-steady extra states of longitudinal() and lateral()).
struct Evaluation {
  StateVector xdot;
  FlightCondition fc;
};

Evaluation evaluate(const Model& model, Point pt) {
  model.settle_extra_states(0.0, pt.u, pt.x);
  Evaluation ev{StateVector(pt.x.size()), model.calc_flight_condition(0.0, pt.x, pt.u, FlightConditionDetail::full)};
  model.calc_derivative(0.0, pt.x, pt.u, StepInputs{}, ev.xdot);
  return ev;
}

/// dVa/dt = v_AB_B . dv_AB_B/dt / Va for a uniform mean wind: v_AB_B = v_B - R_BN v_NA_N, and
/// d(R_BN v_NA_N)/dt = -w_NB_B x R_BN v_NA_N (wind shear and gusts left out).
double calc_airspeed_rate(const Evaluation& ev) {
  const Vec3 wind_B = ev.fc.R_NB.transpose() * ev.fc.v_NA_N;
  const Vec3 v_AB_B_dot = ev.xdot.segment<3>(kU) + ev.fc.w_NB_B.cross(wind_B);
  return ev.fc.v_AB_B.dot(v_AB_B_dot) / ev.fc.air.airspeed;
}

TransferFunctionCoefficients not_a_number() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {nan, nan, nan, nan, nan, nan, nan, nan, nan, nan};
}

}  // namespace

TransferFunctionCoefficients calc_transfer_function_coefficients(const Model& model, const TrimResult& trim) {
  if (trim.state.size() != model.state_count()) {
    throw ConfigError("calc_transfer_function_coefficients: the trim state has " + std::to_string(trim.state.size()) +
                      " entries: must have " + std::to_string(model.state_count()) + " (Model::state_count())");
  }
  if (!trim.converged) {
    return not_a_number();
  }
  const Point trim_point{trim.state, trim.controls};
  const Evaluation at_trim = evaluate(model, trim_point);
  const FlightCondition& fc = at_trim.fc;
  const Vec3 wind_part_B = fc.v_B - fc.v_AB_B;  // R_BN v_NA_N (and a gust, held)
  const AirData& air = fc.air;

  // Each coefficient is the slope of one derivative along one perturbation of the trim.
  const auto slope = [&](auto perturb, auto measure, double h) {
    return calc_central_slope(
        [&](double d) {
          Point pt = trim_point;
          perturb(pt, d);
          return measure(evaluate(model, pt));
        },
        h);
  };
  const auto p_dot = [](const Evaluation& ev) { return ev.xdot[kP]; };
  const auto q_dot = [](const Evaluation& ev) { return ev.xdot[kQ]; };
  const auto v_dot = [](const Evaluation& ev) { return ev.xdot[kV]; };
  const auto Va_dot = [](const Evaluation& ev) { return calc_airspeed_rate(ev); };
  const auto state = [](int i) { return [i](Point& pt, double d) { pt.x[i] += d; }; };
  // alpha or Va moved by d at constant beta (and Va or alpha), by turning or stretching v_AB_B.
  const auto air_velocity = [&](double dVa, double dalpha) {
    return [&, dVa, dalpha](Point& pt, double d) {
      pt.x.segment<3>(kU) = wind_part_B + calc_v_AB_B(air.airspeed + dVa * d, air.alpha + dalpha * d, air.beta);
    };
  };
  const Controls& u = trim.controls;

  TransferFunctionCoefficients c;
  c.a_phi1 = -slope(state(kP), p_dot, internal::kRateStep.calc_step(trim.state[kP]));
  c.a_phi2 = slope([](Point& pt, double d) { pt.u.aileron += d; }, p_dot, internal::kInputStep.calc_step(u.aileron));
  c.a_beta1 = -slope(state(kV), v_dot, internal::kVelocityStep.calc_step(trim.state[kV]));
  c.a_beta2 = slope([](Point& pt, double d) { pt.u.rudder += d; }, v_dot, internal::kInputStep.calc_step(u.rudder)) /
              (air.airspeed * air.cos_beta);
  c.a_theta1 = -slope(state(kQ), q_dot, internal::kRateStep.calc_step(trim.state[kQ]));
  c.a_theta2 = -slope(air_velocity(0.0, 1.0), q_dot, internal::kAngleStep.calc_step(air.alpha));
  c.a_theta3 =
      slope([](Point& pt, double d) { pt.u.elevator += d; }, q_dot, internal::kInputStep.calc_step(u.elevator));
  c.a_V1 = -slope(air_velocity(1.0, 0.0), Va_dot, internal::kVelocityStep.calc_step(air.airspeed));
  c.a_V2 = slope([](Point& pt, double d) { pt.u.throttle += d; }, Va_dot, internal::kInputStep.calc_step(u.throttle));
  c.a_V3 = fc.local_gravity * std::cos(calc_euler_from_R_NB(fc.R_NB).pitch - air.alpha);
  return c;
}

}  // namespace uavdyn
