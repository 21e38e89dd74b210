#pragma once
/// @file
/// Steady wind and wind shear with height: the velocity of the air mass relative to the Earth,
/// expressed in the local NED frame (v_NA_N). Continuous turbulence and gusts are separate models.

#include <string>

#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// How the wind varies with height.
/// z = h - terrain_height is the height above the terrain (power law and logarithmic only).
enum class WindShearKind {
  none,    ///< v_NA_N = steady, at every height
  linear,  ///< v_NA_N = steady + gradient (h - reference_height)  (NESC Atmos_08)
  /// v_NA_N = steady (z / z_ref)^p for z > 0, 0 at and below the terrain (Hellmann's power law;
  /// p = 1/7 open terrain, IEC 61400-1's normal wind profile p = 0.2)
  power_law,
  /// v_NA_N = steady ln(z / z0) / ln(z_ref / z0) for z > z0, 0 at and below z0 (MIL-F-8785C
  /// 3.7.3: u_w = W20 ln(h / z0) / ln(20 ft / z0), z0 = 0.15 ft for Category C phases, 2 ft otherwise)
  logarithmic,
};

/// Parameters of the mean wind.
struct WindParams {
  Vec3 steady_N = Vec3::Zero();    ///< wind at the reference height, NED (m/s); key steady_ned_mps
  /// key shear.model: none | linear | power_law | logarithmic
  WindShearKind shear = WindShearKind::none;
  /// d(v_NA_N)/dh for linear shear (1/s); key shear.gradient_ned_mps_per_m
  Vec3 gradient_N = Vec3::Zero();
  /// Reference height (m); key shear.reference_h_m. linear: h_ref above the ellipsoid (any finite
  /// value); power_law and logarithmic: z_ref above the terrain (> 0, and > z0 for logarithmic).
  double reference_height = 0.0;
  double exponent = 0.0;          ///< power-law exponent p (-), finite and >= 0; key shear.exponent
  double roughness_length = 0.0;  ///< surface roughness length z0 (m), > 0; key shear.roughness_length_m
  /// Terrain height (m above the ellipsoid) from which z is measured (power_law, logarithmic);
  /// key shear.terrain_h_m.
  double terrain_height = 0.0;

  /// Throws ConfigError naming `prefix`.<key>, the value and the rule: every value finite; for
  /// power_law and logarithmic reference_height > 0; power_law exponent >= 0; logarithmic
  /// roughness_length > 0 and < reference_height.
  void validate(const std::string& prefix = "wind") const;
};

/// The mean wind of a scenario; immutable, allocation-free.
class WindModel {
 public:
  /// Validates `params` (throws ConfigError).
  explicit WindModel(const WindParams& params = {});

  /// Wind v_NA_N (m/s, expressed in N) at height h (m) above the ellipsoid. No allocation; one
  /// branch on the shear kind.
  Vec3 calc_wind_N(double h) const;

  /// The factor f(z) that scales steady_N in the power-law and logarithmic profiles, at z (m)
  /// above the terrain: (z / z_ref)^p or ln(z / z0) / ln(z_ref / z0), 0 where the profile is
  /// below the ground (z <= 0, resp. z <= z0); 1 for none; unused (1) for linear.
  double calc_profile_factor(double z) const;

  /// True when the air mass is at rest at every height (zero steady wind, and zero gradient for
  /// linear shear): calc_wind_N then returns zero for every h.
  bool is_calm() const { return calm_; }

  const WindParams& params() const { return params_; }

 private:
  WindParams params_;
  double inv_reference_height_ = 1.0;  // 1 / z_ref (1/m)
  double inv_log_reference_ = 1.0;     // 1 / ln(z_ref / z0) (-)
  bool calm_ = true;
};

}  // namespace uavdyn
