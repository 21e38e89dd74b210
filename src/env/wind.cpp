#include "uavdyn/env/wind.hpp"

#include <fmt/format.h>
#include <cmath>

#include "uavdyn/core/error.hpp"

namespace uavdyn {

namespace {
void require_finite(const Vec3& v, const std::string& field) {
  if (!v.allFinite()) {
    throw ConfigError(fmt::format("{} = [{}, {}, {}]: every component must be finite", field, v.x(), v.y(), v.z()));
  }
}
}  // namespace

void WindParams::validate(const std::string& prefix) const {
  require_finite(steady_N, prefix + ".steady_ned_mps");
  require_finite(gradient_N, prefix + ".shear.gradient_ned_mps_per_m");
  if (!std::isfinite(reference_height)) {
    throw ConfigError(fmt::format("{}.shear.reference_h_m = {}: must be finite", prefix, reference_height));
  }
  if (!std::isfinite(terrain_height)) {
    throw ConfigError(fmt::format("{}.shear.terrain_h_m = {}: must be finite", prefix, terrain_height));
  }
  const bool profile = shear == WindShearKind::power_law || shear == WindShearKind::logarithmic;
  if (profile && !(reference_height > 0.0)) {
    throw ConfigError(fmt::format(
        "{}.shear.reference_h_m = {}: must be > 0 (a height above the terrain, where the wind is steady_ned_mps)",
        prefix, reference_height));
  }
  if (shear == WindShearKind::power_law && !(std::isfinite(exponent) && exponent >= 0.0)) {
    throw ConfigError(fmt::format(
        "{}.shear.exponent = {}: must be finite and >= 0 (a negative exponent makes the wind infinite at the ground)",
        prefix, exponent));
  }
  if (shear == WindShearKind::logarithmic &&
      !(std::isfinite(roughness_length) && roughness_length > 0.0 && roughness_length < reference_height)) {
    throw ConfigError(
        fmt::format("{}.shear.roughness_length_m = {}: must be finite, > 0 and < shear.reference_h_m = {}", prefix,
                    roughness_length, reference_height));
  }
}

WindModel::WindModel(const WindParams& params) : params_(params) {
  params_.validate();
  const bool sheared = params_.shear == WindShearKind::linear && !params_.gradient_N.isZero(0.0);
  calm_ = params_.steady_N.isZero(0.0) && !sheared;
  if (params_.shear == WindShearKind::power_law || params_.shear == WindShearKind::logarithmic) {
    inv_reference_height_ = 1.0 / params_.reference_height;
  }
  if (params_.shear == WindShearKind::logarithmic) {
    inv_log_reference_ = 1.0 / std::log(params_.reference_height / params_.roughness_length);
  }
}

double WindModel::calc_profile_factor(double z) const {
  switch (params_.shear) {
    case WindShearKind::power_law:
      return z > 0.0 ? std::pow(z * inv_reference_height_, params_.exponent) : 0.0;
    case WindShearKind::logarithmic:
      return z > params_.roughness_length ? std::log(z / params_.roughness_length) * inv_log_reference_ : 0.0;
    case WindShearKind::none:
    case WindShearKind::linear:
      break;
  }
  return 1.0;
}

Vec3 WindModel::calc_wind_N(double h) const {
  switch (params_.shear) {
    case WindShearKind::none:
      return params_.steady_N;
    case WindShearKind::linear:
      return params_.steady_N + params_.gradient_N * (h - params_.reference_height);
    case WindShearKind::power_law:
    case WindShearKind::logarithmic:
      return params_.steady_N * calc_profile_factor(h - params_.terrain_height);
  }
  return params_.steady_N;
}

}  // namespace uavdyn
