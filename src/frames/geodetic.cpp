// Geodetic <-> ECEF conversions on an ellipsoid of revolution (frame E, docs/models.md,
// "Geodetic conversions").
#include "uavdyn/frames/geodetic.hpp"

#include <cmath>

namespace uavdyn {

namespace {

/// Number of Bowring iterations run by calc_geodetic. From Bowring's starting value one
/// iteration leaves a latitude error of up to 9e-10 rad (h = 1000 km); the second brings it to
/// the rounding level of double precision (2e-16 rad) for -10 km <= h <= 1000 km at every
/// latitude, and a third changes nothing (measured against the same iteration in long double).
constexpr int kBowringIterations = 2;

}  // namespace

Vec3 calc_p_EoP_E(const Geodetic& geo, const Ellipsoid& ell) {
  const double s_lat = std::sin(geo.lat);
  const double c_lat = std::cos(geo.lat);
  const double s_lon = std::sin(geo.lon);
  const double c_lon = std::cos(geo.lon);
  const double e2 = ell.e2();
  const double N = ell.a / std::sqrt(1.0 - e2 * s_lat * s_lat);
  const double r_xy = (N + geo.h) * c_lat;  // distance from the polar axis
  return Vec3(r_xy * c_lon, r_xy * s_lon, (N * (1.0 - e2) + geo.h) * s_lat);
}

// ECEF -> geodetic by Bowring's iteration on the parametric (reduced) latitude u:
//   B. R. Bowring, "Transformation from spatial to geographical coordinates", Survey Review 23
//   (181), 323-327 (1976) (the latitude equation and the starting value);
//   B. R. Bowring, "The accuracy of geodetic latitude and height equations", Survey Review 28
//   (218), 202-206 (1985) (the height equation).
// With p = sqrt(x^2 + y^2):
//   start      tan u0 = a z / (b p)                   (the point scaled onto a sphere)
//   iterate    tan lat = (z + e'^2 b s^3(u)) / (p - e^2 a c^3(u)),   tan u = (b / a) tan lat
// Each step is written here on an unnormalised (cos, sin) pair, so there are no trigonometric
// calls inside the loop, no division by p and nothing special at the poles (p = 0 gives
// c(u) = 0 and lat = +-pi/2 exactly) or at the equator (z = 0 gives lat = 0 exactly). The pair is
// scaled, not normalised, inside the loop (no division on the derivative's critical path).
// The loop runs a fixed kBowringIterations = 2 times; see the constant for the convergence.
// Height along the normal through P, accurate at every latitude the poles included:
//   h = p c(lat) + z s(lat) - a sqrt(1 - e^2 s^2(lat)).
// Accuracy (WGS-84, double): latitude within 2e-16 rad of the converged value and h within
// 3e-9 m (the rounding of the three terms of h) for -10 km <= h <= 1000 km, tested against
// GeographicLib; two iterations also reach 2e-16 rad from h = -1000 km to h = 40000 km. Deep
// inside the Earth, near the evolute of the meridian ellipse (within about e^2 a = 43 km of the
// centre), the iteration converges slowly or not at all; the centre itself is mapped to
// lat = pi/2, lon = 0, h = -b.
Geodetic calc_geodetic(const Vec3& p_EoP_E, const Ellipsoid& ell, GeodeticTrig& trig) {
  // Adding +0.0 turns -0.0 into +0.0 and changes nothing else, so that on the polar axis
  // (x = y = 0, either sign) lon = atan2(+0, +0) = 0, as GeographicLib does.
  const double x = p_EoP_E.x() + 0.0;
  const double y = p_EoP_E.y();
  const double z = p_EoP_E.z();
  const double a = ell.a;
  const double b = ell.b();
  const double e2 = ell.e2();
  const double ep2 = ell.ep2();

  const double p = std::sqrt(x * x + y * y);

  // Bowring's start: (c(u), s(u)) proportional to (b p, a z), here divided by a b so that the pair
  // stays near 1 in every iteration; the centre goes to the pole.
  const double inv_a = 1.0 / a;
  const double inv_b = 1.0 / b;
  double c_u = p * inv_a;
  double s_u = z * inv_b;
  if (c_u == 0.0 && s_u == 0.0) {
    s_u = 1.0;
  }
  double num = 0.0;  // proportional to s(lat)
  double den = 0.0;  // proportional to c(lat)
  for (int i = 0; i < kBowringIterations; ++i) {
    // With r = |(c_u, s_u)|: num = z + e'^2 b (s_u / r)^3 and den = p - e^2 a (c_u / r)^3, both
    // times r^3 here (the next u and lat need only their ratio), so that the loop has no division.
    const double r2 = c_u * c_u + s_u * s_u;
    const double r3 = r2 * std::sqrt(r2);
    num = z * r3 + ep2 * b * s_u * s_u * s_u;
    den = p * r3 - e2 * a * c_u * c_u * c_u;
    // Next u: tan u = (b / a) tan lat = (b num) / (a den), divided by a b as at the start.
    c_u = den * inv_b;
    s_u = num * inv_a;
  }

  // Divisions, not a reciprocal, so that s(lat) = +-1 exactly at the poles and c(lat) = 1 exactly
  // at the equator, where h then reduces to |z| - b and p - a.
  const double r_lat = std::sqrt(num * num + den * den);
  const double s_lat = num / r_lat;
  const double c_lat = den / r_lat;

  Geodetic geo;
  geo.lat = std::atan2(num, den);
  geo.lon = std::atan2(y, x);
  // With x < 0, atan2 rounds to -pi (the double -kPi) for y = -0 and for tiny negative y
  // (|y| < 3e-16 |x|); both are the antimeridian, reported as +pi so that lon is in (-pi, pi].
  if (geo.lon == -kPi) {
    geo.lon = kPi;
  }
  geo.h = p * c_lat + z * s_lat - a * std::sqrt(1.0 - e2 * s_lat * s_lat);
  // The sines and cosines of lat and lon without trigonometric calls: lat's are the normalised
  // pair above, lon's the direction of (x, y); on the polar axis lon = 0.
  trig.s_lat = s_lat;
  trig.c_lat = c_lat;
  if (p > 0.0) {
    trig.s_lon = y / p;
    trig.c_lon = x / p;
  } else {
    trig.s_lon = 0.0;
    trig.c_lon = 1.0;
  }
  return geo;
}

Geodetic calc_geodetic(const Vec3& p_EoP_E, const Ellipsoid& ell) {
  GeodeticTrig trig;
  return calc_geodetic(p_EoP_E, ell, trig);
}

double calc_prime_vertical_radius(double lat, const Ellipsoid& ell) {
  const double s_lat = std::sin(lat);
  return ell.a / std::sqrt(1.0 - ell.e2() * s_lat * s_lat);
}

double calc_meridian_radius(double lat, const Ellipsoid& ell) {
  const double s_lat = std::sin(lat);
  const double w2 = 1.0 - ell.e2() * s_lat * s_lat;
  return ell.a * (1.0 - ell.e2()) / (w2 * std::sqrt(w2));
}

}  // namespace uavdyn
