#pragma once
/// @file
/// Atmosphere models: the U.S. Standard Atmosphere 1976 (-5 km to 86 km geometric altitude) with
/// an optional temperature offset, and a constant-density atmosphere (Beard & McLain). A scenario
/// picks one through `AtmosphereModel`. Equations, sources and range: docs/models.md,
/// "Atmosphere (U.S. Standard Atmosphere 1976)".

#include <array>
#include <string>
#include <variant>

namespace uavdyn {

// --- Defining constants of the U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, Table 2) ---

/// Standard acceleration of gravity g0 (m/s^2); also the unit of geopotential (g0' = 9.80665 m^2/(s^2 m')).
inline constexpr double kUs1976G0 = 9.80665;
/// Universal gas constant R* of the 1976 standard (J/(mol K)); not the CODATA value.
inline constexpr double kUs1976RStar = 8.31432;
/// Sea-level mean molar mass of air M0 (kg/mol).
inline constexpr double kUs1976M0 = 28.9644e-3;
/// Specific gas constant of air R = R* / M0 = 287.05307 J/(kg K).
inline constexpr double kUs1976R = kUs1976RStar / kUs1976M0;
/// Effective Earth radius r0 of the geopotential altitude H = r0 z / (r0 + z) (m).
inline constexpr double kUs1976R0 = 6356766.0;
/// Ratio of specific heats gamma of air (-).
inline constexpr double kUs1976Gamma = 1.4;
/// Sutherland constant beta of the viscosity law (kg/(m s K^0.5)).
inline constexpr double kUs1976SutherlandBeta = 1.458e-6;
/// Sutherland temperature S (K).
inline constexpr double kUs1976SutherlandS = 110.4;
/// Sea-level temperature T0 (K).
inline constexpr double kUs1976T0 = 288.15;
/// Sea-level pressure p0 (Pa).
inline constexpr double kUs1976P0 = 101325.0;
/// Lowest geometric altitude of the model (m).
inline constexpr double kUs1976MinAltitude = -5000.0;
/// Highest geometric altitude of the model (m): 86 km, geopotential 84852 m'.
inline constexpr double kUs1976MaxAltitude = 86000.0;
/// Geometric altitude (m) up to which the mean molar mass M equals M0 (M/M0 = 1, T_M = T): 80 km,
/// where US 1976 Table 8 begins.
inline constexpr double kUs1976UnitMolarMassTop = 80000.0;

/// Geopotential altitude H (m') of a geometric altitude z (m): H = r0 z / (r0 + z),
/// r0 = 6356766 m (US 1976, eq. 18). H < z above sea level: 19 m less at 11 km, 141 m at 30 km.
constexpr double calc_geopotential_altitude(double z) { return kUs1976R0 * z / (kUs1976R0 + z); }

/// Geometric altitude z (m) of a geopotential altitude H (m'): z = r0 H / (r0 - H), the inverse
/// of calc_geopotential_altitude.
constexpr double calc_geometric_altitude(double H) { return kUs1976R0 * H / (kUs1976R0 - H); }

/// Dynamic viscosity of air by Sutherland's law (US 1976, eq. 51): mu = beta T^1.5 / (T + S)
/// (Pa s), T the kinetic temperature (K), beta = 1.458e-6 kg/(m s K^0.5), S = 110.4 K.
double calc_sutherland_viscosity(double temperature);

/// The state of the air at one point. Units SI: K, Pa, kg/m^3, m/s, Pa s, m^2/s.
struct AtmosphereState {
  double temperature = 0.0;                  ///< kinetic temperature T (K)
  double pressure = 0.0;                     ///< static pressure p (Pa)
  double density = 0.0;                      ///< density rho (kg/m^3)
  double speed_of_sound = 0.0;               ///< a (m/s)
  double dynamic_viscosity = 0.0;            ///< mu (Pa s)
  double kinematic_viscosity = 0.0;          ///< nu = mu / rho (m^2/s)
  /// Molecular-scale temperature T_M = T M0 / M (K); equals T below 80 km geometric, where the
  /// mean molar mass M equals M0. The US 1976 hydrostatic equations are written in T_M.
  double molecular_scale_temperature = 0.0;
  /// True when the altitude asked for was outside the model's valid range (or not finite); the
  /// values are then those at the nearest end of the range (NaN for a NaN altitude).
  bool out_of_range = false;
};

/// One layer of the US 1976 molecular-scale temperature profile below 86 km.
struct Us1976Layer {
  double base_geopotential_altitude = 0.0;  ///< H_b (m')
  double base_temperature = 0.0;            ///< molecular-scale temperature T_M,b at H_b (K)
  double lapse_rate = 0.0;                  ///< L_M,b = dT_M/dH in the layer (K/m')
  double base_pressure = 0.0;               ///< p_b at H_b (Pa)
};

/// Number of layer bases of the US 1976 profile from 0 to 84852 m': 7 layers and the top.
inline constexpr int kUs1976LayerCount = 8;

/// The 7 layers of US 1976 (Table 4) and the top at 84852 m' (its lapse rate is set to 0 and never
/// used: from 84852 m' to the end of the model at 86 km geometric, H = 84852.05 m', calc() goes on
/// with the 71000 m' layer, as the standard's 84.852 km' is 86 km rounded). The
/// base temperatures follow from T0 and the lapse rates, T_M,b+1 = T_M,b + L_M,b (H_b+1 - H_b); the
/// base pressures from p0 by the hydrostatic equations (US 1976, eq. 33a/b):
/// p_b+1 = p_b (T_M,b / T_M,b+1)^(g0 M0 / (R* L_M,b)) when L_M,b != 0,
/// p_b+1 = p_b exp(-g0 M0 (H_b+1 - H_b) / (R* T_M,b)) when L_M,b = 0. Computed, never rounded copies.
std::array<Us1976Layer, kUs1976LayerCount> calc_us1976_layers();

/// Ratio M/M0 of the mean molar mass of air to its sea-level value at geometric altitude z (m):
/// 1 below 80 km; from 80 to 86 km the values of US 1976 Table 8 (0.5 km steps, 1.000000 at
/// 80 km to 0.999579 at 86 km), interpolated linearly in z; 0.999579 above 86 km.
double calc_us1976_molar_mass_ratio(double z);

/// Parameters of the US 1976 atmosphere.
struct Us1976Params {
  /// Non-standard-day temperature offset dT (K) added to the standard kinetic temperature at every
  /// altitude; the pressure stays the standard one (see Us1976Atmosphere). Config key
  /// `temperature_offset_K`.
  double temperature_offset = 0.0;
  /// Specific gas constant R of the equation of state rho = p / (R T_M) and of the speed of sound
  /// a = sqrt(gamma R T_M) (J/(kg K)); the standard's R* / M0 = 287.05287 by default. The
  /// hydrostatic pressure profile always uses the standard's g0 M0 / R*. Other tools round R
  /// differently (1716.56 ft lbf/(slug degR) = 287.0526 J/(kg K) in several NESC simulations); a
  /// scenario may set it to reproduce them. Config key `gas_constant_JpkgK`.
  double gas_constant = kUs1976R;

