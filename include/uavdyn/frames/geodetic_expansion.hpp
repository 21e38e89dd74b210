#pragma once
/// @file
/// The geodetic position of points near a fixed ECEF point, by a second-order expansion about it:
/// what an integrator's stages need within one step, without Bowring's iteration (docs/models.md,
/// "The step's expansion of the geodetic position and the atmosphere").
#include "uavdyn/frames/ellipsoid.hpp"
#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// Expansion of ECEF -> geodetic about a point P0, for points within kRadius of it.
///
/// With d = P - P0 turned into P0's meridian plane (radial dR, east e) and dz:
///   dP = dR + e^2 / (2 (p0 + dR))                  (distance from the polar axis, p0 that of P0)
///   dlat1 = (cos lat0 dz - sin lat0 dP) / (M + h0), dh1 = cos lat0 dP + sin lat0 dz
///   lat = lat0 + dlat1 - dlat1 (M' dlat1 / 2 + dh1) / (M + h0)
///   h = h0 + dh1 + (M + h0) dlat1^2 / 2
///   lon = lon0 + t - t^3 / 3,  t = e / (p0 + dR)
/// (M the meridian radius of curvature at lat0, M' = dM/dlat = 3 M e^2 sin lat0 cos lat0 / W^2).
/// The terms left out are of order |d|^3 / M^2: within kRadius = 16 m, 1e-10 m in h and 2e-17 rad
/// in lat, against calc_geodetic's own rounding of 3e-9 m and 2e-16 rad. At P0 itself (d = 0) the
/// result is calc_geodetic's, bit for bit.
///
/// Not used (calc returns false) within kMinAxisDistance of the polar axis, where lon and the
/// series in e / p0 lose their accuracy, for a non-finite P0, or for h0 below kMinHeight. No
/// allocation: safe for the derivative function.
class GeodeticExpansion {
 public:
  /// The largest |P - P0| (m) that calc expands; farther points are the caller's to convert.
  static constexpr double kRadius = 16.0;
  /// The smallest distance of P0 from the polar axis (m) at which the expansion is used: 1000 km
  /// (latitudes below about 81 deg), so that e / p0 <= 1.6e-5.
  static constexpr double kMinAxisDistance = 1.0e6;
  /// The lowest h0 (m) at which the expansion is used.
  static constexpr double kMinHeight = -1.0e5;

  /// Expands about p0_EoP_E (converted by calc_geodetic). Returns usable().
  bool reset(const Vec3& p0_EoP_E, const Ellipsoid& ell);
  /// No expansion: calc returns false until the next reset.
  void clear() { usable_ = false; }
  /// True when calc expands about the last reset's point.
  bool usable() const { return usable_; }
  /// The calc_geodetic conversion of the last reset's point.
  const Geodetic& origin() const { return geo0_; }

  /// The geodetic position of p_EoP_E and the sines and cosines of its latitude and longitude, as
  /// calc_geodetic(p, ell, trig) gives them to its stated accuracy, when usable() and
  /// |p - the last reset's point| <= kRadius; otherwise false, with geo and trig untouched.
  bool calc(const Vec3& p_EoP_E, Geodetic& geo, GeodeticTrig& trig) const;

 private:
  Vec3 p0_ = Vec3::Zero();
  Geodetic geo0_;
  GeodeticTrig trig0_;
  double inv_p0_ = 0.0;        // 1 / p0
  double inv_mh_ = 0.0;        // 1 / (M + h0)
  double half_mh_ = 0.0;       // (M + h0) / 2
  double half_m_prime_ = 0.0;  // M' / 2
  bool usable_ = false;
};

}  // namespace uavdyn
