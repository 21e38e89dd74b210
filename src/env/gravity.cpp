#include "uavdyn/env/gravity.hpp"

#include <cmath>
#include <fmt/format.h>

#include "uavdyn/core/error.hpp"

namespace uavdyn {

namespace {

void check_positive(double value, const std::string& prefix, const char* key) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw ConfigError(fmt::format("{}.{} = {}: must be finite and > 0", prefix, key, value));
  }
}

}  // namespace

Vec3 calc_gravitation_point_mass_E(const Vec3& p_EoP_E, double GM) {
  const double r2 = p_EoP_E.squaredNorm();
  const double r = std::sqrt(r2);
  return (-GM / (r2 * r)) * p_EoP_E;
}

Vec3 calc_gravitation_j2_E(const Vec3& p_EoP_E, double GM, double a, double J2) {
  const double r2 = p_EoP_E.squaredNorm();
  const double r = std::sqrt(r2);
  const double s2 = p_EoP_E.z() * p_EoP_E.z() / r2;  // sin^2 of the geocentric latitude
  const double c = 1.5 * J2 * a * a / r2;
  const double k = -GM / (r2 * r);
  const double kxy = k * (1.0 + c * (1.0 - 5.0 * s2));
  const double kz = k * (1.0 + c * (3.0 - 5.0 * s2));
  return Vec3(kxy * p_EoP_E.x(), kxy * p_EoP_E.y(), kz * p_EoP_E.z());
}

Vec3 calc_centrifugal_E(const Vec3& p_EoP_E, double omega) {
  const double w2 = omega * omega;
  return Vec3(w2 * p_EoP_E.x(), w2 * p_EoP_E.y(), 0.0);
}

namespace {

/// Somigliana's normal gravity on the ellipsoid from s2 = sin^2(lat) (one sine for both callers).
double calc_somigliana(double s2, const Ellipsoid& ell, const SomiglianaConstants& c) {
  return c.gamma_e * (1.0 + c.k * s2) / std::sqrt(1.0 - ell.e2() * s2);
}

}  // namespace

double calc_normal_gravity_ellipsoid(double lat, const Ellipsoid& ell, const SomiglianaConstants& c) {
  const double s = std::sin(lat);
  return calc_somigliana(s * s, ell, c);
}

double calc_normal_gravity(double lat, double h, const Ellipsoid& ell, const SomiglianaConstants& c) {
  const double s = std::sin(lat);
  const double s2 = s * s;
  const double b = ell.b();
  const double m = ell.omega * ell.omega * ell.a * ell.a * b / ell.GM;
  const double gamma = calc_somigliana(s2, ell, c);
  const double h_a = h / ell.a;
  return gamma * (1.0 - 2.0 * (1.0 + ell.f + m - 2.0 * ell.f * s2) * h_a + 3.0 * h_a * h_a);
}

void GravitationParams::validate(const std::string& prefix) const {
  check_positive(GM, prefix, "GM_m3ps2");
  if (kind == GravitationKind::j2) {
    check_positive(radius, prefix, "radius_m");
    if (!(std::isfinite(J2) && std::abs(J2) < 0.1)) {
      throw ConfigError(fmt::format("{}.J2 = {}: must be finite and |J2| < 0.1", prefix, J2));
    }
  }
}

GravitationModel::GravitationModel(const GravitationParams& params) : params_(params) { params_.validate(); }

Vec3 GravitationModel::calc_gravitation_E(const Vec3& p_EoP_E) const {
  switch (params_.kind) {
    case GravitationKind::point_mass:
      return calc_gravitation_point_mass_E(p_EoP_E, params_.GM);
    case GravitationKind::j2:
      break;
  }
  return calc_gravitation_j2_E(p_EoP_E, params_.GM, params_.radius, params_.J2);
}

void FlatGravityParams::validate(const std::string& prefix) const {
  if (kind == FlatGravityKind::constant) {
    check_positive(g, prefix, "g_mps2");
    return;
  }
  const std::string ep = prefix + ".ellipsoid";
  check_positive(ellipsoid.a, ep, "a_m");
  if (!(std::isfinite(ellipsoid.f) && ellipsoid.f >= 0.0 && ellipsoid.f < 1.0)) {
    throw ConfigError(fmt::format("{}.f = {}: must be finite and 0 <= f < 1", ep, ellipsoid.f));
  }
  check_positive(ellipsoid.GM, ep, "GM_m3ps2");
  if (!std::isfinite(ellipsoid.omega)) {
    throw ConfigError(fmt::format("{}.omega_rad_s = {}: must be finite", ep, ellipsoid.omega));
  }
  const std::string sp = prefix + ".somigliana";
  check_positive(somigliana.gamma_e, sp, "gamma_e_mps2");
  if (!(std::isfinite(somigliana.k) && somigliana.k > -1.0)) {
    throw ConfigError(fmt::format("{}.k = {}: must be finite and > -1", sp, somigliana.k));
  }
}

FlatGravityModel::FlatGravityModel(const FlatGravityParams& params) : params_(params) { params_.validate(); }

Vec3 FlatGravityModel::calc_gravity_N(const Geodetic& geo) const {
  switch (params_.kind) {
    case FlatGravityKind::constant:
      return Vec3(0.0, 0.0, params_.g);
    case FlatGravityKind::normal:
      break;
  }
  return Vec3(0.0, 0.0, calc_normal_gravity(geo.lat, geo.h, params_.ellipsoid, params_.somigliana));
}

}  // namespace uavdyn
