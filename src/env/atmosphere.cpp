#include "uavdyn/env/atmosphere.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "uavdyn/core/error.hpp"

namespace uavdyn {

namespace {

// US 1976 Table 4: base geopotential altitudes (m') and molecular-scale lapse rates (K/m') of the
// 7 layers below 84852 m'; the last entry is the top of the model (its lapse rate is not a layer).
constexpr std::array<double, kUs1976LayerCount> kBaseH = {0.0,     11000.0, 20000.0, 32000.0,
                                                          47000.0, 51000.0, 71000.0, 84852.0};
constexpr std::array<double, kUs1976LayerCount> kLapse = {-0.0065, 0.0,     0.001, 0.0028,
                                                          0.0,     -0.0028, -0.002, 0.0};

// US 1976 Table 8: M/M0 from 80 km to 86 km geometric, every 0.5 km.
constexpr double kMolarTableStart = kUs1976UnitMolarMassTop;  // m
constexpr double kMolarTableStep = 500.0;                     // m
constexpr std::array<double, 13> kMolarMassRatio = {1.000000, 0.999996, 0.999989, 0.999971, 0.999941,
                                                    0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                                    0.999694, 0.999641, 0.999579};

// Index of the last layer used for evaluation: H from 71000 m' up to the end of the model at 86 km
// geometric (84852.05 m', a little above the tabulated 84852 m') uses the 71 km' layer.
constexpr int kLastLayer = kUs1976LayerCount - 2;

// Hydrostatic constant g0 M0 / R* = g0 / R (K/m').
constexpr double kG0OverR = kUs1976G0 / kUs1976R;

// Molecular-scale temperature of the standard at the top, 86 km geometric (K): 186.94591.
constexpr double kTopTm = 186.946 + kLapse[kLastLayer] *
                                        (calc_geopotential_altitude(kUs1976MaxAltitude) - kBaseH[7]);
// The coldest kinetic temperature of the standard (K), at 86 km: 186.8672.
constexpr double kMinStandardT = kTopTm * 0.999579;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_positive(double value, const std::string& prefix, const char* key) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw ConfigError(fmt::format("{}.{} = {}: must be finite and > 0", prefix, key, value));
  }
}

AtmosphereState make_state(double T, double Tm, double p, double rho, double R) {
  AtmosphereState s;
  s.temperature = T;
  s.molecular_scale_temperature = Tm;
  s.pressure = p;
  s.density = rho;
  s.speed_of_sound = std::sqrt(kUs1976Gamma * R * Tm);
  s.dynamic_viscosity = calc_sutherland_viscosity(T);
  s.kinematic_viscosity = s.dynamic_viscosity / rho;
  return s;
}

}  // namespace

double calc_sutherland_viscosity(double temperature) {
  return kUs1976SutherlandBeta * temperature * std::sqrt(temperature) / (temperature + kUs1976SutherlandS);
}

std::array<Us1976Layer, kUs1976LayerCount> calc_us1976_layers() {
  std::array<Us1976Layer, kUs1976LayerCount> layers{};
  layers[0] = {kBaseH[0], kUs1976T0, kLapse[0], kUs1976P0};
  for (std::size_t b = 0; b + 1 < layers.size(); ++b) {
    const Us1976Layer& lo = layers[b];
    const double dH = kBaseH[b + 1] - lo.base_geopotential_altitude;
    const double T_top = lo.base_temperature + lo.lapse_rate * dH;
    const double p_top = lo.lapse_rate != 0.0
                             ? lo.base_pressure * std::pow(lo.base_temperature / T_top, kG0OverR / lo.lapse_rate)
                             : lo.base_pressure * std::exp(-kG0OverR * dH / lo.base_temperature);
    layers[b + 1] = {kBaseH[b + 1], T_top, kLapse[b + 1], p_top};
  }
  return layers;
}

double calc_us1976_molar_mass_ratio(double z) {
  if (!(z > kMolarTableStart)) {
    return 1.0;
  }
  const double s = (z - kMolarTableStart) / kMolarTableStep;
  const int last = static_cast<int>(kMolarMassRatio.size()) - 1;
  if (!(s < last)) {
    return kMolarMassRatio[last];
  }
  const int i = static_cast<int>(s);
  const double frac = s - i;
  return kMolarMassRatio[i] + frac * (kMolarMassRatio[i + 1] - kMolarMassRatio[i]);
}

