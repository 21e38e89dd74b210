#include "uavdyn/frames/geodetic_expansion.hpp"

#include <cmath>

#include "uavdyn/math/euler.hpp"

namespace uavdyn {

bool GeodeticExpansion::reset(const Vec3& p0_EoP_E, const Ellipsoid& ell) {
  p0_ = p0_EoP_E;
  geo0_ = calc_geodetic(p0_EoP_E, ell, trig0_);
  const double p0 = std::sqrt(p0_.x() * p0_.x() + p0_.y() * p0_.y());
  const double e2 = ell.e2();
  const double w2 = 1.0 - e2 * trig0_.s_lat * trig0_.s_lat;
  const double m = calc_meridian_radius(geo0_.lat, ell);
  usable_ = std::isfinite(geo0_.h) && p0 >= kMinAxisDistance && geo0_.h >= kMinHeight;
  if (!usable_) {
    return false;
  }
  inv_p0_ = 1.0 / p0;
  inv_mh_ = 1.0 / (m + geo0_.h);
  half_mh_ = 0.5 * (m + geo0_.h);
  half_m_prime_ = 1.5 * m * e2 * trig0_.s_lat * trig0_.c_lat / w2;
  return true;
}

bool GeodeticExpansion::calc(const Vec3& p_EoP_E, Geodetic& geo, GeodeticTrig& trig) const {
  const Vec3 d = p_EoP_E - p0_;
  // Also false for a non-finite p (the caller's exact conversion then reports it).
  if (!(usable_ && d.squaredNorm() <= kRadius * kRadius)) {
    return false;
  }
  const GeodeticTrig& t0 = trig0_;
  // d in P0's meridian plane: radial (away from the axis) and east.
  const double d_radial = t0.c_lon * d.x() + t0.s_lon * d.y();
  const double d_east = -t0.s_lon * d.x() + t0.c_lon * d.y();
  // p0 / (p0 + dR) to (dR / p0)^3: the relative error (dR / p0)^4 is below 1e-19.
  const double r = d_radial * inv_p0_;
  const double inv_p = inv_p0_ * (1.0 - r * (1.0 - r * (1.0 - r)));
  const double tan_dlon = d_east * inv_p;
  const double dp = d_radial + 0.5 * d_east * tan_dlon;  // e^2 / (2 p): to (e / p)^4 p, 1e-14 m
  const double dz = d.z();
  const double dlat1 = (t0.c_lat * dz - t0.s_lat * dp) * inv_mh_;
  const double dh1 = t0.c_lat * dp + t0.s_lat * dz;
  const double dlat = dlat1 - dlat1 * (half_m_prime_ * dlat1 + dh1) * inv_mh_;
  const double dlon = tan_dlon * (1.0 - tan_dlon * tan_dlon * (1.0 / 3.0));
  geo.lat = geo0_.lat + dlat;
  geo.lon = wrap_pi(geo0_.lon + dlon);
  geo.h = geo0_.h + (dh1 + half_mh_ * dlat1 * dlat1);
  // sin and cos of lat0 + dlat and lon0 + dlon: |dlat|, |dlon| <= 1.6e-5, so that the series
  // cos x = 1 - x^2/2, sin x = x - x^3/6 leave out at most x^4/24 = 3e-21.
  const double c_dlat = 1.0 - 0.5 * dlat * dlat;
  const double s_dlat = dlat * (1.0 - dlat * dlat * (1.0 / 6.0));
  const double c_dlon = 1.0 - 0.5 * dlon * dlon;
  const double s_dlon = dlon * (1.0 - dlon * dlon * (1.0 / 6.0));
  trig.s_lat = t0.s_lat * c_dlat + t0.c_lat * s_dlat;
  trig.c_lat = t0.c_lat * c_dlat - t0.s_lat * s_dlat;
  trig.s_lon = t0.s_lon * c_dlon + t0.c_lon * s_dlon;
  trig.c_lon = t0.c_lon * c_dlon - t0.s_lon * s_dlon;
  return true;
}

}  // namespace uavdyn
