#pragma once
/// @file
/// The six non-dimensional aerodynamic coefficients that the aerodynamics components report, and
/// the wrench they give in stability axes (Beard & McLain 2012, ch. 4: lift and drag turned from the
/// stability frame to the body frame; the same rotation for the derivative model and for table data
/// defined in stability axes).

#include "uavdyn/forces/wrench.hpp"

namespace uavdyn {

/// Total coefficients at one flight condition (rate and control terms included).
/// The axes of C_D, C_Y, C_L are those of the model that reports them (stability or wind axes);
/// C_ell, C_m, C_n are about the body axes x_B, y_B, z_B at the moment reference point P.
struct AeroCoefficients {
  double C_D = 0.0;    ///< drag (-), along -x of the force axes
  double C_Y = 0.0;    ///< side force (-), along +y of the force axes
  double C_L = 0.0;    ///< lift (-), along -z of the force axes
  double C_ell = 0.0;  ///< rolling moment (-), about x_B, reference length b
  double C_m = 0.0;    ///< pitching moment (-), about y_B, reference length c
  double C_n = 0.0;    ///< yawing moment (-), about z_B, reference length b
};

/// Force and moment about P, in B, of coefficients whose forces are in stability axes S
/// (S is B turned by -alpha about y_B, so y_S = y_B):
///   D = qS C_D, L = qS C_L,  fx = -D cos(alpha) + L sin(alpha),  fy = qS C_Y,
///   fz = -D sin(alpha) - L cos(alpha),  M_P = (qS b C_ell, qS c C_m, qS b C_n).
/// @param c the coefficients (-)
/// @param qS dynamic pressure times reference area, qbar S (N)
/// @param span b (m); @param chord c (m)
/// @param cos_alpha, sin_alpha of the angle of attack (-)
inline Wrench calc_stability_axes_wrench(const AeroCoefficients& c, double qS, double span, double chord,
                                         double cos_alpha, double sin_alpha) {
  const double D = qS * c.C_D, L = qS * c.C_L;
  Wrench w;
  w.F_B = Vec3(-D * cos_alpha + L * sin_alpha, qS * c.C_Y, -D * sin_alpha - L * cos_alpha);
  w.M_B = Vec3(qS * span * c.C_ell, qS * chord * c.C_m, qS * span * c.C_n);
  return w;
}

}  // namespace uavdyn