  /// Throws ConfigError naming `prefix`.temperature_offset_K, its value and the rule: finite and
  /// > -186.8672 K (so that the coldest standard temperature, 186.8672 K at 86 km, plus dT stays > 0);
  /// or `prefix`.gas_constant_JpkgK: finite and in [280, 295] J/(kg K) (air, in SI units).
  void validate(const std::string& prefix = "atmosphere") const;
};

/// The U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, NASA-TM-X-74335, COESA) from -5 km to
/// 86 km geometric altitude, as a function of geometric altitude z (m).
///
/// H = r0 z / (r0 + z); in the layer b with H_b <= H < H_b+1:
///   T_M = T_M,b + L_M,b (H - H_b),
///   p = p_b (T_M,b / T_M)^(g0 M0 / (R* L_M,b))   (L_M,b != 0),
///   p = p_b exp(-g0 M0 (H - H_b) / (R* T_M,b))   (L_M,b = 0);
/// kinetic T = T_M (M/M0) (Table 8 above 80 km, 1 below); rho = p / (R T_M) = p M / (R* T);
/// a = sqrt(gamma R T_M) = sqrt(gamma R* T / M); mu by Sutherland from T; nu = mu / rho.
/// The first layer's formulas extend below H = 0 down to -5 km, as in the standard.
///
/// Temperature offset dT (non-standard day, the aircraft-performance "ISA + dT" convention):
/// T = T_std(z) + dT, p = p_std(z) unchanged, T_M = T M0/M, rho = p / (R T_M), a and mu from the
/// offset temperature. The column is then not in hydrostatic balance with its temperature: z
/// acts as a pressure altitude.
///
/// Out of range (z < -5 km, z > 86 km, or z not finite): the result is the state at the nearest end
/// of the range (-5 km or 86 km) with `out_of_range = true`; a NaN altitude gives NaN values with
/// `out_of_range = true`. No exception: leaving the range is a numerical outcome, and the caller
/// (the simulator) decides to stop or go on.
///
/// The altitude is treated as height above mean sea level; uavdyn passes the height above the
/// WGS-84 ellipsoid (as the NESC check-cases do), which ignores the geoid undulation.
/// No allocation, no look-up by name: safe for the derivative function.
class Us1976Atmosphere {
 public:
  /// The standard day (no temperature offset).
  Us1976Atmosphere() : Us1976Atmosphere(Us1976Params{}) {}
  /// Validates `params` (throws ConfigError) and computes the layer table.
  explicit Us1976Atmosphere(const Us1976Params& params);

  /// The state of the air at geometric altitude z above mean sea level.
  /// @param z geometric altitude (m), valid in [-5000, 86000]; outside, clamped and flagged
  AtmosphereState calc(double z) const;

