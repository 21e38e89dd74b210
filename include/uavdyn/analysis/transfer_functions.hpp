#pragma once
/// @file
/// The transfer-function coefficients of Beard & McLain (chapter 5) at a trim, from the model
/// itself (numerical derivatives of the nonlinear model), so that they hold for any airframe and
/// aerodynamic model. docs/models.md, "Transfer functions".
#include "uavdyn/analysis/trim.hpp"
#include "uavdyn/dynamics/model.hpp"

namespace uavdyn {

/// phi/delta_a = a_phi2 / (s (s + a_phi1)); beta/delta_r = a_beta2 / (s + a_beta1);
/// theta/delta_e = a_theta3 / (s^2 + a_theta1 s + a_theta2);
/// Va/delta_t = a_V2 / (s + a_V1), Va/theta = -a_V3 / (s + a_V1). Units: 1/s, 1/s^2, m/s^2 ...
struct TransferFunctionCoefficients {
  double a_phi1 = 0.0, a_phi2 = 0.0;
  double a_beta1 = 0.0, a_beta2 = 0.0;
  double a_theta1 = 0.0, a_theta2 = 0.0, a_theta3 = 0.0;
  double a_V1 = 0.0, a_V2 = 0.0, a_V3 = 0.0;
};

/// The coefficients at a converged trim of `model`, each a central difference of the model along
/// one perturbation of trim.state and trim.controls, the extra states settled at every perturbed
/// point (Model::settle_extra_states: actuators at the commands); definitions in docs/models.md,
/// "Transfer functions" (a_V1 and a_V2 are the exact derivatives of dVa/dt, with the factor
/// cos(alpha) cos(beta) that the book's closed forms leave out). NaN in every field when
/// trim.converged is false; throws ConfigError when trim.state does not fit the model.
TransferFunctionCoefficients calc_transfer_function_coefficients(const Model& model, const TrimResult& trim);

}  // namespace uavdyn
