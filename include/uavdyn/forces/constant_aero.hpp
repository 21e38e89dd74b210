#pragma once
/// @file
/// Constant aerodynamic coefficients with rate-damping derivatives: the model of the NESC
/// check-case sphere and brick (NASA/TM-2015-218675, DAVE-ML cannonball_aero.dml, brick_aero.dml).

#include <string>
#include <string_view>

#include "uavdyn/forces/force_component.hpp"
#include "uavdyn/vocabulary/reference_geometry.hpp"

namespace uavdyn {

/// Coefficients of the constant model (in a vehicle file: `aerodynamics: {model: constant, ...}`,
/// every coefficient optional, default 0).
struct ConstantAeroParams {
  double C_D = 0.0;                                                            ///< drag, along -x_W
  double C_Y = 0.0;                                                            ///< side force, along +y_W
  double C_L = 0.0;                                                            ///< lift, along -z_W
  double C_ell = 0.0;                                                          ///< rolling moment, about x_B
  double C_m = 0.0;                                                            ///< pitching moment, about y_B
  double C_n = 0.0;                                                            ///< yawing moment, about z_B
  double C_ell_p = 0.0, C_ell_r = 0.0, C_m_q = 0.0, C_n_p = 0.0, C_n_r = 0.0;  ///< damping derivatives (1/rad)
  /// Floor of the airspeed in the non-dimensional rates p b / (2 V) etc. (m/s); the DAVE-ML
  /// models use 0.5 ft/s. Key damping_min_airspeed_mps.
  double damping_min_airspeed = 0.1524;
  Vec3 p_BoP_B = Vec3::Zero();  ///< moment reference point P from the CG, in B (m); key reference_point_m

  /// Throws ConfigError naming `prefix`.<key>: every coefficient finite, the floor finite and > 0.
  void validate(const std::string& prefix = "vehicle.aerodynamics") const;
};

/// F_W = qbar S (-C_D, C_Y, -C_L), F_B = R_WB^T F_W;
/// M_P_B = qbar S (b (C_ell + C_ell_p p' + C_ell_r r'), c (C_m + C_m_q q'), b (C_n + C_n_p p' + C_n_r r')),
/// with p' = p b / (2 V'), q' = q c / (2 V'), r' = r b / (2 V'), V' = max(Va, floor), and (p, q, r)
/// the body rates relative to the air mass; the wrench is then moved from P to Bo.
class ConstantAero final : public ForceComponent {
 public:
  /// Validates both parameter sets (throws ConfigError).
  ConstantAero(const ConstantAeroParams& params, const ReferenceGeometry& geometry);

  std::string_view name() const override { return "aero"; }
  Wrench calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const override;

 private:
  ConstantAeroParams p_;
  ReferenceGeometry geo_;
};

}  // namespace uavdyn
