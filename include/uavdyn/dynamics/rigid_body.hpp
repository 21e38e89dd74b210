#pragma once
/// @file
/// Newton-Euler equations of a rigid body in body axes, over a flat or an ellipsoidal, rotating
/// Earth (docs/models.md, "Equations of motion"; Stevens, Lewis & Johnson, sec. 1.7; Beard &
/// McLain, ch. 3).

#include "uavdyn/dynamics/earth_model.hpp"
#include "uavdyn/dynamics/mass_properties.hpp"
#include "uavdyn/dynamics/state.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// A rigid body built once from validated mass properties; holds the inverse inertia.
class RigidBody {
 public:
  /// Validates `props` (throws ConfigError).
  explicit RigidBody(const MassProperties& props);

  double mass() const { return mass_; }
  /// 1 / mass (1/kg), kept so that the equations of motion multiply instead of divide.
  double inverse_mass() const { return inv_mass_; }
  const Mat3& I_Bo_B() const { return I_; }
  const Mat3& I_Bo_B_inv() const { return I_inv_; }

  /// Euler's equation: dw_IB_B/dt = I^-1 (M_Bo_B - w_IB_B x I w_IB_B) (rad/s^2).
  /// @param w_IB_B inertial body rates (rad/s, in B)
  /// @param M_Bo_B total moment about Bo (N m, in B)
  Vec3 calc_w_dot(const Vec3& w_IB_B, const Vec3& M_Bo_B) const {
    return I_inv_ * (M_Bo_B - w_IB_B.cross(I_ * w_IB_B));
  }

 private:
  double mass_;
  double inv_mass_;
  Mat3 I_;
  Mat3 I_inv_;
};

/// Euler's equation in the scalar form of Beard & McLain (2012, eq. 3.17) for an airframe with
/// the x-z plane of symmetry (only the product Jxz = Ixz): the Gamma coefficients
/// G = Jx Jz - Jxz^2, G1 = Jxz (Jx - Jy + Jz)/G, G2 = (Jz (Jz - Jy) + Jxz^2)/G, G3 = Jz/G, G4 = Jxz/G,
/// G5 = (Jz - Jx)/Jy, G6 = Jxz/Jy, G7 = ((Jx - Jy) Jx + Jxz^2)/G, G8 = Jx/G.
/// Equal to RigidBody::calc_w_dot when Ixy = Iyz = 0 (tested).
Vec3 calc_w_dot_symmetric(double Jx, double Jy, double Jz, double Jxz, const Vec3& w_IB_B, const Vec3& M_Bo_B);

/// Inputs of the rigid-body equations other than the state.
struct RigidBodyInputs {
  Vec3 F_Bo_B = Vec3::Zero();  ///< total applied force except gravity (N, in B)
  Vec3 M_Bo_B = Vec3::Zero();  ///< total moment about Bo (N m, in B)
  /// Flat Earth: gravity (gravitation plus centrifugal) in N (m/s^2).
  /// Ellipsoidal Earth: gravitation (no centrifugal part) in E (m/s^2).
  Vec3 gravity = Vec3::Zero();
};

/// Derivatives of the 13 rigid-body states (layout of state.hpp):
///   dp/dt      = R_XB v_B                                   (X = N flat, E ellipsoidal)
///   dv_B/dt    = F/m + R_BX [g_X - 2 w_IE x v_X - w_IE x (w_IE x p)] - w_XB_B x v_B
///   dq_XB/dt   = 1/2 q_XB (x) (0, w_XB_B) + k (1 - |q|^2) q_XB,  w_XB_B = w_IB_B - R_BX w_IE_X
///   dw_IB_B/dt = I^-1 (M - w_IB_B x I w_IB_B)
/// with w_IE = (0, 0, omega) in E for the ellipsoidal Earth and 0 for the flat Earth. The rates of
/// the extra states (index >= 13) are not touched.
/// Pure and allocation-free.
void calc_rigid_body_derivative(const RigidBody& body, const EarthModel& earth, const StateVector& x,
                                const RigidBodyInputs& in, StateVector& xdot);

/// The same, with the attitude matrix R_XB of the state's quaternion already computed (the flight
/// condition has it), so that it is not built twice per evaluation.
void calc_rigid_body_derivative(const RigidBody& body, const EarthModel& earth, const StateVector& x,
                                const Mat3& R_XB, const RigidBodyInputs& in, StateVector& xdot);

/// Gain of the quaternion norm correction k in calc_rigid_body_derivative (1/s). 1 s^-1 removes a
/// norm drift of the integrator within a few seconds and is far below the 1/h of any step used.
inline constexpr double kQuaternionNormGain = 1.0;

}  // namespace uavdyn
