// The barometric altimeter's pressure and height (src/sensors/internal/pressure_altitude.hpp).
#include "sensors/internal/pressure_altitude.hpp"

#include <cmath>
#include <limits>
#include <variant>

namespace uavdyn::sensors_detail {

namespace {
// g0 M0 / R* (K/m'), the hydrostatic constant of US 1976 (eq. 33a/b).
constexpr double kHydrostatic = kUs1976G0 * kUs1976M0 / kUs1976RStar;
}  // namespace

PressureAltitude::PressureAltitude(const AtmosphereModel& atmosphere) {
  if (const auto* c = std::get_if<ConstantAtmosphere>(&atmosphere.model())) {
    constant_ = true;
    p_c_ = c->params().pressure;
    rho_c_ = c->params().density;
  } else {
    layers_ = std::get<Us1976Atmosphere>(atmosphere.model()).layers();
  }
}

double PressureAltitude::calc_pressure(const FlightCondition& fc) const {
  return constant_ ? p_c_ - rho_c_ * kUs1976G0 * fc.geo.h : fc.atmosphere.pressure;
}

double PressureAltitude::calc_height(double p) const {
  if (!(p > 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (constant_) {
    return (p_c_ - p) / (rho_c_ * kUs1976G0);
  }
  // The layer whose base pressure is the lowest one >= p (the first layer below its base, the
  // last above the top: the formulas extend, as the model's range does).
  int b = 0;
  while (b + 2 < kUs1976LayerCount && layers_[b + 1].base_pressure >= p) {
    ++b;
  }
  const Us1976Layer& l = layers_[b];
  double H = 0.0;
  if (l.lapse_rate != 0.0) {
    // (p / p_b)^c as exp(c ln(p / p_b)): the same to about an ulp (c ln(p / p_b) is small near
    // the layer's base), at about two thirds of pow's cost on every sample.
    const double T = l.base_temperature * std::exp(-l.lapse_rate / kHydrostatic * std::log(p / l.base_pressure));
    H = l.base_geopotential_altitude + (T - l.base_temperature) / l.lapse_rate;
  } else {
    H = l.base_geopotential_altitude - l.base_temperature / kHydrostatic * std::log(p / l.base_pressure);
  }
  return calc_geometric_altitude(H);
}

}  // namespace uavdyn::sensors_detail
