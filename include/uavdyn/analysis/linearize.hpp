#pragma once
/// @file
/// Linearization about any state and input: x_dot = A dx + B du, y = C dx + D du, by central
/// differences, in the quaternion form of the state or in an Euler-angle form; the book's
/// decoupled longitudinal and lateral-directional forms. Names travel with the matrices.
/// docs/models.md, "Linearization".
#include <Eigen/Dense>
#include <string>
#include <vector>
#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"

namespace uavdyn {

/// A linear model with the names of its states, inputs and outputs.
struct LinearModel {
  Eigen::MatrixXd A, B, C, D;
  std::vector<std::string> state_names;   ///< rows/columns of A, rows of B, columns of C
  std::vector<std::string> input_names;   ///< columns of B and D
  std::vector<std::string> output_names;  ///< rows of C and D (empty without outputs)
};

/// How the attitude appears in the linear state.
enum class AttitudeForm {
  /// The model's own state vector (Model::state_names()). The quaternion's four components are
  /// perturbed independently: A has one eigenvalue more than the physics, -2 kQuaternionNormGain
  /// along q (the norm correction).
  quaternion,
  /// [north_m, east_m, down_m, u_mps, v_mps, w_mps, roll_rad, pitch_rad, yaw_rad, p_radps,
  /// q_radps, r_radps, extra states]. Flat Earth: the model's position, R_NB = Rz Ry Rx, and
  /// p, q, r = w_NB_B = w_IB_B. Ellipsoidal Earth: the position in the tangent plane at the origin
  /// (Model::local_ned()), the angles relative to the local NED at Bo, and p, q, r the model's
  /// inertial rates w_IB_B (the angle rates use w_NB_B). At gimbal lock (|cos(pitch)| < 1e-9) the
  /// rows of the angle rates in A and B are NaN.
  euler,
};

struct LinearizeOptions {
  AttitudeForm form = AttitudeForm::quaternion;
  /// Outputs for C and D, by name: "airspeed_mps", "alpha_rad", "beta_rad", "gamma_rad"
  /// (inertial flight-path angle), "course_rad", "h_m" (above the ellipsoid), "roll_rad",
  /// "pitch_rad", "yaw_rad", "p_radps", "q_radps", "r_radps" (body rates relative to NED), or else
  /// any state name of the chosen form (a derived name wins over a state of the same name).
  /// Unknown names throw ConfigError naming them and listing the valid ones.
  std::vector<std::string> outputs;
};

/// Inputs, in B's column order: elevator_rad, aileron_rad, rudder_rad, throttle, flaps_rad.
std::vector<std::string> linear_input_names();

/// Linearizes the model at (x, u) (time 0, no turbulence noise) by central differences with the
/// step h = cbrt(eps) max(|z|, scale) (positions and angles: cbrt(eps) scale), scales per kind
/// of variable in docs/models.md, "Linearization". Throws ConfigError for a state of the wrong
/// size or an unknown output.
LinearModel linearize(const Model& model, const StateVector& x, const Controls& u,
                      const LinearizeOptions& options = {});

/// The book's longitudinal model, states [u_mps, w_mps, q_radps, pitch_rad, h_m], inputs
/// [elevator_rad, throttle], from an Euler-form LinearModel: the extra states (actuators, rotor
/// speeds, filters) are residualized (held at their quasi-steady values):
/// A_r = A11 - A12 A22^-1 A21, B_r = B1 - A12 A22^-1 B2 (C, D likewise), which for a first-order
/// actuator is the direct effect of the deflection; NaN when A22 is singular. h_m = -down_m.
/// Throws ConfigError for a model not in the Euler form.
LinearModel longitudinal(const LinearModel& euler_form);
/// The lateral-directional model, states [v_mps, p_radps, r_radps, roll_rad, yaw_rad], inputs
/// [aileron_rad, rudder_rad], likewise.
LinearModel lateral(const LinearModel& euler_form);

}  // namespace uavdyn