  const Us1976Params& params() const { return params_; }
  /// The layer table computed at construction (see calc_us1976_layers).
  const std::array<Us1976Layer, kUs1976LayerCount>& layers() const { return layers_; }
  /// The layer that calc uses at geopotential altitude H (m'): the highest b with H_b <= H,
  /// searched from the ground up (most flights end at the first comparison); at most the 71 km'
  /// layer, which calc goes on with up to 86 km.
  int layer_of(double H) const {
    int b = 0;
    while (b < kUs1976LayerCount - 2 && H >= layers_[b + 1].base_geopotential_altitude) {
      ++b;
    }
    return b;
  }
  /// The exponent of layer b's hydrostatic equation: g0 M0 / (R* L_M,b) where L_M,b != 0 (the power
  /// of T_M,b / T_M), g0 M0 / (R* T_M,b) where it is 0 (the factor of -(H - H_b) in the exp).
  double exponent(int b) const { return exponent_[static_cast<std::size_t>(b)]; }

 private:
  Us1976Params params_;
  std::array<Us1976Layer, kUs1976LayerCount> layers_;
  std::array<double, kUs1976LayerCount> exponent_;  // g0/(R L) or g0/(R T_b) per layer
};

/// Parameters of a constant-density atmosphere. Defaults: Beard & McLain, "Small Unmanned
/// Aircraft" (2012), rho = 1.2682 kg/m^3, with the standard sea-level temperature and pressure.
struct ConstantAtmosphereParams {
  double density = 1.2682;          ///< rho (kg/m^3); config key density_kgpm3
  double temperature = kUs1976T0;   ///< T (K); config key temperature_K
  double pressure = kUs1976P0;      ///< p (Pa); config key pressure_pa

  /// Throws ConfigError naming `prefix`.density_kgpm3 / temperature_K / pressure_pa, the value and
  /// the rule (each finite and > 0).
  void validate(const std::string& prefix = "atmosphere") const;
};

/// An atmosphere that is the same at every altitude: rho, T and p as given; a = sqrt(gamma R T)
/// with the US 1976 gamma and R; mu by Sutherland from T; nu = mu / rho. rho is a free parameter
/// and need not equal p / (R T): Beard & McLain's 1.2682 kg/m^3 is not the ideal-gas density of
/// 288.15 K and 101325 Pa (1.2250 kg/m^3). Valid at every altitude (out_of_range is always false).
class ConstantAtmosphere {
 public:
  /// Beard & McLain's defaults (ConstantAtmosphereParams{}).
  ConstantAtmosphere() : ConstantAtmosphere(ConstantAtmosphereParams{}) {}
  /// Validates `params` (throws ConfigError).
  explicit ConstantAtmosphere(const ConstantAtmosphereParams& params);

  /// The state of the air.
  /// @param z geometric altitude (m), ignored
  /// Inline, so that the derivative copies the state straight into its flight condition.
  AtmosphereState calc(double z) const {
    (void)z;
    return state_;
  }
  /// The state of the air (at every altitude).
  const AtmosphereState& state() const { return state_; }

  const ConstantAtmosphereParams& params() const { return params_; }

 private:
  ConstantAtmosphereParams params_;
  AtmosphereState state_;
};

/// Parameters of the atmosphere of a scenario: which model and its parameters.
using AtmosphereParams = std::variant<Us1976Params, ConstantAtmosphereParams>;

/// The atmosphere of a scenario: one of the models above, picked at configuration time.
/// Immutable; calc() is const, allocates nothing and dispatches on the variant.
class AtmosphereModel {
 public:
  /// The standard day of US 1976.
  AtmosphereModel() : AtmosphereModel(Us1976Params{}) {}
  /// Builds the model the parameters name (validates them: throws ConfigError).
  explicit AtmosphereModel(const AtmosphereParams& params);
  /// Wraps a built model.
  explicit AtmosphereModel(const Us1976Atmosphere& model) : model_(model) {}
  explicit AtmosphereModel(const ConstantAtmosphere& model) : model_(model) {}

  /// The state of the air at geometric altitude z above mean sea level.
  /// @param z geometric altitude (m); see each model for its range
  AtmosphereState calc(double z) const {
    return std::visit([z](const auto& m) { return m.calc(z); }, model_);
  }
  /// The same, written into `out` (the derivative's form: the constant state is copied straight
  /// from the model, not through a temporary that is read back at once).
  void calc(double z, AtmosphereState& out) const {
    if (const auto* constant = std::get_if<ConstantAtmosphere>(&model_)) {
      out = constant->state();
    } else {
      out = std::get<Us1976Atmosphere>(model_).calc(z);
    }
  }

  /// The model itself, for reading its parameters.
  const std::variant<Us1976Atmosphere, ConstantAtmosphere>& model() const { return model_; }

 private:
  std::variant<Us1976Atmosphere, ConstantAtmosphere> model_;
};

}  // namespace uavdyn
