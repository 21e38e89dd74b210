#pragma once
/// @file
/// The outputs of a linear model (rows of C and D), resolved from their names once.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "uavdyn/vocabulary/flight_condition.hpp"

namespace uavdyn::internal {

/// Quantities derived from the flight condition.
enum class DerivedOutput { airspeed, alpha, beta, gamma, course, h, roll, pitch, yaw, p, q, r };

/// One output: a derived quantity, or (state_index >= 0) a state of the linear form.
struct OutputSpec {
  DerivedOutput derived = DerivedOutput::airspeed;
  int state_index = -1;
  bool is_angle = false;  ///< its finite differences are wrapped into (-pi, pi]
};

/// Resolves each name: a derived quantity ("airspeed_mps", "alpha_rad", "beta_rad", "gamma_rad",
/// "course_rad", "h_m", "roll_rad", "pitch_rad", "yaw_rad", "p_radps", "q_radps", "r_radps") first,
/// otherwise a state of `state_names`. Throws ConfigError naming an unknown name and listing the
/// valid ones.
std::vector<OutputSpec> resolve_outputs(const std::vector<std::string>& names,
                                        const std::vector<std::string>& state_names);

/// The output's value at the linear form's state s with the flight condition fc (full detail):
/// Va, alpha, beta from fc.air; gamma (inertial, atan2(-v_D, hypot(v_N, v_E))) and course from
/// calc_wind_triangle; h = fc.geo.h; roll, pitch, yaw of fc.R_NB; p, q, r = fc.w_NB_B.
double calc_output(const OutputSpec& spec, const Eigen::VectorXd& s, const FlightCondition& fc);

}  // namespace uavdyn::internal