void Us1976Params::validate(const std::string& prefix) const {
  if (!(std::isfinite(temperature_offset) && temperature_offset > -kMinStandardT)) {
    throw ConfigError(fmt::format(
        "{}.temperature_offset_K = {}: must be finite and > -{:.4f} (the coldest standard temperature, "
        "{:.4f} K at 86 km, plus the offset must stay > 0 K)",
        prefix, temperature_offset, kMinStandardT, kMinStandardT));
  }
  if (!(std::isfinite(gas_constant) && gas_constant >= 280.0 && gas_constant <= 295.0)) {
    throw ConfigError(fmt::format(
        "{}.gas_constant_JpkgK = {}: must be finite and in [280, 295] J/(kg K) (air, in SI units)", prefix,
        gas_constant));
  }
}

Us1976Atmosphere::Us1976Atmosphere(const Us1976Params& params)
    : params_(params), layers_(calc_us1976_layers()), exponent_{} {
  params_.validate();
  for (std::size_t b = 0; b < layers_.size(); ++b) {
    const Us1976Layer& l = layers_[b];
    exponent_[b] = l.lapse_rate != 0.0 ? kG0OverR / l.lapse_rate : kG0OverR / l.base_temperature;
  }
}

AtmosphereState Us1976Atmosphere::calc(double z) const {
  bool out_of_range = false;
  if (!(z >= kUs1976MinAltitude && z <= kUs1976MaxAltitude)) {
    out_of_range = true;
    if (std::isnan(z)) {
      AtmosphereState s = make_state(kNaN, kNaN, kNaN, kNaN, kNaN);
      s.out_of_range = true;
      return s;
    }
    z = z < kUs1976MinAltitude ? kUs1976MinAltitude : kUs1976MaxAltitude;
  }
  const double H = calc_geopotential_altitude(z);
  const int b = layer_of(H);
  const Us1976Layer& l = layers_[b];
  const double dH = H - l.base_geopotential_altitude;
  double Tm_std = l.base_temperature;
  double p = 0.0;
  if (l.lapse_rate != 0.0) {
    Tm_std += l.lapse_rate * dH;
    // (T_b / T_M)^k as exp(k ln(T_b / T_M)): what pow computes, without its general-case work
    // (docs/models.md, "The US 1976 pressure as one exp and one log").
    p = l.base_pressure * std::exp(exponent_[b] * std::log(l.base_temperature / Tm_std));
  } else {
    p = l.base_pressure * std::exp(-exponent_[b] * dH);
  }
  const double ratio = calc_us1976_molar_mass_ratio(z);  // M / M0, exactly 1 below 80 km
  const double T = Tm_std * ratio + params_.temperature_offset;
  const double Tm = ratio == 1.0 ? T : T / ratio;  // T / 1 is T: the division skipped
  const double R = params_.gas_constant;
  AtmosphereState s = make_state(T, Tm, p, p / (R * Tm), R);
  s.out_of_range = out_of_range;
  return s;
}

void ConstantAtmosphereParams::validate(const std::string& prefix) const {
  check_positive(density, prefix, "density_kgpm3");
  check_positive(temperature, prefix, "temperature_K");
  check_positive(pressure, prefix, "pressure_pa");
}

ConstantAtmosphere::ConstantAtmosphere(const ConstantAtmosphereParams& params) : params_(params) {
  params_.validate();
  state_ = make_state(params_.temperature, params_.temperature, params_.pressure, params_.density, kUs1976R);
}

namespace {
std::variant<Us1976Atmosphere, ConstantAtmosphere> make_atmosphere(const AtmosphereParams& params) {
  if (const auto* us = std::get_if<Us1976Params>(&params)) {
    return Us1976Atmosphere(*us);
  }
  return ConstantAtmosphere(std::get<ConstantAtmosphereParams>(params));
}
}  // namespace

AtmosphereModel::AtmosphereModel(const AtmosphereParams& params) : model_(make_atmosphere(params)) {}

}  // namespace uavdyn
