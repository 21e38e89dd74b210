#pragma once
/// @file
/// The US 1976 atmosphere near a fixed altitude, by its series about it: what an integrator's
/// stages need within one step, without the log and exp of the hydrostatic equation (docs/models.md,
/// "The step's expansion of the geodetic position and the atmosphere").
#include <array>

#include "uavdyn/env/atmosphere.hpp"

namespace uavdyn {

/// Expansion of Us1976Atmosphere::calc about an altitude z0, for altitudes within kRadius of it.
///
/// In the layer of z0, with dH = H(z) - H(z0) = g dz / (1 + dz / s), s = r0 + z0, g = (r0 / s)^2
/// (taken to (dz / s)^2; (dz / s)^3 < 2e-17):
///   T = T0 + L dH;  p = p0 P(dH);  rho = rho0 P(dH) / (1 + L dH / T0)
/// with P the Taylor polynomial of degree kDegree of (1 + L dH / T_M,std0)^(-g0 / (R L)) (a lapse
/// layer) or of exp(-g0 dH / (R T_M,b)) (an isothermal one), and the density's series its product
/// with the geometric series of 1 / (1 + L dH / T0). Within kRadius = 16 m, |L dH / T| <= 5e-4 and
/// the exponent's |k L dH / T| <= 3e-3, so that the terms left out are below 1e-19 relative.
/// The speed of sound, the viscosities and the temperatures follow from T as calc does.
///
/// Not used (calc returns false) for the constant atmosphere (calc is a copy there), where z0 +- kRadius
/// is not inside one layer, above 80 km - kRadius (where M / M0 departs from 1), below -5 km +
/// kRadius, or for a non-finite z0. At z0 itself the result is Us1976Atmosphere::calc(z0), bit
/// for bit. No allocation: safe for the derivative function.
class AtmosphereExpansion {
 public:
  /// The largest |z - z0| (m) that calc expands.
  static constexpr double kRadius = 16.0;
  /// Degree of the pressure and density polynomials.
  static constexpr int kDegree = 6;

  /// Expands `model` about z0. Returns usable().
  bool reset(const AtmosphereModel& model, double z0);
  /// No expansion: calc returns false until the next reset.
  void clear() { usable_ = false; }
  bool usable() const { return usable_; }

  /// The state of the air at z as Us1976Atmosphere::calc(z) gives it (to rounding), when usable()
  /// and |z - z0| <= kRadius; otherwise false, with `out` untouched.
  bool calc(double z, AtmosphereState& out) const;

 private:
  AtmosphereState s0_;
  double z0_ = 0.0;
  double g_ = 1.0;      // (r0 / s)^2
  double sigma_ = 0.0;  // 1 / s
  double lapse_ = 0.0;  // L (K/m')
  double gas_constant_ = kUs1976R;
  std::array<double, kDegree + 1> pressure_{};  // P's coefficients, in powers of dH
  std::array<double, kDegree + 1> density_{};   // P / (1 + L dH / T0)
  bool usable_ = false;
};

}  // namespace uavdyn
