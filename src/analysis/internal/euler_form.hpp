#pragma once
/// @file
/// The Euler-angle form of a model's state (docs/models.md, "Linearization"):
///   y = [p_NoBo_N (north, east, down; m), v_B (u, v, w; m/s), roll, pitch, yaw (rad, of R_NB
///        relative to the local NED at Bo), p, q, r (rad/s, the model's w_IB_B), extra states]
/// For the flat Earth p_NoBo_N is the model's position and w_IB_B = w_NB_B. For the ellipsoidal
/// Earth the position lies in the tangent plane at the origin No (Model::local_ned()), the
/// attitude is relative to the local NED at Bo (R_EB = R_EN(lat, lon) R_NB), and p, q, r stay the
/// model's inertial rates w_IB_B (they differ from w_NB_B by the Earth rate and the transport rate,
/// about 7e-5 rad/s).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "uavdyn/vocabulary/flight_condition.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"

namespace uavdyn::internal {

/// Offsets of the blocks of the Euler form.
struct EulerIndex {
  static constexpr int kPosition = 0;
  static constexpr int kVelocity = 3;
  static constexpr int kAngles = 6;
  static constexpr int kRates = 9;
  static constexpr int kRigidBodyCount = 12;
};

/// Names of the 12 rigid-body states of the Euler form: north_m, east_m, down_m, u_mps, v_mps,
/// w_mps, roll_rad, pitch_rad, yaw_rad, p_radps, q_radps, r_radps.
std::vector<std::string> euler_rigid_body_state_names();

/// Names of the Euler form: the 12 rigid-body states, then the model's extra states.
std::vector<std::string> euler_state_names(const Model& model);

/// The Euler form of the model state x.
Eigen::VectorXd to_euler_form(const Model& model, const StateVector& x);

/// The model state of an Euler-form state y (unit quaternion with qw >= 0).
StateVector from_euler_form(const Model& model, const Eigen::VectorXd& y);

/// dy/dt of the Euler form at y.
/// @param xdot the model's derivative at x = from_euler_form(model, y)
/// @param fc the flight condition at x, full detail (for w_NB_B)
/// Euler-angle rates: calc_euler_rates(angles of y, fc.w_NB_B); NaN at gimbal lock.
/// Position rates: the model's (flat), or R_NE(No) dp_EoBo_E/dt (ellipsoidal).
Eigen::VectorXd calc_euler_form_rate(const Model& model, const Eigen::VectorXd& y, const StateVector& xdot,
                                     const FlightCondition& fc);

}  // namespace uavdyn::internal
